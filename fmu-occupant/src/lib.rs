//! `occupant`: the 3-mass occupant FMU (lower body, middle body, head and neck) on a two-spring
//! seat belt, driven by the vehicle motion.
//!
//! The vehicle motion arrives as inputs at each communication point. With
//! `fmi2SetRealInputDerivatives` (first order) the inputs are interpolated linearly inside a
//! communication step (`canInterpolateInputs="true"`); without, they are held.

pub mod physics;

use fmi2cs::{Io, Model, ModelInfo, Variable};
use physics::{Occupant, OccupantParams, VehicleMotion};
use serde::{Deserialize, Serialize};

fmi2cs::variable_table! {
    /// The occupant's variables; the discriminant is the value reference.
    pub enum Var {
        // Inputs: the vehicle CG motion.
        X = Variable::input("x", 0.0, "m").describe("Vehicle CG longitudinal position (forward positive)"),
        V = Variable::input("v", 0.0, "m/s").describe("Vehicle CG longitudinal velocity"),
        Z = Variable::input("z", 0.0, "m").describe("Vehicle CG heave from static equilibrium (up positive)"),
        ZDot = Variable::input("z_dot", 0.0, "m/s").describe("Vehicle heave velocity"),
        ZDdot = Variable::input("z_ddot", 0.0, "m/s2").describe("Vehicle heave acceleration"),
        Theta = Variable::input("theta", 0.0, "rad").describe("Vehicle pitch angle (nose-down positive)"),
        ThetaDot = Variable::input("theta_dot", 0.0, "rad/s").describe("Vehicle pitch rate"),
        ThetaDdot = Variable::input("theta_ddot", 0.0, "rad/s2").describe("Vehicle pitch acceleration"),
        // Outputs.
        X1 = Variable::output("x1", "m").describe("Lower-body absolute longitudinal position"),
        X1Dot = Variable::output("x1_dot", "m/s").describe("Lower-body velocity"),
        X1Ddot = Variable::output("x1_ddot", "m/s2").describe("Lower-body acceleration"),
        Theta2 = Variable::output("theta2", "rad").describe("Middle-body angle from the vertical (forward positive)"),
        Theta2Dot = Variable::output("theta2_dot", "rad/s").describe("Middle-body angular rate"),
        Theta2Ddot = Variable::output("theta2_ddot", "rad/s2").describe("Middle-body angular acceleration"),
        Theta3 = Variable::output("theta3", "rad").describe("Upper-body (head and neck) angle from the vertical (forward positive)"),
        Theta3Dot = Variable::output("theta3_dot", "rad/s").describe("Upper-body angular rate"),
        Theta3Ddot = Variable::output("theta3_ddot", "rad/s2").describe("Upper-body angular acceleration"),
        NeckAngle = Variable::output("neck_angle", "rad").describe("Relative angle theta3 - theta2"),
        NeckAngleDdot = Variable::output("neck_angle_ddot", "rad/s2").describe("Relative angular acceleration theta3'' - theta2''"),
        LowerBodyDisplacement = Variable::output("lower_body_displacement", "m")
            .describe("Lower-body displacement relative to the vehicle, x1 - x (the lower belt stretch)"),
        UpperBeltStretch = Variable::output("upper_belt_stretch", "m").describe("Upper belt stretch (eq 22b)"),
        HeadDisplacement = Variable::output("head_displacement", "m")
            .describe("Forward travel of the upper-body CG relative to the vehicle CG translation since the start"),
        BeltForceLower = Variable::output("belt_force_lower", "N").describe("Lower belt spring + damper force, positive when restraining"),
        BeltForceUpper = Variable::output("belt_force_upper", "N").describe("Upper belt spring + damper force, positive when restraining"),
        HeadAcceleration = Variable::output("head_acceleration", "m/s2")
            .describe("Resultant absolute acceleration of the upper-body CG (vehicle heave included, gravity not)"),
        ChestAcceleration = Variable::output("chest_acceleration", "m/s2")
            .describe("Resultant absolute acceleration of the middle-body CG (vehicle heave included, gravity not)"),
        EnergyKinetic = Variable::output("energy_kinetic", "J").describe("Occupant kinetic energy E (eq 20, corrected)"),
        EnergyPotential = Variable::output("energy_potential", "J").describe("Occupant potential energy V (eq 21, heave included)"),
        EnergyDissipated = Variable::output("energy_dissipated", "J").describe("Energy dissipated in the belt dampers since the start"),
        // Parameters.
        M1 = Variable::parameter("m1", 26.68, "kg").range(1e-3, 500.0).describe("Lower-body mass, legs and pelvis (paper, secondary impact data)"),
        M2 = Variable::parameter("m2", 46.06, "kg").range(1e-3, 500.0).describe("Middle-body mass, abdomen, thorax, arms (paper)"),
        M3 = Variable::parameter("m3", 5.52, "kg").range(1e-3, 100.0).describe("Upper-body mass, neck and head (paper)"),
        KR12 = Variable::parameter("k_r12", 280.0, "N.m/rad").range(0.0, 1e6).describe("Rotational stiffness of pivot 1, acts on theta2 - theta (paper)"),
        KR23 = Variable::parameter("k_r23", 200.0, "N.m/rad").range(0.0, 1e6).describe("Rotational stiffness of pivot 2, acts on theta3 - theta2 (paper)"),
        L1 = Variable::parameter("l1", 0.30, "m").range(0.0, 3.0).describe("Vehicle CG to lower-body CG (paper)"),
        L2 = Variable::parameter("l2", 0.427, "m").range(1e-3, 2.0).describe("Middle-body length, CG at mid-length (paper)"),
        L3 = Variable::parameter("l3", 0.24, "m").range(1e-3, 2.0).describe("Upper-body length, CG at mid-length (paper)"),
        L4 = Variable::parameter("l4", 0.30, "m").range(0.0, 2.0).describe("Lever arm of the upper belt on the middle body, eq 22b (paper)"),
        L5 = Variable::parameter("l5", 0.35, "m").range(0.0, 3.0).describe("Vehicle CG to the upper belt anchor (paper)"),
        Beta = Variable::parameter("beta", std::f64::consts::PI / 3.0, "rad").range(-std::f64::consts::PI, std::f64::consts::PI)
            .describe("Angle from the vertical to the line vehicle CG - lower-body CG (project default 60 deg: lower body 0.26 m behind, 0.15 m above the CG)"),
        Gamma = Variable::parameter("gamma", std::f64::consts::PI / 6.0, "rad").range(-std::f64::consts::PI, std::f64::consts::PI)
            .describe("Angle from the vertical to the line vehicle CG - upper belt anchor (project default 30 deg: anchor 0.30 m above, 0.175 m behind the CG)"),
        BeltStiffnessTotal = Variable::parameter("belt_stiffness_total", 98.1e3, "N/m").range(0.0, 1e8)
            .describe("Total seat-belt stiffness, lower + upper (paper: 98.1 kN/m)"),
        BeltUpperShare = Variable::parameter("belt_upper_share", 0.4, "").range(0.0, 1.0)
            .describe("Share of stiffness and damping in the upper belt (paper: upper:lower = 2:3)"),
        BeltDampingRatio = Variable::parameter("belt_damping_ratio", 0.2, "").range(0.0, 10.0)
            .describe("Belt damping ratio: c_total = 2 ratio sqrt(k_total (m1+m2+m3)) (paper: 20 %, read as a damping ratio)"),
        SlackLower = Variable::parameter("slack_lower", 0.0, "m").range(0.0, 0.5).describe("Lower belt slack (paper: zero)"),
        SlackUpper = Variable::parameter("slack_upper", 0.0, "m").range(0.0, 0.5).describe("Upper belt slack (paper: zero)"),
        CgHeight = Variable::parameter("cg_height", 0.452, "m").range(0.0, 5.0)
            .describe("Vehicle CG height above the road; only the level of V (paper: 0.452 m)"),
        Gravity = Variable::parameter("gravity", 9.81, "m/s2").range(0.0, 100.0).describe("Gravitational acceleration (project default)"),
        InternalStep = Variable::parameter("internal_step", 1e-5, "s").range(1e-9, 1e-2)
            .describe("Internal central-difference step; must also satisfy internal_step * omega_max <= 1 (project default 1e-5 s)"),
    }
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "occupant",
    model_name: "occupant",
    description: "Three-mass occupant (lower body, middle body, head and neck) on a two-spring seat belt, driven by the vehicle motion",
    author: "crash co-simulation FMUs project",
    version: env!("CARGO_PKG_VERSION"),
    default_start: 0.0,
    default_stop: 2.0,
    default_step: 1e-3,
    can_interpolate_inputs: true,
};

/// The FMU's model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct OccupantFmu {
    occupant: Occupant,
}

impl OccupantFmu {
    pub fn occupant(&self) -> &Occupant {
        &self.occupant
    }
}

const MOTION: [Var; 8] = [
    Var::X,
    Var::V,
    Var::Z,
    Var::ZDot,
    Var::ZDdot,
    Var::Theta,
    Var::ThetaDot,
    Var::ThetaDdot,
];

fn motion(io: &Io, value: impl Fn(&Io, Var) -> f64) -> VehicleMotion {
    let m = MOTION.map(|v| value(io, v));
    VehicleMotion {
        x: m[0],
        v: m[1],
        z: m[2],
        z_dot: m[3],
        z_ddot: m[4],
        theta: m[5],
        theta_dot: m[6],
        theta_ddot: m[7],
    }
}

/// Reads the parameters from the FMU's values.
pub fn params(io: &Io) -> OccupantParams {
    OccupantParams {
        m1: io.real(Var::M1),
        m2: io.real(Var::M2),
        m3: io.real(Var::M3),
        k_r12: io.real(Var::KR12),
        k_r23: io.real(Var::KR23),
        l1: io.real(Var::L1),
        l2: io.real(Var::L2),
        l3: io.real(Var::L3),
        l4: io.real(Var::L4),
        l5: io.real(Var::L5),
        beta: io.real(Var::Beta),
        gamma: io.real(Var::Gamma),
        belt_stiffness_total: io.real(Var::BeltStiffnessTotal),
        belt_upper_share: io.real(Var::BeltUpperShare),
        belt_damping_ratio: io.real(Var::BeltDampingRatio),
        slack_lower: io.real(Var::SlackLower),
        slack_upper: io.real(Var::SlackUpper),
        cg_height: io.real(Var::CgHeight),
        gravity: io.real(Var::Gravity),
        internal_step: io.real(Var::InternalStep),
    }
}

impl Model for OccupantFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        Var::TABLE
    }

    fn initialize(io: &Io, t0: f64) -> Result<Self, String> {
        let start = motion(io, |io, v| io.real(v));
        let occupant = Occupant::new(params(io), &start)?.with_start_time(t0);
        Ok(OccupantFmu { occupant })
    }

    fn step(&mut self, io: &Io, _t: f64, h: f64) -> Result<(), String> {
        let start = motion(io, |io, v| io.real(v));
        let rate = motion(io, |io, v| io.derivative(v));
        self.occupant.advance(&start, &rate, h)
    }

    fn outputs(&self, io: &mut Io) {
        let o = self.occupant.outputs();
        for (var, value) in [
            (Var::X1, o.x1),
            (Var::X1Dot, o.x1_dot),
            (Var::X1Ddot, o.x1_ddot),
            (Var::Theta2, o.theta2),
            (Var::Theta2Dot, o.theta2_dot),
            (Var::Theta2Ddot, o.theta2_ddot),
            (Var::Theta3, o.theta3),
            (Var::Theta3Dot, o.theta3_dot),
            (Var::Theta3Ddot, o.theta3_ddot),
            (Var::NeckAngle, o.neck_angle),
            (Var::NeckAngleDdot, o.neck_angle_ddot),
            (Var::LowerBodyDisplacement, o.lower_body_displacement),
            (Var::UpperBeltStretch, o.upper_belt_stretch),
            (Var::HeadDisplacement, o.head_displacement),
            (Var::BeltForceLower, o.belt_force_lower),
            (Var::BeltForceUpper, o.belt_force_upper),
            (Var::HeadAcceleration, o.head_acceleration),
            (Var::ChestAcceleration, o.chest_acceleration),
            (Var::EnergyKinetic, o.energy_kinetic),
            (Var::EnergyPotential, o.energy_potential),
            (Var::EnergyDissipated, o.energy_dissipated),
        ] {
            io.set_real(var, value);
        }
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(OccupantFmu);

#[cfg(test)]
mod fmu_tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmi2cs::xml::check_table(Var::TABLE).unwrap();
    }

    /// The parameter defaults of the FMU and of the physics crate are the same values.
    #[test]
    fn fmu_defaults_equal_physics_defaults() {
        let io = Io::from_table(Var::TABLE);
        let a = format!("{:?}", params(&io));
        let b = format!("{:?}", OccupantParams::default());
        assert_eq!(a, b);
    }
}
