//! Part 5a: Many instances: instantiate / setup / initialize / step / free cycles must not grow the
//! resident memory, in either edition (FMI 2.0, then FMI 3.0 through the same library). This is the only test in its binary, so no other test's allocations disturb
//! the measurement.
//!
//! Tolerance: after a warm-up of 500 cycles (allocator arenas, the FMU's lazily built GUID and
//! registry), the resident set may grow by less than 2 MiB over the measured cycles. A leak of a
//! single instance per cycle would be ~10k x the instance size (abs: > 1 KiB => > 10 MiB).

use conformance::*;

fn cycle<F: Edition>(fmu: &'static F, k: usize, steps: usize) {
    let mut inst = fmu.initialized("cycle");
    let h = inst.md().step_size;
    for j in 0..steps {
        inst.drive_inputs(k + j);
        inst.step_ok(h);
    }
    // An FMU state too, allocated and freed each cycle.
    let (st, mut s) = inst.get_state();
    assert_eq!(st, OK);
    assert_eq!(inst.free_state(&mut s), OK);
    assert_eq!(inst.terminate(), OK);
    drop(inst); // frees the instance
}

fn measure<F: Edition>(
    fmu: &'static F,
    id: &str,
    warmup: usize,
    cycles: usize,
    steps: usize,
) -> i64 {
    for k in 0..warmup {
        cycle(fmu, k, steps);
    }
    let before = rss_bytes();
    let t0 = std::time::Instant::now();
    for k in 0..cycles {
        cycle(fmu, k, steps);
    }
    let after = rss_bytes();
    let growth = after as i64 - before as i64;
    eprintln!(
        "{id} ({}): {cycles} cycles ({steps} steps each) in {:.2} s; RSS {:.2} MiB -> {:.2} MiB, growth {:+.1} KiB",
        F::DO_STEP.get(..4).unwrap_or("?"),
        t0.elapsed().as_secs_f64(),
        before as f64 / 1048576.0,
        after as f64 / 1048576.0,
        growth as f64 / 1024.0
    );
    growth
}

/// Warm-up cycles, measured cycles and steps per cycle for FMU `id`: abs, the cheapest, gets
/// 10,000 cycles of 5 steps; crash, whose initialization unpacks and loads three FMUs (about
/// 0.05 s), 20 warm-up and 300 measured cycles of 2 steps (an inner FMU left loaded each cycle,
/// its library mapped again from a new folder, would pass the tolerance many times over); every
/// other FMU 1,000 cycles of 2 steps.
fn plan(id: &str) -> (usize, usize, usize) {
    match id {
        "abs" => (500, 10_000, 5),
        "crash" => (20, 300, 2),
        _ => (100, 1_000, 2),
    }
}

#[test]
fn ten_thousand_instance_cycles_do_not_grow_resident_memory() {
    const TOLERANCE: i64 = 2 * 1024 * 1024;
    let mut growth: Vec<(&str, i64)> = FMU_IDS
        .iter()
        .map(|id| {
            let (warmup, cycles, steps) = plan(id);
            (*id, measure(fmu(id), id, warmup, cycles, steps))
        })
        .collect();
    for id in fmi3_ids() {
        let (warmup, cycles, steps) = plan(id);
        growth.push((id, measure(fmu3(id), id, warmup, cycles, steps)));
    }
    for (id, g) in growth {
        assert!(
            g < TOLERANCE,
            "{id}: resident memory grew by {g} bytes (tolerance {TOLERANCE})"
        );
    }
}
