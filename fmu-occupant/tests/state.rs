//! State handling: serde round trip, parameter and mass-matrix errors, input
//! interpolation inside a communication step.

mod common;

use common::*;
use nalgebra::Vector3;
use occupant::physics::{accelerations, Occupant, OccupantParams, Outputs, VehicleMotion};

fn crash_motion() -> Trajectory {
    Trajectory {
        x0: 2.0,
        v0: 15.0,
        decel: 200.0,
        z_amp: 0.02,
        z_w: 25.0,
        z_ph: 0.3,
        th_mean: 0.01,
        th_amp: 0.06,
        th_w: 15.0,
        th_ph: 1.0,
    }
}

fn output_bits(o: &Outputs) -> Vec<u64> {
    serde_json::to_value(o)
        .unwrap()
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_f64().unwrap().to_bits())
        .collect()
}

#[test]
fn serde_round_trip_continues_bit_identically() {
    let traj = crash_motion();
    let h = 1e-3;
    let params = OccupantParams {
        slack_lower: 0.01,
        slack_upper: 0.02,
        ..OccupantParams::default()
    };
    let mut a = Occupant::new(params, &traj.at(0.0)).unwrap();
    for k in 0..57 {
        let (m, r) = traj.secant(k as f64 * h, h);
        a.advance(&m, &r, h).unwrap();
    }
    let json = serde_json::to_string(&a).unwrap();
    let mut b: Occupant = serde_json::from_str(&json).unwrap();
    assert_eq!(a, b, "restored state differs");
    assert_eq!(serde_json::to_string(&b).unwrap(), json);
    for k in 57..150 {
        let (m, r) = traj.secant(k as f64 * h, h);
        a.advance(&m, &r, h).unwrap();
        b.advance(&m, &r, h).unwrap();
        assert_eq!(
            output_bits(&a.outputs()),
            output_bits(&b.outputs()),
            "step {k}"
        );
    }
    assert_eq!(a.time().to_bits(), b.time().to_bits());
    assert_eq!(a, b);
    // the run did something
    assert!(a.outputs().lower_body_displacement > 0.01);
}

#[test]
fn invalid_parameters_are_rejected_with_reason() {
    let m = VehicleMotion::default();
    let cases: Vec<(OccupantParams, &str)> = vec![
        (
            OccupantParams {
                m3: 0.0,
                ..Default::default()
            },
            "m3",
        ),
        (
            OccupantParams {
                m3: -1.0,
                ..Default::default()
            },
            "m3",
        ),
        (
            OccupantParams {
                m1: f64::NAN,
                ..Default::default()
            },
            "m1",
        ),
        (
            OccupantParams {
                l3: 0.0,
                ..Default::default()
            },
            "l3",
        ),
        (
            OccupantParams {
                l2: -0.1,
                ..Default::default()
            },
            "l2",
        ),
        (
            OccupantParams {
                belt_upper_share: 1.5,
                ..Default::default()
            },
            "belt_upper_share",
        ),
        (
            OccupantParams {
                internal_step: 0.0,
                ..Default::default()
            },
            "internal_step",
        ),
    ];
    for (p, field) in cases {
        let err = p.validate().unwrap_err();
        assert!(err.contains(field) && err.contains("range"), "{err}");
        let err = Occupant::new(p, &m).unwrap_err();
        assert!(err.contains(field), "{err}");
    }
    // an internal step inside its range but too long for a very stiff belt
    let p = OccupantParams {
        belt_stiffness_total: 1e8,
        internal_step: 5e-3,
        ..Default::default()
    };
    assert!(p.validate().is_ok());
    let err = Occupant::new(p, &m).unwrap_err();
    assert!(
        err.contains("internal_step") && err.contains("omega"),
        "{err}"
    );
}

#[test]
fn singular_mass_matrix_is_reported() {
    // bypassing validate: with l3 = 0 (or m3 = 0) the mass matrix is singular and
    // the run-time solve reports it instead of producing NaN
    let m = VehicleMotion::default();
    for p in [
        OccupantParams {
            l3: 0.0,
            ..Default::default()
        },
        OccupantParams {
            m3: 0.0,
            ..Default::default()
        },
        OccupantParams {
            m3: -2.0,
            ..Default::default()
        },
    ] {
        let err =
            accelerations(&p, &Vector3::new(0.0, 0.2, 0.1), &Vector3::zeros(), &m).unwrap_err();
        assert!(err.contains("not positive definite"), "{err}");
    }
    // the defaults are fine at large angles too
    let p = OccupantParams::default();
    assert!(accelerations(&p, &Vector3::new(0.0, 1.4, -1.4), &Vector3::zeros(), &m).is_ok());
}

fn state(o: &Occupant) -> [f64; 6] {
    let (q, qd) = (o.q(), o.qdot());
    [q[0], q[1], q[2], qd[0], qd[1], qd[2]]
}

fn max_rel_diff(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / (1.0 + y.abs()))
        .fold(0.0, f64::max)
}

#[test]
fn interpolated_inputs_equal_fine_held_steps() {
    // every vehicle input linear in time over a 20 ms step (slopes independent,
    // they need not be kinematically consistent for this check); the step is not
    // a multiple of the internal step, so the last sub-step is shortened
    let start = VehicleMotion {
        x: 1.0,
        v: 12.0,
        z: 0.01,
        z_dot: 0.2,
        z_ddot: 3.0,
        theta: 0.02,
        theta_dot: 0.5,
        theta_ddot: -4.0,
        a: -140.0,
    };
    let rate = VehicleMotion {
        x: 12.0,
        v: -150.0,
        z: 0.2,
        z_dot: 3.0,
        z_ddot: -200.0,
        theta: 0.5,
        theta_dot: -4.0,
        theta_ddot: 300.0,
        a: 500.0,
    };
    let h = 0.020_003_7;
    let p = OccupantParams {
        internal_step: 1e-6,
        ..OccupantParams::default()
    };
    let mut a = Occupant::new(p.clone(), &start).unwrap();
    a.advance(&start, &rate, h).unwrap();
    assert_eq!(a.time(), h);
    assert_eq!(*a.motion(), start.advanced(&rate, h));

    // reference: N held steps of h/N just below the internal step (one sub-step
    // each), each holding the inputs at its midpoint. Both runs then integrate on
    // nearly the same grid and differ only in how the inputs are sampled inside a
    // sub-step (end points vs midpoint), an effect of the same O(dt²) order and
    // size as the integrator's own error (~1e-8 here); tolerance 1e-7 relative.
    let n = 20_004;
    let mut b = Occupant::new(p.clone(), &start).unwrap();
    let zero = VehicleMotion::default();
    for k in 0..n {
        let s = (k as f64 + 0.5) * h / n as f64;
        b.advance(&start.advanced(&rate, s), &zero, h / n as f64)
            .unwrap();
    }
    let d = max_rel_diff(&state(&a), &state(&b));
    eprintln!("interpolated vs held fine steps: max relative difference {d:.2e}");
    assert!(d < 1e-7, "{d:e}");
    // ... while holding the start values over the whole step is clearly different
    let mut c = Occupant::new(p, &start).unwrap();
    c.advance(&start, &zero, h).unwrap();
    let d_held = max_rel_diff(&state(&c), &state(&b));
    eprintln!("held start values vs fine steps: {d_held:.2e}");
    assert!(d_held > 1e3 * d, "{d_held:e}");
}

#[test]
fn zero_rates_hold_the_inputs() {
    let start = VehicleMotion {
        x: 0.5,
        v: 10.0,
        z: -0.01,
        z_dot: 0.1,
        z_ddot: 20.0,
        theta: 0.05,
        theta_dot: 1.0,
        theta_ddot: 30.0,
        a: -100.0,
    };
    let zero = VehicleMotion::default();
    let p = OccupantParams::default();
    let h = 0.01;
    let mut a = Occupant::new(p.clone(), &start).unwrap();
    a.advance(&start, &zero, h).unwrap();
    assert_eq!(*a.motion(), start);
    let o = a.outputs();
    assert_eq!(o.x1, start.x + o.lower_body_displacement);
    // the same as ten shorter calls with the same held values (sub-step grids
    // coincide; tolerance 1e-12 for rounding of the grid points)
    let mut b = Occupant::new(p, &start).unwrap();
    for _ in 0..10 {
        b.advance(&start, &zero, h / 10.0).unwrap();
    }
    let d = max_rel_diff(&state(&a), &state(&b));
    assert!(d < 1e-12, "{d:e}");
    assert!((b.time() - h).abs() < 1e-15);
}

#[test]
fn communication_step_shorter_than_internal_step() {
    // a step of 0.3 internal steps is integrated as one shortened sub-step, and a
    // remainder below 1e-9 internal steps is not integrated at all
    let p = OccupantParams::default();
    let start = VehicleMotion {
        v: 10.0,
        theta_ddot: 50.0,
        ..Default::default()
    };
    let zero = VehicleMotion::default();
    let mut a = Occupant::new(p.clone(), &start).unwrap();
    a.advance(&start, &zero, 0.3 * p.internal_step).unwrap();
    assert!(a.qdot()[1] != 0.0);
    let mut b = Occupant::new(p.clone(), &start).unwrap();
    let before = state(&b);
    b.advance(&start, &zero, 1e-10 * p.internal_step).unwrap();
    assert_eq!(state(&b), before);
    assert_eq!(b.time(), 1e-10 * p.internal_step);
    assert!(a.advance(&start, &zero, 0.0).is_err());
    assert!(a.advance(&start, &zero, f64::NAN).is_err());
}
