#!/usr/bin/env bash
# Runs bench_study (one seating configuration, phase by phase) on the coarse body with ELFORM 10
# and 13 flesh, and the default body with ELFORM 10, and writes the table of bench/README.md
# between its markers. Usage: bash bench/run_study_benchmark.sh [--coarse-only]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench/bench_study ] || { bash scripts/build.sh > /dev/null; }
rows=$(mktemp)
{
  ./build/bench/bench_study --elform 10 | head -1
  ./build/bench/bench_study --elform 13 | head -1
  [ "${1:-}" = "--coarse-only" ] || ./build/bench/bench_study --full --elform 10 | head -1
} > "$rows"
python3 bench/update_table.py study "machine | case | build and mesh, s | explicit settle, s | \
Newton phase, s | measure, s | end to end, s | peak memory, GB" "$rows"
rm -f "$rows"
