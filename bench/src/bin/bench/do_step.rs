//! Section 2: one `fmi2DoStep` of each FMU through the C ABI against the same work in-process,
//! the physics alone, and a master's whole communication step.

use crate::models::{
    io_with, new_occupant, new_vehicle, occupant_motion, ABS_INPUTS, OCCUPANT_INPUTS,
    VEHICLE_PARAMS,
};
use crate::report::{format_time, row_ratio, row_time, TIME_HEAD};
use crate::{err, Res};
use bench::stats::{measure, measure_pair, Config, Paired, Summary};
use crashsim::engine::{Fmu, Instance, Ty};
use fmi2cs::Model;
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;

/// One FMU through the C ABI: loaded from dist/<id>.fmu, instantiated, initialized.
fn abi_instance(fmu: &Arc<Fmu>, params: &[(&str, f64)], inputs: &[(&str, f64)]) -> Res<Instance> {
    let mut i = Instance::new(Arc::clone(fmu), "bench", false)?;
    i.setup_experiment(0.0, None)?;
    for (n, v) in params.iter().chain(inputs) {
        let var = fmu.var(n).ok_or_else(|| err(format!("no {n}")))?;
        i.set_real(&[var.vr], &[*v])?;
    }
    i.enter_initialization_mode()?;
    i.exit_initialization_mode()?;
    Ok(i)
}

/// The figures of one FMU at one communication step size.
pub struct StepRow {
    pub fmu: &'static str,
    pub h: f64,
    pub abi: Summary,
    pub inproc: Summary,
    pub ratio: Summary,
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
    fmu: &Arc<Fmu>,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    h: f64,
) -> Res<Paired> {
    let inst = abi_instance(fmu, params, inputs)?;
    let values: Vec<(&str, f64)> = params.iter().chain(inputs).copied().collect();
    let io = io_with::<M>(&values);
    let mut io_out = io.clone();
    let mut m = M::initialize(&io, 0.0).map_err(err)?;
    let mut tb = 0.0;
    Ok(abi_vs(cfg, inst, h, || {
        m.step(black_box(&io), tb, h).expect("step");
        m.outputs(&mut io_out);
        tb += h;
    }))
}

/// `fmi2DoStep(h)` of `inst` through the C ABI against `in_process` (the same span), as
/// interleaved pairs.
fn abi_vs(cfg: &Config, mut inst: Instance, h: f64, in_process: impl FnMut()) -> Paired {
    let mut ta = 0.0;
    measure_pair(
        cfg,
        || {
            inst.do_step(ta, h).expect("doStep");
            ta += h;
        },
        in_process,
    )
}

/// A master's whole communication step for one FMU at the default step (`None` at other steps):
/// `master_step` with the given inputs, then `after` (e.g. input derivatives).
fn master_measure(
    cfg: &Config,
    fmu: &Arc<Fmu>,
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

/// The three FMUs, each measured the same way; what differs is said here.
#[derive(Clone, Copy)]
enum Component {
    Abs,
    Vehicle,
    Occupant,
}

impl Component {
    const ALL: [Component; 3] = [Component::Abs, Component::Vehicle, Component::Occupant];

    fn id(self) -> &'static str {
        match self {
            Component::Abs => "abs",
            Component::Vehicle => "vehicle",
            Component::Occupant => "occupant",
        }
    }

    /// Parameters set before initialization.
    fn params(self) -> &'static [(&'static str, f64)] {
        match self {
            Component::Vehicle => VEHICLE_PARAMS,
            Component::Abs | Component::Occupant => &[],
        }
    }

    /// Inputs set before initialization.
    fn inputs(self) -> &'static [(&'static str, f64)] {
        match self {
            Component::Abs => ABS_INPUTS,
            Component::Vehicle => &[],
            Component::Occupant => OCCUPANT_INPUTS,
        }
    }

    /// The inputs (value reference, value) a master sets in each of its steps.
    fn master_inputs(self) -> Vec<(u32, f64)> {
        match self {
            Component::Abs => (0..5).map(|vr| (vr, 1.0 + vr as f64)).collect(),
            Component::Vehicle => (0..4).map(|vr| (vr, 0.0)).collect(),
            Component::Occupant => {
                let (start, _) = occupant_motion();
                (0..9).zip(start.input_values()).collect()
            }
        }
    }

    /// The occupant's input derivatives (value references 0-8, the motion's rate), on both sides.
    fn occupant_derivatives() -> (Vec<u32>, [f64; 9]) {
        let (_, rate) = occupant_motion();
        ((0..9).collect(), rate.input_values())
    }

    /// `fmi2DoStep(h)` via the C ABI and the same span in-process, as interleaved pairs: for the
    /// controller and the vehicle `Model::step` + `Model::outputs`, for the occupant
    /// `Occupant::advance` + `Occupant::outputs` with the same start motion and rate on both
    /// sides (what `OccupantFmu` calls).
    fn pair(self, cfg: &Config, fmu: &Arc<Fmu>, h: f64) -> Res<Paired> {
        match self {
            Component::Abs => abi_vs_model::<abs::Abs>(cfg, fmu, self.params(), self.inputs(), h),
            Component::Vehicle => {
                abi_vs_model::<vehicle::VehicleFmu>(cfg, fmu, self.params(), self.inputs(), h)
            }
            Component::Occupant => {
                let (start, rate) = occupant_motion();
                let (vrs, ders) = Self::occupant_derivatives();
                let mut inst = abi_instance(fmu, self.params(), self.inputs())?;
                inst.set_real_input_derivatives(&vrs, &[1; 9], &ders)?;
                let mut o = new_occupant();
                Ok(abi_vs(cfg, inst, h, || {
                    o.advance(black_box(&start), black_box(&rate), h)
                        .expect("step");
                    black_box(o.outputs());
                }))
            }
        }
    }

    /// The physics `advance` alone over `h` (the controller has no physics of its own).
    fn physics(self, cfg: &Config, h: f64) -> Option<Summary> {
        match self {
            Component::Abs => None,
            Component::Vehicle => {
                let inputs = vehicle::physics::Inputs::default();
                let mut v = new_vehicle();
                Some(measure(cfg, || v.advance(black_box(&inputs), h)))
            }
            Component::Occupant => {
                let (start, rate) = occupant_motion();
                let mut o = new_occupant();
                Some(measure(cfg, || {
                    o.advance(black_box(&start), black_box(&rate), h)
                        .expect("step")
                }))
            }
        }
    }

    /// A master's whole step via the C ABI at the default step (the occupant's with its input
    /// derivatives set after each).
    fn master(self, cfg: &Config, fmu: &Arc<Fmu>, h: f64) -> Res<Option<Summary>> {
        let (params, inputs, ins) = (self.params(), self.inputs(), self.master_inputs());
        match self {
            Component::Abs | Component::Vehicle => {
                master_measure(cfg, fmu, params, inputs, &ins, h, |_| {})
            }
            Component::Occupant => {
                let (vrs, ders) = Self::occupant_derivatives();
                master_measure(cfg, fmu, params, inputs, &ins, h, |inst| {
                    inst.set_real_input_derivatives(&vrs, &[1; 9], &ders)
                        .expect("derivatives");
                })
            }
        }
    }

    fn row(self, cfg: &Config, fmu: &Arc<Fmu>, h: f64) -> Res<StepRow> {
        let p = self.pair(cfg, fmu, h)?;
        let physics = self.physics(cfg, h);
        let master = self.master(cfg, fmu, h)?;
        Ok(StepRow {
            fmu: self.id(),
            h,
            abi: p.a,
            inproc: p.b,
            ratio: p.ratio,
            physics,
            master,
        })
    }
}

pub fn section_do_step(md: &mut String, cfg: &Config, root: &Path) -> Res<Vec<StepRow>> {
    let fmus: Vec<(Component, Arc<Fmu>)> = Component::ALL
        .into_iter()
        .map(|c| {
            Ok((
                c,
                Arc::new(Fmu::load(&root.join(format!("dist/{}.fmu", c.id())))?),
            ))
        })
        .collect::<Res<_>>()?;
    let mut rows = Vec::new();
    for h in [1e-3, 1e-5] {
        for (c, fmu) in &fmus {
            rows.push(c.row(cfg, fmu, h)?);
        }
    }
    write_do_step(md, &rows);
    Ok(rows)
}

fn write_do_step(md: &mut String, rows: &[StepRow]) {
    md.push_str(
        "## 2. One `fmi2DoStep` through the C ABI vs the in-process loop for the same span\n\n",
    );
    md.push_str(
        "C ABI: the packaged `dist/<id>.fmu` loaded by `crashsim::engine::Fmu::load` (the `fmi` crate's \
         importer, dlopen), `crashsim::engine::Instance::do_step`. In-process: the same work without \
         the layer — `Model::step` + `Model::outputs` on `Abs` / `VehicleFmu`, \
         `Occupant::advance` + `Occupant::outputs` (what `OccupantFmu` calls). The two are \
         measured as interleaved pairs; the ratio is the median of the per-pair ratios.\n\n",
    );
    md.push_str(TIME_HEAD);
    for r in rows {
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
    for r in rows {
        let mut line = String::new();
        row_ratio(&mut line, &format!("{} at h = {:e}", r.fmu, r.h), &r.ratio);
        let _ = writeln!(
            md,
            "{} {:.3} | {} |",
            line.trim_end(),
            r.abi.min / r.inproc.min,
            format_time(r.abi.median - r.inproc.median)
        );
    }
    md.push_str(
        "\nThe ratio of the fastest samples (min/min) is the least disturbed estimate when \
         other processes share the cores.\n",
    );
    md.push('\n');
}
