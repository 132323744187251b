"""The shared FMI 2.0 Co-Simulation layer (fmi2cs), tested through each FMU of conftest.FMU_IDS.

Nothing here knows the model: variables are picked from the modelDescription (the first Real input,
the first output, the first fixed parameter with a range...). Each refused call must return
fmi2Error (3), log a message in category logStatusError that names what was wrong, and leave the
instance working.
"""

from __future__ import annotations

import re
import ctypes
import inspect
import json
import math
import os
import random
import subprocess
import sys
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave, fmi2FMUstate, fmi2ModelExchange, fmi2ValueReference
from fmpy.validation import validate_fmu

from fmi_helpers import (
    FMI2_COMMON_FUNCTIONS,
    FMI2_CS_ALL_FUNCTIONS,
    FMI2_CS_FUNCTIONS,
    ROOT,
    Instance,
    bits,
    extracted,
    first_var,
    fmi2Error,
    fmi2Fatal,
    fmi2OK,
)

HERE = Path(__file__).resolve().parent


def rust_fmt(x: float) -> str:
    """A float as Rust's `{}` prints it (shortest round-trip digits, never an exponent)."""
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return np.format_float_positional(x, trim="-")


def step_size(inst: Instance) -> float:
    de = inst.ex.md.defaultExperiment
    return float(de.stepSize) if de is not None and de.stepSize else 1e-3


def real_input(inst):
    v = first_var(inst.ex, lambda v: v.causality == "input" and v.type == "Real")
    assert v is not None, "the battery needs a Real input"
    return v


def an_output(inst):
    v = first_var(inst.ex, lambda v: v.causality == "output")
    assert v is not None, "the battery needs an output"
    return v


def fixed_parameter(inst, with_range=False):
    v = first_var(inst.ex, lambda v: v.causality == "parameter" and v.variability == "fixed"
                  and (not with_range or v.max is not None or v.min is not None))
    assert v is not None, "the battery needs a fixed parameter" + (" with a range" if with_range else "")
    return v


def still_works(inst: Instance):
    """The instance accepts normal calls after a refusal: a step (if initialized) and a read."""
    out = an_output(inst)
    inst.log.clear()
    inst.step_ok(step_size(inst))
    st, _ = inst.get_as(out.type, [out.valueReference])
    assert st == fmi2OK, inst.log.text()
    assert not [r for r in inst.log.records if r.status != fmi2OK], inst.log.text()


# ---- the binary ---------------------------------------------------------------------------------


def test_fmpy_validate_reports_no_problems(any_fmu):
    problems = validate_fmu(str(any_fmu))
    assert problems == [], "\n".join(problems)
    r = subprocess.run([str(ROOT / ".venv/bin/fmpy"), "validate", str(any_fmu)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "No problems found" in r.stdout, r.stdout + r.stderr


def test_function_list_matches_what_fmpy_binds():
    """The explicit list of 34 names is exactly what FMPy's FMU2Slave loads."""
    bound = sorted(n for n, _ in inspect.getmembers(FMU2Slave) if n.startswith("fmi2"))
    assert len(FMI2_COMMON_FUNCTIONS) == 25 and len(FMI2_CS_FUNCTIONS) == 9
    assert sorted(FMI2_CS_ALL_FUNCTIONS) == bound


def test_shared_library_exports_every_fmi2_cs_function(any_fmu):
    ex = extracted(any_fmu)
    so = ex.library
    assert so.name == f"{ex.model_identifier}.so" and so.is_file(), f"{so} missing from the FMU"
    r = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    exported = {line.split()[-1] for line in r.stdout.splitlines() if len(line.split()) >= 3
                and line.split()[1] in "TtWi"}
    missing = [f for f in FMI2_CS_ALL_FUNCTIONS if f not in exported]
    assert not missing, f"{so.name} does not export {missing}"


def test_types_platform_and_version(any_fmu, make_instance):
    inst = make_instance(any_fmu)
    assert inst.slave.getTypesPlatform() == "default"
    assert inst.slave.getVersion() == "2.0"


# ---- bad input battery ----------------------------------------------------------------------------


def test_unknown_value_reference_get_and_set(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="unknown_vr").init()
    bad = max(v.valueReference for v in inst.ex.md.modelVariables) + 1000
    n = len(inst.ex.md.modelVariables)
    for ty in ("Real", "Integer", "Boolean"):
        st, _ = inst.get_as(ty, [bad])
        inst.expect_refused(st, f"fmi2Get{ty}: unknown value reference {bad}", f"0..{n - 1}")
        st = inst.set_as(ty, [bad], [0])
        inst.expect_refused(st, f"fmi2Set{ty}: unknown value reference {bad}")
    # A refused multi-value set changes nothing, not even the valid value before the bad one.
    u = real_input(inst)
    before = inst.get(u.name)
    st = inst.set_as("Real", [u.valueReference, bad], [before + 1.0, 0.0])
    inst.expect_refused(st, f"unknown value reference {bad}")
    assert inst.get(u.name) == before
    still_works(inst)


def test_type_mismatch(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="mismatch").init()
    non_real = first_var(inst.ex, lambda v: v.type in ("Integer", "Boolean"))
    if non_real is not None:
        pairs = [(non_real, "Real")]
    else:
        pairs = []
    pairs.append((real_input(inst), "Integer"))
    for var, wrong in pairs:
        st = inst.set_as(wrong, [var.valueReference], [1])
        inst.expect_refused(st, f"fmi2Set{wrong}: value reference {var.valueReference} is {var.name} "
                                f"of type {var.type}, not {wrong}")
        st, _ = inst.get_as(wrong, [var.valueReference])
        inst.expect_refused(st, f"fmi2Get{wrong}:", var.name, f"of type {var.type}")
    still_works(inst)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused(any_fmu, make_instance, value):
    inst = make_instance(any_fmu, name="nonfinite").init()
    u = real_input(inst)
    before = inst.get(u.name)
    st = inst.set_as("Real", [u.valueReference], [value])
    inst.expect_refused(st, f"fmi2SetReal: {u.name} = {rust_fmt(value)} is not a finite number")
    assert bits(inst.get(u.name)) == bits(before), "the refused value was stored"
    still_works(inst)


def test_non_finite_parameter_is_refused_in_initialization(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="nonfinite_par")
    p = first_var(inst.ex, lambda v: v.causality == "parameter" and v.type == "Real")
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    st = inst.set_as("Real", [p.valueReference], [math.nan])
    inst.expect_refused(st, f"fmi2SetReal: {p.name} = NaN is not a finite number")
    assert inst.exit_init() == fmi2OK, inst.log.text()
    assert inst.get(p.name) == float(p.start)
    still_works(inst)


def test_setting_a_calculated_output_is_refused(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="set_output")
    y = an_output(inst)
    assert y.initial in (None, "calculated")
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    for phase in ("InitializationMode", "StepComplete"):
        st = inst.set_as(y.type, [y.valueReference], [1])
        inst.expect_refused(st, f"fmi2Set{y.type}: cannot set {y.name} (vr {y.valueReference})",
                            "its causality is output")
        if phase == "InitializationMode":
            assert inst.exit_init() == fmi2OK, inst.log.text()
    still_works(inst)


def test_setting_a_fixed_parameter_after_initialization_is_refused(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="fixed_after_init").init()
    p = fixed_parameter(inst)
    start = inst.get(p.name)
    other = start + 1 if p.type != "Boolean" else (not start)
    st = inst.set_as(p.type, [p.valueReference], [other])
    rec = inst.expect_refused(st, f"fmi2Set{p.type}: cannot set {p.name} (vr {p.valueReference})",
                              "fixed parameter", "StepComplete")
    assert inst.get(p.name) == start, rec
    still_works(inst)


def test_out_of_range_parameter_at_exit_initialization(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="out_of_range")
    p = fixed_parameter(inst, with_range=True)
    lo = float(p.min) if p.min is not None else None
    hi = float(p.max) if p.max is not None else None
    bad = hi + max(abs(hi), 1.0) * 0.5 if hi is not None else lo - max(abs(lo), 1.0) * 0.5
    if p.type == "Integer":
        bad = math.floor(bad) + 1 if hi is not None else math.ceil(bad) - 1
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.set(**{p.name: bad})  # accepted here: ranges are checked at fmi2ExitInitializationMode
    rng = f"[{rust_fmt(lo) if lo is not None else '-inf'}, {rust_fmt(hi) if hi is not None else '+inf'}]"
    inst.expect_refused(inst.exit_init(), f"fmi2ExitInitializationMode: {p.name} = {rust_fmt(bad)} "
                                          f"is outside its allowed range {rng}")
    # Reading an output in initialization mode checks the same and says so.
    y = an_output(inst)
    st, _ = inst.get_as(y.type, [y.valueReference])
    inst.expect_refused(st, f"fmi2Get{y.type}: {p.name} = {rust_fmt(bad)} is outside its allowed range")
    # Still in InitializationMode: the value can be fixed and the exit succeeds.
    inst.set(**{p.name: float(p.start) if p.type == "Real" else int(p.start)})
    assert inst.exit_init() == fmi2OK, inst.log.text()
    still_works(inst)


@pytest.mark.parametrize("h", [0.0, -1e-3, math.nan, math.inf])
def test_do_step_with_bad_step_size(any_fmu, make_instance, h):
    inst = make_instance(any_fmu, name="bad_h").init()
    st = inst.do_step(0.0, h)
    inst.expect_refused(st, f"fmi2DoStep: communicationStepSize = {rust_fmt(h)} must be > 0 and finite")
    still_works(inst)  # from t = 0: the refused call did not advance time


def test_do_step_with_wrong_communication_point(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="bad_t").init()
    h = step_size(inst)
    inst.step_ok(h)
    for t in (0.5, 0.0, math.nan):  # ahead, back to the start, not a number
        st = inst.do_step(t, h)
        inst.expect_refused(st, f"fmi2DoStep: currentCommunicationPoint = {rust_fmt(t)} "
                                f"does not match the FMU's time {rust_fmt(h)}")
    # Time did not move: the next step from t = h is accepted.
    still_works(inst)
    st = inst.raw("fmi2GetRealStatus", 2, ctypes.byref(ctypes.c_double()))  # fmi2LastSuccessfulTime
    assert st == fmi2OK


def test_step_past_stop_time_is_refused(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="stop").init(start=0.0, stop=0.01)
    st = inst.do_step(0.0, 0.02)
    inst.expect_refused(st, "fmi2DoStep", "stopTime = 0.01")
    inst.step_ok(0.01)


def test_calls_in_the_wrong_state(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="wrong_state")
    h = step_size(inst)
    y = an_output(inst)
    u = real_input(inst)
    # Instantiated
    inst.expect_refused(inst.do_step(0.0, h), "illegal call sequence: fmi2DoStep in state Instantiated")
    inst.expect_refused(inst.get_as(y.type, [y.valueReference])[0],
                        f"illegal call sequence: fmi2Get{y.type} in state Instantiated")
    inst.expect_refused(inst.exit_init(), "illegal call sequence: fmi2ExitInitializationMode in state Instantiated")
    inst.expect_refused(inst.raw("fmi2Terminate"), "illegal call sequence: fmi2Terminate in state Instantiated")
    # InitializationMode
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.expect_refused(inst.enter_init(),
                        "illegal call sequence: fmi2EnterInitializationMode in state InitializationMode")
    inst.expect_refused(inst.setup(), "illegal call sequence: fmi2SetupExperiment in state InitializationMode")
    inst.expect_refused(inst.do_step(0.0, h), "illegal call sequence: fmi2DoStep in state InitializationMode")
    assert inst.exit_init() == fmi2OK, inst.log.text()
    # StepComplete
    inst.expect_refused(inst.exit_init(), "illegal call sequence: fmi2ExitInitializationMode in state StepComplete")
    inst.expect_refused(inst.raw("fmi2CancelStep"), "illegal call sequence: fmi2CancelStep in state StepComplete")
    still_works(inst)
    # Terminated
    assert inst.raw("fmi2Terminate") == fmi2OK
    inst.expect_refused(inst.do_step(inst.time, h), "illegal call sequence: fmi2DoStep in state Terminated")
    inst.expect_refused(inst.set_as("Real", [u.valueReference], [0.0]),
                        "illegal call sequence: fmi2SetReal in state Terminated")
    assert inst.get_as(y.type, [y.valueReference])[0] == fmi2OK  # reads are still allowed
    # Reset brings it back to Instantiated and it runs again.
    assert inst.raw("fmi2Reset") == fmi2OK
    inst.init()
    still_works(inst)


def test_instantiate_refusals_return_null_and_log_why(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="host")
    guid = inst.ex.md.guid
    wrong = "{00000000-0000-0000-0000-000000000000}"
    assert inst.instantiate_raw(name="g", guid=wrong) is None
    r = inst.log.find("fmi2Instantiate: GUID", f'"{wrong}"', guid, status=fmi2Error, category="logStatusError")
    assert r is not None, inst.log.text()
    inst.log.clear()
    assert inst.instantiate_raw(name="g", guid=ctypes.c_char_p(None)) is None
    assert inst.log.find("GUID NULL does not match", status=fmi2Error) is not None, inst.log.text()
    inst.log.clear()
    assert inst.instantiate_raw(name="me", fmu_type=fmi2ModelExchange) is None
    assert inst.log.find("fmi2Instantiate: fmuType = 0", "Co-Simulation", status=fmi2Error) is not None, inst.log.text()
    inst.log.clear()
    for empty in ("", "   ", ctypes.c_char_p(None)):
        assert inst.instantiate_raw(name=empty) is None
        assert inst.log.find("instanceName must be a non-empty string", status=fmi2Error) is not None, inst.log.text()
        inst.log.clear()
    # The host instance (instantiated before all this) is unaffected.
    inst.init()
    still_works(inst)


@pytest.mark.parametrize("callbacks", ["null logger", "null struct"])
def test_without_logger_nothing_crashes(any_fmu, make_instance, callbacks):
    inst = make_instance(any_fmu, name="quiet", with_logger=(callbacks != "null logger"), instantiate=False)
    if callbacks == "null struct":
        c = inst.instantiate_raw(callbacks=None)
    else:
        c = inst.instantiate_raw()
    assert c
    inst.c = inst.slave.component = c
    h = step_size(inst)
    u = real_input(inst)
    bad = max(v.valueReference for v in inst.ex.md.modelVariables) + 1
    assert inst.do_step(0.0, h) == fmi2Error  # wrong state, nothing to log to
    # The GUID refusal with no logger returns NULL quietly.
    assert inst.instantiate_raw(name="x", guid="{nope}", callbacks=None) is None
    inst.init()
    assert inst.set_as("Real", [u.valueReference], [math.nan]) == fmi2Error
    assert inst.get_as("Real", [bad])[0] == fmi2Error
    assert inst.do_step(0.0, -1.0) == fmi2Error
    assert inst.raw("fmi2GetReal", None, 1, (ctypes.c_double * 1)()) == fmi2Error
    inst.step_ok(h)
    assert inst.log.records == []


def test_null_arrays_with_nonzero_count(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="nulls").init()
    u = real_input(inst)
    buf = (ctypes.c_double * 1)()
    vr = (fmi2ValueReference * 1)(u.valueReference)
    inst.expect_refused(inst.raw("fmi2GetReal", None, 1, buf), "fmi2GetReal: vr is NULL but its length is 1")
    inst.expect_refused(inst.raw("fmi2GetReal", vr, 1, None), "fmi2GetReal: value is NULL but its length is 1")
    inst.expect_refused(inst.raw("fmi2SetReal", None, 1, buf), "fmi2SetReal: vr is NULL but its length is 1")
    inst.expect_refused(inst.raw("fmi2SetReal", vr, 1, None), "fmi2SetReal: value is NULL but its length is 1")
    inst.expect_refused(inst.raw("fmi2GetInteger", None, 2, (ctypes.c_int * 2)()),
                        "fmi2GetInteger: vr is NULL but its length is 2")
    inst.expect_refused(inst.raw("fmi2SetBoolean", vr, 1, None), "fmi2SetBoolean: value is NULL")
    inst.expect_refused(inst.raw("fmi2GetFMUstate", None), "fmi2GetFMUstate: FMUstate pointer is NULL")
    # NULL with count 0 is fine.
    assert inst.raw("fmi2GetReal", None, 0, None) == fmi2OK
    assert inst.raw("fmi2SetReal", None, 0, None) == fmi2OK
    # A NULL or foreign component is refused (nothing to log to) and does not crash.
    assert inst.fn("fmi2DoStep")(None, 0.0, 1e-3, 1) == fmi2Error
    assert inst.fn("fmi2GetReal")(ctypes.c_void_p(id(buf)), vr, 1, buf) == fmi2Error
    inst.fn("fmi2FreeInstance")(None)
    still_works(inst)


# ---- panic hook ------------------------------------------------------------------------------------


def run_panic_probe(fmu: Path, function: str) -> dict:
    code = (
        "import json, sys; sys.path.insert(0, sys.argv[1]); import fmi_helpers; "
        "print('RESULT' + json.dumps(fmi_helpers.panic_probe(sys.argv[2], sys.argv[3])))"
    )
    env = dict(os.environ)
    env.pop("FMI2CS_TEST_PANIC", None)
    r = subprocess.run([sys.executable, "-c", code, str(HERE), str(fmu), function],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, f"the process did not survive (rc {r.returncode}):\n{r.stdout}\n{r.stderr}"
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("RESULT")]
    assert line, r.stdout + r.stderr
    return json.loads(line[-1][len("RESULT"):])


@pytest.mark.parametrize("function", ["fmi2DoStep", "fmi2ExitInitializationMode"])
def test_panic_becomes_fatal_and_the_process_survives(any_fmu, function):
    res = run_panic_probe(any_fmu, function)
    assert res["setup"] == fmi2OK and res["enter"] == fmi2OK
    if function == "fmi2DoStep":
        assert res["exit"] == fmi2OK
    assert res["panic_call"] == fmi2Fatal, res
    fatal = [r for r in res["log"] if r["status"] == fmi2Fatal]
    assert len(fatal) == 1, res["log"]
    assert fatal[0]["category"] == "logStatusFatal" and fatal[0]["instance"] == "doomed"
    assert f"{function}: internal error (panic: test hook: panic on purpose in {function})" in fatal[0]["message"]
    assert "unusable" in fatal[0]["message"]
    # Every later call on that instance returns fmi2Fatal; whatever it logs says so (status fatal).
    assert res["after"] == {k: fmi2Fatal for k in res["after"]}, res["after"]
    for r in res["log_after"]:
        assert r["status"] == fmi2Fatal and r["category"] == "logStatusFatal" and "Fatal" in r["message"], r
    assert res["freed"]
    # A fresh instance in the same process works.
    assert res["fresh_steps"] == [fmi2OK] * 3 and res["fresh_get"] == fmi2OK
    assert res["fresh_log"] == []


def test_panic_env_var_is_read_at_instantiate(any_fmu, make_instance):
    """Setting the variable after fmi2Instantiate has no effect on that instance."""
    inst = make_instance(any_fmu, name="late_env")
    os.environ["FMI2CS_TEST_PANIC"] = "fmi2DoStep"
    try:
        inst.init()
        inst.step_ok(step_size(inst))
    finally:
        del os.environ["FMI2CS_TEST_PANIC"]


# ---- FMU state (generic part) --------------------------------------------------------------------


def test_serialized_state_round_trip_is_bit_exact_for_awkward_floats(any_fmu, make_instance):
    """Random doubles (full mantissas, tiny and huge exponents) in the inputs survive
    serialize -> deserialize -> set bit for bit."""
    a = make_instance(any_fmu, name="a").init()
    inputs = [v for v in a.ex.md.modelVariables if v.causality == "input" and v.type == "Real"]
    rng = random.Random(1234)
    for trial in range(20):
        vals = []
        for v in inputs:
            x = rng.choice([rng.uniform(-1, 1), rng.uniform(-1e3, 1e3) * 10 ** rng.randint(-300, 300),
                            5e-324 * rng.randint(1, 1000), 0.1 * rng.randint(1, 9), -0.0])
            lo = float(v.min) if v.min is not None else -math.inf
            hi = float(v.max) if v.max is not None else math.inf
            vals.append(min(max(x, lo), hi))
        assert a.set_as("Real", [v.valueReference for v in inputs], vals) == fmi2OK, a.log.text()
        s = a.get_state()
        data = a.serialize(s)
        b = make_instance(any_fmu, name=f"b{trial}")
        st, s2 = b.deserialize(data)
        assert st == fmi2OK, b.log.text()
        assert b.set_state(s2) == fmi2OK, b.log.text()
        got = [b.get(v.name) for v in inputs]
        assert [bits(x) for x in got] == [bits(x) for x in vals], (vals, got)
        assert a.free_state(s) == fmi2OK and b.free_state(s2) == fmi2OK
        b.free()


def test_bad_serialized_buffers_are_refused(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="deser").init()
    h = step_size(inst)
    inst.step_ok(h)
    s = inst.get_state()
    data = inst.serialize(s)
    assert len(data) > 20
    cases = {
        "truncated": data[: len(data) // 2],
        "one byte short": data[:-1],
        "random bytes": bytes(random.Random(7).getrandbits(8) for _ in range(len(data))),
        "empty JSON object": b"{}",
        "foreign GUID": data.replace(inst.ex.md.guid.encode(), b"{11111111-2222-3333-4444-555555555555}"),
        "unknown format": re.sub(rb"\"format\":\"[^\"]*\"", b"\"format\":\"not-an-fmu-state\"", data, count=1),
    }
    assert cases["foreign GUID"] != data and cases["unknown format"] != data
    expected = {
        "foreign GUID": "belongs to",
        "unknown format": "unknown FMU state format",
    }
    for what, buf in cases.items():
        st, state = inst.deserialize(buf)
        inst.expect_refused(st, "fmi2DeSerializeFMUstate:", expected.get(what, "not a serialized FMU state of this FMU"))
        assert not state.value, f"{what}: a state was returned"
    # A NULL buffer with a nonzero size.
    st = inst.raw("fmi2DeSerializeFMUstate", None, 10, ctypes.byref(fmi2FMUstate()))
    inst.expect_refused(st, "fmi2DeSerializeFMUstate: serializedState is NULL but its length is 10")
    # A freed state is refused by set/serialize; a second free is refused.
    assert inst.free_state(s) == fmi2OK and not s.value
    s_dead = inst.get_state()
    dead = fmi2FMUstate(s_dead.value)
    assert inst.free_state(s_dead) == fmi2OK
    inst.expect_refused(inst.set_state(dead), "fmi2SetFMUstate: FMUstate is NULL, freed")
    inst.expect_refused(inst.raw("fmi2SerializedFMUstateSize", dead, ctypes.byref(ctypes.c_size_t())),
                        "fmi2SerializedFMUstateSize: FMUstate is NULL, freed")
    inst.expect_refused(inst.raw("fmi2FreeFMUstate", ctypes.byref(dead)), "fmi2FreeFMUstate", "already freed")
    # The good buffer still works, and so does the instance.
    st, good = inst.deserialize(data)
    assert st == fmi2OK and inst.set_state(good) == fmi2OK, inst.log.text()
    assert inst.free_state(good) == fmi2OK
    inst.time = h * 1  # the state was taken at t = h
    still_works(inst)


def test_reset_restores_start_values(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="reset")
    p = first_var(inst.ex, lambda v: v.causality == "parameter" and v.type == "Real"
                  and v.min is not None and v.max is not None and float(v.min) < float(v.start) < float(v.max))
    u = real_input(inst)
    lo, hi, start = float(p.min), float(p.max), float(p.start)
    new = (start + hi) / 2
    inst.init(**{p.name: new})
    assert inst.get(p.name) == new
    inst.set(**{u.name: 0.25})
    h = step_size(inst)
    for _ in range(5):
        inst.step_ok(h)
    assert inst.raw("fmi2Reset") == fmi2OK
    # Back to Instantiated: reads refused, and the time is the start time again.
    assert inst.get_as("Real", [p.valueReference])[0] == fmi2Error
    inst.log.clear()
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    assert inst.get(p.name) == start
    assert inst.get(u.name) == float(u.start or 0.0)
    assert inst.exit_init() == fmi2OK
    inst.expect_refused(inst.do_step(5 * h, h), "does not match the FMU's time 0")
    inst.step_ok(h)


def test_inconsistent_serialized_state_is_refused(any_fmu, make_instance):
    """A well-formed buffer of this FMU whose snapshot is inconsistent (state StepComplete but no model,
    as in a state taken in Instantiated and edited) must be refused with fmi2Error by
    fmi2DeSerializeFMUstate or fmi2SetFMUstate; it must never make a later call panic (fmi2Fatal)."""
    src = make_instance(any_fmu, name="src")
    s = src.get_state()  # taken in Instantiated: "model": null
    data = json.loads(src.serialize(s))
    assert data["snapshot"]["state"] == "Instantiated" and data["snapshot"]["model"] is None
    data["snapshot"]["state"] = "StepComplete"
    inst = make_instance(any_fmu, name="victim")
    st, state = inst.deserialize(json.dumps(data).encode())
    if st == fmi2OK:
        st = inst.set_state(state)
    if st == fmi2OK:
        st = inst.do_step(0.0, step_size(inst))
        assert st != fmi2Fatal, f"the corrupt state was accepted and fmi2DoStep panicked:\n{inst.log.text()}"
    inst.expect_refused(st, "FMU state")
    inst.init()
    still_works(inst)


def test_reading_back_a_parameter_during_initialization(any_fmu, make_instance):
    """Ranges are checked at fmi2ExitInitializationMode and when *outputs* are read during
    initialization; reading back a parameter or an input is a plain read and returns the value set."""
    inst = make_instance(any_fmu, name="readback")
    p = fixed_parameter(inst, with_range=True)
    bad = float(p.max) + 1.0 if p.max is not None else float(p.min) - 1.0
    if p.type == "Integer":
        bad = int(bad)
    u = real_input(inst)
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.set(**{p.name: bad})
    st, val = inst.get_as(p.type, [p.valueReference])
    assert st == fmi2OK and val == [bad], f"reading {p.name} back: status {st}; log:\n{inst.log.text()}"
    st, val = inst.get_as("Real", [u.valueReference])
    assert st == fmi2OK, f"reading input {u.name}: status {st}; log:\n{inst.log.text()}"
    inst.expect_refused(inst.exit_init(), f"{p.name} = {rust_fmt(bad)} is outside its allowed range")


def test_unsupported_functions_are_refused_with_a_reason(any_fmu, make_instance):
    inst = make_instance(any_fmu, name="unsupported").init()
    u = real_input(inst)
    y = first_var(inst.ex, lambda v: v.causality == "output" and v.type == "Real")
    vr = lambda r: (fmi2ValueReference * 1)(r)  # noqa: E731
    st = inst.raw("fmi2SetRealInputDerivatives", vr(u.valueReference), 1, (ctypes.c_int * 1)(1),
                  (ctypes.c_double * 1)(1.0))
    if inst.ex.md.coSimulation.canInterpolateInputs:
        assert st == fmi2OK, inst.log.text()
        st = inst.raw("fmi2SetRealInputDerivatives", vr(u.valueReference), 1, (ctypes.c_int * 1)(2),
                      (ctypes.c_double * 1)(1.0))
        inst.expect_refused(st, "fmi2SetRealInputDerivatives: derivative order 2", u.name)
    else:
        inst.expect_refused(st, "fmi2SetRealInputDerivatives", "canInterpolateInputs")
    inst.expect_refused(inst.raw("fmi2GetRealOutputDerivatives", vr(y.valueReference), 1, (ctypes.c_int * 1)(1),
                                 (ctypes.c_double * 1)()), "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder")
    inst.expect_refused(inst.raw("fmi2GetDirectionalDerivative", None, 0, None, 0, None, None),
                        "fmi2GetDirectionalDerivative: not provided")
    inst.expect_refused(inst.raw("fmi2GetString", vr(0), 1, (ctypes.c_char_p * 1)()),
                        "fmi2GetString: unknown value reference 0")
    inst.expect_refused(inst.raw("fmi2SetDebugLogging", 1, 1, (ctypes.c_char_p * 1)(b"nope")),
                        'fmi2SetDebugLogging: unknown log category "nope"')
    k = ctypes.c_int()
    st = inst.raw("fmi2GetStatus", 0, ctypes.byref(k))
    inst.expect_refused(st, "fmi2GetStatus: status kind 0 is not available", expected=2, category="logStatusWarning",
                        log_status=1)
    # Call tracing through logCalls.
    assert inst.raw("fmi2SetDebugLogging", 1, 1, (ctypes.c_char_p * 1)(b"logCalls")) == fmi2OK
    inst.step_ok(step_size(inst))
    assert inst.log.find("fmi2DoStep(currentCommunicationPoint=0", category="logCalls"), inst.log.text()
    d = ctypes.c_double()
    assert inst.raw("fmi2GetRealStatus", 2, ctypes.byref(d)) == fmi2OK and d.value == pytest.approx(step_size(inst))
    assert inst.raw("fmi2Terminate") == fmi2OK
    b = ctypes.c_int()
    assert inst.raw("fmi2GetBooleanStatus", 3, ctypes.byref(b)) == fmi2OK and b.value == 1
