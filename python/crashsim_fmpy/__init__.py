"""crashsim_fmpy: the crash study's co-simulation master (crashsim/src/cosim.rs) in Python, on
fmpy, with the study's FMUs, SSP system and cross-check references inside the installed package
(``fmu_path("vehicle")``, ``ssp_path()``, ``reference_dir("vehicle")``). See python/README.md."""

from .data import fmu_path, fmus, reference_dir, scenarios_path, ssp_path, version

from .master import (
    Component,
    System,
    Variable,
    load_system,
    read_rust_csv,
    resolved_overrides,
    results_settings,
    run,
)

__version__ = version()

__all__ = [
    "Component",
    "System",
    "Variable",
    "fmu_path",
    "fmus",
    "load_system",
    "read_rust_csv",
    "reference_dir",
    "resolved_overrides",
    "results_settings",
    "run",
    "scenarios_path",
    "ssp_path",
]
