//! `bench`: every benchmark of docs/benchmarks.md, written to one Markdown report.
//!
//!     cargo run --release -p bench --bin bench -- --out results/bench.md
//!
//! Options: `--study-runs N` (paired study runs, default 5), `--sweep-reps N` (default 3),
//! `--old-vs-new-runs N` (default 5), `--only-old-vs-new`, `--no-fmpy`, `--help`. `--child-length ...` is internal (one simulation length in a child
//! process, for its peak RSS).
//!
//! One module per section of the report: [`internal`] (1), [`do_step`] (2), [`study`] (3-4),
//! [`fmpy`] (3b), [`sweep`] (5), [`length`] (5b), [`allocations`] (6), [`old_vs_new`] (7). [`models`] holds the model
//! values that sections 1 and 2 share, [`report`] the formatting and the targets.

mod allocations;
mod do_step;
mod fmpy;
mod internal;
mod length;
mod models;
mod old_vs_new;
mod report;
mod study;
mod sweep;

use bench::mono::Mono;
use bench::stats::{Config, Summary};
use do_step::StepRow;
use report::{format_time, Limit, Target};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use study::StudyResult;

type Res<T> = Result<T, crashsim::Error>;

fn err(e: impl std::fmt::Display) -> crashsim::Error {
    crashsim::Error::new(e.to_string())
}

const USAGE: &str = "\
usage: bench [--out FILE] [--study-runs N] [--sweep-reps N] [--old-vs-new-runs N]
             [--only-old-vs-new] [--no-fmpy]

Runs every benchmark of docs/benchmarks.md (needs dist/ from ./build.sh) and writes the report.

  --out FILE        the Markdown report (default results/bench.md)
  --study-runs N    paired whole-study runs, co-simulated and monolithic (default 5)
  --sweep-reps N    repetitions of each sweep configuration, and children per simulated
                    length (default 3)
  --old-vs-new-runs N  one-core studies of commit bf9c86b, this tree and this tree with
                    --no-criteria, in rotating order (default 5 of each)
  --only-old-vs-new just that section (7): builds bf9c86b in target/bench-old the first time
  --no-fmpy         skip the fmpy master (section 3b)
  --help            this text
";

/// The command line.
struct Options {
    out: PathBuf,
    study_runs: usize,
    sweep_reps: usize,
    fmpy: bool,
    old_vs_new_runs: usize,
    only_old_vs_new: bool,
}

impl Options {
    fn parse(args: &[String], root: &Path) -> Res<Options> {
        let mut o = Options {
            out: root.join("results/bench.md"),
            study_runs: 5,
            sweep_reps: 3,
            fmpy: true,
            old_vs_new_runs: 5,
            only_old_vs_new: false,
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = || {
                it.next()
                    .ok_or_else(|| err(format!("{a} needs a value (see --help)")))
            };
            match a.as_str() {
                "--out" => o.out = PathBuf::from(value()?),
                "--study-runs" => o.study_runs = at_least_one(a, value()?)?,
                "--sweep-reps" => o.sweep_reps = at_least_one(a, value()?)?,
                "--no-fmpy" => o.fmpy = false,
                "--old-vs-new-runs" => o.old_vs_new_runs = at_least_one(a, value()?)?,
                "--only-old-vs-new" => o.only_old_vs_new = true,
                other => return Err(err(format!("unknown option {other:?} (see --help)"))),
            }
        }
        Ok(o)
    }
}

fn at_least_one(option: &str, value: &str) -> Res<usize> {
    match value.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(err(format!(
            "{option} {value:?}: must be a whole number >= 1"
        ))),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        print!("{USAGE}");
        return;
    }
    if args.iter().any(|a| a == "--child-length") {
        if let Err(e) = length::child_main(&args) {
            eprintln!("bench child: {e}");
            std::process::exit(1);
        }
        return;
    }
    let root = bench::root();
    if let Err(e) = Options::parse(&args, &root).and_then(|o| real_main(&o, &root)) {
        eprintln!("bench: {e}");
        std::process::exit(1);
    }
}

/// What the targets and the report's head need from the sections.
struct Figures {
    steps: Vec<StepRow>,
    study: StudyResult,
    projected: Option<f64>,
    speedup: f64,
    dask_speedup: f64,
    linear: f64,
    rss: f64,
    allocs: u64,
    old_vs_new: old_vs_new::OldVsNew,
}

fn real_main(o: &Options, root: &Path) -> Res<()> {
    let t_all = Instant::now();
    let started = report::machine();
    let progress = |what: &str| eprintln!("[{:6.1} s] {what}", t_all.elapsed().as_secs_f64());
    let mut body = String::new();
    if o.only_old_vs_new {
        let r = old_vs_new::section_old_vs_new(&mut body, root, o.old_vs_new_runs, &progress)?;
        let mut md = format!(
            "# Benchmarks: section 7 only\n\nMachine: {started}. Generated by `cargo run \
             --release -p bench --bin bench -- --only-old-vs-new`.\n\n"
        );
        report::targets_table(&mut md, &old_vs_new_targets(&r));
        md.push('\n');
        md.push_str(&body);
        return write_report(&o.out, &md, &progress);
    }
    let figures = run_sections(&mut body, o, root, &progress)?;
    let mut md = String::new();
    md.push_str("# Benchmarks\n\n");
    let _ = writeln!(
        md,
        "Machine: {started}. Total bench time {:.0} s. Generated by `cargo run --release -p bench \
         --bin bench -- --out {}`; see docs/benchmarks.md for what each figure means. Figures are \
         wall-clock and the machine is shared: treat spreads above a few percent as noise.\n",
        t_all.elapsed().as_secs_f64(),
        o.out.strip_prefix(root).unwrap_or(&o.out).display()
    );
    report::targets_table(&mut md, &targets(&figures));
    if let Some(p) = figures.projected {
        let _ = writeln!(
            md,
            "\nWhole study: Rust co-simulation {}, monolithic {}, fmpy master {} (projected).\n",
            format_time(figures.study.cosim.median),
            format_time(figures.study.mono.median),
            format_time(p)
        );
    } else {
        md.push('\n');
    }
    md.push_str(&body);
    write_report(&o.out, &md, &progress)
}

/// Writes the report `md` to `out` (its folder made if missing) and says so.
fn write_report(out: &Path, md: &str, progress: &dyn Fn(&str)) -> Res<()> {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(out, md)?;
    progress(&format!("wrote {}", out.display()));
    Ok(())
}

/// Every section in report order, written to `body`.
fn run_sections(
    body: &mut String,
    o: &Options,
    root: &Path,
    progress: &dyn Fn(&str),
) -> Res<Figures> {
    let cfg = Config::QUICK;
    let (system, plan) = bench::load_study()?;
    let m = Mono::new(&system, &plan)?;
    progress("1. internal steps");
    internal::section_internal(body, &cfg);
    progress("2. fmi2DoStep via C ABI vs in-process");
    let steps = do_step::section_do_step(body, &cfg, root)?;
    progress("3-4. study: co-simulated vs monolithic");
    let st = study::section_study(body, &plan, &m, o.study_runs)?;
    let projected = if o.fmpy {
        progress("3b. fmpy master");
        fmpy::section_fmpy(body, root, &st, 2)
    } else {
        body.push_str("## 3b. fmpy master\n\nSkipped (`--no-fmpy`).\n\n");
        None
    };
    progress("5. sweep");
    let (speedup, dask_speedup) = sweep::section_sweep(body, root, o.sweep_reps)?;
    progress("5b. simulated length and peak RSS (child processes)");
    let (linear, rss) = length::section_length(body, &st, o.sweep_reps)?;
    progress("6. allocations");
    let allocs = allocations::section_alloc(body);
    progress("7. study on one core: bf9c86b vs now");
    let old_vs_new = old_vs_new::section_old_vs_new(body, root, o.old_vs_new_runs, progress)?;
    Ok(Figures {
        steps,
        study: st,
        projected,
        speedup,
        dask_speedup,
        linear,
        rss,
        allocs,
        old_vs_new,
    })
}

/// Two medians as `a vs b`.
fn versus(a: &Summary, b: &Summary) -> String {
    format!("{} vs {}", format_time(a.median), format_time(b.median))
}

/// The targets table's lines, from the figures.
fn targets(f: &Figures) -> Vec<Target> {
    let st = &f.study;
    let mut targets = vec![Target::new(
        "co-simulated study / monolithic study",
        st.ratio.median,
        Limit::AtMost(1.10),
        format!(
            "{}, results {}",
            versus(&st.cosim, &st.mono),
            if st.identical {
                "bit-identical"
            } else {
                "DIFFER"
            }
        ),
    )];
    for r in f.steps.iter().filter(|r| r.h == 1e-3) {
        targets.push(Target::new(
            format!(
                "{} fmi2DoStep(1e-3) via C ABI / in-process same span",
                r.fmu
            ),
            r.ratio.median,
            Limit::AtMost(1.05),
            format!(
                "{} (+{} per call)",
                versus(&r.abi, &r.inproc),
                format_time(r.abi.median - r.inproc.median)
            ),
        ));
    }
    targets.extend([
        Target::new(
            "crashsim sweep, 100 runs: throughput 2 workers / 1 worker",
            f.speedup,
            Limit::AtLeast(1.8),
            "section 5",
        ),
        Target::new(
            "Dask sweep, 100 runs: throughput 2 workers / 1 worker",
            f.dask_speedup,
            Limit::AtLeast(1.7),
            "section 5",
        ),
        Target::new(
            "peak RSS, 8 s / 0.8 s simulated (10× longer)",
            f.rss,
            Limit::AtMost(1.10),
            "",
        ),
        Target::new(
            "cost per simulated second, 8 s / 0.5 s (linear = 1)",
            f.linear,
            Limit::AtMost(1.10),
            "linearity check (not one of the four brief targets; 10 % tolerance)",
        ),
        Target::new(
            "heap allocations in 43 000 fmi2DoStep calls (logging off)",
            f.allocs as f64,
            Limit::AtMost(0.0),
            "",
        ),
    ]);
    targets.extend(old_vs_new_targets(&f.old_vs_new));
    targets
}

/// The targets of section 7: the study on one core, now / bf9c86b, making the files the old
/// study made (`--no-criteria`), and (reported beside it) with the criteria run added since.
fn old_vs_new_targets(r: &old_vs_new::OldVsNew) -> [Target; 2] {
    [
        Target::new(
            format!(
                "study on one core, now --no-criteria (the old study's files) / {}",
                old_vs_new::OLD
            ),
            r.lean_ratio.median,
            Limit::AtMost(0.1),
            format!("wall; CPU time ratio {:.3}", r.lean_cpu_ratio.median),
        ),
        Target::new(
            format!(
                "study on one core with the criteria run, now / {}",
                old_vs_new::OLD
            ),
            r.ratio.median,
            Limit::AtMost(0.1),
            format!(
                "{} (CPU time ratio {:.3}); the criteria run (10 kHz after the impact, ISO-MME, \
                 HIC) is work the old study did not do",
                versus(&r.new, &r.old),
                r.cpu_ratio.median
            ),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Res<Options> {
        let args: Vec<String> = args.iter().map(|a| a.to_string()).collect();
        Options::parse(&args, Path::new("/root"))
    }

    #[test]
    fn options_have_defaults_and_refuse_bad_values() {
        let o = parse(&[]).unwrap();
        assert_eq!(o.out, Path::new("/root/results/bench.md"));
        assert_eq!((o.study_runs, o.sweep_reps, o.fmpy), (5, 3, true));
        assert_eq!((o.old_vs_new_runs, o.only_old_vs_new), (5, false));
        let o = parse(&["--study-runs", "2", "--no-fmpy", "--out", "x.md"]).unwrap();
        assert_eq!(o.out, Path::new("x.md"));
        assert_eq!((o.study_runs, o.sweep_reps, o.fmpy), (2, 3, false));
        let e = |args: &[&str]| parse(args).err().expect("refused").to_string();
        assert!(
            e(&["--sweep-reps", "0"]).contains("--sweep-reps \"0\": must be a whole number >= 1")
        );
        assert!(e(&["--study-runs", "two"]).contains("--study-runs \"two\""));
        assert!(e(&["--out"]).contains("--out needs a value"));
        assert!(e(&["--fast"]).contains("unknown option \"--fast\""));
    }

    #[test]
    fn times_are_written_in_their_unit() {
        assert_eq!(format_time(12.34e-9), "12.3 ns");
        assert_eq!(format_time(4.567e-6), "4.57 µs");
        assert_eq!(format_time(-7.891e-3), "-7.89 ms");
        assert_eq!(format_time(1.234), "1.23 s");
    }
}
