//! The master refuses bad systems, overrides and settings before any step, with a message that
//! names the problem.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh` first).

use crashsim::cosim::{self, Override, Plan, Settings};
use crashsim::ssd::{System, Value};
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

/// The error for the packaged system with each `(from, to)` edit made to its SSD.
fn error_with_ssd_edits(edits: &[(&str, &str)]) -> String {
    let d = unpacked();
    for (from, to) in edits {
        edit_ssd(d.path(), from, to);
    }
    plan_error(d.path())
}

/// The connection vehicle.v -> controller.v of the packaged SSD.
const V_TO_CONTROLLER: &str =
    r#"startElement="vehicle" startConnector="v" endElement="controller" endConnector="v""#;

/// The error for the packaged system with vehicle.v -> controller.v rewired to
/// `vehicle.start -> end_element.end`.
fn error_with_rewired_v(start: &str, end_element: &str, end: &str) -> String {
    let rewired = format!(
        r#"startElement="vehicle" startConnector="{start}" endElement="{end_element}" endConnector="{end}""#
    );
    error_with_ssd_edits(&[(V_TO_CONTROLLER, &rewired)])
}

/// Asserts that the error message contains every one of `parts`.
fn assert_names(e: &str, parts: &[&str]) {
    for p in parts {
        assert!(e.contains(p), "the error does not say {p:?}: {e}");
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
    let e = error_with_ssd_edits(&[(
        r#"source="resources/abs.fmu""#,
        r#"source="resources/nowhere.fmu""#,
    )]);
    assert_names(&e, &["component controller", "nowhere.fmu", "no such file"]);
}

#[test]
fn corrupt_fmu_zip() {
    let d = unpacked();
    std::fs::write(
        d.path().join("resources/abs.fmu"),
        b"this is not a zip archive",
    )
    .unwrap();
    assert_names(&plan_error(d.path()), &["abs.fmu", "cannot import"]);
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
    assert_names(&plan_error(d.path()), &["abs.fmu", "cannot import"]);
}

#[test]
fn connection_to_a_variable_that_does_not_exist() {
    let e = error_with_rewired_v("v", "controller", "speed");
    assert_names(&e, &["controller has no variable speed"]);
}

#[test]
fn connection_with_the_wrong_causality() {
    let e = error_with_rewired_v("brake_torque_front", "controller", "v");
    assert_names(
        &e,
        &["vehicle.brake_torque_front has causality input, not output"],
    );
}

#[test]
fn connection_with_the_wrong_type() {
    let e = error_with_rewired_v("in_contact", "controller", "v");
    assert_names(&e, &["type Boolean does not match Real"]);
}

#[test]
fn connection_with_the_wrong_unit() {
    let e = error_with_rewired_v("x", "controller", "v");
    assert_names(&e, &["unit m does not match m/s"]);
}

#[test]
fn connection_to_a_component_that_does_not_exist() {
    let e = error_with_rewired_v("v", "ecu", "v");
    assert_names(&e, &["no component named ecu"]);
}

#[test]
fn input_fed_by_two_connections() {
    let e = error_with_ssd_edits(&[(
        r#"startElement="vehicle" startConnector="v" endElement="occupant" endConnector="v""#,
        V_TO_CONTROLLER,
    )]);
    assert_names(
        &e,
        &["the input is already fed by connection vehicle.v -> controller.v"],
    );
}

#[test]
fn parameter_binding_to_an_unknown_parameter() {
    let d = unpacked();
    let p = d.path().join("resources/vehicle.ssv");
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("internal_step", "internal_stepp");
    std::fs::write(&p, text).unwrap();
    assert_names(&plan_error(d.path()), &["internal_stepp is not a variable"]);
}

#[test]
fn ssd_that_does_not_parse() {
    let d = unpacked();
    std::fs::write(
        d.path().join("SystemStructure.ssd"),
        "<ssd:SystemStructureDescription",
    )
    .unwrap();
    assert_names(
        &plan_error(d.path()),
        &["SystemStructure.ssd does not parse"],
    );
}

#[test]
fn ssp_that_is_not_a_zip() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("broken.ssp");
    std::fs::write(&p, b"not a zip").unwrap();
    let e = System::read(&p).unwrap_err().0;
    assert_names(&e, &["broken.ssp", "not a zip"]);
}

#[test]
fn every_misfit_is_listed_not_only_the_first() {
    let e = error_with_ssd_edits(&[
        (
            r#"endElement="controller" endConnector="theta""#,
            r#"endElement="controller" endConnector="pitch""#,
        ),
        (
            r#"endElement="occupant" endConnector="z_ddot""#,
            r#"endElement="occupant" endConnector="heave_acc""#,
        ),
    ]);
    assert_names(&e, &["pitch", "heave_acc"]);
}

/// A run that would start: the packaged system, a short run from 0 with `step`.
fn run_error(overrides: &[Override], step: f64) -> String {
    let plan = Plan::new(&System::read(&dist_ssp()).unwrap()).unwrap();
    let settings = Settings {
        start: 0.0,
        stop: 0.01,
        step,
        input_derivatives: true,
    };
    let mut rows = 0;
    let r = cosim::run(&plan, &overrides.to_vec(), settings, &mut |_, _| {
        rows += 1;
        Ok(())
    });
    assert_eq!(rows, 0, "the run streamed rows before it was refused");
    r.expect_err("the run was accepted").0
}

#[test]
fn override_of_a_variable_that_does_not_exist() {
    let e = run_error(&[Override::new("vehicle", "v00", Value::Real(20.0))], 1e-3);
    assert_names(&e, &["component vehicle has no variable v00"]);
}

#[test]
fn override_of_a_component_that_does_not_exist() {
    let e = run_error(&[Override::new("ecu", "case", Value::Integer(1))], 1e-3);
    assert_names(&e, &["no component ecu", "controller, vehicle, occupant"]);
}

#[test]
fn override_with_the_wrong_type() {
    let e = run_error(
        &[Override::new("controller", "case", Value::Real(2.0))],
        1e-3,
    );
    assert_names(
        &e,
        &[
            "component controller",
            "case is Integer but the value is Real(2.0)",
        ],
    );
}

#[test]
fn override_of_an_output() {
    let e = run_error(&[Override::new("vehicle", "crush", Value::Real(0.0))], 1e-3);
    assert_names(
        &e,
        &[
            "component vehicle",
            "crush has causality output, not parameter",
        ],
    );
}

#[test]
fn communication_step_that_is_not_positive() {
    for h in [0.0, -1e-3, f64::NAN] {
        let e = run_error(&[], h);
        assert_names(&e, &["communication step", "must be > 0"]);
    }
}
