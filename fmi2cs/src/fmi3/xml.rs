//! The FMI 3.0 modelDescription.xml, generated from the same variable table and [`ModelInfo`]
//! as the FMI 2.0 one ([`crate::xml`]): the same variables with the same names and value
//! references, plus the independent variable `time` ([`super::TIME`]).
//!
//! Element order follows the FMI 3.0 schema: CoSimulation, UnitDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure. The instantiationToken is a hash of the
//! rest of the document, so it changes exactly when anything in this edition's interface does
//! (and differs from the FMI 2.0 GUID).

use super::{input_derivatives, InputDerivative, TIME};
use crate::vars::{Causality, Initial, VarType, Variable};
use crate::xml::{
    cached_hash, default_experiment, escape, hash_guid, log_categories, num, unit_definitions,
    HashSlots,
};
use crate::{Model, ModelInfo};
use std::fmt::Write;
use std::sync::OnceLock;

/// The whole document (`token` empty while the token is computed).
fn body(info: &ModelInfo, vars: &[Variable], ders: &[InputDerivative], token: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{token}" description="{}" author="{}" version="{}" license="MIT OR Apache-2.0" generationTool="fmi2cs {}" variableNamingConvention="flat">"#,
        escape(info.model_name),
        escape(info.description),
        escape(info.author),
        escape(info.version),
        env!("CARGO_PKG_VERSION"),
    );
    co_simulation(&mut x, info, vars);
    let mut all: Vec<Variable> = vars.to_vec();
    all.push(TIME);
    all.extend(ders.iter().map(|d| d.var));
    unit_definitions(&mut x, &all);
    type_definitions(&mut x, &all);
    log_categories(&mut x);
    default_experiment(&mut x, info);
    let _ = writeln!(x, "  <ModelVariables>");
    variable(&mut x, vars.len(), &TIME, None);
    for (vr, v) in vars.iter().enumerate() {
        variable(&mut x, vr, v, None);
    }
    for (k, d) in ders.iter().enumerate() {
        variable(&mut x, vars.len() + 1 + k, &d.var, Some(d.of));
    }
    let _ = writeln!(x, "  </ModelVariables>");
    model_structure(&mut x, vars);
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// The `CoSimulation` capabilities: what the layer does for every model (FMU states, variable
/// steps, many instances) and what it has not (events, clocks, early return, intermediate
/// update, derivatives).
fn co_simulation(x: &mut String, info: &ModelInfo, vars: &[Variable]) {
    let fixed = info
        .fixed_internal_step
        .map(|name| {
            let v = vars.iter().find(|v| v.name == name);
            let step = v.and_then(|v| v.start).unwrap_or_else(|| {
                panic!("fixed_internal_step names {name}, which is no variable with a start value")
            });
            format!(r#" fixedInternalStepSize="{}""#, num(step))
        })
        .unwrap_or_default();
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true"{fixed} maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>"#,
        escape(info.model_identifier),
    );
}

/// The FMI 3.0 element of a type: `Float64`, `Int32` or `Boolean`.
fn element(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

/// `TypeDefinitions`: one `Float64Type` per unit, named after it, which the variables in that
/// unit declare (`declaredType`) instead of a `unit` attribute of their own. Both are FMI 3.0;
/// this is how the Reference FMUs give units, and some importers (rust-fmi's `fmi-sim` 0.7)
/// read no `unit` on a variable element.
fn type_definitions(x: &mut String, vars: &[Variable]) {
    let mut used: Vec<&str> = vars
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .filter_map(|v| v.unit)
        .collect();
    used.sort_unstable();
    used.dedup();
    if used.is_empty() {
        return;
    }
    let _ = writeln!(x, "  <TypeDefinitions>");
    for u in used {
        let _ = writeln!(x, r#"    <Float64Type name="{0}" unit="{0}"/>"#, escape(u));
    }
    let _ = writeln!(x, "  </TypeDefinitions>");
}

/// One variable element (after a comment with its value reference): name, value reference,
/// description, causality, variability, initial, its unit's type (`declaredType`), range (not
/// for Booleans), start, and `derivative` (the value reference it is the derivative of) for a
/// `der(u)` input.
fn variable(x: &mut String, vr: usize, v: &Variable, derivative_of: Option<crate::ValueRef>) {
    let _ = write!(
        x,
        r#"    <{} name="{}" valueReference="{vr}" description="{}" causality="{}" variability="{}""#,
        element(v.ty),
        escape(v.name),
        escape(v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(i) = v.initial {
        let _ = write!(x, r#" initial="{}""#, i.as_str());
    }
    if let (VarType::Real, Some(u)) = (v.ty, v.unit) {
        let _ = write!(x, r#" declaredType="{}""#, escape(u));
    }
    if v.ty != VarType::Boolean {
        if let Some(m) = v.min {
            let _ = write!(x, r#" min="{}""#, num(m));
        }
        if let Some(m) = v.max {
            let _ = write!(x, r#" max="{}""#, num(m));
        }
    }
    if let Some(s) = v.start {
        let s = match v.ty {
            VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
            _ => num(s),
        };
        let _ = write!(x, r#" start="{s}""#);
    }
    if let Some(of) = derivative_of {
        let _ = write!(x, r#" derivative="{of}""#);
    }
    let _ = writeln!(x, "/>");
}

/// `ModelStructure`: every output, then the initial unknowns (outputs with initial calculated or
/// approx, and calculated parameters), by value reference.
fn model_structure(x: &mut String, vars: &[Variable]) {
    let _ = writeln!(x, "  <ModelStructure>");
    for (vr, v) in vars.iter().enumerate() {
        if v.causality == Causality::Output {
            let _ = writeln!(x, r#"    <Output valueReference="{vr}"/>"#);
        }
    }
    for (vr, v) in vars.iter().enumerate() {
        let initial_unknown = (v.causality == Causality::Output
            && v.initial != Some(Initial::Exact))
            || v.causality == Causality::CalculatedParameter;
        if initial_unknown {
            let _ = writeln!(x, r#"    <InitialUnknown valueReference="{vr}"/>"#);
        }
    }
    let _ = writeln!(x, "  </ModelStructure>");
}

/// The instantiationToken of a model, cached as the GUID is ([`crate::xml::guid_of`]).
pub fn token_of<M: Model>() -> &'static str {
    static SLOTS: HashSlots = [const { OnceLock::new() }; 16];
    let info = M::info();
    cached_hash(&SLOTS, info.model_identifier, || {
        hash_guid(&body(info, M::variables(), input_derivatives::<M>(), ""))
    })
}

/// The complete FMI 3.0 modelDescription.xml of a model.
pub fn model_description<M: Model>() -> String {
    body(
        M::info(),
        M::variables(),
        input_derivatives::<M>(),
        token_of::<M>(),
    )
}

/// Checks a table for what the FMI 3.0 edition needs on top of [`crate::xml::check_table`]:
/// no variable named `time` (the edition's independent variable) and no independent variable
/// of its own.
pub fn check_table(vars: &[Variable]) -> Result<(), String> {
    crate::xml::check_table(vars)?;
    for v in vars {
        if v.name == TIME.name {
            return Err(format!(
                "a variable is named {}, the name of the FMI 3.0 edition's independent variable",
                TIME.name
            ));
        }
        if v.causality == Causality::Independent {
            return Err(format!(
                "{}: the FMI 3.0 edition declares the one independent variable (time) itself",
                v.name
            ));
        }
    }
    Ok(())
}
