//! The vehicle plant: state, force evaluation, time stepping, outputs and energy bookkeeping.

// Index loops over the parallel per-DOF / per-axle arrays read better than zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::params::VehicleParams;
use super::rail::RailState;
use serde::{Deserialize, Serialize};

/// Control inputs, held constant over a communication step (the FMU's inputs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(input, default)]
pub struct Inputs {
    /// Brake torque at the front axle (magnitude; negative values act as 0)
    ///
    /// Brake torque on the front axle, N m, >= 0 (negative or non-finite values act as 0).
    #[fmi(start = 0.0, unit = "N.m")]
    pub brake_torque_front: f64,
    /// Brake torque at the rear axle (magnitude; negative values act as 0)
    ///
    /// Brake torque on the rear axle, N m, >= 0 (negative or non-finite values act as 0).
    #[fmi(start = 0.0, unit = "N.m")]
    pub brake_torque_rear: f64,
    /// Active suspension force demand at the front axle, positive up on the body; the plant
    /// enforces the actuator stroke limit
    ///
    /// Demanded active suspension force at the front axle, N, positive = up on the body (non-finite
    /// values act as 0). The plant applies the stroke limit.
    #[fmi(start = 0.0, unit = "N")]
    pub suspension_force_front: f64,
    /// Active suspension force demand at the rear axle, positive up on the body; the plant enforces
    /// the actuator stroke limit
    ///
    /// Demanded active suspension force at the rear axle, N, positive = up on the body.
    #[fmi(start = 0.0, unit = "N")]
    pub suspension_force_rear: f64,
}

impl Inputs {
    fn sanitized(&self) -> Inputs {
        let torque = |t: f64| if t > 0.0 && t.is_finite() { t } else { 0.0 };
        let force = |f: f64| if f.is_finite() { f } else { 0.0 };
        Inputs {
            brake_torque_front: torque(self.brake_torque_front),
            brake_torque_rear: torque(self.brake_torque_rear),
            suspension_force_front: force(self.suspension_force_front),
            suspension_force_rear: force(self.suspension_force_rear),
        }
    }
    fn brake(&self, k: usize) -> f64 {
        [self.brake_torque_front, self.brake_torque_rear][k]
    }
    fn active(&self, k: usize) -> f64 {
        [self.suspension_force_front, self.suspension_force_rear][k]
    }
}

/// Everything the plant reports, SI units. Positive directions: x forward, z up, θ nose-down;
/// forces of the rails and the tyres positive when they hold the car back. These are the FMU's
/// outputs, in value-reference order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(output)]
pub struct Outputs {
    /// CG longitudinal position since t = 0 (forward positive)
    ///
    /// CG position, m (0 at t = 0).
    #[fmi(unit = "m")]
    pub x: f64,
    /// CG longitudinal velocity
    ///
    /// CG forward speed, m/s.
    #[fmi(unit = "m/s")]
    pub v: f64,
    /// CG longitudinal acceleration (negative when decelerating)
    ///
    /// CG longitudinal acceleration ẍ, m/s² (negative while the car decelerates; the deceleration
    /// is -a).
    #[fmi(unit = "m/s2")]
    pub a: f64,
    /// CG heave from static equilibrium (up positive)
    ///
    /// CG heave from static equilibrium, m, up positive.
    #[fmi(unit = "m")]
    pub z: f64,
    /// Heave velocity
    ///
    /// Heave velocity, m/s.
    #[fmi(unit = "m/s")]
    pub z_dot: f64,
    /// Heave acceleration
    ///
    /// Heave acceleration, m/s².
    #[fmi(unit = "m/s2")]
    pub z_ddot: f64,
    /// Pitch angle (nose-down positive)
    ///
    /// Pitch angle, rad, nose-down positive.
    #[fmi(unit = "rad")]
    pub theta: f64,
    /// Pitch rate
    ///
    /// Pitch rate, rad/s.
    #[fmi(unit = "rad/s")]
    pub theta_dot: f64,
    /// Pitch acceleration
    ///
    /// Pitch acceleration, rad/s².
    #[fmi(unit = "rad/s2")]
    pub theta_ddot: f64,
    /// Front axle spin rate
    ///
    /// Front axle spin, rad/s (positive when rolling forward).
    #[fmi(unit = "rad/s")]
    pub omega_front: f64,
    /// Rear axle spin rate
    ///
    /// Rear axle spin, rad/s.
    #[fmi(unit = "rad/s")]
    pub omega_rear: f64,
    /// Front tyre slip, eq (3a) regularised
    ///
    /// Front slip λ = (v - ω r_w) / max(|v|, slip_velocity_floor), from the current v and ω.
    pub slip_front: f64,
    /// Rear tyre slip, eq (3a) regularised
    ///
    /// Rear slip, as `slip_front`.
    pub slip_rear: f64,
    /// Front axle tyre load (>= 0; 0 when the wheels are off the road)
    ///
    /// Front tyre vertical load, N, >= 0 (0 while the wheels are off the road).
    #[fmi(unit = "N")]
    pub tyre_load_front: f64,
    /// Rear axle tyre load (>= 0)
    ///
    /// Rear tyre vertical load, N, >= 0.
    #[fmi(unit = "N")]
    pub tyre_load_rear: f64,
    /// Front tyre longitudinal force, positive retarding
    ///
    /// Front tyre longitudinal force F_bf, N, positive retarding.
    #[fmi(unit = "N")]
    pub brake_force_front: f64,
    /// Rear tyre longitudinal force, positive retarding
    ///
    /// Rear tyre longitudinal force F_br, N, positive retarding.
    #[fmi(unit = "N")]
    pub brake_force_rear: f64,
    /// Upper rail deflection, eq (9a) (0 before contact)
    ///
    /// Upper rail deflection δ_u, m (negative = gap to the barrier).
    #[fmi(unit = "m")]
    pub rail_deflection_upper: f64,
    /// Lower rail deflection, eq (9b) corrected (0 before contact)
    ///
    /// Lower rail deflection δ_l, m (negative = gap to the barrier).
    #[fmi(unit = "m")]
    pub rail_deflection_lower: f64,
    /// Upper rail force, pushing the car back
    ///
    /// Upper rail force, N, >= 0.
    #[fmi(unit = "N")]
    pub rail_force_upper: f64,
    /// Lower rail force, pushing the car back
    ///
    /// Lower rail force, N, >= 0.
    #[fmi(unit = "N")]
    pub rail_force_lower: f64,
    /// Travel of the upper rail tip since t = 0; the rail touches when it reaches
    /// barrier_distance
    #[fmi(unit = "m")]
    pub rail_tip_travel_upper: f64,
    /// Travel of the lower rail tip since t = 0; the rail touches when it reaches
    /// barrier_distance
    #[fmi(unit = "m")]
    pub rail_tip_travel_lower: f64,
    /// CG travel since first contact (0 before)
    ///
    /// CG travel since the first rail touched the barrier, m (0 before contact).
    #[fmi(unit = "m")]
    pub crush: f64,
    /// Front suspension travel from static (body up positive)
    ///
    /// Front suspension travel from static, m, positive = extension (body up relative to the
    /// wheel).
    #[fmi(unit = "m")]
    pub suspension_travel_front: f64,
    /// Rear suspension travel from static (body up positive)
    ///
    /// Rear suspension travel from static, m, positive = extension.
    #[fmi(unit = "m")]
    pub suspension_travel_rear: f64,
    /// A rail is in contact with the barrier
    ///
    /// True while a rail pushes on the barrier.
    pub in_contact: bool,
    /// The front wheels are off the road
    ///
    /// True while the front wheels are off the road.
    pub wheel_lifted_front: bool,
    /// The rear wheels are off the road
    ///
    /// True while the rear wheels are off the road.
    pub wheel_lifted_rear: bool,
    /// Kinetic energy: body translation and pitch, wheel spin
    ///
    /// Kinetic energy: body translation (x, z), pitch and wheel spin, J.
    #[fmi(unit = "J")]
    pub energy_kinetic: f64,
    /// Suspension spring and gravity potential energy, relative to static equilibrium
    ///
    /// Potential energy: gravity of the body (m g z) plus the suspension springs, measured from
    /// static equilibrium (the spring term is ½ k e² - F_static e for travel e), J.
    #[fmi(unit = "J")]
    pub energy_potential: f64,
    /// Energy dissipated in the suspension dampers since t = 0
    ///
    /// Energy dissipated in the suspension dampers, J.
    #[fmi(unit = "J")]
    pub energy_damper: f64,
    /// Energy dissipated in the brakes since t = 0
    ///
    /// Energy dissipated in the brakes, J.
    #[fmi(unit = "J")]
    pub energy_brake: f64,
    /// Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)
    ///
    /// Net energy taken out through the tyre-road forces, J: the slip losses plus
    /// `energy_tyre_moment` (see there).
    #[fmi(unit = "J")]
    pub energy_tyre_slip: f64,
    /// Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq
    /// 12)
    ///
    /// Part of `energy_tyre_slip` that is the (negative) work of the tyre forces' pitching moment
    /// F_b (z + h) of eq (12), J. The slip of eq (3a) uses the CG speed, while eq (12) applies the
    /// force at road level, so this work is not part of the slip loss proper.
    #[fmi(unit = "J")]
    pub energy_tyre_moment: f64,
    /// Energy absorbed by the rails since t = 0
    ///
    /// Energy absorbed by the two rails (work done on them), J.
    #[fmi(unit = "J")]
    pub energy_rail: f64,
    /// Work done by the active suspension on the system since t = 0
    ///
    /// Work done by the active suspension actuators on the system, J.
    #[fmi(unit = "J")]
    pub energy_actuator: f64,
    /// Total energy at t = 0
    ///
    /// Total energy at t = 0 (kinetic; the potential is 0 at static equilibrium), J.
    #[fmi(unit = "J")]
    pub energy_initial: f64,
    /// Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator -
    /// initial) / initial
    ///
    /// Energy balance residual: (kinetic + potential + damper + brake + tyre + rail - actuator -
    /// initial) / initial (divided by 1 J instead if the initial energy is below 1 J).
    pub energy_residual: f64,
}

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

/// Suspension state of one axle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Axle {
    /// Suspension travel from static, m, extension positive. Equal to the vertical
    /// displacement of the body attachment point while the wheel is on the road.
    travel: f64,
    /// Wheel off the road (massless wheel hangs from the suspension).
    lifted: bool,
}

/// Result of a force evaluation: generalized forces on (x, z, θ) by group, wheel torques and
/// the values reported as outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Eval {
    conservative: [f64; 3],
    rail: [f64; 3],
    damper: [f64; 3],
    actuator: [f64; 3],
    tyre: [f64; 3],
    tyre_torque: [f64; 2],
    brake_force: [f64; 2],
    tyre_load: [f64; 2],
    rail_deflection: [f64; 2],
    rail_force: [f64; 2],
    /// Inputs the evaluation used.
    inputs: Inputs,
    /// Velocities (v, ż, θ̇, ω_f, ω_r) the evaluation used.
    velocities: [f64; 5],
}

impl Eval {
    fn total(&self, j: usize) -> f64 {
        self.conservative[j] + self.rail[j] + self.damper[j] + self.actuator[j] + self.tyre[j]
    }
}

/// Accumulated dissipation and work, J.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Energy {
    damper: f64,
    brake: f64,
    tyre: f64,
    tyre_moment: f64,
    actuator: f64,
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
fn friction(p: &VehicleParams, slip: f64) -> f64 {
    let l0 = p.slip_peak;
    2.0 * p.mu_peak * l0 * slip / (l0 * l0 + slip * slip)
}

/// Regularised slip, eq (3a) with the speed floor.
fn slip(p: &VehicleParams, v: f64, omega: f64) -> f64 {
    (v - omega * p.wheel_radius) / v.abs().max(p.slip_velocity_floor)
}

/// Active force after the stroke limit: full force up to `stroke - fade` of travel in the
/// direction of the force, fading linearly to 0 at `stroke`.
fn actuator_force(p: &VehicleParams, demand: f64, travel: f64) -> f64 {
    let along = if demand >= 0.0 { travel } else { -travel };
    let factor = ((p.actuator_stroke - along) / p.actuator_fade).clamp(0.0, 1.0);
    demand * factor
}

/// Below this a velocity (m/s, rad/s) or a position (m, rad) is set to zero after each
/// sub-step: physically nothing, and above the square root of `f64::MIN_POSITIVE` (1.5e-154),
/// so that squares and products with the forces (the kinetic energy, the work of each force
/// group) stay normal numbers. A result in or below the subnormal range costs a microcode
/// assist per operation on x86: after the car stops, its speed decays exponentially, and
/// with the flush at `f64::MIN_POSITIVE` the sub-steps ran about twice as slow for the 2 s
/// the speed took from 1e-154 to 1e-308 (bench section 4, AMD EPYC).
const NEGLIGIBLE: f64 = 1e-150;

fn flush(v: &mut f64) {
    if v.abs() < NEGLIGIBLE {
        *v = 0.0;
    }
}

/// The 3-DOF vehicle dynamics-crash plant (body x, z, θ plus the two axle spins).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Vehicle {
    params: VehicleParams,
    time: f64,
    /// (x, z, θ)
    pos: [f64; 3],
    /// (v, ż, θ̇)
    vel: [f64; 3],
    /// (ω_f, ω_r)
    omega: [f64; 2],
    axles: [Axle; 2],
    rails: [RailState; 2],
    /// CG position at first contact.
    contact_x: Option<f64>,
    eval: Eval,
    energy: Energy,
    energy_initial: f64,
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

    fn velocities(&self) -> [f64; 5] {
        [
            self.vel[0],
            self.vel[1],
            self.vel[2],
            self.omega[0],
            self.omega[1],
        ]
    }

    /// Integrates over one communication step of length `h` (> 0, finite; anything else is
    /// ignored) with the inputs held constant. The step is split into sub-steps of
    /// `internal_step`; a last, shorter sub-step makes the end time exactly `time + h`. A
    /// remainder below 1e-9 internal steps (float error in `h`) is treated as zero, so a step
    /// that is a multiple of `internal_step` runs whole sub-steps only.
    pub fn advance(&mut self, inputs: &Inputs, h: f64) {
        self.advance_with::<Corrected>(inputs, h);
    }

    /// [`Vehicle::advance`] with the force laws `E` (the tests run printed forms through it).
    pub(crate) fn advance_with<E: Equations>(&mut self, inputs: &Inputs, h: f64) {
        if !(h > 0.0 && h.is_finite()) {
            return;
        }
        let inputs = inputs.sanitized();
        if inputs != self.eval.inputs {
            // The forces at the start of the step must see the new inputs.
            let vel = self.eval.velocities;
            self.evaluate::<E>(&inputs, vel);
        }
        let dt = self.params.internal_step;
        let mut n = (h / dt).floor();
        let mut rest = h - n * dt;
        if rest >= dt * (1.0 - 1e-9) {
            n += 1.0;
            rest = 0.0;
        }
        if rest.abs() <= dt * 1e-9 {
            rest = 0.0;
        }
        let t_end = self.time + h;
        let n = n as u64;
        for _ in 0..n {
            self.step::<E>(&inputs, dt);
        }
        if rest > 0.0 {
            self.step::<E>(&inputs, rest);
        }
        self.time = t_end;
    }

    /// One kick-drift-kick (velocity-Verlet, i.e. central-difference) step of length `h`.
    fn step<E: Equations>(&mut self, inputs: &Inputs, h: f64) {
        let start = self.velocities();
        self.kick(inputs, 0.5 * h);
        // Drift.
        for j in 0..3 {
            self.pos[j] += h * self.vel[j];
        }
        let (s_front, s_rear) = self.params.static_axle_loads();
        let statics = [s_front, s_rear];
        let stiff = [self.params.k_susp_front, self.params.k_susp_rear];
        let damp = [self.params.c_susp_front, self.params.c_susp_rear];
        for k in 0..2 {
            if self.axles[k].lifted {
                // The massless wheel hangs: spring, damper and actuator forces balance.
                let e = self.axles[k].travel;
                let u = actuator_force(&self.params, inputs.active(k), e);
                let rate = (statics[k] - stiff[k] * e + u) / damp[k];
                let de = h * rate;
                self.axles[k].travel = e + de;
                self.energy.actuator += u * de;
                self.energy.damper += damp[k] * rate * de;
            }
        }
        // Velocity-dependent forces see the velocities extrapolated to the end of the step
        // (twice the first half-kick), which keeps the scheme second order; a wheel that is
        // locked or stopping is not extrapolated through zero.
        let mid = self.velocities();
        let mut vel = [0.0; 5];
        for j in 0..5 {
            let extrapolated = 2.0 * mid[j] - start[j];
            vel[j] = if j >= 3 && extrapolated * mid[j] <= 0.0 {
                0.0
            } else {
                extrapolated
            };
        }
        self.evaluate::<E>(inputs, vel);
        self.kick(inputs, 0.5 * h);
        for v in self.vel.iter_mut().chain(self.omega.iter_mut()) {
            flush(v);
        }
        for q in self.pos.iter_mut() {
            flush(q);
        }
    }

    /// Half-step velocity update with the last evaluated forces; the work of each force group
    /// is accumulated with the mean velocity over the update, which is exactly the change of
    /// kinetic energy the update produces.
    fn kick(&mut self, inputs: &Inputs, hh: f64) {
        let p = &self.params;
        let inertia = [p.mass, p.mass, p.pitch_inertia];
        let e = &self.eval;
        for j in 0..3 {
            let old = self.vel[j];
            let new = old + hh * e.total(j) / inertia[j];
            let mean_dt = 0.5 * (old + new) * hh;
            self.energy.damper -= e.damper[j] * mean_dt;
            self.energy.actuator += e.actuator[j] * mean_dt;
            self.energy.tyre -= e.tyre[j] * mean_dt;
            if j == 2 {
                self.energy.tyre_moment -= e.tyre[j] * mean_dt;
            }
            self.vel[j] = new;
        }
        let wheel_inertia = [p.wheel_inertia_front, p.wheel_inertia_rear];
        for k in 0..2 {
            let old = self.omega[k];
            let free = old + hh * e.tyre_torque[k] / wheel_inertia[k];
            // Coulomb brake: removes up to hh T_b / I of spin, never reverses it.
            let cap = hh * inputs.brake(k) / wheel_inertia[k];
            let new = if free.abs() <= cap {
                0.0
            } else {
                free - cap.copysign(free)
            };
            let mean = 0.5 * (old + new);
            self.energy.tyre -= hh * e.tyre_torque[k] * mean;
            self.energy.brake += wheel_inertia[k] * (free - new) * mean;
            self.omega[k] = new;
        }
    }

    /// Computes all forces at the current positions with the given velocities and inputs, and
    /// updates the discrete state (rail history, first contact, wheel lift-off), with the force
    /// laws `E`.
    fn evaluate<E: Equations>(&mut self, inputs: &Inputs, vel: [f64; 5]) {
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

    fn kinetic_energy(&self) -> f64 {
        let p = &self.params;
        let [v, zd, td] = self.vel;
        0.5 * p.mass * (v * v + zd * zd)
            + 0.5 * p.pitch_inertia * td * td
            + 0.5 * p.wheel_inertia_front * self.omega[0] * self.omega[0]
            + 0.5 * p.wheel_inertia_rear * self.omega[1] * self.omega[1]
    }

    fn potential_energy(&self) -> f64 {
        let p = &self.params;
        let (s_front, s_rear) = p.static_axle_loads();
        let spring = |k: f64, s: f64, e: f64| 0.5 * k * e * e - s * e;
        p.mass * p.gravity * self.pos[1]
            + spring(p.k_susp_front, s_front, self.axles[0].travel)
            + spring(p.k_susp_rear, s_rear, self.axles[1].travel)
    }

    fn rail_energy(&self) -> f64 {
        let p = &self.params;
        let [du, dl] = self.eval.rail_deflection;
        self.rails[0].absorbed_energy(&p.upper_rail, p.rail_restitution, du)
            + self.rails[1].absorbed_energy(&p.lower_rail, p.rail_restitution, dl)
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
