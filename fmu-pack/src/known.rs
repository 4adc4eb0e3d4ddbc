//! The checks known to miss, with what each is expected to do: the side it misses on and the
//! figure it was measured at (harness master unless a master is named), and why: the orderings
//! and ratios of the families, applied by [`crate::families::all`], validated with them (a record must name a declared check and
//! really miss it on its side) and written with each check into the family JSON. A band's
//! record is in its scenario file (`[band.expect]`, `[[band.expect_by_master]]`).
//!
//! The figures were measured with the FMUs of this tree in the harness master (`fmpy`) and in
//! libcosim; the tests (`python/excavator_fmu/checks.py`) fail when a check passes, misses on the
//! other side, or moves by more than [`crate::expect::TOLERANCE`] of its figure. A record
//! never widens a band: the band stays the paper's, and the record states how far we are.

use crate::expect::{fail, pass, Expect, Side};
use crate::family::Family;

/// What a known check does: misses on a side at a figure, or holds (in the master named).
#[derive(Debug, Clone, Copy)]
pub enum Known {
    Fail(Side, f64),
    Pass,
}

impl Known {
    fn expect(self, reason: &str) -> Expect {
        match self {
            Known::Fail(side, value) => fail(side, value, reason),
            Known::Pass => pass(reason),
        }
    }
}

/// (family, check key, master, outcome, reason).
pub type KnownCheck = (
    &'static str,
    &'static str,
    Option<&'static str>,
    Known,
    &'static str,
);

/// Attaches [`CHECKS`] to the families; a record for a family that does not exist becomes a
/// problem of the first family.
pub fn apply_to_families(mut v: Vec<Family>, rows: &[KnownCheck]) -> Vec<Family> {
    for &(id, key, master, outcome, reason) in rows {
        let e = outcome.expect(reason);
        let i = v.iter().position(|f| f.id == id);
        let (i, key) = match i {
            Some(i) => (i, key.to_owned()),
            None => (0, format!("{id}: {key}")),
        };
        if let Some(f) = v.get_mut(i) {
            *f = f.clone().expect(&key, master, e);
        }
    }
    v
}

// --- Reasons -----------------------------------------------------------------------------------

// Seed 002 (servo002).
const AC_SLOW: &str = "the AC with the paper's gains (k01 2, k02 3, k03 3 1/s) is slower than the \
    PID on this plant: on the sine its mean |e| beats the PID's but its max and spread do not; on \
    the multi-sine x 0.1 its mean and spread miss Table 3; see fmu-controller/src/servo002_ac.rs";
const BLBAC_BETTER: &str = "BLBAC runs on a plant that is exactly its nominal model, and its \
    model-based discretisation makes it far better relative to the PID than the paper's (38 % and \
    27 % of the PID's mean |e|): below the band, never above";

const SERVO_RIG: &str = "on the rig (Remark 1's parameter errors, a 1-3 ms valve lag, up to \
    200 N of constant force) AC and BLBAC, which keep Table 1's nominal model, lose to the PID by \
    one to two orders of magnitude: each drawn quantity alone at an end of its range breaks them, \
    the valve gain, leakage and valve lag most (the attribution table in docs/results.md); \
    BLBAC's adaptation covers only its B and K terms, the valve gain is outside its regressor \
    (docs/conditions.md)";
const SERVO_RIG_ORDER: &str = "on the rig BLBAC beats the AC in every draw, but both lose to the \
    PID by one to two orders of magnitude, so the ordering misses at its AC / PID step \
    (docs/conditions.md)";

// Seed 004 (cyl004).
const NN_PAPER: &str = "the paper's appendix network is 0.48-1.40 x the analytic b^-1 of the \
    simulated cylinder, outside the paper's own +/-25 % margin, so FL-neural with the paper's \
    weights tracks about twice as badly as on the rig (fmu-controller/src/cyl004_fl.rs)";
const NN_NOT_BEST: &str = "FL-neural is not the best: the paper's appendix network is 0.48-1.40 x \
    the analytic b^-1 of the simulated cylinder (outside the paper's +/-25 %), and FL-analytic runs \
    on its exact nominal model";
const FL_EXACT: &str =
    "the simulated cylinder is FL-analytic's nominal model (exactly at 30 C, up \
    to the oil model at 20/40 C) and has none of the rig's unmodelled effects (Sec. 3.2 a-d), so \
    FL-analytic gains far more over the PID than on the rig: below the band, never above";
const PID_RIG: &str = "PID and PID+FF with the paper's gains land above the rig's figures on this \
    plant model (sine 1-20 %, polynomial up to 1.8x for PID+FF at 20/30 C)";

// Seed 000 (excavator000).
const CROSS_TERM: &str =
    "the barrier laws cancel the step-2 cross term with b2 K e3 / b3, which for \
    small errors scales the velocity error into the force loop by (F3/F2)^2, about 120 at steady \
    state with e3 in 10 MPa: it drives the stick's and bucket's valves into saturation (bang-bang \
    at about 8 Hz); the unbounded SMC's cross term is about 120 times smaller, so its error range \
    is the lowest";
const BUCKET_OVERSHOOT: &str =
    "the bucket's overshoot is a tie between TSBLF and TLBLF (0.18 % of \
    its 1.44 rad stroke)";
const SETTLED: &str = "the error starts inside the harness's settling band (2 % of the joint's \
    range) and stays there, so both settling times are 0 (a tie); the paper's settling criterion \
    is not given";

const PAPER_TRANSIENT: &str = "under the paper condition the TLBLF's transient range is below the \
    TSBLF's: the two barrier laws have the same linearisation (gain 14.6 1/s), the range is floored \
    by the start offsets and decided by the boom's undershoot; the order TLBLF < TSBLF was seen in \
    the review's run before the declaration (docs/seed000.md)";
const PAPER_OVERSHOOT_TIE: &str = "neither barrier law overshoots the stick under the paper \
    condition (0 and 0 %): a tie";

const PAPER_TRANSIENT_POSE2: &str = "from the second start pose (every start offset's sign \
    turned; not run before the declaration) the transient order is reversed, SMC < TLBLF < TSBLF \
    (6.17 / 5.76 / 5.42 mrad): the start offsets floor the range and the two barrier laws share \
    their linearisation";

// Seed 001 (manip001).
const PPC_EXACT: &str = "noise-free, C2 is far better relative to C1 than on the rig (paper: mean \
    |e| 38.7 % / 38.2 %, spread 40.3 % / 39.2 % of the PI's): the plant has none of the rig's \
    unmodelled effects and C2's RBF and theta estimates learn the payload within seconds; below \
    the band, never above";
const C3_VS_C1: &str = "noise-free, C3 is far better relative to C1 than on the rig, as C2 is \
    (paper 35.0 % / 35.3 % and 37.0 % / 37.2 %): below the band, never above";
const C3_MEAN: &str = "noise-free, C3 does not beat C2 on the mean error (paper C3/C2 0.904 boom, \
    0.925 arm): its trained F_D sits on its +/-0.02 V bound, a constant bias (issue 21)";
const C3_ARM_SIGMA: &str = "noise-free, C3's arm spread is above C2's (paper C3/C2 0.948)";
const C3_BOOM_SIGMA: &str =
    "noise-free, C3's boom spread is within about 1 % of C2's: below 1, but \
    above the cap (1 + paper) / 2 that tells an improvement (paper 0.918) from none";
const C3_NO_GAIN_RIG: &str =
    "with the rig's noise C3 is within 0.2-2.5 % of C2 (noise sampled every 10 ms) (paper 7.5-9.6 %): \
    below 1 but above the cap (1 + paper) / 2; its trained F_D sits on its +/-0.02 V bound, a \
    constant bias (issue 21)";
const C3_MEAN_LIBCOSIM: &str = "in libcosim C3's mean error is far above C2's: its compensator \
    does not hold libcosim's extra step of loop delay (the harness master has its own record)";
const C3_BOOM_SIGMA_LIBCOSIM: &str = "in libcosim C3's boom spread is above C2's (the harness \
    master: just below it)";
const C3_ARM_SIGMA_LIBCOSIM: &str = "in libcosim C3's arm spread is far above C2's";
const LIBCOSIM_DELAY_001: &str = "noise-free, C2 and C3 are far better relative to C1 than on the \
    rig in libcosim too (below the band, never above); libcosim's extra step of delay moves the \
    figure by more than the tolerance from the harness master's, so it has its own record";
const HOLDS_IN_LIBCOSIM_001: &str =
    "in libcosim C3 loses enough to C1's delay-tolerant PI for the \
    ratio to land inside the paper's band";

// --- Records -----------------------------------------------------------------------------------

/// Family orderings and ratios known to miss.
pub const CHECKS: &[KnownCheck] = &[
    (
        "cyl004_poly_20c",
        "ordering:y.rmse:cyl004_poly_20c_fl_nn<cyl004_poly_20c_fl<cyl004_poly_20c_pidff<cyl004_poly_20c_pid",
        None,
        Known::Fail(Side::Above, 1.68581),
        NN_NOT_BEST,
    ),
    (
        "cyl004_poly_20c",
        "ratio:cyl004_poly_20c_pidff/cyl004_poly_20c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.626315),
        PID_RIG,
    ),
    (
        "cyl004_poly_20c",
        "ratio:cyl004_poly_20c_fl/cyl004_poly_20c_pid:y.rmse",
        None,
        Known::Fail(Side::Below, 0.144573),
        FL_EXACT,
    ),
    (
        "cyl004_poly_20c",
        "ratio:cyl004_poly_20c_fl_nn/cyl004_poly_20c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.243722),
        NN_PAPER,
    ),
    (
        "cyl004_poly_30c",
        "ordering:y.rmse:cyl004_poly_30c_fl_nn<cyl004_poly_30c_fl<cyl004_poly_30c_pidff<cyl004_poly_30c_pid",
        None,
        Known::Fail(Side::Above, 533.41),
        NN_NOT_BEST,
    ),
    (
        "cyl004_poly_30c",
        "ratio:cyl004_poly_30c_fl/cyl004_poly_30c_pid:y.rmse",
        None,
        Known::Fail(Side::Below, 0.000646086),
        FL_EXACT,
    ),
    (
        "cyl004_poly_30c",
        "ratio:cyl004_poly_30c_fl_nn/cyl004_poly_30c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.344629),
        NN_PAPER,
    ),
    (
        "cyl004_poly_40c",
        "ordering:y.rmse:cyl004_poly_40c_fl_nn<cyl004_poly_40c_fl<cyl004_poly_40c_pidff<cyl004_poly_40c_pid",
        None,
        Known::Fail(Side::Above, 2.10108),
        NN_NOT_BEST,
    ),
    (
        "cyl004_poly_40c",
        "ratio:cyl004_poly_40c_fl_nn/cyl004_poly_40c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.414865),
        NN_PAPER,
    ),
    (
        "cyl004_sine_20c",
        "ordering:y.rmse:cyl004_sine_20c_fl_nn<cyl004_sine_20c_pidff<cyl004_sine_20c_fl<cyl004_sine_20c_pid",
        None,
        Known::Fail(Side::Above, 1.31632),
        NN_NOT_BEST,
    ),
    (
        "cyl004_sine_20c",
        "ratio:cyl004_sine_20c_fl/cyl004_sine_20c_pid:y.rmse",
        None,
        Known::Fail(Side::Below, 0.362389),
        FL_EXACT,
    ),
    (
        "cyl004_sine_20c",
        "ratio:cyl004_sine_20c_fl_nn/cyl004_sine_20c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.606313),
        NN_PAPER,
    ),
    (
        "cyl004_sine_30c",
        "ordering:y.rmse:cyl004_sine_30c_fl_nn<cyl004_sine_30c_fl<cyl004_sine_30c_pidff<cyl004_sine_30c_pid",
        None,
        Known::Fail(Side::Above, 809.856),
        NN_NOT_BEST,
    ),
    (
        "cyl004_sine_30c",
        "ratio:cyl004_sine_30c_fl/cyl004_sine_30c_pid:y.rmse",
        None,
        Known::Fail(Side::Below, 0.000813942),
        FL_EXACT,
    ),
    (
        "cyl004_sine_30c",
        "ratio:cyl004_sine_30c_fl_nn/cyl004_sine_30c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.659175),
        NN_PAPER,
    ),
    (
        "cyl004_sine_40c",
        "ordering:y.rmse:cyl004_sine_40c_fl_nn<cyl004_sine_40c_fl<cyl004_sine_40c_pidff<cyl004_sine_40c_pid",
        None,
        Known::Fail(Side::Above, 2.08217),
        NN_NOT_BEST,
    ),
    (
        "cyl004_sine_40c",
        "ratio:cyl004_sine_40c_fl/cyl004_sine_40c_pid:y.rmse",
        None,
        Known::Fail(Side::Below, 0.303941),
        FL_EXACT,
    ),
    (
        "cyl004_sine_40c",
        "ratio:cyl004_sine_40c_fl_nn/cyl004_sine_40c_pid:y.rmse",
        None,
        Known::Fail(Side::Above, 0.632857),
        NN_PAPER,
    ),
    (
        "excavator000_trench",
        "ordering:q_boom_transient+q_stick_transient+q_bucket_transient.error_range:excavator000_trench_tsblf<excavator000_trench_tlblf<excavator000_trench_smc",
        None,
        Known::Fail(Side::Above, 1.10504),
        CROSS_TERM,
    ),
    (
        "excavator000_trench",
        "ordering:q_boom_steady+q_stick_steady+q_bucket_steady.error_range:excavator000_trench_tsblf<excavator000_trench_tlblf<excavator000_trench_smc",
        None,
        Known::Fail(Side::Above, 1.37286),
        CROSS_TERM,
    ),
    (
        "excavator000_trench",
        "ordering:q_stick.settling_time:excavator000_trench_tsblf<excavator000_trench_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
    (
        "excavator000_trench",
        "ordering:q_bucket.overshoot:excavator000_trench_tsblf<excavator000_trench_tlblf",
        None,
        Known::Fail(Side::Above, 1.0123),
        BUCKET_OVERSHOOT,
    ),
    (
        "excavator000_trench",
        "ordering:q_bucket.settling_time:excavator000_trench_tsblf<excavator000_trench_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
    (
        "manip001_rig",
        "ratio:manip001_rig_ac/manip001_rig_ppc:q1.mean_abs_error",
        None,
        Known::Fail(Side::Above, 0.99823),
        C3_NO_GAIN_RIG,
    ),
    (
        "manip001_rig",
        "ratio:manip001_rig_ac/manip001_rig_ppc:q1.std_abs_error",
        None,
        Known::Fail(Side::Above, 0.993858),
        C3_NO_GAIN_RIG,
    ),
    (
        "manip001_rig",
        "ratio:manip001_rig_ac/manip001_rig_ppc:q2.mean_abs_error",
        None,
        Known::Fail(Side::Above, 0.98874),
        C3_NO_GAIN_RIG,
    ),
    (
        "manip001_rig",
        "ratio:manip001_rig_ac/manip001_rig_ppc:q2.std_abs_error",
        None,
        Known::Fail(Side::Above, 0.974782),
        C3_NO_GAIN_RIG,
    ),
    (
        "manip001_sine",
        "ordering:q1.mean_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        None,
        Known::Fail(Side::Above, 1.07913),
        C3_MEAN,
    ),
    (
        "manip001_sine",
        "ordering:q2.mean_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        None,
        Known::Fail(Side::Above, 1.00486),
        C3_MEAN,
    ),
    (
        "manip001_sine",
        "ordering:q2.std_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        None,
        Known::Fail(Side::Above, 1.05879),
        C3_ARM_SIGMA,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q1.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.0357871),
        PPC_EXACT,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q1.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.0386189),
        C3_VS_C1,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q1.mean_abs_error",
        None,
        Known::Fail(Side::Above, 1.07913),
        C3_MEAN,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q1.std_abs_error",
        None,
        Known::Fail(Side::Below, 0.124936),
        PPC_EXACT,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q1.std_abs_error",
        None,
        Known::Fail(Side::Below, 0.123426),
        C3_VS_C1,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q1.std_abs_error",
        None,
        Known::Fail(Side::Above, 0.987914),
        C3_BOOM_SIGMA,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q2.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.122301),
        PPC_EXACT,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q2.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.122895),
        C3_VS_C1,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q2.mean_abs_error",
        None,
        Known::Fail(Side::Above, 1.00486),
        C3_MEAN,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q2.std_abs_error",
        None,
        Known::Fail(Side::Below, 0.208099),
        PPC_EXACT,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q2.std_abs_error",
        None,
        Known::Fail(Side::Below, 0.220334),
        C3_VS_C1,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q2.std_abs_error",
        None,
        Known::Fail(Side::Above, 1.05879),
        C3_ARM_SIGMA,
    ),
    (
        "servo_multisine",
        "ordering:y.mean_abs_error:servo_multisine_blbac<servo_multisine_ac<servo_multisine_pid",
        None,
        Known::Fail(Side::Above, 1.24015),
        AC_SLOW,
    ),
    (
        "servo_multisine",
        "ordering:y.std_abs_error:servo_multisine_blbac<servo_multisine_ac<servo_multisine_pid",
        None,
        Known::Fail(Side::Above, 1.00206),
        AC_SLOW,
    ),
    (
        "servo_multisine",
        "ratio:servo_multisine_ac/servo_multisine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Above, 1.24015),
        AC_SLOW,
    ),
    (
        "servo_multisine",
        "ratio:servo_multisine_blbac/servo_multisine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.0147989),
        BLBAC_BETTER,
    ),
    (
        "servo_sine_rig",
        "ordering:y.max_abs_error:servo_sine_blbac<servo_sine_ac<servo_sine_pid",
        None,
        Known::Fail(Side::Above, 62.736),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_sine_rig",
        "ordering:y.mean_abs_error:servo_sine_blbac<servo_sine_ac<servo_sine_pid",
        None,
        Known::Fail(Side::Above, 52.2338),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_sine_rig",
        "ordering:y.std_abs_error:servo_sine_blbac<servo_sine_ac<servo_sine_pid",
        None,
        Known::Fail(Side::Above, 57.3606),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_sine_rig",
        "ratio:servo_sine_ac/servo_sine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Above, 49.6222),
        SERVO_RIG,
    ),
    (
        "servo_sine_rig",
        "ratio:servo_sine_blbac/servo_sine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Above, 22.8745),
        SERVO_RIG,
    ),
    (
        "servo_multisine_rig",
        "ordering:y.max_abs_error:servo_multisine_blbac<servo_multisine_ac<servo_multisine_pid",
        None,
        Known::Fail(Side::Above, 59.225),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_multisine_rig",
        "ordering:y.mean_abs_error:servo_multisine_blbac<servo_multisine_ac<servo_multisine_pid",
        None,
        Known::Fail(Side::Above, 100.817),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_multisine_rig",
        "ordering:y.std_abs_error:servo_multisine_blbac<servo_multisine_ac<servo_multisine_pid",
        None,
        Known::Fail(Side::Above, 64.5949),
        SERVO_RIG_ORDER,
    ),
    (
        "servo_multisine_rig",
        "ratio:servo_multisine_ac/servo_multisine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Above, 95.7764),
        SERVO_RIG,
    ),
    (
        "servo_multisine_rig",
        "ratio:servo_multisine_blbac/servo_multisine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Above, 8.26938),
        SERVO_RIG,
    ),
    (
        "servo_sine",
        "ordering:y.max_abs_error:servo_sine_blbac<servo_sine_ac<servo_sine_pid",
        None,
        Known::Fail(Side::Above, 1.34137),
        AC_SLOW,
    ),
    (
        "servo_sine",
        "ordering:y.std_abs_error:servo_sine_blbac<servo_sine_ac<servo_sine_pid",
        None,
        Known::Fail(Side::Above, 1.30321),
        AC_SLOW,
    ),
    (
        "servo_sine",
        "ratio:servo_sine_blbac/servo_sine_pid:y.mean_abs_error",
        None,
        Known::Fail(Side::Below, 0.0610366),
        BLBAC_BETTER,
    ),
    (
        "manip001_sine",
        "ordering:q1.mean_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        Some("libcosim"),
        Known::Fail(Side::Above, 2.682),
        C3_MEAN_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ordering:q1.std_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        Some("libcosim"),
        Known::Fail(Side::Above, 1.47788),
        C3_BOOM_SIGMA_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ordering:q2.mean_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        Some("libcosim"),
        Known::Fail(Side::Above, 2.42269),
        C3_MEAN_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ordering:q2.std_abs_error:manip001_sine_ac<manip001_sine_ppc<manip001_sine_pi",
        Some("libcosim"),
        Known::Fail(Side::Above, 1.68797),
        C3_ARM_SIGMA_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q1.mean_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Below, 0.0319956),
        LIBCOSIM_DELAY_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q1.mean_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Below, 0.0858124),
        LIBCOSIM_DELAY_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q1.mean_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Above, 2.682),
        C3_MEAN_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q1.std_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Below, 0.186521),
        LIBCOSIM_DELAY_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q1.std_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Above, 1.47788),
        C3_BOOM_SIGMA_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q2.mean_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Below, 0.131777),
        LIBCOSIM_DELAY_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q2.mean_abs_error",
        Some("libcosim"),
        Known::Pass,
        HOLDS_IN_LIBCOSIM_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q2.mean_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Above, 2.42269),
        C3_MEAN_LIBCOSIM,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ppc/manip001_sine_pi:q2.std_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Below, 0.246948),
        LIBCOSIM_DELAY_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_pi:q2.std_abs_error",
        Some("libcosim"),
        Known::Pass,
        HOLDS_IN_LIBCOSIM_001,
    ),
    (
        "manip001_sine",
        "ratio:manip001_sine_ac/manip001_sine_ppc:q2.std_abs_error",
        Some("libcosim"),
        Known::Fail(Side::Above, 1.68797),
        C3_ARM_SIGMA_LIBCOSIM,
    ),
    (
        "excavator000_trench_paper",
        "ordering:q_boom_transient+q_stick_transient+q_bucket_transient.error_range:excavator000_trench_paper_tsblf<excavator000_trench_paper_tlblf<excavator000_trench_paper_smc",
        None,
        Known::Fail(Side::Above, 1.12224),
        PAPER_TRANSIENT,
    ),
    (
        "excavator000_trench_paper",
        "ordering:q_stick.overshoot:excavator000_trench_paper_tsblf<excavator000_trench_paper_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        PAPER_OVERSHOOT_TIE,
    ),
    (
        "excavator000_trench_paper",
        "ordering:q_stick.settling_time:excavator000_trench_paper_tsblf<excavator000_trench_paper_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
    (
        "excavator000_trench_paper",
        "ordering:q_bucket.settling_time:excavator000_trench_paper_tsblf<excavator000_trench_paper_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
    (
        "excavator000_trench_paper_pose2",
        "ordering:q_boom_transient+q_stick_transient+q_bucket_transient.error_range:excavator000_trench_paper_pose2_tsblf<excavator000_trench_paper_pose2_tlblf<excavator000_trench_paper_pose2_smc",
        None,
        Known::Fail(Side::Above, 1.0716),
        PAPER_TRANSIENT_POSE2,
    ),
    (
        "excavator000_trench_paper_pose2",
        "ordering:q_stick.overshoot:excavator000_trench_paper_pose2_tsblf<excavator000_trench_paper_pose2_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        PAPER_OVERSHOOT_TIE,
    ),
    (
        "excavator000_trench_paper_pose2",
        "ordering:q_stick.settling_time:excavator000_trench_paper_pose2_tsblf<excavator000_trench_paper_pose2_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
    (
        "excavator000_trench_paper_pose2",
        "ordering:q_bucket.settling_time:excavator000_trench_paper_pose2_tsblf<excavator000_trench_paper_pose2_tlblf",
        None,
        Known::Fail(Side::Above, 1.0),
        SETTLED,
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expect::Outcome;
    use crate::scenario::Metric;

    #[test]
    fn records_land_on_their_checks_and_orphans_are_problems() {
        let s = crate::scenarios::all();
        let sc = s.iter().find(|s| s.id == "servo_sine_ac").unwrap();
        let b = sc
            .bands
            .iter()
            .find(|b| b.metric == Metric::StdAbsError)
            .unwrap();
        assert!(b.expect.any.is_none());
        assert!(matches!(
            b.expect.by_master[0].1.outcome,
            Outcome::Fail {
                side: Side::Above,
                ..
            }
        ));
        let rows: &[KnownCheck] = &[("servo_sine", "ordering:nothing", None, Known::Pass, "r")];
        let f = apply_to_families(crate::families::all(), rows);
        let p = f[0].problems(&s);
        assert!(p.iter().any(|p| p.contains("ordering:nothing")), "{p:?}");
    }
}
