//! Small models for the packer's own tests, independent of the real models' declarations.

use crate::registry::{entry_with_resources, Entry};
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use serde::{Deserialize, Serialize};

const EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 1.0,
    step_size: 1e-3,
    tolerance: 0.0,
};

variables! {
    /// Toy plant.
    #[allow(dead_code)]
    pub enum PlantVar {
        /// Mass.
        m = Var::real(10.0).parameter().unit(&units::KG).range(0.1, 1e4),
        /// Number of segments.
        segments = Var::integer(2).parameter().range(1.0, 10.0),
        /// Command.
        u = Var::real(0.0).input().unit(&units::V),
        /// Position.
        y = Var::REAL.output().unit(&units::M),
        /// Velocity.
        y_dot = Var::REAL.output().unit(&units::M_PER_S),
    }
}

variables! {
    /// Toy controller.
    #[allow(dead_code)]
    pub enum CtrlVar {
        /// Gain.
        kp = Var::real(1.0).tunable().unit(&units::ONE),
        /// Enable.
        enable = Var::boolean(true).parameter(),
        /// Label.
        label = Var::string("pid").parameter(),
        /// Reference.
        x_d = Var::real(0.0).input().unit(&units::M),
        /// Measured position.
        y = Var::real(0.0).input().unit(&units::M),
        /// Command.
        u = Var::REAL.output().unit(&units::V),
        /// Gain, derived.
        k_eff = Var::REAL.calculated_parameter().unit(&units::ONE),
    }
}

variables! {
    /// Toy reference.
    #[allow(dead_code)]
    pub enum RefVar {
        /// Amplitude.
        amplitude = Var::real(1.0).parameter().unit(&units::M),
        /// Reference.
        r = Var::REAL.output().unit(&units::M),
    }
}

macro_rules! toy {
    ($ty:ident, $vars:ty, $id:literal) => {
        #[derive(Clone, Serialize, Deserialize)]
        pub struct $ty;
        impl Model for $ty {
            type Var = $vars;
            const INFO: ModelInfo = ModelInfo {
                identifier: $id,
                name: $id,
                description: "A toy model for the packer's tests",
                seed: "",
                default_experiment: EXPERIMENT,
                state_version: 1,
                documentation: "",
            };
            fn instantiate(_: &Values<$vars>, _: &mut Ctx<'_>) -> Result<Self, String> {
                Ok($ty)
            }
            fn initialize(&mut self, _: &mut Values<$vars>, _: &mut Ctx<'_>) -> Result<(), String> {
                Ok(())
            }
            fn step(
                &mut self,
                _: &mut Values<$vars>,
                _: f64,
                _: f64,
                _: &mut Ctx<'_>,
            ) -> Result<(), StepError> {
                Ok(())
            }
        }
    };
}

toy!(ToyPlant, PlantVar, "toy_plant");
toy!(ToyCtrl, CtrlVar, "toy_ctrl");
toy!(ToyRef, RefVar, "toy_ref");

/// The toy registry.
pub fn models() -> Vec<Entry> {
    vec![
        entry_with_resources::<ToyPlant>("fmu-pack/tests/resources"),
        entry_with_resources::<ToyCtrl>("fmu-pack/tests/resources"),
        entry_with_resources::<ToyRef>("fmu-pack/tests/resources"),
    ]
}
