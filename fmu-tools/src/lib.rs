//! Generated artefacts of every FMU: the modelDescription.xml and a Markdown table of its
//! variables, both from the FMU's variable table.

pub mod ssp;

use fmi2cs::{Causality, Model, VarType};
use std::fmt::Write;

/// One generated file: path relative to the workspace root, and its content.
pub struct Artefact {
    pub path: String,
    pub content: String,
}

fn fmt_value(ty: VarType, v: Option<f64>) -> String {
    match (ty, v) {
        (_, None) => String::new(),
        (VarType::Boolean, Some(x)) => (x != 0.0).to_string(),
        (_, Some(x)) => fmi2cs::xml::num(x),
    }
}

/// A Markdown document of a model's variables.
pub fn variables_markdown<M: Model>() -> String {
    let info = M::info();
    let mut s = String::new();
    let _ = writeln!(s, "# `{}` variables\n", info.model_identifier);
    let _ = writeln!(s, "{}\n", info.description);
    let _ = writeln!(
        s,
        "Generated from the FMU's variable table by `cargo run -p fmu-tools --bin gen-model-descriptions`; do not edit.\n"
    );
    s.push_str(&variable_tables::<M>("##"));
    s
}

/// Tables of a model's inputs, outputs and parameters, under headings of the given level.
pub fn variable_tables<M: Model>(heading: &str) -> String {
    let mut s = String::new();
    for (title, causality) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
    ] {
        let rows: Vec<(usize, &fmi2cs::Variable)> = M::variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == causality)
            .collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(s, "{heading} {title}\n");
        let _ = writeln!(
            s,
            "| name | vr | type | unit | start | range | description |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for (vr, v) in rows {
            let range = if v.min.is_some() || v.max.is_some() {
                v.range_text()
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "| `{}` | {vr} | {} | {} | {} | {} | {} |",
                v.name,
                v.ty.as_str(),
                v.unit.unwrap_or(""),
                fmt_value(v.ty, v.start),
                range.replace('|', "\\|"),
                v.description.replace('|', "\\|")
            );
        }
        let _ = writeln!(s);
    }
    s
}

/// Replaces the text between `<!-- BEGIN GENERATED: id -->` and `<!-- END GENERATED: id -->`
/// with the model's variable tables.
pub fn fill_readme_section<M: Model>(readme: &str) -> String {
    let id = M::info().model_identifier;
    let begin = format!("<!-- BEGIN GENERATED: {id} -->");
    let end = format!("<!-- END GENERATED: {id} -->");
    match (readme.find(&begin), readme.find(&end)) {
        (Some(b), Some(e)) if b < e => {
            let mut out = String::with_capacity(readme.len());
            out.push_str(&readme[..b + begin.len()]);
            out.push_str("\n\n");
            out.push_str(&variable_tables::<M>("####"));
            out.push_str(&readme[e..]);
            out
        }
        _ => readme.to_string(),
    }
}

fn artefacts_of<M: Model>() -> Vec<Artefact> {
    let id = M::info().model_identifier;
    vec![
        Artefact {
            path: format!("modelDescription/{id}.xml"),
            content: fmi2cs::xml::model_description::<M>(),
        },
        Artefact {
            path: format!("docs/variables-{id}.md"),
            content: variables_markdown::<M>(),
        },
    ]
}

/// Every generated file of every FMU.
pub fn artefacts() -> Vec<Artefact> {
    let mut all = artefacts_of::<abs::Abs>();
    all.extend(artefacts_of::<occupant::OccupantFmu>());
    all.extend(artefacts_of::<vehicle::VehicleFmu>());
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let readme = fill_readme_section::<abs::Abs>(&readme);
    let readme = fill_readme_section::<occupant::OccupantFmu>(&readme);
    let readme = fill_readme_section::<vehicle::VehicleFmu>(&readme);
    let components = study_components();
    all.push(Artefact {
        path: "ssp/SystemStructure.ssd".to_string(),
        content: ssp::ssd(&components, 2.0).expect("the study system is consistent"),
    });
    for c in &components {
        all.push(Artefact {
            path: format!("ssp/resources/{}.ssv", c.name),
            content: ssp::ssv(c).expect("the study parameters exist"),
        });
    }
    all.push(Artefact {
        path: "README.md".to_string(),
        content: readme,
    });
    all.sort_by(|a, b| a.path.cmp(&b.path));
    all
}

/// The study's system: the three FMUs and the numerical settings the study binds (the physical
/// parameters keep the FMUs' defaults; scenarios set the rest).
pub fn study_components() -> Vec<ssp::Component> {
    vec![
        ssp::Component::of::<abs::Abs>("controller", vec![("sample_period", 1e-3)]),
        ssp::Component::of::<vehicle::VehicleFmu>("vehicle", vec![("internal_step", 1e-5)]),
        ssp::Component::of::<occupant::OccupantFmu>("occupant", vec![("internal_step", 1e-5)]),
    ]
}
