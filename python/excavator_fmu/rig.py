"""Rig families: every claim of a ``rig`` family decided over its seeded draws.

A rig family (``condition: "rig"`` in ``dist/<family>.family.json``) states its uncertainty
(``component.variable``, distribution, source), the number of draws, the draw seed and the
least margin of an ordering. Every scenario (controller) runs every draw, so the runs are
matched pairs, on the Dask study code (``studies/montecarlo.py``: one FMU instance set per
worker, reused with fmi2Reset).

Decisions over the draws (``n`` draws, ``x_s[i]`` the metric of scenario ``s`` in draw ``i``):

- ordering ``a < b < c``: every neighbour pair holds when the one-sided Wilcoxon signed-rank
  test of ``x_b[i] - x_a[i] > 0`` gives p < ``ALPHA`` *and* the median of the paired ratios
  ``x_a[i] / x_b[i]`` is below ``1 - margin``. The check's figure is the worst pair's median
  ratio over ``1 - margin`` (below 1: the margin is met), its p-value the worst pair's.
- ratio: the median over the draws of the paired ratio, inside the band; p5 and p95 reported.
- bands: the paper's bands apply to the ``paper`` condition; on the rig each band is reported
  (the share of draws inside it), not judged.

A run that fails counts as infinitely bad for its controller in that draw. The nominal run (no
draw) is reported beside the draws, never the check.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import fmpy
import numpy as np

from . import checks
from . import overrides as ov
from .checks import Check, Verdict
from .family import Family, FamilyRun, check_settings, run_family
from .scenario import ParamValue, Scenario, split_var
from .ssp import extracted_ssp
from .studies import montecarlo

ALPHA = 0.05
Draw = dict[str, float | int]


@dataclass(frozen=True)
class Uncertain:
    target: str
    kind: str  # uniform | normal | seed
    params: dict[str, float]
    source: str

    @property
    def support(self) -> tuple[float, float] | None:
        if self.kind == "seed":
            return None
        return self.params["lo"], self.params["hi"]

    def sample(self, rng: np.random.Generator, i: int) -> float | int:
        p = self.params
        if self.kind == "uniform":
            return float(rng.uniform(p["lo"], p["hi"]))
        if self.kind == "normal":
            while True:
                x = float(rng.normal(p["mean"], p["sd"]))
                if p["lo"] <= x <= p["hi"]:
                    return x
        return int(p["base"]) + i

    def describe(self) -> str:
        p = self.params
        if self.kind == "uniform":
            return f"uniform [{p['lo']:g}, {p['hi']:g}]"
        if self.kind == "normal":
            return f"normal({p['mean']:g}, sd {p['sd']:g}) in [{p['lo']:g}, {p['hi']:g}]"
        return f"seed {int(p['base'])} + draw"


def uncertainty(fam: Family) -> list[Uncertain]:
    out = []
    for u in fam.uncertainty:
        d = dict(u["distribution"])
        kind = str(d.pop("kind"))
        if kind not in ("uniform", "normal", "seed"):
            raise ValueError(f"family {fam.id}: {u['target']}: unknown distribution {kind!r}")
        out.append(Uncertain(str(u["target"]), kind, {k: float(v) for k, v in d.items()},
                             str(u["source"])))
    return out


def fixed_settings(fam: Family) -> list[ov.Setting]:
    """The family's fixed settings as ``--set`` settings (checked like them against every
    scenario's model descriptions: causality, type, range)."""
    out = []
    for x in fam.fixed:
        comp, var = split_var(str(x["target"]))
        v = x["value"]
        out.append(ov.Setting(comp, var, str(v).lower() if isinstance(v, bool) else repr(v)))
    return out


def fixed_values(fam: Family) -> dict[str, ParamValue]:
    """``comp.var`` -> value of every fixed setting, checked against every scenario."""
    checked = check_settings(fam, fixed_settings(fam)) if fam.fixed else {}
    return {f"{c}.{v}": val for c, vs in checked.items() for v, val in vs.items()}


def draw_table(specs: Sequence[Uncertain], n: int, seed: int) -> list[Draw]:
    """``n`` draws from one PCG64 generator seeded with ``seed``, quantity by quantity in the
    declared order: the same table on any machine and any number of workers."""
    if n <= 0:
        raise ValueError("the number of draws must be positive")
    rng = np.random.default_rng(seed)
    return [{s.target: s.sample(rng, i) for s in specs} for i in range(n)]


def target_problems(sc: Scenario, specs: Sequence[Uncertain]) -> list[str]:
    """Each drawn target must be a parameter of the scenario's component, or an input no
    connection drives, of a matching type, with its support inside the declared range."""
    problems = []
    driven = {b for _, b in sc.connections}
    with extracted_ssp(sc.ssp) as system:
        for spec in specs:
            comp, var = split_var(spec.target)
            if comp not in system.components:
                problems.append(f"{sc.id}: {spec.target}: no component {comp!r}")
                continue
            md = fmpy.read_model_description(str(system.components[comp].fmu_path))
            v = next((x for x in md.modelVariables if x.name == var), None)
            if v is None:
                problems.append(f"{sc.id}: {spec.target} is not declared by {md.modelName}")
                continue
            if v.causality == "input" and spec.target in driven:
                problems.append(f"{sc.id}: {spec.target} is driven by a connection")
            elif v.causality not in ("input", "parameter"):
                problems.append(f"{sc.id}: {spec.target} has causality {v.causality}")
            want = "Integer" if spec.kind == "seed" else "Real"
            if v.type != want:
                problems.append(f"{sc.id}: {spec.target} is {v.type}, drawn as {want}")
            sup = spec.support
            if sup is not None:
                vmin = float(v.min) if v.min is not None else -math.inf
                vmax = float(v.max) if v.max is not None else math.inf
                if sup[0] < vmin or sup[1] > vmax:
                    problems.append(f"{sc.id}: {spec.target} drawn in [{sup[0]:g}, {sup[1]:g}], "
                                    f"declared [{vmin:g}, {vmax:g}]")
    return problems


# --- statistics ---------------------------------------------------------------------------------

def wilcoxon_greater(d: Sequence[float]) -> float:
    """One-sided p-value of the Wilcoxon signed-rank test that the paired differences ``d``
    are centred above 0 (zeros dropped; 1.0 when nothing is left). A difference of +/-inf (a
    failed run) ranks above every finite one: the test uses only the ranks of |d|."""
    from scipy.stats import wilcoxon

    a = np.asarray(d, dtype=float)
    a = a[(a != 0) & ~np.isnan(a)]
    if a.size == 0:
        return 1.0
    finite = np.abs(a[np.isfinite(a)])
    big = 2.0 * float(finite.max()) + 1.0 if finite.size else 1.0
    a = np.where(np.isinf(a), np.sign(a) * big, a)
    return float(wilcoxon(a, alternative="greater").pvalue)


def paired_ratios(x: Sequence[float], y: Sequence[float]) -> np.ndarray:
    """x[i] / y[i], with equal values a tie (0/0 and inf/inf = 1: neither run settles, say)
    and x/0 = inf (a failed run is inf)."""
    out = []
    for a, b in zip(x, y):
        out.append(1.0 if a == b else a / b if b != 0 else math.inf)
    return np.asarray(out, dtype=float)


@dataclass(frozen=True)
class Spread:
    n: int
    mean: float
    p05: float
    p50: float
    p95: float

    def as_dict(self) -> dict[str, float]:
        return {"n": self.n, "mean": self.mean, "p05": self.p05, "p50": self.p50,
                "p95": self.p95}


def spread(values: Sequence[float] | np.ndarray) -> Spread:
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return Spread(0, math.nan, math.nan, math.nan, math.nan)
    fin = a[np.isfinite(a)]
    mean = float(fin.mean()) if fin.size == a.size else math.inf
    # Linear interpolation, except across a failed run's inf (no interpolation there).
    method: Literal["linear", "inverted_cdf"] = \
        "linear" if fin.size == a.size else "inverted_cdf"
    p05, p50, p95 = (float(v) for v in np.percentile(a, [5, 50, 95], method=method))
    return Spread(int(a.size), mean, p05, p50, p95)


@dataclass(frozen=True)
class RigStat:
    """What decided one check over the draws."""

    key: str
    statistic: float  # the check's figure (see the module docstring)
    p_value: float | None
    margin: float | None
    ratio: Spread | None  # the paired ratio's spread (worst pair of an ordering)

    def as_dict(self) -> dict[str, Any]:
        return {"key": self.key, "statistic": self.statistic, "p_value": self.p_value,
                "margin": self.margin,
                "ratio": None if self.ratio is None else self.ratio.as_dict()}


Samples = dict[str, dict[str, list[float]]]  # scenario -> "axis.metric" -> per draw


def _values(samples: Samples, scenario: str, axis: str, metric: str) -> list[float]:
    parts = axis.split("+")
    cols = [samples[scenario][f"{a}.{metric}"] for a in parts]
    return [sum(v) / len(v) for v in zip(*cols)]


def rig_checks(fam: Family, samples: Samples, alpha: float = ALPHA
               ) -> tuple[list[Check], list[RigStat]]:
    """The family's orderings and ratios decided over the draws."""
    out: list[Check] = []
    stats: list[RigStat] = []
    need = 1.0 - fam.margin
    for o in fam.orderings:
        worst_v, worst_p, worst_r = -math.inf, 0.0, None
        holds = True
        shown = []
        for a, b in zip(o.ascending, o.ascending[1:]):
            x, y = _values(samples, a, o.axis, o.metric), _values(samples, b, o.axis, o.metric)
            r = paired_ratios(x, y)
            p = wilcoxon_greater([0.0 if u == v else v - u for u, v in zip(x, y)])
            med = float(np.median(r))
            v = med / need
            ok = p < alpha and v < 1.0
            holds = holds and ok
            shown.append(f"{a} / {b}: median {med:.4g}, p {p:.3g}")
            if v > worst_v or (v == worst_v and p > worst_p):
                worst_v, worst_r = v, r
            worst_p = max(worst_p, p)
        detail = (f"{o.key} over {len(worst_r) if worst_r is not None else 0} draws: "
                  + "; ".join(shown) + f" (needs p < {alpha:g} and median < {need:.3g})"
                  + ("" if holds else " (does not hold)") + f" (source: {o.source})")
        out.append(Check(o.key, "ordering", holds, worst_v, None if holds else "above", detail,
                         o.expect))
        stats.append(RigStat(o.key, worst_v, worst_p, fam.margin,
                             None if worst_r is None else spread(worst_r)))
    for rt in fam.ratios:
        r = paired_ratios(_values(samples, rt.scenario, rt.axis, rt.metric),
                          _values(samples, rt.baseline, rt.axis, rt.metric))
        med = float(np.median(r))
        c = checks.ratio_check(rt.key, med, rt.range, rt.paper, rt.source, rt.expect)
        sp = spread(r)
        out.append(Check(c.key, c.kind, c.holds, c.value, c.side,
                         c.detail.replace(" = ", f" (median of {len(r)} draws, p5 {sp.p05:.4g}, "
                                          f"p95 {sp.p95:.4g}) = ", 1), c.expect))
        stats.append(RigStat(rt.key, med, None, None, sp))
    return out, stats


# --- running ------------------------------------------------------------------------------------

TRACKING = ("max_abs_error", "mean_abs_error", "std_abs_error", "rmse", "error_range",
            "overshoot", "settling_time", "relative_rmse", "barrier_violations")
ACTIVITY = ("command_variation", "command_reversals")


def metric_names(scenarios: Sequence[Scenario]) -> list[str]:
    """Every ``axis.metric`` kept per draw: the tracking metrics, and the valve activity of
    an axis that names its commands."""
    return list(dict.fromkeys(f"{ax.name}.{m}" for sc in scenarios for ax in sc.axes
                              for m in TRACKING + (ACTIVITY if ax.commands else ())))


def samples_of(rows: Sequence[montecarlo.Row], scenarios: Sequence[Scenario],
               n: int) -> Samples:
    """Per scenario and ``axis.metric`` the per-draw values (inf for a failed run)."""
    names = metric_names(scenarios)
    out: Samples = {sc.id: {m: [math.inf] * n for m in names} for sc in scenarios}
    for r in rows:
        if r["status"] != "ok":
            continue
        for m in names:
            if m in r:
                out[r["scenario"]][m][int(r["draw"])] = float(r[m])
    return out


@dataclass
class RigRun:
    family: Family
    master: str
    specs: list[Uncertain]
    draws: list[Draw]
    rows: list[montecarlo.Row]
    samples: Samples
    checks: list[Check]
    stats: list[RigStat]
    nominal: FamilyRun | None = None
    band_shares: dict[str, float] = field(default_factory=dict)

    @property
    def verdicts(self) -> list[Verdict]:
        return checks.verdicts(self.checks, self.master)

    @property
    def failures(self) -> list[str]:
        return checks.problems(self.verdicts)

    @property
    def failed_runs(self) -> int:
        return sum(1 for r in self.rows if r["status"] != "ok")


def run_rig(fam: Family, n: int | None = None, workers: int = 1, scheduler: str | None = None,
            progress: bool = False, nominal: bool = True) -> RigRun:
    """Run every scenario of the rig family on ``n`` draws (default: the family's), serially
    (``workers`` 1) or on Dask, and decide its claims."""
    if fam.condition != "rig":
        raise ValueError(f"family {fam.id} is a {fam.condition} family, not a rig family")
    specs = uncertainty(fam)
    problems = [p for sc in fam.scenarios for p in target_problems(sc, specs)]
    if problems:
        raise ValueError(f"family {fam.id}: " + "; ".join(problems))
    fixed = fixed_values(fam)
    n = fam.draws if n is None else n
    table = draw_table(specs, n, fam.draw_seed)
    tasks = montecarlo.make_tasks(fam.scenarios, table, fixed)
    if workers <= 1 and scheduler is None:
        rows = montecarlo.run_serial(tasks, progress)
    else:
        rows = montecarlo.run_dask(tasks, scheduler, workers, progress)
    samples = samples_of(rows, fam.scenarios, n)
    cs, stats = rig_checks(fam, samples)
    shares = {}
    for sc in fam.scenarios:
        mine = [r for r in rows if r["scenario"] == sc.id]
        if sc.bands:
            inside = sum(1 for r in mine if r["status"] == "ok"
                         and r["bands_held"] == r["bands_total"])
            shares[sc.id] = inside / len(mine)
    nom = run_family(fam, settings=fixed_settings(fam)) if nominal else None
    return RigRun(fam, "fmpy", specs, table, rows, samples, cs, stats, nom, shares)


# --- reports ------------------------------------------------------------------------------------

def _scale(unit: str) -> tuple[str, float]:
    return ("mm", 1e3) if unit == "m" else ("deg", 180 / math.pi) if unit == "rad" else (unit, 1.0)


TABLE_METRICS = ("max_abs_error", "mean_abs_error", "std_abs_error", "rmse")


def markdown(run: RigRun) -> str:
    fam = run.family
    lines = [f"# {fam.title}", "",
             f"family `{fam.id}`, condition **rig**: {len(run.draws)} draws (seed "
             f"{fam.draw_seed}, numpy PCG64), the same draws for every controller; orderings "
             f"by a one-sided paired Wilcoxon test (p < {ALPHA:g}) and a margin of "
             f"{100 * fam.margin:g} %; ratios by their median; master {run.master}; "
             f"{run.failed_runs} failed runs. Paper: {fam.paper_source}", "",
             "| drawn | distribution | source |", "|---|---|---|"]
    lines += [f"| `{s.target}` | {s.describe()} | {s.source} |" for s in run.specs]
    lines += [f"| `{x['target']}` | fixed at {x['value']} in every run | {x['source']} |"
              for x in fam.fixed]
    lines.append("")
    for ax in fam.scenarios[0].axes:
        unit, k = _scale(ax.unit)
        head = " | ".join(f"{m} median (p5-p95)" for m in TABLE_METRICS)
        nom = " | ".join(f"{m} nominal" for m in TABLE_METRICS[1:2])
        lines += [f"## axis {ax.name} ({unit})", "", f"| scenario | {head} | {nom} |",
                  "|---|" + "---|" * (len(TABLE_METRICS) + 1)]
        for sc in fam.scenarios:
            cells = []
            for m in TABLE_METRICS:
                sp = spread(run.samples[sc.id][f"{ax.name}.{m}"])
                cells.append(f"{sp.p50 * k:.4g} ({sp.p05 * k:.4g}-{sp.p95 * k:.4g})")
            nominal = ""
            if run.nominal is not None:
                nominal = f"{run.nominal.metrics[sc.id][ax.name]['mean_abs_error'] * k:.4g}"
            lines.append(f"| `{sc.id}` | {' | '.join(cells)} | {nominal} |")
        lines.append("")
    if run.band_shares:
        lines += ["Share of draws inside every band of the scenario (reported, not judged: the "
                  "paper's bands apply to the paper condition):", ""]
        lines += [f"- `{s}`: {100 * v:.0f} %" for s, v in run.band_shares.items()]
        lines.append("")
    lines += ["## Claims over the draws", ""]
    for v in run.verdicts:
        lines.append(f"- {v.status}: {v.check.detail}")
    lines.append("")
    lines += checks.expected_failures_markdown(run.verdicts)
    if run.failures:
        lines += ["Not as recorded:"] + [f"- {f}" for f in run.failures]
    if fam.notes:
        lines += ["", fam.notes]
    return "\n".join(lines) + "\n"


def to_json(run: RigRun) -> dict[str, Any]:
    fam = run.family
    return {
        "family": fam.id, "condition": "rig", "master": run.master, "draws": len(run.draws),
        "draw_seed": fam.draw_seed, "margin": fam.margin, "alpha": ALPHA,
        "declaration": declaration(fam),
        "uncertainty": [{"target": s.target, "distribution": s.describe(), "source": s.source}
                        for s in run.specs],
        "metrics": {sc: {m: spread(v).as_dict() for m, v in ms.items()}
                    for sc, ms in run.samples.items()},
        "nominal": None if run.nominal is None else run.nominal.metrics,
        "checks": [{**st.as_dict(), "holds": c.holds, "side": c.side, "status": v.status,
                    "value": c.value}
                   for st, c, v in zip(run.stats, run.checks, run.verdicts)],
        "band_shares": run.band_shares, "failed_runs": run.failed_runs,
        "failures": run.failures,
    }


def declaration(fam: Family) -> dict[str, Any]:
    """What a committed result was computed for: the family's checks, draws and uncertainty
    (a result whose declaration differs from the current family's is stale)."""
    return {
        "scenarios": [sc.id for sc in fam.scenarios], "draws": fam.draws,
        "draw_seed": fam.draw_seed, "margin": fam.margin, "uncertainty": fam.uncertainty,
        "orderings": [o.key for o in fam.orderings],
        "ratios": [[r.key, list(r.range)] for r in fam.ratios],
        **({"fixed": fam.fixed} if fam.fixed else {}),
    }


def committed_checks(fam: Family, result: dict[str, Any]) -> list[Check]:
    """The checks of a committed full result, with the family's current records: the suite
    judges them without running the draws again."""
    by_key = {c["key"]: c for c in result["checks"]}
    expect = {o.key: o.expect for o in fam.orderings} | {r.key: r.expect for r in fam.ratios}
    out = []
    for key, e in expect.items():
        c = by_key[key]
        out.append(Check(key, "ordering" if key.startswith("ordering:") else "ratio",
                         bool(c["holds"]), float(c["value"]), c["side"],
                         f"{key} (committed result{_of_draws(result)}) = "
                         f"{float(c['value']):.4g}", e))
    return out


def _of_draws(result: dict[str, Any]) -> str:
    return f", {result['draws']} draws" if "draws" in result else ""


def load_result(path: Path) -> dict[str, Any]:
    import json

    return dict(json.loads(path.read_text()))
