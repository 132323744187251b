//! Loading FMUs: the modelDescription's variables and the binary; the calls on an instance are
//! in [`super::instance`].
//!
//! The FMU is extracted within bounds ([`super::ssd::extract_archive`]), its modelDescription
//! read by [`super::md`], and its binary for this platform loaded with rust-fmi's bindings
//! (`fmi-sys`).

use super::md::{ModelDescription, Var};
use crate::Error;
use fmi_sys::fmi2 as b;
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
    // Keeps the unzipped folder alive as long as the binary is loaded (declared after the
    // binding, so dropped after it).
    _dir: tempfile::TempDir,
}

/// The FMI 2.0 platform folder of the binaries this build of the master can load (section 2.4
/// of the standard), and the binary's file suffix.
fn platform() -> Result<(&'static str, &'static str), String> {
    use std::env::consts::{ARCH, DLL_SUFFIX, OS};
    let folder = match (OS, ARCH) {
        ("linux", "x86_64") => "linux64",
        ("linux", "x86") => "linux32",
        ("windows", "x86_64") => "win64",
        ("windows", "x86") => "win32",
        ("macos", "x86_64") => "darwin64",
        _ => {
            return Err(format!(
                "FMI 2.0 names no binaries folder for {OS} on {ARCH}"
            ))
        }
    };
    Ok((folder, DLL_SUFFIX))
}

/// A `file:` URI of an absolute path (RFC 8089), with every byte but RFC 3986's unreserved
/// characters, `/` and `:` percent-encoded, as FMI 2.0 asks for `fmuResourceLocation`.
pub(super) fn file_uri(path: &Path) -> String {
    let text = path.to_string_lossy().replace('\\', "/");
    let mut out = String::from(if text.starts_with('/') {
        "file://"
    } else {
        "file:///"
    });
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/:".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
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
        let vars = md.vars;
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let (folder, suffix) = platform().map_err(|e| Error::new(ctx(&e)))?;
        let lib = dir
            .path()
            .join("binaries")
            .join(folder)
            .join(format!("{}{suffix}", md.model_identifier));
        if !lib.is_file() {
            return Err(Error::new(ctx(&format!(
                "it holds no binary for this platform (binaries/{folder}/{}{suffix})",
                md.model_identifier
            ))));
        }
        // SAFETY: loading a shared library runs its initializers; the FMU is the user's choice
        // of code to run, as with any FMI master.
        let binding = unsafe { b::Fmi2Binding::new(&lib) }.map_err(|e| {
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
        let resources = std::path::absolute(dir.path().join("resources"))
            .map_err(|e| Error::new(ctx(&format!("no absolute path of its resources ({e})"))))?;
        let resource_uri = CString::new(file_uri(&resources)).unwrap_or_default();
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
            _dir: dir,
        })
    }

    /// A variable by name.
    pub fn var(&self, name: &str) -> Option<&Var> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }
}

#[cfg(test)]
mod tests {
    use super::file_uri;
    use std::path::Path;

    #[test]
    fn resource_uris_encode_what_a_path_segment_may_not_hold() {
        let cases = [
            (
                "/tmp/crashsim-fmuAb1/resources",
                "file:///tmp/crashsim-fmuAb1/resources",
            ),
            ("/a b/#%?/é", "file:///a%20b/%23%25%3F/%C3%A9"),
            ("C:\\Users\\x y\\res", "file:///C:/Users/x%20y/res"),
        ];
        for (path, want) in cases {
            assert_eq!(file_uri(Path::new(path)), want, "{path}");
        }
    }
}
