//! `documentation/index.html` of an FMU (FMI 2.0 section 2.3: the page a tool shows its user),
//! generated at packaging time from what the project says once:
//!
//! - the model's facts and variable table (`Model::info()`, `Model::variables()`: name, type,
//!   causality, unit, start, range, description);
//! - the contract: the root README's `## Interfaces` introduction and the FMU's own section
//!   there (the heading `### ... \`<id>\``, up to its generated variable tables);
//! - the equations as implemented: the FMU crate's `fmu-<id>/README.md`, where it has one;
//! - the deviations from the printed paper: the root README's `## Deviations from the printed
//!   equations`.
//!
//! The Markdown is rendered with `pulldown-cmark`; links and images that point into the
//! repository (which the FMU does not carry) are kept as their text. The page is one
//! self-contained, well-formed HTML5 file (inline CSS, no script, no external resource).
//! `cargo run -p fmu-<id> --example <id>-artefacts -- --documentation DIR` writes
//! `DIR/index.html` (build.sh does, for every FMU it packages).

use fmi2cs::instance::Edition;
use fmi2cs::{Causality, Model};
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use std::fmt::Write;
use std::path::Path;

/// Escapes text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

fn deeper(level: HeadingLevel, by: usize) -> HeadingLevel {
    use HeadingLevel::*;
    let all = [H1, H2, H3, H4, H5, H6];
    let i = all.iter().position(|l| *l == level).unwrap_or(0);
    all[(i + by).min(5)]
}

/// Whether a link target points outside the repository (kept as a link) rather than at one of its
/// files (which the FMU does not carry).
fn is_external(dest: &str) -> bool {
    dest.starts_with("https://") || dest.starts_with("http://") || dest.starts_with("mailto:")
}

/// Markdown to HTML, headings moved `demote` levels down; repository-relative links and images
/// become their text; HTML comments in the Markdown are dropped.
pub fn markdown_html(md: &str, demote: usize) -> String {
    let mut opts = Options::empty();
    opts.insert(Options::ENABLE_TABLES);
    opts.insert(Options::ENABLE_STRIKETHROUGH);
    let mut dropped_links = Vec::new();
    let events = Parser::new_ext(md, opts).filter_map(|ev| match ev {
        Event::Start(Tag::Heading {
            level,
            id,
            classes,
            attrs,
        }) => Some(Event::Start(Tag::Heading {
            level: deeper(level, demote),
            id,
            classes,
            attrs,
        })),
        Event::End(TagEnd::Heading(level)) => {
            Some(Event::End(TagEnd::Heading(deeper(level, demote))))
        }
        Event::Start(Tag::Link { ref dest_url, .. }) => {
            let keep = is_external(dest_url);
            dropped_links.push(!keep);
            keep.then_some(ev)
        }
        Event::End(TagEnd::Link) => match dropped_links.pop() {
            Some(true) => None,
            _ => Some(ev),
        },
        // An image becomes its alt text in brackets (the figure is not in the FMU).
        Event::Start(Tag::Image { .. }) => Some(Event::Text(CowStr::Borrowed("[figure: "))),
        Event::End(TagEnd::Image) => Some(Event::Text(CowStr::Borrowed("]"))),
        Event::Html(ref h) | Event::InlineHtml(ref h) if h.trim_start().starts_with("<!--") => None,
        // Any other raw HTML is shown as text, so the page stays well-formed whatever the
        // Markdown holds.
        Event::Html(h) | Event::InlineHtml(h) => Some(Event::Text(h)),
        other => Some(other),
    });
    let mut out = String::new();
    pulldown_cmark::html::push_html(&mut out, events);
    out
}

/// The lines of `md` after the heading line `heading` (exact line) up to the next heading of the
/// same or a higher level; `None` when there is no such heading.
pub fn section<'a>(md: &'a str, heading: &str) -> Option<&'a str> {
    let level = heading.chars().take_while(|&c| c == '#').count();
    let start = line_start(md, |l| l.trim_end() == heading)?;
    let body_start = start + md[start..].find('\n').map_or(md.len() - start, |i| i + 1);
    let end = next_heading(md, body_start, level);
    Some(&md[body_start..end])
}

fn line_start(md: &str, pred: impl Fn(&str) -> bool) -> Option<usize> {
    let mut pos = 0;
    let mut fenced = false;
    for line in md.split_inclusive('\n') {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        }
        if !fenced && pred(line) {
            return Some(pos);
        }
        pos += line.len();
    }
    None
}

/// The offset of the first heading at `level` or higher (fewer `#`) from `from`, or the end.
fn next_heading(md: &str, from: usize, level: usize) -> usize {
    line_start(&md[from..], |l| {
        let n = l.chars().take_while(|&c| c == '#').count();
        n >= 1 && n <= level && l[n..].starts_with(' ')
    })
    .map_or(md.len(), |i| from + i)
}

/// The root README's text of the FMU `id` under `## Interfaces`: from its `### ` heading that
/// names `` `id` `` to its generated tables (or the next heading); the heading's title and body.
pub fn interface_section<'a>(readme: &'a str, id: &str) -> Option<(&'a str, &'a str)> {
    let interfaces = section(readme, "## Interfaces")?;
    let tag = format!("`{id}`");
    let start = line_start(interfaces, |l| l.starts_with("### ") && l.contains(&tag))?;
    let nl = interfaces[start..].find('\n')? + start;
    let title = interfaces[start + 4..nl].trim();
    let body_start = nl + 1;
    let mut end = next_heading(interfaces, body_start, 3);
    if let Some(g) = interfaces[body_start..end].find(&format!("<!-- BEGIN GENERATED: {id} -->")) {
        end = body_start + g;
    }
    Some((title, &interfaces[body_start..end]))
}

/// The text of `md` before its first `### ` heading (the introduction of a section).
fn intro(md: &str) -> &str {
    &md[..next_heading(md, 0, 3)]
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:60rem;margin:2rem auto;\
padding:0 1rem;line-height:1.45;color:#1a1a1a}\
table{border-collapse:collapse;margin:1rem 0;font-size:.92rem}\
th,td{border:1px solid #bbb;padding:.25rem .5rem;text-align:left;vertical-align:top}\
th{background:#eef2f6}code{background:#f3f3f3;padding:0 .2rem}\
pre{background:#f3f3f3;padding:.5rem;overflow-x:auto}\
dt{font-weight:bold}dd{margin:0 0 .4rem 1.5rem}\
nav ul{columns:2}";

/// What a platform folder of `binaries/` holds, for the page's facts: the library's file name
/// ending and the systems it runs on.
fn platform_fact(platform: &str, id: &str) -> String {
    let (file, runs_on) = match platform {
        "linux64" | "x86_64-linux" => (format!("{id}.so"), "Linux x86-64, GLIBC 2.17 or later"),
        "win64" | "x86_64-windows" => (
            format!("{id}.dll"),
            "Windows x86-64, Windows 10 or later (imports only Windows system DLLs)",
        ),
        _ => (String::new(), ""),
    };
    if file.is_empty() {
        format!("<code>binaries/{}/</code>", escape(platform))
    } else {
        format!(
            "<code>binaries/{}/{}</code> ({runs_on})",
            escape(platform),
            escape(&file)
        )
    }
}

/// The platforms of an FMU being staged whose page goes to `dir` (its `documentation/`): the
/// folders of `dir/../binaries/` that hold the library, sorted; `linux64` alone where there is
/// no such folder (the page written outside an FMU).
pub fn staged_platforms(dir: &Path, id: &str) -> Vec<String> {
    staged_platforms_in(dir, id, Edition::Fmi2)
}

/// [`staged_platforms`] of an FMU of `edition` (FMI 3.0 names the Linux folder `x86_64-linux`).
pub fn staged_platforms_in(dir: &Path, id: &str, edition: Edition) -> Vec<String> {
    let binaries = dir.join("..").join("binaries");
    let mut found: Vec<String> = std::fs::read_dir(&binaries)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|p| {
            ["so", "dll", "dylib"]
                .iter()
                .any(|ext| binaries.join(p).join(format!("{id}.{ext}")).is_file())
        })
        .collect();
    found.sort();
    if found.is_empty() {
        found.push(edition.pick("linux64", "x86_64-linux").into());
    }
    found
}

/// The whole `index.html` of model `M` in the workspace at `root`, for an FMU with the Linux
/// library only.
pub fn index_html<M: Model>(root: &Path) -> Result<String, String> {
    index_html_for::<M>(root, &["linux64".to_string()])
}

/// The whole `index.html` of model `M` in the workspace at `root`, for an FMU whose `binaries/`
/// holds `platforms` (`linux64`, `win64`).
pub fn index_html_for<M: Model>(root: &Path, platforms: &[String]) -> Result<String, String> {
    index_html_in::<M>(root, platforms, Edition::Fmi2)
}

/// The facts of the modelDescription of `M` in `edition` that differ between the editions:
/// what the page lists after the platforms (the GUID, or the instantiationToken and the
/// independent variable), and the last fact (what the FMU does with its inputs).
fn edition_facts<M: Model>(edition: Edition) -> (String, String) {
    let info = M::info();
    match edition {
        Edition::Fmi2 => (
            format!(
                "<dt>GUID</dt><dd><code>{}</code></dd>\n",
                escape(fmi2cs::guid::<M>())
            ),
            format!(
                "<dt>canInterpolateInputs</dt><dd>{}</dd>\n",
                if info.can_interpolate_inputs {
                    "true: Real inputs take first-order derivatives (fmi2SetRealInputDerivatives)"
                } else {
                    "false"
                }
            ),
        ),
        Edition::Fmi3 => (
            format!(
                "<dt>instantiationToken</dt><dd><code>{}</code></dd>\n\
                 <dt>Independent variable</dt><dd><code>time</code> (s), value reference {}</dd>\n",
                escape(fmi2cs::fmi3::instantiation_token::<M>()),
                fmi2cs::fmi3::time_vr::<M>()
            ),
            format!(
                "<dt>Inputs</dt><dd>{}</dd>\n",
                if info.can_interpolate_inputs {
                    "held over each communication step: FMI 3.0 Co-Simulation sets no input derivatives (the FMI 2.0 edition takes first-order ones)"
                } else {
                    "held over each communication step"
                }
            ),
        ),
    }
}

/// The whole `index.html` of model `M` in the workspace at `root`, for the FMU of `edition`
/// whose `binaries/` holds `platforms`.
pub fn index_html_in<M: Model>(
    root: &Path,
    platforms: &[String],
    edition: Edition,
) -> Result<String, String> {
    let info = M::info();
    let id = info.model_identifier;
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let readme = read(&root.join("README.md"))?;
    let crate_readme_path = root.join(format!("fmu-{id}/README.md"));
    let crate_readme = if crate_readme_path.is_file() {
        Some(read(&crate_readme_path)?)
    } else {
        None
    };

    let mut s = String::new();
    let t = escape(info.model_name);
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta name=\"generator\" content=\"fmu-tools (cargo run -p fmu-{id} --example {id}-artefacts -- --documentation DIR)\">\n\
         <title>{t}: FMU documentation</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{}</h1>\n<p>{}</p>\n",
        if info.model_name == id {
            format!("The <code>{}</code> FMU", escape(id))
        } else {
            format!("{t} (<code>{}</code>)", escape(id))
        },
        escape(info.description)
    );
    let _ = writeln!(
        s,
        "<nav><ul><li><a href=\"#facts\">Facts</a></li><li><a href=\"#contract\">Contract</a></li>\
         <li><a href=\"#variables\">Variables</a></li>{}\
         <li><a href=\"#deviations\">Deviations from the printed paper</a></li>\
         <li><a href=\"#license\">License</a></li></ul></nav>",
        if crate_readme.is_some() {
            "<li><a href=\"#model\">Equations as implemented</a></li>"
        } else {
            ""
        }
    );

    // Facts of the modelDescription.
    let (ids, inputs) = edition_facts::<M>(edition);
    let _ = write!(
        s,
        "<h2 id=\"facts\">Facts</h2>\n<dl>\n\
         <dt>FMI</dt><dd>{} Co-Simulation, modelIdentifier <code>{}</code></dd>\n\
         <dt>Platforms</dt><dd>{}</dd>\n\
         {}\
         <dt>Version</dt><dd>{}</dd>\n<dt>Author</dt><dd>{}</dd>\n\
         <dt>Default experiment</dt><dd>start {} s, stop {} s, communication step {} s</dd>\n\
         {}</dl>\n",
        edition.pick("2.0", "3.0"),
        escape(id),
        platforms
            .iter()
            .map(|p| platform_fact(p, id))
            .collect::<Vec<_>>()
            .join("; "),
        ids,
        escape(info.version),
        escape(info.author),
        fmi2cs::xml::num(info.default_start),
        fmi2cs::xml::num(info.default_stop),
        fmi2cs::xml::num(info.default_step),
        inputs,
    );

    // The contract.
    s.push_str("<h2 id=\"contract\">Contract</h2>\n");
    if let Some(iface) = section(&readme, "## Interfaces") {
        s.push_str(&markdown_html(intro(iface), 1));
    }
    match interface_section(&readme, id) {
        Some((title, body)) => {
            let _ = writeln!(s, "<h3>{}</h3>", markdown_inline(title));
            s.push_str(&markdown_html(body, 2));
        }
        None => s.push_str(
            "<p>The repository README has no interface section for this FMU; the variables \
             below are its interface.</p>\n",
        ),
    }

    // The variables.
    s.push_str(
        "<h2 id=\"variables\">Variables</h2>\n<p>Value references (vr) are those of the \
                modelDescription.xml; a master should address variables by name.</p>\n",
    );
    for (title, rows) in crate::variable_groups::<M>(&[
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Calculated parameters", Causality::CalculatedParameter),
        ("Local variables", Causality::Local),
    ]) {
        let _ = writeln!(
            s,
            "<h3>{title}</h3>\n<table>\n<thead><tr><th>name</th><th>vr</th><th>type</th>\
             <th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr></thead>\n<tbody>"
        );
        for (vr, v) in rows {
            let _ = writeln!(
                s,
                "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(v.name),
                v.ty.as_str(),
                v.variability.as_str(),
                escape(v.unit.unwrap_or("")),
                escape(&crate::fmt_value(v.ty, v.start)),
                escape(&crate::range_cell(v)),
                escape(v.description)
            );
        }
        s.push_str("</tbody>\n</table>\n");
    }

    // The equations as implemented (the crate's README without its title).
    if let Some(md) = &crate_readme {
        s.push_str("<h2 id=\"model\">Equations as implemented</h2>\n");
        let body = match md.strip_prefix('#').filter(|_| md.starts_with("# ")) {
            Some(rest) => rest.find('\n').map_or("", |i| &rest[i + 1..]),
            None => md.as_str(),
        };
        s.push_str(&markdown_html(body, 1));
    }

    // The deviations from the printed paper.
    s.push_str("<h2 id=\"deviations\">Deviations from the printed paper</h2>\n");
    match section(&readme, "## Deviations from the printed equations") {
        Some(md) => {
            s.push_str(
                "<p>For all FMUs of the study (the vehicle's and the occupant's equations; the \
                 controller follows the interface text above):</p>\n",
            );
            s.push_str(&markdown_html(md, 1));
        }
        None => s.push_str("<p>None listed.</p>\n"),
    }

    let _ = write!(
        s,
        "<h2 id=\"license\">License</h2>\n<p>MIT OR Apache-2.0, at your option: \
         <code>documentation/LICENSE.txt</code> in this FMU.</p>\n\
         <p><small>Generated from the FMU's variable table and the project's README files; \
         do not edit.</small></p>\n</body>\n</html>\n"
    );
    Ok(s)
}

/// With the arguments `--documentation DIR`, writes `DIR/index.html` of `M` and returns true
/// (exits with status 2 and a message on an error); false when not asked. With `--fmi3` as
/// well, the page is the FMI 3.0 edition's.
pub fn main_if_asked<M: Model>(root: &Path) -> bool {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(i) = args.iter().position(|a| a == "--documentation") else {
        return false;
    };
    let fail = |e: String| -> ! {
        eprintln!("error: {e}");
        std::process::exit(2)
    };
    let dir = args
        .get(i + 1)
        .unwrap_or_else(|| fail("--documentation needs a folder".into()));
    let edition = if args.iter().any(|a| a == "--fmi3") {
        Edition::Fmi3
    } else {
        Edition::Fmi2
    };
    let html = index_html_in::<M>(
        root,
        &staged_platforms_in(Path::new(dir), M::info().model_identifier, edition),
        edition,
    )
    .unwrap_or_else(|e| fail(e));
    let path = Path::new(dir).join("index.html");
    std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(&path, html))
        .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    println!("wrote {}", path.display());
    true
}

/// The test of an FMU's page: it renders, and names every variable with its description.
#[track_caller]
pub fn assert_complete<M: Model>(root: &Path) {
    let html = index_html::<M>(root).unwrap_or_else(|e| panic!("{e}"));
    for v in M::variables() {
        let cell = format!("<td><code>{}</code></td>", escape(v.name));
        assert!(html.contains(&cell), "index.html has no row for {}", v.name);
        assert!(
            html.contains(&escape(v.description)),
            "index.html lacks the description of {}",
            v.name
        );
    }
    assert!(
        html.contains("id=\"contract\""),
        "index.html has no contract section"
    );
}

/// Inline Markdown (a heading's title) to HTML without the surrounding paragraph.
fn markdown_inline(md: &str) -> String {
    let html = markdown_html(md, 0);
    let html = html.trim();
    html.strip_prefix("<p>")
        .and_then(|h| h.strip_suffix("</p>"))
        .unwrap_or(html)
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_stop_at_the_next_heading_of_their_level() {
        let md = "# T\n## A\na\n### A1\nb\n## B\nc\n";
        assert_eq!(section(md, "## A"), Some("a\n### A1\nb\n"));
        assert_eq!(section(md, "## B"), Some("c\n"));
        assert_eq!(section(md, "## C"), None);
        assert_eq!(intro(section(md, "## A").unwrap()), "a\n");
    }

    #[test]
    fn a_heading_inside_a_code_fence_is_not_a_heading() {
        let md = "## A\n```\n## not\n```\nx\n## B\n";
        assert_eq!(section(md, "## A"), Some("```\n## not\n```\nx\n"));
    }

    #[test]
    fn the_interface_section_ends_at_its_generated_tables() {
        let md = "## Interfaces\nintro\n### Thing `abc`\nbody\n<!-- BEGIN GENERATED: abc -->\nt\n\
                  <!-- END GENERATED: abc -->\n### Other `x`\n";
        assert_eq!(
            interface_section(md, "abc"),
            Some(("Thing `abc`", "body\n"))
        );
        assert_eq!(interface_section(md, "nope"), None);
    }

    #[test]
    fn markdown_keeps_external_links_and_drops_repository_ones() {
        let html = markdown_html(
            "# H\nsee [the crate](fmu-x/README.md) and [FMI](https://fmi-standard.org) \
             ![fig](docs/f.png) <b>raw</b>",
            1,
        );
        assert!(html.contains("<h2>H</h2>"), "{html}");
        assert!(html.contains("see the crate and"), "{html}");
        assert!(
            html.contains("<a href=\"https://fmi-standard.org\">FMI</a>"),
            "{html}"
        );
        assert!(html.contains("[figure: fig]"), "{html}");
        assert!(html.contains("&lt;b&gt;raw&lt;/b&gt;"), "{html}");
        assert!(!html.contains("docs/f.png"), "{html}");
    }

    #[test]
    fn platforms_are_the_folders_of_binaries_that_hold_the_library() {
        let d = std::env::temp_dir().join(format!("fmu-tools-platforms-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("documentation")).unwrap();
        let doc = d.join("documentation");
        assert_eq!(staged_platforms(&doc, "m"), ["linux64"]);
        for (p, f) in [
            ("win64", "m.dll"),
            ("linux64", "m.so"),
            ("darwin64", "other.dylib"),
        ] {
            std::fs::create_dir_all(d.join("binaries").join(p)).unwrap();
            std::fs::write(d.join("binaries").join(p).join(f), b"").unwrap();
        }
        assert_eq!(staged_platforms(&doc, "m"), ["linux64", "win64"]);
        assert!(platform_fact("win64", "m").contains("<code>binaries/win64/m.dll</code>"));
        assert!(platform_fact("linux64", "m").contains("GLIBC 2.17"));
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn escape_covers_markup() {
        assert_eq!(
            escape("a<b & \"c\">'"),
            "a&lt;b &amp; &quot;c&quot;&gt;&#39;"
        );
    }
}
