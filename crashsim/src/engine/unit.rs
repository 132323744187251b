//! What the co-simulation algorithm ([`super::run`]) drives: a [`Unit`], one component of a
//! run, with the FMI 2.0 Co-Simulation calls the algorithm makes and nothing else, and the one
//! seam that makes them, [`Units`].
//!
//! An FMU instance through the C ABI ([`super::Instance`], made by [`Fmus`]) is one; a model
//! called in-process (the monolithic benchmark, `bench::mono`) is another; an instance that
//! records each call for the study's worker processes is a third. All run under the same
//! [`super::run`], so they get the same calls with the same values in the same order.
//!
//! Value references, types and conventions are those of FMI 2.0: Integers are `i32`, Booleans
//! `fmi2Boolean` (`i32`, 0 = false), input derivatives come with their orders.

use super::instance::Instance;
use super::instance3::Instance3;
use super::md::FmiVersion;
use super::plan::Plan;
use crate::Error;
use std::sync::Arc;

/// One component of a run, from instantiation (done by whoever makes the unit) to
/// termination. The algorithm calls, in this order: [`Unit::setup_experiment`], the parameter
/// setters, [`Unit::enter_initialization_mode`], setters and getters, then
/// [`Unit::exit_initialization_mode`], then per communication step the setters,
/// [`Unit::do_step`] and the getters, and last [`Unit::terminate`].
pub trait Unit {
    /// `fmi2SetupExperiment` without tolerance.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error>;
    /// The unit's state as bytes (`fmi2GetFMUstate` and `fmi2SerializeFMUstate`), for a master
    /// that keeps states apart from the unit ([`super::System::save`]); a unit that cannot
    /// says so.
    fn serialize_state(&mut self) -> Result<Vec<u8>, Error> {
        Err(Error::new("this unit cannot serialize its state"))
    }
    /// Sets the state [`Unit::serialize_state`] gave.
    fn deserialize_state(&mut self, _state: &[u8]) -> Result<(), Error> {
        Err(Error::new("this unit cannot deserialize a state"))
    }
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<(), Error>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Result<(), Error>;
    /// `fmi2SetReal`.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error>;
    /// `fmi2SetInteger`.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error>;
    /// `fmi2SetBoolean`.
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error>;
    /// `fmi2SetRealInputDerivatives`.
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error>;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error>;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error>;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error>;
    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error>;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), Error>;
    /// `fmi2GetFMUstate` into the unit's one saved state; `Ok(false)` if the unit cannot (the
    /// default). Once a state is saved, the unit's steps may be undone
    /// (`noSetFMUStatePriorToCurrentPoint = false`).
    fn save_state(&mut self) -> Result<bool, Error> {
        Ok(false)
    }
    /// `fmi2SetFMUstate` of the state [`Unit::save_state`] saved.
    fn restore_state(&mut self) -> Result<(), Error> {
        Err(Error::new("this unit keeps no FMU state"))
    }
}

/// Makes the units of a run: the unit of component `i` of `plan` (the system's, or a plan
/// [`Plan::restricted`] to some of its components), freshly instantiated. The one seam between
/// the algorithm and what it drives.
pub trait Units {
    fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, Error>;
}

/// The plan's FMUs, instantiated through the C ABI under their component names, each through
/// the API of its FMI version.
pub struct Fmus;

impl Units for Fmus {
    fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, Error> {
        let fmu = Arc::clone(&plan.fmus[i]);
        Ok(match fmu.fmi_version {
            FmiVersion::V2 => Box::new(Instance::new(fmu, &plan.names[i], false)?),
            FmiVersion::V3 => Box::new(Instance3::new(fmu, &plan.names[i], false)?),
        })
    }
}

/// The [`Unit`] methods that a wrapper passes on one to one, written once: each expands to
/// `$via!(self, Call, method(arguments))`, where `Call` is the method's
/// `Call` variant name of the worker processes' call record (a trace records it). `setup_experiment`,
/// `do_step` and the FMU-state calls are left to each impl.
#[macro_export]
macro_rules! unit_calls {
    ($via:ident) => {
        fn enter_initialization_mode(&mut self) -> Result<(), $crate::Error> {
            $via!(self, EnterInitializationMode, enter_initialization_mode())
        }
        fn exit_initialization_mode(&mut self) -> Result<(), $crate::Error> {
            $via!(self, ExitInitializationMode, exit_initialization_mode())
        }
        fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), $crate::Error> {
            $via!(self, SetReal, set_real(vrs, values))
        }
        fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), $crate::Error> {
            $via!(self, SetInteger, set_integer(vrs, values))
        }
        fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), $crate::Error> {
            $via!(self, SetBoolean, set_boolean(vrs, values))
        }
        fn set_real_input_derivatives(
            &mut self,
            vrs: &[u32],
            orders: &[i32],
            values: &[f64],
        ) -> Result<(), $crate::Error> {
            $via!(
                self,
                SetRealInputDerivatives,
                set_real_input_derivatives(vrs, orders, values)
            )
        }
        fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), $crate::Error> {
            $via!(self, GetReal, get_real(vrs, values))
        }
        fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), $crate::Error> {
            $via!(self, GetInteger, get_integer(vrs, values))
        }
        fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), $crate::Error> {
            $via!(self, GetBoolean, get_boolean(vrs, values))
        }
        fn terminate(&mut self) -> Result<(), $crate::Error> {
            $via!(self, Terminate, terminate())
        }
    };
}

/// An instance's own method of the same name.
macro_rules! instance_call {
    ($unit:ident, $call:ident, $method:ident($($arg:ident),*)) => {
        Instance::$method($unit, $($arg),*)
    };
}

/// An FMU instance is a unit: each call is the FMI call of the same name, through the C ABI.
impl Unit for Instance {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        Instance::setup_experiment(self, start, stop)
    }
    fn serialize_state(&mut self) -> Result<Vec<u8>, Error> {
        Instance::serialize_state(self)
    }
    fn deserialize_state(&mut self, state: &[u8]) -> Result<(), Error> {
        Instance::deserialize_state(self, state)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        Instance::do_step(self, t, h)
    }
    fn save_state(&mut self) -> Result<bool, Error> {
        Instance::save_state(self)
    }
    fn restore_state(&mut self) -> Result<(), Error> {
        Instance::restore_state(self)
    }
    unit_calls!(instance_call);
}
