"""Workarounds for known limitations of the FMPy release the project pins (0.3.32).

``simulate_fmu(..., set_input_derivatives=True)`` allocates the derivative buffer of the
continuous inputs with room for exactly 9 values (``fmpy/simulation.py``, class ``Input``), so it
fails with ``ValueError`` for any FMU (or input table) with another number of continuous Real
inputs. :func:`sized_input_derivatives` sizes that buffer to the inputs actually set, for as long
as the ``with`` block lasts::

    from fmpy import simulate_fmu
    from crashsim_fmpy.fmpy_compat import sized_input_derivatives

    with sized_input_derivatives():
        result = simulate_fmu("occupant.fmu", input=table, set_input_derivatives=True, ...)
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

__all__ = ["sized_input_derivatives"]


@contextmanager
def sized_input_derivatives() -> Iterator[None]:
    """Within the block, ``fmpy.simulation.Input`` sizes each derivative buffer to its inputs."""
    from fmpy import simulation

    original = simulation.Input.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.continuous = [
            info._replace(derivatives=(info.values._type_ * len(info.vrs))())
            for info in self.continuous
        ]

    simulation.Input.__init__ = init
    try:
        yield
    finally:
        simulation.Input.__init__ = original
