"""Swapping the controller: the master (crashsim) runs the study with a second, differently written
controller FMU (the test fixture dist/fixtures/pi_controller.fmu: slip-tracking PI brake control,
no active suspension, outputs first and value references unlike abs), and refuses, before any step,
a controller that lacks a contract output (dist/fixtures/pi_controller_broken.fmu, no
suspension_force_rear).

Both fixtures are built by ./build.sh (package_fixtures). Run with ``-s`` to see the figures.
"""

from __future__ import annotations

import csv
import json
import math
import subprocess
import zipfile
from pathlib import Path

import pytest

from fmi_helpers import DIST, ROOT, require_fmu

V55 = 55.0 / 3.6
CRASHSIM = ROOT / "target" / "release" / "crashsim"
FIXTURES = DIST / "fixtures"
PRECRASH = 1.5  # s, the paper scenarios' control phase before the impact
SLIP_TARGET = 0.2  # the fixture's slip_target start value
T_MAX = {"front": 3000.0, "rear": 1500.0}  # the fixture's torque_max_* start values

#: The controller contract of the README: name -> (causality, type, unit).
CONTRACT = {
    "v": ("input", "Real", "m/s"),
    "omega_front": ("input", "Real", "rad/s"),
    "omega_rear": ("input", "Real", "rad/s"),
    "theta": ("input", "Real", "rad"),
    "theta_dot": ("input", "Real", "rad/s"),
    "brake_torque_front": ("output", "Real", "N.m"),
    "brake_torque_rear": ("output", "Real", "N.m"),
    "suspension_force_front": ("output", "Real", "N"),
    "suspension_force_rear": ("output", "Real", "N"),
    "brake_applied_front": ("output", "Boolean", None),
    "brake_applied_rear": ("output", "Boolean", None),
}


def crashsim(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    if not CRASHSIM.is_file():
        pytest.fail(f"{CRASHSIM} does not exist: run ./build.sh in {ROOT} first", pytrace=False)
    return subprocess.run([str(CRASHSIM), *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def variables(fmu: Path) -> dict[str, dict]:
    """name -> {vr, causality, type, unit} from the FMU's modelDescription.xml."""
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out = {}
    for sv in root.iter("ScalarVariable"):
        typed = next(iter(sv))
        out[sv.get("name")] = {
            "vr": int(sv.get("valueReference")),
            "causality": sv.get("causality"),
            "type": typed.tag,
            "unit": typed.get("unit"),
        }
    return out


def model_identifier(fmu: Path) -> tuple[str, str]:
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return root.find("CoSimulation").get("modelIdentifier"), root.get("guid")


@pytest.fixture(scope="module")
def pi_fmu() -> Path:
    return require_fmu(FIXTURES / "pi_controller.fmu")


@pytest.fixture(scope="module")
def broken_fmu() -> Path:
    return require_fmu(FIXTURES / "pi_controller_broken.fmu")


# ---- the fixtures themselves ---------------------------------------------------------------------


def test_fixture_offers_the_contract_with_its_own_value_references(pi_fmu):
    ours = variables(require_fmu(DIST / "abs.fmu"))
    pi = variables(pi_fmu)
    for name, (causality, ty, unit) in CONTRACT.items():
        assert name in pi, name
        assert (pi[name]["causality"], pi[name]["type"], pi[name]["unit"]) == (causality, ty, unit), name
    assert pi["case"]["causality"] == "parameter" and pi["case"]["type"] == "Integer"
    moved = [n for n in CONTRACT if pi[n]["vr"] != ours[n]["vr"]]
    assert len(moved) == len(CONTRACT), f"value references equal to abs's for {set(CONTRACT) - set(moved)}"
    assert model_identifier(pi_fmu)[0] == "pi_controller"


def test_broken_fixture_lacks_only_suspension_force_rear(pi_fmu, broken_fmu):
    pi, broken = variables(pi_fmu), variables(broken_fmu)
    assert set(pi) - set(broken) == {"suspension_force_rear"}
    (id_pi, guid_pi), (id_broken, guid_broken) = model_identifier(pi_fmu), model_identifier(broken_fmu)
    assert id_broken == "pi_controller_broken" and guid_broken != guid_pi


# ---- the swap ------------------------------------------------------------------------------------


def test_check_accepts_the_pi_controller(pi_fmu):
    r = crashsim("check", "--controller", str(pi_fmu))
    assert r.returncode == 0, r.stderr
    assert "all fit" in r.stdout


@pytest.fixture(scope="module")
def swap_study(pi_fmu, tmp_path_factory):
    """crashsim study --controller pi_controller.fmu --only case2,case5, and the same with ours."""
    out = tmp_path_factory.mktemp("swap")
    r = crashsim("study", "--controller", str(pi_fmu), "--only", "case2,case5", "--out", str(out))
    assert r.returncode == 0, r.stderr
    ours_out = tmp_path_factory.mktemp("ours")
    r2 = crashsim("study", "--only", "case2,case5", "--out", str(ours_out))
    assert r2.returncode == 0, r2.stderr
    pi = json.loads((out / "summary.json").read_text())
    ours = json.loads((ours_out / "summary.json").read_text())
    for sid in ("case2", "case5"):
        print(
            f"\n{sid}: PI  v0 {pi[sid]['v0_m_s']:.6f} m/s, impact {pi[sid]['impact_speed_m_s']:.6f} m/s, "
            f"max crush {pi[sid]['max_crush_m']['value']:.4f} m, residual {pi[sid]['energy_residual']:.1e}"
            f"\n{sid}: abs v0 {ours[sid]['v0_m_s']:.6f} m/s, impact {ours[sid]['impact_speed_m_s']:.6f} m/s, "
            f"max crush {ours[sid]['max_crush_m']['value']:.4f} m, residual {ours[sid]['energy_residual']:.1e}"
        )
    return out, pi, ours


def read_csv(path: Path) -> dict[str, list[float]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: [float(r[i]) for r in data] for i, name in enumerate(header)}


@pytest.mark.parametrize("sid", ["case2", "case5"])
def test_swap_study_is_physical(swap_study, sid):
    _, pi, _ = swap_study
    s = pi[sid]
    assert s["energy_residual"] < 1e-3
    assert abs(s["impact_speed_m_s"] - V55) <= 5e-3
    assert 0.5 <= s["max_crush_m"]["value"] <= 0.7
    # The PI controller can only take speed away, and a tyre with mu_peak 0.9 cannot take more
    # than 0.9 g.
    assert V55 < s["v0_m_s"] < V55 + 0.9 * 9.81 * PRECRASH


@pytest.mark.parametrize("sid", ["case2", "case5"])
def test_swap_study_differs_from_ours(swap_study, sid):
    _, pi, ours = swap_study
    assert abs(pi[sid]["v0_m_s"] - ours[sid]["v0_m_s"]) > 1e-3
    # Ours lifts the front in case 5 (under-pitch); the PI fixture has no active suspension, so its
    # case 5 is its case 2.
    assert pi["case5"]["v0_m_s"] == pi["case2"]["v0_m_s"]
    assert ours["case5"]["v0_m_s"] != ours["case2"]["v0_m_s"]


@pytest.mark.parametrize("sid", ["case2", "case5"])
def test_pi_brake_torque_is_continuous_valued_and_wired_by_name(swap_study, sid):
    out, _, _ = swap_study
    c = read_csv(out / f"{sid}.csv")
    pre = [i for i, t in enumerate(c["time"]) if 0.0 < t < PRECRASH]
    for axle in ("front", "rear"):
        torque = [c[f"controller.brake_torque_{axle}"][i] for i in pre]
        assert min(torque) >= 0.0 and max(torque) <= T_MAX[axle]
        inside = {round(x, 6) for x in torque if 1.0 < x < T_MAX[axle] - 1.0}
        assert len(inside) > 0.5 * len(pre), f"{axle}: only {len(inside)} distinct values strictly inside (0, T_max)"
        applied = [c[f"controller.brake_applied_{axle}"][i] for i in pre]
        assert applied == [1.0 if x > 0 else 0.0 for x in torque]
        assert all(c[f"controller.suspension_force_{axle}"][i] == 0.0 for i in pre)
        # Wired by name: the torque reaches the right axle of the vehicle, whose measured slip the
        # PI loop holds at its target once it has settled.
        slip = [c[f"vehicle.slip_{axle}"][i] for i, t in enumerate(c["time"]) if 0.3 < t < PRECRASH]
        assert max(abs(s - SLIP_TARGET) for s in slip) < 0.02, f"{axle}: slip {min(slip)}..{max(slip)}"
    assert c["vehicle.energy_brake"][pre[-1]] > 0.0
    assert not any(math.isnan(x) for col in c.values() for x in col)


# ---- refusal -------------------------------------------------------------------------------------


def test_check_refuses_the_broken_controller_naming_the_missing_output(broken_fmu):
    r = crashsim("check", "--controller", str(broken_fmu))
    assert r.returncode != 0
    assert "suspension_force_rear" in r.stderr, r.stderr
    assert "all fit" not in r.stdout


def test_study_refuses_the_broken_controller_before_any_step(broken_fmu, tmp_path):
    out = tmp_path / "out"
    r = crashsim("study", "--controller", str(broken_fmu), "--only", "case2,case5", "--out", str(out))
    assert r.returncode != 0
    assert "suspension_force_rear" in r.stderr, r.stderr
    # Refused while loading: no step was taken (a failed step names its time), nothing written.
    assert "at t =" not in r.stderr
    assert not list(out.glob("*.csv")) if out.exists() else True
    assert not (out / "summary.json").exists()
