"""The harness master (excavator_fmu.master) with the FMI 3.0 FMUs of dist/fmi3 (issue 26):
a few cheap scenarios of different seeds run now give the metrics of the FMI 2.0 run, bit for
bit; the committed results/fmi3/metrics.json (scripts/fmi3-metrics) covers every scenario of
dist/, says identical for each (or gives a reason), and is what a fresh run gives; the
command line's --fmi refuses bad input in one line with exit code 2."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Any

import pytest

from excavator_fmu import fmi3_metrics, master, run
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp
from tests.conftest import REPO, require

pytestmark = pytest.mark.fmu

COMMITTED = REPO / "results" / "fmi3" / "metrics.json"

# Cheap scenarios, one per seed (000 excavator, 001 manipulator, 002 servo, 003 boom, 004
# cylinder), each a whole run from start to stop time.
QUICK = ("excavator000_trench_ssa_tsblf", "manip001_sine_pi", "servo_sine_pid",
         "boom003_sine_pid", "cyl004_sine_40c_fl")


@pytest.fixture(scope="module")
def fresh(dist: Path) -> dict[str, dict[str, Any]]:
    """metrics.json's entries of the QUICK scenarios, computed now."""
    return {sid: fmi3_metrics.compare(require(dist / f"{sid}.json")) for sid in QUICK}


@pytest.fixture(scope="module")
def committed() -> dict[str, Any]:
    data: dict[str, Any] = json.loads(COMMITTED.read_text())
    return data


def test_quick_scenarios_have_different_seeds(dist: Path) -> None:
    seeds = {load_scenario(require(dist / f"{sid}.json")).seed for sid in QUICK}
    assert len(seeds) == len(QUICK)


@pytest.mark.parametrize("sid", QUICK)
def test_fmi3_harness_run_gives_the_fmi2_metrics(fresh: dict[str, dict[str, Any]],
                                                 sid: str) -> None:
    entry = fresh[sid]
    assert entry["axes"], sid
    for axis, a in entry["axes"].items():
        assert fmi3_metrics.bits(a["fmi3"]) == fmi3_metrics.bits(a["fmi2"]), (sid, axis)
        # the loop moved: some metric is a finite non-zero number
        assert any(isinstance(v, float) and v not in (0.0,) for v in a["fmi2"].values()), axis
    assert entry["identical"] and entry["signals_identical"], sid


def test_bits_sees_one_ulp_and_nan() -> None:
    x = 0.1
    assert fmi3_metrics.same_bits({"a": {"m": x}}, {"a": {"m": 0.1}})
    assert not fmi3_metrics.same_bits({"a": {"m": x}}, {"a": {"m": math.nextafter(x, 1.0)}})
    assert fmi3_metrics.same_bits(float("nan"), float("nan"))
    assert not fmi3_metrics.same_bits(0.0, -0.0)


def test_committed_file_covers_every_scenario(dist: Path, committed: dict[str, Any]) -> None:
    ids = [p.stem for p in fmi3_metrics.scenario_paths(dist)]
    assert ids and "servo_sine_pid" in ids
    assert sorted(committed["scenarios"]) == ids
    assert committed["command"] == "scripts/fmi3-metrics"
    for sid, entry in committed["scenarios"].items():
        sc = load_scenario(dist / f"{sid}.json")
        assert sorted(entry["axes"]) == sorted(ax.name for ax in sc.axes), sid
        for axis, a in entry["axes"].items():
            assert a["identical"] == (fmi3_metrics.bits(a["fmi2"]) == fmi3_metrics.bits(
                a["fmi3"])), (sid, axis)
        assert entry["identical"] == all(a["identical"] for a in entry["axes"].values()), sid
        assert entry["identical"] or entry.get("reason"), f"{sid}: not identical, no reason"
    s = committed["summary"]
    assert s["scenarios"] == len(ids)
    assert s["identical"] == sum(e["identical"] for e in committed["scenarios"].values())


def test_committed_file_says_identical_for_every_scenario(committed: dict[str, Any]) -> None:
    differing = {sid: e.get("reason") for sid, e in committed["scenarios"].items()
                 if not e["identical"]}
    assert differing == {}


@pytest.mark.parametrize("sid", QUICK)
def test_committed_file_is_what_a_fresh_run_gives(committed: dict[str, Any],
                                                  fresh: dict[str, dict[str, Any]],
                                                  sid: str) -> None:
    old, new = committed["scenarios"][sid], fresh[sid]
    for key in ("identical", "signals_identical"):
        assert old[key] == new[key], (sid, key)
    assert sorted(old["axes"]) == sorted(new["axes"])
    for axis in new["axes"]:
        for run_ in ("fmi2", "fmi3"):
            assert old["axes"][axis][run_] == new["axes"][axis][run_], \
                f"{sid}.{axis} ({run_}): results/fmi3/metrics.json is stale: scripts/fmi3-metrics"


def test_the_doc_block_is_generated_from_the_file(committed: dict[str, Any]) -> None:
    doc = (REPO / "docs" / "fmi3.md").read_text()
    assert fmi3_metrics.block(committed) in doc, "docs/fmi3.md is stale: run scripts/fmi3-metrics"


# --- bad input --------------------------------------------------------------------------------

@pytest.mark.parametrize("value", ["4", "1", "2.5", "three", ""])
def test_cli_refuses_an_unknown_fmi_version(dist: Path, tmp_path: Path, value: str,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    code = run.main([str(dist / "servo_sine_pid.json"), "--fmi", value,
                     "--results", str(tmp_path / "results")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert lines == [f"error: --fmi {value}: the FMI version is 2 or 3"]
    assert not (tmp_path / "results").exists()


def test_cli_refuses_fmi3_with_libcosim(dist: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    code = run.main([str(dist / "servo_sine_pid.json"), "--fmi", "3", "--master", "libcosim",
                     "--results", str(tmp_path / "results")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "FMI 2.0 FMUs only" in lines[0]


def test_cli_reports_a_missing_fmi3_fmu(dist: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    # the scenario beside an fmi3/ folder that lacks the plant's FMU
    for name in ("servo_sine_pid.json", "servo_sine_pid.ssp"):
        shutil.copy(dist / name, tmp_path / name)
    (tmp_path / "fmi3").mkdir()
    for name in ("servo002_pid.fmu", "reference.fmu"):
        shutil.copy(require(dist / "fmi3" / name), tmp_path / "fmi3" / name)
    code = run.main([str(tmp_path / "servo_sine_pid.json"), "--fmi", "3",
                     "--results", str(tmp_path / "results")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(lines) == 1
    assert lines[0].startswith("error: servo_sine_pid (fmpy, FMI 3.0): plant: no FMI 3.0 FMU ")
    assert str(tmp_path / "fmi3" / "servo002.fmu") in lines[0]


def test_cli_runs_fmi3_to_its_own_result_files(dist: Path, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    code = run.main([str(dist / "servo_sine_pid.json"), "--fmi", "3",
                     "--results", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0
    assert "## servo_sine_pid (fmpy, FMI 3.0)" in out
    written = json.loads((tmp_path / "servo_sine_pid-fmi3.json").read_text())
    assert any("FMI 3.0 FMUs" in n for n in written.get("notes", [])), written.keys()


@pytest.mark.parametrize("version", [1, 4, True, "3"])
def test_master_refuses_an_unknown_fmi_version(dist: Path, version: Any) -> None:
    sc = load_scenario(dist / "servo_sine_pid.json")
    with extracted_ssp(sc.ssp) as system, pytest.raises(master.MasterError, match="FMI version"):
        master.run(sc, system, fmi_version=version)
