//! The record of the last FMI call of a worker process: four `u64` words in a file mapped
//! shared, so that they survive the process's death by any signal. Word 0 is [`MAGIC`], word 1
//! the component index ([`NO_COMPONENT`] while loading), word 2 the [`Call`] code with
//! [`RETURNED`] set once the call has returned, word 3 the simulation time's bits. The worker
//! records each call through [`TracedUnits`]; the pool reads the record when a worker dies by a
//! signal or exits without its reply, and names the component, the last FMI call and the time.

use crate::engine::{Fmus, Plan, Unit, Units};
use crate::Error;
use std::os::unix::io::AsRawFd;
use std::path::Path;
use std::sync::atomic::{AtomicPtr, AtomicU64, Ordering};

/// The FMI calls the record names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Call {
    /// Loading the system and its FMUs (before any instance).
    Load = 1,
    Instantiate,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    SetReal,
    SetInteger,
    SetBoolean,
    SetRealInputDerivatives,
    GetReal,
    GetInteger,
    GetBoolean,
    DoStep,
    Terminate,
    FreeInstance,
    GetFmuState,
    SetFmuState,
}

impl Call {
    const ALL: [Call; 17] = [
        Call::Load,
        Call::Instantiate,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetRealInputDerivatives,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::DoStep,
        Call::Terminate,
        Call::FreeInstance,
        Call::GetFmuState,
        Call::SetFmuState,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Call::Load => "loading the system",
            Call::Instantiate => "fmi2Instantiate",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::DoStep => "fmi2DoStep",
            Call::Terminate => "fmi2Terminate",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
        }
    }

    fn from_code(c: u64) -> Option<Call> {
        Call::ALL.iter().copied().find(|k| *k as u64 == c)
    }
}

pub const MAGIC: u64 = 0x6372_6173_6874_7231; // "crashtr1"
pub const NO_COMPONENT: u64 = u64::MAX;
pub const RETURNED: u64 = 1 << 63;
const LEN: usize = 4096;

static WORDS: AtomicPtr<AtomicU64> = AtomicPtr::new(std::ptr::null_mut());

fn words() -> Option<&'static [AtomicU64; 4]> {
    let p = WORDS.load(Ordering::Relaxed);
    // SAFETY: set once by `open` to a mapping of LEN bytes that is never unmapped.
    (!p.is_null()).then(|| unsafe { &*(p as *const [AtomicU64; 4]) })
}

/// Creates the record file (zeroed) for a child.
pub fn create(path: &Path) -> Result<(), Error> {
    std::fs::write(path, vec![0u8; LEN]).map_err(|e| Error::new(format!("{}: {e}", path.display())))
}

/// Maps the record file into this process (the child), until the next job's record.
pub fn open(path: &Path) -> Result<(), Error> {
    let f = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(path)
        .map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
    // SAFETY: a shared mapping of LEN bytes of a file of that size, only accessed through
    // atomics; unmapped when the next job's record replaces it (a job runs at a time).
    let p = unsafe {
        libc::mmap(
            std::ptr::null_mut(),
            LEN,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_SHARED,
            f.as_raw_fd(),
            0,
        )
    };
    if p == libc::MAP_FAILED {
        return Err(Error::new(format!(
            "{}: mmap: {}",
            path.display(),
            std::io::Error::last_os_error()
        )));
    }
    let before = WORDS.swap(p as *mut AtomicU64, Ordering::Relaxed);
    if !before.is_null() {
        // The record of the worker's previous job: nothing refers to it any more.
        // SAFETY: a mapping of LEN bytes made here.
        unsafe { libc::munmap(before as *mut libc::c_void, LEN) };
    }
    let w = words().expect("just mapped");
    w[0].store(MAGIC, Ordering::Relaxed);
    w[1].store(NO_COMPONENT, Ordering::Relaxed);
    w[2].store(Call::Load as u64, Ordering::Relaxed);
    Ok(())
}

/// Before a call: component `i` makes `call` at simulation time `t`.
pub fn enter(i: u64, call: Call, t: f64) {
    if let Some(w) = words() {
        w[1].store(i, Ordering::Relaxed);
        w[3].store(t.to_bits(), Ordering::Relaxed);
        w[2].store(call as u64, Ordering::Relaxed);
    }
}

/// After the call has returned.
pub fn leave() {
    if let Some(w) = words() {
        w[2].fetch_or(RETURNED, Ordering::Relaxed);
    }
}

/// The record as the parent reads it: (component, call, returned, time), if any.
pub fn read(path: &Path) -> Option<(Option<usize>, Call, bool, f64)> {
    let b = std::fs::read(path).ok()?;
    let word = |k: usize| {
        Some(u64::from_ne_bytes(
            b.get(8 * k..8 * k + 8)?.try_into().ok()?,
        ))
    };
    if word(0)? != MAGIC {
        return None;
    }
    let comp = word(1)?;
    let call = word(2)?;
    Some((
        (comp != NO_COMPONENT).then_some(comp as usize),
        Call::from_code(call & !RETURNED)?,
        call & RETURNED != 0,
        f64::from_bits(word(3)?),
    ))
}

/// An FMU instance whose calls are recorded ([`trace`]); errors of calls other than
/// `fmi2DoStep` (which the algorithm dates itself) get the simulation time.
struct Traced {
    inner: std::mem::ManuallyDrop<Box<dyn Unit>>,
    index: u64,
    /// The instance's simulation time: the start, then the end of each step done.
    time: f64,
    /// The time of the state saved last.
    saved_time: f64,
}

impl Traced {
    /// Instantiates component `i` of `plan`, recorded as component `index` of the system.
    fn new(plan: &Plan, i: usize, index: usize) -> Result<Traced, Error> {
        enter(index as u64, Call::Instantiate, 0.0);
        let inner = Fmus.make(plan, i)?;
        leave();
        Ok(Traced {
            inner: std::mem::ManuallyDrop::new(inner),
            index: index as u64,
            time: 0.0,
            saved_time: 0.0,
        })
    }

    fn call<R>(
        &mut self,
        call: Call,
        f: impl FnOnce(&mut dyn Unit) -> Result<R, Error>,
    ) -> Result<R, Error> {
        let t = self.time;
        enter(self.index, call, t);
        let r = f(&mut **self.inner);
        leave();
        r.map_err(|e| Error::new(format!("at t = {t}: {e}")))
    }
}

impl Drop for Traced {
    fn drop(&mut self) {
        enter(self.index, Call::FreeInstance, self.time);
        // SAFETY: dropped exactly once, here.
        unsafe { std::mem::ManuallyDrop::drop(&mut self.inner) };
        leave();
    }
}

/// The instance's method of the same name, recorded as `Call::$call` ([`Traced::call`]).
macro_rules! traced_call {
    ($unit:ident, $call:ident, $method:ident($($arg:ident),*)) => {
        $unit.call(Call::$call, |u| u.$method($($arg),*))
    };
}

impl Unit for Traced {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        self.time = start;
        self.call(Call::SetupExperiment, |u| u.setup_experiment(start, stop))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        enter(self.index, Call::DoStep, t);
        // The algorithm prefixes a failed step with its time.
        let r = self.inner.do_step(t, h);
        leave();
        if r.is_ok() {
            self.time = t + h;
        }
        r
    }
    fn save_state(&mut self) -> Result<bool, Error> {
        let r = self.call(Call::GetFmuState, |u| u.save_state());
        self.saved_time = self.time;
        r
    }
    fn restore_state(&mut self) -> Result<(), Error> {
        self.call(Call::SetFmuState, |u| u.restore_state())?;
        self.time = self.saved_time;
        Ok(())
    }
    crate::unit_calls!(traced_call);
}

/// The plan's FMUs as recorded instances; a component is recorded by its index in `system`
/// (the whole system's plan: a run of a plan restricted to some components names the same).
pub struct TracedUnits<'a> {
    pub system: &'a Plan,
}

impl Units for TracedUnits<'_> {
    fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, Error> {
        let index = self.system.component(&plan.names[i])?;
        Ok(Box::new(Traced::new(plan, i, index)?))
    }
}
