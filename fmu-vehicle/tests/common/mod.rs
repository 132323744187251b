//! Helpers shared by the integration tests.
#![allow(dead_code)]

use vehicle::physics::{Inputs, Outputs, Vehicle, VehicleParams};

/// Peaks and events of one crash run.
#[derive(Debug, Default, Clone, Copy)]
pub struct CrashSummary {
    pub max_crush: f64,
    pub t_max_crush: f64,
    pub max_decel: f64,
    pub t_max_decel: f64,
    pub max_pitch: f64,
    pub t_max_pitch: f64,
    pub max_abs_residual: f64,
    pub min_v: f64,
    pub final_v: f64,
    pub min_rear_load: f64,
    pub rear_lifted: bool,
    pub t_contact: f64,
    pub max_defl_upper: f64,
    pub max_defl_lower: f64,
    pub last: Outputs,
}

/// Runs free rolling (zero inputs) until `duration` seconds, sampling every `sample` seconds.
pub fn crash_run(params: VehicleParams, duration: f64, sample: f64) -> CrashSummary {
    let mut car = Vehicle::new(params).expect("valid parameters");
    let inputs = Inputs::default();
    let mut s = CrashSummary {
        t_contact: f64::NAN,
        min_v: f64::INFINITY,
        min_rear_load: f64::INFINITY,
        ..Default::default()
    };
    let n = (duration / sample).round() as usize;
    for _ in 0..n {
        car.advance(&inputs, sample);
        let o = car.outputs();
        let t = car.time();
        if o.in_contact && s.t_contact.is_nan() {
            s.t_contact = t;
        }
        if o.crush > s.max_crush {
            s.max_crush = o.crush;
            s.t_max_crush = t;
        }
        if -o.a > s.max_decel {
            s.max_decel = -o.a;
            s.t_max_decel = t;
        }
        if o.theta > s.max_pitch {
            s.max_pitch = o.theta;
            s.t_max_pitch = t;
        }
        s.max_abs_residual = s.max_abs_residual.max(o.energy_residual.abs());
        s.min_v = s.min_v.min(o.v);
        s.min_rear_load = s.min_rear_load.min(o.tyre_load_rear);
        s.rear_lifted |= o.wheel_lifted_rear;
        s.max_defl_upper = s.max_defl_upper.max(o.rail_deflection_upper);
        s.max_defl_lower = s.max_defl_lower.max(o.rail_deflection_lower);
        s.final_v = o.v;
        s.last = o;
    }
    s
}

/// Validation scenario: free rolling into the barrier at 16.1 m/s from 10 mm away.
pub fn validation_params() -> VehicleParams {
    VehicleParams {
        v0: 16.1,
        barrier_distance: 0.01,
        ..VehicleParams::default()
    }
}
