//! The engine: FMI 2.0 and SSP, and no scenario. It reads a system ([`ssd`]), loads and checks
//! its FMUs against the connections ([`Plan`]), and runs the co-simulation algorithm: fixed
//! communication step, Gauss-Seidel.
//!
//! Components are stepped in the order they appear in the system (the study's SSD lists
//! controller, vehicle, occupant). In each communication step from `t` to `t + h`:
//!
//! 1. every input of a component is set from the output it is connected to: the value at `t` if
//!    that output's component has not yet stepped in this round, else its newest value;
//! 2. an input of a component that can interpolate inputs (`canInterpolateInputs`) whose source
//!    has already stepped gets the value at `t` and, with `fmi2SetRealInputDerivatives`, the
//!    first derivative `(y(t + h) − y(t)) / h`, so it sees the source's motion over the step;
//! 3. the component is stepped with `fmi2DoStep(t, h)` and its outputs are read.
//!
//! Communication points are `t_k = t_start + k·h` (computed, never accumulated), so the same
//! inputs give bit-identical results.
//!
//! Initialization follows the same order: parameters are set, then every component enters
//! initialization mode; outputs are propagated through the connections twice in component
//! order (so that outputs that depend on inputs settle), and initialization mode is left.

//! The algorithm is written once, over [`Unit`]s made by one seam, [`Units`] ([`Fmus`]: the
//! plan's FMUs through the C ABI). [`run`] is the one entry of a run from start to stop;
//! [`System`] is the same algorithm one step at a time, for a caller that owns the time loop.
//! The engine knows nothing of the study (`crate::study`) or of processes (`crate::runs`).

mod checks;
mod coupled;
mod fmu;
mod grid;
mod instance;
mod instance3;
pub mod logging;
pub mod md;
mod plan;
pub mod ssd;
mod system;
mod unit;

pub use fmu::Fmu;
pub use grid::{Refine, Settings};
pub use instance::Instance;
pub use instance3::Instance3;
pub use md::{FmiVersion, Ty, Var};
pub use plan::{Link, Override, Overrides, Plan};
pub use ssd::Value;
pub use system::{SavedSystem, System};
pub use unit::{Fmus, Unit, Units};

use crate::Error;
use coupled::Coupled;
use grid::Grid;

/// Receives the communication points of a run: the time and every output ([`Plan::columns`]
/// order); an error stops the run.
pub type Rows<'a> = dyn FnMut(f64, &[f64]) -> Result<(), Error> + 'a;

/// Whether, and how, a run steps finer from a time on.
pub enum Refinement<'a, 'b> {
    /// Every step is `settings.step` long.
    None,
    /// The run is the same as without up to `from` (a communication point), then steps
    /// `step` long.
    Instead(Refine),
    /// The plain run to its stop, and then the run from `from` on once more with the finer
    /// step, from the units' states at `from` (`fmi2GetFMUstate` there, `fmi2SetFMUstate` after
    /// the plain run): the run's rows receive the plain run, these rows the branch, bit-identical
    /// to the points of [`Refinement::Instead`] from `from` on (the state of a run at a
    /// communication point is the units' states and the last outputs read).
    Branch(Refine, &'a mut Rows<'b>),
}

/// How a run went: a [`Refinement::Branch`] run gives [`Ran::WithoutBranch`], without
/// calling the branch's rows, if a unit cannot save its state (the caller then makes the
/// run with [`Refinement::Instead`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ran {
    Complete,
    WithoutBranch,
}

/// Runs the system from `settings.start` to `settings.stop` with the units `units` makes (one
/// per component of the plan, whose variables they have: the plan's value references address
/// them), `refinement` as it says. `sink` receives every communication point of the run.
pub fn run(
    plan: &Plan,
    overrides: &Overrides,
    settings: Settings,
    refinement: Refinement,
    units: &mut dyn Units,
    sink: &mut Rows,
) -> Result<Ran, Error> {
    let (grid, branch, mut branch_rows) = match refinement {
        Refinement::None => (Grid::new(&settings, None)?, None, None),
        Refinement::Instead(r) => (Grid::new(&settings, Some(r))?, None, None),
        Refinement::Branch(r, rows) => (
            Grid::new(&settings, None)?,
            Some(Grid::new(&settings, Some(r))?),
            Some(rows),
        ),
    };
    // With a branch, the FMUs are told the later of the two runs' stop times.
    let stop = branch.map_or(grid.stop, |b| grid.stop.max(b.stop));
    let made = set_up(plan, overrides, grid.start, Some(stop), units)?;
    let mut system = Coupled::new(plan, made, &settings);
    system.initialize(plan, grid.start)?;
    sink(grid.start, &system.curr)?;
    // Where the branch starts (never, without one).
    let ks = branch.map_or(u64::MAX, |b| b.ks);
    let mut saved = None;
    for k in 0..grid.steps {
        if k == ks {
            saved = system.save(grid.time(k))?;
        }
        system.step(plan, grid.time(k), grid.step(k))?;
        sink(grid.time(k + 1), &system.curr)?;
    }
    let ran = match (branch, branch_rows.as_mut()) {
        (Some(fine), Some(rows)) => match saved {
            Some(row) => {
                system.restore(row, fine.time(ks))?;
                rows(fine.time(ks), &system.curr)?;
                for k in ks..fine.steps {
                    system.step(plan, fine.time(k), fine.step(k))?;
                    rows(fine.time(k + 1), &system.curr)?;
                }
                Ran::Complete
            }
            None => Ran::WithoutBranch,
        },
        _ => Ran::Complete,
    };
    system.terminate()?;
    Ok(ran)
}

/// Instantiates every unit, sets up the experiment and the SSD's parameter bindings, then the
/// run's overrides, and enters initialization mode.
fn set_up(
    plan: &Plan,
    overrides: &Overrides,
    start: f64,
    stop: Option<f64>,
    units: &mut dyn Units,
) -> Result<Vec<Box<dyn Unit>>, Error> {
    let mut made = Vec::with_capacity(plan.fmus.len());
    for (i, bindings) in plan.parameters.iter().enumerate() {
        let mut unit = units.make(plan, i)?;
        unit.setup_experiment(start, stop)?;
        for (name, value) in bindings {
            let v = plan.fmus[i].var(name).expect("a checked binding");
            set_value(unit.as_mut(), v, value)?;
        }
        made.push(unit);
    }
    for o in overrides {
        let (i, v) = plan.target(o)?;
        set_value(made[i].as_mut(), v, &o.value)?;
    }
    for unit in made.iter_mut() {
        unit.enter_initialization_mode()?;
    }
    Ok(made)
}

fn set_value(unit: &mut dyn Unit, v: &Var, value: &Value) -> Result<(), Error> {
    match value {
        Value::Real(x) => unit.set_real(&[v.vr], &[*x]),
        Value::Integer(x) => unit.set_integer(&[v.vr], &[*x]),
        Value::Boolean(x) => unit.set_boolean(&[v.vr], &[*x as i32]),
    }
}
