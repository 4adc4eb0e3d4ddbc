"""The generated report (python/excavator_fmu/studies/report.py), rendered in real headless Chromium:
every image loads, every figure names a scenario in dist/, and the sections are there."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import in_ci
from excavator_fmu.studies import browser, report
from excavator_fmu.studies.html import to_html


@pytest.fixture(scope="module")
def chromium() -> str:
    exe = browser.find_chromium()
    if exe is None:
        msg = "chromium is not installed (scripts/setup installs it)"
        if in_ci():
            pytest.fail(msg)
        pytest.skip(msg)
    return exe


def test_broken_image_is_detected(chromium: str, tmp_path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(2, 1))
    ax.plot([0, 1])
    fig.savefig(tmp_path / "ok.png")
    plt.close(fig)
    (tmp_path / "page.html").write_text(to_html("# t\n\n![fine](ok.png)\n\n![gone](gone.png)\n",
                                                "t"))
    status = {s["src"]: s["naturalWidth"] for s in browser.image_status(tmp_path / "page.html")}
    assert status["ok.png"] > 0
    assert status["gone.png"] == 0


def test_quick_report_renders_with_every_image(chromium: str, dist: Path,
                                               tmp_path: Path) -> None:
    md_path, page = report.build(dist, tmp_path, quick=True, draws=4, workers=2,
                                 scheduler=None)
    md = md_path.read_text()
    for heading in ("Families: the papers' tables beside ours", "Controller swap matrix",
                    "Robustness (Monte Carlo on Dask)"):
        assert heading in md
    assert "ours | paper" in md  # the family table, ours beside the paper's
    # The expected failures, with side, figure and reason (servo_sine: BLBAC far below the
    # paper's ratio, the AC's spread above the PID's).
    assert "Expected failures" in md and "| check | side | recorded | measured |" in md
    assert "| `ratio:servo_sine_blbac/servo_sine_pid:y.mean_abs_error` | below |" in md
    figures = re.findall(r"^!\[([^\]]*)\]\(([^)]+)\)$", md, re.M)
    assert len(figures) >= 6
    status = browser.image_status(page)
    assert [s["src"] for s in status] == [src for _, src in figures]
    broken = [s for s in status if not s["naturalWidth"] > 0]
    assert not broken, broken
    scenario_ids = {p.stem for p in dist.glob("*.json")} | \
        {p.name.removesuffix(".family.json") for p in dist.glob("*.family.json")}
    for caption, _ in figures:
        named = set(re.findall(r"[a-z0-9_]+", caption)) & scenario_ids
        assert named, caption
