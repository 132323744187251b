//! vehicle FMU.
pub mod physics;
