//! What the report is written with: times as text, the table rows and head, the machine line,
//! and the targets table.

use bench::stats::Summary;
use std::fmt::Write as _;

/// Seconds as text in the unit that suits them: `12.3 ns`, `4.56 µs`, `7.89 ms`, `1.23 s`.
pub fn format_time(s: f64) -> String {
    let a = s.abs();
    if a < 1e-6 {
        format!("{:.1} ns", s * 1e9)
    } else if a < 1e-3 {
        format!("{:.2} µs", s * 1e6)
    } else if a < 1.0 {
        format!("{:.2} ms", s * 1e3)
    } else {
        format!("{:.2} s", s)
    }
}

/// The head of a table of [`row_time`] rows.
pub const TIME_HEAD: &str =
    "| benchmark | median | spread (IQR/2) | min | max | samples |\n|---|---|---|---|---|---|\n";

/// A row of times: median, spread, min, max, samples.
pub fn row_time(md: &mut String, what: &str, s: &Summary) {
    let _ = writeln!(
        md,
        "| {what} | {} | ±{:.1} % | {} | {} | {} |",
        format_time(s.median),
        s.iqr_pct() / 2.0,
        format_time(s.min),
        format_time(s.max),
        s.n
    );
}

/// A row of ratios, with the columns of [`row_time`].
pub fn row_ratio(md: &mut String, what: &str, s: &Summary) {
    let _ = writeln!(
        md,
        "| {what} | {:.3} | ±{:.1} % | {:.3} | {:.3} | {} |",
        s.median,
        s.iqr_pct() / 2.0,
        s.min,
        s.max,
        s.n
    );
}

/// The machine the bench runs on: cores, CPU model and load average.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let n = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    format!(
        "nproc = {n}, CPU: {cpu}, load average at start: {}",
        load.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    )
}

/// The limit a target sets.
#[derive(Clone, Copy)]
pub enum Limit {
    AtMost(f64),
    AtLeast(f64),
}

/// One line of the targets table: a measured figure against its limit.
pub struct Target {
    name: String,
    measured: f64,
    limit: Limit,
    note: String,
}

impl Target {
    pub fn new(
        name: impl Into<String>,
        measured: f64,
        limit: Limit,
        note: impl Into<String>,
    ) -> Self {
        Target {
            name: name.into(),
            measured,
            limit,
            note: note.into(),
        }
    }

    pub fn met(&self) -> bool {
        match self.limit {
            Limit::AtMost(l) => self.measured <= l,
            Limit::AtLeast(l) => self.measured >= l,
        }
    }
}

/// The `## Targets` table.
pub fn targets_table(md: &mut String, targets: &[Target]) {
    md.push_str(
        "## Targets\n\n| target | measured | limit | met | note |\n|---|---|---|---|---|\n",
    );
    for tg in targets {
        let (sign, limit) = match tg.limit {
            Limit::AtMost(l) => ("≤", l),
            Limit::AtLeast(l) => ("≥", l),
        };
        let _ = writeln!(
            md,
            "| {} | {:.3} | {sign} {limit} | {} | {} |",
            tg.name,
            tg.measured,
            if tg.met() { "yes" } else { "**no**" },
            tg.note
        );
    }
}
