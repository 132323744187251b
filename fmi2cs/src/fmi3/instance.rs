//! The FMI 3.0 Co-Simulation state machine: the calls whose FMI 3.0 form differs from FMI 2.0,
//! on the shared [`Instance`].
//!
//! The FMU has no Event Mode (`hasEventMode="false"`), so an FMI 3.0 instance lives in the
//! states Instantiated, InitializationMode, StepMode and Terminated; those are the FMI 2.0
//! states Instantiated, InitializationMode, StepComplete and Terminated of the shared instance
//! ([`State::name_in`](crate::instance::State::name_in) names them). A model failure in
//! `fmi3DoStep` moves the instance to Terminated, as the standard says of a call that returns
//! `fmi3Error` (the shared Error state, with the same calls allowed: reads, FMU states,
//! `fmi3Reset`, `fmi3FreeInstance`). A call the state machine does not allow, or arguments that
//! are wrong, are refused with a logged reason and change nothing, as in FMI 2.0.
//!
//! The sets of states in which each `fmi3*` call is allowed are [`allowed`]; the calls of the
//! features the FMU does not have are refused by [`Instance::refuse_feature`].

use crate::instance::{allowed as shared, CallResult, Instance};
use crate::Model;

/// The states (of the shared instance) in which each FMI 3.0 Co-Simulation call is allowed.
pub mod allowed {
    use super::shared;
    pub const SET_DEBUG_LOGGING: u32 = shared::SET_DEBUG_LOGGING;
    /// `fmi3EnterInitializationMode` (which also takes the experiment): Instantiated.
    pub const ENTER_INIT: u32 = shared::ENTER_INIT;
    pub const EXIT_INIT: u32 = shared::EXIT_INIT;
    /// StepMode (StepDiscarded is never entered: the FMU does not return `fmi3Discard`).
    pub const TERMINATE: u32 = shared::TERMINATE;
    pub const RESET: u32 = shared::RESET;
    /// InitializationMode, StepMode, Terminated.
    pub const GET: u32 = shared::GET;
    /// Instantiated, InitializationMode, StepMode.
    pub const SET: u32 = shared::SET;
    pub const FMU_STATE: u32 = shared::GET_FMU_STATE;
    pub const DIRECTIONAL: u32 = shared::DIRECTIONAL;
    /// StepMode, Terminated.
    pub const GET_OUTPUT_DERIVATIVES: u32 = shared::GET_OUTPUT_DERIVATIVES;
    /// StepMode.
    pub const DO_STEP: u32 = shared::DO_STEP;
    /// `fmi3GetClock` / `fmi3SetClock`: Event Mode only (clocks are active only there; "during
    /// Step Mode, clocked variables can not be set or get"), which this FMU has not: no state.
    pub const CLOCK: u32 = 0;
    /// `fmi3Get`/`fmi3SetInterval*`, `fmi3Get`/`fmi3SetShift*`: Initialization Mode (and Event
    /// Mode).
    pub const CLOCK_INTERVAL: u32 = shared::EXIT_INIT;
}

/// What `fmi3DoStep` reports besides its status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl<M: Model> Instance<M> {
    /// `fmi3EnterInitializationMode(toleranceDefined, tolerance, startTime, stopTimeDefined,
    /// stopTime)`: the experiment is checked and kept (what `fmi2SetupExperiment` does), then
    /// the instance is in InitializationMode. A refusal keeps the instance in Instantiated with
    /// its experiment unchanged.
    pub fn enter_initialization_mode_with(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        let call = "fmi3EnterInitializationMode";
        self.check_state(call, allowed::ENTER_INIT)?;
        self.set_experiment(call, tolerance, start, stop)?;
        self.enter_initialization_mode()
    }

    /// `fmi3DoStep(t, h)`: one step, after which the FMU never asks for event handling, never
    /// asks to terminate and never returns early; `lastSuccessfulTime` is `t + h` after a
    /// successful step and the FMU's time (unchanged) after a refused or failed one.
    pub fn do_step_fmi3(&mut self, t: f64, h: f64) -> (CallResult, StepOutcome) {
        let result = self.do_step(t, h);
        let outcome = StepOutcome {
            event_handling_needed: false,
            terminate_simulation: false,
            early_return: false,
            last_successful_time: self.time(),
        };
        (result, outcome)
    }

    /// Refuses `call`, which needs `feature` (something this FMU does not have, named as the
    /// modelDescription says it, e.g. `hasEventMode="false"`), after the checks every call
    /// gets: the state is named in the message.
    pub fn refuse_feature(&self, call: &str, feature: &str) -> CallResult {
        Err(self.error(&format!(
            "{call}: refused in state {}: {feature}",
            self.state_name()
        )))
    }

    /// The calls on variables of a type this FMU has none of (Float32, Int8, ..., String,
    /// Binary, Clock): allowed in the states `allowed`, an empty call succeeds, otherwise the
    /// first value reference is named: as a variable of another type, or as unknown.
    pub fn refuse_type(
        &self,
        call: &str,
        ty_name: &str,
        allowed: u32,
        vrs: &[crate::ValueRef],
    ) -> CallResult {
        self.check_state(call, allowed)?;
        let Some(&vr) = vrs.first() else {
            return Ok(());
        };
        let table = M::variables();
        let known = table
            .get(vr as usize)
            .or((vr == super::time_vr::<M>()).then_some(&super::TIME))
            .or(super::input_derivative::<M>(vr).map(|d| &d.var));
        Err(self.error(&match known {
            Some(v) => format!(
                "{call}: value reference {vr} is {} of type {}, not {ty_name} (this FMU has no {ty_name} variables)",
                v.name,
                v.ty.name_in(self.edition())
            ),
            None => format!(
                "{call}: unknown value reference {vr} (this FMU has no {ty_name} variables)"
            ),
        }))
    }
}
