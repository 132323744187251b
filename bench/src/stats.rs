//! A small, criterion-like measurement core: warm-up, batches calibrated to a target duration,
//! many samples, median and spread; paired (interleaved) A/B samples for ratios, so that both
//! sides of a ratio see the same background load.

use std::time::{Duration, Instant};

/// Summary of a set of samples (seconds per iteration, or any positive quantity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    pub median: f64,
    pub min: f64,
    pub max: f64,
    /// First and third quartile.
    pub q1: f64,
    pub q3: f64,
    pub n: usize,
}

impl Summary {
    /// Summary of `xs` (must be non-empty).
    pub fn of(xs: &[f64]) -> Summary {
        assert!(!xs.is_empty(), "no samples");
        let mut v = xs.to_vec();
        v.sort_by(|a, b| a.total_cmp(b));
        let q = |p: f64| {
            // Linear interpolation between closest ranks.
            let x = p * (v.len() - 1) as f64;
            let (lo, hi) = (x.floor() as usize, x.ceil() as usize);
            v[lo] + (v[hi] - v[lo]) * (x - lo as f64)
        };
        Summary {
            median: q(0.5),
            min: v[0],
            max: v[v.len() - 1],
            q1: q(0.25),
            q3: q(0.75),
            n: v.len(),
        }
    }

    /// Interquartile range relative to the median, in percent (the "spread").
    pub fn iqr_pct(&self) -> f64 {
        if self.median == 0.0 {
            0.0
        } else {
            100.0 * (self.q3 - self.q1) / self.median
        }
    }

    /// Scales every figure (for example seconds → nanoseconds).
    pub fn scaled(&self, k: f64) -> Summary {
        Summary {
            median: self.median * k,
            min: self.min * k,
            max: self.max * k,
            q1: self.q1 * k,
            q3: self.q3 * k,
            n: self.n,
        }
    }
}

/// How long to measure.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    pub warmup: Duration,
    /// Target duration of one sample (a batch of iterations).
    pub sample_time: Duration,
    pub samples: usize,
}

impl Config {
    pub const QUICK: Config = Config {
        warmup: Duration::from_millis(150),
        sample_time: Duration::from_millis(8),
        samples: 31,
    };
}

/// Runs `f` for about `d` and returns the number of iterations done and the time taken.
fn run_for(f: &mut impl FnMut(), d: Duration) -> (u64, Duration) {
    let t0 = Instant::now();
    let mut n = 0u64;
    loop {
        f();
        n += 1;
        let e = t0.elapsed();
        if e >= d {
            return (n, e);
        }
    }
}

/// Iterations per batch so that a batch lasts about `cfg.sample_time` (after the warm-up).
fn calibrate(f: &mut impl FnMut(), cfg: &Config) -> u64 {
    let (n, e) = run_for(f, cfg.warmup);
    let per = e.as_secs_f64() / n as f64;
    ((cfg.sample_time.as_secs_f64() / per).round() as u64).max(1)
}

fn batch(f: &mut impl FnMut(), iters: u64) -> f64 {
    let t0 = Instant::now();
    for _ in 0..iters {
        f();
    }
    t0.elapsed().as_secs_f64() / iters as f64
}

/// Seconds per call of `f`: warm-up, calibrated batches, `cfg.samples` samples.
pub fn measure(cfg: &Config, mut f: impl FnMut()) -> Summary {
    let iters = calibrate(&mut f, cfg);
    let xs: Vec<f64> = (0..cfg.samples).map(|_| batch(&mut f, iters)).collect();
    Summary::of(&xs)
}

/// A paired measurement: seconds per call of `a` and of `b`, and the ratio a/b computed per
/// pair of adjacent samples (A and B alternate, so a burst of background load hits both).
#[derive(Clone, Copy, Debug)]
pub struct Paired {
    pub a: Summary,
    pub b: Summary,
    pub ratio: Summary,
}

pub fn measure_pair(cfg: &Config, mut a: impl FnMut(), mut b: impl FnMut()) -> Paired {
    let ia = calibrate(&mut a, cfg);
    let ib = calibrate(&mut b, cfg);
    let (mut xa, mut xb, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..cfg.samples {
        // Alternate which side goes first, so that neither always follows the other.
        let (ta, tb) = if k % 2 == 0 {
            let ta = batch(&mut a, ia);
            (ta, batch(&mut b, ib))
        } else {
            let tb = batch(&mut b, ib);
            (batch(&mut a, ia), tb)
        };
        xa.push(ta);
        xb.push(tb);
        r.push(ta / tb);
    }
    Paired {
        a: Summary::of(&xa),
        b: Summary::of(&xb),
        ratio: Summary::of(&r),
    }
}

/// Wall-clock seconds of `runs` calls of a long-running `f` after `warmup` unmeasured calls.
pub fn measure_long<T>(warmup: usize, runs: usize, mut f: impl FnMut() -> T) -> (Summary, T) {
    let mut last = None;
    for _ in 0..warmup {
        last = Some(f());
    }
    let mut xs = Vec::new();
    for _ in 0..runs {
        let t0 = Instant::now();
        let v = f();
        xs.push(t0.elapsed().as_secs_f64());
        last = Some(v);
    }
    (Summary::of(&xs), last.expect("at least one run"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quartiles_interpolate() {
        let s = Summary::of(&[4.0, 1.0, 3.0, 2.0, 5.0]);
        assert_eq!(
            (s.min, s.q1, s.median, s.q3, s.max),
            (1.0, 2.0, 3.0, 4.0, 5.0)
        );
        let s = Summary::of(&[1.0, 2.0]);
        assert_eq!(s.median, 1.5);
    }
}
