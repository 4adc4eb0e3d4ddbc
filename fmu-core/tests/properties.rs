//! Property tests of the export layer (proptest), through the C ABI of the toy model
//! (`tests/toy`): whatever a host sends, every call returns a defined status, never panics,
//! never crashes, and agrees with a model of the FMI 2.0 co-simulation state machine.
//!
//! - random bytes (and damaged valid states) into `fmi2DeSerializeFMUstate`;
//! - random resource locations into `fmu_core::resource::resource_path` and `fmi2Instantiate`;
//! - random sequences of set / get / doStep / state / lifecycle calls with random values
//!   (NaN, infinities, subnormals, extremes, the toy's failure triggers), checked call by call
//!   against an oracle: the standard's table of allowed calls, the declared ranges, the toy's
//!   triggers, and shadow copies of the values, time and machine state.
//!
//! The logger is the one of `tests/layer.rs`: a non-variadic `extern "C" fn` transmuted to the
//! variadic `fmi2CallbackLogger`; sound because the layer never passes variadic arguments and
//! the fixed ones are passed alike on x86-64 and AArch64 (see that file).
//!
//! `PROPTEST_CASES` sets the number of cases per property (default below); each property
//! prints how many it ran (`cargo test -- --nocapture`).

#![cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
#![deny(clippy::undocumented_unsafe_blocks)]

#[allow(dead_code)]
mod toy;

use toy::{FixedLogger, VariadicLogger};

use fmu_core::describe;
use fmu_core::ffi::*;
use fmu_core::resource::resource_path;
use proptest::prelude::*;
use proptest::test_runner::{TestCaseError, TestRunner};
use std::cell::Cell;
use std::ffi::{c_void, CStr, CString};
use std::ptr;
use std::sync::{Mutex, PoisonError};
use toy::{Toy, DISCARD_U, ERROR_U, NAN_U, PANIC_U, V};

fmu_core::export_fmu!(Toy);

const DEFAULT_CASES: u32 = 512;

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    ProptestConfig {
        cases,
        // Failures are reported with the shrunk input in the panic message; no regression
        // files are written next to the sources.
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Runs one property with `config()`; panics with the shrunk counterexample on failure, and
/// returns the number of cases tried.
fn run<S: Strategy>(
    name: &str,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) -> usize {
    quiet_toy_panics();
    let tried = Cell::new(0usize);
    // A fixed seed: the suite is the same on every run, so its coverage assertions (every
    // state visited) cannot flicker; PROPTEST_SEED=n explores other sequences.
    let seed: u64 = std::env::var("PROPTEST_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let rng = proptest::test_runner::TestRng::from_seed(
        proptest::test_runner::RngAlgorithm::ChaCha,
        &bytes,
    );
    let mut runner = TestRunner::new_with_rng(config(), rng);
    if let Err(e) = runner.run(&strategy, |v| {
        tried.set(tried.get() + 1);
        test(v)
    }) {
        panic!("{name}: {e}");
    }
    tried.get()
}

/// The toy's deliberate panics (u = 666) are caught by the layer and expected here: keep them
/// out of the test output; every other panic still reaches the default hook.
fn quiet_toy_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let text = info
                .payload()
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| info.payload().downcast_ref::<&str>().copied())
                .unwrap_or("");
            if !text.starts_with("toy: deliberate panic") {
                default(info);
            }
        }));
    });
}

// ---------------------------------------------------------------------------------------------
// The host: logger and a thin instance wrapper

#[derive(Default)]
struct Sink(Mutex<Vec<(fmi2Status, String)>>);

impl Sink {
    fn take(&self) -> Vec<(fmi2Status, String)> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    message: fmi2String,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() || message.is_null() {
            return;
        }
        // SAFETY: the layer passes a NUL-terminated message that outlives the call.
        let text = unsafe { CStr::from_ptr(message) }.to_string_lossy();
        // SAFETY: `env` is the boxed `Sink` of a `Host`, which outlives its instance.
        let sink = unsafe { &*(env as *const Sink) };
        sink.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push((status, text.replace("%%", "%")));
    });
}

fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see the module documentation (the layer never passes variadic arguments).
        logger: Some(unsafe {
            std::mem::transmute::<FixedLogger, VariadicLogger>(record as FixedLogger)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const Sink as *mut c_void,
    }
}

/// One toy instance and its log; freed on drop.
struct Host {
    c: fmi2Component,
    sink: Box<Sink>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// Whether this instance already logged its one warning for clamping `u`.
    u_clamp_logged: std::cell::Cell<bool>,
}

impl Host {
    fn with_resources(resources: Option<&CStr>) -> Host {
        let sink = Box::<Sink>::default();
        let cb = Box::new(callbacks(&sink));
        let guid = CString::new(describe::model_guid::<Toy>()).unwrap();
        // SAFETY: valid C strings (or NULL), a valid callback struct that outlives the
        // instance (boxed in the `Host`).
        let c = unsafe {
            fmi2Instantiate(
                c"prop".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                resources.map_or(ptr::null(), CStr::as_ptr),
                &*cb,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate: {:?}", sink.take());
        Host {
            c,
            sink,
            _callbacks: cb,
            u_clamp_logged: std::cell::Cell::new(false),
        }
    }
    fn new() -> Host {
        Host::with_resources(None)
    }
    fn init(&self) {
        // All calls of this impl: `self.c` is a live toy instance; every pointer points to as
        // many valid elements as announced.
        // SAFETY: as just said.
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK);
        }
    }
    fn real(&self, v: V) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let r = v as fmi2ValueReference;
        // SAFETY: see `init`.
        (unsafe { fmi2GetReal(self.c, &r, 1, &mut x) }, x)
    }
    fn set_real(&self, v: V, x: f64) -> fmi2Status {
        let r = v as fmi2ValueReference;
        // SAFETY: see `init`.
        unsafe { fmi2SetReal(self.c, &r, 1, &x) }
    }
    fn set_integer(&self, v: V, x: i32) -> fmi2Status {
        let r = v as fmi2ValueReference;
        // SAFETY: see `init`.
        unsafe { fmi2SetInteger(self.c, &r, 1, &x) }
    }
    fn integer(&self, v: V) -> (fmi2Status, i32) {
        let mut x = -1;
        let r = v as fmi2ValueReference;
        // SAFETY: see `init`.
        (unsafe { fmi2GetInteger(self.c, &r, 1, &mut x) }, x)
    }
    fn set_boolean(&self, v: V, x: bool) -> fmi2Status {
        let r = v as fmi2ValueReference;
        let x = fmi2Boolean::from(x);
        // SAFETY: see `init`.
        unsafe { fmi2SetBoolean(self.c, &r, 1, &x) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: see `init`.
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
    fn last_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: see `init`.
        (
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            t,
        )
    }
    fn get_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: see `init`; `s` is NULL or a state of this instance.
        unsafe { fmi2GetFMUstate(self.c, s) }
    }
    fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: see `init`; the layer checks `s` against its registry.
        unsafe { fmi2SetFMUstate(self.c, s) }
    }
    fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: see `init`.
        unsafe { fmi2FreeFMUstate(self.c, s) }
    }
    fn serialize(&self, s: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let mut n = 0usize;
        // SAFETY: see `init`.
        let st = unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) };
        if st != fmi2OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        // SAFETY: see `init`; `buf` holds `n` writable bytes.
        let st = unsafe { fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr().cast(), n) };
        (st, buf)
    }
    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let p = if bytes.is_empty() {
            ptr::null()
        } else {
            bytes.as_ptr().cast()
        };
        // SAFETY: see `init`; `p` is NULL with size 0 or points to `bytes.len()` bytes.
        let st = unsafe { fmi2DeSerializeFMUstate(self.c, p, bytes.len(), &mut s) };
        (st, s)
    }
    /// Messages since the last call.
    fn log(&self) -> Vec<(fmi2Status, String)> {
        self.sink.take()
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        // SAFETY: `self.c` is live and freed once; it frees the states it still holds.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

const STATUSES: [fmi2Status; 5] = [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal];

// ---------------------------------------------------------------------------------------------
// Values: ordinary, special and extreme doubles

fn special_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(-f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(5e-324),
        Just(-5e-324),
        Just(f64::MIN_POSITIVE / 3.0),
        Just(f64::MIN_POSITIVE),
        Just(f64::MAX),
        Just(f64::MIN),
        Just(1e308),
        Just(-1e308),
        Just(1000.0),
        Just(1000.0000000000001),
        Just(-1000.0),
        Just(10.0),
        Just(-10.0),
        Just(DISCARD_U),
        Just(ERROR_U),
        Just(NAN_U),
        Just(PANIC_U),
    ]
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => special_f64(),
        3 => -20.0..20.0f64,
        1 => -2000.0..2000.0f64,
        1 => any::<f64>(),
        1 => any::<u64>().prop_map(f64::from_bits),
    ]
}

fn any_step() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => Just(0.01),
        2 => 1e-6..0.1f64,
        1 => special_f64(),
    ]
}

// ---------------------------------------------------------------------------------------------
// 1. Random bytes into fmi2DeSerializeFMUstate

fn valid_state_bytes(h: &Host) -> Vec<u8> {
    let mut s: fmi2FMUstate = ptr::null_mut();
    assert_eq!(h.get_state(&mut s), fmi2OK);
    let (st, bytes) = h.serialize(s);
    assert_eq!(st, fmi2OK);
    assert_eq!(h.free_state(&mut s), fmi2OK);
    bytes
}

#[derive(Debug, Clone)]
enum Damage {
    /// Entirely random bytes.
    Random(Vec<u8>),
    /// The valid header (magic, versions, GUID hash, length) and random payload and trailer.
    Header(Vec<u8>),
    /// The valid bytes with some bytes xor-ed.
    Flip(Vec<(usize, u8)>),
    /// The valid bytes cut to a length.
    Truncate(usize),
    /// The valid bytes with bytes appended.
    Extend(Vec<u8>),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        prop::collection::vec(any::<u8>(), 0..600).prop_map(Damage::Random),
        prop::collection::vec(any::<u8>(), 0..300).prop_map(Damage::Header),
        prop::collection::vec((any::<usize>(), 1..=255u8), 1..6).prop_map(Damage::Flip),
        any::<usize>().prop_map(Damage::Truncate),
        prop::collection::vec(any::<u8>(), 1..16).prop_map(Damage::Extend),
    ]
}

#[test]
fn random_bytes_into_deserialize_are_an_error() {
    let cases = run("deserialize", damage(), |d| {
        let h = Host::new();
        h.init();
        prop_assert_eq!(h.set_real(V::u, 1.5), fmi2OK);
        prop_assert_eq!(h.step(0.0, 0.01), fmi2OK);
        let good = valid_state_bytes(&h);
        let bytes = match d {
            Damage::Random(b) => b,
            Damage::Header(tail) => [&good[..28], tail.as_slice()].concat(),
            Damage::Flip(flips) => {
                let mut b = good.clone();
                for (i, x) in flips {
                    let n = b.len();
                    b[i % n] ^= x;
                }
                b
            }
            Damage::Truncate(n) => good[..n % good.len()].to_vec(),
            Damage::Extend(more) => [good.as_slice(), &more].concat(),
        };
        let before = (h.real(V::y), h.last_time(), h.integer(V::steps));
        h.log();
        let (st, s) = h.deserialize(&bytes);
        let log = h.log();
        if bytes == good {
            prop_assert_eq!(st, fmi2OK);
        } else {
            prop_assert_eq!(st, fmi2Error, "damaged bytes accepted");
            prop_assert!(s.is_null());
            prop_assert!(
                log.iter()
                    .any(|(s, m)| *s == fmi2Error && m.starts_with("fmi2DeSerializeFMUstate: ")),
                "{:?}",
                log
            );
        }
        // Nothing changed, and the instance still steps.
        let after = (h.real(V::y), h.last_time(), h.integer(V::steps));
        prop_assert_eq!(format!("{before:?}"), format!("{after:?}"));
        prop_assert_eq!(h.step(0.01, 0.01), fmi2OK);
        Ok(())
    });
    println!("fmi2DeSerializeFMUstate: {cases} random or damaged byte strings, none accepted");
}

// ---------------------------------------------------------------------------------------------
// 2. Random resource locations

fn uri() -> impl Strategy<Value = String> {
    let piece = prop_oneof![
        Just("file:".to_owned()),
        Just("file://".to_owned()),
        Just("file:///".to_owned()),
        Just("FILE://LOCALHOST/".to_owned()),
        Just("http://".to_owned()),
        Just("/".to_owned()),
        Just("//".to_owned()),
        Just("%".to_owned()),
        Just("%2".to_owned()),
        Just("%20".to_owned()),
        Just("%00".to_owned()),
        Just("%ZZ".to_owned()),
        Just("%C3%A9".to_owned()),
        Just("%FF".to_owned()),
        Just(" ".to_owned()),
        Just("localhost".to_owned()),
        Just("..".to_owned()),
        "[a-z]{1,8}",
        "\\PC{0,6}",
        any::<char>().prop_map(String::from),
    ];
    prop::collection::vec(piece, 0..8).prop_map(|p| p.concat())
}

/// Percent-encodes every byte but unreserved ones and '/'.
fn percent_encode(bytes: &[u8]) -> String {
    bytes
        .iter()
        .map(|&b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                (b as char).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}

#[test]
fn resource_path_never_panics_and_returns_absolute_paths() {
    use std::os::unix::ffi::OsStrExt;
    let cases = run("resource_path", uri(), |s| {
        let r = std::panic::catch_unwind(|| resource_path(&s));
        prop_assert!(r.is_ok(), "resource_path panicked on {:?}", s);
        match r.unwrap() {
            Ok(p) => {
                let b = p.as_os_str().as_bytes();
                prop_assert!(p.is_absolute(), "{:?} -> {:?}", s, p);
                prop_assert!(!b.contains(&0));
                prop_assert!(b == b"/" || !b.ends_with(b"/"), "{:?} -> {:?}", s, p);
            }
            Err(e) => prop_assert!(!e.is_empty()),
        }
        prop_assert_eq!(resource_path(&s), resource_path(&s));
        Ok(())
    });
    // Any absolute byte path, percent-encoded into a file URI, decodes back to itself.
    let paths = (
        prop::collection::vec(prop::collection::vec(1..=255u8, 1..6), 1..5),
        prop_oneof![Just(""), Just("localhost")],
    );
    let round_trips = run("resource_path round trip", paths, |(parts, authority)| {
        let mut path = Vec::new();
        for p in &parts {
            path.push(b'/');
            path.extend(p.iter().map(|&b| if b == b'/' { b'_' } else { b }));
        }
        let uri = format!("file://{authority}{}", percent_encode(&path));
        let got = resource_path(&uri);
        prop_assert!(got.is_ok(), "{:?}: {:?}", uri, got);
        let got = got.unwrap();
        prop_assert_eq!(got.as_os_str().as_bytes(), path.as_slice());
        Ok(())
    });
    println!(
        "resource_path: {cases} random locations (no panic, only absolute paths), \
         {round_trips} percent-encoded round trips"
    );
}

/// fmi2Instantiate with any resource location (bytes without NUL, also invalid UTF-8): always
/// an instance (a bad location is a warning, never an error), which initialises and steps.
#[test]
fn instantiate_with_random_resource_locations() {
    let locations = prop_oneof![
        uri().prop_map(String::into_bytes),
        prop::collection::vec(1..=255u8, 0..40),
    ];
    let cases = run("fmi2Instantiate", locations, |bytes| {
        // A C string ends at the first NUL: that is all the FMU can see.
        let bytes: Vec<u8> = bytes.split(|&b| b == 0).next().unwrap_or_default().to_vec();
        let loc = CString::new(bytes.clone()).unwrap();
        let h = Host::with_resources(Some(&loc));
        let log = h.log();
        let parsed = resource_path(&String::from_utf8_lossy(&bytes));
        let warned = log.iter().any(|(s, _)| *s == fmi2Warning);
        prop_assert_eq!(warned, parsed.is_err(), "{:?}: {:?}", loc, log);
        prop_assert!(
            log.iter().all(|(s, _)| *s != fmi2Error && *s != fmi2Fatal),
            "{:?}",
            log
        );
        h.init();
        prop_assert_eq!(h.step(0.0, 0.01), fmi2OK);
        Ok(())
    });
    println!("fmi2Instantiate: {cases} random resource locations, every one an instance");
}

// ---------------------------------------------------------------------------------------------
// 3. Random call sequences against a model of the state machine

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum M {
    Instantiated,
    Init,
    Complete,
    Failed,
    Terminated,
    Error,
    Fatal,
}

impl M {
    fn can_set(self) -> bool {
        matches!(self, M::Instantiated | M::Init | M::Complete)
    }
    fn can_get(self) -> bool {
        matches!(
            self,
            M::Init | M::Complete | M::Failed | M::Terminated | M::Error
        )
    }
    fn alive(self) -> bool {
        self != M::Fatal
    }
    fn has_status(self) -> bool {
        matches!(self, M::Complete | M::Failed | M::Terminated)
    }
}

#[derive(Debug, Clone)]
enum Op {
    SetU(f64),
    SetK(f64),
    SetTau(f64),
    SetSubsteps(i32),
    SetHold(bool),
    Get,
    Step(f64),
    /// A communication point that is usually not the current time.
    StepAt(f64, f64),
    Setup(f64),
    Enter,
    Exit,
    Terminate,
    Reset,
    GetState,
    SetState(usize),
    FreeState(usize),
    RoundTrip(usize),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        4 => any_f64().prop_map(Op::SetU),
        2 => any_f64().prop_map(Op::SetK),
        1 => any_f64().prop_map(Op::SetTau),
        1 => prop_oneof![Just(0), Just(1), Just(1000), Just(1001), Just(i32::MIN),
                         Just(i32::MAX), -5..50i32].prop_map(Op::SetSubsteps),
        1 => any::<bool>().prop_map(Op::SetHold),
        3 => Just(Op::Get),
        5 => any_step().prop_map(Op::Step),
        1 => (any_f64(), any_step()).prop_map(|(t, h)| Op::StepAt(t, h)),
        1 => any_f64().prop_map(Op::Setup),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        2 => Just(Op::GetState),
        2 => (0..4usize).prop_map(Op::SetState),
        1 => (0..4usize).prop_map(Op::FreeState),
        1 => (0..4usize).prop_map(Op::RoundTrip),
    ]
}

/// What the oracle tracks: the machine state and the values it can predict.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Shadow {
    m: M,
    time: f64,
    start: f64,
    u: f64,
    k: f64,
    tau: f64,
    substeps: i32,
    steps: i32,
}

impl Shadow {
    /// Start values of the toy's declaration.
    fn fresh() -> Shadow {
        Shadow {
            m: M::Instantiated,
            time: 0.0,
            start: 0.0,
            u: 0.0,
            k: 2.0,
            tau: 0.5,
            substeps: 4,
            steps: 0,
        }
    }
}

fn in_range(x: f64, lo: f64, hi: f64) -> bool {
    x.is_finite() && x >= lo && x <= hi
}

fn expect_set(m: M, ok_value: bool) -> fmi2Status {
    if m.can_set() && ok_value {
        fmi2OK
    } else {
        fmi2Error
    }
}

/// Runs one call and checks its status (and what it returned) against the oracle; updates the
/// shadow. Returns a description of the first disagreement.
fn check(
    sh: &mut Shadow,
    states: &mut Vec<(fmi2FMUstate, Shadow)>,
    h: &Host,
    op: &Op,
) -> Result<(), String> {
    let what = format!("{op:?} in {:?}", sh.m);
    let fail = |msg: String| Err(format!("{what}: {msg}"));
    let (st, want): (fmi2Status, fmi2Status) = match *op {
        Op::SetU(x) => {
            // An input past its range is clamped with a warning; only non-finite is refused.
            let want = match expect_set(sh.m, x.is_finite()) {
                s if s == fmi2OK && !in_range(x, -1000.0, 1000.0) => fmi2Warning,
                s => s,
            };
            let st = h.set_real(V::u, x);
            if st == fmi2OK || st == fmi2Warning {
                sh.u = x.clamp(-1000.0, 1000.0);
            }
            (st, want)
        }
        Op::SetK(x) => {
            let want = expect_set(sh.m, in_range(x, -10.0, 10.0));
            let st = h.set_real(V::k, x);
            if st == fmi2OK {
                sh.k = x;
            }
            (st, want)
        }
        Op::SetTau(x) => {
            // A fixed parameter: settable only until initialisation ends.
            let settable = matches!(sh.m, M::Instantiated | M::Init);
            let want = if settable && in_range(x, 1e-3, 100.0) {
                fmi2OK
            } else {
                fmi2Error
            };
            let st = h.set_real(V::tau, x);
            if st == fmi2OK {
                sh.tau = x;
            }
            (st, want)
        }
        Op::SetSubsteps(n) => {
            let want = expect_set(sh.m, (1..=1000).contains(&n));
            let st = h.set_integer(V::substeps, n);
            if st == fmi2OK {
                sh.substeps = n;
            }
            (st, want)
        }
        Op::SetHold(b) => (h.set_boolean(V::hold, b), expect_set(sh.m, true)),
        Op::Get => {
            let (st, u) = h.real(V::u);
            let want = if sh.m.can_get() { fmi2OK } else { fmi2Error };
            if st == fmi2OK {
                let got = (
                    u,
                    h.real(V::k).1,
                    h.real(V::tau).1,
                    h.integer(V::substeps).1,
                );
                let exp = (sh.u, sh.k, sh.tau, sh.substeps);
                if format!("{got:?}") != format!("{exp:?}") {
                    return fail(format!("(u, k, tau, substeps) = {got:?}, expected {exp:?}"));
                }
                let y = h.real(V::y).1;
                if sh.m != M::Error && !y.is_finite() {
                    return fail(format!("y = {y}"));
                }
                if sh.m != M::Error && h.integer(V::steps).1 != sh.steps {
                    return fail(format!(
                        "steps {}, expected {}",
                        h.integer(V::steps).1,
                        sh.steps
                    ));
                }
            }
            let (ts, t) = h.last_time();
            let tw = if sh.m.has_status() { fmi2OK } else { fmi2Error };
            if ts != tw || (ts == fmi2OK && t.to_bits() != sh.time.to_bits()) {
                return fail(format!(
                    "fmi2GetRealStatus: {ts} {t}, expected {tw} {}",
                    sh.time
                ));
            }
            (st, want)
        }
        Op::Step(step) | Op::StepAt(_, step) => {
            let t = match *op {
                Op::StepAt(t, _) => t,
                _ => sh.time,
            };
            let at_time = t.is_finite()
                && sh.time.is_finite()
                && (t - sh.time).abs() <= 1e-9 * sh.time.abs().max(1.0);
            let valid = step.is_finite() && step > 0.0 && at_time;
            let st = h.step(t, step);
            let want = if sh.m != M::Complete || !valid {
                fmi2Error
            } else if sh.u == PANIC_U {
                sh.m = M::Fatal;
                fmi2Fatal
            } else if sh.u == DISCARD_U {
                sh.m = M::Failed;
                fmi2Discard
            } else if sh.u == ERROR_U || sh.u == NAN_U {
                sh.m = M::Error;
                fmi2Error
            } else {
                sh.time = t + step;
                sh.steps += 1;
                fmi2OK
            };
            (st, want)
        }
        Op::Setup(start) => {
            // SAFETY: `h.c` is a live toy instance.
            let st = unsafe { fmi2SetupExperiment(h.c, fmi2False, 0.0, start, fmi2False, 0.0) };
            let want = if sh.m == M::Instantiated && start.is_finite() {
                sh.start = start;
                sh.time = start;
                fmi2OK
            } else {
                fmi2Error
            };
            (st, want)
        }
        Op::Enter => {
            // SAFETY: `h.c` is a live toy instance.
            let st = unsafe { fmi2EnterInitializationMode(h.c) };
            let want = if sh.m == M::Instantiated {
                sh.m = M::Init;
                sh.time = sh.start;
                fmi2OK
            } else {
                fmi2Error
            };
            (st, want)
        }
        Op::Exit => {
            // SAFETY: `h.c` is a live toy instance.
            let st = unsafe { fmi2ExitInitializationMode(h.c) };
            let want = if sh.m == M::Init {
                sh.m = M::Complete;
                sh.steps = 0;
                fmi2OK
            } else {
                fmi2Error
            };
            (st, want)
        }
        Op::Terminate => {
            // SAFETY: `h.c` is a live toy instance.
            let st = unsafe { fmi2Terminate(h.c) };
            let want = if matches!(sh.m, M::Complete | M::Failed) {
                sh.m = M::Terminated;
                fmi2OK
            } else {
                fmi2Error
            };
            (st, want)
        }
        Op::Reset => {
            // SAFETY: `h.c` is a live toy instance.
            let st = unsafe { fmi2Reset(h.c) };
            let want = if sh.m.alive() {
                *sh = Shadow::fresh();
                fmi2OK
            } else {
                fmi2Error
            };
            (st, want)
        }
        Op::GetState => {
            let mut s: fmi2FMUstate = ptr::null_mut();
            let st = h.get_state(&mut s);
            let want = if sh.m.alive() { fmi2OK } else { fmi2Error };
            if st == fmi2OK {
                states.push((s, *sh));
            }
            (st, want)
        }
        Op::SetState(i) | Op::FreeState(i) | Op::RoundTrip(i) => {
            let Some(&(s, saved)) = states.get(i) else {
                return Ok(());
            };
            let want = if sh.m.alive() { fmi2OK } else { fmi2Error };
            let st = match *op {
                Op::SetState(_) => {
                    let st = h.set_state(s);
                    if st == fmi2OK {
                        *sh = saved;
                    }
                    st
                }
                Op::FreeState(_) => {
                    let mut s = s;
                    let st = h.free_state(&mut s);
                    if st == fmi2OK {
                        if !s.is_null() {
                            return fail("the state pointer was not cleared".into());
                        }
                        states.remove(i);
                    }
                    st
                }
                _ => {
                    let (st, bytes) = h.serialize(s);
                    if st == fmi2OK {
                        let (st2, copy) = h.deserialize(&bytes);
                        // A state whose time overflowed to infinity is refused on reading.
                        let want2 = if saved.time.is_finite() {
                            fmi2OK
                        } else {
                            fmi2Error
                        };
                        if st2 != want2 {
                            return fail(format!("deserializing its own bytes: {st2}"));
                        }
                        if st2 == fmi2OK {
                            states.push((copy, saved));
                        }
                        h.log();
                    }
                    st
                }
            };
            (st, want)
        }
    };
    let log = h.log();
    if !STATUSES.contains(&st) {
        return fail(format!("undefined status {st}"));
    }
    // A clamped input warns in its log once per instance; later clamps only return the status.
    let clamp = matches!(op, Op::SetU(_)) && st == fmi2Warning;
    if clamp
        && log
            .iter()
            .any(|(s, m)| *s == fmi2Warning && m.contains("clamped"))
    {
        if h.u_clamp_logged.replace(true) {
            return fail("the clamp of u was logged twice".to_owned());
        }
    } else if clamp && !h.u_clamp_logged.get() {
        return fail(format!("the first clamp of u was not logged: {log:?}"));
    } else if st != fmi2OK && !clamp && !log.iter().any(|(s, _)| *s == st) {
        return fail(format!(
            "status {st} without a message of that status: {log:?}"
        ));
    }
    if st != want {
        return fail(format!("status {st}, expected {want}; log {log:?}"));
    }
    Ok(())
}

#[test]
fn random_call_sequences_follow_the_state_machine() {
    let calls = Cell::new(0usize);
    let by_state = Mutex::new(std::collections::BTreeMap::<String, usize>::new());
    let cases = run(
        "call sequences",
        // Most sequences start initialised, so that the later states are visited often.
        (
            prop::bool::weighted(0.7),
            prop::collection::vec(op(), 1..60),
        )
            .prop_map(|(started, mut ops)| {
                if started {
                    ops.splice(0..0, [Op::Setup(0.0), Op::Enter, Op::Exit]);
                }
                ops
            }),
        |ops| {
            let h = Host::new();
            let mut sh = Shadow::fresh();
            let mut states = Vec::new();
            for o in &ops {
                *by_state
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .entry(format!("{:?}", sh.m))
                    .or_default() += 1;
                calls.set(calls.get() + 1);
                if let Err(e) = check(&mut sh, &mut states, &h, o) {
                    return Err(TestCaseError::fail(e));
                }
            }
            // A fatal instance refuses everything but fmi2FreeInstance (in Drop).
            if sh.m == M::Fatal {
                // SAFETY: `h.c` is a live (fatal) toy instance.
                unsafe {
                    prop_assert_eq!(fmi2Reset(h.c), fmi2Error);
                    prop_assert_eq!(fmi2SetDebugLogging(h.c, 1, 0, ptr::null()), fmi2Error);
                }
            }
            Ok(())
        },
    );
    let by_state = by_state
        .into_inner()
        .unwrap_or_else(PoisonError::into_inner);
    println!(
        "call sequences: {cases} random sequences, {} calls (in state: {by_state:?}), every \
         status as the state-machine oracle predicts",
        calls.get()
    );
    // The sequences really visit every state, the fatal one included.
    for m in [
        "Instantiated",
        "Init",
        "Complete",
        "Failed",
        "Terminated",
        "Error",
        "Fatal",
    ] {
        assert!(
            by_state.get(m).copied().unwrap_or(0) > 0,
            "{m} never visited: {by_state:?}"
        );
    }
}
