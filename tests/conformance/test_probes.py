"""Probes from an outside host (issue 23): a huge communication step, file parameters pointing at
what is not a bounded regular file, the parameter sets of the shipped scenarios in several
orders, and a component handed to another FMU's library in the same process.

The calls that hung or read without end in defective builds run in a child process
(``tests/conformance/probes.py``) with a timeout and an address-space limit, so that a
regression fails the test instead of hanging pytest or exhausting the machine's memory."""

from __future__ import annotations

import ctypes as C
import itertools
import json
import random
import re
import resource as rlimit
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conformance import ffi
from tests.conformance.conftest import record
from tests.conftest import REPO, dist_dir, dist_fmus

pytestmark = pytest.mark.fmu

# A child that does not answer within this is hung (it normally needs well under a second for
# unpacking, loading and the probed call).
CHILD_TIMEOUT_S = 60
# The probed call itself must return within this (issue 23: "returns a status within a second").
CALL_LIMIT_S = 1.0
# Address-space limit of a child (a build that reads /dev/zero without bound fails, not the host).
CHILD_MEMORY = 4 << 30


def _limit_memory() -> None:
    rlimit.setrlimit(rlimit.RLIMIT_AS, (CHILD_MEMORY, CHILD_MEMORY))


def probe(*args: str) -> dict:
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "tests.conformance.probes", *args], cwd=REPO,
            capture_output=True, text=True, timeout=CHILD_TIMEOUT_S, preexec_fn=_limit_memory)
    except subprocess.TimeoutExpired:
        pytest.fail(f"probe {args} did not return within {CHILD_TIMEOUT_S} s (hung)")
    assert proc.returncode == 0, f"probe {args} died ({proc.returncode}): {proc.stderr[-2000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1])


# --- 1. a step of 1e20 s ---------------------------------------------------------------------

def test_huge_step_returns_a_status_at_once(dist: Path, dist_fmu: Path | None) -> None:
    """Every FMU, initialised with its start values, gets one step of 1e20 s from t = 0. It must
    return a status within a second; a refusal (fmi2Discard or fmi2Error) comes with a message.
    The sampled controllers and the plants refuse such a step with fmi2Discard."""
    assert dist_fmu is not None
    res = probe("huge-step", str(dist_fmu), "1e20")
    record("probe: 1e20 s step", dist_fmu.stem, 1, 0)
    assert res["seconds"] < CALL_LIMIT_S, res
    assert res["status"] in (ffi.OK, ffi.WARNING, ffi.DISCARD, ffi.ERROR), res
    if res["status"] != ffi.OK:
        assert res["messages"], res
    fmu = ffi.unpack(dist_fmu)
    names = {v.name for v in fmu.variables}
    sampled = "ts" in names or "TS" in names
    plant = "max_substep" in names
    if sampled or plant:
        assert res["status"] == ffi.DISCARD, res
        needle = "2^53" if sampled else "the largest step accepted"
        assert any(needle in m for m in res["messages"]), res


# --- 5. the plants' sub-step cap -------------------------------------------------------------

def _variables(fmu_path: Path) -> set[str]:
    fmu = ffi.unpack(fmu_path)
    return {v.name for v in fmu.variables}


def test_plant_step_beyond_the_sub_step_cap(dist: Path, dist_fmu: Path | None) -> None:
    """A plant asked for 1000 s in one step (10^7 to 10^8 sub-steps; 14-60 s of work with the
    former cap of 10^8) refuses within a second with fmi2Discard and a message naming the
    largest step it accepts; a tenth of that step is then accepted."""
    assert dist_fmu is not None
    if "max_substep" not in _variables(dist_fmu):
        pytest.skip(f"{dist_fmu.name} is not an integrating plant")
    res = probe("huge-step", str(dist_fmu), "1000")
    record("probe: plant 1000 s step", dist_fmu.stem, 1, 0)
    assert res["status"] == ffi.DISCARD and res["seconds"] < CALL_LIMIT_S, res
    found = [re.search(r"the largest step accepted now is (\S+) s", m) for m in res["messages"]]
    largest = [float(m.group(1)) for m in found if m]
    assert largest and 0.0 < largest[0] < 1000.0, res
    ok = probe("huge-step", str(dist_fmu), repr(largest[0] / 10))
    assert ok["status"] == ffi.OK, ok


# --- 3. resource files -----------------------------------------------------------------------

def _file_parameters(fmu_path: Path) -> list[str]:
    fmu = ffi.unpack(fmu_path)
    return [v.name for v in fmu.variables
            if v.type == "String" and v.causality == "parameter" and v.name.endswith("_file")]


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    d = tmp_path_factory.mktemp("bad-resources")
    fifo = d / "fifo.csv"
    subprocess.run(["mkfifo", str(fifo)], check=True)
    big = d / "big.csv"
    with big.open("wb") as f:
        f.truncate(9 << 20)  # 9 MiB, over the 8 MiB limit (sparse)
    return {
        "device /dev/zero": "/dev/zero",
        "device /dev/urandom": "/dev/urandom",
        "FIFO": str(fifo),
        "directory": str(d),
        "oversized file": str(big),
    }


WHY = {
    "device /dev/zero": "a character device",
    "device /dev/urandom": "a character device",
    "FIFO": "a FIFO",
    "directory": "a directory",
    "oversized file": "limited to 8388608 bytes",
}


def test_file_parameters_refuse_what_is_not_a_bounded_regular_file(
        dist: Path, dist_fmu: Path | None, bad_files: dict[str, str]) -> None:
    """Every FMU that reads a file named by a parameter: a device, a FIFO, a directory and an
    oversized file each give fmi2Error at fmi2ExitInitializationMode within a second, with a
    message naming the parameter and the reason."""
    assert dist_fmu is not None
    params = _file_parameters(dist_fmu)
    if not params:
        pytest.skip(f"{dist_fmu.name} reads no file")
    for param in params:
        for case, path in bad_files.items():
            res = probe("resource", str(dist_fmu), param, path)
            record("probe: resource file", dist_fmu.stem, 1, 0)
            assert res["status"] == ffi.ERROR, (param, case, res)
            assert res["seconds"] < CALL_LIMIT_S, (param, case, res)
            assert any(param in m and WHY[case] in m for m in res["messages"]), \
                (param, case, res)


# --- 2. parameter sets in any order ----------------------------------------------------------

def _scenario_parameter_sets() -> dict[str, list[tuple[str, dict[str, object]]]]:
    """identifier -> [(where, {variable: value})] from every scenario sidecar in dist/ (the
    Gauss-Seidel set and the Jacobi set each), without repeats."""
    out: dict[str, list[tuple[str, dict[str, object]]]] = {}
    seen: set[tuple[str, str]] = set()
    for path in sorted(dist_dir().glob("*.json")):
        if path.name.endswith(".family.json"):
            continue
        sc = json.loads(path.read_text())
        if "components" not in sc or "parameters" not in sc:
            continue
        sets = [("", sc["parameters"])]
        if sc.get("jacobi_parameters"):
            merged = {c: {**sc["parameters"].get(c, {}), **v}
                      for c, v in sc["jacobi_parameters"].items()}
            sets.append((" (jacobi)", merged))
        for suffix, params in sets:
            for comp, values in params.items():
                if not values:
                    continue
                ident = sc["components"][comp]
                key = (ident, json.dumps(values, sort_keys=True))
                if key in seen:
                    continue
                seen.add(key)
                out.setdefault(ident, []).append((f"{path.stem}{suffix}.{comp}", dict(values)))
    return out


# Consistent sets whose first value alone breaks a cross-parameter check with the other
# values at their start (issue 23's examples): refused in one order by the former layer.
ISSUE_SETS: dict[str, dict[str, object]] = {
    "cyl004": {"p_t": 6e6, "p_s": 8e6},
    "excavator000_tsblf": {"f1_inf": 0.2, "f1_0": 0.3},
    "servo002": {"p_load_start": 3e7, "p_s": 4e7},
    "boom003_arc": {"q2_min": 2.5, "q2_start": 3.0, "q2_max": 4.0},
}


def orders(names: list[str], seed: str) -> list[list[str]]:
    """Every order for up to 4 names; else as given, reversed and four seeded shuffles."""
    if len(names) <= 4:
        return [list(p) for p in itertools.permutations(names)]
    rng = random.Random(seed)
    out = [list(names), list(reversed(names))]
    for _ in range(4):
        shuffled = list(names)
        rng.shuffle(shuffled)
        out.append(shuffled)
    return out


def set_one(inst: ffi.Instance, var: ffi.Variable, value: object) -> int:
    lib, vr = inst.lib, ffi.vrs([var.vr])
    if var.type == "Real":
        return lib.fmi2SetReal(inst.c, vr, 1, ffi.reals([float(value)]))
    if var.type in ("Integer", "Enumeration"):
        return lib.fmi2SetInteger(inst.c, vr, 1, ffi.ints([int(value)]))
    if var.type == "Boolean":
        return lib.fmi2SetBoolean(inst.c, vr, 1, ffi.ints([1 if value else 0]))
    return lib.fmi2SetString(inst.c, vr, 1, (C.c_char_p * 1)(str(value).encode()))


def initialise_in_order(lib: ffi.Library, by_name: dict[str, ffi.Variable],
                        values: dict[str, object], order: list[str],
                        in_init_mode: bool = False) -> tuple[int, list[str]]:
    """Sets ``values`` one per call in ``order`` (before initialisation, or in initialisation
    mode) and initialises; returns the first status above fmi2OK (or fmi2OK) and the log."""
    inst = ffi.Instance(lib, b"order")
    try:
        assert inst.c, inst.take_log()
        c = inst.c
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == ffi.OK
        if in_init_mode:
            assert lib.fmi2EnterInitializationMode(c) == ffi.OK
        status = ffi.OK
        for name in order:
            status = max(status, set_one(inst, by_name[name], values[name]))
        if not in_init_mode:
            status = max(status, lib.fmi2EnterInitializationMode(c))
        status = max(status, lib.fmi2ExitInitializationMode(c))
        return status, [r.message for r in inst.take_log() if r.status >= ffi.WARNING]
    finally:
        inst.free()


def test_scenario_parameter_sets_are_accepted_in_any_order(dist: Path) -> None:
    """Every parameter set a shipped scenario gives an FMU (and the consistent sets of
    ``ISSUE_SETS``), one value per call, in every order (up to 4 values) or in six orders (as
    given, reversed, four seeded shuffles), set before initialisation and once in
    initialisation mode: accepted, and the FMU initialises."""
    sets = _scenario_parameter_sets()
    assert sets, "no scenario sidecar with parameters in dist/"
    for ident, values in ISSUE_SETS.items():
        sets.setdefault(ident, []).append((f"issue 23 {ident}", values))
    failures, tried = [], 0
    for ident, entries in sorted(sets.items()):
        fmu = ffi.unpack(dist / f"{ident}.fmu")
        lib = ffi.Library(fmu)
        by_name = {v.name: v for v in fmu.variables}
        for where, values in entries:
            names = list(values)
            for k, order in enumerate(orders(names, where)):
                for in_init in ([False, True] if k == 0 else [False]):
                    st, log = initialise_in_order(lib, by_name, values, order, in_init)
                    tried += 1
                    if st != ffi.OK:
                        failures.append(f"{where} in order {order}"
                                        f"{' (init mode)' if in_init else ''}: {log[-2:]}")
    record("probe: parameter orders", "all", tried, len(failures))
    assert not failures, f"{len(failures)} of {tried} refused:\n" + "\n".join(failures[:20])
    assert tried > 100


# (identifier, values one of which alone breaks a cross-check, the other that repairs it,
#  a word the message must hold): the cases of issue 23.
CROSS_CASES = [
    ("cyl004", {"p_t": 6e6}, {"p_s": 8e6}, "p_t"),
    ("servo002", {"p_load_start": 3e7}, {"p_s": 4e7}, "p_load_start"),
    ("boom003_arc", {"q2_start": 3.0}, {"q2_max": 4.0}, "q2_start"),
]


@pytest.mark.parametrize("ident,bad,repair,word", CROSS_CASES,
                         ids=[c[0] for c in CROSS_CASES])
def test_a_broken_cross_check_is_refused_at_initialisation(
        dist: Path, ident: str, bad: dict, repair: dict, word: str) -> None:
    """The first value alone breaks a cross-parameter check: accepted at set time, refused by
    fmi2ExitInitializationMode with the model's message; with the second value set as well,
    in either order, the FMU initialises."""
    path = dist / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing")
    fmu = ffi.unpack(path)
    lib = ffi.Library(fmu)
    by_name = {v.name: v for v in fmu.variables}
    inst = ffi.Instance(lib, b"cross")
    try:
        c = inst.c
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == ffi.OK
        for name, value in bad.items():
            assert set_one(inst, by_name[name], value) == ffi.OK, inst.take_log()
        assert lib.fmi2EnterInitializationMode(c) == ffi.OK, inst.take_log()
        assert lib.fmi2ExitInitializationMode(c) == ffi.ERROR
        log = [r.message for r in inst.take_log() if r.status == ffi.ERROR]
        assert any("fmi2ExitInitializationMode" in m and word in m for m in log), log
        # Still in initialisation mode: the master may repair the set and initialise.
        for name, value in repair.items():
            assert set_one(inst, by_name[name], value) == ffi.OK, inst.take_log()
        assert lib.fmi2ExitInitializationMode(c) == ffi.OK, inst.take_log()
    finally:
        inst.free()
    both = {**bad, **repair}
    for order in itertools.permutations(both):
        st, log = initialise_in_order(lib, by_name, both, list(order))
        assert st == ffi.OK, (order, log)


# --- 6. a component of another model ---------------------------------------------------------

def test_a_component_of_another_fmu_is_refused(dist: Path) -> None:
    """Two FMU libraries in this process: a component of one handed to the other's functions
    gives fmi2Error (the tag at the start of every instance differs) and leaves it intact."""
    fmus = dist_fmus()
    assert len(fmus) >= 2
    a_fmu, b_fmu = ffi.unpack(dist / "servo002.fmu"), ffi.unpack(dist / "reference.fmu")
    a_lib, b_lib = ffi.Library(a_fmu), ffi.Library(b_fmu)
    a = ffi.Instance(a_lib, b"a")
    try:
        assert a.c
        c = a.c
        x = (C.c_double * 1)()
        vr = ffi.vrs([0])
        for lib in (b_lib,):
            assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == ffi.ERROR
            assert lib.fmi2EnterInitializationMode(c) == ffi.ERROR
            assert lib.fmi2GetReal(c, vr, 1, x) == ffi.ERROR
            assert lib.fmi2SetReal(c, vr, 1, ffi.reals([1.0])) == ffi.ERROR
            assert lib.fmi2DoStep(c, 0.0, 1e-3, 1) == ffi.ERROR
            assert lib.fmi2Reset(c) == ffi.ERROR
            lib.fmi2FreeInstance(c)  # refused silently: not its instance
        # The instance is intact and still works with its own library.
        assert a_lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == ffi.OK
        assert a_lib.fmi2EnterInitializationMode(c) == ffi.OK
        assert a_lib.fmi2ExitInitializationMode(c) == ffi.OK
        assert a_lib.fmi2DoStep(c, 0.0, 1e-3, 1) == ffi.OK
    finally:
        a.free()
