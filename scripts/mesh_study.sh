#!/usr/bin/env bash
# The mesh study of the seated body (study.md ST-9): one configuration at three or more body
# mesh densities (about three times the elements each), every measure of the frame, and the
# differences from the finest, written to out/mesh_study/SPA*_elform*/table.md. The mesh is
# graded towards the seat, so the element count grows more slowly than the nominal density:
# 0.04, 0.2 and 1 give about three times the elements each (the table lists the counts). A few
# minutes per run on a 2-core machine. With --coarse the family is the coarse body's (its
# densities default to 1, 3 and 9: from 15k to about the default body's element count), in
# out/mesh_study/SPA*_elform*_coarse. Usage:
#   bash scripts/mesh_study.sh [--spa DEG] [--elform 10|13] [--coarse] [--densities "0.04 0.2 1"]
set -euo pipefail
cd "$(dirname "$0")/.."
spa=0
elform=10
densities=""
coarse=()
while [ $# -gt 0 ]; do
  case "$1" in
    --spa) spa=$2; shift 2 ;;
    --elform) elform=$2; shift 2 ;;
    --densities) densities=$2; shift 2 ;;
    --coarse) coarse=(--coarse); shift ;;
    *) echo "mesh_study: unknown option $1" >&2; exit 1 ;;
  esac
done
[ -x build/harness/seatfe ] || bash scripts/build.sh
if [ -z "$densities" ]; then
  if [ ${#coarse[@]} -gt 0 ]; then densities="1 3 9"; else densities="0.04 0.2 1"; fi
fi
root=out/mesh_study/SPA${spa}_elform${elform}${coarse:+_coarse}
mkdir -p "$root"
# the calibration file with the flesh element chosen (every other value as tuned)
cal="$root/calibration.toml"
sed "s/^\[flesh\]/[flesh]\nelform = $elform/" data/calibration/seatfe_calibration.toml > "$cal"
for d in $densities; do
  out="$root/d$d"
  if [ ! -f "$out/done" ]; then
    # a run whose solver fails (exit 3: its outputs are the settled state's) stays in the
    # table as failed, not compared
    ./build/harness/seatfe run --spa "$spa" "${coarse[@]}" --mesh-density "$d" \
      --calibration "$cal" --no-vtu --out "$out" > "$out.log" 2>&1 ||
      echo "mesh_study: density $d failed (see $out.log)" >&2
    touch "$out/done"
  fi
done
python3 - "$root" $densities <<'PY'
import json, re, sys, glob, os
root, dens = sys.argv[1], sys.argv[2:]
rows, failed = [], []
for d in dens:
    log = open(os.path.join(root, "d" + d + ".log")).read()
    m = re.search(r"model: (\d+) elements", log)
    t = re.search(r"solve ([0-9.]+) s", log)
    f = glob.glob(os.path.join(root, "d" + d, "*.json"))
    why = re.search(r"solver failure: (.*)", log)
    if why or not f:  # no equilibrium to compare: the run's own message says why
        failed.append("density %s (%s elements): %s" % (
            d, m.group(1) if m else "?", why.group(1) if why else "no frame written"))
        continue
    rows.append((d, int(m.group(1)) if m else 0, float(t.group(1)) if t else 0.0,
                 json.load(open(f[0]))))
if not rows:
    sys.exit("mesh_study: no density reached its equilibrium:\n" + "\n".join(failed))
keys = ["Fx_SB_G", "Fz_SB_G", "Fx_SP_G", "Fz_SP_G", "Fx_FS_G", "Fz_FS_G"]
mets = ["CA_SP_mm2", "PP_SP_kPa", "MP_SP_kPa", "P_I_pct", "P_II_pct", "P_III_pct", "P_IV_pct",
        "CA_SB_mm2", "PP_SB_kPa", "MP_SB_kPa", "ROI20_R_pct", "ROI50_R_pct"]
fin = rows[-1][3]
out = ["| measure | " + " | ".join("density %s" % r[0] for r in rows) + " |",
       "| --- |" + " --- |" * len(rows),
       "| elements | " + " | ".join(str(r[1]) for r in rows) + " |",
       "| solve time, s | " + " | ".join("%.0f" % r[2] for r in rows) + " |"]
for k in keys:
    ref = fin["forces"][k]
    out.append("| %s, N | " % k + " | ".join(
        "%.1f (%+.1f)" % (r[3]["forces"][k], r[3]["forces"][k] - ref) for r in rows) + " |")
for k in mets:
    ref = fin["metrics"][k]
    if k.endswith("_pct"):
        cells = ["%.1f (%+.1f)" % (r[3]["metrics"][k], r[3]["metrics"][k] - ref) for r in rows]
    else:
        cells = ["%.4g (%+.1f %%)" % (r[3]["metrics"][k], 100 * (r[3]["metrics"][k] / ref - 1))
                 for r in rows]
    out.append("| %s | " % k + " | ".join(cells) + " |")
text = "\n".join(out) + "\n\n(in brackets: the difference from the finest; points for the shares " \
       "and R, per cent for the rest)\n"
for line in failed:
    text += "\nNot compared, the Newton phase failed: %s\n" % line
open(os.path.join(root, "table.md"), "w").write(text)
print(text)
PY
