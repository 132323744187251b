//! The paper's study: for each scenario, the initial speed that meets the barrier at the impact
//! speed (root search), the barrier placement, the co-simulation with every output streamed to
//! CSV, and the peaks of the summary.
//!
//! The study runs the system through a [`Runner`]: the co-simulation ([`run_scenario`],
//! [`resolve`]) or any other master with the same shape (the monolithic benchmark uses
//! [`run_scenario_with`] and [`resolve_with`]), so that every master makes the same runs.

use crate::cosim::{self, Override, Overrides, Plan, Settings, Sink};
use crate::fmu::Instance;
use crate::scenario::{typed, Scenario};
use crate::ssd::Value;
use crate::unit::Unit;
use crate::Error;
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// Where the barrier is when it must not be reached, m.
pub const FAR_AWAY: f64 = 1e6;

/// What the scenario resolves to.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    pub v0: f64,
    pub barrier_distance: f64,
    /// Speed at the end of the pre-crash phase with that v0 (= the impact speed, to the
    /// search tolerance).
    pub impact_speed: f64,
    pub iterations: u32,
}

/// The parameter values of a run of `scenario` with initial speed `v0` and the barrier at
/// `barrier`.
pub fn overrides(
    plan: &Plan,
    scenario: &Scenario,
    v0: f64,
    barrier: f64,
) -> Result<Overrides, Error> {
    let mut o: Overrides = vec![
        Override::new("vehicle", "v0", Value::Real(v0)),
        Override::new("vehicle", "barrier_distance", Value::Real(barrier)),
    ];
    // The case goes to a controller that has a `case` parameter (ours does; a third-party
    // controller may implement one law only).
    if case_reaches_controller(plan)? {
        o.push(Override::new(
            "controller",
            "case",
            Value::Integer(scenario.case),
        ));
    }
    for (comp, name, v) in scenario.overrides() {
        let i = plan
            .component(&comp)
            .map_err(|e| Error::new(format!("scenario {}: parameters: {e}", scenario.id)))?;
        let var = plan.fmus[i].var(&name).ok_or_else(|| {
            Error::new(format!(
                "scenario {}: parameters.{comp}.{name}: no such variable",
                scenario.id
            ))
        })?;
        o.push(Override {
            value: typed(&v, var.ty, &format!("parameters.{comp}.{name}"))?,
            component: comp,
            variable: name,
        });
    }
    Ok(o)
}

/// Whether the study's `case` reaches the controller: its FMU has a parameter `case`. A
/// third-party controller may implement one control law only; it then runs every case with
/// that law (the summary records `case_applied: false`).
pub fn case_reaches_controller(plan: &Plan) -> Result<bool, Error> {
    let ctrl = plan.component("controller")?;
    Ok(plan.fmus[ctrl].var("case").is_some())
}

/// The largest initial speed the vehicle FMU accepts (its `v0`'s `max`), m/s.
fn v0_max(plan: &Plan) -> Result<f64, Error> {
    let i = plan.component("vehicle")?;
    Ok(plan.fmus[i]
        .var("v0")
        .and_then(|v| v.max)
        .unwrap_or(f64::INFINITY))
}

/// A way of running a system: the plan to run (the study's, or a plan
/// [`Plan::restricted`] to some of its components), overrides, settings and a sink, as
/// [`cosim::run`] takes them.
pub type Runner<'a> = dyn FnMut(&Plan, &Overrides, Settings, &mut Sink) -> Result<(), Error> + 'a;

/// The plan the initial-speed search runs: the components the vehicle's outputs depend on
/// (from the system's connections: the vehicle and the controller), without those that feed
/// nothing back (the occupant). The vehicle's outputs are bit-identical to those of a run of
/// the whole system ([`Plan::restricted`]).
pub fn search_plan(plan: &Plan) -> Result<Plan, Error> {
    let vehicle = plan.component("vehicle")?;
    plan.restricted(&plan.feeding(&[vehicle]))
}

/// Speed and rail-tip travel at the end of the pre-crash phase for initial speed `v0`, run
/// with `search` (a plan of [`search_plan`]; `plan` is the whole system's, for the
/// overrides).
fn precrash(
    plan: &Plan,
    search: &Plan,
    scenario: &Scenario,
    v0: f64,
    run: &mut Runner,
) -> Result<(f64, f64), Error> {
    let cv = search.column("vehicle", "v")?;
    let cu = search.column("vehicle", "rail_tip_travel_upper")?;
    let cl = search.column("vehicle", "rail_tip_travel_lower")?;
    let mut last = (f64::NAN, f64::NAN);
    let settings = Settings {
        start: 0.0,
        stop: scenario.precrash_time,
        step: scenario.communication_step,
        input_derivatives: true,
    };
    let mut ov = overrides(plan, scenario, v0, FAR_AWAY)?;
    ov.retain(|o| search.names.contains(&o.component));
    run(search, &ov, settings, &mut |_, row| {
        last = (row[cv], row[cu].max(row[cl]));
        Ok(())
    })?;
    Ok(last)
}

/// Finds the initial speed that gives `impact_speed` after the pre-crash phase, and the barrier
/// distance at which the first rail then touches, with the co-simulation of `plan`.
pub fn resolve(plan: &Plan, scenario: &Scenario) -> Result<Resolved, Error> {
    resolve_with(plan, scenario, &mut |p, o, s, sink| {
        cosim::run(p, o, s, sink)
    })
}

/// [`resolve`] with the runs made by `run` (on the [`search_plan`] of `plan`).
pub fn resolve_with(plan: &Plan, scenario: &Scenario, run: &mut Runner) -> Result<Resolved, Error> {
    let search = search_plan(plan)?;
    search_initial_speed(scenario, v0_max(plan)?, |v0| {
        precrash(plan, &search, scenario, v0, run)
    })
}

/// How close the search brings the speed at the end of the pre-crash phase to the impact
/// speed, m/s. The ABS relay switches at sample instants, so that speed is not a smooth
/// function of v0: where a switching instant moves by one sample it jumps, by up to a few
/// 1e-3 m/s (1e-4 m/s apart in v0, end speeds scatter by about ±2e-3 m/s around the trend).
/// Closer than that is luck, not accuracy.
pub const SPEED_TOLERANCE: f64 = 2e-3;

/// The search stops, with the end closer to the target, once its bracket on v0 is this
/// narrow, m/s (the target then lies in a jump of the staircase).
pub const BRACKET_WIDTH: f64 = 1e-5;

/// The initial-speed search of the study, over any way of running the pre-crash phase:
/// `precrash(v0)` gives the speed and the rail-tip travel at the end of the phase.
///
/// The first run, from `v0 = impact_speed`, measures the speed the phase takes away; the
/// second starts that much faster; then secant steps, kept inside the bracket once there is
/// one (a step that leaves it, or does not halve the error, is a bisection). The search stops
/// at a speed within [`SPEED_TOLERANCE`] of the target, or when the bracket is
/// [`BRACKET_WIDTH`] narrow. It stays at or below `v0_max` (the largest initial speed the
/// vehicle accepts) and below a deceleration of 1.5 g over the whole phase; a scenario that
/// needs more is refused in its own terms.
pub fn search_initial_speed(
    scenario: &Scenario,
    v0_max: f64,
    mut precrash: impl FnMut(f64) -> Result<(f64, f64), Error>,
) -> Result<Resolved, Error> {
    let target = scenario.impact_speed;
    if target > v0_max {
        return Err(Error::new(format!(
            "scenario {}: impact_speed = {target} m/s is above {v0_max} m/s, the largest initial speed the vehicle FMU accepts (its v0's max)",
            scenario.id
        )));
    }
    if scenario.precrash_time == 0.0 {
        return Ok(Resolved {
            v0: target,
            barrier_distance: 0.0,
            impact_speed: target,
            iterations: 0,
        });
    }
    let runs = std::cell::Cell::new(0u32);
    let mut f = |v0: f64| -> Result<Point, Error> {
        runs.set(runs.get() + 1);
        let (v, tip) = precrash(v0)?;
        Ok(Point {
            v0,
            f: v - target,
            tip,
        })
    };
    let done = |p: Point, runs: u32| Resolved {
        v0: p.v0,
        barrier_distance: p.tip,
        impact_speed: target + p.f,
        iterations: runs,
    };
    // The controller can only take speed away: v0 = target is at or below the root, and a
    // deceleration of 1.5 g over the whole phase is above it.
    let first = f(target)?;
    if first.f.abs() <= SPEED_TOLERANCE {
        return Ok(done(first, 1));
    }
    let ceiling = target + 1.5 * 9.81 * scenario.precrash_time;
    let top = ceiling.min(v0_max);
    let no_root = |p: &Point| {
        if ceiling > v0_max {
            Error::new(format!(
                "scenario {}: impact_speed = {target} m/s after precrash_time = {} s of case {} needs an initial speed above {v0_max} m/s, the largest the vehicle FMU accepts (from {v0_max} m/s the car meets the barrier at {} m/s): lower impact_speed or precrash_time",
                scenario.id,
                scenario.precrash_time,
                scenario.case,
                p.f + target
            ))
        } else {
            Error::new(format!(
                "scenario {}: no initial speed in [{target}, {}] m/s gives {target} m/s after {} s (speeds {} and {})",
                scenario.id,
                p.v0,
                scenario.precrash_time,
                first.f + target,
                p.f + target
            ))
        }
    };
    if first.f > 0.0 {
        return Err(Error::new(format!(
            "scenario {}: no initial speed in [{target}, {top}] m/s gives {target} m/s after {} s (from {target} m/s the car meets the barrier at {} m/s: faster than it started)",
            scenario.id,
            scenario.precrash_time,
            first.f + target
        )));
    }
    let (mut lo, mut hi) = (first, None::<Point>);
    // Start faster by the speed the phase took away.
    let (mut prev, mut cur) = (first, f((target - first.f).min(top))?);
    loop {
        if cur.f.abs() <= SPEED_TOLERANCE {
            return Ok(done(cur, runs.get()));
        }
        if cur.f < 0.0 {
            lo = cur;
        } else {
            hi = Some(cur);
        }
        let Some(h) = hi else {
            if cur.v0 >= top {
                return Err(no_root(&cur));
            }
            // Still below the root: a secant step (at least the speed still missing), up to
            // the ceiling.
            let slope = (cur.f - prev.f) / (cur.v0 - prev.v0);
            let mut c = cur.v0 - cur.f / slope;
            if !(slope > 0.0 && c.is_finite()) {
                c = cur.v0 - cur.f;
            }
            (prev, cur) = (cur, f(c.min(top))?);
            continue;
        };
        if h.v0 - lo.v0 < BRACKET_WIDTH {
            let best = if lo.f.abs() <= h.f.abs() { lo } else { h };
            return Ok(done(best, runs.get()));
        }
        if runs.get() >= 100 {
            return Err(Error::new(format!(
                "scenario {}: the initial-speed search did not converge",
                scenario.id
            )));
        }
        let mut c = cur.v0 - cur.f * (cur.v0 - prev.v0) / (cur.f - prev.f);
        if !(c > lo.v0 && c < h.v0) || cur.f.abs() > 0.5 * prev.f.abs() {
            c = 0.5 * (lo.v0 + h.v0);
        }
        (prev, cur) = (cur, f(c)?);
    }
}

/// One run of the search: the initial speed, the speed's miss and the rail-tip travel.
#[derive(Clone, Copy, Debug)]
struct Point {
    v0: f64,
    f: f64,
    tip: f64,
}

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
    /// The injury criteria of the scenario's criteria run ([`criteria_outputs`]), if made.
    pub criteria: Option<serde_json::Value>,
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

/// The settings of the full run of a scenario (from t = 0 to the end of the after-impact time).
pub fn full_run_settings(scenario: &Scenario) -> Settings {
    Settings {
        start: 0.0,
        stop: scenario.stop_time(),
        step: scenario.communication_step,
        input_derivatives: true,
    }
}

/// Runs one scenario: resolves it, co-simulates it, streams every output to `csv` (if given).
pub fn run_scenario(
    plan: &Plan,
    scenario: &Scenario,
    csv: Option<&Path>,
    step_override: Option<f64>,
) -> Result<Outcome, Error> {
    run_scenario_through(plan, scenario, csv, step_override, &mut |p, i| {
        Ok(Box::new(Instance::new(&p.fmus[i], &p.names[i], false)?))
    })
}

/// Makes the unit of component `i` of a plan (the study's, or one [`Plan::restricted`] to
/// some of its components), freshly instantiated.
pub type MakeUnit<'a> =
    dyn for<'q> FnMut(&'q Plan, usize) -> Result<Box<dyn Unit + 'q>, Error> + 'a;

/// [`run_scenario`] with the units `make` makes (the study's child processes make FMU
/// instances that record each FMI call, see [`crate::isolate`]).
///
/// With a CSV, the criteria run ([`criteria_record`]) is the full run's continuation from the
/// impact with the finer step: the full run saves the FMUs' states at the impact
/// (`fmi2GetFMUstate`) and restores them after its end, so the pre-crash phase runs once
/// (same numbers: [`cosim::run_units_then_refined`]); if an FMU cannot save its state, the
/// criteria run is made from the start.
pub fn run_scenario_through(
    plan: &Plan,
    scenario: &Scenario,
    csv: Option<&Path>,
    step_override: Option<f64>,
    make: &mut MakeUnit,
) -> Result<Outcome, Error> {
    run_scenario_recorded(plan, scenario, csv, step_override, Criteria::Run, make)
}

/// Whether a study with CSV files also makes the criteria run of each scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Criteria {
    /// The criteria run after the impact (`<id>_10khz.csv`, `isomme/<id>/`, the injury
    /// criteria of the summary).
    Run,
    /// The 1 ms CSV and the peaks only (`crashsim study --no-criteria`).
    Skip,
}

/// [`run_scenario_through`], the criteria run made or skipped as `criteria` says (it is made
/// only with a CSV).
pub fn run_scenario_recorded(
    plan: &Plan,
    scenario: &Scenario,
    csv: Option<&Path>,
    step_override: Option<f64>,
    criteria: Criteria,
    make: &mut MakeUnit,
) -> Result<Outcome, Error> {
    let mut scenario = scenario.clone();
    if let Some(h) = step_override {
        scenario.communication_step = h;
    }
    // Validated with the step it runs with (the step has the range of a scenario's).
    scenario.validate()?;
    let mut run = |p: &Plan, o: &Overrides, s: Settings, sink: &mut Sink| {
        cosim::run_units(p, o, s, sink, &mut |i| make(p, i))
    };
    let Some(csv) = csv else {
        return run_scenario_with(plan, &scenario, &mut run, &mut |_, _| Ok(()));
    };
    if criteria == Criteria::Skip {
        // The CSV file is created with the full run's first row.
        let mut writer: Option<CsvWriter> = None;
        let outcome = run_scenario_with(plan, &scenario, &mut run, &mut |t, row| {
            if writer.is_none() {
                writer = Some(CsvWriter::create(csv, plan)?);
            }
            writer.as_mut().expect("just created").row(t, row)
        })?;
        if let Some(w) = writer {
            w.finish()?;
        }
        return Ok(outcome);
    }
    let resolved = resolve_with(plan, &scenario, &mut run)?;
    let mut tracker = Tracker::new(plan, &scenario)?;
    let ov = overrides(plan, &scenario, resolved.v0, resolved.barrier_distance)?;
    // The CSV file is created with the full run's first row.
    let mut writer: Option<CsvWriter> = None;
    let mut record = CriteriaRecord::new(plan, &scenario);
    let refined = cosim::run_units_then_refined(
        plan,
        &ov,
        full_run_settings(&scenario),
        record.refine,
        &mut |t, row| {
            tracker.observe(t, row);
            if writer.is_none() {
                writer = Some(CsvWriter::create(csv, plan)?);
            }
            writer.as_mut().expect("just created").row(t, row)
        },
        &mut |t, row| record.push(t, row),
        &mut |i| make(plan, i),
    )?;
    if let Some(w) = writer {
        w.finish()?;
    }
    let mut outcome = tracker.finish(scenario, resolved);
    let table = if refined {
        record.table
    } else {
        criteria_record_through(plan, &outcome, make)?
    };
    let dir = csv.parent().unwrap_or(Path::new("."));
    outcome.criteria = Some(criteria_outputs_of(&outcome, table, dir)?);
    Ok(outcome)
}

/// The communication step of the criteria run after the impact, s: 10 kHz, what the CFC 1000
/// filter of the head acceleration needs (`criteria::filter`).
pub const CRITERIA_STEP: f64 = 1e-4;

/// The channels of a criteria run from the impact on, as they come: those of
/// `criteria::report::columns::CHANNELS` that the system has (every output is in the 1 ms CSV;
/// the 10 kHz record holds what the criteria and the ISO-MME data set read).
struct CriteriaRecord {
    refine: cosim::Refine,
    t_impact: f64,
    /// The index in a row (`Plan::columns`) of each recorded channel.
    picks: Vec<usize>,
    table: criteria::csv::Table,
}

impl CriteriaRecord {
    fn new(plan: &Plan, sc: &Scenario) -> CriteriaRecord {
        let all = plan.columns();
        let picks: Vec<usize> = criteria::report::columns::CHANNELS
            .iter()
            .filter_map(|c| all.iter().position(|a| a == c))
            .collect();
        let mut names = vec![criteria::report::columns::TIME.to_string()];
        names.extend(picks.iter().map(|&i| all[i].clone()));
        let step = CRITERIA_STEP.min(sc.communication_step);
        let rows = (sc.after_impact / step).ceil() as usize + 2;
        let columns: Vec<Vec<f64>> = (0..names.len()).map(|_| Vec::with_capacity(rows)).collect();
        CriteriaRecord {
            refine: cosim::Refine {
                from: sc.precrash_time,
                step,
            },
            t_impact: sc.precrash_time,
            picks,
            table: criteria::csv::Table { names, columns },
        }
    }

    fn push(&mut self, t: f64, row: &[f64]) -> Result<(), Error> {
        if t >= self.t_impact - 1e-12 {
            let columns = &mut self.table.columns;
            columns[0].push(t);
            for (c, &i) in columns[1..].iter_mut().zip(&self.picks) {
                c.push(row[i]);
            }
        }
        Ok(())
    }
}

/// The criteria run of a resolved scenario: the same run as the study's (same v0, barrier and
/// communication steps, so the same numbers) up to the impact, then communication steps of
/// [`CRITERIA_STEP`]. Returns the criteria's channels from the impact on (`time` first, as in
/// the CSV).
pub fn criteria_record(plan: &Plan, o: &Outcome) -> Result<criteria::csv::Table, Error> {
    criteria_record_through(plan, o, &mut |p, i| {
        Ok(Box::new(Instance::new(&p.fmus[i], &p.names[i], false)?))
    })
}

/// [`criteria_record`] with the units `make` makes.
fn criteria_record_through(
    plan: &Plan,
    o: &Outcome,
    make: &mut MakeUnit,
) -> Result<criteria::csv::Table, Error> {
    let sc = &o.scenario;
    let ov = overrides(plan, sc, o.resolved.v0, o.resolved.barrier_distance)?;
    let mut record = CriteriaRecord::new(plan, sc);
    cosim::run_units_refined(
        plan,
        &ov,
        full_run_settings(sc),
        record.refine,
        &mut |t, row| record.push(t, row),
        &mut |i| make(plan, i),
    )?;
    Ok(record.table)
}

/// Makes the criteria run of `o` and writes, in `dir`: `<id>_10khz.csv` (the criteria's channels
/// from the impact on) and the ISO-MME 1.6 data set `isomme/<id>/`; returns the criteria JSON (what
/// `crashsim criteria <id>_10khz.csv` prints) with where the record is.
pub fn criteria_outputs(plan: &Plan, o: &Outcome, dir: &Path) -> Result<serde_json::Value, Error> {
    criteria_outputs_of(o, criteria_record(plan, o)?, dir)
}

/// [`criteria_outputs`] of the criteria run's record `tab`.
fn criteria_outputs_of(
    o: &Outcome,
    tab: criteria::csv::Table,
    dir: &Path,
) -> Result<serde_json::Value, Error> {
    let id = &o.scenario.id;
    let crit = |e: criteria::Error| Error::new(format!("scenario {id}: criteria: {e}"));
    let csv = dir.join(format!("{id}_10khz.csv"));
    write_table(&csv, &tab)?;
    let ch = criteria::report::Channels::from_table(&tab, None).map_err(crit)?;
    let mut json = criteria::report::evaluate(&ch).map_err(crit)?.to_json();
    let test = criteria::isomme::Test {
        id: id.clone(),
        title: o.scenario.title.clone(),
        impact_velocity: o.resolved.impact_speed,
        vehicle_mass: None,
        comments: vec![format!(
            "time zero: the impact, t = {} s of the run; v0 = {:?} m/s",
            o.scenario.precrash_time, o.resolved.v0
        )],
    };
    let channels = criteria::report::isomme_channels(&ch).map_err(crit)?;
    criteria::isomme::write(&dir.join("isomme").join(id), &test, &channels).map_err(crit)?;
    json["record"] = json!({
        "csv": format!("{id}_10khz.csv"),
        "isomme": format!("isomme/{id}/{id}.mme"),
        "communication_step_after_impact_s": CRITERIA_STEP.min(o.scenario.communication_step),
    });
    Ok(json)
}

/// Writes a table as CSV (the shortest text that reads back to each `f64`).
fn write_table(p: &Path, tab: &criteria::csv::Table) -> Result<(), Error> {
    let f = std::fs::File::create(p).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
    let mut w = std::io::BufWriter::new(f);
    writeln!(w, "{}", tab.names.join(","))?;
    let mut line = String::new();
    let mut num = criteria::text::Number::new();
    for k in 0..tab.columns.first().map_or(0, Vec::len) {
        line.clear();
        for (i, c) in tab.columns.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            line.push_str(num.debug(c[k]));
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()?;
    Ok(())
}

/// The criteria keys a scenario's summary holds (the hook of [`summary_json`]): every key of
/// the criteria JSON, `risk` as `injury_risk` and `t0_s`, `sample_interval_s` under `record`.
pub fn criteria_json(o: &Outcome) -> Vec<(String, serde_json::Value)> {
    let Some(serde_json::Value::Object(c)) = &o.criteria else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut record = c.get("record").cloned().unwrap_or(json!({}));
    for (k, v) in c {
        match k.as_str() {
            "record" => {}
            "t0_s" | "sample_interval_s" => record[k] = v.clone(),
            "risk" => out.push(("injury_risk".to_string(), v.clone())),
            _ => out.push((k.clone(), v.clone())),
        }
    }
    out.push(("criteria_record".to_string(), record));
    out
}

/// Resolves `scenario` and makes its full run with `run`; `rows` also receives every row of
/// the full run. The scenario is taken as it is (validated by the caller).
pub fn run_scenario_with(
    plan: &Plan,
    scenario: &Scenario,
    run: &mut Runner,
    rows: &mut Sink,
) -> Result<Outcome, Error> {
    let resolved = resolve_with(plan, scenario, run)?;
    let mut tracker = Tracker::new(plan, scenario)?;
    let ov = overrides(plan, scenario, resolved.v0, resolved.barrier_distance)?;
    run(plan, &ov, full_run_settings(scenario), &mut |t, row| {
        tracker.observe(t, row);
        rows(t, row)
    })?;
    Ok(tracker.finish(scenario.clone(), resolved))
}

/// Writes the rows of a run as CSV: a header `time,<columns>`, then every value with the
/// shortest text that reads back to the same `f64`.
struct CsvWriter {
    w: std::io::BufWriter<std::fs::File>,
    line: String,
    num: criteria::text::Number,
    path: std::path::PathBuf,
}

impl CsvWriter {
    fn create(p: &Path, plan: &Plan) -> Result<CsvWriter, Error> {
        let f =
            std::fs::File::create(p).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
        let mut w = std::io::BufWriter::new(f);
        writeln!(w, "time,{}", plan.columns().join(","))
            .map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
        Ok(CsvWriter {
            w,
            line: String::new(),
            num: criteria::text::Number::new(),
            path: p.to_path_buf(),
        })
    }

    fn row(&mut self, t: f64, row: &[f64]) -> Result<(), Error> {
        self.line.clear();
        self.line.push_str(self.num.debug(t));
        for v in row {
            self.line.push(',');
            self.line.push_str(self.num.debug(*v));
        }
        self.line.push('\n');
        self.w
            .write_all(self.line.as_bytes())
            .map_err(|e| Error::new(format!("{}: {e}", self.path.display())))
    }

    fn finish(mut self) -> Result<(), Error> {
        self.w
            .flush()
            .map_err(|e| Error::new(format!("{}: {e}", self.path.display())))
    }
}

/// The summary of a study as JSON: per scenario id, each peak as `{"value", "time"}` and the
/// scalars.
pub fn summary_json(outcomes: &[Outcome]) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for o in outcomes {
        let mut s = serde_json::Map::new();
        s.insert("title".into(), json!(o.scenario.title));
        s.insert("case".into(), json!(o.scenario.case));
        s.insert("case_applied".into(), json!(o.case_applied));
        for (k, p) in &o.peaks {
            s.insert((*k).into(), json!({"value": p.value, "time": p.time}));
        }
        s.insert("v0_m_s".into(), json!(o.resolved.v0));
        s.insert("impact_speed_m_s".into(), json!(o.resolved.impact_speed));
        s.insert(
            "barrier_distance_m".into(),
            json!(o.resolved.barrier_distance),
        );
        s.insert("energy_residual".into(), json!(o.energy_residual));
        s.insert("rebound_speed_m_s".into(), json!(o.rebound_speed));
        s.insert(
            "speed_search_iterations".into(),
            json!(o.resolved.iterations),
        );
        s.insert(
            "communication_step_s".into(),
            json!(o.scenario.communication_step),
        );
        for (k, v) in criteria_json(o) {
            s.insert(k, v);
        }
        m.insert(o.scenario.id.clone(), serde_json::Value::Object(s));
    }
    serde_json::Value::Object(m)
}

/// The summary as a Markdown table (value @ time after impact).
pub fn summary_markdown(outcomes: &[Outcome]) -> String {
    let mut s = String::new();
    s.push_str("| scenario | v0 (m/s) | impact (m/s) | max crush (m) | peak decel. (g) | max pitch (deg) | max pitch acc. (rad/s²) | max lower-body disp. (m) | max θ2 (deg) | max θ3 (deg) | max head disp. (m) | energy residual |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for o in outcomes {
        let mut row = format!(
            "| {} | {:.4} | {:.4} |",
            markdown_cell(&o.scenario.title),
            o.resolved.v0,
            o.resolved.impact_speed
        );
        for (_, p) in &o.peaks {
            row.push_str(&format!(" {:.4} @ {:.3} s |", p.value, p.time));
        }
        row.push_str(&format!(" {:.1e} |\n", o.energy_residual));
        s.push_str(&row);
    }
    s.push_str("\nEach peak is the largest value after the impact, with the time after the impact at which it occurs.\n");
    let not_applied: Vec<&str> = outcomes
        .iter()
        .filter(|o| !o.case_applied)
        .map(|o| o.scenario.id.as_str())
        .collect();
    if !not_applied.is_empty() {
        s.push_str(&format!(
            "\nThe controller has no parameter `case`: it ran its own control law in {}, whatever their case says.\n",
            not_applied.join(", ")
        ));
    }
    s.push_str(&criteria_markdown(outcomes));
    s
}

/// The criteria table and the findings of each control case against the free-rolling case
/// (case 1) of the same impact speed and pre-crash time; empty without criteria.
pub fn criteria_markdown(outcomes: &[Outcome]) -> String {
    let rows: Vec<(&str, &serde_json::Value)> = outcomes
        .iter()
        .filter_map(|o| Some((o.scenario.title.as_str(), o.criteria.as_ref()?)))
        .collect();
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from("\n## Injury criteria\n\n");
    s.push_str(&criteria::summary::table(&rows));
    s.push_str(
        "\nFrom the criteria run (10 kHz after the impact), filtered per SAE J211 / ISO 6487 \
         (head CFC 1000, chest and vehicle CFC 180, neck CFC 600); HIC windows and the Nij time \
         after the impact. Nij is an estimate (the neck of a 3-mass model); the risks are the NHTSA \
         curves, an indication.\n",
    );
    let mut findings = String::new();
    for o in outcomes {
        let Some(c) = &o.criteria else { continue };
        let base = outcomes.iter().find(|b| {
            b.scenario.case == 1
                && b.scenario.case != o.scenario.case
                && b.scenario.impact_speed == o.scenario.impact_speed
                && b.scenario.precrash_time == o.scenario.precrash_time
        });
        let Some((b, bc)) = base.and_then(|b| Some((b, b.criteria.as_ref()?))) else {
            continue;
        };
        findings.push_str(&format!(
            "- {} against {}: {}.\n",
            o.scenario.title,
            b.scenario.title,
            criteria::summary::findings(c, bc).join("; ")
        ));
    }
    if !findings.is_empty() {
        s.push_str("\nEach control case against free rolling at the same impact speed:\n\n");
        s.push_str(&findings);
    }
    s
}

/// Text as one cell of a Markdown table: `|` and `\\` escaped.
fn markdown_cell(text: &str) -> String {
    text.replace('\\', "\\\\").replace('|', "\\|")
}

/// Writes the resolved parameters of a scenario as an SSP parameter set.
pub fn resolved_ssv(o: &Outcome) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{id}">
  <ssv:Parameters>
    <ssv:Parameter name="controller.case"><ssv:Integer value="{case}"/></ssv:Parameter>
    <ssv:Parameter name="vehicle.v0"><ssv:Real value="{v0:?}" unit="m/s"/></ssv:Parameter>
    <ssv:Parameter name="vehicle.barrier_distance"><ssv:Real value="{bd:?}" unit="m"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#,
        id = o.scenario.id,
        case = o.scenario.case,
        v0 = o.resolved.v0,
        bd = o.resolved.barrier_distance
    )
}
