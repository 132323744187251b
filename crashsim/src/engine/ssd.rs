//! Reading an SSP 1.0 system: the `.ssp` archive (or a folder laid out like one), its
//! `SystemStructure.ssd`, and the parameter sets (`.ssv`) its ParameterBindings name.
//!
//! An `.ssp` is extracted into a temporary folder within [`Limits`] (by default 1 GiB per entry,
//! 2 GiB in all, 10 000 entries), counted on the bytes actually
//! decompressed (a zip entry's declared size is not trusted), and no entry may leave the folder.

use crate::Error;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A parameter value from an `.ssv` (or a scenario).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Bounds on the extraction of an `.ssp` archive (the bytes are counted as they are
/// decompressed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest decompressed size of one entry, bytes.
    pub entry_bytes: u64,
    /// Largest decompressed size of all entries together, bytes.
    pub total_bytes: u64,
    /// Largest number of entries.
    pub entries: usize,
}

impl Default for Limits {
    /// 1 GiB per entry, 2 GiB in all, 10 000 entries (the study's `.ssp` holds 7 entries,
    /// 3 MB).
    fn default() -> Self {
        Limits {
            entry_bytes: 1 << 30,
            total_bytes: 2 << 30,
            entries: 10_000,
        }
    }
}

/// A connector of a component as the SSD declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    /// `input`, `output`, `parameter`, ...
    pub kind: String,
    /// The type element (`Real`, `Integer`, `Boolean`, `String`, `Enumeration`), if given.
    pub ty: Option<String>,
    /// The unit of a Real connector, if given.
    pub unit: Option<String>,
}

/// A component of the system.
#[derive(Clone, Debug)]
pub struct Component {
    pub name: String,
    /// The FMU file, resolved on disk.
    pub fmu: PathBuf,
    /// The connectors, in SSD order.
    pub connectors: Vec<Connector>,
    /// Parameter values bound in the SSD, in binding order.
    pub parameters: Vec<(String, Value)>,
    /// The FMU was replaced by the user ([`System::replace_fmu`]): the SSD's connectors and
    /// parameter bindings were written for another FMU.
    pub replaced: bool,
}

/// A connection from an output to an input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

/// A parsed system.
#[derive(Debug)]
pub struct System {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub stop_time: Option<f64>,
    /// Keeps an extracted `.ssp` alive.
    _dir: Option<tempfile::TempDir>,
}

const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";

fn attr<'a>(n: &roxmltree::Node<'a, '_>, name: &str, what: &str) -> Result<&'a str, Error> {
    n.attribute(name).ok_or_else(|| {
        Error::new(format!(
            "{what}: missing attribute {name} (line {})",
            n.document().text_pos_at(n.range().start).row
        ))
    })
}

/// Parses the `ssv:Parameter` children of a ParameterSet element.
fn parameter_set(node: roxmltree::Node, what: &str) -> Result<Vec<(String, Value)>, Error> {
    let mut out = Vec::new();
    for p in node
        .descendants()
        .filter(|n| n.has_tag_name((SSV, "Parameter")))
    {
        let name = attr(&p, "name", what)?.to_string();
        let typed = p
            .children()
            .find(|c| c.is_element())
            .ok_or_else(|| Error::new(format!("{what}: parameter {name} has no value")))?;
        let raw = attr(&typed, "value", what)?;
        let bad = |t: &str| {
            Error::new(format!(
                "{what}: parameter {name}: {raw:?} is not a valid {t}"
            ))
        };
        let value = match typed.tag_name().name() {
            "Real" => {
                let x: f64 = raw.parse().map_err(|_| bad("Real"))?;
                if !x.is_finite() {
                    return Err(Error::new(format!(
                        "{what}: parameter {name} = {raw}: a parameter value must be a finite number"
                    )));
                }
                Value::Real(x)
            }
            "Integer" => Value::Integer(raw.parse().map_err(|_| bad("Integer"))?),
            "Boolean" => Value::Boolean(match raw {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("Boolean")),
            }),
            other => {
                return Err(Error::new(format!(
                    "{what}: parameter {name} has unsupported type {other}"
                )))
            }
        };
        out.push((name, value));
    }
    Ok(out)
}

/// Extracts every entry of `zip` into `dir` within the bounds of this module: each entry's
/// path must stay inside `dir`, and the bytes written are counted as they are decompressed.
fn extract_bounded<R: std::io::Read + std::io::Seek>(
    zip: &mut zip::ZipArchive<R>,
    dir: &Path,
    limits: &Limits,
    kind: &str,
) -> Result<(), String> {
    use std::io::Read;
    let Limits {
        entry_bytes,
        total_bytes,
        entries,
    } = *limits;
    if zip.len() > entries {
        return Err(format!(
            "{} entries, more than the {entries} {kind} may have",
            zip.len()
        ));
    }
    let mut total: u64 = 0;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| e.to_string())?;
        let name = entry.name().to_string();
        let rel = entry
            .enclosed_name()
            .ok_or_else(|| format!("entry {name:?} points outside the archive's folder"))?;
        let out = dir.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            continue;
        }
        if entry.is_symlink() {
            return Err(format!("entry {name:?} is a symbolic link"));
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        let mut f = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        let room = entry_bytes.min(total_bytes - total);
        let n = std::io::copy(&mut (&mut entry).take(room + 1), &mut f)
            .map_err(|e| format!("entry {name:?}: {e}"))?;
        if n > room {
            return Err(if n > entry_bytes {
                format!(
                    "entry {name:?} decompresses to more than {entry_bytes} bytes, the limit of one entry"
                )
            } else {
                format!(
                    "the entries decompress to more than {total_bytes} bytes, the limit of {kind} (at entry {name:?})"
                )
            });
        }
        total += n;
    }
    Ok(())
}

/// Extracts the zip archive `path` (an FMU) into `dir` within `limits`, as an SSP is
/// extracted: the `fmi` crate's own importer extracts without a bound, so the master extracts
/// FMUs itself and hands the folder to the importer.
pub fn extract_archive(path: &Path, dir: &Path, limits: &Limits) -> Result<(), String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("not a zip archive ({e})"))?;
    extract_bounded(&mut zip, dir, limits, "an FMU")
}

/// One `ssd:Component` of the system at `root`: its FMU, connectors and parameter bindings (a
/// binding's `source` read beside the SSD).
fn component(root: &Path, c: &roxmltree::Node) -> Result<Component, Error> {
    let name = attr(c, "name", "ssd:Component")?.to_string();
    let what = format!("component {name}");
    let source = attr(c, "source", &what)?;
    let mut connectors = Vec::new();
    for k in c
        .descendants()
        .filter(|n| n.has_tag_name((SSD, "Connector")))
    {
        let ty = k
            .children()
            .find(|n| n.is_element() && n.tag_name().namespace() == Some(SSC));
        connectors.push(Connector {
            name: attr(&k, "name", &what)?.to_string(),
            kind: attr(&k, "kind", &what)?.to_string(),
            ty: ty.map(|t| t.tag_name().name().to_string()),
            unit: ty.and_then(|t| t.attribute("unit")).map(str::to_string),
        });
    }
    let mut parameters = Vec::new();
    for b in c
        .descendants()
        .filter(|n| n.has_tag_name((SSD, "ParameterBinding")))
    {
        if let Some(src) = b.attribute("source") {
            let p = root.join(src);
            let t = std::fs::read_to_string(&p)
                .map_err(|e| Error::new(format!("{what}: parameter binding {src}: {e}")))?;
            let d = roxmltree::Document::parse(&t)
                .map_err(|e| Error::new(format!("{what}: {src} does not parse: {e}")))?;
            parameters.extend(parameter_set(d.root_element(), &format!("{what}: {src}"))?);
        }
        for set in b
            .descendants()
            .filter(|n| n.has_tag_name((SSV, "ParameterSet")))
        {
            parameters.extend(parameter_set(set, &what)?);
        }
    }
    Ok(Component {
        name,
        fmu: root.join(source),
        connectors,
        parameters,
        replaced: false,
    })
}

impl System {
    /// Reads a `.ssp` archive (extracted within the default [`Limits`]) or a folder holding
    /// `SystemStructure.ssd`.
    pub fn read(path: &Path) -> Result<System, Error> {
        Self::read_with_limits(path, &Limits::default())
    }

    /// [`System::read`], an archive extracted within `limits`.
    pub fn read_with_limits(path: &Path, limits: &Limits) -> Result<System, Error> {
        if path.is_dir() {
            return Self::read_dir(path, None);
        }
        let file = std::fs::File::open(path)
            .map_err(|e| Error::new(format!("SSP {}: {e}", path.display())))?;
        let mut zip = zip::ZipArchive::new(file)
            .map_err(|e| Error::new(format!("SSP {}: not a zip archive ({e})", path.display())))?;
        let dir = tempfile::tempdir().map_err(|e| {
            Error::new(format!("SSP {}: no temporary folder ({e})", path.display()))
        })?;
        extract_bounded(&mut zip, dir.path(), limits, "an SSP")
            .map_err(|e| Error::new(format!("SSP {}: cannot extract ({e})", path.display())))?;
        let root = dir.path().to_path_buf();
        Self::read_dir(&root, Some(dir))
            .map_err(|e| Error::new(format!("SSP {}: {e}", path.display())))
    }

    fn read_dir(root: &Path, dir: Option<tempfile::TempDir>) -> Result<System, Error> {
        let ssd_path = root.join("SystemStructure.ssd");
        let text = std::fs::read_to_string(&ssd_path)
            .map_err(|e| Error::new(format!("{}: {e}", ssd_path.display())))?;
        let doc = roxmltree::Document::parse(&text)
            .map_err(|e| Error::new(format!("SystemStructure.ssd does not parse: {e}")))?;
        let top = doc.root_element();
        if !top.has_tag_name((SSD, "SystemStructureDescription")) {
            return Err(Error::new(
                "SystemStructure.ssd: the root is not an SSP 1.0 ssd:SystemStructureDescription",
            ));
        }
        let system = top
            .children()
            .find(|n| n.has_tag_name((SSD, "System")))
            .ok_or_else(|| Error::new("SystemStructure.ssd: no ssd:System"))?;
        let components = system
            .descendants()
            .filter(|n| n.has_tag_name((SSD, "Component")))
            .map(|c| component(root, &c))
            .collect::<Result<Vec<_>, _>>()?;
        let mut connections = Vec::new();
        for k in system
            .descendants()
            .filter(|n| n.has_tag_name((SSD, "Connection")))
        {
            let w = "ssd:Connection";
            connections.push(Connection {
                start_element: attr(&k, "startElement", w)?.to_string(),
                start_connector: attr(&k, "startConnector", w)?.to_string(),
                end_element: attr(&k, "endElement", w)?.to_string(),
                end_connector: attr(&k, "endConnector", w)?.to_string(),
            });
        }
        let stop_time = top
            .children()
            .find(|n| n.has_tag_name((SSD, "DefaultExperiment")))
            .and_then(|n| n.attribute("stopTime"))
            .and_then(|s| s.parse().ok());
        Ok(System {
            name: attr(&system, "name", "ssd:System")?.to_string(),
            components,
            connections,
            stop_time,
            _dir: dir,
        })
    }

    /// Replaces the FMU of a component (for example a third-party controller).
    pub fn replace_fmu(&mut self, component: &str, fmu: &Path) -> Result<(), Error> {
        let names: Vec<String> = self.components.iter().map(|c| c.name.clone()).collect();
        let c = self
            .components
            .iter_mut()
            .find(|c| c.name == component)
            .ok_or_else(|| {
                Error::new(format!(
                    "no component {component} in the system (it has {})",
                    names.join(", ")
                ))
            })?;
        c.fmu = fmu.to_path_buf();
        c.replaced = true;
        Ok(())
    }

    /// Index of a component by name.
    pub fn component_index(&self) -> HashMap<&str, usize> {
        self.components
            .iter()
            .enumerate()
            .map(|(i, c)| (c.name.as_str(), i))
            .collect()
    }
}
