//! Helpers of the crashsim integration tests: the packaged system (`dist/crash.ssp`, run
//! `./build.sh` first), unpacked into a temporary folder, and edits of its files and of the
//! modelDescription inside an FMU.

#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// `dist/crash.ssp`.
pub fn dist_ssp() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist/crash.ssp");
    assert!(
        p.exists(),
        "{} is missing: run ./build.sh first",
        p.display()
    );
    p
}

/// The packaged system unzipped into a temporary folder (`System::read` and `--ssp` take
/// folders too).
pub fn unpacked() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let f = std::fs::File::open(dist_ssp()).unwrap();
    zip::ZipArchive::new(f)
        .unwrap()
        .extract(dir.path())
        .unwrap();
    dir
}

/// Replaces the first `from` in the text file `p` by `to` (which must be there).
pub fn edit(p: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(p).unwrap();
    assert!(text.contains(from), "{} has no {from:?}", p.display());
    std::fs::write(p, text.replacen(from, to, 1)).unwrap();
}

/// Writes to `out` the FMU `src` with its modelDescription.xml passed through `f`.
pub fn rewrite_model_description(src: &Path, out: &Path, f: impl Fn(String) -> String) {
    let bytes = std::fs::read(src).unwrap();
    let mut zin = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let mut z = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for i in 0..zin.len() {
        let mut e = zin.by_index(i).unwrap();
        let name = e.name().to_string();
        let mut data = Vec::new();
        e.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            data = f(String::from_utf8(data).unwrap()).into_bytes();
        }
        z.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(&data).unwrap();
    }
    z.finish().unwrap();
}

/// Changes the first character of the guid in the modelDescription of the unpacked system's
/// controller FMU (`dir/resources/abs.fmu`), in place.
pub fn edit_controller_guid(dir: &Path) {
    let fmu = dir.join("resources/abs.fmu");
    let tmp = dir.join("abs-edited.fmu");
    rewrite_model_description(&fmu, &tmp, |md| {
        let at = md.find("guid=\"").expect("a guid") + 6;
        format!("{}0{}", &md[..at], &md[at + 1..])
    });
    std::fs::rename(&tmp, &fmu).unwrap();
}

/// The text without its `<ScalarVariable name="NAME" ...>...</ScalarVariable>`.
pub fn without_variable(md: &str, name: &str) -> String {
    let start = md
        .find(&format!("<ScalarVariable name=\"{name}\""))
        .unwrap_or_else(|| panic!("no variable {name}"));
    let end = start + md[start..].find("</ScalarVariable>").unwrap() + "</ScalarVariable>".len();
    format!("{}{}", &md[..start], &md[end..])
}
