//! The model under perturbation and its Monte Carlo (docs/model.md §6).
//!
//! # The uncertainty model
//!
//! A perturbation is `δ = S u` with `u ~ N(0, I₅)` and
//! `S = diag(σ_timing, σ_Icm, σ_H,rel, σ_vx0, σ_vy0)`:
//!
//! ```text
//! Icm' = clamp(Icm + σ_Icm u₁, Imin, Imax)     (the body cannot pass its range)
//! H'   = H (1 + σ_H u₂),   ω0' = H' / Icm',   r' = r(Icm')
//! vx0' = vx0 + σ_vx u₃,    vy0' = vy0 + σ_vy u₄
//! θ0'  = θ0 + ω0' σ_t u₀                        (touchdown early or late)
//! ```
//!
//! # The model's domain
//!
//! A perturbed landing sticks iff it lies inside the domain of the
//! impact–balance model *and* balances there ([`Touchdown::margin`] > 0).
//! Outside the domain the landing is a fall:
//!
//! - any perturbed input (`Icm'`, `H'`, `ω0'`, `vx0'`, `vy0'`, `θ0'`) not
//!   finite (an infinite or NaN standard deviation);
//! - `|θ0'| ≥ π/2` (the CM at or below ankle height at touchdown: the
//!   inverted pendulum of eqs. 1–5 no longer describes a landing, and the
//!   trigonometry of eq. 3 would wrap round);
//! - no physical root of the impact equation (margin −∞);
//! - `|θi| ≥ π/2` after impact (likewise for the balance phase: the energy
//!   integrals `V_toe`, `V_heel` are only the pendulum's potentials for
//!   `|θ| < π/2`).
//!
//! Without this rule a huge timing noise spread `θ0'` over many turns and
//! the periodic trigonometry let a fraction of them "balance" (issue 7,
//! defect 2).
//!
//! # Monte Carlo evaluation
//!
//! Every candidate `(θ0, Icm, H)` is evaluated on the same seeded draws
//! (common random numbers), every sample on the nonlinear model: no sample's
//! verdict is guessed. What is saved is recomputation: the perturbed body
//! (`Icm'`, `r'`, `ω0'`, the balance body's static window) and the lean
//! shift `ω0' σ_t u₀` depend on `(Icm, H)` but not on `θ0`, so the
//! candidates sharing a body configuration are evaluated together, each
//! sample's body computed once for all their leans
//! (`Perturbed::outcomes_leans`), and the polish keeps the bodies of its
//! screening samples (`Configured`) for every lean it tries there. The
//! arithmetic is the same expressions in the same order as
//! `Perturbed::sticks`, so the outcomes are bit for bit those of
//! evaluating every sample from scratch (tested against brute force, the
//! public `outcomes_at`). The draws themselves are drawn once per seed and
//! size and shared ([`Samples::shared`]); past [`STORED_DRAWS`] they are
//! not held but regenerated a block at a time whenever read
//! ([`Samples::for_each_run`]), so that a plan's memory does not grow with
//! its sample count.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use super::failure::SampleClass;
use super::linear::LinearWindow;
use super::{Choice, PlanSettings};
use crate::balance::BalanceRule;
use crate::model::{Outcome, Shape, Touchdown};
use crate::problem::Problem;
use crate::stats::Rng;
use crate::window::WindowSettings;

/// Standard normal perturbations shared by every candidate (common random
/// numbers), drawn from the seed: held whole up to [`STORED_DRAWS`] draws,
/// beyond that regenerated a block at a time from the generator's state at
/// the block's start (the same numbers, bit for bit), so that a plan's
/// memory does not grow with its sample count (40 bytes a draw: 400 MB at
/// 10⁷). Read them with [`Samples::for_each_run`].
pub struct Samples {
    seed: u64,
    n: usize,
    /// Every draw, in order, when `n ≤ STORED_DRAWS`; else empty.
    stored: Vec<[f64; 5]>,
    /// The generator at the start of each block of [`DRAW_BLOCK`] draws
    /// (when the draws are not stored).
    starts: Vec<Rng>,
}

/// Draws read by every plan of this process so far ([`draws_read`]).
static DRAWS_READ: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// How many draws the plans of this process have evaluated so far: each
/// evaluation of a candidate on `k` samples (a landing, or a flight and its
/// landing) adds `k`, a block at a time as it is done. A front end polls it
/// to show a long plan's progress; it only grows.
pub fn draws_read() -> u64 {
    DRAWS_READ.load(std::sync::atomic::Ordering::Relaxed)
}

/// The most draws [`Samples`] holds whole (40 MB); a larger set is
/// regenerated block by block whenever it is read.
pub const STORED_DRAWS: usize = 1 << 20;

impl Samples {
    /// `n` draws of `u ~ N(0, I₅)` from `seed` (Box–Muller on xoshiro256**):
    /// per draw three [`Rng::normal_pair`]s, the fifth coordinate the first
    /// of the third pair. The generator's bits are drawn in order (cheap),
    /// the transforms run in parallel with the same expressions, so the
    /// numbers are bit for bit those of calling `normal_pair` in turn
    /// (tested).
    pub fn new(seed: u64, n: usize) -> Self {
        let mut rng = Rng::new(seed);
        if n > STORED_DRAWS {
            // Only the generator's state at each block's start is kept.
            let mut starts = Vec::with_capacity(n.div_ceil(DRAW_BLOCK));
            let mut left = n;
            while left > 0 {
                starts.push(rng.clone());
                let len = left.min(DRAW_BLOCK);
                for _ in 0..6 * len {
                    rng.next_u64();
                }
                left -= len;
            }
            return Samples {
                seed,
                n,
                stored: Vec::new(),
                starts,
            };
        }
        let mut u: Vec<[f64; 5]> = Vec::with_capacity(n);
        // A block of bits at a time, so that the bits (48 bytes a draw) are
        // never all held beside the draws (40 bytes).
        while u.len() < n {
            draw_block(&mut rng, (n - u.len()).min(DRAW_BLOCK), &mut u);
        }
        Samples {
            seed,
            n,
            stored: u,
            starts: Vec::new(),
        }
    }

    /// The draws of `(seed, n)`, shared: the last set drawn is kept, so the
    /// plans of a batch with one seed and sample count draw them once.
    pub fn shared(seed: u64, n: usize) -> Arc<Samples> {
        static LAST: Mutex<Option<Arc<Samples>>> = Mutex::new(None);
        let mut last = LAST.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(s) = last.as_ref() {
            if s.seed == seed && s.len() == n {
                return Arc::clone(s);
            }
        }
        let s = Arc::new(Samples::new(seed, n));
        *last = Some(Arc::clone(&s));
        s
    }

    /// Number of draws.
    pub fn len(&self) -> usize {
        self.n
    }

    /// No draws at all.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The draws of `range` (clipped to the draws), in order, as runs of
    /// consecutive draws: `f(first, run)` with `run` the draws `first..`, a
    /// block (65 536 draws, 2.6 MB) at most, held or regenerated; each run
    /// is counted in [`draws_read`] once `f` has returned.
    pub fn for_each_run(
        &self,
        range: std::ops::Range<usize>,
        mut f: impl FnMut(usize, &[[f64; 5]]),
    ) {
        let (lo, hi) = (range.start, range.end.min(self.n));
        if lo >= hi {
            return;
        }
        let mut block = Vec::new();
        for k in lo / DRAW_BLOCK..hi.div_ceil(DRAW_BLOCK) {
            let first = k * DRAW_BLOCK;
            let (a, b) = (lo.max(first), hi.min(first + DRAW_BLOCK));
            if self.starts.is_empty() {
                f(a, &self.stored[a..b]);
            } else {
                block.clear();
                let mut rng = self.starts[k].clone();
                draw_block(&mut rng, (self.n - first).min(DRAW_BLOCK), &mut block);
                f(a, &block[a - first..b - first]);
            }
            // Counted once evaluated, so that progress moves with the work.
            DRAWS_READ.fetch_add((b - a) as u64, std::sync::atomic::Ordering::Relaxed);
        }
    }

    /// The draws of `range`, collected (tests and small ranges: a whole
    /// large set collected is the memory [`Samples`] avoids holding).
    pub fn draws(&self, range: std::ops::Range<usize>) -> Vec<[f64; 5]> {
        let mut out = Vec::with_capacity(range.len().min(self.n));
        self.for_each_run(range, |_, run| out.extend_from_slice(run));
        out
    }
}

/// Append `len` draws from `rng` to `u` (module docs of [`Samples::new`]):
/// the bits in order, the transforms in parallel.
fn draw_block(rng: &mut Rng, len: usize, u: &mut Vec<[f64; 5]>) {
    let mut bits: Vec<[u64; 6]> = Vec::with_capacity(len);
    for _ in 0..len {
        let mut b = [0u64; 6];
        for x in &mut b {
            *x = rng.next_u64();
        }
        bits.push(b);
    }
    u.par_extend(bits.par_iter().with_min_len(CHUNK).map(|b| {
        let (a, b0) = normal_pair(b[0], b[1]);
        let (c, d) = normal_pair(b[2], b[3]);
        let (e, _) = normal_pair(b[4], b[5]);
        [a, b0, c, d, e]
    }));
}

/// [`Rng::uniform`] of a generator output: 53 random bits, never 0.
fn uniform(bits: u64) -> f64 {
    ((bits >> 11) as f64 + 0.5) / (1u64 << 53) as f64
}

/// [`Rng::normal_pair`] of two consecutive generator outputs.
fn normal_pair(first: u64, second: u64) -> (f64, f64) {
    let r = (-2.0 * uniform(first).ln()).sqrt();
    let (s, c) = (std::f64::consts::TAU * uniform(second)).sin_cos();
    (r * c, r * s)
}

/// Samples per rayon task.
const CHUNK: usize = 2048;

/// Draws whose generator bits [`Samples::new`] holds at a time (3 MB).
const DRAW_BLOCK: usize = 1 << 16;

/// Samples per rayon task for a run of `n`: [`CHUNK`], smaller for short
/// runs (the polish's screens) so that both cores stay busy to the end,
/// down to 256.
fn chunk_for(n: usize) -> usize {
    (n / 16).clamp(256, CHUNK)
}

/// The model under perturbation, for one problem.
pub(super) struct Perturbed<'p> {
    pub(super) problem: &'p Problem,
    pub(super) rule: BalanceRule,
    /// `[σ_t, σ_Icm, σ_H,rel, σ_vx0, σ_vy0]`, as given (possibly not finite).
    pub(super) sigma: [f64; 5],
    pub(super) window: WindowSettings,
    /// The linear window models computed so far, by the exact bits of
    /// `(Icm, H)`: every objective's search visits the same grid.
    pub(super) linear: Mutex<LinearCache>,
    /// The shapes at the ends of the inertia range, where the clamp of
    /// `Icm'` puts every sample that would leave it.
    ends: [Shape; 2],
}

/// Linear window models by the bits of `(Icm, H)`.
pub(super) type LinearCache = HashMap<(u64, u64), Arc<Vec<LinearWindow>>>;

/// A perturbed body configuration: the touchdown and the lean shift
/// `ω0' σ_t u₀` (`None`: outside the model's domain, a fall).
pub(super) type Shifted = Option<(Touchdown, f64)>;

/// The perturbed configurations of the first samples at one `(Icm, H)`,
/// computed on demand ([`Perturbed::configure_upto`]).
pub(super) struct Configured {
    icm: f64,
    h: f64,
    per_sample: Vec<Shifted>,
}

impl<'p> Perturbed<'p> {
    pub(super) fn new(problem: &'p Problem, settings: &PlanSettings) -> Self {
        Perturbed {
            problem,
            rule: settings.rule,
            sigma: problem.uncertainty.sigmas(),
            window: settings.window,
            linear: Mutex::new(HashMap::new()),
            ends: [
                Shape::new(problem, problem.gymnast.inertia_min_kg_m2),
                Shape::new(problem, problem.gymnast.inertia_max_kg_m2),
            ],
        }
    }

    /// Every standard deviation is finite (NaN and ±∞ are not).
    pub(super) fn sigmas_finite(&self) -> bool {
        self.sigma.iter().all(|s| s.is_finite())
    }

    /// The perturbed configuration of `(icm, h)` under `u`, or `None` if any
    /// perturbed input is not finite. Never passes a non-finite `Icm` on.
    pub(super) fn configure(&self, icm: f64, h: f64, u: &[f64; 5]) -> Shifted {
        let g = &self.problem.gymnast;
        let d = &self.problem.dismount;
        let s = self.sigma;
        let raw = icm + s[1] * u[1];
        if raw.is_nan() {
            return None;
        }
        let icm = raw.clamp(g.inertia_min_kg_m2, g.inertia_max_kg_m2);
        let direction = h.signum();
        let h = h * (1.0 + s[2] * u[2]);
        let omega0 = h / icm;
        // Mirrored with the somersault (as the flight planner's draws): a
        // forward problem's draws are its backward mirror's, sample for sample.
        let vx0 = d.vx0_m_s + direction * (s[3] * u[3]);
        let vy0 = d.vy0_m_s + s[4] * u[4];
        let shift = omega0 * s[0] * u[0];
        let finite = [h, omega0, vx0, vy0, shift, icm];
        if !finite.iter().all(|x| x.is_finite()) {
            return None;
        }
        // A clamped sample's shape is an end's, computed once (the same
        // numbers as computing it again).
        let fresh;
        let shape = match self.ends.iter().find(|e| e.icm_kg_m2 == icm) {
            Some(end) => end,
            None => {
                fresh = Shape::new(self.problem, icm);
                &fresh
            }
        };
        let td = Touchdown::with_shape(self.problem, self.rule, shape, omega0, vx0, vy0);
        Some((td, shift))
    }

    /// Touchdown and `θ0'` after the perturbation `u` of `c`; `None` outside
    /// the inputs' domain.
    pub(super) fn apply(&self, c: Choice, u: &[f64; 5]) -> Option<(Touchdown, f64)> {
        let (td, shift) = self.configure(c.icm, c.h, u)?;
        Some((td, c.theta0 + shift))
    }

    /// The balance margin (J) at `θ0` on the model's domain: −∞ where
    /// `|θ0| ≥ π/2` (or NaN), where the impact has no root, or where
    /// `|θi| ≥ π/2` ([`Touchdown::margin`], which applies the same domain).
    pub(super) fn margin(&self, td: &Touchdown, theta0: f64) -> f64 {
        let m = td.margin(theta0, None).margin_j;
        if m.is_nan() {
            f64::NEG_INFINITY
        } else {
            m
        }
    }

    /// Whether the landing `c` perturbed by `u` sticks: the reference
    /// evaluation on the nonlinear model.
    pub(super) fn sticks(&self, c: Choice, u: &[f64; 5]) -> bool {
        match self.apply(c, u) {
            Some((td, theta0)) => self.margin(&td, theta0) > 0.0,
            None => false,
        }
    }

    /// How the landing `c` perturbed by `u` ends, for the failure split
    /// ([`super::failure`]): stuck exactly when [`Perturbed::sticks`] is
    /// (the same expressions), else the direction of the fall.
    pub(super) fn classify(&self, c: Choice, u: &[f64; 5]) -> SampleClass {
        match self.apply(c, u) {
            Some((td, theta0)) => td.outcome_full(theta0).into(),
            None => SampleClass::Unclassified,
        }
    }

    /// The unperturbed touchdown at `(icm, h)`.
    pub(super) fn nominal(&self, icm: f64, h: f64) -> Touchdown {
        Touchdown::new(self.problem, self.rule, icm, h / icm)
    }

    /// Outcome of every sample, each evaluated from scratch (the reference
    /// the cached paths are tested against).
    pub(super) fn outcomes(&self, c: Choice, samples: &Samples) -> Vec<bool> {
        let mut out = Vec::with_capacity(samples.len());
        samples.for_each_run(0..samples.len(), |_, run| {
            out.par_extend(
                run.par_iter()
                    .with_min_len(CHUNK)
                    .map(|u| self.sticks(c, u)),
            );
        });
        out
    }

    /// [`Perturbed::outcomes_leans`] on the draws `range` of `samples`, run
    /// by run ([`Samples::for_each_run`]): the same outcomes, sample for
    /// sample.
    pub(super) fn outcomes_leans_in(
        &self,
        icm: f64,
        h: f64,
        leans: &[f64],
        samples: &Samples,
        range: std::ops::Range<usize>,
    ) -> Vec<Vec<Outcome>> {
        let mut outs: Vec<Vec<Outcome>> = vec![Vec::new(); leans.len()];
        samples.for_each_run(range, |_, run| {
            for (o, part) in outs.iter_mut().zip(self.outcomes_leans(icm, h, leans, run)) {
                if o.is_empty() {
                    *o = part;
                } else {
                    o.extend(part);
                }
            }
        });
        outs
    }

    /// Outcomes at several leans of one body configuration `(icm, h)` on
    /// the draws `u` (any slice of the samples): each sample's perturbed
    /// body computed once and tried at every lean, with the expressions of
    /// [`Perturbed::sticks`] and [`Perturbed::classify`], so each vector is,
    /// sample for sample, what those give from scratch (the verdict of
    /// [`Perturbed::outcomes`], the class of [`Perturbed::classify`]).
    pub(super) fn outcomes_leans(
        &self,
        icm: f64,
        h: f64,
        leans: &[f64],
        u: &[[f64; 5]],
    ) -> Vec<Vec<Outcome>> {
        let n = leans.len();
        // The leans in increasing order, so that each is judged from its
        // nearest neighbour's solve where it can be (`outcome_near`).
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| leans[a].total_cmp(&leans[b]));
        // One vector per lean, written in place: each task gets its
        // samples' stretch of every lean's vector.
        let chunk = chunk_for(u.len());
        let mut outs: Vec<Vec<Outcome>> = vec![vec![Outcome::Undefined; u.len()]; n];
        let mut stretches: Vec<Vec<&mut [Outcome]>> = Vec::new();
        for lean in &mut outs {
            for (k, stretch) in lean.chunks_mut(chunk).enumerate() {
                if k == stretches.len() {
                    stretches.push(Vec::with_capacity(n));
                }
                stretches[k].push(stretch);
            }
        }
        u.par_chunks(chunk)
            .zip(stretches.into_par_iter())
            .for_each(|(draws, mut stretch)| {
                for (i, u) in draws.iter().enumerate() {
                    // Borrowed in place: moving the touchdown out of the
                    // `Option` would copy it.
                    let configured = self.configure(icm, h, u);
                    let Some((td, shift)) = &configured else {
                        continue;
                    };
                    let shift = *shift;
                    let mut anchor = None;
                    for &j in &order {
                        let theta0 = leans[j] + shift;
                        let near = anchor.as_mut().and_then(|a| td.outcome_near(a, theta0));
                        stretch[j][i] = near.unwrap_or_else(|| {
                            if n == 1 {
                                return td.outcome(theta0);
                            }
                            td.outcome_anchored(theta0, &mut anchor)
                        });
                    }
                }
            });
        outs
    }

    /// The perturbed configurations at `(icm, h)`, none computed yet (see
    /// [`Perturbed::configure_upto`]).
    pub(super) fn configured_lazily(&self, icm: f64, h: f64) -> Configured {
        Configured {
            icm,
            h,
            per_sample: Vec::new(),
        }
    }

    /// Compute `cfg`'s configurations of the first `n` samples, those not
    /// computed yet.
    pub(super) fn configure_upto(&self, cfg: &mut Configured, samples: &Samples, n: usize) {
        let (icm, h) = (cfg.icm, cfg.h);
        let from = cfg.per_sample.len();
        let n = n.min(samples.len());
        if n > from {
            let chunk = chunk_for(n - from);
            samples.for_each_run(from..n, |_, run| {
                cfg.per_sample.par_extend(
                    run.par_iter()
                        .with_min_len(chunk)
                        .map(|u| self.configure(icm, h, u)),
                );
            });
        }
    }

    /// Outcomes at lean `θ0` of a run of precomputed configurations (a
    /// prefix or the rest of [`Configured::per_sample`]).
    pub(super) fn verdicts(&self, theta0: f64, per_sample: &[Shifted]) -> Vec<Outcome> {
        per_sample
            .par_iter()
            .with_min_len(chunk_for(per_sample.len()))
            .map(|s| match s {
                Some((td, shift)) => td.outcome(theta0 + shift),
                None => Outcome::Undefined,
            })
            .collect()
    }
}

impl Configured {
    /// The body configuration `(Icm, H)` these were computed at.
    pub(super) fn at(&self) -> (f64, f64) {
        (self.icm, self.h)
    }

    /// The per-sample configurations, in sample order.
    pub(super) fn per_sample(&self) -> &[Shifted] {
        &self.per_sample
    }
}

/// `a` sticks more often than `b` on the same samples, by more than three
/// standard errors of the paired difference (McNemar).
pub fn significantly_better(a: &[bool], b: &[bool]) -> bool {
    better_by_pairs(a.iter().zip(b).map(|(&x, &y)| (x, y)))
}

/// Standard errors of the paired difference by which a candidate must
/// stick more often to count as better ([`significantly_better`]).
pub(super) const MOVE_Z: f64 = 3.0;

/// McNemar's rule over paired verdicts `(a sticks, b sticks)`.
fn better_by_pairs(pairs: impl Iterator<Item = (bool, bool)>) -> bool {
    let (mut gain, mut loss) = (0u64, 0u64);
    for (x, y) in pairs {
        match (x, y) {
            (true, false) => gain += 1,
            (false, true) => loss += 1,
            _ => {}
        }
    }
    better_by_counts(gain, loss)
}

/// McNemar's rule from the counts of discordant pairs: `gain` where the
/// candidate sticks and the other falls, `loss` the reverse.
pub(super) fn better_by_counts(gain: u64, loss: u64) -> bool {
    let diff = gain as f64 - loss as f64;
    diff > MOVE_Z * ((gain + loss) as f64).sqrt()
}
