"""dist/crash.fmu, the whole crash system as one FMU, in masters this project did not write.

* FMPy ``simulate_fmu`` at the FMU's own communication step (1 ms): every output at every
  communication point is bit-identical to ``crashsim study`` (the validation run, and case 5 with
  the initial-speed search inside the FMU, whose resolved ``vehicle.v0`` and
  ``vehicle.barrier_distance`` read back after initialization).
* An outer step that is not a multiple of the internal one (2.5 ms): the inner system still steps
  on crashsim's grid (a look-ahead to each off-grid point, undone at the next step), so the
  points both grids share are bit-identical and every peak is within 0.1 %.
* ``resources/controller.fmu`` replaced by the PI fixture in a copy of the zip: case 2 with the
  search meets the barrier at 55 km/h within 0.01 m/s, and the skipped bindings are logged.
* FMU states (get, set, serialize, deserialize) give the same continuation; the folders the inner
  FMUs were unpacked into are gone after ``fmi2FreeInstance``.
* rust-fmi's ``fmi-sim`` (installed into target/tools by ``cargo install fmi-sim --locked``; the test
  is skipped, with the reason, only when it cannot be installed) runs it once.

Run with ``-s`` to see the figures.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from fmi_helpers import DIST, ROOT, require_fmu

CRASHSIM = ROOT / "target" / "release" / "crashsim"
SSP = DIST / "crash.ssp"
V55 = 55.0 / 3.6
#: The issue's case 5: impact speed as given there, 1.5 s of control, 0.4 s after the impact.
CASE5 = {"case": 5, "impact_speed": 15.2778, "precrash_time": 1.5}
TOOLS = ROOT / "target" / "tools"


@pytest.fixture(scope="module")
def crash_fmu() -> Path:
    return require_fmu(DIST / "crash.fmu")


#: crash.fmu's editions: FMI 2.0 (dist/crash.fmu) and FMI 3.0 (dist/fmi3/crash.fmu, the same
#: library through its fmi3* functions, the same resources).
EDITIONS = {"fmi2": "crash.fmu", "fmi3": "fmi3/crash.fmu"}


def outputs_of(fmu: Path) -> list[str]:
    md = read_model_description(str(fmu))
    return [v.name for v in md.modelVariables if v.causality == "output"]


def read_csv(path: Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: np.array([float(r[i]) for r in data]) for i, name in enumerate(header)}


def study(tmp_path_factory, name: str, scenario: dict) -> tuple[dict[str, np.ndarray], dict]:
    """``crashsim study`` of one scenario: its CSV (columns time and component.output) and its
    summary entry."""
    if not CRASHSIM.is_file() or not SSP.is_file():
        pytest.fail(f"{CRASHSIM} or {SSP} missing: run ./build.sh", pytrace=False)
    out = tmp_path_factory.mktemp(name)
    spec = out / "scenario.json"
    spec.write_text(json.dumps(scenario))
    r = subprocess.run(
        [str(CRASHSIM), "study", "--ssp", str(SSP), "--scenario", str(spec), "--out", str(out / "r")],
        cwd=ROOT, capture_output=True, text=True, timeout=900,
    )
    assert r.returncode == 0, r.stderr
    summary = json.loads((out / "r" / "summary.json").read_text())[scenario["id"]]
    return read_csv(out / "r" / f"{scenario['id']}.csv"), summary


def simulate(fmu: Path, stop: float, interval: float, start_values: dict, **kw):
    return simulate_fmu(
        str(fmu), start_values=start_values, stop_time=stop, output_interval=interval,
        output=outputs_of(fmu) + ["vehicle.v0", "vehicle.barrier_distance"], **kw,
    )


def assert_bit_identical(result, ref: dict[str, np.ndarray], every: int = 1) -> int:
    """Every output column at every communication point of ``result`` equals ``ref`` (whose rows
    are every ``every``-th of the result's... or the reverse: ``ref[::every]``)."""
    t = result["time"]
    ref_t = ref["time"][::every]
    assert len(t) == len(ref_t), (len(t), len(ref_t))
    np.testing.assert_allclose(t, ref_t, rtol=0, atol=1e-12)
    compared = 0
    for name in result.dtype.names:
        if name in ("time", "vehicle.v0", "vehicle.barrier_distance"):
            continue
        got = np.asarray(result[name], dtype=float)
        want = ref[name][::every]
        bad = np.nonzero(got != want)[0]
        assert bad.size == 0, f"{name}: first difference at t = {t[bad[0]]}: {got[bad[0]]!r} != {want[bad[0]]!r}"
        compared += 1
    return compared


@pytest.fixture(scope="module")
def validation_ref(tmp_path_factory):
    return study(tmp_path_factory, "validation", {
        "id": "validation", "title": "Validation", "case": 1, "impact_speed": 16.1, "precrash_time": 0.0})


@pytest.fixture(scope="module")
def case5_ref(tmp_path_factory):
    return study(tmp_path_factory, "case5", {"id": "case5", "title": "Case 5", **CASE5})


@pytest.mark.parametrize("edition", EDITIONS)
def test_validation_run_is_bit_identical_to_crashsim(edition, validation_ref):
    crash_fmu = require_fmu(DIST / EDITIONS[edition])
    ref, _ = validation_ref
    t0 = time.perf_counter()
    r = simulate(crash_fmu, 0.4, 1e-3, {"controller.case": 1, "vehicle.v0": 16.1, "vehicle.barrier_distance": 0.0})
    elapsed = time.perf_counter() - t0
    n = assert_bit_identical(r, ref)
    print(f"\nvalidation ({edition}): {n} outputs x {len(r)} points bit-identical to crashsim ({elapsed:.2f} s)")
    assert n == len(outputs_of(crash_fmu))


@pytest.mark.parametrize("edition", EDITIONS)
def test_case5_with_the_search_in_the_fmu_is_bit_identical_to_crashsim(edition, case5_ref):
    crash_fmu = require_fmu(DIST / EDITIONS[edition])
    ref, summary = case5_ref
    t0 = time.perf_counter()
    r = simulate(crash_fmu, 1.9, 1e-3, {
        "controller.case": 5, "search_initial_speed": True,
        "impact_speed": CASE5["impact_speed"], "precrash_time": CASE5["precrash_time"]})
    elapsed = time.perf_counter() - t0
    n = assert_bit_identical(r, ref)
    # The resolved values read back, from the first point on.
    assert r["vehicle.v0"][0] == summary["v0_m_s"]
    assert np.all(r["vehicle.v0"] == summary["v0_m_s"])
    assert r["vehicle.barrier_distance"][0] == summary["barrier_distance_m"]
    print(f"\ncase 5 ({edition}): v0 = {r['vehicle.v0'][0]!r} m/s, barrier {r['vehicle.barrier_distance'][0]!r} m; "
          f"{n} outputs x {len(r)} points bit-identical ({elapsed:.2f} s with the search)")


PEAKS = {  # the study's peaks after the impact: (output, scale)
    "max_crush_m": ("vehicle.crush", 1.0),
    "peak_deceleration_g": ("vehicle.a", -1.0 / 9.81),
    "max_pitch_deg": ("vehicle.theta", 180.0 / math.pi),
    "max_lower_body_displacement_m": ("occupant.lower_body_displacement", 1.0),
    "max_theta2_deg": ("occupant.theta2", 180.0 / math.pi),
    "max_theta3_deg": ("occupant.theta3", 180.0 / math.pi),
    "max_head_displacement_m": ("occupant.head_displacement", 1.0),
}


def test_an_outer_step_that_is_not_a_multiple_keeps_crashsims_grid(crash_fmu, case5_ref):
    ref, summary = case5_ref
    r = simulate(crash_fmu, 1.9, 2.5e-3, {
        "controller.case": 5, "search_initial_speed": True,
        "impact_speed": CASE5["impact_speed"], "precrash_time": CASE5["precrash_time"]})
    # The shared points (every 5 ms: every 2nd outer point, every 5th of crashsim's) are exact.
    shared = r[::2]
    ref5 = {k: v[::5] for k, v in ref.items()}
    n = assert_bit_identical(shared, ref5)
    assert n > 0
    impact = CASE5["precrash_time"]
    after = r["time"] >= impact - 1e-12
    lines = []
    for key, (name, scale) in PEAKS.items():
        got = np.max(np.asarray(r[name])[after] * scale)
        want = summary[key]["value"]
        lines.append(f"{key}: {got:.6g} vs {want:.6g} ({(got - want) / abs(want):+.2e})")
        assert abs(got - want) <= 1e-3 * abs(want), lines[-1]
    print("\nouter step 2.5 ms, peaks against crashsim at 1 ms:\n  " + "\n  ".join(lines))


def with_controller(crash_fmu: Path, controller: Path, out: Path) -> Path:
    """A copy of crash.fmu whose resources/controller.fmu is ``controller`` (no rebuild)."""
    with zipfile.ZipFile(crash_fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            if item.filename == "resources/controller.fmu":
                dst.write(controller, item.filename)
            else:
                dst.writestr(item, src.read(item.filename))
    return out


def logged_initialization(make_instance, fmu: Path, **values):
    """Instantiates ``fmu`` with the project's capturing logger (not FMPy's ``logger=``, whose
    proxy keeps a pointer to the callback after the run), sets ``values`` (name -> (type,
    value)) and initializes: (status of fmi2ExitInitializationMode, the instance)."""
    inst = make_instance(fmu, name="crash")
    inst.instantiate()
    assert inst.setup(0.0, 1.6) == 0
    for name, (ty, value) in values.items():
        assert inst.set_as(ty, [name], [value]) == 0, inst.log.text()
    assert inst.enter_init() == 0
    return inst.exit_init(), inst


def test_swapped_pi_controller_meets_the_barrier_at_55_kmh(crash_fmu, tmp_path, make_instance):
    pi = require_fmu(DIST / "fixtures" / "pi_controller.fmu")
    fmu = with_controller(crash_fmu, pi, tmp_path / "crash_pi.fmu")
    r = simulate(fmu, 1.6, 1e-3, {
        "controller.case": 2, "search_initial_speed": True, "impact_speed": V55, "precrash_time": 1.5})
    k = int(np.argmin(np.abs(r["time"] - 1.5)))
    assert abs(r["time"][k] - 1.5) < 1e-9
    v_impact = r["vehicle.v"][k]
    print(f"\nPI controller swapped in: v0 = {r['vehicle.v0'][0]:.6f} m/s, v at the barrier = {v_impact:.6f} m/s")
    assert abs(v_impact - V55) <= 0.01
    # The car touches the barrier there: the rail tips have just reached it.
    assert r["vehicle.crush"][k] <= 1e-3 and r["vehicle.crush"][-1] > 0.0
    # crash.fmu reports 0 for what the PI controller does not output, and says so.
    assert np.all(r["controller.slip_estimate_front"] == 0.0)
    st, inst = logged_initialization(make_instance, fmu, **{"controller.case": ("Integer", 2)})
    assert st == 0, inst.log.text()
    assert inst.log.find("resources/controller.fmu is not the FMU crash.fmu was built with (modelIdentifier pi_controller)",
                         status=1), inst.log.text()
    assert inst.log.find("controller.slip_estimate_front: the component's FMU has no such output", status=1), \
        inst.log.text()


def test_a_controller_without_a_contract_output_is_refused(crash_fmu, tmp_path, make_instance):
    broken = require_fmu(DIST / "fixtures" / "pi_controller_broken.fmu")
    fmu = with_controller(crash_fmu, broken, tmp_path / "crash_broken.fmu")
    st, inst = logged_initialization(make_instance, fmu)
    assert st == 3, inst.log.text()
    assert inst.log.find("fmi2ExitInitializationMode", "suspension_force_rear", status=3), inst.log.text()


def test_an_inner_fmus_refusal_reaches_the_outer_logger_naming_the_component(crash_fmu, make_instance):
    # Both within their ranges, but the vehicle refuses a fade longer than the stroke.
    st, inst = logged_initialization(make_instance, crash_fmu, **{
        "vehicle.actuator_stroke": ("Real", 0.01), "vehicle.actuator_fade": ("Real", 0.02)})
    assert st == 3, inst.log.text()
    inner = inst.log.find("vehicle: ", "actuator_fade = 0.02 must not exceed actuator_stroke = 0.01 m", status=3)
    assert inner and inner.message.startswith("vehicle: "), inst.log.text()
    # crash.fmu's own refusal says why, too.
    own = inst.log.find("fmi2ExitInitializationMode: ", "actuator_fade = 0.02", status=3)
    assert own and own.message.startswith("fmi2ExitInitializationMode: "), inst.log.text()


def fresh_temp_entries(before: set[str]) -> set[str]:
    return set(os.listdir(tempfile.gettempdir())) - before


def test_fmu_state_round_trip_and_temp_folders_removed_at_free(crash_fmu):
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(crash_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(str(crash_fmu))
    try:
        before = set(os.listdir(tempfile.gettempdir()))
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="crash", instanceName="c")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=0.5)
        fmu.setReal([vr["vehicle.v0"], vr["vehicle.barrier_distance"]], [16.1, 0.0])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        assert fresh_temp_entries(before), "the inner FMUs are unpacked into temporary folders"
        t, h = 0.0, 1e-3
        for _ in range(50):
            fmu.doStep(t, h)
            t += h
        watch = [vr["occupant.head_displacement"], vr["vehicle.crush"], vr["vehicle.v"]]
        state = fmu.getFMUState()
        blob = fmu.serializeFMUState(state)

        def run(n):
            nonlocal t
            out = []
            for _ in range(n):
                fmu.doStep(t, 2.5e-3)  # off-grid on purpose: the look-ahead is in the state too
                t += 2.5e-3
                out.append(fmu.getReal(watch))
            return out

        t_saved = t
        first = run(20)
        fmu.setFMUState(state)
        t = t_saved
        assert run(20) == first
        restored = fmu.deserializeFMUState(blob)
        fmu.setFMUState(restored)
        t = t_saved
        assert run(20) == first
        fmu.freeFMUState(state)
        fmu.freeFMUState(restored)
        fmu.terminate()
        fmu.freeInstance()
        left = fresh_temp_entries(before)
        assert not left, f"left in {tempfile.gettempdir()} after fmi2FreeInstance: {sorted(left)}"
    finally:
        shutil.rmtree(unzip, ignore_errors=True)


def fmi_sim() -> Path:
    """rust-fmi's fmi-sim, installed once into target/tools (`cargo install fmi-sim --locked`);
    skips the test, saying why, when it cannot be installed."""
    exe = TOOLS / "bin" / "fmi-sim"
    if exe.is_file():
        return exe
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("fmi-sim cannot be installed: no cargo on PATH")
    t0 = time.perf_counter()
    r = subprocess.run([cargo, "install", "fmi-sim", "--locked", "--root", str(TOOLS)],
                       capture_output=True, text=True, timeout=1800)
    print(f"\ncargo install fmi-sim --locked --root {TOOLS}: exit {r.returncode} in {time.perf_counter() - t0:.0f} s")
    if r.returncode != 0 or not exe.is_file():
        pytest.skip("fmi-sim cannot be installed (cargo install fmi-sim --locked failed):\n"
                    + r.stderr[-2000:])
    return exe


def read_fmi_sim_csv(path: Path) -> dict[str, np.ndarray]:
    """fmi-sim's CSV: a header of names, values as Rust prints them (Booleans as true/false)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    conv = {"true": 1.0, "false": 0.0}
    return {name.strip('"'): np.array([conv.get(r[i], None) if r[i] in conv else float(r[i]) for r in data])
            for i, name in enumerate(header)}


@pytest.mark.parametrize("edition", EDITIONS)
def test_fmi_sim_runs_the_validation_run_bit_identical_to_crashsim(edition, validation_ref, tmp_path):
    crash_fmu = require_fmu(DIST / EDITIONS[edition])
    exe = fmi_sim()
    ref, _ = validation_ref
    out = tmp_path / "out.csv"
    cmd = [str(exe), "--model", str(crash_fmu), "-o", str(out), "co-simulation",
           "--init-values", "controller.case=1", "--init-values", "vehicle.v0=16.1",
           "--init-values", "vehicle.barrier_distance=0", "--step", "0.001", "-f", "0.4", "-n", "0"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env={**os.environ, "RUST_BACKTRACE": "0"})
    assert r.returncode == 0, r.stderr[-3000:] + r.stdout[-3000:]
    got = read_fmi_sim_csv(out)
    # fmi-sim adds up its time (t += step, so 0.009000000000000001): the inner grid of crash.fmu
    # is crashsim's all the same.
    t = got["time"]
    assert len(t) == 401 and abs(t[-1] - 0.4) < 1e-12, (len(t), t[-1])
    np.testing.assert_allclose(t, ref["time"], rtol=0, atol=1e-12)
    names = outputs_of(crash_fmu)
    for name in names:
        bad = np.nonzero(got[name] != ref[name])[0]
        assert bad.size == 0, f"{name}: first difference at t = {t[bad[0]]}: {got[name][bad[0]]!r} != {ref[name][bad[0]]!r}"
    print(f"\nfmi-sim ({edition}): {len(names)} outputs x {len(t)} points bit-identical to crashsim")
