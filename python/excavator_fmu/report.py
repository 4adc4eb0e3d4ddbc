"""Markdown and JSON reports of one run's metrics and band checks."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from . import checks
from .result import SimResult
from .scenario import Scenario


def _fmt(v: float) -> str:
    if math.isnan(v):
        return "n/a"
    if math.isinf(v):
        return "inf"
    return f"{v:.6g}"


def totals(sc: Scenario, result: SimResult) -> dict[str, tuple[float, str]]:
    """The sidecar's ``totals``: {name: (value of the signal at the stop time, unit)}."""
    out: dict[str, tuple[float, str]] = {}
    for t in sc.extra.get("totals", []):
        out[str(t["name"])] = (float(result[str(t["signal"])][-1]), str(t["unit"]))
    return out


def totals_table(values: dict[str, tuple[float, str]]) -> str:
    """Markdown table of :func:`totals` (empty string when there are none)."""
    if not values:
        return ""
    lines = ["| total (at the stop time) | value | unit |", "|---|---|---|"]
    lines += [f"| {name} | {_fmt(v)} | {unit} |" for name, (v, unit) in values.items()]
    return "\n".join(lines)


def _verdicts(sc: Scenario, metrics: dict[str, dict[str, float]],
              master: str) -> dict[str, checks.Verdict]:
    out = {}
    for b in sc.bands:
        if b.metric in metrics.get(b.axis, {}):
            c = checks.band_check(sc.id, b, metrics)
            out[c.key] = checks.judge(c, master)
    return out


def markdown_table(sc: Scenario, metrics: dict[str, dict[str, float]],
                   master: str = "fmpy") -> str:
    """One row per (axis, metric); bands on that metric are shown with their verdict against
    the band's record (checks.py) and, where the band is the paper's figure, ours over it."""
    verdicts = _verdicts(sc, metrics, master)
    lines = ["| axis | metric | value | unit | band | ours / paper | result |",
             "|---|---|---|---|---|---|---|"]
    units = {a.name: a.unit for a in sc.axes}
    for axis, values in metrics.items():
        for metric, value in values.items():
            unit = {"overshoot": "%", "settling_time": "s", "barrier_violations": "samples",
                    "relative_rmse": "1", "command_variation": "1/s",
                    "command_reversals": "1/s"}.get(
                metric, units.get(axis, ""))
            bands = [b for b in sc.bands if b.axis == axis and b.metric == metric]
            if not bands:
                lines.append(f"| {axis} | {metric} | {_fmt(value)} | {unit} | | | |")
            for b in bands:
                v = verdicts[checks.band_key(sc.id, b.axis, b.metric)]
                shown = {"holds": "pass", "expected failure": "expected failure"}.get(
                    v.status, f"**{v.status}**")
                ratio = v.check.paper_ratio
                lines.append(f"| {axis} | {metric} | {_fmt(value)} | {unit} | "
                             f"{b.describe()} | {'' if ratio is None else f'{ratio:.3g}'} | "
                             f"{shown} |")
    for b in sc.bands:
        if b.metric not in metrics.get(b.axis, {}):
            lines.append(f"| {b.axis} | {b.metric} | not computed | | {b.describe()} | | "
                         "**FAIL** |")
    return "\n".join(lines)


def write_reports(sc: Scenario, result: SimResult, metrics: dict[str, dict[str, float]],
                  failures: list[str], out_dir: Path, suffix: str = "",
                  plots: list[Path] | None = None) -> tuple[Path, Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    md_path = out_dir / f"{sc.id}{suffix}.md"
    json_path = out_dir / f"{sc.id}{suffix}.json"
    md = [f"# {sc.id} ({result.master})", "",
          f"seed {sc.seed}; plant {sc.plant}; controller {sc.controller}; "
          f"t = {sc.start_time:g}..{sc.stop_time:g} s, step {sc.step:g} s; "
          f"coupling order {' -> '.join(sc.coupling_order)}", "",
          markdown_table(sc, metrics, result.master), ""]
    tot = totals(sc, result)
    if tot:
        md += [totals_table(tot), ""]
    verdicts = _verdicts(sc, metrics, result.master)
    md += checks.expected_failures_markdown(list(verdicts.values()))
    md.append("Every band as recorded." if not failures else
              "Not as recorded:\n" + "\n".join(f"- {f}" for f in failures))
    if result.notes:
        md += ["", "Notes:"] + [f"- {n}" for n in result.notes]
    if plots:
        md += [""] + [f"![{p.stem}]({p.name})" for p in plots]
    md_path.write_text("\n".join(md) + "\n", encoding="utf-8")
    payload: dict[str, Any] = {
        "id": sc.id, "master": result.master, "seed": sc.seed,
        "metrics": {a: {m: (None if math.isnan(v) else (str(v) if math.isinf(v) else v))
                        for m, v in ms.items()} for a, ms in metrics.items()},
        "bands": [{"metric": b.metric, "axis": b.axis, "band": b.describe(), "source": b.source,
                   "pass": v.check.holds, "status": v.status,
                   "side": v.check.side, "paper_ratio": v.check.paper_ratio,
                   "reason": e.reason if (e := v.check.expected(result.master)) else None}
                  for b in sc.bands
                  if (v := verdicts.get(checks.band_key(sc.id, b.axis, b.metric)))],
        "totals": {name: {"value": v, "unit": u} for name, (v, u) in tot.items()},
        "failures": failures, "notes": result.notes,
        "plots": [p.name for p in plots or []],
    }
    json_path.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    return md_path, json_path
