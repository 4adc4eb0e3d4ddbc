"""Parameter distributions and the draw table of a study.

Every draw comes from one ``numpy.random.Generator`` (PCG64) seeded with the study's seed, in
a fixed order: draw i takes its values parameter by parameter in the plan's order. The same
seed and plan give the same table on any machine, whatever the number of workers.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Uniform:
    lo: float
    hi: float

    def sample(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.lo, self.hi))

    def describe(self) -> str:
        return f"uniform [{self.lo:g}, {self.hi:g}]"


@dataclass(frozen=True)
class TruncNormal:
    """Normal(mean, sd) restricted to [lo, hi] by rejection (redrawn until inside)."""

    mean: float
    sd: float
    lo: float
    hi: float

    def sample(self, rng: np.random.Generator) -> float:
        if not self.lo <= self.mean <= self.hi or self.sd <= 0:
            raise ValueError(f"bad truncated normal {self}")
        while True:
            x = float(rng.normal(self.mean, self.sd))
            if self.lo <= x <= self.hi:
                return x

    def describe(self) -> str:
        return f"normal({self.mean:g}, sd {self.sd:g}) in [{self.lo:g}, {self.hi:g}]"


Distribution = Uniform | TruncNormal


@dataclass(frozen=True)
class ParamSpec:
    """One drawn quantity: ``target`` is "component.variable" (a parameter, or an input no
    connection drives, which then holds the drawn value for the whole run)."""

    target: str
    dist: Distribution
    unit: str
    what: str


Draw = dict[str, float]  # target -> value


def draw_table(specs: Sequence[ParamSpec], n: int, seed: int) -> list[Draw]:
    """``n`` draws of every spec, from a Generator seeded with ``seed``."""
    if n <= 0:
        raise ValueError("the number of draws must be positive")
    rng = np.random.default_rng(seed)
    return [{s.target: s.dist.sample(rng) for s in specs} for _ in range(n)]
