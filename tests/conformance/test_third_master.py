"""The third master (``tests/fmi-host/src/master.rs``, a Rust master on the ``fmi`` crate, run
as ``fmi-master``) against the harness master (``python/excavator_fmu/master.py``, on fmpy) on every
scenario in dist/: both run the same Gauss-Seidel coupling, so max|e|, mean|e| and RMSE must
agree within ``AGREEMENT``, the tolerance ``tests/test_closed_loop.py`` allows between the
harness and libcosim. A scenario that one master cannot run must fail in the other too."""

from __future__ import annotations

import json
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


@pytest.mark.parametrize("sidecar", SCENARIOS or [None],
                         ids=[p.stem for p in SCENARIOS] or ["none"])
def test_fmi_crate_master_agrees_with_the_harness(dist: Path, sidecar: Path | None,
                                                  rust_runs: tuple[dict, dict[str, str]]) -> None:
    assert sidecar is not None, "no scenario sidecar in dist/"
    runs, errors = rust_runs
    sc = load_scenario(sidecar)
    try:
        with extracted_ssp(sc.ssp) as system:
            harness = master.run(sc, system)
    except Exception as e:  # noqa: BLE001 - compared with the Rust master's outcome below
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
