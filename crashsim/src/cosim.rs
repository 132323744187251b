//! The co-simulation algorithm: fixed communication step, Gauss-Seidel.
//!
//! Components are stepped in the order they appear in the system (the study's SSD lists
//! controller, vehicle, occupant). In each communication step from `t` to `t + h`:
//!
//! 1. every input of a component is set from the output it is connected to: the value at `t` if
//!    that output's component has not yet stepped in this round, else its newest value;
//! 2. an input of a component that can interpolate inputs (`canInterpolateInputs`) whose source
//!    has already stepped gets the value at `t` and, with `fmi2SetRealInputDerivatives`, the
//!    first derivative `(y(t + h) − y(t)) / h`, so it sees the source's motion over the step;
//! 3. the component is stepped with `fmi2DoStep(t, h)` and its outputs are read.
//!
//! Communication points are `t_k = t_start + k·h` (computed, never accumulated), so the same
//! inputs give bit-identical results.
//!
//! Initialization follows the same order: parameters are set, then every component enters
//! initialization mode; outputs are propagated through the connections twice in component
//! order (so that outputs that depend on inputs settle), and initialization mode is left.

use crate::fmu::{Fmu, Instance, Ty, VarInfo};
use crate::ssd::{System, Value};
use crate::Error;
use std::collections::HashMap;

/// One input and where its value comes from.
#[derive(Clone, Debug)]
struct Link {
    /// Index of the source component.
    src: usize,
    /// Position of the source output in that component's output list.
    src_out: usize,
    dst_vr: u32,
    ty: Ty,
}

/// The loaded FMUs of a system, checked against its connections.
pub struct Plan {
    pub names: Vec<String>,
    pub fmus: Vec<Fmu>,
    /// Outputs recorded for each component (all its outputs, in modelDescription order).
    pub outputs: Vec<Vec<VarInfo>>,
    links: Vec<Vec<Link>>,
    /// SSD parameter bindings per component.
    pub parameters: Vec<Vec<(String, Value)>>,
}

/// Parameter values a run sets on top of the SSD's bindings: (component, name, value).
pub type Overrides = Vec<(String, String, Value)>;

fn unit_text(u: &Option<String>) -> &str {
    u.as_deref().unwrap_or("1")
}

impl Plan {
    /// Loads every FMU of the system and checks every connection and parameter binding: the
    /// variables exist, the start is an output, the end an input, types and units agree.
    pub fn new(system: &System) -> Result<Plan, Error> {
        let mut fmus = Vec::new();
        for c in &system.components {
            fmus.push(
                Fmu::load(&c.fmu).map_err(|e| Error::new(format!("component {}: {e}", c.name)))?,
            );
        }
        let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
        let index: HashMap<&str, usize> = names
            .iter()
            .enumerate()
            .map(|(i, n)| (n.as_str(), i))
            .collect();
        let outputs: Vec<Vec<VarInfo>> = fmus
            .iter()
            .map(|f| {
                f.vars
                    .iter()
                    .filter(|v| {
                        v.causality == "output"
                            && matches!(v.ty, Ty::Real | Ty::Integer | Ty::Boolean)
                    })
                    .cloned()
                    .collect()
            })
            .collect();

        let mut problems = Vec::new();
        // Connectors declared in the SSD must exist in the FMU with that causality. For an FMU
        // the user put in place of the SSD's (a third-party controller), only the connectors the
        // connections use must exist: the others describe the FMU it replaces.
        for (i, c) in system.components.iter().enumerate() {
            let used = |name: &str| {
                system.connections.iter().any(|k| {
                    (k.start_element == c.name && k.start_connector == name)
                        || (k.end_element == c.name && k.end_connector == name)
                })
            };
            for (name, kind) in &c.connectors {
                if c.replaced && !used(name) {
                    continue;
                }
                match fmus[i].var(name) {
                    None => problems.push(format!(
                        "component {}: connector {name} ({kind}) is not a variable of {}",
                        c.name,
                        fmus[i].path.display()
                    )),
                    Some(v) if &v.causality != kind => problems.push(format!(
                        "component {}: connector {name} is declared {kind} but the FMU's variable is {}",
                        c.name, v.causality
                    )),
                    _ => {}
                }
            }
        }
        let mut links: Vec<Vec<Link>> = vec![Vec::new(); fmus.len()];
        let mut fed: HashMap<(usize, u32), String> = HashMap::new();
        for k in &system.connections {
            let what = format!(
                "connection {}.{} -> {}.{}",
                k.start_element, k.start_connector, k.end_element, k.end_connector
            );
            let (Some(&s), Some(&d)) = (
                index.get(k.start_element.as_str()),
                index.get(k.end_element.as_str()),
            ) else {
                problems.push(format!(
                    "{what}: no component named {}",
                    if index.contains_key(k.start_element.as_str()) {
                        &k.end_element
                    } else {
                        &k.start_element
                    }
                ));
                continue;
            };
            let Some(sv) = fmus[s].var(&k.start_connector) else {
                problems.push(format!(
                    "{what}: {} has no variable {}",
                    k.start_element, k.start_connector
                ));
                continue;
            };
            let Some(dv) = fmus[d].var(&k.end_connector) else {
                problems.push(format!(
                    "{what}: {} has no variable {}",
                    k.end_element, k.end_connector
                ));
                continue;
            };
            if sv.causality != "output" {
                problems.push(format!(
                    "{what}: {}.{} has causality {}, not output",
                    k.start_element, sv.name, sv.causality
                ));
                continue;
            }
            if dv.causality != "input" {
                problems.push(format!(
                    "{what}: {}.{} has causality {}, not input",
                    k.end_element, dv.name, dv.causality
                ));
                continue;
            }
            if sv.ty != dv.ty {
                problems.push(format!(
                    "{what}: type {} does not match {}",
                    sv.ty.name(),
                    dv.ty.name()
                ));
                continue;
            }
            if sv.unit != dv.unit {
                problems.push(format!(
                    "{what}: unit {} does not match {}",
                    unit_text(&sv.unit),
                    unit_text(&dv.unit)
                ));
                continue;
            }
            if let Some(prev) = fed.insert((d, dv.vr), what.clone()) {
                problems.push(format!("{what}: the input is already fed by {prev}"));
                continue;
            }
            let src_out = outputs[s]
                .iter()
                .position(|o| o.vr == sv.vr && o.ty == sv.ty)
                .expect("an output");
            links[d].push(Link {
                src: s,
                src_out,
                dst_vr: dv.vr,
                ty: dv.ty,
            });
        }
        // The SSD's parameter bindings of a replaced FMU apply where it has those parameters.
        let mut parameters: Vec<Vec<(String, Value)>> = Vec::new();
        for (i, c) in system.components.iter().enumerate() {
            let (keep, skip): (Vec<_>, Vec<_>) = c
                .parameters
                .iter()
                .cloned()
                .partition(|(n, _)| !c.replaced || fmus[i].var(n).is_some());
            if !skip.is_empty() {
                let names: Vec<&str> = skip.iter().map(|(n, _)| n.as_str()).collect();
                log::warn!(target: "crashsim", "component {}: the replacement FMU has no parameter {}: binding skipped", c.name, names.join(", "));
            }
            parameters.push(keep);
        }
        for (i, ps) in parameters.iter().enumerate() {
            for (name, value) in ps {
                if let Err(e) = check_parameter(&fmus[i], name, value) {
                    problems.push(format!("component {}: parameter binding: {e}", names[i]));
                }
            }
        }
        if !problems.is_empty() {
            return Err(Error::new(format!(
                "the system does not fit its FMUs:\n  {}",
                problems.join("\n  ")
            )));
        }
        Ok(Plan {
            names,
            fmus,
            outputs,
            links,
            parameters,
        })
    }

    /// Index of a component by name.
    pub fn component(&self, name: &str) -> Result<usize, Error> {
        self.names.iter().position(|n| n == name).ok_or_else(|| {
            Error::new(format!(
                "no component {name} (the system has {})",
                self.names.join(", ")
            ))
        })
    }

    /// Column names of a result row: `component.output` in component order.
    pub fn columns(&self) -> Vec<String> {
        let mut cols = Vec::new();
        for (i, outs) in self.outputs.iter().enumerate() {
            for o in outs {
                cols.push(format!("{}.{}", self.names[i], o.name));
            }
        }
        cols
    }

    /// Position of `component.output` in a result row.
    pub fn column(&self, component: &str, output: &str) -> Result<usize, Error> {
        let c = self.component(component)?;
        let offset: usize = self.outputs[..c].iter().map(|o| o.len()).sum();
        self.outputs[c]
            .iter()
            .position(|o| o.name == output)
            .map(|p| offset + p)
            .ok_or_else(|| Error::new(format!("component {component} has no output {output}")))
    }
}

fn check_parameter(fmu: &Fmu, name: &str, value: &Value) -> Result<(), Error> {
    let v = fmu.var(name).ok_or_else(|| {
        Error::new(format!(
            "{name} is not a variable of {}",
            fmu.path.display()
        ))
    })?;
    if v.causality != "parameter" && v.causality != "input" {
        return Err(Error::new(format!(
            "{name} has causality {}, not parameter",
            v.causality
        )));
    }
    let ok = matches!(
        (v.ty, value),
        (Ty::Real, Value::Real(_))
            | (Ty::Integer, Value::Integer(_))
            | (Ty::Boolean, Value::Boolean(_))
    );
    if !ok {
        return Err(Error::new(format!(
            "{name} is {} but the value is {value:?}",
            v.ty.name()
        )));
    }
    Ok(())
}

fn set_value(inst: &mut Instance, v: &VarInfo, value: &Value) -> Result<(), Error> {
    match value {
        Value::Real(x) => inst.set_real(&[v.vr], &[*x]),
        Value::Integer(x) => inst.set_integer(&[v.vr], &[*x]),
        Value::Boolean(x) => inst.set_boolean(&[v.vr], &[*x as i32]),
    }
}

/// Communication settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    /// Pass first-order input derivatives to FMUs that can interpolate inputs.
    pub input_derivatives: bool,
}

/// Reads all outputs of component `i` into `out` (in `plan.outputs[i]` order).
fn read_outputs(
    plan: &Plan,
    i: usize,
    inst: &mut Instance,
    out: &mut [f64],
    scratch: &mut Scratch,
) -> Result<(), Error> {
    let outs = &plan.outputs[i];
    scratch.real_vr.clear();
    scratch.int_vr.clear();
    scratch.bool_vr.clear();
    for o in outs {
        match o.ty {
            Ty::Real => scratch.real_vr.push(o.vr),
            Ty::Integer => scratch.int_vr.push(o.vr),
            _ => scratch.bool_vr.push(o.vr),
        }
    }
    scratch.real.resize(scratch.real_vr.len(), 0.0);
    scratch.int.resize(scratch.int_vr.len(), 0);
    scratch.boolean.resize(scratch.bool_vr.len(), 0);
    inst.get_real(&scratch.real_vr, &mut scratch.real)?;
    if !scratch.int_vr.is_empty() {
        inst.get_integer(&scratch.int_vr, &mut scratch.int)?;
    }
    if !scratch.bool_vr.is_empty() {
        inst.get_boolean(&scratch.bool_vr, &mut scratch.boolean)?;
    }
    let (mut r, mut n, mut b) = (0, 0, 0);
    for (slot, o) in out.iter_mut().zip(outs) {
        *slot = match o.ty {
            Ty::Real => {
                r += 1;
                scratch.real[r - 1]
            }
            Ty::Integer => {
                n += 1;
                scratch.int[n - 1] as f64
            }
            _ => {
                b += 1;
                (scratch.boolean[b - 1] != 0) as i32 as f64
            }
        };
    }
    Ok(())
}

#[derive(Default)]
struct Scratch {
    real_vr: Vec<u32>,
    int_vr: Vec<u32>,
    bool_vr: Vec<u32>,
    real: Vec<f64>,
    int: Vec<i32>,
    boolean: Vec<i32>,
}

/// Buffers for setting one component's inputs.
#[derive(Default)]
struct InputBuf {
    real_vr: Vec<u32>,
    real: Vec<f64>,
    der: Vec<f64>,
    int_vr: Vec<u32>,
    int: Vec<i32>,
    bool_vr: Vec<u32>,
    boolean: Vec<i32>,
}

/// Receives each communication point: the time and every output ([`Plan::columns`] order).
pub type Sink<'a> = dyn FnMut(f64, &[f64]) -> Result<(), Error> + 'a;

/// Runs the system from `settings.start` to `settings.stop`. `sink(t, row)` receives every
/// communication point (the row holds every output, in [`Plan::columns`] order); returning an
/// error stops the run.
pub fn run(
    plan: &Plan,
    overrides: &Overrides,
    settings: Settings,
    sink: &mut Sink,
) -> Result<(), Error> {
    let Settings {
        start,
        stop,
        step: h,
        input_derivatives,
    } = settings;
    if !(h > 0.0 && h.is_finite()) {
        return Err(Error::new(format!("communication step = {h} must be > 0")));
    }
    if !(start.is_finite() && stop.is_finite() && stop >= start) {
        return Err(Error::new(format!(
            "stop time {stop} must be finite and >= start time {start}"
        )));
    }
    let n_steps = ((stop - start) / h - 1e-9).ceil().max(0.0) as u64;
    let stop_time = start + n_steps as f64 * h;
    let n = plan.fmus.len();

    let mut inst = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = Instance::new(&plan.fmus[i], &plan.names[i], false)?;
        x.setup_experiment(start, Some(stop_time))?;
        for (name, value) in &plan.parameters[i] {
            set_value(&mut x, plan.fmus[i].var(name).expect("checked"), value)?;
        }
        inst.push(x);
    }
    for (comp, name, value) in overrides {
        let i = plan.component(comp)?;
        let v = plan.fmus[i]
            .var(name)
            .ok_or_else(|| Error::new(format!("component {comp} has no variable {name}")))?;
        check_parameter(&plan.fmus[i], name, value)
            .map_err(|e| Error::new(format!("component {comp}: {e}")))?;
        set_value(&mut inst[i], v, value)?;
    }
    for x in inst.iter_mut() {
        x.enter_initialization_mode()?;
    }

    let widths: Vec<usize> = plan.outputs.iter().map(|o| o.len()).collect();
    let offsets: Vec<usize> = widths
        .iter()
        .scan(0, |acc, w| {
            let o = *acc;
            *acc += w;
            Some(o)
        })
        .collect();
    let total: usize = widths.iter().sum();
    let mut prev = vec![0.0; total]; // outputs at t
    let mut curr = vec![0.0; total]; // newest outputs
    let mut scratch = Scratch::default();
    let mut bufs: Vec<InputBuf> = (0..n).map(|_| InputBuf::default()).collect();

    // Initialization: propagate twice in component order.
    for _ in 0..2 {
        for i in 0..n {
            set_inputs(
                plan,
                i,
                &mut inst[i],
                &curr,
                &curr,
                &offsets,
                None,
                h,
                &mut bufs[i],
            )?;
            let (o, w) = (offsets[i], widths[i]);
            read_outputs(plan, i, &mut inst[i], &mut curr[o..o + w], &mut scratch)?;
        }
    }
    for x in inst.iter_mut() {
        x.exit_initialization_mode()?;
    }
    for i in 0..n {
        let (o, w) = (offsets[i], widths[i]);
        read_outputs(plan, i, &mut inst[i], &mut curr[o..o + w], &mut scratch)?;
    }
    sink(start, &curr)?;

    let mut stepped = vec![false; n];
    for k in 0..n_steps {
        let t = start + k as f64 * h;
        prev.copy_from_slice(&curr);
        stepped.iter_mut().for_each(|s| *s = false);
        for i in 0..n {
            set_inputs(
                plan,
                i,
                &mut inst[i],
                &prev,
                &curr,
                &offsets,
                Some((&stepped, input_derivatives)),
                h,
                &mut bufs[i],
            )?;
            inst[i]
                .do_step(t, h)
                .map_err(|e| Error::new(format!("at t = {t}: {e}")))?;
            let (o, w) = (offsets[i], widths[i]);
            read_outputs(plan, i, &mut inst[i], &mut curr[o..o + w], &mut scratch)?;
            stepped[i] = true;
        }
        sink(start + (k + 1) as f64 * h, &curr)?;
    }
    for x in inst.iter_mut() {
        x.terminate()?;
    }
    Ok(())
}

/// Sets the inputs of component `i`. `stepped` is `None` during initialization (newest values
/// everywhere); in a step, an input whose source has stepped gets its newest value, or, if the
/// component interpolates, the value at `t` with the chord derivative.
#[allow(clippy::too_many_arguments)]
fn set_inputs(
    plan: &Plan,
    i: usize,
    inst: &mut Instance,
    prev: &[f64],
    curr: &[f64],
    offsets: &[usize],
    stepped: Option<(&[bool], bool)>,
    h: f64,
    buf: &mut InputBuf,
) -> Result<(), Error> {
    let links = &plan.links[i];
    if links.is_empty() {
        return Ok(());
    }
    let interpolate = plan.fmus[i].can_interpolate_inputs && stepped.is_some_and(|(_, d)| d);
    buf.real_vr.clear();
    buf.real.clear();
    buf.der.clear();
    buf.int_vr.clear();
    buf.int.clear();
    buf.bool_vr.clear();
    buf.boolean.clear();
    for l in links {
        let col = offsets[l.src] + l.src_out;
        let src_stepped = stepped.is_some_and(|(s, _)| s[l.src]);
        let (value, der) = if !src_stepped {
            (curr[col], 0.0)
        } else if interpolate && l.ty == Ty::Real {
            (prev[col], (curr[col] - prev[col]) / h)
        } else {
            (curr[col], 0.0)
        };
        match l.ty {
            Ty::Real => {
                buf.real_vr.push(l.dst_vr);
                buf.real.push(value);
                buf.der.push(der);
            }
            Ty::Integer => {
                buf.int_vr.push(l.dst_vr);
                buf.int.push(value as i32);
            }
            _ => {
                buf.bool_vr.push(l.dst_vr);
                buf.boolean.push((value != 0.0) as i32);
            }
        }
    }
    if !buf.real_vr.is_empty() {
        inst.set_real(&buf.real_vr, &buf.real)?;
        if interpolate {
            let orders = [1i32; 64];
            for (vrs, ders) in buf.real_vr.chunks(64).zip(buf.der.chunks(64)) {
                inst.set_real_input_derivatives(vrs, &orders[..vrs.len()], ders)?;
            }
        }
    }
    if !buf.int_vr.is_empty() {
        inst.set_integer(&buf.int_vr, &buf.int)?;
    }
    if !buf.bool_vr.is_empty() {
        inst.set_boolean(&buf.bool_vr, &buf.boolean)?;
    }
    Ok(())
}
