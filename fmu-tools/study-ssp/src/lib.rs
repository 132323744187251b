//! The study's SSP system: `ssp/SystemStructure.ssd` and `ssp/resources/*.ssv`, generated from
//! the variable tables of the study's three FMUs (the only crate of the tools that names them).

use fmu_tools::{ssp, Artefact};

/// The study's system: the three FMUs and the numerical settings the study binds (the physical
/// parameters keep the FMUs' defaults; scenarios set the rest).
pub fn study_components() -> Vec<ssp::Component> {
    vec![
        ssp::Component::of::<abs::Abs>("controller", vec![("sample_period", 1e-3)]),
        ssp::Component::of::<vehicle::VehicleFmu>("vehicle", vec![("internal_step", 1e-5)]),
        ssp::Component::of::<occupant::OccupantFmu>("occupant", vec![("internal_step", 1e-4)]),
    ]
}

/// The SSD and one parameter set per component.
pub fn artefacts() -> Vec<Artefact> {
    let components = study_components();
    let mut all = vec![Artefact {
        path: "ssp/SystemStructure.ssd".to_string(),
        content: ssp::ssd(&components, 2.0).expect("the study system is consistent"),
    }];
    for c in &components {
        all.push(Artefact {
            path: format!("ssp/resources/{}.ssv", c.name),
            content: ssp::ssv(c).expect("the study parameters exist"),
        });
    }
    all
}

/// The workspace root.
pub fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}
