//! Body problems (issue 8): `[body]` keys, the touchdown line (its r(Icm)
//! against the exact body: `touchdown_line.rs`), shapes in every output,
//! pictures and `landing body`.

use landing::body::Shape;
use landing::plan::{self, PlanSettings};
use landing::Problem;

use crate::common::{landing, stderr_with, stdout_ok};

const DE_LEVA: &str = "problems/bodies/de-leva-female-160.toml";
const YEADON: &str = "problems/bodies/yeadon-gymnast-f160.toml";

/// The paper-gymnast text with `from` replaced by `to` (exactly once).
fn variant(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string("problems/paper-gymnast.toml").expect("committed");
    assert_eq!(text.matches(from).count(), 1, "{from}");
    text.replace(from, to)
}

fn err_of(text: &str) -> String {
    Problem::from_toml_str(text, "t.toml")
        .expect_err("must be rejected")
        .to_string()
}

#[test]
fn builtin_and_examples_load_with_bodies() {
    for spec in ["paper-gymnast", DE_LEVA, YEADON] {
        let p = Problem::load(spec).expect("valid");
        let b = p.body.as_ref().expect("has a body");
        assert_eq!(b.shapes.len(), 4);
        assert!(p.gymnast.inertia_min_kg_m2 < p.gymnast.inertia_max_kg_m2);
    }
    // The paper problems have none.
    assert!(Problem::load("paper-double").expect("ok").body.is_none());
}

/// The line's ends are the exact shapes' `Icm` (r(Icm) between them is
/// checked against the exact body in `touchdown_line.rs`).
#[test]
fn radius_table_ends_are_the_exact_shapes() {
    for spec in ["paper-gymnast", DE_LEVA, YEADON] {
        let p = Problem::load(spec).expect("valid");
        let b = p.body.as_ref().expect("body");
        let lo = b.evaluate_at(0.0);
        let hi = b.evaluate_at(1.0);
        let (imin, imax) = (
            lo.icm_kg_m2.min(hi.icm_kg_m2),
            lo.icm_kg_m2.max(hi.icm_kg_m2),
        );
        assert_eq!(p.gymnast.inertia_min_kg_m2, imin);
        assert_eq!(p.gymnast.inertia_max_kg_m2, imax);
    }
}

/// `touchdown_shape(Icm)` inverts the line: the shape it returns has that
/// Icm on the exact body to 1e-9 relative (s is solved on the line's series).
#[test]
fn touchdown_shape_inverts_icm() {
    let p = Problem::builtin("paper-gymnast").expect("built in");
    let b = p.body.as_ref().expect("body");
    let (lo, hi) = (p.gymnast.inertia_min_kg_m2, p.gymnast.inertia_max_kg_m2);
    for k in 0..=20 {
        let icm = lo + (hi - lo) * k as f64 / 20.0;
        let t = p.touchdown_shape(icm).expect("shape");
        assert!((0.0..=1.0).contains(&t.s));
        let exact = b.body.evaluate(&t.shape()).icm_kg_m2;
        assert!((exact - icm).abs() < 1e-9 * icm, "{icm}: {exact}");
    }
    // pike (s = 0) is the low end, arms_up (s = 1) the high end.
    assert_eq!(p.touchdown_shape(lo).expect("shape").s, 0.0);
    assert_eq!(p.touchdown_shape(hi).expect("shape").s, 1.0);
    assert!(Problem::builtin("paper-double")
        .expect("built in")
        .touchdown_shape(10.0)
        .is_none());
}

#[test]
fn windows_and_plans_on_body_problems() {
    for spec in [DE_LEVA, YEADON, "paper-gymnast"] {
        let p = Problem::load(spec).expect("valid");
        let mut settings = PlanSettings::new(p.model.balance_rule);
        settings.samples = 2000;
        let plan = plan::plan(&p, &settings);
        let best = plan.targets.first().expect("a target");
        let shape = best.shape.expect("body problems report the shape");
        let exact = p
            .body
            .as_ref()
            .expect("body")
            .body
            .evaluate(&shape.shape())
            .icm_kg_m2;
        assert!((exact - best.icm_kg_m2).abs() < 1e-9 * exact);
        assert!(best.stick_probability > 0.0);
        // The window command too, CSV with the shape columns filled.
        let out =
            stdout_ok(landing().args(["window", spec, "--omega-steps", "5", "--format", "csv"]));
        let text = String::from_utf8(out).expect("utf8");
        let mut lines = text.lines();
        assert!(lines
            .next()
            .expect("header")
            .ends_with(",cut,s,hip_flexion_rad,knee_flexion_rad,shoulder_flexion_rad"));
        for l in lines {
            assert!(!l.ends_with(",,,,"), "{l}");
        }
    }
}

#[test]
fn curve_problems_have_empty_shape_columns_and_null_shapes() {
    let out = stdout_ok(landing().args([
        "window",
        "paper-double",
        "--omega-steps",
        "3",
        "--format",
        "csv",
    ]));
    let text = String::from_utf8(out).expect("utf8");
    for l in text.lines().skip(1) {
        assert!(l.ends_with(",,,,"), "{l}");
    }
    let out = stdout_ok(landing().args([
        "plan",
        "paper-double",
        "--samples",
        "500",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("json");
    assert!(v["targets"][0]["shape"].is_null());
    let out = stdout_ok(landing().args([
        "plan",
        "paper-gymnast",
        "--samples",
        "500",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("json");
    let s = &v["targets"][0]["shape"];
    for k in [
        "s",
        "hip_flexion_rad",
        "knee_flexion_rad",
        "shoulder_flexion_rad",
    ] {
        assert!(s[k].is_number(), "{k}");
    }
}

#[test]
fn both_gymnast_and_body_is_an_error_naming_both() {
    let text = variant(
        "[dismount]",
        "[gymnast]\ninertia_min_kg_m2 = 6.63\n\n[dismount]",
    );
    let e = err_of(&text);
    assert!(
        e.contains("gymnast.inertia_min_kg_m2") && e.contains("[body]"),
        "{e}"
    );
}

/// Every new key with a bad value is rejected naming the key.
#[test]
fn bad_body_keys_name_the_key() {
    let cases: &[(&str, &str, &str)] = &[
        ("model = \"de-leva\"", "model = \"zatsiorsky\"", "body.model"),
        ("sex = \"female\"", "sex = \"other\"", "body.sex"),
        ("mass_kg = 72.5227", "mass_kg = 7252.27", "body.mass_kg"),
        ("height_m = 1.71", "height_m = 171", "body.height_m"),
        ("toe_m = 0.19", "toe_m = -0.19", "body.toe_m"),
        ("heel_m = 0.05", "heel_m = \"0.05\"", "body.heel_m"),
        ("sex = \"female\"", "sex = \"female\"\nmeasurements = \"x.txt\"", "body.measurements"),
        ("sex = \"female\"", "sex = \"female\"\nformulas = \"corrected\"", "body.formulas"),
        ("sex = \"female\"", "sex = \"female\"\nshoe_size = 38", "body.shoe_size"),
        (
            "tuck = { hip_flexion_rad = 2.3,",
            "tuck = { hip_flexion_rad = 3.5,",
            "body.shapes.tuck.hip_flexion_rad",
        ),
        (
            "layout = { hip_flexion_rad = 0.0, knee_flexion_rad = 0.0,",
            "layout = { hip_flexion_rad = 0.0, knee_flexion_rad = -0.2,",
            "body.shapes.layout.knee_flexion_rad",
        ),
        (
            "arms_up = { hip_flexion_rad = 0.0, knee_flexion_rad = 0.0, shoulder_flexion_rad = 3.1 }",
            "arms_up = { hip_flexion_rad = 0.0, knee_flexion_rad = 0.0, shoulder_flexion_rad = 4 }",
            "body.shapes.arms_up.shoulder_flexion_rad",
        ),
        (
            "arms_up = { hip_flexion_rad = 0.0, knee_flexion_rad = 0.0, shoulder_flexion_rad = 3.1 }",
            "arms_up = { hip_flexion_rad = 0.0, knee_flexion_rad = 0.0, elbow_rad = 3.1 }",
            "body.shapes.arms_up.elbow_rad",
        ),
        (
            "touchdown_shapes = [\"pike\", \"arms_up\"]",
            "touchdown_shapes = [\"pike\", \"star\"]",
            "strategy.touchdown_shapes",
        ),
        (
            "touchdown_shapes = [\"pike\", \"arms_up\"]",
            "touchdown_shapes = [\"pike\", \"pike\"]",
            "strategy.touchdown_shapes",
        ),
        (
            "touchdown_shapes = [\"pike\", \"arms_up\"]",
            "touchdown_shapes = \"pike\"",
            "strategy.touchdown_shapes",
        ),
        (
            "touchdown_shapes = [\"pike\", \"arms_up\"]",
            "touchdown_icm_range_kg_m2 = [8, 12]",
            "strategy.touchdown_shapes",
        ),
    ];
    for (from, to, key) in cases {
        let e = err_of(&variant(from, to));
        assert!(e.contains(&format!("`{key}`")), "{key}: {e}");
    }
    // A shape out of the human range names the shape and the angle.
    let e = err_of(&variant(
        "tuck = { hip_flexion_rad = 2.3,",
        "tuck = { hip_flexion_rad = 3.5,",
    ));
    assert!(e.contains("tuck") && e.contains("hip_flexion_rad"), "{e}");
}

#[test]
fn bad_yeadon_keys_name_the_key() {
    let text = std::fs::read_to_string(YEADON).expect("committed");
    let file = "problems/bodies/t.toml";
    let bad = |from: &str, to: &str| {
        assert_eq!(text.matches(from).count(), 1, "{from}");
        Problem::from_toml_str(&text.replace(from, to), file)
            .expect_err("rejected")
            .to_string()
    };
    let e = bad(
        "measurements = \"gymnast-f160.txt\"",
        "measurements = \"missing.txt\"",
    );
    assert!(
        e.contains("`body.measurements`") && e.contains("missing.txt"),
        "{e}"
    );
    let e = bad("formulas = \"corrected\"", "formulas = \"fixed\"");
    assert!(e.contains("`body.formulas`"), "{e}");
    let e = bad("mass_kg = 53.0", "mass_kg = 60.0");
    assert!(e.contains("`body.mass_kg`") && e.contains("53"), "{e}");
    let e = bad("toe_m = 0.16 ", "# no toe ");
    assert!(e.contains("`body.toe_m`"), "{e}");
    let e = bad("model = \"yeadon\"", "model = \"yeadon\"\nsex = \"female\"");
    assert!(e.contains("`body.sex`"), "{e}");
    // The package's formulas are accepted and move Icm by ~1–3 % (the
    // reviewer's measurement of the two defects).
    let pkg = Problem::from_toml_str(
        &text.replace("formulas = \"corrected\"", "formulas = \"yeadon-package\""),
        YEADON,
    )
    .expect("valid");
    let ours = Problem::load(YEADON).expect("valid");
    let rel = (pkg.gymnast.inertia_max_kg_m2 / ours.gymnast.inertia_max_kg_m2 - 1.0).abs();
    assert!(rel > 1e-4 && rel < 0.05, "{rel}");
}

/// Touchdown line along which Icm is not monotone: from a pike with the arms
/// overhead to a pike with them by the sides through... a shape path whose
/// Icm first falls then rises (tuck → arms_up passes a minimum? no: use
/// pike-arms-forward to pike-arms-back, symmetric about the trunk).
#[test]
fn non_monotone_line_is_an_error_naming_the_shapes() {
    // Arms swinging from 1.2 rad behind... −1.0 to 3.1 rad with the hip at
    // 1.6: Icm is smallest with the arms along the thighs (about 1.6 rad),
    // so it falls and then rises along the line.
    let text = variant(
        "pike = { hip_flexion_rad = 1.6, knee_flexion_rad = 0.0, shoulder_flexion_rad = 0.3 }",
        "pike = { hip_flexion_rad = 1.6, knee_flexion_rad = 0.0, shoulder_flexion_rad = -1.0 }\npike_up = { hip_flexion_rad = 1.6, knee_flexion_rad = 0.0, shoulder_flexion_rad = 3.1 }",
    )
    .replace("touchdown_shapes = [\"pike\", \"arms_up\"]", "touchdown_shapes = [\"pike\", \"pike_up\"]");
    let e = err_of(&text);
    assert!(
        e.contains("`strategy.touchdown_shapes`") && e.contains("monoton") && e.contains("pike_up"),
        "{e}"
    );
}

#[test]
fn body_command_on_builtin_and_examples() {
    for spec in ["paper-gymnast", DE_LEVA, YEADON] {
        let out = stdout_ok(landing().args(["body", spec, "--format", "json"]));
        let v: serde_json::Value = serde_json::from_slice(&out).expect("json");
        for k in ["model", "mass_kg", "height_m", "shapes", "segments"] {
            assert!(!v[k].is_null() || k == "height_m", "{spec}: {k}");
        }
        let shapes = v["shapes"].as_array().expect("array");
        assert_eq!(shapes.len(), 4);
        for s in shapes {
            for k in [
                "name",
                "hip_flexion_rad",
                "knee_flexion_rad",
                "shoulder_flexion_rad",
                "icm_kg_m2",
                "r_m",
                "ankle_cm_angle_rad",
            ] {
                assert!(!s[k].is_null(), "{spec}: {k}");
            }
        }
        // The table lists every shape and the segments.
        let t = String::from_utf8(stdout_ok(landing().args(["body", spec]))).expect("utf8");
        for name in ["tuck", "pike", "layout", "arms_up", "thigh"] {
            assert!(t.contains(name), "{spec}: {name}");
        }
    }
    // paper-gymnast's Icm values are the de Leva body's, exactly.
    let out = stdout_ok(landing().args(["body", "paper-gymnast", "--format", "json"]));
    let v: serde_json::Value = serde_json::from_slice(&out).expect("json");
    let body = landing::body::Body::de_leva(landing::body::Sex::Female, 72.5227, 1.71).expect("ok");
    let tuck = v["shapes"]
        .as_array()
        .expect("array")
        .iter()
        .find(|s| s["name"] == "tuck")
        .expect("tuck");
    let exact = body.evaluate(&Shape::new(2.3, 2.3, 0.3)).icm_kg_m2;
    assert_eq!(tuck["icm_kg_m2"].as_f64(), Some(exact));
    // A curve problem: exit 2 naming it.
    let e = stderr_with(landing().args(["body", "paper-double"]), 2);
    assert!(e.contains("paper-double") && e.contains("[body]"), "{e}");
}

fn assert_svg(text: &str, needles: &[&str]) {
    assert!(text.starts_with("<svg"), "{}", &text[..text.len().min(80)]);
    assert!(text.trim_end().ends_with("</svg>"));
    assert_eq!(text.matches("<svg").count(), text.matches("</svg>").count());
    for n in needles {
        assert!(text.contains(n), "missing {n}");
    }
}

#[test]
fn pictures_are_svg_with_the_expected_elements() {
    let dir = tempfile::tempdir().expect("tmp");
    let shapes = dir.path().join("shapes.svg");
    stdout_ok(
        landing()
            .args(["body", "paper-gymnast", "--svg"])
            .arg(&shapes),
    );
    let t = std::fs::read_to_string(&shapes).expect("written");
    assert_svg(&t, &["<line", "<title>CM</title>", ">tuck<", ">arms_up<"]);
    for spec in ["paper-gymnast", "paper-double"] {
        let svg = dir.path().join(format!("{spec}.svg"));
        stdout_ok(
            landing()
                .args(["plan", spec, "--samples", "500", "--svg"])
                .arg(&svg),
        );
        let t = std::fs::read_to_string(&svg).expect("written");
        // Main figure, CM, two ghosts (dashed), the θ0 title.
        assert_svg(
            &t,
            &["<title>CM</title>", "stroke-dasharray=\"6 4\"", "θ0 ="],
        );
        assert_eq!(t.contains("illustrative"), spec == "paper-double", "{spec}");
    }
    let out = dir.path().join("cmp");
    stdout_ok(
        landing()
            .args([
                "compare",
                "paper-gymnast",
                "paper-double",
                "--samples",
                "500",
                "--out",
            ])
            .arg(&out),
    );
    let t = std::fs::read_to_string(out.join("compare-postures.svg")).expect("written");
    assert_svg(&t, &["<title>CM</title>", "illustrative"]);
    assert_eq!(t.matches("θ0 =").count(), 2);
    let csv = std::fs::read_to_string(out.join("compare.csv")).expect("written");
    assert!(csv
        .lines()
        .next()
        .expect("header")
        .contains(",s,hip_flexion_rad,knee_flexion_rad,shoulder_flexion_rad,"));
}

/// The committed `results/body/` is what `landing body paper-gymnast --svg`
/// writes now (regenerate with `.ci/regenerate-results`).
#[test]
fn committed_body_results_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = dir.path().join("shapes.svg");
    let table = crate::common::stdout_ok(
        crate::common::landing()
            .args(["body", "paper-gymnast", "--svg"])
            .arg(&svg),
    );
    let committed = |name: &str| std::fs::read(root.join("results/body").join(name)).expect(name);
    assert!(
        table == committed("paper-gymnast.txt"),
        "results/body/paper-gymnast.txt is stale"
    );
    assert!(
        std::fs::read(&svg).expect("svg") == committed("paper-gymnast-shapes.svg"),
        "results/body/paper-gymnast-shapes.svg is stale"
    );
}

/// The sweep of 2026-12-18: a de Leva `height_m` of 3 m, the top of the
/// documented range [0.5, 3] (README, "Problem files"), was refused by the
/// body builder's own bound (0, 3), and the message named `body.mass_kg`.
/// 3 m now builds (the part that failed); just above it the problem file's
/// range refuses it at `body.height_m`, as it did.
#[test]
fn a_de_leva_height_at_the_top_of_its_range_builds() {
    let text = std::fs::read_to_string(DE_LEVA).expect("committed");
    assert_eq!(text.matches("height_m = 1.60").count(), 1);
    let tall = Problem::from_toml_str(&text.replace("height_m = 1.60", "height_m = 3"), "t.toml")
        .expect("3 m is inside [0.5, 3]");
    assert!(tall.body.is_some());
    let err = err_of(&text.replace("height_m = 1.60", "height_m = 3.01"));
    assert!(
        err.contains("body.height_m") && err.contains("3.01") && err.contains("[0.5, 3]"),
        "{err}"
    );
}
