//! `bench`: every benchmark of docs/benchmarks.md, written to one Markdown report.
//!
//!     cargo run --release -p bench --bin bench -- --out results/bench.md
//!
//! Options: `--study-runs N` (paired study runs, default 5), `--sweep-reps N` (default 3),
//! `--no-fmpy`. `--child-length ...` is internal (one simulation length in a child process, for
//! its peak RSS).

use bench::mono::{self, Mono, Work};
use bench::stats::{measure, measure_pair, Config, Paired, Summary};
use crashsim::cosim::{self, Plan, Settings};
use crashsim::fmu::{Fmu, Instance, Ty};
use crashsim::scenario::{self, Scenario};
use crashsim::study::{self, Outcome};
use fmi2cs::Model;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::hint::black_box;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

type Res<T> = Result<T, crashsim::Error>;

fn err(e: impl std::fmt::Display) -> crashsim::Error {
    crashsim::Error::new(e.to_string())
}

// ---- formatting ----------------------------------------------------------------------------

fn t(s: f64) -> String {
    let a = s.abs();
    if a < 1e-6 {
        format!("{:.1} ns", s * 1e9)
    } else if a < 1e-3 {
        format!("{:.2} µs", s * 1e6)
    } else if a < 1.0 {
        format!("{:.2} ms", s * 1e3)
    } else {
        format!("{:.2} s", s)
    }
}

fn row_time(md: &mut String, what: &str, s: &Summary) {
    let _ = writeln!(
        md,
        "| {what} | {} | ±{:.1} % | {} | {} | {} |",
        t(s.median),
        s.iqr_pct() / 2.0,
        t(s.min),
        t(s.max),
        s.n
    );
}

fn row_ratio(md: &mut String, what: &str, s: &Summary) {
    let _ = writeln!(
        md,
        "| {what} | {:.3} | ±{:.1} % | {:.3} | {:.3} | {} |",
        s.median,
        s.iqr_pct() / 2.0,
        s.min,
        s.max,
        s.n
    );
}

const TIME_HEAD: &str =
    "| benchmark | median | spread (IQR/2) | min | max | samples |\n|---|---|---|---|---|---|\n";

struct Target {
    name: String,
    measured: f64,
    limit: f64,
    at_most: bool,
    note: String,
}

impl Target {
    fn met(&self) -> bool {
        if self.at_most {
            self.measured <= self.limit
        } else {
            self.measured >= self.limit
        }
    }
}

// ---- machine -------------------------------------------------------------------------------

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let n = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    format!(
        "nproc = {n}, CPU: {cpu}, load average at start: {}",
        load.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    )
}

fn vm_hwm_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

// ---- 1 and 2: model steps, in-process and through the C ABI --------------------------------

fn io_with<M: Model>(values: &[(&str, f64)]) -> fmi2cs::Io {
    let mut io = fmi2cs::Io::from_table(M::variables());
    for (n, v) in values {
        let vr = M::variables()
            .iter()
            .position(|x| x.name == *n)
            .expect("variable") as u32;
        io.set_real(vr, *v);
    }
    io
}

const VEHICLE_PARAMS: &[(&str, f64)] = &[("v0", 15.0), ("barrier_distance", 1e6)];
const ABS_INPUTS: &[(&str, f64)] = &[("v", 15.0), ("omega_front", 48.0), ("omega_rear", 49.0)];

fn occupant_motion() -> (
    occupant::physics::VehicleMotion,
    occupant::physics::VehicleMotion,
) {
    use occupant::physics::VehicleMotion;
    // A crash-like load inside every step: the car decelerates at 30 g and pitches.
    let start = VehicleMotion {
        v: 15.0,
        ..Default::default()
    };
    let rate = VehicleMotion {
        x: 15.0,
        v: -300.0,
        theta: 0.0,
        theta_dot: 5.0,
        ..Default::default()
    };
    (start, rate)
}

fn new_vehicle() -> vehicle::physics::Vehicle {
    let io = io_with::<vehicle::VehicleFmu>(VEHICLE_PARAMS);
    vehicle::physics::Vehicle::new(vehicle::params(&io)).expect("vehicle")
}

fn new_occupant() -> occupant::physics::Occupant {
    let io = io_with::<occupant::OccupantFmu>(&[("v", 15.0)]);
    let (start, _) = occupant_motion();
    occupant::physics::Occupant::new(occupant::params(&io), &start).expect("occupant")
}

fn section_internal(md: &mut String, cfg: &Config) {
    md.push_str("## 1. One internal step in-process (the floor)\n\n");
    md.push_str(TIME_HEAD);
    let inputs = vehicle::physics::Inputs::default();
    let mut v = new_vehicle();
    let s = measure(cfg, || v.advance(black_box(&inputs), black_box(1e-5)));
    row_time(
        md,
        "vehicle: `Vehicle::advance(inputs, 1e-5)` (one sub-step)",
        &s,
    );
    // Decayed state: 10 s of coasting lets the heave and pitch transients die out.
    let mut v = new_vehicle();
    v.advance(&inputs, 10.0);
    let s = measure(cfg, || v.advance(black_box(&inputs), black_box(1e-5)));
    row_time(
        md,
        "vehicle: one sub-step, decayed state (after 10 s coasting)",
        &s,
    );

    let (start, rate) = occupant_motion();
    let mut o = new_occupant();
    let s = measure(cfg, || {
        o.advance(black_box(&start), black_box(&rate), 1e-5)
            .expect("step")
    });
    row_time(
        md,
        "occupant: `Occupant::advance(.., 1e-5)` (one sub-step)",
        &s,
    );
    let mut o = new_occupant();
    let hold = occupant::physics::VehicleMotion::default();
    o.advance(&hold, &hold, 10.0).expect("decay");
    let s = measure(cfg, || {
        o.advance(black_box(&hold), black_box(&hold), 1e-5)
            .expect("step")
    });
    row_time(
        md,
        "occupant: one sub-step, decayed state (10 s at rest)",
        &s,
    );

    let io = io_with::<abs::Abs>(ABS_INPUTS);
    let mut c = abs::Abs::initialize(&io, 0.0)
        .expect("abs")
        .controller()
        .clone();
    let m = abs::controller::Measurements {
        v: 15.0,
        omega_front: 48.0,
        omega_rear: 49.0,
        theta: 0.001,
        theta_dot: 0.0,
    };
    let s = measure(cfg, || c.sample(black_box(&m)));
    row_time(md, "controller: `Controller::sample` (one ECU sample)", &s);
    md.push_str(
        "\nThe decayed-state rows check for subnormal slow-down: both models flush values below \
         `f64::MIN_POSITIVE` to zero after each sub-step, so a decayed state costs the same.\n\n",
    );
}

/// One FMU through the C ABI: loaded from dist/<id>.fmu, instantiated, initialized.
fn abi_instance<'a>(
    fmu: &'a Fmu,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
) -> Res<Instance<'a>> {
    let mut i = Instance::new(fmu, "bench", false)?;
    i.setup_experiment(0.0, None)?;
    for (n, v) in params.iter().chain(inputs) {
        let var = fmu.var(n).ok_or_else(|| err(format!("no {n}")))?;
        i.set_real(&[var.vr], &[*v])?;
    }
    i.enter_initialization_mode()?;
    i.exit_initialization_mode()?;
    Ok(i)
}

struct StepRow {
    fmu: &'static str,
    h: f64,
    abi: Summary,
    inproc: Summary,
    ratio: Summary,
    physics: Option<Summary>,
    master: Option<Summary>,
}

/// A master's whole communication step for one FMU: set the inputs, doStep, read all outputs.
fn master_step(inst: &mut Instance, inputs: &[(u32, f64)], t: f64, h: f64, out: &mut MasterBuf) {
    for (vr, v) in inputs {
        out.in_vr.push(*vr);
        out.in_val.push(*v);
    }
    inst.set_real(&out.in_vr, &out.in_val).expect("set");
    out.in_vr.clear();
    out.in_val.clear();
    inst.do_step(t, h).expect("doStep");
    inst.get_real(&out.real_vr, &mut out.real).expect("get");
    if !out.bool_vr.is_empty() {
        inst.get_boolean(&out.bool_vr, &mut out.boolean)
            .expect("get");
    }
}

struct MasterBuf {
    in_vr: Vec<u32>,
    in_val: Vec<f64>,
    real_vr: Vec<u32>,
    real: Vec<f64>,
    bool_vr: Vec<u32>,
    boolean: Vec<i32>,
}

impl MasterBuf {
    fn new(fmu: &Fmu) -> Self {
        let outs = |ty: Ty| -> Vec<u32> {
            fmu.vars
                .iter()
                .filter(|v| v.causality == "output" && v.ty == ty)
                .map(|v| v.vr)
                .collect()
        };
        let (real_vr, bool_vr) = (outs(Ty::Real), outs(Ty::Boolean));
        MasterBuf {
            in_vr: Vec::with_capacity(16),
            in_val: Vec::with_capacity(16),
            real: vec![0.0; real_vr.len()],
            boolean: vec![0; bool_vr.len()],
            real_vr,
            bool_vr,
        }
    }
}

/// `fmi2DoStep` of an FMU through the C ABI against `Model::step` + `Model::outputs` of the same
/// model in-process, as interleaved pairs.
fn abi_vs_model<M: Model>(
    cfg: &Config,
    fmu: &Fmu,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    h: f64,
) -> Res<Paired> {
    let mut inst = abi_instance(fmu, params, inputs)?;
    let values: Vec<(&str, f64)> = params.iter().chain(inputs).copied().collect();
    let io = io_with::<M>(&values);
    let mut io_out = io.clone();
    let mut m = M::initialize(&io, 0.0).map_err(err)?;
    let (mut ta, mut tb) = (0.0, 0.0);
    Ok(measure_pair(
        cfg,
        || {
            inst.do_step(ta, h).expect("doStep");
            ta += h;
        },
        || {
            m.step(black_box(&io), tb, h).expect("step");
            m.outputs(&mut io_out);
            tb += h;
        },
    ))
}

/// A master's whole communication step for one FMU at the default step (`None` at other steps):
/// `master_step` with the given inputs, then `after` (e.g. input derivatives).
fn master_measure(
    cfg: &Config,
    fmu: &Fmu,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    ins: &[(u32, f64)],
    h: f64,
    mut after: impl FnMut(&mut Instance),
) -> Res<Option<Summary>> {
    if h != 1e-3 {
        return Ok(None);
    }
    let mut inst = abi_instance(fmu, params, inputs)?;
    let mut buf = MasterBuf::new(fmu);
    let mut tm = 0.0;
    Ok(Some(measure(cfg, || {
        master_step(&mut inst, ins, tm, h, &mut buf);
        after(&mut inst);
        tm += h;
    })))
}

fn section_do_step(md: &mut String, cfg: &Config, root: &Path) -> Res<Vec<StepRow>> {
    let load = |id: &str| Fmu::load(&root.join(format!("dist/{id}.fmu")));
    let (f_abs, f_veh, f_occ) = (load("abs")?, load("vehicle")?, load("occupant")?);
    let mut rows = Vec::new();
    for h in [1e-3, 1e-5] {
        // Controller.
        {
            let p = abi_vs_model::<abs::Abs>(cfg, &f_abs, &[], ABS_INPUTS, h)?;
            let ins: Vec<(u32, f64)> = (0..5).map(|vr| (vr, 1.0 + vr as f64)).collect();
            let master = master_measure(cfg, &f_abs, &[], ABS_INPUTS, &ins, h, |_| {})?;
            rows.push(StepRow {
                fmu: "abs",
                h,
                abi: p.a,
                inproc: p.b,
                ratio: p.ratio,
                physics: None,
                master,
            });
        }
        // Vehicle.
        {
            let p = abi_vs_model::<vehicle::VehicleFmu>(cfg, &f_veh, VEHICLE_PARAMS, &[], h)?;
            let inputs = vehicle::physics::Inputs::default();
            let mut v = new_vehicle();
            let physics = measure(cfg, || v.advance(black_box(&inputs), h));
            let ins: Vec<(u32, f64)> = (0..4).map(|vr| (vr, 0.0)).collect();
            let master = master_measure(cfg, &f_veh, VEHICLE_PARAMS, &[], &ins, h, |_| {})?;
            rows.push(StepRow {
                fmu: "vehicle",
                h,
                abi: p.a,
                inproc: p.b,
                ratio: p.ratio,
                physics: Some(physics),
                master,
            });
        }
        // Occupant: same start motion and rate on both sides.
        {
            let (start, rate) = occupant_motion();
            let vals = [
                start.x,
                start.v,
                start.z,
                start.z_dot,
                start.z_ddot,
                start.theta,
                start.theta_dot,
                start.theta_ddot,
            ];
            let ders = [
                rate.x,
                rate.v,
                rate.z,
                rate.z_dot,
                rate.z_ddot,
                rate.theta,
                rate.theta_dot,
                rate.theta_ddot,
            ];
            let vrs: Vec<u32> = (0..8).collect();
            let mut inst = abi_instance(&f_occ, &[], &[("v", 15.0)])?;
            inst.set_real_input_derivatives(&vrs, &[1; 8], &ders)?;
            let mut o = new_occupant();
            let mut ta = 0.0;
            let p = measure_pair(
                cfg,
                || {
                    inst.do_step(ta, h).expect("doStep");
                    ta += h;
                },
                || {
                    o.advance(black_box(&start), black_box(&rate), h)
                        .expect("step");
                    black_box(o.outputs());
                },
            );
            let mut o = new_occupant();
            let physics = measure(cfg, || {
                o.advance(black_box(&start), black_box(&rate), h)
                    .expect("step")
            });
            let ins: Vec<(u32, f64)> = vrs.iter().map(|&vr| (vr, vals[vr as usize])).collect();
            let master = master_measure(cfg, &f_occ, &[], &[("v", 15.0)], &ins, h, |inst| {
                inst.set_real_input_derivatives(&vrs, &[1; 8], &ders)
                    .expect("derivatives");
            })?;
            rows.push(StepRow {
                fmu: "occupant",
                h,
                abi: p.a,
                inproc: p.b,
                ratio: p.ratio,
                physics: Some(physics),
                master,
            });
        }
    }
    md.push_str(
        "## 2. One `fmi2DoStep` through the C ABI vs the in-process loop for the same span\n\n",
    );
    md.push_str(
        "C ABI: the packaged `dist/<id>.fmu` loaded by `crashsim::fmu::Fmu::load` (the `fmi` crate's \
         importer, dlopen), `crashsim::fmu::Instance::do_step`. In-process: the same work without \
         the layer — `Model::step` + `Model::outputs` on `Abs` / `VehicleFmu`, \
         `Occupant::advance` + `Occupant::outputs` (what `OccupantFmu` calls). The two are \
         measured as interleaved pairs; the ratio is the median of the per-pair ratios.\n\n",
    );
    md.push_str(TIME_HEAD);
    for r in &rows {
        row_time(
            md,
            &format!("{} doStep(h = {:e}) via C ABI", r.fmu, r.h),
            &r.abi,
        );
        row_time(
            md,
            &format!("{} in-process step + outputs, same span", r.fmu),
            &r.inproc,
        );
        if let Some(p) = &r.physics {
            row_time(
                md,
                &format!("{} physics `advance` only, same span", r.fmu),
                p,
            );
        }
        if let Some(m) = &r.master {
            row_time(
                md,
                &format!("{} master's step via C ABI: setReal + doStep + getReal/getBoolean (all outputs)", r.fmu),
                m,
            );
        }
    }
    md.push_str("\n| ratio doStep via C ABI / in-process, same span | median | spread | min | max | pairs | ratio of the fastest samples | extra per call (medians) |\n|---|---|---|---|---|---|---|---|\n");
    for r in &rows {
        let mut line = String::new();
        row_ratio(&mut line, &format!("{} at h = {:e}", r.fmu, r.h), &r.ratio);
        let _ = writeln!(
            md,
            "{} {:.3} | {} |",
            line.trim_end(),
            r.abi.min / r.inproc.min,
            t(r.abi.median - r.inproc.median)
        );
    }
    md.push_str(
        "\nThe ratio of the fastest samples (min/min) is the least disturbed estimate when \
         other processes share the cores.\n",
    );
    md.push('\n');
    Ok(rows)
}

// ---- 3 and 4: the study, co-simulated and monolithic ----------------------------------------

struct StudyResult {
    cosim: Summary,
    mono: Summary,
    ratio: Summary,
    work: Work,
    outcomes: Vec<Outcome>,
    identical: bool,
}

fn section_study(md: &mut String, plan: &Plan, m: &Mono, runs: usize) -> Res<StudyResult> {
    let paper = scenario::paper();
    let cosim_study = || -> Res<Vec<Outcome>> {
        paper
            .iter()
            .map(|s| study::run_scenario(plan, s, None, None))
            .collect()
    };
    let mono_study = || -> Res<(Vec<Outcome>, Work)> {
        let mut w = Work::default();
        let o = paper
            .iter()
            .map(|s| mono::run_scenario(m, plan, s, &mut w))
            .collect::<Res<Vec<_>>>()?;
        Ok((o, w))
    };
    // Warm-up: the validation scenario on each side.
    study::run_scenario(plan, &paper[0], None, None)?;
    mono::run_scenario(m, plan, &paper[0], &mut Work::default())?;
    let (mut xa, mut xb, mut r) = (Vec::new(), Vec::new(), Vec::new());
    let mut last = None;
    for k in 0..runs {
        let time_a = |last: &mut Option<Vec<Outcome>>| -> Res<f64> {
            let t0 = Instant::now();
            let o = cosim_study()?;
            let dt = t0.elapsed().as_secs_f64();
            *last = Some(o);
            Ok(dt)
        };
        let mut mono_last = None;
        let mut time_b = || -> Res<f64> {
            let t0 = Instant::now();
            let o = mono_study()?;
            let dt = t0.elapsed().as_secs_f64();
            mono_last = Some(o);
            Ok(dt)
        };
        let (ta, tb) = if k % 2 == 0 {
            let ta = time_a(&mut last)?;
            (ta, time_b()?)
        } else {
            let tb = time_b()?;
            (time_a(&mut last)?, tb)
        };
        xa.push(ta);
        xb.push(tb);
        r.push(ta / tb);
        if k + 1 == runs {
            let (mo, w) = mono_last.expect("ran");
            let co = last.take().expect("ran");
            let identical = co.iter().zip(&mo).all(|(a, b)| {
                a.resolved == b.resolved
                    && a.peaks.iter().zip(&b.peaks).all(|(x, y)| {
                        x.1.value.to_bits() == y.1.value.to_bits()
                            && x.1.time.to_bits() == y.1.time.to_bits()
                    })
                    && a.energy_residual.to_bits() == b.energy_residual.to_bits()
            });
            let res = StudyResult {
                cosim: Summary::of(&xa),
                mono: Summary::of(&xb),
                ratio: Summary::of(&r),
                work: w,
                outcomes: co,
                identical,
            };
            md.push_str(
                "## 3-4. The whole study: Rust co-simulation master vs monolithic in-process\n\n",
            );
            let _ = writeln!(
                md,
                "Validation + cases 1-5 with their initial-speed searches, one thread, CSV off \
                 (`run_scenario(plan, s, None, None)`). The study is {} co-simulation runs, \
                 {:.1} s simulated, {} communication steps of 1 ms (counted by the monolithic \
                 master, which makes the same runs). Runs alternate co-simulation / monolithic.\n",
                res.work.runs, res.work.simulated_s, res.work.steps
            );
            md.push_str(TIME_HEAD);
            row_time(
                md,
                "study, co-simulated (`crashsim::study::run_scenario`, FMUs via C ABI)",
                &res.cosim,
            );
            row_time(
                md,
                "study, monolithic (`bench::mono`, model types in-process)",
                &res.mono,
            );
            let per = |s: &Summary| s.median / res.work.steps as f64;
            let _ = writeln!(
                md,
                "| per communication step (3 components): co-simulated | {} | | | | |\n| per communication step: monolithic | {} | | | | |",
                t(per(&res.cosim)),
                t(per(&res.mono))
            );
            md.push('\n');
            md.push_str(
                "| ratio | median | spread | min | max | pairs |\n|---|---|---|---|---|---|\n",
            );
            row_ratio(md, "co-simulated study / monolithic study", &res.ratio);
            let _ = writeln!(
                md,
                "\nSame results: the monolithic study gives {} resolved speeds, barriers, peaks and \
                 residuals as the co-simulation (bit-identical; `bench/tests/mono_matches_cosim.rs` \
                 asserts it row by row).\n",
                if res.identical { "the SAME" } else { "DIFFERENT" }
            );
            return Ok(res);
        }
    }
    Err(err("no study runs"))
}

/// The fmpy master (python/crashsim_fmpy) on the final run of each scenario.
fn section_fmpy(md: &mut String, root: &Path, study: &StudyResult, reps: usize) -> Option<f64> {
    md.push_str("## 3b. The same through the fmpy master\n\n");
    let py = root.join(".venv/bin/python");
    if !root.join("python/crashsim_fmpy").is_dir() || !py.is_file() {
        md.push_str("Not available yet (`python/crashsim_fmpy` or `.venv` missing).\n\n");
        return None;
    }
    let mut runs = String::from("[");
    for (k, o) in study.outcomes.iter().enumerate() {
        let _ = write!(
            runs,
            "{}{{\"id\":\"{}\",\"case\":{},\"v0\":{:?},\"barrier\":{:?},\"stop\":{:?},\"step\":{:?},\"crush\":{:?}}}",
            if k > 0 { "," } else { "" },
            o.scenario.id,
            o.scenario.case,
            o.resolved.v0,
            o.resolved.barrier_distance,
            o.scenario.stop_time(),
            o.scenario.communication_step,
            o.peaks[0].1.value
        );
    }
    runs.push(']');
    let script = r#"
import json, sys, time
sys.path.insert(0, "python")
from crashsim_fmpy import load_system, run
runs, reps = json.loads(sys.argv[1]), int(sys.argv[2])
system = load_system("dist/crash.ssp")
out = []
try:
    for rep in range(reps):
        for r in runs:
            ov = {("controller", "case"): r["case"], ("vehicle", "v0"): r["v0"],
                  ("vehicle", "barrier_distance"): r["barrier"]}
            t0 = time.perf_counter()
            cols, rows = run(system, ov, start=0.0, stop=r["stop"], step=r["step"])
            dt = time.perf_counter() - t0
            crush = float(rows[:, cols.index("vehicle.crush")].max())
            out.append({"id": r["id"], "secs": dt, "steps": len(rows) - 1,
                        "same_crush": crush == r["crush"]})
finally:
    system.close()
print(json.dumps(out))
"#;
    let t0 = Instant::now();
    let res = std::process::Command::new(&py)
        .current_dir(root)
        .args(["-c", script, &runs, &reps.to_string()])
        .output();
    let out = match res {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).to_string(),
        Ok(o) => {
            let _ = writeln!(
                md,
                "The fmpy run failed: {}\n",
                String::from_utf8_lossy(&o.stderr)
                    .lines()
                    .last()
                    .unwrap_or("")
            );
            return None;
        }
        Err(e) => {
            let _ = writeln!(md, "Could not start {}: {e}\n", py.display());
            return None;
        }
    };
    let wall = t0.elapsed().as_secs_f64();
    // Tiny JSON reader for the fields we wrote.
    let mut per_step = Vec::new();
    let mut steps_total = 0u64;
    let mut secs_total = 0.0;
    let mut same = true;
    for item in out.split('{').skip(1) {
        let field = |k: &str| -> Option<&str> {
            let i = item.find(&format!("\"{k}\": "))? + k.len() + 4;
            Some(item[i..].split([',', '}']).next()?.trim())
        };
        let secs: f64 = field("secs")
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::NAN);
        let steps: u64 = field("steps").and_then(|s| s.parse().ok()).unwrap_or(1);
        same &= field("same_crush") == Some("true");
        per_step.push(secs / steps as f64);
        steps_total += steps;
        secs_total += secs;
    }
    if per_step.is_empty() {
        md.push_str("The fmpy run gave no timings.\n\n");
        return None;
    }
    let s = Summary::of(&per_step);
    let projected = s.median * study.work.steps as f64;
    let rust_per = study.cosim.median / study.work.steps as f64;
    let _ = writeln!(
        md,
        "`python/crashsim_fmpy.run` (fmpy 2 `FMU2Slave`, same FMUs, same Gauss-Seidel sequence) on \
         the final run of each of the 6 scenarios with the Rust-resolved `v0` and barrier, {reps} \
         repetitions ({steps_total} communication steps, {:.1} s inside `run`, {:.1} s with \
         start-up). The Python master has no initial-speed search of its own, so the whole-study \
         figure is projected: seconds per communication step × the study's {} steps. Same max \
         crush as the Rust master on every run: {}.\n",
        secs_total,
        wall,
        study.work.steps,
        if same { "yes (bit-identical)" } else { "NO" }
    );
    md.push_str(TIME_HEAD);
    row_time(md, "fmpy master, per communication step", &s);
    let _ = writeln!(
        md,
        "| fmpy master, whole study (projected) | {} | | | | |\n| Rust master, per communication step (study) | {} | | | | |\n\nfmpy / Rust master: {:.1}× per communication step.\n",
        t(projected),
        t(rust_per),
        s.median / rust_per
    );
    Some(projected)
}

// ---- 5: sweep and length -------------------------------------------------------------------

fn sweep_scenarios(n: usize) -> Vec<Scenario> {
    let speeds = n.div_ceil(5).max(1);
    let mut v = Vec::new();
    for k in 0..speeds {
        for case in 1..=5 {
            if v.len() == n {
                break;
            }
            let speed = if speeds == 1 {
                55.0 / 3.6
            } else {
                8.0 + 12.0 * k as f64 / (speeds - 1) as f64
            };
            v.push(Scenario {
                id: format!("sweep{}", v.len()),
                title: format!("case {case} at {speed:.2} m/s"),
                case,
                impact_speed: speed,
                precrash_time: 0.0,
                after_impact: 0.4,
                communication_step: 1e-3,
                parameters: BTreeMap::new(),
            });
        }
    }
    v
}

/// This thread's time on a CPU and waiting for one (runqueue), ns (/proc/thread-self/schedstat).
fn thread_sched() -> (u64, u64) {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap_or_default();
    let mut f = s.split_whitespace().map(|x| x.parse::<u64>().unwrap_or(0));
    (f.next().unwrap_or(0), f.next().unwrap_or(0))
}

/// Wall seconds, CPU seconds and runqueue-wait seconds (summed over the workers) to run
/// `list` on `threads` worker threads.
fn run_sweep(plan: &Plan, list: &[Scenario], threads: usize) -> Res<(f64, f64, f64)> {
    let next = AtomicUsize::new(0);
    let (run_ns, wait_ns) = (AtomicU64::new(0), AtomicU64::new(0));
    let failed = std::sync::Mutex::new(None);
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                let (r0, w0) = thread_sched();
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(sc) = list.get(i) else { break };
                    if let Err(e) = study::run_scenario(plan, sc, None, None) {
                        *failed.lock().expect("lock") = Some(e);
                    }
                }
                let (r1, w1) = thread_sched();
                run_ns.fetch_add(r1 - r0, Ordering::Relaxed);
                wait_ns.fetch_add(w1 - w0, Ordering::Relaxed);
            });
        }
    });
    if let Some(e) = failed.into_inner().expect("lock") {
        return Err(e);
    }
    Ok((
        t0.elapsed().as_secs_f64(),
        run_ns.into_inner() as f64 * 1e-9,
        wait_ns.into_inner() as f64 * 1e-9,
    ))
}

fn section_sweep(md: &mut String, plan: &Plan, reps: usize) -> Res<f64> {
    md.push_str("## 5. Sweep of N scenarios across cores\n\n");
    md.push_str(
        "Scenarios: impact speed (8-20 m/s) × case 1-5, each a direct impact \
         (`precrash_time` 0, 0.4 s after impact, no search) run by `crashsim::study::run_scenario` \
         (CSV off) on worker threads sharing one `Plan` (each run instantiates its own FMUs). \
         Throughput = scenarios per wall second, median of the repetitions. From \
         /proc/thread-self/schedstat, summed over the workers: on-CPU/wall is how many cores the \
         workers actually got, runqueue-wait/wall how many were runnable but waiting for a CPU \
         taken by other processes (on-CPU + wait ≈ threads means no worker ever blocked).\n\n",
    );
    md.push_str("| N | threads | wall (median) | spread | scenarios/s | on-CPU s / wall s | runqueue-wait s / wall s | 2 threads / 1 thread |\n|---|---|---|---|---|---|---|---|\n");
    let mut speedup_100 = f64::NAN;
    for n in [1usize, 10, 100] {
        let list = sweep_scenarios(n);
        let mut thr1 = 0.0;
        for threads in [1usize, 2] {
            let mut walls = Vec::new();
            let (mut util, mut waits) = (Vec::new(), Vec::new());
            for _ in 0..reps {
                let (w, c, q) = run_sweep(plan, &list, threads)?;
                walls.push(w);
                util.push(c / w);
                waits.push(q / w);
            }
            let s = Summary::of(&walls);
            let thr = n as f64 / s.median;
            let sp = if threads == 1 {
                thr1 = thr;
                String::new()
            } else {
                let x = thr / thr1;
                if n == 100 {
                    speedup_100 = x;
                }
                format!("{x:.2}×")
            };
            let _ = writeln!(
                md,
                "| {n} | {threads} | {} | ±{:.1} % | {:.1} | {:.2} | {:.2} | {sp} |",
                t(s.median),
                s.iqr_pct() / 2.0,
                thr,
                Summary::of(&util).median,
                Summary::of(&waits).median
            );
        }
    }
    md.push('\n');
    Ok(speedup_100)
}

struct Child {
    secs: f64,
    hwm_kb: u64,
    subnormal: u64,
    segs: Vec<f64>,
}

fn child_main(args: &[String]) -> Res<()> {
    let get = |k: &str| -> f64 {
        args.iter()
            .position(|a| a == k)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(f64::NAN)
    };
    let (len, v0, barrier, case) = (
        get("--child-length"),
        get("--v0"),
        get("--barrier"),
        get("--case"),
    );
    let (_system, plan) = bench::load_study()?;
    let mut sc = scenario::paper()[case as usize].clone();
    sc.after_impact = (len - sc.precrash_time).max(0.0);
    let ov = study::overrides(&plan, &sc, v0, barrier)?;
    let settings = Settings {
        start: 0.0,
        stop: len,
        step: sc.communication_step,
        input_derivatives: true,
    };
    // Stream every row as CSV text (what `crashsim study` writes) to /dev/null.
    let mut w = std::io::BufWriter::new(std::fs::File::create("/dev/null")?);
    let mut line = String::new();
    let mut subnormal = 0u64;
    let mut segs = Vec::new();
    let mut next_seg = 0.5;
    let t0 = Instant::now();
    let mut t_seg = t0;
    cosim::run(&plan, &ov, settings, &mut |tt, row| {
        line.clear();
        let _ = write!(line, "{tt:?}");
        for v in row {
            if v.is_subnormal() {
                subnormal += 1;
            }
            let _ = write!(line, ",{v:?}");
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
        if tt >= next_seg - 1e-9 {
            segs.push(t_seg.elapsed().as_secs_f64());
            t_seg = Instant::now();
            next_seg += 0.5;
        }
        Ok(())
    })?;
    w.flush()?;
    let secs = t0.elapsed().as_secs_f64();
    let seg_text: Vec<String> = segs.iter().map(|s| format!("{s:.5}")).collect();
    println!(
        "RESULT len={len} secs={secs} hwm_kb={} subnormal={subnormal} segs={}",
        vm_hwm_kb(),
        seg_text.join(",")
    );
    Ok(())
}

fn run_child(len: f64, o: &Outcome) -> Res<Child> {
    let exe = std::env::current_exe()?;
    let case_index = scenario::paper()
        .iter()
        .position(|s| s.id == o.scenario.id)
        .unwrap_or(2);
    let out = std::process::Command::new(exe)
        .args([
            "--child-length",
            &len.to_string(),
            "--v0",
            &format!("{:?}", o.resolved.v0),
            "--barrier",
            &format!("{:?}", o.resolved.barrier_distance),
            "--case",
            &case_index.to_string(),
        ])
        .output()?;
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .ok_or_else(|| {
            err(format!(
                "child failed: {}",
                String::from_utf8_lossy(&out.stderr)
            ))
        })?;
    let field = |k: &str| {
        line.split_whitespace()
            .find_map(|f| f.strip_prefix(&format!("{k}=")))
            .unwrap_or("")
            .to_string()
    };
    Ok(Child {
        secs: field("secs").parse().map_err(err)?,
        hwm_kb: field("hwm_kb").parse().map_err(err)?,
        subnormal: field("subnormal").parse().map_err(err)?,
        segs: field("segs")
            .split(',')
            .filter_map(|s| s.parse().ok())
            .collect(),
    })
}

fn section_length(md: &mut String, study: &StudyResult, reps: usize) -> Res<(f64, f64)> {
    let case2 = study
        .outcomes
        .iter()
        .find(|o| o.scenario.id == "case2")
        .ok_or_else(|| err("no case2"))?;
    md.push_str("## 5b. Cost and memory as the simulated time grows\n\n");
    let _ = writeln!(
        md,
        "Case 2 (ABS) with its resolved v0 = {:.4} m/s and barrier (impact at 1.5 s), run by \
         `crashsim::cosim::run` for 0.5, 0.8, 2 and 8 s of simulated time in a child process per \
         run (`bench --child-length`), every row streamed as CSV text to /dev/null. Peak RSS is the \
         child's `VmHWM` from /proc/self/status at the end. {reps} children per length.\n",
        case2.resolved.v0
    );
    md.push_str("| simulated | wall (median) | spread | per simulated second | peak RSS (VmHWM) | subnormal outputs |\n|---|---|---|---|---|---|\n");
    let mut by_len = Vec::new();
    for len in [0.5, 0.8, 2.0, 8.0] {
        let kids: Vec<Child> = (0..reps)
            .map(|_| run_child(len, case2))
            .collect::<Res<_>>()?;
        let s = Summary::of(&kids.iter().map(|k| k.secs).collect::<Vec<_>>());
        let hwm = kids.iter().map(|k| k.hwm_kb).max().unwrap_or(0);
        let sub = kids.iter().map(|k| k.subnormal).max().unwrap_or(0);
        let _ = writeln!(
            md,
            "| {len} s | {} | ±{:.1} % | {} | {:.1} MiB | {sub} |",
            t(s.median),
            s.iqr_pct() / 2.0,
            t(s.median / len),
            hwm as f64 / 1024.0
        );
        by_len.push((len, s.median, hwm, kids));
    }
    let per = |i: usize| by_len[i].1 / by_len[i].0;
    let linear = per(3) / per(0);
    let rss = by_len[3].2 as f64 / by_len[1].2 as f64;
    let segs = &by_len[3].3[0].segs;
    let seg_text: Vec<String> = segs.iter().map(|s| t(*s / 0.5)).collect();
    let _ =
        writeln!(
        md,
        "\nCost per simulated second, 8 s run / 0.5 s run: {linear:.3} (1 = linear). Per 0.5 s \
         segment of the 8 s run (per simulated second; pre-crash ABS braking, crash at 1.5 s, \
         then the car at rest): {}. Peak RSS, 8 s / 0.8 s: {rss:.3}. Subnormal values among the \
         streamed outputs: {} (the models flush them to zero).\n",
        seg_text.join(", "),
        by_len.iter().map(|b| b.3.iter().map(|k| k.subnormal).max().unwrap_or(0)).max().unwrap_or(0)
    );
    Ok((linear, rss))
}

// ---- 6: allocations ------------------------------------------------------------------------

fn count_ffi<M: Model>(params: &[(&str, f64)], steps: u32, h: f64) -> u64 {
    use fmi2cs::ffi;
    use fmi2cs::types::*;
    let name = std::ffi::CString::new("bench").expect("name");
    let guid = std::ffi::CString::new(fmi2cs::guid::<M>()).expect("guid");
    // SAFETY: valid C strings, NULL callbacks (allowed: no logger), loggingOn = false.
    let c = unsafe {
        ffi::instantiate::<M>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0);
    for (n, v) in params {
        let vr = M::variables()
            .iter()
            .position(|x| x.name == *n)
            .expect("var") as u32;
        // SAFETY: one value reference and one value.
        unsafe {
            ffi::set_values::<M, f64>(c, "fmi2SetReal", fmi2cs::VarType::Real, &vr, 1, v, |x| x)
        };
    }
    ffi::enter_initialization_mode::<M>(c);
    ffi::exit_initialization_mode::<M>(c);
    let mut tt = 0.0;
    let (n, ok) = bench::alloc::counting(|| {
        let mut ok = true;
        for _ in 0..steps {
            ok &= ffi::do_step::<M>(c, tt, h, fmi2True) == fmi2Status::fmi2OK;
            tt += h;
        }
        ok
    });
    ffi::free_instance::<M>(c);
    assert!(ok, "doStep failed");
    n
}

fn section_alloc(md: &mut String) -> u64 {
    md.push_str("## 6. Heap allocations in the `fmi2DoStep` path (logging off)\n\n");
    md.push_str(
        "The layer's C functions called in-process (`fmi2cs::ffi::do_step::<M>` after \
         `ffi::instantiate::<M>` with the GUID of `fmi2cs::guid::<M>()`, NULL callbacks, \
         loggingOn = false) under the crate's counting global allocator. \
         `bench/tests/no_alloc.rs` asserts zero (also for setReal / getReal / \
         setRealInputDerivatives, and that the counter does see a refused call's message).\n\n\
         | FMU | doSteps | h | heap allocations |\n|---|---|---|---|\n",
    );
    type Case = (&'static str, u64, u32, f64);
    let runs: [Case; 6] = [
        (
            "abs",
            count_ffi::<abs::Abs>(&[("v", 15.0), ("omega_front", 40.0)], 10_000, 1e-3),
            10_000,
            1e-3,
        ),
        (
            "vehicle",
            count_ffi::<vehicle::VehicleFmu>(
                &[
                    ("v0", 15.0),
                    ("barrier_distance", 0.5),
                    ("brake_torque_front", 3000.0),
                ],
                1_000,
                1e-3,
            ),
            1_000,
            1e-3,
        ),
        (
            "occupant",
            count_ffi::<occupant::OccupantFmu>(&[("v", 15.0)], 1_000, 1e-3),
            1_000,
            1e-3,
        ),
        (
            "abs",
            count_ffi::<abs::Abs>(&[("v", 15.0)], 10_000, 1e-5),
            10_000,
            1e-5,
        ),
        (
            "vehicle",
            count_ffi::<vehicle::VehicleFmu>(&[("v0", 15.0)], 10_000, 1e-5),
            10_000,
            1e-5,
        ),
        (
            "occupant",
            count_ffi::<occupant::OccupantFmu>(&[("v", 15.0)], 10_000, 1e-5),
            10_000,
            1e-5,
        ),
    ];
    let mut total = 0;
    for (what, count, steps, h) in runs {
        total += count;
        let _ = writeln!(md, "| {what} | {steps} | {h:e} | {count} |");
    }
    md.push('\n');
    total
}

// ---- main ----------------------------------------------------------------------------------

fn arg_value(args: &[String], k: &str) -> Option<String> {
    args.iter()
        .position(|a| a == k)
        .and_then(|i| args.get(i + 1))
        .cloned()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--child-length") {
        if let Err(e) = child_main(&args) {
            eprintln!("bench child: {e}");
            std::process::exit(1);
        }
        return;
    }
    if let Err(e) = real_main(&args) {
        eprintln!("bench: {e}");
        std::process::exit(1);
    }
}

fn real_main(args: &[String]) -> Res<()> {
    let root = bench::root();
    let out = arg_value(args, "--out")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("results/bench.md"));
    let study_runs: usize = arg_value(args, "--study-runs")
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let sweep_reps: usize = arg_value(args, "--sweep-reps")
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    let fmpy = !args.iter().any(|a| a == "--no-fmpy");
    let t_all = Instant::now();
    let started = machine();
    let cfg = Config::QUICK;
    let progress = |what: &str| eprintln!("[{:6.1} s] {what}", t_all.elapsed().as_secs_f64());

    let (system, plan) = bench::load_study()?;
    let m = Mono::new(&system, &plan)?;
    let mut body = String::new();
    progress("1. internal steps");
    section_internal(&mut body, &cfg);
    progress("2. fmi2DoStep via C ABI vs in-process");
    let steps = section_do_step(&mut body, &cfg, &root)?;
    progress("3-4. study: co-simulated vs monolithic");
    let st = section_study(&mut body, &plan, &m, study_runs)?;
    let projected = if fmpy {
        progress("3b. fmpy master");
        section_fmpy(&mut body, &root, &st, 2)
    } else {
        body.push_str("## 3b. fmpy master\n\nSkipped (`--no-fmpy`).\n\n");
        None
    };
    progress("5. sweep");
    let speedup = section_sweep(&mut body, &plan, sweep_reps)?;
    progress("5b. simulated length and peak RSS (child processes)");
    let (linear, rss) = section_length(&mut body, &st, sweep_reps)?;
    progress("6. allocations");
    let allocs = section_alloc(&mut body);

    let mut targets = vec![Target {
        name: "co-simulated study / monolithic study".into(),
        measured: st.ratio.median,
        limit: 1.10,
        at_most: true,
        note: format!(
            "{} vs {}, results {}",
            t(st.cosim.median),
            t(st.mono.median),
            if st.identical {
                "bit-identical"
            } else {
                "DIFFER"
            }
        ),
    }];
    for r in steps.iter().filter(|r| r.h == 1e-3) {
        targets.push(Target {
            name: format!(
                "{} fmi2DoStep(1e-3) via C ABI / in-process same span",
                r.fmu
            ),
            measured: r.ratio.median,
            limit: 1.05,
            at_most: true,
            note: format!(
                "{} vs {} (+{} per call)",
                t(r.abi.median),
                t(r.inproc.median),
                t(r.abi.median - r.inproc.median)
            ),
        });
    }
    targets.push(Target {
        name: "sweep N = 100: throughput 2 threads / 1 thread".into(),
        measured: speedup,
        limit: 1.8,
        at_most: false,
        note: "see the CPU/wall column of section 5".into(),
    });
    targets.push(Target {
        name: "peak RSS, 8 s / 0.8 s simulated (10× longer)".into(),
        measured: rss,
        limit: 1.10,
        at_most: true,
        note: String::new(),
    });
    targets.push(Target {
        name: "cost per simulated second, 8 s / 0.5 s (linear = 1)".into(),
        measured: linear,
        limit: 1.10,
        at_most: true,
        note: "linearity check (not one of the four brief targets; 10 % tolerance)".into(),
    });
    targets.push(Target {
        name: "heap allocations in 43 000 fmi2DoStep calls (logging off)".into(),
        measured: allocs as f64,
        limit: 0.0,
        at_most: true,
        note: String::new(),
    });

    let mut md = String::new();
    md.push_str("# Benchmarks\n\n");
    let _ = writeln!(
        md,
        "Machine: {started}. Total bench time {:.0} s. Generated by `cargo run --release -p bench \
         --bin bench -- --out {}`; see docs/benchmarks.md for what each figure means. Figures are \
         wall-clock and the machine is shared: treat spreads above a few percent as noise.\n",
        t_all.elapsed().as_secs_f64(),
        out.strip_prefix(&root).unwrap_or(&out).display()
    );
    md.push_str(
        "## Targets\n\n| target | measured | limit | met | note |\n|---|---|---|---|---|\n",
    );
    for tg in &targets {
        let _ = writeln!(
            md,
            "| {} | {:.3} | {} {} | {} | {} |",
            tg.name,
            tg.measured,
            if tg.at_most { "≤" } else { "≥" },
            tg.limit,
            if tg.met() { "yes" } else { "**no**" },
            tg.note
        );
    }
    if let Some(p) = projected {
        let _ = writeln!(
            md,
            "\nWhole study: Rust co-simulation {}, monolithic {}, fmpy master {} (projected).\n",
            t(st.cosim.median),
            t(st.mono.median),
            t(p)
        );
    } else {
        md.push('\n');
    }
    md.push_str(&body);
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&out, md)?;
    progress(&format!("wrote {}", out.display()));
    Ok(())
}
