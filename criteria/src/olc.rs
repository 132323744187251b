//! The occupant load criterion OLC (Kübler, Gargallo, Elsäßer 2009; Euro NCAP MPDB protocol):
//! a virtual occupant moves on at the vehicle's speed at time zero `v0` ("free flight") until it
//! has moved 65 mm relative to the vehicle (time `t1`), then decelerates uniformly, reaching the
//! vehicle's velocity at `t2` after a further 235 mm relative travel. OLC is that uniform
//! deceleration, `(v0 − v(t2)) / (t2 − t1)`, in g.
//!
//! The vehicle velocity (its CG's, in the model) is taken as piecewise-linear; the relative
//! displacement is its exact integral, and `t1`, `t2` are found to the resolution of `f64`
//! inside their sample intervals.

use crate::signal::{check, Pwl};
use crate::{Error, G0};

/// Free-flight relative travel, m.
pub const FREE_FLIGHT: f64 = 0.065;
/// Restraint-phase relative travel, m.
pub const RESTRAINT: f64 = 0.235;

/// The OLC and its phase times (as in the input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Olc {
    /// OLC, g.
    pub value_g: f64,
    pub t1: f64,
    pub t2: f64,
}

/// First `s` in `[t[0], t[end]]` where the continuous, piecewise-smooth `f` reaches `target`
/// (scanning the samples, then bisection inside the interval).
fn first_crossing(t: &[f64], f: impl Fn(f64) -> f64, target: f64, from: f64) -> Option<f64> {
    let mut prev = from;
    if f(prev) >= target {
        return Some(prev);
    }
    for &tk in t.iter().filter(|&&tk| tk > from) {
        if f(tk) >= target {
            let (mut a, mut b) = (prev, tk);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if m <= a || m >= b {
                    break;
                }
                if f(m) >= target {
                    b = m;
                } else {
                    a = m;
                }
            }
            return Some(b);
        }
        prev = tk;
    }
    None
}

/// OLC of the vehicle velocity `v` (m/s, forward positive) sampled at `t`, from time `t[0]`.
pub fn olc(t: &[f64], v: &[f64]) -> Result<Olc, Error> {
    check(t, v, "OLC: vehicle velocity", 2)?;
    let p = Pwl::new(t, v);
    let v0 = v[0];
    let t0 = t[0];
    let s = |x: f64| v0 * (x - t0) - p.integral(x);
    let t1 = first_crossing(t, s, FREE_FLIGHT, t0).ok_or_else(|| {
        Error::new(format!(
            "OLC: the relative travel reaches only {:.4} m by t = {} s (the free flight needs \
             {FREE_FLIGHT} m)",
            s(t[t.len() - 1]),
            t[t.len() - 1]
        ))
    })?;
    // relative travel of the virtual occupant if it decelerates uniformly from t1 to reach
    // the vehicle's velocity at x
    let d = |x: f64| {
        if x <= t1 {
            s(x)
        } else {
            s(x) - 0.5 * (v0 - p.value(x)) * (x - t1)
        }
    };
    let total = FREE_FLIGHT + RESTRAINT;
    let t2 = first_crossing(t, d, total, t1).ok_or_else(|| {
        Error::new(format!(
            "OLC: the virtual occupant's relative travel does not reach {total} m by t = {} s",
            t[t.len() - 1]
        ))
    })?;
    let value = if t2 > t1 {
        (v0 - p.value(t2)) / (t2 - t1)
    } else {
        f64::INFINITY
    };
    Ok(Olc {
        value_g: value / G0,
        t1,
        t2,
    })
}
