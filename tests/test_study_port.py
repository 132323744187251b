"""The Python port of the study (python/crashsim_fmpy/study.py, the command ``crashsim-fmpy``)
against the Rust master (``crashsim study``): both read the same scenario file and run on
dist/crash.ssp.

* Case 2 (ABS), the scenario with an initial-speed search: the port's search must resolve the
  same initial speed, barrier distance and impact speed in the same number of runs, its summary
  must hold the same keys with the same peaks (value and time), bit for bit, and its CSV must be
  the same bytes. (master.py's loop is checked bit for bit by test_masters_agree.py; this checks
  what study.py adds on top of it: the search, the barrier placement, the peaks.)
* A table of bad scenarios and settings: each is refused by both masters, with the same message
  where the Rust master's message is its own (Scenario::validate, check_unique_ids, the
  parameter checks against the FMUs, the search); where the Rust master's message is serde's
  (a wrong JSON type, an unknown or missing key), both name the value or the key.

Run with ``-s`` to see the figures and the time the port takes for case 2.
"""

from __future__ import annotations

import json
import subprocess
import time

import pytest

from study_fixture import CRASHSIM, PEAK_KEYS, ROOT, SSP, crashsim_fmpy, require_built  # noqa: F401

RUST_PREFIX = "crashsim: "
PY_PREFIX = "crashsim-fmpy: error: "


@pytest.fixture(scope="module")
def study_port(crashsim_fmpy):  # noqa: F811
    from crashsim_fmpy import study

    return study


@pytest.fixture(scope="module")
def scenarios_file(tmp_path_factory):
    """The Rust master's built-in scenarios (``crashsim scenarios``), the input of both masters."""
    require_built()
    r = subprocess.run([str(CRASHSIM), "scenarios"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    path = tmp_path_factory.mktemp("scenarios") / "scenarios.json"
    path.write_text(r.stdout)
    return path


def rust_study(out, *args):
    return subprocess.run(
        [str(CRASHSIM), "study", "--ssp", str(SSP), "--out", str(out), "--no-criteria", *args],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )


def port_study(study_port, capsys, out, *args):
    """``crashsim-fmpy --ssp dist/crash.ssp --out OUT ARGS`` in this process: (status, stderr)."""
    capsys.readouterr()
    try:
        status = study_port.main(["--ssp", str(SSP), "--out", str(out), *args])
    except SystemExit as e:  # argparse's usage errors
        status = e.code
    return status, capsys.readouterr().err


@pytest.fixture(scope="module")
def case2(tmp_path_factory, scenarios_file, study_port):
    """Case 2 by both masters: (rust summary entry, port summary entry, rust dir, port dir,
    seconds the port took)."""
    base = tmp_path_factory.mktemp("case2")
    r = rust_study(base / "rust", "--scenario", str(scenarios_file), "--only", "case2")
    assert r.returncode == 0, r.stderr + r.stdout
    t0 = time.perf_counter()
    status = study_port.main(["--ssp", str(SSP), "--scenario", str(scenarios_file), "--only", "case2",
                              "--out", str(base / "port")])
    seconds = time.perf_counter() - t0
    assert status == 0, "crashsim-fmpy --only case2 failed"
    rust = json.loads((base / "rust" / "summary.json").read_text())["case2"]
    port = json.loads((base / "port" / "summary.json").read_text())["case2"]
    return rust, port, base / "rust", base / "port", seconds


def test_case2_search_resolves_the_rust_masters_initial_speed(case2):
    rust, port, _, _, seconds = case2
    print(f"\ncase 2 through the Python port: {seconds:.1f} s ({port['speed_search_iterations']} search runs "
          f"and the full run)")
    for key in ("v0_m_s", "barrier_distance_m", "impact_speed_m_s"):
        print(f"{key}: python {port[key]!r}, rust {rust[key]!r}")
    # The search ran (case 2 meets 55 km/h only from a higher initial speed) ...
    assert rust["speed_search_iterations"] >= 2, rust
    assert port["v0_m_s"] > port["impact_speed_m_s"] + 1.0, port
    # ... and made the Rust master's runs.
    assert port["speed_search_iterations"] == rust["speed_search_iterations"]
    for key in ("v0_m_s", "barrier_distance_m", "impact_speed_m_s"):
        assert port[key] == rust[key], f"{key}: python {port[key]!r}, rust {rust[key]!r}"


def test_case2_summary_has_the_rust_masters_keys_and_peaks(case2):
    rust, port, _, _, _ = case2
    assert set(PEAK_KEYS) <= set(rust), "the Rust summary lacks peaks the study tests know"
    assert set(port) == set(rust), (
        f"keys only in the Rust summary: {sorted(set(rust) - set(port))}; "
        f"only in the port's: {sorted(set(port) - set(rust))}"
    )
    diff = {k: (port[k], rust[k]) for k in rust if port[k] != rust[k]}
    for k in PEAK_KEYS:
        print(f"{k}: python {port[k]['value']!r} @ {port[k]['time']!r} s, "
              f"rust {rust[k]['value']!r} @ {rust[k]['time']!r} s")
    assert not diff, f"the port's summary differs from the Rust master's: {diff}"


def test_case2_csv_is_the_rust_masters_bytes(case2):
    _, _, rust_dir, port_dir, _ = case2
    a, b = (rust_dir / "case2.csv").read_bytes(), (port_dir / "case2.csv").read_bytes()
    assert a.count(b"\n") > 1000
    assert a == b, "case2.csv of the Python port differs from the Rust master's"


# --- what both masters refuse ----------------------------------------------------------------

BASE = {"id": "bad", "title": "t", "case": 2, "impact_speed": 15.0, "precrash_time": 1.5}


def with_(**kw):
    s = dict(BASE)
    for k, v in kw.items():
        if v is None:
            s.pop(k, None)
        else:
            s[k] = v
    return s


def params(comp, name, value):
    return with_(parameters={comp: {name: value}})


# (name, scenario file content (None: the built-in scenarios), extra arguments, how the messages
# compare: "same" (the Rust master's own message: identical after the program's prefix) or a
# list of texts both must contain).
REFUSALS = [
    ("unknown key", with_(impact_sped=3), [], ["impact_sped"]),
    ("missing key", with_(precrash_time=None), [], ["precrash_time"]),
    ("case out of range", with_(case=7), [], "same"),
    ("case not an integer", with_(case=2.5), [], ["2.5"]),
    ("case a Boolean", with_(case=True), [], ["true"]),
    ("impact speed negative", with_(impact_speed=-1), [], "same"),
    ("impact speed a Boolean", with_(impact_speed=True), [], ["true"]),
    ("impact speed a string", with_(impact_speed="15"), [], ['"15"']),
    ("precrash time too long", with_(precrash_time=11), [], "same"),
    ("after impact negative", with_(after_impact=-0.1), [], "same"),
    ("step zero", with_(communication_step=0), [], "same"),
    ("step that does not divide the phases", with_(communication_step=7e-4), [], "same"),
    ("end between two points", with_(after_impact=0.4005), [], "same"),
    ("id with a space", with_(id="a b"), [], "same"),
    ("id too long", with_(id="x" * 101), [], "same"),
    ("title of two lines", with_(title="two\nlines"), [], "same"),
    ("title a number", with_(title=5), [], ["5", "string"]),
    ("v0 set by the scenario", params("vehicle", "v0", 5), [], "same"),
    ("barrier set by the scenario", params("vehicle", "barrier_distance", 3), [], "same"),
    ("case set by the scenario", params("controller", "case", 5), [], "same"),
    ("parameter value a string", params("vehicle", "mu_peak", "high"), [], "same"),
    ("parameters of a component not an object", with_(parameters={"vehicle": 5}), [], ["5"]),
    ("unknown component", params("ecu", "gain", 1.0), [], "same"),
    ("unknown parameter", params("vehicle", "mu_peek", 0.8), [], "same"),
    ("parameter out of its FMU range", params("vehicle", "mass", 1e-300), [], "same"),
    ("parameter of another type", params("vehicle", "mass", True), [], "same"),
    ("an output as a parameter", params("vehicle", "v", 1.0), [], "same"),
    ("empty list", [], [], "same"),
    ("two scenarios with one id", [BASE, BASE], [], "same"),
    ("ids that differ only in case", [with_(id="Twin"), with_(id="twin")], [], "same"),
    ("unknown --only", None, ["--only", "nope"], "same"),
    ("--only after a bad id", None, ["--only", "case2,nope"], "same"),
    ("--step out of range", None, ["--step", "5"],
     ["5 s is outside the allowed range [0.000001, 0.1] s of a communication step"]),
    ("--step not a number", None, ["--step", "1ms"], ['"1ms" is not a number (a communication step in s)']),
    ("--step that does not divide the phases", None, ["--only", "case2", "--step", "7e-4"], "same"),
]


def last_line(text: str, prefix: str) -> str | None:
    lines = [ln[len(prefix):] for ln in text.splitlines() if ln.startswith(prefix)]
    return lines[-1] if lines else None


@pytest.mark.parametrize("name, scenario, args, compare", REFUSALS, ids=[r[0] for r in REFUSALS])
def test_both_masters_refuse(name, scenario, args, compare, tmp_path, scenarios_file, study_port, capsys):
    if scenario is None:
        file = scenarios_file
    else:
        file = tmp_path / "bad.json"
        file.write_text(json.dumps(scenario))
    args = ["--scenario", str(file), *args]
    r = rust_study(tmp_path / "rust", *args)
    status, err = port_study(study_port, capsys, tmp_path / "port", *args)
    rust_msg = last_line(r.stderr, RUST_PREFIX) or last_line(r.stderr, "error: ")
    port_msg = last_line(err, PY_PREFIX)
    print(f"\n{name}:\n  rust:   {rust_msg}\n  python: {port_msg}")
    assert r.returncode != 0, f"the Rust master accepts it: {r.stderr}"
    assert status != 0, f"the Python port accepts it: {err}"
    assert rust_msg is not None, r.stderr
    assert port_msg is not None, err
    assert not (tmp_path / "rust").exists() and not (tmp_path / "port").exists(), "refused after writing --out"
    if compare == "same":
        assert port_msg == rust_msg
    else:
        for text in compare:
            assert text in rust_msg and text in port_msg, f"{text!r} not named by both"


def test_both_masters_fail_a_search_beyond_the_vehicles_v0_range_alike(tmp_path, study_port, capsys):
    """90 m/s at the barrier after 1.5 s of ABS needs an initial speed above the vehicle's v0
    max (100 m/s): the search, capped there, fails the scenario in its own terms (crashsim's
    issue 11, (8)). Both masters make the same two pre-crash runs and write the same error."""
    file = tmp_path / "fast.json"
    file.write_text(json.dumps(with_(id="fast", impact_speed=90)))
    r = rust_study(tmp_path / "rust", "--scenario", str(file))
    status, err = port_study(study_port, capsys, tmp_path / "port", "--scenario", str(file))
    assert r.returncode != 0 and status != 0, (r.stderr, err)
    rust = json.loads((tmp_path / "rust" / "summary.json").read_text())["fast"]
    port = json.loads((tmp_path / "port" / "summary.json").read_text())["fast"]
    print(f"\nrust:   {rust['error']}\npython: {port['error']}")
    assert "needs an initial speed above 100 m/s" in rust["error"], rust
    assert port == rust
    assert not (tmp_path / "port" / "fast.csv").exists()
