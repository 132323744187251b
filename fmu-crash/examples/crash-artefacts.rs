//! Writes crash.fmu's generated files (`modelDescription.xml` and `variables.md`):
//! `cargo run -p fmu-crash --example crash-artefacts`; with `-- --check`, only checks them. As a
//! test (`cargo test`), asserts that they are not stale.

fmu_tools::generator!(crash::Crash);
