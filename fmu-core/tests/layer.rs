//! The export layer driven through its C ABI, as a host drives an FMU.
//!
//! `export_fmu!(Toy)` below writes the 34 `#[no_mangle] extern "C" fn fmi2*` into this test
//! binary; the tests call them exactly as a C master would: raw pointers, C strings, a
//! callback struct, and a logger that records every message per instance.
//!
//! # The test logger
//!
//! `fmi2CallbackLogger` is variadic in C (`message` is a printf format). Rust cannot define a
//! variadic function on stable, so the logger is a non-variadic `extern "C" fn` with the five
//! fixed parameters, transmuted to the variadic pointer type. That is sound here because
//! - the layer (`instance.rs`, `Logger::send`) always calls the logger with exactly the five
//!   fixed arguments and no variadic ones: the message is formatted in Rust and passed as the
//!   format string with every `%` doubled, so it has no conversion that would read an argument;
//! - on the targets this file is compiled for (x86-64 System V, AArch64 AAPCS64 incl. Apple's
//!   variant), the fixed arguments of a variadic call are passed exactly like those of a
//!   non-variadic call (the same integer registers, in order); a variadic call only adds what a
//!   callee that reads no `va_list` ignores (`%al` = number of vector registers used, on x86-64).
//!   The caller cleans the stack in both conventions.
//!
//! Every recorded message is also checked to be a printf format without conversions other than
//! `%%` (`Entry::printf_safe`), which is the layer's half of the bargain, and it is stored
//! rendered as printf would print it.
//!
//! Each instance has its own `Sink` (a `Mutex<Vec<Entry>>`), reached through
//! `componentEnvironment`; there is no global state.

#![cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]

mod toy;

use toy::{FixedLogger, VariadicLogger};

use fmu_core::describe;
use fmu_core::ffi::*;
use fmu_core::instance;
use fmu_core::{Ctx, Model, Values};
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::{Mutex, PoisonError};
use toy::{Other, Toy, DISCARD_U, ERROR_U, NAN_U, OV, PANIC_U, V};

fmu_core::export_fmu!(Toy);

// ---------------------------------------------------------------------------------------------
// The host side: logger, instance wrapper, helpers
// ---------------------------------------------------------------------------------------------

/// One logger call.
#[derive(Debug, Clone)]
struct Entry {
    instance: String,
    status: fmi2Status,
    category: String,
    /// The message as printf prints it (`%%` -> `%`).
    message: String,
    /// Whether the format string has no conversion other than `%%`.
    printf_safe: bool,
}

/// The per-instance log, passed as `componentEnvironment`.
#[derive(Default)]
struct Sink(Mutex<Vec<Entry>>);

impl Sink {
    fn take(&self) -> Vec<Entry> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

/// Renders a printf format that should have no arguments; `false` when it has a conversion.
fn render_printf(format: &str) -> (String, bool) {
    let mut out = String::with_capacity(format.len());
    let mut safe = true;
    let mut chars = format.chars();
    while let Some(c) = chars.next() {
        if c == '%' {
            match chars.next() {
                Some('%') => out.push('%'),
                Some(other) => {
                    safe = false;
                    out.push('%');
                    out.push(other);
                }
                None => {
                    safe = false;
                    out.push('%');
                }
            }
        } else {
            out.push(c);
        }
    }
    (out, safe)
}

/// Records one message in the `Sink` behind `env`. Never unwinds (it is called from C).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        let text = |p: fmi2String| {
            if p.is_null() {
                "<NULL>".to_owned()
            } else {
                // SAFETY: the layer passes NUL-terminated strings that outlive the call.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let (rendered, printf_safe) = render_printf(&text(message));
        let entry = Entry {
            instance: text(instance_name),
            status,
            category: text(category),
            message: rendered,
            printf_safe,
        };
        // SAFETY: `env` is the `Sink` the test passed as componentEnvironment; it outlives the
        // instance (owned by `Fmu`, freed after the instance).
        let sink = unsafe { &*(env as *const Sink) };
        sink.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push(entry);
    });
}

fn test_logger() -> fmi2CallbackLogger {
    // SAFETY: see the module documentation: the layer never passes variadic arguments, and the
    // fixed ones are passed identically to a non-variadic callee on the supported targets.
    Some(unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(record as FixedLogger) })
}

fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: test_logger(),
        // canNotUseMemoryManagementFunctions="true": every instance in these tests runs without.
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const Sink as *mut c_void,
    }
}

fn cs(s: &str) -> CString {
    CString::new(s).unwrap()
}

fn toy_guid() -> String {
    describe::model_guid::<Toy>()
}

fn vr(v: V) -> fmi2ValueReference {
    v as fmi2ValueReference
}

/// Observable state of an instance, compared bit for bit.
#[derive(Debug, Clone, PartialEq)]
struct Obs {
    /// `fmi2LastSuccessfulTime` (bits), when the state allows asking.
    time: Option<u64>,
    y: u64,
    u: u64,
    k: u64,
    steps: i32,
    substeps: i32,
    hold: fmi2Boolean,
    tag: String,
}

/// One FMU instance with its own log.
struct Fmu {
    c: fmi2Component,
    name: String,
    // Boxed: its address is the componentEnvironment and must not move.
    sink: Box<Sink>,
}

// SAFETY: an instance is used by one thread at a time (the test moves it into a thread); the
// layer keeps no thread-local or global state.
unsafe impl Send for Fmu {}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: `c` is this wrapper's live instance; it is freed once, here.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// `fmi2Instantiate` with every argument chosen by the test.
fn instantiate_raw(
    name: Option<&str>,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    resources: Option<&str>,
    functions: Option<&fmi2CallbackFunctions>,
    logging_on: bool,
) -> fmi2Component {
    let name = name.map(cs);
    let guid = guid.map(cs);
    let resources = resources.map(cs);
    let p = |s: &Option<CString>| s.as_ref().map_or(ptr::null(), |s| s.as_ptr());
    // SAFETY: NULL or valid C strings, NULL or a valid callback struct.
    unsafe {
        fmi2Instantiate(
            p(&name),
            fmu_type,
            p(&guid),
            p(&resources),
            functions.map_or(ptr::null(), |f| f as *const _),
            fmi2False,
            if logging_on { fmi2True } else { fmi2False },
        )
    }
}

impl Fmu {
    fn new(name: &str) -> Fmu {
        Fmu::build(name, None, false).unwrap_or_else(|log| panic!("instantiate failed: {log:?}"))
    }

    /// Instantiates the toy; `Err` with the log when `fmi2Instantiate` returned NULL.
    fn build(name: &str, resources: Option<&str>, logging_on: bool) -> Result<Fmu, Vec<Entry>> {
        let sink = Box::<Sink>::default();
        let functions = callbacks(&sink);
        let c = instantiate_raw(
            Some(name),
            fmi2CoSimulation,
            Some(&toy_guid()),
            resources,
            Some(&functions),
            logging_on,
        );
        if c.is_null() {
            return Err(sink.take());
        }
        Ok(Fmu {
            c,
            name: name.to_owned(),
            sink,
        })
    }

    /// Messages since the last call, after checking that all came from this instance and are
    /// printf-safe.
    fn log(&self) -> Vec<Entry> {
        let entries = self.sink.take();
        for e in &entries {
            assert_eq!(
                e.instance, self.name,
                "message routed to the wrong instance: {e:?}"
            );
            assert!(
                e.printf_safe,
                "message is not a printf format without conversions: {e:?}"
            );
        }
        entries
    }

    /// Asserts that `status` is `expected` and that a message with that status was logged,
    /// containing every needle; returns it. It must be the only
    /// message other than fmi2OK ones since the log was last read. Clears the log.
    fn expect(&self, status: fmi2Status, expected: fmi2Status, needles: &[&str]) -> Entry {
        let log = self.log();
        assert_eq!(status, expected, "status; log: {log:#?}");
        let non_ok = log.iter().filter(|e| e.status != fmi2OK).count();
        assert_eq!(non_ok, 1, "one call, one message; log: {log:#?}");
        log.iter()
            .find(|e| e.status == expected && needles.iter().all(|n| e.message.contains(n)))
            .unwrap_or_else(|| {
                panic!("no message with status {expected} containing {needles:?} in {log:#?}")
            })
            .clone()
    }

    /// Asserts an `fmi2Error` logged as an illegal call sequence of `func`.
    fn expect_illegal(&self, status: fmi2Status, func: &str) {
        self.expect(status, fmi2Error, &[func, "illegal call sequence"]);
    }

    fn assert_quiet(&self) {
        let log = self.log();
        assert!(
            log.iter().all(|e| e.status == fmi2OK),
            "unexpected messages: {log:#?}"
        );
    }

    // --- the FMI calls ---------------------------------------------------------------------

    fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }
    fn enter_init(&self) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    fn exit_init(&self) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn terminate(&self) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2Terminate(self.c) }
    }
    fn reset(&self) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2Reset(self.c) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
    /// setup(0) + enter + exit, all OK.
    fn init(&self) {
        assert_eq!(self.setup(0.0, None), fmi2OK);
        assert_eq!(self.enter_init(), fmi2OK);
        assert_eq!(self.exit_init(), fmi2OK);
    }

    fn set_reals(&self, pairs: &[(V, f64)]) -> fmi2Status {
        let vrs: Vec<_> = pairs.iter().map(|p| vr(p.0)).collect();
        let vals: Vec<_> = pairs.iter().map(|p| p.1).collect();
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    fn set_real(&self, v: V, x: f64) -> fmi2Status {
        self.set_reals(&[(v, x)])
    }
    fn get_reals(&self, vs: &[V]) -> (fmi2Status, Vec<f64>) {
        let vrs: Vec<_> = vs.iter().map(|&v| vr(v)).collect();
        let mut out = vec![f64::NAN; vs.len()];
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (st, out)
    }
    fn real(&self, v: V) -> f64 {
        let (st, x) = self.get_reals(&[v]);
        assert_eq!(st, fmi2OK, "fmi2GetReal({v:?}): {:#?}", self.log());
        x[0]
    }
    fn set_integer(&self, v: V, x: i32) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetInteger(self.c, &vr(v), 1, &x) }
    }
    fn integer(&self, v: V) -> i32 {
        let mut x = -12345;
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetInteger(self.c, &vr(v), 1, &mut x) };
        assert_eq!(st, fmi2OK, "fmi2GetInteger({v:?}): {:#?}", self.log());
        x
    }
    fn set_boolean(&self, v: V, x: fmi2Boolean) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetBoolean(self.c, &vr(v), 1, &x) }
    }
    fn boolean(&self, v: V) -> fmi2Boolean {
        let mut x = -1;
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetBoolean(self.c, &vr(v), 1, &mut x) };
        assert_eq!(st, fmi2OK, "fmi2GetBoolean({v:?}): {:#?}", self.log());
        x
    }
    fn set_string(&self, v: V, s: &str) -> fmi2Status {
        let s = cs(s);
        let p = s.as_ptr();
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetString(self.c, &vr(v), 1, &p) }
    }
    fn strings(&self, vs: &[V]) -> Vec<String> {
        let vrs: Vec<_> = vs.iter().map(|&v| vr(v)).collect();
        let mut out = vec![ptr::null::<c_char>(); vs.len()];
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetString(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(st, fmi2OK, "fmi2GetString({vs:?}): {:#?}", self.log());
        // SAFETY: valid until the next fmi2GetString on this instance; copied right away.
        out.iter()
            .map(|&p| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned())
            .collect()
    }
    fn string(&self, v: V) -> String {
        self.strings(&[v]).remove(0)
    }
    fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) };
        (st, t)
    }
    fn set_debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let owned: Vec<CString> = categories.iter().map(|c| cs(c)).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let p = if ptrs.is_empty() {
            ptr::null()
        } else {
            ptrs.as_ptr()
        };
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetDebugLogging(self.c, on as fmi2Boolean, ptrs.len(), p) }
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2GetFMUstate(self.c, &mut s) };
        assert_eq!(st, fmi2OK, "fmi2GetFMUstate: {:#?}", self.log());
        assert!(!s.is_null());
        s
    }
    fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SetFMUstate(self.c, s) }
    }
    fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2FreeFMUstate(self.c, s) }
    }
    fn state_size(&self, s: fmi2FMUstate) -> (fmi2Status, usize) {
        let mut n = usize::MAX;
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) };
        (st, n)
    }
    fn serialize_into(&self, s: fmi2FMUstate, buf: &mut [u8]) -> fmi2Status {
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        unsafe { fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr().cast(), buf.len()) }
    }
    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let (st, n) = self.state_size(s);
        assert_eq!(st, fmi2OK, "{:#?}", self.log());
        let mut buf = vec![0u8; n];
        assert_eq!(
            self.serialize_into(s, &mut buf),
            fmi2OK,
            "{:#?}",
            self.log()
        );
        buf
    }
    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let p = if bytes.is_empty() {
            ptr::null()
        } else {
            bytes.as_ptr().cast()
        };
        // SAFETY: `self.c` is a live instance (freed only on drop); every pointer points to a local
        // of the announced length.
        let st = unsafe { fmi2DeSerializeFMUstate(self.c, p, bytes.len(), &mut s) };
        (st, s)
    }

    /// What a master can see, for "nothing changed" checks (in states that allow fmi2Get*).
    fn obs(&self) -> Obs {
        let (st, t) = self.last_successful_time();
        if st != fmi2OK {
            // Not allowed in this state: drop the refusal's message, it is not part of the
            // observation (and later checks must not see it).
            let mut log = self.sink.0.lock().unwrap_or_else(PoisonError::into_inner);
            let refusal = log.pop().expect("a refused call logs");
            assert!(
                refusal
                    .message
                    .contains("fmi2GetRealStatus: illegal call sequence"),
                "{refusal:?}"
            );
        }
        let ints = [self.integer(V::steps), self.integer(V::substeps)];
        Obs {
            time: (st == fmi2OK).then(|| t.to_bits()),
            y: self.real(V::y).to_bits(),
            u: self.real(V::u).to_bits(),
            k: self.real(V::k).to_bits(),
            steps: ints[0],
            substeps: ints[1],
            hold: self.boolean(V::hold),
            tag: self.string(V::tag),
        }
    }
}

// --- a scripted run, reproducible bit for bit ------------------------------------------------

/// The communication step size of step `i` (variable on purpose).
fn script_h(i: usize) -> f64 {
    [0.01, 0.02, 0.005, 0.0125][i % 4]
}

/// Input changes before step `i`: a wandering input, a gain change, sub-step changes and a
/// hold window; none of the toy's special input values ever occur.
fn script_inputs(i: usize) -> (f64, Option<f64>, Option<i32>, bool) {
    let u = 5.0 * (0.37 * i as f64).sin() + 0.001;
    let k = (i % 9 == 4).then_some(1.0 + 0.1 * (i % 5) as f64);
    let substeps = (i % 7 == 3).then(|| 1 + (i % 5) as i32);
    let hold = i % 13 >= 9;
    (u, k, substeps, hold)
}

/// Steps `n` scripted steps from step index `from` at time `t`; returns the observations after
/// each step and the end time.
fn drive(f: &Fmu, mut t: f64, from: usize, n: usize) -> (Vec<Obs>, f64) {
    let mut out = Vec::with_capacity(n);
    for i in from..from + n {
        let (u, k, substeps, hold) = script_inputs(i);
        assert_eq!(f.set_real(V::u, u), fmi2OK);
        if let Some(k) = k {
            assert_eq!(f.set_real(V::k, k), fmi2OK);
        }
        if let Some(n) = substeps {
            assert_eq!(f.set_integer(V::substeps, n), fmi2OK);
        }
        assert_eq!(f.set_boolean(V::hold, hold as fmi2Boolean), fmi2OK);
        let h = script_h(i);
        assert_eq!(f.step(t, h), fmi2OK, "step {i} at {t}: {:#?}", f.log());
        t += h;
        out.push(f.obs());
    }
    (out, t)
}

/// A fresh, initialised instance with non-default fixed parameters.
fn started(name: &str) -> Fmu {
    let f = Fmu::new(name);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.set_reals(&[(V::tau, 0.2), (V::y0, 0.75)]), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    f
}

/// A scratch directory under Cargo's per-target temporary directory.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Percent-encodes everything but unreserved characters and '/'.
fn percent_encode(path: &str) -> String {
    path.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                (b as char).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}

/// `y` after `t` seconds at constant `u`, `k`, from `y0` (exact solution of the lag).
fn lag(y0: f64, k: f64, u: f64, tau: f64, t: f64) -> f64 {
    k * u + (y0 - k * u) * (-t / tau).exp()
}

// ---------------------------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------------------------

#[test]
fn full_lifecycle_then_reset_and_run_again() {
    let f = Fmu::new("life");
    assert_eq!(f.setup(0.0, Some(1.0)), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.set_reals(&[(V::u, 1.5), (V::tau, 0.25), (V::y0, 0.5)]),
        fmi2OK
    );
    // A read in initialisation mode sees the initialised outputs.
    assert_eq!(f.real(V::y), 0.5);
    assert_eq!(f.exit_init(), fmi2OK);
    let mut t = 0.0;
    for _ in 0..50 {
        assert_eq!(f.step(t, 0.01), fmi2OK);
        t += 0.01;
    }
    let y = f.real(V::y);
    assert!((y - lag(0.5, 2.0, 1.5, 0.25, t)).abs() < 1e-12, "y = {y}");
    assert_eq!(f.integer(V::steps), 50);
    assert_eq!(f.string(V::tag), "toy:50");
    assert_eq!(f.last_successful_time(), (fmi2OK, t));
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.real(V::y), y, "outputs stay readable after terminate");
    f.assert_quiet();

    // Reset: back to the instantiated state with the start values.
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.setup(1.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.get_reals(&[V::u, V::k, V::tau, V::y0, V::y]),
        (fmi2OK, vec![0.0, 2.0, 0.5, 0.0, 0.0])
    );
    assert_eq!(f.integer(V::steps), 0);
    assert_eq!(f.set_reals(&[(V::u, -1.0), (V::k, 3.0)]), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    let mut t = 1.0;
    for _ in 0..20 {
        assert_eq!(f.step(t, 0.05), fmi2OK);
        t += 0.05;
    }
    let y = f.real(V::y);
    assert!(
        (y - lag(0.0, 3.0, -1.0, 0.5, t - 1.0)).abs() < 1e-12,
        "y = {y}"
    );
    assert_eq!(f.integer(V::steps), 20);
    assert_eq!(f.last_successful_time(), (fmi2OK, t));
    assert_eq!(f.terminate(), fmi2OK);
    f.assert_quiet();
}

/// Instance name, fmuType, GUID, and what the refusal message must say.
type Case<'a> = (Option<&'a str>, fmi2Type, Option<&'a str>, &'a [&'a str]);

#[test]
fn instantiate_rejects_bad_arguments() {
    let guid = toy_guid();
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let null = |c: fmi2Component| assert!(c.is_null());

    // The control: the same arguments, correct, give an instance.
    let ok = instantiate_raw(
        Some("ok"),
        fmi2CoSimulation,
        Some(&guid),
        None,
        Some(&cb),
        false,
    );
    assert!(!ok.is_null());
    // SAFETY: a live instance, freed once.
    unsafe { fmi2FreeInstance(ok) };
    assert!(sink.take().is_empty());

    let cases: [Case<'_>; 6] = [
        (
            Some("me"),
            fmi2ModelExchange,
            Some(&guid),
            &["fmuType 0", "co-simulation"],
        ),
        (
            Some("badguid"),
            fmi2CoSimulation,
            Some("{00000000-0000-0000-0000-000000000000}"),
            &["GUID", "does not match"],
        ),
        (Some("noguid"), fmi2CoSimulation, None, &["GUID is NULL"]),
        (Some("typo"), 7, Some(&guid), &["fmuType 7"]),
        (Some(""), fmi2CoSimulation, Some(&guid), &["instance name"]),
        (None, fmi2CoSimulation, Some(&guid), &["instance name"]),
    ];
    for (name, fmu_type, g, needles) in cases {
        null(instantiate_raw(name, fmu_type, g, None, Some(&cb), false));
        let log = sink.take();
        assert!(
            log.iter().any(|e| e.status == fmi2Error
                && e.message.contains("fmi2Instantiate")
                && needles.iter().all(|n| e.message.contains(n))),
            "{name:?} {fmu_type} {g:?}: {log:#?}"
        );
        assert_eq!(log[0].instance, name.unwrap_or(""));
    }

    // NULL callback struct, or no logger: NULL (and nobody to tell).
    null(instantiate_raw(
        Some("nofunctions"),
        fmi2CoSimulation,
        Some(&guid),
        None,
        None,
        false,
    ));
    let no_logger = fmi2CallbackFunctions { logger: None, ..cb };
    null(instantiate_raw(
        Some("nologger"),
        fmi2CoSimulation,
        Some(&guid),
        None,
        Some(&no_logger),
        false,
    ));
    assert!(sink.take().is_empty());

    // The model's own instantiate failing, or panicking, gives NULL and says why.
    for (file, needles) in [
        ("fail", &["the resources ask instantiate to fail"][..]),
        ("panic", &["panic", "deliberate panic in instantiate"][..]),
    ] {
        let dir = scratch(&format!("instantiate-{file}"));
        std::fs::write(dir.join(file), "").unwrap();
        let uri = format!("file://{}", percent_encode(dir.to_str().unwrap()));
        null(instantiate_raw(
            Some(file),
            fmi2CoSimulation,
            Some(&guid),
            Some(&uri),
            Some(&cb),
            false,
        ));
        let log = sink.take();
        assert!(
            log.iter().any(|e| e.status >= fmi2Error
                && e.message.contains("fmi2Instantiate")
                && needles.iter().all(|n| e.message.contains(n))),
            "{file}: {log:#?}"
        );
    }
}

#[test]
fn resource_locations_in_every_spelling() {
    // A folder with a space and a '%' in its path, to need percent-encoding.
    let base = scratch("layer res 100%");
    let dir = base.join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("toy.txt"), "resources ok").unwrap();
    let path = dir.to_str().unwrap();
    assert!(path.starts_with('/'));
    let enc = percent_encode(path);
    let only_percent = path.replace('%', "%25"); // a raw space, an escaped '%'
    let good = [
        format!("file://{enc}"),
        format!("file://{enc}/"),
        format!("file:{enc}"),
        format!("file:{enc}/"),
        format!("file://localhost{enc}"),
        format!("FILE://LOCALHOST{enc}//"),
        format!("file://{only_percent}"),
    ];
    for (i, uri) in good.iter().enumerate() {
        let f = Fmu::build(&format!("res{i}"), Some(uri), false)
            .unwrap_or_else(|log| panic!("{uri}: {log:#?}"));
        f.assert_quiet();
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.string(V::resource_text), "resources ok", "{uri}");
        assert_eq!(f.boolean(V::resources_found), fmi2True, "{uri}");
        assert_eq!(f.exit_init(), fmi2OK);
        assert_eq!(f.step(0.0, 0.1), fmi2OK);
        f.assert_quiet();
    }

    // Unusable locations: a warning, and the instance works without resources.
    for (i, uri) in [
        "http://example.invalid/resources",
        "file://otherhost/tmp/resources",
        "relative/resources",
        "file:///bad%zzescape",
        "",
    ]
    .iter()
    .enumerate()
    {
        let f = Fmu::build(&format!("badres{i}"), Some(uri), false)
            .unwrap_or_else(|log| panic!("{uri}: {log:#?}"));
        f.expect(
            fmi2Warning,
            fmi2Warning,
            &["fmi2Instantiate", "continuing without resources"],
        );
        f.init();
        assert_eq!(f.boolean(V::resources_found), fmi2False);
        assert_eq!(f.string(V::resource_text), "");
        assert_eq!(f.step(0.0, 0.1), fmi2OK);
        f.assert_quiet();
    }

    // A well-formed location of a folder that does not exist, and none at all: no warning, no
    // resources.
    let missing = format!(
        "file://{}",
        percent_encode(base.join("nope").to_str().unwrap())
    );
    for (i, uri) in [Some(missing.as_str()), None].into_iter().enumerate() {
        let f = Fmu::build(&format!("nores{i}"), uri, false).unwrap();
        f.init();
        assert_eq!(f.boolean(V::resources_found), fmi2False);
        f.assert_quiet();
    }
}

#[test]
fn illegal_call_sequences_are_refused_and_change_nothing() {
    // The same scripted run with and without the refused calls must agree bit for bit.
    let clean = started("clean");
    let (reference, _) = drive(&clean, 0.0, 0, 12);

    let f = Fmu::new("illegal");
    // Instantiated.
    f.expect_illegal(f.step(0.0, 0.1), "fmi2DoStep");
    f.expect_illegal(f.exit_init(), "fmi2ExitInitializationMode");
    f.expect_illegal(f.terminate(), "fmi2Terminate");
    f.expect_illegal(f.get_reals(&[V::y]).0, "fmi2GetReal");
    let mut st = fmi2OK;
    f.expect_illegal(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st) },
        "fmi2GetStatus",
    );
    f.expect_illegal(f.last_successful_time().0, "fmi2GetRealStatus");
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    f.expect_illegal(unsafe { fmi2CancelStep(f.c) }, "fmi2CancelStep");
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    // Initialisation mode.
    f.expect_illegal(f.enter_init(), "fmi2EnterInitializationMode");
    f.expect_illegal(f.setup(5.0, None), "fmi2SetupExperiment");
    f.expect_illegal(f.step(0.0, 0.1), "fmi2DoStep");
    f.expect_illegal(f.terminate(), "fmi2Terminate");
    f.expect_illegal(f.last_successful_time().0, "fmi2GetRealStatus");
    // Calculated outputs are never set.
    f.expect_illegal(f.set_real(V::y, 1.0), "fmi2SetReal");
    assert_eq!(f.set_reals(&[(V::tau, 0.2), (V::y0, 0.75)]), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    // Step complete.
    let (mut trace, mut t) = drive(&f, 0.0, 0, 3);
    let before = f.obs();
    f.expect_illegal(f.enter_init(), "fmi2EnterInitializationMode");
    f.expect_illegal(f.exit_init(), "fmi2ExitInitializationMode");
    f.expect_illegal(f.setup(0.0, None), "fmi2SetupExperiment");
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    f.expect_illegal(unsafe { fmi2CancelStep(f.c) }, "fmi2CancelStep");
    // Fixed parameters and calculated variables cannot be set after initialisation.
    for e in [
        f.expect(
            f.set_real(V::tau, 1.0),
            fmi2Error,
            &[
                "fmi2SetReal",
                "illegal call sequence",
                "'tau'",
                "after initialisation",
            ],
        ),
        f.expect(
            f.set_reals(&[(V::u, 3.0), (V::y0, 1.0)]),
            fmi2Error,
            &["fmi2SetReal", "illegal call sequence", "'y0'"],
        ),
        f.expect(
            f.set_string(V::label, "x"),
            fmi2Error,
            &["fmi2SetString", "illegal call sequence", "'label'"],
        ),
        f.expect(
            f.set_integer(V::steps, 7),
            fmi2Error,
            &["fmi2SetInteger", "illegal call sequence", "'steps'"],
        ),
        f.expect(
            f.set_boolean(V::resources_found, 1),
            fmi2Error,
            &["fmi2SetBoolean", "illegal call sequence"],
        ),
    ] {
        assert_eq!(e.category, "logStatusError");
    }
    assert_eq!(f.obs(), before, "a refused call changed the instance");
    let (more, t2) = drive(&f, t, 3, 9);
    trace.extend(more);
    t = t2;
    assert_eq!(trace, reference);

    // Terminated.
    assert_eq!(f.terminate(), fmi2OK);
    let before = f.obs();
    f.expect_illegal(f.step(t, 0.1), "fmi2DoStep");
    f.expect_illegal(f.set_real(V::u, 1.0), "fmi2SetReal");
    f.expect_illegal(f.enter_init(), "fmi2EnterInitializationMode");
    f.expect_illegal(f.terminate(), "fmi2Terminate");
    assert_eq!(f.obs(), before);
    // Reset makes it usable again.
    assert_eq!(f.reset(), fmi2OK);
    f.init();
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    f.assert_quiet();
}

#[test]
fn null_and_foreign_components_are_refused() {
    // Before fmi2Instantiate (or after it failed) the host only has NULL: every function refuses
    // it with fmi2Error. There is no logger to tell (it comes with the instance).
    let n: fmi2Component = ptr::null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut status = fmi2OK;
    let vr0 = 0u32;
    // SAFETY: NULL components are checked by the layer; the other pointers are valid.
    unsafe {
        for st in [
            fmi2SetDebugLogging(n, 1, 0, ptr::null()),
            fmi2SetupExperiment(n, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(n),
            fmi2ExitInitializationMode(n),
            fmi2Terminate(n),
            fmi2Reset(n),
            fmi2GetReal(n, &vr0, 1, &mut x),
            fmi2SetReal(n, &vr0, 1, &x),
            fmi2GetInteger(n, &vr0, 1, &mut i),
            fmi2GetFMUstate(n, &mut s),
            fmi2SetFMUstate(n, s),
            fmi2FreeFMUstate(n, &mut s),
            fmi2SerializedFMUstateSize(n, s, &mut size),
            fmi2DoStep(n, 0.0, 0.1, 0),
            fmi2CancelStep(n),
            fmi2GetStatus(n, fmi2DoStepStatus, &mut status),
            fmi2GetRealStatus(n, fmi2LastSuccessfulTime, &mut x),
        ] {
            assert_eq!(st, fmi2Error);
        }
        fmi2FreeInstance(n);
        assert!(s.is_null());
    }

    // A component of another model (a different tag) is refused by this model's functions.
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let og = cs(&describe::model_guid::<Other>());
    // SAFETY: the generic functions of the layer, instantiated for the other model.
    let other = unsafe {
        instance::instantiate::<Other>(
            c"other".as_ptr(),
            fmi2CoSimulation,
            og.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!other.is_null());
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    unsafe {
        assert_eq!(
            instance::setup_experiment::<Other>(other, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(instance::enter_initialization_mode::<Other>(other), fmi2OK);
        assert_eq!(instance::exit_initialization_mode::<Other>(other), fmi2OK);
        assert_eq!(fmi2DoStep(other, 0.0, 0.1, 0), fmi2Error);
        assert_eq!(fmi2GetReal(other, &vr0, 1, &mut x), fmi2Error);
        assert_eq!(fmi2Reset(other), fmi2Error);
        fmi2FreeInstance(other); // refused: not ours (the tag differs); freed below
        let u = 2.0;
        assert_eq!(
            instance::set_real::<Other>(other, &(OV::u as u32), 1, &u),
            fmi2OK
        );
        assert_eq!(instance::do_step::<Other>(other, 0.0, 0.5, 0), fmi2OK);
        let mut y = 0.0;
        assert_eq!(
            instance::get_real::<Other>(other, &(OV::y as u32), 1, &mut y),
            fmi2OK
        );
        assert_eq!(y, 1.0, "the other model's instance is intact");
        instance::free_instance::<Other>(other);
    }
    assert!(sink.take().is_empty());
}

#[test]
fn do_step_arguments_are_checked() {
    let f = started("dostep");
    let (_, t) = drive(&f, 0.0, 0, 4);
    let before = f.obs();
    for (tc, h, needles) in [
        (
            t + 0.5,
            0.01,
            &["communication point", "not the expected"][..],
        ),
        (t - 0.01, 0.01, &["communication point"][..]),
        (t, 0.0, &["must be positive"][..]),
        (t, -0.01, &["must be positive"][..]),
        (t, f64::NAN, &["finite"][..]),
        (t, f64::INFINITY, &["finite"][..]),
        (f64::NAN, 0.01, &["finite"][..]),
    ] {
        let mut n = vec!["fmi2DoStep"];
        n.extend_from_slice(needles);
        f.expect(f.step(tc, h), fmi2Error, &n);
        assert_eq!(f.obs(), before);
    }
    // A host computing t = k h instead of accumulating is a few ulps off: accepted.
    assert_eq!(f.step(t * (1.0 + 4.0 * f64::EPSILON), 0.01), fmi2OK);
    f.assert_quiet();

    // Stop time: steps up to it are fine, beyond it refused without a change.
    let g = Fmu::new("stop");
    assert_eq!(g.setup(0.0, Some(0.3)), fmi2OK);
    assert_eq!(g.enter_init(), fmi2OK);
    assert_eq!(g.exit_init(), fmi2OK);
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(g.step(t, 0.1), fmi2OK);
        t += 0.1;
    }
    let before = g.obs();
    g.expect(g.step(t, 0.1), fmi2Error, &["fmi2DoStep", "stop time 0.3"]);
    assert_eq!(g.obs(), before);
    assert_eq!(g.terminate(), fmi2OK);
    // Stop time before start time is refused by fmi2SetupExperiment.
    let h = Fmu::new("stopbeforestart");
    h.expect(
        h.setup(1.0, Some(0.5)),
        fmi2Error,
        &["fmi2SetupExperiment", "stop time"],
    );
    h.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetupExperiment(h.c, 1, -1.0, 0.0, 0, 0.0) },
        fmi2Error,
        &["tolerance"],
    );
    h.expect(h.setup(f64::NAN, None), fmi2Error, &["start time"]);
    h.init();
}

#[test]
fn variable_step_sizes_in_one_run() {
    // canHandleVariableCommunicationStepSize="true".
    let f = Fmu::new("varstep");
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.set_reals(&[(V::u, 2.0), (V::tau, 0.3), (V::y0, 1.0)]),
        fmi2OK
    );
    assert_eq!(f.exit_init(), fmi2OK);
    let mut t = 0.0;
    for (i, h) in [0.01, 0.1, 0.001, 0.25, 1e-6, 0.05, 0.0333, 0.5]
        .iter()
        .enumerate()
    {
        assert_eq!(f.step(t, *h), fmi2OK);
        t += h;
        assert_eq!(f.last_successful_time(), (fmi2OK, t));
        assert_eq!(f.integer(V::steps), i as i32 + 1);
        let y = f.real(V::y);
        assert!(
            (y - lag(1.0, 2.0, 2.0, 0.3, t)).abs() < 1e-12,
            "t = {t}: {y}"
        );
    }
    f.assert_quiet();
}

#[test]
fn discard_error_and_non_finite_results() {
    let f = started("discard");
    let (_, t) = drive(&f, 0.0, 0, 5);
    let saved = f.get_state();
    let before = f.obs();
    assert_eq!(f.set_real(V::u, DISCARD_U), fmi2OK);
    let e = f.expect(
        f.step(t, 0.01),
        fmi2Discard,
        &["fmi2DoStep", "discarded", "toy: input 13"],
    );
    assert_eq!(e.category, "logStatusDiscard");
    // Status queries after a discard.
    let mut st = fmi2OK;
    assert_eq!(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st) },
        fmi2OK
    );
    assert_eq!(st, fmi2Discard);
    assert_eq!(
        f.last_successful_time(),
        (fmi2OK, t),
        "the last successful time is the start of the step"
    );
    let mut b = -1;
    assert_eq!(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b) },
        fmi2OK
    );
    assert_eq!(b, fmi2False);
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetBooleanStatus(f.c, fmi2DoStepStatus, &mut b) },
        fmi2Discard,
        &["fmi2GetBooleanStatus"],
    );
    let mut x = 0.0;
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetRealStatus(f.c, fmi2DoStepStatus, &mut x) },
        fmi2Discard,
        &["fmi2GetRealStatus"],
    );
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetStatus(f.c, fmi2PendingStatus, &mut st) },
        fmi2Discard,
        &["fmi2GetStatus"],
    );
    // Nothing was committed: the outputs are those at t.
    let after = f.obs();
    assert_eq!(
        Obs {
            u: before.u,
            ..after
        },
        before
    );
    // Step failed: no further steps, no sets; restoring a state makes it usable again.
    f.expect_illegal(f.step(t, 0.01), "fmi2DoStep");
    f.expect_illegal(f.set_real(V::u, 1.0), "fmi2SetReal");
    assert_eq!(f.set_state(saved), fmi2OK);
    let (rest, _) = drive(&f, t, 5, 10);
    let reference = started("discard-ref");
    let (full, _) = drive(&reference, 0.0, 0, 15);
    assert_eq!(rest[..], full[5..]);
    // Terminate is allowed after a discard.
    assert_eq!(f.set_real(V::u, DISCARD_U), fmi2OK);
    let (_, t) = f.last_successful_time();
    assert_eq!(f.step(t, 0.01), fmi2Discard);
    assert_eq!(f.terminate(), fmi2OK);
    let _ = f.log();

    // StepError::Error: fmi2Error, the error state, fixable by reset.
    let g = started("error");
    let (_, t) = drive(&g, 0.0, 0, 3);
    let saved = g.get_state();
    assert_eq!(g.set_real(V::u, ERROR_U), fmi2OK);
    g.expect(
        g.step(t, 0.01),
        fmi2Error,
        &["fmi2DoStep", "failed", "toy: input 99"],
    );
    g.expect_illegal(g.step(t, 0.01), "fmi2DoStep");
    let _ = g.real(V::y); // readable in the error state
    assert_eq!(g.set_state(saved), fmi2OK);
    assert_eq!(g.set_real(V::u, 1.0), fmi2OK);
    assert_eq!(g.step(t, 0.01), fmi2OK);
    // A non-finite output from a model that claims success is caught.
    let (_, t) = g.last_successful_time();
    assert_eq!(g.set_real(V::u, NAN_U), fmi2OK);
    g.expect(
        g.step(t, 0.01),
        fmi2Error,
        &["fmi2DoStep", "non-finite", "'y'"],
    );
    assert_eq!(g.last_successful_time().0, fmi2Error); // not in the error state
    let _ = g.log();
    g.expect_illegal(g.step(t, 0.01), "fmi2DoStep");
    assert_eq!(g.reset(), fmi2OK);
    g.init();
    assert_eq!(g.step(0.0, 0.01), fmi2OK);
    g.assert_quiet();
}

#[test]
fn inputs_past_their_range_are_clamped_with_one_warning() {
    let f = Fmu::new("clamp");
    // Before initialisation: just past the edge (a solver's finite-difference probe).
    let past = 1000.0 + 1000.0 * 1.5e-8;
    let e = f.expect(
        f.set_real(V::u, past),
        fmi2Warning,
        &[
            "fmi2SetReal",
            "u = 1000.000015",
            "[-1000, 1000]",
            "clamped to 1000",
        ],
    );
    assert_eq!(e.category, "logStatusWarning");
    f.init();
    assert_eq!(f.real(V::u), 1000.0);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    // Well past the other edge: clamped, the status says so again, the log does not.
    assert_eq!(f.set_real(V::u, -5e6), fmi2Warning);
    assert_eq!(f.real(V::u), -1000.0);
    assert_eq!(f.set_reals(&[(V::k, 1.0), (V::u, 1e300)]), fmi2Warning);
    assert_eq!((f.real(V::u), f.real(V::k)), (1000.0, 1.0));
    f.assert_quiet();
    // Inside the range: OK. Non-finite stays an error, and so does a parameter past its range.
    assert_eq!(f.set_real(V::u, 3.0), fmi2OK);
    f.expect(
        f.set_real(V::u, f64::INFINITY),
        fmi2Error,
        &["u = inf", "finite"],
    );
    f.expect(f.set_real(V::k, 10.5), fmi2Error, &["k = 10.5", "outside"]);
    assert_eq!(f.real(V::u), 3.0);
    // The step runs on the clamped value: the same as setting the edge itself.
    let (a, b) = (Fmu::new("past"), Fmu::new("edge"));
    a.init();
    b.init();
    assert_eq!(a.set_real(V::u, 7e3), fmi2Warning);
    assert_eq!(b.set_real(V::u, 1000.0), fmi2OK);
    assert_eq!((a.step(0.0, 0.1), b.step(0.0, 0.1)), (fmi2OK, fmi2OK));
    assert_eq!(a.real(V::y), b.real(V::y));
    assert!(a.real(V::y) > 0.0);
    // Once per instance: the second instance's first clamp warns on its own.
    let _ = a.log();
    b.expect(
        b.set_real(V::u, -1001.0),
        fmi2Warning,
        &["u = -1001", "clamped to -1000"],
    );
}

#[test]
fn bad_values_are_refused_and_rolled_back() {
    let f = Fmu::new("values");
    // Before initialisation.
    f.expect(
        f.set_real(V::tau, 0.0),
        fmi2Error,
        &[
            "fmi2SetReal",
            "tau = 0",
            "outside its valid range",
            "[0.001, 100] s",
        ],
    );
    f.expect(
        f.set_real(V::u, f64::NAN),
        fmi2Error,
        &["u = NaN", "finite", "[-1000, 1000]"],
    );
    f.expect(
        f.set_real(V::u, f64::NEG_INFINITY),
        fmi2Error,
        &["u = -inf", "finite"],
    );
    f.expect(
        f.set_real(V::k, 10.5),
        fmi2Error,
        &["k = 10.5", "[-10, 10]"],
    );
    f.expect(
        f.set_integer(V::substeps, 0),
        fmi2Error,
        &["fmi2SetInteger", "substeps = 0", "[1, 1000]"],
    );
    // A multi-value set with one bad value applies none of them.
    f.expect(
        f.set_reals(&[(V::k, 3.0), (V::u, 5.0), (V::tau, 1e9)]),
        fmi2Error,
        &["tau = 1000000000"],
    );
    // A refused value among repeated refs rolls back all of them (the model's cross-checks
    // wait for initialisation: `cross_checks_wait_for_initialisation_in_any_order`).
    f.expect(
        f.set_reals(&[(V::k, 3.0), (V::k, 4.0), (V::u, 1.0), (V::y0, 200.0)]),
        fmi2Error,
        &["y0 = 200", "outside"],
    );
    // NULL arrays with values announced.
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetReal(f.c, &vr(V::u), 1, ptr::null()) },
        fmi2Error,
        &["value array is NULL"],
    );
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetReal(f.c, ptr::null(), 1, &1.0) },
        fmi2Error,
        &["value-reference array is NULL"],
    );
    // Nothing announced, nothing needed.
    assert_eq!(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetReal(f.c, ptr::null(), 0, ptr::null()) },
        fmi2OK
    );
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.get_reals(&[V::u, V::k, V::tau, V::y0]),
        (fmi2OK, vec![0.0, 2.0, 0.5, 0.0])
    );
    assert_eq!(f.integer(V::substeps), 4);
    // Within the ranges and the cross-check: accepted together.
    assert_eq!(
        f.set_reals(&[(V::tau, 2.0), (V::y0, 20.0), (V::u, 1.0)]),
        fmi2OK
    );
    assert_eq!(f.real(V::y), 20.0);
    assert_eq!(f.exit_init(), fmi2OK);
    // After initialisation.
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let before = f.obs();
    f.expect(f.set_real(V::u, f64::NAN), fmi2Error, &["u = NaN"]);
    // A tunable parameter outside its range is refused; the input in the same call, past its
    // own range, is rolled back with it and warns of nothing.
    f.expect(
        f.set_reals(&[(V::u, 2000.0), (V::k, 11.0)]),
        fmi2Error,
        &["k = 11", "outside"],
    );
    f.expect(
        f.set_integer(V::substeps, 1001),
        fmi2Error,
        &["substeps = 1001"],
    );
    assert_eq!(f.obs(), before);
    assert_eq!(f.step(0.1, 0.1), fmi2OK);
    let y = f.real(V::y);
    assert!((y - lag(20.0, 2.0, 1.0, 2.0, 0.2)).abs() < 1e-12, "{y}");
    f.assert_quiet();
}

/// A master sets one value per call and an SSP parameter set has no order: before the end of
/// initialisation only each value's own range is checked, and the model's cross-checks run when
/// it initialises. Here `tau = 2, y0 = 20` is consistent, but `y0 = 20` alone breaks
/// `|y0| <= 10 tau` with the start `tau = 0.5`.
#[test]
fn cross_checks_wait_for_initialisation_in_any_order() {
    let orders = [
        [(V::y0, 20.0), (V::tau, 2.0)],
        [(V::tau, 2.0), (V::y0, 20.0)],
    ];
    // Both orders, before initialisation, in initialisation mode, and split across the two.
    for order in orders {
        for split in 0..3 {
            let f = Fmu::new("order");
            assert_eq!(f.setup(0.0, None), fmi2OK);
            for (i, (v, x)) in order.into_iter().enumerate() {
                if i == split {
                    assert_eq!(f.enter_init(), fmi2OK);
                }
                assert_eq!(f.set_real(v, x), fmi2OK, "{order:?}, split {split}");
            }
            if split == 2 {
                assert_eq!(f.enter_init(), fmi2OK);
            }
            assert_eq!(f.exit_init(), fmi2OK, "{order:?}, split {split}");
            assert_eq!(f.real(V::y), 20.0);
            f.assert_quiet();
        }
    }
    // An inconsistent set is accepted value by value and refused when the model initialises,
    // with the model's message; the instance stays in initialisation mode to be corrected.
    let f = Fmu::new("inconsistent");
    assert_eq!(f.set_real(V::y0, 20.0), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    f.expect(
        f.get_reals(&[V::y]).0,
        fmi2Error,
        &["fmi2GetReal", "y0 = 20 is more than 10 tau = 5"],
    );
    f.expect(
        f.exit_init(),
        fmi2Error,
        &[
            "fmi2ExitInitializationMode",
            "y0 = 20 is more than 10 tau = 5",
            "stays in initialisation mode",
        ],
    );
    assert_eq!(f.set_real(V::tau, 2.0), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    f.assert_quiet();
    // After initialisation a set that breaks a cross-check (of the tunable k: |k y0| <= 150) is
    // refused at once and rolled back, also inside a multi-value set.
    let before = f.obs();
    f.expect(
        f.set_real(V::k, 8.0),
        fmi2Error,
        &["fmi2SetReal", "k y0 = 160"],
    );
    f.expect(
        f.set_reals(&[(V::u, 1.0), (V::k, -8.0)]),
        fmi2Error,
        &["k y0 = -160"],
    );
    assert_eq!(f.obs(), before);
    assert_eq!(f.set_real(V::k, 7.0), fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    f.assert_quiet();
}

#[test]
fn fmu_state_get_set_free() {
    let f = started("state");
    let (_, t) = drive(&f, 0.0, 0, 20);
    let mut s = f.get_state();
    let at_s = f.obs();
    let (first, t_end) = drive(&f, t, 20, 30);
    // Restore: outputs, inputs, parameters and time are those of the state.
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(f.obs(), at_s);
    let (second, t_end2) = drive(&f, t, 20, 30);
    assert_eq!(
        second, first,
        "a restored state must reproduce the run bit for bit"
    );
    assert_eq!(t_end.to_bits(), t_end2.to_bits());
    // The same state again, as often as wanted.
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(drive(&f, t, 20, 30).0, first);

    // fmi2GetFMUstate on an existing state updates it in place.
    let keep = s;
    let at_end = f.obs();
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    assert_eq!(s, keep);
    drive(&f, t_end, 50, 3);
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(f.obs(), at_end);

    // States survive a reset, and restore into a reset instance.
    let mut s2 = f.get_state();
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.set_state(s2), fmi2OK);
    assert_eq!(f.obs(), at_end);
    assert_eq!(f.free_state(&mut s2), fmi2OK);
    assert!(s2.is_null());
    // A state taken right after instantiation (allowed) restores the instantiated state.
    let g = Fmu::new("state-early");
    let mut early = g.get_state();
    g.init();
    assert_eq!(g.step(0.0, 0.1), fmi2OK);
    assert_eq!(g.set_state(early), fmi2OK);
    g.expect_illegal(g.step(0.0, 0.1), "fmi2DoStep");
    g.init();
    assert_eq!(g.step(0.0, 0.1), fmi2OK);

    // Free: the pointer is cleared; freeing NULL is fine.
    let stale = s;
    assert_eq!(f.free_state(&mut s), fmi2OK);
    assert!(s.is_null());
    assert_eq!(f.free_state(&mut s), fmi2OK);
    // A freed, a foreign, or a garbage state is refused by the registry, never dereferenced.
    let garbage = 0xdead_bee0usize as fmi2FMUstate;
    for (what, p) in [
        ("freed", stale),
        ("of another instance", early),
        ("garbage", garbage),
    ] {
        f.expect(
            f.set_state(p),
            fmi2Error,
            &["fmi2SetFMUstate", "not created by this instance"],
        );
        let mut q = p;
        f.expect(
            f.free_state(&mut q),
            fmi2Error,
            &["fmi2FreeFMUstate", "not created by this instance"],
        );
        assert_eq!(q, p, "{what}: the host's pointer is left alone");
        f.expect(
            f.state_size(p).0,
            fmi2Error,
            &["fmi2SerializedFMUstateSize", "not created by this instance"],
        );
        let mut q = p;
        f.expect(
            // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
            // announced length, and the NULL ones are what the layer must refuse.
            unsafe { fmi2GetFMUstate(f.c, &mut q) },
            fmi2Error,
            &["fmi2GetFMUstate", "not created by this instance"],
        );
    }
    f.expect(
        f.set_state(ptr::null_mut()),
        fmi2Error,
        &["fmi2SetFMUstate", "NULL"],
    );
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetFMUstate(f.c, ptr::null_mut()) },
        fmi2Error,
        &["fmi2GetFMUstate", "NULL"],
    );
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2FreeFMUstate(f.c, ptr::null_mut()) },
        fmi2Error,
        &["fmi2FreeFMUstate", "NULL"],
    );
    // The rightful owner can still use its state; freeInstance frees the rest.
    assert_eq!(g.free_state(&mut early), fmi2OK);
    let _leaked_to_free_instance = g.get_state();
    drop(g);
    f.assert_quiet();
}

#[test]
fn serialized_state_into_a_fresh_instance() {
    let a = started("ser-a");
    let (_, t) = drive(&a, 0.0, 0, 17);
    let s = a.get_state();
    let bytes = a.serialize(s);
    let (first, _) = drive(&a, t, 17, 40);

    // A second instance, never initialised: deserialise, set, continue.
    let b = Fmu::new("ser-b");
    let (st, sb) = b.deserialize(&bytes);
    assert_eq!(st, fmi2OK, "{:#?}", b.log());
    assert_eq!(
        b.serialize(sb),
        bytes,
        "re-serialising gives the same bytes"
    );
    assert_eq!(b.set_state(sb), fmi2OK);
    assert_eq!(b.last_successful_time(), (fmi2OK, t));
    let (second, _) = drive(&b, t, 17, 40);
    assert_eq!(
        second, first,
        "the fresh instance must continue bit for bit"
    );
    b.assert_quiet();

    // Wrong buffer sizes.
    let n = bytes.len();
    for size in [0, 1, n - 1, n + 1, 2 * n] {
        let mut buf = vec![0u8; size];
        a.expect(
            a.serialize_into(s, &mut buf),
            fmi2Error,
            &["fmi2SerializeFMUstate", "exactly"],
        );
        assert!(
            buf.iter().all(|&x| x == 0),
            "nothing written into a wrong-size buffer"
        );
    }
    a.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SerializeFMUstate(a.c, s, ptr::null_mut(), n) },
        fmi2Error,
        &["NULL"],
    );
    a.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SerializedFMUstateSize(a.c, s, ptr::null_mut()) },
        fmi2Error,
        &["NULL"],
    );
    a.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2DeSerializeFMUstate(a.c, bytes.as_ptr().cast(), n, ptr::null_mut()) },
        fmi2Error,
        &["NULL"],
    );
    a.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2DeSerializeFMUstate(a.c, ptr::null(), n, &mut ptr::null_mut()) },
        fmi2Error,
        &["NULL"],
    );

    // Every truncation, every flipped byte, an appended byte: refused, nothing handed out.
    let c = Fmu::new("ser-c");
    for len in 0..n {
        let (st, p) = c.deserialize(&bytes[..len]);
        assert_eq!((st, p), (fmi2Error, ptr::null_mut()), "truncated to {len}");
    }
    for i in 0..n {
        for bit in [0x01u8, 0x80] {
            let mut bad = bytes.clone();
            bad[i] ^= bit;
            let (st, p) = c.deserialize(&bad);
            assert_eq!((st, p), (fmi2Error, ptr::null_mut()), "byte {i} ^ {bit:#x}");
        }
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(c.deserialize(&longer).0, fmi2Error);
    let log = c.log();
    assert_eq!(log.len(), n + 2 * n + 1);
    assert!(log
        .iter()
        .all(|e| e.status == fmi2Error && e.message.starts_with("fmi2DeSerializeFMUstate: ")));

    // Another model's state: refused by the GUID hash in the header ...
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let og = cs(&describe::model_guid::<Other>());
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    let other_bytes = unsafe {
        let o = instance::instantiate::<Other>(
            c"other".as_ptr(),
            fmi2CoSimulation,
            og.as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!o.is_null());
        assert_eq!(
            instance::setup_experiment::<Other>(o, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(instance::enter_initialization_mode::<Other>(o), fmi2OK);
        assert_eq!(instance::exit_initialization_mode::<Other>(o), fmi2OK);
        assert_eq!(instance::do_step::<Other>(o, 0.0, 0.1, 0), fmi2OK);
        let mut os: fmi2FMUstate = ptr::null_mut();
        assert_eq!(instance::get_fmu_state::<Other>(o, &mut os), fmi2OK);
        let mut size = 0;
        assert_eq!(
            instance::serialized_fmu_state_size::<Other>(o, os, &mut size),
            fmi2OK
        );
        let mut buf = vec![0u8; size];
        assert_eq!(
            instance::serialize_fmu_state::<Other>(o, os, buf.as_mut_ptr().cast(), size),
            fmi2OK
        );
        instance::free_instance::<Other>(o);
        buf
    };
    assert!(sink.take().is_empty());
    c.expect(c.deserialize(&other_bytes).0, fmi2Error, &["another model"]);
    // ... and, with the GUID hash forged to ours, by the variable check after decoding (the
    // two models' states have the same serde shape, only the variables differ).
    let mut forged = other_bytes.clone();
    forged[12..20].copy_from_slice(&bytes[12..20]);
    c.expect(
        c.deserialize(&forged).0,
        fmi2Error,
        &["does not match this model's variables"],
    );
    // Well-formed envelopes with a foreign state version or a payload of another type.
    let guid = toy_guid();
    let wrong_version = fmu_core::state::encode(&0u8, &guid, Toy::INFO.state_version + 1).unwrap();
    c.expect(
        c.deserialize(&wrong_version).0,
        fmi2Error,
        &["state version"],
    );
    let wrong_payload = fmu_core::state::encode(&42u8, &guid, Toy::INFO.state_version).unwrap();
    c.expect(
        c.deserialize(&wrong_payload).0,
        fmi2Error,
        &["cannot be decoded"],
    );
    // A consistent envelope around an impossible state (a NaN time, checksum recomputed).
    // Layout: 28-byte header, payload = postcard(Core): machine (1-byte variant), time (f64 LE).
    let mut nan_time = bytes.clone();
    let payload_end = n - 8;
    assert_eq!(
        f64::from_le_bytes(nan_time[29..37].try_into().unwrap()),
        t,
        "payload layout changed"
    );
    nan_time[29..37].copy_from_slice(&f64::NAN.to_le_bytes());
    let digest = <sha2::Sha256 as sha2::Digest>::digest(&nan_time[28..payload_end]);
    nan_time[payload_end..].copy_from_slice(&digest[..8]);
    c.expect(
        c.deserialize(&nan_time).0,
        fmi2Error,
        &["impossible instance state"],
    );

    // After all of that the instances are fine.
    c.init();
    assert_eq!(c.step(0.0, 0.1), fmi2OK);
    let (st, sc) = c.deserialize(&bytes);
    assert_eq!(st, fmi2OK);
    assert_eq!(c.set_state(sc), fmi2OK);
    assert_eq!(drive(&c, t, 17, 40).0, first);
    c.assert_quiet();
    a.assert_quiet();
}

/// The parameters of instance `i` of the many-instances test (no special input value).
fn config(i: usize) -> (f64, f64, f64, i32, f64) {
    let k = -5.0 + 0.1 * i as f64;
    let tau = 0.05 + 0.01 * i as f64;
    let u = 2.5 * (i as f64 - 50.0) + 0.25;
    let substeps = 1 + (i % 7) as i32;
    let h = 0.005 * (1 + i % 3) as f64;
    (k, tau, u, substeps, h)
}

const MANY_STEPS: usize = 40;

/// Instance `i` of the many-instances test, initialised.
fn many_start(i: usize) -> Fmu {
    let (k, tau, u, substeps, _) = config(i);
    let f = Fmu::new(&format!("inst{i}"));
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.set_reals(&[(V::k, k), (V::tau, tau), (V::u, u), (V::y0, 0.1 * tau)]),
        fmi2OK
    );
    assert_eq!(f.set_integer(V::substeps, substeps), fmi2OK);
    assert_eq!(f.set_string(V::label, &format!("i{i}")), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    f
}

/// One step of instance `i`; returns the bits of y.
fn many_step(f: &Fmu, i: usize, step: usize) -> u64 {
    let h = config(i).4;
    assert_eq!(f.step(step as f64 * h, h), fmi2OK);
    f.real(V::y).to_bits()
}

/// The same run without the export layer: the model driven directly.
fn many_direct(i: usize) -> Vec<u64> {
    let (k, tau, u, substeps, h) = config(i);
    let mut values = Values::<V>::start();
    values.set_real(V::k, k);
    values.set_real(V::tau, tau);
    values.set_real(V::u, u);
    values.set_real(V::y0, 0.1 * tau);
    values.set_integer(V::substeps, substeps);
    let mut events = Vec::new();
    let mut ctx = Ctx::new(None, 0.0, &mut events);
    let mut m = Toy::instantiate(&values, &mut ctx).unwrap();
    m.initialize(&mut values, &mut ctx).unwrap();
    (0..MANY_STEPS)
        .map(|s| {
            m.step(&mut values, s as f64 * h, h, &mut ctx).unwrap();
            values.real(V::y).to_bits()
        })
        .collect()
}

#[test]
fn a_hundred_instances_in_one_process_and_four_threads() {
    const N: usize = 100;
    // Reference: one instance at a time.
    let reference: Vec<Vec<u64>> = (0..N)
        .map(|i| {
            let f = many_start(i);
            (0..MANY_STEPS).map(|s| many_step(&f, i, s)).collect()
        })
        .collect();
    for (i, r) in reference.iter().enumerate() {
        assert_eq!(
            r,
            &many_direct(i),
            "instance {i}: the layer changed the model's numbers"
        );
    }
    // Parameters differ, so do the results.
    assert_eq!(
        reference
            .iter()
            .map(|r| r[MANY_STEPS - 1])
            .collect::<std::collections::HashSet<_>>()
            .len(),
        N
    );

    // All alive at once, stepped interleaved.
    let all: Vec<Fmu> = (0..N).map(many_start).collect();
    let mut results = vec![Vec::new(); N];
    for s in 0..MANY_STEPS {
        for (i, f) in all.iter().enumerate() {
            results[i].push(many_step(f, i, s));
        }
    }
    assert_eq!(results, reference);
    for (i, f) in all.iter().enumerate() {
        assert_eq!(f.string(V::tag), format!("i{i}:{MANY_STEPS}"));
        // Each instance's messages reach its own logger only (checked by `log`).
        f.expect(f.set_real(V::tau, 1.0), fmi2Error, &["'tau'"]);
        assert!(f.log().is_empty());
    }
    drop(all);

    // Four threads, each with a quarter of the instances: half of them instantiated on this
    // thread and moved there, half instantiated there; all stepped and freed there.
    let mut moved: Vec<Vec<(usize, Fmu)>> = (0..4).map(|_| Vec::new()).collect();
    for i in (0..N).filter(|i| i % 8 < 4) {
        moved[i % 4].push((i, many_start(i)));
    }
    let threaded: Vec<(usize, Vec<u64>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = moved
            .into_iter()
            .enumerate()
            .map(|(th, mut mine)| {
                scope.spawn(move || {
                    mine.extend(
                        (th..N)
                            .step_by(4)
                            .filter(|i| i % 8 >= 4)
                            .map(|i| (i, many_start(i))),
                    );
                    let mut out: Vec<(usize, Vec<u64>)> =
                        mine.iter().map(|(i, _)| (*i, Vec::new())).collect();
                    for s in 0..MANY_STEPS {
                        for ((i, f), (_, r)) in mine.iter().zip(out.iter_mut()) {
                            r.push(many_step(f, *i, s));
                        }
                    }
                    for (i, f) in &mine {
                        f.expect(f.set_real(V::y0, 1.0), fmi2Error, &["'y0'"]);
                        assert_eq!(f.string(V::tag), format!("i{i}:{MANY_STEPS}"));
                    }
                    out
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(threaded.len(), N);
    for (i, r) in threaded {
        assert_eq!(r, reference[i], "instance {i} in a thread");
    }
}

#[test]
fn a_panic_in_the_model_is_fatal_but_contained() {
    let f = started("panic");
    let (_, t) = drive(&f, 0.0, 0, 3);
    let mut s = f.get_state();
    assert_eq!(f.set_real(V::u, PANIC_U), fmi2OK);
    let e = f.expect(
        f.step(t, 0.01),
        fmi2Fatal,
        &["fmi2DoStep", "panic", "toy: deliberate panic in step"],
    );
    assert_eq!(e.category, "logStatusFatal");
    // Every later call but fmi2FreeInstance is refused.
    let mut x = 0.0;
    let mut size = 0;
    let mut st = fmi2OK;
    let mut s2: fmi2FMUstate = ptr::null_mut();
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    let calls: Vec<(&str, fmi2Status)> = unsafe {
        vec![
            ("fmi2DoStep", f.step(t, 0.01)),
            ("fmi2GetReal", f.get_reals(&[V::y]).0),
            ("fmi2SetReal", f.set_real(V::u, 1.0)),
            ("fmi2Reset", f.reset()),
            ("fmi2Terminate", f.terminate()),
            ("fmi2SetupExperiment", f.setup(0.0, None)),
            ("fmi2EnterInitializationMode", f.enter_init()),
            ("fmi2SetDebugLogging", f.set_debug_logging(true, &[])),
            ("fmi2GetFMUstate", fmi2GetFMUstate(f.c, &mut s2)),
            ("fmi2SetFMUstate", f.set_state(s)),
            ("fmi2FreeFMUstate", f.free_state(&mut s)),
            (
                "fmi2SerializedFMUstateSize",
                fmi2SerializedFMUstateSize(f.c, s, &mut size),
            ),
            (
                "fmi2GetStatus",
                fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st),
            ),
            (
                "fmi2GetRealStatus",
                fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut x),
            ),
        ]
    };
    let log = f.log();
    for (name, st) in calls {
        assert_eq!(st, fmi2Error, "{name}");
        assert!(
            log.iter()
                .any(|e| e.message.contains(name) && e.message.contains("illegal call sequence")),
            "{name}: {log:#?}"
        );
    }
    assert!(s2.is_null());
    drop(f); // fmi2FreeInstance works, and frees the state too

    // A panic in the model's initialisation, at exit or at a read in initialisation mode.
    for read_first in [false, true] {
        let g = Fmu::new("panic-init");
        assert_eq!(g.setup(0.0, None), fmi2OK);
        assert_eq!(g.enter_init(), fmi2OK);
        assert_eq!(g.set_string(V::label, "panic-init"), fmi2OK);
        let st = if read_first {
            g.get_reals(&[V::y]).0
        } else {
            g.exit_init()
        };
        g.expect(st, fmi2Fatal, &["panic", "deliberate panic in initialize"]);
        g.expect_illegal(g.exit_init(), "fmi2ExitInitializationMode");
    }

    // A failing initialisation is an error, and the master may fix the parameters and retry.
    let h = Fmu::new("fail-init");
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(h.enter_init(), fmi2OK);
    assert_eq!(h.set_string(V::label, "fail-init"), fmi2OK);
    h.expect(
        h.exit_init(),
        fmi2Error,
        &["fmi2ExitInitializationMode", "fails initialisation"],
    );
    assert_eq!(h.set_string(V::label, "fixed"), fmi2OK);
    assert_eq!(h.exit_init(), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(h.string(V::tag), "fixed:1");
    h.assert_quiet();

    // An initialisation that computes a non-finite output is refused the same way: the master
    // never sees NaN as an initial value.
    let n = Fmu::new("nan-init");
    assert_eq!(n.setup(0.0, None), fmi2OK);
    assert_eq!(n.enter_init(), fmi2OK);
    assert_eq!(n.set_string(V::label, "nan-init"), fmi2OK);
    n.expect(n.exit_init(), fmi2Error, &["non-finite value for 'y'"]);
    assert_eq!(n.set_string(V::label, "fixed"), fmi2OK);
    assert_eq!(n.exit_init(), fmi2OK);
    assert!(n.real(V::y).is_finite());
}

#[test]
fn debug_logging_categories() {
    let events = |log: &[Entry]| -> Vec<String> {
        log.iter()
            .filter(|e| e.status == fmi2OK && e.category == "logEvents")
            .map(|e| e.message.clone())
            .collect()
    };
    // loggingOn at instantiation: the model's events are logged.
    let f = Fmu::build("logging", None, true).unwrap();
    assert!(events(&f.log())
        .iter()
        .any(|m| m.contains("toy: instantiated")));
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    assert!(events(&f.log())
        .iter()
        .any(|m| m.contains("toy: initialised")));
    let mut t = 0.0;
    let mut toggle = |f: &Fmu, hold: bool| {
        assert_eq!(f.set_boolean(V::hold, hold as fmi2Boolean), fmi2OK);
        assert_eq!(f.step(t, 0.01), fmi2OK);
        t += 0.01;
        events(&f.log())
    };
    // A '%' in a message survives the printf round trip (checked for every message by `log`).
    assert_eq!(toggle(&f, true).len(), 1);
    assert!(toggle(&f, false)[0].contains("hold off at t = 0.01 (100% frozen)"));

    // Unknown categories are refused, and nothing changes.
    let e = f.expect(
        f.set_debug_logging(false, &["logNope"]),
        fmi2Error,
        &[
            "fmi2SetDebugLogging",
            "unknown log category 'logNope'",
            "logEvents",
        ],
    );
    assert!(e.message.contains("logAll"));
    f.expect(
        f.set_debug_logging(true, &["logEvents", "log%s%n"]),
        fmi2Error,
        &["unknown log category 'log%s%n'"],
    );
    assert_eq!(
        toggle(&f, true).len(),
        1,
        "the refused call changed the categories"
    );
    // Categories given with n > 0 but a NULL array, or a NULL name.
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, ptr::null()) },
        fmi2Error,
        &["categories is NULL"],
    );
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, &ptr::null()) },
        fmi2Error,
        &["category name is NULL"],
    );

    // All off: no events, but errors, warnings and discards still reach the logger.
    assert_eq!(f.set_debug_logging(false, &[]), fmi2OK);
    assert!(toggle(&f, false).is_empty());
    f.expect(f.set_real(V::tau, 1.0), fmi2Error, &["'tau'"]);
    // Only logEvents on.
    assert_eq!(f.set_debug_logging(true, &["logEvents"]), fmi2OK);
    assert_eq!(toggle(&f, true).len(), 1);
    // Only logAll on.
    assert_eq!(f.set_debug_logging(false, &["logEvents"]), fmi2OK);
    assert!(toggle(&f, false).is_empty());
    assert_eq!(f.set_debug_logging(true, &["logAll"]), fmi2OK);
    assert_eq!(toggle(&f, true).len(), 1);
    assert_eq!(f.set_debug_logging(false, &["logAll", "logEvents"]), fmi2OK);
    assert!(toggle(&f, false).is_empty());
    // Status categories switched off do not silence the statuses.
    assert_eq!(
        f.set_debug_logging(false, &["logStatusError", "logStatusDiscard"]),
        fmi2OK
    );
    f.expect(f.step(0.0, 0.01), fmi2Error, &["fmi2DoStep"]);
    let saved = f.get_state();
    assert_eq!(f.set_real(V::u, DISCARD_U), fmi2OK);
    f.expect(f.step(t, 0.01), fmi2Discard, &["discarded"]);
    assert_eq!(f.set_state(saved), fmi2OK);

    // loggingOn off at instantiation: no events, but the warning about the location.
    let g = Fmu::build("quiet", Some("http://example.invalid/r"), false).unwrap();
    let log = g.log();
    assert!(events(&log).is_empty());
    assert!(
        log.iter()
            .any(|e| e.status == fmi2Warning && e.category == "logStatusWarning"),
        "{log:#?}"
    );
    g.init();
    assert_eq!(g.set_boolean(V::hold, 1), fmi2OK);
    assert_eq!(g.step(0.0, 0.01), fmi2OK);
    assert!(g.log().is_empty());
}

#[test]
fn typed_get_and_set() {
    let f = Fmu::new("typed");
    // String.
    assert_eq!(f.set_string(V::label, "hello wörld"), fmi2OK);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(
        f.strings(&[V::label, V::tag, V::resource_text]),
        ["hello wörld", "hello wörld:0", ""]
    );
    let null: fmi2String = ptr::null();
    f.expect(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2SetString(f.c, &vr(V::label), 1, &null) },
        fmi2Error,
        &["fmi2SetString", "'label' is NULL"],
    );
    assert_eq!(f.string(V::label), "hello wörld");
    // Integer and Boolean.
    assert_eq!(f.integer(V::substeps), 4);
    assert_eq!(f.set_integer(V::substeps, 1), fmi2OK);
    assert_eq!(f.integer(V::substeps), 1);
    assert_eq!(f.boolean(V::hold), fmi2False);
    assert_eq!(f.boolean(V::resources_found), fmi2False);
    assert_eq!(f.set_real(V::u, 1.0), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    assert_eq!(f.integer(V::steps), 1);
    assert_eq!(f.string(V::tag), "hello wörld:1");
    let y1 = f.real(V::y);
    assert_eq!(
        y1,
        2.0 + (0.0 - 2.0) * (-0.1f64 / 0.5).exp(),
        "one sub-step, bit for bit"
    );
    // Any non-zero fmi2Boolean is true.
    assert_eq!(f.set_boolean(V::hold, 2), fmi2OK);
    assert_eq!(f.boolean(V::hold), fmi2True);
    assert_eq!(f.step(0.1, 0.1), fmi2OK);
    assert_eq!(
        (f.real(V::y), f.integer(V::steps)),
        (y1, 2),
        "held: y frozen, steps counted"
    );
    assert_eq!(f.set_boolean(V::hold, fmi2False), fmi2OK);
    assert_eq!(f.step(0.2, 0.1), fmi2OK);
    assert_ne!(f.real(V::y), y1);
    // Several at once, in any order, with repeats.
    let vrs = [vr(V::steps), vr(V::substeps), vr(V::steps)];
    let mut ints = [0; 3];
    assert_eq!(
        // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
        // announced length, and the NULL ones are what the layer must refuse.
        unsafe { fmi2GetInteger(f.c, vrs.as_ptr(), 3, ints.as_mut_ptr()) },
        fmi2OK
    );
    assert_eq!(ints, [3, 1, 3]);
    assert_eq!(
        f.strings(&[V::tag, V::label, V::tag]),
        ["hello wörld:3", "hello wörld", "hello wörld:3"]
    );

    // Invalid value references and kinds, for every typed function.
    let bad = 999u32;
    let mut x = 0.0;
    let mut i = 0;
    let mut b = 0;
    let mut s: fmi2String = ptr::null();
    let one = c"1".as_ptr();
    let before = f.obs();
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    unsafe {
        // One call, one check: `expect` consumes the log.
        let unknown = ["unknown value reference 999"];
        f.expect(
            fmi2GetReal(f.c, &bad, 1, &mut x),
            fmi2Error,
            &["fmi2GetReal", unknown[0]],
        );
        f.expect(
            fmi2SetReal(f.c, &bad, 1, &x),
            fmi2Error,
            &["fmi2SetReal", unknown[0]],
        );
        f.expect(
            fmi2GetInteger(f.c, &bad, 1, &mut i),
            fmi2Error,
            &["fmi2GetInteger", unknown[0]],
        );
        f.expect(
            fmi2SetInteger(f.c, &bad, 1, &i),
            fmi2Error,
            &["fmi2SetInteger", unknown[0]],
        );
        f.expect(
            fmi2GetBoolean(f.c, &bad, 1, &mut b),
            fmi2Error,
            &["fmi2GetBoolean", unknown[0]],
        );
        f.expect(
            fmi2SetBoolean(f.c, &bad, 1, &b),
            fmi2Error,
            &["fmi2SetBoolean", unknown[0]],
        );
        f.expect(
            fmi2GetString(f.c, &bad, 1, &mut s),
            fmi2Error,
            &["fmi2GetString", unknown[0]],
        );
        f.expect(
            fmi2SetString(f.c, &bad, 1, &one),
            fmi2Error,
            &["fmi2SetString", unknown[0]],
        );
        f.expect(
            fmi2GetReal(f.c, &vr(V::steps), 1, &mut x),
            fmi2Error,
            &["fmi2GetReal", "'steps'", "Integer variable, not Real"],
        );
        f.expect(
            fmi2SetInteger(f.c, &vr(V::u), 1, &i),
            fmi2Error,
            &["'u'", "Real variable, not Integer"],
        );
        f.expect(
            fmi2GetBoolean(f.c, &vr(V::label), 1, &mut b),
            fmi2Error,
            &["'label'", "String variable, not Boolean"],
        );
        f.expect(
            fmi2GetString(f.c, &vr(V::hold), 1, &mut s),
            fmi2Error,
            &["'hold'", "Boolean variable, not String"],
        );
        // A bad reference among good ones: nothing is set.
        let vrs = [vr(V::u), bad];
        f.expect(
            fmi2SetReal(f.c, vrs.as_ptr(), 2, [7.0, 7.0].as_ptr()),
            fmi2Error,
            &["unknown value reference 999"],
        );
        f.expect(
            fmi2GetReal(f.c, ptr::null(), 1, &mut x),
            fmi2Error,
            &["value-reference array is NULL"],
        );
        f.expect(
            fmi2GetReal(f.c, &vr(V::y), 1, ptr::null_mut()),
            fmi2Error,
            &["value array is NULL"],
        );
    }
    assert_eq!(f.obs(), before);
    f.assert_quiet();
}

#[test]
fn unsupported_functions_say_so() {
    let f = started("unsupported");
    let (_, t) = drive(&f, 0.0, 0, 2);
    let before = f.obs();
    let vrs = [vr(V::y)];
    let order = [1];
    let mut out = [0.0];
    let mut i = 0;
    let mut s: fmi2String = ptr::null();
    // SAFETY: the component is live or NULL; each non-NULL pointer points to a local of the
    // announced length, and the NULL ones are what the layer must refuse.
    unsafe {
        f.expect(
            fmi2GetDirectionalDerivative(
                f.c,
                vrs.as_ptr(),
                1,
                [vr(V::u)].as_ptr(),
                1,
                [1.0].as_ptr(),
                out.as_mut_ptr(),
            ),
            fmi2Error,
            &[
                "fmi2GetDirectionalDerivative",
                "not supported",
                "providesDirectionalDerivative",
            ],
        );
        f.expect(
            fmi2SetRealInputDerivatives(
                f.c,
                [vr(V::u)].as_ptr(),
                1,
                order.as_ptr(),
                [1.0].as_ptr(),
            ),
            fmi2Error,
            &[
                "fmi2SetRealInputDerivatives",
                "not supported",
                "canInterpolateInputs",
            ],
        );
        f.expect(
            fmi2GetRealOutputDerivatives(f.c, vrs.as_ptr(), 1, order.as_ptr(), out.as_mut_ptr()),
            fmi2Error,
            &[
                "fmi2GetRealOutputDerivatives",
                "not supported",
                "maxOutputDerivativeOrder",
            ],
        );
        f.expect_illegal(fmi2CancelStep(f.c), "fmi2CancelStep");
        f.expect(
            fmi2GetIntegerStatus(f.c, fmi2DoStepStatus, &mut i),
            fmi2Discard,
            &["fmi2GetIntegerStatus", "not provided"],
        );
        f.expect(
            fmi2GetStringStatus(f.c, fmi2PendingStatus, &mut s),
            fmi2Discard,
            &["fmi2GetStringStatus", "not provided"],
        );
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
    assert_eq!(out, [0.0]);
    assert_eq!(f.obs(), before);
    assert_eq!(f.step(t, 0.01), fmi2OK);
    f.assert_quiet();
    assert_eq!(FMI2_EXPORTED_FUNCTIONS, 34);
    assert_eq!(fmu_core::ffi::exported_function_names().len(), 34);
}

/// The capability flags of the generated description, each backed by a test in this file:
/// variable step sizes (`variable_step_sizes_in_one_run`), state get/set (`fmu_state_get_set_free`),
/// serialisation (`serialized_state_into_a_fresh_instance`), and no memory callbacks (below).
#[test]
fn capability_flags_match_the_layer() {
    use quick_xml::events::Event;
    describe::check_declarations::<Toy>().unwrap();
    let xml = describe::model_description::<Toy>();
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut cs_attrs = std::collections::HashMap::new();
    let mut root_guid = None;
    let mut categories = Vec::new();
    let mut variables = 0;
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attrs: std::collections::HashMap<String, String> = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (
                            String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                            a.unescape_value().unwrap().into_owned(),
                        )
                    })
                    .collect();
                match e.name().as_ref() {
                    b"fmiModelDescription" => root_guid = attrs.get("guid").cloned(),
                    b"CoSimulation" => cs_attrs = attrs,
                    b"Category" => categories.push(attrs["name"].clone()),
                    b"ScalarVariable" => variables += 1,
                    _ => {}
                }
            }
            _ => {}
        }
    }
    assert_eq!(root_guid.as_deref(), Some(toy_guid().as_str()));
    assert_eq!(cs_attrs["modelIdentifier"], "toy");
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(
            cs_attrs.get(flag).map(String::as_str),
            Some("true"),
            "{flag}"
        );
    }
    // The unsupported functions match what the description promises.
    assert_eq!(
        cs_attrs.get("canInterpolateInputs").map(String::as_str),
        Some("false")
    );
    assert_eq!(
        cs_attrs.get("maxOutputDerivativeOrder").map(String::as_str),
        Some("0")
    );
    assert_ne!(
        cs_attrs
            .get("providesDirectionalDerivative")
            .map(String::as_str),
        Some("true")
    );
    assert_ne!(
        cs_attrs.get("canRunAsynchronuously").map(String::as_str),
        Some("true")
    );
    assert_eq!(
        categories,
        describe::LOG_CATEGORIES
            .iter()
            .map(|c| c.0)
            .collect::<Vec<_>>()
    );
    assert_eq!(variables, <V as fmu_core::VariableSet>::DECLS.len());
}

#[test]
fn memory_callbacks_are_never_needed_nor_used() {
    // canNotUseMemoryManagementFunctions="true": NULL allocate/free work (as in every test
    // here), and given ones are never called.
    use std::sync::atomic::{AtomicUsize, Ordering};
    static CALLS: AtomicUsize = AtomicUsize::new(0);
    unsafe extern "C" fn alloc(_n: usize, _size: usize) -> *mut c_void {
        CALLS.fetch_add(1, Ordering::SeqCst);
        ptr::null_mut()
    }
    unsafe extern "C" fn free(_p: *mut c_void) {
        CALLS.fetch_add(1, Ordering::SeqCst);
    }
    unsafe extern "C" fn step_finished(_env: fmi2ComponentEnvironment, _status: fmi2Status) {
        CALLS.fetch_add(1, Ordering::SeqCst);
    }
    let sink = Box::<Sink>::default();
    for with_callbacks in [false, true] {
        let mut cb = callbacks(&sink);
        if with_callbacks {
            cb.allocateMemory = Some(alloc);
            cb.freeMemory = Some(free);
            cb.stepFinished = Some(step_finished);
        }
        let c = instantiate_raw(
            Some("mem"),
            fmi2CoSimulation,
            Some(&toy_guid()),
            None,
            Some(&cb),
            true,
        );
        assert!(!c.is_null());
        let f = Fmu {
            c,
            name: "mem".into(),
            sink: Box::<Sink>::default(),
        };
        // The instance logs into `sink`, not f.sink; only the calls matter here.
        f.init();
        let (_, t) = drive(&f, 0.0, 0, 5);
        let s = f.get_state();
        let bytes = f.serialize(s);
        let (st, s2) = f.deserialize(&bytes);
        assert_eq!(st, fmi2OK);
        assert_eq!(f.set_state(s2), fmi2OK);
        assert_eq!(f.step(t, 0.01), fmi2OK);
        assert_eq!(f.reset(), fmi2OK);
        drop(f);
    }
    assert_eq!(CALLS.load(Ordering::SeqCst), 0);
    assert!(sink.take().iter().all(|e| e.status == fmi2OK));
}

// ---------------------------------------------------------------------------------------------
// Allocation on the get/set path
// ---------------------------------------------------------------------------------------------

/// The system allocator, counting the allocations made by each thread (the tests of this binary
/// run in parallel threads; each counts only its own).
struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

// SAFETY: every call is forwarded unchanged to the system allocator, which upholds the
// `GlobalAlloc` contract; the counter is a const-initialised thread-local `Cell` without a
// destructor, whose access never allocates.
unsafe impl std::alloc::GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: the caller's guarantees are passed on unchanged.
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout` (every allocation goes there).
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: as for `dealloc`; the caller guarantees `size` is valid for `layout.align()`.
        unsafe { std::alloc::System.realloc(ptr, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(|n| n.get())
}

#[test]
fn set_and_get_of_reals_allocate_nothing_after_initialisation() {
    let f = started("no_alloc");
    let set_vrs = [vr(V::u), vr(V::k)];
    let get_vrs = [vr(V::y), vr(V::u), vr(V::k)];
    let mut out = [0.0; 3];
    let mut t = 0.0;
    let mut counted = 0;
    for i in 0..200 {
        let vals = [0.01 * i as f64, 2.0 + 1e-3 * i as f64];
        let before = allocations();
        // SAFETY: `f.c` is a live instance; the arrays hold the announced number of elements.
        let (set, get) = unsafe {
            (
                fmi2SetReal(f.c, set_vrs.as_ptr(), set_vrs.len(), vals.as_ptr()),
                fmi2GetReal(f.c, get_vrs.as_ptr(), get_vrs.len(), out.as_mut_ptr()),
            )
        };
        // The first cycle may size the instance's staging buffer.
        if i > 0 {
            counted += allocations() - before;
        }
        assert_eq!((set, get), (fmi2OK, fmi2OK), "{:#?}", f.log());
        assert_eq!(out[1..], vals);
        assert_eq!(f.step(t, 1e-3), fmi2OK);
        t += 1e-3;
    }
    assert_eq!(
        counted, 0,
        "allocations in 199 set/get cycles of an input and a tunable"
    );
}
