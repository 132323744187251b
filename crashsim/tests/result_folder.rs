//! A study's result folder is complete or absent (issue 11): a run that is killed, interrupted
//! or refused leaves an earlier result set byte-identical; two runs into one folder do not mix
//! (the second refuses at once); a symlink in the folder is not followed; nothing is left in
//! TMPDIR or beside the folder. Runs the `crashsim` binary on `dist/crash.ssp` (`./build.sh`).

mod runs;

use runs::*;

/// An earlier complete result set in `results` (scenarios a and b: CSV, parameter set, criteria
/// run and ISO-MME data set each, and the summaries), and its snapshot.
fn earlier_set(p: &Place) -> std::collections::BTreeMap<std::path::PathBuf, Vec<u8>> {
    let (a, b) = (short(&p.scen(), "a", 1), short(&p.scen(), "b", 2));
    let o = run(p.study("results", &[a, b], 2, &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    let snap = snapshot(&p.path("results"));
    assert_eq!(
        names(&p.path("results")),
        [
            "a.csv",
            "a.ssv",
            "a_10khz.csv",
            "b.csv",
            "b.ssv",
            "b_10khz.csv",
            "isomme",
            "summary.json",
            "summary.md"
        ]
    );
    snap
}

/// A study of a short scenario, then a slow one (`--jobs 1`), into `out`, stopped by `signal`
/// once the first has finished (mid-run). Returns its exit status.
fn stopped_mid_run(p: &Place, out: &str, signal: i32) -> std::process::ExitStatus {
    let list = [short(&p.scen(), "a", 1), slow(&p.scen(), "s")];
    let mut bg = Background::start(p.study(out, &list, 1, &[]));
    assert_eq!(bg.wait_for_a_finished_scenario(), "a");
    // SAFETY: a plain kill(2) of our own child.
    assert_eq!(unsafe { libc::kill(bg.child.id() as i32, signal) }, 0);
    bg.finish().0
}

#[test]
fn sigkill_mid_run_leaves_the_earlier_set_byte_identical() {
    use std::os::unix::process::ExitStatusExt;
    let p = Place::new();
    let before = earlier_set(&p);
    let status = stopped_mid_run(&p, "results", libc::SIGKILL);
    assert_eq!(status.signal(), Some(libc::SIGKILL));
    assert_eq!(snapshot(&p.path("results")), before);
    // A fresh --out: no summary.json (no folder at all).
    stopped_mid_run(&p, "fresh", libc::SIGKILL);
    assert!(!p.path("fresh/summary.json").exists());
    assert!(!p.path("fresh").exists());
    // SIGKILL leaves no chance to clean up: the next run into each folder removes what the
    // killed one left beside it, and nothing was ever put in TMPDIR.
    assert_eq!(names(&p.tmp()), Vec::<String>::new());
    for out in ["results", "fresh"] {
        let o = run(p.study(out, &[short(&p.scen(), "a", 1)], 1, &[]));
        assert!(o.status.success(), "{}", stderr(&o));
    }
    p.assert_clean(&["fresh", "results"]);
}

#[test]
fn sigint_and_sigterm_stop_the_study_and_remove_its_temporary_folders() {
    let p = Place::new();
    let before = earlier_set(&p);
    for sig in [libc::SIGINT, libc::SIGTERM] {
        let status = stopped_mid_run(&p, "results", sig);
        assert_eq!(status.code(), Some(128 + sig), "signal {sig}");
        assert_eq!(snapshot(&p.path("results")), before, "signal {sig}");
        p.assert_clean(&["results"]);
    }
}

#[test]
fn a_second_study_into_the_same_out_refuses_at_once_and_the_first_is_intact() {
    let p = Place::new();
    let list = [short(&p.scen(), "a", 1), slow(&p.scen(), "s")];
    let mut first = Background::start(p.study("results", &list, 1, &[]));
    first.wait_for_a_finished_scenario();
    let second = run(p.study("results", &[short(&p.scen(), "b", 2)], 1, &[]));
    assert!(!second.status.success());
    assert_names(
        &stderr(&second),
        &[
            "another study is writing",
            &format!("pid {}", first.child.id()),
            "started 20",
        ],
    );
    let (status, err) = first.finish();
    assert!(status.success(), "{err}");
    // The first run's set is exactly what the same study alone writes.
    let o = run(p.study("alone", &list, 1, &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(snapshot(&p.path("results")), snapshot(&p.path("alone")));
    p.assert_clean(&["alone", "results"]);
}

#[test]
fn a_symlink_in_out_is_not_followed() {
    let p = Place::new();
    earlier_set(&p);
    let outside = p.path("precious.txt");
    std::fs::write(&outside, "not a result").unwrap();
    std::fs::remove_file(p.path("results/a.csv")).unwrap();
    std::os::unix::fs::symlink(&outside, p.path("results/a.csv")).unwrap();
    let o = run(p.study("results", &[short(&p.scen(), "a", 1)], 1, &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&outside).unwrap(), "not a result");
    let meta = std::fs::symlink_metadata(p.path("results/a.csv")).unwrap();
    assert!(meta.file_type().is_file());
    assert_eq!(csv_rows(&p.path("results/a.csv")), 51);
    p.assert_clean(&["precious.txt", "results"]);
}

#[test]
fn a_refused_scenario_leaves_the_earlier_set_byte_identical() {
    let p = Place::new();
    let before = earlier_set(&p);
    let typo = short_with(&p.scen(), "b", 2, r#"{"vehicle": {"mu_peakk": 0.8}}"#);
    let o = run(p.study("results", &[short(&p.scen(), "a", 1), typo], 2, &[]));
    assert!(!o.status.success());
    assert_names(&stderr(&o), &["scenario b", "mu_peakk"]);
    assert_eq!(snapshot(&p.path("results")), before);
    p.assert_clean(&["results"]);
}

#[test]
fn a_folder_with_other_folders_is_refused_untouched_and_loose_files_are_kept() {
    let p = Place::new();
    std::fs::create_dir_all(p.path("mine/data")).unwrap();
    std::fs::write(p.path("mine/notes.txt"), "my notes").unwrap();
    let o = run(p.study("mine", &[short(&p.scen(), "a", 1)], 1, &[]));
    assert!(!o.status.success());
    assert_names(&stderr(&o), &["--out", "mine", "data/", "does not write"]);
    assert_eq!(names(&p.path("mine")), ["data", "notes.txt"]);
    // Without the folder: the study's files replace the old set's, loose files stay.
    std::fs::remove_dir(p.path("mine/data")).unwrap();
    let o = run(p.study("mine", &[short(&p.scen(), "a", 1)], 1, &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        names(&p.path("mine")),
        [
            "a.csv",
            "a.ssv",
            "a_10khz.csv",
            "isomme",
            "notes.txt",
            "summary.json",
            "summary.md"
        ]
    );
    assert_eq!(
        std::fs::read_to_string(p.path("mine/notes.txt")).unwrap(),
        "my notes"
    );
    std::os::unix::fs::symlink(p.path("mine"), p.path("link")).unwrap();
    let o = run(p.study("link", &[short(&p.scen(), "a", 1)], 1, &[]));
    assert!(!o.status.success());
    assert_names(&stderr(&o), &["--out", "symbolic link"]);
    p.assert_clean(&["link", "mine"]);
}

#[test]
fn two_scenarios_with_one_id_are_refused_before_any_run() {
    let p = Place::new();
    let before = earlier_set(&p);
    let one = short(&p.scen(), "a", 1);
    let other = p.path("scen/other.json");
    std::fs::write(
        &other,
        std::fs::read_to_string(&one)
            .unwrap()
            .replace(r#""case":1"#, r#""case":2"#),
    )
    .unwrap();
    let o = run(p.study("results", &[one, other], 2, &[]));
    assert!(!o.status.success());
    // The command line refuses the list before the batch's own check would (part B's message).
    assert_names(&stderr(&o), &["two scenarios have the id \"a\""]);
    assert_eq!(snapshot(&p.path("results")), before);
    p.assert_clean(&["results"]);
}
