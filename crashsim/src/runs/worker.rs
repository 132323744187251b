//! `crashsim sweep-worker`: a worker of the pool ([`super::pool`]) or of a Dask master. It reads
//! job lines on its standard input and writes one answer line per job on its standard output
//! (flushed), until its input ends. It loads the system once, with its first job, after
//! mapping that job's call record, so that a death while loading is told as such.
//!
//! Two kinds of job, each answered by the code of its command: a study scenario (a line with
//! `study`, [`super::study::answer`]) and a sweep run (a line with `key` and `scenario`, as
//! `crashsim sweep SPEC --plan` prints them, [`super::sweep::answer`]). Each job runs on a
//! thread of its own while the FMUs stay loaded: their thread-local memory is released when the
//! thread ends, while their libraries are still loaded.

use super::{child, system, trace};
use crate::engine::{Fmus, Plan};
use crate::Error;
use serde_json::Value;
use std::io::{BufRead, Write};
use std::path::Path;

/// Runs the worker; returns when its input ends (or on an error of its own input or output).
pub fn main(ssp: &Path, controller: Option<&Path>) -> Result<(), Error> {
    let mut out = std::io::BufWriter::new(child::prepare()?);
    let mut plan: Option<Plan> = None;
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(|e| Error::new(format!("sweep-worker: stdin: {e}")))?;
        if line.trim().is_empty() {
            continue;
        }
        let job: Value = serde_json::from_str(&line)
            .map_err(|e| Error::new(format!("sweep-worker: a job line: {e}")))?;
        let record = job.get("record").and_then(Value::as_str).map(Path::new);
        if let Some(r) = record {
            trace::open(r)?;
        }
        if plan.is_none() {
            plan = Some(system::load(ssp, controller)?.1);
        }
        let plan = plan.as_ref().expect("just loaded");
        let reply = std::thread::scope(|s| {
            s.spawn(|| answer(plan, &job, record.is_some()))
                .join()
                .unwrap_or_else(|_| panicked(&job))
        });
        writeln!(out, "{reply}")
            .and_then(|_| out.flush())
            .map_err(|e| Error::new(format!("sweep-worker: stdout: {e}")))?;
    }
    Ok(())
}

/// The answer line of `job`, its FMI calls recorded if `recorded`.
fn answer(plan: &Plan, job: &Value, recorded: bool) -> String {
    let mut traced = trace::TracedUnits { system: plan };
    let units: &mut dyn crate::engine::Units = if recorded { &mut traced } else { &mut Fmus };
    if job.get("study").is_some() {
        super::study::answer(plan, job, units)
    } else {
        super::sweep::answer(plan, job, units)
    }
}

/// The answer of a job whose thread panicked (its message is on standard error).
fn panicked(job: &Value) -> String {
    let e = Error::new("the master panicked (its message is above)");
    if job.get("study").is_some() {
        super::study::failed(job, &e)
    } else {
        super::sweep::failed(job, &e)
    }
}
