//! Offline training of C3's actor-critic compensator (Sec. 5), run by `scripts/train-001`.
//!
//! The training algorithm is the FMU's own: C3 ([`crate::manip001_ac`]) with online adaptation
//! on, in a closed loop with the `manip001` plant, and the networks it ends an iteration with
//! carried into the next. Per Sec. 5:
//!
//! - *Excitation trajectory* (Fig. 7; its shape is not printed): two sines per joint about the
//!   scenarios' working range, at rest at t = 0: boom `20 + 8 (1 − cos 0.3 t) + 2 (1 − cos
//!   0.7 t)` deg (20..40), arm `−75 + 12 (1 − cos 0.25 t) + 4 (1 − cos 0.6 t)` deg (−75..−43);
//!   the plant starts at rest on its t = 0 pose.
//! - *Irregular disturbance* (Fig. 6): the plant's internal one (a seeded sum of four sines,
//!   `dist_seed` = the training seed) with peaks [`DIST_AMP`] N·m, the 20 kg payload on.
//! - *Iterations* until the mean |e| over both joints falls below `threshold` (deg) or the cap
//!   (Sec. 5's boom training: 30 iterations). Each iteration restarts the plant and C2's RBF
//!   networks (a new episode); only the actor and critic carry over.
//!
//! Deterministic: the initial weights come from [`crate::manip001_ac::initial_weights`]`(seed)`
//! and nothing else is random.

use crate::manip001_ac::{initial_weights, Manip001Ac, WeightsFile, V as C};
use fmu_core::{Ctx, Model, Values};
use fmu_plant::manip001::{Manip001, V as P};

const DEG: f64 = core::f64::consts::PI / 180.0;
/// Peaks of the training disturbance torques (N·m), boom and arm: of the order of the 20 kg
/// payload's moment at the teeth (about 2 m × 196 N).
pub const DIST_AMP: [f64; 2] = [400.0, 200.0];
/// Sample and communication step (s).
const H: f64 = 0.01;

/// Training options.
#[derive(Debug, Clone)]
pub struct Options {
    pub seed: u64,
    /// Largest number of iterations.
    pub iterations: usize,
    /// Length of one iteration (s).
    pub length: f64,
    /// Stop when the iteration's mean |e| over both joints is below this (deg).
    pub threshold: f64,
}

impl Options {
    /// The full training: 30 iterations of 31.4 s (one period of the slowest sine), 0.002 deg.
    pub fn full(seed: u64) -> Options {
        Options {
            seed,
            iterations: 30,
            length: 31.4,
            threshold: 0.002,
        }
    }
    /// A quick run for the determinism test: 2 iterations of 2 s.
    pub fn quick(seed: u64) -> Options {
        Options {
            seed,
            iterations: 2,
            length: 2.0,
            threshold: 0.0,
        }
    }
}

/// The excitation trajectory `[q, q̇, q̈]` per joint (rad) at `t`.
pub fn excitation(t: f64) -> [[f64; 3]; 2] {
    // (start deg, [(amplitude deg, ω rad/s); 2]): q = start + Σ a (1 − cos ω t), at rest at
    // t = 0 (a start with a rate beyond k_a2(0) = 2.9 deg/s breaks C2's rate barrier at once).
    let joints = [
        (20.0, [(8.0, 0.3), (2.0, 0.7)]),
        (-75.0, [(12.0, 0.25), (4.0, 0.6)]),
    ];
    joints.map(|(c, sines)| {
        let mut r = [c * DEG, 0.0, 0.0];
        for (a, w) in sines {
            let (s, co) = (w * t).sin_cos();
            r[0] += a * DEG * (1.0 - co);
            r[1] += a * DEG * w * s;
            r[2] += a * DEG * w * w * co;
        }
        r
    })
}

/// One episode of `length` s from the weights `w`; returns the networks it ends with and the
/// mean |e| per joint (deg).
pub fn episode(
    w: &WeightsFile,
    o: &Options,
    dir: &std::path::Path,
) -> Result<(WeightsFile, [f64; 2]), String> {
    let file = dir.join("weights.json");
    std::fs::write(&file, serde_json::to_string(w).map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;
    let mut events = Vec::new();
    let mut ctx = Ctx::new(Some(dir), 0.0, &mut events);
    let mut pv = Values::<P>::start();
    let r0 = excitation(0.0);
    pv.set_real(P::q1_start, r0[0][0]);
    pv.set_real(P::q2_start, r0[1][0]);
    pv.set_real(P::dist_amp1, DIST_AMP[0]);
    pv.set_real(P::dist_amp2, DIST_AMP[1]);
    pv.set_integer(P::dist_seed, (o.seed % 2_147_483_647) as i32);
    let mut plant = Manip001::instantiate(&pv, &mut ctx)?;
    plant.initialize(&mut pv, &mut ctx)?;
    let mut cv = Values::<C>::start();
    cv.set_boolean(C::adapt_online, true);
    let mut c = Manip001Ac::instantiate(&cv, &mut ctx)?;
    let n = (o.length / H).round() as usize;
    let mut sum = [0.0; 2];
    for k in 0..n {
        let t = k as f64 * H;
        let r = excitation(t);
        for (var, x) in [
            (C::q1_d, r[0][0]),
            (C::q1_d_dot, r[0][1]),
            (C::q1_d_ddot, r[0][2]),
            (C::q2_d, r[1][0]),
            (C::q2_d_dot, r[1][1]),
            (C::q2_d_ddot, r[1][2]),
            (C::q1, pv.real(P::q1)),
            (C::q2, pv.real(P::q2)),
            (C::q1_dot, pv.real(P::q1_dot)),
            (C::q2_dot, pv.real(P::q2_dot)),
            (C::p11, pv.real(P::p11)),
            (C::p12, pv.real(P::p12)),
            (C::p21, pv.real(P::p21)),
            (C::p22, pv.real(P::p22)),
        ] {
            cv.set_real(var, x);
        }
        sum[0] += (pv.real(P::q1) - r[0][0]).abs() / DEG;
        sum[1] += (pv.real(P::q2) - r[1][0]).abs() / DEG;
        if k == 0 {
            c.initialize(&mut cv, &mut ctx)?;
        }
        c.step(&mut cv, t, H, &mut ctx)
            .map_err(|e| format!("training episode at t = {t} s: {e:?}"))?;
        pv.set_real(P::u1, cv.real(C::u1));
        pv.set_real(P::u2, cv.real(C::u2));
        plant
            .step(&mut pv, t, H, &mut ctx)
            .map_err(|e| format!("plant at t = {t} s: {e:?}"))?;
    }
    let (actor, critic) = c.networks();
    let out = WeightsFile {
        format: w.format.clone(),
        comment: w.comment.clone(),
        actor: actor.clone(),
        critic: critic.clone(),
    };
    Ok((out, [sum[0] / n as f64, sum[1] / n as f64]))
}

/// Trains from `initial_weights(seed)`; returns the weights and the mean |e| per iteration.
/// `dir` is a scratch folder (the FMU reads its weights from a file there).
pub fn train(o: &Options, dir: &std::path::Path) -> Result<(WeightsFile, Vec<[f64; 2]>), String> {
    let mut w = initial_weights(o.seed);
    let mut history = Vec::new();
    for _ in 0..o.iterations {
        let (next, mean) = episode(&w, o, dir)?;
        w = next;
        history.push(mean);
        if 0.5 * (mean[0] + mean[1]) < o.threshold {
            break;
        }
    }
    Ok((w, history))
}
