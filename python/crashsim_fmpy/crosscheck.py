"""Reference results of the FMUs per the FMI cross-check rules, and the check a user runs in CI.

Beside each FMU ``<id>.fmu`` (in ``dist/`` and in the installed package) lie

- ``<id>_ref.opt``: ``StartTime``, ``StopTime``, ``StepSize`` (the communication step) and
  ``RelTol`` (the tolerance of the comparison);
- ``<id>_in.csv`` (FMUs with inputs): the input signals, ``"time"`` and one column per input;
- ``<id>_ref.csv``: ``"time"`` and every output of the FMU, as FMPy's ``simulate_fmu`` gives
  them for these inputs and options, each value in shortest round-trip text.

The inputs come from one co-simulation of the study's system (``crash.ssp``) with the
controller in case 2 (ABS) and the barrier ``barrier_distance`` = 10 m ahead, so the
controller's and the occupant's inputs go through braking and the crash; each FMU then runs
alone, with its default parameters (the cross-check rules set none), on its inputs. An input
the system does not feed (an FMU that is not part of it) holds its start value.

``crashsim-fmpy-crosscheck`` (``python -m crashsim_fmpy.crosscheck``) simulates every installed
FMU (or the ``.fmu`` files given) with FMPy and compares with the references beside it: the
time grids must be equal, and each output value ``s`` must satisfy
``|s - r| <= RelTol * (|r| + max|r_col|)`` against its reference ``r`` (``r_col``: its column).
Exit status 0 when every FMU matches, 1 when one does not (the report names the FMU, the
variable, the time and both values), 2 on bad input. ``... make`` writes the references
(build.sh does, into ``dist/``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: The options of every reference run.
OPTIONS = {"StartTime": 0.0, "StopTime": 1.5, "StepSize": 1e-3, "RelTol": 1e-5}

#: The coupled run whose signals are the FMUs' inputs.
COUPLED_OVERRIDES = [("controller", "case", 2), ("vehicle", "barrier_distance", 10.0)]


def write_opt(path: Path, options: dict) -> None:
    path.write_text("".join(f"{k}, {options[k]!r}\n" for k in ("StartTime", "StopTime", "StepSize", "RelTol")))


def read_opt(path: Path) -> dict:
    opts = {}
    for n, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip():
            continue
        key, sep, value = line.partition(",")
        if not sep:
            raise ValueError(f"{path}:{n}: expected 'Name, value', got {line!r}")
        try:
            opts[key.strip()] = float(value)
        except ValueError:
            raise ValueError(f"{path}:{n}: {key.strip()} = {value.strip()!r} is not a number") from None
    missing = [k for k in OPTIONS if k not in opts]
    if missing:
        raise ValueError(f"{path}: missing {', '.join(missing)}")
    if not (opts["StepSize"] > 0 and opts["StopTime"] > opts["StartTime"] and 0 <= opts["RelTol"] < 1):
        raise ValueError(f"{path}: StepSize must be > 0, StopTime > StartTime, 0 <= RelTol < 1 (got {opts})")
    return opts


def write_csv(path: Path, names: list[str], columns: list[np.ndarray]) -> None:
    """A cross-check CSV: quoted names, then one row per time, every value as ``repr``."""
    with open(path, "w", newline="\n") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in zip(*columns):
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """A cross-check CSV as (names, rows) with rows a float64 array."""
    with open(path) as f:
        names = [n.strip().strip('"') for n in f.readline().rstrip("\n").split(",")]
        rows = []
        for n, line in enumerate(f, 2):
            if not line.strip():
                continue
            cells = line.rstrip("\n").split(",")
            if len(cells) != len(names):
                raise ValueError(f"{path}:{n}: {len(cells)} values for {len(names)} columns")
            rows.append([float(x) for x in cells])
    if not names or names[0] != "time":
        raise ValueError(f"{path}: the first column must be \"time\" (got {names[:1]})")
    return names, np.array(rows, dtype=np.float64).reshape(len(rows), len(names))


def _model(fmu: Path):
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    ident = md.coSimulation.modelIdentifier
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    return ident, inputs, outputs


def simulate(fmu: Path, options: dict, input_csv: Path | None) -> tuple[list[str], np.ndarray]:
    """Runs the FMU with FMPy (``simulate_fmu``, co-simulation, communication step StepSize)
    with the inputs of ``input_csv``; (["time", outputs...], rows)."""
    from fmpy import simulate_fmu

    _, inputs, outputs = _model(fmu)
    signals = None
    if inputs:
        if input_csv is None or not Path(input_csv).is_file():
            raise ValueError(f"{fmu}: the FMU has inputs {inputs} but there is no input file {input_csv}")
        names, rows = read_csv(input_csv)
        missing = [n for n in inputs if n not in names]
        if missing:
            raise ValueError(f"{input_csv}: no column for the inputs {missing}")
        signals = np.array([tuple(r) for r in rows[:, [names.index(n) for n in ["time"] + inputs]]],
                           dtype=[(n, np.float64) for n in ["time"] + inputs])
    res = simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        start_time=options["StartTime"],
        stop_time=options["StopTime"],
        output_interval=options["StepSize"],
        input=signals,
        output=outputs,
        validate=False,
    )
    names = ["time"] + outputs
    return names, np.column_stack([np.asarray(res[n], dtype=np.float64) for n in names])


def compare(names: list[str], sim: np.ndarray, ref_names: list[str], ref: np.ndarray, rel_tol: float) -> list[str]:
    """The differences between a simulation and its reference (empty when they match)."""
    if names != ref_names:
        return [f"columns differ: simulated {names}, reference {ref_names}"]
    if sim.shape != ref.shape:
        return [f"{sim.shape[0]} simulated rows, {ref.shape[0]} in the reference"]
    if not np.array_equal(sim[:, 0], ref[:, 0]):
        i = int(np.argmax(sim[:, 0] != ref[:, 0]))
        return [f"time grids differ at row {i}: {sim[i, 0]!r} vs {ref[i, 0]!r}"]
    problems = []
    for j in range(1, len(names)):
        s, r = sim[:, j], ref[:, j]
        scale = float(np.max(np.abs(r))) if len(r) else 0.0
        both_nan = np.isnan(s) & np.isnan(r)
        bad = ~(both_nan | (np.abs(s - r) <= rel_tol * (np.abs(r) + scale)))
        if bad.any():
            i = int(np.argmax(bad))
            problems.append(
                f"{names[j]}: {int(bad.sum())} of {len(r)} values outside the tolerance; first at "
                f"t = {ref[i, 0]!r}: simulated {s[i]!r}, reference {r[i]!r}"
            )
    return problems


def reference_files(fmu: Path, folder: Path | None = None) -> dict:
    """The reference files of ``<id>.fmu``: ``ref``, ``opt``, ``in`` (None when the FMU has no
    inputs), in ``folder`` (default: beside the FMU)."""
    fmu = Path(fmu)
    ident, inputs, _ = _model(fmu)
    folder = Path(folder) if folder is not None else fmu.parent
    return {
        "id": ident,
        "ref": folder / f"{ident}_ref.csv",
        "opt": folder / f"{ident}_ref.opt",
        "in": folder / f"{ident}_in.csv" if inputs else None,
    }


def check(fmu: Path, folder: Path | None = None) -> list[str]:
    """Simulates ``fmu`` with its reference options and inputs; the differences (empty: match)."""
    files = reference_files(fmu, folder)
    for key in ("ref", "opt", "in"):
        if files[key] is not None and not files[key].is_file():
            raise FileNotFoundError(f"{fmu}: reference file {files[key]} is missing")
    opts = read_opt(files["opt"])
    names, sim = simulate(fmu, opts, files["in"])
    ref_names, ref = read_csv(files["ref"])
    return compare(names, sim, ref_names, ref, opts["RelTol"])


def make(ssp: Path, out: Path, fmus: list[Path]) -> None:
    """Writes the references of ``fmus`` into ``out``: the inputs from one co-simulation of
    ``ssp`` (COUPLED_OVERRIDES), then each FMU alone with FMPy."""
    from .master import load_system, run

    opts = OPTIONS
    system = load_system(ssp)
    try:
        cols, rows = run(system, COUPLED_OVERRIDES, start=opts["StartTime"], stop=opts["StopTime"],
                         step=opts["StepSize"], input_derivatives=True)
        # The input signals of each component, by the model identifier of its FMU.
        signals = {}
        for c in system.components:
            named = {}
            for src, pos, var in c.links:
                s = system.components[src]
                named[var.name] = rows[:, cols.index(f"{s.name}.{s.outputs[pos].name}")]
            signals[c.model_identifier] = named
    finally:
        system.close()
    out.mkdir(parents=True, exist_ok=True)
    for fmu in fmus:
        ident, inputs, _ = _model(Path(fmu))
        write_opt(out / f"{ident}_ref.opt", opts)
        in_csv = None
        if inputs:
            have = dict(signals.get(ident, {}))
            missing = [n for n in inputs if n not in have]
            if missing:
                # An FMU that is not in the system (or an input left open there): its start value.
                from fmpy import read_model_description

                md = read_model_description(str(fmu), validate=False)
                start = {v.name: float(v.start) if v.start is not None else 0.0 for v in md.modelVariables}
                for n in missing:
                    have[n] = np.full(rows.shape[0], start[n])
                print(f"{ident}: inputs not connected in {ssp}, held at their start values: {missing}")
            in_csv = out / f"{ident}_in.csv"
            write_csv(in_csv, ["time"] + inputs, [rows[:, 0]] + [have[n] for n in inputs])
        names, sim = simulate(Path(fmu), opts, in_csv)
        write_csv(out / f"{ident}_ref.csv", names, [sim[:, j] for j in range(sim.shape[1])])
        print(f"{ident}: {out / (ident + '_ref.csv')} ({sim.shape[0]} rows, {len(names) - 1} outputs)")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="crashsim-fmpy-crosscheck",
        description="Simulates FMUs with FMPy and compares them with their FMI cross-check "
                    "references (<id>_ref.csv, <id>_ref.opt, <id>_in.csv beside each FMU).",
    )
    sub = p.add_subparsers(dest="command")
    c = sub.add_parser("check", help="(the default) compare FMUs with their references")
    c.add_argument("fmus", nargs="*", type=Path, help="FMU files (default: every FMU installed with this package)")
    c.add_argument("--references", type=Path, default=None, help="folder of the references (default: beside each FMU)")
    m = sub.add_parser("make", help="write the references (build.sh)")
    m.add_argument("--ssp", type=Path, required=True)
    m.add_argument("--out", type=Path, required=True)
    m.add_argument("fmus", nargs="+", type=Path)
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in ("check", "make", "-h", "--help"):
        argv.insert(0, "check")
    args = p.parse_args(argv)
    try:
        if args.command == "make":
            make(args.ssp, args.out, args.fmus)
            return 0
        from . import data

        fmus = args.fmus or [data.fmu_path(i) for i in data.fmus()]
        if not fmus:
            raise ValueError("no FMU to check")
        failed = 0
        for fmu in fmus:
            problems = check(fmu, args.references)
            if problems:
                failed += 1
                print(f"FAIL {fmu}:")
                for line in problems:
                    print(f"  {line}")
            else:
                print(f"ok   {fmu}")
        print(f"{len(fmus) - failed} passed, {failed} failed")
        return 1 if failed else 0
    except (ValueError, OSError, KeyError) as e:
        print(f"crashsim-fmpy-crosscheck: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
