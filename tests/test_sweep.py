"""The Dask sweep (python -m crashsim_fmpy.sweep, issue 13) against `crashsim sweep`: the same
12-run grid through a LocalCluster of 2 workers gives the same table, compared as Parquet
tables (pyarrow) and as CSV bytes; a failed run is a row with its error in both; the Parquet
table holds what the CSV says; through --scheduler, an FMU that crashes its worker process is the
same row as in a local sweep."""

from __future__ import annotations

import csv
import json
import math
import subprocess

import pytest

from study_fixture import CRASHSIM, PYTHON_DIR, SSP, require_built  # noqa: F401

pq = pytest.importorskip("pyarrow.parquet")
pytest.importorskip("dask.distributed")

V55 = 55 / 3.6
SPEC = {
    "base": {"id": "g", "title": "grid", "case": 5, "impact_speed": 15, "precrash_time": 1.5},
    "vary": {"impact_speed": [13.89, V55, 95], "case": [2, 5], "vehicle.mu_peak": [0.6, 0.9]},
    "design": "grid",
}


@pytest.fixture(scope="module")
def sweeps(tmp_path_factory):
    """The grid by `crashsim sweep --jobs 2` and by the Dask master on LocalCluster(2)."""
    require_built()
    d = tmp_path_factory.mktemp("sweep")
    spec = d / "spec.json"
    spec.write_text(json.dumps(SPEC))
    rust = d / "rust"
    subprocess.run(
        [str(CRASHSIM), "sweep", str(spec), "--ssp", str(SSP), "--out", str(rust), "--jobs", "2"],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    import sys

    if str(PYTHON_DIR) not in sys.path:
        sys.path.insert(0, str(PYTHON_DIR))
    from crashsim_fmpy import sweep

    dask = d / "dask"
    r = sweep.sweep(str(spec), str(dask), local=2, crashsim=str(CRASHSIM), ssp=str(SSP), quiet=True)
    assert r["runs"] == 12 and r["made"] == 12
    return rust, dask


def test_the_dask_sweep_writes_the_same_table_bit_for_bit(sweeps):
    rust, dask = sweeps
    a, b = pq.read_table(rust / "sweep.parquet"), pq.read_table(dask / "sweep.parquet")
    assert a.schema == b.schema
    assert a.num_rows == b.num_rows == 12
    for name in a.column_names:
        x, y = a.column(name).to_pylist(), b.column(name).to_pylist()
        for i, (u, v) in enumerate(zip(x, y)):
            if isinstance(u, float) and isinstance(v, float):
                # Bits, not values: NaN equals NaN, -0.0 differs from 0.0.
                assert u.hex() == v.hex() or (math.isnan(u) and math.isnan(v)), (name, i, u, v)
            else:
                assert u == v, (name, i, u, v)
    assert (rust / "sweep.csv").read_bytes() == (dask / "sweep.csv").read_bytes()


def test_failed_runs_are_rows_with_their_error(sweeps):
    _, dask = sweeps
    t = pq.read_table(dask / "sweep.parquet").to_pylist()
    failed = [r for r in t if r["status"] != "ok"]
    assert [(r["impact_speed"], r["vehicle.mu_peak"]) for r in failed] == [(95.0, 0.6), (95.0, 0.9)] * 2
    for r in failed:
        assert "needs an initial speed above 100 m/s" in r["status"]
        assert r["max_crush_m"] is None and r["hic15"] is None
    assert all(r["max_crush_m"] > 0.3 for r in t if r["status"] == "ok")


def test_the_parquet_table_holds_what_the_csv_says(sweeps):
    rust, _ = sweeps
    t = pq.read_table(rust / "sweep.parquet")
    with open(rust / "sweep.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == t.column_names
    for i, line in enumerate(rows[1:]):
        for name, text in zip(rows[0], line):
            v = t.column(name)[i].as_py()
            if v is None:
                assert text == "", (name, i)
            elif isinstance(v, bool):
                assert text == str(v).lower(), (name, i)
            elif isinstance(v, float):
                assert float(text).hex() == v.hex(), (name, i, text, v)
            else:
                assert text == str(v), (name, i)


def test_a_crashing_fmu_is_the_same_row_on_a_scheduler_as_locally(tmp_path):
    """Through --scheduler (a running cluster) with the controller that dereferences NULL in
    case 3: those runs are rows with the worker's death, the others ok, and both masters write
    the same bytes."""
    require_built()
    import sys

    if str(PYTHON_DIR) not in sys.path:
        sys.path.insert(0, str(PYTHON_DIR))
    from dask.distributed import LocalCluster

    from crashsim_fmpy import sweep

    segv = SSP.parent / "fixtures" / "pi_controller_segv.fmu"
    spec = tmp_path / "spec.json"
    spec.write_text(
        json.dumps(
            {
                "base": {"id": "s", "title": "short", "case": 1, "impact_speed": 10, "precrash_time": 0, "after_impact": 0.05},
                "vary": {"case": [1, 3, 2], "impact_speed": [8, 12]},
            }
        )
    )
    local = tmp_path / "local"
    subprocess.run(
        [str(CRASHSIM), "sweep", str(spec), "--ssp", str(SSP), "--controller", str(segv), "--out", str(local)],
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster:
        args = [str(spec), "--scheduler", cluster.scheduler_address, "--out", str(tmp_path / "dask")]
        args += ["--crashsim", str(CRASHSIM), "--ssp", str(SSP), "--controller", str(segv)]
        assert sweep.main(args) == 0
    t = pq.read_table(tmp_path / "dask" / "sweep.parquet").to_pylist()
    status = [(r["case"], r["status"]) for r in t]
    assert [s for c, s in status if c != 3] == ["ok"] * 4
    for c, s in status:
        if c == 3:
            assert "worker process died" in s and "SIGSEGV" in s, s
    assert (local / "sweep.csv").read_bytes() == (tmp_path / "dask" / "sweep.csv").read_bytes()
    assert (local / "sweep.parquet").read_bytes() == (tmp_path / "dask" / "sweep.parquet").read_bytes()
