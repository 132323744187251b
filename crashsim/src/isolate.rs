//! The scenarios of a study in child processes, so that an FMU that crashes (a SIGSEGV in a
//! third-party binary) fails its scenario only.
//!
//! The study ([`crate::batch`]) re-executes the `crashsim` binary with the hidden command
//! [`CHILD_COMMAND`], one worker per job slot, and hands each worker job files ([`Job`]: the
//! system, the scenario, where to write) one at a time, a path a line on its standard input.
//! The worker loads the system once, runs each scenario with
//! [`crate::study::run_scenario_through`] (the same code, the same FMI calls in the same order
//! as in-process: the results are bit-identical) and writes a report per job: the outcome,
//! every `f64` as its bits, or the error. A worker that dies fails the scenario it was running;
//! a new worker takes the next ones.
//!
//! Before each FMI call, the child records the component, the call and the simulation time in
//! a small file it maps shared ([`trace`]); the parent reads it when a child dies by a signal
//! or exits without a report, and names the component, the last FMI call and the time.
//!
//! A child is in a process group of its own (a Ctrl-C at the terminal reaches the parent only,
//! which stops the children and cleans up), dies with its parent (`PR_SET_PDEATHSIG`), writes no
//! core file, and unpacks its FMUs under the study's staging folder (`TMPDIR`).

use crate::cosim::Plan;
use crate::fmu::Instance;
use crate::scenario::Scenario;
use crate::ssd::System;
use crate::study::{self, Outcome, Peak, Resolved, PEAKS};
use crate::unit::Unit;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::os::fd::AsFd;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// The hidden command of a worker: `crashsim __run-scenario`, job file paths on its standard
/// input.
pub const CHILD_COMMAND: &str = "__run-scenario";

/// What a child runs.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Job {
    /// The parent's pid: the child stops at once if its parent is gone.
    pub parent_pid: u32,
    pub ssp: PathBuf,
    pub controller: Option<PathBuf>,
    pub scenario: Scenario,
    pub step: Option<f64>,
    /// Whether the criteria run is made.
    pub criteria: study::Criteria,
    pub csv: PathBuf,
    /// Where the child writes its [`Report`].
    pub report: PathBuf,
    /// The child's call record ([`trace`]).
    pub trace: PathBuf,
}

/// An [`Outcome`] with every `f64` as its bits (JSON has no NaN or infinities; bits also make
/// the round trip exact by construction).
#[derive(Debug, Serialize, Deserialize)]
struct WireOutcome {
    scenario: Scenario,
    v0: u64,
    barrier_distance: u64,
    impact_speed: u64,
    iterations: u32,
    /// (value, time) in [`PEAKS`] order.
    peaks: Vec<(u64, u64)>,
    energy_residual: u64,
    rebound_speed: u64,
    case_applied: bool,
    /// The criteria JSON as the study made it (serde_json keeps its floats exact).
    criteria: Option<serde_json::Value>,
}

impl WireOutcome {
    fn of(o: &Outcome) -> WireOutcome {
        WireOutcome {
            scenario: o.scenario.clone(),
            v0: o.resolved.v0.to_bits(),
            barrier_distance: o.resolved.barrier_distance.to_bits(),
            impact_speed: o.resolved.impact_speed.to_bits(),
            iterations: o.resolved.iterations,
            peaks: o
                .peaks
                .iter()
                .map(|(_, p)| (p.value.to_bits(), p.time.to_bits()))
                .collect(),
            energy_residual: o.energy_residual.to_bits(),
            rebound_speed: o.rebound_speed.to_bits(),
            case_applied: o.case_applied,
            criteria: o.criteria.clone(),
        }
    }

    fn outcome(self) -> Result<Outcome, String> {
        if self.peaks.len() != PEAKS.len() {
            return Err(format!(
                "the report has {} peaks, not {}",
                self.peaks.len(),
                PEAKS.len()
            ));
        }
        Ok(Outcome {
            scenario: self.scenario,
            resolved: Resolved {
                v0: f64::from_bits(self.v0),
                barrier_distance: f64::from_bits(self.barrier_distance),
                impact_speed: f64::from_bits(self.impact_speed),
                iterations: self.iterations,
            },
            peaks: PEAKS
                .iter()
                .zip(self.peaks)
                .map(|(q, (v, t))| {
                    (
                        q.key,
                        Peak {
                            value: f64::from_bits(v),
                            time: f64::from_bits(t),
                        },
                    )
                })
                .collect(),
            energy_residual: f64::from_bits(self.energy_residual),
            rebound_speed: f64::from_bits(self.rebound_speed),
            case_applied: self.case_applied,
            criteria: self.criteria,
        })
    }
}

/// What a child reports.
#[derive(Debug, Serialize, Deserialize)]
enum Report {
    Done(WireOutcome),
    Failed(String),
}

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

/// The record of the last FMI call of a child: four `u64` words in a file mapped shared, so
/// that they survive the child's death by any signal. Word 0 is [`trace::MAGIC`], word 1 the
/// component index ([`trace::NO_COMPONENT`] while loading), word 2 the [`Call`] code with
/// [`trace::RETURNED`] set once the call has returned, word 3 the simulation time's bits.
pub mod trace {
    use super::Call;
    use crate::Error;
    use std::os::unix::io::AsRawFd;
    use std::path::Path;
    use std::sync::atomic::{AtomicPtr, AtomicU64, Ordering};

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
        std::fs::write(path, vec![0u8; LEN])
            .map_err(|e| Error::new(format!("{}: {e}", path.display())))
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
}

/// An FMU instance whose calls are recorded ([`trace`]); errors of calls other than
/// `fmi2DoStep` (which the algorithm dates itself) get the simulation time.
struct Traced<'p> {
    inner: std::mem::ManuallyDrop<Instance<'p>>,
    index: u64,
    /// The instance's simulation time: the start, then the end of each step done.
    time: f64,
    /// The time of the state saved last.
    saved_time: f64,
}

impl<'p> Traced<'p> {
    /// Instantiates component `i` of `plan`, recorded as component `index` of the system.
    fn new(plan: &'p Plan, i: usize, index: usize) -> Result<Traced<'p>, Error> {
        trace::enter(index as u64, Call::Instantiate, 0.0);
        let inner = Instance::new(&plan.fmus[i], &plan.names[i], false)?;
        trace::leave();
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
        f: impl FnOnce(&mut Instance<'p>) -> Result<R, Error>,
    ) -> Result<R, Error> {
        let t = self.time;
        trace::enter(self.index, call, t);
        let r = f(&mut self.inner);
        trace::leave();
        r.map_err(|e| Error::new(format!("at t = {t}: {e}")))
    }
}

impl Drop for Traced<'_> {
    fn drop(&mut self) {
        trace::enter(self.index, Call::FreeInstance, self.time);
        // SAFETY: dropped exactly once, here.
        unsafe { std::mem::ManuallyDrop::drop(&mut self.inner) };
        trace::leave();
    }
}

/// The instance's method of the same name, recorded as `Call::$call` ([`Traced::call`]).
macro_rules! traced_call {
    ($unit:ident, $call:ident, $method:ident($($arg:ident),*)) => {
        $unit.call(Call::$call, |u| u.$method($($arg),*))
    };
}

impl Unit for Traced<'_> {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        self.time = start;
        self.call(Call::SetupExperiment, |u| u.setup_experiment(start, stop))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        trace::enter(self.index, Call::DoStep, t);
        // The algorithm prefixes a failed step with its time.
        let r = Unit::do_step(&mut *self.inner, t, h);
        trace::leave();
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
    crate::unit::unit_calls!(traced_call);
}

/// Settings of the process a child runs in: it dies with its parent and writes no core file.
fn prepare_child(parent_pid: u32) -> Result<(), Error> {
    // SAFETY: plain syscalls with valid arguments.
    unsafe {
        if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong) != 0 {
            return Err(Error::new(format!(
                "prctl(PR_SET_PDEATHSIG): {}",
                std::io::Error::last_os_error()
            )));
        }
        let none = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        libc::setrlimit(libc::RLIMIT_CORE, &none);
        // The parent may have died before PR_SET_PDEATHSIG was set.
        if libc::getppid() as u32 != parent_pid {
            return Err(Error::new("the study that started this process is gone"));
        }
    }
    Ok(())
}

fn read_job(path: &Path) -> Result<Job, Error> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| Error::new(format!("{}: {e}", path.display())))
}

/// Loads the system of a job (as the parent did).
fn load_plan(job: &Job) -> Result<Plan, Error> {
    let mut system = System::read(&job.ssp)?;
    if let Some(c) = &job.controller {
        system.replace_fmu("controller", c)?;
    }
    Plan::new(&system)
}

/// Runs the job in this process with `plan` (its system, loaded once per worker).
fn run_job(job: &Job, plan: &Plan) -> Result<Outcome, Error> {
    // The scenario runs on a thread of its own while the FMUs stay loaded, as in-process
    // studies run: the FMUs' thread-local memory is released when the thread ends, while
    // their libraries are still loaded.
    let run = std::thread::scope(|s| {
        s.spawn(|| {
            study::run_scenario_recorded(
                plan,
                &job.scenario,
                Some(&job.csv),
                job.step,
                job.criteria,
                &mut |p, i| {
                    // The record names components by their index in the whole system.
                    let index = plan.component(&p.names[i])?;
                    Ok(Box::new(Traced::new(p, i, index)?))
                },
            )
        })
        .join()
    });
    run.unwrap_or_else(|_| Err(Error::new("the master panicked (its message is above)")))
}

/// `err` prefixed with `scenario <id>: ` unless it already is.
fn in_scenario(id: &str, err: &str) -> String {
    let prefix = format!("scenario {id}: ");
    if err.starts_with(&prefix) {
        err.to_string()
    } else {
        format!("{prefix}{err}")
    }
}

/// Writes the report of a job (atomically: the parent takes a report file as finished).
fn write_report(job: &Job, report: &Report) -> Result<(), String> {
    let text = serde_json::to_string(report).expect("a report serializes");
    let tmp = job.report.with_extension("tmp");
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, &job.report))
        .map_err(|e| format!("{}: {e}", job.report.display()))
}

/// The worker's `main`: `crashsim __run-scenario` reads job files from its standard input,
/// one path a line, and runs each, writing its report, until its input ends. The system is
/// loaded once, with the first job (every job of a study has the same). Returns the exit
/// status (0 once the input has ended).
pub fn child_main() -> i32 {
    crate::logging::init();
    let mut plan: Option<Plan> = None;
    let mut prepared = false;
    for line in std::io::stdin().lines() {
        let Ok(line) = line else { break };
        if line.is_empty() {
            continue;
        }
        let job = match read_job(Path::new(&line)) {
            Ok(j) => j,
            Err(e) => {
                eprintln!("crashsim {CHILD_COMMAND}: {e}");
                return 2;
            }
        };
        if !prepared {
            if let Err(e) = prepare_child(job.parent_pid) {
                eprintln!("crashsim {CHILD_COMMAND}: {e}");
                return 2;
            }
            prepared = true;
        }
        let outcome = trace::open(&job.trace).and_then(|()| {
            if plan.is_none() {
                plan = Some(load_plan(&job)?);
            }
            run_job(&job, plan.as_ref().expect("just loaded"))
        });
        let report = match outcome {
            Ok(o) => Report::Done(WireOutcome::of(&o)),
            Err(e) => Report::Failed(in_scenario(&job.scenario.id, &e.0)),
        };
        if let Err(e) = write_report(&job, &report) {
            eprintln!("crashsim {CHILD_COMMAND}: {e}");
            return 2;
        }
    }
    0
}

/// If this process was started as a study's worker (`crashsim __run-scenario`), runs it and
/// returns the exit status; else `None`. Called first in `main`, before the command line is
/// parsed.
pub fn child_main_if_asked() -> Option<i32> {
    let mut args = std::env::args_os().skip(1);
    if args.next().as_deref() != Some(std::ffi::OsStr::new(CHILD_COMMAND)) {
        return None;
    }
    Some(child_main())
}

/// What to run the scenarios of a study with.
pub struct Spec<'a> {
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    pub step: Option<f64>,
    /// Whether each scenario's criteria run is made.
    pub criteria: study::Criteria,
    /// Children at a time.
    pub jobs: usize,
    /// Component names, in the plan's order (to name the one a crash was in).
    pub names: &'a [String],
    /// Where the CSVs go (`<id>.csv`).
    pub result: &'a Path,
    /// Job, report and record files, and the children's `TMPDIR`.
    pub work: &'a Path,
}

/// A job a worker runs.
struct Running {
    index: usize,
    job: Job,
    started: std::time::Instant,
}

/// A worker process (`crashsim __run-scenario`) and the job it runs, if any.
struct Worker {
    child: Child,
    stdin: Option<std::process::ChildStdin>,
    job: Option<Running>,
}

/// The workers; whichever way [`run_all`] returns, the ones still running are killed and
/// reaped.
struct Pool(Vec<Worker>);

impl Drop for Pool {
    fn drop(&mut self) {
        for w in &mut self.0 {
            let _ = w.child.kill();
            let _ = w.child.wait();
        }
    }
}

/// A scenario's result: its outcome, or its error (which names the scenario).
pub type ScenarioResult = Result<Outcome, String>;

/// Why a study stopped before its end.
#[derive(Debug)]
pub enum Stop {
    /// A signal (its number) asked the study to stop.
    Signal(i32),
    Error(Error),
}

impl From<Error> for Stop {
    fn from(e: Error) -> Self {
        Stop::Error(e)
    }
}

/// Runs every scenario in a worker process, `spec.jobs` workers at a time, and returns each
/// one's outcome or error (in the order of `list`). A worker runs one scenario after the other
/// (it loads the system once); one that dies fails the scenario it was running, and a new
/// worker takes the next ones. `signal()` is polled: once it gives a signal, the workers are
/// killed and the study stops. `done(i, result, seconds)` is told of each scenario as it
/// finishes.
pub fn run_all(
    spec: &Spec,
    list: &[Scenario],
    signal: &dyn Fn() -> Option<i32>,
    done: &mut dyn FnMut(usize, &ScenarioResult, f64),
) -> Result<Vec<ScenarioResult>, Stop> {
    let exe = std::env::current_exe().map_err(|e| {
        Error::new(format!(
            "cannot find the crashsim binary to run scenarios: {e}"
        ))
    })?;
    let tmp = spec.work.join("tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| Error::new(format!("{}: {e}", tmp.display())))?;
    let mut results: Vec<Option<ScenarioResult>> = (0..list.len()).map(|_| None).collect();
    let mut pool = Pool(Vec::new());
    let mut next = 0;
    let jobs = spec.jobs.max(1);
    loop {
        if let Some(sig) = signal() {
            // The pool kills the workers.
            return Err(Stop::Signal(sig));
        }
        while next < list.len() {
            let k = match pool.0.iter().position(|w| w.job.is_none()) {
                Some(k) => k,
                None if pool.0.len() < jobs => {
                    pool.0.push(spawn(&exe, &tmp, &list[next])?);
                    pool.0.len() - 1
                }
                None => break,
            };
            if let Err(e) = assign(spec, &mut pool.0[k], next, &list[next]) {
                // The worker is gone (its input is closed): a new one takes the job.
                let mut w = pool.0.swap_remove(k);
                let _ = w.child.kill();
                let _ = w.child.wait();
                let mut fresh = spawn(&exe, &tmp, &list[next])?;
                assign(spec, &mut fresh, next, &list[next]).map_err(|_| e)?;
                pool.0.push(fresh);
            }
            next += 1;
        }
        if next >= list.len() && pool.0.iter().all(|w| w.job.is_none()) {
            break;
        }
        let mut finished = false;
        let mut k = 0;
        while k < pool.0.len() {
            let w = &mut pool.0[k];
            let Some(r) = &w.job else {
                k += 1;
                continue;
            };
            let result = if r.job.report.exists() {
                read_report(w.job.as_ref().expect("a job"))
            } else {
                let status = w
                    .child
                    .try_wait()
                    .map_err(|e| Error::new(format!("waiting for a scenario's process: {e}")))?;
                let Some(status) = status else {
                    k += 1;
                    continue;
                };
                // The worker is dead: its scenario fails with what its death says (unless
                // its report made it out), and the worker goes.
                let r = w.job.as_ref().expect("a job");
                let result = if r.job.report.exists() {
                    read_report(r)
                } else {
                    collect(spec, r, status)
                };
                let mut gone = pool.0.swap_remove(k);
                let r = gone.job.take().expect("a job");
                finish(r, result, &mut results, done);
                finished = true;
                continue;
            };
            let r = w.job.take().expect("a job");
            finish(r, result, &mut results, done);
            finished = true;
            k += 1;
        }
        if !finished {
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
    }
    // The workers' input ends: they exit.
    for w in &mut pool.0 {
        drop(w.stdin.take());
        let _ = w.child.wait();
    }
    pool.0.clear();
    Ok(results
        .into_iter()
        .map(|r| r.expect("every scenario ran"))
        .collect())
}

/// Records the result of a finished job.
fn finish(
    r: Running,
    result: ScenarioResult,
    results: &mut [Option<ScenarioResult>],
    done: &mut dyn FnMut(usize, &ScenarioResult, f64),
) {
    if result.is_err() {
        // A failed scenario has no results: its partial CSV goes.
        let _ = std::fs::remove_file(&r.job.csv);
    }
    done(r.index, &result, r.started.elapsed().as_secs_f64());
    results[r.index] = Some(result);
}

/// Starts a worker.
fn spawn(exe: &Path, tmp: &Path, scenario: &Scenario) -> Result<Worker, Error> {
    // The child's stdout goes to our stderr: our stdout is the summary.
    let stdout = std::io::stderr()
        .as_fd()
        .try_clone_to_owned()
        .map(Stdio::from)
        .unwrap_or_else(|_| Stdio::null());
    let mut child = Command::new(exe)
        .arg(CHILD_COMMAND)
        .env("TMPDIR", tmp)
        .stdin(Stdio::piped())
        .stdout(stdout)
        .process_group(0)
        .spawn()
        .map_err(|e| {
            Error::new(format!(
                "scenario {}: cannot start its process ({}): {e}",
                scenario.id,
                exe.display()
            ))
        })?;
    Ok(Worker {
        stdin: child.stdin.take(),
        child,
        job: None,
    })
}

/// Writes the job of scenario `i` and hands it to the idle worker `w`.
fn assign(spec: &Spec, w: &mut Worker, i: usize, scenario: &Scenario) -> Result<(), Error> {
    use std::io::Write as _;
    let job = Job {
        parent_pid: std::process::id(),
        ssp: spec.ssp.to_path_buf(),
        controller: spec.controller.map(Path::to_path_buf),
        scenario: scenario.clone(),
        step: spec.step,
        criteria: spec.criteria,
        csv: spec.result.join(format!("{}.csv", scenario.id)),
        report: spec.work.join(format!("{i}.report.json")),
        trace: spec.work.join(format!("{i}.calls")),
    };
    let job_path = spec.work.join(format!("{i}.job.json"));
    let text = serde_json::to_string(&job).expect("a job serializes");
    std::fs::write(&job_path, text)
        .map_err(|e| Error::new(format!("{}: {e}", job_path.display())))?;
    trace::create(&job.trace)?;
    let line = format!("{}\n", job_path.display());
    w.stdin
        .as_mut()
        .ok_or_else(|| Error::new("the worker's input is closed"))?
        .write_all(line.as_bytes())
        .and_then(|()| w.stdin.as_mut().expect("open").flush())
        .map_err(|e| {
            Error::new(format!(
                "scenario {}: cannot hand it to its process: {e}",
                scenario.id
            ))
        })?;
    w.job = Some(Running {
        index: i,
        job,
        started: std::time::Instant::now(),
    });
    Ok(())
}

/// A signal's name and what it usually means.
pub(crate) fn signal_name(sig: i32) -> String {
    let what = match sig {
        libc::SIGSEGV => "SIGSEGV, invalid memory access",
        libc::SIGBUS => "SIGBUS, bus error",
        libc::SIGFPE => "SIGFPE, arithmetic fault",
        libc::SIGILL => "SIGILL, illegal instruction",
        libc::SIGABRT => "SIGABRT, aborted",
        libc::SIGKILL => "SIGKILL, killed (out of memory?)",
        libc::SIGTERM => "SIGTERM, terminated",
        _ => "",
    };
    if what.is_empty() {
        format!("signal {sig}")
    } else {
        format!("signal {sig}, {what}")
    }
}

/// The outcome in the report of a finished job.
fn read_report(r: &Running) -> ScenarioResult {
    let id = &r.job.scenario.id;
    match std::fs::read_to_string(&r.job.report)
        .map_err(|e| e.to_string())
        .and_then(|t| serde_json::from_str::<Report>(&t).map_err(|e| e.to_string()))
    {
        Ok(Report::Done(w)) => w
            .outcome()
            .map_err(|e| in_scenario(id, &format!("bad report: {e}"))),
        Ok(Report::Failed(e)) => Err(e),
        Err(e) => Err(in_scenario(
            id,
            &format!(
                "its process wrote no readable report ({}: {e})",
                r.job.report.display()
            ),
        )),
    }
}

/// The outcome of the job of a worker that died without its report: what its death says.
fn collect(spec: &Spec, r: &Running, status: std::process::ExitStatus) -> ScenarioResult {
    let id = &r.job.scenario.id;
    let how = match (status.signal(), status.code()) {
        (Some(sig), _) => signal_name(sig),
        (None, Some(c)) => format!("exit status {c} without a report"),
        _ => "no report".to_string(),
    };
    let what = match trace::read(&r.job.trace) {
        Some((Some(c), call, false, t)) => {
            let comp = spec.names.get(c).map(String::as_str).unwrap_or("?");
            format!(
                "component {comp} crashed in {} at t = {t} s ({how})",
                call.name()
            )
        }
        Some((Some(c), call, true, t)) => {
            let comp = spec.names.get(c).map(String::as_str).unwrap_or("?");
            format!(
                "the scenario's process died after {} of component {comp} had returned, at t = {t} s ({how})",
                call.name()
            )
        }
        Some((None, _, _, _)) => {
            format!("the scenario's process died while loading the system and its FMUs ({how})")
        }
        None => format!("the scenario's process died before it started ({how})"),
    };
    Err(in_scenario(id, &what))
}
