//! The FMI 3.0 Co-Simulation edition of every FMU, from the same declarations as the FMI 2.0
//! one.
//!
//! The shared library of a model exports the `fmi3*` functions beside the `fmi2*` ones
//! ([`export_fmu!`](crate::export_fmu) emits both sets), so one build serves both editions; only
//! the modelDescription.xml differs ([`xml`]). An instance made by `fmi3InstantiateCoSimulation`
//! is the same [`Instance`](crate::Instance) as one made by `fmi2Instantiate`, with
//! [`Edition::Fmi3`](crate::instance::Edition): the model, its values, the range and NaN checks,
//! FMU states, logging and panic containment are shared; what FMI 3.0 says differently is here:
//!
//! - the types ([`types`]: `fmi3Boolean` is a one-byte C `bool`), the logger (`logMessage`, no
//!   instance name, `#` escaped), the `instantiationToken` ([`instantiation_token`]);
//! - the state machine's calls ([`instance`]): `fmi3EnterInitializationMode` takes the
//!   experiment (tolerance, start and stop time), `fmi3DoStep` reports `eventHandlingNeeded`,
//!   `terminateSimulation` and `earlyReturn` (always false) and `lastSuccessfulTime`; the FMU
//!   has no Event Mode, no clocks, no structural parameters, no intermediate update, so every
//!   call that needs them is refused with a logged reason, as are Model Exchange and Scheduled
//!   Execution;
//! - the independent variable `time` ([`TIME`]), which FMI 3.0 requires every FMU to declare: it
//!   takes the value reference after the last variable of the table (so every other variable
//!   keeps its FMI 2.0 value reference), reads as the instance's time and cannot be set;
//! - input derivatives: FMI 3.0 Co-Simulation has no `fmi2SetRealInputDerivatives`, so a model
//!   that interpolates inputs (`canInterpolateInputs`) declares one more input `der(u)` for each
//!   continuous Real input `u` ([`derivatives`]); left at its start 0, `u` is held over a step.

/// `__export_fmi3!` (exported at the crate root, as every `#[macro_export]` macro).
mod derivatives;
mod export;
pub mod ffi;
pub mod instance;
pub mod types;
pub mod xml;

#[cfg(test)]
mod tests;

use crate::vars::{Causality, VarType, Variability, Variable};
use crate::{Model, ValueRef};

pub use derivatives::{input_derivative, input_derivatives, InputDerivative};

/// The independent variable of the FMI 3.0 edition, at value reference [`time_vr`].
pub const TIME: Variable = Variable {
    name: "time",
    ty: VarType::Real,
    causality: Causality::Independent,
    variability: Variability::Continuous,
    initial: None,
    start: None,
    min: None,
    max: None,
    unit: Some("s"),
    description: "Simulation time (the independent variable)",
};

/// The value reference of `time` in the FMI 3.0 edition of `M`: the one after the table's last.
pub fn time_vr<M: Model>() -> ValueRef {
    M::variables().len() as ValueRef
}

/// The FMU's FMI 3.0 `instantiationToken`: a hash of its FMI 3.0 modelDescription (without
/// the token), written as a GUID, so it changes exactly when that interface changes.
pub fn instantiation_token<M: Model>() -> &'static str {
    xml::token_of::<M>()
}
