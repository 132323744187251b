//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a [`Model`], in safe Rust.
//!
//! The C functions in [`crate::ffi`] check pointers and turn arrays into slices; everything else
//! (states, value references, ranges, time, logging) is decided here.
//!
//! A refused call (wrong state, unknown value reference, NaN, a constant, a parameter after
//! initialization, a bad time) changes nothing, logs why and returns `fmi2Error`: the instance
//! stays in its state and a master may go on. A failure inside the model during `fmi2DoStep`
//! moves the instance to the Error state, from which only reads, `fmi2SetFMUstate`, `fmi2Reset`
//! and `fmi2FreeInstance` are accepted. A panic moves it to Fatal.

use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use crate::vars::{Causality, VarType, Variable};
use crate::{Io, Model, ValueRef};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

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

impl State {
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
    pub const SET_DEBUG_LOGGING: u32 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SETUP_EXPERIMENT: u32 = set(&[Instantiated]);
    pub const ENTER_INIT: u32 = set(&[Instantiated]);
    pub const EXIT_INIT: u32 = set(&[InitializationMode]);
    pub const TERMINATE: u32 = set(&[StepComplete, StepFailed]);
    pub const RESET: u32 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const GET: u32 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET: u32 = set(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_FMU_STATE: u32 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET_FMU_STATE: u32 = GET_FMU_STATE;
    pub const FREE_FMU_STATE: u32 = GET_FMU_STATE;
    pub const SERIALIZE: u32 = GET_FMU_STATE;
    pub const DIRECTIONAL: u32 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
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

/// An FMU instance.
pub struct Instance<M: Model> {
    name: CString,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    categories: [bool; 4],
    pub(crate) snap: Snapshot<M>,
    /// Test hook: the name of an FMI function in which the model shall panic on purpose.
    pub(crate) panic_in: Option<String>,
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
        let name = CString::new(name.replace('\0', "")).unwrap_or_default();
        Instance {
            name,
            logger,
            env,
            categories: [true, true, true, logging_on],
            snap: Self::fresh(),
            panic_in: None,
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
        let Some(logger) = self.logger else { return };
        if !self.categories[category] {
            return;
        }
        let cat = CString::new(LOG_CATEGORIES[category].0).unwrap_or_default();
        let msg = CString::new(message.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
        // SAFETY: the logger was given by the master for this purpose; all strings are valid and
        // NUL-terminated for the duration of the call.
        unsafe {
            logger(
                self.env,
                self.name.as_ptr(),
                status,
                cat.as_ptr(),
                msg.as_ptr(),
            )
        };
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
                self.snap.state.name()
            )))
        }
    }

    pub(crate) fn maybe_panic(&self, call: &str) {
        if self.panic_in.as_deref() == Some(call) {
            panic!("test hook: panic on purpose in {call}");
        }
    }

    // ---- debug logging -----------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.check_state("fmi2SetDebugLogging", allowed::SET_DEBUG_LOGGING)?;
        if categories.is_empty() {
            self.categories = [on; 4];
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(self.error(&format!(
                        "fmi2SetDebugLogging: unknown log category \"{c}\" (known: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        for i in idx {
            self.categories[i] = on;
        }
        Ok(())
    }

    // ---- set-up and initialization ----------------------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        self.check_state("fmi2SetupExperiment", allowed::SETUP_EXPERIMENT)?;
        if !start.is_finite() {
            return Err(self.error(&format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            )));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(self.error(&format!(
                    "fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(self.error(&format!(
                    "fmi2SetupExperiment: tolerance = {tol} must be > 0"
                )));
            }
        }
        self.snap.start_time = start;
        self.snap.time = start;
        self.snap.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.check_state("fmi2EnterInitializationMode", allowed::ENTER_INIT)?;
        self.snap.state = State::InitializationMode;
        Ok(())
    }

    /// Checks every parameter and input against its declared range, then builds the model.
    fn build_model(&self, call: &str) -> CallResult<M> {
        for (vr, var) in M::variables().iter().enumerate() {
            if matches!(var.causality, Causality::Parameter | Causality::Input) {
                if let Err(e) = var.check_range(self.snap.io.raw(vr)) {
                    return Err(self.error(&format!("{call}: {e}")));
                }
            }
        }
        M::initialize(&self.snap.io, self.snap.start_time)
            .map_err(|e| self.error(&format!("{call}: {e}")))
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.check_state("fmi2ExitInitializationMode", allowed::EXIT_INIT)?;
        self.maybe_panic("fmi2ExitInitializationMode");
        let model = self.build_model("fmi2ExitInitializationMode")?;
        model.outputs(&mut self.snap.io);
        self.snap.model = Some(model);
        self.snap.state = State::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.check_state("fmi2Terminate", allowed::TERMINATE)?;
        self.snap.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> CallResult {
        self.check_state("fmi2Reset", allowed::RESET)?;
        self.snap = Self::fresh();
        Ok(())
    }

    // ---- get and set -------------------------------------------------------------------------

    fn variable(&self, call: &str, vr: ValueRef, ty: VarType) -> CallResult<&'static Variable> {
        let table = M::variables();
        match table.get(vr as usize) {
            Some(v) if v.ty == ty => Ok(v),
            Some(v) => Err(self.error(&format!(
                "{call}: value reference {vr} is {} of type {}, not {}",
                v.name,
                v.ty.as_str(),
                ty.as_str()
            ))),
            None => Err(self.error(&format!(
                "{call}: unknown value reference {vr} (this FMU has 0..{})",
                table.len().saturating_sub(1)
            ))),
        }
    }

    /// During initialization, outputs are calculated from the current parameters and inputs.
    fn refresh_initial_outputs(&mut self, call: &str) -> CallResult {
        if self.snap.state == State::InitializationMode {
            let model = self.build_model(call)?;
            model.outputs(&mut self.snap.io);
        }
        Ok(())
    }

    /// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean`: values go to `out` through `put`.
    pub fn get(
        &mut self,
        call: &str,
        ty: VarType,
        vrs: &[ValueRef],
        mut put: impl FnMut(usize, f64),
    ) -> CallResult {
        self.check_state(call, allowed::GET)?;
        let mut reads_calculated = false;
        for &vr in vrs {
            let var = self.variable(call, vr, ty)?;
            reads_calculated |= matches!(
                var.causality,
                Causality::Output | Causality::CalculatedParameter
            );
        }
        if reads_calculated {
            self.refresh_initial_outputs(call)?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            put(i, self.snap.io.raw(vr as usize));
        }
        Ok(())
    }

    /// `fmi2SetReal` / `fmi2SetInteger` / `fmi2SetBoolean`. All values are checked before any is
    /// written, so a refused call leaves every value as it was.
    pub fn set(&mut self, call: &str, ty: VarType, vrs: &[ValueRef], values: &[f64]) -> CallResult {
        self.check_state(call, allowed::SET)?;
        let after_init = self.snap.state == State::StepComplete;
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.variable(call, vr, ty)?;
            if !var.settable(after_init) {
                let why = match (var.causality, var.variability) {
                    (_, crate::Variability::Constant) => "it is a constant".to_string(),
                    (Causality::Parameter, _) => format!(
                        "it is a {} parameter and the instance is in state {} (set parameters before fmi2ExitInitializationMode)",
                        var.variability.as_str(),
                        self.snap.state.name()
                    ),
                    (c, _) => format!("its causality is {}", c.as_str()),
                };
                return Err(
                    self.error(&format!("{call}: cannot set {} (vr {vr}): {why}", var.name))
                );
            }
            if !value.is_finite() {
                return Err(self.error(&format!(
                    "{call}: {} = {value} is not a finite number",
                    var.name
                )));
            }
            if var.causality == Causality::Input {
                if let Err(e) = var.check_range(value) {
                    return Err(self.error(&format!("{call}: {e}")));
                }
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.snap.io.set_raw(vr as usize, value);
        }
        Ok(())
    }

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[ValueRef],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let call = "fmi2SetRealInputDerivatives";
        self.check_state(call, allowed::SET_INPUT_DERIVATIVES)?;
        if !M::info().can_interpolate_inputs && !vrs.is_empty() {
            return Err(self.error(&format!(
                "{call}: this FMU does not interpolate inputs (canInterpolateInputs=\"false\")"
            )));
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let var = self.variable(call, vr, VarType::Real)?;
            if var.causality != Causality::Input {
                return Err(self.error(&format!(
                    "{call}: {} (vr {vr}) is not an input (causality {})",
                    var.name,
                    var.causality.as_str()
                )));
            }
            if order != 1 {
                return Err(self.error(&format!(
                    "{call}: derivative order {order} for {} is not supported (only order 1)",
                    var.name
                )));
            }
            if !value.is_finite() {
                return Err(self.error(&format!(
                    "{call}: derivative of {} = {value} is not finite",
                    var.name
                )));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.snap.io.set_derivative(vr as usize, value);
        }
        Ok(())
    }

    // ---- stepping ----------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let call = "fmi2DoStep";
        self.check_state(call, allowed::DO_STEP)?;
        if self.tracing() {
            self.trace(&format!(
                "{call}(currentCommunicationPoint={t}, communicationStepSize={h})"
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(self.error(&format!(
                "{call}: communicationStepSize = {h} must be > 0 and finite"
            )));
        }
        let now = self.snap.time;
        let tol = 1e-9 * now.abs().max(1.0).max(h);
        if !t.is_finite() || (t - now).abs() > tol {
            return Err(self.error(&format!(
                "{call}: currentCommunicationPoint = {t} does not match the FMU's time {now}"
            )));
        }
        if let Some(stop) = self.snap.stop_time {
            if t + h > stop + tol {
                return Err(self.error(&format!(
                    "{call}: step to {} would pass stopTime = {stop} set in fmi2SetupExperiment",
                    t + h
                )));
            }
        }
        self.maybe_panic(call);
        let snap = &mut self.snap;
        let model = snap.model.as_mut().expect("a model exists in StepComplete");
        match model.step(&snap.io, t, h) {
            Ok(()) => {
                model.outputs(&mut snap.io);
                snap.time = t + h;
                Ok(())
            }
            Err(e) => {
                snap.state = State::Error;
                Err(self.error(&format!("{call} from t = {t} with h = {h} failed: {e}")))
            }
        }
    }

    // ---- FMU state -----------------------------------------------------------------------------

    pub fn get_fmu_state(&self) -> CallResult<Snapshot<M>> {
        self.check_state("fmi2GetFMUstate", allowed::GET_FMU_STATE)?;
        Ok(self.snap.clone())
    }

    pub fn set_fmu_state(&mut self, snap: &Snapshot<M>) -> CallResult {
        self.check_state("fmi2SetFMUstate", allowed::SET_FMU_STATE)?;
        if let Err(e) = check_snapshot(snap) {
            return Err(self.error(&format!("fmi2SetFMUstate: {e}")));
        }
        self.snap = snap.clone();
        Ok(())
    }
}

/// The serialized form: a header that names the FMU and its GUID, a checksum of the snapshot,
/// then the snapshot.
#[derive(Serialize, Deserialize)]
#[serde(bound = "", deny_unknown_fields)]
struct Envelope<M: Model> {
    format: String,
    model_identifier: String,
    guid: String,
    checksum: String,
    snapshot: Snapshot<M>,
}

const FORMAT: &str = "fmi2cs-fmu-state-2";

fn checksum<M: Model>(snap: &Snapshot<M>) -> String {
    let text = serde_json::to_string(snap).expect("an FMU state is always serializable");
    crate::xml::fnv128(&text)
}

/// Serializes an FMU state (JSON with exact float round-trip).
pub fn serialize_state<M: Model>(snap: &Snapshot<M>) -> Vec<u8> {
    let env = Envelope::<M> {
        format: FORMAT.to_string(),
        model_identifier: M::info().model_identifier.to_string(),
        guid: crate::guid::<M>().to_string(),
        checksum: checksum(snap),
        snapshot: snap.clone(),
    };
    serde_json::to_vec(&env).expect("an FMU state is always serializable")
}

/// Checks that a snapshot is one this layer could have taken: a model exists exactly in the
/// states after initialization, the value arrays fit the table, and the model accepts its own
/// restored state.
pub fn check_snapshot<M: Model>(snap: &Snapshot<M>) -> Result<(), String> {
    let needs_model = matches!(
        snap.state,
        State::StepComplete | State::StepFailed | State::Terminated
    );
    if snap.state == State::Fatal {
        return Err("the FMU state was taken in state Fatal".to_string());
    }
    if needs_model && snap.model.is_none() {
        return Err(format!(
            "the FMU state is in state {} but has no model",
            snap.state.name()
        ));
    }
    if !snap.io.fits(M::variables().len()) {
        return Err("the FMU state has the wrong number of variables".to_string());
    }
    if !(snap.time.is_finite() && snap.start_time.is_finite()) {
        return Err("the FMU state has a time that is not finite".to_string());
    }
    if let Some(m) = &snap.model {
        m.check_restored()?;
    }
    Ok(())
}

/// Reads a serialized FMU state; refuses a truncated, foreign or corrupt buffer with a reason.
pub fn deserialize_state<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    let env: Envelope<M> = serde_json::from_slice(bytes)
        .map_err(|e| format!("not a serialized FMU state of this FMU ({e})"))?;
    if env.format != FORMAT {
        return Err(format!(
            "unknown FMU state format \"{}\" (expected \"{FORMAT}\")",
            env.format
        ));
    }
    if env.model_identifier != M::info().model_identifier || env.guid != crate::guid::<M>() {
        return Err(format!(
            "the FMU state belongs to {} {}, not to {} {}",
            env.model_identifier,
            env.guid,
            M::info().model_identifier,
            crate::guid::<M>()
        ));
    }
    if env.checksum != checksum(&env.snapshot) {
        return Err("the FMU state's checksum does not match its content (corrupted)".to_string());
    }
    // The checksum is over the parsed content, so a corruption that parses to the same content
    // (e.g. a flipped letter in the name of an optional field that was null, which serde then
    // ignores) would pass it. The buffer must be exactly what this FMU writes for that content.
    if serialize_state(&env.snapshot) != bytes {
        return Err(
            "the FMU state's bytes differ from what this FMU writes for its content (corrupted)"
                .to_string(),
        );
    }
    check_snapshot(&env.snapshot)?;
    Ok(env.snapshot)
}
