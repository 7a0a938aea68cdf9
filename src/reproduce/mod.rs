//! Reproduction of the paper's Figs. 4–9 for both dismounts, and the check of
//! every item of docs/model.md §8 ("What reproduced means") against what this model
//! computes.

pub mod flight;

use std::fmt::Write as _;

use serde::Serialize;

use crate::balance::BalanceRule;
use crate::body::{Shape, ShapeInertia};
use crate::charts;
use crate::model::{Evaluation, Touchdown};
use crate::output;
use crate::plot::{self, span, Chart, Corner, PlotError, Series, Style};
use crate::problem::Problem;
use crate::window::{band, Window, WindowSettings};

/// `ω0` values per dismount in the reproduction (the `window` default).
pub const OMEGA_STEPS: usize = 101;

/// One dismount's band and the model's state on both window boundaries.
#[derive(Debug, Clone)]
pub struct DismountFigures {
    /// "single" or "double".
    pub label: &'static str,
    /// The built-in problem.
    pub problem: Problem,
    /// Its band, [`OMEGA_STEPS`] values of `ω0`.
    pub windows: Vec<Window>,
    /// Evaluations at `θ0_min` (fall-forward boundary), one per window that
    /// has an interval, in `ω0` order.
    pub forward: Vec<Evaluation>,
    /// Evaluations at `θ0_max` (fall-backward boundary).
    pub backward: Vec<Evaluation>,
    /// Evaluations on a grid inside every window (for claim 4's "most").
    pub interior: Vec<Evaluation>,
}

impl DismountFigures {
    /// The band and the boundary evaluations of one dismount.
    pub fn compute(label: &'static str, problem: Problem, rule: BalanceRule) -> DismountFigures {
        let windows = band(&problem, rule, OMEGA_STEPS, &WindowSettings::default());
        let mut forward = Vec::new();
        let mut backward = Vec::new();
        let mut interior = Vec::new();
        for w in &windows {
            let (Some(first), Some(last)) = (w.intervals.first(), w.intervals.last()) else {
                continue;
            };
            let td = Touchdown::new(&problem, rule, w.icm_kg_m2, w.omega0_rad_s);
            forward.extend(td.evaluate(first.theta0_min_rad));
            backward.extend(td.evaluate(last.theta0_max_rad));
            for iv in &w.intervals {
                // 21 interior points, ends excluded.
                for k in 1..=21 {
                    let t = iv.theta0_min_rad + iv.width_rad() * k as f64 / 22.0;
                    interior.extend(td.evaluate(t));
                }
            }
        }
        DismountFigures {
            label,
            problem,
            windows,
            forward,
            backward,
            interior,
        }
    }

    fn boundaries(&self) -> impl Iterator<Item = &Evaluation> {
        self.forward.iter().chain(&self.backward)
    }
}

/// Both dismounts.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The balance rule used.
    pub rule: BalanceRule,
    /// The single backward somersault.
    pub single: DismountFigures,
    /// The double backward somersault.
    pub double: DismountFigures,
}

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
    /// Both built-in dismounts with `rule`.
    pub fn compute(rule: BalanceRule) -> Reproduction {
        let single = Problem::builtin("paper-single").expect("built in");
        let double = Problem::builtin("paper-double").expect("built in");
        Reproduction {
            rule,
            single: DismountFigures::compute("single", single, rule),
            double: DismountFigures::compute("double", double, rule),
        }
    }

    /// Single, then double.
    pub fn dismounts(&self) -> [&DismountFigures; 2] {
        [&self.single, &self.double]
    }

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
const ABOUT_THETA: f64 = 0.01;
const ABOUT_OMEGA: f64 = 0.1;
const ABOUT_JX: f64 = 10.0;
const ABOUT_JY: f64 = 2.5;
const ABOUT_WIDTH: f64 = 0.0025;
const ABOUT_TIME: f64 = 0.0005;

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

/// Points of `s` on each joint-space line of Fig. 3 (ends included).
pub const FIG3_STEPS: usize = 41;

/// One straight joint-space line of the `paper-gymnast` body, sampled.
#[derive(Debug, Clone)]
pub struct BodyLine {
    /// Legend text, e.g. "straight → pike".
    pub label: String,
    /// The shape at `s = 0`.
    pub from: Shape,
    /// The shape at `s = 1`.
    pub to: Shape,
    /// `(s, body evaluation)` at [`FIG3_STEPS`] values of `s` in `[0, 1]`.
    pub points: Vec<(f64, ShapeInertia)>,
}

/// How far a [`BodyLine`] lies from the paper's `r(Icm)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineComparison {
    /// Smallest and largest `Icm` on the line (kg m²).
    pub icm_range: (f64, f64),
    /// Samples whose `Icm` lies inside the paper's range (ends included).
    pub inside: usize,
    /// All samples.
    pub samples: usize,
    /// Smallest and largest `s` of the samples outside the paper's range;
    /// `(∞, −∞)` if none.
    pub s_outside: (f64, f64),
    /// Largest `|r_body − r_paper|` over the samples inside (m); NaN if none.
    pub max_abs_m: f64,
    /// Mean `|r_body − r_paper|` over the samples inside (m); NaN if none.
    pub mean_abs_m: f64,
}

/// Fig. 3: the paper's `r(Icm)` (the built-in `radius_curve` of
/// `paper-single`/`paper-double`) beside the `paper-gymnast` body's `r(Icm)`
/// along straight → pike and straight → arms up. Comparisons, not claims.
#[derive(Debug, Clone)]
pub struct Fig3 {
    /// The paper's curve, `[Icm (kg m²), r (m)]` points (piecewise linear).
    pub paper_curve: Vec<[f64; 2]>,
    /// The paper's gymnast, whose `radius_m` interpolates `paper_curve`.
    pub paper: crate::problem::Gymnast,
    /// Straight → pike, then straight → arms up.
    pub lines: Vec<BodyLine>,
    /// The body's named shapes (tuck, pike, layout, arms up) evaluated.
    pub shapes: Vec<(String, ShapeInertia)>,
}

impl Fig3 {
    /// From the built-in problems `paper-double` (curve) and `paper-gymnast`
    /// (body and shapes).
    pub fn compute() -> Fig3 {
        let paper = Problem::builtin("paper-double").expect("built in").gymnast;
        let gymnast = Problem::builtin("paper-gymnast").expect("built in");
        let pb = gymnast.body.expect("paper-gymnast has a body");
        let shape = |name: &str| {
            pb.shapes
                .iter()
                .find(|s| s.name == name)
                .map(|s| s.shape)
                .expect("paper-gymnast shape")
        };
        let straight = Shape::STRAIGHT;
        let lines = [
            ("straight → pike", shape("pike")),
            ("straight → arms up", shape("arms_up")),
        ]
        .into_iter()
        .map(|(label, to)| {
            let points = crate::window::linspace(0.0, 1.0, FIG3_STEPS)
                .into_iter()
                .map(|s| {
                    let l = |a: f64, b: f64| a + s * (b - a);
                    let at = Shape::new(
                        l(straight.hip_flexion_rad, to.hip_flexion_rad),
                        l(straight.knee_flexion_rad, to.knee_flexion_rad),
                        l(straight.shoulder_flexion_rad, to.shoulder_flexion_rad),
                    );
                    (s, pb.body.evaluate(&at))
                })
                .collect();
            BodyLine {
                label: label.to_string(),
                from: straight,
                to,
                points,
            }
        })
        .collect();
        let mut shapes = pb
            .shapes
            .iter()
            .map(|s| (s.name.clone(), pb.body.evaluate(&s.shape)))
            .collect::<Vec<_>>();
        // Most tucked first.
        shapes.sort_by(|a, b| a.1.icm_kg_m2.total_cmp(&b.1.icm_kg_m2));
        Fig3 {
            paper_curve: paper.radius_curve.clone(),
            paper,
            lines,
            shapes,
        }
    }

    /// The paper's `Icm` range: its curve's first and last `Icm` (kg m²).
    pub fn paper_range(&self) -> (f64, f64) {
        span(self.paper_curve.iter().map(|p| p[0]))
    }

    /// `line` against the paper's curve, over the samples inside its range.
    pub fn compare(&self, line: &BodyLine) -> LineComparison {
        let (lo, hi) = self.paper_range();
        let diffs: Vec<f64> = line
            .points
            .iter()
            .filter(|(_, e)| (lo..=hi).contains(&e.icm_kg_m2))
            .map(|(_, e)| (e.r_m - self.paper.radius_m(e.icm_kg_m2)).abs())
            .collect();
        let n = diffs.len();
        LineComparison {
            icm_range: span(line.points.iter().map(|(_, e)| e.icm_kg_m2)),
            inside: n,
            s_outside: span(
                line.points
                    .iter()
                    .filter(|(_, e)| !(lo..=hi).contains(&e.icm_kg_m2))
                    .map(|(s, _)| *s),
            ),
            samples: line.points.len(),
            max_abs_m: if n == 0 {
                f64::NAN
            } else {
                span(diffs.iter().copied()).1
            },
            mean_abs_m: if n == 0 {
                f64::NAN
            } else {
                diffs.iter().sum::<f64>() / n as f64
            },
        }
    }

    /// The chart: `r` against `Icm`, axes fitted.
    pub fn chart(&self) -> Chart {
        let mut series = vec![line(
            "paper, Fig. 3 (radius_curve of paper-single/-double)".to_string(),
            self.paper_curve.iter().map(|p| (p[0], p[1])).collect(),
            0,
            Style::Line,
        )];
        for (k, l) in self.lines.iter().enumerate() {
            series.push(line(
                format!("paper-gymnast body, {}", l.label),
                l.points.iter().map(|(_, e)| (e.icm_kg_m2, e.r_m)).collect(),
                k + 1,
                Style::Line,
            ));
        }
        let names: Vec<&str> = self.shapes.iter().map(|(n, _)| n.as_str()).collect();
        series.push(line(
            format!("paper-gymnast shapes ({})", names.join(", ")),
            self.shapes
                .iter()
                .map(|(_, e)| (e.icm_kg_m2, e.r_m))
                .collect(),
            3,
            Style::Points,
        ));
        Chart {
            title: "Fig. 3 — ankle-to-CM distance r against Icm".into(),
            x_label: "Icm (kg m²)".into(),
            y_label: "r, ankle to CM (m)".into(),
            x_range: None,
            y_range: None,
            series,
            legend: Corner::LowerRight,
        }
    }

    /// The REPORT.md section (heading included).
    fn report_section(&self, s: &mut String) {
        let (lo, hi) = self.paper_range();
        let _ = writeln!(
            s,
            "\n## Fig. 3: the paper's r(Icm) and the paper-gymnast body\n"
        );
        let _ = writeln!(
            s,
            "[`fig3.svg`](fig3.svg): the paper's r(Icm) (the built-in `radius_curve` of `paper-single` and \
             `paper-double`, Icm ∈ [{lo}, {hi}] kg m²) beside the `paper-gymnast` de Leva body's r(Icm) along \
             two straight lines in joint space (hip, knee, shoulder flexion), {FIG3_STEPS} values of s each. \
             |Δr| = |r_body − r_paper| over the samples whose Icm lies inside the paper's range. \
             These are comparisons, not claims.\n"
        );
        let _ = writeln!(
            s,
            "| line (rad) | Icm covered (kg m²) | samples inside [{lo}, {hi}] | largest \\|Δr\\| (m) | mean \\|Δr\\| (m) |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        for l in &self.lines {
            let c = self.compare(l);
            let a = |sh: &Shape| {
                format!(
                    "({}, {}, {})",
                    sh.hip_flexion_rad, sh.knee_flexion_rad, sh.shoulder_flexion_rad
                )
            };
            let _ = writeln!(
                s,
                "| {} {} → {} | [{:.3}, {:.3}] | {} of {} ({}) | {:.4} | {:.4} |",
                l.label,
                a(&l.from),
                a(&l.to),
                c.icm_range.0,
                c.icm_range.1,
                c.inside,
                c.samples,
                if c.inside == c.samples {
                    "none outside".to_string()
                } else {
                    format!(
                        "{} outside, s ∈ [{:.3}, {:.3}]",
                        c.samples - c.inside,
                        c.s_outside.0,
                        c.s_outside.1
                    )
                },
                c.max_abs_m,
                c.mean_abs_m
            );
        }
        let _ = writeln!(
            s,
            "\n| paper-gymnast shape | Icm (kg m²) | r (m) | paper's r at this Icm (m) |"
        );
        let _ = writeln!(s, "|---|---|---|---|");
        for (name, e) in &self.shapes {
            let inside = (lo..=hi).contains(&e.icm_kg_m2);
            let _ = writeln!(
                s,
                "| {name} | {:.3} | {:.4} | {} |",
                e.icm_kg_m2,
                e.r_m,
                if inside {
                    format!("{:.4}", self.paper.radius_m(e.icm_kg_m2))
                } else {
                    "outside the paper's range".to_string()
                }
            );
        }
        let _ = writeln!(s, "\n![Fig. 3](fig3.svg)");
    }
}

/// The names of the files `landing reproduce` writes ([`files`], in its
/// order), known before anything is computed so that the output folder can
/// be checked first.
pub const FILES: [&str; 11] = [
    "windows-single.csv",
    "windows-double.csv",
    "boundaries.csv",
    "fig3.svg",
    "fig4.svg",
    "fig5.svg",
    "fig6.svg",
    "fig7.svg",
    "fig8.svg",
    "fig9.svg",
    "REPORT.md",
];

/// Everything `landing reproduce` writes: `(file name, contents)`, named as
/// [`FILES`], built in memory first so that a failure leaves no partial
/// output.
pub fn files(
    main: &Reproduction,
    other: &Reproduction,
) -> Result<Vec<(String, String)>, PlotError> {
    let mut out = Vec::new();
    for d in main.dismounts() {
        out.push((
            format!("windows-{}.csv", d.label),
            output::windows_csv(&d.windows),
        ));
    }
    out.push(("boundaries.csv".to_string(), boundaries_csv(main)));
    let fig3 = Fig3::compute();
    out.push((
        "fig3.svg".to_string(),
        plot::svg(&[fig3.chart()], (900, 620))?,
    ));
    for (name, chart) in figures(main) {
        out.push((name, chart?));
    }
    let flown = flight::fly_paper_dismounts();
    out.push(("REPORT.md".to_string(), report(main, other, &fig3, &flown)));
    Ok(out)
}

/// Figs. 5–7 data: the model's state on both boundaries of every window.
pub fn boundaries_csv(r: &Reproduction) -> String {
    let header = [
        "dismount",
        "boundary",
        "omega0_rad_s",
        "icm_kg_m2",
        "r_m",
        "theta0_rad",
        "theta_i_rad",
        "omega_i_rad_s",
        "impulse_x_n_s",
        "impulse_y_n_s",
        "theta_f_rad",
    ];
    let mut rows: Vec<Vec<String>> = Vec::new();
    for d in r.dismounts() {
        for (name, evals) in [("theta0_min", &d.forward), ("theta0_max", &d.backward)] {
            for e in evals {
                rows.push(vec![
                    d.label.to_string(),
                    name.to_string(),
                    crate::fmt::num(e.omega0_rad_s),
                    crate::fmt::num(e.icm_kg_m2),
                    crate::fmt::num(e.r_m),
                    crate::fmt::num(e.theta0_rad),
                    crate::fmt::num(e.theta_i_rad),
                    crate::fmt::num(e.omega_i_rad_s),
                    crate::fmt::num(e.impulse_x_n_s),
                    crate::fmt::num(e.impulse_y_n_s),
                    e.theta_f_rad.map(crate::fmt::num).unwrap_or_default(),
                ]);
            }
        }
    }
    output::csv_text(&header, rows)
}

fn line(label: String, points: Vec<(f64, f64)>, colour: usize, style: Style) -> Series {
    Series {
        label,
        points,
        colour,
        style,
    }
}

/// Figs. 4–9 as SVG documents.
pub fn figures(r: &Reproduction) -> Vec<(String, Result<String, PlotError>)> {
    let size = (900, 620);
    let ds = r.dismounts();
    let mut figs = Vec::new();

    // Fig. 4: bands of landing windows and static windows in (θ0, ω0).
    let s4 = ds
        .iter()
        .enumerate()
        .flat_map(|(k, d)| {
            let mut s = charts::band_series(d.label, k, &d.windows, true);
            s.extend(charts::static_series(d.label, k, &d.windows));
            s
        })
        .collect();
    figs.push((
        "fig4.svg",
        vec![Chart {
            x_range: Some((-0.4, 0.1)),
            y_range: Some((5.0, 20.0)),
            legend: Corner::LowerLeft,
            ..charts::band_chart(
                &format!("Fig. 4 — landing windows ({} rule)", r.rule.as_str()),
                s4,
            )
        }],
    ));

    // Figs. 5–7: post-impact state and impulses on the boundaries, against θ0.
    let on_boundaries = |f: fn(&Evaluation) -> f64| {
        let mut s = Vec::new();
        for (k, d) in ds.iter().enumerate() {
            s.push(line(
                format!("{} θ0_min boundary", d.label),
                d.forward.iter().map(|e| (e.theta0_rad, f(e))).collect(),
                k,
                Style::Line,
            ));
            s.push(line(
                format!("{} θ0_max boundary", d.label),
                d.backward.iter().map(|e| (e.theta0_rad, f(e))).collect(),
                k,
                Style::Dashed,
            ));
        }
        s
    };
    let chart = |title: &str, y: &str, yr: (f64, f64), series| Chart {
        title: title.into(),
        x_label: "θ0 (rad)".into(),
        y_label: y.into(),
        x_range: Some((-0.4, 0.0)),
        y_range: Some(yr),
        series,
        legend: Corner::UpperLeft,
    };
    figs.push((
        "fig5.svg",
        vec![chart(
            "Fig. 5 — post-impact θi",
            "θi (rad)",
            (-0.06, 0.16),
            on_boundaries(|e| e.theta_i_rad),
        )],
    ));
    figs.push((
        "fig6.svg",
        vec![chart(
            "Fig. 6 — post-impact ωi",
            "ωi (rad/s)",
            (-1.2, 0.2),
            on_boundaries(|e| e.omega_i_rad_s),
        )],
    ));
    figs.push((
        "fig7.svg",
        vec![
            chart(
                "Fig. 7 — x impulse Jx",
                "Jx (N s)",
                (-180.0, -40.0),
                on_boundaries(|e| e.impulse_x_n_s),
            ),
            chart(
                "Fig. 7 — y impulse Jy",
                "Jy (N s)",
                (500.0, 530.0),
                on_boundaries(|e| e.impulse_y_n_s),
            ),
        ],
    ));

    // Figs. 8–9: width and time in window against ω0, on the paper's axes.
    let bands: Vec<(&str, &[Window])> =
        ds.iter().map(|d| (d.label, d.windows.as_slice())).collect();
    let fixed = |chart: Chart, y_range: (f64, f64)| Chart {
        x_range: Some((5.0, 20.0)),
        y_range: Some(y_range),
        ..chart
    };
    figs.push((
        "fig8.svg",
        vec![fixed(
            charts::against_omega0(
                "Fig. 8 — window width θ0_max − θ0_min",
                "θ0_max − θ0_min (rad)",
                &bands,
                Window::width_rad,
            ),
            (0.075, 0.105),
        )],
    ));
    figs.push((
        "fig9.svg",
        vec![fixed(
            charts::against_omega0(
                "Fig. 9 — time in window",
                "time (s)",
                &bands,
                Window::time_in_window_s,
            ),
            (0.005, 0.015),
        )],
    ));

    figs.into_iter()
        .map(|(name, panels)| {
            let w = size.0 * panels.len() as u32;
            (name.to_string(), plot::svg(&panels, (w, size.1)))
        })
        .collect()
}

/// `REPORT.md`: every claim beside the number computed, for the main rule,
/// then the same checks under the other rule for comparison.
/// `flown` is the flight section's data ([`flight::fly_paper_dismounts`]);
/// an error there is written into the section, not raised.
pub fn report(
    main: &Reproduction,
    other: &Reproduction,
    fig3: &Fig3,
    flown: &Result<[flight::FlownDismount; 2], flight::FlightReproductionError>,
) -> String {
    let mut s = String::new();
    let claims = main.claims();
    let held = claims.iter().filter(|c| c.holds).count();
    let _ = writeln!(s, "# Reproduction of Sheets & Hubbard (2007), Figs. 4–9\n");
    let _ = writeln!(
        s,
        "Written by `landing reproduce` from the built-in problems `paper-single` and `paper-double` \
         (Tables 1–2, Fig. 3 curve of docs/model.md), {} values of ω0 per dismount over [H/Imax, H/Imin]. \
         The claims are docs/model.md \"What reproduced means\"; \"about\" in an envelope is taken as half a \
         minor grid division of the figure's axis (θi ±{ABOUT_THETA} rad, ωi ±{ABOUT_OMEGA} rad/s, \
         Jx ±{ABOUT_JX} N s, Jy ±{ABOUT_JY} N s, width ±{ABOUT_WIDTH} rad, time ±{ABOUT_TIME} s).\n",
        OMEGA_STEPS
    );
    let _ = writeln!(
        s,
        "## Balance rule `{}` (the default): {held} of {} claims hold\n",
        main.rule.as_str(),
        claims.len()
    );
    claims_table(&mut s, &claims);
    let oc = other.claims();
    let _ = writeln!(
        s,
        "\n## For comparison, balance rule `{}`: {} of {} claims hold\n",
        other.rule.as_str(),
        oc.iter().filter(|c| c.holds).count(),
        oc.len()
    );
    let _ = writeln!(
        s,
        "docs/model.md expects this rule to give visibly narrower double-somersault windows than the paper plots.\n"
    );
    claims_table(&mut s, &oc);
    let _ = writeln!(
        s,
        "\n## Figures and data (balance rule `{}`)\n",
        main.rule.as_str()
    );
    for (f, what) in [
        (
            "fig3.svg",
            "Fig. 3, the paper's r(Icm) beside the paper-gymnast body's (section below)",
        ),
        (
            "fig4.svg",
            "Fig. 4, bands of landing windows with the static windows",
        ),
        ("fig5.svg", "Fig. 5, post-impact θi on both boundaries"),
        ("fig6.svg", "Fig. 6, post-impact ωi on both boundaries"),
        ("fig7.svg", "Fig. 7, impulses Jx and Jy on both boundaries"),
        ("fig8.svg", "Fig. 8, window width against ω0"),
        ("fig9.svg", "Fig. 9, time in window against ω0"),
        (
            "windows-single.csv",
            "the single's windows (the `landing window` CSV)",
        ),
        ("windows-double.csv", "the double's windows"),
        (
            "boundaries.csv",
            "the model's state on both boundaries (Figs. 5–7 data)",
        ),
    ] {
        let _ = writeln!(s, "- [`{f}`]({f}): {what}");
    }
    let _ = writeln!(s, "\n![Fig. 4](fig4.svg)");
    fig3.report_section(&mut s);
    match flown {
        Ok(f) => flight::report_section(f, &mut s),
        Err(e) => {
            let _ = writeln!(s, "\n## Flight\n\nNot computed: {e}.");
        }
    }
    s
}

fn claims_table(s: &mut String, claims: &[Claim]) {
    let _ = writeln!(s, "| # | the paper (docs/model.md) | this run | holds |");
    let _ = writeln!(s, "|---|---|---|---|");
    for c in claims {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            c.id,
            c.claim,
            c.computed,
            if c.holds { "yes" } else { "**no**" }
        );
    }
}
