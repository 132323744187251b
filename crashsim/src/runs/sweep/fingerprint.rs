//! The fingerprint of a system's files: what a row's key says it was made with.

use crate::Error;
use std::path::{Path, PathBuf};

/// A 64-bit FNV-1a hash of the system's files (the .ssp archive, or every file under the
/// folder, in name order) and of the replacing controller FMU, as 16 hex digits: a row made
/// with other FMUs is not taken up.
pub fn fingerprint(ssp: &Path, controller: Option<&Path>) -> Result<String, Error> {
    fn add(h: &mut u64, bytes: &[u8]) {
        for b in bytes {
            *h ^= u64::from(*b);
            *h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn walk(h: &mut u64, p: &Path, rel: &Path) -> Result<(), Error> {
        let io = |e: std::io::Error| Error::new(format!("{}: {e}", p.display()));
        if p.is_dir() {
            let mut names: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(io)?
                .map(|e| e.map(|e| e.path()).map_err(io))
                .collect::<Result<_, _>>()?;
            names.sort();
            for q in names {
                let r = rel.join(q.file_name().unwrap_or_default());
                walk(h, &q, &r)?;
            }
        } else {
            add(h, rel.as_os_str().as_encoded_bytes());
            add(h, &std::fs::read(p).map_err(io)?);
        }
        Ok(())
    }
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    walk(&mut h, ssp, Path::new(""))?;
    if let Some(c) = controller {
        walk(&mut h, c, Path::new("controller"))?;
    }
    Ok(format!("{h:016x}"))
}
