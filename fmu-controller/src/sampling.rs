//! Sample-and-hold timing of the sampled controllers (the seed-002 PID, BLBAC and AC).
//!
//! With `ts = 0` a controller samples at every communication point. With `ts > 0` the sampling
//! instants are `t_k = t_start + k ts` (`t_start` from `fmi2SetupExperiment`); a step
//! `[t, t + h)` that contains one or more instants not yet taken samples once, at `t`, with the
//! inputs at `t` (they are all the master gives), and otherwise holds the command. When `h`
//! divides `ts` this is exact sample-and-hold at `t = k ts`. When it does not, the sample moves
//! to the last communication point at or before its instant, so the command is never applied
//! later than the sampled controller would apply it; several instants inside one step collapse
//! into one sample. A controller cannot sample faster than the communication grid: `ts < h`
//! behaves as `ts = h`. Integrators inside a controller use the time actually elapsed between
//! samples, so their rate per second does not depend on the grid.

use fmu_core::StepError;
use serde::{Deserialize, Serialize};

/// The most sample periods a step may end after the grid's origin: 2^53, the largest count of
/// instants a `f64` index holds exactly.
pub const MAX_INSTANTS: f64 = 9_007_199_254_740_992.0;

/// The sampling grid of one controller instance: its origin and the next instant not taken.
///
/// Serialised as its two fields in order (`t0`, `next_k`), which is also how the PID stored them
/// before this was factored out, so the PID's serialised states are unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SampleClock {
    /// Origin of the sampling grid t_start (s).
    t0: f64,
    /// Index k of the next sampling instant t_start + k ts not yet taken.
    next_k: u64,
}

/// A sample that is due: the index of the first instant after the step, which
/// [`SampleClock::take`] commits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Due(u64);

impl SampleClock {
    /// A grid starting at `t0`, before its first sample.
    pub fn new(t0: f64) -> SampleClock {
        SampleClock { t0, next_k: 0 }
    }

    /// Whether the step `[t, t + h)` samples (see the module documentation), for sample time
    /// `ts` (0 = every communication point).
    ///
    /// The decision is made on sample indices, not on sums of times: the end of the step is
    /// placed on the grid as `r = (t + h - t_start) / ts` sample periods, and the instants taken
    /// by the step are those with index below `r` less a tolerance of `1e-6` periods plus the
    /// rounding of `t` (communication points are sums of steps; a step ending within the
    /// tolerance of an instant ends *at* it, so that instant belongs to the next step). A last-bit
    /// difference in the master's time arithmetic (1e-12 s at ts = 1 ms) therefore moves no
    /// sample. Everything is arithmetic, without a search loop.
    ///
    /// # Errors
    /// [`StepError::Discard`] when the end of the step lies more than [`MAX_INSTANTS`] (2^53)
    /// sample periods from the grid's origin: beyond that a sample index is no longer exact in
    /// a `f64`, so which instants the step holds cannot be told. The master may retry a shorter
    /// step.
    pub fn due(&self, ts: f64, t: f64, h: f64) -> Result<Option<Due>, StepError> {
        if ts <= 0.0 {
            return Ok(Some(Due(0)));
        }
        let tol = 1e-6 + 4.0 * f64::EPSILON * t.abs() / ts;
        // The end of the step in sample periods, less the tolerance.
        let end = (t + h - self.t0) / ts - tol;
        // NaN (from an infinite t or h) fails this check too.
        let countable = end.abs() <= MAX_INSTANTS;
        if !countable {
            return Err(StepError::Discard(format!(
                "the step from t = {t} s over {h} s ends {:e} sample periods of ts = {ts} s                  after the sampling grid's origin {} s; more than 2^53 sample instants cannot                  be counted exactly: use a step shorter than {:e} s",
                (t + h - self.t0) / ts,
                self.t0,
                (MAX_INSTANTS * ts - (t - self.t0)).max(0.0)
            )));
        }
        // The first index at or after the end of the step: every index below it is taken by
        // this step. In range: 0 <= k_end <= 2^53, an integer-valued float.
        let k_end = end.ceil().max(0.0);
        // `next_k` never exceeds 2^53 (it is a former `k_end`), so the conversion is exact.
        if k_end <= self.next_k as f64 {
            return Ok(None);
        }
        Ok(Some(Due(k_end as u64)))
    }

    /// Marks the instants up to the end of the sampled step as taken.
    pub fn take(&mut self, due: Due) {
        self.next_k = due.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Which steps sample, on a grid of `n` steps of `h` with sample time `ts`.
    fn pattern(ts: f64, h: f64, n: usize) -> Vec<bool> {
        let times: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
        pattern_at(0.0, ts, &times)
    }

    /// Which steps sample when the communication points are `times` (steps between them).
    fn pattern_at(t0: f64, ts: f64, times: &[f64]) -> Vec<bool> {
        let mut clock = SampleClock::new(t0);
        times
            .windows(2)
            .map(|w| match clock.due(ts, w[0], w[1] - w[0]).unwrap() {
                Some(d) => {
                    clock.take(d);
                    true
                }
                None => false,
            })
            .collect()
    }

    /// The clock as it was before the index arithmetic: instants as products `t0 + k ts`
    /// compared with the end of the step, found by a search (kept here, bounded to small
    /// steps, as the reference the new clock must agree with).
    fn pattern_by_search(t0: f64, ts: f64, times: &[f64]) -> Vec<bool> {
        let mut next_k = 0u64;
        times
            .windows(2)
            .map(|w| {
                let (t, h) = (w[0], w[1] - w[0]);
                let tol = 1e-6 * ts + 4.0 * f64::EPSILON * t.abs();
                let instant = |k: u64| t0 + k as f64 * ts;
                let end = t + h - tol;
                if instant(next_k) >= end {
                    return false;
                }
                let mut k = ((end - t0) / ts).ceil().max(0.0) as u64;
                while instant(k) < end {
                    k += 1;
                }
                while k > next_k + 1 && instant(k - 1) >= end {
                    k -= 1;
                }
                next_k = k.max(next_k + 1);
                true
            })
            .collect()
    }

    /// Communication points of `n` steps of `h` from `t0`, accumulated as a master adding `h`
    /// does (`t += h`), or computed as `t0 + k h`.
    fn grid(t0: f64, h: f64, n: usize, accumulated: bool) -> Vec<f64> {
        let mut t = t0;
        (0..=n)
            .map(|k| {
                if accumulated {
                    let now = t;
                    t += h;
                    now
                } else {
                    t0 + k as f64 * h
                }
            })
            .collect()
    }

    const GRIDS: [(f64, f64); 9] = [
        (1e-3, 1e-3),
        (2e-3, 1e-3),
        (1e-3, 7e-4),
        (1e-3, 1e-4),
        (1e-2, 1e-3),
        (1e-2, 3e-3),
        (1e-3, 3e-3),
        (5e-4, 1e-4),
        (1e-3, 2.5e-4),
    ];

    /// Where the sample instants are the same, the index arithmetic takes the same samples as
    /// the former search: accumulated and computed times, grids from 0 and from 1.25 s, steps
    /// that divide ts and that do not.
    #[test]
    fn same_samples_as_the_former_search() {
        for (ts, h) in GRIDS {
            for t0 in [0.0, 1.25] {
                for accumulated in [false, true] {
                    let times = grid(t0, h, 20_000, accumulated);
                    assert_eq!(
                        pattern_at(t0, ts, &times),
                        pattern_by_search(t0, ts, &times),
                        "ts {ts}, h {h}, t0 {t0}, accumulated {accumulated}"
                    );
                }
            }
        }
    }

    /// A last-bit difference in the master's time arithmetic moves no sample: each
    /// communication point shifted by up to 1e-12 s (alternating signs, and one-sided), and the
    /// sums `t += h` instead of products, give the samples of the exact grid.
    #[test]
    fn robust_to_a_1e_12_perturbation_of_the_communication_points() {
        for (ts, h) in GRIDS {
            let exact = grid(0.0, h, 20_000, false);
            let expected = pattern_at(0.0, ts, &exact);
            assert!(
                expected.iter().any(|&s| s),
                "ts {ts}, h {h}: nothing samples"
            );
            let jitters: [&dyn Fn(usize) -> f64; 3] = [
                &|k| if k % 2 == 0 { 1e-12 } else { -1e-12 },
                &|k| if k % 3 == 0 { 1e-12 } else { 0.0 },
                &|k| if k % 5 == 1 { -1e-12 } else { 0.0 },
            ];
            for (j, jitter) in jitters.iter().enumerate() {
                let times: Vec<f64> = exact
                    .iter()
                    .enumerate()
                    .map(|(k, t)| if k == 0 { *t } else { t + jitter(k) })
                    .collect();
                assert_eq!(
                    pattern_at(0.0, ts, &times),
                    expected,
                    "ts {ts}, h {h}, jitter {j}"
                );
            }
            assert_eq!(
                pattern_at(0.0, ts, &grid(0.0, h, 20_000, true)),
                expected,
                "ts {ts}, h {h}, accumulated"
            );
        }
    }

    /// A step spanning more instants than a f64 counts exactly is refused at once (the former
    /// search never returned: its counter saturated and then wrapped); just below the limit
    /// the step samples once.
    #[test]
    fn huge_steps_are_refused_not_searched() {
        let clock = SampleClock::new(0.0);
        for h in [1e17, 1e20, 1e300, f64::MAX] {
            match clock.due(1e-3, 0.0, h) {
                Err(StepError::Discard(m)) => {
                    assert!(
                        m.contains("2^53") && m.contains("use a step shorter"),
                        "{m}"
                    )
                }
                other => panic!("h = {h}: {other:?}"),
            }
        }
        let mut clock = SampleClock::new(0.0);
        let h = 0.5 * MAX_INSTANTS * 1e-3;
        let due = clock.due(1e-3, 0.0, h).unwrap().expect("samples");
        clock.take(due);
        assert_eq!(clock.next_k, (0.5 * MAX_INSTANTS) as u64);
        // There one ulp of t is about 1 ms: the next step that samples must be well longer.
        assert_eq!(clock.due(1e-3, h, 10.0).unwrap().map(|_| ()), Some(()));
        // ts = 0 samples at every point, whatever the step.
        assert!(SampleClock::new(0.0)
            .due(0.0, 0.0, 1e300)
            .unwrap()
            .is_some());
    }

    #[test]
    fn every_step_divides_and_does_not_divide() {
        assert_eq!(pattern(1e-3, 1e-3, 4), [true; 4]);
        assert_eq!(
            pattern(2e-3, 1e-3, 6),
            [true, false, true, false, true, false]
        );
        // 0.7 ms steps: the instants 0, 1, 2, 3 ms fall in the steps from 0, 0.7, 1.4, 2.8 ms.
        assert_eq!(pattern(1e-3, 7e-4, 5), [true, true, true, false, true]);
        assert_eq!(pattern(0.0, 1e-3, 3), [true; 3]);
        // Coarser than ts: every step samples once.
        assert_eq!(pattern(1e-3, 3e-3, 3), [true; 3]);
    }

    /// Serialised exactly as the two fields the PID stored before: postcard (the FMU state
    /// format) writes a nested struct as its fields in order.
    #[test]
    fn serialised_like_two_fields() {
        let clock = SampleClock { t0: 0.5, next_k: 7 };
        let nested = postcard::to_allocvec(&(clock, 1.5f64)).unwrap();
        let flat = postcard::to_allocvec(&(0.5f64, 7u64, 1.5f64)).unwrap();
        assert_eq!(nested, flat);
    }
}
