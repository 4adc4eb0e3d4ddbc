//! A two-joint manipulator (seed 001, "Research on Motion Control of Hydraulic Manipulator
//! Based on Prescribed Performance and Reinforcement Learning", Li, Qi): a planar three-link arm
//! ([`crate::arm`]) with its third joint locked, each free joint driven by one direct-mounted
//! differential cylinder ([`crate::hinge`], [`crate::cylinder`]) on a four-edge proportional
//! valve ([`crate::valve`]) with the flow law of seed 001, eq. (5):
//!
//! ```text
//! Q1 = k_v u [s(u) √(Ps − P1) + s(−u) √(P1 − Pr)]     (into the cap side)
//! Q2 = k_v u [s(u) √(P2 − Pr) + s(−u) √(Ps − P2)]     (out of the rod side)
//! ```
//!
//! [`Nominal`] holds the numbers in SI units (`Default`: Table 1 and the estimates below, the
//! constants of this module) and [`Nominal::manipulator`] builds the [`Manipulator`]. The plant
//! `manip001` (from its parameters, whose start values are these constants) and the
//! controllers' nominal models (`manip001_ppc`, `manip001_ac`: the default with their own
//! payload, supply, βe, valve gain and friction) are both built this way, so the geometry and
//! the flow law exist once.
//!
//! Not in the paper (estimates): the hinge pins (`docs/modeling.md#seed-001-hinge-geometry`),
//! the supply pressure and the dead volumes
//! (`docs/modeling.md#seed-001-cylinders-supply-and-relief`), the bucket angle, the centres of
//! mass and the joint friction (`docs/modeling.md#seed-001-bucket-payload-and-friction`).

use crate::arm::{Arm, Link, TwoJoint};
use crate::cylinder::Cylinder;
use crate::hinge::{Anchor, Direct};
use crate::saturate;
use crate::valve::MeteringValve;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Gravitational acceleration g (m/s²), Table 1.
pub const GRAVITY: f64 = 9.8;
/// Largest valve command (V): the 4WREE-10's ±10 V.
pub const U_MAX: f64 = 10.0;

// ----- links (Table 1) ------------------------------------------------------------------------
/// Boom length L1 (m), Table 1.
pub const L1: f64 = 1.806;
/// Arm length L2 (m), Table 1.
pub const L2: f64 = 1.151;
/// Bucket length L3, bucket joint to teeth (m), Table 1.
pub const L3: f64 = 0.535;
/// Boom mass m1 (kg), Table 1.
pub const M1: f64 = 86.6;
/// Arm mass m2 (kg), Table 1.
pub const M2: f64 = 64.0;
/// Bucket mass m3 (kg), Table 1.
pub const M3: f64 = 43.0;
/// Boom inertia I1 about its centre of mass (kg m²), Table 1.
pub const I1: f64 = 28.0;
/// Arm inertia I2 about its centre of mass (kg m²), Table 1.
pub const I2: f64 = 10.2;
/// Bucket inertia I3 about its centre of mass (kg m²), Table 1.
pub const I3: f64 = 1.95;
/// Centres of mass along each link as a fraction of its length (1). Not given: mid-link.
pub const COM_FRACTION: f64 = 0.5;
/// Bucket angle relative to the arm, held fixed (rad). Not stated: −30°.
pub const Q_BUCKET: f64 = -30.0 * DEG;
/// Payload at the bucket tip (kg): Sec. 5's 20 kg sandbag (the plant's truth; the controllers'
/// nominal models take none).
pub const M_PAYLOAD: f64 = 20.0;
/// Viscous joint friction B1, B2 (N m s/rad). Not in Table 1: seals and pins, an estimate.
pub const B: [f64; 2] = [200.0, 100.0];

// ----- cylinders (Table 1 areas; docs/modeling.md#seed-001-hinge-geometry) --------------------
/// Boom cylinder cap-side area A11 (m²), Table 1 (63 mm bore).
pub const A11: f64 = 3.12e-3;
/// Boom cylinder rod-side area A12 (m²), Table 1 (printed 2.4e-3; 63/30 mm gives 2.41e-3).
pub const A12: f64 = 2.4e-3;
/// Arm cylinder cap-side area A21 (m²), Table 1 (55 mm bore).
pub const A21: f64 = 2.38e-3;
/// Arm cylinder rod-side area A22 (m²), Table 1 (55/30 mm).
pub const A22: f64 = 1.7e-3;
/// Pin-to-pin lengths fully retracted, boom and arm cylinder (m): the boom cylinder is
/// 0.756…0.967 m over q1 = 10…60°, the arm cylinder 0.725…1.132 m over q2 = −30…−120°.
pub const RETRACTED: [f64; 2] = [0.70, 0.68];
/// Strokes of the boom and arm cylinder (m): 0.30 m (to q1 = 74°) and 0.50 m (beyond −130°).
pub const STROKES: [f64; 2] = [0.30, 0.50];
/// Boom cylinder pins: cap pin in the base frame, rod pin in the boom frame (m). Estimate:
/// OpenHydraulics's excavator ×0.254.
pub const PINS1: [[f64; 2]; 2] = [[0.208, -0.184], [0.724, 0.300]];
/// Arm cylinder pins: cap pin in the boom frame (L1 − 0.910 along it), rod pin in the arm
/// frame, behind the arm joint (m). Estimate: OpenHydraulics's excavator ×0.315.
pub const PINS2: [[f64; 2]; 2] = [[0.896, 0.419], [-0.290, 0.068]];
/// Dead volume at each end of either cylinder, hoses included (m³). Estimate
/// (`docs/modeling.md#shared-hydraulics`).
pub const V_DEAD: f64 = 3e-4;
/// Effective bulk modulus βe (Pa), Table 1.
pub const BETA_E: f64 = 1e9;

// ----- valves and supply (eq. (5)) ------------------------------------------------------------
/// Valve flow gain k_v of either valve (m³/(s V Pa^0.5)), Table 1.
pub const KV: f64 = 3.3e-8;
/// Supply pressure P_s (Pa). Not given: the middle of the 10-12 MPa estimate.
pub const P_SUPPLY: f64 = 11e6;
/// Return pressure P_r (Pa, gauge), Table 1.
pub const P_TANK: f64 = 0.0;
/// Orifice regularisation pressure (Pa): laminar below 1 bar (numerical).
pub const DP_REG: f64 = 1e5;

/// The numbers of the manipulator, SI units; `Default` is Table 1 with the estimates (the
/// constants of this module).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// Boom, arm and bucket lengths L1, L2, L3 (m).
    pub lengths: [f64; 3],
    /// Boom, arm and bucket masses m1, m2, m3 (kg).
    pub masses: [f64; 3],
    /// Boom, arm and bucket inertias about their centres of mass (kg m²).
    pub inertias: [f64; 3],
    /// Centres of mass along each link as a fraction of its length (1).
    pub com_fraction: f64,
    /// Bucket angle relative to the arm (rad).
    pub q_bucket: f64,
    /// Payload at the bucket tip, merged into the bucket link (kg).
    pub m_payload: f64,
    /// Viscous joint friction B (N m s/rad).
    pub b: [f64; 2],
    /// Cap-side and rod-side areas `[A_i1, A_i2]` of the boom and the arm cylinder (m²).
    pub areas: [[f64; 2]; 2],
    /// Pin-to-pin lengths fully retracted (m).
    pub retracted: [f64; 2],
    /// Strokes (m).
    pub strokes: [f64; 2],
    /// Each cylinder's `[cap pin, rod pin]`: the boom cylinder's in the base and boom frames,
    /// the arm cylinder's in the boom and arm frames (m).
    pub pins: [[[f64; 2]; 2]; 2],
    /// Dead volume at each end of either cylinder (m³).
    pub v_dead: f64,
    /// Effective bulk modulus βe (Pa).
    pub beta_e: f64,
    /// Valve flow gains k_v1, k_v2 (m³/(s V Pa^0.5)).
    pub kv: [f64; 2],
    /// Supply pressure P_s and return pressure P_r (Pa).
    pub p_supply: f64,
    pub p_tank: f64,
    /// Orifice regularisation pressure (Pa).
    pub dp_reg: f64,
}

impl Default for Nominal {
    fn default() -> Nominal {
        Nominal {
            lengths: [L1, L2, L3],
            masses: [M1, M2, M3],
            inertias: [I1, I2, I3],
            com_fraction: COM_FRACTION,
            q_bucket: Q_BUCKET,
            m_payload: M_PAYLOAD,
            b: B,
            areas: [[A11, A12], [A21, A22]],
            retracted: RETRACTED,
            strokes: STROKES,
            pins: [PINS1, PINS2],
            v_dead: V_DEAD,
            beta_e: BETA_E,
            kv: [KV, KV],
            p_supply: P_SUPPLY,
            p_tank: P_TANK,
            dp_reg: DP_REG,
        }
    }
}

impl Nominal {
    /// The manipulator of these numbers: the payload a point mass at the bucket teeth, merged
    /// into the bucket link; each valve's gain at full opening `k_v u_max`.
    pub fn manipulator(&self) -> Manipulator {
        let f = self.com_fraction;
        let link = |i: usize| Link {
            length: self.lengths[i],
            mass: self.masses[i],
            inertia: self.inertias[i],
            com: [f * self.lengths[i], 0.0],
        };
        let l3 = self.lengths[2];
        let bucket = link(2).with_point_mass(self.m_payload, [l3, 0.0]);
        // Cylinder i (0: boom, 1: arm) sits between body i and body i + 1.
        let mount = |i: usize| Direct {
            base: Anchor {
                body: i,
                point: self.pins[i][0],
            },
            rod: Anchor {
                body: i + 1,
                point: self.pins[i][1],
            },
        };
        let cyl = |i: usize| Cylinder {
            a1: self.areas[i][0],
            a2: self.areas[i][1],
            retracted_length: self.retracted[i],
            stroke: self.strokes[i],
            dead1: self.v_dead,
            dead2: self.v_dead,
        };
        let valve = |i: usize| MeteringValve {
            k: self.kv[i] * U_MAX,
            dp_transition: self.dp_reg,
            supply_check: false,
        };
        Manipulator {
            arm: Arm {
                links: [link(0), link(1), bucket],
                gravity: GRAVITY,
            },
            q_bucket: self.q_bucket,
            mounts: [mount(0), mount(1)],
            cyls: [cyl(0), cyl(1)],
            valves: [valve(0), valve(1)],
            b: self.b,
            beta: self.beta_e,
            p_supply: self.p_supply,
            p_tank: self.p_tank,
            u_max: U_MAX,
        }
    }
}

/// The seed-001 geometry and physics of either the plant or a controller's nominal model:
/// the arm with the bucket locked and the payload merged into it, the two direct-mounted
/// cylinders and their valves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Manipulator {
    /// Boom, arm and bucket (the payload merged into the bucket).
    pub arm: Arm<3>,
    /// The locked bucket angle relative to the arm (rad).
    pub q_bucket: f64,
    /// Boom cylinder (base → boom) and arm cylinder (boom → arm).
    pub mounts: [Direct; 2],
    pub cyls: [Cylinder; 2],
    /// Eq. (5)'s valves, opening `u / u_max`, gain `k_v u_max`.
    pub valves: [MeteringValve; 2],
    /// Viscous joint friction B (N m s/rad).
    pub b: [f64; 2],
    /// Effective bulk modulus βe (Pa).
    pub beta: f64,
    /// Supply pressure P_s and return pressure P_r (Pa).
    pub p_supply: f64,
    pub p_tank: f64,
    /// The command at full opening (V).
    pub u_max: f64,
}

/// Everything of eqs. (1)-(3) at one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    pub two: TwoJoint,
    /// Cylinder strokes from full retraction (m).
    pub x: [f64; 2],
    /// Levers J_ha,i = ∂x_ha,i/∂q_i (m/rad).
    pub j: [f64; 2],
}

impl Manipulator {
    /// The joint torques' lever and the dynamics at `q`, `q̇`.
    pub fn kinematics(&self, q: [f64; 2], qd: [f64; 2]) -> Result<Kinematics, String> {
        let two = self.arm.two_joint(q, qd, self.q_bucket);
        let mut x = [0.0; 2];
        let mut j = [0.0; 2];
        for i in 0..2 {
            let s = self.mounts[i]
                .stroke(&two.pose)
                .map_err(|e| format!("cylinder {}: {e}", i + 1))?;
            x[i] = self.cyls[i].position(s.length);
            // Eq. (2): each cylinder drives its own joint only (the arm cylinder sits between
            // the boom and the arm, so its length depends on q2 alone).
            j[i] = s.jacobian[i];
        }
        Ok(Kinematics { two, x, j })
    }

    /// Eq. (5): the flows into the cap side (Q1) and out of the rod side (Q2) of cylinder
    /// `i` (m³/s) at the command `u` (V).
    pub fn valve_flows(&self, i: usize, u: f64, p1: f64, p2: f64) -> (f64, f64) {
        let s = saturate(u, -self.u_max, self.u_max) / self.u_max;
        let v = &self.valves[i];
        // Q1 = kv u [s(u) √(Ps − P1) + s(−u) √(P1 − Pr)]: the cap edge opens to the supply for
        // u > 0 and to the tank for u < 0; the rod edge the other way round, so the inflow to
        // the rod side is the same law at −u, and Q2 (out of it) its negative.
        let q1 = v.flow(s, p1, self.p_supply, self.p_tank);
        let q2 = -v.flow(-s, p2, self.p_supply, self.p_tank);
        (q1, q2)
    }

    /// Pressures that hold the arm at rest at `q` (no friction, no disturbance): the forces
    /// x3_i = G_i / J_ha,i, carried by the cap side (x3 > 0) or the rod side (x3 < 0), the other
    /// chamber at `p_low` (Pa). Returns `[P11, P12, P21, P22]`.
    pub fn holding_pressures(&self, q: [f64; 2], p_low: f64) -> Result<[f64; 4], String> {
        let k = self.kinematics(q, [0.0; 2])?;
        let mut p = [0.0; 4];
        for i in 0..2 {
            let f = k.two.g[i] / k.j[i];
            let c = &self.cyls[i];
            if f >= 0.0 {
                p[2 * i] = (f + p_low * c.a2) / c.a1;
                p[2 * i + 1] = p_low;
            } else {
                p[2 * i] = p_low;
                p[2 * i + 1] = (p_low * c.a1 - f) / c.a2;
            }
        }
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn manipulator() -> Manipulator {
        let link = |l: f64| Link {
            length: l,
            mass: 50.0,
            inertia: 5.0,
            com: [l / 2.0, 0.0],
        };
        let cyl = Cylinder {
            a1: 3.12e-3,
            a2: 2.4e-3,
            retracted_length: 0.7,
            stroke: 0.3,
            dead1: 3e-4,
            dead2: 3e-4,
        };
        let valve = MeteringValve {
            k: 3.3e-8 * 10.0,
            dp_transition: 1e5,
            supply_check: false,
        };
        let mount = |b: usize, p: [f64; 2], r: [f64; 2]| Direct {
            base: Anchor { body: b, point: p },
            rod: Anchor {
                body: b + 1,
                point: r,
            },
        };
        Manipulator {
            arm: Arm {
                links: [link(1.8), link(1.15), link(0.5)],
                gravity: 9.8,
            },
            q_bucket: -0.5,
            mounts: [
                mount(0, [0.208, -0.184], [0.724, 0.3]),
                mount(1, [0.896, 0.419], [-0.29, 0.068]),
            ],
            cyls: [cyl; 2],
            valves: [valve; 2],
            b: [0.0; 2],
            beta: 1e9,
            p_supply: 11e6,
            p_tank: 0.0,
            u_max: 10.0,
        }
    }

    /// Eq. (5): u > 0 feeds the cap side from the supply and drains the rod side to tank,
    /// u < 0 the reverse, Q = k_v u √Δp with u in volts (the regularised root of
    /// `crate::orifice`: within 0.3 % at 10 δ); the command saturates at u_max.
    #[test]
    fn valve_flows_follow_eq_5() {
        let m = manipulator();
        let (p1, p2) = (4e6, 1e6);
        let (q1, q2) = m.valve_flows(0, 2.0, p1, p2);
        let kv = 3.3e-8;
        assert!((q1 - kv * 2.0 * (11e6 - p1).sqrt()).abs() < 3e-3 * q1);
        assert!((q2 - kv * 2.0 * (p2 - 0.0).sqrt()).abs() < 3e-3 * q2);
        let (q1, q2) = m.valve_flows(0, -3.0, p1, p2);
        assert!((q1 + kv * 3.0 * p1.sqrt()).abs() < 3e-3 * q1.abs());
        assert!((q2 + kv * 3.0 * (11e6 - p2).sqrt()).abs() < 3e-3 * q2.abs());
        assert_eq!(
            m.valve_flows(1, 25.0, p1, p2),
            m.valve_flows(1, 10.0, p1, p2)
        );
        assert_eq!(m.valve_flows(1, 0.0, p1, p2), (0.0, 0.0));
    }

    /// Each cylinder's lever is the derivative of its own stroke along its own joint, and the
    /// arm cylinder does not depend on the boom angle.
    #[test]
    fn levers_are_stroke_derivatives() {
        let m = manipulator();
        let q = [0.5, -1.2];
        let k = m.kinematics(q, [0.0; 2]).unwrap();
        let h = 1e-6;
        for i in 0..2 {
            let mut qp = q;
            let mut qm = q;
            qp[i] += h;
            qm[i] -= h;
            let fd = (m.kinematics(qp, [0.0; 2]).unwrap().x[i]
                - m.kinematics(qm, [0.0; 2]).unwrap().x[i])
                / (2.0 * h);
            assert!((fd - k.j[i]).abs() < 1e-7, "{i}: {fd} vs {}", k.j[i]);
        }
        let moved = m.kinematics([0.1, -1.2], [0.0; 2]).unwrap();
        assert!((moved.x[1] - k.x[1]).abs() < 1e-12);
        assert!(k.j[0] > 0.0 && k.j[1] < 0.0);
    }
}
