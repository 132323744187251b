//! `crashsim sweep SPEC.json --out DIR`: a parameter sweep over the study's scenario, one row
//! per run, into `DIR/sweep.parquet` and `DIR/sweep.csv` (see `docs/sweep.md`).
//!
//! A sweep is a base scenario (the scenario JSON the study reads) and what to vary: scenario
//! fields (`impact_speed`, `case`, `precrash_time`, `after_impact`, `communication_step`) and FMU
//! parameters (`component.variable`), on a full grid or a Latin hypercube with a seed
//! ([`Spec`], [`Spec::runs`]). Each run is the study's: [`study::run`] (the initial-speed
//! search and the full run) with [`study::Record::Criteria`], the criteria run from the states
//! at the impact evaluated in memory, as the study makes it; its row holds the values of [`study::summary_json`], flattened ([`COLUMNS`]), so a
//! row equals the summary of the same scenario in a study, bit for bit.
//!
//! The runs are made by worker processes (`crashsim sweep-worker`, one per job slot, each
//! loading the system once): a run that crashes its worker (a SIGSEGV in a third-party FMU)
//! becomes a row with that error, and the worker is restarted. A failed run is a row whose
//! `status` is the error, never an abort.
//!
//! The result folder follows the study's rule ([`super::outdir`]): complete or absent. The
//! rows finished so far are in a journal in the staging folder (`journal.jsonl`, every value
//! as its bits); a sweep that is stopped (a signal, an error) or killed leaves `DIR` as it
//! was and its journal beside it, and the next sweep into the same `DIR` takes up the
//! journal; a finished sweep keeps its journal as `DIR/sweep.journal`, so that a rerun (or a
//! larger spec) skips the rows already made. A row is known by its key: the run's scenario
//! (without id and title) and a fingerprint of the system's files.
//!
//! The Dask master (`python -m crashsim_fmpy.sweep`) uses the same pieces: `--plan` prints the
//! runs, `sweep-worker` makes them on the cluster, and `--rows FILE` gives the rows back to
//! `crashsim sweep`, which writes the two files; so both masters write the same bytes.

mod design;
mod fingerprint;
mod journal;
mod spec;
mod table;
#[cfg(test)]
mod tests;

pub use design::{latin_hypercube, SplitMix64};
pub use fingerprint::fingerprint;
pub use journal::{cells_of_summary, Row};
pub use spec::{run_key, Design, Num, Run, Spec, MAX_RUNS};
pub use table::{header, Cell, Column, Kind, COLUMNS, CRITERIA_COLUMNS, NOT_COLUMNS};

use super::outdir::ResultDir;
use super::pool::{Answer, Job, Pool, Stop};
use super::signals::Signals;
use crate::engine::{Plan, Units};
use crate::study::{self, Record, Scenario};
use crate::Error;
use journal::{open_journal, read_rows, status_of, Staged};
use serde_json::{json, Value};
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The journal's name in the staging folder (taken up by the next run after a stop).
pub const JOURNAL: &str = "journal.jsonl";
/// The journal of a finished sweep, in `DIR`.
pub const DIR_JOURNAL: &str = "sweep.journal";

/// The scenario fields a sweep may vary (the others are FMU parameters `component.variable`).
pub const FIELDS: &[&str] = &[
    "impact_speed",
    "case",
    "precrash_time",
    "after_impact",
    "communication_step",
];

/// Runs one scenario as a sweep does: the study's run with its criteria run evaluated in
/// memory ([`Record::Criteria`]), and the scenario's summary entry as [`study::summary_json`]
/// writes it.
pub fn summary_of_run(plan: &Plan, sc: &Scenario, units: &mut dyn Units) -> Result<Value, Error> {
    let o = study::run(plan, sc, units, Record::Criteria)?;
    let mut s = study::summary_json(std::slice::from_ref(&o));
    Ok(s[&sc.id].take())
}

/// The worker's answer to a sweep job (`{"index", "key", "scenario"}`, see
/// [`super::worker`]): the run's row line.
pub fn answer(plan: &Plan, job: &Value, units: &mut dyn Units) -> String {
    let (index, key) = index_and_key(job);
    let row = match serde_json::from_value::<Scenario>(job["scenario"].clone()) {
        Ok(sc) => match summary_of_run(plan, &sc, units) {
            Ok(entry) => Row {
                key,
                status: "ok".into(),
                cells: cells_of_summary(&entry),
            },
            Err(e) => Row::failed(&key, status_of(&sc, &e)),
        },
        Err(e) => Row::failed(&key, format!("a bad job: {e}")),
    };
    row.line(index)
}

/// The row line of a sweep job that failed with `e`.
pub fn failed(job: &Value, e: &Error) -> String {
    let (index, key) = index_and_key(job);
    Row::failed(&key, e.0.clone()).line(index)
}

fn index_and_key(job: &Value) -> (usize, String) {
    (
        job["index"].as_u64().unwrap_or(0) as usize,
        job["key"].as_str().unwrap_or("").to_string(),
    )
}

/// A job line for a worker (what `--plan` prints): `{"index", "key", "scenario"}`.
pub fn job_line(run: &Run) -> String {
    job(run).to_string()
}

fn job(run: &Run) -> Value {
    json!({"index": run.index, "key": run.key, "scenario": run.scenario})
}

/// The settings of `crashsim sweep`.
pub struct Options<'a> {
    pub spec: &'a Path,
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    pub out: &'a Path,
    pub jobs: usize,
    /// Finished rows to take (journal lines: a Dask master's, another machine's).
    pub rows: &'a [PathBuf],
    /// Make again the runs whose finished row is an error.
    pub retry_failed: bool,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// Loads the system as `crashsim check` does, and the runs of the spec, checked: each varied
/// name reaches a parameter of the right type (so that a typo is refused before any run).
pub fn load(spec: &Spec, ssp: &Path, controller: Option<&Path>) -> Result<(Plan, Vec<Run>), Error> {
    let (_system, plan) = super::system::load(ssp, controller)?;
    let runs = spec.runs(&plan, &fingerprint(ssp, controller)?)?;
    if let Some(first) = runs.first() {
        // The names and types (not the ranges: a value out of range is that run's error).
        for (comp, name, v) in first.scenario.overrides() {
            let i = plan
                .component(&comp)
                .map_err(|e| Error::new(format!("parameters: {e}")))?;
            let var = plan.fmus[i].var(&name).ok_or_else(|| {
                Error::new(format!(
                    "parameters.{comp}.{name}: {comp} has no such variable"
                ))
            })?;
            if var.causality != "parameter" {
                return Err(Error::new(format!(
                    "parameters.{comp}.{name}: not a parameter (its causality is {})",
                    var.causality
                )));
            }
            study::scenario::typed(&v, var.ty, &format!("parameters.{comp}.{name}"))?;
        }
    }
    Ok((plan, runs))
}

/// `crashsim sweep SPEC --plan`: the job lines of the runs on `out`.
pub fn print_plan(spec: &Spec, ssp: &Path, controller: Option<&Path>) -> Result<String, Error> {
    let (_plan, runs) = load(spec, ssp, controller)?;
    let mut s = String::new();
    for r in &runs {
        s.push_str(&job_line(r));
        s.push('\n');
    }
    Ok(s)
}

/// A progress bar on stderr (indicatif), or nothing.
fn bar(show: bool, len: usize) -> Option<indicatif::ProgressBar> {
    if !show {
        return None;
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{elapsed:>4} [{bar:30}] {pos}/{len} runs, {per_sec}, eta {eta} {msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    Some(bar)
}

/// What a sweep did.
#[derive(Debug)]
pub struct Summary {
    pub runs: usize,
    pub made: usize,
    pub taken: usize,
    pub failed: usize,
}

/// Runs the sweep into `opts.out` (complete or absent); an interrupted sweep exits the
/// process with 128 + the signal, keeping its journal for the next run.
pub fn run(opts: &Options) -> Result<Summary, Error> {
    let spec = Spec::read(opts.spec)?;
    let (dir, salvaged) = ResultDir::begin_keeping(opts.out, JOURNAL)?;
    let journal_path = dir.staging().join(JOURNAL);
    let jerr = |e: std::io::Error| Error::new(format!("{}: {e}", journal_path.display()));
    let mut journal = open_journal(&journal_path, &salvaged).map_err(jerr)?;
    let staged = Staged {
        dir: Some(dir),
        journal: journal_path.clone(),
    };
    let dir = staged.dir.as_ref().expect("just set");
    let signals = Signals::install()?;
    let tmp = dir.work().join("tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| Error::new(format!("{}: {e}", tmp.display())))?;
    std::env::set_var("TMPDIR", &tmp);
    let (plan, runs) = load(&spec, opts.ssp, opts.controller)?;
    let names = plan.names.clone();
    drop(plan);
    let mut rows = finished_rows(opts, &salvaged, &runs)?;
    let taken = rows.iter().flatten().count();
    let jobs = jobs_left(&runs, &rows);
    let made = jobs.len();
    let progress = bar(opts.progress && made > 0, made);
    let pool = Pool {
        ssp: opts.ssp,
        controller: opts.controller,
        jobs: opts.jobs,
        work: &dir.work(),
        names: &names,
    };
    let outcome = pool.run(jobs, &|| signals.caught(), &mut |i, answer, _| {
        let row = row_of(answer, &runs[i].key);
        writeln!(journal, "{}", row.line(i))
            .and_then(|_| journal.flush())
            .map_err(jerr)?;
        report(progress.as_ref(), i, &row);
        rows[i] = Some(row);
        Ok(())
    });
    if let Some(b) = &progress {
        b.finish_and_clear();
    }
    drop(journal);
    let finished = rows.iter().flatten().count();
    let staged = stop_on(outcome, staged, opts.out, finished)?;
    let rows: Vec<Row> = rows
        .into_iter()
        .map(|r| r.expect("every run has its row"))
        .collect();
    let dir = staged.dir.as_ref().expect("not yet committed");
    write_result(&dir.result(), &spec, &runs, &rows)?;
    if let Some(sig) = signals.caught() {
        drop(staged);
        std::process::exit(128 + sig)
    }
    let mut staged = staged;
    staged.dir.take().expect("not yet committed").commit()?;
    Ok(Summary {
        runs: runs.len(),
        made,
        taken,
        failed: rows.iter().filter(|r| r.status != "ok").count(),
    })
}

/// The jobs of the runs that have no row yet.
fn jobs_left(runs: &[Run], rows: &[Option<Row>]) -> Vec<Job> {
    runs.iter()
        .zip(rows)
        .filter(|(_, r)| r.is_none())
        .map(|(r, _)| Job {
            index: r.index,
            line: job(r),
        })
        .collect()
}

/// Counts run `i` on the progress bar and names its error, if it failed.
fn report(progress: Option<&indicatif::ProgressBar>, i: usize, row: &Row) {
    if row.status != "ok" {
        let line = format!("run {i}: {}", row.status);
        match progress {
            Some(b) => b.println(line),
            None => eprintln!("crashsim: {line}"),
        }
    }
    if let Some(b) = progress {
        b.inc(1);
    }
}

/// The row a worker's answer gives for the run `key`.
fn row_of(answer: Answer, key: &str) -> Row {
    match answer {
        Answer::Reply(line) => match Row::parse(&line) {
            Some((_, row)) if row.key == key => row,
            _ => Row::failed(key, "the run's worker process gave a bad row".into()),
        },
        Answer::Died(d) => Row::failed(key, died(d.status)),
    }
}

/// Ends the sweep where the pool stopped it: on a signal the process exits with 128 + the
/// signal, on an error the error names what is kept; `out` is as it was in both.
fn stop_on(
    outcome: Result<(), Stop>,
    staged: Staged,
    out: &Path,
    finished: usize,
) -> Result<Staged, Error> {
    match outcome {
        Ok(()) => Ok(staged),
        Err(Stop::Signal(sig)) => {
            drop(staged);
            eprintln!(
                "crashsim: stopped by signal {sig}; {} is as it was; the {finished} finished rows are kept for the next sweep into it",
                out.display()
            );
            std::process::exit(128 + sig)
        }
        Err(Stop::Error(e)) => Err(Error::new(format!(
            "{e} ({} is as it was; the {finished} finished rows are kept for the next sweep into it)",
            out.display()
        ))),
    }
}

/// The error of a run whose worker died, as the Dask master names it too
/// (`python/crashsim_fmpy/sweep.py`): both masters write the same rows.
fn died(status: std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.signal(), status.code()) {
        (Some(sig), _) => format!(
            "the run's worker process died ({})",
            super::child::signal_name(sig)
        ),
        (None, Some(c)) => format!("the run's worker process exited with status {c} without a row"),
        _ => "the run's worker process ended without a row".into(),
    }
}

/// The finished row of each run, where there is one: a finished sweep's in DIR, a stopped
/// one's journal, the given files (`--retry-failed`: the ok rows only).
fn finished_rows(
    opts: &Options,
    salvaged: &[Vec<u8>],
    runs: &[Run],
) -> Result<Vec<Option<Row>>, Error> {
    let mut done: HashMap<String, Row> = HashMap::new();
    if let Ok(text) = std::fs::read_to_string(opts.out.join(DIR_JOURNAL)) {
        read_rows(&text, &mut done);
    }
    for b in salvaged {
        read_rows(&String::from_utf8_lossy(b), &mut done);
    }
    for p in opts.rows {
        let text = std::fs::read_to_string(p)
            .map_err(|e| Error::new(format!("--rows {}: {e}", p.display())))?;
        read_rows(&text, &mut done);
    }
    if opts.retry_failed {
        done.retain(|_, r| r.status == "ok");
    }
    Ok(runs.iter().map(|r| done.remove(&r.key)).collect())
}

/// The sweep's files in the result folder: `sweep.csv`, `sweep.parquet`, `sweep.journal`.
fn write_result(result: &Path, spec: &Spec, runs: &[Run], rows: &[Row]) -> Result<(), Error> {
    let names = spec.names();
    table::write_csv(&result.join("sweep.csv"), &names, runs, rows)?;
    table::write_parquet(&result.join("sweep.parquet"), spec, runs, rows)?;
    let mut j = String::new();
    for (i, r) in rows.iter().enumerate() {
        j.push_str(&r.line(i));
        j.push('\n');
    }
    let p = result.join(DIR_JOURNAL);
    std::fs::write(&p, j).map_err(|e| Error::new(format!("{}: {e}", p.display())))
}
