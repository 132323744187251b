//! The 3 ms clip: the highest level of a signal exceeded for at least a given duration
//! (3 ms for the chest resultant acceleration, CFC 180).
//!
//! * cumulative (FMVSS 208 S6.3: "except for intervals whose cumulative duration is not more
//!   than 3 milliseconds"): the total time above the level is at least the duration;
//! * continuous (ECE R94 / Euro NCAP "3 ms continuous"): one interval above the level lasts at
//!   least the duration.
//!
//! The sampled signal is taken as piecewise-linear; the time above a level is exact for it
//! (crossings between samples are interpolated) and the level is found by bisection to the
//! resolution of `f64`.

use crate::signal::check;
use crate::Error;

/// A clip level and where the signal is above it (times as in the input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clip {
    /// The level, in the signal's unit.
    pub value: f64,
    /// Start of the first interval above the level (continuous: of the interval that lasts).
    pub t1: f64,
    /// End of the last interval above the level (continuous: of the interval that lasts).
    pub t2: f64,
}

/// The intervals where the piecewise-linear signal is at or above `level`.
fn intervals(t: &[f64], x: &[f64], level: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for k in 0..t.len() - 1 {
        let (t0, t1, x0, x1) = (t[k], t[k + 1], x[k], x[k + 1]);
        let cross = || t0 + (level - x0) * (t1 - t0) / (x1 - x0);
        let seg = if x0 >= level && x1 >= level {
            (t0, t1)
        } else if x0 < level && level <= x1 {
            (cross(), t1)
        } else if x0 >= level && level > x1 {
            (t0, cross())
        } else {
            continue;
        };
        match out.last_mut() {
            Some(last) if seg.0 <= last.1 => last.1 = last.1.max(seg.1),
            _ => out.push(seg),
        }
    }
    out
}

fn clip(t: &[f64], x: &[f64], duration: f64, continuous: bool) -> Result<Clip, Error> {
    check(t, x, "3 ms clip: signal", 2)?;
    let span = t[t.len() - 1] - t[0];
    if !(duration > 0.0 && duration <= span) {
        return Err(Error::new(format!(
            "clip duration {duration} s is out of range (0, {span}] s (the signal's length)"
        )));
    }
    let measure = |iv: &[(f64, f64)]| -> f64 {
        if continuous {
            iv.iter().map(|(a, b)| b - a).fold(0.0, f64::max)
        } else {
            iv.iter().map(|(a, b)| b - a).sum()
        }
    };
    let mut lo = x.iter().copied().fold(f64::INFINITY, f64::min);
    let mut hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut iv = intervals(t, x, lo);
    // the level's precision: a relative 1e-12 of the signal's range
    let tol = 1e-12 * (hi - lo).abs().max(hi.abs()).max(f64::MIN_POSITIVE);
    while hi - lo > tol {
        let mid = 0.5 * (lo + hi);
        let cand = intervals(t, x, mid);
        if measure(&cand) >= duration * (1.0 - 1e-12) {
            lo = mid;
            iv = cand;
        } else {
            hi = mid;
        }
    }
    let (t1, t2) = if continuous {
        iv.iter()
            .copied()
            .max_by(|a, b| (a.1 - a.0).total_cmp(&(b.1 - b.0)))
            .unwrap_or((t[0], t[0]))
    } else {
        (
            iv.first().map_or(t[0], |v| v.0),
            iv.last().map_or(t[0], |v| v.1),
        )
    };
    Ok(Clip { value: lo, t1, t2 })
}

/// The highest level that `x` (sampled at `t`) is at or above for a cumulative time of at
/// least `duration` seconds.
pub fn cumulative(t: &[f64], x: &[f64], duration: f64) -> Result<Clip, Error> {
    clip(t, x, duration, false)
}

/// The highest level that `x` is at or above over one interval of at least `duration` seconds.
pub fn continuous(t: &[f64], x: &[f64], duration: f64) -> Result<Clip, Error> {
    clip(t, x, duration, true)
}
