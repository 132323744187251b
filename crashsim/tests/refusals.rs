//! The master refuses bad systems before any step, with a message that names the problem.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh` first).

use crashsim::cosim::Plan;
use crashsim::ssd::System;
use std::io::Write;
use std::path::{Path, PathBuf};

fn dist_ssp() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist/crash.ssp");
    assert!(
        p.exists(),
        "{} is missing: run ./build.sh first",
        p.display()
    );
    p
}

/// The packaged system unzipped into a temporary folder (System::read takes folders too).
fn unpacked() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let f = std::fs::File::open(dist_ssp()).unwrap();
    zip::ZipArchive::new(f)
        .unwrap()
        .extract(dir.path())
        .unwrap();
    dir
}

fn edit_ssd(dir: &Path, from: &str, to: &str) {
    let p = dir.join("SystemStructure.ssd");
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains(from), "the SSD has no {from:?}");
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
}

fn plan_error(dir: &Path) -> String {
    match System::read(dir).and_then(|s| Plan::new(&s)) {
        Ok(_) => panic!("the system was accepted"),
        Err(e) => e.0,
    }
}

#[test]
fn the_packaged_system_is_accepted() {
    let s = System::read(&dist_ssp()).unwrap();
    let plan = Plan::new(&s).unwrap();
    assert_eq!(plan.names, ["controller", "vehicle", "occupant"]);
    assert_eq!(s.connections.len(), 17);
}

#[test]
fn missing_fmu_file() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"source="resources/abs.fmu""#,
        r#"source="resources/nowhere.fmu""#,
    );
    let e = plan_error(d.path());
    assert!(
        e.contains("component controller")
            && e.contains("nowhere.fmu")
            && e.contains("no such file"),
        "{e}"
    );
}

#[test]
fn corrupt_fmu_zip() {
    let d = unpacked();
    std::fs::write(
        d.path().join("resources/abs.fmu"),
        b"this is not a zip archive",
    )
    .unwrap();
    let e = plan_error(d.path());
    assert!(e.contains("abs.fmu") && e.contains("cannot import"), "{e}");
}

#[test]
fn model_description_that_does_not_parse() {
    let d = unpacked();
    let f = std::fs::File::create(d.path().join("resources/abs.fmu")).unwrap();
    let mut z = zip::ZipWriter::new(f);
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.write_all(b"<fmiModelDescription fmiVersion=\"2.0\" <<< broken")
        .unwrap();
    z.finish().unwrap();
    let e = plan_error(d.path());
    assert!(e.contains("abs.fmu") && e.contains("cannot import"), "{e}");
}

#[test]
fn connection_to_a_variable_that_does_not_exist() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="v""#,
        r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="speed""#,
    );
    let e = plan_error(d.path());
    assert!(e.contains("controller has no variable speed"), "{e}");
}

#[test]
fn connection_with_the_wrong_causality() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="v""#,
        r#"startElement="vehicle" startConnector="brake_torque_front" endElement="controller" endConnector="v""#,
    );
    let e = plan_error(d.path());
    assert!(
        e.contains("vehicle.brake_torque_front has causality input, not output"),
        "{e}"
    );
}

#[test]
fn connection_with_the_wrong_type() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="v""#,
        r#"startElement="vehicle" startConnector="in_contact" endElement="controller" endConnector="v""#,
    );
    let e = plan_error(d.path());
    assert!(e.contains("type Boolean does not match Real"), "{e}");
}

#[test]
fn connection_with_the_wrong_unit() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="v""#,
        r#"startElement="vehicle" startConnector="x" endElement="controller" endConnector="v""#,
    );
    let e = plan_error(d.path());
    assert!(e.contains("unit m does not match m/s"), "{e}");
}

#[test]
fn connection_to_a_component_that_does_not_exist() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"endElement="controller" endConnector="v""#,
        r#"endElement="ecu" endConnector="v""#,
    );
    let e = plan_error(d.path());
    assert!(e.contains("no component named ecu"), "{e}");
}

#[test]
fn parameter_binding_to_an_unknown_parameter() {
    let d = unpacked();
    let p = d.path().join("resources/vehicle.ssv");
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("internal_step", "internal_stepp");
    std::fs::write(&p, text).unwrap();
    let e = plan_error(d.path());
    assert!(e.contains("internal_stepp is not a variable"), "{e}");
}

#[test]
fn ssd_that_does_not_parse() {
    let d = unpacked();
    std::fs::write(
        d.path().join("SystemStructure.ssd"),
        "<ssd:SystemStructureDescription",
    )
    .unwrap();
    let e = plan_error(d.path());
    assert!(e.contains("SystemStructure.ssd does not parse"), "{e}");
}

#[test]
fn ssp_that_is_not_a_zip() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("broken.ssp");
    std::fs::write(&p, b"not a zip").unwrap();
    let e = System::read(&p).unwrap_err().0;
    assert!(e.contains("broken.ssp") && e.contains("not a zip"), "{e}");
}

#[test]
fn every_misfit_is_listed_not_only_the_first() {
    let d = unpacked();
    edit_ssd(
        d.path(),
        r#"endElement="controller" endConnector="theta""#,
        r#"endElement="controller" endConnector="pitch""#,
    );
    edit_ssd(
        d.path(),
        r#"endElement="occupant" endConnector="z_ddot""#,
        r#"endElement="occupant" endConnector="heave_acc""#,
    );
    let e = plan_error(d.path());
    assert!(e.contains("pitch") && e.contains("heave_acc"), "{e}");
}
