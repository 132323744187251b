//! The C ABI of the FMI 3.0 edition: every function of `fmi3Functions.h`, generic over the
//! model. [`export_fmu!`](crate::export_fmu) instantiates them with `#[no_mangle]` beside the
//! `fmi2*` functions.
//!
//! As in [`crate::ffi`], each function checks its pointers (NULL, unknown or freed instance,
//! NULL arrays with a nonzero length, NULL output pointers), catches any panic (the instance
//! becomes Fatal and the call returns `fmi3Fatal`) and leaves the rest to the instance. An
//! instance made by `fmi2Instantiate` is refused by the `fmi3*` functions and the other way
//! round. The FMI 3.0 get and set functions also take `nValues`: every variable of these FMUs
//! is a scalar, so it must equal `nValueReferences`.

use super::instance::allowed;
use super::types::*;
use crate::ffi::{c_str, register_instance, slice, slice_mut, status, with_instance_in};
use crate::instance::{Edition, Instance};
use crate::types::fmi2Status;
use crate::vars::VarType;
use crate::{Model, ValueRef};
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

mod fmu_state;
mod values;
pub use fmu_state::*;
pub use values::*;

/// Calls `f` on the FMI 3.0 instance behind `c` ([`with_instance_in`]), in `fmi3Status`.
fn with3<M: Model>(
    c: fmi3Instance,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi3Status {
    with_instance_in::<M>(c, Edition::Fmi3, call, f).into()
}

fn done(r: Result<(), fmi2Status>) -> fmi2Status {
    status(r)
}

pub extern "C" fn get_version() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

/// An instance only to log through, for a refused instantiation.
fn logging_only<M: Model>(
    name: &str,
    log: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
) -> Instance<M> {
    Instance::<M>::new_fmi3(name, log, env, true)
}

/// `fmi3InstantiateCoSimulation`. NULL, with a logged reason, for an empty instance name, an
/// instantiationToken that is not this FMU's, `eventModeUsed` (the FMU has no Event Mode) or
/// required intermediate variables (no variable has `intermediateUpdate`). `earlyReturnAllowed`
/// is accepted: the FMU never returns early.
///
/// # Safety
/// Pointers must be NULL or valid C strings / arrays, as the standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    n_required: usize,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let call = "fmi3InstantiateCoSimulation";
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        let inst = Instance::<M>::new_fmi3(name, log, env, logging_on != fmi3False);
        let refuse = |why: String| {
            logging_only::<M>(name, log, env).error(&format!("{call}: {why}"));
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        let expected = super::instantiation_token::<M>();
        match c_str(token) {
            Some(t) if t == expected => {}
            other => {
                return refuse(format!(
                    "instantiationToken {} does not match this FMU's {expected} (modelDescription.xml and binary differ, or it is the FMI 2.0 GUID)",
                    other.map_or("NULL".to_string(), |t| format!("\"{t}\""))
                ))
            }
        }
        if event_mode_used != fmi3False {
            return refuse(format!(
                "eventModeUsed = true requested, but {} has no Event Mode (hasEventMode=\"false\"): instantiate with eventModeUsed = false",
                M::info().model_identifier
            ));
        }
        if n_required > 0 {
            return refuse(format!(
                "{n_required} requiredIntermediateVariables given, but this FMU provides no intermediate update (providesIntermediateUpdate=\"false\", no variable has intermediateUpdate=\"true\")"
            ));
        }
        let mut inst = Box::new(inst);
        inst.set_resource_location(c_str(resource_path));
        inst.panic_in =
            crate::instance::panic_hook(std::env::var("FMI2CS_TEST_PANIC").ok().as_deref(), name);
        register_instance(inst)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: NULL, with a logged
/// reason (the FMU is Co-Simulation only).
///
/// # Safety
/// `instance_name` must be NULL or a C string.
pub unsafe fn instantiate_other<M: Model>(
    call: &str,
    interface: &str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        logging_only::<M>(name, log, env).error(&format!(
            "{call}: {} supports only Co-Simulation (its modelDescription has no <{interface}>): use fmi3InstantiateCoSimulation",
            M::info().model_identifier
        ));
    }));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`: as `fmi2FreeInstance` (any state; NULL, unknown or freed ignored; an
/// instance made by `fmi2Instantiate` is not freed, the refusal logged).
pub fn free_instance<M: Model>(c: fmi3Instance) {
    crate::ffi::free_instance_in::<M>(c, Edition::Fmi3)
}

/// # Safety
/// `categories` must point to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let call = "fmi3SetDebugLogging";
    with3::<M>(c, call, |inst| {
        match crate::ffi::category_names(inst, call, categories, n) {
            Ok(names) => done(inst.set_debug_logging(on != fmi3False, &names)),
            Err(e) => e,
        }
    })
}

pub fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi3Status {
    with3::<M>(c, "fmi3EnterInitializationMode", |inst| {
        let tol = (tolerance_defined != fmi3False).then_some(tolerance);
        let stop = (stop_defined != fmi3False).then_some(stop);
        done(inst.enter_initialization_mode_with(tol, start, stop))
    })
}

pub fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with3::<M>(c, "fmi3ExitInitializationMode", |inst| {
        done(inst.exit_initialization_mode())
    })
}

pub fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    with3::<M>(c, "fmi3Terminate", |inst| done(inst.terminate()))
}

pub fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    with3::<M>(c, "fmi3Reset", |inst| done(inst.reset()))
}

/// A call that needs a feature this FMU does not have: refused with the reason, in any state.
pub fn refuse_feature<M: Model>(c: fmi3Instance, call: &'static str, feature: &str) -> fmi3Status {
    with3::<M>(c, call, |inst| done(inst.refuse_feature(call, feature)))
}

/// The reason given for each call of a feature this FMU does not have.
pub mod reasons {
    pub const EVENT_MODE: &str =
        "this FMU has no Event Mode (hasEventMode=\"false\"; it is instantiated with eventModeUsed = false)";
    pub const CONFIGURATION: &str =
        "this FMU has no structural parameters, so there is no Configuration Mode";
    pub const MODEL_EXCHANGE: &str =
        "this is a Model Exchange function and the FMU is Co-Simulation only";
    pub const SCHEDULED_EXECUTION: &str =
        "this is a Scheduled Execution function and the FMU is Co-Simulation only";
    pub const DEPENDENCIES: &str =
        "this FMU gives no per-element dependencies (providesPerElementDependencies=\"false\"): its <ModelStructure> lists the outputs and initial unknowns, each depending on all inputs";
    pub const ADJOINT: &str =
        "adjoint derivatives are not provided by this FMU (providesAdjointDerivatives=\"false\")";
    pub const DIRECTIONAL: &str =
        "directional derivatives are not provided by this FMU (providesDirectionalDerivatives=\"false\")";
}

/// `fmi3GetDirectionalDerivative` / `fmi3GetAdjointDerivative`: not provided; refused after
/// the state check.
pub fn derivative<M: Model>(c: fmi3Instance, call: &'static str, reason: &str) -> fmi3Status {
    with3::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::DIRECTIONAL) {
            return e;
        }
        inst.error(&format!("{call}: {reason}"))
    })
}

/// `fmi3DoStep`: the output pointers must not be NULL (checked before the step).
///
/// # Safety
/// The output pointers must be NULL or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> fmi3Status {
    let call = "fmi3DoStep";
    with3::<M>(c, call, |inst| {
        let outputs = [
            ("eventHandlingNeeded", event_handling_needed.is_null()),
            ("terminateSimulation", terminate_simulation.is_null()),
            ("earlyReturn", early_return.is_null()),
            ("lastSuccessfulTime", last_successful_time.is_null()),
        ];
        if let Some((what, _)) = outputs.iter().find(|(_, null)| *null) {
            if let Err(e) = inst.check_state(call, allowed::DO_STEP) {
                return e;
            }
            return inst.error(&format!("{call}: {what} is NULL"));
        }
        let (result, outcome) = inst.do_step_fmi3(t, h);
        *event_handling_needed = outcome.event_handling_needed as fmi3Boolean;
        *terminate_simulation = outcome.terminate_simulation as fmi3Boolean;
        *early_return = outcome.early_return as fmi3Boolean;
        *last_successful_time = outcome.last_successful_time;
        done(result)
    })
}

/// `fmi3GetOutputDerivatives`: `maxOutputDerivativeOrder="0"`, so only an empty call succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    n_values: usize,
) -> fmi3Status {
    let call = "fmi3GetOutputDerivatives";
    with3::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::GET_OUTPUT_DERIVATIVES) {
            return e;
        }
        match value_refs(inst, call, vr, n, n_values) {
            Ok([]) => fmi2Status::fmi2OK,
            Ok(_) => inst.error(&format!(
                "{call}: output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"
            )),
            Err(e) => e,
        }
    })
}
