//! The band of landing windows (Fig. 4; docs/model.md §4.5): many `ω0`,
//! by continuation of the full scan's decisions.
//!
//! # Many `ω0`: continuation ([`band`], [`touchdown_band`], [`band_parallel`])
//!
//! Along a band the full scan's decisions change rarely, so each window
//! after the first two of a chunk of consecutive `ω0` reuses them, and only
//! re-decides what can have changed (docs/model.md §4.5):
//!
//! - **Grid signs and the local-maximum pattern** are kept from the last
//!   evaluation of each grid point, at `ω0'`, together with a bound
//!   `L_j ≥ |∂M/∂ω0|` at each point: twice the largest rate that point or
//!   either neighbour has shown in this chunk, and at least a quarter
//!   (`LOCAL_RATE_SPAN`) of `L`, twice the largest any grid point has
//!   shown (docs/model.md §4.5: next to an edge the margin moves far more
//!   slowly in `ω0` than deep inside or outside the window). A stored `M_j`
//!   keeps its sign while `|M_j| > L_j |ω0 − ω0'|`, and a comparison
//!   `M_j ≥ M_k` holds while `|M_j − M_k| > max(L_j, L_k) (|ω0 − ω0'_j| +
//!   |ω0 − ω0'_k|)`; each is stored as its reach (`|M_j| / L_j`,
//!   `|M_j − M_k| / max(L_j, L_k)`), and a point whose reach no longer covers
//!   `ω0` is evaluated again, until none is left and `L` is stable. One
//!   sample every second `ω0`, in turn, is evaluated anyway (which also
//!   refreshes the bounds and re-checks points at −∞). Each solve starts
//!   from the point's last root moved by its drift in `ω0`.
//! - **A maximised hidden maximum** `M* ≤ 0` stays non-positive while
//!   `M* + L |ω0 − ω0'| < 0`.
//! - **A changed grid sign or local-maximum pattern** (an edge crossed a
//!   grid point) is decided again from the certified grid as the full scan
//!   decides: a new sampled local maximum has its halves searched, and each
//!   cell that holds an edge (a sign change, or a hidden interval's two
//!   cells) is taken by the one tracked edge of its direction predicted
//!   inside it.
//! - **Each edge** is predicted by quadratic extrapolation in `ω0` of its last
//!   three positions (its impact root likewise, as the warm start), and the
//!   margin evaluated there with its tangent along `θ0`
//!   ([`Touchdown::margin_tangent`]): where the tangent's error bound
//!   certifies the margin's signs a quarter of the tolerance either side of
//!   the tangent's root, that root is the edge (`tangent_edge`). Otherwise
//!   it is refined by secant steps starting with the slope `∂M/∂θ0` carried
//!   from the last `ω0`. Every step lands a quarter of the tolerance beyond its
//!   estimate, so that two evaluations soon straddle the edge: it is
//!   accepted only inside a bracket `[a, b]` with `M(a) ≤ 0 < M(b)` (or the
//!   reverse) of width at most [`BAND_EDGE_TOL_RAD`], inside the grid cell
//!   assigned to it, with no other sign change among the points evaluated;
//!   a secant step leaving a wider bracket hands over to Brent's method on
//!   it.
//!
//! Any test that fails — a hidden maximum may have become positive, a cell
//! has no tracked edge or more than one, an edge does not converge within a
//! few steps or leaves its cell, the edges change order — sends that `ω0`
//! to the full scan, which restarts the bookkeeping. While all of them pass,
//! the full scan at this `ω0` would see the same grid signs and local maxima
//! and hence return the same intervals, each edge in the same cell: the
//! continuation returns the full scan's intervals (with the same cut flags),
//! edges within [`BAND_EDGE_TOL_RAD`] instead of `edge_tol_rad`. A band is
//! cut into chunks of [`BAND_CHUNK`] consecutive `ω0`, each starting afresh,
//! so that [`band_parallel`] (chunks on all cores) returns exactly what
//! [`band`] does.
//!
//! The rate bounds are made from the rates seen, not proved. A stress test
//! (docs/model.md §4.5, "Stress tests") found no window where the band and
//! the full scan disagree on 300 hard random problems (780 000 windows),
//! and both agreeing with a dense scan on 36 000 windows.

use crate::balance::BalanceRule;
use crate::model::Touchdown;
use crate::problem::Problem;

use super::scan::{assemble, full_scan, grid, jump_cells, Layout};
use super::{linspace, window, Intervals, Window, WindowSettings};

mod certificates;
mod continuation;
mod edge;

use certificates::stored_reach;
use edge::{Recent, TrackedEdge};

/// The edge tolerance (rad) of the band's continuation: each edge is
/// bracketed to this width, half the 1e-9 rad the windows promise, so that
/// 1e-9 rad inside it balances and 1e-9 rad outside does not.
pub const BAND_EDGE_TOL_RAD: f64 = 5e-10;

/// Consecutive `ω0` of a band that share one continuation (docs/model.md §4.5). Two
/// full scans start each chunk (the second measures `∂M/∂ω0`), about 100
/// margin evaluations, 0.2 per window at 512; a 1000-`ω0` band is two
/// chunks, one per core of [`band_parallel`] on two.
pub const BAND_CHUNK: usize = 512;

/// The bound on `|∂M/∂ω0|` is this many times the largest rate seen.
const RATE_SAFETY: f64 = 2.0;

/// A grid point's own rate bound (module docs) is at least the chunk's
/// bound divided by this: its certificates reach at most this many times
/// farther than the chunk's bound alone would let them.
const LOCAL_RATE_SPAN: f64 = 4.0;

/// Continued windows per sample refreshed in turn whatever its
/// certificates (module docs): every sample (grid points, and under `paper`
/// the two beside each jump) is evaluated at least once in this many times
/// their number of continued windows. Refreshing one at every `ω0` was a
/// fifth of a continued window's cost (1 of 4.15 evaluations on
/// `paper-double` under `capture`); the stress test of docs/model.md §4.5,
/// on 300 problems, finds no difference with every second.
const REFRESH_PERIOD: usize = 2;

/// Secant steps allowed per edge before the full scan takes over.
const MAX_EDGE_STEPS: usize = 8;

/// The `ω0` of a band: `n` evenly spaced over `[lo, hi]`, or one for a
/// one-point range (a rigid flight's line has one `Icm`).
fn band_omegas(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    linspace(lo, hi, if lo == hi { n.min(1) } else { n })
}

/// The band of landing windows (Fig. 4): one window for each of `n` values of
/// `ω0` evenly spaced over `[H/Imax, H/Imin]`, ends included, by
/// continuation (docs/model.md §4.5).
pub fn band(
    problem: &Problem,
    rule: BalanceRule,
    n: usize,
    settings: &WindowSettings,
) -> Vec<Window> {
    band_over(problem, rule, problem.omega0_range(), n, settings)
}

/// The band over the touchdown `ω0` range a `[strategy]` allows
/// ([`Problem::touchdown_omega0_range`]; the whole body range without one).
pub fn touchdown_band(
    problem: &Problem,
    rule: BalanceRule,
    n: usize,
    settings: &WindowSettings,
) -> Vec<Window> {
    band_over(problem, rule, problem.touchdown_omega0_range(), n, settings)
}

/// The band over `ω0` in `[lo, hi]`, with `Icm = H/ω0`.
fn band_over(
    problem: &Problem,
    rule: BalanceRule,
    (lo, hi): (f64, f64),
    n: usize,
    settings: &WindowSettings,
) -> Vec<Window> {
    band_omegas(lo, hi, n)
        .chunks(BAND_CHUNK)
        .flat_map(|chunk| band_chunk(problem, rule, chunk, settings))
        .collect()
}

/// One chunk of a band, by one continuation.
fn band_chunk(
    problem: &Problem,
    rule: BalanceRule,
    omegas: &[f64],
    settings: &WindowSettings,
) -> Vec<Window> {
    if settings.searched().is_none() {
        // Nothing to continue: each window is `window`'s empty one.
        return omegas
            .iter()
            .map(|&w0| window(&Touchdown::from_omega0(problem, rule, w0), settings))
            .collect();
    }
    let mut tracker = Tracker::new(settings, rule);
    omegas
        .iter()
        .map(|&w0| tracker.window(&Touchdown::from_omega0(problem, rule, w0)))
        .collect()
}

/// [`band`] computed on all cores (rayon): the same chunks, hence the same
/// windows in the same order.
pub fn band_parallel(
    problem: &Problem,
    rule: BalanceRule,
    n: usize,
    settings: &WindowSettings,
) -> Vec<Window> {
    use rayon::prelude::*;
    let (lo, hi) = problem.omega0_range();
    let omegas = band_omegas(lo, hi, n);
    let chunks: Vec<Vec<Window>> = omegas
        .par_chunks(BAND_CHUNK)
        .map(|chunk| band_chunk(problem, rule, chunk, settings))
        .collect();
    chunks.into_iter().flatten().collect()
}

/// The bookkeeping of one continuation (module docs).
struct Tracker {
    settings: WindowSettings,
    /// The grid, and the samples of the last full scan (the grid and any
    /// jumps' samples, [`Layout`]), whose `θ0` every array below follows.
    grid: Vec<f64>,
    layout: Layout,
    /// Grid margins, the `ω0` each was evaluated at, and its impact root.
    values: Vec<f64>,
    at: Vec<f64>,
    guesses: Vec<f64>,
    /// The drift `∂ωi/∂ω0` of each grid point's impact root between its last
    /// two evaluations (NaN if unknown), and the `ω0` of `guesses`: a warm
    /// start is the root moved by its drift.
    drifts: Vec<f64>,
    guessed_at: Vec<f64>,
    /// Sampled local maxima: sample index, maximum found on each side, the
    /// `ω0` each was found at, and for a side with a jump's sample at one
    /// end, that end's `θ0` then (NaN otherwise; [`Tracker::hidden`]); and
    /// which samples they are.
    candidates: Vec<Hidden>,
    is_candidate: Vec<bool>,
    /// The reach of each grid point's sign certificate, `|M_j| / L`, and of
    /// the comparison of points `j` and `j + 1`, `|M_j − M_{j+1}| / L`
    /// (`+∞` where none is needed): each holds while `ω0` stays closer than
    /// that to the stored values' `ω0` (module docs). Both are padded
    /// with [`SCAN_LANES`] entries of `+∞` after the grid, for
    /// [`Tracker::first_expired`].
    reach_sign: Vec<f64>,
    reach_pair: Vec<f64>,
    /// Scratch: `|ω0 − ω0'_j|`, and 0 after the last point (the comparison
    /// there has infinite reach) and in the padding.
    dist: Vec<f64>,
    /// The grid points evaluated at the current `ω0`, and whether one of
    /// them changed sign.
    fresh: Vec<usize>,
    flipped: bool,
    edges: Vec<TrackedEdge>,
    /// Bound on `|∂M/∂ω0|` (J per rad/s): `RATE_SAFETY` times the largest
    /// rate any grid point has shown in this chunk.
    rate: f64,
    /// Per grid point, `RATE_SAFETY` times the largest rate it has shown,
    /// and the bound its certificates use ([`Tracker::set_local`]).
    rates: Vec<f64>,
    local: Vec<f64>,
    /// Whether the rule's margin jumps (`paper`, where `ωi = 0`): the full
    /// scan then samples either side of each jump ([`Layout`]).
    rule_jumps: bool,
    /// Full scans done; continuation starts after two (the second measures
    /// `rate`).
    scans: u32,
    /// The last full scan's edges alternated.
    regular: bool,
    /// The next sample refreshed in turn, and the continued windows since
    /// the last ([`REFRESH_PERIOD`]).
    cursor: usize,
    since_refresh: usize,
    scratch: Scratch,
}

/// A sampled local maximum the band keeps ([`Tracker`]'s `candidates`):
/// sample index, and per side the maximum, its `ω0` and its moving end.
type Hidden = (usize, [f64; 2], [f64; 2], [f64; 2]);

/// Buffers [`Tracker::redecide`] reuses: under `paper` it runs at every
/// `ω0` beside a jump.
#[derive(Default)]
struct Scratch {
    candidates: Vec<Hidden>,
    cells: Vec<(f64, f64, bool)>,
    predicted: Vec<f64>,
    taken: Vec<bool>,
    edges: Vec<(f64, TrackedEdge)>,
}

/// A decision of the last full scan no longer holds at this `ω0`.
struct Changed;

/// Grid points [`Tracker::first_expired`] tests at once.
const SCAN_LANES: usize = 8;

/// Reaches followed by [`SCAN_LANES`] of `+∞`.
fn padded(mut reaches: Vec<f64>) -> Vec<f64> {
    reaches.resize(reaches.len() + SCAN_LANES, f64::INFINITY);
    reaches
}

impl Tracker {
    fn new(settings: &WindowSettings, rule: BalanceRule) -> Self {
        let grid = grid(settings);
        let n = grid.len();
        Tracker {
            settings: *settings,
            layout: Layout::new(&grid, &[]),
            grid,
            values: vec![f64::NAN; n],
            at: vec![f64::NAN; n],
            guesses: vec![f64::NAN; n],
            drifts: vec![f64::NAN; n],
            guessed_at: vec![f64::NAN; n],
            candidates: Vec::new(),
            is_candidate: vec![false; n],
            reach_sign: padded(vec![stored_reach(f64::NAN); n]),
            reach_pair: padded(vec![stored_reach(f64::NAN); n]),
            dist: vec![0.0; n + 1 + SCAN_LANES],
            fresh: Vec::with_capacity(n),
            flipped: false,
            edges: Vec::new(),
            rate: 0.0,
            rates: vec![0.0; n],
            local: vec![0.0; n],
            rule_jumps: rule == BalanceRule::Paper,
            scans: 0,
            regular: false,
            cursor: 0,
            since_refresh: 0,
            scratch: Scratch::default(),
        }
    }

    /// The window at the next `ω0` of the chunk.
    fn window(&mut self, td: &Touchdown) -> Window {
        let mut evaluations = 0u32;
        let intervals = match self.continue_to(td, &mut evaluations) {
            Ok(intervals) => intervals,
            Err(Changed) => self.rescan(td, &mut evaluations),
        };
        assemble(td, intervals, evaluations)
    }

    /// The full scan at this `ω0`, restarting the bookkeeping from it.
    fn rescan(&mut self, td: &Touchdown, evaluations: &mut u32) -> Intervals {
        let w0 = td.omega0_rad_s;
        let cells = jump_cells(&self.grid, td);
        if self.layout.cells().ne(cells.iter().map(|c| c.cell)) {
            self.relayout(Layout::new(&self.grid, &cells));
        } else {
            self.layout.move_jumps(&cells, |_, _| {});
        }
        let mut roots: Vec<f64> = (0..self.layout.thetas.len())
            .map(|j| self.guess(j, w0))
            .collect();
        let (scan, spent) = full_scan(td, &self.layout, &mut roots, &self.settings);
        *evaluations += spent;
        for (j, &root) in roots.iter().enumerate() {
            self.store_root(j, root, w0);
        }
        for (j, &m) in scan.margins.iter().enumerate() {
            self.observe(j, m, w0);
        }
        self.candidates = scan
            .candidates
            .iter()
            .map(|&(j, fm)| {
                let [(f0, e0), (f1, e1)] = [0, 1].map(|half| self.hidden(j, half, fm[half]));
                (j, [f0, f1], [w0; 2], [e0, e1])
            })
            .collect();
        self.is_candidate.fill(false);
        for &(j, _) in &scan.candidates {
            self.is_candidate[j] = true;
        }
        self.update_all_reaches();
        // An edge continues the old one of its direction whose prediction is
        // nearest to it inside its cell: it keeps the history that the
        // extrapolation needs (an edge that moves more per ω0 than a short
        // history predicts, as a narrow window's, would otherwise start
        // afresh at every ω0).
        let old = std::mem::take(&mut self.edges);
        self.edges = scan
            .edges
            .iter()
            .map(|e| {
                let mut tracked = old
                    .iter()
                    .filter(|o| o.rising == e.rising)
                    .map(|o| (o, o.predict(w0).0))
                    .filter(|&(_, p)| (e.lo..=e.hi).contains(&p))
                    .min_by(|a, b| (a.1 - e.theta).abs().total_cmp(&(b.1 - e.theta).abs()))
                    .map(|(o, _)| o)
                    .copied()
                    .unwrap_or(TrackedEdge {
                        rising: e.rising,
                        lo: e.lo,
                        hi: e.hi,
                        history: Recent::EMPTY,
                        slopes: Recent::EMPTY,
                        roots: Recent::EMPTY,
                    });
                tracked.lo = e.lo;
                tracked.hi = e.hi;
                tracked.record(w0, e.theta, f64::NAN);
                tracked
            })
            .collect();
        self.scans += 1;
        self.regular = scan.regular;
        scan.intervals
    }

    /// Take the samples `layout`, keeping what is known of each grid
    /// point; a jump's samples start unknown.
    fn relayout(&mut self, layout: Layout) {
        let old: Vec<Option<usize>> = {
            let mut of_grid = vec![None; self.grid.len()];
            for (k, g) in self.layout.grid_of.iter().enumerate() {
                if let Some(g) = *g {
                    of_grid[g] = Some(k);
                }
            }
            layout
                .grid_of
                .iter()
                .map(|g| g.and_then(|g| of_grid[g]))
                .collect()
        };
        let remap = |v: &[f64], none: f64| -> Vec<f64> {
            old.iter().map(|k| k.map_or(none, |k| v[k])).collect()
        };
        let n = layout.thetas.len();
        self.values = remap(&self.values, f64::NAN);
        self.at = remap(&self.at, f64::NAN);
        self.guesses = remap(&self.guesses, f64::NAN);
        self.drifts = remap(&self.drifts, f64::NAN);
        self.guessed_at = remap(&self.guessed_at, f64::NAN);
        self.rates = remap(&self.rates, 0.0);
        self.local = vec![0.0; n];
        self.is_candidate = vec![false; n];
        self.reach_sign = padded(vec![stored_reach(f64::NAN); n]);
        self.reach_pair = padded(vec![stored_reach(f64::NAN); n]);
        self.dist = vec![0.0; n + 1 + SCAN_LANES];
        self.candidates.clear();
        self.cursor %= n;
        self.layout = layout;
    }
}
