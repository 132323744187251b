//! `crashsim sweep SPEC.json --out DIR`: a parameter sweep over the study's scenario, one row
//! per run, into `DIR/sweep.parquet` and `DIR/sweep.csv` (see `docs/sweep.md`).
//!
//! A sweep is a base scenario (the scenario JSON the study reads) and what to vary: scenario
//! fields (`impact_speed`, `case`, `precrash_time`, `after_impact`, `communication_step`) and FMU
//! parameters (`component.variable`), on a full grid or a Latin hypercube with a seed
//! ([`Spec`], [`Spec::runs`]). Each run is the study's: [`study::run_scenario`] (the initial-speed
//! search and the full run), then the criteria run ([`study::criteria_record`]) evaluated in
//! memory; its row holds the values of [`study::summary_json`], flattened ([`COLUMNS`]), so a
//! row equals the summary of the same scenario in a study, bit for bit.
//!
//! The runs are made by worker processes (`crashsim sweep-worker`, one per job slot, each
//! loading the system once): a run that crashes its worker (a SIGSEGV in a third-party FMU)
//! becomes a row with that error, and the worker is restarted. A failed run is a row whose
//! `status` is the error, never an abort.
//!
//! The result folder follows the study's rule ([`crate::outdir`]): complete or absent. The
//! rows finished so far are in a journal in the staging folder (`journal.jsonl`, every value
//! as its bits); a sweep that is stopped (a signal, an error) or killed leaves `DIR` as it
//! was and its journal beside it, and the next sweep into the same `DIR` takes up the
//! journal; a finished sweep keeps its journal as `DIR/sweep.journal`, so that a rerun (or a
//! larger spec) skips the rows already made. A row is known by its key: the run's scenario
//! (without id and title) and a fingerprint of the system's files.
//!
//! The Dask master (`python -m crashsim_fmpy.sweep`) uses the same pieces: `--plan` prints the
//! runs, `sweep-worker` makes them on the cluster, and `--rows FILE` gives the rows back to
//! `crashsim sweep`, which writes the two files; so both masters write the same bytes.

use crate::batch::Signals;
use crate::cosim::Plan;
use crate::outdir::ResultDir;
use crate::scenario::Scenario;
use crate::ssd::System;
use crate::study;
use crate::Error;
use serde::de::{MapAccess, Visitor};
use serde::Deserialize;
use serde_json::{json, Value};
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// The journal's name in the staging folder (taken up by the next run after a stop).
pub const JOURNAL: &str = "journal.jsonl";
/// The journal of a finished sweep, in `DIR`.
pub const DIR_JOURNAL: &str = "sweep.journal";

/// The scenario fields a sweep may vary (the others are FMU parameters `component.variable`).
pub const FIELDS: &[&str] = &[
    "impact_speed",
    "case",
    "precrash_time",
    "after_impact",
    "communication_step",
];

/// How the runs are chosen.
#[derive(Clone, Debug, PartialEq)]
pub enum Design {
    /// Every combination of the listed values (the first `vary` entry varies slowest).
    Grid,
    /// `n` runs of a Latin hypercube over the `[min, max]` of each entry, from `seed`
    /// ([`latin_hypercube`]).
    LatinHypercube { n: usize, seed: u64 },
}

/// A sweep as its JSON gives it.
#[derive(Clone, Debug)]
pub struct Spec {
    pub base: Scenario,
    /// What to vary, in the order of the file: a list of values (grid) or `[min, max]`.
    pub vary: Vec<(String, Vec<serde_json::Number>)>,
    pub design: Design,
}

/// `vary`, in the order of the file (serde_json's map sorts its keys).
struct Ordered(Vec<(String, Value)>);

impl<'de> Deserialize<'de> for Ordered {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Ordered;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an object: {\"name\": [values], ...}")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Ordered, A::Error> {
                let mut v = Vec::new();
                while let Some((k, x)) = m.next_entry::<String, Value>()? {
                    v.push((k, x));
                }
                Ok(Ordered(v))
            }
        }
        d.deserialize_map(V)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpec {
    base: Scenario,
    vary: Ordered,
    #[serde(default = "grid")]
    design: Value,
}

fn grid() -> Value {
    json!("grid")
}

/// The largest number of runs of a sweep.
pub const MAX_RUNS: usize = 10_000_000;

impl Spec {
    /// Reads a sweep from JSON text; `what` names the source in messages.
    pub fn from_json(text: &str, what: &str) -> Result<Spec, Error> {
        let e = |m: String| Error::new(format!("{what}: {m}"));
        let raw: RawSpec = serde_json::from_str(text).map_err(|x| e(x.to_string()))?;
        raw.base.validate().map_err(|x| e(format!("base: {x}")))?;
        let design = match &raw.design {
            Value::String(s) if s == "grid" => Design::Grid,
            Value::Object(o) => {
                let n = o.get("latin_hypercube").and_then(Value::as_u64);
                let seed = o.get("seed").and_then(Value::as_u64);
                let extra: Vec<&String> = o
                    .keys()
                    .filter(|k| *k != "latin_hypercube" && *k != "seed")
                    .collect();
                match (n, seed) {
                    (Some(n), Some(seed)) if extra.is_empty() && n >= 1 && n as usize <= MAX_RUNS => {
                        Design::LatinHypercube { n: n as usize, seed }
                    }
                    _ => {
                        return Err(e(format!(
                            "design = {}: give \"grid\" or {{\"latin_hypercube\": N, \"seed\": S}} (N runs, 1 to {MAX_RUNS}; S an integer 0 to 2^64-1)",
                            raw.design
                        )))
                    }
                }
            }
            other => {
                return Err(e(format!(
                    "design = {other}: give \"grid\" or {{\"latin_hypercube\": N, \"seed\": S}}"
                )))
            }
        };
        if raw.vary.0.is_empty() {
            return Err(e("vary is empty: name at least one value to vary".into()));
        }
        let mut vary = Vec::new();
        for (name, v) in raw.vary.0 {
            if vary.iter().any(|(n, _): &(String, _)| *n == name) {
                return Err(e(format!("vary.{name} is given twice")));
            }
            if !FIELDS.contains(&name.as_str()) && name.split('.').count() != 2 {
                return Err(e(format!(
                    "vary.{name}: not a scenario field a sweep may vary ({}) nor an FMU parameter component.variable",
                    FIELDS.join(", ")
                )));
            }
            let list: Vec<serde_json::Number> = match &v {
                Value::Array(a) if !a.is_empty() => a
                    .iter()
                    .map(|x| match x {
                        Value::Number(n) => Ok(n.clone()),
                        _ => Err(e(format!("vary.{name}: {x} is not a number"))),
                    })
                    .collect::<Result<_, _>>()?,
                _ => return Err(e(format!("vary.{name} = {v}: give a list of numbers"))),
            };
            if let Design::LatinHypercube { .. } = design {
                let (lo, hi) = match list.as_slice() {
                    [a, b] => (
                        a.as_f64().unwrap_or(f64::NAN),
                        b.as_f64().unwrap_or(f64::NAN),
                    ),
                    _ => (f64::NAN, f64::NAN),
                };
                if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                    return Err(e(format!(
                        "vary.{name} = {v}: a Latin hypercube takes [min, max] with min <= max"
                    )));
                }
            }
            vary.push((name, list));
        }
        if design == Design::Grid {
            let n = vary
                .iter()
                .try_fold(1usize, |n, (_, l)| n.checked_mul(l.len()))
                .filter(|n| *n <= MAX_RUNS);
            if n.is_none() {
                return Err(e(format!("the grid has more than {MAX_RUNS} runs")));
            }
        }
        Ok(Spec {
            base: raw.base,
            vary,
            design,
        })
    }

    /// Reads a sweep file.
    pub fn read(path: &Path) -> Result<Spec, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::new(format!("{}: {e}", path.display())))?;
        Spec::from_json(&text, &path.display().to_string())
    }

    /// Whether the varied value `name` is an integer: `case`, or an FMU Integer parameter.
    fn is_integer(&self, plan: &Plan, name: &str) -> Result<bool, Error> {
        if name == "case" {
            return Ok(true);
        }
        if FIELDS.contains(&name) {
            return Ok(false);
        }
        let (comp, var) = name.split_once('.').expect("checked: component.variable");
        let i = plan
            .component(comp)
            .map_err(|e| Error::new(format!("vary.{name}: {e}")))?;
        let v = plan.fmus[i]
            .var(var)
            .ok_or_else(|| Error::new(format!("vary.{name}: {comp} has no variable {var}")))?;
        match v.ty {
            crate::fmu::Ty::Real => Ok(false),
            crate::fmu::Ty::Integer => Ok(true),
            t => Err(Error::new(format!(
                "vary.{name}: a {} variable cannot be swept (Real and Integer can)",
                t.name()
            ))),
        }
    }

    /// The runs of the sweep, in order; `fingerprint` (of the system, [`fingerprint`]) goes
    /// into each run's key.
    pub fn runs(&self, plan: &Plan, fingerprint: &str) -> Result<Vec<Run>, Error> {
        let ints: Vec<bool> = self
            .vary
            .iter()
            .map(|(n, _)| self.is_integer(plan, n))
            .collect::<Result<_, _>>()?;
        let points: Vec<Vec<Num>> = match self.design {
            Design::Grid => {
                let lists: Vec<Vec<Num>> = self
                    .vary
                    .iter()
                    .zip(&ints)
                    .map(|((name, l), int)| {
                        l.iter()
                            .map(|x| Num::of(name, x, *int))
                            .collect::<Result<_, _>>()
                    })
                    .collect::<Result<_, _>>()?;
                let mut pts: Vec<Vec<Num>> = vec![Vec::new()];
                for l in &lists {
                    pts = pts
                        .iter()
                        .flat_map(|p| {
                            l.iter().map(move |x| {
                                let mut q = p.clone();
                                q.push(*x);
                                q
                            })
                        })
                        .collect();
                }
                pts
            }
            Design::LatinHypercube { n, seed } => {
                let bounds: Vec<(f64, f64)> = self
                    .vary
                    .iter()
                    .map(|(_, l)| (l[0].as_f64().unwrap_or(0.0), l[1].as_f64().unwrap_or(0.0)))
                    .collect();
                let u = latin_hypercube(n, bounds.len(), seed);
                for ((name, _), ((lo, hi), int)) in self.vary.iter().zip(bounds.iter().zip(&ints)) {
                    if *int && (lo.fract() != 0.0 || hi.fract() != 0.0) {
                        return Err(Error::new(format!(
                            "vary.{name} = [{lo}, {hi}]: an integer takes integer bounds"
                        )));
                    }
                }
                u.iter()
                    .map(|row| {
                        row.iter()
                            .zip(bounds.iter().zip(&ints))
                            .map(|(u, ((lo, hi), int))| {
                                if *int {
                                    let k = (u * (hi - lo + 1.0)).floor().min(hi - lo);
                                    Num::I((lo + k) as i64)
                                } else {
                                    Num::F(lo + u * (hi - lo))
                                }
                            })
                            .collect()
                    })
                    .collect()
            }
        };
        let width = points.len().saturating_sub(1).to_string().len();
        points
            .into_iter()
            .enumerate()
            .map(|(i, values)| {
                let mut sc = self.base.clone();
                sc.id = format!("{}-{i:0width$}", self.base.id);
                for ((name, _), v) in self.vary.iter().zip(&values) {
                    apply(&mut sc, name, *v)?;
                }
                let key = run_key(&sc, fingerprint);
                Ok(Run {
                    index: i,
                    values,
                    scenario: sc,
                    key,
                })
            })
            .collect()
    }

    /// The names of the varied values (the columns after `run`).
    pub fn names(&self) -> Vec<&str> {
        self.vary.iter().map(|(n, _)| n.as_str()).collect()
    }
}

/// A varied value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Num {
    I(i64),
    F(f64),
}

impl Num {
    fn of(name: &str, x: &serde_json::Number, int: bool) -> Result<Num, Error> {
        if int {
            x.as_i64().map(Num::I).ok_or_else(|| {
                Error::new(format!(
                    "vary.{name}: {x} is not an integer (the variable is one)"
                ))
            })
        } else {
            Ok(Num::F(x.as_f64().unwrap_or(f64::NAN)))
        }
    }

    fn json(self) -> Value {
        match self {
            Num::I(i) => json!(i),
            Num::F(f) => json!(f),
        }
    }

    fn cell(self) -> Cell {
        match self {
            Num::I(i) => Cell::I(i),
            Num::F(f) => Cell::F(f),
        }
    }
}

/// Sets the varied value `name` in the scenario.
fn apply(sc: &mut Scenario, name: &str, v: Num) -> Result<(), Error> {
    let real = match v {
        Num::I(i) => i as f64,
        Num::F(f) => f,
    };
    match name {
        "case" => {
            sc.case = match v {
                Num::I(i) => i32::try_from(i).unwrap_or(i32::MAX),
                Num::F(_) => unreachable!("case is an integer"),
            }
        }
        "impact_speed" => sc.impact_speed = real,
        "precrash_time" => sc.precrash_time = real,
        "after_impact" => sc.after_impact = real,
        "communication_step" => sc.communication_step = real,
        _ => {
            let (comp, var) = name.split_once('.').expect("checked: component.variable");
            sc.parameters
                .entry(comp.to_string())
                .or_default()
                .insert(var.to_string(), v.json());
        }
    }
    Ok(())
}

/// One run of the sweep.
#[derive(Clone, Debug)]
pub struct Run {
    pub index: usize,
    pub values: Vec<Num>,
    pub scenario: Scenario,
    /// What identifies its row across sweeps ([`run_key`]).
    pub key: String,
}

/// The key of a run: the scenario as JSON without its id and title, and the system's
/// fingerprint.
pub fn run_key(sc: &Scenario, fingerprint: &str) -> String {
    let mut s = sc.clone();
    s.id = String::new();
    s.title = String::new();
    format!(
        "{fingerprint}:{}",
        serde_json::to_string(&s).expect("a scenario serializes")
    )
}

/// SplitMix64 (Steele, Lea, Flood 2014, as in `java.util.SplittableRandom`): the sweep's
/// pseudo-random numbers, the same on every machine (integer arithmetic only).
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0..n (n >= 1), by rejection (no bias).
    pub fn below(&mut self, n: u64) -> u64 {
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return x % n;
            }
        }
    }
}

/// A Latin hypercube of `n` points in `[0, 1)^dims` from `seed`: for each dimension in turn, a
/// Fisher-Yates permutation of the `n` strata, then one uniform offset per point in its
/// stratum: `u[i][j] = (perm_j[i] + U) / n`. Deterministic across machines.
pub fn latin_hypercube(n: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64(seed);
    let mut u = vec![vec![0.0; dims]; n];
    for j in 0..dims {
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let k = rng.below(i as u64 + 1) as usize;
            perm.swap(i, k);
        }
        for (i, row) in u.iter_mut().enumerate() {
            row[j] = (perm[i] as f64 + rng.next_f64()) / n as f64;
        }
    }
    u
}

/// A 64-bit FNV-1a hash of the system's files (the .ssp archive, or every file under the
/// folder, in name order) and of the replacing controller FMU, as 16 hex digits: a row made
/// with other FMUs is not taken up.
pub fn fingerprint(ssp: &Path, controller: Option<&Path>) -> Result<String, Error> {
    fn add(h: &mut u64, bytes: &[u8]) {
        for b in bytes {
            *h ^= u64::from(*b);
            *h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn walk(h: &mut u64, p: &Path, rel: &Path) -> Result<(), Error> {
        let io = |e: std::io::Error| Error::new(format!("{}: {e}", p.display()));
        if p.is_dir() {
            let mut names: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(io)?
                .map(|e| e.map(|e| e.path()).map_err(io))
                .collect::<Result<_, _>>()?;
            names.sort();
            for q in names {
                let r = rel.join(q.file_name().unwrap_or_default());
                walk(h, &q, &r)?;
            }
        } else {
            add(h, rel.as_os_str().as_encoded_bytes());
            add(h, &std::fs::read(p).map_err(io)?);
        }
        Ok(())
    }
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    walk(&mut h, ssp, Path::new(""))?;
    if let Some(c) = controller {
        walk(&mut h, c, Path::new("controller"))?;
    }
    Ok(format!("{h:016x}"))
}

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
    fn wire(&self) -> Value {
        match self {
            Cell::Null => Value::Null,
            Cell::F(f) => json!(format!("f:{:016x}", f.to_bits())),
            Cell::I(i) => json!(format!("i:{i}")),
            Cell::B(b) => json!(format!("b:{b}")),
            Cell::S(s) => json!(format!("s:{s}")),
        }
    }

    fn from_wire(v: &Value) -> Option<Cell> {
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

/// The result columns of a row, after `status`: (column, JSON pointer into the scenario's
/// entry of `summary.json`, type). A peak `{"value", "time"}` is `<key>` and `<key>_time_s`;
/// a window `t1`, `t2` is `<key>_t1_s`, `<key>_t2_s`. A test checks that every number of a
/// summary entry has its column.
pub const COLUMNS: &[(&str, &str, Kind)] = &[
    ("v0", "/v0_m_s", Kind::Real),
    ("barrier_distance", "/barrier_distance_m", Kind::Real),
    ("impact_speed_m_s", "/impact_speed_m_s", Kind::Real),
    ("max_crush_m", "/max_crush_m/value", Kind::Real),
    ("max_crush_m_time_s", "/max_crush_m/time", Kind::Real),
    (
        "peak_deceleration_g",
        "/peak_deceleration_g/value",
        Kind::Real,
    ),
    (
        "peak_deceleration_g_time_s",
        "/peak_deceleration_g/time",
        Kind::Real,
    ),
    ("max_pitch_deg", "/max_pitch_deg/value", Kind::Real),
    ("max_pitch_deg_time_s", "/max_pitch_deg/time", Kind::Real),
    (
        "max_pitch_acceleration_rad_s2",
        "/max_pitch_acceleration_rad_s2/value",
        Kind::Real,
    ),
    (
        "max_pitch_acceleration_rad_s2_time_s",
        "/max_pitch_acceleration_rad_s2/time",
        Kind::Real,
    ),
    (
        "max_lower_body_displacement_m",
        "/max_lower_body_displacement_m/value",
        Kind::Real,
    ),
    (
        "max_lower_body_displacement_m_time_s",
        "/max_lower_body_displacement_m/time",
        Kind::Real,
    ),
    ("max_theta2_deg", "/max_theta2_deg/value", Kind::Real),
    ("max_theta2_deg_time_s", "/max_theta2_deg/time", Kind::Real),
    ("max_theta3_deg", "/max_theta3_deg/value", Kind::Real),
    ("max_theta3_deg_time_s", "/max_theta3_deg/time", Kind::Real),
    (
        "max_head_displacement_m",
        "/max_head_displacement_m/value",
        Kind::Real,
    ),
    (
        "max_head_displacement_m_time_s",
        "/max_head_displacement_m/time",
        Kind::Real,
    ),
    ("energy_residual", "/energy_residual", Kind::Real),
    ("rebound_speed_m_s", "/rebound_speed_m_s", Kind::Real),
    (
        "speed_search_iterations",
        "/speed_search_iterations",
        Kind::Integer,
    ),
    ("case_applied", "/case_applied", Kind::Boolean),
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

/// Runs one scenario as a sweep does: the study's run (search and full run, no CSV), the
/// criteria run evaluated in memory, and the scenario's summary entry as [`study::summary_json`]
/// writes it.
pub fn summary_of_run(plan: &Plan, sc: &Scenario) -> Result<Value, Error> {
    let mut o = study::run_scenario(plan, sc, None, None)?;
    let crit = |e: criteria::Error| Error::new(format!("criteria: {e}"));
    let tab = study::criteria_record(plan, &o)?;
    let ch = criteria::report::Channels::from_table(&tab, None).map_err(crit)?;
    o.criteria = Some(criteria::report::evaluate(&ch).map_err(crit)?.to_json());
    let mut s = study::summary_json(std::slice::from_ref(&o));
    Ok(s[&sc.id].take())
}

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
    fn failed(key: &str, error: String) -> Row {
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
fn status_of(sc: &Scenario, e: &Error) -> String {
    let prefix = format!("scenario {}: ", sc.id);
    e.0.strip_prefix(&prefix).unwrap_or(&e.0).replace('\n', " ")
}

/// Makes one run in this process.
pub fn run_one(plan: &Plan, run: &Run) -> Row {
    // On a thread of its own while the FMUs stay loaded (as crate::isolate runs a scenario).
    let r = std::thread::scope(|s| {
        s.spawn(|| summary_of_run(plan, &run.scenario))
            .join()
            .unwrap_or_else(|_| Err(Error::new("the master panicked (its message is above)")))
    });
    match r {
        Ok(entry) => Row {
            key: run.key.clone(),
            status: "ok".into(),
            cells: cells_of_summary(&entry),
        },
        Err(e) => Row::failed(&run.key, status_of(&run.scenario, &e)),
    }
}

/// A job line for a worker (what `--plan` prints): `{"index", "key", "scenario"}`.
pub fn job_line(run: &Run) -> String {
    serde_json::to_string(&json!({"index": run.index, "key": run.key, "scenario": run.scenario}))
        .expect("a job serializes")
}

/// `crashsim sweep-worker`: reads job lines on stdin, makes each run and writes its row line
/// on stdout (flushed), until stdin ends. Stray output of the FMUs goes to stderr.
pub fn worker_main(ssp: &Path, controller: Option<&Path>) -> Result<(), Error> {
    // SAFETY: plain syscalls on the standard descriptors: fd 1 is kept for the rows, and
    // stdout (fd 1) then points at stderr so that what an FMU prints cannot break a row.
    let rows_fd = unsafe {
        libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong);
        let none = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        libc::setrlimit(libc::RLIMIT_CORE, &none);
        let fd = libc::dup(1);
        if fd < 0 || libc::dup2(2, 1) < 0 {
            return Err(Error::new(format!(
                "sweep-worker: cannot set up its output: {}",
                std::io::Error::last_os_error()
            )));
        }
        fd
    };
    use std::os::fd::FromRawFd;
    // SAFETY: `rows_fd` was just duplicated and is owned here only.
    let mut out = std::io::BufWriter::new(unsafe { std::fs::File::from_raw_fd(rows_fd) });
    let mut system = System::read(ssp)?;
    if let Some(c) = controller {
        system.replace_fmu("controller", c)?;
    }
    let plan = Plan::new(&system)?;
    let stdin = std::io::stdin();
    for line in stdin.lock().lines() {
        let line = line.map_err(|e| Error::new(format!("sweep-worker: stdin: {e}")))?;
        if line.trim().is_empty() {
            continue;
        }
        let job: Value = serde_json::from_str(&line)
            .map_err(|e| Error::new(format!("sweep-worker: a job line: {e}")))?;
        let (index, key) = (
            job["index"].as_u64().unwrap_or(0) as usize,
            job["key"].as_str().unwrap_or("").to_string(),
        );
        let row = match serde_json::from_value::<Scenario>(job["scenario"].clone()) {
            Ok(scenario) => run_one(
                &plan,
                &Run {
                    index,
                    values: vec![],
                    scenario,
                    key,
                },
            ),
            Err(e) => Row::failed(&key, format!("a bad job: {e}")),
        };
        writeln!(out, "{}", row.line(index))
            .and_then(|_| out.flush())
            .map_err(|e| Error::new(format!("sweep-worker: stdout: {e}")))?;
    }
    Ok(())
}

/// The settings of `crashsim sweep`.
pub struct Options<'a> {
    pub spec: &'a Path,
    pub ssp: &'a Path,
    pub controller: Option<&'a Path>,
    pub out: &'a Path,
    pub jobs: usize,
    /// Finished rows to take (journal lines: a Dask master's, another machine's).
    pub rows: &'a [PathBuf],
    /// Make again the runs whose finished row is an error.
    pub retry_failed: bool,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// Loads the system as `crashsim check` does, and the runs of the spec, checked: each varied
/// name reaches a parameter of the right type (so that a typo is refused before any run).
pub fn load(spec: &Spec, ssp: &Path, controller: Option<&Path>) -> Result<(Plan, Vec<Run>), Error> {
    let mut system = System::read(ssp)?;
    if let Some(c) = controller {
        system.replace_fmu("controller", c)?;
    }
    let plan = Plan::new(&system)?;
    let runs = spec.runs(&plan, &fingerprint(ssp, controller)?)?;
    if let Some(first) = runs.first() {
        // The names and types (not the ranges: a value out of range is that run's error).
        for (comp, name, v) in first.scenario.overrides() {
            let i = plan
                .component(&comp)
                .map_err(|e| Error::new(format!("parameters: {e}")))?;
            let var = plan.fmus[i].var(&name).ok_or_else(|| {
                Error::new(format!(
                    "parameters.{comp}.{name}: {comp} has no such variable"
                ))
            })?;
            if var.causality != "parameter" {
                return Err(Error::new(format!(
                    "parameters.{comp}.{name}: not a parameter (its causality is {})",
                    var.causality
                )));
            }
            crate::scenario::typed(&v, var.ty, &format!("parameters.{comp}.{name}"))?;
        }
    }
    Ok((plan, runs))
}

/// `crashsim sweep SPEC --plan`: the job lines of the runs on `out`.
pub fn print_plan(spec: &Spec, ssp: &Path, controller: Option<&Path>) -> Result<String, Error> {
    let (_plan, runs) = load(spec, ssp, controller)?;
    let mut s = String::new();
    for r in &runs {
        s.push_str(&job_line(r));
        s.push('\n');
    }
    Ok(s)
}

/// Reads the rows of a journal file (lines that are not rows are skipped: a line cut by a
/// kill).
fn read_rows(text: &str, into: &mut HashMap<String, Row>) {
    for line in text.lines() {
        if let Some((_, row)) = Row::parse(line) {
            into.insert(row.key.clone(), row);
        }
    }
}

/// A worker process of the local sweep.
struct Worker {
    child: std::process::Child,
    stdin: std::process::ChildStdin,
    stdout: std::io::BufReader<std::process::ChildStdout>,
}

fn spawn_worker(exe: &Path, ssp: &Path, controller: Option<&Path>) -> Result<Worker, Error> {
    use std::os::unix::process::CommandExt;
    use std::process::{Command, Stdio};
    let mut cmd = Command::new(exe);
    cmd.arg("sweep-worker").arg("--ssp").arg(ssp);
    if let Some(c) = controller {
        cmd.arg("--controller").arg(c);
    }
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .process_group(0)
        .spawn()
        .map_err(|e| Error::new(format!("cannot start a worker ({}): {e}", exe.display())))?;
    let stdin = child.stdin.take().expect("piped");
    let stdout = std::io::BufReader::new(child.stdout.take().expect("piped"));
    Ok(Worker {
        child,
        stdin,
        stdout,
    })
}

/// The error row of a run whose worker died.
fn died(w: &mut Worker) -> String {
    use std::os::unix::process::ExitStatusExt;
    let _ = w.child.kill();
    match w.child.wait() {
        Ok(st) => match (st.signal(), st.code()) {
            (Some(sig), _) => format!(
                "the run's worker process died ({})",
                crate::isolate::signal_name(sig)
            ),
            (None, Some(c)) => {
                format!("the run's worker process exited with status {c} without a row")
            }
            _ => "the run's worker process ended without a row".into(),
        },
        Err(e) => format!("the run's worker process was lost: {e}"),
    }
}

/// One job slot: a worker process making runs from the queue, restarted when it dies.
fn slot(
    exe: &Path,
    opts: &Options,
    queue: &Mutex<std::vec::IntoIter<Run>>,
    stop: &AtomicBool,
    pids: &Mutex<Vec<u32>>,
    tx: &std::sync::mpsc::Sender<Result<(usize, Row), Error>>,
) {
    let mut worker: Option<Worker> = None;
    loop {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let Some(run) = queue.lock().expect("queue").next() else {
            break;
        };
        if worker.is_none() {
            match spawn_worker(exe, opts.ssp, opts.controller) {
                Ok(w) => {
                    pids.lock().expect("pids").push(w.child.id());
                    worker = Some(w);
                }
                Err(e) => {
                    let _ = tx.send(Err(e));
                    break;
                }
            }
        }
        let w = worker.as_mut().expect("just started");
        let mut line = String::new();
        let ok = writeln!(w.stdin, "{}", job_line(&run))
            .and_then(|_| w.stdin.flush())
            .and_then(|_| w.stdout.read_line(&mut line))
            .is_ok_and(|n| n > 0);
        let row = match ok.then(|| Row::parse(&line)).flatten() {
            Some((_, row)) if row.key == run.key => row,
            _ => {
                let e = died(w);
                worker = None;
                Row::failed(&run.key, e)
            }
        };
        if stop.load(Ordering::SeqCst) || tx.send(Ok((run.index, row))).is_err() {
            break;
        }
    }
    if let Some(mut w) = worker {
        drop(w.stdin);
        let _ = w.child.wait();
    }
}

/// A progress bar on stderr (indicatif), or nothing.
fn bar(show: bool, len: usize) -> Option<indicatif::ProgressBar> {
    if !show {
        return None;
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{elapsed:>4} [{bar:30}] {pos}/{len} runs, {per_sec}, eta {eta} {msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    Some(bar)
}

/// What a sweep did.
#[derive(Debug)]
pub struct Summary {
    pub runs: usize,
    pub made: usize,
    pub taken: usize,
    pub failed: usize,
}

/// Runs the sweep into `opts.out` (complete or absent); an interrupted sweep exits the
/// process with 128 + the signal, keeping its journal for the next run.
pub fn run(opts: &Options) -> Result<Summary, Error> {
    let spec = Spec::read(opts.spec)?;
    let (dir, salvaged) = ResultDir::begin_keeping(opts.out, JOURNAL)?;
    // The journal of this run starts with the journals it takes up, so that a run that stops
    // (whatever the reason, a refused spec too) passes them on.
    let journal_path = dir.staging().join(JOURNAL);
    let jerr = |e: std::io::Error| Error::new(format!("{}: {e}", journal_path.display()));
    let mut journal = std::fs::File::create(&journal_path)
        .map(std::io::BufWriter::new)
        .map_err(jerr)?;
    for b in &salvaged {
        journal.write_all(b).map_err(jerr)?;
        if !b.ends_with(b"\n") && !b.is_empty() {
            journal.write_all(b"\n").map_err(jerr)?;
        }
    }
    journal.flush().map_err(jerr)?;
    let staged = Staged {
        dir: Some(dir),
        journal: journal_path.clone(),
    };
    let dir = staged.dir.as_ref().expect("just set");
    let signals = Signals::install()?;
    let tmp = dir.work().join("tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| Error::new(format!("{}: {e}", tmp.display())))?;
    std::env::set_var("TMPDIR", &tmp);
    let (plan, runs) = load(&spec, opts.ssp, opts.controller)?;
    drop(plan);
    // The finished rows: a finished sweep's in DIR, a stopped one's journal, the given files.
    let mut done: HashMap<String, Row> = HashMap::new();
    if let Ok(text) = std::fs::read_to_string(opts.out.join(DIR_JOURNAL)) {
        read_rows(&text, &mut done);
    }
    for b in &salvaged {
        read_rows(&String::from_utf8_lossy(b), &mut done);
    }
    for p in opts.rows {
        let text = std::fs::read_to_string(p)
            .map_err(|e| Error::new(format!("--rows {}: {e}", p.display())))?;
        read_rows(&text, &mut done);
    }
    if opts.retry_failed {
        done.retain(|_, r| r.status == "ok");
    }
    let mut rows: Vec<Option<Row>> = runs.iter().map(|r| done.remove(&r.key)).collect();
    let taken = rows.iter().flatten().count();
    let todo: Vec<Run> = runs
        .iter()
        .zip(&rows)
        .filter(|(_, r)| r.is_none())
        .map(|(r, _)| r.clone())
        .collect();
    let made = todo.len();
    let progress = bar(opts.progress && made > 0, made);
    let exe = std::env::current_exe().map_err(|e| {
        Error::new(format!(
            "cannot find the crashsim binary to run workers: {e}"
        ))
    })?;
    let stop = AtomicBool::new(false);
    let pids: Mutex<Vec<u32>> = Mutex::new(Vec::new());
    let queue = Mutex::new(todo.into_iter());
    let (tx, rx) = std::sync::mpsc::channel();
    let outcome: Result<(), Stopped> = std::thread::scope(|s| {
        for _ in 0..opts.jobs.max(1).min(made) {
            let tx = tx.clone();
            let (exe, queue, stop, pids) = (&exe, &queue, &stop, &pids);
            s.spawn(move || slot(exe, opts, queue, stop, pids, &tx));
        }
        drop(tx);
        let halt = |why: Stopped| {
            stop.store(true, Ordering::SeqCst);
            for pid in pids.lock().expect("pids").iter() {
                // SAFETY: kill of our own worker processes (a pid already reaped is at worst
                // a stale number; workers are reaped only by their slot, after this).
                unsafe { libc::kill(*pid as i32, libc::SIGKILL) };
            }
            Err(why)
        };
        loop {
            if let Some(sig) = signals.caught() {
                return halt(Stopped::Signal(sig));
            }
            match rx.recv_timeout(std::time::Duration::from_millis(100)) {
                Ok(Ok((i, row))) => {
                    if let Err(e) =
                        writeln!(journal, "{}", row.line(i)).and_then(|_| journal.flush())
                    {
                        return halt(Stopped::Error(jerr(e)));
                    }
                    if row.status != "ok" {
                        let line = format!("run {i}: {}", row.status);
                        match &progress {
                            Some(b) => b.println(line),
                            None => eprintln!("crashsim: {line}"),
                        }
                    }
                    if let Some(b) = &progress {
                        b.inc(1);
                    }
                    rows[i] = Some(row);
                }
                Ok(Err(e)) => return halt(Stopped::Error(e)),
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => return Ok(()),
            }
        }
    });
    if let Some(b) = &progress {
        b.finish_and_clear();
    }
    drop(journal);
    let finished = rows.iter().flatten().count();
    match outcome {
        Err(Stopped::Signal(sig)) => {
            drop(staged);
            eprintln!(
                "crashsim: stopped by signal {sig}; {} is as it was; the {finished} finished rows are kept for the next sweep into it",
                opts.out.display()
            );
            std::process::exit(128 + sig)
        }
        Err(Stopped::Error(e)) => {
            return Err(Error::new(format!(
                "{e} ({} is as it was; the {finished} finished rows are kept for the next sweep into it)",
                opts.out.display()
            )));
        }
        Ok(()) => {}
    }
    let rows: Vec<Row> = rows
        .into_iter()
        .map(|r| r.expect("every run has its row"))
        .collect();
    let result = dir.result();
    let names = spec.names();
    write_csv(&result.join("sweep.csv"), &names, &runs, &rows)?;
    write_parquet(&result.join("sweep.parquet"), &spec, &runs, &rows)?;
    let mut j = String::new();
    for (i, r) in rows.iter().enumerate() {
        j.push_str(&r.line(i));
        j.push('\n');
    }
    let p = result.join(DIR_JOURNAL);
    std::fs::write(&p, j).map_err(|e| Error::new(format!("{}: {e}", p.display())))?;
    if let Some(sig) = signals.caught() {
        drop(staged);
        std::process::exit(128 + sig)
    }
    let mut staged = staged;
    staged.dir.take().expect("not yet committed").commit()?;
    Ok(Summary {
        runs: runs.len(),
        made,
        taken,
        failed: rows.iter().filter(|r| r.status != "ok").count(),
    })
}

/// The staging folder of a sweep until its commit: dropped before (an error, a signal), it
/// keeps its journal for the next sweep into the same folder if the journal holds rows, and
/// is removed otherwise.
struct Staged {
    dir: Option<ResultDir>,
    journal: PathBuf,
}

impl Drop for Staged {
    fn drop(&mut self) {
        if let Some(d) = self.dir.take() {
            if std::fs::metadata(&self.journal).is_ok_and(|m| m.len() > 0) {
                d.abandon_keeping(JOURNAL);
            }
        }
    }
}

enum Stopped {
    Signal(i32),
    Error(Error),
}

/// The header of the table: `run`, the varied values, `status`... in the order of the files.
pub fn header(names: &[&str]) -> Vec<String> {
    let mut h = vec!["run".to_string()];
    h.extend(names.iter().map(|n| n.to_string()));
    h.push(COLUMNS[0].0.into());
    h.push(COLUMNS[1].0.into());
    h.push("status".into());
    h.extend(COLUMNS[2..].iter().map(|c| c.0.to_string()));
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

fn write_csv(p: &Path, names: &[&str], runs: &[Run], rows: &[Row]) -> Result<(), Error> {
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
/// row).
fn write_parquet(p: &Path, spec: &Spec, runs: &[Run], rows: &[Row]) -> Result<(), Error> {
    use parquet::basic::{LogicalType, Repetition, Type as Physical};
    use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
    use parquet::file::properties::WriterProperties;
    use parquet::file::writer::SerializedFileWriter;
    use parquet::schema::types::Type;
    let pe = |e: parquet::errors::ParquetError| Error::new(format!("{}: {e}", p.display()));
    let names = spec.names();
    let header = header(&names);
    // The type of each column, from the first row's cells where they are set.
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
    let required = 1 + names.len();
    let fields = header
        .iter()
        .zip(&kinds)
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
        .collect::<Result<Vec<_>, _>>()
        .map_err(pe)?;
    let schema = Type::group_type_builder("sweep")
        .with_fields(fields)
        .build()
        .map_err(pe)?;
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
        match kinds[c] {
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
        .map_err(pe)?;
        col.close().map_err(pe)?;
        c += 1;
    }
    rg.close().map_err(pe)?;
    w.close().map_err(pe)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_gives_the_published_sequence() {
        // The reference sequence of SplitMix64 from seed 0 (Vigna's splitmix64.c).
        let mut r = SplitMix64(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(r.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn a_latin_hypercube_has_one_point_per_stratum_and_is_reproducible() {
        let u = latin_hypercube(20, 3, 42);
        for j in 0..3 {
            let mut strata: Vec<usize> = u.iter().map(|r| (r[j] * 20.0).floor() as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..20).collect::<Vec<_>>(), "dimension {j}");
        }
        assert_eq!(u, latin_hypercube(20, 3, 42));
        assert_ne!(u, latin_hypercube(20, 3, 43));
    }

    #[test]
    fn cells_round_trip_through_the_journal() {
        let row = Row {
            key: "k".into(),
            status: "ok".into(),
            cells: COLUMNS
                .iter()
                .enumerate()
                .map(|(i, (_, _, k))| match k {
                    Kind::Real => Cell::F(0.1 * i as f64 - 1e-300),
                    Kind::Integer => Cell::I(-(i as i64)),
                    Kind::Boolean => Cell::B(true),
                    Kind::Text => Cell::S("NCE, \"x\"".into()),
                })
                .collect(),
        };
        assert_eq!(Row::parse(&row.line(3)), Some((Some(3), row.clone())));
        let failed = Row::failed("k", "scenario x: no".into());
        assert_eq!(Row::parse(&failed.line(0)).unwrap().1, failed);
        assert_eq!(Row::parse("{\"key\": \"k\", \"sta"), None);
    }

    #[test]
    fn a_spec_is_checked_naming_the_entry() {
        let base = r#"{"id":"s","title":"t","case":5,"impact_speed":15.2778,"precrash_time":1.5}"#;
        let bad = [
            (r#"{"impact_sped":[1]}"#, "vary.impact_sped"),
            (r#"{"impact_speed":[]}"#, "give a list of numbers"),
            (r#"{"impact_speed":["a"]}"#, "is not a number"),
        ];
        for (vary, want) in bad {
            let text = format!(r#"{{"base":{base},"vary":{vary},"design":"grid"}}"#);
            let e = Spec::from_json(&text, "x.json").unwrap_err();
            assert!(e.0.contains(want), "{vary}: {e}");
        }
        let text = format!(
            r#"{{"base":{base},"vary":{{"impact_speed":[9,3]}},"design":{{"latin_hypercube":5,"seed":1}}}}"#
        );
        let e = Spec::from_json(&text, "x.json").unwrap_err();
        assert!(e.0.contains("min <= max"), "{e}");
        let text = format!(r#"{{"base":{base},"vary":{{"impact_speed":[1]}},"design":"lhs"}}"#);
        let e = Spec::from_json(&text, "x.json").unwrap_err();
        assert!(e.0.contains("design = \"lhs\""), "{e}");
        let text =
            format!(r#"{{"base":{base},"vary":{{"vehicle.mu_peak":[0.3,0.9],"case":[1,2,3]}}}}"#);
        let s = Spec::from_json(&text, "x.json").unwrap();
        assert_eq!(s.names(), ["vehicle.mu_peak", "case"]);
    }
}
