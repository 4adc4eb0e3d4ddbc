"""Monte Carlo runs of a robustness study: the tasks (scenario × draw), their execution in this
process or on a Dask cluster, and the summary per controller.

A task's result is a flat row: the scenario, the draw's index and values, the status, every
metric of every axis (``<axis>.<metric>``), the number of the scenario's bands held, and where
it ran (``worker``: process id, ``instance_run``: how many runs that worker's instances had
done, counting this one; > 1 means the run started with fmi2Reset). Rows are ordered by
scenario, then draw, whatever order the workers finish in.
"""

from __future__ import annotations

import csv
import logging
import math
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import metrics
from ..scenario import ParamValue, Scenario, split_var
from .distributions import Draw
from .loop import Overrides, cached_loop, drop_loop

Row = dict[str, Any]
PLACEMENT = ("worker", "instance_run")  # where a run happened: not part of its result


@dataclass(frozen=True)
class Task:
    scenario_json: str
    scenario: str
    draw: int
    values: Draw
    # Fixed for every draw (``--set``), set before the draw's values; not part of the row.
    fixed: dict[str, ParamValue] = field(default_factory=dict)


def make_tasks(scenarios: Sequence[Scenario], draws: Sequence[Draw],
               fixed: dict[str, ParamValue] | None = None) -> list[Task]:
    """Every scenario with every draw (the same draws for every controller), each with the
    ``fixed`` values (``comp.var`` -> value)."""
    return [Task(str(sc.path), sc.id, i, d, dict(fixed or {}))
            for sc in scenarios for i, d in enumerate(draws)]


def overrides_of(values: Mapping[str, ParamValue]) -> Overrides:
    out: Overrides = {}
    for target, v in values.items():
        comp, var = split_var(target)
        out.setdefault(comp, {})[var] = v
    return out


def run_task(task: Task) -> Row:
    """Run one task on this worker's cached loop for the scenario."""
    row: Row = {"scenario": task.scenario, "draw": task.draw}
    row.update(task.values)
    loop = cached_loop(task.scenario_json)
    row["worker"] = os.getpid()
    row["instance_run"] = loop.runs + 1
    sc = loop.sc
    try:
        result = loop.run(overrides_of({**task.fixed, **task.values}))
    except Exception as e:  # noqa: BLE001 - a failed run is a result of the study
        drop_loop(task.scenario_json)
        row["status"] = f"failed: {e}".replace("\n", " ")[:300]
        row["bands_held"] = 0
        row["bands_total"] = len(sc.bands)
        return row
    m = metrics.compute_metrics(result, sc)
    failures = metrics.check_bands(m, sc.bands)
    row["status"] = "ok"
    for axis, values in m.items():
        for name, v in values.items():
            row[f"{axis}.{name}"] = v
    row["bands_held"] = len(sc.bands) - len(failures)
    row["bands_total"] = len(sc.bands)
    return row


def _ordered(rows: Iterable[Row], scenario_order: Sequence[str]) -> list[Row]:
    pos = {s: i for i, s in enumerate(scenario_order)}
    return sorted(rows, key=lambda r: (pos[r["scenario"]], r["draw"]))


def _progress(total: int, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, disable=not enabled, unit="run", desc="study", leave=False)


def run_serial(tasks: Sequence[Task], progress: bool = False) -> list[Row]:
    rows = []
    with _progress(len(tasks), progress) as bar:
        for t in tasks:
            rows.append(run_task(t))
            bar.update(1)
    return _ordered(rows, list(dict.fromkeys(t.scenario for t in tasks)))


def local_cluster(workers: int) -> Any:
    """A LocalCluster of ``workers`` processes, one thread each (one FMU instance set each)."""
    from distributed import LocalCluster

    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                        dashboard_address=None, silence_logs=logging.ERROR)


def run_dask(tasks: Sequence[Task], scheduler: str | None = None, workers: int = 2,
             progress: bool = False,
             on_client: Callable[[Any], None] | None = None) -> list[Row]:
    """Run the tasks on the Dask scheduler at ``scheduler`` (any cluster whose workers see the
    same paths, e.g. a shared file system), or on a new LocalCluster of ``workers``."""
    from distributed import Client, as_completed

    cluster = None if scheduler else local_cluster(workers)
    try:
        with Client(scheduler if scheduler else cluster) as client:
            if on_client is not None:
                on_client(client)
            futures = client.map(run_task, list(tasks), pure=False)
            rows = []
            with _progress(len(futures), progress) as bar:
                for fut in as_completed(futures):
                    rows.append(fut.result())
                    bar.update(1)
    finally:
        if cluster is not None:
            cluster.close()
    return _ordered(rows, list(dict.fromkeys(t.scenario for t in tasks)))


def result_view(rows: Sequence[Row]) -> list[Row]:
    """The rows without where they ran: equal for equal results on any cluster."""
    return [{k: v for k, v in r.items() if k not in PLACEMENT} for r in rows]


def columns(rows: Sequence[Row]) -> list[str]:
    cols: list[str] = []
    for r in rows:
        cols += [k for k in r if k not in cols]
    return cols


def write_csv(rows: Sequence[Row], path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = columns(rows)
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    return path


@dataclass(frozen=True)
class MetricStats:
    n: int
    mean: float
    sd: float
    p05: float
    p50: float
    p95: float
    max: float


def stats(values: Sequence[float]) -> MetricStats:
    a = np.asarray([v for v in values if not math.isnan(v)], dtype=float)
    if a.size == 0:
        nan = math.nan
        return MetricStats(0, nan, nan, nan, nan, nan, nan)
    p05, p50, p95 = (float(x) for x in np.percentile(a, [5, 50, 95]))
    return MetricStats(int(a.size), float(a.mean()), float(a.std()), p05, p50, p95,
                       float(a.max()))


@dataclass
class ControllerSummary:
    scenario: str
    runs: int
    failed: int
    in_bands: int  # runs holding every band of the scenario
    bands_total: int
    metrics: dict[str, MetricStats]

    @property
    def share_in_bands(self) -> float:
        """NaN when the scenario has no band (nothing to be inside)."""
        return self.in_bands / self.runs if self.runs and self.bands_total else math.nan


def summarise(rows: Sequence[Row], metric_names: Sequence[str]) -> list[ControllerSummary]:
    """Per scenario: the distribution of each ``<axis>.<metric>`` over its ok runs and the
    share of runs inside every band (a failed run is outside)."""
    out = []
    for scenario in dict.fromkeys(r["scenario"] for r in rows):
        mine = [r for r in rows if r["scenario"] == scenario]
        ok = [r for r in mine if r["status"] == "ok"]
        total = int(mine[0]["bands_total"])
        held = sum(1 for r in ok if r["bands_held"] == total)
        ms = {m: stats([float(r[m]) for r in ok if m in r]) for m in metric_names}
        out.append(ControllerSummary(scenario, len(mine), len(mine) - len(ok), held, total, ms))
    return out
