//! A study scenario as a job of the pool ([`super::super::pool`]): its line, its answer (the
//! outcome with every `f64` as its bits, so that results are bit-identical to a run in
//! process), and the answer's reading.

use crate::engine::{Plan, Units};
use crate::study::{self, Outcome, Peak, Record, Resolved, Scenario, PEAKS};
use crate::Error;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::PathBuf;

/// What a worker runs of a study scenario.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct Task {
    pub scenario: Scenario,
    pub csv: PathBuf,
    /// Whether the criteria run is made.
    pub criteria: bool,
}

/// The job line of `task`.
pub(super) fn line(task: &Task) -> Value {
    json!({ "study": task })
}

/// The worker's answer to a study job (see [`super::super::worker`]).
pub fn answer(plan: &Plan, job: &Value, units: &mut dyn Units) -> String {
    let task = match serde_json::from_value::<Task>(job["study"].clone()) {
        Ok(t) => t,
        Err(e) => return failed(job, &Error::new(format!("a bad job: {e}"))),
    };
    let record = if task.criteria {
        Record::CsvAndCriteria(&task.csv)
    } else {
        Record::Csv(&task.csv)
    };
    match study::run(plan, &task.scenario, units, record) {
        Ok(o) => json!({"index": job["index"], "outcome": WireOutcome::of(&o)}).to_string(),
        Err(e) => failed(job, &e),
    }
}

/// The answer of a study job that failed with `e`.
pub fn failed(job: &Value, e: &Error) -> String {
    let id = job["study"]["scenario"]["id"].as_str().unwrap_or("?");
    json!({"index": job["index"], "error": in_scenario(id, &e.0)}).to_string()
}

/// The outcome in a worker's answer line.
pub(super) fn read(id: &str, reply: &str) -> Result<Outcome, String> {
    let v: Value =
        serde_json::from_str(reply).map_err(|e| in_scenario(id, &format!("a bad answer: {e}")))?;
    if let Some(e) = v.get("error").and_then(Value::as_str) {
        return Err(e.to_string());
    }
    serde_json::from_value::<WireOutcome>(v["outcome"].clone())
        .map_err(|e| e.to_string())
        .and_then(WireOutcome::outcome)
        .map_err(|e| in_scenario(id, &format!("a bad answer: {e}")))
}

/// `err` prefixed with `scenario <id>: ` unless it already is.
pub(super) fn in_scenario(id: &str, err: &str) -> String {
    let prefix = format!("scenario {id}: ");
    if err.starts_with(&prefix) {
        err.to_string()
    } else {
        format!("{prefix}{err}")
    }
}

/// An [`Outcome`] with every `f64` as its bits (JSON has no NaN or infinities; bits also make
/// the round trip exact by construction).
#[derive(Debug, Serialize, Deserialize)]
pub(super) struct WireOutcome {
    scenario: Scenario,
    v0: u64,
    barrier_distance: u64,
    impact_speed: u64,
    iterations: u32,
    /// (value, time) in [`PEAKS`] order.
    peaks: Vec<(u64, u64)>,
    energy_residual: u64,
    rebound_speed: u64,
    case_applied: bool,
    /// The criteria JSON as the study made it (serde_json keeps its floats exact).
    criteria: Option<serde_json::Value>,
}

impl WireOutcome {
    pub(super) fn of(o: &Outcome) -> WireOutcome {
        WireOutcome {
            scenario: o.scenario.clone(),
            v0: o.resolved.v0.to_bits(),
            barrier_distance: o.resolved.barrier_distance.to_bits(),
            impact_speed: o.resolved.impact_speed.to_bits(),
            iterations: o.resolved.iterations,
            peaks: o
                .peaks
                .iter()
                .map(|(_, p)| (p.value.to_bits(), p.time.to_bits()))
                .collect(),
            energy_residual: o.energy_residual.to_bits(),
            rebound_speed: o.rebound_speed.to_bits(),
            case_applied: o.case_applied,
            criteria: o.criteria.clone(),
        }
    }

    pub(super) fn outcome(self) -> Result<Outcome, String> {
        if self.peaks.len() != PEAKS.len() {
            return Err(format!(
                "the report has {} peaks, not {}",
                self.peaks.len(),
                PEAKS.len()
            ));
        }
        Ok(Outcome {
            scenario: self.scenario,
            resolved: Resolved {
                v0: f64::from_bits(self.v0),
                barrier_distance: f64::from_bits(self.barrier_distance),
                impact_speed: f64::from_bits(self.impact_speed),
                iterations: self.iterations,
            },
            peaks: PEAKS
                .iter()
                .zip(self.peaks)
                .map(|(q, (v, t))| {
                    (
                        q.key,
                        Peak {
                            value: f64::from_bits(v),
                            time: f64::from_bits(t),
                        },
                    )
                })
                .collect(),
            energy_residual: f64::from_bits(self.energy_residual),
            rebound_speed: f64::from_bits(self.rebound_speed),
            case_applied: self.case_applied,
            criteria: self.criteria,
        })
    }
}
