//! The criteria of several runs side by side as Markdown: a table of the criteria JSON of each
//! run ([`crate::report::Report::to_json`]) and the findings of each run against a baseline
//! (which criterion it raises or lowers, and by how much).

use serde_json::Value;

/// The criteria shown, in order: (JSON key, column title).
pub const SHOWN: &[(&str, &str)] = &[
    ("hic15", "HIC15"),
    ("hic36", "HIC36"),
    ("chest_3ms_g", "chest 3 ms (g)"),
    ("nij", "Nij (estimate)"),
    ("olc_g", "OLC (g)"),
];

fn value(c: &Value, key: &str) -> Option<f64> {
    c.get(key)?.get("value")?.as_f64()
}

fn cell(c: &Value, key: &str) -> String {
    let Some(v) = value(c, key) else {
        return "n/a".into();
    };
    let ms = |k: &str| c[key][k].as_f64().map(|t| t * 1e3);
    match key {
        "hic15" | "hic36" => match (ms("t1"), ms("t2")) {
            (Some(a), Some(b)) => format!("{v:.1} ({a:.1}-{b:.1} ms)"),
            _ => format!("{v:.1}"),
        },
        "nij" => format!(
            "{v:.3} ({} @ {:.1} ms)",
            c[key]["mode"].as_str().unwrap_or("?"),
            ms("time").unwrap_or(f64::NAN)
        ),
        _ => format!("{v:.2}"),
    }
}

/// A Markdown table: one row per `(title, criteria JSON)`, with the AIS 3+ head risk.
pub fn table(rows: &[(&str, &Value)]) -> String {
    let mut s = String::from("| scenario |");
    for (_, t) in SHOWN {
        s.push_str(&format!(" {t} |"));
    }
    s.push_str(" P(AIS 2+) head | P(AIS 3+) head | P(AIS 3+) neck |\n|---|");
    s.push_str(&"---|".repeat(SHOWN.len() + 3));
    s.push('\n');
    for (title, c) in rows {
        s.push_str(&format!("| {title} |"));
        for (k, _) in SHOWN {
            s.push_str(&format!(" {} |", cell(c, k)));
        }
        let pct = |k: &str| {
            c["risk"][k]
                .as_f64()
                .map_or("n/a".into(), |p| format!("{:.1} %", 100.0 * p))
        };
        s.push_str(&format!(
            " {} | {} | {} |\n",
            pct("hic15_ais2plus"),
            pct("hic15_ais3plus"),
            pct("nij_ais3plus")
        ));
    }
    s
}

/// One line per criterion: how `run` compares with `baseline` ("raises HIC15 by 12.3 % (156.0
/// to 175.2)").
pub fn findings(run: &Value, baseline: &Value) -> Vec<String> {
    let mut out = Vec::new();
    for (k, t) in SHOWN {
        let (Some(a), Some(b)) = (value(run, k), value(baseline, k)) else {
            continue;
        };
        let rel = if b != 0.0 {
            100.0 * (a / b - 1.0)
        } else {
            f64::NAN
        };
        let verb = if a > b {
            "raises"
        } else if a < b {
            "lowers"
        } else {
            "leaves unchanged"
        };
        out.push(format!(
            "{verb} {t} by {:.1} % ({b:.3} to {a:.3})",
            rel.abs()
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn table_and_findings() {
        let a = json!({"hic15": {"value": 100.0, "t1": 0.01, "t2": 0.02},
                       "olc_g": {"value": 20.0}, "risk": {"hic15_ais3plus": 0.01}});
        let b = json!({"hic15": {"value": 110.0, "t1": 0.01, "t2": 0.02},
                       "olc_g": {"value": 19.0}, "risk": {}});
        let t = table(&[("a", &a), ("b", &b)]);
        assert!(t.contains("| a | 100.0 (10.0-20.0 ms) |"), "{t}");
        assert!(t.contains("n/a"), "{t}");
        let f = findings(&b, &a);
        assert_eq!(f[0], "raises HIC15 by 10.0 % (100.000 to 110.000)");
        assert_eq!(f[1], "lowers OLC (g) by 5.0 % (20.000 to 19.000)");
    }
}
