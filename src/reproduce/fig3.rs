//! Fig. 3: the paper's `r(Icm)` line beside the `paper-gymnast` body's
//! joint-space lines (docs/model.md §7, §10.6).

use std::fmt::Write as _;

use crate::body::{Shape, ShapeInertia};
use crate::plot::{span, Chart, Corner, Style};
use crate::problem::Problem;

use super::figures::line;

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
    pub(super) fn report_section(&self, s: &mut String) {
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
