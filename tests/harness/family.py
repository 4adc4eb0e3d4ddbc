"""Scenario families: run every scenario of one paper comparison, print our table next to the
paper's, check the orderings and ratio bands, and write plots.

    python -m tests.harness.family dist/servo_sine.family.json [more.family.json ...]
        [--master fmpy|libcosim] [--results results/] [--no-plot] [--check]

Writes ``<results>/<family>.md`` (the table, the checks, links to the plots), ``<family>.json``
(all metrics), per scenario ``<scenario>_<axis>.png`` (reference and response, error with the
barrier bounds, control input) and ``<family>_<axis>.png`` (every controller's error and
command on one figure). Exit code 0, or 1 with ``--check`` when a band, ordering or ratio fails;
2 when a run fails.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import cosim, master, metrics, plots, report
from .metrics import check_bands
from .result import SimResult
from .scenario import Scenario, load_scenario
from .ssp import extracted_ssp


@dataclass(frozen=True)
class Ordering:
    metric: str
    axis: str
    ascending: list[str]
    source: str


@dataclass(frozen=True)
class Ratio:
    metric: str
    axis: str
    scenario: str
    baseline: str
    paper: float
    range: tuple[float, float]
    source: str


@dataclass
class Family:
    id: str
    seed: str
    title: str
    scenarios: list[Scenario]
    paper_source: str
    paper: dict[str, tuple[str, dict[str, float]]]  # scenario -> (label, metric -> value)
    orderings: list[Ordering]
    ratios: list[Ratio]
    notes: str = ""
    path: Path | None = None


def load_family(path: str | Path) -> Family:
    path = Path(path)
    d: dict[str, Any] = json.loads(path.read_text())
    scenarios = [load_scenario(path.parent / name) for name in d["scenarios"]]
    paper = {r["scenario"]: (r["label"], dict(r["values"])) for r in d["paper"]["rows"]}
    return Family(
        id=d["id"], seed=d["seed"], title=d["title"], scenarios=scenarios,
        paper_source=d["paper"]["source"], paper=paper,
        orderings=[Ordering(o["metric"], o["axis"], list(o["ascending"]), o["source"])
                   for o in d["orderings"]],
        ratios=[Ratio(r["metric"], r["axis"], r["scenario"], r["baseline"], float(r["paper"]),
                      (float(r["range"][0]), float(r["range"][1])), r["source"])
                for r in d["ratios"]],
        notes=d.get("notes", ""), path=path,
    )


Metrics = dict[str, dict[str, dict[str, float]]]  # scenario -> axis -> metric -> value


def metric_value(m: Metrics, scenario: str, axis: str, metric: str) -> float:
    """``metric`` of ``axis`` in ``scenario``; an axis of several names joined by ``+`` is the
    mean of the metric over them."""
    parts = axis.split("+")
    return sum(m[scenario][a][metric] for a in parts) / len(parts)


def check_orderings(fam: Family, m: Metrics) -> list[str]:
    """A message for every ordering not strictly ascending."""
    failures = []
    for o in fam.orderings:
        values = [metric_value(m, s, o.axis, o.metric) for s in o.ascending]
        if not all(a < b for a, b in zip(values, values[1:])):
            shown = " < ".join(f"{s} {v:.4g}" for s, v in zip(o.ascending, values))
            failures.append(f"ordering {o.axis}.{o.metric} does not hold: {shown} "
                            f"(source: {o.source})")
    return failures


def ratio_value(r: Ratio, m: Metrics) -> float:
    base = m[r.baseline][r.axis][r.metric]
    return m[r.scenario][r.axis][r.metric] / base if base > 0 else math.inf


def check_ratios(fam: Family, m: Metrics) -> list[str]:
    failures = []
    for r in fam.ratios:
        v = ratio_value(r, m)
        lo, hi = r.range
        if not lo <= v <= hi:
            failures.append(f"ratio {r.axis}.{r.metric} {r.scenario} / {r.baseline} = {v:.3f}, "
                            f"band [{lo:.3f}, {hi:.3f}], paper {r.paper:.3f} "
                            f"(source: {r.source})")
    return failures


@dataclass
class FamilyRun:
    family: Family
    master: str
    results: dict[str, SimResult]
    metrics: Metrics
    band_failures: dict[str, list[str]]
    ordering_failures: list[str]
    ratio_failures: list[str]

    @property
    def failures(self) -> list[str]:
        out = [f"{s}: {f}" for s, fs in self.band_failures.items() for f in fs]
        return out + self.ordering_failures + self.ratio_failures


def run_scenario(sc: Scenario, which: str) -> SimResult:
    with extracted_ssp(sc.ssp) as system:
        record = master.all_outputs(system)
        return master.run(sc, system, record) if which == "fmpy" else \
            cosim.run(sc, system, record)


def run_family(fam: Family, which: str = "fmpy") -> FamilyRun:
    results = {sc.id: run_scenario(sc, which) for sc in fam.scenarios}
    m = {sc.id: metrics.compute_metrics(results[sc.id], sc) for sc in fam.scenarios}
    bands = {sc.id: check_bands(m[sc.id], sc.bands) for sc in fam.scenarios}
    return FamilyRun(fam, which, results, m, bands, check_orderings(fam, m),
                     check_ratios(fam, m))


TABLE_METRICS = ("max_abs_error", "mean_abs_error", "std_abs_error", "rmse")


def _label(fam: Family, sc: Scenario) -> str:
    return fam.paper[sc.id][0] if sc.id in fam.paper else sc.controller


def markdown(run: FamilyRun) -> str:
    fam = run.family
    axes = [a.name for a in fam.scenarios[0].axes]
    lines = [f"# {fam.title}", "", f"family `{fam.id}`, master {run.master}; paper: "
             f"{fam.paper_source}", ""]
    for axis in axes:
        unit = next(a.unit for a in fam.scenarios[0].axes if a.name == axis)
        scale, shown = (1e3, "mm") if unit == "m" else (1.0, unit)
        head = " | ".join(f"{mt} ours | paper" for mt in TABLE_METRICS)
        lines += [f"## axis {axis} ({shown})", "",
                  f"| controller | scenario | {head} | bands |",
                  "|---|---|" + "---|---|" * len(TABLE_METRICS) + "---|"]
        for sc in fam.scenarios:
            vals = run.metrics[sc.id][axis]
            paper = fam.paper.get(sc.id, ("", {}))[1]
            cells = []
            for mt in TABLE_METRICS:
                ours = f"{vals[mt] * scale:.4g}"
                p = f"{paper[mt] * scale:.4g}" if mt in paper else ""
                cells.append(f"{ours} | {p}")
            failed = [f for f in run.band_failures[sc.id] if f.startswith(f"{axis}.")]
            verdict = "pass" if not failed else f"**{len(failed)} FAIL**"
            lines.append(f"| {_label(fam, sc)} | `{sc.id}` | {' | '.join(cells)} | {verdict} |")
        lines.append("")
    tot = {sc.id: report.totals(sc, run.results[sc.id]) for sc in fam.scenarios}
    names = list(dict.fromkeys(n for t in tot.values() for n in t))
    if names:
        lines += ["## Totals at the stop time", "",
                  "| controller | scenario | " + " | ".join(
                      f"{n} ({next(t[n][1] for t in tot.values() if n in t)})" for n in names)
                  + " |", "|---|---|" + "---|" * len(names)]
        for sc in fam.scenarios:
            cells = [f"{tot[sc.id][n][0]:.4g}" if n in tot[sc.id] else "" for n in names]
            lines.append(f"| {_label(fam, sc)} | `{sc.id}` | {' | '.join(cells)} |")
        lines.append("")
    lines += ["## Comparisons", ""]
    for o in fam.orderings:
        values = [metric_value(run.metrics, s, o.axis, o.metric) for s in o.ascending]
        ok = all(a < b for a, b in zip(values, values[1:]))
        lines.append(f"- ordering {o.axis}.{o.metric}: "
                     + " < ".join(f"{s}" for s in o.ascending)
                     + f": {'holds' if ok else '**FAILS**'} ("
                     + ", ".join(f"{v:.4g}" for v in values) + ")")
    for r in fam.ratios:
        v = ratio_value(r, run.metrics)
        ok = r.range[0] <= v <= r.range[1]
        lines.append(f"- ratio {r.axis}.{r.metric} {r.scenario} / {r.baseline} = {v:.3f} "
                     f"(paper {r.paper:.3f}, band [{r.range[0]:.3f}, {r.range[1]:.3f}]): "
                     f"{'holds' if ok else '**FAILS**'}")
    if run.failures:
        lines += ["", "Failures:"] + [f"- {f}" for f in run.failures]
    if fam.notes:
        lines += ["", fam.notes]
    return "\n".join(lines) + "\n"


def write(run: FamilyRun, out_dir: Path, plot: bool = True) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    fam = run.family
    suffix = "" if run.master == "fmpy" else f"-{run.master}"
    written: list[Path] = []
    pngs: list[Path] = []
    if plot:
        for sc in fam.scenarios:
            pngs += plots.plot_all(sc, run.results[sc.id], out_dir, suffix)
        pngs += plots.plot_family(fam.id + suffix, fam.scenarios, run.results,
                                  [_label(fam, sc) for sc in fam.scenarios], out_dir)
    md = markdown(run) + "".join(f"\n![{p.stem}]({p.name})\n" for p in pngs)
    md_path = out_dir / f"{fam.id}{suffix}.md"
    md_path.write_text(md)
    js_path = out_dir / f"{fam.id}{suffix}.json"
    js_path.write_text(json.dumps({
        "family": fam.id, "master": run.master, "metrics": run.metrics,
        "failures": run.failures,
    }, indent=2, allow_nan=True) + "\n")
    written += [md_path, js_path] + pngs
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.harness.family", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("families", type=Path, nargs="+", help="dist/<family>.family.json")
    ap.add_argument("--master", choices=("fmpy", "libcosim"), default="fmpy")
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 when a band, ordering or ratio fails")
    args = ap.parse_args(argv)
    failed = False
    for path in args.families:
        fam = load_family(path)
        try:
            run = run_family(fam, args.master)
        except Exception as e:  # noqa: BLE001 - the CLI reports any failure of a run
            print(f"error: family {fam.id} ({args.master}): {e}", file=sys.stderr)
            return 2
        files = write(run, args.results, plot=not args.no_plot)
        print(markdown(run))
        print("wrote " + ", ".join(str(f) for f in files))
        failed = failed or bool(run.failures)
    return 1 if failed and args.check else 0


if __name__ == "__main__":
    sys.exit(main())

