"""A `crashsim sweep` on a Dask cluster: the same runs, the same two files, byte for byte.

    python -m crashsim_fmpy.sweep SPEC.json --scheduler tcp://HOST:PORT --out DIR
    python -m crashsim_fmpy.sweep SPEC.json --local N --out DIR

How it works (docs/sweep.md):

1. ``crashsim sweep SPEC --plan`` lists the runs (job lines: index, key, scenario), so the
   design (the grid, the seeded Latin hypercube) is the Rust master's, computed once. Runs whose
   row is already in ``DIR/sweep.journal`` (a finished sweep's) are skipped.
2. The system's files (the ``.ssp`` archive, and a replacing controller FMU) are sent to every
   worker once (``Client.scatter(..., broadcast=True)``); a worker writes them into its temporary
   folder, named by their SHA-256, so the FMUs need no shared file system.
3. Each Dask task is a chunk of runs: it starts ``crashsim sweep-worker`` (the Rust master; the
   binary must be on each worker: ``pip install crashsim-fmpy`` puts it on PATH, or give
   ``--crashsim`` a path that is valid on the workers), feeds it the job lines and returns its
   row lines (every value as its bits). A run that kills its worker process is a row with that
   error, and the process is restarted for the rest of the chunk.
4. The rows are written to a file and given to ``crashsim sweep SPEC --out DIR --rows FILE``,
   which takes them all (nothing is left to run) and writes ``DIR/sweep.parquet`` and
   ``DIR/sweep.csv`` with the same writer as a local sweep, into a folder that is complete or
   absent; so the two masters' files are identical when their rows are.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: What a worker process's death is called in a row (as crashsim's own sweep names it).
SIGNALS = {
    signal.SIGSEGV: "SIGSEGV, invalid memory access",
    signal.SIGBUS: "SIGBUS, bus error",
    signal.SIGFPE: "SIGFPE, arithmetic fault",
    signal.SIGILL: "SIGILL, illegal instruction",
    signal.SIGABRT: "SIGABRT, aborted",
    signal.SIGKILL: "SIGKILL, killed (out of memory?)",
    signal.SIGTERM: "SIGTERM, terminated",
}


def _death(returncode: int | None) -> str:
    if returncode is not None and returncode < 0:
        sig = -returncode
        what = SIGNALS.get(sig, "")
        name = f"signal {sig}, {what}" if what else f"signal {sig}"
        return f"the run's worker process died ({name})"
    if returncode is None:
        return "the run's worker process ended without a row"
    return f"the run's worker process exited with status {returncode} without a row"


def find_crashsim(given: str | None) -> str:
    """The crashsim binary: ``given``, ``$CRASHSIM``, or ``crashsim`` on PATH."""
    for c in (given, os.environ.get("CRASHSIM")):
        if c:
            return c
    found = shutil.which("crashsim")
    if not found:
        raise SystemExit(
            "crashsim_fmpy.sweep: no crashsim binary (give --crashsim PATH, set CRASHSIM, or put crashsim on PATH: pip install crashsim-fmpy)"
        )
    return found


def _system_args(ssp: str, controller: str | None) -> list[str]:
    return ["--ssp", ssp] + (["--controller", controller] if controller else [])


def plan(crashsim: str, spec: str, ssp: str, controller: str | None) -> list[str]:
    """The job lines of the sweep (``crashsim sweep SPEC --plan``)."""
    out = subprocess.run(
        [crashsim, "sweep", spec, "--plan", *_system_args(ssp, controller)],
        check=True,
        stdout=subprocess.PIPE,
        text=True,
    ).stdout
    return [line for line in out.splitlines() if line.strip()]


def _materialize(files: dict[str, bytes]) -> dict[str, str]:
    """On a worker: the system's files written once into its temporary folder, by content."""
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode() + b"\0" + hashlib.sha256(files[name]).digest())
    folder = Path(tempfile.gettempdir()) / f"crashsim-sweep-{digest.hexdigest()[:16]}"
    folder.mkdir(parents=True, exist_ok=True)
    paths = {}
    for name, data in files.items():
        p = folder / name
        if not p.is_file() or p.stat().st_size != len(data):
            tmp = folder / f".{name}.{os.getpid()}"
            tmp.write_bytes(data)
            os.replace(tmp, p)
        paths[name] = str(p)
    return paths


def run_chunk(files: dict[str, bytes], crashsim: str, lines: list[str]) -> list[str]:
    """A Dask task: the runs of ``lines`` (job lines) by ``crashsim sweep-worker``; their row
    lines in the same order."""
    paths = _materialize(files)
    exe = crashsim if os.path.isfile(crashsim) else (shutil.which("crashsim") or crashsim)
    args = [exe, "sweep-worker", *_system_args(paths["system.ssp"], paths.get("controller.fmu"))]
    rows: list[str] = []
    proc = None
    for line in lines:
        job = json.loads(line)
        if proc is None:
            proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        try:
            proc.stdin.write(line + "\n")
            proc.stdin.flush()
            row = proc.stdout.readline()
        except (BrokenPipeError, OSError):
            row = ""
        if row.strip() and json.loads(row).get("key") == job["key"]:
            rows.append(row.strip())
            continue
        proc.kill()
        code = proc.wait()
        proc = None
        rows.append(
            json.dumps({"index": job["index"], "key": job["key"], "status": _death(code), "cells": []})
        )
    if proc is not None:
        proc.stdin.close()
        proc.wait()
    return rows


def finished_keys(out: Path) -> set[str]:
    """The keys of the rows a finished sweep in ``out`` holds (``out/sweep.journal``)."""
    keys = set()
    p = out / "sweep.journal"
    if p.is_file():
        for line in p.read_text().splitlines():
            try:
                keys.add(json.loads(line)["key"])
            except (ValueError, KeyError):
                pass
    return keys


def sweep(
    spec: str,
    out: str,
    *,
    scheduler: str | None = None,
    local: int | None = None,
    crashsim: str | None = None,
    ssp: str | None = None,
    controller: str | None = None,
    chunk: int | None = None,
    quiet: bool = False,
) -> dict:
    """Runs the sweep on the cluster and writes ``out``; returns counts."""
    from dask.distributed import Client, LocalCluster, as_completed

    crashsim = find_crashsim(crashsim)
    if ssp is None:
        from .data import ssp_path

        ssp = str(ssp_path())
    jobs = plan(crashsim, spec, ssp, controller)
    done = finished_keys(Path(out))
    todo = [j for j in jobs if json.loads(j)["key"] not in done]
    files = {"system.ssp": Path(ssp).read_bytes()}
    if controller:
        files["controller.fmu"] = Path(controller).read_bytes()
    cluster = None
    if local is not None:
        cluster = LocalCluster(n_workers=local, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    t0 = time.perf_counter()
    rows: list[str] = []
    try:
        if todo:
            workers = max(1, len(client.scheduler_info()["workers"]))
            size = chunk or max(1, math.ceil(len(todo) / (4 * workers)))
            shipped = client.scatter([files], broadcast=True)[0]
            futures = [
                client.submit(run_chunk, shipped, crashsim, todo[k : k + size], pure=False)
                for k in range(0, len(todo), size)
            ]
            for f in as_completed(futures):
                rows.extend(f.result())
                if not quiet:
                    print(f"\r{len(rows)}/{len(todo)} runs", end="", file=sys.stderr, flush=True)
            if not quiet:
                print(file=sys.stderr)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    seconds = time.perf_counter() - t0
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        f.write("".join(r + "\n" for r in rows))
        rows_file = f.name
    try:
        # Every row is given: crashsim runs nothing and writes the two files.
        subprocess.run(
            [crashsim, "sweep", spec, "--out", out, "--rows", rows_file, "--jobs", "1", *_system_args(ssp, controller)],
            check=True,
            stdout=subprocess.DEVNULL if quiet else None,
        )
    finally:
        os.unlink(rows_file)
    failed = sum(1 for r in rows if json.loads(r)["status"] != "ok")
    return {"runs": len(jobs), "made": len(todo), "failed": failed, "seconds": seconds}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m crashsim_fmpy.sweep",
        description="Runs a crashsim sweep (SPEC.json) on a Dask cluster and writes DIR/sweep.parquet and DIR/sweep.csv, as `crashsim sweep` does.",
    )
    ap.add_argument("spec", metavar="SPEC.json")
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="the Dask scheduler to use")
    where.add_argument("--local", metavar="N", type=int, help="a LocalCluster of N worker processes")
    ap.add_argument("--out", metavar="DIR", required=True)
    ap.add_argument("--crashsim", metavar="PATH", help="the crashsim binary (default: $CRASHSIM or crashsim on PATH); the same path on the workers, or crashsim on their PATH")
    ap.add_argument("--ssp", metavar="FILE", help="the system (default: the package's crash.ssp)")
    ap.add_argument("--controller", metavar="FMU", help="use this controller FMU instead of the system's")
    ap.add_argument("--chunk", metavar="K", type=int, help="runs per Dask task (default: a quarter of each worker's share)")
    a = ap.parse_args(argv)
    if a.local is not None and a.local < 1:
        ap.error(f"--local {a.local}: give 1 or more workers")
    if a.chunk is not None and a.chunk < 1:
        ap.error(f"--chunk {a.chunk}: give 1 or more runs per task")
    try:
        r = sweep(a.spec, a.out, scheduler=a.scheduler, local=a.local, crashsim=a.crashsim, ssp=a.ssp, controller=a.controller, chunk=a.chunk)
    except subprocess.CalledProcessError as e:
        print(f"crashsim_fmpy.sweep: {' '.join(map(str, e.cmd[:2]))} failed (exit status {e.returncode})", file=sys.stderr)
        return 1
    print(f"{r['runs']} runs ({r['made']} made on the cluster in {r['seconds']:.1f} s), {r['failed']} failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
