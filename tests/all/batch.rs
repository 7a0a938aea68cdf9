//! `landing compare` and `landing report`.

use std::path::{Path, PathBuf};
use std::process::Command as Process;

use crate::common::{landing, panicking_double, stdout_ok};

const DOUBLE: &str = include_str!("../../problems/paper-double.toml");
const SINGLE: &str = include_str!("../../problems/paper-single.toml");

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = stdout_ok(landing().args(args));
    serde_json::from_slice(&out).expect("JSON")
}

/// compare ranks the single above the double (Fig. 9: longer in window) and
/// its rows are exactly what `plan` reports for each problem alone.
#[test]
fn compare_ranks_paper_dismounts_and_agrees_with_plan() {
    let flags = ["--samples", "5000", "--seed", "4"];
    let mut args = vec![
        "compare",
        "paper-single",
        "paper-double",
        "--format",
        "json",
    ];
    args.extend(flags);
    let cmp = json_of(&args);
    let rows = cmp["strategies"].as_array().expect("strategies");
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["problem"], "paper-single");
    assert_eq!(rows[0]["rank"], 1);
    assert_eq!(rows[1]["rank"], 2);
    for (row, name) in rows.iter().zip(["paper-single", "paper-double"]) {
        let mut a = vec!["plan", name, "--format", "json"];
        a.extend(flags);
        let plan = json_of(&a);
        assert_eq!(
            row["target"], plan["targets"][0],
            "{name}: target differs from plan"
        );
        assert_eq!(
            row["baseline"], plan["baseline"],
            "{name}: baseline differs from plan"
        );
    }
}

#[test]
fn compare_writes_csv_json_and_svgs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/strategies");
    landing()
        .args(["compare", "--samples", "2000", "--out"])
        .arg(dir.path())
        .args(
            [
                "double-layout.toml",
                "double-piked.toml",
                "double-tucked.toml",
            ]
            .map(|f| root.join(f)),
        )
        .assert()
        .success()
        .stdout(predicates::str::contains("Layout"));
    let mut rdr = csv::Reader::from_path(dir.path().join("compare.csv")).expect("csv");
    let icm_col = rdr
        .headers()
        .expect("header")
        .iter()
        .position(|h| h == "icm_kg_m2")
        .expect("icm_kg_m2 column");
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 3);
    // Each strategy's target stays inside its [strategy] Icm range.
    let ranges = [(11.5, 13.05), (8.5, 11.5), (6.63, 8.5)];
    for (row, (lo, hi)) in rows.iter().zip(ranges) {
        let icm: f64 = row[icm_col].parse().expect("icm");
        assert!(
            icm >= lo - 1e-12 && icm <= hi + 1e-12,
            "{icm} outside [{lo}, {hi}]"
        );
    }
    for svg in ["compare-bands.svg", "compare-stick.svg"] {
        let text = std::fs::read_to_string(dir.path().join(svg)).expect("svg");
        assert!(text.starts_with("<svg") && text.contains("Layout"), "{svg}");
    }
}

/// A folder with the paper problems, a broken file and an unknown-key file.
fn report_inputs(dir: &Path) -> PathBuf {
    let inputs = dir.join("inputs");
    std::fs::create_dir_all(inputs.join("nested")).expect("mkdir");
    std::fs::write(inputs.join("paper-single.toml"), SINGLE).expect("write");
    std::fs::write(inputs.join("nested/paper-double.toml"), DOUBLE).expect("write");
    std::fs::write(inputs.join("broken.toml"), "name = \"half a file\nmass =").expect("write");
    std::fs::write(
        inputs.join("unknown.toml"),
        DOUBLE.replace("toe_m = 0.19", "toe_m = 0.19\nshoe_size = 38"),
    )
    .expect("write");
    std::fs::write(inputs.join("notes.txt"), "not a problem").expect("write");
    inputs
}

fn run_report(inputs: &Path, out: &Path) -> assert_cmd::assert::Assert {
    landing()
        .args(["report", "--samples", "3000"])
        .arg(inputs)
        .arg("--out")
        .arg(out)
        .assert()
}

/// Progress without a terminal: one `report: [k/N] INPUT: ok|error` line
/// per problem on stderr (the library's progress callback, told as each
/// page is written), every k from 1 to N once, each input once with its
/// status.
#[test]
fn report_prints_one_progress_line_per_problem() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = report_inputs(dir.path());
    let out = dir.path().join("report");
    let done = run_report(&inputs, &out).code(1);
    let stderr = String::from_utf8_lossy(&done.get_output().stderr).into_owned();
    let mut counts = Vec::new();
    let mut seen = Vec::new();
    for line in stderr.lines() {
        let Some(rest) = line.strip_prefix("report: [") else {
            continue;
        };
        let (k, rest) = rest.split_once("/4] ").expect("k/N");
        counts.push(k.parse::<usize>().expect("k"));
        let (input, status) = rest.rsplit_once(": ").expect("input: status");
        seen.push((input.to_string(), status.to_string()));
    }
    counts.sort();
    assert_eq!(counts, [1, 2, 3, 4], "{stderr}");
    seen.sort();
    let shown = |p: &str| inputs.join(p).display().to_string();
    assert_eq!(
        seen,
        [
            (shown("broken.toml"), "error".to_string()),
            (shown("nested/paper-double.toml"), "ok".to_string()),
            (shown("paper-single.toml"), "ok".to_string()),
            (shown("unknown.toml"), "error".to_string()),
        ],
        "{stderr}"
    );
}

/// `--out -` (standard output to the file commands) is refused for the
/// folder commands before any work: exit 2, the flag named, nothing made.
#[test]
fn report_and_compare_refuse_out_dash() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("p.toml");
    std::fs::write(&problem, SINGLE).expect("write");
    for args in [
        vec!["report", "p.toml", "--out", "-"],
        vec!["compare", "paper-single", "--out", "-"],
    ] {
        landing()
            .current_dir(dir.path())
            .args(&args)
            .assert()
            .code(2)
            .stderr(predicates::str::contains(
                "flag --out = -: this command writes a folder, not standard output",
            ));
    }
    assert!(!dir.path().join("-").exists());
}

#[test]
fn report_isolates_bad_files_and_writes_every_page() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = report_inputs(dir.path());
    let out = dir.path().join("report");
    run_report(&inputs, &out).code(1);
    let mut rdr = csv::Reader::from_path(out.join("summary.csv")).expect("summary.csv parses");
    let header = rdr.headers().expect("header").clone();
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 4, "the .txt file is not a problem");
    for row in &rows {
        let input = &row[col("input")];
        let page = std::fs::read_to_string(out.join(&row[col("page")])).expect("page exists");
        if input.ends_with("broken.toml") || input.ends_with("unknown.toml") {
            assert_eq!(&row[col("status")], "error", "{input}");
            assert!(page.contains("Error"), "{input}: error page");
        } else {
            assert_eq!(&row[col("status")], "ok", "{input}");
            assert!(
                page.contains("Recommended:") && page.contains("<svg"),
                "{input}: page"
            );
        }
    }
    let unknown = rows
        .iter()
        .find(|r| r[col("input")].ends_with("unknown.toml"))
        .expect("row");
    assert!(unknown[col("error")].contains("gymnast.shoe_size"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("json"))
            .expect("parses");
    assert_eq!(json.as_array().map(Vec::len), Some(4));
    let index = std::fs::read_to_string(out.join("index.html")).expect("index");
    assert!(
        !index.contains("http://") && !index.contains("https://"),
        "no network references"
    );
    for row in &rows {
        assert!(index.contains(&format!("href=\"{}\"", &row[col("page")])));
    }
}

/// Same inputs and seed, identical files; a rerun over a partial folder
/// completes it; no temporary files are left behind.
#[test]
fn report_is_deterministic_and_rerun_completes_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = report_inputs(dir.path());
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    run_report(&inputs, &a).code(1);
    run_report(&inputs, &b).code(1);
    // Simulate a run killed part way: remove some files, then rerun.
    std::fs::remove_file(b.join("index.html")).expect("rm");
    std::fs::remove_file(b.join("paper-single.html")).expect("rm");
    run_report(&inputs, &b).code(1);
    let names = |d: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(&a), names(&b));
    assert!(
        names(&a).iter().all(|n| !n.contains(".tmp-")),
        "temporary file left: {:?}",
        names(&a)
    );
    for n in names(&a) {
        assert!(
            std::fs::read(a.join(&n)).expect("a") == std::fs::read(b.join(&n)).expect("b"),
            "{n} differs"
        );
    }
}

#[test]
fn report_bad_usage_exits_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    landing()
        .args(["report", "/no/such/folder", "--out"])
        .arg(dir.path())
        .assert()
        .code(2)
        .stderr(predicates::str::contains("/no/such/folder"));
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).expect("mkdir");
    landing()
        .arg("report")
        .arg(&empty)
        .arg("--out")
        .arg(dir.path().join("o"))
        .assert()
        .code(2);
    landing()
        .args(["report", "--out"])
        .arg(dir.path())
        .assert()
        .code(2);
}

/// What to install when the Chromium test cannot run (Debian's packages,
/// as .ci/run installs them; the font is for the text the test looks for).
const INSTALL_CHROMIUM: &str = "apt-get install chromium fonts-dejavu-core (.ci/run installs both)";

/// Chromium's executable: `chromium` or `chromium-browser` on `PATH` (or in
/// /usr/bin), else why not, with what to install. An `Err`, not a panic:
/// the test fails with that one message, no backtrace.
fn chromium() -> Result<PathBuf, String> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    let dirs = std::env::split_paths(&path).chain([PathBuf::from("/usr/bin")]);
    for dir in dirs {
        for name in ["chromium", "chromium-browser"] {
            let c = dir.join(name);
            if c.is_file() {
                return Ok(c);
            }
        }
    }
    Err(format!(
        "Chromium is needed for this test and was not found (chromium or chromium-browser on \
         PATH): {INSTALL_CHROMIUM}"
    ))
}

fn headless(profile: &Path) -> Result<Process, String> {
    let mut c = Process::new(chromium()?);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--window-size=1280,900",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    Ok(c)
}

/// Run a Chromium command line; a Chromium that cannot be started fails
/// the test with the reason and what to install.
fn run_chromium(c: &mut Process) -> Result<std::process::Output, String> {
    c.output().map_err(|e| {
        format!(
            "cannot run {}: {e}: {INSTALL_CHROMIUM}",
            c.get_program().to_string_lossy()
        )
    })
}

/// index.html opens from disk in headless Chromium: the screenshot is not
/// blank, and the rendered page holds the summary table with a row per
/// problem.
#[test]
fn index_renders_in_headless_chromium() -> Result<(), String> {
    let dir = tempfile::tempdir().expect("tempdir");
    // Chromium is looked for before the report is made.
    let mut chromium = headless(&dir.path().join("p1"))?;
    let inputs = report_inputs(dir.path());
    let out = dir.path().join("report");
    run_report(&inputs, &out).code(1);
    let url = format!("file://{}", out.join("index.html").display());
    let shot = dir.path().join("index.png");
    let status = run_chromium(
        chromium
            .arg(format!("--screenshot={}", shot.display()))
            .arg(&url),
    )?;
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&status.stderr)
    );

    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&shot).expect("png"),
    ));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let px = info.color_type.samples();
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(px).collect();
    let dark = pixels
        .iter()
        .filter(|p| p.iter().take(3).all(|&c| c < 128))
        .count();
    let tinted = pixels
        .iter()
        .filter(|p| p.len() >= 3 && p[0] != p[2])
        .count();
    // Text is dark; the header row and error rows are tinted. A blank page
    // has neither.
    assert!(dark > 2000, "screenshot looks blank: {dark} dark pixels");
    assert!(
        tinted > 2000,
        "no table shading in the screenshot: {tinted} tinted pixels"
    );

    let dom = run_chromium(
        headless(&dir.path().join("p2"))?
            .arg("--dump-dom")
            .arg(&url),
    )?;
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert!(dom.contains("<table id=\"summary\">"), "{dom}");
    assert_eq!(
        dom.matches("<tr").count(),
        5,
        "header and four problem rows: {dom}"
    );
    Ok(())
}

/// A report over 200 generated problems finishes with a row for each.
/// (Its wall time with the default samples is in README.md.)
#[test]
fn report_over_200_generated_problems() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("many");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    for k in 0..200 {
        let base = if k % 2 == 0 { SINGLE } else { DOUBLE };
        let mass = 55.0 + (k % 20) as f64;
        let text = base
            .replace("mass_kg = 72.5227", &format!("mass_kg = {mass}"))
            .replace("name = \"", &format!("name = \"#{k:03} "));
        std::fs::write(inputs.join(format!("gymnast-{k:03}.toml")), text).expect("write");
    }
    let out = dir.path().join("report");
    landing()
        .args(["report", "--samples", "1000"])
        .arg(&inputs)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let mut rdr = csv::Reader::from_path(out.join("summary.csv")).expect("csv");
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 200);
    assert!(rows.iter().all(|r| &r[2] == "ok"));
}

/// The committed comparisons in results/compare are what `landing compare`
/// writes now (run from the repository root, as README.md says).
#[test]
fn committed_comparisons_are_current() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cases: [(&str, &[&str]); 2] = [
        (
            "double-touchdown",
            &[
                "problems/strategies/double-layout.toml",
                "problems/strategies/double-piked.toml",
                "problems/strategies/double-tucked.toml",
            ],
        ),
        (
            "single-vs-double",
            &["problems/paper-single.toml", "problems/paper-double.toml"],
        ),
    ];
    for (name, problems) in cases {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = stdout_ok(
            landing()
                .current_dir(root)
                .arg("compare")
                .args(problems)
                .arg("--out")
                .arg(dir.path()),
        );
        let committed = root.join("results/compare").join(name);
        assert!(
            out == std::fs::read(committed.join("ranking.txt")).expect("ranking"),
            "{name}/ranking.txt is stale"
        );
        for f in [
            "compare.csv",
            "compare.json",
            "compare-bands.svg",
            "compare-stick.svg",
        ] {
            let fresh = std::fs::read(dir.path().join(f)).expect("fresh");
            assert!(
                fresh == std::fs::read(committed.join(f)).expect("committed"),
                "results/compare/{name}/{f} is stale"
            );
        }
    }
}

/// Issue 7, defect 1b: a problem that fails (here the file that panicked
/// the planner, `touchdown_timing_s = 1e200`, which the reader now refuses
/// at load time, defect 1's fix) becomes an error row and an error page; the
/// other problem's page and the whole summary are still written; exit 1
/// (not 101 with no files). A panic or non-finite figure inside the
/// computation is isolated by the same `isolate::isolated` (its unit tests;
/// `compare_isolates_a_strategy_whose_computation_fails` through
/// `report::compare`).
#[test]
fn report_isolates_a_problem_that_fails() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("inputs");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    std::fs::write(inputs.join("paper-single.toml"), SINGLE).expect("write");
    std::fs::write(inputs.join("timing.toml"), panicking_double()).expect("write");
    let out = dir.path().join("report");
    run_report(&inputs, &out).code(1);
    let mut rdr = csv::Reader::from_path(out.join("summary.csv")).expect("summary.csv");
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 2);
    let (single, timing) = if rows[0][0].ends_with("paper-single.toml") {
        (&rows[0], &rows[1])
    } else {
        (&rows[1], &rows[0])
    };
    assert_eq!(&single[2], "ok");
    assert_eq!(&timing[2], "error");
    assert!(
        timing[3].contains("timing.toml"),
        "names the file: {}",
        &timing[3]
    );
    let page = std::fs::read_to_string(out.join(&timing[1])).expect("error page");
    assert!(page.contains("Error") && page.ends_with("</html>\n"));
    let page = std::fs::read_to_string(out.join(&single[1])).expect("page");
    assert!(page.contains("Recommended:") && page.ends_with("</html>\n"));
    assert!(out.join("index.html").exists());
}

/// Issue 7, defect 1b, for `compare`: the value that panicked the planner
/// (`touchdown_timing_s = 1e200`, the sweep's case) is now refused by the
/// problem reader, so `compare` refuses the file as bad input before any
/// work: exit 2 naming the key, nothing written (never 101). A computation
/// that fails is isolated: the next test.
#[test]
fn compare_refuses_a_strategy_file_that_does_not_load() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("timing.toml");
    std::fs::write(&bad, panicking_double()).expect("write");
    let out = dir.path().join("cmp");
    let assert = landing()
        .args(["compare", "--samples", "2000", "paper-single"])
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr);
    assert!(
        stderr.contains("timing.toml") && stderr.contains("uncertainty.touchdown_timing_s"),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing written");
}

/// Issue 7, defect 1b, for `compare` at the library level (no problem file
/// or flag can make the planner fail any more): values the reader refuses,
/// set on loaded problems, make one strategy's computation panic (a NaN
/// `inertia_min_kg_m2` reaches a clamp) and another's window non-finite (a
/// NaN `toe_m`). Each is that strategy's error row naming its source and
/// what failed; the good strategy is planned exactly as alone.
#[test]
fn compare_isolates_a_strategy_whose_computation_fails() {
    use landing::plan::PlanSettings;
    let good = crate::common::paper("paper-single");
    let mut panics = crate::common::paper("paper-double");
    panics.source = "panics.toml".to_string();
    panics.gymnast.inertia_min_kg_m2 = f64::NAN;
    let mut non_finite = crate::common::paper("paper-double");
    non_finite.source = "non-finite.toml".to_string();
    non_finite.gymnast.toe_m = f64::NAN;
    let settings = |p: &landing::Problem| {
        let mut s = PlanSettings::new(p.model.balance_rule);
        s.samples = 500;
        s
    };
    let results = landing::report::compare(&[panics, good.clone(), non_finite], &settings);
    assert_eq!(results.len(), 3);
    let alone = landing::compare::StrategyResult::compute(&good, &settings(&good));
    assert_eq!(results[1].error(), None);
    assert_eq!(
        results[1].outcome.as_ref().ok().map(|s| &s.plan),
        alone.outcome.as_ref().ok().map(|s| &s.plan)
    );
    let panicked = results[0].error().expect("an error row");
    assert!(
        panicked.starts_with("panics.toml: the computation panicked"),
        "{panicked}"
    );
    let non_finite = results[2].error().expect("an error row");
    assert!(
        non_finite.starts_with("non-finite.toml: ")
            && non_finite.contains("is not a finite number"),
        "{non_finite}"
    );
    assert_eq!(landing::compare::ranks(&results), vec![2, 1, 3]);
}

/// `compare`'s ranking puts a failed strategy after every planned one, and
/// its CSV, JSON and table rows carry the message (library level: no
/// problem needed to fail).
#[test]
fn compare_ranks_failed_strategies_last_with_their_message() {
    use landing::compare::{self, StrategyResult};
    use landing::plan::PlanSettings;
    let problem = crate::common::paper("paper-single");
    let mut settings = PlanSettings::new(problem.model.balance_rule);
    settings.samples = 500;
    let failed = StrategyResult {
        source: "broken.toml".to_string(),
        name: "Broken".to_string(),
        outcome: Err("broken.toml: the computation panicked: boom".to_string()),
    };
    let ok = StrategyResult::compute(&problem, &settings);
    let both = [failed, ok];
    assert_eq!(compare::ranks(&both), vec![2, 1]);
    let csv = compare::csv(&both);
    assert!(csv.contains("broken.toml,Broken,2,error,broken.toml: the computation panicked: boom,"));
    let json: serde_json::Value = serde_json::from_str(&compare::json(&both)).expect("json");
    assert_eq!(json["strategies"][0]["status"], "error");
    assert!(json["strategies"][0]["target"].is_null());
    assert_eq!(json["strategies"][1]["status"], "ok");
    assert!(compare::table(&both).contains("error: broken.toml"));
    // Bands, stick curves and (issue 8) the postures of the planned one.
    let names: Vec<String> = compare::svgs(&both)
        .expect("svgs")
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    assert_eq!(
        names,
        [
            "compare-bands.svg",
            "compare-stick.svg",
            "compare-postures.svg"
        ]
    );
}

/// Issue 7, defect 6: a FIFO named `*.toml` is skipped with a warning (it
/// hung `report` before), a link back to the folder is not followed (41
/// copies of one problem before), and a link to a problem already found is
/// the same problem.
#[test]
fn report_skips_fifos_and_does_not_follow_symlink_loops() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("inputs");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    std::fs::write(inputs.join("paper-single.toml"), SINGLE).expect("write");
    std::os::unix::fs::symlink(".", inputs.join("loop")).expect("symlink");
    std::os::unix::fs::symlink("paper-single.toml", inputs.join("same.toml")).expect("symlink");
    crate::common::mkfifo(&inputs.join("pipe.toml"));
    let out = dir.path().join("report");
    let assert = landing()
        .args(["report", "--samples", "500"])
        .arg(&inputs)
        .arg("--out")
        .arg(&out)
        .timeout(std::time::Duration::from_secs(120))
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr);
    assert!(
        stderr.contains("pipe.toml") && stderr.contains("not a regular file"),
        "{stderr}"
    );
    assert!(
        stderr.contains("loop") && stderr.contains("not followed"),
        "{stderr}"
    );
    let mut rdr = csv::Reader::from_path(out.join("summary.csv")).expect("summary.csv");
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 1, "one problem, found once");
    assert!(rows[0][0].ends_with("paper-single.toml"));
}

/// Issue 7, defect 7: the temporary files a `kill -9` leaves (today's
/// `.NAME.landing-tmp`, and the `.NAME.tmp-PID` of earlier versions) are
/// removed by the next run, whose outputs are whole.
#[test]
fn report_rerun_removes_temp_files_a_kill_left() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("inputs");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    std::fs::write(inputs.join("paper-single.toml"), SINGLE).expect("write");
    let out = dir.path().join("report");
    run_report(&inputs, &out).success();
    let stale = [".index.html.tmp-4242", ".paper-single.html.landing-tmp"];
    for s in stale {
        std::fs::write(out.join(s), "<!DOCTYPE html>\n<html><head><ti").expect("write");
    }
    run_report(&inputs, &out).success();
    for s in stale {
        assert!(!out.join(s).exists(), "{s} left behind");
    }
    for page in ["index.html", "paper-single.html"] {
        let text = std::fs::read_to_string(out.join(page)).expect("page");
        assert!(text.ends_with("</html>\n"), "{page} is whole");
    }
    let names: Vec<String> = std::fs::read_dir(&out)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.starts_with('.')), "{names:?}");
}

/// Issue 7, defect 5, folder outputs: an existing `--out` that is not a
/// folder (a regular file, a device, a FIFO) is refused with exit 2 and left
/// as it was.
#[test]
fn folder_out_that_is_not_a_folder_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("file.txt");
    std::fs::write(&file, "keep").expect("write");
    let fifo = dir.path().join("fifo");
    crate::common::mkfifo(&fifo);
    let device = crate::common::device(dir.path());
    for out in [&file, &fifo, &device] {
        for args in [
            &["report", "--samples", "100", "problems/paper-single.toml"][..],
            &["compare", "--samples", "100", "paper-single"][..],
            &["reproduce"][..],
        ] {
            landing()
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .args(args)
                .arg("--out")
                .arg(out)
                .timeout(std::time::Duration::from_secs(120))
                .assert()
                .code(2)
                .stderr(predicates::str::contains("not a folder"));
        }
    }
    assert_eq!(std::fs::read_to_string(&file).expect("read"), "keep");
    use std::os::unix::fs::FileTypeExt;
    let kind = std::fs::symlink_metadata(&fifo).expect("fifo").file_type();
    assert!(kind.is_fifo());
    let kind = std::fs::symlink_metadata(&device)
        .expect("device")
        .file_type();
    assert!(kind.is_char_device());
}

/// Issue 7, defect 10: a name with a NUL byte and other control characters
/// reaches no HTML, CSV or table raw: HTML shows a `\u{…}` escape, the
/// CSV and tables the same text, the JSON its JSON escape.
#[test]
fn control_characters_in_a_name_are_escaped() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("inputs");
    std::fs::create_dir_all(&inputs).expect("mkdir");
    let text = SINGLE.replace(
        "name = \"",
        "name = \"NUL\\u0000 ESC\\u001b[31m BEL\\u0007 DEL\\u007f C1\\u0085 <b>'q'</b> ",
    );
    let problem = inputs.join("control.toml");
    std::fs::write(&problem, &text).expect("write");
    let out = dir.path().join("report");
    let assert = run_report(&inputs, &out);
    let code = assert.get_output().status.code();
    if code == Some(1) {
        // The problem reader rejects control characters in `name` (issue 7,
        // defect 10, its side): then the message is the page, and still safe.
        let summary = std::fs::read_to_string(out.join("summary.csv")).expect("csv");
        assert!(summary.contains("name"), "{summary}");
    } else {
        assert_eq!(code, Some(0));
    }
    let raw = |c: char| c.is_control() && c != '\n' && c != '\t' && c != '\r';
    for f in ["control.html", "index.html", "summary.csv", "summary.json"] {
        let body = std::fs::read_to_string(out.join(f)).expect(f);
        // JSON escapes C0 (`\u0000`) and carries DEL and C1 as the
        // characters they are, which JSON allows: the data stays exact.
        let bad = |c: char| raw(c) && (!f.ends_with(".json") || c < ' ');
        assert!(!body.chars().any(bad), "{f} holds a raw control character");
        if f.ends_with(".html") {
            assert!(!body.contains("<b>'q'"), "{f}: markup from the name");
        }
    }
    if code == Some(0) {
        let page = std::fs::read_to_string(out.join("control.html")).expect("page");
        assert!(page.contains("NUL\\u{0} ESC\\u{1b}[31m"), "visible escapes");
        assert!(page.contains("&lt;b&gt;&#39;q&#39;&lt;/b&gt;"));
        let cmp = stdout_ok(
            landing()
                .args(["compare", "--samples", "300", "--format", "csv"])
                .arg(&problem),
        );
        let cmp = String::from_utf8(cmp).expect("utf-8");
        assert!(!cmp.chars().any(raw) && cmp.contains("NUL\\u{0}"), "{cmp}");
        let table = stdout_ok(
            landing()
                .args(["compare", "--samples", "300"])
                .arg(&problem),
        );
        assert!(!String::from_utf8_lossy(&table).chars().any(raw));
        let plan = stdout_ok(landing().args(["plan", "--samples", "300"]).arg(&problem));
        assert!(!String::from_utf8_lossy(&plan).chars().any(raw));
    }
}

/// `html::escape` is safe in text and in either quoted attribute, and
/// shows control characters visibly (issue 7, defect 10).
#[test]
fn html_escape_covers_attributes_and_control_characters() {
    let e = landing::html::escape("a&b<c>d\"e'f\u{0}g\u{1b}h\u{7f}i\u{85}j\tk\nl");
    assert_eq!(
        e,
        "a&amp;b&lt;c&gt;d&quot;e&#39;f\\u{0}g\\u{1b}h\\u{7f}i\\u{85}j\tk\nl"
    );
}
