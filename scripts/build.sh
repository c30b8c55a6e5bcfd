#!/usr/bin/env bash
# Configures and builds seatfe in build/ (Release, Ninja, warnings as errors). Extra arguments
# go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSEATFE_WERROR=ON "$@" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)"
