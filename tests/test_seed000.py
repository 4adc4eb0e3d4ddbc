"""docs/seed000.md's results tables are generated from the committed runs in
results/seed000/trench.json (``scripts/seed000-results``), and those runs are what the models
give now: re-run in the in-process master, every metric equals the committed one."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from excavator_fmu import seed000
from tests.conftest import REPO, in_ci
from tests.conformance.test_third_master import fmu_pack_binary

RESULTS = REPO / "results" / "seed000" / "trench.json"
DOC = REPO / "docs" / "seed000.md"


def test_the_doc_holds_the_tables_of_the_committed_runs() -> None:
    runs = seed000.load(RESULTS)
    doc = DOC.read_text()
    assert seed000.block(runs) in doc, "docs/seed000.md is stale: run scripts/seed000-results"
    assert seed000.rewrite(doc, runs) == doc


def test_a_doc_without_markers_or_a_run_short_of_a_scenario_is_refused(tmp_path: Path) -> None:
    runs = seed000.load(RESULTS)
    with pytest.raises(ValueError, match="block"):
        seed000.rewrite("# no markers\n", runs)
    data = json.loads(RESULTS.read_text())
    dropped = seed000.scenario_ids()[0]
    del data["runs"][dropped]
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
    now = seed000.collect(binary)
    committed = seed000.load(RESULTS)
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
