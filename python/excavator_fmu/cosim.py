"""Run a scenario in libcosim (pip ``libcosimpy``, which ships libcosimc) and record the same
signals as ``master.run``.

What libcosim does (read from libcosim's ssp_parser.cpp / ssp_loader.cpp /
fixed_step_algorithm.cpp and checked against FMUs here):

* SSP loading: ``CosimExecution.from_ssp_file(folder_or_.ssp, step_size_ns)``. A folder must hold
  ``SystemStructure.ssd``. Element names are matched *with their prefixes* (boost property_tree),
  so the SSD must use ``ssd:``/``ssc:``/``ssv:`` literally. Required: root
  ``ssd:SystemStructureDescription`` with ``name`` and ``version``; ``ssd:System name``; every
  ``ssd:Connector`` needs ``kind`` and a typed child (``ssc:Real`` ...); every ``ssd:Connection``
  needs all of startElement, startConnector, endElement, endConnector.
* Parameters: ``ssd:ParameterBinding source="resources/x.ssv"`` (relative to the SSD's folder)
  *and* inline ``ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet`` are both applied,
  as initial values set before fmi2SetupExperiment. The ``ssv:ParameterSet`` needs a ``name``
  attribute (else the load fails: "No such node (<xmlattr>.name)"). Parameter names are the
  FMU's variable names. A type mismatch (``ssv:Real`` for an Integer variable) or an unknown name
  is only a *warning* on stderr and the value is dropped; so this module reads every parameter
  back after the run and fails when one differs.
* ``ssd:DefaultExperiment startTime`` sets the start time; stopTime is not passed to the FMUs
  (fmi2SetupExperiment gets stopTimeDefined = false).
* Coupling: fixed-step *Jacobi*. Each macro step all FMUs doStep in parallel (thread pool), then
  every connection is transferred. So every connected input lags its source by one step: with
  controller -> plant, the plant integrates t -> t+h with u computed at t-h (one step more lag
  than this harness's Gauss-Seidel master, which gives the plant u computed at t).
  Initialisation: N (= number of FMUs) passes of get outputs / transfer in initialization mode.
* Observer: a time-series observer records step 0 at the start time and each step after; its
  Python wrapper's sample trimming drops one sample when step 0 is included, so samples are read
  here through ``cosim_observer_slave_get_real_samples`` directly.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np

from .master import recorded_signals
from .result import SimResult
from .scenario import ParamValue, Scenario, split_var
from .ssp import SystemStructure, effective_parameters

NS = 1_000_000_000


class CosimError(RuntimeError):
    pass


@contextlib.contextmanager
def capture_stderr() -> Iterator[list[str]]:
    """Redirect the process's fd 2 (libcosim logs there) into a list of lines."""
    lines: list[str] = []
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        saved = os.dup(2)
        try:
            os.dup2(tmp.fileno(), 2)
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            lines.extend(tmp.read().decode("utf-8", "replace").splitlines())


def _real_samples(observer: object, slave: int, vr: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    from libcosimpy._internal import libcosimc

    fn = libcosimc().cosim_observer_slave_get_real_samples
    fn.restype = ctypes.c_int64
    fn.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_size_t,
                   ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64),
                   ctypes.POINTER(ctypes.c_int64)]
    values = (ctypes.c_double * n)()
    steps = (ctypes.c_int64 * n)()
    times = (ctypes.c_int64 * n)()
    ptr = ctypes.cast(observer.ptr(), ctypes.c_void_p)  # type: ignore[attr-defined]
    got = fn(ptr, slave, vr, 0, n, values, steps, times)
    if got < 0:
        from libcosimpy._internal import get_last_error_message

        raise CosimError(f"reading samples of slave {slave} vr {vr}: {get_last_error_message()}")
    return np.array(times[:got], dtype=np.int64), np.array(values[:got])


def _set_initial(exe: object, slave: int, vr: int, vtype: int, value: ParamValue) -> bool:
    # CosimVariableType: REAL 0, INTEGER 1, STRING 2, BOOLEAN 3
    if vtype == 0:
        return bool(exe.real_initial_value(slave, vr, float(value)))  # type: ignore[attr-defined]
    if vtype == 1:
        return bool(exe.integer_initial_value(slave, vr, int(value)))  # type: ignore[attr-defined]
    if vtype == 3:
        return bool(exe.boolean_initial_value(slave, vr, bool(value)))  # type: ignore[attr-defined]
    return bool(exe.string_initial_value(slave, vr, str(value)))  # type: ignore[attr-defined]


def _read_back(lv: object, slave: int, vr: int, vtype: int) -> ParamValue:
    if vtype == 0:
        return float(lv.last_real_values(slave, [vr])[0])  # type: ignore[attr-defined]
    if vtype == 1:
        return int(lv.last_integer_values(slave, [vr])[0])  # type: ignore[attr-defined]
    if vtype == 3:
        return bool(lv.last_boolean_values(slave, [vr])[0])  # type: ignore[attr-defined]
    s = lv.last_string_values(slave, [vr])[0]  # type: ignore[attr-defined]
    return s.decode() if isinstance(s, bytes) else str(s)


def run(sc: Scenario, system: SystemStructure, record: Sequence[str] = (),
        parameters_via_api: bool = False, strict: bool = True) -> SimResult:
    """Run ``sc`` in libcosim from the extracted SSP folder ``system.root``.

    Parameters come from the SSP's bindings (libcosim applies them); with ``parameters_via_api``
    the effective parameters are also set as initial values through the API. After the run every
    effective parameter is read back; with ``strict`` a mismatch raises ``CosimError``.
    """
    from libcosimpy.CosimEnums import CosimExecutionState, CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    names = recorded_signals(sc, record)
    n = sc.n_steps
    step_ns = round(sc.step * NS)
    if abs(step_ns - sc.step * NS) > 1e-3:
        raise CosimError(f"step {sc.step} s is not a whole number of nanoseconds")
    params = effective_parameters(sc, system)
    notes: list[str] = []
    log_output_level(CosimLogLevel.WARNING)
    with capture_stderr() as err:
        try:
            exe = CosimExecution.from_ssp_file(str(system.root), step_size=step_ns)
        except AssertionError:
            from libcosimpy._internal import get_last_error_message

            raise CosimError(
                f"libcosim could not load {sc.ssp}: {get_last_error_message()}") from None
        slaves = {i.name.decode(): i.index for i in exe.slave_infos()}
        variables = {
            name: {v.name.decode(): (int(v.reference), int(v.type)) for v in exe.slave_variables(i)}
            for name, i in slaves.items()
        }

        def lookup(comp: str, var: str) -> tuple[int, int, int]:
            if comp not in slaves or var not in variables[comp]:
                raise CosimError(f"libcosim has no variable {comp}.{var}")
            return (slaves[comp], *variables[comp][var])

        if parameters_via_api:
            for comp, values in params.items():
                for var, value in values.items():
                    if not _set_initial(exe, *lookup(comp, var), value):
                        raise CosimError(f"setting initial value {comp}.{var} = {value!r} failed")
        # libcosim is a Jacobi master: the scenario's values for that coupling replace the SSP's.
        for comp, values in sc.jacobi_parameters.items():
            for var, value in values.items():
                if not _set_initial(exe, *lookup(comp, var), value):
                    raise CosimError(f"setting Jacobi parameter {comp}.{var} = {value!r} failed")
                params.setdefault(comp, {})[var] = value
                notes.append(f"Jacobi parameter {comp}.{var} = {value!r}")
        ts = CosimObserver.create_time_series(n + 16)
        lv = CosimObserver.create_last_value()
        exe.add_observer(ts)
        exe.add_observer(lv)
        refs: list[tuple[int, int]] = []
        for q in names:
            slave, vr, vtype = lookup(*split_var(q))
            if vtype != CosimVariableType.REAL.value:
                raise CosimError(f"cannot record {q}: only Real signals are recorded")
            if not ts.start_time_series(slave, vr, CosimVariableType.REAL):
                raise CosimError(f"cannot observe {q}")
            refs.append((slave, vr))
        ok = exe.step(n)
        status = exe.status()
    notes += [line for line in err if "warning" in line or "error" in line]
    if not ok or status.state == CosimExecutionState.ERROR.value:
        from libcosimpy._internal import get_last_error_message

        raise CosimError(f"libcosim run failed: {get_last_error_message()}; log: {err[-10:]}")
    mismatched = []
    for comp, values in params.items():
        for var, value in values.items():
            got = _read_back(lv, *lookup(comp, var))
            if got != value and not (isinstance(value, float) and np.isclose(got, value,
                                                                             rtol=1e-15)):
                mismatched.append(f"{comp}.{var}: expected {value!r}, libcosim has {got!r}")
    if mismatched:
        notes += ["parameter not applied: " + m for m in mismatched]
        if strict:
            raise CosimError("libcosim did not apply parameters: " + "; ".join(mismatched)
                             + f"; log: {err[-10:]}")
    signals: dict[str, np.ndarray] = {}
    time_ns: np.ndarray | None = None
    for q, (slave, vr) in zip(names, refs):
        t, v = _real_samples(ts, slave, vr, n + 16)
        if len(v) != n + 1:
            raise CosimError(f"{q}: got {len(v)} samples, expected {n + 1}")
        time_ns = t if time_ns is None else time_ns
        signals[q] = v
    assert time_ns is not None
    start = time_ns[0] / NS
    if abs(start - sc.start_time) > 1e-9:
        notes.append(f"libcosim started at {start} s (SSD DefaultExperiment), sidecar says "
                     f"{sc.start_time} s")
    del exe, ts, lv
    return SimResult(master="libcosim", time=time_ns / NS, signals=signals, notes=notes)


def run_ssp_file(sc: Scenario, record: Sequence[str] = (), **kw: object) -> SimResult:
    """Extract ``sc.ssp`` and run it (convenience for the CLI)."""
    from .ssp import extracted_ssp

    with extracted_ssp(sc.ssp) as system:
        return run(sc, system, record, **kw)  # type: ignore[arg-type]


def path_of(system: SystemStructure) -> Path:
    return system.root
