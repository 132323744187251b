//! Helpers shared by the integration tests: a small deterministic PRNG, an
//! analytic vehicle trajectory, and an independent (test-side) statement of the
//! occupant geometry and energies written straight from the model description
//! (body CG positions and velocities, eqs 17-19 with the heave added; eqs 21, 23).
#![allow(dead_code)]

use nalgebra::Vector3;
use occupant::physics::{OccupantParams, VehicleMotion};

/// SplitMix64: tiny, deterministic, good enough for test sampling.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Smooth prescribed vehicle motion: constant deceleration plus sinusoidal heave
/// and pitch, with all derivatives consistent.
#[derive(Clone, Copy, Debug)]
pub struct Trajectory {
    pub x0: f64,
    pub v0: f64,
    pub decel: f64,
    pub z_amp: f64,
    pub z_w: f64,
    pub z_ph: f64,
    pub th_mean: f64,
    pub th_amp: f64,
    pub th_w: f64,
    pub th_ph: f64,
}

impl Trajectory {
    pub fn random(rng: &mut Rng) -> Self {
        Trajectory {
            x0: rng.uniform(-1.0, 1.0),
            v0: rng.uniform(2.0, 16.0),
            decel: rng.uniform(0.0, 300.0),
            z_amp: rng.uniform(0.005, 0.05),
            z_w: rng.uniform(10.0, 40.0),
            z_ph: rng.uniform(0.0, std::f64::consts::TAU),
            th_mean: rng.uniform(-0.05, 0.1),
            th_amp: rng.uniform(0.02, 0.15),
            th_w: rng.uniform(5.0, 30.0),
            th_ph: rng.uniform(0.0, std::f64::consts::TAU),
        }
    }

    pub fn at(&self, t: f64) -> VehicleMotion {
        let (sz, cz) = (self.z_w * t + self.z_ph).sin_cos();
        let (st, ct) = (self.th_w * t + self.th_ph).sin_cos();
        VehicleMotion {
            x: self.x0 + self.v0 * t - 0.5 * self.decel * t * t,
            v: self.v0 - self.decel * t,
            z: self.z_amp * sz,
            z_dot: self.z_amp * self.z_w * cz,
            z_ddot: -self.z_amp * self.z_w * self.z_w * sz,
            theta: self.th_mean + self.th_amp * st,
            theta_dot: self.th_amp * self.th_w * ct,
            theta_ddot: -self.th_amp * self.th_w * self.th_w * st,
            a: -self.decel,
        }
    }

    /// The motion at `t` and the rates that make `start + s · rate` hit the
    /// trajectory at both ends of the step `[t, t + h]` (linear interpolation).
    pub fn secant(&self, t: f64, h: f64) -> (VehicleMotion, VehicleMotion) {
        let (a, b) = (self.at(t), self.at(t + h));
        let rate = VehicleMotion {
            x: (b.x - a.x) / h,
            v: (b.v - a.v) / h,
            z: (b.z - a.z) / h,
            z_dot: (b.z_dot - a.z_dot) / h,
            z_ddot: (b.z_ddot - a.z_ddot) / h,
            theta: (b.theta - a.theta) / h,
            theta_dot: (b.theta_dot - a.theta_dot) / h,
            theta_ddot: (b.theta_ddot - a.theta_ddot) / h,
            a: (b.a - a.a) / h,
        };
        (a, rate)
    }
}

/// The library's coordinates relative to the vehicle, `(x1 - x, θ2, θ3)` and
/// `(ẋ1 - v, θ̇2, θ̇3)`, from the absolute ones the test-side functions take.
pub fn relative(
    q: &Vector3<f64>,
    qd: &Vector3<f64>,
    m: &VehicleMotion,
) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(q[0] - m.x, q[1], q[2]),
        Vector3::new(qd[0] - m.v, qd[1], qd[2]),
    )
}

/// Test-side body CG positions (X, Y) in the road frame. The lower body slides
/// horizontally (x1) and is carried round the vehicle CG at distance l1 and angle
/// beta from the vertical; the middle and upper bodies are rods hinged at the
/// lower-body CG and at the top of the middle body.
pub fn positions(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> [[f64; 2]; 3] {
    let x_m1 = q[0] + p.l1 * (p.beta.sin() - (p.beta - m.theta).sin());
    let y_m1 = m.z + p.l1 * ((p.beta - m.theta).cos() - p.beta.cos());
    let x_m2 = x_m1 + p.l2 / 2.0 * q[1].sin();
    let y_m2 = y_m1 - p.l2 / 2.0 * (1.0 - q[1].cos());
    let x_m3 = x_m1 + p.l2 * q[1].sin() + p.l3 / 2.0 * q[2].sin();
    let y_m3 = y_m1 - p.l2 * (1.0 - q[1].cos()) - p.l3 / 2.0 * (1.0 - q[2].cos());
    [[x_m1, y_m1], [x_m2, y_m2], [x_m3, y_m3]]
}

/// Test-side body CG velocities (time derivatives of [`positions`]).
pub fn velocities(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qd: &Vector3<f64>,
    m: &VehicleMotion,
) -> [[f64; 2]; 3] {
    let b = p.beta - m.theta;
    let vx1 = qd[0] + p.l1 * m.theta_dot * b.cos();
    let vy1 = m.z_dot + p.l1 * m.theta_dot * b.sin();
    let vx2 = vx1 + p.l2 / 2.0 * qd[1] * q[1].cos();
    let vy2 = vy1 - p.l2 / 2.0 * qd[1] * q[1].sin();
    let vx3 = vx1 + p.l2 * qd[1] * q[1].cos() + p.l3 / 2.0 * qd[2] * q[2].cos();
    let vy3 = vy1 - p.l2 * qd[1] * q[1].sin() - p.l3 / 2.0 * qd[2] * q[2].sin();
    [[vx1, vy1], [vx2, vy2], [vx3, vy3]]
}

/// Test-side kinetic energy: CG translation plus rod rotation (I = m l² / 12).
pub fn kinetic(p: &OccupantParams, q: &Vector3<f64>, qd: &Vector3<f64>, m: &VehicleMotion) -> f64 {
    let v = velocities(p, q, qd, m);
    let ms = [p.m1, p.m2, p.m3];
    let mut e = 0.0;
    for i in 0..3 {
        e += 0.5 * ms[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    }
    e + 0.5 * p.m2 * p.l2 * p.l2 / 12.0 * qd[1] * qd[1]
        + 0.5 * p.m3 * p.l3 * p.l3 / 12.0 * qd[2] * qd[2]
}

/// Test-side belt stretches (δ1, δ2).
pub fn stretches(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> (f64, f64) {
    let d1 = q[0] - m.x;
    let d2 = d1 + p.l4 * q[1].sin() - p.l5 * (p.gamma.sin() - (p.gamma - m.theta).sin());
    (d1, d2)
}

/// Test-side potential energy: gravity on the CG heights (CG height h and heave
/// included) plus belt and pivot springs.
pub fn potential(p: &OccupantParams, q: &Vector3<f64>, m: &VehicleMotion) -> f64 {
    let pos = positions(p, q, m);
    let ms = [p.m1, p.m2, p.m3];
    let (k1, k2) = (p.belt_stiffness_lower(), p.belt_stiffness_upper());
    let (d1, d2) = stretches(p, q, m);
    let mut v = 0.0;
    for i in 0..3 {
        v += ms[i] * p.gravity * (p.cg_height + pos[i][1]);
    }
    v + 0.5 * k1 * (d1 - p.slack_lower).powi(2)
        + 0.5 * k2 * (d2 - p.slack_upper).powi(2)
        + 0.5 * p.k_r12 * (q[1] - m.theta).powi(2)
        + 0.5 * p.k_r23 * (q[2] - q[1]).powi(2)
}

/// Test-side stretch rates (time derivatives of [`stretches`]).
pub fn stretch_rates(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qd: &Vector3<f64>,
    m: &VehicleMotion,
) -> (f64, f64) {
    let dd1 = qd[0] - m.v;
    let dd2 = dd1 + p.l4 * qd[1] * q[1].cos() - p.l5 * m.theta_dot * (p.gamma - m.theta).cos();
    (dd1, dd2)
}

/// Test-side Rayleigh function of the two belt dampers.
pub fn rayleigh(p: &OccupantParams, q: &Vector3<f64>, qd: &Vector3<f64>, m: &VehicleMotion) -> f64 {
    let (dd1, dd2) = stretch_rates(p, q, qd, m);
    0.5 * p.belt_damping_lower() * dd1 * dd1 + 0.5 * p.belt_damping_upper() * dd2 * dd2
}

/// Fourth-order central difference of a scalar function of one variable.
pub fn d4(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h)
}

pub fn unit(i: usize) -> Vector3<f64> {
    let mut e = Vector3::zeros();
    e[i] = 1.0;
    e
}

/// The vehicle at the origin, at rest, level, with every derivative zero.
pub const ZERO: VehicleMotion = VehicleMotion {
    x: 0.0,
    v: 0.0,
    z: 0.0,
    z_dot: 0.0,
    z_ddot: 0.0,
    theta: 0.0,
    theta_dot: 0.0,
    theta_ddot: 0.0,
    a: 0.0,
};

/// Vehicle standing still.
pub fn still() -> VehicleMotion {
    VehicleMotion::default()
}
