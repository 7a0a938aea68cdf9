//! The check of every item of docs/model.md §8 ("What reproduced means")
//! against what this model computes, with the envelopes' tolerances.

use serde::Serialize;

use crate::model::Touchdown;
use crate::plot::span;
use crate::window::{Window, WindowSettings};

use super::{DismountFigures, Reproduction};

/// One item of docs/model.md §8 ("What reproduced means").
#[derive(Debug, Clone, Serialize)]
pub struct Claim {
    /// Item number in docs/model.md, with a letter per part.
    pub id: String,
    /// What the paper shows.
    pub claim: String,
    /// What this run computed.
    pub computed: String,
    /// Whether the computed figures meet the claim.
    pub holds: bool,
}

impl Reproduction {
    /// Every claim of docs/model.md, checked.
    pub fn claims(&self) -> Vec<Claim> {
        let mut out = Vec::new();
        let mut claim = |id: &str, text: &str, computed: String, holds: bool| {
            out.push(Claim {
                id: id.to_string(),
                claim: text.to_string(),
                computed,
                holds,
            })
        };

        // 1. Fig. 4 envelope and monotonicity.
        for d in self.dismounts() {
            let (lo, hi) = d.problem.omega0_range();
            let all_have = d.windows.iter().all(|w| !w.intervals.is_empty());
            let one_each = d.windows.iter().all(|w| w.intervals.len() == 1);
            let (tmin, tmax) = span(d.windows.iter().flat_map(|w| {
                w.intervals
                    .iter()
                    .flat_map(|i| [i.theta0_min_rad, i.theta0_max_rad])
            }));
            claim(
                &format!("1a-{}", d.label),
                &format!("Fig. 4 ({}): a window at every ω0 in [H/Imax, H/Imin], all within θ0 ∈ [−0.4, 0.1] rad", d.label),
                format!(
                    "ω0 ∈ [{lo:.3}, {hi:.3}] rad/s, {} windows, {} with one interval; θ0 ∈ [{tmin:.4}, {tmax:.4}] rad",
                    d.windows.len(),
                    d.windows.iter().filter(|w| w.intervals.len() == 1).count()
                ),
                all_have && one_each && tmin >= -0.4 && tmax <= 0.1,
            );
            let mins: Vec<f64> = d.forward.iter().map(|e| e.theta0_rad).collect();
            let maxs: Vec<f64> = d.backward.iter().map(|e| e.theta0_rad).collect();
            let (dmin, dmax) = (max_step(&mins), max_step(&maxs));
            claim(
                &format!("1b-{}", d.label),
                &format!("Fig. 4 ({}): θ0_min and θ0_max both decrease as ω0 grows", d.label),
                format!(
                    "largest step from one ω0 to the next: θ0_min {dmin:+.2e} rad, θ0_max {dmax:+.2e} rad (negative = decreasing)"
                ),
                dmin < 0.0 && dmax < 0.0,
            );
        }

        // 2. Single: inside the static window everywhere.
        let s = &self.single;
        let worst = s.windows.iter().filter_map(|w| {
            w.intervals
                .first()
                .map(|i| i.theta0_min_rad - w.theta_f_min_rad)
        });
        let worst = span(worst).0;
        claim(
            "2",
            "Single: θ0_min > θf_min(r) at every ω0 (the whole window inside the static window)",
            format!("smallest θ0_min − θf_min = {worst:+.4} rad"),
            worst > 0.0,
        );

        // 3. Double: in front of the toe only over the upper third.
        let d = &self.double;
        let (lo, hi) = d.problem.omega0_range();
        let outside: Vec<f64> = d
            .windows
            .iter()
            .filter(|w| {
                w.intervals
                    .first()
                    .is_some_and(|i| i.theta0_min_rad < w.theta_f_min_rad)
            })
            .map(|w| w.omega0_rad_s)
            .collect();
        let first_outside = span(outside.iter().copied()).0;
        let fraction = (hi - first_outside) / (hi - lo);
        let top_contiguous = outside.len()
            == d.windows
                .iter()
                .filter(|w| w.omega0_rad_s >= first_outside)
                .count();
        claim(
            "3",
            "Double: θ0_min < θf_min(r) (CM in front of the toe) only at the largest ω0, over at most the upper third of its range",
            if outside.is_empty() {
                "never".to_string()
            } else {
                format!(
                    "for ω0 ≥ {first_outside:.3} rad/s ({} of {} ω0 values, the top {:.1}% of [{lo:.3}, {hi:.3}]); contiguous to ω0_max: {top_contiguous}",
                    outside.len(),
                    d.windows.len(),
                    100.0 * fraction
                )
            },
            !outside.is_empty() && top_contiguous && fraction <= 1.0 / 3.0,
        );

        // 4. Fig. 5: θi.
        let (a, b) = span(
            self.dismounts()
                .into_iter()
                .flat_map(|d| d.boundaries().map(|e| e.theta_i_rad)),
        );
        claim(
            "4a",
            "Fig. 5: post-impact θi within about [−0.06, 0.14] rad on both boundaries",
            format!("θi ∈ [{a:.4}, {b:.4}] rad"),
            a >= -0.06 - ABOUT_THETA && b <= 0.14 + ABOUT_THETA,
        );
        for d in self.dismounts() {
            let n = d.interior.len();
            let pos = d.interior.iter().filter(|e| e.theta_i_rad > 0.0).count();
            claim(
                &format!("4b-{}", d.label),
                &format!(
                    "Fig. 5 ({}): most balanceable landings end impact with θi > 0",
                    d.label
                ),
                format!(
                    "{pos} of {n} landings sampled inside the windows ({:.1}%)",
                    100.0 * pos as f64 / n.max(1) as f64
                ),
                2 * pos > n,
            );
        }

        // 5. Fig. 6: ωi.
        let (a, b) = span(
            self.dismounts()
                .into_iter()
                .flat_map(|d| d.boundaries().map(|e| e.omega_i_rad_s)),
        );
        claim(
            "5a",
            "Fig. 6: post-impact ωi within about [−1.2, 0.2] rad/s on both boundaries",
            format!("ωi ∈ [{a:.4}, {b:.4}] rad/s"),
            a >= -1.2 - ABOUT_OMEGA && b <= 0.2 + ABOUT_OMEGA,
        );
        let (_, fwd_max) = span(
            self.dismounts()
                .into_iter()
                .flat_map(|d| d.forward.iter().map(|e| e.omega_i_rad_s)),
        );
        claim(
            "5b",
            "Fig. 6: ωi < 0 on the fall-forward boundary (θ0_min)",
            format!("largest ωi on θ0_min: {fwd_max:+.4} rad/s"),
            fwd_max < 0.0,
        );

        // 6. Fig. 7: impulses.
        let (a, b) = span(
            self.dismounts()
                .into_iter()
                .flat_map(|d| d.boundaries().map(|e| e.impulse_x_n_s)),
        );
        claim(
            "6a",
            "Fig. 7: Jx within about [−180, −40] N s",
            format!("Jx ∈ [{a:.1}, {b:.1}] N s"),
            a >= -180.0 - ABOUT_JX && b <= -40.0 + ABOUT_JX,
        );
        let (a, b) = span(
            self.dismounts()
                .into_iter()
                .flat_map(|d| d.boundaries().map(|e| e.impulse_y_n_s)),
        );
        claim(
            "6b",
            "Fig. 7: Jy within about [500, 530] N s",
            format!("Jy ∈ [{a:.1}, {b:.1}] N s"),
            a >= 500.0 - ABOUT_JY && b <= 530.0 + ABOUT_JY,
        );
        let (s_lo, _) = span(self.single.boundaries().map(|e| e.impulse_y_n_s));
        let (_, d_hi) = span(self.double.boundaries().map(|e| e.impulse_y_n_s));
        claim(
            "6c",
            "Fig. 7: Jy of the single slightly larger than of the double",
            format!("smallest single Jy {s_lo:.1} N s, largest double Jy {d_hi:.1} N s"),
            s_lo > d_hi,
        );

        // 7. Fig. 8: width.
        for d in self.dismounts() {
            let widths: Vec<f64> = d.windows.iter().map(Window::width_rad).collect();
            let (a, b) = span(widths.iter().copied());
            let step = min_step(&widths);
            claim(
                &format!("7-{}", d.label),
                &format!(
                    "Fig. 8 ({}): window width within about [0.075, 0.105] rad, increasing with ω0",
                    d.label
                ),
                format!(
                    "width ∈ [{a:.4}, {b:.4}] rad; smallest step to the next ω0 {step:+.2e} rad"
                ),
                a >= 0.075 - ABOUT_WIDTH && b <= 0.105 + ABOUT_WIDTH && step > 0.0,
            );
        }

        // 8. Fig. 9: time in window.
        for d in self.dismounts() {
            let times: Vec<f64> = d.windows.iter().map(Window::time_in_window_s).collect();
            let (a, b) = span(times.iter().copied());
            let step = max_step(&times);
            claim(
                &format!("8a-{}", d.label),
                &format!(
                    "Fig. 9 ({}): time in window within about [0.005, 0.015] s, decreasing with ω0",
                    d.label
                ),
                format!("time ∈ [{a:.5}, {b:.5}] s; largest step to the next ω0 {step:+.2e} s"),
                a >= 0.005 - ABOUT_TIME && b <= 0.015 + ABOUT_TIME && step < 0.0,
            );
        }
        let overlap = self.overlap_advantage();
        claim(
            "8b",
            "Fig. 9: where the ω0 ranges overlap, the single's time in window is the longer",
            match overlap {
                Some((lo, hi, gap)) => format!(
                    "overlap ω0 ∈ [{lo:.3}, {hi:.3}] rad/s; smallest single − double time {gap:+.5} s"
                ),
                None => "the ranges do not overlap".to_string(),
            },
            overlap.is_some_and(|(_, _, gap)| gap > 0.0),
        );
        out
    }

    /// Over the overlap of both `ω0` ranges, the smallest (single − double)
    /// time in window, comparing windows recomputed at the same `ω0`.
    fn overlap_advantage(&self) -> Option<(f64, f64, f64)> {
        let (s_lo, s_hi) = self.single.problem.omega0_range();
        let (d_lo, d_hi) = self.double.problem.omega0_range();
        let (lo, hi) = (s_lo.max(d_lo), s_hi.min(d_hi));
        if lo > hi {
            return None;
        }
        let settings = WindowSettings::default();
        let gap = crate::window::linspace(lo, hi, 21).into_iter().map(|w0| {
            let t = |d: &DismountFigures| {
                crate::window::window(
                    &Touchdown::from_omega0(&d.problem, self.rule, w0),
                    &settings,
                )
                .time_in_window_s()
            };
            t(&self.single) - t(&self.double)
        });
        Some((lo, hi, span(gap).0))
    }
}

/// "About" in docs/model.md's envelopes: the figures' axes are read off a
/// transcript, so an envelope edge is taken as known to half of one minor
/// grid division of its axis (θi axis ticks 0.02 rad, ωi 0.2 rad/s, Jx 20 N s,
/// Jy 5 N s, width 0.005 rad, time 0.001 s).
pub(super) const ABOUT_THETA: f64 = 0.01;
pub(super) const ABOUT_OMEGA: f64 = 0.1;
pub(super) const ABOUT_JX: f64 = 10.0;
pub(super) const ABOUT_JY: f64 = 2.5;
pub(super) const ABOUT_WIDTH: f64 = 0.0025;
pub(super) const ABOUT_TIME: f64 = 0.0005;

/// Largest difference between consecutive values (negative = strictly
/// decreasing).
fn max_step(xs: &[f64]) -> f64 {
    span(xs.windows(2).map(|p| p[1] - p[0])).1
}

/// Smallest difference between consecutive values (positive = strictly
/// increasing).
fn min_step(xs: &[f64]) -> f64 {
    span(xs.windows(2).map(|p| p[1] - p[0])).0
}
