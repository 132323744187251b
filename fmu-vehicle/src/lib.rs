//! `vehicle`: the 3-DOF vehicle dynamics-crash plant FMU (body x, z, pitch; wheel spin;
//! suspension with active force; upper and lower front-end rails; rigid barrier).
//!
//! The physics is plain Rust in [`physics`]; this file maps it onto the FMI variable table.

pub mod physics;

use fmi2cs::{Io, Model, ModelInfo, Variable, Variables};
use physics::{Inputs, Outputs, Vehicle, VehicleParams};
use serde::{Deserialize, Serialize};

/// The vehicle's variables in value-reference order: inputs (from the controller), outputs,
/// parameters (the scenario's v0 and barrier_distance first).
#[derive(fmi2cs::Variables)]
#[fmi(group)]
pub struct Vars {
    inputs: Inputs,
    outputs: Outputs,
    params: VehicleParams,
}

/// Reads the parameters from the FMU's values.
pub fn params(io: &Io) -> VehicleParams {
    VehicleParams::read(io, Vars::PARAMS)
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
    const INFO: ModelInfo = ModelInfo::new(
        "vehicle",
        "3-DOF vehicle dynamics-crash plant: body x, z, pitch; wheel spin with Coulomb brakes; active suspension; upper and lower plastic front-end rails; rigid barrier",
    );

    fn variables() -> &'static [Variable] {
        Vars::table()
    }

    fn initialize(io: &Io, _t0: f64) -> Result<Self, String> {
        Ok(VehicleFmu {
            vehicle: Vehicle::new(params(io))?,
        })
    }

    fn step(&mut self, io: &Io, _t: f64, h: f64) -> Result<(), String> {
        self.vehicle.advance(&Inputs::read(io, Vars::INPUTS), h);
        // The integrated state alone (the outputs are computed once, when the layer asks).
        let ([x, z, theta], [v, ..]) = self.vehicle.body_state();
        if !(x.is_finite() && v.is_finite() && theta.is_finite() && z.is_finite()) {
            return Err(format!(
                "the state is no longer finite at t = {} (x = {x}, v = {v})",
                self.vehicle.time()
            ));
        }
        Ok(())
    }

    fn outputs(&self, io: &mut Io) {
        let o: Outputs = self.vehicle.outputs();
        o.write(io, Vars::OUTPUTS);
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(VehicleFmu);

#[cfg(test)]
mod fmu_tests {
    /// The table, the start values and the defaults' checks (fmi2cs::declare::self_check).
    #[test]
    fn the_model_passes_its_self_check() {
        fmi2cs::declare::self_check::<super::VehicleFmu>().unwrap();
    }
}
