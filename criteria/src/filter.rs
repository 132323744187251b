//! SAE J211-1 / ISO 6487 channel frequency classes and their phaseless filter.
//!
//! The filter is the one of SAE J211-1 (1995) Appendix C: a 2-pole Butterworth low-pass filter
//! with the pre-warped coefficients
//!
//! ```text
//! ωd = 2π · CFC · 2.0775        wa = tan(ωd T / 2)
//! a0 = wa² / (1 + √2 wa + wa²)  a1 = 2 a0   a2 = a0
//! b1 = −2 (wa² − 1) / (1 + √2 wa + wa²)
//! b2 = (−1 + √2 wa − wa²) / (1 + √2 wa + wa²)
//! Y(k) = a0 X(k) + a1 X(k−1) + a2 X(k−2) + b1 Y(k−1) + b2 Y(k−2)
//! ```
//!
//! run once forward and once backward over the data: a 4-pole filter without phase shift.
//! Both ends are extended by an odd reflection about the end sample (as long as ten periods
//! of the class frequency, at most the signal's length) and each pass starts in the steady
//! state of its first value, so that no start-up transient reaches the data.

use crate::Error;

/// A channel frequency class (SAE J211-1 / ISO 6487).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cfc {
    Cfc1000,
    Cfc600,
    Cfc180,
    Cfc60,
}

/// The ratio of the filter's design frequency to the class: J211's 2.0775 (= 1.25 · 5/3).
pub const DESIGN_RATIO: f64 = 2.0775;

/// Smallest number of samples per period of the class frequency this crate accepts (10 kHz for
/// CFC 1000).
pub const SAMPLES_PER_CLASS_PERIOD: f64 = 10.0;

impl Cfc {
    /// Every class, highest first.
    pub const ALL: [Cfc; 4] = [Cfc::Cfc1000, Cfc::Cfc600, Cfc::Cfc180, Cfc::Cfc60];

    /// The class number (its F_H, Hz).
    pub fn class(self) -> f64 {
        match self {
            Cfc::Cfc1000 => 1000.0,
            Cfc::Cfc600 => 600.0,
            Cfc::Cfc180 => 180.0,
            Cfc::Cfc60 => 60.0,
        }
    }

    /// The class from its number (1000, 600, 180, 60).
    pub fn from_class(c: u32) -> Result<Cfc, Error> {
        Ok(match c {
            1000 => Cfc::Cfc1000,
            600 => Cfc::Cfc600,
            180 => Cfc::Cfc180,
            60 => Cfc::Cfc60,
            _ => {
                return Err(Error::new(format!(
                    "CFC {c}: not a channel frequency class (allowed: 1000, 600, 180, 60)"
                )))
            }
        })
    }

    /// F_H of the response corridor, Hz (= the class).
    pub fn f_h(self) -> f64 {
        self.class()
    }

    /// F_N of the response corridor, Hz (1650, 1000, 300, 100).
    pub fn f_n(self) -> f64 {
        match self {
            Cfc::Cfc1000 => 1650.0,
            Cfc::Cfc600 => 1000.0,
            Cfc::Cfc180 => 300.0,
            Cfc::Cfc60 => 100.0,
        }
    }

    /// The ISO/TS 13499 filter class letter of the class (A, B, C, D).
    pub fn iso_letter(self) -> char {
        match self {
            Cfc::Cfc1000 => 'A',
            Cfc::Cfc600 => 'B',
            Cfc::Cfc180 => 'C',
            Cfc::Cfc60 => 'D',
        }
    }

    /// "CFC 1000" etc.
    pub fn label(self) -> String {
        format!("CFC {}", self.class())
    }

    /// Largest sample interval the filter accepts, s (1e-4 s for CFC 1000).
    pub fn max_sample_interval(self) -> f64 {
        1.0 / (SAMPLES_PER_CLASS_PERIOD * self.class())
    }

    /// The J211 coefficients `(a0, a1, a2, b1, b2)` for the sample interval `dt`, s.
    pub fn coefficients(self, dt: f64) -> Result<[f64; 5], Error> {
        let max = self.max_sample_interval();
        if !(dt > 0.0 && dt <= max * (1.0 + 1e-9)) {
            return Err(Error::new(format!(
                "sample interval {dt} s is out of range for the {} filter: allowed (0, {max}] s \
                 (at least {SAMPLES_PER_CLASS_PERIOD} samples per period of {} Hz)",
                self.label(),
                self.class()
            )));
        }
        let wd = 2.0 * std::f64::consts::PI * self.class() * DESIGN_RATIO;
        let wa = (wd * dt / 2.0).sin() / (wd * dt / 2.0).cos();
        let r2 = std::f64::consts::SQRT_2;
        let den = 1.0 + r2 * wa + wa * wa;
        let a0 = wa * wa / den;
        let b1 = -2.0 * (wa * wa - 1.0) / den;
        let b2 = (-1.0 + r2 * wa - wa * wa) / den;
        Ok([a0, 2.0 * a0, a0, b1, b2])
    }
}

/// The uniform sample interval of `t`, s, rounded to 12 significant digits (so that the grid
/// `t0 + k·h` of a run gives `h` itself, not `h` off by the rounding of `t0`): fails if the
/// times are not evenly spaced (to 1e-6 of the interval) or fewer than two.
pub fn sample_interval(t: &[f64], what: &str) -> Result<f64, Error> {
    if t.len() < 2 {
        return Err(Error::new(format!(
            "{what}: {} samples (needs at least 2)",
            t.len()
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    for (i, w) in t.windows(2).enumerate() {
        let d = w[1] - w[0];
        let even = (d - dt).abs() <= 1e-6 * dt.abs() && d > 0.0;
        if !even {
            return Err(Error::new(format!(
                "{what}: sample interval {d} s between samples {i} and {} differs from the mean \
                 {dt} s (the filter needs evenly spaced samples, to 1e-6)",
                i + 1
            )));
        }
    }
    Ok(format!("{dt:.11e}").parse().expect("a number"))
}

fn pass(c: &[f64; 5], x: &[f64]) -> Vec<f64> {
    let [a0, a1, a2, b1, b2] = *c;
    let mut y = Vec::with_capacity(x.len());
    // steady state of the first value
    let (mut x1, mut x2) = (x[0], x[0]);
    let (mut y1, mut y2) = (x[0], x[0]);
    for &xk in x {
        let yk = a0 * xk + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
        y.push(yk);
        x2 = x1;
        x1 = xk;
        y2 = y1;
        y1 = yk;
    }
    y
}

/// Filters `x`, sampled every `dt` seconds, with the phaseless filter of class `cfc`.
pub fn filter(x: &[f64], dt: f64, cfc: Cfc) -> Result<Vec<f64>, Error> {
    let c = cfc.coefficients(dt)?;
    if x.is_empty() {
        return Ok(Vec::new());
    }
    if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(Error::new(format!(
            "filter input: sample {i} is {v} (must be finite)"
        )));
    }
    let n = x.len();
    let pad = ((10.0 / (cfc.class() * dt)).ceil() as usize).min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    for k in (1..=pad).rev() {
        ext.push(2.0 * x[0] - x[k]);
    }
    ext.extend_from_slice(x);
    for k in 1..=pad {
        ext.push(2.0 * x[n - 1] - x[n - 1 - k]);
    }
    let mut y = pass(&c, &ext);
    y.reverse();
    let mut y = pass(&c, &y);
    y.reverse();
    Ok(y[pad..pad + n].to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dc_passes_unchanged_and_bad_input_is_refused() {
        let x = vec![3.5; 500];
        let y = filter(&x, 1e-4, Cfc::Cfc60).unwrap();
        for v in y {
            assert!((v - 3.5).abs() < 1e-12, "{v}");
        }
        let e = filter(&x, 1e-3, Cfc::Cfc1000).unwrap_err();
        assert!(e.0.contains("sample interval 0.001 s"), "{e}");
        assert!(e.0.contains("0.0001"), "{e}");
        assert!(Cfc::from_class(500).unwrap_err().0.contains("CFC 500"));
        assert!(filter(&[1.0, f64::NAN], 1e-4, Cfc::Cfc60).is_err());
        assert!(sample_interval(&[0.0, 1e-4, 3e-4], "t").is_err());
    }
}
