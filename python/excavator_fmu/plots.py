"""PNG plots of one run (matplotlib, Agg backend): per axis, reference and response, the
tracking error (with the barrier bounds moved into error coordinates when the axis has them)
and one panel per plotted signal: the axis's ``plot`` list (its control input, a compensation,
an estimate), or else the controller's ``u``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .result import SimResult  # noqa: E402
from .scenario import Axis, Scenario  # noqa: E402


def control_signal(sc: Scenario, result: SimResult) -> str | None:
    """The controller component's ``u`` output, when recorded (``sc.controller`` is the
    controller's component name)."""
    name = f"{sc.controller}.u"
    return name if name in result else None


def plotted_signals(sc: Scenario, result: SimResult, axis: Axis) -> list[str]:
    """The recorded signals of ``axis.plot``, or else the controller's ``u``."""
    if axis.plot:
        return [s for s in axis.plot if s in result]
    control = control_signal(sc, result)
    return [control] if control else []


def _bound(result: SimResult, b: str | float | None) -> np.ndarray | None:
    if b is None:
        return None
    if isinstance(b, str):
        return result[b]
    return np.full_like(result.time, float(b))


def plot_axis(sc: Scenario, result: SimResult, axis: Axis, path: Path) -> Path:
    extra = plotted_signals(sc, result, axis)
    rows = 2 + len(extra)
    fig, axs = plt.subplots(rows, 1, sharex=True, figsize=(8, 2.6 * rows))
    t = result.time
    r, y = result[axis.reference], result[axis.measured]
    unit = f" [{axis.unit}]" if axis.unit else ""
    axs[0].plot(t, r, "k--", lw=1, label=f"reference {axis.reference}")
    axs[0].plot(t, y, "C0", lw=1.2, label=f"response {axis.measured}")
    lo, hi = _bound(result, axis.lower), _bound(result, axis.upper)
    for b, lab in ((lo, "lower barrier"), (hi, "upper barrier")):
        if b is not None:
            axs[0].plot(t, b, "C3:", lw=1, label=lab)
    axs[0].set_ylabel(f"{axis.name}{unit}")
    axs[0].legend(loc="best", fontsize=7)
    axs[0].set_title(f"{sc.id} ({result.master}): axis {axis.name}")
    axs[1].plot(t, y - r, "C1", lw=1, label="e = measured - reference")
    for b, lab in ((lo, "lower - reference"), (hi, "upper - reference")):
        if b is not None:
            axs[1].plot(t, b - r, "C3:", lw=1, label=lab)
    axs[1].axhline(0.0, color="0.6", lw=0.6)
    axs[1].set_ylabel(f"error{unit}")
    axs[1].legend(loc="best", fontsize=7)
    for k, signal in enumerate(extra):
        axs[2 + k].plot(t, result[signal], "C2", lw=1, label=signal)
        axs[2 + k].set_ylabel(signal.split(".", 1)[-1] if axis.plot else "control input")
        axs[2 + k].legend(loc="best", fontsize=7)
    axs[-1].set_xlabel("time [s]")
    for a in axs:
        a.grid(True, lw=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_all(sc: Scenario, result: SimResult, out_dir: Path, suffix: str = "") -> list[Path]:
    # A windowed axis is a second view of signals a whole axis shows: no plot of its own.
    return [plot_axis(sc, result, ax, out_dir / f"{sc.id}{suffix}_{ax.name}.png")
            for ax in sc.axes if ax.window is None]


def plot_family(name: str, scenarios: Sequence[Scenario], results: Mapping[str, SimResult],
                labels: Sequence[str], out_dir: Path) -> list[Path]:
    """Per axis of the first scenario: every scenario's error on one panel and, on one panel
    per plotted signal (a scenario's axis ``plot`` list by variable name, or its controller's
    ``u``), every scenario that records it, labelled with ``labels`` (the controllers)."""
    paths = []
    for axis in (a for a in scenarios[0].axes if a.window is None):
        panels: dict[str, list[tuple[int, str, np.ndarray, np.ndarray]]] = {}
        errors = []
        for i, (sc, label) in enumerate(zip(scenarios, labels)):
            res = results[sc.id]
            ax = next(a for a in sc.axes if a.name == axis.name)
            errors.append((i, label, res.time, res[ax.measured] - res[ax.reference]))
            for signal in plotted_signals(sc, res, ax):
                title = signal.split(".", 1)[-1] if ax.plot else "control input"
                panels.setdefault(title, []).append((i, label, res.time, res[signal]))
        fig, axs = plt.subplots(1 + max(1, len(panels)), 1, sharex=True,
                                figsize=(8, 2.6 * (1 + max(1, len(panels)))))
        unit = f" [{axis.unit}]" if axis.unit else ""
        for i, label, t, e in errors:
            axs[0].plot(t, e, f"C{i}", lw=1, label=label)
        for a, (title, traces) in zip(axs[1:], panels.items()):
            for i, label, t, x in traces:
                a.plot(t, x, f"C{i}", lw=1, label=label)
            a.set_ylabel(title)
        axs[0].axhline(0.0, color="0.6", lw=0.6)
        axs[0].set_ylabel(f"error {axis.name}{unit}")
        axs[0].set_title(f"{name}: axis {axis.name}")
        if not panels:
            axs[1].set_ylabel("control input")
        axs[-1].set_xlabel("time [s]")
        for a in axs:
            a.grid(True, lw=0.3)
            a.legend(loc="best", fontsize=7)
        fig.tight_layout()
        path = out_dir / f"{name}_{axis.name}.png"
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths
