//! `vehicle`: the 3-DOF vehicle dynamics-crash plant FMU (body x, z, pitch; wheel spin;
//! suspension with active force; upper and lower front-end rails; rigid barrier).
//!
//! The physics is plain Rust in [`physics`]; this file maps it onto the FMI variable table.

pub mod physics;

use fmi2cs::{Io, Model, ModelInfo, Variable};
use physics::{Inputs, RailCurve, Vehicle, VehicleParams, MAX_STAGES};
use serde::{Deserialize, Serialize};

fmi2cs::variable_table! {
    /// The vehicle's variables; the discriminant is the value reference.
    pub enum Var {
        // Inputs from the controller.
        BrakeTorqueFront = Variable::input("brake_torque_front", 0.0, "N.m").describe("Brake torque at the front axle (magnitude; negative values act as 0)"),
        BrakeTorqueRear = Variable::input("brake_torque_rear", 0.0, "N.m").describe("Brake torque at the rear axle (magnitude; negative values act as 0)"),
        SuspensionForceFront = Variable::input("suspension_force_front", 0.0, "N").describe("Active suspension force demand at the front axle, positive up on the body; the plant enforces the actuator stroke limit"),
        SuspensionForceRear = Variable::input("suspension_force_rear", 0.0, "N").describe("Active suspension force demand at the rear axle, positive up on the body; the plant enforces the actuator stroke limit"),
        // Outputs.
        X = Variable::output("x", "m").describe("CG longitudinal position since t = 0 (forward positive)"),
        V = Variable::output("v", "m/s").describe("CG longitudinal velocity"),
        A = Variable::output("a", "m/s2").describe("CG longitudinal acceleration (negative when decelerating)"),
        Z = Variable::output("z", "m").describe("CG heave from static equilibrium (up positive)"),
        ZDot = Variable::output("z_dot", "m/s").describe("Heave velocity"),
        ZDdot = Variable::output("z_ddot", "m/s2").describe("Heave acceleration"),
        Theta = Variable::output("theta", "rad").describe("Pitch angle (nose-down positive)"),
        ThetaDot = Variable::output("theta_dot", "rad/s").describe("Pitch rate"),
        ThetaDdot = Variable::output("theta_ddot", "rad/s2").describe("Pitch acceleration"),
        OmegaFront = Variable::output("omega_front", "rad/s").describe("Front axle spin rate"),
        OmegaRear = Variable::output("omega_rear", "rad/s").describe("Rear axle spin rate"),
        SlipFront = Variable::output("slip_front", "").describe("Front tyre slip, eq (3a) regularised"),
        SlipRear = Variable::output("slip_rear", "").describe("Rear tyre slip, eq (3a) regularised"),
        TyreLoadFront = Variable::output("tyre_load_front", "N").describe("Front axle tyre load (>= 0; 0 when the wheels are off the road)"),
        TyreLoadRear = Variable::output("tyre_load_rear", "N").describe("Rear axle tyre load (>= 0)"),
        BrakeForceFront = Variable::output("brake_force_front", "N").describe("Front tyre longitudinal force, positive retarding"),
        BrakeForceRear = Variable::output("brake_force_rear", "N").describe("Rear tyre longitudinal force, positive retarding"),
        RailDeflectionUpper = Variable::output("rail_deflection_upper", "m").describe("Upper rail deflection, eq (9a) (0 before contact)"),
        RailDeflectionLower = Variable::output("rail_deflection_lower", "m").describe("Lower rail deflection, eq (9b) corrected (0 before contact)"),
        RailForceUpper = Variable::output("rail_force_upper", "N").describe("Upper rail force, pushing the car back"),
        RailForceLower = Variable::output("rail_force_lower", "N").describe("Lower rail force, pushing the car back"),
        RailTipTravelUpper = Variable::output("rail_tip_travel_upper", "m").describe("Travel of the upper rail tip since t = 0; the rail touches when it reaches barrier_distance"),
        RailTipTravelLower = Variable::output("rail_tip_travel_lower", "m").describe("Travel of the lower rail tip since t = 0; the rail touches when it reaches barrier_distance"),
        Crush = Variable::output("crush", "m").describe("CG travel since first contact (0 before)"),
        SuspensionTravelFront = Variable::output("suspension_travel_front", "m").describe("Front suspension travel from static (body up positive)"),
        SuspensionTravelRear = Variable::output("suspension_travel_rear", "m").describe("Rear suspension travel from static (body up positive)"),
        InContact = Variable::boolean_output("in_contact").describe("A rail is in contact with the barrier"),
        WheelLiftedFront = Variable::boolean_output("wheel_lifted_front").describe("The front wheels are off the road"),
        WheelLiftedRear = Variable::boolean_output("wheel_lifted_rear").describe("The rear wheels are off the road"),
        EnergyKinetic = Variable::output("energy_kinetic", "J").describe("Kinetic energy: body translation and pitch, wheel spin"),
        EnergyPotential = Variable::output("energy_potential", "J").describe("Suspension spring and gravity potential energy, relative to static equilibrium"),
        EnergyDamper = Variable::output("energy_damper", "J").describe("Energy dissipated in the suspension dampers since t = 0"),
        EnergyBrake = Variable::output("energy_brake", "J").describe("Energy dissipated in the brakes since t = 0"),
        EnergyTyreSlip = Variable::output("energy_tyre_slip", "J").describe("Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)"),
        EnergyTyreMoment = Variable::output("energy_tyre_moment", "J").describe("Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq 12)"),
        EnergyRail = Variable::output("energy_rail", "J").describe("Energy absorbed by the rails since t = 0"),
        EnergyActuator = Variable::output("energy_actuator", "J").describe("Work done by the active suspension on the system since t = 0"),
        EnergyInitial = Variable::output("energy_initial", "J").describe("Total energy at t = 0"),
        EnergyResidual = Variable::output("energy_residual", "").describe("Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator - initial) / initial"),
        // Scenario parameters.
        V0 = Variable::parameter("v0", 15.0, "m/s").range(-100.0, 100.0).describe("Initial forward speed; the wheels start rolling without slip (scenario parameter)"),
        BarrierDistance = Variable::parameter("barrier_distance", 1e3, "m").range(0.0, 1e6).describe("Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario parameter)"),
        // Vehicle parameters.
        Mass = Variable::parameter("mass", 1200.0, "kg").range(1.0, 1e5).describe("Body mass m (paper)"),
        PitchInertia = Variable::parameter("pitch_inertia", 1490.0, "kg.m2").range(1.0, 1e6).describe("Pitch moment of inertia I_yy about the CG (paper)"),
        KSuspFront = Variable::parameter("k_susp_front", 36.5e3, "N/m").range(1.0, 1e8).describe("Front suspension stiffness k_Sf (paper)"),
        KSuspRear = Variable::parameter("k_susp_rear", 27.5e3, "N/m").range(1.0, 1e8).describe("Rear suspension stiffness k_Sr (paper)"),
        CSuspFront = Variable::parameter("c_susp_front", 2200.0, "N.s/m").range(1e-3, 1e7).describe("Front suspension damping c_f (paper); > 0, it also sets how a lifted wheel drops"),
        CSuspRear = Variable::parameter("c_susp_rear", 1800.0, "N.s/m").range(1e-3, 1e7).describe("Rear suspension damping c_r (paper); > 0"),
        LFront = Variable::parameter("l_front", 1.185, "m").range(1e-3, 10.0).describe("CG to front axle l_f; the rail tips are as far ahead (paper)"),
        LRear = Variable::parameter("l_rear", 1.58, "m").range(1e-3, 10.0).describe("CG to rear axle l_r (paper)"),
        CgHeight = Variable::parameter("cg_height", 0.452, "m").range(0.0, 5.0).describe("CG height above the road h (paper)"),
        EUpper = Variable::parameter("e_upper", 0.15, "m").range(0.0, 2.0).describe("Upper rail height above the CG e_1 (project default)"),
        ELower = Variable::parameter("e_lower", 0.25, "m").range(0.0, 2.0).describe("Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car nose-down)"),
        UpperRailStages = Variable::integer_parameter("upper_rail_stages", 4).range(1.0, 6.0)
            .describe("Number of stages of the upper rail curve, eq (8) (project default 4: 84 kN at 40 mm, 95 kN at 0.35 m, 125 kN at 0.60 m)"),
        UpperRailStiffness1 = Variable::parameter("upper_rail_stiffness_1", 2100000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 1 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStiffness2 = Variable::parameter("upper_rail_stiffness_2", 35500.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 2 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStiffness3 = Variable::parameter("upper_rail_stiffness_3", 120000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 3 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStiffness4 = Variable::parameter("upper_rail_stiffness_4", 900000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 4 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStiffness5 = Variable::parameter("upper_rail_stiffness_5", 0.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 5 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStiffness6 = Variable::parameter("upper_rail_stiffness_6", 0.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 6 of the upper rail curve, eq (8) (project default; unused beyond upper_rail_stages)"),
        UpperRailStageEnd1 = Variable::parameter("upper_rail_stage_end_1", 0.04, "m").range(0.0, 10.0)
            .describe("Deflection where stage 1 of the upper rail ends, eq (8); strictly increasing (project default; unused beyond upper_rail_stages - 1)"),
        UpperRailStageEnd2 = Variable::parameter("upper_rail_stage_end_2", 0.35, "m").range(0.0, 10.0)
            .describe("Deflection where stage 2 of the upper rail ends, eq (8); strictly increasing (project default; unused beyond upper_rail_stages - 1)"),
        UpperRailStageEnd3 = Variable::parameter("upper_rail_stage_end_3", 0.6, "m").range(0.0, 10.0)
            .describe("Deflection where stage 3 of the upper rail ends, eq (8); strictly increasing (project default; unused beyond upper_rail_stages - 1)"),
        UpperRailStageEnd4 = Variable::parameter("upper_rail_stage_end_4", 0.0, "m").range(0.0, 10.0)
            .describe("Deflection where stage 4 of the upper rail ends, eq (8); strictly increasing (project default; unused beyond upper_rail_stages - 1)"),
        UpperRailStageEnd5 = Variable::parameter("upper_rail_stage_end_5", 0.0, "m").range(0.0, 10.0)
            .describe("Deflection where stage 5 of the upper rail ends, eq (8); strictly increasing (project default; unused beyond upper_rail_stages - 1)"),
        LowerRailStages = Variable::integer_parameter("lower_rail_stages", 4).range(1.0, 6.0)
            .describe("Number of stages of the lower rail curve, eq (8) (project default 4: 136 kN at 40 mm, 155 kN at 0.35 m, 205 kN at 0.60 m)"),
        LowerRailStiffness1 = Variable::parameter("lower_rail_stiffness_1", 3400000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 1 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStiffness2 = Variable::parameter("lower_rail_stiffness_2", 61300.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 2 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStiffness3 = Variable::parameter("lower_rail_stiffness_3", 200000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 3 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStiffness4 = Variable::parameter("lower_rail_stiffness_4", 1500000.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 4 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStiffness5 = Variable::parameter("lower_rail_stiffness_5", 0.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 5 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStiffness6 = Variable::parameter("lower_rail_stiffness_6", 0.0, "N/m").range(0.0, 1e9)
            .describe("Slope of stage 6 of the lower rail curve, eq (8) (project default; unused beyond lower_rail_stages)"),
        LowerRailStageEnd1 = Variable::parameter("lower_rail_stage_end_1", 0.04, "m").range(0.0, 10.0)
            .describe("Deflection where stage 1 of the lower rail ends, eq (8); strictly increasing (project default; unused beyond lower_rail_stages - 1)"),
        LowerRailStageEnd2 = Variable::parameter("lower_rail_stage_end_2", 0.35, "m").range(0.0, 10.0)
            .describe("Deflection where stage 2 of the lower rail ends, eq (8); strictly increasing (project default; unused beyond lower_rail_stages - 1)"),
        LowerRailStageEnd3 = Variable::parameter("lower_rail_stage_end_3", 0.6, "m").range(0.0, 10.0)
            .describe("Deflection where stage 3 of the lower rail ends, eq (8); strictly increasing (project default; unused beyond lower_rail_stages - 1)"),
        LowerRailStageEnd4 = Variable::parameter("lower_rail_stage_end_4", 0.0, "m").range(0.0, 10.0)
            .describe("Deflection where stage 4 of the lower rail ends, eq (8); strictly increasing (project default; unused beyond lower_rail_stages - 1)"),
        LowerRailStageEnd5 = Variable::parameter("lower_rail_stage_end_5", 0.0, "m").range(0.0, 10.0)
            .describe("Deflection where stage 5 of the lower rail ends, eq (8); strictly increasing (project default; unused beyond lower_rail_stages - 1)"),
        RailRestitution = Variable::parameter("rail_restitution", 0.010, "m").range(1e-6, 1.0).describe("Deflection over which an unloading rail's force falls to 0 before it is deactivated for good (project default; paper: small restitution, plastic)"),
        FrontTyreBarrierTravel = Variable::parameter("front_tyre_barrier_travel", 0.50, "m").range(0.0, 1e3).describe("CG travel after first contact at which the front wheels reach the barrier; while the travel is at least this the front tyres carry no longitudinal force (project default; paper text)"),
        WheelRadius = Variable::parameter("wheel_radius", 0.30, "m").range(0.05, 2.0).describe("Wheel rolling radius r_w (project default)"),
        WheelInertiaFront = Variable::parameter("wheel_inertia_front", 2.0, "kg.m2").range(1e-3, 1e3).describe("Front axle spin inertia (project default)"),
        WheelInertiaRear = Variable::parameter("wheel_inertia_rear", 2.0, "kg.m2").range(1e-3, 1e3).describe("Rear axle spin inertia (project default)"),
        MuPeak = Variable::parameter("mu_peak", 0.9, "").range(0.0, 3.0).describe("Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)"),
        SlipPeak = Variable::parameter("slip_peak", 0.2, "").range(1e-3, 1.0).describe("Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)"),
        SlipVelocityFloor = Variable::parameter("slip_velocity_floor", 0.5, "m/s").range(1e-3, 10.0).describe("Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)"),
        ActuatorStroke = Variable::parameter("actuator_stroke", 0.100, "m").range(1e-3, 1.0).describe("Active suspension stroke from static in the direction of the force (paper text: 100 mm)"),
        ActuatorFade = Variable::parameter("actuator_fade", 0.005, "m").range(1e-6, 1.0).describe("Travel over which the active force fades to 0 before the stroke end (project default); <= actuator_stroke"),
        Gravity = Variable::parameter("gravity", 9.81, "m/s2").range(0.0, 100.0).describe("Gravitational acceleration (project default)"),
        InternalStep = Variable::parameter("internal_step", 1e-5, "s").range(1e-8, 1e-4).describe("Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step shortened (project default)"),
    }
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "vehicle",
    model_name: "vehicle",
    description: "3-DOF vehicle dynamics-crash plant: body x, z, pitch; wheel spin with Coulomb brakes; active suspension; upper and lower plastic front-end rails; rigid barrier",
    author: "crash co-simulation FMUs project",
    version: env!("CARGO_PKG_VERSION"),
    default_start: 0.0,
    default_stop: 2.0,
    default_step: 1e-3,
    can_interpolate_inputs: false,
};

const UPPER_K: [Var; MAX_STAGES] = [
    Var::UpperRailStiffness1,
    Var::UpperRailStiffness2,
    Var::UpperRailStiffness3,
    Var::UpperRailStiffness4,
    Var::UpperRailStiffness5,
    Var::UpperRailStiffness6,
];
const UPPER_END: [Var; MAX_STAGES - 1] = [
    Var::UpperRailStageEnd1,
    Var::UpperRailStageEnd2,
    Var::UpperRailStageEnd3,
    Var::UpperRailStageEnd4,
    Var::UpperRailStageEnd5,
];
const LOWER_K: [Var; MAX_STAGES] = [
    Var::LowerRailStiffness1,
    Var::LowerRailStiffness2,
    Var::LowerRailStiffness3,
    Var::LowerRailStiffness4,
    Var::LowerRailStiffness5,
    Var::LowerRailStiffness6,
];
const LOWER_END: [Var; MAX_STAGES - 1] = [
    Var::LowerRailStageEnd1,
    Var::LowerRailStageEnd2,
    Var::LowerRailStageEnd3,
    Var::LowerRailStageEnd4,
    Var::LowerRailStageEnd5,
];

fn rail(io: &Io, stages: Var, k: &[Var; MAX_STAGES], end: &[Var; MAX_STAGES - 1]) -> RailCurve {
    RailCurve {
        stages: io.integer(stages).max(0) as usize,
        stiffness: k.map(|v| io.real(v)),
        stage_end: end.map(|v| io.real(v)),
    }
}

/// Reads the parameters from the FMU's values.
pub fn params(io: &Io) -> VehicleParams {
    VehicleParams {
        mass: io.real(Var::Mass),
        pitch_inertia: io.real(Var::PitchInertia),
        k_susp_front: io.real(Var::KSuspFront),
        k_susp_rear: io.real(Var::KSuspRear),
        c_susp_front: io.real(Var::CSuspFront),
        c_susp_rear: io.real(Var::CSuspRear),
        l_front: io.real(Var::LFront),
        l_rear: io.real(Var::LRear),
        cg_height: io.real(Var::CgHeight),
        e_upper: io.real(Var::EUpper),
        e_lower: io.real(Var::ELower),
        upper_rail: rail(io, Var::UpperRailStages, &UPPER_K, &UPPER_END),
        lower_rail: rail(io, Var::LowerRailStages, &LOWER_K, &LOWER_END),
        rail_restitution: io.real(Var::RailRestitution),
        front_tyre_barrier_travel: io.real(Var::FrontTyreBarrierTravel),
        wheel_radius: io.real(Var::WheelRadius),
        wheel_inertia_front: io.real(Var::WheelInertiaFront),
        wheel_inertia_rear: io.real(Var::WheelInertiaRear),
        mu_peak: io.real(Var::MuPeak),
        slip_peak: io.real(Var::SlipPeak),
        slip_velocity_floor: io.real(Var::SlipVelocityFloor),
        actuator_stroke: io.real(Var::ActuatorStroke),
        actuator_fade: io.real(Var::ActuatorFade),
        gravity: io.real(Var::Gravity),
        internal_step: io.real(Var::InternalStep),
        v0: io.real(Var::V0),
        barrier_distance: io.real(Var::BarrierDistance),
    }
}

fn inputs(io: &Io) -> Inputs {
    Inputs {
        brake_torque_front: io.real(Var::BrakeTorqueFront),
        brake_torque_rear: io.real(Var::BrakeTorqueRear),
        suspension_force_front: io.real(Var::SuspensionForceFront),
        suspension_force_rear: io.real(Var::SuspensionForceRear),
    }
}

/// The FMU's model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct VehicleFmu {
    vehicle: Vehicle,
}

impl VehicleFmu {
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
}

impl Model for VehicleFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        Var::TABLE
    }

    fn initialize(io: &Io, _t0: f64) -> Result<Self, String> {
        Ok(VehicleFmu {
            vehicle: Vehicle::new(params(io))?,
        })
    }

    fn step(&mut self, io: &Io, _t: f64, h: f64) -> Result<(), String> {
        self.vehicle.advance(&inputs(io), h);
        let o = self.vehicle.outputs();
        if !(o.x.is_finite() && o.v.is_finite() && o.theta.is_finite() && o.z.is_finite()) {
            return Err(format!(
                "the state is no longer finite at t = {} (x = {}, v = {})",
                self.vehicle.time(),
                o.x,
                o.v
            ));
        }
        Ok(())
    }

    fn outputs(&self, io: &mut Io) {
        let o = self.vehicle.outputs();
        let (tip_u, tip_l) = physics::rail_tip_travel(self.vehicle.params(), o.x, o.theta);
        for (var, value) in [
            (Var::X, o.x),
            (Var::V, o.v),
            (Var::A, o.a),
            (Var::Z, o.z),
            (Var::ZDot, o.z_dot),
            (Var::ZDdot, o.z_ddot),
            (Var::Theta, o.theta),
            (Var::ThetaDot, o.theta_dot),
            (Var::ThetaDdot, o.theta_ddot),
            (Var::OmegaFront, o.omega_front),
            (Var::OmegaRear, o.omega_rear),
            (Var::SlipFront, o.slip_front),
            (Var::SlipRear, o.slip_rear),
            (Var::TyreLoadFront, o.tyre_load_front),
            (Var::TyreLoadRear, o.tyre_load_rear),
            (Var::BrakeForceFront, o.brake_force_front),
            (Var::BrakeForceRear, o.brake_force_rear),
            (Var::RailDeflectionUpper, o.rail_deflection_upper),
            (Var::RailDeflectionLower, o.rail_deflection_lower),
            (Var::RailForceUpper, o.rail_force_upper),
            (Var::RailForceLower, o.rail_force_lower),
            (Var::RailTipTravelUpper, tip_u),
            (Var::RailTipTravelLower, tip_l),
            (Var::Crush, o.crush),
            (Var::SuspensionTravelFront, o.suspension_travel_front),
            (Var::SuspensionTravelRear, o.suspension_travel_rear),
            (Var::EnergyKinetic, o.energy_kinetic),
            (Var::EnergyPotential, o.energy_potential),
            (Var::EnergyDamper, o.energy_damper),
            (Var::EnergyBrake, o.energy_brake),
            (Var::EnergyTyreSlip, o.energy_tyre_slip),
            (Var::EnergyTyreMoment, o.energy_tyre_moment),
            (Var::EnergyRail, o.energy_rail),
            (Var::EnergyActuator, o.energy_actuator),
            (Var::EnergyInitial, o.energy_initial),
            (Var::EnergyResidual, o.energy_residual),
        ] {
            io.set_real(var, value);
        }
        io.set_boolean(Var::InContact, o.in_contact);
        io.set_boolean(Var::WheelLiftedFront, o.wheel_lifted_front);
        io.set_boolean(Var::WheelLiftedRear, o.wheel_lifted_rear);
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(VehicleFmu);

#[cfg(test)]
mod fmu_tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmi2cs::xml::check_table(Var::TABLE).unwrap();
    }

    /// The FMU's start values are the physics crate's defaults (apart from the scenario).
    #[test]
    fn fmu_defaults_equal_physics_defaults() {
        let io = Io::from_table(Var::TABLE);
        let mut from_table = params(&io);
        let defaults = VehicleParams::default();
        from_table.v0 = defaults.v0;
        from_table.barrier_distance = defaults.barrier_distance;
        assert_eq!(format!("{from_table:?}"), format!("{defaults:?}"));
    }
}
