//! Calling an FMU instance through the FMI 2.0 API.
//!
//! This module calls the loaded binding (rust-fmi's `fmi-sys`) directly, with every call the
//! master needs (`fmi2SetRealInputDerivatives`, the FMU-state calls among them): it is the one
//! place where the master touches raw FMI calls.

use super::fmu::{Binding, Fmu};
use crate::Error;
use fmi_sys::fmi2 as b;
use std::ffi::CString;
use std::sync::Arc;

/// One instance of a loaded FMU.
pub struct Instance {
    /// The loaded FMU (shared: the instance keeps it loaded).
    pub fmu: Arc<Fmu>,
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

/// The FMI 2.0 functions of an instance's FMU ([`Instance::new`] takes no other).
fn fmi2(fmu: &Fmu) -> &b::Fmi2Binding {
    match &fmu.binding {
        Binding::Fmi2(b) => b,
        Binding::Fmi3(_) => unreachable!("Instance::new refuses an FMI 3.0 FMU"),
    }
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

impl Instance {
    /// `fmi2Instantiate` with fmi-sys's logger (messages go to the `log` facade).
    pub fn new(fmu: Arc<Fmu>, name: &str, logging_on: bool) -> Result<Self, Error> {
        let Binding::Fmi2(binding) = &fmu.binding else {
            return Err(Error::new(format!(
                "{name} ({}): an FMI 3.0 FMU (engine::Instance3 instantiates it)",
                fmu.path.display()
            )));
        };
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
        super::logging::clear_last_error();
        // SAFETY: arguments are valid C strings and a callback struct that outlives the instance.
        let c = unsafe {
            binding.fmi2Instantiate(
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
                super::logging::last_error_suffix()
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
                super::logging::last_error_suffix()
            )))
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        // SAFETY: `c` is a live component of this binding.
        let s = unsafe {
            fmi2(&self.fmu).fmi2SetupExperiment(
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
        let s = unsafe { fmi2(&self.fmu).fmi2EnterInitializationMode(self.c) };
        self.check("fmi2EnterInitializationMode", s)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let s = unsafe { fmi2(&self.fmu).fmi2ExitInitializationMode(self.c) };
        self.check("fmi2ExitInitializationMode", s)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let s = unsafe { fmi2(&self.fmu).fmi2Terminate(self.c) };
        self.check("fmi2Terminate", s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            fmi2(&self.fmu).fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            fmi2(&self.fmu).fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetReal", s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        let s = unsafe {
            fmi2(&self.fmu).fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        let s = unsafe {
            fmi2(&self.fmu).fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        let s = unsafe {
            fmi2(&self.fmu).fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetBoolean", s)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        let s = unsafe {
            fmi2(&self.fmu).fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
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
        let Ok(_) = fmi2(&self.fmu).fmi2SetRealInputDerivatives else {
            return Err(Error::new(format!(
                "{}: the binary does not export fmi2SetRealInputDerivatives",
                self.name
            )));
        };
        let s = unsafe {
            fmi2(&self.fmu).fmi2SetRealInputDerivatives(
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
        let s = unsafe { fmi2(&self.fmu).fmi2DoStep(self.c, t, h, no_set_prior) };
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
        let s = unsafe { fmi2(&self.fmu).fmi2GetFMUstate(self.c, &mut self.saved) };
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
        let s = unsafe { fmi2(&self.fmu).fmi2SetFMUstate(self.c, self.saved) };
        self.check("fmi2SetFMUstate", s)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: `c` is live and freed exactly once, its saved state (if any) before it.
        unsafe {
            if !self.saved.is_null() {
                fmi2(&self.fmu).fmi2FreeFMUstate(self.c, &mut self.saved);
            }
            fmi2(&self.fmu).fmi2FreeInstance(self.c)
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

/// FMU states as bytes, for a master that keeps them (crash.fmu composes its own FMU state of
/// its inner FMUs').
impl Instance {
    /// The instance's state as bytes: `fmi2GetFMUstate`, `fmi2SerializeFMUstate`,
    /// `fmi2FreeFMUstate` (for an FMU that declares `canGetAndSetFMUstate` and
    /// `canSerializeFMUstate`; the caller checks the declaration).
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, Error> {
        let bd = fmi2(&self.fmu);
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
        let bd = fmi2(&self.fmu);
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
