//! The C ABI of FMI 3.0 Co-Simulation: types, the table of every exported `fmi3*` function,
//! and the export macro that [`export_fmu!`](crate::export_fmu) invokes beside the FMI 2.0 one.
//!
//! As for FMI 2.0 ([`crate::ffi`]), the shipped libraries use the layer's own `#[repr(C)]`-level
//! definitions below; with the feature `abi-check` (only `tests/abi-check`) the names come from
//! `fmi-sys` (feature `fmi3`, the bindgen translation of `fmi3Functions.h`), and every exported
//! function is checked at compile time against the header's `fmi3<Name>TYPE` typedef.
//!
//! The names of FMI 3.0 and FMI 2.0 functions differ (`fmi3DoStep`, `fmi2DoStep`), so one
//! library exports both APIs. An instance made by `fmi3InstantiateCoSimulation` carries an FMI
//! 3.0 tag: the FMI 2.0 functions refuse it, and the FMI 3.0 functions refuse an FMI 2.0
//! instance ([`crate::instance`]).

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

#[cfg(not(feature = "abi-check"))]
use std::os::raw::{c_char, c_uint, c_void};

#[cfg(not(feature = "abi-check"))]
mod own {
    use super::*;
    /// The instance handle the host passes to every function.
    pub type fmi3Instance = *mut c_void;
    /// The host's pointer passed back to its callbacks.
    pub type fmi3InstanceEnvironment = *mut c_void;
    /// A saved FMU state handle.
    pub type fmi3FMUState = *mut c_void;
    /// A variable's value reference.
    pub type fmi3ValueReference = u32;
    /// A Float32 value.
    pub type fmi3Float32 = f32;
    /// A Float64 value.
    pub type fmi3Float64 = f64;
    /// An Int8 value.
    pub type fmi3Int8 = i8;
    /// A UInt8 value.
    pub type fmi3UInt8 = u8;
    /// An Int16 value.
    pub type fmi3Int16 = i16;
    /// A UInt16 value.
    pub type fmi3UInt16 = u16;
    /// An Int32 value.
    pub type fmi3Int32 = i32;
    /// A UInt32 value.
    pub type fmi3UInt32 = u32;
    /// An Int64 value.
    pub type fmi3Int64 = i64;
    /// A UInt64 value.
    pub type fmi3UInt64 = u64;
    /// A Boolean value: C99 `bool`.
    pub type fmi3Boolean = bool;
    /// A character of an `fmi3String`.
    pub type fmi3Char = c_char;
    /// A NUL-terminated UTF-8 string.
    pub type fmi3String = *const fmi3Char;
    /// A byte (serialised FMU states, binaries).
    pub type fmi3Byte = u8;
    /// A binary value (its length is passed separately).
    pub type fmi3Binary = *const fmi3Byte;
    /// A clock value: C99 `bool`.
    pub type fmi3Clock = bool;
    /// The status every function returns (`fmi3OK` ... `fmi3Fatal`).
    pub type fmi3Status = c_uint;
    /// The kind of a variable dependency.
    pub type fmi3DependencyKind = c_uint;
    /// The qualifier of a clock interval.
    pub type fmi3IntervalQualifier = c_uint;

    /// The host's logger: not variadic in FMI 3.0 (the message is a finished string).
    pub type fmi3LogMessageCallback = Option<
        unsafe extern "C" fn(
            instanceEnvironment: fmi3InstanceEnvironment,
            status: fmi3Status,
            category: fmi3String,
            message: fmi3String,
        ),
    >;
    /// Clock update callback of scheduled execution (never called).
    pub type fmi3ClockUpdateCallback =
        Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
    /// Intermediate update callback of co-simulation (never called: no intermediate update).
    pub type fmi3IntermediateUpdateCallback = Option<
        unsafe extern "C" fn(
            instanceEnvironment: fmi3InstanceEnvironment,
            intermediateUpdateTime: fmi3Float64,
            intermediateVariableSetRequested: fmi3Boolean,
            intermediateVariableGetAllowed: fmi3Boolean,
            intermediateStepFinished: fmi3Boolean,
            canReturnEarly: fmi3Boolean,
            earlyReturnRequested: *mut fmi3Boolean,
            earlyReturnTime: *mut fmi3Float64,
        ),
    >;
    /// Preemption lock of scheduled execution (never called).
    pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
    /// Preemption unlock of scheduled execution (never called).
    pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

    crate::__fmi3_function_table!(__fmi3_function_types);
}

#[cfg(not(feature = "abi-check"))]
pub use own::*;

#[cfg(feature = "abi-check")]
pub use fmi_sys::fmi3::*;

/// `fmi3Status`: the call succeeded.
pub const fmi3OK: fmi3Status = 0;
/// `fmi3Status`: succeeded, with something to note in the log.
pub const fmi3Warning: fmi3Status = 1;
/// `fmi3Status`: the step was not taken; the instance is intact.
pub const fmi3Discard: fmi3Status = 2;
/// `fmi3Status`: the call failed; see the log.
pub const fmi3Error: fmi3Status = 3;
/// `fmi3Status`: the instance is unusable (only freeing is allowed).
pub const fmi3Fatal: fmi3Status = 4;

/// Writes the `fmi3<Name>TYPE` typedefs from the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_function_types {
    ($( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        $(
            #[doc = concat!("The `", stringify!($ty), "` typedef of the FMI 3.0 headers.")]
            pub type $ty = Option<unsafe extern "C" fn($($arg: $argty),*) -> $ret>;
        )*
    };
}

/// Lists the function names of the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_function_names {
    ($( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        vec![$(stringify!($name)),*]
    };
}

/// Every function of `fmi3Functions.h` (common, Model Exchange, Co-Simulation and Scheduled
/// Execution): name, header typedef, parameters, return type, and the implementing function in
/// `crate::instance::fmi3`. All are exported, because hosts bind the whole set when they load a
/// library; what these co-simulation FMUs do not support logs why and returns `fmi3Error`.
/// Invokes `$m!` with the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_function_table {
    ($m:ident $(, $($extra:tt)*)?) => {
        $crate::$m! { $($($extra)*)?
            fmi3GetVersion / fmi3GetVersionTYPE () -> *const ::std::os::raw::c_char => get_version;
            fmi3SetDebugLogging / fmi3SetDebugLoggingTYPE (instance: $crate::ffi3::fmi3Instance, loggingOn: $crate::ffi3::fmi3Boolean, nCategories: usize, categories: *const $crate::ffi3::fmi3String) -> $crate::ffi3::fmi3Status => set_debug_logging;
            fmi3InstantiateModelExchange / fmi3InstantiateModelExchangeTYPE (instanceName: $crate::ffi3::fmi3String, instantiationToken: $crate::ffi3::fmi3String, resourcePath: $crate::ffi3::fmi3String, visible: $crate::ffi3::fmi3Boolean, loggingOn: $crate::ffi3::fmi3Boolean, instanceEnvironment: $crate::ffi3::fmi3InstanceEnvironment, logMessage: $crate::ffi3::fmi3LogMessageCallback) -> $crate::ffi3::fmi3Instance => instantiate_model_exchange;
            fmi3InstantiateCoSimulation / fmi3InstantiateCoSimulationTYPE (instanceName: $crate::ffi3::fmi3String, instantiationToken: $crate::ffi3::fmi3String, resourcePath: $crate::ffi3::fmi3String, visible: $crate::ffi3::fmi3Boolean, loggingOn: $crate::ffi3::fmi3Boolean, eventModeUsed: $crate::ffi3::fmi3Boolean, earlyReturnAllowed: $crate::ffi3::fmi3Boolean, requiredIntermediateVariables: *const $crate::ffi3::fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: $crate::ffi3::fmi3InstanceEnvironment, logMessage: $crate::ffi3::fmi3LogMessageCallback, intermediateUpdate: $crate::ffi3::fmi3IntermediateUpdateCallback) -> $crate::ffi3::fmi3Instance => instantiate_co_simulation;
            fmi3InstantiateScheduledExecution / fmi3InstantiateScheduledExecutionTYPE (instanceName: $crate::ffi3::fmi3String, instantiationToken: $crate::ffi3::fmi3String, resourcePath: $crate::ffi3::fmi3String, visible: $crate::ffi3::fmi3Boolean, loggingOn: $crate::ffi3::fmi3Boolean, instanceEnvironment: $crate::ffi3::fmi3InstanceEnvironment, logMessage: $crate::ffi3::fmi3LogMessageCallback, clockUpdate: $crate::ffi3::fmi3ClockUpdateCallback, lockPreemption: $crate::ffi3::fmi3LockPreemptionCallback, unlockPreemption: $crate::ffi3::fmi3UnlockPreemptionCallback) -> $crate::ffi3::fmi3Instance => instantiate_scheduled_execution;
            fmi3FreeInstance / fmi3FreeInstanceTYPE (instance: $crate::ffi3::fmi3Instance) -> () => free_instance;
            fmi3EnterInitializationMode / fmi3EnterInitializationModeTYPE (instance: $crate::ffi3::fmi3Instance, toleranceDefined: $crate::ffi3::fmi3Boolean, tolerance: $crate::ffi3::fmi3Float64, startTime: $crate::ffi3::fmi3Float64, stopTimeDefined: $crate::ffi3::fmi3Boolean, stopTime: $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => enter_initialization_mode;
            fmi3ExitInitializationMode / fmi3ExitInitializationModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => exit_initialization_mode;
            fmi3EnterEventMode / fmi3EnterEventModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => enter_event_mode;
            fmi3Terminate / fmi3TerminateTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => terminate;
            fmi3Reset / fmi3ResetTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => reset;
            fmi3GetFloat32 / fmi3GetFloat32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Float32, nValues: usize) -> $crate::ffi3::fmi3Status => get_float32;
            fmi3GetFloat64 / fmi3GetFloat64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Float64, nValues: usize) -> $crate::ffi3::fmi3Status => get_float64;
            fmi3GetInt8 / fmi3GetInt8TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Int8, nValues: usize) -> $crate::ffi3::fmi3Status => get_int8;
            fmi3GetUInt8 / fmi3GetUInt8TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3UInt8, nValues: usize) -> $crate::ffi3::fmi3Status => get_uint8;
            fmi3GetInt16 / fmi3GetInt16TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Int16, nValues: usize) -> $crate::ffi3::fmi3Status => get_int16;
            fmi3GetUInt16 / fmi3GetUInt16TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3UInt16, nValues: usize) -> $crate::ffi3::fmi3Status => get_uint16;
            fmi3GetInt32 / fmi3GetInt32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Int32, nValues: usize) -> $crate::ffi3::fmi3Status => get_int32;
            fmi3GetUInt32 / fmi3GetUInt32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3UInt32, nValues: usize) -> $crate::ffi3::fmi3Status => get_uint32;
            fmi3GetInt64 / fmi3GetInt64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Int64, nValues: usize) -> $crate::ffi3::fmi3Status => get_int64;
            fmi3GetUInt64 / fmi3GetUInt64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3UInt64, nValues: usize) -> $crate::ffi3::fmi3Status => get_uint64;
            fmi3GetBoolean / fmi3GetBooleanTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Boolean, nValues: usize) -> $crate::ffi3::fmi3Status => get_boolean;
            fmi3GetString / fmi3GetStringTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3String, nValues: usize) -> $crate::ffi3::fmi3Status => get_string;
            fmi3GetBinary / fmi3GetBinaryTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, valueSizes: *mut usize, values: *mut $crate::ffi3::fmi3Binary, nValues: usize) -> $crate::ffi3::fmi3Status => get_binary;
            fmi3GetClock / fmi3GetClockTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi3::fmi3Clock) -> $crate::ffi3::fmi3Status => get_clock;
            fmi3SetFloat32 / fmi3SetFloat32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Float32, nValues: usize) -> $crate::ffi3::fmi3Status => set_float32;
            fmi3SetFloat64 / fmi3SetFloat64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Float64, nValues: usize) -> $crate::ffi3::fmi3Status => set_float64;
            fmi3SetInt8 / fmi3SetInt8TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Int8, nValues: usize) -> $crate::ffi3::fmi3Status => set_int8;
            fmi3SetUInt8 / fmi3SetUInt8TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3UInt8, nValues: usize) -> $crate::ffi3::fmi3Status => set_uint8;
            fmi3SetInt16 / fmi3SetInt16TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Int16, nValues: usize) -> $crate::ffi3::fmi3Status => set_int16;
            fmi3SetUInt16 / fmi3SetUInt16TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3UInt16, nValues: usize) -> $crate::ffi3::fmi3Status => set_uint16;
            fmi3SetInt32 / fmi3SetInt32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Int32, nValues: usize) -> $crate::ffi3::fmi3Status => set_int32;
            fmi3SetUInt32 / fmi3SetUInt32TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3UInt32, nValues: usize) -> $crate::ffi3::fmi3Status => set_uint32;
            fmi3SetInt64 / fmi3SetInt64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Int64, nValues: usize) -> $crate::ffi3::fmi3Status => set_int64;
            fmi3SetUInt64 / fmi3SetUInt64TYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3UInt64, nValues: usize) -> $crate::ffi3::fmi3Status => set_uint64;
            fmi3SetBoolean / fmi3SetBooleanTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Boolean, nValues: usize) -> $crate::ffi3::fmi3Status => set_boolean;
            fmi3SetString / fmi3SetStringTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3String, nValues: usize) -> $crate::ffi3::fmi3Status => set_string;
            fmi3SetBinary / fmi3SetBinaryTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, valueSizes: *const usize, values: *const $crate::ffi3::fmi3Binary, nValues: usize) -> $crate::ffi3::fmi3Status => set_binary;
            fmi3SetClock / fmi3SetClockTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi3::fmi3Clock) -> $crate::ffi3::fmi3Status => set_clock;
            fmi3GetNumberOfVariableDependencies / fmi3GetNumberOfVariableDependenciesTYPE (instance: $crate::ffi3::fmi3Instance, valueReference: $crate::ffi3::fmi3ValueReference, nDependencies: *mut usize) -> $crate::ffi3::fmi3Status => get_number_of_variable_dependencies;
            fmi3GetVariableDependencies / fmi3GetVariableDependenciesTYPE (instance: $crate::ffi3::fmi3Instance, dependent: $crate::ffi3::fmi3ValueReference, elementIndicesOfDependent: *mut usize, independents: *mut $crate::ffi3::fmi3ValueReference, elementIndicesOfIndependents: *mut usize, dependencyKinds: *mut $crate::ffi3::fmi3DependencyKind, nDependencies: usize) -> $crate::ffi3::fmi3Status => get_variable_dependencies;
            fmi3GetFMUState / fmi3GetFMUStateTYPE (instance: $crate::ffi3::fmi3Instance, FMUState: *mut $crate::ffi3::fmi3FMUState) -> $crate::ffi3::fmi3Status => get_fmu_state;
            fmi3SetFMUState / fmi3SetFMUStateTYPE (instance: $crate::ffi3::fmi3Instance, FMUState: $crate::ffi3::fmi3FMUState) -> $crate::ffi3::fmi3Status => set_fmu_state;
            fmi3FreeFMUState / fmi3FreeFMUStateTYPE (instance: $crate::ffi3::fmi3Instance, FMUState: *mut $crate::ffi3::fmi3FMUState) -> $crate::ffi3::fmi3Status => free_fmu_state;
            fmi3SerializedFMUStateSize / fmi3SerializedFMUStateSizeTYPE (instance: $crate::ffi3::fmi3Instance, FMUState: $crate::ffi3::fmi3FMUState, size: *mut usize) -> $crate::ffi3::fmi3Status => serialized_fmu_state_size;
            fmi3SerializeFMUState / fmi3SerializeFMUStateTYPE (instance: $crate::ffi3::fmi3Instance, FMUState: $crate::ffi3::fmi3FMUState, serializedState: *mut $crate::ffi3::fmi3Byte, size: usize) -> $crate::ffi3::fmi3Status => serialize_fmu_state;
            fmi3DeserializeFMUState / fmi3DeserializeFMUStateTYPE (instance: $crate::ffi3::fmi3Instance, serializedState: *const $crate::ffi3::fmi3Byte, size: usize, FMUState: *mut $crate::ffi3::fmi3FMUState) -> $crate::ffi3::fmi3Status => deserialize_fmu_state;
            fmi3GetDirectionalDerivative / fmi3GetDirectionalDerivativeTYPE (instance: $crate::ffi3::fmi3Instance, unknowns: *const $crate::ffi3::fmi3ValueReference, nUnknowns: usize, knowns: *const $crate::ffi3::fmi3ValueReference, nKnowns: usize, seed: *const $crate::ffi3::fmi3Float64, nSeed: usize, sensitivity: *mut $crate::ffi3::fmi3Float64, nSensitivity: usize) -> $crate::ffi3::fmi3Status => get_directional_derivative;
            fmi3GetAdjointDerivative / fmi3GetAdjointDerivativeTYPE (instance: $crate::ffi3::fmi3Instance, unknowns: *const $crate::ffi3::fmi3ValueReference, nUnknowns: usize, knowns: *const $crate::ffi3::fmi3ValueReference, nKnowns: usize, seed: *const $crate::ffi3::fmi3Float64, nSeed: usize, sensitivity: *mut $crate::ffi3::fmi3Float64, nSensitivity: usize) -> $crate::ffi3::fmi3Status => get_adjoint_derivative;
            fmi3EnterConfigurationMode / fmi3EnterConfigurationModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => enter_configuration_mode;
            fmi3ExitConfigurationMode / fmi3ExitConfigurationModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => exit_configuration_mode;
            fmi3GetIntervalDecimal / fmi3GetIntervalDecimalTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, intervals: *mut $crate::ffi3::fmi3Float64, qualifiers: *mut $crate::ffi3::fmi3IntervalQualifier) -> $crate::ffi3::fmi3Status => get_interval_decimal;
            fmi3GetIntervalFraction / fmi3GetIntervalFractionTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, counters: *mut $crate::ffi3::fmi3UInt64, resolutions: *mut $crate::ffi3::fmi3UInt64, qualifiers: *mut $crate::ffi3::fmi3IntervalQualifier) -> $crate::ffi3::fmi3Status => get_interval_fraction;
            fmi3GetShiftDecimal / fmi3GetShiftDecimalTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, shifts: *mut $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => get_shift_decimal;
            fmi3GetShiftFraction / fmi3GetShiftFractionTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, counters: *mut $crate::ffi3::fmi3UInt64, resolutions: *mut $crate::ffi3::fmi3UInt64) -> $crate::ffi3::fmi3Status => get_shift_fraction;
            fmi3SetIntervalDecimal / fmi3SetIntervalDecimalTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, intervals: *const $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => set_interval_decimal;
            fmi3SetIntervalFraction / fmi3SetIntervalFractionTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, counters: *const $crate::ffi3::fmi3UInt64, resolutions: *const $crate::ffi3::fmi3UInt64) -> $crate::ffi3::fmi3Status => set_interval_fraction;
            fmi3SetShiftDecimal / fmi3SetShiftDecimalTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, shifts: *const $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => set_shift_decimal;
            fmi3SetShiftFraction / fmi3SetShiftFractionTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, counters: *const $crate::ffi3::fmi3UInt64, resolutions: *const $crate::ffi3::fmi3UInt64) -> $crate::ffi3::fmi3Status => set_shift_fraction;
            fmi3EvaluateDiscreteStates / fmi3EvaluateDiscreteStatesTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => evaluate_discrete_states;
            fmi3UpdateDiscreteStates / fmi3UpdateDiscreteStatesTYPE (instance: $crate::ffi3::fmi3Instance, discreteStatesNeedUpdate: *mut $crate::ffi3::fmi3Boolean, terminateSimulation: *mut $crate::ffi3::fmi3Boolean, nominalsOfContinuousStatesChanged: *mut $crate::ffi3::fmi3Boolean, valuesOfContinuousStatesChanged: *mut $crate::ffi3::fmi3Boolean, nextEventTimeDefined: *mut $crate::ffi3::fmi3Boolean, nextEventTime: *mut $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => update_discrete_states;
            fmi3EnterContinuousTimeMode / fmi3EnterContinuousTimeModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => enter_continuous_time_mode;
            fmi3CompletedIntegratorStep / fmi3CompletedIntegratorStepTYPE (instance: $crate::ffi3::fmi3Instance, noSetFMUStatePriorToCurrentPoint: $crate::ffi3::fmi3Boolean, enterEventMode: *mut $crate::ffi3::fmi3Boolean, terminateSimulation: *mut $crate::ffi3::fmi3Boolean) -> $crate::ffi3::fmi3Status => completed_integrator_step;
            fmi3SetTime / fmi3SetTimeTYPE (instance: $crate::ffi3::fmi3Instance, time: $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => set_time;
            fmi3SetContinuousStates / fmi3SetContinuousStatesTYPE (instance: $crate::ffi3::fmi3Instance, continuousStates: *const $crate::ffi3::fmi3Float64, nContinuousStates: usize) -> $crate::ffi3::fmi3Status => set_continuous_states;
            fmi3GetContinuousStateDerivatives / fmi3GetContinuousStateDerivativesTYPE (instance: $crate::ffi3::fmi3Instance, derivatives: *mut $crate::ffi3::fmi3Float64, nContinuousStates: usize) -> $crate::ffi3::fmi3Status => get_continuous_state_derivatives;
            fmi3GetEventIndicators / fmi3GetEventIndicatorsTYPE (instance: $crate::ffi3::fmi3Instance, eventIndicators: *mut $crate::ffi3::fmi3Float64, nEventIndicators: usize) -> $crate::ffi3::fmi3Status => get_event_indicators;
            fmi3GetContinuousStates / fmi3GetContinuousStatesTYPE (instance: $crate::ffi3::fmi3Instance, continuousStates: *mut $crate::ffi3::fmi3Float64, nContinuousStates: usize) -> $crate::ffi3::fmi3Status => get_continuous_states;
            fmi3GetNominalsOfContinuousStates / fmi3GetNominalsOfContinuousStatesTYPE (instance: $crate::ffi3::fmi3Instance, nominals: *mut $crate::ffi3::fmi3Float64, nContinuousStates: usize) -> $crate::ffi3::fmi3Status => get_nominals_of_continuous_states;
            fmi3GetNumberOfEventIndicators / fmi3GetNumberOfEventIndicatorsTYPE (instance: $crate::ffi3::fmi3Instance, nEventIndicators: *mut usize) -> $crate::ffi3::fmi3Status => get_number_of_event_indicators;
            fmi3GetNumberOfContinuousStates / fmi3GetNumberOfContinuousStatesTYPE (instance: $crate::ffi3::fmi3Instance, nContinuousStates: *mut usize) -> $crate::ffi3::fmi3Status => get_number_of_continuous_states;
            fmi3EnterStepMode / fmi3EnterStepModeTYPE (instance: $crate::ffi3::fmi3Instance) -> $crate::ffi3::fmi3Status => enter_step_mode;
            fmi3GetOutputDerivatives / fmi3GetOutputDerivativesTYPE (instance: $crate::ffi3::fmi3Instance, valueReferences: *const $crate::ffi3::fmi3ValueReference, nValueReferences: usize, orders: *const $crate::ffi3::fmi3Int32, values: *mut $crate::ffi3::fmi3Float64, nValues: usize) -> $crate::ffi3::fmi3Status => get_output_derivatives;
            fmi3DoStep / fmi3DoStepTYPE (instance: $crate::ffi3::fmi3Instance, currentCommunicationPoint: $crate::ffi3::fmi3Float64, communicationStepSize: $crate::ffi3::fmi3Float64, noSetFMUStatePriorToCurrentPoint: $crate::ffi3::fmi3Boolean, eventHandlingNeeded: *mut $crate::ffi3::fmi3Boolean, terminateSimulation: *mut $crate::ffi3::fmi3Boolean, earlyReturn: *mut $crate::ffi3::fmi3Boolean, lastSuccessfulTime: *mut $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => do_step;
            fmi3ActivateModelPartition / fmi3ActivateModelPartitionTYPE (instance: $crate::ffi3::fmi3Instance, clockReference: $crate::ffi3::fmi3ValueReference, activationTime: $crate::ffi3::fmi3Float64) -> $crate::ffi3::fmi3Status => activate_model_partition;
        }
    };
}

/// Writes the exported FMI 3.0 functions of one model from the table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_export_functions {
    ($model:ty;
     $( $name:ident / $ty:ident ( $($arg:ident : $argty:ty),* ) -> $ret:ty => $imp:ident; )*) => {
        $(
            /// FMI 3.0 entry point, implemented once in `fmu_core::instance::fmi3`.
            ///
            /// # Safety
            /// The caller must follow the FMI 3.0 standard for pointer arguments (valid for the
            /// lengths given); the layer checks everything it can (NULL pointers, the instance
            /// tag, the state machine, value references, values) and never unwinds.
            #[no_mangle]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn $name($($arg: $argty),*) -> $ret {
                // SAFETY: the arguments are forwarded unchanged; the implementation states its
                // own conditions and checks what can be checked.
                unsafe { $crate::instance::fmi3::$imp::<$model>($($arg),*) }
            }
            // Compile-time check of the exported signature against the typedef (the header's
            // typedef from `fmi-sys` under the `abi-check` feature).
            const _: $crate::ffi3::$ty = Some($name);
        )*
        /// The number of FMI 3.0 functions this library exports (every one of `fmi3Functions.h`).
        #[allow(dead_code)]
        pub const FMI3_EXPORTED_FUNCTIONS: usize = [$(stringify!($name)),*].len();
    };
}

/// Names of the exported FMI 3.0 functions, in table order (for tests that inspect a library).
pub fn exported_function_names() -> Vec<&'static str> {
    crate::__fmi3_function_table!(__fmi3_function_names)
}
