//! The FMI 3.0 `modelDescription.xml`, from the same declaration as the FMI 2.0 one.
//!
//! What is the same as in FMI 2.0 ([`crate::describe::model_description_with`]): every declared variable
//! with its FMI 2.0 value reference, name, description, causality, variability, `initial`,
//! start, unit, range and nominal; the units with their base-unit exponents and display units;
//! the log categories; the default experiment; and the `ModelStructure` with the same
//! dependencies (outputs: direct feedthrough; initial unknowns: the parameters and the inputs
//! the model's initialisation reads). The `instantiationToken` is the FMI 2.0 GUID (the same
//! hash of the declaration).
//!
//! What FMI 3.0 changes, and how it is written:
//! - the type elements are `Float64`, `Int32`, `Boolean`, `String` (a String start is a
//!   `<Start value=".."/>` child), with the attributes on the element itself;
//! - an independent variable is required: `time`, `Float64`, causality `independent`, value
//!   reference one past the last declaration
//!   ([`crate::instance::fmi3::time_value_reference`]);
//! - `ModelStructure` lists `<Output>` and `<InitialUnknown>` by value reference, and their
//!   `dependencies` are value references (FMI 2.0: 1-based indices into `ModelVariables`);
//! - the capability flags are those of FMI 3.0 Co-Simulation: no event mode, no intermediate
//!   update, no early return, no directional or adjoint derivatives, FMU state get/set and
//!   serialisation, variable communication step size.
//!
//! Every variable stays a scalar with its FMI 2.0 name (arrays are not used; see
//! `docs/fmi3.md`).

use super::*;
use crate::instance::fmi3::{fmi3_type_name, time_value_reference};

/// The complete FMI 3.0 `modelDescription.xml` of a model whose resource files are in
/// `resources` (see [`crate::describe::model_description_with`]).
pub fn model_description_with<M: Model>(resources: Option<&std::path::Path>) -> String {
    let decls = <M::Var as VariableSet>::DECLS;
    description_with(&M::INFO, decls, &initial_input_dependencies::<M>(resources))
}

/// The FMI 3.0 description of a model that needs no resource files to initialise.
pub fn model_description<M: Model>() -> String {
    model_description_with::<M>(None)
}

fn variable(vr: usize, d: &Var) -> El {
    let el = variable_attrs(El::new(fmi3_type_name(d.kind)), vr, d);
    let start = d.start.as_ref().map(start_text);
    match (d.kind, start) {
        (Kind::String, Some(s)) => el.child(El::new("Start").attr("value", s)),
        (Kind::String, None) => el,
        (_, start) => type_attrs(el, d, start),
    }
}

fn vr_list(one_based: &[usize]) -> String {
    one_based
        .iter()
        .map(|i| (i - 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The FMI 3.0 description with the given initial input dependencies (per value reference).
pub(crate) fn description_with(
    info: &crate::ModelInfo,
    decls: &[Var],
    init_inputs: &[Vec<usize>],
) -> String {
    let de = &info.default_experiment;
    let co_simulation = El::new("CoSimulation")
        .attr("modelIdentifier", info.identifier)
        .attr("needsExecutionTool", "false")
        .attr("canBeInstantiatedOnlyOncePerProcess", "false")
        .attr("canGetAndSetFMUState", "true")
        .attr("canSerializeFMUState", "true")
        .attr("providesDirectionalDerivatives", "false")
        .attr("providesAdjointDerivatives", "false")
        .attr("providesPerElementDependencies", "false")
        .attr("canHandleVariableCommunicationStepSize", "true")
        .attr("maxOutputDerivativeOrder", "0")
        .attr("providesIntermediateUpdate", "false")
        .attr("mightReturnEarlyFromDoStep", "false")
        .attr("canReturnEarlyAfterIntermediateUpdate", "false")
        .attr("hasEventMode", "false")
        .attr("providesEvaluateDiscreteStates", "false");
    // `time` is in seconds: its unit is defined even where no declaration uses it.
    let mut used = units_used(decls);
    if !used.iter().any(|u| u.name == crate::units::S.name) {
        used.push(&crate::units::S);
    }
    let units = El::container(
        "UnitDefinitions",
        used.into_iter().map(unit_definition).collect(),
    );
    let log_categories = log_categories(|description| description.replace("fmi2", "fmi3"));
    let experiment = default_experiment(de);
    let mut variables = El::new("ModelVariables");
    for (vr, d) in decls.iter().enumerate() {
        variables = variables.child(variable(vr, d));
    }
    variables = variables.child(
        El::new("Float64")
            .attr("name", "time")
            .attr("valueReference", time_value_reference(decls).to_string())
            .attr("description", "Simulation time")
            .attr("causality", "independent")
            .attr("variability", "continuous")
            .attr("unit", "s"),
    );
    let mut structure = El::new("ModelStructure");
    for (vr, d) in decls.iter().enumerate() {
        if d.causality != Causality::Output {
            continue;
        }
        let el = El::new("Output").attr("valueReference", vr.to_string());
        structure = structure.child(output_dependency_attrs(el, d, decls, vr_list));
    }
    for (vr, d) in decls.iter().enumerate() {
        if is_initial_unknown(d) {
            let deps = initial_dependencies(d, decls, &init_inputs[vr]);
            structure = structure.child(
                El::new("InitialUnknown")
                    .attr("valueReference", vr.to_string())
                    .attr("dependencies", vr_list(&deps)),
            );
        }
    }
    let root = root_element(info, decls, "3.0", "instantiationToken");
    let parts = [Some(co_simulation), units, log_categories, Some(experiment)];
    document(&with_children(root, parts, variables, structure))
}
