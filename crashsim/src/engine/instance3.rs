//! Calling an FMI 3.0 Co-Simulation instance: the same [`Unit`] calls as an FMI 2.0
//! [`super::Instance`], through fmi-sys's FMI 3.0 binding.
//!
//! The instance is made without event mode and without early return, so that `fmi3DoStep`
//! either completes the step or fails; an FMU that asks to terminate or returns early anyway is
//! an error that says so. FMI 3.0 Co-Simulation has no input derivatives: an FMU that takes them
//! declares an input `der(u)` for input `u` (its `derivative` attribute names `u`), which
//! [`Unit::set_real_input_derivatives`] sets.

use super::fmu::{Binding, Fmu};
use super::unit::Unit;
use crate::Error;
use fmi_sys::fmi3 as b;
use std::ffi::{CStr, CString};
use std::sync::Arc;

/// One instance of a loaded FMI 3.0 FMU.
pub struct Instance3 {
    pub fmu: Arc<Fmu>,
    pub name: String,
    c: b::fmi3Instance,
    /// The instance name, given to the FMU as its `instanceEnvironment`, so that the logger
    /// callback can name the instance (it outlives the instance).
    _env: Box<CString>,
    /// The start and stop time of `setup_experiment`, passed on at
    /// `fmi3EnterInitializationMode`.
    experiment: (f64, Option<f64>),
    /// The state [`Unit::save_state`] took (null if none).
    saved: b::fmi3FMUState,
    /// A state was taken, as bytes or kept: steps are made with
    /// `noSetFMUStatePriorToCurrentPoint = false` from then on.
    may_go_back: bool,
}

/// The FMI 3.0 functions of an instance's FMU ([`Instance3::new`] takes no other).
fn fmi3(fmu: &Fmu) -> &b::Fmi3Binding {
    match &fmu.binding {
        Binding::Fmi3(b) => b,
        Binding::Fmi2(_) => unreachable!("Instance3::new refuses an FMI 2.0 FMU"),
    }
}

fn status_name(s: b::fmi3Status) -> &'static str {
    match s {
        b::fmi3Status_fmi3OK => "fmi3OK",
        b::fmi3Status_fmi3Warning => "fmi3Warning",
        b::fmi3Status_fmi3Discard => "fmi3Discard",
        b::fmi3Status_fmi3Error => "fmi3Error",
        b::fmi3Status_fmi3Fatal => "fmi3Fatal",
        _ => "unknown status",
    }
}

/// The FMU's log messages, to the `log` facade as an FMI 2.0 FMU's (the last error of the
/// thread is kept for the error of the failed call). It checks every pointer and never unwinds.
unsafe extern "C" fn log_message(
    env: b::fmi3InstanceEnvironment,
    status: b::fmi3Status,
    category: b::fmi3String,
    message: b::fmi3String,
) {
    let text = |p: b::fmi3String| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: a non-null fmi3String is a NUL-terminated C string (FMI 3.0, 2.2.3).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let _ = std::panic::catch_unwind(|| {
        let name = if env.is_null() {
            String::from("?")
        } else {
            // SAFETY: the environment is the instance's boxed name (Instance3::new).
            unsafe { &*(env as *const CString) }
                .to_string_lossy()
                .into_owned()
        };
        let level = match status {
            b::fmi3Status_fmi3OK => log::Level::Info,
            b::fmi3Status_fmi3Warning | b::fmi3Status_fmi3Discard => log::Level::Warn,
            _ => log::Level::Error,
        };
        log::log!(target: &name, level, "[{}] {}", text(category), text(message));
    });
}

impl Instance3 {
    /// `fmi3InstantiateCoSimulation` without event mode or early return.
    pub fn new(fmu: Arc<Fmu>, name: &str, logging_on: bool) -> Result<Self, Error> {
        let Binding::Fmi3(binding) = &fmu.binding else {
            return Err(Error::new(format!(
                "{name} ({}): an FMI 2.0 FMU (engine::Instance instantiates it)",
                fmu.path.display()
            )));
        };
        let env = Box::new(
            CString::new(name)
                .map_err(|_| Error::new(format!("instance name {name:?} contains NUL")))?,
        );
        let token = CString::new(fmu.guid.as_str()).unwrap_or_default();
        super::logging::clear_last_error();
        // SAFETY: valid C strings; the environment pointer outlives the instance; no
        // intermediate variables are asked for.
        let c = unsafe {
            binding.fmi3InstantiateCoSimulation(
                env.as_ptr(),
                token.as_ptr(),
                fmu.resource_uri.as_ptr(),
                false,
                logging_on,
                false,
                false,
                std::ptr::null(),
                0,
                &*env as *const CString as b::fmi3InstanceEnvironment,
                Some(log_message),
                None,
            )
        };
        if c.is_null() {
            return Err(Error::new(format!(
                "{name} ({}): fmi3InstantiateCoSimulation failed{}",
                fmu.path.display(),
                super::logging::last_error_suffix()
            )));
        }
        Ok(Instance3 {
            fmu,
            name: name.to_string(),
            c,
            _env: env,
            experiment: (0.0, None),
            saved: std::ptr::null_mut(),
            may_go_back: false,
        })
    }

    fn check(&self, call: &str, s: b::fmi3Status) -> Result<(), Error> {
        if s == b::fmi3Status_fmi3OK || s == b::fmi3Status_fmi3Warning {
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

    /// The state as bytes: `fmi3GetFMUState`, `fmi3SerializedFMUStateSize`,
    /// `fmi3SerializeFMUState`, `fmi3FreeFMUState`.
    fn state_bytes(&mut self) -> Result<Vec<u8>, Error> {
        let bd = fmi3(&self.fmu);
        if bd.fmi3SerializedFMUStateSize.is_err() || bd.fmi3SerializeFMUState.is_err() {
            return Err(Error::new(format!(
                "{}: the FMU cannot serialize its state",
                self.name
            )));
        }
        let mut state: b::fmi3FMUState = std::ptr::null_mut();
        // SAFETY: `c` is live; `state` receives a state of this instance, freed below.
        let s = unsafe { bd.fmi3GetFMUState(self.c, &mut state) };
        self.check("fmi3GetFMUState", s)?;
        let mut size = 0usize;
        let s = unsafe { bd.fmi3SerializedFMUStateSize(self.c, state, &mut size) };
        let result = self.check("fmi3SerializedFMUStateSize", s).and_then(|()| {
            let mut bytes = vec![0u8; size];
            let s = unsafe { bd.fmi3SerializeFMUState(self.c, state, bytes.as_mut_ptr(), size) };
            self.check("fmi3SerializeFMUState", s).map(|()| bytes)
        });
        let s = unsafe { bd.fmi3FreeFMUState(self.c, &mut state) };
        let bytes = result?;
        self.check("fmi3FreeFMUState", s)?;
        self.may_go_back = true;
        Ok(bytes)
    }

    /// Sets a state [`Instance3::state_bytes`] gave: `fmi3DeserializeFMUState`,
    /// `fmi3SetFMUState`, `fmi3FreeFMUState`.
    fn set_state_bytes(&mut self, bytes: &[u8]) -> Result<(), Error> {
        let bd = fmi3(&self.fmu);
        if bd.fmi3DeserializeFMUState.is_err() {
            return Err(Error::new(format!(
                "{}: the FMU cannot deserialize its state",
                self.name
            )));
        }
        let mut state: b::fmi3FMUState = std::ptr::null_mut();
        // SAFETY: `c` is live; `bytes` is a buffer of its length; `state` is freed below.
        let s =
            unsafe { bd.fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut state) };
        self.check("fmi3DeserializeFMUState", s)?;
        let s = unsafe { bd.fmi3SetFMUState(self.c, state) };
        let result = self.check("fmi3SetFMUState", s);
        let s = unsafe { bd.fmi3FreeFMUState(self.c, &mut state) };
        result?;
        self.check("fmi3FreeFMUState", s)
    }
}

/// `fmi3Set<T>` / `fmi3Get<T>` of one array of values per value reference (scalars).
macro_rules! values {
    ($self:ident, $f:ident, $vrs:ident, $values:ident, $ptr:ident) => {{
        assert_eq!($vrs.len(), $values.len());
        // SAFETY: `c` is live; both arrays have `vrs.len()` elements.
        let s = unsafe {
            fmi3(&$self.fmu).$f(
                $self.c,
                $vrs.as_ptr(),
                $vrs.len(),
                $values.$ptr(),
                $values.len(),
            )
        };
        $self.check(stringify!($f), s)
    }};
}

impl Unit for Instance3 {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        self.experiment = (start, stop);
        Ok(())
    }

    fn serialize_state(&mut self) -> Result<Vec<u8>, Error> {
        self.state_bytes()
    }

    fn deserialize_state(&mut self, state: &[u8]) -> Result<(), Error> {
        self.set_state_bytes(state)
    }

    fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        let (start, stop) = self.experiment;
        // SAFETY: `c` is live.
        let s = unsafe {
            fmi3(&self.fmu).fmi3EnterInitializationMode(
                self.c,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", s)
    }

    fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let s = unsafe { fmi3(&self.fmu).fmi3ExitInitializationMode(self.c) };
        self.check("fmi3ExitInitializationMode", s)
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        values!(self, fmi3SetFloat64, vrs, values, as_ptr)
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        values!(self, fmi3SetInt32, vrs, values, as_ptr)
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        let values: Vec<bool> = values.iter().map(|&v| v != 0).collect();
        values!(self, fmi3SetBoolean, vrs, values, as_ptr)
    }

    /// FMI 3.0 Co-Simulation has no input derivatives: an FMU that takes them declares an input
    /// `der(u)` whose `derivative` names `u` (first order only), which this sets.
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        let der: Vec<u32> = vrs
            .iter()
            .zip(orders)
            .map(|(vr, &order)| match self.fmu.input_derivatives.get(vr) {
                Some(&d) if order == 1 => Ok(d),
                _ => Err(Error::new(format!(
                    "{}: no input carries the derivative of order {order} of value reference {vr} \
                     (an FMI 3.0 FMU takes first derivatives through inputs whose derivative \
                     attribute names the input)",
                    self.name
                ))),
            })
            .collect::<Result<_, _>>()?;
        self.set_real(&der, values)
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        values!(self, fmi3GetFloat64, vrs, values, as_mut_ptr)
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        values!(self, fmi3GetInt32, vrs, values, as_mut_ptr)
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        let mut got = vec![false; vrs.len()];
        values!(self, fmi3GetBoolean, vrs, got, as_mut_ptr)?;
        for (v, g) in values.iter_mut().zip(got) {
            *v = g as i32;
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
        // SAFETY: `c` is live; the four outputs are locals.
        let s = unsafe {
            fmi3(&self.fmu).fmi3DoStep(
                self.c,
                t,
                h,
                self.saved.is_null() && !self.may_go_back,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        self.check("fmi3DoStep", s)?;
        if terminate || early {
            return Err(Error::new(format!(
                "{}: fmi3DoStep({t}, {h}) {} at t = {last}{}",
                self.name,
                if terminate {
                    "asked to terminate the simulation"
                } else {
                    "returned early, which it was not allowed to"
                },
                super::logging::last_error_suffix()
            )));
        }
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), Error> {
        let s = unsafe { fmi3(&self.fmu).fmi3Terminate(self.c) };
        self.check("fmi3Terminate", s)
    }

    fn save_state(&mut self) -> Result<bool, Error> {
        if !self.fmu.can_get_and_set_fmu_state {
            return Ok(false);
        }
        // SAFETY: `c` is live; `saved` is null or a state of this instance, updated in place.
        let s = unsafe { fmi3(&self.fmu).fmi3GetFMUState(self.c, &mut self.saved) };
        self.check("fmi3GetFMUState", s)?;
        Ok(true)
    }

    fn restore_state(&mut self) -> Result<(), Error> {
        if self.saved.is_null() {
            return Err(Error::new(format!(
                "{}: fmi3SetFMUState: no FMU state was saved",
                self.name
            )));
        }
        // SAFETY: `saved` is a live state of this instance.
        let s = unsafe { fmi3(&self.fmu).fmi3SetFMUState(self.c, self.saved) };
        self.check("fmi3SetFMUState", s)
    }
}

impl Drop for Instance3 {
    fn drop(&mut self) {
        let bd = fmi3(&self.fmu);
        // SAFETY: `c` is live and freed exactly once, its saved state (if any) before it; the
        // environment (`_env`) is dropped after this.
        unsafe {
            if !self.saved.is_null() {
                bd.fmi3FreeFMUState(self.c, &mut self.saved);
            }
            bd.fmi3FreeInstance(self.c)
        };
    }
}
