//! Bracketed 1-D root finding (Brent's `zero`, with a bisection fallback on
//! a verdict) and maximisation (argmin's `BrentOpt`, written out), for the landing
//! windows of `crate::window` and the balance phase's rest angles.

#[cfg(test)]
use argmin::core::{CostFunction, Error, Executor, State};
#[cfg(test)]
use argmin::solver::brent::BrentOpt;

/// Adapts a closure to argmin's `CostFunction`.
#[cfg(test)]
struct Scalar<F: Fn(f64) -> f64>(F);

#[cfg(test)]
impl<F: Fn(f64) -> f64> CostFunction for Scalar<F> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, x: &f64) -> Result<f64, Error> {
        Ok((self.0)(*x))
    }
}

/// A root of `f` in `[lo, hi]`, to within `tol` in `x`, given that `f(lo)`
/// and `f(hi)` do not have the same sign; `None` if they do.
///
/// Brent's method (R. P. Brent, *Algorithms for Minimization without
/// Derivatives*, 1973, ch. 4, procedure `zero`): inverse quadratic
/// interpolation and secant steps, safeguarded by bisection. Written out here
/// rather than driven through argmin's `BrentRoot` (the same algorithm)
/// because it sits on the window search's hot path, where argmin's executor
/// set-up cost more than the function evaluations.
pub fn brent(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> Option<f64> {
    let ends = ((lo, f(lo)), (hi, f(hi)));
    brent_from(f, ends.0, ends.1, tol)
}

/// [`brent`] from two points whose values are already known, `(x, f(x))`:
/// the window band's continuation has them from its secant steps.
pub fn brent_from(
    mut f: impl FnMut(f64) -> f64,
    (lo, f_lo): (f64, f64),
    (hi, f_hi): (f64, f64),
    tol: f64,
) -> Option<f64> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f_lo, f_hi);
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() || !fa.is_finite() || !fb.is_finite() {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            // Interpolate: secant if only two distinct points, else inverse
            // quadratic.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
    }
    Some(b)
}

/// A boundary of `{x : f(x) > 0}` in `[lo, hi]`, given that `f(lo) > 0` and
/// `f(hi) > 0` differ: Brent's method on `f`, or bisection on the verdict
/// where Brent cannot run (a non-finite `f` at an end).
pub fn edge(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> f64 {
    brent(&f, lo, hi, tol).unwrap_or_else(|| bisect(|x| f(x) > 0.0, lo, hi, tol))
}

/// Where `inside` changes value in `[lo, hi]`, by bisection to `tol`, given
/// that it differs at the two ends.
pub fn bisect(inside: impl Fn(f64) -> bool, lo: f64, hi: f64, tol: f64) -> f64 {
    let (mut a, mut b) = (lo, hi);
    let at_a = inside(a);
    while (b - a).abs() > tol {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if inside(m) == at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The maximiser of `f` on `[lo, hi]` (Brent's parabolic/golden-section
/// search; a local maximum where `f` is not unimodal there) and its value.
///
/// The iteration of argmin's `BrentOpt` (`set_tolerance(tol, 1e-14)`, at most
/// 200 iterations) minimising `−f` as its `Executor` runs it, written out:
/// the same arithmetic in the same order, the same choice of the returned
/// point (the first with the lowest cost, as argmin's `IterState::update`
/// keeps it), so the same bits, without the executor's per-call set-up and
/// bookkeeping (a hash map of function counts), which cost about as much
/// as the window's margin evaluations (tested against argmin).
pub fn maximise(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> Option<(f64, f64)> {
    let cost = |x: f64| -f(x);
    let (eps, t) = (tol, 1e-14);
    let two = 2.0;
    let c = (3f64 - 5f64.sqrt()) / 2f64;
    let (mut a, mut b) = (lo, hi);
    let u0 = a + c * (b - a);
    let (mut v, mut w, mut x) = (u0, u0, u0);
    let f0 = cost(u0);
    let (mut fv, mut fw, mut fx) = (f0, f0, f0);
    let (mut e, mut d) = (0.0f64, 0.0f64);
    // argmin's best parameter: replaced on a strictly lower cost, or when
    // both costs are infinite of one sign.
    let mut best: Option<f64> = None;
    let mut best_cost = f64::INFINITY;
    let update = |best: &mut Option<f64>, best_cost: &mut f64, cost: f64, param: f64| {
        if cost < *best_cost
            || (cost.is_infinite()
                && best_cost.is_infinite()
                && cost.is_sign_positive() == best_cost.is_sign_positive())
        {
            *best = Some(param);
            *best_cost = cost;
        }
    };
    update(&mut best, &mut best_cost, fx, x);
    let mut iter = 0u32;
    while iter < 200 && best_cost > f64::NEG_INFINITY {
        let tol = eps * x.abs() + t;
        let m = (a + b) / two;
        if (x - m).abs() <= two * tol - (b - a) / two {
            update(&mut best, &mut best_cost, fx, x);
            break;
        }
        let p = (x - v) * (x - v) * (fx - fw) - (x - w) * (x - w) * (fx - fv);
        let q = two * ((x - w) * (fx - fv) - (x - v) * (fx - fw));
        let (p, q) = if q >= 0.0 { (p, q) } else { (-p, -q) };
        d = if e.abs() <= tol || p < q * (a - x) || p > q * (b - x) || two * p.abs() >= q * e.abs()
        {
            e = if x < m { b } else { a } - x;
            c * e
        } else {
            e = d;
            let d = p / q;
            if x + d - a < two * tol || b - x - d < two * tol {
                (m - x).signum() * tol
            } else {
                d
            }
        };
        let u = x + if d.abs() >= tol { d } else { d.signum() * tol };
        let fu = cost(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if fu <= fv || v == x || v == w {
                v = u;
                fv = fu;
            }
        }
        update(&mut best, &mut best_cost, fx, x);
        iter += 1;
    }
    let x = best?;
    Some((x, f(x)))
}

/// [`maximise`] through argmin's executor: the reference it is tested
/// against.
#[cfg(test)]
fn maximise_argmin(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> Option<(f64, f64)> {
    let solver = BrentOpt::new(lo, hi).set_tolerance(tol, 1e-14);
    let res = Executor::new(Scalar(|x| -f(x)), solver)
        .configure(|s| s.max_iters(200))
        .run()
        .ok()?;
    let x = res.state().get_best_param().copied()?;
    Some((x, f(x)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maximise_is_argmin_s_brent_bit_for_bit() {
        // Smooth, flat, kinked, with plateaus, −∞ in parts and everywhere:
        // the written-out iteration returns argmin's point and value exactly.
        let fs: Vec<Box<dyn Fn(f64) -> f64>> = vec![
            Box::new(f64::sin),
            Box::new(|x| -(x - 0.3).powi(2)),
            Box::new(|x| -(x - 0.3).abs()),
            Box::new(|x| (x * 3.0).floor()),
            Box::new(|x| if x < 1.2 { f64::NEG_INFINITY } else { -x }),
            Box::new(|_| f64::NEG_INFINITY),
            Box::new(|x| (5.0 * x).sin() * (-x).exp()),
        ];
        for f in &fs {
            for (lo, hi) in [(0.0, 2.0), (-1.0, 3.0), (1.0, 1.0 + 1e-9)] {
                for tol in [1e-10, 1e-6] {
                    let ours = maximise(f, lo, hi, tol).map(|(x, y)| (x.to_bits(), y.to_bits()));
                    let theirs =
                        maximise_argmin(f, lo, hi, tol).map(|(x, y)| (x.to_bits(), y.to_bits()));
                    assert_eq!(ours, theirs, "[{lo}, {hi}] tol {tol}");
                }
            }
        }
    }

    #[test]
    fn finds_a_known_root_and_maximum() {
        // cos has its root at π/2 and sin its maximum there; 1e-12 is the
        // tolerance asked for.
        let x = brent(f64::cos, 1.0, 2.0, 1e-13).expect("bracketed");
        approx::assert_abs_diff_eq!(x, std::f64::consts::FRAC_PI_2, epsilon = 1e-12);
        let (xm, fm) = maximise(f64::sin, 1.0, 2.0, 1e-10).expect("converges");
        // A maximum is flat: x is only good to about sqrt(eps) relative.
        approx::assert_abs_diff_eq!(xm, std::f64::consts::FRAC_PI_2, epsilon = 1e-7);
        approx::assert_abs_diff_eq!(fm, 1.0, epsilon = 1e-14);
        assert!(brent(f64::cos, 2.0, 3.0, 1e-12).is_none());
    }
}
