//! The refined communication step of the criteria run (`cosim::run_refined`): up to the time it
//! starts, the run is the plain run bit for bit; after it, the communication points are the
//! finer grid; a start that is not a communication point is refused.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh first`).

use crashsim::cosim::{self, Override, Plan, Refine, Settings};
use crashsim::ssd::{System, Value};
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

#[test]
fn refined_run_is_the_plain_run_up_to_the_refinement() {
    let plan = plan();
    let ov = vec![
        Override::new("vehicle", "v0", Value::Real(15.0)),
        Override::new("vehicle", "barrier_distance", Value::Real(0.0)),
    ];
    let settings = Settings {
        start: 0.0,
        stop: 0.1,
        step: 1e-3,
        input_derivatives: true,
    };
    let mut plain: Vec<(f64, Vec<f64>)> = Vec::new();
    cosim::run(&plan, &ov, settings, &mut |t, r| {
        plain.push((t, r.to_vec()));
        Ok(())
    })
    .unwrap();
    let mut fine: Vec<(f64, Vec<f64>)> = Vec::new();
    let refine = Refine {
        from: 0.05,
        step: 1e-4,
    };
    cosim::run_refined(&plan, &ov, settings, refine, &mut |t, r| {
        fine.push((t, r.to_vec()));
        Ok(())
    })
    .unwrap();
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
    let e = cosim::run_refined(
        &plan,
        &ov,
        settings,
        Refine {
            from: 0.0505,
            step: 1e-4,
        },
        &mut |_, _| Ok(()),
    )
    .unwrap_err();
    assert!(e.0.contains("must be a communication point"), "{e}");
}
