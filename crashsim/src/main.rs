//! `crashsim`: runs the crash study (or any scenario) from the SSP system and its FMUs.

use crashsim::cosim::Plan;
use crashsim::scenario::{self, Scenario};
use crashsim::ssd::System;
use crashsim::Error;
use std::path::PathBuf;

const USAGE: &str = "usage:
  crashsim study [--ssp FILE] [--out DIR] [--scenario FILE.json ...] [--only ID,ID] [--controller FMU] [--step H] [--jobs N]
      Runs the scenarios (default: the paper's validation run and cases 1-5) and writes
      DIR/<id>.csv, DIR/<id>.ssv, DIR/summary.json and DIR/summary.md (default DIR: results).
  crashsim check [--ssp FILE] [--controller FMU]
      Loads the system and checks every connection and parameter binding, then exits.
  crashsim scenarios
      Prints the built-in scenarios as JSON (a starting point for your own).

  --ssp FILE         the system (default: dist/crash.ssp)
  --controller FMU   use this controller FMU instead of the system's (same contract variables)
  --step H           communication step for every scenario, s
  --jobs N           scenarios run in parallel (default: the number of cores)";

struct Args {
    command: String,
    ssp: PathBuf,
    out: PathBuf,
    scenarios: Vec<PathBuf>,
    only: Option<Vec<String>>,
    controller: Option<PathBuf>,
    step: Option<f64>,
    jobs: usize,
}

fn parse() -> Result<Args, Error> {
    let mut it = std::env::args().skip(1);
    let command = it.next().ok_or_else(|| Error::new(USAGE))?;
    let mut a = Args {
        command,
        ssp: PathBuf::from("dist/crash.ssp"),
        out: PathBuf::from("results"),
        scenarios: Vec::new(),
        only: None,
        controller: None,
        step: None,
        jobs: std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
    };
    while let Some(flag) = it.next() {
        let mut value = || {
            it.next()
                .ok_or_else(|| Error::new(format!("{flag} needs a value\n{USAGE}")))
        };
        match flag.as_str() {
            "--ssp" => a.ssp = value()?.into(),
            "--out" => a.out = value()?.into(),
            "--scenario" => a.scenarios.push(value()?.into()),
            "--only" => a.only = Some(value()?.split(',').map(str::to_string).collect()),
            "--controller" => a.controller = Some(value()?.into()),
            "--step" => {
                let v = value()?;
                a.step = Some(
                    v.parse()
                        .map_err(|_| Error::new(format!("--step {v}: not a number")))?,
                )
            }
            "--jobs" => {
                let v = value()?;
                a.jobs = v
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| Error::new(format!("--jobs {v}: not a positive integer")))?
            }
            "-h" | "--help" => return Err(Error::new(USAGE)),
            other => return Err(Error::new(format!("unknown argument {other}\n{USAGE}"))),
        }
    }
    Ok(a)
}

fn load(args: &Args) -> Result<(System, Plan), Error> {
    let mut system = System::read(&args.ssp)?;
    if let Some(c) = &args.controller {
        system.replace_fmu("controller", c)?;
    }
    let plan = Plan::new(&system)?;
    Ok((system, plan))
}

fn scenarios(args: &Args) -> Result<Vec<Scenario>, Error> {
    let mut list = if args.scenarios.is_empty() {
        scenario::paper()
    } else {
        let mut v = Vec::new();
        for p in &args.scenarios {
            let text = std::fs::read_to_string(p)
                .map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
            v.push(Scenario::from_json(&text, &p.display().to_string())?);
        }
        v
    };
    if let Some(only) = &args.only {
        for id in only {
            if !list.iter().any(|s| &s.id == id) {
                return Err(Error::new(format!("--only: no scenario {id}")));
            }
        }
        list.retain(|s| only.contains(&s.id));
    }
    Ok(list)
}

fn study(args: &Args) -> Result<(), Error> {
    let list = scenarios(args)?;
    let opts = crashsim::batch::Options {
        ssp: &args.ssp,
        controller: args.controller.as_deref(),
        out: &args.out,
        step: args.step,
        jobs: args.jobs,
    };
    crashsim::batch::run(&opts, &list, || load(args))
}

fn main() {
    if let Some(code) = crashsim::isolate::child_main_if_asked() {
        std::process::exit(code);
    }
    crashsim::logging::init();
    let result = parse().and_then(|args| match args.command.as_str() {
        "study" => study(&args),
        "check" => load(&args).map(|(s, p)| {
            println!(
                "{}: {} components ({}), {} connections: all fit",
                args.ssp.display(),
                p.names.len(),
                p.names.join(", "),
                s.connections.len()
            )
        }),
        "scenarios" => {
            println!(
                "{}",
                serde_json::to_string_pretty(&scenario::paper()).expect("json")
            );
            Ok(())
        }
        other => Err(Error::new(format!("unknown command {other}\n{USAGE}"))),
    });
    if let Err(e) = result {
        eprintln!("crashsim: {e}");
        std::process::exit(1);
    }
}
