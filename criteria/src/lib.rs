//! `criteria`: injury criteria of crash signals, computed the way the standards prescribe, and
//! the ISO-MME 1.6 (ISO/TS 13499) export of the channels.
//!
//! * [`filter`]: SAE J211-1 / ISO 6487 channel frequency classes (CFC 1000, 600, 180, 60), the
//!   4-pole phaseless Butterworth filter (a 2-pole filter with the J211 pre-warped coefficients,
//!   run forward and backward);
//! * [`hic`]: HIC15 and HIC36 with their windows, the exact maximum over all windows of the
//!   sampled signal taken as piecewise-linear;
//! * [`clip`]: the 3 ms clip (highest level exceeded for 3 ms, cumulative and continuous);
//! * [`nij`]: the neck injury criterion Nij over its four modes (Hybrid III 50th intercepts);
//! * [`olc`]: the occupant load criterion from the vehicle's velocity;
//! * [`risk`]: the NHTSA risk curves for HIC15 (AIS 2+, AIS 3+) and Nij (AIS 3+);
//! * [`report`]: every criterion of a run from its channels, as JSON, and its ISO-MME channels;
//! * [`summary`]: the criteria of several runs as a Markdown table, and their findings;
//! * [`csv`]: reads a run's CSV (a `time` column and named columns);
//! * [`isomme`]: writes the channels as an ISO-MME 1.6 data set.
//!
//! The crate depends on nothing of the FMUs: it works on sampled signals (time in s, SI units).
//! Every function checks its input and returns an [`Error`] naming the quantity, its value and
//! the allowed range.

pub mod clip;
pub mod csv;
pub mod filter;
pub mod hic;
pub mod isomme;
pub mod nij;
pub mod olc;
pub mod report;
pub mod risk;
mod signal;
pub mod summary;
pub mod text;

pub use signal::Error;

/// Standard acceleration of gravity g_n (ISO 80000-3), m/s²: the criteria's "g".
pub const G0: f64 = 9.80665;
