//! A sweep's spec: the base scenario, what to vary, the design; and the runs it gives.

use super::design::latin_hypercube;
use super::table::Cell;
use super::FIELDS;
use crate::engine::Plan;
use crate::study::Scenario;
use crate::Error;
use serde::de::{MapAccess, Visitor};
use serde::Deserialize;
use serde_json::{json, Value};
use std::path::Path;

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

/// The design of a spec's `design` entry.
fn design_of(design: &Value) -> Result<Design, String> {
    Ok(match design {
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
                    return Err(format!(
                        "design = {}: give \"grid\" or {{\"latin_hypercube\": N, \"seed\": S}} (N runs, 1 to {MAX_RUNS}; S an integer 0 to 2^64-1)",
                        design
                    ))
                }
            }
        }
        other => {
            return Err(format!(
                "design = {other}: give \"grid\" or {{\"latin_hypercube\": N, \"seed\": S}}"
            ))
        }
    })
}

/// The values of `vary.<name>`, checked for the design (a Latin hypercube takes `[min, max]`).
fn values_of(name: &str, v: &Value, design: &Design) -> Result<Vec<serde_json::Number>, String> {
    let list: Vec<serde_json::Number> = match v {
        Value::Array(a) if !a.is_empty() => a
            .iter()
            .map(|x| match x {
                Value::Number(n) => Ok(n.clone()),
                _ => Err(format!("vary.{name}: {x} is not a number")),
            })
            .collect::<Result<_, _>>()?,
        _ => return Err(format!("vary.{name} = {v}: give a list of numbers")),
    };
    if let Design::LatinHypercube { .. } = *design {
        let (lo, hi) = match list.as_slice() {
            [a, b] => (
                a.as_f64().unwrap_or(f64::NAN),
                b.as_f64().unwrap_or(f64::NAN),
            ),
            _ => (f64::NAN, f64::NAN),
        };
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(format!(
                "vary.{name} = {v}: a Latin hypercube takes [min, max] with min <= max"
            ));
        }
    }
    Ok(list)
}

impl Spec {
    /// Reads a sweep from JSON text; `what` names the source in messages.
    pub fn from_json(text: &str, what: &str) -> Result<Spec, Error> {
        let e = |m: String| Error::new(format!("{what}: {m}"));
        let raw: RawSpec = serde_json::from_str(text).map_err(|x| e(x.to_string()))?;
        raw.base.validate().map_err(|x| e(format!("base: {x}")))?;
        let design = design_of(&raw.design).map_err(e)?;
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
            let list = values_of(&name, &v, &design).map_err(e)?;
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
            crate::engine::Ty::Real => Ok(false),
            crate::engine::Ty::Integer => Ok(true),
            t => Err(Error::new(format!(
                "vary.{name}: a {} variable cannot be swept (Real and Integer can)",
                t.name()
            ))),
        }
    }

    /// The runs of the sweep, in order; `fingerprint` (of the system, [`super::fingerprint`]) goes
    /// into each run's key.
    pub fn runs(&self, plan: &Plan, fingerprint: &str) -> Result<Vec<Run>, Error> {
        let ints: Vec<bool> = self
            .vary
            .iter()
            .map(|(n, _)| self.is_integer(plan, n))
            .collect::<Result<_, _>>()?;
        let points = match self.design {
            Design::Grid => self.grid_points(&ints)?,
            Design::LatinHypercube { n, seed } => self.hypercube_points(n, seed, &ints)?,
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

    /// The points of the full grid: every combination of the varied values.
    fn grid_points(&self, ints: &[bool]) -> Result<Vec<Vec<Num>>, Error> {
        let lists: Vec<Vec<Num>> = self
            .vary
            .iter()
            .zip(ints)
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
        Ok(pts)
    }

    /// The points of the Latin hypercube of `n` runs (`seed`) over the varied ranges.
    fn hypercube_points(&self, n: usize, seed: u64, ints: &[bool]) -> Result<Vec<Vec<Num>>, Error> {
        let bounds: Vec<(f64, f64)> = self
            .vary
            .iter()
            .map(|(_, l)| (l[0].as_f64().unwrap_or(0.0), l[1].as_f64().unwrap_or(0.0)))
            .collect();
        let u = latin_hypercube(n, bounds.len(), seed);
        for ((name, _), ((lo, hi), int)) in self.vary.iter().zip(bounds.iter().zip(ints)) {
            if *int && (lo.fract() != 0.0 || hi.fract() != 0.0) {
                return Err(Error::new(format!(
                    "vary.{name} = [{lo}, {hi}]: an integer takes integer bounds"
                )));
            }
        }
        let points = u
            .iter()
            .map(|row| {
                row.iter()
                    .zip(bounds.iter().zip(ints))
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
            .collect();
        Ok(points)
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

    pub(super) fn cell(self) -> Cell {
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
