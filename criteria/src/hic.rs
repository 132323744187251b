//! The head injury criterion HIC (FMVSS 208 S6.2, ISO/TS 13499 / SAE J885):
//!
//! ```text
//! HIC = max over t1 < t2, t2 − t1 ≤ Δ of (t2 − t1) · [ 1/(t2 − t1) ∫_{t1}^{t2} a(t) dt ]^2.5
//! ```
//!
//! with `a` the resultant head acceleration in g (CFC 1000) and `Δ` = 15 ms (HIC15) or 36 ms
//! (HIC36). The sampled signal is taken as the piecewise-linear function through its samples
//! (its integral is the trapezoidal rule, exactly), and the maximum is over every window, not
//! only the longest: first every pair of samples with `t2 − t1 ≤ Δ`, then the best pair's ends
//! are moved continuously inside their neighbouring sample intervals (the optimum of a
//! continuous window has `a(t1) = a(t2) = 0.6 · mean`, generally between samples). Windows with
//! a non-positive integral do not count.

use crate::signal::{check, Pwl};
use crate::Error;

/// A HIC value and its window (times as in the input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hic {
    pub value: f64,
    pub t1: f64,
    pub t2: f64,
}

fn hic_of(integral: f64, duration: f64) -> f64 {
    if integral > 0.0 && duration > 0.0 {
        duration * (integral / duration).powf(2.5)
    } else {
        0.0
    }
}

/// HIC of the acceleration `a_g` (in g) sampled at times `t` (s), windows at most `max_window`
/// seconds long (0.015 for HIC15, 0.036 for HIC36).
pub fn hic(t: &[f64], a_g: &[f64], max_window: f64) -> Result<Hic, Error> {
    check(t, a_g, "HIC: head acceleration", 2)?;
    if !(max_window > 0.0 && max_window <= 0.1) {
        return Err(Error::new(format!(
            "HIC: window {max_window} s is out of range (0, 0.1] s"
        )));
    }
    let p = Pwl::new(t, a_g);
    let n = t.len();
    let lim = max_window * (1.0 + 1e-9);
    let (best, best_ij) = best_pair(&p, lim);
    if best.value <= 0.0 {
        return Ok(best);
    }
    // continuous ends around the best pair
    let (i, j) = best_ij;
    let lo1 = t[i.saturating_sub(1)];
    let hi1 = t[(i + 1).min(n - 1)];
    let lo2 = t[j.saturating_sub(1)];
    let hi2 = t[(j + 1).min(n - 1)];
    let f = |t1: f64, t2: f64| -> f64 {
        let d = t2 - t1;
        if d.is_nan() || d <= 0.0 || d > lim {
            return 0.0;
        }
        hic_of(p.integral(t2) - p.integral(t1), d)
    };
    let (mut t1, mut t2) = (best.t1, best.t2);
    let mut v = best.value;
    for _ in 0..30 {
        let before = v;
        // move t1
        let (a, b) = (lo1.max(t2 - max_window), hi1.min(t2));
        if b > a {
            let (x, fx) = golden(|x| f(x, t2), a, b);
            if fx > v {
                t1 = x;
                v = fx;
            }
        }
        // move t2
        let (a, b) = (lo2.max(t1), hi2.min(t1 + max_window));
        if b > a {
            let (x, fx) = golden(|x| f(t1, x), a, b);
            if fx > v {
                t2 = x;
                v = fx;
            }
        }
        // slide the window at its length
        let d = t2 - t1;
        let (a, b) = (lo1.max(lo2 - d), hi1.min(hi2 - d));
        if b > a {
            let (x, fx) = golden(|x| f(x, x + d), a, b);
            if fx > v {
                t1 = x;
                t2 = x + d;
                v = fx;
            }
        }
        if v - before <= 1e-13 * v {
            break;
        }
    }
    Ok(Hic { value: v, t1, t2 })
}

/// The first pair of samples `(i, j)`, in the order `i`, then `j`, whose window (at most `lim`
/// long) has the largest HIC, and that HIC.
///
/// The same pair as trying every pair in that order (the unit test compares the two), in a
/// fraction of the time: windows that cannot reach a lower bound of the maximum are skipped.
/// The bound (`floor`) is the best of the windows of a few fixed lengths; a row `i` is skipped
/// whole when `lim · amax^2.5`, with `amax` the largest sample its windows reach (no window's
/// mean exceeds it), stays below the bound. A skipped window has a HIC below the maximum, so it
/// is never the first pair that attains it.
fn best_pair(p: &Pwl, lim: f64) -> (Hic, (usize, usize)) {
    let (t, a) = (p.t, p.x);
    let n = t.len();
    // last[i]: the last sample within `lim` of sample i (non-decreasing in i).
    let mut last = vec![0usize; n];
    let mut j = 0;
    for (i, l) in last.iter_mut().enumerate() {
        j = j.max(i);
        while j + 1 < n && t[j + 1] - t[i] <= lim {
            j += 1;
        }
        *l = j;
    }
    // amax[i]: the largest of a[i..=last[i]] (a sliding maximum over a monotone deque).
    let mut amax = vec![0.0f64; n];
    let mut deque = std::collections::VecDeque::new();
    let mut next = 0;
    for i in 0..n {
        while next <= last[i] {
            while deque.back().is_some_and(|&k: &usize| a[k] <= a[next]) {
                deque.pop_back();
            }
            deque.push_back(next);
            next += 1;
        }
        while deque.front().is_some_and(|&k| k < i) {
            deque.pop_front();
        }
        amax[i] = a[*deque.front().expect("holds i")];
    }
    let mut floor = 0.0f64;
    for i in 0..n {
        let span = last[i] - i;
        for k in [1, 2, 4, 8] {
            let j = i + span / k;
            if j > i {
                floor = floor.max(hic_of(p.cum[j] - p.cum[i], t[j] - t[i]));
            }
        }
    }
    // Skipped: windows whose HIC is certainly below `floor` (the margins cover the rounding
    // of the bounds and of m²·√m against m^2.5).
    let cut = floor * (1.0 - 1e-9);
    let mut best = Best::new(t);
    for i in 0..n {
        if amax[i] <= 0.0 || lim * amax[i].powf(2.5) * (1.0 + 1e-9) < floor {
            continue;
        }
        for j in i + 1..=last[i] {
            let d = t[j] - t[i];
            let integral = p.cum[j] - p.cum[i];
            // m²·√m is within a few ulps of m^2.5: a window that cannot beat the best so
            // far (or the floor) by that margin skips the costlier powf.
            let m = integral / d;
            if integral > 0.0 && d * (m * m * m.sqrt()) * (1.0 + 1e-12) < best.hic.value.max(cut) {
                continue;
            }
            best.offer(hic_of(integral, d), t, i, j);
        }
    }
    (best.hic, best.ij)
}

/// The best window so far and its pair of samples: a window replaces it only if strictly
/// better, so the first of equal ones stays.
struct Best {
    hic: Hic,
    ij: (usize, usize),
}

impl Best {
    fn new(t: &[f64]) -> Best {
        Best {
            hic: Hic {
                value: 0.0,
                t1: t[0],
                t2: t[0],
            },
            ij: (0, 0),
        }
    }

    fn offer(&mut self, h: f64, t: &[f64], i: usize, j: usize) {
        if h > self.hic.value {
            self.hic = Hic {
                value: h,
                t1: t[i],
                t2: t[j],
            };
            self.ij = (i, j);
        }
    }
}

/// Maximum of `f` on `[a, b]` by golden-section search (and the ends).
fn golden(f: impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut best = (a, f(a));
    let fb = f(b);
    if fb > best.1 {
        best = (b, fb);
    }
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..80 {
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
        if b - a <= 1e-15 * b.abs().max(1e-3) {
            break;
        }
    }
    for (x, fx) in [(c, fc), (d, fd)] {
        if fx > best.1 {
            best = (x, fx);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pair of samples in order, the first best kept: what [`best_pair`] must equal.
    fn best_pair_of_every_pair(p: &Pwl, lim: f64) -> (Hic, (usize, usize)) {
        let t = p.t;
        let mut best = Best::new(t);
        for i in 0..t.len() {
            for j in i + 1..t.len() {
                let d = t[j] - t[i];
                if d > lim {
                    break;
                }
                best.offer(hic_of(p.cum[j] - p.cum[i], d), t, i, j);
            }
        }
        (best.hic, best.ij)
    }

    #[test]
    fn the_pruned_search_finds_the_pair_of_every_pair() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut unif = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..60 {
            let n = 200 + (unif() * 1500.0) as usize;
            let dt = if case % 3 == 0 {
                1e-4
            } else {
                5e-5 + 1e-4 * unif()
            };
            let mut t = vec![0.0];
            for k in 1..n {
                // uneven steps in every third case
                let h = if case % 3 == 2 {
                    dt * (0.5 + unif())
                } else {
                    dt
                };
                t.push(if case % 3 == 2 {
                    t[k - 1] + h
                } else {
                    k as f64 * dt
                });
            }
            // pulses of several widths and heights, noise, negative stretches, plateaus
            let (c1, w1, h1) = (unif() * n as f64 * dt, 1e-3 + 2e-2 * unif(), 200.0 * unif());
            let (c2, w2, h2) = (unif() * n as f64 * dt, 1e-3 + 2e-2 * unif(), 200.0 * unif());
            let a: Vec<f64> = t
                .iter()
                .map(|&x| {
                    let g = |c: f64, w: f64, h: f64| h * (-((x - c) / w).powi(2)).exp();
                    let v = g(c1, w1, h1) + g(c2, w2, h2) + 5.0 * (unif() - 0.3);
                    if case % 5 == 4 {
                        (v / 20.0).round() * 20.0
                    } else {
                        v
                    }
                })
                .collect();
            let p = Pwl::new(&t, &a);
            for w in [0.015, 0.036, 0.003] {
                let lim = w * (1.0 + 1e-9);
                assert_eq!(
                    best_pair(&p, lim),
                    best_pair_of_every_pair(&p, lim),
                    "case {case}, window {w}"
                );
            }
        }
        // a flat record: every window of the longest length ties; the first is kept
        let t: Vec<f64> = (0..500).map(|k| k as f64 * 1e-4).collect();
        let a = vec![50.0; 500];
        let p = Pwl::new(&t, &a);
        assert_eq!(best_pair(&p, 0.015), best_pair_of_every_pair(&p, 0.015));
        // nothing positive
        let a = vec![-1.0; 500];
        let p = Pwl::new(&t, &a);
        assert_eq!(best_pair(&p, 0.015), best_pair_of_every_pair(&p, 0.015));
    }
}
