//! Closed form: a rigid body on a single-stage (linear) rail moves as a half sine.

use vehicle::physics::{Inputs, RailCurve, Vehicle, VehicleParams};

/// No pitch coupling (rails at CG height, so their moment arms vanish at θ = 0 and θ stays 0),
/// no tyre forces (μ0 = 0), so surge is m ẍ = -(k_u + k_l) x after contact at x = 0:
/// x(t) = v/ω sin(ω t), ω = sqrt(k/m), peak v sqrt(m/k) at t = (π/2) sqrt(m/k).
#[test]
fn single_stage_rail_crushes_to_v_sqrt_m_over_k_in_a_quarter_period() {
    let (k_upper, k_lower) = (1.0e6, 1.5e6);
    let params = VehicleParams {
        v0: 10.0,
        barrier_distance: 0.0,
        e_upper: 0.0,
        e_lower: 0.0,
        mu_peak: 0.0,
        upper_rail: RailCurve::linear(k_upper),
        lower_rail: RailCurve::linear(k_lower),
        ..VehicleParams::default()
    };
    let m = params.mass;
    let k = k_upper + k_lower;
    let omega = (k / m).sqrt();
    let want_peak = params.v0 / omega;
    let want_time = std::f64::consts::FRAC_PI_2 / omega;
    let dt = params.internal_step;
    let mut car = Vehicle::new(params.clone()).unwrap();
    let (mut peak, mut t_peak, mut worst_shape) = (0.0_f64, 0.0, 0.0_f64);
    while car.time() < want_time + 0.005 {
        car.advance(&Inputs::default(), dt);
        let o = car.outputs();
        assert!(
            o.theta.abs() < 1e-12,
            "pitch must stay 0 (round-off only): {}",
            o.theta
        );
        if car.time() <= want_time {
            let exact = want_peak * (omega * car.time()).sin();
            worst_shape = worst_shape.max((o.crush - exact).abs());
        }
        if o.crush > peak {
            peak = o.crush;
            t_peak = car.time();
        }
    }
    println!(
        "peak {peak:.9} m (closed form {want_peak:.9}), at {t_peak:.6} s (closed form {want_time:.6}), \
         max deviation from the sine {worst_shape:.2e} m"
    );
    // Verlet amplitude/phase error ~ (ω dt)² ≈ 2e-7 relative; sampling the peak on the step
    // grid adds ≤ x ω² dt² / 8 ≈ 6e-9 m. Tolerance 1e-6 relative; time within 1.5 steps.
    assert!(
        (peak - want_peak).abs() < 1e-6 * want_peak,
        "peak {peak} vs {want_peak}"
    );
    assert!(
        (t_peak - want_time).abs() <= 1.5 * dt,
        "time {t_peak} vs {want_time}"
    );
    assert!(
        worst_shape < 1e-6 * want_peak,
        "shape deviation {worst_shape}"
    );
}
