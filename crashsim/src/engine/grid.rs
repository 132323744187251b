//! The communication points of a run: its [`Settings`] and, optionally, a finer step from a
//! time on ([`Refine`]).

use crate::Error;

/// Communication settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// Pass first-order input derivatives to FMUs that can interpolate inputs.
    pub input_derivatives: bool,
}

impl Settings {
    /// The number of communication steps: the last communication point is the first
    /// `start + k·step` at or after `stop` (to 1e-9 steps).
    pub fn steps(&self) -> u64 {
        ((self.stop - self.start) / self.step - 1e-9)
            .ceil()
            .max(0.0) as u64
    }
}

/// A finer communication step from a time on: the run is the same as without up to `from`
/// (which must be a communication point), then steps `step` long.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refine {
    pub from: f64,
    pub step: f64,
}

/// The communication points of a run: `t_k = start + k·h` for `k = 0..=steps`; with a
/// refinement, `t_k = t_s + (k − k_s)·h_f` from the `k_s`-th point `t_s` on.
#[derive(Clone, Copy)]
pub(super) struct Grid {
    pub(super) start: f64,
    pub(super) h: f64,
    pub(super) steps: u64,
    /// `t_steps`, the stop time the FMUs are told.
    pub(super) stop: f64,
    /// `k_s` (`u64::MAX` without a refinement: every value of the grid is initialized, so that
    /// no comparison reads the unused payload of an `Option`), `t_s` and `h_f`.
    pub(super) ks: u64,
    ts: f64,
    hf: f64,
}

impl Grid {
    pub(super) fn new(settings: &Settings, refine: Option<Refine>) -> Result<Grid, Error> {
        let Settings {
            start,
            stop,
            step: h,
            ..
        } = *settings;
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::new(format!("communication step = {h} must be > 0")));
        }
        if !(start.is_finite() && stop.is_finite() && stop >= start) {
            return Err(Error::new(format!(
                "stop time {stop} must be finite and >= start time {start}"
            )));
        }
        let steps = settings.steps();
        let mut grid = Grid {
            start,
            h,
            steps,
            stop: start + steps as f64 * h,
            ks: u64::MAX,
            ts: stop,
            hf: h,
        };
        if let Some(Refine { from, step: hf }) = refine {
            let ks = ((from - start) / h).round();
            if !(hf > 0.0 && hf.is_finite() && hf <= h) {
                return Err(Error::new(format!(
                    "refined communication step = {hf}: out of range (0, {h}] s"
                )));
            }
            if !(ks >= 0.0 && (start + ks * h - from).abs() <= 1e-9 * h && from < grid.stop) {
                return Err(Error::new(format!(
                    "refinement from t = {from} s: must be a communication point (start {start} s, \
                     step {h} s) before the stop time {} s",
                    grid.stop
                )));
            }
            let ts = start + ks * h;
            let nf = ((stop - ts) / hf - 1e-9).ceil().max(0.0) as u64;
            grid.steps = ks as u64 + nf;
            grid.stop = ts + nf as f64 * hf;
            (grid.ks, grid.ts, grid.hf) = (ks as u64, ts, hf);
        }
        Ok(grid)
    }

    pub(super) fn time(&self, k: u64) -> f64 {
        if k >= self.ks {
            self.ts + (k - self.ks) as f64 * self.hf
        } else {
            self.start + k as f64 * self.h
        }
    }

    /// The length of communication step `k` (from `t_k`).
    pub(super) fn step(&self, k: u64) -> f64 {
        if k >= self.ks {
            self.hf
        } else {
            self.h
        }
    }
}
