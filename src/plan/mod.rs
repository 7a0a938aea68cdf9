//! The robust landing planner: recommended touchdown targets `(θ0, Icm, ω0)`
//! that maximise the stick probability (default), the margin to the fall
//! boundaries, the time in window or the robust radius, under the problem's
//! `[uncertainty]` (docs/model.md §6).
//!
//! The work is split by job:
//!
//! - [`sampling`]: the uncertainty model `u ~ N(0, I₅)`, the model's domain
//!   (outside it a landing falls) and the Monte Carlo on common random
//!   numbers;
//! - [`linear`]: the linear–Gaussian model of the window edges at one body
//!   configuration (stick probability and robust radius in closed form);
//! - [`search`]: the optimisation over `(θ0, Icm, H)` on that model, and the
//!   Monte Carlo polish of the stick optimum;
//! - [`radius`]: the robust radius by design points (clarabel) checked along
//!   sampled rays on the nonlinear model.
//!
//! This module holds the public types, [`plan`] itself, the paper's
//! baseline and the Pareto front.
//!
//! # The figures of a target
//!
//! - `margin_rad`: distance from `θ0` to the nearer edge of its window
//!   interval; `timing_tolerance_s = margin_rad / ω0`;
//!   `time_in_window_s = (θmax − θmin) / ω0`.
//! - `robust_radius` and `robust_radius_sampled`: see [`radius`].
//! - `stick_probability`: the fraction of the `samples` seeded draws that
//!   stick on the nonlinear model, with its Wilson 95 % interval.
//!
//! # Which targets
//!
//! Each objective's optimum by the linear model (for the robust radius also
//! the next three grid points), the baseline, and the Monte Carlo polish of
//! the best of them are evaluated on every figure; each objective's target
//! is then the best of all these candidates by that objective on the real
//! figures ([`compare_targets`]), so no target scores below another on the
//! objective it optimises. Only leans inside a window interval whose ends
//! are both balance edges are candidates: an interval cut by the `θ0`
//! search bound ([`window::Interval::is_cut`]) is never recommended, nor used for
//! the baseline or the Pareto front (a problem whose only windows are cut
//! has no target).

pub mod failure;
pub mod flight;
pub mod linear;
pub mod radius;
pub mod sampling;
pub mod search;

use std::cmp::Ordering;

use rayon::prelude::*;
use serde::Serialize;

use crate::balance::BalanceRule;
use crate::model::Outcome;
use crate::problem::{Problem, Uncertainty};
use crate::stats;
use crate::window::{self, widest_uncut, WindowSettings};

pub use failure::FailureSplit;
use failure::Tally;
use sampling::Perturbed;
pub use sampling::{draws_read, significantly_better, Samples, STORED_DRAWS};

/// What the planner maximises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// Monte Carlo stick probability; ties broken by the robust radius.
    StickProbability,
    /// Distance to the nearer fall boundary (rad).
    Margin,
    /// Time the body spends in balanceable orientations (s).
    TimeInWindow,
    /// Robust radius (standard deviations).
    RobustRadius,
}

impl Objective {
    /// Every objective, in the order their optima are reported before
    /// ranking.
    pub const ALL: [Objective; 4] = [
        Objective::StickProbability,
        Objective::Margin,
        Objective::TimeInWindow,
        Objective::RobustRadius,
    ];

    /// The JSON / CLI name (`stick_probability`, `margin`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            Objective::StickProbability => "stick_probability",
            Objective::Margin => "margin",
            Objective::TimeInWindow => "time_in_window",
            Objective::RobustRadius => "robust_radius",
        }
    }
}

/// How to plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanSettings {
    /// What the first target maximises (the others are ranked by it too).
    pub objective: Objective,
    /// Monte Carlo draws shared by every candidate.
    pub samples: usize,
    /// Seed of the draws (and of the sampled radius's rays).
    pub seed: u64,
    /// Balance rule of the model.
    pub rule: BalanceRule,
    /// How window intervals are searched in `θ0`.
    pub window: WindowSettings,
}

impl PlanSettings {
    /// Defaults: stick probability, 100000 samples, seed 1.
    pub fn new(rule: BalanceRule) -> Self {
        PlanSettings {
            objective: Objective::StickProbability,
            samples: 100_000,
            seed: 1,
            rule,
            window: WindowSettings::default(),
        }
    }
}

/// A robust radius, or why there is none (never a number standing in for a
/// failure).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Radius {
    /// Every perturbation inside the `sigma`-standard-deviation ball still
    /// balances; the boundary is reached at `sigma`.
    Finite {
        /// The radius (standard deviations of `u`).
        sigma: f64,
    },
    /// Proved unbounded: no uncertain input moves `θ0'` or a window edge, so
    /// no perturbation reaches a boundary.
    Unbounded,
    /// The search did not establish a radius.
    Failed {
        /// Why: the solver's status or the stopping reason.
        reason: String,
    },
}

impl Radius {
    /// The radius if it is finite.
    pub fn sigma(&self) -> Option<f64> {
        match self {
            Radius::Finite { sigma } => Some(*sigma),
            _ => None,
        }
    }

    /// Value for ranking (larger is more robust): a failure ranks below
    /// every finite radius, an unbounded one above.
    pub fn score(&self) -> f64 {
        match self {
            Radius::Finite { sigma } => *sigma,
            Radius::Unbounded => f64::INFINITY,
            Radius::Failed { .. } => f64::NEG_INFINITY,
        }
    }

    /// For tables: the radius to three decimals, `unbounded`, or `failed`.
    pub fn label(&self) -> String {
        match self {
            Radius::Finite { sigma } => format!("{sigma:.3}"),
            Radius::Unbounded => "unbounded".to_string(),
            Radius::Failed { .. } => "failed".to_string(),
        }
    }

    /// `finite`, `unbounded` or `failed: <reason>` (CSV and summaries).
    pub fn status(&self) -> String {
        match self {
            Radius::Finite { .. } => "finite".to_string(),
            Radius::Unbounded => "unbounded".to_string(),
            Radius::Failed { reason } => format!("failed: {reason}"),
        }
    }
}

/// One recommended landing target and its figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Target {
    /// 1 = best by the plan's objective.
    pub rank: usize,
    /// The single objective this target is the optimum of (`None` for the
    /// baseline).
    pub optimises: Option<Objective>,
    /// Lean at touchdown (rad, positive backward).
    pub theta0_rad: f64,
    /// The same in degrees.
    pub theta0_deg: f64,
    /// Rotation rate at touchdown, `H / Icm` (rad/s).
    pub omega0_rad_s: f64,
    /// Body configuration at touchdown (kg m²).
    pub icm_kg_m2: f64,
    /// Flight angular momentum (kg m²/s).
    pub angular_momentum_kg_m2_s: f64,
    /// Ankle-to-CM distance `r(Icm)` (m).
    pub r_m: f64,
    /// Lower edge of the window interval containing `θ0` (rad).
    pub window_min_rad: f64,
    /// Upper edge of that interval (rad).
    pub window_max_rad: f64,
    /// Distance from `θ0` to the nearer edge (rad).
    pub margin_rad: f64,
    /// `margin_rad / ω0`: how early or late touchdown may come (s).
    pub timing_tolerance_s: f64,
    /// Interval width / `ω0` (s).
    pub time_in_window_s: f64,
    /// Robust radius by the conic design-point search.
    pub robust_radius: Radius,
    /// Robust radius checked on the nonlinear model along sampled rays.
    pub robust_radius_sampled: Radius,
    /// Fraction of the plan's samples that stick on the nonlinear model.
    pub stick_probability: f64,
    /// Wilson 95 % interval of that fraction.
    pub stick_probability_ci95: [f64; 2],
    /// The touchdown shape at `icm_kg_m2` when the problem has a body
    /// ([`Problem::touchdown_shape`]); `None` (JSON `null`) otherwise.
    pub shape: Option<crate::problem::TouchdownShape>,
    /// How the samples that do not stick fail ([`failure`]).
    pub failure_split: FailureSplit,
}

/// A point of the margin / time-in-window trade-off over `Icm`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParetoPoint {
    /// Body configuration (kg m²).
    pub icm_kg_m2: f64,
    /// `H / Icm` (rad/s).
    pub omega0_rad_s: f64,
    /// Centre of the widest uncut window interval (rad).
    pub theta0_rad: f64,
    /// Half its width (rad).
    pub margin_rad: f64,
    /// Its width / `ω0` (s).
    pub time_in_window_s: f64,
}

/// A plan for one problem.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    /// The problem's name.
    pub problem: String,
    /// What the first target maximises.
    pub objective: Objective,
    /// Balance rule used.
    pub rule: BalanceRule,
    /// Seed of the draws.
    pub seed: u64,
    /// Number of draws.
    pub samples: usize,
    /// The standard deviations planned against.
    pub uncertainty: Uncertainty,
    /// Empty when no balanceable landing exists ("no target").
    pub targets: Vec<Target>,
    /// The paper's conclusion: the centre of the widest uncut window
    /// interval at the largest `Icm`.
    pub baseline: Option<Target>,
    /// Non-dominated (margin, time in window) over `Icm`, in increasing `Icm`.
    pub pareto: Vec<ParetoPoint>,
}

/// A touchdown choice.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Choice {
    theta0: f64,
    icm: f64,
    h: f64,
}

/// Grid points beyond the optimum that the robust-radius search re-scores
/// on the real radius (the linear model's radius can mislead).
const ROBUST_EXTRA: usize = 3;

impl Perturbed<'_> {
    /// All figures of a touchdown choice but the stick probability (set by
    /// `with_outcomes`); `None` unless `θ0` lies in an uncut window
    /// interval.
    fn target(&self, c: Choice, seed: u64) -> Option<Target> {
        let iv = self.interval_of(c)?;
        let td = self.nominal(c.icm, c.h);
        let omega0 = td.omega0_rad_s;
        let margin = (c.theta0 - iv.theta0_min_rad).min(iv.theta0_max_rad - c.theta0);
        let (robust_radius, robust_radius_sampled) = self.radii(c, iv, seed);
        Some(with_outcomes(
            Target {
                rank: 0,
                optimises: None,
                theta0_rad: c.theta0,
                theta0_deg: c.theta0.to_degrees(),
                omega0_rad_s: omega0,
                icm_kg_m2: c.icm,
                angular_momentum_kg_m2_s: c.h,
                r_m: td.r_m,
                window_min_rad: iv.theta0_min_rad,
                window_max_rad: iv.theta0_max_rad,
                margin_rad: margin,
                timing_tolerance_s: margin / omega0.abs(),
                time_in_window_s: iv.width_rad() / omega0.abs(),
                robust_radius,
                robust_radius_sampled,
                stick_probability: 0.0,
                stick_probability_ci95: [0.0, 1.0],
                shape: self.problem.touchdown_shape(c.icm),
                failure_split: FailureSplit::empty(c.h),
            },
            &[],
        ))
    }

    /// The failure split of `c` from its outcomes on the plan's samples
    /// (each sample's class, [`crate::model::Touchdown::outcome`]); empty if
    /// there are none.
    fn failure_split(&self, c: Choice, outcomes: &[Outcome], samples: &Samples) -> FailureSplit {
        if outcomes.len() != samples.len() {
            return FailureSplit::empty(c.h);
        }
        outcomes
            .iter()
            .fold(Tally::default(), |t, &o| t.add(o.into()))
            .split(c.h)
    }
}

/// `t` with its stick probability and interval from its outcomes.
fn with_outcomes(t: Target, outcomes: &[Outcome]) -> Target {
    let k = outcomes.iter().filter(|o| o.sticks()).count() as u64;
    let n = outcomes.len() as u64;
    Target {
        stick_probability: if n > 0 { k as f64 / n as f64 } else { 0.0 },
        stick_probability_ci95: stats::wilson_95(k, n),
        ..t
    }
}

/// The value of `objective` for a target, then its tie-breaker (larger is
/// better; never NaN).
pub fn score(objective: Objective, t: &Target) -> (f64, f64) {
    let radius = t.robust_radius.score();
    let (a, b) = match objective {
        Objective::StickProbability => (t.stick_probability, radius),
        Objective::Margin => (t.margin_rad, t.stick_probability),
        Objective::TimeInWindow => (t.time_in_window_s, t.stick_probability),
        Objective::RobustRadius => (radius, t.stick_probability),
    };
    let clean = |x: f64| if x.is_nan() { f64::NEG_INFINITY } else { x };
    (clean(a), clean(b))
}

/// The one ranking rule of targets: `Less` when `a` is better than `b` by
/// `objective` (its [`score`], then the tie-breaker), `Equal` on a tie, so
/// that sorting with it puts the best first. Used by [`plan`] and by
/// `compare`.
pub fn compare_targets(objective: Objective, a: &Target, b: &Target) -> Ordering {
    let (sa, sb) = (score(objective, a), score(objective, b));
    sb.0.total_cmp(&sa.0).then(sb.1.total_cmp(&sa.1))
}

/// The candidates of a plan, each distinct choice (exact bits) listed and
/// evaluated on the samples at most once.
struct Candidates {
    choices: Vec<Choice>,
    outcomes: Vec<Option<Vec<Outcome>>>,
}

impl Candidates {
    /// Index of `c`, added if new.
    fn add(&mut self, c: Choice) -> usize {
        match self.choices.iter().position(|x| *x == c) {
            Some(k) => k,
            None => {
                self.choices.push(c);
                self.outcomes.push(None);
                self.choices.len() - 1
            }
        }
    }

    /// Evaluate candidates `ks` on the samples (those not yet evaluated),
    /// the leans of one body configuration `(Icm, H)` together: each
    /// sample's perturbed body is computed once for all of them.
    fn evaluate(&mut self, model: &Perturbed, ks: &[usize], samples: &Samples) {
        let mut todo: Vec<usize> = Vec::new();
        for &k in ks {
            if self.outcomes[k].is_none() && !todo.contains(&k) {
                todo.push(k);
            }
        }
        while let Some(&k0) = todo.first() {
            let body = |k: usize| (self.choices[k].icm, self.choices[k].h);
            let same: Vec<usize> = todo
                .iter()
                .copied()
                .filter(|&k| body(k) == body(k0))
                .take(64)
                .collect();
            todo.retain(|k| !same.contains(k));
            let leans: Vec<f64> = same.iter().map(|&k| self.choices[k].theta0).collect();
            let (icm, h) = body(k0);
            let outs = model.outcomes_leans_in(icm, h, &leans, samples, 0..samples.len());
            for (k, out) in same.into_iter().zip(outs) {
                self.outcomes[k] = Some(out);
            }
        }
    }
}

/// Plan one problem.
pub fn plan(problem: &Problem, settings: &PlanSettings) -> Plan {
    let model = Perturbed::new(problem, settings);
    let samples = Samples::shared(settings.seed, settings.samples);
    let mut cands = Candidates {
        choices: Vec::new(),
        outcomes: Vec::new(),
    };

    // Each single objective's candidates by the linear model: its optimum
    // and, for the robust radius, the next grid points.
    // The objectives are searched side by side (each search is sequential
    // past its grid, and the grid's linear models are shared: computed
    // first), then listed in their fixed order.
    model.linear_grid();
    let (optima, baseline) = rayon::join(
        || {
            Objective::ALL
                .par_iter()
                .map(|&o| {
                    let extra = if o == Objective::RobustRadius {
                        ROBUST_EXTRA
                    } else {
                        0
                    };
                    (o, model.optimise(o, extra))
                })
                .collect::<Vec<_>>()
        },
        || baseline_choice(&model),
    );
    let mut own: Vec<(Objective, Vec<usize>)> = optima
        .into_iter()
        .map(|(o, cs)| (o, cs.into_iter().map(|c| cands.add(c)).collect()))
        .collect();
    let baseline = baseline.map(|c| cands.add(c));

    // Evaluated on the samples: every objective's optimum and the baseline.
    let firsts: Vec<usize> = own
        .iter()
        .filter_map(|(_, ks)| ks.first().copied())
        .chain(baseline)
        .collect();
    cands.evaluate(&model, &firsts, &samples);

    // Polish the stick probability on the samples themselves, from the
    // evaluated candidate that sticks most often (the first such).
    let count = |out: &Vec<Outcome>| out.iter().filter(|o| o.sticks()).count();
    let start = cands
        .outcomes
        .iter()
        .enumerate()
        .filter_map(|(k, o)| o.as_ref().map(|o| (k, count(o))))
        .fold(None::<(usize, usize)>, |best, (k, n)| match best {
            Some((_, m)) if m >= n => best,
            _ => Some((k, n)),
        });
    // The polish runs beside the figures of the candidates so far (every
    // candidate's figures are computed once; stick probability where
    // evaluated), then the polished point's are added.
    // The Pareto front runs beside both (it needs only the windows).
    let (polished, (mut figures, pareto)) = rayon::join(
        || {
            start.map(|(j, _)| {
                let out = cands.outcomes[j].clone().unwrap_or_default();
                model.polish(cands.choices[j], out, &samples)
            })
        },
        || {
            rayon::join(
                || {
                    cands
                        .choices
                        .par_iter()
                        .map(|&c| model.target(c, settings.seed))
                        .collect::<Vec<Option<Target>>>()
                },
                || pareto(&model),
            )
        },
    );
    if let Some((c, out)) = polished {
        let k = cands.add(c);
        cands.outcomes[k] = Some(out);
        if let Some((_, ks)) = own
            .iter_mut()
            .find(|(o, _)| *o == Objective::StickProbability)
        {
            ks.insert(0, k);
        }
    }
    for k in figures.len()..cands.choices.len() {
        figures.push(model.target(cands.choices[k], settings.seed));
    }

    // Each objective's target: the best candidate by it on the real figures,
    // its own first on a tie. A chosen candidate not yet evaluated is
    // evaluated then; the stick probability is chosen last, among the
    // evaluated candidates only, so that no target sticks more often than
    // the stick target.
    let mut chosen_k: Vec<Option<usize>> = vec![None; own.len()];
    let order = (0..own.len())
        .filter(|&j| own[j].0 != Objective::StickProbability)
        .chain((0..own.len()).filter(|&j| own[j].0 == Objective::StickProbability));
    // Every candidate's figures with its stick probability where
    // evaluated (kept current as the loop below evaluates more).
    let score_of = |k: usize, cands: &Candidates| -> Option<Target> {
        figures[k].clone().map(|t| match &cands.outcomes[k] {
            Some(out) => with_outcomes(t, out),
            None => t,
        })
    };
    let mut scored: Vec<Option<Target>> = (0..figures.len())
        .into_par_iter()
        .map(|k| score_of(k, &cands))
        .collect();
    for j in order.collect::<Vec<_>>() {
        let (o, ks) = &own[j];
        if ks.is_empty() {
            continue;
        }
        let eligible = |k: &usize| {
            figures[*k].is_some()
                && (*o != Objective::StickProbability || cands.outcomes[*k].is_some())
        };
        let best = ks
            .iter()
            .copied()
            .chain(0..figures.len())
            .filter(eligible)
            .fold(None::<usize>, |best, k| match best {
                Some(b)
                    if scored[k]
                        .as_ref()
                        .zip(scored[b].as_ref())
                        .is_none_or(|(t, u)| compare_targets(*o, t, u) != Ordering::Less) =>
                {
                    Some(b)
                }
                _ => Some(k),
            });
        if let Some(k) = best {
            if cands.outcomes[k].is_none() {
                cands.evaluate(&model, &[k], &samples);
                scored[k] = score_of(k, &cands);
            }
            chosen_k[j] = Some(k);
        }
    }
    // The failure split of each target (and the baseline), once per
    // distinct candidate.
    let mut distinct: Vec<usize> = chosen_k.iter().flatten().copied().chain(baseline).collect();
    distinct.sort_unstable();
    distinct.dedup();
    let splits: Vec<(usize, FailureSplit)> = distinct
        .into_par_iter()
        .map(|k| {
            let out = cands.outcomes[k].as_deref().unwrap_or(&[]);
            (k, model.failure_split(cands.choices[k], out, &samples))
        })
        .collect();
    let split_of = |k: usize| -> FailureSplit {
        splits
            .iter()
            .find(|(j, _)| *j == k)
            .map(|(_, s)| s.clone())
            .unwrap_or_else(|| FailureSplit::empty(cands.choices[k].h))
    };
    let mut targets: Vec<Target> = Vec::new();
    for (j, k) in chosen_k.iter().enumerate() {
        let Some(k) = *k else { continue };
        let Some(t) = figures[k].clone() else {
            continue;
        };
        let out = cands.outcomes[k].as_deref().unwrap_or(&[]);
        targets.push(Target {
            optimises: Some(own[j].0),
            failure_split: split_of(k),
            ..with_outcomes(t, out)
        });
    }
    // The chosen objective's optimum first, the rest by the same objective.
    let chosen = settings.objective;
    targets.sort_by(|a, b| {
        (b.optimises == Some(chosen))
            .cmp(&(a.optimises == Some(chosen)))
            .then_with(|| compare_targets(chosen, a, b))
    });
    for (k, t) in targets.iter_mut().enumerate() {
        t.rank = k + 1;
    }
    let baseline = baseline.and_then(|k| {
        let t = figures[k].clone()?;
        Some(Target {
            failure_split: split_of(k),
            ..with_outcomes(t, cands.outcomes[k].as_deref().unwrap_or(&[]))
        })
    });

    Plan {
        problem: problem.name.clone(),
        objective: chosen,
        rule: settings.rule,
        seed: settings.seed,
        samples: settings.samples,
        uncertainty: problem.uncertainty,
        targets,
        baseline,
        pareto,
    }
}

/// The paper's recommendation: the centre of the widest uncut window interval at
/// the largest `Icm` (and, when `H` is free, the smallest `H`: "a smaller
/// angular momentum").
fn baseline_choice(model: &Perturbed) -> Option<Choice> {
    let (_, icm) = model.problem.touchdown_icm_range();
    let (h, _) = model.problem.angular_momentum_range();
    let win = window::window(&model.nominal(icm, h), &model.window);
    let iv = widest_uncut(&win.intervals)?;
    Some(Choice {
        theta0: iv.centre_rad(),
        icm,
        h,
    })
}

/// Margin at the window centre against time in window over `Icm` (at the
/// baseline's `H`), keeping the non-dominated points.
fn pareto(model: &Perturbed) -> Vec<ParetoPoint> {
    let (ilo, ihi) = model.problem.touchdown_icm_range();
    let (h, _) = model.problem.angular_momentum_range();
    let n = if ihi > ilo { 41 } else { 1 };
    let points: Vec<ParetoPoint> = window::linspace(ilo, ihi, n)
        .into_par_iter()
        .filter_map(|icm| {
            let td = model.nominal(icm, h);
            let win = window::window(&td, &model.window);
            let iv = *widest_uncut(&win.intervals)?;
            Some(ParetoPoint {
                icm_kg_m2: icm,
                omega0_rad_s: td.omega0_rad_s,
                theta0_rad: iv.centre_rad(),
                margin_rad: 0.5 * iv.width_rad(),
                time_in_window_s: iv.width_rad() / td.omega0_rad_s.abs(),
            })
        })
        .collect();
    points
        .iter()
        .filter(|p| {
            !points.iter().any(|q| {
                q.margin_rad >= p.margin_rad
                    && q.time_in_window_s >= p.time_in_window_s
                    && (q.margin_rad > p.margin_rad || q.time_in_window_s > p.time_in_window_s)
            })
        })
        .copied()
        .collect()
}

/// Monte Carlo outcomes of an arbitrary touchdown `(θ0, Icm, H)` with the
/// plan's samples: for tests and comparisons on the same samples.
pub fn outcomes_at(
    problem: &Problem,
    settings: &PlanSettings,
    samples: &Samples,
    theta0_rad: f64,
    icm_kg_m2: f64,
    angular_momentum_kg_m2_s: f64,
) -> Vec<bool> {
    let model = Perturbed::new(problem, settings);
    model.outcomes(
        Choice {
            theta0: theta0_rad,
            icm: icm_kg_m2,
            h: angular_momentum_kg_m2_s,
        },
        samples,
    )
}

/// The failure split ([`failure`]) of an arbitrary touchdown `(θ0, Icm,
/// H)` on the plan's samples, every sample classified from scratch (its
/// `stuck` count is that of [`outcomes_at`]).
pub fn failure_split_at(
    problem: &Problem,
    settings: &PlanSettings,
    samples: &Samples,
    theta0_rad: f64,
    icm_kg_m2: f64,
    angular_momentum_kg_m2_s: f64,
) -> FailureSplit {
    let model = Perturbed::new(problem, settings);
    let c = Choice {
        theta0: theta0_rad,
        icm: icm_kg_m2,
        h: angular_momentum_kg_m2_s,
    };
    let mut tally = Tally::default();
    samples.for_each_run(0..samples.len(), |_, run| {
        let part = run
            .par_iter()
            .with_min_len(2048)
            .fold(Tally::default, |t, u| t.add(model.classify(c, u)))
            .reduce(Tally::default, Tally::merge);
        tally = tally.merge(part);
    });
    tally.split(c.h)
}

/// [`outcomes_at`] for several leans at one body
/// configuration `(Icm, H)`, by the planner's path (each sample's perturbed
/// body computed once and shared by every lean): the same outcomes bit for
/// bit.
pub fn outcomes_at_leans(
    problem: &Problem,
    settings: &PlanSettings,
    samples: &Samples,
    theta0_rad: &[f64],
    icm_kg_m2: f64,
    angular_momentum_kg_m2_s: f64,
) -> Vec<Vec<bool>> {
    let model = Perturbed::new(problem, settings);
    theta0_rad
        .chunks(64)
        .flat_map(|leans| {
            model.outcomes_leans_in(
                icm_kg_m2,
                angular_momentum_kg_m2_s,
                leans,
                samples,
                0..samples.len(),
            )
        })
        .map(|out| out.iter().map(|o| o.sticks()).collect())
        .collect()
}

/// One point of a stick-probability-against-`Icm` curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StickPoint {
    /// Body configuration (kg m²).
    pub icm_kg_m2: f64,
    /// `H / Icm` (rad/s).
    pub omega0_rad_s: f64,
    /// The best lean at this `Icm` by the linear model.
    pub theta0_rad: f64,
    /// Monte Carlo, on the plan's samples.
    pub stick_probability: f64,
}

/// Stick probability against `Icm` over the problem's touchdown range, at
/// the baseline's `H`, each at its best lean (`n` points).
pub fn stick_curve(problem: &Problem, settings: &PlanSettings, n: usize) -> Vec<StickPoint> {
    let model = Perturbed::new(problem, settings);
    let samples = Samples::shared(settings.seed, settings.samples);
    let (ilo, ihi) = problem.touchdown_icm_range();
    let (h, _) = problem.angular_momentum_range();
    window::linspace(ilo, ihi, if ihi > ilo { n } else { 1 })
        .into_iter()
        .filter_map(|icm| {
            let (theta0, _) = model.best_at(Objective::StickProbability, icm, h)?;
            let c = Choice { theta0, icm, h };
            let k = model.outcomes(c, &samples).iter().filter(|&&s| s).count();
            Some(StickPoint {
                icm_kg_m2: icm,
                omega0_rad_s: h / icm,
                theta0_rad: theta0,
                stick_probability: k as f64 / samples.len().max(1) as f64,
            })
        })
        .collect()
}
