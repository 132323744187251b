//! Loading FMUs: the modelDescription's variables and the binary; the calls on an instance are
//! in [`super::instance`].
//!
//! The `fmi` crate's importer unzips the FMU, parses its modelDescription and loads the binary
//! (`fmi-sys` bindings).

use super::md::{ModelDescription, Var};
use crate::Error;
use fmi::fmi2::binding as b;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// A loaded FMU: its description and its binary.
pub struct Fmu {
    pub path: PathBuf,
    pub model_identifier: String,
    pub guid: String,
    pub can_interpolate_inputs: bool,
    /// `canGetAndSetFMUstate`, and the binary exports the three FMU-state calls.
    pub can_get_and_set_fmu_state: bool,
    pub vars: Vec<Var>,
    by_name: HashMap<String, usize>,
    pub(super) binding: b::Fmi2Binding,
    pub(super) resource_uri: CString,
    // Keeps the unzipped folder alive as long as the binary is loaded.
    _import: Fmi2Import,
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
        let md = ModelDescription::parse(&xml)
            .map_err(|e| Error::new(ctx(&format!("modelDescription.xml: {e}"))))?;
        let import = Fmi2Import::new(dir, &xml)
            .map_err(|e| Error::new(ctx(&format!("cannot import ({e})"))))?;
        let vars = md.vars;
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let binding = import.binding(&md.model_identifier).map_err(|e| {
            Error::new(ctx(&format!(
                "cannot load the binary for {} ({e})",
                md.model_identifier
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
        let can_get_and_set_fmu_state = md.can_get_and_set_fmu_state
            && binding.fmi2GetFMUstate.is_ok()
            && binding.fmi2SetFMUstate.is_ok()
            && binding.fmi2FreeFMUstate.is_ok();
        let resource_uri =
            CString::new(import.canonical_resource_path_string()).unwrap_or_default();
        Ok(Fmu {
            path: path.to_path_buf(),
            model_identifier: md.model_identifier,
            guid: md.guid,
            can_interpolate_inputs: md.can_interpolate_inputs,
            can_get_and_set_fmu_state,
            vars,
            by_name,
            binding,
            resource_uri,
            _import: import,
        })
    }

    /// A variable by name.
    pub fn var(&self, name: &str) -> Option<&Var> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }
}
