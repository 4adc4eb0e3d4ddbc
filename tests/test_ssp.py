"""SSP and sidecar parsing on small archives written here (no FMU binary needed)."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any

import pytest

from excavator_fmu.scenario import load_scenario, scenario_from_dict
from excavator_fmu.ssp import (
    SspError,
    consistency_problems,
    effective_parameters,
    extracted_ssp,
    read_ssp,
)

NS = ('xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
      'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
      'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')

SSV = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet {NS} version="1.0" name="reference"><ssv:Parameters>
<ssv:Parameter name="mode"><ssv:Integer value="1"/></ssv:Parameter>
<ssv:Parameter name="amplitude1"><ssv:Real value="0.06"/></ssv:Parameter>
<ssv:Parameter name="table"><ssv:String value="ref.csv"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>"""

SSD = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="demo">
<ssd:System name="demo"><ssd:Elements>
 <ssd:Component name="reference" source="resources/reference.fmu">
  <ssd:Connectors><ssd:Connector name="r" kind="output"><ssc:Real unit="m"/></ssd:Connector></ssd:Connectors>
  <ssd:ParameterBindings><ssd:ParameterBinding source="resources/reference.ssv"/></ssd:ParameterBindings>
 </ssd:Component>
 <ssd:Component name="plant" source="resources/servo002.fmu">
  <ssd:Connectors><ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
   <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
  <ssd:ParameterBindings><ssd:ParameterBinding prefix="plant.">
   <ssd:ParameterValues><ssv:ParameterSet version="1.0" name="plant"><ssv:Parameters>
    <ssv:Parameter name="plant.m"><ssv:Real value="200"/></ssv:Parameter>
    <ssv:Parameter name="plant.leak"><ssv:Boolean value="true"/></ssv:Parameter>
   </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>
  </ssd:ParameterBinding></ssd:ParameterBindings>
 </ssd:Component>
 <ssd:Component name="controller" source="resources/servo002_pid.fmu"/>
</ssd:Elements>
<ssd:Connections>
 <ssd:Connection startElement="reference" startConnector="r" endElement="controller" endConnector="x_d"/>
 <ssd:Connection startElement="controller" startConnector="u" endElement="plant" endConnector="u"/>
</ssd:Connections></ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>"""


def write_ssp(path: Path, ssd: str = SSD, extra: dict[str, str] | None = None) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.writestr("resources/reference.ssv", SSV)
        for ident in ("reference", "servo002", "servo002_pid"):
            z.writestr(f"resources/{ident}.fmu", b"not a real fmu")
        for name, text in (extra or {}).items():
            z.writestr(name, text)
    return path


def sidecar(**over: Any) -> dict[str, Any]:
    d: dict[str, Any] = {
        "id": "demo", "seed": "002", "plant": "servo002", "controller": "servo002_pid",
        "ssp": "demo.ssp",
        "components": {"controller": "servo002_pid", "plant": "servo002",
                       "reference": "reference"},
        "parameters": {"reference": {"mode": 1, "amplitude1": 0.06, "table": "ref.csv"},
                       "plant": {"m": 200.0, "leak": True}},
        "connections": [["reference.r", "controller.x_d"], ["controller.u", "plant.u"]],
        "coupling_order": ["controller", "plant", "reference"],
        "start_time": 0.0, "stop_time": 2.0, "step": 0.001,
        "axes": [{"name": "y", "reference": "reference.r", "measured": "plant.y", "unit": "m"}],
        "bands": [{"metric": "max_abs_error", "axis": "y", "max": 0.006, "source": "Table 2"}],
        "notes": "",
    }
    d.update(over)
    return d


def test_reads_components_bindings_connections(tmp_path: Path) -> None:
    s = read_ssp(write_ssp(tmp_path / "demo.ssp"), tmp_path / "x")
    assert list(s.components) == ["reference", "plant", "controller"]
    ref, plant = s.components["reference"], s.components["plant"]
    assert ref.fmu_path == (tmp_path / "x" / "resources" / "reference.fmu").resolve()
    assert ref.fmu_path.is_file()
    assert ref.connectors[0].unit == "m" and ref.connectors[0].kind == "output"
    assert {k: (p.type, p.value) for k, p in ref.parameters.items()} == {
        "mode": ("Integer", 1), "amplitude1": ("Real", 0.06), "table": ("String", "ref.csv")}
    assert ref.parameter_sources == ["resources/reference.ssv"]
    # inline binding, with the binding's prefix stripped
    assert {k: p.value for k, p in plant.parameters.items()} == {"m": 200.0, "leak": True}
    assert plant.parameter_sources == ["inline"]
    assert s.connection_pairs() == [("reference.r", "controller.x_d"), ("controller.u", "plant.u")]
    assert (s.default_experiment.start_time, s.default_experiment.stop_time) == (0.0, 2.0)


def test_sidecar_consistency(tmp_path: Path) -> None:
    write_ssp(tmp_path / "demo.ssp")
    (tmp_path / "demo.json").write_text(json.dumps(sidecar()))
    sc = load_scenario(tmp_path / "demo.json")
    assert sc.ssp == (tmp_path / "demo.ssp").resolve()
    assert sc.n_steps == 2000
    with extracted_ssp(sc.ssp) as s:
        assert consistency_problems(sc, s) == []
        assert effective_parameters(sc, s)["plant"] == {"m": 200.0, "leak": True}
        bad = scenario_from_dict(sidecar(
            parameters={"reference": {"mode": 2, "amplitude1": 0.06, "table": "ref.csv"},
                        "plant": {"m": 200.0, "leak": True, "extra": 1.0}},
            connections=[["reference.r", "controller.x_d"]], stop_time=3.0), tmp_path / "d.json")
        problems = consistency_problems(bad, s)
        assert any("reference.mode: sidecar 2 vs SSD 1" in p for p in problems)
        assert any("plant.extra: in sidecar, not in SSD" in p for p in problems)
        assert any(p.startswith("connections differ") for p in problems)
        assert any(p.startswith("stop_time") for p in problems)
        with pytest.raises(SspError, match="reference.mode"):
            effective_parameters(bad, s)


@pytest.mark.parametrize("change, message", [
    ({"coupling_order": ["controller", "plant"]}, "coupling_order"),
    ({"connections": [["reference.r", "nobody.x"]]}, "unknown component"),
    ({"connections": [["reference.r", "plant.u"], ["controller.u", "plant.u"]]}, "more than once"),
    ({"bands": [{"metric": "rmse", "axis": "y"}]}, "none of max, min, range"),
    ({"bands": [{"metric": "rmse", "axis": "z", "max": 1}]}, "unknown axis"),
    ({"stop_time": 2.0005}, "whole number of steps"),
])
def test_sidecar_rejects_inconsistent_files(change: dict[str, Any], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        scenario_from_dict(sidecar(**change))


def test_sidecar_missing_key() -> None:
    d = sidecar()
    del d["coupling_order"]
    with pytest.raises(ValueError, match="coupling_order"):
        scenario_from_dict(d)


def test_rejects_escaping_zip_member(tmp_path: Path) -> None:
    p = write_ssp(tmp_path / "evil.ssp", extra={"../outside.txt": "x"})
    with pytest.raises(SspError, match="escapes"):
        read_ssp(p, tmp_path / "x")
    assert not (tmp_path / "outside.txt").exists()


def test_missing_ssv_and_mapping(tmp_path: Path) -> None:
    ssd = SSD.replace("resources/reference.ssv", "resources/nope.ssv")
    with pytest.raises(SspError, match="nope.ssv missing"):
        read_ssp(write_ssp(tmp_path / "a.ssp", ssd), tmp_path / "a")
    ssd = SSD.replace('<ssd:ParameterBinding source="resources/reference.ssv"/>',
                      '<ssd:ParameterBinding source="resources/reference.ssv">'
                      '<ssd:ParameterMapping source="m.ssm"/></ssd:ParameterBinding>')
    with pytest.raises(SspError, match="ParameterMapping"):
        read_ssp(write_ssp(tmp_path / "b.ssp", ssd), tmp_path / "b")
