"""The harness command line on bad input (issue 23): one line on stderr naming the file and the
field, and exit code 2 (exit 1 stays "a band failed"); percent-encoded SSP component sources."""

from __future__ import annotations

import copy
import json
import math
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from typing import Any

import pytest

from tests.conftest import REPO, dist_dir
from excavator_fmu import run
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp

VALID: dict[str, Any] = {
    "id": "cli_case",
    "seed": "002",
    "plant": "servo002",
    "controller": "servo002_pid",
    "ssp": "cli_case.ssp",
    "components": {"plant": "servo002", "controller": "servo002_pid"},
    "parameters": {"plant": {"p_s": 2.1e7}},
    "connections": [["plant.y", "controller.y"]],
    "coupling_order": ["plant", "controller"],
    "start_time": 0.0,
    "stop_time": 1.0,
    "step": 1e-3,
    "axes": [{"name": "y", "reference": "controller.x_d", "measured": "plant.y", "unit": "m",
              "window": [0.5, 1.0]}],
    "bands": [{"metric": "rmse", "axis": "y", "max": 1e-3, "source": "test"}],
}


def _set(path: str, value: Any) -> Any:
    """A mutation of VALID: ``path`` like "bands.0.max"; value ``KeyError`` deletes."""
    def mutate(d: dict[str, Any]) -> dict[str, Any]:
        d = copy.deepcopy(d)
        *head, last = path.split(".")
        node: Any = d
        for k in head:
            node = node[int(k)] if isinstance(node, list) else node[k]
        key: Any = int(last) if isinstance(node, list) else last
        if value is KeyError:
            del node[key]
        else:
            node[key] = value
        return d
    return mutate


# (case, sidecar text or a mutation of VALID, words the one-line message must hold)
CASES: list[tuple[str, Any, tuple[str, ...]]] = [
    ("missing file", None, ("No such file",)),
    ("invalid JSON", "{ not json", ("Expecting",)),
    ("not an object", "[1, 2]", ("JSON object",)),
    ("missing key", _set("step", KeyError), ("missing keys", "step")),
    ("step zero", _set("step", 0.0), ("step", "positive")),
    ("step negative", _set("step", -1e-3), ("step", "positive")),
    ("step NaN", _set("step", math.nan), ("step", "finite")),
    ("step a string", _set("step", "1e-3"), ("step", "not a number")),
    ("start infinite", _set("start_time", math.inf), ("start_time", "finite")),
    ("stop -infinite", _set("stop_time", -math.inf), ("stop_time", "finite")),
    ("stop before start", _set("stop_time", -1.0), ("start_time", "stop_time")),
    ("stop equals start", _set("stop_time", 0.0), ("start_time", "stop_time")),
    ("horizon not whole steps", _set("stop_time", 1.0005), ("whole number of steps",)),
    ("band max Infinity", _set("bands.0.max", math.inf), ("bands[0]", "max", "finite")),
    ("band min NaN", _set("bands.0.min", math.nan), ("bands[0]", "min", "finite")),
    ("band range reversed", _set("bands.0.range", [2.0, 1.0]), ("bands[0]", "lo <= hi")),
    ("band without limit", _set("bands.0.max", KeyError), ("bands[0]", "none of max")),
    ("misspelled metric", _set("bands.0.metric", "rmse_"), ("bands[0]", "unknown metric",
                                                             "rmse_")),
    ("band on unknown axis", _set("bands.0.axis", "z"), ("unknown axis",)),
    ("axis field missing", _set("axes.0.measured", KeyError), ("axes[0]", "measured")),
    ("axis window reversed", _set("axes.0.window", [1.0, 0.5]), ("axes[0]", "window")),
    ("axis window infinite", _set("axes.0.window", [0.0, math.inf]), ("axes[0]", "window")),
]


@pytest.mark.parametrize("case,content,words", CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_one_line_and_exit_code_2(tmp_path: Path, capsys: pytest.CaptureFixture,
                                               case: str, content: Any,
                                               words: tuple[str, ...]) -> None:
    path = tmp_path / "bad.json"
    if isinstance(content, str):
        path.write_text(content)
    elif content is not None:
        path.write_text(json.dumps(content(VALID)))  # NaN/Infinity as JSON's literals
    code = run.main([str(path), "--results", str(tmp_path / "results")])
    err = capsys.readouterr().err
    assert code == 2, (case, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, (case, err)
    assert lines[0].startswith(f"error: {path}: "), (case, err)
    for w in words:
        assert w in lines[0], (case, w, err)
    assert not (tmp_path / "results").exists()


def test_the_valid_sidecar_loads() -> None:
    """The base of the cases above is valid: each case fails for its own field."""
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "ok.json"
        p.write_text(json.dumps(VALID))
        sc = load_scenario(p)
    assert sc.step == 1e-3 and sc.bands[0].max == 1e-3 and sc.axes[0].window == (0.5, 1.0)


def test_help_documents_the_exit_codes() -> None:
    proc = subprocess.run([sys.executable, "-m", "excavator_fmu.run", "--help"], cwd=REPO,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0
    text = proc.stdout
    assert "Exit codes:" in text
    assert "1  with --check: a band is not as recorded" in text
    assert "2  bad input" in text


def test_every_shipped_sidecar_still_loads(dist: Path) -> None:
    paths = [p for p in sorted(dist.glob("*.json")) if not p.name.endswith(".family.json")]
    assert paths
    for p in paths:
        load_scenario(p)


def test_percent_encoded_component_source(dist: Path, tmp_path: Path) -> None:
    """An SSD whose component source is percent-encoded (SSP 1.0 sources are URI references)
    resolves to the file with the decoded name."""
    src = dist_dir() / "servo_sine_pid.ssp"
    if not src.exists():
        pytest.fail(f"{src} is missing")
    out = tmp_path / "encoded.ssp"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(out, "w") as zout:
        ssd = zin.read("SystemStructure.ssd").decode()
        names = zin.namelist()
        fmu = next(n for n in names if n.endswith("servo002.fmu"))
        renamed = fmu.replace("servo002.fmu", "servo 002 plant.fmu")
        encoded = renamed.replace(" ", "%20")
        assert f'source="{fmu}"' in ssd
        zout.writestr("SystemStructure.ssd", ssd.replace(f'source="{fmu}"',
                                                         f'source="{encoded}"'))
        for n in names:
            if n != "SystemStructure.ssd":
                zout.writestr(renamed if n == fmu else n, zin.read(n))
    with extracted_ssp(out) as system:
        comp = next(c for c in system.components.values() if c.source == encoded)
        assert comp.fmu_path.name == "servo 002 plant.fmu"
        assert comp.fmu_path.exists()
    shutil.rmtree(tmp_path, ignore_errors=True)
