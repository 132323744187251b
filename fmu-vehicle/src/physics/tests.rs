//! Tests that each correction of the printed equations (project notes, section 2, items 1-4)
//! matters: every test runs the corrected form and the printed form and shows that only the
//! corrected one passes. The printed forms are written here, as [`Equations`] that the plant
//! runs through `Vehicle::advance_with`; the plant itself has only the corrected ones. Each
//! printed form agrees with the corrected one in the initial state of these runs (θ = 0, no
//! rail contact, static tyre loads), so starting from the corrected initial evaluation is the
//! same as starting from a printed one.

use super::equations::{
    rail_arms, rail_deflections, suspension_arms, suspension_deflections, Corrected, Equations,
};
use super::{Inputs, Outputs, Vehicle, VehicleParams};

/// Eqs (4)-(5) as printed: F_z = static + F_S, i.e. the friction law sees twice the static
/// load minus the tyre load (the tyre load itself is unaffected).
struct PrintedTyreLoad;

impl Equations for PrintedTyreLoad {
    fn friction_load(static_load: f64, load: f64) -> f64 {
        (2.0 * static_load - load).max(0.0)
    }
}

/// No lift-off: the road may pull the wheels down (tyre loads may go negative).
struct NoLiftOff;

impl Equations for NoLiftOff {
    fn lifts_off(_load: f64) -> bool {
        false
    }
}

/// Eq (9b) as printed: both signs of the pitch terms of the lower rail deflection flipped.
struct PrintedLowerRail;

impl Equations for PrintedLowerRail {
    fn rail_deflections(p: &VehicleParams, x: f64, theta: f64) -> (f64, f64) {
        let (s, c) = theta.sin_cos();
        let (upper, _) = rail_deflections(p, x, theta);
        let lower = x - p.barrier_distance + p.l_front * (1.0 - c) + p.e_lower * s;
        (upper, lower)
    }
}

/// Eq (12) as printed: suspension arms l_f, l_r instead of l_f cos θ, l_r cos θ.
struct SmallAngleArms;

impl Equations for SmallAngleArms {
    fn suspension_arms(p: &VehicleParams, _theta: f64) -> (f64, f64) {
        (p.l_front, p.l_rear)
    }
}

/// Free-rolling validation crash (16.1 m/s, 10 mm gap) with the force laws `E`, sampled every
/// 0.1 ms for 0.25 s. Returns (max |energy residual|, min rear tyre load, rear wheels lifted
/// at some point).
fn crash<E: Equations>() -> (f64, f64, bool) {
    let params = VehicleParams {
        v0: 16.1,
        barrier_distance: 0.01,
        ..VehicleParams::default()
    };
    let mut car = Vehicle::new(params).unwrap();
    let (mut worst, mut min_rear, mut lifted) = (0.0_f64, f64::INFINITY, false);
    for _ in 0..2500 {
        car.advance_with::<E>(&Inputs::default(), 1e-4);
        let o = car.outputs();
        worst = worst.max(o.energy_residual.abs());
        min_rear = min_rear.min(o.tyre_load_rear);
        lifted |= o.wheel_lifted_rear;
    }
    (worst, min_rear, lifted)
}

/// Central finite difference of `f` at `x`.
fn derivative(f: impl Fn(f64) -> f64, x: f64) -> f64 {
    let h = 1e-6;
    (f(x + h) - f(x - h)) / (2.0 * h)
}

/// Item 1: with F_S pushing the body down, braking (nose-down pitch, front springs
/// compressed) must load the front axle by the quasi-static transfer m |a| h / l.
#[test]
fn misprint_1_braking_loads_the_front_axle() {
    let params = VehicleParams {
        v0: 30.0,
        barrier_distance: 1e4,
        ..VehicleParams::default()
    };
    let (static_front, _) = params.static_axle_loads();
    let l = params.l_front + params.l_rear;
    let inputs = Inputs {
        brake_torque_front: 1500.0,
        brake_torque_rear: 800.0,
        ..Inputs::default()
    };
    // 2 s of braking with the force laws `E`: the outputs and the front load the friction law
    // saw at the last evaluation.
    fn run<E: Equations>(params: &VehicleParams, inputs: &Inputs) -> (Outputs, f64) {
        let mut car = Vehicle::new(params.clone()).unwrap();
        car.advance_with::<E>(inputs, 2.0);
        let o = car.outputs();
        assert!(!o.wheel_lifted_front, "front wheels lifted while braking");
        let (static_front, _) = params.static_axle_loads();
        (o, E::friction_load(static_front, o.tyre_load_front))
    }
    let (o, friction_front) = run::<Corrected>(&params, &inputs);
    let transfer = params.mass * (-o.a) * params.cg_height / l;
    assert!(transfer > 1000.0, "hardly braking: transfer {transfer} N");
    // Quasi-static transfer to 2 % (z, cos θ and the decaying pitch transient are ignored).
    let got = friction_front - static_front;
    assert!(
        (got - transfer).abs() < 0.02 * transfer,
        "front load gain {got} N, quasi-static transfer {transfer} N"
    );
    let (_, printed_front) = run::<PrintedTyreLoad>(&params, &inputs);
    assert!(
        printed_front < static_front - 0.5 * transfer,
        "printed eq (4) should unload the front axle: {printed_front} vs static {static_front}"
    );
}

/// Item 2: the road can only push; in the crash the rear wheels leave the road. Without the
/// clamp the road would pull the rear axle down.
#[test]
fn misprint_2_tyre_loads_are_clamped_and_the_rear_wheels_lift() {
    let (_, min_rear, lifted) = crash::<Corrected>();
    assert!(lifted, "rear wheels never left the road");
    assert!(min_rear >= 0.0, "negative tyre load {min_rear}");
    let (_, min_rear_unclamped, _) = crash::<NoLiftOff>();
    // Well below zero: more than 10 % of the static rear axle load (5045 N) of pull.
    let (_, static_rear) = VehicleParams::default().static_axle_loads();
    assert!(
        min_rear_unclamped < -0.1 * static_rear,
        "unclamped load should go well below 0, got {min_rear_unclamped}"
    );
}

/// Item 3, virtual work: the generalized pitch force of a rail is -F ∂δ/∂θ, so the arm of
/// eq (14) must equal -∂δ_l/∂θ (and the arm of eq (13) +∂δ_u/∂θ). The printed eq (9b) has
/// the opposite sign.
#[test]
fn misprint_3_lower_rail_deflection_matches_its_moment_arm() {
    // The barrier at the rail tips (deflection 0 at x = 0), as in the validation run.
    let p = VehicleParams {
        barrier_distance: 0.0,
        ..VehicleParams::default()
    };
    for &theta in &[-0.2, -0.05, 0.0, 0.03, 0.1, 0.3] {
        let (d1, d2) = rail_arms(&p, theta);
        let du = derivative(|t| rail_deflections(&p, 0.3, t).0, theta);
        let dl = derivative(|t| rail_deflections(&p, 0.3, t).1, theta);
        let dl_printed = derivative(|t| PrintedLowerRail::rail_deflections(&p, 0.3, t).1, theta);
        // Finite-difference error ~ 1e-12 · R: 1e-8 m is ample.
        assert!((du - d1).abs() < 1e-8, "upper: {du} vs {d1}");
        assert!((-dl - d2).abs() < 1e-8, "lower: {} vs {d2}", -dl);
        // The printed form gives -∂δ_l/∂θ = -d2: wrong wherever the arm is not ~0.
        if d2.abs() > 0.05 {
            assert!(
                (-dl_printed - d2).abs() > 1.9 * d2.abs(),
                "printed form agrees?"
            );
        }
    }
}

/// Item 3, energy: with the printed eq (9b) the energy absorbed by the lower rail no longer
/// matches the work of its force and moment; the balance misses by percent.
#[test]
fn misprint_3_printed_lower_rail_breaks_the_energy_balance() {
    let (ok, _, _) = crash::<Corrected>();
    let (bad, _, _) = crash::<PrintedLowerRail>();
    println!("energy residual: corrected {ok:.2e}, printed eq (9b) {bad:.2e}");
    assert!(ok < 1e-3, "corrected residual {ok}");
    assert!(bad > 1e-2, "printed residual only {bad}");
}

/// Item 4, virtual work: the suspension attachment points move vertically by
/// z ∓ l sin θ, so the pitch arms of their forces are l cos θ, not l.
#[test]
fn misprint_4_suspension_arms_match_the_deflections() {
    let p = VehicleParams::default();
    for &theta in &[-0.3, -0.1, 0.0, 0.05, 0.2, 0.4] {
        let (arm_f, arm_r) = suspension_arms(&p, theta);
        let df = derivative(|t| suspension_deflections(&p, 0.01, t).0, theta);
        let dr = derivative(|t| suspension_deflections(&p, 0.01, t).1, theta);
        assert!((-df - arm_f).abs() < 1e-8, "front: {} vs {arm_f}", -df);
        assert!((dr - arm_r).abs() < 1e-8, "rear: {dr} vs {arm_r}");
        if theta.abs() >= 0.2 {
            let (pf, _) = SmallAngleArms::suspension_arms(&p, theta);
            assert!((-df - pf).abs() > 0.02, "printed arm agrees at {theta}");
        }
    }
}

/// Item 4, energy: a car at rest pitching freely (initial pitch rate 0.8 rad/s, about 5°
/// amplitude, wheels stay on the road) conserves energy with l cos θ arms; with the printed
/// arms the balance misses by ~0.1 %.
#[test]
fn misprint_4_printed_arms_break_the_energy_balance_of_a_pitch_oscillation() {
    fn run<E: Equations>() -> f64 {
        let params = VehicleParams {
            v0: 0.0,
            barrier_distance: 10.0,
            ..VehicleParams::default()
        };
        let mut car = Vehicle::new(params).unwrap();
        car.set_pitch_rate(0.8);
        let mut worst = 0.0_f64;
        for _ in 0..1000 {
            car.advance_with::<E>(&Inputs::default(), 1e-3);
            let o = car.outputs();
            assert!(!o.wheel_lifted_front && !o.wheel_lifted_rear);
            worst = worst.max(o.energy_residual.abs());
        }
        worst
    }
    let ok = run::<Corrected>();
    let bad = run::<SmallAngleArms>();
    println!("pitch oscillation residual: corrected {ok:.2e}, printed arms {bad:.2e}");
    assert!(ok < 1e-5, "corrected residual {ok}");
    assert!(bad > 3e-4, "printed residual only {bad}");
}
