//! Issue 23, items 7–10: messages are one line, short, naming the right
//! key; echoes of the user's text are capped; a bound a refusal shows is
//! itself allowed.

use std::fs;
use std::path::Path;

use crate::common::{landing, stderr_with};

const FLIGHT: &str = include_str!("../../problems/flight/floor-double-back-tuck.toml");
const DOUBLE: &str = include_str!("../../problems/paper-double.toml");
const YEADON: &str = include_str!("../../problems/bodies/yeadon-gymnast-f160.toml");
const YEADON_FILE: &str = include_str!("../../problems/bodies/gymnast-f160.txt");

/// The longest message the issue allows (characters), for a problem named
/// as short as the reproductions (`flight.toml` in the working
/// folder): the folder of a temporary directory is added to it here.
const MESSAGE_MAX_CHARS: usize = 300;

/// `text` with the line `key = …` replaced by `key = value`
/// ([`crate::common::with_line`]).
fn with(text: &str, key: &str, value: &str) -> String {
    crate::common::with_line(text, key, &format!("{key} = {value}"))
}

/// Run `landing ARGS… FILE` on `text` written to `dir/flight.toml`; the
/// exit status and standard error with the folder's name taken out (so
/// its length is the message's for `flight.toml` in the working folder).
fn run(dir: &Path, text: &str, args: &[&str]) -> (Option<i32>, String) {
    let file = dir.join("flight.toml");
    fs::write(&file, text).expect("write");
    let out = landing().args(args).arg(&file).output().expect("runs");
    let err = String::from_utf8_lossy(&out.stderr).replace(&format!("{}/", dir.display()), "");
    (out.status.code(), err.trim_end().to_string())
}

/// Refused (exit 2) with one line, at most [`MESSAGE_MAX_CHARS`], that
/// holds every one of `needles`.
fn refused(dir: &Path, text: &str, args: &[&str], needles: &[&str]) -> String {
    let (code, err) = run(dir, text, args);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.chars().count() <= MESSAGE_MAX_CHARS,
        "{} characters: {err}",
        err.chars().count()
    );
    for n in needles {
        assert!(err.contains(n), "no {n:?} in: {err}");
    }
    err
}

/// Item 8: the sweep's long or misnamed messages, each at most 300
/// characters and naming the key at fault.
#[test]
fn problem_messages_are_short_and_name_the_key() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let h = "angular_momentum_kg_m2_s";
    let cases: Vec<(String, &[&str], Vec<&str>)> = vec![
        (
            with(FLIGHT, h, "1000"),
            &["body"],
            vec!["key `takeoff.angular_momentum_kg_m2_s` = 1000"],
        ),
        (
            with(FLIGHT, h, "[60, 298.999]"),
            &["body"],
            vec!["key `takeoff.angular_momentum_kg_m2_s` = [60, 298.999]"],
        ),
        (
            format!("{FLIGHT}\n[uncertainty]\nicm_kg_m2 = 0.1\n"),
            &["body"],
            vec![
                "key `uncertainty.icm_kg_m2` = 0.1",
                "uncertainty.{takeoff_vx_m_s",
            ],
        ),
        (
            with(FLIGHT, "touchdown_shapes", "[\"tuck\", \"layout\"]"),
            &["body"],
            vec![
                "key `strategy.touchdown_shapes` = [\"tuck\", \"layout\"]",
                "monotone",
            ],
        ),
        (
            with(DOUBLE, h, "1000"),
            &["window", "--omega-steps", "1"],
            vec!["key `dismount.angular_momentum_kg_m2_s` = 1000"],
        ),
        (
            with(DOUBLE, h, "1000")
                .replace(h, "angular_momentum_range_kg_m2_s")
                .replace("= 1000", "= [1, 1000]"),
            &["window", "--omega-steps", "1"],
            vec!["key `dismount.angular_momentum_range_kg_m2_s` = [1, 1000]"],
        ),
    ];
    for (text, args, needles) in &cases {
        refused(d, text, args, needles);
    }
    // No touchdown line given: the default line (flight shape → landing
    // shape, tuck → layout, not monotone in Icm) is refused naming the
    // missing key, not technique.landing_shape with a value it never had.
    let no_line: String = FLIGHT
        .lines()
        .filter(|l| !l.starts_with("touchdown_shapes") && !l.starts_with("[strategy]"))
        .map(|l| format!("{l}\n"))
        .collect();
    let err = refused(
        d,
        &no_line,
        &["body"],
        &[
            "missing key `strategy.touchdown_shapes`",
            "`tuck` (technique.flight_shape)",
        ],
    );
    assert!(!err.contains("key `technique.landing_shape`"), "{err}");
}

/// The numbers of `[lo, hi]` after `after` in `message`.
fn range_after(message: &str, after: &str) -> [String; 2] {
    let rest = &message[message.find(after).expect(after) + after.len()..];
    let inner = &rest[..rest.find(']').expect("]")];
    let mut parts = inner.split(", ").map(str::to_string);
    [parts.next().expect("lo"), parts.next().expect("hi")]
}

/// One unit of the sixth significant figure of `x` (how the bounds are
/// rounded).
fn unit6(x: f64) -> f64 {
    10f64.powi(x.abs().log10().floor() as i32 - 5)
}

/// Item 9: the |H| bounds a refusal shows load, both signs, single values
/// and a range; one unit of their sixth figure beyond is refused. (The
/// flight example refused 13.6677 and 182.908, the bounds it showed.)
#[test]
fn angular_momentum_bounds_shown_load() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let h = "angular_momentum_kg_m2_s";
    for (base, args) in [
        (FLIGHT, &["body"][..]),
        (DOUBLE, &["window", "--omega-steps", "1"][..]),
    ] {
        let err = refused(d, &with(base, h, "1000"), args, &["|H| in ["]);
        let [lo, hi] = range_after(&err, "|H| in [");
        let (l, u): (f64, f64) = (lo.parse().expect("lo"), hi.parse().expect("hi"));
        for ok in [lo.clone(), hi.clone(), format!("-{lo}"), format!("-{hi}")] {
            let (code, err) = run(d, &with(base, h, &ok), args);
            assert_eq!(code, Some(0), "H = {ok}: {err}");
        }
        if base == FLIGHT {
            let (code, err) = run(d, &with(base, h, &format!("[{lo}, {hi}]")), args);
            assert_eq!(code, Some(0), "H = [{lo}, {hi}]: {err}");
        }
        for bad in [l - unit6(l), u + unit6(u)] {
            let (code, err) = run(d, &with(base, h, &format!("{bad}")), args);
            assert_eq!(code, Some(2), "H = {bad}: {err}");
        }
    }
}

/// Item 9: the longest impact a refusal shows (`at most X s`) loads. With
/// H = 203 kg m²/s the fastest touchdown rotation is 203 / 6.63 rad/s and
/// the bound 2 × 1 rad / that = 0.06532019… s, which rounded to six figures
/// (0.0653202, what the old message showed) is refused.
#[test]
fn impact_duration_bound_shown_loads() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let args = &["window", "--omega-steps", "1"];
    let base = with(DOUBLE, "angular_momentum_kg_m2_s", "203");
    let err = refused(
        d,
        &with(&base, "impact_duration_s", "0.09"),
        args,
        &["at most "],
    );
    let rest = &err[err.find("at most ").expect("at most") + 8..];
    let most = &rest[..rest.find(' ').expect("space")];
    let (code, err) = run(d, &with(&base, "impact_duration_s", most), args);
    assert_eq!(code, Some(0), "impact_duration_s = {most}: {err}");
}

/// Item 10: clap's refusals are one line of ours (`landing: error: `, exit
/// 2), without the usage block; help and version still print and exit 0.
#[test]
fn command_line_refusals_are_one_line() {
    for args in [
        &["flight", "--format", "xyz"][..],
        &["flight", "--bogus"],
        &["nope"],
        &["window", "--omega-steps", "-3"],
        &["plan", "--samples", "abc"],
        &["report"],
    ] {
        let err = stderr_with(landing().args(args), 2);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("landing: error: "), "{args:?}: {err}");
        assert!(!err.contains("Usage:"), "{args:?}: {err}");
        assert!(err.chars().count() <= MESSAGE_MAX_CHARS, "{args:?}: {err}");
    }
    landing().arg("--help").assert().success();
    landing().arg("--version").assert().success();
    landing().args(["flight", "--help"]).assert().success();
}

/// Item 7: a user's long text comes back cut at 80 characters: a 400-digit
/// `--open-s` (read as ∞), a 500 kB line of a Yeadon file, a 100 kB
/// `body.measurements` path.
#[test]
fn long_echoes_are_capped() {
    let digits = "1".repeat(400);
    let cut = format!("{}…", "1".repeat(80));
    let err = stderr_with(landing().args(["flight", "--open-s", &digits]), 2);
    assert!(
        err.contains(&cut) && !err.contains(&format!("{cut}1")),
        "{err}"
    );
    assert!(err.chars().count() <= MESSAGE_MAX_CHARS, "{err}");
    let err = stderr_with(landing().args(["plan", "--samples", &digits]), 2);
    assert!(err.contains(&cut), "{err}");
    assert!(err.chars().count() <= MESSAGE_MAX_CHARS, "{err}");

    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let line = "x".repeat(500_000);
    fs::write(
        d.join("g.txt"),
        YEADON_FILE.replace("Ls1L: 12.0", &format!("Ls1L: 12.0\n{line}")),
    )
    .expect("write");
    let problem = YEADON.replace("\"gymnast-f160.txt\"", "\"g.txt\"");
    let (code, err) = run(d, &problem, &["body"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains(&format!("{}…", "x".repeat(80))), "{err}");
    assert!(err.chars().count() <= MESSAGE_MAX_CHARS, "{err}");

    let path = "a/".repeat(50_000);
    let problem = YEADON.replace("\"gymnast-f160.txt\"", &format!("\"{path}\""));
    let (code, err) = run(d, &problem, &["body"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.chars().count() <= 500,
        "{} characters",
        err.chars().count()
    );
}

/// Item 9 at its depth: every range a refusal shows through
/// `Limit::describe` is rounded inward, so its ends load. A moment of
/// inertia range derived from the mass, `mass_kg × k²` with k in
/// [0.05, 1] m, is 0.05² × 72.5229 = 0.18130725 kg m² at its low end: it
/// was shown rounded to nearest as 0.181307, which was then refused.
#[test]
fn a_derived_range_shown_loads() {
    let dir = tempfile::tempdir().expect("temp dir");
    let d = dir.path();
    let single = fs::read_to_string("problems/paper-single.toml").expect("committed");
    let base = with(&single, "mass_kg", "72.5229");
    let at = |icm: &str| {
        let text = with(&base, "inertia_min_kg_m2", icm);
        // Icm up to 5 kg m² and H = 6 kg m²/s: ω0 in [1.2, 33] rad/s,
        // inside the model's [1, 40] rad/s.
        let text = with(&text, "inertia_max_kg_m2", "5");
        let text = with(&text, "angular_momentum_kg_m2_s", "6");
        with(
            &text,
            "radius_curve",
            &format!("[[{icm}, 0.68], [5, 0.88]]"),
        )
    };
    let err = refused(
        d,
        &at("0.1"),
        &["window"],
        &["gymnast.inertia_min_kg_m2", "that is in ["],
    );
    let shown = err
        .split("that is in [")
        .nth(1)
        .and_then(|r| r.split(',').next())
        .expect("the range's lower end");
    assert_eq!(shown, "0.181308", "{err}");
    let (code, err) = run(d, &at(shown), &["window", "--omega-steps", "2"]);
    assert_eq!(code, Some(0), "{err}");
}

/// Item 8 with the longest shape names allowed (40 characters): the
/// touchdown-line refusals name the shapes only while their names are
/// short, so each stays one line of at most 300 characters — a default line
/// that is not monotone (no `strategy.touchdown_shapes`), the same line
/// given, and a landing shape off the line. Before, 362, 385 and 339
/// characters (the review of issue 23).
#[test]
fn line_refusals_with_long_shape_names_are_short() {
    let dir = tempfile::tempdir().expect("temp dir");
    let d = dir.path();
    let (t, y) = ("T".repeat(40), "Y".repeat(40));
    let long = FLIGHT
        .replace("tuck = {", &format!("{t} = {{"))
        .replace("layout = {", &format!("{y} = {{"))
        .replace(
            "flight_shape = \"tuck\"",
            &format!("flight_shape = \"{t}\""),
        )
        .replace(
            "landing_shape = \"layout\"",
            &format!("landing_shape = \"{y}\""),
        );
    let given = format!("touchdown_shapes = [\"{t}\", \"{y}\"]");
    let missing = long
        .lines()
        .filter(|l| !l.starts_with("touchdown_shapes"))
        .collect::<Vec<_>>()
        .join("\n");
    refused(
        d,
        &missing,
        &["flight"],
        &["strategy.touchdown_shapes", "monotone"],
    );
    let tuck_line = crate::common::with_line(&long, "touchdown_shapes", &given);
    refused(
        d,
        &tuck_line,
        &["flight"],
        &["strategy.touchdown_shapes", "monotone"],
    );
    let off = crate::common::with_line(
        &long,
        "touchdown_shapes",
        &format!("touchdown_shapes = [\"pike\", \"{y}\"]"),
    );
    let off = crate::common::with_line(&off, "landing_shape", "landing_shape = \"arms_up\"");
    refused(
        d,
        &off,
        &["flight"],
        &["technique.landing_shape", "rad off it"],
    );
}
