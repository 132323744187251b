//! `crashsim`: runs the crash study (or any scenario) from the SSP system and its FMUs.
//!
//! The command line is parsed by `clap` (derive): `crashsim --help`, `crashsim --version` and
//! `crashsim <command> --help` print and exit 0; a usage error exits 2, a refused or failed run
//! exits 1 with a message on stderr. Every value is checked where it enters (see
//! `docs/master-refusals.md`). Results go to stdout; progress goes to stderr when it is a
//! terminal (`indicatif`); a closed stdout (`crashsim scenarios | head -1`) ends the program
//! quietly.

mod cli;

use clap::Parser;
use cli::{Cli, Command, CriteriaArgs, StudyArgs, SweepArgs, SystemArgs};
use crashsim::runs;
use crashsim::study::{scenario, Scenario};
use crashsim::Error;
use std::io::{IsTerminal, Write};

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

fn study(args: &StudyArgs) -> Result<(), Error> {
    let list = scenarios(args)?;
    let progress = Progress::new(list.len());
    let opts = runs::study::Options {
        ssp: &args.system.ssp,
        controller: args.system.controller.as_deref(),
        out: &args.out,
        criteria: !args.no_criteria,
        force: args.force,
        jobs: jobs(args.jobs),
        note: &note,
        finished: &|line: &str| progress.finished(line),
    };
    let result = runs::study::run(&opts, &list);
    progress.done();
    result
}

/// `--jobs`, or the number of cores.
fn jobs(n: Option<u64>) -> usize {
    n.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        |n| n as usize,
    )
}

fn sweep(args: &SweepArgs) -> Result<(), Error> {
    let spec = runs::sweep::Spec::read(&args.spec)?;
    let (ssp, controller) = (&args.system.ssp, args.system.controller.as_deref());
    let Some(out) = args.out.as_deref().filter(|_| !args.plan) else {
        let text = runs::sweep::print_plan(&spec, ssp, controller)?;
        return say(text.trim_end());
    };
    let s = runs::sweep::run(&runs::sweep::Options {
        spec: &args.spec,
        ssp,
        controller,
        out,
        jobs: jobs(args.jobs),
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
    let (system, plan) = runs::system::load(&args.ssp, args.controller.as_deref())?;
    plan.instantiate_each()?;
    if let Some(w) = runs::study::checks::case_warning(&plan, &scenario::paper())? {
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
    crashsim::engine::logging::init();
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Study(args) => study(args),
        Command::Check(args) => check(args),
        Command::Scenarios => say(&serde_json::to_string_pretty(&scenario::paper()).expect("json")),
        Command::Criteria(args) => criteria_command(args),
        Command::Sweep(args) => sweep(args),
        Command::SweepWorker(args) => runs::worker::main(&args.ssp, args.controller.as_deref()),
    };
    if let Err(e) = result {
        note(&format!("crashsim: {e}"));
        std::process::exit(1);
    }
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
