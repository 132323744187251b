//! The equations of motion at one posture and vehicle motion ([`Frame`]): the belt stretches and
//! forces (eqs 22a, 22b), the mass matrix `A(q)` (eq 26b) and its closed-form inverse, and the
//! right-hand side `F(q, q̇, t)` (eqs 26e-26g, corrected, relative coordinates), with every
//! sine and cosine computed once: one `sin_cos` per angle (θ2, θ3 and the vehicle pitch θ), the
//! others by the angle-sum identities. The integrator evaluates the accelerations three times
//! per sub-step at the same posture and vehicle motion (only the velocities differ), so it
//! builds one frame per sub-step; the public functions of `equations`, `kinematics` and
//! `energy` that state the same equations build one per call.

use super::kinematics::VehicleMotion;
use super::params::OccupantParams;
use nalgebra::{Matrix3, Vector3};

/// The parameters' combinations the equations use (computed once per communication step).
#[derive(Clone, Copy, Debug)]
pub(super) struct Coefficients {
    /// m1 + m2 + m3.
    mt: f64,
    /// First moment of the middle body about pivot 1 and of the upper body about pivot 2:
    /// `(m2/2 + m3) l2`, `(m3/2) l3`.
    m2l2: f64,
    m3l3: f64,
    /// Constant entries of A: A22, A33, and A23 / cos(θ2 - θ3).
    a22: f64,
    a33: f64,
    a23: f64,
    /// Belt stiffnesses and damping coefficients (lower, upper), slacks.
    k1: f64,
    k2: f64,
    c1: f64,
    c2: f64,
    slack1: f64,
    slack2: f64,
    l1: f64,
    l2: f64,
    l4: f64,
    l5: f64,
    k_r12: f64,
    k_r23: f64,
    gravity: f64,
    sin_beta: f64,
    cos_beta: f64,
    sin_gamma: f64,
    cos_gamma: f64,
}

impl Coefficients {
    pub(super) fn new(p: &OccupantParams) -> Self {
        let (sin_beta, cos_beta) = p.beta.sin_cos();
        let (sin_gamma, cos_gamma) = p.gamma.sin_cos();
        Coefficients {
            mt: p.total_mass(),
            m2l2: (0.5 * p.m2 + p.m3) * p.l2,
            m3l3: 0.5 * p.m3 * p.l3,
            a22: (p.m2 / 3.0 + p.m3) * p.l2 * p.l2,
            a33: p.m3 / 3.0 * p.l3 * p.l3,
            a23: 0.5 * p.m3 * p.l2 * p.l3,
            k1: p.belt_stiffness_lower(),
            k2: p.belt_stiffness_upper(),
            c1: p.belt_damping_lower(),
            c2: p.belt_damping_upper(),
            slack1: p.slack_lower,
            slack2: p.slack_upper,
            l1: p.l1,
            l2: p.l2,
            l4: p.l4,
            l5: p.l5,
            k_r12: p.k_r12,
            k_r23: p.k_r23,
            gravity: p.gravity,
            sin_beta,
            cos_beta,
            sin_gamma,
            cos_gamma,
        }
    }
}

/// Everything of `A q̈ = F` that depends on the posture `q` and the vehicle motion only.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame<'c> {
    c: &'c Coefficients,
    angles: (f64, f64),
    /// sin θ2, cos θ2, sin θ3, sin(θ2 - θ3).
    s2: f64,
    c2: f64,
    s3: f64,
    s23: f64,
    /// The mass matrix's off-diagonal entries A12, A13, A23.
    a12: f64,
    a13: f64,
    a23: f64,
    /// Belt stretches δ1, δ2 and the part of δ̇2 from the vehicle pitch, `l5 θ̇ cos(γ - θ)`.
    d1: f64,
    d2: f64,
    dd2_pitch: f64,
    /// The velocity-independent part of F (vehicle inertia, pitch terms, gravity, pivot
    /// springs, belt springs).
    f0: [f64; 3],
}

impl<'c> Frame<'c> {
    pub(super) fn new(c: &'c Coefficients, q: &Vector3<f64>, m: &VehicleMotion) -> Self {
        let (u, t2, t3) = (q[0], q[1], q[2]);
        let (s2, c2) = t2.sin_cos();
        let (s3, c3) = t3.sin_cos();
        let (sth, cth) = m.theta.sin_cos();
        // φ1 = β - θ, φ2 = φ1 + θ2, φ3 = φ1 + θ3, and γ - θ, by the angle-sum identities
        let sp1 = c.sin_beta * cth - c.cos_beta * sth;
        let cp1 = c.cos_beta * cth + c.sin_beta * sth;
        let (sp2, cp2) = (sp1 * c2 + cp1 * s2, cp1 * c2 - sp1 * s2);
        let (sp3, cp3) = (sp1 * c3 + cp1 * s3, cp1 * c3 - sp1 * s3);
        let sgt = c.sin_gamma * cth - c.cos_gamma * sth;
        let cgt = c.cos_gamma * cth + c.sin_gamma * sth;
        let s23 = s2 * c3 - c2 * s3;
        let c23 = c2 * c3 + s2 * s3;

        // belt stretches (eqs 22a, 22b)
        let d1 = u;
        let d2 = d1 + c.l4 * s2 - c.l5 * (c.sin_gamma - sgt);
        let (thd, thdd) = (m.theta_dot, m.theta_ddot);
        let thd2 = thd * thd;
        let g_eff = c.gravity + m.z_ddot;
        let l3 = c.m3l3; // (m3/2) l3
        let spring1 = c.k1 * (d1 - c.slack1);
        let spring2 = c.k2 * (d2 - c.slack2);
        // the vehicle's acceleration a enters as -(A11, A21, A31) a
        let f01 = -c.mt * m.a - c.mt * c.l1 * (thdd * cp1 + thd2 * sp1) - spring1 - spring2;
        let f02 = -c.m2l2 * c2 * m.a - c.m2l2 * c.l1 * (thdd * cp2 + thd2 * sp2)
            + c.m2l2 * g_eff * s2
            - c.l4 * c2 * spring2
            - c.k_r12 * (t2 - m.theta)
            + c.k_r23 * (t3 - t2);
        let f03 = -l3 * c3 * m.a - l3 * c.l1 * (thdd * cp3 + thd2 * sp3) + l3 * g_eff * s3
            - c.k_r23 * (t3 - t2);
        Frame {
            c,
            angles: (t2, t3),
            s2,
            c2,
            s3,
            s23,
            a12: c.m2l2 * c2,
            a13: l3 * c3,
            a23: c.a23 * c23,
            d1,
            d2,
            dd2_pitch: c.l5 * thd * cgt,
            f0: [f01, f02, f03],
        }
    }

    /// Belt stretches `(δ1, δ2)`, m.
    pub(super) fn stretch(&self) -> (f64, f64) {
        (self.d1, self.d2)
    }

    /// Belt stretch rates `(δ̇1, δ̇2)`, m/s.
    pub(super) fn stretch_rate(&self, qdot: &Vector3<f64>) -> (f64, f64) {
        let dd1 = qdot[0];
        (dd1, dd1 + self.c.l4 * qdot[1] * self.c2 - self.dd2_pitch)
    }

    /// The dampers' parts of the belt forces `(lower, upper)`, N.
    fn damping(&self, qdot: &Vector3<f64>) -> (f64, f64) {
        let (dd1, dd2) = self.stretch_rate(qdot);
        (self.c.c1 * dd1, self.c.c2 * dd2)
    }

    /// Belt forces `(lower, upper)`: spring plus damper, N.
    pub(super) fn belt_forces(&self, qdot: &Vector3<f64>) -> (f64, f64) {
        let (fd1, fd2) = self.damping(qdot);
        (
            self.c.k1 * (self.d1 - self.c.slack1) + fd1,
            self.c.k2 * (self.d2 - self.c.slack2) + fd2,
        )
    }

    /// Rayleigh dissipation function D of eq (23), W/2.
    pub(super) fn dissipation(&self, qdot: &Vector3<f64>) -> f64 {
        let (dd1, dd2) = self.stretch_rate(qdot);
        0.5 * self.c.c1 * dd1 * dd1 + 0.5 * self.c.c2 * dd2 * dd2
    }

    /// The mass matrix `A(q)` of eq (26b).
    pub(super) fn mass_matrix(&self) -> Matrix3<f64> {
        let c = &self.c;
        Matrix3::new(
            c.mt, self.a12, self.a13, self.a12, c.a22, self.a23, self.a13, self.a23, c.a33,
        )
    }

    /// The right-hand side `F(q, q̇, t)`: the velocity-independent part plus the
    /// centripetal terms and the belt dampers.
    pub(super) fn rhs(&self, qdot: &Vector3<f64>) -> Vector3<f64> {
        let c = &self.c;
        let (w2, w3) = (qdot[1], qdot[2]);
        let (w22, w33) = (w2 * w2, w3 * w3);
        let (fd1, fd2) = self.damping(qdot);
        let l23 = c.m3l3 * c.l2; // (m3/2) l2 l3
        Vector3::new(
            self.f0[0] + c.m2l2 * w22 * self.s2 + c.m3l3 * w33 * self.s3 - fd1 - fd2,
            self.f0[1] - l23 * w33 * self.s23 - c.l4 * self.c2 * fd2,
            self.f0[2] + l23 * w22 * self.s23,
        )
    }

    /// `A⁻¹`, in closed form (adjugate over determinant, `A` symmetric), or an error when `A`
    /// is not positive definite (a leading principal minor not > 0).
    pub(super) fn inverse_mass_matrix(&self) -> Result<Inverse, String> {
        let (a11, a22, a33) = (self.c.mt, self.c.a22, self.c.a33);
        let (a12, a13, a23) = (self.a12, self.a13, self.a23);
        let c11 = a22 * a33 - a23 * a23;
        let c12 = a13 * a23 - a12 * a33;
        let c13 = a12 * a23 - a13 * a22;
        let c22 = a11 * a33 - a13 * a13;
        let c23 = a12 * a13 - a11 * a23;
        let c33 = a11 * a22 - a12 * a12;
        let det = a11 * c11 + a12 * c12 + a13 * c13;
        // `!(x > 0)` also catches NaN
        if !(a11 > 0.0 && c33 > 0.0 && det > 0.0 && det.is_finite()) {
            return Err(format!(
                "occupant mass matrix is not positive definite at theta2 = {}, theta3 = {} \
                 (needs m1, m2, m3, l2, l3 > 0)",
                self.angles.0, self.angles.1
            ));
        }
        let r = 1.0 / det;
        Ok(Inverse([
            c11 * r,
            c12 * r,
            c13 * r,
            c22 * r,
            c23 * r,
            c33 * r,
        ]))
    }
}

/// The inverse of the (symmetric) mass matrix: entries 11, 12, 13, 22, 23, 33.
#[derive(Clone, Copy, Debug)]
pub(super) struct Inverse([f64; 6]);

impl Inverse {
    /// `A⁻¹ f`.
    pub(super) fn apply(&self, f: &Vector3<f64>) -> Vector3<f64> {
        let [i11, i12, i13, i22, i23, i33] = self.0;
        Vector3::new(
            i11 * f[0] + i12 * f[1] + i13 * f[2],
            i12 * f[0] + i22 * f[1] + i23 * f[2],
            i13 * f[0] + i23 * f[1] + i33 * f[2],
        )
    }
}

/// The accelerations `q̈ = A⁻¹ F(q̇)` at `frame`, checked to be finite.
pub(super) fn solve(
    frame: &Frame,
    inverse: &Inverse,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
) -> Result<Vector3<f64>, String> {
    let acc = inverse.apply(&frame.rhs(qdot));
    if acc.iter().all(|c| c.is_finite()) {
        Ok(acc)
    } else {
        Err(format!(
            "occupant accelerations are not finite at q = ({}, {}, {}), qdot = ({}, {}, {})",
            q[0], q[1], q[2], qdot[0], qdot[1], qdot[2]
        ))
    }
}
