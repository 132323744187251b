//! The result folder of a study (`--out DIR`): complete or absent, one run at a time.
//!
//! A study never writes into `DIR`. It takes a lock beside it (`.DIR.crashsim.lock`), writes
//! everything into a new folder beside it (`.DIR.crashsim-<pid>/result`) and, once every scenario
//! has finished, puts that folder in place of `DIR` with one atomic `renameat2(RENAME_EXCHANGE)`
//! (or a plain rename when `DIR` does not exist). The earlier result set, swapped out, is removed
//! with the staging folder. So a reader sees the old set or the new one, never a mix, and a
//! failed, interrupted or killed run leaves `DIR` exactly as it was.
//!
//! Rename-into-place was chosen over a manifest written last: a manifest protects only the
//! readers that check it (the plotting script, a spreadsheet, `diff` do not), whereas a folder
//! that is swapped whole is right for every reader without a protocol.
//!
//! - **Lock.** `flock` on the lock file, taken without waiting: a second run refuses at once and
//!   names the first (its pid, start time and command, which the lock file holds). The kernel
//!   drops the lock when its holder dies, even by SIGKILL, so a stale lock cannot block.
//! - **Leftovers.** The staging folder of a run that was killed (SIGKILL leaves no chance to
//!   clean up) is removed by the next run into the same `DIR`, under the lock.
//! - **What is replaced, what is kept.** The files a study writes (`*.csv`, `*.ssv`,
//!   `summary.json`, `summary.md`) and the plotting script's `figures/` (drawn from them) are
//!   replaced: the new set holds exactly this run's. Other files in `DIR` (the benchmark's
//!   `bench.md`, notes) are kept: at the commit they are hard-linked into the new set (copied
//!   where links are not possible; symlinks recreated as links). A `DIR` that holds other
//!   folders, or is a symlink, is refused before anything is written, so that `--out ~` cannot
//!   swap away a home folder and a link is not silently replaced by a folder.
//! - **Symlinks inside `DIR`** are never followed: nothing is written into `DIR`, and the old
//!   set (links included) is removed without following links.
//! - **Durability.** Every file of the new set and the folder itself are `fsync`ed before the
//!   swap, and the parent folder after it.
//!
//! The temporary files of a run (the children's working files, the FMUs they unpack) are kept
//! in the staging folder too ([`ResultDir::work`]), so they go when it goes.

use crate::Error;
use std::ffi::{CString, OsStr, OsString};
use std::fs::File;
use std::io::{Seek, Write};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};

/// The entries a study writes into its result folder (and the plotting script's `figures/`,
/// drawn from them): replaced by a run. Other files are carried over ([`carry_over`]).
fn written_by_a_study(name: &OsStr, is_dir: bool) -> bool {
    let Some(name) = name.to_str() else {
        return false;
    };
    if is_dir {
        // figures/: the plotting script's; isomme/: the criteria run's ISO-MME data sets.
        return name == "figures" || name == "isomme";
    }
    name == "summary.json"
        || name == "summary.md"
        // A sweep's (crate::sweep): its table and the journal of its rows.
        || name.ends_with(".parquet")
        || name == "sweep.journal"
        || name.ends_with(".csv")
        || name.ends_with(".ssv")
}

fn io_error(what: &Path, e: std::io::Error) -> Error {
    Error::new(format!("{}: {e}", what.display()))
}

/// A result folder being written: the lock, and the staging folder that becomes `DIR` at
/// [`ResultDir::commit`]. Dropped without a commit, it removes the staging folder and releases
/// the lock, leaving `DIR` as it was.
pub struct ResultDir {
    out: PathBuf,
    parent: PathBuf,
    staging: PathBuf,
    lock: Option<Lock>,
}

impl ResultDir {
    /// Takes the lock of `out`, removes what killed runs left beside it, checks that `out` may
    /// be replaced and makes a fresh staging folder. Refuses at once if another run holds the
    /// lock.
    pub fn begin(out: &Path) -> Result<ResultDir, Error> {
        Self::begin_salvaging(out, None, &mut Vec::new())
    }

    /// [`ResultDir::begin`], and the content of the file `keep` of each staging folder that
    /// an earlier run left beside `out` (read before those folders are removed): how a sweep
    /// takes up the journal of a run that was stopped or killed
    /// ([`ResultDir::abandon_keeping`]).
    pub fn begin_keeping(out: &Path, keep: &str) -> Result<(ResultDir, Vec<Vec<u8>>), Error> {
        let mut salvaged = Vec::new();
        let dir = Self::begin_salvaging(out, Some(OsStr::new(keep)), &mut salvaged)?;
        Ok((dir, salvaged))
    }

    fn begin_salvaging(
        out: &Path,
        keep: Option<&OsStr>,
        salvaged: &mut Vec<Vec<u8>>,
    ) -> Result<ResultDir, Error> {
        let name = out
            .file_name()
            .filter(|n| *n != "." && *n != "..")
            .ok_or_else(|| {
                Error::new(format!(
                    "--out {}: give the name of a folder for the results (a study replaces that folder whole)",
                    out.display()
                ))
            })?
            .to_os_string();
        let parent = match out.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| io_error(&parent, e))?;
        let lock = Lock::take(&parent.join(hidden(&name, ".crashsim.lock")), out)?;
        let prefix = hidden(&name, ".crashsim-");
        recover_leftovers(&parent, &prefix, out, keep, salvaged)?;
        check_replaceable(out)?;
        let mut staging_name = prefix;
        staging_name.push(std::process::id().to_string());
        let staging = parent.join(staging_name);
        let dir = ResultDir {
            out: out.to_path_buf(),
            parent,
            staging,
            lock: Some(lock),
        };
        std::fs::create_dir(&dir.staging).map_err(|e| io_error(&dir.staging, e))?;
        for sub in ["result", "work"] {
            let p = dir.staging.join(sub);
            std::fs::create_dir(&p).map_err(|e| io_error(&p, e))?;
        }
        Ok(dir)
    }

    /// The folder the run writes its results into (it becomes `--out` at the commit).
    pub fn result(&self) -> PathBuf {
        self.staging.join("result")
    }

    /// A folder for the run's temporary files, removed with the staging folder.
    pub fn work(&self) -> PathBuf {
        self.staging.join("work")
    }

    /// The staging folder (the parent of [`ResultDir::result`] and [`ResultDir::work`]).
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Puts the new result set in place of `--out` atomically, removes the old set and the
    /// staging folder, and releases the lock.
    pub fn commit(mut self) -> Result<(), Error> {
        let new = self.result();
        sync_tree(&new)?;
        match std::fs::symlink_metadata(&self.out) {
            Ok(_) => {
                check_replaceable(&self.out)?;
                carry_over(&self.out, &new)?;
                exchange(&new, &self.out)?
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                std::fs::rename(&new, &self.out).map_err(|e| {
                    Error::new(format!(
                        "cannot move {} to {}: {e}",
                        new.display(),
                        self.out.display()
                    ))
                })?;
            }
            Err(e) => return Err(io_error(&self.out, e)),
        }
        sync_dir(&self.parent)?;
        // `new` now holds the old set; it goes with the staging folder.
        self.cleanup();
        Ok(())
    }

    /// Ends the run without a commit (`--out` stays as it was) but keeps the file `keep` of
    /// the staging folder for the next run into the same `--out` ([`ResultDir::begin_keeping`]
    /// reads it); everything else of the staging folder is removed and the lock released.
    pub fn abandon_keeping(mut self, keep: &str) {
        if let Ok(entries) = std::fs::read_dir(&self.staging) {
            for e in entries.flatten() {
                if e.file_name() != OsStr::new(keep) {
                    let p = e.path();
                    let _ = match e.file_type() {
                        Ok(t) if t.is_dir() => std::fs::remove_dir_all(&p),
                        _ => std::fs::remove_file(&p),
                    };
                }
            }
        }
        if let Some(mut lock) = self.lock.take() {
            lock.release();
        }
        // Nothing left for `Drop` to remove: the staging folder stays with `keep` in it.
        self.staging = PathBuf::new();
    }

    fn cleanup(&mut self) {
        if self.staging.as_os_str().is_empty() {
            return;
        }
        let _ = std::fs::remove_dir_all(&self.staging);
        if let Some(mut lock) = self.lock.take() {
            lock.release();
        }
    }
}

impl Drop for ResultDir {
    fn drop(&mut self) {
        self.cleanup();
    }
}

/// `.NAME<suffix>`.
fn hidden(name: &OsStr, suffix: &str) -> OsString {
    let mut s = OsString::from(".");
    s.push(name);
    s.push(suffix);
    s
}

/// `out` is absent, or a real folder holding only what a study writes.
fn check_replaceable(out: &Path) -> Result<(), Error> {
    let meta = match std::fs::symlink_metadata(out) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io_error(out, e)),
    };
    if meta.file_type().is_symlink() {
        let target = std::fs::read_link(out)
            .map(|t| t.display().to_string())
            .unwrap_or_else(|_| "?".into());
        return Err(Error::new(format!(
            "--out {} is a symbolic link (to {target}): a study replaces its result folder whole and follows no link; give the folder itself",
            out.display()
        )));
    }
    if !meta.is_dir() {
        return Err(Error::new(format!(
            "--out {} exists and is not a folder",
            out.display()
        )));
    }
    let mut foreign = Vec::new();
    for entry in std::fs::read_dir(out).map_err(|e| io_error(out, e))? {
        let entry = entry.map_err(|e| io_error(out, e))?;
        let t = entry.file_type().map_err(|e| io_error(&entry.path(), e))?;
        let keepable = t.is_file() || t.is_symlink();
        if !keepable && !written_by_a_study(&entry.file_name(), t.is_dir()) {
            foreign.push(format!(
                "{}{}",
                entry.file_name().to_string_lossy(),
                if t.is_dir() { "/" } else { "" }
            ));
        }
    }
    if !foreign.is_empty() {
        foreign.sort();
        let more = foreign.len().saturating_sub(5);
        foreign.truncate(5);
        return Err(Error::new(format!(
            "--out {} holds {}{} that a study does not write: a study replaces its result folder (keeping loose files), so it must not hold other folders (move those away or choose another --out)",
            out.display(),
            foreign.join(", "),
            if more > 0 { format!(" and {more} more") } else { String::new() }
        )));
    }
    Ok(())
}

/// Puts the files of the old set that a study does not write (a benchmark report, notes) into
/// the new set: hard links (the old set stays whole until the swap), copies where links fail,
/// symlinks as links (not followed).
fn carry_over(old: &Path, new: &Path) -> Result<(), Error> {
    let entries = match std::fs::read_dir(old) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io_error(old, e)),
    };
    for entry in entries {
        let entry = entry.map_err(|e| io_error(old, e))?;
        let t = entry.file_type().map_err(|e| io_error(&entry.path(), e))?;
        let name = entry.file_name();
        if written_by_a_study(&name, t.is_dir()) {
            continue;
        }
        let (from, to) = (entry.path(), new.join(&name));
        let r = if t.is_symlink() {
            std::fs::read_link(&from).and_then(|target| std::os::unix::fs::symlink(target, &to))
        } else if t.is_file() {
            std::fs::hard_link(&from, &to).or_else(|_| std::fs::copy(&from, &to).map(|_| ()))
        } else {
            continue;
        };
        r.map_err(|e| {
            Error::new(format!(
                "cannot keep {} in the new result set: {e}",
                from.display()
            ))
        })?;
    }
    Ok(())
}

/// Removes the staging folders that killed runs left beside `out` (the caller holds the lock,
/// so none of them is live). A kill between the two renames of [`exchange`]'s fallback leaves
/// the old set in `<staging>/old` and no `out`: it is put back first.
fn recover_leftovers(
    parent: &Path,
    prefix: &OsStr,
    out: &Path,
    keep: Option<&OsStr>,
    salvaged: &mut Vec<Vec<u8>>,
) -> Result<(), Error> {
    let entries = match std::fs::read_dir(parent) {
        Ok(e) => e,
        Err(e) => return Err(io_error(parent, e)),
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !name.as_bytes().starts_with(prefix.as_bytes()) {
            continue;
        }
        let path = entry.path();
        if !entry.file_type().map(|t| t.is_dir()).unwrap_or(false) {
            continue;
        }
        let old = path.join("old");
        if old.is_dir() && std::fs::symlink_metadata(out).is_err() {
            std::fs::rename(&old, out).map_err(|e| {
                Error::new(format!(
                    "cannot restore the earlier result set {} to {}: {e}",
                    old.display(),
                    out.display()
                ))
            })?;
        }
        if let Some(b) = keep.and_then(|k| std::fs::read(path.join(k)).ok()) {
            salvaged.push(b);
        }
        std::fs::remove_dir_all(&path).map_err(|e| {
            Error::new(format!(
                "cannot remove {} (left by a run that was killed): {e}",
                path.display()
            ))
        })?;
    }
    Ok(())
}

fn c_path(p: &Path) -> Result<CString, Error> {
    CString::new(p.as_os_str().as_bytes())
        .map_err(|_| Error::new(format!("{}: the path contains NUL", p.display())))
}

/// Swaps the folders `new` and `out` atomically. Where the file system cannot exchange, the
/// old set is first renamed into the staging folder (`<staging>/old`, which
/// [`recover_leftovers`] puts back if the run dies before the second rename), then `new` is
/// renamed to `out`; `new`'s path then holds the old set either way.
fn exchange(new: &Path, out: &Path) -> Result<(), Error> {
    let (a, b) = (c_path(new)?, c_path(out)?);
    // The system call, not glibc's renameat2 wrapper: that wrapper came with GLIBC 2.28, and the
    // shipped crashsim links against GLIBC 2.17 (the kernel has had the call since 3.15).
    // SAFETY: two valid C strings; renameat2 only reads them.
    let r = unsafe {
        libc::syscall(
            libc::SYS_renameat2,
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    if r == 0 {
        return Ok(());
    }
    let e = std::io::Error::last_os_error();
    if !matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS)) {
        return Err(Error::new(format!(
            "cannot put {} in place of {}: {e}",
            new.display(),
            out.display()
        )));
    }
    let old = new.with_file_name("old");
    std::fs::rename(out, &old).map_err(|e| {
        Error::new(format!(
            "cannot move {} aside to {}: {e}",
            out.display(),
            old.display()
        ))
    })?;
    std::fs::rename(new, out).map_err(|e| {
        let _ = std::fs::rename(&old, out);
        Error::new(format!(
            "cannot move {} to {}: {e}",
            new.display(),
            out.display()
        ))
    })?;
    std::fs::rename(&old, new).map_err(|e| io_error(&old, e))
}

/// `fsync` of every regular file under `dir` and of the folders. On Linux the write-back of
/// every file is started first (`sync_file_range`, a hint that does not wait), so that the
/// `fsync`s, one a file, wait for writes already under way instead of starting them one by one
/// (about half the time for a study's 86 files on ext4).
fn sync_tree(dir: &Path) -> Result<(), Error> {
    let mut files = Vec::new();
    let mut dirs = Vec::new();
    collect_tree(dir, &mut files, &mut dirs)?;
    let open: Vec<File> = files
        .iter()
        .map(|p| File::open(p).map_err(|e| io_error(p, e)))
        .collect::<Result<_, _>>()?;
    #[cfg(target_os = "linux")]
    for f in &open {
        // SAFETY: `f` is an open file; offset 0 and length 0 mean the whole file.
        unsafe { libc::sync_file_range(f.as_raw_fd(), 0, 0, libc::SYNC_FILE_RANGE_WRITE) };
    }
    for (f, p) in open.iter().zip(&files) {
        f.sync_all().map_err(|e| io_error(p, e))?;
    }
    for d in dirs.iter().rev() {
        sync_dir(d)?;
    }
    Ok(())
}

/// The regular files and the folders under `dir` (`dir` first).
fn collect_tree(
    dir: &Path,
    files: &mut Vec<PathBuf>,
    dirs: &mut Vec<PathBuf>,
) -> Result<(), Error> {
    dirs.push(dir.to_path_buf());
    for entry in std::fs::read_dir(dir).map_err(|e| io_error(dir, e))? {
        let entry = entry.map_err(|e| io_error(dir, e))?;
        let t = entry.file_type().map_err(|e| io_error(&entry.path(), e))?;
        if t.is_dir() {
            collect_tree(&entry.path(), files, dirs)?;
        } else if t.is_file() {
            files.push(entry.path());
        }
    }
    Ok(())
}

fn sync_dir(dir: &Path) -> Result<(), Error> {
    File::open(dir)
        .and_then(|f| f.sync_all())
        .map_err(|e| io_error(dir, e))
}

/// The lock of a result folder: an exclusive `flock` on `.DIR.crashsim.lock`, whose content
/// names the holder.
struct Lock {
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
    fn take(path: &Path, out: &Path) -> Result<Lock, Error> {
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
    fn release(&mut self) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_now_has_the_iso_shape() {
        let s = utc_now();
        assert_eq!(s.len(), 20, "{s}");
        assert!(s.starts_with("20") && s.ends_with('Z'), "{s}");
    }

    #[test]
    fn a_commit_replaces_the_folder_whole_and_a_drop_leaves_it() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("results");
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("summary.json"), "old").unwrap();
        std::fs::write(out.join("a.csv"), "old").unwrap();
        // Dropped without a commit: the old set stays, nothing is left beside it.
        {
            let r = ResultDir::begin(&out).unwrap();
            std::fs::write(r.result().join("summary.json"), "new").unwrap();
        }
        assert_eq!(
            std::fs::read_to_string(out.join("summary.json")).unwrap(),
            "old"
        );
        let names = |p: &Path| {
            let mut v: Vec<String> = std::fs::read_dir(p)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        };
        assert_eq!(names(d.path()), ["results"]);
        let r = ResultDir::begin(&out).unwrap();
        std::fs::write(r.result().join("summary.json"), "new").unwrap();
        r.commit().unwrap();
        assert_eq!(names(&out), ["summary.json"]);
        assert_eq!(
            std::fs::read_to_string(out.join("summary.json")).unwrap(),
            "new"
        );
        assert_eq!(names(d.path()), ["results"]);
    }

    #[test]
    fn a_second_run_is_refused_naming_the_first() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("results");
        let first = ResultDir::begin(&out).unwrap();
        let e = ResultDir::begin(&out)
            .err()
            .expect("the second run was let in");
        assert!(
            e.0.contains("another study is writing there")
                && e.0.contains(&format!("pid {}", std::process::id()))
                && e.0.contains("started 20"),
            "{e}"
        );
        drop(first);
        ResultDir::begin(&out).unwrap();
    }

    #[test]
    fn a_folder_with_other_folders_or_a_symlink_is_refused() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("home");
        std::fs::create_dir_all(out.join("projects")).unwrap();
        let e = ResultDir::begin(&out).err().unwrap();
        assert!(
            e.0.contains("projects/") && e.0.contains("does not write"),
            "{e}"
        );
        let link = d.path().join("link");
        std::os::unix::fs::symlink(&out, &link).unwrap();
        let e = ResultDir::begin(&link).err().unwrap();
        assert!(e.0.contains("symbolic link"), "{e}");
        for bad in [".", "/"] {
            let e = ResultDir::begin(Path::new(bad)).err().unwrap();
            assert!(e.0.contains("give the name of a folder"), "{e}");
        }
    }

    #[test]
    fn loose_files_are_kept_and_the_studys_own_replaced() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("results");
        std::fs::create_dir_all(out.join("figures")).unwrap();
        std::fs::write(out.join("bench.md"), "bench").unwrap();
        std::fs::write(out.join("old.csv"), "old").unwrap();
        std::fs::write(out.join("figures/fig07.png"), "old").unwrap();
        std::os::unix::fs::symlink("/nowhere", out.join("notes")).unwrap();
        let r = ResultDir::begin(&out).unwrap();
        std::fs::write(r.result().join("new.csv"), "new").unwrap();
        r.commit().unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["bench.md", "new.csv", "notes"]);
        assert_eq!(
            std::fs::read_to_string(out.join("bench.md")).unwrap(),
            "bench"
        );
        assert_eq!(
            std::fs::read_link(out.join("notes")).unwrap(),
            Path::new("/nowhere")
        );
    }

    #[test]
    fn leftovers_of_a_killed_run_are_removed_and_an_old_set_put_back() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("results");
        // A run killed between the two renames of the fallback: the old set in <staging>/old.
        let left = d.path().join(".results.crashsim-999999");
        std::fs::create_dir_all(left.join("old")).unwrap();
        std::fs::write(left.join("old/summary.json"), "old").unwrap();
        std::fs::create_dir_all(left.join("work/tmp")).unwrap();
        let r = ResultDir::begin(&out).unwrap();
        assert!(!left.exists());
        assert_eq!(
            std::fs::read_to_string(out.join("summary.json")).unwrap(),
            "old"
        );
        drop(r);
    }

    #[test]
    fn an_abandoned_run_keeps_its_journal_for_the_next_one_only() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("sweep");
        let (r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
        assert!(salvaged.is_empty());
        std::fs::write(r.staging().join("journal.jsonl"), "row 1\n").unwrap();
        std::fs::write(r.result().join("sweep.csv"), "partial").unwrap();
        let staging = r.staging().to_path_buf();
        r.abandon_keeping("journal.jsonl");
        // The staging folder holds the journal only; the lock is free; no `out`.
        let names: Vec<_> = std::fs::read_dir(&staging)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["journal.jsonl"]);
        assert!(!out.exists());
        let (r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
        assert_eq!(salvaged, [b"row 1\n".to_vec()]);
        assert!(!staging.exists() || staging == r.staging());
        r.commit().unwrap();
        // A plain begin removes such leftovers without reading them.
        let (r, _) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
        std::fs::write(r.staging().join("journal.jsonl"), "row 2\n").unwrap();
        r.abandon_keeping("journal.jsonl");
        drop(ResultDir::begin(&out).unwrap());
        let (_r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
        assert!(salvaged.is_empty());
    }
}
