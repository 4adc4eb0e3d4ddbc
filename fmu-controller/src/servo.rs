//! The servo-controller interface of seed 002 (lib.rs), declared once for every controller of
//! the family: `servo_variables!` writes a controller's variable enum with the shared inputs
//! and outputs first (so they have the same value references in every controller) and the
//! controller's own variables after them, and implements [`ServoVars`] for it, through which
//! shared code reads the inputs of any of these controllers.

use fmu_core::{Ctx, Values, VariableSet};

/// Rated valve command (V): the shared servo interface's `u` is a ±10 V servo-valve command, and
/// the seed-002 plant declares its input on exactly that range, so the saturation limits may not
/// go beyond it (a master could not pass a larger value on).
pub const U_RATED: f64 = 10.0;

/// The shared variables of a servo controller's enum, by role.
pub trait ServoVars: VariableSet {
    const X_D: Self;
    const X_D_DOT: Self;
    const X_D_DDOT: Self;
    const X_D_DDDOT: Self;
    const Y: Self;
    const Y_DOT: Self;
    const P_LOAD: Self;
    const U: Self;
    const E: Self;
}

/// The inputs of the shared interface at one communication point (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoInputs {
    /// Reference x_d (m) and its first three derivatives (m/s, m/s2, m/s3).
    pub x_d: [f64; 4],
    /// Measured position y (m).
    pub y: f64,
    /// Measured velocity dy/dt (m/s).
    pub y_dot: f64,
    /// Measured load pressure P_L (Pa).
    pub p_load: f64,
}

impl ServoInputs {
    /// Reads the inputs of any controller of the family.
    pub fn read<V: ServoVars>(v: &Values<V>) -> ServoInputs {
        ServoInputs {
            x_d: [
                v.real(V::X_D),
                v.real(V::X_D_DOT),
                v.real(V::X_D_DDOT),
                v.real(V::X_D_DDDOT),
            ],
            y: v.real(V::Y),
            y_dot: v.real(V::Y_DOT),
            p_load: v.real(V::P_LOAD),
        }
    }
    /// The tracking error e = y − x_d (m).
    pub fn error(&self) -> f64 {
        self.y - self.x_d[0]
    }
}

/// Which limit a command is beyond: +1 above `u_max`, −1 below `u_min`, 0 inside.
pub fn saturation_side(u_unsat: f64, u_min: f64, u_max: f64) -> i8 {
    if u_unsat > u_max {
        1
    } else if u_unsat < u_min {
        -1
    } else {
        0
    }
}

/// Logs an event when the saturation side changes from `before` to `now` (the command `u` and
/// the unsaturated `u_unsat` of the sample at `t`); returns `now`.
pub fn report_saturation(
    name: &str,
    before: i8,
    now: i8,
    u: f64,
    u_unsat: f64,
    t: f64,
    ctx: &mut Ctx<'_>,
) -> i8 {
    if now != before {
        ctx.event(match now {
            0 => format!("{name}: command left saturation at t = {t} s"),
            s => format!(
                "{name}: command saturated at {} = {u} V at t = {t} s (unsaturated {u_unsat} V)",
                if s > 0 { "u_max" } else { "u_min" },
            ),
        });
    }
    now
}

/// Declares a servo controller's variables: the shared interface (inputs `x_d`, `x_d_dot`,
/// `x_d_ddot`, `x_d_dddot`, `y`, `y_dot`, `p_load`; outputs `u`, `e`), then the entries given,
/// with the syntax of `fmu_core::variables!`; and implements [`ServoVars`].
macro_rules! servo_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        ::fmu_core::variables! {
            $(#[$meta])*
            pub enum $name {
                // ----- inputs (shared servo-controller interface, lib.rs) --------------------
                /// Reference position x_d (m).
                x_d = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.01),
                /// Reference velocity dx_d/dt (m/s).
                x_d_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M_PER_S)
                    .nominal(0.1),
                /// Reference acceleration (m/s2).
                x_d_ddot = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::M_PER_S2),
                /// Reference jerk (m/s3).
                x_d_dddot = ::fmu_core::Var::real(0.0).input().unit(&::fmu_core::units::M_PER_S3),
                /// Measured load position y (m).
                y = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.01),
                /// Measured load velocity dy/dt (m/s).
                y_dot = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::M_PER_S)
                    .nominal(0.1),
                /// Measured load pressure P_L (Pa).
                p_load = ::fmu_core::Var::real(0.0)
                    .input()
                    .unit(&::fmu_core::units::PA)
                    .nominal(1e7),

                // ----- outputs (shared interface) --------------------------------------------
                /// Valve command u (V), saturated to [u_min, u_max]; the command for the
                /// communication step that starts at the current communication point (see the
                /// model documentation).
                u = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::V)
                    .range(-$crate::servo::U_RATED, $crate::servo::U_RATED),
                /// Tracking error e = y - x_d (m) at the last communication point.
                e = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.001),

                $($body)*
            }
        }

        impl $crate::servo::ServoVars for $name {
            const X_D: Self = $name::x_d;
            const X_D_DOT: Self = $name::x_d_dot;
            const X_D_DDOT: Self = $name::x_d_ddot;
            const X_D_DDDOT: Self = $name::x_d_dddot;
            const Y: Self = $name::y;
            const Y_DOT: Self = $name::y_dot;
            const P_LOAD: Self = $name::p_load;
            const U: Self = $name::u;
            const E: Self = $name::e;
        }
    };
}
pub(crate) use servo_variables;

#[cfg(test)]
mod tests {
    use fmu_core::{Causality, VariableSet};

    servo_variables! {
        /// A controller with only the interface and one parameter.
        pub enum T {
            /// A gain (1).
            gain = fmu_core::Var::real(1.0).parameter(),
        }
    }

    /// The interface comes first, in the order of lib.rs, with the causalities and units the
    /// scenarios connect; the controller's own variables follow.
    #[test]
    fn the_interface_comes_first() {
        let names: Vec<_> = T::DECLS.iter().map(|d| d.name).collect();
        assert_eq!(
            names,
            [
                "x_d",
                "x_d_dot",
                "x_d_ddot",
                "x_d_dddot",
                "y",
                "y_dot",
                "p_load",
                "u",
                "e",
                "gain"
            ]
        );
        for d in &T::DECLS[..7] {
            assert_eq!(d.causality, Causality::Input, "{}", d.name);
        }
        for d in &T::DECLS[7..9] {
            assert_eq!(d.causality, Causality::Output, "{}", d.name);
        }
        assert_eq!(T::DECLS[7].unit.unwrap().name, "V");
        assert_eq!(T::DECLS[8].unit.unwrap().name, "m");
        assert_eq!(
            T::DECLS[0].description_text(),
            "Reference position x_d (m)."
        );
    }
}
