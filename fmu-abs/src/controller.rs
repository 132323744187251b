//! The vehicle dynamics controller as plain Rust: an ABS slip relay per axle and the active
//! suspension laws of the five study cases. The only FMI here is the declaration of the
//! parameter, measurement and command structs as the FMU's variables
//! (`#[derive(fmi2cs::Variables)]`: each variable is declared once, on its field).

use serde::{Deserialize, Serialize};

/// The study cases (Table 1 of the paper); the discriminant is the case number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum Case {
    /// 1: free rolling, no control.
    FreeRolling = 1,
    /// 2: ABS only.
    Abs = 2,
    /// 3: ABS and active suspension lifting both axles.
    AbsActiveSuspension = 3,
    /// 4: ABS and anti-pitch (front up, rear down in proportion to the pitch angle).
    AbsAntiPitch = 4,
    /// 5: ABS and under-pitch (front up, rear down: the car meets the barrier nose-up).
    AbsUnderPitch = 5,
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

/// Controller parameters (SI): the FMU's parameters, in value-reference order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(parameter, default)]
pub struct Params {
    /// Study case of Table 1: 1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch, 5 ABS +
    /// under-pitch (paper, Table 1)
    #[fmi(start = 2, min = 1, max = 5)]
    pub case: i32,
    /// Slip at which the ABS releases the brake (paper text: 0.3)
    #[fmi(start = 0.30, min = 0.0, max = 1.0)]
    pub slip_release: f64,
    /// Slip at which the ABS re-applies the brake (paper text: 0.18); must be below
    /// slip_release
    #[fmi(start = 0.18, min = 0.0, max = 1.0)]
    pub slip_apply: f64,
    /// Front axle brake torque when applied (project default: enough to lock the wheels, so
    /// the ABS cycles)
    #[fmi(start = 3000.0, unit = "N.m", min = 0.0, max = 1e5)]
    pub brake_torque_max_front: f64,
    /// Rear axle brake torque when applied (project default: enough to lock the wheels)
    #[fmi(start = 1500.0, unit = "N.m", min = 0.0, max = 1e5)]
    pub brake_torque_max_rear: f64,
    /// Wheel rolling radius used for the slip (project default; must match the vehicle)
    #[fmi(start = 0.30, unit = "m", min = 0.05, max = 2.0)]
    pub wheel_radius: f64,
    /// Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default, keeps
    /// the slip finite at standstill)
    #[fmi(start = 0.5, unit = "m/s", min = 1e-3, max = 10.0)]
    pub slip_velocity_floor: f64,
    /// Active suspension force per axle (paper text: 2000 N per wheel)
    #[fmi(start = 2000.0, unit = "N", min = 0.0, max = 1e5)]
    pub suspension_force: f64,
    /// Anti-pitch (case 4): u_front = -u_rear = suspension_force * clip(theta /
    /// anti_pitch_band, -1, 1) (project default 0.25 deg)
    #[fmi(start = 0.25f64 * std::f64::consts::PI / 180.0, unit = "rad", min = 1e-6, max = 1.0)]
    pub anti_pitch_band: f64,
    /// Controller sample period; outputs change only at sample instants (project default: the
    /// default communication step)
    #[fmi(start = 1e-3, unit = "s", min = 1e-7, max = 10.0)]
    pub sample_period: f64,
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

/// What the controller measures at a sample instant: the FMU's inputs (the contract: these
/// names are what a third-party controller must offer).
#[derive(Clone, Copy, Debug, PartialEq, fmi2cs::Variables)]
#[fmi(input, default)]
pub struct Measurements {
    /// Vehicle speed (forward positive)
    #[fmi(start = 0.0, unit = "m/s")]
    pub v: f64,
    /// Front axle spin rate
    #[fmi(start = 0.0, unit = "rad/s")]
    pub omega_front: f64,
    /// Rear axle spin rate
    #[fmi(start = 0.0, unit = "rad/s")]
    pub omega_rear: f64,
    /// Body pitch angle, nose-down positive
    #[fmi(start = 0.0, unit = "rad")]
    pub theta: f64,
    /// Body pitch rate, nose-down positive
    #[fmi(start = 0.0, unit = "rad/s")]
    pub theta_dot: f64,
}

/// What the controller commands until the next sample instant: the FMU's outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, fmi2cs::Variables)]
#[fmi(output)]
pub struct Commands {
    /// Brake torque demanded at the front axle (>= 0)
    #[fmi(unit = "N.m", variability = "discrete")]
    pub brake_torque_front: f64,
    /// Brake torque demanded at the rear axle (>= 0)
    #[fmi(unit = "N.m", variability = "discrete")]
    pub brake_torque_rear: f64,
    /// Active suspension force demanded at the front axle, positive up on the body
    #[fmi(unit = "N", variability = "discrete")]
    pub suspension_force_front: f64,
    /// Active suspension force demanded at the rear axle, positive up on the body
    #[fmi(unit = "N", variability = "discrete")]
    pub suspension_force_rear: f64,
    /// ABS relay state of the front axle (true = brake applied)
    pub brake_applied_front: bool,
    /// ABS relay state of the rear axle (true = brake applied)
    pub brake_applied_rear: bool,
    /// Front slip the controller computed at the latest sample
    #[fmi(name = "slip_estimate_front", variability = "discrete")]
    pub slip_front: f64,
    /// Rear slip the controller computed at the latest sample
    #[fmi(name = "slip_estimate_rear", variability = "discrete")]
    pub slip_rear: f64,
}

/// Active-suspension forces (front, rear), N, positive up on the body.
pub fn suspension_forces(case: Case, p: &Params, theta: f64) -> (f64, f64) {
    let f = p.suspension_force;
    match case {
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
    /// `params.case` as a [`Case`] (checked once, by [`Controller::new`]).
    pub case: Case,
    pub front: Relay,
    pub rear: Relay,
    pub commands: Commands,
}

impl Controller {
    /// The controller with both relays applied, after the checks between parameters (the FMI
    /// layer has checked each against its range; in-process callers get the same checks here).
    pub fn new(params: Params) -> Result<Self, String> {
        fmi2cs::Variables::check_ranges(&params)?;
        let case = Case::from_number(params.case)?;
        if params.slip_apply >= params.slip_release {
            return Err(format!(
                "slip_apply = {} must be below slip_release = {} (the relay needs hysteresis)",
                params.slip_apply, params.slip_release
            ));
        }
        Ok(Controller {
            params,
            case,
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
        let (on_f, on_r) = if self.case.brakes() {
            (
                self.front.update(sf, p.slip_release, p.slip_apply),
                self.rear.update(sr, p.slip_release, p.slip_apply),
            )
        } else {
            (false, false)
        };
        let (uf, ur) = suspension_forces(self.case, p, m.theta);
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
            case: case as i32,
            ..Params::default()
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
            suspension_forces(Case::FreeRolling, &params(Case::FreeRolling), 0.01),
            (0.0, 0.0)
        );
        assert_eq!(
            suspension_forces(Case::Abs, &params(Case::Abs), 0.01),
            (0.0, 0.0)
        );
        assert_eq!(
            suspension_forces(
                Case::AbsActiveSuspension,
                &params(Case::AbsActiveSuspension),
                0.01
            ),
            (2000.0, 2000.0)
        );
        assert_eq!(
            suspension_forces(Case::AbsUnderPitch, &params(Case::AbsUnderPitch), -0.01),
            (2000.0, -2000.0)
        );
        let ap = params(Case::AbsAntiPitch);
        // Proportional inside the band, odd in theta, saturated outside.
        let (f, r) = suspension_forces(Case::AbsAntiPitch, &ap, 0.5 * band);
        assert!((f - 1000.0).abs() < 1e-9 && (r + 1000.0).abs() < 1e-9);
        let (f, r) = suspension_forces(Case::AbsAntiPitch, &ap, -0.25 * band);
        assert!((f + 500.0).abs() < 1e-9 && (r - 500.0).abs() < 1e-9);
        assert_eq!(
            suspension_forces(Case::AbsAntiPitch, &ap, 3.0 * band),
            (2000.0, -2000.0)
        );
        assert_eq!(
            suspension_forces(Case::AbsAntiPitch, &ap, -3.0 * band),
            (-2000.0, 2000.0)
        );
        assert_eq!(suspension_forces(Case::AbsAntiPitch, &ap, 0.0), (0.0, -0.0));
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
