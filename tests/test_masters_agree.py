"""The fmpy master (python/crashsim_fmpy) and the Rust master (crashsim) run the same FMUs with the
same algorithm (crashsim/src/cosim.rs): every output at every communication point must agree.

Each scenario runs in fmpy with the parameters the Rust study resolved (<id>.ssv: controller.case,
vehicle.v0, vehicle.barrier_distance), the step of summary.json and the time span of <id>.csv.
"""

from __future__ import annotations

import numpy as np
import pytest

from study_fixture import SCENARIO_IDS, SSP, crashsim_fmpy, require_built, rust_study  # noqa: F401

REL_TOL = 1e-12


@pytest.fixture(scope="module")
def fmpy_system(crashsim_fmpy):  # noqa: F811
    """The SSP loaded (and its FMUs extracted) once for all scenarios."""
    require_built()
    system = crashsim_fmpy.load_system(SSP)
    yield system
    system.close()


@pytest.mark.parametrize("scenario_id", SCENARIO_IDS)
def test_fmpy_master_matches_rust_master(scenario_id, rust_study, crashsim_fmpy, fmpy_system):  # noqa: F811
    s = crashsim_fmpy.results_settings(rust_study, scenario_id)
    rust_cols, rust = crashsim_fmpy.read_rust_csv(rust_study / f"{scenario_id}.csv")
    cols, ours = crashsim_fmpy.run(
        fmpy_system,
        s["overrides"],
        start=s["start"],
        stop=s["stop"],
        step=s["step"],
        input_derivatives=True,
    )
    assert cols == rust_cols, "column order differs from the Rust CSV header"
    assert ours.shape == rust.shape, f"fmpy {ours.shape} vs Rust {rust.shape} (rows, columns)"

    both_nan = np.isnan(ours) & np.isnan(rust)
    diff = np.where(both_nan, 0.0, np.abs(ours - rust))
    bound = REL_TOL * np.maximum(1.0, np.abs(rust))
    identical = bool(np.all(both_nan | (ours == rust)))
    i, j = np.unravel_index(int(np.argmax(diff)), diff.shape)
    print(
        f"\n{scenario_id}: {ours.shape[0]} points x {ours.shape[1]} columns, "
        f"max |fmpy - rust| = {diff[i, j]:.3e} ({cols[j]} at t = {float(rust[i, 0])!r}), "
        f"bit-identical: {identical}"
    )
    bad = np.argwhere(~(diff <= bound))
    if len(bad):
        r, c = bad[0]
        pytest.fail(
            f"{scenario_id}: {len(bad)} values differ by more than {REL_TOL:g} relative; first: "
            f"{cols[c]} at t = {float(rust[r, 0])!r}: fmpy {float(ours[r, c])!r}, rust {float(rust[r, c])!r}; "
            f"largest: {cols[j]} at t = {float(rust[i, 0])!r}: {diff[i, j]:.3e}"
        )
