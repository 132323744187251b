"""A Python (fmpy) master for the crash SSP: the algorithm of ``crashsim/src/cosim.rs::run``.

Same FMUs, same call sequence, same arithmetic as the Rust master, so that both give the same
numbers (bit for bit, with the same platform and FMU binaries):

* instantiate every component (SSD order), ``fmi2SetupExperiment(start, stop = start + n h)``,
  set the SSD's parameter bindings (``.ssv`` sources and inline sets), then the overrides;
* ``fmi2EnterInitializationMode`` for all; propagate twice in component order (set the inputs
  from the newest outputs, read the outputs); ``fmi2ExitInitializationMode`` for all; read all
  outputs; record the row at ``start``;
* for ``k`` in ``0..n``: ``t = start + k h`` (computed, not accumulated); for each component in
  SSD order: set its inputs (source not yet stepped in this round: its value at ``t``; stepped:
  its newest value, except for an FMU with ``canInterpolateInputs`` when input derivatives are
  on, where a Real input gets the value at ``t`` and the chord derivative ``(y(t+h) - y(t)) / h``
  with ``fmi2SetRealInputDerivatives``, order 1); ``fmi2DoStep(t, h)``; read its outputs.
  Record the row at ``start + (k + 1) h``.

Outputs are recorded per component in modelDescription order (columns ``component.name``, the
Rust CSV's order); Booleans as 0.0/1.0, Integers as floats.

This deliberately does not use ``fmpy.ssp.simulation.simulate_ssp`` (a Jacobi loop that ignores
ParameterBindings).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import find_components, read_ssd

__all__ = [
    "Variable",
    "Component",
    "System",
    "load_system",
    "feeding",
    "restricted",
    "run",
    "resolved_overrides",
    "results_settings",
    "read_rust_csv",
]

_SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

# Rust's `value as i32`: truncation towards zero, saturating, NaN -> 0.
_I32_MIN, _I32_MAX = -(2**31), 2**31 - 1


def _as_i32(x: float) -> int:
    if math.isnan(x):
        return 0
    if x >= _I32_MAX:
        return _I32_MAX
    if x <= _I32_MIN:
        return _I32_MIN
    return int(x)


@dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    causality: str
    type: str  # 'Real', 'Integer', 'Boolean', 'String', 'Enumeration'
    #: The ``min`` and ``max`` of a Real or Integer variable and the ``unit`` of a Real, if the
    #: modelDescription gives them (what crashsim checks a scenario's parameters against).
    min: float | None = None
    max: float | None = None
    unit: str | None = None


def _variable(v) -> Variable:
    """An fmpy ModelVariable as a :class:`Variable`."""
    def num(x):
        try:
            return float(x) if x is not None else None
        except ValueError:
            return None
    ranged = v.type in ("Real", "Integer")
    return Variable(v.name, v.valueReference, v.causality, v.type,
                    min=num(v.min) if ranged else None, max=num(v.max) if ranged else None,
                    unit=v.unit if v.type == "Real" else None)


@dataclass
class Component:
    name: str
    fmu_path: Path
    unzip_dir: Path
    guid: str
    model_identifier: str
    can_interpolate_inputs: bool
    variables: dict[str, Variable]
    #: Recorded outputs: every Real/Integer/Boolean output, modelDescription order.
    outputs: list[Variable]
    #: SSD parameter bindings, in binding order: (name, type, value).
    parameters: list[tuple[str, str, object]] = field(default_factory=list)
    #: Inputs fed by connections: (source component index, source output position, input).
    links: list[tuple[int, int, Variable]] = field(default_factory=list)


@dataclass
class System:
    ssp_path: Path
    components: list[Component]
    workdir: Path
    #: False for a view of another system's components (:func:`restricted`): closing it
    #: leaves the extracted FMUs to their system.
    owns_workdir: bool = True

    def columns(self) -> list[str]:
        """``component.output`` in component order, as in the Rust CSV (without ``time``)."""
        return [f"{c.name}.{o.name}" for c in self.components for o in c.outputs]

    def component(self, name: str) -> int:
        for i, c in enumerate(self.components):
            if c.name == name:
                return i
        raise KeyError(
            f"no component {name} (the system has {', '.join(c.name for c in self.components)})"
        )

    def close(self) -> None:
        if self.owns_workdir:
            shutil.rmtree(self.workdir, ignore_errors=True)


def feeding(system: System, wanted: Iterable[str]) -> list[str]:
    """The components whose outputs the outputs of ``wanted`` depend on: these and, through
    the connections, every component that feeds one of their inputs, in system order
    (crashsim's ``Plan::feeding``)."""
    need = {system.component(n) for n in wanted}
    todo = list(need)
    while todo:
        for src, _, _ in system.components[todo.pop()].links:
            if src not in need:
                need.add(src)
                todo.append(src)
    return [c.name for i, c in enumerate(system.components) if i in need]


def restricted(system: System, names: Iterable[str]) -> System:
    """The system of only the components ``names`` (in system order), each fed as before
    (crashsim's ``Plan::restricted``): their outputs in a :func:`run` are the same bits as in
    a run of the whole system, provided every component that feeds them is among them
    (:func:`feeding`); ValueError otherwise. A view: it shares the system's extracted FMUs."""
    keep = [i for i, c in enumerate(system.components) if c.name in set(names)]
    index = {old: new for new, old in enumerate(keep)}
    comps = []
    for i in keep:
        c = system.components[i]
        for src, _, var in c.links:
            if src not in index:
                raise ValueError(f"component {c.name}: input {var.name} is fed by "
                                 f"{system.components[src].name}, which is left out")
        comps.append(replace(c, links=[(index[src], pos, var) for src, pos, var in c.links]))
    return System(ssp_path=system.ssp_path, components=comps, workdir=system.workdir,
                  owns_workdir=False)


def _typed(type_: str, raw, what: str):
    """A parameter value (text from an .ssv, or a Python value) as the FMU variable's type."""
    if type_ == "Real":
        if isinstance(raw, bool):
            raise TypeError(f"{what}: {raw!r} is not a Real")
        return float(raw)
    if type_ == "Integer":
        if isinstance(raw, bool):
            raise TypeError(f"{what}: {raw!r} is not an Integer")
        if isinstance(raw, str):
            return int(raw)
        if isinstance(raw, float) and not raw.is_integer():
            raise TypeError(f"{what}: {raw!r} is not an Integer")
        v = int(raw)
        if not _I32_MIN <= v <= _I32_MAX:
            raise ValueError(f"{what}: {raw!r} does not fit an fmi2Integer")
        return v
    if type_ == "Boolean":
        if isinstance(raw, str):
            if raw in ("true", "1"):
                return True
            if raw in ("false", "0"):
                return False
            raise ValueError(f"{what}: {raw!r} is not a valid Boolean")
        return bool(raw)
    raise TypeError(f"{what}: unsupported type {type_}")


def load_system(ssp_path: str | os.PathLike, workdir: str | os.PathLike | None = None) -> System:
    """Parses the SSD of ``ssp_path`` (fmpy.ssp.ssd.read_ssd), extracts each component's FMU and
    checks the connections and parameter bindings against the modelDescriptions."""
    ssp_path = Path(ssp_path)
    if not ssp_path.is_file():
        raise FileNotFoundError(f"{ssp_path}: no such SSP file (run ./build.sh)")
    wd = Path(tempfile.mkdtemp(prefix="crashsim_fmpy_", dir=workdir))
    try:
        ssd = read_ssd(str(ssp_path))
        comps: list[Component] = []
        with zipfile.ZipFile(ssp_path) as zf:
            for sc in find_components(ssd.system):
                fmu_file = wd / "ssp" / sc.source
                fmu_file.parent.mkdir(parents=True, exist_ok=True)
                with zf.open(sc.source) as src, open(fmu_file, "wb") as dst:
                    shutil.copyfileobj(src, dst)
                md = read_model_description(str(fmu_file))
                if md.coSimulation is None:
                    raise ValueError(f"component {sc.name}: {sc.source} has no Co-Simulation")
                unzip = Path(extract(str(fmu_file), unzipdir=str(wd / "fmu" / sc.name)))
                variables = {v.name: _variable(v) for v in md.modelVariables}
                outputs = [
                    variables[v.name]
                    for v in md.modelVariables
                    if v.causality == "output" and v.type in ("Real", "Integer", "Boolean")
                ]
                params: list[tuple[str, str, object]] = []
                for b in sc.parameterBindings:
                    for ps in b.parameterValues:
                        for p in ps.parameters:
                            var = variables.get(p.name)
                            what = f"component {sc.name}: parameter binding {p.name}"
                            if var is None:
                                raise KeyError(f"{what}: not a variable of {sc.source}")
                            if var.causality not in ("parameter", "input"):
                                raise ValueError(f"{what}: causality {var.causality}")
                            if p.type != var.type:
                                raise TypeError(f"{what}: {p.type} value for a {var.type}")
                            params.append((p.name, var.type, _typed(var.type, p.value, what)))
                comps.append(
                    Component(
                        name=sc.name,
                        fmu_path=fmu_file,
                        unzip_dir=unzip,
                        guid=md.guid,
                        model_identifier=md.coSimulation.modelIdentifier,
                        can_interpolate_inputs=bool(md.coSimulation.canInterpolateInputs),
                        variables=variables,
                        outputs=outputs,
                        parameters=params,
                    )
                )
        index = {c.name: i for i, c in enumerate(comps)}
        fed: set[tuple[int, int]] = set()
        for k in ssd.system.connections:
            what = f"connection {k.startElement}.{k.startConnector} -> {k.endElement}.{k.endConnector}"
            if k.startElement not in index or k.endElement not in index:
                raise KeyError(f"{what}: unknown component")
            s, d = index[k.startElement], index[k.endElement]
            sv = comps[s].variables.get(k.startConnector)
            dv = comps[d].variables.get(k.endConnector)
            if sv is None or dv is None:
                raise KeyError(f"{what}: unknown variable")
            if sv.causality != "output" or dv.causality != "input":
                raise ValueError(f"{what}: must go from an output to an input")
            if sv.type != dv.type:
                raise TypeError(f"{what}: type {sv.type} does not match {dv.type}")
            if (d, dv.vr) in fed:
                raise ValueError(f"{what}: the input is already fed")
            fed.add((d, dv.vr))
            pos = next(
                j for j, o in enumerate(comps[s].outputs) if o.vr == sv.vr and o.type == sv.type
            )
            comps[d].links.append((s, pos, dv))
        return System(ssp_path=ssp_path, components=comps, workdir=wd)
    except BaseException:
        shutil.rmtree(wd, ignore_errors=True)
        raise


def _set_value(fmu: FMU2Slave, var: Variable, value) -> None:
    if var.type == "Real":
        fmu.setReal([var.vr], [value])
    elif var.type == "Integer":
        fmu.setInteger([var.vr], [value])
    elif var.type == "Boolean":
        fmu.setBoolean([var.vr], [1 if value else 0])
    else:
        raise TypeError(f"{var.name}: unsupported type {var.type}")


class _Plan:
    """Precomputed value references and column slices for the loop."""

    def __init__(self, system: System):
        self.widths = [len(c.outputs) for c in system.components]
        self.offsets = list(np.cumsum([0] + self.widths[:-1]))
        self.out_vrs = []  # per component: (real vrs, real slots, int vrs, int slots, bool ...)
        for c, off in zip(system.components, self.offsets):
            groups = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
            for j, o in enumerate(c.outputs):
                groups[o.type][0].append(o.vr)
                groups[o.type][1].append(off + j)
            self.out_vrs.append(groups)
        self.links = []  # per component: list of (column, type, dst vr, source index)
        for c in system.components:
            self.links.append(
                [(self.offsets[s] + pos, v.type, v.vr, s) for (s, pos, v) in c.links]
            )


def _read_outputs(fmu: FMU2Slave, groups, curr: list) -> None:
    rv, rs = groups["Real"]
    # Rust reads the Reals unconditionally (also an empty list), Integers and Booleans if any.
    vals = fmu.getReal(rv)
    for s, x in zip(rs, vals):
        curr[s] = x
    iv, is_ = groups["Integer"]
    if iv:
        for s, x in zip(is_, fmu.getInteger(iv)):
            curr[s] = float(x)
    bv, bs = groups["Boolean"]
    if bv:
        for s, x in zip(bs, fmu.getBoolean(bv)):
            curr[s] = 1.0 if x != 0 else 0.0


def _set_inputs(fmu, links, can_interpolate, prev, curr, stepped, input_derivatives, h) -> None:
    """cosim.rs::set_inputs. ``stepped`` is None during initialization."""
    if not links:
        return
    interpolate = can_interpolate and stepped is not None and input_derivatives
    real_vr, real, der = [], [], []
    int_vr, ints, bool_vr, bools = [], [], [], []
    for col, ty, vr, src in links:
        src_stepped = stepped is not None and stepped[src]
        if not src_stepped:
            value, d = curr[col], 0.0
        elif interpolate and ty == "Real":
            value, d = prev[col], (curr[col] - prev[col]) / h
        else:
            value, d = curr[col], 0.0
        if ty == "Real":
            real_vr.append(vr)
            real.append(value)
            der.append(d)
        elif ty == "Integer":
            int_vr.append(vr)
            ints.append(_as_i32(value))
        else:
            bool_vr.append(vr)
            bools.append(1 if value != 0.0 else 0)
    if real_vr:
        fmu.setReal(real_vr, real)
        if interpolate:
            for a in range(0, len(real_vr), 64):
                vrs = real_vr[a : a + 64]
                fmu.setRealInputDerivatives(vrs, [1] * len(vrs), der[a : a + 64])
    if int_vr:
        fmu.setInteger(int_vr, ints)
    if bool_vr:
        fmu.setBoolean(bool_vr, bools)


def run(
    ssp_path: str | os.PathLike | System,
    overrides: Mapping[tuple[str, str], object] | Iterable[tuple[str, str, object]] | None = None,
    start: float = 0.0,
    stop: float = 1.0,
    step: float = 1e-3,
    input_derivatives: bool = True,
) -> tuple[list[str], np.ndarray]:
    """Co-simulates the SSP system like ``crashsim`` does.

    ``ssp_path``: the ``.ssp`` file (or a :class:`System` from :func:`load_system`, reused).
    ``overrides``: ``{(component, name): value}`` (or ``[(component, name, value), ...]``),
    set after the SSD's bindings, typed by the FMU variable (Integer / Real / Boolean).

    Returns ``(columns, rows)``: ``columns`` is ``["time", "component.output", ...]`` (the Rust
    CSV header) and ``rows`` a float64 array with one row per communication point.
    """
    h = float(step)
    if not (h > 0.0 and math.isfinite(h)):
        raise ValueError(f"communication step = {h} must be > 0")
    start, stop = float(start), float(stop)
    if not (math.isfinite(start) and math.isfinite(stop) and stop >= start):
        raise ValueError(f"stop time {stop} must be finite and >= start time {start}")
    n_steps = max(math.ceil((stop - start) / h - 1e-9), 0)
    stop_time = start + float(n_steps) * h

    own = not isinstance(ssp_path, System)
    system = load_system(ssp_path) if own else ssp_path
    if overrides is None:
        ov: list[tuple[str, str, object]] = []
    elif isinstance(overrides, Mapping):
        ov = [(c, n, v) for (c, n), v in overrides.items()]
    else:
        ov = [tuple(x) for x in overrides]
    comps = system.components
    plan = _Plan(system)
    insts: list[FMU2Slave] = []
    try:
        for c in comps:
            fmu = FMU2Slave(
                guid=c.guid,
                unzipDirectory=str(c.unzip_dir),
                modelIdentifier=c.model_identifier,
                instanceName=c.name,
            )
            fmu.instantiate(visible=False, loggingOn=False)
            insts.append(fmu)
            fmu.setupExperiment(tolerance=None, startTime=start, stopTime=stop_time)
            for name, _ty, value in c.parameters:
                _set_value(fmu, c.variables[name], value)
        for comp, name, value in ov:
            i = system.component(comp)
            var = comps[i].variables.get(name)
            if var is None:
                raise KeyError(f"component {comp} has no variable {name}")
            if var.causality not in ("parameter", "input"):
                raise ValueError(f"component {comp}: {name} has causality {var.causality}")
            _set_value(insts[i], var, _typed(var.type, value, f"{comp}.{name}"))
        for fmu in insts:
            fmu.enterInitializationMode()

        total = sum(plan.widths)
        curr = [0.0] * total
        for _ in range(2):
            for i, fmu in enumerate(insts):
                _set_inputs(fmu, plan.links[i], comps[i].can_interpolate_inputs,
                            curr, curr, None, input_derivatives, h)
                _read_outputs(fmu, plan.out_vrs[i], curr)
        for fmu in insts:
            fmu.exitInitializationMode()
        for i, fmu in enumerate(insts):
            _read_outputs(fmu, plan.out_vrs[i], curr)

        rows = np.empty((n_steps + 1, total + 1))
        rows[0, 0] = start
        rows[0, 1:] = curr
        n = len(insts)
        for k in range(n_steps):
            t = start + float(k) * h
            prev = list(curr)
            stepped = [False] * n
            for i, fmu in enumerate(insts):
                _set_inputs(fmu, plan.links[i], comps[i].can_interpolate_inputs,
                            prev, curr, stepped, input_derivatives, h)
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                _read_outputs(fmu, plan.out_vrs[i], curr)
                stepped[i] = True
            rows[k + 1, 0] = start + float(k + 1) * h
            rows[k + 1, 1:] = curr
        for fmu in insts:
            fmu.terminate()
    finally:
        for fmu in insts:
            try:
                fmu.freeInstance()
            except Exception:  # noqa: BLE001 - freeing must not hide the real error
                pass
        if own:
            system.close()
    return ["time"] + system.columns(), rows


# --- Reading the Rust master's results ----------------------------------------------------


def resolved_overrides(results_dir: str | os.PathLike, scenario_id: str) -> dict:
    """The resolved parameters of a scenario from the Rust ``results_dir/<id>.ssv``:
    ``{("controller", "case"): int, ("vehicle", "v0"): float, ("vehicle", "barrier_distance"):
    float}`` (keys are ``component.name`` split at the first dot)."""
    path = Path(results_dir) / f"{scenario_id}.ssv"
    root = ET.parse(path).getroot()
    out: dict[tuple[str, str], object] = {}
    for p in root.iter(f"{{{_SSV_NS}}}Parameter"):
        full = p.get("name")
        comp, _, name = full.partition(".")
        typed = next(iter(p), None)
        if typed is None or not name:
            raise ValueError(f"{path}: bad parameter {full!r}")
        ty = typed.tag.split("}", 1)[-1]
        out[(comp, name)] = _typed(ty, typed.get("value"), f"{path}: {full}")
    return out


def results_settings(results_dir: str | os.PathLike, scenario_id: str) -> dict:
    """Start, stop and step of a scenario's Rust run: the step from ``summary.json``
    (``communication_step_s``), start and stop from the first and last rows of ``<id>.csv``.
    Also gives the summary entry (``summary``) and the resolved overrides (``overrides``)."""
    results_dir = Path(results_dir)
    summary = json.loads((results_dir / "summary.json").read_text())[scenario_id]
    csv = results_dir / f"{scenario_id}.csv"
    with open(csv, "rb") as f:
        f.readline()  # header
        first = f.readline()
        f.seek(0, os.SEEK_END)
        size = f.tell()
        f.seek(max(0, size - 65536))
        last = f.read().rstrip(b"\n").rsplit(b"\n", 1)[-1]
    return {
        "start": float(first.split(b",", 1)[0]),
        "stop": float(last.split(b",", 1)[0]),
        "step": float(summary["communication_step_s"]),
        "summary": summary,
        "overrides": resolved_overrides(results_dir, scenario_id),
    }


def read_rust_csv(path: str | os.PathLike) -> tuple[list[str], np.ndarray]:
    """A Rust results CSV as ``(columns, rows)`` (the shape :func:`run` returns). Numbers are
    parsed with Python's ``float`` (correctly rounded), so shortest round-trip text comes back
    as the exact double the Rust master wrote."""
    with open(path) as f:
        columns = f.readline().rstrip("\n").split(",")
        rows = [[float(x) for x in line.split(",")] for line in f if line.strip()]
    return columns, np.array(rows, dtype=np.float64).reshape(len(rows), len(columns))
