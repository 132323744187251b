//! The neck outputs (pivot-2 moment, axial and shear force on the head-neck mass): their value
//! at rest, and the head-neck mass's rotation about its CG, which they must balance with the
//! integrated angular acceleration (an independent check of the forces against the equations
//! of motion).

mod common;

use common::*;
use occupant::physics::{Occupant, OccupantParams};

#[test]
fn at_rest_the_neck_carries_the_head_weight() {
    let p = OccupantParams::default();
    let o = Occupant::new(p.clone(), &ZERO).unwrap().outputs();
    assert!(
        (o.neck_axial_force + p.m3 * p.gravity).abs() < 1e-9,
        "{o:?}"
    );
    assert!(
        o.neck_shear_force.abs() < 1e-9 && o.neck_moment.abs() < 1e-12,
        "{o:?}"
    );
}

#[test]
fn neck_loads_balance_the_head_rotation_in_a_crash() {
    // I3 θ̈3 = −(l3 / 2) · shear − moment for the head-neck rod (I3 = m3 l3² / 12 about its CG),
    // with θ̈3 from the equations of motion: the loads are consistent with the dynamics.
    let mut rng = Rng::new(14);
    for _ in 0..5 {
        let p = OccupantParams::default();
        let traj = Trajectory::random(&mut rng);
        let mut occ = Occupant::new(p.clone(), &traj.at(0.0)).unwrap();
        let comm = 1e-3;
        let i3 = p.m3 * p.l3 * p.l3 / 12.0;
        let mut largest = 0.0f64;
        for k in 0..200 {
            let (m, rate) = traj.secant(k as f64 * comm, comm);
            occ.advance(&m, &rate, comm).unwrap();
            let o = occ.outputs();
            let lhs = i3 * o.theta3_ddot;
            let rhs = -0.5 * p.l3 * o.neck_shear_force - o.neck_moment;
            let scale = (0.5 * p.l3 * o.neck_shear_force).abs() + o.neck_moment.abs() + 1.0;
            assert!((lhs - rhs).abs() < 1e-9 * scale, "step {k}: {lhs} vs {rhs}");
            assert_eq!(o.neck_moment, p.k_r23 * o.neck_angle);
            largest = largest.max(o.neck_axial_force.abs());
        }
        assert!(largest > 0.5 * p.m3 * p.gravity, "{largest}");
    }
}
