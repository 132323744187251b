//! The plan of a run: the system's FMUs loaded and checked against its connections and
//! parameter bindings, before any FMU is instantiated.
//!
//! [`Plan::new`] goes in steps: load every FMU (`load_fmus`), pick the outputs a run records
//! (`recorded_outputs`), check the SSD's connectors against the FMUs (`check_connectors`),
//! check each connection and turn it into a [`Link`] (`link_connections`), and check the
//! parameter bindings (`bind_parameters`, in [`super::checks`]). Every problem is collected, so one error lists
//! them all.

use super::checks::{bind_parameters, check_connectors, check_parameter, link_connections};
use super::checks::{load_fmus, recorded_outputs};
use super::fmu::{Fmu, Ty, VarInfo};
use super::ssd::{System, Value};
use crate::Error;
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
        for (i, name) in self.names.iter().enumerate() {
            if let Err(e) = super::unit::Units::make(&mut super::unit::Fmus, self, i) {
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
