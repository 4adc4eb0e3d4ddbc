//! Seed 000: what the controllers of the `excavator000` plant share — the nominal model (the
//! same `hydraulics` functions the plant integrates, with the plant's default parameters), the
//! orifice inversion from commanded chamber flows to valve openings, the RBF network and the
//! time-varying secant barrier of eqs. (17)-(18).
//!
//! **Nominal model.** [`Nominal::plant_defaults`] builds the arm (`hydraulics::arm`), the
//! hinges (`hydraulics::hinge`), the cylinders (`hydraulics::cylinder`) and the metering valves
//! (`hydraulics::valve`) from the numbers the plant declares as its defaults (a test checks
//! they are equal to `fmu_plant::excavator000::Params` at its start values). The controller
//! therefore computes `M(q)`, `C(q, q̇) q̇`, `G(q)`, `J_ha(q)`, the strokes and the chamber
//! volumes with exactly the plant's code; what it does not know is what the plant adds on top
//! (eq. (56)'s 5 % uncertainty, eq. (57)'s disturbances, the valve lag, the end stops).
//!
//! **Orifice inversion** ([`opening`]): the plant's valve passes
//! `Q = k s sqrt(P_s − P)` (s > 0) or `k s sqrt(P − P_t)` (s < 0) into a chamber
//! (`hydraulics::valve::MeteringValve::flow`). Given the flow a controller wants into a chamber
//! and the measured chamber pressure, the opening is `s = Q / (k sqrt(ΔP))` with the same
//! regularised root; it is clamped to `[−1, 1]` and the clamp is reported (`saturated`), so a
//! flow the valve cannot pass at the present pressure drop is not silently pretended. With no
//! drop left (`P ≥ P_s` for an inflow) the opening is full and flagged.

use hydraulics::arm::{Arm, Link};
use hydraulics::cylinder::Cylinder;
use hydraulics::hinge::{Anchor, Direct, FourBar, Mount};
use hydraulics::orifice::reg_sqrt;
use hydraulics::valve::MeteringValve;
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Names of the joints.
pub const JOINTS: [&str; 3] = ["boom", "stick", "bucket"];

/// The nominal plant a controller designs with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    pub arm: Arm<3>,
    pub b_joint: [f64; 3],
    pub cyl: [Cylinder; 3],
    pub mount: [Mount; 3],
    pub valve: [MeteringValve; 3],
    pub beta: f64,
    pub p_supply: f64,
    pub p_tank: f64,
}

/// The nominal quantities at one state.
#[derive(Debug, Clone, Copy)]
pub struct State {
    /// Inertia matrix `M(q)` (kg m²).
    pub m: SMatrix<f64, 3, 3>,
    /// `C(q, q̇) q̇ + B q̇ + G(q)` (the paper's `N1`, N m).
    pub n1: SVector<f64, 3>,
    /// `J_ha` diagonal (each cylinder drives one joint) (m/rad).
    pub jac: [f64; 3],
    /// Strokes `x_ha` (m) and their rates (m/s).
    pub x: [f64; 3],
    pub x_dot: [f64; 3],
    /// Chamber volumes (m³).
    pub v1: [f64; 3],
    pub v2: [f64; 3],
}

impl Nominal {
    /// The plant's default parameters (fmu-plant/src/excavator000.rs; Table 1 and the
    /// hinge geometry proposed in the plant's module docs where Table 1 gives none).
    pub fn plant_defaults() -> Nominal {
        let link = |length: f64, mass: f64, inertia: f64| Link {
            length,
            mass,
            inertia,
            com: [0.5 * length, 0.0],
        };
        let cyl = |retracted_length: f64, stroke: f64| Cylinder {
            a1: 8.6e-3,
            a2: 4.8e-3,
            retracted_length,
            stroke,
            dead1: 3e-4,
            dead2: 3e-4,
        };
        let valve = MeteringValve {
            k: MeteringValve::gain(2.5e-3, 3.5e6),
            dp_transition: 1e5,
            supply_check: true,
        };
        Nominal {
            arm: Arm {
                links: [
                    link(4.24, 762.0, 1336.0),
                    link(3.09, 1621.0, 2052.0),
                    link(1.34, 344.0, 83.0),
                ],
                gravity: 9.81,
            },
            b_joint: [15.0; 3],
            cyl: [cyl(1.478, 0.745), cyl(1.912, 1.387), cyl(1.676, 0.774)],
            mount: [
                Mount::Direct(Direct {
                    base: Anchor {
                        body: 0,
                        point: [0.488, -0.432],
                    },
                    rod: Anchor {
                        body: 1,
                        point: [1.700, 0.704],
                    },
                }),
                Mount::Direct(Direct {
                    base: Anchor {
                        body: 1,
                        point: [1.796, 1.125],
                    },
                    rod: Anchor {
                        body: 2,
                        point: [-0.778, 0.184],
                    },
                }),
                Mount::FourBar(FourBar {
                    joint: 3,
                    cylinder_base: [0.3715, 0.5851],
                    rocker_pivot: [2.3561, 0.1006],
                    rocker_length: 0.7028,
                    coupler_length: 0.6951,
                    output_pin: [-0.4806, 0.3365],
                    pin_left: true,
                }),
            ],
            valve: [valve; 3],
            beta: 1e9,
            p_supply: 31.5e6,
            p_tank: 0.0,
        }
    }

    /// `M`, `N1`, `J_ha`, strokes and volumes at `(q, q̇)`.
    pub fn state(&self, q: [f64; 3], qd: [f64; 3]) -> Result<State, String> {
        let qv = SVector::<f64, 3>::from(q);
        let qdv = SVector::<f64, 3>::from(qd);
        let pose = self.arm.pose(&qv);
        let m = self.arm.mass_matrix(&pose);
        let b = SVector::<f64, 3>::from(self.b_joint);
        let n1 = self.arm.velocity_torques(&pose, &qdv)
            + b.component_mul(&qdv)
            + self.arm.gravity_torques(&pose);
        let mut s = State {
            m,
            n1,
            jac: [0.0; 3],
            x: [0.0; 3],
            x_dot: [0.0; 3],
            v1: [0.0; 3],
            v2: [0.0; 3],
        };
        for (i, name) in JOINTS.iter().enumerate() {
            let st = self.mount[i]
                .stroke(&pose)
                .map_err(|e| format!("{name} cylinder: {e}"))?;
            s.jac[i] = st.jacobian[i];
            s.x[i] = self.cyl[i].position(st.length);
            s.x_dot[i] = st.jacobian.dot(&qdv);
            let (v1, v2) = self.cyl[i].volumes(s.x[i]);
            s.v1[i] = v1;
            s.v2[i] = v2;
        }
        Ok(s)
    }
}

/// The opening `s ∈ [−1, 1]` of `valve` that passes `q_in` (m³/s, into the chamber) at the
/// measured chamber pressure `p`, and whether it had to be clamped (see the module docs).
pub fn opening(
    valve: &MeteringValve,
    q_in: f64,
    p: f64,
    p_supply: f64,
    p_tank: f64,
) -> (f64, bool) {
    if q_in == 0.0 || !q_in.is_finite() {
        return (0.0, !q_in.is_finite());
    }
    let root = if q_in > 0.0 {
        reg_sqrt(p_supply - p, valve.dp_transition)
    } else {
        reg_sqrt(p - p_tank, valve.dp_transition)
    };
    let full = q_in.signum();
    if root <= 1e-9 {
        return (full, true);
    }
    let s = q_in / (valve.k * root);
    if s.abs() > 1.0 {
        (full, true)
    } else {
        (s, false)
    }
}

/// Number of RBF nodes.
pub const NODES: usize = 32;

/// A scalar-input Gaussian RBF network `Ŵᵀφ(x) + ε̂` (eqs. (15), (16)) with its adaptive
/// weights; the centres are spread evenly over `[lo, hi]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rbf {
    pub w: [f64; NODES],
    pub eps: f64,
}

/// The fixed layer of an [`Rbf`]: centres and width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RbfLayer {
    pub lo: f64,
    pub hi: f64,
    /// Width σ of eq. (16) (the input's unit).
    pub width: f64,
}

impl RbfLayer {
    /// `φ(x)`.
    pub fn phi(&self, x: f64) -> [f64; NODES] {
        let mut p = [0.0; NODES];
        let step = (self.hi - self.lo) / (NODES - 1) as f64;
        for (k, pk) in p.iter_mut().enumerate() {
            let d = (x - (self.lo + k as f64 * step)) / self.width;
            *pk = (-d * d).exp();
        }
        p
    }
}

impl Rbf {
    pub fn new(w0: f64, eps0: f64) -> Rbf {
        Rbf {
            w: [w0; NODES],
            eps: eps0,
        }
    }

    pub fn output(&self, phi: &[f64; NODES]) -> f64 {
        self.w.iter().zip(phi).map(|(w, p)| w * p).sum::<f64>() + self.eps
    }

    /// Eqs. (33)-(34) / (42)-(43) over `dt` (forward Euler):
    /// `Ŵ̇ = η_w drive φ − σ_w Ŵ`, `ε̂̇ = η_ε drive − σ_ε ε̂`, `drive = π sec tan / 2F`,
    /// projected onto `|Ŵ_k| ≤ w_max`, `|ε̂| ≤ eps_max` (not in the paper: near a bound
    /// `sec tan` grows without limit and one 1 ms Euler step of η_ε = 200 would move ε̂ by
    /// hundreds).
    pub fn update(&mut self, phi: &[f64; NODES], drive: f64, g: &RbfGains, dt: f64) {
        for (w, p) in self.w.iter_mut().zip(phi) {
            *w = (*w + dt * (g.eta_w * drive * p - g.sigma_w * *w)).clamp(-g.w_max, g.w_max);
        }
        self.eps = (self.eps + dt * (g.eta_eps * drive - g.sigma_eps * self.eps))
            .clamp(-g.eps_max, g.eps_max);
    }
}

/// Adaptation gains of an [`Rbf`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RbfGains {
    pub eta_w: f64,
    pub eta_eps: f64,
    pub sigma_w: f64,
    pub sigma_eps: f64,
    /// Projection bounds of the weights and of the bias estimate.
    pub w_max: f64,
    pub eps_max: f64,
}

/// A time-varying boundary `F(t) = (F0 − F∞) e^(−n t) + F∞` (eq. (18)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boundary {
    pub f0: f64,
    pub f_inf: f64,
    pub n: f64,
}

impl Boundary {
    pub fn value(&self, t: f64) -> f64 {
        (self.f0 - self.f_inf) * (-self.n * t).exp() + self.f_inf
    }
    pub fn rate(&self, t: f64) -> f64 {
        -self.n * (self.f0 - self.f_inf) * (-self.n * t).exp()
    }
}

/// Largest `|π e / 2F|` the barrier is evaluated at (`|e| ≥ F` is evaluated at `±0.99 F`).
pub const X_MAX: f64 = 0.99 * PI / 2.0;

/// The secant barrier of one error: `x = π e / 2F` (clamped), `sec x`, `tan x`, and whether
/// the error was at or beyond its bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Secant {
    pub x: f64,
    pub sec: f64,
    pub tan: f64,
    pub outside: bool,
}

impl Secant {
    pub fn new(e: f64, f: f64) -> Secant {
        let raw = PI * e / (2.0 * f);
        let outside = raw.is_nan() || raw.abs() >= X_MAX;
        let x = if raw.is_nan() {
            0.0
        } else {
            raw.clamp(-X_MAX, X_MAX)
        };
        Secant {
            x,
            sec: 1.0 / x.cos(),
            tan: x.tan(),
            outside,
        }
    }

    /// `(sec^γ − 1)/tan`, with its limit `γ x / 2` near 0 (Lemma 2).
    pub fn ratio(&self, gamma: f64) -> f64 {
        if self.x.abs() < 1e-4 {
            gamma * self.x / 2.0
        } else {
            (self.sec.powf(gamma) - 1.0) / self.tan
        }
    }

    /// The fixed-time stabilising term of eqs. (27), (31), (40):
    /// `2F/(π sec) [k1 (sec^γ1 − 1)/tan + k2 (sec^γ2 − 1)/tan]` (the error's unit per s).
    pub fn stabiliser(&self, f: f64, k1: f64, k2: f64, g1: f64, g2: f64) -> f64 {
        2.0 * f / (PI * self.sec) * (k1 * self.ratio(g1) + k2 * self.ratio(g2))
    }

    /// `π sec tan / 2F`, the weight every adaptive law and cross term carries.
    pub fn drive(&self, f: f64) -> f64 {
        PI * self.sec * self.tan / (2.0 * f)
    }

    /// `e / tan(π e / 2F)` with its limit `2F/π` at `e = 0` (evaluated on the clamped `x`).
    pub fn e_over_tan(&self, f: f64) -> f64 {
        if self.x.abs() < 1e-6 {
            2.0 * f / PI
        } else {
            2.0 * f * self.x / (PI * self.tan)
        }
    }
}

/// The error-shaping law of a seed-000 controller: the paper's TSBLF, its TLBLF comparison
/// (eqs. (61)-(63)) and its SMC comparison (eqs. (58)-(60)). Each is a Lyapunov function
/// `V(e, F)` per error; what the controller needs of it is its slope `b = ∂V/∂e` (the weight of
/// every adaptive law and cross term) and the stabilising term of the virtual controls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// `V = sec(π e / 2F) − 1`: `b = π sec tan / 2F`, stabiliser of eqs. (27), (31), (40).
    Secant,
    /// `V = ½ ln(F² / (F² − e²))`: `b = e / (F² − e²)`, stabiliser `k e` (eq. (61)).
    Log,
    /// `V = e² / 2`, no bound: `b = e`, stabiliser `k e`, no `Ḟ/F` term (eq. (58)).
    Plain,
}

/// One error under a [`Law`]: the (clamped) error, its bound and whether it was at or beyond
/// the bound (the barrier laws evaluate `|e| ≥ F` at `±0.99 F`, see [`X_MAX`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Barrier {
    pub law: Law,
    /// The error as evaluated (clamped to the bound for the barrier laws).
    pub e: f64,
    pub f: f64,
    pub outside: bool,
    /// The secant terms (used by [`Law::Secant`]).
    pub sec: Secant,
}

impl Barrier {
    pub fn new(law: Law, e: f64, f: f64) -> Barrier {
        let sec = Secant::new(e, f);
        let outside = match law {
            Law::Plain => !e.is_finite(),
            _ => sec.outside,
        };
        let e_eval = match law {
            Law::Plain => e,
            _ => 2.0 * f * sec.x / PI,
        };
        Barrier {
            law,
            e: e_eval,
            f,
            outside,
            sec,
        }
    }

    /// The stabilising term subtracted in the virtual controls: the secant law's fixed-time
    /// term with `k1, k2, γ1, γ2`, or `k_lin e` for the others.
    pub fn stabiliser(&self, k1: f64, k2: f64, g1: f64, g2: f64, k_lin: f64) -> f64 {
        match self.law {
            Law::Secant => self.sec.stabiliser(self.f, k1, k2, g1, g2),
            Law::Log | Law::Plain => k_lin * self.e,
        }
    }

    /// The time-varying-bound term `(Ḟ/F) e` of eqs. (27), (31), (40), (61); 0 for the plain
    /// law, which has no bound.
    pub fn bound_rate_term(&self, f_rate: f64) -> f64 {
        match self.law {
            Law::Plain => 0.0,
            _ => f_rate / self.f * self.e,
        }
    }

    /// `b = ∂V/∂e`.
    pub fn drive(&self) -> f64 {
        match self.law {
            Law::Secant => self.sec.drive(self.f),
            Law::Log => self.e / (self.f * self.f - self.e * self.e),
            Law::Plain => self.e,
        }
    }

    /// `e / b`, finite at `e = 0`: the factor of the cross term `−b_prev e / b` that the next
    /// step cancels.
    pub fn e_over_drive(&self) -> f64 {
        match self.law {
            Law::Secant => 2.0 * self.f / (PI * self.sec.sec) * self.sec.e_over_tan(self.f),
            Law::Log => self.f * self.f - self.e * self.e,
            Law::Plain => 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_core::Values;
    use fmu_plant::excavator000::{Params, V};

    /// The nominal model is the plant at its start values, piece by piece.
    #[test]
    fn nominal_is_the_plant_default() {
        let p = Params::read(&Values::<V>::start());
        let n = Nominal::plant_defaults();
        assert_eq!(n.arm, p.arm);
        assert_eq!(n.cyl, p.cyl);
        assert_eq!(n.mount, p.mount);
        assert_eq!(n.valve, p.valve);
        assert_eq!(n.b_joint, [p.b_joint[0], p.b_joint[1], p.b_joint[2]]);
        assert_eq!(
            (n.beta, n.p_supply, n.p_tank),
            (p.beta, p.p_supply, p.p_tank)
        );
        // J_ha is diagonal: each cylinder moves one joint.
        let q = SVector::<f64, 3>::new(0.5, -1.25, -0.19);
        let (jac, _) = p.jacobian(&q).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                if i != j {
                    assert!(jac[(i, j)].abs() < 1e-12, "J[{i}][{j}] = {}", jac[(i, j)]);
                }
            }
        }
        let s = n.state([0.5, -1.25, -0.19], [0.0; 3]).unwrap();
        for i in 0..3 {
            assert!((s.jac[i] - jac[(i, i)]).abs() < 1e-12);
        }
    }

    #[test]
    fn opening_inverts_the_valve() {
        let n = Nominal::plant_defaults();
        let v = &n.valve[0];
        for (q, p) in [(1e-3, 10e6), (-1e-3, 10e6), (2e-4, 30e6), (-5e-5, 1e6)] {
            let (s, sat) = opening(v, q, p, n.p_supply, n.p_tank);
            assert!(!sat);
            let back = v.flow(s, p, n.p_supply, n.p_tank);
            assert!(
                (back - q).abs() < 1e-12 * q.abs().max(1e-9),
                "{q} {p} {back}"
            );
        }
        // More than the valve passes: full opening, flagged.
        assert_eq!(opening(v, 1e-2, 10e6, n.p_supply, n.p_tank), (1.0, true));
        assert_eq!(opening(v, 1e-4, 32e6, n.p_supply, n.p_tank), (1.0, true));
        assert_eq!(opening(v, -1e-2, 10e6, n.p_supply, n.p_tank), (-1.0, true));
    }

    #[test]
    fn barrier_laws_are_consistent() {
        for law in [Law::Secant, Law::Log, Law::Plain] {
            for (e, f) in [(0.003, 0.01), (-0.05, 0.1), (0.5, 1.1)] {
                let b = Barrier::new(law, e, f);
                assert!(!b.outside);
                // e / b times b is e.
                assert!(
                    (b.e_over_drive() * b.drive() - e).abs() < 1e-12 * f,
                    "{law:?}"
                );
                // Every stabiliser opposes the error; at small errors the three agree to first
                // order when k_lin = (k1 g1 + k2 g2) / 2.
                assert!(b.stabiliser(9.0, 11.0, 0.8, 2.0, 14.6) * e > 0.0);
            }
            let small = Barrier::new(law, 1e-6, 0.1);
            let s = small.stabiliser(9.0, 11.0, 0.8, 2.0, 14.6);
            assert!((s / 1e-6 - 14.6).abs() < 1e-3, "{law:?}: {s}");
            assert!(Barrier::new(law, 0.0, 0.1).e_over_drive().is_finite());
        }
        // Only the barrier laws clamp and flag an error beyond its bound.
        assert!(Barrier::new(Law::Secant, 0.2, 0.1).outside);
        assert!(Barrier::new(Law::Log, 0.2, 0.1).outside);
        let plain = Barrier::new(Law::Plain, 0.2, 0.1);
        assert!(!plain.outside && plain.e == 0.2);
        assert_eq!(plain.bound_rate_term(-1.0), 0.0);
    }

    #[test]
    fn secant_limits() {
        let s = Secant::new(1e-9, 0.1);
        assert!((s.e_over_tan(0.1) - 0.2 / PI).abs() < 1e-12);
        assert!((s.ratio(2.0) - 2.0 * s.x / 2.0).abs() < 1e-15);
        let s = Secant::new(0.2, 0.1);
        assert!(s.outside && s.sec.is_finite());
        let b = Boundary {
            f0: 0.11,
            f_inf: 0.01,
            n: 0.8,
        };
        assert!((b.value(0.0) - 0.11).abs() < 1e-15);
        assert!((b.rate(0.0) + 0.08).abs() < 1e-15);
    }

    /// Seed 000's Lemma 1 states sec^γ − 1 > (sec − 1)^γ for 0 < γ < 1, and the fixed-time
    /// bound (48)-(50) rests on it. It is false for every sec > 1: a concave power is
    /// subadditive, s^γ ≤ (s − 1)^γ + 1, strictly for s > 1. Checked here on the secants the
    /// barrier produces (x = πe/2F from 0.001 to the clamp) at the project's γ1 = 0.8 and
    /// across (0, 1); the reverse inequality holds at every point, by a margin that is not a
    /// rounding effect (docs/seed000.md).
    #[test]
    fn lemma_1_of_seed_000_is_false_for_every_secant_above_one() {
        let mut checked = 0;
        for gamma in [0.05, 0.2, 0.5, 0.8, 0.95] {
            for k in 1..=1000 {
                let x = X_MAX * f64::from(k) / 1000.0;
                let s = Secant::new(2.0 * x / PI, 1.0);
                assert!(s.sec > 1.0);
                let lhs = s.sec.powf(gamma) - 1.0;
                let rhs = (s.sec - 1.0).powf(gamma);
                // The lemma's claim lhs > rhs fails, with room to spare.
                assert!(
                    lhs < rhs * (1.0 - 1e-6),
                    "gamma {gamma}, x {x}: {lhs} vs {rhs}"
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 5000);
        // One point in numbers: e = F/2 (x = π/4, sec = √2) at γ1 = 0.8.
        let s = Secant::new(0.5, 1.0);
        let (lhs, rhs) = (s.sec.powf(0.8) - 1.0, (s.sec - 1.0).powf(0.8));
        assert!(
            (lhs - 0.3195).abs() < 1e-3 && (rhs - 0.4941).abs() < 1e-3,
            "{lhs} {rhs}"
        );
    }
}
