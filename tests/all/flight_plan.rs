//! The flight-coupled planner (issue 9): `plan` on a problem with a flight,
//! every Monte Carlo sample flown. The problems are built in code from the
//! built-in `paper-gymnast` (de Leva female, 1.71 m, 72.5227 kg: Sheets &
//! Hubbard 2007, Table 1) with the numbers of `problems/flight/*.toml`
//! (the same as `tests/all/flight.rs`), since the reader of `[takeoff]`
//! comes with another branch.

use landing::body::Shape;
use landing::flight::{
    Fall, Flight, FlightLanding, LandingSettings, RotationError, Takeoff, Verdict,
};
use landing::plan::failure::{fall_direction, FailureSplit};
use landing::plan::flight::{plan_flight, plan_flight_mirror_image, FlightPlan, FlightPlanError};
use landing::plan::{Objective, PlanSettings, Samples};
use landing::problem::{FlightUncertainty, LandingShape, ProblemFlight};
use landing::Problem;

/// `paper-gymnast` with the example shapes (its tuck is 2.3/2.3/0.3; the
/// examples' 2.4/2.4/0.4) and a flight.
fn with_flight(flight: ProblemFlight) -> Problem {
    let mut p = Problem::builtin("paper-gymnast").expect("built in");
    let body = p.body.as_mut().expect("paper-gymnast has a body");
    for s in &mut body.shapes {
        if s.name == "tuck" {
            s.shape = Shape::new(2.4, 2.4, 0.4);
        }
    }
    p.flight = Some(flight);
    p
}

/// `problems/flight/floor-double-back-tuck.toml`, with `open_s` free in
/// `open_range` (`None`: the file's fixed 0.62 s).
fn floor_double_back_tuck(open_range: Option<[f64; 2]>) -> Problem {
    with_flight(ProblemFlight {
        takeoff: Takeoff {
            cm_height_m: 1.05,
            vx_m_s: 0.6,
            vy_m_s: 4.6,
            angular_momentum_kg_m2_s: 73.3,
            trunk_angle_rad: 0.345,
            somersaults: 2,
        },
        angular_momentum_range_kg_m2_s: None,
        takeoff_shape: "arms_up".to_string(),
        flight_shape: "tuck".to_string(),
        tuck_duration_s: 0.15,
        opening_duration_s: 0.15,
        landing: LandingShape::Named("layout".to_string()),
        open_s: open_range.map_or(0.62, |[a, b]| 0.5 * (a + b)),
        open_range_s: open_range,
        uncertainty: FlightUncertainty::default(),
    })
}

/// `problems/flight/floor-front-tuck.toml` (H < 0), `open_s` free.
fn floor_front_tuck(open_range: Option<[f64; 2]>) -> Problem {
    with_flight(ProblemFlight {
        takeoff: Takeoff {
            cm_height_m: 1.0,
            vx_m_s: 2.5,
            vy_m_s: 3.6,
            angular_momentum_kg_m2_s: -49.9,
            trunk_angle_rad: -0.317,
            somersaults: 1,
        },
        angular_momentum_range_kg_m2_s: None,
        takeoff_shape: "arms_up".to_string(),
        flight_shape: "tuck".to_string(),
        tuck_duration_s: 0.15,
        opening_duration_s: 0.15,
        landing: LandingShape::Named("layout".to_string()),
        open_s: open_range.map_or(0.40, |[a, b]| 0.5 * (a + b)),
        open_range_s: open_range,
        uncertainty: FlightUncertainty::default(),
    })
}

fn settings(samples: usize, seed: u64) -> PlanSettings {
    let mut s = PlanSettings::new(landing::BalanceRule::Capture);
    s.samples = samples;
    s.seed = seed;
    s
}

fn plan(p: &Problem, samples: usize, seed: u64) -> FlightPlan {
    plan_flight(p, &settings(samples, seed)).expect("a flight problem")
}

/// Every count of a split adds up to the samples, both ways.
fn assert_split_sums(f: &FailureSplit, n: u64) {
    assert_eq!(f.samples, n);
    assert_eq!(
        f.stuck + f.falls_forward + f.falls_backward + f.no_landing + f.unclassified,
        n,
        "{f:?}"
    );
    assert_eq!(
        f.stuck + f.under_rotated + f.over_rotated + f.rotation_unknown,
        n,
        "{f:?}"
    );
    let reasons: u64 = f.no_landing_reasons.iter().map(|r| r.count).sum();
    assert_eq!(reasons, f.no_landing);
}

/// Same seed, same plan (every field, bit for bit); another seed moves
/// the stick probability.
#[test]
fn same_seed_same_plan() {
    let p = floor_double_back_tuck(Some([0.5, 0.75]));
    let a = plan(&p, 4000, 7);
    let b = plan(&p, 4000, 7);
    assert_eq!(a, b);
    let c = plan(&p, 4000, 8);
    assert_ne!(
        a.targets[0].failure_split, c.targets[0].failure_split,
        "another seed, other draws"
    );
}

/// The stick target's count equals an independent recount: each sample
/// perturbed by the documented formula (src/plan/flight/model.rs, module docs)
/// and flown with the public flight API. Exact (integer counts, the same
/// floating-point expressions).
#[test]
fn stick_probability_equals_an_independent_recount() {
    let p = floor_double_back_tuck(Some([0.5, 0.75]));
    let n = 20_000;
    let pl = plan(&p, n, 3);
    let t = &pl.targets[0];
    assert_eq!(t.optimises, Some(Objective::StickProbability));
    let f = p.flight_at(t.s).expect("flight").expect("valid");
    let pf = p.flight.as_ref().expect("flight");
    let sig = pf.uncertainty.sigmas();
    let set = p.landing_settings();
    let base = Takeoff {
        angular_momentum_kg_m2_s: t.angular_momentum_kg_m2_s,
        ..pf.takeoff
    };
    let samples = Samples::new(3, n);
    let mut stuck = 0u64;
    let (mut fwd, mut bwd, mut none) = (0u64, 0u64, 0u64);
    for u in samples.draws(0..n) {
        let d = base.angular_momentum_kg_m2_s.signum();
        let to = Takeoff {
            vx_m_s: base.vx_m_s + d * (sig[0] * u[0]),
            vy_m_s: base.vy_m_s + sig[1] * u[1],
            angular_momentum_kg_m2_s: base.angular_momentum_kg_m2_s * (1.0 + sig[2] * u[2]),
            trunk_angle_rad: base.trunk_angle_rad + d * (sig[3] * u[3]),
            ..base
        };
        let fl = f.fly_and_land_unchecked(&to, t.open_s + sig[4] * u[4], &set);
        match fl.verdict {
            Verdict::Stuck => stuck += 1,
            Verdict::FallsForward => fwd += 1,
            Verdict::FallsBackward => bwd += 1,
            Verdict::NoLanding(_) => none += 1,
        }
    }
    let s = &t.failure_split;
    assert_eq!(s.stuck, stuck);
    assert_eq!(t.stick_probability, stuck as f64 / n as f64);
    assert_eq!(
        (s.falls_forward, s.falls_backward, s.no_landing),
        (fwd, bwd, none)
    );
    assert_split_sums(s, n as u64);
    assert!(t.stick_probability > 0.0);
    let [lo, hi] = t.stick_probability_ci95;
    assert!(lo < t.stick_probability && t.stick_probability < hi);
}

/// Every target's `open_s` lies in its opening window (the interval
/// reported, which is one of the window's), inside the `open_s` range; the
/// nominal flight at it sticks.
#[test]
fn targets_open_inside_their_opening_window() {
    let p = floor_double_back_tuck(Some([0.5, 0.75]));
    let pl = plan(&p, 4000, 1);
    assert!(!pl.targets.is_empty());
    for t in &pl.targets {
        let iv = t.opening_interval.expect("in a window");
        assert!(
            iv.open_min_s <= t.open_s && t.open_s <= iv.open_max_s,
            "{t:?}"
        );
        assert!(t.opening_window.contains(&iv));
        assert!((0.5..=0.75).contains(&t.open_s));
        assert_eq!(t.verdict, Verdict::Stuck);
        assert!(t.margin_j.expect("a landing") > 0.0);
        let m = t.opening_margin_s.expect("margin");
        assert!(m >= 0.0 && m <= 0.5 * iv.width_s);
    }
    // The example's window (README: 0.61334–0.62632 s, 13.0 ms) at its H.
    let iv = pl.targets[0].opening_interval.expect("window");
    assert!((iv.open_min_s - 0.61334).abs() < 1e-5, "{iv:?}");
    assert!((iv.open_max_s - 0.62632).abs() < 1e-5, "{iv:?}");
    // The stick target sticks at least as often as every other target
    // and the baseline (it is chosen among them on the same samples).
    let best = pl.targets[0].stick_probability;
    for t in pl.targets.iter().chain([&pl.baseline]) {
        assert!(t.stick_probability <= best, "{t:?}");
    }
}

/// An `open_s` range that misses the opening window gives no target and
/// a baseline that never sticks — an outcome, not an error.
#[test]
fn open_range_missing_the_window_gives_no_target() {
    let p = floor_double_back_tuck(Some([0.30, 0.45]));
    let pl = plan(&p, 2000, 1);
    assert!(pl.targets.is_empty(), "{:?}", pl.targets);
    assert_eq!(pl.baseline.stick_probability, 0.0);
    assert!(pl.baseline.opening_interval.is_none());
    assert_split_sums(&pl.baseline.failure_split, 2000);
    // Opening 0.2 s early: touchdown far under-rotated.
    assert!(pl.baseline.failure_split.under_rotated > 1900);
    let table = landing::output::flight_plan_table(&pl);
    assert!(table.contains("no target"), "{table}");
}

/// Failure split of a flight plan: counts add up; opening early
/// (under-rotation in a backward somersault: the body opens, slows and
/// lands short) fails forward, opening late backward. The opening window
/// is 0.6133–0.6263 s; 0.600 and 0.640 s lie 13 ms outside it, about one
/// opening-time standard deviation (10 ms) with the take-off's spread on
/// top, so most samples fail, and fail on that side (by more than 2 to 1;
/// at the window centre the two sides are within a factor 2).
#[test]
fn flight_failure_split_follows_the_opening_time() {
    let early = floor_double_back_tuck(Some([0.600, 0.600]));
    let late = floor_double_back_tuck(Some([0.640, 0.640]));
    let (pe, pl) = (plan(&early, 4000, 1), plan(&late, 4000, 1));
    let (fe, fl) = (&pe.baseline.failure_split, &pl.baseline.failure_split);
    assert_split_sums(fe, 4000);
    assert_split_sums(fl, 4000);
    assert_eq!(fe.forward_fall_is, RotationError::UnderRotated);
    assert!(
        fe.falls_forward > 2 * fe.falls_backward,
        "early opening: {fe:?}"
    );
    assert!(fe.under_rotated > fe.over_rotated);
    assert!(
        fl.falls_backward > 2 * fl.falls_forward,
        "late opening: {fl:?}"
    );
    assert!(fl.over_rotated > fl.under_rotated);
}

/// The mirror property in the plan: the floor front tuck (H < 0) plans as
/// the mirror image of its backward mirror problem (mirror-image gymnast,
/// toe and heel swapped, vx, H and trunk angle negated), the draws
/// mirrored too: the same opening times, the touchdown mirrored to 1e-9,
/// the same stick count, forward and backward falls swapped, the same
/// under- and over-rotation.
#[test]
fn forward_somersault_plan_is_the_mirror_of_the_backward_one() {
    let p = floor_front_tuck(Some([0.3, 0.5]));
    let s = settings(4000, 5);
    let a = plan_flight(&p, &s).expect("flight");
    let b = plan_flight_mirror_image(&p, &s).expect("flight");
    assert!(!a.targets.is_empty());
    assert_eq!(a.targets.len(), b.targets.len());
    for (x, y) in a
        .targets
        .iter()
        .chain([&a.baseline])
        .zip(b.targets.iter().chain([&b.baseline]))
    {
        assert_eq!(x.open_s, y.open_s);
        assert_eq!(x.angular_momentum_kg_m2_s, -y.angular_momentum_kg_m2_s);
        let (tx, ty) = (x.touchdown.expect("lands"), y.touchdown.expect("lands"));
        assert!((tx.theta0_rad + ty.theta0_rad).abs() < 1e-9);
        assert!((tx.omega0_rad_s + ty.omega0_rad_s).abs() < 1e-9);
        assert!((tx.vx0_m_s + ty.vx0_m_s).abs() < 1e-9);
        assert_eq!(x.opening_window.len(), y.opening_window.len());
        for (i, j) in x.opening_window.iter().zip(&y.opening_window) {
            assert!((i.open_min_s - j.open_min_s).abs() < 1e-9);
            assert!((i.open_max_s - j.open_max_s).abs() < 1e-9);
        }
        let (fx, fy) = (&x.failure_split, &y.failure_split);
        assert_eq!(fx.stuck, fy.stuck);
        assert_eq!(x.stick_probability, y.stick_probability);
        assert_eq!(fx.falls_forward, fy.falls_backward);
        assert_eq!(fx.falls_backward, fy.falls_forward);
        assert_eq!(fx.under_rotated, fy.under_rotated);
        assert_eq!(fx.over_rotated, fy.over_rotated);
        assert_eq!(fx.forward_fall_is, RotationError::OverRotated);
        assert_eq!(fy.forward_fall_is, RotationError::UnderRotated);
    }
    // Forward somersault: θ0 > 0 at touchdown (leaning back).
    assert!(a.targets[0].touchdown.expect("lands").theta0_rad > 0.0);
}

/// The robust-radius objective is refused for a flight problem, with the
/// file and the flag named; a problem without a flight is not a flight
/// problem.
#[test]
fn flight_plan_refuses_what_it_cannot_do() {
    let p = floor_double_back_tuck(None);
    let mut s = settings(1000, 1);
    s.objective = Objective::RobustRadius;
    let e = plan_flight(&p, &s).expect_err("refused");
    assert!(matches!(e, FlightPlanError::Objective { .. }));
    let msg = e.to_string();
    assert!(
        msg.contains("paper-gymnast") && msg.contains("--objective"),
        "{msg}"
    );
    let plain = Problem::builtin("paper-double").expect("built in");
    assert!(matches!(
        plan_flight(&plain, &settings(1000, 1)),
        Err(FlightPlanError::NotAFlightProblem { .. })
    ));
}

/// Margin and time objectives: their targets are the window centre of the
/// widest clipped interval, ranked first when chosen.
#[test]
fn margin_and_time_objectives() {
    let p = floor_double_back_tuck(Some([0.5, 0.75]));
    let mut s = settings(2000, 1);
    s.objective = Objective::Margin;
    let pl = plan_flight(&p, &s).expect("flight");
    let t = &pl.targets[0];
    assert_eq!(t.optimises, Some(Objective::Margin));
    let iv = t.opening_interval.expect("window");
    assert!((t.open_s - iv.centre_s()).abs() < 1e-12);
    assert!((t.opening_margin_s.expect("margin") - 0.5 * iv.width_s).abs() < 1e-12);
    s.objective = Objective::TimeInWindow;
    let pl = plan_flight(&p, &s).expect("flight");
    assert_eq!(pl.targets[0].optimises, Some(Objective::TimeInWindow));
}

/// The failure split classifies a landing after a flight as `Flight::land`
/// does: on landings that fall both ways, `fall_direction` on a balance
/// body built here from the touchdown state (mass, Icm, r, foot, g) and
/// the post-impact state gives `Flight::land`'s fall — the two paths build
/// the body and read the impact independently.
#[test]
fn fall_direction_is_the_flight_librarys() {
    let p = floor_double_back_tuck(None);
    let f: Flight = p.flight_at(None).expect("flight").expect("valid");
    let pf = p.flight.as_ref().expect("flight");
    let body = f.body();
    let mut seen = [false; 2];
    for rule in [landing::BalanceRule::Capture, landing::BalanceRule::Paper] {
        let set = LandingSettings {
            rule,
            ..p.landing_settings()
        };
        for k in 0..=60 {
            let open = 0.595 + 0.001 * f64::from(k);
            let fl: FlightLanding = f.fly_and_land_unchecked(&pf.takeoff, open, &set);
            let (Some(l), Some(td)) = (fl.landing, fl.arrival.touchdown()) else {
                continue;
            };
            let Some(fall) = l.fall else { continue };
            let b = landing::balance::BalanceBody::new(
                body.mass_kg(),
                td.icm_kg_m2,
                td.r_m,
                set.toe_m,
                set.heel_m,
                f.gravity_m_s2(),
            );
            assert_eq!(
                fall_direction(&b, rule, l.theta_i_rad, l.omega_i_rad_s),
                fall,
                "open {open}, {rule:?}"
            );
            seen[usize::from(fall == Fall::Backward)] = true;
        }
    }
    assert_eq!(seen, [true, true], "both directions met");
}

/// `landing plan` on a flight problem file: table, JSON (`"kind":
/// "flight"`, the failure split) and CSV (one row per target and the
/// baseline, counts adding up); the same seed gives the same bytes; the
/// robust objective and a CSV mixing flight and landing problems exit 2
/// naming the flag.
#[test]
fn plan_command_on_a_flight_problem() {
    use crate::common::{landing, stderr_with, stdout_ok};
    let file = "problems/flight/beam-back-tuck.toml";
    let table = String::from_utf8(stdout_ok(landing().args([
        "plan",
        file,
        "--samples",
        "2000",
    ])))
    .expect("utf-8");
    for needle in [
        "flight plan",
        "opening interval s",
        "failure split",
        "backward somersault: falling forward = under-rotated",
        "recommended: open at",
    ] {
        assert!(table.contains(needle), "{needle}: {table}");
    }
    let json = stdout_ok(landing().args(["plan", file, "--samples", "2000", "--format", "json"]));
    let again = stdout_ok(landing().args(["plan", file, "--samples", "2000", "--format", "json"]));
    assert_eq!(json, again, "same seed, same bytes");
    let v: serde_json::Value = serde_json::from_slice(&json).expect("json");
    assert_eq!(v["kind"], "flight");
    let t = &v["targets"][0];
    let f = &t["failure_split"];
    let n = f["samples"].as_u64().expect("samples");
    assert_eq!(n, 2000);
    let sum: u64 = [
        "stuck",
        "falls_forward",
        "falls_backward",
        "no_landing",
        "unclassified",
    ]
    .iter()
    .map(|k| f[*k].as_u64().expect("count"))
    .sum();
    assert_eq!(sum, n);
    let open = t["open_s"].as_f64().expect("open_s");
    let iv = &t["opening_interval"];
    assert!(iv["open_min_s"].as_f64().expect("min") <= open);
    assert!(open <= iv["open_max_s"].as_f64().expect("max"));
    assert!(t["touchdown"]["theta0_rad"].is_number());

    let csv = String::from_utf8(stdout_ok(landing().args([
        "plan",
        file,
        "--samples",
        "2000",
        "--format",
        "csv",
    ])))
    .expect("utf-8");
    let mut rows = csv.lines();
    let header: Vec<&str> = rows.next().expect("header").split(',').collect();
    assert_eq!(header[..3], ["problem", "rank", "optimises"]);
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let rows: Vec<Vec<String>> = rows
        .map(|r| r.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), 4, "three targets and the baseline: {csv}");
    assert_eq!(rows[3][col("rank")], "base");
    for r in &rows {
        let c = |k: &str| r[col(k)].parse::<u64>().expect(k);
        assert_eq!(
            c("stuck")
                + c("falls_forward")
                + c("falls_backward")
                + c("no_landing")
                + c("unclassified"),
            2000
        );
    }

    let dir = tempfile::tempdir().expect("tempdir");
    let svg = dir.path().join("posture.svg");
    stdout_ok(
        landing()
            .args(["plan", file, "--samples", "1000", "--svg"])
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(
        text.starts_with("<svg") && text.contains("open at"),
        "{text}"
    );

    let e = stderr_with(landing().args(["plan", file, "--objective", "robust"]), 2);
    assert!(e.contains("--objective") && e.contains(file), "{e}");
    let e = stderr_with(
        landing().args(["plan", file, "paper-single", "--format", "csv"]),
        2,
    );
    assert!(e.contains("--format"), "{e}");
}

/// The examples of `problems/flight/` read from their files plan with a
/// target whose `open_s` lies in the window the file's comment gives (the
/// `open_s` ranges are centred on the old nominal values), and the floor
/// front tuck is a forward somersault (falling backward is its
/// under-rotation).
#[test]
fn example_files_plan() {
    for (name, lo, hi) in [
        ("floor-double-back-tuck", 0.6133, 0.6263),
        ("bar-double-layout", 0.6805, 0.7171),
        ("beam-back-tuck", 0.3887, 0.4109),
        ("floor-front-tuck", 0.3890, 0.4110),
    ] {
        let p = Problem::load(&format!("problems/flight/{name}.toml")).expect("example");
        let pl = plan(&p, 2000, 1);
        let t = &pl.targets[0];
        // Window edges to the 4 decimals of the file's comment.
        let iv = t.opening_interval.expect("in a window");
        assert!((iv.open_min_s - lo).abs() < 1e-4, "{name}: {iv:?}");
        assert!((iv.open_max_s - hi).abs() < 1e-4, "{name}: {iv:?}");
        assert!(lo <= t.open_s && t.open_s <= hi);
        assert_split_sums(&t.failure_split, 2000);
        let forward = name == "floor-front-tuck";
        assert_eq!(
            t.failure_split.forward_fall_is,
            if forward {
                RotationError::OverRotated
            } else {
                RotationError::UnderRotated
            }
        );
    }
}

/// With the touchdown-line point `s` and `H` free too (the floor double
/// back tuck with `landing_s = [0, 1]` and `H` in [66, 80] kg m²/s), the
/// target lies inside every range and opens inside its window there; it
/// sticks at least as often as the problem's own technique (evaluated on
/// the same samples; here outside its window, 2 %) and gains on the fixed
/// plan's 17.8 % (README) by choosing a lower `H`.
#[test]
fn landing_shape_and_angular_momentum_are_searched() {
    let text = std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml")
        .expect("example")
        .replace("landing_shape = \"layout\"", "landing_s = [0.0, 1.0]")
        .replace(
            "angular_momentum_kg_m2_s = 73.3",
            "angular_momentum_kg_m2_s = [66.0, 80.0]",
        );
    let p = Problem::from_toml_str(&text, "free.toml").expect("valid");
    let pl = plan(&p, 4000, 1);
    assert_eq!(pl.s_range, Some([0.0, 1.0]));
    assert_eq!(pl.angular_momentum_range_kg_m2_s, [66.0, 80.0]);
    let t = &pl.targets[0];
    let s = t.s.expect("a point of the line");
    assert!((0.0..=1.0).contains(&s));
    assert!((66.0..=80.0).contains(&t.angular_momentum_kg_m2_s));
    let iv = t.opening_interval.expect("in a window");
    assert!(iv.open_min_s <= t.open_s && t.open_s <= iv.open_max_s);
    assert!((0.57..=0.67).contains(&t.open_s));
    assert!(t.stick_probability >= pl.baseline.stick_probability);
    assert!(t.stick_probability > 0.19, "{}", t.stick_probability);
    // The landing shape reported is the line's shape at s.
    let body = p.body.as_ref().expect("body");
    assert_eq!(t.landing_shape, body.shape_at(s));
}

/// Issue 7 (its last list) and the sweep of 2026-12-18: `--objective
/// robust` with a flight problem was bad usage to `plan` (exit 2) but a
/// failed strategy to `compare` (exit 1, after planning the others). Every
/// problem's objective is now checked before any work: `compare` exits 2
/// with the flight problem's message and prints nothing (the part that
/// failed); `plan` with the flight problem after a touchdown problem did so
/// already (it prints only after every plan) and is checked to stay so.
#[test]
fn robust_with_a_flight_problem_is_refused_before_any_work() {
    use crate::common::landing;
    let file = "problems/flight/beam-back-tuck.toml";
    for command in ["compare", "plan"] {
        let run = landing()
            .args([
                command,
                "paper-double",
                file,
                "--objective",
                "robust",
                "--samples",
                "100",
            ])
            .assert()
            .code(2)
            .stdout("");
        let err = String::from_utf8_lossy(&run.get_output().stderr).into_owned();
        assert!(
            err.contains(file) && err.contains("flag --objective = robust"),
            "{command}: {err}"
        );
    }
}

/// The sweep of 2026-12-18: with every flight standard deviation 0 every
/// sample of an in-window opening sticks, and the stick target was the
/// first candidate evaluated, on the opening window's edge (margin 0 s,
/// "0.0 ms early or late still sticks"). Ties in sticks are now broken by
/// the opening margin, as the ranking does: the stick target sticks as
/// often as the margin target and its margin is the margin target's.
#[test]
fn a_tie_in_sticks_goes_to_the_larger_opening_margin() {
    use landing::plan::flight::plan_flight;
    use landing::plan::{Objective, PlanSettings};
    let text =
        std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml").expect("committed");
    let text = format!(
        "{text}\n[uncertainty]\ntakeoff_vx_m_s = 0\ntakeoff_vy_m_s = 0\n\
         takeoff_trunk_angle_rad = 0\nopen_timing_s = 0\nangular_momentum_rel = 0\n"
    );
    let problem = landing::Problem::from_toml_str(&text, "still.toml").expect("valid");
    let mut settings = PlanSettings::new(problem.model.balance_rule);
    settings.samples = 200;
    let plan = plan_flight(&problem, &settings).expect("a flight plan");
    let of = |o: Objective| {
        plan.targets
            .iter()
            .find(|t| t.optimises == Some(o))
            .expect("each objective has a target")
    };
    let (stick, margin) = (of(Objective::StickProbability), of(Objective::Margin));
    assert_eq!(stick.stick_probability, 1.0);
    assert_eq!(margin.stick_probability, 1.0);
    let (a, b) = (
        stick.opening_margin_s.expect("in a window"),
        margin.opening_margin_s.expect("in a window"),
    );
    assert!(
        a > 0.0 && a >= b - 1e-12,
        "stick target margin {a} s, margin target {b} s"
    );
}

/// The floor double back with `H` a range, written out: `flight` there
/// finds no opening in `open_s` [0.57, 0.67] at H = 70 nor at 77.5 (ran
/// 2026-12-21), and the problem's own H = 73.3 was designed to open in the
/// middle of that range (its comment: window 0.6133–0.6263 s).
fn floor_double_back_ranged(h: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    use crate::common::edited;
    let text =
        std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml").expect("committed");
    let text = edited(
        &text,
        &[(
            "angular_momentum_kg_m2_s = 73.3",
            &format!("angular_momentum_kg_m2_s = {h}"),
        )],
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("ranged.toml");
    std::fs::write(&file, text).expect("write");
    (dir, file)
}

/// The stick target of the flight plan of the problem file `file` on 1000
/// samples (the default seed), which must exist.
fn stick_target_on_1000_samples(file: &std::path::Path) -> landing::plan::flight::FlightTarget {
    let problem = Problem::from_file(file).expect("loads");
    let mut settings = PlanSettings::new(problem.model.balance_rule);
    settings.samples = 1000;
    let plan = plan_flight(&problem, &settings).expect("a flight plan");
    plan.targets
        .into_iter()
        .find(|t| t.optimises == Some(Objective::StickProbability))
        .expect("a stick target: the band is found")
}

/// The same sweep: with `H` ranged over [60, 130] the band of H whose
/// openings meet the `open_s` range is about 4 kg m²/s wide, between the
/// grid's 60 and 77.5 (under- and over-rotated there), and the plan said
/// "no target". The band between them is now sought (docs/model.md
/// §11.10, step 1): the stick target lies in it, its opening inside its
/// window interval, and it sticks.
#[test]
fn a_band_of_h_narrower_than_the_grid_is_found() {
    let (_dir, file) = floor_double_back_ranged("[60, 130]");
    let stick = stick_target_on_1000_samples(&file);
    let h = stick.angular_momentum_kg_m2_s;
    assert!(h > 70.0 && h < 77.5, "H {h} outside the band");
    let iv = stick.opening_interval.expect("in a window interval");
    assert!(
        iv.open_min_s <= stick.open_s && stick.open_s <= iv.open_max_s,
        "open {} outside {iv:?}",
        stick.open_s
    );
    assert!(
        (0.57..=0.67).contains(&stick.open_s),
        "open {}",
        stick.open_s
    );
    assert!(stick.stick_probability > 0.0);
}

/// The same for a forward somersault (H < 0, planned as its mirror image):
/// the front tuck with H over [−100, −20] had no target (ran 2026-12-21);
/// no grid point meets `open_s` [0.35, 0.45], so there is no refinement
/// around one and the target must come from the band, which lies between
/// the grid's −60 and −40 around the problem's own −49.9.
#[test]
fn a_band_of_h_is_found_for_a_forward_somersault() {
    use crate::common::edited;
    let text = std::fs::read_to_string("problems/flight/floor-front-tuck.toml").expect("committed");
    let text = edited(
        &text,
        &[(
            "angular_momentum_kg_m2_s = -49.9",
            "angular_momentum_kg_m2_s = [-100, -20]",
        )],
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("front.toml");
    std::fs::write(&file, text).expect("write");
    let stick = stick_target_on_1000_samples(&file);
    let h = stick.angular_momentum_kg_m2_s;
    assert!(h > -60.0 && h < -40.0, "H {h} outside the band");
    let iv = stick.opening_interval.expect("in a window interval");
    assert!(iv.open_min_s <= stick.open_s && stick.open_s <= iv.open_max_s);
    assert!(stick.stick_probability > 0.0);
}

/// With `H` ranged over [60, 70], every point of the search is
/// under-rotated: "no target" says that only the search's points were
/// looked at (not "no opening time sticks"), and which band is not ruled
/// out.
#[test]
fn no_target_with_a_ranged_h_says_what_was_searched() {
    use crate::common::{landing, stdout_ok};
    let (_dir, file) = floor_double_back_ranged("[60, 70]");
    let out = String::from_utf8(stdout_ok(
        landing().arg("plan").arg(&file).args(["--samples", "1000"]),
    ))
    .expect("utf-8");
    assert!(out.contains("no target: "), "{out}");
    assert!(
        out.contains("point of the search")
            && out.contains(
                "other bands (of s, or sticking only at other opening times) are not ruled out"
            )
            && !out.contains("no opening time in it sticks"),
        "{out}"
    );
}
