//! Landing windows (docs/model.md §4).

use crate::common::paper;
use landing::model::Touchdown;
use landing::window::{band, intervals, linspace, window, Interval, WindowSettings, BAND_CHUNK};
use landing::{BalanceRule, Problem};

/// The issue asks for edges accurate to 1e-9 rad: 1e-9 rad inside each
/// reported edge must balance and 1e-9 rad outside must not. (The margin's
/// slope there is ~10³ J/rad, so 1e-9 rad moves it by ~1e-6 J, far above
/// its rounding noise.)
#[test]
fn just_inside_each_edge_balances_and_just_outside_does_not() {
    let settings = WindowSettings::default();
    for name in ["paper-single", "paper-double"] {
        let p = paper(name);
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let windows = band(&p, rule, 21, &settings);
            for w in &windows {
                assert!(
                    !w.intervals.is_empty(),
                    "{name} {rule:?} ω0 {}",
                    w.omega0_rad_s
                );
                let td = Touchdown::new(&p, rule, w.icm_kg_m2, w.omega0_rad_s);
                let balanced = |t: f64| td.evaluate(t).expect("impact solves").balanced;
                for iv in &w.intervals {
                    let (lo, hi) = (iv.theta0_min_rad, iv.theta0_max_rad);
                    assert!(
                        balanced(lo + 1e-9) && !balanced(lo - 1e-9),
                        "{name} {rule:?} θ0_min {lo}"
                    );
                    assert!(
                        balanced(hi - 1e-9) && !balanced(hi + 1e-9),
                        "{name} {rule:?} θ0_max {hi}"
                    );
                }
            }
        }
    }
}

/// A margin with two bumps, the second narrower than the 0.1 rad grid and
/// lying between two grid points: both are found, with their exact edges.
#[test]
fn two_intervals_are_found_as_two() {
    // max(0.0025 − (θ + 0.3)², 1e-4 − (θ − 0.33)²): positive on
    // (−0.35, −0.25) and on (0.32, 0.34).
    let margin = |t: f64| (0.0025 - (t + 0.3) * (t + 0.3)).max(1e-4 - (t - 0.33) * (t - 0.33));
    let (found, _) = intervals(margin, &WindowSettings::default());
    assert_eq!(found.len(), 2, "{found:?}");
    let expected = [(-0.35, -0.25), (0.32, 0.34)];
    for (iv, (lo, hi)) in found.iter().zip(expected) {
        // Brent to the 1e-12 rad asked of it, plus rounding of the bump.
        approx::assert_abs_diff_eq!(iv.theta0_min_rad, lo, epsilon = 1e-10);
        approx::assert_abs_diff_eq!(iv.theta0_max_rad, hi, epsilon = 1e-10);
    }
}

/// Four intervals, the first cut off by the bottom of the searched range
/// (−1.5 rad, so it is reported from there); and a margin
/// that is never positive gives none.
#[test]
fn every_interval_and_none() {
    let settings = WindowSettings::default();
    let margin = |t: f64| (8.0 * t).sin() - 0.5;
    let (found, _) = intervals(margin, &settings);
    // sin(8θ) > 0.5 on (π/48 + kπ/4, 5π/48 + kπ/4) inside [−1.5, 1.5].
    let expected: Vec<(f64, f64)> = (-2..=1)
        .map(|k| {
            let off = k as f64 * std::f64::consts::PI / 4.0;
            (
                std::f64::consts::PI / 48.0 + off,
                5.0 * std::f64::consts::PI / 48.0 + off,
            )
        })
        .filter(|(lo, hi)| *hi > -1.5 && *lo < 1.5)
        .collect();
    assert_eq!(found.len(), expected.len(), "{found:?}");
    for (iv, (lo, hi)) in found.iter().zip(expected) {
        approx::assert_abs_diff_eq!(iv.theta0_min_rad, lo.max(-1.5), epsilon = 1e-10);
        approx::assert_abs_diff_eq!(iv.theta0_max_rad, hi.min(1.5), epsilon = 1e-10);
    }
    let (none, _) = intervals(|t| -1.0 - t * t, &settings);
    assert!(none.is_empty());
}

/// Time in window is width / ω0 (paper, Fig. 9).
#[test]
fn time_in_window_is_width_over_omega0() {
    let p = paper("paper-double");
    for w in band(&p, BalanceRule::Capture, 5, &WindowSettings::default()) {
        approx::assert_relative_eq!(
            w.time_in_window_s(),
            w.width_rad() / w.omega0_rad_s,
            max_relative = 1e-15
        );
    }
}

/// A window far narrower than the 0.1 rad grid is still found, through the
/// local-maximum refinement: a gymnast with 1 mm feet (toe = heel = 0.001 m)
/// has windows under 0.001 rad wide, and their edges pass the same
/// 1e-9 rad test.
#[test]
fn a_window_narrower_than_the_grid_is_found() {
    let text = include_str!("../../problems/paper-double.toml")
        .replace("toe_m = 0.19", "toe_m = 0.001")
        .replace("heel_m = 0.05", "heel_m = 0.001");
    let p = landing::Problem::from_toml_str(&text, "tiny-feet.toml").expect("valid");
    let settings = WindowSettings::default();
    for w in band(&p, BalanceRule::Capture, 5, &settings) {
        assert_eq!(
            w.intervals.len(),
            1,
            "ω0 {}: {:?}",
            w.omega0_rad_s,
            w.intervals
        );
        let iv = w.intervals[0];
        assert!(iv.width_rad() < 0.001, "width {}", iv.width_rad());
        let td = Touchdown::new(&p, BalanceRule::Capture, w.icm_kg_m2, w.omega0_rad_s);
        let balanced = |t: f64| td.evaluate(t).expect("impact solves").balanced;
        assert!(balanced(iv.theta0_min_rad + 1e-9) && !balanced(iv.theta0_min_rad - 1e-9));
        assert!(balanced(iv.theta0_max_rad - 1e-9) && !balanced(iv.theta0_max_rad + 1e-9));
    }
}

/// The band's continuation against the independent full scan
/// (`window::window` at each ω0): the same intervals, the same cut flags,
/// each edge within 1e-9 rad (issue 7, §4: "every interval still found";
/// the continuation brackets edges to 5e-10 rad and the full scan to
/// 1e-12 rad, so 1e-9 leaves room for both). Returns the margin
/// evaluations per window of the band and of the full scan.
fn band_matches_full_scan(
    p: &Problem,
    rule: BalanceRule,
    n: usize,
    settings: &WindowSettings,
    label: &str,
) -> (f64, f64) {
    let windows = band(p, rule, n, settings);
    assert_eq!(windows.len(), n);
    let (mut cont, mut full) = (0u64, 0u64);
    for w in &windows {
        let td = Touchdown::new(p, rule, w.icm_kg_m2, w.omega0_rad_s);
        let reference = window(&td, settings);
        cont += u64::from(w.evaluations);
        full += u64::from(reference.evaluations);
        let at = format!(
            "{label} {rule:?} ω0 {}, band against full scan",
            w.omega0_rad_s
        );
        assert_intervals_within(&w.intervals, &reference.intervals, 1e-9, &at);
    }
    (cont as f64 / n as f64, full as f64 / n as f64)
}

/// Issue 7, §4: on both paper problems and both rules, 1000 ω0 each, the
/// continuation band is the full scan's, at a small fraction of its cost.
#[test]
fn continuation_band_equals_the_full_scan_on_the_paper_problems() {
    let settings = WindowSettings::default();
    for name in ["paper-single", "paper-double"] {
        let p = paper(name);
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let (cont, full) = band_matches_full_scan(&p, rule, 1000, &settings, name);
            eprintln!("{name} {rule:?}: {cont:.2} evaluations per window (full scan {full:.2})");
            // The speed aim (≤ 1.5 µs a window at ~130 ns an evaluation)
            // needs about 11 evaluations a window; measured 3.8–4.3 here
            // under `capture` with edges from one evaluation's tangent,
            // per-point rate bounds and a grid point refreshed in turn every
            // second ω0 (4.2–4.8 refreshing one at every ω0; 6.2–7.1 before
            // the tangent edges; 59–68 for the full scan), and 5.7–6.7 under
            // `paper`, whose two samples beside the jump at ωi = 0 are
            // evaluated at every ω0 (docs/model.md §4.5; 102–133 for the
            // full scan). 12 flags a regression.
            assert!(
                cont < 12.0,
                "{name} {rule:?}: {cont} evaluations per window"
            );
        }
    }
}

/// The narrow windows of the 1 mm-feet gymnast (found by the full scan only
/// through its local-maximum refinement) are followed by the continuation
/// too: same intervals, edges within 1e-9 rad, over 1000 ω0, without falling
/// back to the full scan at every ω0.
#[test]
fn continuation_band_follows_windows_narrower_than_the_grid() {
    let p = tiny_feet();
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let (cont, full) =
            band_matches_full_scan(&p, rule, 1000, &WindowSettings::default(), "tiny feet");
        eprintln!("tiny feet {rule:?}: {cont:.2} evaluations per window (full scan {full:.2})");
        // The narrow window moves ~1.7e-4 rad per ω0, more than its width
        // allows a stale prediction to miss by; a full scan must hand each
        // edge its history (docs/model.md §4.5), or every ω0 is a full scan
        // (126 evaluations a window under `paper` before). Measured 4.1
        // (`capture`) and 6.8 (`paper`, two of them the samples beside its
        // jump at ωi = 0) with tangent edges, 3.7 and 6.4 refreshing a grid
        // point in turn every second ω0 only; 12 flags a regression.
        assert!(
            cont < 12.0,
            "tiny feet {rule:?}: {cont} evaluations per window"
        );
    }
}

/// docs/model.md §4.5: when an edge crosses a grid point (a grid sign
/// flips) the continuation decides again from the grid instead of running
/// the full scan. On `paper-double` (capture, 1000 ω0) the window's edges
/// cross grid points of the 0.1 rad grid; at each crossing where the number
/// of grid points inside the window grows (no new sampled local maximum to
/// search) the band spends fewer evaluations than the 31 grid points a full
/// scan starts with, and (checked by `band_matches_full_scan`) its window is
/// the full scan's.
#[test]
fn a_grid_point_crossed_by_an_edge_is_decided_again_without_a_full_scan() {
    let p = paper("paper-double");
    let settings = WindowSettings::default();
    let rule = BalanceRule::Capture;
    band_matches_full_scan(&p, rule, 1000, &settings, "paper-double");
    let windows = band(&p, rule, 1000, &settings);
    let grid = linspace(
        settings.theta0_lo_rad,
        settings.theta0_hi_rad,
        settings.scan_points,
    );
    let inside = |w: &landing::window::Window| {
        grid.iter()
            .filter(|&&t| {
                w.intervals
                    .iter()
                    .any(|iv| iv.theta0_min_rad < t && t < iv.theta0_max_rad)
            })
            .count()
    };
    let mut crossings = 0;
    for (k, pair) in windows.windows(2).enumerate() {
        // The first two windows of a chunk are full scans.
        if (k + 1) % BAND_CHUNK < 2 {
            continue;
        }
        if inside(&pair[1]) > inside(&pair[0]) {
            crossings += 1;
            assert!(
                pair[1].evaluations < settings.scan_points as u32,
                "ω0 {}: {} evaluations",
                pair[1].omega0_rad_s,
                pair[1].evaluations
            );
        }
    }
    // The upper edge passes −0.1 and −0.2 rad, the lower one −0.2 and
    // −0.3 rad over the band (results/paper/windows-double.csv).
    assert!(crossings >= 2, "{crossings} crossings");
}

/// The gymnast of `paper-double` with 1 mm feet.
fn tiny_feet() -> Problem {
    let text = include_str!("../../problems/paper-double.toml")
        .replace("toe_m = 0.19", "toe_m = 0.001")
        .replace("heel_m = 0.05", "heel_m = 0.001");
    Problem::from_toml_str(&text, "tiny-feet.toml").expect("valid")
}

/// A deterministic generator for the seeded random problems (splitmix64).
struct Seeded(u64);

impl Seeded {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A problem around `paper-double` with its gymnast, feet, dismount and
/// impact duration drawn at random within physical ranges (those of the
/// problem reader: impact 5–100 ms).
fn random_problem(rng: &mut Seeded) -> Problem {
    let mut p = paper("paper-double");
    p.gymnast.toe_m = rng.uniform(0.05, 0.3);
    p.gymnast.heel_m = rng.uniform(0.02, 0.1);
    p.gymnast.mass_kg = rng.uniform(45.0, 95.0);
    p.dismount.vx0_m_s = rng.uniform(0.5, 3.5);
    p.dismount.vy0_m_s = rng.uniform(-8.0, -4.0);
    p.dismount.angular_momentum_kg_m2_s = rng.uniform(50.0, 170.0);
    p.model.impact_duration_s = rng.uniform(0.005, 0.1);
    p
}

/// Issue 7, §4: the continuation equals the full scan on random problems
/// too (24 problems × both rules × 300 ω0, seeded).
#[test]
fn continuation_band_equals_the_full_scan_on_random_problems() {
    let mut rng = Seeded(7);
    for k in 0..24 {
        let p = random_problem(&mut rng);
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let label = format!("random problem {k}");
            let (cont, full) =
                band_matches_full_scan(&p, rule, 300, &WindowSettings::default(), &label);
            eprintln!("{label} {rule:?}: {cont:.2} evaluations per window (full scan {full:.2})");
        }
    }
}

/// Issue 7, defects 2 and 8 (model side): a state outside the model's
/// domain is a fall with margin −∞, and `assess` names the reason — a lean
/// of π/2 or more before impact, a non-finite input, and a post-impact lean
/// of π/2 or more (θ0 = 1.5 rad at ω0 = 18 rad/s leaves θi ≈ 1.5 + 18 · 0.02 ≈
/// 1.86 rad). The old code returned finite margins for all of these.
#[test]
fn states_outside_the_model_domain_are_falls() {
    use landing::model::OutsideDomain;
    let p = paper("paper-double");
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let td = Touchdown::from_omega0(&p, rule, 18.0);
        let cases = [
            (std::f64::consts::FRAC_PI_2, OutsideDomain::PreImpactLean),
            (-2.0, OutsideDomain::PreImpactLean),
            (f64::NAN, OutsideDomain::NonFinite),
            (f64::INFINITY, OutsideDomain::NonFinite),
            (1.5, OutsideDomain::PostImpactLean),
        ];
        for (theta0, reason) in cases {
            assert_eq!(
                td.margin(theta0, None).margin_j,
                f64::NEG_INFINITY,
                "θ0 {theta0}"
            );
            let e = td.assess(theta0);
            assert_eq!(e.outside_domain, Some(reason), "θ0 {theta0}");
            assert!(!e.balanced && e.margin_j == f64::NEG_INFINITY);
        }
        // Inside the domain the reason is absent (paper window, Fig. 4).
        let inside = td.assess(-0.1);
        assert_eq!(inside.outside_domain, None);
        assert!(inside.margin_j.is_finite());
        // A touchdown built from non-finite numbers is a fall, not a panic.
        let bad = Touchdown::with_dismount(&p, rule, 12.0, 10.0, f64::NAN, -6.5);
        assert_eq!(bad.margin(-0.1, None).margin_j, f64::NEG_INFINITY);
        assert_eq!(
            bad.assess(-0.1).outside_domain,
            Some(OutsideDomain::NonFinite)
        );
    }
}

/// Issue 7, defect 8 (window side): with `impact_duration_s = 0.5` (set
/// through the library, bypassing the problem reader's bounds) the old code
/// reported an upper *edge* at the search bound 1.5 rad, where θi = 5.57 rad.
/// Now such a post-impact lean is a fall, so no interval may end at a search
/// bound unless it is flagged cut, and every other end must be a balance
/// edge (1e-9 rad test); the band agrees with the full scan there too.
#[test]
fn a_window_reaching_the_search_bound_is_cut_not_an_edge() {
    let mut p = paper("paper-double");
    p.model.impact_duration_s = 0.5;
    let settings = WindowSettings::default();
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        band_matches_full_scan(&p, rule, 200, &settings, "Δt 0.5 s");
        check_ends(&p, rule, &settings);
    }
}

/// Window settings outside what a search means (library callers only: the
/// command line and Python use the defaults) are searched as
/// `WindowSettings::searched` documents (docs/model.md §4.2), never giving a
/// made-up window or an allocation failure. Before 2026-12-17 (2e976bb):
/// `(−∞, ∞)` and every infinite bound gave an empty window (this test
/// fails there at its first case), a reversed range `(1.5, −1.5)` a window
/// of one interval (a sweep of hostile settings, /tmp/wsweep), and
/// `usize::MAX` grid points asked `linspace` for that many values.
///
/// - A range reaching past the domain `|θ0| < π/2` (infinite, ±10, ±1e300)
///   finds the intervals of the default range ±1.5 rad: the paper-double
///   windows lie within [−0.32, −0.04] rad (docs/model.md §4.3), and every
///   landing beyond π/2 falls. The grid differs, so the edges agree to the
///   tolerance of the edge refinement (each is to 1e-12 rad; 1e-9 allowed).
/// - An empty range (reversed, a point) or a NaN bound searches nothing:
///   no interval, no evaluation, in `window`, `band` and `intervals`.
/// - `usize::MAX` grid points are capped (100 000: a 3e-5 rad grid), and
///   find the same intervals.
#[test]
fn window_settings_beyond_a_search_are_searched_as_documented() {
    let p = paper("paper-double");
    let d = WindowSettings::default();
    let with = |lo: f64, hi: f64| WindowSettings {
        theta0_lo_rad: lo,
        theta0_hi_rad: hi,
        ..d
    };
    let inf = f64::INFINITY;
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let td = Touchdown::from_omega0(&p, rule, 11.0);
        let reference = window(&td, &d);
        assert_eq!(reference.intervals.len(), 1, "{rule:?}: the paper window");
        assert!(
            !reference.intervals[0].is_cut(),
            "{rule:?}: the paper window"
        );
        let same = |label: &str, got: &[Interval]| {
            assert_intervals_within(
                got,
                &reference.intervals,
                1e-9,
                &format!("{rule:?} {label}"),
            );
        };
        let band_reference = band(&p, rule, 5, &d);
        for (lo, hi) in [(-inf, inf), (-10.0, 10.0), (-1e300, 1e300), (-inf, 1.5)] {
            let s = with(lo, hi);
            same(&format!("[{lo}, {hi}]"), &window(&td, &s).intervals);
            let b = band(&p, rule, 5, &s);
            for (w, r) in b.iter().zip(&band_reference) {
                assert_eq!(
                    w.intervals.len(),
                    r.intervals.len(),
                    "{rule:?} band [{lo}, {hi}]"
                );
            }
        }
        let many = WindowSettings {
            scan_points: usize::MAX,
            ..d
        };
        same("usize::MAX points", &window(&td, &many).intervals);
        for (lo, hi) in [
            (1.5, -1.5),
            (0.3, 0.3),
            (f64::NAN, 1.5),
            (-1.5, f64::NAN),
            (inf, -inf),
        ] {
            let s = with(lo, hi);
            let w = window(&td, &s);
            assert!(
                w.intervals.is_empty() && w.evaluations == 0,
                "{rule:?} [{lo}, {hi}]: {w:?}"
            );
            for w in band(&p, rule, 5, &s) {
                assert!(
                    w.intervals.is_empty() && w.evaluations == 0,
                    "{rule:?} band [{lo}, {hi}]"
                );
            }
        }
    }
    // `intervals` takes any margin, whose variable need not be a lean: its
    // range is not clipped (a margin positive on (1, 3) is found whole on
    // [0, 4]; the review of 21110ec caught a clipped [1, π/2]), and a range
    // not finite, reversed or NaN searches nothing.
    let (found, _) = intervals(|x| 1.0 - (x - 2.0) * (x - 2.0), &with(0.0, 4.0));
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        (found[0].theta0_min_rad - 1.0).abs() < 1e-9
            && (found[0].theta0_max_rad - 3.0).abs() < 1e-9
            && !found[0].is_cut(),
        "{found:?}"
    );
    for (lo, hi) in [(-inf, inf), (0.5, -0.5), (f64::NAN, 1.0)] {
        assert_eq!(
            intervals(|x| 0.01 - x * x, &with(lo, hi)),
            (Vec::new(), 0),
            "[{lo}, {hi}]"
        );
    }
}

/// `edge_tol_rad` is used clamped to [1e-15, 1e-6] rad, a NaN as the
/// default 1e-12 (`WindowSettings::edge_tol`, docs/model.md §4.2). Before:
/// a NaN tolerance gave the interval [NaN, NaN], and an infinite one (or 1)
/// a zero-width interval [−0.1, −0.1] from which `plan` recommended a
/// target (the review of 21110ec). Each tolerance finds the default's
/// interval, in a window and in a band, to 1e-6 rad (the widest tolerance
/// allowed).
#[test]
fn edge_tolerances_beyond_a_search_are_taken_in_range() {
    let p = paper("paper-double");
    let d = WindowSettings::default();
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let td = Touchdown::from_omega0(&p, rule, 11.0);
        let reference = window(&td, &d);
        let band_reference = band(&p, rule, 3, &d);
        for tol in [
            f64::NAN,
            f64::INFINITY,
            1.0,
            0.0,
            -1.0,
            1e-300,
            f64::NEG_INFINITY,
        ] {
            let s = WindowSettings {
                edge_tol_rad: tol,
                ..d
            };
            let pairs = std::iter::once((window(&td, &s), reference.clone())).chain(
                band(&p, rule, 3, &s)
                    .into_iter()
                    .zip(band_reference.iter().cloned()),
            );
            for (w, r) in pairs {
                let at = format!("{rule:?} tol {tol}");
                assert_intervals_within(&w.intervals, &r.intervals, 1e-6, &at);
                for a in w.intervals.iter() {
                    assert!(a.width_rad() > 0.01, "{at}: {a:?}");
                }
            }
        }
    }
}

/// The cut flags of the continuation band are the full scan's: the paper
/// window of `paper-double` (about [−0.135, −0.055] rad at Imax, Fig. 4)
/// searched only up to −0.1 rad, or only from −0.1 rad, is cut there.
#[test]
fn the_band_flags_cut_intervals_as_the_full_scan_does() {
    let p = paper("paper-double");
    for (lo, hi, below) in [(-1.5, -0.1, false), (-0.1, 1.5, true)] {
        let settings = WindowSettings {
            theta0_lo_rad: lo,
            theta0_hi_rad: hi,
            ..WindowSettings::default()
        };
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            band_matches_full_scan(&p, rule, 300, &settings, "cut search range");
            let cut = check_ends(&p, rule, &settings);
            assert!(cut > 0, "{rule:?} [{lo}, {hi}]: no cut interval");
            let windows = band(&p, rule, 200, &settings);
            let flagged = windows
                .iter()
                .flat_map(|w| &w.intervals)
                .filter(|iv| if below { iv.cut_below } else { iv.cut_above })
                .count();
            assert_eq!(flagged, cut);
        }
    }
}

/// Every interval end of the band at a search bound is flagged cut and
/// every other end is a balance edge (1e-9 rad inside balances, outside
/// not). Returns the number of cut intervals.
fn check_ends(p: &Problem, rule: BalanceRule, settings: &WindowSettings) -> usize {
    let mut cut = 0;
    for w in band(p, rule, 200, settings) {
        let td = Touchdown::new(p, rule, w.icm_kg_m2, w.omega0_rad_s);
        let balanced = |t: f64| td.assess(t).balanced;
        for iv in &w.intervals {
            let at_lo = (iv.theta0_min_rad - settings.theta0_lo_rad).abs() < 1e-12;
            let at_hi = (iv.theta0_max_rad - settings.theta0_hi_rad).abs() < 1e-12;
            assert_eq!((iv.cut_below, iv.cut_above), (at_lo, at_hi), "{iv:?}");
            cut += usize::from(iv.is_cut());
            if !iv.cut_below {
                let t = iv.theta0_min_rad;
                assert!(balanced(t + 1e-9) && !balanced(t - 1e-9), "{iv:?}");
            }
            if !iv.cut_above {
                let t = iv.theta0_max_rad;
                assert!(balanced(t - 1e-9) && !balanced(t + 1e-9), "{iv:?}");
            }
        }
    }
    cut
}

/// A problem of the stress test of 2026-12-17 (seed 2026, problem 45: a
/// heavy gymnast with long feet, a strong forward drift and a 15 ms impact;
/// each number is one the problem reader accepts) on which, under `paper`,
/// the margin jumps where `ωi = 0` (docs/model.md §3.6) between two grid
/// points whose samples rise steadily: the full scan saw no local maximum
/// and missed a 0.056 rad window around θ0 = 0.15 rad.
fn jump_beside_window() -> Problem {
    stress_variant(
        [80.48386695825057, 0.26137641535151557, 0.08027992099714605],
        [60.61881315181377, 3.594330603909823, -7.539779699286011],
        0.014948391071853542,
    )
}

/// Problem 223 of the stress test with 300 problems (seed 2026; H = 260
/// kg m²/s, so ω0 up to 36 rad/s), on which, under `paper` at ω0 = 36.04
/// rad/s, a 0.055 rad window lies between the grid's end sample θ0 = −1.5
/// and the next, −1.4: both margins below zero, the end's above its
/// neighbour's. The full scan searched only interior local maxima, so the
/// band and the full scan agreed on no window where the dense scan of
/// 30 001 points found balance at θ0 = −1.4952 (2026-12-18). An end sample
/// is a candidate now, with its one half searched (docs/model.md §4.2).
#[test]
fn an_interval_beside_the_end_of_the_grid_is_found() {
    let p = stress_variant(
        [54.94108101889403, 0.20547608290136593, 0.03674621576882215],
        [259.8754386032057, 0.9420418376100427, -4.640052465489708],
        0.04081348858116268,
    );
    let settings = WindowSettings::default();
    let td = Touchdown::from_omega0(&p, BalanceRule::Paper, 36.03679662980058);
    let w = window(&td, &settings);
    assert_eq!(w.intervals.len(), 1, "{:?}", w.intervals);
    let iv = w.intervals[0];
    // Inside the first grid cell [−1.5, −1.4], not cut.
    assert!(
        iv.theta0_min_rad > -1.5 && iv.theta0_max_rad < -1.4,
        "{iv:?}"
    );
    assert!(!iv.is_cut(), "{iv:?}");
    assert_edges_to_1e9(&td, &iv);
    // The dense scan's balancing lean is inside it.
    assert!(iv.theta0_min_rad < -1.4952 && -1.4952 < iv.theta0_max_rad);
    // And the band follows the full scan across the problem's ω0 range.
    band_matches_full_scan(&p, BalanceRule::Paper, 300, &settings, "end of the grid");
}

/// Both edges of `iv` to 1e-9 rad on `td`'s reference margin: 1e-9 rad
/// inside balances, 1e-9 rad outside does not (the edge accuracy README
/// and docs/model.md §4 claim).
fn assert_edges_to_1e9(td: &Touchdown, iv: &Interval) {
    let balanced = |t: f64| td.margin(t, None).margin_j > 0.0;
    assert!(
        balanced(iv.theta0_min_rad + 1e-9) && !balanced(iv.theta0_min_rad - 1e-9),
        "{iv:?}"
    );
    assert!(
        balanced(iv.theta0_max_rad - 1e-9) && !balanced(iv.theta0_max_rad + 1e-9),
        "{iv:?}"
    );
}

/// `paper-double` with the stress test's gymnast (mass, toe, heel), dismount
/// (H, vx0, vy0) and impact duration.
fn stress_variant([mass, toe, heel]: [f64; 3], [h, vx0, vy0]: [f64; 3], dt: f64) -> Problem {
    let mut p = paper("paper-double");
    p.gymnast.mass_kg = mass;
    p.gymnast.toe_m = toe;
    p.gymnast.heel_m = heel;
    p.dismount.angular_momentum_kg_m2_s = h;
    p.dismount.vx0_m_s = vx0;
    p.dismount.vy0_m_s = vy0;
    p.model.impact_duration_s = dt;
    p
}

/// Issue 7 ("every interval still found"), the `paper` rule's jump: at
/// ω0 = 6.3 rad/s the problem above balances from θ0 = 0.1238 to 0.1804 rad
/// (a dense scan of 30 001 points found that run). The full scan returned no
/// interval before it sampled either side of the jump; now it finds the
/// window, with edges passing the 1e-9 rad test, and the window holds
/// θ0 = 0.15 rad, where the margin is positive.
#[test]
fn a_paper_window_beside_the_jump_at_zero_spin_is_found() {
    let p = jump_beside_window();
    let td = Touchdown::from_omega0(&p, BalanceRule::Paper, 6.299898451);
    assert!(td.margin(0.15, None).margin_j > 0.0);
    let jumps = td.jump_leans(-1.5, 1.5);
    assert!(jumps.iter().any(|x| (0.2..0.3).contains(x)), "{jumps:?}");
    let w = window(&td, &WindowSettings::default());
    let iv = w
        .intervals
        .iter()
        .find(|iv| iv.theta0_min_rad < 0.15 && 0.15 < iv.theta0_max_rad)
        .unwrap_or_else(|| panic!("no interval holds 0.15 rad: {:?}", w.intervals));
    assert_edges_to_1e9(&td, iv);
}

/// Every positive run of the margin on a dense grid (1e-3 rad, 3001
/// points) lies in an interval of the window, and every interval wider
/// than two dense steps holds a positive dense point: for the full scan and
/// the band at every 10th of 300 ω0, on the problem above and on
/// `paper-single` (whose `paper` jump sits 5 mrad outside its window's upper
/// edge), both rules. The dense grid is an independent reference: it
/// assumes nothing about where the margin jumps or peaks.
#[test]
fn windows_agree_with_a_dense_scan_beside_the_paper_jump() {
    let settings = WindowSettings::default();
    let dense = linspace(settings.theta0_lo_rad, settings.theta0_hi_rad, 3001);
    let step = dense[1] - dense[0];
    for (label, p) in [
        ("jump beside window", jump_beside_window()),
        ("paper-single", paper("paper-single")),
    ] {
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let windows = band(&p, rule, 300, &settings);
            for w in windows.iter().step_by(10) {
                let td = Touchdown::new(&p, rule, w.icm_kg_m2, w.omega0_rad_s);
                let full = window(&td, &settings);
                let inside = balancing(&td, &dense);
                for (which, ivs) in [("band", &w.intervals), ("full scan", &full.intervals)] {
                    let at = format!("{label} {rule:?} ω0 {} {which}: {ivs:?}", w.omega0_rad_s);
                    assert_dense_agreement(ivs, &inside, step, 0.0, &at);
                }
            }
        }
    }
}

/// A review's two cases (2026-12-17) where the jump samples were missing.
/// First, a jump 5e-9 rad from a grid point: the problem of the stress
/// test's seed 7, problem 6 (numbers the problem reader accepts), at
/// ω0 = 13.9758 rad/s, whose `paper` jump lies at θ0 = 0.099999995. The
/// grid point 0.1 gives only the heel side's value (−46.8 J against −146 J
/// on the toe side), the samples then rose steadily, and the full scan
/// missed the window (−0.0679, −0.0352) a dense scan finds. Second, a search
/// range of [−π, π] (2π wide, a setting of the library's `WindowSettings`):
/// the closed form refused it, though only |θ0| < π/2 can balance, and
/// the full scan missed `paper-double`'s window (−0.1927, −0.1393) at
/// ω0 = 12.116 rad/s. Both windows must now hold their middle, with edges
/// passing the 1e-9 rad test.
#[test]
fn the_paper_jump_is_sampled_beside_a_grid_point_and_in_a_wide_range() {
    let p = stress_variant(
        [87.26749605179282, 0.21095760680951348, 0.07364589962400973],
        [93.38974552690078, 4.055329492291088, -6.989781017221021],
        0.059484559347484235,
    );
    let near_grid = Touchdown::from_omega0(&p, BalanceRule::Paper, 13.975795515119897);
    let jumps = near_grid.jump_leans(-1.5, 1.5);
    assert!(
        jumps.iter().any(|x| (x - 0.1).abs() < 1e-8),
        "the jump is meant to lie within 1e-8 rad of the grid point 0.1: {jumps:?}"
    );
    let wide = WindowSettings {
        theta0_lo_rad: -std::f64::consts::PI,
        theta0_hi_rad: std::f64::consts::PI,
        ..WindowSettings::default()
    };
    let double = paper("paper-double");
    let wide_td = Touchdown::from_omega0(&double, BalanceRule::Paper, 12.116012547155);
    for (label, td, settings, middle) in [
        (
            "jump beside a grid point",
            &near_grid,
            WindowSettings::default(),
            -0.05,
        ),
        ("range [−π, π]", &wide_td, wide, -0.166),
    ] {
        assert!(td.margin(middle, None).margin_j > 0.0, "{label}");
        let w = window(td, &settings);
        let iv = w
            .intervals
            .iter()
            .find(|iv| iv.theta0_min_rad < middle && middle < iv.theta0_max_rad)
            .unwrap_or_else(|| panic!("{label}: no interval holds {middle}: {:?}", w.intervals));
        assert_edges_to_1e9(td, iv);
    }
}

/// The stress test of docs/model.md §4.5 ("Stress tests"), kept so that it
/// can be run again (`cargo test --release --test all stress_against_a_dense_scan
/// -- --ignored --nocapture`; about 0.6 s a problem):
/// random problems of nine kinds (plain; impacts of 5–9 ms; of 80–100 ms;
/// feet of 0.5–10 mm; H of 170–260 and of 15–50 kg m²/s; vx0 of 3.5–6 m/s;
/// random inertia ranges and radius curves; all of these mixed), both rules,
/// a band of 300 ω0 compared window by window with the full scan, and every
/// 10th window of both with a dense scan of 30 001 points (1e-4 rad). The
/// count comes from `LANDING_STRESS_PROBLEMS` (default 20). Problems the
/// reader rejects are skipped, as a user's would be.
#[test]
#[ignore]
fn stress_against_a_dense_scan() {
    let count: usize = std::env::var("LANDING_STRESS_PROBLEMS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let settings = WindowSettings::default();
    let dense = linspace(settings.theta0_lo_rad, settings.theta0_hi_rad, 30_001);
    let step = dense[1] - dense[0];
    let mut rng = Seeded(2026);
    let (mut done, mut tried, mut checked) = (0, 0, 0);
    while done < count {
        let kind = tried % 9;
        tried += 1;
        let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
        let (mut toe, mut heel) = (u(0.05, 0.3), u(0.02, 0.1));
        let (mut h, mut vx, vy, mut dt) =
            (u(50.0, 170.0), u(0.5, 3.5), u(-8.0, -4.0), u(0.005, 0.1));
        let (mut imin, mut imax, mut curve) =
            (6.63, 13.05, "[[6.63, 0.68], [13.05, 0.88]]".to_string());
        match kind {
            1 => dt = u(0.005, 0.009),
            2 => dt = u(0.08, 0.1),
            3 => (toe, heel) = ((u(-7.6, -4.6)).exp(), (u(-7.6, -4.6)).exp()),
            4 => h = u(170.0, 260.0),
            5 => h = u(15.0, 50.0),
            6 => vx = u(3.5, 6.0),
            7 | 8 => {
                imin = u(4.0, 9.0);
                imax = imin + u(1.0, 10.0);
                let r0 = u(0.45, 0.85);
                curve = format!(
                    "[[{imin:?}, {r0:?}], [{imax:?}, {:?}]]",
                    r0 + u(-0.05, 0.35)
                );
                if kind == 8 {
                    dt = u(0.005, 0.1);
                    h = u(20.0, 250.0);
                    vx = u(0.0, 6.0);
                }
            }
            _ => {}
        }
        let text = format!(
            "name = \"stress\"\n[gymnast]\nheight_m = 1.71\nmass_kg = {:?}\ntoe_m = {toe:?}\nheel_m = {heel:?}\ninertia_min_kg_m2 = {imin:?}\ninertia_max_kg_m2 = {imax:?}\nradius_curve = {curve}\n[dismount]\nangular_momentum_kg_m2_s = {h:?}\nvx0_m_s = {vx:?}\nvy0_m_s = {vy:?}\n[model]\nimpact_duration_s = {dt:?}\ngravity_m_s2 = 9.81\n",
            u(45.0, 95.0)
        );
        let Ok(p) = Problem::from_toml_str(&text, "stress.toml") else {
            continue;
        };
        for rule in [BalanceRule::Capture, BalanceRule::Paper] {
            let label = format!("stress problem {done} (kind {kind}):\n{text}\n");
            band_matches_full_scan(&p, rule, 300, &settings, &label);
            for w in band(&p, rule, 300, &settings).iter().step_by(10) {
                let td = Touchdown::new(&p, rule, w.icm_kg_m2, w.omega0_rad_s);
                let full = window(&td, &settings);
                let inside = balancing(&td, &dense);
                for (which, ivs) in [("band", &w.intervals), ("full scan", &full.intervals)] {
                    let at = format!("{label}{rule:?} ω0 {} {which}: {ivs:?}", w.omega0_rad_s);
                    assert_dense_agreement(ivs, &inside, step, step, &at);
                }
                checked += 1;
            }
        }
        done += 1;
    }
    eprintln!(
        "{done} problems ({} rejected), {checked} windows checked densely",
        tried - done
    );
}

/// The leans of `dense` where `td` balances (margin > 0).
fn balancing(td: &Touchdown, dense: &[f64]) -> Vec<f64> {
    dense
        .iter()
        .copied()
        .filter(|&t| td.margin(t, None).margin_j > 0.0)
        .collect()
}

/// `got` has the intervals of `want`, each end less than `tol` rad away and
/// with the same cut flags (`at` labels a failure).
fn assert_intervals_within(got: &[Interval], want: &[Interval], tol: f64, at: &str) {
    assert_eq!(got.len(), want.len(), "{at}: {got:?} against {want:?}");
    for (a, b) in got.iter().zip(want) {
        assert!(
            (a.theta0_min_rad - b.theta0_min_rad).abs() < tol
                && (a.theta0_max_rad - b.theta0_max_rad).abs() < tol
                && (a.cut_below, a.cut_above) == (b.cut_below, b.cut_above),
            "{at}: {a:?} against {b:?}"
        );
    }
}

/// Agreement with a dense scan of step `step`: every lean of `inside`
/// ([`balancing`]) lies in an interval of `ivs` widened by `slack` either
/// side, and every interval wider than two steps holds one of them.
fn assert_dense_agreement(ivs: &[Interval], inside: &[f64], step: f64, slack: f64, at: &str) {
    for &t in inside {
        assert!(
            ivs.iter()
                .any(|iv| iv.theta0_min_rad - slack <= t && t <= iv.theta0_max_rad + slack),
            "{at}: balances at {t}"
        );
    }
    for iv in ivs.iter().filter(|iv| iv.width_rad() > 2.0 * step) {
        assert!(
            inside
                .iter()
                .any(|&t| iv.theta0_min_rad <= t && t <= iv.theta0_max_rad),
            "{at}: no dense point balances in {iv:?}"
        );
    }
}
