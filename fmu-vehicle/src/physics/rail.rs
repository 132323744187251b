//! Front-end rails: multi-stage piecewise-linear force-deflection curve (paper eq 8) with a
//! plastic unloading rule.

use serde::{Deserialize, Serialize};

/// Largest number of stages a rail curve may have (FMI 2 has no arrays, so every stage is a
/// separate scalar parameter; six is the project limit).
pub const MAX_STAGES: usize = 6;

/// Loading curve of one rail (paper eq 8): stage `j` has slope `stiffness[j]` and ends at the
/// deflection `stage_end[j]`; the last stage is open-ended. The force is continuous across the
/// stage ends (each stage starts at the force the previous one ended with), which is exactly the
/// offset term `F_ij` of eqs (8b)-(8e).
///
/// As FMU parameters (nested in the vehicle's, with the prefix `upper_rail_` or `lower_rail_`)
/// the curve is `<prefix>stages`, `<prefix>stiffness_1..6` and `<prefix>stage_end_1..5`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(parameter)]
pub struct RailCurve {
    /// Number of stages in use; stiffness entries and stage ends beyond it are ignored
    #[fmi(min = 1, max = 6)]
    pub stages: usize,
    /// Slope of stage {i}, eq (8); stage 1 > 0 (unused beyond the number of stages)
    #[fmi(unit = "N/m", min = 0.0, max = 1e9)]
    pub stiffness: [f64; MAX_STAGES],
    /// Deflection where stage {i} ends and the next starts, eq (8); strictly increasing (unused
    /// beyond the number of stages - 1)
    #[fmi(unit = "m", min = 0.0, max = 10.0)]
    pub stage_end: [f64; MAX_STAGES - 1],
}

impl RailCurve {
    /// Upper rail of the project defaults: 84 kN at 40 mm, 95 kN at 0.35 m, 125 kN at 0.60 m.
    pub fn default_upper() -> Self {
        RailCurve {
            stages: 4,
            stiffness: [2.1e6, 0.0355e6, 0.12e6, 0.9e6, 0.0, 0.0],
            stage_end: [0.04, 0.35, 0.60, 0.0, 0.0],
        }
    }

    /// Lower rail of the project defaults: 136 kN at 40 mm, 155 kN at 0.35 m, 205 kN at 0.60 m.
    pub fn default_lower() -> Self {
        RailCurve {
            stages: 4,
            stiffness: [3.4e6, 0.0613e6, 0.20e6, 1.5e6, 0.0, 0.0],
            stage_end: [0.04, 0.35, 0.60, 0.0, 0.0],
        }
    }

    /// A single-stage (linear) curve.
    pub fn linear(stiffness: f64) -> Self {
        RailCurve {
            stages: 1,
            stiffness: [stiffness, 0.0, 0.0, 0.0, 0.0, 0.0],
            stage_end: [0.0; MAX_STAGES - 1],
        }
    }

    /// Calls `f(start, end, slope)` for each stage in order; the last stage has `end = +inf`.
    fn for_each_stage(&self, mut f: impl FnMut(f64, f64, f64) -> bool) {
        let mut start = 0.0;
        for j in 0..self.stages {
            let end = if j + 1 < self.stages {
                self.stage_end[j]
            } else {
                f64::INFINITY
            };
            if !f(start, end, self.stiffness[j]) {
                return;
            }
            start = end;
        }
    }

    /// Loading-curve force at deflection `d`, N (zero for `d <= 0`).
    pub fn force(&self, d: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        let mut force = 0.0;
        self.for_each_stage(|start, end, k| {
            if d <= end {
                force += k * (d - start);
                false
            } else {
                force += k * (end - start);
                true
            }
        });
        force
    }

    /// Area under the loading curve from 0 to `d`, J (zero for `d <= 0`).
    pub fn energy(&self, d: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        let mut force = 0.0;
        let mut energy = 0.0;
        self.for_each_stage(|start, end, k| {
            let top = d.min(end);
            let span = top - start;
            energy += force * span + 0.5 * k * span * span;
            force += k * span;
            d > end
        });
        energy
    }

    /// Checks stage count, slopes and stage ends; `name` is the parameter prefix for messages.
    pub fn validate(&self, name: &str) -> Result<(), String> {
        if !(1..=MAX_STAGES).contains(&self.stages) {
            return Err(format!(
                "`{name}_stages` = {} is out of range; allowed: 1..={MAX_STAGES}",
                self.stages
            ));
        }
        for j in 0..self.stages {
            let k = self.stiffness[j];
            let ok = if j == 0 { k > 0.0 } else { k >= 0.0 };
            if !(ok && k.is_finite()) {
                let range = if j == 0 { "> 0" } else { ">= 0" };
                return Err(format!(
                    "`{name}_stiffness_{}` = {k} is out of range; allowed: {range} N/m, finite",
                    j + 1
                ));
            }
        }
        let mut prev = 0.0;
        for j in 0..self.stages - 1 {
            let e = self.stage_end[j];
            if !(e > prev && e.is_finite()) {
                return Err(format!(
                    "`{name}_stage_end_{}` = {e} is out of range; allowed: finite and > {prev} m \
                     (stage ends must be positive and strictly increasing)",
                    j + 1
                ));
            }
            prev = e;
        }
        Ok(())
    }
}

/// History of one rail: the largest deflection reached and whether the rail has been spent
/// (deactivated after unloading through the restitution band).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RailState {
    /// Largest deflection reached so far, m (0 before contact).
    pub max_deflection: f64,
    /// True once the rail has unloaded through its whole restitution band; it then carries no
    /// force for the rest of the run.
    pub deactivated: bool,
}

impl RailState {
    /// Force on the unloading/reloading line at deflection `d` (`d <= max_deflection`).
    fn line_force(&self, curve: &RailCurve, restitution: f64, d: f64) -> f64 {
        let dm = self.max_deflection;
        curve.force(dm) * (d - (dm - restitution)) / restitution
    }

    /// Updates the history with the current deflection `d` and returns the rail force, N
    /// (positive = pushes the car back).
    ///
    /// - `d >= max_deflection`: on the loading curve, the maximum moves along.
    /// - `max_deflection - restitution < d < max_deflection`: on the straight line from
    ///   `F(max_deflection)` down to zero at `max_deflection - restitution` (unloading and
    ///   reloading share this line).
    /// - `d <= max_deflection - restitution` after contact: the rail is spent, for good.
    ///
    /// A rail only pushes (`d > 0`).
    pub fn update(&mut self, curve: &RailCurve, restitution: f64, d: f64) -> f64 {
        if self.deactivated {
            return 0.0;
        }
        if d >= self.max_deflection {
            if d <= 0.0 {
                return 0.0;
            }
            self.max_deflection = d;
            return curve.force(d);
        }
        if self.max_deflection > 0.0 && d <= self.max_deflection - restitution {
            self.deactivated = true;
            return 0.0;
        }
        if d <= 0.0 {
            return 0.0;
        }
        self.line_force(curve, restitution, d)
    }

    /// Energy taken from the car by this rail so far (work done on it), J, for the current
    /// deflection `d`: the area under the loading curve up to the maximum deflection minus the
    /// part given back along the unloading line. A function of the state only, so the energy
    /// balance checks the rail forces and the moment arms against it.
    pub fn absorbed_energy(&self, curve: &RailCurve, restitution: f64, d: f64) -> f64 {
        let dm = self.max_deflection;
        if dm <= 0.0 {
            return 0.0;
        }
        let bottom = (dm - restitution).max(0.0);
        let low = if self.deactivated {
            bottom
        } else {
            d.min(dm).max(bottom)
        };
        // Integral of the unloading line from `low` to `dm`.
        let fm = curve.force(dm);
        let s0 = low - (dm - restitution);
        let returned = fm / (2.0 * restitution) * (restitution * restitution - s0 * s0);
        curve.energy(dm) - returned
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_curves_hit_the_stated_forces() {
        // Forces stated in the project defaults, to 0.5 kN (they are quoted rounded).
        let u = RailCurve::default_upper();
        let l = RailCurve::default_lower();
        for (curve, want) in [(u, [84e3, 95e3, 125e3]), (l, [136e3, 155e3, 205e3])] {
            for (d, f) in [0.04, 0.35, 0.60].iter().zip(want) {
                assert!(
                    (curve.force(*d) - f).abs() < 500.0,
                    "{d}: {}",
                    curve.force(*d)
                );
            }
        }
    }

    #[test]
    fn force_is_continuous_and_energy_is_its_integral() {
        let c = RailCurve::default_lower();
        for &e in &[0.04, 0.35, 0.60] {
            let jump = c.force(e + 1e-12) - c.force(e - 1e-12);
            assert!(jump.abs() < 1e-3, "jump {jump} at {e}");
        }
        // Trapezoid quadrature with 1e5 panels, error ~ k h^2 / 12 per kink: far below 0.1 J.
        let n = 100_000;
        let d_end = 0.8;
        let hq = d_end / n as f64;
        let mut quad = 0.0;
        for i in 0..n {
            let a = i as f64 * hq;
            quad += 0.5 * (c.force(a) + c.force(a + hq)) * hq;
        }
        assert!(
            (quad - c.energy(d_end)).abs() < 0.1,
            "{quad} {}",
            c.energy(d_end)
        );
    }

    #[test]
    fn unloading_reloading_and_deactivation() {
        let c = RailCurve::default_upper();
        let r = 0.01;
        let mut s = RailState::default();
        assert_eq!(s.update(&c, r, -0.2), 0.0);
        assert!(!s.deactivated);
        let f_top = s.update(&c, r, 0.2);
        assert_eq!(f_top, c.force(0.2));
        // Half-way down the restitution band: half the force.
        let f_half = s.update(&c, r, 0.195);
        assert!((f_half - 0.5 * f_top).abs() < 1e-6 * f_top);
        // Back up the same line, then on along the curve.
        assert!((s.update(&c, r, 0.199) - 0.9 * f_top).abs() < 1e-6 * f_top);
        assert_eq!(s.update(&c, r, 0.21), c.force(0.21));
        // Through the band: spent, and stays spent even when pushed again.
        assert_eq!(s.update(&c, r, 0.199), 0.0);
        assert!(s.deactivated);
        assert_eq!(s.update(&c, r, 0.5), 0.0);
        // Absorbed energy: loading area minus the returned triangle.
        let e = s.absorbed_energy(&c, r, 0.5);
        let want = c.energy(0.21) - 0.5 * c.force(0.21) * r;
        assert!((e - want).abs() < 1e-9 * want);
    }

    #[test]
    fn validation_messages_name_the_field() {
        let mut c = RailCurve::default_upper();
        c.stage_end[1] = 0.03;
        let e = c.validate("upper_rail").unwrap_err();
        assert!(
            e.contains("upper_rail_stage_end_2") && e.contains("0.03"),
            "{e}"
        );
        c = RailCurve::default_upper();
        c.stages = 7;
        assert!(c.validate("upper_rail").unwrap_err().contains("1..=6"));
    }
}
