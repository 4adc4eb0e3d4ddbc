//! The controller interface of the seed-004 cylinder (`cyl004`), declared once for its four
//! controllers (FL-analytic, FL-neural, PID, PID+FF): [`cyl004_variables!`] writes a
//! controller's variable enum with the shared inputs and outputs first (so they have the same
//! value references in every controller) and the controller's own variables after them, and
//! implements [`Cyl004Vars`], through which shared code reads the inputs of any of them.
//!
//! | signal | causality | unit | from / to |
//! |---|---|---|---|
//! | `x_d`, `x_d_dot`, `x_d_ddot`, `x_d_dddot` | input | m, m/s, m/s², m/s³ | `reference.r`, `r_dot`, `r_ddot`, `r_dddot` |
//! | `y`, `y_dot` | input | m, m/s | `plant.y`, `plant.y_dot` |
//! | `p1`, `p2` | input | Pa | `plant.p1`, `plant.p2` (chamber pressures) |
//! | `temperature` | input | K | `plant.temperature` (the rig's oil-temperature sensor) |
//! | `u` | output | V | `plant.u`, ±10 V |
//! | `e` | output | m | tracking error `y − x_d` |

use fmu_core::{Values, VariableSet};

/// Rated valve command (V), the ±10 V of the 4WRPEH 6 and of `cyl004`'s input `u`.
pub const U_RATED: f64 = 10.0;

/// The shared variables of a cyl004 controller's enum, by role.
pub trait Cyl004Vars: VariableSet {
    const X_D: Self;
    const X_D_DOT: Self;
    const X_D_DDOT: Self;
    const X_D_DDDOT: Self;
    const Y: Self;
    const Y_DOT: Self;
    const P1: Self;
    const P2: Self;
    const TEMPERATURE: Self;
    const U: Self;
    const E: Self;
}

/// The inputs of the shared interface at one communication point (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cyl004Inputs {
    /// Reference x_d (m) and its first three derivatives (m/s, m/s2, m/s3).
    pub x_d: [f64; 4],
    /// Measured position y (m).
    pub y: f64,
    /// Measured velocity dy/dt (m/s).
    pub y_dot: f64,
    /// Chamber pressures p1, p2 (Pa).
    pub p1: f64,
    pub p2: f64,
    /// Oil temperature (K).
    pub temperature: f64,
}

impl Cyl004Inputs {
    /// Reads the inputs of any controller of the family.
    pub fn read<V: Cyl004Vars>(v: &Values<V>) -> Cyl004Inputs {
        Cyl004Inputs {
            x_d: [
                v.real(V::X_D),
                v.real(V::X_D_DOT),
                v.real(V::X_D_DDOT),
                v.real(V::X_D_DDDOT),
            ],
            y: v.real(V::Y),
            y_dot: v.real(V::Y_DOT),
            p1: v.real(V::P1),
            p2: v.real(V::P2),
            temperature: v.real(V::TEMPERATURE),
        }
    }
    /// The tracking error e = y − x_d (m): the paper's ỹ.
    pub fn error(&self) -> f64 {
        self.y - self.x_d[0]
    }
}

/// Declares a cyl004 controller's variables: the shared interface (inputs `x_d`, `x_d_dot`,
/// `x_d_ddot`, `x_d_dddot`, `y`, `y_dot`, `p1`, `p2`, `temperature`; outputs `u`, `e`), then the
/// entries given, with the syntax of `fmu_core::variables!`; and implements [`Cyl004Vars`].
macro_rules! cyl004_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        ::fmu_core::variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- inputs (cyl004 controller interface, cyl004.rs) -----------------------
                /// Reference position x_d (m).
                x_d = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.1),
                /// Reference velocity dx_d/dt (m/s).
                x_d_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M_PER_S)
                    .nominal(0.1),
                /// Reference acceleration (m/s2).
                x_d_ddot = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::M_PER_S2),
                /// Reference jerk (m/s3).
                x_d_dddot = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::M_PER_S3),
                /// Measured piston position y (m).
                y = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.1),
                /// Measured piston velocity dy/dt (m/s).
                y_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M_PER_S)
                    .nominal(0.1),
                /// Measured pressure of chamber 1, p1 (Pa).
                p1 = ::fmu_core::Var::real($crate::cyl004::P1_REST)
                    .input()
                    .unit(&::fmu_core::units::PA)
                    .nominal(1e6),
                /// Measured pressure of chamber 2, p2 (Pa).
                p2 = ::fmu_core::Var::real($crate::cyl004::P2_REST)
                    .input()
                    .unit(&::fmu_core::units::PA)
                    .nominal(1e6),
                /// Measured oil temperature T (K, display degC).
                temperature = ::fmu_core::Var::real($crate::cyl004::T_NOMINAL)
                    .input()
                    .unit(&::fmu_core::units::K)
                    .nominal(300.0),

                // ----- outputs (shared interface) --------------------------------------------
                /// Valve command u (V), saturated to [u_min, u_max]; the command for the
                /// communication step that starts at the current communication point.
                u = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::V)
                    .range(-$crate::cyl004::U_RATED, $crate::cyl004::U_RATED),
                /// Tracking error e = y - x_d (m) at the last communication point.
                e = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.001),

                $($body)*
            }
        }

        impl $crate::cyl004::Cyl004Vars for $name {
            const X_D: Self = $name::x_d;
            const X_D_DOT: Self = $name::x_d_dot;
            const X_D_DDOT: Self = $name::x_d_ddot;
            const X_D_DDDOT: Self = $name::x_d_dddot;
            const Y: Self = $name::y;
            const Y_DOT: Self = $name::y_dot;
            const P1: Self = $name::p1;
            const P2: Self = $name::p2;
            const TEMPERATURE: Self = $name::temperature;
            const U: Self = $name::u;
            const E: Self = $name::e;
        }
    };
}
pub(crate) use cyl004_variables;

/// Start values of the pressure inputs: the plant's rest pressures (`fmu_plant::cyl004`), so a
/// controller evaluated before its inputs are connected sees a plausible state.
pub const P1_REST: f64 = 5.0546e5;
/// See [`P1_REST`].
pub const P2_REST: f64 = 1.04718e6;
/// Start value of the temperature input: 30 °C, the plant's reference temperature.
pub const T_NOMINAL: f64 = 303.15;
