"""The shared libraries inside the FMUs, and how an FMU finds its resources.

- Each ``binaries/linux64/<id>.so`` exports exactly the 34 functions of the FMI 2.0 common and
  co-simulation API and the 75 functions of ``fmi3Functions.h``, and no other symbol, so two
  FMUs loaded into one process cannot collide. The FMI 3.0 FMU ``dist/fmi3/<id>.fmu`` holds
  the same library under ``binaries/x86_64-linux/`` and its committed FMI 3.0 description.
- The registry's library targets (``<crate>/fmus/<id>.rs``, generated from
  ``fmu-pack/src/registry.rs``), the built FMUs and the committed ``modelDescription/`` name the
  same models, and each FMU carries its committed description.
- The reference FMU in table mode reads ``resources/table.csv`` through every spelling of the
  resource location that hosts send; a location that is not a local path is reported and the
  instance still works as long as it does not need its resources.
"""

from __future__ import annotations

import shutil
import subprocess
import urllib.parse
import zipfile
from pathlib import Path

import pytest
from fmpy.fmi2 import fmi2Error

from tests.conftest import REFERENCE, REPO
from tests.fmi_support import instance
from excavator_fmu.fmu import LogCollector, UnpackedFmu, status_of

pytestmark = pytest.mark.fmu

# The FMI 2.0 common (25) and co-simulation (9) functions, from fmi2Functions.h.
FMI2_FUNCTIONS = frozenset("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger
fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep
fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())


# The 75 functions of fmi3Functions.h (FMI 3.0: common, Model Exchange, Co-Simulation,
# Scheduled Execution); every one is exported, the unsupported ones answer fmi3Error.
FMI3_FUNCTIONS = frozenset("""
fmi3ActivateModelPartition fmi3CompletedIntegratorStep fmi3DeserializeFMUState fmi3DoStep
fmi3EnterConfigurationMode fmi3EnterContinuousTimeMode fmi3EnterEventMode
fmi3EnterInitializationMode fmi3EnterStepMode fmi3EvaluateDiscreteStates
fmi3ExitConfigurationMode fmi3ExitInitializationMode fmi3FreeFMUState fmi3FreeInstance
fmi3GetAdjointDerivative fmi3GetBinary fmi3GetBoolean fmi3GetClock
fmi3GetContinuousStateDerivatives fmi3GetContinuousStates fmi3GetDirectionalDerivative
fmi3GetEventIndicators fmi3GetFMUState fmi3GetFloat32 fmi3GetFloat64 fmi3GetInt16 fmi3GetInt32
fmi3GetInt64 fmi3GetInt8 fmi3GetIntervalDecimal fmi3GetIntervalFraction
fmi3GetNominalsOfContinuousStates fmi3GetNumberOfContinuousStates
fmi3GetNumberOfEventIndicators fmi3GetNumberOfVariableDependencies fmi3GetOutputDerivatives
fmi3GetShiftDecimal fmi3GetShiftFraction fmi3GetString fmi3GetUInt16 fmi3GetUInt32
fmi3GetUInt64 fmi3GetUInt8 fmi3GetVariableDependencies fmi3GetVersion
fmi3InstantiateCoSimulation fmi3InstantiateModelExchange fmi3InstantiateScheduledExecution
fmi3Reset fmi3SerializeFMUState fmi3SerializedFMUStateSize fmi3SetBinary fmi3SetBoolean
fmi3SetClock fmi3SetContinuousStates fmi3SetDebugLogging fmi3SetFMUState fmi3SetFloat32
fmi3SetFloat64 fmi3SetInt16 fmi3SetInt32 fmi3SetInt64 fmi3SetInt8 fmi3SetIntervalDecimal
fmi3SetIntervalFraction fmi3SetShiftDecimal fmi3SetShiftFraction fmi3SetString fmi3SetTime
fmi3SetUInt16 fmi3SetUInt32 fmi3SetUInt64 fmi3SetUInt8 fmi3Terminate fmi3UpdateDiscreteStates
""".split())


def exported_symbols(so: Path) -> set[str]:
    """Defined dynamic symbols of ``so`` (functions and data), as the dynamic linker sees them."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True,
                         capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def test_the_standard_has_34_functions() -> None:
    assert len(FMI2_FUNCTIONS) == 34


def test_the_fmi3_standard_has_75_functions() -> None:
    assert len(FMI3_FUNCTIONS) == 75
    assert all(n.startswith("fmi3") for n in FMI3_FUNCTIONS)


def test_each_library_exports_exactly_the_fmi_functions(dist_fmu: Path | None) -> None:
    assert dist_fmu is not None
    fmu = UnpackedFmu(dist_fmu)
    try:
        so = fmu.unzip_dir / "binaries" / "linux64" / f"{fmu.identifier}.so"
        symbols = exported_symbols(so)
        assert symbols - FMI2_FUNCTIONS - FMI3_FUNCTIONS == set(), "exports beyond FMI 2.0/3.0"
        assert FMI2_FUNCTIONS - symbols == set(), "FMI 2.0 functions missing"
        assert FMI3_FUNCTIONS - symbols == set(), "FMI 3.0 functions missing"
    finally:
        fmu.cleanup()


def test_registry_libraries_and_descriptions_agree(dist: Path) -> None:
    crates = ("fmu-plant", "fmu-controller")
    targets = {p.stem for c in crates for p in (REPO / c / "fmus").glob("*.rs")}
    described = {p.stem for p in (REPO / "modelDescription").glob("*.xml")}
    built = {p.stem for p in dist.glob("*.fmu")}
    assert targets == described, targets ^ described
    assert built == targets, built ^ targets
    for fmu in sorted(dist.glob("*.fmu")):
        with zipfile.ZipFile(fmu) as z:
            inside = z.read("modelDescription.xml")
            assert f"binaries/linux64/{fmu.stem}.so" in z.namelist(), fmu.name
        assert inside == (REPO / "modelDescription" / f"{fmu.stem}.xml").read_bytes(), fmu.name
    # The FMI 3.0 twins: the same library, the committed FMI 3.0 description.
    assert {p.stem for p in (dist / "fmi3").glob("*.fmu")} == targets
    assert {p.stem for p in (REPO / "modelDescription" / "fmi3").glob("*.xml")} == targets
    for fmu in sorted(dist.glob("*.fmu")):
        with zipfile.ZipFile(fmu) as z2, zipfile.ZipFile(dist / "fmi3" / fmu.name) as z3:
            so = z2.read(f"binaries/linux64/{fmu.stem}.so")
            assert z3.read(f"binaries/x86_64-linux/{fmu.stem}.so") == so, fmu.name
            assert z3.read("modelDescription.xml") == (
                REPO / "modelDescription" / "fmi3" / f"{fmu.stem}.xml").read_bytes(), fmu.name


@pytest.fixture(scope="module")
def reference_fmu(fmu_paths: dict[str, Path]) -> UnpackedFmu:
    fmu = UnpackedFmu(fmu_paths[REFERENCE])
    yield fmu  # type: ignore[misc]
    fmu.cleanup()


def table_value(fmu: UnpackedFmu, t: float) -> float:
    """The ``boom`` column of the shipped table at the knot ``t``."""
    text = (fmu.unzip_dir / "resources" / "table.csv").read_text()
    rows = [ln.split(",") for ln in text.splitlines() if ln and not ln.startswith("#")]
    col = rows[0].index("boom")
    return next(float(row[col]) for row in rows[1:] if float(row[0]) == t)


def run_table(fmu: UnpackedFmu, location: str, log: LogCollector) -> tuple[int, float]:
    """Initialise the reference in table mode with ``location``; (status, r after 2 s)."""
    with instance(fmu, "table", init=False, log=log, resource_location=location) as inst:
        inst.setup(0.0)
        inst.slave.setInteger([inst.vr("mode")], [2])
        inst.slave.setString([inst.vr("table_column")], ["boom"])
        inst.enter_init()
        status = status_of(inst.exit_init)
        if status >= fmi2Error:
            return status, float("nan")
        for k in range(2000):
            inst.do_step(k * 1e-3, 1e-3)
        return status, inst.slave.getReal([inst.vr("r")])[0]


def locations(resources: Path) -> dict[str, str]:
    """Every spelling of ``resources`` that hosts send, percent-encoded where needed."""
    p = urllib.parse.quote(resources.as_posix())
    return {
        "file:///": "file://" + p,
        "file:/": "file:" + p,
        "file://localhost/": "file://localhost" + p,
        "trailing slash": "file://" + p + "/",
        "localhost, trailing slash": "file://localhost" + p + "/",
    }


@pytest.mark.parametrize("folder", ["plain", "my res %41"])
def test_resource_locations(reference_fmu: UnpackedFmu, tmp_path: Path, folder: str) -> None:
    """``my res %41`` must be percent-decoded exactly once: "%2541" -> "%41", not "A"."""
    resources = tmp_path / folder / "resources"
    shutil.copytree(reference_fmu.unzip_dir / "resources", resources)
    results = {}
    for name, loc in locations(resources).items():
        log = LogCollector()
        status, r = run_table(reference_fmu, loc, log)
        assert status < fmi2Error, f"{name}: {loc}: {[str(x) for x in log.records]}"
        results[name] = r
    assert len(set(results.values())) == 1, results
    # r(2 s) is the table's boom value at that knot (an interpolant passes through its knots),
    # not the default sine (0 at t = 2 s).
    r = next(iter(results.values()))
    assert table_value(reference_fmu, 2.0) != 0.0
    assert r == pytest.approx(table_value(reference_fmu, 2.0), abs=1e-12)


def test_missing_table_is_a_clear_error(reference_fmu: UnpackedFmu, tmp_path: Path) -> None:
    empty = tmp_path / "resources"
    empty.mkdir()
    log = LogCollector()
    status, _ = run_table(reference_fmu, empty.as_uri(), log)
    assert status >= fmi2Error
    assert any("table.csv" in str(r) for r in log.records), [str(r) for r in log.records]


def test_remote_location_is_reported_not_fatal(reference_fmu: UnpackedFmu) -> None:
    """A location on another host cannot be a path: fmi2Instantiate warns and the sine mode,
    which needs no resources, still runs."""
    log = LogCollector()
    with instance(reference_fmu, "remote", log=log,
                  resource_location="http://example.invalid/resources") as inst:
        inst.do_step(0.0, 1e-3)
        assert inst.slave.getReal([inst.vr("r")])[0] != 0.0
    assert any("resource" in str(r).lower() for r in log.records), [str(r) for r in log.records]
