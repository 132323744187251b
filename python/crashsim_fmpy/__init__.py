"""crashsim_fmpy: the crash study's co-simulation master (crashsim/src/cosim.rs) in Python, on
fmpy. See python/README.md."""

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

__all__ = [
    "Component",
    "System",
    "Variable",
    "load_system",
    "read_rust_csv",
    "resolved_overrides",
    "results_settings",
    "run",
]
