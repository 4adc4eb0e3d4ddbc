"""A bare ctypes host for one FMU's shared library: the 34 FMI 2.0 common and co-simulation
functions with their C signatures, a logger that records every message per instance, and the
FMU's model description read with ElementTree. Nothing of fmpy is used, so every argument
(NULL pointers, zero lengths, bogus handles) reaches the library exactly as written.

The logger is a non-variadic C callback with the five fixed parameters of
``fmi2CallbackLogger``. That is sound for these libraries: the export layer always passes the
message pre-formatted as the format string with ``%`` doubled and no variadic argument
(``fmu-core/src/instance.rs``, ``Logger::send``); on x86-64 and AArch64 the fixed arguments of
a variadic call are passed like those of a plain call (see ``fmu-core/tests/layer.rs``).
"""

from __future__ import annotations

import ctypes as C
import itertools
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")
CO_SIMULATION, MODEL_EXCHANGE = 1, 0
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

Comp = C.c_void_p
St = C.c_int
Ptr = C.c_void_p
Size = C.c_size_t

# name -> (restype, argtypes); arrays and out-pointers are plain void* so that any address or
# None (NULL) can be passed.
PROTOTYPES: dict[str, tuple[object, list[object]]] = {
    "fmi2GetTypesPlatform": (C.c_char_p, []),
    "fmi2GetVersion": (C.c_char_p, []),
    "fmi2SetDebugLogging": (St, [Comp, C.c_int, Size, Ptr]),
    "fmi2Instantiate": (Comp, [C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, Ptr, C.c_int,
                               C.c_int]),
    "fmi2FreeInstance": (None, [Comp]),
    "fmi2SetupExperiment": (St, [Comp, C.c_int, C.c_double, C.c_double, C.c_int, C.c_double]),
    "fmi2EnterInitializationMode": (St, [Comp]),
    "fmi2ExitInitializationMode": (St, [Comp]),
    "fmi2Terminate": (St, [Comp]),
    "fmi2Reset": (St, [Comp]),
    "fmi2GetReal": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2GetInteger": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2GetBoolean": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2GetString": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2SetReal": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2SetInteger": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2SetBoolean": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2SetString": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2GetFMUstate": (St, [Comp, Ptr]),
    "fmi2SetFMUstate": (St, [Comp, Ptr]),
    "fmi2FreeFMUstate": (St, [Comp, Ptr]),
    "fmi2SerializedFMUstateSize": (St, [Comp, Ptr, Ptr]),
    "fmi2SerializeFMUstate": (St, [Comp, Ptr, Ptr, Size]),
    "fmi2DeSerializeFMUstate": (St, [Comp, Ptr, Size, Ptr]),
    "fmi2GetDirectionalDerivative": (St, [Comp, Ptr, Size, Ptr, Size, Ptr, Ptr]),
    "fmi2SetRealInputDerivatives": (St, [Comp, Ptr, Size, Ptr, Ptr]),
    "fmi2GetRealOutputDerivatives": (St, [Comp, Ptr, Size, Ptr, Ptr]),
    "fmi2DoStep": (St, [Comp, C.c_double, C.c_double, C.c_int]),
    "fmi2CancelStep": (St, [Comp]),
    "fmi2GetStatus": (St, [Comp, C.c_int, Ptr]),
    "fmi2GetRealStatus": (St, [Comp, C.c_int, Ptr]),
    "fmi2GetIntegerStatus": (St, [Comp, C.c_int, Ptr]),
    "fmi2GetBooleanStatus": (St, [Comp, C.c_int, Ptr]),
    "fmi2GetStringStatus": (St, [Comp, C.c_int, Ptr]),
}
assert len(PROTOTYPES) == 34

LOGGER_TYPE = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)


class CallbackFunctions(C.Structure):
    _fields_ = [
        ("logger", LOGGER_TYPE),
        ("allocateMemory", C.c_void_p),
        ("freeMemory", C.c_void_p),
        ("stepFinished", C.c_void_p),
        ("componentEnvironment", C.c_void_p),
    ]


@dataclass(frozen=True)
class LogRecord:
    instance: str
    status: int
    category: str
    message: str


# componentEnvironment -> records; the environment is a small integer, never dereferenced.
_LOGS: dict[int, list[LogRecord]] = {}
_ENV_IDS = itertools.count(1)


def _text(p: bytes | None) -> str:
    return "<NULL>" if p is None else p.decode("utf-8", "replace")


def _record(env: int | None, name: bytes | None, status: int, category: bytes | None,
            message: bytes | None) -> None:
    records = _LOGS.get(int(env or 0))
    if records is not None:
        # The layer doubles '%' (printf format without arguments): render as printf would.
        records.append(LogRecord(_text(name), int(status), _text(category),
                                 _text(message).replace("%%", "%")))


LOGGER = LOGGER_TYPE(_record)


@dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str  # Real | Integer | Boolean | String | Enumeration
    causality: str
    variability: str
    initial: str | None
    start: str | None
    min: float | None
    max: float | None


@dataclass
class Fmu:
    path: Path
    identifier: str
    guid: str
    unzip_dir: Path
    variables: list[Variable] = field(default_factory=list)

    @property
    def resource_uri(self) -> str:
        return (self.unzip_dir / "resources").as_uri()

    @property
    def library_path(self) -> Path:
        return self.unzip_dir / "binaries" / "linux64" / f"{self.identifier}.so"

    def by_type(self, kind: str) -> list[Variable]:
        return [v for v in self.variables if v.type == kind]


def _float(s: str | None) -> float | None:
    return None if s is None else float(s)


def extract(fmu_path: Path, out: Path) -> ET.Element:
    """Unzip ``fmu_path`` into ``out``; the root of its model description."""
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(out)
    return ET.parse(out / "modelDescription.xml").getroot()


def unpack(fmu_path: str | Path, dest: str | Path | None = None) -> Fmu:
    """Unzip ``fmu_path`` (into a new temporary folder unless ``dest``) and read its model
    description."""
    path = Path(fmu_path)
    out = Path(dest) if dest is not None else Path(tempfile.mkdtemp(prefix=f"fmu-{path.stem}-"))
    root = extract(path, out)
    cs = root.find("CoSimulation")
    if cs is None:
        raise ValueError(f"{path}: no CoSimulation element")
    variables = []
    for sv in root.iter("ScalarVariable"):
        typed = next(iter(sv))
        variables.append(Variable(
            name=sv.get("name", ""),
            vr=int(sv.get("valueReference", "0")),
            type=typed.tag,
            causality=sv.get("causality", "local"),
            variability=sv.get("variability", "continuous" if typed.tag == "Real" else "discrete"),
            initial=sv.get("initial"),
            start=typed.get("start"),
            min=_float(typed.get("min")),
            max=_float(typed.get("max")),
        ))
    return Fmu(path, cs.get("modelIdentifier", ""), root.get("guid", ""), out, variables)


def bind(target: object, dll: C.CDLL, prototypes: dict[str, tuple[object, list[object]]]) -> None:
    """Set each function of ``prototypes`` (name -> (restype, argtypes)) of ``dll`` as the
    attribute of that name of ``target``."""
    for name, (res, args) in prototypes.items():
        f = getattr(dll, name)
        f.restype = res
        f.argtypes = args
        setattr(target, name, f)


class Library:
    """The FMU's shared library with the 34 functions bound to their C signatures."""

    def __init__(self, fmu: Fmu) -> None:
        self.fmu = fmu
        self.dll = C.CDLL(str(fmu.library_path))
        bind(self, self.dll, PROTOTYPES)


DEFAULT = object()  # "the valid value" for an Instance argument; None means NULL


class Instance:
    """One instance of the library with its own log. ``c`` is None when instantiation failed.

    Every argument of ``fmi2Instantiate`` can be chosen: ``None`` passes NULL, ``DEFAULT``
    the valid value (the FMU's GUID, its unpacked resources, a callbacks struct with logger).
    ``callbacks="no-logger"`` passes a struct whose logger is NULL."""

    def __init__(self, lib: Library, name: bytes | None = b"inst", guid: object = DEFAULT,
                 resource_uri: object = DEFAULT, fmu_type: int = CO_SIMULATION,
                 callbacks: object = DEFAULT, logging_on: bool = False) -> None:
        self.lib = lib
        self.name = (name or b"").decode("utf-8", "replace")
        self.env = next(_ENV_IDS)
        _LOGS[self.env] = []
        self.callbacks = CallbackFunctions(LOGGER, None, None, None, self.env)
        if callbacks == "no-logger":
            self.callbacks = CallbackFunctions(LOGGER_TYPE(), None, None, None, self.env)
        cb = None if callbacks is None else C.cast(C.pointer(self.callbacks), C.c_void_p)
        g = lib.fmu.guid.encode() if guid is DEFAULT else guid
        uri = lib.fmu.resource_uri.encode() if resource_uri is DEFAULT else resource_uri
        self.c = lib.fmi2Instantiate(name, fmu_type, g, uri, cb, 0, 1 if logging_on else 0)

    def take_log(self) -> list[LogRecord]:
        records = _LOGS.get(self.env, [])
        _LOGS[self.env] = []
        return records

    def free(self) -> None:
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None
        _LOGS.pop(self.env, None)


def c_array(ctype: Any, values: list[Any]) -> C.Array:
    """A C array of ``values`` (at least one element, so that an empty list is not NULL)."""
    return (ctype * max(1, len(values)))(*values)


def reals(values: list[float]) -> C.Array:
    return c_array(C.c_double, values)


def ints(values: list[int]) -> C.Array:
    return c_array(C.c_int, values)


def vrs(values: list[int]) -> C.Array:
    return c_array(C.c_uint, values)
