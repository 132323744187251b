//! Parameters of the occupant model ([`OccupantParams`]): values, defaults, derived belt
//! coefficients and the allowed range of each.

use serde::{Deserialize, Serialize};

#[cfg(doc)]
use super::Occupant;

/// Model parameters. Every field is an FMI parameter of the same name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(parameter, default)]
pub struct OccupantParams {
    /// Lower-body mass, legs and pelvis (paper, secondary impact data)
    ///
    /// Lower-body mass (legs and pelvis), kg. Source: paper, "Secondary impact" data (26.68 kg).
    #[fmi(start = 26.68, unit = "kg", min = 1e-3, max = 500.0)]
    pub m1: f64,
    /// Middle-body mass, abdomen, thorax, arms (paper)
    ///
    /// Middle-body mass (abdomen, thorax, arms), kg. Source: paper, "Secondary impact" data (46.06
    /// kg).
    #[fmi(start = 46.06, unit = "kg", min = 1e-3, max = 500.0)]
    pub m2: f64,
    /// Upper-body mass, neck and head (paper)
    ///
    /// Upper-body mass (neck and head), kg. Source: paper, "Secondary impact" data (5.52 kg).
    #[fmi(start = 5.52, unit = "kg", min = 1e-3, max = 100.0)]
    pub m3: f64,
    /// Rotational stiffness of pivot 1, acts on theta2 - theta (paper)
    ///
    /// Rotational stiffness of pivot 1 (lower/middle body, acts on θ2 - θ), N m/rad. Source: paper,
    /// "Secondary impact" data (280).
    #[fmi(start = 280.0, unit = "N.m/rad", min = 0.0, max = 1e6)]
    pub k_r12: f64,
    /// Rotational stiffness of pivot 2, acts on theta3 - theta2 (paper)
    ///
    /// Rotational stiffness of pivot 2 (middle/upper body, acts on θ3 - θ2), N m/rad. Source:
    /// paper, "Secondary impact" data (200).
    #[fmi(start = 200.0, unit = "N.m/rad", min = 0.0, max = 1e6)]
    pub k_r23: f64,
    /// Vehicle CG to lower-body CG (paper)
    ///
    /// Distance from the vehicle CG to the lower-body CG (pivot 1), m. Source: paper, "Secondary
    /// impact" data (0.30).
    #[fmi(start = 0.30, unit = "m", min = 0.0, max = 3.0)]
    pub l1: f64,
    /// Middle-body length, CG at mid-length (paper)
    ///
    /// Middle-body length (pivot 1 to pivot 2; its CG is at mid-length), m. Source: paper,
    /// "Secondary impact" data (0.427).
    #[fmi(start = 0.427, unit = "m", min = 1e-3, max = 2.0)]
    pub l2: f64,
    /// Upper-body length, CG at mid-length (paper)
    ///
    /// Upper-body length (its CG is at mid-length), m. Source: paper, "Secondary impact" data
    /// (0.24).
    #[fmi(start = 0.24, unit = "m", min = 1e-3, max = 2.0)]
    pub l3: f64,
    /// Lever arm of the upper belt on the middle body, eq 22b (paper)
    ///
    /// Lever arm of the upper belt on the middle body (the belt stretch grows by `l4 sin θ2`, eq
    /// 22b), m. Source: paper, "Secondary impact" data (0.30).
    #[fmi(start = 0.30, unit = "m", min = 0.0, max = 2.0)]
    pub l4: f64,
    /// Vehicle CG to the upper belt anchor (paper)
    ///
    /// Distance from the vehicle CG to the upper belt anchor, m. Source: paper, "Secondary impact"
    /// data (0.35).
    #[fmi(start = 0.35, unit = "m", min = 0.0, max = 3.0)]
    pub l5: f64,
    /// Angle from the vertical to the line vehicle CG - lower-body CG (project default 60 deg:
    /// lower body 0.26 m behind, 0.15 m above the CG)
    ///
    /// Angle from the vertical through the vehicle CG to the line CG - lower-body CG (rearwards),
    /// rad. Source: project default 60° (the paper gives no value; places the lower body 0.26 m
    /// behind and 0.15 m above the CG).
    #[fmi(start = std::f64::consts::PI / 3.0, unit = "rad", min = -std::f64::consts::PI, max = std::f64::consts::PI)]
    pub beta: f64,
    /// Angle from the vertical to the line vehicle CG - upper belt anchor (project default 30 deg:
    /// anchor 0.30 m above, 0.175 m behind the CG)
    ///
    /// Angle from the vertical through the vehicle CG to the line CG - upper belt anchor
    /// (rearwards), rad. Source: project default 30° (the paper gives no value; anchor 0.30 m above
    /// and 0.175 m behind the CG).
    #[fmi(start = std::f64::consts::PI / 6.0, unit = "rad", min = -std::f64::consts::PI, max = std::f64::consts::PI)]
    pub gamma: f64,
    /// Total seat-belt stiffness, lower + upper (paper: 98.1 kN/m)
    ///
    /// Total seat-belt stiffness (lower + upper spring), N/m. Source: paper, "Secondary impact"
    /// (98.1 kN/m).
    #[fmi(start = 98.1e3, unit = "N/m", min = 0.0, max = 1e8)]
    pub belt_stiffness_total: f64,
    /// Share of stiffness and damping in the upper belt (paper: upper:lower = 2:3)
    ///
    /// Fraction of the belt stiffness and damping carried by the upper belt, -. Source: paper,
    /// upper:lower = 2:3, i.e. 0.4.
    #[fmi(start = 0.4, min = 0.0, max = 1.0)]
    pub belt_upper_share: f64,
    /// Belt damping ratio: c_total = 2 ratio sqrt(k_total (m1+m2+m3)) (paper: 20 %, read as a
    /// damping ratio)
    ///
    /// Belt damping ratio ζ, -: the total damping coefficient is `2 ζ sqrt(k_total (m1 + m2 +
    /// m3))`, split like the stiffness. Source: paper "damping coefficient of 20 %", read as a
    /// damping ratio of 0.2 (project reading).
    #[fmi(start = 0.2, min = 0.0, max = 10.0)]
    pub belt_damping_ratio: f64,
    /// Lower belt slack (paper: zero)
    ///
    /// Slack (rest offset) of the lower belt spring δs1, m. Source: paper (zero).
    #[fmi(start = 0.0, unit = "m", min = 0.0, max = 0.5)]
    pub slack_lower: f64,
    /// Upper belt slack (paper: zero)
    ///
    /// Slack (rest offset) of the upper belt spring δs2, m. Source: paper (zero).
    #[fmi(start = 0.0, unit = "m", min = 0.0, max = 0.5)]
    pub slack_upper: f64,
    /// Vehicle CG height above the road; only the level of V (paper: 0.452 m)
    ///
    /// Height h of the vehicle CG above the road, m; sets the level of the gravitational potential
    /// energy (eq 21) only. Source: paper, vehicle data (0.452 m).
    #[fmi(start = 0.452, unit = "m", min = 0.0, max = 5.0)]
    pub cg_height: f64,
    /// Gravitational acceleration (project default)
    ///
    /// Gravitational acceleration, m/s². Source: project default 9.81.
    #[fmi(start = 9.81, unit = "m/s2", min = 0.0, max = 100.0)]
    pub gravity: f64,
    /// Internal central-difference step; must also satisfy internal_step * omega_max <= 1 (project
    /// default 1e-4 s: the study's peaks move by < 0.001 % from 1e-5 s)
    ///
    /// Internal integration step of the central-difference scheme, s. Source: project default 1e-4
    /// s, from a convergence study of the crash study (`crashsim study`, every peak of
    /// `summary.json`, six scenarios) against 1e-5 s, the default before: at 2e-5, 5e-5 and 1e-4 s
    /// the largest change of any peak is 0.00002 %, 0.00017 % and 0.00072 % (the criterion was
    /// 0.05 %; see the crate README). 1e-4 s divides the study's communication steps 1e-3 and
    /// 1e-4 s, so a step is a whole number of sub-steps; it is far below the explicit stability
    /// limit 2 / ω_max (ω_max ≈ 60 rad/s for the fastest linearised mode with the defaults) and
    /// short against the millisecond features of a crash pulse. It must also satisfy
    /// `internal_step · ω_max <= 1` (checked by [`Occupant::new`]).
    #[fmi(start = 1e-4, unit = "s", min = 1e-9, max = 1e-2)]
    pub internal_step: f64,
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

    /// Checks every parameter against its declared range (the message names the parameter,
    /// the value and the range). The step's stability limit, which depends on all of them, is
    /// checked by [`Occupant::new`].
    pub fn validate(&self) -> Result<(), String> {
        fmi2cs::Variables::check_ranges(self)
    }
}
