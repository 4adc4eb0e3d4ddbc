"""Robustness study (python/excavator_fmu/studies): seeded draws, the plan's check against the model
descriptions, instance reuse with fmi2Reset, and a small study on a Dask LocalCluster equal to
a serial run's and to fresh-instance runs."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import require
from excavator_fmu import master, metrics
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp
from excavator_fmu.studies import montecarlo, plans, robustness
from excavator_fmu.studies.distributions import ParamSpec, TruncNormal, Uniform, draw_table
from excavator_fmu.studies.loop import ReusableLoop

SCENARIOS = ("servo_sine_pid", "servo_sine_blbac")


def comparable(rows: list[dict]) -> list[dict]:
    """The rows without where they ran, NaN written as a marker (NaN != NaN)."""
    return [{k: ("NaN" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()}
            for r in montecarlo.result_view(rows)]


def test_draw_table_is_seeded_and_inside_the_support() -> None:
    specs = [ParamSpec("a.x", Uniform(1.0, 2.0), "", "x"),
             ParamSpec("a.y", TruncNormal(0.0, 1.0, -0.5, 0.5), "", "y")]
    t1, t2 = draw_table(specs, 200, 5), draw_table(specs, 200, 5)
    assert t1 == t2
    assert draw_table(specs, 200, 6) != t1
    xs = np.array([d["a.x"] for d in t1])
    ys = np.array([d["a.y"] for d in t1])
    assert ((1.0 <= xs) & (xs <= 2.0)).all() and ((-0.5 <= ys) & (ys <= 0.5)).all()
    assert xs.std() > 0.2 and ys.std() > 0.1  # really drawn, not constant
    with pytest.raises(ValueError):
        draw_table(specs, 0, 1)


@pytest.fixture(scope="module")
def servo(dist: Path) -> list:
    return [load_scenario(require(dist / f"{s}.json")) for s in SCENARIOS]


def test_plan_is_checked_against_the_model_description(servo: list,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    sc = servo[0]
    with extracted_ssp(sc.ssp) as system:
        plan = plans.plan_for(sc, system)
        assert [p.target for p in plan] == [p.target for p in plans.PLANS["servo002"]]
        bad = [
            ParamSpec("plant.no_such_var", Uniform(0, 1), "", "missing"),
            ParamSpec("plant.u", Uniform(0, 1), "V", "a connected input"),
            ParamSpec("plant.y", Uniform(0, 1), "m", "an output"),
            ParamSpec("plant.beta_e", Uniform(1e7, 1e9), "Pa", "below the declared min"),
        ]
        for spec in bad:
            monkeypatch.setitem(plans.PLANS, "servo002", [spec])
            with pytest.raises(plans.PlanError):
                plans.plan_for(sc, system)


def test_reused_instances_equal_fresh_ones(servo: list) -> None:
    sc = servo[1]
    draws = draw_table(plans.PLANS["servo002"], 2, 3)
    loop = ReusableLoop(sc)
    try:
        for d in draws + [{}]:
            ov = montecarlo.overrides_of(d)
            reused = loop.run(ov)
            with extracted_ssp(sc.ssp) as system:
                fresh = master.run(sc, system, overrides=ov)
            for q, v in reused.signals.items():
                assert np.array_equal(v, fresh[q]), (q, d)
        assert loop.runs == 3
    finally:
        loop.close()


def test_dask_study_equals_serial_run(servo: list) -> None:
    draws = draw_table(plans.PLANS["servo002"], 4, 11)
    tasks = montecarlo.make_tasks(servo, draws)
    on_dask = montecarlo.run_dask(tasks, workers=2)
    serial = montecarlo.run_serial(tasks)
    assert len(on_dask) == len(serial) == 8
    assert comparable(on_dask) == comparable(serial)
    assert max(r["instance_run"] for r in on_dask) > 1  # some runs started with fmi2Reset
    assert all(r["status"] == "ok" for r in serial)
    # and equal to fresh instances on the harness master
    for r in serial[:: 3]:
        sc = next(s for s in servo if s.id == r["scenario"])
        with extracted_ssp(sc.ssp) as system:
            res = master.run(sc, system, overrides=montecarlo.overrides_of(draws[r["draw"]]))
        m = metrics.compute_metrics(res, sc)
        assert r["y.max_abs_error"] == m["y"]["max_abs_error"]
        assert r["y.rmse"] == m["y"]["rmse"]
    # the drawn parameters reach the plant: every draw gives a different error
    pid = [r["y.rmse"] for r in serial if r["scenario"] == "servo_sine_pid"]
    assert len(set(pid)) == 4


def test_cli_writes_rows_and_summary(dist: Path, tmp_path: Path) -> None:
    rc = robustness.main(["servo_sine_pid", "servo_sine_blbac", "--quick", "--serial",
                          "--dist", str(dist), "--results", str(tmp_path), "--name", "t",
                          "--no-progress", "--no-plot"])
    assert rc == 0
    with (tmp_path / "study_t.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8 and {r["scenario"] for r in rows} == set(SCENARIOS)
    md = (tmp_path / "study_t.md").read_text()
    for sc in SCENARIOS:
        mine = [r for r in rows if r["scenario"] == sc]
        inside = sum(r["bands_held"] == r["bands_total"] for r in mine)
        assert f"| `{sc}` | 4 | 0 |" in md and f"{inside}/4" in md
        vals = [float(r["y.rmse"]) for r in mine]
        assert f"{np.mean(vals) * 1e3:.4g}" in md
        assert all(math.isfinite(v) for v in vals)


def test_study_runs_on_a_scheduler_address(servo: list) -> None:
    """``--scheduler ADDRESS``: the same tasks on an already running cluster, by its address."""
    from distributed import Client

    draws = draw_table(plans.PLANS["servo002"], 2, 4)
    tasks = montecarlo.make_tasks(servo[:1], draws)
    seen: list[int] = []
    with montecarlo.local_cluster(1) as cluster:
        rows = montecarlo.run_dask(tasks, scheduler=cluster.scheduler_address,
                                   on_client=lambda c: seen.append(len(c.scheduler_info()
                                                                        ["workers"])))
        with Client(cluster.scheduler_address) as client:  # the cluster outlives the study
            assert len(client.scheduler_info()["workers"]) == 1
    assert seen == [1]
    assert comparable(rows) == comparable(montecarlo.run_serial(tasks))
    assert [r["instance_run"] for r in rows] == [1, 2]  # one worker: the second run reset


@pytest.mark.fmu
def test_bench_writes_every_masters_column(tmp_path: Path) -> None:
    """``excavator-fmu bench`` on one scenario, every master side by side (times are read, never
    asserted): the table has the scenario's row with a number in each master's column."""
    import json
    import shutil
    import subprocess

    from excavator_fmu.studies import bench
    from tests.conftest import REPO, dist_dir
    from tests.conformance.test_third_master import fmu_pack_binary

    cargo = shutil.which("cargo")
    if cargo is None or not fmu_pack_binary().exists():
        pytest.skip("cargo or the packager's fmu-pack is missing")
    built = subprocess.run([cargo, "build", "--quiet", "-p", "fmi-host", "--bin", "fmi-master"],
                           check=False, cwd=REPO, capture_output=True, text=True, timeout=1200)
    assert built.returncode == 0, built.stderr[-2000:]
    rc = bench.main(["servo_sine_pid", "--dist", str(dist_dir()), "--results", str(tmp_path),
                     "--master-bin", str(fmu_pack_binary().parents[2] / "debug" / "fmi-master"),
                     "--pack-bin", str(fmu_pack_binary()), "--no-dask"])
    assert rc == 0
    row = json.loads((tmp_path / "bench.json").read_text())["scenarios"][0]
    assert row["scenario"] == "servo_sine_pid"
    for key in ("rust_rtf", "fmpy_rtf", "fixed_rtf", "adaptive_rtf"):
        assert row[key] > 0, key
    assert "| `servo_sine_pid` |" in (tmp_path / "bench.md").read_text()
