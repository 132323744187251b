//! `occupant`: the 3-mass occupant FMU (lower body, middle body, head and neck) on a two-spring
//! seat belt, driven by the vehicle motion.
//!
//! The vehicle motion arrives as inputs at each communication point. With
//! `fmi2SetRealInputDerivatives` (first order) the inputs are interpolated linearly inside a
//! communication step (`canInterpolateInputs="true"`); without, they are held.

pub mod physics;

use fmi2cs::{Io, Model, ModelInfo, Variable, Variables};
use physics::{Occupant, OccupantParams, VehicleMotion};
use serde::{Deserialize, Serialize};

/// The occupant's variables in value-reference order: inputs (the vehicle CG motion), outputs,
/// parameters.
#[derive(fmi2cs::Variables)]
#[fmi(group)]
pub struct Vars {
    inputs: VehicleMotion,
    outputs: physics::Outputs,
    params: OccupantParams,
}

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

/// Reads the parameters from the FMU's values.
pub fn params(io: &Io) -> OccupantParams {
    OccupantParams::read(io, Vars::PARAMS)
}

impl Model for OccupantFmu {
    const INFO: ModelInfo = ModelInfo {
        can_interpolate_inputs: true,
        ..ModelInfo::new(
            "occupant",
            "Three-mass occupant (lower body, middle body, head and neck) on a two-spring seat belt, driven by the vehicle motion",
        )
    };

    fn variables() -> &'static [Variable] {
        Vars::table()
    }

    fn initialize(io: &Io, t0: f64) -> Result<Self, String> {
        let start = VehicleMotion::read(io, Vars::INPUTS);
        let occupant = Occupant::new(params(io), &start)?.with_start_time(t0);
        Ok(OccupantFmu { occupant })
    }

    fn step(&mut self, io: &Io, _t: f64, h: f64) -> Result<(), String> {
        let start = VehicleMotion::read(io, Vars::INPUTS);
        let rate = VehicleMotion::read_derivatives(io, Vars::INPUTS);
        self.occupant.advance(&start, &rate, h)
    }

    fn outputs(&self, io: &mut Io) {
        self.occupant.outputs().write(io, Vars::OUTPUTS);
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(OccupantFmu);

#[cfg(test)]
mod fmu_tests {
    /// The table, the start values and the defaults' checks (fmi2cs::declare::self_check).
    #[test]
    fn the_model_passes_its_self_check() {
        fmi2cs::declare::self_check::<super::OccupantFmu>().unwrap();
    }
}
