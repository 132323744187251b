//! Vehicle parameters: one public field per model parameter (the field names become the FMI
//! parameter names), the defaults and the cross-field checks.

use super::rail::RailCurve;
use serde::{Deserialize, Serialize};

/// Every parameter of the vehicle plant, SI units.
///
/// "Paper" means the numerical-simulation section of the source paper (the validation and
/// Table 1 runs); "project default" means a value the paper does not state, chosen by the
/// project (see the README for the reasoning). The rail curves are nested; flattened, their
/// scalar names are `upper_rail_stages`, `upper_rail_stiffness_1..6`,
/// `upper_rail_stage_end_1..5` (and likewise `lower_rail_*`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Body mass m, kg. Paper: 1200. Range: > 0.
    pub mass: f64,
    /// Pitch moment of inertia of the body about its CG, I_yy, kg m². Paper: 1490. Range: > 0.
    pub pitch_inertia: f64,
    /// Front suspension stiffness k_Sf (whole axle), N/m. Paper: 36.5e3. Range: > 0.
    pub k_susp_front: f64,
    /// Rear suspension stiffness k_Sr (whole axle), N/m. Paper: 27.5e3. Range: > 0.
    pub k_susp_rear: f64,
    /// Front suspension damping c_f, N s/m. Paper: 2200. Range: > 0 (it also sets how fast a
    /// lifted wheel drops back to full rebound, so it cannot be zero).
    pub c_susp_front: f64,
    /// Rear suspension damping c_r, N s/m. Paper: 1800. Range: > 0.
    pub c_susp_rear: f64,
    /// Horizontal distance CG to front axle l_f, m. Paper: 1.185. Range: > 0. The rail tips
    /// are this far ahead of the CG too (paper Figure 5 / eqs 9, 13, 14).
    pub l_front: f64,
    /// Horizontal distance CG to rear axle l_r, m. Paper: 1.58. Range: > 0.
    pub l_rear: f64,
    /// CG height above the road at static equilibrium h, m. Paper: 0.452. Range: >= 0.
    pub cg_height: f64,
    /// Height of the upper rail above the CG e_1, m. Project default 0.15 (the paper gives no
    /// value). Range: 0..=2.
    pub e_upper: f64,
    /// Depth of the lower rail below the CG e_2, m. Project default 0.25 (a load path below the
    /// CG pitches the car nose-down in the crash). Range: 0..=2.
    pub e_lower: f64,
    /// Upper rail force-deflection curve (eq 8). Project default: 2.1e6, 0.0355e6, 0.12e6,
    /// 0.9e6 N/m with stage ends 0.04, 0.35, 0.60 m (read off the paper's Figure 4).
    pub upper_rail: RailCurve,
    /// Lower rail force-deflection curve (eq 8). Project default: 3.4e6, 0.0613e6, 0.20e6,
    /// 1.5e6 N/m with stage ends 0.04, 0.35, 0.60 m.
    pub lower_rail: RailCurve,
    /// Deflection over which a rail unloads from its peak force to zero before it is
    /// deactivated for good (plastic front end), m. Project default 0.010 (the paper says only
    /// "small restitution"). Range: > 0, <= 1.
    pub rail_restitution: f64,
    /// CG travel after first contact at which the front wheels reach the barrier; from then on
    /// (while the travel is at least this) the front tyres transmit no longitudinal force, m.
    /// Project default 0.50 (paper text: the braking effect ends when the front wheels reach
    /// the barrier). Range: >= 0 (use a large value to keep the front tyres working).
    pub front_tyre_barrier_travel: f64,
    /// Rolling radius of the wheels r_w, m. Project default 0.30. Range: > 0.
    pub wheel_radius: f64,
    /// Spin inertia of the front axle (both wheels) I, kg m². Project default 2.0. Range: > 0.
    pub wheel_inertia_front: f64,
    /// Spin inertia of the rear axle (both wheels) I, kg m². Project default 2.0. Range: > 0.
    pub wheel_inertia_rear: f64,
    /// Peak tyre-road friction coefficient μ_0 of eq (3b). Project default 0.9. Range: >= 0
    /// (0 switches the tyre forces off).
    pub mu_peak: f64,
    /// Slip at which μ peaks, λ_0 of eq (3b). Project default 0.2. Range: > 0, <= 1.
    pub slip_peak: f64,
    /// Lower bound of the speed in the slip denominator, λ = (v - ω r_w) / max(|v|, this),
    /// m/s. Project default 0.5 (keeps eq 3a finite when the car stops and rebounds).
    /// Range: > 0.
    pub slip_velocity_floor: f64,
    /// Actuator stroke: largest suspension travel from static, in the direction of the active
    /// force, at which the actuator can still push, m. Paper text: 100 mm. Range: > 0.
    pub actuator_stroke: f64,
    /// Travel over which the active force fades linearly to zero before the stroke end, m.
    /// Project default 0.005. Range: > 0, <= `actuator_stroke`.
    pub actuator_fade: f64,
    /// Gravitational acceleration g, m/s². Project default 9.81. Range: >= 0.
    pub gravity: f64,
    /// Internal integration step of the central-difference (velocity-Verlet) scheme, s.
    /// Project default 1e-5 (the rail mode has a period of ~0.1 s, the tyre slip a time
    /// constant of ~0.2 ms at low speed). Range: 1e-8..=1e-4 (explicit scheme: larger steps
    /// lose stability in the tyre slip at low speed).
    pub internal_step: f64,
    /// Initial forward speed v0 of the car (and rolling speed of the wheels), m/s. Scenario
    /// parameter; validation run: 16.1. Range: finite, |v0| <= 100.
    pub v0: f64,
    /// Gap at t = 0 between the rail tips and the barrier (the car starts level, so both tips
    /// are equally far), m. Scenario parameter. Range: >= 0, finite.
    pub barrier_distance: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            mass: 1200.0,
            pitch_inertia: 1490.0,
            k_susp_front: 36.5e3,
            k_susp_rear: 27.5e3,
            c_susp_front: 2200.0,
            c_susp_rear: 1800.0,
            l_front: 1.185,
            l_rear: 1.58,
            cg_height: 0.452,
            e_upper: 0.15,
            e_lower: 0.25,
            upper_rail: RailCurve::default_upper(),
            lower_rail: RailCurve::default_lower(),
            rail_restitution: 0.010,
            front_tyre_barrier_travel: 0.50,
            wheel_radius: 0.30,
            wheel_inertia_front: 2.0,
            wheel_inertia_rear: 2.0,
            mu_peak: 0.9,
            slip_peak: 0.2,
            slip_velocity_floor: 0.5,
            actuator_stroke: 0.100,
            actuator_fade: 0.005,
            gravity: 9.81,
            internal_step: 1e-5,
            v0: 16.1,
            barrier_distance: 0.0,
        }
    }
}

fn check(name: &str, value: f64, ok: bool, range: &str) -> Result<(), String> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(format!(
            "`{name}` = {value} is out of range; allowed: {range}"
        ))
    }
}

impl VehicleParams {
    /// Static axle loads (front, rear), N: the share of the weight each axle carries.
    pub fn static_axle_loads(&self) -> (f64, f64) {
        let w = self.mass * self.gravity;
        let l = self.l_front + self.l_rear;
        (w * self.l_rear / l, w * self.l_front / l)
    }

    /// Checks every parameter and the relations between them. The message names the field,
    /// the offending value and the allowed range.
    pub fn validate(&self) -> Result<(), String> {
        let positive =
            |name: &str, v: f64, unit: &str| check(name, v, v > 0.0, &format!("> 0 {unit}"));
        let non_negative =
            |name: &str, v: f64, unit: &str| check(name, v, v >= 0.0, &format!(">= 0 {unit}"));
        positive("mass", self.mass, "kg")?;
        positive("pitch_inertia", self.pitch_inertia, "kg m2")?;
        positive("k_susp_front", self.k_susp_front, "N/m")?;
        positive("k_susp_rear", self.k_susp_rear, "N/m")?;
        positive("c_susp_front", self.c_susp_front, "N s/m")?;
        positive("c_susp_rear", self.c_susp_rear, "N s/m")?;
        positive("l_front", self.l_front, "m")?;
        positive("l_rear", self.l_rear, "m")?;
        non_negative("cg_height", self.cg_height, "m")?;
        for (name, v) in [("e_upper", self.e_upper), ("e_lower", self.e_lower)] {
            check(name, v, (0.0..=2.0).contains(&v), "0..=2 m")?;
        }
        self.upper_rail.validate("upper_rail")?;
        self.lower_rail.validate("lower_rail")?;
        let r = self.rail_restitution;
        check("rail_restitution", r, r > 0.0 && r <= 1.0, "> 0 and <= 1 m")?;
        non_negative(
            "front_tyre_barrier_travel",
            self.front_tyre_barrier_travel,
            "m",
        )?;
        positive("wheel_radius", self.wheel_radius, "m")?;
        positive("wheel_inertia_front", self.wheel_inertia_front, "kg m2")?;
        positive("wheel_inertia_rear", self.wheel_inertia_rear, "kg m2")?;
        non_negative("mu_peak", self.mu_peak, "")?;
        let s = self.slip_peak;
        check("slip_peak", s, s > 0.0 && s <= 1.0, "> 0 and <= 1")?;
        positive("slip_velocity_floor", self.slip_velocity_floor, "m/s")?;
        positive("actuator_stroke", self.actuator_stroke, "m")?;
        let f = self.actuator_fade;
        check(
            "actuator_fade",
            f,
            f > 0.0 && f <= self.actuator_stroke,
            &format!("> 0 and <= actuator_stroke ({}) m", self.actuator_stroke),
        )?;
        non_negative("gravity", self.gravity, "m/s2")?;
        let h = self.internal_step;
        check(
            "internal_step",
            h,
            (1e-8..=1e-4).contains(&h),
            "1e-8..=1e-4 s",
        )?;
        check("v0", self.v0, self.v0.abs() <= 100.0, "-100..=100 m/s")?;
        non_negative("barrier_distance", self.barrier_distance, "m")?;
        Ok(())
    }
}
