//! The touchdown line of a body problem (issue 23, items 3, 4 and 12): the
//! landing model's `r(Icm)` is the exact body's, so `evaluate` and `flight`
//! agree on a touchdown state anywhere on the line; a named landing shape
//! must lie on the line; a one-shape (rigid) flight needs no line.

use std::path::{Path, PathBuf};

use landing::flight::Arrival;
use landing::model::Touchdown;
use landing::problem::RADIUS_LINE_ERROR_M;
use landing::Problem;

use crate::common::{landing, stdout_ok, with_line};

/// Every committed problem with a `[body]` (the built-in `paper-gymnast`
/// and the example bodies, flights and techniques).
const BODY_PROBLEMS: [&str; 9] = [
    "problems/paper-gymnast.toml",
    "problems/bodies/de-leva-female-160.toml",
    "problems/bodies/yeadon-gymnast-f160.toml",
    "problems/flight/bar-double-layout.toml",
    "problems/flight/beam-back-tuck.toml",
    "problems/flight/floor-double-back-tuck.toml",
    "problems/flight/floor-front-tuck.toml",
    "problems/techniques/floor-double-back-pike.toml",
    "problems/techniques/floor-double-back-tuck.toml",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn path_of(rel: &str) -> PathBuf {
    root().join(rel)
}

/// `landing evaluate FILE --theta0 θ0 --omega0 ω0` (exact digits), its JSON.
fn evaluate_json(file: &Path, theta0: f64, omega0: f64) -> serde_json::Value {
    let out = stdout_ok(landing().arg("evaluate").arg(file).args([
        "--theta0",
        &format!("{theta0:?}"),
        "--omega0",
        &format!("{omega0:?}"),
    ]));
    serde_json::from_slice(&out).expect("JSON")
}

fn text_of(rel: &str) -> String {
    std::fs::read_to_string(path_of(rel)).expect("committed")
}

/// Seeded uniform draws (the planner's generator), so the random problems
/// are the same on every run.
struct Draws(landing::stats::Rng);

impl Draws {
    fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.uniform()
    }
}

/// Item 3: the landing model's `r(Icm)` against the exact body, at 20 000
/// points of `s` on every committed body's touchdown line (every table
/// interval's midpoint is among them, where linear interpolation erred
/// most: up to ~1e-8 m) and at the touchdown shape `touchdown_shape`
/// returns. The bound, 1e-13 m, is `RADIUS_LINE_ERROR_M`; the measured
/// worst is about 1e-15 m (printed), the rounding of the body's own `r`.
#[test]
fn radius_line_matches_the_exact_body() {
    let points = 20_480;
    for rel in BODY_PROBLEMS {
        let p = Problem::from_file(&path_of(rel)).expect(rel);
        let b = p.body.as_ref().expect("a body");
        assert!(p.gymnast.line.is_some(), "{rel}: a two-shape line");
        let (mut worst_r, mut worst_s): (f64, f64) = (0.0, 0.0);
        for k in 0..points {
            // Midpoints of 20 480 equal cells: every midpoint of the
            // 2048 table intervals is one of them.
            let s = (k as f64 + 0.5) / points as f64;
            let e = b.evaluate_at(s);
            worst_r = worst_r.max((p.gymnast.radius_m(e.icm_kg_m2) - e.r_m).abs());
            let t = p.touchdown_shape(e.icm_kg_m2).expect("a shape");
            worst_s = worst_s.max((t.s - s).abs());
        }
        println!("{rel}: worst |Δr| {worst_r:e} m, |Δs| {worst_s:e}");
        assert!(worst_r <= RADIUS_LINE_ERROR_M, "{rel}: {worst_r:e} m");
        // s to 1e-12: Icm changes by at least ~1 kg m² over the line, so
        // this is Icm to ~1e-12 kg m² (the old secant's stop was 1e-12 Icm).
        assert!(worst_s <= 1e-12, "{rel}: Δs {worst_s:e}");
    }
}

/// Item 3, the defect as reported: floor-double-back-tuck landing at
/// `landing_s = 0.985` on its pike → layout line. The touchdown state
/// `flight` prints, fed to `landing evaluate`, gives the flight's margin
/// to 1e-9 J (was off by 1.3e-8 J, with `r` 3.2e-9 m short: the linear
/// table). 1e-9 J is the issue's bar; both margins come from the same
/// equations on the same numbers, so they agree to rounding (~1e-15 J).
#[test]
fn evaluate_agrees_with_flight_at_landing_s_0_985() {
    let text = with_line(
        &text_of("problems/flight/floor-double-back-tuck.toml"),
        "landing_shape",
        "landing_s = 0.985",
    );
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("s985.toml");
    std::fs::write(&file, text).expect("write");
    let out = stdout_ok(
        landing()
            .arg("flight")
            .arg(&file)
            .args(["--format", "json"]),
    );
    let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    let td = &v["touchdown"];
    let (theta0, omega0) = (
        td["theta0_rad"].as_f64().expect("θ0"),
        td["omega0_rad_s"].as_f64().expect("ω0"),
    );
    let e = evaluate_json(&file, theta0, omega0);
    let (m_flight, m_eval) = (
        v["margin_j"].as_f64().expect("margin"),
        e["margin_j"].as_f64().expect("margin"),
    );
    assert!(
        (m_eval - m_flight).abs() <= 1e-9,
        "evaluate {m_eval} J, flight {m_flight} J"
    );
    let (r_flight, r_eval) = (
        td["r_m"].as_f64().expect("r"),
        e["r_m"].as_f64().expect("r"),
    );
    assert!(
        (r_eval - r_flight).abs() <= 1e-12,
        "r {r_eval} vs {r_flight}"
    );
    assert_eq!(e["balanced"], v["balanced"]);
}

/// Item 3 on random flight problems: 24 variants of the four flight
/// examples, each with `landing_s` in [0.6, 1] on its line (nearer the
/// pike, s = 0, the body over-rotates before touchdown), a nominal
/// `open_s` moved by up to ±4 ms and `H` by up to ±1 % (seeded, so the
/// same every run). Each flight's touchdown through the landing model as
/// `landing evaluate` computes it (`Touchdown::from_omega0`: `Icm = H/ω0`,
/// `r(Icm)` from the line) gives the flight's own margin to 1e-9 J (the
/// issue's bar; with the linear table the first bar-double-layout
/// variant already missed it by 1.9e-7 J). At
/// least 20 of the 24 must touch down for the test to mean something.
#[test]
fn evaluate_agrees_with_flight_on_random_flight_problems() {
    let examples = [
        ("problems/flight/bar-double-layout.toml", 0.699, 123.67),
        ("problems/flight/beam-back-tuck.toml", 0.40, 49.2),
        ("problems/flight/floor-double-back-tuck.toml", 0.62, 73.3),
        ("problems/flight/floor-front-tuck.toml", 0.40, -49.9),
    ];
    let mut draws = Draws(landing::stats::Rng::new(23));
    let (mut compared, mut worst): (u32, f64) = (0, 0.0);
    for k in 0..24 {
        let (rel, open, h) = examples[k % 4];
        let s = draws.between(0.6, 1.0);
        let open_s = open + draws.between(-0.004, 0.004);
        let h = h * (1.0 + draws.between(-0.01, 0.01));
        let mut text = with_line(
            &text_of(rel),
            "landing_shape",
            &format!("landing_s = {s:?}"),
        );
        text = with_line(&text, "open_s", &format!("open_s = {open_s:?}"));
        text = with_line(
            &text,
            "angular_momentum_kg_m2_s",
            &format!("angular_momentum_kg_m2_s = {h:?}"),
        );
        let p = Problem::from_toml_str(&text, rel).expect("a valid variant");
        let flight = p.flight_at(None).expect("a flight").expect("valid");
        let f = p.flight.as_ref().expect("a flight");
        let fl = flight.fly_and_land_unchecked(&f.takeoff, f.open_s, &p.landing_settings());
        let Arrival::Touchdown(td) = fl.arrival else {
            continue;
        };
        let m_flight = fl.margin_j();
        let e =
            Touchdown::from_omega0(&p, p.model.balance_rule, td.omega0_rad_s).assess(td.theta0_rad);
        assert_eq!(e.balanced, fl.stuck(), "{rel} s {s}");
        if m_flight.is_finite() {
            let d = (e.margin_j - m_flight).abs();
            assert!(
                d <= 1e-9,
                "{rel} s {s}: evaluate {} J, flight {m_flight} J",
                e.margin_j
            );
            worst = worst.max(d);
        } else {
            assert_eq!(e.margin_j, m_flight, "{rel} s {s}");
        }
        compared += 1;
    }
    println!("{compared} touchdowns compared; worst |Δmargin| {worst:e} J");
    assert!(compared >= 20, "only {compared} of 24 touched down");
}

/// A flight example rewritten by `edits` (`(key, line)`: the one line
/// starting `key =` replaced), written to `dir` as `name`.
fn variant(dir: &Path, rel: &str, name: &str, edits: &[(&str, &str)]) -> PathBuf {
    let mut text = text_of(rel);
    for (key, line) in edits {
        text = with_line(&text, key, line);
    }
    let file = dir.join(name);
    std::fs::write(&file, text).expect("write");
    file
}

/// Item 4: `technique.landing_shape = "arms_up"` with the line
/// `strategy.touchdown_shapes = ["pike", "layout"]` (which arms_up, at
/// shoulder flexion 3.1 rad, is far off) is refused by every command that
/// reads the problem: exit 2, one line naming the file, both keys and the
/// shape, at most 300 characters. It used to load: the flight landed at
/// Icm 13.67 kg m² while `evaluate` refused that ω0 and `window` searched
/// the pike → layout line.
#[test]
fn a_landing_shape_off_the_touchdown_line_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = variant(
        dir.path(),
        "problems/flight/floor-double-back-tuck.toml",
        "arms.toml",
        &[("landing_shape", "landing_shape = \"arms_up\"")],
    );
    let shown = file.display().to_string();
    for args in [
        vec!["flight"],
        vec!["window"],
        vec!["plan", "--samples", "100"],
        vec!["evaluate", "--theta0", "0", "--omega0", "8"],
    ] {
        let err = crate::common::stderr_with(landing().args(&args).arg(&file), 2);
        let line = err.trim_end();
        assert!(!line.contains('\n'), "{args:?}: one line: {err}");
        assert!(
            line.chars().count() <= 300,
            "{args:?}: {} chars: {err}",
            line.chars().count()
        );
        for want in [
            shown.as_str(),
            "`technique.landing_shape`",
            "\"arms_up\"",
            "strategy.touchdown_shapes (pike → layout)",
            "technique.landing_s",
        ] {
            assert!(line.contains(want), "{args:?}: no {want:?} in {err}");
        }
    }
}

/// Item 4, the other side: a named landing shape on the line loads, at an
/// end (every example) or between the ends. `half` is pike → layout's
/// midpoint, its hip angle typed to ten decimals of 1.6 / 2 + 1e-11 (inside
/// `ON_LINE_RAD`); the flight lands at the line's Icm there, within the
/// line's range, and `evaluate` gives its margin to 1e-9 J.
#[test]
fn a_landing_shape_on_the_touchdown_line_loads() {
    let mut text = text_of("problems/flight/floor-double-back-tuck.toml");
    text = with_line(&text, "landing_shape", "landing_shape = \"half\"");
    text = text.replace(
        "[body.shapes]\n",
        "[body.shapes]\nhalf = { hip_flexion_rad = 0.80000000001, knee_flexion_rad = 0.0, shoulder_flexion_rad = 0.0 }\n",
    );
    let p = Problem::from_toml_str(&text, "half.toml").expect("on the line: loads");
    let b = p.body.as_ref().expect("a body");
    let flight = p.flight_at(None).expect("a flight").expect("valid");
    let f = p.flight.as_ref().expect("a flight");
    let fl = flight.fly_and_land_unchecked(&f.takeoff, f.open_s, &p.landing_settings());
    let Arrival::Touchdown(td) = fl.arrival else {
        panic!("lands: {:?}", fl.verdict)
    };
    let at_half = b.evaluate_at(0.5).icm_kg_m2;
    approx::assert_relative_eq!(td.icm_kg_m2, at_half, max_relative = 1e-9);
    let (lo, hi) = (p.gymnast.inertia_min_kg_m2, p.gymnast.inertia_max_kg_m2);
    assert!(lo < td.icm_kg_m2 && td.icm_kg_m2 < hi);
    let e = Touchdown::from_omega0(&p, p.model.balance_rule, td.omega0_rad_s).assess(td.theta0_rad);
    assert!(
        (e.margin_j - fl.margin_j()).abs() <= 1e-9,
        "{} vs {}",
        e.margin_j,
        fl.margin_j()
    );
}

/// Item 12: a rigid flight (bar-double-layout with `flight_shape =
/// "arms_up"`, its take-off and landing shape, and no
/// `strategy.touchdown_shapes`) used to be refused ("expected two
/// different names"). It loads with a one-shape line: Icm range the one
/// shape's, so `window` gives the one window at ω0 = H / Icm (one CSV
/// row, s = 0, the shape's angles), `evaluate` accepts exactly the
/// flight's ω0 and gives the flight's margin (1e-9 J) and refuses another
/// ω0 (exit 2), `plan` and `body` run. A line that is asked for
/// (`touchdown_shapes = ["arms_up", "arms_up"]`) still needs two names.
#[test]
fn a_rigid_flight_loads_and_flies_on_a_one_shape_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    let rel = "problems/flight/bar-double-layout.toml";
    let rigid = [
        ("flight_shape", "flight_shape = \"arms_up\""),
        ("touchdown_shapes", ""),
    ];
    let file = variant(dir.path(), rel, "rigid.toml", &rigid);
    let p = Problem::from_file(&file).expect("a rigid flight loads");
    let b = p.body.as_ref().expect("a body");
    assert!(b.one_shape() && p.gymnast.line.is_none());
    let arms_up = b.body.evaluate(
        &b.shapes
            .iter()
            .find(|s| s.name == "arms_up")
            .expect("shape")
            .shape,
    );
    assert_eq!(p.gymnast.inertia_min_kg_m2, arms_up.icm_kg_m2);
    assert_eq!(p.gymnast.inertia_max_kg_m2, arms_up.icm_kg_m2);
    assert_eq!(p.gymnast.radius_m(arms_up.icm_kg_m2), arms_up.r_m);

    // flight: a touchdown in arms_up (it under-rotates: a result, exit 0).
    let out = stdout_ok(
        landing()
            .arg("flight")
            .arg(&file)
            .args(["--format", "json"]),
    );
    let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    let td = &v["touchdown"];
    let icm = td["icm_kg_m2"].as_f64().expect("a touchdown");
    approx::assert_relative_eq!(icm, arms_up.icm_kg_m2, max_relative = 1e-14);
    let (theta0, omega0) = (
        td["theta0_rad"].as_f64().expect("θ0"),
        td["omega0_rad_s"].as_f64().expect("ω0"),
    );

    // window: one row, at that ω0, with the shape.
    let out = stdout_ok(landing().arg("window").arg(&file).args(["--format", "csv"]));
    let text = String::from_utf8(out).expect("utf-8");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 1, "{text}");
    let cells: Vec<&str> = rows[0].split(',').collect();
    let w0: f64 = cells[0].parse().expect("ω0");
    approx::assert_relative_eq!(w0, omega0, max_relative = 1e-14);
    assert_eq!(&cells[cells.len() - 4..], ["0", "0", "0", "3.1"], "{text}");

    // evaluate: the flight's state gives the flight's margin.
    let e = evaluate_json(&file, theta0, omega0);
    let (m_eval, m_flight) = (
        e["margin_j"].as_f64().expect("margin"),
        v["margin_j"].as_f64().expect("margin"),
    );
    assert!((m_eval - m_flight).abs() <= 1e-9, "{m_eval} vs {m_flight}");
    let err = crate::common::stderr_with(
        landing()
            .arg("evaluate")
            .arg(&file)
            .args(["--theta0", "0", "--omega0", "8"]),
        2,
    );
    assert!(err.contains("--omega0"), "{err}");

    // plan and body run.
    stdout_ok(landing().arg("plan").arg(&file).args(["--samples", "200"]));
    let out = stdout_ok(landing().arg("body").arg(&file));
    let text = String::from_utf8(out).expect("utf-8");
    assert!(text.contains("touchdown line: arms_up only"), "{text}");

    // An explicit one-shape line is still refused.
    let same = variant(
        dir.path(),
        rel,
        "same.toml",
        &[
            rigid[0],
            (
                "touchdown_shapes",
                "touchdown_shapes = [\"arms_up\", \"arms_up\"]",
            ),
        ],
    );
    let err = crate::common::stderr_with(landing().arg("window").arg(&same), 2);
    assert!(
        err.contains("`strategy.touchdown_shapes`") && err.contains("two different names"),
        "{err}"
    );
}
