//! The lock beside `--out`: one study or sweep into a folder at a time.

use super::io_error;
use crate::Error;
use std::fs::File;
use std::io::{Seek, Write};
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};

/// The lock of a result folder: an exclusive `flock` on `.DIR.crashsim.lock`, whose content
/// names the holder.
pub(super) struct Lock {
    path: PathBuf,
    file: Option<File>,
}

/// What a lock file says of its holder.
fn holder_text(path: &Path) -> String {
    // The holder writes its record right after taking the lock: read until it is there.
    for _ in 0..50 {
        if let Ok(s) = std::fs::read_to_string(path) {
            let s = s.trim();
            if !s.is_empty() {
                return s.lines().collect::<Vec<_>>().join(", ");
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    "pid unknown".into()
}

impl Lock {
    pub(super) fn take(path: &Path, out: &Path) -> Result<Lock, Error> {
        // A lock file that was unlinked by its holder between our open and our flock is not
        // the lock any more: retry on the new one.
        for _ in 0..100 {
            let mut file = std::fs::OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .mode(0o644)
                .custom_flags(libc::O_NOFOLLOW | libc::O_CLOEXEC)
                .open(path)
                .map_err(|e| io_error(path, e))?;
            // SAFETY: a valid open descriptor.
            if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } != 0 {
                let e = std::io::Error::last_os_error();
                if e.raw_os_error() == Some(libc::EWOULDBLOCK) {
                    return Err(Error::new(format!(
                        "--out {}: another study is writing there ({}); wait for it to finish or choose another --out",
                        out.display(),
                        holder_text(path)
                    )));
                }
                return Err(io_error(path, e));
            }
            let same = match (file.metadata(), std::fs::symlink_metadata(path)) {
                (Ok(a), Ok(b)) => a.ino() == b.ino() && a.dev() == b.dev(),
                _ => false,
            };
            if !same {
                continue;
            }
            let record = format!(
                "pid {}\nstarted {}\ncommand {}\n",
                std::process::id(),
                utc_now(),
                std::env::args().collect::<Vec<_>>().join(" ")
            );
            file.set_len(0)
                .and_then(|_| file.rewind())
                .and_then(|_| file.write_all(record.as_bytes()))
                .map_err(|e| io_error(path, e))?;
            return Ok(Lock {
                path: path.to_path_buf(),
                file: Some(file),
            });
        }
        Err(Error::new(format!(
            "{}: cannot take the lock (it keeps being replaced)",
            path.display()
        )))
    }

    /// Removes the lock file while holding the lock, then drops the lock.
    pub(super) fn release(&mut self) {
        if let Some(f) = self.file.take() {
            let _ = std::fs::remove_file(&self.path);
            drop(f);
        }
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        self.release();
    }
}

/// The current time as `YYYY-MM-DDTHH:MM:SSZ` (UTC).
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let (days, rem) = (secs / 86_400, secs % 86_400);
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + (m <= 2) as i64;
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}
