//! Section 6: heap allocations in the `fmi2DoStep` path with logging off, counted in-process.

use bench::in_process::FfiInstance;
use fmi2cs::Model;
use std::fmt::Write as _;

/// One row: the allocations of `steps` doSteps of `h` from t = 0, after `params` are set.
fn row<M: Model>(
    what: &'static str,
    params: &[(&str, f64)],
    steps: u32,
    h: f64,
) -> (&'static str, u64, u32, f64) {
    let inst = FfiInstance::<M>::new(params);
    let count = inst.count_do_steps(&mut 0.0, steps, h);
    (what, count, steps, h)
}

pub fn section_alloc(md: &mut String) -> u64 {
    md.push_str("## 6. Heap allocations in the `fmi2DoStep` path (logging off)\n\n");
    md.push_str(
        "The layer's C functions called in-process (`fmi2cs::ffi::do_step::<M>` after \
         `ffi::instantiate::<M>` with the GUID of `fmi2cs::guid::<M>()`, NULL callbacks, \
         loggingOn = false) under the crate's counting global allocator. \
         `bench/tests/no_alloc.rs` asserts zero (also for setReal / getReal / \
         setRealInputDerivatives, and that the counter does see a refused call's message).\n\n\
         | FMU | doSteps | h | heap allocations |\n|---|---|---|---|\n",
    );
    let runs = [
        row::<abs::Abs>("abs", &[("v", 15.0), ("omega_front", 40.0)], 10_000, 1e-3),
        row::<vehicle::VehicleFmu>(
            "vehicle",
            &[
                ("v0", 15.0),
                ("barrier_distance", 0.5),
                ("brake_torque_front", 3000.0),
            ],
            1_000,
            1e-3,
        ),
        row::<occupant::OccupantFmu>("occupant", &[("v", 15.0)], 1_000, 1e-3),
        row::<abs::Abs>("abs", &[("v", 15.0)], 10_000, 1e-5),
        row::<vehicle::VehicleFmu>("vehicle", &[("v0", 15.0)], 10_000, 1e-5),
        row::<occupant::OccupantFmu>("occupant", &[("v", 15.0)], 10_000, 1e-5),
    ];
    let mut total = 0;
    for (what, count, steps, h) in runs {
        total += count;
        let _ = writeln!(md, "| {what} | {steps} | {h:e} | {count} |");
    }
    md.push('\n');
    total
}
