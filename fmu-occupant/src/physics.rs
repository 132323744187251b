//! Three-mass occupant model: lower body (legs and pelvis), middle body (abdomen,
//! thorax, arms) and upper body (neck and head), restrained by a two-part seat belt
//! and driven by the prescribed motion of the vehicle body.
//!
//! Generalised coordinates `q = (x1, θ2, θ3)`:
//! * `x1`: absolute longitudinal position of the lower body (m, forward positive);
//! * `θ2`, `θ3`: angles of the middle and upper body from the vertical (rad,
//!   positive leaning forward).
//!
//! The vehicle CG motion (`x`, `z`, `θ` and their derivatives, see [`VehicleMotion`])
//! is an input. The equations of motion follow from Lagrange's equations with the
//! kinetic energy [`kinetic_energy`], the potential energy [`potential_energy`] and
//! the Rayleigh function [`dissipation`]; they are assembled as
//! `A(q) q̈ = F(q, q̇, t)` ([`mass_matrix`], [`rhs`]) and integrated with an explicit
//! central-difference (kick-drift-kick) scheme. See the crate README for the
//! equations and for where they differ from the printed ones.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Model parameters. Every field is an FMI parameter of the same name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OccupantParams {
    /// Lower-body mass (legs and pelvis), kg. Source: paper, "Secondary impact"
    /// data (26.68 kg). Range (0, 500].
    pub m1: f64,
    /// Middle-body mass (abdomen, thorax, arms), kg. Source: paper, "Secondary
    /// impact" data (46.06 kg). Range (0, 500].
    pub m2: f64,
    /// Upper-body mass (neck and head), kg. Source: paper, "Secondary impact" data
    /// (5.52 kg). Range (0, 100].
    pub m3: f64,
    /// Rotational stiffness of pivot 1 (lower/middle body, acts on θ2 - θ), N m/rad.
    /// Source: paper, "Secondary impact" data (280). Range [0, 1e6].
    pub k_r12: f64,
    /// Rotational stiffness of pivot 2 (middle/upper body, acts on θ3 - θ2), N m/rad.
    /// Source: paper, "Secondary impact" data (200). Range [0, 1e6].
    pub k_r23: f64,
    /// Distance from the vehicle CG to the lower-body CG (pivot 1), m. Source:
    /// paper, "Secondary impact" data (0.30). Range [0, 3].
    pub l1: f64,
    /// Middle-body length (pivot 1 to pivot 2; its CG is at mid-length), m.
    /// Source: paper, "Secondary impact" data (0.427). Range (0, 2].
    pub l2: f64,
    /// Upper-body length (its CG is at mid-length), m. Source: paper, "Secondary
    /// impact" data (0.24). Range (0, 2].
    pub l3: f64,
    /// Lever arm of the upper belt on the middle body (the belt stretch grows by
    /// `l4 sin θ2`, eq 22b), m. Source: paper, "Secondary impact" data (0.30).
    /// Range [0, 2].
    pub l4: f64,
    /// Distance from the vehicle CG to the upper belt anchor, m. Source: paper,
    /// "Secondary impact" data (0.35). Range [0, 3].
    pub l5: f64,
    /// Angle from the vertical through the vehicle CG to the line CG - lower-body
    /// CG (rearwards), rad. Source: project default 60° (the paper gives no value;
    /// places the lower body 0.26 m behind and 0.15 m above the CG). Range [-π, π].
    pub beta: f64,
    /// Angle from the vertical through the vehicle CG to the line CG - upper belt
    /// anchor (rearwards), rad. Source: project default 30° (the paper gives no
    /// value; anchor 0.30 m above and 0.175 m behind the CG). Range [-π, π].
    pub gamma: f64,
    /// Total seat-belt stiffness (lower + upper spring), N/m. Source: paper,
    /// "Secondary impact" (98.1 kN/m). Range [0, 1e8].
    pub belt_stiffness_total: f64,
    /// Fraction of the belt stiffness and damping carried by the upper belt, -.
    /// Source: paper, upper:lower = 2:3, i.e. 0.4. Range [0, 1].
    pub belt_upper_share: f64,
    /// Belt damping ratio ζ, -: the total damping coefficient is
    /// `2 ζ sqrt(k_total (m1 + m2 + m3))`, split like the stiffness. Source: paper
    /// "damping coefficient of 20 %", read as a damping ratio of 0.2 (project
    /// reading). Range [0, 10].
    pub belt_damping_ratio: f64,
    /// Slack (rest offset) of the lower belt spring δs1, m. Source: paper (zero).
    /// Range [0, 0.5].
    pub slack_lower: f64,
    /// Slack (rest offset) of the upper belt spring δs2, m. Source: paper (zero).
    /// Range [0, 0.5].
    pub slack_upper: f64,
    /// Height h of the vehicle CG above the road, m; sets the level of the
    /// gravitational potential energy (eq 21) only. Source: paper, vehicle data
    /// (0.452 m). Range [0, 5].
    pub cg_height: f64,
    /// Gravitational acceleration, m/s². Source: project default 9.81. Range [0, 100].
    pub gravity: f64,
    /// Internal integration step of the central-difference scheme, s. Source:
    /// project default 1e-5 s: far below the explicit stability limit 2 / ω_max
    /// (ω_max ≈ 60 rad/s for the fastest linearised mode with the defaults) and
    /// short against the millisecond features of a crash pulse. Range
    /// [1e-9, 1e-2]; it must also satisfy `internal_step · ω_max <= 1` (checked by
    /// [`Occupant::new`]).
    pub internal_step: f64,
}

impl Default for OccupantParams {
    fn default() -> Self {
        Self {
            m1: 26.68,
            m2: 46.06,
            m3: 5.52,
            k_r12: 280.0,
            k_r23: 200.0,
            l1: 0.30,
            l2: 0.427,
            l3: 0.24,
            l4: 0.30,
            l5: 0.35,
            beta: 60f64.to_radians(),
            gamma: 30f64.to_radians(),
            belt_stiffness_total: 98.1e3,
            belt_upper_share: 0.4,
            belt_damping_ratio: 0.2,
            slack_lower: 0.0,
            slack_upper: 0.0,
            cg_height: 0.452,
            gravity: 9.81,
            internal_step: 1e-5,
        }
    }
}

/// Allowed interval of one parameter.
struct Range {
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
}

impl Range {
    fn check(&self) -> Result<(), String> {
        let below = if self.lo_open {
            self.value <= self.lo
        } else {
            self.value < self.lo
        };
        if !self.value.is_finite() || below || self.value > self.hi {
            let open = if self.lo_open { "(" } else { "[" };
            return Err(format!(
                "parameter {} = {} is outside the allowed range {}{}, {}]",
                self.name, self.value, open, self.lo, self.hi
            ));
        }
        Ok(())
    }
}

impl OccupantParams {
    /// m1 + m2 + m3, kg.
    pub fn total_mass(&self) -> f64 {
        self.m1 + self.m2 + self.m3
    }
    /// Lower belt stiffness k1, N/m.
    pub fn belt_stiffness_lower(&self) -> f64 {
        self.belt_stiffness_total * (1.0 - self.belt_upper_share)
    }
    /// Upper belt stiffness k2, N/m.
    pub fn belt_stiffness_upper(&self) -> f64 {
        self.belt_stiffness_total * self.belt_upper_share
    }
    /// Total belt damping coefficient `2 ζ sqrt(k_total m_total)`, N s/m.
    pub fn belt_damping_total(&self) -> f64 {
        2.0 * self.belt_damping_ratio * (self.belt_stiffness_total * self.total_mass()).sqrt()
    }
    /// Lower belt damping coefficient c1, N s/m.
    pub fn belt_damping_lower(&self) -> f64 {
        self.belt_damping_total() * (1.0 - self.belt_upper_share)
    }
    /// Upper belt damping coefficient c2, N s/m.
    pub fn belt_damping_upper(&self) -> f64 {
        self.belt_damping_total() * self.belt_upper_share
    }

    /// Checks every parameter against its allowed range.
    pub fn validate(&self) -> Result<(), String> {
        use std::f64::consts::PI;
        let r = |name, value, lo, hi, lo_open| Range {
            name,
            value,
            lo,
            hi,
            lo_open,
        };
        let ranges = [
            r("m1", self.m1, 0.0, 500.0, true),
            r("m2", self.m2, 0.0, 500.0, true),
            r("m3", self.m3, 0.0, 100.0, true),
            r("k_r12", self.k_r12, 0.0, 1e6, false),
            r("k_r23", self.k_r23, 0.0, 1e6, false),
            r("l1", self.l1, 0.0, 3.0, false),
            r("l2", self.l2, 0.0, 2.0, true),
            r("l3", self.l3, 0.0, 2.0, true),
            r("l4", self.l4, 0.0, 2.0, false),
            r("l5", self.l5, 0.0, 3.0, false),
            r("beta", self.beta, -PI, PI, false),
            r("gamma", self.gamma, -PI, PI, false),
            r(
                "belt_stiffness_total",
                self.belt_stiffness_total,
                0.0,
                1e8,
                false,
            ),
            r("belt_upper_share", self.belt_upper_share, 0.0, 1.0, false),
            r(
                "belt_damping_ratio",
                self.belt_damping_ratio,
                0.0,
                10.0,
                false,
            ),
            r("slack_lower", self.slack_lower, 0.0, 0.5, false),
            r("slack_upper", self.slack_upper, 0.0, 0.5, false),
            r("cg_height", self.cg_height, 0.0, 5.0, false),
            r("gravity", self.gravity, 0.0, 100.0, false),
            r("internal_step", self.internal_step, 1e-9, 1e-2, false),
        ];
        for range in &ranges {
            range.check()?;
        }
        Ok(())
    }
}

/// Motion of the vehicle CG, SI units: `x` forward, `z` up (from static
/// equilibrium), `theta` pitch, positive nose-down.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleMotion {
    /// Longitudinal position, m.
    pub x: f64,
    /// Longitudinal velocity, m/s.
    pub v: f64,
    /// Heave displacement, m.
    pub z: f64,
    /// Heave velocity, m/s.
    pub z_dot: f64,
    /// Heave acceleration, m/s².
    pub z_ddot: f64,
    /// Pitch angle, rad.
    pub theta: f64,
    /// Pitch rate, rad/s.
    pub theta_dot: f64,
    /// Pitch acceleration, rad/s².
    pub theta_ddot: f64,
}

impl VehicleMotion {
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
        }
    }

    fn is_finite(&self) -> bool {
        [
            self.x,
            self.v,
            self.z,
            self.z_dot,
            self.z_ddot,
            self.theta,
            self.theta_dot,
            self.theta_ddot,
        ]
        .iter()
        .all(|c| c.is_finite())
    }
}

/// Belt stretches `(δ1, δ2)` (eqs 22a, 22b), m.
pub fn belt_stretch(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> (f64, f64) {
    let d1 = q[0] - m.x;
    let d2 = d1 + p.l4 * q[1].sin() - p.l5 * (p.gamma.sin() - (p.gamma - m.theta).sin());
    (d1, d2)
}

/// Belt stretch rates `(δ̇1, δ̇2)`, m/s.
pub fn belt_stretch_rate(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> (f64, f64) {
    let dd1 = qdot[0] - m.v;
    let dd2 = dd1 + p.l4 * qdot[1] * q[1].cos() - p.l5 * m.theta_dot * (p.gamma - m.theta).cos();
    (dd1, dd2)
}

/// Belt forces `(lower, upper)`: spring plus damper force, N, positive when the
/// belt holds the occupant back.
pub fn belt_forces(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> (f64, f64) {
    let (d1, d2) = belt_stretch(p, q, m);
    let (dd1, dd2) = belt_stretch_rate(p, q, qdot, m);
    (
        p.belt_stiffness_lower() * (d1 - p.slack_lower) + p.belt_damping_lower() * dd1,
        p.belt_stiffness_upper() * (d2 - p.slack_upper) + p.belt_damping_upper() * dd2,
    )
}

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

/// Right-hand side `F(q, q̇, t)` of `A q̈ = F` (eqs 26e-26g with the corrections
/// described in the README: the coefficient of the θ̇2² term in f11, the signs of
/// the θ̇3² and pivot-2 terms in f12, and the heave acceleration added to gravity
/// in f12 and f13).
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
    let s3 = t3.sin();
    let s23 = (t2 - t3).sin();

    let (d1, d2) = belt_stretch(p, q, m);
    let (dd1, dd2) = belt_stretch_rate(p, q, qdot, m);
    let f_lower = p.belt_stiffness_lower() * (d1 - p.slack_lower) + p.belt_damping_lower() * dd1;
    let f_upper = p.belt_stiffness_upper() * (d2 - p.slack_upper) + p.belt_damping_upper() * dd2;

    let thd2 = thd * thd;
    let f11 = -mt * p.l1 * (thdd * phi1.cos() + thd2 * phi1.sin())
        + c2m * p.l2 * w2 * w2 * s2
        + c3m * p.l3 * w3 * w3 * s3
        - f_lower
        - f_upper;
    let f12 = -c2m * p.l1 * p.l2 * (thdd * phi2.cos() + thd2 * phi2.sin())
        - c3m * p.l2 * p.l3 * w3 * w3 * s23
        + c2m * g_eff * p.l2 * s2
        - p.l4 * c2 * f_upper
        - p.k_r12 * (t2 - th)
        + p.k_r23 * (t3 - t2);
    let f13 = -c3m * p.l1 * p.l3 * (thdd * phi3.cos() + thd2 * phi3.sin())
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

/// Absolute positions `(X, Y)` of the lower-, middle- and upper-body CGs, m: X is
/// the longitudinal position in the road frame, Y the height above the static
/// height of the vehicle CG (heave included).
pub fn body_positions(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> [(f64, f64); 3] {
    let phi1 = p.beta - m.theta;
    let p1 = (q[0] - p.l1 * phi1.sin(), m.z + p.l1 * phi1.cos());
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
fn velocities(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> [(f64, f64); 3] {
    let phi1 = p.beta - m.theta;
    let v1 = (
        qdot[0] + p.l1 * m.theta_dot * phi1.cos(),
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
fn cg_accelerations(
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
        qddot[0] + p.l1 * (m.theta_ddot * cp + thd2 * sp),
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

/// Rayleigh dissipation function D of eq (23), W/2 (the dissipated power is 2 D).
pub fn dissipation(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qdot: &Vector3<f64>,
    m: &VehicleMotion,
) -> f64 {
    let (dd1, dd2) = belt_stretch_rate(p, q, qdot, m);
    0.5 * p.belt_damping_lower() * dd1 * dd1 + 0.5 * p.belt_damping_upper() * dd2 * dd2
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

fn flush(v: &mut Vector3<f64>) {
    for c in v.iter_mut() {
        if c.abs() < f64::MIN_POSITIVE {
            *c = 0.0;
        }
    }
}

/// Output values of the occupant model at the current time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Lower-body longitudinal position, m.
    pub x1: f64,
    /// Lower-body velocity, m/s.
    pub x1_dot: f64,
    /// Lower-body acceleration, m/s².
    pub x1_ddot: f64,
    /// Middle-body angle from the vertical, rad.
    pub theta2: f64,
    /// Middle-body angular rate, rad/s.
    pub theta2_dot: f64,
    /// Middle-body angular acceleration, rad/s².
    pub theta2_ddot: f64,
    /// Upper-body angle from the vertical, rad.
    pub theta3: f64,
    /// Upper-body angular rate, rad/s.
    pub theta3_dot: f64,
    /// Upper-body angular acceleration, rad/s².
    pub theta3_ddot: f64,
    /// Neck angle θ3 - θ2, rad.
    pub neck_angle: f64,
    /// Neck angular acceleration θ̈3 - θ̈2, rad/s².
    pub neck_angle_ddot: f64,
    /// Lower-body displacement relative to the vehicle, x1 - x (= lower belt
    /// stretch δ1), m.
    pub lower_body_displacement: f64,
    /// Upper belt stretch δ2 (eq 22b), m.
    pub upper_belt_stretch: f64,
    /// Forward travel of the upper-body CG relative to the vehicle CG translation,
    /// `X_m3(t) - X_m3(0) - (x(t) - x(0))`, m.
    pub head_displacement: f64,
    /// Lower belt spring + damper force, N, positive when holding the occupant back.
    pub belt_force_lower: f64,
    /// Upper belt spring + damper force, N, positive when holding the occupant back.
    pub belt_force_upper: f64,
    /// Magnitude of the absolute acceleration of the upper-body CG (heave included,
    /// gravity not), m/s².
    pub head_acceleration: f64,
    /// Magnitude of the absolute acceleration of the middle-body CG (heave
    /// included, gravity not), m/s².
    pub chest_acceleration: f64,
    /// Kinetic energy E, J.
    pub energy_kinetic: f64,
    /// Potential energy V (eq 21), J.
    pub energy_potential: f64,
    /// Energy dissipated in the belt dampers since the start, J.
    pub energy_dissipated: f64,
}

/// State of the occupant model. Serialising and deserialising it (parameters
/// included) restores it bit-exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Occupant {
    params: OccupantParams,
    time: f64,
    q: [f64; 3],
    qdot: [f64; 3],
    qddot: [f64; 3],
    motion: VehicleMotion,
    x_m3_start: f64,
    x_start: f64,
    energy_dissipated: f64,
}

fn longitudinal_upper_cg(p: &OccupantParams, q: &Vector3<f64>, theta: f64) -> f64 {
    // eq (19b)
    q[0] + p.l1 * (p.beta.sin() - (p.beta - theta).sin())
        + p.l2 * q[1].sin()
        + 0.5 * p.l3 * q[2].sin()
}

impl Occupant {
    /// Occupant sitting upright (θ2 = θ3 = 0, no angular rates), moving with the
    /// vehicle (ẋ1 = v) with the belts at rest: x1 = x + the stiffness-weighted
    /// mean of the two slacks (x1 = x with zero slack), which leaves no net belt
    /// force on x1.
    pub fn new(params: OccupantParams, motion: &VehicleMotion) -> Result<Self, String> {
        let (k1, k2) = (params.belt_stiffness_lower(), params.belt_stiffness_upper());
        let offset = if k1 + k2 > 0.0 {
            (k1 * params.slack_lower + k2 * params.slack_upper) / (k1 + k2)
        } else {
            params.slack_lower
        };
        Self::with_state(
            params,
            motion,
            [motion.x + offset, 0.0, 0.0],
            [motion.v, 0.0, 0.0],
        )
    }

    /// Occupant in an arbitrary initial state `q = (x1, θ2, θ3)`,
    /// `qdot = (ẋ1, θ̇2, θ̇3)` (absolute x1 and ẋ1). The head displacement output is
    /// measured from this state.
    pub fn with_state(
        params: OccupantParams,
        motion: &VehicleMotion,
        q: [f64; 3],
        qdot: [f64; 3],
    ) -> Result<Self, String> {
        params.validate()?;
        if !motion.is_finite() {
            return Err(format!("vehicle motion inputs are not finite: {motion:?}"));
        }
        if !q.iter().chain(qdot.iter()).all(|c| c.is_finite()) {
            return Err(format!(
                "occupant initial state is not finite: q = {q:?}, qdot = {qdot:?}"
            ));
        }
        // Positive definiteness of A, checked in the upright posture ...
        if mass_matrix(&params, &Vector3::zeros()).cholesky().is_none() {
            return Err(
                "occupant mass matrix (eq 26b) is not positive definite in the \
                 upright posture (needs m1, m2, m3, l2, l3 > 0)"
                    .to_string(),
            );
        }
        // ... and the internal step against the fastest linearised mode.
        let ev = linearised_eigenvalues(&params)?;
        let omega_max = ev.max().max(0.0).sqrt();
        if params.internal_step * omega_max > 1.0 {
            return Err(format!(
                "parameter internal_step = {} is too large for the explicit integrator: \
                 the fastest linearised mode has omega = {:.1} rad/s, so internal_step \
                 must be <= {:.3e} s",
                params.internal_step,
                omega_max,
                1.0 / omega_max
            ));
        }
        let qv = Vector3::from(q);
        let qdv = Vector3::from(qdot);
        // ... and at the initial state itself (the check that the run-time solve
        // repeats at every evaluation).
        let qdd = accelerations(&params, &qv, &qdv, motion)?;
        let x_m3_start = longitudinal_upper_cg(&params, &qv, motion.theta);
        Ok(Self {
            params,
            time: 0.0,
            q,
            qdot,
            qddot: qdd.into(),
            motion: *motion,
            x_m3_start,
            x_start: motion.x,
            energy_dissipated: 0.0,
        })
    }

    /// Sets the current time (e.g. the FMI start time) without changing the state.
    pub fn with_start_time(mut self, t0: f64) -> Self {
        self.time = t0;
        self
    }

    /// Model parameters.
    pub fn params(&self) -> &OccupantParams {
        &self.params
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Generalised coordinates `(x1, θ2, θ3)`.
    pub fn q(&self) -> [f64; 3] {
        self.q
    }

    /// Generalised velocities `(ẋ1, θ̇2, θ̇3)`.
    pub fn qdot(&self) -> [f64; 3] {
        self.qdot
    }

    /// Vehicle motion at the current time (the end of the last step).
    pub fn motion(&self) -> &VehicleMotion {
        &self.motion
    }

    /// Advances by one communication step of length `h` (> 0). The vehicle motion
    /// inside the step is `start + s · rate` for `s` in `[0, h]` (a zero `rate`
    /// holds the start values). Sub-steps are `internal_step` long, the last one
    /// shortened so that the step ends exactly at `h`. On error the state is left
    /// unchanged.
    pub fn advance(
        &mut self,
        start: &VehicleMotion,
        rate: &VehicleMotion,
        h: f64,
    ) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communication step h = {h} must be finite and > 0"));
        }
        if !start.is_finite() || !rate.is_finite() {
            return Err(format!(
                "vehicle motion inputs are not finite: start = {start:?}, rate = {rate:?}"
            ));
        }
        let p = &self.params;
        let dt = p.internal_step;
        let n_full = (h / dt).floor();
        let remainder = h - n_full * dt;
        let n_steps = n_full as u64 + u64::from(remainder > 1e-9 * dt);

        let mut q = Vector3::from(self.q);
        let mut v = Vector3::from(self.qdot);
        let mut dissipated = self.energy_dissipated;
        let mut s0 = 0.0;
        let mut m0 = *start;
        let mut a0 = accelerations(p, &q, &v, &m0)?;
        let mut power0 = 2.0 * dissipation(p, &q, &v, &m0);
        for k in 1..=n_steps {
            let s1 = if k == n_steps { h } else { k as f64 * dt };
            let step = s1 - s0;
            let m1 = start.advanced(rate, s1);
            // kick - drift
            let v_half = v + 0.5 * step * a0;
            q += step * v_half;
            // closing kick: the velocity-dependent forces are evaluated explicitly
            // at a predicted end velocity, then once more at the corrected one.
            let a_pred = accelerations(p, &q, &v_half, &m1)?;
            let v_pred = v_half + 0.5 * step * a_pred;
            let a_corr = accelerations(p, &q, &v_pred, &m1)?;
            v = v_half + 0.5 * step * a_corr;
            flush(&mut q);
            flush(&mut v);
            // start of the next sub-step (and the end-of-step accelerations)
            a0 = accelerations(p, &q, &v, &m1)?;
            let power1 = 2.0 * dissipation(p, &q, &v, &m1);
            dissipated += 0.5 * step * (power0 + power1);
            power0 = power1;
            s0 = s1;
            m0 = m1;
        }
        let m_end = if n_steps == 0 {
            start.advanced(rate, h)
        } else {
            m0
        };
        if n_steps == 0 {
            a0 = accelerations(p, &q, &v, &m_end)?;
        }
        flush(&mut a0);
        self.q = q.into();
        self.qdot = v.into();
        self.qddot = a0.into();
        self.motion = m_end;
        self.energy_dissipated = dissipated;
        self.time += h;
        Ok(())
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let p = &self.params;
        let m = &self.motion;
        let q = Vector3::from(self.q);
        let qd = Vector3::from(self.qdot);
        let qdd = Vector3::from(self.qddot);
        let (d1, d2) = belt_stretch(p, &q, m);
        let (fl, fu) = belt_forces(p, &q, &qd, m);
        let acc = cg_accelerations(p, &q, &qd, &qdd, m);
        let norm = |(ax, ay): (f64, f64)| ax.hypot(ay);
        Outputs {
            x1: q[0],
            x1_dot: qd[0],
            x1_ddot: qdd[0],
            theta2: q[1],
            theta2_dot: qd[1],
            theta2_ddot: qdd[1],
            theta3: q[2],
            theta3_dot: qd[2],
            theta3_ddot: qdd[2],
            neck_angle: q[2] - q[1],
            neck_angle_ddot: qdd[2] - qdd[1],
            lower_body_displacement: d1,
            upper_belt_stretch: d2,
            head_displacement: longitudinal_upper_cg(p, &q, m.theta)
                - self.x_m3_start
                - (m.x - self.x_start),
            belt_force_lower: fl,
            belt_force_upper: fu,
            head_acceleration: norm(acc[2]),
            chest_acceleration: norm(acc[1]),
            energy_kinetic: kinetic_energy(p, &q, &qd, m),
            energy_potential: potential_energy(p, &q, m),
            energy_dissipated: self.energy_dissipated,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_match_velocities() {
        // the private velocity and acceleration formulas are the time derivatives
        // of the positions (central differences along a smooth trajectory)
        let p = OccupantParams::default();
        let traj = |t: f64| {
            let q = Vector3::new(0.3 + 2.0 * t, 0.2 + 3.0 * t * t, -0.1 + (4.0 * t).sin());
            let qd = Vector3::new(2.0, 6.0 * t, 4.0 * (4.0 * t).cos());
            let qdd = Vector3::new(0.0, 6.0, -16.0 * (4.0 * t).sin());
            let m = VehicleMotion {
                x: 10.0 * t,
                v: 10.0,
                z: 0.02 * (9.0 * t).sin(),
                z_dot: 0.18 * (9.0 * t).cos(),
                z_ddot: -1.62 * (9.0 * t).sin(),
                theta: 0.1 * (7.0 * t).cos(),
                theta_dot: -0.7 * (7.0 * t).sin(),
                theta_ddot: -4.9 * (7.0 * t).cos(),
            };
            (q, qd, qdd, m)
        };
        let t = 0.37;
        let eps = 1e-5;
        let (q, qd, qdd, m) = traj(t);
        let (qa, _, _, ma) = traj(t + eps);
        let (qb, _, _, mb) = traj(t - eps);
        let pa = body_positions(&p, &qa, &ma);
        let pb = body_positions(&p, &qb, &mb);
        let vel = velocities(&p, &q, &qd, &m);
        for i in 0..3 {
            let vx = (pa[i].0 - pb[i].0) / (2.0 * eps);
            let vy = (pa[i].1 - pb[i].1) / (2.0 * eps);
            assert!(
                (vx - vel[i].0).abs() < 1e-6,
                "body {i} vx {vx} {}",
                vel[i].0
            );
            assert!(
                (vy - vel[i].1).abs() < 1e-6,
                "body {i} vy {vy} {}",
                vel[i].1
            );
        }
        let (_, qda, _, ma) = traj(t + eps);
        let (_, qdb, _, mb) = traj(t - eps);
        let va = velocities(&p, &qa, &qda, &ma);
        let vb = velocities(&p, &qb, &qdb, &mb);
        let acc = cg_accelerations(&p, &q, &qd, &qdd, &m);
        for i in 0..3 {
            let ax = (va[i].0 - vb[i].0) / (2.0 * eps);
            let ay = (va[i].1 - vb[i].1) / (2.0 * eps);
            assert!(
                (ax - acc[i].0).abs() < 1e-5,
                "body {i} ax {ax} {}",
                acc[i].0
            );
            assert!(
                (ay - acc[i].1).abs() < 1e-5,
                "body {i} ay {ay} {}",
                acc[i].1
            );
        }
    }
}
