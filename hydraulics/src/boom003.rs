//! Seed 003: the SWE85 boom linkage of "Modeling and controlling for hydraulic excavator's arm"
//! (Zhang, He, Hao, Zhang), eq. (4): the boom of a three-link arm ([`crate::arm`]) with the stick
//! and the bucket held at fixed joint angles, its cylinder on direct-mounted pins
//! ([`crate::hinge::Direct`], [`crate::cylinder`]).
//!
//! ```text
//! (4)  (D_c + m_L l_e²) θ̈2 + G_c(θ2) + m_L g l_g(θ2) = ∂y/∂θ2 (P1 A1 − P2 A2) − T(θ̇2)
//! (8)  V1 = V01 + A1 y,  V2 = V02 − A2 y
//! ```
//!
//! [`Nominal`] holds the numbers in SI units, [`Boom`] is the physics built from them and
//! [`Boom::mechanics`] gives eq. (4)'s coefficients at one boom angle. The plant `boom003` and
//! the controller `boom003_arc` both build their model this way, the plant from its parameters
//! and the controller from its own (their start values are the constants below), so the
//! linkage exists once.
//!
//! The paper gives no numbers: every constant here is an estimate for a Sunward SWE85-class
//! machine (`docs/modeling.md#seed-003-swe85-estimates`).

use crate::arm::{Arm, Link};
use crate::cylinder::Cylinder;
use crate::hinge::{Anchor, Direct};
use nalgebra::SVector;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Gravitational acceleration g (m/s²).
pub const GRAVITY: f64 = 9.81;

// ----- links (SWE85 estimates, docs/modeling.md#seed-003-swe85-estimates) ---------------------
/// Boom length l2, boom foot to stick joint (m): about 3.7 m.
pub const L_BOOM: f64 = 3.7;
/// Stick length l3 (m): about 1.7 m.
pub const L_STICK: f64 = 1.7;
/// Bucket length l4, bucket joint to tip (m): about 0.85 m.
pub const L_BUCKET: f64 = 0.85;
/// Boom mass m2 (kg): about 420 kg.
pub const M_BOOM: f64 = 420.0;
/// Stick mass m3 (kg): about 200 kg.
pub const M_STICK: f64 = 200.0;
/// Bucket mass m4 (kg): about 180 kg.
pub const M_BUCKET: f64 = 180.0;
/// Boom inertia I2 about its centre of mass (kg m²): a slender rod, m l² / 12.
pub const I_BOOM: f64 = 479.0;
/// Stick inertia I3 about its centre of mass (kg m²): a slender rod.
pub const I_STICK: f64 = 48.0;
/// Bucket inertia I4 about its centre of mass (kg m²): a slender rod.
pub const I_BUCKET: f64 = 10.8;
/// Centres of mass along each link as a fraction of its length (1): mid-link.
pub const COM_FRACTION: f64 = 0.5;
/// Fixed stick joint angle θ3 relative to the boom (rad): −100°, hanging down and a little back.
pub const Q_STICK: f64 = -100.0 * DEG;
/// Fixed bucket joint angle θ4 relative to the stick (rad): −60°, curled (at θ2 = 0 the tip is
/// 2.61 m ahead of and 1.96 m below the boom foot).
pub const Q_BUCKET: f64 = -60.0 * DEG;

// ----- boom cylinder (docs/modeling.md#seed-003-swe85-estimates) ------------------------------
/// Cap-side area A1 (m²): 110 mm bore, π/4 0.11² = 9.503e-3 m².
pub const A1: f64 = 9.503e-3;
/// Rod-side annulus area A2 (m²): 65 mm rod, 9.503e-3 − π/4 0.065² = 6.185e-3 m².
pub const A2: f64 = 6.185e-3;
/// Cylinder stroke (m): 0.85 m.
pub const STROKE: f64 = 0.85;
/// Pin-to-pin length fully retracted (m), chosen with the pins so that the test's −42…+38°
/// stay 49 and 27 mm from the ends.
pub const RETRACTED: f64 = 1.23;
/// Cap pin in the base frame, x forward and z up from the boom foot (m): no drawing, 0.05 m
/// ahead of and 0.60 m below the foot.
pub const BASE_PIN: [f64; 2] = [0.05, -0.60];
/// Rod-eye pin in the boom frame, along the boom and across it (counter-clockwise normal) (m):
/// 1.70 m along, 0.20 m below the axis. With [`BASE_PIN`]: ∂y/∂θ2 = 0.45…0.60 m/rad.
pub const ROD_PIN: [f64; 2] = [1.70, -0.20];
/// Cap-side dead volume V01 at full retraction (m³): about 3 m of 3/4" hose plus the end
/// clearance.
pub const V_DEAD1: f64 = 1e-3;
/// Rod-side dead volume V02 at full extension (m³).
pub const V_DEAD2: f64 = 1e-3;
/// Internal leakage coefficient C_ic of eqs. (10)-(11) (m³/(s Pa)): the low end of
/// 1e-12…1e-11, a good piston seal.
pub const C_IC: f64 = 1e-12;
/// Effective bulk modulus βe (Pa).
pub const BETA_E: f64 = 7e8;

// ----- LUDV valve (docs/modeling.md#seed-003-swe85-estimates) ---------------------------------
/// Orifice gain at full live opening, Q = k √Δp (m³/(s Pa^0.5)): 120 L/min at the 2 MPa
/// margin, k = 2e-3 / √2e6.
pub const K_VALVE: f64 = 1.414e-6;
/// Dead band x_d of eq. (14), fraction of the spool stroke (1): the middle of 20-30 %.
pub const DEAD_BAND: f64 = 0.25;
/// Load-sensing margin ΔP (Pa): the middle of 1.5-2.5 MPa.
pub const MARGIN: f64 = 2e6;
/// Return pressure P_r (Pa, gauge).
pub const P_TANK: f64 = 0.0;

/// The numbers of the boom linkage and its cylinder, SI units. `Default` is the SWE85
/// estimate (the constants of this module).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// Boom, stick and bucket lengths l2, l3, l4 (m).
    pub lengths: [f64; 3],
    /// Boom, stick and bucket masses m2, m3, m4 (kg).
    pub masses: [f64; 3],
    /// Boom, stick and bucket inertias about their centres of mass (kg m²).
    pub inertias: [f64; 3],
    /// Centres of mass along each link as a fraction of its length (1).
    pub com_fraction: f64,
    /// Fixed stick and bucket joint angles θ3, θ4, each relative to the link before (rad).
    pub q_locked: [f64; 2],
    /// Cap pin in the base frame (m).
    pub base_pin: [f64; 2],
    /// Rod-eye pin in the boom frame (m).
    pub rod_pin: [f64; 2],
    /// Cap-side area A1 and rod-side area A2 (m²).
    pub a1: f64,
    pub a2: f64,
    /// Pin-to-pin length fully retracted (m) and stroke (m).
    pub retracted: f64,
    pub stroke: f64,
    /// Dead volumes V01 (cap side, at full retraction) and V02 (rod side, at full extension)
    /// (m³).
    pub v_dead: [f64; 2],
}

impl Default for Nominal {
    fn default() -> Nominal {
        Nominal {
            lengths: [L_BOOM, L_STICK, L_BUCKET],
            masses: [M_BOOM, M_STICK, M_BUCKET],
            inertias: [I_BOOM, I_STICK, I_BUCKET],
            com_fraction: COM_FRACTION,
            q_locked: [Q_STICK, Q_BUCKET],
            base_pin: BASE_PIN,
            rod_pin: ROD_PIN,
            a1: A1,
            a2: A2,
            retracted: RETRACTED,
            stroke: STROKE,
            v_dead: [V_DEAD1, V_DEAD2],
        }
    }
}

impl Nominal {
    /// The arm, the pins and the cylinder of these numbers.
    pub fn boom(&self) -> Boom {
        let f = self.com_fraction;
        let link = |i: usize| Link {
            length: self.lengths[i],
            mass: self.masses[i],
            inertia: self.inertias[i],
            com: [f * self.lengths[i], 0.0],
        };
        Boom {
            arm: Arm {
                links: [link(0), link(1), link(2)],
                gravity: GRAVITY,
            },
            q_locked: self.q_locked,
            mount: Direct {
                base: Anchor {
                    body: 0,
                    point: self.base_pin,
                },
                rod: Anchor {
                    body: 1,
                    point: self.rod_pin,
                },
            },
            cyl: Cylinder {
                a1: self.a1,
                a2: self.a2,
                retracted_length: self.retracted,
                stroke: self.stroke,
                dead1: self.v_dead[0],
                dead2: self.v_dead[1],
            },
        }
    }
}

/// The boom linkage: the three-link arm with the stick and bucket locked, the boom cylinder's
/// pins (base → boom) and the cylinder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boom {
    pub arm: Arm<3>,
    /// Fixed stick and bucket joint angles (rad).
    pub q_locked: [f64; 2],
    pub mount: Direct,
    pub cyl: Cylinder,
}

/// Eq. (4)'s coefficients without the payload, and the cylinder geometry, at one boom angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mechanics {
    /// D_c, the boom-joint entry of the arm's inertia matrix (kg m²).
    pub d_c: f64,
    /// G_c, the boom-joint entry of the gravity torques (N m).
    pub g_c: f64,
    /// l_e², the squared distance of the bucket tip from the boom foot (m²).
    pub l_e2: f64,
    /// l_g, the tip's horizontal lever about the boom foot (m).
    pub l_g: f64,
    /// Cylinder stroke from full retraction y (m).
    pub y: f64,
    /// ∂y/∂θ2 (m/rad).
    pub jac: f64,
}

impl Boom {
    /// Eq. (4)'s coefficients at the boom angle `theta` (rad, from the horizontal). With the
    /// stick and bucket locked `D_c` does not depend on θ2 and there is no Coriolis term; a
    /// payload m_L at the tip adds `m_L l_e²` to the inertia and `m_L g l_g` to the gravity
    /// torque. Fails when the pins cannot reach (a degenerate cylinder).
    pub fn mechanics(&self, theta: f64) -> Result<Mechanics, String> {
        let q = SVector::<f64, 3>::new(theta, self.q_locked[0], self.q_locked[1]);
        let pose = self.arm.pose(&q);
        let s = self
            .mount
            .stroke(&pose)
            .map_err(|e| format!("boom cylinder: {e}"))?;
        Ok(Mechanics {
            d_c: self.arm.mass_matrix(&pose)[(0, 0)],
            g_c: self.arm.gravity_torques(&pose)[0],
            l_e2: pose.tip.norm_squared(),
            l_g: pose.tip.x,
            y: self.cyl.position(s.length),
            jac: s.jacobian[0],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// G_c by hand at θ2 = 0 (stick −100°, bucket −160° absolute, mid-link centres of mass):
    /// g Σ m_i x_ci; the tip's lever l_g and distance l_e; the lever ∂y/∂θ2 from the pins.
    #[test]
    fn default_mechanics_by_hand() {
        let m = Nominal::default().boom().mechanics(0.0).unwrap();
        let (c3, c4) = ((-100.0 * DEG).cos(), (-160.0 * DEG).cos());
        let x_stick = 3.7 + 0.85 * c3;
        let x_bucket = 3.7 + 1.7 * c3 + 0.425 * c4;
        let x_tip = 3.7 + 1.7 * c3 + 0.85 * c4;
        let g_c = GRAVITY * (420.0 * 1.85 + 200.0 * x_stick + 180.0 * x_bucket);
        assert!((m.g_c - g_c).abs() < 1e-9 * g_c, "{} vs {g_c}", m.g_c);
        assert!((m.l_g - x_tip).abs() < 1e-12);
        let z_tip = 1.7 * (-100.0 * DEG).sin() + 0.85 * (-160.0 * DEG).sin();
        assert!((m.l_e2 - (x_tip * x_tip + z_tip * z_tip)).abs() < 1e-12);
        assert!((x_tip - 2.61).abs() < 0.005 && (z_tip + 1.96).abs() < 0.01);
        let (ex, ez) = (1.65, 0.40);
        let len = f64::hypot(ex, ez);
        assert!((m.jac - (ex * 0.20 + ez * 1.70) / len).abs() < 1e-12);
        assert!((m.y - (len - 1.23)).abs() < 1e-12);
    }
}
