//! Energies of the occupant: kinetic energy E, potential energy V (eq 21) and the
//! Rayleigh dissipation function D (eq 23) of the belt dampers.

use super::frame::{Coefficients, Frame};
use super::kinematics::{belt_stretch, velocities, VehicleMotion};
use super::params::OccupantParams;
use nalgebra::Vector3;

/// Kinetic energy E of the occupant in the road frame, J: translational energy of
/// the three CGs (heave included) plus the rotational energy of the middle and
/// upper body taken as uniform rods (`I = m l² / 12`). The rotation of the lower
/// body with the vehicle pitch (`I1 θ̇² / 2`) is left out: it depends only on the
/// prescribed vehicle motion and does not enter the equations of motion.
pub fn kinetic_energy(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> f64 {
    let masses = [p.m1, p.m2, p.m3];
    let vel = velocities(p, q, qdot, m);
    let trans: f64 = masses
        .iter()
        .zip(vel.iter())
        .map(|(mi, (vx, vy))| 0.5 * mi * (vx * vx + vy * vy))
        .sum();
    let rot = 0.5 * (p.m2 * p.l2 * p.l2 / 12.0) * qdot[1] * qdot[1]
        + 0.5 * (p.m3 * p.l3 * p.l3 / 12.0) * qdot[2] * qdot[2];
    trans + rot
}

/// Potential energy V of eq (21), J: gravity (heights above the road, including
/// the CG height h and the heave z), the two belt springs and the two pivot springs.
pub fn potential_energy(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> f64 {
    let base = p.cg_height + m.z + p.l1 * ((p.beta - m.theta).cos() - p.beta.cos());
    let y2 = base + 0.5 * p.l2 * q[1].cos();
    let y3 = base + p.l2 * q[1].cos() + 0.5 * p.l3 * q[2].cos();
    let grav = p.gravity * (p.m1 * base + p.m2 * y2 + p.m3 * y3);
    let (d1, d2) = belt_stretch(p, q, m);
    let e1 = d1 - p.slack_lower;
    let e2 = d2 - p.slack_upper;
    let r12 = q[1] - m.theta;
    let r23 = q[2] - q[1];
    grav + 0.5 * p.belt_stiffness_lower() * e1 * e1
        + 0.5 * p.belt_stiffness_upper() * e2 * e2
        + 0.5 * p.k_r12 * r12 * r12
        + 0.5 * p.k_r23 * r23 * r23
}

/// Rayleigh dissipation function D of eq (23), W/2 (the dissipated power is 2 D):
/// `D = ½ c1 δ̇1² + ½ c2 δ̇2²`.
pub fn dissipation(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> f64 {
    Frame::new(&Coefficients::new(p), q, m).dissipation(qdot)
}
