//! A temperature source: the oil temperature of a rig, constant or with a slow sinusoidal
//! swing, `T(t) = value + amplitude sin(2π t / period)` (K).
//!
//! Why a source of its own: seed 004's plant and controllers take the oil temperature as an
//! input (the rig's tank sensor), and a scenario must hold it at 20, 30 or 40 °C. SSP has no
//! portable way to bind an input to a constant, and the reference generator's outputs are
//! declared in metres (a scenario connects only equal units), so the constant comes from this
//! FMU, whose output is declared in K. The paper's tests ran at ±1.7 °C around each
//! temperature (Figs. 11-13): `amplitude` and `period` can reproduce such a drift.

use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use serde::{Deserialize, Serialize};

variables! {
    /// Variables of the oil-temperature source.
    pub enum V {
        /// Oil temperature T (K, display degC).
        temperature = Var::REAL.output().unit(&units::K).nominal(300.0),
        // 30 °C: the reference temperature of the seed-004 plant.
        /// Mean temperature (K).
        value = Var::real(303.15).parameter().unit(&units::K).range(173.15, 573.15),
        /// Amplitude of the sinusoidal swing (K); 0 = constant.
        amplitude = Var::real(0.0).parameter().unit(&units::K).range(0.0, 100.0),
        /// Period of the swing (s).
        period = Var::real(60.0).parameter().unit(&units::S).range(1e-3, 1e9),
    }
}

/// The source has no state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OilTemperature;

fn temperature(values: &Values<V>, t: f64) -> f64 {
    let w = 2.0 * core::f64::consts::PI / values.real(V::period);
    values.real(V::value) + values.real(V::amplitude) * (w * t).sin()
}

impl Model for OilTemperature {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "oil_temperature",
        name: "Oil temperature source",
        description: "Oil temperature of a rig, constant or with a sinusoidal swing: T = value + \
                      amplitude sin(2 pi t / period), in K",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "A signal source for the oil temperature input of the seed-004 plant and \
            controllers (the reference generator's outputs are in metres, and a connection needs \
            equal units). T(t) = value + amplitude sin(2 pi t / period) (K); after doStep(t, h) \
            the output is T(t + h), after initialisation T(t_start).",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(OilTemperature)
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        values.set_real(V::temperature, temperature(values, ctx.start_time));
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        values.set_real(V::temperature, temperature(values, t + h));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<OilTemperature>().unwrap();
    }

    #[test]
    fn constant_and_swing() {
        let mut v = Values::<V>::start();
        v.set_real(V::value, 293.15);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = OilTemperature::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        assert_eq!(v.real(V::temperature), 293.15);
        m.step(&mut v, 0.0, 1.0, &mut ctx).unwrap();
        assert_eq!(v.real(V::temperature), 293.15);
        v.set_real(V::amplitude, 1.7);
        v.set_real(V::period, 8.0);
        m.step(&mut v, 1.0, 1.0, &mut ctx).unwrap();
        assert!((v.real(V::temperature) - (293.15 + 1.7)).abs() < 1e-12);
    }
}
