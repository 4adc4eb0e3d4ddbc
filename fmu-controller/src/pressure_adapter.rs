//! A pressure adapter between the seed-002 servo interface (one load pressure `p_load`) and
//! the seed-004 cylinder interface (two chamber pressures `p1`, `p2`), so that a controller of
//! one family can run on the plant of the other (the swap matrix, `fmu-pack/src/scenarios_swap.rs`).
//!
//! Two independent, memoryless directions:
//! - chambers to load pressure: `p_load = p1 − area_ratio · p2`. With `area_ratio = A2/A1` this
//!   is the differential cylinder's force over its cap area, `(A1 p1 − A2 p2)/A1`: what a
//!   controller designed for a symmetric ram reads as `P_L`;
//! - load pressure to chambers: `pa = p_t + (p_s − p_t + p_load_in)/2`,
//!   `pb = p_t + (p_s − p_t − p_load_in)/2`: the chamber pressures of a symmetric ram with a
//!   critically centred valve (`pa + pb = p_s + p_t`, `pa − pb = p_load_in`).
//!
//! The outputs are direct feedthrough of the inputs (declared with `depends_on`, so the
//! `ModelStructure` lists them): after `fmi2SetReal` of an input they already follow it at the
//! same communication point, and after `doStep(t, h)` they are those of the inputs set before
//! it (no delay: in the coupling order the adapter steps between the plant and the controller).

use fmu_core::{
    units, variables, Ctx, DefaultExperiment, DependencyKind as K, Model, ModelInfo, StepError,
    Values, Var,
};
use serde::{Deserialize, Serialize};

variables! {
    /// Variables of the pressure adapter.
    pub enum V {
        /// Cap-side chamber pressure p1 of a differential cylinder (Pa).
        p1 = Var::real(0.0).input().unit(&units::PA),
        /// Rod-side chamber pressure p2 of a differential cylinder (Pa).
        p2 = Var::real(0.0).input().unit(&units::PA),
        /// Load pressure P_L of a symmetric ram (Pa).
        p_load_in = Var::real(0.0).input().unit(&units::PA),
        /// Load pressure seen by a symmetric-ram controller, p1 − area_ratio · p2 (Pa).
        p_load = Var::REAL.output().unit(&units::PA)
            .depends_on(&[("p1", K::Constant), ("p2", K::Fixed)]),
        /// Chamber A pressure of the symmetric ram, p_t + (p_s − p_t + p_load_in)/2 (Pa).
        pa = Var::REAL.output().unit(&units::PA).depends_on(&[("p_load_in", K::Constant)]),
        /// Chamber B pressure of the symmetric ram, p_t + (p_s − p_t − p_load_in)/2 (Pa).
        pb = Var::REAL.output().unit(&units::PA).depends_on(&[("p_load_in", K::Constant)]),
        /// Area ratio A2/A1 of the differential cylinder (1); 1 = symmetric.
        area_ratio = Var::real(1.0).parameter().unit(&units::ONE).range(0.0, 10.0),
        /// Supply pressure of the symmetric ram's valve (Pa).
        p_s = Var::real(21e6).parameter().unit(&units::PA).range(0.0, 1e9),
        /// Tank pressure of the symmetric ram's valve (Pa).
        p_t = Var::real(0.0).parameter().unit(&units::PA).range(0.0, 1e9),
    }
}

/// The adapter has no state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PressureAdapter;

/// (p_load, pa, pb) of the current inputs and parameters.
pub fn convert(v: &Values<V>) -> (f64, f64, f64) {
    let p_load = v.real(V::p1) - v.real(V::area_ratio) * v.real(V::p2);
    let (ps, pt, pl) = (v.real(V::p_s), v.real(V::p_t), v.real(V::p_load_in));
    (p_load, pt + 0.5 * (ps - pt + pl), pt + 0.5 * (ps - pt - pl))
}

fn write(v: &mut Values<V>) {
    let (p_load, pa, pb) = convert(v);
    v.set_real(V::p_load, p_load);
    v.set_real(V::pa, pa);
    v.set_real(V::pb, pb);
}

impl Model for PressureAdapter {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "pressure_adapter",
        name: "Pressure adapter (servo load pressure <-> cylinder chamber pressures)",
        description: "p_load = p1 - area_ratio p2; pa, pb = p_t + (p_s - p_t +/- p_load_in)/2: \
                      lets a seed-002 servo controller run on the seed-004 cylinder and back",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "Memoryless adapter for the controller swap matrix. Chambers to load \
            pressure: p_load = p1 - area_ratio p2 (area_ratio = A2/A1 gives the differential \
            cylinder's force over its cap area). Load pressure to chambers of a symmetric ram: \
            pa = p_t + (p_s - p_t + p_load_in)/2, pb = p_t + (p_s - p_t - p_load_in)/2. After \
            setting an input the outputs follow it at once (direct feedthrough, declared in the \
            ModelStructure); after doStep(t, h) they are those of the inputs set before the \
            step.",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(PressureAdapter)
    }

    fn initialize(&mut self, values: &mut Values<V>, _ctx: &mut Ctx<'_>) -> Result<(), String> {
        write(values);
        Ok(())
    }

    fn feedthrough(&mut self, values: &mut Values<V>) -> Result<(), String> {
        write(values);
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        _t: f64,
        _h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        write(values);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<PressureAdapter>().unwrap();
    }

    #[test]
    fn both_directions() {
        let mut v = Values::<V>::start();
        v.set_real(V::p1, 3e6);
        v.set_real(V::p2, 2e6);
        v.set_real(V::area_ratio, 0.5);
        v.set_real(V::p_s, 10e6);
        v.set_real(V::p_t, 1e6);
        v.set_real(V::p_load_in, 4e6);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut m = PressureAdapter::instantiate(&v, &mut ctx).unwrap();
        m.initialize(&mut v, &mut ctx).unwrap();
        assert_eq!(v.real(V::p_load), 2e6);
        assert_eq!(v.real(V::pa), 7.5e6);
        assert_eq!(v.real(V::pb), 3.5e6);
        assert_eq!(v.real(V::pa) - v.real(V::pb), 4e6);
        v.set_real(V::p2, 0.0);
        v.set_real(V::p_load_in, -2e6);
        m.step(&mut v, 0.0, 1e-3, &mut ctx).unwrap();
        assert_eq!(v.real(V::p_load), 3e6);
        assert_eq!(v.real(V::pa) + v.real(V::pb), 11e6);
        assert_eq!(v.real(V::pa) - v.real(V::pb), -2e6);
    }
}
