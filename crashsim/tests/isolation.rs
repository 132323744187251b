//! Each scenario runs in a process of its own (issue 11): an FMU that dereferences NULL in
//! `fmi2DoStep` fails its scenario only, with a message that names the scenario, the component
//! and the call; a scenario whose FMU returns an error fails alone, named with the component,
//! the call and the time; and results through the child processes are bit-identical to the
//! in-process run. Runs the `crashsim` binary on `dist/crash.ssp` and
//! `dist/fixtures/pi_controller_segv.fmu` (`./build.sh`).

mod runs;

use crashsim::engine::{ssd::System, Fmus, Plan};
use crashsim::study::{Record, Scenario};
use runs::*;

#[test]
fn a_controller_that_dereferences_null_fails_only_its_scenario() {
    let p = Place::new();
    let list: Vec<_> = (1..=3)
        .map(|c| short(&p.scen(), &format!("c{c}"), c))
        .collect();
    let segv = dist("fixtures/pi_controller_segv.fmu");
    let segv = segv.to_str().unwrap();
    let o = run(p.study("results", &list, 2, &["--controller", segv]));
    // The study ends with an error, not by a signal.
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert_names(
        &err,
        &[
            "scenario c3",
            "component controller",
            "fmi2DoStep",
            "SIGSEGV",
            "t = 0.01",
        ],
    );
    let s = summary(&p.path("results"));
    let e = s["c3"]["error"].as_str().expect("c3 is marked failed");
    assert_names(e, &["scenario c3", "controller", "fmi2DoStep"]);
    for id in ["c1", "c2"] {
        assert!(
            s[id]["max_crush_m"]["value"].as_f64().unwrap() > 0.1,
            "{id}"
        );
        assert!(s[id].get("error").is_none());
        assert_eq!(csv_rows(&p.path(&format!("results/{id}.csv"))), 51);
    }
    assert!(!p.path("results/c3.csv").exists());
    assert!(!p.path("results/c3.ssv").exists());
    // The other scenarios are complete: the same bytes as with the PI fixture the crashing
    // one is built from (same law, and c1, c2 do not crash).
    let pi = dist("fixtures/pi_controller.fmu");
    let o = run(p.study("pi", &list[..2], 2, &["--controller", pi.to_str().unwrap()]));
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["c1.csv", "c2.csv", "c1.ssv", "c2.ssv"] {
        assert!(
            std::fs::read(p.path(&format!("results/{f}"))).unwrap()
                == std::fs::read(p.path(&format!("pi/{f}"))).unwrap(),
            "{f} differs"
        );
    }
    p.assert_clean(&["pi", "results"]);
}

/// One worker per job slot runs the scenarios one after the other: when it dies in the first
/// scenario, a new worker runs the others, and they are complete.
#[test]
fn after_a_crash_a_new_worker_runs_the_next_scenarios() {
    let p = Place::new();
    let list: Vec<_> = [3, 1, 2]
        .iter()
        .map(|&c| short(&p.scen(), &format!("c{c}"), c))
        .collect();
    let segv = dist("fixtures/pi_controller_segv.fmu");
    let o = run(p.study(
        "results",
        &list,
        1,
        &["--controller", segv.to_str().unwrap()],
    ));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_names(
        &stderr(&o),
        &["scenario c3", "component controller", "SIGSEGV"],
    );
    let s = summary(&p.path("results"));
    assert!(s["c3"]["error"].as_str().is_some(), "c3 is marked failed");
    for id in ["c1", "c2"] {
        assert!(s[id].get("error").is_none(), "{id}: {}", s[id]);
        assert_eq!(csv_rows(&p.path(&format!("results/{id}.csv"))), 51);
    }
    p.assert_clean(&["results"]);
}

#[test]
fn an_fmu_error_fails_only_its_scenario_and_is_named() {
    let p = Place::new();
    let a = short(&p.scen(), "a", 1);
    // In range, but the vehicle refuses the pair when it initializes.
    let bad = short_with(&p.scen(), "b", 2, r#"{"vehicle": {"actuator_fade": 0.2}}"#);
    let o = run(p.study("results", &[a, bad], 2, &[]));
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert_names(
        &err,
        &[
            "1 of 2 scenarios failed",
            "scenario b",
            "vehicle",
            "fmi2GetReal",
            "at t = 0",
        ],
    );
    let s = summary(&p.path("results"));
    assert_names(
        s["b"]["error"].as_str().expect("b is marked failed"),
        &[
            "scenario b",
            "vehicle",
            "fmi2GetReal",
            "at t = 0",
            "actuator_fade",
        ],
    );
    assert!(s["a"]["max_crush_m"]["value"].as_f64().unwrap() > 0.1);
    assert_eq!(
        names(&p.path("results")),
        [
            "a.csv",
            "a.ssv",
            "a_10khz.csv",
            "isomme",
            "summary.json",
            "summary.md"
        ]
    );
    let md = std::fs::read_to_string(p.path("results/summary.md")).unwrap();
    assert_names(&md, &["Failed scenarios", "`b`", "actuator_fade"]);
}

#[test]
fn results_through_child_processes_are_bit_identical_to_the_in_process_run() {
    let p = Place::new();
    // With a short initial-speed search, so that every part of the study is compared.
    let file = scenario_file(
        &p.scen(),
        "s",
        4,
        0.2,
        0.1,
        r#"{"vehicle": {"mu_peak": 0.8}}"#,
    );
    let o = run(p.study("results", std::slice::from_ref(&file), 1, &[]));
    assert!(o.status.success(), "{}", stderr(&o));
    let sc = Scenario::from_json(&std::fs::read_to_string(&file).unwrap(), "s").unwrap();
    let plan = Plan::new(&System::read(&dist("crash.ssp")).unwrap()).unwrap();
    let csv = p.path("in-process.csv");
    let outcome =
        crashsim::study::run(&plan, &sc, &mut Fmus, Record::CsvAndCriteria(&csv)).unwrap();
    assert!(outcome.resolved.iterations > 1);
    assert!(std::fs::read(&csv).unwrap() == std::fs::read(p.path("results/s.csv")).unwrap());
    let json = crashsim::study::summary_json(std::slice::from_ref(&outcome));
    assert_eq!(summary(&p.path("results")), json);
    assert_eq!(
        std::fs::read_to_string(p.path("results/s.ssv")).unwrap(),
        crashsim::study::resolved_ssv(&outcome)
    );
}
