//! The robust radius of a target (docs/model.md §6): the largest `k`
//! such that every perturbation `u` with `‖u‖ ≤ k` (in standard deviations)
//! still sticks.
//!
//! # Design points (the conic radius)
//!
//! Each window boundary is a surface `d(u) = 0`, with `d` the signed
//! distance (rad) of `θ0'` inside the perturbed edge (lower: `θ0' − θmin(u)`,
//! upper: `θmax(u) − θ0'`; a vanished interval or a perturbation outside the
//! model's domain counts as `−1`). Its Hasofer–Lind design point, the
//! nearest boundary point to the origin, is found by a sequential convex
//! loop: linearise `d` at `u_k` (differences of step 1e-3) and solve
//! with clarabel the second-order cone program
//!
//! ```text
//! min t   s.t.   ‖w‖ ≤ t,   ĝ·w ≤ (ĝ·u_k − d(u_k)/|g|) / S,   |w − u_k/S|∞ ≤ 1.5
//! ```
//!
//! in the scaled variable `w = u / S`, `S = max(‖u_k‖, |d(u_k)|/|g|)`,
//! `ĝ = g/|g|` (the same set as `d(u_k) + g·(u − u_k) ≤ 0` with a trust
//! region of 1.5 S, scaled so that the cone program is well posed whatever
//! the size of the standard deviations). The loop has converged when a step
//! moves `u` by less than 1e-8 S; the point is accepted only if it lies on
//! the nonlinear boundary (`|d(u*)| ≤ 1e-6 |g| ‖u*‖`). A clarabel status
//! other than `Solved` (`AlmostSolved` included) ends the loop as a failure
//! with that status. A conic radius that a sampled ray still falls more
//! than 0.5 % inside after the rounds below is `Failed` too.
//!
//! The loop stays in the box where no input is clamped
//! (`Perturbed::smooth_bounds`: `Icm + σ_Icm u₁` in the body's range),
//! the box's bounds added to the program and differences taken one-sided
//! at its faces. Beyond a face `d` is flat (the same body), so the nearest
//! falling point lies in the box, and across the face `d` has a kink that
//! the loop, stepping to and fro, never converged on (issue 23, item 13:
//! targets at `Imax`, where the face is `u₁ = 0`).
//!
//! The loop is local, so it is started from several points: the origin
//! towards each boundary, and the first falls along the sampled rays below.
//! The conic radius is the smallest accepted `‖u*‖`.
//!
//! # Sampled rays (the check)
//!
//! Along 256 seeded random unit directions in the uncertain coordinates,
//! and along every design point found, the first `k` at which the nonlinear
//! model falls (a 24-point grid up to `1.5 k_conic` — widened eightfold, up
//! to twice, if no ray falls there — then bisection to 1e-7 relative, of
//! only the rays whose grid bracket can hold one of the three earliest
//! falls: the others cannot change the result, so the grid is walked level
//! by level and stops one level after the third fall); the sampled radius is the
//! smallest. Where a ray falls more
//! than 0.5 % inside the conic radius, the loop is restarted from the
//! three earliest falls, and the rays re-checked, up to `ROUNDS` times:
//! so the two agree unless the design-point loop fails to converge there.
//!
//! # Outcomes
//!
//! [`Radius::Unbounded`] only when no input is uncertain (every σ = 0: then
//! neither `θ0'` nor an edge moves); [`Radius::Failed`] when a standard
//! deviation is not finite, or no start gave an accepted design point (the
//! reason of the last failure), or (the conic radius) a sampled ray still
//! falls more than 0.5 % inside it after the rounds (`conic_outcome`), or
//! (the sampled radius) no sampled ray fell; otherwise [`Radius::Finite`]
//! with a finite `sigma`. A failed radius ranks below every finite one.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use rayon::prelude::*;

use super::linear::norm;
use super::sampling::Perturbed;
use super::{Choice, Radius};
use crate::roots;
use crate::stats::Rng;
use crate::window::Interval;

/// Rounds of restarting the design-point loop from sampled falls.
pub(super) const ROUNDS: usize = 4;

/// Random ray directions for the sampled radius.
const RAYS: usize = 256;

/// Grid points per ray before bisecting its first fall.
const GRID: usize = 24;

/// Iterations of the sequential convex loop.
const MAX_STEPS: usize = 40;

/// Relative disagreement that triggers a restart.
const AGREE: f64 = 0.005;

impl Perturbed<'_> {
    /// The conic and the sampled robust radius of `c` inside interval `iv`.
    pub(super) fn radii(&self, c: Choice, iv: Interval, seed: u64) -> (Radius, Radius) {
        if self.sigma.iter().all(|&s| s == 0.0) {
            return (Radius::Unbounded, Radius::Unbounded);
        }
        if !self.sigmas_finite() {
            let r = Radius::Failed {
                reason: "an uncertainty standard deviation is not finite".to_string(),
            };
            return (r.clone(), r);
        }
        let d = |side: usize, u: &[f64; 5]| {
            let (lo, hi) = self.distances(c, u, iv);
            if side == 0 {
                lo
            } else {
                hi
            }
        };
        let bounds = self.smooth_bounds(c);
        let mut conic: Option<(f64, [f64; 5])> = None;
        let mut failure = String::from("no start reached a boundary");
        let mut consider =
            |r: Result<[f64; 5], String>, conic: &mut Option<(f64, [f64; 5])>| match r {
                Ok(u) => {
                    let k = norm(&u);
                    if k.is_finite() && conic.is_none_or(|(best, _)| k < best) {
                        *conic = Some((k, u));
                    }
                }
                Err(reason) => failure = reason,
            };
        for side in 0..2 {
            consider(design_point(&|u| d(side, u), [0.0; 5], &bounds), &mut conic);
        }

        let dirs = self.ray_directions(seed);
        let mut design_dirs: Vec<[f64; 5]> = Vec::new();
        let mut sampled: Option<f64> = None;
        for _round in 0..ROUNDS {
            if let Some((k, u)) = conic {
                if k > 0.0 {
                    let v = u.map(|x| x / k);
                    if !design_dirs.contains(&v) {
                        design_dirs.push(v);
                    }
                }
            }
            // Only the earliest fall matters, and the design directions fall
            // at about the conic radius: search rays to 1.5 times it, wider
            // only if nothing falls there.
            let mut k_max = match conic {
                Some((k, _)) if k > 0.0 => 1.5 * k,
                _ => 8.0,
            };
            let all: Vec<[f64; 5]> = dirs.iter().chain(&design_dirs).copied().collect();
            let mut earliest: Vec<(f64, usize)> = Vec::new();
            for _widen in 0..3 {
                earliest = self.earliest_falls(c, &all, k_max);
                if !earliest.is_empty() {
                    break;
                }
                k_max *= 8.0;
            }
            earliest.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            sampled = earliest.first().map(|e| e.0);
            let agreed = match (conic, sampled) {
                (Some((kc, _)), Some(ks)) => ks >= kc * (1.0 - AGREE),
                (Some(_), None) => true,
                _ => false,
            };
            if agreed || earliest.is_empty() {
                break;
            }
            for &(k, j) in earliest.iter().take(3) {
                let start = all[j].map(|x| x * k);
                let beyond = start.map(|x| x * (1.0 + 1e-3));
                let (lo, hi) = self.distances(c, &beyond, iv);
                let side = if lo <= hi { 0 } else { 1 };
                consider(design_point(&|u| d(side, u), start, &bounds), &mut conic);
            }
        }
        let conic = conic_outcome(conic.map(|(k, _)| k), sampled, failure);
        let sampled = match sampled {
            Some(sigma) if sigma.is_finite() => Radius::Finite { sigma },
            _ => Radius::Failed {
                reason: "no sampled ray fell".to_string(),
            },
        };
        (conic, sampled)
    }

    /// The box of `u` on which no perturbed input is clamped, `[lo, hi]` per
    /// coordinate: `Icm + σ_Icm u₁` within the body's range (`lo ≤ 0 ≤ hi`,
    /// since `Icm` is in it), every other coordinate free.
    ///
    /// Outside the box `d(u) = d(P u)`, `P` the projection onto the box,
    /// and `‖P u‖ ≤ ‖u‖`: the nearest falling point lies in the box, so the
    /// design point is sought there, where `d` is smooth. Across its face
    /// `d` has a kink (at `Icm = Imax`, the planner's usual target, the face
    /// is `u₁ = 0`), and a loop that steps across it alternates between the
    /// two sides' linearisations without converging (issue 23, item 13).
    fn smooth_bounds(&self, c: Choice) -> Bounds {
        let mut b = [[f64::NEG_INFINITY, f64::INFINITY]; 5];
        let s = self.sigma[1];
        if s > 0.0 {
            let g = &self.problem.gymnast;
            b[1] = [
                ((g.inertia_min_kg_m2 - c.icm) / s).min(0.0),
                ((g.inertia_max_kg_m2 - c.icm) / s).max(0.0),
            ];
        }
        b
    }

    /// [`RAYS`] seeded unit directions in the uncertain coordinates.
    fn ray_directions(&self, seed: u64) -> Vec<[f64; 5]> {
        let active: Vec<usize> = (0..5).filter(|&j| self.sigma[j] != 0.0).collect();
        let mut rng = Rng::new(seed ^ 0x5EED_0F5A_3B1E_D000);
        let mut dirs = Vec::with_capacity(RAYS);
        while dirs.len() < RAYS && !active.is_empty() {
            let mut v = [0.0; 5];
            for &j in &active {
                v[j] = rng.normal_pair().0;
            }
            let n = norm(&v);
            if n > 0.0 {
                dirs.push(v.map(|x| x / n));
            }
        }
        dirs
    }

    /// `(k, j)` for the rays `dirs[j]` whose first fall `k ≤ k_max` may be
    /// among the three earliest (bisected to 1e-7 relative), unsorted.
    ///
    /// Each ray is first scanned on a [`GRID`]-point grid for the bracket
    /// `(prev, k]` of its first fall; only rays whose bracket starts no
    /// later than the third smallest bracket end `U₃` are bisected. The
    /// others cannot be among the three earliest: their fall lies beyond
    /// `prev > U₃`, and three rays fall by `U₃`. So the earliest three (and
    /// the sampled radius) are those of bisecting every ray.
    ///
    /// The grid is walked level by level over every ray still standing, and
    /// the walk stops one level after the third fall: at that point `U₃` is
    /// known (later falls end later), and a ray still standing has
    /// `prev ≥` that level, above `U₃`, so it would not be bisected. The
    /// rays bisected, hence the result, are those of scanning every ray to
    /// `k_max` (the walk only skips grid points whose verdict is not used).
    fn earliest_falls(&self, c: Choice, dirs: &[[f64; 5]], k_max: f64) -> Vec<(f64, usize)> {
        let mut brackets: Vec<Option<(f64, f64)>> = vec![None; dirs.len()];
        let mut standing: Vec<usize> = (0..dirs.len()).collect();
        let mut fallen = 0;
        // The level at which the third ray fell, once it has.
        let mut third: Option<usize> = None;
        // The grid point before this level's, as the scan of one ray had it.
        let mut prev = 0.0;
        for s in 1..=GRID {
            if third.is_some_and(|t| s > t + 1) || standing.is_empty() {
                break;
            }
            let k = k_max * s as f64 / GRID as f64;
            let falls: Vec<bool> = standing
                .par_iter()
                .map(|&j| !self.sticks_fast(c, &dirs[j].map(|x| k * x)))
                .collect();
            let mut still = Vec::with_capacity(standing.len());
            for (&j, fell) in standing.iter().zip(falls) {
                if fell {
                    brackets[j] = Some((prev, k));
                    fallen += 1;
                } else {
                    still.push(j);
                }
            }
            standing = still;
            prev = k;
            if third.is_none() && fallen >= 3 {
                third = Some(s);
            }
        }
        self.bisect_earliest(c, dirs, &brackets)
    }

    /// `(k, j)` for the rays `dirs[j]` whose grid bracket `(prev, k]`
    /// (`brackets[j]`, `None`: no fall found) starts no later than the third
    /// smallest bracket end `U₃`, each bisected to its first fall (1e-7
    /// relative).
    fn bisect_earliest(
        &self,
        c: Choice,
        dirs: &[[f64; 5]],
        brackets: &[Option<(f64, f64)>],
    ) -> Vec<(f64, usize)> {
        let mut ends: Vec<f64> = brackets.iter().flatten().map(|b| b.1).collect();
        ends.sort_by(f64::total_cmp);
        let u3 = ends.get(2).copied().unwrap_or(f64::INFINITY);
        brackets
            .par_iter()
            .enumerate()
            .filter_map(|(j, b)| {
                let (prev, k) = (*b)?;
                (prev <= u3).then(|| {
                    let v = &dirs[j];
                    let falls = |k: f64| !self.sticks_fast(c, &v.map(|x| k * x));
                    (roots::bisect(|k| !falls(k), prev, k, 1e-7 * k), j)
                })
            })
            .collect()
    }

    /// [`Perturbed::sticks`], the same verdict in fewer impact trials
    /// ([`crate::model::Touchdown::balances`]).
    fn sticks_fast(&self, c: Choice, u: &[f64; 5]) -> bool {
        self.apply(c, u)
            .is_some_and(|(td, theta0)| td.balances(theta0))
    }
}

/// The conic radius of a target from its smallest accepted design-point
/// distance `conic` (`None`: no start gave one, `failure` the last
/// reason) and the sampled radius `sampled`: a design point farther than a
/// sampled ray's first fall by more than [`AGREE`] after every round is a
/// search that failed, not a radius, since the fall proves the true radius
/// smaller (issue 7, defect 4; docs/model.md §6.5).
fn conic_outcome(conic: Option<f64>, sampled: Option<f64>, failure: String) -> Radius {
    match (conic, sampled) {
        (Some(kc), Some(ks)) if ks < kc * (1.0 - AGREE) => Radius::Failed {
            reason: format!(
                "the design-point search stopped at {} σ, beyond a sampled ray's first fall at {} σ, after {ROUNDS} rounds",
                crate::fmt::num(kc),
                crate::fmt::num(ks)
            ),
        },
        (Some(sigma), _) => Radius::Finite { sigma },
        (None, _) => Radius::Failed { reason: failure },
    }
}

/// `[lo, hi]` for each coordinate of `u` ([`Perturbed::smooth_bounds`]).
type Bounds = [[f64; 2]; 5];

/// The design point of `d(u) ≤ 0` within `bounds` reached from `start`
/// (projected onto them) by the sequential convex loop of the module docs,
/// or why none was.
fn design_point(
    d: &impl Fn(&[f64; 5]) -> f64,
    start: [f64; 5],
    bounds: &Bounds,
) -> Result<[f64; 5], String> {
    let mut u = start;
    for (x, [lo, hi]) in u.iter_mut().zip(bounds) {
        *x = x.clamp(*lo, *hi);
    }
    for _ in 0..MAX_STEPS {
        let dk = d(&u);
        let g = gradient(d, &u, bounds);
        let gn = norm(&g);
        if !(dk.is_finite() && gn.is_finite()) {
            return Err("boundary distance not finite".to_string());
        }
        if gn == 0.0 {
            return Err("the boundary does not move with the uncertain inputs here".to_string());
        }
        let delta = dk.abs() / gn;
        let scale = norm(&u).max(delta);
        let scale = if scale > 0.0 { scale } else { 1.0 };
        let ghat = g.map(|x| x / gn);
        let w_k = u.map(|x| x / scale);
        let gu: f64 = ghat.iter().zip(&u).map(|(a, x)| a * x).sum();
        let rhs = (gu - dk / gn) / scale;
        let w_bounds = bounds.map(|b| b.map(|x| x / scale));
        let w = socp_step(&w_k, &ghat, rhs, 1.5, &w_bounds)?;
        let next = w.map(|x| x * scale);
        let step = norm(&[
            next[0] - u[0],
            next[1] - u[1],
            next[2] - u[2],
            next[3] - u[3],
            next[4] - u[4],
        ]);
        if !step.is_finite() {
            return Err("design-point step not finite".to_string());
        }
        u = next;
        if step <= 1e-8 * scale {
            let (dk, gn) = (d(&u), norm(&gradient(d, &u, bounds)));
            if dk.abs() <= 1e-6 * gn * norm(&u) {
                return Ok(u);
            }
            return Err(format!(
                "design-point loop converged off the boundary (distance {dk:.3e} rad)"
            ));
        }
    }
    Err(format!(
        "design-point loop did not converge in {MAX_STEPS} steps"
    ))
}

/// Gradient of `d` at `u` by differences of step 1e-3 standard deviations
/// (`d` is smooth on that scale away from a vanishing interval): central,
/// or one-sided of the same order, `±(3 d(u) − 4 d(u ∓ h) + d(u ∓ 2h)) /
/// 2h`, where a central point would leave `bounds` (beyond them a clamp
/// makes `d` flat, and a difference across the kink is half the slope).
fn gradient(d: &impl Fn(&[f64; 5]) -> f64, u: &[f64; 5], bounds: &Bounds) -> [f64; 5] {
    let h = 1e-3;
    let at = |j: usize, by: f64| {
        let mut p = *u;
        p[j] += by;
        d(&p)
    };
    let mut g = [0.0; 5];
    for (j, gj) in g.iter_mut().enumerate() {
        let [lo, hi] = bounds[j];
        let (up, down) = (u[j] + h <= hi, u[j] - h >= lo);
        *gj = if up == down {
            (at(j, h) - at(j, -h)) / (2.0 * h)
        } else {
            let s = if up { 1.0 } else { -1.0 };
            s * (4.0 * at(j, s * h) - 3.0 * d(u) - at(j, 2.0 * s * h)) / (2.0 * h)
        };
    }
    g
}

/// The point of `{ĝ·w ≤ rhs, lo ≤ w ≤ hi}` nearest the origin (`lo ≤ 0 ≤
/// hi` per coordinate), `None` if there is none.
///
/// It is `w_j = clamp(−λ ĝ_j, lo_j, hi_j)` with the multiplier `λ ≥ 0` that
/// puts it on the plane (or `0` if the origin is feasible): the objective
/// and the bounds are separable. Start with nothing clamped (the plane's
/// nearest point, `rhs ĝ / |ĝ|²`), clamp the coordinates that leave their
/// bounds and solve for `λ` again on the others; `λ` only grows, so a
/// clamped coordinate stays clamped, and at most five passes are made.
fn nearest_in_bounds(g: &[f64; 5], rhs: f64, bounds: &Bounds) -> Option<[f64; 5]> {
    let mut w = [0.0; 5];
    if rhs >= 0.0 {
        return Some(w);
    }
    let mut clamped = [false; 5];
    loop {
        let mut r = rhs;
        let mut gg = 0.0;
        for j in 0..5 {
            if clamped[j] {
                r -= g[j] * w[j];
            } else {
                gg += g[j] * g[j];
            }
        }
        if r >= 0.0 {
            for j in (0..5).filter(|&j| !clamped[j]) {
                w[j] = 0.0;
            }
            return Some(w);
        }
        if gg == 0.0 {
            return None;
        }
        let mut more = false;
        for j in 0..5 {
            if clamped[j] {
                continue;
            }
            let [lo, hi] = bounds[j];
            let x = g[j] * (r / gg);
            w[j] = x.clamp(lo, hi);
            if w[j] != x {
                clamped[j] = true;
                more = true;
            }
        }
        if !more {
            return Some(w);
        }
    }
}

/// One conic subproblem: `min ‖w‖ s.t. ĝ·w ≤ rhs, |w − w_k|∞ ≤ box, w in
/// bounds`: in closed form when the trust box does not bind, else by
/// clarabel as `min qᵀx s.t. b − A x ∈ K` with `x = [t, w₀..w₄]`.
fn socp_step(
    wk: &[f64; 5],
    g: &[f64; 5],
    rhs: f64,
    half_box: f64,
    bounds: &Bounds,
) -> Result<[f64; 5], String> {
    // Without the trust box the program's optimum is the nearest point of
    // the half-space within the bounds ([`nearest_in_bounds`]; with no
    // bound binding, `rhs ĝ / |ĝ|²`). Inside the box it is the optimum with
    // the box too (the box only removes points), so the interior-point
    // solve is needed only when the trust region binds.
    let Some(nearest) = nearest_in_bounds(g, rhs, bounds) else {
        return Err("the boundary is reached here only beyond the body's range of Icm".to_string());
    };
    let in_box = nearest
        .iter()
        .zip(wk)
        .all(|(w, c)| w.is_finite() && (w - c).abs() <= half_box);
    if in_box {
        return Ok(nearest);
    }
    let n = 6;
    // Rows: 1 linear inequality, 10 box inequalities, then the 6-dim SOC.
    let mut rows: Vec<[f64; 6]> = Vec::with_capacity(17);
    let mut b: Vec<f64> = Vec::with_capacity(17);
    rows.push([0.0, g[0], g[1], g[2], g[3], g[4]]);
    b.push(rhs);
    for j in 0..5 {
        let mut r = [0.0; 6];
        r[j + 1] = 1.0;
        rows.push(r);
        b.push((half_box + wk[j]).min(bounds[j][1]));
        r[j + 1] = -1.0;
        rows.push(r);
        b.push((half_box - wk[j]).min(-bounds[j][0]));
    }
    for j in 0..n {
        let mut r = [0.0; 6];
        r[j] = -1.0;
        rows.push(r);
        b.push(0.0);
    }
    let a = CscMatrix::from(rows.iter());
    let p = CscMatrix::<f64>::zeros((n, n));
    let q = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let cones = [
        SupportedConeT::NonnegativeConeT(11),
        SupportedConeT::SecondOrderConeT(6),
    ];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .map_err(|e| format!("clarabel settings: {e}"))?;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| format!("clarabel: {e}"))?;
    solver.solve();
    match solver.solution.status {
        // Only a solved step is taken (issue 7, defect 3): `AlmostSolved`
        // (solved to reduced accuracy) is a failure of this start like any
        // other status, and the search goes on from its other starts.
        SolverStatus::Solved => {
            let x = &solver.solution.x;
            let w = [x[1], x[2], x[3], x[4], x[5]];
            if w.iter().all(|v| v.is_finite()) {
                Ok(w)
            } else {
                Err("clarabel returned a non-finite step".to_string())
            }
        }
        status => Err(format!("clarabel: {status:?}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A conic radius is kept when no sampled ray falls more than 0.5 %
    /// inside it ([`AGREE`]), and is a failure naming both numbers when one
    /// does; no design point at all keeps the search's own reason.
    #[test]
    fn a_conic_radius_beyond_a_sampled_fall_is_a_failure() {
        let none = || "no start reached a boundary".to_string();
        assert_eq!(
            conic_outcome(Some(2.0), Some(2.0 * (1.0 - 0.4 * AGREE)), none()),
            Radius::Finite { sigma: 2.0 }
        );
        assert_eq!(
            conic_outcome(Some(2.0), None, none()),
            Radius::Finite { sigma: 2.0 }
        );
        match conic_outcome(Some(2.566), Some(0.176), none()) {
            Radius::Failed { reason } => assert!(
                reason.contains("2.566 σ") && reason.contains("0.176 σ"),
                "{reason}"
            ),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            conic_outcome(None, Some(1.0), none()),
            Radius::Failed { reason: none() }
        );
    }

    /// The nearest point of `{ĝ·w ≤ rhs}` with `w₁ ≥ −0.5`, worked by hand:
    /// `ĝ = (0.6, 0.8, 0, 0, 0)`, `rhs = −1`. The plane's nearest point
    /// `(−0.6, −0.8)` leaves the bound; on it, `w₁ = −0.5` and `0.6 w₀ =
    /// −1 + 0.4`, so `w = (−1, −0.5)` (along the plane, `‖w‖²` grows with
    /// `w₁` there: slope `2 (1 + 0.8 w₁) (0.8 / 0.36) + 2 w₁ = 5/3 > 0`).
    /// Unclamped it is the plane's point; with only the bounded coordinate
    /// moving the plane is out of reach (`None`). Tolerance: a few ulps.
    #[test]
    fn the_nearest_point_within_bounds_clamps_and_resolves() {
        let free = [[f64::NEG_INFINITY, f64::INFINITY]; 5];
        let mut bounds = free;
        bounds[1] = [-0.5, f64::INFINITY];
        let g = [0.6, 0.8, 0.0, 0.0, 0.0];
        let close = |a: [f64; 5], b: [f64; 5]| a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-15);
        let w = nearest_in_bounds(&g, -1.0, &bounds).expect("feasible");
        assert!(close(w, [-1.0, -0.5, 0.0, 0.0, 0.0]), "{w:?}");
        let w = nearest_in_bounds(&g, -1.0, &free).expect("feasible");
        assert!(close(w, [-0.6, -0.8, 0.0, 0.0, 0.0]), "{w:?}");
        assert_eq!(nearest_in_bounds(&g, 0.5, &bounds), Some([0.0; 5]));
        let only_u1 = [0.0, 1.0, 0.0, 0.0, 0.0];
        assert_eq!(nearest_in_bounds(&only_u1, -1.0, &bounds), None);
    }

    /// A boundary with the kink of the `Icm'` clamp (issue 23, item 13):
    /// `d(u) = 1 − u₀ − 0.5 min(u₁, 0)`, flat in `u₁ ≥ 0` as the model is
    /// beyond `Imax`. The nearest point of `d ≤ 0` is `(1, 0, 0, 0, 0)`, on
    /// the face (`u₁ < 0` only raises `d`). Searched in `u₁ ≤ 0`, the loop
    /// converges there (to 1e-12, the loop's 1e-8 step test on an exactly
    /// linear `d`); searched across the face, the central difference at
    /// `u₁ = 0` sees half the slope, the step lands in the flat side, and
    /// the next comes back: the old loop's failure.
    #[test]
    fn a_design_point_on_a_clamp_face_converges_within_the_bounds() {
        let d = |u: &[f64; 5]| 1.0 - u[0] - 0.5 * u[1].min(0.0);
        let free = [[f64::NEG_INFINITY, f64::INFINITY]; 5];
        let mut bounds = free;
        bounds[1] = [f64::NEG_INFINITY, 0.0];
        for start in [[0.0; 5], [0.9, 0.3, 0.0, 0.1, -0.1]] {
            let u = design_point(&d, start, &bounds).expect("converges");
            let want = [1.0, 0.0, 0.0, 0.0, 0.0];
            assert!(
                u.iter().zip(&want).all(|(x, y)| (x - y).abs() < 1e-12),
                "from {start:?}: {u:?}"
            );
        }
        let across = design_point(&d, [0.0; 5], &free);
        assert!(
            across
                .as_ref()
                .is_err_and(|e| e.contains("did not converge")),
            "{across:?}"
        );
    }
    use crate::plan::{Objective, PlanSettings};
    use crate::problem::Problem;

    /// The scan `earliest_falls` replaced: each ray on its own, to its first
    /// fall or `k_max`, then the same bisection of the earliest.
    fn earliest_falls_ray_by_ray(
        model: &Perturbed,
        c: Choice,
        dirs: &[[f64; 5]],
        k_max: f64,
    ) -> Vec<(f64, usize)> {
        let brackets: Vec<Option<(f64, f64)>> = dirs
            .iter()
            .map(|v| {
                let mut prev = 0.0;
                for s in 1..=GRID {
                    let k = k_max * s as f64 / GRID as f64;
                    if !model.sticks_fast(c, &v.map(|x| k * x)) {
                        return Some((prev, k));
                    }
                    prev = k;
                }
                None
            })
            .collect();
        model.bisect_earliest(c, dirs, &brackets)
    }

    /// docs/model.md §6 ("Sampled rays"): the level-by-level walk bisects
    /// the same rays to the same `k` as scanning every ray to `k_max`, bit
    /// for bit, at the paper problems' stick-probability optima and at
    /// `k_max` from where no ray falls (0.05 standard deviations) to where
    /// every ray does (12), through the sizes the planner uses (1.5 times
    /// the conic radius, about 1–3).
    #[test]
    fn the_walk_by_levels_bisects_what_the_scan_of_every_ray_does() {
        let settings = PlanSettings::new(crate::balance::BalanceRule::Capture);
        let mut compared = 0;
        for name in ["paper-single", "paper-double"] {
            let problem = Problem::builtin(name).expect("built in");
            let model = Perturbed::new(&problem, &settings);
            let c = model.optimise(Objective::StickProbability, 0)[0];
            let dirs = model.ray_directions(1);
            for k_max in [0.05, 0.5, 1.0, 2.0, 3.0, 4.5, 12.0] {
                let mut walked = model.earliest_falls(c, &dirs, k_max);
                let mut scanned = earliest_falls_ray_by_ray(&model, c, &dirs, k_max);
                walked.sort_by_key(|e| e.1);
                scanned.sort_by_key(|e| e.1);
                let bits = |v: &[(f64, usize)]| -> Vec<(u64, usize)> {
                    v.iter().map(|&(k, j)| (k.to_bits(), j)).collect()
                };
                assert_eq!(bits(&walked), bits(&scanned), "{name} k_max {k_max}");
                compared += usize::from(!scanned.is_empty());
            }
        }
        // Some k_max must have rays to bisect, or the check is empty.
        assert!(compared >= 8, "only {compared} comparisons with a fall");
    }
}
