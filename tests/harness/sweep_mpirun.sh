#!/usr/bin/env bash
# `mpirun -n 2 seatfe sweep` on a two-case plan of very short settles of the coarse body: each
# case is run by exactly one rank, the table has both, and a second run skips both.
# Then scripts/sweep_plots.py draws the table (when PYTHON, the .venv's, is given).
# usage: sweep_mpirun.sh MPIEXEC SEATFE DATA_DIR WORK_DIR [PYTHON PLOTS_SCRIPT]
set -euo pipefail
mpiexec=$1 seatfe=$2 data=$3 work=$4 python=${5:-} plots=${6:-}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
rm -rf "$work"
mkdir -p "$work"
cat > "$work/plan.toml" <<'PLAN'
name = "mpi_two"
[people.a]
stature_m = 1.74
mass_kg = 80
[seats]
spa_deg = [0, 10]
[body]
coarse = true
[solver]
method = "explicit"
settle_s = 0.002
PLAN
run() { "$mpiexec" --oversubscribe -n 2 "$seatfe" sweep "$work/plan.toml" --out "$work/out" --data "$data"; }
run > "$work/first.log" 2>&1 || { cat "$work/first.log"; exit 1; }
grep -q "2 MPI ranks" "$work/first.log" || { echo "not distributed"; cat "$work/first.log"; exit 1; }
grep -q "2 of 2 cases done (2 in this run)" "$work/first.log" || { cat "$work/first.log"; exit 1; }
for c in a_SPA0_SP2BA100 a_SPA10_SP2BA100; do
  [ "$(grep -c "\] $c: done in" "$work/first.log")" = 1 ] || { echo "$c not run once"; cat "$work/first.log"; exit 1; }
  [ -f "$work/out/$c/$c.json" ] || { echo "no frame of $c"; exit 1; }
  grep -q "^$c,a," "$work/out/results.csv" || { echo "no row of $c"; exit 1; }
done
run > "$work/again.log" 2>&1 || { cat "$work/again.log"; exit 1; }
grep -q "2 of 2 cases done (0 in this run)" "$work/again.log" || { cat "$work/again.log"; exit 1; }
if [ -n "$python" ] && [ -x "$python" ]; then
  "$python" "$plots" "$work/out" --experiments "$data/experiments"
  for f in forces pressure maps_SP; do
    [ -s "$work/out/plots/$f.png" ] || { echo "no plot $f.png"; exit 1; }
  done
fi
echo "mpirun -n 2 seatfe sweep: each case once, both in the table, both skipped the second time"
