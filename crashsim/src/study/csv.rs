//! The study's CSV files: every value with the shortest text that reads back to the same `f64`.

use crate::engine::Plan;
use crate::Error;
use std::io::Write;
use std::path::Path;

/// Writes the rows of a run as CSV: a header `time,<columns>`, then every value with the
/// shortest text that reads back to the same `f64`.
pub(super) struct CsvWriter {
    w: std::io::BufWriter<std::fs::File>,
    line: String,
    num: criteria::text::Number,
    path: std::path::PathBuf,
}

impl CsvWriter {
    pub(super) fn create(p: &Path, plan: &Plan) -> Result<CsvWriter, Error> {
        let f =
            std::fs::File::create(p).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
        let mut w = std::io::BufWriter::new(f);
        writeln!(w, "time,{}", plan.columns().join(","))
            .map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
        Ok(CsvWriter {
            w,
            line: String::new(),
            num: criteria::text::Number::new(),
            path: p.to_path_buf(),
        })
    }

    pub(super) fn row(&mut self, t: f64, row: &[f64]) -> Result<(), Error> {
        self.line.clear();
        self.line.push_str(self.num.debug(t));
        for v in row {
            self.line.push(',');
            self.line.push_str(self.num.debug(*v));
        }
        self.line.push('\n');
        self.w
            .write_all(self.line.as_bytes())
            .map_err(|e| Error::new(format!("{}: {e}", self.path.display())))
    }

    pub(super) fn finish(mut self) -> Result<(), Error> {
        self.w
            .flush()
            .map_err(|e| Error::new(format!("{}: {e}", self.path.display())))
    }
}

/// Writes a table as CSV (the shortest text that reads back to each `f64`).
pub(super) fn write_table(p: &Path, tab: &criteria::csv::Table) -> Result<(), Error> {
    let f = std::fs::File::create(p).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
    let mut w = std::io::BufWriter::new(f);
    writeln!(w, "{}", tab.names.join(","))?;
    let mut line = String::new();
    let mut num = criteria::text::Number::new();
    for k in 0..tab.columns.first().map_or(0, Vec::len) {
        line.clear();
        for (i, c) in tab.columns.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            line.push_str(num.debug(c[k]));
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()?;
    Ok(())
}
