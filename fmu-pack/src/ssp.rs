//! SSP 1.0 files: `dist/<scenario>.ssp`, loadable by libcosim (`CosimExecution.from_ssp_file`)
//! and by fmpy's SSP reader.
//!
//! The archive holds `SystemStructure.ssd`, `resources/<identifier>.fmu` for each model used,
//! `resources/<component>.ssv` for each component with parameter values (bound to it with
//! `<ssd:ParameterBinding source=...>`), and `resources/all-parameters.ssv` with every value
//! named `component.variable`, which is what fmpy's `simulate_ssp(parameter_set=...)` applies
//! (fmpy ignores the bindings in the SSD).
//!
//! libcosim reads the SSD with fixed prefixes (`ssd:`, `ssc:`, `ssv:`, `osp:`), needs
//! `endElement` on every connection, and takes its step from the OSP annotation in
//! `DefaultExperiment`; all of that is written here.

use crate::fmu::ZipOut;
use crate::registry::Entry;
use crate::scenario::{Component, Param, Scenario};
use crate::{write_atomic, Context, Error, Result};
use fmu_core::describe::xml::Element;
use fmu_core::{Causality, Kind};
use std::path::Path;

pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// OMSimulator's annotation namespace, as its own SSD files declare it.
pub const NS_OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// The SSD's name inside the archive.
pub const SSD_FILE: &str = "SystemStructure.ssd";
/// The parameter set with every value as `component.variable`, for fmpy.
pub const SYSTEM_PARAMETER_SET: &str = "resources/all-parameters.ssv";

/// How parameter values are bound to a component in the SSD.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// `<ssd:ParameterBinding source="resources/<component>.ssv"/>`, with the `.ssv` in the
    /// archive.
    SourceFile,
    /// `<ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet ...>` inside the SSD.
    Inline,
}

/// The binding style the packer writes. libcosim and the SSP standard accept both.
pub const BINDING: Binding = Binding::SourceFile;

/// The archive path of a component's parameter set.
pub fn ssv_path(component: &str) -> String {
    format!("resources/{component}.ssv")
}

/// The archive path of a model's FMU.
pub fn fmu_path(identifier: &str) -> String {
    format!("resources/{identifier}.fmu")
}

fn type_element(prefix: Prefix, kind: Kind) -> Element {
    match (prefix, kind) {
        (Prefix::Ssc, Kind::Real) => Element::new("ssc:Real"),
        (Prefix::Ssc, Kind::Integer) => Element::new("ssc:Integer"),
        (Prefix::Ssc, Kind::Boolean) => Element::new("ssc:Boolean"),
        (Prefix::Ssc, Kind::String) => Element::new("ssc:String"),
        (Prefix::Ssv, Kind::Real) => Element::new("ssv:Real"),
        (Prefix::Ssv, Kind::Integer) => Element::new("ssv:Integer"),
        (Prefix::Ssv, Kind::Boolean) => Element::new("ssv:Boolean"),
        (Prefix::Ssv, Kind::String) => Element::new("ssv:String"),
    }
}

#[derive(Clone, Copy)]
enum Prefix {
    Ssc,
    Ssv,
}

fn parameter(name: &str, value: &Param) -> Element {
    let typed = type_element(Prefix::Ssv, value.kind());
    let typed = match value {
        Param::Real(x) => typed.real_attr("value", *x),
        Param::Integer(x) => typed.attr("value", x.to_string()),
        Param::Boolean(x) => typed.attr("value", x.to_string()),
        Param::String(x) => typed.attr("value", x.as_str()),
    };
    Element::new("ssv:Parameter")
        .attr("name", name)
        .child(typed)
}

/// `<ssv:ParameterSet>` with these parameters, or `None` when there are none (an empty
/// `<ssv:Parameters>` is not written).
fn parameter_set_element<'a>(
    name: &str,
    parameters: impl IntoIterator<Item = (String, &'a Param)>,
) -> Option<Element> {
    let params = Element::new("ssv:Parameters")
        .children(parameters.into_iter().map(|(n, v)| parameter(&n, v)));
    params.has_children().then(|| {
        Element::new("ssv:ParameterSet")
            .attr("version", "1.0")
            .attr("name", name)
            .child(params)
    })
}

/// The name of every parameter set of a scenario: the scenario's id. Each component's `.ssv`
/// carries its own values under this one name, so that a master that applies one named set
/// (ecos: the set chosen at init) gets every component's values, and a master that applies
/// every binding (libcosim, the harness) is unaffected.
pub fn parameter_set_name(scenario: &Scenario) -> &str {
    &scenario.id
}

/// The `.ssv` document of a component's parameter values (a set named `set_name`, see
/// [`parameter_set_name`]), or `None` when it has none.
pub fn parameter_set(set_name: &str, component: &Component) -> Option<String> {
    let set = parameter_set_element(
        set_name,
        component.parameters.iter().map(|(n, v)| (n.clone(), v)),
    )?;
    Some(
        set.attr("xmlns:ssv", NS_SSV)
            .attr("xmlns:ssc", NS_SSC)
            .to_document(),
    )
}

/// The `.ssv` with every parameter of the scenario named `component.variable`.
pub fn system_parameter_set(scenario: &Scenario) -> Option<String> {
    let set = parameter_set_element(
        &scenario.id,
        scenario.components.iter().flat_map(|c| {
            c.parameters
                .iter()
                .map(move |(n, v)| (format!("{}.{n}", c.name), v))
        }),
    )?;
    Some(
        set.attr("xmlns:ssv", NS_SSV)
            .attr("xmlns:ssc", NS_SSC)
            .to_document(),
    )
}

/// The `<ssd:ParameterBindings>` of a component: the one place that decides how parameter
/// values reach the importer ([`BINDING`]).
fn parameter_bindings(set_name: &str, component: &Component, binding: Binding) -> Option<Element> {
    if component.parameters.is_empty() {
        return None;
    }
    let bound = match binding {
        Binding::SourceFile => {
            Element::new("ssd:ParameterBinding").attr("source", ssv_path(&component.name))
        }
        Binding::Inline => Element::new("ssd:ParameterBinding").child(
            Element::new("ssd:ParameterValues").child(parameter_set_element(
                set_name,
                component.parameters.iter().map(|(n, v)| (n.clone(), v)),
            )?),
        ),
    };
    Some(Element::new("ssd:ParameterBindings").child(bound))
}

/// The `SystemStructure.ssd` of a scenario (validated first).
pub fn system_structure(scenario: &Scenario, models: &[Entry], binding: Binding) -> Result<String> {
    scenario.validate(models)?;
    let mut elements = Element::new("ssd:Elements");
    for c in &scenario.components {
        let model = crate::registry::find(models, &c.model)
            .ok_or_else(|| Error(format!("model {:?} is not registered", c.model)))?;
        // Every connected variable of this component, in value-reference order.
        let connected = |name: &str| {
            scenario.connections.iter().any(|k| {
                k.from.split_once('.') == Some((c.name.as_str(), name))
                    || k.to.split_once('.') == Some((c.name.as_str(), name))
            })
        };
        let connectors: Vec<Element> = model
            .decls
            .iter()
            .filter(|d| connected(d.name))
            .map(|d| {
                let kind = if d.causality == Causality::Output {
                    "output"
                } else {
                    "input"
                };
                Element::new("ssd:Connector")
                    .attr("name", d.name)
                    .attr("kind", kind)
                    .child(type_element(Prefix::Ssc, d.kind))
            })
            .collect();
        let mut component = Element::new("ssd:Component")
            .attr("name", c.name.as_str())
            .attr("type", "application/x-fmu-sharedlibrary")
            .attr("source", fmu_path(&c.model));
        if !connectors.is_empty() {
            component = component.child(Element::new("ssd:Connectors").children(connectors));
        }
        if let Some(b) = parameter_bindings(parameter_set_name(scenario), c, binding) {
            component = component.child(b);
        }
        elements = elements.child(component);
    }
    let mut system = Element::new("ssd:System")
        .attr("name", scenario.id.as_str())
        .child(elements);
    if !scenario.connections.is_empty() {
        system = system.child(Element::new("ssd:Connections").children(
            scenario.connections.iter().map(|k| {
                // Validated: both are "component.variable".
                let (se, sc) = k.from.split_once('.').unwrap_or((&k.from, ""));
                let (ee, ec) = k.to.split_once('.').unwrap_or((&k.to, ""));
                Element::new("ssd:Connection")
                    .attr("startElement", se)
                    .attr("startConnector", sc)
                    .attr("endElement", ee)
                    .attr("endConnector", ec)
            }),
        ));
    }
    // The fixed step, once for each master that needs it spelt its own way: libcosim reads
    // the OSP annotation, OMSimulator's command line its FixedStepMaster (without it the
    // import fails).
    let osp = Element::new("ssc:Annotation")
        .attr("type", "com.opensimulationplatform")
        .child(Element::new("osp:Algorithm").child(
            Element::new("osp:FixedStepAlgorithm").real_attr("baseStepSize", scenario.step),
        ));
    let oms = Element::new("ssc:Annotation")
        .attr("type", "org.openmodelica")
        .child(
            Element::new("oms:Annotations").child(
                Element::new("oms:SimulationInformation").child(
                    Element::new("oms:FixedStepMaster")
                        .attr("description", "oms-ma")
                        .real_attr("stepSize", scenario.step),
                ),
            ),
        );
    let experiment = Element::new("ssd:DefaultExperiment")
        .real_attr("startTime", scenario.start_time)
        .real_attr("stopTime", scenario.stop_time)
        .child(Element::new("ssd:Annotations").child(osp).child(oms));
    let root = Element::new("ssd:SystemStructureDescription")
        .attr("xmlns:ssd", NS_SSD)
        .attr("xmlns:ssc", NS_SSC)
        .attr("xmlns:ssv", NS_SSV)
        .attr("xmlns:osp", NS_OSP)
        .attr("xmlns:oms", NS_OMS)
        .attr("version", "1.0")
        .attr("name", scenario.id.as_str())
        .attr(
            "generationTool",
            concat!("fmu-pack ", env!("CARGO_PKG_VERSION")),
        )
        .child(system)
        .child(experiment);
    Ok(root.to_document())
}

/// The `.ssp` archive bytes; the FMUs are read from `fmu_dir/<identifier>.fmu`.
pub fn ssp_bytes(scenario: &Scenario, models: &[Entry], fmu_dir: &Path) -> Result<Vec<u8>> {
    let ssd = system_structure(scenario, models, BINDING)?;
    let mut zip = ZipOut::new();
    zip.file(SSD_FILE, ssd.as_bytes(), false)?;
    let mut identifiers: Vec<&str> = scenario
        .components
        .iter()
        .map(|c| c.model.as_str())
        .collect();
    identifiers.sort_unstable();
    identifiers.dedup();
    for id in identifiers {
        let path = fmu_dir.join(format!("{id}.fmu"));
        if !path.is_file() {
            return Err(Error(format!(
                "scenario {}: {} is missing; run `fmu-pack build` (or scripts/build-fmus) first",
                scenario.id,
                path.display()
            )));
        }
        let bytes = std::fs::read(&path).at(&path)?;
        zip.file(&fmu_path(id), &bytes, false)?;
    }
    if BINDING == Binding::SourceFile {
        for c in &scenario.components {
            if let Some(ssv) = parameter_set(parameter_set_name(scenario), c) {
                zip.file(&ssv_path(&c.name), ssv.as_bytes(), false)?;
            }
        }
    }
    if let Some(all) = system_parameter_set(scenario) {
        zip.file(SYSTEM_PARAMETER_SET, all.as_bytes(), false)?;
    }
    zip.finish()
}

/// Writes `dist/<id>.ssp` and `dist/<id>.json`; the FMUs are read from `dist`.
pub fn write_scenario(scenario: &Scenario, models: &[Entry], dist: &Path) -> Result<()> {
    let sidecar = scenario.sidecar(models)?;
    let bytes = ssp_bytes(scenario, models, dist)?;
    write_atomic(&dist.join(scenario.ssp_file()), &bytes)?;
    let mut json = serde_json::to_string_pretty(&sidecar)
        .map_err(|e| Error(format!("scenario {}: {e}", scenario.id)))?;
    json.push('\n');
    write_atomic(&dist.join(format!("{}.json", scenario.id)), json.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{integer, real, Limit, Metric};
    use crate::testmodels;
    use quick_xml::events::Event;
    use quick_xml::Reader;
    use std::collections::BTreeMap;

    fn toy() -> Scenario {
        Scenario::new("toy_loop", "000")
            .component("ref", "toy_ref", [("amplitude", real(0.06))])
            .component("ctrl", "toy_ctrl", [])
            .component(
                "plant",
                "toy_plant",
                [("m", real(20.0)), ("segments", integer(3))],
            )
            .plant("plant")
            .controller("ctrl")
            .connect("ref.r", "ctrl.x_d")
            .connect("plant.y", "ctrl.y")
            .connect("ctrl.u", "plant.u")
            .time(0.0, 1.0, 1e-3)
            .coupling_order(&["ctrl", "plant", "ref"])
            .axis("y", "ref.r", "plant.y", "m")
            .band(Metric::MaxAbsError, "y", Limit::Max(0.1), "sanity")
    }

    /// Every element as (path of names, attributes).
    fn elements(xml: &str) -> Vec<(String, BTreeMap<String, String>)> {
        let mut reader = Reader::from_str(xml);
        let mut path: Vec<String> = Vec::new();
        let mut out = Vec::new();
        loop {
            let event = reader.read_event().expect("well-formed XML");
            let (start, empty) = match &event {
                Event::Start(e) => (Some(e.clone()), false),
                Event::Empty(e) => (Some(e.clone()), true),
                Event::End(_) => {
                    path.pop();
                    (None, false)
                }
                Event::Eof => break,
                _ => (None, false),
            };
            if let Some(e) = start {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                path.push(name);
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (
                            String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                            a.unescape_value().unwrap().into_owned(),
                        )
                    })
                    .collect();
                out.push((path.join("/"), attrs));
                if empty {
                    path.pop();
                }
            }
        }
        assert!(path.is_empty());
        out
    }

    #[test]
    fn ssd_parses_and_every_connection_has_both_ends() {
        let models = testmodels::models();
        let ssd = system_structure(&toy(), &models, Binding::SourceFile).unwrap();
        let els = elements(&ssd);
        let root = &els[0];
        assert_eq!(root.0, "ssd:SystemStructureDescription");
        assert_eq!(root.1["version"], "1.0");
        assert_eq!(root.1["name"], "toy_loop");
        assert_eq!(root.1["xmlns:ssd"], NS_SSD);
        let sys = "ssd:SystemStructureDescription/ssd:System";
        let comps: Vec<_> = els
            .iter()
            .filter(|(p, _)| *p == format!("{sys}/ssd:Elements/ssd:Component"))
            .collect();
        assert_eq!(comps.len(), 3);
        assert_eq!(comps[2].1["source"], "resources/toy_plant.fmu");
        assert_eq!(comps[2].1["type"], "application/x-fmu-sharedlibrary");
        let conns: Vec<_> = els
            .iter()
            .filter(|(p, _)| *p == format!("{sys}/ssd:Connections/ssd:Connection"))
            .collect();
        assert_eq!(conns.len(), 3);
        for (_, a) in &conns {
            for key in [
                "startElement",
                "startConnector",
                "endElement",
                "endConnector",
            ] {
                assert!(!a[key].is_empty(), "{key} missing in {a:?}");
            }
        }
        assert_eq!(conns[2].1["startElement"], "ctrl");
        assert_eq!(conns[2].1["endConnector"], "u");
        // Connectors: every connected variable, typed.
        let connectors: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.ends_with("ssd:Connectors/ssd:Connector"))
            .map(|(_, a)| (a["name"].as_str(), a["kind"].as_str()))
            .collect();
        assert_eq!(
            connectors,
            [
                ("r", "output"),
                ("x_d", "input"),
                ("y", "input"),
                ("u", "output"),
                ("u", "input"),
                ("y", "output")
            ]
        );
        assert_eq!(
            els.iter()
                .filter(|(p, _)| p.ends_with("ssd:Connector/ssc:Real"))
                .count(),
            6
        );
        // Bindings only for components with parameters; DefaultExperiment after System.
        let bindings: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.ends_with("ssd:ParameterBindings/ssd:ParameterBinding"))
            .map(|(_, a)| a["source"].as_str())
            .collect();
        assert_eq!(bindings, ["resources/ref.ssv", "resources/plant.ssv"]);
        let top: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.matches('/').count() == 1)
            .map(|(p, _)| p.as_str())
            .collect();
        assert_eq!(
            top,
            [
                "ssd:SystemStructureDescription/ssd:System",
                "ssd:SystemStructureDescription/ssd:DefaultExperiment"
            ]
        );
        let step = els
            .iter()
            .find(|(p, _)| p.ends_with("osp:FixedStepAlgorithm"))
            .unwrap();
        assert_eq!(step.1["baseStepSize"], "0.001");
        // OMSimulator's fixed-step master, next to the OSP annotation, with the same step.
        let exp = "ssd:SystemStructureDescription/ssd:DefaultExperiment/ssd:Annotations";
        let types: Vec<_> = els
            .iter()
            .filter(|(p, _)| *p == format!("{exp}/ssc:Annotation"))
            .map(|(_, a)| a["type"].as_str())
            .collect();
        assert_eq!(types, ["com.opensimulationplatform", "org.openmodelica"]);
        let oms = format!(
            "{exp}/ssc:Annotation/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster"
        );
        let master: Vec<_> = els.iter().filter(|(p, _)| *p == oms).collect();
        assert_eq!(master.len(), 1);
        assert_eq!(master[0].1["stepSize"], "0.001");
        assert_eq!(master[0].1["description"], "oms-ma");
        assert_eq!(root.1["xmlns:oms"], NS_OMS);
        // Another step is written as that step.
        let fine = toy().time(0.0, 1.0, 5e-4);
        let els = elements(&system_structure(&fine, &models, Binding::SourceFile).unwrap());
        let steps: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.ends_with("FixedStepMaster") || p.ends_with("FixedStepAlgorithm"))
            .map(|(_, a)| a.get("stepSize").or(a.get("baseStepSize")).unwrap().clone())
            .collect();
        assert_eq!(steps, ["0.0005", "0.0005"]);
    }

    #[test]
    fn inline_bindings_carry_the_values() {
        let models = testmodels::models();
        let ssd = system_structure(&toy(), &models, Binding::Inline).unwrap();
        let els = elements(&ssd);
        let values: Vec<_> = els
            .iter()
            .filter(|(p, _)| {
                p.ends_with(
                    "ssd:ParameterValues/ssv:ParameterSet/ssv:Parameters/ssv:Parameter/ssv:Real",
                )
            })
            .map(|(_, a)| a["value"].as_str())
            .collect();
        assert_eq!(values, ["0.06", "20.0"]);
        let names: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.ends_with("ssd:ParameterValues/ssv:ParameterSet"))
            .map(|(_, a)| a["name"].as_str())
            .collect();
        assert_eq!(names, ["toy_loop", "toy_loop"]);
        assert!(els
            .iter()
            .any(|(p, _)| p.ends_with("ssv:Parameter/ssv:Integer")));
    }

    #[test]
    fn parameter_sets() {
        let s = toy();
        let ssv = parameter_set(parameter_set_name(&s), &s.components[2]).unwrap();
        let els = elements(&ssv);
        assert_eq!(els[0].0, "ssv:ParameterSet");
        // Named after the scenario, not the component (one name for every component's set).
        assert_eq!(els[0].1["name"], "toy_loop");
        assert_eq!(els[0].1["version"], "1.0");
        let params: Vec<_> = els
            .iter()
            .filter(|(p, _)| p.ends_with("ssv:Parameter"))
            .map(|(_, a)| a["name"].as_str())
            .collect();
        assert_eq!(params, ["m", "segments"]);
        assert!(parameter_set(parameter_set_name(&s), &s.components[1]).is_none());
        let all = system_parameter_set(&s).unwrap();
        let names: Vec<_> = elements(&all)
            .into_iter()
            .filter(|(p, _)| p.ends_with("ssv:Parameter"))
            .map(|(_, a)| a["name"].clone())
            .collect();
        assert_eq!(names, ["ref.amplitude", "plant.m", "plant.segments"]);
    }

    #[test]
    fn invalid_scenarios_are_not_written() {
        let models = testmodels::models();
        let s = toy().connect("plant.u", "ctrl.y");
        assert!(system_structure(&s, &models, BINDING).is_err());
    }

    #[test]
    fn ssp_archive_has_the_expected_entries() {
        let dir = std::env::temp_dir().join(format!("fmu-pack-ssp-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let models = testmodels::models();
        // Missing FMUs are a clear error.
        let err = ssp_bytes(&toy(), &models, &dir).unwrap_err();
        assert!(err.0.contains("toy_ctrl.fmu is missing"), "{err}");
        for id in ["toy_ctrl", "toy_plant", "toy_ref"] {
            std::fs::write(dir.join(format!("{id}.fmu")), id.as_bytes()).unwrap();
        }
        write_scenario(&toy(), &models, &dir).unwrap();
        let file = std::fs::File::open(dir.join("toy_loop.ssp")).unwrap();
        let mut zip = zip::ZipArchive::new(file).unwrap();
        let mut names: Vec<String> = zip.file_names().map(str::to_owned).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/all-parameters.ssv",
                "resources/plant.ssv",
                "resources/ref.ssv",
                "resources/toy_ctrl.fmu",
                "resources/toy_plant.fmu",
                "resources/toy_ref.fmu",
            ]
        );
        let mut fmu = String::new();
        std::io::Read::read_to_string(
            &mut zip.by_name("resources/toy_plant.fmu").unwrap(),
            &mut fmu,
        )
        .unwrap();
        assert_eq!(fmu, "toy_plant");
        // One set name in every .ssv of the archive: a master applying one named set gets all.
        for ssv in [
            "resources/plant.ssv",
            "resources/ref.ssv",
            "resources/all-parameters.ssv",
        ] {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut zip.by_name(ssv).unwrap(), &mut text).unwrap();
            assert_eq!(elements(&text)[0].1["name"], "toy_loop", "{ssv}");
        }
        let json: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("toy_loop.json")).unwrap()).unwrap();
        assert_eq!(json["ssp"], "toy_loop.ssp");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
