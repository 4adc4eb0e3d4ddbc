//! `dist/servo002.fmu` loaded by the `fmi` crate (rust-fmi 0.8, import side) as a Rust master:
//! its model description read back, and a co-simulation run compared with the same run made
//! straight on the Rust model through `fmu_core::Model`.
//!
//! The FMU comes from `scripts/build-fmus`. Without it the tests print `SKIPPED: ...` and pass,
//! unless the environment variable `CI` (or `FMU_REQUIRE_DIST`, set by `scripts/test`) is set:
//! then they fail.
//!
//! Everything goes through the `fmi` crate's safe API (`fmi::import::from_path`,
//! `Fmi2Import::instantiate_cs`, the `Common` and `CoSimulation` traits); no part needed a
//! `libloading` fallback, so this file has no `unsafe`.

#![forbid(unsafe_code)]

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Initial, ScalarVariableElement, Variability};
use fmi::traits::{FmiImport, FmiInstance};
use fmi_host::{compare_real, dist_fmu, require_artifact, DirectRun};
use fmu_core::{describe, vars, Model, Start, VariableSet};
use fmu_plant::servo002::{Servo002, V};
use std::path::{Path, PathBuf};

const IDENTIFIER: &str = "servo002";
/// Communication step (s), number of steps and the valve command (V) of the compared run.
const H: f64 = 1e-3;
const STEPS: usize = 200;
const U: f64 = 1.0;
/// Largest difference accepted between the FMU and the direct run, relative to
/// max(|value|, 1). Both run the same code, so the run is expected to be bit for bit.
const TOLERANCE: f64 = 1e-12;
/// The outputs read after every step.
const OUTPUTS: [V; 5] = [V::y, V::y_dot, V::p_load, V::q_load, V::force];

fn fmu_path() -> Option<PathBuf> {
    require_artifact(&dist_fmu(IDENTIFIER), "bash scripts/build-fmus")
}

fn import(path: &Path) -> Fmi2Import {
    fmi::import::from_path(path).unwrap_or_else(|e| {
        panic!(
            "the fmi crate could not import {}: {e} (a model description it cannot parse, or \
             a bad archive)",
            path.display()
        )
    })
}

fn vr(v: V) -> u32 {
    u32::try_from(v.index()).expect("value references fit in u32")
}

/// Instantiate (co-simulation), setup experiment at t = 0 with no stop time, enter and exit
/// initialisation mode, all through the `fmi` crate.
fn initialised_instance(import: &Fmi2Import) -> InstanceCS {
    let mut inst = import
        .instantiate_cs("servo002_host", false, true)
        .expect("fmi2Instantiate returned NULL (GUID, resource location or callbacks refused)");
    assert_eq!(FmiInstance::get_version(&inst), "2.0");
    assert_eq!(Common::get_types_platform(&inst), "default");
    // `FmiInstance` and `Common` both have `enter_initialization_mode` (the former also runs
    // `fmi2SetupExperiment`), so the calls name their trait.
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("fmi2SetupExperiment");
    Common::enter_initialization_mode(&mut inst).expect("fmi2EnterInitializationMode");
    Common::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");
    inst
}

/// u = 1 V, 200 steps of 1 ms through `fmi2DoStep`, every output after every step equal to the
/// same run made directly on `Servo002` (bit for bit, or within 1e-12 relative).
#[test]
fn co_simulation_through_the_fmi_crate_matches_the_rust_model() {
    let Some(path) = fmu_path() else { return };
    let import = import(&path);
    let mut inst = initialised_instance(&import);

    // The same sequence on the model: start values, instantiate, initialise (u still at its
    // start value 0, as in the FMU at fmi2ExitInitializationMode), then u = 1 V.
    let mut direct = DirectRun::<Servo002>::new(|_| {}).expect("direct instantiate/initialize");
    direct.values.set_real(V::u, U);
    Common::set_real(&mut inst, &[vr(V::u)], &[U]).expect("fmi2SetReal(u)");

    let vrs = OUTPUTS.map(vr);
    let mut got = [0.0; OUTPUTS.len()];
    let mut t = 0.0;
    let mut bitwise = true;
    let mut worst = 0.0f64;
    for k in 1..=STEPS {
        inst.do_step(t, H, true)
            .unwrap_or_else(|e| panic!("fmi2DoStep({t}, {H}) at step {k}: {e:?}"));
        direct
            .step(H)
            .unwrap_or_else(|e| panic!("Servo002::step at step {k}: {e:?}"));
        // The communication point advances exactly as the layer's internal time does.
        t += H;
        assert_eq!(t.to_bits(), direct.t.to_bits());

        Common::get_real(&mut inst, &vrs, &mut got).expect("fmi2GetReal(outputs)");
        for (v, &fmu_value) in OUTPUTS.iter().zip(&got) {
            let want = direct.values.real(*v);
            let what = format!("{v:?} after step {k} (t = {t} s)");
            match compare_real(&what, fmu_value, want, TOLERANCE) {
                Ok(identical) => bitwise &= identical,
                Err(e) => panic!("FMU and direct run differ: {e}"),
            }
            worst = worst.max((fmu_value - want).abs() / want.abs().max(1.0));
        }
    }

    let [y, y_dot, p_load, ..] = got;
    println!(
        "servo002 via fmi {}: after {STEPS} x {H} s at u = {U} V: y = {y:e} m, y_dot = {y_dot:e} \
         m/s, p_load = {p_load:e} Pa; bit for bit with the direct run: {bitwise} (largest \
         relative difference {worst:e})",
        fmi_crate_version()
    );
    // The run did something: u = 1 V drives the load in +y towards its steady velocity.
    assert!(
        y > 0.0 && y_dot > 0.0 && p_load > 0.0,
        "y = {y}, y_dot = {y_dot}"
    );

    Common::terminate(&mut inst).expect("fmi2Terminate");
    // Dropping the instance calls fmi2FreeInstance; dropping the import removes the unpacked FMU.
}

/// The model description as the `fmi` crate parses it: GUID, identifier, default experiment,
/// and every variable with its value reference, causality, variability, initial, type and
/// start value, as declared in `fmu_plant::servo002::V`.
#[test]
fn model_description_through_the_fmi_crate() {
    let Some(path) = fmu_path() else { return };
    let import = import(&path);

    // The packed XML is exactly what the declaration writes today; otherwise dist/ is stale
    // and every other check here would report a confusing difference.
    let packed = std::fs::read_to_string(import.archive_path().join("modelDescription.xml"))
        .expect("modelDescription.xml in the unpacked FMU");
    assert!(
        packed == describe::model_description::<Servo002>(),
        "{} is stale: its modelDescription.xml is not the one fmu_plant::servo002 writes now; \
         rebuild it with `bash scripts/build-fmus`",
        path.display()
    );

    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, describe::model_guid::<Servo002>());
    assert_eq!(
        md.guid,
        vars::guid(Servo002::INFO.identifier, <V as VariableSet>::DECLS)
    );
    assert_eq!(md.model_name, Servo002::INFO.name);
    assert!(
        md.model_exchange.is_none(),
        "servo002 is co-simulation only"
    );
    let cs = md.co_simulation.as_ref().expect("<CoSimulation> element");
    assert_eq!(cs.model_identifier, IDENTIFIER);
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    // The binary the fmi crate loads is where it looks for it.
    let lib = import
        .shared_lib_path(IDENTIFIER)
        .expect("platform supported");
    assert!(
        import.archive_path().join(&lib).is_file(),
        "{} missing from the FMU",
        lib.display()
    );

    let de = md.default_experiment.as_ref().expect("<DefaultExperiment>");
    let want = Servo002::INFO.default_experiment;
    assert_eq!(de.start_time, Some(want.start_time));
    assert_eq!(de.stop_time, Some(want.stop_time));
    assert_eq!(de.tolerance, Some(want.tolerance));
    assert_eq!(de.step_size, Some(want.step_size));

    let decls = <V as VariableSet>::DECLS;
    assert_eq!(md.num_variables(), decls.len(), "number of ScalarVariables");
    for (i, (sv, d)) in md.get_model_variables().zip(decls).enumerate() {
        let at = format!("ScalarVariable {} ('{}')", i + 1, d.name);
        assert_eq!(sv.name, d.name, "{at}: name");
        assert_eq!(sv.value_reference as usize, i, "{at}: valueReference");
        assert_eq!(
            sv.description.as_deref(),
            Some(d.description_text().as_str()),
            "{at}: description"
        );
        assert_eq!(sv.causality.to_string(), describe::causality_str(d), "{at}");
        assert_eq!(
            sv.variability.unwrap_or_default().to_string(),
            describe::variability_str(d),
            "{at}: variability"
        );
        let initial = sv.initial.as_ref().map(|x| match x {
            Initial::Exact => fmu_core::Initial::Exact,
            Initial::Approx => fmu_core::Initial::Approx,
            Initial::Calculated => fmu_core::Initial::Calculated,
        });
        assert_eq!(initial, d.initial, "{at}: initial");
        match (&sv.elem, d.kind, d.start) {
            (ScalarVariableElement::Real(r), fmu_core::Kind::Real, Some(Start::Real(x))) => {
                assert_eq!(r.start.map(f64::to_bits), Some(x.to_bits()), "{at}: start");
            }
            (ScalarVariableElement::Real(r), fmu_core::Kind::Real, None) => {
                assert_eq!(r.start, None, "{at}: a calculated variable has no start");
            }
            (
                ScalarVariableElement::Boolean(b),
                fmu_core::Kind::Boolean,
                Some(Start::Boolean(x)),
            ) => {
                assert_eq!(b.start, Some(x), "{at}: start");
            }
            (elem, kind, start) => {
                panic!("{at}: element {elem:?}, declared {kind:?} with start {start:?}")
            }
        }
    }

    // The interface the brief and the other tests rely on: inputs u, f_ext; outputs
    // y, y_dot, p_load, q_load, force (by name, with the value references of `V`).
    let with = |c: Causality| -> Vec<(String, u32)> {
        md.get_model_variables()
            .filter(|sv| sv.causality == c)
            .map(|sv| (sv.name.clone(), sv.value_reference))
            .collect()
    };
    let named = |vs: &[V]| -> Vec<(String, u32)> {
        vs.iter().map(|v| (format!("{v:?}"), vr(*v))).collect()
    };
    assert_eq!(with(Causality::Input), named(&[V::u, V::f_ext]));
    assert_eq!(with(Causality::Output), named(&OUTPUTS));
    for sv in md.get_model_variables() {
        if matches!(sv.causality, Causality::Input | Causality::Output) {
            assert_eq!(
                sv.variability,
                Some(Variability::Continuous),
                "{}: variability",
                sv.name
            );
        }
    }

    // <ModelStructure><Outputs>: the 1-based indices of exactly the outputs.
    let outputs: Vec<u32> = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(outputs, OUTPUTS.map(|v| vr(v) + 1).to_vec());

    let categories: Vec<&str> = md
        .log_categories
        .as_ref()
        .expect("<LogCategories>")
        .categories
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert!(categories.contains(&"logEvents"), "{categories:?}");
}

/// The `fmi` crate version this test was built against.
fn fmi_crate_version() -> &'static str {
    fmi::built_info::PKG_VERSION
}
