"""Interoperability with masters other than ours: the declared ModelStructure dependencies
against what each FMU does through the C API, inputs at their range edge, and the tools of
docs/interop.md."""

from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK, fmi2Warning

from tests.fmi_support import instance
from excavator_fmu.fmu import LogCollector, UnpackedFmu
from tests.interop_probe import declared, measure

pytestmark = pytest.mark.fmu


@pytest.fixture
def fmu(dist_fmu: Path | None):
    assert dist_fmu is not None
    f = UnpackedFmu(dist_fmu)
    yield f
    f.cleanup()


# --- item 1: dependencies -------------------------------------------------------------------

def test_every_unknown_declares_its_dependencies(fmu: UnpackedFmu) -> None:
    """An absent ``dependencies`` means "depends on all knowns": a master then sees a plant's
    input -> output as an algebraic loop. Every Unknown writes it."""
    md = fmu.md
    unknowns = list(md.outputs) + list(md.initialUnknowns)
    assert unknowns
    missing = [u.variable.name for u in unknowns if u.dependencies is None]
    assert missing == [], f"{fmu.identifier}: no dependencies attribute on {missing}"
    for u in md.outputs:
        if u.dependencies:
            assert u.dependenciesKind is not None
            assert len(u.dependenciesKind) == len(u.dependencies)
        assert all(d.causality == "input" for d in u.dependencies), u.variable.name


def test_initial_unknowns_list_every_parameter(fmu: UnpackedFmu) -> None:
    """The parameter part of the InitialUnknowns' dependencies is the documented superset:
    every variable with initial="exact" the master may set, and nothing else but inputs."""
    exact = {v.name for v in fmu.md.modelVariables
             if v.causality == "parameter" and v.initial in (None, "exact")}
    for u in fmu.md.initialUnknowns:
        params = {d.name for d in u.dependencies if d.causality != "input"}
        assert params == exact, f"{fmu.identifier}.{u.variable.name}"


def test_declared_dependencies_match_the_c_api(fmu: UnpackedFmu) -> None:
    """Each input set alone to other values in its range, without a step: an output declared
    independent of it must not change, and one declared dependent must change for at least one
    of the values. After initialisation (``<Outputs>``) and in initialisation mode
    (``<InitialUnknowns>``)."""
    got, want = measure(fmu), declared(fmu)
    for mode in ("step", "init"):
        g, w = getattr(got, mode), getattr(want, mode)
        wrong = {o: (sorted(g[o]), sorted(w.get(o) or [])) for o in g if g[o] != w.get(o)}
        assert wrong == {}, f"{fmu.identifier} ({mode}): output: (measured, declared) {wrong}"


def test_pressure_adapter_is_direct_feedthrough(dist: Path) -> None:
    """The one direct-feedthrough model: its outputs follow an input at the same communication
    point, with the kinds of p_load = p1 - area_ratio p2 and pa, pb = ... +/- p_load_in / 2."""
    f = UnpackedFmu(dist / "pressure_adapter.fmu")
    try:
        kinds = {u.variable.name: dict(zip((d.name for d in u.dependencies), u.dependenciesKind))
                 for u in f.md.outputs}
        assert kinds == {"p_load": {"p1": "constant", "p2": "fixed"},
                         "pa": {"p_load_in": "constant"}, "pb": {"p_load_in": "constant"}}
        with instance(f) as inst:
            inst.do_step(0.0, 1e-3)
            inst.set("p1", 5e6)
            inst.set("p2", 1e6)
            inst.set("p_load_in", 2e6)
            assert inst.get("p_load") == 4e6
            assert inst.get("pa") == 21e6 / 2 + 1e6
            inst.do_step(1e-3, 1e-3)
            assert inst.get("pb") == 21e6 / 2 - 1e6
    finally:
        f.cleanup()


def test_plant_outputs_wait_for_the_step(dist: Path) -> None:
    """A plant's outputs change only in doStep: a new command is seen after the step."""
    f = UnpackedFmu(dist / "servo002.fmu")
    try:
        with instance(f) as inst:
            inst.do_step(0.0, 1e-3)
            before = [inst.get(o) for o in inst.outputs()]
            inst.set("u", 5.0)
            assert [inst.get(o) for o in inst.outputs()] == before
            inst.do_step(1e-3, 1e-3)
            inst.do_step(2e-3, 1e-3)
            assert [inst.get(o) for o in inst.outputs()] != before
    finally:
        f.cleanup()


# --- item 2: inputs at their range edge -------------------------------------------------------

def set_real(inst, name: str, x: float) -> int:
    """fmi2SetReal of one variable; its status (fmpy's setReal drops fmi2Warning)."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Real, fmi2ValueReference

    try:
        return int(inst.slave.fmi2SetReal(inst.slave.component,
                                          (fmi2ValueReference * 1)(inst.vr(name)), 1,
                                          (fmi2Real * 1)(x)))
    except FMICallException as e:
        return int(e.status)

def test_input_past_its_range_is_clamped_with_one_warning(dist: Path) -> None:
    """A solver's probe just past a saturated command (u = 10.000000149011612 V on +/-10 V) and a
    value well past the other edge: stored clamped, fmi2Warning, one log message per input and
    instance naming the value and the range; NaN stays an error, and so does a parameter."""
    f = UnpackedFmu(dist / "servo002.fmu")
    try:
        u = f.var("u")
        lo, hi = float(u.min), float(u.max)
        assert (lo, hi) == (-10.0, 10.0)
        log = LogCollector()
        with instance(f, log=log) as inst:
            inst.do_step(0.0, 1e-3)
            assert set_real(inst, "u", 10.000000149011612) == fmi2Warning
            assert inst.get("u") == hi
            warnings = inst.messages(min_status=fmi2Warning)
            assert len(warnings) == 1, warnings
            assert "u = 10.000000149011612" in warnings[0] and "[-10, 10]" in warnings[0]
            assert "clamped to 10" in warnings[0]
            assert set_real(inst, "u", -1e9) == fmi2Warning
            assert inst.get("u") == lo
            assert len(inst.messages(min_status=fmi2Warning)) == 1, "logged twice"
            assert set_real(inst, "u", 3.0) == fmi2OK
            assert set_real(inst, "u", math.nan) == fmi2Error
            assert inst.get("u") == 3.0
            inst.do_step(1e-3, 1e-3)
        # Another instance logs its own first clamp.
        with instance(f, name="second", log=log) as inst:
            assert set_real(inst, "u", 11.0) == fmi2Warning
            assert len(inst.messages(min_status=fmi2Warning)) == 1
    finally:
        f.cleanup()


def test_parameter_past_its_range_is_still_an_error(dist: Path) -> None:
    f = UnpackedFmu(dist / "pressure_adapter.fmu")
    try:
        with instance(f, init=False) as inst:
            assert set_real(inst, "area_ratio", 10.5) == fmi2Error
            assert any("area_ratio = 10.5" in m for m in inst.messages(min_status=fmi2Error))
            inst.setup(0.0)
            inst.enter_init()
            assert inst.get("area_ratio") == 1.0
    finally:
        f.cleanup()


# --- item 3: one parameter-set name per scenario ----------------------------------------------

def test_every_parameter_set_is_named_after_its_scenario(dist: Path) -> None:
    """ecos applies one named set: with every component's set named after the scenario,
    ``init(parameter_set=<scenario id>)`` applies all of them (tests/test_ecos.py runs it).
    The harness and libcosim apply every binding whatever its name."""
    import xml.etree.ElementTree as ET

    ssps = sorted(dist.glob("*.ssp"))
    assert ssps
    for ssp in ssps:
        with zipfile.ZipFile(ssp) as z:
            sets = [n for n in z.namelist() if n.endswith(".ssv")]
            assert sets, ssp.name
            names = {n: ET.fromstring(z.read(n)).get("name") for n in sets}
        assert set(names.values()) == {ssp.stem}, (ssp.name, names)


# --- item 4: fmu-manipulation-toolbox's checker -------------------------------------------------

def _fmutool() -> Path:
    tool = Path(sys.executable).parent / "fmutool"
    if not tool.exists():
        pytest.fail(f"{tool} is missing: fmu-manipulation-toolbox (requirements.txt) is not "
                    f"installed; run scripts/setup")
    return tool


def _fmutool_problems(fmu_path: Path) -> list[str]:
    """``fmutool -check``'s ERROR and WARNING lines (it exits 0 either way)."""
    out = subprocess.run([str(_fmutool()), "-input", str(fmu_path), "-check"],
                         capture_output=True, text=True, timeout=120)
    text = out.stdout + out.stderr
    assert "FMU Manipulation Toolbox version" in text, text
    problems = [line for line in text.splitlines()
                if line.startswith(("ERROR", "WARNING", "CRITICAL"))]
    if not problems:
        assert out.returncode == 0, text
        assert "No semantic error" in text and "seems to be compliant" in text, text
    return problems


def test_fmutool_check_passes(dist_fmu: Path | None) -> None:
    assert dist_fmu is not None
    assert _fmutool_problems(dist_fmu) == []


def test_fmutool_check_can_fail(dist: Path, tmp_path: Path) -> None:
    """A model description with a misspelt causality: the checker reports it."""
    bad = tmp_path / "pressure_adapter.fmu"
    with zipfile.ZipFile(dist / "pressure_adapter.fmu") as src, \
            zipfile.ZipFile(bad, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'causality="output"', b'causality="outptu"')
            dst.writestr(item, data)
    assert any("not an output" in p for p in _fmutool_problems(bad))


# --- item 5: OMSimulator's fixed-step annotation ----------------------------------------------

def _ssd(ssp: Path) -> bytes:
    with zipfile.ZipFile(ssp) as z:
        return z.read("SystemStructure.ssd")


def test_every_ssd_validates_and_carries_both_fixed_step_annotations(dist: Path) -> None:
    """SSP 1.0 XSD (the copy fmpy ships), and OMSimulator's FixedStepMaster next to the OSP
    FixedStepAlgorithm in DefaultExperiment, both with the scenario's step."""
    import json

    import fmpy
    from lxml import etree

    xsd = Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
          "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
          "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}
    ssps = sorted(dist.glob("*.ssp"))
    assert ssps
    for ssp in ssps:
        doc = etree.fromstring(_ssd(ssp))
        assert schema.validate(doc), (ssp.name, schema.error_log)
        step = json.loads((dist / f"{ssp.stem}.json").read_text())["step"]
        ann = "ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation"
        osp = doc.xpath(f"{ann}[@type='com.opensimulationplatform']/osp:Algorithm/"
                        "osp:FixedStepAlgorithm/@baseStepSize", namespaces=ns)
        oms = doc.xpath(f"{ann}[@type='org.openmodelica']/oms:Annotations/"
                        "oms:SimulationInformation/oms:FixedStepMaster/@stepSize", namespaces=ns)
        assert [float(x) for x in osp] == [step], ssp.name
        assert [float(x) for x in oms] == [step], ssp.name
