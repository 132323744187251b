//! What the tests compare with: the deterministic input signal, the undisturbed witness run,
//! the resident set size, and the check of a refused call.

use crate::*;

/// The deterministic input signal of the tests: Real input number `i` at step `k`, a slow sine
/// around the start value, clamped to the declared range.
pub fn signal(_md: &ModelDescription, v: &Var, i: usize, k: usize) -> f64 {
    let base = v.start.unwrap_or(0.0);
    let x = base + 1.0 + (0.013 * k as f64 * (i + 1) as f64 + i as f64).sin();
    x.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
}

/// An undisturbed instance that steps with the deterministic inputs and records every output
/// after each step (bit patterns); the reference to compare disturbed runs with. `F` is the
/// edition: [`Fmu`] (FMI 2.0) or [`Fmu3`] (FMI 3.0).
pub struct Witness<F: Edition = Fmu> {
    pub inst: F::Inst,
    pub k: usize,
    pub trace: Vec<Vec<u64>>,
}

impl<F: Edition> Witness<F> {
    pub fn new(fmu: &'static F, name: &str) -> Witness<F> {
        Witness {
            inst: fmu.initialized(name),
            k: 0,
            trace: Vec::new(),
        }
    }
    pub fn step(&mut self) {
        self.inst.drive_inputs(self.k);
        let h = self.inst.md().step_size;
        self.inst.step_ok(h);
        self.trace.push(self.inst.outputs_bits());
        self.k += 1;
    }
    pub fn steps(&mut self, n: usize) {
        for _ in 0..n {
            self.step();
        }
    }
    /// A fresh witness's trace of `n` steps.
    pub fn reference(fmu: &'static F, n: usize) -> Vec<Vec<u64>> {
        let mut w = Witness::new(fmu, "reference");
        w.steps(n);
        w.trace
    }
    /// Asserts that nothing was logged and that the trace equals `reference` (bit for bit).
    pub fn assert_matches(&self, reference: &[Vec<u64>]) {
        let sink = self.inst.sink();
        assert!(
            sink.records().is_empty(),
            "the witness logged: {}",
            sink.text()
        );
        assert!(reference.len() >= self.trace.len());
        for (k, (a, b)) in self.trace.iter().zip(reference).enumerate() {
            assert_eq!(
                a,
                b,
                "{}: witness differs from the undisturbed run at step {k}",
                self.inst.id()
            );
        }
    }
}

/// Resident set size of this process in bytes (`/proc/self/statm`, field 2).
pub fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { sysconf_pagesize() };
    pages * page
}

unsafe fn sysconf_pagesize() -> u64 {
    extern "C" {
        fn sysconf(name: i32) -> i64;
    }
    const SC_PAGESIZE: i32 = 30; // glibc x86_64
    sysconf(SC_PAGESIZE) as u64
}

/// Asserts a refused call (of either edition): status `expected` and a logged record, naming the
/// instance, containing every fragment.
#[track_caller]
pub fn expect_refused<I: Importer>(inst: &I, st: i32, expected: i32, fragments: &[&str]) -> Record {
    let log = inst.sink();
    assert_eq!(
        st,
        expected,
        "{}: expected {} got {}; log:\n{}",
        inst.id(),
        status_name(expected),
        status_name(st),
        log.text()
    );
    let rec = log.find(fragments).unwrap_or_else(|| {
        panic!(
            "{}: no log record containing {fragments:?}; log:\n{}",
            inst.id(),
            log.text()
        )
    });
    assert_eq!(rec.status, expected, "{rec}");
    assert_eq!(rec.instance, inst.name(), "{rec}");
    rec
}
