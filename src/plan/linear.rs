//! The linear–Gaussian window model (docs/model.md §6): for one body
//! configuration `(Icm, H)`, each window interval `[θmin, θmax]` and the
//! gradients of its edges in `u` give the two boundary constraints
//!
//! ```text
//! X_lo = (θ0 − θmin) + u·α ≥ 0,   α = (ω0 σ_t, −∂θmin/∂u₁, …, −∂θmin/∂u₄)
//! X_hi = (θmax − θ0) + u·β ≥ 0,   β = (−ω0 σ_t, ∂θmax/∂u₁, …, ∂θmax/∂u₄)
//! ```
//!
//! with `u ~ N(0, I₅)`. The stick probability at `θ0` is then the bivariate
//! normal orthant `P(X_lo ≥ 0, X_hi ≥ 0)` ([`stats::both_nonnegative`]) and
//! the linearised robust radius `min((θ0 − θmin)/|α|, (θmax − θ0)/|β|)`,
//! largest at `θ0 = (θmin |β| + θmax |α|) / (|α| + |β|)` where it is
//! `(θmax − θmin) / (|α| + |β|)`.
//!
//! The edge gradients are central differences with step
//! `FD_STEP` standard deviations, each perturbed edge found by Brent's
//! method from a bracket grown around the nominal edge (`edge_near`).
//! Window intervals cut by the `θ0` search bound are not modelled: their
//! cut end is no edge (issue 7, defect 8).

use std::sync::{Arc, PoisonError};

use super::sampling::Perturbed;
use super::{Choice, Objective};
use crate::roots;
use crate::stats;
use crate::window::{self, Interval};

/// The sign change of `f` nearest `guess`: rising through it if `rising`.
/// Each point of the growing bracket is evaluated once, and Brent's method
/// starts from the two values already known (`roots::edge` would evaluate
/// them again: the same numbers, so the same root).
pub(super) fn edge_near(f: &impl Fn(f64) -> f64, guess: f64, rising: bool) -> Option<f64> {
    let tol = 1e-13;
    let at_guess = f(guess);
    let inside = |v: f64| v > 0.0;
    // Inside the interval lies above a rising edge.
    let dir = if inside(at_guess) == rising {
        -1.0
    } else {
        1.0
    };
    let mut step = 0.002;
    let mut a = (guess, at_guess);
    for _ in 0..12 {
        let x = guess + dir * step;
        let b = (x, f(x));
        if inside(b.1) != inside(a.1) {
            let (lo, hi) = if a.0 < b.0 { (a, b) } else { (b, a) };
            return Some(
                roots::brent_from(f, lo, hi, tol)
                    .unwrap_or_else(|| roots::bisect(|x| f(x) > 0.0, lo.0, hi.0, tol)),
            );
        }
        a = b;
        step *= 2.0;
    }
    None
}

/// `‖v‖₂`, scaled so that it neither overflows nor underflows (entries from
/// 1e-300 to 1e300 give the right norm); NaN if any entry is NaN.
pub(super) fn norm(v: &[f64]) -> f64 {
    let big = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if v.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    if big == 0.0 || big.is_infinite() {
        return big;
    }
    big * v.iter().map(|x| (x / big) * (x / big)).sum::<f64>().sqrt()
}

/// The linear–Gaussian model of one window interval at one body
/// configuration.
#[derive(Debug, Clone, Copy)]
pub(super) struct LinearWindow {
    pub(super) interval: Interval,
    /// `∂θ0_min/∂u`, `∂θ0_max/∂u` (rad per standard deviation), timing entry 0.
    grad_lo: [f64; 5],
    grad_hi: [f64; 5],
    /// `ω0 σ_t` (rad per standard deviation of timing).
    timing: f64,
}

impl LinearWindow {
    /// `(a, α, b, β)` of the module docs at lean `θ0`.
    fn constraints(&self, theta0: f64) -> (f64, [f64; 5], f64, [f64; 5]) {
        let mut alpha = self.grad_lo.map(|g| -g);
        let mut beta = self.grad_hi;
        alpha[0] = self.timing;
        beta[0] = -self.timing;
        (
            theta0 - self.interval.theta0_min_rad,
            alpha,
            self.interval.theta0_max_rad - theta0,
            beta,
        )
    }

    /// Linearised stick probability at `θ0` (NaN-free: 0 where the model
    /// cannot say).
    fn stick(&self, theta0: f64) -> f64 {
        let (a, alpha, b, beta) = self.constraints(theta0);
        let p = stats::both_nonnegative(a, &alpha, b, &beta);
        if p.is_finite() {
            p
        } else {
            0.0
        }
    }

    /// `θ0` maximising the linearised robust radius, and that radius
    /// (capped at 1e6 when neither boundary moves).
    fn most_robust(&self) -> (f64, f64) {
        let (_, alpha, _, beta) = self.constraints(0.0);
        let (na, nb) = (norm(&alpha), norm(&beta));
        let (lo, hi) = (self.interval.theta0_min_rad, self.interval.theta0_max_rad);
        let centre = 0.5 * (lo + hi);
        if !(na.is_finite() && nb.is_finite()) {
            return (centre, 0.0);
        }
        if na + nb == 0.0 {
            return (centre, 1e6);
        }
        let theta0 = (lo * nb + hi * na) / (na + nb);
        // Overflowing norms: the same point as a convex combination.
        let theta0 = if theta0.is_finite() {
            theta0
        } else {
            lo + na / (na + nb) * (hi - lo)
        };
        (theta0, ((hi - lo) / (na + nb)).min(1e6))
    }

    /// `θ0` maximising the linearised stick probability, and that value.
    fn best_stick(&self) -> (f64, f64) {
        let (lo, hi) = (self.interval.theta0_min_rad, self.interval.theta0_max_rad);
        let centre = 0.5 * (lo + hi);
        match roots::maximise(|t| self.stick(t), lo, hi, 1e-9) {
            Some((t, v)) if t.is_finite() && (lo..=hi).contains(&t) && v.is_finite() => (t, v),
            _ => (centre, self.stick(centre)),
        }
    }
}

/// Step (standard deviations) of the central differences for edge gradients.
pub(super) const FD_STEP: f64 = 0.05;

impl Perturbed<'_> {
    /// The edges of the window interval nearest `near` at the perturbed
    /// configuration, by Brent's method from brackets grown around the
    /// nominal edges; `None` if the interval has vanished or the perturbed
    /// inputs leave the model's domain.
    pub(super) fn edges(&self, c: Choice, u: &[f64; 5], near: Interval) -> Option<(f64, f64)> {
        let (td, _) = self.apply(c, u)?;
        let f = |t: f64| self.margin(&td, t);
        let lo = edge_near(&f, near.theta0_min_rad, true)?;
        let hi = edge_near(&f, near.theta0_max_rad, false)?;
        (hi > lo).then_some((lo, hi))
    }

    /// Signed distances (rad) of `θ0'` inside the lower and upper boundary
    /// at perturbation `u`; negative = outside (falls). A vanished interval,
    /// or a perturbation outside the model's domain, counts as −1 rad on
    /// both.
    pub(super) fn distances(&self, c: Choice, u: &[f64; 5], near: Interval) -> (f64, f64) {
        let Some((_, theta0)) = self.apply(c, u) else {
            return (-1.0, -1.0);
        };
        match self.edges(c, u, near) {
            Some((lo, hi)) => (theta0 - lo, hi - theta0),
            None => (-1.0, -1.0),
        }
    }

    /// [`Perturbed::linear_windows`], each `(icm, h)` computed once per
    /// planner (the same numbers: the computation is deterministic).
    pub(super) fn linear_windows_cached(&self, icm: f64, h: f64) -> Arc<Vec<LinearWindow>> {
        let key = (icm.to_bits(), h.to_bits());
        let cache = || self.linear.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(lw) = cache().get(&key) {
            return Arc::clone(lw);
        }
        let lw = Arc::new(self.linear_windows(icm, h));
        cache().insert(key, Arc::clone(&lw));
        lw
    }

    /// Linear models of every uncut window interval at `(icm, h)`.
    pub(super) fn linear_windows(&self, icm: f64, h: f64) -> Vec<LinearWindow> {
        if !(icm.is_finite() && h.is_finite() && icm > 0.0) {
            return Vec::new();
        }
        let td = self.nominal(icm, h);
        let win = window::window(&td, &self.window);
        let c = Choice {
            theta0: 0.0,
            icm,
            h,
        };
        win.intervals
            .iter()
            .filter(|iv| !iv.is_cut())
            .map(|&iv| {
                let mut grad_lo = [0.0; 5];
                let mut grad_hi = [0.0; 5];
                for j in 1..5 {
                    if self.sigma[j] == 0.0 || !self.sigma[j].is_finite() {
                        continue;
                    }
                    let mut up = [0.0; 5];
                    up[j] = FD_STEP;
                    let mut down = [0.0; 5];
                    down[j] = -FD_STEP;
                    if let (Some(p), Some(m)) = (self.edges(c, &up, iv), self.edges(c, &down, iv)) {
                        grad_lo[j] = (p.0 - m.0) / (2.0 * FD_STEP);
                        grad_hi[j] = (p.1 - m.1) / (2.0 * FD_STEP);
                    }
                }
                LinearWindow {
                    interval: iv,
                    grad_lo,
                    grad_hi,
                    timing: td.omega0_rad_s * self.sigma[0],
                }
            })
            .collect()
    }

    /// The best `θ0` at `(icm, h)` for `objective` by the linear model, with
    /// its value; `None` if nothing balances there (uncut). Both numbers
    /// are finite.
    pub(super) fn best_at(&self, objective: Objective, icm: f64, h: f64) -> Option<(f64, f64)> {
        let omega0 = h / icm;
        self.linear_windows_cached(icm, h)
            .iter()
            .map(|lw| {
                let iv = lw.interval;
                let (t, v) = match objective {
                    Objective::Margin => (iv.centre_rad(), 0.5 * iv.width_rad()),
                    Objective::TimeInWindow => (iv.centre_rad(), iv.width_rad() / omega0.abs()),
                    Objective::RobustRadius => lw.most_robust(),
                    Objective::StickProbability => lw.best_stick(),
                };
                let t = if t.is_finite() { t } else { iv.centre_rad() };
                (t, if v.is_finite() { v } else { -1.0 })
            })
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }
}
