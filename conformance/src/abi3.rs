//! The FMI 3.0 C ABI as seen by an importer: the 75 functions of `fmi3Functions.h`, declared by
//! hand from `fmi3FunctionTypes.h` (FMI 3.0.2), one table entry per function.
//!
//! `fmi3Boolean` is a C `bool` (one byte): arrays of it are `u8` here, and scalar arguments are
//! passed as `u8` 0 or 1. `fmi3Status` has the numbers of `fmi2Status` ([`crate::OK`] ...), so
//! the statuses are raw `i32` as in the FMI 2.0 part.

use std::ffi::{c_char, c_void};

/// `fmi3Instance`.
pub type Instance3 = *mut c_void;
/// `fmi3FMUState`.
pub type FmuState3 = *mut c_void;

/// `void logMessage(instanceEnvironment, status, category, message)`: no instance name, no
/// varargs (unlike FMI 2.0's logger).
pub type LogMessage3 = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);
/// `fmi3IntermediateUpdateCallback`.
pub type IntermediateUpdate3 =
    unsafe extern "C" fn(*mut c_void, f64, u8, u8, u8, u8, *mut u8, *mut f64);

type I = Instance3;
type S = FmuState3;
type R = i32;
pub type FnI3 = unsafe extern "C" fn(I) -> R;
pub type Get3<T> = unsafe extern "C" fn(I, *const u32, usize, *mut T, usize) -> R;
pub type Set3<T> = unsafe extern "C" fn(I, *const u32, usize, *const T, usize) -> R;
/// The ME functions that fill or read an array of Float64 with its length.
pub type Arr3 = unsafe extern "C" fn(I, *mut f64, usize) -> R;
pub type Count3 = unsafe extern "C" fn(I, *mut usize) -> R;
/// Directional and adjoint derivatives.
pub type Derivative3 = unsafe extern "C" fn(
    I,
    *const u32,
    usize,
    *const u32,
    usize,
    *const f64,
    usize,
    *mut f64,
    usize,
) -> R;
pub type InstantiateCs3 = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    u8,
    u8,
    *const u32,
    usize,
    *mut c_void,
    Option<LogMessage3>,
    Option<IntermediateUpdate3>,
) -> I;
pub type InstantiateMe3 = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    *mut c_void,
    Option<LogMessage3>,
) -> I;
pub type InstantiateSe3 = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    *mut c_void,
    Option<LogMessage3>,
    Option<unsafe extern "C" fn(*mut c_void)>,
    Option<unsafe extern "C" fn()>,
    Option<unsafe extern "C" fn()>,
) -> I;
pub type DoStep3 = unsafe extern "C" fn(I, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> R;

/// Declares [`Fns3`] (one field per function, with its C type), [`FUNCTIONS3`] (the names, in
/// the order of `fmi3Functions.h`) and the loader that resolves every one of them.
macro_rules! fmi3_table {
    ($($field:ident: $name:literal => $ty:ty,)*) => {
        /// Every FMI 3.0 function, resolved from the shared library.
        #[allow(clippy::type_complexity)]
        pub struct Fns3 {
            $(pub $field: $ty,)*
        }

        /// The 75 function names of `fmi3Functions.h`.
        pub const FUNCTIONS3: &[&str] = &[$($name),*];

        impl Fns3 {
            /// Resolves every function; panics naming the first one `lib` does not export.
            pub fn load(lib: &libloading::Library, what: &std::path::Path) -> Fns3 {
                Fns3 {
                    $($field: {
                        // SAFETY: the symbol is declared with its FMI 3.0 signature above.
                        *unsafe { lib.get::<$ty>(concat!($name, "\0").as_bytes()) }
                            .unwrap_or_else(|e| panic!("{}: {} not exported: {e}", what.display(), $name))
                    },)*
                }
            }
        }
    };
}

fmi3_table! {
    get_version: "fmi3GetVersion" => unsafe extern "C" fn() -> *const c_char,
    set_debug_logging: "fmi3SetDebugLogging" => unsafe extern "C" fn(I, u8, usize, *const *const c_char) -> R,
    instantiate_model_exchange: "fmi3InstantiateModelExchange" => InstantiateMe3,
    instantiate_co_simulation: "fmi3InstantiateCoSimulation" => InstantiateCs3,
    instantiate_scheduled_execution: "fmi3InstantiateScheduledExecution" => InstantiateSe3,
    free_instance: "fmi3FreeInstance" => unsafe extern "C" fn(I),
    enter_initialization_mode: "fmi3EnterInitializationMode" => unsafe extern "C" fn(I, u8, f64, f64, u8, f64) -> R,
    exit_initialization_mode: "fmi3ExitInitializationMode" => FnI3,
    enter_event_mode: "fmi3EnterEventMode" => FnI3,
    terminate: "fmi3Terminate" => FnI3,
    reset: "fmi3Reset" => FnI3,
    get_float32: "fmi3GetFloat32" => Get3<f32>,
    get_float64: "fmi3GetFloat64" => Get3<f64>,
    get_int8: "fmi3GetInt8" => Get3<i8>,
    get_uint8: "fmi3GetUInt8" => Get3<u8>,
    get_int16: "fmi3GetInt16" => Get3<i16>,
    get_uint16: "fmi3GetUInt16" => Get3<u16>,
    get_int32: "fmi3GetInt32" => Get3<i32>,
    get_uint32: "fmi3GetUInt32" => Get3<u32>,
    get_int64: "fmi3GetInt64" => Get3<i64>,
    get_uint64: "fmi3GetUInt64" => Get3<u64>,
    get_boolean: "fmi3GetBoolean" => Get3<u8>,
    get_string: "fmi3GetString" => Get3<*const c_char>,
    get_binary: "fmi3GetBinary" => unsafe extern "C" fn(I, *const u32, usize, *mut usize, *mut *const u8, usize) -> R,
    get_clock: "fmi3GetClock" => unsafe extern "C" fn(I, *const u32, usize, *mut u8) -> R,
    set_float32: "fmi3SetFloat32" => Set3<f32>,
    set_float64: "fmi3SetFloat64" => Set3<f64>,
    set_int8: "fmi3SetInt8" => Set3<i8>,
    set_uint8: "fmi3SetUInt8" => Set3<u8>,
    set_int16: "fmi3SetInt16" => Set3<i16>,
    set_uint16: "fmi3SetUInt16" => Set3<u16>,
    set_int32: "fmi3SetInt32" => Set3<i32>,
    set_uint32: "fmi3SetUInt32" => Set3<u32>,
    set_int64: "fmi3SetInt64" => Set3<i64>,
    set_uint64: "fmi3SetUInt64" => Set3<u64>,
    set_boolean: "fmi3SetBoolean" => Set3<u8>,
    set_string: "fmi3SetString" => Set3<*const c_char>,
    set_binary: "fmi3SetBinary" => unsafe extern "C" fn(I, *const u32, usize, *const usize, *const *const u8, usize) -> R,
    set_clock: "fmi3SetClock" => unsafe extern "C" fn(I, *const u32, usize, *const u8) -> R,
    get_number_of_variable_dependencies: "fmi3GetNumberOfVariableDependencies" => unsafe extern "C" fn(I, u32, *mut usize) -> R,
    get_variable_dependencies: "fmi3GetVariableDependencies" => unsafe extern "C" fn(I, u32, *mut usize, *mut u32, *mut usize, *mut i32, usize) -> R,
    get_fmu_state: "fmi3GetFMUState" => unsafe extern "C" fn(I, *mut S) -> R,
    set_fmu_state: "fmi3SetFMUState" => unsafe extern "C" fn(I, S) -> R,
    free_fmu_state: "fmi3FreeFMUState" => unsafe extern "C" fn(I, *mut S) -> R,
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => unsafe extern "C" fn(I, S, *mut usize) -> R,
    serialize_fmu_state: "fmi3SerializeFMUState" => unsafe extern "C" fn(I, S, *mut u8, usize) -> R,
    deserialize_fmu_state: "fmi3DeserializeFMUState" => unsafe extern "C" fn(I, *const u8, usize, *mut S) -> R,
    get_directional_derivative: "fmi3GetDirectionalDerivative" => Derivative3,
    get_adjoint_derivative: "fmi3GetAdjointDerivative" => Derivative3,
    enter_configuration_mode: "fmi3EnterConfigurationMode" => FnI3,
    exit_configuration_mode: "fmi3ExitConfigurationMode" => FnI3,
    get_interval_decimal: "fmi3GetIntervalDecimal" => unsafe extern "C" fn(I, *const u32, usize, *mut f64, *mut i32) -> R,
    get_interval_fraction: "fmi3GetIntervalFraction" => unsafe extern "C" fn(I, *const u32, usize, *mut u64, *mut u64, *mut i32) -> R,
    get_shift_decimal: "fmi3GetShiftDecimal" => unsafe extern "C" fn(I, *const u32, usize, *mut f64) -> R,
    get_shift_fraction: "fmi3GetShiftFraction" => unsafe extern "C" fn(I, *const u32, usize, *mut u64, *mut u64) -> R,
    set_interval_decimal: "fmi3SetIntervalDecimal" => unsafe extern "C" fn(I, *const u32, usize, *const f64) -> R,
    set_interval_fraction: "fmi3SetIntervalFraction" => unsafe extern "C" fn(I, *const u32, usize, *const u64, *const u64) -> R,
    set_shift_decimal: "fmi3SetShiftDecimal" => unsafe extern "C" fn(I, *const u32, usize, *const f64) -> R,
    set_shift_fraction: "fmi3SetShiftFraction" => unsafe extern "C" fn(I, *const u32, usize, *const u64, *const u64) -> R,
    evaluate_discrete_states: "fmi3EvaluateDiscreteStates" => FnI3,
    update_discrete_states: "fmi3UpdateDiscreteStates" => unsafe extern "C" fn(I, *mut u8, *mut u8, *mut u8, *mut u8, *mut u8, *mut f64) -> R,
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode" => FnI3,
    completed_integrator_step: "fmi3CompletedIntegratorStep" => unsafe extern "C" fn(I, u8, *mut u8, *mut u8) -> R,
    set_time: "fmi3SetTime" => unsafe extern "C" fn(I, f64) -> R,
    set_continuous_states: "fmi3SetContinuousStates" => unsafe extern "C" fn(I, *const f64, usize) -> R,
    get_continuous_state_derivatives: "fmi3GetContinuousStateDerivatives" => Arr3,
    get_event_indicators: "fmi3GetEventIndicators" => Arr3,
    get_continuous_states: "fmi3GetContinuousStates" => Arr3,
    get_nominals_of_continuous_states: "fmi3GetNominalsOfContinuousStates" => Arr3,
    get_number_of_event_indicators: "fmi3GetNumberOfEventIndicators" => Count3,
    get_number_of_continuous_states: "fmi3GetNumberOfContinuousStates" => Count3,
    enter_step_mode: "fmi3EnterStepMode" => FnI3,
    get_output_derivatives: "fmi3GetOutputDerivatives" => unsafe extern "C" fn(I, *const u32, usize, *const i32, *mut f64, usize) -> R,
    do_step: "fmi3DoStep" => DoStep3,
    activate_model_partition: "fmi3ActivateModelPartition" => unsafe extern "C" fn(I, u32, f64) -> R,
}

pub fn status_name3(s: i32) -> &'static str {
    match s {
        0 => "fmi3OK",
        1 => "fmi3Warning",
        2 => "fmi3Discard",
        3 => "fmi3Error",
        4 => "fmi3Fatal",
        _ => "(not an fmi3Status)",
    }
}
