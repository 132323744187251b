//! Section 7: the study on one core, commit bf9c86b (before the faster study) against this
//! tree, as `taskset -c 0 crashsim study --jobs 1` runs that alternate, pair by pair.
//!
//! The old version is a `git worktree` of bf9c86b in `target/bench-old/bf9c86b` (made once,
//! then reused), built there with its own target folder: `cargo build --release -p crashsim`
//! and its three FMUs packaged the way its `build.sh` did (`modelDescription/<id>.xml`,
//! `lib<id>.so` built with the `export` feature, `docs/variables-<id>.md`, then
//! `dist/crash.ssp` from `ssp/`). The new one is this tree's `target/release/crashsim` with
//! `dist/crash.ssp` (from `./build.sh`). The figures are reported, never asserted.

use crate::report::format_time;
use crate::{err, Res};
use bench::stats::Summary;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// The commit the study is measured against.
pub const OLD: &str = "bf9c86b";

/// The figures of the section.
pub struct OldVsNew {
    pub old: Summary,
    pub new: Summary,
    /// new / old, pair by pair (wall-clock).
    pub ratio: Summary,
    /// new / old of the CPU time (user + system of the study and its children).
    pub cpu_ratio: Summary,
    /// new `--no-criteria` / old, wall-clock and CPU (the same files as the old study).
    pub lean_ratio: Summary,
    pub lean_cpu_ratio: Summary,
}

fn run(cmd: &mut Command, what: &str) -> Res<()> {
    let out = cmd
        .output()
        .map_err(|e| err(format!("{what}: cannot start: {e}")))?;
    if !out.status.success() {
        return Err(err(format!(
            "{what} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    Ok(())
}

/// The worktree of [`OLD`], made if missing; its crashsim and `dist/crash.ssp` built.
fn prepare_old(root: &Path, progress: &dyn Fn(&str)) -> Res<(PathBuf, PathBuf)> {
    let dir = root.join("target/bench-old").join(OLD);
    if !dir.join("Cargo.toml").exists() {
        progress(&format!("git worktree of {OLD} in {}", dir.display()));
        std::fs::create_dir_all(dir.parent().expect("a parent"))?;
        run(
            Command::new("git")
                .arg("-C")
                .arg(root)
                .args(["worktree", "add", "--detach"])
                .arg(&dir)
                .arg(OLD),
            "git worktree add",
        )?;
    }
    let head = Command::new("git")
        .arg("-C")
        .arg(&dir)
        .args(["rev-parse", "HEAD"])
        .output()?;
    let head = String::from_utf8_lossy(&head.stdout).trim().to_string();
    if !head.starts_with(OLD) {
        return Err(err(format!(
            "{} is at {head}, not {OLD}: remove it (git worktree remove) and rerun",
            dir.display()
        )));
    }
    progress(&format!(
        "building {OLD}'s crashsim and FMUs (the first time: minutes)"
    ));
    run(
        Command::new("cargo")
            .current_dir(&dir)
            .env("CARGO_TARGET_DIR", dir.join("target"))
            .args(["build", "--release", "--locked", "-q", "-p", "crashsim"]),
        "cargo build (old crashsim)",
    )?;
    let ids = ["abs", "vehicle", "occupant"];
    let mut fmu = Command::new("cargo");
    fmu.current_dir(&dir)
        .env("CARGO_TARGET_DIR", dir.join("target/fmu"))
        .args(["build", "--release", "--locked", "-q"]);
    for id in ids {
        fmu.arg("-p").arg(format!("fmu-{id}"));
    }
    let features: Vec<String> = ids.iter().map(|id| format!("fmu-{id}/export")).collect();
    fmu.arg("--features").arg(features.join(","));
    run(&mut fmu, "cargo build (old FMUs)")?;
    // The packaging of the old build.sh (its package and package_ssp).
    let script = r#"
import os, sys, zipfile
root = sys.argv[1]
def zipped(files, out):
    with zipfile.ZipFile(out + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
        for src, name in files:
            z.write(src, name)
    os.replace(out + ".tmp", out)
os.makedirs(os.path.join(root, "dist"), exist_ok=True)
for fmu in ("abs", "vehicle", "occupant"):
    zipped([(os.path.join(root, "modelDescription", fmu + ".xml"), "modelDescription.xml"),
            (os.path.join(root, "target/fmu/release/lib%s.so" % fmu), "binaries/linux64/%s.so" % fmu),
            (os.path.join(root, "docs", "variables-%s.md" % fmu), "documentation/variables.md")],
           os.path.join(root, "dist", fmu + ".fmu"))
res = os.path.join(root, "ssp", "resources")
files = [(os.path.join(root, "ssp", "SystemStructure.ssd"), "SystemStructure.ssd")]
files += [(os.path.join(res, f), "resources/" + f) for f in sorted(os.listdir(res))]
files += [(os.path.join(root, "dist", f + ".fmu"), "resources/%s.fmu" % f) for f in ("abs", "vehicle", "occupant")]
zipped(files, os.path.join(root, "dist", "crash.ssp"))
"#;
    run(
        Command::new("python3").arg("-c").arg(script).arg(&dir),
        "packaging the old FMUs and dist/crash.ssp",
    )?;
    Ok((
        dir.join("target/release/crashsim"),
        dir.join("dist/crash.ssp"),
    ))
}

/// CPU seconds (user + system) of the children waited for so far.
fn children_cpu() -> f64 {
    // SAFETY: getrusage with a valid pointer.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut u) };
    let s = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    s(u.ru_utime) + s(u.ru_stime)
}

/// One `taskset -c 0 crashsim study --jobs 1 EXTRA` into a fresh folder: (wall s, CPU s,
/// summary).
fn study_once(
    exe: &Path,
    ssp: &Path,
    out: &Path,
    extra: &[&str],
) -> Res<(f64, f64, serde_json::Value)> {
    if out.exists() {
        std::fs::remove_dir_all(out)?;
    }
    let cpu0 = children_cpu();
    let t0 = Instant::now();
    let st = Command::new("taskset")
        .args(["-c", "0"])
        .arg(exe)
        .arg("study")
        .arg("--ssp")
        .arg(ssp)
        .arg("--out")
        .arg(out)
        .args(["--jobs", "1"])
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map_err(|e| err(format!("taskset {}: {e}", exe.display())))?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = children_cpu() - cpu0;
    if !st.success() {
        return Err(err(format!("{} study failed ({st})", exe.display())));
    }
    let text = std::fs::read_to_string(out.join("summary.json"))?;
    let summary = serde_json::from_str(&text).map_err(err)?;
    std::fs::remove_dir_all(out)?;
    Ok((wall, cpu, summary))
}

/// The largest relative deviation of the new study's peaks from the old one's, per peak key.
fn peak_deviations(old: &serde_json::Value, new: &serde_json::Value) -> Vec<(String, f64)> {
    let mut dev: Vec<(String, f64)> = Vec::new();
    let Some(scenarios) = old.as_object() else {
        return dev;
    };
    for (id, o) in scenarios {
        let Some(fields) = o.as_object() else {
            continue;
        };
        for (k, v) in fields {
            let (Some(a), Some(b)) = (
                v.get("value").and_then(|x| x.as_f64()),
                new[id][k].get("value").and_then(|x| x.as_f64()),
            ) else {
                continue;
            };
            let d = if a != 0.0 {
                (b - a).abs() / a.abs()
            } else {
                b.abs()
            };
            match dev.iter_mut().find(|(key, _)| key == k) {
                Some(e) => e.1 = e.1.max(d),
                None => dev.push((k.clone(), d)),
            }
        }
    }
    dev
}

/// Runs the section: `runs` triples (old, new, new `--no-criteria`) in rotating order.
pub fn section_old_vs_new(
    md: &mut String,
    root: &Path,
    runs: usize,
    progress: &dyn Fn(&str),
) -> Res<OldVsNew> {
    let (old_exe, old_ssp) = prepare_old(root, progress)?;
    let new_exe = root.join("target/release/crashsim");
    let new_ssp = root.join("dist/crash.ssp");
    for p in [&new_exe, &new_ssp] {
        if !p.exists() {
            return Err(err(format!("{} is missing: run ./build.sh", p.display())));
        }
    }
    let tmp = root.join("target/bench-old/runs");
    std::fs::create_dir_all(&tmp)?;
    let (mut old, mut new, mut ratio, mut cpu_ratio) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut lean_ratio, mut lean_cpu_ratio) = (Vec::new(), Vec::new());
    let mut rows = String::new();
    let mut last = None;
    for k in 0..runs {
        progress(&format!("study bf9c86b vs now, triple {} of {runs}", k + 1));
        // Old, new, and new without the criteria run (what the old study wrote), in an order
        // that rotates from one triple to the next.
        let mut got: [Option<(f64, f64, serde_json::Value)>; 3] = [None, None, None];
        for j in 0..3 {
            let which = (j + k) % 3;
            got[which] = Some(match which {
                0 => study_once(&old_exe, &old_ssp, &tmp.join("old"), &[])?,
                1 => study_once(&new_exe, &new_ssp, &tmp.join("new"), &[])?,
                _ => study_once(&new_exe, &new_ssp, &tmp.join("lean"), &["--no-criteria"])?,
            });
        }
        let [Some(o), Some(n), Some(l)] = got else {
            return Err(err("a study run is missing"));
        };
        let _ = writeln!(
            rows,
            "| {} | {} | {} | {:.3} | {} | {:.3} | {} | {} | {:.3} | {} | {:.3} |",
            k + 1,
            format_time(o.0),
            format_time(n.0),
            n.0 / o.0,
            format_time(l.0),
            l.0 / o.0,
            format_time(o.1),
            format_time(n.1),
            n.1 / o.1,
            format_time(l.1),
            l.1 / o.1
        );
        old.push(o.0);
        new.push(n.0);
        ratio.push(n.0 / o.0);
        cpu_ratio.push(n.1 / o.1);
        lean_ratio.push(l.0 / o.0);
        lean_cpu_ratio.push(l.1 / o.1);
        last = Some((o.2, n.2));
    }
    let res = OldVsNew {
        old: Summary::of(&old),
        new: Summary::of(&new),
        ratio: Summary::of(&ratio),
        cpu_ratio: Summary::of(&cpu_ratio),
        lean_ratio: Summary::of(&lean_ratio),
        lean_cpu_ratio: Summary::of(&lean_cpu_ratio),
    };
    md.push_str("## 7. The study on one core: bf9c86b vs now\n\n");
    let _ = writeln!(
        md,
        "`taskset -c 0 crashsim study --jobs 1` (validation and cases 1-5, CSVs, criteria runs, \
         ISO-MME; the old one a child process per scenario, the new one a worker process), \
         commit {OLD} (built in \
         `target/bench-old/{OLD}`) against this tree, and this tree's study with \
         `--no-criteria` (\"lean\": the 1 ms CSVs and the peaks, the files the old study \
         wrote; the criteria run came after it), {runs} triples in rotating order. Wall-clock \
         and CPU time (user + system of the study and its children; the machine is shared, so \
         the CPU ratio is the steadier one; the wall time includes the `fsync` of every result \
         file, which the old study did not do). Target: new / old <= 0.1.\n"
    );
    md.push_str(
        "| run | old wall | new wall | new / old | lean wall | lean / old | old CPU | new CPU | \
         new / old (CPU) | lean CPU | lean / old (CPU) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    md.push_str(&rows);
    let _ = writeln!(
        md,
        "| median | {} | {} | {:.3} | | {:.3} | | | {:.3} | | {:.3} |\n",
        format_time(res.old.median),
        format_time(res.new.median),
        res.ratio.median,
        res.lean_ratio.median,
        res.cpu_ratio.median,
        res.lean_cpu_ratio.median
    );
    if let Some((o, n)) = last {
        md.push_str(
            "Largest deviation of each peak of the new study from the old one over the \
             scenarios (the initial-speed search now stops within 2e-3 m/s of the impact \
             speed, so in the ABS cases it resolves another v0 of the same band; see \
             docs/benchmarks.md):\n\n| peak | largest deviation |\n|---|---|\n",
        );
        for (k, d) in peak_deviations(&o, &n) {
            let _ = writeln!(md, "| {k} | {:.3} % |", 100.0 * d);
        }
        md.push('\n');
    }
    Ok(res)
}
