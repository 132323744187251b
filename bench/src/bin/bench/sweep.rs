//! Section 5: sweep throughput on 100 runs, `crashsim sweep` on 1 and 2 worker processes and
//! the Dask master (`python -m crashsim_fmpy.sweep --local N`) on 1 and 2 Dask workers.
//! Reported, never asserted (the targets table marks the ratios).

use crate::report::format_time;
use crate::Res;
use bench::stats::Summary;
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Runs of the benchmark's sweep.
pub const RUNS: usize = 100;

/// The benchmark's sweep: cases 1-5 × 20 impact speeds over 8-20 m/s, each as the paper's cases
/// run (1.5 s of control before the impact, so with the initial-speed search), 0.4 s after the
/// impact, with its criteria run: the runs of a design study.
fn spec_json() -> String {
    let speeds: Vec<String> = (0..RUNS / 5)
        .map(|k| format!("{:?}", 8.0 + 12.0 * k as f64 / (RUNS / 5 - 1) as f64))
        .collect();
    format!(
        r#"{{"base": {{"id": "bench", "title": "bench sweep", "case": 1, "impact_speed": 10, "precrash_time": 1.5}},
            "vary": {{"case": [1, 2, 3, 4, 5], "impact_speed": [{}]}}, "design": "grid"}}"#,
        speeds.join(", ")
    )
}

/// CPU seconds (user + system) of this process's waited-for children and their waited-for
/// children (`cutime + cstime` of /proc/self/stat, in USER_HZ = 100 ticks a second).
fn children_cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command name (which is in parentheses and may hold spaces).
    let rest = s.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = rest
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    // cutime and cstime are fields 16 and 17 of the line, 14 and 15 after the name.
    (f.get(13).unwrap_or(&0.0) + f.get(14).unwrap_or(&0.0)) / 100.0
}

/// Wall seconds of one sweep into a fresh folder: `crashsim sweep --jobs n`, or (with `py`)
/// the Dask master on a LocalCluster of n workers, timed from its own report (the cluster's
/// start and the final write excluded, the time of the runs on the cluster).
fn one(root: &Path, spec: &Path, dir: &Path, n: usize, py: Option<&Path>) -> Res<(f64, f64)> {
    let crashsim = root.join("target/release/crashsim");
    let ssp = root.join("dist/crash.ssp");
    let _ = std::fs::remove_dir_all(dir);
    let (t0, c0) = (Instant::now(), children_cpu());
    let mut cmd = match py {
        None => {
            let mut c = Command::new(&crashsim);
            c.arg("sweep").arg(spec).arg("--jobs").arg(n.to_string());
            c
        }
        Some(py) => {
            let mut c = Command::new(py);
            c.args(["-m", "crashsim_fmpy.sweep"])
                .arg(spec)
                .arg("--local")
                .arg(n.to_string())
                .arg("--crashsim")
                .arg(&crashsim)
                .env("PYTHONPATH", root.join("python"));
            c
        }
    };
    let o = cmd
        .arg("--ssp")
        .arg(&ssp)
        .arg("--out")
        .arg(dir)
        .output()
        .map_err(crate::err)?;
    let wall = t0.elapsed().as_secs_f64();
    // The cores the whole run got: CPU over its wall time (the Dask master's start included).
    let cores = (children_cpu() - c0) / wall;
    let _ = std::fs::remove_dir_all(dir);
    if !o.status.success() {
        return Err(crate::err(format!(
            "the benchmark's sweep failed: {}",
            String::from_utf8_lossy(&o.stderr)
        )));
    }
    if py.is_none() {
        return Ok((wall, cores));
    }
    // "N runs (N made on the cluster in X s), ..."
    let out = String::from_utf8_lossy(&o.stdout);
    out.split("on the cluster in ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .map(|t| (t, cores))
        .ok_or_else(|| crate::err(format!("no time in the Dask master's report: {out}")))
}

/// Throughput (runs per second, medians of `reps` pairwise repetitions) on 1 and 2 of
/// `crashsim sweep`'s workers and of Dask workers; returns the two ratios 2/1 (NaN where not
/// measured).
pub fn section_sweep(md: &mut String, root: &Path, reps: usize) -> Res<(f64, f64)> {
    md.push_str("## 5. Sweep throughput: crashsim sweep and Dask, 1 and 2 workers\n\n");
    let _ = write!(
        md,
        "{RUNS} runs: cases 1-5 × 20 impact speeds over 8-20 m/s, each as the paper's cases run \
         (1.5 s of control before the impact, with the initial-speed search), 0.4 s after the \
         impact and its criteria run (10 kHz), one row each. `crashsim sweep --jobs N` (N worker processes, each loading \
         the system once) and `python -m crashsim_fmpy.sweep --local N` (a Dask LocalCluster of N \
         worker processes, each task a chunk of runs through `crashsim sweep-worker`; timed from \
         the master's own report, the runs on the cluster only: the cluster's start, about 2 s, \
         and the final write are not in it). The two Ns alternate within each repetition; \
         medians of {reps}. Cores obtained: the CPU time of all the run's processes over its \
         wall time; where 2 workers obtain little more than 1 core, the ratio measures the other \
         processes on the machine (with the kernel's autogroup scheduling, CPU is shared per \
         session, whatever the number of processes in it), not the sweep.\n\n"
    );
    let crashsim = root.join("target/release/crashsim");
    if !crashsim.is_file() {
        md.push_str("Not measured: `target/release/crashsim` is missing (`./build.sh`).\n\n");
        return Ok((f64::NAN, f64::NAN));
    }
    let work = std::env::temp_dir().join(format!("bench-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(crate::err)?;
    let r = measure(md, root, &work, reps);
    let _ = std::fs::remove_dir_all(&work);
    r
}

fn measure(md: &mut String, root: &Path, work: &Path, reps: usize) -> Res<(f64, f64)> {
    let spec = work.join("spec.json");
    std::fs::write(&spec, spec_json()).map_err(crate::err)?;
    let py = root.join(".venv/bin/python");
    let dask = py.is_file()
        && Command::new(&py)
            .args(["-c", "import dask.distributed"])
            .status()
            .is_ok_and(|s| s.success());
    md.push_str("| master | workers | wall (median) | spread | runs/s | cores obtained | 2 workers / 1 worker |\n|---|---|---|---|---|---|---|\n");
    let mut ratios = (f64::NAN, f64::NAN);
    let masters: &[(&str, Option<&Path>)] = if dask {
        &[("crashsim sweep", None), ("Dask", Some(py.as_path()))]
    } else {
        &[("crashsim sweep", None)]
    };
    for (k, (name, py)) in masters.iter().enumerate() {
        let (mut w1, mut w2, mut c1, mut c2) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for _ in 0..reps {
            let (w, c) = one(root, &spec, &work.join("out"), 1, *py)?;
            w1.push(w);
            c1.push(c);
            let (w, c) = one(root, &spec, &work.join("out"), 2, *py)?;
            w2.push(w);
            c2.push(c);
        }
        let (s1, s2) = (Summary::of(&w1), Summary::of(&w2));
        let cores = [Summary::of(&c1).median, Summary::of(&c2).median];
        let ratio = s1.median / s2.median;
        if k == 0 {
            ratios.0 = ratio;
        } else {
            ratios.1 = ratio;
        }
        for (n, s) in [(1, &s1), (2, &s2)] {
            let _ = writeln!(
                md,
                "| {name} | {n} | {} | ±{:.1} % | {:.1} | {:.2} | {} |",
                format_time(s.median),
                s.iqr_pct() / 2.0,
                RUNS as f64 / s.median,
                cores[n - 1],
                if n == 2 {
                    format!("{ratio:.2}×")
                } else {
                    String::new()
                }
            );
        }
    }
    if !dask {
        md.push_str("\nDask: not measured (`.venv` has no dask.distributed: `pip install -r tests/requirements.txt`).\n");
    }
    md.push('\n');
    Ok(ratios)
}
