#!/usr/bin/env python3
"""Plot the crash study's results like the paper's figures 7-21.

    .venv/bin/python tools/plot_study.py RESULTS_DIR

Reads RESULTS_DIR/<id>.csv (ids: validation, case1..case5, as written by
`crashsim study --out RESULTS_DIR`) and, if present, RESULTS_DIR/summary.json, and writes
RESULTS_DIR/figures/figNN_<name>.png plus RESULTS_DIR/figures/index.md.

The time axis is the time after the impact. The impact time of a scenario is read from
summary.json (keys impact_time_s, impact_time, precrash_time_s or precrash_time of that
scenario) when it is there, else it is 0 s for `validation` and 1.5 s for the cases.
Figures whose scenario CSVs are all missing are skipped with a note (so a run with
`--only` works too); a figure with some of its cases missing is drawn with the others.

The injury-criteria figures (fig22-fig24) read the filtered channels of the ISO-MME data sets
RESULTS_DIR/isomme/<id>/ and the criteria of summary.json, both written by the master (the
filtering and the criteria are computed there, not here): the head acceleration (CFC 1000) with
the HIC15 window, the chest acceleration (CFC 180) with its 3 ms level, the criteria per case.
"""

import argparse
import csv
import json
import math
import os
import sys
import time as _time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

G = 9.81  # m/s², as in the master's summary
RAD2DEG = 180.0 / math.pi
DPI = 120
FIGSIZE = (7.0, 4.5)

CASES = ["case1", "case2", "case3", "case4", "case5"]
LABELS = {
    "validation": "Validation: free rolling, 16.1 m/s",
    "case1": "Case 1: free rolling",
    "case2": "Case 2: ABS",
    "case3": "Case 3: ABS + AS",
    "case4": "Case 4: ABS + AP",
    "case5": "Case 5: ABS + UP",
}
# One colour (and line style, so that nearly coincident curves stay distinguishable) per case.
STYLES = {
    "validation": dict(color="black", linestyle="-"),
    "case1": dict(color="tab:blue", linestyle="-"),
    "case2": dict(color="tab:orange", linestyle="--"),
    "case3": dict(color="tab:green", linestyle="-."),
    "case4": dict(color="tab:red", linestyle=":"),
    "case5": dict(color="tab:purple", linestyle=(0, (5, 1, 1, 1, 1, 1))),
}
DEFAULT_IMPACT = {"validation": 0.0, **{c: 1.5 for c in CASES}}
IMPACT_KEYS = ("impact_time_s", "impact_time", "precrash_time_s", "precrash_time")

# Time windows after impact (s).
WIN_CRASH = (-0.02, 0.20)  # crush and velocity: contact lasts ~0.08 s, then rebound
WIN_DECEL = (-0.02, 0.15)
WIN_PITCH = (-0.02, 0.30)  # peak pitch ~0.17-0.20 s
WIN_OCC = (-0.02, 0.35)  # occupant: belt loading ~0.08 s, head swing-back ~0.25 s


def col(name, scale=1.0, offset=0.0):
    return lambda c: scale * c[name] + offset


# (file stem, scenarios, column function, y label, title, window, caption)
FIGURES = [
    ("fig07_velocity", ["validation"], col("vehicle.v"),
     "Vehicle velocity (m/s)", "Fig. 7: vehicle velocity, validation run", WIN_CRASH,
     "Validation run (free rolling into the barrier at 16.1 m/s): vehicle velocity."),
    ("fig08_deformation", ["validation"], col("vehicle.crush"),
     "Front-end deformation (m)", "Fig. 8: front-end deformation, validation run", WIN_CRASH,
     "Validation run: front-end deformation (crush)."),
    ("fig09_deformation", CASES, col("vehicle.crush"),
     "Front-end deformation (m)", "Fig. 9: front-end deformation", WIN_CRASH,
     "Cases 1-5: front-end deformation (crush)."),
    ("fig10_deceleration", CASES, col("vehicle.a", -1.0 / G),
     "Vehicle deceleration (g)", "Fig. 10: vehicle deceleration", WIN_DECEL,
     "Cases 1-5: vehicle deceleration, -a/9.81."),
    ("fig11_pitch_angle", CASES, col("vehicle.theta", RAD2DEG),
     "Pitch angle θ (deg, + nose-down)", "Fig. 11: vehicle pitch angle", WIN_PITCH,
     "Cases 1-5: vehicle pitch angle θ (positive nose-down)."),
    ("fig12_pitch_acceleration", CASES, col("vehicle.theta_ddot"),
     "Pitch acceleration θ'' (rad/s²)", "Fig. 12: vehicle pitch acceleration", WIN_PITCH,
     "Cases 1-5: vehicle pitch acceleration θ''."),
    ("fig13_lower_body_displacement", CASES, col("occupant.lower_body_displacement"),
     "Lower-body displacement (m, rel. to vehicle)", "Fig. 13: occupant lower-body displacement",
     WIN_OCC, "Cases 1-5: occupant lower-body displacement relative to the vehicle, x1 - x."),
    ("fig14_lower_body_deceleration", CASES, col("occupant.x1_ddot", -1.0 / G),
     "Lower-body deceleration (g)", "Fig. 14: occupant lower-body deceleration", WIN_OCC,
     "Cases 1-5: occupant lower-body deceleration, -x1''/9.81."),
    ("fig15_theta2", CASES, col("occupant.theta2", RAD2DEG),
     "θ2 (deg)", "Fig. 15: middle-body (torso) rotation θ2", WIN_OCC,
     "Cases 1-5: middle-body (torso) rotation θ2."),
    ("fig16_theta2_acceleration", CASES, col("occupant.theta2_ddot"),
     "θ2'' (rad/s²)", "Fig. 16: middle-body angular acceleration θ2''", WIN_OCC,
     "Cases 1-5: middle-body angular acceleration θ2''."),
    ("fig17_theta3", CASES, col("occupant.theta3", RAD2DEG),
     "θ3 (deg)", "Fig. 17: upper-body (head/neck) rotation θ3", WIN_OCC,
     "Cases 1-5: upper-body (neck and head) rotation θ3."),
    ("fig18_theta3_acceleration", CASES, col("occupant.theta3_ddot"),
     "θ3'' (rad/s²)", "Fig. 18: upper-body angular acceleration θ3''", WIN_OCC,
     "Cases 1-5: upper-body angular acceleration θ3''."),
    ("fig19_relative_rotation", CASES, col("occupant.neck_angle", RAD2DEG),
     "θ3 − θ2 (deg)", "Fig. 19: neck relative rotation θ3 − θ2", WIN_OCC,
     "Cases 1-5: relative rotation of upper to middle body (neck angle), θ3 - θ2."),
    ("fig20_relative_acceleration", CASES, col("occupant.neck_angle_ddot"),
     "θ3'' − θ2'' (rad/s²)", "Fig. 20: neck relative angular acceleration", WIN_OCC,
     "Cases 1-5: relative angular acceleration θ3'' - θ2''."),
    ("fig21_head_displacement", CASES, col("occupant.head_displacement"),
     "Head displacement (m, rel. to vehicle)", "Fig. 21: occupant head displacement", WIN_OCC,
     "Cases 1-5: forward displacement of the head (upper-body CG) relative to the vehicle."),
]


def load_csv(path):
    """Return {column name: 1-D float array}."""
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    header = [h.strip() for h in header]
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError:  # empty fields, "nan", ...: slower but tolerant
        data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=float)
        data = np.atleast_2d(data)
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {len(header)} header names but {data.shape[1]} columns")
    return {name: data[:, i] for i, name in enumerate(header)}


G0 = 9.80665  # m/s², the criteria's g (crates criteria::G0)


def load_isomme(rdir, sid):
    """The channels of the ISO-MME data set RESULTS_DIR/isomme/<sid>/: {code: (t, values)}."""
    chdir = os.path.join(rdir, "isomme", sid, "Channel")
    out = {}
    if not os.path.isdir(chdir):
        return out
    for name in sorted(os.listdir(chdir)):
        stem, _, ext = name.rpartition(".")
        if stem != sid or not ext.isdigit():
            continue
        head, values = {}, []
        with open(os.path.join(chdir, name)) as f:
            for line in f:
                if not values and ":" in line:
                    k, _, v = line.partition(":")
                    head[k.strip()] = v.strip()
                elif line.strip():
                    values.append(float(line))
        dt = float(head["Sampling interval"])
        t0 = float(head.get("Time of first sample", 0.0))
        out[head["Channel code"]] = (t0 + dt * np.arange(len(values)), np.array(values))
    return out


def criteria_figures(rdir, figdir, summary):
    """fig22-fig24 (see the module doc); returns their index entries."""
    sids = [s for s in ["validation"] + CASES if s in summary and "hic15" in summary[s]]
    chans = {s: load_isomme(rdir, s) for s in sids}
    sids = [s for s in sids if chans[s]]
    if not sids:
        print("skip fig22-fig24: no criteria in summary.json or no isomme/<id>/ data sets")
        return []
    written = []
    ncol = 3
    nrow = (len(sids) + ncol - 1) // ncol
    for stem, code, key, ylabel, title, caption in [
        ("fig22_head_acceleration_hic15", "11HEAD0000H3ACRA", "hic15",
         "Head acceleration, CFC 1000 (g)", "Head resultant acceleration and HIC15 window",
         "head (upper-body CG) resultant acceleration, CFC 1000, with the HIC15 window"),
        ("fig23_chest_acceleration_3ms", "11CHST0000H3ACRC", "chest_3ms_g",
         "Chest acceleration, CFC 180 (g)", "Chest resultant acceleration and 3 ms level",
         "chest (middle-body CG) resultant acceleration, CFC 180, with the cumulative 3 ms "
         "level and the span above it"),
    ]:
        fig, axes = plt.subplots(nrow, ncol, figsize=(11.0, 3.2 * nrow), sharex=True,
                                 sharey=True, constrained_layout=True, squeeze=False)
        for ax, sid in zip(axes.flat, sids):
            t, y = chans[sid][code]
            crit = summary[sid][key]
            ax.plot(t, y / G0, **STYLES[sid])
            ax.axvspan(crit["t1"], crit["t2"], color="tab:red", alpha=0.2)
            if key == "hic15":
                label = f"HIC15 = {crit['value']:.1f}\n{1e3 * crit['t1']:.1f}-{1e3 * crit['t2']:.1f} ms"
            else:
                ax.axhline(crit["value"], color="tab:red", linewidth=1.0)
                label = f"3 ms: {crit['value']:.1f} g"
            ax.text(0.97, 0.95, label, transform=ax.transAxes, ha="right", va="top",
                    fontsize=9, bbox=dict(facecolor="white", alpha=0.8, edgecolor="none"))
            ax.set_title(LABELS[sid], fontsize=10)
            ax.set_xlim(0.0, t[-1])
        for ax in axes.flat[len(sids):]:
            ax.set_visible(False)
        for ax in axes[-1]:
            ax.set_xlabel("Time after impact (s)")
        for ax in axes[:, 0]:
            ax.set_ylabel(ylabel)
        fig.suptitle(title)
        fig.savefig(os.path.join(figdir, f"{stem}.png"), dpi=DPI)
        plt.close(fig)
        written.append((stem, caption, sids, []))
    keys = [("hic15", "HIC15"), ("hic36", "HIC36"), ("chest_3ms_g", "chest 3 ms (g)"),
            ("nij", "Nij (estimate)"), ("olc_g", "OLC (g)")]
    fig, axes = plt.subplots(1, len(keys), figsize=(13.0, 3.8), constrained_layout=True)
    x = np.arange(len(sids))
    for ax, (k, name) in zip(axes, keys):
        vals = [summary[s][k]["value"] if summary[s].get(k) else np.nan for s in sids]
        ax.bar(x, vals, color=[STYLES[s]["color"] for s in sids])
        ax.set_xticks(x, [s.replace("validation", "valid.") for s in sids], rotation=45)
        ax.set_title(name)
        ax.grid(axis="x", visible=False)
    fig.suptitle("Injury criteria per case (summary.json)")
    stem = "fig24_criteria_per_case"
    fig.savefig(os.path.join(figdir, f"{stem}.png"), dpi=DPI)
    plt.close(fig)
    written.append((stem, "the injury criteria of each case side by side", sids, []))
    return written


def impact_time(sid, summary):
    entry = summary.get(sid) if isinstance(summary, dict) else None
    if isinstance(entry, dict):
        for key in IMPACT_KEYS:
            v = entry.get(key)
            if isinstance(v, dict):
                v = v.get("value")
            if isinstance(v, (int, float)) and math.isfinite(v):
                return float(v), f"summary.json:{key}"
    return DEFAULT_IMPACT.get(sid, 0.0), "default"


def check_contact(sid, t_rel, c):
    """Warn when the first barrier contact in the CSV is far from the assumed impact time."""
    ic = c.get("vehicle.in_contact")
    if ic is None:
        return
    on = np.nonzero(ic > 0.5)[0]
    if len(on) == 0:
        print(f"note: {sid}: vehicle.in_contact is never set (no impact in the CSV?)")
        return
    t_on = t_rel[on[0]]
    if abs(t_on) > 0.0025:
        print(f"note: {sid}: first barrier contact at {t_on:+.4f} s after the assumed impact time")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results_dir", help="directory with <id>.csv and summary.json")
    args = ap.parse_args(argv)
    t_start = _time.perf_counter()

    rdir = args.results_dir
    if not os.path.isdir(rdir):
        print(f"error: {rdir} is not a directory", file=sys.stderr)
        return 2
    figdir = os.path.join(rdir, "figures")
    os.makedirs(figdir, exist_ok=True)

    summary = {}
    spath = os.path.join(rdir, "summary.json")
    if os.path.exists(spath):
        try:
            with open(spath) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            print(f"note: cannot read {spath} ({e}); using the default impact times")

    runs = {}  # sid -> (t after impact, columns)
    for sid in ["validation"] + CASES:
        path = os.path.join(rdir, f"{sid}.csv")
        if not os.path.exists(path):
            continue
        c = load_csv(path)
        t0, src = impact_time(sid, summary)
        t_rel = c["time"] - t0
        check_contact(sid, t_rel, c)
        runs[sid] = (t_rel, c, t0, src)

    plt.rcParams.update({
        "font.size": 10, "axes.grid": True, "grid.alpha": 0.35, "legend.fontsize": 9,
        "lines.linewidth": 1.5,
    })

    written, skipped = [], []
    for stem, sids, fn, ylabel, title, win, caption in FIGURES:
        present = [s for s in sids if s in runs]
        missing = [s for s in sids if s not in runs]
        if not present:
            print(f"skip {stem}.png: no CSV for {', '.join(sids)}")
            skipped.append((stem, sids))
            continue
        if missing:
            print(f"note: {stem}.png drawn without {', '.join(missing)} (CSV missing)")
        fig, ax = plt.subplots(figsize=FIGSIZE, constrained_layout=True)
        for sid in present:
            t, c, _, _ = runs[sid]
            try:
                y = fn(c)
            except KeyError as e:
                print(f"note: {stem}.png: {sid}.csv has no column {e}")
                continue
            m = (t >= win[0] - 1e-9) & (t <= win[1] + 1e-9)
            ax.plot(t[m], y[m], label=LABELS[sid], **STYLES[sid])
        ax.axvline(0.0, color="0.5", linewidth=0.8, linestyle=":")
        ax.axhline(0.0, color="0.5", linewidth=0.6)
        ax.set_xlim(*win)
        ax.set_xlabel("Time after impact (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(loc="best", framealpha=0.85)
        out = os.path.join(figdir, f"{stem}.png")
        fig.savefig(out, dpi=DPI)
        plt.close(fig)
        written.append((stem, caption, present, missing))

    written += criteria_figures(rdir, figdir, summary)

    lines = [
        "# Crash study figures",
        "",
        f"Generated by `tools/plot_study.py {rdir}` from the CSVs in `{rdir}`; after the paper's",
        "figures 7-21. The time axis is the time after the barrier impact.",
        "",
        "Impact times used: " + ", ".join(
            f"{sid} {runs[sid][2]:g} s ({runs[sid][3]})" for sid in runs) + ".",
        "",
    ]
    for stem, caption, present, missing in written:
        extra = f" (without {', '.join(missing)}: CSV missing)" if missing else ""
        lines.append(f"- [{stem}.png]({stem}.png): {caption}{extra}")
    if skipped:
        lines += ["", "Skipped (no CSV):", ""]
        lines += [f"- {stem}.png ({', '.join(sids)})" for stem, sids in skipped]
    with open(os.path.join(figdir, "index.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    print(f"wrote {len(written)} figures and index.md to {figdir} "
          f"({_time.perf_counter() - t_start:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
