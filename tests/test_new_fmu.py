"""Adding an FMU takes one step: in a clone of the repository (so what is committed is tested),
``cargo run -p fmu-tools --bin new-fmu -- probe`` and ``./build.sh`` give a ``dist/probe.fmu``
and its FMI 3.0 edition ``dist/fmi3/probe.fmu``
that pass ``fmpy validate``, its crate's tests and the conformance suite, and ``git status``
shows nothing changed outside ``fmu-probe/`` but one line of ``fmus.txt`` and ``Cargo.lock``.

Cost: about 3 to 5 minutes on two busy cores (the longest test after the valgrind run) and
~1.7 GB of temporary disk, removed afterwards. To keep it at that, the clone's ``target/`` starts as a copy
(``cp --reflink=auto``, a few seconds) of this checkout's ``target/release``, ``target/fmu`` and
``target/x86_64-unknown-linux-gnu`` (the GLIBC 2.17 crashsim of the wheel),
so that only the workspace's own crates are compiled again, and ``build.sh`` uses this
checkout's venv (``VENV``). For the same reason the scaffolder runs with ``--release`` like every
cargo command of build.sh (the command is otherwise the one the README gives).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = Path(os.environ.get("VENV", ROOT / ".venv"))


def run(cmd: list[str], cwd: Path, env: dict[str, str], timeout: float = 1800) -> str:
    """Runs cmd in cwd; its output (stdout and stderr), asserting that it succeeded."""
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"{' '.join(cmd)} failed ({proc.returncode}) in {cwd}:\n{out[-6000:]}"
    return out


def test_new_fmu_in_a_clone_builds_validates_and_passes_conformance():
    tmp = Path(tempfile.mkdtemp(prefix="test-new-fmu-"))
    try:
        check_new_fmu_in_a_clone(tmp / "repo")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)  # the clone's target/ is ~1.7 GB


def check_new_fmu_in_a_clone(repo: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k != "CARGO_TARGET_DIR"}
    env["VENV"] = str(VENV)
    subprocess.run(["git", "clone", "-q", str(ROOT), str(repo)], check=True)
    for sub in ("release", "fmu", "x86_64-unknown-linux-gnu"):  # the last: crashsim for the wheel
        if (ROOT / "target" / sub).is_dir():
            (repo / "target").mkdir(exist_ok=True)
            subprocess.run(["cp", "-a", "--reflink=auto", str(ROOT / "target" / sub), str(repo / "target" / sub)],
                           check=True)

    out = run(["cargo", "run", "--release", "-q", "-p", "fmu-tools", "--bin", "new-fmu", "--", "probe"], repo, env)
    assert 'created fmu-probe/ and added "probe" to fmus.txt' in out, out
    assert (repo / "fmu-probe" / "modelDescription.xml").is_file()
    assert 'fmiVersion="3.0"' in (repo / "fmu-probe" / "fmi3" / "modelDescription.xml").read_text()
    assert not (ROOT / "fmu-probe").exists() and "probe" not in (ROOT / "fmus.txt").read_text()
    # A second time: refused, nothing written.
    proc = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-tools", "--bin", "new-fmu", "--", "probe"],
                          cwd=repo, env=env, capture_output=True, text=True)
    assert proc.returncode == 1 and 'new-fmu: "probe" is already an FMU (it is in fmus.txt)' in proc.stderr, proc

    run(["./build.sh"], repo, env)
    fmu = repo / "dist" / "probe.fmu"
    assert fmu.is_file()
    out = run([str(VENV / "bin" / "fmpy"), "validate", str(fmu)], repo, env)
    assert "No problems found" in out, out
    # Its FMI 3.0 edition, with nothing more written.
    fmu3 = repo / "dist" / "fmi3" / "probe.fmu"
    out = run([str(VENV / "bin" / "fmpy"), "validate", str(fmu3)], repo, env)
    assert "No problems found" in out, out
    with zipfile.ZipFile(fmu3) as z:
        assert {"modelDescription.xml", "binaries/x86_64-linux/probe.so", "documentation/index.html"} <= set(z.namelist())

    # The new crate's own tests (the template's unit tests, its generated files not stale).
    out = run(["cargo", "test", "--release", "--locked", "-p", "fmu-probe"], repo, env)
    assert "test generated_files_are_not_stale ... ok" in out, out
    # The whole conformance suite: its checks loop over every listed FMU or are generated per FMU.
    out = run(["cargo", "test", "--release", "--locked", "-p", "conformance"], repo, env)
    for test in ("state_matrix::probe", "random_call_sequences::probe"):
        assert f"test {test} ... ok" in out, out

    status = subprocess.run(["git", "status", "--porcelain"], cwd=repo, capture_output=True, text=True,
                            check=True).stdout.splitlines()
    assert sorted(status) == [" M Cargo.lock", " M fmus.txt", "?? fmu-probe/"], status
    numstat = subprocess.run(["git", "diff", "--numstat", "--", "fmus.txt"], cwd=repo, capture_output=True,
                             text=True, check=True).stdout
    assert numstat.split() == ["1", "0", "fmus.txt"], numstat
    diff = subprocess.run(["git", "diff", "-U0", "--", "fmus.txt"], cwd=repo, capture_output=True, text=True,
                          check=True).stdout
    assert [line for line in diff.splitlines() if line.startswith("+") and not line.startswith("+++")] == ["+probe"]
