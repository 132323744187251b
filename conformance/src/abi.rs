//! The C ABI as seen by an importer: statuses, the callback struct, the 34 functions.

use std::ffi::{c_char, c_void};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = u32;

pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;
pub const FATAL: i32 = 4;

pub const CO_SIMULATION: i32 = 1;
pub const MODEL_EXCHANGE: i32 = 0;

/// `fmi2StatusKind`.
pub const DO_STEP_STATUS: i32 = 0;
pub const PENDING_STATUS: i32 = 1;
pub const LAST_SUCCESSFUL_TIME: i32 = 2;
pub const TERMINATED: i32 = 3;

pub fn status_name(s: i32) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "(not an fmi2Status)",
    }
}

pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char);

/// `fmi2CallbackFunctions` with a non-variadic logger (see the crate docs).
#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, i32)>,
    pub component_environment: *mut c_void,
}

type FnC = unsafe extern "C" fn(Component) -> i32;
type FnGet<T> = unsafe extern "C" fn(Component, *const Vr, usize, *mut T) -> i32;
type FnSet<T> = unsafe extern "C" fn(Component, *const Vr, usize, *const T) -> i32;
type FnStatus<T> = unsafe extern "C" fn(Component, i32, *mut T) -> i32;

/// Every FMI 2.0 Co-Simulation function, resolved from the shared library.
#[allow(clippy::type_complexity)]
pub struct Fns {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging: unsafe extern "C" fn(Component, i32, usize, *const *const c_char) -> i32,
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        i32,
        *const c_char,
        *const c_char,
        *const Callbacks,
        i32,
        i32,
    ) -> Component,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, i32, f64, f64, i32, f64) -> i32,
    pub enter_initialization_mode: FnC,
    pub exit_initialization_mode: FnC,
    pub terminate: FnC,
    pub reset: FnC,
    pub get_real: FnGet<f64>,
    pub get_integer: FnGet<i32>,
    pub get_boolean: FnGet<i32>,
    pub get_string: FnGet<*const c_char>,
    pub set_real: FnSet<f64>,
    pub set_integer: FnSet<i32>,
    pub set_boolean: FnSet<i32>,
    pub set_string: FnSet<*const c_char>,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> i32,
    pub set_fmu_state: unsafe extern "C" fn(Component, FmuState) -> i32,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> i32,
    pub serialized_fmu_state_size: unsafe extern "C" fn(Component, FmuState, *mut usize) -> i32,
    pub serialize_fmu_state: unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> i32,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> i32,
    pub get_directional_derivative: unsafe extern "C" fn(
        Component,
        *const Vr,
        usize,
        *const Vr,
        usize,
        *const f64,
        *mut f64,
    ) -> i32,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const i32, *const f64) -> i32,
    pub get_real_output_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const i32, *mut f64) -> i32,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, i32) -> i32,
    pub cancel_step: FnC,
    pub get_status: FnStatus<i32>,
    pub get_real_status: FnStatus<f64>,
    pub get_integer_status: FnStatus<i32>,
    pub get_boolean_status: FnStatus<i32>,
    pub get_string_status: FnStatus<*const c_char>,
}

/// The 34 function names (what FMPy's FMU2Slave binds), in the order of the standard.
pub const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
