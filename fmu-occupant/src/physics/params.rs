//! Parameters of the occupant model ([`OccupantParams`]): values, defaults, derived belt
//! coefficients and the allowed range of each.

use serde::{Deserialize, Serialize};

#[cfg(doc)]
use super::Occupant;

/// Model parameters. Every field is an FMI parameter of the same name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OccupantParams {
    /// Lower-body mass (legs and pelvis), kg. Source: paper, "Secondary impact"
    /// data (26.68 kg). Range (0, 500].
    pub m1: f64,
    /// Middle-body mass (abdomen, thorax, arms), kg. Source: paper, "Secondary
    /// impact" data (46.06 kg). Range (0, 500].
    pub m2: f64,
    /// Upper-body mass (neck and head), kg. Source: paper, "Secondary impact" data
    /// (5.52 kg). Range (0, 100].
    pub m3: f64,
    /// Rotational stiffness of pivot 1 (lower/middle body, acts on θ2 - θ), N m/rad.
    /// Source: paper, "Secondary impact" data (280). Range [0, 1e6].
    pub k_r12: f64,
    /// Rotational stiffness of pivot 2 (middle/upper body, acts on θ3 - θ2), N m/rad.
    /// Source: paper, "Secondary impact" data (200). Range [0, 1e6].
    pub k_r23: f64,
    /// Distance from the vehicle CG to the lower-body CG (pivot 1), m. Source:
    /// paper, "Secondary impact" data (0.30). Range [0, 3].
    pub l1: f64,
    /// Middle-body length (pivot 1 to pivot 2; its CG is at mid-length), m.
    /// Source: paper, "Secondary impact" data (0.427). Range (0, 2].
    pub l2: f64,
    /// Upper-body length (its CG is at mid-length), m. Source: paper, "Secondary
    /// impact" data (0.24). Range (0, 2].
    pub l3: f64,
    /// Lever arm of the upper belt on the middle body (the belt stretch grows by
    /// `l4 sin θ2`, eq 22b), m. Source: paper, "Secondary impact" data (0.30).
    /// Range [0, 2].
    pub l4: f64,
    /// Distance from the vehicle CG to the upper belt anchor, m. Source: paper,
    /// "Secondary impact" data (0.35). Range [0, 3].
    pub l5: f64,
    /// Angle from the vertical through the vehicle CG to the line CG - lower-body
    /// CG (rearwards), rad. Source: project default 60° (the paper gives no value;
    /// places the lower body 0.26 m behind and 0.15 m above the CG). Range [-π, π].
    pub beta: f64,
    /// Angle from the vertical through the vehicle CG to the line CG - upper belt
    /// anchor (rearwards), rad. Source: project default 30° (the paper gives no
    /// value; anchor 0.30 m above and 0.175 m behind the CG). Range [-π, π].
    pub gamma: f64,
    /// Total seat-belt stiffness (lower + upper spring), N/m. Source: paper,
    /// "Secondary impact" (98.1 kN/m). Range [0, 1e8].
    pub belt_stiffness_total: f64,
    /// Fraction of the belt stiffness and damping carried by the upper belt, -.
    /// Source: paper, upper:lower = 2:3, i.e. 0.4. Range [0, 1].
    pub belt_upper_share: f64,
    /// Belt damping ratio ζ, -: the total damping coefficient is
    /// `2 ζ sqrt(k_total (m1 + m2 + m3))`, split like the stiffness. Source: paper
    /// "damping coefficient of 20 %", read as a damping ratio of 0.2 (project
    /// reading). Range [0, 10].
    pub belt_damping_ratio: f64,
    /// Slack (rest offset) of the lower belt spring δs1, m. Source: paper (zero).
    /// Range [0, 0.5].
    pub slack_lower: f64,
    /// Slack (rest offset) of the upper belt spring δs2, m. Source: paper (zero).
    /// Range [0, 0.5].
    pub slack_upper: f64,
    /// Height h of the vehicle CG above the road, m; sets the level of the
    /// gravitational potential energy (eq 21) only. Source: paper, vehicle data
    /// (0.452 m). Range [0, 5].
    pub cg_height: f64,
    /// Gravitational acceleration, m/s². Source: project default 9.81. Range [0, 100].
    pub gravity: f64,
    /// Internal integration step of the central-difference scheme, s. Source:
    /// project default 1e-5 s: far below the explicit stability limit 2 / ω_max
    /// (ω_max ≈ 60 rad/s for the fastest linearised mode with the defaults) and
    /// short against the millisecond features of a crash pulse. Range
    /// [1e-9, 1e-2]; it must also satisfy `internal_step · ω_max <= 1` (checked by
    /// [`Occupant::new`]).
    pub internal_step: f64,
}

impl Default for OccupantParams {
    fn default() -> Self {
        Self {
            m1: 26.68,
            m2: 46.06,
            m3: 5.52,
            k_r12: 280.0,
            k_r23: 200.0,
            l1: 0.30,
            l2: 0.427,
            l3: 0.24,
            l4: 0.30,
            l5: 0.35,
            beta: 60f64.to_radians(),
            gamma: 30f64.to_radians(),
            belt_stiffness_total: 98.1e3,
            belt_upper_share: 0.4,
            belt_damping_ratio: 0.2,
            slack_lower: 0.0,
            slack_upper: 0.0,
            cg_height: 0.452,
            gravity: 9.81,
            internal_step: 1e-5,
        }
    }
}

/// Allowed interval of one parameter.
struct Range {
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
}

impl Range {
    fn check(&self) -> Result<(), String> {
        let below = if self.lo_open {
            self.value <= self.lo
        } else {
            self.value < self.lo
        };
        if !self.value.is_finite() || below || self.value > self.hi {
            let open = if self.lo_open { "(" } else { "[" };
            return Err(format!(
                "parameter {} = {} is outside the allowed range {}{}, {}]",
                self.name, self.value, open, self.lo, self.hi
            ));
        }
        Ok(())
    }
}

impl OccupantParams {
    /// m1 + m2 + m3, kg.
    pub fn total_mass(&self) -> f64 {
        self.m1 + self.m2 + self.m3
    }
    /// Lower belt stiffness k1, N/m.
    pub fn belt_stiffness_lower(&self) -> f64 {
        self.belt_stiffness_total * (1.0 - self.belt_upper_share)
    }
    /// Upper belt stiffness k2, N/m.
    pub fn belt_stiffness_upper(&self) -> f64 {
        self.belt_stiffness_total * self.belt_upper_share
    }
    /// Total belt damping coefficient `2 ζ sqrt(k_total m_total)`, N s/m.
    pub fn belt_damping_total(&self) -> f64 {
        2.0 * self.belt_damping_ratio * (self.belt_stiffness_total * self.total_mass()).sqrt()
    }
    /// Lower belt damping coefficient c1, N s/m.
    pub fn belt_damping_lower(&self) -> f64 {
        self.belt_damping_total() * (1.0 - self.belt_upper_share)
    }
    /// Upper belt damping coefficient c2, N s/m.
    pub fn belt_damping_upper(&self) -> f64 {
        self.belt_damping_total() * self.belt_upper_share
    }

    /// Checks every parameter against its allowed range.
    pub fn validate(&self) -> Result<(), String> {
        use std::f64::consts::PI;
        let r = |name, value, lo, hi, lo_open| Range {
            name,
            value,
            lo,
            hi,
            lo_open,
        };
        let ranges = [
            r("m1", self.m1, 0.0, 500.0, true),
            r("m2", self.m2, 0.0, 500.0, true),
            r("m3", self.m3, 0.0, 100.0, true),
            r("k_r12", self.k_r12, 0.0, 1e6, false),
            r("k_r23", self.k_r23, 0.0, 1e6, false),
            r("l1", self.l1, 0.0, 3.0, false),
            r("l2", self.l2, 0.0, 2.0, true),
            r("l3", self.l3, 0.0, 2.0, true),
            r("l4", self.l4, 0.0, 2.0, false),
            r("l5", self.l5, 0.0, 3.0, false),
            r("beta", self.beta, -PI, PI, false),
            r("gamma", self.gamma, -PI, PI, false),
            r(
                "belt_stiffness_total",
                self.belt_stiffness_total,
                0.0,
                1e8,
                false,
            ),
            r("belt_upper_share", self.belt_upper_share, 0.0, 1.0, false),
            r(
                "belt_damping_ratio",
                self.belt_damping_ratio,
                0.0,
                10.0,
                false,
            ),
            r("slack_lower", self.slack_lower, 0.0, 0.5, false),
            r("slack_upper", self.slack_upper, 0.0, 0.5, false),
            r("cg_height", self.cg_height, 0.0, 5.0, false),
            r("gravity", self.gravity, 0.0, 100.0, false),
            r("internal_step", self.internal_step, 1e-9, 1e-2, false),
        ];
        for range in &ranges {
            range.check()?;
        }
        Ok(())
    }
}
