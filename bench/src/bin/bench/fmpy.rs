//! Section 3b: the fmpy master (python/crashsim_fmpy) on the final run of each scenario, in a
//! Python child process.

use crate::report::{format_time, row_time, TIME_HEAD};
use crate::study::StudyResult;
use bench::stats::Summary;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The fmpy master (python/crashsim_fmpy) on the final run of each scenario.
pub fn section_fmpy(md: &mut String, root: &Path, study: &StudyResult, reps: usize) -> Option<f64> {
    md.push_str("## 3b. The same through the fmpy master\n\n");
    let py = root.join(".venv/bin/python");
    if !root.join("python/crashsim_fmpy").is_dir() || !py.is_file() {
        md.push_str("Not available yet (`python/crashsim_fmpy` or `.venv` missing).\n\n");
        return None;
    }
    let mut runs = String::from("[");
    for (k, o) in study.outcomes.iter().enumerate() {
        let _ = write!(
            runs,
            "{}{{\"id\":\"{}\",\"case\":{},\"v0\":{:?},\"barrier\":{:?},\"stop\":{:?},\"step\":{:?},\"crush\":{:?}}}",
            if k > 0 { "," } else { "" },
            o.scenario.id,
            o.scenario.case,
            o.resolved.v0,
            o.resolved.barrier_distance,
            o.scenario.stop_time(),
            o.scenario.communication_step,
            o.peaks[0].1.value
        );
    }
    runs.push(']');
    let script = r#"
import json, sys, time
sys.path.insert(0, "python")
from crashsim_fmpy import load_system, run
runs, reps = json.loads(sys.argv[1]), int(sys.argv[2])
system = load_system("dist/crash.ssp")
out = []
try:
    for rep in range(reps):
        for r in runs:
            ov = {("controller", "case"): r["case"], ("vehicle", "v0"): r["v0"],
                  ("vehicle", "barrier_distance"): r["barrier"]}
            t0 = time.perf_counter()
            cols, rows = run(system, ov, start=0.0, stop=r["stop"], step=r["step"])
            dt = time.perf_counter() - t0
            crush = float(rows[:, cols.index("vehicle.crush")].max())
            out.append({"id": r["id"], "secs": dt, "steps": len(rows) - 1,
                        "same_crush": crush == r["crush"]})
finally:
    system.close()
print(json.dumps(out))
"#;
    let t0 = Instant::now();
    let res = std::process::Command::new(&py)
        .current_dir(root)
        .args(["-c", script, &runs, &reps.to_string()])
        .output();
    let out = match res {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).to_string(),
        Ok(o) => {
            let _ = writeln!(
                md,
                "The fmpy run failed: {}\n",
                String::from_utf8_lossy(&o.stderr)
                    .lines()
                    .last()
                    .unwrap_or("")
            );
            return None;
        }
        Err(e) => {
            let _ = writeln!(md, "Could not start {}: {e}\n", py.display());
            return None;
        }
    };
    let wall = t0.elapsed().as_secs_f64();
    // Tiny JSON reader for the fields we wrote.
    let mut per_step = Vec::new();
    let mut steps_total = 0u64;
    let mut secs_total = 0.0;
    let mut same = true;
    for item in out.split('{').skip(1) {
        let field = |k: &str| -> Option<&str> {
            let i = item.find(&format!("\"{k}\": "))? + k.len() + 4;
            Some(item[i..].split([',', '}']).next()?.trim())
        };
        let secs: f64 = field("secs")
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::NAN);
        let steps: u64 = field("steps").and_then(|s| s.parse().ok()).unwrap_or(1);
        same &= field("same_crush") == Some("true");
        per_step.push(secs / steps as f64);
        steps_total += steps;
        secs_total += secs;
    }
    if per_step.is_empty() {
        md.push_str("The fmpy run gave no timings.\n\n");
        return None;
    }
    let s = Summary::of(&per_step);
    let projected = s.median * study.work.steps as f64;
    let rust_per = study.cosim.median / study.work.steps as f64;
    let _ = writeln!(
        md,
        "`python/crashsim_fmpy.run` (fmpy 2 `FMU2Slave`, same FMUs, same Gauss-Seidel sequence) on \
         the final run of each of the 6 scenarios with the Rust-resolved `v0` and barrier, {reps} \
         repetitions ({steps_total} communication steps, {:.1} s inside `run`, {:.1} s with \
         start-up). The Python master has no initial-speed search of its own, so the whole-study \
         figure is projected: seconds per communication step × the study's {} steps. Same max \
         crush as the Rust master on every run: {}.\n",
        secs_total,
        wall,
        study.work.steps,
        if same { "yes (bit-identical)" } else { "NO" }
    );
    md.push_str(TIME_HEAD);
    row_time(md, "fmpy master, per communication step", &s);
    let _ = writeln!(
        md,
        "| fmpy master, whole study (projected) | {} | | | | |\n| Rust master, per communication step (study) | {} | | | | |\n\nfmpy / Rust master: {:.1}× per communication step.\n",
        format_time(projected),
        format_time(rust_per),
        s.median / rust_per
    );
    Some(projected)
}
