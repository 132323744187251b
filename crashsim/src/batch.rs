//! The `crashsim study` command: the scenarios, each in a child process ([`crate::isolate`]),
//! into a result folder that is complete or absent ([`crate::outdir`]).
//!
//! In order: the lock of `--out` and a staging folder beside it; SIGINT, SIGTERM and SIGHUP
//! caught (a second one ends the program at once); the system loaded and checked, and every
//! scenario checked against it (fields, parameter overrides), so that bad input is refused
//! before any step with `--out` untouched; the scenarios run; the CSVs, parameter sets and
//! summaries written into the staging folder, which then replaces `--out`.
//!
//! A scenario that fails (an FMU error, a crash of its process, a search that does not
//! converge) fails alone: the others' results are written, the summary marks it with its
//! error, and the study ends with an error (exit status 1). A study that is interrupted
//! removes its staging folder and leaves `--out` as it was (exit status 128 + the signal).

use crate::cosim::Plan;
use crate::isolate::{self, ScenarioResult, Spec, Stop};
use crate::outdir::ResultDir;
use crate::scenario::Scenario;
use crate::ssd::System;
use crate::study::{self, Outcome};
use crate::Error;
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// The settings of a study, as the command line gives them.
pub struct Options<'a> {
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    pub out: &'a Path,
    pub step: Option<f64>,
    /// Whether each scenario's criteria run is made (`--no-criteria` skips it).
    pub criteria: study::Criteria,
    pub jobs: usize,
    /// Told the line of each scenario that ends (the CLI's progress).
    pub finished: &'a (dyn Fn(&str) + Sync),
}

/// The signals that stop a study: the first asks for a clean stop, a second ends the program.
pub(crate) struct Signals {
    which: Arc<AtomicUsize>,
}

impl Signals {
    pub(crate) fn install() -> Result<Signals, Error> {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        let stop = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        for sig in [SIGINT, SIGTERM, SIGHUP] {
            let e = |e: std::io::Error| Error::new(format!("cannot catch signal {sig}: {e}"));
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&stop))
                .map_err(e)?;
            signal_hook::flag::register(sig, Arc::clone(&stop)).map_err(e)?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize).map_err(e)?;
        }
        Ok(Signals { which })
    }

    pub(crate) fn caught(&self) -> Option<i32> {
        match self.which.load(Ordering::SeqCst) {
            0 => None,
            s => Some(s as i32),
        }
    }
}

/// Checks every scenario against the system before any run: the ids are unique, and each
/// scenario's fields and parameter overrides (a parameter of the right type) are valid.
pub fn check_scenarios(plan: &Plan, list: &[Scenario]) -> Result<(), Error> {
    // Each scenario writes <id>.csv and <id>.ssv.
    let mut seen = std::collections::HashSet::new();
    for sc in list {
        if !seen.insert(sc.id.as_str()) {
            return Err(Error::new(format!(
                "scenario id {} is given twice: each scenario writes <id>.csv, so ids must be unique",
                sc.id
            )));
        }
    }
    for sc in list {
        sc.validate()?;
        let ov = study::overrides(plan, sc, sc.impact_speed, 0.0)?;
        for o in &ov {
            plan.target(o)
                .map_err(|e| Error::new(format!("scenario {}: {e}", sc.id)))?;
        }
    }
    Ok(())
}

/// The summary as JSON, with each failed scenario as `{"title", "case", "error"}`.
pub fn summary_json(list: &[Scenario], results: &[ScenarioResult]) -> serde_json::Value {
    let outcomes: Vec<Outcome> = results
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .cloned()
        .collect();
    let mut json = study::summary_json(&outcomes);
    if let Some(m) = json.as_object_mut() {
        for (sc, r) in list.iter().zip(results) {
            if let Err(e) = r {
                m.insert(
                    sc.id.clone(),
                    serde_json::json!({"title": sc.title, "case": sc.case, "error": e}),
                );
            }
        }
    }
    json
}

/// The summary as Markdown, with a list of the failed scenarios and their errors.
pub fn summary_markdown(list: &[Scenario], results: &[ScenarioResult]) -> String {
    let outcomes: Vec<Outcome> = results
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .cloned()
        .collect();
    let mut s = study::summary_markdown(&outcomes);
    let failed: Vec<(&Scenario, &String)> = list
        .iter()
        .zip(results)
        .filter_map(|(sc, r)| r.as_ref().err().map(|e| (sc, e)))
        .collect();
    if !failed.is_empty() {
        s.push_str("\n**Failed scenarios** (no results):\n\n");
        for (sc, e) in failed {
            let prefix = format!("scenario {}: ", sc.id);
            let e = e.strip_prefix(&prefix).unwrap_or(e);
            s.push_str(&format!("- `{}` ({}): {}\n", sc.id, sc.title, e));
        }
    }
    s
}

fn write(path: &Path, text: &str) -> Result<(), Error> {
    std::fs::write(path, text).map_err(|e| Error::new(format!("{}: {e}", path.display())))
}

/// Runs the study of `list`; `load` loads and checks the system (as `crashsim check` does).
pub fn run(
    opts: &Options,
    list: &[Scenario],
    load: impl FnOnce() -> Result<(System, Plan), Error>,
) -> Result<(), Error> {
    let dir = ResultDir::begin(opts.out)?;
    let signals = Signals::install()?;
    let stopped = |dir: ResultDir, sig: i32| -> ! {
        drop(dir);
        eprintln!(
            "crashsim: stopped by signal {sig}; {} is as it was",
            opts.out.display()
        );
        std::process::exit(128 + sig)
    };
    // Whatever is unpacked from here on (the system, the children's FMUs) goes with `dir`.
    let tmp = dir.work().join("tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| Error::new(format!("{}: {e}", tmp.display())))?;
    std::env::set_var("TMPDIR", &tmp);
    let (system, plan) = load()?;
    check_scenarios(&plan, list)?;
    let names = plan.names.clone();
    // The children load the system themselves.
    drop((system, plan));
    if let Some(sig) = signals.caught() {
        stopped(dir, sig)
    }
    let (result, work) = (dir.result(), dir.work());
    let spec = Spec {
        ssp: opts.ssp,
        controller: opts.controller,
        step: opts.step,
        criteria: opts.criteria,
        jobs: opts.jobs,
        names: &names,
        result: &result,
        work: &work,
    };
    let results = isolate::run_all(&spec, list, &|| signals.caught(), &mut |i, r, secs| {
        match r {
        Ok(o) => (opts.finished)(&format!(
            "{}: v0 = {:.6} m/s, impact {:.6} m/s, max crush {:.4} m, residual {:.1e} ({secs:.1} s)",
            list[i].id, o.resolved.v0, o.resolved.impact_speed, o.peaks[0].1.value, o.energy_residual,
        )),
        Err(e) => (opts.finished)(&format!("{}: FAILED: {e}", list[i].id)),
    }
    });
    let results = match results {
        Ok(r) => r,
        Err(Stop::Signal(sig)) => stopped(dir, sig),
        Err(Stop::Error(e)) => return Err(e),
    };
    for o in results.iter().flatten() {
        write(
            &result.join(format!("{}.ssv", o.scenario.id)),
            &study::resolved_ssv(o),
        )?;
    }
    let json = serde_json::to_string_pretty(&summary_json(list, &results)).expect("json");
    write(&result.join("summary.json"), &(json + "\n"))?;
    let md = summary_markdown(list, &results);
    write(&result.join("summary.md"), &md)?;
    if let Some(sig) = signals.caught() {
        stopped(dir, sig)
    }
    dir.commit()?;
    // The results are in place; a closed stdout (a reader that stopped) changes nothing.
    let _ = writeln!(std::io::stdout(), "{md}");
    let failed: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    if !failed.is_empty() {
        return Err(Error::new(format!(
            "{} of {} scenarios failed (the others' results are in {}; summary.json marks the failed ones):\n  {}",
            failed.len(),
            list.len(),
            opts.out.display(),
            failed
                .iter()
                .map(|e| e.as_str())
                .collect::<Vec<_>>()
                .join("\n  ")
        )));
    }
    println!(
        "wrote {}/summary.json, summary.md and one CSV per scenario",
        opts.out.display()
    );
    Ok(())
}
