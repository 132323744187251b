//! The master refuses bad systems, overrides and settings before any step, with a message that
//! names the problem.
//! Also: an output that is not a number, and the bounds of the `.ssp` extraction.
//! Uses the packaged `dist/crash.ssp` (run `./build.sh` first).

mod common;

use common::{dist_ssp, edit, unpacked};
use crashsim::engine::{self as cosim, ssd::System, Fmus, Override, Plan, Refinement, Settings};
use crashsim::engine::{Instance, Unit, Units, Value};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn edit_ssd(dir: &Path, from: &str, to: &str) {
    edit(&dir.join("SystemStructure.ssd"), from, to);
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
    assert_eq!(s.connections.len(), 18);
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
    let r = cosim::run(
        &plan,
        &overrides.to_vec(),
        settings,
        Refinement::None,
        &mut Fmus,
        &mut |_, _| {
            rows += 1;
            Ok(())
        },
    );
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

/// The vehicle's FMU instance, except that its output `v` reads NaN from `t_nan` on (a model
/// that diverged).
struct NanFrom {
    inner: Instance,
    vr: u32,
    t: f64,
    t_nan: f64,
}

impl Unit for NanFrom {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), crashsim::Error> {
        self.inner.setup_experiment(start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), crashsim::Error> {
        self.inner.enter_initialization_mode()
    }
    fn exit_initialization_mode(&mut self) -> Result<(), crashsim::Error> {
        self.inner.exit_initialization_mode()
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), crashsim::Error> {
        self.inner.set_real(vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), crashsim::Error> {
        self.inner.set_integer(vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), crashsim::Error> {
        self.inner.set_boolean(vrs, values)
    }
    fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), crashsim::Error> {
        self.inner.set_real_input_derivatives(vrs, orders, values)
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), crashsim::Error> {
        self.inner.get_real(vrs, values)?;
        if self.t >= self.t_nan {
            for (vr, v) in vrs.iter().zip(values.iter_mut()) {
                if *vr == self.vr {
                    *v = f64::NAN;
                }
            }
        }
        Ok(())
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), crashsim::Error> {
        self.inner.get_integer(vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), crashsim::Error> {
        self.inner.get_boolean(vrs, values)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), crashsim::Error> {
        self.inner.do_step(t, h)?;
        self.t = t + h;
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), crashsim::Error> {
        self.inner.terminate()
    }
}

#[test]
fn an_output_that_is_not_a_number_names_the_component_the_variable_and_the_time() {
    let plan = Plan::new(&System::read(&dist_ssp()).unwrap()).unwrap();
    let vehicle = plan.component("vehicle").unwrap();
    let vr = plan.fmus[vehicle].var("v").unwrap().vr;
    let settings = Settings {
        start: 0.0,
        stop: 0.01,
        step: 1e-3,
        input_derivatives: true,
    };
    let mut rows = Vec::new();
    /// The plan's FMUs, the vehicle's wrapped.
    struct WithNan {
        vehicle: usize,
        vr: u32,
    }
    impl Units for WithNan {
        fn make(&mut self, plan: &Plan, i: usize) -> Result<Box<dyn Unit>, crashsim::Error> {
            let inner = Instance::new(Arc::clone(&plan.fmus[i]), &plan.names[i], false)?;
            Ok(if i == self.vehicle {
                Box::new(NanFrom {
                    inner,
                    vr: self.vr,
                    t: 0.0,
                    t_nan: 0.005,
                })
            } else {
                Box::new(inner)
            })
        }
    }
    let e = cosim::run(
        &plan,
        &vec![],
        settings,
        Refinement::None,
        &mut WithNan { vehicle, vr },
        &mut |t, _| {
            rows.push(t);
            Ok(())
        },
    )
    .expect_err("a NaN output was accepted")
    .0;
    assert_names(
        &e,
        &[
            "at t = 0.005: vehicle: output v = NaN is not a finite number",
            "(it feeds controller.v, occupant.v)",
        ],
    );
    // The rows before are streamed; the NaN row is not.
    assert_eq!(rows.len(), 5, "{rows:?}");
}

/// An `.ssp` in `dir` holding the packaged system's SSD and parameter sets (not its FMUs) and
/// `entries` (name, bytes of zeros).
fn ssp_with(dir: &Path, entries: &[(&str, usize)]) -> PathBuf {
    let p = dir.join("big.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    let sys = unpacked();
    for name in [
        "SystemStructure.ssd",
        "resources/controller.ssv",
        "resources/vehicle.ssv",
        "resources/occupant.ssv",
    ] {
        z.start_file(name, opts).unwrap();
        z.write_all(&std::fs::read(sys.path().join(name)).unwrap())
            .unwrap();
    }
    for (name, n) in entries {
        z.start_file(*name, opts).unwrap();
        z.write_all(&vec![0u8; *n]).unwrap();
    }
    z.finish().unwrap();
    p
}

#[test]
fn ssp_extraction_is_bounded_per_entry_and_in_total() {
    use crashsim::engine::ssd::Limits;
    let d = tempfile::tempdir().unwrap();
    let limits = Limits {
        entry_bytes: 1 << 20,
        total_bytes: 3 << 20,
        entries: 10,
    };
    // One entry of 2 MiB (a few kB compressed) against 1 MiB per entry.
    let p = ssp_with(d.path(), &[("resources/zeros.bin", 2 << 20)]);
    assert!(std::fs::metadata(&p).unwrap().len() < 100_000);
    let e = System::read_with_limits(&p, &limits).unwrap_err().0;
    assert_names(
        &e,
        &[
            "big.ssp",
            "resources/zeros.bin",
            "more than 1048576 bytes, the limit of one entry",
        ],
    );
    // Four entries of 1 MiB against 3 MiB in all (with the SSD's bytes, the third is too many).
    let names = ["a", "b", "c", "d"].map(|n| format!("resources/{n}.bin"));
    let entries: Vec<(&str, usize)> = names.iter().map(|n| (n.as_str(), 1 << 20)).collect();
    let p = ssp_with(d.path(), &entries);
    let e = System::read_with_limits(&p, &limits).unwrap_err().0;
    assert_names(
        &e,
        &[
            "more than 3145728 bytes, the limit of an SSP",
            "resources/c.bin",
        ],
    );
    // Eleven entries (four of the system, seven more) against ten.
    let names: Vec<String> = (0..7).map(|i| format!("resources/{i}.bin")).collect();
    let entries: Vec<(&str, usize)> = names.iter().map(|n| (n.as_str(), 1)).collect();
    let p = ssp_with(d.path(), &entries);
    let e = System::read_with_limits(&p, &limits).unwrap_err().0;
    assert_names(&e, &["11 entries, more than the 10 an SSP may have"]);
    // Within the limits, the same archive reads (the SSD's FMUs are missing, which the plan
    // reports, not the extraction).
    let p = ssp_with(d.path(), &[("resources/zeros.bin", 1 << 20)]);
    System::read_with_limits(&p, &limits).unwrap();
}

#[test]
fn the_default_limits_hold_the_packaged_system() {
    let l = crashsim::engine::ssd::Limits::default();
    assert_eq!(
        (l.entry_bytes, l.total_bytes, l.entries),
        (1 << 30, 2 << 30, 10_000)
    );
    System::read(&dist_ssp()).unwrap();
}

#[test]
fn fmu_archives_are_extracted_within_the_same_bounds() {
    use crashsim::engine::ssd::{extract_archive, Limits};
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("bomb.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    z.start_file(
        "binaries/linux64/bomb.so",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.write_all(&vec![0u8; 2 << 20]).unwrap();
    z.finish().unwrap();
    let limits = Limits {
        entry_bytes: 1 << 20,
        total_bytes: 2 << 20,
        entries: 10,
    };
    let out = tempfile::tempdir().unwrap();
    let e = extract_archive(&p, out.path(), &limits).unwrap_err();
    assert_names(&e, &["binaries/linux64/bomb.so", "more than 1048576 bytes"]);
    // The packaged FMUs are within the default bounds (Fmu::load extracts every FMU so).
    let sys = unpacked();
    for f in ["abs", "vehicle", "occupant"] {
        let out = tempfile::tempdir().unwrap();
        extract_archive(
            &sys.path().join(format!("resources/{f}.fmu")),
            out.path(),
            &Limits::default(),
        )
        .unwrap();
        assert!(out.path().join("modelDescription.xml").is_file());
    }
}

#[test]
fn ssp_entries_that_leave_the_folder_or_are_links_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let inner = d.path().join("inner");
    std::fs::create_dir(&inner).unwrap();
    let p = inner.join("slip.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    z.start_file("../../evil.txt", zip::write::SimpleFileOptions::default())
        .unwrap();
    z.write_all(b"outside").unwrap();
    z.finish().unwrap();
    let e = System::read(&p).unwrap_err().0;
    assert_names(
        &e,
        &[
            "slip.ssp",
            "\"../../evil.txt\" points outside the archive's folder",
        ],
    );
    assert!(!d.path().join("evil.txt").exists());

    let p = inner.join("link.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    z.add_symlink(
        "resources/abs.fmu",
        "/etc/passwd",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.finish().unwrap();
    let e = System::read(&p).unwrap_err().0;
    assert_names(
        &e,
        &["link.ssp", "\"resources/abs.fmu\" is a symbolic link"],
    );
}
