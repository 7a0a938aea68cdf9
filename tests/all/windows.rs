//! Landing windows (MODEL.md "Landing windows").

use crate::common::paper;
use landing::model::Touchdown;
use landing::window::{band, intervals, WindowSettings};
use landing::BalanceRule;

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
