//! The master runs FMI 3.0 components (`dist/fmi3/*.fmu`, the same libraries as the FMI 2.0
//! editions through their `fmi3*` functions), alone or mixed with FMI 2.0 ones.
//!
//! FMI 3.0 Co-Simulation has no input derivatives; the occupant's FMI 3.0 edition takes them as
//! the inputs `der(u)` (their `derivative` attribute names `u`), which the master sets where it
//! calls `fmi2SetRealInputDerivatives` on the FMI 2.0 edition. So the expectation is the
//! strictest: the study of the FMI 3.0 system, and of a system mixing the editions, writes the
//! FMI 2.0 study's bytes.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn dist(rel: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../dist")
        .join(rel);
    assert!(
        p.exists(),
        "{} is missing: run ./build.sh first",
        p.display()
    );
    p
}

/// `crashsim study --ssp SSP --out OUT`, which must succeed.
fn study(ssp: &Path, out: &Path) {
    let o = Command::new(env!("CARGO_BIN_EXE_crashsim"))
        .args(["study", "--ssp"])
        .arg(ssp)
        .arg("--out")
        .arg(out)
        .env("CRASHSIM_QUIET", "1")
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "crashsim study --ssp {}: {}",
        ssp.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Every CSV and summary.json of result folder `a` has the same bytes in `b`; how many.
fn same_results(a: &Path, b: &Path) -> usize {
    let mut n = 0;
    for e in std::fs::read_dir(a).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_str().unwrap().to_string();
        if name.ends_with(".csv") || name == "summary.json" {
            let (x, y) = (
                std::fs::read(&p).unwrap(),
                std::fs::read(b.join(&name)).unwrap(),
            );
            assert!(x == y, "{name}: {} and {} differ", a.display(), b.display());
            n += 1;
        }
    }
    n
}

#[test]
fn the_study_of_fmi3_fmus_and_of_mixed_editions_writes_the_fmi2_studys_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let out = |n: &str| tmp.path().join(n);
    study(&common::dist_ssp(), &out("fmi2"));
    study(&dist("fmi3/crash.ssp"), &out("fmi3"));
    // A mixed system: the FMI 2.0 controller and vehicle with the FMI 3.0 occupant.
    let mixed = common::unpacked();
    std::fs::copy(
        dist("fmi3/occupant.fmu"),
        mixed.path().join("resources/occupant.fmu"),
    )
    .unwrap();
    study(mixed.path(), &out("mixed"));
    let n = same_results(&out("fmi2"), &out("fmi3"));
    assert!(n >= 7, "only {n} result files compared");
    assert_eq!(same_results(&out("fmi2"), &out("mixed")), n);
}

#[test]
fn an_fmi3_description_looks_for_its_binary_in_the_fmi3_platform_folder() {
    let sys = common::unpacked();
    let fmu = sys.path().join("resources/vehicle.fmu");
    // The FMI 3.0 description on the FMI 2.0 edition's archive: its binary folder is linux64,
    // where FMI 3.0 looks in x86_64-linux.
    let md3 = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmu-vehicle/fmi3/modelDescription.xml"),
    )
    .unwrap();
    common::rewrite_model_description(&dist("vehicle.fmu"), &fmu, |_| md3.clone());
    let o = Command::new(env!("CARGO_BIN_EXE_crashsim"))
        .args(["study", "--only", "validation", "--ssp"])
        .arg(sys.path())
        .arg("--out")
        .arg(sys.path().join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("it holds no binary for this platform (binaries/x86_64-linux/vehicle.so)"),
        "{err}"
    );
}
