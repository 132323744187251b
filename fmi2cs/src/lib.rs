//! One FMI 2.0 Co-Simulation C-ABI layer for every FMU of the project.
//!
//! A model is plain Rust behind the small [`Model`] trait: it declares each of its variables
//! once, as a field of a struct deriving [`Variables`] (see [`declare`]), builds itself from
//! parameter and input values, advances with
//! [`Model::step`] and writes its outputs. The layer does everything FMI: the exported `fmi2*`
//! functions ([`export_fmu!`]), the state machine, value-reference and range checks, logging,
//! panic containment, FMU state get/set/serialize, and the modelDescription.xml ([`xml`]).
//!
//! Nothing here allocates or formats in the `fmi2DoStep` path unless a message is logged.

// The derive's generated code names `::fmi2cs`, which must resolve inside this crate too.
extern crate self as fmi2cs;

pub mod context;
pub mod declare;
pub mod ffi;
pub mod fmi3;
pub mod instance;
pub mod types;
pub mod vars;
pub mod xml;

pub use declare::Variables;
pub use instance::Instance;
pub use vars::{Causality, Initial, VarType, Variability, Variable};

/// [`export_fmu!`] (exported at the crate root, as every `#[macro_export]` macro).
mod export;

use serde::{de::DeserializeOwned, Serialize};

/// An FMI value reference.
pub type ValueRef = u32;

/// Static facts about a model, written into the modelDescription.xml.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (the shared library is `<identifier>.so`).
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    /// `DefaultExperiment`: start, stop and communication step (s).
    pub default_start: f64,
    pub default_stop: f64,
    pub default_step: f64,
    /// `canInterpolateInputs`: the model uses first-order input derivatives.
    pub can_interpolate_inputs: bool,
    /// FMI 3.0's `fixedInternalStepSize`: the name of the parameter whose start value is the
    /// model's fixed internal step (a sampled controller's period), which the FMI 3.0 edition
    /// declares; `None` for a model without one. (FMI 2.0 has no such attribute.)
    pub fixed_internal_step: Option<&'static str>,
}

impl ModelInfo {
    /// The model `identifier` (its `modelIdentifier` and `modelName`) with its `description`, and
    /// what every model of the project shares: the project as author, the workspace's version
    /// (every crate has `version.workspace = true`), the default experiment 0 to 2 s with a
    /// communication step of 1 ms, and no input interpolation. A model that differs says so
    /// with struct update syntax:
    /// `ModelInfo { can_interpolate_inputs: true, ..ModelInfo::new("occupant", "...") }`.
    pub const fn new(identifier: &'static str, description: &'static str) -> ModelInfo {
        ModelInfo {
            model_identifier: identifier,
            model_name: identifier,
            description,
            author: "crash co-simulation FMUs project",
            version: env!("CARGO_PKG_VERSION"),
            default_start: 0.0,
            default_stop: 2.0,
            default_step: 1e-3,
            can_interpolate_inputs: false,
            fixed_internal_step: None,
        }
    }
}

/// The values a model sees: parameters, inputs (with their first derivatives) and outputs, all
/// indexed by value reference. Integers and Booleans are kept exactly in `f64`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Io {
    values: Vec<f64>,
    /// First time derivative of each input, as set by `fmi2SetRealInputDerivatives` (0 = hold).
    derivatives: Vec<f64>,
}

impl Io {
    /// All start values of a table (0 where the table gives none).
    pub fn from_table(table: &[Variable]) -> Self {
        Io {
            values: table.iter().map(|v| v.start.unwrap_or(0.0)).collect(),
            derivatives: vec![0.0; table.len()],
        }
    }

    /// A Real (or any) value.
    #[inline]
    pub fn real(&self, vr: impl Into<ValueRef>) -> f64 {
        self.values[vr.into() as usize]
    }

    /// An Integer value.
    #[inline]
    pub fn integer(&self, vr: impl Into<ValueRef>) -> i32 {
        self.values[vr.into() as usize] as i32
    }

    /// A Boolean value.
    #[inline]
    pub fn boolean(&self, vr: impl Into<ValueRef>) -> bool {
        self.values[vr.into() as usize] != 0.0
    }

    /// The first time derivative of an input (0 when the master gave none).
    #[inline]
    pub fn derivative(&self, vr: impl Into<ValueRef>) -> f64 {
        self.derivatives[vr.into() as usize]
    }

    /// Writes a Real output.
    #[inline]
    pub fn set_real(&mut self, vr: impl Into<ValueRef>, value: f64) {
        self.values[vr.into() as usize] = value;
    }

    /// Writes an Integer output.
    #[inline]
    pub fn set_integer(&mut self, vr: impl Into<ValueRef>, value: i32) {
        self.values[vr.into() as usize] = value as f64;
    }

    /// Writes a Boolean output.
    #[inline]
    pub fn set_boolean(&mut self, vr: impl Into<ValueRef>, value: bool) {
        self.values[vr.into() as usize] = if value { 1.0 } else { 0.0 };
    }

    pub(crate) fn raw(&self, vr: usize) -> f64 {
        self.values[vr]
    }

    pub(crate) fn set_raw(&mut self, vr: usize, value: f64) {
        self.values[vr] = value;
    }

    /// Sets the first time derivative of an input (what `fmi2SetRealInputDerivatives` does).
    pub fn set_derivative(&mut self, vr: usize, value: f64) {
        self.derivatives[vr] = value;
    }

    pub(crate) fn fits(&self, n: usize) -> bool {
        self.values.len() == n && self.derivatives.len() == n
    }
}

/// A model behind the FMI layer. It knows nothing of C.
///
/// Life cycle: the layer keeps the start values in an [`Io`]; the master sets parameters and
/// inputs; at `fmi2ExitInitializationMode` (and whenever outputs are read during initialization)
/// the layer checks every value against its declared range and calls [`Model::initialize`], then
/// [`Model::outputs`]. Each `fmi2DoStep(t, h)` calls [`Model::step`] with the inputs the master set
/// for time `t`, then [`Model::outputs`].
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// Static facts (identifier, name, default experiment), usually [`ModelInfo::new`].
    const INFO: ModelInfo;
    /// [`Model::INFO`], as a `'static` reference.
    fn info() -> &'static ModelInfo {
        &Self::INFO
    }
    /// The variable table, indexed by value reference (a `#[derive(Variables)]` layout's
    /// `table()`).
    fn variables() -> &'static [Variable];
    /// Builds the model from the parameter and input values at the start time `t0`. Values are
    /// already range-checked; cross-checks that fail return a message naming the variables.
    fn initialize(io: &Io, t0: f64) -> Result<Self, String>;
    /// Advances from `t` to `t + h` (h > 0) with the inputs in `io`.
    fn step(&mut self, io: &Io, t: f64, h: f64) -> Result<(), String>;
    /// Writes every output (and calculated parameter) into `io`.
    fn outputs(&self, io: &mut Io);
    /// Checks a model restored from a serialized FMU state before it is used (for invariants a
    /// corrupted buffer could break, such as a positive sample period).
    fn check_restored(&self) -> Result<(), String> {
        Ok(())
    }
}

/// The FMU's GUID: a hash of its generated modelDescription (without the GUID itself), so it
/// changes exactly when the interface changes.
pub fn guid<M: Model>() -> &'static str {
    xml::guid_of::<M>()
}
