//! Plant of the 3-DOF vehicle dynamics-crash model: body surge x, heave z and pitch θ, two
//! axle spins with the slip-based tyre model and Coulomb brakes, a passive-plus-active
//! suspension, and two multi-stage plastic front rails hitting a rigid barrier.
//!
//! Plain Rust, no FFI; the FMI layer wraps [`Vehicle`]. See the crate README for the
//! equations as implemented and the deviations from the printed ones.
//!
//! Files: `params` ([`VehicleParams`] and their checks), `rail` (the rails' force-deflection
//! curves and plastic history), `io` ([`Inputs`], [`Outputs`]), `equations` (the force laws and
//! the force evaluation at one state), `integrator` (communication steps of kick-drift-kick
//! sub-steps), `energy` (kinetic, potential and rail energy, dissipation and work), `model`
//! ([`Vehicle`]: state, construction, outputs), `tests` (the printed forms against the corrected).

mod energy;
mod equations;
mod integrator;
mod io;
mod model;
mod params;
mod rail;
#[cfg(test)]
mod tests;

pub use io::{Inputs, Outputs};
pub use model::Vehicle;
pub use params::VehicleParams;
pub use rail::{RailCurve, RailState, MAX_STAGES};

/// Travel of the upper and lower rail tips since t = 0 (positive towards the barrier), m, at CG
/// position `x` and pitch `theta`: a rail touches the barrier when its travel reaches
/// `barrier_distance`. Used to place the barrier where the first rail touches at a given time.
pub fn rail_tip_travel(p: &VehicleParams, x: f64, theta: f64) -> (f64, f64) {
    let (u, l) = equations::rail_deflections(p, x, theta);
    (u + p.barrier_distance, l + p.barrier_distance)
}
