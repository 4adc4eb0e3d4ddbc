"""Which outputs an input reaches without a step, measured through the C API (fmpy).

    python -m tests.interop_probe [dist]

prints, per FMU, the measured input dependencies at a communication point (after
initialisation and a few steps) and in initialisation mode, with the declared ones where they
differ. ``measure`` and ``declared`` are what tests/test_interop.py compares.

The probe values are those the packager uses to find the initialisation dependencies
(fmu_core::describe::initial_input_dependencies) and others beyond them, so that a dependency
the packager's values miss (a threshold, a switch) shows up as a mismatch.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

from tests.fmi_support import instance
from excavator_fmu.fmu import UnpackedFmu


@dataclass
class Deps:
    """output name -> input names, at a communication point (step) and in initialisation."""
    step: dict[str, set[str]] = field(default_factory=dict)
    init: dict[str, set[str]] = field(default_factory=dict)


def inputs_of(f: UnpackedFmu) -> list:
    return [v for v in f.md.modelVariables if v.causality == "input"]


def outputs_of(f: UnpackedFmu) -> list[str]:
    return [v.name for v in f.md.modelVariables if v.causality == "output"]


def probe_values(v, current: float) -> list[float]:
    """Changed values inside the declared range: the packager's points
    (fmu_core::describe::probe_points: across the whole range of a bounded input, around the
    start of an unbounded one) and, beyond them, values the packager never tries."""
    if v.type != "Real":
        raise AssertionError(f"{v.name}: only Real inputs are probed (type {v.type})")
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    scale = float(v.nominal) if v.nominal is not None else max(abs(current), 1.0)
    packager = [current + s * f * scale for f in (0.03, 0.1, 0.21, 0.37, 0.6, 0.9, 1.7)
                for s in (1, -1)]
    beyond = [current + f * scale for f in (0.13, -0.29, 0.47, -0.77)]
    cands = packager + beyond
    if math.isfinite(lo) and math.isfinite(hi):
        cands += [lo + f * (hi - lo) for f in (0.02, 0.13, 0.25, 0.37, 0.5, 0.61, 0.75, 0.89, 0.98)]
        cands += [lo + f * (hi - lo) for f in (0.3, 0.8, 0.45, 0.7)]  # beyond
    out = []
    for c in cands:
        c = min(max(c, lo), hi)
        if c != current and c not in out:
            out.append(c)
    return out


def _read(inst, names: list[str]) -> list:
    return [inst.get(n) for n in names]


def _changes(inst, v, outputs: list[str]) -> set[str]:
    """Outputs that differ from their value before ``v`` was set, for any probe value; the
    input is set back afterwards (and the outputs must return)."""
    base = _read(inst, outputs)
    x0 = inst.get(v.name)
    hit: set[str] = set()
    for x in probe_values(v, x0):
        inst.set(v.name, x)
        hit |= {o for o, a, b in zip(outputs, base, _read(inst, outputs)) if a != b}
    inst.set(v.name, x0)
    back = _read(inst, outputs)
    assert back == base, f"{v.name} set back: outputs did not return ({base} -> {back})"
    return hit


def measure(f: UnpackedFmu, steps: int = 3) -> Deps:
    outputs = outputs_of(f)
    m = Deps({o: set() for o in outputs}, {o: set() for o in outputs})
    h = float(f.md.defaultExperiment.stepSize) if f.md.defaultExperiment else 1e-3
    with instance(f, init=False) as inst:
        inst.setup(0.0)
        inst.enter_init()
        for v in inputs_of(f):
            for o in _changes(inst, v, outputs):
                m.init[o].add(v.name)
        inst.exit_init()
        for k in range(steps):
            inst.do_step(k * h, h)
        for v in inputs_of(f):
            for o in _changes(inst, v, outputs):
                m.step[o].add(v.name)
    return m


def declared(f: UnpackedFmu) -> Deps:
    """The declared input dependencies of the outputs (a missing attribute, which means
    "all knowns", is returned as None)."""
    inputs = {v.name for v in inputs_of(f)}
    m = Deps()
    for target, unknowns in ((m.step, f.md.outputs), (m.init, f.md.initialUnknowns)):
        for u in unknowns:
            if u.variable.causality != "output":
                continue
            deps = u.dependencies
            target[u.variable.name] = (None if deps is None
                                       else {d.name for d in deps if d.name in inputs})
    return m


def main(argv: list[str]) -> int:
    dist = Path(argv[1]) if len(argv) > 1 else Path("dist")
    for p in sorted(dist.glob("*.fmu")):
        f = UnpackedFmu(p)
        try:
            got, want = measure(f), declared(f)
            for mode in ("step", "init"):
                g, w = getattr(got, mode), getattr(want, mode)
                for o in g:
                    d = w.get(o)
                    flag = "" if g[o] == d else f"   <-- declared {sorted(d) if d else d}"
                    if g[o] or flag:
                        print(f"{p.stem:24s} {mode:4s} {o:14s} {sorted(g[o])}{flag}")
        finally:
            f.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
