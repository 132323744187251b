"""Runs the study's FMUs in FMI masters this project did not write, and compares them to crashsim.

    .venv/bin/python tools/other_masters.py [--results DIR] [--markdown FILE] [--json FILE]

For the validation run and case 5 it runs

* ``crashsim`` (the reference: ``crashsim study --only validation,case5``, or the results in
  ``--results DIR``),
* FMPy's SSP master ``fmpy.ssp.simulation.simulate_ssp`` on ``dist/crash.ssp`` with the
  scenario's resolved parameter set ``<id>.ssv``, at communication steps 1e-3 and 1e-4 s,
* FMPy's container FMU (``fmpy.container_fmu``) of the three FMUs, at 1e-3 and 1e-4 s,
* ``dist/crash.fmu`` (the whole system as one FMU) through FMPy's ``simulate_fmu`` and, when
  tests/test_crash_fmu.py has installed it, rust-fmi's ``fmi-sim``,

and prints, per master, the peaks after the impact that the study's summary reports for the
occupant (and the vehicle's crush and pitch), their relative difference to crashsim's, and the
wall-clock time of the run.

FMPy 0.3.32's container needs two corrections, made by :func:`build_container` after
``create_container_fmu``: its runtime serves container variable ``i`` (0-based, in
``container.json``) at value reference ``i + 1`` although the generated modelDescription numbers
them from 0; and it accepts connection types ``Float64``/``Int32`` only while the configuration
copies the FMI 2 names (``Real``) of the connectors.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
CRASHSIM = ROOT / "target" / "release" / "crashsim"

#: The scenarios compared: (id, precrash_time, after_impact) as in `crashsim scenarios`.
SCENARIOS = {"validation": (0.0, 0.4), "case5": (1.5, 0.4)}

#: (summary key, component, output, scale): the peaks compared (as the study's summary).
DEG = 180.0 / math.pi
PEAKS = [
    ("max_crush_m", "vehicle", "crush", 1.0),
    ("max_pitch_deg", "vehicle", "theta", DEG),
    ("max_lower_body_displacement_m", "occupant", "lower_body_displacement", 1.0),
    ("max_theta2_deg", "occupant", "theta2", DEG),
    ("max_theta3_deg", "occupant", "theta3", DEG),
    ("max_head_displacement_m", "occupant", "head_displacement", 1.0),
]

#: The SSD component that each FMU of dist/ is.
COMPONENT_FMU = {"controller": "abs", "vehicle": "vehicle", "occupant": "occupant"}


def peaks(time_after_impact: np.ndarray, columns: dict[str, np.ndarray]) -> dict[str, float]:
    """The largest value of each of :data:`PEAKS` whose column is in ``columns``, at
    ``time_after_impact >= 0``."""
    after = time_after_impact >= -1e-12
    out = {}
    for key, comp, name, scale in PEAKS:
        if f"{comp}.{name}" not in columns:
            continue
        out[key] = float(np.max(scale * columns[f"{comp}.{name}"][after]))
    return out


def read_ssv(path: Path) -> dict[str, float | int | bool]:
    """The parameters of an SSP parameter set (``component.name`` -> value)."""
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    values: dict[str, float | int | bool] = {}
    for p in ElementTree.parse(path).getroot().iterfind(".//ssv:Parameter", ns):
        (v,) = list(p)
        tag = v.tag.split("}")[1]
        raw = v.get("value")
        values[p.get("name")] = (
            float(raw) if tag == "Real" else int(raw) if tag == "Integer" else raw == "true"
        )
    return values


def crashsim_results(out: Path) -> Path:
    """``crashsim study --only validation,case5 --out OUT`` (the reference runs)."""
    subprocess.run(
        [str(CRASHSIM), "study", "--ssp", str(DIST / "crash.ssp"), "--only",
         ",".join(SCENARIOS), "--out", str(out)],
        check=True, stdout=subprocess.DEVNULL,
    )
    return out


def crashsim_peaks(results: Path, sid: str) -> dict[str, float]:
    summary = json.loads((results / "summary.json").read_text())[sid]
    return {key: summary[key]["value"] for key, *_ in PEAKS}


def run_simulate_ssp(results: Path, sid: str, step: float,
                     sample_interval: float | None = None) -> tuple[dict[str, float], float]:
    """FMPy's SSP master on dist/crash.ssp with ``<id>.ssv``; (peaks, seconds). With
    ``sample_interval`` the peaks are taken at its multiples only (as crashsim samples them)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv as fmpy_read_ssv

    precrash, after = SCENARIOS[sid]
    t0 = time.perf_counter()
    r = simulate_ssp(
        str(DIST / "crash.ssp"),
        stop_time=precrash + after,
        step_size=step,
        parameter_set=fmpy_read_ssv(str(results / f"{sid}.ssv")),
    )
    dt = time.perf_counter() - t0
    # simulate_ssp labels a row with the start of the step whose outputs it holds.
    t_end = r["time"] + step
    if sample_interval is not None:
        k = np.round(t_end / sample_interval)
        r = r[np.abs(t_end - k * sample_interval) < 1e-3 * step]
        t_end = r["time"] + step
    return peaks(t_end - precrash, {n: r[n] for n in r.dtype.names}), dt


def build_container(out: Path, step: float) -> Path:
    """An FMPy container FMU of the three FMUs of dist/crash.ssp, at fixed step ``step``, with
    every output of every component as ``component.name`` and the parameters the study sets."""
    import attrs
    from fmpy import read_model_description
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component, Configuration, Connection
    from fmpy.model_description import (CoSimulation, DefaultExperiment, ModelDescription,
                                         ModelVariable, Unknown)
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(DIST / "crash.ssp"))
    components, variables = {}, {}
    for el in ssd.system.elements:
        fmu = DIST / f"{COMPONENT_FMU[el.name]}.fmu"
        md = read_model_description(str(fmu))
        variables[el.name] = {v.name: v for v in md.modelVariables}
        components[el.name] = Component(name=el.name, filename=fmu, modelDescription=md)
    fmi3_type = {"Real": "Float64", "Integer": "Int32"}
    connections = [
        Connection(
            components[c.startElement],
            [attrs.evolve(variables[c.startElement][c.startConnector],
                          type=fmi3_type.get(variables[c.startElement][c.startConnector].type,
                                             variables[c.startElement][c.startConnector].type))],
            components[c.endElement],
            [variables[c.endElement][c.endConnector]],
        )
        for c in ssd.system.connections
    ]
    own, mappings = [], {}
    for comp, table in variables.items():
        for v in table.values():
            if v.causality == "output" and v.type == "Real":
                cv = ModelVariable(type="Real", causality="output", variability="continuous",
                                   initial="calculated", name=f"{comp}.{v.name}")
            elif v.causality == "parameter":
                cv = ModelVariable(type=v.type, causality="parameter", variability=v.variability,
                                   start=v.start, name=f"{comp}.{v.name}")
            else:
                continue
            own.append(cv)
            mappings[cv] = [(components[comp], v)]
    md = ModelDescription(
        fmiVersion="2.0", modelName="crash_container", instantiationToken="",
        description="FMPy container of the crash study's controller, vehicle and occupant",
        defaultExperiment=DefaultExperiment(stopTime="1.9", stepSize=str(step)),
        coSimulation=CoSimulation(fixedInternalStepSize=step,
                                  canHandleVariableCommunicationStepSize=True),
        modelVariables=own,
    )
    for cv in own:
        if cv.causality == "output":
            md.outputs.append(Unknown(variable=cv))
            md.initialUnknowns.append(Unknown(variable=cv))
    cfg = Configuration(parallelDoStep=False, modelDescription=md,
                        components=list(components.values()), connections=connections,
                        variableMappings=mappings)
    with tempfile.TemporaryDirectory() as build:
        create_container_fmu(cfg, Path(build), out)
    # The runtime serves container variable i at value reference i + 1.
    tmp = out.with_suffix(".tmp")
    with zipfile.ZipFile(out) as zi, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zo:
        for item in zi.infolist():
            data = zi.read(item.filename)
            if item.filename == "modelDescription.xml":
                root = ElementTree.fromstring(data)
                for i, v in enumerate(root.find("ModelVariables"), start=1):
                    v.set("valueReference", str(i))
                data = ElementTree.tostring(root, encoding="utf-8", xml_declaration=True)
            zo.writestr(item, data)
    tmp.replace(out)
    return out


def run_fmu(fmu: Path, results: Path, sid: str, step: float,
            start: dict | None = None) -> tuple[dict[str, float], float]:
    """``simulate_fmu`` of a whole-system FMU (container or crash.fmu) with ``start`` (default:
    ``<id>.ssv``) as start values; (peaks, seconds)."""
    from fmpy import simulate_fmu

    precrash, after = SCENARIOS[sid]
    if start is None:
        start = read_ssv(results / f"{sid}.ssv")
    t0 = time.perf_counter()
    r = simulate_fmu(str(fmu), start_values=start, stop_time=precrash + after,
                     output_interval=step)
    dt = time.perf_counter() - t0
    return peaks(r["time"] - precrash, {n: r[n] for n in r.dtype.names}), dt


#: rust-fmi's fmi-sim, as tests/test_crash_fmu.py installs it (`cargo install fmi-sim --locked
#: --root target/tools`).
FMI_SIM = ROOT / "target" / "tools" / "bin" / "fmi-sim"


def run_fmi_sim(fmu: Path, results: Path, sid: str, step: float,
                work: Path) -> tuple[dict[str, float], float]:
    """``fmi-sim --model FMU co-simulation`` with ``<id>.ssv`` as ``--init-values``; (peaks,
    seconds)."""
    import csv

    precrash, after = SCENARIOS[sid]
    out = work / f"fmi-sim-{sid}.csv"
    cmd = [str(FMI_SIM), "--model", str(fmu), "-o", str(out), "co-simulation"]
    for name, value in read_ssv(results / f"{sid}.ssv").items():
        cmd += ["--init-values", f"{name}={value}"]
    cmd += ["--step", repr(step), "-f", repr(precrash + after), "-n", "0"]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    dt = time.perf_counter() - t0
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    names = [n.strip('"') for n in rows[0]]
    num = {"true": 1.0, "false": 0.0}
    cols = {n: np.array([num.get(r[i], None) if r[i] in num else float(r[i]) for r in rows[1:]])
            for i, n in enumerate(names)}
    return peaks(cols["time"] - precrash, cols), dt


def crashsim_seconds(sid: str, work: Path) -> float:
    """Wall-clock time of ``crashsim study --only ID --no-criteria --jobs 1`` (the run the other
    masters make: the 1 ms outputs, with crashsim's initial-speed search)."""
    out = work / f"timed-{sid}"
    t0 = time.perf_counter()
    subprocess.run(
        [str(CRASHSIM), "study", "--ssp", str(DIST / "crash.ssp"), "--only", sid,
         "--no-criteria", "--jobs", "1", "--out", str(out)],
        check=True, stdout=subprocess.DEVNULL,
    )
    return time.perf_counter() - t0


#: crash.fmu's own initial-speed search for case 5, as the study runs it (55 km/h exactly: a
#: rounded 15.2778 m/s resolves another v0 of the band the ABS relay makes, see README).
CASE5_SEARCH = {"controller.case": 5, "search_initial_speed": True, "impact_speed": 55 / 3.6,
                "precrash_time": 1.5}


def compare(results: Path, work: Path) -> list[dict]:
    """Every master on every scenario: rows of {master, step, scenario, peaks, rel, seconds}."""
    rows = []
    ref = {sid: crashsim_peaks(results, sid) for sid in SCENARIOS}

    def add(master: str, step: float, sid: str, p: dict[str, float], dt: float | None):
        rel = {k: (p[k] - ref[sid][k]) / ref[sid][k] for k in p}
        rows.append(dict(master=master, step=step, scenario=sid, peaks=p, rel=rel, seconds=dt))

    containers = {step: build_container(work / f"container_{step:g}.fmu", step)
                  for step in (1e-3, 1e-4)}
    crash_fmu = DIST / "crash.fmu"
    for sid in SCENARIOS:
        add("crashsim", 1e-3, sid, ref[sid], crashsim_seconds(sid, work))
        if crash_fmu.is_file():
            add("crash.fmu in FMPy simulate_fmu", 1e-3, sid,
                *run_fmu(crash_fmu, results, sid, 1e-3))
            if sid == "case5":
                add("crash.fmu in FMPy simulate_fmu, its own search", 1e-3, sid,
                    *run_fmu(crash_fmu, results, sid, 1e-3, start=CASE5_SEARCH))
            if FMI_SIM.is_file():
                add("crash.fmu in fmi-sim", 1e-3, sid,
                    *run_fmi_sim(crash_fmu, results, sid, 1e-3, work))
        for step in (1e-3, 1e-4):
            add("FMPy container_fmu", step, sid, *run_fmu(containers[step], results, sid, step))
        for step in (1e-3, 1e-4):
            add("FMPy simulate_ssp", step, sid, *run_simulate_ssp(results, sid, step))
    return rows


def markdown(rows: list[dict]) -> str:
    short = {"max_crush_m": "crush (m)", "max_pitch_deg": "pitch (°)",
             "max_lower_body_displacement_m": "lower body (m)", "max_theta2_deg": "θ2 (°)",
             "max_theta3_deg": "θ3 (°)", "max_head_displacement_m": "head (m)"}
    head = ("| scenario | master | step (s) | " + " | ".join(short.values())
            + " | wall time (s) |")
    lines = [head, "|" + "---|" * (4 + len(short))]
    for r in rows:
        cells = []
        for k in short:
            v, d = r["peaks"][k], r["rel"][k]
            cells.append(f"{v:.4f}" if r["master"] == "crashsim" else f"{v:.4f} ({100 * d:+.2f} %)")
        secs = "" if r["seconds"] is None else f"{r['seconds']:.2f}"
        lines.append(f"| {r['scenario']} | {r['master']} | {r['step']:g} | "
                     + " | ".join(cells) + f" | {secs} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, help="a crashsim study output (default: run one)")
    ap.add_argument("--markdown", type=Path, help="write the table here too")
    ap.add_argument("--json", type=Path, help="write the rows as JSON here")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        results = args.results or crashsim_results(work / "results")
        rows = compare(results, work)
    md = markdown(rows)
    sys.stdout.write(md)
    if args.markdown:
        args.markdown.write_text(md)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
