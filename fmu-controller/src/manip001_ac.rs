//! Seed 001, controller C3: C2 ([`crate::manip001_ppc`], unchanged and run through its own
//! code) plus the actor-critic disturbance compensator of Sec. 3.4, eqs. (30)-(49), on the
//! manipulator interface of [`crate::manip001`].
//!
//! ```text
//! (30) u = g1⁻¹[g2 − f̂2 + (k̇_a3/k_a3) z3 − Φ_3(z3)] + F_D,   F_D = F_D(x_a(k))
//! (31) δ(k) = Zᵀ M Z + uᵀ P u
//! (32) J(k) = Σ_{j ≥ k} λ^(j−k) δ(j),  (33) J(k) = δ(k) + λ J(k+1)
//! (41) Q̂(k) = w_c2 · σ(w_c1 x_c(k)),  x_c = [x_a, u],  x_a = [x1, x2, x3, e1, x_d]
//! (42) e_c(k) = δ(k) + λ Q̂(k+1) − Q̂(k),  (43) E_c = e_c²/2,  (44)-(45) Δw_c = −h_c ∂E_c/∂w_c
//! (46) F_D(k) = w_a2 · σ(w_a1 x_a(k)),  (47) E_a = Q̂²/2,       (48)-(49) Δw_a = −h_a ∂E_a/∂w_a
//! ```
//!
//! **Reading of Sec. 3.4 and Sec. 5** (each an assumption; none of it is printed). Why each
//! choice was made, with the measurements: `docs/controllers.md`, "Seed 001 C3".
//!
//! - *Networks.* "2 × 64 fully connected layers with tanh" is read as two hidden layers of 64
//!   tanh units and a linear output, for the critic (14 inputs, 1 output Q̂) and the actor
//!   (10 inputs, 2 outputs F_D: one per joint). Eqs. (41)-(49) write one hidden layer; their
//!   gradients are those of backpropagation through both layers here.
//! - *Where F_D goes and its unit.* Eq. (30) adds F_D outside g1⁻¹, so it is a valve command in
//!   V, added to C2's command before the ±10 V saturation. It is kept inside ±`fd_max`
//!   by `fd_max · tanh(o / fd_max)` of the actor's linear output `o` (0.02 V; with the rig's
//!   sensor noise 0.05 V drove the loop off its bounds at the start) and faded in over
//!   `fd_ramp`.
//! - *Stage cost (31).* Z = [z1, z2, z3] per joint in the barriers' units (deg, deg/s, kN),
//!   M = diag(`m_z1`, `m_z2`, `m_z3`) = diag(100, 0.1, 0.1) per joint (the paper's M is
//!   3 × 3), P = `p_u` = 1e-3 per joint on u in V; δ sums both joints. That is z1 counted in
//!   units of 0.1 deg, the order of C2's error, so that δ is O(1) and the critic's targets
//!   δ/(1 − λ) about 10.
//! - *Inputs, scaled to O(1):* x_a = per joint [q (rad), 10 q̇ (rad/s), x3 / 10 kN
//!   (A1 P1 − A2 P2), e1 / `e_ref` (e1 in deg, e_ref = 0.1 deg), q_d (rad)], boom then arm,
//!   with q and e1 from C2's angle observer (the angles C2 itself uses; the raw ones carry the
//!   sensor noise). x_c = [x_a, u] with u per joint as its two parts, C2's (u − F_D) / 10 V
//!   and F_D / fd_max: as u / 10 alone the compensator's share is 1/500 of the input's range
//!   and the critic does not resolve its effect.
//! - *Critic update (42)-(45).* Temporal difference at the next sample with the new sample's
//!   Q̂ as the target (semi-gradient): Δw_c = h_c e_c ∂Q̂(k)/∂w_c, λ = 0.9.
//! - *Actor update (47)-(49).* Δw_a = −h_a Q̂ (∂Q̂/∂F_D)(∂F_D/∂w_a), C2's part of u held
//!   (none where the valve saturates).
//! - *Learning steps.* Sec. 5's h_c = h_a = 0.01 belong to its own, unprinted scaling of the
//!   networks' inputs and of δ. Here they are 1e-7 each: of the decades 1e-3 .. 1e-9, the
//!   largest at which the online laws kept C2 inside its angle barrier on both validation
//!   episodes of the training loop (at 1e-6 one left it after 13.5 s, at 1e-3 .. 1e-5 both
//!   or one within 5-13 s), measured on the training loop, before any test scenario ran.
//! - *Offline weights.* Read at initialisation from `weights_file` in the FMU's resources
//!   (format `manip001_ac/2`, written by `scripts/train-001`: policy iteration, eqs. (36)-(40),
//!   in JAX, `tests/training/train_001.py`, whose per-sample laws are tested against this
//!   module's backpropagation); every shape and value is checked. With `adapt_online`
//!   (default) both networks keep learning by (42)-(49); off, F_D uses the offline weights
//!   unchanged (the ablation). The weights are FMU state.

use crate::manip001::{manip001_inputs, report_joint_saturation};
use crate::manip001_ppc::{self, compensation, ppc_variables, Manip001Ppc, Params};
use fmu_core::{Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, VariableSet};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The format tag a weights file must carry.
pub const FORMAT: &str = "manip001_ac/2";
/// The shipped offline weights (resources/manip001_ac/).
pub const WEIGHTS: &str = "weights.json";
/// Hidden units per layer (Sec. 3.4: 2 × 64).
pub const HIDDEN: usize = 64;
/// Actor inputs x_a: five per joint.
pub const ACTOR_IN: usize = 10;
/// Critic inputs x_c = [x_a, u]: x_a, then u per joint as its two parts, C2's and F_D.
pub const CRITIC_IN: usize = 14;
const S1: f64 = 180.0 / core::f64::consts::PI;

ppc_variables! {
    /// Variables of C3: C2's (same order and value references), then the compensator's.
    pub enum V {
        // ----- outputs -----------------------------------------------------------------------
        /// Boom compensation F_D1 (V), eq. (30) (Fig. 11).
        fd1 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::V),
        /// Arm compensation F_D2 (V).
        fd2 = ::fmu_core::Var::REAL.output().discrete().unit(&::fmu_core::units::V),
        /// Critic's Q-value of the last sample, eq. (41).
        q_hat = ::fmu_core::Var::REAL.output().discrete(),
        /// Stage cost delta of the last sample, eq. (31).
        stage_cost = ::fmu_core::Var::REAL.output().discrete(),

        // ----- parameters --------------------------------------------------------------------
        /// Offline weights (format manip001_ac/1), relative to the FMU's resources (or absolute).
        weights_file = ::fmu_core::Var::string(WEIGHTS).parameter(),
        /// Online adaptation of the actor and critic, eqs. (42)-(49); false = frozen offline weights.
        adapt_online = ::fmu_core::Var::boolean(true).parameter(),
        /// Critic learning step h_c of the online adaptation (Sec. 5 prints 0.01 for its own,
        /// unprinted scaling; see the module documentation).
        h_c = ::fmu_core::Var::real(1e-7).tunable().range(0.0, 10.0),
        /// Actor learning step h_a of the online adaptation (Sec. 5 prints 0.01).
        h_a = ::fmu_core::Var::real(1e-7).tunable().range(0.0, 10.0),
        /// Discount factor lambda, 0 < lambda < 1 (Sec. 5: 0.9).
        lambda = ::fmu_core::Var::real(0.9).tunable().range(0.0, 0.999),
        // Not printed (M is "3 x 3 semipositive definite"): see the module documentation.
        /// Stage-cost weight of z1^2 (z1 in deg), eq. (31).
        m_z1 = ::fmu_core::Var::real(100.0).tunable().range(0.0, 1e9),
        /// Stage-cost weight of z2^2 (z2 in deg/s).
        m_z2 = ::fmu_core::Var::real(0.1).tunable().range(0.0, 1e9),
        /// Stage-cost weight of z3^2 (z3 in kN).
        m_z3 = ::fmu_core::Var::real(0.1).tunable().range(0.0, 1e9),
        /// Stage-cost weight P of u^2 (u in V).
        p_u = ::fmu_core::Var::real(1e-3).tunable().range(0.0, 1e9),
        /// Scale (deg) of the angle error e1 in x_a: the feature is e1 / e_ref.
        e_ref = ::fmu_core::Var::real(0.1).parameter().range(1e-6, 1e3),
        // Not printed: see the module documentation and the sample.
        /// Time constant (s) of the fade-in 1 - exp(-t / fd_ramp) of F_D from the start; 0 = none.
        fd_ramp = ::fmu_core::Var::real(2.0).parameter().unit(&::fmu_core::units::S).range(0.0, 100.0),
        /// Largest compensation |F_D| (V): fd_max tanh(o / fd_max) of the actor's output o.
        fd_max = ::fmu_core::Var::real(0.02).parameter().unit(&::fmu_core::units::V).range(1e-6, 10.0),
    }
}

/// One dense layer: `w[i][j]` from input `j` to unit `i`, bias `b[i]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dense {
    pub w: Vec<Vec<f64>>,
    pub b: Vec<f64>,
}

/// Two tanh hidden layers and a linear output layer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Net {
    pub layers: Vec<Dense>,
}

impl Net {
    /// The layer sizes, inputs first (`[10, 64, 64, 2]`).
    pub fn shape(&self) -> Vec<usize> {
        let mut s = vec![self
            .layers
            .first()
            .and_then(|l| l.w.first())
            .map_or(0, Vec::len)];
        s.extend(self.layers.iter().map(|l| l.b.len()));
        s
    }

    /// Checks the shape `want` and that every value is finite.
    fn check(&self, name: &str, want: &[usize]) -> Result<(), String> {
        if self.layers.len() + 1 != want.len() {
            return Err(format!(
                "{name}: {} layers, expected {}",
                self.layers.len(),
                want.len() - 1
            ));
        }
        for (k, l) in self.layers.iter().enumerate() {
            let (n_in, n_out) = (want[k], want[k + 1]);
            if l.w.len() != n_out || l.b.len() != n_out {
                return Err(format!(
                    "{name}: layer {}: {} weight rows and {} biases, expected {n_out}",
                    k + 1,
                    l.w.len(),
                    l.b.len()
                ));
            }
            for (i, row) in l.w.iter().enumerate() {
                if row.len() != n_in {
                    return Err(format!(
                        "{name}: layer {}: unit {} has {} weights, expected {n_in}",
                        k + 1,
                        i + 1,
                        row.len()
                    ));
                }
            }
            if !l.w.iter().flatten().chain(&l.b).all(|x| x.is_finite()) {
                return Err(format!("{name}: layer {}: a non-finite value", k + 1));
            }
        }
        Ok(())
    }

    /// The activations of every layer, the input first and the (linear) output last.
    pub fn forward(&self, x: &[f64]) -> Vec<Vec<f64>> {
        let mut acts = vec![x.to_vec()];
        for (k, l) in self.layers.iter().enumerate() {
            let a = acts.last().expect("the input is there");
            let last = k + 1 == self.layers.len();
            let out: Vec<f64> =
                l.w.iter()
                    .zip(&l.b)
                    .map(|(row, b)| {
                        let s = row.iter().zip(a).map(|(w, x)| w * x).sum::<f64>() + b;
                        if last {
                            s
                        } else {
                            s.tanh()
                        }
                    })
                    .collect();
            acts.push(out);
        }
        acts
    }

    /// Backpropagates `g` = ∂E/∂output through the activations `acts` of [`Net::forward`];
    /// with `step` ≠ 0 the weights move by `−step ∂E/∂w`. Returns ∂E/∂input (before the move).
    pub fn backward(&mut self, acts: &[Vec<f64>], g: &[f64], step: f64) -> Vec<f64> {
        let mut g = g.to_vec();
        let n = self.layers.len();
        for k in (0..n).rev() {
            // g is ∂E/∂(layer k's output); through tanh unless it is the output layer.
            if k + 1 != n {
                for (gi, a) in g.iter_mut().zip(&acts[k + 1]) {
                    *gi *= 1.0 - a * a;
                }
            }
            let input = &acts[k];
            let l = &mut self.layers[k];
            let mut g_in = vec![0.0; input.len()];
            for (i, row) in l.w.iter().enumerate() {
                for (j, w) in row.iter().enumerate() {
                    g_in[j] += w * g[i];
                }
            }
            if step != 0.0 {
                for (i, row) in l.w.iter_mut().enumerate() {
                    for (w, x) in row.iter_mut().zip(input) {
                        *w -= step * g[i] * x;
                    }
                    l.b[i] -= step * g[i];
                }
            }
            g = g_in;
        }
        g
    }

    fn finite(&self) -> bool {
        self.layers
            .iter()
            .all(|l| l.w.iter().flatten().chain(&l.b).all(|x| x.is_finite()))
    }
}

/// A weights file: the actor and the critic, and how they were made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WeightsFile {
    pub format: String,
    /// Free text: the command that wrote the file, the training's figures.
    #[serde(default)]
    pub comment: String,
    pub actor: Net,
    pub critic: Net,
}

impl WeightsFile {
    /// Parses and checks a weights file (`source` names it in errors).
    pub fn parse(text: &str, source: &str) -> Result<WeightsFile, String> {
        let w: WeightsFile =
            serde_json::from_str(text).map_err(|e| format!("{source}: not a weights file: {e}"))?;
        if w.format != FORMAT {
            return Err(format!(
                "{source}: format '{}', expected '{FORMAT}'",
                w.format
            ));
        }
        w.actor
            .check("actor", &[ACTOR_IN, HIDDEN, HIDDEN, 2])
            .and_then(|_| w.critic.check("critic", &[CRITIC_IN, HIDDEN, HIDDEN, 1]))
            .map_err(|e| format!("{source}: {e}"))?;
        Ok(w)
    }
}

/// Reads and checks the weights file `file` (relative to `resources`, or absolute).
pub fn load_weights(file: &str, resources: Option<&Path>) -> Result<WeightsFile, String> {
    let r = fmu_core::resource::read_resource("weights_file", file, resources)?;
    WeightsFile::parse(&r.text, &r.source)
}

/// Compensator parameters of one sample.
#[derive(Debug, Clone, Copy)]
struct AcParams {
    adapt: bool,
    h_c: f64,
    h_a: f64,
    lambda: f64,
    m: [f64; 3],
    p_u: f64,
    fd_max: f64,
    fd_ramp: f64,
    e_ref: f64,
}

impl AcParams {
    fn read(v: &Values<V>) -> AcParams {
        AcParams {
            adapt: v.boolean(V::adapt_online),
            h_c: v.real(V::h_c),
            h_a: v.real(V::h_a),
            lambda: v.real(V::lambda),
            m: [v.real(V::m_z1), v.real(V::m_z2), v.real(V::m_z3)],
            p_u: v.real(V::p_u),
            fd_max: v.real(V::fd_max),
            fd_ramp: v.real(V::fd_ramp),
            e_ref: v.real(V::e_ref),
        }
    }
}

/// C2's values (the first `manip001_ppc::V::DECLS.len()` entries of C3's, same order).
fn ppc_values(values: &Values<V>) -> Values<manip001_ppc::V> {
    let mut out = Values::<manip001_ppc::V>::start();
    for i in 0..manip001_ppc::V::DECLS.len() {
        if let (Some(dst), Some(src)) = (out.get_mut(i), values.get(i)) {
            *dst = src.clone();
        }
    }
    out
}

/// Copies C2's outputs back into C3's values.
fn copy_back(ppc: &Values<manip001_ppc::V>, values: &mut Values<V>) {
    for i in 0..manip001_ppc::V::DECLS.len() {
        if let (Some(dst), Some(src)) = (values.get_mut(i), ppc.get(i)) {
            *dst = src.clone();
        }
    }
}

/// The seed-001 C3 controller: C2's state and both networks (the whole FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manip001Ac {
    core: Manip001Ppc,
    /// The offline weights as read, with the file name they were read under.
    offline: Option<(String, WeightsFile)>,
    actor: Net,
    critic: Net,
    /// x_c, δ of the last sample (the critic's temporal difference needs them at the next).
    prev: Option<(Vec<f64>, f64)>,
    fd: [f64; 2],
    q_hat: f64,
    delta: f64,
}

impl Manip001Ac {
    /// The actor and critic as they are now (the offline weights plus any online learning).
    pub fn networks(&self) -> (&Net, &Net) {
        (&self.actor, &self.critic)
    }

    fn empty(t0: f64, w0: f64) -> Manip001Ac {
        let net = Net { layers: Vec::new() };
        Manip001Ac {
            core: Manip001Ppc::fresh(t0, w0),
            offline: None,
            actor: net.clone(),
            critic: net,
            prev: None,
            fd: [0.0; 2],
            q_hat: 0.0,
            delta: 0.0,
        }
    }

    /// One sample: the actor's F_D, C2's sample with F_D added (eq. (30)), the stage cost and
    /// the critic's Q̂, and with `adapt` the updates (42)-(49). Returns the unsaturated u (V).
    fn sample(
        &mut self,
        p: &Params,
        a: &AcParams,
        inp: &crate::manip001::Inputs,
        comp: [f64; 2],
        t: f64,
    ) -> Result<[f64; 2], String> {
        let man = &p.man;
        // The angles as C2 sees them: through its observer (the raw ones carry the sensor noise).
        let q = self.core.observed_angles(p, inp, t);
        let mut xa = Vec::with_capacity(CRITIC_IN);
        for (i, qi) in q.into_iter().enumerate() {
            let x3 = man.cyls[i].force(inp.p[2 * i], inp.p[2 * i + 1]);
            xa.extend([
                qi,
                10.0 * inp.qd[i],
                x3 / 1e4,
                (qi - inp.r[i][0]) * S1 / a.e_ref,
                inp.r[i][0],
            ]);
        }
        // Eq. (46): the actor's output, kept inside ±fd_max.
        let acts_a = self.actor.forward(&xa);
        let o = &acts_a[acts_a.len() - 1];
        // Faded in over `fd_ramp` from the start: C2 at rest on the reference does not take a
        // step of F_D at t = 0 (measured with fd_max = 0.05 V: the frozen offline actor's
        // ±0.05 V at once drives the sine scenario off its bounds within 0.1 s; faded in it
        // holds).
        let ramp = if a.fd_ramp > 0.0 {
            -(-(t - self.core.t0).max(0.0) / a.fd_ramp).exp_m1()
        } else {
            1.0
        };
        let fd = [0, 1].map(|i| ramp * a.fd_max * (o[i] / a.fd_max).tanh());
        let u_unsat = self
            .core
            .sample(p, inp, t, [fd[0] + comp[0], fd[1] + comp[1]])?;
        let u = self.core.u;
        // Eq. (31) in deg, deg/s, kN (diag: z2 in rad/s, z3 in N).
        let d = self.core.diag;
        let mut delta = 0.0;
        for i in 0..2 {
            let z = [xa[5 * i + 3] * a.e_ref, d[3 + i] * S1, d[5 + i] / 1e3];
            delta += a.m[0] * z[0] * z[0] + a.m[1] * z[1] * z[1] + a.m[2] * z[2] * z[2];
            delta += a.p_u * u[i] * u[i];
        }
        // u per joint as C2's part (u − F_D, V / 10) and F_D (V / fd_max): the compensator's
        // share is 1/500 of the valve's range, too small an input beside u / 10 for the
        // critic to resolve its effect.
        let mut xc = xa.clone();
        xc.extend([(u[0] - fd[0]) / 10.0, (u[1] - fd[1]) / 10.0]);
        xc.extend([fd[0] / a.fd_max, fd[1] / a.fd_max]);
        let acts_c = self.critic.forward(&xc);
        let q = acts_c[acts_c.len() - 1][0];
        if a.adapt {
            // The critic of this sample (before its update below) for the actor's gradient.
            let mut critic_k = self.critic.clone();
            // Eqs. (42)-(45): e_c = δ(k−1) + λ Q̂(k) − Q̂(k−1); E_c = e_c²/2 descends in the
            // weights of Q̂(k−1) (the target λ Q̂(k) held).
            if let Some((xc_prev, delta_prev)) = self.prev.take() {
                let acts_p = self.critic.forward(&xc_prev);
                let q_prev = acts_p[acts_p.len() - 1][0];
                let e_c = delta_prev + a.lambda * q - q_prev;
                // ∂E_c/∂Q̂(k−1) = −e_c.
                self.critic.backward(&acts_p, &[-e_c], a.h_c);
            }
            // Eqs. (47)-(49): E_a = Q̂²/2; ∂E_a/∂F_D = Q̂ ∂Q̂/∂F_D (C2's part held), through
            // the critic at the sample (its weights before this sample's update: acts_c); none
            // where the valve saturates (F_D does not reach it).
            let g_in = critic_k.backward(&acts_c, &[q], 0.0);
            let mut g_o = [0.0; 2];
            for i in 0..2 {
                let du_dfd = if u_unsat[i].abs() < 10.0 { 1.0 } else { 0.0 };
                let dfd_do = ramp * (1.0 - (o[i] / a.fd_max).tanh().powi(2));
                g_o[i] = g_in[ACTOR_IN + 2 + i] / a.fd_max * du_dfd * dfd_do;
            }
            self.actor.backward(&acts_a, &g_o, a.h_a);
        }
        self.prev = Some((xc, delta));
        self.fd = fd;
        self.q_hat = q;
        self.delta = delta;
        Ok(u_unsat)
    }

    fn write_outputs(&self, values: &mut Values<V>) {
        let mut pv = ppc_values(values);
        self.core.write_outputs(&mut pv);
        copy_back(&pv, values);
        values.set_real(V::fd1, self.fd[0]);
        values.set_real(V::fd2, self.fd[1]);
        values.set_real(V::q_hat, self.q_hat);
        values.set_real(V::stage_cost, self.delta);
    }
}

impl Model for Manip001Ac {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "manip001_ac",
        name: "Seed 001 prescribed performance + RBF + actor-critic compensator (C3)",
        description: "Controller C3 of seed 001: C2 (eqs. (10)-(29)) plus the actor-critic \
                      disturbance compensator F_D of Sec. 3.4, eqs. (30)-(49), with offline \
                      weights from the FMU's resources and optional online adaptation",
        seed: "001",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 3,
        documentation: "u = C2's command (27) + F_D (30), |F_D| < fd_max = 0.02 V. Stage cost \
            delta = sum over joints of Z^T M Z + P u^2, Z = [z1 deg, z2 deg/s, z3 kN], M = \
            diag(100, 0.1, 0.1), P = 1e-3 (31). Critic Q(x_c), x_c = [x_a, (u - F_D)/10, \
            F_D/fd_max], actor F_D(x_a), x_a = [q, 10 q', x3/10 kN, e1/e_ref, q_d] per joint \
            (q, e1 through C2's angle observer, e_ref = 0.1 deg); both 2 x 64 tanh hidden \
            layers, linear output (41), (46). Online (adapt_online): e_c = delta(k-1) + lambda \
            Q(k) - Q(k-1), critic descends e_c^2/2 with h_c (42)-(45), actor descends Q^2/2 \
            through the critic's F_D gradient with h_a (47)-(49), h_c = h_a = 1e-7, lambda = \
            0.9. Offline weights: weights_file (format manip001_ac/2) in the resources, written \
            by scripts/train-001 (policy iteration). C2's parameters and outputs as in manip001_ppc. Weights are \
            part of the FMU state.",
    };

    fn instantiate(values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Manip001Ac::empty(ctx.start_time, values.real(V::w0)))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        let pv = ppc_values(values);
        let p = Params::read(&pv);
        if values.real(V::centre_min) >= values.real(V::centre_max) {
            return Err("manip001_ac: centre_min must be below centre_max".into());
        }
        let file = values.string(V::weights_file).to_owned();
        let offline = match self.offline.take() {
            Some((f, w)) if f == file => (f, w),
            _ => (
                file.clone(),
                load_weights(&file, ctx.resources).map_err(|e| format!("manip001_ac: {e}"))?,
            ),
        };
        let mut fresh = Manip001Ac::empty(ctx.start_time, values.real(V::w0));
        fresh.actor = offline.1.actor.clone();
        fresh.critic = offline.1.critic.clone();
        fresh.offline = Some(offline);
        let inp = manip001_inputs!(values, V);
        let mut preview = fresh.clone();
        preview
            .sample(
                &p,
                &AcParams::read(values),
                &inp,
                compensation(&pv),
                ctx.start_time,
            )
            .map_err(|e| format!("manip001_ac: {e}"))?;
        preview.write_outputs(values);
        *self = fresh;
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        StepError::check_interval("manip001_ac", t, h)?;
        let pv = ppc_values(values);
        let p = Params::read(&pv);
        let a = AcParams::read(values);
        if let Some(due) = self.core.clock.due(p.ts, t, h)? {
            let inp = manip001_inputs!(values, V);
            let mut next = self.clone();
            let u_unsat = next
                .sample(&p, &a, &inp, compensation(&pv), t)
                .map_err(|e| StepError::Discard(format!("manip001_ac: {e}")))?;
            next.core.clock.take(due);
            let finite = u_unsat
                .iter()
                .chain(next.core.diag.iter())
                .chain(&[next.q_hat, next.delta])
                .all(|x| x.is_finite())
                && next
                    .core
                    .w1
                    .iter()
                    .chain(next.core.w2.iter())
                    .all(|w| w[0].is_finite() && w[1].is_finite())
                && next.actor.finite()
                && next.critic.finite();
            if !finite {
                return Err(StepError::Discard(format!(
                    "manip001_ac: the command, the estimates or the networks became non-finite \
                     at t = {t} s"
                )));
            }
            next.core.saturated = report_joint_saturation(
                "manip001_ac",
                self.core.saturated,
                next.core.u,
                u_unsat,
                t,
                ctx,
            );
            *self = next;
        }
        self.write_outputs(values);
        Ok(())
    }
}

/// Seeded networks of the right shapes for the tests (splitmix64; uniform ±1/√fan-in, the
/// actor's output layer scaled by 0.01). The shipped weights come from `scripts/train-001`.
#[cfg(test)]
fn initial_weights(seed: u64) -> WeightsFile {
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut net = |shape: &[usize], out_scale: f64| Net {
        layers: (0..shape.len() - 1)
            .map(|k| {
                let s = 1.0 / (shape[k] as f64).sqrt()
                    * if k + 2 == shape.len() { out_scale } else { 1.0 };
                Dense {
                    w: (0..shape[k + 1])
                        .map(|_| (0..shape[k]).map(|_| s * next()).collect())
                        .collect(),
                    b: vec![0.0; shape[k + 1]],
                }
            })
            .collect(),
    };
    let actor = net(&[ACTOR_IN, HIDDEN, HIDDEN, 2], 0.01);
    let critic = net(&[CRITIC_IN, HIDDEN, HIDDEN, 1], 1.0);
    WeightsFile {
        format: FORMAT.to_owned(),
        comment: format!("initial_weights({seed})"),
        actor,
        critic,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_core::VariableSet;

    fn resources() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/manip001_ac")
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Manip001Ac>().unwrap();
    }

    /// C2's variables come first, in C2's order: C2's core runs on C3's values unchanged.
    #[test]
    fn c2_variables_are_a_prefix() {
        let n = manip001_ppc::V::DECLS.len();
        let a: Vec<_> = manip001_ppc::V::DECLS
            .iter()
            .map(|d| (d.name, d.causality, d.unit.map(|u| u.name)))
            .collect();
        let b: Vec<_> = V::DECLS[..n]
            .iter()
            .map(|d| (d.name, d.causality, d.unit.map(|u| u.name)))
            .collect();
        assert_eq!(a, b);
        assert!(V::DECLS.len() > n);
    }

    /// The shipped weights load with the shapes of Sec. 3.4; a wrong shape, format or missing
    /// file is an error naming it.
    #[test]
    fn weights_file_is_checked() {
        let w = load_weights(WEIGHTS, Some(&resources())).unwrap();
        assert_eq!(w.actor.shape(), [10, 64, 64, 2]);
        assert_eq!(w.critic.shape(), [14, 64, 64, 1]);
        let e = load_weights("none.json", Some(&resources())).unwrap_err();
        assert!(e.contains("cannot read weights_file 'none.json'"), "{e}");
        assert!(load_weights(WEIGHTS, None)
            .unwrap_err()
            .contains("no resource location"));
        let mut bad = initial_weights(1);
        bad.critic.layers[1].w[3] = vec![1.0, 2.0];
        let e = WeightsFile::parse(&serde_json::to_string(&bad).unwrap(), "bad").unwrap_err();
        assert!(e.contains("critic: layer 2: unit 4 has 2 weights"), "{e}");
        let mut bad = initial_weights(1);
        bad.format = "x".into();
        let e = WeightsFile::parse(&serde_json::to_string(&bad).unwrap(), "bad").unwrap_err();
        assert!(e.contains("format 'x'"), "{e}");
        let mut bad = initial_weights(1);
        bad.actor.layers[0].b[0] = f64::NAN;
        assert!(
            serde_json::to_string(&bad).is_err() || {
                let t = serde_json::to_string(&bad).unwrap();
                WeightsFile::parse(&t, "bad").is_err()
            }
        );
    }

    /// Backpropagation agrees with finite differences (inputs and a weight).
    #[test]
    fn gradients_match_finite_differences() {
        let w = initial_weights(7);
        let mut net = w.critic.clone();
        let x: Vec<f64> = (0..CRITIC_IN).map(|i| 0.1 * i as f64 - 0.5).collect();
        let acts = net.forward(&x);
        let g = net.backward(&acts, &[1.0], 0.0);
        let eps = 1e-6;
        for j in [0, 5, 11] {
            let mut xp = x.clone();
            xp[j] += eps;
            let mut xm = x.clone();
            xm[j] -= eps;
            let fd = (net.forward(&xp)[3][0] - net.forward(&xm)[3][0]) / (2.0 * eps);
            assert!((fd - g[j]).abs() < 1e-6, "{j}: {fd} {}", g[j]);
        }
        // A step of h on E = out: out falls by about h |∂out/∂w|².
        let before = net.forward(&x)[3][0];
        net.backward(&acts, &[1.0], 1e-3);
        assert!(net.forward(&x)[3][0] < before);
    }

    /// State round trip: the networks are part of the state; initialisation loads the file and
    /// online adaptation moves the weights, frozen it does not.
    #[test]
    fn adaptation_moves_the_weights_only_when_on() {
        // The Sec. 5 reference at t = 0 (rad): 10 sin(8) + 25 and 25 sin(10.5) - 59.8 deg.
        let deg = core::f64::consts::PI / 180.0;
        let r = [
            [(25.0 + 10.0 * 8.0f64.sin()) * deg],
            [(-59.8 + 25.0 * 10.5f64.sin()) * deg],
        ];
        for adapt in [true, false] {
            let mut v = Values::<V>::start();
            v.set_boolean(V::adapt_online, adapt);
            let res = resources();
            let mut events = Vec::new();
            let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
            let mut c = Manip001Ac::instantiate(&v, &mut ctx).unwrap();
            v.set_real(V::q1_d, r[0][0]);
            v.set_real(V::q2_d, r[1][0]);
            v.set_real(V::q1, r[0][0] + 0.001);
            v.set_real(V::q2, r[1][0] - 0.001);
            for (var, x) in [(V::p11, 6e6), (V::p12, 2e6), (V::p21, 3e6), (V::p22, 4e6)] {
                v.set_real(var, x);
            }
            c.initialize(&mut v, &mut ctx).unwrap();
            let w0 = load_weights(WEIGHTS, Some(&res)).unwrap();
            assert_eq!(c.actor, w0.actor);
            for k in 0..5 {
                c.step(&mut v, k as f64 * 0.01, 0.01, &mut ctx).unwrap();
            }
            assert_eq!(c.actor != w0.actor, adapt);
            assert_eq!(c.critic != w0.critic, adapt);
            assert!(v.real(V::u1).is_finite() && v.real(V::fd1).abs() <= 0.02);
            let bytes = postcard::to_allocvec(&c).unwrap();
            let back: Manip001Ac = postcard::from_bytes(&bytes).unwrap();
            assert_eq!(back, c);
        }
    }
}
