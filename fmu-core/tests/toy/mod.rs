//! A toy model for the export-layer tests: a first-order lag `tau y' = k u - y`, integrated
//! exactly (for inputs held over the step) in `substeps` sub-steps.
//!
//! It has a variable of every FMI type and causality the layer treats differently, a state that
//! makes FMU-state round trips meaningful (the lag output, a step counter, the hold flag and the
//! elapsed time all influence the future outputs), and triggers for every failure path:
//!
//! | trigger | where | effect |
//! |---|---|---|
//! | `u = 13` | `step` | `StepError::Discard` (nothing committed) |
//! | `u = 99` | `step` | `StepError::Error` |
//! | `u = 77` | `step` | writes a NaN output and returns `Ok` (the layer must catch it) |
//! | `u = 666` | `step` | panics |
//! | `label = "fail-init"` | `initialize` | `Err` |
//! | `label = "panic-init"` | `initialize` | panics |
//! | `label = "nan-init"` | `initialize` | `y` = NaN |
//! | file `fail` in the resources | `instantiate` | `Err` |
//! | file `panic` in the resources | `instantiate` | panics |
//! | `abs(y0) > 10 tau` | `validate` | cross-variable check fails (for the rollback tests) |
//! | `abs(k y0) > 150` | `validate` | cross-check on a tunable (refused at once after initialisation) |
//!
//! The resources folder is visible through `resources_found` (it exists) and `resource_text`
//! (the contents of `resources/toy.txt`, read at instantiation).

use fmu_core::ffi::{fmi2ComponentEnvironment, fmi2Status, fmi2String};
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use serde::{Deserialize, Serialize};

/// The fixed part of the FMI 2.0 logger, which the tests' loggers implement; it may stand in
/// for the variadic `fmi2CallbackLogger` (see the module documentation of layer.rs).
pub type FixedLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// `fmi2CallbackLogger` without the `Option`.
pub type VariadicLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

pub const DISCARD_U: f64 = 13.0;
pub const ERROR_U: f64 = 99.0;
pub const NAN_U: f64 = 77.0;
pub const PANIC_U: f64 = 666.0;

variables! {
    /// Variables of the toy lag.
    pub enum V {
        /// Input u.
        u = Var::real(0.0).input().unit(&units::ONE).range(-1000.0, 1000.0),
        /// Gain k (tunable).
        k = Var::real(2.0).tunable().unit(&units::ONE).range(-10.0, 10.0),
        /// Time constant tau (fixed).
        tau = Var::real(0.5).parameter().unit(&units::S).range(1e-3, 100.0),
        /// Initial output y0 (fixed); |y0| <= 10 tau.
        y0 = Var::real(0.0).parameter().unit(&units::ONE).range(-100.0, 100.0),
        /// Output y.
        y = Var::REAL.output().unit(&units::ONE),
        /// Number of sub-steps per communication step (tunable).
        substeps = Var::integer(4).tunable().range(1.0, 1000.0),
        /// Hold: while true, y is frozen.
        hold = Var::boolean(false).input(),
        /// A label, copied into tag.
        label = Var::string("toy").parameter(),
        /// Communication steps taken.
        steps = Var::INTEGER.output(),
        /// Whether the resources folder exists.
        resources_found = Var::BOOLEAN.output(),
        /// Contents of resources/toy.txt ("" without).
        resource_text = Var::STRING.output(),
        /// "label:steps".
        tag = Var::STRING.output(),
    }
}

/// The toy's internal state: all of it influences later outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Toy {
    pub x: f64,
    pub steps: i32,
    pub held: bool,
    pub elapsed: f64,
    pub resource_text: String,
}

impl Toy {
    fn write_outputs(&self, values: &mut Values<V>, ctx: &Ctx<'_>) {
        values.set_real(V::y, self.x);
        values.set_integer(V::steps, self.steps);
        values.set_boolean(
            V::resources_found,
            ctx.resources.is_some_and(|p| p.is_dir()),
        );
        values.set_string(V::resource_text, &self.resource_text);
        let tag = format!("{}:{}", values.string(V::label), self.steps);
        values.set_string(V::tag, &tag);
    }
}

impl Model for Toy {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "toy",
        name: "Toy first-order lag",
        description: "tau y' = k u - y, for the export-layer tests",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.01,
            tolerance: 0.0,
        },
        state_version: 1,
        documentation: "",
    };

    fn instantiate(_values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        let mut resource_text = String::new();
        if let Some(dir) = ctx.resources {
            if dir.join("panic").exists() {
                panic!("toy: deliberate panic in instantiate");
            }
            if dir.join("fail").exists() {
                return Err("toy: the resources ask instantiate to fail".into());
            }
            resource_text = fmu_core::resource::read_resource("toy.txt", "toy.txt", Some(dir))
                .map(|r| r.text)
                .unwrap_or_default();
        }
        ctx.event(format!(
            "toy: instantiated (resources: {})",
            ctx.resources.is_some()
        ));
        Ok(Toy {
            x: 0.0,
            steps: 0,
            held: false,
            elapsed: 0.0,
            resource_text,
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        match values.string(V::label) {
            "fail-init" => return Err("toy: label 'fail-init' fails initialisation".into()),
            "panic-init" => panic!("toy: deliberate panic in initialize"),
            _ => {}
        }
        Self::validate(values)?;
        self.x = values.real(V::y0);
        self.steps = 0;
        self.held = values.boolean(V::hold);
        self.elapsed = 0.0;
        ctx.event(format!("toy: initialised with y0 = {}", self.x));
        self.write_outputs(values, ctx);
        if values.string(V::label) == "nan-init" {
            values.set_real(V::y, f64::NAN);
        }
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let u = values.real(V::u);
        if u == PANIC_U {
            panic!("toy: deliberate panic in step at t = {t}");
        }
        if u == DISCARD_U {
            return Err(StepError::Discard(format!(
                "toy: input {u} discards the step"
            )));
        }
        if u == ERROR_U {
            return Err(StepError::Error(format!("toy: input {u} fails the step")));
        }
        if u == NAN_U {
            values.set_real(V::y, f64::NAN);
            return Ok(());
        }
        let hold = values.boolean(V::hold);
        if hold != self.held {
            ctx.event(format!(
                "toy: hold {} at t = {t} (100% frozen)",
                if hold { "on" } else { "off" }
            ));
            self.held = hold;
        }
        if !hold {
            let n = values.integer(V::substeps).max(1);
            let target = values.real(V::k) * u;
            let decay = (-(h / f64::from(n)) / values.real(V::tau)).exp();
            for _ in 0..n {
                self.x = target + (self.x - target) * decay;
            }
        }
        self.steps += 1;
        self.elapsed += h;
        self.write_outputs(values, ctx);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let (y0, tau) = (values.real(V::y0), values.real(V::tau));
        if y0.abs() > 10.0 * tau {
            return Err(format!(
                "y0 = {y0} is more than 10 tau = {} from 0",
                10.0 * tau
            ));
        }
        let k = values.real(V::k);
        if (k * y0).abs() > 150.0 {
            return Err(format!("k y0 = {} exceeds 150 in magnitude", k * y0));
        }
        Ok(())
    }
}

variables! {
    /// Variables of the other model (for foreign-state and foreign-instance tests).
    pub enum OV {
        /// Input u.
        u = Var::real(0.0).input(),
        /// Output y.
        y = Var::REAL.output(),
    }
}

/// Another model, serde-identical to [`Toy`] but with other variables and another GUID: it is
/// never exported, only driven through the generic `fmu_core::instance` functions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Other {
    pub x: f64,
    pub steps: i32,
    pub held: bool,
    pub elapsed: f64,
    pub resource_text: String,
}

impl Model for Other {
    type Var = OV;
    const INFO: ModelInfo = ModelInfo {
        identifier: "other",
        name: "Other model",
        ..Toy::INFO
    };

    fn instantiate(_values: &Values<OV>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Other {
            x: 0.0,
            steps: 0,
            held: false,
            elapsed: 0.0,
            resource_text: String::new(),
        })
    }

    fn initialize(&mut self, values: &mut Values<OV>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        values.set_real(OV::y, self.x);
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<OV>,
        _t: f64,
        h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        self.x += h * values.real(OV::u);
        self.steps += 1;
        values.set_real(OV::y, self.x);
        Ok(())
    }
}
