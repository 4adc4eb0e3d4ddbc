"""Box plots of a robustness study: one figure per metric, one box per controller."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .montecarlo import Row  # noqa: E402


def box_plot(name: str, rows: Sequence[Row], metric: str, unit: str, scale: float,
             out_dir: Path) -> Path:
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    data = [[float(r[metric]) * scale for r in rows
             if r["scenario"] == s and r["status"] == "ok" and metric in r] for s in scenarios]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.boxplot(data, whis=(5, 95), showfliers=True)
    ax.set_xticks(range(1, len(scenarios) + 1), scenarios, rotation=15, fontsize=8)
    ax.set_ylabel(f"{metric} [{unit}]" if unit else metric)
    n = max((len(d) for d in data), default=0)
    ax.set_title(f"study {name}: {metric}, {n} draws per controller (whiskers 5-95 %)")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"study_{name}_{metric.replace('.', '_')}.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
