//! Writes this FMU's generated files (`modelDescription.xml` and `variables.md`):
//! `cargo run -p fmu-occupant --example occupant-artefacts`; with `-- --check`, only
//! checks them. As a test (`cargo test`), asserts that they are not stale.

fmu_tools::generator!(occupant::OccupantFmu);
