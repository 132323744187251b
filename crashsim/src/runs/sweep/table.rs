//! The sweep's table: the cells of a row, the columns, and the two files (CSV and Parquet).

use super::journal::Row;
use super::spec::{Num, Run, Spec};
use crate::study;
use crate::Error;
use serde_json::{json, Value};
use std::sync::{Arc, LazyLock};

use std::path::Path;

/// A value of the table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Null,
    F(f64),
    I(i64),
    B(bool),
    S(String),
}

impl Cell {
    /// The journal's text of the value: `f:<bits in hex>`, `i:<n>`, `b:true`, `s:<text>`, or
    /// JSON null.
    pub(super) fn wire(&self) -> Value {
        match self {
            Cell::Null => Value::Null,
            Cell::F(f) => json!(format!("f:{:016x}", f.to_bits())),
            Cell::I(i) => json!(format!("i:{i}")),
            Cell::B(b) => json!(format!("b:{b}")),
            Cell::S(s) => json!(format!("s:{s}")),
        }
    }

    pub(super) fn from_wire(v: &Value) -> Option<Cell> {
        let s = match v {
            Value::Null => return Some(Cell::Null),
            Value::String(s) => s,
            _ => return None,
        };
        let (tag, rest) = s.split_at_checked(2)?;
        Some(match tag {
            "f:" => Cell::F(f64::from_bits(u64::from_str_radix(rest, 16).ok()?)),
            "i:" => Cell::I(rest.parse().ok()?),
            "b:" => Cell::B(rest.parse().ok()?),
            "s:" => Cell::S(rest.to_string()),
            _ => return None,
        })
    }

    /// The CSV text: `{:?}` of an f64 (the shortest text that reads back to it, as the
    /// study's CSVs), empty for null, quoted (RFC 4180) where needed.
    fn csv(&self) -> String {
        match self {
            Cell::Null => String::new(),
            Cell::F(f) => format!("{f:?}"),
            Cell::I(i) => i.to_string(),
            Cell::B(b) => b.to_string(),
            Cell::S(s) => csv_text(s),
        }
    }
}

fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The type of a column.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    Text,
}

/// A result column: its name, the JSON pointer into the scenario's entry of `summary.json`,
/// its type.
pub type Column = (String, String, Kind);

/// The result columns of a row, after `status`, derived from what the summary holds: the
/// resolved speeds and barrier, each of [`study::PEAKS`] as `<key>` (its value) and
/// `<key>_time_s`, the run's scalars, then the criteria ([`CRITERIA_COLUMNS`]). A test checks
/// that every number of a summary entry has its column.
pub static COLUMNS: LazyLock<Vec<Column>> = LazyLock::new(|| {
    let col = |name: &str, ptr: &str, kind| (name.to_string(), ptr.to_string(), kind);
    let mut c = vec![
        col("v0", "/v0_m_s", Kind::Real),
        col("barrier_distance", "/barrier_distance_m", Kind::Real),
        col("impact_speed_m_s", "/impact_speed_m_s", Kind::Real),
    ];
    for p in study::PEAKS {
        c.push(col(p.key, &format!("/{}/value", p.key), Kind::Real));
        c.push(col(
            &format!("{}_time_s", p.key),
            &format!("/{}/time", p.key),
            Kind::Real,
        ));
    }
    c.push(col("energy_residual", "/energy_residual", Kind::Real));
    c.push(col("rebound_speed_m_s", "/rebound_speed_m_s", Kind::Real));
    c.push(col(
        "speed_search_iterations",
        "/speed_search_iterations",
        Kind::Integer,
    ));
    c.push(col("case_applied", "/case_applied", Kind::Boolean));
    c.extend(CRITERIA_COLUMNS.iter().map(|(n, p, k)| col(n, p, *k)));
    c
});

/// The criteria's columns (a table of the keys of the criteria JSON, `criteria::report`): a
/// window `t1`, `t2` is `<key>_t1_s`, `<key>_t2_s`.
pub const CRITERIA_COLUMNS: &[(&str, &str, Kind)] = &[
    ("hic15", "/hic15/value", Kind::Real),
    ("hic15_t1_s", "/hic15/t1", Kind::Real),
    ("hic15_t2_s", "/hic15/t2", Kind::Real),
    ("hic36", "/hic36/value", Kind::Real),
    ("hic36_t1_s", "/hic36/t1", Kind::Real),
    ("hic36_t2_s", "/hic36/t2", Kind::Real),
    ("head_peak_g", "/head_peak_g/value", Kind::Real),
    ("head_peak_g_time_s", "/head_peak_g/time", Kind::Real),
    ("chest_3ms_g", "/chest_3ms_g/value", Kind::Real),
    ("chest_3ms_g_t1_s", "/chest_3ms_g/t1", Kind::Real),
    ("chest_3ms_g_t2_s", "/chest_3ms_g/t2", Kind::Real),
    (
        "chest_3ms_g_continuous",
        "/chest_3ms_g/continuous/value",
        Kind::Real,
    ),
    (
        "chest_3ms_g_continuous_t1_s",
        "/chest_3ms_g/continuous/t1",
        Kind::Real,
    ),
    (
        "chest_3ms_g_continuous_t2_s",
        "/chest_3ms_g/continuous/t2",
        Kind::Real,
    ),
    ("chest_peak_g", "/chest_peak_g/value", Kind::Real),
    ("chest_peak_g_time_s", "/chest_peak_g/time", Kind::Real),
    ("nij", "/nij/value", Kind::Real),
    ("nij_time_s", "/nij/time", Kind::Real),
    ("nij_mode", "/nij/mode", Kind::Text),
    ("nij_nte", "/nij/modes/NTE/value", Kind::Real),
    ("nij_nte_time_s", "/nij/modes/NTE/time", Kind::Real),
    ("nij_ntf", "/nij/modes/NTF/value", Kind::Real),
    ("nij_ntf_time_s", "/nij/modes/NTF/time", Kind::Real),
    ("nij_nce", "/nij/modes/NCE/value", Kind::Real),
    ("nij_nce_time_s", "/nij/modes/NCE/time", Kind::Real),
    ("nij_ncf", "/nij/modes/NCF/value", Kind::Real),
    ("nij_ncf_time_s", "/nij/modes/NCF/time", Kind::Real),
    ("nij_risk_ais3plus", "/nij/risk_ais3plus", Kind::Real),
    ("olc_g", "/olc_g/value", Kind::Real),
    ("olc_g_t1_s", "/olc_g/t1", Kind::Real),
    ("olc_g_t2_s", "/olc_g/t2", Kind::Real),
    (
        "injury_risk_hic15_ais2plus",
        "/injury_risk/hic15_ais2plus",
        Kind::Real,
    ),
    (
        "injury_risk_hic15_ais3plus",
        "/injury_risk/hic15_ais3plus",
        Kind::Real,
    ),
    (
        "injury_risk_nij_ais3plus",
        "/injury_risk/nij_ais3plus",
        Kind::Real,
    ),
];

/// The summary keys that are no column: text, the scenario's own fields, where the files are.
pub const NOT_COLUMNS: &[&str] = &[
    "/title",
    "/case",
    "/communication_step_s",
    "/criteria_record",
];

/// The header of the table: `run`, the varied values, `status`... in the order of the files.
pub fn header(names: &[&str]) -> Vec<String> {
    let mut h = vec!["run".to_string()];
    h.extend(names.iter().map(|n| n.to_string()));
    h.push(COLUMNS[0].0.clone());
    h.push(COLUMNS[1].0.clone());
    h.push("status".into());
    h.extend(COLUMNS[2..].iter().map(|c| c.0.clone()));
    h
}

/// The cells of a row in the order of [`header`].
fn table_row(run: &Run, row: &Row) -> Vec<Cell> {
    let mut c = vec![Cell::I(run.index as i64)];
    c.extend(run.values.iter().map(|v| v.cell()));
    c.push(row.cells[0].clone());
    c.push(row.cells[1].clone());
    c.push(Cell::S(row.status.clone()));
    c.extend(row.cells[2..].iter().cloned());
    c
}

pub(super) fn write_csv(p: &Path, names: &[&str], runs: &[Run], rows: &[Row]) -> Result<(), Error> {
    let mut s = header(names)
        .iter()
        .map(|h| csv_text(h))
        .collect::<Vec<_>>()
        .join(",");
    s.push('\n');
    for (run, row) in runs.iter().zip(rows) {
        let cells: Vec<String> = table_row(run, row).iter().map(Cell::csv).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    std::fs::write(p, s).map_err(|e| Error::new(format!("{}: {e}", p.display())))
}

/// The table as Apache Parquet: one row group, plain columns (no compression), DOUBLE, INT64,
/// BOOLEAN and UTF-8 BYTE_ARRAY columns; the result columns are OPTIONAL (null in a failed
/// The type of each column of the table: the run, the varied values (from the first run's
/// values), then the result columns.
fn column_kinds(names: &[&str], runs: &[Run]) -> Vec<Kind> {
    let mut kinds: Vec<Kind> = vec![Kind::Integer];
    for (k, _) in names.iter().enumerate() {
        let int = runs
            .first()
            .is_some_and(|r| matches!(r.values[k], Num::I(_)));
        kinds.push(if int { Kind::Integer } else { Kind::Real });
    }
    kinds.push(COLUMNS[0].2);
    kinds.push(COLUMNS[1].2);
    kinds.push(Kind::Text);
    kinds.extend(COLUMNS[2..].iter().map(|c| c.2));
    kinds
}

/// The Parquet schema of the table: the first `required` columns and `status` are required,
/// the results optional (null in a failed run's row).
fn parquet_schema(
    header: &[String],
    kinds: &[Kind],
    required: usize,
) -> Result<parquet::schema::types::Type, parquet::errors::ParquetError> {
    use parquet::basic::{LogicalType, Repetition, Type as Physical};
    use parquet::schema::types::Type;
    let fields = header
        .iter()
        .zip(kinds)
        .enumerate()
        .map(|(c, (name, kind))| {
            let (phys, logical) = match kind {
                Kind::Real => (Physical::DOUBLE, None),
                Kind::Integer => (Physical::INT64, None),
                Kind::Boolean => (Physical::BOOLEAN, None),
                Kind::Text => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
            };
            let rep = if c < required || name == "status" {
                Repetition::REQUIRED
            } else {
                Repetition::OPTIONAL
            };
            Type::primitive_type_builder(name, phys)
                .with_repetition(rep)
                .with_logical_type(logical)
                .build()
                .map(Arc::new)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Type::group_type_builder("sweep")
        .with_fields(fields)
        .build()
}

/// Writes one column's cells of type `kind` (`def`: the definition levels of an optional one).
fn write_column<'c>(
    col: &mut parquet::file::writer::SerializedColumnWriter<'_>,
    kind: Kind,
    cells: impl Iterator<Item = &'c Cell>,
    def: Option<&[i16]>,
) -> Result<usize, parquet::errors::ParquetError> {
    use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
    match kind {
        Kind::Real => {
            let v: Vec<f64> = cells
                .filter_map(|x| match x {
                    Cell::F(f) => Some(*f),
                    Cell::I(i) => Some(*i as f64),
                    _ => None,
                })
                .collect();
            col.typed::<DoubleType>().write_batch(&v, def, None)
        }
        Kind::Integer => {
            let v: Vec<i64> = cells
                .filter_map(|x| match x {
                    Cell::I(i) => Some(*i),
                    _ => None,
                })
                .collect();
            col.typed::<Int64Type>().write_batch(&v, def, None)
        }
        Kind::Boolean => {
            let v: Vec<bool> = cells
                .filter_map(|x| match x {
                    Cell::B(b) => Some(*b),
                    _ => None,
                })
                .collect();
            col.typed::<BoolType>().write_batch(&v, def, None)
        }
        Kind::Text => {
            let v: Vec<ByteArray> = cells
                .filter_map(|x| match x {
                    Cell::S(s) => Some(ByteArray::from(s.as_str())),
                    _ => None,
                })
                .collect();
            col.typed::<ByteArrayType>().write_batch(&v, def, None)
        }
    }
}

/// row).
pub(super) fn write_parquet(
    p: &Path,
    spec: &Spec,
    runs: &[Run],
    rows: &[Row],
) -> Result<(), Error> {
    use parquet::file::properties::WriterProperties;
    use parquet::file::writer::SerializedFileWriter;
    let pe = |e: parquet::errors::ParquetError| Error::new(format!("{}: {e}", p.display()));
    let names = spec.names();
    let header = header(&names);
    let kinds = column_kinds(&names, runs);
    let required = 1 + names.len();
    let schema = parquet_schema(&header, &kinds, required).map_err(pe)?;
    let props = WriterProperties::builder()
        .set_created_by(format!("crashsim {}", env!("CARGO_PKG_VERSION")))
        .build();
    let file = std::fs::File::create(p).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
    let mut w = SerializedFileWriter::new(file, Arc::new(schema), Arc::new(props)).map_err(pe)?;
    let table: Vec<Vec<Cell>> = runs
        .iter()
        .zip(rows)
        .map(|(r, x)| table_row(r, x))
        .collect();
    let mut rg = w.next_row_group().map_err(pe)?;
    let mut c = 0;
    while let Some(mut col) = rg.next_column().map_err(pe)? {
        let cells = table.iter().map(|r| &r[c]);
        let def: Vec<i16> = cells.clone().map(|x| i16::from(*x != Cell::Null)).collect();
        let def = (c >= required && header[c] != "status").then_some(def.as_slice());
        write_column(&mut col, kinds[c], cells, def).map_err(pe)?;
        col.close().map_err(pe)?;
        c += 1;
    }
    rg.close().map_err(pe)?;
    w.close().map_err(pe)?;
    Ok(())
}
