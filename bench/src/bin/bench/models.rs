//! The model values sections 1 and 2 share: start values, the occupant's vehicle motion, and
//! the physics types built from them in-process.

use bench::in_process::vr;
use fmi2cs::Model;

/// The start values of `M` with `values` (by variable name) set.
pub fn io_with<M: Model>(values: &[(&str, f64)]) -> fmi2cs::Io {
    let mut io = fmi2cs::Io::from_table(M::variables());
    for (n, v) in values {
        io.set_real(vr::<M>(n), *v);
    }
    io
}

pub const VEHICLE_PARAMS: &[(&str, f64)] = &[("v0", 15.0), ("barrier_distance", 1e6)];
pub const ABS_INPUTS: &[(&str, f64)] = &[("v", 15.0), ("omega_front", 48.0), ("omega_rear", 49.0)];
pub const OCCUPANT_INPUTS: &[(&str, f64)] = &[("v", 15.0)];

/// The vehicle motion an occupant step sees: the motion at the start of the step and its rate.
pub fn occupant_motion() -> (
    occupant::physics::VehicleMotion,
    occupant::physics::VehicleMotion,
) {
    // A crash-like load inside every step: the car decelerates at 30 g and pitches.
    occupant::physics::VehicleMotion::crash_like()
}

pub fn new_vehicle() -> vehicle::physics::Vehicle {
    let io = io_with::<vehicle::VehicleFmu>(VEHICLE_PARAMS);
    vehicle::physics::Vehicle::new(vehicle::params(&io)).expect("vehicle")
}

pub fn new_occupant() -> occupant::physics::Occupant {
    let io = io_with::<occupant::OccupantFmu>(OCCUPANT_INPUTS);
    let (start, _) = occupant_motion();
    occupant::physics::Occupant::new(occupant::params(&io), &start).expect("occupant")
}
