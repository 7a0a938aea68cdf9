//! The touchdown line's `r(Icm)` on a segment body, as the exact body gives
//! it (issue 23, item 3).
//!
//! Along the line (`s ∈ [0, 1]`, [`super::ProblemBody::shape_at`]) the
//! body's `Icm(s)` and `r(s)` are analytic (sums of products of sines and
//! cosines of angles linear in `s`). They are tabulated at the dense
//! table's nodes (the gymnast's `radius_curve`, exact body values) with
//! their first and second derivatives in `s`, taken from a piecewise
//! Chebyshev series of the body along the line ([`crate::flight::cheb`]:
//! degree 16 on each of `K` equal panels, `K` doubled until the tail
//! estimate is below [`SERIES_TOLERANCE`]). Between two nodes each is the
//! quintic Hermite interpolant of those three numbers at both ends, whose
//! error is at most `h⁶ max|f⁽⁶⁾| / 46080` (`h = 1/2048`: about 3e-25 times
//! the sixth derivative). `r(Icm)` is `r(s(Icm))`, with `s(Icm)` found by
//! Newton's method on the interval's quintic `Icm(s)` from a cubic guess
//! (one step, rarely two): a binary search and some 50 flops a call, no
//! allocation, so the window band keeps its speed.
//!
//! The flight lands on the exact body; with linear interpolation of the
//! same table the landing model's `r` differed from it by up to 1.4e-8 m
//! (about 1e-8–1e-7 J of margin), enough to flip a verdict at a window
//! edge. The tests check this `r(Icm)` against the exact body at 20 480
//! points of every built-in and example body's line: within
//! [`RADIUS_LINE_ERROR_M`].

use crate::flight::cheb::{Kind, Table};

/// Bound on `|r(Icm) − r_exact(Icm)|` (m) that the tests check on every
/// built-in and example body (measured: about 1e-15 m, the rounding of the
/// body's own `r`).
pub const RADIUS_LINE_ERROR_M: f64 = 1e-13;

/// Tail tolerance of the series (kg m² for `Icm`, m for `r`): near the
/// rounding of the body's own evaluation, which the series cannot beat.
const SERIES_TOLERANCE: f64 = 1e-14;

/// Most Newton steps per call (two or three suffice from the linear guess;
/// the cap only bounds a line whose `Icm` barely changes in an interval).
const MAX_STEPS: usize = 6;

/// A Newton step (in the interval's own `t ∈ [0, 1]`) after which the
/// iterate is converged: the error left is about `κ δ²` for a step `δ`,
/// with `κ = h |Icm''| / (2 |Icm'|)` (in `t`; ~1e-3 on the bodies tested),
/// so below 1e-15 in `t` (5e-19 in `s`) after a step of 1e-6. From the
/// guess (`t` off by ~`κ³`) that is the first step.
const CONVERGED_STEP: f64 = 1e-6;

/// `Icm(s)` and `r(s)` along a touchdown line: at each node of the gymnast's
/// `radius_curve` (same order), `s` and the derivatives in `s`.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiusLine {
    /// `s` at each node.
    s_nodes: Vec<f64>,
    /// `[dIcm/ds, d²Icm/ds², dr/ds, d²r/ds²]` at each node.
    slopes: Vec<[f64; 4]>,
}

/// Monomial coefficients on `t ∈ [0, 1]` of the quintic with value `p`,
/// first derivative `d` and second derivative `a` (in `t`) at `t = 0` and
/// `t = 1`.
#[inline]
fn quintic(p: [f64; 2], d: [f64; 2], a: [f64; 2]) -> [f64; 6] {
    let gap = p[1] - p[0] - d[0] - 0.5 * a[0];
    let dd = d[1] - d[0] - a[0];
    let da = a[1] - a[0];
    [
        p[0],
        d[0],
        0.5 * a[0],
        10.0 * gap - 4.0 * dd + 0.5 * da,
        -15.0 * gap + 7.0 * dd - da,
        6.0 * gap - 3.0 * dd + 0.5 * da,
    ]
}

/// `Σ c_j t^j`, by Estrin's scheme (pairs, then `t²`: a shorter chain of
/// dependent operations than Horner's, on the hot path of every window).
#[inline]
fn poly(c: &[f64; 6], t: f64) -> f64 {
    let t2 = t * t;
    (c[0] + c[1] * t) + t2 * ((c[2] + c[3] * t) + t2 * (c[4] + c[5] * t))
}

/// `d/dt Σ c_j t^j`, likewise.
#[inline]
fn slope(c: &[f64; 6], t: f64) -> f64 {
    let t2 = t * t;
    (c[1] + 2.0 * c[2] * t) + t2 * ((3.0 * c[3] + 4.0 * c[4] * t) + t2 * (5.0 * c[5]))
}

impl RadiusLine {
    /// The line of `body_at(s) = [Icm(s), r(s)]` through the nodes `s_nodes`
    /// (those of the gymnast's `radius_curve`); `None` if the series does
    /// not converge (not met on an analytic body).
    pub(crate) fn new(body_at: impl Fn(f64) -> [f64; 2], s_nodes: Vec<f64>) -> Option<Self> {
        let series = Table::build(body_at, [Kind::Value, Kind::Value], SERIES_TOLERANCE);
        if !series.converged {
            return None;
        }
        let slopes = s_nodes
            .iter()
            .map(|&s| {
                let [_, di, ddi] = series.with_derivatives(0, s);
                let [_, dr, ddr] = series.with_derivatives(1, s);
                [di, ddi, dr, ddr]
            })
            .collect();
        Some(RadiusLine { s_nodes, slopes })
    }

    /// `s` at each node of the gymnast's `radius_curve`.
    pub fn s_nodes(&self) -> &[f64] {
        &self.s_nodes
    }

    /// `(s, r)` at `icm_kg_m2`, for `curve` the gymnast's `radius_curve`
    /// (sorted by `Icm`; the nodes of this line) and `icm_kg_m2` inside it
    /// (the caller clamps at the ends and handles NaN).
    #[inline]
    pub(crate) fn locate(&self, curve: &[[f64; 2]], icm_kg_m2: f64) -> (f64, f64) {
        let n = curve.len().min(self.s_nodes.len()).min(self.slopes.len());
        if n < 2 {
            let s = self.s_nodes.first().copied().unwrap_or(0.0);
            return (s, curve.first().map_or(f64::NAN, |p| p[1]));
        }
        let k = curve.partition_point(|p| p[0] <= icm_kg_m2).clamp(1, n - 1);
        let ([i0, r0], [i1, r1]) = (curve[k - 1], curve[k]);
        let (s0, s1) = (self.s_nodes[k - 1], self.s_nodes[k]);
        let ([di0, ddi0, dr0, ddr0], [di1, ddi1, dr1, ddr1]) = (self.slopes[k - 1], self.slopes[k]);
        let h = s1 - s0;
        let h2 = h * h;
        // Icm(t) − Icm on the interval, s = s0 + t h.
        let mut f = quintic([i0, i1], [h * di0, h * di1], [h2 * ddi0, h2 * ddi1]);
        f[0] -= icm_kg_m2;
        // The guess: the cubic Hermite interpolant of the inverse, t(u) for
        // u the linear guess, with slopes dt/du = ΔIcm / (h Icm') at the
        // ends (off by ~κ³ rather than ~κ: one Newton step is then enough).
        let u = ((icm_kg_m2 - i0) / (i1 - i0)).clamp(0.0, 1.0);
        let (m0, m1) = ((i1 - i0) / f[1], (i1 - i0) / (h * di1));
        let guess = u + u * (1.0 - u) * ((1.0 - u) * (m0 - 1.0) - u * (m1 - 1.0));
        let mut t = if guess.is_finite() {
            guess.clamp(0.0, 1.0)
        } else {
            u
        };
        for _ in 0..MAX_STEPS {
            let step = poly(&f, t) / slope(&f, t);
            if !step.is_finite() {
                break;
            }
            t = (t - step).clamp(0.0, 1.0);
            if step.abs() < CONVERGED_STEP {
                break;
            }
        }
        let r = quintic([r0, r1], [h * dr0, h * dr1], [h2 * ddr0, h2 * ddr1]);
        (s0 + t * h, poly(&r, t))
    }
}

/// Why a touchdown line is refused ([`tabulate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LineDefect {
    /// `Icm(s)` is not strictly monotone: `(s, Icm)` at two neighbouring
    /// nodes, in the table's order, the second not beyond the first.
    NotMonotone([(f64, f64); 2]),
    /// `r(s)` does not exceed the longer foot length at a node.
    ShortRadius {
        /// Where on the line.
        s: f64,
        /// `Icm` there (kg m²).
        icm_kg_m2: f64,
        /// `r` there (m).
        r_m: f64,
    },
    /// The series did not converge (not met on an analytic body).
    Series,
}

/// The touchdown line of `body` as the gymnast's `radius_curve` (its
/// [`super::body::TABLE_POINTS`] nodes evenly spaced in `s`, ends
/// included, sorted by `Icm`) and its [`RadiusLine`], checked: `Icm(s)`
/// strictly monotone at the nodes and `r(s)` beyond `max_foot_m`. A
/// one-shape line (a rigid flight's) is one node and no `RadiusLine`.
pub(crate) fn tabulate(
    body: &super::ProblemBody,
    max_foot_m: f64,
) -> Result<(Vec<[f64; 2]>, Option<RadiusLine>), LineDefect> {
    let n = if body.one_shape() {
        1
    } else {
        super::body::TABLE_POINTS
    };
    let mut nodes: Vec<(f64, [f64; 2])> = (0..n)
        .map(|k| {
            let s = if n == 1 {
                0.0
            } else {
                k as f64 / (n - 1) as f64
            };
            let e = body.evaluate_at(s);
            (s, [e.icm_kg_m2, e.r_m])
        })
        .collect();
    if nodes[n - 1].1[0] <= nodes[0].1[0] {
        nodes.reverse();
    }
    if let Some(w) = nodes.windows(2).find(|w| w[1].1[0] <= w[0].1[0]) {
        return Err(LineDefect::NotMonotone([
            (w[0].0, w[0].1[0]),
            (w[1].0, w[1].1[0]),
        ]));
    }
    if let Some((s, [icm, r])) = nodes.iter().find(|(_, p)| p[1] <= max_foot_m) {
        return Err(LineDefect::ShortRadius {
            s: *s,
            icm_kg_m2: *icm,
            r_m: *r,
        });
    }
    let curve = nodes.iter().map(|(_, p)| *p).collect();
    if n == 1 {
        return Ok((curve, None));
    }
    let s_nodes = nodes.iter().map(|(s, _)| *s).collect();
    let line = RadiusLine::new(
        |s| {
            let e = body.evaluate_at(s);
            [e.icm_kg_m2, e.r_m]
        },
        s_nodes,
    )
    .ok_or(LineDefect::Series)?;
    Ok((curve, Some(line)))
}
