//! `crashsim sweep` (issue 13): a 12-run grid whose row of the paper's case 2 equals, bit for
//! bit, that scenario's `summary.json` of `crashsim study`; every number of a summary entry
//! has its column; failed runs (an impact speed the vehicle's v0 range cannot reach, an FMU
//! that crashes its worker) are rows with their error; a rerun makes nothing and writes the
//! same bytes. Runs the `crashsim` binary on `dist/crash.ssp` (`./build.sh`).

mod runs;

use crashsim::runs::sweep::{COLUMNS, NOT_COLUMNS};
use runs::*;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn crashsim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_crashsim"))
}

/// `crashsim sweep SPEC --ssp dist/crash.ssp`, to which a test adds its options.
fn sweep_of(spec: &Path) -> Command {
    let mut c = crashsim();
    c.arg("sweep").arg(spec).arg("--ssp").arg(dist("crash.ssp"));
    c
}

/// The CSV as (header, rows of fields); fields with a quoted comma are kept whole.
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let split = |line: &str| {
        let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    cur.push('"');
                    chars.next();
                }
                ('"', _) => quoted = !quoted,
                (',', false) => out.push(std::mem::take(&mut cur)),
                _ => cur.push(c),
            }
        }
        out.push(cur);
        out
    };
    let mut lines = text.lines();
    let header = split(lines.next().unwrap());
    (header, lines.map(split).collect())
}

/// Every number and Boolean of a summary entry, as JSON pointers.
fn leaves(v: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                leaves(x, &format!("{at}/{k}"), out)
            }
        }
        Value::Number(_) | Value::Bool(_) => out.push(at.to_string()),
        _ => {}
    }
}

#[test]
fn a_grid_row_equals_the_study_summary_and_failed_runs_are_rows() {
    let p = Place::new();
    let v55 = 55.0f64 / 3.6;
    let spec = p.path("spec.json");
    std::fs::write(
        &spec,
        format!(
            r#"{{"base": {{"id": "g", "title": "grid", "case": 5, "impact_speed": 15, "precrash_time": 1.5}},
                "vary": {{"impact_speed": [13.89, {v55:?}, 95], "case": [2, 5], "vehicle.mu_peak": [0.6, 0.9]}},
                "design": "grid"}}"#
        ),
    )
    .unwrap();
    let out = p.path("sweep");
    let sweep = |extra: &[&str]| {
        let o = sweep_of(&spec)
            .arg("--out")
            .arg(&out)
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let said = sweep(&["--jobs", "2"]);
    assert!(
        said.contains("12 runs (12 made, 0 finished before)"),
        "{said}"
    );
    let (header, rows) = read_csv(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 12);
    assert_eq!(
        header[..7],
        [
            "run",
            "impact_speed",
            "case",
            "vehicle.mu_peak",
            "v0",
            "barrier_distance",
            "status"
        ]
    );
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    // The grid's order: the first entry varies slowest.
    let row = &rows[5];
    assert_eq!(
        (&*row[1], &*row[2], &*row[3]),
        (&*format!("{v55:?}"), "2", "0.9")
    );
    // The paper's case 2 as the study runs it (mu_peak 0.9 is the vehicle's default).
    let study_out = p.path("study");
    let o = crashsim()
        .args(["study", "--only", "case2", "--ssp"])
        .arg(dist("crash.ssp"))
        .arg("--out")
        .arg(&study_out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(study_out.join("summary.json")).unwrap())
            .unwrap();
    let entry = &summary["case2"];
    assert_eq!(row[col("status")], "ok");
    for (name, ptr, _) in COLUMNS.iter() {
        let want = entry.pointer(ptr).unwrap_or_else(|| panic!("{ptr}"));
        let got = &row[col(name)];
        match want {
            Value::Number(n) if n.is_f64() => {
                let g: f64 = got.parse().unwrap();
                assert_eq!(
                    g.to_bits(),
                    n.as_f64().unwrap().to_bits(),
                    "{name}: {got} vs {n}"
                );
            }
            Value::String(s) => assert_eq!(got, s, "{name}"),
            other => assert_eq!(got, &other.to_string(), "{name}"),
        }
    }
    // Every number of the summary entry has its column.
    let mut all = Vec::new();
    leaves(entry, "", &mut all);
    for ptr in all {
        let covered = COLUMNS.iter().any(|(_, p, _)| *p == ptr)
            || NOT_COLUMNS
                .iter()
                .any(|n| ptr == *n || ptr.starts_with(&format!("{n}/")));
        assert!(covered, "{ptr} of summary.json has no column");
    }
    // 95 m/s after 1.5 s of braking on mu_peak >= 0.6 needs v0 above 100 m/s: rows with the
    // error; the others are ok.
    for r in &rows {
        let failed = r[1] == "95.0" && r[3] != "0.3";
        if failed {
            assert!(
                r[col("status")].contains("needs an initial speed above 100 m/s"),
                "{r:?}"
            );
            assert_eq!(r[col("max_crush_m")], "", "{r:?}");
        } else {
            assert_eq!(r[col("status")], "ok", "{r:?}");
        }
    }
    assert_eq!(rows.iter().filter(|r| r[col("status")] != "ok").count(), 4);
    // A rerun makes nothing and writes the same bytes.
    let before: Vec<Vec<u8>> = ["sweep.csv", "sweep.parquet"]
        .iter()
        .map(|f| std::fs::read(out.join(f)).unwrap())
        .collect();
    let said = sweep(&[]);
    assert!(
        said.contains("12 runs (0 made, 12 finished before)"),
        "{said}"
    );
    for (f, b) in ["sweep.csv", "sweep.parquet"].iter().zip(before) {
        assert!(std::fs::read(out.join(f)).unwrap() == b, "{f} changed");
    }
    // Parquet's magic at both ends.
    let pq = std::fs::read(out.join("sweep.parquet")).unwrap();
    assert!(pq.starts_with(b"PAR1") && pq.ends_with(b"PAR1"));
}

#[test]
fn a_run_that_crashes_its_worker_is_a_row_and_the_others_run_on() {
    let p = Place::new();
    let spec = p.path("spec.json");
    std::fs::write(
        &spec,
        r#"{"base": {"id": "s", "title": "short", "case": 1, "impact_speed": 10, "precrash_time": 0, "after_impact": 0.05},
            "vary": {"case": [1, 3, 2]}}"#,
    )
    .unwrap();
    let out = p.path("sweep");
    let o = sweep_of(&spec)
        .arg("--controller")
        .arg(dist("fixtures/pi_controller_segv.fmu"))
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "1"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_csv(&out.join("sweep.csv"));
    let status = header.iter().position(|h| h == "status").unwrap();
    let st: Vec<&str> = rows.iter().map(|r| r[status].as_str()).collect();
    assert_eq!(st[0], "ok");
    assert!(
        st[1].contains("worker process died") && st[1].contains("SIGSEGV"),
        "{st:?}"
    );
    // The worker was restarted for the next run.
    assert_eq!(st[2], "ok");
}

#[test]
fn a_bad_spec_is_refused_before_any_run_with_out_untouched() {
    let p = Place::new();
    let spec = p.path("spec.json");
    let out = p.path("sweep");
    for (vary, want) in [
        (
            r#"{"vehicle.mu_peek": [0.3]}"#,
            "vary.vehicle.mu_peek: vehicle has no variable mu_peek",
        ),
        (
            r#"{"vehicle.v": [3]}"#,
            "parameters.vehicle.v: not a parameter",
        ),
        (r#"{"wheel.mu_peak": [0.3]}"#, "wheel"),
        (r#"{"case": [1.5]}"#, "vary.case: 1.5 is not an integer"),
    ] {
        std::fs::write(
            &spec,
            format!(
                r#"{{"base": {{"id": "s", "title": "t", "case": 1, "impact_speed": 10, "precrash_time": 0}}, "vary": {vary}}}"#
            ),
        )
        .unwrap();
        let o = sweep_of(&spec).arg("--out").arg(&out).output().unwrap();
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{vary}: {err}");
        assert!(!out.exists());
    }
}

#[test]
fn a_latin_hypercube_is_the_same_on_every_machine() {
    // The runs of a seeded design, pinned: SplitMix64 and IEEE arithmetic only, so any
    // machine gives these bits (a change of the sampling shows here).
    let p = Place::new();
    let spec = p.path("lhs.json");
    std::fs::write(
        &spec,
        r#"{"base": {"id": "l", "title": "lhs", "case": 5, "impact_speed": 15, "precrash_time": 1.5},
            "vary": {"impact_speed": [8, 18], "case": [1, 5], "vehicle.mu_peak": [0.3, 0.9]},
            "design": {"latin_hypercube": 5, "seed": 2026}}"#,
    )
    .unwrap();
    let o = crashsim()
        .arg("sweep")
        .arg(&spec)
        .arg("--plan")
        .arg("--ssp")
        .arg(dist("crash.ssp"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let got: Vec<(f64, i64, f64)> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| {
            let v: Value = serde_json::from_str(l).unwrap();
            let s = &v["scenario"];
            (
                s["impact_speed"].as_f64().unwrap(),
                s["case"].as_i64().unwrap(),
                s["parameters"]["vehicle"]["mu_peak"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        got,
        [
            (15.583209528601579, 3, 0.8623944685737555),
            (9.452808432962032, 1, 0.3182444206030897),
            (13.906019820084845, 4, 0.5887337754155588),
            (17.60909329605756, 2, 0.4731103526857484),
            (10.669691257691966, 5, 0.7382256284085305),
        ]
    );
}

#[test]
fn a_stopped_sweep_is_taken_up_by_the_next_one_even_after_a_refused_one() {
    let p = Place::new();
    let spec = p.path("spec.json");
    let speeds: Vec<String> = (0..60)
        .map(|k| format!("{}", 8.0 + 0.1 * k as f64))
        .collect();
    std::fs::write(
        &spec,
        format!(
            r#"{{"base": {{"id": "s", "title": "short", "case": 2, "impact_speed": 10, "precrash_time": 0, "after_impact": 0.1}},
                "vary": {{"impact_speed": [{}]}}}}"#,
            speeds.join(", ")
        ),
    )
    .unwrap();
    let bad = p.path("bad.json");
    std::fs::write(
        &bad,
        r#"{"base": {"id": "s", "title": "t", "case": 2, "impact_speed": 10, "precrash_time": 0}, "vary": {"vehicle.mu_peek": [0.3]}}"#,
    )
    .unwrap();
    let out = p.path("sweep");
    let cmd = |spec: &Path, out: &Path| {
        let mut c = sweep_of(spec);
        c.arg("--out").arg(out).args(["--jobs", "1"]);
        c
    };
    let mut child = cmd(&spec, &out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait for a few rows in the journal of its staging folder, then Ctrl-C.
    let journal = p.path(&format!(".sweep.crashsim-{}/journal.jsonl", child.id()));
    let rows = |j: &Path| {
        std::fs::read_to_string(j)
            .map(|t| t.lines().count())
            .unwrap_or(0)
    };
    while rows(&journal) < 3 {
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended first");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    // SAFETY: a signal to our own child.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let st = child.wait().unwrap();
    assert_eq!(st.code(), Some(130));
    assert!(!out.exists());
    let kept = rows(&journal);
    assert!((3..60).contains(&kept), "{kept}");
    // A refused sweep into the same folder passes the journal on.
    let o = cmd(&bad, &out).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(!out.exists());
    // The next sweep makes only the rest, and its files are those of a sweep never stopped.
    let o = cmd(&spec, &out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(
        said.contains(&format!(
            "60 runs ({} made, {kept} finished before)",
            60 - kept
        )),
        "{said}"
    );
    let fresh = p.path("fresh");
    let o = cmd(&spec, &fresh).output().unwrap();
    assert!(o.status.success());
    for f in ["sweep.csv", "sweep.parquet", "sweep.journal"] {
        assert!(
            std::fs::read(out.join(f)).unwrap() == std::fs::read(fresh.join(f)).unwrap(),
            "{f} differs"
        );
    }
    // Nothing is left beside the folders.
    let mut names: Vec<String> = std::fs::read_dir(p.root.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["bad.json", "fresh", "scen", "spec.json", "sweep", "tmp"]
    );
}
