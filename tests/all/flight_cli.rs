//! Flight problems (`[takeoff]`/`[technique]`, issue 9) through the reader
//! and the command line: every bad key exits 2 naming the file and the key,
//! the four `problems/flight/` examples load, forward somersaults (H < 0)
//! mirror backward ones at the problem and window level, and `landing
//! flight`.

use std::path::{Path, PathBuf};

use landing::flight::Arrival;
use landing::model::Touchdown;
use landing::window::{self, WindowSettings};
use landing::{BalanceRule, Problem};

use crate::common::{landing, stderr_with};

const EXAMPLES: [&str; 4] = [
    "bar-double-layout",
    "beam-back-tuck",
    "floor-double-back-tuck",
    "floor-front-tuck",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn example_path(name: &str) -> PathBuf {
    root().join("problems/flight").join(format!("{name}.toml"))
}

fn example_text(name: &str) -> String {
    std::fs::read_to_string(example_path(name)).expect("example")
}

/// `text` with the first `from` replaced by `to` (which must be there).
fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "fixture lacks {from:?}");
    text.replacen(from, to, 1)
}

/// Writes `text` to a problem file in `dir`, runs `landing window` on it
/// and requires exit 2 with a message naming the file and `key`, and
/// containing each of `also`.
fn rejects(dir: &Path, text: &str, key: &str, also: &[&str]) {
    let path = dir.join("bad.toml");
    std::fs::write(&path, text).expect("write");
    let err = stderr_with(landing().arg("window").arg(&path), 2);
    let shown = path.display().to_string();
    assert!(err.contains(&shown), "no file in: {err}");
    assert!(err.contains(&format!("`{key}`")), "no key {key} in: {err}");
    for a in also {
        assert!(err.contains(a), "no {a:?} in: {err}");
    }
}

#[test]
fn every_example_loads_with_its_flight() {
    for name in EXAMPLES {
        let p = Problem::load(example_path(name).to_str().expect("utf-8")).expect(name);
        let f = p.flight.as_ref().expect("a flight");
        assert!(p.body.is_some(), "{name}");
        // Each gives an open_s range for the planner, nominal its midpoint.
        let [lo, hi] = f.open_range_s.expect("an open_s range");
        assert_eq!(f.open_s, 0.5 * (lo + hi), "{name}");
        // The dismount is the nominal flight's (docs/model.md §11): same H,
        // vx0 = vx, vy0 the touchdown's vy − g t.
        let flight = p.flight_at(None).expect("flight").expect("valid");
        let td = match flight.fly(&f.takeoff, f.open_s).expect("valid") {
            Arrival::Touchdown(td) => td,
            Arrival::NoLanding(n) => panic!("{name}: nominal flight does not land: {n:?}"),
        };
        assert_eq!(
            p.dismount.angular_momentum_kg_m2_s,
            f.takeoff.angular_momentum_kg_m2_s
        );
        assert_eq!(p.dismount.vx0_m_s, f.takeoff.vx_m_s);
        assert_eq!(p.dismount.vy0_m_s, td.vy0_m_s);
        assert_eq!(p.dismount.vy0_m_s, f.takeoff.vy_m_s - 9.81 * td.time_s);
        // Default flight spreads; the touchdown ones follow (H shared, vx0 = vx).
        assert_eq!(
            f.uncertainty,
            landing::problem::FlightUncertainty::default()
        );
        assert_eq!(
            p.uncertainty.angular_momentum_rel,
            f.uncertainty.angular_momentum_rel
        );
        // The landing shape is an end of the touchdown line: the touchdown
        // Icm lies in the window/plan range, so `evaluate` takes it.
        let (imin, imax) = (p.gymnast.inertia_min_kg_m2, p.gymnast.inertia_max_kg_m2);
        assert!(td.icm_kg_m2 == imin || td.icm_kg_m2 == imax, "{name}");
        // The forward example is the one with H < 0.
        assert_eq!(
            f.takeoff.angular_momentum_kg_m2_s < 0.0,
            name == "floor-front-tuck"
        );
        // Each example is also a built-in under its file name: the same
        // problem apart from where it came from.
        let b = Problem::builtin(name).expect("built in");
        assert_eq!(b.source, *name);
        assert_eq!(
            Problem {
                source: p.source.clone(),
                ..b
            },
            p,
            "{name}"
        );
    }
}

#[test]
fn flight_keys_read_as_documented() {
    let base = example_text("floor-double-back-tuck");
    // H as a range (same sign): nominal the midpoint.
    let t = edit(
        &base,
        "angular_momentum_kg_m2_s = 73.3",
        "angular_momentum_kg_m2_s = [70, 76]",
    );
    let p = Problem::from_toml_str(&t, "x.toml").expect("valid");
    let f = p.flight.expect("flight");
    assert_eq!(f.takeoff.angular_momentum_kg_m2_s, 73.0);
    assert_eq!(f.angular_momentum_range_kg_m2_s, Some([70.0, 76.0]));
    assert_eq!(
        p.dismount.angular_momentum_range_kg_m2_s,
        Some([70.0, 76.0])
    );
    assert_eq!(f.angular_momentum_range(), [70.0, 76.0]);
    // open_s a number.
    let t = edit(&base, "open_s = [0.57, 0.67]", "open_s = 0.61");
    let f = Problem::from_toml_str(&t, "x.toml")
        .expect("valid")
        .flight
        .expect("flight");
    assert_eq!((f.open_s, f.open_range_s), (0.61, None));
    // The landing shape from the touchdown line: default s in [0, 1].
    let t = edit(&base, "landing_shape = \"layout\"", "");
    let f = Problem::from_toml_str(&t, "x.toml")
        .expect("valid")
        .flight
        .expect("flight");
    assert_eq!(
        f.landing,
        landing::problem::LandingShape::Line {
            s: 0.5,
            s_range: Some([0.0, 1.0])
        }
    );
    let t = edit(&base, "landing_shape = \"layout\"", "landing_s = 1");
    let f = Problem::from_toml_str(&t, "x.toml")
        .expect("valid")
        .flight
        .expect("flight");
    assert_eq!(
        f.landing,
        landing::problem::LandingShape::Line {
            s: 1.0,
            s_range: None
        }
    );
    // Flight spreads.
    let t = format!(
        "{base}\n[uncertainty]\ntakeoff_vx_m_s = 0.1\ntakeoff_vy_m_s = 0.2\ntakeoff_trunk_angle_rad = 0.03\nopen_timing_s = 0.02\nangular_momentum_rel = 0.04\n"
    );
    let p = Problem::from_toml_str(&t, "x.toml").expect("valid");
    let u = p.flight.expect("flight").uncertainty;
    assert_eq!(u.sigmas(), [0.1, 0.2, 0.04, 0.03, 0.02]);
    assert_eq!(p.uncertainty.angular_momentum_rel, 0.04);
    assert_eq!(p.uncertainty.vx0_m_s, 0.1);
    // Without [strategy] the touchdown line defaults to flight shape →
    // landing shape; tuck → layout is not monotone in Icm, and the message
    // says to give the line.
    let no_line: String = base
        .lines()
        .filter(|l| !l.starts_with("[strategy]") && !l.starts_with("touchdown_shapes"))
        .collect::<Vec<_>>()
        .join("\n");
    let e = Problem::from_toml_str(&no_line, "x.toml").expect_err("tuck → layout");
    assert!(e.to_string().contains("technique.landing_shape"), "{e}");
    assert!(e.to_string().contains("strategy.touchdown_shapes"), "{e}");
    // ... and a monotone pair (pike → layout) is taken.
    let t = edit(
        &no_line,
        "flight_shape = \"tuck\"",
        "flight_shape = \"pike\"",
    );
    let p = Problem::from_toml_str(&t, "x.toml").expect("pike → layout line");
    assert_eq!(
        p.body.expect("body").touchdown_names,
        ["pike".to_string(), "layout".to_string()]
    );
}

#[test]
fn bad_flight_keys_exit_2_naming_file_and_key() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let base = example_text("floor-double-back-tuck");
    let r = |text: &str, key: &str, also: &[&str]| rejects(d, text, key, also);
    let e = |from: &str, to: &str| edit(&base, from, to);
    // Durations.
    r(
        &e("tuck_duration_s = 0.15", "tuck_duration_s = -0.1"),
        "technique.tuck_duration_s",
        &["[0, 1] s"],
    );
    r(
        &e("opening_duration_s = 0.15", "opening_duration_s = -0.15"),
        "technique.opening_duration_s",
        &["[0, 1] s"],
    );
    r(
        &e("tuck_duration_s = 0.15", "tuck_duration_s = \"fast\""),
        "technique.tuck_duration_s",
        &[],
    );
    // open_s: before the tuck is complete, reversed range, not a number.
    r(
        &e("open_s = [0.57, 0.67]", "open_s = 0.1"),
        "technique.open_s",
        &["tuck_duration_s = 0.15"],
    );
    r(
        &e("open_s = [0.57, 0.67]", "open_s = [0.1, 0.67]"),
        "technique.open_s",
        &["tuck"],
    );
    r(
        &e("open_s = [0.57, 0.67]", "open_s = [0.67, 0.57]"),
        "technique.open_s",
        &["lo <= hi"],
    );
    r(
        &e("open_s = [0.57, 0.67]", "open_s = 9"),
        "technique.open_s",
        &["[0, 5] s"],
    );
    r(&e("open_s = [0.57, 0.67]", ""), "technique.open_s", &[]);
    // Shape names: unknown names list the known ones.
    r(
        &e("flight_shape = \"tuck\"", "flight_shape = \"tuk\""),
        "technique.flight_shape",
        &["arms_up", "tuck", "layout", "pike"],
    );
    r(
        &e("shape = \"arms_up\"", "shape = \"armsup\""),
        "takeoff.shape",
        &["arms_up"],
    );
    r(
        &e("landing_shape = \"layout\"", "landing_shape = \"nope\""),
        "technique.landing_shape",
        &["layout"],
    );
    r(
        &e("landing_shape = \"layout\"", "landing_shape = 3"),
        "technique.landing_shape",
        &[],
    );
    r(
        &e(
            "landing_shape = \"layout\"",
            "landing_shape = \"layout\"\nlanding_s = 0.5",
        ),
        "technique.landing_s",
        &["not both"],
    );
    r(
        &e("landing_shape = \"layout\"", "landing_s = 1.5"),
        "technique.landing_s",
        &["[0, 1]"],
    );
    r(
        &e("flight_shape = \"tuck\"", ""),
        "technique.flight_shape",
        &[],
    );
    // Take-off numbers.
    r(
        &e(
            "angular_momentum_kg_m2_s = 73.3",
            "angular_momentum_kg_m2_s = 0",
        ),
        "takeoff.angular_momentum_kg_m2_s",
        &["non-zero"],
    );
    r(
        &e(
            "angular_momentum_kg_m2_s = 73.3",
            "angular_momentum_kg_m2_s = [-50, 60]",
        ),
        "takeoff.angular_momentum_kg_m2_s",
        &["one sign"],
    );
    r(
        &e(
            "angular_momentum_kg_m2_s = 73.3",
            "angular_momentum_kg_m2_s = 5000",
        ),
        "takeoff.angular_momentum_kg_m2_s",
        &["rad/s"],
    );
    r(
        &e("angular_momentum_kg_m2_s = 73.3", ""),
        "takeoff.angular_momentum_kg_m2_s",
        &[],
    );
    r(
        &e("somersaults = 2", "somersaults = 2.5"),
        "takeoff.somersaults",
        &["whole number"],
    );
    r(
        &e("somersaults = 2", "somersaults = 0"),
        "takeoff.somersaults",
        &["1 to 5"],
    );
    r(
        &e("somersaults = 2", "somersaults = 9"),
        "takeoff.somersaults",
        &["1 to 5"],
    );
    r(
        &e("trunk_angle_rad = 0.345", "trunk_angle_rad = 4"),
        "takeoff.trunk_angle_rad",
        &["rad"],
    );
    r(
        &e("cm_height_m = 1.05", "cm_height_m = 0"),
        "takeoff.cm_height_m",
        &["(0, 10] m"],
    );
    r(
        &e("vx_m_s = 0.6", "vx_m_s = 30"),
        "takeoff.vx_m_s",
        &["[-10, 10] m/s"],
    );
    r(
        &e("vy_m_s = 4.6", "vy_m_s = -20"),
        "takeoff.vy_m_s",
        &["[-15, 15] m/s"],
    );
    // A take-off that can never come down onto the feet: the body clear of
    // the floor (0.898 m is the least CM height here), the CM below the
    // landing shape's standing height (0.939 m) and falling.
    r(
        e("cm_height_m = 1.05", "cm_height_m = 0.9")
            .replacen("vy_m_s = 4.6", "vy_m_s = -0.5", 1)
            .as_str(),
        "takeoff.vy_m_s",
        &["standing CM height"],
    );
    r(
        &e("[takeoff]", "[takeoff]\nspin = 1"),
        "takeoff.spin",
        &["cm_height_m"],
    );
    r(
        &e("[technique]", "[technique]\nopen_at = 1"),
        "technique.open_at",
        &["opening_duration_s"],
    );
    // Sections.
    r(
        &format!("{base}\n[dismount]\nvx0_m_s = 1\n"),
        "dismount",
        &["[takeoff]"],
    );
    let no_technique: String = base
        .lines()
        .filter(|l| {
            ![
                "[technique]",
                "flight_shape",
                "tuck_duration_s",
                "landing_shape",
                "open_s",
                "opening_duration_s",
            ]
            .iter()
            .any(|k| l.starts_with(k))
        })
        .collect::<Vec<_>>()
        .join("\n");
    r(&no_technique, "technique", &["flight_shape"]);
    // No touchdown line and no landing shape.
    let no_line: String = base
        .lines()
        .filter(|l| {
            !l.starts_with("[strategy]")
                && !l.starts_with("touchdown_shapes")
                && !l.starts_with("landing_shape")
        })
        .collect::<Vec<_>>()
        .join("\n");
    r(
        &no_line,
        "technique.landing_shape",
        &["strategy.touchdown_shapes"],
    );
    // Uncertainty: touchdown keys on a flight problem name the flight keys.
    for k in ["touchdown_timing_s", "icm_kg_m2", "vx0_m_s", "vy0_m_s"] {
        r(
            &format!("{base}\n[uncertainty]\n{k} = 0.01\n"),
            &format!("uncertainty.{k}"),
            &["open_timing_s", "takeoff_trunk_angle_rad", "takeoff_vx_m_s"],
        );
    }
    r(
        &format!("{base}\n[uncertainty]\nopen_timing_s = 0.5\n"),
        "uncertainty.open_timing_s",
        &["[0, 0.05] s"],
    );
    r(
        &format!("{base}\n[uncertainty]\ntakeoff_trunk_angle_rad = 1\n"),
        "uncertainty.takeoff_trunk_angle_rad",
        &["[0, 0.2] rad"],
    );
    r(
        &format!("{base}\n[uncertainty]\ntakeoff_vy_m_s = -1\n"),
        "uncertainty.takeoff_vy_m_s",
        &["[0, 1] m/s"],
    );
    // Flight keys without a flight.
    let gymnast =
        std::fs::read_to_string(root().join("problems/paper-gymnast.toml")).expect("text");
    for k in [
        "takeoff_vx_m_s",
        "takeoff_vy_m_s",
        "takeoff_trunk_angle_rad",
        "open_timing_s",
    ] {
        r(
            &format!("{gymnast}\n[uncertainty]\n{k} = 0.01\n"),
            &format!("uncertainty.{k}"),
            &["[takeoff]"],
        );
    }
    // [takeoff] on a [gymnast] problem; [technique] without [takeoff].
    let paper = std::fs::read_to_string(root().join("problems/paper-double.toml")).expect("text");
    let flight_part =
        &base[base.find("[takeoff]").expect("takeoff")..base.find("[body]").expect("body")];
    let no_dismount: String = paper
        .lines()
        .filter(|l| {
            !l.starts_with("[dismount]")
                && !l.starts_with("angular_momentum")
                && !l.starts_with("vx0")
                && !l.starts_with("vy0")
        })
        .collect::<Vec<_>>()
        .join("\n");
    r(
        &format!("{no_dismount}\n{flight_part}"),
        "takeoff",
        &["[body]"],
    );
    let technique_only =
        &base[base.find("[technique]").expect("technique")..base.find("[body]").expect("body")];
    r(
        &format!("{gymnast}\n{technique_only}"),
        "technique.flight_shape",
        &["[takeoff]"],
    );
}

/// The mirror image of a problem file: `H`, `vx0` negated, toe and heel
/// swapped (the forward somersault of the same gymnast facing the other
/// way; issue 9, "Forward somersaults").
fn mirrored_paper_double() -> (Problem, Problem) {
    let text = std::fs::read_to_string(root().join("problems/paper-double.toml")).expect("text");
    let m = edit(
        &text,
        "angular_momentum_kg_m2_s = 123.67",
        "angular_momentum_kg_m2_s = -123.67",
    );
    let m = edit(&m, "vx0_m_s = 2.44", "vx0_m_s = -2.44");
    let m = edit(&m, "toe_m = 0.19", "toe_m = 0.05");
    let m = edit(&m, "heel_m = 0.05", "heel_m = 0.19");
    (
        Problem::from_toml_str(&text, "backward.toml").expect("backward"),
        Problem::from_toml_str(&m, "forward.toml").expect("forward"),
    )
}

/// Mirror property at the problem and window level: the forward problem's
/// windows at `−ω0` are the backward ones at `ω0` negated and reversed,
/// edges to 1e-12 rad (the windows' edge tolerance: each edge is bracketed
/// to 1e-12 rad, and the grid of θ0 is the same symmetric grid), and every
/// margin at `(−θ0, −ω0)` equals the one at `(θ0, ω0)` to 1e-12 relative
/// (the impact and balance equations are odd in the angles and rates: only
/// rounding differs).
#[test]
fn forward_problem_mirrors_the_backward_one() {
    let (back, fwd) = mirrored_paper_double();
    let (blo, bhi) = back.omega0_range();
    let (flo, fhi) = fwd.omega0_range();
    assert!(flo < fhi && fhi < 0.0);
    assert_eq!((flo, fhi), (-bhi, -blo));
    assert_eq!(fwd.touchdown_omega0_range(), (-bhi, -blo));
    assert_eq!(fwd.angular_momentum_range(), (-123.67, -123.67));
    let rule = BalanceRule::Capture;
    let settings = WindowSettings::default();
    let n = 9;
    let bb = window::band(&back, rule, n, &settings);
    let fb = window::band(&fwd, rule, n, &settings);
    assert_eq!(bb.len(), n);
    let mut edges = 0;
    for (k, b) in bb.iter().enumerate() {
        let f = &fb[n - 1 - k];
        approx::assert_relative_eq!(f.omega0_rad_s, -b.omega0_rad_s, max_relative = 1e-15);
        assert_eq!(
            f.intervals.len(),
            b.intervals.len(),
            "ω0 = {}",
            b.omega0_rad_s
        );
        assert!(!b.intervals.is_empty());
        for (fi, bi) in f.intervals.iter().zip(b.intervals.iter().rev()) {
            assert!(
                (fi.theta0_min_rad + bi.theta0_max_rad).abs() <= 1e-12,
                "{fi:?} {bi:?}"
            );
            assert!(
                (fi.theta0_max_rad + bi.theta0_min_rad).abs() <= 1e-12,
                "{fi:?} {bi:?}"
            );
            edges += 2;
        }
        // Time in window is width / |ω0| (paper, Fig. 9): the same, and
        // positive, for the forward somersault.
        assert!(b.time_in_window_s() > 0.0);
        approx::assert_relative_eq!(
            f.time_in_window_s(),
            b.time_in_window_s(),
            max_relative = 1e-10
        );
        // One window at a time (the full scan) as well as the band.
        let bw = window::window(
            &Touchdown::from_omega0(&back, rule, b.omega0_rad_s),
            &settings,
        );
        let fw = window::window(
            &Touchdown::from_omega0(&fwd, rule, -b.omega0_rad_s),
            &settings,
        );
        for (fi, bi) in fw.intervals.iter().zip(bw.intervals.iter().rev()) {
            assert!((fi.theta0_min_rad + bi.theta0_max_rad).abs() <= 1e-12);
            assert!((fi.theta0_max_rad + bi.theta0_min_rad).abs() <= 1e-12);
        }
        // Margins on a θ0 grid through and around the window.
        let tb = Touchdown::from_omega0(&back, rule, b.omega0_rad_s);
        let tf = Touchdown::from_omega0(&fwd, rule, -b.omega0_rad_s);
        for j in 0..=40 {
            let theta0 = -0.6 + 0.8 * j as f64 / 40.0;
            let eb = tb.evaluate(theta0).expect("impact root");
            let ef = tf.evaluate(-theta0).expect("impact root");
            assert_eq!(eb.balanced, ef.balanced, "θ0 = {theta0}");
            if eb.margin_j.is_finite() {
                approx::assert_relative_eq!(
                    ef.margin_j,
                    eb.margin_j,
                    max_relative = 1e-12,
                    epsilon = 1e-12
                );
            } else {
                assert_eq!(ef.margin_j, eb.margin_j);
            }
        }
    }
    assert!(edges >= 2 * n);
}

/// A forward flight problem works through `window` and `evaluate`: its
/// nominal touchdown (solved to land at the window centre) balances, and
/// lies inside the window of its ω0.
#[test]
fn forward_flight_problem_windows_and_evaluates() {
    let p =
        Problem::load(example_path("floor-front-tuck").to_str().expect("utf-8")).expect("loads");
    let f = p.flight.as_ref().expect("flight");
    assert!(p.dismount.angular_momentum_kg_m2_s < 0.0);
    let flight = p.flight_at(None).expect("flight").expect("valid");
    let Arrival::Touchdown(td) = flight.fly(&f.takeoff, f.open_s).expect("valid") else {
        panic!("lands");
    };
    assert!(td.omega0_rad_s < 0.0);
    let rule = p.model.balance_rule;
    let t = Touchdown::from_omega0(&p, rule, td.omega0_rad_s);
    let e = t.evaluate(td.theta0_rad).expect("impact root");
    assert!(e.balanced, "{e:?}");
    let w = window::window(&t, &WindowSettings::default());
    assert!(w
        .intervals
        .iter()
        .any(|i| i.theta0_min_rad < td.theta0_rad && td.theta0_rad < i.theta0_max_rad));
    // The band over the (ordered, negative) ω0 range has windows.
    let band = window::band(&p, rule, 5, &WindowSettings::default());
    assert!(band
        .iter()
        .all(|w| !w.intervals.is_empty() && w.omega0_rad_s < 0.0));
}

// ---------------------------------------------------------------------
// `landing flight`

/// `landing flight ARGS` as JSON (exit 0 required).
fn flight_json(args: &[&str]) -> serde_json::Value {
    let out = crate::common::stdout_ok(
        landing()
            .arg("flight")
            .args(args)
            .args(["--format", "json"]),
    );
    serde_json::from_slice(&out).expect("JSON")
}

fn example_arg(name: &str) -> String {
    example_path(name).to_str().expect("utf-8").to_string()
}

/// Checks that `text` is well-formed XML as far as an SVG of ours goes:
/// every element closed in order, attribute quotes balanced, one root.
fn assert_well_formed_svg(text: &str) {
    assert!(text.starts_with("<svg"), "{}", &text[..text.len().min(80)]);
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text;
    let mut roots = 0;
    while let Some(open) = rest.find('<') {
        let after = &rest[open + 1..];
        let close = after.find('>').expect("tag closed");
        let tag = &after[..close];
        assert_eq!(tag.matches('"').count() % 2, 0, "quotes in <{tag}>");
        assert!(!tag.contains('<'), "< inside <{tag}>");
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(
                stack.pop().as_deref(),
                Some(name.trim()),
                "closing </{name}>"
            );
        } else if !tag.ends_with('/') && !tag.starts_with('?') && !tag.starts_with('!') {
            let name = tag.split_whitespace().next().expect("name").to_string();
            if stack.is_empty() {
                roots += 1;
            }
            stack.push(name);
        }
        // Text between tags may not hold a raw '<' or an unescaped '&'.
        let text_part = &after[close + 1..];
        let next = text_part.find('<').unwrap_or(text_part.len());
        let between = &text_part[..next];
        for (k, _) in between.match_indices('&') {
            let ent = &between[k..];
            assert!(
                ["&amp;", "&lt;", "&gt;", "&quot;", "&#"]
                    .iter()
                    .any(|e| ent.starts_with(e)),
                "raw & in text {between:?}"
            );
        }
        rest = text_part;
    }
    assert!(stack.is_empty(), "unclosed {stack:?}");
    assert_eq!(roots, 1);
}

#[test]
fn flight_json_has_the_issue_keys() {
    for name in EXAMPLES {
        let v = flight_json(&[&example_arg(name)]);
        let td = &v["touchdown"];
        for k in [
            "time_s",
            "theta0_rad",
            "omega0_rad_s",
            "icm_kg_m2",
            "r_m",
            "vx0_m_s",
            "vy0_m_s",
            "rotation_rad",
        ] {
            assert!(td[k].is_f64(), "{name}: touchdown.{k} in {td}");
        }
        assert!(v["balanced"].is_boolean());
        assert!(v["margin_j"].is_f64());
        let w = v["opening_window"].as_array().expect("array");
        assert_eq!(w.len(), 1, "{name}: one opening interval");
        for k in ["open_min_s", "open_max_s", "width_s"] {
            assert!(w[0][k].is_f64(), "{name}: opening_window[0].{k}");
        }
        let (lo, hi) = (
            w[0]["open_min_s"].as_f64().unwrap(),
            w[0]["open_max_s"].as_f64().unwrap(),
        );
        assert_eq!(w[0]["width_s"].as_f64(), Some(hi - lo));
        // The examples land at the centre of their window and stick.
        assert_eq!(v["verdict"], "stuck", "{name}");
        assert_eq!(v["balanced"], true);
        assert!(lo < v["open_s"].as_f64().unwrap() && v["open_s"].as_f64().unwrap() < hi);
        assert_eq!(v["opening_search"]["range_from"], "problem");
    }
}

/// The touchdown state `flight` prints, fed to `landing evaluate` on the
/// same problem, gives the same margin to 1e-12 relative: the problem's
/// dismount is the nominal flight's (vx0 = vx, vy0 = the touchdown's), θ0
/// and ω0 pass through JSON in shortest round-trip form (exact), the
/// touchdown Icm is recovered as H/ω0 (within an ulp or two) and `r` comes
/// from the touchdown table at its end node, where the landing shape's own
/// exact `r` is stored; the mass, g, impact duration, foot and rule are the
/// same. So only those last-bit differences remain (in practice the
/// margins agree exactly).
#[test]
fn flight_touchdown_through_evaluate_gives_the_same_margin() {
    for name in EXAMPLES {
        let v = flight_json(&[&example_arg(name)]);
        let td = &v["touchdown"];
        let theta0 = td["theta0_rad"].as_f64().expect("θ0");
        let omega0 = td["omega0_rad_s"].as_f64().expect("ω0");
        let out = crate::common::stdout_ok(landing().args([
            "evaluate",
            &example_arg(name),
            "--theta0",
            &format!("{theta0:?}"),
            "--omega0",
            &format!("{omega0:?}"),
        ]));
        let e: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
        let (m_flight, m_eval) = (
            v["margin_j"].as_f64().expect("margin"),
            e["margin_j"].as_f64().expect("margin"),
        );
        approx::assert_relative_eq!(m_eval, m_flight, max_relative = 1e-12);
        assert_eq!(e["balanced"], v["balanced"]);
        approx::assert_relative_eq!(
            e["icm_kg_m2"].as_f64().unwrap(),
            td["icm_kg_m2"].as_f64().unwrap(),
            max_relative = 1e-14
        );
    }
}

/// Opening-window edges to 1e-6 s: flying 1e-6 s inside each edge
/// (`--open-s`) balances, 1e-6 s outside does not (the edges are refined
/// to 1e-9 s, so both probes are on the right side by a wide margin).
#[test]
fn opening_window_edges_hold_to_a_microsecond_through_the_cli() {
    for name in EXAMPLES {
        let file = example_arg(name);
        let v = flight_json(&[&file]);
        let w = &v["opening_window"][0];
        let lo = w["open_min_s"].as_f64().expect("lo");
        let hi = w["open_max_s"].as_f64().expect("hi");
        for (open, sticks) in [
            (lo + 1e-6, true),
            (hi - 1e-6, true),
            (lo - 1e-6, false),
            (hi + 1e-6, false),
        ] {
            let r = flight_json(&[&file, "--open-s", &format!("{open:?}")]);
            assert_eq!(
                r["balanced"], sticks,
                "{name}: open_s = {open}: {}",
                r["verdict"]
            );
            assert_eq!(r["open_s"].as_f64(), Some(open));
            // The window itself does not depend on the flown open_s.
            assert_eq!(r["opening_window"], v["opening_window"]);
        }
    }
}

/// Opening far too late is a result, not an error: exit 0, no touchdown,
/// the reason shown.
#[test]
fn no_landing_is_a_result_with_its_reason() {
    let file = example_arg("floor-double-back-tuck");
    let v = flight_json(&[&file, "--open-s", "0.8"]);
    assert_eq!(v["verdict"], "no_landing");
    assert!(v["touchdown"].is_null());
    assert_eq!(v["balanced"], false);
    assert!(v["margin_j"].is_null());
    assert_eq!(v["no_landing"]["reason"], "over_rotated");
    let table = crate::common::stdout_ok(landing().args(["flight", &file, "--open-s", "0.8"]));
    let table = String::from_utf8(table).expect("utf-8");
    assert!(table.contains("no landing: over rotated"), "{table}");
}

/// With `open_s` a number, the window is searched over the default range:
/// from the tuck's end to the latest certainly-rigid opening, and finds
/// the same window as the problem's range (which lies inside it).
#[test]
fn default_opening_search_range() {
    let dir = tempfile::tempdir().expect("tempdir");
    let text = edit(
        &example_text("floor-double-back-tuck"),
        "open_s = [0.57, 0.67]",
        "open_s = 0.62",
    );
    let path = dir.path().join("nominal.toml");
    std::fs::write(&path, text).expect("write");
    let v = flight_json(&[path.to_str().expect("utf-8")]);
    let s = &v["opening_search"];
    assert_eq!(s["range_from"], "default");
    assert_eq!(s["open_lo_s"].as_f64(), Some(0.15));
    // t_stand − opening_duration_s: the CM at ankle height + r of the layout.
    let p = Problem::from_file(&path).expect("loads");
    let flight = p.flight_at(None).expect("flight").expect("valid");
    let (_, r) = flight.landing_inertia();
    let stand = flight.body().ankle_height_m() + r;
    let t_stand = (4.6 + (4.6f64 * 4.6 + 2.0 * 9.81 * (1.05 - stand)).sqrt()) / 9.81;
    approx::assert_relative_eq!(
        s["open_hi_s"].as_f64().unwrap(),
        t_stand - 0.15,
        max_relative = 1e-12
    );
    let ranged = flight_json(&[&example_arg("floor-double-back-tuck")]);
    let (a, b) = (&v["opening_window"][0], &ranged["opening_window"][0]);
    // Edges to 1e-9 s each, from different grids: agree to 2e-9 s.
    for k in ["open_min_s", "open_max_s"] {
        assert!(
            (a[k].as_f64().unwrap() - b[k].as_f64().unwrap()).abs() < 2e-9,
            "{k}"
        );
    }
}

#[test]
fn trajectory_csv_and_svg() {
    let dir = tempfile::tempdir().expect("tempdir");
    for name in EXAMPLES {
        let csv = dir.path().join(format!("{name}.csv"));
        let svg = dir.path().join(format!("{name}.svg"));
        let v = flight_json(&[
            &example_arg(name),
            "--csv",
            csv.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
        ]);
        let text = std::fs::read_to_string(&csv).expect("csv");
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some(landing::flight::TrajectorySample::CSV_HEADER)
        );
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|c| c.parse().expect("number")).collect())
            .collect();
        // Every 10 ms from 0, and the touchdown itself.
        let t_end = v["touchdown"]["time_s"].as_f64().unwrap();
        let grid = (t_end / 0.01).floor() as usize + 1;
        assert_eq!(rows.len(), grid + 1, "{name}");
        assert!(rows.iter().all(|r| r.len() == 9));
        assert_eq!(rows[0][0], 0.0);
        assert_eq!(rows[rows.len() - 1][0], t_end);
        // The CM starts at the take-off height and moves at vx.
        let p = Problem::load(&example_arg(name)).expect("loads");
        let t = p.flight.expect("flight").takeoff;
        assert_eq!(rows[0][2], t.cm_height_m);
        approx::assert_relative_eq!(rows[10][1], t.vx_m_s * rows[10][0], max_relative = 1e-12);
        let svg_text = std::fs::read_to_string(&svg).expect("svg");
        assert_well_formed_svg(&svg_text);
        assert!(
            svg_text.contains("opening"),
            "{name}: the opening is marked"
        );
    }
}

/// Bad input exits 2 with a clear message and writes no file.
#[test]
fn flight_bad_inputs_exit_2_without_output_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let csv = d.join("t.csv");
    let svg = d.join("s.svg");
    let file = example_arg("floor-double-back-tuck");
    let outputs = |extra: &[&str]| {
        let mut c = landing();
        c.arg("flight").args(extra).args([
            "--csv",
            csv.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
        ]);
        c
    };
    let none_written = || assert!(!csv.exists() && !svg.exists(), "an output file was written");
    // --open-s before the tuck is complete, or not finite.
    let e = stderr_with(&mut outputs(&[&file, "--open-s", "0.1"]), 2);
    assert!(
        e.contains("flag --open-s = 0.1") && e.contains("tuck"),
        "{e}"
    );
    none_written();
    let e = stderr_with(&mut outputs(&[&file, "--open-s", "NaN"]), 2);
    assert!(
        e.contains("'--open-s <OPEN_S>'") && e.contains("expected a finite number, found `NaN`"),
        "{e}"
    );
    none_written();
    // A problem without a flight.
    let e = stderr_with(&mut outputs(&["paper-double"]), 2);
    assert!(e.contains("paper-double") && e.contains("[takeoff]"), "{e}");
    none_written();
    // A bad problem file.
    let bad = d.join("bad.toml");
    std::fs::write(
        &bad,
        edit(
            &example_text("floor-double-back-tuck"),
            "somersaults = 2",
            "somersaults = -1",
        ),
    )
    .expect("write");
    let e = stderr_with(&mut outputs(&[bad.to_str().unwrap()]), 2);
    assert!(
        e.contains("takeoff.somersaults") && e.contains("bad.toml"),
        "{e}"
    );
    none_written();
    // --format csv; the same file twice; standard output; a folder; the input.
    let e = stderr_with(&mut outputs(&[&file, "--format", "csv"]), 2);
    assert!(e.contains("--format"), "{e}");
    none_written();
    let e = stderr_with(
        landing().args([
            "flight",
            &file,
            "--csv",
            csv.to_str().unwrap(),
            "--svg",
            csv.to_str().unwrap(),
        ]),
        2,
    );
    assert!(e.contains("--csv and --svg"), "{e}");
    none_written();
    let e = stderr_with(landing().args(["flight", &file, "--csv", "-"]), 2);
    assert!(e.contains("flag --csv = -"), "{e}");
    let e = stderr_with(
        landing().args(["flight", &file, "--svg", d.to_str().unwrap()]),
        2,
    );
    assert!(e.contains("flag --svg") && e.contains("folder"), "{e}");
    let copy = d.join("input.toml");
    std::fs::copy(example_path("floor-double-back-tuck"), &copy).expect("copy");
    let before = std::fs::read(&copy).expect("read");
    let e = stderr_with(
        landing().args([
            "flight",
            copy.to_str().unwrap(),
            "--csv",
            copy.to_str().unwrap(),
        ]),
        2,
    );
    assert!(e.contains("flag --csv") && e.contains("input file"), "{e}");
    assert_eq!(std::fs::read(&copy).expect("read"), before);
    let e = stderr_with(
        landing().args([
            "flight",
            &file,
            "--csv",
            d.join("no/such/dir/t.csv").to_str().unwrap(),
        ]),
        2,
    );
    assert!(
        e.contains("flag --csv") && e.contains("does not exist"),
        "{e}"
    );
    none_written();
}

/// The committed `results/flight/` is what `landing flight` writes now for
/// the four examples (regenerate with `.ci/regenerate-results`).
#[test]
fn committed_flight_results_are_current() {
    let dir = tempfile::tempdir().expect("tempdir");
    let committed = root().join("results/flight");
    for name in EXAMPLES {
        let csv = dir.path().join(format!("{name}.csv"));
        let svg = dir.path().join(format!("{name}.svg"));
        // As .ci/regenerate-results runs it: from the repository root, with
        // the relative path (the JSON records the source).
        let out = crate::common::stdout_ok(
            landing()
                .current_dir(root())
                .arg("flight")
                .arg(format!("problems/flight/{name}.toml"))
                .args(["--format", "json", "--csv"])
                .arg(&csv)
                .arg("--svg")
                .arg(&svg),
        );
        let read = |p: &Path| std::fs::read(p).expect("read");
        assert!(
            out == read(&committed.join(format!("{name}.json"))),
            "results/flight/{name}.json is stale: run .ci/regenerate-results"
        );
        assert!(
            read(&csv) == read(&committed.join(format!("{name}.csv"))),
            "results/flight/{name}.csv is stale"
        );
        assert!(
            read(&svg) == read(&committed.join(format!("{name}.svg"))),
            "results/flight/{name}.svg is stale"
        );
    }
    let table = crate::common::stdout_ok(
        landing()
            .current_dir(root())
            .args(["flight", "problems/flight/floor-double-back-tuck.toml"]),
    );
    assert!(
        table == std::fs::read(committed.join("floor-double-back-tuck.txt")).expect("read"),
        "results/flight/floor-double-back-tuck.txt is stale"
    );
}

/// README's flight-key block ("Flight problem keys") is valid with the
/// example's body, and its `[uncertainty]` values are the defaults, as it
/// says.
#[test]
fn the_readme_flight_block_is_valid_and_shows_the_defaults() {
    let readme = include_str!("../../README.md");
    let section = &readme[readme.find("### Flight problem keys").expect("section")..];
    let start = section.find("```toml\n").expect("toml block") + "```toml\n".len();
    let block = &section[start..start + section[start..].find("```").expect("end")];
    let base = example_text("floor-double-back-tuck");
    let body = &base[base.find("[body]").expect("body")..];
    let text = format!("name = \"README\"\n{block}\n{body}");
    let p = Problem::from_toml_str(&text, "README.md").unwrap_or_else(|e| panic!("{e}"));
    let f = p.flight.expect("flight");
    assert_eq!(
        f.uncertainty,
        landing::problem::FlightUncertainty::default()
    );
    assert_eq!(f.open_range_s, Some([0.57, 0.67]));
    // The same flight as the example file.
    let example = Problem::load(&example_arg("floor-double-back-tuck")).expect("loads");
    assert_eq!(Some(f.takeoff), example.flight.map(|e| e.takeoff));
}

/// Mirror property through the landing planner (issue 9, "Negative H
/// through … plan"): the forward twin of `paper-double` gets every target
/// mirrored — θ0 and ω0 negated, Icm and the window's margin the same (to
/// 1e-9: the targets come from the same edge solves, 1e-12 rad, and the
/// same optimiser steps on mirrored numbers) — and the same robust radius
/// (the conic design point is mirror-symmetric; 1e-6 relative, clarabel's
/// tolerance). The Monte Carlo draws are mirrored with the somersault (the
/// `vx0` draw changes sign with `H`), so the stick probabilities are equal
/// sample for sample: a verdict could differ only for a sample within the
/// 1e-12 rounding of an edge, which 20 000 draws do not meet.
#[test]
fn forward_problem_plans_as_the_mirror_of_the_backward_one() {
    let (back, fwd) = mirrored_paper_double();
    let settings = landing::plan::PlanSettings {
        samples: 20_000,
        ..landing::plan::PlanSettings::new(BalanceRule::Capture)
    };
    let pb = landing::plan::plan(&back, &settings);
    let pf = landing::plan::plan(&fwd, &settings);
    assert_eq!(pb.targets.len(), pf.targets.len());
    assert!(!pb.targets.is_empty());
    for (b, f) in pb.targets.iter().zip(&pf.targets) {
        assert_eq!(b.optimises, f.optimises);
        approx::assert_abs_diff_eq!(f.theta0_rad, -b.theta0_rad, epsilon = 1e-9);
        approx::assert_abs_diff_eq!(f.omega0_rad_s, -b.omega0_rad_s, epsilon = 1e-9);
        approx::assert_abs_diff_eq!(f.icm_kg_m2, b.icm_kg_m2, epsilon = 1e-9);
        approx::assert_abs_diff_eq!(f.margin_rad, b.margin_rad, epsilon = 1e-9);
        approx::assert_abs_diff_eq!(f.time_in_window_s, b.time_in_window_s, epsilon = 1e-9);
        assert!(f.time_in_window_s > 0.0 && f.timing_tolerance_s > 0.0);
        match (b.robust_radius.sigma(), f.robust_radius.sigma()) {
            (Some(x), Some(y)) => approx::assert_relative_eq!(x, y, max_relative = 1e-6),
            other => panic!("radius: {other:?}"),
        }
        assert_eq!(b.stick_probability, f.stick_probability);
        assert_eq!(
            b.failure_split.falls_forward,
            f.failure_split.falls_backward
        );
        // Under-rotation is a forward fall going backward, a backward fall
        // going forward: the split's meaning follows the somersault.
        let (fb, ff) = (&b.failure_split, &f.failure_split);
        assert_ne!(fb.forward_fall_is, ff.forward_fall_is);
    }
}

/// `flight --help` and `body --help` listed csv among `--format`'s values,
/// which both refuse (the sweep of 2026-12-22): the help lists only the
/// two they write (their own value list), and csv is refused by it.
#[test]
fn flight_and_body_help_offer_only_the_formats_they_write() {
    use crate::common::{landing, stderr_with, stdout_ok};
    for command in ["flight", "body"] {
        let help = String::from_utf8(stdout_ok(landing().args([command, "-h"]))).expect("utf-8");
        let line = help
            .lines()
            .find(|l| l.contains("--format"))
            .expect("a --format line");
        assert!(line.contains("[possible values: table, json]"), "{line}");
        // Issue 23, item 10: the refusal is one line of ours, listing what
        // is accepted.
        let err = stderr_with(landing().args([command, "--format", "csv"]), 2);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("landing: error: "), "{err}");
        assert!(err.contains("[possible values: table, json]"), "{err}");
    }
}

/// A take-off CM so low that the body starts in the floor (`cm_height_m =
/// 0.01` flew, a "falls forward" verdict for a body 0.9 m under the floor;
/// the sweep of 2026-12-22) is refused, naming the least height. The least
/// height is checked as a boundary: the height the message gives loads, and
/// 2 µm less (twice its rounding) is refused. It lies between 0.85 and 0.95
/// m: the stick figure of the paper gymnast, arms up and leaning 0.345 rad,
/// reaches about 0.95 m below its CM, less the 5 cm allowed.
#[test]
fn a_take_off_with_the_body_in_the_floor_is_refused() {
    use crate::common::{edited, landing, stderr_with, stdout_ok};
    let text =
        std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml").expect("committed");
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("low.toml");
    let at = |h: f64| {
        std::fs::write(
            &file,
            edited(
                &text,
                &[("cm_height_m = 1.05", &format!("cm_height_m = {h}"))],
            ),
        )
        .expect("write");
    };
    at(0.01);
    let err = stderr_with(landing().arg("flight").arg(&file), 2);
    assert!(
        err.contains("low.toml: key `takeoff.cm_height_m` = 0.01: expected a take-off with the body on or above the floor"),
        "{err}"
    );
    let least: f64 = err
        .split("must be at least ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|x| x.parse().ok())
        .expect("the least height");
    assert!(least > 0.85 && least < 0.95, "{least}");
    at(least);
    stdout_ok(landing().arg("flight").arg(&file));
    at(least - 2e-6);
    let err = stderr_with(landing().arg("flight").arg(&file), 2);
    assert!(err.contains("must be at least"), "{err}");
}
