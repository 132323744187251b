//! The refined communication step of the criteria run (`Refinement::Instead`): up to the time it
//! starts, the run is the plain run bit for bit; after it, the communication points are the
//! finer grid; a start that is not a communication point is refused. The refined run made from
//! the FMU states saved in the plain run is the refined run; the search plan (without the
//! occupant) gives the vehicle's outputs of the whole system.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh first`).

use crashsim::engine::{
    self as cosim, ssd::System, Fmus, Override, Plan, Ran, Refine, Refinement, Settings, Value,
};
use std::path::Path;

fn plan() -> Plan {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist/crash.ssp");
    assert!(
        p.exists(),
        "{} is missing: run ./build.sh first",
        p.display()
    );
    Plan::new(&System::read(&p).unwrap()).unwrap()
}

/// The settings of a run from 0 to `stop` s at 1 ms steps, with input derivatives.
fn ms(stop: f64) -> Settings {
    Settings {
        start: 0.0,
        stop,
        step: 1e-3,
        input_derivatives: true,
    }
}

/// Every row of a run of `plan` through its FMUs.
fn rows(plan: &Plan, ov: &[Override], settings: Settings, r: Refinement) -> Vec<(f64, Vec<f64>)> {
    let mut v: Vec<(f64, Vec<f64>)> = Vec::new();
    cosim::run(plan, &ov.to_vec(), settings, r, &mut Fmus, &mut |t, row| {
        v.push((t, row.to_vec()));
        Ok(())
    })
    .unwrap();
    v
}

#[test]
fn refined_run_is_the_plain_run_up_to_the_refinement() {
    let plan = plan();
    let ov = vec![
        Override::new("vehicle", "v0", Value::Real(15.0)),
        Override::new("vehicle", "barrier_distance", Value::Real(0.0)),
    ];
    let settings = ms(0.1);
    let plain = rows(&plan, &ov, settings, Refinement::None);
    let refine = Refine {
        from: 0.05,
        step: 1e-4,
    };
    let fine = rows(&plan, &ov, settings, Refinement::Instead(refine));
    assert_eq!(fine.len(), 51 + 500);
    for k in 0..=50 {
        assert_eq!(fine[k], plain[k], "communication point {k}");
    }
    for (k, (t, _)) in fine.iter().enumerate().skip(51) {
        assert_eq!(*t, 0.05 + (k - 50) as f64 * 1e-4);
    }
    // the finer steps change the run after the refinement (inputs interpolated over 0.1 ms),
    // but not by much: the crush at 0.1 s within 1e-3 of the plain run's
    let c = plan.column("vehicle", "crush").unwrap();
    let (a, b) = (plain.last().unwrap().1[c], fine.last().unwrap().1[c]);
    assert!((a - b).abs() <= 1e-3 * a.abs(), "{a} vs {b}");
    let e = cosim::run(
        &plan,
        &ov,
        settings,
        Refinement::Instead(Refine {
            from: 0.0505,
            step: 1e-4,
        }),
        &mut Fmus,
        &mut |_, _| Ok(()),
    )
    .unwrap_err();
    assert!(e.0.contains("must be a communication point"), "{e}");
}

/// The full run that saves the FMUs' states at the refinement and makes the refined run from
/// them (`Refinement::Branch`) gives the plain run and the refined run bit for bit.
#[test]
fn refined_run_from_saved_states_is_the_refined_run() {
    let plan = plan();
    let ov = vec![
        Override::new("vehicle", "v0", Value::Real(16.0)),
        Override::new("vehicle", "barrier_distance", Value::Real(0.2)),
        Override::new("controller", "case", Value::Integer(2)),
    ];
    let settings = ms(0.2);
    let refine = Refine {
        from: 0.05,
        step: 1e-4,
    };
    let plain = rows(&plan, &ov, settings, Refinement::None);
    let refined = rows(&plan, &ov, settings, Refinement::Instead(refine));
    let (mut main, mut fine) = (Vec::new(), Vec::new());
    let mut branch = |t: f64, r: &[f64]| {
        fine.push((t, r.to_vec()));
        Ok(())
    };
    let ran = cosim::run(
        &plan,
        &ov,
        settings,
        Refinement::Branch(refine, &mut branch),
        &mut Fmus,
        &mut |t, r| {
            main.push((t, r.to_vec()));
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(ran, Ran::Complete, "the study's FMUs can save their states");
    assert_eq!(main, plain);
    assert_eq!(fine.len(), refined.len() - 50);
    assert_eq!(fine[..], refined[50..]);
}

/// The initial-speed search runs the vehicle and the controller only (the occupant feeds
/// nothing back): their outputs are those of the whole system's run, bit for bit.
#[test]
fn the_search_plan_leaves_the_occupant_out_and_changes_no_vehicle_output() {
    let plan = plan();
    let search = crashsim::study::search_plan(&plan).unwrap();
    assert_eq!(search.names, ["controller", "vehicle"]);
    let ov = vec![
        Override::new("vehicle", "v0", Value::Real(20.0)),
        Override::new("vehicle", "barrier_distance", Value::Real(1e6)),
        Override::new("controller", "case", Value::Integer(5)),
    ];
    let settings = ms(0.3);
    let cols = search.columns();
    let at: Vec<usize> = cols
        .iter()
        .map(|c| plan.columns().iter().position(|d| d == c).unwrap())
        .collect();
    let mut whole: Vec<Vec<f64>> = Vec::new();
    cosim::run(
        &plan,
        &ov,
        settings,
        Refinement::None,
        &mut Fmus,
        &mut |_, r| {
            whole.push(at.iter().map(|&k| r[k]).collect());
            Ok(())
        },
    )
    .unwrap();
    let mut part: Vec<Vec<f64>> = Vec::new();
    cosim::run(
        &search,
        &ov,
        settings,
        Refinement::None,
        &mut Fmus,
        &mut |_, r| {
            part.push(r.to_vec());
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(part, whole);
    // A plan that leaves out a component another one needs is refused.
    let vehicle = plan.component("vehicle").unwrap();
    let e = plan.restricted(&[vehicle]).err().expect("refused").0;
    assert!(
        e.contains("component vehicle is fed by component controller"),
        "{e}"
    );
}
