//! Every committed generated file equals what the variable tables generate.

#[test]
fn generated_files_are_not_stale() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for a in fmu_tools::artefacts() {
        let committed = std::fs::read_to_string(root.join(&a.path)).unwrap_or_default();
        assert!(
            committed == a.content,
            "{} is stale: run `cargo run -p fmu-tools --bin gen-model-descriptions` and commit the result",
            a.path
        );
    }
}
