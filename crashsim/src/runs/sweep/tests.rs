//! Unit tests of the sweep's pieces.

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
