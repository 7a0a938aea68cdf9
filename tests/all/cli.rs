//! The command line (assert_cmd): each command on the built-in problems, and
//! bad input of every kind giving exit 2 and a message naming the key.

use std::path::Path;

use crate::common::{landing, no_landing_double, stderr_with, stdout_ok};
use predicates::prelude::*;

const DOUBLE: &str = include_str!("../../problems/paper-double.toml");

#[test]
fn evaluate_prints_the_state_as_json() {
    let out = stdout_ok(landing().args([
        "evaluate",
        "paper-double",
        "--theta0",
        "-0.1",
        "--omega0",
        "10",
    ]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    for key in [
        "theta0_rad",
        "omega0_rad_s",
        "icm_kg_m2",
        "r_m",
        "omega_i_rad_s",
        "theta_i_rad",
        "impulse_x_n_s",
        "impulse_y_n_s",
        "theta_f_min_rad",
        "theta_f_max_rad",
        "balanced",
        "margin_j",
        "theta_f_rad",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    // Icm = H / ω0 = 123.67 / 10 (Table 2).
    approx::assert_relative_eq!(
        v["icm_kg_m2"].as_f64().unwrap_or(0.0),
        12.367,
        max_relative = 1e-12
    );
    assert_eq!(v["balanced"], serde_json::Value::Bool(true));
}

#[test]
fn evaluate_reports_a_fall_with_null_rest_angle() {
    let out = stdout_ok(landing().args([
        "evaluate",
        "paper-single",
        "--theta0",
        "0.5",
        "--omega0",
        "6",
        "--rule",
        "paper",
    ]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    assert_eq!(v["balanced"], serde_json::Value::Bool(false));
    assert!(v["margin_j"].as_f64().unwrap_or(0.0) < 0.0);
    assert!(v["theta_f_rad"].is_null());
}

#[test]
fn window_csv_has_the_exact_header_and_one_row_per_omega0() {
    let out = stdout_ok(landing().args([
        "window",
        "paper-single",
        "--omega-steps",
        "7",
        "--format",
        "csv",
    ]));
    let mut rdr = csv::Reader::from_reader(out.as_slice());
    let header: Vec<String> = rdr
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    assert_eq!(
        header.join(","),
        // The paper's columns, then (issue 8) the touchdown shape, empty
        // for this curve problem.
        "omega0_rad_s,icm_kg_m2,r_m,interval,theta0_min_rad,theta0_max_rad,width_rad,time_in_window_s,theta_f_min_rad,theta_f_max_rad,cut,s,hip_flexion_rad,knee_flexion_rad,shoulder_flexion_rad"
    );
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 7);
    // First and last ω0 are H/Imax and H/Imin (Tables 1–2).
    let w0 = |r: &csv::StringRecord| r[0].parse::<f64>().expect("number");
    approx::assert_relative_eq!(w0(&rows[0]), 69.52 / 13.05, max_relative = 1e-15);
    approx::assert_relative_eq!(w0(&rows[6]), 69.52 / 6.63, max_relative = 1e-15);
}

#[test]
fn window_json_table_and_file_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("w.json");
    landing()
        .args(["window", "--omega0", "12", "--out"])
        .arg(&path)
        .assert()
        .success();
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("file")).expect("JSON");
    assert_eq!(v["windows"].as_array().map(Vec::len), Some(1));
    landing()
        .args([
            "window",
            "paper-double",
            "--omega-steps",
            "3",
            "--format",
            "table",
        ])
        .assert()
        .success()
        .stdout(predicate::str::contains("°"));
}

/// An ω0 with no balanceable θ0 is a result: one row, window fields empty.
/// Travelling backward at 20 m/s while rotating backward at H/Imin leaves
/// no balanceable lean in the searched [−1.5, 1.5] rad.
#[test]
fn no_window_is_a_row_not_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("backward.toml");
    std::fs::write(
        &path,
        DOUBLE
            .replace("vx0_m_s = 2.44", "vx0_m_s = -10.0")
            .replace("vy0_m_s = -6.51", "vy0_m_s = -1.0"),
    )
    .expect("write");
    let w0_max = (123.67 / 6.63).to_string();
    let out = stdout_ok(
        landing()
            .args(["window", "--format", "csv", "--omega0", &w0_max])
            .arg(&path),
    );
    let text = String::from_utf8(out).expect("utf8");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 1, "{text}");
    let f: Vec<&str> = rows[0].split(',').collect();
    assert_eq!(f.len(), 15, "{text}"); // 11 + the 4 shape columns (issue 8)
    assert_eq!(&f[3..8], &["", "", "", "", ""], "{text}");
    assert_eq!(f[10], "", "no interval, nothing cut: {text}");
}

/// The committed results/paper is exactly what `landing reproduce` writes.
#[test]
fn reproduce_matches_the_committed_results() {
    let dir = tempfile::tempdir().expect("tempdir");
    landing()
        .args(["reproduce", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("results/paper");
    let names = |d: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .expect("folder")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(dir.path()), names(&committed));
    // The names checked before the work (`reproduce::FILES`) are the files
    // written.
    let mut listed: Vec<String> = landing::reproduce::FILES.map(String::from).to_vec();
    listed.sort();
    assert_eq!(listed, names(&committed));
    for name in names(&committed) {
        let fresh = std::fs::read(dir.path().join(&name)).expect("fresh");
        let old = std::fs::read(committed.join(&name)).expect("committed");
        assert!(
            fresh == old,
            "results/paper/{name} differs from what `landing reproduce` writes now: regenerate it"
        );
    }
}

/// A bad problem: `(description, file text, key the message must name)`.
fn bad_problems() -> Vec<(&'static str, String, &'static str)> {
    let d = DOUBLE;
    vec![
        (
            "missing key",
            d.replace("mass_kg = 72.5227", ""),
            "gymnast.mass_kg",
        ),
        (
            "unknown key",
            d.replace("mass_kg = 72.5227", "mass_kg = 72.5227\nweight_kg = 3"),
            "gymnast.weight_kg",
        ),
        ("unknown section", format!("{d}\n[extra]\nx = 1\n"), "extra"),
        (
            "wrong type",
            d.replace("mass_kg = 72.5227", "mass_kg = \"heavy\""),
            "gymnast.mass_kg",
        ),
        (
            "NaN",
            d.replace("mass_kg = 72.5227", "mass_kg = nan"),
            "gymnast.mass_kg",
        ),
        (
            "infinite",
            d.replace("toe_m = 0.19", "toe_m = inf"),
            "gymnast.toe_m",
        ),
        (
            "non-positive mass",
            d.replace("mass_kg = 72.5227", "mass_kg = -72.5"),
            "gymnast.mass_kg",
        ),
        (
            "zero length",
            d.replace("heel_m = 0.05", "heel_m = 0"),
            "gymnast.heel_m",
        ),
        (
            "inertia_min >= inertia_max",
            d.replace("inertia_min_kg_m2 = 6.63", "inertia_min_kg_m2 = 13.05"),
            "gymnast.inertia_min_kg_m2",
        ),
        (
            "curve does not cover",
            d.replace(
                "[[6.63, 0.68], [13.05, 0.88]]",
                "[[7.0, 0.68], [13.05, 0.88]]",
            ),
            "gymnast.radius_curve",
        ),
        (
            "curve unsorted",
            d.replace(
                "[[6.63, 0.68], [13.05, 0.88]]",
                "[[13.05, 0.88], [6.63, 0.68]]",
            ),
            "gymnast.radius_curve[1]",
        ),
        (
            "curve non-positive r",
            d.replace(
                "[[6.63, 0.68], [13.05, 0.88]]",
                "[[6.63, -0.68], [13.05, 0.88]]",
            ),
            "gymnast.radius_curve[0]",
        ),
        (
            "r <= toe",
            d.replace(
                "[[6.63, 0.68], [13.05, 0.88]]",
                "[[6.63, 0.15], [13.05, 0.88]]",
            ),
            "gymnast.radius_curve",
        ),
        (
            "vy0 >= 0",
            d.replace("vy0_m_s = -6.51", "vy0_m_s = 1.0"),
            "dismount.vy0_m_s",
        ),
        (
            "vy0 and release both",
            d.replace("vy0_m_s = -6.51", "vy0_m_s = -6.51\nrelease_vy_m_s = 3.87"),
            "dismount.release_vy_m_s",
        ),
        (
            "release without flight time",
            d.replace("vy0_m_s = -6.51", "release_vy_m_s = 3.87"),
            "dismount.flight_time_s",
        ),
        (
            "flight too short",
            d.replace(
                "vy0_m_s = -6.51",
                "release_vy_m_s = 3.87\nflight_time_s = 0.1",
            ),
            "dismount.flight_time_s",
        ),
        (
            "zero angular momentum",
            d.replace(
                "angular_momentum_kg_m2_s = 123.67",
                "angular_momentum_kg_m2_s = 0",
            ),
            "dismount.angular_momentum_kg_m2_s",
        ),
        (
            "bad rule",
            d.replace("balance_rule = \"capture\"", "balance_rule = \"magic\""),
            "model.balance_rule",
        ),
        (
            "negative impact duration",
            d.replace("impact_duration_s = 0.04", "impact_duration_s = -0.04"),
            "model.impact_duration_s",
        ),
        (
            "missing section",
            d.replace("[dismount]", "[dismount_typo]"),
            "dismount_typo",
        ),
        (
            "name not a string",
            d.replace("name = \"Double", "name = 3\nx = \"Double"),
            "name",
        ),
        (
            "not TOML",
            "this is = = not toml [".to_string(),
            "not a valid TOML",
        ),
    ]
}

#[test]
fn bad_problem_files_exit_2_naming_file_and_key_without_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cases = bad_problems();
    assert!(cases.len() >= 15);
    for (k, (what, text, key)) in cases.into_iter().enumerate() {
        let path = dir.path().join(format!("bad-{k}.toml"));
        std::fs::write(&path, text).expect("write");
        let out = dir.path().join(format!("out-{k}.csv"));
        let stderr = stderr_with(landing().arg("window").arg(&path).arg("--out").arg(&out), 2);
        assert!(
            stderr.contains(key),
            "{what}: stderr does not name `{key}`: {stderr}"
        );
        assert!(
            stderr.contains(&format!("bad-{k}.toml")),
            "{what}: stderr does not name the file: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{what}: {stderr}");
        assert!(!out.exists(), "{what}: output file written");
        assert_eq!(
            stderr.trim().lines().count(),
            1,
            "{what}: one message: {stderr}"
        );
    }
}

#[test]
fn bad_flags_exit_2_naming_the_flag() {
    let dir = tempfile::tempdir().expect("tempdir");
    let missing_dir = dir.path().join("no/such/dir/w.csv");
    let missing_dir = missing_dir.to_string_lossy().into_owned();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["window", "--omega0", "30"], "--omega0"),
        (vec!["window", "--omega0", "nan"], "--omega0"),
        (vec!["window", "--omega-steps", "0"], "--omega-steps"),
        (vec!["window", "--omega-steps", "-3"], "--omega-steps"),
        (vec!["window", "--rule", "magic"], "--rule"),
        (vec!["window", "--format", "xml"], "--format"),
        (vec!["window", "--out", &missing_dir], "--out"),
        (
            vec!["evaluate", "--theta0", "2", "--omega0", "10"],
            "--theta0",
        ),
        (
            vec!["evaluate", "--theta0", "-0.1", "--omega0", "1"],
            "--omega0",
        ),
        (vec!["evaluate", "--omega0", "10"], "--theta0"),
        (
            vec!["window", "/no/such/problem.toml"],
            "/no/such/problem.toml",
        ),
        (vec!["frobnicate"], "frobnicate"),
    ];
    for (args, key) in cases {
        let stderr = stderr_with(landing().args(&args), 2);
        assert!(
            stderr.contains(key),
            "{args:?}: stderr does not name `{key}`: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

#[test]
fn plan_with_no_problem_plans_both_paper_dismounts() {
    let out = stdout_ok(landing().args(["plan", "--samples", "2000"]));
    let text = String::from_utf8(out).expect("utf8");
    assert!(
        text.contains("Single backward somersault") && text.contains("Double backward somersault"),
        "{text}"
    );
    assert!(text.contains("recommended: touch down leaning"), "{text}");
}

#[test]
fn plan_json_has_the_documented_shape() {
    let out = stdout_ok(landing().args([
        "plan",
        "paper-double",
        "--format",
        "json",
        "--samples",
        "2000",
        "--seed",
        "3",
    ]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    for key in [
        "problem",
        "objective",
        "seed",
        "samples",
        "uncertainty",
        "targets",
        "baseline",
        "pareto",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["seed"], 3);
    assert_eq!(v["samples"], 2000);
    let t = &v["targets"][0];
    for key in [
        "rank",
        "theta0_rad",
        "theta0_deg",
        "omega0_rad_s",
        "icm_kg_m2",
        "r_m",
        "window_min_rad",
        "window_max_rad",
        "margin_rad",
        "timing_tolerance_s",
        "time_in_window_s",
        "robust_radius",
        "robust_radius_sampled",
        "stick_probability",
        "stick_probability_ci95",
    ] {
        assert!(t.get(key).is_some(), "target misses {key}");
    }
    assert_eq!(t["rank"], 1);
}

/// Same seed, same output, byte for byte; another seed, other numbers. The
/// committed results/plan files are what the default plan writes.
#[test]
fn plan_is_deterministic_and_matches_the_committed_results() {
    let run = |args: &[&str]| stdout_ok(landing().args(args));
    let a = run(&[
        "plan",
        "paper-single",
        "--format",
        "json",
        "--samples",
        "3000",
    ]);
    let b = run(&[
        "plan",
        "paper-single",
        "--format",
        "json",
        "--samples",
        "3000",
    ]);
    let c = run(&[
        "plan",
        "paper-single",
        "--format",
        "json",
        "--samples",
        "3000",
        "--seed",
        "2",
    ]);
    assert!(a == b, "same seed, different output");
    assert!(a != c, "seed has no effect");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for name in ["paper-single", "paper-double"] {
        let fresh = run(&["plan", name, "--format", "json"]);
        let committed =
            std::fs::read(root.join(format!("results/plan/{name}.json"))).expect("committed");
        assert!(fresh == committed, "results/plan/{name}.json differs from `landing plan {name} --format json`: regenerate it");
    }
    let table = run(&["plan"]);
    let committed = std::fs::read(root.join("results/plan/paper.txt")).expect("committed");
    assert!(
        table == committed,
        "results/plan/paper.txt differs from `landing plan`: regenerate it"
    );
}

#[test]
fn plan_without_a_landing_says_no_target_and_exits_0() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("backward.toml");
    std::fs::write(&path, no_landing_double()).expect("write");
    landing()
        .args(["plan", "--samples", "500"])
        .arg(&path)
        .assert()
        .code(0)
        .stdout(predicate::str::contains("no target"));
}

#[test]
fn plan_bad_flags_exit_2() {
    for (args, key) in [
        (vec!["plan", "--samples", "0"], "--samples"),
        (vec!["plan", "--samples", "-5"], "--samples"),
        (vec!["plan", "--objective", "luck"], "--objective"),
        (vec!["plan", "--seed", "x"], "--seed"),
        (vec!["plan", "--format", "xml"], "--format"),
        (
            vec![
                "plan",
                "paper-double",
                "floor-double-back-tuck",
                "--format",
                "csv",
            ],
            "--format",
        ),
        (vec!["plan", "paper-triple"], "paper-triple"),
    ] {
        let stderr = stderr_with(landing().args(&args), 2);
        assert!(stderr.contains(key), "{args:?}: {stderr}");
    }
}

#[test]
fn bad_uncertainty_and_strategy_sections_exit_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (k, (extra, key)) in [
        (
            "[uncertainty]\ntouchdown_timing_s = -0.01\n",
            "uncertainty.touchdown_timing_s",
        ),
        ("[uncertainty]\nwind_m_s = 1.0\n", "uncertainty.wind_m_s"),
        (
            "[strategy]\ntouchdown_icm_range_kg_m2 = [5.0, 9.0]\n",
            "strategy.touchdown_icm_range_kg_m2",
        ),
        (
            "[strategy]\ntouchdown_icm_range_kg_m2 = [10.0, 9.0]\n",
            "strategy.touchdown_icm_range_kg_m2",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        let path = dir.path().join(format!("u{k}.toml"));
        std::fs::write(&path, format!("{DOUBLE}\n{extra}")).expect("write");
        let stderr = stderr_with(landing().arg("plan").arg(&path), 2);
        assert!(stderr.contains(key), "{extra}: {stderr}");
    }
    let both = DOUBLE.replace(
        "angular_momentum_kg_m2_s = 123.67",
        "angular_momentum_kg_m2_s = 123.67\nangular_momentum_range_kg_m2_s = [100.0, 130.0]",
    );
    let path = dir.path().join("both.toml");
    std::fs::write(&path, both).expect("write");
    let stderr = stderr_with(landing().arg("plan").arg(&path), 2);
    assert!(
        stderr.contains("dismount.angular_momentum_range_kg_m2_s"),
        "{stderr}"
    );
}

/// Issue 7, defect 5, file outputs: an existing `--out` that is a device, a
/// FIFO, a symbolic link or a folder is refused with exit 2 before any work
/// and left as it was (before, each was replaced by a regular file).
#[test]
fn file_out_that_is_not_a_regular_file_is_refused() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().expect("tempdir");
    let fifo = dir.path().join("fifo.csv");
    crate::common::mkfifo(&fifo);
    let device = crate::common::device(dir.path());
    let target = dir.path().join("target.csv");
    std::fs::write(&target, "keep").expect("write");
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).expect("symlink");
    let folder = dir.path().join("folder");
    std::fs::create_dir(&folder).expect("mkdir");
    for (out, what) in [
        (&device, "device"),
        (&fifo, "FIFO"),
        (&link, "symbolic link"),
        (&folder, "folder"),
    ] {
        for args in [
            &["window", "--omega-steps", "3"][..],
            &["plan", "paper-single", "--samples", "100"][..],
        ] {
            let err = stderr_with(
                landing()
                    .args(args)
                    .arg("--out")
                    .arg(out)
                    .timeout(std::time::Duration::from_secs(60)),
                2,
            );
            assert!(
                err.contains(&out.display().to_string()) && err.contains(what),
                "{args:?} --out {}: {err}",
                out.display()
            );
        }
    }
    assert!(std::fs::symlink_metadata(&fifo)
        .expect("fifo")
        .file_type()
        .is_fifo());
    assert!(std::fs::symlink_metadata(&device)
        .expect("device")
        .file_type()
        .is_char_device());
    assert!(std::fs::symlink_metadata(&link)
        .expect("link")
        .file_type()
        .is_symlink());
    assert_eq!(std::fs::read_to_string(&target).expect("read"), "keep");
    assert!(folder.is_dir());
}

/// Issue 7, defect 5: `--out` naming an input problem file (by another
/// spelling) is refused and the problem is untouched; `--out -` is standard
/// output.
#[test]
fn out_equal_to_the_input_is_refused_and_dash_is_stdout() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("p.toml");
    std::fs::write(&problem, DOUBLE).expect("write");
    let other = dir.path().join(".").join("p.toml");
    for args in [&["window"][..], &["plan", "--samples", "100"][..]] {
        let err = stderr_with(
            landing().args(args).arg(&problem).arg("--out").arg(&other),
            2,
        );
        assert!(err.contains("is the input file"), "{args:?}: {err}");
    }
    assert_eq!(std::fs::read_to_string(&problem).expect("read"), DOUBLE);
    let out = stdout_ok(landing().args(["window", "--omega-steps", "2", "--out", "-"]));
    assert!(String::from_utf8_lossy(&out).starts_with("omega0_rad_s,"));
    assert!(!Path::new("-").exists());
}

/// Issue 7, defect 7, file outputs: the `.NAME.tmp-PID` an earlier killed
/// run left beside `--out` is removed when the file is written again.
#[test]
fn file_out_rerun_removes_stale_temp_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("w.csv");
    let stale = [
        dir.path().join(".w.csv.tmp-777"),
        dir.path().join(".w.csv.landing-tmp"),
    ];
    for s in &stale {
        std::fs::write(s, "omega0_rad_s,ic").expect("write");
    }
    landing()
        .args(["window", "--omega-steps", "3", "--out"])
        .arg(&out)
        .assert()
        .success();
    for s in &stale {
        assert!(!s.exists(), "{} left behind", s.display());
    }
    let text = std::fs::read_to_string(&out).expect("csv");
    assert_eq!(text.lines().count(), 4, "header and three rows: {text}");
}

/// Issue 7, defect 9 (command-line side): every `evaluate` message names
/// the problem (a file's path, a built-in's name) and prints numbers short.
/// The state is the paper double landing at 30 m/s down and 20 m/s
/// backward at ω0 = 18.6 rad/s, θ0 = 0, where the impact equations have no
/// root within the solver's bracket (found by a sweep of extreme
/// dismounts); should the problem reader come to refuse such a dismount,
/// its message (exit 2) must name the file as well.
#[test]
fn evaluate_messages_name_the_problem_and_print_numbers_short() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("fast.toml");
    let text = DOUBLE
        .replace("vx0_m_s = 2.44 ", "vx0_m_s = -20 ")
        .replace("vy0_m_s = -6.51 ", "vy0_m_s = -30 ");
    assert_ne!(text, DOUBLE, "the replacements apply");
    std::fs::write(&problem, text).expect("write");
    let assert = landing()
        .arg("evaluate")
        .arg(&problem)
        .args(["--theta0", "0", "--omega0", "18.6"])
        .assert();
    let out = assert.get_output();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(matches!(out.status.code(), Some(1) | Some(2)), "{err}");
    assert!(
        err.contains(&format!("{}:", problem.display())),
        "names the file: {err}"
    );
    if out.status.code() == Some(1) {
        assert!(
            err.contains("no physical root at θ0 = 0 rad, ω0 = 18.6 rad/s"),
            "{err}"
        );
    }
    for (theta0, omega0) in [("1e300", "10"), ("0", "1e300")] {
        let mut cmd = landing();
        cmd.args([
            "evaluate",
            "paper-double",
            "--theta0",
            theta0,
            "--omega0",
            omega0,
        ]);
        let err = stderr_with(&mut cmd, 2);
        assert!(
            err.contains("paper-double:") && err.contains("= 1e300"),
            "θ0 {theta0}, ω0 {omega0}: {err}"
        );
        assert!(err.len() < 300, "short: {err}");
    }
}
