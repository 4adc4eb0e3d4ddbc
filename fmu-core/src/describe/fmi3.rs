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
    let description = d.description_text();
    let mut el = El::new(fmi3_type_name(d.kind))
        .attr("name", d.name)
        .attr("valueReference", vr.to_string())
        .opt_attr(
            "description",
            (!description.is_empty()).then_some(description),
        )
        .attr("causality", causality_name(d.causality))
        .attr("variability", variability_name(d.variability))
        .opt_attr("initial", d.initial.map(|i| initial_name(i).to_owned()));
    let start = d.start.as_ref().map(start_text);
    match d.kind {
        Kind::Real => {
            el = el
                .opt_attr("unit", d.unit.map(|u| u.name.to_owned()))
                .opt_attr("min", real_attr(d.min))
                .opt_attr("max", real_attr(d.max))
                .opt_attr("nominal", real_attr(d.nominal))
                .opt_attr("start", start);
        }
        Kind::Integer => {
            el = el
                .opt_attr("min", d.min.and_then(xs_int))
                .opt_attr("max", d.max.and_then(xs_int))
                .opt_attr("start", start);
        }
        Kind::Boolean => el = el.opt_attr("start", start),
        Kind::String => {
            if let Some(s) = start {
                el = el.child(El::new("Start").attr("value", s));
            }
        }
    }
    el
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
    let log_categories = El::container(
        "LogCategories",
        LOG_CATEGORIES
            .iter()
            .map(|(name, description)| {
                El::new("Category")
                    .attr("name", *name)
                    .attr("description", description.replace("fmi2", "fmi3"))
            })
            .collect(),
    );
    let mut experiment = El::new("DefaultExperiment")
        .attr("startTime", xs_double(de.start_time))
        .attr("stopTime", xs_double(de.stop_time));
    if de.tolerance > 0.0 {
        experiment = experiment.attr("tolerance", xs_double(de.tolerance));
    }
    experiment = experiment.attr("stepSize", xs_double(de.step_size));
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
        let deps = output_dependencies(d, decls);
        let indices: Vec<usize> = deps.iter().map(|(i, _)| *i).collect();
        let mut el = El::new("Output")
            .attr("valueReference", vr.to_string())
            .attr("dependencies", vr_list(&indices));
        if !deps.is_empty() {
            el = el.attr(
                "dependenciesKind",
                deps.iter()
                    .map(|(_, k)| k.xml())
                    .collect::<Vec<_>>()
                    .join(" "),
            );
        }
        structure = structure.child(el);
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
    let description = info
        .description
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    let root = El::new("fmiModelDescription")
        .attr("fmiVersion", "3.0")
        .attr("modelName", info.name)
        .attr("instantiationToken", vars::guid(info.identifier, decls))
        .opt_attr(
            "description",
            (!description.is_empty()).then_some(description),
        )
        .attr("generationTool", GENERATION_TOOL)
        .attr("variableNamingConvention", "structured")
        .child(co_simulation)
        .opt_child(units)
        .opt_child(log_categories)
        .child(experiment)
        .child(variables)
        .child(structure);
    document(&root)
}
