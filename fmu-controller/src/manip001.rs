//! The seed-001 manipulator family's shared controller interface (C1 PI `manip001_pi`, C2
//! prescribed performance + RBF `manip001_ppc`, C3 = C2 + actor-critic compensator
//! `manip001_ac`), declared once by [`manip001_variables`]:
//!
//! | signal | causality | unit | meaning |
//! |---|---|---|---|
//! | `q1_d`, `q1_d_dot`, `q1_d_ddot` | input | rad, rad/s, rad/s² (declared unit-less) | boom reference and derivatives |
//! | `q2_d`, `q2_d_dot`, `q2_d_ddot` | input | rad, rad/s, rad/s² (declared unit-less) | arm reference and derivatives |
//! | `q1`, `q2`, `q1_dot`, `q2_dot` | input | rad, rad/s | measured joint angles and rates (plant) |
//! | `p11`, `p12`, `p21`, `p22` | input | Pa | measured chamber pressures (plant) |
//! | `u1`, `u2` | output | V, ±10 V | valve commands (to `plant.u1`, `plant.u2`) |
//! | `e1`, `e2` | output | rad | tracking errors `q − q_d` at the last sample |
//!
//! Locals `q1_ref`, `q1_meas`, `q2_ref`, `q2_meas` (rad) are the reference and measurement of
//! one sample, for the scenarios' axes. Units of the reference inputs: the project's
//! reference generator declares metres (see `boom003_arc`), so these inputs are declared
//! without a unit and carry rad; the generator's amplitudes are given in rad.
//!
//! Both controllers sample every `ts` (10 ms, Sec. 5) on the project's grid
//! ([`crate::sampling`]) and hold the command in between.

/// Declares a manipulator controller's variables: the shared interface, then `$body`.
macro_rules! manip001_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        ::fmu_core::variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- inputs (shared manipulator-controller interface) ----------------------
                /// Boom reference angle q1_d (rad; declared unit-less, see crate::manip001).
                q1_d = ::fmu_core::Var::real(0.0).input().nominal(1.0),
                /// Boom reference rate (rad/s; declared unit-less).
                q1_d_dot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Boom reference acceleration (rad/s2; declared unit-less).
                q1_d_ddot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Arm reference angle q2_d (rad; declared unit-less).
                q2_d = ::fmu_core::Var::real(0.0).input().nominal(1.0),
                /// Arm reference rate (rad/s; declared unit-less).
                q2_d_dot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Arm reference acceleration (rad/s2; declared unit-less).
                q2_d_ddot = ::fmu_core::Var::real(0.0).input().nominal(0.1),
                /// Measured boom angle q1 (rad).
                q1 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::RAD),
                /// Measured arm angle q2 (rad).
                q2 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::RAD),
                /// Measured boom rate (rad/s).
                q1_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::RAD_PER_S)
                    .nominal(0.1),
                /// Measured arm rate (rad/s).
                q2_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::RAD_PER_S)
                    .nominal(0.1),
                /// Boom cylinder cap-side pressure P11 (Pa).
                p11 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),
                /// Boom cylinder rod-side pressure P12 (Pa).
                p12 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),
                /// Arm cylinder cap-side pressure P21 (Pa).
                p21 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),
                /// Arm cylinder rod-side pressure P22 (Pa).
                p22 = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::PA).nominal(1e7),

                // ----- outputs (shared interface) --------------------------------------------
                /// Boom valve command u1 (V) for the step from the current communication point.
                u1 = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::V)
                    .range(-10.0, 10.0),
                /// Arm valve command u2 (V).
                u2 = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::V)
                    .range(-10.0, 10.0),
                /// Boom tracking error e1 = q1 - q1_d (rad) at the last sample.
                e1 = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::RAD)
                    .nominal(0.01),
                /// Arm tracking error e2 = q2 - q2_d (rad) at the last sample.
                e2 = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::RAD)
                    .nominal(0.01),
                /// Boom reference of the last sample (rad), for the scenarios' axes.
                q1_ref = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Boom measurement of the last sample (rad).
                q1_meas = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Arm reference of the last sample (rad).
                q2_ref = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),
                /// Arm measurement of the last sample (rad).
                q2_meas = ::fmu_core::Var::REAL.local().discrete().unit(&::fmu_core::units::RAD),

                $($body)*
            }
        }
    };
}
pub(crate) use manip001_variables;

/// Number of variables of the shared interface (the first ones of every controller).
pub const INTERFACE_LEN: usize = 22;

/// The valve commands' limit, ±10 V (the interface's `u1`, `u2` range).
pub const U_MAX: f64 = 10.0;

/// Logs each joint's change of saturation side (boom, arm) under the controller's `name`, for
/// the commands `u` of the sample at `t` and their unsaturated values `u_unsat`; returns the
/// sides now.
pub fn report_joint_saturation(
    name: &str,
    before: [i8; 2],
    u: [f64; 2],
    u_unsat: [f64; 2],
    t: f64,
    ctx: &mut fmu_core::Ctx<'_>,
) -> [i8; 2] {
    core::array::from_fn(|i| {
        crate::servo::report_saturation(
            &format!("{name} {}", ["boom", "arm"][i]),
            before[i],
            crate::servo::saturation_side(u_unsat[i], -U_MAX, U_MAX),
            u[i],
            u_unsat[i],
            t,
            ctx,
        )
    })
}

/// The interface inputs at one communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Reference `[q_d, q̇_d, q̈_d]` per joint (rad, rad/s, rad/s²).
    pub r: [[f64; 3]; 2],
    /// Measured angles (rad).
    pub q: [f64; 2],
    /// Measured rates (rad/s).
    pub qd: [f64; 2],
    /// `[P11, P12, P21, P22]` (Pa).
    pub p: [f64; 4],
}

/// Reads the shared inputs from a controller's `Values<V>` (`$V` its variable enum).
macro_rules! manip001_inputs {
    ($values:expr, $V:ident) => {
        $crate::manip001::Inputs {
            r: [
                [
                    $values.real($V::q1_d),
                    $values.real($V::q1_d_dot),
                    $values.real($V::q1_d_ddot),
                ],
                [
                    $values.real($V::q2_d),
                    $values.real($V::q2_d_dot),
                    $values.real($V::q2_d_ddot),
                ],
            ],
            q: [$values.real($V::q1), $values.real($V::q2)],
            qd: [$values.real($V::q1_dot), $values.real($V::q2_dot)],
            p: [
                $values.real($V::p11),
                $values.real($V::p12),
                $values.real($V::p21),
                $values.real($V::p22),
            ],
        }
    };
}
pub(crate) use manip001_inputs;

/// Writes the shared outputs and axis locals.
macro_rules! manip001_outputs {
    ($values:expr, $V:ident, $u:expr, $inp:expr) => {{
        let (u, inp): ([f64; 2], &$crate::manip001::Inputs) = ($u, $inp);
        $values.set_real($V::u1, u[0]);
        $values.set_real($V::u2, u[1]);
        $values.set_real($V::e1, inp.q[0] - inp.r[0][0]);
        $values.set_real($V::e2, inp.q[1] - inp.r[1][0]);
        $values.set_real($V::q1_ref, inp.r[0][0]);
        $values.set_real($V::q1_meas, inp.q[0]);
        $values.set_real($V::q2_ref, inp.r[1][0]);
        $values.set_real($V::q2_meas, inp.q[1]);
    }};
}
pub(crate) use manip001_outputs;

#[cfg(test)]
mod tests {
    use super::*;

    /// A change of side is logged once, per joint, with the controller's and the joint's name.
    #[test]
    fn joint_saturation_is_logged_on_change() {
        let mut events = Vec::new();
        {
            let mut ctx = fmu_core::Ctx::new(None, 0.0, &mut events);
            let s = report_joint_saturation("c", [0, 0], [10.0, 1.0], [12.0, 1.0], 0.5, &mut ctx);
            assert_eq!(s, [1, 0]);
            let s = report_joint_saturation("c", s, [10.0, -10.0], [11.0, -20.0], 0.6, &mut ctx);
            assert_eq!(s, [1, -1]);
        }
        assert_eq!(events.len(), 2, "{events:?}");
        assert!(events[0].starts_with("c boom: command saturated at u_max"));
        assert!(events[1].starts_with("c arm: command saturated at u_min"));
    }
}
