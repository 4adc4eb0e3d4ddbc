"""Recorded signals of one simulation run, shared by both masters."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .fmu import LogRecord


@dataclass
class SimResult:
    """``time[k]`` is the k-th communication point (``time[0]`` = start time); ``signals`` maps
    "component.variable" to an array of the same length."""

    master: str
    time: np.ndarray
    signals: dict[str, np.ndarray]
    log: list[LogRecord] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.signals[name]
        except KeyError:
            raise KeyError(f"{self.master}: signal {name!r} was not recorded; have "
                           f"{sorted(self.signals)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self.signals
