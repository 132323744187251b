//! The instance a call is for, as the model sees it while the layer runs one of its calls.
//!
//! A [`Model`](crate::Model) is plain Rust and gets only its values; a model that is itself a
//! master of other FMUs (crash.fmu) needs three things more of its instance: the
//! `fmuResourceLocation` given to `fmi2Instantiate` (or the `resourcePath` given to
//! `fmi3InstantiateCoSimulation`: where its inner FMUs are), the master's logger (to pass its
//! inner FMUs' messages on), and a place that lives exactly as long as the instance (for what it
//! loaded: dropped at `fmi2FreeInstance`/`fmi3FreeInstance`). While an `fmi2*` or `fmi3*` call
//! of an instance runs, the functions here answer for that instance; outside one they answer
//! `None`.
//!
//! Setting the context costs a few word copies per call and allocates nothing.

use crate::fmi3::types::{fmi3LogMessageCallback, fmi3Status};
use crate::instance::Edition;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::any::Any;
use std::cell::Cell;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::sync::Mutex;

/// What an instance keeps for its model, dropped with the instance.
pub type Slot = Mutex<Option<Box<dyn Any + Send>>>;

/// Where an instance's messages go: the logger of the edition it was instantiated through.
#[derive(Clone, Copy)]
pub enum Sink {
    /// `fmi2CallbackFunctions.logger` (printf-like, given the instance name).
    Fmi2(fmi2CallbackLogger),
    /// The `logMessage` of `fmi3InstantiateCoSimulation` (a plain string; `#` is its escape).
    Fmi3(fmi3LogMessageCallback),
}

impl Sink {
    /// The FMI edition the instance was instantiated through.
    pub fn edition(self) -> Edition {
        match self {
            Sink::Fmi2(_) => Edition::Fmi2,
            Sink::Fmi3(_) => Edition::Fmi3,
        }
    }

    /// Whether a logger was given.
    pub fn is_some(self) -> bool {
        match self {
            Sink::Fmi2(l) => l.is_some(),
            Sink::Fmi3(l) => l.is_some(),
        }
    }
}

/// The calling instance: copies of its logger, name and categories, pointers to its resource
/// location and slot (both owned by the instance, alive for the call).
#[derive(Clone, Copy)]
pub(crate) struct Context {
    pub(crate) id: usize,
    pub(crate) name: *const c_char,
    pub(crate) logger: Sink,
    pub(crate) env: fmi2ComponentEnvironment,
    pub(crate) categories: [bool; 4],
    /// NULL when `fmi2Instantiate` (or `fmi3InstantiateCoSimulation`) got none.
    pub(crate) resource_location: *const c_char,
    pub(crate) stop_time: Option<f64>,
    pub(crate) slot: *const Slot,
}

thread_local! {
    static CURRENT: Cell<Option<Context>> = const { Cell::new(None) };
}

/// Restores the previous context when the call ends (also when it unwinds).
pub(crate) struct Entered(Option<Context>);

impl Drop for Entered {
    fn drop(&mut self) {
        CURRENT.with(|c| c.set(self.0));
    }
}

/// Makes `ctx` the current context until the returned guard is dropped.
pub(crate) fn enter(ctx: Context) -> Entered {
    Entered(CURRENT.with(|c| c.replace(Some(ctx))))
}

fn current() -> Option<Context> {
    CURRENT.with(|c| c.get())
}

/// An identifier of the calling instance, unique among the live instances of the library.
pub fn instance_id() -> Option<usize> {
    current().map(|c| c.id)
}

/// The FMI edition the calling instance was instantiated through.
pub fn edition() -> Option<Edition> {
    current().map(|c| c.logger.edition())
}

/// The `fmuResourceLocation` the calling instance was instantiated with (a URI, as given), or
/// for an FMI 3.0 instance its `resourcePath` (a file system path, as given).
pub fn resource_location() -> Option<String> {
    let c = current()?;
    if c.resource_location.is_null() {
        return None;
    }
    // SAFETY: it points to the instance's own NUL-terminated copy, alive during the call.
    Some(
        unsafe { CStr::from_ptr(c.resource_location) }
            .to_string_lossy()
            .into_owned(),
    )
}

/// The stop time the calling instance was given in `fmi2SetupExperiment` (or
/// `fmi3EnterInitializationMode`), if any.
pub fn stop_time() -> Option<f64> {
    current().and_then(|c| c.stop_time)
}

/// Runs `f` on the calling instance's slot (`None` outside a call).
pub fn with_slot<R>(f: impl FnOnce(&mut Option<Box<dyn Any + Send>>) -> R) -> Option<R> {
    let c = current()?;
    // SAFETY: the slot is owned by the instance (behind an Arc that the instance holds for its
    // whole life) and is only ever reached through this shared reference and its lock.
    let slot = unsafe { &*c.slot };
    let mut guard = slot.lock().unwrap_or_else(|e| e.into_inner());
    Some(f(&mut guard))
}

/// Sends a message to a master's logger in one of the [`crate::instance::LOG_CATEGORIES`]
/// (by index), if the logger exists and the category is on. For FMI 2.0 `%` is escaped (the
/// logger is printf-like); for FMI 3.0 `#` is (the standard's escape of value references).
pub(crate) fn log_to(
    logger: Sink,
    env: fmi2ComponentEnvironment,
    name: *const c_char,
    categories: &[bool; 4],
    status: fmi2Status,
    category: usize,
    message: &str,
) {
    if !logger.is_some() || !categories[category] {
        return;
    }
    let cat = CString::new(crate::instance::LOG_CATEGORIES[category].0).unwrap_or_default();
    let message = message.replace('\0', " ");
    match logger {
        Sink::Fmi2(Some(logger)) => {
            let msg = CString::new(message.replace('%', "%%")).unwrap_or_default();
            // SAFETY: the logger was given by the master for this purpose; all strings are
            // valid and NUL-terminated for the duration of the call.
            unsafe { logger(env, name, status, cat.as_ptr(), msg.as_ptr()) };
        }
        Sink::Fmi3(Some(logger)) => {
            let msg = CString::new(message.replace('#', "##")).unwrap_or_default();
            // SAFETY: as above; the FMI 3 logger takes no instance name and no format.
            unsafe { logger(env, fmi3Status::from(status), cat.as_ptr(), msg.as_ptr()) };
        }
        _ => {}
    }
}

fn log(status: fmi2Status, category: usize, message: &str) -> bool {
    let Some(c) = current() else { return false };
    log_to(
        c.logger,
        c.env,
        c.name,
        &c.categories,
        status,
        category,
        message,
    );
    true
}

/// Logs a warning through the calling instance's logger (`logStatusWarning`); `false` outside a
/// call.
pub fn warning(message: &str) -> bool {
    log(fmi2Status::fmi2Warning, 0, message)
}

/// Logs an error through the calling instance's logger (`logStatusError`).
pub fn error(message: &str) -> bool {
    log(fmi2Status::fmi2Error, 1, message)
}

/// Logs an informative message (status OK) in the `logCalls` category, which is on only when
/// the master turned logging on.
pub fn info(message: &str) -> bool {
    log(fmi2Status::fmi2OK, 3, message)
}
