//! Energy bookkeeping: kinetic, potential and rail energy, and the accumulated dissipation and
//! work that the energy balance of the outputs adds up.

use super::model::Vehicle;
use serde::{Deserialize, Serialize};

/// Accumulated dissipation and work, J.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Energy {
    pub(super) damper: f64,
    pub(super) brake: f64,
    pub(super) tyre: f64,
    pub(super) tyre_moment: f64,
    pub(super) actuator: f64,
}

impl Vehicle {
    pub(super) fn kinetic_energy(&self) -> f64 {
        let p = &self.params;
        let [v, zd, td] = self.vel;
        0.5 * p.mass * (v * v + zd * zd)
            + 0.5 * p.pitch_inertia * td * td
            + 0.5 * p.wheel_inertia_front * self.omega[0] * self.omega[0]
            + 0.5 * p.wheel_inertia_rear * self.omega[1] * self.omega[1]
    }

    pub(super) fn potential_energy(&self) -> f64 {
        let p = &self.params;
        let (s_front, s_rear) = p.static_axle_loads();
        let spring = |k: f64, s: f64, e: f64| 0.5 * k * e * e - s * e;
        p.mass * p.gravity * self.pos[1]
            + spring(p.k_susp_front, s_front, self.axles[0].travel)
            + spring(p.k_susp_rear, s_rear, self.axles[1].travel)
    }

    pub(super) fn rail_energy(&self) -> f64 {
        let p = &self.params;
        let [du, dl] = self.eval.rail_deflection;
        self.rails[0].absorbed_energy(&p.upper_rail, p.rail_restitution, du)
            + self.rails[1].absorbed_energy(&p.lower_rail, p.rail_restitution, dl)
    }
}
