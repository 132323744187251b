//! The study's summaries with its failed scenarios.

use crate::study::{self, Outcome, Scenario};

/// A scenario's result: its outcome, or its error (which names the scenario).
pub type ScenarioResult = Result<Outcome, String>;

/// The summary as JSON, with each failed scenario as `{"title", "case", "error"}`.
pub fn summary_json(list: &[Scenario], results: &[ScenarioResult]) -> serde_json::Value {
    let outcomes: Vec<Outcome> = results
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .cloned()
        .collect();
    let mut json = study::summary_json(&outcomes);
    if let Some(m) = json.as_object_mut() {
        for (sc, r) in list.iter().zip(results) {
            if let Err(e) = r {
                m.insert(
                    sc.id.clone(),
                    serde_json::json!({"title": sc.title, "case": sc.case, "error": e}),
                );
            }
        }
    }
    json
}

/// The summary as Markdown, with a list of the failed scenarios and their errors.
pub fn summary_markdown(list: &[Scenario], results: &[ScenarioResult]) -> String {
    let outcomes: Vec<Outcome> = results
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .cloned()
        .collect();
    let mut s = study::summary_markdown(&outcomes);
    let failed: Vec<(&Scenario, &String)> = list
        .iter()
        .zip(results)
        .filter_map(|(sc, r)| r.as_ref().err().map(|e| (sc, e)))
        .collect();
    if !failed.is_empty() {
        s.push_str("\n**Failed scenarios** (no results):\n\n");
        for (sc, e) in failed {
            let prefix = format!("scenario {}: ", sc.id);
            let e = e.strip_prefix(&prefix).unwrap_or(e);
            s.push_str(&format!("- `{}` ({}): {}\n", sc.id, sc.title, e));
        }
    }
    s
}
