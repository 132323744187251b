//! The common functions: types platform, version, instantiation, debug logging, set-up,
//! initialization, termination, reset, freeing.

use super::*;

pub extern "C" fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr() as *const c_char
}

pub extern "C" fn get_version() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Pointers must be NULL or valid C strings / a valid callback struct, as the standard requires.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let (logger, env) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            ((*functions).logger, (*functions).componentEnvironment)
        };
        let name = c_str(instance_name).unwrap_or("");
        let inst = Instance::<M>::new(name, logger, env, logging_on != fmi2False);
        if instance_name.is_null() || name.trim().is_empty() {
            inst.error("fmi2Instantiate: instanceName must be a non-empty string");
            return std::ptr::null_mut();
        }
        if fmu_type != fmi2CoSimulation {
            inst.error(&format!(
                "fmi2Instantiate: fmuType = {fmu_type} requested, but {} supports only Co-Simulation (fmi2CoSimulation = 1)",
                M::info().model_identifier
            ));
            return std::ptr::null_mut();
        }
        let expected = crate::guid::<M>();
        match c_str(guid) {
            Some(g) if g == expected => {}
            other => {
                inst.error(&format!(
                    "fmi2Instantiate: GUID {} does not match this FMU's {expected} (modelDescription.xml and binary differ)",
                    other.map_or("NULL".to_string(), |g| format!("\"{g}\""))
                ));
                return std::ptr::null_mut();
            }
        }
        let mut inst = Box::new(inst);
        inst.set_resource_location(c_str(resource_location));
        inst.panic_in =
            crate::instance::panic_hook(std::env::var("FMI2CS_TEST_PANIC").ok().as_deref(), name);
        register_instance(inst)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// Hands out a new instance as a registered pointer (of either edition).
pub(crate) fn register_instance<M: Model>(inst: Box<Instance<M>>) -> fmi2Component {
    let ptr = Box::into_raw(inst) as fmi2Component;
    registry()
        .instances
        .write()
        .expect("registry")
        .insert(ptr as usize);
    ptr
}

/// `fmi2FreeInstance`. Accepted in every state (also Fatal, so that memory is released);
/// a NULL, unknown or already freed pointer is ignored.
pub fn free_instance<M: Model>(c: fmi2Component) {
    free_instance_in::<M>(c, Edition::Fmi2)
}

/// `fmi2FreeInstance` / `fmi3FreeInstance`: an instance made through the other edition's
/// functions is not freed (it stays usable through them), and the refusal is logged, as every
/// other call of the wrong edition is refused.
pub(crate) fn free_instance_in<M: Model>(c: fmi2Component, edition: Edition) {
    let _ = catch_unwind(|| {
        if c.is_null() {
            return;
        }
        if is_live(c) {
            // SAFETY: registered, so a live `Instance<M>`; no other call on it runs meanwhile
            // (the standard forbids concurrent calls on one instance).
            let inst = unsafe { &*(c as *const Instance<M>) };
            if inst.edition() != edition {
                let call = edition.pick("fmi2FreeInstance", "fmi3FreeInstance");
                let made_by = inst.call_name("fmi2Instantiate", "fmi3InstantiateCoSimulation");
                inst.error(&format!(
                    "{call}: refused, the instance was made by {made_by}; call the functions of that edition"
                ));
                return;
            }
        }
        // When the last instance is gone the set gives its memory back, so that nothing is left
        // on the heap (reachable only from this library's statics) when a master unloads it.
        let removed = registry()
            .instances
            .write()
            .map(|mut s| {
                let removed = s.remove(&(c as usize));
                // Invalidates every thread's cached "live" answer before the memory goes.
                FREES.fetch_add(1, Ordering::AcqRel);
                if s.is_empty() {
                    s.shrink_to_fit();
                }
                removed
            })
            .unwrap_or(false);
        if removed {
            // SAFETY: it was registered, so it is a Box<Instance<M>> from `instantiate`.
            drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
        }
    });
}

/// # Safety
/// `categories` must point to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        match category_names(inst, "fmi2SetDebugLogging", categories, n) {
            Ok(names) => status(inst.set_debug_logging(on != fmi2False, &names)),
            Err(e) => e,
        }
    })
}

pub fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
        let tol = (tolerance_defined != fmi2False).then_some(tolerance);
        let stop = (stop_defined != fmi2False).then_some(stop);
        status(inst.setup_experiment(tol, start, stop))
    })
}

pub fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |inst| {
        status(inst.enter_initialization_mode())
    })
}

pub fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", |inst| {
        status(inst.exit_initialization_mode())
    })
}

pub fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |inst| status(inst.terminate()))
}

pub fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |inst| status(inst.reset()))
}
