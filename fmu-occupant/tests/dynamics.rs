//! Dynamic checks of the integrated model: energy conservation of the free,
//! undamped occupant, linearised eigenfrequencies, steady belt stretch under a
//! constant deceleration, and the convergence order of the integrator.

mod common;

use common::*;
use nalgebra::{Matrix3, Vector3};
use occupant::physics::{
    linearised_matrices, mass_matrix, potential_energy, rhs, Occupant, OccupantParams,
    VehicleMotion,
};

/// Relative energy drift of a free, undamped occupant (belts on as springs, no
/// damping, vehicle still) over `duration`, measured against the oscillation
/// energy `E0 + V0 - V_rest` (V_rest: upright, unstretched posture, the minimum of
/// V). Returns (drift relative to oscillation energy, drift relative to E0 + V0).
fn energy_drift(dt: f64, duration: f64) -> (f64, f64) {
    let p = OccupantParams {
        belt_damping_ratio: 0.0,
        internal_step: dt,
        ..OccupantParams::default()
    };
    let mut occ = Occupant::with_state(p.clone(), &ZERO, [0.03, 0.25, -0.15], [0.4, 1.5, -2.0])
        .expect("valid state");
    let h0 = {
        let o = occ.outputs();
        o.energy_kinetic + o.energy_potential
    };
    let v_rest = potential_energy(&p, &Vector3::zeros(), &ZERO);
    let comm = 1e-3;
    let n = (duration / comm).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..n {
        occ.advance(&ZERO, &ZERO, comm).unwrap();
        let o = occ.outputs();
        assert_eq!(o.energy_dissipated, 0.0);
        worst = worst.max((o.energy_kinetic + o.energy_potential - h0).abs());
    }
    (worst / (h0 - v_rest), worst / h0)
}

#[test]
fn free_undamped_occupant_conserves_energy() {
    // "free": no damping and a vehicle at rest, so no energy enters or leaves;
    // the belts stay on as springs so that every term of the model is exercised.
    // Internal step 1e-6 s: the fastest mode has ω ≈ 60 rad/s, (h ω)² ≈ 4e-9, and
    // the leapfrog energy error is a fraction of that (measured 4e-10).
    let (rel_osc, rel_total) = energy_drift(1e-6, 2.0);
    eprintln!("energy drift over 2 s at h = 1e-6 s: {rel_osc:.2e} of the oscillation energy, {rel_total:.2e} of E + V");
    assert!(rel_osc < 1e-9, "energy drift {rel_osc:e}");
}

#[test]
fn energy_error_scales_with_step_squared() {
    // leapfrog: halving the step divides the energy error by about 4
    let (e1, _) = energy_drift(4e-5, 0.5);
    let (e2, _) = energy_drift(2e-5, 0.5);
    let ratio = e1 / e2;
    eprintln!("energy error at 4e-5 s: {e1:.2e}, at 2e-5 s: {e2:.2e}, ratio {ratio:.2}");
    assert!((3.0..5.5).contains(&ratio), "ratio {ratio}");
}

/// Generalised eigenproblem K φ = ω² M φ via the Cholesky factor of M. Returns
/// (ω², φ) sorted by ω².
fn eigen(mass: &Matrix3<f64>, stiff: &Matrix3<f64>) -> Vec<(f64, Vector3<f64>)> {
    let l = mass.cholesky().expect("mass matrix positive definite").l();
    let l_inv = l.try_inverse().unwrap();
    let sym = l_inv * stiff * l_inv.transpose();
    let eig = (0.5 * (sym + sym.transpose())).symmetric_eigen();
    let mut out: Vec<(f64, Vector3<f64>)> = (0..3)
        .map(|k| {
            let y: Vector3<f64> = eig.eigenvectors.column(k).into();
            (eig.eigenvalues[k], l_inv.transpose() * y)
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Stiffness matrix as the numerical Hessian of the library's potential energy
/// at the upright posture (central differences, step 1e-4).
fn numerical_stiffness(p: &OccupantParams) -> Matrix3<f64> {
    let v = |q: Vector3<f64>| potential_energy(p, &q, &ZERO);
    let h = 1e-4;
    let mut k = Matrix3::zeros();
    for i in 0..3 {
        for j in 0..3 {
            let (ei, ej) = (h * unit(i), h * unit(j));
            k[(i, j)] = (v(ei + ej) - v(ei - ej) - v(ej - ei) + v(-ei - ej)) / (4.0 * h * h);
        }
    }
    k
}

#[test]
fn linearised_upright_posture_is_stable() {
    // with the default data (and also with the belts removed) the pivot springs
    // beat gravity: all ω² > 0, except the free sliding x1 without belts (ω² = 0)
    let p = OccupantParams::default();
    let (m, k) = (mass_matrix(&p, &Vector3::zeros()), numerical_stiffness(&p));
    let (_, k_lib) = linearised_matrices(&p);
    assert!((k - k_lib).amax() < 1e-5 * k_lib.amax(), "{k}\n{k_lib}");
    let modes = eigen(&m, &k);
    for (w2, _) in &modes {
        assert!(*w2 > 0.0, "unstable mode with belts, ω² = {w2}");
    }
    eprintln!(
        "linearised frequencies with belts: {:.3}, {:.3}, {:.3} Hz (ω_max {:.1} rad/s)",
        modes[0].0.sqrt() / std::f64::consts::TAU,
        modes[1].0.sqrt() / std::f64::consts::TAU,
        modes[2].0.sqrt() / std::f64::consts::TAU,
        modes[2].0.sqrt()
    );
    let free = OccupantParams {
        belt_stiffness_total: 0.0,
        ..p
    };
    let modes = eigen(
        &mass_matrix(&free, &Vector3::zeros()),
        &numerical_stiffness(&free),
    );
    assert!(
        modes[0].0.abs() < 1e-6 * modes[2].0,
        "x1 mode {}",
        modes[0].0
    );
    assert!(
        modes[1].0 > 0.0 && modes[2].0 > 0.0,
        "pendulum unstable: {modes:?}"
    );
    eprintln!(
        "linearised frequencies without belts: {:.3} and {:.3} Hz",
        modes[1].0.sqrt() / std::f64::consts::TAU,
        modes[2].0.sqrt() / std::f64::consts::TAU
    );
}

/// Period of a sampled signal from its upward zero crossings (linear
/// interpolation), averaged over all complete periods.
fn period_from_crossings(t: &[f64], y: &[f64]) -> (f64, usize) {
    let mut crossings = Vec::new();
    for k in 1..y.len() {
        if y[k - 1] < 0.0 && y[k] >= 0.0 {
            let f = y[k - 1] / (y[k - 1] - y[k]);
            crossings.push(t[k - 1] + f * (t[k] - t[k - 1]));
        }
    }
    let n = crossings.len() - 1;
    ((crossings[n] - crossings[0]) / n as f64, n)
}

#[test]
fn pendulum_frequencies_match_linearisation() {
    // vehicle at rest, no belts, no damping: the double inverted pendulum on the
    // freely sliding lower body, held up by the pivot springs. Start in one
    // linearised mode (amplitude 0.01 rad, at rest) and measure its period from
    // the zero crossings of the modal coordinate φᵀ M q; tolerance 0.2 % (the
    // amplitude-dependent shift is ~1e-5, the integrator's ~(hω)²/24 ≈ 1e-7).
    let p = OccupantParams {
        belt_stiffness_total: 0.0,
        belt_damping_ratio: 0.0,
        ..OccupantParams::default()
    };
    let m0 = mass_matrix(&p, &Vector3::zeros());
    let modes = eigen(&m0, &numerical_stiffness(&p));
    for (w2, phi) in &modes[1..] {
        let omega = w2.sqrt();
        let period_lin = std::f64::consts::TAU / omega;
        let shape = phi * (0.01 / phi[1].abs().max(phi[2].abs()));
        let mut occ = Occupant::with_state(p.clone(), &ZERO, shape.into(), [0.0; 3]).unwrap();
        let comm = period_lin / 200.0;
        let (mut ts, mut ys) = (Vec::new(), Vec::new());
        for _ in 0..(200 * 20) {
            occ.advance(&ZERO, &ZERO, comm).unwrap();
            let q = Vector3::from(occ.q());
            ts.push(occ.time());
            ys.push((phi.transpose() * m0 * q)[0]);
        }
        let (period, n) = period_from_crossings(&ts, &ys);
        let rel = period / period_lin - 1.0;
        eprintln!(
            "mode {:.4} Hz: linearised period {period_lin:.6} s, measured {period:.6} s over {n} periods, rel. diff {rel:.2e}",
            omega / std::f64::consts::TAU
        );
        assert!(n >= 15);
        assert!(rel.abs() < 2e-3, "period mismatch {rel:e}");
    }
}

/// Equilibrium of the occupant in a vehicle decelerating at `a` (no pitch or
/// heave): at rest relative to the vehicle (ü = 0, u̇ = 0, so q̈ = (-a, 0, 0) in the
/// absolute coordinates), solved by Newton's method with a numerical Jacobian on the
/// residual `A ü - F`, in the unknowns (δ1 = u, θ2, θ3).
fn decel_equilibrium(p: &OccupantParams, a: f64) -> Vector3<f64> {
    let m = VehicleMotion {
        v: 10.0,
        a: -a,
        ..ZERO
    };
    let res = |u: Vector3<f64>| {
        let qd = Vector3::zeros();
        mass_matrix(p, &u) * Vector3::zeros() - rhs(p, &u, &qd, &m)
    };
    let mut u = Vector3::zeros();
    for _ in 0..50 {
        let r = res(u);
        let mut jac = Matrix3::zeros();
        for j in 0..3 {
            let h = 1e-7;
            let col = (res(u + h * unit(j)) - res(u - h * unit(j))) / (2.0 * h);
            jac.set_column(j, &col);
        }
        let du = jac.lu().solve(&(-r)).unwrap();
        u += du;
        if du.amax() < 1e-14 {
            break;
        }
    }
    assert!(res(u).amax() < 1e-8, "Newton did not converge: {}", res(u));
    u
}

#[test]
fn constant_deceleration_stretches_belts() {
    // ramp the deceleration smoothly to a = 50 m/s² over 0.2 s, hold it, and
    // compare the state after 4 s with the static equilibrium in the decelerating
    // vehicle. Expectation: the stiffness-weighted stretch (k1 δ1 + k2 δ2)/k_total
    // equals m_total a / k_total exactly; δ1 and δ2 individually differ by the
    // upper belt's share of l4 sin θ2, from the Newton solution above.
    // Tolerance: 1e-4 relative (the transient excited by the ramp has decayed to
    // ~1e-6 after 4 s; the rest is integration error).
    let p = OccupantParams::default();
    let a = 50.0;
    let ramp = 0.2;
    let decel = |t: f64| {
        if t < ramp {
            0.5 * a * (1.0 - (std::f64::consts::PI * t / ramp).cos())
        } else {
            a
        }
    };
    // vehicle motion: deceleration piecewise constant per communication step
    let v0 = 15.0;
    let comm = 1e-4;
    let steps = (4.0 / comm) as usize;
    let mut motion = VehicleMotion { v: v0, ..ZERO };
    let mut occ = Occupant::new(p.clone(), &motion).unwrap();
    for k in 0..steps {
        let t = k as f64 * comm;
        let dv = -decel(t + 0.5 * comm) * comm;
        motion.a = dv / comm;
        // x is linear over the step, its slope the mean velocity, so that x is
        // exact (and continuous) at every step end
        let rate = VehicleMotion {
            x: motion.v + 0.5 * dv,
            v: dv / comm,
            ..ZERO
        };
        occ.advance(&motion, &rate, comm).unwrap();
        // advance the vehicle exactly for a piecewise-constant deceleration
        motion.x += (motion.v + 0.5 * dv) * comm;
        motion.v += dv;
    }
    let o = occ.outputs();
    let k_tot = p.belt_stiffness_total;
    let (k1, k2) = (p.belt_stiffness_lower(), p.belt_stiffness_upper());
    let weighted = (k1 * o.lower_body_displacement + k2 * o.upper_belt_stretch) / k_tot;
    let expected_weighted = p.total_mass() * a / k_tot;
    let eq = decel_equilibrium(&p, a);
    let eq_d2 = eq[0] + p.l4 * eq[1].sin();
    eprintln!(
        "belt stretch: weighted {weighted:.6} m vs m a / k = {expected_weighted:.6} m; \
         δ1 {:.6} vs {:.6}; δ2 {:.6} vs {:.6}; θ2 {:.5} vs {:.5}; θ3 {:.5} vs {:.5}",
        o.lower_body_displacement,
        eq[0],
        o.upper_belt_stretch,
        eq_d2,
        o.theta2,
        eq[1],
        o.theta3,
        eq[2]
    );
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    eprintln!(
        "relative differences: weighted {:.1e}, δ1 {:.1e}, δ2 {:.1e}, θ2 {:.1e}, θ3 {:.1e}",
        rel(weighted, expected_weighted),
        rel(o.lower_body_displacement, eq[0]),
        rel(o.upper_belt_stretch, eq_d2),
        rel(o.theta2, eq[1]),
        rel(o.theta3, eq[2])
    );
    let tol = 1e-4;
    assert!(rel(weighted, expected_weighted) < tol);
    assert!(rel(o.lower_body_displacement, eq[0]) < tol);
    assert!(rel(o.upper_belt_stretch, eq_d2) < tol);
    assert!(rel(o.theta2, eq[1]) < tol);
    assert!(rel(o.theta3, eq[2]) < tol);
    // the stretch is not just m a / k_total on each belt: the forward lean adds
    // l4 sin θ2 to the upper belt
    assert!(rel(o.lower_body_displacement, expected_weighted) > 0.1);
    // head travel relative to the vehicle: stretch plus forward lean (no pitch)
    let head = eq[0] + p.l2 * eq[1].sin() + 0.5 * p.l3 * eq[2].sin();
    assert!(
        rel(o.head_displacement, head) < tol,
        "head {}",
        o.head_displacement
    );
    // the belt force outputs carry the whole inertial load (springs only, at rest)
    let force = o.belt_force_lower + o.belt_force_upper;
    assert!(rel(force, p.total_mass() * a) < tol, "belt force {force}");
}

/// Runs a crash-like prescribed motion (deceleration pulse with heave and pitch)
/// with internal step `dt` and returns the final state.
fn crash_run(dt: f64) -> [f64; 6] {
    let p = OccupantParams {
        internal_step: dt,
        ..OccupantParams::default()
    };
    let traj = Trajectory {
        x0: 0.0,
        v0: 15.0,
        decel: 150.0,
        z_amp: 0.02,
        z_w: 30.0,
        z_ph: 0.0,
        th_mean: 0.0,
        th_amp: 0.05,
        th_w: 20.0,
        th_ph: 0.0,
    };
    let mut occ = Occupant::new(p, &traj.at(0.0)).unwrap();
    let comm = 1e-3;
    for k in 0..300 {
        let t = k as f64 * comm;
        let (m, rate) = traj.secant(t, comm);
        occ.advance(&m, &rate, comm).unwrap();
    }
    let (q, qd) = (occ.q(), occ.qdot());
    [q[0], q[1], q[2], qd[0], qd[1], qd[2]]
}

#[test]
fn integrator_is_second_order() {
    // damped, moving vehicle: the differences between runs at h, h/2, h/4, h/8
    // (h = 2e-4 s) must fall by ~4 per halving (the velocity-dependent damping and centripetal forces are treated
    // explicitly with a predicted end velocity, which keeps second order)
    let r = [
        crash_run(2e-4),
        crash_run(1e-4),
        crash_run(5e-5),
        crash_run(2.5e-5),
    ];
    let err = |a: &[f64; 6], b: &[f64; 6]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let e1 = err(&r[0], &r[1]);
    let e2 = err(&r[1], &r[2]);
    let e3 = err(&r[2], &r[3]);
    let order1 = (e1 / e2).log2();
    let order2 = (e2 / e3).log2();
    eprintln!("successive differences {e1:.2e} {e2:.2e} {e3:.2e}: observed order {order1:.2}, {order2:.2}");
    assert!(order1 > 1.8 && order2 > 1.8, "orders {order1} {order2}");
}
