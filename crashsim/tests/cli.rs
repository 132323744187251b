//! The command line of `crashsim` as a user meets it: `--help` and `--version`, usage errors, a
//! closed stdout, what `--scenario` reads, and the refusals of values at the point where they
//! enter (`--step`, the output size, duplicate ids, parameters the study sets itself, a
//! controller without `case`, an in-range impact speed the search could not reach, paths in I/O
//! errors, a `|` in a title). Each case is listed in docs/master-refusals.md.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh` first).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

mod common;
use common::{
    dist_ssp, edit, edit_controller_guid, rewrite_model_description, unpacked, without_variable,
};

/// `crashsim ARGS` (quiet FMU logging), its output.
fn crashsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_crashsim"))
        .args(args)
        .env("CRASHSIM_QUIET", "1")
        .stdin(Stdio::null())
        .output()
        .expect("crashsim runs")
}

/// `crashsim study --ssp dist/crash.ssp --out OUT ARGS`.
fn study(out: &Path, args: &[&str]) -> Output {
    let ssp = dist_ssp();
    let mut all = vec![
        "study",
        "--ssp",
        ssp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    crashsim(&all)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Asserts that the run was refused (exit status `code`, no signal) with a message holding
/// every one of `parts`, and that it did not panic.
fn assert_refused(o: &Output, code: i32, parts: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(code), "status {:?}: {e}", o.status);
    assert!(!e.contains("panicked"), "{e}");
    for p in parts {
        assert!(e.contains(p), "the message does not say {p:?}: {e}");
    }
}

/// A file `name` in `dir` with `text`.
fn file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A short scenario (no pre-crash phase, 20 ms after the impact) as JSON, with extra fields.
fn short_scenario(id: &str, extra: &str) -> String {
    format!(
        r#"{{"id":"{id}","title":"{id}","case":2,"impact_speed":15,"precrash_time":0,"after_impact":0.02{extra}}}"#
    )
}

#[test]
fn help_and_version_exit_0() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["study", "--help"],
        &["check", "--help"],
        &["scenarios", "--help"],
        &["help", "study"],
    ] {
        let o = crashsim(args);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(
            stdout(&o).contains("Usage: crashsim"),
            "{args:?}: {}",
            stdout(&o)
        );
    }
    assert!(stdout(&crashsim(&["study", "--help"])).contains("--step <H>"));
    let o = crashsim(&["--version"]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        stdout(&o).trim(),
        format!("crashsim {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn unknown_command_or_option_is_a_usage_error() {
    assert_refused(&crashsim(&["frob"]), 2, &["unrecognized subcommand 'frob'"]);
    assert_refused(
        &crashsim(&["study", "--stepp", "1e-3"]),
        2,
        &["unexpected argument '--stepp'"],
    );
    assert_refused(&crashsim(&[]), 2, &["Usage: crashsim <COMMAND>"]);
}

#[test]
fn a_closed_stdout_ends_the_program_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_crashsim"))
        .arg("scenarios")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes away before the program writes (as `crashsim scenarios | head -0`).
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
}

#[test]
fn scenario_reads_what_scenarios_prints_a_list_or_one_object() {
    let d = tempfile::tempdir().unwrap();
    let printed = crashsim(&["scenarios"]);
    assert_eq!(printed.status.code(), Some(0));
    let list = file(d.path(), "list.json", &stdout(&printed));
    let o = study(
        &d.path().join("out"),
        &["--scenario", list.to_str().unwrap(), "--only", "validation"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary.as_object().unwrap().len(), 1);
    assert_eq!(summary["validation"]["v0_m_s"], 16.1);

    let one = file(d.path(), "one.json", &short_scenario("one", ""));
    let o = study(
        &d.path().join("out1"),
        &["--scenario", one.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(d.path().join("out1/one.csv").is_file());
    // stderr is not a terminal: the line of the scenario, no progress bar.
    assert!(
        stderr(&o).starts_with("one: v0 = 15.000000 m/s"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains(['\r', '\x1b']), "{:?}", stderr(&o));

    let empty = file(d.path(), "empty.json", "[]");
    assert_refused(
        &study(
            &d.path().join("out2"),
            &["--scenario", empty.to_str().unwrap()],
        ),
        1,
        &["empty.json", "holds no scenario"],
    );
}

#[test]
fn step_outside_the_range_of_a_scenario_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    for h in ["5", "1e-7", "0", "-1e-3", "NaN", "inf"] {
        let o = study(&d.path().join("out"), &["--step", h]);
        assert_refused(&o, 2, &["--step", "allowed range [0.000001, 0.1] s"]);
    }
    assert_refused(
        &study(&d.path().join("out"), &["--step", "1ms"]),
        2,
        &["--step", "\"1ms\" is not a number"],
    );
    assert!(!d.path().join("out").exists(), "a refused run made --out");
}

#[test]
fn an_output_estimated_above_the_limit_is_refused_without_force() {
    let d = tempfile::tempdir().unwrap();
    // The paper's six scenarios at 1 µs: about 11 GB of CSV.
    let o = study(&d.path().join("out"), &["--step", "1e-6"]);
    assert_refused(
        &o,
        1,
        &["would take about", "GB", "limit of 2 GB", "--force"],
    );
    assert!(!d.path().join("out").exists(), "a refused run made --out");
}

#[test]
fn duplicate_scenario_ids_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let a = file(d.path(), "a.json", &short_scenario("same", ""));
    let b = file(d.path(), "b.json", &short_scenario("same", ""));
    let o = study(
        &d.path().join("out"),
        &[
            "--scenario",
            a.to_str().unwrap(),
            "--scenario",
            b.to_str().unwrap(),
        ],
    );
    assert_refused(&o, 1, &["two scenarios have the id \"same\""]);
    let list = file(
        d.path(),
        "list.json",
        &format!(
            "[{}, {}]",
            short_scenario("Twin", ""),
            short_scenario("twin", "")
        ),
    );
    let o = study(
        &d.path().join("out"),
        &["--scenario", list.to_str().unwrap()],
    );
    assert_refused(&o, 1, &["\"Twin\" and \"twin\" differ only in case"]);
    assert!(!d.path().join("out").exists(), "a refused run made --out");
}

#[test]
fn parameters_the_study_sets_itself_are_refused_naming_the_field_to_use() {
    let d = tempfile::tempdir().unwrap();
    for (param, field) in [
        (r#""vehicle":{"v0":5}"#, "impact_speed and precrash_time"),
        (
            r#""vehicle":{"barrier_distance":3}"#,
            "impact_speed and precrash_time",
        ),
        (r#""controller":{"case":5}"#, "set the scenario field case"),
    ] {
        let s = file(
            d.path(),
            "s.json",
            &short_scenario("o", &format!(r#","parameters":{{{param}}}"#)),
        );
        let o = study(&d.path().join("out"), &["--scenario", s.to_str().unwrap()]);
        assert_refused(&o, 1, &["s.json", "is set by the study", field]);
    }
    assert!(!d.path().join("out").exists(), "a refused run made --out");
}

/// `dist/crash.ssp`'s controller with the `case` parameter taken out of its modelDescription
/// (a third-party controller with one control law), written to `dir`.
fn controller_without_case(dir: &Path) -> PathBuf {
    let sys = unpacked();
    let out = dir.join("no_case.fmu");
    rewrite_model_description(&sys.path().join("resources/abs.fmu"), &out, |md| {
        without_variable(&md, "case")
    });
    out
}

#[test]
fn a_controller_without_case_is_warned_about_and_recorded() {
    let d = tempfile::tempdir().unwrap();
    let fmu = controller_without_case(d.path());
    let s = file(
        d.path(),
        "s.json",
        &format!(
            "[{}, {}]",
            short_scenario("a", ""),
            short_scenario("b", "").replace(r#""case":2"#, r#""case":4"#)
        ),
    );
    let o = study(
        &d.path().join("out"),
        &[
            "--scenario",
            s.to_str().unwrap(),
            "--controller",
            fmu.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("has no parameter `case`: case 2, 4 cannot be applied"),
        "{e}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["a"]["case_applied"], false);
    assert_eq!(summary["b"]["case_applied"], false);
    let md = std::fs::read_to_string(d.path().join("out/summary.md")).unwrap();
    assert!(md.contains("its own control law in a, b"), "{md}");

    // Ours has the parameter: no warning, and the summary says the case was applied.
    let o = study(&d.path().join("ours"), &["--scenario", s.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("ours/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["a"]["case_applied"], true);
}

#[test]
fn an_impact_speed_of_90_gets_an_answer_in_the_users_terms() {
    let d = tempfile::tempdir().unwrap();
    let s = file(
        d.path(),
        "fast.json",
        r#"[{"id":"free","title":"free","case":1,"impact_speed":90,"precrash_time":1.5,"after_impact":0.05},
            {"id":"abs","title":"abs","case":2,"impact_speed":90,"precrash_time":1.5,"after_impact":0.05}]"#,
    );
    // Free rolling reaches the barrier at 90 m/s from an initial speed the vehicle accepts.
    let o = study(
        &d.path().join("out"),
        &["--scenario", s.to_str().unwrap(), "--only", "free"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
            .unwrap();
    let v = summary["free"]["impact_speed_m_s"].as_f64().unwrap();
    assert!((v - 90.0).abs() < 1e-6, "impact speed {v}");
    // With ABS braking for 1.5 s it would need more than the vehicle's largest v0.
    let o = study(
        &d.path().join("out2"),
        &["--scenario", s.to_str().unwrap(), "--only", "abs"],
    );
    assert_refused(
        &o,
        1,
        &[
            "scenario abs: impact_speed = 90 m/s after precrash_time = 1.5 s",
            "needs an initial speed above 100 m/s",
            "lower impact_speed or precrash_time",
        ],
    );
    assert!(
        !stderr(&o).contains("v0 = 1"),
        "an internal bound: {}",
        stderr(&o)
    );
}

#[test]
fn io_errors_name_the_path() {
    let d = tempfile::tempdir().unwrap();
    let not_a_dir = file(d.path(), "results", "a file, not a folder");
    let s = file(d.path(), "s.json", &short_scenario("x", ""));
    let o = study(&not_a_dir, &["--scenario", s.to_str().unwrap()]);
    assert_refused(&o, 1, &[not_a_dir.to_str().unwrap()]);
    let missing = d.path().join("nowhere.json");
    let o = study(
        &d.path().join("out"),
        &["--scenario", missing.to_str().unwrap()],
    );
    assert_refused(&o, 1, &[missing.to_str().unwrap(), "No such file"]);
}

#[test]
fn a_bar_in_a_title_does_not_break_summary_md() {
    let d = tempfile::tempdir().unwrap();
    let s = file(
        d.path(),
        "s.json",
        &short_scenario("x", "").replace(r#""title":"x""#, r#""title":"ABS | wet road""#),
    );
    let o = study(&d.path().join("out"), &["--scenario", s.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = std::fs::read_to_string(d.path().join("out/summary.md")).unwrap();
    let lines: Vec<&str> = md.lines().take(3).collect();
    // A cell separator is a `|` not preceded by `\`: every row has as many as the header.
    let cells = |l: &str| l.replace("\\|", "").matches('|').count();
    assert_eq!(cells(lines[2]), cells(lines[0]), "{md}");
    assert!(lines[2].starts_with("| ABS \\| wet road |"), "{md}");

    let s = file(
        d.path(),
        "nl.json",
        &short_scenario("y", "").replace(r#""title":"y""#, r#""title":"two\nlines""#),
    );
    let o = study(&d.path().join("out2"), &["--scenario", s.to_str().unwrap()]);
    assert_refused(&o, 1, &["title", "control character"]);
}

#[test]
fn check_refuses_an_edited_guid() {
    let d = unpacked();
    edit_controller_guid(d.path());
    let o = crashsim(&["check", "--ssp", d.path().to_str().unwrap()]);
    assert_refused(&o, 1, &["component controller", "fmi2Instantiate failed"]);
}

#[test]
fn check_refuses_a_parameter_value_that_is_not_finite_or_out_of_range() {
    for (value, parts) in [
        ("NaN", &["internal_step = NaN", "finite number"][..]),
        ("inf", &["internal_step = inf", "finite number"]),
        (
            "-1",
            &[
                "component vehicle",
                "internal_step = -1 is outside its allowed range",
            ],
        ),
    ] {
        let d = unpacked();
        edit(
            &d.path().join("resources/vehicle.ssv"),
            r#"value="1e-5""#,
            &format!(r#"value="{value}""#),
        );
        let o = crashsim(&["check", "--ssp", d.path().to_str().unwrap()]);
        assert_refused(&o, 1, parts);
    }
}

#[test]
fn check_refuses_ssd_connector_types_and_units_that_the_fmu_does_not_have() {
    let d = unpacked();
    let ssd = d.path().join("SystemStructure.ssd");
    edit(
        &ssd,
        r#"<ssd:Connector name="theta_dot" kind="input"><ssc:Real unit="rad/s"/>"#,
        r#"<ssd:Connector name="theta_dot" kind="input"><ssc:Real unit="deg/s"/>"#,
    );
    edit(
        &ssd,
        r#"<ssd:Connector name="case" kind="parameter"><ssc:Integer/>"#,
        r#"<ssd:Connector name="case" kind="parameter"><ssc:Real/>"#,
    );
    let o = crashsim(&["check", "--ssp", d.path().to_str().unwrap()]);
    assert_refused(
        &o,
        1,
        &[
            "component controller: connector theta_dot is declared with unit deg/s but the FMU's variable has unit rad/s",
            "component controller: connector case is declared Real but the FMU's variable is Integer",
        ],
    );
}

#[test]
fn a_scenario_parameter_that_does_not_fit_is_refused_before_any_run() {
    let d = tempfile::tempdir().unwrap();
    for (param, parts) in [
        (
            r#""vehicle":{"mu_peek":0.8}"#,
            &["scenario bad: parameters.vehicle.mu_peek: no such variable"][..],
        ),
        (
            r#""vehicle":{"mass":1e-300}"#,
            &["scenario bad: parameters: component vehicle: mass = 1e-300 is outside its allowed range [1, 100000] kg"],
        ),
        (r#""ecu":{"gain":1}"#, &["scenario bad: parameters: no component ecu"]),
    ] {
        let s = file(
            d.path(),
            "s.json",
            &format!(
                "[{}, {}]",
                short_scenario("good", ""),
                short_scenario("bad", &format!(r#","parameters":{{{param}}}"#))
            ),
        );
        let o = study(&d.path().join("out"), &["--scenario", s.to_str().unwrap()]);
        assert_refused(&o, 1, parts);
        assert!(!d.path().join("out").exists(), "a run started");
    }
}

#[test]
fn an_id_too_long_for_a_file_name_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let s = file(d.path(), "s.json", &short_scenario(&"x".repeat(300), ""));
    let o = study(&d.path().join("out"), &["--scenario", s.to_str().unwrap()]);
    assert_refused(&o, 1, &["id is 300 characters long, more than the 100"]);
}

#[test]
fn a_closed_stderr_is_no_panic_even_in_the_fmu_logger() {
    let d = unpacked();
    edit_controller_guid(d.path());
    // The FMU logs an error at fmi2Instantiate; the reader of stderr is gone.
    let mut child = Command::new(env!("CARGO_BIN_EXE_crashsim"))
        .args(["check", "--ssp", d.path().to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stderr.take());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(1), "{status:?}");
}

#[test]
fn a_step_that_does_not_divide_the_phases_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let o = study(
        &d.path().join("out"),
        &["--step", "7e-4", "--only", "case2"],
    );
    assert_refused(
        &o,
        1,
        &["scenario case2: precrash_time = 1.5 s is not a whole number of communication steps of 0.0007 s"],
    );
    let s = file(
        d.path(),
        "s.json",
        &short_scenario("x", "").replace(r#""after_impact":0.02"#, r#""after_impact":0.0205"#),
    );
    let o = study(&d.path().join("out"), &["--scenario", s.to_str().unwrap()]);
    assert_refused(
        &o,
        1,
        &["after_impact = 0.0205 s is not a whole number of communication steps"],
    );
    assert!(!d.path().join("out").exists(), "a refused run made --out");
}

#[test]
fn no_criteria_skips_the_criteria_run_and_changes_nothing_else() {
    let dir = tempfile::tempdir().unwrap();
    let (full, lean) = (dir.path().join("full"), dir.path().join("lean"));
    for (out, extra) in [(&full, &[][..]), (&lean, &["--no-criteria"][..])] {
        let mut args = vec!["--only", "case2"];
        args.extend_from_slice(extra);
        let o = study(out, &args);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    // The 1 ms CSV and the resolved parameter set are the same bytes.
    for name in ["case2.csv", "case2.ssv"] {
        let a = std::fs::read(full.join(name)).unwrap();
        let b = std::fs::read(lean.join(name)).unwrap();
        assert!(a == b, "{name} differs with --no-criteria");
    }
    // No criteria record, no ISO-MME, no criteria in the summary; the peaks are the same.
    assert!(full.join("case2_10khz.csv").is_file() && full.join("isomme").is_dir());
    assert!(!lean.join("case2_10khz.csv").exists() && !lean.join("isomme").exists());
    let read = |d: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    let (a, b) = (read(&full), read(&lean));
    assert!(a["case2"].get("hic15").is_some());
    assert!(b["case2"].get("hic15").is_none(), "{}", b["case2"]);
    for key in [
        "max_crush_m",
        "max_pitch_deg",
        "max_theta2_deg",
        "max_head_displacement_m",
    ] {
        assert_eq!(a["case2"][key], b["case2"][key], "{key}");
    }
}
