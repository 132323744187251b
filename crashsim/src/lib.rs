//! `crashsim`: the co-simulation master of the crash FMUs.
//!
//! It loads FMUs only through the FMI 2.0 API (the `fmi` crate's importer), reads the wiring from
//! an SSP 1.0 System Structure Description, checks every connection, steps the FMUs with a fixed
//! communication step in a documented Gauss-Seidel order and streams the results to CSV.

pub mod batch;
pub mod cosim;
pub mod fmu;
pub mod isolate;
pub mod logging;
pub mod outdir;
pub mod plan;
pub mod scenario;
pub mod ssd;
pub mod study;
pub mod sweep;
pub mod unit;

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
