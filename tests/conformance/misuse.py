"""The misuse matrix of one FMU: every FMI 2.0 common and co-simulation function, called in
every state of the co-simulation state machine that the FMU can be brought into, with valid
arguments and with NULL pointers, zero-length arrays, unknown and wrong-type value references,
bad values and bogus FMU states. Run as a child process (a crash must not take pytest down):

    python -m tests.conformance.misuse dist/servo002.fmu [--progress FILE]

prints one JSON object: the states reached (and how), the cases tried per category, and every
case whose result differs from the expected one. ``--progress`` names a file that gets the
current case before it runs, so that the parent can name the case of a crash.

Expected results
----------------
The allowed states per function are the table of the FMI 2.0 standard, section 4.2.4 ("State
Machine of Calling Sequence from Master to Slave"); it is written out in ``ALLOWED`` below. In a
state the table does not allow, a call must return fmi2Error, log an fmi2Error message naming the
function, and change nothing. In an allowed state the expected status is the function's own
(e.g. fmi2Discard from fmi2GetIntegerStatus: FMI 2.0 defines no Integer status kind). Every
fmi2Error and fmi2Discard must come with a log message from that instance (except calls with a
NULL component: there is no instance to log through). "Changes nothing" is checked twice: the
machine state is the same afterwards (probed with fmi2CancelStep, illegal in every reachable
state, whose message names the state, cross-checked with the allowed-set signature of
fmi2GetRealStatus / fmi2SetReal / fmi2GetReal with nvr = 0), and every variable reads back the
same bits where the state allows reading.

States
------
instantiated, initializationMode, stepComplete and terminated are reached by the normal calls.
stepFailed needs an fmi2Discard from fmi2DoStep, error an fmi2Error from it: both are searched
for with extreme inputs (every sign pattern of the Real inputs at their declared bounds, else
+-1e308) and extreme parameters (one at a time at its bounds). A model that never discards has
no stepFailed column (counted as skipped). When no model fault gives fmi2Error, the error state
is reached by restoring an FMU state whose serialized machine state was rewritten to Error with
a valid checksum (route "forged state"): the layer's own format, documented in
``fmu-core/src/state.rs``. stepInProgress and stepCanceled do not exist for these FMUs (steps
never run asynchronously) and fatal needs a panic inside the model, which no shipped model has:
those are counted as not reachable.
"""

from __future__ import annotations

import argparse
import ctypes as C
import hashlib
import json
import math
import re
import shutil
import sys
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from .ffi import (
    DISCARD, DO_STEP_STATUS, ERROR, LAST_SUCCESSFUL_TIME, MODEL_EXCHANGE, OK, WARNING,
    PENDING_STATUS, PROTOTYPES, STATUS_NAMES, TERMINATED, Fmu, Instance, Library, Variable,
    ints, reals, unpack, vrs,
)

H = 1e-3

INST, INIT, COMPLETE, IN_PROGRESS, FAILED, CANCELED, TERM, ERR, FATAL = STATES = (
    "instantiated", "initializationMode", "stepComplete", "stepInProgress", "stepFailed",
    "stepCanceled", "terminated", "error", "fatal")
# The layer's names (instance.rs, MachineState) for the probe.
RUST_NAMES = dict(zip(("Instantiated", "InitializationMode", "StepComplete", "StepInProgress",
                       "StepFailed", "StepCanceled", "Terminated", "Error", "Fatal"), STATES))

# FMI 2.0, section 4.2.4, the table of allowed calls per state (co-simulation). fmi2Instantiate
# is called in the start state only and is listed apart; fmi2GetTypesPlatform and
# fmi2GetVersion take no instance and may be called at any time.
_ANY = set(STATES)
_ALIVE = {INST, INIT, COMPLETE, FAILED, CANCELED, TERM, ERR}  # free, reset, FMU states
_READ = {INIT, COMPLETE, FAILED, CANCELED, TERM, ERR}  # fmi2Get*, directional derivatives
ALLOWED: dict[str, set[str]] = {
    "fmi2GetTypesPlatform": _ANY,
    "fmi2GetVersion": _ANY,
    "fmi2SetDebugLogging": _ANY - {FATAL},
    "fmi2FreeInstance": _ALIVE,
    "fmi2SetupExperiment": {INST},
    "fmi2EnterInitializationMode": {INST},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {COMPLETE, FAILED},
    "fmi2Reset": _ALIVE,
    **{f"fmi2Get{t}": _READ for t in ("Real", "Integer", "Boolean", "String")},
    **{f"fmi2Set{t}": {INST, INIT, COMPLETE} for t in ("Real", "Integer", "Boolean", "String")},
    **{f: _ALIVE for f in ("fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
                           "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
                           "fmi2DeSerializeFMUstate")},
    "fmi2GetDirectionalDerivative": _READ,
    "fmi2SetRealInputDerivatives": {INST, INIT, COMPLETE},
    "fmi2GetRealOutputDerivatives": {COMPLETE, FAILED, CANCELED, TERM, ERR},
    "fmi2DoStep": {COMPLETE},
    "fmi2CancelStep": {IN_PROGRESS},
    **{f"fmi2Get{t}Status": {COMPLETE, IN_PROGRESS, FAILED, TERM}
       for t in ("", "Real", "Integer", "Boolean", "String")},
}
FUNCTIONS = [f for f in PROTOTYPES if f != "fmi2Instantiate"]
assert set(ALLOWED) == set(FUNCTIONS) and len(FUNCTIONS) == 33


# --------------------------------------------------------------------------------------------
# Reaching the states

@dataclass
class Recipe:
    """Values that make the first fmi2DoStep(0, H) fail: parameters set before initialisation,
    inputs set after."""

    params: list[tuple[Variable, float]]
    inputs: list[tuple[Variable, float]]

    def describe(self) -> str:
        parts = [f"{v.name}={x:g}" for v, x in self.params + self.inputs]
        return ", ".join(parts)


def _set_real(inst: Instance, v: Variable, x: float) -> int:
    return inst.lib.fmi2SetReal(inst.c, vrs([v.vr]), 1, reals([x]))


def _init(inst: Instance) -> bool:
    lib = inst.lib
    return (lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) == OK
            and lib.fmi2EnterInitializationMode(inst.c) == OK
            and lib.fmi2ExitInitializationMode(inst.c) == OK)


def _try_recipe(lib: Library, r: Recipe) -> int | None:
    inst = Instance(lib, b"search")
    try:
        if not inst.c or any(_set_real(inst, v, x) != OK for v, x in r.params):
            return None
        if not _init(inst) or any(_set_real(inst, v, x) != OK for v, x in r.inputs):
            return None
        return lib.fmi2DoStep(inst.c, 0.0, H, 1)
    finally:
        inst.free()


def _extremes(v: Variable) -> tuple[float, float]:
    hi = v.max if v.max is not None and math.isfinite(v.max) else 1e308
    lo = v.min if v.min is not None and math.isfinite(v.min) else -1e308
    return lo, hi


def search_faults(lib: Library) -> dict[str, Recipe]:
    """Recipes for fmi2Discard ("stepFailed") and fmi2Error ("error") from fmi2DoStep."""
    fmu = lib.fmu
    found: dict[str, Recipe] = {}
    inputs = [v for v in fmu.by_type("Real") if v.causality == "input"][:8]
    candidates: list[Recipe] = []
    for mask in range(2 ** len(inputs)):
        vals = [(v, _extremes(v)[(mask >> i) & 1]) for i, v in enumerate(inputs)]
        candidates.append(Recipe([], vals))
    for v in fmu.by_type("Real"):
        if v.causality == "parameter":
            for x in _extremes(v)[::-1]:
                candidates.append(Recipe([(v, x)], []))
    for r in candidates:
        st = _try_recipe(lib, r)
        key = {DISCARD: FAILED, ERROR: ERR}.get(st)  # type: ignore[arg-type]
        if key and key not in found:
            found[key] = r
        if len(found) == 2:
            break
    return found


def forge_error_state(inst: Instance) -> bool:
    """Brings a stepComplete instance into the error state through its own FMU-state format:
    serialize, rewrite the machine state (the first payload byte, postcard's variant index of
    MachineState: StepComplete = 2 -> Error = 7), fix the payload checksum, deserialize, set."""
    lib, c = inst.lib, inst.c
    s = C.c_void_p()
    if lib.fmi2GetFMUstate(c, C.byref(s)) != OK:
        return False
    try:
        n = C.c_size_t()
        if lib.fmi2SerializedFMUstateSize(c, s, C.byref(n)) != OK:
            return False
        buf = (C.c_char * n.value)()
        if lib.fmi2SerializeFMUstate(c, s, buf, n.value) != OK:
            return False
        data = bytes(buf)
        header, payload = data[:28], data[28:-8]
        if header[:8] != b"HXFMUST\0" or payload[:1] != b"\x02":
            return False
        payload = b"\x07" + payload[1:]
        forged = header + payload + hashlib.sha256(payload).digest()[:8]
        f = C.c_void_p()
        fb = (C.c_char * len(forged)).from_buffer_copy(forged)
        if lib.fmi2DeSerializeFMUstate(c, fb, len(forged), C.byref(f)) != OK:
            return False
        ok = lib.fmi2SetFMUstate(c, f) == OK
        lib.fmi2FreeFMUstate(c, C.byref(f))
        return ok
    finally:
        lib.fmi2FreeFMUstate(c, C.byref(s))


class States:
    """Builds fresh instances in a given state."""

    def __init__(self, lib: Library) -> None:
        self.lib = lib
        self.recipes = search_faults(lib)
        self.routes: dict[str, str] = {
            INST: "fmi2Instantiate",
            INIT: "fmi2SetupExperiment, fmi2EnterInitializationMode",
            COMPLETE: "fmi2ExitInitializationMode",
            TERM: "fmi2Terminate after fmi2ExitInitializationMode",
        }
        if FAILED in self.recipes:
            self.routes[FAILED] = f"fmi2DoStep returned fmi2Discard ({self.recipes[FAILED].describe()})"
        if ERR in self.recipes:
            self.routes[ERR] = f"fmi2DoStep returned fmi2Error ({self.recipes[ERR].describe()})"
        else:
            probe = self.make(COMPLETE)
            try:
                if probe is not None and forge_error_state(probe):
                    self.routes[ERR] = "forged state (no model fault gives fmi2Error)"
            finally:
                if probe is not None:
                    probe.free()
        self.unreachable = {
            IN_PROGRESS: "steps never run asynchronously (no fmi2Pending)",
            CANCELED: "steps never run asynchronously (nothing to cancel)",
            FATAL: "needs a panic inside the model; no shipped model panics",
        }
        if FAILED not in self.routes:
            self.unreachable[FAILED] = "no extreme input or parameter makes fmi2DoStep discard"
        if ERR not in self.routes:
            self.unreachable[ERR] = "no fault and no forged state reaches the error state"

    def reachable(self) -> list[str]:
        return [s for s in STATES if s in self.routes]

    def make(self, state: str, name: bytes = b"inst") -> Instance | None:
        lib = self.lib
        inst = Instance(lib, name)
        if not inst.c:
            return None
        ok = True
        recipe = self.recipes.get(state) if state in (FAILED, ERR) else None
        if recipe is not None:
            ok = all(_set_real(inst, v, x) == OK for v, x in recipe.params)
        if state != INST:
            ok = ok and lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) == OK
            ok = ok and lib.fmi2EnterInitializationMode(inst.c) == OK
        if state not in (INST, INIT):
            ok = ok and lib.fmi2ExitInitializationMode(inst.c) == OK
        if state == TERM:
            ok = ok and lib.fmi2Terminate(inst.c) == OK
        if recipe is not None:
            ok = ok and all(_set_real(inst, v, x) == OK for v, x in recipe.inputs)
            want = DISCARD if state == FAILED else ERROR
            ok = ok and lib.fmi2DoStep(inst.c, 0.0, H, 1) == want
        elif state == ERR:
            ok = ok and forge_error_state(inst)
        inst.take_log()
        if not ok or probe_state(inst) != state:
            inst.free()
            raise RuntimeError(f"{lib.fmu.identifier}: could not reach {state}")
        return inst


def probe_state(inst: Instance) -> str:
    """The machine state, without changing it (see the module documentation)."""
    lib, c = inst.lib, inst.c
    saved = inst.take_log()
    lib.fmi2CancelStep(c)
    named = None
    for r in inst.take_log():
        m = re.search(r"not allowed in state (\w+)", r.message)
        if m:
            named = RUST_NAMES.get(m.group(1))
    t = C.c_double()
    sig = (lib.fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, C.byref(t)) == OK,
           lib.fmi2SetReal(c, None, 0, None) == OK,
           lib.fmi2GetReal(c, None, 0, None) == OK)
    inst.take_log()
    by_sig = {(False, True, False): {INST}, (False, True, True): {INIT},
              (True, True, True): {COMPLETE}, (True, False, True): {FAILED, TERM},
              (False, False, True): {ERR}, (False, False, False): {FATAL}}.get(sig, set())
    _restore_log(inst, saved)
    if named is not None and named in by_sig:
        return named
    return f"inconsistent(named={named}, signature={sig})"


def _restore_log(inst: Instance, records: list) -> None:
    """Puts back what the instance had logged before a probe (the probe's own messages are
    dropped)."""
    from . import ffi

    ffi._LOGS[inst.env] = records + ffi._LOGS.get(inst.env, [])


def snapshot(inst: Instance, fmu: Fmu) -> tuple:
    """Every variable's value, bit for bit (only where the state allows fmi2Get*)."""
    lib, c = inst.lib, inst.c
    out: list[object] = []
    for kind, arr, conv in (("Real", C.c_double, struct_bits),
                            ("Integer", C.c_int, int), ("Boolean", C.c_int, int)):
        vs = [v.vr for v in fmu.variables if v.type == kind
              or (kind == "Integer" and v.type == "Enumeration")]
        if vs:
            buf = (arr * len(vs))()
            st = {"Real": lib.fmi2GetReal, "Integer": lib.fmi2GetInteger,
                  "Boolean": lib.fmi2GetBoolean}[kind](c, vrs(vs), len(vs), buf)
            out.append((kind, st, [conv(x) for x in buf]))
    vs = [v.vr for v in fmu.variables if v.type == "String"]
    if vs:
        buf = (C.c_char_p * len(vs))()
        st = lib.fmi2GetString(c, vrs(vs), len(vs), buf)
        out.append(("String", st, [x for x in buf]))
    inst.take_log()
    return tuple(out)


def struct_bits(x: float) -> int:
    return C.c_uint64.from_buffer(C.c_double(x)).value


# --------------------------------------------------------------------------------------------
# The cases

@dataclass
class Outcome:
    """What a case observed: the status (None for void functions), whether its own checks of
    outputs held, the state it should leave (None: unchanged), and a note for failures."""

    status: int | None
    check: bool = True
    post: str | None = None
    note: str = ""


@dataclass
class Case:
    function: str
    variant: str
    category: str
    run: Callable[["Ctx"], Outcome]
    # Status expected in an allowed state; None for void functions.
    expect: int | None = OK
    # Only where a variable of the needed kind exists (else the case is skipped).
    needs: Callable[[Fmu, str], bool] | None = None


@dataclass
class Ctx:
    lib: Library
    fmu: Fmu
    inst: Instance
    state: str
    states: States


def _settable(fmu: Fmu, kind: str, state: str) -> Variable | None:
    """A variable of ``kind`` the master may set in ``state`` (input or tunable parameter; in
    instantiated and initialisation mode also fixed parameters), with a start value."""
    kinds = {kind, "Enumeration"} if kind == "Integer" else {kind}
    for v in fmu.variables:
        if v.type not in kinds or v.start is None:
            continue
        if v.causality == "input" or (v.causality == "parameter" and v.variability == "tunable"):
            return v
        if v.causality == "parameter" and state in (INST, INIT):
            return v
    return None


def _of(fmu: Fmu, kind: str) -> Variable | None:
    kinds = {kind, "Enumeration"} if kind == "Integer" else {kind}
    return next((v for v in fmu.variables if v.type in kinds), None)


def _other_kind(fmu: Fmu, kind: str) -> Variable | None:
    kinds = {kind, "Enumeration"} if kind == "Integer" else {kind}
    return next((v for v in fmu.variables if v.type not in kinds), None)


def _unknown_vr(fmu: Fmu) -> int:
    return max(v.vr for v in fmu.variables) + 1000


def _start_value(v: Variable) -> object:
    if v.type == "Real":
        return float(v.start or 0.0)
    if v.type in ("Integer", "Enumeration"):
        return int(v.start or 0)
    if v.type == "Boolean":
        return 1 if (v.start or "false").lower() in ("true", "1") else 0
    return (v.start or "").encode()


def _value_array(kind: str, values: list[object]) -> C.Array:
    if kind == "Real":
        return reals(values)  # type: ignore[arg-type]
    if kind in ("Integer", "Boolean"):
        return ints(values)  # type: ignore[arg-type]
    return (C.c_char_p * max(1, len(values)))(*values)


def _out_array(kind: str, n: int) -> C.Array:
    return {"Real": C.c_double, "Integer": C.c_int, "Boolean": C.c_int,
            "String": C.c_char_p}[kind] * max(1, n)


def getter_cases(kind: str) -> list[Case]:
    fn = f"fmi2Get{kind}"

    def call(ctx: Ctx, refs: list[int] | None, n: int, out: bool = True) -> int:
        buf = _out_array(kind, n)() if out else None
        return getattr(ctx.lib, fn)(ctx.inst.c, None if refs is None else vrs(refs), n, buf)

    def valid(ctx: Ctx) -> Outcome:
        vs = [v.vr for v in ctx.fmu.variables if v.type == kind
              or (kind == "Integer" and v.type == "Enumeration")]
        return Outcome(call(ctx, vs, len(vs)))

    has = lambda f, s: _of(f, kind) is not None  # noqa: E731
    other = lambda f, s: _other_kind(f, kind) is not None  # noqa: E731
    return [
        Case(fn, "every variable of the type", "state machine", valid, OK, has),
        Case(fn, "nvr = 0, NULL arrays", "zero-length arrays",
             lambda ctx: Outcome(call(ctx, None, 0, out=False)), OK),
        Case(fn, "NULL vr array, nvr = 1", "NULL pointers",
             lambda ctx: Outcome(call(ctx, None, 1)), ERROR),
        Case(fn, "NULL value array, nvr = 1", "NULL pointers",
             lambda ctx: Outcome(call(ctx, [_of(ctx.fmu, kind).vr], 1, out=False)), ERROR, has),
        Case(fn, "unknown value reference", "unknown value references",
             lambda ctx: Outcome(call(ctx, [_unknown_vr(ctx.fmu)], 1)), ERROR),
        Case(fn, "value reference 2^32-1", "unknown value references",
             lambda ctx: Outcome(call(ctx, [2**32 - 1], 1)), ERROR),
        Case(fn, "value reference of another type", "wrong-type value references",
             lambda ctx: Outcome(call(ctx, [_other_kind(ctx.fmu, kind).vr], 1)), ERROR, other),
    ]


def setter_cases(kind: str) -> list[Case]:
    fn = f"fmi2Set{kind}"

    def call(ctx: Ctx, refs: list[int] | None, n: int, values: list[object] | None) -> int:
        vals = None if values is None else _value_array(kind, values)
        return getattr(ctx.lib, fn)(ctx.inst.c, None if refs is None else vrs(refs), n, vals)

    def settable(ctx: Ctx) -> Variable:
        # In a state that does not allow setting, any variable of the kind will do.
        return _settable(ctx.fmu, kind, ctx.state) or _of(ctx.fmu, kind)  # type: ignore[return-value]

    def valid(ctx: Ctx) -> Outcome:
        v = settable(ctx)
        return Outcome(call(ctx, [v.vr], 1, [_start_value(v)]))

    def has_settable(f: Fmu, s: str) -> bool:
        return _settable(f, kind, s if s in (INST, INIT, COMPLETE) else COMPLETE) is not None

    def not_settable(f: Fmu) -> Variable | None:
        return next((v for v in f.variables if v.type == kind and v.causality in
                     ("output", "calculatedParameter", "independent")), None)

    has = lambda f, s: _of(f, kind) is not None  # noqa: E731
    other = lambda f, s: _other_kind(f, kind) is not None  # noqa: E731
    cases = [
        Case(fn, "a settable variable to its start value", "state machine", valid, OK,
             has_settable),
        Case(fn, "nvr = 0, NULL arrays", "zero-length arrays",
             lambda ctx: Outcome(call(ctx, None, 0, None)), OK),
        Case(fn, "NULL vr array, nvr = 1", "NULL pointers",
             lambda ctx: Outcome(call(ctx, None, 1, [_start_value(settable(ctx))])), ERROR,
             has),
        Case(fn, "NULL value array, nvr = 1", "NULL pointers",
             lambda ctx: Outcome(call(ctx, [settable(ctx).vr], 1, None)), ERROR, has),
        Case(fn, "unknown value reference", "unknown value references",
             lambda ctx: Outcome(call(ctx, [_unknown_vr(ctx.fmu)], 1,
                                      [_start_value(settable(ctx))])), ERROR, has),
        Case(fn, "value reference of another type", "wrong-type value references",
             lambda ctx: Outcome(call(ctx, [_other_kind(ctx.fmu, kind).vr], 1,
                                      [_start_value(settable(ctx))])), ERROR,
             lambda f, s: has(f, s) and other(f, s)),
        Case(fn, "an output (not settable)", "bad values",
             lambda ctx: Outcome(call(ctx, [not_settable(ctx.fmu).vr], 1,
                                      [_start_value(settable(ctx))])), ERROR,
             lambda f, s: has(f, s) and not_settable(f) is not None),
    ]
    if kind == "Real":
        def bounded(f: Fmu, causality: str = "parameter") -> Variable | None:
            return next((v for v in f.variables if v.type == "Real" and v.max is not None
                         and v.causality == causality and v.start is not None), None)

        def clamped(ctx: Ctx) -> Outcome:
            """An input past its max is stored clamped to it (fmi2Warning): read back where
            the state allows reading."""
            v = bounded(ctx.fmu, "input")
            st = call(ctx, [v.vr], 1, [2 * abs(v.max) + 1.0])
            if st != WARNING or ctx.state not in _READ:
                return Outcome(st)
            buf = (C.c_double * 1)()
            got = ctx.lib.fmi2GetReal(ctx.inst.c, vrs([v.vr]), 1, buf)
            ctx.inst.take_log()
            return Outcome(st, check=(got == OK and buf[0] == v.max),
                           note=f"{v.name} read back {buf[0]}, max {v.max}")
        for label, x in (("NaN", math.nan), ("+inf", math.inf), ("-inf", -math.inf)):
            cases.append(Case(fn, f"{label} into a settable variable", "bad values",
                              lambda ctx, x=x: Outcome(call(ctx, [settable(ctx).vr], 1, [x])),
                              ERROR, has))
        cases.append(Case(fn, "a parameter above its declared max", "bad values",
                          lambda ctx: Outcome(call(ctx, [bounded(ctx.fmu).vr], 1,
                                                   [2 * abs(bounded(ctx.fmu).max) + 1.0])),
                          ERROR, lambda f, s: bounded(f) is not None))
        cases.append(Case(fn, "an input above its declared max (clamped, fmi2Warning)",
                          "bad values", clamped, WARNING,
                          lambda f, s: bounded(f, "input") is not None))
        cases.append(Case(fn, "two values, the second NaN (rolled back whole)", "bad values",
                          lambda ctx: Outcome(call(ctx, [settable(ctx).vr, settable(ctx).vr], 2,
                                                   [_start_value(settable(ctx)), math.nan])),
                          ERROR, has))
    if kind == "String":
        cases.append(Case(fn, "NULL string element", "NULL pointers",
                          lambda ctx: Outcome(call(ctx, [settable(ctx).vr], 1, [None])),
                          ERROR, has))
    return cases


def _new_state(ctx: Ctx) -> C.c_void_p:
    s = C.c_void_p()
    if ctx.lib.fmi2GetFMUstate(ctx.inst.c, C.byref(s)) != OK:
        raise RuntimeError("fmi2GetFMUstate failed where it is allowed")
    return s


def _bytes_of(ctx: Ctx, s: C.c_void_p) -> bytes:
    n = C.c_size_t()
    ctx.lib.fmi2SerializedFMUstateSize(ctx.inst.c, s, C.byref(n))
    buf = (C.c_char * n.value)()
    ctx.lib.fmi2SerializeFMUstate(ctx.inst.c, s, buf, n.value)
    return bytes(buf)


# A readable block of zeros: a non-NULL pointer that is no FMU state and no instance. The layer
# must recognise both without dereferencing it as one (states are looked up in a registry,
# instances carry a tag in their first word).
_BOGUS = (C.c_uint64 * 64)()
BOGUS = C.cast(_BOGUS, C.c_void_p)


def state_cases() -> list[Case]:
    cases: list[Case] = []

    def get_valid(ctx: Ctx) -> Outcome:
        s = C.c_void_p()
        st = ctx.lib.fmi2GetFMUstate(ctx.inst.c, C.byref(s))
        return Outcome(st, st != OK or bool(s.value))

    def get_bogus_target(ctx: Ctx) -> Outcome:
        s = C.c_void_p(BOGUS.value)
        return Outcome(ctx.lib.fmi2GetFMUstate(ctx.inst.c, C.byref(s)))

    cases += [
        Case("fmi2GetFMUstate", "valid", "state machine", get_valid, OK),
        Case("fmi2GetFMUstate", "NULL out-pointer", "NULL pointers",
             lambda ctx: Outcome(ctx.lib.fmi2GetFMUstate(ctx.inst.c, None)), ERROR),
        Case("fmi2GetFMUstate", "out-pointer holding a bogus state", "bad FMU states",
             get_bogus_target, ERROR),
    ]

    def set_valid(ctx: Ctx) -> Outcome:
        allowed = ctx.state in ALLOWED["fmi2GetFMUstate"]
        s = _new_state(ctx) if allowed else C.c_void_p(BOGUS.value)
        return Outcome(ctx.lib.fmi2SetFMUstate(ctx.inst.c, s))

    def set_foreign(ctx: Ctx) -> Outcome:
        other = ctx.states.make(COMPLETE, b"other")
        try:
            s = C.c_void_p()
            other.lib.fmi2GetFMUstate(other.c, C.byref(s))
            return Outcome(ctx.lib.fmi2SetFMUstate(ctx.inst.c, s))
        finally:
            other.free()

    cases += [
        Case("fmi2SetFMUstate", "a state of this instance", "state machine", set_valid, OK),
        Case("fmi2SetFMUstate", "NULL state", "NULL pointers",
             lambda ctx: Outcome(ctx.lib.fmi2SetFMUstate(ctx.inst.c, None)), ERROR),
        Case("fmi2SetFMUstate", "bogus state pointer", "bad FMU states",
             lambda ctx: Outcome(ctx.lib.fmi2SetFMUstate(ctx.inst.c, BOGUS)), ERROR),
        Case("fmi2SetFMUstate", "a state of another instance", "bad FMU states", set_foreign,
             ERROR),
    ]

    def free_valid(ctx: Ctx) -> Outcome:
        allowed = ctx.state in ALLOWED["fmi2GetFMUstate"]
        s = _new_state(ctx) if allowed else C.c_void_p(BOGUS.value)
        st = ctx.lib.fmi2FreeFMUstate(ctx.inst.c, C.byref(s))
        return Outcome(st, st != OK or s.value is None)

    def free_null_state(ctx: Ctx) -> Outcome:
        s = C.c_void_p()
        return Outcome(ctx.lib.fmi2FreeFMUstate(ctx.inst.c, C.byref(s)))

    def free_twice(ctx: Ctx) -> Outcome:
        s = _new_state(ctx)
        copy = C.c_void_p(s.value)
        ctx.lib.fmi2FreeFMUstate(ctx.inst.c, C.byref(s))
        ctx.inst.take_log()
        return Outcome(ctx.lib.fmi2FreeFMUstate(ctx.inst.c, C.byref(copy)))

    cases += [
        Case("fmi2FreeFMUstate", "a state of this instance", "state machine", free_valid, OK),
        Case("fmi2FreeFMUstate", "NULL pointer to the state", "NULL pointers",
             lambda ctx: Outcome(ctx.lib.fmi2FreeFMUstate(ctx.inst.c, None)), ERROR),
        Case("fmi2FreeFMUstate", "pointer to a NULL state (nothing to free)", "NULL pointers",
             free_null_state, OK),
        Case("fmi2FreeFMUstate", "bogus state pointer", "bad FMU states",
             lambda ctx: Outcome(ctx.lib.fmi2FreeFMUstate(ctx.inst.c,
                                                          C.byref(C.c_void_p(BOGUS.value)))),
             ERROR),
        Case("fmi2FreeFMUstate", "the same state freed twice", "bad FMU states", free_twice,
             ERROR, lambda f, s: s in ALLOWED["fmi2GetFMUstate"]),
    ]

    def size_valid(ctx: Ctx) -> Outcome:
        allowed = ctx.state in ALLOWED["fmi2GetFMUstate"]
        s = _new_state(ctx) if allowed else C.c_void_p(BOGUS.value)
        n = C.c_size_t(0)
        st = ctx.lib.fmi2SerializedFMUstateSize(ctx.inst.c, s, C.byref(n))
        return Outcome(st, st != OK or n.value > 36)

    def size_null_out(ctx: Ctx) -> Outcome:
        s = _new_state(ctx) if ctx.state in ALLOWED["fmi2GetFMUstate"] else BOGUS
        return Outcome(ctx.lib.fmi2SerializedFMUstateSize(ctx.inst.c, s, None))

    cases += [
        Case("fmi2SerializedFMUstateSize", "valid", "state machine", size_valid, OK),
        Case("fmi2SerializedFMUstateSize", "NULL size pointer", "NULL pointers", size_null_out,
             ERROR),
        Case("fmi2SerializedFMUstateSize", "NULL state", "NULL pointers",
             lambda ctx: Outcome(ctx.lib.fmi2SerializedFMUstateSize(
                 ctx.inst.c, None, C.byref(C.c_size_t()))), ERROR),
        Case("fmi2SerializedFMUstateSize", "bogus state", "bad FMU states",
             lambda ctx: Outcome(ctx.lib.fmi2SerializedFMUstateSize(
                 ctx.inst.c, BOGUS, C.byref(C.c_size_t()))), ERROR),
    ]

    def serialize(ctx: Ctx, delta: int, null_buf: bool = False) -> Outcome:
        allowed = ctx.state in ALLOWED["fmi2GetFMUstate"]
        s = _new_state(ctx) if allowed else C.c_void_p(BOGUS.value)
        n = C.c_size_t(100)
        if allowed:
            ctx.lib.fmi2SerializedFMUstateSize(ctx.inst.c, s, C.byref(n))
        size = max(0, n.value + delta)
        buf = None if null_buf else (C.c_char * max(1, size))()
        return Outcome(ctx.lib.fmi2SerializeFMUstate(ctx.inst.c, s, buf, size))

    cases += [
        Case("fmi2SerializeFMUstate", "buffer of the announced size", "state machine",
             lambda ctx: serialize(ctx, 0), OK),
        Case("fmi2SerializeFMUstate", "buffer one byte short", "bad values",
             lambda ctx: serialize(ctx, -1), ERROR),
        Case("fmi2SerializeFMUstate", "buffer one byte long", "bad values",
             lambda ctx: serialize(ctx, 1), ERROR),
        Case("fmi2SerializeFMUstate", "NULL buffer of the announced size", "NULL pointers",
             lambda ctx: serialize(ctx, 0, null_buf=True), ERROR),
        Case("fmi2SerializeFMUstate", "bogus state", "bad FMU states",
             lambda ctx: Outcome(ctx.lib.fmi2SerializeFMUstate(
                 ctx.inst.c, BOGUS, (C.c_char * 64)(), 64)), ERROR),
    ]

    def deserialize(ctx: Ctx, mutate: Callable[[bytes], bytes | None], null_out: bool = False,
                    size_delta: int = 0) -> Outcome:
        allowed = ctx.state in ALLOWED["fmi2GetFMUstate"]
        good = b"HXFMUST\0" + bytes(60)
        if allowed:
            s = _new_state(ctx)
            good = _bytes_of(ctx, s)
            ctx.lib.fmi2FreeFMUstate(ctx.inst.c, C.byref(s))
            ctx.inst.take_log()
        data = mutate(good)
        out = C.c_void_p()
        buf = None if data is None else (C.c_char * max(1, len(data))).from_buffer_copy(
            data + b"\0")
        size = (len(good) if data is None else len(data)) + size_delta
        st = ctx.lib.fmi2DeSerializeFMUstate(ctx.inst.c, buf, size,
                                             None if null_out else C.byref(out))
        return Outcome(st, st != OK or bool(out.value))

    flip = lambda b: b[:30] + bytes([b[30] ^ 0x55]) + b[31:]  # noqa: E731
    cases += [
        Case("fmi2DeSerializeFMUstate", "bytes of fmi2SerializeFMUstate", "state machine",
             lambda ctx: deserialize(ctx, lambda b: b), OK),
        Case("fmi2DeSerializeFMUstate", "NULL bytes, size > 0", "NULL pointers",
             lambda ctx: deserialize(ctx, lambda b: None), ERROR),
        Case("fmi2DeSerializeFMUstate", "NULL out-pointer", "NULL pointers",
             lambda ctx: deserialize(ctx, lambda b: b, null_out=True), ERROR),
        Case("fmi2DeSerializeFMUstate", "size 0", "zero-length arrays",
             lambda ctx: deserialize(ctx, lambda b: b, size_delta=-10**9), ERROR),
        Case("fmi2DeSerializeFMUstate", "truncated by one byte", "bad FMU states",
             lambda ctx: deserialize(ctx, lambda b: b[:-1]), ERROR),
        Case("fmi2DeSerializeFMUstate", "one payload byte flipped", "bad FMU states",
             lambda ctx: deserialize(ctx, flip), ERROR),
        Case("fmi2DeSerializeFMUstate", "garbage of the same length", "bad FMU states",
             lambda ctx: deserialize(ctx, lambda b: bytes((i * 37 + 11) % 256
                                                          for i in range(len(b)))), ERROR),
    ]
    return cases


def lifecycle_cases() -> list[Case]:
    def lib_call(name: str, *args: object) -> Callable[[Ctx], Outcome]:
        return lambda ctx: Outcome(getattr(ctx.lib, name)(ctx.inst.c, *args))

    def with_post(name: str, post: str, *args: object) -> Callable[[Ctx], Outcome]:
        def run(ctx: Ctx) -> Outcome:
            st = getattr(ctx.lib, name)(ctx.inst.c, *args)
            return Outcome(st, post=post if st == OK else None)
        return run

    def names(*cats: bytes | None) -> C.Array:
        return (C.c_char_p * max(1, len(cats)))(*cats)

    def platform_(ctx: Ctx) -> Outcome:
        return Outcome(None, ctx.lib.fmi2GetTypesPlatform() == b"default")

    def version(ctx: Ctx) -> Outcome:
        return Outcome(None, ctx.lib.fmi2GetVersion() == b"2.0")

    def free(ctx: Ctx) -> Outcome:
        ctx.lib.fmi2FreeInstance(ctx.inst.c)
        ctx.inst.c = None
        return Outcome(None, post="freed")

    def step(t: float, h: float) -> Callable[[Ctx], Outcome]:
        return with_post("fmi2DoStep", COMPLETE, t, h, 1)

    return [
        Case("fmi2GetTypesPlatform", "returns \"default\"", "state machine", platform_, None),
        Case("fmi2GetVersion", "returns \"2.0\"", "state machine", version, None),
        Case("fmi2SetDebugLogging", "on, all categories (n = 0, NULL)", "zero-length arrays",
             lib_call("fmi2SetDebugLogging", 1, 0, None), OK),
        Case("fmi2SetDebugLogging", "on, logEvents", "state machine",
             lambda ctx: Outcome(ctx.lib.fmi2SetDebugLogging(ctx.inst.c, 1, 1,
                                                              names(b"logEvents"))), OK),
        Case("fmi2SetDebugLogging", "unknown category", "bad values",
             lambda ctx: Outcome(ctx.lib.fmi2SetDebugLogging(ctx.inst.c, 1, 1,
                                                              names(b"noSuchCategory"))), ERROR),
        Case("fmi2SetDebugLogging", "NULL category array, n = 1", "NULL pointers",
             lib_call("fmi2SetDebugLogging", 1, 1, None), ERROR),
        Case("fmi2SetDebugLogging", "NULL category name", "NULL pointers",
             lambda ctx: Outcome(ctx.lib.fmi2SetDebugLogging(ctx.inst.c, 1, 1, names(None))),
             ERROR),
        Case("fmi2FreeInstance", "free", "state machine", free, None),
        Case("fmi2SetupExperiment", "start 0, no stop", "state machine",
             with_post("fmi2SetupExperiment", INST, 0, 0.0, 0.0, 0, 0.0), OK),
        Case("fmi2SetupExperiment", "start NaN", "bad values",
             lib_call("fmi2SetupExperiment", 0, 0.0, math.nan, 0, 0.0), ERROR),
        Case("fmi2SetupExperiment", "tolerance -1 (defined)", "bad values",
             lib_call("fmi2SetupExperiment", 1, -1.0, 0.0, 0, 0.0), ERROR),
        Case("fmi2SetupExperiment", "stop before start", "bad values",
             lib_call("fmi2SetupExperiment", 0, 0.0, 1.0, 1, 0.5), ERROR),
        Case("fmi2EnterInitializationMode", "enter", "state machine",
             with_post("fmi2EnterInitializationMode", INIT), OK),
        Case("fmi2ExitInitializationMode", "exit", "state machine",
             with_post("fmi2ExitInitializationMode", COMPLETE), OK),
        Case("fmi2Terminate", "terminate", "state machine", with_post("fmi2Terminate", TERM), OK),
        Case("fmi2Reset", "reset", "state machine", with_post("fmi2Reset", INST), OK),
        Case("fmi2GetDirectionalDerivative", "one unknown, one known (not provided)",
             "state machine",
             lambda ctx: Outcome(ctx.lib.fmi2GetDirectionalDerivative(
                 ctx.inst.c, vrs([0]), 1, vrs([0]), 1, reals([1.0]), reals([0.0]))), ERROR),
        Case("fmi2GetDirectionalDerivative", "NULL everything, n = 0", "zero-length arrays",
             lib_call("fmi2GetDirectionalDerivative", None, 0, None, 0, None, None), ERROR),
        Case("fmi2SetRealInputDerivatives", "order 1 (canInterpolateInputs false)",
             "state machine",
             lambda ctx: Outcome(ctx.lib.fmi2SetRealInputDerivatives(
                 ctx.inst.c, vrs([0]), 1, ints([1]), reals([1.0]))), ERROR),
        Case("fmi2SetRealInputDerivatives", "NULL arrays, nvr = 1", "NULL pointers",
             lib_call("fmi2SetRealInputDerivatives", None, 1, None, None), ERROR),
        Case("fmi2GetRealOutputDerivatives", "order 1 (maxOutputDerivativeOrder 0)",
             "state machine",
             lambda ctx: Outcome(ctx.lib.fmi2GetRealOutputDerivatives(
                 ctx.inst.c, vrs([0]), 1, ints([1]), reals([0.0]))), ERROR),
        Case("fmi2GetRealOutputDerivatives", "NULL arrays, nvr = 1", "NULL pointers",
             lib_call("fmi2GetRealOutputDerivatives", None, 1, None, None), ERROR),
        Case("fmi2DoStep", "t = 0, h = 1 ms", "state machine", step(0.0, H), OK),
        Case("fmi2DoStep", "t NaN", "bad values", step(math.nan, H), ERROR),
        Case("fmi2DoStep", "h = 0", "bad values", step(0.0, 0.0), ERROR),
        Case("fmi2DoStep", "h < 0", "bad values", step(0.0, -H), ERROR),
        Case("fmi2DoStep", "h = +inf", "bad values", step(0.0, math.inf), ERROR),
        Case("fmi2DoStep", "h subnormal (5e-324)", "bad values", step(0.0, 5e-324), OK),
        Case("fmi2DoStep", "t not the current time", "bad values", step(1.0, H), ERROR),
        Case("fmi2CancelStep", "cancel (no step in progress)", "state machine",
             lib_call("fmi2CancelStep"), ERROR),
    ]


def status_cases() -> list[Case]:
    cases = []
    specs = [
        ("fmi2GetStatus", C.c_int, DO_STEP_STATUS, PENDING_STATUS),
        ("fmi2GetRealStatus", C.c_double, LAST_SUCCESSFUL_TIME, DO_STEP_STATUS),
        ("fmi2GetIntegerStatus", C.c_int, None, DO_STEP_STATUS),
        ("fmi2GetBooleanStatus", C.c_int, TERMINATED, DO_STEP_STATUS),
        ("fmi2GetStringStatus", C.c_char_p, None, PENDING_STATUS),
    ]
    for fn, ctype, good_kind, other_kind in specs:
        def run(ctx: Ctx, fn: str = fn, ctype: type = ctype, kind: int = 0) -> Outcome:
            v = ctype()
            st = getattr(ctx.lib, fn)(ctx.inst.c, kind, C.byref(v))
            check = True
            if st == OK and fn == "fmi2GetStatus":
                check = v.value == (DISCARD if ctx.state == FAILED else OK)
            elif st == OK and fn == "fmi2GetRealStatus":
                check = v.value == 0.0
            elif st == OK and fn == "fmi2GetBooleanStatus":
                check = v.value == 0
            return Outcome(st, check)

        if good_kind is not None:
            cases.append(Case(fn, f"kind {good_kind}", "state machine",
                              lambda ctx, run=run, k=good_kind: run(ctx, kind=k), OK))
            cases.append(Case(fn, "NULL value pointer", "NULL pointers",
                              lambda ctx, fn=fn, k=good_kind: Outcome(
                                  getattr(ctx.lib, fn)(ctx.inst.c, k, None)), ERROR))
        cases.append(Case(fn, f"kind {other_kind} (not provided)", "state machine",
                          lambda ctx, run=run, k=other_kind: run(ctx, kind=k), DISCARD))
        cases.append(Case(fn, "kind 99 (no such kind)", "bad values",
                          lambda ctx, run=run: run(ctx, kind=99), DISCARD))
    return cases


def all_cases() -> list[Case]:
    out = lifecycle_cases() + status_cases() + state_cases()
    for kind in ("Real", "Integer", "Boolean", "String"):
        out += getter_cases(kind) + setter_cases(kind)
    covered = {c.function for c in out}
    assert covered == set(FUNCTIONS), set(FUNCTIONS) - covered
    return out


# --------------------------------------------------------------------------------------------
# Running

def _mentions(records: list, status: int, function: str) -> bool:
    return any(r.status == status and function in r.message for r in records)


def run_case(ctx: Ctx, case: Case) -> str | None:
    """None when the case behaved as expected, else what went wrong."""
    allowed = ctx.state in ALLOWED[case.function]
    inst = ctx.inst
    readable = ctx.state in _READ
    before = snapshot(inst, ctx.fmu) if readable else None
    inst.take_log()
    out = case.run(ctx)
    log = inst.take_log()
    if out.post == "freed":
        return None if out.check else "check failed"
    if case.expect is None:  # fmi2GetTypesPlatform / fmi2GetVersion
        return None if out.check else "wrong string returned"
    want = case.expect if allowed else ERROR
    problems = []
    if out.status != want:
        got = STATUS_NAMES[out.status] if out.status in range(6) else out.status
        problems.append(f"status {got}, expected {STATUS_NAMES[want]}")
    if not out.check:
        problems.append("the returned values are wrong")
    if out.status in (ERROR, DISCARD) and not _mentions(log, out.status, case.function):
        problems.append(f"no {STATUS_NAMES[out.status]} message naming {case.function} "
                        f"(log: {[r.message for r in log]})")
    if not allowed and out.status == ERROR and case.category == "state machine" and not any(
            "illegal call sequence" in r.message for r in log):
        problems.append(f"no 'illegal call sequence' message (log: {[r.message for r in log]})")
    expected_state = out.post if (out.status == OK and out.post) else ctx.state
    now = probe_state(inst)
    if now != expected_state:
        problems.append(f"state afterwards {now}, expected {expected_state}")
    # A warning (an input clamped to its range) stores the value; only a refusal must not.
    if out.status not in (OK, WARNING) and readable and now == ctx.state:
        after = snapshot(inst, ctx.fmu)
        if after != before:
            problems.append("a rejected call changed variable values")
    return "; ".join(problems) or None


def null_component_cases(lib: Library) -> list[tuple[str, str | None]]:
    """Every function with component NULL, and with a pointer to zeros (not an instance)."""
    results = []
    zero_args = {
        "fmi2SetDebugLogging": (1, 0, None),
        "fmi2SetupExperiment": (0, 0.0, 0.0, 0, 0.0),
        "fmi2DoStep": (0.0, H, 1),
    }
    for fn in FUNCTIONS:
        if fn in ("fmi2GetTypesPlatform", "fmi2GetVersion"):
            continue
        argtypes = PROTOTYPES[fn][1][1:]
        args = zero_args.get(fn) or tuple(0 if a in (C.c_int, C.c_size_t) else
                                          (0.0 if a is C.c_double else None) for a in argtypes)
        for label, comp in (("NULL component", None), ("component is not an instance", BOGUS)):
            st = getattr(lib, fn)(comp, *args)
            if fn == "fmi2FreeInstance":
                results.append((f"{fn}: {label}", None))
            else:
                results.append((f"{fn}: {label}",
                                None if st == ERROR else f"status {st}, expected fmi2Error"))
    return results


def instantiate_cases(lib: Library) -> list[tuple[str, str | None]]:
    results = []
    variants = [
        ("valid", dict(), True, None),
        ("NULL instance name", dict(name=None), False, ERROR),
        ("empty instance name", dict(name=b""), False, ERROR),
        ("wrong GUID", dict(guid=b"{00000000-0000-0000-0000-000000000000}"), False, ERROR),
        ("NULL GUID", dict(guid=None), False, ERROR),
        ("fmuType ModelExchange", dict(fmu_type=MODEL_EXCHANGE), False, ERROR),
        ("fmuType 7", dict(fmu_type=7), False, ERROR),
        ("NULL callbacks", dict(callbacks=None), False, None),
        ("NULL logger", dict(callbacks="no-logger"), False, None),
        ("NULL resource location", dict(resource_uri=None), True, None),
        ("http resource location", dict(resource_uri=b"http://example.invalid/r"), True,
         "warning"),
        ("relative resource location", dict(resource_uri=b"relative/path"), True, "warning"),
        ("resource location with a bad escape", dict(resource_uri=b"file:///x%zz"), True,
         "warning"),
        ("non-UTF-8 instance name", dict(name=b"\xff\xfe inst"), True, None),
        ("logging on", dict(logging_on=True), True, None),
    ]
    for label, kwargs, non_null, log_needed in variants:
        inst = Instance(lib, **kwargs)  # type: ignore[arg-type]
        log = inst.take_log()
        problems = []
        if bool(inst.c) != non_null:
            problems.append(f"returned {'an instance' if inst.c else 'NULL'}")
        if log_needed == ERROR and not any(r.status == ERROR for r in log):
            problems.append("NULL without an fmi2Error message")
        if log_needed == "warning" and not any(r.status == 1 for r in log):
            problems.append("bad resource location accepted without a warning")
        if inst.c and not _init(inst):
            # Without its resources an FMU that needs them may refuse to initialise, with a
            # message; with them it must initialise.
            without_resources = "resource_uri" in kwargs
            if not without_resources:
                problems.append("the instance does not initialise")
            elif not any(r.status == ERROR for r in inst.take_log()):
                problems.append("initialisation without resources failed without a message")
        inst.free()
        results.append((f"fmi2Instantiate: {label}", "; ".join(problems) or None))
    return results


def run_matrix(fmu_path: str, progress: Path | None) -> dict[str, object]:
    fmu = unpack(fmu_path)
    try:
        lib = Library(fmu)
        states = States(lib)
        cases = all_cases()
        tried: Counter[str] = Counter()
        per_state: Counter[str] = Counter()
        skipped = 0
        failures: list[str] = []

        def note(text: str) -> None:
            if progress is not None:
                progress.write_text(text)

        for label, problem in instantiate_cases(lib) + null_component_cases(lib):
            note(label)
            tried["instantiate arguments" if label.startswith("fmi2Instantiate")
                  else "NULL or foreign component"] += 1
            if problem:
                failures.append(f"{label}: {problem}")
        for state in states.reachable():
            for case in cases:
                if case.needs is not None and not case.needs(fmu, state):
                    skipped += 1
                    continue
                note(f"{state} / {case.function} / {case.variant}")
                inst = states.make(state)
                assert inst is not None
                ctx = Ctx(lib, fmu, inst, state, states)
                try:
                    problem = run_case(ctx, case)
                except Exception as e:  # noqa: BLE001 - a harness error is a failure too
                    problem = f"harness error: {type(e).__name__}: {e}"
                finally:
                    inst.free()
                tried[case.category] += 1
                per_state[state] += 1
                if problem:
                    failures.append(f"[{state}] {case.function} ({case.variant}): {problem}")
        functions_per_state = {s: len({c.function for c in cases if c.needs is None
                                       or c.needs(fmu, s)}) for s in states.reachable()}
        return {
            "fmu": fmu.identifier,
            "cases": sum(tried.values()),
            "by_category": dict(sorted(tried.items())),
            "by_state": dict(per_state),
            "functions_per_state": functions_per_state,
            "skipped_cases": skipped,
            "states_reached": states.routes,
            "states_not_reachable": states.unreachable,
            "failures": failures,
        }
    finally:
        shutil.rmtree(fmu.unzip_dir, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.conformance.misuse")
    ap.add_argument("fmu", type=Path)
    ap.add_argument("--progress", type=Path)
    args = ap.parse_args(argv)
    print(json.dumps(run_matrix(str(args.fmu), args.progress)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
