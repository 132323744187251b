//! Generated files of the project's FMUs, from their variable tables, and the tools around them.
//!
//! Each FMU crate `fmu-<id>/` generates its own files with a one-line
//! `examples/<id>-artefacts.rs` ([`generator!`]): `fmu-<id>/modelDescription.xml` (FMI 2.0),
//! `fmu-<id>/fmi3/modelDescription.xml` (the FMI 3.0 edition, from the same table),
//! `fmu-<id>/variables.md` (a Markdown table of its variables, which the README links to).
//! `cargo run -p fmu-<id> --example <id>-artefacts` writes them, `-- --check`
//! only checks them, and `cargo test` runs the check. `cargo run -p fmu-tools --bin
//! gen-model-descriptions` does that for every FMU of [`list`] and for the study's SSP system.
//!
//! `-- --documentation DIR` writes the FMU's `DIR/index.html` instead ([`documentation`]: the
//! page packaged as the FMU's `documentation/index.html`).
//!
//! Nothing here depends on a particular FMU: [`list`] reads the FMU list, [`ssp`] writes SSP
//! documents for any components, and `new-fmu` scaffolds a new FMU crate.

pub mod documentation;
pub mod list;
pub mod scaffold;
pub mod ssp;

use fmi2cs::{Causality, Model, VarType};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// One generated file: path relative to the workspace root, and its content.
pub struct Artefact {
    pub path: String,
    pub content: String,
}

/// A variable's start value as the generated tables show it (`true`/`false` for Booleans).
pub(crate) fn fmt_value(ty: VarType, v: Option<f64>) -> String {
    match (ty, v) {
        (_, None) => String::new(),
        (VarType::Boolean, Some(x)) => (x != 0.0).to_string(),
        (_, Some(x)) => fmi2cs::xml::num(x),
    }
}

/// A variable's range as the generated tables show it: empty when it has neither bound.
pub(crate) fn range_cell(v: &fmi2cs::Variable) -> String {
    if v.min.is_some() || v.max.is_some() {
        v.range_text()
    } else {
        String::new()
    }
}

/// The variables of `M` under each `(title, causality)` of `groups`, in that order, each with
/// its value reference (its index in [`Model::variables`]); a group with no variable is left out.
pub(crate) fn variable_groups<M: Model>(
    groups: &[(&'static str, Causality)],
) -> Vec<(&'static str, Vec<(usize, &'static fmi2cs::Variable)>)> {
    groups
        .iter()
        .map(|&(title, causality)| {
            let rows = M::variables()
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == causality)
                .collect::<Vec<_>>();
            (title, rows)
        })
        .filter(|(_, rows)| !rows.is_empty())
        .collect()
}

/// A Markdown document of a model's variables.
pub fn variables_markdown<M: Model>() -> String {
    let info = M::info();
    let mut s = String::new();
    let _ = writeln!(s, "# `{}` variables\n", info.model_identifier);
    let _ = writeln!(s, "{}\n", info.description);
    let _ = writeln!(
        s,
        "Generated from the FMU's variable table by `cargo run -p fmu-{0} --example {0}-artefacts`; do not edit.\n",
        info.model_identifier
    );
    s.push_str(&variable_tables::<M>("##"));
    s
}

/// Tables of a model's inputs, outputs and parameters, under headings of the given level.
pub fn variable_tables<M: Model>(heading: &str) -> String {
    let mut s = String::new();
    for (title, rows) in variable_groups::<M>(&[
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
    ]) {
        let _ = writeln!(s, "{heading} {title}\n");
        let _ = writeln!(
            s,
            "| name | vr | type | unit | start | range | description |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for (vr, v) in rows {
            let _ = writeln!(
                s,
                "| `{}` | {vr} | {} | {} | {} | {} | {} |",
                v.name,
                v.ty.as_str(),
                v.unit.unwrap_or(""),
                fmt_value(v.ty, v.start),
                range_cell(v).replace('|', "\\|"),
                v.description.replace('|', "\\|")
            );
        }
        let _ = writeln!(s);
    }
    s
}

/// The workspace root of the FMU crate of `M` whose manifest folder is `manifest_dir`; the
/// folder must be `fmu-<model_identifier>`.
pub fn workspace_of<M: Model>(manifest_dir: &str) -> Result<PathBuf, String> {
    let dir = Path::new(manifest_dir);
    let id = M::info().model_identifier;
    let folder = dir.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if folder != format!("fmu-{id}") {
        return Err(format!(
            "{}: the crate of the FMU with modelIdentifier \"{id}\" must be the folder fmu-{id}",
            dir.display()
        ));
    }
    dir.parent()
        .map(Path::to_path_buf)
        .ok_or_else(|| format!("{}: no parent folder", dir.display()))
}

/// The generated files of the model `M`, paths relative to the workspace root: its crate's
/// `modelDescription.xml` (FMI 2.0), `fmi3/modelDescription.xml` (FMI 3.0) and `variables.md`
/// (the README links to the latter, it does not repeat it).
pub fn artefacts_of<M: Model>() -> Vec<Artefact> {
    let id = M::info().model_identifier;
    vec![
        Artefact {
            path: format!("fmu-{id}/modelDescription.xml"),
            content: fmi2cs::xml::model_description::<M>(),
        },
        Artefact {
            path: format!("fmu-{id}/fmi3/modelDescription.xml"),
            content: fmi2cs::fmi3::xml::model_description::<M>(),
        },
        Artefact {
            path: format!("fmu-{id}/variables.md"),
            content: variables_markdown::<M>(),
        },
    ]
}

/// The paths of the artefacts whose file under `root` differs from the content (or is missing).
pub fn stale(root: &Path, artefacts: &[Artefact]) -> Vec<String> {
    artefacts
        .iter()
        .filter(|a| std::fs::read_to_string(root.join(&a.path)).ok().as_ref() != Some(&a.content))
        .map(|a| a.path.clone())
        .collect()
}

/// Writes every stale artefact under `root`; the paths written.
pub fn write(root: &Path, artefacts: &[Artefact]) -> Result<Vec<String>, String> {
    let stale = stale(root, artefacts);
    for a in artefacts.iter().filter(|a| stale.contains(&a.path)) {
        let path = root.join(&a.path);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(&path, &a.content).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(stale)
}

/// `cargo run -q` in the workspace at `root`, with `--release` when this tool was built so (the
/// generators run one another through cargo, so that each FMU crate builds its own generator).
pub fn cargo_run(root: &Path) -> std::process::Command {
    let mut cmd =
        std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.current_dir(root).args(["run", "-q"]);
    if !cfg!(debug_assertions) {
        cmd.arg("--release");
    }
    cmd
}

/// The command that regenerates every generated file.
pub const REGENERATE: &str = "cargo run -p fmu-tools --bin gen-model-descriptions";

/// `main` of a generator: writes the artefacts under `root` (printing what it wrote), or with
/// the argument `--check` writes nothing and exits with status 1 if any is stale.
pub fn generator_main(root: &Path, artefacts: &[Artefact]) {
    if std::env::args().skip(1).any(|a| a == "--check") {
        let stale = stale(root, artefacts);
        if !stale.is_empty() {
            eprintln!("stale generated files: {}", stale.join(", "));
            eprintln!("run: {REGENERATE}");
            std::process::exit(1);
        }
        return;
    }
    match write(root, artefacts) {
        Ok(written) => written.iter().for_each(|p| println!("wrote {p}")),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}

/// The test of a generator: every artefact equals its committed file under `root`.
#[track_caller]
pub fn assert_not_stale(root: &Path, artefacts: &[Artefact]) {
    let stale = stale(root, artefacts);
    assert!(
        stale.is_empty(),
        "stale generated files: {}: run `{REGENERATE}` and commit the result",
        stale.join(", ")
    );
}

/// The whole of an FMU crate's `examples/<id>-artefacts.rs`:
/// `fmu_tools::generator!(my_fmu::MyFmu);` gives a `main` that writes (or with `-- --check`
/// checks) the FMU's generated files (or with `-- --documentation DIR [--fmi3]` writes its
/// `DIR/index.html`, of the FMI 2.0 or 3.0 edition), a test that its documentation page names
/// every variable, and a test
/// that they are not stale (with `test = true` on
/// the example in Cargo.toml, `cargo test` runs it).
#[macro_export]
macro_rules! generator {
    ($model:ty) => {
        fn root() -> ::std::path::PathBuf {
            $crate::workspace_of::<$model>(env!("CARGO_MANIFEST_DIR"))
                .unwrap_or_else(|e| panic!("{e}"))
        }

        fn main() {
            let root = root();
            if !$crate::documentation::main_if_asked::<$model>(&root) {
                $crate::generator_main(&root, &$crate::artefacts_of::<$model>());
            }
        }

        #[test]
        fn generated_files_are_not_stale() {
            let root = root();
            $crate::assert_not_stale(&root, &$crate::artefacts_of::<$model>());
        }

        #[test]
        fn documentation_page_lists_every_variable() {
            $crate::documentation::assert_complete::<$model>(&root());
        }
    };
}
