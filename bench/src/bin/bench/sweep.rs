//! Section 5: a sweep of N direct-impact scenarios on 1 and 2 worker threads sharing one plan.

use crate::report::format_time;
use crate::Res;
use bench::stats::Summary;
use crashsim::cosim::Plan;
use crashsim::scenario::Scenario;
use crashsim::study;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

/// `n` direct impacts: cases 1-5 at speeds spread over 8-20 m/s (one speed, 55 km/h, for n <= 5).
fn sweep_scenarios(n: usize) -> Vec<Scenario> {
    let speeds = n.div_ceil(5).max(1);
    let mut v = Vec::new();
    for k in 0..speeds {
        for case in 1..=5 {
            if v.len() == n {
                break;
            }
            let speed = if speeds == 1 {
                55.0 / 3.6
            } else {
                8.0 + 12.0 * k as f64 / (speeds - 1) as f64
            };
            v.push(Scenario {
                id: format!("sweep{}", v.len()),
                title: format!("case {case} at {speed:.2} m/s"),
                case,
                impact_speed: speed,
                precrash_time: 0.0,
                after_impact: 0.4,
                communication_step: 1e-3,
                parameters: BTreeMap::new(),
            });
        }
    }
    v
}

/// This thread's time on a CPU and waiting for one (runqueue), ns (/proc/thread-self/schedstat).
fn thread_sched() -> (u64, u64) {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap_or_default();
    let mut f = s.split_whitespace().map(|x| x.parse::<u64>().unwrap_or(0));
    (f.next().unwrap_or(0), f.next().unwrap_or(0))
}

/// Wall seconds, CPU seconds and runqueue-wait seconds (summed over the workers) to run
/// `list` on `threads` worker threads.
fn run_sweep(plan: &Plan, list: &[Scenario], threads: usize) -> Res<(f64, f64, f64)> {
    let next = AtomicUsize::new(0);
    let (run_ns, wait_ns) = (AtomicU64::new(0), AtomicU64::new(0));
    let failed = std::sync::Mutex::new(None);
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                let (r0, w0) = thread_sched();
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(sc) = list.get(i) else { break };
                    if let Err(e) = study::run_scenario(plan, sc, None, None) {
                        *failed.lock().expect("lock") = Some(e);
                    }
                }
                let (r1, w1) = thread_sched();
                run_ns.fetch_add(r1 - r0, Ordering::Relaxed);
                wait_ns.fetch_add(w1 - w0, Ordering::Relaxed);
            });
        }
    });
    if let Some(e) = failed.into_inner().expect("lock") {
        return Err(e);
    }
    Ok((
        t0.elapsed().as_secs_f64(),
        run_ns.into_inner() as f64 * 1e-9,
        wait_ns.into_inner() as f64 * 1e-9,
    ))
}

pub fn section_sweep(md: &mut String, plan: &Plan, reps: usize) -> Res<f64> {
    md.push_str("## 5. Sweep of N scenarios across cores\n\n");
    md.push_str(
        "Scenarios: impact speed (8-20 m/s) × case 1-5, each a direct impact \
         (`precrash_time` 0, 0.4 s after impact, no search) run by `crashsim::study::run_scenario` \
         (CSV off) on worker threads sharing one `Plan` (each run instantiates its own FMUs). \
         Throughput = scenarios per wall second, median of the repetitions. From \
         /proc/thread-self/schedstat, summed over the workers: on-CPU/wall is how many cores the \
         workers actually got, runqueue-wait/wall how many were runnable but waiting for a CPU \
         taken by other processes (on-CPU + wait ≈ threads means no worker ever blocked).\n\n",
    );
    md.push_str("| N | threads | wall (median) | spread | scenarios/s | on-CPU s / wall s | runqueue-wait s / wall s | 2 threads / 1 thread |\n|---|---|---|---|---|---|---|---|\n");
    let mut speedup_100 = f64::NAN;
    for n in [1usize, 10, 100] {
        let list = sweep_scenarios(n);
        let mut thr1 = 0.0;
        for threads in [1usize, 2] {
            let mut walls = Vec::new();
            let (mut util, mut waits) = (Vec::new(), Vec::new());
            for _ in 0..reps {
                let (w, c, q) = run_sweep(plan, &list, threads)?;
                walls.push(w);
                util.push(c / w);
                waits.push(q / w);
            }
            let s = Summary::of(&walls);
            let thr = n as f64 / s.median;
            let sp = if threads == 1 {
                thr1 = thr;
                String::new()
            } else {
                let x = thr / thr1;
                if n == 100 {
                    speedup_100 = x;
                }
                format!("{x:.2}×")
            };
            let _ = writeln!(
                md,
                "| {n} | {threads} | {} | ±{:.1} % | {:.1} | {:.2} | {:.2} | {sp} |",
                format_time(s.median),
                s.iqr_pct() / 2.0,
                thr,
                Summary::of(&util).median,
                Summary::of(&waits).median
            );
        }
    }
    md.push('\n');
    Ok(speedup_100)
}
