"""The seed-000 planner's section of the engineering report (issue 22).

Self-contained (standard library only): reads the planner's committed studies in
``planner/data/`` (made by ``bash planner/scripts/studies.sh``; every file names its command)
and returns an HTML fragment with the convergence plots, their captions and the measured answer
to "does ISSA beat SSA, and at what budget".

Hook: ``from excavator_fmu.planner_report import planner_section`` and append
``planner_section(root, relative_to=<the report's folder>)`` to the HTML page (or
``planner_markdown(...)`` to the markdown before it is converted).
"""

from __future__ import annotations

import html
import json
import os
from pathlib import Path
from typing import Any

WEIGHTINGS = (("default",
               "default weighting (0.6, 0.2, 0.2): interior optimum, no limit active"),
              ("time-dominant",
               "time-dominant weighting (1, 0, 0): stick velocity, bucket velocity "
               "and bucket jerk at their limits"))


def _load(path: Path) -> Any:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _by_name(items: list[dict[str, Any]] | None, name: str) -> dict[str, Any] | None:
    for it in items or []:
        if it.get("name") == name:
            return it
    return None


def _facts(data: Path) -> list[str]:
    """Plain-text sentences from the committed JSON (empty when a file is missing)."""
    ref = _load(data / "reference_optima.json")
    sweep = _load(data / "sweep.json")
    out: list[str] = []
    if ref:
        for name, _ in WEIGHTINGS:
            w = _by_name(ref.get("weightings"), name)
            if w:
                o = w["optimum"]
                out.append(f"Reference optimum, {name} weighting: f* = {o['f_star']:.7f}, "
                           f"T* = {o['T_s']:.4f} s (multi-start Nelder-Mead, "
                           f"{o['solver']['starts_within_1e-6']} of {o['solver']['starts']} "
                           f"starts agree).")
    if sweep:
        for name, _ in WEIGHTINGS:
            w = _by_name(sweep.get("weightings"), name)
            if not w:
                continue
            for c in w["cells"]:
                if c["population"] == 200 and c["iterations"] == 50:
                    g = c["median_gap_pct"]
                    out.append(
                        f"200 x 50 (the paper's budget), {name}: median gap SSA {g['ssa']:.3g} %, "
                        f"ISSA {g['issa']:.3g} %; Mann-Whitney p(ISSA lower) = "
                        f"{c['equal_iterations']['p_issa_lower']:.3f} at equal iterations, "
                        f"{c['equal_evaluations_truncated']['p_issa_lower']:.3f} at equal "
                        f"evaluations; "
                        f"ISSA/SSA mean T {c['T_change_pct']['of_means']:+.2f} % (paper -9.1 %); "
                        f"odds that one pair shows <= -9.1 %: "
                        f"{c['pair_odds']['T_change_le_minus_9.1_pct']:.3f}.")
    return out


def _src(png: Path, relative_to: Path) -> str:
    return Path(os.path.relpath(png, relative_to)).as_posix()


def planner_section(root: Path, relative_to: Path | None = None) -> str:
    """HTML fragment: heading, measured facts, the two convergence figures with captions.

    ``root`` is the repository root; image paths are relative to ``relative_to`` (the folder of
    the HTML page; default ``root / "results"``, where ``results/report.html`` is written).
    """
    root = Path(root)
    data = root / "planner" / "data"
    rel = Path(relative_to) if relative_to is not None else root / "results"
    parts = ['<section id="planner-seed000">',
             "<h2>Seed 000 planner: SSA and ISSA against the reference optimum</h2>"]
    facts = _facts(data)
    if facts:
        parts.append("<ul>" + "".join(f"<li>{html.escape(f)}</li>" for f in facts) + "</ul>")
    else:
        parts.append("<p>The planner's studies are not in planner/data (run "
                     "<code>bash planner/scripts/studies.sh</code>).</p>")
    for name, what in WEIGHTINGS:
        png = data / f"convergence_{name}.png"
        if not png.exists():
            parts.append(f"<p>Missing: {html.escape(str(png.relative_to(root)))}.</p>")
            continue
        caption = (f"Best-so-far gap to the reference optimum (%), {what}; mean over 30 seeds "
                   f"(line) and p10-p90 (band), against iterations (left) and fitness evaluations "
                   f"(right), SSA, ISSA and random search, population 200. Data: "
                   f"planner/data/convergence_*.csv; made by "
                   f"cargo run -p planner --release -- convergence --seeds 30, "
                   f"then planner/scripts/plot_convergence.py.")
        parts.append(f'<figure><img src="{html.escape(_src(png, rel))}" '
                     f'alt="planner convergence, {html.escape(name)} weighting" '
                     f'style="max-width:100%"><figcaption>{html.escape(caption)}</figcaption></figure>')
    parts.append("<p>Tables: planner/data/reference_optima.md, convergence.md, sweep.md, "
                 "readings.md, ablation.md; discussion: docs/planner.md.</p>")
    parts.append("</section>")
    return "\n".join(parts) + "\n"


def planner_markdown(root: Path, relative_to: Path | None = None) -> str:
    """The same content as markdown (for a report assembled as markdown, then converted)."""
    root = Path(root)
    data = root / "planner" / "data"
    rel = Path(relative_to) if relative_to is not None else root / "results"
    lines = ["## Seed 000 planner: SSA and ISSA against the reference optimum", ""]
    lines += [f"* {f}" for f in _facts(data)]
    lines.append("")
    for name, what in WEIGHTINGS:
        png = data / f"convergence_{name}.png"
        if png.exists():
            lines.append(f"![Best-so-far gap to the reference optimum, {what}; mean and p10-p90 "
                         f"over 30 seeds against iterations and evaluations (planner/data, "
                         f"planner/scripts/plot_convergence.py)]({_src(png, rel)})")
            lines.append("")
    return "\n".join(lines) + "\n"
