//! The force laws (eqs 1-14, corrected) and the force evaluation at one state.

// Index loops over the parallel per-DOF / per-axle arrays read better than zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::io::Inputs;
use super::model::Vehicle;
use super::params::VehicleParams;
use serde::{Deserialize, Serialize};

/// The force laws the force evaluation is generic over. The default methods are the corrected
/// equations, and production code instantiates only [`Corrected`], so they inline into the
/// evaluation with no run-time switch. The tests implement the trait for the printed forms of
/// the equations, written in the test code, to show that each correction matters.
pub(crate) trait Equations {
    /// Rail tip deflections (upper, lower), eqs (9a), (9b); see [`rail_deflections`].
    fn rail_deflections(p: &VehicleParams, x: f64, theta: f64) -> (f64, f64) {
        rail_deflections(p, x, theta)
    }
    /// Suspension moment arms (front, rear), eq (12); see [`suspension_arms`].
    fn suspension_arms(p: &VehicleParams, theta: f64) -> (f64, f64) {
        suspension_arms(p, theta)
    }
    /// Whether a wheel with vertical tyre load `load`, N, leaves the road: the road can only
    /// push.
    fn lifts_off(load: f64) -> bool {
        load < 0.0
    }
    /// Vertical load the friction law uses at an axle with tyre load `load` and static load
    /// `static_load`, N: eqs (4)-(5) corrected, the tyre load itself.
    fn friction_load(_static_load: f64, load: f64) -> f64 {
        load
    }
}

/// The corrected equations: the only [`Equations`] outside the tests.
pub(crate) struct Corrected;

impl Equations for Corrected {}

/// Result of a force evaluation: generalized forces on (x, z, θ) by group, wheel torques and
/// the values reported as outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Eval {
    pub(super) conservative: [f64; 3],
    pub(super) rail: [f64; 3],
    pub(super) damper: [f64; 3],
    pub(super) actuator: [f64; 3],
    pub(super) tyre: [f64; 3],
    pub(super) tyre_torque: [f64; 2],
    pub(super) brake_force: [f64; 2],
    pub(super) tyre_load: [f64; 2],
    pub(super) rail_deflection: [f64; 2],
    pub(super) rail_force: [f64; 2],
    /// Inputs the evaluation used.
    pub(super) inputs: Inputs,
    /// Velocities (v, ż, θ̇, ω_f, ω_r) the evaluation used.
    pub(super) velocities: [f64; 5],
}

impl Eval {
    pub(super) fn total(&self, j: usize) -> f64 {
        self.conservative[j] + self.rail[j] + self.damper[j] + self.actuator[j] + self.tyre[j]
    }
}

/// Rail tip deflections (upper, lower) at CG position `x` and pitch `theta`, m; 0 when the tip
/// is just at the barrier. The tips are `l_front` ahead of the CG, `e_upper` above and
/// `e_lower` below it (eqs 9a, 9b, corrected).
pub(crate) fn rail_deflections(p: &VehicleParams, x: f64, theta: f64) -> (f64, f64) {
    let (s, c) = theta.sin_cos();
    let gap = x - p.barrier_distance;
    let upper = gap + p.l_front * (c - 1.0) + p.e_upper * s;
    let lower = gap + p.l_front * (c - 1.0) - p.e_lower * s;
    (upper, lower)
}

/// Rail moment arms d1, d2 of eqs (13), (14), m: the pitch moment is -F_u d1 + F_l d2.
pub(crate) fn rail_arms(p: &VehicleParams, theta: f64) -> (f64, f64) {
    let (s, c) = theta.sin_cos();
    (p.e_upper * c - p.l_front * s, p.e_lower * c + p.l_front * s)
}

/// Vertical displacement of the front and rear suspension attachment points, m (eqs 6, 7).
pub(crate) fn suspension_deflections(p: &VehicleParams, z: f64, theta: f64) -> (f64, f64) {
    let s = theta.sin();
    (z - p.l_front * s, z + p.l_rear * s)
}

/// Suspension moment arms (front, rear), m: a vertical force N up on the body at the front
/// axle gives the pitch moment -N arm_f, at the rear +N arm_r (eq 12, corrected).
pub(crate) fn suspension_arms(p: &VehicleParams, theta: f64) -> (f64, f64) {
    let c = theta.cos();
    (p.l_front * c, p.l_rear * c)
}

/// Tyre friction law, eq (3b); odd in the slip.
pub(super) fn friction(p: &VehicleParams, slip: f64) -> f64 {
    let l0 = p.slip_peak;
    2.0 * p.mu_peak * l0 * slip / (l0 * l0 + slip * slip)
}

/// Regularised slip, eq (3a) with the speed floor.
pub(super) fn slip(p: &VehicleParams, v: f64, omega: f64) -> f64 {
    (v - omega * p.wheel_radius) / v.abs().max(p.slip_velocity_floor)
}

/// Active force after the stroke limit: full force up to `stroke - fade` of travel in the
/// direction of the force, fading linearly to 0 at `stroke`.
pub(super) fn actuator_force(p: &VehicleParams, demand: f64, travel: f64) -> f64 {
    let along = if demand >= 0.0 { travel } else { -travel };
    let factor = ((p.actuator_stroke - along) / p.actuator_fade).clamp(0.0, 1.0);
    demand * factor
}

impl Vehicle {
    /// Computes all forces at the current positions with the given velocities and inputs, and
    /// updates the discrete state (rail history, first contact, wheel lift-off), with the force
    /// laws `E`.
    pub(super) fn evaluate<E: Equations>(&mut self, inputs: &Inputs, vel: [f64; 5]) {
        let p = &self.params;
        let [x, z, theta] = self.pos;
        let [v, z_dot, theta_dot, omega_f, omega_r] = vel;
        let mut ev = Eval {
            inputs: *inputs,
            velocities: vel,
            ..Eval::default()
        };

        // Rails (eqs 8, 9, 13, 14).
        let (du, dl) = E::rail_deflections(p, x, theta);
        if self.contact_x.is_none() && du.max(dl) > 0.0 {
            self.contact_x = Some(x - du.max(dl));
        }
        let fu = self.rails[0].update(&p.upper_rail, p.rail_restitution, du);
        let fl = self.rails[1].update(&p.lower_rail, p.rail_restitution, dl);
        let (d1, d2) = rail_arms(p, theta);
        ev.rail = [-(fu + fl), 0.0, -fu * d1 + fl * d2];
        ev.rail_deflection = [du, dl];
        ev.rail_force = [fu, fl];

        // Suspension and tyre loads (eqs 4-7, corrected), with lift-off.
        let (s_front, s_rear) = p.static_axle_loads();
        let statics = [s_front, s_rear];
        let stiff = [p.k_susp_front, p.k_susp_rear];
        let damp = [p.c_susp_front, p.c_susp_rear];
        let (def_f, def_r) = suspension_deflections(p, z, theta);
        let defl = [def_f, def_r];
        let cos_t = theta.cos();
        let defl_rate = [
            z_dot - p.l_front * cos_t * theta_dot,
            z_dot + p.l_rear * cos_t * theta_dot,
        ];
        let (arm_f, arm_r) = E::suspension_arms(p, theta);
        let pitch_dir = [-arm_f, arm_r];
        ev.conservative[1] = -p.mass * p.gravity;
        let mut friction_load = [0.0; 2];
        for k in 0..2 {
            let axle = &mut self.axles[k];
            if axle.lifted && defl[k] < axle.travel {
                axle.lifted = false; // the body came down onto the hanging wheel
            }
            if axle.lifted {
                continue;
            }
            axle.travel = defl[k];
            let spring = statics[k] - stiff[k] * defl[k];
            let damper = -damp[k] * defl_rate[k];
            let active = actuator_force(p, inputs.active(k), defl[k]);
            let load = spring + damper + active;
            if E::lifts_off(load) {
                axle.lifted = true;
                continue;
            }
            ev.conservative[1] += spring;
            ev.conservative[2] += spring * pitch_dir[k];
            ev.damper[1] += damper;
            ev.damper[2] += damper * pitch_dir[k];
            ev.actuator[1] += active;
            ev.actuator[2] += active * pitch_dir[k];
            ev.tyre_load[k] = load;
            friction_load[k] = E::friction_load(statics[k], load);
        }

        // Tyre longitudinal forces (eqs 1-3), front ones off once the wheels meet the barrier.
        let crush = self.contact_x.map_or(0.0, |xc| x - xc);
        let front_active = !(self.contact_x.is_some() && crush >= p.front_tyre_barrier_travel);
        let omegas = [omega_f, omega_r];
        let mut total = 0.0;
        for k in 0..2 {
            if k == 0 && !front_active {
                continue;
            }
            let force = friction(p, slip(p, v, omegas[k])) * friction_load[k];
            ev.brake_force[k] = force;
            ev.tyre_torque[k] = force * p.wheel_radius;
            total += force;
        }
        ev.tyre = [-total, 0.0, total * (z + p.cg_height)];
        self.eval = ev;
    }
}
