"""Injury criteria and the ISO-MME export, checked against pyisomme (PyPI 1.1.0).

* On synthetic pulses with known answers, our HIC (``crashsim criteria --prefiltered``) is within
  0.5 % of an exact brute-force computation; pyisomme's value is set beside it. For an
  all-positive signal pyisomme evaluates only the longest window from each start, so a short
  spike on a long pulse, a 5 ms rectangle and a 5 ms half-sine come out far too low: the test
  asserts that, so it documents pyisomme's error (and fails if a pinned pyisomme changes).
  pyisomme's 3 ms clip is right: it agrees with ours within 1 %.
* pyisomme reads every ``isomme/<id>/`` data set of the study back, finds the channels by their
  ISO/TS 13499 codes, gets our values, units, sampling interval and CFC, and, where its criteria
  are right (3 ms clip, Nij, OLC, its own J211 filter), agrees with ours within 1 %.

pyisomme runs in a venv of its own (``.venv-pyisomme`` or ``$PYISOMME_VENV``, made by build.sh
from tests/requirements-pyisomme.txt; ``PYISOMME_PYTHON`` names another interpreter), through
tests/pyisomme_probe.py: pyisomme 1.1.0 pins numpy ~= 1.26 and matplotlib ~= 3.7, which the
project's venv cannot hold.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from study_fixture import CRASHSIM, ROOT, SCENARIO_IDS, require_built, rust_study, summary  # noqa: F401

G0 = 9.80665
PROBE = Path(__file__).with_name("pyisomme_probe.py")


def pyisomme_python() -> str:
    venv = Path(os.environ.get("PYISOMME_VENV") or ROOT / ".venv-pyisomme")
    py = os.environ.get("PYISOMME_PYTHON") or str(venv / "bin" / "python")
    if not Path(py).is_file():
        pytest.fail(
            f"{py} is missing: run ./build.sh (it makes .venv-pyisomme with pyisomme from "
            "tests/requirements-pyisomme.txt)",
            pytrace=False,
        )
    return py


def probe(mode: str, arg: Path) -> dict:
    proc = subprocess.run(
        [pyisomme_python(), str(PROBE), mode, str(arg)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-4000:]
    return json.loads(proc.stdout)


def crashsim_criteria(csv: Path, *args: str) -> dict:
    require_built()
    proc = subprocess.run(
        [str(CRASHSIM), "criteria", str(csv), *args], capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


# --- synthetic pulses: value (g) and exact integral (g s) -------------------------------------


def half_sine(amp, start, dur):
    def a(t):
        s = np.clip(t - start, 0.0, dur)
        return np.where((t > start) & (t < start + dur), amp * np.sin(np.pi * s / dur), 0.0)

    def integral(t):
        s = np.clip(t - start, 0.0, dur)
        return amp * dur / np.pi * (1.0 - np.cos(np.pi * s / dur))

    return a, integral


def spike_pulse():
    """A 60 ms, 40 g half-sine with a 2 ms, 150 g half-sine spike on it at 30 ms."""
    a1, i1 = half_sine(40.0, 0.002, 0.060)
    a2, i2 = half_sine(150.0, 0.031, 0.002)
    return (lambda t: a1(t) + a2(t)), (lambda t: i1(t) + i2(t)), 0.066


def rectangle_pulse():
    """5 ms at 100 g (from 2 ms), in a 45 ms record (longer than the HIC36 window)."""
    return (
        lambda t: np.where((t >= 0.002) & (t <= 0.007), 100.0, 0.0),
        lambda t: 100.0 * np.clip(t - 0.002, 0.0, 0.005),
        0.045,
    )


def half_sine_pulse():
    """5 ms, 100 g half-sine (from 2 ms), in a 45 ms record."""
    a, i = half_sine(100.0, 0.002, 0.005)
    return a, i, 0.045


def brute_hic(integral, end, max_window, h=1e-5):
    """Every window with ends on a grid of h, the pulse's exact integral."""
    t = np.arange(0.0, end + h / 2, h)
    ints = integral(t)
    best = 0.0
    for w in range(1, int(round(max_window / h)) + 1):
        d = ints[w:] - ints[:-w]
        d = d[d > 0]
        if d.size:
            best = max(best, float(np.max(w * h * (d / (w * h)) ** 2.5)))
    return best


def brute_clip(a, end, dur, h=1e-6):
    """The cumulative 3 ms clip from the exact time above a level (fine grid, bisection)."""
    x = a(np.arange(0.0, end + h / 2, h))
    lo, hi = 0.0, float(x.max())
    for _ in range(60):
        m = 0.5 * (lo + hi)
        if np.count_nonzero(x >= m) * h >= dur:
            lo = m
        else:
            hi = m
    return lo


PULSES = {
    # name: (pulse, sample interval)
    "spike on a long pulse": (spike_pulse, 1e-4),
    "rectangle 5 ms 100 g": (rectangle_pulse, 1e-5),
    "half-sine 5 ms 100 g": (half_sine_pulse, 1e-4),
}


def test_pulses_ours_exact_and_pyisomme_beside(tmp_path, capsys):
    rows = []
    for name, (make, dt) in PULSES.items():
        a, integral, end = make()
        t = np.arange(0.0, end + dt / 2, dt)
        g = a(t)
        pulse_csv = tmp_path / "pulse.csv"
        np.savetxt(pulse_csv, np.column_stack([t, g]), delimiter=",", header="time,value",
                   comments="", fmt="%.17g")
        run_csv = tmp_path / "run.csv"
        np.savetxt(run_csv, np.column_stack([t, g * G0, g * G0]), delimiter=",",
                   header="time,occupant.head_acceleration,occupant.chest_acceleration",
                   comments="", fmt="%.17g")
        ours = crashsim_criteria(run_csv, "--prefiltered")
        theirs = probe("pulse", pulse_csv)
        for key, window in (("hic15", 0.015), ("hic36", 0.036)):
            exact = brute_hic(integral, end, window)
            rows.append((name, key, exact, ours[key]["value"], theirs[key]))
            assert ours[key]["value"] == pytest.approx(exact, rel=0.005), (name, key)
            assert ours[key]["t2"] - ours[key]["t1"] <= window + 1e-12
            # pyisomme (full windows only) is far too low on each of these pulses
            assert theirs[key] < 0.8 * exact, (name, key, theirs[key], exact)
        clip = brute_clip(a, end, 0.003)
        rows.append((name, "chest_3ms_g", clip, ours["chest_3ms_g"]["value"], theirs["xms_3C"]))
        assert ours["chest_3ms_g"]["value"] == pytest.approx(clip, rel=0.005), name
        assert theirs["xms_3C"] == pytest.approx(ours["chest_3ms_g"]["value"], rel=0.01), name
        assert theirs["xms_3S"] == pytest.approx(
            ours["chest_3ms_g"]["continuous"]["value"], rel=0.01
        ), name
    with capsys.disabled():
        print("\n| pulse | criterion | exact (brute force) | ours | pyisomme 1.1.0 |")
        print("|---|---|---|---|---|")
        for name, key, exact, o, p in rows:
            print(f"| {name} | {key} | {exact:.2f} | {o:.2f} | {p:.2f} |")


def test_the_spike_case_shows_where_pyisomme_is_wrong(tmp_path):
    """The best HIC15 window of the spike case is a short one on the spike; pyisomme only tries
    15 ms windows and misses it."""
    a, integral, end = spike_pulse()
    t = np.arange(0.0, end + 0.5e-4, 1e-4)
    pulse_csv = tmp_path / "pulse.csv"
    np.savetxt(pulse_csv, np.column_stack([t, a(t)]), delimiter=",", header="time,value",
               comments="", fmt="%.17g")
    run_csv = tmp_path / "run.csv"
    np.savetxt(run_csv, np.column_stack([t, a(t) * G0, a(t) * G0]), delimiter=",",
               header="time,occupant.head_acceleration,occupant.chest_acceleration",
               comments="", fmt="%.17g")
    ours = crashsim_criteria(run_csv, "--prefiltered")["hic15"]
    theirs = probe("pulse", pulse_csv)["hic15"]
    exact = brute_hic(integral, end, 0.015)
    assert 0.031 < ours["t1"] < ours["t2"] < 0.033, ours
    assert ours["value"] == pytest.approx(exact, rel=0.005)
    assert theirs < 0.8 * exact, (
        f"spike case HIC15: exact {exact:.1f}, ours {ours['value']:.1f}, pyisomme {theirs:.1f}"
    )


@pytest.fixture(scope="module")
def read_back(rust_study):  # noqa: F811
    return {sid: probe("isomme", rust_study / "isomme" / sid) for sid in SCENARIO_IDS}


def test_pyisomme_reads_every_data_set_and_its_channels_equal_ours(rust_study, read_back):  # noqa: F811
    for sid in SCENARIO_IDS:
        got = read_back[sid]
        assert got["test_number"] == sid
        chans = got["channels"]
        names = open(rust_study / f"{sid}_10khz.csv").readline().strip().split(",")
        data = np.loadtxt(rust_study / f"{sid}_10khz.csv", delimiter=",", skiprows=1)
        col = {n: data[:, i] for i, n in enumerate(names)}
        unfiltered = {
            "11HEAD0000H3ACR0": "occupant.head_acceleration",
            "11CHST0000H3ACR0": "occupant.chest_acceleration",
            "10VEHCCG0000VEX0": "vehicle.v",
            "10VEHCCG0000ACX0": "vehicle.a",
        }
        for code, column in unfiltered.items():
            c = chans[code]
            assert c["sampling_interval"] == 1e-4 and c["cfc"] is None
            assert np.array_equal(np.array(c["data"]), col[column]), (sid, code)
            assert np.allclose(np.array(c["time"]), col["time"] - col["time"][0], atol=1e-12)
        units = {"ACR": "m / s2", "ACX": "m / s2", "VEX": "m / s", "FOZ": "N", "FOX": "N", "MOY": "N m"}
        cfcs = {"A": 1000, "B": 600, "C": 180, "0": None}
        for code, c in chans.items():
            assert c["unit"] == units[code[12:15]], (code, c["unit"])
            assert c["cfc"] == cfcs[code[15]], (code, c["cfc"])
            assert len(c["data"]) == len(col["time"])
        # our CFC 1000 head channel against pyisomme's own SAE J211 filter of the raw one, away
        # from the ends (10 ms), where the two extend the record differently (and pyisomme 1.1.0
        # sets its last two samples to zero)
        ours = np.array(chans["11HEAD0000H3ACRA"]["data"])
        theirs = np.array(got["criteria"]["head_cfc1000_by_pyisomme"])
        inner = np.abs(ours - theirs)[100:-100]
        assert np.max(inner) <= 1e-5 * np.max(np.abs(ours)), (sid, np.max(inner))


def test_pyisomme_criteria_agree_where_they_are_right(summary, read_back):  # noqa: F811
    for sid in SCENARIO_IDS:
        ours, theirs = summary[sid], read_back[sid]["criteria"]
        assert theirs["chest_3ms_C"] == pytest.approx(ours["chest_3ms_g"]["value"], rel=0.01)
        assert theirs["chest_3ms_S"] == pytest.approx(
            ours["chest_3ms_g"]["continuous"]["value"], rel=0.01
        )
        assert theirs["nij"] == pytest.approx(ours["nij"]["value"], rel=0.01), sid
        assert theirs["olc_g"] == pytest.approx(ours["olc_g"]["value"], rel=0.01), sid
        # pyisomme's HIC is of some windows only: never above our maximum over all windows
        for k in ("hic15", "hic36"):
            assert theirs[k] <= ours[k]["value"] * (1 + 1e-9), (sid, k)


def test_summary_has_the_criteria_of_every_scenario(rust_study, summary):  # noqa: F811
    for sid in SCENARIO_IDS:
        s = summary[sid]
        for k in ("hic15", "hic36"):
            assert s[k]["value"] > 0 and 0 < s[k]["t2"] - s[k]["t1"] <= int(k[3:]) * 1e-3 + 1e-12
        assert s["chest_3ms_g"]["value"] > 0
        assert s["nij"]["mode"] in ("NTE", "NTF", "NCE", "NCF") and s["nij"]["value"] > 0
        assert s["olc_g"]["value"] > 0 and s["olc_g"]["t2"] > s["olc_g"]["t1"] > 0
        for k in ("hic15_ais2plus", "hic15_ais3plus", "nij_ais3plus"):
            assert 0 <= s["injury_risk"][k] <= 1
        # `crashsim criteria` on the record prints the same criteria
        again = crashsim_criteria(rust_study / s["criteria_record"]["csv"])
        for k in ("hic15", "hic36", "chest_3ms_g", "nij", "olc_g"):
            assert again[k] == s[k], (sid, k)
    md = (rust_study / "summary.md").read_text()
    assert "## Injury criteria" in md and "against Case 1: free rolling" in md


def test_criteria_refuses_a_coarse_record(rust_study):  # noqa: F811
    proc = subprocess.run(
        [str(CRASHSIM), "criteria", str(rust_study / "validation.csv")],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 1
    assert "sample interval 0.001 s is out of range for the CFC 1000 filter" in proc.stderr
    assert "occupant.head_acceleration" in proc.stderr


def test_plot_study_draws_the_criteria_figures(rust_study):  # noqa: F811
    import sys

    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "plot_study.py"), str(rust_study)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    index = (rust_study / "figures" / "index.md").read_text()
    for stem in (
        "fig22_head_acceleration_hic15",
        "fig23_chest_acceleration_3ms",
        "fig24_criteria_per_case",
    ):
        assert (rust_study / "figures" / f"{stem}.png").stat().st_size > 10_000, stem
        assert f"[{stem}.png]" in index, stem


def test_readme_criteria_table_and_findings_come_from_the_summary(rust_study):  # noqa: F811
    """The README's criteria block is summary.md's criteria table and findings of the study."""
    readme = (ROOT / "README.md").read_text()
    start = readme.index("<!-- BEGIN CRITERIA")
    block = readme[start : readme.index("<!-- END CRITERIA -->", start)]
    md = (rust_study / "summary.md").read_text()
    section = md[md.index("## Injury criteria") :]

    def rows(text):
        return [line for line in text.splitlines() if line.startswith(("|", "- "))]

    assert rows(block) == rows(section)
    assert len(rows(block)) == 2 + len(SCENARIO_IDS) + 4
