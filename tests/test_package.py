"""The harness as a package (issue 18 item 4): the console entry point, its subcommands, and
running a scenario needs fmpy and numpy only (the extras are imported when a command needs
them, and a missing one is one line, not a traceback)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from excavator_fmu import cli, run
from tests.conftest import REPO, SCENARIO, require

EXTRAS = ("matplotlib", "dask", "distributed", "tqdm", "scipy", "jax", "sklearn",
          "libcosimpy", "ecospy")


def test_running_a_scenario_imports_no_extra() -> None:
    code = ("import sys, excavator_fmu.cli, excavator_fmu.run, excavator_fmu.family; "
            f"print([m for m in {EXTRAS!r} if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=Path(__file__).parent.parent / "python", timeout=120, check=True)
    assert out.stdout.strip() == "[]"


def test_the_console_script_lists_every_subcommand() -> None:
    exe = Path(sys.executable).parent / "excavator-fmu"
    assert exe.exists(), "scripts/setup installs the package (pip install -e python[...])"
    out = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0
    for name in ("run", "family", "study", "report", "conditions", "attribution", "bench"):
        assert f"  {name} " in out.stdout
    # Every script calls the command, none a module under tests/.
    for script in sorted((REPO / "scripts").iterdir()):
        assert "tests.harness" not in script.read_text(), script.name


def test_unknown_or_missing_subcommand(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["runn"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown subcommand 'runn'" in err[0] and "family" in err[0]
    assert cli.main([]) == 2


def test_subcommand_dispatch_passes_the_arguments(dist: Path, tmp_path: Path) -> None:
    rc = cli.main(["run", str(require(dist / f"{SCENARIO}.json")), "--results", str(tmp_path)])
    assert rc == 0 and (tmp_path / f"{SCENARIO}.json").exists()


def test_plot_without_matplotlib_is_one_line(dist: Path, tmp_path: Path,
                                             monkeypatch: pytest.MonkeyPatch,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.delitem(sys.modules, "excavator_fmu.plots", raising=False)
    for m in ("matplotlib", "matplotlib.pyplot"):
        monkeypatch.setitem(sys.modules, m, None)  # import fails: ModuleNotFoundError
    rc = run.main([str(require(dist / f"{SCENARIO}.json")), "--results", str(tmp_path),
                   "--plot"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1
    assert "matplotlib" in err[0] and "excavator-fmu[plots]" in err[0]
    assert not list(tmp_path.iterdir())
