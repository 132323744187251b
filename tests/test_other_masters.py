"""The study's FMUs in FMI masters this project did not write (tools/other_masters.py).

* FMPy's SSP master ``simulate_ssp`` on dist/crash.ssp with the validation run's resolved
  parameter set: it gives every input 0 until the end of the first step and steps the
  components Jacobi-wise; the occupant's peaks must still be within 1 % of crashsim's at step
  1e-4 s (the occupant does not take its state from the inputs before initialization).
* FMPy's container FMU of the three FMUs (``fmpy.container_fmu``, with the two corrections
  tools/other_masters.py documents): it runs, and at 1e-4 s its peaks are within 1 % of crashsim's.
* The workaround for FMPy 0.3.32's fixed-size input-derivative buffer
  (``crashsim_fmpy.fmpy_compat.sized_input_derivatives``): without it ``simulate_fmu`` fails on
  an input table of another size than 9; with it the occupant driven by crashsim's recorded
  vehicle motion gives crashsim's occupant.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

from study_fixture import PYTHON_DIR, ROOT, load_summary, rust_study  # noqa: F401

sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(PYTHON_DIR))

import other_masters  # noqa: E402

OCCUPANT_PEAKS = [k for k, comp, *_ in other_masters.PEAKS if comp == "occupant"]
VEHICLE_PEAKS = [k for k, comp, *_ in other_masters.PEAKS if comp == "vehicle"]


def _reference(rust_study) -> dict[str, float]:
    return other_masters.crashsim_peaks(rust_study, "validation")


def test_simulate_ssp_matches_crashsim_at_1e4(rust_study):
    ref = _reference(rust_study)
    got, _ = other_masters.run_simulate_ssp(rust_study, "validation", 1e-4)
    for k in OCCUPANT_PEAKS:
        assert got[k] == pytest.approx(ref[k], rel=0.01), f"simulate_ssp {k}: {got[k]} vs {ref[k]}"
    # Free rolling: the controller's outputs are 0 whatever it reads, so the vehicle runs as in
    # crashsim; taken at crashsim's 1 ms sample instants its peaks agree to rounding (the
    # sub-steps of a 1e-4 s step end at other floating-point instants than those of 1e-3 s).
    got, _ = other_masters.run_simulate_ssp(rust_study, "validation", 1e-4, sample_interval=1e-3)
    for k in VEHICLE_PEAKS:
        assert got[k] == pytest.approx(ref[k], rel=1e-9), f"simulate_ssp {k}: {got[k]} vs {ref[k]}"


def test_fmpy_container_runs_the_system(rust_study, tmp_path):
    ref = _reference(rust_study)
    fmu = other_masters.build_container(tmp_path / "container.fmu", 1e-4)
    got, _ = other_masters.run_fmu(fmu, rust_study, "validation", 1e-4)
    for k in OCCUPANT_PEAKS + VEHICLE_PEAKS:
        assert got[k] == pytest.approx(ref[k], rel=0.01), f"container {k}: {got[k]} vs {ref[k]}"


def _recorded_motion(rust_study, names: list[str]) -> np.ndarray:
    """The vehicle outputs ``names`` of crashsim's validation run, as an FMPy input table."""
    with open(rust_study / "validation.csv", newline="") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array(rows[1:], dtype=float)
    cols = [data[:, head.index("time")]] + [data[:, head.index(f"vehicle.{n}")] for n in names]
    return np.array(list(zip(*cols)), dtype=[(n, "f8") for n in ["time", *names]])


def _occupant_inputs() -> list[str]:
    from fmpy import read_model_description

    md = read_model_description(str(ROOT / "dist" / "occupant.fmu"))
    return [v.name for v in md.modelVariables if v.causality == "input"]


def test_fmpy_input_derivative_buffer_needs_the_workaround(rust_study):
    from fmpy import simulate_fmu

    from crashsim_fmpy.fmpy_compat import sized_input_derivatives

    inputs = _occupant_inputs()
    # A table of another size than 9: the pinned FMPy's buffer does not fit.
    subset = inputs[:8] if len(inputs) != 8 else inputs[:7]
    table = _recorded_motion(rust_study, subset)
    fmu = str(ROOT / "dist" / "occupant.fmu")
    with pytest.raises(ValueError):
        simulate_fmu(fmu, input=table, set_input_derivatives=True, stop_time=0.01,
                     output_interval=1e-3)
    with sized_input_derivatives():
        simulate_fmu(fmu, input=table, set_input_derivatives=True, stop_time=0.01,
                     output_interval=1e-3)


def test_occupant_in_simulate_fmu_with_input_derivatives(rust_study):
    """The occupant alone in simulate_fmu, driven by crashsim's recorded vehicle motion with
    input derivatives (FMPy interpolates the table linearly, as crashsim's chord derivatives do;
    only FMPy's first step differs: it gives zero derivatives at the table's first point)."""
    from fmpy import simulate_fmu

    from crashsim_fmpy.fmpy_compat import sized_input_derivatives

    ref = _reference(rust_study)
    table = _recorded_motion(rust_study, _occupant_inputs())
    with sized_input_derivatives():
        r = simulate_fmu(str(ROOT / "dist" / "occupant.fmu"), input=table,
                         set_input_derivatives=True, stop_time=0.4, output_interval=1e-3)
    got = other_masters.peaks(r["time"], {f"occupant.{n}": r[n] for n in r.dtype.names})
    for k in OCCUPANT_PEAKS:
        assert got[k] == pytest.approx(ref[k], rel=0.01), f"simulate_fmu {k}: {got[k]} vs {ref[k]}"
