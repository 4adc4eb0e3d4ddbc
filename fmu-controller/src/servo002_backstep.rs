//! The adaptive backstepping shared by the seed-002 BLBAC ([`crate::servo002_blbac`]) and AC
//! ([`crate::servo002_ac`]): the nominal model, the three backstepping steps with the tuning-
//! function adaptation law, the sampling, and the FMU plumbing. The two controllers differ only
//! in the error shaping ([`Shaping`]: time-varying asymmetric barrier or quadratic) and in which
//! part of the model they adapt ([`Regressor`]).
//!
//! ```text
//! model   ẋ1 = x2                                         x = [y, ẏ, P_L]  (m, m/s, Pa)
//!         ẋ2 = f2(x) + g2 x3 + ω2(x)ᵀθ                    f2 = −(K x1 + B x2)/m,  g2 = A/m
//!         ẋ3 = f3(x) + g3(x3, u) u + ω3(x)ᵀθ              f3 = −(4βe/V_t)(A x2 + C_t x3)
//!                                                        g3 = (4βe k/V_t) √(P_s − sign(u) x3)
//! errors  z1 = x1 − x_d,  z2 = x2 − α1,  z3 = x3 − α2
//! Lyapunov V = W1(z1, t) + W2(z2) + W3(z3) + ½ θ̃ᵀ Γ⁻¹ θ̃,   θ̃ = θ̂ − θ,  G_i = ∂W_i/∂z_i
//! step 1  α1 = ẋ_d − c1(t) z1 + Φ1
//! step 2  α2 = [−f2 − ω2ᵀθ̂ + α̇1 − c2 z2 + Φ2 + Y12] / g2
//! step 3  u  = [−f3 − ω3ᵀθ̂ + α̇2 − c3 z3 + Y23] / g3
//! law     dθ̂/dt = Γ τ3,   τ3 = G2 ω2 + G3 (ω3 − ∂α2/∂x2 ω2)
//! ```
//!
//! `f2, g2, f3, g3` use the nominal parameters (controller parameters named as the plant's, with
//! the plant's defaults); `θ` is the uncertain part the regressor describes. `α̇1` is the exact
//! time derivative of `α1` (it depends on `x2`, measured, and on the reference); `α̇2` is its
//! derivative along the *estimated* flow (`ẋ2` with `θ̂`, `dθ̂/dt` the law itself), and the
//! remainder `∂α2/∂x2 ω2ᵀθ̃` is what the `−G3 ∂α2/∂x2 ω2` part of `τ3` cancels. Both derivatives
//! are computed by forward-mode automatic differentiation ([`crate::dual`]) of the functions
//! that compute `α1` and `α2`, with the reference derivatives up to `x⃛_d` (an input of the
//! interface) and the barrier functions' derivatives up to the third as the ε-parts. With the
//! gains `c_i > 0` and the cross terms cancelled (`Φ`, `Y`: by Young's inequality for the
//! barrier, exactly for the quadratic shaping; see the two controllers' documentation) this
//! gives `dV/dt ≤ −Σ k_i (...) ≤ 0` in continuous time.
//!
//! The adaptation is projected onto a box `|θ̂_i| ≤ θ_i,max` (a parameter): the paper's law
//! (36) has none, but a clamped estimate keeps `θ̃ᵀΓ⁻¹(Proj(Γτ) − Γτ) ≤ 0`, so the Lyapunov
//! argument survives, and it keeps a sampled, saturated loop from drifting its estimate away.
//!
//! Sampling and timing are those of the PID ([`crate::sampling`]): the command is computed in
//! `step(t, h)` from the inputs at `t` and held until the next sample; the estimate is
//! integrated by forward Euler, the rate of one sample over the time until the next.
//!
//! # Discretisation
//!
//! The paper's law is continuous. Evaluated at the sample and held for 1 ms it fails on this
//! plant: `f3` cancels the ram flow `(4βe A/V_t) ẏ` (1.25e10 Pa/s per m/s) and the leakage `λ x3`
//! (`λ = 4βe C_t/V_t = 400 1/s`) with values up to one hold interval old, which acts as a
//! pressure leak of about `ω_h² T/2 ≈ 10 1/s`, as large as the paper's gains: measured on the
//! sine, max |e| = 12 mm for the BLBAC and 160 mm for the AC (0.11 mm and 4 mm at T = 10 µs).
//! The held command is therefore chosen so that the nominal model follows the continuous
//! design over the hold interval `T` (= ts, or the step when that is longer):
//!
//! 1. the law is evaluated at the middle, `t + T/2`: the reference there by its Taylor series
//!    (to the fourth derivative, [`SnapEstimate`]: holding the jerk instead is an O(T) error in
//!    `α̇2`, see [`crate::servo002_ac`]; both controllers use the estimate), the state by the
//!    nominal model's exact response under the previous pass's command (two passes; the first
//!    uses the law at the measured state);
//! 2. the command brings the nominal pressure, integrated exactly over `T` with the linear part
//!    of the model (x1, x2, x3 coupled by friction, spring, ram flow and leakage: a matrix
//!    exponential, `Zoh`), to `x3 + T·ẋ3*`, `ẋ3*` the pressure rate the law asks for at the
//!    middle;
//! 3. the valve root `√(P_s − sign(u) x3)` is averaged along the predicted pressure path
//!    (Simpson);
//! 4. with `t_delay > 0` (a master that hands u to the plant one step late, as libcosim's
//!    Jacobi coupling does: t_delay = h) the state is first predicted over `t_delay` under the
//!    command still held, and the interval starts there. Measured on the sine with a Jacobi
//!    loop: BLBAC max |e| 17 mm with t_delay = 0, 0.35 mm with t_delay = h.
//!
//! As `T → 0` this is the continuous law. The outputs of the shared steps (`z1`, `z2`, `z3`,
//! `alpha1`, `alpha2`, the barrier) are the law's values at that middle point. Measured with
//! the paper's gains on the servo002 plant at T = 1 ms (max |e|, sine / multi-sine x 0.1):
//! BLBAC 0.14 / 0.17 mm, AC 3.1 / 0.91 mm (6.9 / 22 mm with the jerk held; BLBAC 0.15 /
//! 0.19 mm): the AC's 2-3 1/s loops correct errors so slowly that the second-order residual of
//! the interval still moves the position by millimetres on the sine.
//!
//! Numerical guards (none in the paper, all documented in the controllers' descriptions): the
//! inputs are limited to ±[`INPUT_LIMIT`] before use, so that no product of them overflows; the
//! valve root's argument is kept at least [`DP_MIN_FRACTION`] of `P_s`; a barrier argument
//! `ξ = z / k` is clamped to ±[`XI_MAX`] and a barrier width to at least [`WIDTH_MIN`] (the
//! controller leaves its barrier: an event, and the command it gives is the one at the clamp,
//! finite and pushing back); a command that is still not finite discards the step.

use crate::dual::{Dual, Scalar};
use crate::sampling::SampleClock;
use crate::servo::{report_saturation, saturation_side, ServoInputs, ServoVars};
use fmu_core::{Ctx, StepError, Values};
use hydraulics::{saturate, sign};
use serde::{Deserialize, Serialize};

/// Smallest valve-root argument `P_s − sign(u) P_L`, as a fraction of `P_s`: near zero the
/// valve has no authority and `1/g3` would be unbounded.
pub const DP_MIN_FRACTION: f64 = 0.01;
/// Largest `|ξ| = |z/k|` a barrier is evaluated at; beyond it `ξ` is held there.
pub const XI_MAX: f64 = 0.99;
/// Smallest barrier width of z1 (m): the reference closer than this to (or beyond) a
/// constraint makes the barrier infeasible; the width is held here.
pub const WIDTH_MIN: f64 = 1e-4;
/// Inputs beyond ± this value (in their SI unit) are limited to it before use.
pub const INPUT_LIMIT: f64 = 1e9;

/// The nominal model the controller computes with (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// Moving mass m (kg).
    pub m: f64,
    /// Ram area A (m2).
    pub area: f64,
    /// Viscous friction B (N.s/m).
    pub b: f64,
    /// Load spring K (N/m).
    pub k_spring: f64,
    /// Total actuator volume V_t (m3).
    pub v_t: f64,
    /// Bulk modulus βe (Pa).
    pub beta_e: f64,
    /// Leakage C_t (m3/(s.Pa)).
    pub c_t: f64,
    /// Valve gain k (m3/(s.V.Pa^0.5)).
    pub k_v: f64,
    /// Supply pressure P_s (Pa).
    pub p_s: f64,
}

impl Nominal {
    /// Reads the nominal parameters of any backstepping controller.
    pub fn read<V: BackstepVars>(v: &Values<V>) -> Nominal {
        Nominal {
            m: v.real(V::M),
            area: v.real(V::AREA),
            b: v.real(V::B_VISC),
            k_spring: v.real(V::K_SPRING),
            v_t: v.real(V::V_T),
            beta_e: v.real(V::BETA_E),
            c_t: v.real(V::C_T),
            k_v: v.real(V::K_VALVE),
            p_s: v.real(V::P_S),
        }
    }
    /// `g2 = A/m` (m/(s2.Pa)).
    pub fn g2(&self) -> f64 {
        self.area / self.m
    }
    /// `f2 = −(K x1 + B x2)/m` (m/s2).
    pub fn f2<S: Scalar>(&self, x1: S, x2: S) -> S {
        x1 * (-self.k_spring / self.m) + x2 * (-self.b / self.m)
    }
    /// The acceleration of eq. (1) without the disturbance, `f2 + g2 x3` (m/s2).
    pub fn acceleration(&self, x1: f64, x2: f64, x3: f64) -> f64 {
        self.f2(x1, x2) + self.g2() * x3
    }
    /// `f3 = −(4βe/V_t)(A x2 + C_t x3)` (Pa/s).
    pub fn f3(&self, x2: f64, x3: f64) -> f64 {
        -4.0 * self.beta_e / self.v_t * (self.area * x2 + self.c_t * x3)
    }
    /// `g3 = (4βe k/V_t) √(P_s − dir·x3)` (Pa/(s.V)) for a command of sign `dir`, the root's
    /// argument kept at least `DP_MIN_FRACTION·P_s`.
    pub fn g3(&self, x3: f64, dir: f64) -> f64 {
        let dp = (self.p_s - dir * x3).max(DP_MIN_FRACTION * self.p_s);
        4.0 * self.beta_e * self.k_v / self.v_t * dp.sqrt()
    }
}

/// A constraint function `k_c(t) = a + b sin(ω t)` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid {
    pub a: f64,
    pub b: f64,
    pub omega: f64,
}

impl Sinusoid {
    /// The value and its first three time derivatives at `t`.
    pub fn jet(&self, t: f64) -> [f64; 4] {
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        [
            self.a + self.b * s,
            self.b * w * c,
            -self.b * w * w * s,
            -self.b * w * w * w * c,
        ]
    }
    pub fn value(&self, t: f64) -> f64 {
        self.a + self.b * (self.omega * t).sin()
    }
}

/// The barrier design of the BLBAC: log-type TABLFs `W_i = (1/2p) log(1/(1 − ξ_i^2p))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Barrier {
    /// The exponent p (a positive integer).
    pub p: i32,
    /// β1, β2, β3 of eq. (13) (1/s2).
    pub beta: [f64; 3],
    /// Half-width of the constant symmetric barrier of z2 (m/s).
    pub width2: f64,
    /// Half-width of the constant symmetric barrier of z3 (Pa).
    pub width3: f64,
    /// The position constraint `k_c^l(t) < x1 < k_c^u(t)`.
    pub lower: Sinusoid,
    pub upper: Sinusoid,
}

/// How the errors enter the Lyapunov function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shaping {
    /// Time-varying asymmetric barrier on z1, constant symmetric barriers on z2, z3.
    Barrier(Barrier),
    /// `V = ½ (z1²/s² + z2² + g2² s² z3²)`, with `s` = 1 second: the AC's `½ Σ e_i²` with
    /// `e3 = g2 z3` the acceleration error.
    Quadratic,
}

/// The uncertain part of the model: `ω2ᵀθ` in `ẋ2`, `ω3ᵀθ` in `ẋ3`.
pub trait Regressor<const N: usize>: Clone {
    /// `ω2(x1, x2)`; generic because `α2` contains it and is differentiated.
    fn omega2<S: Scalar>(&self, x1: S, x2: S) -> [S; N];
    /// `ω3(x)`.
    fn omega3(&self, nominal: &Nominal, x1: f64, x2: f64, x3: f64) -> [f64; N];
}

/// Everything a backstepping controller computes with, read from its parameters.
#[derive(Debug, Clone)]
pub struct Config<const N: usize, R> {
    pub nominal: Nominal,
    pub shaping: Shaping,
    /// The step gains k1, k2, k3 (1/s): the AC's k03, k02, k01.
    pub gains: [f64; 3],
    /// The diagonal of Γ.
    pub gamma: [f64; N],
    /// Projection bounds |θ̂_i| ≤ theta_max_i.
    pub theta_max: [f64; N],
    pub regressor: R,
    /// Sample time (s); 0 = every communication point.
    pub ts: f64,
    pub u_min: f64,
    pub u_max: f64,
    /// Time from a sample to the start of its command's application by the plant (s).
    pub t_delay: f64,
    /// The reference's fourth derivative (m/s4) the sampled law extrapolates the reference
    /// with (module documentation, "Discretisation"); 0 holds the jerk. Not an input of the
    /// interface: the AC estimates it from successive x_d_dddot, the BLBAC leaves it at 0
    /// (`config` sets 0).
    pub snap: f64,
}

/// What step 1 gives.
#[derive(Debug, Clone, Copy)]
struct Step1<S> {
    z1: S,
    alpha1: S,
    /// The barrier width on z1's side (m); 1 for the quadratic shaping.
    width: S,
    /// ξ1 as evaluated (clamped).
    xi: S,
    /// 1/(1 − ξ1^2p); 1 for the quadratic shaping.
    nu: S,
    /// G1 = ∂W1/∂z1.
    grad: S,
    /// Whether z1 is strictly inside a feasible barrier.
    inside: bool,
}

/// What step 2 gives.
#[derive(Debug, Clone, Copy)]
struct Step2<S> {
    s1: Step1<f64>,
    alpha1_dot: S,
    z2: S,
    nu2: S,
    grad2: S,
    alpha2: S,
    inside: bool,
}

/// The signals α2 depends on: states, reference derivatives, barrier widths, estimate.
#[derive(Debug, Clone, Copy)]
struct Signals<S, const N: usize> {
    x1: S,
    x2: S,
    /// x_d, ẋ_d, ẍ_d.
    yd: [S; 3],
    /// k_a1 = x_d − k_c^l and its first two derivatives.
    ka: [S; 3],
    /// k_b1 = k_c^u − x_d and its first two derivatives.
    kb: [S; 3],
    theta: [S; N],
}

/// One sample's results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(bound(
    serialize = "[f64; N]: Serialize",
    deserialize = "[f64; N]: Deserialize<'de>"
))]
pub struct Computed<const N: usize> {
    /// Command before saturation (V).
    pub u_unsat: f64,
    /// Command (V).
    pub u: f64,
    /// z1 (m), z2 (m/s), z3 (Pa).
    pub z: [f64; 3],
    /// α1 (m/s), α2 (Pa).
    pub alpha: [f64; 2],
    /// dα1/dt (m/s2), exact; dα2/dt (Pa/s) along the estimated flow.
    pub alpha_dot: [f64; 2],
    /// The barrier value W1 = (1/2p) log(1/(1 − ξ1^2p)) (1); 0 for the quadratic shaping.
    pub barrier: f64,
    /// The estimate's rate dθ̂/dt at the sample.
    pub theta_dot: [f64; N],
    /// The load-pressure rate the law asks for, dx3/dt = α̇2 − c3 z3 + Y23 (Pa/s).
    pub rate: f64,
    /// Bit i set: z_(i+1) outside its barrier (bit 0 also when the barrier is infeasible).
    pub outside: u8,
}

impl<const N: usize> Computed<N> {
    fn zero() -> Computed<N> {
        Computed {
            u_unsat: 0.0,
            u: 0.0,
            z: [0.0; 3],
            alpha: [0.0; 2],
            alpha_dot: [0.0; 2],
            barrier: 0.0,
            theta_dot: [0.0; N],
            rate: 0.0,
            outside: 0,
        }
    }
    fn is_finite(&self) -> bool {
        self.u_unsat.is_finite()
            && self.z.iter().chain(&self.alpha).all(|x| x.is_finite())
            && self.theta_dot.iter().all(|x| x.is_finite())
    }
}

/// `ξ` held inside ±XI_MAX.
fn clamp_xi<S: Scalar>(xi: S) -> S {
    if xi.val() > XI_MAX {
        S::cst(XI_MAX)
    } else if xi.val() < -XI_MAX {
        S::cst(-XI_MAX)
    } else {
        xi
    }
}

/// A barrier width held at WIDTH_MIN or above.
fn floor_width<S: Scalar>(k: S) -> S {
    if k.val() >= WIDTH_MIN {
        k
    } else {
        S::cst(WIDTH_MIN)
    }
}

/// `(ν, G) = (1/(1 − ξ^2p), ν ξ^(2p−1)/k)` of a log barrier of width k at the clamped ξ.
fn barrier_terms<S: Scalar>(xi: S, width: S, p: i32) -> (S, S) {
    let nu = S::cst(1.0) / (S::cst(1.0) - xi.powi(2 * p));
    (nu, nu * xi.powi(2 * p - 1) / width)
}

/// `g3` averaged (Simpson) along the pressure path from `x` under the held valve rate `v` over
/// the interval of `full` (`half`: its first half): the valve root varies with x3.
fn mean_g3(n: &Nominal, half: &Zoh, full: &Zoh, x: [f64; 3], v: f64, d2: f64, dir: f64) -> f64 {
    let path = [x[2], half.state(x, v, d2)[2], full.state(x, v, d2)[2]];
    (n.g3(path[0], dir) + 4.0 * n.g3(path[1], dir) + n.g3(path[2], dir)) / 6.0
}

/// The reference `d` later by its Taylor series: to the jerk, and to the fourth derivative
/// The reference's fourth derivative for [`Config::snap`]: the backward difference of the
/// sampled jerk `x_d_dddot` over the last committed step (0 before the first step, and when it
/// is not finite). Holding the jerk over the hold interval instead makes the sampled law first
/// order in the sample time (an error of T^2/2 times x_d'''' / g2 in each interval's pressure
/// increment; see the module documentation).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SnapEstimate {
    /// Time (s) and x_d_dddot (m/s3) of the last committed step.
    last: Option<(f64, f64)>,
}

impl SnapEstimate {
    /// The estimate (m/s4) at `t` for the sampled jerk `jerk` (m/s3).
    pub fn at(&self, t: f64, jerk: f64) -> f64 {
        let jerk = saturate(jerk, -INPUT_LIMIT, INPUT_LIMIT);
        match self.last {
            Some((t_prev, j_prev)) if t > t_prev => {
                let s = (jerk - j_prev) / (t - t_prev);
                if s.is_finite() {
                    s
                } else {
                    0.0
                }
            }
            _ => 0.0,
        }
    }
    /// Records the jerk of a committed step.
    pub fn commit(&mut self, t: f64, jerk: f64) {
        self.last = Some((t, saturate(jerk, -INPUT_LIMIT, INPUT_LIMIT)));
    }
}

/// `snap` when that is not 0 (with 0, the jerk held: exactly the former series).
fn taylor(yd: &[f64; 4], d: f64, snap: f64) -> [f64; 4] {
    let held = [
        yd[0] + d * (yd[1] + d / 2.0 * (yd[2] + d / 3.0 * yd[3])),
        yd[1] + d * (yd[2] + d / 2.0 * yd[3]),
        yd[2] + d * yd[3],
        yd[3],
    ];
    if snap == 0.0 {
        return held;
    }
    let s = saturate(snap, -INPUT_LIMIT, INPUT_LIMIT);
    [
        held[0] + d * d * d * d / 24.0 * s,
        held[1] + d * d * d / 6.0 * s,
        held[2] + d * d / 2.0 * s,
        held[3] + d * s,
    ]
}

/// The exact zero-order-hold discretisation over `T` of the linear part of the nominal model,
/// `ẋ = M x + e2 d2 + e3 v` with `M = [[0, 1, 0], [−K/m, −B/m, A/m], [0, −4βeA/V_t, −λ]]`,
/// `λ = 4βe C_t/V_t`, `v = g3 u + ω3ᵀθ̂` the valve's pressure rate and `d2 = ω2ᵀθ̂`, both held:
/// `x(T) = Φ x(0) + γ2 d2 + γ3 v`.
#[derive(Debug, Clone, Copy)]
struct Zoh {
    phi: [[f64; 3]; 3],
    gamma2: [f64; 3],
    gamma3: [f64; 3],
}

impl Zoh {
    fn new(n: &Nominal, hold: f64) -> Zoh {
        // In the coordinates [x1, x2, g2 x3] (m, m/s, m/s2) the matrix is well scaled; the
        // augmented 5x5 exponential exp([[M, e2, e3], [0, 0, 0]] T) gives Φ and the γ's.
        let g2 = n.g2();
        let lambda = 4.0 * n.beta_e * n.c_t / n.v_t;
        let w2 = 4.0 * n.beta_e * n.area / n.v_t * g2;
        let mut a = [[0.0; 5]; 5];
        a[0][1] = 1.0;
        a[1][0] = -n.k_spring / n.m;
        a[1][1] = -n.b / n.m;
        a[1][2] = 1.0;
        a[2][1] = -w2;
        a[2][2] = -lambda;
        a[1][3] = 1.0;
        a[2][4] = g2;
        let e = expm5(&a, hold);
        let unscale = [1.0, 1.0, 1.0 / g2];
        let scale = [1.0, 1.0, g2];
        Zoh {
            phi: std::array::from_fn(|i| std::array::from_fn(|j| e[i][j] * unscale[i] * scale[j])),
            gamma2: std::array::from_fn(|i| e[i][3] * unscale[i]),
            gamma3: std::array::from_fn(|i| e[i][4] * unscale[i]),
        }
    }
    /// The state after the interval.
    fn state(&self, x: [f64; 3], v: f64, d2: f64) -> [f64; 3] {
        std::array::from_fn(|i| {
            (0..3).map(|j| self.phi[i][j] * x[j]).sum::<f64>()
                + self.gamma2[i] * d2
                + self.gamma3[i] * v
        })
    }
    /// The held valve rate `v` that brings x3 to `x3_end`.
    fn input_for(&self, x: [f64; 3], x3_end: f64, d2: f64) -> f64 {
        let free = self.state(x, 0.0, d2)[2];
        (x3_end - free) / self.gamma3[2]
    }
}

/// `exp(A t)` of a 5x5 matrix: scaling and squaring with a Taylor series.
fn expm5(a: &[[f64; 5]; 5], t: f64) -> [[f64; 5]; 5] {
    type M5 = [[f64; 5]; 5];
    let mul = |x: &M5, y: &M5| -> M5 {
        std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| x[i][k] * y[k][j]).sum()))
    };
    let norm = a
        .iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
        * t.abs();
    // Halve until the norm is below 1/2 (at most 60 times: any finite input).
    let mut squarings = 0;
    let mut scaled = norm;
    while scaled > 0.5 && squarings < 60 {
        scaled /= 2.0;
        squarings += 1;
    }
    let h = t * 0.5f64.powi(squarings);
    let x: M5 = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] * h));
    let mut sum: M5 = std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
    let mut term = sum;
    for k in 1..=14 {
        term = mul(&term, &x);
        for row in term.iter_mut() {
            for v in row.iter_mut() {
                *v /= k as f64;
            }
        }
        for i in 0..5 {
            for j in 0..5 {
                sum[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..squarings {
        sum = mul(&sum, &sum);
    }
    sum
}

fn lift<S: Scalar>(a: S, b: S) -> Dual<S> {
    Dual::new(a, b)
}

impl<const N: usize, R: Regressor<N>> Config<N, R> {
    /// Step 1 (eqs. (14)-(25)): α1 from x1, the reference and the barrier widths.
    fn step1<S: Scalar>(&self, x1: S, yd: [S; 2], ka: [S; 2], kb: [S; 2]) -> Step1<S> {
        let z1 = x1 - yd[0];
        let k1 = self.gains[0];
        match self.shaping {
            Shaping::Quadratic => Step1 {
                z1,
                alpha1: yd[1] - z1 * k1,
                width: S::cst(1.0),
                xi: S::cst(0.0),
                nu: S::cst(1.0),
                grad: z1,
                inside: true,
            },
            Shaping::Barrier(b) => {
                let p = b.p;
                let (ka0, kb0) = (floor_width(ka[0]), floor_width(kb[0]));
                let width = if z1.val() > 0.0 { kb0 } else { ka0 };
                let feasible = ka[0].val() >= WIDTH_MIN && kb[0].val() >= WIDTH_MIN;
                let xi_raw = z1 / width;
                let xi = clamp_xi(xi_raw);
                let (nu, grad) = barrier_terms(xi, width, p);
                // Eq. (13): k1^u(t) = sqrt((k̇_b/k_b)² + (k̇_a/k_a)² + β1).
                let (ra, rb) = (ka[1] / ka0, kb[1] / kb0);
                let kappa = (ra * ra + rb * rb + b.beta[0]).sqrt();
                // Φ1 cancels the (2p−1)/2p ξ1^2p half of Young's bound on the z1-z2 cross term.
                let young = -f64::from(2 * p - 1) / f64::from(2 * p) * b.width2;
                let phi1 = z1 / width * young;
                Step1 {
                    z1,
                    alpha1: yd[1] - (kappa + k1) * z1 + phi1,
                    width,
                    xi,
                    nu,
                    grad,
                    inside: feasible && xi_raw.val().abs() < 1.0,
                }
            }
        }
    }

    /// Steps 1 and 2 (eqs. (26)-(34)): α2, with α̇1 by differentiating step 1 along the flow.
    fn step2<S: Scalar>(&self, s: &Signals<S, N>) -> Step2<S> {
        let s1 = self.step1(
            lift(s.x1, s.x2),
            [lift(s.yd[0], s.yd[1]), lift(s.yd[1], s.yd[2])],
            [lift(s.ka[0], s.ka[1]), lift(s.ka[1], s.ka[2])],
            [lift(s.kb[0], s.kb[1]), lift(s.kb[1], s.kb[2])],
        );
        let (alpha1, alpha1_dot) = (s1.alpha1.v, s1.alpha1.d);
        let z2 = s.x2 - alpha1;
        let nominal = &self.nominal;
        let g2 = nominal.g2();
        let omega2 = self.regressor.omega2(s.x1, s.x2);
        let mut model = nominal.f2(s.x1, s.x2);
        for (w, th) in omega2.iter().zip(&s.theta) {
            model = model + *w * *th;
        }
        let k2 = self.gains[1];
        let (c2, nu2, grad2, cross, inside) = match self.shaping {
            // T2 = −G1 (w1/w2 = 1/s²): cancels G1·z2 exactly.
            Shaping::Quadratic => (k2, S::cst(1.0), z2, -s1.grad.v, true),
            Shaping::Barrier(b) => {
                let p = b.p;
                let xi2_raw = z2 * (1.0 / b.width2);
                let (nu2, grad2) = barrier_terms(clamp_xi(xi2_raw), S::cst(b.width2), p);
                let two_p = f64::from(2 * p);
                // Φ2: the (2p−1)/2p ξ2^2p half of Young's bound on the z2-z3 cross term.
                let phi2 = z2 * (-(two_p - 1.0) / two_p * g2 * b.width3 / b.width2);
                // Y12: the ξ2^2p/2p half of Young's bound on the z1-z2 cross term.
                let y12 = z2 * (s1.nu.v / nu2) / s1.width.v * (-b.width2 / two_p);
                let c2 = k2 + b.beta[1].sqrt();
                (c2, nu2, grad2, phi2 + y12, xi2_raw.val().abs() < 1.0)
            }
        };
        let bracket = -model + alpha1_dot - z2 * c2 + cross;
        Step2 {
            s1: Step1 {
                z1: s1.z1.v.val(),
                alpha1: s1.alpha1.v.val(),
                width: s1.width.v.val(),
                xi: s1.xi.v.val(),
                nu: s1.nu.v.val(),
                grad: s1.grad.v.val(),
                inside: s1.inside,
            },
            alpha1_dot,
            z2,
            nu2,
            grad2,
            alpha2: bracket * (1.0 / g2),
            inside,
        }
    }

    /// The constraint's widths k_a1, k_b1 and their first three derivatives at `t`.
    fn widths(&self, yd: &[f64; 4], t: f64) -> ([f64; 4], [f64; 4]) {
        match self.shaping {
            Shaping::Quadratic => ([0.0; 4], [0.0; 4]),
            Shaping::Barrier(b) => {
                let (lo, hi) = (b.lower.jet(t), b.upper.jet(t));
                (
                    std::array::from_fn(|i| yd[i] - lo[i]),
                    std::array::from_fn(|i| hi[i] - yd[i]),
                )
            }
        }
    }

    /// The sampled law: the command to hold over `[t + t_delay, t + t_delay + hold]` from
    /// the inputs at `t`, `u_held` being the command the plant applies until then (module
    /// documentation, "Discretisation"). `hold = 0` gives the continuous law at `t`.
    pub fn sample(
        &self,
        inp: &ServoInputs,
        theta: [f64; N],
        t: f64,
        hold: f64,
        u_held: f64,
    ) -> Computed<N> {
        if hold.is_nan() || hold <= 0.0 {
            return self.compute(inp, theta, t);
        }
        let lim = |x: f64| saturate(x, -INPUT_LIMIT, INPUT_LIMIT);
        let mut x = [lim(inp.y), lim(inp.y_dot), lim(inp.p_load)];
        let n = &self.nominal;
        // The uncertain parts as estimated, held over the interval.
        let dot = |w: [f64; N]| w.iter().zip(&theta).map(|(w, th)| w * th).sum::<f64>();
        let mut d2 = dot(self.regressor.omega2(x[0], x[1]));
        let mut d3 = dot(self.regressor.omega3(n, x[0], x[1], x[2]));
        let mut yd = inp.x_d.map(lim);
        let mut t = t;
        if self.t_delay > 0.0 {
            // Where the plant is when this command starts to act, under the held one.
            let (half, full) = (Zoh::new(n, self.t_delay / 2.0), Zoh::new(n, self.t_delay));
            // The valve root along the path predicted with the root at the start.
            let dir = sign(u_held);
            let v0 = n.g3(x[2], dir) * u_held + d3;
            let g3 = mean_g3(n, &half, &full, x, v0, d2, dir);
            x = full.state(x, g3 * u_held + d3, d2);
            yd = taylor(&yd, self.t_delay, self.snap);
            t += self.t_delay;
            d2 = dot(self.regressor.omega2(x[0], x[1]));
            d3 = dot(self.regressor.omega3(n, x[0], x[1], x[2]));
        }
        let inp = &ServoInputs {
            x_d: yd,
            y: x[0],
            y_dot: x[1],
            p_load: x[2],
        };
        let (half, full) = (Zoh::new(n, hold / 2.0), Zoh::new(n, hold));
        let d = hold / 2.0;
        let reference = taylor(&yd, d, self.snap);
        // The valve's pressure rate v = g3 u + ω3ᵀθ̂ that brings x3 to x3 + hold * rate.
        let valve = |rate: f64| full.input_for(x, x[2] + hold * rate, d2);
        // The law at the middle of the interval, on the state the nominal model reaches there
        // under the previous pass's command (the first pass: the law at the measured state).
        let mut out = self.compute(inp, theta, t);
        for _ in 0..2 {
            let m = half.state(x, valve(out.rate), d2);
            let mid = ServoInputs {
                x_d: reference,
                y: m[0],
                y_dot: m[1],
                p_load: m[2],
            };
            out = self.compute(&mid, theta, t + d);
        }
        let v = valve(out.rate);
        let b_u = v - d3;
        out.u_unsat = b_u / mean_g3(n, &half, &full, x, v, d2, sign(b_u));
        out.u = saturate(out.u_unsat, self.u_min, self.u_max);
        out
    }

    /// One sample: the command from the inputs at `t` and the estimate `theta`.
    pub fn compute(&self, inp: &ServoInputs, theta: [f64; N], t: f64) -> Computed<N> {
        let lim = |x: f64| saturate(x, -INPUT_LIMIT, INPUT_LIMIT);
        let yd = inp.x_d.map(lim);
        let (x1, x2, x3) = (lim(inp.y), lim(inp.y_dot), lim(inp.p_load));
        let (ka, kb) = self.widths(&yd, t);
        let nominal = &self.nominal;
        let g2 = nominal.g2();

        // Pass 1: α2 and ∂α2/∂x2 (ε-part 1 on x2 only).
        let c = |x: f64| Dual::new(x, 0.0);
        let partial = self.step2(&Signals {
            x1: c(x1),
            x2: Dual::new(x2, 1.0),
            yd: [c(yd[0]), c(yd[1]), c(yd[2])],
            ka: [c(ka[0]), c(ka[1]), c(ka[2])],
            kb: [c(kb[0]), c(kb[1]), c(kb[2])],
            theta: theta.map(c),
        });
        let (alpha2, da2_dx2) = (partial.alpha2.v, partial.alpha2.d);
        let (z2, nu2, grad2) = (partial.z2.v, partial.nu2.v, partial.grad2.v);
        let s1 = partial.s1;

        // Step 3 (eqs. (35)-(39)).
        let z3 = x3 - alpha2;
        let k3 = self.gains[2];
        let (c3, grad3, cross3, inside3) = match self.shaping {
            Shaping::Quadratic => {
                // W3 = ½ g2² z3² (s² = 1): G3 = g2² z3; T3 = −(w2/w3) g2 z2 = −z2/g2.
                (k3, g2 * g2 * z3, -z2 / g2, true)
            }
            Shaping::Barrier(b) => {
                let p = b.p;
                let xi3_raw = z3 / b.width3;
                let (nu3, grad3) = barrier_terms(clamp_xi(xi3_raw), b.width3, p);
                // Y23: the ξ3^2p/2p half of Young's bound on the z2-z3 cross term.
                let y23 = -(g2 * b.width3 / b.width2) * (nu2 / nu3) * z3 / f64::from(2 * p);
                (k3 + b.beta[2].sqrt(), grad3, y23, xi3_raw.abs() < 1.0)
            }
        };

        // The tuning function and the projected law.
        let omega2 = self.regressor.omega2(x1, x2);
        let omega3 = self.regressor.omega3(nominal, x1, x2, x3);
        let theta_dot: [f64; N] = std::array::from_fn(|i| {
            let tau = grad2 * omega2[i] + grad3 * (omega3[i] - da2_dx2 * omega2[i]);
            let rate = self.gamma[i] * tau;
            let max = self.theta_max[i];
            if (theta[i] >= max && rate > 0.0) || (theta[i] <= -max && rate < 0.0) {
                0.0
            } else {
                rate
            }
        });

        // Pass 2: α̇2 along the estimated flow (ε-parts: the time derivatives).
        let mut x2_dot = nominal.acceleration(x1, x2, x3);
        for (w, th) in omega2.iter().zip(&theta) {
            x2_dot += w * th;
        }
        let d = |i: usize, v: &[f64; 4]| Dual::new(v[i], v[i + 1]);
        let flow = self.step2(&Signals {
            x1: Dual::new(x1, x2),
            x2: Dual::new(x2, x2_dot),
            yd: [d(0, &yd), d(1, &yd), d(2, &yd)],
            ka: [d(0, &ka), d(1, &ka), d(2, &ka)],
            kb: [d(0, &kb), d(1, &kb), d(2, &kb)],
            theta: std::array::from_fn(|i| Dual::new(theta[i], theta_dot[i])),
        });
        let alpha2_dot = flow.alpha2.d;

        let rate = alpha2_dot - c3 * z3 + cross3;
        let mut numerator = rate - nominal.f3(x2, x3);
        for (w, th) in omega3.iter().zip(&theta) {
            numerator -= w * th;
        }
        let u_unsat = numerator / nominal.g3(x3, sign(numerator));

        let barrier = match self.shaping {
            Shaping::Quadratic => 0.0,
            Shaping::Barrier(b) => -(1.0 - s1.xi.powi(2 * b.p)).ln() / f64::from(2 * b.p),
        };
        let outside =
            u8::from(!s1.inside) | (u8::from(!partial.inside) << 1) | (u8::from(!inside3) << 2);
        Computed {
            u_unsat,
            u: saturate(u_unsat, self.u_min, self.u_max),
            z: [s1.z1, z2, z3],
            alpha: [s1.alpha1, alpha2],
            alpha_dot: [partial.alpha1_dot.v, alpha2_dot],
            barrier,
            theta_dot,
            rate,
            outside,
        }
    }
}

/// The variables every backstepping controller declares (`backstep_variables!`).
pub trait BackstepVars: ServoVars {
    const Z1: Self;
    const Z2: Self;
    const Z3: Self;
    const ALPHA1: Self;
    const ALPHA2: Self;
    const U_UNSAT: Self;
    const M: Self;
    const AREA: Self;
    const B_VISC: Self;
    const K_SPRING: Self;
    const V_T: Self;
    const BETA_E: Self;
    const C_T: Self;
    const K_VALVE: Self;
    const P_S: Self;
    const TS: Self;
    const U_MIN: Self;
    const U_MAX: Self;
    const T_DELAY: Self;
}

/// Declares a backstepping controller's variables: the servo interface, the outputs and locals
/// of the shared steps, the nominal model parameters (the plant's names and defaults), the
/// sample time and the command limits; then the entries given. Implements [`BackstepVars`].
macro_rules! backstep_variables {
    (
        $(#[$meta:meta])*
        pub enum $name:ident { $($body:tt)* }
    ) => {
        $crate::servo::servo_variables! {
            $(#[$meta])*
            pub enum $name {
                /// First error z1 = y - x_d (m) of the last sample's law, which is evaluated on the
                /// state predicted for the middle of the hold interval (as are z2, z3, alpha1,
                /// alpha2).
                z1 = ::fmu_core::Var::REAL
                    .output()
                    .discrete()
                    .unit(&::fmu_core::units::M)
                    .nominal(0.001),

                // ----- locals (values of the last sample) ------------------------------------
                /// Second error z2 = y_dot - alpha1 (m/s).
                z2 = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::M_PER_S),
                /// Third error z3 = p_load - alpha2 (Pa).
                z3 = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::PA),
                /// Virtual control alpha1, the velocity step 1 asks for (m/s).
                alpha1 = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::M_PER_S),
                /// Virtual control alpha2, the load pressure step 2 asks for (Pa).
                alpha2 = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::PA),
                /// Command before saturation (V).
                u_unsat = ::fmu_core::Var::REAL
                    .local()
                    .discrete()
                    .unit(&::fmu_core::units::V),

                // ----- parameters: the nominal model (defaults and ranges: the servo002 plant's;
                // k_valve > 0, the controller divides by it) ------------------------------------
                /// Nominal moving mass m (kg).
                m = ::fmu_core::Var::real(200.0)
                    .parameter()
                    .unit(&::fmu_core::units::KG)
                    .range(1e-3, 1e6),
                /// Nominal ram area A (m2).
                area = ::fmu_core::Var::real(3.12e-4)
                    .parameter()
                    .unit(&::fmu_core::units::M2)
                    .range(1e-6, 1.0),
                /// Nominal viscous friction B (N.s/m).
                b_visc = ::fmu_core::Var::real(1000.0)
                    .parameter()
                    .unit(&::fmu_core::units::N_S_PER_M)
                    .range(0.0, 1e7),
                /// Nominal load spring K (N/m).
                k_spring = ::fmu_core::Var::real(0.0)
                    .parameter()
                    .unit(&::fmu_core::units::N_PER_M)
                    .range(0.0, 1e10),
                /// Nominal total actuator volume V_t (m3).
                v_t = ::fmu_core::Var::real(7e-5)
                    .parameter()
                    .unit(&::fmu_core::units::M3)
                    .range(1e-6, 1.0),
                /// Nominal bulk modulus beta_e (Pa).
                beta_e = ::fmu_core::Var::real(7e8)
                    .parameter()
                    .unit(&::fmu_core::units::PA)
                    .range(1e8, 2.5e9),
                /// Nominal internal leakage C_t (m3/(s.Pa)).
                c_t = ::fmu_core::Var::real(1e-11)
                    .parameter()
                    .unit(&::fmu_core::units::M3_PER_S_PA)
                    .range(0.0, 1e-8),
                /// Nominal valve flow gain k, Q = k*u*sqrt(dp) (m3/(s.V.Pa0.5)).
                k_valve = ::fmu_core::Var::real(2e-8)
                    .parameter()
                    .unit(&::fmu_core::units::ORIFICE_GAIN_PER_V)
                    .range(1e-12, 1e-6),
                /// Nominal supply pressure P_s (Pa).
                p_s = ::fmu_core::Var::real(21e6)
                    .parameter()
                    .unit(&::fmu_core::units::PA)
                    .range(1e5, 1e8),

                // ----- parameters: sampling and limits -------------------------------------
                /// Sample time ts (s); 0 = sample at every communication point.
                ts = ::fmu_core::Var::real(1e-3)
                    .parameter()
                    .unit(&::fmu_core::units::S)
                    .range(0.0, 10.0),
                /// Lower command limit u_min (V).
                u_min = ::fmu_core::Var::real(-$crate::servo::U_RATED)
                    .tunable()
                    .unit(&::fmu_core::units::V)
                    .range(-$crate::servo::U_RATED, $crate::servo::U_RATED),
                /// Upper command limit u_max (V).
                u_max = ::fmu_core::Var::real($crate::servo::U_RATED)
                    .tunable()
                    .unit(&::fmu_core::units::V)
                    .range(-$crate::servo::U_RATED, $crate::servo::U_RATED),
                // 0 for the scenarios' master (Gauss-Seidel, controller before plant: the plant
                // applies u from the sample on); one communication step for a Jacobi master
                // such as libcosim, which passes u on after the step. The law predicts the
                // state over the delay with the command still held.
                /// Time from a sample to the start of its command's application by the plant,
                /// t_delay (s).
                t_delay = ::fmu_core::Var::real(0.0)
                    .parameter()
                    .unit(&::fmu_core::units::S)
                    .range(0.0, 1.0),

                $($body)*
            }
        }

        impl $crate::servo002_backstep::BackstepVars for $name {
            const Z1: Self = $name::z1;
            const Z2: Self = $name::z2;
            const Z3: Self = $name::z3;
            const ALPHA1: Self = $name::alpha1;
            const ALPHA2: Self = $name::alpha2;
            const U_UNSAT: Self = $name::u_unsat;
            const M: Self = $name::m;
            const AREA: Self = $name::area;
            const B_VISC: Self = $name::b_visc;
            const K_SPRING: Self = $name::k_spring;
            const V_T: Self = $name::v_t;
            const BETA_E: Self = $name::beta_e;
            const C_T: Self = $name::c_t;
            const K_VALVE: Self = $name::k_valve;
            const P_S: Self = $name::p_s;
            const TS: Self = $name::ts;
            const U_MIN: Self = $name::u_min;
            const U_MAX: Self = $name::u_max;
            const T_DELAY: Self = $name::t_delay;
        }
    };
}
pub(crate) use backstep_variables;

/// The sampled controller: its whole state (the model struct of both FMUs wraps one).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound(
    serialize = "[f64; N]: Serialize",
    deserialize = "[f64; N]: Deserialize<'de>"
))]
pub struct Backstep<const N: usize> {
    clock: SampleClock,
    /// Time of the last sample and the estimate's rate there; `None` before the first.
    last: Option<(f64, [f64; N])>,
    /// The estimate θ̂.
    theta: [f64; N],
    /// The last sample's results, held.
    held: Computed<N>,
    /// Saturation of the last sample: −1 at u_min, +1 at u_max, 0 inside (for the events).
    saturated: i8,
}

impl<const N: usize> Backstep<N> {
    /// The state before the first sample, with the sampling grid starting at `t0`.
    pub fn fresh(t0: f64) -> Backstep<N> {
        Backstep {
            clock: SampleClock::new(t0),
            last: None,
            theta: [0.0; N],
            held: Computed::zero(),
            saturated: 0,
        }
    }

    /// The estimate θ̂.
    pub fn theta(&self) -> [f64; N] {
        self.theta
    }

    /// The last sample's results.
    pub fn held(&self) -> &Computed<N> {
        &self.held
    }

    /// Takes a sample at `t`: integrates the estimate over the previous sample's hold interval,
    /// then computes the command.
    fn sample<R: Regressor<N>>(
        &mut self,
        cfg: &Config<N, R>,
        inp: &ServoInputs,
        t: f64,
        hold: f64,
    ) {
        if let Some((t_prev, rate)) = self.last {
            let dt = t - t_prev;
            if dt > 0.0 {
                for ((th, r), max) in self.theta.iter_mut().zip(rate).zip(cfg.theta_max) {
                    *th = saturate(*th + r * dt, -max, max);
                }
            }
        }
        self.held = cfg.sample(inp, self.theta, t, hold, self.held.u);
        self.last = Some((t, self.held.theta_dot));
    }

    /// `Model::initialize`: the outputs are the command the first sample would give with the
    /// initial inputs, and the state stays before that sample (so calling it again changes
    /// nothing), as the PID does.
    pub fn initialize<V: BackstepVars, R: Regressor<N>>(
        &mut self,
        cfg: &Config<N, R>,
        values: &mut Values<V>,
        t0: f64,
    ) {
        let inp = ServoInputs::read(values);
        let mut fresh = Backstep::fresh(t0);
        let mut preview = fresh.clone();
        // The command for the interval from t0 itself (no delay: nothing was held before).
        let now = Config {
            t_delay: 0.0,
            ..cfg.clone()
        };
        preview.sample(&now, &inp, t0, cfg.ts);
        preview.write_outputs(values, inp.error());
        // A master that passes u on one step late (t_delay > 0) applies this command first:
        // the first sample predicts across the delay with it.
        fresh.held.u = preview.held.u;
        *self = fresh;
    }

    /// `Model::step`: samples when a sampling instant falls in `[t, t + h)`, reports entering
    /// and leaving saturation and barriers as events, and writes the outputs.
    pub fn step<V: BackstepVars, R: Regressor<N>>(
        &mut self,
        name: &str,
        cfg: &Config<N, R>,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval(name, t, h)?;
        let inp = ServoInputs::read(values);
        if let Some(due) = self.clock.due(cfg.ts, t, h)? {
            let mut next = self.clone();
            // Held until the next sample: ts, or the step when it is longer (or ts = 0).
            next.sample(cfg, &inp, t, cfg.ts.max(h));
            next.clock.take(due);
            if !(next.held.is_finite() && next.theta.iter().all(|x| x.is_finite())) {
                // Nothing is committed: the instance keeps its state at t.
                return Err(StepError::Discard(format!(
                    "{name}: the command became non-finite at t = {t} s (z = {:?}, alpha = \
                     {:?}, u = {} V)",
                    next.held.z, next.held.alpha, next.held.u_unsat
                )));
            }
            let side = saturation_side(next.held.u_unsat, cfg.u_min, cfg.u_max);
            next.saturated = report_saturation(
                name,
                self.saturated,
                side,
                next.held.u,
                next.held.u_unsat,
                t,
                ctx,
            );
            report_barriers(name, self.held.outside, &next.held, t, ctx);
            *self = next;
        }
        self.write_outputs(values, inp.error());
        Ok(())
    }

    fn write_outputs<V: BackstepVars>(&self, values: &mut Values<V>, e: f64) {
        let c = &self.held;
        values.set_real(V::U, c.u);
        values.set_real(V::E, e);
        values.set_real(V::U_UNSAT, c.u_unsat);
        for (v, z) in [V::Z1, V::Z2, V::Z3].into_iter().zip(c.z) {
            values.set_real(v, z);
        }
        values.set_real(V::ALPHA1, c.alpha[0]);
        values.set_real(V::ALPHA2, c.alpha[1]);
    }
}

/// Events for the barriers left or re-entered since the previous sample.
fn report_barriers<const N: usize>(
    name: &str,
    before: u8,
    now: &Computed<N>,
    t: f64,
    ctx: &mut Ctx<'_>,
) {
    const WHAT: [(&str, &str); 3] = [("z1", "m"), ("z2", "m/s"), ("z3", "Pa")];
    for (i, (z, unit)) in WHAT.iter().enumerate() {
        let (was, is) = (before >> i & 1 == 1, now.outside >> i & 1 == 1);
        if is && !was {
            ctx.event(format!(
                "{name}: {z} = {} {unit} left its barrier at t = {t} s (or the reference left \
                 the constraint); the barrier is evaluated at |xi| = {XI_MAX} until it returns",
                now.z[i]
            ));
        } else if was && !is {
            ctx.event(format!("{name}: {z} back inside its barrier at t = {t} s"));
        }
    }
}

/// Reads the parameters every backstepping controller has into a [`Config`] with the given
/// design-specific parts.
pub fn config<const N: usize, V: BackstepVars, R>(
    values: &Values<V>,
    shaping: Shaping,
    gains: [f64; 3],
    gamma: [f64; N],
    theta_max: [f64; N],
    regressor: R,
) -> Config<N, R> {
    Config {
        nominal: Nominal::read(values),
        shaping,
        gains,
        gamma,
        theta_max,
        regressor,
        ts: values.real(V::TS),
        u_min: values.real(V::U_MIN),
        u_max: values.real(V::U_MAX),
        t_delay: values.real(V::T_DELAY),
        snap: 0.0,
    }
}

/// The checks both controllers make on their common parameters.
pub fn validate_common<V: BackstepVars>(values: &Values<V>) -> Result<(), String> {
    let (lo, hi) = (values.real(V::U_MIN), values.real(V::U_MAX));
    if lo >= hi {
        return Err(format!("u_min = {lo} V must be below u_max = {hi} V"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ZOH response against a fine RK4 integration of the same linear model.
    #[test]
    fn zoh_is_the_exact_response_of_the_linear_part() {
        let n = nominal();
        let hold = 1e-3;
        let z = Zoh::new(&n, hold);
        let (x0, v, d2) = ([0.01, 0.3, 4e6], 2e8, 0.7);
        let lambda = 4.0 * n.beta_e * n.c_t / n.v_t;
        let beta_a = 4.0 * n.beta_e * n.area / n.v_t;
        let f = |x: &[f64; 3]| {
            [
                x[1],
                (-n.k_spring * x[0] - n.b * x[1] + n.area * x[2]) / n.m + d2,
                -beta_a * x[1] - lambda * x[2] + v,
            ]
        };
        let mut x = x0;
        let k = 10_000;
        let dt = hold / k as f64;
        for _ in 0..k {
            let add = |x: &[f64; 3], d: &[f64; 3], s: f64| -> [f64; 3] {
                std::array::from_fn(|i| x[i] + s * d[i])
            };
            let k1 = f(&x);
            let k2 = f(&add(&x, &k1, dt / 2.0));
            let k3 = f(&add(&x, &k2, dt / 2.0));
            let k4 = f(&add(&x, &k3, dt));
            x = std::array::from_fn(|i| {
                x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
        }
        let zoh = z.state(x0, v, d2);
        for i in 0..3 {
            assert!(
                (zoh[i] - x[i]).abs() <= 1e-10 * x[i].abs(),
                "{i}: {} vs {}",
                zoh[i],
                x[i]
            );
        }
        // The input that reaches a given end pressure reaches it.
        let v_for = z.input_for(x0, 4.1e6, d2);
        assert!((z.state(x0, v_for, d2)[2] - 4.1e6).abs() < 1e-6);
    }

    /// The sampled law tends to the continuous one as the hold interval shrinks.
    #[test]
    fn the_sampled_law_tends_to_the_continuous_one() {
        for shaping in [Shaping::Quadratic, barrier()] {
            let c = cfg(shaping);
            let (inp, theta) = point(0.2);
            let cont = c.compute(&inp, theta, 0.2).u_unsat;
            let d = |hold: f64| (c.sample(&inp, theta, 0.2, hold, 0.0).u_unsat - cont).abs();
            assert_eq!(c.sample(&inp, theta, 0.2, 0.0, 0.0).u_unsat, cont);
            // First order in the hold interval.
            let (a, b) = (d(1e-4), d(1e-5));
            assert!(
                b < 0.2 * a && b < 1e-2 * cont.abs(),
                "{shaping:?}: {a} {b} {cont}"
            );
        }
    }

    /// A one-parameter regressor: a constant disturbance acceleration in ẋ2.
    #[derive(Debug, Clone, Copy)]
    struct Drift;
    impl Regressor<1> for Drift {
        fn omega2<S: Scalar>(&self, _x1: S, _x2: S) -> [S; 1] {
            [S::cst(1.0)]
        }
        fn omega3(&self, _: &Nominal, _: f64, _: f64, _: f64) -> [f64; 1] {
            [0.0]
        }
    }

    fn nominal() -> Nominal {
        Nominal {
            m: 200.0,
            area: 3.12e-4,
            b: 1000.0,
            k_spring: 5e4,
            v_t: 7e-5,
            beta_e: 7e8,
            c_t: 1e-11,
            k_v: 2e-8,
            p_s: 21e6,
        }
    }

    fn barrier() -> Shaping {
        Shaping::Barrier(Barrier {
            p: 2,
            beta: [5.0, 7.0, 7.0],
            width2: 1.0,
            width3: 21e6,
            lower: Sinusoid {
                a: -0.08,
                b: 0.02,
                omega: 15.0,
            },
            upper: Sinusoid {
                a: 0.08,
                b: 0.02,
                omega: 15.0,
            },
        })
    }

    fn cfg(shaping: Shaping) -> Config<1, Drift> {
        Config {
            nominal: nominal(),
            shaping,
            gains: [2.0, 3.0, 3.0],
            gamma: [2.0],
            theta_max: [100.0],
            regressor: Drift,
            ts: 1e-3,
            u_min: -10.0,
            u_max: 10.0,
            t_delay: 0.0,
            snap: 0.0,
        }
    }

    /// A state away from the reference, a reference with all derivatives.
    fn point(t: f64) -> (ServoInputs, [f64; 1]) {
        let w = 7.0;
        let (s, c) = (w * t).sin_cos();
        let inp = ServoInputs {
            x_d: [
                0.03 * s,
                0.03 * w * c,
                -0.03 * w * w * s,
                -0.03 * w * w * w * c,
            ],
            y: 0.03 * s + 0.004,
            y_dot: 0.03 * w * c - 0.02,
            p_load: 2e6,
        };
        (inp, [0.3])
    }

    /// α̇1 and α̇2 from the dual numbers against central differences of α1 and α2 along the
    /// estimated flow: x1, x2, θ̂, the reference and t moved together.
    #[test]
    fn alpha_dots_are_the_derivatives_along_the_flow() {
        for shaping in [Shaping::Quadratic, barrier()] {
            let c = cfg(shaping);
            let t = 0.3;
            let (inp, theta) = point(t);
            let out = c.compute(&inp, theta, t);
            let x2_dot = c.nominal.acceleration(inp.y, inp.y_dot, inp.p_load) + theta[0];
            let alpha_at = |dt: f64| {
                let (r, _) = point(t + dt);
                let moved = ServoInputs {
                    x_d: r.x_d,
                    y: inp.y + inp.y_dot * dt,
                    y_dot: inp.y_dot + x2_dot * dt,
                    p_load: inp.p_load,
                };
                let th = [theta[0] + out.theta_dot[0] * dt];
                c.compute(&moved, th, t + dt).alpha
            };
            let dt = 1e-6;
            let (ahead, behind) = (alpha_at(dt), alpha_at(-dt));
            for i in 0..2 {
                let fd = (ahead[i] - behind[i]) / (2.0 * dt);
                let rel = (out.alpha_dot[i] - fd).abs() / fd.abs();
                assert!(
                    rel < 1e-6,
                    "{shaping:?}: alpha{}: {} vs {fd}",
                    i + 1,
                    out.alpha_dot[i]
                );
            }
            // Not trivially zero.
            assert!(out.theta_dot[0] != 0.0 && out.alpha_dot[1].abs() > 1e6);
        }
    }

    /// The exact error dynamics of the design hold for the continuous model: with the plant's
    /// derivative equal to the model's (θ the true value), dV/dt ≤ 0 at random points.
    #[test]
    fn lyapunov_derivative_is_not_positive() {
        for shaping in [Shaping::Quadratic, barrier()] {
            let c = cfg(shaping);
            let theta_true = 0.5;
            for k in 0..200 {
                let t = 0.013 * k as f64;
                let (mut inp, _) = point(t);
                let f = (k as f64 * 0.7).sin();
                inp.y += 0.01 * f;
                inp.y_dot += 0.1 * (k as f64 * 1.3).cos();
                inp.p_load += 3e6 * (k as f64 * 2.1).sin();
                let theta = [theta_true + 0.4 * (k as f64 * 0.9).cos()];
                let v = |dt: f64| lyapunov(&c, &inp, theta, theta_true, t, dt);
                let dt = 1e-7;
                let dv = (v(dt) - v(-dt)) / (2.0 * dt);
                let v0 = v(0.0);
                assert!(
                    c.compute(&inp, theta, t).outside == 0,
                    "{shaping:?}, k = {k}: the point must lie inside the barriers"
                );
                assert!(
                    dv < 1e-6 * (1.0 + v0),
                    "{shaping:?}, k = {k}: dV/dt = {dv}, V = {v0}"
                );
            }
        }
    }

    /// V along the true continuous flow from a point, `dt` later, with u held at the value the
    /// controller computes at the point (so dV/dt at dt = 0 is the design's).
    fn lyapunov(
        c: &Config<1, Drift>,
        inp: &ServoInputs,
        theta: [f64; 1],
        theta_true: f64,
        t: f64,
        dt: f64,
    ) -> f64 {
        let out = c.compute(inp, theta, t);
        let n = c.nominal;
        let u = out.u_unsat;
        let x2_dot = n.acceleration(inp.y, inp.y_dot, inp.p_load) + theta_true;
        let x3_dot = n.f3(inp.y_dot, inp.p_load) + n.g3(inp.p_load, sign(u)) * u;
        let (r, _) = point(t + dt);
        let moved = ServoInputs {
            x_d: r.x_d,
            y: inp.y + inp.y_dot * dt + 0.5 * x2_dot * dt * dt,
            y_dot: inp.y_dot + x2_dot * dt,
            p_load: inp.p_load + x3_dot * dt,
        };
        let th = [theta[0] + out.theta_dot[0] * dt];
        let o = c.compute(&moved, th, t + dt);
        let tilde = th[0] - theta_true;
        let adapt = 0.5 * tilde * tilde / c.gamma[0];
        match c.shaping {
            Shaping::Quadratic => {
                let g2 = n.g2();
                0.5 * (o.z[0].powi(2) + o.z[1].powi(2) + (g2 * o.z[2]).powi(2)) + adapt
            }
            Shaping::Barrier(b) => {
                let w = |xi: f64| -(1.0 - xi.powi(4)).ln() / 4.0;
                o.barrier + w(o.z[1] / b.width2) + w(o.z[2] / b.width3) + adapt
            }
        }
    }
}
