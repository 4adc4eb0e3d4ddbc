//! The FMI 3.0 Co-Simulation functions, over the same [`crate::instance::Instance`] as the FMI 2.0 ones.
//!
//! An FMI 3.0 instance is an [`crate::instance::Instance`] made by `fmi3InstantiateCoSimulation`, with the FMI
//! 3.0 tag and the host's `logMessage`. Everything else is shared with FMI 2.0: the values, the
//! model, the value checks, the FMU states and their serialised format (a state serialised
//! through one API deserialises through the other). The FMI 3.0 states map onto
//! [`crate::instance::MachineState`]:
//!
//! | FMI 3.0 | here |
//! |---|---|
//! | Instantiated | `Instantiated` |
//! | Initialization Mode | `InitializationMode` |
//! | Step Mode | `StepComplete`; after an `fmi3DoStep` that returned `fmi3Discard`, `StepFailed` (only get, FMU state, terminate, reset and free are allowed there, as in FMI 2.0) |
//! | Terminated | `Terminated` |
//! | (after `fmi3Error` from the model) | `Error` |
//! | (after `fmi3Fatal`) | `Fatal` |
//!
//! Event Mode, Configuration Mode, Clock Activation Mode and Intermediate Update Mode are never
//! entered: the capability flags say so (`hasEventMode="false"`, no structural parameters, no
//! clocks, `providesIntermediateUpdate="false"`), and the functions of those modes log "not
//! supported" and return `fmi3Error`.
//!
//! Value references are the FMI 2.0 ones (the declaration's position); FMI 3.0 requires an
//! independent variable, `time`, which gets the next free value reference
//! ([`crate::instance::fmi3::time_value_reference`]) and reads as the current communication point.

use super::*;
use crate::ffi3::*;

/// The value reference of the independent variable `time` of the FMI 3.0 description: one past
/// the last declared variable, so that every declared variable keeps its FMI 2.0 number.
pub fn time_value_reference(decls: &[Var]) -> u32 {
    decls.len() as u32
}

fn time_vr<M: Model>() -> u32 {
    time_value_reference(decls::<M>())
}

/// Every variable of these FMUs is a scalar: one value per value reference.
fn check_scalar_count(n_vr: usize, n_values: usize) -> Result<(), String> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(format!(
            "nValues is {n_values} but {n_vr} value references were given; every variable of \
             this FMU is a scalar (one value each)"
        ))
    }
}

/// Why a value reference cannot be read or written as `type_name`, a type no variable of
/// these FMUs has (Float32, the 8-, 16- and 64-bit and unsigned integers, Binary, Clock).
fn wrong_type<M: Model>(vrs: &[fmi3ValueReference], type_name: &str) -> Result<(), String> {
    let Some(&vr) = vrs.first() else {
        return Ok(());
    };
    if vr == time_vr::<M>() {
        return Err(format!(
            "value reference {vr} is the independent variable 'time' (Float64), not {type_name}"
        ));
    }
    match decls::<M>().get(vr as usize) {
        None => Err(format!("unknown value reference {vr}")),
        Some(d) => Err(format!(
            "value reference {vr} ('{}') is a {} variable, not {type_name} (this FMU has no \
             {type_name} variables)",
            d.name,
            fmi3_type_name(d.kind)
        )),
    }
}

/// The FMI 3.0 type element of a declared kind.
pub fn fmi3_type_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

fn real_of(v: &Value) -> f64 {
    match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    }
}

fn refuse_time<M: Model>(vrs: &[fmi3ValueReference]) -> Result<(), String> {
    let time = time_vr::<M>();
    if vrs.contains(&time) {
        return Err(format!(
            "value reference {time} is the independent variable 'time'; it cannot be set"
        ));
    }
    Ok(())
}

/// # Safety
/// None beyond the standard: returns a static string.
pub unsafe fn get_version<M: Model>() -> *const std::os::raw::c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// See [`with_instance`]; `categories` must hold `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(
            Api::Fmi3,
            c,
            "fmi3SetDebugLogging",
            ALLOW_DEBUG_LOGGING,
            |inst| inst.set_logging(logging_on, categories, n),
        )
    }
}

/// A logger for a function that makes no instance (to say why not).
fn bare_logger(
    name: &str,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    logging_on: bool,
) -> Logger {
    Logger {
        func: None,
        func3: log_message,
        env,
        name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
        enabled: vec![logging_on; LOG_CATEGORIES.len()],
        sink: None,
    }
}

/// `fmi3InstantiateCoSimulation`: checks as `fmi2Instantiate` does (name, instantiation token,
/// resources), and refuses what these FMUs do not provide: `eventModeUsed` (no event mode) and
/// required intermediate variables (no intermediate update). `earlyReturnAllowed` is accepted:
/// these FMUs never return early. A NULL `logMessage` is allowed (nothing is logged).
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the standard requires NUL-terminated strings (or NULL, handled).
        let name = unsafe { c_str(instance_name) };
        let name_text = name
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let log = bare_logger(&name_text, instance_environment, log_message, logging_on);
        let func = "fmi3InstantiateCoSimulation";
        if event_mode_used {
            log.status(
                fmi2Error,
                &format!(
                    "{func}: eventModeUsed is true, but {} has no event mode (hasEventMode=\"false\")",
                    M::INFO.identifier
                ),
            );
            return ptr::null_mut();
        }
        if n_required_intermediate_variables > 0 {
            log.status(
                fmi2Error,
                &format!(
                    "{func}: {n_required_intermediate_variables} required intermediate variables \
                     given, but this FMU provides no intermediate update \
                     (providesIntermediateUpdate=\"false\")"
                ),
            );
            return ptr::null_mut();
        }
        // SAFETY: the standard requires NUL-terminated strings (or NULL, handled).
        unsafe {
            instantiate_rest::<M>(
                Api::Fmi3,
                log,
                &name_text,
                fmi2CoSimulation,
                instantiation_token,
                resource_path,
            )
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

fn refuse_instantiation<M: Model>(
    func: &str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    what: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the standard requires a NUL-terminated string (or NULL, handled).
        let name = unsafe { c_str(instance_name) }
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        bare_logger(&name, env, log_message, false).status(
            fmi2Error,
            &format!(
                "{func}: {} is a co-simulation FMU only; {what} is not provided",
                M::INFO.identifier
            ),
        );
    }));
    ptr::null_mut()
}

/// Not provided: logs why and returns NULL.
///
/// # Safety
/// `instance_name` must be NULL or NUL-terminated; `log_message` NULL or a valid logger.
pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_instantiation::<M>(
        "fmi3InstantiateModelExchange",
        instance_name,
        instance_environment,
        log_message,
        "Model Exchange",
    )
}

/// Not provided: logs why and returns NULL.
///
/// # Safety
/// `instance_name` must be NULL or NUL-terminated; `log_message` NULL or a valid logger.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_instantiation::<M>(
        "fmi3InstantiateScheduledExecution",
        instance_name,
        instance_environment,
        log_message,
        "Scheduled Execution",
    )
}

/// # Safety
/// `c` must be NULL or a live instance of this library; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    // SAFETY: forwarded conditions.
    unsafe { free_api::<M>(Api::Fmi3, c) }
}

/// `fmi3EnterInitializationMode`: the experiment (as `fmi2SetupExperiment` checks it), then
/// initialisation mode.
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(
            Api::Fmi3,
            c,
            "fmi3EnterInitializationMode",
            ALLOW_ENTER_INIT,
            |inst| {
                inst.setup(
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )?;
                inst.enter_init();
                Ok(fmi3OK)
            },
        )
    }
}

/// Into step mode directly (no event mode). A failed model initialisation returns `fmi3Error`
/// and stays in initialisation mode.
///
/// # Safety
/// See [`with_instance`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { exit_initialization_mode_api::<M>(Api::Fmi3, "fmi3ExitInitializationMode", c) }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { terminate_api::<M>(Api::Fmi3, "fmi3Terminate", c) }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { reset_api::<M>(Api::Fmi3, "fmi3Reset", c) }
}

/// The part every FMI 3.0 get and set function shares: the state check, `nValues` against the
/// value references, the value-reference array; then `body` on the instance and the value
/// references (it makes the value array itself, of its own type and mutability).
///
/// # Safety
/// See [`with_instance`]; `vr` must hold `nvr` elements.
unsafe fn with_values<M: Model>(
    c: fmi3Instance,
    func: &str,
    allowed: Allowed,
    vr: *const fmi3ValueReference,
    nvr: usize,
    n_values: usize,
    body: impl FnOnce(&mut Instance<M>, &[fmi3ValueReference]) -> Result<fmi3Status, String>,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(Api::Fmi3, c, func, allowed, |inst| {
            check_scalar_count(nvr, n_values)?;
            let vrs = c_slice(vr, nvr, "the value-reference array")?;
            body(inst, vrs)
        })
    }
}

/// The get and set functions of the types these FMUs have: one C signature per type, the same
/// but for the value type, each over [`with_values`]. `get` functions fill a `*mut` value
/// array, `set` functions read a `*const` one; the body is given the instance, the value
/// references and the values; a setter's `as` type is how its values are read (the C type
/// itself when not given).
macro_rules! value_access {
    (@ptr get $t:ty) => { *mut $t };
    (@ptr set $t:ty) => { *const $t };
    (@allowed get) => { ALLOW_GET };
    (@allowed set) => { ALLOW_SET };
    (@slice get $values:expr, $n:expr) => { c_slice_mut($values, $n, "the value array") };
    (@slice set $values:expr, $n:expr) => { c_slice($values, $n, "the value array") };
    ($(#[doc = $doc:literal])* $mode:ident $fn:ident, $name:literal, $t:ty $(as $raw:ty)?,
     |$inst:ident, $vrs:ident, $vals:ident| $body:expr) => {
        $(#[doc = $doc])*
        ///
        /// # Safety
        /// See [`with_instance`]; `vr` must hold `nvr` and `values` `n_values` elements.
        pub unsafe fn $fn<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: value_access!(@ptr $mode $t),
            n_values: usize,
        ) -> fmi3Status {
            let allowed = value_access!(@allowed $mode);
            // SAFETY: forwarded conditions.
            unsafe {
                with_values::<M>(c, $name, allowed, vr, nvr, n_values, |$inst, $vrs| {
                    let $vals = value_access!(@slice $mode values$(.cast::<$raw>())?, nvr)?;
                    $body
                })
            }
        }
    };
}

value_access!(
    /// `fmi3GetFloat64`: the declared Float64 variables, and `time` ([`crate::instance::fmi3::time_value_reference`]).
    get get_float64,
    "fmi3GetFloat64",
    fmi3Float64,
    |inst, vrs, out| {
        let time = time_vr::<M>();
        if !vrs.contains(&time) {
            return inst.get(vrs, out, Kind::Real, real_of);
        }
        for &r in vrs.iter().filter(|&&r| r != time) {
            Instance::<M>::check_refs(&[r], Kind::Real)?;
        }
        for (slot, &r) in out.iter_mut().zip(vrs) {
            if r == time {
                *slot = inst.core.time;
            } else {
                inst.get(&[r], std::slice::from_mut(slot), Kind::Real, real_of)?;
            }
        }
        Ok(fmi3OK)
    }
);

value_access!(get get_int32, "fmi3GetInt32", fmi3Int32, |inst, vrs, out| {
    inst.get(vrs, out, Kind::Integer, |v| match v {
        Value::Integer(x) => *x,
        _ => 0,
    })
});

value_access!(get get_boolean, "fmi3GetBoolean", fmi3Boolean, |inst, vrs, out| {
    inst.get(vrs, out, Kind::Boolean, |v| matches!(v, Value::Boolean(true)))
});

value_access!(
    /// The returned strings stay valid until the next `fmi3GetString` on this instance.
    get get_string,
    "fmi3GetString",
    fmi3String,
    |inst, vrs, out| inst.get_strings(vrs, out)
);

value_access!(
    /// `fmi3SetFloat64`: as `fmi2SetReal` (range clamping of inputs with a warning, rejection of
    /// NaN, rollback, feedthrough); `time` cannot be set.
    set set_float64,
    "fmi3SetFloat64",
    fmi3Float64,
    |inst, vrs, vals| {
        refuse_time::<M>(vrs)?;
        inst.set_reals("fmi3SetFloat64", vrs, vals)
    }
);

value_access!(set set_int32, "fmi3SetInt32", fmi3Int32, |inst, vrs, vals| {
    inst.set(vrs, vals, Kind::Integer, |d: &Var, x: i32| {
        d.check_integer(x).map(|()| Value::Integer(x))
    })
});

value_access!(
    /// The values are read as bytes (any non-zero byte is true), so that a host's `bool` other
    /// than 0 or 1 is never read as a Rust `bool`.
    set set_boolean,
    "fmi3SetBoolean",
    fmi3Boolean as u8,
    |inst, vrs, vals| inst.set(vrs, vals, Kind::Boolean, |_: &Var, x: u8| {
        Ok(Value::Boolean(x != 0))
    })
);

/// # Safety
/// See [`with_instance`]; `vr` must hold `nvr` and `values` `n_values` elements, each NULL or
/// a NUL-terminated string.
pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    let conv = |d: &Var, p: fmi3String| {
        // SAFETY: the standard requires each element to be a NUL-terminated string; NULL is
        // rejected here.
        let s =
            unsafe { c_str(p) }.ok_or_else(|| format!("the string for '{}' is NULL", d.name))?;
        let s = s
            .to_str()
            .map_err(|_| format!("the string for '{}' is not valid UTF-8", d.name))?;
        Ok(Value::String(s.to_owned()))
    };
    // SAFETY: forwarded conditions.
    unsafe {
        with_values::<M>(
            c,
            "fmi3SetString",
            ALLOW_SET,
            vr,
            nvr,
            n_values,
            |inst, vrs| {
                let vals = c_slice(values, nvr, "the value array")?;
                inst.set(vrs, vals, Kind::String, conv)
            },
        )
    }
}

/// Get and set of the types no variable of these FMUs has: an empty call succeeds, any value
/// reference is refused with its actual type.
macro_rules! no_such_type {
    ($fn:ident, $name:literal, $allowed:expr, $type_name:literal, ($($arg:ident : $t:ty),*)) => {
        #[doc = concat!("`", $name, "`: no variable of these FMUs is of this type.")]
        ///
        /// # Safety
        /// See [`with_instance`]; `vr` must hold `nvr` elements.
        pub unsafe fn $fn<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize
            $(, $arg: $t)*
        ) -> fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded conditions.
            unsafe {
                with_api::<M>(Api::Fmi3, c, $name, $allowed, |_| {
                    let vrs = c_slice(vr, nvr, "the value-reference array")?;
                    wrong_type::<M>(vrs, $type_name)?;
                    Ok(fmi3OK)
                })
            }
        }
    };
    ($($type_name:literal, $t:ty: $get:ident $get_name:literal, $set:ident $set_name:literal;)*) => {
        $(
            no_such_type!($get, $get_name, ALLOW_GET, $type_name, (values: *mut $t, n_values: usize));
            no_such_type!($set, $set_name, ALLOW_SET, $type_name, (values: *const $t, n_values: usize));
        )*
    };
}

no_such_type! {
    "Float32", fmi3Float32: get_float32 "fmi3GetFloat32", set_float32 "fmi3SetFloat32";
    "Int8", fmi3Int8: get_int8 "fmi3GetInt8", set_int8 "fmi3SetInt8";
    "UInt8", fmi3UInt8: get_uint8 "fmi3GetUInt8", set_uint8 "fmi3SetUInt8";
    "Int16", fmi3Int16: get_int16 "fmi3GetInt16", set_int16 "fmi3SetInt16";
    "UInt16", fmi3UInt16: get_uint16 "fmi3GetUInt16", set_uint16 "fmi3SetUInt16";
    "UInt32", fmi3UInt32: get_uint32 "fmi3GetUInt32", set_uint32 "fmi3SetUInt32";
    "Int64", fmi3Int64: get_int64 "fmi3GetInt64", set_int64 "fmi3SetInt64";
    "UInt64", fmi3UInt64: get_uint64 "fmi3GetUInt64", set_uint64 "fmi3SetUInt64";
}
no_such_type!(get_binary, "fmi3GetBinary", ALLOW_GET, "Binary", (value_sizes: *mut usize, values: *mut fmi3Binary, n_values: usize));
no_such_type!(set_binary, "fmi3SetBinary", ALLOW_SET, "Binary", (value_sizes: *const usize, values: *const fmi3Binary, n_values: usize));
no_such_type!(get_clock, "fmi3GetClock", ALLOW_GET, "Clock", (values: *mut fmi3Clock));
no_such_type!(set_clock, "fmi3SetClock", ALLOW_SET, "Clock", (values: *const fmi3Clock));

/// # Safety
/// See [`with_instance`]; `state` must be NULL or point to an `fmi3FMUState` variable.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { get_fmu_state_api::<M>(Api::Fmi3, "fmi3GetFMUState", c, state) }
}

/// # Safety
/// See [`with_instance`].
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { set_fmu_state_api::<M>(Api::Fmi3, "fmi3SetFMUState", c, state) }
}

/// # Safety
/// See [`with_instance`]; `state` must be NULL or point to an `fmi3FMUState` variable.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe { free_fmu_state_api::<M>(Api::Fmi3, "fmi3FreeFMUState", c, state) }
}

/// # Safety
/// See [`with_instance`]; `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        serialized_fmu_state_size_api::<M>(Api::Fmi3, "fmi3SerializedFMUStateSize", c, state, size)
    }
}

/// The same versioned bytes as `fmi2SerializeFMUstate` ([`crate::state`]).
///
/// # Safety
/// See [`with_instance`]; `bytes` must hold `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        serialize_fmu_state_api::<M>(Api::Fmi3, "fmi3SerializeFMUState", c, state, bytes, size)
    }
}

/// # Safety
/// See [`with_instance`]; `bytes` must hold `size` bytes; `state` NULL or writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        deserialize_fmu_state_api::<M>(Api::Fmi3, "fmi3DeserializeFMUState", c, bytes, size, state)
    }
}

/// `fmi3DoStep`: the same checks and step as `fmi2DoStep`. `eventHandlingNeeded`,
/// `terminateSimulation` and `earlyReturn` are always false (no event mode, the models never
/// ask to stop, no early return); `lastSuccessfulTime` is the time reached: `t + h`, or `t`
/// after `fmi3Discard` (the step is not taken) or an error. NULL output pointers are skipped.
///
/// # Safety
/// See [`with_instance`]; each output pointer must be NULL or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded conditions.
    unsafe {
        with_api::<M>(Api::Fmi3, c, "fmi3DoStep", ALLOW_DO_STEP, |inst| {
            for flag in [event_handling_needed, terminate_simulation, early_return] {
                if !flag.is_null() {
                    *flag = false;
                }
            }
            let result = inst.step("fmi3DoStep", t, h);
            if !last_successful_time.is_null() {
                *last_successful_time = inst.core.time;
            }
            result
        })
    }
}

/// The functions of what these FMUs do not provide: each logs "not supported" with the
/// capability that says so and returns `fmi3Error` (an illegal call sequence after a fatal
/// error).
macro_rules! unsupported {
    ($fn:ident, $name:literal, $allowed:expr, $why:literal, ($($arg:ident : $t:ty),*)) => {
        #[doc = concat!("`", $name, "`: not supported (", $why, ").")]
        ///
        /// # Safety
        /// See [`with_instance`].
        #[allow(clippy::too_many_arguments)]
        pub unsafe fn $fn<M: Model>(c: fmi3Instance $(, $arg: $t)*) -> fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded conditions; no other argument is read.
            unsafe {
                with_api::<M>(Api::Fmi3, c, $name, $allowed, |_| {
                    Err(concat!("not supported by this FMU: ", $why).into())
                })
            }
        }
    };
    ($allowed:expr, $why:literal: $($fn:ident $name:literal ($($arg:ident : $t:ty),*);)*) => {
        $(unsupported!($fn, $name, $allowed, $why, ($($arg: $t),*));)*
    };
}

unsupported! {
    ALLOW_ALIVE, "it has no event mode (hasEventMode=\"false\")":
    enter_event_mode "fmi3EnterEventMode" ();
    update_discrete_states "fmi3UpdateDiscreteStates" (
        discrete_states_need_update: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean,
        nominals_changed: *mut fmi3Boolean, values_changed: *mut fmi3Boolean,
        next_event_time_defined: *mut fmi3Boolean, next_event_time: *mut fmi3Float64
    );
}
unsupported! {
    ALLOW_ALIVE, "it has no event mode (hasEventMode=\"false\"); fmi3ExitInitializationMode enters step mode":
    enter_step_mode "fmi3EnterStepMode" ();
}
unsupported! {
    ALLOW_ALIVE, "providesPerElementDependencies=\"false\"; the dependencies are in the ModelStructure":
    get_number_of_variable_dependencies "fmi3GetNumberOfVariableDependencies" (
        value_reference: fmi3ValueReference, n_dependencies: *mut usize
    );
    get_variable_dependencies "fmi3GetVariableDependencies" (
        dependent: fmi3ValueReference, element_indices_of_dependent: *mut usize,
        independents: *mut fmi3ValueReference, element_indices_of_independents: *mut usize,
        dependency_kinds: *mut fmi3DependencyKind, n_dependencies: usize
    );
}
/// `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`: the same C signature.
macro_rules! unsupported_derivative {
    ($fn:ident, $name:literal, $why:literal) => {
        unsupported! {
            ALLOW_DIRECTIONAL, $why:
            $fn $name (
                unknowns: *const fmi3ValueReference, n_unknowns: usize,
                knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64,
                n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize
            );
        }
    };
}

unsupported_derivative!(
    get_directional_derivative,
    "fmi3GetDirectionalDerivative",
    "providesDirectionalDerivatives=\"false\""
);
unsupported_derivative!(
    get_adjoint_derivative,
    "fmi3GetAdjointDerivative",
    "providesAdjointDerivatives=\"false\""
);
unsupported! {
    ALLOW_ALIVE, "it has no structural parameters":
    enter_configuration_mode "fmi3EnterConfigurationMode" ();
    exit_configuration_mode "fmi3ExitConfigurationMode" ();
}
unsupported! {
    ALLOW_ALIVE, "it has no clocks":
    get_interval_decimal "fmi3GetIntervalDecimal" (
        vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier
    );
    get_interval_fraction "fmi3GetIntervalFraction" (
        vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier
    );
    get_shift_decimal "fmi3GetShiftDecimal" (
        vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64
    );
    get_shift_fraction "fmi3GetShiftFraction" (
        vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64
    );
    set_interval_decimal "fmi3SetIntervalDecimal" (
        vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64
    );
    set_interval_fraction "fmi3SetIntervalFraction" (
        vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64
    );
    set_shift_decimal "fmi3SetShiftDecimal" (
        vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64
    );
    set_shift_fraction "fmi3SetShiftFraction" (
        vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64
    );
}
unsupported! {
    ALLOW_ALIVE, "providesEvaluateDiscreteStates=\"false\"":
    evaluate_discrete_states "fmi3EvaluateDiscreteStates" ();
}
unsupported! {
    ALLOW_ALIVE, "it is a co-simulation FMU only (no Model Exchange)":
    enter_continuous_time_mode "fmi3EnterContinuousTimeMode" ();
    completed_integrator_step "fmi3CompletedIntegratorStep" (
        no_set_prior: fmi3Boolean, enter_event_mode: *mut fmi3Boolean,
        terminate_simulation: *mut fmi3Boolean
    );
    set_time "fmi3SetTime" (time: fmi3Float64);
    set_continuous_states "fmi3SetContinuousStates" (states: *const fmi3Float64, n_states: usize);
    get_continuous_state_derivatives "fmi3GetContinuousStateDerivatives" (
        derivatives: *mut fmi3Float64, n_states: usize
    );
    get_event_indicators "fmi3GetEventIndicators" (
        indicators: *mut fmi3Float64, n_indicators: usize
    );
    get_continuous_states "fmi3GetContinuousStates" (states: *mut fmi3Float64, n_states: usize);
    get_nominals_of_continuous_states "fmi3GetNominalsOfContinuousStates" (
        nominals: *mut fmi3Float64, n_states: usize
    );
    get_number_of_event_indicators "fmi3GetNumberOfEventIndicators" (n_indicators: *mut usize);
    get_number_of_continuous_states "fmi3GetNumberOfContinuousStates" (n_states: *mut usize);
}
unsupported! {
    ALLOW_OUTPUT_DERIVATIVES, "maxOutputDerivativeOrder=\"0\"":
    get_output_derivatives "fmi3GetOutputDerivatives" (
        vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32,
        values: *mut fmi3Float64, n_values: usize
    );
}
unsupported! {
    ALLOW_ALIVE, "it is a co-simulation FMU only (no Scheduled Execution)":
    activate_model_partition "fmi3ActivateModelPartition" (
        clock_reference: fmi3ValueReference, activation_time: fmi3Float64
    );
}
