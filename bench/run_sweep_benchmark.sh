#!/usr/bin/env bash
# A sweep of 4 cases on the coarse body (2 people x 2 seat pan angles, data/plans' format) run
# by one process of 2 OpenMP threads and by `mpirun -n 2` ranks of one thread each, and writes
# the table of bench/README.md between its markers: wall time, cases per hour, and the largest
# difference of any force between the two runs' frames.
# Usage: bash bench/run_sweep_benchmark.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/harness/seatfe ] || { bash scripts/build.sh > /dev/null; }
work=$(mktemp -d)
cat > "$work/plan.toml" <<'PLAN'
name = "bench_four_coarse"
[people.subject]
stature_m = 1.74
mass_kg = 80.0
[people.small]
stature_m = 1.60
mass_kg = 60.0
[seats]
spa_deg = [0, 10]
[body]
coarse = true
PLAN
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
OMP_NUM_THREADS=2 ./build/harness/seatfe sweep "$work/plan.toml" --out "$work/serial" > "$work/serial.log" 2>&1
OMP_NUM_THREADS=1 mpirun --oversubscribe -n 2 ./build/harness/seatfe sweep "$work/plan.toml" \
  --out "$work/mpi" > "$work/mpi.log" 2>&1
machine="$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
python3 - "$work" "$machine" > "$work/rows" <<'PY'
import csv, re, sys
work, machine = sys.argv[1], sys.argv[2]
def run(name):
    t = float(re.search(r"cases done .*?; ([0-9.]+) s;", open("%s/%s.log" % (work, name)).read()).group(1))
    rows = {r["case"]: r for r in csv.DictReader(open("%s/%s/results.csv" % (work, name)))}
    return t, rows
ts, rs = run("serial")
tm, rm = run("mpi")
forces = ["Fx_SB_G", "Fz_SB_G", "Fx_SP_G", "Fz_SP_G", "Fx_FS_G", "Fz_FS_G"]
diff = max(abs(float(rs[c][k]) - float(rm[c][k])) for c in rs for k in forces)
n = len(rs)
print("| %s | 4 coarse cases, 1 process x 2 threads | %.1f | %.0f | |" % (machine, ts, 3600 * n / ts))
print("| %s | 4 coarse cases, mpirun -n 2, 1 thread each | %.1f | %.0f | %.2f N |"
      % (machine, tm, 3600 * n / tm, diff))
PY
python3 bench/update_table.py sweep \
  "machine | sweep | wall, s | cases per hour | largest force difference from the first" "$work/rows"
rm -rf "$work"
