"""Batched transfers in the harness master (issue 25 item 3) leave every signal bit-identical.

``tests/data/transfer_digests.json`` holds, per scenario, the SHA-256 of every recorded signal
(all Real outputs and the axes' signals, float64 bytes, in recording order) as the master wrote
them before the transfers were batched (one getReal per connection). The batched master must
reproduce them bit for bit. Regenerate only when a physics change is intended:
``python -m tests.test_transfer --write`` (and say why in the commit).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tests.conftest import REPO, dist_dir, require
from excavator_fmu import master
from excavator_fmu.fmu import Instance
from excavator_fmu.result import SimResult
from excavator_fmu.scenario import load_scenario
from excavator_fmu.ssp import extracted_ssp

DIGESTS = REPO / "tests" / "data" / "transfer_digests.json"
# scenario id -> stop time (None: the sidecar's). Shortened so the test takes seconds; the
# shortening is a stop-time change only, every step before it is the full run's.
CASES: dict[str, float | None] = {
    "excavator000_trench_tsblf_nominal": 2.0,
    "servo_sine_pid": None,
    "manip001_sine_ppc": 2.0,
    "cyl004_sine_30c_fl_nn": 2.0,
}


def digest(result: SimResult) -> str:
    h = hashlib.sha256()
    for name, values in result.signals.items():
        h.update(name.encode("utf-8") + b"\0")
        h.update(np.ascontiguousarray(values, dtype="<f8").tobytes())
    return h.hexdigest()


def run_case(dist: Path, scenario_id: str, stop: float | None) -> SimResult:
    sc = load_scenario(require(dist / f"{scenario_id}.json"))
    if stop is not None:
        sc = dataclasses.replace(sc, stop_time=stop)
    with extracted_ssp(sc.ssp) as system:
        return master.run(sc, system, master.all_outputs(system))


@pytest.mark.parametrize("scenario_id", sorted(CASES))
def test_signals_bit_identical_to_the_recorded_digests(dist: Path, scenario_id: str) -> None:
    want = json.loads(DIGESTS.read_text())[scenario_id]
    result = run_case(dist, scenario_id, CASES[scenario_id])
    assert len(result.signals) == want["signals"]
    assert len(result.time) == want["samples"]
    assert digest(result) == want["sha256"]


class _FakeSlave:
    """Stands in for fmpy's FMU2Slave: outputs ``value(vr)``, inputs recorded per call."""

    def __init__(self, base: float) -> None:
        self.base = base
        self.component = None
        self.set_calls: list[list[tuple[int, float]]] = []
        self.get_calls = 0

    def fmi2GetReal(self, _c: object, vrs: Any, n: int, out: Any) -> int:
        self.get_calls += 1
        for i in range(n):
            out[i] = self.base + vrs[i]
        return 0

    def fmi2SetReal(self, _c: object, vrs: Any, n: int, vals: Any) -> int:
        self.set_calls.append([(vrs[i], vals[i]) for i in range(n)])
        return 0


class _FakeInstance:
    """The FMI 2.0 instance's own transfer calls (``fmi2GetReal``/``fmi2SetReal``) on a fake."""

    read_reals = Instance.read_reals
    write_reals = Instance.write_reals

    def __init__(self, base: float) -> None:
        self.slave = _FakeSlave(base)


def test_transfer_keeps_the_connection_order_with_one_get_per_source() -> None:
    a, b, target = _FakeInstance(100.0), _FakeInstance(200.0), _FakeInstance(0.0)
    # b's connections are consecutive (read in place); a's are not (read, then copied).
    links = [master._Link(a, 1, 10), master._Link(b, 2, 11), master._Link(b, 3, 12),
             master._Link(a, 4, 13)]
    transfer = master._Transfer(target, links)  # type: ignore[arg-type]
    transfer()
    assert target.slave.set_calls == [[(10, 101.0), (11, 202.0), (12, 203.0), (13, 104.0)]]
    assert (a.slave.get_calls, b.slave.get_calls) == (1, 1)
    a.slave.base = 300.0
    transfer()
    assert target.slave.set_calls[-1] == [(10, 301.0), (11, 202.0), (12, 203.0), (13, 304.0)]


def test_transfer_without_connections_calls_nothing() -> None:
    target = _FakeInstance(0.0)
    master._Transfer(target, [])()  # type: ignore[arg-type]
    assert target.slave.set_calls == []


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    out = {}
    for sid, stop in CASES.items():
        r = run_case(dist_dir(), sid, stop)
        out[sid] = {"stop_time": stop, "signals": len(r.signals), "samples": len(r.time),
                    "sha256": digest(r)}
        print(sid, out[sid])
    DIGESTS.write_text(json.dumps(out, indent=2) + "\n")
