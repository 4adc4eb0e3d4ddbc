"""Scenario families: run every scenario of one paper comparison, print our table next to the
paper's, check the orderings and ratio bands, and write plots.

    excavator-fmu family dist/servo_sine.family.json [more.family.json ...]
        [--master fmpy|libcosim] [--results results/] [--no-plot] [--check]
        [--set comp.var=value ...]

Writes ``<results>/<family>.md`` (the table, the checks, links to the plots), ``<family>.json``
(all metrics), per scenario ``<scenario>_<axis>.png`` (reference and response, error with the
barrier bounds, control input) and ``<family>_<axis>.png`` (every controller's error and
command on one figure). Every check is held to its recorded expectation (checks.py): an
expected failure is reported with its side, figure and reason. Exit code 0, or 1 with
``--check`` when a check is not as recorded (an unexpected failure, or an expected failure that
passed, went the other way or moved); 2 when a run fails; 3 for a bad ``--set`` (checked against
every scenario's components before any run; paper families on the fmpy master only). The
overrides are printed with the table and recorded in ``<family>.json`` (``"set"``).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import checks, cosim, master, metrics, optional, report
from . import overrides as ov
from .checks import Check, Expectations, Verdict
from .result import SimResult
from .scenario import Scenario, load_scenario
from .ssp import extracted_ssp


@dataclass(frozen=True)
class Ordering:
    metric: str
    axis: str
    ascending: list[str]
    source: str
    expect: Expectations = field(default_factory=dict, compare=False)

    @property
    def key(self) -> str:
        return f"ordering:{self.axis}.{self.metric}:{'<'.join(self.ascending)}"


@dataclass(frozen=True)
class Ratio:
    metric: str
    axis: str
    scenario: str
    baseline: str
    paper: float
    range: tuple[float, float]
    source: str
    expect: Expectations = field(default_factory=dict, compare=False)

    @property
    def key(self) -> str:
        return f"ratio:{self.scenario}/{self.baseline}:{self.axis}.{self.metric}"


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
    # "paper" (the paper's own assumptions) or "rig" (a realistic machine, decided over
    # `draws` seeded draws of `uncertainty` from `draw_seed`, orderings with `margin`).
    condition: str = "paper"
    draws: int = 0
    draw_seed: int = 0
    margin: float = 0.0
    uncertainty: list[dict[str, Any]] = field(default_factory=list)
    # A rig family's settings of every run, not drawn: [{target, value, source}].
    fixed: list[dict[str, Any]] = field(default_factory=list)
    # A rig family's paper family (by default its id without ``_rig``); None for a paper family.
    paper_family: str | None = None


def load_family(path: str | Path) -> Family:
    path = Path(path)
    d: dict[str, Any] = json.loads(path.read_text())
    scenarios = [load_scenario(path.parent / name) for name in d["scenarios"]]
    paper = {r["scenario"]: (r["label"], dict(r["values"])) for r in d["paper"]["rows"]}
    orderings = [Ordering(o["metric"], o["axis"], list(o["ascending"]), o["source"],
                          checks.parse_expectations(o, f"{path}: ordering"))
                 for o in d["orderings"]]
    ratios = [Ratio(r["metric"], r["axis"], r["scenario"], r["baseline"], float(r["paper"]),
                    (float(r["range"][0]), float(r["range"][1])), r["source"],
                    checks.parse_expectations(r, f"{path}: ratio"))
              for r in d["ratios"]]
    # The packager writes each check's key; ours must be the same (one key per check).
    parsed: list[Ordering | Ratio] = [*orderings, *ratios]
    for c, raw in zip(parsed, [*d["orderings"], *d["ratios"]]):
        if raw.get("key", c.key) != c.key:
            raise ValueError(f"{path}: check key {raw['key']!r}, expected {c.key!r}")
    return Family(
        id=d["id"], seed=d["seed"], title=d["title"], scenarios=scenarios,
        paper_source=d["paper"]["source"], paper=paper, orderings=orderings, ratios=ratios,
        notes=d.get("notes", ""), path=path,
        condition=str(d.get("condition", "paper")), draws=int(d.get("draws", 0)),
        draw_seed=int(d.get("draw_seed", 0)), margin=float(d.get("margin", 0.0)),
        uncertainty=list(d.get("uncertainty", [])), fixed=list(d.get("fixed", [])),
        paper_family=d.get("paper_family"),
    )


Metrics = dict[str, dict[str, dict[str, float]]]  # scenario -> axis -> metric -> value


def metric_value(m: Metrics, scenario: str, axis: str, metric: str) -> float:
    """``metric`` of ``axis`` in ``scenario``; an axis of several names joined by ``+`` is the
    mean of the metric over them."""
    parts = axis.split("+")
    return sum(m[scenario][a][metric] for a in parts) / len(parts)


def ordering_checks(fam: Family, m: Metrics) -> list[Check]:
    """One check per ordering: the metric strictly ascending along the scenarios."""
    return [checks.ordering_check(o.key, o.axis, o.metric, o.ascending,
                                  [metric_value(m, s, o.axis, o.metric) for s in o.ascending],
                                  o.source, o.expect)
            for o in fam.orderings]


def ratio_value(r: Ratio, m: Metrics) -> float:
    base = m[r.baseline][r.axis][r.metric]
    return m[r.scenario][r.axis][r.metric] / base if base > 0 else math.inf


def ratio_checks(fam: Family, m: Metrics) -> list[Check]:
    """One check per ratio band (a zero baseline gives inf: no pass)."""
    return [checks.ratio_check(r.key, ratio_value(r, m), r.range, r.paper, r.source, r.expect)
            for r in fam.ratios]


def family_checks(fam: Family, m: Metrics) -> list[Check]:
    """Every check of the family: each scenario's bands, the orderings, the ratios."""
    out = [c for sc in fam.scenarios for c in checks.scenario_checks(sc, m[sc.id])]
    out += ordering_checks(fam, m) + ratio_checks(fam, m)
    keys = [c.key for c in out]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise ValueError(f"family {fam.id}: checks with the same key: {sorted(dup)}")
    return out


@dataclass
class FamilyRun:
    family: Family
    master: str
    results: dict[str, SimResult]
    metrics: Metrics
    checks: list[Check]
    overrides: ov.Overrides = field(default_factory=dict)

    @property
    def verdicts(self) -> list[Verdict]:
        return checks.verdicts(self.checks, self.master)

    @property
    def failures(self) -> list[str]:
        """The checks not as recorded (empty: every check holds or fails as expected)."""
        return checks.problems(self.verdicts)

    def band_checks(self, scenario: str, axis: str) -> list[Check]:
        return [c for c in self.checks
                if c.kind == "band" and c.key.startswith(f"{scenario}:{axis}.")]


def run_scenario(sc: Scenario, which: str,
                 settings: Sequence[ov.Setting] = ()) -> SimResult:
    with extracted_ssp(sc.ssp) as system:
        record = master.all_outputs(system)
        if which != "fmpy":
            if settings:
                raise ov.OverrideError(ov.ONLY_FMPY)
            return cosim.run(sc, system, record)
        overrides = ov.check(settings, system)
        return master.run(sc, system, record, overrides=overrides)


def check_settings(fam: Family, settings: Sequence[ov.Setting]) -> ov.Overrides:
    """``settings`` checked against every scenario of ``fam`` (raises ``OverrideError``
    naming the scenario); the overrides, the same for every scenario."""
    out: ov.Overrides = {}
    for sc in fam.scenarios:
        with extracted_ssp(sc.ssp) as system:
            try:
                out = ov.check(settings, system)
            except ov.OverrideError as e:
                raise ov.OverrideError(f"{sc.id}: {e}") from None
    return out


def run_family(fam: Family, which: str = "fmpy",
               settings: Sequence[ov.Setting] = ()) -> FamilyRun:
    overrides = check_settings(fam, settings) if settings else {}
    results = {sc.id: run_scenario(sc, which, settings) for sc in fam.scenarios}
    m = {sc.id: metrics.compute_metrics(results[sc.id], sc) for sc in fam.scenarios}
    return FamilyRun(fam, which, results, m, family_checks(fam, m), overrides)


TABLE_METRICS = ("max_abs_error", "mean_abs_error", "std_abs_error", "rmse")
ACTIVITY_METRICS = ("command_variation", "command_reversals")


def _label(fam: Family, sc: Scenario) -> str:
    return fam.paper[sc.id][0] if sc.id in fam.paper else sc.controller


def markdown(run: FamilyRun) -> str:
    fam = run.family
    axes = [a.name for a in fam.scenarios[0].axes]
    lines = [f"# {fam.title}", "", f"family `{fam.id}`, master {run.master}; paper: "
             f"{fam.paper_source}", ""]
    if run.overrides:
        lines += [f"Set on the command line (--set), in every scenario: "
                  f"{ov.describe(run.overrides)}", ""]
    for axis in axes:
        unit = next(a.unit for a in fam.scenarios[0].axes if a.name == axis)
        scale, shown = (1e3, "mm") if unit == "m" else (1.0, unit)
        # Valve activity next to the tracking error, where the axis names its commands.
        activity = [mt for mt in ACTIVITY_METRICS
                    if any(mt in run.metrics[sc.id][axis] for sc in fam.scenarios)]
        head = " | ".join([f"{mt} ours | paper" for mt in TABLE_METRICS]
                          + [f"{mt} (1/s)" for mt in activity])
        lines += [f"## axis {axis} ({shown})", "",
                  f"| controller | scenario | {head} | bands |",
                  "|---|---|" + "---|---|" * len(TABLE_METRICS) + "---|" * len(activity)
                  + "---|"]
        for sc in fam.scenarios:
            vals = run.metrics[sc.id][axis]
            paper = fam.paper.get(sc.id, ("", {}))[1]
            cells = []
            for mt in TABLE_METRICS:
                ours = f"{vals[mt] * scale:.4g}"
                p = f"{paper[mt] * scale:.4g}" if mt in paper else ""
                cells.append(f"{ours} | {p}")
            cells += [f"{vals[mt]:.4g}" if mt in vals else "" for mt in activity]
            vs = checks.verdicts(run.band_checks(sc.id, axis), run.master)
            failed = [v for v in vs if not v.check.holds]
            unexpected = [v for v in vs if not v.ok]
            verdict = ("pass" if not failed else
                       f"**{len(unexpected)} FAIL**" if unexpected else
                       f"{len(failed)} expected failure{'s' if len(failed) > 1 else ''}")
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
    vs = run.verdicts
    for v in vs:
        if v.check.kind != "band":
            lines.append(f"- {v.status}: {v.check.detail}")
    lines.append("")
    lines += checks.expected_failures_markdown(vs)
    if run.failures:
        lines += ["Not as recorded:"] + [f"- {f}" for f in run.failures]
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
        plots = optional.plots()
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
        "checks": [{"key": v.check.key, "kind": v.check.kind, "holds": v.check.holds,
                    "value": v.check.value, "side": v.check.side, "status": v.status,
                    "paper_ratio": v.check.paper_ratio,
                    "reason": (e.reason if (e := v.check.expected(run.master)) else None)}
                   for v in run.verdicts],
        "failures": run.failures,
        **({"set": ov.as_json(run.overrides)} if run.overrides else {}),
    }, indent=2, allow_nan=True) + "\n")
    written += [md_path, js_path] + pngs
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="excavator-fmu family", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("families", type=Path, nargs="+", help="dist/<family>.family.json")
    ap.add_argument("--master", choices=("fmpy", "libcosim"), default="fmpy")
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 when a check is not as recorded (see checks.py)")
    ap.add_argument("--draws", type=int, default=None,
                    help="rig families: this many draws instead of the family's (a quick look; "
                         "the claims are decided over the family's own number)")
    ap.add_argument("--workers", type=int, default=2,
                    help="rig families: Dask workers on this machine (1: serial)")
    ap.add_argument("--scheduler", default=None,
                    help="rig families: the address of a running Dask scheduler")
    ap.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                    help="override a parameter or input of a component in every scenario "
                         "(repeatable; paper families, fmpy master); exit 3 when not valid")
    args = ap.parse_args(argv)
    try:
        settings = ov.from_command_line(args.set, args.master)
    except ov.OverrideError as e:
        print(f"error: {e}", file=sys.stderr)
        return ov.EXIT_BAD_OVERRIDE
    if not args.no_plot:
        try:
            optional.plots()
        except optional.MissingExtra as e:
            print(f"error: {e} (or --no-plot)", file=sys.stderr)
            return 2
    failed = False
    done: dict[str, Family] = {}
    for path in args.families:
        fam = load_family(path)
        done[fam.id] = fam
        if fam.condition == "rig":
            if settings:
                print(f"error: family {fam.id}: --set is for paper families (a rig family "
                      f"draws its plant parameters)", file=sys.stderr)
                return ov.EXIT_BAD_OVERRIDE
            failed = _run_rig(fam, args) or failed
            continue
        try:
            check_settings(fam, settings)
        except ov.OverrideError as e:
            print(f"error: family {fam.id}: {e}", file=sys.stderr)
            return ov.EXIT_BAD_OVERRIDE
        try:
            run = run_family(fam, args.master, settings)
        except Exception as e:  # noqa: BLE001 - the CLI reports any failure of a run
            print(f"error: family {fam.id} ({args.master}): {e}", file=sys.stderr)
            return 2
        files = write(run, args.results, plot=not args.no_plot)
        print(markdown(run))
        print("wrote " + ", ".join(str(f) for f in files))
        failed = failed or bool(run.failures)
    if not settings and args.master == "fmpy":
        _side_by_side(done, args.results)
    return 1 if failed and args.check else 0


def _side_by_side(done: dict[str, Family], results: Path) -> None:
    """For each paper family run here together with its ``<family>_rig``: the two conditions
    side by side (the paper's figure, ours under the paper's assumptions, ours on the rig) in
    ``<results>/<family>_conditions.md``, as docs/results.md has them."""
    from . import conditions

    for rid, rigf in done.items():
        paper = done.get(rigf.paper_family or "")
        if rigf.condition != "rig" or paper is None or paper.condition != "paper":
            continue
        pres = json.loads((results / f"{paper.id}.json").read_text())
        rres = json.loads((results / f"{rid}.json").read_text())
        path = results / f"{paper.id}_conditions.md"
        path.write_text(conditions.section(paper, rigf, pres, rres) + "\n")
        print(f"wrote {path} (both conditions side by side)")


def _run_rig(fam: Family, args: argparse.Namespace) -> bool:
    """Run a rig family over its draws; write ``<family>.md`` and ``.json``. True when a
    claim is not as recorded."""
    from . import rig

    try:
        run = rig.run_rig(fam, n=args.draws, workers=args.workers, scheduler=args.scheduler,
                          progress=True)
    except Exception as e:  # noqa: BLE001 - the CLI reports any failure of a run
        print(f"error: family {fam.id} (rig): {e}", file=sys.stderr)
        raise SystemExit(2) from None
    args.results.mkdir(parents=True, exist_ok=True)
    md = rig.markdown(run)
    md_path = args.results / f"{fam.id}.md"
    js_path = args.results / f"{fam.id}.json"
    md_path.write_text(md)
    js_path.write_text(json.dumps(rig.to_json(run), indent=1, allow_nan=True) + "\n")
    print(md)
    print(f"wrote {md_path}, {js_path}")
    return bool(run.failures)


if __name__ == "__main__":
    sys.exit(main())

