//! Equations of motion `A(q) q̈ = F(q, q̇, t)` (eqs 26b, 26e-26g, corrected) in the
//! coordinates relative to the vehicle `q = (u, θ2, θ3)`, `u = x1 - x`, their solution for
//! the accelerations, and the model linearised about the upright posture.

use super::frame::{solve, Coefficients, Frame};
use super::kinematics::VehicleMotion;
use super::params::OccupantParams;
use nalgebra::{Matrix3, Vector3};

/// Mass matrix `A(q)` of eq (26b), symmetric.
pub fn mass_matrix(p: &OccupantParams, q: &Vector3<f64>) -> Matrix3<f64> {
    Frame::new(&Coefficients::new(p), q, &VehicleMotion::default()).mass_matrix()
}

/// Right-hand side `F(q, q̇, t)` of `A q̈ = F` in the relative coordinates (eqs 26e-26g
/// with the corrections described in the README: the coefficient of the θ̇2² term in
/// f11, the signs of the θ̇3² and pivot-2 terms in f12, and the heave acceleration added
/// to gravity in f12 and f13). With `ẍ1 = a + ü` the vehicle acceleration moves to the
/// right: `F = F_abs - (A11, A21, A31) a`, where `F_abs` is the printed (corrected) form, whose
/// belt forces depend on `x1 - x = u` and `ẋ1 - v = u̇` only. Stated in [`Frame`].
pub fn rhs(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> Vector3<f64> {
    Frame::new(&Coefficients::new(p), q, m).rhs(qdot)
}

/// Solves `A(q) q̈ = F` (closed-form inverse of `A`); fails if `A` is not positive
/// definite or the accelerations are not finite.
pub fn accelerations(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> Result<Vector3<f64>, String> {
    let coef = Coefficients::new(p);
    let frame = Frame::new(&coef, q, m);
    solve(&frame, &frame.inverse_mass_matrix()?, q, qdot)
}

/// Mass and stiffness matrices of the model linearised about the upright,
/// unstretched state on a vehicle at rest (θ = z = 0).
pub fn linearised_matrices(p: &OccupantParams) -> (Matrix3<f64>, Matrix3<f64>) {
    let mass = mass_matrix(p, &Vector3::zeros());
    let (k1, k2) = (p.belt_stiffness_lower(), p.belt_stiffness_upper());
    let k11 = k1 + k2;
    let k12 = k2 * p.l4;
    let k22 = k2 * p.l4 * p.l4 + p.k_r12 + p.k_r23 - (0.5 * p.m2 + p.m3) * p.gravity * p.l2;
    let k23 = -p.k_r23;
    let k33 = p.k_r23 - 0.5 * p.m3 * p.gravity * p.l3;
    let stiff = Matrix3::new(k11, k12, 0.0, k12, k22, k23, 0.0, k23, k33);
    (mass, stiff)
}

/// Squared angular eigenfrequencies ω² (ascending) of the linearised model; a
/// negative value means the upright posture is unstable.
pub fn linearised_eigenvalues(p: &OccupantParams) -> Result<Vector3<f64>, String> {
    let (mass, stiff) = linearised_matrices(p);
    let chol = mass.cholesky().ok_or_else(|| {
        "occupant mass matrix is not positive definite in the upright posture \
         (needs m1, m2, m3, l2, l3 > 0)"
            .to_string()
    })?;
    let l_inv = chol
        .l()
        .try_inverse()
        .ok_or_else(|| "occupant mass matrix factor is singular".to_string())?;
    let sym = l_inv * stiff * l_inv.transpose();
    let sym = 0.5 * (sym + sym.transpose());
    let mut ev = sym.symmetric_eigenvalues();
    ev.as_mut_slice().sort_by(|a, b| a.total_cmp(b));
    Ok(ev)
}
