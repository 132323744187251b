//! Loading FMUs: the modelDescription's variables and the binary; the calls on an instance are
//! in [`super::instance`].
//!
//! The `fmi` crate's importer unzips the FMU, parses its modelDescription and loads the binary
//! (`fmi-sys` bindings).

use crate::Error;
use fmi::fmi2::binding as b;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Ty {
    pub fn name(self) -> &'static str {
        match self {
            Ty::Real => "Real",
            Ty::Integer => "Integer",
            Ty::Boolean => "Boolean",
            Ty::String => "String",
            Ty::Enumeration => "Enumeration",
        }
    }
}

/// What the master needs to know of one variable.
#[derive(Clone, Debug)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    /// `parameter`, `input`, `output`, ...
    pub causality: String,
    pub ty: Ty,
    pub unit: Option<String>,
    /// The `min` and `max` of a Real or Integer variable, if the modelDescription gives them.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// A loaded FMU: its description and its binary.
pub struct Fmu {
    pub path: PathBuf,
    pub model_identifier: String,
    pub guid: String,
    pub can_interpolate_inputs: bool,
    /// `canGetAndSetFMUstate`, and the binary exports the three FMU-state calls.
    pub can_get_and_set_fmu_state: bool,
    pub vars: Vec<VarInfo>,
    by_name: HashMap<String, usize>,
    pub(super) binding: b::Fmi2Binding,
    pub(super) resource_uri: CString,
    // Keeps the unzipped folder alive as long as the binary is loaded.
    _import: Fmi2Import,
}

fn causality_name(c: &fmi::fmi2::schema::Causality) -> String {
    let s = format!("{c:?}");
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i == 0 {
            out.extend(ch.to_lowercase());
        } else {
            out.push(ch);
        }
    }
    out
}

/// The unit, `min` and `max` of a variable's type element.
#[derive(Default)]
struct TypeAttrs {
    unit: Option<String>,
    min: Option<f64>,
    max: Option<f64>,
}

/// Units, ranges and `canInterpolateInputs` are read from the modelDescription directly: the
/// `fmi` crate's schema does not expose a Real's `unit` attribute.
fn read_units(xml: &str) -> Result<(HashMap<String, TypeAttrs>, bool), String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let mut units = HashMap::new();
    for sv in doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        let Some(name) = sv.attribute("name") else {
            continue;
        };
        if let Some(t) = sv
            .children()
            .find(|c| c.has_tag_name("Real") || c.has_tag_name("Integer"))
        {
            let num = |a: &str| t.attribute(a).and_then(|x| x.trim().parse::<f64>().ok());
            units.insert(
                name.to_string(),
                TypeAttrs {
                    unit: t
                        .has_tag_name("Real")
                        .then(|| t.attribute("unit").map(str::to_string))
                        .flatten(),
                    min: num("min"),
                    max: num("max"),
                },
            );
        }
    }
    let interp = doc
        .descendants()
        .find(|n| n.has_tag_name("CoSimulation"))
        .and_then(|n| n.attribute("canInterpolateInputs"))
        .is_some_and(|v| v == "true");
    Ok((units, interp))
}

impl Fmu {
    /// Loads an FMU file. Every failure names the file and what is wrong with it.
    pub fn load(path: &Path) -> Result<Fmu, Error> {
        let ctx = |what: &str| format!("FMU {}: {what}", path.display());
        if !path.is_file() {
            return Err(Error::new(ctx("no such file")));
        }
        let dir = tempfile::Builder::new()
            .prefix("crashsim-fmu")
            .tempdir()
            .map_err(|e| Error::new(ctx(&format!("no temporary folder ({e})"))))?;
        super::ssd::extract_archive(path, dir.path(), &super::ssd::Limits::default())
            .map_err(|e| Error::new(ctx(&format!("cannot import ({e})"))))?;
        let xml_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| Error::new(ctx(&format!("modelDescription.xml: {e}"))))?;
        let import = Fmi2Import::new(dir, &xml)
            .map_err(|e| Error::new(ctx(&format!("cannot import ({e})"))))?;
        let md = import.model_description();
        let cs = md
            .co_simulation
            .as_ref()
            .ok_or_else(|| Error::new(ctx("it does not support Co-Simulation")))?;
        let (mut units, can_interpolate_inputs) = read_units(&xml)
            .map_err(|e| Error::new(ctx(&format!("modelDescription.xml does not parse: {e}"))))?;
        let vars = variables(md, &mut units);
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let binding = import.binding(&cs.model_identifier).map_err(|e| {
            Error::new(ctx(&format!(
                "cannot load the binary for {} ({e})",
                cs.model_identifier
            )))
        })?;
        for (name, ok) in [
            ("fmi2Instantiate", binding.fmi2Instantiate.is_ok()),
            ("fmi2DoStep", binding.fmi2DoStep.is_ok()),
            ("fmi2SetReal", binding.fmi2SetReal.is_ok()),
            ("fmi2GetReal", binding.fmi2GetReal.is_ok()),
            ("fmi2FreeInstance", binding.fmi2FreeInstance.is_ok()),
        ] {
            if !ok {
                return Err(Error::new(ctx(&format!(
                    "the binary does not export {name}"
                ))));
            }
        }
        let can_get_and_set_fmu_state = cs.can_get_and_set_fmu_state == Some(true)
            && binding.fmi2GetFMUstate.is_ok()
            && binding.fmi2SetFMUstate.is_ok()
            && binding.fmi2FreeFMUstate.is_ok();
        let resource_uri =
            CString::new(import.canonical_resource_path_string()).unwrap_or_default();
        Ok(Fmu {
            path: path.to_path_buf(),
            model_identifier: cs.model_identifier.clone(),
            guid: md.guid.clone(),
            can_interpolate_inputs,
            can_get_and_set_fmu_state,
            vars,
            by_name,
            binding,
            resource_uri,
            _import: import,
        })
    }

    /// A variable by name.
    pub fn var(&self, name: &str) -> Option<&VarInfo> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }
}

/// The variables of a modelDescription, with the units and ranges [`read_units`] found.
fn variables(
    md: &fmi::fmi2::schema::Fmi2ModelDescription,
    units: &mut HashMap<String, TypeAttrs>,
) -> Vec<VarInfo> {
    let mut vars = Vec::new();
    for v in &md.model_variables.variables {
        use fmi::fmi2::schema::ScalarVariableElement as E;
        let ty = match v.elem {
            E::Real(_) => Ty::Real,
            E::Integer(_) => Ty::Integer,
            E::Boolean(_) => Ty::Boolean,
            E::String => Ty::String,
            E::Enumeration => Ty::Enumeration,
        };
        let attrs = units.remove(&v.name).unwrap_or_default();
        vars.push(VarInfo {
            name: v.name.clone(),
            vr: v.value_reference,
            causality: causality_name(&v.causality),
            ty,
            unit: attrs.unit,
            min: attrs.min,
            max: attrs.max,
        });
    }
    vars
}
