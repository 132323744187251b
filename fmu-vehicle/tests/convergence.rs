//! Convergence as the internal step is halved.

mod common;
use common::validation_params;
use vehicle::physics::{Inputs, Vehicle, VehicleParams};

const STEPS: [f64; 3] = [4e-5, 2e-5, 1e-5];

/// Observed order from three results at steps h, h/2, h/4.
fn order(a: f64, b: f64, c: f64) -> f64 {
    ((a - b) / (b - c)).abs().log2()
}

/// Peak crush and peak deceleration of the validation crash, sampled at every internal step.
fn peaks(dt: f64) -> (f64, f64) {
    let params = VehicleParams {
        internal_step: dt,
        ..validation_params()
    };
    let mut car = Vehicle::new(params).unwrap();
    let (mut crush, mut decel) = (0.0_f64, 0.0_f64);
    while car.time() < 0.12 {
        car.advance(&Inputs::default(), dt);
        let o = car.outputs();
        crush = crush.max(o.crush);
        decel = decel.max(-o.a);
    }
    (crush, decel)
}

/// The crash is not smooth (rail stage kinks, contact onset, wheel lift-off, and the front tyre
/// force that switches off at 0.5 m of travel — a force jump, hence a first-order error), so
/// the observed order there lies between 1 and 2 and depends on where the events fall on the
/// step grid. The test bounds the change per halving and prints the order.
#[test]
fn crash_peaks_converge_as_the_step_is_halved() {
    let r: Vec<(f64, f64)> = STEPS.iter().map(|&h| peaks(h)).collect();
    for (h, (c, d)) in STEPS.iter().zip(&r) {
        println!(
            "dt = {h:.0e}: peak crush {c:.9} m, peak deceleration {:.6} g",
            d / 9.81
        );
    }
    let (c, d): (Vec<f64>, Vec<f64>) = r.iter().copied().unzip();
    println!(
        "observed order (crash peaks): crush {:.2}, deceleration {:.2}",
        order(c[0], c[1], c[2]),
        order(d[0], d[1], d[2])
    );
    // Tolerances per halving: 1e-5 relative on the peak crush (6 µm), 1e-4 relative on the
    // peak deceleration; both changes must also shrink with the step.
    for i in 0..2 {
        assert!(
            (c[i] - c[i + 1]).abs() < 1e-5 * c[2],
            "crush change {}",
            c[i] - c[i + 1]
        );
        assert!(
            (d[i] - d[i + 1]).abs() < 1e-4 * d[2],
            "decel change {}",
            d[i] - d[i + 1]
        );
    }
    assert!((c[1] - c[2]).abs() < (c[0] - c[1]).abs());
    assert!((d[1] - d[2]).abs() < (d[0] - d[1]).abs());
}

/// On a smooth problem — braking on the open road with constant torques and an active force
/// (velocity-dependent tyre and damper forces, pitch and heave, no events) — the scheme is
/// second order: the observed order of x, v, θ and ω_f at t = 0.3 s is 2 ± 0.1.
#[test]
fn scheme_is_second_order_on_a_smooth_problem() {
    let inputs = Inputs {
        brake_torque_front: 1500.0,
        brake_torque_rear: 800.0,
        suspension_force_front: 2000.0,
        suspension_force_rear: 0.0,
    };
    let run = |dt: f64| {
        let params = VehicleParams {
            v0: 30.0,
            barrier_distance: 1e4,
            internal_step: dt,
            ..VehicleParams::default()
        };
        let mut car = Vehicle::new(params).unwrap();
        car.advance(&inputs, 0.3);
        let o = car.outputs();
        [o.x, o.v, o.theta, o.omega_front]
    };
    let r: Vec<[f64; 4]> = STEPS.iter().map(|&h| run(h)).collect();
    for (i, name) in ["x", "v", "theta", "omega_front"].iter().enumerate() {
        let p = order(r[0][i], r[1][i], r[2][i]);
        println!("observed order (smooth braking) {name}: {p:.3}");
        assert!((p - 2.0).abs() < 0.1, "{name}: order {p}");
    }
}
