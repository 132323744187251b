//! `crashsim`: runs the crash study (or any scenario) from the SSP system and its FMUs.

use crashsim::cosim::Plan;
use crashsim::scenario::{self, Scenario};
use crashsim::ssd::System;
use crashsim::study::{self, Outcome};
use crashsim::Error;
use std::path::{Path, PathBuf};

const USAGE: &str = "usage:
  crashsim study [--ssp FILE] [--out DIR] [--scenario FILE.json ...] [--only ID,ID] [--controller FMU] [--step H] [--jobs N]
      Runs the scenarios (default: the paper's validation run and cases 1-5) and writes
      DIR/<id>.csv, DIR/<id>.ssv, DIR/summary.json and DIR/summary.md (default DIR: results).
  crashsim check [--ssp FILE] [--controller FMU]
      Loads the system and checks every connection and parameter binding, then exits.
  crashsim scenarios
      Prints the built-in scenarios as JSON (a starting point for your own).
  crashsim criteria FILE.csv [--t0 T] [--prefiltered]
      Prints the injury criteria of a run's CSV as JSON (hic15, hic36, chest_3ms_g, nij, olc_g
      with their windows or times, after time zero T, default the first sample). Needs a `time`
      column sampled every 1e-4 s or finer (the study writes DIR/<id>_10khz.csv) and
      occupant.head_acceleration, occupant.chest_acceleration (m/s²); Nij needs
      occupant.neck_axial_force and occupant.neck_moment, OLC vehicle.v. The channels are
      filtered as SAE J211 / ISO 6487 prescribe; --prefiltered takes them as they are (already
      filtered), at any sample interval.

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
    let (_system, plan) = load(args)?;
    std::fs::create_dir_all(&args.out)?;
    let out: &Path = &args.out;
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: std::sync::Mutex<Vec<Option<Result<Outcome, Error>>>> =
        std::sync::Mutex::new((0..list.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..args.jobs.min(list.len()).max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                let Some(sc) = list.get(i) else { break };
                let t0 = std::time::Instant::now();
                let r = study::run_scenario(&plan, sc, Some(&out.join(format!("{}.csv", sc.id))), args.step);
                if let Ok(o) = &r {
                    eprintln!(
                        "{}: v0 = {:.6} m/s, impact {:.6} m/s, max crush {:.4} m, residual {:.1e} ({:.1} s)",
                        sc.id,
                        o.resolved.v0,
                        o.resolved.impact_speed,
                        o.peaks[0].1.value,
                        o.energy_residual,
                        t0.elapsed().as_secs_f64()
                    );
                }
                results.lock().expect("results")[i] = Some(r);
            });
        }
    });
    let mut outcomes = Vec::new();
    for r in results.into_inner().expect("results").into_iter().flatten() {
        outcomes.push(r?);
    }
    for o in &outcomes {
        std::fs::write(
            out.join(format!("{}.ssv", o.scenario.id)),
            study::resolved_ssv(o),
        )?;
    }
    let json = serde_json::to_string_pretty(&study::summary_json(&outcomes)).expect("json");
    std::fs::write(out.join("summary.json"), json + "\n")?;
    std::fs::write(out.join("summary.md"), study::summary_markdown(&outcomes))?;
    println!("{}", study::summary_markdown(&outcomes));
    println!(
        "wrote {}/summary.json, summary.md and one CSV per scenario",
        out.display()
    );
    Ok(())
}

/// `crashsim criteria FILE.csv [--t0 T]`: the criteria of a CSV as JSON on stdout.
fn criteria_command(args: &[String]) -> Result<(), Error> {
    let mut file = None;
    let mut t0 = None;
    let mut prefiltered = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--t0" => {
                let v = it
                    .next()
                    .ok_or_else(|| Error::new(format!("--t0 needs a value\n{USAGE}")))?;
                t0 = Some(
                    v.parse::<f64>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| Error::new(format!("--t0 {v}: not a finite number")))?,
                );
            }
            "--prefiltered" => prefiltered = true,
            "-h" | "--help" => return Err(Error::new(USAGE)),
            f if file.is_none() && !f.starts_with("--") => file = Some(PathBuf::from(f)),
            other => return Err(Error::new(format!("unknown argument {other}\n{USAGE}"))),
        }
    }
    let file = file.ok_or_else(|| Error::new(format!("criteria needs a CSV file\n{USAGE}")))?;
    let what = |e: criteria::Error| Error::new(format!("{}: {e}", file.display()));
    let tab = criteria::csv::Table::read(&file).map_err(what)?;
    let ch = criteria::report::Channels::from_table(&tab, t0).map_err(what)?;
    let report = criteria::report::evaluate_with(&ch, prefiltered).map_err(what)?;
    println!(
        "{}",
        serde_json::to_string_pretty(&report.to_json()).expect("json")
    );
    Ok(())
}

fn main() {
    crashsim::logging::init();
    let argv: Vec<String> = std::env::args().skip(1).collect();
    if argv.first().map(String::as_str) == Some("criteria") {
        if let Err(e) = criteria_command(&argv[1..]) {
            eprintln!("crashsim: {e}");
            std::process::exit(1);
        }
        return;
    }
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
