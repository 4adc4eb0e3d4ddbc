"""Run a scenario in ecos (pip ``ecospy``, which ships libecosc) and record the same signals as
``master.run`` and ``cosim.run``.

What ecos does (checked against the FMUs and SSPs here):

* ``EcosSimulation(ssp_path=..., step_size=h)`` loads the ``.ssp`` archive as shipped.
* Parameters: ecos applies **one named parameter set**, chosen at ``init(parameter_set=name)``:
  every component's ``.ssv`` whose ``ssv:ParameterSet`` has that name. Without a name it applies
  none. The packager names every set of a scenario after the scenario (fmu-pack/src/ssp.rs,
  ``parameter_set_name``), so ``init(parameter_set=<scenario id>)`` applies all of them.
  This module reads every parameter back after the run and fails when one differs.
* Variables are addressed as ``"component::variable"``.
* Coupling: fixed-step Jacobi, like libcosim: every connection is transferred after all
  components stepped, so a loop has one step more delay than in the harness master. The
  scenario's ``jacobi_parameters`` are therefore set through the API, as ``cosim.run`` does.
* ecos links ``libtbb.so.12``, which the ``tbb`` package puts in the venv's ``lib/``: it is
  loaded here first, so that no ``LD_LIBRARY_PATH`` is needed.
"""

from __future__ import annotations

import ctypes
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, cast

import numpy as np

from .cosim import capture_stderr
from .master import recorded_signals
from .result import SimResult
from .scenario import ParamValue, Scenario, split_var
from .ssp import SystemStructure, effective_parameters


class EcosError(RuntimeError):
    pass


def load() -> Any:
    """The ``ecospy`` module, with its ``libtbb.so.12`` dependency loaded from the venv."""
    for lib in sorted(Path(sys.prefix).glob("lib/libtbb.so.12*")):
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
        break
    import ecospy

    return ecospy


def version() -> str:
    from importlib.metadata import version as v

    return v("ecospy")


def _get(sim: Any, ident: str, value: ParamValue) -> ParamValue:
    if isinstance(value, bool):
        return cast(ParamValue, sim.get_bool(ident))
    if isinstance(value, int):
        return cast(ParamValue, sim.get_integer(ident))
    if isinstance(value, float):
        return cast(ParamValue, sim.get_real(ident))
    return cast(ParamValue, sim.get_string(ident))


def _set(sim: object, ident: str, value: ParamValue) -> None:
    if isinstance(value, bool):
        sim.set_bool(ident, value)  # type: ignore[attr-defined]
    elif isinstance(value, int):
        sim.set_integer(ident, value)  # type: ignore[attr-defined]
    elif isinstance(value, float):
        sim.set_real(ident, value)  # type: ignore[attr-defined]
    else:
        sim.set_string(ident, str(value))  # type: ignore[attr-defined]


def run(sc: Scenario, system: SystemStructure, record: Sequence[str] = (),
        parameter_set: str | None = "scenario") -> SimResult:
    """Run ``sc.ssp`` unmodified in ecos. ``parameter_set``: the set name passed to ecos's
    init ("scenario": the scenario id, which is the name of all of its sets; None: none)."""
    ecospy = load()
    names = recorded_signals(sc, record)
    pset = sc.id if parameter_set == "scenario" else parameter_set
    params = effective_parameters(sc, system) if pset is not None else {}
    notes: list[str] = [f"ecos {version()}, parameter set {pset!r}"]
    with capture_stderr() as err:
        try:
            sim = ecospy.EcosSimulation(ssp_path=str(sc.ssp), step_size=sc.step)
        except Exception as e:  # noqa: BLE001 - ecospy raises bare Exception; reported as one
            raise EcosError(f"ecos could not load {sc.ssp}: {e}") from None
        try:
            for comp, values in sc.jacobi_parameters.items():
                for var, value in values.items():
                    _set(sim, f"{comp}::{var}", value)
                    params.setdefault(comp, {})[var] = value
                    notes.append(f"Jacobi parameter {comp}.{var} = {value!r}")
            if not sim.init(start_time=sc.start_time, parameter_set=pset):
                raise EcosError(f"ecos init failed: {err[-10:]}")
            idents = [f"{c}::{v}" for c, v in map(split_var, names)]
            rows = [[sim.get_real(i) for i in idents]]
            times = [sim.get_time()]
            for _ in range(sc.n_steps):
                sim.step(1)
                rows.append([sim.get_real(i) for i in idents])
                times.append(sim.get_time())
            mismatched = []
            for comp, values in params.items():
                for var, value in values.items():
                    got = _get(sim, f"{comp}::{var}", value)
                    same = got == value or (
                        isinstance(value, float) and not isinstance(got, str)
                        and math.isclose(got, value, rel_tol=1e-15))
                    if not same:
                        mismatched.append(f"{comp}.{var}: expected {value!r}, ecos has {got!r}")
            if mismatched:
                raise EcosError("ecos did not apply parameters: " + "; ".join(mismatched))
        finally:
            sim.terminate()
            sim.free()
    notes += [line for line in err if "warn" in line.lower() or "error" in line.lower()]
    data = np.array(rows)
    signals = {q: data[:, k] for k, q in enumerate(names)}
    return SimResult(master="ecos", time=np.array(times), signals=signals, notes=notes)
