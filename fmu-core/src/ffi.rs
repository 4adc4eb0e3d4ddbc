//! The C ABI of FMI 2.0: types, the table of the 34 exported functions, and [`export_fmu!`].
//!
//! The shipped libraries use the layer's own `#[repr(C)]` definitions below. With the feature
//! `abi-check` (used only by `tests/abi-check`), the same names are taken from `fmi-sys`, the
//! bindgen translation of the standard's headers, and every exported function is checked at
//! compile time against the header's `fmi2<Name>TYPE` typedef. The own definitions are therefore
//! proven identical to the header without `fmi-sys` (bindgen, libclang, and its `callback_log`
//! symbol) ever reaching a shipped `.so`.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

// Only the layer's own definitions need these; with `abi-check` the types come from `fmi-sys`.
#[cfg(not(feature = "abi-check"))]
use std::os::raw::{c_char, c_int, c_uint, c_void};

#[cfg(not(feature = "abi-check"))]
mod own {
    use super::*;
    /// The instance handle the host passes to every function.
    pub type fmi2Component = *mut c_void;
    /// The host's pointer passed back to its callbacks.
    pub type fmi2ComponentEnvironment = *mut c_void;
    /// A saved FMU state handle.
    pub type fmi2FMUstate = *mut c_void;
    /// A variable's value reference.
    pub type fmi2ValueReference = c_uint;
    /// A Real value.
    pub type fmi2Real = f64;
    /// An Integer value.
    pub type fmi2Integer = c_int;
    /// A Boolean value (`fmi2True` / `fmi2False`).
    pub type fmi2Boolean = c_int;
    /// A character of an `fmi2String`.
    pub type fmi2Char = c_char;
    /// A NUL-terminated string.
    pub type fmi2String = *const fmi2Char;
    /// A byte of a serialised FMU state.
    pub type fmi2Byte = c_char;
    /// The status every function returns (`fmi2OK` ... `fmi2Pending`).
    pub type fmi2Status = c_uint;
    /// The interface type requested at instantiation.
    pub type fmi2Type = c_uint;
    /// What `fmi2Get*Status` asks for.
    pub type fmi2StatusKind = c_uint;

    /// `fmi2CallbackLogger`: variadic in C. The layer formats messages itself and passes them as
    /// the format string with `%` doubled, so the variadic part is never used.
    pub type fmi2CallbackLogger = Option<
        unsafe extern "C" fn(
            componentEnvironment: fmi2ComponentEnvironment,
            instanceName: fmi2String,
            status: fmi2Status,
            category: fmi2String,
            message: fmi2String,
            ...
        ),
    >;
    /// `allocateMemory` of the callbacks (never called by this layer).
    pub type fmi2CallbackAllocateMemory =
        Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
    /// `freeMemory` of the callbacks (never called by this layer).
    pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
    /// `stepFinished` of the callbacks (never called: steps are synchronous).
    pub type fmi2StepFinished = Option<
        unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
    >;

    /// The callbacks the host passes to `fmi2Instantiate`.
    #[repr(C)]
    #[derive(Debug, Clone, Copy)]
    pub struct fmi2CallbackFunctions {
        /// The logger; required (instantiation fails without it).
        pub logger: fmi2CallbackLogger,
        /// Memory allocation; not used.
        pub allocateMemory: fmi2CallbackAllocateMemory,
        /// Memory release; not used.
        pub freeMemory: fmi2CallbackFreeMemory,
        /// Asynchronous step completion; not used.
        pub stepFinished: fmi2StepFinished,
        /// Passed back to the logger.
        pub componentEnvironment: fmi2ComponentEnvironment,
    }

    crate::__fmi2_function_table!(__fmi2_function_types);
}

/// Writes the `fmi2<Name>TYPE` typedefs from the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_function_types {
    ($( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        $(
            #[doc = concat!("The `", stringify!($ty), "` typedef of the FMI 2.0 headers.")]
            pub type $ty = Option<unsafe extern "C" fn($($arg: $argty),*) -> $ret>;
        )*
    };
}

/// Lists the function names of the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_function_names {
    ($( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        vec![$(stringify!($name)),*]
    };
}

#[cfg(not(feature = "abi-check"))]
pub use own::*;

#[cfg(feature = "abi-check")]
pub use fmi_sys::fmi2::{
    fmi2Boolean, fmi2Byte, fmi2CallbackAllocateMemory, fmi2CallbackFreeMemory,
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Char, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2StepFinished, fmi2String,
    fmi2Type, fmi2ValueReference,
};
#[cfg(feature = "abi-check")]
pub use fmi_sys::fmi2::{
    fmi2CancelStepTYPE, fmi2DeSerializeFMUstateTYPE, fmi2DoStepTYPE,
    fmi2EnterInitializationModeTYPE, fmi2ExitInitializationModeTYPE, fmi2FreeFMUstateTYPE,
    fmi2FreeInstanceTYPE, fmi2GetBooleanStatusTYPE, fmi2GetBooleanTYPE,
    fmi2GetDirectionalDerivativeTYPE, fmi2GetFMUstateTYPE, fmi2GetIntegerStatusTYPE,
    fmi2GetIntegerTYPE, fmi2GetRealOutputDerivativesTYPE, fmi2GetRealStatusTYPE, fmi2GetRealTYPE,
    fmi2GetStatusTYPE, fmi2GetStringStatusTYPE, fmi2GetStringTYPE, fmi2GetTypesPlatformTYPE,
    fmi2GetVersionTYPE, fmi2InstantiateTYPE, fmi2ResetTYPE, fmi2SerializeFMUstateTYPE,
    fmi2SerializedFMUstateSizeTYPE, fmi2SetBooleanTYPE, fmi2SetDebugLoggingTYPE,
    fmi2SetFMUstateTYPE, fmi2SetIntegerTYPE, fmi2SetRealInputDerivativesTYPE, fmi2SetRealTYPE,
    fmi2SetStringTYPE, fmi2SetupExperimentTYPE, fmi2TerminateTYPE,
};

/// `fmi2Status`: the call succeeded.
pub const fmi2OK: fmi2Status = 0;
/// `fmi2Status`: succeeded, with something to note in the log.
pub const fmi2Warning: fmi2Status = 1;
/// `fmi2Status`: the step was not taken; the instance is intact.
pub const fmi2Discard: fmi2Status = 2;
/// `fmi2Status`: the call failed; see the log.
pub const fmi2Error: fmi2Status = 3;
/// `fmi2Status`: the instance is unusable (only freeing is allowed).
pub const fmi2Fatal: fmi2Status = 4;
/// `fmi2Status`: an asynchronous step runs (never returned here).
pub const fmi2Pending: fmi2Status = 5;
/// `fmi2Type`: model exchange (not provided by these FMUs).
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2Type`: co-simulation.
pub const fmi2CoSimulation: fmi2Type = 1;
/// `fmi2StatusKind`: the status of the last `fmi2DoStep`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2StatusKind`: the text of a pending step (not provided).
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2StatusKind`: the end time of the last successful step.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2StatusKind`: whether the model asks to end the simulation.
pub const fmi2Terminated: fmi2StatusKind = 3;
/// `fmi2Boolean` true.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2Boolean` false.
pub const fmi2False: fmi2Boolean = 0;

/// The 34 functions of the FMI 2.0 common (25) and co-simulation (9) API, once: name, header
/// typedef, parameters, return type, and the implementing function in [`crate::instance`].
/// Invokes `$m!` with the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_function_table {
    ($m:ident $(, $($extra:tt)*)?) => {
        $crate::$m! { $($($extra)*)?
            fmi2GetTypesPlatform / fmi2GetTypesPlatformTYPE () -> *const ::std::os::raw::c_char => get_types_platform;
            fmi2GetVersion / fmi2GetVersionTYPE () -> *const ::std::os::raw::c_char => get_version;
            fmi2SetDebugLogging / fmi2SetDebugLoggingTYPE (c: $crate::ffi::fmi2Component, loggingOn: $crate::ffi::fmi2Boolean, nCategories: usize, categories: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status => set_debug_logging;
            fmi2Instantiate / fmi2InstantiateTYPE (instanceName: $crate::ffi::fmi2String, fmuType: $crate::ffi::fmi2Type, fmuGUID: $crate::ffi::fmi2String, fmuResourceLocation: $crate::ffi::fmi2String, functions: *const $crate::ffi::fmi2CallbackFunctions, visible: $crate::ffi::fmi2Boolean, loggingOn: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Component => instantiate;
            fmi2FreeInstance / fmi2FreeInstanceTYPE (c: $crate::ffi::fmi2Component) -> () => free_instance;
            fmi2SetupExperiment / fmi2SetupExperimentTYPE (c: $crate::ffi::fmi2Component, toleranceDefined: $crate::ffi::fmi2Boolean, tolerance: $crate::ffi::fmi2Real, startTime: $crate::ffi::fmi2Real, stopTimeDefined: $crate::ffi::fmi2Boolean, stopTime: $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => setup_experiment;
            fmi2EnterInitializationMode / fmi2EnterInitializationModeTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status => enter_initialization_mode;
            fmi2ExitInitializationMode / fmi2ExitInitializationModeTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status => exit_initialization_mode;
            fmi2Terminate / fmi2TerminateTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status => terminate;
            fmi2Reset / fmi2ResetTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status => reset;
            fmi2GetReal / fmi2GetRealTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => get_real;
            fmi2GetInteger / fmi2GetIntegerTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status => get_integer;
            fmi2GetBoolean / fmi2GetBooleanTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status => get_boolean;
            fmi2GetString / fmi2GetStringTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status => get_string;
            fmi2SetReal / fmi2SetRealTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => set_real;
            fmi2SetInteger / fmi2SetIntegerTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status => set_integer;
            fmi2SetBoolean / fmi2SetBooleanTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status => set_boolean;
            fmi2SetString / fmi2SetStringTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status => set_string;
            fmi2GetFMUstate / fmi2GetFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status => get_fmu_state;
            fmi2SetFMUstate / fmi2SetFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status => set_fmu_state;
            fmi2FreeFMUstate / fmi2FreeFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status => free_fmu_state;
            fmi2SerializedFMUstateSize / fmi2SerializedFMUstateSizeTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, size: *mut usize) -> $crate::ffi::fmi2Status => serialized_fmu_state_size;
            fmi2SerializeFMUstate / fmi2SerializeFMUstateTYPE (c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, serializedState: *mut $crate::ffi::fmi2Byte, size: usize) -> $crate::ffi::fmi2Status => serialize_fmu_state;
            fmi2DeSerializeFMUstate / fmi2DeSerializeFMUstateTYPE (c: $crate::ffi::fmi2Component, serializedState: *const $crate::ffi::fmi2Byte, size: usize, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status => deserialize_fmu_state;
            fmi2GetDirectionalDerivative / fmi2GetDirectionalDerivativeTYPE (c: $crate::ffi::fmi2Component, vUnknown_ref: *const $crate::ffi::fmi2ValueReference, nUnknown: usize, vKnown_ref: *const $crate::ffi::fmi2ValueReference, nKnown: usize, dvKnown: *const $crate::ffi::fmi2Real, dvUnknown: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => get_directional_derivative;
            fmi2SetRealInputDerivatives / fmi2SetRealInputDerivativesTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => set_real_input_derivatives;
            fmi2GetRealOutputDerivatives / fmi2GetRealOutputDerivativesTYPE (c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => get_real_output_derivatives;
            fmi2DoStep / fmi2DoStepTYPE (c: $crate::ffi::fmi2Component, currentCommunicationPoint: $crate::ffi::fmi2Real, communicationStepSize: $crate::ffi::fmi2Real, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status => do_step;
            fmi2CancelStep / fmi2CancelStepTYPE (c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status => cancel_step;
            fmi2GetStatus / fmi2GetStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Status) -> $crate::ffi::fmi2Status => get_status;
            fmi2GetRealStatus / fmi2GetRealStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status => get_real_status;
            fmi2GetIntegerStatus / fmi2GetIntegerStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status => get_integer_status;
            fmi2GetBooleanStatus / fmi2GetBooleanStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status => get_boolean_status;
            fmi2GetStringStatus / fmi2GetStringStatusTYPE (c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status => get_string_status;
        }
    };
}

/// Writes the exported functions of one model from the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_export_functions {
    ($model:ty;
     $( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        $(
            /// FMI 2.0 entry point, implemented once in `fmu_core::instance`.
            ///
            /// # Safety
            /// The caller must follow the FMI 2.0 standard for pointer arguments (valid for the
            /// lengths given); the layer checks everything it can (NULL pointers, the instance
            /// tag, the state machine, value references, values) and never unwinds.
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $argty),*) -> $ret {
                // SAFETY: the arguments are forwarded unchanged; the implementation states its
                // own conditions and checks what can be checked.
                unsafe { $crate::instance::$imp::<$model>($($arg),*) }
            }
            // Compile-time check of the exported signature against the typedef (the header's
            // typedef from `fmi-sys` under the `abi-check` feature).
            const _: $crate::ffi::$ty = Some($name);
        )*
        /// The number of FMI functions this library exports (25 common + 9 co-simulation).
        #[allow(dead_code)]
        pub const FMI2_EXPORTED_FUNCTIONS: usize = [$(stringify!($name)),*].len();
    };
}

/// Exports a [`Model`](crate::Model) as an FMI 2.0 and FMI 3.0 Co-Simulation library: writes all
/// 34 common and co-simulation functions of FMI 2.0 and every function of FMI 3.0
/// ([`crate::ffi3`]; the names differ, so one library holds both). Use once, in a `cdylib`
/// crate:
///
/// ```ignore
/// fmu_core::export_fmu!(fmu_plant::servo002::Servo002);
/// ```
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__fmi2_function_table!(__fmi2_export_functions, $model;);
        $crate::__fmi3_function_table!(__fmi3_export_functions, $model;);
    };
}

/// Names of the exported functions, in table order (for tests that inspect a library).
pub fn exported_function_names() -> Vec<&'static str> {
    crate::__fmi2_function_table!(__fmi2_function_names)
}
