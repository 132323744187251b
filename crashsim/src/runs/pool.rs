//! The one worker pool of the study and the sweep: `--jobs` worker processes (`crashsim
//! sweep-worker`, the re-executed binary), each loading the system once and making one job
//! after the other, so that an FMU that crashes (a SIGSEGV in a third-party binary) fails its
//! job only.
//!
//! One line protocol: the pool writes a job (a JSON object with its `index`, and `record`: the
//! path of its call record, [`super::trace`]) as one line on the worker's standard input; the
//! worker answers with one line on its standard output, a JSON object with the same `index`.
//! A worker whose line does not come (it died, or its output ended) is killed and reaped; its
//! job's answer is [`Answer::Died`] with what its death and its call record say, and a new
//! worker takes the next jobs. A thread per slot talks to its worker; the caller's thread
//! gathers the answers and polls for a signal, on which every worker is killed.

use super::child;
use crate::Error;
use serde_json::Value;
use std::io::{BufRead, Write};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Mutex};

/// The command a worker runs: `crashsim sweep-worker --ssp SSP [--controller FMU]`.
pub const WORKER_COMMAND: &str = "sweep-worker";

/// Where and how the workers run.
pub struct Pool<'a> {
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    /// Workers at a time.
    pub jobs: usize,
    /// The call records, and the workers' `TMPDIR` (`tmp/` in it): what they unpack goes with
    /// the caller's staging folder.
    pub work: &'a Path,
    /// The components in system order (to name the one a worker died in).
    pub names: &'a [String],
}

/// A job's answer: its worker's reply line, or its worker's death.
#[derive(Debug)]
pub enum Answer {
    Reply(String),
    Died(Death),
}

/// How a worker died while making a job.
#[derive(Debug)]
pub struct Death {
    pub status: std::process::ExitStatus,
    /// What its exit status and call record say ([`child::death`]).
    pub what: String,
}

/// What the slots send: a job's index, its answer and its seconds, or an error of the pool.
type Sent = Result<(usize, Answer, f64), Error>;

/// Why the jobs stopped before their end.
#[derive(Debug)]
pub enum Stop {
    /// A signal (its number) asked to stop.
    Signal(i32),
    Error(Error),
}

impl From<Error> for Stop {
    fn from(e: Error) -> Self {
        Stop::Error(e)
    }
}

/// A job: its index (what the answer is told with) and its line, a JSON object.
pub struct Job {
    pub index: usize,
    pub line: Value,
}

impl Pool<'_> {
    /// Makes every job, `self.jobs` at a time, and tells `done(index, answer, seconds)` of each
    /// as it ends (an error there stops the jobs). `signal()` is polled every 100 ms at most.
    pub fn run(
        &self,
        jobs: Vec<Job>,
        signal: &dyn Fn() -> Option<i32>,
        done: &mut dyn FnMut(usize, Answer, f64) -> Result<(), Error>,
    ) -> Result<(), Stop> {
        let exe = std::env::current_exe().map_err(|e| {
            Error::new(format!(
                "cannot find the crashsim binary to run workers: {e}"
            ))
        })?;
        let tmp = self.work.join("tmp");
        std::fs::create_dir_all(&tmp).map_err(|e| Error::new(format!("{}: {e}", tmp.display())))?;
        let slots = self.jobs.max(1).min(jobs.len());
        let shared = Shared {
            pool: self,
            exe,
            tmp,
            queue: Mutex::new(jobs.into_iter()),
            stop: AtomicBool::new(false),
            pids: Mutex::new(Vec::new()),
        };
        let (tx, rx) = mpsc::channel();
        std::thread::scope(|s| {
            for _ in 0..slots {
                let (tx, shared) = (tx.clone(), &shared);
                s.spawn(move || shared.slot(&tx));
            }
            drop(tx);
            let r = gather(&rx, signal, done);
            if r.is_err() {
                shared.halt();
            }
            r
        })
    }
}

/// The answers as they come, until every slot has ended, a signal or an error.
fn gather(
    rx: &mpsc::Receiver<Sent>,
    signal: &dyn Fn() -> Option<i32>,
    done: &mut dyn FnMut(usize, Answer, f64) -> Result<(), Error>,
) -> Result<(), Stop> {
    loop {
        if let Some(sig) = signal() {
            return Err(Stop::Signal(sig));
        }
        match rx.recv_timeout(std::time::Duration::from_millis(100)) {
            Ok(Ok((i, answer, secs))) => done(i, answer, secs)?,
            Ok(Err(e)) => return Err(Stop::Error(e)),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => return Ok(()),
        }
    }
}

/// What the slots share.
struct Shared<'a> {
    pool: &'a Pool<'a>,
    exe: PathBuf,
    tmp: PathBuf,
    queue: Mutex<std::vec::IntoIter<Job>>,
    stop: AtomicBool,
    pids: Mutex<Vec<u32>>,
}

/// A worker process.
struct Worker {
    child: Child,
    stdin: ChildStdin,
    stdout: std::io::BufReader<ChildStdout>,
}

impl Shared<'_> {
    /// Stops the slots and kills every worker.
    fn halt(&self) {
        self.stop.store(true, Ordering::SeqCst);
        for pid in self.pids.lock().expect("pids").iter() {
            // SAFETY: kill of our own worker processes (a pid already reaped is at worst a
            // stale number; workers are reaped only by their slot, after this).
            unsafe { libc::kill(*pid as i32, libc::SIGKILL) };
        }
    }

    /// One job slot: a worker process making jobs from the queue, restarted when it dies.
    fn slot(&self, tx: &mpsc::Sender<Sent>) {
        let mut worker: Option<Worker> = None;
        while !self.stop.load(Ordering::SeqCst) {
            let Some(job) = self.queue.lock().expect("queue").next() else {
                break;
            };
            if worker.is_none() {
                match self.spawn() {
                    Ok(w) => worker = Some(w),
                    Err(e) => {
                        let _ = tx.send(Err(e));
                        break;
                    }
                }
            }
            let started = std::time::Instant::now();
            let answer =
                match self.make(worker.as_mut().expect("just started"), job.index, job.line) {
                    Ok(a) => a,
                    Err(e) => {
                        let _ = tx.send(Err(e));
                        break;
                    }
                };
            if let Answer::Died(_) = answer {
                worker = None;
            }
            if self.stop.load(Ordering::SeqCst)
                || tx
                    .send(Ok((job.index, answer, started.elapsed().as_secs_f64())))
                    .is_err()
            {
                break;
            }
        }
        if let Some(mut w) = worker {
            drop(w.stdin);
            let _ = w.child.wait();
        }
    }

    /// Hands job `index` to `w` and waits for its line, or its death.
    fn make(&self, w: &mut Worker, index: usize, mut line: Value) -> Result<Answer, Error> {
        let record = self.pool.work.join(format!("{index}.calls"));
        super::trace::create(&record)?;
        line["index"] = index.into();
        line["record"] = record.display().to_string().into();
        let mut reply = String::new();
        let ok = writeln!(w.stdin, "{line}")
            .and_then(|_| w.stdin.flush())
            .and_then(|_| w.stdout.read_line(&mut reply))
            .is_ok_and(|n| n > 0);
        let replied = ok
            && serde_json::from_str::<Value>(&reply)
                .is_ok_and(|v| v.get("index").and_then(Value::as_u64) == Some(index as u64));
        if replied {
            return Ok(Answer::Reply(reply));
        }
        let _ = w.child.kill();
        let status = w
            .child
            .wait()
            .map_err(|e| Error::new(format!("waiting for a worker process: {e}")))?;
        let what = child::death(status, &record, self.pool.names);
        Ok(Answer::Died(Death { status, what }))
    }

    fn spawn(&self) -> Result<Worker, Error> {
        let mut cmd = Command::new(&self.exe);
        cmd.arg(WORKER_COMMAND).arg("--ssp").arg(self.pool.ssp);
        if let Some(c) = self.pool.controller {
            cmd.arg("--controller").arg(c);
        }
        let mut child = cmd
            .env("TMPDIR", &self.tmp)
            .env(child::PARENT_PID, std::process::id().to_string())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .process_group(0)
            .spawn()
            .map_err(|e| {
                Error::new(format!(
                    "cannot start a worker process ({}): {e}",
                    self.exe.display()
                ))
            })?;
        self.pids.lock().expect("pids").push(child.id());
        Ok(Worker {
            stdin: child.stdin.take().expect("piped"),
            stdout: std::io::BufReader::new(child.stdout.take().expect("piped")),
            child,
        })
    }
}
