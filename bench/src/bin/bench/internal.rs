//! Section 1: one internal step of each model in-process, with no FMI layer (the floor).

use crate::models::{io_with, new_occupant, new_vehicle, occupant_motion, ABS_INPUTS};
use crate::report::{row_time, TIME_HEAD};
use bench::stats::{measure, Config};
use fmi2cs::Model;
use std::hint::black_box;

pub fn section_internal(md: &mut String, cfg: &Config) {
    md.push_str("## 1. One internal step in-process (the floor)\n\n");
    md.push_str(TIME_HEAD);
    let inputs = vehicle::physics::Inputs::default();
    let mut v = new_vehicle();
    let s = measure(cfg, || v.advance(black_box(&inputs), black_box(1e-5)));
    row_time(
        md,
        "vehicle: `Vehicle::advance(inputs, 1e-5)` (one sub-step)",
        &s,
    );
    // Decayed state: 10 s of coasting lets the heave and pitch transients die out.
    let mut v = new_vehicle();
    v.advance(&inputs, 10.0);
    let s = measure(cfg, || v.advance(black_box(&inputs), black_box(1e-5)));
    row_time(
        md,
        "vehicle: one sub-step, decayed state (after 10 s coasting)",
        &s,
    );

    let (start, rate) = occupant_motion();
    let mut o = new_occupant();
    let s = measure(cfg, || {
        o.advance(black_box(&start), black_box(&rate), 1e-5)
            .expect("step")
    });
    row_time(
        md,
        "occupant: `Occupant::advance(.., 1e-5)` (one sub-step)",
        &s,
    );
    let mut o = new_occupant();
    let hold = occupant::physics::VehicleMotion::default();
    o.advance(&hold, &hold, 10.0).expect("decay");
    let s = measure(cfg, || {
        o.advance(black_box(&hold), black_box(&hold), 1e-5)
            .expect("step")
    });
    row_time(
        md,
        "occupant: one sub-step, decayed state (10 s at rest)",
        &s,
    );

    let io = io_with::<abs::Abs>(ABS_INPUTS);
    let mut c = abs::Abs::initialize(&io, 0.0)
        .expect("abs")
        .controller()
        .clone();
    let m = abs::controller::Measurements {
        v: 15.0,
        omega_front: 48.0,
        omega_rear: 49.0,
        theta: 0.001,
        theta_dot: 0.0,
    };
    let s = measure(cfg, || c.sample(black_box(&m)));
    row_time(md, "controller: `Controller::sample` (one ECU sample)", &s);
    md.push_str(
        "\nThe decayed-state rows check for subnormal slow-down: the occupant flushes values below \
         `f64::MIN_POSITIVE` to zero after each sub-step, the vehicle its velocities and positions \
         below 1e-150 (their squares stay normal), so a decayed state costs the same.\n\n",
    );
}
