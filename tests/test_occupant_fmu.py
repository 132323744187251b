"""The occupant FMU driven through fmpy with a prescribed vehicle motion."""

import os

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from fmi_helpers import extracted, instantiated_slave, require_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU = os.path.join(ROOT, "dist", "occupant.fmu")

MOTION = ["x", "v", "z", "z_dot", "z_ddot", "theta", "theta_dot", "theta_ddot", "a"]


@pytest.fixture(scope="module")
def unzipped():
    """The FMU extracted once (removed at exit by fmi_helpers)."""
    return extracted(require_fmu(FMU)).unzipdir


def run(unzipped, motion, t_end, h=1e-3, derivatives=True, params=None, propagate=True):
    """Drives the occupant with motion(t) -> (values dict, rates dict); returns output arrays.
    With propagate=False the inputs keep their start values (0) until the first step, as FMPy's
    simulate_ssp leaves them."""
    fmu, vr = instantiated_slave(unzipped, "occ")
    try:
        for k, val in (params or {}).items():
            fmu.setReal([vr[k]], [val])
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        if propagate:
            vals, _ = motion(0.0)
            fmu.setReal([vr[n] for n in MOTION], [vals[n] for n in MOTION])
        fmu.exitInitializationMode()
        outs = ["lower_body_displacement", "upper_belt_stretch", "theta2", "theta3",
                "belt_force_lower", "belt_force_upper", "head_displacement"]
        rows = []
        n = int(round(t_end / h))
        for i in range(n):
            t = i * h
            vals, rates = motion(t)
            fmu.setReal([vr[k] for k in MOTION], [vals[k] for k in MOTION])
            if derivatives:
                fmu.setRealInputDerivatives([vr[k] for k in MOTION], [1] * len(MOTION),
                                            [rates[k] for k in MOTION])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append(fmu.getReal([vr[o] for o in outs]))
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return {o: np.array([r[i] for r in rows]) for i, o in enumerate(outs)}


def constant_deceleration(a, v0=15.0):
    def motion(t):
        vals = dict.fromkeys(MOTION, 0.0)
        rates = dict.fromkeys(MOTION, 0.0)
        vals["x"] = v0 * t - 0.5 * a * t * t
        vals["v"] = v0 - a * t
        vals["a"] = -a
        rates["x"] = vals["v"]
        rates["v"] = -a
        return vals, rates
    return motion


def half_sine_pulse(peak, duration, v0=15.0):
    """A crash-like deceleration a(t) = -peak sin(pi t / duration), then rest; x, v, a and their
    rates consistent."""
    w = np.pi / duration

    def motion(t):
        vals = dict.fromkeys(MOTION, 0.0)
        rates = dict.fromkeys(MOTION, 0.0)
        s = min(t, duration)
        vals["v"] = v0 - peak / w * (1 - np.cos(w * s))
        vals["x"] = v0 * s - peak / w * (s - np.sin(w * s) / w) + vals["v"] * (t - s)
        rates["x"] = vals["v"]
        if t < duration:
            vals["a"] = -peak * np.sin(w * t)
            rates["v"] = vals["a"]
            rates["a"] = -peak * w * np.cos(w * t)
        return vals, rates
    return motion


def test_validates(unzipped):
    assert validate_fmu(FMU) == []


def test_constant_deceleration_stretches_belts_by_m_a_over_k(unzipped):
    """Steady state under a constant deceleration a: the belts together hold m_total * a, so the
    stiffness-weighted stretch (k1 d1 + k2 d2) / k_total equals m_total a / k_total."""
    a = 50.0
    out = run(unzipped, constant_deceleration(a), t_end=3.0)
    m_total = 26.68 + 46.06 + 5.52
    k_total, share = 98.1e3, 0.4
    d1 = out["lower_body_displacement"][-300:].mean()
    d2 = out["upper_belt_stretch"][-300:].mean()
    weighted = ((1 - share) * d1 + share * d2)
    expected = m_total * a / k_total
    print(f"stiffness-weighted stretch {weighted:.6f} m, m a / k = {expected:.6f} m")
    assert weighted == pytest.approx(expected, rel=1e-2)
    # The belt forces carry the occupant's inertia load.
    f = out["belt_force_lower"][-300:].mean() + out["belt_force_upper"][-300:].mean()
    assert f == pytest.approx(m_total * a, rel=1e-2)


def test_still_vehicle_keeps_occupant_upright(unzipped):
    out = run(unzipped, constant_deceleration(0.0, v0=0.0), t_end=0.5)
    for k in ("lower_body_displacement", "theta2", "theta3", "head_displacement"):
        assert np.max(np.abs(out[k])) < 1e-12, k


def test_input_derivatives_raise_the_order_of_the_coupling(unzipped):
    """With first-order input derivatives the vehicle motion is interpolated inside a
    communication step, so the coupling error falls with the square of the step (observed order
    about 2); with held inputs it falls only linearly (order about 1)."""
    motion = half_sine_pulse(300.0, 0.08)
    t_end = 0.05
    ref = run(unzipped, motion, t_end=t_end, h=2.5e-5)["lower_body_displacement"][-1]

    def err(h, derivatives):
        return abs(run(unzipped, motion, t_end=t_end, h=h, derivatives=derivatives)
                   ["lower_body_displacement"][-1] - ref)

    order_interp = np.log2(err(1e-3, True) / err(5e-4, True))
    order_held = np.log2(err(1e-3, False) / err(5e-4, False))
    print(f"observed coupling order: interpolated {order_interp:.2f}, held {order_held:.2f}")
    assert order_interp > 1.7
    assert order_held < 1.3


def test_inputs_left_zero_until_the_first_step_change_nothing(unzipped):
    """A master that does not set the inputs before fmi2ExitInitializationMode (FMPy's
    simulate_ssp) gets the same answer, bit for bit: the occupant is stated relative to the
    vehicle and driven by its accelerations, so its initial state reads no input."""
    motion = half_sine_pulse(300.0, 0.08, v0=16.1)
    for derivatives in (True, False):
        a = run(unzipped, motion, t_end=0.15, derivatives=derivatives)
        b = run(unzipped, motion, t_end=0.15, derivatives=derivatives, propagate=False)
        for k in a:
            assert np.array_equal(a[k], b[k]), k
        assert np.max(a["lower_body_displacement"]) > 0.1
