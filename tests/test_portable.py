"""The shipped binaries load on older Linux and the FMUs stay small (issue 15):

- every shared library in ``dist/`` (the ``binaries/linux64/*.so`` inside each ``.fmu``, also
  those inside ``dist/crash.ssp``, ``dist/fixtures/`` and the wheel) and the ``crashsim`` of the
  wheel need no GLIBC symbol version above 2.17 (``objdump -T``: RHEL/CentOS 7 and later, the
  manylinux2014 baseline), and carry no debug info;
- every ``.fmu`` in ``dist/`` is at most 600 KB for each platform it holds (``binaries/linux64``
  and ``binaries/win64``: each binary carries its own standard library), but the FMUs of ``systems.txt`` (``dist/crash.fmu``
  holds the three study FMUs, about 1 MB, and a binary that runs crashsim inside): their sizes are
  printed;
- every FMU carries ``documentation/index.html``, a well-formed HTML page naming each of its
  variables, that headless Chromium renders to a screenshot that is not blank.
"""

from __future__ import annotations

import html.parser
import io
import re
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
MAX_GLIBC = (2, 17)
MAX_FMU_BYTES = 600 * 1000


def listed_fmus() -> list[str]:
    text = (ROOT / "fmus.txt").read_text()
    return [n for n in (line.split("#")[0].strip() for line in text.splitlines()) if n]


def fmu_files() -> list[Path]:
    files = (sorted(DIST.glob("*.fmu")) + sorted(DIST.glob("fmi3/*.fmu"))
             + sorted(DIST.glob("fixtures/*.fmu")))
    assert files, f"no .fmu in {DIST}: run ./build.sh"
    return files


def libraries() -> list[tuple[str, bytes]]:
    """(where, bytes) of every shared library in dist/ (inside each FMU, inside the FMUs of each
    SSP and of the wheel) and of the crashsim executable in the wheel."""
    out = []

    def scan(label: str, z: zipfile.ZipFile):
        for name in z.namelist():
            if name.endswith(".so") or re.search(r"\.data/scripts/crashsim$", name):
                out.append((f"{label}!{name}", z.read(name)))
            elif name.endswith(".fmu"):
                scan(f"{label}!{name}", zipfile.ZipFile(io.BytesIO(z.read(name))))

    for f in fmu_files() + sorted(DIST.glob("*.ssp")) + sorted(DIST.glob("*.whl")):
        scan(str(f.relative_to(ROOT)), zipfile.ZipFile(f))
    for f in sorted(DIST.rglob("*.so")):
        out.append((str(f.relative_to(ROOT)), f.read_bytes()))
    return out


def glibc_versions(objdump_t: str) -> set[tuple[int, ...]]:
    return {tuple(int(x) for x in m.split(".")) for m in re.findall(r"GLIBC_([0-9]+(?:\.[0-9]+)+)", objdump_t)}


def test_glibc_versions_are_parsed():
    text = "0000 DF *UND* 0 GLIBC_2.2.5 memcpy\n0000 DF *UND* 0 (GLIBC_2.34) __libc_start_main\n"
    assert glibc_versions(text) == {(2, 2, 5), (2, 34)}
    assert max(glibc_versions(text)) > MAX_GLIBC


def test_every_shared_library_needs_at_most_glibc_2_17_and_has_no_debug_info():
    libs = libraries()
    ids = listed_fmus()
    for i in ids:
        assert any(w.endswith(f"binaries/linux64/{i}.so") for w, _ in libs), f"{i}.so not found in dist/"
    assert any(w.endswith("/scripts/crashsim") for w, _ in libs), "no crashsim in the wheel of dist/"
    tmp = Path(tempfile.mkdtemp(prefix="test-portable-"))
    try:
        for k, (where, blob) in enumerate(libs):
            so = tmp / f"{k}.so"
            so.write_bytes(blob)
            dyn = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
            versions = glibc_versions(dyn)
            assert versions, f"{where}: objdump -T shows no GLIBC symbol version at all:\n{dyn[:2000]}"
            newest = max(versions)
            too_new = sorted(
                f"{line.split()[-1]}@GLIBC_{'.'.join(map(str, v))}"
                for line in dyn.splitlines()
                for v in glibc_versions(line)
                if v > MAX_GLIBC
            )
            assert newest <= MAX_GLIBC, (
                f"{where} needs GLIBC_{'.'.join(map(str, newest))} > 2.17; symbols: {too_new[:20]}"
            )
            sections = subprocess.run(["readelf", "-S", "-W", str(so)], capture_output=True, text=True,
                                      check=True).stdout
            debug = sorted(set(re.findall(r"\.debug_[a-z_]+", sections)))
            assert not debug, f"{where} carries debug info: {debug}"
            if where.endswith(".so"):
                exported = {line.split()[-1] for line in dyn.splitlines() if " .text" in line}
                assert "fmi2DoStep" in exported, f"{where}: fmi2DoStep is not exported (stripped too much?)"
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def listed_systems() -> list[str]:
    text = (ROOT / "systems.txt").read_text()
    return [n for n in (line.split("#")[0].strip() for line in text.splitlines()) if n]


def platforms_of(fmu: Path) -> set[str]:
    """The platform folders under ``binaries/`` of an FMU (``linux64``, ``win64``, ...)."""
    with zipfile.ZipFile(fmu) as z:
        return {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}


def test_every_fmu_is_at_most_600_kb_per_platform():
    # The 600 KB budget (issue 15) was set for an FMU of one platform; an FMU now holds one
    # binary per platform (Linux and Windows, each with its own copy of the standard library),
    # so its budget is 600 KB for each platform it holds.
    systems = {f"{n}.fmu" for n in listed_systems()}
    files = fmu_files()
    sizes = {f"{f.parent.name}/{f.name}": f.stat().st_size for f in files}
    counts = {f"{f.parent.name}/{f.name}": len(platforms_of(f)) for f in files}
    assert all(n >= 1 for n in counts.values()), counts
    big = {n: s for n, s in sizes.items()
           if s > MAX_FMU_BYTES * counts[n] and n.split("/")[1] not in systems}
    print("\nFMU sizes (bytes) and platforms:", {n: (s, counts[n]) for n, s in sizes.items()},
          "(no limit for the system FMUs", sorted(systems), ")")
    assert not big, f"FMUs above {MAX_FMU_BYTES} bytes per platform: {big}"


class WellFormed(html.parser.HTMLParser):
    """Checks that every element is closed in order (void elements excepted) and collects the
    text; errors are collected in ``problems``."""

    VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
            "track", "wbr"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack: list[tuple[str, tuple[int, int]]] = []
        self.problems: list[str] = []
        self.text: list[str] = []
        self.doctype = None

    def handle_decl(self, decl):
        self.doctype = decl

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append((tag, self.getpos()))

    def handle_startendtag(self, tag, attrs):
        if tag not in self.VOID:
            self.problems.append(f"<{tag}/> at {self.getpos()}: not a void element")

    def handle_endtag(self, tag):
        if tag in self.VOID:
            self.problems.append(f"</{tag}> at {self.getpos()}: void element closed")
        elif not self.stack or self.stack[-1][0] != tag:
            self.problems.append(f"</{tag}> at {self.getpos()} closes {self.stack[-1] if self.stack else 'nothing'}")
        else:
            self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


def documentation(fmu: Path) -> str:
    with zipfile.ZipFile(fmu) as z:
        assert "documentation/index.html" in z.namelist(), f"{fmu} has no documentation/index.html"
        return z.read("documentation/index.html").decode("utf-8")


@pytest.mark.parametrize("fmu_id", listed_fmus())
def test_documentation_is_well_formed_html_naming_every_variable(fmu_id):
    fmu = DIST / f"{fmu_id}.fmu"
    page = documentation(fmu)
    p = WellFormed()
    p.feed(page)
    p.close()
    assert p.doctype and p.doctype.lower() == "doctype html", f"doctype: {p.doctype!r}"
    assert not p.problems, p.problems[:10]
    assert not p.stack, f"unclosed elements: {p.stack[:10]}"
    text = " ".join(p.text)
    with zipfile.ZipFile(fmu) as z:
        md = z.read("modelDescription.xml").decode()
    names = re.findall(r'<ScalarVariable\s+name="([^"]+)"', md)
    assert names, "no variable in the modelDescription"
    missing = [n for n in names if n not in text]
    assert not missing, f"index.html does not name {missing}"
    for heading in ("Contract", "Variables", "Deviations from the printed paper"):
        assert f">{heading}</h2>" in page, f"no section {heading!r}"
    if (ROOT / f"fmu-{fmu_id}" / "README.md").is_file():
        assert ">Equations as implemented</h2>" in page
    assert "src=" not in page and "<script" not in page, "the page must be self-contained"


def chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail("no headless Chromium (Debian package chromium): ./build.sh test installs it")


def screenshot(page_dir: Path, out: Path) -> None:
    subprocess.run(
        [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         f"--user-data-dir={page_dir / 'profile'}", "--window-size=1000,1400",
         f"--screenshot={out}", (page_dir / "index.html").as_uri()],
        capture_output=True, text=True, timeout=120, check=True,
    )
    assert out.is_file(), f"chromium wrote no screenshot {out}"


def ink(png: Path) -> tuple[float, int]:
    """Fraction of pixels that are not the page background, and the number of colours."""
    from PIL import Image

    img = Image.open(png).convert("RGB")
    colours = img.getcolors(maxcolors=1 << 24)
    background = max(colours)[1]
    total = img.width * img.height
    other = sum(n for n, c in colours if c != background)
    return other / total, len(colours)


@pytest.mark.parametrize("fmu_id", listed_fmus())
def test_documentation_renders_in_headless_chromium(fmu_id, tmp_path):
    (tmp_path / "index.html").write_text(documentation(DIST / f"{fmu_id}.fmu"), encoding="utf-8")
    shot = tmp_path / "page.png"
    screenshot(tmp_path, shot)
    frac, n_colours = ink(shot)
    # A blank page (for contrast): one colour, no ink.
    blank = tmp_path / "blank"
    blank.mkdir()
    (blank / "index.html").write_text("<!DOCTYPE html><html><head><title>x</title></head><body></body></html>")
    screenshot(blank, tmp_path / "blank.png")
    blank_frac, _ = ink(tmp_path / "blank.png")
    print(f"\n{fmu_id}: {frac:.1%} of the screenshot is ink, {n_colours} colours (blank page: {blank_frac:.1%})")
    assert blank_frac == 0.0
    assert frac > 0.02 and n_colours > 16, f"the screenshot of {fmu_id}'s index.html looks empty"
