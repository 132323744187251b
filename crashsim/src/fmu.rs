//! Loading FMUs and calling them through the FMI 2.0 API.
//!
//! The `fmi` crate's importer unzips the FMU, parses its modelDescription and loads the binary
//! (`fmi-sys` bindings). The `fmi` crate's own Co-Simulation instance hides the component and
//! offers neither `fmi2SetRealInputDerivatives` nor the FMU-state calls, so this module calls the
//! loaded binding directly: it is the one place where the master touches raw FMI calls.

use crate::Error;
use fmi::fmi2::binding as b;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::ffi::{CStr, CString};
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
    binding: b::Fmi2Binding,
    resource_uri: CString,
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
        crate::ssd::extract_archive(path, dir.path(), &crate::ssd::Limits::default())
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

/// One instance of a loaded FMU.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub name: String,
    c: b::fmi2Component,
    _callbacks: Box<b::fmi2CallbackFunctions>,
    /// The state [`Instance::save_state`] took (null if none): while there is one, steps are
    /// made with `noSetFMUStatePriorToCurrentPoint = false`.
    saved: b::fmi2FMUstate,
    /// A state was taken as bytes ([`Instance::serialize_state`]), which its master may set
    /// again: from then on steps are made with `noSetFMUStatePriorToCurrentPoint = false`.
    serialized: bool,
}

fn status_name(s: b::fmi2Status) -> &'static str {
    match s {
        b::fmi2Status_fmi2OK => "fmi2OK",
        b::fmi2Status_fmi2Warning => "fmi2Warning",
        b::fmi2Status_fmi2Discard => "fmi2Discard",
        b::fmi2Status_fmi2Error => "fmi2Error",
        b::fmi2Status_fmi2Fatal => "fmi2Fatal",
        b::fmi2Status_fmi2Pending => "fmi2Pending",
        _ => "unknown status",
    }
}

impl<'a> Instance<'a> {
    /// `fmi2Instantiate` with the `fmi` crate's logger (messages go to the `log` facade).
    pub fn new(fmu: &'a Fmu, name: &str, logging_on: bool) -> Result<Self, Error> {
        let callbacks = Box::new(b::fmi2CallbackFunctions {
            logger: Some(b::logger::callback_logger_handler),
            allocateMemory: Some(libc_calloc),
            freeMemory: Some(libc_free),
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let cname = CString::new(name)
            .map_err(|_| Error::new(format!("instance name {name:?} contains NUL")))?;
        let guid = CString::new(fmu.guid.as_str()).unwrap_or_default();
        crate::logging::clear_last_error();
        // SAFETY: arguments are valid C strings and a callback struct that outlives the instance.
        let c = unsafe {
            fmu.binding.fmi2Instantiate(
                cname.as_ptr(),
                b::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                fmu.resource_uri.as_ptr(),
                &*callbacks,
                0,
                logging_on as b::fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(Error::new(format!(
                "{name} ({}): fmi2Instantiate failed{}",
                fmu.path.display(),
                crate::logging::last_error_suffix()
            )));
        }
        Ok(Instance {
            fmu,
            name: name.to_string(),
            c,
            _callbacks: callbacks,
            saved: std::ptr::null_mut(),
            serialized: false,
        })
    }

    fn check(&self, call: &str, s: b::fmi2Status) -> Result<(), Error> {
        if s == b::fmi2Status_fmi2OK || s == b::fmi2Status_fmi2Warning {
            Ok(())
        } else {
            Err(Error::new(format!(
                "{}: {call} returned {}{}",
                self.name,
                status_name(s),
                crate::logging::last_error_suffix()
            )))
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        // SAFETY: `c` is a live component of this binding.
        let s = unsafe {
            self.fmu.binding.fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        let s = unsafe { self.fmu.binding.fmi2EnterInitializationMode(self.c) };
        self.check("fmi2EnterInitializationMode", s)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let s = unsafe { self.fmu.binding.fmi2ExitInitializationMode(self.c) };
        self.check("fmi2ExitInitializationMode", s)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let s = unsafe { self.fmu.binding.fmi2Terminate(self.c) };
        self.check("fmi2Terminate", s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            self.fmu
                .binding
                .fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            self.fmu
                .binding
                .fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetReal", s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        let s = unsafe {
            self.fmu
                .binding
                .fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        let s = unsafe {
            self.fmu
                .binding
                .fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        let s = unsafe {
            self.fmu
                .binding
                .fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetBoolean", s)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        let s = unsafe {
            self.fmu
                .binding
                .fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s)
    }

    /// First-order input derivatives (only for FMUs with `canInterpolateInputs`).
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        let Ok(_) = self.fmu.binding.fmi2SetRealInputDerivatives else {
            return Err(Error::new(format!(
                "{}: the binary does not export fmi2SetRealInputDerivatives",
                self.name
            )));
        };
        let s = unsafe {
            self.fmu.binding.fmi2SetRealInputDerivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetRealInputDerivatives", s)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let no_set_prior = (self.saved.is_null() && !self.serialized) as b::fmi2Boolean;
        let s = unsafe { self.fmu.binding.fmi2DoStep(self.c, t, h, no_set_prior) };
        self.check("fmi2DoStep", s)
    }

    /// `fmi2GetFMUstate` into the instance's one saved state (over the one before, if any).
    /// `Ok(false)` if the FMU cannot (`canGetAndSetFMUstate` is not true).
    pub fn save_state(&mut self) -> Result<bool, Error> {
        if !self.fmu.can_get_and_set_fmu_state {
            return Ok(false);
        }
        // SAFETY: `c` is live; `saved` is null or a state of this instance, which the call
        // updates in place.
        let s = unsafe { self.fmu.binding.fmi2GetFMUstate(self.c, &mut self.saved) };
        self.check("fmi2GetFMUstate", s)?;
        Ok(true)
    }

    /// `fmi2SetFMUstate` of the state [`Instance::save_state`] took.
    pub fn restore_state(&mut self) -> Result<(), Error> {
        if self.saved.is_null() {
            return Err(Error::new(format!(
                "{}: fmi2SetFMUstate: no FMU state was saved",
                self.name
            )));
        }
        // SAFETY: `saved` is a live state of this instance.
        let s = unsafe { self.fmu.binding.fmi2SetFMUstate(self.c, self.saved) };
        self.check("fmi2SetFMUstate", s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: `c` is live and freed exactly once, its saved state (if any) before it.
        unsafe {
            if !self.saved.is_null() {
                self.fmu.binding.fmi2FreeFMUstate(self.c, &mut self.saved);
            }
            self.fmu.binding.fmi2FreeInstance(self.c)
        };
    }
}

unsafe extern "C" fn libc_calloc(n: usize, size: usize) -> *mut std::os::raw::c_void {
    // The FMUs of this project never call it (canNotUseMemoryManagementFunctions), but other FMUs
    // may: zeroed memory from the system allocator, as the standard asks.
    extern "C" {
        fn calloc(n: usize, size: usize) -> *mut std::os::raw::c_void;
    }
    calloc(n, size)
}

unsafe extern "C" fn libc_free(p: *mut std::os::raw::c_void) {
    extern "C" {
        fn free(p: *mut std::os::raw::c_void);
    }
    free(p)
}

/// The instance name as a C string (for messages).
pub fn c_name(s: &CStr) -> String {
    s.to_string_lossy().into_owned()
}

/// FMU states as bytes, for a master that keeps them (crash.fmu composes its own FMU state of
/// its inner FMUs').
impl Instance<'_> {
    /// The instance's state as bytes: `fmi2GetFMUstate`, `fmi2SerializeFMUstate`,
    /// `fmi2FreeFMUstate` (for an FMU that declares `canGetAndSetFMUstate` and
    /// `canSerializeFMUstate`; the caller checks the declaration).
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, Error> {
        let bd = &self.fmu.binding;
        if bd.fmi2GetFMUstate.is_err()
            || bd.fmi2SerializedFMUstateSize.is_err()
            || bd.fmi2SerializeFMUstate.is_err()
            || bd.fmi2FreeFMUstate.is_err()
        {
            return Err(Error::new(format!(
                "{}: the FMU cannot get and serialize its state",
                self.name
            )));
        }
        let mut state: b::fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `c` is live; `state` receives a state of this instance, freed below.
        let s = unsafe { bd.fmi2GetFMUstate(self.c, &mut state) };
        self.check("fmi2GetFMUstate", s)?;
        let mut size = 0usize;
        let s = unsafe { bd.fmi2SerializedFMUstateSize(self.c, state, &mut size) };
        let result = self.check("fmi2SerializedFMUstateSize", s).and_then(|()| {
            let mut bytes = vec![0u8; size];
            let s = unsafe {
                bd.fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut _, size)
            };
            self.check("fmi2SerializeFMUstate", s).map(|()| bytes)
        });
        let s = unsafe { bd.fmi2FreeFMUstate(self.c, &mut state) };
        let bytes = result?;
        self.check("fmi2FreeFMUstate", s)?;
        self.serialized = true;
        Ok(bytes)
    }

    /// Sets the instance to a state [`Instance::serialize_state`] gave: `fmi2DeSerializeFMUstate`,
    /// `fmi2SetFMUstate`, `fmi2FreeFMUstate`.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), Error> {
        let bd = &self.fmu.binding;
        if bd.fmi2DeSerializeFMUstate.is_err()
            || bd.fmi2SetFMUstate.is_err()
            || bd.fmi2FreeFMUstate.is_err()
        {
            return Err(Error::new(format!(
                "{}: the FMU cannot deserialize and set its state",
                self.name
            )));
        }
        let mut state: b::fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `c` is live; `bytes` is a buffer of its length; `state` is freed below.
        let s = unsafe {
            bd.fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const _, bytes.len(), &mut state)
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        let s = unsafe { bd.fmi2SetFMUstate(self.c, state) };
        let result = self.check("fmi2SetFMUstate", s);
        let s = unsafe { bd.fmi2FreeFMUstate(self.c, &mut state) };
        result?;
        self.check("fmi2FreeFMUstate", s)
    }
}
