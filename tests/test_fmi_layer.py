"""The shared FMI 2.0 Co-Simulation layer (fmi2cs) as FMPy sees it, for each FMU of conftest.FMU_IDS.

Only what FMPy alone can show is here: that ``fmpy validate`` finds no problem, that FMPy binds
exactly the functions the packaged binary exports, that FMPy's own calling sequence (its
``FMU2Slave`` methods, its callbacks with the variadic logger) and ``simulate_fmu`` run each FMU.
Every hostile-caller and conformance case of the layer (refused calls, their messages, the state
machine, FMU states, panics) is tested once, in Rust, over the C ABI: conformance/tests/*.rs.
"""

from __future__ import annotations

import inspect
import math
import subprocess

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from fmi_helpers import ROOT, bits, extracted


def test_fmpy_validate_reports_no_problems(any_fmu):
    problems = validate_fmu(str(any_fmu))
    assert problems == [], "\n".join(problems)
    r = subprocess.run([str(ROOT / ".venv/bin/fmpy"), "validate", str(any_fmu)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "No problems found" in r.stdout, r.stdout + r.stderr


def test_fmpy_binds_exactly_the_functions_the_packaged_binary_exports(any_fmu):
    """The fmi2* functions FMPy's FMU2Slave binds are the ones binaries/linux64/<id>.so in the FMU
    defines and exports (``nm -D``); conformance/tests/compliance.rs checks that the same binary
    exports exactly conformance's list of the 34 functions of the standard."""
    bound = sorted(n for n, _ in inspect.getmembers(FMU2Slave) if n.startswith("fmi2"))
    assert len(bound) == 34, bound
    ex = extracted(any_fmu)
    so = ex.library
    assert so.name == f"{ex.model_identifier}.so" and so.is_file(), f"{so} missing from the FMU"
    r = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    exported = sorted(f[2] for f in (line.split() for line in r.stdout.splitlines())
                      if len(f) == 3 and f[1] in "TtWi" and f[2].startswith("fmi2"))
    assert exported == bound, f"{so.name}: exported {exported}, FMPy binds {bound}"


def test_fmpy_own_calling_sequence(any_fmu):
    """FMPy's FMU2Slave methods, which raise on any status but fmi2OK, with FMPy's own callbacks
    (its variadic logger): instantiate, the platform strings, initialization, steps, an FMU state
    got, serialized, deserialized and set again (the outputs then repeat bit for bit), terminate."""
    ex = extracted(any_fmu)
    md = ex.md
    h = float(md.defaultExperiment.stepSize)
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=ex.unzipdir, modelIdentifier=ex.model_identifier,
                    instanceName="fmpy")
    fmu.instantiate(loggingOn=True)
    try:
        assert fmu.getTypesPlatform() == "default"
        assert fmu.getVersion() == "2.0"
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t = 0.0
        for _ in range(10):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        state = fmu.getFMUstate()
        data = fmu.serializeFMUstate(state)
        fmu.freeFMUstate(state)
        first = []
        for _ in range(10):
            fmu.doStep(currentCommunicationPoint=t + len(first) * h, communicationStepSize=h)
            first.append([bits(x) for x in fmu.getReal(outputs)])
        restored = fmu.deSerializeFMUstate(data)
        fmu.setFMUstate(restored)
        fmu.freeFMUstate(restored)
        again = []
        for _ in range(10):
            fmu.doStep(currentCommunicationPoint=t + len(again) * h, communicationStepSize=h)
            again.append([bits(x) for x in fmu.getReal(outputs)])
        assert again == first
        fmu.terminate()
    finally:
        fmu.freeInstance()
        fmu.freeLibrary()


def test_simulate_fmu_runs_the_default_experiment(any_fmu):
    """fmpy.simulate_fmu with the DefaultExperiment and the start values, recording every step:
    every step OK, the result ends at stopTime and every output stays finite."""
    md = extracted(any_fmu).md
    de = md.defaultExperiment
    result = simulate_fmu(str(any_fmu), fmi_type="CoSimulation", output_interval=float(de.stepSize))
    assert math.isclose(result["time"][-1], float(de.stopTime)), result["time"][-1]
    assert len(result) == round((float(de.stopTime) - float(de.startTime)) / float(de.stepSize)) + 1
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    assert outputs
    for name in outputs:
        assert np.all(np.isfinite(result[name])), name
