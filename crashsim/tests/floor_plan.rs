//! The floor plan of the code (ARCHITECTURE.md), checked on the sources: the engine knows
//! neither the study nor the runs, the study not the runs; crashsim exposes at most four
//! modules; no file of crashsim, fmi2cs or conformance is over 400 lines (a table says so in
//! its first line) and no function over 80 (test files and `#[cfg(test)]` parts aside).

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

fn sources(crate_dir: &str) -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(&root().join(crate_dir).join("src"), &mut files);
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect()
}

#[test]
fn the_engine_knows_no_study_and_the_study_no_runs() {
    for (p, text) in sources("crashsim") {
        let rel = p.strip_prefix(root().join("crashsim/src")).unwrap();
        let forbidden: &[&str] = match rel.components().next().unwrap().as_os_str().to_str() {
            Some("engine") => &["crate::study", "crate::runs"],
            Some("study") => &["crate::runs"],
            _ => &[],
        };
        let code: Vec<&str> = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect();
        for f in forbidden {
            let uses = code.iter().any(|l| l.contains(f));
            assert!(!uses, "{} uses {f}", p.display());
        }
    }
    let lib = std::fs::read_to_string(root().join("crashsim/src/lib.rs")).unwrap();
    let public = lib.lines().filter(|l| l.starts_with("pub mod ")).count();
    assert!(public <= 4, "crashsim exposes {public} modules");
}

/// The line of each function's end from its `fn` line (braces counted outside strings,
/// characters and comments), or `None` for a declaration without a body.
fn function_length(lines: &[&str], start: usize) -> Option<usize> {
    let mut depth = 0i64;
    let mut opened = false;
    for (k, line) in lines[start..].iter().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        let mut in_str = false;
        let mut prev = ' ';
        for c in code.chars() {
            match c {
                '"' if prev != '\\' && prev != '\'' => in_str = !in_str,
                '{' if !in_str => {
                    depth += 1;
                    opened = true;
                }
                '}' if !in_str => depth -= 1,
                _ => {}
            }
            prev = c;
        }
        if opened && depth == 0 {
            return Some(k + 1);
        }
        if !opened && code.trim_end().ends_with(';') {
            return None;
        }
    }
    None
}

#[test]
fn no_file_over_400_lines_and_no_function_over_80() {
    let mut problems = Vec::new();
    for dir in ["crashsim", "fmi2cs", "conformance"] {
        for (p, text) in sources(dir) {
            if p.file_name().is_some_and(|n| n == "tests.rs") {
                continue;
            }
            let lines: Vec<&str> = text.lines().collect();
            let table = lines.first().is_some_and(|l| l.contains("only a table"));
            if lines.len() > 400 && !table {
                problems.push(format!("{}: {} lines", p.display(), lines.len()));
            }
            let end = lines
                .iter()
                .position(|l| l.starts_with("#[cfg(test)]"))
                .unwrap_or(lines.len());
            for i in 0..end {
                let t = lines[i].trim_start();
                let is_fn = [
                    "fn ",
                    "pub fn ",
                    "pub(crate) fn ",
                    "pub(super) fn ",
                    "const fn ",
                    "pub const fn ",
                    "unsafe fn ",
                    "pub unsafe fn ",
                    "pub extern \"C\" fn ",
                    "unsafe extern \"C\" fn ",
                ]
                .iter()
                .any(|k| t.starts_with(k));
                if let Some(n) = is_fn.then(|| function_length(&lines, i)).flatten() {
                    if n > 80 {
                        problems.push(format!(
                            "{}:{}: a function of {n} lines",
                            p.display(),
                            i + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
