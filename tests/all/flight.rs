//! The flight phase (issue 9): take-off to touchdown on the segmental body
//! of issue 8, the landing that follows, the opening window and the mirror
//! property. The paper gymnast is de Leva female, 1.71 m, 72.5227 kg
//! (Sheets & Hubbard 2007, Table 1).

use approx::assert_abs_diff_eq;
use landing::balance::BalanceRule;
use landing::body::{Body, Sex, Shape};
use landing::flight::*;
use landing::model::Touchdown;
use landing::Problem;

const G: f64 = 9.81;

fn paper_body() -> Body {
    Body::de_leva(Sex::Female, 72.5227, 1.71).expect("paper gymnast")
}

const ARMS_UP: Shape = Shape::new(0.0, 0.0, 3.1);
const TUCK: Shape = Shape::new(2.4, 2.4, 0.4);
const LAYOUT: Shape = Shape::STRAIGHT;
const PIKE: Shape = Shape::new(1.6, 0.0, 0.3);

/// A tucked flight: arms up at take-off, tuck over 0.15 s, layout over
/// 0.15 s from `open_s` (the issue's example technique).
fn tuck_technique() -> Technique {
    Technique {
        takeoff_shape: ARMS_UP,
        flight_shape: TUCK,
        tuck_duration_s: 0.15,
        landing_shape: LAYOUT,
        opening_duration_s: 0.15,
    }
}

/// The examples of `problems/flight/` (same numbers as the TOML files):
/// flight, take-off and nominal `open_s`.
fn example(name: &str) -> (Flight, Takeoff, f64) {
    let body = paper_body();
    match name {
        "floor-double-back-tuck" => (
            Flight::new(&body, &tuck_technique(), G).expect("valid"),
            Takeoff {
                cm_height_m: 1.05,
                vx_m_s: 0.6,
                vy_m_s: 4.6,
                angular_momentum_kg_m2_s: 73.3,
                trunk_angle_rad: 0.345,
                somersaults: 2,
            },
            0.62,
        ),
        "beam-back-tuck" => (
            Flight::new(&body, &tuck_technique(), G).expect("valid"),
            Takeoff {
                cm_height_m: 1.0,
                vx_m_s: -0.2,
                vy_m_s: 3.6,
                angular_momentum_kg_m2_s: 49.2,
                trunk_angle_rad: 0.201,
                somersaults: 1,
            },
            0.4,
        ),
        "floor-front-tuck" => (
            Flight::new(&body, &tuck_technique(), G).expect("valid"),
            Takeoff {
                cm_height_m: 1.0,
                vx_m_s: 2.5,
                vy_m_s: 3.6,
                angular_momentum_kg_m2_s: -49.9,
                trunk_angle_rad: -0.317,
                somersaults: 1,
            },
            0.4,
        ),
        "bar-double-layout" => (
            Flight::new(
                &body,
                &Technique {
                    takeoff_shape: ARMS_UP,
                    flight_shape: LAYOUT,
                    tuck_duration_s: 0.3,
                    landing_shape: ARMS_UP,
                    opening_duration_s: 0.2,
                },
                G,
            )
            .expect("valid"),
            Takeoff {
                cm_height_m: 2.4,
                vx_m_s: 2.44,
                vy_m_s: 3.87,
                angular_momentum_kg_m2_s: 123.67,
                trunk_angle_rad: 1.391,
                somersaults: 2,
            },
            0.699,
        ),
        _ => panic!("no example {name}"),
    }
}

const EXAMPLES: [&str; 4] = [
    "floor-double-back-tuck",
    "bar-double-layout",
    "beam-back-tuck",
    "floor-front-tuck",
];

fn touchdown(a: Arrival) -> TouchdownState {
    match a {
        Arrival::Touchdown(t) => t,
        Arrival::NoLanding(n) => panic!("not a landing: {n:?}"),
    }
}

/// Constant shape: φ(t) = φ0 + H t / I exactly (the held-shape pieces are
/// analytic; the only error is rounding, ~1e-15 relative).
#[test]
fn constant_shape_trunk_angle_is_linear_with_slope_h_over_i() {
    let body = paper_body();
    let tech = Technique {
        takeoff_shape: PIKE,
        flight_shape: PIKE,
        tuck_duration_s: 0.2,
        landing_shape: PIKE,
        opening_duration_s: 0.1,
    };
    let f = Flight::new(&body, &tech, G).expect("valid");
    let to = Takeoff {
        cm_height_m: 1.0,
        vx_m_s: 0.5,
        vy_m_s: 4.0,
        angular_momentum_kg_m2_s: 40.0,
        trunk_angle_rad: 0.3,
        somersaults: 1,
    };
    let i = body.evaluate(&PIKE).icm_kg_m2;
    for k in 0..=40 {
        let t = k as f64 * 0.025;
        let s = f.state_at(&to, 0.5, t);
        assert_abs_diff_eq!(s.trunk_angle_rad, 0.3 + 40.0 * t / i, epsilon = 1e-13);
        assert_abs_diff_eq!(s.trunk_rate_rad_s, 40.0 / i, epsilon = 1e-13);
    }
}

/// Constant shape: the ankle height `y0 + vy t − g t²/2 − r cos(θ(t)) − h_a`
/// has its root where we put it. Given a touchdown time `T` and lean `θ`, the
/// take-off CM height `h_a + r cos θ − vy T + g T²/2` and trunk angle
/// `θ + 2π − ψ − ω T` (ψ the shape's ankle→CM angle from the trunk) make `T`
/// the root; the flight must find that very root to 1e-12 s (the touchdown
/// tolerance), and `vy0 = vy − g T`, `ω0 = H/I`, `θ0 = θ`.
#[test]
fn constant_shape_touchdown_is_the_analytic_root() {
    let body = paper_body();
    let tech = Technique {
        takeoff_shape: LAYOUT,
        flight_shape: LAYOUT,
        tuck_duration_s: 0.0,
        landing_shape: LAYOUT,
        opening_duration_s: 0.0,
    };
    let f = Flight::new(&body, &tech, G).expect("valid");
    let e = body.evaluate(&LAYOUT);
    let d = [e.ankle_m[0] - e.cm_m[0], e.ankle_m[1] - e.cm_m[1]];
    let psi = d[0].atan2(-d[1]);
    let r = d[0].hypot(d[1]);
    for (h, t_td, theta, vy) in [
        (70.0, 1.1, -0.15, 4.5),
        (60.0, 1.0, 0.05, 4.2),
        (-65.0, 1.05, 0.2, 4.4),
    ] {
        let w = h / e.icm_kg_m2;
        let dir: f64 = f64::signum(h);
        let to = Takeoff {
            cm_height_m: body.ankle_height_m() + r * f64::cos(theta) - vy * t_td
                + 0.5 * G * t_td * t_td,
            vx_m_s: 1.0,
            vy_m_s: vy,
            angular_momentum_kg_m2_s: h,
            trunk_angle_rad: theta + dir * std::f64::consts::TAU - psi - w * t_td,
            somersaults: 1,
        };
        let td = touchdown(f.fly(&to, 0.0).expect("valid"));
        assert_abs_diff_eq!(td.time_s, t_td, epsilon = 1e-12);
        assert_abs_diff_eq!(td.theta0_rad, theta, epsilon = 1e-11);
        assert_abs_diff_eq!(td.vy0_m_s, vy - G * td.time_s, epsilon = 1e-14);
        assert_abs_diff_eq!(td.omega0_rad_s, w, epsilon = 1e-14);
        assert_abs_diff_eq!(td.rotation_rad, w * td.time_s, epsilon = 1e-12);
        assert_abs_diff_eq!(td.r_m, r, epsilon = 1e-15);
    }
}

/// `H` recomputed by brute force from the segments' world motion equals the
/// input along a trajectory with shape changes: each part's world CM is
/// `CM(t) + R(φ(t))(c_i − c)` and its angle `φ(t) + α_i`, differentiated by
/// 6th-order central differences (h = 1 ms: truncation ~h⁶ r ω⁷/140 below
/// 1e-12 m/s, rounding ~1e-13); `H = Σ m_i (p_i − c) × (ṗ_i − ċ) + I_i α̇_i`.
/// 1e-9 relative: the issue's figure; the φ quadrature is good to 1e-12 rad.
#[test]
fn angular_momentum_from_the_segments_equals_the_input() {
    let (f, to, open) = example("floor-double-back-tuck");
    let body = f.body().clone();
    let h = 1e-3;
    let world = |t: f64| {
        let s = f.state_at(&to, open, t);
        let parts = body.part_states(&s.shape);
        let c = body.evaluate(&s.shape).cm_m;
        let (sn, cs) = s.trunk_angle_rad.sin_cos();
        parts.map(|p| {
            let v = [p.cm_m[0] - c[0], p.cm_m[1] - c[1]];
            (
                [
                    s.cm_m[0] + cs * v[0] - sn * v[1],
                    s.cm_m[1] + sn * v[0] + cs * v[1],
                ],
                s.trunk_angle_rad + p.angle_rad,
            )
        })
    };
    let d6 = |g: &dyn Fn(f64) -> f64, t: f64| {
        (-g(t - 3.0 * h) + 9.0 * g(t - 2.0 * h) - 45.0 * g(t - h) + 45.0 * g(t + h)
            - 9.0 * g(t + 2.0 * h)
            + g(t + 3.0 * h))
            / (60.0 * h)
    };
    let times = [
        0.02,
        0.06,
        0.1,
        0.13,
        0.3,
        open + 0.02,
        open + 0.05,
        open + 0.09,
        open + 0.13,
        open + 0.25,
    ];
    for t in times {
        let now = world(t);
        let s = f.state_at(&to, open, t);
        let parts = body.part_states(&s.shape);
        let mut total = 0.0;
        for i in 0..4 {
            let vx = d6(&|u| world(u)[i].0[0] - f.state_at(&to, open, u).cm_m[0], t);
            let vy = d6(&|u| world(u)[i].0[1] - f.state_at(&to, open, u).cm_m[1], t);
            let w = d6(&|u| world(u)[i].1, t);
            let rel = [now[i].0[0] - s.cm_m[0], now[i].0[1] - s.cm_m[1]];
            total += parts[i].mass_kg * (rel[0] * vy - rel[1] * vx) + parts[i].i_kg_m2 * w;
        }
        let rel_err = (total - to.angular_momentum_kg_m2_s).abs() / to.angular_momentum_kg_m2_s;
        assert!(
            rel_err < 1e-9,
            "t = {t}: H = {total}, input {}, relative {rel_err:e}",
            to.angular_momentum_kg_m2_s
        );
    }
}

/// The quadrature has converged: halving its tolerance (1e-10 → 5e-11 rad,
/// and the default 1e-12 → 5e-13) moves the touchdown θ0 by < 1e-9 rad
/// (issue 9), and φ at the end of the opening agrees with an independent
/// composite Simpson rule on `φ̇ = (H − A·q̇)/I` evaluated on the body itself
/// (20 000 intervals per transition: error ~h⁴, below 1e-13 rad) to 1e-10.
#[test]
fn quadrature_is_converged() {
    let body = paper_body();
    let (f, to, open) = example("floor-double-back-tuck");
    let tech = *f.technique();
    for tol in [1e-10, 1e-12] {
        let a = Flight::with_tolerance(&body, &tech, G, tol).expect("valid");
        let b = Flight::with_tolerance(&body, &tech, G, tol / 2.0).expect("valid");
        assert!(a.quadrature_converged() && b.quadrature_converged());
        let ta = touchdown(a.fly(&to, open).expect("valid"));
        let tb = touchdown(b.fly(&to, open).expect("valid"));
        assert!(
            (ta.theta0_rad - tb.theta0_rad).abs() < 1e-9,
            "tol {tol}: {} vs {}",
            ta.theta0_rad,
            tb.theta0_rad
        );
    }
    // Simpson on the body, not on the flight's tables.
    let phidot = |t: f64| {
        let (shape, rates) = f.shape_at(open, t);
        let a = body.momentum_coefficients(&shape);
        let i = body.evaluate(&shape).icm_kg_m2;
        (to.angular_momentum_kg_m2_s - (a[0] * rates[0] + a[1] * rates[1] + a[2] * rates[2])) / i
    };
    let simpson = |lo: f64, hi: f64, n: usize| {
        let h = (hi - lo) / n as f64;
        let mut s = phidot(lo) + phidot(hi);
        for k in 1..n {
            s += phidot(lo + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    };
    let t3 = open + tech.opening_duration_s;
    let phi3 = to.trunk_angle_rad
        + simpson(0.0, tech.tuck_duration_s, 20_000)
        + simpson(tech.tuck_duration_s, open, 2)
        + simpson(open, t3, 20_000);
    assert_abs_diff_eq!(
        f.state_at(&to, open, t3).trunk_angle_rad,
        phi3,
        epsilon = 1e-10
    );
}

/// The path property (docs/model.md §11): the rotation a shape change adds, `−∫A/I dq`,
/// depends only on the path. Out and back along one path (arms up → tuck →
/// arms up) it cancels, so the rotation equals the `φ̇ = H/I` shortcut
/// `H ∫dt/I` (Simpson on the body, as above); a path that does not return
/// (arms up → tuck → layout, arms by the sides) differs from the shortcut by
/// tenths of a radian — several landing windows (≈ 0.1 rad wide).
#[test]
fn reciprocal_paths_match_the_shortcut_and_others_do_not() {
    let body = paper_body();
    let to = Takeoff {
        cm_height_m: 1.05,
        vx_m_s: 0.6,
        vy_m_s: 4.6,
        angular_momentum_kg_m2_s: 73.3,
        trunk_angle_rad: 0.3,
        somersaults: 2,
    };
    let open = 0.6;
    let shortcut = |f: &Flight, t_end: f64| {
        let inv_i = |t: f64| 1.0 / body.evaluate(&f.shape_at(open, t).0).icm_kg_m2;
        let n = 200_000;
        let h = t_end / n as f64;
        let mut s = inv_i(0.0) + inv_i(t_end);
        for k in 1..n {
            s += inv_i(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        to.angular_momentum_kg_m2_s * s * h / 3.0
    };
    let there_and_back = Technique {
        landing_shape: ARMS_UP,
        ..tuck_technique()
    };
    let f = Flight::new(&body, &there_and_back, G).expect("valid");
    let [a, b] = f.path_rotation_rad();
    assert!(a.abs() > 0.1, "the tuck alone turns the body: {a}");
    assert_abs_diff_eq!(a + b, 0.0, epsilon = 1e-12);
    let t_end = 1.0;
    let phi = f.state_at(&to, open, t_end).trunk_angle_rad;
    // Simpson on 1/I across the C² joins: 1e-9 rad.
    assert_abs_diff_eq!(
        phi - to.trunk_angle_rad,
        shortcut(&f, t_end),
        epsilon = 1e-9
    );

    let f = Flight::new(&body, &tuck_technique(), G).expect("valid");
    let [a, b] = f.path_rotation_rad();
    let phi = f.state_at(&to, open, t_end).trunk_angle_rad;
    let diff = phi - to.trunk_angle_rad - shortcut(&f, t_end);
    assert_abs_diff_eq!(diff, a + b, epsilon = 1e-9);
    assert!(
        diff.abs() > 0.1 && diff.abs() < 1.0,
        "non-returning path: {diff} rad"
    );
}

/// The touchdown state fed to the landing model (`model::Touchdown::evaluate`,
/// what `landing evaluate` prints) gives the same margin as the flight's own
/// landing: same equations, same solver, so equal to rounding.
#[test]
fn landing_margin_equals_evaluate() {
    for name in EXAMPLES {
        let (f, to, open) = example(name);
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let settings = LandingSettings {
                rule,
                ..LandingSettings::PAPER
            };
            for d_open in [-0.004, 0.0, 0.003] {
                let fl = f
                    .fly_and_land(&to, open + d_open, &settings)
                    .expect("valid");
                let td = touchdown(fl.arrival);
                let mut p = Problem::builtin("paper-double").expect("built in");
                p.gymnast.mass_kg = f.body().mass_kg();
                p.gymnast.toe_m = settings.toe_m;
                p.gymnast.heel_m = settings.heel_m;
                p.gymnast.radius_curve =
                    vec![[td.icm_kg_m2 - 1.0, td.r_m], [td.icm_kg_m2 + 1.0, td.r_m]];
                p.model.gravity_m_s2 = G;
                p.model.impact_duration_s = settings.impact_duration_s;
                let ev = Touchdown::with_dismount(
                    &p,
                    rule,
                    td.icm_kg_m2,
                    td.omega0_rad_s,
                    td.vx0_m_s,
                    td.vy0_m_s,
                )
                .evaluate(td.theta0_rad)
                .expect("impact root");
                let m = fl.landing.expect("landed").margin_j;
                assert_abs_diff_eq!(ev.margin_j, m, epsilon = 1e-12 * m.abs().max(1.0));
                assert_eq!(ev.balanced, fl.stuck(), "{name} {rule:?} {d_open}");
            }
        }
    }
}

/// Every example lands and sticks at its nominal `open_s`, inside a single
/// opening window whose edges are balance edges: 1e-6 s inside sticks,
/// 1e-6 s outside does not (issue 9). Widths are tens of ms at most.
#[test]
fn opening_window_edges_hold_to_a_microsecond() {
    for name in EXAMPLES {
        let (f, to, open) = example(name);
        let set = LandingSettings::PAPER;
        assert!(
            f.fly_and_land(&to, open, &set).expect("valid").stuck(),
            "{name}"
        );
        let lo = f.technique().tuck_duration_s;
        let w = f
            .opening_window(&to, &set, &OpeningSearch::new(lo, open + 0.5))
            .expect("valid");
        assert_eq!(w.intervals.len(), 1, "{name}: {:?}", w.intervals);
        let i = w.intervals[0];
        assert!(!i.cut_below && !i.cut_above);
        assert!(i.open_min_s < open && open < i.open_max_s, "{name}: {i:?}");
        assert!(
            i.width_ms() > 5.0 && i.width_ms() < 100.0,
            "{name}: {} ms",
            i.width_ms()
        );
        let sticks = |o: f64| f.fly_and_land(&to, o, &set).expect("valid").stuck();
        assert!(
            sticks(i.open_min_s + 1e-6) && sticks(i.open_max_s - 1e-6),
            "{name}"
        );
        assert!(
            !sticks(i.open_min_s - 1e-6) && !sticks(i.open_max_s + 1e-6),
            "{name}"
        );
    }
}

/// Opening early leaves the body in the slow layout longer: under-rotated;
/// opening late, over-rotated — for the backward (H > 0) and the forward
/// (H < 0) somersault alike, and falls forward/backward map onto them by
/// the sign of H (docs/model.md §11, the convention for falls).
#[test]
fn early_and_late_openings_fall_the_right_way() {
    for name in ["floor-double-back-tuck", "floor-front-tuck"] {
        let (f, to, open) = example(name);
        let set = LandingSettings::PAPER;
        let w = f
            .opening_window(&to, &set, &OpeningSearch::new(0.15, open + 0.5))
            .expect("valid");
        let i = w.intervals[0];
        let early = f
            .fly_and_land(&to, i.open_min_s - 0.002, &set)
            .expect("valid");
        let late = f
            .fly_and_land(&to, i.open_max_s + 0.002, &set)
            .expect("valid");
        let h = to.angular_momentum_kg_m2_s;
        assert_eq!(
            early.rotation_error(h),
            Some(RotationError::UnderRotated),
            "{name}"
        );
        assert_eq!(
            late.rotation_error(h),
            Some(RotationError::OverRotated),
            "{name}"
        );
        let (under_fall, over_fall) = if h > 0.0 {
            (Verdict::FallsForward, Verdict::FallsBackward)
        } else {
            (Verdict::FallsBackward, Verdict::FallsForward)
        };
        assert_eq!(early.verdict, under_fall, "{name}");
        assert_eq!(late.verdict, over_fall, "{name}");
    }
}

/// The mirror property (issue 9): the forward somersault equals the
/// backward somersault of the mirror-image gymnast with toe and heel
/// swapped, `vx` negated and every angle and rate negated — touchdown,
/// landing and opening-window edges to 1e-12.
#[test]
fn forward_somersault_is_the_mirror_of_a_backward_one() {
    let body = paper_body();
    let (f, to, open) = example("floor-front-tuck");
    let m = Flight::new_mirrored(&body, f.technique(), G).expect("valid");
    let mirrored = Takeoff {
        vx_m_s: -to.vx_m_s,
        angular_momentum_kg_m2_s: -to.angular_momentum_kg_m2_s,
        trunk_angle_rad: -to.trunk_angle_rad,
        ..to
    };
    let set = LandingSettings::PAPER;
    for d in [-0.02, -0.01, 0.0, 0.005, 0.01, 0.03] {
        let a = f.fly_and_land(&to, open + d, &set).expect("valid");
        let b = m
            .fly_and_land(&mirrored, open + d, &set.mirrored())
            .expect("valid");
        let (ta, tb) = (touchdown(a.arrival), touchdown(b.arrival));
        assert_abs_diff_eq!(ta.time_s, tb.time_s, epsilon = 1e-12);
        assert_abs_diff_eq!(ta.theta0_rad, -tb.theta0_rad, epsilon = 1e-12);
        assert_abs_diff_eq!(ta.omega0_rad_s, -tb.omega0_rad_s, epsilon = 1e-12);
        assert_abs_diff_eq!(ta.vx0_m_s, -tb.vx0_m_s, epsilon = 1e-12);
        assert_abs_diff_eq!(ta.vy0_m_s, tb.vy0_m_s, epsilon = 1e-12);
        assert_abs_diff_eq!(ta.rotation_rad, -tb.rotation_rad, epsilon = 1e-12);
        assert_abs_diff_eq!(a.margin_j(), b.margin_j(), epsilon = 1e-12);
        let (la, lb) = (a.landing.expect("landed"), b.landing.expect("landed"));
        assert_abs_diff_eq!(la.omega_i_rad_s, -lb.omega_i_rad_s, epsilon = 1e-12);
        let mirror_verdict = match b.verdict {
            Verdict::FallsForward => Verdict::FallsBackward,
            Verdict::FallsBackward => Verdict::FallsForward,
            v => v,
        };
        assert_eq!(a.verdict, mirror_verdict);
    }
    let search = OpeningSearch {
        edge_tol_s: 1e-13,
        ..OpeningSearch::new(0.15, 0.9)
    };
    let wa = f.opening_window(&to, &set, &search).expect("valid");
    let wb = m
        .opening_window(&mirrored, &set.mirrored(), &search)
        .expect("valid");
    assert_eq!(wa.intervals.len(), wb.intervals.len());
    for (x, y) in wa.intervals.iter().zip(&wb.intervals) {
        assert_abs_diff_eq!(x.open_min_s, y.open_min_s, epsilon = 1e-12);
        assert_abs_diff_eq!(x.open_max_s, y.open_max_s, epsilon = 1e-12);
    }
}

/// A body that hits the floor before its last half-turn: the example
/// flown with 5 somersaults instead of 2. Its no-landing time is when the
/// last half-turn would begin (3.32 s, 4.5 turns on), and the trajectory
/// and the strip went on to it, the CM 37 m below the floor. The flight now
/// ends where the stick figure first meets the floor. Up to then the body
/// moves exactly as in the 2-somersault flight (the count only names the
/// half-turn that counts), which lands leaning 10.8° forward: its toe, a
/// foot length ahead of the ankle, meets the floor a few milliseconds
/// before the ankle comes down to standing height (0.19 m × sin 10.8° ≈
/// 3.6 cm at 4.9 m/s ≈ 7 ms). A landing's flight ends at its touchdown.
#[test]
fn a_body_that_hits_the_floor_early_ends_its_flight_there() {
    let (f, two, open) = example("floor-double-back-tuck");
    let five = Takeoff {
        somersaults: 5,
        ..two
    };
    let Arrival::NoLanding(n) = f.fly(&five, open).expect("valid") else {
        panic!("5 somersaults cannot land");
    };
    assert_eq!(n.reason, NoLandingReason::FloorBeforeLastHalfTurn);
    let landed = touchdown(f.fly(&two, open).expect("valid"));
    let contact = f
        .floor_contact(&five, open, n.time_s)
        .expect("the body comes down");
    assert_eq!(contact.point, "toe");
    let early = landed.time_s - contact.time_s;
    assert!(early > 0.003 && early < 0.012, "{early} s before touchdown");
    assert_eq!(f.end_s(&five, open), contact.time_s);
    // At the contact the toe is on the floor and no point below it.
    let pose = f.pose_at(&five, open, contact.time_s);
    assert_abs_diff_eq!(pose.toe_m[1], 0.0, epsilon = 1e-9);
    assert!(pose.points().iter().all(|p| p[1] > -1e-9), "{pose:?}");
    let path = f.trajectory(&five, open, 0.01, f.end_s(&five, open));
    assert_eq!(path.last().expect("samples").time_s, contact.time_s);
    assert!(path.iter().all(|p| p.cm_y_m > 0.5));
    assert_eq!(f.end_s(&two, open), landed.time_s);
}

/// Over- and under-rotated flights (opening too late or too early) whose
/// ankle comes down in the last half-turn: the body has met the floor
/// before, head first, and the trajectory went on with the CM 0.7–0.8 m
/// below the floor (a hostile sweep, 2026-12-22). It now ends at the
/// contact, with every point of the figure at or above the floor.
#[test]
fn a_flight_that_is_not_a_landing_ends_where_the_body_meets_the_floor() {
    let (f, to, _) = example("floor-double-back-tuck");
    for open in [0.15, 0.3, 0.8, 0.9, 1.0] {
        let Arrival::NoLanding(n) = f.fly(&to, open).expect("valid") else {
            panic!("{open}: not a landing");
        };
        let c = f.floor_contact(&to, open, n.time_s).expect("a contact");
        assert!(c.time_s < n.time_s, "{open}: {c:?} {n:?}");
        assert_eq!(f.end_s(&to, open), c.time_s);
        for t in f.trajectory(&to, open, 0.01, c.time_s) {
            let pose = f.pose_at(&to, open, t.time_s);
            assert!(
                pose.points().iter().all(|p| p[1] > -1e-9),
                "{open}: below the floor at {} s",
                t.time_s
            );
        }
    }
}

/// The same through `landing flight`: the JSON's `floor_contact`, the
/// table's sentence and the CSV's last row.
#[test]
fn flight_reports_the_floor_contact_of_a_flight_that_is_not_a_landing() {
    use crate::common::{edited, landing, stdout_ok};
    let text =
        std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml").expect("committed");
    let text = edited(&text, &[("somersaults = 2", "somersaults = 5")]);
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("five.toml");
    std::fs::write(&file, text).expect("write");
    let csv = dir.path().join("path.csv");
    let json: serde_json::Value = serde_json::from_slice(&stdout_ok(
        landing()
            .arg("flight")
            .arg(&file)
            .args(["--format", "json", "--csv"])
            .arg(&csv),
    ))
    .expect("json");
    let contact = json["floor_contact"]["time_s"]
        .as_f64()
        .expect("a floor contact");
    assert_eq!(json["floor_contact"]["point"], "toe");
    let begins = json["no_landing"]["time_s"].as_f64().expect("a time");
    assert!(contact > 0.9 && contact < 1.0 && begins > 3.0, "{json}");
    let rows = std::fs::read_to_string(&csv).expect("csv");
    let last = rows.lines().last().expect("rows");
    let t: f64 = last
        .split(',')
        .next()
        .expect("time")
        .parse()
        .expect("number");
    assert_eq!(t, contact);
    let table = String::from_utf8(stdout_ok(landing().arg("flight").arg(&file))).expect("utf-8");
    assert!(
        table.contains(
            "no landing: the toe reached the floor at 0.9580 s, before the last half-turn"
        ),
        "{table}"
    );
    // Over-rotated: the head first.
    let table = String::from_utf8(stdout_ok(
        landing()
            .arg("flight")
            .arg("problems/flight/floor-double-back-tuck.toml")
            .args(["--open-s", "0.8"]),
    ))
    .expect("utf-8");
    assert!(
        table.contains("no landing: over rotated (the ankle came down at")
            && table.contains("the head top reached the floor first"),
        "{table}"
    );
    // A landing has none.
    let json: serde_json::Value = serde_json::from_slice(&stdout_ok(
        landing()
            .arg("flight")
            .arg("problems/flight/floor-double-back-tuck.toml")
            .args(["--format", "json"]),
    ))
    .expect("json");
    assert!(json["floor_contact"].is_null(), "{json}");
}

/// Flights that are not landings are outcomes with their reasons.
#[test]
fn non_landings_are_outcomes_with_reasons() {
    let (f, to, _) = example("floor-double-back-tuck");
    let reason = |to: &Takeoff, open: f64| match f.fly(to, open).expect("valid") {
        Arrival::NoLanding(n) => Some(n.reason),
        Arrival::Touchdown(_) => None,
    };
    // A low jump: the floor comes before the trunk is ever head-down again.
    let low = Takeoff { vy_m_s: 0.5, ..to };
    assert_eq!(
        reason(&low, 0.62),
        Some(NoLandingReason::FloorBeforeLastHalfTurn)
    );
    // Never opening: lands tucked.
    assert_eq!(reason(&to, 5.0), Some(NoLandingReason::BeforeOpening));
    // Opening as the feet arrive: some later openings are caught mid-way,
    // and then the contact time lies inside the opening.
    let mut caught = 0;
    for k in 0..200 {
        let open = 0.62 + 0.005 * k as f64;
        if let Arrival::NoLanding(n) = f.fly(&to, open).expect("valid") {
            if n.reason == NoLandingReason::StillOpening {
                caught += 1;
                assert!(
                    n.time_s >= open && n.time_s <= open + 0.15,
                    "{n:?} at {open}"
                );
                assert_eq!(n.phase, Phase::Opening);
            }
        }
    }
    assert!(caught > 0);
    // Far too little rotation: lands on the front.
    let slow = Takeoff {
        angular_momentum_kg_m2_s: 50.0,
        ..to
    };
    assert_eq!(reason(&slow, 0.62), Some(NoLandingReason::UnderRotated));
}

/// Bad input is an error naming the key, the value and the range.
#[test]
fn bad_input_names_the_key() {
    let body = paper_body();
    let (f, to, _) = example("floor-double-back-tuck");
    let msg = |e: FlightError| e.to_string();
    let e = msg(f
        .fly(&to, 0.1)
        .expect_err("open before the tuck is complete"));
    assert!(
        e.contains("technique.open_s") && e.contains("0.1") && e.contains("0.15"),
        "{e}"
    );
    let bad = Technique {
        tuck_duration_s: -0.1,
        ..tuck_technique()
    };
    let e = msg(Flight::new(&body, &bad, G).expect_err("negative duration"));
    assert!(
        e.contains("technique.tuck_duration_s") && e.contains("-0.1"),
        "{e}"
    );
    let e = msg(f
        .fly(
            &Takeoff {
                angular_momentum_kg_m2_s: 0.0,
                ..to
            },
            0.62,
        )
        .expect_err("H = 0"));
    assert!(e.contains("takeoff.angular_momentum_kg_m2_s"), "{e}");
    let e = msg(f
        .fly(
            &Takeoff {
                somersaults: 0,
                ..to
            },
            0.62,
        )
        .expect_err("no somersault"));
    assert!(e.contains("takeoff.somersaults"), "{e}");
    let e = msg(f
        .fly(
            &Takeoff {
                cm_height_m: f64::NAN,
                ..to
            },
            0.62,
        )
        .expect_err("NaN"));
    assert!(e.contains("takeoff.cm_height_m"), "{e}");
    let bad = Technique {
        flight_shape: Shape::new(3.5, 0.0, 0.0),
        ..tuck_technique()
    };
    let e = msg(Flight::new(&body, &bad, G).expect_err("hip beyond range"));
    assert!(
        e.contains("technique.flight_shape") && e.contains("hip_flexion_rad"),
        "{e}"
    );
    let e = msg(f
        .opening_window(&to, &LandingSettings::PAPER, &OpeningSearch::new(0.7, 0.6))
        .expect_err("hi < lo"));
    assert!(e.contains("technique.open_s"), "{e}");
}

/// The trajectory ends at touchdown with the landing shape, and the SVG strip
/// marks the opening and the touchdown.
#[test]
fn trajectory_and_strip() {
    let (f, to, open) = example("floor-double-back-tuck");
    let td = touchdown(f.fly(&to, open).expect("valid"));
    let rows = f.trajectory(&to, open, 0.01, td.time_s);
    let last = rows.last().expect("rows");
    assert_abs_diff_eq!(last.time_s, td.time_s, epsilon = 1e-15);
    assert_abs_diff_eq!(last.cm_y_m, td.cm_m[1], epsilon = 1e-12);
    assert_abs_diff_eq!(last.icm_kg_m2, td.icm_kg_m2, epsilon = 1e-12);
    assert!(rows.iter().any(|r| r.icm_kg_m2 < 5.0), "tucked somewhere");
    // The ankle of the last pose is at its standing height.
    let p = f.pose_at(&to, open, td.time_s);
    assert_abs_diff_eq!(p.ankle_m[1], f.body().ankle_height_m(), epsilon = 1e-9);
    let w = f.theta0_window(&td, &LandingSettings::PAPER);
    let ghosts: Vec<f64> = w
        .iter()
        .flat_map(|i| [i.theta0_min_rad, i.theta0_max_rad])
        .collect();
    let svg = figure::flight_svg(&f, &to, open, 0.1, &ghosts, "floor double back tuck");
    assert!(
        svg.starts_with("<svg") && svg.contains("opening at 0.620 s") && svg.contains("touchdown")
    );
    // One figure per 0.1 s and the touchdown: 9 head circles are not drawn,
    // but each figure has exactly one CM dot.
    let figures = svg.matches(r##"r="3" fill="#c0392b""##).count();
    assert_eq!(
        figures,
        (td.time_s / 0.1).floor() as usize
            + 1
            + ghosts.len()
            + usize::from(td.time_s % 0.1 >= 0.03)
    );
}

/// The paper's two dismounts flown (`landing::reproduce::flight`, the
/// REPORT.md flight section; Sheets & Hubbard 2007, Table 2). The
/// construction is checked by flying the solved release again with the
/// public API: the touchdown comes at the paper's flight time (1.16 s
/// single, 1.06 s double; to 1e-9 s, the touchdown solve is 1e-12 s) leaning
/// at the centre of the landing window (to 1e-9 rad: the trunk-angle solve
/// is 1e-13 rad and the lean moves one-for-one with it), and sticks. The
/// release trunk-angle band's edges are edges: 1e-6 rad inside sticks,
/// 1e-6 rad outside does not (the edge solve is 1e-12 rad).
#[test]
fn paper_dismounts_are_reachable_in_flight() {
    let flown = landing::reproduce::flight::fly_paper_dismounts().expect("built-in data");
    let problem = Problem::builtin("paper-gymnast").expect("built in");
    let body = problem.body.as_ref().expect("body");
    let set = problem.landing_settings();
    for d in &flown {
        let f = Flight::new(&body.body, &d.technique, G).expect("valid");
        let phi0 = d.release_trunk_angle_rad.expect("reachable");
        let target = d.theta0_target_rad.expect("a window");
        let to = Takeoff {
            cm_height_m: d.release_cm_height_m.expect("solved"),
            vx_m_s: d.release.vx_m_s,
            vy_m_s: d.release.vy_m_s,
            angular_momentum_kg_m2_s: d.release.angular_momentum_kg_m2_s,
            trunk_angle_rad: phi0,
            somersaults: d.release.somersaults,
        };
        let open = d.technique.tuck_duration_s;
        let fl = f.fly_and_land(&to, open, &set).expect("valid");
        let td = touchdown(fl.arrival);
        assert_abs_diff_eq!(td.time_s, d.release.flight_time_s, epsilon = 1e-9);
        assert_abs_diff_eq!(td.theta0_rad, target, epsilon = 1e-9);
        assert!(fl.stuck(), "{}", d.release.label);
        // The target is the window's centre, computed on the paper's state.
        let [w] = d.theta0_window_rad[..] else {
            panic!("{}: one window expected", d.release.label)
        };
        assert_abs_diff_eq!(target, 0.5 * (w[0] + w[1]), epsilon = 1e-15);
        assert_eq!(d.rotation_rad, Some(td.rotation_rad));
        let band = d
            .release_trunk_angle_window_rad
            .iter()
            .find(|b| b[0] < phi0 && phi0 < b[1])
            .expect("the solved angle sticks");
        let sticks = |phi: f64| {
            let t = Takeoff {
                trunk_angle_rad: phi,
                ..to
            };
            f.fly_and_land(&t, open, &set).expect("valid").stuck()
        };
        for (edge, inward) in [(band[0], 1.0), (band[1], -1.0)] {
            assert!(
                sticks(edge + inward * 1e-6),
                "{} inside {edge}",
                d.release.label
            );
            assert!(
                !sticks(edge - inward * 1e-6),
                "{} outside {edge}",
                d.release.label
            );
        }
        println!(
            "paper {}: rotation {:?} rad, release trunk angle {phi0:.4} rad, band {band:?}",
            d.release.label, d.rotation_rad
        );
    }
}

/// The examples are designed, not found by luck: with the paper's foot,
/// each take-off trunk angle is, to its rounding (3 decimals, ±0.0005 rad,
/// plus the 1e-13 solve), the one that touches down at the centre of the
/// landing model's θ0 window at the nominal `open_s`; and the nominal
/// `open_s` is within 1.5 ms of the centre of its opening window (rounded to
/// 1 ms, plus the small shift of the window with the rounded trunk angle).
#[test]
fn examples_land_at_the_window_centre() {
    for name in EXAMPLES {
        let (f, to, open) = example(name);
        let set = LandingSettings::PAPER;
        let td = touchdown(f.fly(&to, open).expect("valid"));
        let w = f.theta0_window(&td, &set);
        assert_eq!(w.len(), 1, "{name}");
        let phi0 = f
            .trunk_angle_for_theta0(&to, open, w[0].centre_rad())
            .expect("reachable");
        assert!(
            (phi0 - to.trunk_angle_rad).abs() < 5e-4 + 1e-12,
            "{name}: {phi0}"
        );
        let ow = f
            .opening_window(
                &to,
                &set,
                &OpeningSearch::new(f.technique().tuck_duration_s, open + 0.5),
            )
            .expect("valid");
        let centre = ow.widest().expect("window").centre_s();
        assert!((centre - open).abs() < 1.5e-3, "{name}: centre {centre}");
        println!(
            "{name}: opening window {:.6}–{:.6} s, {:.2} ms; touchdown {:.4} s, θ0 {:.4} rad, ω0 {:.3} rad/s",
            ow.intervals[0].open_min_s,
            ow.intervals[0].open_max_s,
            ow.intervals[0].width_ms(),
            td.time_s,
            td.theta0_rad,
            td.omega0_rad_s
        );
    }
}

/// The landing after a flight keeps the model's domain (docs/model.md §2,
/// as `model::Touchdown::assess`): an impact that leaves the CM at or below
/// the ankle (|θi| ≥ π/2) is a fall with margin −∞ in the direction of the
/// lean, never a margin computed outside the domain. The state is built so:
/// θ0 = ±1.45 rad rotating at ±20 rad/s turns the body ~0.4 rad further
/// during the 0.04 s impact (θi well past π/2). Also: the landing settings
/// obey the problem file's limits (impact 0.005–0.1 s, foot (0, 0.5] m).
#[test]
fn landing_after_flight_keeps_the_model_domain() {
    let f = Flight::new(&paper_body(), &tuck_technique(), G).expect("valid");
    let (i, r) = f.landing_inertia();
    for sign in [1.0, -1.0] {
        let td = TouchdownState {
            time_s: 1.0,
            theta0_rad: sign * 1.45,
            omega0_rad_s: sign * 20.0,
            icm_kg_m2: i,
            r_m: r,
            vx0_m_s: 0.0,
            vy0_m_s: -5.0,
            rotation_rad: 0.0,
            cm_m: [0.0, 0.0],
        };
        let out = f.land(&td, &LandingSettings::PAPER);
        assert!(
            out.theta_i_rad.abs() >= std::f64::consts::FRAC_PI_2,
            "{out:?}"
        );
        assert_eq!(out.margin_j, f64::NEG_INFINITY);
        assert!(!out.balanced);
        let want = if sign > 0.0 {
            Fall::Backward
        } else {
            Fall::Forward
        };
        assert_eq!(out.fall, Some(want));
    }
    for (set, key) in [
        (
            LandingSettings {
                impact_duration_s: 0.5,
                ..LandingSettings::PAPER
            },
            "model.impact_duration_s",
        ),
        (
            LandingSettings {
                toe_m: 0.7,
                ..LandingSettings::PAPER
            },
            "body.toe_m",
        ),
    ] {
        match set.validate() {
            Err(FlightError::Invalid { key: k, .. }) => assert_eq!(k, key),
            other => panic!("{key}: {other:?}"),
        }
    }
}
