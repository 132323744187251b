//! The file-system calls of a commit: C paths, the atomic exchange, and the syncs.

use super::io_error;
use crate::Error;
use std::ffi::CString;
use std::fs::File;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};

pub(super) fn c_path(p: &Path) -> Result<CString, Error> {
    CString::new(p.as_os_str().as_bytes())
        .map_err(|_| Error::new(format!("{}: the path contains NUL", p.display())))
}

/// Swaps the folders `new` and `out` atomically. Where the file system cannot exchange, the
/// old set is first renamed into the staging folder (`<staging>/old`, which
/// [`recover_leftovers`] puts back if the run dies before the second rename), then `new` is
/// renamed to `out`; `new`'s path then holds the old set either way.
pub(super) fn exchange(new: &Path, out: &Path) -> Result<(), Error> {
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
pub(super) fn sync_tree(dir: &Path) -> Result<(), Error> {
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

pub(super) fn sync_dir(dir: &Path) -> Result<(), Error> {
    File::open(dir)
        .and_then(|f| f.sync_all())
        .map_err(|e| io_error(dir, e))
}
