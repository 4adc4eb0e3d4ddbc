//! The FMI 3.0 Co-Simulation functions driven through their C ABI, as an FMI 3.0 host drives
//! an FMU: the state machine, the value checks, the FMU states, the separation from FMI 2.0
//! instances, and the FMI 3.0 description against the FMI 2.0 one.
//!
//! `export_fmu!(Toy)` writes both the `fmi2*` and the `fmi3*` functions into this test binary.
//! The FMI 3.0 logger is not variadic, so the host's logger is a plain `extern "C" fn`; each
//! instance has its own `Sink` behind `instanceEnvironment` (no global state).

#![cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]

// Shared with layer.rs, which uses all of it.
#[allow(dead_code)]
mod toy;

use fmu_core::describe;
use fmu_core::ffi3::*;
use std::ffi::{c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;
use toy::{FixedLogger, Toy, VariadicLogger, DISCARD_U, PANIC_U};

fmu_core::export_fmu!(Toy);

const U: u32 = 0;
const K: u32 = 1;
const TAU: u32 = 2;
const Y: u32 = 4;
const SUBSTEPS: u32 = 5;
const HOLD: u32 = 6;
const LABEL: u32 = 7;
const STEPS: u32 = 8;
const TAG: u32 = 11;
/// `time`: one past the last of the 12 declared variables.
const TIME: u32 = 12;

/// One logger call: (status, category, message).
type Entry = (fmi3Status, String, String);

#[derive(Default)]
struct Sink(Mutex<Vec<Entry>>);

impl Sink {
    fn take(&self) -> Vec<Entry> {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
    fn has(&self, status: fmi3Status, parts: &[&str]) -> bool {
        self.0
            .lock()
            .unwrap()
            .iter()
            .any(|(s, _, m)| *s == status && parts.iter().all(|p| m.contains(p)))
    }
}

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: `env` is the `Sink` of `Fmu3::new`, alive as long as the instance; the layer
    // passes valid C strings.
    unsafe {
        let sink = &*(env as *const Sink);
        let category = CStr::from_ptr(category).to_string_lossy().into_owned();
        let message = CStr::from_ptr(message).to_string_lossy().into_owned();
        sink.0.lock().unwrap().push((status, category, message));
    }
}

fn token() -> CString {
    CString::new(describe::model_guid::<Toy>()).unwrap()
}

/// An FMI 3.0 instance of the toy with its own log.
struct Fmu3 {
    c: fmi3Instance,
    sink: Box<Sink>,
}

impl Fmu3 {
    fn try_new(token: &CStr, event_mode: bool) -> (fmi3Instance, Box<Sink>) {
        let sink = Box::<Sink>::default();
        // SAFETY: valid C strings, a valid logger and environment.
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"toy3".as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                false,
                event_mode,
                false,
                ptr::null(),
                0,
                &*sink as *const Sink as *mut c_void,
                Some(logger),
                None,
            )
        };
        (c, sink)
    }

    fn new() -> Fmu3 {
        let (c, sink) = Fmu3::try_new(&token(), false);
        assert!(!c.is_null(), "{:?}", sink.take());
        Fmu3 { c, sink }
    }

    /// Instantiated, initialised with `u`, in step mode at t = 0.
    fn running(u: f64) -> Fmu3 {
        let f = Fmu3::new();
        assert_eq!(f.enter(), fmi3OK);
        assert_eq!(f.set_f64(&[U], &[u]), fmi3OK);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
        f
    }

    fn enter(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, true, 10.0) }
    }

    fn set_f64(&self, vrs: &[u32], vals: &[f64]) -> fmi3Status {
        // SAFETY: arrays of the lengths given.
        unsafe { fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len()) }
    }

    fn get_f64(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![-1.0; vrs.len()];
        // SAFETY: arrays of the lengths given.
        let s =
            unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
        (s, out)
    }

    /// One step; (status, lastSuccessfulTime, eventHandlingNeeded || terminate || earlyReturn).
    fn step(&self, t: f64, h: f64) -> (fmi3Status, f64, bool) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance and writable outputs.
        let s = unsafe {
            fmi3DoStep(
                self.c, t, h, true, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        (s, last, ev || term || early)
    }

    fn y(&self) -> u64 {
        let (s, v) = self.get_f64(&[Y]);
        assert_eq!(s, fmi3OK);
        v[0].to_bits()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here.
        unsafe { fmi3FreeInstance(self.c) };
    }
}

#[test]
fn version_and_refused_instantiations() {
    assert_eq!(
        // SAFETY: returns a static string.
        unsafe { CStr::from_ptr(fmi3GetVersion()) }
            .to_str()
            .unwrap(),
        "3.0"
    );
    let (c, sink) = Fmu3::try_new(c"{not-the-token}", false);
    assert!(c.is_null());
    assert!(sink.has(
        fmi3Error,
        &["fmi3InstantiateCoSimulation", "instantiation token"]
    ));
    let (c, sink) = Fmu3::try_new(&token(), true);
    assert!(c.is_null());
    assert!(sink.has(fmi3Error, &["eventModeUsed", "hasEventMode=\"false\""]));
    let sink = Sink::default();
    // SAFETY: valid strings, logger and environment.
    let c = unsafe {
        fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            token().as_ptr(),
            ptr::null(),
            false,
            false,
            &sink as *const Sink as *mut c_void,
            Some(logger),
        )
    };
    assert!(c.is_null());
    assert!(sink.has(fmi3Error, &["co-simulation FMU only", "Model Exchange"]));
}

#[test]
fn a_run_steps_like_fmi2_and_reports_the_time() {
    let f = Fmu3::running(1.0);
    // time is the communication point.
    assert_eq!(f.get_f64(&[TIME]), (fmi3OK, vec![0.0]));
    let mut t = 0.0;
    for _ in 0..10 {
        let (s, last, flags) = f.step(t, 0.1);
        assert_eq!((s, flags), (fmi3OK, false));
        t += 0.1;
        assert_eq!(last, t);
    }
    let (s, v) = f.get_f64(&[Y, TIME]);
    assert_eq!(s, fmi3OK);
    // tau y' = k u - y from 0 with k = 2, u = 1 over 1 s: 2 (1 - e^-2) up to the sub-stepping.
    assert!((v[0] - 2.0 * (1.0 - (-2.0f64).exp())).abs() < 1e-9, "{v:?}");
    assert_eq!(v[1], t);
    let mut steps = [0i32];
    // SAFETY: arrays of the lengths given.
    let s = unsafe { fmi3GetInt32(f.c, [STEPS].as_ptr(), 1, steps.as_mut_ptr(), 1) };
    assert_eq!((s, steps[0]), (fmi3OK, 10));
    let mut tag: [fmi3String; 1] = [ptr::null()];
    // SAFETY: arrays of the lengths given.
    let s = unsafe { fmi3GetString(f.c, [TAG].as_ptr(), 1, tag.as_mut_ptr(), 1) };
    assert_eq!(s, fmi3OK);
    assert_eq!(
        // SAFETY: valid until the next fmi3GetString.
        unsafe { CStr::from_ptr(tag[0]) }.to_str().unwrap(),
        "toy:10"
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
}

/// The same run through FMI 2.0 and FMI 3.0 gives bit-identical outputs at every step.
#[test]
fn fmi3_outputs_are_bit_identical_to_fmi2() {
    use fmu_core::ffi::*;
    let guid = token();
    unsafe extern "C" fn quiet(
        _: fmi2ComponentEnvironment,
        _: fmi2String,
        _: fmi2Status,
        _: fmi2String,
        _: fmi2String,
    ) {
    }
    // SAFETY: the layer calls the logger with exactly the five fixed arguments and no variadic
    // ones, which a non-variadic callee receives alike on the targets tested (see layer.rs).
    let logger =
        unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(quiet as FixedLogger) };
    let callbacks = fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    // SAFETY: the FMI 2.0 calls follow the standard.
    unsafe {
        let c2 = fmi2Instantiate(
            c"toy2".as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c2.is_null());
        assert_eq!(fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 10.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2OK);
        assert_eq!(fmi2SetReal(c2, [U].as_ptr(), 1, [0.7].as_ptr()), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2OK);
        let f = Fmu3::running(0.7);
        let mut t = 0.0;
        for i in 0..50 {
            let u = (i as f64 * 0.37).sin();
            assert_eq!(fmi2SetReal(c2, [U].as_ptr(), 1, [u].as_ptr()), fmi2OK);
            assert_eq!(f.set_f64(&[U], &[u]), fmi3OK);
            assert_eq!(fmi2DoStep(c2, t, 0.05, 1), fmi2OK);
            assert_eq!(f.step(t, 0.05).0, fmi3OK);
            t += 0.05;
            let mut y2 = [0.0];
            assert_eq!(fmi2GetReal(c2, [Y].as_ptr(), 1, y2.as_mut_ptr()), fmi2OK);
            assert_eq!(y2[0].to_bits(), f.y(), "step {i}");
        }
        fmi2FreeInstance(c2);
    }
}

#[test]
fn illegal_call_sequences_are_refused_and_change_nothing() {
    let f = Fmu3::new();
    assert_eq!(f.step(0.0, 0.1).0, fmi3Error);
    assert!(f
        .sink
        .has(fmi3Error, &["fmi3DoStep", "illegal call sequence"]));
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi3ExitInitializationMode(f.c), fmi3Error);
        assert_eq!(fmi3Terminate(f.c), fmi3Error);
    }
    assert_eq!(f.enter(), fmi3OK);
    assert_eq!(f.enter(), fmi3Error);
    assert!(f.sink.has(
        fmi3Error,
        &["fmi3EnterInitializationMode", "illegal call sequence"]
    ));
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    // A fixed parameter cannot be set after initialisation.
    assert_eq!(f.set_f64(&[TAU], &[1.0]), fmi3Error);
    assert!(f
        .sink
        .has(fmi3Error, &["fmi3SetFloat64", "'tau'", "cannot be set"]));
    // Not supported: event mode, step mode entry, directional derivatives.
    // SAFETY: a live instance; the unsupported functions read no other argument.
    unsafe {
        assert_eq!(fmi3EnterEventMode(f.c), fmi3Error);
        assert_eq!(fmi3EnterStepMode(f.c), fmi3Error);
        assert_eq!(
            fmi3GetNumberOfContinuousStates(f.c, ptr::null_mut()),
            fmi3Error
        );
    }
    assert!(f.sink.has(
        fmi3Error,
        &["fmi3EnterEventMode", "not supported", "hasEventMode"]
    ));
    assert_eq!(f.step(0.0, 0.1).0, fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
    assert_eq!(f.step(0.1, 0.1).0, fmi3Error);
    assert!(f.sink.has(
        fmi3Error,
        &["fmi3DoStep", "not allowed in state Terminated"]
    ));
    // A communication point that is not the end of the last step.
    let g = Fmu3::running(1.0);
    assert_eq!(g.step(0.5, 0.1).0, fmi3Error);
    assert!(g.sink.has(fmi3Error, &["not the expected 0"]));
    assert_eq!(g.step(0.0, 0.1).0, fmi3OK);
}

#[test]
fn bad_value_references_counts_and_values_are_refused() {
    let f = Fmu3::running(1.0);
    assert_eq!(f.step(0.0, 0.1).0, fmi3OK);
    let before = f.y();
    assert_eq!(f.get_f64(&[999]).0, fmi3Error);
    assert!(f.sink.has(fmi3Error, &["unknown value reference 999"]));
    // An Int32 variable read as Float64.
    assert_eq!(f.get_f64(&[STEPS]).0, fmi3Error);
    assert!(f.sink.has(fmi3Error, &["'steps'", "Integer"]));
    // nValues must equal the number of value references (scalars).
    let mut out = [0.0; 2];
    // SAFETY: arrays at least as long as the lengths given.
    let s = unsafe { fmi3GetFloat64(f.c, [Y].as_ptr(), 1, out.as_mut_ptr(), 2) };
    assert_eq!(s, fmi3Error);
    assert!(f.sink.has(fmi3Error, &["nValues is 2"]));
    // A type these FMUs have no variables of.
    let mut f32s = [0.0f32];
    // SAFETY: arrays of the lengths given.
    let s = unsafe { fmi3GetFloat32(f.c, [Y].as_ptr(), 1, f32s.as_mut_ptr(), 1) };
    assert_eq!(s, fmi3Error);
    assert!(f
        .sink
        .has(fmi3Error, &["'y'", "Float64 variable, not Float32"]));
    assert_eq!(
        // SAFETY: an empty call.
        unsafe { fmi3GetFloat32(f.c, ptr::null(), 0, ptr::null_mut(), 0) },
        fmi3OK
    );
    // time cannot be set; NaN and out-of-range parameters are refused, and a set that fails
    // part-way changes nothing.
    assert_eq!(f.set_f64(&[TIME], &[3.0]), fmi3Error);
    assert!(f.sink.has(fmi3Error, &["independent variable 'time'"]));
    assert_eq!(f.set_f64(&[U], &[f64::NAN]), fmi3Error);
    assert!(f.sink.has(fmi3Error, &["u = NaN", "must be finite"]));
    assert_eq!(f.set_f64(&[U, K], &[3.0, 50.0]), fmi3Error);
    let (_, v) = f.get_f64(&[U, K]);
    assert_eq!(v, [1.0, 2.0]);
    // An input past its range is clamped with a warning.
    assert_eq!(f.set_f64(&[U], &[5000.0]), fmi3Warning);
    assert_eq!(f.get_f64(&[U]).1, [1000.0]);
    assert_eq!(f.y(), before);
    // Int32, Boolean and String setters check their values too.
    // SAFETY: arrays of the lengths given.
    unsafe {
        assert_eq!(
            fmi3SetInt32(f.c, [SUBSTEPS].as_ptr(), 1, [0].as_ptr(), 1),
            fmi3Error
        );
        assert_eq!(
            fmi3SetInt32(f.c, [SUBSTEPS].as_ptr(), 1, [8].as_ptr(), 1),
            fmi3OK
        );
        assert_eq!(
            fmi3SetBoolean(f.c, [HOLD].as_ptr(), 1, [true].as_ptr(), 1),
            fmi3OK
        );
        let mut hold = [false];
        assert_eq!(
            fmi3GetBoolean(f.c, [HOLD].as_ptr(), 1, hold.as_mut_ptr(), 1),
            fmi3OK
        );
        assert!(hold[0]);
        let null: [fmi3String; 1] = [ptr::null()];
        assert_eq!(
            fmi3SetString(f.c, [LABEL].as_ptr(), 1, null.as_ptr(), 1),
            fmi3Error
        );
    }
}

#[test]
fn fmi2_and_fmi3_instances_are_kept_apart() {
    let f = Fmu3::running(1.0);
    // SAFETY: the FMI 2.0 functions check the tag before anything else.
    unsafe {
        assert_eq!(fmi2DoStep(f.c, 0.0, 0.1, 1), fmu_core::ffi::fmi2Error);
        // Freeing through the other API leaves the instance alone.
        fmi2FreeInstance(f.c);
    }
    assert_eq!(f.step(0.0, 0.1).0, fmi3OK);
}

#[test]
fn discard_keeps_the_time_and_panics_are_fatal() {
    let f = Fmu3::running(1.0);
    assert_eq!(f.step(0.0, 0.1).0, fmi3OK);
    assert_eq!(f.set_f64(&[U], &[DISCARD_U]), fmi3OK);
    let (s, last, _) = f.step(0.1, 0.1);
    assert_eq!((s, last), (fmi3Discard, 0.1));
    assert!(f.sink.has(fmi3Discard, &["fmi3DoStep", "discarded"]));
    assert_eq!(f.step(0.1, 0.1).0, fmi3Error);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);

    let g = Fmu3::running(PANIC_U);
    assert_eq!(g.step(0.0, 0.1).0, fmi3Fatal);
    assert!(g.sink.has(fmi3Fatal, &["fmi3DoStep", "panic"]));
    assert_eq!(g.get_f64(&[Y]).0, fmi3Error);
}

/// Get state, step, set state, step: bit-identical outputs; the same through serialised bytes
/// into a fresh instance, and through bytes serialised by an FMI 2.0 instance.
#[test]
fn fmu_states_round_trip_bit_for_bit() {
    let f = Fmu3::running(0.3);
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(f.step(t, 0.1).0, fmi3OK);
        t += 0.1;
    }
    let mut state: fmi3FMUState = ptr::null_mut();
    // SAFETY: a live instance and a writable state variable.
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut state) }, fmi3OK);
    let run = |f: &Fmu3, t0: f64| -> Vec<u64> {
        let mut t = t0;
        (0..5)
            .map(|i| {
                assert_eq!(f.set_f64(&[U], &[0.1 * i as f64]), fmi3OK);
                assert_eq!(f.step(t, 0.1).0, fmi3OK);
                t += 0.1;
                f.y()
            })
            .collect()
    };
    let first = run(&f, t);
    // SAFETY: the state is this instance's.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, state) }, fmi3OK);
    assert_eq!(run(&f, t), first);
    let mut size = 0usize;
    assert_eq!(
        // SAFETY: as above.
        unsafe { fmi3SerializedFMUStateSize(f.c, state, &mut size) },
        fmi3OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        // SAFETY: a buffer of `size` bytes.
        unsafe { fmi3SerializeFMUState(f.c, state, bytes.as_mut_ptr(), size) },
        fmi3OK
    );
    assert_eq!(&bytes[..8], fmu_core::state::MAGIC);
    // The wrong size is refused.
    assert_eq!(
        // SAFETY: a buffer of at least `size - 1` bytes.
        unsafe { fmi3SerializeFMUState(f.c, state, bytes.as_mut_ptr(), size - 1) },
        fmi3Error
    );
    // SAFETY: the state is this instance's; freed once.
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut state) }, fmi3OK);
    assert!(state.is_null());

    let g = Fmu3::running(0.0);
    let mut restored: fmi3FMUState = ptr::null_mut();
    // SAFETY: `bytes` holds `size` bytes.
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut restored),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(g.c, restored), fmi3OK);
    }
    assert_eq!(run(&g, t), first);
    // A corrupted byte is refused.
    let mut bad = bytes.clone();
    bad[size / 2] ^= 0x40;
    let mut other: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        // SAFETY: `bad` holds `size` bytes.
        unsafe { fmi3DeserializeFMUState(g.c, bad.as_ptr(), size, &mut other) },
        fmi3Error
    );
    assert!(other.is_null());
    // SAFETY: the state is g's.
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, &mut restored) }, fmi3OK);
}

/// The attributes of one element kind of a description, as (name, value) lists.
fn elements(xml: &str, name: &str) -> Vec<Vec<(String, String)>> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            quick_xml::events::Event::Eof => break,
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)
                if e.name().as_ref() == name.as_bytes() =>
            {
                out.push(
                    e.attributes()
                        .map(|a| {
                            let a = a.unwrap();
                            (
                                String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                                a.unescape_value().unwrap().into_owned(),
                            )
                        })
                        .collect(),
                );
            }
            _ => {}
        }
    }
    out
}

fn attr<'a>(el: &'a [(String, String)], key: &str) -> Option<&'a str> {
    el.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

/// The FMI 3.0 description has every FMI 2.0 variable with its value reference, causality,
/// variability and start, the independent `time`, the same token, and the same dependencies
/// (FMI 2.0 indices are value references + 1).
#[test]
fn the_fmi3_description_matches_the_fmi2_one() {
    let d2 = describe::model_description::<Toy>();
    let d3 = describe::fmi3::model_description::<Toy>();
    let root = &elements(&d3, "fmiModelDescription")[0];
    assert_eq!(attr(root, "fmiVersion"), Some("3.0"));
    assert_eq!(
        attr(root, "instantiationToken"),
        Some(describe::model_guid::<Toy>().as_str())
    );
    let cs = &elements(&d3, "CoSimulation")[0];
    for (k, v) in [
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("hasEventMode", "false"),
    ] {
        assert_eq!(attr(cs, k), Some(v), "{k}");
    }
    let vars2 = elements(&d2, "ScalarVariable");
    let mut vars3 = Vec::new();
    for ty in ["Float64", "Int32", "Boolean", "String"] {
        vars3.extend(elements(&d3, ty));
    }
    assert_eq!(vars3.len(), vars2.len() + 1);
    for v2 in &vars2 {
        let v3 = vars3
            .iter()
            .find(|v| attr(v, "name") == attr(v2, "name"))
            .unwrap_or_else(|| panic!("{v2:?} missing"));
        for key in ["valueReference", "causality", "variability", "initial"] {
            assert_eq!(attr(v3, key), attr(v2, key), "{key} of {v2:?}");
        }
    }
    let time = vars3
        .iter()
        .find(|v| attr(v, "name") == Some("time"))
        .unwrap();
    assert_eq!(
        attr(time, "valueReference"),
        Some(TIME.to_string().as_str())
    );
    assert_eq!(attr(time, "causality"), Some("independent"));
    assert!(d3.contains("<String name=\"label\""));
    assert!(d3.contains("<Start value=\"toy\"/>"));
    // Dependencies: 2.0 index lists to value references.
    let to_vrs = |list: Option<&str>| -> Vec<u32> {
        list.unwrap_or("")
            .split_whitespace()
            .map(|i| i.parse::<u32>().unwrap())
            .collect()
    };
    let unknowns2 = |section: &str| -> Vec<(u32, Vec<u32>)> {
        let start = d2.find(&format!("<{section}>")).unwrap();
        let end = d2.find(&format!("</{section}>")).unwrap();
        elements(&d2[start..end], "Unknown")
            .iter()
            .map(|u| {
                let index: u32 = attr(u, "index").unwrap().parse().unwrap();
                let deps = to_vrs(attr(u, "dependencies"))
                    .iter()
                    .map(|i| i - 1)
                    .collect();
                (index - 1, deps)
            })
            .collect()
    };
    let unknowns3 = |element: &str| -> Vec<(u32, Vec<u32>)> {
        elements(&d3, element)
            .iter()
            .map(|u| {
                let vr = attr(u, "valueReference").unwrap().parse().unwrap();
                (vr, to_vrs(attr(u, "dependencies")))
            })
            .collect()
    };
    assert_eq!(unknowns3("Output"), unknowns2("Outputs"));
    assert_eq!(unknowns3("InitialUnknown"), unknowns2("InitialUnknowns"));
    assert!(!unknowns3("InitialUnknown").is_empty());
}

#[test]
fn debug_logging_selects_categories() {
    let f = Fmu3::new();
    // SAFETY: a live instance; arrays of the lengths given.
    unsafe {
        let unknown = [c"logNothing".as_ptr()];
        assert_eq!(
            fmi3SetDebugLogging(f.c, true, 1, unknown.as_ptr()),
            fmi3Error
        );
        let events = [c"logEvents".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(f.c, true, 1, events.as_ptr()), fmi3OK);
    }
    assert!(f
        .sink
        .has(fmi3Error, &["unknown log category 'logNothing'"]));
    f.sink.take();
    assert_eq!(f.enter(), fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    let log = f.sink.take();
    assert!(
        log.iter()
            .any(|(s, c, m)| *s == fmi3OK && c == "logEvents" && m.contains("initialised")),
        "{log:?}"
    );
}
