//! The neck injury criterion Nij (FMVSS 208 S6.6, Eppinger et al. 1999):
//!
//! ```text
//! Nij = Fz / Fzc + My / Myc
//! ```
//!
//! at each instant, with the intercepts of the mode the signs of the axial force `Fz` (tension
//! positive) and the moment `My` (flexion positive) give: NTE (tension-extension), NTF
//! (tension-flexion), NCE (compression-extension), NCF (compression-flexion). Forces and
//! moments are filtered with CFC 600. The Hybrid III 50th male intercepts are those of FMVSS
//! 208 (in position): tension 6806 N, compression 6160 N, flexion 310 N m, extension 135 N m.

use crate::signal::check;
use crate::Error;

/// The critical intercepts of Nij (magnitudes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intercepts {
    /// Fzc in tension, N.
    pub tension: f64,
    /// Fzc in compression, N.
    pub compression: f64,
    /// Myc in flexion, N m.
    pub flexion: f64,
    /// Myc in extension, N m.
    pub extension: f64,
}

/// Hybrid III 50th percentile male, in position (FMVSS 208 S6.6(a), 49 CFR 571.208).
pub const HYBRID_III_50TH: Intercepts = Intercepts {
    tension: 6806.0,
    compression: 6160.0,
    flexion: 310.0,
    extension: 135.0,
};

/// The four load modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// tension-extension
    Nte,
    /// tension-flexion
    Ntf,
    /// compression-extension
    Nce,
    /// compression-flexion
    Ncf,
}

impl Mode {
    pub const ALL: [Mode; 4] = [Mode::Nte, Mode::Ntf, Mode::Nce, Mode::Ncf];

    pub fn name(self) -> &'static str {
        match self {
            Mode::Nte => "NTE",
            Mode::Ntf => "NTF",
            Mode::Nce => "NCE",
            Mode::Ncf => "NCF",
        }
    }

    /// The mode of a load (a zero force counts as tension, a zero moment as flexion).
    pub fn of(fz: f64, my: f64) -> Mode {
        match (fz >= 0.0, my >= 0.0) {
            (true, false) => Mode::Nte,
            (true, true) => Mode::Ntf,
            (false, false) => Mode::Nce,
            (false, true) => Mode::Ncf,
        }
    }
}

/// Nij of one load.
pub fn value(fz: f64, my: f64, c: &Intercepts) -> f64 {
    let fc = if fz >= 0.0 { c.tension } else { c.compression };
    let mc = if my >= 0.0 { c.flexion } else { c.extension };
    fz.abs() / fc + my.abs() / mc
}

/// A peak of Nij: its value and time (`value` 0 and `time` NaN for a mode never reached).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    pub value: f64,
    pub time: f64,
}

/// Nij over a run: the largest value with its time and mode, and the peak of each mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nij {
    pub max: Peak,
    pub mode: Mode,
    /// The peak of each mode, in [`Mode::ALL`] order.
    pub modes: [Peak; 4],
}

/// Nij of the axial force `fz` (N, tension positive) and the moment `my` (N m, flexion
/// positive) sampled at `t`.
pub fn nij(t: &[f64], fz: &[f64], my: &[f64], c: &Intercepts) -> Result<Nij, Error> {
    check(t, fz, "Nij: axial force", 1)?;
    check(t, my, "Nij: moment", 1)?;
    for (name, v) in [
        ("tension", c.tension),
        ("compression", c.compression),
        ("flexion", c.flexion),
        ("extension", c.extension),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(Error::new(format!(
                "Nij: {name} intercept {v}: must be finite and > 0"
            )));
        }
    }
    let mut modes = [Peak {
        value: 0.0,
        time: f64::NAN,
    }; 4];
    let mut best = (
        Peak {
            value: -1.0,
            time: f64::NAN,
        },
        Mode::Nte,
    );
    for k in 0..t.len() {
        let m = Mode::of(fz[k], my[k]);
        let v = value(fz[k], my[k], c);
        let slot = &mut modes[Mode::ALL.iter().position(|x| *x == m).expect("a mode")];
        if v > slot.value || slot.time.is_nan() {
            *slot = Peak {
                value: v,
                time: t[k],
            };
        }
        if v > best.0.value {
            best = (
                Peak {
                    value: v,
                    time: t[k],
                },
                m,
            );
        }
    }
    Ok(Nij {
        max: best.0,
        mode: best.1,
        modes,
    })
}
