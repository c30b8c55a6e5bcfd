#!/usr/bin/env bash
# Runs bench_study (one seating configuration, phase by phase) on the coarse body with ELFORM 10
# and 13 flesh, and the default body with ELFORM 10, and writes the two tables of
# bench/README.md between their markers: the phases, and the sub-phases of the settle and the
# Newton phase. Usage: bash bench/run_study_benchmark.sh [--coarse-only]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench/bench_study ] || { bash scripts/build.sh > /dev/null; }
out=$(mktemp)
rows=$(mktemp)
phases=$(mktemp)
{
  ./build/bench/bench_study --elform 10
  ./build/bench/bench_study --elform 13
  [ "${1:-}" = "--coarse-only" ] || ./build/bench/bench_study --full --elform 10
} > "$out"
# each run prints its row, its sub-phases' row and a line of its answer
awk 'NR % 3 == 1' "$out" > "$rows"
awk 'NR % 3 == 2' "$out" > "$phases"
python3 bench/update_table.py study "machine | case | build and mesh, s | explicit settle, s | \
Newton phase, s | measure, s | end to end, s | peak memory, GB" "$rows"
python3 bench/update_table.py study-phases "machine | case | settle: element forces, s (share) | \
contact, s | stable steps and mass scaling, s | feedback and output, s | rest of the settle, s | \
Newton: residuals (with a tangent), s | factorisations, s | solves, s | rest of the Newton phase, s" \
  "$phases"
rm -f "$out" "$rows" "$phases"
