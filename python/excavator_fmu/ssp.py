"""Read an SSP 1.0 archive: SystemStructure.ssd, its components, connections, parameter bindings.

Parameter bindings are read from ``ssd:ParameterBinding source="....ssv"`` (path relative to the
SSD's folder, as SSP 1.0 says) and from inline ``ssd:ParameterBinding/ssd:ParameterValues/
ssv:ParameterSet``. A binding's ``prefix`` is stripped from parameter names. Parameter mappings
(``ssd:ParameterMapping``) are not supported and raise.

Elements are matched by local name; the namespace is checked to be the SSP 1.0 one where given.
``ssd:DefaultExperiment`` is a child of ``ssd:SystemStructureDescription`` (SSP 1.0); one inside
``ssd:System`` is accepted too.

Typical use::

    with extracted_ssp("dist/servo_sine_pid.ssp") as system:
        system.components["plant"].fmu_path
"""

from __future__ import annotations

import contextlib
import math
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from urllib.parse import unquote

from .scenario import ParamValue, Scenario

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration", "Binary")


@dataclass(frozen=True)
class Parameter:
    name: str
    type: str  # Real | Integer | Boolean | String | Enumeration
    value: ParamValue


@dataclass(frozen=True)
class Connector:
    name: str
    kind: str  # input | output | parameter | calculatedParameter | inout
    type: str | None  # Real | Integer | ... (None when the connector gives no type)
    unit: str | None = None


@dataclass(frozen=True)
class Connection:
    start_element: str | None  # None: a system-level connector
    start_connector: str
    end_element: str | None
    end_connector: str

    @property
    def start(self) -> str:
        return f"{self.start_element}.{self.start_connector}"

    @property
    def end(self) -> str:
        return f"{self.end_element}.{self.end_connector}"


@dataclass
class Component:
    name: str
    source: str  # as written in the SSD, e.g. "resources/servo002.fmu"
    fmu_path: Path  # resolved inside the extracted archive
    connectors: list[Connector] = field(default_factory=list)
    parameters: dict[str, Parameter] = field(default_factory=dict)
    parameter_sources: list[str] = field(default_factory=list)  # ".ssv" files or "inline"


@dataclass(frozen=True)
class DefaultExperiment:
    start_time: float | None = None
    stop_time: float | None = None


@dataclass
class SystemStructure:
    name: str
    system_name: str
    root: Path  # folder holding SystemStructure.ssd
    ssd_path: Path
    components: dict[str, Component]
    connections: list[Connection]
    default_experiment: DefaultExperiment

    def parameter_values(self) -> dict[str, dict[str, ParamValue]]:
        """{component: {variable: value}} from all parameter bindings."""
        return {c.name: {p.name: p.value for p in c.parameters.values()}
                for c in self.components.values()}

    def connection_pairs(self) -> list[tuple[str, str]]:
        return [(c.start, c.end) for c in self.connections]


class SspError(ValueError):
    """The SSP archive or one of its files does not have the expected form."""


def _local(tag: str) -> tuple[str | None, str]:
    if tag.startswith("{"):
        ns, _, name = tag[1:].partition("}")
        return ns, name
    return None, tag


def _is(el: ET.Element, name: str, ns: str | None = None) -> bool:
    el_ns, el_name = _local(el.tag)
    return el_name == name and (ns is None or el_ns is None or el_ns == ns)


def _child(el: ET.Element, name: str) -> ET.Element | None:
    for c in el:
        if _is(c, name):
            return c
    return None


def _children(el: ET.Element | None, name: str) -> list[ET.Element]:
    return [] if el is None else [c for c in el if _is(c, name)]


def _parse_value(type_name: str, text: str) -> ParamValue:
    if type_name == "Real":
        return float(text)
    if type_name in ("Integer", "Enumeration"):
        return int(text)
    if type_name == "Boolean":
        t = text.strip().lower()
        if t in ("true", "1"):
            return True
        if t in ("false", "0"):
            return False
        raise SspError(f"bad Boolean value {text!r}")
    return text


def parse_parameter_set(el: ET.Element, prefix: str = "") -> dict[str, Parameter]:
    """Parse an ``ssv:ParameterSet`` element into {name: Parameter}."""
    if not _is(el, "ParameterSet", SSV_NS):
        raise SspError(f"expected ssv:ParameterSet, got {el.tag}")
    out: dict[str, Parameter] = {}
    for p in _children(_child(el, "Parameters"), "Parameter"):
        name = p.get("name")
        if not name:
            raise SspError("ssv:Parameter without a name")
        if prefix and name.startswith(prefix):
            name = name[len(prefix):]
        typed = [c for c in p if _local(c.tag)[1] in TYPES]
        if len(typed) != 1:
            raise SspError(f"parameter {name!r}: expected one typed value element")
        type_name = _local(typed[0].tag)[1]
        value = typed[0].get("value")
        if value is None:
            raise SspError(f"parameter {name!r}: no value attribute")
        out[name] = Parameter(name, type_name, _parse_value(type_name, value))
    return out


def read_ssv(path: Path, prefix: str = "") -> dict[str, Parameter]:
    """Read a ``.ssv`` file (root element ``ssv:ParameterSet``)."""
    return parse_parameter_set(ET.parse(path).getroot(), prefix)


def _resolve_inside(root: Path, source: str) -> Path:
    """Resolve a relative SSP URI (posix, no scheme) against the SSD's folder."""
    if "://" in source or source.startswith("file:"):
        raise SspError(f"only relative sources are supported, got {source!r}")
    # A source is a URI reference (SSP 1.0): percent-escapes such as %20 are decoded.
    rel = PurePosixPath(unquote(source.split("#", 1)[0]))
    p = (root / Path(*rel.parts)).resolve()
    if root.resolve() not in p.parents and p != root.resolve():
        raise SspError(f"source {source!r} points outside the archive")
    return p


def _component(el: ET.Element, root: Path) -> Component:
    name, source = el.get("name"), el.get("source")
    if not name or not source:
        raise SspError("ssd:Component needs name and source")
    comp = Component(name=name, source=source, fmu_path=_resolve_inside(root, source))
    for c in _children(_child(el, "Connectors"), "Connector"):
        typed = [t for t in c if _local(t.tag)[1] in TYPES]
        comp.connectors.append(Connector(
            name=c.get("name", ""),
            kind=c.get("kind", ""),
            type=_local(typed[0].tag)[1] if typed else None,
            unit=typed[0].get("unit") if typed else None,
        ))
    for b in _children(_child(el, "ParameterBindings"), "ParameterBinding"):
        if _child(b, "ParameterMapping") is not None:
            raise SspError(f"component {name}: ssd:ParameterMapping is not supported")
        prefix = b.get("prefix", "")
        src = b.get("source")
        if src:
            path = _resolve_inside(root, src)
            if not path.is_file():
                raise SspError(f"component {name}: parameter binding source {src} missing")
            params = read_ssv(path, prefix)
            comp.parameter_sources.append(src)
        else:
            values = _child(b, "ParameterValues")
            pset = _child(values, "ParameterSet") if values is not None else None
            if pset is None:
                raise SspError(f"component {name}: ParameterBinding without source or values")
            params = parse_parameter_set(pset, prefix)
            comp.parameter_sources.append("inline")
        comp.parameters.update(params)  # later bindings override earlier ones (SSP 1.0)
    return comp


def _float_attr(el: ET.Element | None, key: str) -> float | None:
    if el is None or el.get(key) is None:
        return None
    return float(el.get(key))  # type: ignore[arg-type]


def read_ssd(ssd_path: Path) -> SystemStructure:
    """Parse an extracted ``SystemStructure.ssd``; sources are resolved against its folder."""
    root_el = ET.parse(ssd_path).getroot()
    if not _is(root_el, "SystemStructureDescription", SSD_NS):
        raise SspError(f"{ssd_path}: root is {root_el.tag}, not ssd:SystemStructureDescription")
    system = _child(root_el, "System")
    if system is None:
        raise SspError(f"{ssd_path}: no ssd:System")
    root = ssd_path.parent
    comps: dict[str, Component] = {}
    for el in _children(_child(system, "Elements"), "Component"):
        comp = _component(el, root)
        if comp.name in comps:
            raise SspError(f"duplicate component name {comp.name}")
        comps[comp.name] = comp
    conns = [
        Connection(
            start_element=c.get("startElement"),
            start_connector=c.get("startConnector", ""),
            end_element=c.get("endElement"),
            end_connector=c.get("endConnector", ""),
        )
        for c in _children(_child(system, "Connections"), "Connection")
    ]
    de = _child(root_el, "DefaultExperiment")
    if de is None:  # Element truthiness is its child count: compare with None explicitly
        de = _child(system, "DefaultExperiment")
    return SystemStructure(
        name=root_el.get("name", ""),
        system_name=system.get("name", ""),
        root=root,
        ssd_path=ssd_path,
        components=comps,
        connections=conns,
        default_experiment=DefaultExperiment(
            _float_attr(de, "startTime"), _float_attr(de, "stopTime")),
    )


def extract_ssp(ssp_path: Path, dest: Path) -> Path:
    """Unzip an SSP into ``dest`` (refusing absolute or escaping member names); returns the SSD."""
    dest = dest.resolve()
    with zipfile.ZipFile(ssp_path) as z:
        for info in z.infolist():
            if "\\" in info.filename:
                raise SspError(f"{ssp_path}: backslash in zip member {info.filename!r}")
            target = (dest / info.filename).resolve()
            if dest not in target.parents and target != dest:
                raise SspError(f"{ssp_path}: member {info.filename!r} escapes the archive")
        z.extractall(dest)
    ssd = dest / "SystemStructure.ssd"
    if not ssd.is_file():
        raise SspError(f"{ssp_path}: no SystemStructure.ssd at the archive root")
    return ssd


def read_ssp(ssp_path: str | Path, dest: Path) -> SystemStructure:
    """Extract ``ssp_path`` into ``dest`` and parse it."""
    return read_ssd(extract_ssp(Path(ssp_path), dest))


@contextlib.contextmanager
def extracted_ssp(ssp_path: str | Path) -> Iterator[SystemStructure]:
    """Extract an SSP into a temporary folder for the duration of the ``with`` block."""
    with tempfile.TemporaryDirectory(prefix="ssp-") as tmp:
        yield read_ssp(ssp_path, Path(tmp))


def _same_value(a: ParamValue, b: ParamValue) -> bool:
    """Equal, with floats compared to 1e-12 relative (the SSD holds decimal text)."""
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=0.0)


def consistency_problems(sc: Scenario, system: SystemStructure) -> list[str]:
    """Differences between the sidecar and the SSD it names (empty list: they agree)."""
    problems: list[str] = []
    if set(sc.components) != set(system.components):
        problems.append(
            f"components: sidecar {sorted(sc.components)} vs SSD {sorted(system.components)}")
    for name, ident in sc.components.items():
        comp = system.components.get(name)
        if comp is not None and comp.fmu_path.stem != ident:
            problems.append(f"component {name}: sidecar says {ident}, SSD source {comp.source}")
    if sorted(sc.connections) != sorted(system.connection_pairs()):
        problems.append(
            f"connections differ: sidecar {sorted(sc.connections)} vs SSD "
            f"{sorted(system.connection_pairs())}")
    ssd_params = system.parameter_values()
    for cname, values in sc.parameters.items():
        for var, val in values.items():
            got = ssd_params.get(cname, {}).get(var)
            if got is None:
                problems.append(f"parameter {cname}.{var}: in sidecar, not in SSD")
            elif not _same_value(got, val):
                problems.append(f"parameter {cname}.{var}: sidecar {val!r} vs SSD {got!r}")
    for cname, values in ssd_params.items():
        for var in values:
            if var not in sc.parameters.get(cname, {}):
                problems.append(f"parameter {cname}.{var}: in SSD, not in sidecar")
    de = system.default_experiment
    if de.start_time is not None and abs(de.start_time - sc.start_time) > 1e-12:
        problems.append(f"start_time: sidecar {sc.start_time} vs SSD {de.start_time}")
    if de.stop_time is not None and abs(de.stop_time - sc.stop_time) > 1e-12:
        problems.append(f"stop_time: sidecar {sc.stop_time} vs SSD {de.stop_time}")
    return problems


def effective_parameters(sc: Scenario, system: SystemStructure) -> dict[str, dict[str, ParamValue]]:
    """Parameters to apply: the SSD's bindings, plus sidecar values the SSD lacks.

    A value given by both with different values raises: the scenario would be ambiguous.
    """
    out = system.parameter_values()
    for comp, values in sc.parameters.items():
        dest = out.setdefault(comp, {})
        for var, val in values.items():
            if var in dest and not _same_value(dest[var], val):
                raise SspError(f"parameter {comp}.{var}: SSD {dest[var]!r} vs sidecar {val!r}")
            dest.setdefault(var, val)
    return out
