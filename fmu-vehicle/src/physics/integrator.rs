//! Time stepping: communication steps split into kick-drift-kick sub-steps.

// Index loops over the parallel per-DOF / per-axle arrays read better than zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::equations::{actuator_force, Corrected, Equations};
use super::io::Inputs;
use super::model::Vehicle;

/// Below this a velocity (m/s, rad/s) or a position (m, rad) is set to zero after each
/// sub-step: physically nothing, and above the square root of `f64::MIN_POSITIVE` (1.5e-154),
/// so that squares and products with the forces (the kinetic energy, the work of each force
/// group) stay normal numbers. A result in or below the subnormal range costs a microcode
/// assist per operation on x86: after the car stops, its speed decays exponentially, and
/// with the flush at `f64::MIN_POSITIVE` the sub-steps ran about twice as slow for the 2 s
/// the speed took from 1e-154 to 1e-308 (bench section 4, AMD EPYC).
const NEGLIGIBLE: f64 = 1e-150;

fn flush(v: &mut f64) {
    if v.abs() < NEGLIGIBLE {
        *v = 0.0;
    }
}

impl Vehicle {
    /// Integrates over one communication step of length `h` (> 0, finite; anything else is
    /// ignored) with the inputs held constant. The step is split into sub-steps of
    /// `internal_step`; a last, shorter sub-step makes the end time exactly `time + h`. A
    /// remainder below 1e-9 internal steps (float error in `h`) is treated as zero, so a step
    /// that is a multiple of `internal_step` runs whole sub-steps only.
    pub fn advance(&mut self, inputs: &Inputs, h: f64) {
        self.advance_with::<Corrected>(inputs, h);
    }

    /// [`Vehicle::advance`] with the force laws `E` (the tests run printed forms through it).
    pub(crate) fn advance_with<E: Equations>(&mut self, inputs: &Inputs, h: f64) {
        if !(h > 0.0 && h.is_finite()) {
            return;
        }
        let inputs = inputs.sanitized();
        if inputs != self.eval.inputs {
            // The forces at the start of the step must see the new inputs.
            let vel = self.eval.velocities;
            self.evaluate::<E>(&inputs, vel);
        }
        let dt = self.params.internal_step;
        let mut n = (h / dt).floor();
        let mut rest = h - n * dt;
        if rest >= dt * (1.0 - 1e-9) {
            n += 1.0;
            rest = 0.0;
        }
        if rest.abs() <= dt * 1e-9 {
            rest = 0.0;
        }
        let t_end = self.time + h;
        let n = n as u64;
        for _ in 0..n {
            self.step::<E>(&inputs, dt);
        }
        if rest > 0.0 {
            self.step::<E>(&inputs, rest);
        }
        self.time = t_end;
    }

    /// One kick-drift-kick (velocity-Verlet, i.e. central-difference) step of length `h`.
    fn step<E: Equations>(&mut self, inputs: &Inputs, h: f64) {
        let start = self.velocities();
        self.kick(inputs, 0.5 * h);
        // Drift.
        for j in 0..3 {
            self.pos[j] += h * self.vel[j];
        }
        let (s_front, s_rear) = self.params.static_axle_loads();
        let statics = [s_front, s_rear];
        let stiff = [self.params.k_susp_front, self.params.k_susp_rear];
        let damp = [self.params.c_susp_front, self.params.c_susp_rear];
        for k in 0..2 {
            if self.axles[k].lifted {
                // The massless wheel hangs: spring, damper and actuator forces balance.
                let e = self.axles[k].travel;
                let u = actuator_force(&self.params, inputs.active(k), e);
                let rate = (statics[k] - stiff[k] * e + u) / damp[k];
                let de = h * rate;
                self.axles[k].travel = e + de;
                self.energy.actuator += u * de;
                self.energy.damper += damp[k] * rate * de;
            }
        }
        // Velocity-dependent forces see the velocities extrapolated to the end of the step
        // (twice the first half-kick), which keeps the scheme second order; a wheel that is
        // locked or stopping is not extrapolated through zero.
        let mid = self.velocities();
        let mut vel = [0.0; 5];
        for j in 0..5 {
            let extrapolated = 2.0 * mid[j] - start[j];
            vel[j] = if j >= 3 && extrapolated * mid[j] <= 0.0 {
                0.0
            } else {
                extrapolated
            };
        }
        self.evaluate::<E>(inputs, vel);
        self.kick(inputs, 0.5 * h);
        for v in self.vel.iter_mut().chain(self.omega.iter_mut()) {
            flush(v);
        }
        for q in self.pos.iter_mut() {
            flush(q);
        }
    }

    /// Half-step velocity update with the last evaluated forces; the work of each force group
    /// is accumulated with the mean velocity over the update, which is exactly the change of
    /// kinetic energy the update produces.
    fn kick(&mut self, inputs: &Inputs, hh: f64) {
        let p = &self.params;
        let inertia = [p.mass, p.mass, p.pitch_inertia];
        let e = &self.eval;
        for j in 0..3 {
            let old = self.vel[j];
            let new = old + hh * e.total(j) / inertia[j];
            let mean_dt = 0.5 * (old + new) * hh;
            self.energy.damper -= e.damper[j] * mean_dt;
            self.energy.actuator += e.actuator[j] * mean_dt;
            self.energy.tyre -= e.tyre[j] * mean_dt;
            if j == 2 {
                self.energy.tyre_moment -= e.tyre[j] * mean_dt;
            }
            self.vel[j] = new;
        }
        let wheel_inertia = [p.wheel_inertia_front, p.wheel_inertia_rear];
        for k in 0..2 {
            let old = self.omega[k];
            let free = old + hh * e.tyre_torque[k] / wheel_inertia[k];
            // Coulomb brake: removes up to hh T_b / I of spin, never reverses it.
            let cap = hh * inputs.brake(k) / wheel_inertia[k];
            let new = if free.abs() <= cap {
                0.0
            } else {
                free - cap.copysign(free)
            };
            let mean = 0.5 * (old + new);
            self.energy.tyre -= hh * e.tyre_torque[k] * mean;
            self.energy.brake += wheel_inertia[k] * (free - new) * mean;
            self.omega[k] = new;
        }
    }
}
