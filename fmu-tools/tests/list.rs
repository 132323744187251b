//! The FMU list (`fmus.txt`): how it is read, and that it names exactly the FMU crates of the
//! workspace.

use fmu_tools::list;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn comments_blank_lines_and_spaces_are_skipped() {
    let ids = list::parse("# the FMUs\n\nabs\n  vehicle   # the plant\n\toccupant\n").unwrap();
    assert_eq!(ids, ["abs", "vehicle", "occupant"]);
}

#[test]
fn bad_and_repeated_names_are_refused_with_their_line() {
    let e = list::parse("abs\nVehicle\n").unwrap_err();
    assert!(
        e.starts_with(
            "fmus.txt line 2: \"Vehicle\" is not a valid FMU name: it must match [a-z][a-z0-9_]*"
        ),
        "{e}"
    );
    let e = list::parse("abs\n\nabs\n").unwrap_err();
    assert_eq!(e, "fmus.txt line 3: \"abs\" is listed twice");
    for bad in ["fmu-x", "1abc", "_x", "a b", "é", "x.y"] {
        assert!(list::check_id(bad).is_err(), "{bad} accepted");
    }
    let e = list::check_id("type").unwrap_err();
    assert_eq!(
        e,
        "\"type\" is not a valid FMU name: it is a Rust keyword or a crate of the toolchain"
    );
    assert!(list::check_id(&"x".repeat(list::MAX_LEN)).is_ok());
    assert!(list::check_id(&"x".repeat(list::MAX_LEN + 1)).is_err());
}

/// Every listed FMU (of fmus.txt or systems.txt) has its crate folder `fmu-<id>/`, whose library
/// is `<id>`; every folder `fmu-*/` with a Cargo.toml (the workspace takes them all as members)
/// but fmu-tools is listed.
#[test]
fn the_list_names_exactly_the_fmu_crates() {
    let mut ids = list::read(root()).unwrap();
    assert!(ids.len() >= 3, "{ids:?}");
    ids.extend(list::read_systems(root()).unwrap());
    for id in &ids {
        let manifest = root().join(format!("fmu-{id}/Cargo.toml"));
        let text = std::fs::read_to_string(&manifest)
            .unwrap_or_else(|e| panic!("{id} is listed, but {}: {e}", manifest.display()));
        assert!(
            text.contains(&format!("[lib]\nname = \"{id}\"\n")),
            "{}: the library of FMU {id} must be named {id}",
            manifest.display()
        );
    }
    for entry in std::fs::read_dir(root()).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if let Some(id) = name.strip_prefix("fmu-") {
            if id != "tools" && root().join(&name).join("Cargo.toml").is_file() {
                assert!(
                    ids.iter().any(|x| x == id),
                    "{name}/ is a workspace member but \"{id}\" is not in {} or {}",
                    list::FILE,
                    list::SYSTEMS_FILE
                );
            }
        }
    }
}
