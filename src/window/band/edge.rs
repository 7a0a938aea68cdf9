//! One edge followed along the band (docs/model.md §4.5, "Edges"): its
//! prediction by extrapolation in `ω0`, and its refinement, from the
//! margin's tangent or by secant steps.

use crate::model::Tangent;
use crate::roots;

use super::MAX_EDGE_STEPS;

/// An edge followed along the band: `Copy`, its histories inline, as every
/// window of a band updates each edge.
#[derive(Debug, Clone, Copy)]
pub(super) struct TrackedEdge {
    pub(super) rising: bool,
    /// The `θ0` range where the full scan found it.
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// Its last positions `(ω0, θ0)`, oldest first.
    pub(super) history: Recent<3>,
    /// `∂M/∂θ0` at its last two positions where it was measured (J/rad).
    pub(super) slopes: Recent<2>,
    /// The impact root `ωi` at its last positions `(ω0, ωi)`, oldest first:
    /// extrapolated, the warm start of its first evaluation.
    pub(super) roots: Recent<3>,
}

impl TrackedEdge {
    pub(super) fn theta(&self) -> f64 {
        self.history.points().last().map_or(f64::NAN, |p| p.1)
    }

    pub(super) fn predict(&self, w0: f64) -> (f64, f64) {
        let theta = extrapolate(self.history.points(), w0);
        let slope = extrapolate(self.slopes.points(), w0);
        // The margin rises through a rising edge: a slope of the other sign
        // (extrapolated across a kink) is no use.
        let sign_ok = if self.rising {
            slope > 0.0
        } else {
            slope < 0.0
        };
        (theta, if sign_ok { slope } else { f64::NAN })
    }

    pub(super) fn record(&mut self, w0: f64, theta: f64, slope: f64) {
        self.history.push((w0, theta));
        if slope.is_finite() {
            self.slopes.push((w0, slope));
        }
    }

    /// The impact root's guess at its predicted position at `w0`: the
    /// extrapolated root, else the last one (NaN if none).
    pub(super) fn root_guess(&self, w0: f64) -> f64 {
        let guess = extrapolate(self.roots.points(), w0);
        if guess.is_finite() {
            guess
        } else {
            self.roots.points().last().map_or(f64::NAN, |p| p.1)
        }
    }
}

/// The last `K` points `(x, y)` pushed, oldest first.
#[derive(Debug, Clone, Copy)]
pub(super) struct Recent<const K: usize> {
    buf: [(f64, f64); K],
    len: usize,
}

impl<const K: usize> Recent<K> {
    /// No points.
    pub(super) const EMPTY: Self = Recent {
        buf: [(f64::NAN, f64::NAN); K],
        len: 0,
    };

    /// The points, oldest first.
    pub(super) fn points(&self) -> &[(f64, f64)] {
        &self.buf[..self.len]
    }

    /// Append `p`, dropping the oldest point once there are `K`.
    pub(super) fn push(&mut self, p: (f64, f64)) {
        if self.len == K {
            self.buf.copy_within(1.., 0);
            self.len -= 1;
        }
        self.buf[self.len] = p;
        self.len += 1;
    }
}

/// Polynomial extrapolation (degree one less than the points, at most
/// three) of `(x, y)` points to `x`, in Newton's divided-difference form;
/// NaN without points.
fn extrapolate(points: &[(f64, f64)], x: f64) -> f64 {
    match *points {
        [] => f64::NAN,
        [(_, y0)] => y0,
        [(x0, y0), (x1, y1)] => y0 + (y1 - y0) / (x1 - x0) * (x - x0),
        [(x0, y0), (x1, y1), (x2, y2)] => {
            let d01 = (y1 - y0) / (x1 - x0);
            let d12 = (y2 - y1) / (x2 - x1);
            let d012 = (d12 - d01) / (x2 - x0);
            y0 + (x - x0) * (d01 + (x - x1) * d012)
        }
        // Not kept (`TrackedEdge::record` keeps three): the last three.
        [.., a, b, c] => extrapolate(&[a, b, c], x),
    }
}

/// The edge of `{f > 0}` near `predicted` (rising: `f ≤ 0` below it, `> 0`
/// above) in `[lo, hi]`, by secant steps from `predicted` with a first slope
/// `slope` (NaN: unknown), certified by a straddling pair of width at most
/// `tol` (the band's module docs). Returns the edge and the slope `∂f/∂θ` there, or
/// `None` if it did not converge, left `[lo, hi]`, met a non-finite value or
/// saw more than one sign change.
pub(super) fn refine(
    f: &mut impl FnMut(f64) -> f64,
    first: (f64, f64),
    slope: f64,
    rising: bool,
    (lo, hi): (f64, f64),
    tol: f64,
) -> Option<(f64, f64)> {
    let inside = |v: f64| v > 0.0;
    // The direction from a point towards the edge.
    let towards = |v: f64| if inside(v) != rising { 1.0 } else { -1.0 };
    let nudge = 0.25 * tol;
    // The points evaluated, in increasing θ0: on the stack, as this runs
    // for every edge of every window of a band.
    let mut buf = [(0.0f64, 0.0f64); MAX_EDGE_STEPS + 1];
    let mut len = 0usize;
    let mut prev = first;
    if !prev.1.is_finite() {
        return None;
    }
    buf[0] = prev;
    len += 1;
    let mut x = if slope.is_finite() && slope != 0.0 {
        prev.0 - prev.1 / slope
    } else {
        // No slope yet: a probe a micro-radian towards the edge.
        prev.0 + 1e-6 * towards(prev.1)
    };
    for _ in 0..MAX_EDGE_STEPS {
        // Land a little beyond the estimate, so that the next point tends
        // to close the bracket from the other side.
        x = if (x - prev.0).abs() < nudge {
            prev.0 + nudge * towards(prev.1)
        } else {
            x + nudge * (x - prev.0).signum()
        };
        x = x.clamp(lo, hi);
        let fx = f(x);
        if !fx.is_finite() {
            return None;
        }
        // Insertion into the sorted points (at most MAX_EDGE_STEPS + 1), before
        // any at the same θ0, as a binary search for the first `≥ x` would
        // (`x` is finite: clamped, and a non-finite secant step returned).
        let mut at = len;
        while at > 0 && buf[at - 1].0 >= x {
            buf[at] = buf[at - 1];
            at -= 1;
        }
        buf[at] = (x, fx);
        len += 1;
        let points = &buf[..len];
        // Exactly one sign change among the points, in the right direction.
        let mut bracket = None;
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if inside(a.1) != inside(b.1) {
                if inside(b.1) != rising || bracket.is_some() {
                    return None;
                }
                bracket = Some((a, b));
            }
        }
        let next = x - fx * (x - prev.0) / (fx - prev.1);
        if let Some((a, b)) = bracket {
            let secant_slope = (b.1 - a.1) / (b.0 - a.0);
            if b.0 - a.0 <= tol {
                let root = (a.0 - a.1 / secant_slope).clamp(a.0, b.0);
                return Some((root, secant_slope));
            }
            if !(next > a.0 && next < b.0) {
                let root = roots::brent_from(&mut *f, a, b, tol)?;
                return Some((root, secant_slope));
            }
        } else if !next.is_finite() || x == lo || x == hi {
            return None;
        }
        prev = (x, fx);
        x = next;
    }
    None
}

/// The edge of `{M > 0}` near `x0` (rising: `M ≤ 0` below it) from the
/// margin `m0` there and its [`Tangent`], with no further evaluation
/// (docs/model.md §4.5, "Edges"): when the tangent's error bound certifies
/// the signs of the margin at `xe ± tol/4` around the tangent's root `xe`
/// (a bracket of width `tol/2` inside `[lo, hi]`), the bracket's end inside
/// the window (certified to balance), with the slope; else `None`.
pub(super) fn tangent_edge(
    x0: f64,
    m0: f64,
    t: &Tangent,
    rising: bool,
    (lo, hi): (f64, f64),
    tol: f64,
) -> Option<(f64, f64)> {
    let xe = x0 - m0 / t.slope;
    let (a, b) = (xe - 0.25 * tol, xe + 0.25 * tol);
    if a < lo || b > hi || a.is_nan() || b.is_nan() {
        return None;
    }
    // The margin at `y` lies within `bound(y)` of the tangent's value.
    let bound = |y: f64| {
        let d = y - x0;
        if d.abs() <= t.reach {
            t.curvature * d * d + t.spread * d.abs() + t.floor
        } else {
            f64::INFINITY
        }
    };
    let value = |y: f64| m0 + t.slope * (y - x0);
    let (va, vb) = (value(a), value(b));
    let (ba, bb) = (bound(a), bound(b));
    // The bracket's end inside the window is the edge returned: certified to
    // balance, within a quarter of the tolerance of the tangent's root.
    let (certified, inside) = if rising {
        (va < -ba && vb > bb, b)
    } else {
        (va > ba && vb < -bb, a)
    };
    certified.then_some((inside, t.slope))
}

#[cfg(test)]
mod tests {
    use super::extrapolate;

    /// The edge predictor is exact on polynomials of its degree: a quadratic
    /// from three points, a line from two, a constant from one (to rounding:
    /// values of order 1, differences of order 0.01, so 1e-12 is some 10³
    /// ulps of room); with more than three points it uses the last three,
    /// and without any it says so with NaN.
    #[test]
    fn extrapolation_is_exact_on_its_degree_and_uses_the_last_points() {
        let quadratic = |x: f64| 0.3 - 0.02 * x + 0.001 * x * x;
        let at = |xs: &[f64]| xs.iter().map(|&x| (x, quadratic(x))).collect::<Vec<_>>();
        let three = at(&[10.0, 10.01, 10.02]);
        assert!((extrapolate(&three, 10.03) - quadratic(10.03)).abs() < 1e-12);
        let line = |x: f64| 1.0 + 0.5 * x;
        let two = [(2.0, line(2.0)), (2.5, line(2.5))];
        assert!((extrapolate(&two, 3.1) - line(3.1)).abs() < 1e-12);
        assert_eq!(extrapolate(&[(1.0, 4.0)], 7.0), 4.0);
        assert!(extrapolate(&[], 1.0).is_nan());
        // A first point off the quadratic is not used.
        let mut four = vec![(9.99, 100.0)];
        four.extend(three);
        assert!((extrapolate(&four, 10.03) - quadratic(10.03)).abs() < 1e-12);
    }
}
