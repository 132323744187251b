"""The vehicle FMU alone through fmpy: the paper's validation run and braking."""

import os

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from fmi_helpers import extracted, instantiated_slave, require_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU = os.path.join(ROOT, "dist", "vehicle.fmu")


@pytest.fixture(scope="module")
def unzipped():
    """The FMU extracted once (removed at exit by fmi_helpers)."""
    return extracted(require_fmu(FMU)).unzipdir


def run(unzipped, params, t_end, inputs=None, h=1e-3, outputs=("x", "v", "a", "crush", "theta",
        "omega_front", "omega_rear", "energy_residual", "energy_initial", "tyre_load_rear")):
    fmu, vr = instantiated_slave(unzipped, "vehicle")
    try:
        fmu.setupExperiment(startTime=0.0)
        for k, val in params.items():
            fmu.setReal([vr[k]], [val])
        fmu.enterInitializationMode()
        for k, val in (inputs or {}).items():
            fmu.setReal([vr[k]], [val])
        fmu.exitInitializationMode()
        rows = [fmu.getReal([vr[o] for o in outputs])]
        for i in range(int(round(t_end / h))):
            fmu.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
            rows.append(fmu.getReal([vr[o] for o in outputs]))
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return {o: np.array([r[i] for r in rows]) for i, o in enumerate(outputs)}


def test_validates():
    assert validate_fmu(FMU) == []


def test_validation_run_free_rolling_at_16_1(unzipped):
    """Free rolling at 16.1 m/s at contact: the front end crushes by 0.55-0.7 m, the car
    rebounds, and the energy balance closes to better than 0.1 % of the initial energy."""
    out = run(unzipped, {"v0": 16.1, "barrier_distance": 0.0}, t_end=0.3)
    i = int(np.argmax(out["crush"]))
    print(f"max crush {out['crush'][i]:.4f} m at {i * 1e-3:.3f} s, "
          f"peak deceleration {-out['a'].min() / 9.81:.1f} g, rebound {out['v'][-1]:.3f} m/s, "
          f"max |residual| {np.abs(out['energy_residual']).max():.2e}")
    assert 0.55 <= out["crush"][i] <= 0.70
    assert out["v"][-1] < 0.0, "the car rebounds"
    assert np.abs(out["energy_residual"]).max() < 1e-3
    # The residual is an output; check it independently of the FMU's own sum as well: the
    # initial energy is the kinetic energy of body and wheels at 16.1 m/s.
    e0 = 0.5 * 1200 * 16.1**2 + 0.5 * (2.0 + 2.0) * (16.1 / 0.3) ** 2
    assert out["energy_initial"][0] == pytest.approx(e0, rel=1e-12)


def test_large_brake_torque_locks_the_wheels(unzipped):
    """Barrier far away, a brake torque far above what the tyre can carry: the wheels lock and
    stay locked (never spin backwards), and the car slides at about mu(1) g."""
    out = run(unzipped, {"v0": 20.0, "barrier_distance": 1e3}, t_end=1.0,
              inputs={"brake_torque_front": 2e4, "brake_torque_rear": 2e4})
    locked = out["omega_front"][300:]
    assert np.all(locked == 0.0) and np.all(out["omega_rear"][300:] == 0.0)
    mu_locked = 2 * 0.9 * 0.2 * 1.0 / (0.2**2 + 1.0)
    a = -(out["v"][900] - out["v"][500]) / 0.4
    print(f"sliding deceleration {a:.4f} m/s2, mu(1) g = {mu_locked * 9.81:.4f}")
    assert a == pytest.approx(mu_locked * 9.81, rel=2e-3)
