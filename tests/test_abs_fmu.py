"""The abs controller FMU (dist/abs.fmu) through FMPy: the ABS relay against an independent Python
relay, the sampling, the active-suspension laws, abs-specific refusals, FMU state and instances."""

from __future__ import annotations

import math
from fractions import Fraction

import pytest

from fmi_helpers import Instance, bits, fmi2Error, fmi2OK

V = 20.0  # m/s
R = 0.3  # wheel_radius start value
FLOOR = 0.5
RELEASE, APPLY = 0.30, 0.18
T_FRONT, T_REAR = 3000.0, 1500.0
F_SUSP = 2000.0
BAND = 0.25 * math.pi / 180.0
H = 1e-3
N = 400

OUTPUTS = ["brake_torque_front", "brake_torque_rear", "suspension_force_front", "suspension_force_rear",
           "brake_applied_front", "brake_applied_rear", "slip_estimate_front", "slip_estimate_rear"]


# ---- an independent model of the controller ------------------------------------------------------


def slip(v, omega, r=R, floor=FLOOR):
    return (v - omega * r) / max(abs(v), floor)


class Relay:
    def __init__(self):
        self.applied = True  # the ABS starts applied

    def update(self, s, release=RELEASE, apply=APPLY):
        if self.applied and s >= release:
            self.applied = False
        elif not self.applied and s <= apply:
            self.applied = True
        return self.applied


def slip_history(n):
    """Prescribed slips (front, rear) at step n: slow sines that cross 0.30 and 0.18 several times."""
    return (0.25 + 0.15 * math.sin(2 * math.pi * n / 80),
            0.24 + 0.12 * math.sin(2 * math.pi * n / 50 + 1.0))


def omegas(n, v=V, r=R):
    sf, sr = slip_history(n)
    return v * (1 - sf) / r, v * (1 - sr) / r


def drive(inst: Instance, steps, t0=0.0, h=H, v=V, theta=0.0, first=0):
    """Steps through the slip history (steps first..first+steps-1); returns the outputs after each step."""
    out = []
    for n in range(first, first + steps):
        wf, wr = omegas(n, v)
        inst.set(v=v, omega_front=wf, omega_rear=wr, theta=theta, theta_dot=0.0)
        t = t0 + n * h
        st = inst.do_step(t, h)
        assert st == fmi2OK, f"fmi2DoStep({t}, {h}): {st}\n{inst.log.text()}"
        out.append(dict(zip(OUTPUTS, inst.get(*OUTPUTS))))
    return out


def expected_sampled(steps, sample_steps, case=2, v=V, theta=0.0):
    """Expected outputs after each step when samples are taken at the steps in ``sample_steps`` (set of n),
    computed with the Python relay from the inputs the test sets."""
    front, rear = Relay(), Relay()
    cur = None
    out = []
    for n in range(steps):
        if n in sample_steps:
            wf, wr = omegas(n, v)
            sf, sr = slip(v, wf), slip(v, wr)
            on_f, on_r = (front.update(sf), rear.update(sr)) if case != 1 else (False, False)
            cur = dict(brake_torque_front=T_FRONT if on_f else 0.0, brake_torque_rear=T_REAR if on_r else 0.0,
                       brake_applied_front=on_f, brake_applied_rear=on_r,
                       slip_estimate_front=sf, slip_estimate_rear=sr)
        out.append(dict(cur))
    return out


def compare(got, want, keys=None):
    keys = keys or list(want[0])
    for n, (g, w) in enumerate(zip(got, want)):
        for k in keys:
            assert g[k] == w[k], f"step {n} (t = {n * H:g}): {k} = {g[k]!r}, expected {w[k]!r}"


def switches(seq, key):
    return [n for n in range(1, len(seq)) if seq[n][key] != seq[n - 1][key]]


# ---- 2a: the ABS relay ------------------------------------------------------------------------------


def test_abs_relay_step_by_step_against_python_relay(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="relay").init(case=2, sample_period=H)
    got = drive(inst, N)
    want = expected_sampled(N, set(range(N)))
    compare(got, want)
    # The history really exercises the relay: several releases and re-applications per axle.
    for axle in ("front", "rear"):
        sw = switches(want, f"brake_applied_{axle}")
        assert len(sw) >= 8, f"{axle}: only {len(sw)} switches"
    # And the suspension is off in case 2.
    assert all(g["suspension_force_front"] == 0.0 and g["suspension_force_rear"] == 0.0 for g in got)


def test_relay_thresholds_are_inclusive(abs_fmu, make_instance):
    """slip == slip_release releases, slip == slip_apply re-applies (exact slips with r = 0.5, v = 50)."""
    v, r = 50.0, 0.5
    assert (v - 70.0 * r) / v == 0.30 and (v - 82.0 * r) / v == 0.18  # exact in IEEE arithmetic
    inst = make_instance(abs_fmu, name="thresholds").init(case=2, wheel_radius=r)
    seq = [(v / r, True), (70.0, False), (76.0, False), (82.0, True), (76.0, True), (70.0, False)]
    for n, (w, applied) in enumerate(seq):
        inst.set(v=v, omega_front=w, omega_rear=w)
        inst.step_ok(H)
        assert inst.get("brake_applied_front", "brake_applied_rear") == [applied, applied], (n, w)
        assert inst.get("brake_torque_front") == (T_FRONT if applied else 0.0)
        assert inst.get("slip_estimate_front") == slip(v, w, r)


def test_sampling_with_period_five_steps(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="sampled").init(case=2, sample_period=5 * H)
    got = drive(inst, N)
    want = expected_sampled(N, set(range(0, N, 5)))
    compare(got, want)
    # Outputs change only at sample instants (the step starting at a multiple of 5 ms).
    for k in OUTPUTS:
        bad = [n for n in switches(got, k) if n % 5]
        assert not bad, f"{k} changed between sample instants, at steps {bad}"
    # Each switch happens at the first sample instant at or after the step where the slip crossed the
    # threshold (the relay sampled every millisecond tells where that is).
    fine = expected_sampled(N, set(range(N)))
    for axle in ("front", "rear"):
        key = f"brake_applied_{axle}"
        crossings = switches(fine, key)
        assert len(crossings) >= 8
        expected = [5 * math.ceil(n / 5) for n in crossings]
        assert switches(got, key) == [n for n in expected if n < N], axle


@pytest.mark.parametrize("period_ms,t0", [(Fraction(5, 2), 0.0), (Fraction(3), 0.0123), (Fraction(1, 1), 0.5)])
def test_sample_instants_in_each_step(abs_fmu, make_instance, period_ms, t0):
    """fmi2DoStep(t, h) processes the sample instants t0 + k P in [t, t + h) with the inputs set for t."""
    steps = 120
    inst = make_instance(abs_fmu, name="instants").init(start=t0, case=2, sample_period=float(period_ms) / 1000)
    got = drive(inst, steps, t0=t0)
    # Sample k lies in step n = floor(k P / h) (exact rational arithmetic, P and h in ms).
    sample_steps = set()
    k = 0
    while math.floor(k * period_ms) < steps:
        sample_steps.add(math.floor(k * period_ms))
        k += 1
    compare(got, expected_sampled(steps, sample_steps))


def test_outputs_in_initialization_mode_and_first_sample(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="init_outputs")
    assert inst.setup(0.0) == fmi2OK and inst.enter_init() == fmi2OK
    inst.set(v=V, omega_front=0.0, omega_rear=V / R)  # front locked (slip 1), rear rolling (slip 0)
    assert inst.get("brake_torque_front", "brake_torque_rear") == [0.0, T_REAR]
    assert inst.get("brake_applied_front", "brake_applied_rear") == [False, True]
    assert inst.get("slip_estimate_front") == 1.0
    inst.set(omega_front=V * (1 - 0.1) / R)  # a new input changes the initial outputs
    assert inst.get("brake_torque_front") == T_FRONT
    inst.set(omega_front=0.0)
    assert inst.exit_init() == fmi2OK
    assert inst.get("brake_torque_front") == 0.0  # what the sample at t0 gives
    # The preview did not move the relay: the first real sample, inside the band, keeps it applied.
    inst.set(omega_front=V * (1 - 0.25) / R)
    inst.step_ok(H)
    assert inst.get("brake_applied_front") is True and inst.get("brake_torque_front") == T_FRONT


# ---- 2b: the study cases ------------------------------------------------------------------------


def test_case_1_never_brakes(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="case1").init(case=1)
    got = drive(inst, 200, theta=0.01)
    want = expected_sampled(200, set(range(200)), case=1)
    compare(got, want)
    assert all(g["brake_torque_front"] == 0.0 and g["brake_torque_rear"] == 0.0 for g in got)
    assert not any(g["brake_applied_front"] or g["brake_applied_rear"] for g in got)
    assert all(g["suspension_force_front"] == 0.0 == g["suspension_force_rear"] for g in got)


def anti_pitch(theta, f=F_SUSP, band=BAND):
    u = f * max(-1.0, min(1.0, theta / band))
    return u, -u


THETAS = [0.0, 0.5 * BAND, -0.25 * BAND, BAND, 3 * BAND, -3 * BAND, 0.01, -0.2]


@pytest.mark.parametrize("case,law", [
    (2, lambda th: (0.0, 0.0)),
    (3, lambda th: (F_SUSP, F_SUSP)),
    (4, anti_pitch),
    (5, lambda th: (F_SUSP, -F_SUSP)),
    (1, lambda th: (0.0, 0.0)),
])
def test_active_suspension_laws(abs_fmu, make_instance, case, law):
    inst = make_instance(abs_fmu, name=f"case{case}").init(case=case)
    for theta in THETAS:
        inst.set(v=V, omega_front=V * 0.9 / R, omega_rear=V * 0.9 / R, theta=theta, theta_dot=0.3)
        inst.step_ok(H)
        f, r = inst.get("suspension_force_front", "suspension_force_rear")
        ef, er = law(theta)
        assert (f, r) == pytest.approx((ef, er), rel=1e-12, abs=1e-9), f"case {case}, theta {theta}"
        # The brakes are on (slip 0.1) in every case but 1.
        assert inst.get("brake_torque_front") == (0.0 if case == 1 else T_FRONT)


def test_anti_pitch_values(abs_fmu, make_instance):
    """Spot values of case 4 with the default band: proportional, odd, saturated at +-2000 N."""
    inst = make_instance(abs_fmu, name="antipitch").init(case=4)
    for theta, front in [(0.5 * BAND, 1000.0), (-0.25 * BAND, -500.0), (2 * BAND, 2000.0), (-5 * BAND, -2000.0)]:
        inst.set(theta=theta)
        inst.step_ok(H)
        f, r = inst.get("suspension_force_front", "suspension_force_rear")
        assert f == pytest.approx(front, abs=1e-9) and r == pytest.approx(-front, abs=1e-9), theta


def test_parameters_scale_the_commands(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="params").init(case=3, suspension_force=1234.5, brake_torque_max_front=777.0,
                                                      brake_torque_max_rear=55.5)
    inst.set(v=V, omega_front=V / R, omega_rear=V / R)
    inst.step_ok(H)
    assert inst.get("brake_torque_front", "brake_torque_rear") == [777.0, 55.5]
    assert inst.get("suspension_force_front", "suspension_force_rear") == [1234.5, 1234.5]


def test_slip_regularised_at_low_speed(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="lowspeed").init(case=2)
    for v in (0.0, 0.1, -0.1, 0.5, 3.0):
        inst.set(v=v, omega_front=0.0, omega_rear=1.0)
        inst.step_ok(H)
        assert inst.get("slip_estimate_front") == slip(v, 0.0)
        assert inst.get("slip_estimate_rear") == slip(v, 1.0)
        assert all(math.isfinite(x) for x in inst.get("slip_estimate_front", "slip_estimate_rear"))


# ---- 3: abs-specific refusals ----------------------------------------------------------------------


def test_set_real_on_integer_case(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="case_real")
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.expect_refused(inst.set_as("Real", ["case"], [3.0]),
                        "fmi2SetReal: value reference 13 is case of type Integer, not Real")
    assert inst.get("case") == 2
    assert inst.exit_init() == fmi2OK
    drive(inst, 3)


@pytest.mark.parametrize("name,value,message", [
    ("slip_release", 1.5, "slip_release = 1.5 is outside its allowed range [0, 1]"),
    ("slip_apply", -0.1, "slip_apply = -0.1 is outside its allowed range [0, 1]"),
    ("brake_torque_max_front", -1.0, "brake_torque_max_front = -1 is outside its allowed range [0, 100000] N.m"),
    ("wheel_radius", 0.01, "wheel_radius = 0.01 is outside its allowed range [0.05, 2] m"),
    ("sample_period", 0.0, "sample_period = 0 is outside its allowed range [0.0000001, 10] s"),
    ("case", 6, "case = 6 is outside its allowed range [1, 5]"),
    ("case", 0, "case = 0 is outside its allowed range [1, 5]"),
])
def test_out_of_range_parameters(abs_fmu, make_instance, name, value, message):
    inst = make_instance(abs_fmu, name="range")
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.set(**{name: value})
    inst.expect_refused(inst.exit_init(), f"fmi2ExitInitializationMode: {message}")
    inst.expect_refused(inst.get_as("Real", ["brake_torque_front"])[0], f"fmi2GetReal: {message}")
    start = inst.var(name).start
    inst.set(**{name: int(start) if name == "case" else float(start)})
    assert inst.exit_init() == fmi2OK, inst.log.text()
    compare(drive(inst, 50), expected_sampled(50, set(range(50))))


@pytest.mark.parametrize("apply", [0.30, 0.35])
def test_slip_apply_must_be_below_slip_release(abs_fmu, make_instance, apply):
    inst = make_instance(abs_fmu, name="hysteresis")
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    inst.set(slip_apply=apply, slip_release=0.30)
    msg = f"slip_apply = {apply:g} must be below slip_release = 0.3"
    inst.expect_refused(inst.exit_init(), f"fmi2ExitInitializationMode: {msg}")
    inst.set(slip_apply=0.18)
    assert inst.exit_init() == fmi2OK, inst.log.text()
    compare(drive(inst, 50), expected_sampled(50, set(range(50))))


@pytest.mark.parametrize("name,value", [("case", 3), ("slip_release", 0.4), ("sample_period", 5e-3)])
def test_fixed_parameter_after_initialization(abs_fmu, make_instance, name, value):
    inst = make_instance(abs_fmu, name="fixed").init()
    ty = inst.var(name).type
    inst.expect_refused(inst.set_as(ty, [name], [value]),
                        f"fmi2Set{ty}: cannot set {name} (vr {inst.vr(name)}): it is a fixed parameter "
                        "and the instance is in state StepComplete")
    assert inst.get(name) == (int(inst.var(name).start) if ty == "Integer" else float(inst.var(name).start))
    compare(drive(inst, 50), expected_sampled(50, set(range(50))))


def test_refused_input_keeps_the_previous_value_for_the_next_sample(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="nan_hold").init()
    inst.set(v=V, omega_front=0.0, omega_rear=0.0)
    inst.expect_refused(inst.set_as("Real", ["omega_front"], [math.nan]),
                        "fmi2SetReal: omega_front = NaN is not a finite number")
    inst.step_ok(H)
    assert inst.get("slip_estimate_front") == 1.0 and inst.get("brake_applied_front") is False


# ---- 5: FMU state ------------------------------------------------------------------------------------


def output_bits(seq):
    return [[bits(float(s[k])) for k in OUTPUTS] for s in seq]


def test_get_and_set_fmu_state_replays_bit_identically(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="state").init(case=4)
    n1, n2 = 137, 300
    drive(inst, n1, theta=0.001)
    s = inst.get_state()
    first = drive(inst, n2 - n1, theta=0.001, first=n1)
    assert inst.set_state(s) == fmi2OK, inst.log.text()
    # The time went back to t1: a step from t2 is refused, one from t1 accepted.
    inst.expect_refused(inst.do_step(n2 * H, H), "does not match the FMU's time")
    again = drive(inst, n2 - n1, theta=0.001, first=n1)
    assert output_bits(again) == output_bits(first)
    # The relays switched after t1, so the replay really depended on the restored state.
    assert switches(first, "brake_applied_front")
    # A state can be set again and again, and overwritten in place by fmi2GetFMUstate.
    assert inst.set_state(s) == fmi2OK
    drive(inst, 10, theta=0.001, first=n1)
    ptr = s.value
    import ctypes
    assert inst.raw("fmi2GetFMUstate", ctypes.byref(s)) == fmi2OK and s.value == ptr
    third = drive(inst, n2 - n1 - 10, theta=0.001, first=n1 + 10)
    assert inst.set_state(s) == fmi2OK
    assert output_bits(drive(inst, n2 - n1 - 10, theta=0.001, first=n1 + 10)) == output_bits(third)
    assert inst.free_state(s) == fmi2OK


def test_serialized_state_continues_bit_identically_in_a_fresh_instance(abs_fmu, make_instance):
    a = make_instance(abs_fmu, name="origin").init(case=5, sample_period=3 * H)
    n1, n2 = 151, 320
    drive(a, n1)
    s = a.get_state()
    data = a.serialize(s)
    assert a.free_state(s) == fmi2OK
    ref = drive(a, n2 - n1, first=n1)

    b = make_instance(abs_fmu, name="restored")  # never initialized
    st, s2 = b.deserialize(data)
    assert st == fmi2OK, b.log.text()
    assert b.set_state(s2) == fmi2OK, b.log.text()
    assert b.get("case") == 5 and b.get("sample_period") == 3 * H
    got = drive(b, n2 - n1, first=n1)
    assert output_bits(got) == output_bits(ref)
    # Re-serializing the deserialized state gives the same bytes.
    assert b.serialize(s2) == data
    assert b.free_state(s2) == fmi2OK


@pytest.mark.parametrize("corruption", ["truncated", "random"])
def test_corrupt_serialized_state_is_refused_and_instance_keeps_working(abs_fmu, make_instance, corruption):
    import random
    inst = make_instance(abs_fmu, name="corrupt").init()
    before = drive(inst, 20)
    s = inst.get_state()
    data = inst.serialize(s)
    bad = data[: len(data) * 2 // 3] if corruption == "truncated" else random.Random(3).randbytes(len(data))
    st, s_bad = inst.deserialize(bad)
    inst.expect_refused(st, "fmi2DeSerializeFMUstate: not a serialized FMU state of this FMU")
    assert not s_bad.value
    after = drive(inst, 30, first=20)
    # The refused call did not disturb the run: it matches an undisturbed instance.
    ref_inst = make_instance(abs_fmu, name="undisturbed").init()
    ref = drive(ref_inst, 50)
    assert output_bits(before + after) == output_bits(ref)


# ---- 6: instances and reset ------------------------------------------------------------------------


def test_two_instances_are_independent(abs_fmu, make_instance):
    a = make_instance(abs_fmu, name="A").init(case=1)
    b = make_instance(abs_fmu, name="B").init(case=3, sample_period=5 * H)
    ga, gb = [], []
    for n in range(100):  # interleaved, same inputs
        ga += drive(a, 1, first=n)
        gb += drive(b, 1, first=n)
    compare(ga, expected_sampled(100, set(range(100)), case=1))
    compare(gb, expected_sampled(100, set(range(0, 100, 5)), case=3))
    assert all(g["suspension_force_front"] == 0.0 for g in ga)
    assert all(g["suspension_force_front"] == F_SUSP for g in gb)
    assert any(x["brake_torque_front"] != y["brake_torque_front"] for x, y in zip(ga, gb))
    # A refusal on B is logged to B only and leaves A alone.
    b.expect_refused(b.do_step(0.0, H), "does not match the FMU's time")
    assert a.log.records == []
    ga += drive(a, 1, first=100)
    assert a.get("case") == 1 and b.get("case") == 3


def test_reset_returns_to_start_values(abs_fmu, make_instance):
    inst = make_instance(abs_fmu, name="reset").init(case=3, slip_release=0.4, brake_torque_max_front=10.0,
                                                     sample_period=2 * H)
    drive(inst, 77, theta=0.002)
    assert inst.raw("fmi2Reset") == fmi2OK, inst.log.text()
    assert inst.setup() == fmi2OK and inst.enter_init() == fmi2OK
    for v in inst.ex.md.modelVariables:
        if v.causality in ("parameter", "input"):
            want = int(v.start) if v.type == "Integer" else float(v.start)
            assert inst.get(v.name) == want, v.name
    assert inst.exit_init() == fmi2OK
    got = drive(inst, 150)
    fresh = make_instance(abs_fmu, name="fresh").init()
    assert output_bits(got) == output_bits(drive(fresh, 150))
    compare(got, expected_sampled(150, set(range(150))))
