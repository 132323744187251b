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
use std::ffi::{OsStr, OsString};
use std::os::unix::ffi::OsStrExt;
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

mod fsops;
mod lock;
#[cfg(test)]
mod tests;

use fsops::{exchange, sync_dir, sync_tree};
pub use lock::utc_now;
use lock::Lock;
