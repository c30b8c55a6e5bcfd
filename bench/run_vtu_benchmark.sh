#!/usr/bin/env bash
# The ParaView output's cost: the default body's model (build, then a 10 ms settle that writes
# 11 states) with --no-vtu and with each --vtu-format; the time the states add, per state, and
# the size of one state. Writes the table of bench/README.md between its markers.
# Usage: bash bench/run_vtu_benchmark.sh [--coarse]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/harness/seatfe ] || { bash scripts/build.sh > /dev/null; }
body=${1:-}
work=$(mktemp -d)
machine="$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
run() {  # run NAME OPTIONS...: prints the solve time
  local name=$1
  shift
  ./build/harness/seatfe run --spa 0 $body --explicit --settle 0.01 --out "$work/$name" "$@" \
    > "$work/$name.log" 2>&1
  sed -n 's/.*solve \([0-9.]*\) s.*/\1/p' "$work/$name.log"
}
base=$(run none --no-vtu)
rows="$work/rows"
: > "$rows"
for f in ascii binary zlib; do
  t=$(run "$f" --vtu-format "$f")
  n=$(ls "$work/$f"/*.vtu | wc -l)
  size=$(du -b "$(ls "$work/$f"/*.vtu | tail -1)" | cut -f1)
  python3 -c "print('| %s | %s | %s | %d | %.2f | %.1f |' % ('$machine', '${body:-default body}', '$f', $n, ($t - $base) / $n, $size / 1e6))" >> "$rows"
done
python3 bench/update_table.py vtu "machine | body | --vtu-format | states | write time per state, s | MB per state" \
  "$rows" "The ParaView output: bash bench/run_vtu_benchmark.sh" \
  "The default body's states written by \`seatfe run\` in each \`--vtu-format\`: the time each state adds to the run (against \`--no-vtu\`) and the size of one state."
rm -rf "$work"
