//! The `crashsim study` command: the scenarios, each a job of the worker pool
//! ([`super::pool`]), into a result folder that is complete or absent ([`super::outdir`]).
//!
//! In order: the system loaded and every scenario checked against it ([`checks`]), so that bad
//! input is refused before any step with `--out` untouched; the lock of `--out` and a staging
//! folder beside it; SIGINT, SIGTERM and SIGHUP caught (a second one ends the program at once);
//! the scenarios run; the CSVs, parameter sets and summaries written into the staging folder,
//! which then replaces `--out`.
//!
//! A scenario that fails (an FMU error, a crash of its worker, a search that does not
//! converge) fails alone: the others' results are written, the summary marks it with its
//! error, and the study ends with an error (exit status 1). A study that is interrupted
//! removes its staging folder and leaves `--out` as it was (exit status 128 + the signal).

pub mod checks;
mod summary;
mod wire;

pub use summary::{summary_json, summary_markdown, ScenarioResult};
pub use wire::{answer, failed};

use super::outdir::ResultDir;
use super::pool::{Answer, Job, Pool, Stop};
use super::signals::Signals;
use crate::study::{self, Scenario};
use crate::Error;
use std::io::Write;
use std::path::Path;

/// The settings of a study, as the command line gives them.
pub struct Options<'a> {
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    pub out: &'a Path,
    /// Whether each scenario's criteria run is made (`--no-criteria` skips it).
    pub criteria: bool,
    /// Run even above the output limit or the free space.
    pub force: bool,
    pub jobs: usize,
    /// Told each line a user should see before the study starts (warnings).
    pub note: &'a dyn Fn(&str),
    /// Told the line of each scenario that ends (the CLI's progress).
    pub finished: &'a dyn Fn(&str),
}

fn write(path: &Path, text: &str) -> Result<(), Error> {
    std::fs::write(path, text).map_err(|e| Error::new(format!("{}: {e}", path.display())))
}

/// The line a user sees when a scenario ends.
fn finished_line(sc: &Scenario, r: &ScenarioResult, secs: f64) -> String {
    match r {
        Ok(o) => format!(
            "{}: v0 = {:.6} m/s, impact {:.6} m/s, max crush {:.4} m, residual {:.1e} ({secs:.1} s)",
            sc.id, o.resolved.v0, o.resolved.impact_speed, o.peaks[0].1.value, o.energy_residual,
        ),
        Err(e) => format!("{}: FAILED: {e}", sc.id),
    }
}

/// Runs the study of `list`.
pub fn run(opts: &Options, list: &[Scenario]) -> Result<(), Error> {
    let names = {
        let (_system, plan) = super::system::load(opts.ssp, opts.controller)?;
        checks::scenarios(&plan, list)?;
        checks::size(&plan, list, opts.out, opts.force)?;
        if let Some(w) = checks::case_warning(&plan, list)? {
            (opts.note)(&format!("crashsim: {w}"));
        }
        plan.names.clone()
    };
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
    let (result, work) = (dir.result(), dir.work());
    let results = match run_scenarios(opts, list, &names, &result, &work, &signals) {
        Ok(r) => r,
        Err(Stop::Signal(sig)) => stopped(dir, sig),
        Err(Stop::Error(e)) => return Err(e),
    };
    for o in results.iter().flatten() {
        let ssv = result.join(format!("{}.ssv", o.scenario.id));
        write(&ssv, &study::resolved_ssv(o))?;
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
    report(opts, list, &results)
}

/// Every scenario through the pool; each one's outcome or error, in the order of `list`.
fn run_scenarios(
    opts: &Options,
    list: &[Scenario],
    names: &[String],
    result: &Path,
    work: &Path,
    signals: &Signals,
) -> Result<Vec<ScenarioResult>, Stop> {
    let pool = Pool {
        ssp: opts.ssp,
        controller: opts.controller,
        jobs: opts.jobs,
        work,
        names,
    };
    let csv = |sc: &Scenario| result.join(format!("{}.csv", sc.id));
    let jobs = list
        .iter()
        .enumerate()
        .map(|(index, sc)| Job {
            index,
            line: wire::line(&wire::Task {
                scenario: sc.clone(),
                csv: csv(sc),
                criteria: opts.criteria,
            }),
        })
        .collect();
    let mut results: Vec<Option<ScenarioResult>> = (0..list.len()).map(|_| None).collect();
    pool.run(jobs, &|| signals.caught(), &mut |i, answer, secs| {
        let sc = &list[i];
        let r = match answer {
            Answer::Reply(line) => wire::read(&sc.id, &line),
            Answer::Died(d) => Err(wire::in_scenario(&sc.id, &d.what)),
        };
        if r.is_err() {
            // A failed scenario has no results: its partial CSV goes.
            let _ = std::fs::remove_file(csv(sc));
        }
        (opts.finished)(&finished_line(sc, &r, secs));
        results[i] = Some(r);
        Ok(())
    })?;
    Ok(results
        .into_iter()
        .map(|r| r.expect("every scenario ran"))
        .collect())
}

/// The end of a study: an error naming the failed scenarios, if any.
fn report(opts: &Options, list: &[Scenario], results: &[ScenarioResult]) -> Result<(), Error> {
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
