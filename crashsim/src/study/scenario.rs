//! Scenarios: what one run of the study is, as JSON (serde_json), with the paper's as defaults.

use crate::engine::Value;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One scenario. Unknown keys are refused.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Identifier, used for file names (`results/<id>.csv`): letters, digits, `_`, `-`.
    pub id: String,
    /// Human-readable title (plots, tables).
    pub title: String,
    /// Controller case of Table 1 (1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch,
    /// 5 ABS + under-pitch).
    pub case: i32,
    /// Speed at first contact with the barrier, m/s.
    pub impact_speed: f64,
    /// Time of control before the impact, s (0: the car touches the barrier at t = 0 with
    /// `impact_speed`; > 0: the initial speed is found by a root search so that the car meets
    /// the barrier with `impact_speed` after this time, and the barrier is placed where the
    /// first rail touches then).
    pub precrash_time: f64,
    /// Simulated time after the impact, s.
    #[serde(default = "default_after_impact")]
    pub after_impact: f64,
    /// Communication step of the master, s.
    #[serde(default = "default_step")]
    pub communication_step: f64,
    /// Extra parameter values per component: `{"vehicle": {"mu_peak": 0.8}}`. Numbers are set
    /// as Real, integers as Integer if the variable is one, `true`/`false` as Boolean.
    #[serde(default)]
    pub parameters: BTreeMap<String, BTreeMap<String, serde_json::Value>>,
}

fn default_after_impact() -> f64 {
    0.4
}

fn default_step() -> f64 {
    1e-3
}

/// The longest scenario id (it names the files `<id>.csv`, `<id>.ssv`).
pub const MAX_ID_LEN: usize = 100;

/// The allowed range of a communication step (a scenario's `communication_step`, `--step`), s.
pub const STEP_RANGE: (f64, f64) = (1e-6, 0.1);

/// Parameters the study sets itself in every run, and the scenario fields that decide them:
/// `(component, variable, what to use instead)`. A scenario's `parameters` may not set them.
pub const SET_BY_THE_STUDY: &[(&str, &str, &str)] = &[
    (
        "vehicle",
        "v0",
        "the study finds v0 from impact_speed and precrash_time: set those fields",
    ),
    (
        "vehicle",
        "barrier_distance",
        "the study places the barrier from impact_speed and precrash_time: set those fields",
    ),
    ("controller", "case", "set the scenario field case"),
];

fn check(name: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Error> {
    if !(v.is_finite() && v >= lo && v <= hi) {
        return Err(Error::new(format!(
            "{name} = {v} is outside its allowed range [{lo}, {hi}] {unit}"
        )));
    }
    Ok(())
}

impl Scenario {
    /// Checks every field; the message names the field, the value and the allowed range.
    pub fn validate(&self) -> Result<(), Error> {
        let ctx = |e: Error| Error::new(format!("scenario {}: {e}", self.id));
        if self.id.is_empty()
            || !self
                .id
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(ctx(Error::new(format!(
                "id = {:?} must be non-empty letters, digits, _ or -",
                self.id
            ))));
        }
        if self.id.len() > MAX_ID_LEN {
            return Err(ctx(Error::new(format!(
                "id is {} characters long, more than the {MAX_ID_LEN} a file name of the results may take",
                self.id.len()
            ))));
        }
        if let Some(c) = self.title.chars().find(|c| c.is_control()) {
            return Err(ctx(Error::new(format!(
                "title = {:?} holds the control character {c:?}: a title is one line of text",
                self.title
            ))));
        }
        if !(1..=5).contains(&self.case) {
            return Err(ctx(Error::new(format!(
                "case = {} is outside its allowed range [1, 5]",
                self.case
            ))));
        }
        check("impact_speed", self.impact_speed, 0.1, 100.0, "m/s").map_err(ctx)?;
        check("precrash_time", self.precrash_time, 0.0, 10.0, "s").map_err(ctx)?;
        check("after_impact", self.after_impact, 0.0, 10.0, "s").map_err(ctx)?;
        check(
            "communication_step",
            self.communication_step,
            STEP_RANGE.0,
            STEP_RANGE.1,
            "s",
        )
        .map_err(ctx)?;
        // The impact and the end are communication points (t_k = k·h).
        for (name, t) in [
            ("precrash_time", self.precrash_time),
            ("after_impact", self.after_impact),
        ] {
            let n = t / self.communication_step;
            if (n - n.round()).abs() > 1e-6 {
                return Err(ctx(Error::new(format!(
                    "{name} = {t} s is not a whole number of communication steps of {} s ({n:.3} steps): the {} would fall between two communication points",
                    self.communication_step,
                    if name == "precrash_time" { "impact" } else { "end" }
                ))));
            }
        }
        for (comp, params) in &self.parameters {
            for (name, v) in params {
                if let Some((_, _, instead)) = SET_BY_THE_STUDY
                    .iter()
                    .find(|(c, n, _)| c == comp && n == name)
                {
                    return Err(ctx(Error::new(format!(
                        "parameters.{comp}.{name} is set by the study in every run and cannot be overridden: {instead}"
                    ))));
                }
                if !(v.is_number() || v.is_boolean()) {
                    return Err(ctx(Error::new(format!(
                        "parameters.{comp}.{name} = {v} must be a number or a Boolean"
                    ))));
                }
            }
        }
        Ok(())
    }

    /// Reads a scenario from JSON text.
    pub fn from_json(text: &str, what: &str) -> Result<Scenario, Error> {
        let s: Scenario =
            serde_json::from_str(text).map_err(|e| Error::new(format!("{what}: {e}")))?;
        s.validate()
            .map_err(|e| Error::new(format!("{what}: {e}")))?;
        Ok(s)
    }

    /// Reads what `crashsim scenarios` prints: a JSON list of scenarios, or one scenario object.
    /// `what` names the source (a file) in messages.
    pub fn list_from_json(text: &str, what: &str) -> Result<Vec<Scenario>, Error> {
        if text.trim_start().starts_with('[') {
            let list: Vec<Scenario> =
                serde_json::from_str(text).map_err(|e| Error::new(format!("{what}: {e}")))?;
            if list.is_empty() {
                return Err(Error::new(format!("{what}: the list holds no scenario")));
            }
            for s in &list {
                s.validate()
                    .map_err(|e| Error::new(format!("{what}: {e}")))?;
            }
            Ok(list)
        } else {
            Ok(vec![Self::from_json(text, what)?])
        }
    }

    /// The parameter overrides as master values, typed by the FMU variable's type later.
    pub fn overrides(&self) -> Vec<(String, String, serde_json::Value)> {
        let mut out = Vec::new();
        for (comp, params) in &self.parameters {
            for (name, v) in params {
                out.push((comp.clone(), name.clone(), v.clone()));
            }
        }
        out
    }

    /// End of the simulation, s.
    pub fn stop_time(&self) -> f64 {
        self.precrash_time + self.after_impact
    }
}

/// Refuses two scenarios with the same id (they would write the same files), or with ids that
/// differ only in case (the same files on a case-insensitive file system).
pub fn check_unique_ids(list: &[Scenario]) -> Result<(), Error> {
    let mut seen: BTreeMap<String, &str> = BTreeMap::new();
    for s in list {
        if let Some(prev) = seen.insert(s.id.to_ascii_lowercase(), &s.id) {
            return Err(Error::new(if prev == s.id {
                format!(
                    "two scenarios have the id {:?}: each scenario writes <id>.csv and <id>.ssv, so ids must be unique",
                    s.id
                )
            } else {
                format!(
                    "the scenario ids {prev:?} and {:?} differ only in case: they would write the same files on a case-insensitive file system",
                    s.id
                )
            }));
        }
    }
    Ok(())
}

/// A JSON parameter value as the type of the FMU variable it goes to.
pub fn typed(v: &serde_json::Value, ty: crate::engine::Ty, what: &str) -> Result<Value, Error> {
    use crate::engine::Ty;
    match (ty, v) {
        (Ty::Real, serde_json::Value::Number(n)) => Ok(Value::Real(n.as_f64().unwrap_or(f64::NAN))),
        (Ty::Integer, serde_json::Value::Number(n))
            if n.as_i64().is_some_and(|i| i32::try_from(i).is_ok()) =>
        {
            Ok(Value::Integer(n.as_i64().unwrap_or_default() as i32))
        }
        (Ty::Boolean, serde_json::Value::Bool(b)) => Ok(Value::Boolean(*b)),
        _ => Err(Error::new(format!(
            "{what} = {v} does not fit the variable's type {}",
            ty.name()
        ))),
    }
}

/// The paper's scenarios: the validation run (free rolling, 16.1 m/s at contact) and cases 1-5
/// of Table 1 (control from 1.5 s before the impact, 55 km/h at the impact).
pub fn paper() -> Vec<Scenario> {
    let v55 = 55.0 / 3.6;
    let mk = |id: &str, title: &str, case: i32, speed: f64, pre: f64| Scenario {
        id: id.to_string(),
        title: title.to_string(),
        case,
        impact_speed: speed,
        precrash_time: pre,
        after_impact: 0.4,
        communication_step: 1e-3,
        parameters: BTreeMap::new(),
    };
    vec![
        mk(
            "validation",
            "Validation: free rolling, 16.1 m/s",
            1,
            16.1,
            0.0,
        ),
        mk("case1", "Case 1: free rolling", 1, v55, 1.5),
        mk("case2", "Case 2: ABS", 2, v55, 1.5),
        mk("case3", "Case 3: ABS + AS", 3, v55, 1.5),
        mk("case4", "Case 4: ABS + anti-pitch", 4, v55, 1.5),
        mk("case5", "Case 5: ABS + under-pitch", 5, v55, 1.5),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_scenarios_are_valid_and_round_trip() {
        for s in paper() {
            s.validate().unwrap();
            let json = serde_json::to_string(&s).unwrap();
            assert_eq!(Scenario::from_json(&json, "test").unwrap(), s);
        }
    }

    #[test]
    fn unknown_key_is_refused_with_its_name() {
        let e = Scenario::from_json(
            r#"{"id":"x","title":"x","case":2,"impact_speed":15,"precrash_time":1.5,"impact_sped":3}"#,
            "x.json",
        )
        .unwrap_err();
        assert!(e.0.contains("impact_sped"), "{e}");
    }

    #[test]
    fn out_of_range_value_is_refused_with_range() {
        let e = Scenario::from_json(
            r#"{"id":"x","title":"x","case":7,"impact_speed":15,"precrash_time":1.5}"#,
            "x",
        )
        .unwrap_err();
        assert!(e.0.contains("case = 7") && e.0.contains("[1, 5]"), "{e}");
        let e = Scenario::from_json(
            r#"{"id":"x","title":"x","case":2,"impact_speed":-1,"precrash_time":1.5}"#,
            "x",
        )
        .unwrap_err();
        assert!(e.0.contains("impact_speed = -1"), "{e}");
    }
}
