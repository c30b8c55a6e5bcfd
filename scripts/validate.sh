#!/usr/bin/env bash
# The validation program: the full default body on all four scenarios (SPA0 and SPA10 against
# their measurements, SPA5 and SPA15 blind), each table printed and the summary lines kept in
# out/validation.txt. About 4 minutes per configuration on a 2-core machine. Extra arguments
# go to every `seatfe run` (e.g. --coarse for a quick pass).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
: > out/validation.txt
for c in SPA0 SPA5 SPA10 SPA15; do
  ./build/harness/seatfe run "data/scenarios/$c.toml" --no-vtu "$@" | tee "out/$c.log" |
    grep -v '^transient' | grep -v '^  t [0-9.]* s:'
  { echo "== $c"; grep -E 'Sum_Fz|mean \|D\||ROI20_R_pct|time: build' "out/$c.log"; } >> out/validation.txt
done
cat out/validation.txt
