//! The monolithic in-process master (bench::mono) runs the models through the same algorithm
//! (`crashsim::engine::run`) as `crashsim` driving the packaged FMUs through the C ABI: it
//! must give the SAME numbers, bit for bit (same models' code, same arithmetic, same order of
//! operations).
//!
//! Needs the packaged FMUs (`./build.sh`).

use bench::mono::{self, Mono, Work};
use crashsim::engine::{self as cosim, Fmus, Refinement, Settings};
use crashsim::study;
use crashsim::study::scenario;

fn rows_of(
    run: impl FnOnce(&mut dyn FnMut(f64, &[f64]) -> Result<(), crashsim::Error>),
) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    run(&mut |t, row| {
        let mut r = vec![t];
        r.extend_from_slice(row);
        rows.push(r);
        Ok(())
    });
    rows
}

/// Every output at every communication point, for a pre-crash + crash run of each case.
#[test]
fn every_row_is_bit_identical() {
    let (system, plan) = bench::load_study().unwrap();
    let m = Mono::new(&system, &plan).unwrap();
    let cols = plan.columns();
    for case in 1..=5 {
        let mut sc = scenario::paper()[case].clone();
        sc.after_impact = 0.3;
        // A plausible initial speed and barrier (no search needed to compare the masters).
        let ov = study::overrides(&plan, &sc, 26.0, 38.0).unwrap();
        let settings = Settings {
            start: 0.0,
            stop: sc.stop_time(),
            step: sc.communication_step,
            input_derivatives: true,
        };
        let a = rows_of(|sink| {
            cosim::run(&plan, &ov, settings, Refinement::None, &mut Fmus, sink).unwrap();
        });
        let b = rows_of(|sink| m.run(&ov, settings, sink).unwrap());
        assert_eq!(a.len(), b.len());
        let mut max_diff = 0.0f64;
        let mut first = None;
        for (k, (ra, rb)) in a.iter().zip(&b).enumerate() {
            for (j, (x, y)) in ra.iter().zip(rb).enumerate() {
                if x.to_bits() != y.to_bits() {
                    max_diff = max_diff.max((x - y).abs());
                    first.get_or_insert((k, j));
                }
            }
        }
        if let Some((k, j)) = first {
            let name = if j == 0 { "time" } else { &cols[j - 1] };
            panic!(
                "case {case}: first difference at row {k} ({name}): {} vs {}; max |diff| {max_diff:e}",
                a[k][j], b[k][j]
            );
        }
    }
}

/// The whole study (validation + cases 1-5 with their initial-speed searches): same resolved
/// speeds, barriers, iteration counts, peaks and residuals.
#[test]
fn the_study_is_bit_identical() {
    let (system, plan) = bench::load_study().unwrap();
    let m = Mono::new(&system, &plan).unwrap();
    for sc in scenario::paper() {
        let a = study::run(&plan, &sc, &mut Fmus, study::Record::Peaks).unwrap();
        let mut work = Work::default();
        let b = mono::run_scenario(&m, &plan, &sc, &mut work).unwrap();
        assert_eq!(a.resolved, b.resolved, "{}", sc.id);
        assert_eq!(a.peaks.len(), b.peaks.len());
        for ((ka, pa), (kb, pb)) in a.peaks.iter().zip(&b.peaks) {
            assert_eq!(ka, kb);
            assert_eq!(pa.value.to_bits(), pb.value.to_bits(), "{} {ka}", sc.id);
            assert_eq!(pa.time.to_bits(), pb.time.to_bits(), "{} {ka}", sc.id);
        }
        assert_eq!(a.energy_residual.to_bits(), b.energy_residual.to_bits());
        assert_eq!(a.rebound_speed.to_bits(), b.rebound_speed.to_bits());
        assert!(work.runs >= 1);
    }
}

/// A component whose FMU is no model this crate links (the PI controller test fixture), an FMU
/// whose variables differ from the linked model's, and a plan made from another system are
/// refused with a message that names them.
#[test]
fn the_monolithic_master_refuses_what_it_cannot_run_in_process() {
    let (mut system, _) = bench::load_study().unwrap();
    let pi = bench::root().join("dist/fixtures/pi_controller.fmu");
    assert!(pi.is_file(), "{} is missing: run ./build.sh", pi.display());
    system.replace_fmu("controller", &pi).unwrap();
    let plan = crashsim::engine::Plan::new(&system).unwrap();
    let e = Mono::new(&system, &plan).err().expect("refused").0;
    assert!(
        e.contains("component controller")
            && e.contains("knows abs, vehicle and occupant, not pi_controller"),
        "{e}"
    );

    // An FMU whose variables are not those of the model linked for its identifier.
    let (study, mut stale) = bench::load_study().unwrap();
    let renamed_var = stale.fmus[1].vars[0].name.clone() + "_old";
    std::sync::Arc::get_mut(&mut stale.fmus[1])
        .expect("the plan's only handle on its FMU")
        .vars[0]
        .name = renamed_var.clone();
    let e = Mono::new(&study, &stale).err().expect("refused").0;
    assert!(
        e.contains("component vehicle")
            && e.contains("does not fit the vehicle model")
            && e.contains(&format!("value reference 0 is {renamed_var}")),
        "{e}"
    );

    let (other, study_plan) = bench::load_study().unwrap();
    let mut renamed = other;
    renamed.components[0].name = "ecu".into();
    let e = Mono::new(&renamed, &study_plan).err().expect("refused").0;
    assert!(e.contains("the plan has components controller"), "{e}");
}
