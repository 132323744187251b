//! The command line of `crashsim`: clap's derive structs, one per command, and the parsing of
//! `--step` (the one place `--step` is an option: it then travels inside each scenario).

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Co-simulation master of the crash FMUs: reads an SSP system, checks it against its FMUs and
/// runs the study's scenarios through the FMI 2.0 API.
#[derive(Parser, Debug)]
#[command(name = "crashsim", version, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Runs the scenarios (default: the paper's validation run and cases 1-5) and writes
    /// OUT/<id>.csv, OUT/<id>.ssv, OUT/summary.json and OUT/summary.md.
    Study(StudyArgs),
    /// Loads the system, checks every connector, connection and parameter binding against the
    /// FMUs, instantiates each FMU once (its GUID), then exits.
    Check(SystemArgs),
    /// Prints the built-in scenarios as JSON (a starting point for your own: `--scenario`
    /// reads this list, or one scenario object).
    Scenarios,
    /// Prints the injury criteria of a run's CSV as JSON (hic15, hic36, chest_3ms_g, nij, olc_g
    /// with their windows or times). Needs a `time` column sampled every 1e-4 s or finer (the
    /// study writes OUT/<id>_10khz.csv) and occupant.head_acceleration,
    /// occupant.chest_acceleration (m/s²); Nij needs occupant.neck_axial_force and
    /// occupant.neck_moment, OLC vehicle.v. The channels are filtered as SAE J211 / ISO 6487
    /// prescribe.
    Criteria(CriteriaArgs),
    /// Runs a parameter sweep (SPEC.json: a base scenario, what to vary, a grid or a Latin
    /// hypercube) across all cores and writes DIR/sweep.parquet and DIR/sweep.csv, one row per
    /// run (docs/sweep.md). A failed run is a row with its error; a rerun into the same DIR
    /// skips the finished rows.
    Sweep(SweepArgs),
    /// A sweep's worker: reads job lines (`crashsim sweep SPEC --plan`) on stdin, writes one
    /// row line per job on stdout (what the Dask master runs on each worker).
    #[command(hide = true)]
    SweepWorker(SystemArgs),
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The sweep: {"base": SCENARIO, "vary": {"NAME": [values] or [min, max]}, "design":
    /// "grid" or {"latin_hypercube": N, "seed": S}}.
    #[arg(value_name = "SPEC.json")]
    pub spec: PathBuf,
    #[command(flatten)]
    pub system: SystemArgs,
    /// Folder of the results (replaced whole when the sweep is complete).
    #[arg(long, value_name = "DIR", required_unless_present = "plan")]
    pub out: Option<PathBuf>,
    /// Runs in parallel, each in a worker process (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub jobs: Option<u64>,
    /// Finished rows to take instead of running them (row lines of `crashsim sweep-worker`
    /// or a DIR/sweep.journal). Repeat for several files.
    #[arg(long = "rows", value_name = "FILE")]
    pub rows: Vec<PathBuf>,
    /// Run again the runs whose finished row is an error.
    #[arg(long)]
    pub retry_failed: bool,
    /// Print the runs as job lines (JSON, one a line) and exit.
    #[arg(long)]
    pub plan: bool,
}

#[derive(Args, Debug)]
pub struct CriteriaArgs {
    /// The run's CSV file.
    #[arg(value_name = "FILE.csv")]
    pub file: PathBuf,
    /// Time zero of the criteria (s); default: the first sample.
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t0: Option<f64>,
    /// Take the channels as they are (already filtered), at any sample interval.
    #[arg(long)]
    pub prefiltered: bool,
}

#[derive(Args, Debug)]
pub struct SystemArgs {
    /// The system: an .ssp archive or a folder holding SystemStructure.ssd.
    #[arg(long, value_name = "FILE", default_value = "dist/crash.ssp")]
    pub ssp: PathBuf,
    /// Use this controller FMU instead of the system's (same contract variables).
    #[arg(long, value_name = "FMU")]
    pub controller: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct StudyArgs {
    #[command(flatten)]
    pub system: SystemArgs,
    /// Folder of the results.
    #[arg(long, value_name = "DIR", default_value = "results")]
    pub out: PathBuf,
    /// Scenario file: a JSON list of scenarios (as `crashsim scenarios` prints) or one
    /// scenario object. Repeat for several files. Default: the built-in scenarios.
    #[arg(long = "scenario", value_name = "FILE.json")]
    pub scenarios: Vec<PathBuf>,
    /// Run only these scenarios (comma-separated ids).
    #[arg(long, value_name = "ID,ID", value_delimiter = ',')]
    pub only: Option<Vec<String>>,
    /// Communication step for every scenario, s (the range of a scenario's
    /// communication_step: 1e-6 to 0.1).
    #[arg(long, value_name = "H", value_parser = parse_step, allow_hyphen_values = true)]
    pub step: Option<f64>,
    /// Scenarios run in parallel (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub jobs: Option<u64>,
    /// Run even if the CSV files are estimated above the output limit (2 GB for the whole
    /// study) or above the free space of OUT's file system.
    #[arg(long)]
    pub force: bool,
    /// Skip the criteria run of each scenario (the 10 kHz record after the impact,
    /// OUT/<id>_10khz.csv, OUT/isomme/ and the injury criteria of the summary): the 1 ms CSVs
    /// and the peaks only, in about three quarters of the time.
    #[arg(long)]
    pub no_criteria: bool,
}

/// `--step`: a number in the range a scenario file's `communication_step` has.
pub fn parse_step(text: &str) -> Result<f64, String> {
    let (lo, hi) = crashsim::study::scenario::STEP_RANGE;
    let h: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("{text:?} is not a number (a communication step in s)"))?;
    if !(h.is_finite() && (lo..=hi).contains(&h)) {
        return Err(format!(
            "{h} s is outside the allowed range [{lo}, {hi}] s of a communication step"
        ));
    }
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_is_parsed_within_its_range() {
        assert_eq!(parse_step("1e-3"), Ok(1e-3));
        assert_eq!(parse_step("0.1"), Ok(0.1));
        assert_eq!(parse_step("1e-6"), Ok(1e-6));
        for bad in ["0.2", "1e-7", "0", "-1", "NaN", "inf"] {
            let e = parse_step(bad).unwrap_err();
            assert!(e.contains("outside the allowed range"), "{bad}: {e}");
        }
    }
}
