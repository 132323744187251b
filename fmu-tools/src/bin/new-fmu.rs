//! Scaffolds a new FMU: `cargo run -p fmu-tools --bin new-fmu -- NAME` writes the crate
//! `fmu-NAME/` (a first-order lag with one Real parameter, input and output, to replace with
//! your model; from `fmu-tools/templates/`), adds `NAME` to `fmus.txt` (the one list every part
//! of the build reads), and generates the crate's `modelDescription.xml` and `variables.md`.
//! Refuses, writing nothing, a name that is invalid or already taken.

use std::process::exit;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [name] = args.as_slice() else {
        eprintln!("usage: cargo run -p fmu-tools --bin new-fmu -- NAME");
        exit(2);
    };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let root = root.canonicalize().unwrap_or(root);
    if let Err(e) = fmu_tools::scaffold::scaffold(&root, name) {
        eprintln!("new-fmu: {e}");
        exit(1);
    }
    println!(
        "created fmu-{name}/ and added \"{name}\" to {}",
        fmu_tools::list::FILE
    );
    // Builds the new crate and writes its generated files (this also adds it to Cargo.lock).
    let mut cmd = fmu_tools::cargo_run(&root);
    cmd.args([
        "-p",
        &format!("fmu-{name}"),
        "--example",
        &format!("{name}-artefacts"),
    ]);
    if !cmd.status().is_ok_and(|s| s.success()) {
        eprintln!("new-fmu: generating fmu-{name}/modelDescription.xml failed (see above)");
        exit(1);
    }
    println!(
        "next: edit fmu-{name}/src/lib.rs, run `cargo run -p fmu-{name} --example {name}-artefacts` \
         after changing its variables, and `./build.sh` to build, package and validate \
         dist/{name}.fmu"
    );
}
