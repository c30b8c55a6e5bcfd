#!/usr/bin/env bash
# Runs bench_multigrid (the library's smoothed-aggregation multigrid against hypre's BoomerAMG
# as conjugate gradients' preconditioner, on the peer block at three sizes and the coarse seated
# body) and writes its table of bench/README.md between its markers. About 8 minutes on 2 cores.
# Usage: bash bench/run_multigrid_benchmark.sh [--threads N]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench/bench_multigrid ] || { bash scripts/build.sh > /dev/null; }
rows=$(mktemp)
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ./build/bench/bench_multigrid "$@" \
  | grep '^| ' > "$rows"
python3 bench/update_table.py multigrid "machine | matrix | equations | threads | \
preconditioner | levels | setup, s | CG iterations | solve, s | total, s | error vs u*" "$rows"
rm -f "$rows"
