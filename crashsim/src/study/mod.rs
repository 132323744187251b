//! The paper's study over the engine: for each scenario, the initial speed that meets the
//! barrier at the impact speed (a root search, [`resolve`]), the barrier placement, the full
//! co-simulation, the peaks of the summary and, if asked, the criteria run.
//!
//! One entry, [`run`]: a scenario through any [`Units`] (the plan's FMUs, the worker processes'
//! recording instances, the benchmark's in-process models), keeping what its [`Record`] says.
//! The study command, the sweep, `crash.fmu` and the benchmark all call it, so every master
//! makes the same runs.

mod criteria;
mod csv;
mod peaks;
pub mod scenario;
mod search;
mod summary;

pub use criteria::CRITERIA_STEP;
pub use peaks::{Peak, PeakQuantity, Tracker, PEAKS};
pub use scenario::Scenario;
pub use search::{
    case_reaches_controller, overrides, resolve, search_initial_speed, search_plan, Resolved,
    BRACKET_WIDTH, FAR_AWAY, SPEED_TOLERANCE,
};
pub use summary::{criteria_json, criteria_markdown, resolved_ssv, summary_json, summary_markdown};

use crate::engine::{self, Plan, Ran, Refinement, Settings, Units};
use crate::Error;
use criteria::CriteriaRecord;
use csv::CsvWriter;
use std::path::Path;

/// The result of one scenario.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub scenario: Scenario,
    pub resolved: Resolved,
    /// (key, peak) in [`PEAKS`] order.
    pub peaks: Vec<(&'static str, Peak)>,
    /// Largest |energy residual| of the vehicle over the run (fraction of the initial energy).
    pub energy_residual: f64,
    /// Lowest vehicle speed after the impact (negative: the car rebounds), m/s.
    pub rebound_speed: f64,
    /// The scenario's case reached the controller ([`case_reaches_controller`]).
    pub case_applied: bool,
    /// The injury criteria of the scenario's criteria run, if made.
    pub criteria: Option<serde_json::Value>,
}

/// What a run of a scenario keeps besides its [`Outcome`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Record<'a> {
    /// The peaks only.
    Peaks,
    /// Every output of the full run to this CSV file (`crashsim study --no-criteria`).
    Csv(&'a Path),
    /// The CSV, and the criteria run: `<id>_10khz.csv` and the ISO-MME data set
    /// `isomme/<id>/` beside the CSV, the injury criteria in [`Outcome::criteria`].
    CsvAndCriteria(&'a Path),
    /// The criteria run evaluated in memory: the injury criteria in [`Outcome::criteria`], no
    /// file (the sweep).
    Criteria,
}

/// The settings of the full run of a scenario (from t = 0 to the end of the after-impact time).
pub fn full_run_settings(scenario: &Scenario) -> Settings {
    Settings {
        start: 0.0,
        stop: scenario.stop_time(),
        step: scenario.communication_step,
        input_derivatives: true,
    }
}

/// Runs one scenario: validates it, resolves it ([`resolve`]), makes its full run with the
/// units `units` makes and keeps what `record` says.
///
/// The criteria run is the full run's continuation from the impact with the finer step
/// ([`CRITERIA_STEP`]): the full run saves the units' states at the impact and restores them
/// after its end ([`Refinement::Branch`]), so the pre-crash phase runs once, with the same
/// numbers as a run of its own; if a unit cannot save its state, the criteria run is made
/// from the start.
pub fn run(
    plan: &Plan,
    scenario: &Scenario,
    units: &mut dyn Units,
    record: Record,
) -> Result<Outcome, Error> {
    scenario.validate()?;
    let resolved = resolve(plan, scenario, units)?;
    let ov = overrides(plan, scenario, resolved.v0, resolved.barrier_distance)?;
    let (csv, criteria) = match record {
        Record::Peaks => (None, false),
        Record::Csv(p) => (Some(p), false),
        Record::CsvAndCriteria(p) => (Some(p), true),
        Record::Criteria => (None, true),
    };
    let mut tracker = Tracker::new(plan, scenario)?;
    let mut writer: Option<CsvWriter> = None;
    // The CSV file is created with the full run's first row.
    let mut rows = |t: f64, row: &[f64]| {
        tracker.observe(t, row);
        let Some(csv) = csv else {
            return Ok(());
        };
        if writer.is_none() {
            writer = Some(CsvWriter::create(csv, plan)?);
        }
        writer.as_mut().expect("just created").row(t, row)
    };
    let settings = full_run_settings(scenario);
    let mut record = criteria.then(|| CriteriaRecord::new(plan, scenario));
    let ran = match record.as_mut() {
        Some(rec) => {
            let refine = rec.refine;
            let mut branch = |t: f64, row: &[f64]| rec.push(t, row);
            let refinement = Refinement::Branch(refine, &mut branch);
            engine::run(plan, &ov, settings, refinement, units, &mut rows)?
        }
        None => engine::run(plan, &ov, settings, Refinement::None, units, &mut rows)?,
    };
    if let Some(w) = writer {
        w.finish()?;
    }
    let mut outcome = tracker.finish(scenario.clone(), resolved);
    let Some(mut rec) = record else {
        return Ok(outcome);
    };
    if ran == Ran::WithoutBranch {
        let instead = Refinement::Instead(rec.refine);
        rec = CriteriaRecord::new(plan, scenario);
        let mut push = |t: f64, row: &[f64]| rec.push(t, row);
        engine::run(plan, &ov, settings, instead, units, &mut push)?;
    }
    let dir = csv.map(|p| p.parent().unwrap_or(Path::new(".")));
    outcome.criteria = Some(criteria::evaluate(&outcome, rec.table, dir)?);
    Ok(outcome)
}
