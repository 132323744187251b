//! Loading the system a command runs: the SSP, with `--controller` in place of its controller.

use crate::engine::{ssd::System, Plan};
use crate::Error;
use std::path::Path;

/// Reads the system at `ssp` (an `.ssp` archive or a folder holding `SystemStructure.ssd`),
/// puts `controller` (an FMU) in place of its component `controller` if given, loads every FMU
/// and checks the system against them.
pub fn load(ssp: &Path, controller: Option<&Path>) -> Result<(System, Plan), Error> {
    let mut system = System::read(ssp)?;
    if let Some(c) = controller {
        system.replace_fmu("controller", c)?;
    }
    let plan = Plan::new(&system)?;
    Ok((system, plan))
}
