#!/usr/bin/env bash
# The test suite, as the README runs it: objects from the embedded YCB subset; the tests that
# compare it with the full meshes, and the UR5, read ../shared when present.
set -euo pipefail
cd "$(dirname "$0")/.."
export SMARTX_ROBOT_ROOT="${SMARTX_ROBOT_ROOT:-$(cd .. && pwd)/shared/robots/ur5_robotiq85}"
export SMARTX_CACHE="${SMARTX_CACHE:-$PWD/.smartx_cache}"
export MUJOCO_GL="${MUJOCO_GL:-egl}"
exec .venv/bin/python -m pytest "$@"
