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
    // every pair of samples
    let mut best = Hic {
        value: 0.0,
        t1: t[0],
        t2: t[0],
    };
    let mut best_ij = (0, 0);
    for i in 0..n {
        for j in i + 1..n {
            let d = t[j] - t[i];
            if d > lim {
                break;
            }
            let integral = p.cum[j] - p.cum[i];
            // m²·√m is within a few ulps of m^2.5: a window that cannot beat the best so
            // far by that margin skips the costlier powf (the same maximum, the same window).
            let m = integral / d;
            if integral > 0.0 && d * (m * m * m.sqrt()) * (1.0 + 1e-12) < best.value {
                continue;
            }
            let h = hic_of(integral, d);
            if h > best.value {
                best = Hic {
                    value: h,
                    t1: t[i],
                    t2: t[j],
                };
                best_ij = (i, j);
            }
        }
    }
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
