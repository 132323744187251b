//! The occupant state ([`Occupant`]): construction and its checks, the explicit
//! central-difference (kick-drift-kick) time stepping inside a communication step, and
//! the [`Outputs`].

use super::energy::{kinetic_energy, potential_energy};
use super::equations::{accelerations, linearised_eigenvalues, mass_matrix};
use super::frame::{solve, Coefficients, Frame};
use super::kinematics::{
    belt_forces, belt_stretch, cg_accelerations, longitudinal_upper_cg, VehicleMotion,
};
use super::params::OccupantParams;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Output values of the occupant model at the current time: the FMU's outputs, in
/// value-reference order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(output)]
pub struct Outputs {
    /// Lower-body absolute longitudinal position
    ///
    /// Lower-body longitudinal position, m.
    #[fmi(unit = "m")]
    pub x1: f64,
    /// Lower-body velocity
    ///
    /// Lower-body velocity, m/s.
    #[fmi(unit = "m/s")]
    pub x1_dot: f64,
    /// Lower-body acceleration
    ///
    /// Lower-body acceleration, m/s².
    #[fmi(unit = "m/s2")]
    pub x1_ddot: f64,
    /// Middle-body angle from the vertical (forward positive)
    ///
    /// Middle-body angle from the vertical, rad.
    #[fmi(unit = "rad")]
    pub theta2: f64,
    /// Middle-body angular rate
    ///
    /// Middle-body angular rate, rad/s.
    #[fmi(unit = "rad/s")]
    pub theta2_dot: f64,
    /// Middle-body angular acceleration
    ///
    /// Middle-body angular acceleration, rad/s².
    #[fmi(unit = "rad/s2")]
    pub theta2_ddot: f64,
    /// Upper-body (head and neck) angle from the vertical (forward positive)
    ///
    /// Upper-body angle from the vertical, rad.
    #[fmi(unit = "rad")]
    pub theta3: f64,
    /// Upper-body angular rate
    ///
    /// Upper-body angular rate, rad/s.
    #[fmi(unit = "rad/s")]
    pub theta3_dot: f64,
    /// Upper-body angular acceleration
    ///
    /// Upper-body angular acceleration, rad/s².
    #[fmi(unit = "rad/s2")]
    pub theta3_ddot: f64,
    /// Relative angle theta3 - theta2
    ///
    /// Neck angle θ3 - θ2, rad.
    #[fmi(unit = "rad")]
    pub neck_angle: f64,
    /// Relative angular acceleration theta3'' - theta2''
    ///
    /// Neck angular acceleration θ̈3 - θ̈2, rad/s².
    #[fmi(unit = "rad/s2")]
    pub neck_angle_ddot: f64,
    /// Lower-body displacement relative to the vehicle, x1 - x (the lower belt stretch)
    ///
    /// Lower-body displacement relative to the vehicle, x1 - x (= lower belt stretch δ1), m.
    #[fmi(unit = "m")]
    pub lower_body_displacement: f64,
    /// Upper belt stretch (eq 22b)
    ///
    /// Upper belt stretch δ2 (eq 22b), m.
    #[fmi(unit = "m")]
    pub upper_belt_stretch: f64,
    /// Forward travel of the upper-body CG relative to the vehicle CG translation since the start
    ///
    /// Forward travel of the upper-body CG relative to the vehicle CG translation, `X_m3(t) -
    /// X_m3(0) - (x(t) - x(0))`, m.
    #[fmi(unit = "m")]
    pub head_displacement: f64,
    /// Lower belt spring + damper force, positive when restraining
    ///
    /// Lower belt spring + damper force, N, positive when holding the occupant back.
    #[fmi(unit = "N")]
    pub belt_force_lower: f64,
    /// Upper belt spring + damper force, positive when restraining
    ///
    /// Upper belt spring + damper force, N, positive when holding the occupant back.
    #[fmi(unit = "N")]
    pub belt_force_upper: f64,
    /// Resultant absolute acceleration of the upper-body CG (vehicle heave included, gravity not)
    ///
    /// Magnitude of the absolute acceleration of the upper-body CG (heave included, gravity not),
    /// m/s².
    #[fmi(unit = "m/s2")]
    pub head_acceleration: f64,
    /// Resultant absolute acceleration of the middle-body CG (vehicle heave included, gravity not)
    ///
    /// Magnitude of the absolute acceleration of the middle-body CG (heave included, gravity not),
    /// m/s².
    #[fmi(unit = "m/s2")]
    pub chest_acceleration: f64,
    /// Occupant kinetic energy E (eq 20, corrected)
    ///
    /// Kinetic energy E, J.
    #[fmi(unit = "J")]
    pub energy_kinetic: f64,
    /// Occupant potential energy V (eq 21, heave included)
    ///
    /// Potential energy V (eq 21), J.
    #[fmi(unit = "J")]
    pub energy_potential: f64,
    /// Energy dissipated in the belt dampers since the start
    ///
    /// Energy dissipated in the belt dampers since the start, J.
    #[fmi(unit = "J")]
    pub energy_dissipated: f64,
    /// Neck moment: the pivot-2 spring moment k_r23 (theta3 - theta2), flexion (head forward) positive
    ///
    /// Moment of the pivot-2 spring, `k_r23 (θ3 − θ2)`, N m, positive in flexion (the head-neck
    /// mass rotated forward of the middle body). The neck criterion Nij reads it as the neck's
    /// bending moment (an estimate: the neck of a 3-mass model, not a dummy's load cell).
    #[fmi(unit = "N.m")]
    pub neck_moment: f64,
    /// Axial force of the neck on the head-neck mass at pivot 2, tension positive (gravity included)
    ///
    /// Axial force the neck (pivot 2) exerts on the head-neck mass, along its axis, N: tension
    /// (pulling the mass toward pivot 2) positive. From Newton's law for the mass, `m3 (a3 −
    /// g)` with `a3` the absolute acceleration of its CG (heave included) and `g` gravity, so
    /// at rest it is the compression `−m3 g`.
    #[fmi(unit = "N")]
    pub neck_axial_force: f64,
    /// Shear force of the neck on the head-neck mass at pivot 2, perpendicular to its axis, forward positive
    ///
    /// Shear force the neck (pivot 2) exerts on the head-neck mass, perpendicular to its axis
    /// (forward when upright positive), N; the other component of `m3 (a3 − g)`.
    #[fmi(unit = "N")]
    pub neck_shear_force: f64,
}

/// State of the occupant model. Serialising and deserialising it (parameters
/// included) restores it bit-exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Occupant {
    params: OccupantParams,
    time: f64,
    q: [f64; 3],
    qdot: [f64; 3],
    qddot: [f64; 3],
    motion: VehicleMotion,
    x_m3_start: f64,
    energy_dissipated: f64,
}

impl Occupant {
    /// Occupant sitting upright (θ2 = θ3 = 0, no angular rates), moving with the
    /// vehicle (u̇ = 0, i.e. ẋ1 = v) with the belts at rest: u = x1 - x = the
    /// stiffness-weighted mean of the two slacks (zero with zero slack), which leaves no
    /// net belt force on the lower body. The state does not depend on `motion`, which
    /// only sets the absolute outputs at the start (`x1`, `x1_dot`, the energies).
    pub fn new(params: OccupantParams, motion: &VehicleMotion) -> Result<Self, String> {
        let (k1, k2) = (params.belt_stiffness_lower(), params.belt_stiffness_upper());
        let offset = if k1 + k2 > 0.0 {
            (k1 * params.slack_lower + k2 * params.slack_upper) / (k1 + k2)
        } else {
            params.slack_lower
        };
        Self::with_state(params, motion, [offset, 0.0, 0.0], [0.0; 3])
    }

    /// Occupant in an arbitrary initial state relative to the vehicle, `q = (u, θ2, θ3)`,
    /// `qdot = (u̇, θ̇2, θ̇3)` with `u = x1 - x`. The head displacement output is measured
    /// from this state.
    pub fn with_state(
        params: OccupantParams,
        motion: &VehicleMotion,
        q: [f64; 3],
        qdot: [f64; 3],
    ) -> Result<Self, String> {
        params.validate()?;
        if !motion.is_finite() {
            return Err(format!("vehicle motion inputs are not finite: {motion:?}"));
        }
        if !q.iter().chain(qdot.iter()).all(|c| c.is_finite()) {
            return Err(format!(
                "occupant initial state is not finite: q = {q:?}, qdot = {qdot:?}"
            ));
        }
        // Positive definiteness of A, checked in the upright posture ...
        if mass_matrix(&params, &Vector3::zeros()).cholesky().is_none() {
            return Err(
                "occupant mass matrix (eq 26b) is not positive definite in the \
                 upright posture (needs m1, m2, m3, l2, l3 > 0)"
                    .to_string(),
            );
        }
        // ... and the internal step against the fastest linearised mode.
        let ev = linearised_eigenvalues(&params)?;
        let omega_max = ev.max().max(0.0).sqrt();
        if params.internal_step * omega_max > 1.0 {
            return Err(format!(
                "parameter internal_step = {} is too large for the explicit integrator: \
                 the fastest linearised mode has omega = {:.1} rad/s, so internal_step \
                 must be <= {:.3e} s",
                params.internal_step,
                omega_max,
                1.0 / omega_max
            ));
        }
        let qv = Vector3::from(q);
        let qdv = Vector3::from(qdot);
        // ... and at the initial state itself (the check that the run-time solve
        // repeats at every evaluation).
        let qdd = accelerations(&params, &qv, &qdv, motion)?;
        let x_m3_start = longitudinal_upper_cg(&params, &qv, motion.theta);
        Ok(Self {
            params,
            time: 0.0,
            q,
            qdot,
            qddot: qdd.into(),
            motion: *motion,
            x_m3_start,
            energy_dissipated: 0.0,
        })
    }

    /// Sets the current time (e.g. the FMI start time) without changing the state.
    pub fn with_start_time(mut self, t0: f64) -> Self {
        self.time = t0;
        self
    }

    /// Model parameters.
    pub fn params(&self) -> &OccupantParams {
        &self.params
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Generalised coordinates relative to the vehicle, `(u, θ2, θ3)` with `u = x1 - x`.
    pub fn q(&self) -> [f64; 3] {
        self.q
    }

    /// Generalised velocities relative to the vehicle, `(u̇, θ̇2, θ̇3)`.
    pub fn qdot(&self) -> [f64; 3] {
        self.qdot
    }

    /// Vehicle motion at the current time (the end of the last step).
    pub fn motion(&self) -> &VehicleMotion {
        &self.motion
    }

    /// Advances by one communication step of length `h` (> 0). The vehicle motion
    /// inside the step is `start + s · rate` for `s` in `[0, h]` (a zero `rate`
    /// holds the start values). Sub-steps are `internal_step` long, the last one
    /// shortened so that the step ends exactly at `h`. On error the state is left
    /// unchanged.
    pub fn advance(
        &mut self,
        start: &VehicleMotion,
        rate: &VehicleMotion,
        h: f64,
    ) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communication step h = {h} must be finite and > 0"));
        }
        if !start.is_finite() || !rate.is_finite() {
            return Err(format!(
                "vehicle motion inputs are not finite: start = {start:?}, rate = {rate:?}"
            ));
        }
        let p = &self.params;
        let dt = p.internal_step;
        let n_full = (h / dt).floor();
        let remainder = h - n_full * dt;
        let n_steps = n_full as u64 + u64::from(remainder > 1e-9 * dt);

        let mut q = Vector3::from(self.q);
        let mut v = Vector3::from(self.qdot);
        let mut dissipated = self.energy_dissipated;
        let mut s0 = 0.0;
        let mut m0 = *start;
        // The parameters' combinations once per step; the posture's trigonometry and the
        // inverse mass matrix once per sub-step, for its three evaluations of the accelerations.
        let coef = Coefficients::new(p);
        let frame = Frame::new(&coef, &q, &m0);
        let mut a0 = solve(&frame, &frame.inverse_mass_matrix()?, &q, &v)?;
        let mut power0 = 2.0 * frame.dissipation(&v);
        for k in 1..=n_steps {
            let s1 = if k == n_steps { h } else { k as f64 * dt };
            let step = s1 - s0;
            let m1 = start.advanced(rate, s1);
            // kick - drift
            let v_half = v + 0.5 * step * a0;
            q += step * v_half;
            flush(&mut q);
            let frame = Frame::new(&coef, &q, &m1);
            let inverse = frame.inverse_mass_matrix()?;
            // closing kick: the velocity-dependent forces are evaluated explicitly
            // at a predicted end velocity, then once more at the corrected one.
            let a_pred = solve(&frame, &inverse, &q, &v_half)?;
            let v_pred = v_half + 0.5 * step * a_pred;
            let a_corr = solve(&frame, &inverse, &q, &v_pred)?;
            v = v_half + 0.5 * step * a_corr;
            flush(&mut v);
            // start of the next sub-step (and the end-of-step accelerations)
            a0 = solve(&frame, &inverse, &q, &v)?;
            let power1 = 2.0 * frame.dissipation(&v);
            dissipated += 0.5 * step * (power0 + power1);
            power0 = power1;
            s0 = s1;
            m0 = m1;
        }
        let m_end = if n_steps == 0 {
            start.advanced(rate, h)
        } else {
            m0
        };
        if n_steps == 0 {
            a0 = accelerations(p, &q, &v, &m_end)?;
        }
        flush(&mut a0);
        self.q = q.into();
        self.qdot = v.into();
        self.qddot = a0.into();
        self.motion = m_end;
        self.energy_dissipated = dissipated;
        self.time += h;
        Ok(())
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let p = &self.params;
        let m = &self.motion;
        let q = Vector3::from(self.q);
        let qd = Vector3::from(self.qdot);
        let qdd = Vector3::from(self.qddot);
        let (d1, d2) = belt_stretch(p, &q, m);
        let (fl, fu) = belt_forces(p, &q, &qd, m);
        let acc = cg_accelerations(p, &q, &qd, &qdd, m);
        let norm = |(ax, ay): (f64, f64)| ax.hypot(ay);
        // force of pivot 2 on the head-neck mass (Newton: m3 a3 = F + m3 g, y up), in its axis
        // (s3, c3) and across it (c3, -s3)
        let (s3, c3) = q[2].sin_cos();
        let (fx, fy) = (p.m3 * acc[2].0, p.m3 * (acc[2].1 + p.gravity));
        Outputs {
            x1: m.x + q[0],
            x1_dot: m.v + qd[0],
            x1_ddot: m.a + qdd[0],
            theta2: q[1],
            theta2_dot: qd[1],
            theta2_ddot: qdd[1],
            theta3: q[2],
            theta3_dot: qd[2],
            theta3_ddot: qdd[2],
            neck_angle: q[2] - q[1],
            neck_angle_ddot: qdd[2] - qdd[1],
            lower_body_displacement: d1,
            upper_belt_stretch: d2,
            head_displacement: longitudinal_upper_cg(p, &q, m.theta) - self.x_m3_start,
            belt_force_lower: fl,
            belt_force_upper: fu,
            head_acceleration: norm(acc[2]),
            chest_acceleration: norm(acc[1]),
            energy_kinetic: kinetic_energy(p, &q, &qd, m),
            energy_potential: potential_energy(p, &q, m),
            energy_dissipated: self.energy_dissipated,
            neck_moment: p.k_r23 * (q[2] - q[1]),
            neck_axial_force: -(fx * s3 + fy * c3),
            neck_shear_force: fx * c3 - fy * s3,
        }
    }
}

fn flush(v: &mut Vector3<f64>) {
    for c in v.iter_mut() {
        if c.abs() < f64::MIN_POSITIVE {
            *c = 0.0;
        }
    }
}
