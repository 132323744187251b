//! This file is only a table: the `#[no_mangle]` `fmi3*` symbols of one model, one entry per
//! function of `fmi3Functions.h` (75), each forwarding to [`crate::fmi3::ffi`].
//! [`export_fmu!`](crate::export_fmu) invokes this beside the `fmi2*` set.

/// Exports every FMI 3.0 function for `$model` (use [`export_fmu!`](crate::export_fmu), which
/// invokes this).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3 {
    ($model:ty) => {
        const _: () = {
            use std::os::raw::c_char;
            use $crate::fmi3::ffi::{self, reasons};
            use $crate::fmi3::instance::allowed;
            use $crate::fmi3::types::*;
            use $crate::vars::VarType;
            type M = $model;
            type Vr = fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                ffi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                ffi::set_debug_logging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                ffi::instantiate_other::<M>(
                    "fmi3InstantiateModelExchange",
                    "ModelExchange",
                    name,
                    env,
                    log,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required: *const Vr,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                ffi::instantiate_co_simulation::<M>(
                    name,
                    token,
                    res,
                    visible,
                    logging_on,
                    event_mode_used,
                    early_return_allowed,
                    required,
                    n_required,
                    env,
                    log,
                    update,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3PreemptionCallback,
                _unlock: fmi3PreemptionCallback,
            ) -> fmi3Instance {
                ffi::instantiate_other::<M>(
                    "fmi3InstantiateScheduledExecution",
                    "ScheduledExecution",
                    name,
                    env,
                    log,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                ffi::free_instance::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_def: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_def: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                ffi::enter_initialization_mode::<M>(c, tol_def, tol, start, stop_def, stop)
            }
            #[no_mangle]
            pub extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                ffi::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3EnterEventMode", reasons::EVENT_MODE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                ffi::terminate::<M>(c)
            }
            #[no_mangle]
            pub extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                ffi::reset::<M>(c)
            }

            // ---- get and set: the three types the models use --------------------------------
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *mut fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                ffi::get_values::<M, f64>(c, "fmi3GetFloat64", VarType::Real, vr, n, v, nv, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *mut fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                ffi::get_values::<M, i32>(c, "fmi3GetInt32", VarType::Integer, vr, n, v, nv, |x| {
                    x as i32
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *mut fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                ffi::get_values::<M, u8>(c, "fmi3GetBoolean", VarType::Boolean, vr, n, v, nv, |x| {
                    (x != 0.0) as u8
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *const fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                ffi::set_values::<M, f64>(c, "fmi3SetFloat64", VarType::Real, vr, n, v, nv, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *const fmi3Int32,
                nv: usize,
            ) -> fmi3Status {
                ffi::set_values::<M, i32>(c, "fmi3SetInt32", VarType::Integer, vr, n, v, nv, |x| {
                    x as f64
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                v: *const fmi3Boolean,
                nv: usize,
            ) -> fmi3Status {
                ffi::set_values::<M, u8>(c, "fmi3SetBoolean", VarType::Boolean, vr, n, v, nv, |x| {
                    if x != 0 {
                        1.0
                    } else {
                        0.0
                    }
                })
            }

            // ---- get and set of the types the models have no variables of -------------------
            $crate::__export_fmi3_absent_get_set!(
                M,
                (fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32"),
                (fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8"),
                (fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8"),
                (fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16"),
                (fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16"),
                (fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32"),
                (fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64"),
                (fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64"),
                (fmi3GetString, fmi3SetString, fmi3String, "String")
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _sizes: *mut usize,
                _v: *mut fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(c, "fmi3GetBinary", "Binary", ffi::get_or_set(true), vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _sizes: *const usize,
                _v: *const fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(c, "fmi3SetBinary", "Binary", ffi::get_or_set(false), vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _v: *mut fmi3Clock,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(c, "fmi3GetClock", "Clock", allowed::CLOCK, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _v: *const fmi3Clock,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(c, "fmi3SetClock", "Clock", allowed::CLOCK, vr, n)
            }

            // ---- dependencies, FMU states, derivatives ---------------------------------------
            #[no_mangle]
            pub extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: Vr,
                _n: *mut usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3GetNumberOfVariableDependencies",
                    reasons::DEPENDENCIES,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: Vr,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut Vr,
                _element_indices_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3GetVariableDependencies", reasons::DEPENDENCIES)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                ffi::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
                ffi::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                ffi::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                ffi::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                b: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                ffi::serialize_fmu_state::<M>(c, s, b, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                b: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                ffi::deserialize_fmu_state::<M>(c, b, size, s)
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _unknowns: *const Vr,
                _n_unknowns: usize,
                _knowns: *const Vr,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                ffi::derivative::<M>(c, "fmi3GetDirectionalDerivative", reasons::DIRECTIONAL)
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _unknowns: *const Vr,
                _n_unknowns: usize,
                _knowns: *const Vr,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                ffi::derivative::<M>(c, "fmi3GetAdjointDerivative", reasons::ADJOINT)
            }

            // ---- configuration mode, clocks, event mode: features the FMU has not -----------
            #[no_mangle]
            pub extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3EnterConfigurationMode", reasons::CONFIGURATION)
            }
            #[no_mangle]
            pub extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3ExitConfigurationMode", reasons::CONFIGURATION)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3GetIntervalDecimal",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3GetIntervalFraction",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3GetShiftDecimal",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3GetShiftFraction",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _intervals: *const fmi3Float64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3SetIntervalDecimal",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3SetIntervalFraction",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _shifts: *const fmi3Float64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3SetShiftDecimal",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                ffi::refuse_type::<M>(
                    c,
                    "fmi3SetShiftFraction",
                    "Clock",
                    allowed::CLOCK_INTERVAL,
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3EvaluateDiscreteStates", reasons::EVENT_MODE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_changed: *mut fmi3Boolean,
                _values_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3UpdateDiscreteStates", reasons::EVENT_MODE)
            }

            // ---- Model Exchange ----------------------------------------------------------------
            #[no_mangle]
            pub extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3EnterContinuousTimeMode", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_set_prior: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3CompletedIntegratorStep", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3SetTime(c: fmi3Instance, _time: fmi3Float64) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3SetTime", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _x: *const fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3SetContinuousStates", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _dx: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3GetContinuousStateDerivatives",
                    reasons::MODEL_EXCHANGE,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                _z: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3GetEventIndicators", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                _x: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3GetContinuousStates", reasons::MODEL_EXCHANGE)
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _nominals: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3GetNominalsOfContinuousStates",
                    reasons::MODEL_EXCHANGE,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3GetNumberOfEventIndicators",
                    reasons::MODEL_EXCHANGE,
                )
            }
            #[no_mangle]
            pub extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3GetNumberOfContinuousStates",
                    reasons::MODEL_EXCHANGE,
                )
            }

            // ---- Co-Simulation ---------------------------------------------------------------
            #[no_mangle]
            pub extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                ffi::refuse_feature::<M>(c, "fmi3EnterStepMode", reasons::EVENT_MODE)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                vr: *const Vr,
                n: usize,
                _orders: *const fmi3Int32,
                _v: *mut fmi3Float64,
                nv: usize,
            ) -> fmi3Status {
                ffi::get_output_derivatives::<M>(c, vr, n, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                ffi::do_step::<M>(
                    c,
                    t,
                    h,
                    no_prior,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }

            // ---- Scheduled Execution ---------------------------------------------------------
            #[no_mangle]
            pub extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                _clock: Vr,
                _time: fmi3Float64,
            ) -> fmi3Status {
                ffi::refuse_feature::<M>(
                    c,
                    "fmi3ActivateModelPartition",
                    reasons::SCHEDULED_EXECUTION,
                )
            }
        };
    };
}

/// The get/set pairs of the types the models have no variables of (see [`__export_fmi3`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_absent_get_set {
    ($m:ty, $(($get:ident, $set:ident, $t:ty, $name:literal)),*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(
                c: $crate::fmi3::types::fmi3Instance,
                vr: *const $crate::fmi3::types::fmi3ValueReference,
                n: usize,
                _v: *mut $t,
                _nv: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                $crate::fmi3::ffi::refuse_type::<$m>(
                    c,
                    stringify!($get),
                    $name,
                    $crate::fmi3::ffi::get_or_set(true),
                    vr,
                    n,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn $set(
                c: $crate::fmi3::types::fmi3Instance,
                vr: *const $crate::fmi3::types::fmi3ValueReference,
                n: usize,
                _v: *const $t,
                _nv: usize,
            ) -> $crate::fmi3::types::fmi3Status {
                $crate::fmi3::ffi::refuse_type::<$m>(
                    c,
                    stringify!($set),
                    $name,
                    $crate::fmi3::ffi::get_or_set(false),
                    vr,
                    n,
                )
            }
        )*
    };
}
