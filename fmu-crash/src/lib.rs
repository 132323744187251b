//! `crash`: the whole crash system as one FMI 2.0 Co-Simulation FMU (`dist/crash.fmu`).
//!
//! The FMU holds the system in its `resources/`: the SSD (`SystemStructure.ssd`, sources
//! `controller.fmu`, `vehicle.fmu`, `occupant.fmu`), its parameter sets and the three component
//! FMUs. At initialization it loads them with `crashsim` (the plan's checks, the refusal rules of
//! `crashsim --controller` for a component FMU that is not the one it was built with), runs the
//! study's initial-speed search if asked ([`crashsim::study::resolve`]), and then steps the
//! system with crashsim's own algorithm ([`crashsim::engine::System`]) at its parameter
//! `communication_step`, whatever step the outer master takes (see [`runtime`]).
//!
//! Variables ([`layout`]): the system parameters (`communication_step`, `search_initial_speed`,
//! `impact_speed`, `precrash_time`), every output of every component as `<component>.<name>`,
//! every parameter of every component as `<component>.<name>` (start: the SSD's binding, else
//! the component's own start).
//!
//! The FMI layer is `fmi2cs`, as for every FMU of the project; what a master of other FMUs needs
//! beyond a plain model (the resource location, the logger, a place that lives as long as the
//! instance) comes from [`fmi2cs::context`]. FMU states are composed of the inner FMUs' states
//! ([`Crash`]).

pub mod layout;
pub mod runtime;
mod uri;

use fmi2cs::{Io, Model, ModelInfo, Variable};
use runtime::{Runtime, Saved};
use serde::{Deserialize, Serialize};

/// The model as the FMI layer keeps it. The system itself (loaded FMUs, instances) lives in the
/// instance's slot ([`fmi2cs::context::with_slot`]), not here: `Live` stands for it. An FMU state
/// is a clone, and cloning the live model captures the system ([`Saved`]: every inner FMU's
/// serialized state and the exchanged values), so that get, set, serialize and deserialize of
/// FMU states are the layer's own; a restored `Saved` goes back into the system at the next
/// step.
#[derive(Debug, Serialize, Deserialize)]
pub enum Crash {
    /// The system in the instance's slot is this model.
    #[serde(skip)]
    Live,
    /// A captured system (an FMU state).
    Saved(Box<Saved>),
    /// A capture that failed, with the reason (an inner FMU cannot save its state): setting it
    /// is refused with that reason.
    Unsaved(String),
}

impl Clone for Crash {
    fn clone(&self) -> Self {
        match self {
            Crash::Saved(s) => Crash::Saved(s.clone()),
            Crash::Unsaved(why) => Crash::Unsaved(why.clone()),
            Crash::Live => match runtime::with_runtime(|rt| rt.save()) {
                Ok(s) => Crash::Saved(Box::new(s)),
                Err(e) => Crash::Unsaved(format!("the FMU state could not be taken: {e}")),
            },
        }
    }
}

impl Model for Crash {
    const INFO: ModelInfo = ModelInfo::new(
        "crash",
        "The whole crash system (controller, vehicle and occupant FMUs in resources/, wired by their SSD) as one FMU, co-simulated inside by crashsim's algorithm at communication_step, with the study's initial-speed search",
    );

    fn variables() -> &'static [Variable] {
        layout::table()
    }

    fn initialize(io: &Io, t0: f64) -> Result<Self, String> {
        runtime::install_logger();
        Runtime::ensure(io, t0, None)?;
        Ok(Crash::Live)
    }

    fn step(&mut self, io: &Io, t: f64, h: f64) -> Result<(), String> {
        if let Crash::Saved(s) = self {
            Runtime::restore(io, s)?;
            *self = Crash::Live;
        }
        match self {
            Crash::Live => runtime::with_runtime(|rt| rt.step(t, h)),
            Crash::Unsaved(why) => Err(why.clone()),
            Crash::Saved(_) => unreachable!("restored above"),
        }
    }

    fn outputs(&self, io: &mut Io) {
        match self {
            Crash::Live => {
                let _ = runtime::with_runtime(|rt| {
                    rt.write_outputs(io);
                    Ok(())
                });
            }
            Crash::Saved(s) => s.write_outputs(io),
            Crash::Unsaved(_) => {}
        }
    }

    fn check_restored(&self) -> Result<(), String> {
        match self {
            Crash::Unsaved(why) => Err(why.clone()),
            Crash::Saved(s) => s.check(),
            Crash::Live => Ok(()),
        }
    }
}

#[cfg(feature = "export")]
fmi2cs::export_fmu!(Crash);
