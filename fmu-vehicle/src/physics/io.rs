//! The plant's inputs (the controller's commands) and outputs, as the FMU declares them.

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
    pub(super) fn sanitized(&self) -> Inputs {
        let torque = |t: f64| if t > 0.0 && t.is_finite() { t } else { 0.0 };
        let force = |f: f64| if f.is_finite() { f } else { 0.0 };
        Inputs {
            brake_torque_front: torque(self.brake_torque_front),
            brake_torque_rear: torque(self.brake_torque_rear),
            suspension_force_front: force(self.suspension_force_front),
            suspension_force_rear: force(self.suspension_force_rear),
        }
    }
    pub(super) fn brake(&self, k: usize) -> f64 {
        [self.brake_torque_front, self.brake_torque_rear][k]
    }
    pub(super) fn active(&self, k: usize) -> f64 {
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
