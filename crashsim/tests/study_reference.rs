//! The study's peaks against those of the study before the faster initial-speed search
//! (`tests/data/study-reference.json`, generated once from the `summary.json` of
//! `crashsim study` at commit f87a8a3, whose numbers are those of bf9c86b; see its `_about`).
//!
//! The search now stops within `study::SPEED_TOLERANCE` of the impact speed instead of
//! narrowing v0 to 1e-6 m/s, so in the ABS cases it resolves another initial speed of the same
//! band (the end speed of the pre-crash phase scatters by a few 1e-3 m/s across v0, where an
//! ABS switching instant moves by one sample). Within that band the peaks themselves scatter:
//! the file holds, per scenario and peak, their spread over the initial speeds 1e-4 m/s apart
//! within 4e-3 m/s of the old v0 that meet the barrier within the tolerance (`band_spread`, written by
//! the ignored test `write_band_spreads` below). Each peak must be within 0.1 % of the old
//! value or within that spread; in the scenarios without a search (validation, case 1) the
//! vehicle's peaks must be bit-identical. The occupant's peaks moved once more, by design: the
//! occupant is now driven by the vehicle's accelerations (fmu-occupant/README.md, "Why the
//! occupant is driven by accelerations": at most 0.03 %), so theirs are held to 0.1 % (or the
//! band spread) in every scenario. Uses the packaged `dist/crash.ssp` (run `./build.sh` first).

mod common;

use crashsim::engine::ssd::System;
use crashsim::engine::{self as cosim, Fmus, Plan, Refinement, Settings};
use crashsim::study::scenario;
use crashsim::study::{self, Resolved, Tracker, PEAKS};
use serde_json::Value;
use std::path::Path;

fn reference() -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/study-reference.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn plan() -> Plan {
    Plan::new(&System::read(&common::dist_ssp()).unwrap()).unwrap()
}

#[test]
fn every_peak_within_a_tenth_of_a_percent_or_the_band_spread_of_the_old_study() {
    let plan = plan();
    let refs = reference();
    let mut report = Vec::new();
    let mut bad = Vec::new();
    for sc in scenario::paper() {
        let r = &refs["scenarios"][&sc.id];
        let o = study::run(&plan, &sc, &mut Fmus, study::Record::Peaks).unwrap();
        let old_v0 = r["v0_m_s"].as_f64().unwrap();
        let searched = sc.precrash_time > 0.0 && sc.case != 1;
        if !searched {
            assert_eq!(o.resolved.v0, old_v0, "{}: v0", sc.id);
        }
        for (key, p) in &o.peaks {
            let old = r["peaks"][key].as_f64().unwrap();
            let dev = (p.value - old).abs();
            let of_vehicle = PEAKS
                .iter()
                .any(|q| q.key == *key && q.component == "vehicle");
            if !searched && of_vehicle {
                assert_eq!(p.value, old, "{}: {key} must be bit-identical", sc.id);
                continue;
            }
            let spread = if searched {
                r["band_spread"][key].as_f64().unwrap()
            } else {
                0.0
            };
            let allowed = (1e-3 * old.abs()).max(spread);
            report.push(format!(
                "{} {key}: {:+.3} % (band spread {:.3} %)",
                sc.id,
                100.0 * (p.value - old) / old,
                100.0 * spread / old.abs()
            ));
            if dev.is_nan() || dev > allowed {
                bad.push(format!(
                    "{} {key}: {} vs old {old} (allowed {allowed})",
                    sc.id, p.value
                ));
            }
        }
    }
    println!("{}", report.join("\n"));
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Prints the `band_spread` of each searched scenario (copy into the data file): the spread
/// of each peak over the initial speeds `old v0 + k·1e-4`, `k = -40..=40`, whose end speed is
/// within `SPEED_TOLERANCE` of the impact speed.
#[test]
#[ignore]
fn write_band_spreads() {
    let plan = plan();
    let refs = reference();
    let search = study::search_plan(&plan).unwrap();
    let mut out = serde_json::Map::new();
    for sc in scenario::paper() {
        if sc.precrash_time == 0.0 || sc.case == 1 {
            continue;
        }
        let old_v0 = refs["scenarios"][&sc.id]["v0_m_s"].as_f64().unwrap();
        let mut lo = vec![f64::INFINITY; PEAKS.len()];
        let mut hi = vec![f64::NEG_INFINITY; PEAKS.len()];
        let cv = search.column("vehicle", "v").unwrap();
        let cu = search.column("vehicle", "rail_tip_travel_upper").unwrap();
        let cl = search.column("vehicle", "rail_tip_travel_lower").unwrap();
        let mut n = 0;
        for k in -40..=40 {
            let v0 = old_v0 + k as f64 * 1e-4;
            let mut ov = study::overrides(&plan, &sc, v0, study::FAR_AWAY).unwrap();
            ov.retain(|o| search.names.contains(&o.component));
            let pre = Settings {
                start: 0.0,
                stop: sc.precrash_time,
                step: sc.communication_step,
                input_derivatives: true,
            };
            let mut end = (0.0, 0.0);
            cosim::run(
                &search,
                &ov,
                pre,
                Refinement::None,
                &mut Fmus,
                &mut |_, row| {
                    end = (row[cv], row[cu].max(row[cl]));
                    Ok(())
                },
            )
            .unwrap();
            if (end.0 - sc.impact_speed).abs() > study::SPEED_TOLERANCE {
                continue;
            }
            n += 1;
            let mut tracker = Tracker::new(&plan, &sc).unwrap();
            let ov = study::overrides(&plan, &sc, v0, end.1).unwrap();
            cosim::run(
                &plan,
                &ov,
                study::full_run_settings(&sc),
                Refinement::None,
                &mut Fmus,
                &mut |t, row| {
                    tracker.observe(t, row);
                    Ok(())
                },
            )
            .unwrap();
            let resolved = Resolved {
                v0,
                barrier_distance: end.1,
                impact_speed: end.0,
                iterations: 0,
            };
            for (i, (_, p)) in tracker
                .finish(sc.clone(), resolved)
                .peaks
                .iter()
                .enumerate()
            {
                lo[i] = lo[i].min(p.value);
                hi[i] = hi[i].max(p.value);
            }
        }
        let mut m = serde_json::Map::new();
        for (i, q) in PEAKS.iter().enumerate() {
            m.insert(q.key.into(), (hi[i] - lo[i]).into());
        }
        m.insert("initial_speeds_in_band".into(), n.into());
        out.insert(sc.id.clone(), Value::Object(m));
    }
    println!(
        "{}",
        serde_json::to_string_pretty(&Value::Object(out)).unwrap()
    );
}
