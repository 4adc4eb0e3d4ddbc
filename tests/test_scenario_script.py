"""``scripts/scenario``: a user's scenario file, copied from a shipped one with a new id, reference
amplitude and gain, is checked, written to dist/ and run; a misspelt variable is one line naming
the file and line, exit 1, and nothing is written."""

from __future__ import annotations

import json
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.conftest import REPO, require

pytestmark = pytest.mark.fmu

ID = "pytest_user_scenario"


def _script(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["bash", str(REPO / "scripts" / "scenario"), *args],
                          capture_output=True, text=True, timeout=900, check=False)


def _outputs() -> list[Path]:
    return [REPO / "dist" / f"{ID}.ssp", REPO / "dist" / f"{ID}.json",
            REPO / "results" / f"{ID}.md", REPO / "results" / f"{ID}.json"]


@pytest.fixture
def user_file(tmp_path: Path) -> Iterator[Path]:
    shipped = (REPO / "scenarios" / "002" / "servo_sine_pid.toml").read_text()
    mine = (shipped.replace('id = "servo_sine_pid"', f'id = "{ID}"')
            .replace("amplitude1 = 0.06", "amplitude1 = 0.04")
            .replace('model = "servo002_pid"\n',
                     'model = "servo002_pid"\n[component.parameters]\nkp = 1500.0\n'))
    assert mine.count(ID) == 1 and "kp = 1500.0" in mine and "amplitude1 = 0.04" in mine
    path = tmp_path / "my.toml"
    path.write_text(mine)
    yield path
    for p in _outputs():
        p.unlink(missing_ok=True)


def test_a_user_scenario_runs_with_its_changes(dist: Path, user_file: Path) -> None:
    for ident in ("servo002", "servo002_pid", "reference"):
        require(dist / f"{ident}.fmu")
    out = _script(str(user_file), "--set", "controller.kd=30")
    assert out.returncode == 0, out.stderr
    sidecar = json.loads((REPO / "dist" / f"{ID}.json").read_text())
    assert sidecar["parameters"]["controller"]["kp"] == 1500.0
    assert sidecar["parameters"]["reference"]["amplitude1"] == 0.04
    result = json.loads((REPO / "results" / f"{ID}.json").read_text())
    assert "controller.kd" in json.dumps(result)
    # The smaller sine with the new gains still tracks inside the shipped PID band (3.19 mm).
    assert 0.0 < result["metrics"]["y"]["mean_abs_error"] < 3.1881e-3


def test_a_misspelt_variable_is_one_line_and_writes_nothing(dist: Path,
                                                            user_file: Path) -> None:
    for ident in ("servo002", "servo002_pid", "reference"):
        require(dist / f"{ident}.fmu")
    text = user_file.read_text()
    line = text.splitlines().index("kp = 1500.0") + 1
    user_file.write_text(text.replace("kp = 1500.0", "k_p = 1500.0"))
    out = _script(str(user_file))
    assert out.returncode == 1
    assert out.stderr.count("\n") == 1, out.stderr
    assert f"my.toml:{line}:" in out.stderr and '"k_p"' in out.stderr
    assert not any(p.exists() for p in _outputs())


def test_usage_errors_exit_2(tmp_path: Path) -> None:
    assert _script().returncode == 2
    assert _script(str(tmp_path / "none.toml")).returncode == 2
