//! The vehicle dynamics controller as plain Rust: an ABS slip relay per axle and the active
//! suspension laws of the five study cases. No FMI here.

use serde::{Deserialize, Serialize};

/// The study cases (Table 1 of the paper).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Case {
    /// 1: free rolling, no control.
    FreeRolling,
    /// 2: ABS only.
    Abs,
    /// 3: ABS and active suspension lifting both axles.
    AbsActiveSuspension,
    /// 4: ABS and anti-pitch (front up, rear down in proportion to the pitch angle).
    AbsAntiPitch,
    /// 5: ABS and under-pitch (front up, rear down: the car meets the barrier nose-up).
    AbsUnderPitch,
}

impl Case {
    /// The case from its number 1-5.
    pub fn from_number(n: i32) -> Result<Case, String> {
        Ok(match n {
            1 => Case::FreeRolling,
            2 => Case::Abs,
            3 => Case::AbsActiveSuspension,
            4 => Case::AbsAntiPitch,
            5 => Case::AbsUnderPitch,
            _ => return Err(format!("case = {n} is outside its allowed range [1, 5]")),
        })
    }

    /// Whether the ABS brakes in this case.
    pub fn brakes(self) -> bool {
        self != Case::FreeRolling
    }
}

/// Controller parameters (SI).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub case: Case,
    /// The relay releases the brake when the slip reaches this value (paper: 0.30).
    pub slip_release: f64,
    /// The relay re-applies the brake when the slip falls to this value (paper: 0.18).
    pub slip_apply: f64,
    /// Brake torque when applied, front axle (N m).
    pub brake_torque_max_front: f64,
    /// Brake torque when applied, rear axle (N m).
    pub brake_torque_max_rear: f64,
    /// Rolling radius used to compute the slip (m).
    pub wheel_radius: f64,
    /// Speed below which the slip's denominator is held at this value (m/s).
    pub slip_velocity_floor: f64,
    /// Active suspension force per axle (N).
    pub suspension_force: f64,
    /// Pitch angle at which the anti-pitch force saturates (rad).
    pub anti_pitch_band: f64,
}

/// Tyre slip from vehicle speed and wheel spin, regularised at low speed:
/// λ = (v - ω r) / max(|v|, v_floor).
pub fn slip(v: f64, omega: f64, wheel_radius: f64, v_floor: f64) -> f64 {
    (v - omega * wheel_radius) / v.abs().max(v_floor)
}

/// The ABS on/off relay with hysteresis: applied until the slip reaches `release`, then released
/// until the slip falls to `apply`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Relay {
    pub applied: bool,
}

impl Relay {
    /// The brake starts applied (the ABS turns on at the start of braking).
    pub fn new() -> Self {
        Relay { applied: true }
    }

    /// Updates the relay with a new slip sample; returns whether the brake is applied.
    pub fn update(&mut self, slip: f64, release: f64, apply: f64) -> bool {
        if self.applied && slip >= release {
            self.applied = false;
        } else if !self.applied && slip <= apply {
            self.applied = true;
        }
        self.applied
    }
}

impl Default for Relay {
    fn default() -> Self {
        Self::new()
    }
}

/// What the controller measures at a sample instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurements {
    pub v: f64,
    pub omega_front: f64,
    pub omega_rear: f64,
    pub theta: f64,
    pub theta_dot: f64,
}

/// What the controller commands until the next sample instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Commands {
    pub brake_torque_front: f64,
    pub brake_torque_rear: f64,
    pub suspension_force_front: f64,
    pub suspension_force_rear: f64,
    pub brake_applied_front: bool,
    pub brake_applied_rear: bool,
    pub slip_front: f64,
    pub slip_rear: f64,
}

/// Active-suspension forces (front, rear), N, positive up on the body.
pub fn suspension_forces(p: &Params, theta: f64) -> (f64, f64) {
    let f = p.suspension_force;
    match p.case {
        Case::FreeRolling | Case::Abs => (0.0, 0.0),
        Case::AbsActiveSuspension => (f, f),
        Case::AbsAntiPitch => {
            let u = f * (theta / p.anti_pitch_band).clamp(-1.0, 1.0);
            (u, -u)
        }
        Case::AbsUnderPitch => (f, -f),
    }
}

/// The controller: two relays and the latest commands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    pub params: Params,
    pub front: Relay,
    pub rear: Relay,
    pub commands: Commands,
}

impl Controller {
    pub fn new(params: Params) -> Result<Self, String> {
        if params.slip_apply >= params.slip_release {
            return Err(format!(
                "slip_apply = {} must be below slip_release = {} (the relay needs hysteresis)",
                params.slip_apply, params.slip_release
            ));
        }
        Ok(Controller {
            params,
            front: Relay::new(),
            rear: Relay::new(),
            commands: Commands::default(),
        })
    }

    /// One sample: reads the measurements, updates the relays, sets the commands.
    pub fn sample(&mut self, m: &Measurements) {
        let p = &self.params;
        let sf = slip(m.v, m.omega_front, p.wheel_radius, p.slip_velocity_floor);
        let sr = slip(m.v, m.omega_rear, p.wheel_radius, p.slip_velocity_floor);
        let (on_f, on_r) = if p.case.brakes() {
            (
                self.front.update(sf, p.slip_release, p.slip_apply),
                self.rear.update(sr, p.slip_release, p.slip_apply),
            )
        } else {
            (false, false)
        };
        let (uf, ur) = suspension_forces(p, m.theta);
        self.commands = Commands {
            brake_torque_front: if on_f { p.brake_torque_max_front } else { 0.0 },
            brake_torque_rear: if on_r { p.brake_torque_max_rear } else { 0.0 },
            suspension_force_front: uf,
            suspension_force_rear: ur,
            brake_applied_front: on_f,
            brake_applied_rear: on_r,
            slip_front: sf,
            slip_rear: sr,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn params(case: Case) -> Params {
        Params {
            case,
            slip_release: 0.30,
            slip_apply: 0.18,
            brake_torque_max_front: 3000.0,
            brake_torque_max_rear: 1500.0,
            wheel_radius: 0.3,
            slip_velocity_floor: 0.5,
            suspension_force: 2000.0,
            anti_pitch_band: 0.25f64.to_radians(),
        }
    }

    #[test]
    fn relay_hysteresis() {
        let mut r = Relay::new();
        // Applied from the start; stays applied below the release threshold.
        for s in [0.0, 0.1, 0.2, 0.29999] {
            assert!(r.update(s, 0.3, 0.18), "slip {s}");
        }
        assert!(!r.update(0.30, 0.3, 0.18), "releases at exactly 0.30");
        // Stays released inside the band, in both directions.
        for s in [0.35, 0.25, 0.19, 0.1800001, 0.29] {
            assert!(!r.update(s, 0.3, 0.18), "slip {s}");
        }
        assert!(r.update(0.18, 0.3, 0.18), "re-applies at exactly 0.18");
        for s in [0.2, 0.25, 0.2999] {
            assert!(r.update(s, 0.3, 0.18), "slip {s}");
        }
    }

    #[test]
    fn slip_definition_and_regularisation() {
        assert_eq!(slip(20.0, 20.0 / 0.3, 0.3, 0.5), 0.0);
        assert!(
            (slip(20.0, 0.0, 0.3, 0.5) - 1.0).abs() < 1e-15,
            "locked wheel: slip 1"
        );
        // Below the floor the denominator is held at 0.5 m/s.
        assert!((slip(0.1, 0.0, 0.3, 0.5) - 0.2).abs() < 1e-15);
        assert!((slip(-0.1, 0.0, 0.3, 0.5) + 0.2).abs() < 1e-15);
    }

    #[test]
    fn active_suspension_laws() {
        let band = 0.25f64.to_radians();
        assert_eq!(
            suspension_forces(&params(Case::FreeRolling), 0.01),
            (0.0, 0.0)
        );
        assert_eq!(suspension_forces(&params(Case::Abs), 0.01), (0.0, 0.0));
        assert_eq!(
            suspension_forces(&params(Case::AbsActiveSuspension), 0.01),
            (2000.0, 2000.0)
        );
        assert_eq!(
            suspension_forces(&params(Case::AbsUnderPitch), -0.01),
            (2000.0, -2000.0)
        );
        let ap = params(Case::AbsAntiPitch);
        // Proportional inside the band, odd in theta, saturated outside.
        let (f, r) = suspension_forces(&ap, 0.5 * band);
        assert!((f - 1000.0).abs() < 1e-9 && (r + 1000.0).abs() < 1e-9);
        let (f, r) = suspension_forces(&ap, -0.25 * band);
        assert!((f + 500.0).abs() < 1e-9 && (r - 500.0).abs() < 1e-9);
        assert_eq!(suspension_forces(&ap, 3.0 * band), (2000.0, -2000.0));
        assert_eq!(suspension_forces(&ap, -3.0 * band), (-2000.0, 2000.0));
        assert_eq!(suspension_forces(&ap, 0.0), (0.0, -0.0));
    }

    #[test]
    fn free_rolling_never_brakes() {
        let mut c = Controller::new(params(Case::FreeRolling)).unwrap();
        c.sample(&Measurements {
            v: 15.0,
            omega_front: 0.0,
            omega_rear: 50.0,
            theta: 0.0,
            theta_dot: 0.0,
        });
        assert_eq!(c.commands.brake_torque_front, 0.0);
        assert!(!c.commands.brake_applied_front && !c.commands.brake_applied_rear);
    }

    #[test]
    fn axles_switch_independently() {
        let mut c = Controller::new(params(Case::Abs)).unwrap();
        let v = 15.0;
        let w = |s: f64| v * (1.0 - s) / 0.3;
        c.sample(&Measurements {
            v,
            omega_front: w(0.31),
            omega_rear: w(0.1),
            ..Default::default()
        });
        assert!(!c.commands.brake_applied_front && c.commands.brake_applied_rear);
        assert_eq!(c.commands.brake_torque_front, 0.0);
        assert_eq!(c.commands.brake_torque_rear, 1500.0);
        c.sample(&Measurements {
            v,
            omega_front: w(0.17),
            omega_rear: w(0.31),
            ..Default::default()
        });
        assert!(c.commands.brake_applied_front && !c.commands.brake_applied_rear);
        assert_eq!(c.commands.brake_torque_front, 3000.0);
    }

    #[test]
    fn relay_without_hysteresis_is_refused() {
        let mut p = params(Case::Abs);
        p.slip_apply = 0.3;
        let e = Controller::new(p).unwrap_err();
        assert!(
            e.contains("slip_apply") && e.contains("slip_release"),
            "{e}"
        );
    }
}
