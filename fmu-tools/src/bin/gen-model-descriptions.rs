//! Writes `modelDescription/<id>.xml` and `docs/variables-<id>.md` for every FMU.
//! With `--check`, writes nothing and exits 1 if any file is stale.

use std::path::Path;

fn main() {
    let check = std::env::args().any(|a| a == "--check");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut stale = Vec::new();
    for a in fmu_tools::artefacts() {
        let path = root.join(&a.path);
        let current = std::fs::read_to_string(&path).unwrap_or_default();
        if current == a.content {
            continue;
        }
        if check {
            stale.push(a.path);
        } else {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).expect("create output folder");
            }
            std::fs::write(&path, &a.content)
                .unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
            println!("wrote {}", a.path);
        }
    }
    if !stale.is_empty() {
        eprintln!("stale generated files: {}", stale.join(", "));
        eprintln!("run: cargo run -p fmu-tools --bin gen-model-descriptions");
        std::process::exit(1);
    }
}
