//! The calls that move an instance through its states: debug logging, set-up,
//! initialization, termination, reset, stepping and FMU states.

use super::{allowed, check_snapshot, CallResult, Instance, Snapshot, State, LOG_CATEGORIES};
use crate::vars::Causality;
use crate::Model;

impl<M: Model> Instance<M> {
    // ---- debug logging -----------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        let call = self.call_name("fmi2SetDebugLogging", "fmi3SetDebugLogging");
        self.check_state(call, allowed::SET_DEBUG_LOGGING)?;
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
                        "{call}: unknown log category \"{c}\" (known: {})",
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
        self.set_experiment("fmi2SetupExperiment", tolerance, start, stop)
    }

    /// Checks and keeps the experiment's tolerance, start and stop time (of
    /// `fmi2SetupExperiment` or `fmi3EnterInitializationMode`, named `call`).
    pub(crate) fn set_experiment(
        &mut self,
        call: &str,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        if !start.is_finite() {
            return Err(self.error(&format!("{call}: startTime = {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(self.error(&format!(
                    "{call}: stopTime = {stop} must be finite and >= startTime = {start}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(self.error(&format!("{call}: tolerance = {tol} must be > 0")));
            }
        }
        self.snap.start_time = start;
        self.snap.time = start;
        self.snap.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        let call = self.call_name("fmi2EnterInitializationMode", "fmi3EnterInitializationMode");
        self.check_state(call, allowed::ENTER_INIT)?;
        self.snap.state = State::InitializationMode;
        Ok(())
    }

    /// Checks every parameter and input against its declared range, then builds the model.
    pub(super) fn build_model(&self, call: &str) -> CallResult<M> {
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
        let call = self.call_name("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        self.check_state(call, allowed::EXIT_INIT)?;
        self.maybe_panic(call);
        let model = self.build_model(call)?;
        model.outputs(&mut self.snap.io);
        self.snap.model = Some(model);
        self.snap.state = State::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        let call = self.call_name("fmi2Terminate", "fmi3Terminate");
        self.check_state(call, allowed::TERMINATE)?;
        self.snap.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> CallResult {
        let call = self.call_name("fmi2Reset", "fmi3Reset");
        self.check_state(call, allowed::RESET)?;
        self.snap = Self::fresh();
        Ok(())
    }

    // ---- stepping ----------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let call = self.call_name("fmi2DoStep", "fmi3DoStep");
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
                    "{call}: step to {} would pass stopTime = {stop} set in {}",
                    t + h,
                    self.call_name("fmi2SetupExperiment", "fmi3EnterInitializationMode")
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
        let call = self.call_name("fmi2GetFMUstate", "fmi3GetFMUState");
        self.check_state(call, allowed::GET_FMU_STATE)?;
        Ok(self.snap.clone())
    }

    pub fn set_fmu_state(&mut self, snap: &Snapshot<M>) -> CallResult {
        let call = self.call_name("fmi2SetFMUstate", "fmi3SetFMUState");
        self.check_state(call, allowed::SET_FMU_STATE)?;
        if let Err(e) = check_snapshot(snap, self.edition()) {
            return Err(self.error(&format!("{call}: {e}")));
        }
        self.snap = snap.clone();
        Ok(())
    }
}
