#!/usr/bin/env python3
"""The README's worked example: the five control cases over impact speeds 30-64 km/h on a dry,
wet and icy road (vehicle.mu_peak 0.9, 0.6, 0.3), run with `crashsim sweep`, and its figure.

    .venv/bin/python tools/sweep_example.py [--crashsim target/release/crashsim]
                                            [--out results/sweep-example] [--jobs N]

One command: writes the sweep's spec (OUT/../sweep-example.json), runs
`crashsim sweep SPEC --out OUT` (a rerun skips the rows already made), then draws
docs/figures/sweep_speed_mu.png (rows: mu; columns: peak pitch, peak head displacement, HIC15;
one line per case against the impact speed) and prints the table of the README's paragraph
(per mu: each case against free rolling, averaged over the speeds). Needs numpy and matplotlib
(the CSV is read with the standard library).
"""

import argparse
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPEEDS_KMH = list(range(30, 65, 2))  # 30, 32, ..., 64 km/h
MUS = [0.9, 0.6, 0.3]
CASES = {1: "1 free rolling", 2: "2 ABS", 3: "3 ABS + AS", 4: "4 ABS + anti-pitch", 5: "5 ABS + under-pitch"}
ROAD = {0.9: "dry (μ = 0.9)", 0.6: "wet (μ = 0.6)", 0.3: "icy (μ = 0.3)"}
QUANTITIES = [
    ("max_pitch_deg", "peak pitch (deg)"),
    ("max_head_displacement_m", "peak head displacement (m)"),
    ("hic15", "HIC15"),
]


def spec():
    """The sweep: the paper's case setting (1.5 s of control before the impact)."""
    return {
        "base": {
            "id": "example",
            "title": "cases x impact speed x road friction",
            "case": 1,
            "impact_speed": 55 / 3.6,
            "precrash_time": 1.5,
        },
        "vary": {
            "vehicle.mu_peak": MUS,
            "case": list(CASES),
            "impact_speed": [v / 3.6 for v in SPEEDS_KMH],
        },
        "design": "grid",
    }


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def figure(rows, png):
    fig, axes = plt.subplots(len(MUS), len(QUANTITIES), figsize=(12, 9.5), sharex=True)
    for r, mu in enumerate(MUS):
        for c, (col, label) in enumerate(QUANTITIES):
            ax = axes[r][c]
            for case, name in CASES.items():
                pts = sorted(
                    (float(x["impact_speed"]) * 3.6, float(x[col]))
                    for x in rows
                    if x["status"] == "ok" and int(x["case"]) == case and float(x["vehicle.mu_peak"]) == mu
                )
                if pts:
                    ax.plot(*zip(*pts), marker=".", label=name)
            ax.grid(alpha=0.3)
            if r == 0:
                ax.set_title(label)
            if c == 0:
                ax.set_ylabel(ROAD[mu])
            if r == len(MUS) - 1:
                ax.set_xlabel("impact speed (km/h)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Five control cases, 1.5 s of control before the impact, on three road surfaces")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def findings(rows):
    """Per mu and case: the mean over the speeds of each quantity relative to case 1."""
    lines = ["| road | case | " + " | ".join(l for _, l in QUANTITIES) + " |", "|---|---|---|---|---|"]
    for mu in MUS:
        base = {}
        for x in rows:
            if x["status"] == "ok" and float(x["vehicle.mu_peak"]) == mu and int(x["case"]) == 1:
                base[x["impact_speed"]] = x
        for case in list(CASES)[1:]:
            rel = {col: [] for col, _ in QUANTITIES}
            for x in rows:
                if x["status"] == "ok" and float(x["vehicle.mu_peak"]) == mu and int(x["case"]) == case:
                    b = base.get(x["impact_speed"])
                    if b:
                        for col, _ in QUANTITIES:
                            rel[col].append(float(x[col]) / float(b[col]) - 1)
            cells = [f"{100 * np.mean(v):+.0f} %" if v else "-" for v in rel.values()]
            lines.append(f"| {ROAD[mu]} | {CASES[case]} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--crashsim", default=os.path.join(ROOT, "target", "release", "crashsim"))
    ap.add_argument("--ssp", default=os.path.join(ROOT, "dist", "crash.ssp"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "sweep-example"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "figures"))
    ap.add_argument("--jobs", type=int)
    a = ap.parse_args()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    spec_path = os.path.abspath(a.out) + ".json"
    with open(spec_path, "w") as f:
        json.dump(spec(), f, indent=1)
    cmd = [a.crashsim, "sweep", spec_path, "--out", a.out, "--ssp", a.ssp]
    if a.jobs:
        cmd += ["--jobs", str(a.jobs)]
    subprocess.run(cmd, check=True)
    rows = read(os.path.join(a.out, "sweep.csv"))
    failed = [x for x in rows if x["status"] != "ok"]
    for x in failed:
        print(f"run {x['run']}: {x['status']}", file=sys.stderr)
    os.makedirs(a.figures, exist_ok=True)
    png = os.path.join(a.figures, "sweep_speed_mu.png")
    figure(rows, png)
    print(f"wrote {png}")
    print(findings(rows))


if __name__ == "__main__":
    main()
