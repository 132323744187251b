//! Writes every generated file of the project: for each FMU of `fmus.txt`, its
//! `modelDescription.xml`, and `variables.md` (through `cargo run -p fmu-<id>
//! --example <id>-artefacts`), the same for each system FMU of `systems.txt`, then the study's
//! SSP system (through `cargo run -p study-ssp`).
//! With `--check`, writes nothing and exits 1 if any file is stale.

fn main() {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let ids = fmu_tools::list::read(&root)
        .and_then(|mut ids| {
            ids.extend(fmu_tools::list::read_systems(&root)?);
            Ok(ids)
        })
        .unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2);
        });
    // (package, arguments after it)
    let mut runs: Vec<(String, Vec<String>)> = ids
        .iter()
        .map(|id| {
            let example = vec!["--example".to_string(), format!("{id}-artefacts")];
            (format!("fmu-{id}"), example)
        })
        .collect();
    runs.push(("study-ssp".to_string(), Vec::new()));
    let mut failed = Vec::new();
    for (package, args) in runs {
        let mut cmd = fmu_tools::cargo_run(&root);
        cmd.args(["-p", &package]).args(&args);
        if check {
            cmd.args(["--", "--check"]);
        }
        if !cmd.status().is_ok_and(|s| s.success()) {
            failed.push(package);
        }
    }
    if !failed.is_empty() {
        eprintln!(
            "{} failed for: {}",
            if check { "the check" } else { "generation" },
            failed.join(", ")
        );
        std::process::exit(1);
    }
}
