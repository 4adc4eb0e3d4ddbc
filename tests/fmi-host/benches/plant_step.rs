//! One 1 ms communication step of the excavator plant (seed 000) and of the servo plant
//! (seed 002), called directly in Rust, with the plants' fixed RK4 sub-steps and with their
//! adaptive ones (`adaptive = true`, default `rel_tol`; docs/numerics.md), side by side.
//!
//! Each plant is driven by a smooth periodic command (excavator: every valve at ±0.3 sin 2t
//! through the 20 ms valve lag; servo: 3 V at 5 Hz) and rewound to its start every period of
//! 1000 steps (not timed), so that both modes do the same work on the same trajectory. A plain
//! timing loop runs 9 interleaved repetitions of 5000 steps of each mode and prints the
//! medians and their ratio as lines for scripts:
//!
//! ```text
//! plant step: excavator000 fixed 33.1 us, adaptive 5.2 us, fixed/adaptive = 6.37
//! ```
//!
//! The targets of issue 25 are 5 (excavator) and 20 (servo); the bench reports, it does not
//! assert. Run without `--bench` (as `cargo test --benches` does) it runs a few steps of each
//! only.

use fmi_host::DirectRun;
use fmu_core::{Model, Values};
use fmu_plant::{excavator000, servo002};
use std::hint::black_box;
use std::time::{Duration, Instant};

const H: f64 = 1e-3;
const PERIOD: usize = 1000;
const REPETITIONS: usize = 9;
const STEPS: usize = 5000;

/// A plant, its start and where it is in the period of its command.
struct Driven<M: Model> {
    run: DirectRun<M>,
    start: (M, Values<M::Var>),
    command: fn(&mut Values<M::Var>, f64),
    phase: usize,
}

impl<M: Model> Driven<M> {
    fn new(set: impl FnOnce(&mut Values<M::Var>), command: fn(&mut Values<M::Var>, f64)) -> Self {
        let run = DirectRun::<M>::new(set).expect("instantiate and initialise");
        let start = (run.model.clone(), run.values.clone());
        Driven {
            run,
            start,
            command,
            phase: 0,
        }
    }

    /// `n` steps; the time spent in them, not in the rewinds.
    fn timed(&mut self, n: usize) -> Duration {
        let mut total = Duration::ZERO;
        for _ in 0..n {
            (self.command)(&mut self.run.values, self.phase as f64 * H);
            let start = Instant::now();
            black_box(self.run.step(H)).expect("step");
            total += start.elapsed();
            self.phase += 1;
            if self.phase == PERIOD {
                self.run.model.clone_from(&self.start.0);
                self.run.values.clone_from(&self.start.1);
                self.run.t = 0.0;
                self.phase = 0;
            }
        }
        total
    }
}

fn excavator(adaptive: bool) -> Driven<excavator000::Excavator000> {
    use excavator000::V;
    Driven::new(
        |v| {
            v.set_boolean(V::adaptive, adaptive);
            v.set_real(V::tau_valve, 0.02);
        },
        |v, t| {
            let a = 0.3 * (2.0 * t).sin();
            for (i, u) in excavator000::U_IN.into_iter().enumerate() {
                v.set_real(u, if i % 2 == 0 { a } else { -a });
            }
        },
    )
}

fn servo(adaptive: bool) -> Driven<servo002::Servo002> {
    use servo002::V;
    Driven::new(
        |v| v.set_boolean(V::adaptive, adaptive),
        |v, t| v.set_real(V::u, 3.0 * (2.0 * std::f64::consts::PI * 5.0 * t).sin()),
    )
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn compare<M: Model>(name: &str, mut fixed: Driven<M>, mut adaptive: Driven<M>, steps: usize) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let repetitions = if steps == STEPS { REPETITIONS } else { 1 };
    for _ in 0..repetitions {
        a.push(fixed.timed(steps).as_secs_f64() / steps as f64);
        b.push(adaptive.timed(steps).as_secs_f64() / steps as f64);
    }
    let (a, b) = (median(a), median(b));
    println!(
        "plant step: {name} fixed {:.1} us, adaptive {:.1} us, fixed/adaptive = {:.2}",
        a * 1e6,
        b * 1e6,
        a / b
    );
}

fn main() {
    let steps = if std::env::args().any(|a| a == "--bench") {
        STEPS
    } else {
        10
    };
    compare("excavator000", excavator(false), excavator(true), steps);
    compare("servo002", servo(false), servo(true), steps);
}
