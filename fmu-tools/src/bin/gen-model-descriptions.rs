//! Writes every generated file of the project: for each FMU of `fmus.txt`, its
//! `modelDescription.xml`, and `variables.md` (through `cargo run -p fmu-<id>
//! --example <id>-artefacts`), then the study's SSP system (through `cargo run -p study-ssp`).
//! With `--check`, writes nothing and exits 1 if any file is stale.

use std::process::Command;

fn main() {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let ids = fmu_tools::list::read(&root).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    });
    let mut runs: Vec<Vec<String>> = ids
        .iter()
        .map(|id| {
            [
                "-p",
                &format!("fmu-{id}"),
                "--example",
                &format!("{id}-artefacts"),
            ]
            .map(String::from)
            .to_vec()
        })
        .collect();
    runs.push(vec!["-p".to_string(), "study-ssp".to_string()]);
    let mut failed = Vec::new();
    for args in runs {
        let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
        cmd.current_dir(&root).args(["run", "-q"]);
        if !cfg!(debug_assertions) {
            cmd.arg("--release");
        }
        cmd.args(&args);
        if check {
            cmd.args(["--", "--check"]);
        }
        match cmd.status() {
            Ok(s) if s.success() => {}
            _ => failed.push(args[1].clone()),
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
