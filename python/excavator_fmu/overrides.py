"""``--set component.variable=value``: parameter and input overrides from the command line.

Each value is checked against the component's model description before anything runs:

- the component is one of the scenario's (the SSD's) components;
- the variable exists in its modelDescription.xml;
- its causality is ``parameter`` or ``input``, with a variability that can be set (not
  ``constant``); an input fed by a connection is refused (the connection would overwrite it);
- the text parses as the variable's type: Real (a finite number), Integer or Enumeration (a
  whole number), Boolean (true/false/1/0), String (as given);
- the value lies within the variable's ``min``/``max`` (or those of its declared type).

A problem raises :class:`OverrideError` with a one-line message; the command lines print it and
exit with :data:`EXIT_BAD_OVERRIDE`. The checked values go to ``master.run(overrides=...)``,
which sets them after the scenario's own parameters (they replace a scenario value).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from .scenario import ParamValue
from .ssp import SystemStructure

EXIT_BAD_OVERRIDE = 3

Overrides = dict[str, dict[str, ParamValue]]


class OverrideError(ValueError):
    """A ``--set`` that names no settable variable or holds an invalid value (one line)."""


@dataclass(frozen=True)
class Setting:
    """One ``--set`` as written: ``component.variable=text``."""

    component: str
    variable: str
    text: str

    @property
    def spec(self) -> str:
        return f"{self.component}.{self.variable}={self.text}"


def parse(spec: str) -> Setting:
    """``comp.var=value`` -> Setting (the component is the part before the first dot)."""
    target, eq, text = spec.partition("=")
    comp, dot, var = target.strip().partition(".")
    if not eq or not dot or not comp or not var.strip() or not text.strip():
        raise OverrideError(f"--set {spec!r}: expected component.variable=value")
    return Setting(comp, var.strip(), text.strip())


def parse_all(specs: Iterable[str]) -> list[Setting]:
    out = [parse(s) for s in specs]
    seen: set[tuple[str, str]] = set()
    for s in out:
        if (s.component, s.variable) in seen:
            raise OverrideError(f"--set {s.spec}: {s.component}.{s.variable} is set twice")
        seen.add((s.component, s.variable))
    return out


ONLY_FMPY = "--set: only the fmpy master takes overrides"


def from_command_line(specs: Iterable[str], master_name: str) -> list[Setting]:
    """The ``--set`` options of a command run in ``master_name``: parsed, and refused for a
    master other than fmpy (the other masters read the SSP's values only)."""
    settings = parse_all(specs)
    if settings and master_name != "fmpy":
        raise OverrideError(ONLY_FMPY)
    return settings



def _value(s: Setting, vtype: str) -> ParamValue:
    t = s.text
    if vtype == "Real":
        try:
            x = float(t)
        except ValueError:
            raise OverrideError(f"--set {s.spec}: {t!r} is not a number "
                                f"({s.component}.{s.variable} is Real)") from None
        if not math.isfinite(x):
            raise OverrideError(f"--set {s.spec}: the value must be finite")
        return x
    if vtype in ("Integer", "Enumeration"):
        try:
            return int(t)
        except ValueError:
            raise OverrideError(f"--set {s.spec}: {t!r} is not a whole number "
                                f"({s.component}.{s.variable} is {vtype})") from None
    if vtype == "Boolean":
        if t.lower() in ("true", "1"):
            return True
        if t.lower() in ("false", "0"):
            return False
        raise OverrideError(f"--set {s.spec}: {t!r} is not true/false "
                            f"({s.component}.{s.variable} is Boolean)")
    if vtype == "String":
        return t
    raise OverrideError(f"--set {s.spec}: variables of type {vtype} cannot be set")


def _limit(var: object, name: str) -> float | None:
    raw = getattr(var, name, None)
    if raw is None:
        raw = getattr(getattr(var, "declaredType", None), name, None)
    return None if raw is None else float(raw)


def check(settings: Iterable[Setting], system: SystemStructure) -> Overrides:
    """The settings checked against the model descriptions of ``system``'s components, as
    ``master.run`` overrides; raises :class:`OverrideError`."""
    import fmpy

    components = {name: comp.fmu_path for name, comp in system.components.items()}
    connected = {c.end: c.start for c in system.connections}
    out: Overrides = {}
    described: dict[str, dict[str, object]] = {}
    for s in settings:
        if s.component not in components:
            raise OverrideError(f"--set {s.spec}: no component {s.component!r} "
                                f"(components: {', '.join(sorted(components))})")
        if s.component not in described:
            md = fmpy.read_model_description(str(components[s.component]))
            described[s.component] = {v.name: v for v in md.modelVariables}
        var = described[s.component].get(s.variable)
        if var is None:
            raise OverrideError(f"--set {s.spec}: {s.component} has no variable "
                                f"{s.variable!r}")
        causality = getattr(var, "causality", None)
        variability = getattr(var, "variability", None)
        if causality not in ("parameter", "input") or variability == "constant":
            raise OverrideError(f"--set {s.spec}: {s.component}.{s.variable} is "
                                f"{causality} ({variability}); only parameters and inputs "
                                f"can be set")
        if f"{s.component}.{s.variable}" in connected:
            raise OverrideError(f"--set {s.spec}: {s.component}.{s.variable} is connected "
                                f"from {connected[f'{s.component}.{s.variable}']}; the "
                                f"connection sets it every step")
        value = _value(s, str(getattr(var, "type", "")))
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            lo, hi = _limit(var, "min"), _limit(var, "max")
            if (lo is not None and value < lo) or (hi is not None and value > hi):
                bounds = " and ".join([f">= {lo:g}"] * (lo is not None)
                                      + [f"<= {hi:g}"] * (hi is not None))
                raise OverrideError(f"--set {s.spec}: out of range, {s.component}."
                                    f"{s.variable} must be {bounds}")
        out.setdefault(s.component, {})[s.variable] = value
    return out


def describe(overrides: Overrides) -> str:
    """``plant.p_s = 2e+07, controller.kp = 3`` (for output lines and result files)."""
    return ", ".join(f"{c}.{v} = {x!r}" for c, vs in overrides.items() for v, x in vs.items())


def as_json(overrides: Overrides) -> dict[str, ParamValue]:
    """``{"plant.p_s": 2e7}``: the overrides as recorded in a result file."""
    return {f"{c}.{v}": x for c, vs in overrides.items() for v, x in vs.items()}
