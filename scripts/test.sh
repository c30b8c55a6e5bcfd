#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite (ctest; labels unit,
# verification, validation, harness). Pass a label to run only those: scripts/test.sh unit
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export LCM_DEFAULT_URL=memq://
if [ $# -gt 0 ]; then
  ctest --test-dir build --output-on-failure -j"$(nproc)" -L "$1"
else
  ctest --test-dir build --output-on-failure -j"$(nproc)"
fi
