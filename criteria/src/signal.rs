//! The crate's error type and the checks of a sampled signal (lengths, finite values, strictly
//! increasing times), and the piecewise-linear signal the criteria integrate.

use std::fmt;

/// A criterion could not be computed: the message names the quantity, its value and the
/// allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct Error(pub String);

impl Error {
    pub fn new(msg: impl Into<String>) -> Error {
        Error(msg.into())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

/// Checks a signal `(t, x)` named `what`: at least `min_len` samples, as many times as values,
/// finite values, strictly increasing times.
pub(crate) fn check(t: &[f64], x: &[f64], what: &str, min_len: usize) -> Result<(), Error> {
    if t.len() != x.len() {
        return Err(Error::new(format!(
            "{what}: {} values for {} times (must be as many)",
            x.len(),
            t.len()
        )));
    }
    if t.len() < min_len {
        return Err(Error::new(format!(
            "{what}: {} samples (needs at least {min_len})",
            t.len()
        )));
    }
    for (i, (&ti, &xi)) in t.iter().zip(x).enumerate() {
        if !ti.is_finite() || !xi.is_finite() {
            return Err(Error::new(format!(
                "{what}: sample {i} is (t = {ti}, value = {xi}): must be finite"
            )));
        }
        if i > 0 && ti <= t[i - 1] {
            return Err(Error::new(format!(
                "{what}: time {ti} s at sample {i} is not after {} s (times must increase strictly)",
                t[i - 1]
            )));
        }
    }
    Ok(())
}

/// A sampled signal taken as the piecewise-linear function through its samples, with its
/// running integral (exact for that function: the trapezoidal rule).
pub(crate) struct Pwl<'a> {
    pub t: &'a [f64],
    pub x: &'a [f64],
    /// `cum[i]` = integral from `t[0]` to `t[i]`.
    pub cum: Vec<f64>,
}

impl<'a> Pwl<'a> {
    pub fn new(t: &'a [f64], x: &'a [f64]) -> Pwl<'a> {
        let mut cum = Vec::with_capacity(t.len());
        let mut acc = 0.0;
        cum.push(0.0);
        for i in 1..t.len() {
            acc += 0.5 * (t[i] - t[i - 1]) * (x[i] + x[i - 1]);
            cum.push(acc);
        }
        Pwl { t, x, cum }
    }

    /// Index `i` of the segment `[t[i], t[i+1]]` that holds `s` (clamped to the ends).
    fn segment(&self, s: f64) -> usize {
        let n = self.t.len();
        match self.t.binary_search_by(|v| v.total_cmp(&s)) {
            Ok(i) => i.min(n - 2),
            Err(i) => i.saturating_sub(1).min(n - 2),
        }
    }

    /// The value at `s` (linear between samples).
    pub fn value(&self, s: f64) -> f64 {
        let i = self.segment(s);
        let (t0, t1) = (self.t[i], self.t[i + 1]);
        let f = (s - t0) / (t1 - t0);
        self.x[i] + f * (self.x[i + 1] - self.x[i])
    }

    /// The integral from `t[0]` to `s`.
    pub fn integral(&self, s: f64) -> f64 {
        let i = self.segment(s);
        let tau = s - self.t[i];
        self.cum[i] + 0.5 * tau * (self.x[i] + self.value(s))
    }
}
