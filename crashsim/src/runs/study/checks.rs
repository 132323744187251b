//! What a study checks before anything is written: every scenario against the system, the size
//! of its results against the limit and the free space, and whether the controller takes the
//! scenarios' cases.

use crate::engine::Plan;
use crate::study::{self, Scenario};
use crate::Error;
use std::path::Path;

/// Largest estimated size of a study's CSV files without `--force`, bytes (2 GB: the paper's
/// study at `--step 1e-5` writes 1.1 GB and runs, at `--step 1e-6` 11 GB and is refused).
pub const OUTPUT_LIMIT: f64 = 2e9;

/// Bytes per value of a results CSV, for the estimate: the mean over the paper's study (16.0:
/// the shortest round-trip text of an `f64`, and its separator).
const BYTES_PER_VALUE: f64 = 16.0;

/// Checks every scenario against the system before any run: the ids are unique, and each
/// scenario's fields and parameters (component, variable, causality, type and the FMU's
/// range) are valid, so that a typo in one scenario is refused before another starts.
pub fn scenarios(plan: &Plan, list: &[Scenario]) -> Result<(), Error> {
    // Each scenario writes <id>.csv and <id>.ssv.
    study::scenario::check_unique_ids(list)?;
    for sc in list {
        sc.validate()?;
        for o in study::overrides(plan, sc, sc.impact_speed, 0.0)? {
            plan.target(&o)
                .map_err(|e| Error::new(format!("scenario {}: parameters: {e}", sc.id)))?;
        }
    }
    Ok(())
}

/// Estimated size of the CSV files of `list` (every communication point of every full run,
/// `columns` values per row with the time), bytes.
pub fn estimated_csv_bytes(list: &[Scenario], columns: usize) -> f64 {
    list.iter()
        .map(|s| (study::full_run_settings(s).steps() + 1) as f64)
        .sum::<f64>()
        * (columns + 1) as f64
        * BYTES_PER_VALUE
}

/// Free bytes (for an unprivileged user) of the file system that holds `path`, or of the
/// nearest folder above it that exists; `None` if unknown.
pub fn free_bytes(path: &Path) -> Option<u64> {
    use std::os::unix::ffi::OsStrExt;
    let abs = std::path::absolute(path).ok()?;
    let dir = abs.ancestors().find(|p| p.is_dir())?;
    let c = std::ffi::CString::new(dir.as_os_str().as_bytes()).ok()?;
    let mut st: libc::statvfs = unsafe { std::mem::zeroed() };
    // SAFETY: `c` is a NUL-terminated path, `st` a statvfs the call fills.
    if unsafe { libc::statvfs(c.as_ptr(), &mut st) } != 0 {
        return None;
    }
    Some(st.f_bavail as u64 * st.f_frsize as u64)
}

/// Refuses a study whose CSV files would be above [`OUTPUT_LIMIT`] or the free space where
/// they go, unless `force`.
pub fn size(plan: &Plan, list: &[Scenario], out: &Path, force: bool) -> Result<(), Error> {
    let estimate = estimated_csv_bytes(list, plan.columns().len());
    if estimate > OUTPUT_LIMIT && !force {
        return Err(Error::new(format!(
            "the CSV files of these {} scenarios would take about {:.1} GB, above the limit of {:.0} GB (a smaller --step or shorter scenarios write more rows): give --force to run anyway",
            list.len(),
            estimate / 1e9,
            OUTPUT_LIMIT / 1e9
        )));
    }
    if let Some(free) = free_bytes(out) {
        if estimate > free as f64 && !force {
            return Err(Error::new(format!(
                "the CSV files of these {} scenarios would take about {:.2} GB, more than the {:.2} GB free where {} is: give --force to run anyway",
                list.len(),
                estimate / 1e9,
                free as f64 / 1e9,
                out.display()
            )));
        }
    }
    Ok(())
}

/// The warning for a controller without a `case` parameter, naming the cases it cannot apply.
pub fn case_warning(plan: &Plan, list: &[Scenario]) -> Result<Option<String>, Error> {
    if study::case_reaches_controller(plan)? {
        return Ok(None);
    }
    let mut cases: Vec<i32> = list.iter().map(|s| s.case).collect();
    cases.sort_unstable();
    cases.dedup();
    let cases: Vec<String> = cases.iter().map(i32::to_string).collect();
    let c = plan.component("controller")?;
    Ok(Some(format!(
        "warning: the controller {} has no parameter `case`: case {} cannot be applied; it runs its own control law in every scenario (summary.json: \"case_applied\": false)",
        plan.fmus[c].path.display(),
        cases.join(", ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_bytes_is_that_of_the_nearest_existing_folder() {
        let d = tempfile::tempdir().unwrap();
        let here = free_bytes(d.path()).expect("statvfs of a folder");
        assert!(here > 0);
        let below = free_bytes(&d.path().join("not/yet/made")).expect("of the folder above");
        // The same file system: the same order of magnitude (other writers may run).
        assert!(below / 2 < here && here / 2 < below, "{here} {below}");
    }

    #[test]
    fn the_estimate_counts_every_row_and_column() {
        let list = study::scenario::paper();
        // 401 + 5 · 1901 rows of 69 values (the time and 68 outputs) at 16 bytes.
        let rows = 401.0 + 5.0 * 1901.0;
        assert_eq!(estimated_csv_bytes(&list, 68), rows * 69.0 * 16.0);
    }
}
