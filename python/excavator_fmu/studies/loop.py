"""One closed loop whose FMU instances live across runs: each run after the first starts with
``fmi2Reset`` on every instance, then the same set-up as ``master.run`` (setupExperiment, the
scenario's parameters and the run's overrides, initialisation, one pass of the connections)
and the same Gauss-Seidel macro steps. Only the axes' signals (and their barrier signals) are
recorded.

A study keeps one ``ReusableLoop`` per scenario in each worker (``cached_loop``), so the FMUs
are unzipped, loaded and instantiated once per worker, not once per run.
"""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
import threading
from pathlib import Path

import numpy as np

from ..fmu import Instance, LogCollector, UnpackedFmu
from ..master import MasterError, _Link, _links, _Transfer, apply_parameters, recorded_signals
from ..result import SimResult
from ..scenario import ParamValue, Scenario, load_scenario, split_var
from ..ssp import effective_parameters, read_ssp

Overrides = dict[str, dict[str, ParamValue]]


class ReusableLoop:
    def __init__(self, sc: Scenario) -> None:
        self.sc = sc
        self._tmp = tempfile.mkdtemp(prefix=f"study-{sc.id}-")
        self.log = LogCollector()
        self.fmus: dict[str, UnpackedFmu] = {}
        self.insts: dict[str, Instance] = {}
        self.runs = 0
        try:
            system = read_ssp(sc.ssp, Path(self._tmp))
            self.params = effective_parameters(sc, system)
            for name in sc.coupling_order:
                self.fmus[name] = UnpackedFmu(system.components[name].fmu_path)
                inst = Instance(self.fmus[name], name, self.log)
                self.insts[name] = inst
                if not inst.instantiate(logging_on=False):
                    raise MasterError(f"{name}: fmi2Instantiate returned NULL")
            self.links: dict[str, list[_Link]] = _links(sc, system, self.insts)
            self.transfers = {nm: _Transfer(self.insts[nm], self.links[nm])
                              for nm in sc.coupling_order}
        except Exception:
            self.close()
            raise
        self.names = recorded_signals(sc)
        self._rec = [(self.insts[c].slave, self.insts[c].vr(v))
                     for c, v in map(split_var, self.names)]

    def run(self, overrides: Overrides | None = None) -> SimResult:
        """One run from the initial state with ``overrides`` (component -> variable -> value)
        on top of the scenario's parameters."""
        sc = self.sc
        if self.runs:
            for inst in self.insts.values():
                inst.slave.reset()
                inst.initialized = False
        self.runs += 1
        self.log.clear()
        for name in sc.coupling_order:
            inst = self.insts[name]
            inst.setup(sc.start_time, sc.stop_time)
            values = dict(self.params.get(name, {}))
            values.update((overrides or {}).get(name, {}))
            apply_parameters(inst, values)
        for inst in self.insts.values():
            inst.enter_init()
        for name in sc.coupling_order:
            self.transfers[name]()
        for inst in self.insts.values():
            inst.exit_init()
        n, h = sc.n_steps, sc.step
        time = sc.start_time + h * np.arange(n + 1)
        data = np.empty((n + 1, len(self.names)))
        rec = self._rec

        def sample(k: int) -> None:
            for col, (slave, vr) in enumerate(rec):
                data[k, col] = slave.getReal([vr])[0]

        sample(0)
        order = [(self.insts[nm], self.transfers[nm]) for nm in sc.coupling_order]
        for k in range(n):
            t = float(time[k])
            for inst, transfer in order:
                transfer()
                inst.do_step(t, h)
            sample(k + 1)
        return SimResult(master="fmpy-reuse", time=time,
                         signals={q: data[:, i].copy() for i, q in enumerate(self.names)})

    def close(self) -> None:
        for inst in self.insts.values():
            inst.free()
        self.insts.clear()
        for f in self.fmus.values():
            f.cleanup()
        self.fmus.clear()
        shutil.rmtree(self._tmp, ignore_errors=True)


_cache: dict[tuple[int, int, str], ReusableLoop] = {}
_lock = threading.Lock()


def cached_loop(scenario_json: str) -> ReusableLoop:
    """This process's and thread's loop for the scenario (created on first use)."""
    key = (os.getpid(), threading.get_ident(), scenario_json)
    with _lock:
        loop = _cache.get(key)
    if loop is None:
        loop = ReusableLoop(load_scenario(scenario_json))
        with _lock:
            _cache[key] = loop
    return loop


def drop_loop(scenario_json: str) -> None:
    """Free this thread's loop for the scenario (after a failed run: the next run starts
    from a fresh instance instead of resetting one in an error state)."""
    key = (os.getpid(), threading.get_ident(), scenario_json)
    with _lock:
        loop = _cache.pop(key, None)
    if loop is not None:
        loop.close()


@atexit.register
def _close_all() -> None:
    with _lock:
        loops = list(_cache.values())
        _cache.clear()
    for loop in loops:
        loop.close()
