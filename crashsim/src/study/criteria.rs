//! The criteria run of a scenario: the study's run up to the impact, then communication steps of
//! [`CRITERIA_STEP`], recording the channels the injury criteria read; and the criteria of it.

use super::csv::write_table;
use super::{Outcome, Scenario};
use crate::engine::{Plan, Refine};
use crate::Error;
use serde_json::json;
use std::path::Path;

/// The communication step of the criteria run after the impact, s: 10 kHz, what the CFC 1000
/// filter of the head acceleration needs (`criteria::filter`).
pub const CRITERIA_STEP: f64 = 1e-4;

/// The channels of a criteria run from the impact on, as they come: those of
/// `criteria::report::columns::CHANNELS` that the system has (every output is in the 1 ms CSV;
/// the 10 kHz record holds what the criteria and the ISO-MME data set read).
pub(super) struct CriteriaRecord {
    pub(super) refine: Refine,
    t_impact: f64,
    /// The index in a row (`Plan::columns`) of each recorded channel.
    picks: Vec<usize>,
    pub(super) table: criteria::csv::Table,
}

impl CriteriaRecord {
    pub(super) fn new(plan: &Plan, sc: &Scenario) -> CriteriaRecord {
        let all = plan.columns();
        let picks: Vec<usize> = criteria::report::columns::CHANNELS
            .iter()
            .filter_map(|c| all.iter().position(|a| a == c))
            .collect();
        let mut names = vec![criteria::report::columns::TIME.to_string()];
        names.extend(picks.iter().map(|&i| all[i].clone()));
        let step = CRITERIA_STEP.min(sc.communication_step);
        let rows = (sc.after_impact / step).ceil() as usize + 2;
        let columns: Vec<Vec<f64>> = (0..names.len()).map(|_| Vec::with_capacity(rows)).collect();
        CriteriaRecord {
            refine: Refine {
                from: sc.precrash_time,
                step,
            },
            t_impact: sc.precrash_time,
            picks,
            table: criteria::csv::Table { names, columns },
        }
    }

    pub(super) fn push(&mut self, t: f64, row: &[f64]) -> Result<(), Error> {
        if t >= self.t_impact - 1e-12 {
            let columns = &mut self.table.columns;
            columns[0].push(t);
            for (c, &i) in columns[1..].iter_mut().zip(&self.picks) {
                c.push(row[i]);
            }
        }
        Ok(())
    }
}

/// The criteria of `o` from its criteria run's record `tab` (what `crashsim criteria
/// <id>_10khz.csv` prints). With `dir`, also writes there `<id>_10khz.csv` (the record) and the
/// ISO-MME 1.6 data set `isomme/<id>/`, and says where they are under `record`.
pub(super) fn evaluate(
    o: &Outcome,
    tab: criteria::csv::Table,
    dir: Option<&Path>,
) -> Result<serde_json::Value, Error> {
    let id = &o.scenario.id;
    let crit = |e: criteria::Error| Error::new(format!("scenario {id}: criteria: {e}"));
    let ch = criteria::report::Channels::from_table(&tab, None).map_err(crit)?;
    let mut json = criteria::report::evaluate(&ch).map_err(crit)?.to_json();
    let Some(dir) = dir else {
        return Ok(json);
    };
    write_table(&dir.join(format!("{id}_10khz.csv")), &tab)?;
    let test = criteria::isomme::Test {
        id: id.clone(),
        title: o.scenario.title.clone(),
        impact_velocity: o.resolved.impact_speed,
        vehicle_mass: None,
        comments: vec![format!(
            "time zero: the impact, t = {} s of the run; v0 = {:?} m/s",
            o.scenario.precrash_time, o.resolved.v0
        )],
    };
    let channels = criteria::report::isomme_channels(&ch).map_err(crit)?;
    criteria::isomme::write(&dir.join("isomme").join(id), &test, &channels).map_err(crit)?;
    json["record"] = json!({
        "csv": format!("{id}_10khz.csv"),
        "isomme": format!("isomme/{id}/{id}.mme"),
        "communication_step_after_impact_s": CRITERIA_STEP.min(o.scenario.communication_step),
    });
    Ok(json)
}
