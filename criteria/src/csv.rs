//! Reads a run's CSV: a header of column names (the first is `time`), then one row of numbers
//! per sample.

use crate::Error;
use std::path::Path;

/// The columns of a CSV file.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Parses CSV text; `what` names it in errors.
    pub fn parse(text: &str, what: &str) -> Result<Table, Error> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines
            .next()
            .ok_or_else(|| Error::new(format!("{what}: empty file (needs a header line)")))?;
        let names: Vec<String> = header.split(',').map(|s| s.trim().to_string()).collect();
        let mut columns = vec![Vec::new(); names.len()];
        for (ln, line) in lines {
            let mut n = 0;
            for (i, field) in line.split(',').enumerate() {
                let col = columns.get_mut(i).ok_or_else(|| {
                    Error::new(format!(
                        "{what}: line {}: more than the header's {} fields",
                        ln + 1,
                        names.len()
                    ))
                })?;
                let v: f64 = field.trim().parse().map_err(|_| {
                    Error::new(format!(
                        "{what}: line {}, column {}: \"{}\" is not a number",
                        ln + 1,
                        names[i],
                        field.trim()
                    ))
                })?;
                col.push(v);
                n += 1;
            }
            if n != names.len() {
                return Err(Error::new(format!(
                    "{what}: line {}: {n} fields (the header has {})",
                    ln + 1,
                    names.len()
                )));
            }
        }
        Ok(Table { names, columns })
    }

    /// Reads and parses a CSV file.
    pub fn read(path: &Path) -> Result<Table, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
        Table::parse(&text, &path.display().to_string())
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_names_bad_fields() {
        let t = Table::parse("time,a\n0,1.5\n0.1,2\n", "x.csv").unwrap();
        assert_eq!(t.column("a").unwrap(), &[1.5, 2.0]);
        assert!(t.column("b").is_none());
        let e = Table::parse("time,a\n0,zz\n", "x.csv").unwrap_err();
        assert!(e.0.contains("column a") && e.0.contains("zz"), "{e}");
        assert!(Table::parse("time,a\n0\n", "x.csv").is_err());
    }
}
