"""The Windows binaries (binaries/win64/<id>.dll) of every FMU: their PE tables, and under Wine
the same runs as on Linux with the same numbers.

The DLLs run under the Wine of the Windows toolchain's chroot (tools/windows/: a Debian trixie
chroot with mingw-w64 and Wine 10, made by ./build.sh). Both platforms are driven by one small C
master, tests/windows/harness.c, built with mingw for Windows and with gcc for Linux, from the same
script of FMI calls (values as IEEE-754 bits), so that the only difference between the two runs is
the platform: the library, its C runtime (msvcrt against glibc, and so sin/cos/exp), and Wine.

The README's tolerance (section "Windows"): every Real output agrees with the Linux one within
1e-12 of the largest magnitude that output takes in the run (TOLERANCE); statuses, Integer and
Boolean outputs are identical. The measured differences are written to
target/win-test/differences.json.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import struct
import subprocess
import zipfile
from pathlib import Path, PureWindowsPath

import fmpy
import pytest

from fmi_helpers import bits, extracted, fmi3_functions, require_fmu
from test_abs_fmu import omegas
from test_occupant_fmu import MOTION, half_sine_pulse

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "dist"
RUN = ROOT / "tools" / "windows" / "run.sh"
WORK = ROOT / "target" / "win-test"   # inside the repository: seen as /src/target/win-test in the chroot
WIN_OUT = "target/win/x86_64-pc-windows-gnu/release"
WINE = ["env", "WINEDEBUG=-all", "WINEPREFIX=/root/.wine", "/usr/lib/wine/wine64"]
TOLERANCE = 1e-12

#: What a DLL of the project may import: Windows system DLLs (and API sets) only, no mingw runtime
#: (libgcc_s_seh-1.dll, libwinpthread-1.dll, libstdc++-6.dll) and nothing of the project's.
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "bcryptprimitives.dll", "userenv.dll",
               "ws2_32.dll", "advapi32.dll", "bcrypt.dll", "ole32.dll", "shell32.dll", "user32.dll",
               "secur32.dll", "crypt32.dll", "ucrtbase.dll"}
API_SET = re.compile(r"^api-ms-win-[a-z0-9-]+\.dll$")


def listed(name: str) -> list[str]:
    text = (ROOT / name).read_text()
    return [n for n in (line.split("#")[0].strip() for line in text.splitlines()) if n]


FMUS = listed("fmus.txt")
SYSTEMS = listed("systems.txt")   # crash.fmu: the whole system, its runtime and the FMUs inside
FIXTURES = ["pi_controller", "pi_controller_broken", "pi_controller_segv"]
EVERY = FMUS + SYSTEMS + FIXTURES


def in_chroot(*cmd, stdin: str | None = None, env: dict | None = None, check=True):
    """CMD in the Windows toolchain's chroot (cwd: the repository, as /src)."""
    if not (ROOT / "build" / "win-chroot" / ".packages-done").is_file():
        pytest.fail("no Windows toolchain in build/win-chroot: run ./build.sh first", pytrace=False)
    extra = [f"{k}={v}" for k, v in (env or {}).items()]
    p = subprocess.run([str(RUN), *(["env", *extra] if extra else []), *cmd], input=stdin,
                       capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} in the chroot: exit {p.returncode}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def chroot_path(p: Path) -> str:
    return "/src/" + str(p.resolve().relative_to(ROOT))


def wine_path(p: Path) -> str:
    return "Z:" + chroot_path(p).replace("/", "\\")


# ---- the FMUs' files ------------------------------------------------------------------------------


def fmu_path(fmu_id: str) -> Path:
    return require_fmu(DIST / "fixtures" / f"{fmu_id}.fmu" if fmu_id in FIXTURES else DIST / f"{fmu_id}.fmu")


@pytest.fixture(scope="module")
def work():
    WORK.mkdir(parents=True, exist_ok=True)
    return WORK


@pytest.fixture(scope="module")
def unpacked(work):
    """fmu id -> its FMU extracted under target/win-test/fmu/<id> (the chroot sees it)."""
    out = {}
    for fmu_id in EVERY:
        d = work / "fmu" / fmu_id
        shutil.rmtree(d, ignore_errors=True)
        fmpy.extract(str(fmu_path(fmu_id)), unzipdir=str(d))
        out[fmu_id] = d
    return out


@pytest.mark.parametrize("fmu_id", EVERY)
def test_every_fmu_holds_both_platforms(fmu_id):
    with zipfile.ZipFile(fmu_path(fmu_id)) as z:
        names = set(z.namelist())
    assert f"binaries/linux64/{fmu_id}.so" in names
    assert f"binaries/win64/{fmu_id}.dll" in names
    info = subprocess.run([str(ROOT / ".venv" / "bin" / "fmpy"), "info", str(fmu_path(fmu_id))],
                          capture_output=True, text=True, check=True).stdout
    line = next((ln for ln in info.splitlines() if ln.strip().startswith("Platforms")), "")
    assert "linux64" in line and "win64" in line, f"fmpy info: {line!r}\n{info}"


@pytest.mark.parametrize("fmu_id", FMUS + SYSTEMS)
def test_documentation_lists_both_platforms(fmu_id):
    with zipfile.ZipFile(fmu_path(fmu_id)) as z:
        html = z.read("documentation/index.html").decode("utf-8")
    assert f"<code>binaries/linux64/{fmu_id}.so</code>" in html
    assert f"<code>binaries/win64/{fmu_id}.dll</code>" in html


# ---- the PE tables --------------------------------------------------------------------------------


def pe_tables(dll: Path) -> tuple[set[str], set[str]]:
    """(exported names, imported DLL names) of a DLL, from x86_64-w64-mingw32-objdump -p."""
    text = in_chroot("x86_64-w64-mingw32-objdump", "-p", chroot_path(dll)).stdout
    imports = {m.lower() for m in re.findall(r"^\s*DLL Name: (\S+)", text, re.M)}
    # binutils 2.44: "[Ordinal/Name Pointer] Table -- Ordinal Base 1", then one line an export,
    # "[   0] +base[   1]  0000 fmi2CancelStep" (older ones: "[   0] fmi2CancelStep").
    m = re.search(r"\[Ordinal/Name Pointer\] Table[^\n]*\n(.*?)(?:\n\n|\Z)", text, re.S)
    assert m, f"{dll.name} has no export name table:\n{text[:2000]}"
    exports = set(re.findall(r"^\s*\[\s*\d+\].*\s(\S+)$", m.group(1), re.M))
    return exports, imports


def elf_exports(so: Path) -> set[str]:
    """Every function and object the .so exports (its defined dynamic symbols)."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True,
                         check=True).stdout
    return {ln.split()[-1] for ln in out.splitlines() if len(ln.split()) == 3}


#: What a library may export besides the 34 fmi2* functions and the 75 functions of
#: fmi3Functions.h (every library serves both editions), on both platforms: crash.fmu's
#: runtime links the engine's fmi-sys, which defines the logger trampoline that its C logger
#: calls as `#[no_mangle] extern "C" fn callback_log`, and rustc exports every #[no_mangle]
#: function of a cdylib's crates. The FMI functions' names are all fmi2* or fmi3*, so it clashes
#: with none.
EXTRA_EXPORTS = {"crash": {"callback_log"}}


@pytest.mark.parametrize("fmu_id", EVERY)
def test_dll_exports_the_fmi_functions_and_imports_only_system_dlls(unpacked, fmu_id):
    d = unpacked[fmu_id]
    exports, imports = pe_tables(d / "binaries" / "win64" / f"{fmu_id}.dll")
    so_exports = elf_exports(d / "binaries" / "linux64" / f"{fmu_id}.so")
    fmi2 = {e for e in so_exports if e.startswith("fmi2")}
    assert len(fmi2) == 34, sorted(fmi2)
    fmi3 = {e for e in so_exports if e.startswith("fmi3")}
    assert fmi3 == fmi3_functions(), sorted(fmi3 ^ fmi3_functions())
    fmi = fmi2 | fmi3
    assert so_exports - fmi == EXTRA_EXPORTS.get(fmu_id, set()), sorted(so_exports - fmi)
    assert exports == so_exports, (f"only in the DLL: {sorted(exports - so_exports)}; "
                                   f"only in the .so: {sorted(so_exports - exports)}")
    foreign = sorted(i for i in imports if i not in SYSTEM_DLLS and not API_SET.match(i))
    assert not foreign, f"{fmu_id}.dll imports non-system DLLs {foreign} (all: {sorted(imports)})"
    assert "kernel32.dll" in imports


# ---- the harness ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def harness(work):
    """(windows exe, linux exe): tests/windows/harness.c built with mingw (static, in the chroot)
    and with the host's gcc."""
    exe = work / "harness.exe"
    in_chroot("x86_64-w64-mingw32-gcc", "-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", "-static",
              "-o", chroot_path(work) + "/harness.exe", "tests/windows/harness.c")
    linux = work / "harness"
    subprocess.run(["gcc", "-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", "-o", str(linux),
                    str(ROOT / "tests" / "windows" / "harness.c"), "-ldl"], check=True)
    return exe, linux


def hexbits(x: float) -> str:
    return format(bits(float(x)), "016x")


def from_hex(s: str) -> float:
    return struct.unpack("<d", struct.pack("<Q", int(s, 16)))[0]


class Script:
    """The harness's script for one FMU, written with variable names."""

    def __init__(self, d: Path, fmu_id: str):
        self.md = fmpy.read_model_description(str(d))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        self.d, self.id = d, fmu_id
        self.lines = ["load {LIBRARY}"]

    def add(self, *words):
        self.lines.append(" ".join(str(w) for w in words))
        return self

    def inst(self, name):
        return self.add("inst", name, self.md.guid, "{RESOURCES}")

    def setr(self, **values):
        return self.add("setr", *[w for k, v in values.items() for w in (self.vr[k], hexbits(v))])

    def setd(self, **rates):
        return self.add("setd", *[w for k, v in rates.items() for w in (self.vr[k], hexbits(v))])

    def seti(self, **values):
        return self.add("seti", *[w for k, v in values.items() for w in (self.vr[k], int(v))])

    def step(self, t, h):
        return self.add("step", hexbits(t), hexbits(h))

    def get_outputs(self):
        for kind, cmd in (("Real", "getr"), ("Integer", "geti"), ("Boolean", "getb")):
            vrs = [v.valueReference for v in self.outputs if v.type == kind]
            if vrs:
                self.add(cmd, *vrs)
        return self

    def text(self, library: str, resources: str) -> str:
        """The script for one platform: LIBRARY the path of its library, RESOURCES the
        fmuResourceLocation (a file: URI of the platform's own form)."""
        return "\n".join(self.lines).replace("{LIBRARY}", library).replace("{RESOURCES}", resources) + "\n"


def run_both(harness, script: Script, env: dict | None = None):
    """(windows stdout lines, linux stdout lines, windows stderr): the script under Wine on the
    DLL and natively on the .so."""
    exe, linux = harness
    dll = script.d / "binaries" / "win64" / f"{script.id}.dll"
    so = script.d / "binaries" / "linux64" / f"{script.id}.so"
    # Under Wine the FMU's folder is Z:\src\...: its resources are file:///Z:/src/.../resources.
    win_resources = PureWindowsPath(wine_path(script.d / "resources")).as_uri()
    w = in_chroot(*WINE, chroot_path(exe), stdin=script.text(wine_path(dll), win_resources), env=env,
                  check=False)
    assert w.returncode == 0, f"the harness under Wine: exit {w.returncode}\n{w.stdout[-2000:]}\n{w.stderr[-3000:]}"
    lin = subprocess.run([str(linux)], input=script.text(str(so), (script.d / "resources").as_uri()),
                         capture_output=True, text=True,
                         env={**os.environ, **(env or {})}, timeout=600)
    assert lin.returncode == 0, f"the harness on Linux: exit {lin.returncode}\n{lin.stderr[-3000:]}"
    wl, ll = w.stdout.splitlines(), lin.stdout.splitlines()
    assert wl and wl[-1] == "end", f"the harness under Wine did not finish:\n{w.stdout[-2000:]}\n{w.stderr[-2000:]}"
    return wl, ll, w.stderr


def real_columns(lines: list[str]) -> list[list[float]]:
    return [[from_hex(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("r ")]


def compare(name: str, win: list[str], lin: list[str], reads=True) -> dict:
    """Asserts that the two outputs agree (see the module's docstring) and returns the measured
    differences; records them in target/win-test/differences.json."""
    assert len(win) == len(lin), f"{name}: {len(win)} lines under Wine, {len(lin)} on Linux"
    for n, (a, b) in enumerate(zip(win, lin)):
        if not a.startswith("r "):
            assert a == b, f"{name}, line {n}: Wine {a!r}, Linux {b!r}"
    rw, rl = real_columns(win), real_columns(lin)
    assert rl or not reads, f"{name}: nothing read"
    ncol = len(rl[0]) if rl else 0
    scale = [max(abs(row[j]) for row in rl) for j in range(ncol)]
    differing, max_scaled, max_rel, max_ulps = 0, 0.0, 0.0, 0
    for rowl, roww in zip(rl, rw):
        for j, (b, a) in enumerate(zip(rowl, roww)):
            if bits(a) == bits(b):
                continue
            differing += 1
            assert math.isfinite(a) and math.isfinite(b), f"{name}: {a} vs {b}"
            d = abs(a - b)
            max_scaled = max(max_scaled, d / scale[j])
            if b != 0.0:
                max_rel = max(max_rel, d / abs(b))
            max_ulps = max(max_ulps, abs(bits(a) - bits(b)) if (a > 0) == (b > 0) else 2**63)
            assert d <= TOLERANCE * scale[j], (
                f"{name}: column {j}: Wine {a!r}, Linux {b!r} (difference {d:.3e}, "
                f"{d / scale[j]:.3e} of the column's largest magnitude {scale[j]:.6g})")
    result = {"values": len(rl) * ncol, "differing": differing, "max_difference_of_scale": max_scaled,
              "max_relative_difference": max_rel, "max_ulps": max_ulps}
    path = WORK / "differences.json"
    known = json.loads(path.read_text()) if path.is_file() else {}
    known[name] = result
    path.write_text(json.dumps(known, indent=1, sort_keys=True))
    print(name, result)
    return result


# ---- the runs -------------------------------------------------------------------------------------

H = 1e-3


def test_vehicle_validation_run_under_wine_gives_the_linux_numbers(harness, unpacked):
    """The validation run (free rolling, 16.1 m/s at first contact), 0.3 s, every output after
    every step; the Linux side is also checked against FMPy's run of tests/test_vehicle_fmu.py."""
    s = Script(unpacked["vehicle"], "vehicle").inst("veh").add("setup", hexbits(0.0))
    s.setr(v0=16.1, barrier_distance=0.0).add("enter").add("exit").get_outputs()
    n = 300
    for i in range(n):
        s.step(i * H, H).get_outputs()
    s.add("terminate").add("free")
    win, lin, _ = run_both(harness, s)
    compare("vehicle validation run", win, lin)
    # The harness drives the FMU as FMPy does: the Linux side equals tests/test_vehicle_fmu.py's run.
    from test_vehicle_fmu import run as fmpy_run
    names = [v.name for v in s.outputs if v.type == "Real"]
    ref = fmpy_run(str(extracted(fmu_path("vehicle")).unzipdir), {"v0": 16.1, "barrier_distance": 0.0},
                   t_end=n * H, outputs=tuple(names))
    rows = real_columns(lin)
    assert len(rows) == n + 1
    for j, name in enumerate(names):
        assert [bits(r[j]) for r in rows] == [bits(x) for x in ref[name]], name
    crush = [r[names.index("crush")] for r in rows]
    assert 0.55 <= max(crush) <= 0.70, "the validation run crushes the front end"


def test_occupant_on_a_prescribed_motion_under_wine_gives_the_linux_numbers(harness, unpacked):
    """The occupant driven by a crash-like half-sine pulse (300 m/s², 80 ms) with input
    derivatives, 0.2 s."""
    motion = half_sine_pulse(300.0, 0.08, v0=16.1)
    s = Script(unpacked["occupant"], "occupant").inst("occ").add("setup", hexbits(0.0)).add("enter")
    s.setr(**{k: v for k, v in motion(0.0)[0].items() if k in MOTION}).add("exit").get_outputs()
    for i in range(200):
        vals, rates = motion(i * H)
        s.setr(**{k: vals[k] for k in MOTION}).setd(**{k: rates[k] for k in MOTION})
        s.step(i * H, H).get_outputs()
    s.add("terminate").add("free")
    win, lin, _ = run_both(harness, s)
    compare("occupant half-sine pulse", win, lin)
    names = [v.name for v in s.outputs if v.type == "Real"]
    head = [r[names.index("head_displacement")] for r in real_columns(lin)]
    assert max(head) > 0.1, "the pulse moves the head"


def test_crash_fmu_validation_run_under_wine_gives_the_linux_numbers(harness, unpacked):
    """crash.fmu, the whole system as one FMU, in its validation run (case 1, 16.1 m/s at the
    barrier, 0.4 s at its 1 ms step; tests/test_crash_fmu.py checks that the .so gives crashsim's
    numbers bit for bit): under Wine its runtime reads its resources from a file:///Z:/... URI,
    unpacks the component FMUs inside and loads their win64 DLLs, and every output at every step
    agrees with the Linux run within the tolerance."""
    d = unpacked["crash"]
    for inner in sorted((d / "resources").glob("*.fmu")):
        with zipfile.ZipFile(inner) as z:
            assert any(n.startswith("binaries/win64/") and n.endswith(".dll") for n in z.namelist()), inner.name
    s = Script(d, "crash").inst("crash").add("setup", hexbits(0.0))
    s.seti(**{"controller.case": 1}).setr(**{"vehicle.v0": 16.1, "vehicle.barrier_distance": 0.0})
    s.add("enter").add("exit").get_outputs()
    n = 400
    for i in range(n):
        s.step(i * H, H).get_outputs()
    s.add("terminate").add("free")
    win, lin, err = run_both(harness, s)
    assert "s inst ok" in win and "s exit 0" in win, "\n".join(win[:5]) + "\n" + err[-3000:]
    assert win.count("s step 0") == n, err[-3000:]
    compare("crash.fmu validation run", win, lin)
    names = [v.name for v in s.outputs if v.type == "Real"]
    rows = real_columns(lin)
    assert len(rows) == n + 1 and len(names) == len(rows[0])
    crush = [r[names.index("vehicle.crush")] for r in rows]
    assert 0.55 <= max(crush) <= 0.70, "the validation run crushes the front end"
    head = [r[names.index("occupant.head_displacement")] for r in rows]
    assert max(head) > 0.1, "the impact moves the occupant's head"


@pytest.mark.parametrize("case", [1, 2, 3, 4, 5])
def test_controller_cases_under_wine_give_the_linux_numbers(harness, unpacked, case):
    """The controller's relay sequence (tests/test_abs_fmu.py's slip history, with a pitch that
    swings through the anti-pitch band) in each case, 0.4 s."""
    s = Script(unpacked["abs"], "abs").inst(f"abs{case}").add("setup", hexbits(0.0))
    s.seti(case=case).setr(sample_period=H).add("enter").add("exit")
    for n in range(400):
        wf, wr = omegas(n)
        theta = 0.01 * math.sin(2 * math.pi * n / 130)
        s.setr(v=20.0, omega_front=wf, omega_rear=wr, theta=theta, theta_dot=0.0)
        s.step(n * H, H).get_outputs()
    s.add("free")
    win, lin, _ = run_both(harness, s)
    compare(f"controller case {case}", win, lin)
    applied = [ln for ln in lin if ln.startswith("b ")]
    if case >= 2:
        assert len(set(applied)) > 2, "the relay switches"


# ---- hostile callers ------------------------------------------------------------------------------


def test_hostile_calls_are_refused_alike_under_wine(harness, unpacked):
    """A NULL instance, a NULL array with a nonzero length, NaN, a step in the wrong state, a NULL
    callbacks pointer: the same statuses under Wine as on Linux, and none is fmi2OK."""
    s = Script(unpacked["vehicle"], "vehicle").add("null_step").inst("h").add("step", hexbits(0.0), hexbits(H))
    s.add("setup", hexbits(0.0)).add("enter").add("getr_null", 3).setr(v0=float("nan"))
    s.add("exit").step(0.0, -H).step(0.0, H).add("free")
    s.add("inst_null_callbacks", "h2", s.md.guid, "{RESOURCES}")
    win, lin, _ = run_both(harness, s)
    compare("hostile calls", win, lin, reads=False)
    statuses = {ln.split()[1]: ln.split()[2] for ln in win if ln.startswith("s ")}
    for call in ("null_step", "getr_null", "setr"):
        assert statuses[call] in ("3", "4"), f"{call}: {statuses[call]}\n" + "\n".join(win)
    first_step = next(ln for ln in win if ln.startswith("s step"))
    assert first_step == "s step 3", "fmi2DoStep before initialization is refused"


def test_panic_on_purpose_under_wine_returns_fatal_and_the_harness_survives(harness, unpacked):
    """FMI2CS_TEST_PANIC=fmi2DoStep@boom: instance boom panics in fmi2DoStep, which returns
    fmi2Fatal; the instance then refuses other calls; it can be freed, and a second instance of
    the same DLL in the same process runs normally."""
    s = Script(unpacked["abs"], "abs")
    for name in ("boom", "fine"):
        s.inst(name).add("setup", hexbits(0.0)).add("enter").add("exit")
        s.setr(v=20.0, omega_front=60.0, omega_rear=60.0).step(0.0, H).get_outputs().step(H, H)
        s.add("free").add("echo", "freed", name)
    win, lin, err = run_both(harness, s, env={"FMI2CS_TEST_PANIC": "fmi2DoStep@boom"})
    assert win == lin, "\n".join(f"{a!r} {b!r}" for a, b in zip(win, lin) if a != b)
    boom = win[: win.index("echo freed boom")]
    fine = win[win.index("echo freed boom"):]
    steps = [ln for ln in boom if ln.startswith("s step")]
    assert steps[0] == "s step 4" and "s step 0" not in steps, "\n".join(boom)
    assert "s getr 3" in boom or "s getr 4" in boom, "the instance refuses reads after the panic"
    assert fine.count("s step 0") == 2 and "s getr 0" in fine, "\n".join(fine)
    assert win[-1] == "end"
    assert re.search(r"log 4 .*panic", err, re.I), f"no fmi2Fatal log of the panic:\n{err[-2000:]}"


# ---- reproducibility ------------------------------------------------------------------------------


def test_rebuilding_gives_byte_identical_dlls(work):
    """fmu-abs (its own code and fmi2cs; the standard library stays built) built again for
    Windows, in a copy of the Windows target folder, gives the DLL ./build.sh packaged, byte for
    byte."""
    copy = ROOT / "target" / "win-repro"
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(ROOT / "target" / "win", copy, symlinks=True)
    try:
        (copy / "x86_64-pc-windows-gnu" / "release" / "abs.dll").unlink()
        subprocess.run([str(ROOT / "tools" / "windows" / "build.sh"), "--target-dir", "target/win-repro",
                        "--clean", "fmu-abs", "--clean", "fmi2cs", "fmu-abs"], check=True,
                       capture_output=True, text=True)
        again = (copy / "x86_64-pc-windows-gnu" / "release" / "abs.dll").read_bytes()
    finally:
        shutil.rmtree(copy, ignore_errors=True)
    with zipfile.ZipFile(fmu_path("abs")) as z:
        packaged = z.read("binaries/win64/abs.dll")
    assert again == packaged, "a rebuilt abs.dll differs from the packaged one"
