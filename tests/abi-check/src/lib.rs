//! A minimal model exported with [`fmu_core::export_fmu!`] while `fmu_core::ffi` and
//! `fmu_core::ffi3` use the `fmi-sys` typedefs of the standard's `fmi2Functions.h` and
//! `fmi3Functions.h` (feature `abi-check`).
//!
//! `export_fmu!` writes `const _: fmi2<Name>TYPE = Some(fmi2<Name>);` for each of the 34 FMI 2.0
//! functions and `const _: fmi3<Name>TYPE = Some(fmi3<Name>);` for each of the 75 FMI 3.0 ones,
//! so this crate compiling proves that every exported signature is the header's. The
//! model itself is a gain: `y = k u`.

use fmu_core::{variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var};
use serde::{Deserialize, Serialize};

variables! {
    /// Variables of the ABI-check gain.
    pub enum V {
        /// Input u.
        u = Var::real(0.0).input(),
        /// Gain k.
        k = Var::real(2.0).tunable().range(-10.0, 10.0),
        /// Output y = k u.
        y = Var::REAL.output(),
    }
}

/// `y = k u`, no state beyond the values.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Gain;

impl Model for Gain {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "abi_check",
        name: "ABI check gain",
        description: "y = k u, exported against the fmi-sys header typedefs",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 0.0,
        },
        state_version: 1,
        documentation: "",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Gain)
    }

    fn initialize(&mut self, values: &mut Values<V>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        values.set_real(V::y, values.real(V::k) * values.real(V::u));
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        _t: f64,
        _h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        values.set_real(V::y, values.real(V::k) * values.real(V::u));
        Ok(())
    }
}

fmu_core::export_fmu!(Gain);
