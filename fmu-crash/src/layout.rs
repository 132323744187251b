//! crash.fmu's variables, from the study's components (`study_ssp::study_components`: names,
//! variable tables and the SSD's bindings) plus the system parameters.
//!
//! Value-reference order: the system parameters ([`SYSTEM`]), then every component's outputs
//! (components in SSD order, outputs in the component's order), then every component's
//! parameters. A component variable keeps its type, unit, range, variability and description;
//! its name is `<component>.<name>`; a parameter's start is the SSD's binding where it has one.

use fmi2cs::declare::{declare_scalar, ScalarDecl};
use fmi2cs::{Causality, VarType, Variable};
use std::sync::OnceLock;

/// Value references of the system parameters.
pub const COMMUNICATION_STEP: usize = 0;
pub const SEARCH_INITIAL_SPEED: usize = 1;
pub const IMPACT_SPEED: usize = 2;
pub const PRECRASH_TIME: usize = 3;

/// One system parameter: name, type, start, range, unit, description.
type SystemParam = (
    &'static str,
    VarType,
    f64,
    Option<(f64, f64)>,
    &'static str,
    &'static str,
);

/// The system parameters, in value-reference order.
pub const SYSTEM: [SystemParam; 4] = [
    (
        "communication_step",
        VarType::Real,
        1e-3,
        Some((crashsim::study::scenario::STEP_RANGE.0, crashsim::study::scenario::STEP_RANGE.1)),
        "s",
        "Communication step of the inner co-simulation (crashsim's algorithm), whatever step the outer master takes",
    ),
    (
        "search_initial_speed",
        VarType::Boolean,
        0.0,
        None,
        "",
        "At fmi2ExitInitializationMode, find vehicle.v0 and vehicle.barrier_distance as the study does: the car meets the barrier at impact_speed after precrash_time of control (they then read back the resolved values)",
    ),
    (
        "impact_speed",
        VarType::Real,
        55.0 / 3.6,
        Some((0.1, 100.0)),
        "m/s",
        "Speed at first contact with the barrier, for search_initial_speed",
    ),
    (
        "precrash_time",
        VarType::Real,
        1.5,
        Some((0.0, 10.0)),
        "s",
        "Time of control before the impact, for search_initial_speed (a whole number of communication steps)",
    ),
];

/// A component variable of crash.fmu.
#[derive(Clone, Debug)]
pub struct Inner {
    /// crash.fmu's value reference.
    pub vr: usize,
    /// Index of the component (SSD order).
    pub component: usize,
    /// The component's name.
    pub component_name: &'static str,
    /// The variable's name in the component.
    pub name: &'static str,
    pub ty: VarType,
    /// crash.fmu's start value (parameters).
    pub start: f64,
}

/// The variables and where each comes from.
pub struct Layout {
    pub table: Vec<Variable>,
    pub outputs: Vec<Inner>,
    pub parameters: Vec<Inner>,
    /// Component names, SSD order.
    pub components: Vec<&'static str>,
    /// Each component's model identifier (the FMU crash.fmu was built with).
    pub model_identifiers: Vec<&'static str>,
    /// Each component's variable names and causalities (the interface it was built with).
    pub interfaces: Vec<Vec<(&'static str, Causality)>>,
}

impl Layout {
    /// The parameter `<component>.<name>`.
    pub fn parameter(&self, component: &str, name: &str) -> Option<&Inner> {
        self.parameters
            .iter()
            .find(|p| p.component_name == component && p.name == name)
    }
}

fn build() -> Layout {
    let components = study_ssp::study_components();
    let mut table = Vec::new();
    for (name, ty, start, range, unit, description) in SYSTEM {
        declare_scalar(
            &mut table,
            ScalarDecl {
                ty,
                causality: Causality::Parameter,
                variability: None,
                name,
                index: None,
                prefix: "",
                start: Some(start),
                min: range.map(|r| r.0),
                max: range.map(|r| r.1),
                unit,
                description,
                context: "",
            },
        );
    }
    let mut outputs = Vec::new();
    let mut parameters = Vec::new();
    for causality in [Causality::Output, Causality::Parameter] {
        for (ci, c) in components.iter().enumerate() {
            let prefix = format!("{}.", c.name);
            for v in c.variables.iter().filter(|v| v.causality == causality) {
                let bound = c
                    .parameters
                    .iter()
                    .find(|(n, _)| *n == v.name)
                    .map(|(_, x)| *x);
                let start = bound.or(v.start);
                let inner = Inner {
                    vr: table.len(),
                    component: ci,
                    component_name: c.name,
                    name: v.name,
                    ty: v.ty,
                    start: start.unwrap_or(0.0),
                };
                declare_scalar(
                    &mut table,
                    ScalarDecl {
                        ty: v.ty,
                        causality,
                        variability: Some(v.variability),
                        name: v.name,
                        index: None,
                        prefix: &prefix,
                        start,
                        min: v.min,
                        max: v.max,
                        unit: v.unit.unwrap_or(""),
                        description: v.description,
                        context: "",
                    },
                );
                if causality == Causality::Output {
                    outputs.push(inner);
                } else {
                    parameters.push(inner);
                }
            }
        }
    }
    Layout {
        table,
        outputs,
        parameters,
        components: components.iter().map(|c| c.name).collect(),
        model_identifiers: components.iter().map(|c| c.model_identifier).collect(),
        interfaces: components
            .iter()
            .map(|c| c.variables.iter().map(|v| (v.name, v.causality)).collect())
            .collect(),
    }
}

/// The layout, built once.
pub fn layout() -> &'static Layout {
    static L: OnceLock<Layout> = OnceLock::new();
    L.get_or_init(build)
}

/// The variable table (value reference = position).
pub fn table() -> &'static [Variable] {
    &layout().table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_component_parameter_and_output_is_named_component_dot_name() {
        let l = layout();
        fmi2cs::xml::check_table(&l.table).unwrap();
        for name in [
            "vehicle.mu_peak",
            "controller.case",
            "vehicle.v0",
            "occupant.m1",
        ] {
            let v = l.table.iter().find(|v| v.name == name).unwrap();
            assert_eq!(v.causality, Causality::Parameter, "{name}");
        }
        for name in [
            "vehicle.x",
            "occupant.head_displacement",
            "controller.brake_applied_front",
        ] {
            let v = l.table.iter().find(|v| v.name == name).unwrap();
            assert_eq!(v.causality, Causality::Output, "{name}");
        }
        // The SSD's bindings are the starts.
        let p = l.parameter("vehicle", "internal_step").unwrap();
        assert_eq!(p.start, 1e-5);
        assert_eq!(l.table[SEARCH_INITIAL_SPEED].name, "search_initial_speed");
        assert!(l.table.iter().all(|v| v.causality != Causality::Input));
    }
}
