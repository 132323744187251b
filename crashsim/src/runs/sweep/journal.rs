//! The rows of a sweep as the journal and the workers carry them.

use super::table::{Cell, Kind, COLUMNS};
use crate::runs::outdir::ResultDir;
use crate::study::Scenario;
use crate::Error;
use serde_json::{json, Value};
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The result cells of a run's summary entry, in [`COLUMNS`] order.
pub fn cells_of_summary(entry: &Value) -> Vec<Cell> {
    COLUMNS
        .iter()
        .map(|(_, ptr, kind)| match (entry.pointer(ptr), kind) {
            (Some(Value::Number(n)), Kind::Real) => n.as_f64().map_or(Cell::Null, Cell::F),
            (Some(Value::Number(n)), Kind::Integer) => n.as_i64().map_or(Cell::Null, Cell::I),
            (Some(Value::Bool(b)), Kind::Boolean) => Cell::B(*b),
            (Some(Value::String(s)), Kind::Text) => Cell::S(s.clone()),
            _ => Cell::Null,
        })
        .collect()
}

/// The finished row of a run: `ok` and its cells, or the error.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub key: String,
    pub status: String,
    pub cells: Vec<Cell>,
}

impl Row {
    pub(super) fn failed(key: &str, error: String) -> Row {
        Row {
            key: key.to_string(),
            status: error,
            cells: vec![Cell::Null; COLUMNS.len()],
        }
    }

    /// A journal line (and what a worker writes): `{"index", "key", "status", "cells"}`.
    pub fn line(&self, index: usize) -> String {
        let cells: Vec<Value> = self.cells.iter().map(Cell::wire).collect();
        serde_json::to_string(
            &json!({"index": index, "key": self.key, "status": self.status, "cells": cells}),
        )
        .expect("a row serializes")
    }

    /// Reads a journal line; `None` if it is not one (a line cut by a kill).
    pub fn parse(line: &str) -> Option<(Option<usize>, Row)> {
        let v: Value = serde_json::from_str(line).ok()?;
        let key = v.get("key")?.as_str()?.to_string();
        let status = v.get("status")?.as_str()?.to_string();
        let cells = match v.get("cells") {
            Some(Value::Array(a)) => a.iter().map(Cell::from_wire).collect::<Option<Vec<_>>>()?,
            _ => vec![],
        };
        let cells = if status == "ok" {
            (cells.len() == COLUMNS.len()).then_some(cells)?
        } else {
            vec![Cell::Null; COLUMNS.len()]
        };
        let index = v.get("index").and_then(Value::as_u64).map(|i| i as usize);
        Some((index, Row { key, status, cells }))
    }
}

/// The error of a run as its row's status: without the `scenario <id>: ` prefix (the row
/// says which run it is).
pub(super) fn status_of(sc: &Scenario, e: &Error) -> String {
    let prefix = format!("scenario {}: ", sc.id);
    e.0.strip_prefix(&prefix).unwrap_or(&e.0).replace('\n', " ")
}

/// Reads the rows of a journal file (lines that are not rows are skipped: a line cut by a
/// kill).
pub(super) fn read_rows(text: &str, into: &mut HashMap<String, Row>) {
    for line in text.lines() {
        if let Some((_, row)) = Row::parse(line) {
            into.insert(row.key.clone(), row);
        }
    }
}

/// Creates the sweep's journal, starting it with the journals it takes up, so that a run that
/// stops (whatever the reason, a refused spec too) passes them on.
pub(super) fn open_journal(
    path: &Path,
    salvaged: &[Vec<u8>],
) -> std::io::Result<std::io::BufWriter<std::fs::File>> {
    let mut journal = std::io::BufWriter::new(std::fs::File::create(path)?);
    for b in salvaged {
        journal.write_all(b)?;
        if !b.ends_with(b"\n") && !b.is_empty() {
            journal.write_all(b"\n")?;
        }
    }
    journal.flush()?;
    Ok(journal)
}

/// The staging folder of a sweep until its commit: dropped before (an error, a signal), it
/// keeps its journal for the next sweep into the same folder if the journal holds rows, and
/// is removed otherwise.
pub(super) struct Staged {
    pub(super) dir: Option<ResultDir>,
    pub(super) journal: PathBuf,
}

impl Drop for Staged {
    fn drop(&mut self) {
        if let Some(d) = self.dir.take() {
            if std::fs::metadata(&self.journal).is_ok_and(|m| m.len() > 0) {
                d.abandon_keeping(super::JOURNAL);
            }
        }
    }
}
