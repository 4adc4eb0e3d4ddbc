//! Seed 000: the inlet-flow controller of eqs. (17)-(43) (time-varying secant barrier
//! Lyapunov functions, TSBLF, with RBF networks) and the adaptive return-pressure controller of
//! eqs. (52)-(53), per joint, for the `excavator000` plant. Gains of Sec. V: k_i1 = 9,
//! k_i2 = 11, γ1 = 0.8, γ2 = 2; 32-node RBF with W0 = 0.2, ε0 = 0, η_w = 1, η_ε = 200,
//! σ_w = 0.15, σ_ε = 0.12, centres over [−1.5, 1.5]; F1 = 0.1e^−0.8t + 0.01,
//! F2 = 0.8e^−t + 0.1, F3 = 1.2e^−0.8t + 1.1; pressure loop P2d = 2 MPa, k1 = 30, k2 = 12,
//! ω_p = diag(1.2, 3), Γ_p = diag(1e−8, 2.2e−3).
//!
//! The same module builds the paper's two comparison controllers on the same cascade and
//! interface, differing only in the error-shaping law ([`crate::excavator000::Law`]):
//! `excavator000_tlblf` (eqs. (61)-(63): logarithmic barrier, stabiliser `k_lin e`) and
//! `excavator000_smc` (eqs. (58)-(60): no barrier, `k_lin e`, networks driven by the errors).
//!
//! # Departures from the print, each measured on the ISSA trench (nominal plant, 1 ms)
//!
//! - **Valve-lag compensation** (`tau_valve`, `tau_close`): the paper's valves are static, the
//!   plant's lag 20 ms; uncompensated, the cascade diverges within 0.2 s. The controller runs
//!   the lag on its own commands and asks for the opening that makes the modelled spool follow
//!   with 10 ms (5 ms and 15 ms both leave F1 on some joint: the margin is narrow).
//! - **Adaptation gains** η_w = 0.1, η_ε = 0.2 instead of 1 and 200 (units unstated in the
//!   paper; at the printed values the bias estimate swings between its projection bounds).
//! - **e3 in units of 10 MPa** of cap-side pressure (`x3_scale`).
//! - The test `printed_gains_leave_the_bound` keeps the printed set's failure on record.
//! - **Valve-bandwidth rule** (`valve_bandwidth`, on; issue 20, stated before it was first
//!   run). The step-3 cross term `c23` that cancels the step-2 coupling closes, with it, a
//!   coupled mode of frequency `k √r` (linearised: `K` the joint's acceleration per unit of e3,
//!   `r = (F3/F2)²` for the barrier laws, 1 for the SMC): about 1.8e3 rad/s on the bucket under
//!   the barrier laws. No valve with a 20 ms lag follows that; with the full cancellation the
//!   stick's and bucket's commands switch bang-bang between their limits. The rule scales `c23`
//!   by `min(1, (ω_v / K √r)²)`, `ω_v = 1/tau_valve`: the same rule for the three laws, each
//!   with its own `r`, inactive with static valves (`tau_valve = 0`) and on a joint that is
//!   slow enough already. What it leaves uncancelled is outside the proof of eq. (44).
//!
//! With these defaults all three controllers keep `|e1| < F1(t)` on every joint at every sample
//! of the rig trench, and their commands reverse below the valve's corner frequency
//! (`seed000_valve_bandwidth_rule_stops_the_rig_trenchs_chatter` in fmu-pack/tests; with
//! `valve_bandwidth = false` the stick's and bucket's commands reverse tens of times a
//! second).
//!
//! # Design
//!
//! States per joint `x1 = q` (rad), `x2 = q̇` (rad/s), `x3 = P1 A1 − P2 A2` (N). The
//! controller's nominal model is the plant's own code with its default parameters
//! ([`crate::excavator000::Nominal`]): `M(q)`, `N1 = C q̇ + B q̇ + G`, the (diagonal) `J_ha`,
//! strokes and volumes. The arm is coupled through `M`: the virtual control (31) is evaluated
//! as a vector, `τ_d = M a_d + N1`, `α2_i = τ_d,i / J_ii`.
//!
//! ```text
//! (25)-(27)  e1 = q − x_d,   α1 = ẋ_d + (Ḟ1/F1) e1 − S(e1, F1)
//! (29)-(31)  e2 = q̇ − α1,   a_d = α̇1 + (Ḟ2/F2) e2 − S(e2, F2) + c12 − f̂1,   α2 = (M a_d + N1)/J
//! (38)-(40)  e3 = (x3 − α2)/(A1 s3),  ė3,d = α̇2/(A1 s3) + (Ḟ3/F3) e3 − S(e3, F3) + c23 − f̂2
//!            S(e, F) = 2F/(π sec) [k1 (sec^γ1 − 1)/tan + k2 (sec^γ2 − 1)/tan]   (0 at e = 0)
//! (33)-(34), (42)-(43)  Ŵ̇ = η_w (π sec tan / 2F) φ − σ_w Ŵ,   ε̂̇ = η_ε (π sec tan / 2F) − σ_ε ε̂
//! ```
//!
//! - **What the networks estimate.** The print lumps `α̇1`, `α̇2` and the step-coupling terms
//!   into `f1`, `f2` and leaves them to the networks. Here `α̇1`, `α̇2` are computed (central
//!   differences, 1e-6 s, of the same function along the nominal flow: `q̇`, the nominal
//!   `q̈ = M⁻¹(J x3 − N1) + f̂1`, the reference's Taylor polynomial; the estimates are held) and
//!   the coupling terms are cancelled explicitly: `c12 = −(F2 sec1 tan1)/(F1 sec2) · e2/tan2`,
//!   `c23 = −(F3 sec2 tan2)/(F2 sec3) K e3/tan3` with `K = (M⁻¹)_ii J_i A1 s3` (the diagonal
//!   of the coupling; the off-diagonal inertia coupling is left to the networks). The networks
//!   estimate only what the nominal model does not know: `f̂1` the unknown joint acceleration
//!   (`M⁻¹(N2 + d1)`, rad/s²), `f̂2` the unknown force rate (`d2 − g4`, in `e3`'s unit per s).
//!   Inputs: `φ(q_i)` for `f̂1`, `φ(q̇_i)` for `f̂2` (the print's `φ(x1)`, `φ(x2)`); width
//!   σ = 0.1 (not given; about the centre spacing 3/31).
//! - **Units.** `e1` in rad, `e2` in rad/s (the initial errors
//!   0.0044/0.0042/0.0082 rad sit inside F1(0) = 0.11 only in rad).
//! - **x3 scaling.** F3 = 1.1 cannot be in N for forces of 1e5 N. `e3` is taken as a cap-side
//!   pressure, `x3 / (A1 · x3_scale)` with `x3_scale = 10 MPa` (a parameter): then
//!   F3∞ = 11 MPa (95 kN on the boom's 105 mm bore, half its 186 kN holding force) and
//!   F3(0) = 23 MPa. In kN F3∞ would be 0.13 MPa, below what a valve with a 20 ms lag can hold
//!   against the plant's d2 of 1e5 N/s; 1 MPa units were tried first and leave e1 outside F1
//!   (measured); a pressure is the unit the pressure loop and the sensors work in.
//! - **Chamber roles (switching).** The print controls the cap side's inflow and holds the rod
//!   side at P2d. The rod side at 2 MPa can pull only 9.6 kN; the stick starts in tension
//!   (−35 kN) and the bucket too (−4.7 kN). The flow-controlled chamber follows the sign of the
//!   feedforward force F_ff = (M(q) ẍ_d + N1(q, q̇)) / J, the force the reference needs, not
//!   of the required force α2 (which contains the error feedback and would switch with e2):
//!   cap side for F_ff > +h, rod side for F_ff < −h (hysteresis h = `switch_band`, 2 kN), the
//!   other chamber held at 2 MPa by the pressure loop. Every switch is logged (`ctx.event`) and
//!   shown in `active_<joint>`.
//! - **Return-pressure loop (52)-(53)** on the held chamber b, `z_p = P_b − P_bd`, with the
//!   volume balance `V_b Ṗ_b = θ_β (w_b − Q_out) − θ_Q` (`w_2 = A2 ẋ`, `w_1 = −A1 ẋ`, `Q_out` the
//!   flow out of the chamber): `Q_out = w_b − θ̂_Q/θ̂_β − V_b Ṗ_bd/θ̂_β + (k1 + k2) V_b z_p/θ_β,min`.
//!   Adaptation `θ̂̇ = Proj(Γ_p ω_p φ z_p)`, `φ = [w_b − Q_out, −1]`, in the units the gains
//!   fit (pressure MPa, flow L/min, θ_β in MPa, θ_Q in MPa·L/min; the print gives none): with
//!   Γ_p = diag(1e−8, 2.2e−3) the estimates move very little. Projection onto
//!   `θ_β ∈ [theta_beta_min, theta_beta_max]`, `|θ_Q| ≤ theta_q_max`.
//! - **Flows to openings.** The force channel's flow follows from (38) with the held chamber's
//!   commanded flow: cap side active `Q1 = A1 ẋ + V1/(βA1) (ẋ3,d + βA2/V2 (Q2 + A2 ẋ))`, rod side
//!   active `Q2 = −A2 ẋ + V2/(βA2) (βA1/V1 (Q1 − A1 ẋ) − ẋ3,d)` (flows into the chambers), then
//!   [`crate::excavator000::opening`] with the measured pressures; clamps are counted.
//!
//! # Implementation
//!
//! Sampled (`ts` = 1 ms, [`crate::sampling`]); the estimates integrate by forward Euler over the
//! time elapsed since the previous sample. Outputs at the end of each step: the bounds `F_i`
//! (SI: `bound3` in Pa), the reference extrapolated to `t + h` (`q_d`, from its derivatives)
//! and `q_d ± F1` (`q_lo`, `q_hi`, for the scenario's barrier band). Errors, estimates and
//! openings are those of the last sample. An error at or beyond its bound is evaluated at
//! ±0.99 F (finite command, event on leaving and on returning).
//!
//! **Reference.** The inputs `x_d_<joint>` and their three derivatives (rad, rad/s, rad/s2,
//! rad/s3) are the outputs of the `joint_reference` FMU, named alike.

use crate::excavator000::{
    opening, Barrier, Boundary, Law, Nominal, Rbf, RbfGains, RbfLayer, State, JOINTS,
};
use crate::sampling::SampleClock;
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

variables! {
    /// Variables of the seed-000 TSBLF controller.
    pub enum V {
        // ----- inputs: the reference (the joint_reference FMU's outputs) -------------------
        /// Reference boom angle x_d (rad).
        x_d_boom = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Reference boom rate (rad/s).
        x_d_dot_boom = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Reference boom acceleration (rad/s2).
        x_d_ddot_boom = Var::real(0.0).input().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Reference boom jerk (rad/s3).
        x_d_dddot_boom = Var::real(0.0).input().unit(&units::RAD_PER_S3).nominal(1.0),
        /// Reference stick angle x_d (rad).
        x_d_stick = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Reference stick rate (rad/s).
        x_d_dot_stick = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Reference stick acceleration (rad/s2).
        x_d_ddot_stick = Var::real(0.0).input().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Reference stick jerk (rad/s3).
        x_d_dddot_stick = Var::real(0.0).input().unit(&units::RAD_PER_S3).nominal(1.0),
        /// Reference bucket angle x_d (rad).
        x_d_bucket = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Reference bucket rate (rad/s).
        x_d_dot_bucket = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Reference bucket acceleration (rad/s2).
        x_d_ddot_bucket = Var::real(0.0).input().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Reference bucket jerk (rad/s3).
        x_d_dddot_bucket = Var::real(0.0).input().unit(&units::RAD_PER_S3).nominal(1.0),
        // ----- inputs: the plant's measurements -----------------------------------------
        /// Measured boom angle q (rad).
        q_boom = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Measured boom rate (rad/s).
        q_dot_boom = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Measured boom cap-side pressure P1 (Pa).
        p1_boom = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        /// Measured boom rod-side pressure P2 (Pa).
        p2_boom = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        /// Measured stick angle q (rad).
        q_stick = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Measured stick rate (rad/s).
        q_dot_stick = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Measured stick cap-side pressure P1 (Pa).
        p1_stick = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        /// Measured stick rod-side pressure P2 (Pa).
        p2_stick = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        /// Measured bucket angle q (rad).
        q_bucket = Var::real(0.0).input().unit(&units::RAD).nominal(1.0),
        /// Measured bucket rate (rad/s).
        q_dot_bucket = Var::real(0.0).input().unit(&units::RAD_PER_S).nominal(0.1),
        /// Measured bucket cap-side pressure P1 (Pa).
        p1_bucket = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        /// Measured bucket rod-side pressure P2 (Pa).
        p2_bucket = Var::real(2e6).input().unit(&units::PA).nominal(1e7),
        // ----- outputs ----------------------------------------------------------------
        /// boom cap-side valve opening (1).
        u1_boom = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// boom rod-side valve opening (1).
        u2_boom = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// boom joint error e1 = q - x_d at the last sample (rad).
        e1_boom = Var::REAL.output().discrete().unit(&units::RAD).nominal(0.01),
        /// boom rate error e2 = q_dot - alpha1 at the last sample (rad/s).
        e2_boom = Var::REAL.output().discrete().unit(&units::RAD_PER_S).nominal(0.01),
        /// boom force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa).
        e3_boom = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// boom boundary F1(t) at the end of the step (rad).
        bound1_boom = Var::REAL.output().unit(&units::RAD).nominal(0.01),
        /// boom boundary F2(t) at the end of the step (rad/s).
        bound2_boom = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// boom boundary F3(t) at the end of the step, a cap-side pressure (Pa).
        bound3_boom = Var::REAL.output().unit(&units::PA).nominal(1e6),
        /// boom reference angle extrapolated to the end of the step (rad).
        q_d_boom = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// boom lower barrier q_d - F1 at the end of the step (rad).
        q_lo_boom = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// boom upper barrier q_d + F1 at the end of the step (rad).
        q_hi_boom = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// boom network estimate f1_hat (unknown joint acceleration, rad/s2).
        nn1_boom = Var::REAL.output().discrete().unit(&units::RAD_PER_S2).nominal(1.0),
        /// boom network estimate f2_hat (unknown force rate over A1, Pa/s).
        nn2_boom = Var::REAL.output().discrete().unit(&units::PA_PER_S).nominal(1e6),
        /// boom flow-controlled chamber: 1 cap side (compression), 2 rod side (tension).
        active_boom = Var::INTEGER.output().discrete(),
        /// boom estimate theta_beta of the return-pressure loop (Pa).
        theta_beta_boom = Var::REAL.output().discrete().unit(&units::PA).nominal(1e9),
        /// stick cap-side valve opening (1).
        u1_stick = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// stick rod-side valve opening (1).
        u2_stick = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// stick joint error e1 = q - x_d at the last sample (rad).
        e1_stick = Var::REAL.output().discrete().unit(&units::RAD).nominal(0.01),
        /// stick rate error e2 = q_dot - alpha1 at the last sample (rad/s).
        e2_stick = Var::REAL.output().discrete().unit(&units::RAD_PER_S).nominal(0.01),
        /// stick force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa).
        e3_stick = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// stick boundary F1(t) at the end of the step (rad).
        bound1_stick = Var::REAL.output().unit(&units::RAD).nominal(0.01),
        /// stick boundary F2(t) at the end of the step (rad/s).
        bound2_stick = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// stick boundary F3(t) at the end of the step, a cap-side pressure (Pa).
        bound3_stick = Var::REAL.output().unit(&units::PA).nominal(1e6),
        /// stick reference angle extrapolated to the end of the step (rad).
        q_d_stick = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// stick lower barrier q_d - F1 at the end of the step (rad).
        q_lo_stick = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// stick upper barrier q_d + F1 at the end of the step (rad).
        q_hi_stick = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// stick network estimate f1_hat (unknown joint acceleration, rad/s2).
        nn1_stick = Var::REAL.output().discrete().unit(&units::RAD_PER_S2).nominal(1.0),
        /// stick network estimate f2_hat (unknown force rate over A1, Pa/s).
        nn2_stick = Var::REAL.output().discrete().unit(&units::PA_PER_S).nominal(1e6),
        /// stick flow-controlled chamber: 1 cap side (compression), 2 rod side (tension).
        active_stick = Var::INTEGER.output().discrete(),
        /// stick estimate theta_beta of the return-pressure loop (Pa).
        theta_beta_stick = Var::REAL.output().discrete().unit(&units::PA).nominal(1e9),
        /// bucket cap-side valve opening (1).
        u1_bucket = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// bucket rod-side valve opening (1).
        u2_bucket = Var::REAL.output().discrete().unit(&units::ONE).range(-1.0, 1.0),
        /// bucket joint error e1 = q - x_d at the last sample (rad).
        e1_bucket = Var::REAL.output().discrete().unit(&units::RAD).nominal(0.01),
        /// bucket rate error e2 = q_dot - alpha1 at the last sample (rad/s).
        e2_bucket = Var::REAL.output().discrete().unit(&units::RAD_PER_S).nominal(0.01),
        /// bucket force error e3 = (x3 - alpha2)/A1 at the last sample, a cap-side pressure (Pa).
        e3_bucket = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// bucket boundary F1(t) at the end of the step (rad).
        bound1_bucket = Var::REAL.output().unit(&units::RAD).nominal(0.01),
        /// bucket boundary F2(t) at the end of the step (rad/s).
        bound2_bucket = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// bucket boundary F3(t) at the end of the step, a cap-side pressure (Pa).
        bound3_bucket = Var::REAL.output().unit(&units::PA).nominal(1e6),
        /// bucket reference angle extrapolated to the end of the step (rad).
        q_d_bucket = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// bucket lower barrier q_d - F1 at the end of the step (rad).
        q_lo_bucket = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// bucket upper barrier q_d + F1 at the end of the step (rad).
        q_hi_bucket = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// bucket network estimate f1_hat (unknown joint acceleration, rad/s2).
        nn1_bucket = Var::REAL.output().discrete().unit(&units::RAD_PER_S2).nominal(1.0),
        /// bucket network estimate f2_hat (unknown force rate over A1, Pa/s).
        nn2_bucket = Var::REAL.output().discrete().unit(&units::PA_PER_S).nominal(1e6),
        /// bucket flow-controlled chamber: 1 cap side (compression), 2 rod side (tension).
        active_bucket = Var::INTEGER.output().discrete(),
        /// bucket estimate theta_beta of the return-pressure loop (Pa).
        theta_beta_bucket = Var::REAL.output().discrete().unit(&units::PA).nominal(1e9),
        /// boom: measured pressure of the chamber the return-pressure loop holds (Pa).
        p_held_boom = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// stick: measured pressure of the held chamber (Pa).
        p_held_stick = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// bucket: measured pressure of the held chamber (Pa).
        p_held_bucket = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),
        /// The held chambers' set point P_bd, the parameter p_back as a signal (Pa).
        p_back_ref = Var::REAL.output().discrete().unit(&units::PA).nominal(1e6),

        // ----- locals --------------------------------------------------------------------
        /// Errors at or beyond their bound at the last sample: bit 3i + k for e_(k+1) of
        /// joint i (0 = all inside).
        barrier_flags = Var::INTEGER.local().discrete(),
        /// Valve openings clamped at the last sample: bit 2i (cap side), 2i + 1 (rod side).
        saturated = Var::INTEGER.local().discrete(),

        // ----- parameters: TSBLF gains (Sec. V) -------------------------------------------
        /// k_i1 of eqs. (27), (31), (40) (1/s).
        k_1 = Var::real(9.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// k_i2 of eqs. (27), (31), (40) (1/s).
        k_2 = Var::real(11.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        // The paper gives no gains for its TLBLF and SMC comparisons: both use TSBLF's
        // small-error gain (k_1 gamma1 + k_2 gamma2) / 2 = 14.6 1/s, so that the comparison is
        // one of the barrier's shape, not of its gain.
        /// TLBLF / SMC: linear gain k of the stabilisers k e (1/s); unused by the TSBLF.
        k_lin = Var::real(14.6).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// gamma1, 0 < gamma1 < 1 (1).
        gamma1 = Var::real(0.8).parameter().unit(&units::ONE).range(0.01, 0.99),
        /// gamma2 > 1 (1).
        gamma2 = Var::real(2.0).parameter().unit(&units::ONE).range(1.01, 10.0),
        // ----- parameters: boundaries F_i(t) = (F_i0 - F_inf) exp(-n t) + F_inf -----------
        /// F1(0) (rad).
        f1_0 = Var::real(0.11).parameter().unit(&units::RAD).range(1e-6, 10.0),
        /// F1 at infinity (rad).
        f1_inf = Var::real(0.01).parameter().unit(&units::RAD).range(1e-6, 10.0),
        /// Decay rate of F1 (1/s).
        f1_n = Var::real(0.8).parameter().unit(&units::PER_S).range(0.0, 1e3),
        /// F2(0) (rad/s).
        f2_0 = Var::real(0.9).parameter().unit(&units::RAD_PER_S).range(1e-6, 100.0),
        /// F2 at infinity (rad/s).
        f2_inf = Var::real(0.1).parameter().unit(&units::RAD_PER_S).range(1e-6, 100.0),
        /// Decay rate of F2 (1/s).
        f2_n = Var::real(1.0).parameter().unit(&units::PER_S).range(0.0, 1e3),
        /// F3(0), in units of x3_scale (1).
        f3_0 = Var::real(2.3).parameter().unit(&units::ONE).range(1e-6, 1e6),
        /// F3 at infinity, in units of x3_scale (1).
        f3_inf = Var::real(1.1).parameter().unit(&units::ONE).range(1e-6, 1e6),
        /// Decay rate of F3 (1/s).
        f3_n = Var::real(0.8).parameter().unit(&units::PER_S).range(0.0, 1e3),
        // See the module docs: e3 is x3/A1 in units of 10 MPa, so F3 spans 23 to 11 MPa of
        // cap-side pressure. Measured on the trench (nominal, 1 ms): 1 MPa units leave the
        // force loop outside F3 for most of the run; 10 MPa keeps e1 inside F1 on all joints.
        /// Unit of e3 as a cap-side pressure: e3 = (x3 - alpha2)/(A1 x3_scale) (Pa).
        x3_scale = Var::real(1e7).parameter().unit(&units::PA).range(1.0, 1e9),
        // ----- parameters: RBF networks -----------------------------------------------------
        /// Initial weights W0 (1).
        w0 = Var::real(0.2).parameter().range(-1e6, 1e6),
        /// Initial bias estimate eps0 (1).
        eps0 = Var::real(0.0).parameter().range(-1e9, 1e9),
        // The paper's eta_w = 1 and eta_eps = 200 are in its (unstated) units. On this plant,
        // in SI (f1_hat in rad/s2) and e3 in 10 MPa, they diverge within 0.2 s (measured: the
        // bias estimate swings between its projection bounds every few samples). 0.1 and 0.2
        // (a tenth of the weight gain and 1/1000 of the bias gain) are the largest tried that
        // keep all three joints inside F1; both are FMU parameters.
        /// Weight adaptation gain eta_w (1); the paper prints 1.
        eta_w = Var::real(0.1).tunable().range(0.0, 1e9),
        /// Bias adaptation gain eta_eps (1); the paper prints 200.
        eta_eps = Var::real(0.2).tunable().range(0.0, 1e9),
        /// Weight leakage sigma_w (1/s).
        sigma_w = Var::real(0.15).tunable().unit(&units::PER_S).range(0.0, 1e6),
        /// Bias leakage sigma_eps (1/s).
        sigma_eps = Var::real(0.12).tunable().unit(&units::PER_S).range(0.0, 1e6),
        // Not in the paper (see crate::excavator000::Rbf::update).
        /// Projection bound of every weight |W_k| (1).
        w_max = Var::real(1.0).parameter().range(0.0, 1e9),
        // Not in the paper: f1_hat up to 2 rad/s2 of unknown acceleration.
        /// Projection bound of the bias estimate of f1_hat (rad/s2).
        eps1_max = Var::real(2.0).parameter().unit(&units::RAD_PER_S2).range(0.0, 1e9),
        // Not in the paper: f2_hat up to 20 x3_scale/s (20 MPa/s on A1, 172 kN/s).
        /// Projection bound of the bias estimate of f2_hat, in x3_scale per s (1/s).
        eps2_max = Var::real(20.0).parameter().unit(&units::PER_S).range(0.0, 1e9),
        // Not in the paper: about the spacing 3/31 of the 32 centres over [-1.5, 1.5].
        /// Width sigma of the Gaussians of eq. (16), in the input's unit (1).
        rbf_width = Var::real(0.1).parameter().range(1e-6, 100.0),
        // ----- parameters: return-pressure loop (52)-(53) ------------------------------------
        /// Back pressure of the held chamber P_bd (Pa).
        p_back = Var::real(2e6).parameter().unit(&units::PA).range(0.0, 1e8),
        /// k1 of eq. (52) (1/s).
        kp1 = Var::real(30.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// k2 of eq. (52) (1/s).
        kp2 = Var::real(12.0).tunable().unit(&units::PER_S).range(0.0, 1e4),
        /// omega_p,11 (1).
        omega_p1 = Var::real(1.2).parameter().range(0.0, 1e6),
        /// omega_p,22 (1).
        omega_p2 = Var::real(3.0).parameter().range(0.0, 1e6),
        /// Gamma_p,11 (MPa/s per MPa.L/min).
        gamma_p1 = Var::real(1e-8).tunable().range(0.0, 1e6),
        /// Gamma_p,22 (per s).
        gamma_p2 = Var::real(2.2e-3).tunable().range(0.0, 1e6),
        // Not in the paper: the nominal 1e9 Pa within -50 %/+50 %.
        /// Lower projection bound of theta_beta (Pa).
        theta_beta_min = Var::real(5e8).parameter().unit(&units::PA).range(1e6, 1e10),
        /// Upper projection bound of theta_beta (Pa).
        theta_beta_max = Var::real(1.5e9).parameter().unit(&units::PA).range(1e6, 1e10),
        // Not in the paper: theta_Q/theta_beta up to 1e-4 m3/s (6 L/min) of unknown flow.
        /// Projection bound |theta_Q| (Pa.m3/s).
        theta_q_max = Var::real(1e5).parameter().range(0.0, 1e9),
        // ----- parameters: switching and timing ---------------------------------------------
        /// Hysteresis of the chamber-role switch on the feedforward force (M xdd_d + N1)/J (N).
        switch_band = Var::real(2e3).parameter().unit(&units::N).range(0.0, 1e7),
        /// Sample time ts (s); 0 = every communication point.
        ts = Var::real(1e-3).parameter().unit(&units::S).range(0.0, 1.0),
        // ----- parameters: valve-lag compensation (not in the paper) ---------------------------
        // The paper's valves are static; the plant's follow their command with a first-order lag
        // (20-50 ms for a mobile proportional valve's spool, the plant's tau_valve), which the cascade at the paper's gains does not survive
        // (measured: divergence within 0.2 s). The controller runs the same lag on its own
        // commands and asks for the opening that brings the modelled spool to the wanted one
        // with the time constant tau_close instead of tau_valve.
        /// Valve time constant the controller assumes (s); 0 = no compensation.
        tau_valve = Var::real(0.02).parameter().unit(&units::S).range(0.0, 1.0),
        /// Time constant the compensated valve is made to follow with (s).
        tau_close = Var::real(1e-2).parameter().unit(&units::S).range(1e-6, 1.0),
        // Not in the paper (issue 20, the valve-bandwidth rule; module docs). Off, the step-3
        // cross term cancels the step-2 coupling in full, as eq. (40) does; with tau_valve = 0
        // (static valves) the rule does nothing.
        /// Valve-bandwidth rule: scale each joint's step-3 cross term so that the steps 2-3
        /// coupling it closes is no faster than the valve's corner 1/tau_valve.
        valve_bandwidth = Var::boolean(true).parameter(),
    }
}

const X_D: [[V; 4]; 3] = [
    [
        V::x_d_boom,
        V::x_d_dot_boom,
        V::x_d_ddot_boom,
        V::x_d_dddot_boom,
    ],
    [
        V::x_d_stick,
        V::x_d_dot_stick,
        V::x_d_ddot_stick,
        V::x_d_dddot_stick,
    ],
    [
        V::x_d_bucket,
        V::x_d_dot_bucket,
        V::x_d_ddot_bucket,
        V::x_d_dddot_bucket,
    ],
];
const Q: [V; 3] = [V::q_boom, V::q_stick, V::q_bucket];
const QD: [V; 3] = [V::q_dot_boom, V::q_dot_stick, V::q_dot_bucket];
const P1: [V; 3] = [V::p1_boom, V::p1_stick, V::p1_bucket];
const P2: [V; 3] = [V::p2_boom, V::p2_stick, V::p2_bucket];
/// Per joint: u1, u2, e1, e2, e3, bound1, bound2, bound3, q_d, q_lo, q_hi, nn1, nn2, theta_beta.
const OUT: [[V; 14]; 3] = [
    [
        V::u1_boom,
        V::u2_boom,
        V::e1_boom,
        V::e2_boom,
        V::e3_boom,
        V::bound1_boom,
        V::bound2_boom,
        V::bound3_boom,
        V::q_d_boom,
        V::q_lo_boom,
        V::q_hi_boom,
        V::nn1_boom,
        V::nn2_boom,
        V::theta_beta_boom,
    ],
    [
        V::u1_stick,
        V::u2_stick,
        V::e1_stick,
        V::e2_stick,
        V::e3_stick,
        V::bound1_stick,
        V::bound2_stick,
        V::bound3_stick,
        V::q_d_stick,
        V::q_lo_stick,
        V::q_hi_stick,
        V::nn1_stick,
        V::nn2_stick,
        V::theta_beta_stick,
    ],
    [
        V::u1_bucket,
        V::u2_bucket,
        V::e1_bucket,
        V::e2_bucket,
        V::e3_bucket,
        V::bound1_bucket,
        V::bound2_bucket,
        V::bound3_bucket,
        V::q_d_bucket,
        V::q_lo_bucket,
        V::q_hi_bucket,
        V::nn1_bucket,
        V::nn2_bucket,
        V::theta_beta_bucket,
    ],
];
const ACTIVE: [V; 3] = [V::active_boom, V::active_stick, V::active_bucket];
const P_HELD: [V; 3] = [V::p_held_boom, V::p_held_stick, V::p_held_bucket];

/// RBF centres (eq. (16)): over [-1.5, 1.5].
const RBF_LO: f64 = -1.5;
const RBF_HI: f64 = 1.5;
/// Step of the central differences for α̇1, α̇2 (s).
const DIFF_STEP: f64 = 1e-6;

/// The parameters, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    k1: f64,
    k2: f64,
    /// Linear gain of the TLBLF and SMC stabilisers (1/s).
    k_lin: f64,
    law: Law,
    g1: f64,
    g2: f64,
    f: [Boundary; 3],
    x3_scale: f64,
    w0: f64,
    eps0: f64,
    rbf1: RbfGains,
    rbf2: RbfGains,
    layer: RbfLayer,
    p_back: f64,
    kp: f64,
    omega_p: [f64; 2],
    gamma_p: [f64; 2],
    theta_beta: (f64, f64),
    theta_q_max: f64,
    switch_band: f64,
    ts: f64,
    tau_valve: f64,
    tau_close: f64,
    valve_bandwidth: bool,
}

impl Params {
    fn read(v: &Values<V>, law: Law) -> Params {
        let b = |f0: V, fi: V, n: V| Boundary {
            f0: v.real(f0),
            f_inf: v.real(fi),
            n: v.real(n),
        };
        Params {
            k1: v.real(V::k_1),
            k2: v.real(V::k_2),
            k_lin: v.real(V::k_lin),
            law,
            g1: v.real(V::gamma1),
            g2: v.real(V::gamma2),
            f: [
                b(V::f1_0, V::f1_inf, V::f1_n),
                b(V::f2_0, V::f2_inf, V::f2_n),
                b(V::f3_0, V::f3_inf, V::f3_n),
            ],
            x3_scale: v.real(V::x3_scale),
            w0: v.real(V::w0),
            eps0: v.real(V::eps0),
            rbf1: RbfGains {
                eta_w: v.real(V::eta_w),
                eta_eps: v.real(V::eta_eps),
                sigma_w: v.real(V::sigma_w),
                sigma_eps: v.real(V::sigma_eps),
                w_max: v.real(V::w_max),
                eps_max: v.real(V::eps1_max),
            },
            rbf2: RbfGains {
                eta_w: v.real(V::eta_w),
                eta_eps: v.real(V::eta_eps),
                sigma_w: v.real(V::sigma_w),
                sigma_eps: v.real(V::sigma_eps),
                w_max: v.real(V::w_max),
                eps_max: v.real(V::eps2_max),
            },
            layer: RbfLayer {
                lo: RBF_LO,
                hi: RBF_HI,
                width: v.real(V::rbf_width),
            },
            p_back: v.real(V::p_back),
            kp: v.real(V::kp1) + v.real(V::kp2),
            omega_p: [v.real(V::omega_p1), v.real(V::omega_p2)],
            gamma_p: [v.real(V::gamma_p1), v.real(V::gamma_p2)],
            theta_beta: (v.real(V::theta_beta_min), v.real(V::theta_beta_max)),
            theta_q_max: v.real(V::theta_q_max),
            switch_band: v.real(V::switch_band),
            ts: v.real(V::ts),
            tau_valve: v.real(V::tau_valve),
            tau_close: v.real(V::tau_close),
            valve_bandwidth: v.boolean(V::valve_bandwidth),
        }
    }
}

/// The command that brings a first-order valve of time constant `tau_valve`, now at `spool`,
/// to `wanted` as if its time constant were `tau_close`, held for `hold` seconds; and the
/// spool at the end of the hold. With `tau_valve = 0` the wanted opening is the command.
fn lag_compensated(spool: f64, wanted: f64, hold: f64, p: &Params) -> (f64, f64) {
    if p.tau_valve <= 0.0 || hold <= 0.0 {
        return (wanted, wanted);
    }
    let a = (-hold / p.tau_valve).exp();
    let a_close = (-hold / p.tau_close).exp();
    // Exact over the hold: s+ = u + (s - u) a; wanted: s+ = w + (s - w) a_close.
    let cmd = (spool + (1.0 - a_close) / (1.0 - a) * (wanted - spool)).clamp(-1.0, 1.0);
    (cmd, cmd + (spool - cmd) * a)
}

impl Params {
    /// The stabilising term of this controller's law for one error.
    fn stabiliser(&self, b: &Barrier) -> f64 {
        b.stabiliser(self.k1, self.k2, self.g1, self.g2, self.k_lin)
    }

    /// The factor on the step-3 cross term `c23` at time `t` for a joint whose force error
    /// moves its acceleration by `k` (rad/s² per unit of e3): 1 (the paper's full
    /// cancellation) unless the valve-bandwidth rule is on and the valves lag.
    ///
    /// Linearised at zero error, steps 2 and 3 with the cancellation are
    /// `ė2 = −k_2 e2 + k e3`, `ė3 = −k_3 e3 − r k e2`, with `r = (F3/F2)²` for both barrier
    /// laws (`b ≈ π² e / 4F²` for the secant, `e / F²` for the logarithm) and `r = 1` for the
    /// SMC (`b = e`): a coupled mode of frequency `ω = k √r`. The rule scales `c23` by
    /// `min(1, (ω_v / ω)²)`, `ω_v = 1/tau_valve`, so that this mode is no faster than the
    /// valve's corner; the part of `b2 k e3` it leaves uncancelled is the price (the proof of
    /// eq. (44) no longer covers it).
    fn cross_scale(&self, k: f64, t: f64) -> f64 {
        if !self.valve_bandwidth || self.tau_valve <= 0.0 {
            return 1.0;
        }
        let r = match self.law {
            Law::Plain => 1.0,
            Law::Secant | Law::Log => (self.f[2].value(t) / self.f[1].value(t)).powi(2),
        };
        let omega_sq = k * k * r;
        let omega_v = 1.0 / self.tau_valve;
        if omega_sq > omega_v * omega_v {
            omega_v * omega_v / omega_sq
        } else {
            1.0
        }
    }
}

/// The inputs at one sample.
#[derive(Debug, Clone, Copy)]
struct Inputs {
    /// Per joint `[x_d, ẋ_d, ẍ_d, x⃛_d]`.
    r: [[f64; 4]; 3],
    q: [f64; 3],
    qd: [f64; 3],
    p1: [f64; 3],
    p2: [f64; 3],
}

impl Inputs {
    fn read(v: &Values<V>) -> Inputs {
        Inputs {
            r: X_D.map(|row| row.map(|x| v.real(x))),
            q: Q.map(|x| v.real(x)),
            qd: QD.map(|x| v.real(x)),
            p1: P1.map(|x| v.real(x)),
            p2: P2.map(|x| v.real(x)),
        }
    }
}

/// The reference of one joint `δ` seconds after the sample, from its Taylor polynomial:
/// `(x_d, ẋ_d)`.
fn reference_at(r: &[f64; 4], d: f64) -> (f64, f64) {
    (
        r[0] + d * (r[1] + d * (r[2] / 2.0 + d * r[3] / 6.0)),
        r[1] + d * (r[2] + d * r[3] / 2.0),
    )
}

/// What steps 1 and 2 give at one point.
#[derive(Debug, Clone, Copy)]
struct Virtual {
    e1: [f64; 3],
    e2: [f64; 3],
    s1: [Barrier; 3],
    s2: [Barrier; 3],
    /// Required cylinder force α2 (N).
    alpha2: [f64; 3],
    /// The force the reference motion needs on the nominal model, `(M ẍ_d + N1)/J` (N).
    force_ff: [f64; 3],
    f1hat: [f64; 3],
    state: State,
}

/// The controller; the whole struct is the FMU state (estimates, roles, sample clock).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Excavator000Ctl<const LAW: u8> {
    clock: SampleClock,
    /// Time of the last sample (NaN before the first).
    last_sample: f64,
    /// `f̂1` and `f̂2` networks per joint.
    nn1: [Rbf; 3],
    nn2: [Rbf; 3],
    /// `[θ̂_β (Pa), θ̂_Q (Pa m³/s)]` per joint.
    theta: [[f64; 2]; 3],
    /// Flow-controlled chamber per joint: 1 cap, 2 rod, 0 not yet chosen.
    active: [u8; 3],
    /// Held openings `[u1, u2]` per joint.
    u: [[f64; 2]; 3],
    /// The modelled spool openings `[s1, s2]` per joint at the last sample (lag compensation).
    spool: [[f64; 2]; 3],
    /// Last sample's errors (e3 in units of x3_scale) and estimates (f̂2 likewise per s).
    e: [[f64; 3]; 3],
    nn_out: [[f64; 2]; 3],
    /// Measured pressure of each joint's held chamber at the last sample (Pa).
    p_held: [f64; 3],
    barrier_flags: u32,
    saturated: u32,
}

/// The seed-000 TSBLF controller (the paper's).
pub type Excavator000Tsblf = Excavator000Ctl<0>;
/// The seed-000 TLBLF comparison controller, eqs. (61)-(63).
pub type Excavator000Tlblf = Excavator000Ctl<1>;
/// The seed-000 SMC comparison controller (adaptive neural backstepping), eqs. (58)-(60).
pub type Excavator000Smc = Excavator000Ctl<2>;

/// The law of each controller, by its `LAW` index.
const LAWS: [Law; 3] = [Law::Secant, Law::Log, Law::Plain];

impl<const LAW: u8> Excavator000Ctl<LAW> {
    fn law() -> Law {
        LAWS[usize::from(LAW)]
    }
    fn name() -> &'static str {
        INFOS[usize::from(LAW)].identifier
    }
    fn params(v: &Values<V>) -> Params {
        Params::read(v, Self::law())
    }

    fn fresh(p: &Params, t0: f64) -> Self {
        Excavator000Ctl {
            clock: SampleClock::new(t0),
            last_sample: f64::NAN,
            nn1: [Rbf::new(p.w0, p.eps0); 3],
            nn2: [Rbf::new(p.w0, p.eps0); 3],
            theta: [[1e9, 0.0]; 3],
            active: [0; 3],
            u: [[0.0; 2]; 3],
            spool: [[0.0; 2]; 3],
            e: [[0.0; 3]; 3],
            nn_out: [[0.0; 2]; 3],
            p_held: [p.p_back; 3],
            barrier_flags: 0,
            saturated: 0,
        }
    }

    /// Steps 1 and 2 at time `t0 + d` with `(q, q̇)`, the reference propagated by `d`.
    #[allow(clippy::too_many_arguments)]
    fn virtual_controls(
        &self,
        p: &Params,
        nom: &Nominal,
        t: f64,
        d: f64,
        inp: &Inputs,
        q: [f64; 3],
        qd: [f64; 3],
    ) -> Result<Virtual, String> {
        let state = nom.state(q, qd)?;
        let f1 = p.f[0].value(t + d);
        let (f2, df2) = (p.f[1].value(t + d), p.f[1].rate(t + d));
        // α1 at a time offset `dd` from `t + d` (e1 along q̇ and the reference).
        let alpha1 = |i: usize, dd: f64| {
            let (r, rd) = reference_at(&inp.r[i], d + dd);
            let e1 = q[i] + qd[i] * dd - r;
            let (f, df) = (p.f[0].value(t + d + dd), p.f[0].rate(t + d + dd));
            let s = Barrier::new(p.law, e1, f);
            rd + s.bound_rate_term(df) - p.stabiliser(&s)
        };
        let mut v = Virtual {
            e1: [0.0; 3],
            e2: [0.0; 3],
            s1: [Barrier::new(p.law, 0.0, 1.0); 3],
            s2: [Barrier::new(p.law, 0.0, 1.0); 3],
            alpha2: [0.0; 3],
            force_ff: [0.0; 3],
            f1hat: [0.0; 3],
            state,
        };
        let mut a_d = SVector::<f64, 3>::zeros();
        for i in 0..3 {
            let (r, _) = reference_at(&inp.r[i], d);
            v.e1[i] = q[i] - r;
            v.s1[i] = Barrier::new(p.law, v.e1[i], f1);
            let a1 = alpha1(i, 0.0);
            let a1_dot = (alpha1(i, DIFF_STEP) - alpha1(i, -DIFF_STEP)) / (2.0 * DIFF_STEP);
            v.e2[i] = qd[i] - a1;
            v.s2[i] = Barrier::new(p.law, v.e2[i], f2);
            // The cross term b1 e2 of step 1, cancelled: -b1 e2 / b2.
            let c12 = -v.s1[i].drive() * v.s2[i].e_over_drive();
            v.f1hat[i] = self.nn1[i].output(&p.layer.phi(q[i]));
            a_d[i] =
                a1_dot + v.s2[i].bound_rate_term(df2) - p.stabiliser(&v.s2[i]) + c12 - v.f1hat[i];
        }
        let tau = state.m * a_d + state.n1;
        let acc = SVector::<f64, 3>::from(core::array::from_fn::<f64, 3, _>(|i| inp.r[i][2]));
        let tau_ff = state.m * acc + state.n1;
        for i in 0..3 {
            v.alpha2[i] = tau[i] / state.jac[i];
            v.force_ff[i] = tau_ff[i] / state.jac[i];
        }
        Ok(v)
    }

    /// One sample at `t` with the inputs `inp`; `dt` the time since the previous sample.
    fn sample(
        &mut self,
        p: &Params,
        inp: &Inputs,
        t: f64,
        dt: f64,
        hold: f64,
        events: &mut Vec<String>,
    ) -> Result<(), String> {
        let nom = Nominal::plant_defaults();
        let v = self.virtual_controls(p, &nom, t, 0.0, inp, inp.q, inp.qd)?;
        let st = v.state;
        let force: [f64; 3] = core::array::from_fn(|i| nom.cyl[i].force(inp.p1[i], inp.p2[i]));
        // α̇2 along the nominal flow.
        let minv =
            st.m.try_inverse()
                .ok_or_else(|| "the nominal inertia matrix is singular".to_owned())?;
        let tau =
            SVector::<f64, 3>::from(core::array::from_fn::<f64, 3, _>(|i| st.jac[i] * force[i]));
        let qdd = minv * (tau - st.n1) + SVector::<f64, 3>::from(v.f1hat);
        let shifted = |dd: f64| {
            let q: [f64; 3] = core::array::from_fn(|i| inp.q[i] + inp.qd[i] * dd);
            let qd: [f64; 3] = core::array::from_fn(|i| inp.qd[i] + qdd[i] * dd);
            self.virtual_controls(p, &nom, t, dd, inp, q, qd)
                .map(|w| w.alpha2)
        };
        let (ap, am) = (shifted(DIFF_STEP)?, shifted(-DIFF_STEP)?);
        let (f3, df3) = (p.f[2].value(t), p.f[2].rate(t));
        let mut flags = 0u32;
        let mut saturated = 0u32;
        let old_flags = self.barrier_flags;
        for i in 0..3 {
            let c = &nom.cyl[i];
            let scale = c.a1 * p.x3_scale;
            let e3 = (force[i] - v.alpha2[i]) / scale;
            let s3 = Barrier::new(p.law, e3, f3);
            let a2_dot = (ap[i] - am[i]) / (2.0 * DIFF_STEP) / scale;
            let k = minv[(i, i)] * st.jac[i] * scale;
            // The cross term b2 K e3 of step 2, cancelled: -b2 K e3 / b3.
            let c23 = -v.s2[i].drive() * k * s3.e_over_drive() * p.cross_scale(k, t);
            let phi2 = p.layer.phi(inp.qd[i]);
            let f2hat = self.nn2[i].output(&phi2);
            let e3_rate = a2_dot + s3.bound_rate_term(df3) - p.stabiliser(&s3) + c23 - f2hat;
            let force_rate = e3_rate * scale;
            // Chamber roles from the sign of the feedforward force, with hysteresis.
            let f_req = v.force_ff[i];
            let role = match self.active[i] {
                _ if f_req > p.switch_band => 1,
                _ if f_req < -p.switch_band => 2,
                0 => {
                    if f_req >= 0.0 {
                        1
                    } else {
                        2
                    }
                }
                r => r,
            };
            if role != self.active[i] {
                events.push(format!(
                    "{}: {} flow control on the {} side (required force {:.1} kN) at t = \
                     {t:.4} s",
                    Self::name(),
                    JOINTS[i],
                    if role == 1 { "cap" } else { "rod" },
                    f_req * 1e-3
                ));
                self.active[i] = role;
            }
            // Return-pressure loop on the held chamber.
            let (xd, v1, v2) = (st.x_dot[i], st.v1[i], st.v2[i]);
            let (p_held, vol, w) = if role == 1 {
                (inp.p2[i], v2, c.a2 * xd)
            } else {
                (inp.p1[i], v1, -c.a1 * xd)
            };
            let [tb, tq] = self.theta[i];
            let zp = p_held - p.p_back;
            let q_out = w - tq / tb + p.kp * vol * zp / p.theta_beta.0;
            // Adaptation in MPa and L/min (module docs), projected.
            let phi_b = (w - q_out) * 6e4;
            let zp_mpa = zp * 1e-6;
            let tb_new = tb + dt * p.gamma_p[0] * p.omega_p[0] * phi_b * zp_mpa * 1e6;
            let tq_new = tq - dt * p.gamma_p[1] * p.omega_p[1] * zp_mpa * 1e6 / 6e4;
            self.theta[i] = [
                tb_new.clamp(p.theta_beta.0, p.theta_beta.1),
                tq_new.clamp(-p.theta_q_max, p.theta_q_max),
            ];
            // The force channel's flow (into its chamber).
            let beta = nom.beta;
            let (q1, q2) = if role == 1 {
                let q2 = -q_out;
                let q1 = c.a1 * xd
                    + v1 / (beta * c.a1) * (force_rate + beta * c.a2 / v2 * (q2 + c.a2 * xd));
                (q1, q2)
            } else {
                let q1 = -q_out;
                let q2 = -c.a2 * xd
                    + v2 / (beta * c.a2) * (beta * c.a1 / v1 * (q1 - c.a1 * xd) - force_rate);
                (q1, q2)
            };
            let valve = &nom.valve[i];
            let (u1, sat1) = opening(valve, q1, inp.p1[i], nom.p_supply, nom.p_tank);
            let (u2, sat2) = opening(valve, q2, inp.p2[i], nom.p_supply, nom.p_tank);
            self.u[i] = [u1, u2].map(|w| w);
            for k in 0..2 {
                let (cmd, spool) = lag_compensated(self.spool[i][k], self.u[i][k], hold, p);
                self.u[i][k] = cmd;
                self.spool[i][k] = spool;
            }
            saturated |= (u32::from(sat1)) << (2 * i);
            saturated |= (u32::from(sat2)) << (2 * i + 1);
            // Adaptive laws (33)-(34), (42)-(43).
            let phi1 = p.layer.phi(inp.q[i]);
            self.nn1[i].update(&phi1, v.s2[i].drive(), &p.rbf1, dt);
            self.nn2[i].update(&phi2, s3.drive(), &p.rbf2, dt);
            self.e[i] = [v.e1[i], v.e2[i], e3];
            self.nn_out[i] = [v.f1hat[i], f2hat];
            self.p_held[i] = p_held;
            for (k, s) in [v.s1[i], v.s2[i], s3].iter().enumerate() {
                if s.outside {
                    flags |= 1 << (3 * i + k);
                }
            }
        }
        if flags != old_flags {
            for (i, name) in JOINTS.iter().enumerate() {
                for k in 0..3 {
                    let bit = 1 << (3 * i + k);
                    if flags & bit != old_flags & bit {
                        events.push(format!(
                            "{}: {name} e{} {} its bound at t = {t:.4} s",
                            Self::name(),
                            k + 1,
                            if flags & bit != 0 {
                                "left"
                            } else {
                                "is back inside"
                            }
                        ));
                    }
                }
            }
        }
        self.barrier_flags = flags;
        self.saturated = saturated;
        self.last_sample = t;
        let finite = self.u.iter().flatten().all(|x| x.is_finite())
            && self.nn1.iter().chain(&self.nn2).all(|n| n.eps.is_finite());
        if finite {
            Ok(())
        } else {
            Err(format!("non-finite command at t = {t} s"))
        }
    }

    /// Outputs: the held command and the last sample's errors, the bounds at `t_end`.
    fn write_outputs(&self, p: &Params, values: &mut Values<V>, inp: &Inputs, t_end: f64, h: f64) {
        let f: [f64; 3] = core::array::from_fn(|k| p.f[k].value(t_end));
        for i in 0..3 {
            let o = &OUT[i];
            let (qd, _) = reference_at(&inp.r[i], h);
            let scale = p.x3_scale;
            let vals = [
                self.u[i][0],
                self.u[i][1],
                self.e[i][0],
                self.e[i][1],
                self.e[i][2] * scale,
                f[0],
                f[1],
                f[2] * scale,
                qd,
                qd - f[0],
                qd + f[0],
                self.nn_out[i][0],
                self.nn_out[i][1] * scale,
                self.theta[i][0],
            ];
            for (var, x) in o.iter().zip(vals) {
                values.set_real(*var, x);
            }
            values.set_integer(ACTIVE[i], i32::from(self.active[i].max(1)));
            values.set_real(P_HELD[i], self.p_held[i]);
        }
        values.set_real(V::p_back_ref, p.p_back);
        values.set_integer(V::barrier_flags, self.barrier_flags as i32);
        values.set_integer(V::saturated, self.saturated as i32);
    }
}

/// The trench's experiment (6.25 s at the controllers' 1 ms sample).
const TRENCH_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 6.25,
    step_size: 1e-3,
    tolerance: 1e-6,
};

/// The three controllers' static facts, by `LAW` index.
const INFOS: [ModelInfo; 3] = [
    ModelInfo {
        identifier: "excavator000_tsblf",
        name: "Seed 000 TSBLF inlet-flow and adaptive return-pressure controller",
        description: "Per-joint time-varying secant barrier Lyapunov (TSBLF) inlet-flow \
                          controller with RBF networks and the adaptive return-pressure controller \
                          (P_bd = 2 MPa) for the excavator000 plant; outputs the six valve \
                          openings",
        seed: "000",
        default_experiment: TRENCH_EXPERIMENT,
        state_version: 1,
        documentation: "Eqs. (17)-(43) and (52)-(53) of seed 000 with the gains of Sec. V. \
                Inputs: the joint references x_d_<joint> and their first three derivatives (rad, \
                rad/s, rad/s2, rad/s3: the joint_reference FMU's outputs of the same names), \
                q_<joint>, q_dot_<joint>, p1_<joint>, p2_<joint> from the plant. Outputs: the \
                openings u1_<joint>, u2_<joint>, the errors e1 (rad), e2 (rad/s), e3 (Pa: x3/A1), \
                the boundaries bound1..3, the reference q_d and the barriers q_lo = q_d - F1, \
                q_hi = q_d + F1 at the end of each step, the network estimates nn1, nn2, the \
                flow-controlled chamber active_<joint> (1 cap side, 2 rod side: switched by the \
                sign of the required force, each switch logged) and theta_beta_<joint>. \
                Sampled at ts = 1 ms; the command computed in doStep(t, h) is for [t, t + h] \
                (coupling order controller, plant, reference).",
    },
    ModelInfo {
        identifier: "excavator000_tlblf",
        name: "Seed 000 TLBLF inlet-flow and adaptive return-pressure controller",
        description: "Per-joint time-varying logarithmic barrier Lyapunov (TLBLF) inlet-flow \
                      controller of eqs. (61)-(63) with the TSBLF's RBF networks and the adaptive \
                      return-pressure controller, for the excavator000 plant; outputs the six \
                      valve openings",
        seed: "000",
        default_experiment: TRENCH_EXPERIMENT,
        state_version: 1,
        documentation: "Seed 000's TLBLF comparison, eqs. (61)-(63): the TSBLF controller's \
            cascade with V = ln(F^2 / (F^2 - e^2)) / 2 per error, stabilisers k_lin e and the \
            (F_dot / F) e terms, the same networks (drive e / (F^2 - e^2)), the same \
            return-pressure loop, chamber switching and interface as excavator000_tsblf \
            (see its documentation).",
    },
    ModelInfo {
        identifier: "excavator000_smc",
        name: "Seed 000 SMC (adaptive neural backstepping) inlet-flow controller",
        description: "Per-joint adaptive neural backstepping controller of eqs. (58)-(60) (the \
                      paper's SMC comparison: no error bound) with the TSBLF's RBF networks and \
                      the adaptive return-pressure controller, for the excavator000 plant; \
                      outputs the six valve openings",
        seed: "000",
        default_experiment: TRENCH_EXPERIMENT,
        state_version: 1,
        documentation: "Seed 000's SMC comparison, eqs. (58)-(60): the TSBLF controller's \
            cascade with V = e^2 / 2 per error (no bound, no F_dot / F term), stabilisers \
            k_lin e, the networks driven by the errors themselves, the same return-pressure \
            loop, chamber switching and interface as excavator000_tsblf (see its \
            documentation). The bounds F_i are still output, for counting crossings.",
    },
];

impl<const LAW: u8> Model for Excavator000Ctl<LAW> {
    type Var = V;
    const INFO: ModelInfo = INFOS[LAW as usize];

    fn instantiate(values: &Values<V>, ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Self::fresh(&Self::params(values), ctx.start_time))
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        Self::validate(values)?;
        let p = Self::params(values);
        let inp = Inputs::read(values);
        let t0 = ctx.start_time;
        let fresh = Self::fresh(&p, t0);
        let mut preview = fresh.clone();
        let mut scratch = Vec::new();
        preview.sample(&p, &inp, t0, 0.0, p.ts, &mut scratch)?;
        preview.write_outputs(&p, values, &inp, t0, 0.0);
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
        if !(h > 0.0 && t.is_finite() && h.is_finite()) {
            return Err(StepError::Discard(format!(
                "{}: invalid step from t = {t} s over {h} s",
                Self::name()
            )));
        }
        let p = Self::params(values);
        let inp = Inputs::read(values);
        if let Some(due) = self.clock.due(p.ts, t, h)? {
            let mut next = self.clone();
            let dt = if next.last_sample.is_finite() {
                t - next.last_sample
            } else {
                0.0
            };
            let mut events = Vec::new();
            next.sample(
                &p,
                &inp,
                t,
                dt,
                if p.ts > 0.0 { p.ts } else { h },
                &mut events,
            )
            .map_err(|e| StepError::Discard(format!("{}: {e}", Self::name())))?;
            next.clock.take(due);
            for e in events {
                ctx.event(e);
            }
            *self = next;
        }
        self.write_outputs(&p, values, &inp, t + h, h);
        Ok(())
    }

    fn validate(values: &Values<V>) -> Result<(), String> {
        let p = Self::params(values);
        for (k, b) in p.f.iter().enumerate() {
            if b.f_inf.is_nan() || b.f0.is_nan() || b.f_inf >= b.f0 {
                return Err(format!(
                    "{}: F{} needs 0 < F_inf < F_0 (eq. (18))",
                    Self::name(),
                    k + 1
                ));
            }
        }
        if p.theta_beta.0.is_nan() || p.theta_beta.1.is_nan() || p.theta_beta.0 >= p.theta_beta.1 {
            return Err(format!(
                "{}: theta_beta_min must be below theta_beta_max",
                Self::name()
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
// Index loops over the three joints read like the equations.
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use fmu_plant::excavator000::{self as plant, Excavator000};
    use std::path::Path;

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Excavator000Tsblf>().unwrap();
    }

    /// The trench of planner/data/trench_issa.csv: rows `[t, q(3), q̇(3), q̈(3), q⃛(3)]`.
    fn trench() -> Vec<[f64; 13]> {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../planner/data/trench_issa.csv");
        let text = std::fs::read_to_string(path).unwrap();
        text.lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with("time"))
            .map(|l| {
                let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
                core::array::from_fn(|k| v[k])
            })
            .collect()
    }

    /// Closed-loop figures per joint: max |e1|, |e2|, |e3| (Pa) after the start, and the number
    /// of samples with |e_k| >= F_k.
    #[derive(Debug, Default, Clone, Copy)]
    struct Figures {
        max_e: [[f64; 3]; 3],
        violations: [[usize; 3]; 3],
        saturated: usize,
        events: usize,
        switches: usize,
        rod_side_at_start: [bool; 3],
    }

    fn closed_loop<const L: u8>(
        set_plant: impl FnOnce(&mut Values<plant::V>),
        stop: f64,
    ) -> Figures {
        closed_loop_with::<L>(Values::<V>::start(), set_plant, stop)
    }

    fn closed_loop_with<const L: u8>(
        mut cv: Values<V>,
        set_plant: impl FnOnce(&mut Values<plant::V>),
        stop: f64,
    ) -> Figures {
        use plant::V as P;
        let rows = trench();
        let h = 1e-3;
        let mut pv = Values::<P>::start();
        set_plant(&mut pv);
        if let Ok(s) = std::env::var("TSBLF_SCALE") {
            cv.set_real(V::x3_scale, s.parse().unwrap());
        }
        if let Ok(s) = std::env::var("TSBLF_ETA") {
            cv.set_real(V::eta_eps, s.parse().unwrap());
        }
        if let Ok(s) = std::env::var("TSBLF_ETAW") {
            cv.set_real(V::eta_w, s.parse().unwrap());
        }
        if let Ok(s) = std::env::var("TSBLF_WIDTH") {
            cv.set_real(V::rbf_width, s.parse().unwrap());
        }
        if let Ok(s) = std::env::var("TSBLF_TC") {
            cv.set_real(V::tau_close, s.parse().unwrap());
        }
        if std::env::var("TSBLF_NOLAG").is_ok() {
            cv.set_real(V::tau_valve, 0.0);
            pv.set_real(P::tau_valve, 0.0);
        }
        if std::env::var("TSBLF_ONREF").is_ok() {
            pv.set_real(P::q_start_boom, rows[0][1]);
            pv.set_real(P::q_start_stick, rows[0][2]);
            pv.set_real(P::q_start_bucket, rows[0][3]);
        }
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut plant = Excavator000::instantiate(&pv, &mut ctx).unwrap();
        plant.initialize(&mut pv, &mut ctx).unwrap();
        let mut ctrl = Excavator000Ctl::<L>::instantiate(&cv, &mut ctx).unwrap();
        let pq = [P::q_boom, P::q_stick, P::q_bucket];
        let pqd = [P::q_dot_boom, P::q_dot_stick, P::q_dot_bucket];
        let pp1 = [P::p1_boom, P::p1_stick, P::p1_bucket];
        let pp2 = [P::p2_boom, P::p2_stick, P::p2_bucket];
        let pu = [
            [P::u1_boom, P::u2_boom],
            [P::u1_stick, P::u2_stick],
            [P::u1_bucket, P::u2_bucket],
        ];
        let feed = |cv: &mut Values<V>, pv: &Values<P>, row: &[f64; 13]| {
            for i in 0..3 {
                for k in 0..4 {
                    cv.set_real(X_D[i][k], row[1 + 3 * k + i]);
                }
                cv.set_real(Q[i], pv.real(pq[i]));
                cv.set_real(QD[i], pv.real(pqd[i]));
                cv.set_real(P1[i], pv.real(pp1[i]));
                cv.set_real(P2[i], pv.real(pp2[i]));
            }
        };
        feed(&mut cv, &pv, &rows[0]);
        ctrl.initialize(&mut cv, &mut ctx).unwrap();
        let mut fig = Figures::default();
        let n = ((stop / h).round() as usize).min(rows.len() - 1);
        let mut evs = Vec::new();
        for k in 0..n {
            let t = k as f64 * h;
            feed(&mut cv, &pv, &rows[k]);
            {
                let mut c = Ctx::new(None, 0.0, &mut evs);
                ctrl.step(&mut cv, t, h, &mut c).unwrap();
            }
            for i in 0..3 {
                for j in 0..2 {
                    pv.set_real(pu[i][j], cv.real(OUT[i][j]));
                }
            }
            {
                let mut c = Ctx::new(None, 0.0, &mut evs);
                plant.step(&mut pv, t, h, &mut c).unwrap();
            }
            let bounds = [OUT[0][5], OUT[0][6], OUT[0][7]];
            let _ = bounds;
            for i in 0..3 {
                let e = [cv.real(OUT[i][2]), cv.real(OUT[i][3]), cv.real(OUT[i][4])];
                // The errors are those of the sample at t: compare with F(t).
                let p = Excavator000Ctl::<L>::params(&cv);
                for m in 0..3 {
                    let f = p.f[m].value(t) * if m == 2 { p.x3_scale } else { 1.0 };
                    fig.max_e[i][m] = fig.max_e[i][m].max(e[m].abs());
                    if e[m].abs() >= f {
                        fig.violations[i][m] += 1;
                    }
                }
            }
            if cv.integer(V::saturated) != 0 {
                fig.saturated += 1;
            }
            if let Ok(j) = std::env::var("TSBLF_JOINT") {
                let i: usize = j.parse().unwrap();
                if k % 10 == 0 {
                    println!("J t {t:.3} e {:+.4} {:+.4} {:+.3} u {:+.3} {:+.3} p {:.2} {:.2} act {} nn {:+.3} {:+.3e} sat {:06b} qd {:+.3} ref {:+.3}",
                        cv.real(OUT[i][2]), cv.real(OUT[i][3]), cv.real(OUT[i][4]) * 1e-6,
                        cv.real(OUT[i][0]), cv.real(OUT[i][1]), pv.real(pp1[i]) * 1e-6, pv.real(pp2[i]) * 1e-6,
                        cv.integer(ACTIVE[i]), cv.real(OUT[i][11]), cv.real(OUT[i][12]), cv.integer(V::saturated), pv.real(pqd[i]), rows[k][4 + i]);
                }
            }
            if std::env::var("TSBLF_TRACE").is_ok()
                && k % 5 == 0
                && t < std::env::var("TSBLF_TRACE").map_or(0.2, |s| s.parse().unwrap_or(0.2))
            {
                let r = |v: V| cv.real(v);
                println!(
                    "t {t:.3} e1 {:+.4} {:+.4} {:+.4} e2 {:+.4} {:+.4} {:+.4} e3 {:+.3} {:+.3} {:+.3} MPa u {:+.3} {:+.3} {:+.3} {:+.3} {:+.3} {:+.3} p {:.2} {:.2} {:.2} {:.2}",
                    r(V::e1_boom), r(V::e1_stick), r(V::e1_bucket),
                    r(V::e2_boom), r(V::e2_stick), r(V::e2_bucket),
                    r(V::e3_boom) * 1e-6, r(V::e3_stick) * 1e-6, r(V::e3_bucket) * 1e-6,
                    r(V::u1_boom), r(V::u2_boom), r(V::u1_stick), r(V::u2_stick), r(V::u1_bucket), r(V::u2_bucket),
                    pv.real(P::p1_boom) * 1e-6, pv.real(P::p2_boom) * 1e-6, pv.real(P::p1_stick) * 1e-6, pv.real(P::p2_stick) * 1e-6,
                );
                println!("   sat {:06b} flags {:09b} nn1 {:.3} {:.3} {:.3} nn2 {:.3e} {:.3e} {:.3e} pb {:.2} {:.2}", cv.integer(V::saturated), cv.integer(V::barrier_flags), r(V::nn1_boom), r(V::nn1_stick), r(V::nn1_bucket), r(V::nn2_boom), r(V::nn2_stick), r(V::nn2_bucket), pv.real(P::p1_bucket) * 1e-6, pv.real(P::p2_bucket) * 1e-6
                );
            }
        }
        fig.events = evs.len();
        for i in 0..3 {
            fig.rod_side_at_start[i] = evs.iter().any(|e| {
                e.contains(&format!("{} flow control on the rod side", JOINTS[i]))
                    && e.ends_with("t = 0.0000 s")
            });
        }
        fig.switches = evs.iter().filter(|e| e.contains("flow control")).count();
        for e in evs.iter().take(20) {
            println!("event: {e}");
        }
        fig
    }

    fn report(name: &str, f: &Figures) {
        for i in 0..3 {
            println!(
                "{name} {:6}: max|e1| {:.5} rad, max|e2| {:.4} rad/s, max|e3| {:.3} MPa; \
                 violations e1/e2/e3 {:?}",
                JOINTS[i],
                f.max_e[i][0],
                f.max_e[i][1],
                f.max_e[i][2] * 1e-6,
                f.violations[i]
            );
        }
        println!(
            "{name}: {} samples with a clamped opening, {} events, {} switches",
            f.saturated, f.events, f.switches
        );
    }

    /// Sec. V-B's band for the barrier laws: `|e1| < F1(t)` on every joint at every sample.
    fn assert_inside_f1(name: &str, f: &Figures) {
        for i in 0..3 {
            assert!(
                f.max_e[i].iter().all(|x| x.is_finite()),
                "{name} {}",
                JOINTS[i]
            );
            assert_eq!(f.violations[i][0], 0, "{name} {}: e1 outside F1", JOINTS[i]);
        }
    }

    /// The ISSA trench from the paper's start pose, nominal plant, 1 ms, this module's defaults.
    /// Measured (2026-12-14): max |e1| 0.0066 / 0.0058 / 0.0090 rad (the bucket's is its
    /// initial offset), no sample outside F1; e2 and e3 do leave their bounds (the bucket's
    /// e2 in about a third of the samples), and the valves are clamped in most samples.
    /// The stick (-34.8 kN) and the bucket (-4.7 kN) start in tension: rod side at t = 0.
    /// `TSBLF_STOP`, `TSBLF_TRACE`, `TSBLF_JOINT` and the parameter variables below vary the run.
    #[test]
    fn trench_nominal() {
        let stop = std::env::var("TSBLF_STOP").map_or(6.3, |s| s.parse().unwrap());
        let f = closed_loop::<0>(|_| {}, stop);
        report("nominal", &f);
        assert_inside_f1("tsblf nominal", &f);
        assert!(f.switches >= 3, "{} switches", f.switches);
        assert!(f.rod_side_at_start == [false, true, true]);
    }

    /// The trench with eq. (56)'s 5 % and eq. (57)'s disturbances: still inside F1.
    #[test]
    fn trench_disturbed() {
        let stop = std::env::var("TSBLF_STOP").map_or(6.3, |s| s.parse().unwrap());
        let f = closed_loop::<0>(
            |pv| {
                pv.set_boolean(plant::V::unmodelled_on, true);
                pv.set_boolean(plant::V::disturbance_on, true);
            },
            stop,
        );
        report("disturbed", &f);
        assert_inside_f1("tsblf disturbed", &f);
    }

    /// The paper's gains as printed (eta_w 1, eta_eps 200, e3 in MPa, no valve-lag
    /// compensation) leave the bound within the run: the reason the defaults differ.
    #[test]
    fn printed_gains_leave_the_bound() {
        let mut cv = Values::<V>::start();
        cv.set_real(V::eta_w, 1.0);
        cv.set_real(V::eta_eps, 200.0);
        cv.set_real(V::x3_scale, 1e6);
        cv.set_real(V::tau_valve, 0.0);
        let f = closed_loop_with::<0>(cv, |_| {}, 6.3);
        report("printed", &f);
        assert!((0..3).any(|i| f.violations[i][0] > 0), "{f:?}");
    }

    /// TLBLF keeps its own bound; the SMC's crossings are only counted (the paper's says it
    /// crosses).
    #[test]
    fn comparison_controllers() {
        let stop = std::env::var("TSBLF_STOP").map_or(6.3, |s| s.parse().unwrap());
        let f = closed_loop::<1>(|_| {}, stop);
        report("tlblf", &f);
        assert_inside_f1("tlblf nominal", &f);
        let f = closed_loop::<2>(|_| {}, stop);
        report("smc", &f);
        for i in 0..3 {
            assert!(f.max_e[i][0].is_finite() && f.max_e[i][0] < 0.05, "{f:?}");
        }
    }

    /// FMU state save/restore covers the adaptive weights: a serialised and restored instance
    /// continues identically.
    #[test]
    fn state_round_trip() {
        let p = Excavator000Tsblf::params(&Values::<V>::start());
        let mut m = Excavator000Tsblf::fresh(&p, 0.0);
        m.nn1[1].w[3] = 0.7;
        m.theta[2] = [9e8, 12.0];
        m.active = [1, 2, 2];
        m.last_sample = 0.25;
        let bytes = postcard::to_allocvec(&m).unwrap();
        let back: Excavator000Tsblf = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(back, m);
    }

    /// The valve-bandwidth rule: the coupled steps 2-3 mode `k √r` is brought down to the
    /// valve's corner 1/tau_valve (r = (F3/F2)² for the barrier laws, 1 for the SMC), a slow
    /// joint keeps the full cancellation, and the rule is off with static valves or unset.
    #[test]
    fn the_valve_bandwidth_rule_caps_the_coupled_mode_at_the_valve_corner() {
        let v = Values::<V>::start();
        let (ts, tl, smc) = (
            Excavator000Tsblf::params(&v),
            Excavator000Tlblf::params(&v),
            Excavator000Smc::params(&v),
        );
        let t = 3.0;
        let r = (ts.f[2].value(t) / ts.f[1].value(t)).powi(2);
        let omega_v = 1.0 / ts.tau_valve;
        for k in [164.0, 20.0] {
            let mode = |p: &Params, r: f64| k * r.sqrt() * p.cross_scale(k, t).sqrt();
            assert!((mode(&ts, r) - omega_v).abs() < 1e-9 * omega_v, "{k}");
            assert!((mode(&tl, r) - omega_v).abs() < 1e-9 * omega_v, "{k}");
        }
        assert!((164.0 * smc.cross_scale(164.0, t).sqrt() - omega_v).abs() < 1e-9);
        assert_eq!(smc.cross_scale(20.0, t), 1.0);
        assert_eq!(ts.cross_scale(1.0, t), 1.0);
        let off = Params {
            valve_bandwidth: false,
            ..ts
        };
        let static_valves = Params {
            tau_valve: 0.0,
            ..ts
        };
        assert_eq!(off.cross_scale(164.0, t), 1.0);
        assert_eq!(static_valves.cross_scale(164.0, t), 1.0);
    }
}
