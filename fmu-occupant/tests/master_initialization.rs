//! The occupant's answer does not depend on how a master initializes it: through the FMI layer
//! (`fmi2cs::Instance`, as a master calls it), a master that gives every input 0 until the
//! first step (FMPy's `simulate_ssp`) gets the peaks of a master that propagates the vehicle's
//! outputs before `fmi2ExitInitializationMode`, at communication step 1e-4 s with held inputs,
//! and both are within 1 % of `crashsim`'s way (propagation, input derivatives, 1e-3 s). The
//! vehicle motion is a synthetic crash in closed form: braking from 16.1 m/s (1.5 s, like the
//! study's cases, or none, like its validation run), then a half-sine pulse with pitch and
//! heave.

use fmi2cs::{Instance, Model, VarType};
use occupant::physics::{Occupant, OccupantParams, VehicleMotion};
use occupant::OccupantFmu;

/// Braking before the crash, m/s².
const BRAKE: f64 = 0.55;
/// Initial speed, m/s; crash pulse length, s; speed after the pulse (rebound), m/s.
const V0: f64 = 16.1;
const PULSE: f64 = 0.08;
const REBOUND: f64 = -1.0;
/// Pitch and heave during the crash: raised-cosine bumps of this length, s, and amplitude.
const NOD: f64 = 0.2;
const PITCH: f64 = 0.1;
const HEAVE: f64 = 0.02;
/// Length of the run after the impact, s.
const AFTER: f64 = 0.3;

/// A crash after `precrash` seconds of braking.
#[derive(Clone, Copy, Debug)]
struct Crash {
    precrash: f64,
}

/// Raised-cosine bump `amp (1 - cos(2π s / len)) / 2` on `[0, len]` and its two derivatives.
fn bump(amp: f64, len: f64, s: f64) -> (f64, f64, f64) {
    if !(0.0..=len).contains(&s) {
        return (0.0, 0.0, 0.0);
    }
    let w = std::f64::consts::TAU / len;
    let (sn, cs) = (w * s).sin_cos();
    (
        0.5 * amp * (1.0 - cs),
        0.5 * amp * w * sn,
        0.5 * amp * w * w * cs,
    )
}

impl Crash {
    fn stop(&self) -> f64 {
        self.precrash + AFTER
    }

    /// The vehicle motion at `t`, every derivative consistent.
    fn at(&self, t: f64) -> VehicleMotion {
        motion(self.precrash, t)
    }
}

fn motion(precrash: f64, t: f64) -> VehicleMotion {
    let v1 = V0 - BRAKE * precrash;
    let x1 = V0 * precrash - 0.5 * BRAKE * precrash * precrash;
    // half-sine deceleration of peak `amp` from v1 to REBOUND over PULSE
    let amp = (v1 - REBOUND) * std::f64::consts::PI / (2.0 * PULSE);
    let w = std::f64::consts::PI / PULSE;
    let s = t - precrash;
    let (x, v, a) = if s < 0.0 {
        (V0 * t - 0.5 * BRAKE * t * t, V0 - BRAKE * t, -BRAKE)
    } else if s <= PULSE {
        (
            x1 + v1 * s - amp / w * (s - (w * s).sin() / w),
            v1 - amp / w * (1.0 - (w * s).cos()),
            -amp * (w * s).sin(),
        )
    } else {
        let x_end = x1 + v1 * PULSE - amp / w * PULSE;
        (x_end + REBOUND * (s - PULSE), REBOUND, 0.0)
    };
    let (theta, theta_dot, theta_ddot) = bump(PITCH, NOD, s);
    let (z, z_dot, z_ddot) = bump(-HEAVE, NOD, s);
    VehicleMotion {
        x,
        v,
        z,
        z_dot,
        z_ddot,
        theta,
        theta_dot,
        theta_ddot,
        a,
    }
}

fn vr(name: &str) -> u32 {
    fmi2cs::declare::value_reference(OccupantFmu::variables(), name).expect(name)
}

/// The occupant's inputs, in the order of [`values`].
const INPUTS: [&str; 9] = [
    "x",
    "v",
    "z",
    "z_dot",
    "z_ddot",
    "theta",
    "theta_dot",
    "theta_ddot",
    "a",
];

/// How a master feeds the occupant.
#[derive(Clone, Copy, Debug)]
struct Master {
    /// The vehicle's outputs reach the inputs before `fmi2ExitInitializationMode`.
    propagates: bool,
    /// `fmi2SetRealInputDerivatives` with the chord `(y(t + h) - y(t)) / h` (crashsim).
    derivatives: bool,
    /// Communication step, s.
    step: f64,
}

/// Every output's largest magnitude over the communication points from the first step on,
/// by name.
fn run(crash: Crash, master: Master) -> Vec<(&'static str, f64)> {
    let mut inst: Instance<OccupantFmu> =
        Instance::new("occupant", None, std::ptr::null_mut(), false);
    let vrs: Vec<u32> = INPUTS.iter().map(|n| vr(n)).collect();
    inst.setup_experiment(None, 0.0, Some(crash.stop()))
        .unwrap();
    inst.enter_initialization_mode().unwrap();
    if master.propagates {
        inst.set(
            "fmi2SetReal",
            VarType::Real,
            &vrs,
            &crash.at(0.0).input_values(),
        )
        .unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let outputs: Vec<&'static str> = OccupantFmu::variables()
        .iter()
        .filter(|v| v.causality == fmi2cs::Causality::Output)
        .map(|v| v.name)
        .collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|n| vr(n)).collect();
    let mut peaks = vec![0.0f64; outputs.len()];
    let h = master.step;
    let n = (crash.stop() / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let now = crash.at(t).input_values();
        inst.set("fmi2SetReal", VarType::Real, &vrs, &now).unwrap();
        if master.derivatives {
            let next = crash.at(t + h).input_values();
            let chord: Vec<f64> = now.iter().zip(&next).map(|(a, b)| (b - a) / h).collect();
            inst.set_input_derivatives(&vrs, &[1; 9], &chord).unwrap();
        }
        inst.do_step(t, h).unwrap();
        inst.get("fmi2GetReal", VarType::Real, &out_vrs, |i, y| {
            peaks[i] = peaks[i].max(y.abs())
        })
        .unwrap();
    }
    outputs.into_iter().zip(peaks).collect()
}

#[test]
fn inputs_zero_until_the_first_step_give_the_peaks_of_a_propagating_master() {
    for crash in [Crash { precrash: 1.5 }, Crash { precrash: 0.0 }] {
        let ssp = run(
            crash,
            Master {
                propagates: false,
                derivatives: false,
                step: 1e-4,
            },
        );
        let propagating = run(
            crash,
            Master {
                propagates: true,
                derivatives: false,
                step: 1e-4,
            },
        );
        let crashsim = run(
            crash,
            Master {
                propagates: true,
                derivatives: true,
                step: 1e-3,
            },
        );
        // The state does not read the inputs at initialization: the same peaks, bit for bit.
        assert_eq!(ssp, propagating, "{crash:?}");
        // Every output's peak (the study's among them) within 1 % of crashsim's way.
        for ((name, y), (_, r)) in ssp.iter().zip(&crashsim) {
            let rel = (y - r).abs() / r.abs();
            eprintln!(
                "{crash:?} {name:24} inputs 0 at init, 1e-4 s held {y:12.6}, crashsim's way \
                 {r:12.6}: {:+.4} %",
                100.0 * (y - r) / r
            );
            assert!(rel < 0.01, "{crash:?} {name}: {y} vs {r} ({rel:e})");
        }
    }
}

#[test]
fn an_occupant_started_at_rest_while_the_car_moves_fails_the_check() {
    // What the occupant stated in absolute coordinates did under such a master: it took its
    // speed from `v` = 0 at initialization, i.e. started 16.1 m/s slower than the car. In a
    // run that starts at the impact (the study's validation run) its peaks miss by far more
    // than the 1 % allowed above.
    let h = 1e-4;
    let crash = Crash { precrash: 0.0 };
    let p = OccupantParams::default();
    let run = |mut occ: Occupant| {
        let mut peak = [0.0f64; 3];
        for k in 0..(crash.stop() / h).round() as usize {
            occ.advance(&crash.at(k as f64 * h), &VehicleMotion::default(), h)
                .unwrap();
            let o = occ.outputs();
            peak[0] = peak[0].max(o.lower_body_displacement.abs());
            peak[1] = peak[1].max(o.theta2.abs());
            peak[2] = peak[2].max(o.head_displacement.abs());
        }
        peak
    };
    let start = crash.at(0.0);
    let right = run(Occupant::new(p.clone(), &start).unwrap());
    let at_rest = run(Occupant::with_state(p, &start, [0.0; 3], [-start.v, 0.0, 0.0]).unwrap());
    for (r, w) in right.iter().zip(&at_rest) {
        eprintln!("started at rest {w:.4} vs {r:.4}");
        assert!((w - r).abs() / r > 0.1, "{w} vs {r}");
    }
}
