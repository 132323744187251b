//! Instances: instantiation and the life-cycle and value calls, raw statuses.

use crate::*;
use std::ffi::{c_void, CString};
use std::sync::{Arc, RwLock};

static INSTANTIATE: RwLock<()> = RwLock::new(());

/// Runs `f` while no other thread of this process instantiates (see the crate docs).
pub fn exclusive<R>(f: impl FnOnce() -> R) -> R {
    let _g = INSTANTIATE.write().unwrap_or_else(|e| e.into_inner());
    f()
}

/// Runs the instantiation `call` of an instance named `name` under the shared side of the lock
/// that [`exclusive`] takes; with `panic_in`, sets `FMI2CS_TEST_PANIC` to `FUNCTION@NAME` for
/// the call (exclusively, since the environment is the process's).
pub(crate) fn instantiating<R>(
    panic_in: Option<&str>,
    name: Option<&[u8]>,
    call: impl FnOnce() -> R,
) -> R {
    match panic_in {
        None => {
            let _g = INSTANTIATE.read().unwrap_or_else(|e| e.into_inner());
            call()
        }
        Some(func) => exclusive(|| {
            let name = String::from_utf8_lossy(name.unwrap_or_default());
            std::env::set_var("FMI2CS_TEST_PANIC", format!("{func}@{name}"));
            let c = call();
            std::env::remove_var("FMI2CS_TEST_PANIC");
            c
        }),
    }
}

/// The `fmuResourceLocation` an instance of FMU `id` gets: the `resources/` folder build.sh staged
/// for it (`target/fmu-stage/<id>/resources/`, where a system FMU such as crash.fmu finds the
/// FMUs it holds), else `dist/` (the FMUs of `fmus.txt` read nothing from it).
pub fn resource_location(id: &str) -> String {
    let staged = workspace_root().join(format!("target/fmu-stage/{id}/resources"));
    let dir = if staged.is_dir() {
        staged
    } else {
        workspace_root().join("dist")
    };
    format!("file://{}/", dir.display())
}

/// How to call `fmi2Instantiate`.
#[derive(Clone, Debug)]
pub struct InstantiateArgs {
    pub name: Option<Vec<u8>>,
    pub fmu_type: i32,
    pub guid: Option<String>,
    pub resource_location: Option<String>,
    pub with_callbacks: bool,
    pub with_logger: bool,
    pub logging_on: bool,
    /// Sets `FMI2CS_TEST_PANIC` to `FUNCTION@NAME` (this function, for this instance's name only)
    /// for the duration of the call: instances that a system FMU creates meanwhile, in another
    /// test's thread, carry other names and do not take the hook.
    pub panic_in: Option<String>,
}

impl InstantiateArgs {
    pub fn new(fmu: &Fmu, name: &str) -> Self {
        InstantiateArgs {
            name: Some(name.as_bytes().to_vec()),
            fmu_type: CO_SIMULATION,
            guid: Some(fmu.md.guid.clone()),
            resource_location: Some(resource_location(fmu.id)),
            with_callbacks: true,
            with_logger: true,
            logging_on: false,
            panic_in: None,
        }
    }
}

/// One FMU instance with a capturing logger. Dropping it frees the instance.
pub struct Inst {
    pub fmu: &'static Fmu,
    pub c: Component,
    pub log: Arc<LogSink>,
    pub name: Vec<u8>,
    /// The FMU's time as this importer tracks it (start time, plus every accepted step).
    pub t: f64,
    freed: bool,
    _cb: Box<Callbacks>,
}

// SAFETY: the standard allows an instance to be used from any one thread at a time.
unsafe impl Send for Inst {}

impl Inst {
    /// `fmi2Instantiate` with the given arguments; `Err` carries what was logged.
    pub fn try_new(fmu: &'static Fmu, a: &InstantiateArgs) -> Result<Inst, Vec<Record>> {
        let log = Arc::new(LogSink::default());
        let cb = Box::new(Callbacks {
            logger: if a.with_logger {
                Some(capture_logger)
            } else {
                None
            },
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: Arc::as_ptr(&log) as *mut c_void,
        });
        let name = a
            .name
            .clone()
            .map(|n| CString::new(n).expect("name without NUL"));
        let guid = a.guid.clone().map(|g| CString::new(g).unwrap());
        let res = a
            .resource_location
            .clone()
            .map(|r| CString::new(r).unwrap());
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let call = || unsafe {
            (fmu.f.instantiate)(
                p(&name),
                a.fmu_type,
                p(&guid),
                p(&res),
                if a.with_callbacks {
                    &*cb as *const Callbacks
                } else {
                    std::ptr::null()
                },
                0,
                a.logging_on as i32,
            )
        };
        let c = instantiating(a.panic_in.as_deref(), a.name.as_deref(), call);
        if c.is_null() {
            return Err(log.records());
        }
        Ok(Inst {
            fmu,
            c,
            log,
            name: a.name.clone().unwrap_or_default(),
            t: fmu.md.start_time,
            freed: false,
            _cb: cb,
        })
    }

    /// A new instance (panics if `fmi2Instantiate` returns NULL).
    pub fn new(fmu: &'static Fmu, name: &str) -> Inst {
        Inst::try_new(fmu, &InstantiateArgs::new(fmu, name))
            .unwrap_or_else(|log| panic!("{}: fmi2Instantiate returned NULL: {log:?}", fmu.id))
    }

    /// A new instance whose model panics on purpose in `function` (`FMI2CS_TEST_PANIC`).
    pub fn with_panic(fmu: &'static Fmu, name: &str, function: &str) -> Inst {
        let mut a = InstantiateArgs::new(fmu, name);
        a.panic_in = Some(function.to_string());
        Inst::try_new(fmu, &a).expect("fmi2Instantiate returned NULL")
    }

    pub fn f(&self) -> &'static Fns {
        &self.fmu.f
    }

    pub fn md(&self) -> &'static ModelDescription {
        &self.fmu.md
    }

    /// `fmi2FreeInstance` (once; a second call of this method does nothing).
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
    // (Also the trait Importer's, which forwards here.)

    pub fn setup(&mut self, stop: Option<f64>) -> i32 {
        let start = self.md().start_time;
        let st = unsafe {
            (self.f().setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        };
        if st == OK {
            self.t = start;
        }
        st
    }
    pub fn enter_init(&mut self) -> i32 {
        unsafe { (self.f().enter_initialization_mode)(self.c) }
    }
    pub fn exit_init(&mut self) -> i32 {
        unsafe { (self.f().exit_initialization_mode)(self.c) }
    }
    pub fn terminate(&mut self) -> i32 {
        unsafe { (self.f().terminate)(self.c) }
    }
    pub fn reset(&mut self) -> i32 {
        let st = unsafe { (self.f().reset)(self.c) };
        if st == OK {
            self.t = self.md().start_time;
        }
        st
    }
    /// setupExperiment (without stop time), enter and exit initialization; all must be OK.
    pub fn init(&mut self) -> &mut Self {
        Importer::init(self)
    }
    pub fn do_step(&mut self, t: f64, h: f64) -> i32 {
        let st = unsafe { (self.f().do_step)(self.c, t, h, 1) };
        if st == OK {
            self.t = t + h;
        }
        st
    }
    /// A step from the tracked time; must be OK.
    pub fn step_ok(&mut self, h: f64) {
        Importer::step_ok(self, h)
    }
}

impl Importer for Inst {
    type Fmu = Fmu;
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
    fn t(&self) -> f64 {
        self.t
    }
    fn set_t(&mut self, t: f64) {
        self.t = t;
    }
    fn begin_init(&mut self) -> i32 {
        match self.setup(None) {
            OK => self.enter_init(),
            st => st,
        }
    }
    fn exit_init(&mut self) -> i32 {
        Inst::exit_init(self)
    }
    fn terminate(&mut self) -> i32 {
        Inst::terminate(self)
    }
    fn do_step(&mut self, t: f64, h: f64) -> i32 {
        Inst::do_step(self, t, h)
    }
    fn machine_state(&self) -> Option<String> {
        Inst::machine_state(self)
    }
    fn get_real(&self, vrs: &[Vr]) -> (i32, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let st = unsafe { (self.f().get_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    fn get_integer(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let st = unsafe { (self.f().get_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    fn get_boolean(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let st = unsafe { (self.f().get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    fn set_real(&mut self, vrs: &[Vr], vals: &[f64]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_real)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    fn set_integer(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_integer)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    fn set_boolean(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_boolean)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    fn get_state(&self) -> (i32, FmuState) {
        Inst::get_state(self)
    }
    fn set_state(&mut self, s: FmuState) -> i32 {
        Inst::set_state(self, s)
    }
    fn free_state(&self, s: &mut FmuState) -> i32 {
        Inst::free_state(self, s)
    }
    fn serialize(&self, s: FmuState) -> (i32, Vec<u8>) {
        Inst::serialize(self, s)
    }
    unsafe fn deserialize_raw(&self, p: *const u8, n: usize) -> (i32, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = (self.f().deserialize_fmu_state)(self.c, p.cast(), n, &mut s);
        (st, s)
    }
    fn get_state_into(&self, s: &mut FmuState) -> i32 {
        unsafe { (self.f().get_fmu_state)(self.c, s) }
    }
}
