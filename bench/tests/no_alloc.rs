//! "No heap allocation and no formatting in the fmi2DoStep path when logging is off": the FMI
//! layer's C functions are called in-process (`fmi2cs::ffi::*::<Model>`, the functions that
//! `export_fmu!` exports) with a counting global allocator (bench::alloc, per thread).
//!
//! Formatting goes through `format!` into a `String` (a heap allocation) in this code base, so
//! zero allocations also means no message was formatted.

use bench::alloc;
use bench::in_process::{real_vrs, vr, FfiInstance as Inst};
use fmi2cs::ffi;
use fmi2cs::types::*;
use fmi2cs::Causality;

#[test]
fn abs_do_step_does_not_allocate() {
    for case in 1..=5 {
        let mut t = 0.0;
        let i = Inst::<abs::Abs>::new(&[("case", case as f64)]);
        // Inputs that make the relays switch: wheels slower than the car.
        i.set_reals(
            &[
                vr::<abs::Abs>("v"),
                vr::<abs::Abs>("omega_front"),
                vr::<abs::Abs>("theta"),
            ],
            &[20.0, 40.0, 0.01],
        );
        assert_eq!(
            i.count_do_steps(&mut t, 5_000, 1e-3),
            0,
            "case {case}, h = 1e-3"
        );
        let i = Inst::<abs::Abs>::new(&[("case", case as f64)]);
        t = 0.0;
        assert_eq!(
            i.count_do_steps(&mut t, 5_000, 1e-5),
            0,
            "case {case}, h = 1e-5"
        );
    }
}

#[test]
fn vehicle_do_step_does_not_allocate() {
    type V = vehicle::VehicleFmu;
    // Braking hard into a barrier 0.5 m away: slip, contact, rail stages, unloading, rebound.
    let mut t = 0.0;
    let i = Inst::<V>::new(&[("v0", 15.0), ("barrier_distance", 0.5)]);
    i.set_reals(
        &[
            vr::<V>("brake_torque_front"),
            vr::<V>("brake_torque_rear"),
            vr::<V>("suspension_force_front"),
            vr::<V>("suspension_force_rear"),
        ],
        &[3000.0, 1500.0, 2000.0, -2000.0],
    );
    assert_eq!(i.count_do_steps(&mut t, 600, 1e-3), 0, "h = 1e-3");
    let i = Inst::<V>::new(&[("v0", 15.0), ("barrier_distance", 0.01)]);
    t = 0.0;
    assert_eq!(i.count_do_steps(&mut t, 5_000, 1e-5), 0, "h = 1e-5");
}

#[test]
fn occupant_do_step_does_not_allocate() {
    type O = occupant::OccupantFmu;
    let inputs = real_vrs::<O>(Causality::Input);
    // A car decelerating at 30 g and pitching: the belts load up.
    let mut t = 0.0;
    let i = Inst::<O>::new(&[("v", 15.0)]);
    let mut rate = vec![0.0; inputs.len()];
    rate[vr::<O>("v") as usize - inputs[0] as usize] = -300.0;
    rate[vr::<O>("theta_dot") as usize - inputs[0] as usize] = 5.0;
    i.set_input_derivatives(&inputs, &rate);
    assert_eq!(i.count_do_steps(&mut t, 300, 1e-3), 0, "h = 1e-3");
    assert_eq!(i.count_do_steps(&mut t, 3_000, 1e-5), 0, "h = 1e-5");
}

/// The rest of a master's communication step (set inputs, input derivatives, get outputs) does
/// not allocate either, for up to 64 values per call (the layer converts on the stack).
#[test]
fn set_get_and_derivatives_do_not_allocate() {
    type O = occupant::OccupantFmu;
    type V = vehicle::VehicleFmu;
    let o = Inst::<O>::new(&[("v", 15.0)]);
    let v = Inst::<V>::new(&[("v0", 15.0)]);
    let (oi, oo) = (
        real_vrs::<O>(Causality::Input),
        real_vrs::<O>(Causality::Output),
    );
    let (vi, vo) = (
        real_vrs::<V>(Causality::Input),
        real_vrs::<V>(Causality::Output),
    );
    let (vals, ders) = (vec![1.0; oi.len()], vec![0.5; oi.len()]);
    let mut out = vec![0.0; 64];
    let mut t = 0.0;
    let (n, ()) = alloc::counting(|| {
        for _ in 0..1_000 {
            v.set_reals(&vi, &[100.0, 50.0, 0.0, 0.0]);
            v.do_step(t, 1e-3);
            v.get_reals(&vo, &mut out[..vo.len()]);
            o.set_reals(&oi, &vals);
            o.set_input_derivatives(&oi, &ders);
            o.do_step(t, 1e-3);
            o.get_reals(&oo, &mut out[..oo.len()]);
            t += 1e-3;
        }
    });
    assert_eq!(n, 0);
}

/// The counter does count (so the zeros above are not vacuous), also inside the layer: a
/// refused call formats its message.
#[test]
fn the_counter_sees_allocations() {
    let (n, v) = alloc::counting(|| std::hint::black_box(vec![1u8; 10]));
    assert!(n >= 1 && v.len() == 10);
    let i = Inst::<abs::Abs>::new(&[]);
    let (n, s) = alloc::counting(|| ffi::do_step::<abs::Abs>(i.component(), 5.0, 1e-3, fmi2True));
    assert_eq!(s, fmi2Status::fmi2Error);
    assert!(n >= 1, "a refused doStep formats its message");
}
