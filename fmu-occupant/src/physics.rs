//! Placeholder, written by the physics work.
