//! Benchmarks of the FMUs and the study: the measurement core ([`stats`]), the monolithic
//! in-process master that is the floor of the co-simulation ([`mono`]), a counting global
//! allocator ([`alloc`]) so that the bench and the tests can see heap allocations per call, and
//! an instance driven through the FMI layer's C functions in-process ([`in_process`]).

pub mod alloc;
pub mod in_process;
pub mod mono;
pub mod stats;

use crashsim::engine::{ssd::System, Plan};
use crashsim::Error;
use std::path::PathBuf;

/// Every binary and test of this crate counts allocations (per thread, see [`alloc`]).
#[global_allocator]
static GLOBAL: alloc::Counting = alloc::Counting;

/// The workspace root (the folder holding `dist/` and `target/`).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("bench/ has a parent")
        .to_path_buf()
}

/// The packaged study system (`dist/crash.ssp`) and its plan (FMUs loaded through the C ABI).
pub fn load_study() -> Result<(System, Plan), Error> {
    let ssp = root().join("dist/crash.ssp");
    if !ssp.is_file() {
        return Err(Error::new(format!(
            "{} is missing: run ./build.sh first",
            ssp.display()
        )));
    }
    let system = System::read(&ssp)?;
    let plan = Plan::new(&system)?;
    Ok((system, plan))
}
