"""One FMI Co-Simulation instance on fmpy, with typed get/set by variable name: FMI 2.0 on
fmpy's FMU2Slave (``Instance``), FMI 3.0 on its FMU3Slave (``Instance3``, the same interface;
``instance_class(version)`` picks one).

fmpy's wrapper methods raise ``FMICallException`` on a status above fmi2Warning; ``status_of``
turns that back into the status code for tests that expect an error. Log messages of every
instance go to a ``LogCollector`` (fmpy's native logger proxy formats the C varargs first).
"""

from __future__ import annotations

import ctypes
import itertools
import shutil
import tempfile
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import fmpy
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CoSimulation,
    fmi2OK,
)
from fmpy.fmi3 import (
    FMU3Slave,
    fmi3IntermediateUpdateCallback,
    fmi3LogMessageCallback,
    fmi3ValueReference,
)
from fmpy.model_description import ModelDescription, ScalarVariable

from .scenario import ParamValue

STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")

FMI_VERSIONS = (2, 3)

# A variable's type as the harness sets and gets it: the FMI 2.0 and FMI 3.0 type names of
# the types the models declare.
_KINDS = {"Real": "Real", "Float64": "Real", "Integer": "Integer", "Int32": "Integer",
          "Enumeration": "Integer", "Boolean": "Boolean", "String": "String"}


def kind_of(v: ScalarVariable) -> str | None:
    """"Real", "Integer", "Boolean" or "String" for the FMI 2.0 or 3.0 type of ``v``; None for
    any other type."""
    return _KINDS.get(str(v.type))


def is_real(v: ScalarVariable) -> bool:
    """A Real (FMI 2.0) or Float64 (FMI 3.0) variable."""
    return kind_of(v) == "Real"


@dataclass(frozen=True)
class LogRecord:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        label = STATUS_NAMES[self.status] if 0 <= self.status < 6 else str(self.status)
        return f"[{label}] {self.instance} ({self.category}): {self.message}"


@dataclass
class LogCollector:
    """Collects FMU log messages (thread-safe)."""

    records: list[LogRecord] = field(default_factory=list)
    echo: bool = False
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def add(self, rec: LogRecord) -> None:
        with self._lock:
            self.records.append(rec)
        if self.echo:
            print(rec)

    def messages(self, instance: str | None = None, min_status: int = 0) -> list[str]:
        return [r.message for r in self.records
                if (instance is None or r.instance == instance) and r.status >= min_status]

    def clear(self) -> None:
        with self._lock:
            self.records.clear()


_collectors: dict[int, LogCollector] = {}
_env_ids = itertools.count(1)


def _dispatch(env: Any, instance: bytes | None, status: int, category: bytes | None,
              message: bytes | None) -> None:
    collector = _collectors.get(int(env or 0))
    if collector is None:
        return
    collector.add(LogRecord(
        instance=(instance or b"").decode("utf-8", "replace"),
        status=int(status),
        category=(category or b"").decode("utf-8", "replace"),
        message=(message or b"").decode("utf-8", "replace"),
    ))


_logger_fn = fmi2CallbackLoggerTYPE(_dispatch)
_alloc_fn = fmi2CallbackAllocateMemoryTYPE(calloc)
_free_fn = fmi2CallbackFreeMemoryTYPE(free)


def make_callbacks(collector: LogCollector) -> fmi2CallbackFunctions:
    """A callbacks struct whose logger feeds ``collector`` (keep the struct alive while in use)."""
    env = next(_env_ids)
    _collectors[env] = collector
    cb = fmi2CallbackFunctions()
    cb.logger = _logger_fn
    cb.allocateMemory = _alloc_fn
    cb.freeMemory = _free_fn
    cb.componentEnvironment = env
    try:
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(ctypes.byref(cb))
    except Exception:  # noqa: BLE001  # pragma: no cover - the proxy ships with fmpy on linux64
        pass
    return cb


def status_of(call: Callable[[], object]) -> int:
    """Run an fmpy wrapper call; return its FMI status (fmi2OK when it returned normally)."""
    try:
        result = call()
    except FMICallException as e:
        return int(e.status)
    return int(result) if isinstance(result, int) else fmi2OK


class UnpackedFmu:
    """An FMU unzipped once (into ``unzip_dir`` or a temporary folder) and its model description."""

    def __init__(self, fmu_path: str | Path, unzip_dir: str | Path | None = None) -> None:
        self.path = Path(fmu_path)
        self._tmp: str | None = None
        if unzip_dir is None:
            self._tmp = tempfile.mkdtemp(prefix=f"fmu-{self.path.stem}-")
            unzip_dir = self._tmp
        self.unzip_dir = Path(fmpy.extract(str(self.path), str(unzip_dir)))
        self.md: ModelDescription = fmpy.read_model_description(str(self.path))
        if self.md.coSimulation is None:
            raise ValueError(f"{self.path}: no CoSimulation interface")
        self.identifier: str = self.md.coSimulation.modelIdentifier
        self.variables: dict[str, ScalarVariable] = {v.name: v for v in self.md.modelVariables}

    def var(self, name: str) -> ScalarVariable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.identifier}: no variable {name!r}") from None

    @property
    def resource_uri(self) -> str:
        return (self.unzip_dir / "resources").as_uri()

    def cleanup(self) -> None:
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None


class Instance:
    """One instance of an unpacked FMU. Create with ``Instance(fmu, name, log)``, then
    ``instantiate()``; always ``free()`` (it terminates first when needed)."""

    def __init__(self, fmu: UnpackedFmu, name: str, log: LogCollector | None = None) -> None:
        self.fmu = fmu
        self.name = name
        self.log = log if log is not None else LogCollector()
        self.slave = FMU2Slave(
            guid=fmu.md.guid,
            modelIdentifier=fmu.identifier,
            unzipDirectory=str(fmu.unzip_dir),
            instanceName=name,
        )
        self.callbacks = make_callbacks(self.log)
        self.instantiated = False
        self.initialized = False
        self._library_loaded = True

    fmi_version = 2

    # life cycle ---------------------------------------------------------------------------
    def instantiate(self, resource_location: str | None = None, guid: str | None = None,
                    logging_on: bool = True) -> bool:
        """Call fmi2Instantiate directly; False when it returned NULL."""
        loc = resource_location if resource_location is not None else self.fmu.resource_uri
        self.slave.callbacks = self.callbacks
        comp = self.slave.fmi2Instantiate(
            self.name.encode("utf-8"), fmi2CoSimulation,
            (guid if guid is not None else self.fmu.md.guid).encode("utf-8"),
            loc.encode("utf-8"), ctypes.byref(self.callbacks), 0, 1 if logging_on else 0)
        self.slave.component = comp
        self.instantiated = bool(comp)
        return self.instantiated

    def setup(self, start_time: float, stop_time: float | None = None) -> None:
        self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)

    def enter_init(self) -> None:
        self.slave.enterInitializationMode()

    def exit_init(self) -> None:
        self.slave.exitInitializationMode()
        self.initialized = True

    def do_step(self, t: float, h: float) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self) -> None:
        """Terminate (if initialized), free the instance and unload the library; never raises."""
        try:
            if self.instantiated:
                if self.initialized:
                    try:
                        self.slave.terminate()
                    except FMICallException:
                        pass
                self._free_instance()
        finally:
            self.instantiated = self.initialized = False
            if self._library_loaded:
                self._library_loaded = False
                self.slave.freeLibrary()

    def _free_instance(self) -> None:
        """The version's free-instance call (FMI 3.0: :class:`Instance3`)."""
        self.slave.fmi2FreeInstance(self.slave.component)

    def __enter__(self) -> Instance:
        return self

    def __exit__(self, *exc: object) -> None:
        self.free()

    # values -------------------------------------------------------------------------------
    def vr(self, name: str) -> int:
        return int(self.fmu.var(name).valueReference)

    def set(self, name: str, value: ParamValue) -> None:
        """Set one variable by name with the setter of its declared type."""
        v = self.fmu.var(name)
        vr = [int(v.valueReference)]
        kind = kind_of(v)
        if kind == "Real":
            if isinstance(value, (bool, str)):
                raise TypeError(f"{self.name}.{name} is {v.type}, got {value!r}")
            self._set_real(vr, [float(value)])
        elif kind == "Integer":
            if isinstance(value, float) and not value.is_integer():
                raise TypeError(f"{self.name}.{name} is {v.type}, got {value!r}")
            if isinstance(value, (bool, str)):
                raise TypeError(f"{self.name}.{name} is {v.type}, got {value!r}")
            self._set_integer(vr, [int(value)])
        elif kind == "Boolean":
            if not isinstance(value, (bool, int)):
                raise TypeError(f"{self.name}.{name} is Boolean, got {value!r}")
            self.slave.setBoolean(vr, [bool(value)] if self.fmi_version == 3
                                  else [1 if value else 0])
        elif kind == "String":
            self.slave.setString(vr, [str(value)])
        else:
            raise TypeError(f"{self.name}.{name}: cannot set type {v.type}")

    def get(self, name: str) -> ParamValue:
        v = self.fmu.var(name)
        vr = [int(v.valueReference)]
        kind = kind_of(v)
        if kind == "Real":
            return float(self.get_reals_by_vr(vr)[0])
        if kind == "Integer":
            return int(self._get_integer(vr)[0])
        if kind == "Boolean":
            return bool(self.slave.getBoolean(vr)[0])
        if kind == "String":
            s = self.slave.getString(vr)[0]
            return s.decode("utf-8") if isinstance(s, bytes) else str(s)
        raise TypeError(f"{self.name}.{name}: cannot get type {v.type}")

    def get_reals(self, names: Sequence[str]) -> list[float]:
        return self.get_reals_by_vr([self.vr(n) for n in names])

    # the version-specific calls (Instance3 overrides them) -------------------------------
    def get_reals_by_vr(self, vrs: Sequence[int]) -> list[float]:
        return [float(x) for x in self.slave.getReal(list(vrs))]

    def read_reals(self, vrs: Any, buf: Any) -> None:
        """Real values of the ctypes value-reference array ``vrs`` into the ctypes array
        ``buf`` of the same length (one get call, no conversion)."""
        self.slave.fmi2GetReal(self.slave.component, vrs, len(vrs), buf)

    def write_reals(self, vrs: Any, values: Any) -> None:
        """Set the ctypes array ``values`` to the ctypes value-reference array ``vrs``."""
        self.slave.fmi2SetReal(self.slave.component, vrs, len(vrs), values)

    def _set_real(self, vr: list[int], values: list[float]) -> None:
        self.slave.setReal(vr, values)

    def _set_integer(self, vr: list[int], values: list[int]) -> None:
        self.slave.setInteger(vr, values)

    def _get_integer(self, vr: list[int]) -> list[int]:
        return [int(x) for x in self.slave.getInteger(vr)]

    def outputs(self) -> list[str]:
        return [v.name for v in self.fmu.md.modelVariables if v.causality == "output"]

    def messages(self, min_status: int = 0) -> list[str]:
        return self.log.messages(self.name, min_status)


class Instance3(Instance):
    """One FMI 3.0 Co-Simulation instance (fmpy's FMU3Slave) with the interface of ``Instance``:
    ``setup`` keeps the experiment, which ``enter_init`` passes to
    fmi3EnterInitializationMode; parameters set between the two are set in the Instantiated
    state, as the FMI 2.0 instance's are before fmi2EnterInitializationMode."""

    fmi_version = 3

    def __init__(self, fmu: UnpackedFmu, name: str, log: LogCollector | None = None) -> None:
        self.fmu = fmu
        self.name = name
        self.log = log if log is not None else LogCollector()
        self.slave = FMU3Slave(
            guid=fmu.md.guid,
            modelIdentifier=fmu.identifier,
            unzipDirectory=str(fmu.unzip_dir),
            instanceName=name,
        )
        log_ = self.log

        def log_message(env: Any, status: int, category: bytes | None,
                        message: bytes | None) -> None:
            log_.add(LogRecord(
                instance=name, status=int(status),
                category=(category or b"").decode("utf-8", "replace"),
                message=(message or b"").decode("utf-8", "replace"),
            ))

        # kept on the instance: the library calls them until fmi3FreeInstance
        self._log_message = fmi3LogMessageCallback(log_message)
        self._intermediate_update = fmi3IntermediateUpdateCallback()
        self._experiment: tuple[float, float | None] = (0.0, None)
        self.instantiated = False
        self.initialized = False
        self._library_loaded = True

    def instantiate(self, resource_location: str | None = None, guid: str | None = None,
                    logging_on: bool = True) -> bool:
        """Call fmi3InstantiateCoSimulation directly (no event mode, no early return, no
        intermediate variables); False when it returned NULL. The resource location is a path
        (the FMU's unzipped ``resources/`` folder by default)."""
        loc = (resource_location if resource_location is not None
               else str(self.fmu.unzip_dir / "resources") + "/")
        no_vrs = (fmi3ValueReference * 0)()
        comp = self.slave.fmi3InstantiateCoSimulation(
            self.name.encode("utf-8"),
            (guid if guid is not None else self.fmu.md.guid).encode("utf-8"),
            loc.encode("utf-8"), False, logging_on, False, False, no_vrs, 0, None,
            self._log_message, self._intermediate_update)
        self.slave.component = comp
        self.instantiated = bool(comp)
        return self.instantiated

    def setup(self, start_time: float, stop_time: float | None = None) -> None:
        self._experiment = (start_time, stop_time)

    def enter_init(self) -> None:
        start, stop = self._experiment
        self.slave.enterInitializationMode(startTime=start, stopTime=stop)

    def do_step(self, t: float, h: float) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def _free_instance(self) -> None:
        self.slave.fmi3FreeInstance(self.slave.component)

    def get_reals_by_vr(self, vrs: Sequence[int]) -> list[float]:
        return [float(x) for x in self.slave.getFloat64(list(vrs))]

    def read_reals(self, vrs: Any, buf: Any) -> None:
        self.slave.fmi3GetFloat64(self.slave.component, vrs, len(vrs), buf, len(buf))

    def write_reals(self, vrs: Any, values: Any) -> None:
        self.slave.fmi3SetFloat64(self.slave.component, vrs, len(vrs), values, len(values))

    def _set_real(self, vr: list[int], values: list[float]) -> None:
        self.slave.setFloat64(vr, values)

    def _set_integer(self, vr: list[int], values: list[int]) -> None:
        self.slave.setInt32(vr, values)

    def _get_integer(self, vr: list[int]) -> list[int]:
        return [int(x) for x in self.slave.getInt32(vr)]


def instance_class(fmi_version: int) -> type[Instance]:
    """The instance wrapper of an FMI version: ``Instance`` for 2, ``Instance3`` for 3."""
    if fmi_version == 2:
        return Instance
    if fmi_version == 3:
        return Instance3
    raise ValueError(f"FMI version {fmi_version!r} is not supported (2 or 3)")

