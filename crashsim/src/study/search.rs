//! The initial-speed search: the initial speed that meets the barrier at the scenario's impact
//! speed after its pre-crash phase, and the barrier distance at which the first rail then
//! touches.

use super::scenario::{typed, Scenario};
use crate::engine::{self, Override, Overrides, Plan, Refinement, Settings, Units, Value};
use crate::Error;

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
    units: &mut dyn Units,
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
    let mut sink = |_: f64, row: &[f64]| {
        last = (row[cv], row[cu].max(row[cl]));
        Ok(())
    };
    engine::run(search, &ov, settings, Refinement::None, units, &mut sink)?;
    Ok(last)
}

/// Finds the initial speed that gives `impact_speed` after the pre-crash phase, and the barrier
/// distance at which the first rail then touches, running the pre-crash phase with the units
/// `units` makes (on the [`search_plan`] of `plan`).
pub fn resolve(plan: &Plan, scenario: &Scenario, units: &mut dyn Units) -> Result<Resolved, Error> {
    let search = search_plan(plan)?;
    search_initial_speed(scenario, v0_max(plan)?, |v0| {
        precrash(plan, &search, scenario, v0, units)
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
    let mut s = Search {
        scenario,
        v0_max,
        runs: 0,
        precrash: &mut precrash,
    };
    // The controller can only take speed away: v0 = target is at or below the root, and a
    // deceleration of 1.5 g over the whole phase is above it.
    let first = s.point(target)?;
    if first.f.abs() <= SPEED_TOLERANCE {
        return Ok(s.done(first));
    }
    let top = s.ceiling().min(v0_max);
    if first.f > 0.0 {
        return Err(Error::new(format!(
            "scenario {}: no initial speed in [{target}, {top}] m/s gives {target} m/s after {} s (from {target} m/s the car meets the barrier at {} m/s: faster than it started)",
            scenario.id,
            scenario.precrash_time,
            first.f + target
        )));
    }
    s.secant(first, top)
}

/// The state of one search: the scenario, the bound and the runs made.
struct Search<'a, F: FnMut(f64) -> Result<(f64, f64), Error>> {
    scenario: &'a Scenario,
    v0_max: f64,
    runs: u32,
    precrash: &'a mut F,
}

impl<F: FnMut(f64) -> Result<(f64, f64), Error>> Search<'_, F> {
    /// One run of the pre-crash phase from `v0`.
    fn point(&mut self, v0: f64) -> Result<Point, Error> {
        self.runs += 1;
        let (v, tip) = (self.precrash)(v0)?;
        Ok(Point {
            v0,
            f: v - self.scenario.impact_speed,
            tip,
        })
    }

    fn done(&self, p: Point) -> Resolved {
        Resolved {
            v0: p.v0,
            barrier_distance: p.tip,
            impact_speed: self.scenario.impact_speed + p.f,
            iterations: self.runs,
        }
    }

    /// A deceleration of 1.5 g over the whole phase: above the root.
    fn ceiling(&self) -> f64 {
        self.scenario.impact_speed + 1.5 * 9.81 * self.scenario.precrash_time
    }

    /// The error of a search that reached `top` below the root, at `p`.
    fn no_root(&self, first: &Point, p: &Point) -> Error {
        let (scenario, v0_max, target) = (self.scenario, self.v0_max, self.scenario.impact_speed);
        let ceiling = self.ceiling();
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
    }

    /// From `first` (below the root): secant steps up to `top`, kept inside the bracket once
    /// there is one (a step that leaves it, or does not halve the error, is a bisection).
    fn secant(&mut self, first: Point, top: f64) -> Result<Resolved, Error> {
        let target = self.scenario.impact_speed;
        let (mut lo, mut hi) = (first, None::<Point>);
        // Start faster by the speed the phase took away.
        let (mut prev, mut cur) = (first, self.point((target - first.f).min(top))?);
        loop {
            if cur.f.abs() <= SPEED_TOLERANCE {
                return Ok(self.done(cur));
            }
            if cur.f < 0.0 {
                lo = cur;
            } else {
                hi = Some(cur);
            }
            let Some(h) = hi else {
                if cur.v0 >= top {
                    return Err(self.no_root(&first, &cur));
                }
                // Still below the root: a secant step (at least the speed still missing), up to
                // the ceiling.
                let slope = (cur.f - prev.f) / (cur.v0 - prev.v0);
                let mut c = cur.v0 - cur.f / slope;
                if !(slope > 0.0 && c.is_finite()) {
                    c = cur.v0 - cur.f;
                }
                (prev, cur) = (cur, self.point(c.min(top))?);
                continue;
            };
            if h.v0 - lo.v0 < BRACKET_WIDTH {
                let best = if lo.f.abs() <= h.f.abs() { lo } else { h };
                return Ok(self.done(best));
            }
            if self.runs >= 100 {
                return Err(Error::new(format!(
                    "scenario {}: the initial-speed search did not converge",
                    self.scenario.id
                )));
            }
            let mut c = cur.v0 - cur.f * (cur.v0 - prev.v0) / (cur.f - prev.f);
            if !(c > lo.v0 && c < h.v0) || cur.f.abs() > 0.5 * prev.f.abs() {
                c = 0.5 * (lo.v0 + h.v0);
            }
            (prev, cur) = (cur, self.point(c)?);
        }
    }
}

/// One run of the search: the initial speed, the speed's miss and the rail-tip travel.
#[derive(Clone, Copy, Debug)]
struct Point {
    v0: f64,
    f: f64,
    tip: f64,
}
