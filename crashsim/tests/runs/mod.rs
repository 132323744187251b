//! Helpers of the study tests that run the `crashsim` binary (result folders, isolation): short scenarios, a
//! study started in the background and read until a scenario has finished, folder snapshots.
//! Uses the packaged `dist/crash.ssp` and `dist/fixtures/*.fmu` (run `./build.sh` first).

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStderr, Command, Output, Stdio};

pub fn dist(rel: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../dist")
        .join(rel);
    assert!(
        p.exists(),
        "{} is missing: run ./build.sh first",
        p.display()
    );
    p
}

/// A scenario file in `dir`: `case`, 10 m/s at the barrier after `precrash` s of control (0:
/// no search), `after` s after the impact, and `parameters` (a JSON object).
pub fn scenario_file(
    dir: &Path,
    id: &str,
    case: i32,
    precrash: f64,
    after: f64,
    parameters: &str,
) -> PathBuf {
    let p = dir.join(format!("{id}.json"));
    std::fs::write(
        &p,
        format!(
            r#"{{"id":"{id}","title":"Scenario {id}","case":{case},"impact_speed":10,"precrash_time":{precrash},"after_impact":{after},"parameters":{parameters}}}"#
        ),
    )
    .unwrap();
    p
}

/// A short scenario: `case`, the barrier at t = 0, 0.05 s after the impact (51 rows).
pub fn short(dir: &Path, id: &str, case: i32) -> PathBuf {
    short_with(dir, id, case, "{}")
}

/// A short scenario (as [`short`]) with `parameters` (a JSON object).
pub fn short_with(dir: &Path, id: &str, case: i32, parameters: &str) -> PathBuf {
    scenario_file(dir, id, case, 0.0, 0.05, parameters)
}

/// A scenario that takes seconds: 1.5 s of ABS braking before the impact (an initial-speed
/// search of about ten runs), 0.4 s after.
pub fn slow(dir: &Path, id: &str) -> PathBuf {
    scenario_file(dir, id, 2, 1.5, 0.4, "{}")
}

/// `crashsim study --ssp dist/crash.ssp --out OUT --jobs JOBS [--scenario F ...] EXTRA` with
/// `TMPDIR=tmp` (the folder must stay empty).
pub fn study_command(
    out: &Path,
    scenarios: &[PathBuf],
    jobs: usize,
    extra: &[&str],
    tmp: &Path,
) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_crashsim"));
    c.arg("study")
        .arg("--ssp")
        .arg(dist("crash.ssp"))
        .arg("--out")
        .arg(out)
        .arg("--jobs")
        .arg(jobs.to_string());
    for s in scenarios {
        c.arg("--scenario").arg(s);
    }
    c.args(extra).env("TMPDIR", tmp).stdin(Stdio::null());
    c
}

pub fn run(mut c: Command) -> Output {
    c.output().expect("crashsim runs")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A study running in the background, its stderr read line by line.
pub struct Background {
    pub child: Child,
    lines: BufReader<ChildStderr>,
    pub seen: String,
}

impl Background {
    pub fn start(mut c: Command) -> Background {
        let mut child = c
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("crashsim starts");
        let lines = BufReader::new(child.stderr.take().unwrap());
        Background {
            child,
            lines,
            seen: String::new(),
        }
    }

    /// Reads stderr until a scenario has finished (its line "<id>: v0 = ..."): the study is
    /// then mid-run, with its lock and its staging folder. Returns the scenario's id.
    pub fn wait_for_a_finished_scenario(&mut self) -> String {
        loop {
            let mut line = String::new();
            let n = self.lines.read_line(&mut line).unwrap();
            assert!(
                n > 0,
                "the study ended before a scenario finished:\n{}",
                self.seen
            );
            self.seen.push_str(&line);
            if let Some((id, _)) = line.split_once(": v0 = ") {
                return id.to_string();
            }
        }
    }

    /// Reads the rest of stderr and waits for the end.
    pub fn finish(mut self) -> (std::process::ExitStatus, String) {
        let mut rest = String::new();
        use std::io::Read;
        self.lines.read_to_string(&mut rest).unwrap();
        self.seen.push_str(&rest);
        (self.child.wait().unwrap(), self.seen)
    }
}

/// Every file under `dir` (relative path → bytes), symlinks as `-> target`.
pub fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut m = BTreeMap::new();
    fn walk(root: &Path, dir: &Path, m: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let e = e.unwrap();
            let p = e.path();
            let rel = p.strip_prefix(root).unwrap().to_path_buf();
            let t = e.file_type().unwrap();
            if t.is_symlink() {
                let target = std::fs::read_link(&p).unwrap();
                m.insert(rel, format!("-> {}", target.display()).into_bytes());
            } else if t.is_dir() {
                m.insert(rel.clone(), b"<dir>".to_vec());
                walk(root, &p, m);
            } else {
                m.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    walk(dir, dir, &mut m);
    m
}

/// The names in `dir`, sorted.
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

pub fn summary(out: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// Data rows of a CSV (lines after the header).
pub fn csv_rows(p: &Path) -> usize {
    std::fs::read_to_string(p).unwrap().lines().count() - 1
}

pub fn assert_names(e: &str, parts: &[&str]) {
    for p in parts {
        assert!(e.contains(p), "the message does not say {p:?}:\n{e}");
    }
}

/// A test's folders: `scen/` for scenario files, `tmp/` as the studies' TMPDIR, and the root
/// for result folders.
pub struct Place {
    pub root: tempfile::TempDir,
}

impl Place {
    pub fn new() -> Place {
        let root = tempfile::tempdir().unwrap();
        std::fs::create_dir(root.path().join("scen")).unwrap();
        std::fs::create_dir(root.path().join("tmp")).unwrap();
        Place { root }
    }

    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.path().join(rel)
    }

    pub fn scen(&self) -> PathBuf {
        self.path("scen")
    }

    pub fn tmp(&self) -> PathBuf {
        self.path("tmp")
    }

    /// A study's command into `out` (relative to the root).
    pub fn study(&self, out: &str, scenarios: &[PathBuf], jobs: usize, extra: &[&str]) -> Command {
        study_command(&self.path(out), scenarios, jobs, extra, &self.tmp())
    }

    /// Nothing is left behind: TMPDIR is empty and the root holds only `expected` (and
    /// `scen`, `tmp`).
    pub fn assert_clean(&self, expected: &[&str]) {
        assert_eq!(
            names(&self.tmp()),
            Vec::<String>::new(),
            "files left in TMPDIR"
        );
        let mut want: Vec<String> = expected.iter().map(|s| s.to_string()).collect();
        want.extend(["scen".to_string(), "tmp".to_string()]);
        want.sort();
        assert_eq!(
            names(self.root.path()),
            want,
            "files left beside the result folders"
        );
    }
}
