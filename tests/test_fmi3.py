"""The FMI 3.0 editions (dist/fmi3/<id>.fmu) through FMPy: each validates, holds the same library
as its FMI 2.0 edition (which exports exactly the functions of fmi3Functions.h beside the fmi2*
ones), declares the same variables with the same value references plus the independent variable
time, and simulate_fmu driven with the same inputs and steps gives outputs bit-identical to the
FMI 2.0 edition's: the vehicle's validation run, the occupant on a prescribed crash pulse, the
controller's relay sequence in each case. Hostile calls through ctypes where cheap."""

from __future__ import annotations

import ctypes
import xml.etree.ElementTree as ET
import math
import subprocess
from ctypes import CFUNCTYPE, POINTER, c_bool, c_char_p, c_double, c_int, c_size_t, c_uint32, c_void_p
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import listed_fmus
from fmi_helpers import DIST, ROOT, extracted, fmi3_functions, require_fmu

IDS = listed_fmus()
FMI3 = DIST / "fmi3"


def fmi2_fmu(fmu_id: str) -> Path:
    return require_fmu(DIST / f"{fmu_id}.fmu")


def fmi3_fmu(fmu_id: str) -> Path:
    return require_fmu(FMI3 / f"{fmu_id}.fmu")


def defined_functions(so: Path) -> set[str]:
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True,
                         check=True).stdout
    return {f[2] for f in (ln.split() for ln in out.splitlines()) if len(f) == 3 and f[1] in "TtWi"}


# ---- the packages ---------------------------------------------------------------------------------


@pytest.mark.parametrize("fmu_id", IDS)
def test_validates(fmu_id):
    path = fmi3_fmu(fmu_id)
    assert validate_fmu(str(path)) == []
    r = subprocess.run([str(ROOT / ".venv/bin/fmpy"), "validate", str(path)], capture_output=True, text=True)
    assert r.returncode == 0 and "No problems found" in r.stdout, r.stdout + r.stderr
    md = read_model_description(str(path))
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == fmu_id


@pytest.mark.parametrize("fmu_id", IDS)
def test_same_library_as_the_fmi2_edition_exporting_both_sets(fmu_id):
    two, three = extracted(fmi2_fmu(fmu_id)).unzipdir, extracted(fmi3_fmu(fmu_id)).unzipdir
    so2 = Path(two) / "binaries" / "linux64" / f"{fmu_id}.so"
    so3 = Path(three) / "binaries" / "x86_64-linux" / f"{fmu_id}.so"
    assert so3.read_bytes() == so2.read_bytes(), "one build serves both editions"
    dll2 = Path(two) / "binaries" / "win64" / f"{fmu_id}.dll"
    dll3 = Path(three) / "binaries" / "x86_64-windows" / f"{fmu_id}.dll"
    assert dll2.is_file() == dll3.is_file()
    if dll2.is_file():
        assert dll3.read_bytes() == dll2.read_bytes()
    assert sorted(p.name for p in (Path(three) / "binaries").iterdir()) == \
        sorted({"linux64": "x86_64-linux", "win64": "x86_64-windows"}[p.name]
               for p in (Path(two) / "binaries").iterdir())
    exported = defined_functions(so3)
    assert {f for f in exported if f.startswith("fmi3")} == fmi3_functions()
    assert len({f for f in exported if f.startswith("fmi2")}) == 34
    doc = (Path(three) / "documentation" / "index.html").read_text()
    assert "<dd>3.0 Co-Simulation" in doc and "instantiationToken" in doc


TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@pytest.mark.parametrize("fmu_id", IDS)
def test_same_variables_and_value_references_plus_time(fmu_id):
    md2 = read_model_description(str(fmi2_fmu(fmu_id)))
    md3 = read_model_description(str(fmi3_fmu(fmu_id)))
    assert md3.instantiationToken != md2.guid
    v3 = {v.name: v for v in md3.modelVariables}
    for v in md2.modelVariables:
        w = v3.pop(v.name)
        assert (w.valueReference, w.causality, w.variability, w.initial) == \
            (v.valueReference, v.causality, v.variability, v.initial), v.name
        assert w.type == TYPES[v.type], v.name
        # FMI 3.0 gives the unit through a declared type named after it (as the Reference FMUs do).
        unit3 = w.declaredType.unit if w.declaredType is not None else w.unit
        assert (unit3, w.min, w.max, w.start, w.description) == (v.unit, v.min, v.max, v.start, v.description), v.name
    time = v3.pop("time")
    n = len(md2.modelVariables)
    assert (time.causality, time.type, time.declaredType.unit, time.valueReference) == ("independent", "Float64", "s", n)
    # A model that interpolates its inputs (canInterpolateInputs in FMI 2.0) takes each
    # continuous Real input's first derivative through one more input der(u), after time, whose
    # derivative attribute names u: what fmi2SetRealInputDerivatives sets in FMI 2.0.
    interpolated = [v for v in md2.modelVariables if md2.coSimulation.canInterpolateInputs
                    and v.causality == "input" and v.type == "Real" and v.variability == "continuous"]
    for k, u in enumerate(interpolated):
        d = v3.pop(f"der({u.name})")
        assert (d.valueReference, d.causality, d.type, d.start) == (n + 1 + k, "input", "Float64", "0"), d.name
        assert d.derivative is not None and d.derivative.name == u.name, d.name
    assert not v3, f"only in FMI 3.0: {sorted(v3)}"
    assert (fmu_id == "occupant") == bool(interpolated)
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    assert [u.variable.name for u in md3.initialUnknowns] == [u.variable.name for u in md2.initialUnknowns]
    cs = md3.coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate and not cs.hasEventMode  # FMPy's names
    # The sampled controller declares its default sample period as its fixed internal step.
    fixed = ET.parse(extracted(fmi3_fmu(fmu_id)).unzipdir + "/modelDescription.xml").getroot() \
        .find("CoSimulation").get("fixedInternalStepSize")
    if fmu_id == "abs":
        period = next(v for v in md2.modelVariables if v.name == "sample_period")
        assert fixed is not None and float(fixed) == float(period.start), (fixed, period.start)
    else:
        assert fixed is None, fixed
    assert md3.defaultExperiment.stepSize == md2.defaultExperiment.stepSize


# ---- both editions, same inputs, same steps: the same bits ----------------------------------------


def both(fmu_id, **kw):
    """simulate_fmu on the FMI 2.0 and the FMI 3.0 edition with the same arguments."""
    return (simulate_fmu(str(fmi2_fmu(fmu_id)), **kw), simulate_fmu(str(fmi3_fmu(fmu_id)), **kw))


def assert_bit_identical(r2, r3, names):
    assert len(r2) == len(r3) and len(r2) > 10
    assert np.array_equal(r2["time"], r3["time"])
    for n in names:
        a, b = np.asarray(r2[n]), np.asarray(r3[n])
        if a.dtype.kind == "f":
            same = a.view(np.uint64) == b.astype(np.float64).view(np.uint64)
        else:
            same = a.astype(np.int64) == b.astype(np.int64)
        assert same.all(), f"{n} differs first at t = {r2['time'][np.argmin(same)]}"


def outputs_of(fmu_id):
    return [v.name for v in read_model_description(str(fmi2_fmu(fmu_id))).modelVariables
            if v.causality == "output"]


def test_vehicle_validation_run_is_bit_identical():
    names = outputs_of("vehicle")
    r2, r3 = both("vehicle", start_values={"v0": 16.1, "barrier_distance": 0.0}, stop_time=0.3,
                  output_interval=1e-3, output=names)
    assert_bit_identical(r2, r3, names)
    assert 0.55 <= r3["crush"].max() <= 0.70 and r3["v"][-1] < 0.0, "the validation run crushed and rebounded"


def half_sine_pulse(peak=300.0, duration=0.08, v0=16.1, t_end=0.2, h=1e-3):
    """A crash-like deceleration a(t) = -peak sin(pi t / duration), then rest, as an FMPy input
    table (x, v, a consistent; the other motion inputs 0)."""
    t = np.arange(0.0, t_end + h / 2, h)
    w = math.pi / duration
    s = np.minimum(t, duration)
    v = v0 - peak / w * (1 - np.cos(w * s))
    x = v0 * s - peak / w * (s - np.sin(w * s) / w) + v * (t - s)
    a = np.where(t < duration, -peak * np.sin(w * t), 0.0)
    sig = np.zeros(len(t), dtype=[("time", np.float64), ("x", np.float64), ("v", np.float64), ("a", np.float64)])
    sig["time"], sig["x"], sig["v"], sig["a"] = t, x, v, a
    return sig


def test_occupant_on_a_prescribed_pulse_is_bit_identical():
    """FMPy sets no input derivatives, so the FMI 2.0 edition holds its inputs over each step as
    the FMI 3.0 one does (it has no input derivatives)."""
    names = outputs_of("occupant")
    r2, r3 = both("occupant", input=half_sine_pulse(), stop_time=0.2, output_interval=1e-3, output=names)
    assert_bit_identical(r2, r3, names)
    assert r3["belt_force_upper"].max() > 1000.0, "the pulse loaded the belt"


def relay_inputs(n=400, h=1e-3, v=20.0, r=0.3):
    """Slow slip sines per axle that cross the release (0.30) and apply (0.18) slips several times."""
    k = np.arange(n + 1)
    sf = 0.25 + 0.15 * np.sin(2 * np.pi * k / 80)
    sr = 0.24 + 0.12 * np.sin(2 * np.pi * k / 50 + 1.0)
    sig = np.zeros(n + 1, dtype=[("time", np.float64), ("v", np.float64), ("omega_front", np.float64),
                                 ("omega_rear", np.float64), ("theta", np.float64)])
    sig["time"], sig["v"] = k * h, v
    sig["omega_front"], sig["omega_rear"] = v * (1 - sf) / r, v * (1 - sr) / r
    sig["theta"] = 0.01 * np.sin(2 * np.pi * k / 120)
    return sig


@pytest.mark.parametrize("case", [1, 2, 3, 4, 5])
def test_controller_relay_sequence_is_bit_identical(case):
    names = outputs_of("abs")
    r2, r3 = both("abs", start_values={"case": case, "sample_period": 1e-3}, input=relay_inputs(),
                  stop_time=0.4, output_interval=1e-3, output=names)
    assert_bit_identical(r2, r3, names)
    switches = np.count_nonzero(np.diff(r3["brake_applied_front"].astype(int)))
    assert (switches == 0) if case == 1 else (switches >= 8), f"case {case}: {switches} relay switches"


def test_fmi_sim_runs_the_vehicle_editions_to_the_same_numbers(tmp_path):
    """rust-fmi's fmi-sim, which imports FMI 2.0 and FMI 3.0 (installed by test_crash_fmu's
    helper), runs the vehicle's validation run on both editions: the same numbers."""
    from test_crash_fmu import fmi_sim, read_fmi_sim_csv
    exe = fmi_sim()
    runs = {}
    for edition, fmu in (("fmi2", fmi2_fmu("vehicle")), ("fmi3", fmi3_fmu("vehicle"))):
        out = tmp_path / f"{edition}.csv"
        cmd = [str(exe), "--model", str(fmu), "-o", str(out), "co-simulation",
               "--init-values", "v0=16.1", "--init-values", "barrier_distance=0",
               "--step", "0.001", "-f", "0.3", "-n", "0"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"{edition}: " + r.stderr[-3000:] + r.stdout[-3000:]
        runs[edition] = read_fmi_sim_csv(out)
    two, three = runs["fmi2"], runs["fmi3"]
    assert len(two["time"]) == 301
    assert 0.5 < two["crush"].max() < 0.7, two["crush"].max()
    for name, col in two.items():
        assert name in three, name
        bad = np.nonzero(col != three[name])[0]
        assert bad.size == 0, f"{name}: first difference at row {bad[0]}: {col[bad[0]]!r} != {three[name][bad[0]]!r}"


# ---- hostile calls through ctypes -----------------------------------------------------------------

LOG_MESSAGE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
OK, ERROR = 0, 3


@pytest.fixture
def lib():
    """The FMI 3.0 vehicle's library with the prototypes these checks call, and the messages its
    logMessage got."""
    path = fmi3_fmu("vehicle")
    ex = extracted(path)
    so = ctypes.CDLL(str(Path(ex.unzipdir) / "binaries" / "x86_64-linux" / "vehicle.so"))
    so.fmi3InstantiateCoSimulation.restype = c_void_p
    so.fmi3InstantiateCoSimulation.argtypes = [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool,
                                               POINTER(c_uint32), c_size_t, c_void_p, LOG_MESSAGE, c_void_p]
    for f in ("fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate", "fmi3Reset"):
        getattr(so, f).argtypes = [c_void_p]
    so.fmi3FreeInstance.argtypes = [c_void_p]
    so.fmi3FreeInstance.restype = None
    so.fmi3GetFloat64.argtypes = [c_void_p, POINTER(c_uint32), c_size_t, POINTER(c_double), c_size_t]
    so.fmi3DoStep.argtypes = [c_void_p, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool),
                              POINTER(c_bool), POINTER(c_double)]
    messages: list[tuple[int, str]] = []
    logger = LOG_MESSAGE(lambda env, status, cat, msg: messages.append((status, msg.decode())))
    token = read_model_description(str(path)).instantiationToken.encode()
    made = []

    def instantiate(token=token, event_mode=False):
        c = so.fmi3InstantiateCoSimulation(b"hostile", token, None, False, False, event_mode, False,
                                           None, 0, None, logger, None)
        if c:
            made.append(c)
        return c

    yield so, instantiate, messages
    for c in made:
        so.fmi3FreeInstance(c)


def test_hostile_calls_are_refused_with_a_logged_reason(lib):
    so, instantiate, messages = lib
    # No instance: an error, no crash (and nothing to log to).
    b = c_bool()
    t = c_double()
    assert so.fmi3ExitInitializationMode(None) == ERROR
    assert so.fmi3DoStep(None, 0.0, 1e-3, False, b, b, b, t) == ERROR
    so.fmi3FreeInstance(None)
    # A wrong token, and event mode, which the FMU does not have.
    assert not instantiate(token=b"{00000000-0000-0000-0000-000000000000}")
    assert "does not match this FMU's" in messages.pop()[1]
    assert not instantiate(event_mode=True)
    assert "has no Event Mode" in messages.pop()[1]
    c = instantiate()
    assert c and not messages
    # The wrong state, a call of Event Mode, wrong nValues, an unknown value reference.
    assert so.fmi3ExitInitializationMode(c) == ERROR
    assert messages.pop() == (ERROR, "illegal call sequence: fmi3ExitInitializationMode in state Instantiated")
    assert so.fmi3EnterEventMode(c) == ERROR
    assert messages.pop()[1].startswith("fmi3EnterEventMode: refused in state Instantiated: this FMU has no Event Mode")
    md = read_model_description(str(fmi3_fmu("vehicle")))
    time_vr = next(v.valueReference for v in md.modelVariables if v.name == "time")
    so.fmi3EnterInitializationMode.argtypes = [c_void_p, c_bool, c_double, c_double, c_bool, c_double]
    assert so.fmi3EnterInitializationMode(c, False, 0.0, 0.0, True, 1.0) == OK
    vrs = (c_uint32 * 1)(time_vr)
    out = (c_double * 2)()
    assert so.fmi3GetFloat64(c, vrs, 1, out, 2) == ERROR
    assert "nValues = 2 but nValueReferences = 1" in messages.pop()[1]
    assert so.fmi3GetFloat64(c, (c_uint32 * 1)(time_vr + 1), 1, out, 1) == ERROR
    assert f"unknown value reference {time_vr + 1}" in messages.pop()[1]
    # time reads as the FMU's time; a step after fmi3Terminate is refused.
    assert so.fmi3ExitInitializationMode(c) == OK
    e, term, early, last = c_bool(True), c_bool(True), c_bool(True), c_double()
    assert so.fmi3DoStep(c, 0.0, 1e-3, False, e, term, early, last) == OK
    assert (e.value, term.value, early.value, last.value) == (False, False, False, 1e-3)
    assert so.fmi3GetFloat64(c, vrs, 1, out, 1) == OK and out[0] == 1e-3
    assert so.fmi3Terminate(c) == OK
    assert so.fmi3DoStep(c, 1e-3, 1e-3, False, e, term, early, last) == ERROR
    assert messages.pop() == (ERROR, "illegal call sequence: fmi3DoStep in state Terminated")
    assert so.fmi3Reset(c) == OK and not messages
