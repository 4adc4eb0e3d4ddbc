"""A bare ctypes host for the FMI 3.0 functions of one FMU's shared library (dist/fmi3/): the
functions these tests call, with their C signatures, a logger that records every message per
instance, and the FMU's FMI 3.0 model description read with ElementTree. Nothing of fmpy is
used, so every argument reaches the library exactly as written.

The FMI 3.0 logger is not variadic: ``logMessage(instanceEnvironment, status, category,
message)``, so a ctypes callback receives the message as it is.
"""

from __future__ import annotations

import ctypes as C
import itertools
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tests.conformance.ffi import Ptr, Size, St, _float, bind, c_array, extract

OK, WARNING, DISCARD, ERROR, FATAL = range(5)

Inst = C.c_void_p
Bool = C.c_bool

PROTOTYPES: dict[str, tuple[object, list[object]]] = {
    "fmi3GetVersion": (C.c_char_p, []),
    "fmi3InstantiateCoSimulation": (Inst, [C.c_char_p, C.c_char_p, C.c_char_p, Bool, Bool,
                                           Bool, Bool, Ptr, Size, Ptr, Ptr, Ptr]),
    "fmi3FreeInstance": (None, [Inst]),
    "fmi3EnterInitializationMode": (St, [Inst, Bool, C.c_double, C.c_double, Bool,
                                         C.c_double]),
    "fmi3ExitInitializationMode": (St, [Inst]),
    "fmi3EnterEventMode": (St, [Inst]),
    "fmi3Terminate": (St, [Inst]),
    "fmi3Reset": (St, [Inst]),
    "fmi3GetFloat64": (St, [Inst, Ptr, Size, Ptr, Size]),
    "fmi3SetFloat64": (St, [Inst, Ptr, Size, Ptr, Size]),
    "fmi3GetInt32": (St, [Inst, Ptr, Size, Ptr, Size]),
    "fmi3GetBoolean": (St, [Inst, Ptr, Size, Ptr, Size]),
    "fmi3GetFMUState": (St, [Inst, Ptr]),
    "fmi3SetFMUState": (St, [Inst, Ptr]),
    "fmi3FreeFMUState": (St, [Inst, Ptr]),
    "fmi3SerializedFMUStateSize": (St, [Inst, Ptr, Ptr]),
    "fmi3SerializeFMUState": (St, [Inst, Ptr, Ptr, Size]),
    "fmi3DeserializeFMUState": (St, [Inst, Ptr, Size, Ptr]),
    "fmi3DoStep": (St, [Inst, C.c_double, C.c_double, Bool, Ptr, Ptr, Ptr, Ptr]),
}

LOGGER_TYPE = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p, C.c_char_p)

# instanceEnvironment -> [(status, message)]; the environment is a small integer, never
# dereferenced.
_LOGS: dict[int, list[tuple[int, str]]] = {}
_ENV_IDS = itertools.count(1)


def _record(env: int | None, status: int, _category: bytes | None,
            message: bytes | None) -> None:
    records = _LOGS.get(int(env or 0))
    if records is not None:
        records.append((int(status), (message or b"").decode("utf-8", "replace")))


LOGGER = LOGGER_TYPE(_record)


@dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str  # Float64 | Int32 | Boolean | String
    causality: str
    variability: str
    start: str | None
    min: float | None
    max: float | None


@dataclass
class Fmu3:
    path: Path
    identifier: str
    token: str
    unzip_dir: Path
    step: float
    variables: list[Variable] = field(default_factory=list)

    @property
    def library_path(self) -> Path:
        return self.unzip_dir / "binaries" / "x86_64-linux" / f"{self.identifier}.so"

    @property
    def resource_path(self) -> str:
        return str(self.unzip_dir / "resources") + "/"

    def where(self, kind: str, causality: str) -> list[Variable]:
        return [v for v in self.variables if v.type == kind and v.causality == causality]


def unpack(fmu_path: Path) -> Fmu3:
    out = Path(tempfile.mkdtemp(prefix=f"fmu3-{fmu_path.stem}-"))
    root = extract(fmu_path, out)
    cs = root.find("CoSimulation")
    de = root.find("DefaultExperiment")
    mv = root.find("ModelVariables")
    if cs is None or de is None or mv is None:
        raise ValueError(f"{fmu_path}: not an FMI 3.0 co-simulation description")
    variables = [Variable(
        name=v.get("name", ""),
        vr=int(v.get("valueReference", "-1")),
        type=v.tag,
        causality=v.get("causality", "local"),
        variability=v.get("variability", "continuous" if v.tag == "Float64" else "discrete"),
        start=v.get("start"),
        min=_float(v.get("min")),
        max=_float(v.get("max")),
    ) for v in mv]
    return Fmu3(fmu_path, cs.get("modelIdentifier", ""), root.get("instantiationToken", ""),
                out, float(de.get("stepSize", "0.001")), variables)


class Library3:
    """The FMU's shared library with the FMI 3.0 functions above bound."""

    def __init__(self, fmu: Fmu3) -> None:
        self.fmu = fmu
        self.dll = C.CDLL(str(fmu.library_path))
        bind(self, self.dll, PROTOTYPES)

    def __getattr__(self, name: str) -> Callable[..., Any]:
        # Only reached for names that were not bound above (the bound ones are attributes).
        raise AttributeError(f"{name} is not bound by ffi3 (add it to PROTOTYPES)")


def f64s(values: list[float]) -> C.Array:
    return c_array(C.c_double, values)


def u32s(values: list[int]) -> C.Array:
    return c_array(C.c_uint32, values)


class Instance3:
    """One FMI 3.0 instance with its own log; ``c`` is None when instantiation failed."""

    def __init__(self, lib: Library3, token: str | None = None, name: bytes = b"inst3") -> None:
        self.lib = lib
        self.env = next(_ENV_IDS)
        _LOGS[self.env] = []
        tok = (lib.fmu.token if token is None else token).encode()
        self.c = lib.fmi3InstantiateCoSimulation(
            name, tok, lib.fmu.resource_path.encode(), False, False, False, False, None, 0,
            self.env, C.cast(LOGGER, C.c_void_p), None)

    def log(self) -> list[tuple[int, str]]:
        return list(_LOGS.get(self.env, []))

    def errors(self) -> list[str]:
        return [m for s, m in self.log() if s >= ERROR]

    def enter(self, stop: float = 1e6) -> int:
        return int(self.lib.fmi3EnterInitializationMode(self.c, False, 0.0, 0.0, True, stop))

    def exit(self) -> int:
        return int(self.lib.fmi3ExitInitializationMode(self.c))

    def set_f64(self, refs: list[int], values: list[float]) -> int:
        return int(self.lib.fmi3SetFloat64(self.c, u32s(refs), len(refs), f64s(values),
                                           len(values)))

    def get_f64(self, refs: list[int]) -> tuple[int, list[float]]:
        out = f64s([0.0] * len(refs))
        status = self.lib.fmi3GetFloat64(self.c, u32s(refs), len(refs), out, len(refs))
        return int(status), list(out)[: len(refs)]

    def do_step(self, t: float, h: float) -> tuple[int, float]:
        ev, term, early = C.c_bool(True), C.c_bool(True), C.c_bool(True)
        last = C.c_double(float("nan"))
        status = self.lib.fmi3DoStep(self.c, t, h, True, C.byref(ev), C.byref(term),
                                     C.byref(early), C.byref(last))
        if status in (OK, WARNING, DISCARD):
            # No event mode, no early return, the models never ask to stop.
            assert not (ev.value or term.value or early.value)
        return int(status), last.value

    def free(self) -> None:
        if self.c:
            self.lib.fmi3FreeInstance(self.c)
            self.c = None
        _LOGS.pop(self.env, None)
