//! Every FMI 3.0 instance function called by name with harmless arguments: empty arrays (with
//! NULL where the count is 0) and writable output variables, so that a call is valid wherever
//! the state machine allows it and the FMU has the feature. For the state matrix, the NULL and
//! foreign instance checks and the random call sequences.

use crate::*;
use std::ptr::{null, null_mut};

/// The functions of `fmi3Functions.h` without an instance argument, or that make one.
pub const NO_INSTANCE3: &[&str] = &[
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
];

/// The 71 functions that take an instance (all but [`NO_INSTANCE3`]).
pub fn instance_functions3() -> impl Iterator<Item = &'static str> {
    FUNCTIONS3
        .iter()
        .copied()
        .filter(|f| !NO_INSTANCE3.contains(f))
}

/// Calls `func` on `c` with harmless arguments (see the module docs): `fmi3DoStep` steps from
/// `t` by `h`; `fmi3EnterInitializationMode` starts at `t`; the FMU-state functions get the
/// FMU state `s` (which may be NULL). `None` for `fmi3FreeInstance` (no status; it is called)
/// and for a name that is not an instance function.
///
/// # Safety
/// `c` is passed to the FMU as it is (the FMU must refuse a NULL or foreign one).
pub unsafe fn call_harmless3(
    f: &Fns3,
    c: Instance3,
    func: &str,
    t: f64,
    h: f64,
    s: FmuState,
) -> Option<i32> {
    let (mut b, mut x, mut k) = ([0u8; 5], 0.0f64, 0usize);
    let p = b.as_mut_ptr();
    if let Some(st) = call_values3(f, c, func) {
        return Some(st);
    }
    if let Some(st) = call_features3(f, c, func, t) {
        return Some(st);
    }
    Some(match func {
        "fmi3SetDebugLogging" => (f.set_debug_logging)(c, 1, 0, null()),
        "fmi3FreeInstance" => {
            (f.free_instance)(c);
            return None;
        }
        "fmi3EnterInitializationMode" => (f.enter_initialization_mode)(c, 0, 0.0, t, 0, 0.0),
        "fmi3ExitInitializationMode" => (f.exit_initialization_mode)(c),
        "fmi3EnterEventMode" => (f.enter_event_mode)(c),
        "fmi3Terminate" => (f.terminate)(c),
        "fmi3Reset" => (f.reset)(c),
        "fmi3GetFMUState" => {
            let mut fresh: FmuState = null_mut();
            let st = (f.get_fmu_state)(c, &mut fresh);
            if !fresh.is_null() {
                (f.free_fmu_state)(c, &mut fresh);
            }
            st
        }
        "fmi3SetFMUState" => (f.set_fmu_state)(c, s),
        "fmi3FreeFMUState" => {
            // A NULL FMU state: the standard says the call is then ignored.
            let mut none: FmuState = null_mut();
            (f.free_fmu_state)(c, &mut none)
        }
        "fmi3SerializedFMUStateSize" => (f.serialized_fmu_state_size)(c, s, &mut k),
        "fmi3SerializeFMUState" => (f.serialize_fmu_state)(c, s, p, 0),
        "fmi3DeserializeFMUState" => {
            let mut out: FmuState = null_mut();
            let st = (f.deserialize_fmu_state)(c, b"{}".as_ptr(), 2, &mut out);
            assert!(out.is_null(), "{func}: a state from \"{{}}\"");
            st
        }
        "fmi3EnterStepMode" => (f.enter_step_mode)(c),
        "fmi3DoStep" => (f.do_step)(c, t, h, 1, p, p.add(1), p.add(2), &mut x),
        _ => return None,
    })
}

/// The get and set functions of every type, with empty arrays ([`call_harmless3`]).
unsafe fn call_values3(f: &Fns3, c: Instance3, func: &str) -> Option<i32> {
    let (e, n) = (null::<u32>(), 0usize);
    Some(match func {
        "fmi3GetFloat32" => (f.get_float32)(c, e, n, null_mut(), 0),
        "fmi3GetFloat64" => (f.get_float64)(c, e, n, null_mut(), 0),
        "fmi3GetInt8" => (f.get_int8)(c, e, n, null_mut(), 0),
        "fmi3GetUInt8" => (f.get_uint8)(c, e, n, null_mut(), 0),
        "fmi3GetInt16" => (f.get_int16)(c, e, n, null_mut(), 0),
        "fmi3GetUInt16" => (f.get_uint16)(c, e, n, null_mut(), 0),
        "fmi3GetInt32" => (f.get_int32)(c, e, n, null_mut(), 0),
        "fmi3GetUInt32" => (f.get_uint32)(c, e, n, null_mut(), 0),
        "fmi3GetInt64" => (f.get_int64)(c, e, n, null_mut(), 0),
        "fmi3GetUInt64" => (f.get_uint64)(c, e, n, null_mut(), 0),
        "fmi3GetBoolean" => (f.get_boolean)(c, e, n, null_mut(), 0),
        "fmi3GetString" => (f.get_string)(c, e, n, null_mut(), 0),
        "fmi3GetBinary" => (f.get_binary)(c, e, n, null_mut(), null_mut(), 0),
        "fmi3GetClock" => (f.get_clock)(c, e, n, null_mut()),
        "fmi3SetFloat32" => (f.set_float32)(c, e, n, null(), 0),
        "fmi3SetFloat64" => (f.set_float64)(c, e, n, null(), 0),
        "fmi3SetInt8" => (f.set_int8)(c, e, n, null(), 0),
        "fmi3SetUInt8" => (f.set_uint8)(c, e, n, null(), 0),
        "fmi3SetInt16" => (f.set_int16)(c, e, n, null(), 0),
        "fmi3SetUInt16" => (f.set_uint16)(c, e, n, null(), 0),
        "fmi3SetInt32" => (f.set_int32)(c, e, n, null(), 0),
        "fmi3SetUInt32" => (f.set_uint32)(c, e, n, null(), 0),
        "fmi3SetInt64" => (f.set_int64)(c, e, n, null(), 0),
        "fmi3SetUInt64" => (f.set_uint64)(c, e, n, null(), 0),
        "fmi3SetBoolean" => (f.set_boolean)(c, e, n, null(), 0),
        "fmi3SetString" => (f.set_string)(c, e, n, null(), 0),
        "fmi3SetBinary" => (f.set_binary)(c, e, n, null(), null(), 0),
        "fmi3SetClock" => (f.set_clock)(c, e, n, null()),
        _ => return None,
    })
}

/// The functions of the features these FMUs do not have (clocks, Model Exchange, Event Mode's
/// discrete states, configuration, dependencies, derivatives), with harmless arguments
/// ([`call_harmless3`]).
unsafe fn call_features3(f: &Fns3, c: Instance3, func: &str, t: f64) -> Option<i32> {
    let (e, n) = (null::<u32>(), 0usize);
    let (mut b, mut x, mut k) = ([0u8; 5], 0.0f64, 0usize);
    let mut v = [0.0f64; 1];
    let p = b.as_mut_ptr();
    Some(match func {
        "fmi3GetNumberOfVariableDependencies" => {
            (f.get_number_of_variable_dependencies)(c, 0, &mut k)
        }
        "fmi3GetVariableDependencies" => {
            (f.get_variable_dependencies)(c, 0, null_mut(), null_mut(), null_mut(), null_mut(), 0)
        }
        "fmi3GetDirectionalDerivative" => {
            (f.get_directional_derivative)(c, e, 0, e, 0, null(), 0, null_mut(), 0)
        }
        "fmi3GetAdjointDerivative" => {
            (f.get_adjoint_derivative)(c, e, 0, e, 0, null(), 0, null_mut(), 0)
        }
        "fmi3EnterConfigurationMode" => (f.enter_configuration_mode)(c),
        "fmi3ExitConfigurationMode" => (f.exit_configuration_mode)(c),
        "fmi3GetIntervalDecimal" => (f.get_interval_decimal)(c, e, n, null_mut(), null_mut()),
        "fmi3GetIntervalFraction" => {
            (f.get_interval_fraction)(c, e, n, null_mut(), null_mut(), null_mut())
        }
        "fmi3GetShiftDecimal" => (f.get_shift_decimal)(c, e, n, null_mut()),
        "fmi3GetShiftFraction" => (f.get_shift_fraction)(c, e, n, null_mut(), null_mut()),
        "fmi3SetIntervalDecimal" => (f.set_interval_decimal)(c, e, n, null()),
        "fmi3SetIntervalFraction" => (f.set_interval_fraction)(c, e, n, null(), null()),
        "fmi3SetShiftDecimal" => (f.set_shift_decimal)(c, e, n, null()),
        "fmi3SetShiftFraction" => (f.set_shift_fraction)(c, e, n, null(), null()),
        "fmi3EvaluateDiscreteStates" => (f.evaluate_discrete_states)(c),
        "fmi3UpdateDiscreteStates" => {
            (f.update_discrete_states)(c, p, p.add(1), p.add(2), p.add(3), p.add(4), &mut x)
        }
        "fmi3EnterContinuousTimeMode" => (f.enter_continuous_time_mode)(c),
        "fmi3CompletedIntegratorStep" => (f.completed_integrator_step)(c, 1, p, p.add(1)),
        "fmi3SetTime" => (f.set_time)(c, t),
        "fmi3SetContinuousStates" => (f.set_continuous_states)(c, v.as_ptr(), 0),
        "fmi3GetContinuousStateDerivatives" => {
            (f.get_continuous_state_derivatives)(c, v.as_mut_ptr(), 0)
        }
        "fmi3GetEventIndicators" => (f.get_event_indicators)(c, v.as_mut_ptr(), 0),
        "fmi3GetContinuousStates" => (f.get_continuous_states)(c, v.as_mut_ptr(), 0),
        "fmi3GetNominalsOfContinuousStates" => {
            (f.get_nominals_of_continuous_states)(c, v.as_mut_ptr(), 0)
        }
        "fmi3GetNumberOfEventIndicators" => (f.get_number_of_event_indicators)(c, &mut k),
        "fmi3GetNumberOfContinuousStates" => (f.get_number_of_continuous_states)(c, &mut k),
        "fmi3GetOutputDerivatives" => (f.get_output_derivatives)(c, e, 0, null(), null_mut(), 0),
        "fmi3ActivateModelPartition" => (f.activate_model_partition)(c, 0, t),
        _ => return None,
    })
}
