"""Command line: Monte Carlo robustness study of the controllers of one family (or of named
scenarios) under drawn plant parameters.

    excavator-fmu study servo_sine [more families or scenario ids]
        [--draws 64] [--seed 11] [--workers 2 | --scheduler tcp://host:8786 | --serial]
        [--quick] [--dist dist] [--results results] [--no-plot] [--no-progress]
        [--set comp.var=value ...]

Every controller gets the same draws (common random numbers). Writes
``<results>/study_<name>.csv`` (one row per run), ``study_<name>.json`` (the plan, the
seed and the summary), ``study_<name>.md`` and one box plot per metric. ``--quick``: 4 draws.
``--set`` fixes a parameter or input in every run (not a drawn one; recorded as ``"set"``).
Exit code 0; 2 when the study cannot start; 3 for a bad ``--set``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from .. import overrides as ov
from ..family import load_family
from ..scenario import ParamValue, Scenario, load_scenario
from ..ssp import extracted_ssp
from . import figures, montecarlo
from .distributions import ParamSpec, draw_table
from .plans import common_plan, plan_for

BASE_METRICS = ("max_abs_error", "mean_abs_error", "rmse")


def resolve(names: list[str], dist: Path) -> list[Scenario]:
    """Families (``dist/<name>.family.json``) expand to their scenarios; other names are
    scenario ids (``dist/<name>.json``)."""
    out: list[Scenario] = []
    for n in names:
        fam = dist / f"{n}.family.json"
        if fam.exists():
            out += load_family(fam).scenarios
        else:
            out.append(load_scenario(dist / f"{n}.json"))
    return list({sc.id: sc for sc in out}.values())


def study_plan(scenarios: list[Scenario]) -> list[ParamSpec]:
    plans = []
    for sc in scenarios:
        with extracted_ssp(sc.ssp) as system:
            plans.append(plan_for(sc, system))
    return common_plan(plans)


def metric_names(scenarios: list[Scenario]) -> list[str]:
    names: list[str] = []
    for sc in scenarios:
        for ax in sc.axes:
            names += [f"{ax.name}.{m}" for m in BASE_METRICS]
        names += [f"{b.axis}.{b.metric}" for b in sc.bands]
    return list(dict.fromkeys(names))


def _unit(scenarios: list[Scenario], metric: str) -> tuple[str, float]:
    axis = metric.split(".", 1)[0]
    unit = next((a.unit for sc in scenarios for a in sc.axes if a.name == axis), "")
    if metric.endswith("barrier_violations"):
        return "samples", 1.0
    if metric.endswith(("settling_time",)):
        return "s", 1.0
    if metric.endswith("overshoot"):
        return "%", 1.0
    return ("mm", 1e3) if unit == "m" else ("deg", 180 / math.pi) if unit == "rad" else (unit, 1.0)


def _g(v: float, scale: float = 1.0) -> str:
    return "n/a" if math.isnan(v) else f"{v * scale:.4g}"


def markdown(name: str, scenarios: list[Scenario], plan: list[ParamSpec], seed: int,
             draws: int, summary: list[montecarlo.ControllerSummary], where: str,
             wall: float, pngs: list[Path]) -> str:
    lines = [f"# Robustness study `{name}`", "",
             f"{draws} draws per controller, seed {seed}, numpy PCG64; {where}; "
             f"{wall:.1f} s wall.", "", "| drawn | what | distribution | unit |",
             "|---|---|---|---|"]
    lines += [f"| `{p.target}` | {p.what} | {p.dist.describe()} | {p.unit} |" for p in plan]
    lines += ["", "| scenario | runs | failed | bands | inside every band |",
              "|---|---|---|---|---|"]
    for s in summary:
        share = "n/a (no band)" if math.isnan(s.share_in_bands) else \
            f"{s.in_bands}/{s.runs} = {100 * s.share_in_bands:.0f} %"
        lines.append(f"| `{s.scenario}` | {s.runs} | {s.failed} | {s.bands_total} | {share} |")
    lines += ["", "| scenario | metric | unit | mean | sd | p5 | median | p95 | max |",
              "|---|---|---|---|---|---|---|---|---|"]
    for s in summary:
        for m, st in s.metrics.items():
            if st.n == 0:  # not a metric of this controller (e.g. barriers of a PID)
                continue
            unit, scale = _unit(scenarios, m)
            lines.append(f"| `{s.scenario}` | {m} | {unit} | {_g(st.mean, scale)} | "
                         f"{_g(st.sd, scale)} | {_g(st.p05, scale)} | {_g(st.p50, scale)} | "
                         f"{_g(st.p95, scale)} | {_g(st.max, scale)} |")
    lines += [""] + [f"![{p.stem}]({p.name})" for p in pngs]
    return "\n".join(lines) + "\n"


@dataclass
class StudyOutput:
    name: str
    markdown: str
    files: list[Path]
    rows: list[montecarlo.Row]
    summary: list[montecarlo.ControllerSummary]


def check_settings(scenarios: list[Scenario], plan: list[ParamSpec],
                   settings: list[ov.Setting]) -> dict[str, ParamValue]:
    """``settings`` checked against every scenario (``OverrideError`` naming the scenario)
    and against the plan: a drawn quantity cannot also be fixed. ``comp.var`` -> value."""
    fixed: dict[str, ParamValue] = {}
    for sc in scenarios:
        with extracted_ssp(sc.ssp) as system:
            try:
                fixed = ov.as_json(ov.check(settings, system))
            except ov.OverrideError as e:
                raise ov.OverrideError(f"{sc.id}: {e}") from None
    drawn = {p.target for p in plan}
    for s in settings:
        if f"{s.component}.{s.variable}" in drawn:
            raise ov.OverrideError(f"--set {s.spec}: {s.component}.{s.variable} is drawn by "
                                   f"the study")
    return fixed


def study(names: list[str], dist: Path, out: Path, draws: int, seed: int,
          scheduler: str | None = None, workers: int = 2, serial: bool = False,
          plot: bool = True, progress: bool = False, name: str | None = None,
          settings: list[ov.Setting] | None = None) -> StudyOutput:
    """Run the study and write its CSV, JSON, Markdown and box plots into ``out``.
    ``settings`` (``--set``) fix parameters for every draw; raises ``OverrideError``."""
    name = name or names[0]
    scenarios = resolve(names, dist)
    plan = study_plan(scenarios)
    fixed = check_settings(scenarios, plan, settings) if settings else {}
    table = draw_table(plan, draws, seed)
    tasks = montecarlo.make_tasks(scenarios, table, fixed)
    t0 = time.perf_counter()
    if serial:
        rows, where = montecarlo.run_serial(tasks, progress), "serial"
    else:
        rows = montecarlo.run_dask(tasks, scheduler, workers, progress)
        where = f"Dask {scheduler}" if scheduler else f"Dask LocalCluster, {workers} workers"
    wall = time.perf_counter() - t0
    metric_list = metric_names(scenarios)
    summary = montecarlo.summarise(rows, metric_list)
    csv_path = montecarlo.write_csv(rows, out / f"study_{name}.csv")
    pngs = [figures.box_plot(name, rows, m, *_unit(scenarios, m), out)
            for m in metric_list] if plot else []
    md = markdown(name, scenarios, plan, seed, draws, summary, where, wall, pngs)
    if fixed:
        md += ("\nSet on the command line (--set), in every run: "
               + ", ".join(f"`{k}` = {v!r}" for k, v in fixed.items()) + "\n")
    md_path = out / f"study_{name}.md"
    md_path.write_text(md, encoding="utf-8")
    payload: dict[str, Any] = {
        "name": name, "seed": seed, "draws": draws, "where": where, "wall_s": wall,
        "scenarios": [sc.id for sc in scenarios],
        "plan": [{"target": p.target, "what": p.what, "unit": p.unit,
                  "distribution": p.dist.describe()} for p in plan],
        "summary": [{"scenario": s.scenario, "runs": s.runs, "failed": s.failed,
                     "in_bands": s.in_bands, "bands_total": s.bands_total,
                     "metrics": {m: asdict(st) for m, st in s.metrics.items()}}
                    for s in summary],
        "plots": [p.name for p in pngs],
        **({"set": fixed} if fixed else {}),
    }
    js_path = out / f"study_{name}.json"
    js_path.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
    return StudyOutput(name, md, [csv_path, md_path, js_path] + pngs, rows, summary)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu study",
                                 description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="+", help="family or scenario ids in --dist")
    ap.add_argument("--draws", type=int, default=64)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler")
    ap.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    ap.add_argument("--quick", action="store_true", help="4 draws (for tests)")
    ap.add_argument("--dist", type=Path, default=Path("dist"))
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--name", help="output name (default: the first name)")
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                    help="fix a parameter or input of a component in every run (repeatable; "
                         "not a drawn one); exit 3 when not valid")
    args = ap.parse_args(argv)
    try:
        res = study(args.names, args.dist, args.results, 4 if args.quick else args.draws,
                    args.seed, args.scheduler, args.workers, args.serial, not args.no_plot,
                    not args.no_progress, args.name, ov.parse_all(args.set))
    except ov.OverrideError as e:
        print(f"error: {e}", file=sys.stderr)
        return ov.EXIT_BAD_OVERRIDE
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(res.markdown)
    print("wrote " + ", ".join(str(f) for f in res.files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
