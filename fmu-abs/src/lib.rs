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

use controller::{Case, Controller, Measurements, Params};
use fmi2cs::{Io, Model, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

fmi2cs::variable_table! {
    /// The controller's variables; the discriminant is the value reference.
    pub enum Var {
        // Inputs (the contract: these names are what a third-party controller must offer).
        V = Variable::input("v", 0.0, "m/s").describe("Vehicle speed (forward positive)"),
        OmegaFront = Variable::input("omega_front", 0.0, "rad/s").describe("Front axle spin rate"),
        OmegaRear = Variable::input("omega_rear", 0.0, "rad/s").describe("Rear axle spin rate"),
        Theta = Variable::input("theta", 0.0, "rad").describe("Body pitch angle, nose-down positive"),
        ThetaDot = Variable::input("theta_dot", 0.0, "rad/s").describe("Body pitch rate, nose-down positive"),
        // Outputs.
        BrakeTorqueFront = Variable::discrete_output("brake_torque_front", "N.m")
            .describe("Brake torque demanded at the front axle (>= 0)"),
        BrakeTorqueRear = Variable::discrete_output("brake_torque_rear", "N.m")
            .describe("Brake torque demanded at the rear axle (>= 0)"),
        SuspensionForceFront = Variable::discrete_output("suspension_force_front", "N")
            .describe("Active suspension force demanded at the front axle, positive up on the body"),
        SuspensionForceRear = Variable::discrete_output("suspension_force_rear", "N")
            .describe("Active suspension force demanded at the rear axle, positive up on the body"),
        BrakeAppliedFront = Variable::boolean_output("brake_applied_front")
            .describe("ABS relay state of the front axle (true = brake applied)"),
        BrakeAppliedRear = Variable::boolean_output("brake_applied_rear")
            .describe("ABS relay state of the rear axle (true = brake applied)"),
        SlipEstimateFront = Variable::discrete_output("slip_estimate_front", "")
            .describe("Front slip the controller computed at the latest sample"),
        SlipEstimateRear = Variable::discrete_output("slip_estimate_rear", "")
            .describe("Rear slip the controller computed at the latest sample"),
        // Parameters.
        CaseNumber = Variable::integer_parameter("case", 2).range(1.0, 5.0)
            .describe("Study case of Table 1: 1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch, 5 ABS + under-pitch (paper, Table 1)"),
        SlipRelease = Variable::parameter("slip_release", 0.30, "").range(0.0, 1.0)
            .describe("Slip at which the ABS releases the brake (paper text: 0.3)"),
        SlipApply = Variable::parameter("slip_apply", 0.18, "").range(0.0, 1.0)
            .describe("Slip at which the ABS re-applies the brake (paper text: 0.18); must be below slip_release"),
        BrakeTorqueMaxFront = Variable::parameter("brake_torque_max_front", 3000.0, "N.m").range(0.0, 1e5)
            .describe("Front axle brake torque when applied (project default: enough to lock the wheels, so the ABS cycles)"),
        BrakeTorqueMaxRear = Variable::parameter("brake_torque_max_rear", 1500.0, "N.m").range(0.0, 1e5)
            .describe("Rear axle brake torque when applied (project default: enough to lock the wheels)"),
        WheelRadius = Variable::parameter("wheel_radius", 0.30, "m").range(0.05, 2.0)
            .describe("Wheel rolling radius used for the slip (project default; must match the vehicle)"),
        SlipVelocityFloor = Variable::parameter("slip_velocity_floor", 0.5, "m/s").range(1e-3, 10.0)
            .describe("Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default, keeps the slip finite at standstill)"),
        SuspensionForce = Variable::parameter("suspension_force", 2000.0, "N").range(0.0, 1e5)
            .describe("Active suspension force per axle (paper text: 2000 N per wheel)"),
        AntiPitchBand = Variable::parameter("anti_pitch_band", 0.25f64 * std::f64::consts::PI / 180.0, "rad")
            .range(1e-6, 1.0)
            .describe("Anti-pitch (case 4): u_front = -u_rear = suspension_force * clip(theta / anti_pitch_band, -1, 1) (project default 0.25 deg)"),
        SamplePeriod = Variable::parameter("sample_period", 1e-3, "s").range(1e-7, 10.0)
            .describe("Controller sample period; outputs change only at sample instants (project default: the default communication step)"),
    }
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "abs",
    model_name: "abs",
    description: "Vehicle dynamics controller: ABS slip relay per axle, active suspension, anti-pitch and under-pitch (sampled)",
    author: "crash co-simulation FMUs project",
    version: env!("CARGO_PKG_VERSION"),
    default_start: 0.0,
    default_stop: 2.0,
    default_step: 1e-3,
    can_interpolate_inputs: false,
};

/// The FMU's model: the controller plus its sampling clock.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Abs {
    controller: Controller,
    t0: f64,
    period: f64,
    /// Index of the next sample instant to process.
    next_sample: u64,
}

fn measurements(io: &Io) -> Measurements {
    Measurements {
        v: io.real(Var::V),
        omega_front: io.real(Var::OmegaFront),
        omega_rear: io.real(Var::OmegaRear),
        theta: io.real(Var::Theta),
        theta_dot: io.real(Var::ThetaDot),
    }
}

impl Abs {
    /// The controller (relays and latest commands).
    pub fn controller(&self) -> &Controller {
        &self.controller
    }
}

impl Model for Abs {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        Var::TABLE
    }

    fn initialize(io: &Io, t0: f64) -> Result<Self, String> {
        let params = Params {
            case: Case::from_number(io.integer(Var::CaseNumber))?,
            slip_release: io.real(Var::SlipRelease),
            slip_apply: io.real(Var::SlipApply),
            brake_torque_max_front: io.real(Var::BrakeTorqueMaxFront),
            brake_torque_max_rear: io.real(Var::BrakeTorqueMaxRear),
            wheel_radius: io.real(Var::WheelRadius),
            slip_velocity_floor: io.real(Var::SlipVelocityFloor),
            suspension_force: io.real(Var::SuspensionForce),
            anti_pitch_band: io.real(Var::AntiPitchBand),
        };
        let mut controller = Controller::new(params)?;
        // Outputs during initialization: what the sample at t0 gives. The sample itself is taken
        // (again, with the inputs valid then) by the first fmi2DoStep.
        let mut preview = controller.clone();
        preview.sample(&measurements(io));
        controller.commands = preview.commands;
        Ok(Abs {
            controller,
            t0,
            period: io.real(Var::SamplePeriod),
            next_sample: 0,
        })
    }

    fn step(&mut self, io: &Io, t: f64, h: f64) -> Result<(), String> {
        let end = t + h - 1e-9 * self.period;
        let m = measurements(io);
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
        let c = &self.controller.commands;
        io.set_real(Var::BrakeTorqueFront, c.brake_torque_front);
        io.set_real(Var::BrakeTorqueRear, c.brake_torque_rear);
        io.set_real(Var::SuspensionForceFront, c.suspension_force_front);
        io.set_real(Var::SuspensionForceRear, c.suspension_force_rear);
        io.set_boolean(Var::BrakeAppliedFront, c.brake_applied_front);
        io.set_boolean(Var::BrakeAppliedRear, c.brake_applied_rear);
        io.set_real(Var::SlipEstimateFront, c.slip_front);
        io.set_real(Var::SlipEstimateRear, c.slip_rear);
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(Abs);

#[cfg(test)]
mod tests;
