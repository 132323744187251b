//! The C ABI: every `fmi2*` function of FMI 2.0 Co-Simulation, generic over the model.
//!
//! [`export_fmu!`](crate::export_fmu) instantiates these for one model with `#[no_mangle]`. Each
//! function checks its pointers (NULL component, unknown or freed component, NULL arrays with a
//! nonzero count), catches any panic (the instance becomes Fatal and the call returns
//! `fmi2Fatal`), and leaves the rest to [`Instance`].

use crate::instance::{
    allowed, deserialize_state, serialize_state, Edition, Instance, Snapshot, State,
};
use crate::types::*;
use crate::vars::VarType;
use crate::{Model, ValueRef};
use std::cell::Cell;
use std::collections::{HashMap, HashSet};
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock, RwLock};

mod cosim;
mod fmu_state;
mod lifecycle;
mod values;

pub use cosim::*;
pub use fmu_state::*;
pub use lifecycle::*;
pub use values::*;

/// Addresses of live instances and FMU states, so that a NULL, foreign, or already freed pointer
/// is refused instead of dereferenced.
pub(crate) struct Registry {
    pub(crate) instances: RwLock<HashSet<usize>>,
    /// Each live FMU state with the edition whose functions made it (FMU states stay in their
    /// edition, as their serialized form does).
    pub(crate) states: Mutex<HashMap<usize, Edition>>,
}

pub(crate) fn registry() -> &'static Registry {
    static R: OnceLock<Registry> = OnceLock::new();
    R.get_or_init(|| Registry {
        instances: RwLock::new(HashSet::new()),
        states: Mutex::new(HashMap::new()),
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

/// Whether `c` is a live instance (for the tests).
#[cfg(test)]
pub(crate) fn is_live_instance(c: fmi2Component) -> bool {
    is_live(c)
}

/// Calls `f` on the instance behind `c`, catching panics. A bad pointer returns `fmi2Error`
/// (nothing to log to); a Fatal instance refuses every call but `fmi2FreeInstance`.
fn with_instance<M: Model>(
    c: fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    with_instance_in(c, Edition::Fmi2, call, f)
}

/// [`with_instance`] for a call of `edition`: an instance instantiated through the other
/// edition's functions is refused (with a logged reason), since its state machine and values
/// are that edition's.
pub(crate) fn with_instance_in<M: Model>(
    c: fmi2Component,
    edition: Edition,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if !is_live(c) {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: `c` is registered, so it points to a live `Instance<M>` created by `instantiate`
    // (or `fmi3::ffi::instantiate_co_simulation`); the standard forbids concurrent calls on one
    // instance.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.state() == State::Fatal {
        let free = inst.call_name("fmi2FreeInstance", "fmi3FreeInstance");
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.log_fatal(&format!(
                "{call}: refused, the instance is in state Fatal (only {free} is possible)"
            ))
        }));
        return fmi2Status::fmi2Fatal;
    }
    if inst.edition() != edition {
        let made_by = inst.call_name("fmi2Instantiate", "fmi3InstantiateCoSimulation");
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.error(&format!(
                "{call}: refused, the instance was made by {made_by}; call the functions of that edition"
            ))
        }));
        return fmi2Status::fmi2Error;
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

pub(crate) fn status(r: Result<(), fmi2Status>) -> fmi2Status {
    match r {
        Ok(()) => fmi2Status::fmi2OK,
        Err(s) => s,
    }
}

/// A slice from a C array; NULL with a nonzero count is refused with a message.
pub(crate) unsafe fn slice<'a, T>(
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

pub(crate) unsafe fn slice_mut<'a, T>(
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

/// The `n` log category names at `categories` of a `SetDebugLogging` call (either edition:
/// both pass an array of C strings), or the refusal of a NULL array or a NULL or non-UTF-8 name.
pub(crate) unsafe fn category_names<'a>(
    inst: &Instance<impl Model>,
    call: &str,
    categories: *const fmi2String,
    n: usize,
) -> Result<Vec<&'a str>, fmi2Status> {
    slice(inst, call, "categories", categories, n)?
        .iter()
        .map(|&p| {
            c_str(p).ok_or_else(|| inst.error(&format!("{call}: a category is NULL or not UTF-8")))
        })
        .collect()
}

pub(crate) unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}
