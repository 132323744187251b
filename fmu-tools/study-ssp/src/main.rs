//! Writes the study's SSP system (`ssp/SystemStructure.ssd`, `ssp/resources/*.ssv`); with
//! `--check`, writes nothing and exits 1 if any file is stale.

fn main() {
    fmu_tools::generator_main(&study_ssp::root(), &study_ssp::artefacts());
}
