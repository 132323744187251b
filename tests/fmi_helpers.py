"""Helpers for the model tests of the project's FMUs with FMPy and ctypes (test_abs_fmu.py...).

The hostile-caller and conformance cases of the shared FMI layer live in Rust (conformance/tests);
these helpers serve the model tests that drive an FMU through FMPy's bindings. Nothing here is
specific to one FMU: every helper takes the path of an FMU (``dist/<id>.fmu``) and reads its
modelDescription.

Main pieces:

* :func:`require_fmu` - fails (never skips) with a hint to run ``./build.sh`` when an FMU is missing.
* :func:`extracted` - extracts an FMU once per process and reads its model description.
* :func:`instantiated_slave` - an instantiated plain FMPy ``FMU2Slave`` of an extracted FMU and
  its value references by name, for the model tests that drive a whole run.
* :class:`LogCapture` - an ``fmi2CallbackFunctions`` struct whose logger records every message.
* :class:`Instance` - one FMU instance (an FMPy ``FMU2Slave`` plus a capturing logger) with
  status-returning calls (no exceptions), variable access by name and ``expect_refused`` to check
  a refused call's status and logged message in one go.
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import os
import shutil
import struct
import tempfile
from dataclasses import dataclass
from pathlib import Path

import fmpy
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CoSimulation,
    fmi2FMUstate,
    fmi2ValueReference,
)

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "dist"

fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal = 0, 1, 2, 3, 4
STATUS_NAMES = {0: "fmi2OK", 1: "fmi2Warning", 2: "fmi2Discard", 3: "fmi2Error", 4: "fmi2Fatal"}

def fmi3_functions() -> set[str]:
    """Every function of the standard's fmi3Functions.h (the copy FMPy ships): what each library
    of the project exports beside its 34 fmi2* functions."""
    import re

    header = Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h"
    names = set(re.findall(r"^FMI3_Export fmi3\w+TYPE\s+(fmi3\w+);", header.read_text(), re.M))
    assert len(names) == 75, sorted(names)
    return names


def require_fmu(path) -> Path:
    """The FMU's path; fails the test (does not skip) when it has not been built."""
    import pytest

    path = Path(path)
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run ./build.sh in {ROOT} first", pytrace=False)
    return path


def bits(x: float) -> int:
    """The IEEE-754 bit pattern of a double, for bit-identical comparisons."""
    return struct.unpack("<Q", struct.pack("<d", x))[0]


# ---- extraction ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Extracted:
    fmu: Path
    unzipdir: str
    md: object  # fmpy.model_description.ModelDescription

    @property
    def model_identifier(self) -> str:
        return self.md.coSimulation.modelIdentifier

    @property
    def library(self) -> Path:
        return Path(self.unzipdir, "binaries", "linux64", self.model_identifier + ".so")

    @functools.cached_property
    def variables(self) -> dict:
        return {v.name: v for v in self.md.modelVariables}

    @functools.cached_property
    def by_vr(self) -> dict:
        return {v.valueReference: v for v in self.md.modelVariables}


_TMP_DIRS: list[str] = []


@atexit.register
def _cleanup_tmp_dirs():
    for d in _TMP_DIRS:
        shutil.rmtree(d, ignore_errors=True)


@functools.lru_cache(maxsize=None)
def _extract(path: str, mtime: float) -> Extracted:
    d = tempfile.mkdtemp(prefix="fmutest-")
    _TMP_DIRS.append(d)
    fmpy.extract(path, unzipdir=d)
    return Extracted(Path(path), d, fmpy.read_model_description(d))


def extracted(path) -> Extracted:
    """The FMU extracted into a temporary directory (once per process and FMU build)."""
    path = str(Path(path).resolve())
    return _extract(path, os.path.getmtime(path))


def instantiated_slave(unzipdir, instance_name: str):
    """``(fmu, vr)``: an instantiated FMPy ``FMU2Slave`` of the FMU extracted in ``unzipdir``
    (the caller frees it) and its value references by variable name."""
    md = fmpy.read_model_description(unzipdir)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance_name)
    fmu.instantiate()
    return fmu, vr


# ---- logging --------------------------------------------------------------------------------------


@dataclass
class LogRecord:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self):
        return f"[{self.instance}] {STATUS_NAMES.get(self.status, self.status)} {self.category}: {self.message}"


class LogCapture:
    """An fmi2CallbackFunctions struct whose logger appends every message to ``records``.

    The FMUs pass the message pre-formatted (with any '%' doubled for the printf-like logger), so the
    fixed five arguments are enough; '%%' is turned back into '%'.
    """

    def __init__(self):
        self.records: list[LogRecord] = []
        self.callbacks = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self._alloc = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._free = fmi2CallbackFreeMemoryTYPE(free)
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = self._alloc
        self.callbacks.freeMemory = self._free

    def _log(self, env, instance, status, category, message):
        dec = lambda b: b.decode("utf-8", "replace") if b is not None else ""  # noqa: E731
        self.records.append(LogRecord(dec(instance), status, dec(category), dec(message).replace("%%", "%")))

    def clear(self):
        self.records.clear()

    def text(self) -> str:
        return "\n".join(str(r) for r in self.records) or "(nothing logged)"

    def find(self, *fragments, status=None, category=None) -> LogRecord | None:
        """The first record whose message contains every fragment (and has the status/category)."""
        for r in self.records:
            if status is not None and r.status != status:
                continue
            if category is not None and r.category != category:
                continue
            if all(f in r.message for f in fragments):
                return r
        return None


# ---- an instance ----------------------------------------------------------------------------------


class Instance:
    """One instance of an FMU, created through FMPy's FMU2Slave with a capturing logger.

    Every ``fmi2*`` call here returns the status instead of raising; the convenience methods that
    are expected to succeed (``init``, ``step_ok``, ``get``...) assert fmi2OK and show the log if not.
    """

    def __init__(self, fmu_path, name: str = "instance"):
        self.ex = extracted(fmu_path)
        self.name = name
        self.log = LogCapture()
        self.slave = FMU2Slave(
            guid=self.ex.md.guid,
            unzipDirectory=self.ex.unzipdir,
            modelIdentifier=self.ex.model_identifier,
            instanceName=name,
        )
        self.c = None
        self.time = self.ex.md.defaultExperiment.startTime if self.ex.md.defaultExperiment else 0.0
        self.time = float(self.time or 0.0)
        self._freed = False
        self.instantiate()

    # -- raw access --
    def fn(self, name):
        """The ctypes function with FMPy's argtypes/restype (no status check)."""
        return self.slave._functions[name]

    def raw(self, name, *args) -> int:
        """Calls ``name(component, *args)`` and returns the status."""
        return self.fn(name)(self.c, *args)

    def instantiate(self):
        """fmi2Instantiate through ctypes with this instance's name, the GUID and the capturing
        logger; asserts a non-NULL component."""
        res = Path(self.ex.unzipdir, "resources").as_uri().encode()
        self.c = self.fn("fmi2Instantiate")(
            self.name.encode(), fmi2CoSimulation, self.ex.md.guid.encode(), res,
            ctypes.byref(self.log.callbacks), 0, 0)
        assert self.c, f"fmi2Instantiate returned NULL; log:\n{self.log.text()}"
        self.slave.component = self.c
        self.slave.callbacks = self.log.callbacks
        return self.c

    def free(self):
        if not self._freed:
            self._freed = True
            if self.c:
                self.fn("fmi2FreeInstance")(self.c)
            self.slave.freeLibrary()

    # -- variables --
    def var(self, name_or_vr):
        if isinstance(name_or_vr, int):
            return self.ex.by_vr[name_or_vr]
        return self.ex.variables[name_or_vr]

    def vr(self, name_or_vr) -> int:
        return self.var(name_or_vr).valueReference

    _CTYPES = {"Real": ctypes.c_double, "Integer": ctypes.c_int, "Boolean": ctypes.c_int}

    def set_as(self, ty: str, refs, values) -> int:
        """fmi2Set<ty> on value references or names; returns the status."""
        refs = [r if isinstance(r, int) else self.vr(r) for r in refs]
        vr = (fmi2ValueReference * len(refs))(*refs)
        val = (self._CTYPES[ty] * len(refs))(*values)
        return self.raw(f"fmi2Set{ty}", vr, len(refs), val)

    def get_as(self, ty: str, refs):
        """fmi2Get<ty>; returns (status, list of values)."""
        refs = [r if isinstance(r, int) else self.vr(r) for r in refs]
        vr = (fmi2ValueReference * len(refs))(*refs)
        val = (self._CTYPES[ty] * len(refs))()
        st = self.raw(f"fmi2Get{ty}", vr, len(refs), val)
        return st, list(val)

    def set(self, **values) -> None:
        """Sets variables by name with the type from the model description; asserts fmi2OK."""
        for name, value in values.items():
            ty = self.var(name).type
            st = self.set_as(ty, [name], [value])
            assert st == fmi2OK, f"fmi2Set{ty}({name}={value}) returned {st}; log:\n{self.log.text()}"

    def get(self, *names):
        """Values by name (a scalar for one name); asserts fmi2OK. Booleans come back as bool."""
        out = []
        for name in names:
            ty = self.var(name).type
            st, vals = self.get_as(ty, [name])
            assert st == fmi2OK, f"fmi2Get{ty}({name}) returned {st}; log:\n{self.log.text()}"
            out.append(bool(vals[0]) if ty == "Boolean" else vals[0])
        return out[0] if len(out) == 1 else out

    # -- life cycle --
    def setup(self, start=0.0, stop=None, tolerance=None) -> int:
        st = self.raw("fmi2SetupExperiment", int(tolerance is not None), tolerance or 0.0, start,
                      int(stop is not None), stop if stop is not None else 0.0)
        if st == fmi2OK:
            self.time = start
        return st

    def enter_init(self) -> int:
        return self.raw("fmi2EnterInitializationMode")

    def exit_init(self) -> int:
        return self.raw("fmi2ExitInitializationMode")

    def init(self, start=0.0, stop=None, **values):
        """setup + enter + set values + exit, asserting fmi2OK at each call."""
        for call, st in (("fmi2SetupExperiment", lambda: self.setup(start, stop)),
                         ("fmi2EnterInitializationMode", self.enter_init)):
            s = st()
            assert s == fmi2OK, f"{call} returned {s}; log:\n{self.log.text()}"
        self.set(**values)
        s = self.exit_init()
        assert s == fmi2OK, f"fmi2ExitInitializationMode returned {s}; log:\n{self.log.text()}"
        return self

    def do_step(self, t, h, no_prior=1) -> int:
        st = self.raw("fmi2DoStep", t, h, no_prior)
        if st in (fmi2OK, fmi2Warning):
            self.time = t + h
        return st

    def step(self, h) -> int:
        return self.do_step(self.time, h)

    def step_ok(self, h):
        t = self.time
        st = self.step(h)
        assert st == fmi2OK, f"fmi2DoStep({t}, {h}) returned {st}; log:\n{self.log.text()}"

    # -- expectations --
    def expect_refused(self, status, *fragments, expected=fmi2Error, category="logStatusError"):
        """Asserts the call's status and that one logged message (of that status and category, for
        this instance) contains every fragment; returns the record. Clears the log first-seen."""
        assert status == expected, (
            f"expected {STATUS_NAMES[expected]} ({expected}), got {STATUS_NAMES.get(status, status)}; "
            f"log:\n{self.log.text()}")
        rec = self.log.find(*fragments, status=expected, category=category)
        assert rec is not None, f"no {category} message containing {fragments!r}; log:\n{self.log.text()}"
        assert rec.instance == self.name, f"message logged for instance {rec.instance!r}, not {self.name!r}"
        self.log.clear()
        return rec

    # -- FMU state --
    def get_state(self):
        state = fmi2FMUstate()
        st = self.raw("fmi2GetFMUstate", ctypes.byref(state))
        assert st == fmi2OK, self.log.text()
        return state

    def set_state(self, state) -> int:
        return self.raw("fmi2SetFMUstate", state)

    def free_state(self, state) -> int:
        return self.raw("fmi2FreeFMUstate", ctypes.byref(state))

    def serialize(self, state) -> bytes:
        size = ctypes.c_size_t()
        st = self.raw("fmi2SerializedFMUstateSize", state, ctypes.byref(size))
        assert st == fmi2OK, self.log.text()
        buf = ctypes.create_string_buffer(size.value)
        st = self.raw("fmi2SerializeFMUstate", state, buf, size)
        assert st == fmi2OK, self.log.text()
        return buf.raw

    def deserialize(self, data: bytes):
        """Returns (status, state)."""
        state = fmi2FMUstate()
        buf = ctypes.create_string_buffer(data, len(data))
        st = self.raw("fmi2DeSerializeFMUstate", buf, len(data), ctypes.byref(state))
        return st, state
