//! Part 5b: Instances on many threads: 8 threads, each running its own vehicle instances for 0.2 s
//! (plus an instance of every other FMU of the list), in both editions (FMI 2.0 and FMI 3.0
//! instances of the same libraries side by side), give results bit-identical to the same runs
//! done one after the other on one thread, and each FMI 3.0 run is bit-identical to the FMI 2.0
//! run with the same inputs.

use conformance::*;

const THREADS: usize = 8;

/// One run of `id` over `seconds` with the deterministic inputs, shifted by `seed` steps so that
/// the threads do not all compute the same thing; the outputs after every step.
fn run<F: Edition>(fmu: &'static F, id: &str, seed: usize, seconds: f64) -> Vec<Vec<u64>> {
    let mut inst = fmu.initialized(&format!("{id}-{seed}"));
    let h = inst.md().step_size;
    let n = (seconds / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        inst.drive_inputs(k + 17 * seed);
        inst.step_ok(h);
        out.push(inst.outputs_bits());
    }
    assert!(inst.sink().records().is_empty(), "{}", inst.sink().text());
    out
}

/// Run `id` in both editions: the FMI 2.0 run, and the FMI 3.0 run, which must be the same
/// bits.
fn both(id: &str, seed: usize, seconds: f64) -> Vec<Vec<Vec<u64>>> {
    let two = run(fmu(id), id, seed, seconds);
    let three = run(fmu3(id), id, seed, seconds);
    assert_eq!(
        two, three,
        "{id}: the FMI 3.0 run differs from the FMI 2.0 run"
    );
    vec![two, three]
}

/// The seconds FMU `id` runs in a job: the occupant, the slowest, 0.05 s; the others 0.2 s.
fn seconds(id: &str) -> f64 {
    if id == "occupant" {
        0.05
    } else {
        0.2
    }
}

/// Two vehicle runs, then one run of every other FMU of the list, each in both editions.
fn job(seed: usize) -> Vec<Vec<Vec<u64>>> {
    let mut runs = both("vehicle", seed, 0.2);
    runs.extend(both("vehicle", seed + 100, 0.2));
    for id in FMU_IDS.iter().filter(|id| **id != "vehicle") {
        runs.extend(both(id, seed, seconds(id)));
    }
    runs
}

#[test]
fn eight_threads_match_a_serial_run_bit_for_bit() {
    let t0 = std::time::Instant::now();
    let serial: Vec<_> = (0..THREADS).map(job).collect();
    let t_serial = t0.elapsed();
    let t0 = std::time::Instant::now();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS).map(|i| s.spawn(move || job(i))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread panicked"))
            .collect()
    });
    let t_parallel = t0.elapsed();
    for (i, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(a, b, "thread {i} differs from the serial run");
    }
    // Different seeds really computed different things (the comparison is not vacuous).
    assert_ne!(serial[0][0], serial[1][0]);
    assert!(serial[0].len() > FMU_IDS.len() + 1, "no FMI 3.0 run");
    let steps: usize = serial.iter().flatten().map(|r| r.len()).sum();
    eprintln!(
        "{THREADS} threads x (2 vehicle 0.2 s + one run of each other FMU, FMI 2.0 and 3.0) = {steps} steps: serial {:.2} s, parallel {:.2} s, bit-identical",
        t_serial.as_secs_f64(),
        t_parallel.as_secs_f64()
    );
}
