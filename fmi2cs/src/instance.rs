//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a [`Model`], in safe Rust.
//!
//! The C functions in [`crate::ffi`] check pointers and turn arrays into slices; everything else
//! (states, value references, ranges, time, logging) is decided here.
//!
//! The same instance serves the FMI 3.0 edition ([`crate::fmi3`]): an instance remembers the
//! [`Edition`] it was instantiated through, which names its calls and states in messages and
//! decides where its messages go. The FMI 3.0 Co-Simulation states without events are the
//! FMI 2.0 ones under other names ([`State::name_in`]).
//!
//! A refused call (wrong state, unknown value reference, NaN, a constant, a parameter after
//! initialization, a bad time) changes nothing, logs why and returns `fmi2Error`: the instance
//! stays in its state and a master may go on. A failure inside the model during `fmi2DoStep`
//! moves the instance to the Error state, from which only reads, `fmi2SetFMUstate`, `fmi2Reset`
//! and `fmi2FreeInstance` are accepted. A panic moves it to Fatal.

use crate::context::Sink;
use crate::fmi3::types::fmi3LogMessageCallback;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

use crate::{Io, Model};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

mod lifecycle;
mod serialized;
#[cfg(test)]
pub(crate) mod tests;
mod values;

pub use serialized::{check_snapshot, deserialize_state, serialize_state};

/// The states of the FMI 2.0 Co-Simulation state machine that this layer can be in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

/// The FMI edition an instance was instantiated through (`fmi2Instantiate` or
/// `fmi3InstantiateCoSimulation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Edition {
    Fmi2,
    Fmi3,
}

impl Edition {
    /// The name of a call in this edition: `fmi2` or `fmi3` before `base` (`"DoStep"`).
    /// Static, so that naming a call costs nothing when nothing is logged.
    pub const fn pick(self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self {
            Edition::Fmi2 => fmi2,
            Edition::Fmi3 => fmi3,
        }
    }
}

impl State {
    /// The state's name in `edition`: FMI 3.0 calls StepComplete StepMode, and an instance whose
    /// model failed (Error) is in Terminated, as the FMI 3.0 standard says of an `fmi3Error`.
    pub fn name_in(self, edition: Edition) -> &'static str {
        match (edition, self) {
            (Edition::Fmi3, State::StepComplete) => "StepMode",
            (Edition::Fmi3, State::StepFailed) => "StepDiscarded",
            (Edition::Fmi3, State::Error) => "Terminated (after an error)",
            _ => self.name(),
        }
    }

    /// The state's FMI 2.0 name.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    const fn bit(self) -> u32 {
        1 << (self as u32)
    }
}

/// Sets of states in which each call is allowed (FMI 2.0, section 4.2.4).
pub mod allowed {
    use super::State::*;
    const fn set(states: &[super::State]) -> u32 {
        let mut m = 0;
        let mut i = 0;
        while i < states.len() {
            m |= states[i].bit();
            i += 1;
        }
        m
    }
    /// Every state but Fatal (after which only fmi2FreeInstance is accepted).
    const NOT_FATAL: u32 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    /// Where values can be read: from initialization on, in Error for debugging.
    const READABLE: u32 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET_DEBUG_LOGGING: u32 = NOT_FATAL;
    pub const SETUP_EXPERIMENT: u32 = set(&[Instantiated]);
    pub const ENTER_INIT: u32 = set(&[Instantiated]);
    pub const EXIT_INIT: u32 = set(&[InitializationMode]);
    pub const TERMINATE: u32 = set(&[StepComplete, StepFailed]);
    pub const RESET: u32 = NOT_FATAL;
    pub const GET: u32 = READABLE;
    pub const SET: u32 = set(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_FMU_STATE: u32 = NOT_FATAL;
    pub const SET_FMU_STATE: u32 = GET_FMU_STATE;
    pub const FREE_FMU_STATE: u32 = GET_FMU_STATE;
    pub const SERIALIZE: u32 = GET_FMU_STATE;
    pub const DIRECTIONAL: u32 = READABLE;
    pub const SET_INPUT_DERIVATIVES: u32 = set(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_OUTPUT_DERIVATIVES: u32 = set(&[StepComplete, StepFailed, Terminated, Error]);
    pub const DO_STEP: u32 = set(&[StepComplete]);
    /// `fmi2CancelStep` needs StepInProgress, which a synchronous FMU never enters.
    pub const CANCEL_STEP: u32 = 0;
    pub const GET_STATUS: u32 = set(&[StepComplete, StepFailed, Terminated]);
}

/// Log categories declared in the modelDescription.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "Warnings: calls that went through but deserve attention",
    ),
    (
        "logStatusError",
        "Errors: refused calls and model failures, with the reason",
    ),
    (
        "logStatusFatal",
        "Fatal errors: the instance is unusable (for example after a panic)",
    ),
    (
        "logCalls",
        "Every FMI call with its arguments (verbose; off unless loggingOn)",
    ),
];
const CAT_WARNING: usize = 0;
const CAT_ERROR: usize = 1;
const CAT_FATAL: usize = 2;
const CAT_CALLS: usize = 3;

/// The part of an instance that an FMU state captures.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Snapshot<M: Model> {
    pub state: State,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub io: Io,
    pub model: Option<M>,
}

/// The function in which an instance named `name` shall panic, from the value of
/// `FMI2CS_TEST_PANIC`: `FUNCTION` applies to every instance created while it is set,
/// `FUNCTION@NAME` only to the instance called `NAME`. The scoped form keeps the hook away from
/// instances that other code creates meanwhile (a system FMU instantiating the FMUs it holds).
pub(crate) fn panic_hook(value: Option<&str>, name: &str) -> Option<String> {
    let value = value?;
    match value.split_once('@') {
        None => Some(value.to_string()),
        Some((function, only)) => (only == name).then(|| function.to_string()),
    }
}

/// An FMU instance.
pub struct Instance<M: Model> {
    name: CString,
    logger: Sink,
    env: fmi2ComponentEnvironment,
    categories: [bool; 4],
    pub(crate) snap: Snapshot<M>,
    /// Test hook: the name of an FMI function in which the model shall panic on purpose.
    pub(crate) panic_in: Option<String>,
    /// The `fmuResourceLocation` of `fmi2Instantiate` ([`crate::context::resource_location`]).
    resource_location: Option<CString>,
    /// What the model keeps with the instance ([`crate::context::with_slot`]).
    slot: std::sync::Arc<crate::context::Slot>,
}

// The raw environment pointer belongs to the master; the instance itself may move across threads
// (the standard allows an instance to be used from any one thread at a time).
unsafe impl<M: Model> Send for Instance<M> {}

/// Why a call was refused, already logged.
pub type CallResult<T = ()> = Result<T, fmi2Status>;

impl<M: Model> Instance<M> {
    /// A new instance in the Instantiated state, with the table's start values.
    pub fn new(
        name: &str,
        logger: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        Self::with_sink(name, Sink::Fmi2(logger), env, logging_on)
    }

    /// A new instance of the FMI 3.0 edition (`fmi3InstantiateCoSimulation`), logging through
    /// its `logMessage` callback.
    pub fn new_fmi3(
        name: &str,
        log_message: fmi3LogMessageCallback,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        Self::with_sink(name, Sink::Fmi3(log_message), env, logging_on)
    }

    fn with_sink(
        name: &str,
        logger: Sink,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        let name = CString::new(name.replace('\0', "")).unwrap_or_default();
        Instance {
            name,
            logger,
            env,
            categories: [true, true, true, logging_on],
            snap: Self::fresh(),
            panic_in: None,
            resource_location: None,
            slot: Default::default(),
        }
    }

    /// Keeps the `fmuResourceLocation` given to `fmi2Instantiate`.
    pub fn set_resource_location(&mut self, location: Option<&str>) {
        self.resource_location = location.and_then(|l| CString::new(l).ok());
    }

    /// The context the model sees during a call of this instance ([`crate::context`]).
    pub(crate) fn context(&self, id: usize) -> crate::context::Context {
        crate::context::Context {
            id,
            name: self.name.as_ptr(),
            logger: self.logger,
            env: self.env,
            categories: self.categories,
            resource_location: self
                .resource_location
                .as_ref()
                .map_or(std::ptr::null(), |l| l.as_ptr()),
            stop_time: self.snap.stop_time,
            slot: std::sync::Arc::as_ptr(&self.slot),
        }
    }

    fn fresh() -> Snapshot<M> {
        let info = M::info();
        Snapshot {
            state: State::Instantiated,
            time: info.default_start,
            start_time: info.default_start,
            stop_time: None,
            io: Io::from_table(M::variables()),
            model: None,
        }
    }

    /// The instance name as given to `fmi2Instantiate`.
    pub fn name(&self) -> &str {
        self.name.to_str().unwrap_or("")
    }

    pub fn state(&self) -> State {
        self.snap.state
    }

    /// The edition the instance was instantiated through.
    pub fn edition(&self) -> Edition {
        self.logger.edition()
    }

    /// The name of a call in the instance's edition ([`Edition::pick`]).
    #[inline]
    pub fn call_name(&self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        self.edition().pick(fmi2, fmi3)
    }

    /// The name of the current state in the instance's edition.
    pub fn state_name(&self) -> &'static str {
        self.snap.state.name_in(self.edition())
    }

    pub fn time(&self) -> f64 {
        self.snap.time
    }

    /// The values (parameters, inputs, outputs) as the model sees them.
    pub fn io(&self) -> &Io {
        &self.snap.io
    }

    /// The model, once initialized.
    pub fn model(&self) -> Option<&M> {
        self.snap.model.as_ref()
    }

    // ---- logging -------------------------------------------------------------------------

    /// Sends a message to the master's logger (if any). The message is passed pre-formatted with
    /// `%` escaped, since the logger is printf-like.
    pub fn log(&self, status: fmi2Status, category: usize, message: &str) {
        crate::context::log_to(
            self.logger,
            self.env,
            self.name.as_ptr(),
            &self.categories,
            status,
            category,
            message,
        );
    }

    /// Logs an error and returns `fmi2Error` as the refusal.
    pub fn error(&self, message: &str) -> fmi2Status {
        self.log(fmi2Status::fmi2Error, CAT_ERROR, message);
        fmi2Status::fmi2Error
    }

    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::fmi2Warning, CAT_WARNING, message);
    }

    /// Whether call tracing is on (so callers can skip formatting when it is off).
    #[inline]
    pub fn tracing(&self) -> bool {
        self.logger.is_some() && self.categories[CAT_CALLS]
    }

    pub fn trace(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, CAT_CALLS, message);
    }

    /// Logs a message in the Fatal category.
    pub fn log_fatal(&self, message: &str) {
        self.log(fmi2Status::fmi2Fatal, CAT_FATAL, message);
    }

    /// Moves to Fatal (after a panic) and logs why.
    pub fn fatal(&mut self, message: &str) -> fmi2Status {
        self.snap.state = State::Fatal;
        self.log(fmi2Status::fmi2Fatal, CAT_FATAL, message);
        fmi2Status::fmi2Fatal
    }

    /// Checks that `call` is allowed in the current state.
    pub fn check_state(&self, call: &str, allowed: u32) -> CallResult {
        if allowed & self.snap.state.bit() != 0 {
            Ok(())
        } else {
            Err(self.error(&format!(
                "illegal call sequence: {call} in state {}",
                self.state_name()
            )))
        }
    }

    pub(crate) fn maybe_panic(&self, call: &str) {
        if self.panic_in.as_deref() == Some(call) {
            panic!("test hook: panic on purpose in {call}");
        }
    }
}
