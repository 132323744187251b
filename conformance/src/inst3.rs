//! FMI 3.0 instances: `fmi3InstantiateCoSimulation` and the calls of the Co-Simulation state
//! machine, raw statuses, with the same capturing log as the FMI 2.0 part.

use crate::inst::instantiating;
use crate::*;
use std::ffi::{c_void, CString};
use std::sync::Arc;

/// The `resourcePath` an FMI 3.0 instance of FMU `id` gets: a native path with a trailing
/// separator (FMI 3.0 gives a path, where FMI 2.0 gives a URI): the folder
/// [`resource_location`] names.
pub fn resource_path(id: &str) -> String {
    let uri = resource_location(id);
    uri.strip_prefix("file://").unwrap_or(&uri).to_string()
}

/// How to call `fmi3InstantiateCoSimulation`.
#[derive(Clone, Debug)]
pub struct InstantiateArgs3 {
    pub name: Option<Vec<u8>>,
    pub token: Option<String>,
    pub resource_path: Option<String>,
    pub visible: bool,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required: Vec<Vr>,
    /// Whether `logMessage` is given (else NULL).
    pub with_logger: bool,
    /// Whether `instanceEnvironment` is the log sink (else NULL: nothing can be captured).
    pub with_env: bool,
    /// Whether an `intermediateUpdate` callback is given (it is never called).
    pub with_intermediate_update: bool,
    /// As [`InstantiateArgs::panic_in`].
    pub panic_in: Option<String>,
}

impl InstantiateArgs3 {
    pub fn new(fmu: &Fmu3, name: &str) -> Self {
        InstantiateArgs3 {
            name: Some(name.as_bytes().to_vec()),
            token: Some(fmu.md.guid.clone()),
            resource_path: Some(resource_path(fmu.id)),
            visible: false,
            logging_on: false,
            event_mode_used: false,
            early_return_allowed: false,
            required: Vec::new(),
            with_logger: true,
            with_env: true,
            with_intermediate_update: false,
            panic_in: None,
        }
    }
}

/// An `intermediateUpdate` callback that records that it was called (it must never be: the FMUs
/// declare `providesIntermediateUpdate="false"`).
pub unsafe extern "C" fn never_intermediate_update(
    _env: *mut c_void,
    _t: f64,
    _finished: u8,
    _can_set: u8,
    _can_get: u8,
    _can_return: u8,
    early_return_requested: *mut u8,
    _early_return_time: *mut f64,
) {
    INTERMEDIATE_UPDATES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    if !early_return_requested.is_null() {
        *early_return_requested = 0;
    }
}

/// How often [`never_intermediate_update`] was called in this process.
pub static INTERMEDIATE_UPDATES: std::sync::atomic::AtomicUsize =
    std::sync::atomic::AtomicUsize::new(0);

/// What `fmi3DoStep` returned through its output arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOut {
    pub event_handling_needed: u8,
    pub terminate_simulation: u8,
    pub early_return: u8,
    pub last_successful_time: f64,
}

/// One FMI 3.0 instance with a capturing `logMessage`. Dropping it frees the instance.
pub struct Inst3 {
    pub fmu: &'static Fmu3,
    pub c: Instance3,
    pub log: Arc<LogSink>,
    pub name: Vec<u8>,
    /// The FMU's time as this importer tracks it.
    pub t: f64,
    /// What the last `fmi3DoStep` wrote (NaN before the first).
    pub last: StepOut,
    freed: bool,
}

// SAFETY: the standard allows an instance to be used from any one thread at a time.
unsafe impl Send for Inst3 {}

impl Inst3 {
    /// `fmi3InstantiateCoSimulation` with the given arguments; `Err` carries what was logged.
    pub fn try_new(fmu: &'static Fmu3, a: &InstantiateArgs3) -> Result<Inst3, Vec<Record>> {
        let log = Arc::new(LogSink::owned_by(a.name.as_deref().unwrap_or_default()));
        let cstr = |s: &Option<String>| s.clone().map(|s| CString::new(s).unwrap());
        let name = a
            .name
            .clone()
            .map(|n| CString::new(n).expect("name without NUL"));
        let (token, res) = (cstr(&a.token), cstr(&a.resource_path));
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let call = || unsafe {
            (fmu.f.instantiate_co_simulation)(
                p(&name),
                p(&token),
                p(&res),
                a.visible as u8,
                a.logging_on as u8,
                a.event_mode_used as u8,
                a.early_return_allowed as u8,
                if a.required.is_empty() {
                    std::ptr::null()
                } else {
                    a.required.as_ptr()
                },
                a.required.len(),
                if a.with_env {
                    Arc::as_ptr(&log) as *mut c_void
                } else {
                    std::ptr::null_mut()
                },
                a.with_logger.then_some(capture_log_message as LogMessage3),
                a.with_intermediate_update
                    .then_some(never_intermediate_update as IntermediateUpdate3),
            )
        };
        let c = instantiating(a.panic_in.as_deref(), a.name.as_deref(), call);
        if c.is_null() {
            return Err(log.records());
        }
        Ok(Inst3 {
            fmu,
            c,
            log,
            name: a.name.clone().unwrap_or_default(),
            t: fmu.md.start_time,
            last: StepOut {
                event_handling_needed: 0,
                terminate_simulation: 0,
                early_return: 0,
                last_successful_time: f64::NAN,
            },
            freed: false,
        })
    }

    /// A new instance (panics if `fmi3InstantiateCoSimulation` returns NULL).
    pub fn new(fmu: &'static Fmu3, name: &str) -> Inst3 {
        Inst3::try_new(fmu, &InstantiateArgs3::new(fmu, name)).unwrap_or_else(|log| {
            panic!(
                "{}: fmi3InstantiateCoSimulation returned NULL: {log:?}",
                fmu.id
            )
        })
    }

    /// A new instance whose model panics on purpose in `function` (`FMI2CS_TEST_PANIC`).
    pub fn with_panic(fmu: &'static Fmu3, name: &str, function: &str) -> Inst3 {
        let mut a = InstantiateArgs3::new(fmu, name);
        a.panic_in = Some(function.to_string());
        Inst3::try_new(fmu, &a).expect("fmi3InstantiateCoSimulation returned NULL")
    }

    pub fn f(&self) -> &'static Fns3 {
        &self.fmu.f
    }

    /// `fmi3FreeInstance` (once; a second call of this method does nothing).
    pub fn free(&mut self) {
        if !self.freed {
            unsafe { (self.fmu.f.free_instance)(self.c) };
            self.freed = true;
        }
    }

    /// Marks the instance as freed without calling the FMU (after a test freed it by hand).
    pub fn forget(&mut self) {
        self.freed = true;
    }

    // -- life cycle --

    /// `fmi3EnterInitializationMode(tolerance, start, stop)`; the tracked time becomes `start`
    /// when accepted.
    pub fn enter_init_with(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> i32 {
        let st = unsafe {
            (self.f().enter_initialization_mode)(
                self.c,
                tol.is_some() as u8,
                tol.unwrap_or(0.0),
                start,
                stop.is_some() as u8,
                stop.unwrap_or(0.0),
            )
        };
        if st == OK {
            self.t = start;
        }
        st
    }
    pub fn reset(&mut self) -> i32 {
        let st = unsafe { (self.f().reset)(self.c) };
        if st == OK {
            self.t = self.fmu.md.start_time;
        }
        st
    }
    /// `fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)` with every output pointer
    /// given; the outputs are kept in [`Inst3::last`].
    pub fn step3(&mut self, t: f64, h: f64) -> (i32, StepOut) {
        let mut o = StepOut {
            event_handling_needed: 7,
            terminate_simulation: 7,
            early_return: 7,
            last_successful_time: f64::NAN,
        };
        let st = unsafe {
            (self.f().do_step)(
                self.c,
                t,
                h,
                1,
                &mut o.event_handling_needed,
                &mut o.terminate_simulation,
                &mut o.early_return,
                &mut o.last_successful_time,
            )
        };
        if st == OK {
            self.t = t + h;
        }
        self.last = o;
        (st, o)
    }

    /// The probe of the state when the FMU state cannot be serialized: `fmi3EnterEventMode` is
    /// refused in every state ("refused in state X: this FMU has no Event Mode"), naming it;
    /// the probe's record is dropped again.
    fn probe_state(&self) -> Option<String> {
        probe_state(
            &self.log,
            || unsafe { (self.f().enter_event_mode)(self.c) },
            "fmi3EnterEventMode: refused in state ",
            Some(": this FMU"),
        )
    }
}

/// The FMI 3.0 name of a state of the shared instance (as recorded in a serialized FMU state).
pub fn fmi3_state_name(shared: &str) -> String {
    match shared {
        "StepComplete" => "StepMode".into(),
        "StepFailed" => "StepDiscarded".into(),
        "Error" => "Terminated (after an error)".into(),
        other => other.into(),
    }
}

impl Drop for Inst3 {
    fn drop(&mut self) {
        self.free();
    }
}

impl Importer for Inst3 {
    type Fmu = Fmu3;
    fn id(&self) -> &'static str {
        self.fmu.id
    }
    fn md(&self) -> &'static ModelDescription {
        &self.fmu.md
    }
    fn name(&self) -> &[u8] {
        &self.name
    }
    fn sink(&self) -> &LogSink {
        &self.log
    }
    fn get_real(&self, vrs: &[Vr]) -> (i32, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let st = unsafe {
            (self.f().get_float64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (st, v)
    }
    fn get_integer(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let st = unsafe {
            (self.f().get_int32)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (st, v)
    }
    fn get_boolean(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0u8; vrs.len()];
        let st = unsafe {
            (self.f().get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (st, v.into_iter().map(i32::from).collect())
    }
    fn set_real(&mut self, vrs: &[Vr], vals: &[f64]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe {
            (self.f().set_float64)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
        }
    }
    fn set_integer(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_int32)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len()) }
    }
    fn set_boolean(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        let b: Vec<u8> = vals.iter().map(|&v| (v != 0) as u8).collect();
        unsafe { (self.f().set_boolean)(self.c, vrs.as_ptr(), vrs.len(), b.as_ptr(), b.len()) }
    }
    fn get_state(&self) -> (i32, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = unsafe { (self.f().get_fmu_state)(self.c, &mut s) };
        (st, s)
    }
    fn set_state(&mut self, s: FmuState) -> i32 {
        unsafe { (self.f().set_fmu_state)(self.c, s) }
    }
    fn free_state(&self, s: &mut FmuState) -> i32 {
        unsafe { (self.f().free_fmu_state)(self.c, s) }
    }
    fn serialize(&self, s: FmuState) -> (i32, Vec<u8>) {
        let mut n = 0usize;
        let st = unsafe { (self.f().serialized_fmu_state_size)(self.c, s, &mut n) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let st = unsafe { (self.f().serialize_fmu_state)(self.c, s, buf.as_mut_ptr(), n) };
        (st, buf)
    }
    unsafe fn deserialize_raw(&self, p: *const u8, n: usize) -> (i32, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = (self.f().deserialize_fmu_state)(self.c, p, n, &mut s);
        (st, s)
    }
    fn get_state_into(&self, s: &mut FmuState) -> i32 {
        unsafe { (self.f().get_fmu_state)(self.c, s) }
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn set_t(&mut self, t: f64) {
        self.t = t;
    }
    fn begin_init(&mut self) -> i32 {
        let start = self.fmu.md.start_time;
        self.enter_init_with(None, start, None)
    }
    fn exit_init(&mut self) -> i32 {
        unsafe { (self.f().exit_initialization_mode)(self.c) }
    }
    fn terminate(&mut self) -> i32 {
        unsafe { (self.f().terminate)(self.c) }
    }
    fn do_step(&mut self, t: f64, h: f64) -> i32 {
        self.step3(t, h).0
    }
    /// The state recorded in the serialized FMU state, in FMI 3.0's names, or (where the FMU
    /// state cannot be serialized) the one the refusal of `fmi3EnterEventMode` names.
    fn machine_state(&self) -> Option<String> {
        if let Some(s) = self.snapshot().and_then(|b| snapshot_state(&b)) {
            return Some(fmi3_state_name(&s));
        }
        self.probe_state()
    }
}

/// The FMUs whose FMI 3.0 edition is tested: every one.
pub fn fmi3_ids() -> Vec<&'static str> {
    FMU_IDS.to_vec()
}
