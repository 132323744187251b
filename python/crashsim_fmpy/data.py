"""The files shipped inside the installed package (folder ``crashsim_fmpy/data/``, filled by
``./build.sh`` before the wheel is built): the study's FMUs, the SSP system, the built-in
scenarios and the cross-check reference results of each FMU (``reference/<id>/``)."""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"


def _require(path: Path, what: str) -> Path:
    if not path.is_file():
        have = sorted(p.name for p in DATA.glob("*")) if DATA.is_dir() else []
        raise FileNotFoundError(
            f"{what}: {path} is not in this installation of crashsim_fmpy (it has: "
            f"{', '.join(have) or 'no data folder'}); in the repository, ./build.sh puts the "
            "FMUs, the SSP and the references into python/crashsim_fmpy/data/ before the wheel is built"
        )
    return path


def fmus() -> list[str]:
    """The model identifiers of the FMUs in the package, sorted."""
    return sorted(p.stem for p in DATA.glob("*.fmu"))


def fmu_path(model_identifier: str) -> Path:
    """The installed FMU ``<model_identifier>.fmu`` (for example ``fmu_path("vehicle")``)."""
    if not (model_identifier.isidentifier() and model_identifier.isascii()):
        raise ValueError(f"model identifier = {model_identifier!r} is not a valid FMU name")
    return _require(DATA / f"{model_identifier}.fmu", f"FMU {model_identifier!r} (available: {fmus()})")


def ssp_path() -> Path:
    """The installed SSP system of the study (``crash.ssp``: SSD, parameter sets and FMUs)."""
    return _require(DATA / "crash.ssp", "the SSP system")


def scenarios_path() -> Path:
    """The built-in scenarios (the output of ``crashsim scenarios``) as a JSON file."""
    return _require(DATA / "scenarios.json", "the built-in scenarios")


def reference_dir(model_identifier: str) -> Path:
    """The cross-check reference of an FMU: ``<id>_ref.csv``, ``<id>_ref.opt`` and, where the FMU
    has inputs, ``<id>_in.csv``."""
    d = DATA / "reference" / model_identifier
    _require(d / f"{model_identifier}_ref.csv", f"the reference results of {model_identifier!r}")
    return d


def version() -> str:
    """The installed distribution's version (``0+unknown`` when run from a source tree)."""
    try:
        return metadata.version("crashsim-fmpy")
    except metadata.PackageNotFoundError:
        return "0+unknown"
