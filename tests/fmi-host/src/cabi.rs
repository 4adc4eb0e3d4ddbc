//! An FMU's shared library loaded with `libloading` and driven through its exported C
//! functions, as a C master would: the host side of the reliability tests (memory, threads,
//! robustness, long runs).
//!
//! # The logger
//!
//! `fmi2CallbackLogger` is variadic in C; Rust cannot define a variadic function on stable. The
//! logger here is a non-variadic `extern "C" fn` with the five fixed parameters, transmuted to
//! the variadic pointer type, exactly as `fmu-core/tests/layer.rs` does and for the same
//! reasons: the export layer always calls it with the five fixed arguments only (the message is
//! pre-formatted, `%` doubled), and on x86-64 System V and AArch64 the fixed arguments of a
//! variadic call are passed like those of a plain call. Each instance has its own [`Sink`],
//! reached through `componentEnvironment`; there is no global state.

#![allow(unsafe_code)]
#![deny(clippy::undocumented_unsafe_blocks)]

use fmu_core::ffi::*;
use libloading::Library as DyLib;
use std::ffi::{c_void, CStr, CString};
use std::path::Path;
use std::ptr;
use std::sync::{Mutex, PoisonError};

/// The function-pointer type inside one of the layer's `Option<unsafe extern "C" fn ..>`
/// typedefs (checked against the standard's header by `tests/abi-check`).
pub trait FnPointer {
    type F: Copy;
}
impl<F: Copy> FnPointer for Option<F> {
    type F = F;
}
type Fp<T> = <T as FnPointer>::F;

macro_rules! functions {
    ($($field:ident : $sym:ident / $ty:ident),* $(,)?) => {
        /// The exported functions the hosts call, resolved once.
        #[derive(Clone, Copy)]
        pub struct Functions { $(pub $field: Fp<$ty>,)* }

        impl Functions {
            fn resolve(lib: &DyLib) -> Result<Functions, String> {
                Ok(Functions { $($field: {
                    let name = concat!(stringify!($sym), "\0");
                    // SAFETY: `$ty` is the layer's typedef of this FMI function (`Option` of
                    // the `unsafe extern "C" fn` with the header's signature), so the symbol's
                    // address is a valid value of that pointer-sized type; the library stays
                    // loaded as long as `Library` (which owns these pointers) lives.
                    let f: $ty = unsafe { lib.get::<$ty>(name.as_bytes()) }
                        .map(|s| *s)
                        .map_err(|e| format!("{}: {e}", stringify!($sym)))?;
                    f.ok_or_else(|| format!("{} resolved to NULL", stringify!($sym)))?
                },)* })
            }
        }
    };
}

functions! {
    instantiate: fmi2Instantiate / fmi2InstantiateTYPE,
    free_instance: fmi2FreeInstance / fmi2FreeInstanceTYPE,
    setup_experiment: fmi2SetupExperiment / fmi2SetupExperimentTYPE,
    enter_initialization_mode: fmi2EnterInitializationMode / fmi2EnterInitializationModeTYPE,
    exit_initialization_mode: fmi2ExitInitializationMode / fmi2ExitInitializationModeTYPE,
    terminate: fmi2Terminate / fmi2TerminateTYPE,
    reset: fmi2Reset / fmi2ResetTYPE,
    get_real: fmi2GetReal / fmi2GetRealTYPE,
    set_real: fmi2SetReal / fmi2SetRealTYPE,
    get_integer: fmi2GetInteger / fmi2GetIntegerTYPE,
    set_integer: fmi2SetInteger / fmi2SetIntegerTYPE,
    get_boolean: fmi2GetBoolean / fmi2GetBooleanTYPE,
    set_boolean: fmi2SetBoolean / fmi2SetBooleanTYPE,
    do_step: fmi2DoStep / fmi2DoStepTYPE,
    get_fmu_state: fmi2GetFMUstate / fmi2GetFMUstateTYPE,
    set_fmu_state: fmi2SetFMUstate / fmi2SetFMUstateTYPE,
    free_fmu_state: fmi2FreeFMUstate / fmi2FreeFMUstateTYPE,
    serialized_fmu_state_size: fmi2SerializedFMUstateSize / fmi2SerializedFMUstateSizeTYPE,
    serialize_fmu_state: fmi2SerializeFMUstate / fmi2SerializeFMUstateTYPE,
    deserialize_fmu_state: fmi2DeSerializeFMUstate / fmi2DeSerializeFMUstateTYPE,
    cancel_step: fmi2CancelStep / fmi2CancelStepTYPE,
}

/// A loaded FMU library.
pub struct Library {
    pub f: Functions,
    pub guid: CString,
    pub resource_uri: Option<CString>,
    /// Keeps the code behind `f` mapped; dropped last.
    _lib: DyLib,
}

impl Library {
    /// Loads `path`, the shared library of the model with `guid`.
    pub fn load(path: &Path, guid: &str, resource_uri: Option<&str>) -> Result<Library, String> {
        // SAFETY: loading runs the library's initialisers. It is one of this workspace's own
        // FMU libraries (the fmu-core export layer: Rust statics only, no constructors with
        // side effects) or the minimal C FMU of benches/call_cycle.rs (no constructors), built
        // for this platform.
        let lib = unsafe { DyLib::new(path) }.map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Library {
            f: Functions::resolve(&lib)?,
            guid: CString::new(guid).map_err(|e| e.to_string())?,
            resource_uri: resource_uri
                .map(CString::new)
                .transpose()
                .map_err(|e| e.to_string())?,
            _lib: lib,
        })
    }
}

/// Everything one instance logged: (status, category, message as printf prints it).
#[derive(Default)]
pub struct Sink(Mutex<Vec<(fmi2Status, String, String)>>);

impl Sink {
    pub fn take(&self) -> Vec<(fmi2Status, String, String)> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

type FixedLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);
type VariadicLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

/// Records one message in the `Sink` behind `env`. Never unwinds (it is called from C).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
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
                String::new()
            } else {
                // SAFETY: the layer passes NUL-terminated strings that outlive the call.
                unsafe { CStr::from_ptr(p) }
                    .to_string_lossy()
                    .replace("%%", "%")
            }
        };
        // SAFETY: `env` is the `Sink` an `Instance` passed as componentEnvironment; it is boxed
        // in that `Instance` and outlives the FMU instance (freed in `Instance::drop` first).
        let sink = unsafe { &*(env as *const Sink) };
        sink.0.lock().unwrap_or_else(PoisonError::into_inner).push((
            status,
            text(category),
            text(message),
        ));
    });
}

fn logger() -> fmi2CallbackLogger {
    // SAFETY: see the module documentation: the layer never passes variadic arguments, and the
    // fixed ones are passed identically to a non-variadic callee on these targets.
    Some(unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(record as FixedLogger) })
}

/// One FMU instance; freed on drop.
pub struct Instance<'l> {
    pub lib: &'l Library,
    pub c: fmi2Component,
    pub sink: Box<Sink>,
    _callbacks: Box<fmi2CallbackFunctions>,
    _name: CString,
}

// SAFETY: an instance is used by one thread at a time (it is moved, never shared: all methods
// take `&mut self`); the layer keeps no thread-local or global state, and the sink is a Mutex.
unsafe impl Send for Instance<'_> {}

/// `Err` with the status and the instance's messages when a call did not return fmi2OK.
pub fn ok(what: &str, status: fmi2Status, inst: &Instance<'_>) -> Result<(), String> {
    if status == fmi2OK {
        Ok(())
    } else {
        Err(format!("{what} returned {status}: {:?}", inst.sink.take()))
    }
}

impl<'l> Instance<'l> {
    pub fn new(lib: &'l Library, name: &str) -> Result<Instance<'l>, String> {
        let sink = Box::<Sink>::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const Sink as *mut c_void,
        });
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let uri = lib
            .resource_uri
            .as_ref()
            .map_or(ptr::null(), |u| u.as_ptr());
        // SAFETY: every string is NUL-terminated and outlives the call (the layer copies what it
        // keeps); `callbacks` and the sink it points to are boxed in the `Instance` and outlive
        // the FMU instance.
        let c = unsafe {
            (lib.f.instantiate)(
                cname.as_ptr(),
                fmi2CoSimulation,
                lib.guid.as_ptr(),
                uri,
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {:?}", sink.take()));
        }
        Ok(Instance {
            lib,
            c,
            sink,
            _callbacks: callbacks,
            _name: cname,
        })
    }

    // All calls below: SAFETY: `self.c` is a live instance of `self.lib`, used from one thread
    // at a time (`&mut self`); every pointer passed points to as many valid elements as the
    // length passed with it, and out-pointers are writable.

    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        let (defined, stop) = stop.map_or((fmi2False, 0.0), |s| (fmi2True, s));
        // SAFETY: see above.
        unsafe { (self.lib.f.setup_experiment)(self.c, fmi2False, 0.0, start, defined, stop) }
    }
    pub fn enter_init(&mut self) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.enter_initialization_mode)(self.c) }
    }
    pub fn exit_init(&mut self) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.exit_initialization_mode)(self.c) }
    }
    pub fn terminate(&mut self) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.terminate)(self.c) }
    }
    pub fn reset(&mut self) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.reset)(self.c) }
    }
    pub fn cancel_step(&mut self) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.cancel_step)(self.c) }
    }
    /// setup(0, no stop) + enter + exit.
    pub fn init(&mut self) -> Result<(), String> {
        let st = self.setup(0.0, None);
        ok("fmi2SetupExperiment", st, self)?;
        let st = self.enter_init();
        ok("fmi2EnterInitializationMode", st, self)?;
        let st = self.exit_init();
        ok("fmi2ExitInitializationMode", st, self)
    }
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: see above.
        unsafe { (self.lib.f.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: see above.
        unsafe { (self.lib.f.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: see above.
        unsafe { (self.lib.f.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_integers(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: see above.
        unsafe { (self.lib.f.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: see above.
        unsafe { (self.lib.f.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: see above.
        unsafe { (self.lib.f.do_step)(self.c, t, h, fmi2True) }
    }
    pub fn get_state(&mut self, state: &mut State) -> fmi2Status {
        // SAFETY: see above; `state.0` is NULL (a new state) or one of this instance's.
        unsafe { (self.lib.f.get_fmu_state)(self.c, &mut state.0) }
    }
    pub fn set_state(&mut self, state: &State) -> fmi2Status {
        // SAFETY: see above; the layer checks that `state.0` is one of this instance's (in its
        // registry) before it reads it.
        unsafe { (self.lib.f.set_fmu_state)(self.c, state.0) }
    }
    pub fn free_state(&mut self, state: &mut State) -> fmi2Status {
        // SAFETY: see above; the layer checks that `state.0` is NULL or one of this instance's.
        unsafe { (self.lib.f.free_fmu_state)(self.c, &mut state.0) }
    }
    pub fn serialize(&mut self, state: &State) -> Result<Vec<u8>, String> {
        let mut n = 0usize;
        // SAFETY: see above; the layer checks `state.0` against its registry.
        let st = unsafe { (self.lib.f.serialized_fmu_state_size)(self.c, state.0, &mut n) };
        ok("fmi2SerializedFMUstateSize", st, self)?;
        let mut buf = vec![0u8; n];
        // SAFETY: see above; `buf` holds exactly `n` writable bytes.
        let st = unsafe {
            (self.lib.f.serialize_fmu_state)(self.c, state.0, buf.as_mut_ptr().cast(), buf.len())
        };
        ok("fmi2SerializeFMUstate", st, self)?;
        Ok(buf)
    }
    pub fn deserialize(&mut self, bytes: &[u8], state: &mut State) -> fmi2Status {
        // SAFETY: see above; `bytes` is a valid slice of `bytes.len()` bytes.
        unsafe {
            (self.lib.f.deserialize_fmu_state)(
                self.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut state.0,
            )
        }
    }
}

/// An FMU state handle, opaque to the host: NULL until `get_state` / `deserialize` fill it.
/// The instance frees the states it still holds when it is freed.
#[derive(Debug)]
pub struct State(fmi2FMUstate);

impl State {
    pub fn null() -> State {
        State(ptr::null_mut())
    }
    pub fn is_null(&self) -> bool {
        self.0.is_null()
    }
}

impl Default for State {
    fn default() -> Self {
        State::null()
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: `self.c` is live and freed once, here; the layer frees the FMU states it
        // still holds; the sink and callbacks are dropped after this.
        unsafe { (self.lib.f.free_instance)(self.c) };
    }
}
