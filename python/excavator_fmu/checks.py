"""Checks and their recorded expectations: every band, ordering and ratio of a scenario or family
gives one :class:`Check` (its key, whether it holds, its figure and the side it misses on), and
:func:`judge` holds it to what the packager recorded where the check is declared
(``fmu-pack/src/expect.rs``: sidecar and family JSON fields ``expect`` and
``expect_by_master``).

Keys, one per check:

- band ``<scenario>:<axis>.<metric>``; its figure is the metric;
- ordering ``ordering:<axis>.<metric>:<a<b<c>``; its figure is the worst ratio of neighbours,
  max_i metric(a_i) / metric(a_(i+1)) (0/0 = 1: a tie); it holds when every neighbour is strictly
  smaller, and misses only "above";
- ratio ``ratio:<scenario>/<baseline>:<axis>.<metric>``; its figure is the ratio.

A check without an expectation must hold. An expected failure must miss on its side with its
figure within its relative tolerance of the recorded one; otherwise the verdict says which of
the three changed: it passed (XPASS), it went the other way (OTHER SIDE), or it moved (MOVED).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

SIDES = ("above", "below")
MASTERS = ("fmpy", "libcosim")
# A figure this many times better than the paper's is flagged: the plant may be ideal.
FAR_BETTER = 5.0


@dataclass(frozen=True)
class Expect:
    """What a check is known to do: ``outcome`` "fail" (on ``side``, at ``value`` within
    ``tolerance``, relative) or "pass" (a master where a failure expected elsewhere holds)."""

    outcome: str
    reason: str
    side: str | None = None
    value: float | None = None
    tolerance: float | None = None

    def describe(self) -> str:
        if self.outcome == "pass":
            return "holds"
        return f"misses {self.side} at {self.value:.6g} (+/- {100 * (self.tolerance or 0):g} %)"


def parse_expect(d: Mapping[str, Any], where: str) -> Expect:
    """An :class:`Expect` from its JSON; ``ValueError`` naming ``where`` on a bad record."""
    outcome = d.get("outcome")
    reason = str(d.get("reason", "")).strip()
    if not reason:
        raise ValueError(f"{where}: expectation without a reason")
    if outcome == "pass":
        return Expect("pass", reason)
    if outcome != "fail":
        raise ValueError(f"{where}: expectation outcome {outcome!r}, not 'fail' or 'pass'")
    side, value, tol = d.get("side"), d.get("value"), d.get("tolerance")
    if side not in SIDES:
        raise ValueError(f"{where}: expectation side {side!r}, not one of {SIDES}")
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expectation value {value!r} is not a finite number")
    if not isinstance(tol, (int, float)) or not 0 < tol <= 1:
        raise ValueError(f"{where}: expectation tolerance {tol!r} is not in (0, 1]")
    return Expect("fail", reason, str(side), float(value), float(tol))


Expectations = dict[str | None, Expect]  # master (None: every master) -> expectation


def parse_expectations(d: Mapping[str, Any], where: str) -> Expectations:
    """The ``expect`` / ``expect_by_master`` fields of a band, ordering or ratio."""
    out: Expectations = {}
    if "expect" in d:
        out[None] = parse_expect(d["expect"], where)
    for master, e in dict(d.get("expect_by_master", {})).items():
        if master not in MASTERS:
            raise ValueError(f"{where}: expectation for unknown master {master!r}")
        out[str(master)] = parse_expect(e, f"{where} ({master})")
    return out


@dataclass(frozen=True)
class Check:
    """One check's outcome. ``side`` is where it misses ("above", "below"; None when it holds
    or its figure is NaN)."""

    key: str
    kind: str
    holds: bool
    value: float
    side: str | None
    detail: str
    expect: Expectations = field(default_factory=dict)
    paper: float | None = None

    def expected(self, master: str) -> Expect | None:
        return self.expect.get(master, self.expect.get(None))

    @property
    def paper_ratio(self) -> float | None:
        """Ours over the paper's figure (bands that carry one)."""
        if self.paper is None or self.paper <= 0:
            return None
        return self.value / self.paper

    @property
    def far_better(self) -> bool:
        r = self.paper_ratio
        return r is not None and r < 1.0 / FAR_BETTER


@dataclass(frozen=True)
class Verdict:
    check: Check
    master: str
    status: str  # holds | expected failure | FAILED | XPASS | OTHER SIDE | MOVED
    text: str

    @property
    def ok(self) -> bool:
        return self.status in ("holds", "expected failure")


def _close(value: float, recorded: float, tolerance: float) -> bool:
    """Within the relative tolerance; an infinite figure (a time that never comes) only equals
    itself."""
    if math.isinf(recorded) or math.isinf(value):
        return value == recorded
    return abs(value - recorded) <= tolerance * max(abs(recorded), 1e-300)


def judge(check: Check, master: str) -> Verdict:
    """The check against its expectation in ``master``."""
    e = check.expected(master)
    if e is None or e.outcome == "pass":
        if check.holds:
            return Verdict(check, master, "holds", check.detail)
        why = f" (expected to hold here: {e.reason})" if e is not None else ""
        return Verdict(check, master, "FAILED", f"{check.detail}{why}")
    assert e.value is not None and e.tolerance is not None
    if check.holds:
        return Verdict(check, master, "XPASS",
                       f"{check.detail}: expected to miss {e.side} at {e.value:.6g}, but it "
                       f"holds: remove the expectation ({e.reason})")
    if check.side != e.side:
        return Verdict(check, master, "OTHER SIDE",
                       f"{check.detail}: expected to miss {e.side} at {e.value:.6g}, it misses "
                       f"{check.side or 'with no figure'} ({e.reason})")
    if not _close(check.value, e.value, e.tolerance):
        return Verdict(check, master, "MOVED",
                       f"{check.detail}: misses {e.side} as expected, but at {check.value:.6g} "
                       f"against the recorded {e.value:.6g} +/- {100 * e.tolerance:g} % "
                       f"({e.reason})")
    return Verdict(check, master, "expected failure",
                   f"{check.detail}: misses {e.side} at {check.value:.6g} (recorded "
                   f"{e.value:.6g}): {e.reason}")


# --- the three kinds of check -----------------------------------------------------------------

def band_key(scenario: str, axis: str, metric: str) -> str:
    return f"{scenario}:{axis}.{metric}"


def band_check(scenario: str, band: Any, metrics: Mapping[str, Mapping[str, float]]) -> Check:
    """The check of one :class:`~excavator_fmu.scenario.Band` on a scenario's metrics."""
    key = band_key(scenario, band.axis, band.metric)
    value = metrics.get(band.axis, {}).get(band.metric)
    if value is None:
        raise KeyError(f"{key}: metric not computed")
    side = None
    if not math.isnan(value):
        hi = band.range[1] if band.range is not None else band.max
        lo = band.range[0] if band.range is not None else band.min
        if hi is not None and value > hi:
            side = "above"
        elif lo is not None and value < lo:
            side = "below"
    holds = side is None and not math.isnan(value)
    src = f" (source: {band.source})" if band.source else ""
    detail = f"{key} = {value:.6g}, band {band.describe()}{src}"
    return Check(key, "band", holds, float(value), side, detail,
                 dict(getattr(band, "expect", {}) or {}), getattr(band, "paper", None))


def worst_neighbour_ratio(values: Sequence[float]) -> float:
    """max_i values[i] / values[i + 1], with 0/0 = 1 (a tie) and x/0 = inf."""
    worst = -math.inf
    for a, b in zip(values, values[1:]):
        if math.isnan(a) or math.isnan(b):
            return math.nan
        r = a / b if b != 0 else (1.0 if a == 0 else math.inf)
        worst = max(worst, r)
    return worst


def ordering_check(key: str, axis: str, metric: str, ascending: Sequence[str],
                   values: Sequence[float], source: str, expect: Expectations) -> Check:
    holds = all(a < b for a, b in zip(values, values[1:]))
    value = worst_neighbour_ratio(values)
    side = None if holds or math.isnan(value) else "above"
    shown = " < ".join(f"{s} {v:.4g}" for s, v in zip(ascending, values))
    detail = (f"{key}: {shown}, worst neighbour ratio {value:.4g}"
              + ("" if holds else " (does not hold)") + f" (source: {source})")
    return Check(key, "ordering", holds, value, side, detail, expect)


def ratio_check(key: str, value: float, band: tuple[float, float], paper: float, source: str,
                expect: Expectations) -> Check:
    lo, hi = band
    side = None
    if not math.isnan(value):
        side = "above" if value > hi else "below" if value < lo else None
    holds = side is None and not math.isnan(value)
    detail = (f"{key} = {value:.4g}, band [{lo:.4g}, {hi:.4g}], paper {paper:.4g} "
              f"(source: {source})")
    return Check(key, "ratio", holds, value, side, detail, expect)


def scenario_checks(scenario: Any, metrics: Mapping[str, Mapping[str, float]]) -> list[Check]:
    """One check per band of a scenario."""
    return [band_check(scenario.id, b, metrics) for b in scenario.bands]


def verdicts(checks: Iterable[Check], master: str) -> list[Verdict]:
    return [judge(c, master) for c in checks]


def problems(vs: Iterable[Verdict]) -> list[str]:
    """The verdicts that are not as recorded, one line each."""
    return [f"{v.status}: {v.text}" for v in vs if not v.ok]


def expected_failures_markdown(vs: Sequence[Verdict]) -> list[str]:
    """Markdown lines: the expected failures with side, value and reason; and the figures far
    better than the paper's."""
    lines: list[str] = []
    xf = [v for v in vs if v.check.expected(v.master) is not None
          and v.check.expected(v.master).outcome == "fail"]  # type: ignore[union-attr]
    if xf:
        lines += ["## Expected failures", "",
                  "| check | side | recorded | measured | verdict | reason |",
                  "|---|---|---|---|---|---|"]
        for v in xf:
            e = v.check.expected(v.master)
            assert e is not None
            lines.append(f"| `{v.check.key}` | {e.side} | {e.value:.6g} | {v.check.value:.6g} "
                         f"| {v.status} | {e.reason} |")
        lines.append("")
    far = [v for v in vs if v.check.far_better]
    if far:
        lines += [f"## Far better than the paper (more than {FAR_BETTER:g}x)", ""]
        for v in far:
            r = v.check.paper_ratio
            lines.append(f"- `{v.check.key}`: ours / paper = {r:.3g}: better than the paper by "
                         f"more than {FAR_BETTER:g}x: check that the plant is not ideal")
        lines.append("")
    return lines
