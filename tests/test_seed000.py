"""docs/seed000.md's results tables are generated from the committed runs in
results/seed000/trench.json (``scripts/seed000-results``), and those runs are what the models
give now: re-run in the in-process master, every metric equals the committed one."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest

from excavator_fmu import seed000
from tests.conftest import REPO, in_ci
from tests.conformance.test_third_master import fmu_pack_binary

RESULTS = REPO / "results" / "seed000" / "trench.json"
DOC = REPO / "docs" / "seed000.md"


def test_the_doc_holds_the_tables_of_the_committed_runs() -> None:
    runs, variants = seed000.load(RESULTS)
    doc = DOC.read_text()
    assert seed000.block(runs, variants=variants) in doc, \
        "docs/seed000.md is stale: run scripts/seed000-results"
    assert seed000.rewrite(doc, runs, variants=variants) == doc


def test_a_doc_without_markers_or_a_run_short_of_a_scenario_is_refused(tmp_path: Path) -> None:
    runs, variants = seed000.load(RESULTS)
    with pytest.raises(ValueError, match="block"):
        seed000.rewrite("# no markers\n", runs, variants=variants)
    for cut in ("runs", "variants"):
        data = json.loads(RESULTS.read_text())
        if cut == "runs":
            dropped = seed000.scenario_ids()[0]
            del data["runs"][dropped]
        else:
            name = seed000.VARIANTS[0][0]
            dropped = seed000.rig_ids()[0]
            del data["variants"][name][dropped]
        short = tmp_path / "trench.json"
        short.write_text(json.dumps(data))
        with pytest.raises(KeyError, match=dropped):
            seed000.load(short)
        assert seed000.main(["--results", str(short), "--doc", str(DOC)]) == 2


@pytest.mark.fmu
def test_the_committed_runs_are_current() -> None:
    binary = fmu_pack_binary()
    if not binary.is_file():
        if in_ci():
            pytest.fail(f"{binary} is missing: scripts/build-fmus builds it")
        pytest.skip(f"{binary} is missing: run scripts/build-fmus")
    runs, variants = seed000.load(RESULTS)
    pairs = [(seed000.collect(binary), runs)] + \
        [(got, variants[name]) for name, got in seed000.collect_variants(binary).items()]
    for now, committed in pairs:
        _same(now, committed)


def _same(now: dict[str, Any], committed: dict[str, Any]) -> None:
    assert set(now) == set(committed)
    for sid, run in now.items():
        assert run["steps"] == committed[sid]["steps"], sid
        for axis, values in run["metrics"].items():
            for name, x in values.items():
                a, b = float(x), float(committed[sid]["metrics"][axis][name])
                if math.isnan(a):
                    assert math.isnan(b), (sid, axis, name)
                else:
                    assert a == pytest.approx(b, rel=1e-12, abs=1e-300), (sid, axis, name, a, b)
