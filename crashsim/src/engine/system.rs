//! The algorithm one communication step at a time, for a caller that owns the time loop (an FMU
//! that holds the system, `fmu-crash`): the same set-up, initialization and steps as
//! [`super::run`], driven from outside.

use super::coupled::Coupled;
use super::grid::Settings;
use super::plan::{Overrides, Plan};
use super::unit::Units;
use crate::Error;
use std::sync::Arc;

/// A running system that owns its plan: stepping from `t_k = start + k·h` with `h` gives what
/// [`super::run`] gives at the same points.
pub struct System {
    plan: Arc<Plan>,
    coupled: Coupled,
}

/// What [`System::save`] keeps: each unit's state and the outputs the system exchanges.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedSystem {
    pub units: Vec<Vec<u8>>,
    pub prev: Vec<f64>,
    pub curr: Vec<f64>,
}

impl System {
    /// Instantiates the units `units` makes, sets the experiment (`start`, `stop` if known), the
    /// SSD's bindings and `overrides`, and enters initialization mode. `settings.stop` is not
    /// used.
    pub fn new(
        plan: Arc<Plan>,
        overrides: &Overrides,
        settings: Settings,
        stop: Option<f64>,
        units: &mut dyn Units,
    ) -> Result<System, Error> {
        if !(settings.step > 0.0 && settings.step.is_finite()) {
            return Err(Error::new(format!(
                "communication step = {} must be > 0",
                settings.step
            )));
        }
        let made = super::set_up(&plan, overrides, settings.start, stop, units)?;
        let coupled = Coupled::new(&plan, made, &settings);
        Ok(System { plan, coupled })
    }

    /// The plan the system runs.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// Propagates the initial values and leaves initialization mode (as [`super::run`] does).
    pub fn initialize(&mut self, start: f64) -> Result<(), Error> {
        self.coupled.initialize(&self.plan, start)
    }

    /// One communication step from `t` of length `h`.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.coupled.step(&self.plan, t, h)
    }

    /// Every output, newest values, in [`Plan::columns`] order.
    pub fn outputs(&self) -> &[f64] {
        &self.coupled.curr
    }

    /// `fmi2Terminate` on every unit.
    pub fn terminate(&mut self) -> Result<(), Error> {
        self.coupled.terminate()
    }

    /// Every unit's state and the exchanged outputs, to go back to with [`System::restore`].
    pub fn save(&mut self) -> Result<SavedSystem, Error> {
        let mut units = Vec::with_capacity(self.coupled.units.len());
        for (u, name) in self.coupled.units.iter_mut().zip(&self.plan.names) {
            units.push(
                u.serialize_state()
                    .map_err(|e| Error::new(format!("{name}: {e}")))?,
            );
        }
        Ok(SavedSystem {
            units,
            prev: self.coupled.prev.clone(),
            curr: self.coupled.curr.clone(),
        })
    }

    /// Goes back to a state [`System::save`] gave (of a system of the same plan).
    pub fn restore(&mut self, saved: &SavedSystem) -> Result<(), Error> {
        let c = &mut self.coupled;
        if saved.units.len() != c.units.len()
            || saved.prev.len() != c.prev.len()
            || saved.curr.len() != c.curr.len()
        {
            return Err(Error::new(
                "the saved state is of another system (its sizes differ)",
            ));
        }
        for ((u, s), name) in c.units.iter_mut().zip(&saved.units).zip(&self.plan.names) {
            u.deserialize_state(s)
                .map_err(|e| Error::new(format!("{name}: {e}")))?;
        }
        c.prev.copy_from_slice(&saved.prev);
        c.curr.copy_from_slice(&saved.curr);
        Ok(())
    }
}
