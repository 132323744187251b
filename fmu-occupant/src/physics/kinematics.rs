//! Kinematics of the occupant: the prescribed vehicle motion ([`VehicleMotion`]), the
//! belt stretches, their rates and the belt forces (eqs 22a, 22b), and the absolute
//! positions, velocities and accelerations of the three body CGs (eqs 17-19, heave
//! included).
//!
//! Every function takes the occupant's coordinates relative to the vehicle,
//! `q = (u, θ2, θ3)` with `u = x1 - x` (see the module [`super`]); only the absolute
//! positions, velocities and accelerations add the vehicle's `x`, `v`, `a` back.

use super::frame::{Coefficients, Frame};
use super::params::OccupantParams;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Motion of the vehicle CG, SI units: `x` forward, `z` up (from static
/// equilibrium), `theta` pitch, positive nose-down.
///
/// The equations of motion read `a`, `z_ddot`, `theta`, `theta_dot` and `theta_ddot`;
/// `x`, `v`, `z` and `z_dot` only enter the absolute outputs (`x1`, `x1_dot`, the
/// energies), so the answer does not depend on them reaching the occupant before
/// initialization. `a` is the last input so that the others keep their value references.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(input, default)]
pub struct VehicleMotion {
    /// Vehicle CG longitudinal position (forward positive)
    ///
    /// Longitudinal position, m.
    #[fmi(start = 0.0, unit = "m")]
    pub x: f64,
    /// Vehicle CG longitudinal velocity
    ///
    /// Longitudinal velocity, m/s.
    #[fmi(start = 0.0, unit = "m/s")]
    pub v: f64,
    /// Vehicle CG heave from static equilibrium (up positive)
    ///
    /// Heave displacement, m.
    #[fmi(start = 0.0, unit = "m")]
    pub z: f64,
    /// Vehicle heave velocity
    ///
    /// Heave velocity, m/s.
    #[fmi(start = 0.0, unit = "m/s")]
    pub z_dot: f64,
    /// Vehicle heave acceleration
    ///
    /// Heave acceleration, m/s².
    #[fmi(start = 0.0, unit = "m/s2")]
    pub z_ddot: f64,
    /// Vehicle pitch angle (nose-down positive)
    ///
    /// Pitch angle, rad.
    #[fmi(start = 0.0, unit = "rad")]
    pub theta: f64,
    /// Vehicle pitch rate
    ///
    /// Pitch rate, rad/s.
    #[fmi(start = 0.0, unit = "rad/s")]
    pub theta_dot: f64,
    /// Vehicle pitch acceleration
    ///
    /// Pitch acceleration, rad/s².
    #[fmi(start = 0.0, unit = "rad/s2")]
    pub theta_ddot: f64,
    /// Vehicle CG longitudinal acceleration (forward positive; drives the occupant)
    ///
    /// Longitudinal acceleration, m/s²: with the pitch and heave accelerations it drives the
    /// occupant, whose lower body is stated relative to the vehicle.
    #[fmi(start = 0.0, unit = "m/s2")]
    pub a: f64,
}

impl VehicleMotion {
    /// The components in the order of the occupant FMU's inputs (value references 0-8), as a
    /// master sets them.
    pub fn input_values(&self) -> [f64; 9] {
        [
            self.x,
            self.v,
            self.z,
            self.z_dot,
            self.z_ddot,
            self.theta,
            self.theta_dot,
            self.theta_ddot,
            self.a,
        ]
    }

    /// `self + s · rate`, componentwise (linear extrapolation of the inputs).
    pub fn advanced(&self, rate: &VehicleMotion, s: f64) -> VehicleMotion {
        VehicleMotion {
            x: self.x + s * rate.x,
            v: self.v + s * rate.v,
            z: self.z + s * rate.z,
            z_dot: self.z_dot + s * rate.z_dot,
            z_ddot: self.z_ddot + s * rate.z_ddot,
            theta: self.theta + s * rate.theta,
            theta_dot: self.theta_dot + s * rate.theta_dot,
            theta_ddot: self.theta_ddot + s * rate.theta_ddot,
            a: self.a + s * rate.a,
        }
    }

    pub(super) fn is_finite(&self) -> bool {
        self.input_values().iter().all(|c| c.is_finite())
    }

    /// A crash-like vehicle motion for a step, as (the motion at its start, its rate): the car
    /// at 15 m/s decelerating at 30 g and pitching at 5 rad/s². The load the benchmarks and the
    /// `step-cost` example step the occupant under.
    pub fn crash_like() -> (VehicleMotion, VehicleMotion) {
        let start = VehicleMotion {
            v: 15.0,
            a: -300.0,
            ..Default::default()
        };
        let rate = VehicleMotion {
            x: 15.0,
            v: -300.0,
            theta_dot: 5.0,
            ..Default::default()
        };
        (start, rate)
    }
}

/// Belt stretches `(δ1, δ2)` (eqs 22a, 22b), m; `δ1 = x1 - x = u`,
/// `δ2 = u + l4 sin θ2 - l5 (sin γ - sin(γ - θ))`.
pub fn belt_stretch(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> (f64, f64) {
    Frame::new(&Coefficients::new(p), q, m).stretch()
}

/// Belt stretch rates `(δ̇1, δ̇2)`, m/s; `δ̇1 = u̇`.
pub fn belt_stretch_rate(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> (f64, f64) {
    Frame::new(&Coefficients::new(p), q, m).stretch_rate(qdot)
}

/// Belt forces `(lower, upper)`: spring plus damper force, N, positive when the
/// belt holds the occupant back.
pub fn belt_forces(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> (f64, f64) {
    Frame::new(&Coefficients::new(p), q, m).belt_forces(qdot)
}

/// Absolute positions `(X, Y)` of the lower-, middle- and upper-body CGs, m: X is
/// the longitudinal position in the road frame, Y the height above the static
/// height of the vehicle CG (heave included).
pub fn body_positions(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> [(f64, f64); 3] {
    let phi1 = p.beta - m.theta;
    let p1 = (m.x + q[0] - p.l1 * phi1.sin(), m.z + p.l1 * phi1.cos());
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let p2 = (p1.0 + 0.5 * p.l2 * s2, p1.1 + 0.5 * p.l2 * c2);
    let p3 = (
        p1.0 + p.l2 * s2 + 0.5 * p.l3 * s3,
        p1.1 + p.l2 * c2 + 0.5 * p.l3 * c3,
    );
    [p1, p2, p3]
}

/// Absolute velocities of the three body CGs.
pub(super) fn velocities(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> [(f64, f64); 3] {
    let phi1 = p.beta - m.theta;
    let v1 = (
        m.v + qdot[0] + p.l1 * m.theta_dot * phi1.cos(),
        m.z_dot + p.l1 * m.theta_dot * phi1.sin(),
    );
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let (w2, w3) = (qdot[1], qdot[2]);
    let v2 = (v1.0 + 0.5 * p.l2 * w2 * c2, v1.1 - 0.5 * p.l2 * w2 * s2);
    let v3 = (
        v1.0 + p.l2 * w2 * c2 + 0.5 * p.l3 * w3 * c3,
        v1.1 - p.l2 * w2 * s2 - 0.5 * p.l3 * w3 * s3,
    );
    [v1, v2, v3]
}

/// Absolute accelerations of the three body CGs (kinematic, gravity not included).
pub(super) fn cg_accelerations(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    qddot: &Vector3<f64>,
    m: &VehicleMotion,
) -> [(f64, f64); 3] {
    let phi1 = p.beta - m.theta;
    let (sp, cp) = phi1.sin_cos();
    let thd2 = m.theta_dot * m.theta_dot;
    let a1 = (
        m.a + qddot[0] + p.l1 * (m.theta_ddot * cp + thd2 * sp),
        m.z_ddot + p.l1 * (m.theta_ddot * sp - thd2 * cp),
    );
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let (w2, w3) = (qdot[1], qdot[2]);
    let (e2, e3) = (qddot[1], qddot[2]);
    // unit-rod tip acceleration for angle t, rate w, angular acceleration e
    let tip2 = (e2 * c2 - w2 * w2 * s2, -e2 * s2 - w2 * w2 * c2);
    let tip3 = (e3 * c3 - w3 * w3 * s3, -e3 * s3 - w3 * w3 * c3);
    let a2 = (a1.0 + 0.5 * p.l2 * tip2.0, a1.1 + 0.5 * p.l2 * tip2.1);
    let a3 = (
        a1.0 + p.l2 * tip2.0 + 0.5 * p.l3 * tip3.0,
        a1.1 + p.l2 * tip2.1 + 0.5 * p.l3 * tip3.1,
    );
    [a1, a2, a3]
}

/// Longitudinal position of the upper-body CG relative to the vehicle CG translation
/// (eq 19b less `x`), m.
pub(super) fn longitudinal_upper_cg(p: &OccupantParams, q: &Vector3<f64>, theta: f64) -> f64 {
    // eq (19b) with x1 = x + u, less x
    q[0] + p.l1 * (p.beta.sin() - (p.beta - theta).sin())
        + p.l2 * q[1].sin()
        + 0.5 * p.l3 * q[2].sin()
}
