"""The planner's report section (python/excavator_fmu/planner_report.py): the committed convergence
plots are referenced by paths that resolve from the report's folder, with captions, and the
measured facts come from the committed studies."""

from __future__ import annotations

import re
from pathlib import Path

from excavator_fmu.planner_report import planner_markdown, planner_section

REPO = Path(__file__).resolve().parent.parent


def test_section_shows_both_convergence_plots_with_resolvable_paths(tmp_path: Path) -> None:
    for rel in (REPO / "results", tmp_path):
        frag = planner_section(REPO, relative_to=rel)
        srcs = re.findall(r'<img src="([^"]+)"', frag)
        assert len(srcs) == 2, frag
        for s in srcs:
            assert (rel / s).resolve().is_file(), s
            assert s.endswith(".png")
        assert frag.count("<figcaption>") == 2
        assert "f* = 0.84503" in frag and "T* = 4.14" in frag
        assert "paper -9.1 %" in frag
    md = planner_markdown(REPO)
    assert md.count("![") == 2


def test_section_without_data_says_so(tmp_path: Path) -> None:
    frag = planner_section(tmp_path)
    assert "<img" not in frag
    assert "planner/scripts/studies.sh" in frag


def test_plot_script_remakes_the_plots_from_the_committed_csv(tmp_path: Path) -> None:
    """planner/scripts/plot_convergence.py rebuilds both PNGs from the committed curves."""
    import shutil
    import subprocess
    import sys

    import pytest

    pytest.importorskip("matplotlib")
    data = REPO / "planner" / "data"
    for name in ("convergence_iterations.csv", "convergence_evaluations.csv"):
        shutil.copy(data / name, tmp_path / name)
    out = subprocess.run([sys.executable, str(REPO / "planner" / "scripts" / "plot_convergence.py"),
                          "--data", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    for w in ("default", "time-dominant"):
        png = tmp_path / f"convergence_{w}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert 10_000 < png.stat().st_size < 200_000
