"""The crash study on the fmpy master: the command ``crashsim-fmpy`` (``python -m crashsim_fmpy``).

It makes the runs of ``crashsim study`` (crashsim/src/study.rs) with :func:`crashsim_fmpy.run`,
written out here in Python so that the whole study can be read next to FMPy:

* the scenarios are checked as ``crashsim study`` checks them (crashsim/src/scenario.rs
  ``Scenario::validate``, ``check_unique_ids``, ``--only``, ``--step``, and each scenario's
  ``parameters`` against the FMUs' variables, before any run), with the same messages;
* for each scenario the initial speed that meets the barrier at the impact speed, by the same
  search (``study::search_initial_speed``: a first run from ``v0 = impact_speed``, a second that
  much faster as the phase took away, then secant steps, bisecting inside the bracket, within
  ``SPEED_TOLERANCE``, capped at the vehicle's ``v0`` max and a 1.5 g deceleration), so the
  same runs and the same numbers; the barrier placed where the first rail then touches;
* the full run, written to ``OUT/<id>.csv`` in the Rust master's format (header
  ``time,<component.output>...``, every value as Rust's shortest round-trip text: the same
  bytes), and ``OUT/summary.json`` with, per scenario, the keys of ``crashsim study
  --no-criteria``'s summary: the peaks after the impact (``PEAKS``), ``v0_m_s``,
  ``impact_speed_m_s``, ``barrier_distance_m``, ``energy_residual``, ``rebound_speed_m_s``,
  ``speed_search_iterations``, ``communication_step_s``, ``title``, ``case``, ``case_applied``.
  The injury criteria (the 10 kHz criteria run) are ``crashsim study``'s only.

tests/test_study_port.py runs case 2 (ABS, with the search) through this port and through
``crashsim study`` and requires the same initial speed, the same peaks and the same CSV, and
refuses a table of bad scenarios with both, with the same messages.

The scenarios are the built-in ones (``crashsim scenarios``, shipped in the package as
``scenarios.json``) or your own JSON files (``--scenario``), in the same format.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import unicodedata
from decimal import Decimal
from pathlib import Path

from . import data
from .master import System, feeding, load_system, restricted, run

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

#: The longest scenario id (crashsim::scenario::MAX_ID_LEN).
MAX_ID_LEN = 100

#: The allowed range of a communication step, s (crashsim::scenario::STEP_RANGE).
STEP_RANGE = (1e-6, 0.1)

#: Parameters the study sets itself in every run (crashsim::scenario::SET_BY_THE_STUDY):
#: (component, variable) -> what to use instead.
SET_BY_THE_STUDY = {
    ("vehicle", "v0"): "the study finds v0 from impact_speed and precrash_time: set those fields",
    ("vehicle", "barrier_distance"):
        "the study places the barrier from impact_speed and precrash_time: set those fields",
    ("controller", "case"): "set the scenario field case",
}

_I32 = (-(2**31), 2**31 - 1)


# --- numbers and strings as the Rust master writes them -------------------------------------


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


def rust_display(x: float) -> str:
    """``x`` as Rust's ``{}`` writes an f64: the shortest round-trip digits, never an exponent,
    no ``.0`` (``1``, ``0.000001``, ``15.277777777777779``)."""
    x = float(x)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    s = format(Decimal(repr(x)), "f")
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return s


def rust_number(x: float) -> str:
    """crashsim's ``plan::number``: a whole number below 1e15 as ``{}``, anything else as ``{:?}``."""
    if math.isfinite(x) and x == math.floor(x) and abs(x) < 1e15:
        return rust_display(x)
    return rust_float(x)


def rust_debug_str(s: str, quote: str = '"') -> str:
    """A string (or, with ``quote="'"``, a char) as Rust's ``{:?}`` writes it."""
    out = [quote]
    for c in s:
        if c == "\\" or c == quote:
            out.append("\\" + c)
        elif c == "\n":
            out.append("\\n")
        elif c == "\r":
            out.append("\\r")
        elif c == "\t":
            out.append("\\t")
        elif c == "\0":
            out.append("\\0")
        elif unicodedata.category(c) == "Cc":
            out.append(f"\\u{{{ord(c):x}}}")
        else:
            out.append(c)
    out.append(quote)
    return "".join(out)


def json_text(v) -> str:
    """A JSON value as serde_json's ``Display`` writes it (compact)."""
    return json.dumps(v, separators=(",", ":"), ensure_ascii=False)


# --- scenarios ------------------------------------------------------------------------------


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _types(s: dict) -> None:
    """What serde refuses when it reads a crashsim Scenario: a missing or unknown key, or a
    value of the wrong JSON type (the messages are ours: serde's name the type, not the key)."""
    sid = s.get("id")
    unknown = sorted(set(s) - set(SCENARIO_KEYS))
    if unknown:
        raise ValueError(f"scenario {sid!r}: unknown keys {unknown} (the keys are {', '.join(SCENARIO_KEYS)})")
    for key, default in SCENARIO_KEYS.items():
        if key not in s and default is None:
            raise ValueError(f"scenario {sid!r}: missing key {key!r}")
    for key in ("id", "title"):
        if not isinstance(s[key], str):
            raise ValueError(f"scenario {sid!r}: {key} = {json_text(s[key])} must be a string")
    c = s["case"]
    if not (isinstance(c, int) and not isinstance(c, bool) and _I32[0] <= c <= _I32[1]):
        raise ValueError(f"scenario {sid!r}: case = {json_text(c)} must be an integer (a 32-bit one)")
    for key in ("impact_speed", "precrash_time", "after_impact", "communication_step"):
        if key in s:
            v = s[key]
            if not _is_number(v):
                raise ValueError(f"scenario {sid!r}: {key} = {json_text(v)} must be a number")
            try:
                float(v)
            except OverflowError:
                raise ValueError(f"scenario {sid!r}: {key} = {v} is out of the range of an f64") from None
    p = s.get("parameters", {})
    if not (isinstance(p, dict) and all(isinstance(x, dict) for x in p.values())):
        raise ValueError(
            f"scenario {sid!r}: parameters = {json_text(p)} must be an object of components, each an "
            f"object of parameter values"
        )


def validate(s: dict) -> None:
    """crashsim's ``Scenario::validate`` on a scenario with every key (``check_scenario``):
    ValueError with the Rust master's message, which names the field, the value and the
    allowed range."""
    sid = s["id"]

    def fail(msg: str):
        raise ValueError(f"scenario {sid}: {msg}")

    if not (sid and all(c.isascii() and (c.isalnum() or c in "_-") for c in sid)):
        fail(f"id = {rust_debug_str(sid)} must be non-empty letters, digits, _ or -")
    if len(sid) > MAX_ID_LEN:
        fail(f"id is {len(sid)} characters long, more than the {MAX_ID_LEN} a file name of the results may take")
    bad = next((c for c in s["title"] if unicodedata.category(c) == "Cc"), None)
    if bad is not None:
        fail(f"title = {rust_debug_str(s['title'])} holds the control character "
             f"{rust_debug_str(bad, quote=chr(39))}: a title is one line of text")
    if not 1 <= s["case"] <= 5:
        fail(f"case = {s['case']} is outside its allowed range [1, 5]")
    for key, lo, hi, unit in (
        ("impact_speed", 0.1, 100.0, "m/s"),
        ("precrash_time", 0.0, 10.0, "s"),
        ("after_impact", 0.0, 10.0, "s"),
        ("communication_step", STEP_RANGE[0], STEP_RANGE[1], "s"),
    ):
        v = s[key]
        if not (math.isfinite(v) and lo <= v <= hi):
            fail(f"{key} = {rust_display(v)} is outside its allowed range "
                 f"[{rust_display(lo)}, {rust_display(hi)}] {unit}")
    # The impact and the end are communication points (t_k = k h).
    h = s["communication_step"]
    for key, what in (("precrash_time", "impact"), ("after_impact", "end")):
        t = s[key]
        n = t / h
        if abs(n - round(n)) > 1e-6:
            fail(f"{key} = {rust_display(t)} s is not a whole number of communication steps of "
                 f"{rust_display(h)} s ({n:.3f} steps): the {what} would fall between two communication points")
    for comp, params in sorted(s["parameters"].items()):
        for name, v in sorted(params.items()):
            instead = SET_BY_THE_STUDY.get((comp, name))
            if instead is not None:
                fail(f"parameters.{comp}.{name} is set by the study in every run and cannot be "
                     f"overridden: {instead}")
            if not (_is_number(v) or isinstance(v, bool)):
                fail(f"parameters.{comp}.{name} = {json_text(v)} must be a number or a Boolean")


def check_scenario(s: dict) -> dict:
    """A scenario with its defaults filled in and its numbers as floats, checked as
    ``crashsim study`` checks it when it reads it (serde's types, then
    ``Scenario::validate``); ValueError naming the key, the value and the allowed range."""
    if not isinstance(s, dict):
        raise ValueError(f"a scenario is a JSON object, not {json_text(s)}")
    _types(s)
    out = {key: s.get(key, default) for key, default in SCENARIO_KEYS.items()}
    for key in ("impact_speed", "precrash_time", "after_impact", "communication_step"):
        out[key] = float(out[key])
    out["parameters"] = {c: dict(p) for c, p in out["parameters"].items()}
    validate(out)
    return out


def read_scenarios(text: str, what: str) -> list[dict]:
    """crashsim's ``Scenario::list_from_json``: a JSON list of scenarios or one scenario
    object; ``what`` (the file) starts every message."""
    try:
        v = json.loads(text)
        if isinstance(v, list):
            if not v:
                raise ValueError("the list holds no scenario")
            return [check_scenario(s) for s in v]
        return [check_scenario(v)]
    except ValueError as e:
        raise ValueError(f"{what}: {e}") from None


def check_unique_ids(scenarios: list[dict]) -> None:
    """crashsim's ``scenario::check_unique_ids``: no two ids alike, also ignoring case."""
    seen: dict[str, str] = {}
    for s in scenarios:
        key = s["id"].lower()  # ids are ASCII (validate)
        prev = seen.get(key)
        if prev is not None:
            if prev == s["id"]:
                raise ValueError(f"two scenarios have the id {rust_debug_str(s['id'])}: each scenario "
                                 f"writes <id>.csv and <id>.ssv, so ids must be unique")
            raise ValueError(f"the scenario ids {rust_debug_str(prev)} and {rust_debug_str(s['id'])} differ "
                             f"only in case: they would write the same files on a case-insensitive file system")
        seen[key] = s["id"]


def parse_step(text: str) -> float:
    """``--step``: crashsim's ``parse_step`` (a number within STEP_RANGE)."""
    try:
        h = float(text.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{rust_debug_str(text)} is not a number (a communication step in s)") from None
    lo, hi = STEP_RANGE
    if not (math.isfinite(h) and lo <= h <= hi):
        raise argparse.ArgumentTypeError(
            f"{rust_display(h)} s is outside the allowed range [{rust_display(lo)}, {rust_display(hi)}] "
            f"s of a communication step")
    return h


def select(scenarios: list[dict], only: list[str] | None, step: float | None) -> list[dict]:
    """crashsim's ``scenarios``: ids unique, the ``--only`` selection, ``--step`` applied
    (and the scenarios checked again with it)."""
    check_unique_ids(scenarios)
    if only is not None:
        for x in only:
            if not any(s["id"] == x for s in scenarios):
                raise ValueError(f"--only: no scenario {rust_debug_str(x)} "
                                 f"(the scenarios are {', '.join(s['id'] for s in scenarios)})")
        scenarios = [s for s in scenarios if s["id"] in only]
    if step is not None:
        for s in scenarios:
            s["communication_step"] = step
            validate(s)
    return scenarios


def _typed(v, var, what: str):
    """crashsim's ``scenario::typed``: a JSON parameter value as the FMU variable's type."""
    if var.type == "Real" and _is_number(v):
        return float(v)
    if var.type == "Integer" and isinstance(v, int) and not isinstance(v, bool) and _I32[0] <= v <= _I32[1]:
        return v
    if var.type == "Boolean" and isinstance(v, bool):
        return v
    raise ValueError(f"{what} = {json_text(v)} does not fit the variable's type {var.type}")


def check_parameters(system: System, scenarios: list[dict]) -> None:
    """crashsim's ``check_parameters`` (main.rs): every scenario's parameters against the FMUs
    (component, variable, causality, type, the variable's ``min``/``max``) before any run."""
    for s in scenarios:
        for comp, name, value in overrides(system, s, s["impact_speed"], 0.0):
            var = system.components[system.component(comp)].variables[name]
            what = f"scenario {s['id']}: parameters: component {comp}"
            if var.causality not in ("parameter", "input"):
                raise ValueError(f"{what}: {name} has causality {var.causality}, not parameter")
            if var.type == "Boolean":
                continue
            x = float(value)
            lo = var.min if var.min is not None else -math.inf
            hi = var.max if var.max is not None else math.inf
            if not (math.isfinite(x) and lo <= x <= hi):
                unit = f" {var.unit}" if var.unit is not None else ""
                raise ValueError(f"{what}: {name} = {rust_number(x)} is outside its allowed range "
                                 f"[{rust_number(lo)}, {rust_number(hi)}]{unit}")


def overrides(system: System, scenario: dict, v0: float, barrier: float) -> list:
    """The parameter values of a run (crashsim::study::overrides): ``v0``, the barrier, the case
    (if the controller has a parameter ``case``) and the scenario's parameters, typed by their
    FMU variables; ValueError for a component or variable the system lacks, or a value of
    another type."""
    ov = [("vehicle", "v0", v0), ("vehicle", "barrier_distance", barrier)]
    if case_reaches_controller(system):
        ov.append(("controller", "case", scenario["case"]))
    for comp, params in sorted(scenario["parameters"].items()):
        for name, value in sorted(params.items()):
            try:
                i = system.component(comp)
            except KeyError as e:
                raise ValueError(f"scenario {scenario['id']}: parameters: {e.args[0]}") from None
            var = system.components[i].variables.get(name)
            if var is None:
                raise ValueError(f"scenario {scenario['id']}: parameters.{comp}.{name}: no such variable")
            ov.append((comp, name, _typed(value, var, f"parameters.{comp}.{name}")))
    return ov


def case_reaches_controller(system: System) -> bool:
    """crashsim::study::case_reaches_controller: the controller's FMU has a parameter ``case``
    (a third-party controller may have one control law only)."""
    return "case" in system.components[system.component("controller")].variables


def v0_max(system: System) -> float:
    """The largest initial speed the vehicle FMU accepts (its ``v0``'s ``max``), m/s."""
    var = system.components[system.component("vehicle")].variables.get("v0")
    return var.max if var is not None and var.max is not None else math.inf


#: crashsim::study::SPEED_TOLERANCE and BRACKET_WIDTH (m/s).
SPEED_TOLERANCE = 2e-3
BRACKET_WIDTH = 1e-5


def _div(a: float, b: float) -> float:
    """``a / b`` as an f64 division (Rust): ±inf or NaN where Python raises ZeroDivisionError."""
    if b == 0.0:
        if a == 0.0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


def search_initial_speed(scenario: dict, v0_max: float, precrash) -> dict:
    """crashsim::study::search_initial_speed: ``precrash(v0)`` gives the speed and the rail-tip
    travel at the end of the pre-crash phase; the initial speed whose end speed is within
    SPEED_TOLERANCE of the impact speed, and the barrier distance then.

    The first run, from ``v0 = impact_speed``, measures the speed the phase takes away; the
    second starts that much faster; then secant steps, kept inside the bracket once there is
    one (a step that leaves it, or does not halve the error, is a bisection). The search stops
    within SPEED_TOLERANCE, or when the bracket is BRACKET_WIDTH narrow. It stays at or below
    ``v0_max`` and below a deceleration of 1.5 g over the whole phase; a scenario that needs
    more is refused in its own terms (RuntimeError, the Rust master's message)."""
    sid = scenario["id"]
    target = scenario["impact_speed"]
    pre = scenario["precrash_time"]
    T = rust_display
    if target > v0_max:
        raise RuntimeError(
            f"scenario {sid}: impact_speed = {T(target)} m/s is above {T(v0_max)} m/s, the largest initial "
            f"speed the vehicle FMU accepts (its v0's max)")
    if pre == 0.0:
        return {"v0": target, "barrier_distance": 0.0, "impact_speed": target, "iterations": 0}
    runs = 0

    def f(v0):
        nonlocal runs
        runs += 1
        v, tip = precrash(v0)
        return (v0, v - target, tip)  # (v0, the speed's miss, the rail-tip travel)

    def done(p):
        return {"v0": p[0], "barrier_distance": p[2], "impact_speed": target + p[1], "iterations": runs}

    # The controller can only take speed away: v0 = target is at or below the root, and a
    # deceleration of 1.5 g over the whole phase is above it.
    first = f(target)
    if abs(first[1]) <= SPEED_TOLERANCE:
        return done(first)
    ceiling = target + 1.5 * 9.81 * pre
    top = min(ceiling, v0_max)

    def no_root(p):
        if ceiling > v0_max:
            return RuntimeError(
                f"scenario {sid}: impact_speed = {T(target)} m/s after precrash_time = {T(pre)} s of case "
                f"{scenario['case']} needs an initial speed above {T(v0_max)} m/s, the largest the vehicle "
                f"FMU accepts (from {T(v0_max)} m/s the car meets the barrier at {T(p[1] + target)} m/s): "
                f"lower impact_speed or precrash_time")
        return RuntimeError(
            f"scenario {sid}: no initial speed in [{T(target)}, {T(p[0])}] m/s gives {T(target)} m/s "
            f"after {T(pre)} s (speeds {T(first[1] + target)} and {T(p[1] + target)})")

    if first[1] > 0.0:
        raise RuntimeError(
            f"scenario {sid}: no initial speed in [{T(target)}, {T(top)}] m/s gives {T(target)} m/s after "
            f"{T(pre)} s (from {T(target)} m/s the car meets the barrier at {T(first[1] + target)} m/s: "
            f"faster than it started)")
    lo, hi = first, None
    # Start faster by the speed the phase took away.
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
            # Still below the root: a secant step (at least the speed still missing), up to
            # the ceiling.
            slope = _div(cur[1] - prev[1], cur[0] - prev[0])
            c = cur[0] - _div(cur[1], slope)
            if not (slope > 0.0 and math.isfinite(c)):
                c = cur[0] - cur[1]
            prev, cur = cur, f(min(c, top))
            continue
        if hi[0] - lo[0] < BRACKET_WIDTH:
            return done(lo if abs(lo[1]) <= abs(hi[1]) else hi)
        if runs >= 100:
            raise RuntimeError(f"scenario {sid}: the initial-speed search did not converge")
        c = cur[0] - _div(cur[1] * (cur[0] - prev[0]), cur[1] - prev[1])
        if not (lo[0] < c < hi[0]) or abs(cur[1]) > 0.5 * abs(prev[1]):
            c = 0.5 * (lo[0] + hi[0])
        prev, cur = cur, f(c)


_DEG = 180.0 / math.pi

#: The summary's peaks (crashsim::study::PEAKS): key, component, output, scale; each is the
#: largest value after the impact of ``scale * output`` (a negative scale: of a minimum).
PEAKS = [
    ("max_crush_m", "vehicle", "crush", 1.0),
    ("peak_deceleration_g", "vehicle", "a", -1.0 / 9.81),
    ("max_pitch_deg", "vehicle", "theta", _DEG),
    ("max_pitch_acceleration_rad_s2", "vehicle", "theta_ddot", 1.0),
    ("max_lower_body_displacement_m", "occupant", "lower_body_displacement", 1.0),
    ("max_theta2_deg", "occupant", "theta2", _DEG),
    ("max_theta3_deg", "occupant", "theta3", _DEG),
    ("max_head_displacement_m", "occupant", "head_displacement", 1.0),
]


def summary_quantities(columns: list[str], rows, t_impact: float) -> dict:
    """crashsim::study::Tracker over the rows of a full run: each peak after the impact as
    ``{"value", "time"}`` (the time after the impact; the first row that reaches it), the
    largest |energy residual| of the run, the lowest vehicle speed after the impact."""
    cols = [(key, columns.index(f"{comp}.{out}"), scale) for key, comp, out, scale in PEAKS]
    c_res = columns.index("vehicle.energy_residual")
    c_v = columns.index("vehicle.v")
    peaks = {key: [-math.inf, math.nan] for key, _, _ in cols}
    residual, rebound = 0.0, math.inf
    for row in rows:
        t = float(row[0])
        residual = max(residual, abs(float(row[c_res])))
        if t >= t_impact - 1e-12:
            for key, c, scale in cols:
                v = float(row[c]) * scale
                if v > peaks[key][0]:
                    peaks[key] = [v, t - t_impact]
            rebound = min(rebound, float(row[c_v]))
    out = {key: {"value": v, "time": t} for key, (v, t) in peaks.items()}
    out["energy_residual"] = residual
    out["rebound_speed_m_s"] = rebound
    return out


def run_scenario(system: System, scenario: dict, out_dir: Path) -> dict:
    """Resolves and runs one scenario; writes ``out_dir/<id>.csv``; its summary entry (the
    keys of ``crashsim study --no-criteria``'s)."""
    h = scenario["communication_step"]

    # The search runs only the components the vehicle's outputs depend on (the vehicle and
    # the controller; crashsim::study::search_plan): the occupant feeds nothing back, and the
    # vehicle's outputs are the same bits as in a run of the whole system.
    search = restricted(system, feeding(system, ["vehicle"]))
    cols = ["time"] + search.columns()
    cv = cols.index("vehicle.v")
    cu = cols.index("vehicle.rail_tip_travel_upper")
    cl = cols.index("vehicle.rail_tip_travel_lower")
    names = {c.name for c in search.components}

    def precrash(v0):
        ov = [o for o in overrides(system, scenario, v0, FAR_AWAY) if o[0] in names]
        _, rows = run(search, ov, start=0.0, stop=scenario["precrash_time"], step=h, input_derivatives=True)
        last = rows[-1]
        return float(last[cv]), max(float(last[cu]), float(last[cl]))

    resolved = search_initial_speed(scenario, v0_max(system), precrash)
    columns, rows = run(system, overrides(system, scenario, resolved["v0"], resolved["barrier_distance"]),
                        start=0.0, stop=scenario["precrash_time"] + scenario["after_impact"], step=h,
                        input_derivatives=True)
    with open(out_dir / f"{scenario['id']}.csv", "w", newline="\n") as f:
        f.write(",".join(columns) + "\n")
        for row in rows:
            f.write(",".join(rust_float(float(x)) for x in row) + "\n")
    q = summary_quantities(columns, rows, scenario["precrash_time"])
    entry = {"title": scenario["title"], "case": scenario["case"],
             "case_applied": case_reaches_controller(system)}
    entry.update({key: q[key] for key, *_ in PEAKS})
    entry.update({
        "v0_m_s": resolved["v0"],
        "impact_speed_m_s": resolved["impact_speed"],
        "barrier_distance_m": resolved["barrier_distance"],
        "energy_residual": q["energy_residual"],
        "rebound_speed_m_s": q["rebound_speed_m_s"],
        "speed_search_iterations": resolved["iterations"],
        "communication_step_s": h,
    })
    return entry


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="crashsim-fmpy",
        description="Runs the crash study's scenarios with the fmpy master: OUT/<id>.csv and "
                    "OUT/summary.json (resolved initial speed, barrier distance, peaks), as "
                    "crashsim study --no-criteria does.",
    )
    p.add_argument("--ssp", default=None, help="the system (default: the crash.ssp in this package)")
    p.add_argument("--out", default="results-fmpy", help="output folder (default: results-fmpy)")
    p.add_argument("--scenario", action="append", default=[], metavar="FILE.json",
                   help="a scenario (or a list of them) as JSON, instead of the built-in ones")
    p.add_argument("--only", default=None, metavar="ID,ID", help="run only these scenarios")
    p.add_argument("--step", type=parse_step, default=None, metavar="H",
                   help="communication step for every scenario, s (1e-6 to 0.1)")
    p.add_argument("--list", action="store_true", help="print the scenarios as JSON and exit")
    p.add_argument("--version", action="version", version=f"%(prog)s {data.version()}")
    a = p.parse_args(argv)
    try:
        if a.scenario:
            scenarios = []
            for path in a.scenario:
                try:
                    text = Path(path).read_text()
                except OSError as e:
                    raise ValueError(f"{path}: {e.strerror or e}") from None
                scenarios.extend(read_scenarios(text, str(path)))
        else:
            scenarios = read_scenarios(data.scenarios_path().read_text(), str(data.scenarios_path()))
        only = [x for x in a.only.split(",") if x] if a.only is not None else None
        scenarios = select(scenarios, only, a.step)
        if a.list:
            print(json.dumps(scenarios, indent=2))
            return 0
        system = load_system(a.ssp if a.ssp is not None else data.ssp_path())
        summary, failed = {}, []
        try:
            check_parameters(system, scenarios)
            out = Path(a.out)
            out.mkdir(parents=True, exist_ok=True)
            for s in scenarios:
                try:
                    e = run_scenario(system, s, out)
                except Exception as err:  # noqa: BLE001 - as crashsim: a failed scenario fails alone
                    summary[s["id"]] = {"title": s["title"], "case": s["case"], "error": str(err)}
                    failed.append(s["id"])
                    print(f"crashsim-fmpy: {err}", file=sys.stderr)
                    continue
                summary[s["id"]] = e
                print(f"{s['id']}: v0 = {e['v0_m_s']!r} m/s, barrier at {e['barrier_distance_m']!r} m "
                      f"-> {out / (s['id'] + '.csv')}")
        finally:
            system.close()
        (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        print(f"wrote {out / 'summary.json'}")
        if failed:
            print(f"crashsim-fmpy: error: {len(failed)} of {len(scenarios)} scenarios failed (the others' "
                  f"results are in {out}; summary.json marks the failed ones)", file=sys.stderr)
            return 1
        return 0
    except (ValueError, OSError, RuntimeError, KeyError) as e:
        print(f"crashsim-fmpy: error: {e.args[0] if isinstance(e, KeyError) else e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
