//! `crashsim`: runs the crash study (or any scenario) from the SSP system and its FMUs.
//!
//! The command line is parsed by `clap` (derive): `crashsim --help`, `crashsim --version` and
//! `crashsim <command> --help` print and exit 0; a usage error exits 2, a refused or failed run
//! exits 1 with a message on stderr. Every value is checked where it enters (see
//! `docs/master-refusals.md`). Results go to stdout; progress goes to stderr when it is a
//! terminal (`indicatif`); a closed stdout (`crashsim scenarios | head -1`) ends the program
//! quietly.

use clap::{Args, Parser, Subcommand};
use crashsim::cosim::Plan;
use crashsim::scenario::{self, Scenario};
use crashsim::ssd::System;
use crashsim::study;
use crashsim::Error;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// Co-simulation master of the crash FMUs: reads an SSP system, checks it against its FMUs and
/// runs the study's scenarios through the FMI 2.0 API.
#[derive(Parser, Debug)]
#[command(name = "crashsim", version, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Runs the scenarios (default: the paper's validation run and cases 1-5) and writes
    /// OUT/<id>.csv, OUT/<id>.ssv, OUT/summary.json and OUT/summary.md.
    Study(StudyArgs),
    /// Loads the system, checks every connector, connection and parameter binding against the
    /// FMUs, instantiates each FMU once (its GUID), then exits.
    Check(SystemArgs),
    /// Prints the built-in scenarios as JSON (a starting point for your own: `--scenario`
    /// reads this list, or one scenario object).
    Scenarios,
    /// Prints the injury criteria of a run's CSV as JSON (hic15, hic36, chest_3ms_g, nij, olc_g
    /// with their windows or times). Needs a `time` column sampled every 1e-4 s or finer (the
    /// study writes OUT/<id>_10khz.csv) and occupant.head_acceleration,
    /// occupant.chest_acceleration (m/s²); Nij needs occupant.neck_axial_force and
    /// occupant.neck_moment, OLC vehicle.v. The channels are filtered as SAE J211 / ISO 6487
    /// prescribe.
    Criteria(CriteriaArgs),
    /// Runs a parameter sweep (SPEC.json: a base scenario, what to vary, a grid or a Latin
    /// hypercube) across all cores and writes DIR/sweep.parquet and DIR/sweep.csv, one row per
    /// run (docs/sweep.md). A failed run is a row with its error; a rerun into the same DIR
    /// skips the finished rows.
    Sweep(SweepArgs),
    /// A sweep's worker: reads job lines (`crashsim sweep SPEC --plan`) on stdin, writes one
    /// row line per job on stdout (what the Dask master runs on each worker).
    #[command(hide = true)]
    SweepWorker(SystemArgs),
}

#[derive(Args, Debug)]
struct SweepArgs {
    /// The sweep: {"base": SCENARIO, "vary": {"NAME": [values] or [min, max]}, "design":
    /// "grid" or {"latin_hypercube": N, "seed": S}}.
    #[arg(value_name = "SPEC.json")]
    spec: PathBuf,
    #[command(flatten)]
    system: SystemArgs,
    /// Folder of the results (replaced whole when the sweep is complete).
    #[arg(long, value_name = "DIR", required_unless_present = "plan")]
    out: Option<PathBuf>,
    /// Runs in parallel, each in a worker process (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1024))]
    jobs: Option<u64>,
    /// Finished rows to take instead of running them (row lines of `crashsim sweep-worker`
    /// or a DIR/sweep.journal). Repeat for several files.
    #[arg(long = "rows", value_name = "FILE")]
    rows: Vec<PathBuf>,
    /// Run again the runs whose finished row is an error.
    #[arg(long)]
    retry_failed: bool,
    /// Print the runs as job lines (JSON, one a line) and exit.
    #[arg(long)]
    plan: bool,
}

#[derive(Args, Debug)]
struct CriteriaArgs {
    /// The run's CSV file.
    #[arg(value_name = "FILE.csv")]
    file: PathBuf,
    /// Time zero of the criteria (s); default: the first sample.
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    t0: Option<f64>,
    /// Take the channels as they are (already filtered), at any sample interval.
    #[arg(long)]
    prefiltered: bool,
}

#[derive(Args, Debug)]
struct SystemArgs {
    /// The system: an .ssp archive or a folder holding SystemStructure.ssd.
    #[arg(long, value_name = "FILE", default_value = "dist/crash.ssp")]
    ssp: PathBuf,
    /// Use this controller FMU instead of the system's (same contract variables).
    #[arg(long, value_name = "FMU")]
    controller: Option<PathBuf>,
}

#[derive(Args, Debug)]
struct StudyArgs {
    #[command(flatten)]
    system: SystemArgs,
    /// Folder of the results.
    #[arg(long, value_name = "DIR", default_value = "results")]
    out: PathBuf,
    /// Scenario file: a JSON list of scenarios (as `crashsim scenarios` prints) or one
    /// scenario object. Repeat for several files. Default: the built-in scenarios.
    #[arg(long = "scenario", value_name = "FILE.json")]
    scenarios: Vec<PathBuf>,
    /// Run only these scenarios (comma-separated ids).
    #[arg(long, value_name = "ID,ID", value_delimiter = ',')]
    only: Option<Vec<String>>,
    /// Communication step for every scenario, s (the range of a scenario's
    /// communication_step: 1e-6 to 0.1).
    #[arg(long, value_name = "H", value_parser = parse_step, allow_hyphen_values = true)]
    step: Option<f64>,
    /// Scenarios run in parallel (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1024))]
    jobs: Option<u64>,
    /// Run even if the CSV files are estimated above the output limit (2 GB for the whole
    /// study) or above the free space of OUT's file system.
    #[arg(long)]
    force: bool,
    /// Skip the criteria run of each scenario (the 10 kHz record after the impact,
    /// OUT/<id>_10khz.csv, OUT/isomme/ and the injury criteria of the summary): the 1 ms CSVs
    /// and the peaks only, in about three quarters of the time.
    #[arg(long)]
    no_criteria: bool,
}

/// `--step`: a number in the range a scenario file's `communication_step` has.
fn parse_step(text: &str) -> Result<f64, String> {
    let (lo, hi) = scenario::STEP_RANGE;
    let h: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("{text:?} is not a number (a communication step in s)"))?;
    if !(h.is_finite() && (lo..=hi).contains(&h)) {
        return Err(format!(
            "{h} s is outside the allowed range [{lo}, {hi}] s of a communication step"
        ));
    }
    Ok(h)
}

/// Largest estimated size of a study's CSV files without `--force`, bytes (2 GB: the paper's
/// study at `--step 1e-5` writes 1.1 GB and runs, at `--step 1e-6` 11 GB and is refused).
const OUTPUT_LIMIT: f64 = 2e9;

/// Bytes per value of a results CSV, for the estimate: the mean over the paper's study (16.0:
/// the shortest round-trip text of an `f64`, and its separator).
const BYTES_PER_VALUE: f64 = 16.0;

/// Estimated size of the CSV files of `list` (every communication point of every full run,
/// `columns` values per row with the time), bytes.
fn estimated_csv_bytes(list: &[Scenario], columns: usize) -> f64 {
    list.iter()
        .map(|s| (study::full_run_settings(s).steps() + 1) as f64)
        .sum::<f64>()
        * (columns + 1) as f64
        * BYTES_PER_VALUE
}

/// Free bytes (for an unprivileged user) of the file system that holds `path`, or of the
/// nearest folder above it that exists; `None` if unknown.
fn free_bytes(path: &Path) -> Option<u64> {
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

fn load(args: &SystemArgs) -> Result<(System, Plan), Error> {
    let mut system = System::read(&args.ssp)?;
    if let Some(c) = &args.controller {
        system.replace_fmu("controller", c)?;
    }
    let plan = Plan::new(&system)?;
    Ok((system, plan))
}

/// The scenarios of the study: the files' (or the built-in ones), the `--only` selection, with
/// `--step` applied; ids unique.
fn scenarios(args: &StudyArgs) -> Result<Vec<Scenario>, Error> {
    let mut list = if args.scenarios.is_empty() {
        scenario::paper()
    } else {
        let mut v = Vec::new();
        for p in &args.scenarios {
            let text = std::fs::read_to_string(p)
                .map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
            v.extend(Scenario::list_from_json(&text, &p.display().to_string())?);
        }
        v
    };
    scenario::check_unique_ids(&list)?;
    if let Some(only) = &args.only {
        for id in only {
            if !list.iter().any(|s| &s.id == id) {
                let ids: Vec<&str> = list.iter().map(|s| s.id.as_str()).collect();
                return Err(Error::new(format!(
                    "--only: no scenario {id:?} (the scenarios are {})",
                    ids.join(", ")
                )));
            }
        }
        list.retain(|s| only.contains(&s.id));
    }
    if let Some(h) = args.step {
        for s in &mut list {
            s.communication_step = h;
            s.validate()?;
        }
    }
    Ok(list)
}

/// Checks every scenario's parameters against the plan before any run (component, variable,
/// causality, type and the FMU's range), so that a typo in one scenario is refused before
/// another starts.
fn check_parameters(plan: &Plan, list: &[Scenario]) -> Result<(), Error> {
    for s in list {
        for o in study::overrides(plan, s, s.impact_speed, 0.0)? {
            plan.target(&o)
                .map_err(|e| Error::new(format!("scenario {}: parameters: {e}", s.id)))?;
        }
    }
    Ok(())
}

/// The warning for a controller without a `case` parameter, naming the cases it cannot apply.
fn case_warning(plan: &Plan, list: &[Scenario]) -> Result<Option<String>, Error> {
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

/// Progress of a study on stderr: a bar when stderr is a terminal, nothing otherwise; the line
/// of each finished scenario in both cases.
struct Progress(Option<indicatif::ProgressBar>);

impl Progress {
    fn new(scenarios: usize) -> Progress {
        if !std::io::stderr().is_terminal() {
            return Progress(None);
        }
        let bar = indicatif::ProgressBar::new(scenarios as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{elapsed:>4} [{bar:30}] {pos}/{len} scenarios {msg}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        Progress(Some(bar))
    }

    fn finished(&self, line: &str) {
        match &self.0 {
            Some(bar) => {
                bar.println(line);
                bar.inc(1);
            }
            None => note(line),
        }
    }

    /// The study has ended: the bar goes.
    fn done(&self) {
        if let Some(bar) = &self.0 {
            bar.finish_and_clear();
        }
    }
}

/// A line on stderr; a closed stderr is no reason to fail.
fn note(line: &str) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// Text on stdout. A closed stdout (the reader stopped, as `head` does) ends the program
/// quietly with status 0; another write error is an error.
fn say(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(Error::new(format!("stdout: {e}"))),
    }
}

fn study(args: &StudyArgs) -> Result<(), Error> {
    let list = scenarios(args)?;
    {
        // The checks that need the system, before anything is written; batch::run loads it
        // again inside its staging folder.
        let (_system, plan) = load(&args.system)?;
        check_parameters(&plan, &list)?;
        let estimate = estimated_csv_bytes(&list, plan.columns().len());
        if estimate > OUTPUT_LIMIT && !args.force {
            return Err(Error::new(format!(
                "the CSV files of these {} scenarios would take about {:.1} GB, above the limit of {:.0} GB (a smaller --step or shorter scenarios write more rows): give --force to run anyway",
                list.len(),
                estimate / 1e9,
                OUTPUT_LIMIT / 1e9
            )));
        }
        if let Some(free) = free_bytes(&args.out) {
            if estimate > free as f64 && !args.force {
                return Err(Error::new(format!(
                    "the CSV files of these {} scenarios would take about {:.2} GB, more than the {:.2} GB free where {} is: give --force to run anyway",
                    list.len(),
                    estimate / 1e9,
                    free as f64 / 1e9,
                    args.out.display()
                )));
            }
        }
        if let Some(w) = case_warning(&plan, &list)? {
            note(&format!("crashsim: {w}"));
        }
    }
    let progress = Progress::new(list.len());
    let opts = crashsim::batch::Options {
        ssp: &args.system.ssp,
        controller: args.system.controller.as_deref(),
        out: &args.out,
        step: args.step,
        criteria: if args.no_criteria {
            crashsim::study::Criteria::Skip
        } else {
            crashsim::study::Criteria::Run
        },
        jobs: args.jobs.map_or_else(
            || std::thread::available_parallelism().map_or(1, |n| n.get()),
            |n| n as usize,
        ),
        finished: &|line: &str| progress.finished(line),
    };
    let result = crashsim::batch::run(&opts, &list, || load(&args.system));
    progress.done();
    result
}

fn sweep(args: &SweepArgs) -> Result<(), Error> {
    let spec = crashsim::sweep::Spec::read(&args.spec)?;
    let (ssp, controller) = (&args.system.ssp, args.system.controller.as_deref());
    let Some(out) = args.out.as_deref().filter(|_| !args.plan) else {
        let text = crashsim::sweep::print_plan(&spec, ssp, controller)?;
        return say(text.trim_end());
    };
    let s = crashsim::sweep::run(&crashsim::sweep::Options {
        spec: &args.spec,
        ssp,
        controller,
        out,
        jobs: args.jobs.map_or_else(
            || std::thread::available_parallelism().map_or(1, |n| n.get()),
            |n| n as usize,
        ),
        rows: &args.rows,
        retry_failed: args.retry_failed,
        progress: std::io::stderr().is_terminal(),
    })?;
    say(&format!(
        "{} runs ({} made, {} finished before), {} failed: wrote {}/sweep.parquet and sweep.csv",
        s.runs,
        s.made,
        s.taken,
        s.failed,
        out.display()
    ))
}

fn check(args: &SystemArgs) -> Result<(), Error> {
    let (system, plan) = load(args)?;
    plan.instantiate_each()?;
    if let Some(w) = case_warning(&plan, &scenario::paper())? {
        note(&format!("crashsim: {w}"));
    }
    say(&format!(
        "{}: {} components ({}), {} connections: all fit",
        args.ssp.display(),
        plan.names.len(),
        plan.names.join(", "),
        system.connections.len()
    ))
}

/// `crashsim criteria FILE.csv [--t0 T]`: the criteria of a CSV as JSON on stdout.
fn criteria_command(args: &CriteriaArgs) -> Result<(), Error> {
    if let Some(t0) = args.t0.filter(|t| !t.is_finite()) {
        return Err(Error::new(format!("--t0 {t0}: not a finite number")));
    }
    let (file, t0, prefiltered) = (&args.file, args.t0, args.prefiltered);
    let what = |e: criteria::Error| Error::new(format!("{}: {e}", file.display()));
    let tab = criteria::csv::Table::read(file).map_err(what)?;
    let ch = criteria::report::Channels::from_table(&tab, t0).map_err(what)?;
    let report = criteria::report::evaluate_with(&ch, prefiltered).map_err(what)?;
    say(&serde_json::to_string_pretty(&report.to_json()).expect("json"))
}

fn main() {
    if let Some(code) = crashsim::isolate::child_main_if_asked() {
        std::process::exit(code);
    }
    crashsim::logging::init();
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Study(args) => study(args),
        Command::Check(args) => check(args),
        Command::Scenarios => say(&serde_json::to_string_pretty(&scenario::paper()).expect("json")),
        Command::Criteria(args) => criteria_command(args),
        Command::Sweep(args) => sweep(args),
        Command::SweepWorker(args) => {
            crashsim::sweep::worker_main(&args.ssp, args.controller.as_deref())
        }
    };
    if let Err(e) = result {
        note(&format!("crashsim: {e}"));
        std::process::exit(1);
    }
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
        let list = scenario::paper();
        // 401 + 5 · 1901 rows of 69 values (the time and 68 outputs) at 16 bytes.
        let rows = 401.0 + 5.0 * 1901.0;
        assert_eq!(estimated_csv_bytes(&list, 68), rows * 69.0 * 16.0);
    }

    #[test]
    fn step_is_parsed_within_its_range() {
        assert_eq!(parse_step("1e-3"), Ok(1e-3));
        assert_eq!(parse_step("0.1"), Ok(0.1));
        assert_eq!(parse_step("1e-6"), Ok(1e-6));
        for bad in ["0.2", "1e-7", "0", "-1", "NaN", "inf"] {
            let e = parse_step(bad).unwrap_err();
            assert!(e.contains("outside the allowed range"), "{bad}: {e}");
        }
    }
}
