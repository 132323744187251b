"""The paper's study as the Rust master (crashsim study) runs it: the summary's keys, the energy
balance, the paper's qualitative findings, convergence in the communication step, and
reproducibility.

Run with ``-s`` to see the measured figures (impact-speed errors, step-halving table, ...).
"""

from __future__ import annotations

import math

import pytest

from study_fixture import (  # noqa: F401
    PEAK_KEYS,
    SCALAR_KEYS,
    SCENARIO_IDS,
    TABLE1_IDS,
    load_summary,
    run_study,
    rust_study,
    summary,
)

V55 = 55.0 / 3.6


def peak(summary, sid: str, key: str) -> float:
    return summary[sid][key]["value"]


def show(summary, key: str, ids=SCENARIO_IDS, unit: str = "") -> None:
    print(f"\n{key}: " + ", ".join(f"{i} {peak(summary, i, key):.5g}{unit}" for i in ids))


# --- the summary ----------------------------------------------------------------------------


@pytest.mark.parametrize("sid", SCENARIO_IDS)
def test_summary_has_every_key(summary, sid):  # noqa: F811
    assert sid in summary, f"summary.json has no scenario {sid} (it has {sorted(summary)})"
    entry = summary[sid]
    missing = [k for k in PEAK_KEYS + SCALAR_KEYS if k not in entry]
    assert not missing, f"{sid}: missing keys {missing}"
    for k in PEAK_KEYS:
        assert isinstance(entry[k], dict) and set(entry[k]) >= {"value", "time"}, (k, entry[k])
        for f in ("value", "time"):
            assert isinstance(entry[k][f], (int, float)) and math.isfinite(entry[k][f]), (k, f)
    for k in SCALAR_KEYS:
        assert isinstance(entry[k], (int, float)) and math.isfinite(entry[k]), (k, entry[k])


@pytest.mark.parametrize("sid", SCENARIO_IDS)
def test_energy_balance_closes(summary, sid):  # noqa: F811
    r = summary[sid]["energy_residual"]
    print(f"\n{sid}: energy residual {r:.2e}")
    assert r < 1e-3, f"{sid}: energy residual {r:.3e} >= 1e-3 (0.1 %)"


# --- the paper's findings -------------------------------------------------------------------


def test_pitch_largest_with_abs(summary):  # noqa: F811
    show(summary, "max_pitch_deg", TABLE1_IDS, " deg")
    p = {i: peak(summary, i, "max_pitch_deg") for i in TABLE1_IDS}
    assert p["case2"] == max(p.values()), p


def test_pitch_active_suspension_below_abs_above_others(summary):  # noqa: F811
    p = {i: peak(summary, i, "max_pitch_deg") for i in TABLE1_IDS}
    assert p["case3"] < p["case2"], p
    assert p["case3"] > max(p["case1"], p["case4"], p["case5"]), p


def test_pitch_anti_pitch_about_free_rolling(summary):  # noqa: F811
    p1, p4 = peak(summary, "case1", "max_pitch_deg"), peak(summary, "case4", "max_pitch_deg")
    rel = abs(p4 - p1) / p1
    print(f"\nmax pitch case 4 vs case 1: {p4:.4f} vs {p1:.4f} deg ({100 * rel:.1f} % apart)")
    assert rel <= 0.20, f"case 4 {p4:.4f} deg vs case 1 {p1:.4f} deg: {100 * rel:.1f} % > 20 %"


def test_pitch_lowest_with_under_pitch(summary):  # noqa: F811
    p = {i: peak(summary, i, "max_pitch_deg") for i in TABLE1_IDS}
    assert p["case5"] == min(p.values()), p


def test_deceleration_highest_free_rolling(summary):  # noqa: F811
    show(summary, "peak_deceleration_g", TABLE1_IDS, " g")
    d = {i: peak(summary, i, "peak_deceleration_g") for i in TABLE1_IDS}
    assert d["case1"] == max(d.values()) and list(d.values()).count(d["case1"]) == 1, d


def test_crush_lower_with_control(summary):  # noqa: F811
    show(summary, "max_crush_m", TABLE1_IDS, " m")
    c1 = peak(summary, "case1", "max_crush_m")
    for i in ["case2", "case3", "case4", "case5"]:
        assert peak(summary, i, "max_crush_m") < c1, (i, peak(summary, i, "max_crush_m"), c1)


def test_lower_body_displacement(summary):  # noqa: F811
    key = "max_lower_body_displacement_m"
    show(summary, key, TABLE1_IDS, " m")
    d = {i: peak(summary, i, key) for i in TABLE1_IDS}
    assert d["case1"] == max(d.values()) and list(d.values()).count(d["case1"]) == 1, d
    assert max(d["case2"], d["case3"]) < min(d["case4"], d["case5"]), d


def test_upper_body_rotation_largest_free_rolling(summary):  # noqa: F811
    show(summary, "max_theta3_deg", TABLE1_IDS, " deg")
    r = {i: peak(summary, i, "max_theta3_deg") for i in TABLE1_IDS}
    assert r["case1"] == max(r.values()) and list(r.values()).count(r["case1"]) == 1, r


def test_head_displacement_under_pitch_about_3cm_less_than_abs(summary):  # noqa: F811
    h2 = peak(summary, "case2", "max_head_displacement_m")
    h5 = peak(summary, "case5", "max_head_displacement_m")
    less = h2 - h5
    print(f"\nmax head displacement: case 2 {h2:.4f} m, case 5 {h5:.4f} m: {100 * less:.2f} cm less")
    assert 0.02 <= less <= 0.04, f"case 5 is {100 * less:.2f} cm below case 2, not 2-4 cm"


def test_validation_crush_and_rebound(summary):  # noqa: F811
    c = peak(summary, "validation", "max_crush_m")
    rb = summary["validation"]["rebound_speed_m_s"]
    print(f"\nvalidation: max crush {c:.4f} m, rebound speed {rb:.4f} m/s")
    assert 0.55 <= c <= 0.70, f"validation max crush {c:.4f} m outside 0.55-0.70 m"
    assert rb < 0, f"validation: lowest speed after impact {rb} m/s, the car does not rebound"


def test_table1_cases_meet_barrier_at_55_kmh(summary):  # noqa: F811
    # The ABS relay switches at sample instants, so the impact speed jumps by ~1e-3 m/s across
    # v0: the search cannot get closer than that in the ABS cases.
    errors = {i: summary[i]["impact_speed_m_s"] - V55 for i in TABLE1_IDS}
    print("\nimpact speed - 55 km/h: " + ", ".join(f"{i} {e:+.2e} m/s" for i, e in errors.items()))
    bad = {i: e for i, e in errors.items() if not abs(e) < 5e-3}
    assert not bad, f"impact speed off 55 km/h by >= 5e-3 m/s: {bad}"


def test_max_crush_after_impact(summary):  # noqa: F811
    times = {i: summary[i]["max_crush_m"]["time"] for i in SCENARIO_IDS}
    print("\nmax crush time after impact: " + ", ".join(f"{i} {t:.3f} s" for i, t in times.items()))
    assert all(t > 0 for t in times.values()), times


# --- numerics -------------------------------------------------------------------------------


def test_step_halving_changes_peaks_less_than_half_percent(summary, tmp_path_factory):  # noqa: F811
    half = load_summary(run_study(tmp_path_factory, "study_half_step", "--step", "5e-4"))
    rows, worst = [], []
    for sid in SCENARIO_IDS:
        for key in PEAK_KEYS:
            a, b = peak(summary, sid, key), peak(half, sid, key)
            rel = abs(b - a) / max(abs(a), 1e-300)
            rows.append((sid, key, a, b, rel))
            if not rel < 5e-3:
                worst.append((sid, key, a, b, rel))
    print(f"\n{'scenario':10s} {'peak':32s} {'h = 1e-3':>14s} {'h = 5e-4':>14s} {'change':>9s}")
    for sid, key, a, b, rel in rows:
        flag = "  <-- > 0.5 %" if rel >= 5e-3 else ""
        print(f"{sid:10s} {key:32s} {a:14.7g} {b:14.7g} {100 * rel:8.4f}%{flag}")
    mx = max(rows, key=lambda r: r[4])
    print(f"largest change: {mx[0]} {mx[1]} {100 * mx[4]:.4f} %")
    assert not worst, "peaks changing by >= 0.5 % when the step is halved: " + "; ".join(
        f"{s} {k}: {a:.6g} -> {b:.6g} ({100 * r:.3f} %)" for s, k, a, b, r in worst
    )


def test_same_inputs_bit_identical_results(rust_study, tmp_path_factory):  # noqa: F811
    a = run_study(tmp_path_factory, "case2_a", "--only", "case2")
    b = run_study(tmp_path_factory, "case2_b", "--only", "case2")
    for f in ("case2.csv", "case2.ssv", "summary.json"):
        assert (a / f).read_bytes() == (b / f).read_bytes(), f"{f} differs between two runs"
    # and the same as in the full study, where the scenarios run in parallel threads
    assert (a / "case2.csv").read_bytes() == (rust_study / "case2.csv").read_bytes(), (
        "case2.csv of --only case2 differs from the full study's"
    )
