//! Validation run of the paper (free rolling into the barrier at 16.1 m/s).

mod common;
use common::{crash_run, validation_params};

#[test]
fn validation_run_crush_rebound_and_energy_balance() {
    let s = crash_run(validation_params(), 0.32, 1e-4);
    let l = &s.last;
    println!("first contact      t = {:.4} s", s.t_contact);
    println!(
        "max crush          {:.4} m at t = {:.4} s",
        s.max_crush, s.t_max_crush
    );
    println!(
        "max rail defl      upper {:.4} m, lower {:.4} m",
        s.max_defl_upper, s.max_defl_lower
    );
    println!(
        "peak deceleration  {:.2} g at t = {:.4} s",
        s.max_decel / 9.81,
        s.t_max_decel
    );
    println!(
        "max pitch          {:.3} deg at t = {:.4} s",
        s.max_pitch.to_degrees(),
        s.t_max_pitch
    );
    println!("min / final v      {:.3} / {:.3} m/s", s.min_v, s.final_v);
    println!(
        "min rear load      {:.1} N, rear lifted: {}",
        s.min_rear_load, s.rear_lifted
    );
    println!("max |residual|     {:.3e}", s.max_abs_residual);
    println!(
        "energies at end: kin {:.1} pot {:.1} damp {:.1} brake {:.1} tyre {:.1} (moment {:.1}) rail {:.1} act {:.1} init {:.1}",
        l.energy_kinetic, l.energy_potential, l.energy_damper, l.energy_brake, l.energy_tyre_slip,
        l.energy_tyre_moment, l.energy_rail, l.energy_actuator, l.energy_initial
    );
    // Expectation from the project notes (section 6): 0.55-0.7 m of crush, the car rebounds.
    assert!(
        (0.55..=0.70).contains(&s.max_crush),
        "max crush {} outside 0.55-0.7 m",
        s.max_crush
    );
    assert!(s.final_v < 0.0, "no rebound: v = {}", s.final_v);
    // Energy balance to 0.1 % of the initial energy, at every sample.
    assert!(s.max_abs_residual < 1e-3, "residual {}", s.max_abs_residual);
}
