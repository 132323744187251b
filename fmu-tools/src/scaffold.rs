//! The scaffold of a new FMU crate (`new-fmu`): the files of `fmu-<name>/`, rendered from the
//! templates in `fmu-tools/templates/`, and the checks that refuse a bad or taken name.

use crate::list;
use std::path::{Path, PathBuf};

/// The crate's files: path inside `fmu-<name>/` and template. The model itself is
/// `templates/lib.rs.tmpl`, the one place to change what a new FMU starts from.
pub const TEMPLATES: [(&str, &str); 3] = [
    ("Cargo.toml", include_str!("../templates/Cargo.toml.tmpl")),
    ("src/lib.rs", include_str!("../templates/lib.rs.tmpl")),
    (
        "examples/{{name}}-artefacts.rs",
        include_str!("../templates/artefacts.rs.tmpl"),
    ),
];

/// The model's Rust type: the name in CamelCase with `Fmu` appended (`my_lag` -> `MyLagFmu`).
pub fn type_name(name: &str) -> String {
    let mut s = String::new();
    for part in name.split('_').filter(|p| !p.is_empty()) {
        let mut chars = part.chars();
        if let Some(c) = chars.next() {
            s.push(c.to_ascii_uppercase());
            s.extend(chars);
        }
    }
    s.push_str("Fmu");
    s
}

/// A template with `{{name}}` and `{{Type}}` replaced.
pub fn render(template: &str, name: &str) -> String {
    template
        .replace("{{name}}", name)
        .replace("{{Type}}", &type_name(name))
}

/// Names the new crate's library cannot take because something in the build already has
/// them: every library of the workspace (`cargo metadata --no-deps`) and every package of
/// `Cargo.lock`, with `-` read as `_`.
fn taken_names(root: &Path) -> Result<Vec<String>, String> {
    let mut names = Vec::new();
    let lock = std::fs::read_to_string(root.join("Cargo.lock")).unwrap_or_default();
    for line in lock.lines() {
        if let Some(n) = line
            .strip_prefix("name = \"")
            .and_then(|r| r.strip_suffix('"'))
        {
            names.push(n.replace('-', "_"));
        }
    }
    let out = std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .current_dir(root)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .output()
        .map_err(|e| format!("cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout)
        .map_err(|e| format!("cargo metadata: unreadable output: {e}"))?;
    for target in meta["packages"]
        .as_array()
        .into_iter()
        .flatten()
        .flat_map(|p| p["targets"].as_array().into_iter().flatten())
    {
        let is_lib = target["kind"].as_array().into_iter().flatten().any(|k| {
            matches!(
                k.as_str(),
                Some("lib" | "rlib" | "dylib" | "cdylib" | "staticlib" | "proc-macro")
            )
        });
        if let (true, Some(n)) = (is_lib, target["name"].as_str()) {
            names.push(n.replace('-', "_"));
        }
    }
    Ok(names)
}

/// Checks that `name` can be a new FMU of the workspace at `root`: a valid name (see
/// [`list::check_id`]), not in `fmus.txt`, no folder `fmu-<name>/`, no library or package of
/// that name in the build.
pub fn check_new(root: &Path, name: &str) -> Result<(), String> {
    list::check_id(name)?;
    if list::read(root)?.iter().any(|id| id == name) {
        return Err(format!(
            "\"{name}\" is already an FMU (it is in {})",
            list::FILE
        ));
    }
    let dir = root.join(format!("fmu-{name}"));
    if dir.exists() {
        return Err(format!("\"{name}\": {} already exists", dir.display()));
    }
    if taken_names(root)?.iter().any(|n| n == name) {
        return Err(format!(
            "\"{name}\" is taken: a library or package of that name is already part of the \
             build (see Cargo.lock and the workspace members); choose another name"
        ));
    }
    Ok(())
}

/// Writes `fmu-<name>/` and appends `name` to `fmus.txt`; the files written. Checks first
/// ([`check_new`]) and writes nothing when the name is refused.
pub fn scaffold(root: &Path, name: &str) -> Result<Vec<PathBuf>, String> {
    check_new(root, name)?;
    let dir = root.join(format!("fmu-{name}"));
    let mut written = Vec::new();
    for (path, template) in TEMPLATES {
        let file = dir.join(render(path, name));
        if let Some(parent) = file.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        std::fs::write(&file, render(template, name))
            .map_err(|e| format!("{}: {e}", file.display()))?;
        written.push(file);
    }
    let list_path = root.join(list::FILE);
    let mut text =
        std::fs::read_to_string(&list_path).map_err(|e| format!("{}: {e}", list_path.display()))?;
    if !text.is_empty() && !text.ends_with('\n') {
        text.push('\n');
    }
    text.push_str(name);
    text.push('\n');
    std::fs::write(&list_path, text).map_err(|e| format!("{}: {e}", list_path.display()))?;
    written.push(list_path);
    Ok(written)
}
