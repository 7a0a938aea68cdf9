//! Issue 23, item 11: a Yeadon file's `totalmass` that is not positive
//! (`-53`, `0`) was ignored silently. The yeadon package documents such a
//! value as "not weighed" (its template writes `totalmass=-1`; its
//! measurements page: the key "can be omitted … or alternatively can have a
//! non-positive value"), so it still loads, with Dempster's densities as
//! they are, and `landing body` says so in the table and the JSON.

use std::fs;

use crate::common::{landing, stdout_ok};

const PROBLEM: &str = include_str!("../../problems/bodies/yeadon-gymnast-f160.toml");
const FILE: &str = include_str!("../../problems/bodies/gymnast-f160.txt");

/// `landing body` (table, then JSON) of the example with `totalmass: VALUE`.
fn body_with(totalmass: &str) -> (String, serde_json::Value) {
    let dir = tempfile::tempdir().expect("tempdir");
    assert!(FILE.contains("totalmass: 53.0"), "fixture");
    fs::write(
        dir.path().join("gymnast-f160.txt"),
        FILE.replace("totalmass: 53.0", &format!("totalmass: {totalmass}")),
    )
    .expect("write");
    let problem = dir.path().join("y.toml");
    // mass_kg (informational) must match the model's mass within 1 %:
    // 53.048 kg unscaled, 53 scaled; both within 1 % of 53.
    fs::write(&problem, PROBLEM).expect("write");
    let table = stdout_ok(landing().arg("body").arg(&problem));
    let json = stdout_ok(
        landing()
            .arg("body")
            .arg(&problem)
            .args(["--format", "json"]),
    );
    (
        String::from_utf8(table).expect("utf-8"),
        serde_json::from_slice(&json).expect("JSON"),
    )
}

#[test]
fn a_totalmass_not_positive_is_said_to_leave_the_densities() {
    for (written, value) in [("-53", -53.0), ("0", 0.0)] {
        let (table, json) = body_with(written);
        assert!(
            table.contains(&format!(
                "(Dempster's densities: the file's totalmass {written} is not positive, read as not weighed"
            )),
            "{table}"
        );
        assert_eq!(json["mass_from"], "densities");
        assert_eq!(json["totalmass_kg"].as_f64(), Some(value));
        // The unscaled model's mass, 53.04821600424028 kg (tests/all/body.rs,
        // from yeadon 2.0.1; 1e-6 as there).
        let m = json["mass_kg"].as_f64().expect("mass");
        assert!((m - 53.048_216).abs() < 1e-6 * 53.0, "{m}");
    }
    let (table, json) = body_with("53.0");
    assert!(
        table.contains("mass 53.000 kg (the file's totalmass)"),
        "{table}"
    );
    assert_eq!(json["mass_from"], "totalmass");
}
