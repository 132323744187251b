//! A worker process's side of the pool: its set-up (once, here), and how its death is told.
//!
//! A worker is in a process group of its own (a Ctrl-C at the terminal reaches the parent only,
//! which stops the workers and cleans up), dies with its parent (`PR_SET_PDEATHSIG`), writes no
//! core file, and keeps its standard output for its replies: what an FMU prints goes to
//! standard error, so that it cannot break a reply line.

use super::trace::{self, Call};
use crate::Error;
use std::os::fd::FromRawFd;
use std::os::unix::process::ExitStatusExt;
use std::path::Path;

/// The environment variable with the pid of the process that started a worker: the worker
/// stops at once if that process is already gone (it may die before `PR_SET_PDEATHSIG` is set).
pub const PARENT_PID: &str = "CRASHSIM_PARENT_PID";

/// Sets the worker up: it dies with its parent, writes no core file, and its standard output
/// goes to standard error. Returns the file the replies are written to (the standard output
/// it was started with).
pub fn prepare() -> Result<std::fs::File, Error> {
    let sys = |what: &str| {
        Error::new(format!(
            "worker: {what}: {}",
            std::io::Error::last_os_error()
        ))
    };
    // SAFETY: plain syscalls with valid arguments, on this process and its standard descriptors.
    unsafe {
        if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong) != 0 {
            return Err(sys("prctl(PR_SET_PDEATHSIG)"));
        }
        let none = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        libc::setrlimit(libc::RLIMIT_CORE, &none);
        let parent = std::env::var(PARENT_PID)
            .ok()
            .and_then(|p| p.parse::<u32>().ok());
        if parent.is_some_and(|p| p != libc::getppid() as u32) {
            return Err(Error::new("worker: the process that started it is gone"));
        }
        let fd = libc::dup(1);
        if fd < 0 || libc::dup2(2, 1) < 0 {
            return Err(sys("cannot set up its output"));
        }
        // SAFETY: `fd` was just duplicated and is owned here only.
        Ok(std::fs::File::from_raw_fd(fd))
    }
}

/// A signal's name and what it usually means.
pub fn signal_name(sig: i32) -> String {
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

/// What the death of a worker says of the job it was running: the component, the FMI call and
/// the time of its call record (`names`: the components in system order), and the exit status.
pub fn death(status: std::process::ExitStatus, record: &Path, names: &[String]) -> String {
    let how = match (status.signal(), status.code()) {
        (Some(sig), _) => signal_name(sig),
        (None, Some(c)) => format!("exit status {c} without a reply"),
        _ => "no reply".to_string(),
    };
    let comp = |c: usize| names.get(c).map(String::as_str).unwrap_or("?");
    match trace::read(record) {
        Some((Some(c), call, false, t)) => format!(
            "component {} crashed in {} at t = {t} s ({how})",
            comp(c),
            call.name()
        ),
        Some((Some(c), call, true, t)) => format!(
            "the worker process died after {} of component {} had returned, at t = {t} s ({how})",
            call.name(),
            comp(c)
        ),
        Some((None, Call::Load, _, _)) | Some((None, _, _, _)) => {
            format!("the worker process died while loading the system and its FMUs ({how})")
        }
        None => format!("the worker process died before it started ({how})"),
    }
}
