"""This harness's own fixed-step co-simulation master on fmpy (FMI 2.0 or FMI 3.0 Co-Simulation).

``fmi_version=2`` (the default) runs the FMUs inside the scenario's SSP, through fmpy's
FMU2Slave; ``fmi_version=3`` runs each component's FMI 3.0 twin, ``dist/fmi3/<fmu name>``
beside the SSP (or ``fmi3_dir``), through FMU3Slave. Only the instance wrapper differs
(``fmu.instance_class``): the coupling below, the parameters, the transfers and the recorded
signals are the same code for both.

Coupling (Gauss-Seidel in the sidecar's ``coupling_order``, e.g. controller -> plant -> reference):

1. Every component: instantiate, setupExperiment(start, stop), set parameters by their declared
   type, enterInitializationMode.
2. One pass over ``coupling_order`` in initialization mode: set each component's connected inputs
   from its sources' current outputs, so initial outputs flow. Then exitInitializationMode for all.
3. Record every recorded signal at t0.
4. Macro step k (t = start + k*h): for each component in ``coupling_order``, set its connected
   inputs from the *latest* outputs of their sources, then doStep(t, h). A source stepped earlier
   in this macro step already shows its output at t + h; a source stepped later still shows t.
   After all components stepped, record every signal at t + h.

For controller -> plant -> reference this means: the controller computes u from r(t) and
y(t); the plant integrates t -> t+h with that u (no lag on u); the reference then advances.
There is no lag beyond the controller's sampling. (libcosim is Jacobi instead; see cosim.py.)

Instances are terminated and freed in ``finally``, also when a call fails.
"""

from __future__ import annotations

import ctypes
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from fmpy.fmi2 import fmi2Real, fmi2ValueReference

from .fmu import FMI_VERSIONS, Instance, LogCollector, UnpackedFmu, instance_class, is_real
from .result import SimResult
from .scenario import ParamValue, Scenario, split_var
from .ssp import Component, SystemStructure, effective_parameters


@dataclass(frozen=True)
class _Link:
    source: Instance
    source_vr: int
    target_vr: int


class _Transfer:
    """The connected inputs of one target component, set in one ``fmi2SetReal``
    (``fmi3SetFloat64``) from one get call per source component, on ctypes arrays allocated once.

    The target's value references keep the order of its connections. A source whose
    connections are consecutive in that order reads straight into its slice of the target's
    value array; a source whose connections are not reads into its own array, copied after."""

    def __init__(self, target: Instance, links: Sequence[_Link]) -> None:
        self.target = target
        self.n = len(links)
        self.target_vrs = (fmi2ValueReference * self.n)(*(lk.target_vr for lk in links))
        self.values = (fmi2Real * self.n)()
        by_source: dict[int, tuple[Instance, list[int]]] = {}
        for pos, lk in enumerate(links):
            by_source.setdefault(id(lk.source), (lk.source, []))[1].append(pos)
        # (source, value references, the array getReal writes, positions to copy or None)
        self.reads: list[tuple[Instance, Any, Any, list[int] | None]] = []
        for source, positions in by_source.values():
            k = len(positions)
            vrs = (fmi2ValueReference * k)(*(links[p].source_vr for p in positions))
            if positions == list(range(positions[0], positions[0] + k)):
                view = (fmi2Real * k).from_buffer(self.values,
                                                  positions[0] * ctypes.sizeof(fmi2Real))
                self.reads.append((source, vrs, view, None))
            else:
                self.reads.append((source, vrs, (fmi2Real * k)(), positions))

    def __call__(self) -> None:
        if not self.n:
            return
        for source, vrs, buf, positions in self.reads:
            source.read_reals(vrs, buf)
            if positions is not None:
                for j, p in enumerate(positions):
                    self.values[p] = buf[j]
        self.target.write_reals(self.target_vrs, self.values)


class MasterError(RuntimeError):
    pass


class MissingFmuError(MasterError):
    """The FMU a component needs for the requested FMI version is not there."""


def check_fmi_version(fmi_version: object) -> int:
    """``fmi_version`` as 2 or 3; MasterError for anything else."""
    if isinstance(fmi_version, int) and not isinstance(fmi_version, bool) \
            and fmi_version in FMI_VERSIONS:
        return fmi_version
    raise MasterError(f"FMI version {fmi_version!r} is not supported "
                      f"(one of {', '.join(map(str, FMI_VERSIONS))})")


def fmi3_folder(sc: Scenario) -> Path:
    """Where the FMI 3.0 FMUs of ``sc`` are by default: ``fmi3/`` beside its SSP (dist/fmi3)."""
    return sc.ssp.parent / "fmi3"


def component_fmu(sc: Scenario, comp: Component, fmi_version: int,
                  fmi3_dir: Path | None = None) -> Path:
    """The FMU file the master loads for ``comp``: the SSP's own (FMI 2.0), or its FMI 3.0 twin
    of the same file name in ``fmi3_dir`` (default ``fmi3_folder(sc)``)."""
    if check_fmi_version(fmi_version) == 2:
        return comp.fmu_path
    folder = fmi3_dir if fmi3_dir is not None else fmi3_folder(sc)
    path = folder / comp.fmu_path.name
    if not path.is_file():
        raise MissingFmuError(f"{comp.name}: no FMI 3.0 FMU {path} (scripts/build-fmus "
                              f"writes dist/fmi3/)")
    return path


def recorded_signals(sc: Scenario, extra: Sequence[str] = ()) -> list[str]:
    """The axes' signals, then ``extra``, without duplicates, in order."""
    names: list[str] = []
    for ax in sc.axes:
        names += [ax.reference, ax.measured]
        names += [b for b in (ax.lower, ax.upper) if isinstance(b, str)]
        names += list(ax.plot) + list(ax.commands)
    names += list(extra)
    return list(dict.fromkeys(names))


def all_outputs(system: SystemStructure) -> list[str]:
    """Every Real output of every component (read from the model descriptions)."""
    import fmpy

    out = []
    for name, comp in system.components.items():
        md = fmpy.read_model_description(str(comp.fmu_path))
        out += [f"{name}.{v.name}" for v in md.modelVariables
                if v.causality == "output" and v.type == "Real"]
    return out


def apply_parameters(inst: Instance, values: dict[str, ParamValue]) -> None:
    for var, value in values.items():
        v = inst.fmu.var(var)
        if v.causality not in ("parameter", "input"):
            raise MasterError(f"{inst.name}.{var}: causality {v.causality} cannot be set")
        inst.set(var, value)


def _links(sc: Scenario, system: SystemStructure,
           insts: dict[str, Instance]) -> dict[str, list[_Link]]:
    links: dict[str, list[_Link]] = {n: [] for n in insts}
    for conn in system.connections:
        if conn.start_element is None or conn.end_element is None:
            raise MasterError(f"system-level connection {conn} is not supported")
        src, dst = insts[conn.start_element], insts[conn.end_element]
        sv, dv = src.fmu.var(conn.start_connector), dst.fmu.var(conn.end_connector)
        if sv.causality != "output" or dv.causality != "input":
            raise MasterError(f"connection {conn.start} -> {conn.end}: expected output -> input, "
                              f"got {sv.causality} -> {dv.causality}")
        if not is_real(sv) or not is_real(dv):
            raise MasterError(f"connection {conn.start} -> {conn.end}: only Real is supported")
        links[conn.end_element].append(
            _Link(src, int(sv.valueReference), int(dv.valueReference)))
    return links


def _progress(steps: range, desc: str) -> Iterable[int]:
    """A progress bar on stderr over ``steps`` when tqdm is installed, else ``steps``."""
    try:
        from tqdm import tqdm
    except ModuleNotFoundError:
        return steps
    bar: Iterable[int] = tqdm(steps, desc=desc, unit="step", mininterval=0.5, leave=False)
    return bar


def run(sc: Scenario, system: SystemStructure, record: Sequence[str] = (),
        log: LogCollector | None = None,
        overrides: dict[str, dict[str, ParamValue]] | None = None,
        progress: bool = False, fmi_version: int = 2,
        fmi3_dir: Path | None = None) -> SimResult:
    """Run ``sc`` (components, connections and parameters from ``system``) and record the
    axes' signals plus ``record`` at every communication point, t0 included. ``overrides``
    (component -> variable -> value) replace parameter values of the scenario, for studies.
    ``progress`` shows a progress bar of the communication steps on stderr. ``fmi_version``
    3 loads each component's FMI 3.0 FMU from ``fmi3_dir`` (default: ``fmi3/`` beside the
    SSP) instead of the SSP's FMI 2.0 FMU; MissingFmuError when one is not there."""
    fmi_version = check_fmi_version(fmi_version)
    make_instance = instance_class(fmi_version)
    log = log if log is not None else LogCollector()
    params = effective_parameters(sc, system)
    for cname, values in (overrides or {}).items():
        params.setdefault(cname, {}).update(values)
    names = recorded_signals(sc, record)
    n = sc.n_steps
    h = sc.step
    fmus: dict[str, UnpackedFmu] = {}
    insts: dict[str, Instance] = {}
    try:
        for name in sc.coupling_order:
            comp = system.components.get(name)
            if comp is None:
                raise MasterError(f"coupling_order names {name!r}, not a component of the SSD")
            fmus[name] = UnpackedFmu(component_fmu(sc, comp, fmi_version, fmi3_dir))
            inst = make_instance(fmus[name], name, log)
            insts[name] = inst
            if not inst.instantiate():
                call = "fmi2Instantiate" if fmi_version == 2 else "fmi3InstantiateCoSimulation"
                raise MasterError(f"{name}: {call} returned NULL; log: {inst.messages()}")
            inst.setup(sc.start_time, sc.stop_time)
            apply_parameters(inst, params.get(name, {}))
        links = _links(sc, system, insts)
        for inst in insts.values():
            inst.enter_init()
        transfers = {nm: _Transfer(insts[nm], links[nm]) for nm in sc.coupling_order}
        for name in sc.coupling_order:
            transfers[name]()
        for inst in insts.values():
            inst.exit_init()

        rec_by_comp: dict[str, list[tuple[int, int]]] = {}
        for i, q in enumerate(names):
            comp_name, var = split_var(q)
            if comp_name not in insts:
                raise MasterError(f"cannot record {q}: no component {comp_name!r}")
            rec_by_comp.setdefault(comp_name, []).append((i, insts[comp_name].vr(var)))
            if not is_real(insts[comp_name].fmu.var(var)):
                raise MasterError(f"cannot record {q}: only Real signals are recorded")
        data = np.empty((n + 1, len(names)))
        time = sc.start_time + h * np.arange(n + 1)

        def sample(k: int) -> None:
            for comp_name, cols in rec_by_comp.items():
                vals = insts[comp_name].get_reals_by_vr([vr for _, vr in cols])
                for (col, _), v in zip(cols, vals):
                    data[k, col] = v

        sample(0)
        order = [(insts[nm], transfers[nm]) for nm in sc.coupling_order]
        steps = _progress(range(n), sc.id) if progress else range(n)
        for k in steps:
            t = float(time[k])
            for inst, transfer in order:
                transfer()
                inst.do_step(t, h)
            sample(k + 1)
    except Exception as e:
        errors = [str(r) for r in log.records if r.status >= 2]
        if errors:
            raise MasterError(f"{e}; FMU log: {errors[-5:]}") from e
        raise
    finally:
        for inst in insts.values():
            inst.free()
        for f in fmus.values():
            f.cleanup()
    return SimResult(
        master="fmpy",
        time=time,
        signals={q: data[:, i].copy() for i, q in enumerate(names)},
        log=list(log.records),
        notes=[] if fmi_version == 2 else
        [f"FMI 3.0 FMUs ({', '.join(f.path.name for f in fmus.values())} "
         f"from {next(iter(fmus.values())).path.parent})"],
    )
