//! Independent check of the equations of motion: the generalised forces obtained
//! by numerically differentiating the test-side Lagrangian L = E - V and Rayleigh
//! function D (see `common`, in the absolute coordinates `(x1, θ2, θ3)`) must match
//! `mass_matrix · q̈ = rhs` of the library, with the vehicle heaving, pitching and
//! decelerating; and the printed (misprinted) right-hand sides must not. The library
//! states the lower body relative to the vehicle (`u = x1 - x`, `ẍ1 = a + ü`), so its
//! `rhs` plus the vehicle's inertia load `(A11, A21, A31) a` is the absolute right-hand side.

mod common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use occupant::physics::{
    dissipation, kinetic_energy, mass_matrix, potential_energy, rhs, OccupantParams, VehicleMotion,
};

/// Relative tolerance of the finite-difference reconstruction, applied to the
/// force scale `1 + max|F|` of each sample. The stencils are fourth order with
/// steps 1e-3 (angles, x1) and 1e-4 s (time), so truncation is ~1e-10 relative;
/// rounding in nested differences of energies of ~1e4 J gives ~1e-9 N.
const TOL_F: f64 = 1e-8;
/// Tolerance for the mass matrix (exact central differences of a quadratic form).
const TOL_A: f64 = 1e-9;

struct Sample {
    p: OccupantParams,
    q: Vector3<f64>,
    qd: Vector3<f64>,
    traj: Trajectory,
    t: f64,
}

impl Sample {
    fn motion(&self) -> VehicleMotion {
        self.traj.at(self.t)
    }

    /// The library's right-hand side, made absolute: `rhs(q - x, q̇ - v) + (A11, A21, A31) a`.
    fn lib_rhs_absolute(&self) -> Vector3<f64> {
        let m = self.motion();
        let (q, qd) = relative(&self.q, &self.qd, &m);
        rhs(&self.p, &q, &qd, &m) + mass_matrix(&self.p, &q).column(0) * m.a
    }
}

fn sample(rng: &mut Rng, perturb: bool) -> Sample {
    let mut p = OccupantParams {
        slack_lower: 0.02,
        slack_upper: 0.01,
        ..OccupantParams::default()
    };
    if perturb {
        let mut f = |x: f64| x * rng.uniform(0.7, 1.3);
        p.m1 = f(p.m1);
        p.m2 = f(p.m2);
        p.m3 = f(p.m3);
        p.k_r12 = f(p.k_r12);
        p.k_r23 = f(p.k_r23);
        p.l1 = f(p.l1);
        p.l2 = f(p.l2);
        p.l3 = f(p.l3);
        p.l4 = f(p.l4);
        p.l5 = f(p.l5);
        p.beta = f(p.beta);
        p.gamma = f(p.gamma);
        p.belt_stiffness_total = f(p.belt_stiffness_total);
        p.belt_upper_share = f(p.belt_upper_share);
        p.belt_damping_ratio = f(p.belt_damping_ratio);
    }
    let traj = Trajectory::random(rng);
    let t = rng.uniform(0.0, 0.3);
    let m = traj.at(t);
    let q = Vector3::new(
        m.x + rng.uniform(-0.2, 0.2),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    );
    let qd = Vector3::new(
        m.v + rng.uniform(-3.0, 3.0),
        rng.uniform(-8.0, 8.0),
        rng.uniform(-8.0, 8.0),
    );
    Sample { p, q, qd, traj, t }
}

/// Lagrange's equations `d/dt(∂E/∂q̇) - ∂E/∂q + ∂V/∂q + ∂D/∂q̇ = 0` written as
/// `A_num q̈ = F_num`, all derivatives by finite differences of the test-side E,
/// V and D. `d/dt(∂E/∂q̇)` by the chain rule:
/// `∂²E/∂q̇² q̈ + ∂²E/∂q̇∂q q̇ + ∂²E/∂q̇∂t`, the last one through the prescribed
/// vehicle motion.
fn lagrange_numeric(s: &Sample) -> (Matrix3<f64>, Vector3<f64>) {
    let p = &s.p;
    let e = |q: Vector3<f64>, qd: Vector3<f64>, t: f64| kinetic(p, &q, &qd, &s.traj.at(t));
    // E is exactly quadratic in q̇: a central difference with unit step is exact
    let mom = |q: Vector3<f64>, qd: Vector3<f64>, t: f64, i: usize| {
        (e(q, qd + unit(i), t) - e(q, qd - unit(i), t)) / 2.0
    };
    let mut a_num = Matrix3::zeros();
    let mut f_num = Vector3::zeros();
    for i in 0..3 {
        let mut dmom_dq_qd = 0.0;
        for j in 0..3 {
            a_num[(i, j)] =
                (mom(s.q, s.qd + unit(j), s.t, i) - mom(s.q, s.qd - unit(j), s.t, i)) / 2.0;
            dmom_dq_qd += d4(|h| mom(s.q + h * unit(j), s.qd, s.t, i), 1e-3) * s.qd[j];
        }
        let dmom_dt = d4(|h| mom(s.q, s.qd, s.t + h, i), 1e-4);
        let de_dq = d4(|h| e(s.q + h * unit(i), s.qd, s.t), 1e-3);
        let m = s.motion();
        let dv_dq = d4(|h| potential(p, &(s.q + h * unit(i)), &m), 1e-3);
        let dd_dqd = (rayleigh(p, &s.q, &(s.qd + unit(i)), &m)
            - rayleigh(p, &s.q, &(s.qd - unit(i)), &m))
            / 2.0;
        f_num[i] = -(dmom_dq_qd + dmom_dt - de_dq + dv_dq + dd_dqd);
    }
    (a_num, f_num)
}

/// Which of the printed misprints (MODEL-NOTES section 2, items 5-8) to apply.
#[derive(Clone, Copy, Default)]
struct Misprints {
    /// f11: (m3/2 + m3) instead of (m2/2 + m3) on the θ̇2² term
    m5: bool,
    /// f12: + instead of - on the θ̇3² sin(θ2-θ3) term
    m6: bool,
    /// f12: - instead of + on kR23 (θ3-θ2)
    m7: bool,
    /// f12, f13: g instead of g + z̈
    m8: bool,
}

/// Test-side right-hand side in the form printed in the paper (eqs 26e-26g, with
/// the two θ̇θ̇i terms of 26f/26g kept separate as printed), with each misprint
/// switchable. With no misprint switched on this is the corrected form.
fn f_variant(
    p: &OccupantParams,
    q: &Vector3<f64>,
    qd: &Vector3<f64>,
    m: &VehicleMotion,
    mis: Misprints,
) -> Vector3<f64> {
    let (x1, t2, t3) = (q[0], q[1], q[2]);
    let (x1d, t2d, t3d) = (qd[0], qd[1], qd[2]);
    let (x, xd, th, thd, thdd) = (m.x, m.v, m.theta, m.theta_dot, m.theta_ddot);
    let (m1, m2, m3) = (p.m1, p.m2, p.m3);
    let (l1, l2, l3, l4, l5) = (p.l1, p.l2, p.l3, p.l4, p.l5);
    let (b, gm) = (p.beta, p.gamma);
    let (k1, k2) = (p.belt_stiffness_lower(), p.belt_stiffness_upper());
    let (c1, c2) = (p.belt_damping_lower(), p.belt_damping_upper());
    let (ds1, ds2) = (p.slack_lower, p.slack_upper);
    let g = if mis.m8 {
        p.gravity
    } else {
        p.gravity + m.z_ddot
    };
    let belt2 = x1 - x + l4 * t2.sin() - l5 * (gm.sin() - (gm - th).sin()) - ds2;
    let belt2d = x1d - xd + l4 * t2d * t2.cos() - l5 * thd * (gm - th).cos();
    let coef5 = if mis.m5 { m3 / 2.0 + m3 } else { m2 / 2.0 + m3 };
    let f11 = -(m1 + m2 + m3) * l1 * (thdd * (b - th).cos() + thd * thd * (b - th).sin())
        + coef5 * l2 * t2d * t2d * t2.sin()
        + m3 / 2.0 * l3 * t3d * t3d * t3.sin()
        - k1 * (x1 - x - ds1)
        - k2 * belt2
        - c1 * (x1d - xd)
        - c2 * belt2d;
    let s6 = if mis.m6 { 1.0 } else { -1.0 };
    let s7 = if mis.m7 { -1.0 } else { 1.0 };
    let f12 = -(m2 / 2.0 + m3)
        * l1
        * l2
        * (thdd * (b - th + t2).cos() - thd * (t2d - thd) * (b - th + t2).sin())
        + s6 * m3 / 2.0 * l2 * l3 * t3d * t3d * (t2 - t3).sin()
        - (m2 / 2.0 + m3) * l1 * l2 * thd * t2d * (b - th + t2).sin()
        + (m2 / 2.0 + m3) * g * l2 * t2.sin()
        - k2 * l4 * t2.cos() * belt2
        - p.k_r12 * (t2 - th)
        + s7 * p.k_r23 * (t3 - t2)
        - c2 * l4 * t2.cos() * belt2d;
    let f13 = -m3 / 2.0
        * l1
        * l3
        * (thdd * (b - th + t3).cos() - thd * (t3d - thd) * (b - th + t3).sin())
        + m3 / 2.0 * l2 * l3 * t2d * t2d * (t2 - t3).sin()
        - m3 / 2.0 * l1 * l3 * thd * t3d * (b - th + t3).sin()
        + m3 / 2.0 * g * l3 * t3.sin()
        - p.k_r23 * (t3 - t2);
    Vector3::new(f11, f12, f13)
}

fn samples(n: usize) -> Vec<Sample> {
    let mut rng = Rng::new(0x5EED_0CC0_FA11_2024);
    (0..n).map(|k| sample(&mut rng, k % 2 == 1)).collect()
}

fn max_rel_err(f: impl Fn(&Sample) -> Vector3<f64>) -> f64 {
    samples(200)
        .iter()
        .map(|s| {
            let (_, f_num) = lagrange_numeric(s);
            let scale = 1.0 + f_num.amax();
            (f(s) - f_num).amax() / scale
        })
        .fold(0.0, f64::max)
}

#[test]
fn test_geometry_is_consistent() {
    // the test-side velocities are the time derivatives of the test-side positions
    // and stretches (central difference along the motion, step 1e-6 s; tolerance
    // 1e-6 m/s against ~1e-10 truncation and ~1e-10 rounding)
    for s in samples(50) {
        let eps = 1e-6;
        let qa = s.q + eps * s.qd;
        let qb = s.q - eps * s.qd;
        let ma = s.traj.at(s.t + eps);
        let mb = s.traj.at(s.t - eps);
        let pa = positions(&s.p, &qa, &ma);
        let pb = positions(&s.p, &qb, &mb);
        let v = velocities(&s.p, &s.q, &s.qd, &s.motion());
        for i in 0..3 {
            for k in 0..2 {
                let fd = (pa[i][k] - pb[i][k]) / (2.0 * eps);
                assert!(
                    (fd - v[i][k]).abs() < 1e-6,
                    "body {i} axis {k}: {fd} vs {}",
                    v[i][k]
                );
            }
        }
        let (a1, a2) = stretches(&s.p, &qa, &ma);
        let (b1, b2) = stretches(&s.p, &qb, &mb);
        let (r1, r2) = stretch_rates(&s.p, &s.q, &s.qd, &s.motion());
        assert!(((a1 - b1) / (2.0 * eps) - r1).abs() < 1e-6);
        assert!(((a2 - b2) / (2.0 * eps) - r2).abs() < 1e-6);
    }
}

#[test]
fn library_energies_match_test_side_energies() {
    for s in samples(50) {
        let m = s.motion();
        let (q, qd) = relative(&s.q, &s.qd, &m);
        let e_lib = kinetic_energy(&s.p, &q, &qd, &m);
        let e_test = kinetic(&s.p, &s.q, &s.qd, &m);
        assert!(
            (e_lib - e_test).abs() <= 1e-12 * e_test.abs().max(1.0),
            "E {e_lib} vs {e_test}"
        );
        // eq (21) measures the rod CG heights from a different datum: the two
        // potentials differ by a constant g (m2 l2/2 + m3 (l2 + l3/2))
        let offset = s.p.gravity * (s.p.m2 * s.p.l2 / 2.0 + s.p.m3 * (s.p.l2 + s.p.l3 / 2.0));
        let v_lib = potential_energy(&s.p, &q, &m);
        let v_test = potential(&s.p, &s.q, &m);
        assert!(
            (v_lib - v_test - offset).abs() <= 1e-11 * v_test.abs().max(1.0),
            "V {v_lib} vs {v_test}"
        );
        let d_lib = dissipation(&s.p, &q, &qd, &m);
        let d_test = rayleigh(&s.p, &s.q, &s.qd, &m);
        assert!(
            (d_lib - d_test).abs() <= 1e-12 * d_test.abs().max(1.0),
            "D {d_lib} vs {d_test}"
        );
    }
}

#[test]
fn equations_of_motion_match_numerical_lagrangian() {
    let mut worst_a: f64 = 0.0;
    let mut worst_f: f64 = 0.0;
    for s in samples(200) {
        let m = s.motion();
        let (a_num, f_num) = lagrange_numeric(&s);
        let (q, _) = relative(&s.q, &s.qd, &m);
        let a_lib = mass_matrix(&s.p, &q);
        let f_lib = s.lib_rhs_absolute();
        let ea = (a_lib - a_num).amax() / a_lib.amax();
        let ef = (f_lib - f_num).amax() / (1.0 + f_num.amax());
        worst_a = worst_a.max(ea);
        worst_f = worst_f.max(ef);
        assert!(ea < TOL_A, "mass matrix mismatch {ea:e}:\n{a_lib}\n{a_num}");
        assert!(
            ef < TOL_F,
            "rhs mismatch {ef:e}: lib {f_lib:?} numeric {f_num:?}"
        );
    }
    eprintln!("max relative error: mass matrix {worst_a:.2e}, rhs {worst_f:.2e}");
}

#[test]
fn samples_exercise_heave_and_pitch() {
    // the check above is only meaningful if the vehicle really heaves and pitches
    let s = samples(200);
    let frac = |f: &dyn Fn(&VehicleMotion) -> bool| {
        s.iter().filter(|x| f(&x.motion())).count() as f64 / s.len() as f64
    };
    assert!(frac(&|m| m.z_ddot.abs() > 1.0) > 0.8);
    assert!(frac(&|m| m.theta_ddot.abs() > 1.0) > 0.8);
    assert!(frac(&|m| m.theta_dot.abs() > 0.1) > 0.8);
    assert!(frac(&|m| m.theta.abs() > 0.01) > 0.8);
    assert!(frac(&|m| m.a.abs() > 10.0) > 0.8);
}

#[test]
fn corrected_form_in_test_code_equals_library_rhs() {
    for s in samples(50) {
        let m = s.motion();
        let f_lib = s.lib_rhs_absolute();
        let f_test = f_variant(&s.p, &s.q, &s.qd, &m, Misprints::default());
        assert!((f_lib - f_test).amax() <= 1e-10 * (1.0 + f_lib.amax()));
    }
    // and the corrected test form passes the Lagrangian check
    let e = max_rel_err(|s| f_variant(&s.p, &s.q, &s.qd, &s.motion(), Misprints::default()));
    assert!(e < TOL_F, "{e:e}");
}

#[test]
fn printed_right_hand_sides_disagree_with_lagrangian() {
    // each misprint alone, and all of them together (the form as printed), must be
    // off by far more than the tolerance that the library passes
    let cases = [
        (
            "5: (m3/2+m3) in f11",
            Misprints {
                m5: true,
                ..Default::default()
            },
        ),
        (
            "6: sign of θ̇3² term in f12",
            Misprints {
                m6: true,
                ..Default::default()
            },
        ),
        (
            "7: sign of kR23 in f12",
            Misprints {
                m7: true,
                ..Default::default()
            },
        ),
        (
            "8: g without z̈ in f12, f13",
            Misprints {
                m8: true,
                ..Default::default()
            },
        ),
        (
            "all, as printed",
            Misprints {
                m5: true,
                m6: true,
                m7: true,
                m8: true,
            },
        ),
    ];
    for (name, mis) in cases {
        let e = max_rel_err(|s| f_variant(&s.p, &s.q, &s.qd, &s.motion(), mis));
        eprintln!("misprint {name}: max relative error {e:.2e}");
        assert!(e > 1e3 * TOL_F, "misprint {name} not detected: {e:e}");
    }
}
