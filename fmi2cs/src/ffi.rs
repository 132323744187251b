//! The C ABI: every `fmi2*` function of FMI 2.0 Co-Simulation, generic over the model.
//!
//! [`export_fmu!`](crate::export_fmu) instantiates these for one model with `#[no_mangle]`. Each
//! function checks its pointers (NULL component, unknown or freed component, NULL arrays with a
//! nonzero count), catches any panic (the instance becomes Fatal and the call returns
//! `fmi2Fatal`), and leaves the rest to [`Instance`].

use crate::instance::{allowed, deserialize_state, serialize_state, Instance, Snapshot, State};
use crate::types::*;
use crate::vars::VarType;
use crate::{Model, ValueRef};
use std::cell::Cell;
use std::collections::HashSet;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock, RwLock};

/// Addresses of live instances and FMU states, so that a NULL, foreign, or already freed pointer
/// is refused instead of dereferenced.
struct Registry {
    instances: RwLock<HashSet<usize>>,
    states: Mutex<HashSet<usize>>,
}

fn registry() -> &'static Registry {
    static R: OnceLock<Registry> = OnceLock::new();
    R.get_or_init(|| Registry {
        instances: RwLock::new(HashSet::new()),
        states: Mutex::new(HashSet::new()),
    })
}

/// Counts frees of instances: a pointer found live at generation `g` is still live while no
/// instance has been freed since.
static FREES: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// The last instance this thread found live, and the free count at that time. Spares the
    /// registry lock in the common case of a master calling the same few instances in a loop.
    static LAST_LIVE: Cell<(usize, u64)> = const { Cell::new((0, u64::MAX)) };
}

fn is_live(c: fmi2Component) -> bool {
    if c.is_null() {
        return false;
    }
    let frees = FREES.load(Ordering::Acquire);
    if LAST_LIVE.with(|l| l.get()) == (c as usize, frees) {
        return true;
    }
    let live = registry()
        .instances
        .read()
        .map(|s| s.contains(&(c as usize)))
        .unwrap_or(false);
    if live {
        LAST_LIVE.with(|l| l.set((c as usize, frees)));
    }
    live
}

/// Calls `f` on the instance behind `c`, catching panics. A bad pointer returns `fmi2Error`
/// (nothing to log to); a Fatal instance refuses every call but `fmi2FreeInstance`.
fn with_instance<M: Model>(
    c: fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if !is_live(c) {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: `c` is registered, so it points to a live `Instance<M>` created by `instantiate`;
    // the standard forbids concurrent calls on one instance.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.state() == State::Fatal {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.log_fatal(&format!("{call}: refused, the instance is in state Fatal (only fmi2FreeInstance is possible)"))
        }));
        return fmi2Status::fmi2Fatal;
    }
    let _context = crate::context::enter(inst.context(c as usize));
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(status) => status,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".to_string());
            // Logging itself must not unwind out of here.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.fatal(&format!(
                    "{call}: internal error (panic: {what}); the instance is unusable"
                ))
            }));
            fmi2Status::fmi2Fatal
        }
    }
}

fn status(r: Result<(), fmi2Status>) -> fmi2Status {
    match r {
        Ok(()) => fmi2Status::fmi2OK,
        Err(s) => s,
    }
}

/// A slice from a C array; NULL with a nonzero count is refused with a message.
unsafe fn slice<'a, T>(
    inst: &Instance<impl Model>,
    call: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Result<&'a [T], fmi2Status> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(inst.error(&format!("{call}: {what} is NULL but its length is {n}")))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(
    inst: &Instance<impl Model>,
    call: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Result<&'a mut [T], fmi2Status> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(inst.error(&format!("{call}: {what} is NULL but its length is {n}")))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

// ---- common functions ---------------------------------------------------------------------------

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
        let ptr = Box::into_raw(inst) as fmi2Component;
        registry()
            .instances
            .write()
            .expect("registry")
            .insert(ptr as usize);
        ptr
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`. Accepted in every state (also Fatal, so that memory is released);
/// a NULL, unknown or already freed pointer is ignored.
pub fn free_instance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(|| {
        if c.is_null() {
            return;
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
        let call = "fmi2SetDebugLogging";
        let cats = match slice(inst, call, "categories", categories, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            match c_str(p) {
                Some(s) => names.push(s),
                None => return inst.error(&format!("{call}: a category is NULL or not UTF-8")),
            }
        }
        status(inst.set_debug_logging(on != fmi2False, &names))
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

// ---- get / set ------------------------------------------------------------------------------------

/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    convert: fn(f64) -> T,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let out = match slice_mut(inst, call, "value", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        status(inst.get(call, ty, vrs, |i, v| out[i] = convert(v)))
    })
}

/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    convert: fn(T) -> f64,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let vals = match slice(inst, call, "value", value, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        // Up to 64 values are converted on the stack; more go to the heap (never in our masters).
        let mut small = [0.0f64; 64];
        let mut large = Vec::new();
        let buf: &mut [f64] = if n <= small.len() {
            &mut small[..n]
        } else {
            large.resize(n, 0.0);
            &mut large
        };
        for (b, &v) in buf.iter_mut().zip(vals) {
            *b = convert(v);
        }
        status(inst.set(call, ty, vrs, buf))
    })
}

/// `fmi2GetString`: this layer's models have no String variables, so only an empty call
/// succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    refuse_strings::<M>(c, "fmi2GetString", allowed::GET, vr, n)
}

/// `fmi2SetString`: as [`get_string`], only an empty call succeeds.
///
/// # Safety
/// `vr` must point to `n` elements when `n > 0`.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    refuse_strings::<M>(c, "fmi2SetString", allowed::SET, vr, n)
}

/// `call` (allowed in the states `allowed`) on String variables: OK for none, else the first
/// value reference is named as unknown.
unsafe fn refuse_strings<M: Model>(
    c: fmi2Component,
    call: &'static str,
    allowed: u32,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed) {
            return e;
        }
        let vrs = match slice(inst, call, "vr", vr, n) {
            Ok(s) => s,
            Err(e) => return e,
        };
        match vrs.first() {
            None => fmi2Status::fmi2OK,
            Some(v) => inst.error(&format!(
                "{call}: unknown value reference {v} (this FMU has no String variables)"
            )),
        }
    })
}

// ---- FMU state ------------------------------------------------------------------------------------

fn register_state<M: Model>(snap: Snapshot<M>) -> fmi2FMUstate {
    let p = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
    registry()
        .states
        .lock()
        .expect("registry")
        .insert(p as usize);
    p
}

fn state_is_live(s: fmi2FMUstate) -> bool {
    !s.is_null()
        && registry()
            .states
            .lock()
            .map(|r| r.contains(&(s as usize)))
            .unwrap_or(false)
}

/// # Safety
/// `state` must be NULL or point to writable storage for one pointer.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        if state.is_null() {
            return inst.error("fmi2GetFMUstate: FMUstate pointer is NULL");
        }
        let snap = match inst.get_fmu_state() {
            Ok(s) => s,
            Err(e) => return e,
        };
        let existing = *state;
        if !existing.is_null() {
            if !state_is_live(existing) {
                return inst.error(
                    "fmi2GetFMUstate: *FMUstate is neither NULL nor a live FMU state of this FMU",
                );
            }
            // Overwrite the state in place, as the standard allows.
            *(existing as *mut Snapshot<M>) = snap;
        } else {
            *state = register_state(snap);
        }
        fmi2Status::fmi2OK
    })
}

pub fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        if !state_is_live(state) {
            return inst.error(
                "fmi2SetFMUstate: FMUstate is NULL, freed, or not an FMU state of this FMU",
            );
        }
        // SAFETY: registered, so it is a live Box<Snapshot<M>>.
        let snap = unsafe { &*(state as *const Snapshot<M>) };
        status(inst.set_fmu_state(snap))
    })
}

/// # Safety
/// `state` must be NULL or point to a pointer.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", |inst| {
        if let Err(e) = inst.check_state("fmi2FreeFMUstate", allowed::FREE_FMU_STATE) {
            return e;
        }
        if state.is_null() || (*state).is_null() {
            return fmi2Status::fmi2OK; // nothing to free
        }
        let p = *state;
        let removed = registry()
            .states
            .lock()
            .map(|mut r| {
                let removed = r.remove(&(p as usize));
                if r.is_empty() {
                    r.shrink_to_fit(); // as in free_instance
                }
                removed
            })
            .unwrap_or(false);
        if !removed {
            return inst
                .error("fmi2FreeFMUstate: FMUstate is not a live FMU state (already freed?)");
        }
        drop(Box::from_raw(p as *mut Snapshot<M>));
        *state = std::ptr::null_mut();
        fmi2Status::fmi2OK
    })
}

fn state_bytes<M: Model>(
    inst: &Instance<M>,
    call: &str,
    state: fmi2FMUstate,
) -> Result<Vec<u8>, fmi2Status> {
    inst.check_state(call, allowed::SERIALIZE)?;
    if !state_is_live(state) {
        return Err(inst.error(&format!(
            "{call}: FMUstate is NULL, freed, or not an FMU state of this FMU"
        )));
    }
    // SAFETY: registered, so it is a live Box<Snapshot<M>>.
    let bytes = serialize_state(unsafe { &*(state as *const Snapshot<M>) });
    // JSON has no NaN or infinity (serde_json writes them as `null`), so a state holding one
    // (e.g. taken in Error after the model diverged) would serialize into a buffer that
    // fmi2DeSerializeFMUstate cannot read. Refuse it here instead of handing out such a buffer.
    if let Err(e) = deserialize_state::<M>(&bytes) {
        return Err(inst.error(&format!(
            "{call}: this FMU state cannot be serialized: it holds a value that is not a finite number (NaN or infinite, e.g. after a failed step) ({e}); fmi2GetFMUstate/fmi2SetFMUstate work for it"
        )));
    }
    Ok(bytes)
}

/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        let call = "fmi2SerializedFMUstateSize";
        if size.is_null() {
            return inst.error(&format!("{call}: size pointer is NULL"));
        }
        match state_bytes(inst, call, state) {
            Ok(b) => {
                *size = b.len();
                fmi2Status::fmi2OK
            }
            Err(e) => e,
        }
    })
}

/// # Safety
/// `bytes` must point to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        let call = "fmi2SerializeFMUstate";
        let b = match state_bytes(inst, call, state) {
            Ok(b) => b,
            Err(e) => return e,
        };
        if size < b.len() {
            return inst.error(&format!(
                "{call}: buffer of {size} bytes is smaller than the {} needed",
                b.len()
            ));
        }
        let out = match slice_mut(inst, call, "serializedState", bytes as *mut u8, b.len()) {
            Ok(s) => s,
            Err(e) => return e,
        };
        out.copy_from_slice(&b);
        fmi2Status::fmi2OK
    })
}

/// # Safety
/// `bytes` must point to `size` readable bytes; `state` must be writable.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        let call = "fmi2DeSerializeFMUstate";
        if let Err(e) = inst.check_state(call, allowed::SERIALIZE) {
            return e;
        }
        if state.is_null() {
            return inst.error(&format!("{call}: FMUstate pointer is NULL"));
        }
        let data = match slice(inst, call, "serializedState", bytes as *const u8, size) {
            Ok(s) => s,
            Err(e) => return e,
        };
        match deserialize_state::<M>(data) {
            Ok(snap) => {
                *state = register_state(snap);
                fmi2Status::fmi2OK
            }
            Err(e) => inst.error(&format!("{call}: {e}")),
        }
    })
}

/// Directional derivatives are not provided (`providesDirectionalDerivative="false"`).
pub fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
        let call = "fmi2GetDirectionalDerivative";
        if let Err(e) = inst.check_state(call, allowed::DIRECTIONAL) {
            return e;
        }
        inst.error(&format!(
            "{call}: not provided by this FMU (providesDirectionalDerivative=\"false\")"
        ))
    })
}

// ---- Co-Simulation ------------------------------------------------------------------------------

/// # Safety
/// Arrays must hold `n` elements when `n > 0`.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", |inst| {
        let call = "fmi2SetRealInputDerivatives";
        let r = (|| {
            let vrs: &[ValueRef] = slice(inst, call, "vr", vr, n)?;
            let orders = slice(inst, call, "order", order, n)?;
            let values = slice(inst, call, "value", value, n)?;
            inst.set_input_derivatives(vrs, orders, values)
        })();
        status(r)
    })
}

/// `maxOutputDerivativeOrder="0"`: only empty calls succeed.
///
/// # Safety
/// `vr` must hold `n` elements when `n > 0`.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |inst| {
        let call = "fmi2GetRealOutputDerivatives";
        if let Err(e) = inst.check_state(call, allowed::GET_OUTPUT_DERIVATIVES) {
            return e;
        }
        match slice(inst, call, "vr", vr, n) {
            Ok([]) => fmi2Status::fmi2OK,
            Ok(_) => inst.error(&format!(
                "{call}: output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"
            )),
            Err(e) => e,
        }
    })
}

pub fn do_step<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |inst| status(inst.do_step(t, h)))
}

pub fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2CancelStep", |inst| {
        status(inst.check_state("fmi2CancelStep", allowed::CANCEL_STEP))
    })
}

/// `fmi2GetStatus` / `fmi2Get*Status`: the FMU runs synchronously, so only
/// `fmi2LastSuccessfulTime` (Real) and `fmi2Terminated` (Boolean) have an answer; other kinds
/// return `fmi2Discard` as the standard prescribes for information that is not available.
///
/// # Safety
/// `out` must be NULL or writable.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    call: &'static str,
    kind: fmi2StatusKind,
    out: *mut T,
    answer: fn(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with_instance::<M>(c, call, |inst| {
        if let Err(e) = inst.check_state(call, allowed::GET_STATUS) {
            return e;
        }
        if out.is_null() {
            return inst.error(&format!("{call}: value pointer is NULL"));
        }
        match answer(inst, kind) {
            Some(v) => {
                *out = v;
                fmi2Status::fmi2OK
            }
            None => {
                inst.warning(&format!(
                    "{call}: status kind {kind} is not available (the FMU runs synchronously)"
                ));
                fmi2Status::fmi2Discard
            }
        }
    })
}

/// Answers of the status functions.
pub mod answers {
    use super::*;
    pub fn status<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2Status> {
        None
    }
    pub fn real<M: Model>(inst: &Instance<M>, kind: fmi2StatusKind) -> Option<f64> {
        (kind == fmi2LastSuccessfulTime).then(|| inst.time())
    }
    pub fn integer<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2Integer> {
        None
    }
    pub fn boolean<M: Model>(inst: &Instance<M>, kind: fmi2StatusKind) -> Option<fmi2Boolean> {
        (kind == fmi2Terminated).then_some(if inst.state() == State::Terminated {
            fmi2True
        } else {
            fmi2False
        })
    }
    pub fn string<M: Model>(_: &Instance<M>, _: fmi2StatusKind) -> Option<fmi2String> {
        None
    }
}
