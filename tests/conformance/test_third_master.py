"""Two Rust masters against the harness master (``python/excavator_fmu/master.py``, on fmpy) on
every scenario in dist/; all three run the same Gauss-Seidel coupling.

- The third master (``tests/fmi-host/src/master.rs``, on the ``fmi`` crate, run as
  ``fmi-master``, loading the FMUs): max|e|, mean|e| and RMSE must agree within ``AGREEMENT``,
  the tolerance ``tests/test_closed_loop.py`` allows between the harness and libcosim.
- The in-process master (``fmu-pack/src/master.rs``, run as ``fmu-pack run``: the scenario
  files, the models called in-process through the export layer's own functions, no FMU): every
  metric the harness computes must agree within ``IN_PROCESS`` (relative), which leaves room only
  for the order of summation (numpy sums pairwise); the signals themselves are the same to the
  bit. This is what lets Rust tests run scenarios in-process in place of the FMUs.

A scenario that one master cannot run must fail in the other too."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.conformance.conftest import record
from tests.conftest import REPO, dist_dir, in_ci
from excavator_fmu import master, metrics
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp
from tests.test_closed_loop import AGREEMENT, COMPARED

# Relative agreement of the in-process master's metrics with the harness's: rounding only.
IN_PROCESS = 1e-12

pytestmark = pytest.mark.fmu

SCENARIOS = sorted(p for p in dist_dir().glob("*.json") if not p.name.endswith(".family.json")) \
    if dist_dir().is_dir() else []


@pytest.fixture(scope="module")
def rust_runs() -> tuple[dict, dict[str, str]]:
    """{scenario: run} from one fmi-master run over every sidecar, and {sidecar path: error}."""
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    if not Path(cargo).exists():
        if in_ci():
            pytest.fail("cargo is needed to build fmi-master")
        pytest.skip("cargo not found")
    env = dict(os.environ)
    build = subprocess.run([cargo, "build", "--quiet", "-p", "fmi-host", "--bin", "fmi-master"],
                           cwd=REPO, capture_output=True, text=True, timeout=1200, env=env)
    assert build.returncode == 0, build.stderr[-3000:]
    target = Path(env.get("CARGO_TARGET_DIR") or REPO / "target")
    if not target.is_absolute():
        target = REPO / target
    proc = subprocess.run([str(target / "debug" / "fmi-master"), *map(str, SCENARIOS)],
                          cwd=REPO, capture_output=True, text=True, timeout=1800)
    errors = {}
    for line in proc.stderr.splitlines():
        m = re.match(r"fmi-master: (.+?\.json): (.*)", line)
        if m:
            errors[str(Path(m.group(1)).resolve())] = m.group(2)
    assert proc.stdout.strip(), f"fmi-master printed nothing: {proc.stderr[-3000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1]), errors


def fmu_pack_binary() -> Path:
    """The packager scripts/build-fmus built (for the glibc-2.17 target)."""
    target = Path(os.environ.get("CARGO_TARGET_DIR") or REPO / "target")
    if not target.is_absolute():
        target = REPO / target
    return target / "x86_64-unknown-linux-gnu" / "release" / "fmu-pack"


@pytest.fixture(scope="module")
def in_process_runs() -> tuple[dict, dict[str, str]]:
    """{scenario: run} from one ``fmu-pack run`` over every scenario file, and {id: error}."""
    binary = fmu_pack_binary()
    if not binary.is_file():
        if in_ci():
            pytest.fail(f"{binary} is missing: scripts/build-fmus builds it")
        pytest.skip(f"{binary} is missing: run scripts/build-fmus")
    proc = subprocess.run([str(binary), "run"], cwd=REPO, capture_output=True, text=True,
                          timeout=1800)
    errors = {}
    for line in proc.stderr.splitlines():
        m = re.match(r"fmu-pack run: (\S+): (.*)", line)
        if m:
            errors[m.group(1)] = m.group(2)
    assert proc.stdout.strip(), f"fmu-pack run printed nothing: {proc.stderr[-3000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1]), errors


_HARNESS: dict[Path, tuple[object, dict | None, Exception | None]] = {}


def harness_run(sidecar: Path) -> tuple[object, dict | None, Exception | None]:
    """(scenario, its run, or the error that stopped it) in the harness master, run once for
    both comparisons."""
    if sidecar not in _HARNESS:
        sc = load_scenario(sidecar)
        try:
            with extracted_ssp(sc.ssp) as system:
                _HARNESS[sidecar] = (sc, master.run(sc, system), None)
        except Exception as e:  # noqa: BLE001 - compared with the Rust masters' outcome
            _HARNESS[sidecar] = (sc, None, e)
    return _HARNESS[sidecar]


def _number(x: float | str) -> float:
    return float(x) if isinstance(x, str) else x


@pytest.mark.parametrize("sidecar", SCENARIOS or [None],
                         ids=[p.stem for p in SCENARIOS] or ["none"])
def test_in_process_master_agrees_with_the_harness(
        dist: Path, sidecar: Path | None, in_process_runs: tuple[dict, dict[str, str]]) -> None:
    assert sidecar is not None, "no scenario sidecar in dist/"
    runs, errors = in_process_runs
    sc, harness, error = harness_run(sidecar)
    if harness is None:
        assert sc.id in errors, f"the harness cannot run {sc.id} ({error}) but fmu-pack run can"
        pytest.skip(f"neither master runs {sc.id}")
    assert sc.id in runs, f"fmu-pack run failed: {errors.get(sc.id)}"
    ours = metrics.compute_metrics(harness, sc)
    theirs = runs[sc.id]["metrics"]
    assert runs[sc.id]["steps"] == sc.n_steps
    assert set(theirs) == set(ours)
    compared = 0
    for axis, values in ours.items():
        assert set(theirs[axis]) == set(values), (sc.id, axis)
        for name, a in values.items():
            b = _number(theirs[axis][name])
            if math.isnan(a):
                assert math.isnan(b), (sc.id, axis, name, a, b)
            else:
                assert b == pytest.approx(a, rel=IN_PROCESS, abs=1e-300), (sc.id, axis, name, a, b)
            compared += 1
    record("in-process master: metrics agree", sc.id, compared, 0)


@pytest.mark.parametrize("sidecar", SCENARIOS or [None],
                         ids=[p.stem for p in SCENARIOS] or ["none"])
def test_fmi_crate_master_agrees_with_the_harness(dist: Path, sidecar: Path | None,
                                                  rust_runs: tuple[dict, dict[str, str]]) -> None:
    assert sidecar is not None, "no scenario sidecar in dist/"
    runs, errors = rust_runs
    sc, harness, e = harness_run(sidecar)
    if harness is None:
        rust_error = errors.get(str(sidecar.resolve()))
        record("third master: both refuse the scenario", sc.id, 1, 0 if rust_error else 1)
        assert rust_error, f"the harness cannot run {sc.id} ({e}) but the fmi master can"
        pytest.skip(f"neither master runs {sc.id}: harness: {str(e)[:200]}; fmi: "
                    f"{rust_error[:200]}")
    assert sc.id in runs, f"the fmi master failed: {errors.get(str(sidecar.resolve()))}"
    rust = runs[sc.id]
    assert rust["steps"] == sc.n_steps
    worst = 0.0
    ours = metrics.compute_metrics(harness, sc)
    for axis, theirs in rust["metrics"].items():
        for name in COMPARED:
            a, b = ours[axis][name], theirs[name]
            worst = max(worst, abs(b - a) / max(abs(a), 1e-300))
            assert b == pytest.approx(a, rel=AGREEMENT), (sc.id, axis, name, a, b)
    record("third master: metrics agree", sc.id, len(COMPARED) * len(rust["metrics"]), 0)
    print(f"{sc.id}: fmi master and harness agree; largest relative difference {worst:.1e}")
