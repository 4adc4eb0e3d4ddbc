"""The scenario sidecar ``dist/<scenario>.json`` written by the packager, as dataclasses.

Keys (all required unless marked optional): id, seed, plant, controller, ssp, components
{name: identifier}, parameters {component: {var: value}}, connections [["comp.var", "comp.var"]]
(from output to input), coupling_order [component names], start_time, stop_time, step, axes
[{name, reference, measured, unit, lower?, upper?}], bands [{metric, axis, max|min|range, source}],
notes (optional). Unknown keys are kept in ``Scenario.extra``.

``lower``/``upper`` on an axis (optional, an extension of the sidecar format) name barrier
signals ("comp.var") or give constants; the barrier_violations metric needs them.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .checks import Expect, parse_expectations

ParamValue = float | int | bool | str


def split_var(qualified: str) -> tuple[str, str]:
    """Split ``"component.variable"`` at the first dot (variable names may contain dots)."""
    comp, sep, var = qualified.partition(".")
    if not sep or not comp or not var:
        raise ValueError(f"expected 'component.variable', got {qualified!r}")
    return comp, var


@dataclass(frozen=True)
class Axis:
    """One tracked axis: reference and measured signal, both "component.variable"."""

    name: str
    reference: str
    measured: str
    unit: str = ""
    lower: str | float | None = None
    upper: str | float | None = None
    # Time window [from, to] (s) of the axis's metrics; None: the whole run.
    window: tuple[float, float] | None = None
    # Signals plotted under the tracking (the control input, a compensation, an estimate);
    # empty: the controller's `u`.
    plot: tuple[str, ...] = ()
    # The actuator commands behind the axis (valve activity metrics); empty: none computed.
    commands: tuple[str, ...] = ()
    # Dead band of a command's direction reversal, in the command's unit (None: 0.02, 1 % of
    # the range of a command in [-1, 1]).
    command_deadband: float | None = None


@dataclass(frozen=True)
class Band:
    """An acceptance band on one metric of one axis: value <= max, >= min, or in [lo, hi]."""

    metric: str
    axis: str
    max: float | None = None
    min: float | None = None
    range: tuple[float, float] | None = None
    source: str = ""
    # The paper's own figure, where the band is the paper's (the report shows ours over it).
    paper: float | None = None
    # What the band is known to do when it misses, per master (None: every master); see
    # checks.py.
    expect: dict[str | None, Expect] = field(default_factory=dict, compare=False, hash=False)

    def describe(self) -> str:
        if self.range is not None:
            return f"in [{self.range[0]:g}, {self.range[1]:g}]"
        parts = []
        if self.min is not None:
            parts.append(f">= {self.min:g}")
        if self.max is not None:
            parts.append(f"<= {self.max:g}")
        return " and ".join(parts) if parts else "(no limit)"


@dataclass
class Scenario:
    """A scenario sidecar. ``ssp`` is resolved to an absolute path when it can be found."""

    id: str
    seed: str
    plant: str
    controller: str
    ssp: Path
    components: dict[str, str]
    parameters: dict[str, dict[str, ParamValue]]
    connections: list[tuple[str, str]]
    coupling_order: list[str]
    start_time: float
    stop_time: float
    step: float
    axes: list[Axis]
    bands: list[Band]
    notes: str = ""
    path: Path | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def n_steps(self) -> int:
        """Number of macro steps; the horizon must be a whole number of steps."""
        n = round((self.stop_time - self.start_time) / self.step)
        if n <= 0 or abs(n * self.step - (self.stop_time - self.start_time)) > 1e-9 * max(
            1.0, abs(self.stop_time)
        ):
            raise ValueError(
                f"{self.id}: stop_time - start_time = {self.stop_time - self.start_time} "
                f"is not a positive whole number of steps of {self.step}"
            )
        return n

    @property
    def jacobi_parameters(self) -> dict[str, dict[str, ParamValue]]:
        """Parameter values a Jacobi master (libcosim) sets instead of the SSP's: the SSP holds
        those for the Gauss-Seidel ``coupling_order`` (sidecar key ``jacobi_parameters``)."""
        raw = self.extra.get("jacobi_parameters", {})
        return {str(c): dict(v) for c, v in raw.items()}

    def axis(self, name: str) -> Axis:
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(f"{self.id}: no axis named {name!r}")


_KNOWN = {
    "id", "seed", "plant", "controller", "ssp", "components", "parameters", "connections",
    "coupling_order", "start_time", "stop_time", "step", "axes", "bands", "notes",
}


def _number(d: dict[str, Any], key: str, where: str = "") -> float:
    """``d[key]`` as a finite float; a ValueError naming the field otherwise."""
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ValueError(f"{where}{key} = {v!r} is not a number")
    x = float(v)
    if not math.isfinite(x):
        raise ValueError(f"{where}{key} = {x} must be finite")
    return x


def _items(d: dict[str, Any], key: str, parse: Any) -> list[Any]:
    """Parses each element of the list ``d[key]``; errors name ``key[i]``."""
    if not isinstance(d[key], list):
        raise ValueError(f"{key} must be a list, got {type(d[key]).__name__}")
    out = []
    for i, x in enumerate(d[key]):
        try:
            if not isinstance(x, dict):
                raise ValueError(f"must be an object, got {x!r}")
            out.append(parse(x))
        except KeyError as e:
            raise ValueError(f"{key}[{i}]: missing field {e}") from None
        except (TypeError, ValueError) as e:
            raise ValueError(f"{key}[{i}]: {e}") from None
    return out


def _axis(d: dict[str, Any]) -> Axis:
    return Axis(
        name=str(d["name"]),
        reference=str(d["reference"]),
        measured=str(d["measured"]),
        unit=str(d.get("unit", "")),
        lower=d.get("lower"),
        upper=d.get("upper"),
        window=_window(d["window"]) if "window" in d else None,
        plot=tuple(str(x) for x in d.get("plot", ())),
        commands=tuple(str(x) for x in d.get("commands", ())),
        command_deadband=(None if d.get("command_deadband") is None
                          else float(d["command_deadband"])),
    )


def _window(w: Any) -> tuple[float, float]:
    if not isinstance(w, list) or len(w) != 2:
        raise ValueError(f"window must be [from, to], got {w!r}")
    lo, hi = _number({"window[0]": w[0]}, "window[0]"), _number({"window[1]": w[1]}, "window[1]")
    if not lo < hi:
        raise ValueError(f"window [{lo}, {hi}] must have from < to")
    return (lo, hi)


def _band(d: dict[str, Any]) -> Band:
    rng = d.get("range")
    if rng is not None:
        if not isinstance(rng, list) or len(rng) != 2:
            raise ValueError(f"band range must be [lo, hi], got {rng!r}")
        rng = (_number({"range[0]": rng[0]}, "range[0]"), _number({"range[1]": rng[1]}, "range[1]"))
        if rng[0] > rng[1]:
            raise ValueError(f"band range [{rng[0]}, {rng[1]}] must have lo <= hi")
    # A non-finite limit (JSON's Infinity or NaN) would make the band always pass or fail.
    band = Band(
        metric=str(d["metric"]),
        axis=str(d["axis"]),
        max=None if d.get("max") is None else _number(d, "max"),
        min=None if d.get("min") is None else _number(d, "min"),
        range=rng,
        source=str(d.get("source", "")),
        paper=None if d.get("paper") is None else float(d["paper"]),
        expect=parse_expectations(d, f"band {d.get('axis')}.{d.get('metric')}"),
    )
    if band.max is None and band.min is None and band.range is None:
        raise ValueError(f"band {d!r} has none of max, min, range")
    return band


def resolve_ssp(ssp: str, json_path: Path | None) -> Path:
    """Find the SSP named in the sidecar: relative to the JSON's folder, then as given."""
    p = Path(ssp)
    if p.is_absolute():
        return p
    candidates = []
    if json_path is not None:
        base = json_path.resolve().parent
        candidates += [base / p, base / p.name]
    candidates.append(Path.cwd() / p)
    for c in candidates:
        if c.exists():
            return c.resolve()
    return candidates[0]


def scenario_from_dict(d: dict[str, Any], json_path: Path | None = None) -> Scenario:
    if not isinstance(d, dict):
        raise ValueError(f"the sidecar must be a JSON object, got {type(d).__name__}")
    missing = [k for k in _KNOWN - {"notes"} if k not in d]
    if missing:
        raise ValueError(f"sidecar {json_path or d.get('id')}: missing keys {sorted(missing)}")
    conns = []
    for c in d["connections"]:
        if len(c) != 2:
            raise ValueError(f"connection must be [from, to], got {c!r}")
        split_var(c[0]), split_var(c[1])
        conns.append((str(c[0]), str(c[1])))
    sc = Scenario(
        id=str(d["id"]),
        seed=str(d["seed"]),
        plant=str(d["plant"]),
        controller=str(d["controller"]),
        ssp=resolve_ssp(str(d["ssp"]), json_path),
        components={str(k): str(v) for k, v in d["components"].items()},
        parameters={str(c): dict(v) for c, v in d["parameters"].items()},
        connections=conns,
        coupling_order=[str(c) for c in d["coupling_order"]],
        start_time=_number(d, "start_time"),
        stop_time=_number(d, "stop_time"),
        step=_number(d, "step"),
        axes=_items(d, "axes", _axis),
        bands=_items(d, "bands", _band),
        notes=d.get("notes", "") if isinstance(d.get("notes", ""), str) else json.dumps(d["notes"]),
        path=json_path.resolve() if json_path is not None else None,
        extra={k: v for k, v in d.items() if k not in _KNOWN},
    )
    validate_scenario(sc)
    return sc


def validate_scenario(sc: Scenario) -> None:
    """Consistency checks that need no FMU: names used in the sidecar exist in it."""
    comps = set(sc.components)
    if sorted(sc.coupling_order) != sorted(comps):
        raise ValueError(
            f"{sc.id}: coupling_order {sc.coupling_order} must name each component "
            f"{sorted(comps)} exactly once"
        )
    for a, b in sc.connections:
        for q in (a, b):
            if split_var(q)[0] not in comps:
                raise ValueError(f"{sc.id}: connection {a} -> {b} names unknown component")
    targets = [b for _, b in sc.connections]
    dup = {t for t in targets if targets.count(t) > 1}
    if dup:
        raise ValueError(f"{sc.id}: inputs connected more than once: {sorted(dup)}")
    for c in sc.parameters:
        if c not in comps:
            raise ValueError(f"{sc.id}: parameters for unknown component {c!r}")
    names = {a.name for a in sc.axes}
    for ax in sc.axes:
        for q in (ax.reference, ax.measured, *ax.plot, *ax.commands):
            if split_var(q)[0] not in comps:
                raise ValueError(f"{sc.id}: axis {ax.name} names unknown component in {q}")
    for band in sc.bands:
        if band.axis not in names:
            raise ValueError(f"{sc.id}: band on unknown axis {band.axis!r}")
    from .metrics import METRICS  # here: metrics imports this module

    for i, band in enumerate(sc.bands):
        if band.metric not in METRICS:
            raise ValueError(f"{sc.id}: bands[{i}]: unknown metric {band.metric!r} "
                             f"(known: {', '.join(METRICS)})")
    if sc.step <= 0:
        raise ValueError(f"{sc.id}: step = {sc.step} must be positive")
    if not sc.start_time < sc.stop_time:
        raise ValueError(
            f"{sc.id}: start_time = {sc.start_time} must be before stop_time = {sc.stop_time}")
    sc.n_steps  # noqa: B018  (raises when the horizon is not a whole number of steps)


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a sidecar JSON file."""
    p = Path(path)
    with p.open(encoding="utf-8") as f:
        return scenario_from_dict(json.load(f), p)
