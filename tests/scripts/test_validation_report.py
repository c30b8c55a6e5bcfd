#!/usr/bin/env python3
"""scripts/validation_report.py on synthetic frames: the comparison tables and the changes
from SPA0 to SPA10 against values computed here from the same inputs, and the ischial peaks of
a map with two pressure blobs a known distance apart (and of one with a single blob).
usage: test_validation_report.py REPO_ROOT WORK_DIR"""
import csv
import json
import math
import os
import re
import subprocess
import sys

root, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
exp = {}
for name in ("experiment_forces.csv", "experiment_pressure.csv"):
    with open(os.path.join(root, "data/experiments", name)) as f:
        for row in csv.DictReader(f):
            exp.setdefault(row["config"], {}).update(
                {k: float(v) for k, v in row.items() if k != "config"})


def blob_map(centres_mm, sigma=20.0, peak=14.0):
    rows = cols = 48
    p = 12.7
    vals = []
    for r in range(rows):
        for c in range(cols):
            x, y = (r + 0.5) * p, (c + 0.5) * p - cols * p / 2
            vals.append(sum(peak * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * sigma ** 2))
                            for cx, cy in centres_mm))
    return {"rows": rows, "cols": cols, "pitch_mm": p, "kPa": vals}


def frame(cfg, shift, centres):
    e = exp[cfg]
    forces = {k: e[k] + shift for k in ("Fx_SB_G", "Fz_SB_G", "Fx_SP_G", "Fz_SP_G", "Fx_FS_G",
                                        "Fz_FS_G", "Fx_SB_L", "Fz_SB_L", "Fx_SP_L", "Fz_SP_L")}
    forces.update({"Sum_Fx": 0.0, "Sum_Fz": 0.0})
    metrics = {k: e[k] * 1.1 for k in ("CA_SB_mm2", "PP_SB_kPa", "MP_SB_kPa", "CA_SP_mm2",
                                      "PP_SP_kPa", "MP_SP_kPa", "P_I_pct", "P_II_pct",
                                      "P_III_pct", "P_IV_pct")}
    metrics.update({"ROI20_T_loaded_mm": 20.0, "ROI20_R_pct": 65.0, "ROI50_T_loaded_mm": 40.0,
                    "ROI50_R_pct": 60.0})
    return {"forces": forces, "metrics": metrics, "threshold_kPa": 0.7,
            "maps": {"SP": blob_map(centres), "SB": blob_map([(300.0, 0.0)])}}


runs = os.path.join(work, "runs")
two = [(150.0, -57.0), (150.0, 57.0)]
for cfg, shift, centres in (("SPA0", 2.0, two), ("SPA10", -3.0, [(150.0, 0.0)])):
    os.makedirs(os.path.join(runs, cfg), exist_ok=True)
    json.dump(frame(cfg, shift, centres), open(os.path.join(runs, cfg, cfg + ".json"), "w"))
    open(os.path.join(runs, cfg + ".log"), "w").write(
        "  seat pan length 441.8 mm; IT apexes 114.0 mm apart\n"
        "  foot support: raised 20.0 mm in the settle\n  static equilibrium in 9.0 s: 50 Newton "
        "iterations\n  time: build and mesh 2.0 s, solve 30.0 s\n")
report = os.path.join(work, "report.md")
subprocess.run([sys.executable, os.path.join(root, "scripts/validation_report.py"), "--runs", runs,
                "--out", report, "--experiments", os.path.join(root, "data/experiments")],
               check=True)
text = open(report).read()
fail = []
# each force's change: seatfe's is the measured one shifted by -3 - 2 = -5 N
for k in ("Fx_SB_G", "Fz_SB_G", "Fx_SP_G", "Fz_SP_G", "Fx_FS_G", "Fz_FS_G"):
    de = exp["SPA10"][k] - exp["SPA0"][k]
    m = re.search(r"\| %s \| ([-+0-9.]+) \| ([-+0-9.]+) \| (yes|no) \| ([0-9.]+) \|" % k, text)
    if not m:
        fail.append("no change row for " + k)
        continue
    if abs(float(m.group(1)) - de) > 0.051 or abs(float(m.group(2)) - (de - 5.0)) > 0.051:
        fail.append("%s change %s / %s, expected %.1f / %.1f" % (k, m.group(1), m.group(2), de, de - 5))
    if abs(float(m.group(4)) - 5.0) > 0.051:
        fail.append("%s miss %s, expected 5.0" % (k, m.group(4)))
# SPA0's table: D = +2 N on every force, +10 % on the metrics
m = re.search(r"\| Fz_SP_G \| -697.0 \| -695.0 \| 2.0 \| ([-+0-9.]+) \|", text)
if not m:
    fail.append("SPA0's Fz_SP_G row is not Exp -697.0, Sim -695.0, D 2.0")
m = re.search(r"\| CA_SP_mm2 \| 168225 \| 185048 \| 16823 \| \+10.0 \|", text)
if not m:
    fail.append("SPA0's CA_SP_mm2 row is not +10 %")
# the ischial peaks: two blobs 114 mm apart resolve within a sensor pitch; one blob does not
rows = re.findall(r"\| (SPA0|SPA10) \| ([0-9.]+) \| ([0-9.]+) / ([0-9.]+) \| ([0-9.]+) \|", text)
peaks = {r[0]: r for r in rows}
if "SPA0" not in peaks or abs(float(peaks["SPA0"][1]) - 114.0) > 12.7:
    fail.append("SPA0's two peaks not 114 mm apart: %s" % (peaks.get("SPA0"),))
elif float(peaks["SPA0"][4]) > 0.8:
    fail.append("SPA0's two peaks have no dip between them: %s" % (peaks["SPA0"],))
if "SPA10" not in peaks or float(peaks["SPA10"][4]) < 0.95:
    fail.append("SPA10's single blob taken for two peaks: %s" % (peaks.get("SPA10"),))
for fig in ("forces.png", "pressure.png", "maps_SP.png", "maps_SB.png", "tissue.png"):
    if not os.path.getsize(os.path.join(work, "report", fig)) > 1000:
        fail.append("no figure " + fig)
if fail:
    print("\n".join(fail))
    sys.exit(1)
print("validation report: tables, changes, peaks and figures as expected")
