//! The modelDescription.xml, generated from a model's variable table and [`ModelInfo`].
//!
//! Element order follows the FMI 2.0 schema: CoSimulation, UnitDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure. The GUID is a hash of the rest of the
//! document, so it changes exactly when anything in the interface changes.

use crate::instance::LOG_CATEGORIES;
use crate::vars::{Causality, Initial, VarType, Variable};
use crate::{Model, ModelInfo};
use std::fmt::Write;
use std::sync::OnceLock;

/// SI base-unit exponents (kg, m, s, rad) of every unit the project's FMUs may use.
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("kg", [1, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("m/s3", [0, 1, -3, 0]),
    ("s", [0, 0, 1, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
    ("rad/s3", [0, 0, -3, 1]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N.m/rad", [1, 2, -2, -1]),
    ("J", [1, 2, -2, 0]),
    ("W", [1, 2, -3, 0]),
];

/// Base-unit exponents of `unit`, if the layer knows it.
pub fn unit_exponents(unit: &str) -> Option<[i32; 4]> {
    UNITS.iter().find(|(n, _)| *n == unit).map(|(_, e)| *e)
}

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number as the XML writes it: the shortest text that reads back to the same `f64`.
pub fn num(v: f64) -> String {
    format!("{v:?}").trim_end_matches(".0").to_string()
}

/// The whole document, in the schema's element order (`guid` empty while the GUID is computed).
fn body(info: &ModelInfo, vars: &[Variable], guid: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    root_element(&mut x, info, guid);
    co_simulation(&mut x, info);
    unit_definitions(&mut x, vars);
    log_categories(&mut x);
    default_experiment(&mut x, info);
    model_variables(&mut x, vars);
    model_structure(&mut x, vars);
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// The opening `fmiModelDescription` tag.
fn root_element(x: &mut String, info: &ModelInfo, guid: &str) {
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" license="MIT OR Apache-2.0" generationTool="fmi2cs {}" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        escape(info.model_name),
        guid,
        escape(info.description),
        escape(info.author),
        escape(info.version),
        env!("CARGO_PKG_VERSION"),
    );
}

/// The `CoSimulation` capabilities of this layer.
fn co_simulation(x: &mut String, info: &ModelInfo) {
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="{}" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        escape(info.model_identifier),
        info.can_interpolate_inputs,
    );
}

/// `UnitDefinitions`: every unit the variables use, once, sorted, with its base-unit exponents
/// (nothing when no variable has a unit).
pub(crate) fn unit_definitions(x: &mut String, vars: &[Variable]) {
    let mut used: Vec<&str> = vars.iter().filter_map(|v| v.unit).collect();
    used.sort_unstable();
    used.dedup();
    if used.is_empty() {
        return;
    }
    let _ = writeln!(x, "  <UnitDefinitions>");
    for u in used {
        let e = unit_exponents(u)
            .unwrap_or_else(|| panic!("unit \"{u}\" is not in fmi2cs::xml::UNITS"));
        let mut attrs = String::new();
        for (name, exp) in ["kg", "m", "s", "rad"].iter().zip(e) {
            if exp != 0 {
                let _ = write!(attrs, r#" {name}="{exp}""#);
            }
        }
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#,
            escape(u)
        );
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
}

/// `LogCategories`: the layer's [`LOG_CATEGORIES`].
pub(crate) fn log_categories(x: &mut String) {
    let _ = writeln!(x, "  <LogCategories>");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(desc)
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
}

/// `DefaultExperiment`: start, stop and communication step.
pub(crate) fn default_experiment(x: &mut String, info: &ModelInfo) {
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        num(info.default_start),
        num(info.default_stop),
        num(info.default_step)
    );
}

/// `ModelVariables`: one `ScalarVariable` per table entry, in value-reference order.
fn model_variables(x: &mut String, vars: &[Variable]) {
    let _ = writeln!(x, "  <ModelVariables>");
    for (vr, v) in vars.iter().enumerate() {
        scalar_variable(x, vr, v);
    }
    let _ = writeln!(x, "  </ModelVariables>");
}

/// One `ScalarVariable` (preceded by a comment with its 1-based index, which `ModelStructure`
/// refers to) and its type element: unit, range (not for Booleans) and start value.
fn scalar_variable(x: &mut String, vr: usize, v: &Variable) {
    let _ = write!(
        x,
        r#"    <!-- index {} -->
    <ScalarVariable name="{}" valueReference="{vr}" description="{}" causality="{}" variability="{}""#,
        vr + 1,
        escape(v.name),
        escape(v.description),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(i) = v.initial {
        let _ = write!(x, r#" initial="{}""#, i.as_str());
    }
    let _ = write!(x, ">\n      <{}", v.ty.as_str());
    if let Some(u) = v.unit {
        let _ = write!(x, r#" unit="{}""#, escape(u));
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
    let _ = writeln!(x, "/>\n    </ScalarVariable>");
}

/// `ModelStructure`: the outputs, and the initial unknowns (outputs with initial calculated or
/// approx, and calculated parameters).
fn model_structure(x: &mut String, vars: &[Variable]) {
    let _ = writeln!(x, "  <ModelStructure>");
    unknowns(x, "Outputs", vars, |v| v.causality == Causality::Output);
    unknowns(x, "InitialUnknowns", vars, |v| {
        (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
            || v.causality == Causality::CalculatedParameter
    });
    let _ = writeln!(x, "  </ModelStructure>");
}

/// A `ModelStructure` list (`Outputs`, `InitialUnknowns`) of the variables that are `member`,
/// by 1-based index; nothing when there are none.
fn unknowns(x: &mut String, list: &str, vars: &[Variable], member: impl Fn(&Variable) -> bool) {
    let indices: Vec<usize> = (0..vars.len()).filter(|&i| member(&vars[i])).collect();
    if indices.is_empty() {
        return;
    }
    let _ = writeln!(x, "    <{list}>");
    for i in &indices {
        let _ = writeln!(x, r#"      <Unknown index="{}"/>"#, i + 1);
    }
    let _ = writeln!(x, "    </{list}>");
}

/// 128-bit FNV-1a of a text, as 32 hex digits.
pub fn fnv128(text: &str) -> String {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for b in text.bytes() {
        h ^= b as u128;
        h = h.wrapping_mul(0x0000000001000000000000000000013B);
    }
    format!("{h:032x}")
}

/// 128-bit FNV-1a, written as a GUID.
pub(crate) fn hash_guid(text: &str) -> String {
    let s = fnv128(text);
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &s[0..8],
        &s[8..12],
        &s[12..16],
        &s[16..20],
        &s[20..32]
    )
}

/// The GUID of a model: a hash of its modelDescription without the GUID.
///
/// Cached in static slots that hold the text inline, not on the heap: a cache reachable only from
/// the shared library's statics would be reported as a definite leak once a master unloads the
/// FMU (dlclose), since nothing could free it.
pub fn guid_of<M: Model>() -> &'static str {
    static SLOTS: HashSlots = [const { OnceLock::new() }; 16];
    let info = M::info();
    cached_hash(&SLOTS, info.model_identifier, || {
        hash_guid(&body(info, M::variables(), ""))
    })
}

const GUID_LEN: usize = 38; // "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}"

/// Static slots for one hash per model of a binary (see [`guid_of`]).
pub(crate) type HashSlots = [OnceLock<(&'static str, [u8; GUID_LEN])>; 16];

/// The hash of model `id` in `slots`, computed by `compute` (a GUID-shaped text) on first use.
pub(crate) fn cached_hash(
    slots: &'static HashSlots,
    id: &'static str,
    compute: impl Fn() -> String,
) -> &'static str {
    for slot in slots {
        let (slot_id, text) = slot.get_or_init(|| {
            let g = compute();
            let mut text = [0u8; GUID_LEN];
            text.copy_from_slice(g.as_bytes());
            (id, text)
        });
        if *slot_id == id {
            return std::str::from_utf8(text).expect("a GUID is ASCII");
        }
    }
    panic!("more than {} models in one binary", slots.len())
}

/// The complete modelDescription.xml of a model.
pub fn model_description<M: Model>() -> String {
    body(M::info(), M::variables(), guid_of::<M>())
}

/// Checks a table for mistakes the XML schema or a master would trip over: duplicate names,
/// unknown units, start values outside their range, causality/variability/initial combinations
/// the standard forbids. Every model crate calls this in a test.
pub fn check_table(vars: &[Variable]) -> Result<(), String> {
    use crate::vars::Variability::*;
    let mut names = std::collections::HashSet::new();
    for v in vars {
        if !names.insert(v.name) {
            return Err(format!("duplicate variable name {}", v.name));
        }
        if let Some(u) = v.unit {
            if unit_exponents(u).is_none() {
                return Err(format!(
                    "{}: unit {u} is not declared in fmi2cs::xml::UNITS",
                    v.name
                ));
            }
        }
        if v.description.is_empty() {
            return Err(format!("{}: no description", v.name));
        }
        if let Some(s) = v.start {
            v.check_range(s).map_err(|e| format!("start value: {e}"))?;
        }
        match (v.causality, v.variability) {
            (Causality::Parameter, Fixed | Tunable) => {}
            (Causality::Parameter, _) => {
                return Err(format!("{}: a parameter must be fixed or tunable", v.name))
            }
            (Causality::Input, Constant | Fixed | Tunable) => {
                return Err(format!(
                    "{}: an input must be discrete or continuous",
                    v.name
                ))
            }
            (_, Constant)
                if v.causality != Causality::Output && v.causality != Causality::Local =>
            {
                return Err(format!(
                    "{}: only outputs and locals may be constant",
                    v.name
                ))
            }
            _ => {}
        }
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input)
            || v.variability == Constant;
        if needs_start && v.start.is_none() {
            return Err(format!("{}: needs a start value", v.name));
        }
        if v.initial == Some(Initial::Calculated) && v.start.is_some() {
            return Err(format!(
                "{}: initial=\"calculated\" must not have a start value",
                v.name
            ));
        }
        if v.ty == VarType::Boolean && v.unit.is_some() {
            return Err(format!("{}: a Boolean has no unit", v.name));
        }
    }
    Ok(())
}
