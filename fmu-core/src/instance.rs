//! One FMU instance and the implementations of the 34 FMI 2.0 functions (the FMI 3.0 ones,
//! over the same instance, are in [`fmi3`]).
//!
//! Every function here is generic over the [`Model`]; [`export_fmu!`](crate::export_fmu)
//! instantiates them once per library. Each one:
//! - checks the component pointer (NULL, and a per-model tag that catches a component of another
//!   model or a freed one in most cases),
//! - checks the FMI 2.0 co-simulation state machine: a call the standard does not allow in the
//!   current state logs "illegal call sequence" with the function name, returns `fmi2Error` and
//!   changes nothing,
//! - validates every pointer and value before it changes anything, so that a rejected call leaves
//!   the instance exactly as it was (the standard lets an FMU become unusable after `fmi2Error`;
//!   this layer only does so when the model itself fails),
//! - catches any panic, logs it and returns `fmi2Fatal` (the instance then enters the fatal
//!   state; it can still be freed).
//!
//! There is no global state: everything lives in the boxed [`Instance`] behind the component
//! pointer.

// The FMI constant names (`fmi2OK`, ...) are the standard's spelling.
#![allow(non_upper_case_globals)]

/// The FMI 3.0 Co-Simulation functions over the same instances.
pub mod fmi3;

use crate::describe::LOG_CATEGORIES;
use crate::ffi::*;
use crate::model::{Ctx, Model, StepError};
use crate::resource::resource_path;
use crate::state;
use crate::vars::{guid, Accepted, Causality, Kind, Phase, Value, Values, Var, VariableSet};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::ptr;

/// The states of the FMI 2.0 co-simulation state machine (standard, section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MachineState {
    /// After `fmi2Instantiate` (and `fmi2Reset`).
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialised, between communication steps.
    StepComplete,
    /// An asynchronous step runs (never entered: steps are synchronous).
    StepInProgress,
    /// The last `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    /// A step was cancelled (never entered).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// After an `fmi2Error` that leaves the instance unusable until reset.
    Error,
    /// After `fmi2Fatal` (a caught panic): only `fmi2FreeInstance` is allowed.
    Fatal,
}

use MachineState as S;

impl MachineState {
    const fn bit(self) -> u16 {
        1 << self as u16
    }
}

/// A set of allowed states.
#[derive(Clone, Copy)]
struct Allowed(u16);

const fn states(list: &[MachineState]) -> Allowed {
    let mut bits = 0;
    let mut i = 0;
    while i < list.len() {
        bits |= list[i].bit();
        i += 1;
    }
    Allowed(bits)
}

// Allowed states per function, from the standard's co-simulation state table.
/// Every state but `Fatal` (also where an unsupported FMI 3.0 function is answered with "not
/// supported").
const ALLOW_ALIVE: Allowed = states(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const ALLOW_DEBUG_LOGGING: Allowed = ALLOW_ALIVE;
const ALLOW_SETUP: Allowed = states(&[S::Instantiated]);
const ALLOW_ENTER_INIT: Allowed = states(&[S::Instantiated]);
const ALLOW_EXIT_INIT: Allowed = states(&[S::InitializationMode]);
const ALLOW_TERMINATE: Allowed = states(&[S::StepComplete, S::StepFailed]);
const ALLOW_RESET: Allowed = states(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const ALLOW_GET: Allowed = states(&[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const ALLOW_SET: Allowed = states(&[S::Instantiated, S::InitializationMode, S::StepComplete]);
const ALLOW_FMU_STATE: Allowed = ALLOW_RESET;
const ALLOW_DIRECTIONAL: Allowed = ALLOW_GET;
const ALLOW_INPUT_DERIVATIVES: Allowed = ALLOW_SET;
const ALLOW_OUTPUT_DERIVATIVES: Allowed = states(&[
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const ALLOW_DO_STEP: Allowed = states(&[S::StepComplete]);
const ALLOW_CANCEL: Allowed = states(&[S::StepInProgress]);
const ALLOW_STATUS: Allowed = states(&[
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
]);

/// Everything of an instance that an FMU state captures and restores.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Core<M: Model> {
    machine: MachineState,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Values changed in initialisation mode since the model last initialised.
    dirty: bool,
    /// Whether the last `fmi2DoStep` returned `fmi2Discard`.
    last_step_discarded: bool,
    values: Values<M::Var>,
    model: M,
}

/// The host's logger, bound to this instance's name.
pub(crate) struct Logger {
    pub(crate) func: fmi2CallbackLogger,
    /// The FMI 3.0 host's logger (`logMessage` of `fmi3InstantiateCoSimulation`), used instead
    /// of `func` when set.
    pub(crate) func3: crate::ffi3::fmi3LogMessageCallback,
    pub(crate) env: fmi2ComponentEnvironment,
    pub(crate) name: CString,
    /// Debug logging switched on by `loggingOn` / `fmi2SetDebugLogging`, per category.
    pub(crate) enabled: Vec<bool>,
    /// An in-process host's record of the messages ([`crate::host`]), instead of `func`.
    pub(crate) sink: Option<LogSink>,
}

/// Where an in-process host's instance writes its messages.
pub(crate) type LogSink = std::sync::Arc<std::sync::Mutex<Vec<crate::host::LogRecord>>>;

impl Logger {
    fn send(&self, status: fmi2Status, category: &str, message: &str) {
        if let Some(sink) = &self.sink {
            if let Ok(mut records) = sink.lock() {
                records.push(crate::host::LogRecord {
                    status,
                    category: category.to_owned(),
                    message: message.to_owned(),
                });
            }
            return;
        }
        if let Some(func3) = self.func3 {
            // FMI 3.0: the message is a plain string, not a printf format.
            let text = message.replace('\0', " ");
            let (Ok(msg), Ok(cat)) = (CString::new(text), CString::new(category)) else {
                return;
            };
            // SAFETY: `func3` is the host's `logMessage` from `fmi3InstantiateCoSimulation`,
            // which the standard requires to stay valid for the instance's life; both strings
            // are valid C strings that outlive the call.
            unsafe { func3(self.env, status, cat.as_ptr(), msg.as_ptr()) };
            return;
        }
        let Some(func) = self.func else { return };
        // The message goes as the C format string: '%' doubled so that printf-style hosts print
        // it verbatim; interior NULs (impossible from our own messages) are replaced.
        let text = message.replace('%', "%%").replace('\0', " ");
        let (Ok(msg), Ok(cat)) = (CString::new(text), CString::new(category)) else {
            return;
        };
        // SAFETY: `func` is the host's logger from `fmi2Instantiate`, which the standard
        // requires to stay valid for the instance's life; all pointers are valid C strings
        // that outlive the call. No variadic argument is passed (the format has no directives
        // left after doubling '%').
        unsafe {
            func(
                self.env,
                self.name.as_ptr(),
                status,
                cat.as_ptr(),
                msg.as_ptr(),
            )
        }
    }

    fn category_enabled(&self, category: &str) -> bool {
        LOG_CATEGORIES
            .iter()
            .position(|(name, _)| *name == category)
            .is_some_and(|i| self.enabled[i])
    }

    /// Errors, warnings and discards always reach the host; `logEvents`/`logAll` only when
    /// debug logging is on for that category.
    fn status(&self, status: fmi2Status, message: &str) {
        let category = match status {
            fmi2Warning => "logStatusWarning",
            fmi2Discard => "logStatusDiscard",
            fmi2Error => "logStatusError",
            fmi2Fatal => "logStatusFatal",
            _ => "logAll",
        };
        if status != fmi2OK || self.category_enabled(category) {
            self.send(status, category, message);
        }
    }

    fn event(&self, message: &str) {
        if self.category_enabled("logEvents") || self.category_enabled("logAll") {
            self.send(fmi2OK, "logEvents", message);
        }
    }
}

/// One FMU instance: what the component pointer points to.
///
/// `#[repr(C)]` with the tag first: the tag is at offset 0 of every `Instance<M>`, whatever the
/// model, so reading it through a component of another model (a host mixing up two FMUs in
/// one process) reads that model's tag, an initialised `u64`, and the mismatch is caught
/// before any other field is touched.
#[repr(C)]
pub struct Instance<M: Model> {
    /// [`tag`]`::<M>()` while alive, 0 once freed. Must stay the first field.
    tag: u64,
    log: Logger,
    resources: Option<PathBuf>,
    guid: String,
    core: Core<M>,
    /// FMU states handed out by this instance and not yet freed (their addresses).
    snapshots: HashSet<usize>,
    /// Backing store for the strings `fmi2GetString` returns (valid until the next call).
    strings: Vec<CString>,
    /// Inputs already reported as clamped to their range (one warning per input and instance).
    range_warned: HashSet<&'static str>,
    /// [`feedthrough_inputs`] of the model.
    feeds: Box<[bool]>,
    /// Reused buffer of the values a set stages before applying them, so that a get/set cycle
    /// allocates nothing after its first call.
    staged: Vec<(usize, Value)>,
}

/// FNV-1a of `identifier` followed by `suffix`, never zero (zero marks a freed instance). A
/// `const fn`, so that [`tag`] is a constant of each model.
const fn fnv1a_tag(identifier: &str, suffix: &str) -> u64 {
    let id = identifier.as_bytes();
    let suffix = suffix.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < id.len() + suffix.len() {
        let b = if i < id.len() {
            id[i]
        } else {
            suffix[i - id.len()]
        };
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h | 1
}

/// A per-model tag at the start of every instance: FNV-1a of the model identifier, evaluated
/// at compile time (every FMI call compares it, so it must not be hashed per call).
fn tag<M: Model>() -> u64 {
    const { fnv1a_tag(M::INFO.identifier, "/fmu-core-instance") }
}

/// The tag of an instance made by `fmi3InstantiateCoSimulation`: another constant, so that the
/// FMI 2.0 functions refuse an FMI 3.0 instance and the FMI 3.0 functions an FMI 2.0 one (the
/// two APIs have different state machines and loggers, and a host must not mix them).
fn tag3<M: Model>() -> u64 {
    const { fnv1a_tag(M::INFO.identifier, "/fmu-core-instance-fmi3") }
}

/// Which of the two APIs an instance was made by (and is driven through).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Api {
    /// `fmi2Instantiate` and the `fmi2*` functions.
    Fmi2,
    /// `fmi3InstantiateCoSimulation` and the `fmi3*` functions.
    Fmi3,
}

impl Api {
    fn tag<M: Model>(self) -> u64 {
        match self {
            Api::Fmi2 => tag::<M>(),
            Api::Fmi3 => tag3::<M>(),
        }
    }
}

/// For each variable (by value reference): true for an input that some output is direct
/// feedthrough of ([`Var::depends_on`]). Computed once per instance, read on every set.
fn feedthrough_inputs<M: Model>() -> Box<[bool]> {
    let decls = decls::<M>();
    decls
        .iter()
        .map(|input| {
            input.causality == Causality::Input
                && decls
                    .iter()
                    .any(|d| d.depends_on.iter().any(|(n, _)| *n == input.name))
        })
        .collect()
}

fn model_guid<M: Model>() -> String {
    guid(M::INFO.identifier, <M::Var as VariableSet>::DECLS)
}

fn decls<M: Model>() -> &'static [Var] {
    <M::Var as VariableSet>::DECLS
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Reads a C string argument. `None` for NULL.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
unsafe fn c_str<'a>(p: *const std::os::raw::c_char) -> Option<&'a CStr> {
    // SAFETY: guaranteed by the caller.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) })
}

/// A slice from a C array argument; empty for `n == 0` (the pointer may then be NULL).
///
/// # Safety
/// For `n > 0`, a non-NULL `p` must point to `n` valid elements.
unsafe fn c_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but {n} elements were announced"));
    }
    // SAFETY: non-NULL, and the caller guarantees `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable counterpart of [`c_slice`].
///
/// # Safety
/// For `n > 0`, a non-NULL `p` must point to `n` writable elements not aliased elsewhere.
unsafe fn c_slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but {n} elements were announced"));
    }
    // SAFETY: non-NULL, and the caller guarantees `n` writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Runs `body` on the instance behind `c` if the state machine allows `func` now.
///
/// # Safety
/// `c` must be NULL or a component returned by `fmi2Instantiate` of this library and not yet
/// freed (the tag check catches many violations but cannot make a dangling pointer safe).
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    func: &str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, String>,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { with_api::<M>(Api::Fmi2, c, func, allowed, body) }
}

/// [`with_instance`] for an instance of the given API (its tag).
///
/// # Safety
/// As for [`with_instance`].
unsafe fn with_api<M: Model>(
    api: Api,
    c: fmi2Component,
    func: &str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, String>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    let p = c.cast::<Instance<M>>();
    // SAFETY: the caller guarantees `c` is NULL (handled above) or a live component, i.e. a
    // live `Box<Instance<N>>` of some model N built on this layer (this library's, or another
    // FMU's in the same process). `Instance` is
    // `#[repr(C)]` with `tag: u64` first, so for every N the read is an aligned read of the
    // initialised `u64` at offset 0; a component of another model N != M has another tag.
    // An instance of the other API has another tag, and is refused here too.
    if unsafe { (*p).tag } != api.tag::<M>() {
        return fmi2Error;
    }
    // SAFETY: as above; the host calls an instance from one thread at a time (standard, 2.1.5).
    let inst = unsafe { &mut *p };
    let current = inst.core.machine;
    if current.bit() & allowed.0 == 0 {
        inst.log.status(
            fmi2Error,
            &format!("{func}: illegal call sequence: not allowed in state {current:?}"),
        );
        return fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.log.status(fmi2Error, &format!("{func}: {message}"));
            fmi2Error
        }
        Err(payload) => {
            inst.core.machine = S::Fatal;
            inst.log.status(
                fmi2Fatal,
                &format!(
                    "{func}: internal error (panic: {}); the instance is unusable",
                    panic_text(&*payload)
                ),
            );
            fmi2Fatal
        }
    }
}

impl<M: Model> Instance<M> {
    fn ctx_parts(&mut self) -> (Option<&std::path::Path>, f64, &mut Core<M>) {
        (
            self.resources.as_deref(),
            self.core.start_time,
            &mut self.core,
        )
    }

    fn fresh_core(
        resources: Option<&std::path::Path>,
        events: &mut Vec<String>,
    ) -> Result<Core<M>, String> {
        let values = Values::<M::Var>::start();
        let model = M::instantiate(&values, &mut Ctx::new(resources, 0.0, events))?;
        Ok(Core {
            machine: S::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            dirty: true,
            last_step_discarded: false,
            values,
            model,
        })
    }

    fn flush(&self, events: Vec<String>) {
        for e in events {
            self.log.event(&e);
        }
    }

    /// Runs the model's cross-variable checks and then its initialisation on the current
    /// values (initialisation mode).
    fn initialize_model(&mut self) -> Result<(), String> {
        M::validate(&self.core.values)
            .map_err(|e| format!("{e} (the instance stays in initialisation mode)"))?;
        let mut events = Vec::new();
        let (resources, start, core) = self.ctx_parts();
        let mut ctx = Ctx::new(resources, start, &mut events);
        let result = core.model.initialize(&mut core.values, &mut ctx);
        self.flush(events);
        result?;
        if let Some(name) = self.first_non_finite() {
            return Err(format!(
                "initialisation computed a non-finite value for '{name}'; check the parameters \
                 (the instance stays in initialisation mode)"
            ));
        }
        self.core.dirty = false;
        Ok(())
    }

    /// The first Real variable whose value is NaN or infinite.
    fn first_non_finite(&self) -> Option<&'static str> {
        decls::<M>()
            .iter()
            .enumerate()
            .find(
                |(i, _)| matches!(self.core.values.get(*i), Some(Value::Real(x)) if !x.is_finite()),
            )
            .map(|(_, d)| d.name)
    }

    fn phase(&self) -> Phase {
        match self.core.machine {
            S::Instantiated => Phase::BeforeInit,
            S::InitializationMode => Phase::Init,
            _ => Phase::Run,
        }
    }

    /// Checks value references for a get/set of the given kind.
    fn check_refs(vrs: &[fmi2ValueReference], kind: Kind) -> Result<(), String> {
        for &vr in vrs {
            match decls::<M>().get(vr as usize) {
                None => return Err(format!("unknown value reference {vr}")),
                Some(d) if d.kind != kind => {
                    return Err(format!(
                        "value reference {vr} ('{}') is a {:?} variable, not {kind:?}",
                        d.name, d.kind
                    ))
                }
                Some(_) => {}
            }
        }
        Ok(())
    }

    fn get<T>(
        &mut self,
        vrs: &[fmi2ValueReference],
        out: &mut [T],
        kind: Kind,
        conv: impl Fn(&Value) -> T,
    ) -> Result<fmi2Status, String> {
        Self::check_refs(vrs, kind)?;
        if self.core.machine == S::InitializationMode && self.core.dirty {
            self.initialize_model()?;
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            if let Some(v) = self.core.values.get(vr as usize) {
                *slot = conv(v);
            }
        }
        Ok(fmi2OK)
    }

    /// Validates all values first (each against its own declaration), then applies them. After
    /// initialisation a set that includes a parameter also runs the model's cross-checks, and on
    /// their failure the previous values are restored; inputs are checked against their own
    /// declaration only (the cross-checks relate parameters and start values). Allocates
    /// nothing for scalar values: the staging buffer is the instance's.
    fn set<T: Copy>(
        &mut self,
        vrs: &[fmi2ValueReference],
        vals: &[T],
        kind: Kind,
        mut conv: impl FnMut(&Var, T) -> Result<Value, String>,
    ) -> Result<fmi2Status, String> {
        Self::check_refs(vrs, kind)?;
        let phase = self.phase();
        let mut staged = std::mem::take(&mut self.staged);
        staged.clear();
        let result = self.stage(vrs, vals, phase, &mut conv, &mut staged);
        let result = result.and_then(|cross_checked| self.apply(&mut staged, phase, cross_checked));
        staged.clear();
        self.staged = staged;
        result.map(|()| fmi2OK)
    }

    /// Converts and checks every value into `staged`; true when one of them is a parameter
    /// (the model's cross-checks must then run after initialisation).
    fn stage<T: Copy>(
        &self,
        vrs: &[fmi2ValueReference],
        vals: &[T],
        phase: Phase,
        conv: &mut impl FnMut(&Var, T) -> Result<Value, String>,
        staged: &mut Vec<(usize, Value)>,
    ) -> Result<bool, String> {
        let mut parameter = false;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let d = &decls::<M>()[vr as usize];
            if !d.settable(phase) {
                let when = match phase {
                    Phase::BeforeInit => "before initialisation",
                    Phase::Init => "in initialisation mode",
                    Phase::Run => "after initialisation",
                };
                return Err(format!(
                    "illegal call sequence: '{}' (causality {:?}, variability {:?}) cannot be set {when}",
                    d.name, d.causality, d.variability
                ));
            }
            parameter |= d.causality != Causality::Input;
            staged.push((vr as usize, conv(d, x)?));
        }
        Ok(parameter)
    }

    /// Applies staged values. Before the end of initialisation a set of parameters is not
    /// complete yet (a master sets one value per call, an SSP parameter set has no order): the
    /// cross-variable checks wait for the model's initialisation. After it, a set of parameters
    /// that breaks them is refused at once and rolled back.
    fn apply(
        &mut self,
        staged: &mut Vec<(usize, Value)>,
        phase: Phase,
        parameter: bool,
    ) -> Result<(), String> {
        if phase != Phase::Run {
            self.core.dirty = true;
        }
        if phase != Phase::Run || !parameter {
            for (i, v) in staged.drain(..) {
                if let Some(slot) = self.core.values.get_mut(i) {
                    *slot = v;
                }
            }
            return Ok(());
        }
        // Swapped in place: `staged` then holds the previous values, for the rollback.
        for (i, v) in staged.iter_mut() {
            if let Some(slot) = self.core.values.get_mut(*i) {
                std::mem::swap(slot, v);
            }
        }
        if let Err(e) = M::validate(&self.core.values) {
            for (i, v) in staged.iter_mut().rev() {
                if let Some(slot) = self.core.values.get_mut(*i) {
                    std::mem::swap(slot, v);
                }
            }
            return Err(e);
        }
        Ok(())
    }

    /// After inputs were set between communication steps: if an output is direct feedthrough
    /// of one of them, the model recomputes its outputs now (in initialisation mode the next
    /// read initialises the model anyway).
    fn refresh_feedthrough(&mut self, vrs: &[fmi2ValueReference]) -> Result<(), String> {
        if self.phase() != Phase::Run {
            return Ok(());
        }
        if vrs.iter().any(|&vr| self.feeds[vr as usize]) {
            self.core.model.feedthrough(&mut self.core.values)?;
        }
        Ok(())
    }

    fn own_snapshot(&self, s: fmi2FMUstate) -> Result<*mut Core<M>, String> {
        if s.is_null() {
            return Err("the FMU state is NULL".into());
        }
        if !self.snapshots.contains(&(s as usize)) {
            return Err(
                "the FMU state was not created by this instance (or was already freed)".into(),
            );
        }
        Ok(s.cast::<Core<M>>())
    }

    fn store_snapshot(
        &mut self,
        core: Core<M>,
        target: *mut fmi2FMUstate,
    ) -> Result<fmi2Status, String> {
        // SAFETY: `target` was checked non-NULL by the caller and points to the host's variable.
        let existing = unsafe { *target };
        if !existing.is_null() {
            let p = self.own_snapshot(existing)?;
            // SAFETY: `p` is a live `Box<Core<M>>` of this instance (checked by `own_snapshot`).
            unsafe { *p = core };
            return Ok(fmi2OK);
        }
        let p = Box::into_raw(Box::new(core));
        self.snapshots.insert(p as usize);
        // SAFETY: see above.
        unsafe { *target = p.cast() };
        Ok(fmi2OK)
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging` after the state check.
    ///
    /// # Safety
    /// `categories` must hold `n` C strings when `n > 0`.
    unsafe fn set_logging(
        &mut self,
        on: bool,
        categories: *const fmi2String,
        n: usize,
    ) -> Result<fmi2Status, String> {
        // SAFETY: guaranteed by the caller.
        let names = unsafe { c_slice(categories, n, "categories")? };
        let mut picked = Vec::with_capacity(n);
        for &p in names {
            // SAFETY: each category is a C string (guaranteed by the caller).
            let name = unsafe { c_str(p) }.ok_or("a category name is NULL")?;
            let name = name.to_str().map_err(|_| "a category name is not UTF-8")?;
            let i = LOG_CATEGORIES
                .iter()
                .position(|(k, _)| *k == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(k, _)| *k).collect();
                    format!(
                        "unknown log category '{name}'; the categories are {}",
                        known.join(", ")
                    )
                })?;
            picked.push(i);
        }
        if picked.is_empty() {
            self.log.enabled.iter_mut().for_each(|e| *e = on);
        } else {
            for i in picked {
                self.log.enabled[i] = on;
            }
        }
        Ok(fmi2OK)
    }

    /// The checks and effect of `fmi2SetupExperiment` (and of the experiment arguments of
    /// `fmi3EnterInitializationMode`).
    fn setup(
        &mut self,
        tolerance_defined: bool,
        tolerance: f64,
        start_time: f64,
        stop_time_defined: bool,
        stop_time: f64,
    ) -> Result<fmi2Status, String> {
        if !start_time.is_finite() {
            return Err(format!("start time {start_time} is not finite"));
        }
        if tolerance_defined && !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(format!("tolerance {tolerance} must be positive and finite"));
        }
        let stop = if stop_time_defined {
            if !(stop_time.is_finite() && stop_time >= start_time) {
                return Err(format!("stop time {stop_time} must be finite and not before the start time {start_time}"));
            }
            Some(stop_time)
        } else {
            None
        };
        self.core.start_time = start_time;
        self.core.time = start_time;
        self.core.stop_time = stop;
        Ok(fmi2OK)
    }

    /// `fmi2SetReal` / `fmi3SetFloat64` after the state check: see [`set_real`].
    fn set_reals(
        &mut self,
        func: &str,
        vrs: &[fmi2ValueReference],
        vals: &[f64],
    ) -> Result<fmi2Status, String> {
        // Empty unless an input is clamped: no allocation on the usual path.
        let mut clamped = Vec::new();
        let status = self.set(vrs, vals, Kind::Real, |d: &Var, x: f64| {
            let accepted = d.accept_real(x)?;
            if let Accepted::Clamped { warning, .. } = &accepted {
                clamped.push((d.name, warning.clone()));
            }
            Ok(Value::Real(accepted.value()))
        })?;
        self.refresh_feedthrough(vrs)?;
        for (name, warning) in &clamped {
            if self.range_warned.insert(name) {
                self.log.status(fmi2Warning, &format!("{func}: {warning}"));
            }
        }
        Ok(if clamped.is_empty() {
            status
        } else {
            fmi2Warning
        })
    }

    /// `fmi2GetString` / `fmi3GetString` after the state check: the strings stay valid until
    /// the next such call on this instance.
    fn get_strings(
        &mut self,
        vrs: &[fmi2ValueReference],
        out: &mut [fmi2String],
    ) -> Result<fmi2Status, String> {
        let mut texts = vec![CString::default(); vrs.len()];
        self.get(vrs, &mut texts, Kind::String, |v| match v {
            Value::String(s) => CString::new(s.as_str()).unwrap_or_default(),
            _ => CString::default(),
        })?;
        self.strings = texts;
        for (slot, s) in out.iter_mut().zip(&self.strings) {
            *slot = s.as_ptr();
        }
        Ok(fmi2OK)
    }

    /// `fmi2DoStep` / `fmi3DoStep` after the state check: the step from `t` by `h`, or why not.
    /// On `fmi2Discard` the time stays at `t` and the machine is in [`MachineState::StepFailed`].
    fn step(&mut self, func: &str, t: f64, h: f64) -> Result<fmi2Status, String> {
        if !t.is_finite() || !h.is_finite() {
            return Err(format!(
                "communication point {t} and step {h} must be finite"
            ));
        }
        if h <= 0.0 {
            return Err(format!("the communication step size {h} must be positive"));
        }
        let expected = self.core.time;
        if (t - expected).abs() > TIME_TOLERANCE * expected.abs().max(1.0) {
            return Err(format!(
                "the communication point {t} is not the expected {expected} (the end of the last step)"
            ));
        }
        if let Some(stop) = self.core.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(format!(
                    "a step from {t} by {h} passes the stop time {stop}"
                ));
            }
        }
        let mut events = Vec::new();
        let (resources, start, core) = self.ctx_parts();
        let mut ctx = Ctx::new(resources, start, &mut events);
        let result = core.model.step(&mut core.values, t, h, &mut ctx);
        self.flush(events);
        match result {
            Ok(()) => {
                if let Some(name) = self.first_non_finite() {
                    self.core.machine = S::Error;
                    return Err(format!(
                        "the model computed a non-finite value for '{name}' in the step from {t}; the instance is in the error state (restore a saved FMU state or reset)"
                    ));
                }
                self.core.time = t + h;
                self.core.last_step_discarded = false;
                Ok(fmi2OK)
            }
            Err(StepError::Discard(msg)) => {
                self.core.machine = S::StepFailed;
                self.core.last_step_discarded = true;
                self.log.status(
                    fmi2Discard,
                    &format!("{func}: step from {t} by {h} discarded: {msg}"),
                );
                Ok(fmi2Discard)
            }
            Err(StepError::Error(msg)) => {
                self.core.machine = S::Error;
                Err(format!("step from {t} by {h} failed: {msg}"))
            }
        }
    }

    /// Into initialisation mode, at the start time.
    fn enter_init(&mut self) {
        self.core.machine = S::InitializationMode;
        self.core.time = self.core.start_time;
        self.core.dirty = true;
    }

    fn encode(&self, s: fmi2FMUstate) -> Result<Vec<u8>, String> {
        let p = self.own_snapshot(s)?;
        // SAFETY: `p` is a live snapshot of this instance.
        let core = unsafe { &*p };
        state::encode(core, &self.guid, M::INFO.state_version)
    }
}

// ---------------------------------------------------------------------------------------------
// The FMI functions. Each is `unsafe` because it receives raw pointers from the host; the
// conditions are those of the FMI 2.0 standard for the corresponding function.

/// # Safety
/// None beyond the standard: returns a static string.
pub unsafe fn get_types_platform<M: Model>() -> *const std::os::raw::c_char {
    c"default".as_ptr()
}

/// # Safety
/// None beyond the standard: returns a static string.
pub unsafe fn get_version<M: Model>() -> *const std::os::raw::c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// See [`with_instance`]; `categories` must hold `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", ALLOW_DEBUG_LOGGING, |inst| {
            inst.set_logging(logging_on != fmi2False, categories, n)
        })
    }
}

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` NULL or valid for reading.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL and, by the standard, a valid callback struct.
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            return ptr::null_mut();
        }
        // SAFETY: the standard requires NUL-terminated strings (or NULL, handled).
        let name = unsafe { c_str(instance_name) };
        let name_text = name
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let log = Logger {
            func: callbacks.logger,
            func3: None,
            env: callbacks.componentEnvironment,
            name: CString::new(name_text.clone()).unwrap_or_default(),
            enabled: vec![logging_on != fmi2False; LOG_CATEGORIES.len()],
            sink: None,
        };
        // SAFETY: the standard requires NUL-terminated strings (or NULL, handled).
        unsafe {
            instantiate_rest::<M>(
                Api::Fmi2,
                log,
                &name_text,
                fmu_type,
                fmu_guid,
                resource_location,
            )
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

/// The end of `fmi2Instantiate` and `fmi3InstantiateCoSimulation`, after the name and the
/// logger: reads the GUID (instantiation token) and the resource location, then
/// [`new_instance`]; the instance handle, or NULL.
///
/// # Safety
/// `token` and `resource_location` must be NULL or NUL-terminated.
unsafe fn instantiate_rest<M: Model>(
    api: Api,
    log: Logger,
    name_text: &str,
    fmu_type: fmi2Type,
    token: fmi2String,
    resource_location: fmi2String,
) -> fmi2Component {
    // SAFETY: the caller guarantees a NUL-terminated string (or NULL, handled).
    let guid = unsafe { c_str(token) }.map(|g| g.to_string_lossy().into_owned());
    // SAFETY: as for the token.
    let resources = unsafe { c_str(resource_location) }
        .map(|loc| resource_path(&loc.to_string_lossy()).map_err(|e| e.to_string()));
    match new_instance::<M>(api, log, name_text, fmu_type, guid.as_deref(), resources) {
        Some(inst) => Box::into_raw(inst).cast(),
        None => ptr::null_mut(),
    }
}

/// The checks and construction of `fmi2Instantiate` after its C arguments are read: the
/// instance, or `None` after logging why not. `resources` is the resource folder, or why the
/// resource location gave none. Shared by [`instantiate`], the in-process [`crate::host`] and
/// `fmi3InstantiateCoSimulation`: for [`Api::Fmi3`] the messages name
/// `fmi3InstantiateCoSimulation` and the instantiation token (the same hash as the FMI 2.0
/// GUID), and the instance is tagged as an FMI 3.0 one.
pub(crate) fn new_instance<M: Model>(
    api: Api,
    log: Logger,
    name_text: &str,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    resources: Option<Result<PathBuf, String>>,
) -> Option<Box<Instance<M>>> {
    let (func, token) = match api {
        Api::Fmi2 => ("fmi2Instantiate", "GUID"),
        Api::Fmi3 => ("fmi3InstantiateCoSimulation", "instantiation token"),
    };
    let fail = |msg: String| {
        log.status(fmi2Error, &format!("{func}: {msg}"));
        None
    };
    if name_text.is_empty() {
        return fail("the instance name is NULL or empty".into());
    }
    if fmu_type != fmi2CoSimulation {
        return fail(format!(
            "fmuType {fmu_type} requested; {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
            M::INFO.identifier
        ));
    }
    let expected = model_guid::<M>();
    match guid {
        None => return fail(format!("the {token} is NULL")),
        Some(g) if g != expected => {
            return fail(format!(
                "{token} {g} does not match this model's {expected}"
            ))
        }
        Some(_) => {}
    }
    let resources = match resources {
        None => None,
        Some(Ok(p)) => Some(p),
        Some(Err(e)) => {
            log.status(
                fmi2Warning,
                &format!("{func}: {e}; continuing without resources"),
            );
            None
        }
    };
    let mut events = Vec::new();
    // A panic in the model's instantiate is reported like its errors (the outer
    // catch_unwind has no logger to report with).
    let fresh = catch_unwind(AssertUnwindSafe(|| {
        Instance::<M>::fresh_core(resources.as_deref(), &mut events)
    }));
    let core = match fresh {
        Ok(Ok(core)) => core,
        Ok(Err(e)) => return fail(e),
        Err(payload) => return fail(format!("internal error (panic: {})", panic_text(&*payload))),
    };
    let inst = Instance {
        tag: api.tag::<M>(),
        log,
        resources,
        guid: expected,
        core,
        snapshots: HashSet::new(),
        strings: Vec::new(),
        range_warned: HashSet::new(),
        feeds: feedthrough_inputs::<M>(),
        staged: Vec::new(),
    };
    inst.flush(events);
    Some(Box::new(inst))
}

/// Frees the instance and every FMU state it handed out. Allowed in every state (also after
/// `fmi2Fatal`: a caught panic leaves memory intact, so freeing is safe and avoids a leak).
///
/// # Safety
/// `c` must be NULL or a live component of this library; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded conditions.
    unsafe { free_api::<M>(Api::Fmi2, c) }
}

/// [`free_instance`] for an instance of the given API (its tag): an instance of the other API
/// is left alone.
///
/// # Safety
/// As for [`free_instance`].
unsafe fn free_api<M: Model>(api: Api, c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let p = c.cast::<Instance<M>>();
    // SAFETY: as in `with_instance`: `c` is a live `Instance<N>` of some model N, whose
    // `#[repr(C)]` layout puts the initialised `tag: u64` at offset 0 (NULL is handled above).
    if unsafe { (*p).tag } != api.tag::<M>() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` came from `Box::into_raw` in `instantiate::<M>` and is freed once: the
        // tag is cleared first, so a second call on the same pointer returns above as long as
        // the memory was not reused.
        let mut inst = unsafe { Box::from_raw(p) };
        inst.tag = 0;
        for s in inst.snapshots.drain() {
            // SAFETY: every registered address is a live `Box<Core<M>>` made by this instance.
            drop(unsafe { Box::from_raw(s as *mut Core<M>) });
        }
        drop(inst);
    }));
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", ALLOW_SETUP, |inst| {
            inst.setup(
                tolerance_defined != fmi2False,
                tolerance,
                start_time,
                stop_time_defined != fmi2False,
                stop_time,
            )
        })
    }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2EnterInitializationMode", ALLOW_ENTER_INIT, |inst| {
            inst.enter_init();
            Ok(fmi2OK)
        })
    }
}

/// A failed model initialisation returns `fmi2Error` and stays in initialisation mode, so the
/// master can correct parameters and try again.
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { exit_initialization_mode_api::<M>(Api::Fmi2, "fmi2ExitInitializationMode", c) }
}

/// [`exit_initialization_mode`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`exit_initialization_mode`].
pub(crate) unsafe fn exit_initialization_mode_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_EXIT_INIT, |inst| {
            inst.initialize_model()?;
            inst.core.machine = S::StepComplete;
            Ok(fmi2OK)
        })
    }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { terminate_api::<M>(Api::Fmi2, "fmi2Terminate", c) }
}

/// [`terminate`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`terminate`].
pub(crate) unsafe fn terminate_api<M: Model>(api: Api, func: &str, c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_TERMINATE, |inst| {
            inst.core.machine = S::Terminated;
            Ok(fmi2OK)
        })
    }
}

/// Back to the instantiated state with every variable at its start value. FMU states handed out
/// before stay valid.
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { reset_api::<M>(Api::Fmi2, "fmi2Reset", c) }
}

/// [`reset`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`reset`].
pub(crate) unsafe fn reset_api<M: Model>(api: Api, func: &str, c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_RESET, |inst| {
            let mut events = Vec::new();
            let core = Instance::<M>::fresh_core(inst.resources.as_deref(), &mut events)?;
            inst.flush(events);
            inst.core = core;
            Ok(fmi2OK)
        })
    }
}

macro_rules! getter {
    ($fn:ident, $name:literal, $t:ty, $kind:expr, $conv:expr) => {
        /// # Safety
        /// See [`with_instance`]; `vr` and `value` must hold `nvr` elements.
        pub unsafe fn $fn<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            let conv = $conv;
            // SAFETY: forwarded conditions.
            unsafe {
                with_instance::<M>(c, $name, ALLOW_GET, |inst| {
                    let vrs = c_slice(vr, nvr, "the value-reference array")?;
                    let out = c_slice_mut(value, nvr, "the value array")?;
                    inst.get(vrs, out, $kind, conv)
                })
            }
        }
    };
}

getter!(
    get_real,
    "fmi2GetReal",
    fmi2Real,
    Kind::Real,
    |v: &Value| match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    }
);
getter!(
    get_integer,
    "fmi2GetInteger",
    fmi2Integer,
    Kind::Integer,
    |v: &Value| match v {
        Value::Integer(x) => *x,
        _ => 0,
    }
);
getter!(
    get_boolean,
    "fmi2GetBoolean",
    fmi2Boolean,
    Kind::Boolean,
    |v: &Value| match v {
        Value::Boolean(true) => fmi2True,
        _ => fmi2False,
    }
);

/// The returned strings stay valid until the next `fmi2GetString` on this instance.
///
/// # Safety
/// See [`with_instance`]; `vr` and `value` must hold `nvr` elements.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetString", ALLOW_GET, |inst| {
            let vrs = c_slice(vr, nvr, "the value-reference array")?;
            let out = c_slice_mut(value, nvr, "the value array")?;
            inst.get_strings(vrs, out)
        })
    }
}

macro_rules! setter {
    ($fn:ident, $name:literal, $t:ty, $kind:expr, $conv:expr) => {
        /// # Safety
        /// See [`with_instance`]; `vr` and `value` must hold `nvr` elements.
        pub unsafe fn $fn<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            let conv = $conv;
            // SAFETY: forwarded conditions.
            unsafe {
                with_instance::<M>(c, $name, ALLOW_SET, |inst| {
                    let vrs = c_slice(vr, nvr, "the value-reference array")?;
                    let vals = c_slice(value, nvr, "the value array")?;
                    inst.set(vrs, vals, $kind, conv)
                })
            }
        }
    };
}

/// `fmi2SetReal`. An input past its declared range is stored clamped to the range and the call
/// returns `fmi2Warning`, logged once per input and instance ([`Var::accept_real`]); a
/// non-finite value, or a parameter outside its range, is an error as for the other setters.
/// After an input that an output is direct feedthrough of ([`Var::depends_on`]), the model
/// recomputes those outputs ([`Model::feedthrough`]), so that they are read without a step.
///
/// # Safety
/// See [`with_instance`]; `vr` and `value` must hold `nvr` elements.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", ALLOW_SET, |inst| {
            let vrs = c_slice(vr, nvr, "the value-reference array")?;
            let vals = c_slice(value, nvr, "the value array")?;
            inst.set_reals("fmi2SetReal", vrs, vals)
        })
    }
}
setter!(
    set_integer,
    "fmi2SetInteger",
    fmi2Integer,
    Kind::Integer,
    |d: &Var, x: i32| { d.check_integer(x).map(|()| Value::Integer(x)) }
);
setter!(
    set_boolean,
    "fmi2SetBoolean",
    fmi2Boolean,
    Kind::Boolean,
    |_: &Var, x: i32| { Ok(Value::Boolean(x != fmi2False)) }
);
setter!(
    set_string,
    "fmi2SetString",
    fmi2String,
    Kind::String,
    |d: &Var, p: fmi2String| {
        // SAFETY: the standard requires each element to be a NUL-terminated string; NULL is
        // rejected here.
        let s =
            unsafe { c_str(p) }.ok_or_else(|| format!("the string for '{}' is NULL", d.name))?;
        let s = s
            .to_str()
            .map_err(|_| format!("the string for '{}' is not valid UTF-8", d.name))?;
        Ok(Value::String(s.to_owned()))
    }
);

/// # Safety
/// See [`with_instance`]; `state` must be NULL or point to an `fmi2FMUstate` variable.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { get_fmu_state_api::<M>(Api::Fmi2, "fmi2GetFMUstate", c, state) }
}

/// [`get_fmu_state`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`get_fmu_state`].
pub(crate) unsafe fn get_fmu_state_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            if state.is_null() {
                return Err("the FMUstate pointer is NULL".into());
            }
            let core = inst.core.clone();
            inst.store_snapshot(core, state)
        })
    }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { set_fmu_state_api::<M>(Api::Fmi2, "fmi2SetFMUstate", c, state) }
}

/// [`set_fmu_state`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`set_fmu_state`].
pub(crate) unsafe fn set_fmu_state_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            let p = inst.own_snapshot(state)?;
            // SAFETY: `p` is a live snapshot of this instance.
            inst.core = (*p).clone();
            Ok(fmi2OK)
        })
    }
}

/// # Safety
/// See [`with_instance`]; `state` must be NULL or point to an `fmi2FMUstate` variable.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe { free_fmu_state_api::<M>(Api::Fmi2, "fmi2FreeFMUstate", c, state) }
}

/// [`free_fmu_state`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`free_fmu_state`].
pub(crate) unsafe fn free_fmu_state_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            if state.is_null() {
                return Err("the FMUstate pointer is NULL".into());
            }
            let s = *state;
            if s.is_null() {
                return Ok(fmi2OK);
            }
            let p = inst.own_snapshot(s)?;
            inst.snapshots.remove(&(s as usize));
            // SAFETY: `p` was made by `Box::into_raw` here and is removed from the registry
            // before it is freed, so it is freed once.
            drop(Box::from_raw(p));
            *state = ptr::null_mut();
            Ok(fmi2OK)
        })
    }
}

/// # Safety
/// See [`with_instance`]; `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        serialized_fmu_state_size_api::<M>(Api::Fmi2, "fmi2SerializedFMUstateSize", c, state, size)
    }
}

/// [`serialized_fmu_state_size`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`serialized_fmu_state_size`].
pub(crate) unsafe fn serialized_fmu_state_size_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            if size.is_null() {
                return Err("the size pointer is NULL".into());
            }
            *size = inst.encode(state)?.len();
            Ok(fmi2OK)
        })
    }
}

/// # Safety
/// See [`with_instance`]; `bytes` must hold `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        serialize_fmu_state_api::<M>(
            Api::Fmi2,
            "fmi2SerializeFMUstate",
            c,
            state,
            bytes.cast::<u8>(),
            size,
        )
    }
}

/// [`serialize_fmu_state`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`serialize_fmu_state`].
pub(crate) unsafe fn serialize_fmu_state_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut u8,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            let encoded = inst.encode(state)?;
            if size != encoded.len() {
                return Err(format!(
                    "the buffer has {size} bytes; this state needs exactly {} (from fmi2SerializedFMUstateSize)",
                    encoded.len()
                ));
            }
            let out = c_slice_mut(bytes.cast::<u8>(), size, "the byte buffer")?;
            out.copy_from_slice(&encoded);
            Ok(fmi2OK)
        })
    }
}

/// Reads bytes from [`serialize_fmu_state`] (of any instance of this model, also of another
/// process) into a new FMU state of this instance.
///
/// # Safety
/// See [`with_instance`]; `bytes` must hold `size` bytes; `state` NULL or writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        deserialize_fmu_state_api::<M>(
            Api::Fmi2,
            "fmi2DeSerializeFMUstate",
            c,
            bytes.cast::<u8>(),
            size,
            state,
        )
    }
}

/// [`deserialize_fmu_state`] for an instance of either API, reported as `func`.
///
/// # Safety
/// As for [`deserialize_fmu_state`].
pub(crate) unsafe fn deserialize_fmu_state_api<M: Model>(
    api: Api,
    func: &str,
    c: fmi2Component,
    bytes: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(api, c, func, ALLOW_FMU_STATE, |inst| {
            if state.is_null() {
                return Err("the FMUstate pointer is NULL".into());
            }
            let data = c_slice(bytes.cast::<u8>(), size, "the byte buffer")?;
            let core: Core<M> = state::decode(data, &inst.guid, M::INFO.state_version)?;
            if !core.values.matches_declaration() {
                return Err("the serialized state does not match this model's variables".into());
            }
            if !core.time.is_finite() || matches!(core.machine, S::Fatal | S::StepInProgress) {
                return Err("the serialized state holds an impossible instance state".into());
            }
            inst.store_snapshot(core, state)
        })
    }
}

/// Not supported (`providesDirectionalDerivative` is false).
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetDirectionalDerivative", ALLOW_DIRECTIONAL, |_| {
            Err("not supported by this FMU (providesDirectionalDerivative=\"false\")".into())
        })
    }
}

/// Not supported (`canInterpolateInputs` is false).
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetRealInputDerivatives",
            ALLOW_INPUT_DERIVATIVES,
            |_| Err("not supported by this FMU (canInterpolateInputs=\"false\")".into()),
        )
    }
}

/// Not supported (`maxOutputDerivativeOrder` is 0).
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            ALLOW_OUTPUT_DERIVATIVES,
            |_| Err("not supported by this FMU (maxOutputDerivativeOrder=\"0\")".into()),
        )
    }
}

/// Relative tolerance on the communication point: hosts that compute `t = k h` instead of
/// accumulating `t += h` differ from our accumulated time by a few ulps.
const TIME_TOLERANCE: f64 = 1e-9;

/// # Safety
/// See [`with_instance`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", ALLOW_DO_STEP, |inst| {
            inst.step("fmi2DoStep", t, h)
        })
    }
}

/// Steps never run asynchronously, so there is never a step to cancel.
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded conditions. `StepInProgress` is never entered, so this always reports
    // an illegal call sequence.
    unsafe { with_instance::<M>(c, "fmi2CancelStep", ALLOW_CANCEL, |_| Ok(fmi2OK)) }
}

/// # Safety
/// See [`with_instance`]; `value` must be NULL or writable.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetStatus", ALLOW_STATUS, |inst| {
            if value.is_null() {
                return Err("the value pointer is NULL".into());
            }
            match kind {
                fmi2DoStepStatus => {
                    *value = if inst.core.last_step_discarded {
                        fmi2Discard
                    } else {
                        fmi2OK
                    };
                    Ok(fmi2OK)
                }
                _ => {
                    inst.log.status(fmi2Discard, &format!("fmi2GetStatus: status kind {kind} is not provided (no asynchronous steps)"));
                    Ok(fmi2Discard)
                }
            }
        })
    }
}

/// # Safety
/// See [`with_instance`]; `value` must be NULL or writable.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetRealStatus", ALLOW_STATUS, |inst| {
            if value.is_null() {
                return Err("the value pointer is NULL".into());
            }
            if kind == fmi2LastSuccessfulTime {
                *value = inst.core.time;
                Ok(fmi2OK)
            } else {
                inst.log.status(
                    fmi2Discard,
                    &format!("fmi2GetRealStatus: status kind {kind} is not provided"),
                );
                Ok(fmi2Discard)
            }
        })
    }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetIntegerStatus", ALLOW_STATUS, |inst| {
            inst.log.status(
                fmi2Discard,
                &format!("fmi2GetIntegerStatus: status kind {kind} is not provided"),
            );
            Ok(fmi2Discard)
        })
    }
}

/// # Safety
/// See [`with_instance`]; `value` must be NULL or writable.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetBooleanStatus", ALLOW_STATUS, |inst| {
            if value.is_null() {
                return Err("the value pointer is NULL".into());
            }
            if kind == fmi2Terminated {
                // The models never ask to end the simulation early.
                *value = fmi2False;
                Ok(fmi2OK)
            } else {
                inst.log.status(
                    fmi2Discard,
                    &format!("fmi2GetBooleanStatus: status kind {kind} is not provided"),
                );
                Ok(fmi2Discard)
            }
        })
    }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_instance::<M>(c, "fmi2GetStringStatus", ALLOW_STATUS, |inst| {
            inst.log.status(fmi2Discard, &format!("fmi2GetStringStatus: status kind {kind} is not provided (no asynchronous steps)"));
            Ok(fmi2Discard)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{DefaultExperiment, ModelInfo};
    use crate::vars::Values;

    crate::variables! {
        /// One input.
        #[allow(dead_code)] // only the declaration is needed
        pub enum A {
            /// An input.
            u = crate::Var::real(0.0).input(),
        }
    }
    crate::variables! {
        /// Two variables of other kinds.
        #[allow(dead_code)] // only the declaration is needed
        pub enum B {
            /// A string parameter.
            s = crate::Var::string("b").parameter(),
            /// A counter.
            n = crate::Var::INTEGER.output(),
        }
    }

    const INFO: ModelInfo = ModelInfo {
        identifier: "layout_a",
        name: "",
        description: "",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 0.0,
        },
        state_version: 1,
        documentation: "",
    };

    /// A model with a small state.
    #[derive(Clone, Serialize, Deserialize)]
    struct Small(u8);
    /// A model with a larger state of another shape.
    #[derive(Clone, Serialize, Deserialize)]
    struct Large(Vec<f64>, [u64; 9], String);

    macro_rules! impl_model {
        ($t:ty, $v:ty, $id:literal, $make:expr) => {
            impl Model for $t {
                type Var = $v;
                const INFO: ModelInfo = ModelInfo {
                    identifier: $id,
                    ..INFO
                };
                fn instantiate(_: &Values<$v>, _: &mut Ctx<'_>) -> Result<Self, String> {
                    Ok($make)
                }
                fn initialize(
                    &mut self,
                    _: &mut Values<$v>,
                    _: &mut Ctx<'_>,
                ) -> Result<(), String> {
                    Ok(())
                }
                fn step(
                    &mut self,
                    _: &mut Values<$v>,
                    _: f64,
                    _: f64,
                    _: &mut Ctx<'_>,
                ) -> Result<(), StepError> {
                    Ok(())
                }
            }
        };
    }
    impl_model!(Small, A, "layout_small", Small(0));
    impl_model!(
        Large,
        B,
        "layout_large",
        Large(Vec::new(), [0; 9], String::new())
    );

    /// The tag is the first field of every `Instance<M>` (`#[repr(C)]`), whatever the model: a
    /// component of another model read as this model's instance yields that model's tag, which
    /// differs, so the layer refuses it before touching anything else (see `with_instance`).
    #[test]
    fn the_tag_is_first_in_every_instance() {
        assert_eq!(std::mem::offset_of!(Instance<Small>, tag), 0);
        assert_eq!(std::mem::offset_of!(Instance<Large>, tag), 0);
        assert_ne!(tag::<Small>(), tag::<Large>());
        assert_ne!(
            std::mem::size_of::<Instance<Small>>(),
            std::mem::size_of::<Instance<Large>>()
        );
    }
}
