"""Helpers for the FMI behaviour tests: initialised instances, deterministic input drives,
and a child-process entry point for calls that might crash the interpreter.

    python -m tests.fmi_support corrupt-state <fmu> <other.fmu>

prints a JSON object {variant: status} for deserialising damaged state bytes.
"""

from __future__ import annotations

import contextlib
import json
import math
import re
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from excavator_fmu.fmu import Instance, LogCollector, UnpackedFmu, status_of

H = 1e-3
Drive = dict[str, Callable[[int], float]]

# Deterministic, non-trivial inputs per input name (anything else gets 0).
_INPUTS: dict[str, Callable[[int], float]] = {
    "u": lambda k: 0.5 * math.sin(0.013 * k) + 0.1,
    "f_ext": lambda k: 20.0 * math.cos(0.007 * k),
    "x_d": lambda k: 0.01 * math.sin(0.0157 * k),
    "x_d_dot": lambda k: 0.157 * math.cos(0.0157 * k),
    "x_d_ddot": lambda k: -2.46 * math.sin(0.0157 * k),
    "x_d_dddot": lambda k: -38.7 * math.cos(0.0157 * k),
    "y": lambda k: 0.009 * math.sin(0.0157 * k - 0.05),
    "y_dot": lambda k: 0.14 * math.cos(0.0157 * k - 0.05),
    "p_load": lambda k: 1.0e5 * math.sin(0.02 * k),
}


def real_inputs(fmu: UnpackedFmu) -> list[str]:
    return [v.name for v in fmu.md.modelVariables if v.causality == "input" and v.type == "Real"]


def real_outputs(fmu: UnpackedFmu) -> list[str]:
    return [v.name for v in fmu.md.modelVariables if v.causality == "output" and v.type == "Real"]


def default_drive(fmu: UnpackedFmu) -> Drive:
    return {n: _INPUTS.get(n, lambda k: 0.0) for n in real_inputs(fmu)}


@contextlib.contextmanager
def instance(fmu: UnpackedFmu, name: str = "inst", init: bool = True,
             log: LogCollector | None = None, start: float = 0.0,
             resource_location: str | None = None) -> Iterator[Instance]:
    """An instantiated (and by default initialised) instance, freed on exit."""
    inst = Instance(fmu, name, log)
    try:
        if not inst.instantiate(resource_location=resource_location):
            raise AssertionError(f"fmi2Instantiate returned NULL: {inst.messages()}")
        if init:
            inst.setup(start)
            inst.enter_init()
            inst.exit_init()
        yield inst
    finally:
        inst.free()


def drive(inst: Instance, k0: int, n: int, inputs: Drive | None = None,
          t0: float = 0.0) -> np.ndarray:
    """Set inputs for steps k0..k0+n-1, doStep each, return the Real outputs after each step
    as an (n, outputs) array."""
    inputs = default_drive(inst.fmu) if inputs is None else inputs
    names = list(inputs)
    vrs = [inst.vr(x) for x in names]
    outs = [inst.vr(x) for x in real_outputs(inst.fmu)]
    rows = []
    for k in range(k0, k0 + n):
        if vrs:
            inst.slave.setReal(vrs, [inputs[x](k) for x in names])
        inst.do_step(t0 + k * H, H)
        rows.append(inst.slave.getReal(outs))
    return np.array(rows, dtype=float)


def names_variable(message: str, name: str) -> bool:
    """True when ``name`` occurs in ``message`` as a whole identifier (not inside a word)."""
    return re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", message) is not None


def damaged_variants(good: bytes, other: bytes) -> dict[str, bytes]:
    flipped = bytearray(good)
    flipped[0] ^= 0xFF
    return {
        "truncated_by_one": good[:-1],
        "half": good[: len(good) // 2],
        "first_8_bytes": good[:8],
        "empty": b"",
        "first_byte_flipped": bytes(flipped),
        "garbage": bytes((i * 37 + 11) % 256 for i in range(len(good))),
        "other_fmu_state": other,
    }


def _state_bytes(fmu: UnpackedFmu, steps: int) -> bytes:
    with instance(fmu, "src") as inst:
        drive(inst, 0, steps)
        s = inst.slave.getFMUstate()
        data = inst.slave.serializeFMUstate(s)
        inst.slave.freeFMUstate(s)
        return data


def corrupt_state_main(fmu_path: str, other_path: str) -> dict[str, object]:
    fmu, other = UnpackedFmu(fmu_path), UnpackedFmu(other_path)
    try:
        good = _state_bytes(fmu, 20)
        foreign = _state_bytes(other, 20)
        out: dict[str, object] = {}
        for variant, data in damaged_variants(good, foreign).items():
            with instance(fmu, "dst") as inst:
                st = status_of(lambda d=data: inst.slave.deSerializeFMUstate(d))
                drive(inst, 0, 3)  # still usable afterwards
                out[variant] = st
                out[variant + ":log"] = inst.messages(min_status=3)[-1:]
        with instance(fmu, "dst") as inst:  # the undamaged bytes do work
            out["intact"] = status_of(lambda: inst.slave.deSerializeFMUstate(good))
        return out
    finally:
        fmu.cleanup()
        other.cleanup()


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "corrupt-state":
        print(json.dumps(corrupt_state_main(sys.argv[2], sys.argv[3])))
        sys.exit(0)
    print(__doc__, file=sys.stderr)
    sys.exit(2)
