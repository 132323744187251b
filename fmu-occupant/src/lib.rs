//! occupant FMU.
pub mod physics;
