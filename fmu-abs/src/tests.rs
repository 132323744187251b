//! Tests of the controller through the FMI layer, in-process.

use super::*;
use fmi2cs::instance::State;
use fmi2cs::{Instance, VarType};

fn instance() -> Instance<Abs> {
    Instance::new("abs-test", None, std::ptr::null_mut(), false)
}

/// The value reference of `name` (the tests address variables by name, as a master does).
fn vr(name: &str) -> u32 {
    fmi2cs::declare::value_reference(Vars::table(), name).expect(name)
}

fn set_real(inst: &mut Instance<Abs>, name: &str, value: f64) {
    inst.set("fmi2SetReal", VarType::Real, &[vr(name)], &[value])
        .unwrap();
}

fn get(inst: &mut Instance<Abs>, name: &str) -> f64 {
    let mut out = 0.0;
    let ty = Vars::table()[vr(name) as usize].ty;
    inst.get("fmi2GetReal", ty, &[vr(name)], |_, v| out = v)
        .unwrap();
    out
}

/// Slip history crossing 0.30 and 0.18 several times, sampled every `period`; the brake must
/// switch at the first sample instant at which the slip has crossed a threshold, no earlier and
/// no later.
#[test]
fn relay_switches_at_sample_instants() {
    let h = 1e-4; // communication step
    let period = 5e-4; // sample period: every 5th step
    let v = 20.0;
    let r = 0.3;
    // A triangle wave of slip between 0.05 and 0.40, period 0.02 s.
    let slip_at = |t: f64| {
        let p = (t / 0.02).fract();
        0.05 + 0.35 * if p < 0.5 { 2.0 * p } else { 2.0 - 2.0 * p }
    };
    let mut inst = instance();
    inst.set("fmi2SetInteger", VarType::Integer, &[vr("case")], &[2.0])
        .unwrap();
    set_real(&mut inst, "sample_period", period);
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    set_real(&mut inst, "v", v);
    set_real(&mut inst, "omega_front", v * (1.0 - slip_at(0.0)) / r);
    set_real(&mut inst, "omega_rear", v / r);
    inst.exit_initialization_mode().unwrap();

    // Independent expectation: a relay evaluated only at t_k = k * period.
    let mut expected_applied = true;
    let mut switches = 0;
    let mut held_slip = slip_at(0.0);
    let n = 1200;
    for i in 0..n {
        let t = i as f64 * h;
        let s = slip_at(t);
        set_real(&mut inst, "omega_front", v * (1.0 - s) / r);
        inst.do_step(t, h).unwrap();
        // The sample instants in [t, t + h): here one every 5 steps.
        if i % 5 == 0 {
            held_slip = s;
            let before = expected_applied;
            if expected_applied && s >= 0.30 {
                expected_applied = false;
            } else if !expected_applied && s <= 0.18 {
                expected_applied = true;
            }
            if before != expected_applied {
                switches += 1;
            }
        }
        let applied = get(&mut inst, "brake_applied_front") != 0.0;
        assert_eq!(applied, expected_applied, "step {i} (t = {t:.4} s)");
        let torque = get(&mut inst, "brake_torque_front");
        assert_eq!(
            torque,
            if expected_applied { 3000.0 } else { 0.0 },
            "step {i}"
        );
        // Outputs change only at sample instants: the reported slip is the held sample.
        assert!(
            (get(&mut inst, "slip_estimate_front") - held_slip).abs() < 1e-12,
            "step {i}"
        );
    }
    assert!(
        switches >= 10,
        "the history must cross the thresholds several times ({switches})"
    );
    // The rear wheel rolls freely: never released.
    assert_eq!(get(&mut inst, "brake_applied_rear"), 1.0);
}

/// With the sample period equal to the communication step, each step takes exactly one sample.
#[test]
fn one_sample_per_step_when_period_equals_step() {
    let h = 1e-3;
    let mut inst = instance();
    set_real(&mut inst, "sample_period", h);
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    set_real(&mut inst, "v", 10.0);
    set_real(&mut inst, "omega_front", 10.0 / 0.3);
    inst.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for k in 0..1000u64 {
        inst.do_step(t, h).unwrap();
        t += h;
        assert_eq!(inst.model().unwrap().next_sample, k + 1, "after step {k}");
    }
}

#[test]
fn initialization_outputs_come_from_the_initial_inputs() {
    let mut inst = instance();
    inst.set("fmi2SetInteger", VarType::Integer, &[vr("case")], &[5.0])
        .unwrap();
    inst.enter_initialization_mode().unwrap();
    set_real(&mut inst, "v", 15.0);
    set_real(&mut inst, "omega_front", 0.0); // locked: slip 1
    set_real(&mut inst, "omega_rear", 50.0);
    assert_eq!(get(&mut inst, "brake_applied_front"), 0.0);
    assert_eq!(get(&mut inst, "suspension_force_front"), 2000.0);
    assert_eq!(get(&mut inst, "suspension_force_rear"), -2000.0);
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.state(), State::StepComplete);
    assert_eq!(get(&mut inst, "brake_torque_rear"), 1500.0);
}

#[test]
fn bad_case_is_refused_at_exit_initialization_and_can_be_fixed() {
    let mut inst = instance();
    inst.set("fmi2SetInteger", VarType::Integer, &[vr("case")], &[7.0])
        .unwrap();
    inst.enter_initialization_mode().unwrap();
    assert!(inst.exit_initialization_mode().is_err());
    assert_eq!(inst.state(), State::InitializationMode);
    inst.set("fmi2SetInteger", VarType::Integer, &[vr("case")], &[3.0])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
}

#[test]
fn variable_table_is_well_formed() {
    fmi2cs::declare::self_check::<Abs>().unwrap();
    // The contract's value references are kept: inputs first, then outputs, then parameters.
    assert_eq!((vr("v"), vr("brake_torque_front"), vr("case")), (0, 5, 13));
}
