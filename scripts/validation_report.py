#!/usr/bin/env python3
"""Writes the validation report (docs/validation.md and its figures) from the frames of
`bash scripts/validate.sh`, the measured tables of data/experiments, and where present the mesh
study (scripts/mesh_study.sh) and the sensitivity study (scripts/sensitivity.sh).

usage: validation_report.py --runs DIR --out REPORT.md [--mesh TABLE.md] [--sensitivity RUNS.json]
                            [--machine TEXT]

DIR holds one folder per scenario (SPA0, SPA5, SPA10, SPA15) with the frame JSON `seatfe run`
wrote and its log beside it (DIR/SPA0.log). Figures go to a folder named after the report
(docs/validation/ for docs/validation.md). Needs numpy and matplotlib (the project's .venv).
"""
import argparse
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FORCES = ["Fx_SB_G", "Fz_SB_G", "Fx_SP_G", "Fz_SP_G", "Fx_FS_G", "Fz_FS_G",
          "Fx_SB_L", "Fz_SB_L", "Fx_SP_L", "Fz_SP_L", "Sum_Fx", "Sum_Fz"]
PRESSURE = ["CA_SB_mm2", "PP_SB_kPa", "MP_SB_kPa", "CA_SP_mm2", "PP_SP_kPa", "MP_SP_kPa",
            "P_I_pct", "P_II_pct", "P_III_pct", "P_IV_pct"]
TISSUE = ["ROI20_T_loaded_mm", "ROI20_R_pct", "ROI50_T_loaded_mm", "ROI50_R_pct"]
CONFIGS = ["SPA0", "SPA5", "SPA10", "SPA15"]
MEASURED = ["SPA0", "SPA10"]


def read_measured(folder):
    """The experiment's tables: {config: {quantity: value}}."""
    out = {}
    for name in ("experiment_forces.csv", "experiment_pressure.csv"):
        with open(os.path.join(folder, name)) as f:
            for row in csv.DictReader(f):
                d = out.setdefault(row["config"], {})
                for k, v in row.items():
                    if k != "config":
                        d[k] = float(v)
    return out


def read_runs(folder):
    """{config: (frame, log text)} for the scenarios that ran."""
    runs = {}
    for c in CONFIGS:
        frames = glob.glob(os.path.join(folder, c, "*.json"))
        if not frames:
            continue
        frame = json.load(open(frames[0]))
        log_path = os.path.join(folder, c + ".log")
        log = open(log_path).read() if os.path.exists(log_path) else ""
        runs[c] = (frame, log)
    return runs


def value(frame, key):
    if key in frame["forces"]:
        return frame["forces"][key]
    return frame["metrics"].get(key)


def comparison_table(frame, exp):
    rows = ["| quantity | Exp | Sim | D | D % |", "| --- | --- | --- | --- | --- |"]
    for k in FORCES + PRESSURE:
        if k not in exp:
            continue
        s, e = value(frame, k), exp[k]
        pct = "%+.1f" % (100.0 * (s - e) / abs(e)) if e != 0 else ""
        fmt = "%.0f" if k.startswith("CA_") else "%.1f"
        rows.append("| %s | %s | %s | %s | %s |" % (k, fmt % e, fmt % s, fmt % (s - e), pct))
    return rows


def mean_abs(frame, exp, axis):
    keys = ["F%s_%s_G" % (axis, s) for s in ("SB", "SP", "FS")]
    return sum(abs(value(frame, k) - exp[k]) for k in keys) / 3.0


def log_figure(log, pattern, cast=float):
    m = re.search(pattern, log)
    return cast(m.group(1)) if m else None


def angle_plots(runs, measured, figdir, rel):
    """Every force and pressure measure against SPA, with the measured points."""
    spa = [float(c[3:]) for c in CONFIGS if c in runs]
    cfgs = [c for c in CONFIGS if c in runs]
    figs = []
    for title, keys, name in (("Support forces (global frame), N", FORCES[:6], "forces"),
                              ("Support forces (local frames), N", FORCES[6:10], "forces_local"),
                              ("Pressure metrics", PRESSURE, "pressure"),
                              ("Tissue under the ischial tuberosities", TISSUE, "tissue")):
        n = len(keys)
        cols = 3 if n > 4 else 2
        rows = (n + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.9 * rows), squeeze=False)
        for ax, k in zip(axes.flat, keys):
            ax.plot(spa, [value(runs[c][0], k) for c in cfgs], "o-", label="seatfe")
            mx = [float(c[3:]) for c in MEASURED if k in measured.get(c, {})]
            my = [measured[c][k] for c in MEASURED if k in measured.get(c, {})]
            if mx:
                ax.plot(mx, my, "ks", label="experiment")
            ax.set_title(k, fontsize=9)
            ax.set_xlabel("seat pan angle SPA, deg", fontsize=8)
            ax.set_xticks([0, 5, 10, 15])
            ax.tick_params(labelsize=8)
            ax.grid(alpha=0.3)
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        axes.flat[0].legend(fontsize=7)
        figs.append((title, save_figure(fig, title + " against the seat pan angle (SP2BA 100 deg)",
                                        figdir, rel, name)))
    return figs


def map_array(m):
    return np.array(m["kPa"], dtype=float).reshape(m["rows"], m["cols"])


def map_figure(runs, support, figdir, rel):
    """The simulated maps of one support, mm scale, the seat's front (or top) marked."""
    cfgs = [c for c in CONFIGS if c in runs]
    fig, axes = plt.subplots(1, len(cfgs), figsize=(3.3 * len(cfgs), 3.6), squeeze=False)
    top = max(map_array(runs[c][0]["maps"][support]).max() for c in cfgs)
    im = None
    for ax, c in zip(axes.flat, cfgs):
        m = runs[c][0]["maps"][support]
        a = map_array(m)
        a[a < runs[c][0]["threshold_kPa"]] = np.nan
        L = m["rows"] * m["pitch_mm"]
        W = m["cols"] * m["pitch_mm"]
        # rows along the support's local x (row 0 at the rear or bottom edge), columns along y
        im = ax.imshow(a, origin="lower", extent=[-W / 2, W / 2, 0, L], cmap="jet", vmin=0,
                       vmax=top)
        ax.set_title("%s %s" % (c, support), fontsize=9)
        ax.set_xlabel("lateral, mm", fontsize=8)
        ax.set_ylabel("from the %s edge, mm" % ("rear" if support == "SP" else "bottom"),
                      fontsize=8)
        ax.tick_params(labelsize=7)
        ax.text(0, L * 0.97, "front" if support == "SP" else "top", ha="center", va="top",
                fontsize=8, color="k")
        ax.text(0, L * 0.02, "rear" if support == "SP" else "bottom", ha="center",
                va="bottom", fontsize=8, color="k")
    fig.colorbar(im, ax=list(axes.flat), shrink=0.8, label="kPa")
    path = os.path.join(figdir, "maps_%s.png" % support)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.join(rel, "maps_%s.png" % support)


def ischial_peaks(frame):
    """The two largest local maxima of the seat-pan map in its rear half, one on each side of
    the centre line: their lateral distance (mm) and their pressures."""
    m = frame["maps"]["SP"]
    a = map_array(m)
    rows, cols, p = m["rows"], m["cols"], m["pitch_mm"]
    rear = a[: rows // 2]
    peaks = []
    for half in (slice(0, cols // 2), slice(cols // 2, cols)):
        sub = rear[:, half]
        i, j = np.unravel_index(np.argmax(sub), sub.shape)
        peaks.append((i, j + half.start, sub[i, j]))
    (_, j0, p0), (_, j1, p1) = peaks
    # a peak per side is two peaks only if the map dips between them
    lo = min(j0, j1)
    hi = max(j0, j1)
    row = max(peaks[0][0], peaks[1][0])
    between = a[min(peaks[0][0], peaks[1][0]) : row + 1, lo : hi + 1].min(axis=0)
    dip = between.min() / min(p0, p1) if min(p0, p1) > 0 else 1.0
    return abs(j1 - j0) * p, p0, p1, dip


def save_figure(fig, title, figdir, rel, name):
    """Titles, lays out and writes fig as figdir/name.png; its path relative to the report."""
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, name + ".png"), dpi=90)
    plt.close(fig)
    return os.path.join(rel, name + ".png")


def tornado(sens, figdir, rel):
    """Change of each key measure for each parameter move, against the base run."""
    base = sens["base"]
    keys = ["CA_SP_mm2", "PP_SP_kPa", "MP_SP_kPa", "Fz_FS_G", "Fx_SB_G", "ROI20_R_pct"]
    names = [n for n in sens if n != "base"]
    fig, axes = plt.subplots(1, len(keys), figsize=(3.0 * len(keys), 0.32 * len(names) + 1.5),
                             sharey=True)
    for ax, k in zip(axes, keys):
        b = value(base, k)
        d = [100.0 * (value(sens[n], k) - b) / abs(b) for n in names]
        order = range(len(names))
        ax.barh(list(order), d, color=["tab:red" if x > 0 else "tab:blue" for x in d])
        ax.axvline(0, color="k", lw=0.8)
        ax.set_title(k + ", %", fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(names)))
    axes[0].set_yticklabels([sens[n]["what"] for n in names], fontsize=7)
    return save_figure(fig, "Sensitivity: change from the base run, %", figdir, rel, "sensitivity")


def mesh_runs(table):
    """The mesh study's runs beside its table.md: [(elements, frame)] by element count, those
    whose solver failed (their frame the settled state's) left out as the table leaves them."""
    root = os.path.dirname(table)
    runs = []
    for log_path in glob.glob(os.path.join(root, "d*.log")):
        frames = glob.glob(os.path.join(log_path[:-4], "*.json"))
        log = open(log_path).read()
        n = log_figure(log, r"model: (\d+) elements", int)
        if frames and n and "solver failure" not in log:
            runs.append((n, json.load(open(frames[0]))))
    return sorted(runs, key=lambda r: r[0])


def mesh_figure(table, figdir, rel, default_elements=None):
    """Each measure's difference from the finest mesh against the element count (ST-9), with
    the study's criterion (2 N for the forces, 2 % for areas and pressures, 2 points for R) and
    the report's default body's element count."""
    criterion = 2.0
    runs = mesh_runs(table)
    if len(runs) < 2:
        return None
    n = [r[0] for r in runs]
    fin = runs[-1][1]
    panels = (("global forces, N (criterion 2 N)", FORCES[:6], False),
              ("seat pan pressure, % (criterion 2 %)", ["CA_SP_mm2", "PP_SP_kPa", "MP_SP_kPa"],
               True),
              ("backrest pressure, % (criterion 2 %)", ["CA_SB_mm2", "PP_SB_kPa", "MP_SB_kPa"],
               True),
              ("tissue R, points (criterion 2)", ["ROI20_R_pct", "ROI50_R_pct"], False))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.0 * len(panels), 3.2))
    for ax, (title, keys, relative) in zip(axes, panels):
        for k in keys:
            f = value(fin, k)
            d = [(value(r[1], k) - f) * (100.0 / abs(f) if relative else 1.0) for r in runs]
            ax.plot(n, d, "o-", label=k)
        ax.axhspan(-criterion, criterion, color="tab:green", alpha=0.12)
        if default_elements:
            ax.axvline(default_elements, color="k", ls=":", lw=1.0, label="default body")
        ax.set_xscale("log")
        ax.set_xlabel("elements (body and seat)", fontsize=8)
        ax.set_title(title, fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    return save_figure(fig, "Mesh study: difference from the finest mesh (SPA0)", figdir, rel,
                       "mesh_study")


def sensitivity_table(sens):
    base = sens["base"]
    keys = ["CA_SP_mm2", "PP_SP_kPa", "MP_SP_kPa", "P_IV_pct", "CA_SB_mm2", "Fz_SP_G",
            "Fx_SB_G", "Fz_FS_G", "ROI20_R_pct"]
    rows = ["| change | " + " | ".join(keys) + " |", "| --- |" + " --- |" * len(keys),
            "| base (values) | " + " | ".join("%.4g" % value(base, k) for k in keys) + " |"]
    for n, r in sens.items():
        if n == "base":
            continue
        cells = []
        for k in keys:
            d = value(r, k) - value(base, k)
            cells.append("%+.1f %%" % (100.0 * d / abs(value(base, k)))
                         if k.endswith(("mm2", "kPa")) else "%+.1f" % d)
        rows.append("| %s | %s |" % (r["what"], " | ".join(cells)))
    return rows


def threshold_rows(frame):
    """Contact area, peak and mean pressure of the seat-pan map at other thresholds."""
    m = frame["maps"]["SP"]
    a = map_array(m)
    cell = m["pitch_mm"] ** 2
    rows = []
    for thr in (0.35, frame["threshold_kPa"], 1.4):
        on = a[a >= thr]
        rows.append("| %.2f | %.0f | %.2f | %.2f |" % (thr, on.size * cell, on.max(), on.mean()))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--experiments", default="data/experiments")
    ap.add_argument("--mesh", help="the mesh study's table.md")
    ap.add_argument("--sensitivity", help="the sensitivity study's runs.json")
    ap.add_argument("--machine", default="")
    a = ap.parse_args()
    measured = read_measured(a.experiments)
    runs = read_runs(a.runs)
    missing = [c for c in MEASURED if c not in runs]
    if missing:
        sys.exit("validation_report: no frame of %s in %s" % (", ".join(missing), a.runs))
    base = os.path.splitext(a.out)[0]
    figdir = base
    rel = os.path.basename(base)
    os.makedirs(figdir, exist_ok=True)
    L = ["# Validation report", "",
         "Written by `bash scripts/validate.sh` (scripts/validation_report.py) from the runs of "
         "the default body on the four configurations of the reference experiment "
         "(docs/reference/experiment.md), seat pan angle SPA 0, 5, 10 and 15 degrees at SP2BA "
         "100 degrees, by the default path (the explicit settle, then Newton's method to the "
         "static equilibrium; docs/theory/study.md ST-2) with the calibration of "
         "data/calibration/seatfe_calibration.toml (tuned on SPA0 and SPA10 only, "
         "docs/calibration.md)." + (" Machine: %s." % a.machine if a.machine else ""), ""]
    L += ["## Summary", "",
          "| | " + " | ".join(c for c in CONFIGS if c in runs) + " |",
          "| --- |" + " --- |" * len(runs)]
    def row(label, f):
        L.append("| %s | %s |" % (label, " | ".join(f(c) for c in CONFIGS if c in runs)))
    row("measured", lambda c: "yes" if c in measured else "no (a prediction)")
    row("mean \\|D\\| horizontal / vertical, N (reference model 22.3 / 15.5)",
        lambda c: "%.1f / %.1f" % (mean_abs(runs[c][0], measured[c], "x"),
                                  mean_abs(runs[c][0], measured[c], "z"))
        if c in measured else "")
    row("Sum_Fx / Sum_Fz, N", lambda c: "%.2f / %.2f" % (runs[c][0]["forces"]["Sum_Fx"],
                                                       runs[c][0]["forces"]["Sum_Fz"]))
    row("ROI20 R, % (upright MRI 60.2-74.7)", lambda c: "%.1f" % runs[c][0]["metrics"]["ROI20_R_pct"])
    row("foot support raise by the rule, mm",
        lambda c: "%.1f" % (log_figure(runs[c][1], r"foot support: raised ([-0-9.]+) mm") or float("nan")))
    row("Newton iterations", lambda c: "%s" % (log_figure(runs[c][1], r"(\d+) Newton iterations", int)))
    row("time: build / solve, s", lambda c: "%s / %s" % (
        log_figure(runs[c][1], r"build and mesh ([0-9.]+) s"), log_figure(runs[c][1], r"solve ([0-9.]+) s")))
    L.append("")
    L += ["## Change from SPA0 to SPA10", "",
          "| force | experiment | seatfe | same direction | miss, N |", "| --- | --- | --- | --- | --- |"]
    a0, a10 = runs["SPA0"][0], runs["SPA10"][0]
    for k in FORCES[:6]:
        de = measured["SPA10"][k] - measured["SPA0"][k]
        ds = value(a10, k) - value(a0, k)
        L.append("| %s | %+.1f | %+.1f | %s | %.1f |" % (k, de, ds, "yes" if de * ds > 0 else "no",
                                                     abs(ds - de)))
    L.append("")
    for c in MEASURED:
        L += ["## %s against the experiment" % c, ""] + comparison_table(runs[c][0], measured[c]) + [""]
    preds = [c for c in CONFIGS if c in runs and c not in measured]
    if preds:
        L += ["## Predictions (no measurement in the project: shown, never tuned on)", "",
              "| quantity | " + " | ".join(preds) + " |", "| --- |" + " --- |" * len(preds)]
        for k in FORCES + PRESSURE + TISSUE:
            L.append("| %s | %s |" % (k, " | ".join("%.4g" % value(runs[c][0], k) for c in preds)))
        L.append("")
    L += ["## Measures against the seat pan angle", ""]
    for title, path in angle_plots(runs, measured, figdir, rel):
        L += ["![%s](%s)" % (title, path), ""]
    L += ["## Pressure maps", "",
          "Simulated maps, uncorrected, sensors under the %.1f kPa threshold blank; rows along "
          "the support (the seat pan's rear edge at 0, the backrest's bottom edge at 0)." %
          a0["threshold_kPa"], "",
          "![seat pan maps](%s)" % map_figure(runs, "SP", figdir, rel), "",
          "![backrest maps](%s)" % map_figure(runs, "SB", figdir, rel), ""]
    L += ["### The ischial peaks", "",
          "The largest pressure in the rear half of the seat-pan map on each side of the centre "
          "line; the dip is the lowest pressure between them over the smaller peak (under 1: "
          "two separate peaks). The subject's ischial tuberosities are %s mm apart in the "
          "model (its pelvis, docs/theory/body.md)." % (
              log_figure(runs["SPA0"][1], r"IT apexes ([0-9.]+) mm apart") or "?"), "",
          "| configuration | peaks apart, mm | left / right peak, kPa | dip |", "| --- | --- | --- | --- |"]
    for c in CONFIGS:
        if c in runs:
            d, p0, p1, dip = ischial_peaks(runs[c][0])
            L.append("| %s | %.1f | %.1f / %.1f | %.2f |" % (c, d, p0, p1, dip))
    L += ["", "### The pressure threshold", "",
          "SPA0's seat-pan map counted at other thresholds (the mats' stated range starts at "
          "1.4 kPa):", "", "| threshold, kPa | CA_SP, mm2 | PP_SP, kPa | MP_SP, kPa |",
          "| --- | --- | --- | --- |"] + threshold_rows(a0) + [""]
    if a.mesh and os.path.exists(a.mesh):
        family = ("the coarse body's family, `bash scripts/mesh_study.sh --coarse`"
                  if "_coarse" in a.mesh else "`bash scripts/mesh_study.sh`")
        L += ["## Mesh study", "", "From %s (docs/theory/study.md ST-9), SPA0:" % family, ""]
        L += open(a.mesh).read().strip().splitlines() + [""]
        default_n = log_figure(runs["SPA0"][1], r"model: (\d+) elements", int) \
            if "SPA0" in runs else None
        fig = mesh_figure(a.mesh, figdir, rel, default_n)
        if fig:
            L += ["![mesh study](%s)" % fig, ""]
    else:
        L += ["## Mesh study", "", "Not run for this report (`bash scripts/mesh_study.sh`).", ""]
    if a.sensitivity and os.path.exists(a.sensitivity):
        sens = json.load(open(a.sensitivity))
        L += ["## Sensitivity", "",
              "From `bash scripts/sensitivity.sh` (docs/theory/study.md ST-11): one configuration, "
              "each parameter moved by the stated amount, the change of each measure from the "
              "base run (forces and points in N and percentage points, areas and pressures in %).",
              "", "![sensitivity](%s)" % tornado(sens, figdir, rel), ""] + sensitivity_table(sens) + [""]
    else:
        L += ["## Sensitivity", "", "Not run for this report (`bash scripts/sensitivity.sh`).", ""]
    with open(a.out, "w") as f:
        f.write("\n".join(L))
    print("validation_report: wrote %s and %s/" % (a.out, figdir))


if __name__ == "__main__":
    main()
