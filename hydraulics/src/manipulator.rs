//! A two-joint manipulator (seed 001): a planar three-link arm ([`crate::arm`]) with its third
//! joint locked, each free joint driven by one direct-mounted differential cylinder
//! ([`crate::hinge`], [`crate::cylinder`]) on a four-edge proportional valve ([`crate::valve`])
//! with the flow law of seed 001, eq. (5):
//!
//! ```text
//! Q1 = k_v u [s(u) √(Ps − P1) + s(−u) √(P1 − Pr)]     (into the cap side)
//! Q2 = k_v u [s(u) √(P2 − Pr) + s(−u) √(Ps − P2)]     (out of the rod side)
//! ```
//!
//! The plant `manip001` and the controllers' nominal models are both built from it, so the
//! geometry and the flow law exist once.

use crate::arm::{Arm, TwoJoint};
use crate::cylinder::Cylinder;
use crate::hinge::Direct;
use crate::saturate;
use crate::valve::MeteringValve;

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
    use crate::arm::Link;
    use crate::hinge::Anchor;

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
