//! Braking on the open road (barrier far away) with fixed brake torques.

use vehicle::physics::{Inputs, Vehicle, VehicleParams};

/// Friction law of the paper, eq (3b), written out independently of the crate.
fn mu(p: &VehicleParams, slip: f64) -> f64 {
    2.0 * p.mu_peak * p.slip_peak * slip / (p.slip_peak.powi(2) + slip * slip)
}

fn open_road(v0: f64) -> VehicleParams {
    VehicleParams {
        v0,
        barrier_distance: 1e4,
        ..VehicleParams::default()
    }
}

/// Steady braking below the friction peak: the deceleration must be what the friction of the
/// measured slips gives with the quasi-static load transfer
/// N_f = m g l_r / l + m A h / l, N_r = m g l_f / l - m A h / l, m A = μ_f N_f + μ_r N_r.
#[test]
fn deceleration_matches_friction_and_load_transfer() {
    let p = open_road(30.0);
    let inputs = Inputs {
        brake_torque_front: 1500.0,
        brake_torque_rear: 800.0,
        ..Inputs::default()
    };
    let mut car = Vehicle::new(p.clone()).unwrap();
    car.advance(&inputs, 2.5); // pitch and heave transients have decayed (e^-4)
    let o = car.outputs();
    let l = p.l_front + p.l_rear;
    let (mu_f, mu_r) = (mu(&p, o.slip_front), mu(&p, o.slip_rear));
    let g = p.gravity;
    let want =
        g * (mu_f * p.l_rear + mu_r * p.l_front) / l / (1.0 - (mu_f - mu_r) * p.cg_height / l);
    let want_nf = p.mass * g * p.l_rear / l + p.mass * want * p.cg_height / l;
    let want_nr = p.mass * g * p.l_front / l - p.mass * want * p.cg_height / l;
    println!(
        "v = {:.2} m/s, slip f/r = {:.4}/{:.4}, decel {:.4} m/s² (expected {want:.4}), \
         loads {:.1}/{:.1} N (expected {want_nf:.1}/{want_nr:.1}), pitch {:.3} deg",
        o.v,
        o.slip_front,
        o.slip_rear,
        -o.a,
        o.tyre_load_front,
        o.tyre_load_rear,
        o.theta.to_degrees()
    );
    assert!(o.v > 5.0 && o.slip_front > 0.01 && o.slip_front < p.slip_peak);
    // 1 %: neglected are z (≈ 0.2 mm next to h = 0.45 m), 1 - cos θ, the wheels' spin-down
    // inertia (it does not enter the relation) and the decayed transients.
    assert!(
        (-o.a - want).abs() < 0.01 * want,
        "decel {} vs {want}",
        -o.a
    );
    assert!((o.tyre_load_front - want_nf).abs() < 0.01 * want_nf);
    assert!((o.tyre_load_rear - want_nr).abs() < 0.01 * want_nr);
    assert!(
        o.energy_residual.abs() < 1e-4,
        "residual {}",
        o.energy_residual
    );
}

/// Torques far above what the road can give lock both axles: the spin reaches exactly 0 and
/// stays there, never negative; the car then slides at μ(λ = 1) g (equal μ on both axles, so
/// the load transfer drops out).
#[test]
fn large_torque_locks_the_wheels_and_holds_them() {
    let p = open_road(20.0);
    let inputs = Inputs {
        brake_torque_front: 6000.0,
        brake_torque_rear: 3000.0,
        ..Inputs::default()
    };
    let mut car = Vehicle::new(p.clone()).unwrap();
    let mut locked_at = [f64::NAN; 2];
    let mut slide_decel = f64::NAN;
    for _ in 0..8000 {
        car.advance(&inputs, 5e-4);
        let o = car.outputs();
        let t = car.time();
        for (k, w) in [o.omega_front, o.omega_rear].into_iter().enumerate() {
            assert!(w >= 0.0, "wheel {k} spins backwards: {w} at {t}");
            if w == 0.0 && locked_at[k].is_nan() {
                locked_at[k] = t;
            }
            if !locked_at[k].is_nan() {
                assert_eq!(w, 0.0, "wheel {k} unlocked at {t}");
            }
        }
        assert!(o.v >= 0.0, "car reversed: {}", o.v);
        if (t - 1.0).abs() < 1e-9 {
            slide_decel = -o.a;
        }
    }
    println!("locked at {locked_at:?} s, sliding deceleration {slide_decel:.4} m/s²");
    assert!(
        locked_at.iter().all(|&t| t < 0.1),
        "lock times {locked_at:?}"
    );
    let want = mu(&p, 1.0) * p.gravity;
    // 1 %: the pitch/heave transient of the lock has mostly decayed at t = 1 s.
    assert!(
        (slide_decel - want).abs() < 0.01 * want,
        "{slide_decel} vs {want}"
    );
}

/// After the car stops, its speed decays exponentially towards zero under the regularized
/// friction; it must reach exactly zero with every output and the speed's square staying a
/// normal number on the way (a subnormal operand or result costs a microcode assist per
/// operation on x86: the sub-steps of that stretch ran twice as slow when the flush was at
/// `f64::MIN_POSITIVE`, while v² already underflowed below |v| = 1.5e-154).
#[test]
fn a_stopped_car_reaches_rest_without_subnormal_numbers() {
    let inputs = Inputs {
        brake_torque_front: 1500.0,
        brake_torque_rear: 800.0,
        ..Inputs::default()
    };
    let mut car = Vehicle::new(open_road(10.0)).unwrap();
    let mut smallest_nonzero = f64::INFINITY;
    for k in 0..12_000 {
        car.advance(&inputs, 1e-3);
        let o = car.outputs();
        for (name, x) in [
            ("v", o.v),
            ("a", o.a),
            ("slip_front", o.slip_front),
            ("slip_rear", o.slip_rear),
            ("omega_front", o.omega_front),
            ("omega_rear", o.omega_rear),
        ] {
            assert!(
                !x.is_subnormal(),
                "t = {} s: {name} = {x:e} is subnormal",
                (k + 1) as f64 * 1e-3
            );
        }
        assert!(
            o.v == 0.0 || (o.v * o.v).is_normal(),
            "t = {} s: v = {:e}, v² = {:e} is not a normal number",
            (k + 1) as f64 * 1e-3,
            o.v,
            o.v * o.v
        );
        if o.v != 0.0 {
            smallest_nonzero = smallest_nonzero.min(o.v.abs());
        }
    }
    let o = car.outputs();
    assert_eq!(o.v, 0.0, "the car is at rest after 12 s");
    // The decay did pass through the range that used to go subnormal.
    assert!(
        smallest_nonzero < 1e-140,
        "smallest |v| {smallest_nonzero:e}"
    );
}
