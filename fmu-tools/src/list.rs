//! The list of the project's FMUs: `fmus.txt` at the workspace root, one modelIdentifier a line
//! (`#` starts a comment). FMU `<id>` is the crate `fmu-<id>/` with library `<id>`, packaged as
//! `dist/<id>.fmu`.
//!
//! This file uses nothing but `std`, so that a build script can include it with `#[path]`
//! (conformance/build.rs does) and read the list exactly as fmu-tools reads it.

use std::path::Path;

/// The list's file name, at the workspace root.
pub const FILE: &str = "fmus.txt";

/// The list of the FMUs that hold a system of the FMUs of [`FILE`] (crash.fmu), same format:
/// each is the crate `fmu-<id>/` too, but built in a cargo run of its own and packaged after the
/// FMUs it holds (build.sh), so it is not in the generic loop of [`FILE`].
pub const SYSTEMS_FILE: &str = "systems.txt";

/// Names an FMU's library cannot have: Rust keywords (strict and reserved, every edition) and the
/// toolchain's own crates.
const RESERVED: &[&str] = &[
    "abstract",
    "alloc",
    "as",
    "async",
    "await",
    "become",
    "box",
    "break",
    "const",
    "continue",
    "core",
    "crate",
    "do",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "final",
    "fn",
    "for",
    "gen",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "macro",
    "match",
    "mod",
    "move",
    "mut",
    "override",
    "priv",
    "proc_macro",
    "pub",
    "ref",
    "return",
    "self",
    "static",
    "std",
    "struct",
    "super",
    "test",
    "trait",
    "true",
    "try",
    "type",
    "typeof",
    "unsafe",
    "unsized",
    "use",
    "virtual",
    "where",
    "while",
    "yield",
];

/// The longest FMU name accepted.
pub const MAX_LEN: usize = 64;

/// Checks that `id` can name an FMU: it is the modelIdentifier (a C identifier), the library
/// name (a Rust identifier) and part of the crate name `fmu-<id>`, so it must match
/// `[a-z][a-z0-9_]*`, have at most [`MAX_LEN`] characters and not be a Rust keyword.
pub fn check_id(id: &str) -> Result<(), String> {
    let well_formed = id.len() <= MAX_LEN
        && id.starts_with(|c: char| c.is_ascii_lowercase())
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    if !well_formed {
        return Err(format!(
            "\"{id}\" is not a valid FMU name: it must match [a-z][a-z0-9_]* with at most \
             {MAX_LEN} characters (it is the modelIdentifier, the library name and part of the \
             crate name fmu-<name>)"
        ));
    }
    if RESERVED.contains(&id) {
        return Err(format!(
            "\"{id}\" is not a valid FMU name: it is a Rust keyword or a crate of the toolchain"
        ));
    }
    Ok(())
}

/// The FMU names of a list's text, in order.
pub fn parse(text: &str) -> Result<Vec<String>, String> {
    parse_list(text, FILE)
}

fn parse_list(text: &str, file: &str) -> Result<Vec<String>, String> {
    let mut ids: Vec<String> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let id = line.split('#').next().unwrap_or_default().trim();
        if id.is_empty() {
            continue;
        }
        check_id(id).map_err(|e| format!("{file} line {}: {e}", i + 1))?;
        if ids.iter().any(|x| x == id) {
            return Err(format!("{file} line {}: \"{id}\" is listed twice", i + 1));
        }
        ids.push(id.to_string());
    }
    Ok(ids)
}

/// The FMU names listed in `<root>/fmus.txt`.
pub fn read(root: &Path) -> Result<Vec<String>, String> {
    let path = root.join(FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("{}: {e}", root.display()))
}

/// The system FMUs listed in `<root>/systems.txt` (none if the file does not exist).
pub fn read_systems(root: &Path) -> Result<Vec<String>, String> {
    let path = root.join(SYSTEMS_FILE);
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse_list(&text, SYSTEMS_FILE).map_err(|e| format!("{}: {e}", root.display()))
}
