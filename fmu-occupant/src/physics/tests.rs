//! Unit tests of the private kinematics: the body CG velocities and accelerations are
//! the time derivatives of the positions.

use super::kinematics::{body_positions, cg_accelerations, velocities, VehicleMotion};
use super::OccupantParams;
use nalgebra::Vector3;

#[test]
fn positions_match_velocities() {
    // the private velocity and acceleration formulas are the time derivatives
    // of the positions (central differences along a smooth trajectory)
    let p = OccupantParams::default();
    let traj = |t: f64| {
        let q = Vector3::new(0.3 + 2.0 * t, 0.2 + 3.0 * t * t, -0.1 + (4.0 * t).sin());
        let qd = Vector3::new(2.0, 6.0 * t, 4.0 * (4.0 * t).cos());
        let qdd = Vector3::new(0.0, 6.0, -16.0 * (4.0 * t).sin());
        let m = VehicleMotion {
            x: 10.0 * t,
            v: 10.0,
            z: 0.02 * (9.0 * t).sin(),
            z_dot: 0.18 * (9.0 * t).cos(),
            z_ddot: -1.62 * (9.0 * t).sin(),
            theta: 0.1 * (7.0 * t).cos(),
            theta_dot: -0.7 * (7.0 * t).sin(),
            theta_ddot: -4.9 * (7.0 * t).cos(),
            a: 0.0,
        };
        (q, qd, qdd, m)
    };
    let t = 0.37;
    let eps = 1e-5;
    let (q, qd, qdd, m) = traj(t);
    let (qa, _, _, ma) = traj(t + eps);
    let (qb, _, _, mb) = traj(t - eps);
    let pa = body_positions(&p, &qa, &ma);
    let pb = body_positions(&p, &qb, &mb);
    let vel = velocities(&p, &q, &qd, &m);
    for i in 0..3 {
        let vx = (pa[i].0 - pb[i].0) / (2.0 * eps);
        let vy = (pa[i].1 - pb[i].1) / (2.0 * eps);
        assert!(
            (vx - vel[i].0).abs() < 1e-6,
            "body {i} vx {vx} {}",
            vel[i].0
        );
        assert!(
            (vy - vel[i].1).abs() < 1e-6,
            "body {i} vy {vy} {}",
            vel[i].1
        );
    }
    let (_, qda, _, ma) = traj(t + eps);
    let (_, qdb, _, mb) = traj(t - eps);
    let va = velocities(&p, &qa, &qda, &ma);
    let vb = velocities(&p, &qb, &qdb, &mb);
    let acc = cg_accelerations(&p, &q, &qd, &qdd, &m);
    for i in 0..3 {
        let ax = (va[i].0 - vb[i].0) / (2.0 * eps);
        let ay = (va[i].1 - vb[i].1) / (2.0 * eps);
        assert!(
            (ax - acc[i].0).abs() < 1e-5,
            "body {i} ax {ax} {}",
            acc[i].0
        );
        assert!(
            (ay - acc[i].1).abs() < 1e-5,
            "body {i} ay {ay} {}",
            acc[i].1
        );
    }
}
