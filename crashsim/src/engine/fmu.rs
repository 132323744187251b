//! Loading FMUs, FMI 2.0 or 3.0: the modelDescription's variables and the binary; the calls on
//! an instance are in [`super::instance`] (FMI 2.0) and [`super::instance3`] (FMI 3.0).
//!
//! The FMU is extracted within bounds ([`super::ssd::extract_archive`]), its modelDescription
//! read by [`super::md`], and its binary for this platform loaded with rust-fmi's bindings
//! (`fmi-sys`).

use super::md::{FmiVersion, ModelDescription, Var};
use crate::Error;
use fmi_sys::{fmi2, fmi3};
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// The loaded binary of an FMU, with the functions of its FMI version.
pub enum Binding {
    Fmi2(Box<fmi2::Fmi2Binding>),
    Fmi3(Box<fmi3::Fmi3Binding>),
}

/// A loaded FMU: its description and its binary.
pub struct Fmu {
    pub path: PathBuf,
    pub fmi_version: FmiVersion,
    pub model_identifier: String,
    pub guid: String,
    /// FMI 2.0's `canInterpolateInputs`; for FMI 3.0, whether it has `der(u)` inputs.
    pub can_interpolate_inputs: bool,
    /// FMI 3.0: the value reference of each input's `der(u)` input, by the input's.
    pub input_derivatives: HashMap<u32, u32>,
    /// `canGetAndSetFMUstate`, and the binary exports the three FMU-state calls.
    pub can_get_and_set_fmu_state: bool,
    pub vars: Vec<Var>,
    by_name: HashMap<String, usize>,
    pub(super) binding: Binding,
    /// FMI 2.0's `fmuResourceLocation` (a `file:` URI) or FMI 3.0's `resourcePath` (the
    /// folder's absolute path with a trailing separator).
    pub(super) resource_uri: CString,
    // Keeps the unzipped folder alive as long as the binary is loaded (declared after the
    // binding, so dropped after it).
    _dir: tempfile::TempDir,
}

/// The platform folder of the binaries this build of the master can load (FMI 2.0 section 2.4,
/// FMI 3.0 section 2.5.1.1), and the binary's file suffix.
fn platform(version: FmiVersion) -> Result<(&'static str, &'static str), String> {
    use std::env::consts::{ARCH, DLL_SUFFIX, OS};
    let folder = match (version, OS, ARCH) {
        (FmiVersion::V2, "linux", "x86_64") => "linux64",
        (FmiVersion::V2, "linux", "x86") => "linux32",
        (FmiVersion::V2, "windows", "x86_64") => "win64",
        (FmiVersion::V2, "windows", "x86") => "win32",
        (FmiVersion::V2, "macos", "x86_64") => "darwin64",
        (FmiVersion::V3, "linux", "x86_64") => "x86_64-linux",
        (FmiVersion::V3, "linux", "aarch64") => "aarch64-linux",
        (FmiVersion::V3, "windows", "x86_64") => "x86_64-windows",
        (FmiVersion::V3, "macos", "x86_64") => "x86_64-darwin",
        (FmiVersion::V3, "macos", "aarch64") => "aarch64-darwin",
        _ => {
            return Err(format!(
                "FMI {} names no binaries folder for {OS} on {ARCH}",
                if version == FmiVersion::V2 {
                    "2.0"
                } else {
                    "3.0"
                }
            ))
        }
    };
    Ok((folder, DLL_SUFFIX))
}

/// A loaded binary: its functions, the first of the required ones it lacks, whether it has the
/// FMU-state calls, and the resources folder as its FMI version passes it.
struct Bound {
    binding: Binding,
    missing: Option<&'static str>,
    states: bool,
    resource_uri: String,
}

impl Bound {
    /// Loads the binary `lib` with the functions of FMI `version`.
    fn load(version: FmiVersion, lib: &Path, resources: PathBuf) -> Result<Bound, String> {
        let first_missing =
            |have: &[(&'static str, bool)]| have.iter().find(|(_, ok)| !ok).map(|(name, _)| *name);
        // SAFETY (both loads): loading a shared library runs its initializers; the FMU is the
        // user's choice of code to run, as with any FMI master.
        Ok(match version {
            FmiVersion::V2 => {
                let b = unsafe { fmi2::Fmi2Binding::new(lib) }.map_err(|e| e.to_string())?;
                Bound {
                    missing: first_missing(&[
                        ("fmi2Instantiate", b.fmi2Instantiate.is_ok()),
                        ("fmi2DoStep", b.fmi2DoStep.is_ok()),
                        ("fmi2SetReal", b.fmi2SetReal.is_ok()),
                        ("fmi2GetReal", b.fmi2GetReal.is_ok()),
                        ("fmi2FreeInstance", b.fmi2FreeInstance.is_ok()),
                    ]),
                    states: b.fmi2GetFMUstate.is_ok()
                        && b.fmi2SetFMUstate.is_ok()
                        && b.fmi2FreeFMUstate.is_ok(),
                    binding: Binding::Fmi2(Box::new(b)),
                    resource_uri: file_uri(&resources),
                }
            }
            FmiVersion::V3 => {
                let b = unsafe { fmi3::Fmi3Binding::new(lib) }.map_err(|e| e.to_string())?;
                let mut path = resources.into_os_string();
                path.push(std::path::MAIN_SEPARATOR_STR);
                Bound {
                    missing: first_missing(&[
                        (
                            "fmi3InstantiateCoSimulation",
                            b.fmi3InstantiateCoSimulation.is_ok(),
                        ),
                        (
                            "fmi3EnterInitializationMode",
                            b.fmi3EnterInitializationMode.is_ok(),
                        ),
                        (
                            "fmi3ExitInitializationMode",
                            b.fmi3ExitInitializationMode.is_ok(),
                        ),
                        ("fmi3DoStep", b.fmi3DoStep.is_ok()),
                        ("fmi3SetFloat64", b.fmi3SetFloat64.is_ok()),
                        ("fmi3GetFloat64", b.fmi3GetFloat64.is_ok()),
                        ("fmi3SetInt32", b.fmi3SetInt32.is_ok()),
                        ("fmi3GetInt32", b.fmi3GetInt32.is_ok()),
                        ("fmi3SetBoolean", b.fmi3SetBoolean.is_ok()),
                        ("fmi3GetBoolean", b.fmi3GetBoolean.is_ok()),
                        ("fmi3Terminate", b.fmi3Terminate.is_ok()),
                        ("fmi3FreeInstance", b.fmi3FreeInstance.is_ok()),
                    ]),
                    states: b.fmi3GetFMUState.is_ok()
                        && b.fmi3SetFMUState.is_ok()
                        && b.fmi3FreeFMUState.is_ok(),
                    binding: Binding::Fmi3(Box::new(b)),
                    resource_uri: path.to_string_lossy().into_owned(),
                }
            }
        })
    }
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
        let input_derivatives = md.input_derivatives().into_iter().collect();
        let vars = md.vars;
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let (folder, suffix) = platform(md.fmi_version).map_err(|e| Error::new(ctx(&e)))?;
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
        let resources = std::path::absolute(dir.path().join("resources"))
            .map_err(|e| Error::new(ctx(&format!("no absolute path of its resources ({e})"))))?;
        let Bound {
            binding,
            missing,
            states,
            resource_uri,
        } = Bound::load(md.fmi_version, &lib, resources).map_err(|e| {
            Error::new(ctx(&format!(
                "cannot load the binary for {} ({e})",
                md.model_identifier
            )))
        })?;
        if let Some(name) = missing {
            return Err(Error::new(ctx(&format!(
                "the binary does not export {name}"
            ))));
        }
        Ok(Fmu {
            path: path.to_path_buf(),
            fmi_version: md.fmi_version,
            model_identifier: md.model_identifier,
            guid: md.guid,
            can_interpolate_inputs: md.can_interpolate_inputs,
            input_derivatives,
            // Declared, and the binary exports the three FMU-state calls.
            can_get_and_set_fmu_state: md.can_get_and_set_fmu_state && states,
            vars,
            by_name,
            binding,
            resource_uri: CString::new(resource_uri).unwrap_or_default(),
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
