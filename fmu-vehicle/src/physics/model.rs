//! The vehicle plant: its state, construction and outputs.

use super::energy::Energy;
use super::equations::{slip, Corrected, Eval};
use super::io::{Inputs, Outputs};
use super::params::VehicleParams;
use super::rail::RailState;
use serde::{Deserialize, Serialize};

/// Suspension state of one axle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Axle {
    /// Suspension travel from static, m, extension positive. Equal to the vertical
    /// displacement of the body attachment point while the wheel is on the road.
    pub(super) travel: f64,
    /// Wheel off the road (massless wheel hangs from the suspension).
    pub(super) lifted: bool,
}

/// The 3-DOF vehicle dynamics-crash plant (body x, z, θ plus the two axle spins).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Vehicle {
    pub(super) params: VehicleParams,
    pub(super) time: f64,
    /// (x, z, θ)
    pub(super) pos: [f64; 3],
    /// (v, ż, θ̇)
    pub(super) vel: [f64; 3],
    /// (ω_f, ω_r)
    pub(super) omega: [f64; 2],
    pub(super) axles: [Axle; 2],
    pub(super) rails: [RailState; 2],
    /// CG position at first contact.
    pub(super) contact_x: Option<f64>,
    pub(super) eval: Eval,
    pub(super) energy: Energy,
    pub(super) energy_initial: f64,
}

impl Vehicle {
    /// Builds the plant at static equilibrium (x = z = θ = 0), moving at `v0` with the wheels
    /// rolling without slip. Fails with the message of [`VehicleParams::validate`].
    pub fn new(params: VehicleParams) -> Result<Self, String> {
        params.validate()?;
        let omega0 = params.v0 / params.wheel_radius;
        let mut vehicle = Vehicle {
            time: 0.0,
            pos: [0.0; 3],
            vel: [params.v0, 0.0, 0.0],
            omega: [omega0; 2],
            axles: [Axle::default(); 2],
            rails: [RailState::default(); 2],
            contact_x: None,
            eval: Eval::default(),
            energy: Energy::default(),
            energy_initial: 0.0,
            params,
        };
        vehicle.reset_initial_state();
        Ok(vehicle)
    }

    /// Evaluates the forces at the current state and takes the current energy as the initial one.
    fn reset_initial_state(&mut self) {
        let vel = self.velocities();
        self.evaluate::<Corrected>(&Inputs::default(), vel);
        self.energy_initial = self.kinetic_energy() + self.potential_energy();
    }

    /// Parameters in use.
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Body position `[x, z, θ]` (m, m, rad) and velocity `[v, ż, θ̇]`, the integrated state.
    pub fn body_state(&self) -> ([f64; 3], [f64; 3]) {
        (self.pos, self.vel)
    }

    pub(super) fn velocities(&self) -> [f64; 5] {
        [
            self.vel[0],
            self.vel[1],
            self.vel[2],
            self.omega[0],
            self.omega[1],
        ]
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let p = &self.params;
        let e = &self.eval;
        let [x, z, theta] = self.pos;
        let [v, z_dot, theta_dot] = self.vel;
        let kinetic = self.kinetic_energy();
        let potential = self.potential_energy();
        let rail = self.rail_energy();
        let en = &self.energy;
        let imbalance = kinetic + potential + en.damper + en.brake + en.tyre + rail
            - en.actuator
            - self.energy_initial;
        let (tip_upper, tip_lower) = super::rail_tip_travel(p, x, theta);
        Outputs {
            x,
            v,
            a: e.total(0) / p.mass,
            z,
            z_dot,
            z_ddot: e.total(1) / p.mass,
            theta,
            theta_dot,
            theta_ddot: e.total(2) / p.pitch_inertia,
            omega_front: self.omega[0],
            omega_rear: self.omega[1],
            slip_front: slip(p, v, self.omega[0]),
            slip_rear: slip(p, v, self.omega[1]),
            tyre_load_front: e.tyre_load[0],
            tyre_load_rear: e.tyre_load[1],
            brake_force_front: e.brake_force[0],
            brake_force_rear: e.brake_force[1],
            rail_deflection_upper: e.rail_deflection[0],
            rail_deflection_lower: e.rail_deflection[1],
            rail_force_upper: e.rail_force[0],
            rail_force_lower: e.rail_force[1],
            rail_tip_travel_upper: tip_upper,
            rail_tip_travel_lower: tip_lower,
            crush: self.contact_x.map_or(0.0, |xc| x - xc),
            suspension_travel_front: self.axles[0].travel,
            suspension_travel_rear: self.axles[1].travel,
            in_contact: e.rail_force[0] > 0.0 || e.rail_force[1] > 0.0,
            wheel_lifted_front: self.axles[0].lifted,
            wheel_lifted_rear: self.axles[1].lifted,
            energy_kinetic: kinetic,
            energy_potential: potential,
            energy_damper: en.damper,
            energy_brake: en.brake,
            energy_tyre_slip: en.tyre,
            energy_tyre_moment: en.tyre_moment,
            energy_rail: rail,
            energy_actuator: en.actuator,
            energy_initial: self.energy_initial,
            energy_residual: imbalance / self.energy_initial.max(1.0),
        }
    }

    /// Test hook: start with a pitch rate (the energy balance then starts from this state).
    #[cfg(test)]
    pub(crate) fn set_pitch_rate(&mut self, theta_dot: f64) {
        self.vel[2] = theta_dot;
        self.reset_initial_state();
    }
}
