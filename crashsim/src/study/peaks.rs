//! The summary's quantities of a run: the peaks after the impact ([`PEAKS`]), the largest
//! energy residual, the lowest speed after the impact ([`Tracker`]).

use super::search::{case_reaches_controller, Resolved};
use super::{Outcome, Scenario};
use crate::engine::Plan;
use crate::Error;

/// A peak: its value and the time after impact at which it occurs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    pub value: f64,
    pub time: f64,
}

/// A quantity of the summary: the largest value after the impact of `scale · output` of
/// `component` (a negative scale turns a minimum into a maximum).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeakQuantity {
    /// Key in the summary (with its unit).
    pub key: &'static str,
    pub component: &'static str,
    pub output: &'static str,
    /// The peak is of `scale · output` (unit conversion and sign).
    pub scale: f64,
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The summary's peaks, in the order of [`Outcome::peaks`].
pub const PEAKS: &[PeakQuantity] = &[
    peak("max_crush_m", "vehicle", "crush", 1.0),
    peak("peak_deceleration_g", "vehicle", "a", -1.0 / 9.81),
    peak("max_pitch_deg", "vehicle", "theta", DEG),
    peak(
        "max_pitch_acceleration_rad_s2",
        "vehicle",
        "theta_ddot",
        1.0,
    ),
    peak(
        "max_lower_body_displacement_m",
        "occupant",
        "lower_body_displacement",
        1.0,
    ),
    peak("max_theta2_deg", "occupant", "theta2", DEG),
    peak("max_theta3_deg", "occupant", "theta3", DEG),
    peak(
        "max_head_displacement_m",
        "occupant",
        "head_displacement",
        1.0,
    ),
];

const fn peak(
    key: &'static str,
    component: &'static str,
    output: &'static str,
    scale: f64,
) -> PeakQuantity {
    PeakQuantity {
        key,
        component,
        output,
        scale,
    }
}

/// Follows a run of a scenario and keeps the summary's quantities: the peaks after the impact,
/// the largest energy residual, the lowest speed after the impact.
pub struct Tracker {
    cols: Vec<(usize, f64)>,
    c_res: usize,
    c_v: usize,
    t_impact: f64,
    peaks: Vec<Peak>,
    residual: f64,
    rebound: f64,
    case_applied: bool,
}

impl Tracker {
    pub fn new(plan: &Plan, scenario: &Scenario) -> Result<Tracker, Error> {
        let cols: Vec<(usize, f64)> = PEAKS
            .iter()
            .map(|p| plan.column(p.component, p.output).map(|i| (i, p.scale)))
            .collect::<Result<_, _>>()?;
        let peaks = vec![
            Peak {
                value: f64::NEG_INFINITY,
                time: f64::NAN
            };
            cols.len()
        ];
        Ok(Tracker {
            cols,
            c_res: plan.column("vehicle", "energy_residual")?,
            c_v: plan.column("vehicle", "v")?,
            t_impact: scenario.precrash_time,
            peaks,
            residual: 0.0,
            rebound: f64::INFINITY,
            case_applied: case_reaches_controller(plan)?,
        })
    }

    /// One communication point.
    pub fn observe(&mut self, t: f64, row: &[f64]) {
        self.residual = self.residual.max(row[self.c_res].abs());
        if t >= self.t_impact - 1e-12 {
            for (p, &(c, s)) in self.peaks.iter_mut().zip(&self.cols) {
                let v = row[c] * s;
                if v > p.value {
                    *p = Peak {
                        value: v,
                        time: t - self.t_impact,
                    };
                }
            }
            self.rebound = self.rebound.min(row[self.c_v]);
        }
    }

    /// The outcome of the run.
    pub fn finish(self, scenario: Scenario, resolved: Resolved) -> Outcome {
        Outcome {
            resolved,
            peaks: PEAKS.iter().map(|p| p.key).zip(self.peaks).collect(),
            energy_residual: self.residual,
            rebound_speed: self.rebound,
            case_applied: self.case_applied,
            criteria: None,
            scenario,
        }
    }
}
