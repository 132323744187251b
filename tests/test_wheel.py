"""The installable Python package and the cross-check a user runs in CI (issue 15).

The wheel that ./build.sh puts into dist/ is installed into a fresh venv by the steps of the
example GitHub Actions workflow docs/ci/crash-fmus-crosscheck.yml, run here as they are (each
``run:`` block in bash, in order, from a folder outside the repository). Those steps check every
FMU against its shipped references with FMPy (``crashsim-fmpy-crosscheck``) and run the
validation scenario with both masters from the installed package (``crashsim-fmpy`` and the
Rust ``crashsim``), which must write the same CSV byte for byte. Then, with that venv and still
outside the repository: the package imports from the venv, not from the checkout, and finds its
FMUs and SSP; ``crashsim`` checks the installed SSP and prints the scenarios that the package
ships; the cross-check fails, naming the variable, when one reference value is perturbed by 1 %.

Also, without installing: the references of dist/ match (``crosscheck.check``), and the
comparison catches a 1 % change of the largest value of every output column of every FMU.

And ``pip install ./python`` into another fresh venv gives the same package from the source tree.

Cost: two venvs with fmpy and numpy from PyPI (about 30 s each; the source install also
fetches maturin and runs cargo on the already built crashsim), a few seconds of simulation.
The installed ``crashsim`` answers ``--version`` with the package's version, checks the installed
system and prints the scenarios the wheel ships.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
WORKFLOW = ROOT / "docs" / "ci" / "crash-fmus-crosscheck.yml"

sys.path.insert(0, str(ROOT / "python"))
from crashsim_fmpy import crosscheck  # noqa: E402


def listed_fmus() -> list[str]:
    text = (ROOT / "fmus.txt").read_text()
    return [n for n in (line.split("#")[0].strip() for line in text.splitlines()) if n]


def the_wheel() -> Path:
    wheels = sorted(DIST.glob("crashsim_fmpy-*.whl"))
    assert len(wheels) == 1, f"expected one crashsim_fmpy wheel in dist/, found {wheels}: run ./build.sh"
    return wheels[0]


def run_steps(workflow: str) -> list[str]:
    """The ``run: |`` blocks of a workflow, in order, dedented."""
    lines = workflow.splitlines()
    blocks = []
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)(?:- )?run: \|\s*$", lines[i])
        if not m:
            i += 1
            continue
        indent = len(m.group(1))
        body = []
        i += 1
        while i < len(lines) and (not lines[i].strip() or len(lines[i]) - len(lines[i].lstrip()) > indent):
            body.append(lines[i])
            i += 1
        width = min(len(b) - len(b.lstrip()) for b in body if b.strip())
        blocks.append("\n".join(b[width:] for b in body).strip() + "\n")
    return blocks


def test_run_steps_are_extracted():
    wf = "steps:\n  - name: a\n    run: |\n      echo 1\n      echo 2\n  - run: |\n      x\n  - uses: y\n"
    assert run_steps(wf) == ["echo 1\necho 2\n", "x\n"]


@pytest.fixture(scope="module")
def installed():
    """A fresh venv with the wheel, made by the workflow's steps in a folder outside the
    repository; yields (work folder, venv bin folder, outputs of the steps)."""
    wheel = the_wheel()
    steps = run_steps(WORKFLOW.read_text())
    assert len(steps) == 3, f"{WORKFLOW}: expected 3 run steps, found {len(steps)}"
    tmp = Path(tempfile.mkdtemp(prefix="test-wheel-"))
    work = tmp / "user-repo"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV"))}
    env["RUNNER_TEMP"] = str(tmp)
    env["CRASHSIM_WHEEL"] = str(wheel)
    # The runner's python: a plain interpreter, not the project's venv.
    base = Path(getattr(sys, "_base_executable", None) or shutil.which("python3"))
    pybin = tmp / "runner-bin"
    pybin.mkdir()
    (pybin / "python").symlink_to(base)
    env["PATH"] = f"{pybin}{os.pathsep}/usr/bin{os.pathsep}/bin"
    outputs = []
    try:
        for k, step in enumerate(steps):
            r = subprocess.run(["bash", "-eo", "pipefail", "-c", step], cwd=work, env=env,
                               capture_output=True, text=True, timeout=900)
            out = r.stdout + r.stderr
            assert r.returncode == 0, f"workflow step {k + 1} failed ({r.returncode}):\n{step}\n{out[-6000:]}"
            outputs.append(out)
        yield work, tmp / "crashsim" / "bin", outputs, env
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def test_workflow_steps_pass_from_a_fresh_venv(installed):
    work, bin_, outputs, _ = installed
    for tool in ("crashsim", "crashsim-fmpy", "crashsim-fmpy-crosscheck"):
        assert (bin_ / tool).is_file(), f"the wheel did not install the command {tool}"
    assert f"FMUs: {sorted(listed_fmus())}" in outputs[0], outputs[0]
    n = len(listed_fmus())
    assert f"{n} passed, 0 failed" in outputs[1], outputs[1]
    assert (work / "results-fmpy" / "validation.csv").is_file()
    assert (work / "results-rust" / "validation.csv").read_bytes() == (work / "results-fmpy" / "validation.csv").read_bytes()


def venv_python(installed, code: str) -> str:
    work, bin_, _, env = installed
    r = subprocess.run([str(bin_ / "python"), "-c", code], cwd=work, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_the_installed_package_has_its_fmus_and_ssp(installed):
    out = venv_python(installed, "import json, crashsim_fmpy as c; print(json.dumps({"
                      "'file': c.__file__, 'vehicle': str(c.fmu_path('vehicle')), 'ssp': str(c.ssp_path()), "
                      "'fmus': c.fmus(), 'version': c.__version__}))")
    info = json.loads(out)
    venv = installed[1].parent
    for key in ("file", "vehicle", "ssp"):
        assert Path(info[key]).is_relative_to(venv), f"{key} = {info[key]} is not inside the venv {venv}"
        assert not Path(info[key]).is_relative_to(ROOT), f"{key} comes from the checkout"
    assert info["fmus"] == sorted(listed_fmus())
    assert info["version"] == "0.1.0"
    assert zipfile.ZipFile(info["vehicle"]).read("modelDescription.xml") == zipfile.ZipFile(
        DIST / "vehicle.fmu").read("modelDescription.xml")
    err = subprocess.run([str(installed[1] / "python"), "-c", "import crashsim_fmpy as c; c.fmu_path('nope')"],
                         cwd=installed[0], capture_output=True, text=True).stderr
    assert "FMU 'nope'" in err and "available:" in err, err


def test_the_installed_crashsim_checks_the_installed_system(installed):
    work, bin_, _, env = installed
    r = subprocess.run([str(bin_ / "crashsim"), "--version"], cwd=work, env=env, capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "crashsim 0.1.0", r.stdout + r.stderr
    ssp = venv_python(installed, "import crashsim_fmpy; print(crashsim_fmpy.ssp_path())").strip()
    r = subprocess.run([str(bin_ / "crashsim"), "check", "--ssp", ssp], cwd=work, env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([str(bin_ / "crashsim"), "scenarios"], cwd=work, env=env, capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    shipped = venv_python(installed, "import crashsim_fmpy; print(crashsim_fmpy.scenarios_path().read_text())")
    assert json.loads(r.stdout) == json.loads(shipped)
    # crashsim-fmpy refuses an unknown scenario, naming it.
    r = subprocess.run([str(bin_ / "crashsim-fmpy"), "--only", "nope"], cwd=work, env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 2 and 'no scenario "nope"' in r.stderr, r.stderr


def perturb(csv: Path, column: str, row: int, factor: float = 1.01) -> tuple[float, float]:
    lines = csv.read_text().splitlines(keepends=True)
    names = [n.strip('"') for n in lines[0].rstrip("\n").split(",")]
    j = names.index(column)
    cells = lines[row + 1].rstrip("\n").split(",")
    old = float(cells[j])
    cells[j] = repr(old * factor)
    lines[row + 1] = ",".join(cells) + "\n"
    csv.write_text("".join(lines))
    return old, old * factor


def test_the_installed_crosscheck_fails_on_a_reference_perturbed_by_1_percent(installed):
    work, bin_, _, env = installed
    ref = Path(venv_python(installed, "import crashsim_fmpy; print(crashsim_fmpy.data.DATA / 'vehicle_ref.csv')")
               .strip())
    backup = ref.read_bytes()
    try:
        perturb(ref, "x", 700)
        r = subprocess.run([str(bin_ / "crashsim-fmpy-crosscheck")], cwd=work, env=env, capture_output=True,
                           text=True, timeout=300)
        out = r.stdout + r.stderr
        assert r.returncode == 1, out
        assert "FAIL" in out and "vehicle.fmu" in out and "x: 1 of 1501 values" in out, out
        assert f"{len(listed_fmus()) - 1} passed, 1 failed" in out, out
    finally:
        ref.write_bytes(backup)


@pytest.mark.parametrize("fmu_id", listed_fmus())
def test_dist_references_match_and_catch_every_1_percent_change(fmu_id):
    fmu = DIST / f"{fmu_id}.fmu"
    files = crosscheck.reference_files(fmu)
    assert files["ref"].is_file() and files["opt"].is_file(), files
    opts = crosscheck.read_opt(files["opt"])
    assert opts["RelTol"] < 0.005, "a tolerance that lets a 1 % change pass"
    names, sim = crosscheck.simulate(fmu, opts, files["in"])
    ref_names, ref = crosscheck.read_csv(files["ref"])
    assert crosscheck.compare(names, sim, ref_names, ref, opts["RelTol"]) == []
    for j in range(1, len(ref_names)):
        col = np.abs(ref[:, j])
        if not col.max() > 0:
            continue  # an output that stays 0 in this run has no value to perturb
        i = int(np.argmax(col))
        bad = ref.copy()
        bad[i, j] *= 1.01
        problems = crosscheck.compare(names, sim, ref_names, bad, opts["RelTol"])
        assert problems and problems[0].startswith(f"{ref_names[j]}: 1 of"), (ref_names[j], problems)


def test_pip_install_of_the_source_tree(tmp_path):
    """``pip install ./python`` (after ./build.sh): the same package from the source tree, with
    crashsim compiled by the local Rust toolchain through maturin (a build dependency from PyPI)."""
    data = ROOT / "python" / "crashsim_fmpy" / "data"
    assert (data / "vehicle.fmu").is_file(), f"{data} is empty: run ./build.sh"
    base = Path(getattr(sys, "_base_executable", None) or shutil.which("python3"))
    venv = tmp_path / "venv"
    subprocess.run([str(base), "-m", "venv", str(venv)], check=True, timeout=300)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV"))}
    r = subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet", str(ROOT / "python")],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, (r.stdout + r.stderr)[-6000:]
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    r = subprocess.run([str(venv / "bin" / "python"), "-c",
                        "import crashsim_fmpy as c; print(c.fmu_path('vehicle')); print(c.ssp_path())"],
                       cwd=outside, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    for line in r.stdout.split():
        assert Path(line).is_file() and Path(line).is_relative_to(venv), line
    r = subprocess.run([str(venv / "bin" / "crashsim-fmpy"), "--list", "--only", "validation"], cwd=outside,
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and json.loads(r.stdout)[0]["id"] == "validation", r.stdout + r.stderr
    r = subprocess.run([str(venv / "bin" / "crashsim"), "scenarios"], cwd=outside, env=env, capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0 and "validation" in r.stdout, r.stderr
