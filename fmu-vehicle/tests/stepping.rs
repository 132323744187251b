//! Communication steps of any length: exact end times and step-size independence.

mod common;
use common::validation_params;
use vehicle::physics::{Inputs, Outputs, Vehicle};

fn crash_car() -> Vehicle {
    Vehicle::new(validation_params()).unwrap()
}

fn inputs() -> Inputs {
    Inputs {
        brake_torque_front: 2500.0,
        brake_torque_rear: 1200.0,
        suspension_force_front: 2000.0,
        suspension_force_rear: -2000.0,
    }
}

fn same_except_time(a: &Outputs, b: &Outputs) -> bool {
    // `==` on f64 fields is bit equality here (no NaN, no signed zeros to confuse it).
    a == b
}

/// A step of 3.7 internal steps ends exactly at 3.7e-5; 1000 of them end exactly where the
/// caller's own sum of the step sizes says, and the results agree with whole-step
/// integration to the scheme's accuracy.
#[test]
fn non_multiple_communication_step_ends_exactly() {
    let h = 3.7e-5;
    let mut a = crash_car();
    a.advance(&inputs(), h);
    assert_eq!(a.time(), h);
    let mut t = h;
    for _ in 1..1000 {
        a.advance(&inputs(), h);
        t += h;
        assert_eq!(a.time(), t);
    }
    let mut b = crash_car();
    b.advance(&inputs(), 1000.0 * h);
    let (oa, ob) = (a.outputs(), b.outputs());
    println!(
        "after 37 ms: crush {:.9} vs {:.9}, v {:.9} vs {:.9}, theta {:.3e} vs {:.3e}",
        oa.crush, ob.crush, oa.v, ob.v, oa.theta, ob.theta
    );
    // Different sub-step sequences; both second-order with errors ~ (ω dt)² ~ 1e-7 relative.
    assert!((oa.crush - ob.crush).abs() < 1e-6, "crush");
    assert!((oa.v - ob.v).abs() < 1e-5, "v");
    assert!((oa.theta - ob.theta).abs() < 1e-7, "theta");
    assert!((oa.omega_front - ob.omega_front).abs() < 1e-4, "omega");
}

/// Steps that are whole multiples of the internal step run the very same sub-steps, so the
/// state is bit-identical whatever the chunking (the time is the caller's float sum).
#[test]
fn whole_multiple_chunks_are_bit_identical() {
    let mut one = crash_car();
    let mut chunked = [crash_car(), crash_car(), crash_car()];
    let chunks: [f64; 3] = [1e-4, 1e-5, 2.5e-4];
    for _ in 0..40 {
        one.advance(&inputs(), 1e-3);
        for (car, &c) in chunked.iter_mut().zip(&chunks) {
            let n = (1e-3 / c).round() as usize;
            for _ in 0..n {
                car.advance(&inputs(), c);
            }
        }
        for car in &chunked {
            assert!(
                same_except_time(&one.outputs(), &car.outputs()),
                "t = {}",
                one.time()
            );
            assert!((one.time() - car.time()).abs() < 1e-14);
        }
    }
    assert!(
        one.outputs().crush > 0.3,
        "the run should be well into the crash"
    );
}
