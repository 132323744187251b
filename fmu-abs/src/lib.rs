//! `abs`: the vehicle dynamics controller FMU (ABS slip relay per axle, active suspension,
//! anti-pitch, under-pitch), a sampled controller like an ECU.
//!
//! Sampling: the controller samples its inputs at `t_k = t_start + k · sample_period`. A call
//! `fmi2DoStep(t, h)` processes every sample instant in `[t, t + h)` with the inputs the master set
//! for time `t`; the outputs read after the step are those of the latest sample and hold until the
//! next one. With the Gauss-Seidel order controller → vehicle, the plant applies over `[t, t + h)`
//! the command the controller computed from the measurement at `t`. During initialization the
//! outputs are those the sample at `t_start` gives with the current inputs.

pub mod controller;

use controller::{Commands, Controller, Measurements, Params};
use fmi2cs::{Io, Model, ModelInfo, Variable, Variables};
use serde::{Deserialize, Serialize};

/// The controller's variables in value-reference order: inputs, outputs, parameters.
#[derive(fmi2cs::Variables)]
#[fmi(group)]
pub struct Vars {
    inputs: Measurements,
    outputs: Commands,
    params: Params,
}

/// The FMU's model: the controller plus its sampling clock.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Abs {
    controller: Controller,
    t0: f64,
    period: f64,
    /// Index of the next sample instant to process.
    next_sample: u64,
}

impl Abs {
    /// The controller (relays and latest commands).
    pub fn controller(&self) -> &Controller {
        &self.controller
    }
}

impl Model for Abs {
    // FMI 3.0's fixedInternalStepSize: the default sample period (the controller's outputs
    // change only at its sample instants).
    const INFO: ModelInfo = ModelInfo {
        fixed_internal_step: Some("sample_period"),
        ..ModelInfo::new(
            "abs",
            "Vehicle dynamics controller: ABS slip relay per axle, active suspension, anti-pitch and under-pitch (sampled)",
        )
    };

    fn variables() -> &'static [Variable] {
        Vars::table()
    }

    fn initialize(io: &Io, t0: f64) -> Result<Self, String> {
        let params = Params::read(io, Vars::PARAMS);
        let mut controller = Controller::new(params)?;
        // Outputs during initialization: what the sample at t0 gives. The sample itself is taken
        // (again, with the inputs valid then) by the first fmi2DoStep.
        let mut preview = controller.clone();
        preview.sample(&Measurements::read(io, Vars::INPUTS));
        controller.commands = preview.commands;
        Ok(Abs {
            controller,
            t0,
            period: params.sample_period,
            next_sample: 0,
        })
    }

    fn step(&mut self, io: &Io, t: f64, h: f64) -> Result<(), String> {
        let end = t + h - 1e-9 * self.period;
        let m = Measurements::read(io, Vars::INPUTS);
        while self.t0 + self.next_sample as f64 * self.period < end {
            self.controller.sample(&m);
            self.next_sample += 1;
        }
        Ok(())
    }

    fn check_restored(&self) -> Result<(), String> {
        if !(self.period.is_finite() && self.period > 0.0 && self.t0.is_finite()) {
            return Err(format!(
                "sample_period = {} in the restored state must be finite and > 0",
                self.period
            ));
        }
        Controller::new(self.controller.params).map(|_| ())
    }

    fn outputs(&self, io: &mut Io) {
        self.controller.commands.write(io, Vars::OUTPUTS);
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(Abs);

#[cfg(test)]
mod tests;
