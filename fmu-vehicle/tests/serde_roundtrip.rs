//! Saving and restoring the plant state through JSON is bit-exact.

mod common;
use common::validation_params;
use vehicle::physics::{Inputs, Vehicle};

#[test]
fn json_round_trip_continues_bit_identically() {
    let inputs = Inputs {
        brake_torque_front: 3000.0,
        brake_torque_rear: 1500.0,
        suspension_force_front: 2000.0,
        suspension_force_rear: 2000.0,
    };
    let mut car = Vehicle::new(validation_params()).unwrap();
    // Into the crash: rails loaded, wheels locked or slipping, rear wheels about to lift.
    for _ in 0..55 {
        car.advance(&inputs, 1e-3);
    }
    let json = serde_json::to_string(&car).unwrap();
    let mut restored: Vehicle = serde_json::from_str(&json).unwrap();
    assert_eq!(serde_json::to_string(&restored).unwrap(), json);
    let mut saw_lift = false;
    for i in 0..200 {
        // Change the inputs on the way to exercise the re-evaluation path too.
        let mut u = inputs;
        if i % 3 == 0 {
            u.brake_torque_front = 0.0;
        }
        car.advance(&u, 1.3e-3);
        restored.advance(&u, 1.3e-3);
        assert_eq!(car.outputs(), restored.outputs(), "diverged at step {i}");
        assert_eq!(car.time().to_bits(), restored.time().to_bits());
        saw_lift |= car.outputs().wheel_lifted_rear;
    }
    assert_eq!(
        serde_json::to_string(&car).unwrap(),
        serde_json::to_string(&restored).unwrap()
    );
    assert!(saw_lift, "the continuation should cover a lift-off");
}
