#!/usr/bin/env bash
# The sensitivity study of the seated body (study.md ST-11): one configuration (default SPA0)
# on the coarse body with each candidate parameter moved by a stated amount, every measure of
# the frame, written to out/sensitivity/SPA<spa>/runs.json for scripts/validation_report.py
# (its table and tornado chart). About a minute per run on a 2-core machine, 25 runs. A run
# already done is kept (delete the folder to start again). Usage:
#   bash scripts/sensitivity.sh [--spa DEG] [--full]   (--full: the default body, not coarse)
set -euo pipefail
cd "$(dirname "$0")/.."
spa=0
body=--coarse
while [ $# -gt 0 ]; do
  case "$1" in
    --spa) spa=$2; shift 2 ;;
    --full) body=""; shift ;;
    *) echo "sensitivity: unknown option $1" >&2; exit 1 ;;
  esac
done
[ -x build/harness/seatfe ] || bash scripts/build.sh
root=out/sensitivity/SPA${spa}${body:+_coarse}
mkdir -p "$root"
cal=data/calibration/seatfe_calibration.toml
scn=data/scenarios/SPA${spa}.toml
[ -f "$scn" ] || { echo "sensitivity: no scenario $scn" >&2; exit 1; }
# a calibration file with one key set (added to its section, or replacing the key's line)
calib() {  # calib NAME SECTION KEY VALUE
  local f="$root/$1.toml"
  if grep -q "^$3 = " "$cal"; then
    sed "s|^$3 = .*|$3 = $4|" "$cal" > "$f"
  else
    sed "s|^\[$2\]|[$2]\n$3 = $4|" "$cal" > "$f"
  fi
  echo "$f"
}
run() {  # run NAME SCENARIO [options...]
  local name=$1 s=$2
  shift 2
  if [ ! -f "$root/$name/done" ]; then
    ./build/harness/seatfe run "$s" $body --no-vtu --out "$root/$name" "$@" > "$root/$name.log" 2>&1 ||
      echo "sensitivity: $name failed (see $root/$name.log)" >&2
    touch "$root/$name/done"
  fi
}
c10=$(sed -n 's/^c10_mpa = //p' "$cal")
girth=$(sed -n 's/^thigh_girth_scale = //p' "$cal")
run base "$scn"
run c10_low "$scn" --calibration "$(calib c10_low flesh c10_mpa "$(python3 -c "print($c10*0.75)")")"
run c10_high "$scn" --calibration "$(calib c10_high flesh c10_mpa "$(python3 -c "print($c10*1.25)")")"
run elform13 "$scn" --calibration "$(calib elform13 flesh elform 13)"
run skin_none "$scn" --skin 0
run skin_2mm "$scn" --skin 2
run mesh_half "$scn" --mesh-density 0.5
run mesh_double "$scn" --mesh-density 2
run pan_friction_low "$scn" --calibration "$(calib pan_friction_low friction seat_pan 0.1)"
run pan_friction_high "$scn" --calibration "$(calib pan_friction_high friction seat_pan 0.2)"
run foot_friction_low "$scn" --calibration "$(calib foot_friction_low friction foot_support 0.08)"
run foot_friction_ref "$scn" --calibration "$(calib foot_friction_ref friction foot_support 0.4)"
run back_friction_low "$scn" --calibration "$(calib back_friction_low friction backrest 0.1)"
run back_friction_high "$scn" --calibration "$(calib back_friction_high friction backrest 0.3)"
run setback_none "$scn" --calibration "$(calib setback_none body lumbar_setback_mm 0)"
run setback_40 "$scn" --calibration "$(calib setback_40 body lumbar_setback_mm 40)"
run hips_stiff "$scn" --calibration "$(calib hips_stiff joints hip_k_rot_nmm 60000)"
run spine_bd6 "$scn" --calibration "$(calib spine_bd6 joints spine_k_rot_nmm 100000)"
run spine_stiff "$scn" --calibration "$(calib spine_stiff joints spine_k_rot_nmm 300000)"
run cavity "$scn" --calibration "$(calib cavity body abdominal_cavity true)"
run girth_low "$scn" --calibration "$(calib girth_low body thigh_girth_scale "$(python3 -c "print(round($girth-0.1,3))")")"
run girth_high "$scn" --calibration "$(calib girth_high body thigh_girth_scale "$(python3 -c "print(round($girth+0.1,3))")")"
run cleft_wide "$scn" --calibration "$(calib cleft_wide body cleft_blend_mm 25)"
run knee_10 "$scn" --calibration "$(calib knee_10 posture knee_angle_deg 10)"
run fixed_raise "$scn" --calibration "$(sed 's|^rule = .*|raise_mm = 45|' "$cal" > "$root/fixed_raise.toml"; echo "$root/fixed_raise.toml")"
back=$(sed -n '/^\[friction\]/,/^\[/s/^backrest = //p' "$cal")
pan=$(sed -n '/^\[friction\]/,/^\[/s/^seat_pan = //p' "$cal")
feet=$(sed -n '/^\[friction\]/,/^\[/s/^foot_support = //p' "$cal")
setback=$(sed -n 's/^lumbar_setback_mm = //p' "$cal")
hips=$(sed -n 's/^hip_k_rot_nmm = //p' "$cal")
spine=$(sed -n 's/^spine_k_rot_nmm = //p' "$cal")
cleft=$(sed -n 's/^cleft_blend_mm = //p' "$cal")
python3 - "$root" "$c10" "$girth" "${back:-0.1}" "${setback:-0}" "${hips:-60000}" "${cleft:-25}" "${pan:-0.1}" "${feet:-0.4}" "${spine:-100000}" <<'PY'
import glob, json, os, sys
root, c10, girth = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
back, setback, hips = float(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6]) / 1000
cleft, pan, feet = float(sys.argv[7]), float(sys.argv[8]), float(sys.argv[9])
spine = float(sys.argv[10]) / 1000
what = {
    "base": "the calibration as it is",
    "c10_low": "flesh C10 x 0.75 (%.5g MPa)" % (0.75 * c10),
    "c10_high": "flesh C10 x 1.25 (%.5g MPa)" % (1.25 * c10),
    "elform13": "flesh of nodal-pressure tetrahedra (ELFORM 13) instead of ELFORM 10",
    "skin_none": "no skin (1 mm by default)",
    "skin_2mm": "2 mm skin",
    "mesh_half": "body mesh density x 0.5",
    "mesh_double": "body mesh density x 2",
    "pan_friction_low": "seat pan friction 0.1, the reference model's (%.2g)" % pan,
    "pan_friction_high": "seat pan friction 0.2 (%.2g)" % pan,
    "foot_friction_low": "foot support friction 0.08 (%.2g)" % feet,
    "foot_friction_ref": "foot support friction 0.4, the reference model's (%.2g)" % feet,
    "back_friction_low": "backrest friction 0.1 (%.2g)" % back,
    "back_friction_high": "backrest friction 0.3 (%.2g)" % back,
    "setback_none": "no lumbar setback (%g mm)" % setback,
    "setback_40": "lumbar setback 40 mm (%g)" % setback,
    "hips_stiff": "hips 60 N m/rad (%g)" % hips,
    "spine_bd6": "spine 100 N m/rad, BD-6's (%g)" % spine,
    "spine_stiff": "spine 300 N m/rad (%g)" % spine,
    "cavity": "the abdominal cavity (none)",
    "girth_low": "thigh girth scale %.2f (%.2f)" % (girth - 0.1, girth),
    "girth_high": "thigh girth scale %.2f (%.2f)" % (girth + 0.1, girth),
    "cleft_wide": "gluteal cleft blended as the flesh, 25 mm (%g)" % cleft,
    "knee_10": "knee angle 10 degrees (0)",
    "fixed_raise": "foot support raised a fixed 45 mm (constraint wall) instead of the rule",
}
runs = {}
for name, text in what.items():
    f = glob.glob(os.path.join(root, name, "*.json"))
    if not f:
        print("sensitivity: no frame for", name, file=sys.stderr)
        continue
    fr = json.load(open(f[0]))
    log = open(os.path.join(root, name + ".log")).read()
    if "solver failure" in log:  # the outputs are the settled state's (seatfe run, exit 3)
        text += " [Newton phase failed: the settled state]"
    runs[name] = {"what": text, "forces": fr["forces"], "metrics": fr["metrics"],
                  "maps": fr["maps"], "threshold_kPa": fr["threshold_kPa"]}
json.dump(runs, open(os.path.join(root, "runs.json"), "w"))
print("sensitivity: %d runs in %s/runs.json" % (len(runs), root))
PY
