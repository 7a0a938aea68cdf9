//! Techniques in `compare` and `report` (issue 9): a problem with
//! `[takeoff]` is ranked on its flight plan (every sample flown), with the
//! same numbers `landing plan` gives it (same seed, same samples: the
//! planner is deterministic), and its page and the comparison carry the
//! flight strip.

use std::path::Path;

use serde_json::Value;

use crate::common::{landing, stdout_ok};

const SAMPLES: &str = "4000";

fn technique(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("problems/techniques")
        .join(format!("{name}.toml"))
        .display()
        .to_string()
}

fn json(bytes: &[u8]) -> Value {
    serde_json::from_slice(bytes).expect("JSON")
}

/// The flight plan's best target as `landing plan --format json` gives it.
fn planned_best(problem: &str) -> Value {
    let out =
        stdout_ok(landing().args(["plan", problem, "--format", "json", "--samples", SAMPLES]));
    json(&out)["targets"][0].clone()
}

#[test]
fn compare_ranks_techniques_on_their_flight_plans() {
    let dir = tempfile::tempdir().expect("temp dir");
    let tuck = technique("floor-double-back-tuck");
    let pike = technique("floor-double-back-pike");
    stdout_ok(landing().args([
        "compare",
        &tuck,
        &pike,
        "--samples",
        SAMPLES,
        "--out",
        dir.path().to_str().expect("utf-8"),
    ]));
    let doc = json(&std::fs::read(dir.path().join("compare.json")).expect("compare.json"));
    let rows = doc["strategies"].as_array().expect("rows");
    assert_eq!(rows.len(), 2);
    let mut stick = Vec::new();
    for (row, file) in rows.iter().zip([&tuck, &pike]) {
        // The same target `landing plan` recommends, exactly.
        assert_eq!(row["flight_target"], planned_best(file), "{file}");
        assert!(row["flight_baseline"].is_object());
        let p = row["flight_target"]["stick_probability"]
            .as_f64()
            .expect("p");
        stick.push((row["rank"].as_u64().expect("rank"), p));
    }
    // Ranked by the flight plan's stick probability (the default objective).
    stick.sort_by_key(|&(rank, _)| rank);
    assert!(stick[0].1 >= stick[1].1, "{stick:?}");
    // The flight columns of the CSV are the JSON's numbers.
    let mut csv = csv::Reader::from_path(dir.path().join("compare.csv")).expect("csv");
    let col = csv
        .headers()
        .expect("header")
        .iter()
        .position(|h| h == "flight_stick_probability")
        .expect("column");
    for (record, row) in csv.records().zip(rows) {
        let record = record.expect("record");
        let cell: f64 = record[col].parse().expect("number");
        assert_eq!(
            cell,
            row["flight_target"]["stick_probability"]
                .as_f64()
                .expect("p")
        );
    }
    // One flight strip per technique, stacked.
    let strips = std::fs::read_to_string(dir.path().join("compare-flights.svg")).expect("svg");
    assert_eq!(strips.matches("<svg").count(), 3, "outer + 2 strips");
    assert!(strips.contains("opening at"));
}

#[test]
fn compare_meets_touchdown_strategies_on_stick_probability() {
    let dir = tempfile::tempdir().expect("temp dir");
    let pike = technique("floor-double-back-pike");
    stdout_ok(landing().args([
        "compare",
        "paper-double",
        &pike,
        "--samples",
        SAMPLES,
        "--out",
        dir.path().to_str().expect("utf-8"),
    ]));
    let doc = json(&std::fs::read(dir.path().join("compare.json")).expect("compare.json"));
    let rows = doc["strategies"].as_array().expect("rows");
    let p_touchdown = rows[0]["target"]["stick_probability"].as_f64().expect("p");
    let p_flight = rows[1]["flight_target"]["stick_probability"]
        .as_f64()
        .expect("p");
    assert!(rows[0].get("flight_target").is_none());
    let (r0, r1) = (rows[0]["rank"].as_u64(), rows[1]["rank"].as_u64());
    // Ranked by stick probability alone; a tie keeps the input order.
    let want = if p_flight > p_touchdown {
        (Some(2), Some(1))
    } else {
        (Some(1), Some(2))
    };
    assert_eq!((r0, r1), want, "{p_touchdown} vs {p_flight}");
}

#[test]
fn report_pages_of_flight_problems_lead_with_the_technique() {
    let dir = tempfile::tempdir().expect("temp dir");
    let pike = technique("floor-double-back-pike");
    stdout_ok(landing().args([
        "report",
        &pike,
        "--samples",
        SAMPLES,
        "--out",
        dir.path().to_str().expect("utf-8"),
    ]));
    let page =
        std::fs::read_to_string(dir.path().join("floor-double-back-pike.html")).expect("page");
    assert!(page.contains("Recommended technique:"), "no technique lead");
    assert!(page.contains("Flight plan: when to open"));
    assert!(page.contains("opening at"), "no flight strip");
    let best = planned_best(&pike);
    let open_ms = format!(
        "open at {:.1} ms",
        1e3 * best["open_s"].as_f64().expect("open_s")
    );
    assert!(page.contains(&open_ms), "{open_ms} not on the page");
    let rows = json(&std::fs::read(dir.path().join("summary.json")).expect("summary"));
    assert_eq!(
        rows[0]["flight_stick_probability"],
        best["stick_probability"]
    );
    assert_eq!(rows[0]["flight_open_s"], best["open_s"]);
}
