#!/usr/bin/env bash
# The static checks CI runs before the tests: the layer contracts (import-linter), ruff (lint and
# format) and pyright. The lint extra installs them: SMARTX_EXTRAS=lint bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
.venv/bin/lint-imports --no-cache
.venv/bin/ruff check .
.venv/bin/ruff format --check .
.venv/bin/pyright
