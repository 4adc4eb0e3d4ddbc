"""The two conditions side by side: for every paper family that has a rig variant
(``<family>_rig``), the paper's figure, ours under the paper's own assumptions, and ours on the
rig (median and p5-p95 over the draws), and which claims hold in which condition.

    excavator-fmu conditions [--dist dist] [--results results/conditions]
        [--out docs/results.md]

Reads the committed results ``<results>/<family>.json`` (``scripts/family`` of the paper
family) and ``<results>/<family>_rig.json`` (of the rig family) and writes the Markdown page
``--out``; with ``--readme README.md`` also the README's summary (which claims hold in which
condition) between its two marker lines. ``scripts/conditions`` runs both and then this. Exit
code 0; 2 when a result is missing or stale (its declaration is not the family's) or the README
has no markers.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from . import attribution, checks, rig
from .family import Family, load_family

METRICS = ("max_abs_error", "mean_abs_error", "std_abs_error", "rmse")
SHORT = {"max_abs_error": "Me", "mean_abs_error": "mu", "std_abs_error": "sigma",
         "rmse": "RMSE"}


def pairs(dist: Path) -> list[tuple[Family, Family]]:
    """(paper family, rig family) for every rig family ``X_rig`` with its paper family (``X``
    unless the rig family names another)."""
    out = []
    for p in sorted(dist.glob("*_rig.family.json")):
        r = load_family(p)
        base = dist / f"{r.paper_family}.family.json"
        if r.condition == "rig" and r.paper_family and base.exists():
            out.append((load_family(base), r))
    return out


def display_scale(unit: str) -> tuple[str, float]:
    """The unit a table shows and the factor from SI: mm for m, deg for rad."""
    return ("mm", 1e3) if unit == "m" else ("deg", 180 / math.pi) if unit == "rad" else (unit, 1.0)


def _verdict(status: str) -> str:
    return {"holds": "holds", "expected failure": "fails (recorded)"}.get(status, f"**{status}**")


def statuses(fam: Family, result: dict[str, Any]) -> dict[str, str]:
    """Each ordering and ratio of a committed result judged against the family's records."""
    return {c.key: checks.judge(c, result["master"]).status
            for c in rig.committed_checks(fam, result)}


def section(paper: Family, rigf: Family, pres: dict[str, Any], rres: dict[str, Any]) -> str:
    lines = [f"## {paper.title}", "",
             f"Paper family `{paper.id}` (condition paper: {paper.paper_source}); rig family "
             f"`{rigf.id}` ({rres['draws']} draws, seed {rres['draw_seed']}, margin "
             f"{100 * rres['margin']:g} %).", ""]
    for ax in paper.scenarios[0].axes:
        unit, k = display_scale(ax.unit)
        metrics = [m for m in METRICS
                   if any(m in paper.paper.get(sc.id, ("", {}))[1] for sc in paper.scenarios)]
        metrics = metrics or ["mean_abs_error"]
        # Valve activity next to the tracking error, where both runs have it.
        act = "command_reversals"
        activity = bool(ax.commands) and all(
            act in pres["metrics"][sc.id][ax.name]
            and f"{ax.name}.{act}" in rres["metrics"][sc.id] for sc in paper.scenarios)
        head = " | ".join(f"{SHORT[m]} paper | {SHORT[m]} ours, paper | "
                          f"{SHORT[m]} ours, rig median (p5-p95)" for m in metrics)
        if activity:
            head += " | reversals /s, paper | reversals /s, rig median (p5-p95)"
        lines += [f"Axis `{ax.name}` ({unit}):", "", f"| controller | {head} |",
                  "|---|" + "---|---|---|" * len(metrics) + "---|---|" * activity]
        for sc in paper.scenarios:
            label, figures = paper.paper.get(sc.id, (sc.controller, {}))
            cells = []
            for m in metrics:
                pf = f"{figures[m] * k:.4g}" if m in figures else ""
                ours = pres["metrics"][sc.id][ax.name][m] * k
                sp = rres["metrics"][sc.id][f"{ax.name}.{m}"]
                cells.append(f"{pf} | {ours:.4g} | {sp['p50'] * k:.4g} "
                             f"({sp['p05'] * k:.4g}-{sp['p95'] * k:.4g})")
            if activity:
                sp = rres["metrics"][sc.id][f"{ax.name}.{act}"]
                cells.append(f"{pres['metrics'][sc.id][ax.name][act]:.3g} | {sp['p50']:.3g} "
                             f"({sp['p05']:.3g}-{sp['p95']:.3g})")
            lines.append(f"| {label} | {' | '.join(cells)} |")
        lines.append("")
    # Judged here with the current records, not with those the runs were made under.
    pstatus, rstatus = statuses(paper, pres), statuses(rigf, rres)
    pchecks = {c["key"]: c for c in pres["checks"]}
    lines += ["| claim | paper condition | rig condition (over the draws) |", "|---|---|---|"]
    for rc in rres["checks"]:
        key = rc["key"]
        pc = pchecks.get(key)
        p = "" if pc is None else f"{_verdict(pstatus[key])} ({pc['value']:.3g})"
        extra = "" if rc.get("p_value") is None else f", p {rc['p_value']:.2g}"
        lines.append(f"| `{key}` | {p} | {_verdict(rstatus[key])} "
                     f"({rc['statistic']:.3g}{extra}) |")
    lines.append("")
    return "\n".join(lines)


def page(dist: Path, results: Path) -> str:
    parts = ["# Results: the paper's condition and the rig", "",
             "Generated by `scripts/conditions` (`excavator-fmu conditions`) from the "
             "committed results in `results/conditions/`; do not edit by hand.", "",
             "Each comparison is run under two declared conditions: **paper**, the paper's own "
             "assumptions (its valve model, sampling and stated uncertainty), where the paper's "
             "table bands apply; and **rig**, a realistic machine with the unmodelled effects "
             "the paper itself lists, the controllers keeping their nominal parameters, each "
             "claim decided over seeded draws (orderings: one-sided paired Wilcoxon p < 0.05 "
             "and the stated margin; ratios: the median). A claim marked *fails (recorded)* "
             "misses as its record in its family file "
             "(`scenarios/<seed>/families/<family>.toml`) says (side, figure, reason); see "
             "[checks.md](checks.md) and [conditions.md](conditions.md).", ""]
    for paper, rigf in pairs(dist):
        pres = json.loads((results / f"{paper.id}.json").read_text())
        rres = json.loads((results / f"{rigf.id}.json").read_text())
        if rres.get("declaration") != rig.declaration(rigf):
            raise ValueError(f"{results / (rigf.id + '.json')} is stale: its declaration is not "
                             f"the family's (run scripts/conditions)")
        parts.append(section(paper, rigf, pres, rres))
        att = results / f"{rigf.id}_attribution.json"
        if att.exists():
            a = json.loads(att.read_text())
            ax = a["metric"].split(".")[0]
            unit = next(x.unit for x in rigf.scenarios[0].axes if x.name == ax)
            table = attribution.markdown(rigf, a, display_scale(unit))
            parts.append(table.replace("# Which", "### Which", 1))
    return "\n".join(parts)


README_BEGIN = ("<!-- BEGIN conditions summary: generated by scripts/conditions from "
                "results/conditions/, do not edit -->")
README_END = "<!-- END conditions summary -->"


def claim_name(fam: Family, key: str) -> str:
    """A claim in the paper's words: ``mu: BLBAC < AC < PID`` or ``RMSE FL-neural / PID``."""
    label = {sc.id: fam.paper.get(sc.id, (sc.id, {}))[0] for sc in fam.scenarios}
    for o in fam.orderings:
        if o.key == key:
            return f"{SHORT.get(o.metric, o.metric)} {o.axis}: " + \
                " < ".join(label[i] for i in o.ascending)
    for r in fam.ratios:
        if r.key == key:
            return f"{SHORT.get(r.metric, r.metric)} {r.axis}: {label[r.scenario]} / " \
                f"{label[r.baseline]}"
    raise KeyError(key)


def _held(fam: Family, keys: list[str], status: dict[str, str]) -> str:
    ok = [claim_name(fam, k) for k in keys if status.get(k) == "holds"]
    return f"{len(ok)} of {len(keys)}" + (": " + "; ".join(ok) if ok else "")


def summary(dist: Path, results: Path) -> str:
    """The README's table: per comparison, which claims hold under the paper's assumptions
    and which on the rig (over the draws), judged as in :func:`page`."""
    lines = ["| comparison | holds under the paper's assumptions | holds on the rig |",
             "|---|---|---|"]
    for paper, rigf in pairs(dist):
        pres = json.loads((results / f"{paper.id}.json").read_text())
        rres = json.loads((results / f"{rigf.id}.json").read_text())
        pstatus, rstatus = statuses(paper, pres), statuses(rigf, rres)
        keys = [c["key"] for c in rres["checks"]]
        lines.append(f"| `{paper.id}` / `{rigf.id}` | {_held(paper, keys, pstatus)} | "
                     f"{_held(paper, keys, rstatus)} |")
    return "\n".join(lines) + "\n\n" + ratios(dist, results)


def ratios(dist: Path, results: Path) -> str:
    """The README's second table: every ratio claim with the paper's figure, ours under the
    paper's assumptions and ours on the rig (the median over the draws), each marked when it
    holds: by how much one controller beats another, next to what the paper says."""
    lines = ["By how much, for every ratio claim (the paper's figure; ours under its assumptions; "
             "ours on the rig, the median over the draws; * where the claim holds):", "",
             "| comparison | ratio | paper | ours, paper | ours, rig median |",
             "|---|---|---|---|---|"]
    for paper, rigf in pairs(dist):
        pres = json.loads((results / f"{paper.id}.json").read_text())
        rres = json.loads((results / f"{rigf.id}.json").read_text())
        pstatus, rstatus = statuses(paper, pres), statuses(rigf, rres)
        pvalues = {c["key"]: c["value"] for c in pres["checks"]}
        for r in paper.ratios:
            rc = next((c for c in rres["checks"] if c["key"] == r.key), None)
            if rc is None or r.key not in pvalues:
                continue
            mark = {k: "*" if st.get(r.key) == "holds" else ""
                    for k, st in (("p", pstatus), ("r", rstatus))}
            lines.append(f"| `{paper.id}` | {claim_name(paper, r.key)} | {r.paper:.3g} | "
                         f"{pvalues[r.key]:.3g}{mark['p']} | {rc['statistic']:.3g}{mark['r']} |")
    return "\n".join(lines) + "\n"


def with_summary(readme: str, table: str) -> str:
    """``readme`` with the text between its marker lines replaced by ``table``."""
    try:
        head, rest = readme.split(README_BEGIN + "\n", 1)
        _, tail = rest.split(README_END, 1)
    except ValueError:
        raise ValueError(f"the README has no lines {README_BEGIN!r} ... {README_END!r}") from None
    return f"{head}{README_BEGIN}\n{table}{README_END}{tail}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu conditions", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dist", type=Path, default=Path("dist"))
    ap.add_argument("--results", type=Path, default=Path("results/conditions"))
    ap.add_argument("--out", type=Path, default=Path("docs/results.md"))
    ap.add_argument("--readme", type=Path, default=None)
    args = ap.parse_args(argv)
    try:
        text = page(args.dist, args.results)
        readme = None
        if args.readme is not None:
            readme = with_summary(args.readme.read_text(), summary(args.dist, args.results))
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    args.out.write_text(text)
    print(f"wrote {args.out}")
    if readme is not None and args.readme is not None:
        args.readme.write_text(readme)
        print(f"wrote the summary in {args.readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
