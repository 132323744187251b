//! Processes and folders: the commands that run many scenarios (`crashsim study`, `crashsim
//! sweep`) over one worker pool ([`pool`], [`worker`], [`child`], [`trace`]), into result
//! folders that are complete or absent ([`outdir`]), stopped cleanly by a signal ([`signals`]),
//! on the system `--ssp` and `--controller` give ([`system`]).

pub mod child;
pub mod outdir;
pub mod pool;
pub mod signals;
pub mod study;
pub mod sweep;
pub mod system;
pub mod trace;
pub mod worker;
