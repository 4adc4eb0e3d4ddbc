#!/usr/bin/env python3
"""Convergence plots of the committed planner studies (issue 22).

Reads planner/data/convergence_iterations.csv and convergence_evaluations.csv (written by
`cargo run -p planner --release -- convergence --seeds 30`) and writes, per weighting,
planner/data/convergence_<weighting>.png: the gap to the reference optimum (%), mean over
seeds (line) and p10-p90 band, against iterations (left) and against fitness evaluations
(right), for SSA, ISSA and random search.

    python planner/scripts/plot_convergence.py [--data planner/data]

Needs numpy and matplotlib. Deterministic output for a given matplotlib version.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

COLOURS = {"ssa": "#1f77b4", "issa": "#d62728", "random": "#7f7f7f"}
LABELS = {"ssa": "SSA", "issa": "ISSA", "random": "random search"}
FLOOR = 1e-7  # % (log axis; a gap at or below this is drawn at it)


def read(path: Path):
    """{(weighting, algorithm): (xs, rows)}, rows = per-seed lists (None = run stopped)."""
    with path.open() as f:
        r = csv.reader(f)
        header = next(r)
        xs = [int(h.lstrip("ite")) for h in header[3:]]
        out: dict = {}
        for row in r:
            key = (row[0], row[1])
            vals = [float(v) if v else None for v in row[3:]]
            out.setdefault(key, (xs, []))[1].append(vals)
    return out


def band(rows):
    """x-indices where every seed has a value, with mean, p10, p90 there."""
    import numpy as np

    idx, mean, p10, p90 = [], [], [], []
    for k in range(len(rows[0])):
        col = [r[k] for r in rows]
        if any(v is None for v in col):
            continue
        a = np.maximum(np.array(col), FLOOR)
        idx.append(k)
        mean.append(float(a.mean()))
        p10.append(float(np.quantile(a, 0.1)))
        p90.append(float(np.quantile(a, 0.9)))
    return idx, mean, p10, p90


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(Path(__file__).resolve().parents[1] / "data"))
    a = ap.parse_args(argv)
    data = Path(a.data)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"plot_convergence: needs matplotlib ({e})", file=sys.stderr)
        return 2
    it = read(data / "convergence_iterations.csv")
    ev = read(data / "convergence_evaluations.csv")
    weightings = sorted({w for w, _ in it}, key=lambda w: (w != "default", w))
    matplotlib.rcParams.update({"font.size": 8, "svg.hashsalt": "planner"})
    for w in weightings:
        fig, axes = plt.subplots(1, 2, figsize=(8.4, 3.2), dpi=90, sharey=True)
        for ax, src, xlabel in (
            (axes[0], it, "iteration (random search: batches of 200 points)"),
            (axes[1], ev, "fitness evaluations"),
        ):
            for alg in ("ssa", "issa", "random"):
                if (w, alg) not in src:
                    continue
                xs, rows = src[(w, alg)]
                idx, mean, p10, p90 = band(rows)
                x = [xs[k] for k in idx]
                ax.fill_between(x, p10, p90, color=COLOURS[alg], alpha=0.18, lw=0)
                ax.plot(x, mean, color=COLOURS[alg], lw=1.4, label=f"{LABELS[alg]} (mean; band p10-p90)")
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.grid(True, which="major", alpha=0.3)
        axes[0].set_ylabel("gap to the reference optimum (%)")
        axes[0].legend(loc="lower left", fontsize=7)
        n = len(next(iter(it.values()))[1])
        fig.suptitle(f"Seed-000 planner, {w} weighting: best-so-far gap, {n} seeds, population 200", fontsize=9)
        fig.tight_layout()
        out = data / f"convergence_{w}.png"
        fig.savefig(out, metadata={"Software": None})
        plt.close(fig)
        print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
