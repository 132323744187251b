//! The checks of a plan: every FMU loaded, the SSD's connectors, connections and parameter
//! bindings against them.

use super::fmu::{Fmu, Ty, VarInfo};
use super::plan::Link;
use super::ssd::{Component, Connection, System, Value};
use crate::Error;
use std::collections::HashMap;

fn unit_text(u: &Option<String>) -> &str {
    u.as_deref().unwrap_or("1")
}

/// Loads the FMU of every component, in system order.
pub(super) fn load_fmus(system: &System) -> Result<Vec<Fmu>, Error> {
    system
        .components
        .iter()
        .map(|c| Fmu::load(&c.fmu).map_err(|e| Error::new(format!("component {}: {e}", c.name))))
        .collect()
}

/// The outputs of an FMU that a run records: every Real, Integer and Boolean output.
pub(super) fn recorded_outputs(fmu: &Fmu) -> Vec<VarInfo> {
    fmu.vars
        .iter()
        .filter(|v| v.causality == "output" && matches!(v.ty, Ty::Real | Ty::Integer | Ty::Boolean))
        .cloned()
        .collect()
}

/// Connectors declared in the SSD must exist in the FMU with that causality. For an FMU the
/// user put in place of the SSD's (a third-party controller), only the connectors the
/// connections use must exist: the others describe the FMU it replaces.
pub(super) fn check_connectors(system: &System, fmus: &[Fmu], problems: &mut Vec<String>) {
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
pub(super) fn link_connections(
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
pub(super) fn bind_parameters(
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
pub(super) fn check_parameter(fmu: &Fmu, name: &str, value: &Value) -> Result<(), Error> {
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
