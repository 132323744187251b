"""The crash study on the fmpy master: the command ``crashsim-fmpy`` (``python -m crashsim_fmpy``).

It makes the runs of ``crashsim study`` (crashsim/src/study.rs) with :func:`crashsim_fmpy.run`:
for each scenario the initial speed that meets the barrier at the impact speed (the same
Illinois regula falsi on the same bracket, so the same runs and the same numbers), the barrier
placement, and the full run, written to ``OUT/<id>.csv`` in the Rust master's format (header
``time,<component.output>...``, every value as Rust's shortest round-trip text), plus
``OUT/summary.json`` with each scenario's resolved ``v0_m_s``, ``barrier_distance_m``,
``impact_speed_m_s``, ``search_runs`` and ``communication_step_s``. The peaks of the Rust
summary are not computed here (``crashsim study`` writes them).

The scenarios are the built-in ones (``crashsim scenarios``, shipped in the package as
``scenarios.json``) or your own JSON files (``--scenario``), in the same format.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from . import data
from .master import System, load_system, run

#: Where the barrier is when it must not be reached, m (crashsim::study::FAR_AWAY).
FAR_AWAY = 1e6

#: Scenario keys with their defaults (crashsim/src/scenario.rs); None: required.
SCENARIO_KEYS = {
    "id": None,
    "title": None,
    "case": None,
    "impact_speed": None,
    "precrash_time": None,
    "after_impact": 0.4,
    "communication_step": 1e-3,
    "parameters": {},
}


def rust_float(x: float) -> str:
    """``x`` as Rust's ``{:?}`` writes an f64: the shortest text that reads back to ``x``,
    decimal for 1e-4 <= |x| < 1e16 (and 0), otherwise ``<mantissa>e<exponent>``."""
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    r = repr(x)
    if "e" not in r:
        return r
    mantissa, exp = r.split("e")
    return f"{mantissa}e{int(exp)}"


def check_scenario(s: dict) -> dict:
    """A scenario with its defaults filled in; ValueError naming the key, the value and the
    allowed range (the checks of crashsim's Scenario::validate)."""
    unknown = sorted(set(s) - set(SCENARIO_KEYS))
    if unknown:
        raise ValueError(f"scenario {s.get('id')!r}: unknown keys {unknown}")
    out = {}
    for key, default in SCENARIO_KEYS.items():
        if key not in s:
            if default is None:
                raise ValueError(f"scenario {s.get('id')!r}: missing key {key!r}")
            out[key] = default
        else:
            out[key] = s[key]
    sid = out["id"]
    if not (isinstance(sid, str) and sid and all(c.isascii() and (c.isalnum() or c in "_-") for c in sid)):
        raise ValueError(f"scenario id = {sid!r} must be non-empty letters, digits, _ or -")
    if not (isinstance(out["case"], int) and 1 <= out["case"] <= 5):
        raise ValueError(f"scenario {sid}: case = {out['case']!r} is outside its allowed range [1, 5]")
    for key, lo, hi, unit in (
        ("impact_speed", 0.1, 100.0, "m/s"),
        ("precrash_time", 0.0, 10.0, "s"),
        ("after_impact", 0.0, 10.0, "s"),
        ("communication_step", 1e-6, 0.1, "s"),
    ):
        v = out[key]
        if not (isinstance(v, (int, float)) and math.isfinite(v) and lo <= v <= hi):
            raise ValueError(f"scenario {sid}: {key} = {v!r} is outside its allowed range [{lo}, {hi}] {unit}")
        out[key] = float(v)
    return out


def overrides(system: System, scenario: dict, v0: float, barrier: float) -> list:
    """The parameter values of a run (crashsim::study::overrides)."""
    ov = [("vehicle", "v0", v0), ("vehicle", "barrier_distance", barrier)]
    if "case" in system.components[system.component("controller")].variables:
        ov.append(("controller", "case", scenario["case"]))
    for comp, params in sorted(scenario["parameters"].items()):
        for name, value in sorted(params.items()):
            ov.append((comp, name, value))
    return ov


#: crashsim::study::SPEED_TOLERANCE and BRACKET_WIDTH (m/s).
SPEED_TOLERANCE = 2e-3
BRACKET_WIDTH = 1e-5


def search_initial_speed(scenario: dict, precrash) -> dict:
    """crashsim::study::search_initial_speed: ``precrash(v0)`` gives the speed and the rail-tip
    travel at the end of the pre-crash phase; the initial speed whose end speed is within
    SPEED_TOLERANCE of the impact speed, and the barrier distance then. (The vehicle FMU's v0
    maximum, which the Rust search also respects, is left to the FMU here.)"""
    target = scenario["impact_speed"]
    if scenario["precrash_time"] == 0.0:
        return {"v0": target, "barrier_distance": 0.0, "impact_speed": target, "iterations": 0}
    runs = 0

    def f(v0):
        nonlocal runs
        runs += 1
        v, tip = precrash(v0)
        return (v0, v - target, tip)

    def done(p):
        return {"v0": p[0], "barrier_distance": p[2], "impact_speed": target + p[1], "iterations": runs}

    first = f(target)
    if abs(first[1]) <= SPEED_TOLERANCE:
        return done(first)
    top = target + 1.5 * 9.81 * scenario["precrash_time"]

    def no_root(p):
        return RuntimeError(
            f"scenario {scenario['id']}: no initial speed in [{target}, {p[0]}] m/s gives {target} m/s "
            f"after {scenario['precrash_time']} s (speeds {first[1] + target} and {p[1] + target})"
        )

    if first[1] > 0.0:
        raise no_root(first)
    lo, hi = first, None
    prev, cur = first, f(min(target - first[1], top))
    while True:
        if abs(cur[1]) <= SPEED_TOLERANCE:
            return done(cur)
        if cur[1] < 0.0:
            lo = cur
        else:
            hi = cur
        if hi is None:
            if cur[0] >= top:
                raise no_root(cur)
            slope = (cur[1] - prev[1]) / (cur[0] - prev[0])
            c = cur[0] - cur[1] / slope if slope > 0.0 else float("nan")
            if not (slope > 0.0 and math.isfinite(c)):
                c = cur[0] - cur[1]
            prev, cur = cur, f(min(c, top))
            continue
        if hi[0] - lo[0] < BRACKET_WIDTH:
            return done(lo if abs(lo[1]) <= abs(hi[1]) else hi)
        if runs >= 100:
            raise RuntimeError(f"scenario {scenario['id']}: the initial-speed search did not converge")
        c = cur[0] - cur[1] * (cur[0] - prev[0]) / (cur[1] - prev[1])
        if not (lo[0] < c < hi[0]) or abs(cur[1]) > 0.5 * abs(prev[1]):
            c = 0.5 * (lo[0] + hi[0])
        prev, cur = cur, f(c)


def run_scenario(system: System, scenario: dict, out_dir: Path) -> dict:
    """Resolves and runs one scenario; writes ``out_dir/<id>.csv``; its summary entry."""
    h = scenario["communication_step"]
    cols = ["time"] + system.columns()  # the columns of run()'s rows
    cv = cols.index("vehicle.v")
    cu = cols.index("vehicle.rail_tip_travel_upper")
    cl = cols.index("vehicle.rail_tip_travel_lower")

    def precrash(v0):
        _, rows = run(system, overrides(system, scenario, v0, FAR_AWAY),
                      start=0.0, stop=scenario["precrash_time"], step=h, input_derivatives=True)
        last = rows[-1]
        return float(last[cv]), max(float(last[cu]), float(last[cl]))

    resolved = search_initial_speed(scenario, precrash)
    columns, rows = run(system, overrides(system, scenario, resolved["v0"], resolved["barrier_distance"]),
                        start=0.0, stop=scenario["precrash_time"] + scenario["after_impact"], step=h,
                        input_derivatives=True)
    with open(out_dir / f"{scenario['id']}.csv", "w", newline="\n") as f:
        f.write(",".join(columns) + "\n")
        for row in rows:
            f.write(",".join(rust_float(float(x)) for x in row) + "\n")
    return {
        "title": scenario["title"],
        "case": scenario["case"],
        "v0_m_s": resolved["v0"],
        "barrier_distance_m": resolved["barrier_distance"],
        "impact_speed_m_s": resolved["impact_speed"],
        "search_runs": resolved["iterations"],
        "communication_step_s": h,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="crashsim-fmpy",
        description="Runs the crash study's scenarios with the fmpy master: OUT/<id>.csv and "
                    "OUT/summary.json (resolved initial speed and barrier distance).",
    )
    p.add_argument("--ssp", default=None, help="the system (default: the crash.ssp in this package)")
    p.add_argument("--out", default="results-fmpy", help="output folder (default: results-fmpy)")
    p.add_argument("--scenario", action="append", default=[], metavar="FILE.json",
                   help="a scenario (or a list of them) as JSON, instead of the built-in ones")
    p.add_argument("--only", default=None, metavar="ID,ID", help="run only these scenarios")
    p.add_argument("--step", type=float, default=None, help="communication step for every scenario, s")
    p.add_argument("--list", action="store_true", help="print the scenarios as JSON and exit")
    p.add_argument("--version", action="version", version=f"%(prog)s {data.version()}")
    a = p.parse_args(argv)
    try:
        if a.scenario:
            scenarios = []
            for path in a.scenario:
                s = json.loads(Path(path).read_text())
                scenarios.extend(s if isinstance(s, list) else [s])
        else:
            scenarios = json.loads(data.scenarios_path().read_text())
        scenarios = [check_scenario(s) for s in scenarios]
        if a.step is not None:
            for s in scenarios:
                s["communication_step"] = a.step
            scenarios = [check_scenario(s) for s in scenarios]
        if a.only is not None:
            wanted = [x for x in a.only.split(",") if x]
            known = [s["id"] for s in scenarios]
            missing = [x for x in wanted if x not in known]
            if missing:
                raise ValueError(f"--only: no scenario {', '.join(missing)} (known: {', '.join(known)})")
            scenarios = [s for s in scenarios if s["id"] in wanted]
        if a.list:
            print(json.dumps(scenarios, indent=2))
            return 0
        out = Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        system = load_system(a.ssp if a.ssp is not None else data.ssp_path())
        summary = {}
        try:
            for s in scenarios:
                summary[s["id"]] = run_scenario(system, s, out)
                e = summary[s["id"]]
                print(f"{s['id']}: v0 = {e['v0_m_s']!r} m/s, barrier at {e['barrier_distance_m']!r} m "
                      f"-> {out / (s['id'] + '.csv')}")
        finally:
            system.close()
        (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        print(f"wrote {out / 'summary.json'}")
        return 0
    except (ValueError, OSError, RuntimeError, KeyError) as e:
        print(f"crashsim-fmpy: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
