//! The report of a flight problem: her chance is the flight plan's, and the
//! touchdown-state plan of its derived touchdown is a hypothesis ("if she
//! reached this touchdown"), never the headline, and marked so in the page,
//! the index, summary.csv, summary.json and compare's CSV (issue 23, item 5).

use crate::common::{edited, landing};

/// `floor-double-back-tuck` taking off downward (`vy_m_s = -1.5`): the head
/// reaches the floor at 0.21 s, so no opening time lands; the derived
/// touchdown state (the landing shape at H / I) still has a touchdown plan
/// that sticks about 97 % of the time — a state she never reaches.
fn never_lands() -> String {
    let text = std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml")
        .expect("committed example");
    edited(&text, &[("vy_m_s = 4.6", "vy_m_s = -1.5")])
}

#[test]
fn a_flight_that_never_lands_does_not_headline_its_derived_touchdown_plan() {
    let dir = tempfile::tempdir().expect("temp dir");
    let inputs = dir.path().join("inputs");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    std::fs::write(inputs.join("never.toml"), never_lands()).expect("write");
    std::fs::copy(
        "problems/paper-double.toml",
        inputs.join("paper-double.toml"),
    )
    .expect("copy");
    let out = dir.path().join("report");
    landing()
        .args(["report", "--samples", "2000", "--out"])
        .arg(&out)
        .arg(&inputs)
        .assert()
        .code(0);

    // summary.csv: the touchdown-state columns say what they plan.
    let mut rdr = csv::Reader::from_path(out.join("summary.csv")).expect("summary.csv");
    let header = rdr.headers().expect("header").clone();
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    let row = |file: &str| {
        rows.iter()
            .find(|r| r[col("input")].ends_with(file))
            .expect(file)
            .clone()
    };
    let (never, paper) = (row("never.toml"), row("paper-double.toml"));
    assert_eq!(&never[col("status")], "no target");
    assert_eq!(&never[col("touchdown_plan")], "hypothesis");
    assert_eq!(&never[col("flight_stick_probability")], "");
    assert_eq!(&never[col("flight_baseline_stick_probability")], "0");
    assert_eq!(&paper[col("touchdown_plan")], "given");

    // summary.json: the same key.
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json"),
    )
    .expect("JSON");
    let kinds: Vec<&str> = json
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r["touchdown_plan"].as_str().expect("a kind"))
        .collect();
    assert!(
        kinds.contains(&"hypothesis") && kinds.contains(&"given"),
        "{kinds:?}"
    );

    // The page: the headline is the flight's, with her own technique's
    // outcome in words; the derived plan comes after the flight plan, as a
    // hypothesis.
    let page = std::fs::read_to_string(out.join(&never[col("page")])).expect("page");
    let first_bold = page.split("<b>").nth(1).expect("a headline");
    assert!(
        first_bold.starts_with("No technique target:"),
        "{first_bold}"
    );
    assert!(
        page.contains("its nominal flight does not land (floor before last half turn)"),
        "{page}"
    );
    assert!(!page.contains("Landing plan of the derived touchdown state"));
    let flight = page
        .find("Flight plan: when to open")
        .expect("flight section");
    let hypothesis = page
        .find("If she reached this touchdown (a hypothesis)")
        .expect("the derived plan, as a hypothesis");
    assert!(flight < hypothesis);
    assert!(page[hypothesis..].contains("so it does not reach this touchdown"));

    // The paper problem's page keeps its recommendation as the headline.
    let page = std::fs::read_to_string(out.join(&paper[col("page")])).expect("page");
    assert!(page
        .split("<b>")
        .nth(1)
        .expect("headline")
        .starts_with("Recommended:"));
    assert!(!page.contains("a hypothesis"));

    // The index: the flight problem's touchdown stick % in parentheses,
    // with a note that her chance is the flight stick %.
    let index = std::fs::read_to_string(out.join("index.html")).expect("index");
    assert!(
        index.contains("title=\"if she reached the derived touchdown"),
        "{index}"
    );
    assert!(index.contains("her chance is the <b>flight stick %</b>"));
}

/// compare's CSV labels the touchdown-state columns the same way.
#[test]
fn compare_csv_marks_a_derived_touchdown_plan_as_a_hypothesis() {
    let dir = tempfile::tempdir().expect("temp dir");
    let never = dir.path().join("never.toml");
    std::fs::write(&never, never_lands()).expect("write");
    let out = dir.path().join("cmp");
    landing()
        .args(["compare", "--samples", "2000", "problems/paper-double.toml"])
        .arg(&never)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(0);
    let mut rdr = csv::Reader::from_path(out.join("compare.csv")).expect("compare.csv");
    let header = rdr.headers().expect("header").clone();
    let col = header
        .iter()
        .position(|h| h == "touchdown_plan")
        .expect("touchdown_plan");
    let kinds: Vec<String> = rdr
        .records()
        .map(|r| r.expect("row")[col].to_string())
        .collect();
    assert_eq!(kinds, ["given", "hypothesis"]);
}
