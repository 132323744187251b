//! Vehicle parameters: one public field per model parameter, declared once with its FMI
//! attributes (name = field name, start value = default, range, unit, description = the first
//! paragraph of its doc), and the checks between fields.

use super::rail::RailCurve;
use serde::{Deserialize, Serialize};

/// Every parameter of the vehicle plant, SI units.
///
/// "Paper" means the numerical-simulation section of the source paper (the validation and
/// Table 1 runs); "project default" means a value the paper does not state, chosen by the
/// project (see the README for the reasoning). The rail curves are nested; flattened, their
/// scalar names are `upper_rail_stages`, `upper_rail_stiffness_1..6`,
/// `upper_rail_stage_end_1..5` (and likewise `lower_rail_*`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(parameter, default)]
pub struct VehicleParams {
    /// Initial forward speed; the wheels start rolling without slip (scenario parameter)
    ///
    /// Initial forward speed v0 of the car (and rolling speed of the wheels), m/s. Scenario
    /// parameter; validation run: 16.1.
    #[fmi(start = 15.0, unit = "m/s", min = -100.0, max = 100.0)]
    pub v0: f64,
    /// Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario
    /// parameter)
    ///
    /// Gap at t = 0 between the rail tips and the barrier (the car starts level, so both tips are
    /// equally far), m. Scenario parameter.
    #[fmi(start = 1e3, unit = "m", min = 0.0, max = 1e6)]
    pub barrier_distance: f64,
    /// Body mass m (paper)
    ///
    /// Body mass m, kg. Paper: 1200.
    #[fmi(start = 1200.0, unit = "kg", min = 1.0, max = 1e5)]
    pub mass: f64,
    /// Pitch moment of inertia I_yy about the CG (paper)
    ///
    /// Pitch moment of inertia of the body about its CG, I_yy, kg m². Paper: 1490.
    #[fmi(start = 1490.0, unit = "kg.m2", min = 1.0, max = 1e6)]
    pub pitch_inertia: f64,
    /// Front suspension stiffness k_Sf (paper)
    ///
    /// Front suspension stiffness k_Sf (whole axle), N/m. Paper: 36.5e3.
    #[fmi(start = 36.5e3, unit = "N/m", min = 1.0, max = 1e8)]
    pub k_susp_front: f64,
    /// Rear suspension stiffness k_Sr (paper)
    ///
    /// Rear suspension stiffness k_Sr (whole axle), N/m. Paper: 27.5e3.
    #[fmi(start = 27.5e3, unit = "N/m", min = 1.0, max = 1e8)]
    pub k_susp_rear: f64,
    /// Front suspension damping c_f (paper); > 0, it also sets how a lifted wheel drops
    ///
    /// Front suspension damping c_f, N s/m. Paper: 2200.
    #[fmi(start = 2200.0, unit = "N.s/m", min = 1e-3, max = 1e7)]
    pub c_susp_front: f64,
    /// Rear suspension damping c_r (paper); > 0
    ///
    /// Rear suspension damping c_r, N s/m. Paper: 1800.
    #[fmi(start = 1800.0, unit = "N.s/m", min = 1e-3, max = 1e7)]
    pub c_susp_rear: f64,
    /// CG to front axle l_f; the rail tips are as far ahead (paper)
    ///
    /// Horizontal distance CG to front axle l_f, m. Paper: 1.185. The rail tips are this far ahead
    /// of the CG too (paper Figure 5 / eqs 9, 13, 14).
    #[fmi(start = 1.185, unit = "m", min = 1e-3, max = 10.0)]
    pub l_front: f64,
    /// CG to rear axle l_r (paper)
    ///
    /// Horizontal distance CG to rear axle l_r, m. Paper: 1.58.
    #[fmi(start = 1.58, unit = "m", min = 1e-3, max = 10.0)]
    pub l_rear: f64,
    /// CG height above the road h (paper)
    ///
    /// CG height above the road at static equilibrium h, m. Paper: 0.452.
    #[fmi(start = 0.452, unit = "m", min = 0.0, max = 5.0)]
    pub cg_height: f64,
    /// Upper rail height above the CG e_1 (project default)
    ///
    /// Height of the upper rail above the CG e_1, m. Project default 0.15 (the paper gives no
    /// value).
    #[fmi(start = 0.15, unit = "m", min = 0.0, max = 2.0)]
    pub e_upper: f64,
    /// Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car
    /// nose-down)
    ///
    /// Depth of the lower rail below the CG e_2, m. Project default 0.25 (a load path below the CG
    /// pitches the car nose-down in the crash).
    #[fmi(start = 0.25, unit = "m", min = 0.0, max = 2.0)]
    pub e_lower: f64,
    /// Upper rail curve
    ///
    /// Upper rail force-deflection curve (eq 8). Project default: 2.1e6, 0.0355e6, 0.12e6,
    /// 0.9e6 N/m with stage ends 0.04, 0.35, 0.60 m (read off the paper's Figure 4).
    #[fmi(flatten, prefix = "upper_rail_", default = RailCurve::default_upper())]
    pub upper_rail: RailCurve,
    /// Lower rail curve
    ///
    /// Lower rail force-deflection curve (eq 8). Project default: 3.4e6, 0.0613e6, 0.20e6,
    /// 1.5e6 N/m with stage ends 0.04, 0.35, 0.60 m.
    #[fmi(flatten, prefix = "lower_rail_", default = RailCurve::default_lower())]
    pub lower_rail: RailCurve,
    /// Deflection over which an unloading rail's force falls to 0 before it is deactivated for good
    /// (project default; paper: small restitution, plastic)
    ///
    /// Deflection over which a rail unloads from its peak force to zero before it is deactivated
    /// for good (plastic front end), m. Project default 0.010 (the paper says only "small
    /// restitution").
    #[fmi(start = 0.010, unit = "m", min = 1e-6, max = 1.0)]
    pub rail_restitution: f64,
    /// CG travel after first contact at which the front wheels reach the barrier; while the travel
    /// is at least this the front tyres carry no longitudinal force (project default; paper text)
    ///
    /// CG travel after first contact at which the front wheels reach the barrier; from then on
    /// (while the travel is at least this) the front tyres transmit no longitudinal force, m.
    /// Project default 0.50 (paper text: the braking effect ends when the front wheels reach the
    /// barrier).
    #[fmi(start = 0.50, unit = "m", min = 0.0, max = 1e3)]
    pub front_tyre_barrier_travel: f64,
    /// Wheel rolling radius r_w (project default)
    ///
    /// Rolling radius of the wheels r_w, m. Project default 0.30.
    #[fmi(start = 0.30, unit = "m", min = 0.05, max = 2.0)]
    pub wheel_radius: f64,
    /// Front axle spin inertia (project default)
    ///
    /// Spin inertia of the front axle (both wheels) I, kg m². Project default 2.0.
    #[fmi(start = 2.0, unit = "kg.m2", min = 1e-3, max = 1e3)]
    pub wheel_inertia_front: f64,
    /// Rear axle spin inertia (project default)
    ///
    /// Spin inertia of the rear axle (both wheels) I, kg m². Project default 2.0.
    #[fmi(start = 2.0, unit = "kg.m2", min = 1e-3, max = 1e3)]
    pub wheel_inertia_rear: f64,
    /// Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)
    ///
    /// Peak tyre-road friction coefficient μ_0 of eq (3b). Project default 0.9.
    #[fmi(start = 0.9, min = 0.0, max = 3.0)]
    pub mu_peak: f64,
    /// Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)
    ///
    /// Slip at which μ peaks, λ_0 of eq (3b). Project default 0.2.
    #[fmi(start = 0.2, min = 1e-3, max = 1.0)]
    pub slip_peak: f64,
    /// Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)
    ///
    /// Lower bound of the speed in the slip denominator, λ = (v - ω r_w) / max(|v|, this), m/s.
    /// Project default 0.5 (keeps eq 3a finite when the car stops and rebounds).
    #[fmi(start = 0.5, unit = "m/s", min = 1e-3, max = 10.0)]
    pub slip_velocity_floor: f64,
    /// Active suspension stroke from static in the direction of the force (paper text: 100 mm)
    ///
    /// Actuator stroke: largest suspension travel from static, in the direction of the active
    /// force, at which the actuator can still push, m. Paper text: 100 mm.
    #[fmi(start = 0.100, unit = "m", min = 1e-3, max = 1.0)]
    pub actuator_stroke: f64,
    /// Travel over which the active force fades to 0 before the stroke end (project default); <=
    /// actuator_stroke
    ///
    /// Travel over which the active force fades linearly to zero before the stroke end, m. Project
    /// default 0.005.
    #[fmi(start = 0.005, unit = "m", min = 1e-6, max = 1.0)]
    pub actuator_fade: f64,
    /// Gravitational acceleration (project default)
    ///
    /// Gravitational acceleration g, m/s². Project default 9.81.
    #[fmi(start = 9.81, unit = "m/s2", min = 0.0, max = 100.0)]
    pub gravity: f64,
    /// Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step
    /// shortened (project default)
    ///
    /// Internal integration step of the central-difference (velocity-Verlet) scheme, s. Project
    /// default 1e-5 (the rail mode has a period of ~0.1 s, the tyre slip a time constant of ~0.2 ms
    /// at low speed)..=1e-4 (explicit scheme: larger steps lose stability in the tyre slip at low
    /// speed).
    #[fmi(start = 1e-5, unit = "s", min = 1e-8, max = 1e-4)]
    pub internal_step: f64,
}

impl VehicleParams {
    /// Static axle loads (front, rear), N: the share of the weight each axle carries.
    pub fn static_axle_loads(&self) -> (f64, f64) {
        let w = self.mass * self.gravity;
        let l = self.l_front + self.l_rear;
        (w * self.l_rear / l, w * self.l_front / l)
    }

    /// Checks every parameter against its declared range (the message names the parameter,
    /// the value and the range), then the relations between them: the rail curves' stage ends
    /// increase and their first stage is stiff, and the actuator fades within its stroke.
    pub fn validate(&self) -> Result<(), String> {
        fmi2cs::Variables::check_ranges(self)?;
        self.upper_rail.validate("upper_rail")?;
        self.lower_rail.validate("lower_rail")?;
        if self.actuator_fade > self.actuator_stroke {
            return Err(format!(
                "actuator_fade = {} must not exceed actuator_stroke = {} m",
                self.actuator_fade, self.actuator_stroke
            ));
        }
        Ok(())
    }
}
