"""Fixtures for the FMU tests. The machinery lives in fmi_helpers.py; this file only wires it into
pytest."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmi_helpers import DIST, Instance, extracted, require_fmu  # noqa: E402


def listed_fmus() -> list[str]:
    """The FMUs of fmus.txt at the repository root (one modelIdentifier a line, `#` comments),
    the list build.sh packages."""
    text = (Path(__file__).resolve().parent.parent / "fmus.txt").read_text()
    return [name for name in (line.split("#")[0].strip() for line in text.splitlines()) if name]


#: The FMUs the generic FMI-layer battery (test_fmi_layer.py) runs on: every FMU of fmus.txt;
#: FMU_TEST_IDS=abs overrides the list for a quicker run.
FMU_IDS = [s for s in os.environ.get("FMU_TEST_IDS", ",".join(listed_fmus())).split(",") if s]


def fmu_file(fmu_id: str) -> Path:
    return require_fmu(DIST / f"{fmu_id}.fmu")


@pytest.fixture(scope="session")
def abs_fmu() -> Path:
    """dist/abs.fmu (fails, does not skip, when missing)."""
    return fmu_file("abs")


@pytest.fixture(params=FMU_IDS)
def any_fmu(request) -> Path:
    """Each FMU of FMU_IDS in turn, for tests of the shared FMI layer."""
    return fmu_file(request.param)


@pytest.fixture
def make_instance():
    """Factory: make_instance(fmu_path, name=..., **kw) -> Instance with a capturing logger; every
    instance made is freed at teardown."""
    made: list[Instance] = []

    def make(fmu_path, name: str | None = None, **kw) -> Instance:
        inst = Instance(fmu_path, name=name or f"inst{len(made)}", **kw)
        made.append(inst)
        return inst

    yield make
    for inst in reversed(made):
        inst.free()


@pytest.fixture
def abs_instance(abs_fmu, make_instance) -> Instance:
    """A freshly instantiated abs instance (state Instantiated)."""
    return make_instance(abs_fmu, name="abs1")


@pytest.fixture(scope="session")
def abs_extracted(abs_fmu):
    return extracted(abs_fmu)
