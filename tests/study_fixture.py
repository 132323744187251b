"""Runs the Rust master's study (target/release/crashsim) for the study tests.

Import the fixtures into a test module (``from study_fixture import rust_study, ...``). A
session-scoped fixture imported into two modules is registered once per module, so the runs are
also cached here, per process: the full study runs once for the whole session whichever module
asks first.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CRASHSIM = ROOT / "target" / "release" / "crashsim"
SSP = ROOT / "dist" / "crash.ssp"
PYTHON_DIR = ROOT / "python"

#: The paper's scenarios, in the study's order.
SCENARIO_IDS = ["validation", "case1", "case2", "case3", "case4", "case5"]
#: Cases 1-5 of Table 1 (55 km/h at the barrier after 1.5 s of control).
TABLE1_IDS = ["case1", "case2", "case3", "case4", "case5"]
#: The peak keys of the summary (study.rs, PEAKS), each {"value", "time"}.
PEAK_KEYS = [
    "max_crush_m",
    "peak_deceleration_g",
    "max_pitch_deg",
    "max_pitch_acceleration_rad_s2",
    "max_lower_body_displacement_m",
    "max_theta2_deg",
    "max_theta3_deg",
    "max_head_displacement_m",
]
SCALAR_KEYS = ["v0_m_s", "impact_speed_m_s", "energy_residual"]

_runs: dict[tuple, Path] = {}


def require_built() -> None:
    missing = [str(p.relative_to(ROOT)) for p in (CRASHSIM, SSP) if not p.is_file()]
    if missing:
        pytest.fail(f"{', '.join(missing)} missing: run ./build.sh", pytrace=False)


def run_study(tmp_path_factory, name: str, *args: str) -> Path:
    """``crashsim study --ssp dist/crash.ssp --out <tmp>/<name> ARGS`` (once per session per
    name and arguments); returns the output folder."""
    key = (name, args)
    if key not in _runs:
        require_built()
        out = tmp_path_factory.mktemp(name)
        cmd = [str(CRASHSIM), "study", "--ssp", str(SSP), "--out", str(out), *args]
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            pytest.fail(
                f"{' '.join(cmd)} failed (exit {proc.returncode}):\n{proc.stderr}{proc.stdout}",
                pytrace=False,
            )
        _runs[key] = out
    return _runs[key]


def load_summary(out: Path) -> dict:
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="session")
def rust_study(tmp_path_factory) -> Path:
    """The folder of the full study at the default step: <id>.csv, <id>.ssv, summary.*."""
    return run_study(tmp_path_factory, "study")


@pytest.fixture(scope="session")
def summary(rust_study) -> dict:
    """summary.json of the full study."""
    return load_summary(rust_study)


@pytest.fixture(scope="session")
def crashsim_fmpy():
    """The Python master package (python/crashsim_fmpy)."""
    if str(PYTHON_DIR) not in sys.path:
        sys.path.insert(0, str(PYTHON_DIR))
    import crashsim_fmpy

    return crashsim_fmpy
