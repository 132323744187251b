//! Three-mass occupant model: lower body (legs and pelvis), middle body (abdomen,
//! thorax, arms) and upper body (neck and head), restrained by a two-part seat belt
//! and driven by the prescribed motion of the vehicle body.
//!
//! Generalised coordinates, relative to the vehicle, `q = (u, θ2, θ3)`:
//! * `u = x1 - x`: longitudinal position of the lower body relative to the vehicle CG
//!   (m, forward positive; `x1` is its absolute position, `x` the vehicle's);
//! * `θ2`, `θ3`: angles of the middle and upper body from the vertical (rad,
//!   positive leaning forward).
//!
//! The vehicle CG motion (`x`, `v`, `a`, `z`, `θ` and their derivatives, see
//! [`VehicleMotion`]) is an input. The equations of motion read only its accelerations
//! (`a`, `z̈`, `θ̈`) and the pitch (`θ`, `θ̇`), so the occupant's answer does not depend on
//! the vehicle's position or speed reaching it before initialization; `x` and `v` only
//! enter the absolute outputs. The equations of motion follow from Lagrange's equations with the
//! kinetic energy [`kinetic_energy`], the potential energy [`potential_energy`] and
//! the Rayleigh function [`dissipation`]; they are assembled as
//! `A(q) q̈ = F(q, q̇, t)` ([`mass_matrix`], [`rhs`]) and integrated with an explicit
//! central-difference (kick-drift-kick) scheme. See the crate README for the
//! equations and for where they differ from the printed ones.
//!
//! Files: `params` ([`OccupantParams`] and their ranges), `kinematics`
//! (vehicle motion, body CG positions, velocities and accelerations, belt stretches
//! and forces), `equations` (mass matrix, right-hand side, their solution and the
//! linearised model), `frame` (the equations at one posture and vehicle motion, each
//! sine and cosine computed once: what the functions of `equations`, `kinematics` and
//! `energy` and the integrator evaluate), `energy` (E, V, D), `integrator`
//! ([`Occupant`]: state, time stepping, [`Outputs`]).

mod energy;
mod equations;
mod frame;
mod integrator;
mod kinematics;
mod params;
#[cfg(test)]
mod tests;

pub use energy::{dissipation, kinetic_energy, potential_energy};
pub use equations::{accelerations, linearised_eigenvalues, linearised_matrices, mass_matrix, rhs};
pub use integrator::{Occupant, Outputs};
pub use kinematics::{belt_forces, belt_stretch, belt_stretch_rate, body_positions, VehicleMotion};
pub use params::OccupantParams;
