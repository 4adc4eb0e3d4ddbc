//! The per-call cost of the export layer against a minimal C FMU, on one call cycle of the
//! pressure adapter: 2 × `fmi2SetReal` (p1, p2), `fmi2DoStep`, 3 × `fmi2GetReal` (p_load, pa,
//! pb), one value per call, as a master that couples signal by signal does.
//!
//! - `layer`: `target/release/examples/libpressure_adapter.so`, this project's FMU;
//! - `c_floor`: `cfmu/minimal_fmu.c`, compiled by build.rs at -O2: the same arithmetic with only
//!   a NULL and a value-reference check per call (no state machine, ranges or logging).
//!
//! `cargo bench -p fmi-host --bench call_cycle` runs criterion on both, then a plain timing loop
//! (15 repetitions of 200 000 cycles of each, interleaved) and prints the medians and their
//! ratio as lines for scripts:
//!
//! ```text
//! call cycle: layer 171.3 ns, C floor 45.2 ns, ratio layer/C = 3.79
//! ```
//!
//! The target is a ratio of at most 1.5; the bench reports, it does not assert.
//! `FMI_HOST_RATIO_ONLY=1` skips criterion; `FMI_HOST_LAYER_LIBRARY=path` times another build
//! of the adapter library in place of this workspace's. Without a library it prints how to build it and
//! exits 0. Run without `--bench` (as `cargo test --benches` does) it only checks that both
//! compute the same outputs.

#![deny(clippy::undocumented_unsafe_blocks)]

use criterion::Criterion;
use fmi_host::cabi::{Instance, Library};
use fmi_host::example_library;
use fmu_controller::pressure_adapter::{PressureAdapter, V};
use fmu_core::describe;
use fmu_core::ffi::*;
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

const REPETITIONS: usize = 15;
const CYCLES_PER_REPETITION: u32 = 200_000;
const H: f64 = 1e-3;

const VR_P1: fmi2ValueReference = V::p1 as fmi2ValueReference;
const VR_P2: fmi2ValueReference = V::p2 as fmi2ValueReference;
const VR_OUT: [fmi2ValueReference; 3] = [
    V::p_load as fmi2ValueReference,
    V::pa as fmi2ValueReference,
    V::pb as fmi2ValueReference,
];

/// One initialised instance of a library, loaded and instantiated by the host's one C-ABI
/// loader ([`fmi_host::cabi`]); the cycle calls its function pointers directly.
struct Fmu<'l> {
    inst: Instance<'l>,
    t: f64,
}

fn load(path: &Path) -> Result<Library, String> {
    Library::load(path, &describe::model_guid::<PressureAdapter>(), None)
}

impl<'l> Fmu<'l> {
    fn new(lib: &'l Library) -> Result<Fmu<'l>, String> {
        let mut inst = Instance::new(lib, "call_cycle_bench")?;
        inst.init()?;
        Ok(Fmu { inst, t: 0.0 })
    }

    /// One call cycle; returns the three outputs. Statuses are summed so that a failure cannot
    /// go unnoticed (and the calls cannot be optimised away).
    #[inline]
    fn cycle(&mut self, p1: f64, p2: f64) -> ([f64; 3], fmi2Status) {
        let mut out = [0.0; 3];
        let (f, c) = (&self.inst.lib.f, self.inst.c);
        // SAFETY: `c` is a live, initialised instance of the library `f` was resolved from,
        // used from one thread (`&mut self`); every value reference and value pointer points to
        // one valid element, matching `nvr = 1`.
        let status = unsafe {
            (f.set_real)(c, &VR_P1, 1, &p1)
                + (f.set_real)(c, &VR_P2, 1, &p2)
                + (f.do_step)(c, self.t, H, fmi2True)
                + (f.get_real)(c, &VR_OUT[0], 1, &mut out[0])
                + (f.get_real)(c, &VR_OUT[1], 1, &mut out[1])
                + (f.get_real)(c, &VR_OUT[2], 1, &mut out[2])
        };
        self.t += H;
        (out, status)
    }

    fn timed(&mut self, n: u32) -> Duration {
        let start = Instant::now();
        let mut bad = 0;
        for i in 0..n {
            let (out, status) = self.cycle(black_box(1e5 + f64::from(i)), black_box(2e4));
            black_box(out);
            bad |= status;
        }
        let elapsed = start.elapsed();
        assert_eq!(bad, fmi2OK, "a call failed in the timing loop");
        elapsed
    }
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn main() {
    // `FMI_HOST_LAYER_LIBRARY` names another build of the adapter, e.g. one unpacked from a
    // shipped `.fmu`, to compare builds side by side.
    let layer_path = std::env::var_os("FMI_HOST_LAYER_LIBRARY")
        .map_or_else(|| example_library("pressure_adapter"), Into::into);
    let c_path = Path::new(env!("MINIMAL_FMU"));
    for (path, how) in [
        (
            layer_path.as_path(),
            "cargo build --release -p fmu-controller --examples",
        ),
        (c_path, "a C compiler for tests/fmi-host/build.rs"),
    ] {
        if !path.exists() {
            println!("{} is missing: needs {how}", path.display());
            return;
        }
    }
    let (layer_lib, c_lib) = match (load(&layer_path), load(c_path)) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => panic!("loading failed: {:?} / {:?}", a.err(), b.err()),
    };
    let (mut layer, mut c) = match (Fmu::new(&layer_lib), Fmu::new(&c_lib)) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => panic!("instantiating failed: {:?} / {:?}", a.err(), b.err()),
    };
    // Both compute the same outputs (checked also when run as a test).
    for i in 0..100 {
        let (p1, p2) = (1e5 + 1e3 * f64::from(i), 3e4);
        let (a, sa) = layer.cycle(p1, p2);
        let (b, sb) = c.cycle(p1, p2);
        assert_eq!((sa, sb), (fmi2OK, fmi2OK));
        assert_eq!(a, b, "layer and C floor disagree at p1 = {p1}");
    }
    if !std::env::args().any(|a| a == "--bench") {
        println!("call_cycle: both libraries agree (run with --bench to time)");
        return;
    }
    if std::env::var_os("FMI_HOST_RATIO_ONLY").is_none() {
        let mut criterion = Criterion::default().configure_from_args();
        criterion.bench_function("call_cycle/layer", |b| {
            b.iter(|| layer.cycle(black_box(1e5), black_box(2e4)))
        });
        criterion.bench_function("call_cycle/c_floor", |b| {
            b.iter(|| c.cycle(black_box(1e5), black_box(2e4)))
        });
        criterion.final_summary();
    }
    let (mut ns_layer, mut ns_c, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..REPETITIONS {
        let a = layer.timed(CYCLES_PER_REPETITION).as_secs_f64();
        let b = c.timed(CYCLES_PER_REPETITION).as_secs_f64();
        let per = |s: f64| s * 1e9 / f64::from(CYCLES_PER_REPETITION);
        ns_layer.push(per(a));
        ns_c.push(per(b));
        ratios.push(a / b);
    }
    println!(
        "call cycle: layer {:.1} ns, C floor {:.1} ns, ratio layer/C = {:.2}",
        median(&mut ns_layer),
        median(&mut ns_c),
        median(&mut ratios)
    );
}
