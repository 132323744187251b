//! `crashsim`: the co-simulation master of the crash FMUs.
//!
//! It loads FMUs only through the FMI 2.0 API (the `fmi` crate's importer), reads the wiring from
//! an SSP 1.0 System Structure Description, checks every connection, steps the FMUs with a fixed
//! communication step in a documented Gauss-Seidel order and streams the results to CSV.
//!
//! Three floors, each knowing only those below it:
//!
//! - [`engine`]: FMI 2.0 and SSP, no scenario: the SSD reader, FMU loading, the plan, the
//!   [`engine::Units`] seam and the algorithm ([`engine::run`], [`engine::System`]).
//! - [`study`]: the paper's study over the engine: scenarios, the initial-speed search, peaks,
//!   the criteria run and the summary, with one entry, [`study::run`].
//! - `runs` (feature `cli`): processes and folders: one worker pool for the study and the sweep,
//!   result folders, signals, the sweep's spec and table, the commands of `crashsim`.

pub mod engine;
#[cfg(feature = "cli")]
pub mod runs;
pub mod study;

/// An error with a message that says what failed and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Error(pub String);

impl Error {
    pub fn new(msg: impl Into<String>) -> Self {
        Error(msg.into())
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error(e.to_string())
    }
}
