//! The committed SSP system equals what the study FMUs' variable tables generate.

#[test]
fn generated_ssp_files_are_not_stale() {
    fmu_tools::assert_not_stale(&study_ssp::root(), &study_ssp::artefacts());
}
