//! The summary of a study: `summary.json`, `summary.md`, and each scenario's resolved
//! parameters as an SSP parameter set.

use super::Outcome;
use serde_json::json;

/// The criteria keys a scenario's summary holds (the hook of [`summary_json`]): every key of
/// the criteria JSON, `risk` as `injury_risk` and `t0_s`, `sample_interval_s` under `record`.
pub fn criteria_json(o: &Outcome) -> Vec<(String, serde_json::Value)> {
    let Some(serde_json::Value::Object(c)) = &o.criteria else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut record = c.get("record").cloned().unwrap_or(json!({}));
    for (k, v) in c {
        match k.as_str() {
            "record" => {}
            "t0_s" | "sample_interval_s" => record[k] = v.clone(),
            "risk" => out.push(("injury_risk".to_string(), v.clone())),
            _ => out.push((k.clone(), v.clone())),
        }
    }
    out.push(("criteria_record".to_string(), record));
    out
}

/// The summary of a study as JSON: per scenario id, each peak as `{"value", "time"}` and the
/// scalars.
pub fn summary_json(outcomes: &[Outcome]) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for o in outcomes {
        let mut s = serde_json::Map::new();
        s.insert("title".into(), json!(o.scenario.title));
        s.insert("case".into(), json!(o.scenario.case));
        s.insert("case_applied".into(), json!(o.case_applied));
        for (k, p) in &o.peaks {
            s.insert((*k).into(), json!({"value": p.value, "time": p.time}));
        }
        s.insert("v0_m_s".into(), json!(o.resolved.v0));
        s.insert("impact_speed_m_s".into(), json!(o.resolved.impact_speed));
        s.insert(
            "barrier_distance_m".into(),
            json!(o.resolved.barrier_distance),
        );
        s.insert("energy_residual".into(), json!(o.energy_residual));
        s.insert("rebound_speed_m_s".into(), json!(o.rebound_speed));
        s.insert(
            "speed_search_iterations".into(),
            json!(o.resolved.iterations),
        );
        s.insert(
            "communication_step_s".into(),
            json!(o.scenario.communication_step),
        );
        for (k, v) in criteria_json(o) {
            s.insert(k, v);
        }
        m.insert(o.scenario.id.clone(), serde_json::Value::Object(s));
    }
    serde_json::Value::Object(m)
}

/// The summary as a Markdown table (value @ time after impact).
pub fn summary_markdown(outcomes: &[Outcome]) -> String {
    let mut s = String::new();
    s.push_str("| scenario | v0 (m/s) | impact (m/s) | max crush (m) | peak decel. (g) | max pitch (deg) | max pitch acc. (rad/s²) | max lower-body disp. (m) | max θ2 (deg) | max θ3 (deg) | max head disp. (m) | energy residual |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for o in outcomes {
        let mut row = format!(
            "| {} | {:.4} | {:.4} |",
            markdown_cell(&o.scenario.title),
            o.resolved.v0,
            o.resolved.impact_speed
        );
        for (_, p) in &o.peaks {
            row.push_str(&format!(" {:.4} @ {:.3} s |", p.value, p.time));
        }
        row.push_str(&format!(" {:.1e} |\n", o.energy_residual));
        s.push_str(&row);
    }
    s.push_str("\nEach peak is the largest value after the impact, with the time after the impact at which it occurs.\n");
    let not_applied: Vec<&str> = outcomes
        .iter()
        .filter(|o| !o.case_applied)
        .map(|o| o.scenario.id.as_str())
        .collect();
    if !not_applied.is_empty() {
        s.push_str(&format!(
            "\nThe controller has no parameter `case`: it ran its own control law in {}, whatever their case says.\n",
            not_applied.join(", ")
        ));
    }
    s.push_str(&criteria_markdown(outcomes));
    s
}

/// The criteria table and the findings of each control case against the free-rolling case
/// (case 1) of the same impact speed and pre-crash time; empty without criteria.
pub fn criteria_markdown(outcomes: &[Outcome]) -> String {
    let rows: Vec<(&str, &serde_json::Value)> = outcomes
        .iter()
        .filter_map(|o| Some((o.scenario.title.as_str(), o.criteria.as_ref()?)))
        .collect();
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from("\n## Injury criteria\n\n");
    s.push_str(&criteria::summary::table(&rows));
    s.push_str(
        "\nFrom the criteria run (10 kHz after the impact), filtered per SAE J211 / ISO 6487 \
         (head CFC 1000, chest and vehicle CFC 180, neck CFC 600); HIC windows and the Nij time \
         after the impact. Nij is an estimate (the neck of a 3-mass model); the risks are the NHTSA \
         curves, an indication.\n",
    );
    let mut findings = String::new();
    for o in outcomes {
        let Some(c) = &o.criteria else { continue };
        let base = outcomes.iter().find(|b| {
            b.scenario.case == 1
                && b.scenario.case != o.scenario.case
                && b.scenario.impact_speed == o.scenario.impact_speed
                && b.scenario.precrash_time == o.scenario.precrash_time
        });
        let Some((b, bc)) = base.and_then(|b| Some((b, b.criteria.as_ref()?))) else {
            continue;
        };
        findings.push_str(&format!(
            "- {} against {}: {}.\n",
            o.scenario.title,
            b.scenario.title,
            criteria::summary::findings(c, bc).join("; ")
        ));
    }
    if !findings.is_empty() {
        s.push_str("\nEach control case against free rolling at the same impact speed:\n\n");
        s.push_str(&findings);
    }
    s
}

/// Text as one cell of a Markdown table: `|` and `\\` escaped.
fn markdown_cell(text: &str) -> String {
    text.replace('\\', "\\\\").replace('|', "\\|")
}

/// Writes the resolved parameters of a scenario as an SSP parameter set.
pub fn resolved_ssv(o: &Outcome) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{id}">
  <ssv:Parameters>
    <ssv:Parameter name="controller.case"><ssv:Integer value="{case}"/></ssv:Parameter>
    <ssv:Parameter name="vehicle.v0"><ssv:Real value="{v0:?}" unit="m/s"/></ssv:Parameter>
    <ssv:Parameter name="vehicle.barrier_distance"><ssv:Real value="{bd:?}" unit="m"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#,
        id = o.scenario.id,
        case = o.scenario.case,
        v0 = o.resolved.v0,
        bd = o.resolved.barrier_distance
    )
}
