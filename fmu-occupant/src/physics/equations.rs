//! Equations of motion `A(q) q̈ = F(q, q̇, t)` (eqs 26b, 26e-26g, corrected) in the
//! coordinates relative to the vehicle `q = (u, θ2, θ3)`, `u = x1 - x`, their solution for
//! the accelerations, and the model linearised about the upright posture.

use super::kinematics::{belt_forces, VehicleMotion};
use super::params::OccupantParams;
use nalgebra::{Matrix3, Vector3};

/// Mass matrix `A(q)` of eq (26b), symmetric.
pub fn mass_matrix(p: &OccupantParams, q: &Vector3<f64>) -> Matrix3<f64> {
    let (t2, t3) = (q[1], q[2]);
    let a11 = p.total_mass();
    let a12 = (0.5 * p.m2 + p.m3) * p.l2 * t2.cos();
    let a13 = 0.5 * p.m3 * p.l3 * t3.cos();
    let a22 = (p.m2 / 3.0 + p.m3) * p.l2 * p.l2;
    let a23 = 0.5 * p.m3 * p.l2 * p.l3 * (t2 - t3).cos();
    let a33 = p.m3 / 3.0 * p.l3 * p.l3;
    Matrix3::new(a11, a12, a13, a12, a22, a23, a13, a23, a33)
}

/// Right-hand side `F(q, q̇, t)` of `A q̈ = F` in the relative coordinates (eqs 26e-26g
/// with the corrections described in the README: the coefficient of the θ̇2² term in
/// f11, the signs of the θ̇3² and pivot-2 terms in f12, and the heave acceleration added
/// to gravity in f12 and f13). With `ẍ1 = a + ü` the vehicle acceleration moves to the
/// right: `F = F_abs - (A11, A21, A31) a`, where `F_abs` is the printed (corrected) form, whose belt
/// forces depend on `x1 - x = u` and `ẋ1 - v = u̇` only.
pub fn rhs(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> Vector3<f64> {
    let (t2, t3) = (q[1], q[2]);
    let (w2, w3) = (qdot[1], qdot[2]);
    let (th, thd, thdd) = (m.theta, m.theta_dot, m.theta_ddot);
    let mt = p.total_mass();
    let c2m = 0.5 * p.m2 + p.m3; // first moment factor of the middle body about pivot 1
    let c3m = 0.5 * p.m3; // first moment factor of the upper body about pivot 2
    let g_eff = p.gravity + m.z_ddot;

    let phi1 = p.beta - th;
    let phi2 = phi1 + t2;
    let phi3 = phi1 + t3;
    let (s2, c2) = t2.sin_cos();
    let (s3, c3) = t3.sin_cos();
    let s23 = (t2 - t3).sin();
    let acc = m.a; // vehicle longitudinal acceleration: the inertia load -(A11, A21, A31) a

    let (f_lower, f_upper) = belt_forces(p, q, qdot, m);

    let thd2 = thd * thd;
    let f11 = -mt * acc - mt * p.l1 * (thdd * phi1.cos() + thd2 * phi1.sin())
        + c2m * p.l2 * w2 * w2 * s2
        + c3m * p.l3 * w3 * w3 * s3
        - f_lower
        - f_upper;
    let f12 = -c2m * p.l2 * c2 * acc
        - c2m * p.l1 * p.l2 * (thdd * phi2.cos() + thd2 * phi2.sin())
        - c3m * p.l2 * p.l3 * w3 * w3 * s23
        + c2m * g_eff * p.l2 * s2
        - p.l4 * c2 * f_upper
        - p.k_r12 * (t2 - th)
        + p.k_r23 * (t3 - t2);
    let f13 = -c3m * p.l3 * c3 * acc - c3m * p.l1 * p.l3 * (thdd * phi3.cos() + thd2 * phi3.sin())
        + c3m * p.l2 * p.l3 * w2 * w2 * s23
        + c3m * g_eff * p.l3 * s3
        - p.k_r23 * (t3 - t2);
    Vector3::new(f11, f12, f13)
}

/// Solves `A(q) q̈ = F` by Cholesky factorisation; fails if `A` is not positive
/// definite.
pub fn accelerations(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> Result<Vector3<f64>, String> {
    let a = mass_matrix(p, q);
    let chol = a.cholesky().ok_or_else(|| {
        format!(
            "occupant mass matrix is not positive definite at theta2 = {}, theta3 = {} \
             (needs m1, m2, m3, l2, l3 > 0)",
            q[1], q[2]
        )
    })?;
    let acc = chol.solve(&rhs(p, q, qdot, m));
    if acc.iter().all(|c| c.is_finite()) {
        Ok(acc)
    } else {
        Err(format!(
            "occupant accelerations are not finite at q = ({}, {}, {}), qdot = ({}, {}, {})",
            q[0], q[1], q[2], qdot[0], qdot[1], qdot[2]
        ))
    }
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
