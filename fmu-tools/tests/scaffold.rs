//! The scaffold of a new FMU: names are refused before anything is written, and the templates
//! render completely.

use fmu_tools::{list, scaffold};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn bad_or_taken_names_are_refused_and_nothing_is_written() {
    let before = std::fs::read_to_string(root().join(list::FILE)).unwrap();
    for (name, message) in [
        ("abs", "\"abs\" is already an FMU (it is in fmus.txt)"),
        (
            "Probe",
            "\"Probe\" is not a valid FMU name: it must match [a-z][a-z0-9_]*",
        ),
        ("my-fmu", "\"my-fmu\" is not a valid FMU name"),
        ("", "\"\" is not a valid FMU name"),
        ("fn", "\"fn\" is not a valid FMU name: it is a Rust keyword"),
        ("tools", "fmu-tools already exists"),
        (
            "serde",
            "\"serde\" is taken: a library or package of that name is already part of the build",
        ),
        ("pi_controller", "\"pi_controller\" is taken"),
        ("fmi2cs", "\"fmi2cs\" is taken"),
    ] {
        let dir = root().join(format!("fmu-{name}"));
        let existed = dir.exists();
        let e = scaffold::scaffold(root(), name).unwrap_err();
        assert!(e.contains(message), "{name}: {e}");
        assert_eq!(dir.exists(), existed, "{name}");
    }
    assert_eq!(
        std::fs::read_to_string(root().join(list::FILE)).unwrap(),
        before
    );
}

#[test]
fn an_unused_valid_name_is_accepted() {
    assert_eq!(scaffold::check_new(root(), "zz_not_an_fmu_yet"), Ok(()));
}

#[test]
fn templates_render_without_placeholders() {
    assert_eq!(scaffold::type_name("probe"), "ProbeFmu");
    assert_eq!(scaffold::type_name("my_2nd_lag"), "My2ndLagFmu");
    for (path, template) in scaffold::TEMPLATES {
        let text = scaffold::render(template, "my_lag");
        assert!(!text.contains("{{"), "{path}: {text}");
        assert!(text.contains("my_lag"), "{path}");
    }
    let lib = scaffold::render(scaffold::TEMPLATES[1].1, "my_lag");
    assert!(lib.starts_with("//! `my_lag`: "));
    assert!(lib.contains("pub struct MyLagFmu {"));
    assert!(lib.contains("..ModelInfo::new(\n            \"my_lag\","));
}
