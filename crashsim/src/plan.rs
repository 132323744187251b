//! The plan of a run: the system's FMUs loaded and checked against its connections and
//! parameter bindings, before any FMU is instantiated.
//!
//! [`Plan::new`] goes in steps: load every FMU ([`load_fmus`]), pick the outputs a run records
//! ([`recorded_outputs`]), check the SSD's connectors against the FMUs ([`check_connectors`]),
//! check each connection and turn it into a [`Link`] ([`link_connections`]), and check the
//! parameter bindings ([`bind_parameters`]). Every problem is collected, so one error lists
//! them all.

use crate::fmu::{Fmu, Ty, VarInfo};
use crate::ssd::{Component, Connection, System, Value};
use crate::Error;
use std::collections::HashMap;
use std::sync::Arc;

/// One input of a component and the output it is fed from.
#[derive(Clone, Debug)]
pub struct Link {
    /// Index of the source component.
    pub src: usize,
    /// Position of the source output in that component's recorded outputs.
    pub src_out: usize,
    /// Value reference of the input.
    pub dst_vr: u32,
    pub ty: Ty,
}

/// The loaded FMUs of a system, checked against its connections.
pub struct Plan {
    pub names: Vec<String>,
    /// The loaded FMUs (shared with the plans [`Plan::restricted`] makes of this one).
    pub fmus: Vec<Arc<Fmu>>,
    /// Outputs recorded for each component (all its outputs, in modelDescription order).
    pub outputs: Vec<Vec<VarInfo>>,
    /// The inputs of each component and where they come from, in connection order.
    pub links: Vec<Vec<Link>>,
    /// SSD parameter bindings per component.
    pub parameters: Vec<Vec<(String, Value)>>,
}

/// A parameter value a run sets on top of the SSD's bindings.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// Name of the component in the system.
    pub component: String,
    /// Name of the variable (a parameter or an input) of that component's FMU.
    pub variable: String,
    pub value: Value,
}

impl Override {
    pub fn new(component: &str, variable: &str, value: Value) -> Override {
        Override {
            component: component.to_string(),
            variable: variable.to_string(),
            value,
        }
    }
}

/// The parameter values of a run, set in this order after the SSD's bindings.
pub type Overrides = Vec<Override>;

fn unit_text(u: &Option<String>) -> &str {
    u.as_deref().unwrap_or("1")
}

impl Plan {
    /// Loads every FMU of the system and checks every connection and parameter binding: the
    /// variables exist, the start is an output, the end an input, types and units agree.
    pub fn new(system: &System) -> Result<Plan, Error> {
        let fmus = load_fmus(system)?;
        let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
        let outputs: Vec<Vec<VarInfo>> = fmus.iter().map(recorded_outputs).collect();
        let mut problems = Vec::new();
        check_connectors(system, &fmus, &mut problems);
        let links = link_connections(system, &fmus, &outputs, &mut problems);
        let parameters = bind_parameters(system, &fmus, &mut problems);
        if !problems.is_empty() {
            return Err(Error::new(format!(
                "the system does not fit its FMUs:\n  {}",
                problems.join("\n  ")
            )));
        }
        Ok(Plan {
            names,
            fmus: fmus.into_iter().map(Arc::new).collect(),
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

    /// The components whose outputs depend on those of `wanted`: these and, transitively,
    /// every component that feeds one of their inputs, in system order. The others feed
    /// nothing the wanted outputs depend on (in the study, the occupant: nothing it computes
    /// goes back to the vehicle or the controller).
    pub fn feeding(&self, wanted: &[usize]) -> Vec<usize> {
        let mut keep = vec![false; self.names.len()];
        let mut todo: Vec<usize> = wanted.to_vec();
        while let Some(i) = todo.pop() {
            if std::mem::replace(&mut keep[i], true) {
                continue;
            }
            todo.extend(self.links[i].iter().map(|l| l.src));
        }
        (0..keep.len()).filter(|&i| keep[i]).collect()
    }

    /// The plan of the components `keep` (indices of this plan) alone, in system order: the
    /// same FMUs, outputs, bindings and the connections between them. Every input of a kept
    /// component must come from a kept component (as [`Plan::feeding`] gives them). A run
    /// of it steps the kept components with the same calls and values, in the same order, as
    /// a run of the whole system: their outputs are bit-identical.
    pub fn restricted(&self, keep: &[usize]) -> Result<Plan, Error> {
        let mut keep = keep.to_vec();
        keep.sort_unstable();
        keep.dedup();
        let new_index = |i: usize| keep.iter().position(|&k| k == i);
        let mut links = Vec::with_capacity(keep.len());
        for &i in &keep {
            let mut li = Vec::with_capacity(self.links[i].len());
            for l in &self.links[i] {
                let src = new_index(l.src).ok_or_else(|| {
                    Error::new(format!(
                        "component {} is fed by component {}, which the restricted plan leaves out",
                        self.names[i], self.names[l.src]
                    ))
                })?;
                li.push(Link { src, ..l.clone() });
            }
            links.push(li);
        }
        Ok(Plan {
            names: keep.iter().map(|&i| self.names[i].clone()).collect(),
            fmus: keep.iter().map(|&i| Arc::clone(&self.fmus[i])).collect(),
            outputs: keep.iter().map(|&i| self.outputs[i].clone()).collect(),
            links,
            parameters: keep.iter().map(|&i| self.parameters[i].clone()).collect(),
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

    /// Instantiates every FMU once and frees it: the binary accepts the modelDescription's GUID
    /// and instantiates (what `crashsim check` asks beyond [`Plan::new`]). Every failure is
    /// listed.
    pub fn instantiate_each(&self) -> Result<(), Error> {
        let mut problems = Vec::new();
        for (fmu, name) in self.fmus.iter().zip(&self.names) {
            if let Err(e) = crate::fmu::Instance::new(fmu, name, false) {
                problems.push(format!("component {name}: {e}"));
            }
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(Error::new(format!(
                "the FMUs do not instantiate:\n  {}",
                problems.join("\n  ")
            )))
        }
    }

    /// The component index and the variable an override sets, checked like a binding.
    pub fn target(&self, o: &Override) -> Result<(usize, &VarInfo), Error> {
        let i = self.component(&o.component)?;
        let v = self.fmus[i].var(&o.variable).ok_or_else(|| {
            Error::new(format!(
                "component {} has no variable {}",
                o.component, o.variable
            ))
        })?;
        check_parameter(&self.fmus[i], &o.variable, &o.value)
            .map_err(|e| Error::new(format!("component {}: {e}", o.component)))?;
        Ok((i, v))
    }
}

/// Loads the FMU of every component, in system order.
fn load_fmus(system: &System) -> Result<Vec<Fmu>, Error> {
    system
        .components
        .iter()
        .map(|c| Fmu::load(&c.fmu).map_err(|e| Error::new(format!("component {}: {e}", c.name))))
        .collect()
}

/// The outputs of an FMU that a run records: every Real, Integer and Boolean output.
fn recorded_outputs(fmu: &Fmu) -> Vec<VarInfo> {
    fmu.vars
        .iter()
        .filter(|v| v.causality == "output" && matches!(v.ty, Ty::Real | Ty::Integer | Ty::Boolean))
        .cloned()
        .collect()
}

/// Connectors declared in the SSD must exist in the FMU with that causality. For an FMU the
/// user put in place of the SSD's (a third-party controller), only the connectors the
/// connections use must exist: the others describe the FMU it replaces.
fn check_connectors(system: &System, fmus: &[Fmu], problems: &mut Vec<String>) {
    for (c, fmu) in system.components.iter().zip(fmus) {
        let used = |name: &str| {
            system.connections.iter().any(|k| {
                (k.start_element == c.name && k.start_connector == name)
                    || (k.end_element == c.name && k.end_connector == name)
            })
        };
        for k in &c.connectors {
            let (name, kind) = (&k.name, &k.kind);
            if c.replaced && !used(name) {
                continue;
            }
            match fmu.var(name) {
                None => problems.push(format!(
                    "component {}: connector {name} ({kind}) is not a variable of {}",
                    c.name,
                    fmu.path.display()
                )),
                Some(v) if &v.causality != kind => problems.push(format!(
                    "component {}: connector {name} is declared {kind} but the FMU's variable is {}",
                    c.name, v.causality
                )),
                Some(v) => {
                    if let Some(ty) = k.ty.as_deref().filter(|t| *t != v.ty.name()) {
                        problems.push(format!(
                            "component {}: connector {name} is declared {ty} but the FMU's variable is {}",
                            c.name,
                            v.ty.name()
                        ));
                    } else if k.ty.as_deref() == Some("Real") && k.unit != v.unit {
                        problems.push(format!(
                            "component {}: connector {name} is declared with unit {} but the FMU's variable has unit {}",
                            c.name,
                            unit_text(&k.unit),
                            unit_text(&v.unit)
                        ));
                    }
                }
            }
        }
    }
}

/// Checks every connection (components and variables exist, output to input, same type and
/// unit, each input fed once) and returns the links of each component.
fn link_connections(
    system: &System,
    fmus: &[Fmu],
    outputs: &[Vec<VarInfo>],
    problems: &mut Vec<String>,
) -> Vec<Vec<Link>> {
    let index: HashMap<&str, usize> = system
        .components
        .iter()
        .enumerate()
        .map(|(i, c)| (c.name.as_str(), i))
        .collect();
    let mut links: Vec<Vec<Link>> = vec![Vec::new(); fmus.len()];
    let mut fed: HashMap<(usize, u32), String> = HashMap::new();
    for k in &system.connections {
        let what = format!(
            "connection {}.{} -> {}.{}",
            k.start_element, k.start_connector, k.end_element, k.end_connector
        );
        match link(k, &index, fmus) {
            Err(problem) => problems.push(format!("{what}: {problem}")),
            Ok((s, d, sv, dv)) => {
                if let Some(prev) = fed.insert((d, dv.vr), what.clone()) {
                    problems.push(format!("{what}: the input is already fed by {prev}"));
                    continue;
                }
                let src_out = outputs[s]
                    .iter()
                    .position(|o| o.vr == sv.vr && o.ty == sv.ty)
                    .expect("a checked output is recorded");
                links[d].push(Link {
                    src: s,
                    src_out,
                    dst_vr: dv.vr,
                    ty: dv.ty,
                });
            }
        }
    }
    links
}

/// One connection's source and destination (component index and variable), or what is wrong
/// with it.
fn link<'f>(
    k: &Connection,
    index: &HashMap<&str, usize>,
    fmus: &'f [Fmu],
) -> Result<(usize, usize, &'f VarInfo, &'f VarInfo), String> {
    let component = |name: &str| {
        index
            .get(name)
            .copied()
            .ok_or_else(|| format!("no component named {name}"))
    };
    let (s, d) = (component(&k.start_element)?, component(&k.end_element)?);
    let variable = |i: usize, element: &str, name: &str| {
        fmus[i]
            .var(name)
            .ok_or_else(|| format!("{element} has no variable {name}"))
    };
    let sv = variable(s, &k.start_element, &k.start_connector)?;
    let dv = variable(d, &k.end_element, &k.end_connector)?;
    if sv.causality != "output" {
        return Err(format!(
            "{}.{} has causality {}, not output",
            k.start_element, sv.name, sv.causality
        ));
    }
    if dv.causality != "input" {
        return Err(format!(
            "{}.{} has causality {}, not input",
            k.end_element, dv.name, dv.causality
        ));
    }
    if sv.ty != dv.ty {
        return Err(format!(
            "type {} does not match {}",
            sv.ty.name(),
            dv.ty.name()
        ));
    }
    if sv.unit != dv.unit {
        return Err(format!(
            "unit {} does not match {}",
            unit_text(&sv.unit),
            unit_text(&dv.unit)
        ));
    }
    Ok((s, d, sv, dv))
}

/// The SSD's parameter bindings of each component, checked against its FMU. The bindings of a
/// replaced FMU apply where it has those parameters; the others are skipped with a warning.
fn bind_parameters(
    system: &System,
    fmus: &[Fmu],
    problems: &mut Vec<String>,
) -> Vec<Vec<(String, Value)>> {
    let mut parameters = Vec::new();
    for (c, fmu) in system.components.iter().zip(fmus) {
        let keep = applicable_bindings(c, fmu);
        for (name, value) in &keep {
            if let Err(e) = check_parameter(fmu, name, value) {
                problems.push(format!("component {}: parameter binding: {e}", c.name));
            }
        }
        parameters.push(keep);
    }
    parameters
}

/// The bindings of `c` that apply to `fmu`: all of them, unless the FMU replaces the SSD's.
fn applicable_bindings(c: &Component, fmu: &Fmu) -> Vec<(String, Value)> {
    let (keep, skip): (Vec<_>, Vec<_>) = c
        .parameters
        .iter()
        .cloned()
        .partition(|(n, _)| !c.replaced || fmu.var(n).is_some());
    if !skip.is_empty() {
        let names: Vec<&str> = skip.iter().map(|(n, _)| n.as_str()).collect();
        log::warn!(target: "crashsim", "component {}: the replacement FMU has no parameter {}: binding skipped", c.name, names.join(", "));
    }
    keep
}

/// A number as a message shows it: an integer without a fraction, else the shortest text that
/// reads back to the same `f64` (`1e-300`, not 300 digits).
fn number(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x}")
    } else {
        format!("{x:?}")
    }
}

/// Checks that `name` is a parameter (or input) of `fmu` of the type of `value`, within the
/// variable's `min` and `max`.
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
    let x = match value {
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        Value::Boolean(_) => return Ok(()),
    };
    let (lo, hi) = (
        v.min.unwrap_or(f64::NEG_INFINITY),
        v.max.unwrap_or(f64::INFINITY),
    );
    if !(x.is_finite() && x >= lo && x <= hi) {
        return Err(Error::new(format!(
            "{name} = {} is outside its allowed range [{}, {}]{}",
            number(x),
            number(lo),
            number(hi),
            v.unit
                .as_deref()
                .map(|u| format!(" {u}"))
                .unwrap_or_default()
        )));
    }
    Ok(())
}
