#!/usr/bin/env bash
# Builds everything smartx needs on a fresh Debian machine: system GL libraries for
# headless rendering (EGL and OSMesa), a virtual environment in .venv, the package.
# Safe to run again: it only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

apt_packages="libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libglx-mesa0 libosmesa6"
missing=$(for p in $apt_packages; do dpkg -s "$p" >/dev/null 2>&1 || echo "$p"; done)
if [ -n "$missing" ]; then
  SUDO=$([ "$(id -u)" = 0 ] || echo sudo)
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/pip install -q --upgrade pip >/dev/null
# The exact versions the tests ran on (constraints.txt; pyproject.toml has the ranges).
# torch first and pinned: 2.13.0 is the CPU build; an unpinned torch pulls a multi-GB CUDA one.
.venv/bin/pip install -q -c constraints.txt torch==2.13.0
.venv/bin/pip install -q -c constraints.txt -e ".[test${SMARTX_EXTRAS:+,$SMARTX_EXTRAS}]"
