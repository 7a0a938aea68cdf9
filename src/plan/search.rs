//! The search over touchdown choices `(θ0, Icm, H)` (docs/model.md §6).
//!
//! For each body configuration `(Icm, H)` the linear window model
//! ([`super::linear`]) gives the best `θ0` and its value in closed form (or
//! by Brent's method, argmin `BrentOpt`, for the stick probability). Over
//! the configurations: `Icm` by a `GRID`-point grid then `BrentOpt` around
//! the best grid point; `(Icm, H)` when `H` is free by a grid
//! (`GRID × ⌈GRID/2⌉`) then Nelder–Mead (argmin), whose result is used only
//! if a fresh evaluation finds it no worse than the grid point (whatever
//! argmin's termination reason: the point is checked, not trusted).
//!
//! For the stick probability the optimum is then polished on the Monte
//! Carlo estimate itself: a compass search over `(θ0, Icm, H)` with common
//! random numbers that moves only on a paired improvement more than three
//! standard errors above zero on all samples (McNemar) and only to a lean
//! inside an uncut window interval, so what is reported is optimal for the
//! samples it is reported with. Each trial point is evaluated in stages,
//! on the first 1/40, 1/10 and 4/10 of the samples and then on all
//! (`stage_ends`), and dropped after a stage where its paired z lies more
//! than 1.5 below what a trial exactly on the acceptance threshold would
//! show there in expectation (`keeps_going`). This is a search rule (a
//! trial that would pass on all samples but is dropped at a stage is not
//! taken; the search stops where no step passes), not an approximation of
//! what is reported: the outcomes kept and reported are every sample's.

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;

use super::sampling::{better_by_counts, Configured, Perturbed, Samples, MOVE_Z};
use super::{Choice, Objective};
use crate::model::Outcome;
use crate::roots;
use crate::window::{self, Interval};

/// Nelder–Mead's cost over `(Icm, H)`: minus the objective, with the box
/// enforced by clamping plus a penalty for leaving it.
struct BoxedCost<'a, 'p> {
    model: &'a Perturbed<'p>,
    objective: Objective,
    icm: (f64, f64),
    h: (f64, f64),
}

impl CostFunction for BoxedCost<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, p: &Vec<f64>) -> Result<f64, ArgminError> {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return Ok(f64::MAX);
        }
        let icm = p[0].clamp(self.icm.0, self.icm.1);
        let h = p[1].clamp(self.h.0, self.h.1);
        let outside = (p[0] - icm).abs() / (self.icm.1 - self.icm.0).max(1e-12)
            + (p[1] - h).abs() / (self.h.1 - self.h.0).max(1e-12);
        let value = self
            .model
            .best_at(self.objective, icm, h)
            .map_or(-1.0, |(_, v)| v);
        Ok(-value + outside)
    }
}

/// Step halvings of the polish's compass search.
const LEVELS: usize = 4;

/// The samples whose perturbed bodies the polish keeps at its current
/// configuration, for the θ0 trials there: the first tenth (rounded up),
/// at most [`MAX_CACHED`].
/// Beyond them a trial's bodies are computed on the fly.
pub(super) fn cached_len(n: usize) -> usize {
    n.div_ceil(10).min(MAX_CACHED)
}

/// The most samples whose bodies the polish keeps (about 28 MB of
/// touchdowns): past 1.3 million samples the first tenth would grow with
/// the sample count (220 MB at 10⁷). The outcomes do not depend on it.
const MAX_CACHED: usize = 1 << 17;

/// Where a polish trial's stages end, of `n` samples: the first 1/40,
/// 1/10 and 4/10 (rounded up), then all `n`; increasing, the last `n`.
pub(super) fn stage_ends(n: usize) -> Vec<usize> {
    let mut ends: Vec<usize> = Vec::with_capacity(4);
    for k in [n.div_ceil(40), n.div_ceil(10), (4 * n).div_ceil(10), n] {
        if k > 0 && ends.last().is_none_or(|&e| k > e) {
            ends.push(k);
        }
    }
    ends
}

/// How far (in standard deviations of the paired z) below a borderline
/// trial's expectation a polish trial may fall at a stage and still go on.
const DROP_SD: f64 = 1.5;

/// Whether a polish trial with `gain` and `loss` on the first `k` of `n`
/// samples goes on to the next stage. The move test on all `n` samples is
/// `z = (gain − loss) / √(gain + loss) > MOVE_Z` ([`MOVE_Z`] = 3). For a
/// trial exactly on that threshold, the discordant pairs of the first `k`
/// samples are a `k/n` share of the whole, so its `z` on them has
/// expectation `MOVE_Z √(k/n)` and unit standard deviation. A trial more
/// than [`DROP_SD`] below that is dropped: at each stage about one
/// borderline trial in 15 (`Φ(−1.5)`), far fewer truly better ones. With no
/// discordant pair `z` is 0.
pub(super) fn keeps_going(gain: u64, loss: u64, k: usize, n: usize) -> bool {
    let pairs = (gain + loss) as f64;
    let z = if pairs > 0.0 {
        (gain as f64 - loss as f64) / pairs.sqrt()
    } else {
        0.0
    };
    z > MOVE_Z * (k as f64 / n as f64).sqrt() - DROP_SD
}

/// Samples where `a` sticks and `b` does not, and the reverse.
fn gain_loss(a: &[Outcome], b: &[Outcome]) -> (u64, u64) {
    a.iter().zip(b).fold((0, 0), |(g, l), (x, y)| {
        let (x, y) = (x.sticks(), y.sticks());
        (g + u64::from(x && !y), l + u64::from(!x && y))
    })
}

/// Grid points per free dimension in the coarse search.
pub(super) const GRID: usize = 17;

impl Perturbed<'_> {
    /// The coarse grid over `(Icm, H)` every objective's search starts
    /// from: its `Icm` values, its `H` values, and the points.
    fn grid(&self) -> (Vec<f64>, Vec<f64>, Vec<(f64, f64)>) {
        let (ilo, ihi) = self.problem.touchdown_icm_range();
        let (hlo, hhi) = self.problem.angular_momentum_range();
        let icms = window::linspace(ilo, ihi, if ihi > ilo { GRID } else { 1 });
        let hs = window::linspace(hlo, hhi, if hhi > hlo { GRID.div_ceil(2) } else { 1 });
        let grid = hs
            .iter()
            .flat_map(|&h| icms.iter().map(move |&i| (i, h)))
            .collect();
        (icms, hs, grid)
    }

    /// The linear models of every grid point, computed in parallel into
    /// the cache, so that the objectives' searches, run side by side, find
    /// them there instead of computing them each.
    pub(super) fn linear_grid(&self) {
        let (_, _, grid) = self.grid();
        grid.par_iter().for_each(|&(i, h)| {
            self.linear_windows_cached(i, h);
        });
    }

    /// The optimum of `objective` over the body configurations the problem
    /// allows, by the linear model, followed by the best other grid points
    /// (up to `extra`, best first) for re-scoring on the real figures.
    pub(super) fn optimise(&self, objective: Objective, extra: usize) -> Vec<Choice> {
        let (ilo, ihi) = self.problem.touchdown_icm_range();
        let (hlo, hhi) = self.problem.angular_momentum_range();
        let (icms, hs, grid) = self.grid();
        let values: Vec<Option<(f64, f64)>> = grid
            .par_iter()
            .map(|&(i, h)| self.best_at(objective, i, h))
            .collect();
        let mut order: Vec<(usize, f64, f64)> = values
            .iter()
            .enumerate()
            .filter_map(|(k, v)| v.map(|(t, v)| (k, t, v)))
            .collect();
        // Best first; equal values keep grid order (deterministic).
        order.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
        let Some(&(k, _, best_value)) = order.first() else {
            return Vec::new();
        };
        let (mut icm, mut h) = grid[k];
        let di = if icms.len() > 1 {
            (ihi - ilo) / (icms.len() - 1) as f64
        } else {
            0.0
        };
        let dh = if hs.len() > 1 {
            (hhi - hlo) / (hs.len() - 1) as f64
        } else {
            0.0
        };
        if dh > 0.0 && di > 0.0 {
            let cost = BoxedCost {
                model: self,
                objective,
                icm: (ilo, ihi),
                h: (hlo, hhi),
            };
            let simplex = vec![
                vec![icm, h],
                vec![icm + 0.5 * di, h],
                vec![icm, h + 0.5 * dh],
            ];
            if let Ok(solver) = NelderMead::new(simplex).with_sd_tolerance(1e-10) {
                if let Ok(res) = Executor::new(cost, solver)
                    .configure(|s| s.max_iters(120))
                    .run()
                {
                    // The result is used only if it is at least as good as
                    // the grid point on a fresh evaluation: a run stopped at
                    // the iteration limit (not `SolverConverged`) may still
                    // have improved on it, and a converged one may not.
                    if let Some(p) = res.state().get_best_param() {
                        if p[0].is_finite() && p[1].is_finite() {
                            let (i, hh) = (p[0].clamp(ilo, ihi), p[1].clamp(hlo, hhi));
                            if self
                                .best_at(objective, i, hh)
                                .is_some_and(|(_, v)| v >= best_value)
                            {
                                icm = i;
                                h = hh;
                            }
                        }
                    }
                }
            }
        } else if di > 0.0 {
            let value = |i: f64| self.best_at(objective, i, h).map_or(-1.0, |v| v.1);
            let (a, b) = ((icm - di).max(ilo), (icm + di).min(ihi));
            if let Some((i, v)) = roots::maximise(value, a, b, 1e-7) {
                if i.is_finite() && (a..=b).contains(&i) && v >= best_value {
                    icm = i;
                }
            }
        }
        let mut out = Vec::new();
        if let Some((theta0, _)) = self.best_at(objective, icm, h) {
            out.push(Choice { theta0, icm, h });
        }
        for &(k, theta0, _) in order.iter().take(extra + 1) {
            let (icm, h) = grid[k];
            let c = Choice { theta0, icm, h };
            if out.len() <= extra && !out.contains(&c) {
                out.push(c);
            }
        }
        out
    }

    /// Monte Carlo polish of the stick probability: compass search over
    /// `(θ0, Icm, H)` with common random numbers, moving only to a lean
    /// inside an uncut window interval and only by [`Perturbed::improves`].
    /// `start_out` is `start`'s outcomes on `samples`. Returns the polished choice with its outcomes.
    pub(super) fn polish(
        &self,
        start: Choice,
        start_out: Vec<Outcome>,
        samples: &Samples,
    ) -> (Choice, Vec<Outcome>) {
        let (ilo, ihi) = self.problem.touchdown_icm_range();
        let (hlo, hhi) = self.problem.angular_momentum_range();
        let mut best = start;
        let mut best_out = start_out;
        // The perturbed bodies at the current configuration, shared by
        // every lean tried there (computed as far as the trials need them).
        let mut cfg = self.configured_lazily(best.icm, best.h);
        // And the window there, for the leans tried.
        let mut win = self.uncut_intervals(best.icm, best.h);
        let width = self.interval_of(best).map_or(0.05, |iv| iv.width_rad());
        let mut steps = [0.25 * width, 0.125 * (ihi - ilo), 0.125 * (hhi - hlo)];
        for _level in 0..LEVELS {
            let mut moved = true;
            while moved {
                moved = false;
                for dim in 0..3 {
                    if steps[dim] == 0.0 {
                        continue;
                    }
                    for sign in [1.0, -1.0] {
                        let mut c = best;
                        match dim {
                            0 => c.theta0 += sign * steps[0],
                            1 => c.icm = (c.icm + sign * steps[1]).clamp(ilo, ihi),
                            _ => c.h = (c.h + sign * steps[2]).clamp(hlo, hhi),
                        }
                        let inside = if dim == 0 {
                            contains(&win, c.theta0).is_some()
                        } else {
                            self.interval_of(c).is_some()
                        };
                        if c == best || !inside {
                            continue;
                        }
                        let same_body = if dim == 0 { Some(&mut cfg) } else { None };
                        if let Some(out) = self.improves(c, &best_out, same_body, samples) {
                            best = c;
                            best_out = out;
                            if dim != 0 {
                                cfg = self.configured_lazily(c.icm, c.h);
                                win = self.uncut_intervals(c.icm, c.h);
                            }
                            debug_assert_eq!(cfg.at(), (best.icm, best.h));
                            moved = true;
                            break;
                        }
                    }
                }
            }
            steps = steps.map(|s| 0.5 * s);
        }
        (best, best_out)
    }

    /// The polish's move rule: `c`'s outcomes on every sample if it sticks
    /// more often than the current best (outcomes `best_out`) by more than
    /// [`MOVE_Z`] standard errors of the paired difference on *all* samples
    /// ([`super::significantly_better`]), `None` otherwise. `c` is evaluated
    /// stage by stage ([`stage_ends`]) and dropped after a stage that
    /// [`keeps_going`] rejects, without evaluating the rest (a search rule,
    /// not an approximation: the outcomes returned are every sample's).
    /// `cfg`: the perturbed bodies at `c`'s `(Icm, H)`, if kept: the first
    /// [`cached_len`] samples' are computed there once and reused by every
    /// lean tried at that body; the rest are computed on the fly (storing
    /// every sample's body costs more memory traffic than recomputing it).
    pub(super) fn improves(
        &self,
        c: Choice,
        best_out: &[Outcome],
        mut cfg: Option<&mut Configured>,
        samples: &Samples,
    ) -> Option<Vec<Outcome>> {
        let n = samples.len().min(best_out.len());
        let cached = cached_len(n);
        let ends = stage_ends(n);
        let mut out: Vec<Outcome> = Vec::with_capacity(n);
        let (mut gain, mut loss) = (0, 0);
        for (stage, &end) in ends.iter().enumerate() {
            let from = out.len();
            match cfg.as_deref_mut() {
                Some(cfg) if end <= cached => {
                    self.configure_upto(cfg, samples, end);
                    out.extend(self.verdicts(c.theta0, &cfg.per_sample()[from..end]));
                }
                _ => out.extend(
                    self.outcomes_leans_in(c.icm, c.h, &[c.theta0], samples, from..end)
                        .pop()
                        .unwrap_or_default(),
                ),
            }
            let (g, l) = gain_loss(&out[from..end], &best_out[from..end]);
            gain += g;
            loss += l;
            if stage + 1 < ends.len() && !keeps_going(gain, loss, end, n) {
                return None;
            }
        }
        // The stages' counts cover all n samples: the move test is theirs.
        better_by_counts(gain, loss).then_some(out)
    }

    /// The uncut window interval containing `c.θ0` at its configuration.
    pub(super) fn interval_of(&self, c: Choice) -> Option<Interval> {
        if !(c.theta0.is_finite() && c.icm.is_finite() && c.h.is_finite()) {
            return None;
        }
        contains(&self.uncut_intervals(c.icm, c.h), c.theta0)
    }

    /// The uncut window intervals at `(icm, h)`.
    fn uncut_intervals(&self, icm: f64, h: f64) -> Vec<Interval> {
        let td = self.nominal(icm, h);
        window::window(&td, &self.window)
            .intervals
            .into_iter()
            .filter(|iv| !iv.is_cut())
            .collect()
    }
}

/// The interval of `uncut` containing `θ0` (none for a non-finite `θ0`).
fn contains(uncut: &[Interval], theta0: f64) -> Option<Interval> {
    uncut
        .iter()
        .find(|iv| theta0 >= iv.theta0_min_rad && theta0 <= iv.theta0_max_rad)
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::balance::BalanceRule;
    use crate::plan::PlanSettings;
    use crate::problem::Problem;

    /// docs/model.md §6.8: a trial's stages end at the first 1/40, 1/10 and
    /// 4/10 of the samples (rounded up), then at all of them; stages that
    /// would end where the previous one did are merged.
    #[test]
    fn a_trial_is_staged_on_a_fortieth_a_tenth_four_tenths_then_all() {
        assert_eq!(stage_ends(100_000), vec![2_500, 10_000, 40_000, 100_000]);
        assert_eq!(stage_ends(7), vec![1, 3, 7]);
        assert_eq!(stage_ends(1), vec![1]);
        assert!(stage_ends(0).is_empty());
    }

    /// The line of `keeps_going`, `z > 3 √(k/n) − 1.5`, checked on each
    /// side at hand-computed points.
    #[test]
    fn a_trial_goes_on_unless_it_lies_far_below_a_borderline_trial() {
        // k/n = 1/4: the line is z > 3 · 0.5 − 1.5 = 0.
        // z = 1/√201 = 0.071, then z = 0.
        assert!(keeps_going(101, 100, 25_000, 100_000));
        assert!(!keeps_going(100, 100, 25_000, 100_000));
        // k/n = 1/40: the line is 3/√40 − 1.5 = −1.0257.
        // z = −10/√100 = −1, then z = −11/√101 = −1.0945.
        assert!(keeps_going(45, 55, 2_500, 100_000));
        assert!(!keeps_going(45, 56, 2_500, 100_000));
        // No discordant pair: z = 0, above −1.0257 but below the 4/10
        // stage's line 3 √0.4 − 1.5 = 0.397.
        assert!(keeps_going(0, 0, 2_500, 100_000));
        assert!(!keeps_going(0, 0, 40_000, 100_000));
    }

    /// The staged trials still find a real improvement: started a tenth
    /// of its interval's width inside the lower edge of paper-double's
    /// stick optimum interval, the polish moves, its point sticks
    /// significantly more often than the start (paired z > 3), and the
    /// outcomes it returns are every sample's, those of evaluating its
    /// point from scratch.
    #[test]
    fn the_polish_moves_from_a_poor_start_to_a_significantly_better_point() {
        let problem = Problem::builtin("paper-double").expect("built in");
        let settings = PlanSettings::new(BalanceRule::Capture);
        let model = Perturbed::new(&problem, &settings);
        let c = model.optimise(Objective::StickProbability, 0)[0];
        let iv = model.interval_of(c).expect("the optimum lies in a window");
        let start = Choice {
            theta0: iv.theta0_min_rad + 0.1 * iv.width_rad(),
            ..c
        };
        let samples = Samples::new(1, 20_000);
        let start_out = model
            .outcomes_leans_in(
                start.icm,
                start.h,
                &[start.theta0],
                &samples,
                0..samples.len(),
            )
            .pop()
            .expect("one lean");
        let (best, best_out) = model.polish(start, start_out.clone(), &samples);
        assert_ne!(best, start, "the polish did not move");
        let (gain, loss) = gain_loss(&best_out, &start_out);
        assert!(better_by_counts(gain, loss), "gain {gain}, loss {loss}");
        let fresh = model.outcomes(best, &samples);
        let kept: Vec<bool> = best_out.iter().map(|o| o.sticks()).collect();
        assert_eq!(fresh, kept);
    }
}
