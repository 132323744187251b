//! Cost of the occupant's internal step in-process, ns: `Occupant::advance` over one
//! `internal_step` and over a 1 ms communication step (1e-3 / internal_step sub-steps), under the
//! crash-like load of the bench (the car decelerating at 30 g and pitching). The time is the
//! thread's time on the CPU (`/proc/thread-self/schedstat`, wall time where it is missing), the
//! best of 15 repetitions, so that other load on the machine counts least.
//!
//! `cargo run --release -p fmu-occupant --example step-cost`

use occupant::physics::{Occupant, OccupantParams, VehicleMotion};
use std::hint::black_box;
use std::time::Instant;

/// Nanoseconds this thread has run on a CPU (Linux), or since `t0` elsewhere.
fn cpu_ns(t0: Instant) -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .unwrap_or_else(|| t0.elapsed().as_nanos() as f64)
}

fn main() {
    let (start, rate) = VehicleMotion::crash_like();
    let p = OccupantParams::default();
    for (what, h, n) in [
        ("one sub-step", p.internal_step, 200_000),
        ("one 1 ms communication step", 1e-3, 20_000),
    ] {
        let mut best = f64::INFINITY;
        for _ in 0..15 {
            let mut o = Occupant::new(p.clone(), &start).expect("occupant");
            let t0 = Instant::now();
            let c0 = cpu_ns(t0);
            for _ in 0..n {
                o.advance(black_box(&start), black_box(&rate), black_box(h))
                    .expect("step");
            }
            best = best.min((cpu_ns(t0) - c0) * 1e-9 / n as f64);
        }
        let per_sub = best / (h / p.internal_step).round();
        println!(
            "{what}: {:.1} ns ({:.1} ns per sub-step)",
            best * 1e9,
            per_sub * 1e9
        );
    }
}
