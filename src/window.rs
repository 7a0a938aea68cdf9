//! Landing windows (paper, Fig. 4; docs/model.md §4): for one `ω0`,
//! every interval of `θ0` whose landing is balanceable.
//!
//! # The margin along `θ0`
//!
//! For one touchdown (`ω0`, `Icm = H/ω0`, `r = r(Icm)`) the impact (eqs. 1–3,
//! solved for `ωi`, then `θi = θ0 + (ω0 + ωi) Δt / 2`) and the balance margin
//! of eqs. 4–5 (`crate::balance`) make one function of the lean at touchdown,
//!
//! ```text
//! M(θ0; ω0) = margin(θi(θ0), ωi(θ0))   (J),   −∞ outside the model's domain,
//! window(ω0) = { θ0 ∈ [θ0_lo, θ0_hi] : M(θ0; ω0) > 0 },
//! ```
//!
//! a union of intervals whose ends are the window's edges `M = 0` (or the
//! search bounds, flagged `cut_below` / `cut_above`: a cut end is not an
//! edge).
//!
//! # One `ω0`: the full scan ([`window`], [`intervals()`])
//!
//! `M` is sampled on a uniform grid `t_0 … t_{n−1}` of `θ0`; every sign
//! change between neighbours is refined to an edge with Brent's method, and
//! every sampled local maximum that is not positive (`M_j ≤ 0`,
//! `M_j ≥ M_{j±1}`; an end of the grid compared with its one neighbour) is
//! maximised with Brent's method on `[t_{j−1}, t_j]` and on `[t_j, t_{j+1}]`
//! (those inside the grid), so that an interval narrower than the grid step
//! that falls between two samples is still found (unless the margin has two
//! maxima within one half step).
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
//! # The `paper` rule's jumps
//!
//! Under `paper` the margin jumps where `ωi = 0` (docs/model.md §3.6), which
//! breaks the reading of samples above: between two grid points the margin
//! can rise into a window, fall, and jump back up, the samples rising
//! steadily. So the full scan also samples either side of each such lean
//! inside a grid cell (`Layout`, `JUMP_SIDE_RAD`; the leans in closed
//! form, [`Touchdown::jump_leans`]) and compares no samples across a jump.
//! The band evaluates those two samples at every `ω0`, moved to the jump,
//! and hands the `ω0` to the full scan when a jump changes grid cell
//! (docs/model.md §4.2, §4.5, "Jumps").
//!
//! The rate bounds are made from the rates seen, not proved. A stress test
//! (docs/model.md §4.5, "Stress tests") found no window where the band and
//! the full scan disagree on 300 hard random problems (780 000 windows),
//! and both agreeing with a dense scan on 36 000 windows.

use std::f64::consts::FRAC_PI_2;

use serde::Serialize;

use crate::balance::BalanceRule;
use crate::model::{Tangent, Touchdown};
use crate::problem::Problem;
use crate::roots;

mod intervals;
pub use intervals::Intervals;

/// How the `θ0` axis is searched.
///
/// Any values are accepted, and used as [`WindowSettings::searched`] and
/// [`WindowSettings::edge_tol`] say (docs/model.md §4.2): for a touchdown's
/// windows a range reaching past the model's domain `|θ0| < π/2` (or
/// infinite) is searched to the domain's edge, where every landing falls
/// (§5.2), so no interval is lost (the grid spans the clipped range); an
/// empty range (`lo ≥ hi` once clipped) or a NaN bound searches nothing and
/// every window is empty; the grid has 2 to [`MAX_SCAN_POINTS`] points; the
/// edge tolerance is taken in [1e-15, 1e-6] rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowSettings {
    /// Lowest `θ0` searched (rad).
    pub theta0_lo_rad: f64,
    /// Highest `θ0` searched (rad).
    pub theta0_hi_rad: f64,
    /// Grid points, ends included (at least 2, at most [`MAX_SCAN_POINTS`]).
    pub scan_points: usize,
    /// Edge tolerance in `θ0` (rad) of the full scan; the band's
    /// continuation brackets each edge to the larger of this and
    /// [`BAND_EDGE_TOL_RAD`]. Used as [`WindowSettings::edge_tol`].
    pub edge_tol_rad: f64,
}

/// The most grid points a full scan uses: a larger
/// [`WindowSettings::scan_points`] is taken as this (0.8 MB of leans, a
/// spacing of 3e-5 rad over the model's domain).
pub const MAX_SCAN_POINTS: usize = 100_000;

impl WindowSettings {
    /// The `θ0` range `[lo, hi]` the window functions search: the settings'
    /// range clipped to the model's domain `[−π/2, π/2]` (beyond it the
    /// margin is −∞, a fall, so clipping loses no interval and an infinite
    /// bound means "to the domain's edge"); `None` when that is empty
    /// (`lo ≥ hi`) or a bound is NaN: nothing is searched.
    pub fn searched(&self) -> Option<(f64, f64)> {
        let (lo, hi) = (self.theta0_lo_rad, self.theta0_hi_rad);
        if lo.is_nan() || hi.is_nan() {
            return None;
        }
        let (lo, hi) = (lo.max(-FRAC_PI_2), hi.min(FRAC_PI_2));
        (lo < hi).then_some((lo, hi))
    }

    /// The range [`intervals()`] searches for an arbitrary margin, whose
    /// variable need not be a lean: the settings' range as given, `None`
    /// (nothing searched) when it is empty or a bound is not finite.
    fn searched_as_given(&self) -> Option<(f64, f64)> {
        let (lo, hi) = (self.theta0_lo_rad, self.theta0_hi_rad);
        (lo.is_finite() && hi.is_finite() && lo < hi).then_some((lo, hi))
    }

    /// The edge tolerance used (rad): `edge_tol_rad` clamped to
    /// [1e-15, 1e-6] (a NaN is the default's 1e-12). Below 1e-15 rad Brent's
    /// method has nothing left to halve near the paper's leans; above 1e-6 a
    /// reported edge would no longer be an edge to the 1e-9 rad the windows
    /// are checked to, and a tolerance as wide as a window gave intervals
    /// of zero width.
    pub fn edge_tol(&self) -> f64 {
        if self.edge_tol_rad.is_nan() {
            return WindowSettings::default().edge_tol_rad;
        }
        self.edge_tol_rad.clamp(1e-15, 1e-6)
    }
}

impl Default for WindowSettings {
    /// `θ0` in [−1.5, 1.5] rad (CM above the ankle, short of horizontal) on a
    /// 0.1 rad grid — the paper's windows are 0.05–0.1 rad wide, and one
    /// between two grid points is caught by the local-maximum refinement —
    /// with edges to 1e-12 rad, well inside the 1e-9 rad asked for.
    fn default() -> Self {
        WindowSettings {
            theta0_lo_rad: -1.5,
            theta0_hi_rad: 1.5,
            scan_points: 31,
            edge_tol_rad: 1e-12,
        }
    }
}

/// One interval of balanceable `θ0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// Lower end (rad): a balance edge, or the search bound if `cut_below`.
    pub theta0_min_rad: f64,
    /// Upper end (rad): a balance edge, or the search bound if `cut_above`.
    pub theta0_max_rad: f64,
    /// The margin is still positive at the lowest `θ0` searched: the lower
    /// end is the search bound, not an edge of the window.
    pub cut_below: bool,
    /// The margin is still positive at the highest `θ0` searched.
    pub cut_above: bool,
}

impl Interval {
    /// Either end is a search bound rather than a balance edge.
    pub fn is_cut(&self) -> bool {
        self.cut_below || self.cut_above
    }

    /// Width (rad).
    pub fn width_rad(&self) -> f64 {
        self.theta0_max_rad - self.theta0_min_rad
    }

    /// Centre (rad).
    pub fn centre_rad(&self) -> f64 {
        0.5 * (self.theta0_min_rad + self.theta0_max_rad)
    }
}

/// The widest uncut interval of `intervals` (the last of equal widths);
/// `None` when every interval is cut or there is none. The paper's
/// recommendation aims at its centre (docs/model.md §6.9).
pub fn widest_uncut(intervals: &[Interval]) -> Option<&Interval> {
    intervals
        .iter()
        .filter(|iv| !iv.is_cut())
        .max_by(|a, b| a.width_rad().total_cmp(&b.width_rad()))
}

/// The landing window at one `ω0`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Window {
    /// Pre-impact angular velocity `ω0` (rad/s).
    pub omega0_rad_s: f64,
    /// Moment of inertia about the CM at touchdown (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle to CM distance (m).
    pub r_m: f64,
    /// Static window, fall-forward edge (rad).
    pub theta_f_min_rad: f64,
    /// Static window, fall-backward edge (rad).
    pub theta_f_max_rad: f64,
    /// In increasing `θ0`; empty when no `θ0` balances. Reads as a slice
    /// ([`Intervals`]: inline up to two, so a band allocates none per window).
    pub intervals: Intervals,
    /// Margin evaluations spent on this window (for the cost accounting in
    /// README.md; in a band, the continuation's or the full scan's).
    pub evaluations: u32,
}

impl Window {
    /// Total balanceable width (rad): 0 (not −0, the empty `f64` sum) for
    /// no window.
    pub fn width_rad(&self) -> f64 {
        self.intervals
            .iter()
            .map(Interval::width_rad)
            .fold(0.0, |a, w| a + w)
    }

    /// Time the rotating body spends in balanceable orientations,
    /// width / |ω0| (s) (paper, Fig. 9): positive for a forward somersault
    /// (`ω0 < 0`) too.
    pub fn time_in_window_s(&self) -> f64 {
        self.width_rad() / self.omega0_rad_s.abs()
    }

    /// The widest interval, if any.
    pub fn widest(&self) -> Option<&Interval> {
        self.intervals
            .iter()
            .max_by(|a, b| a.width_rad().total_cmp(&b.width_rad()))
    }
}

/// Largest θ0 step (rad) across which an impact solve is warm-started: ωi
/// moves by about 5 rad/s per rad of θ0 on the paper's data, so the last root
/// is then within a Newton step or two.
const WARM_START_RAD: f64 = 0.15;

/// The edge tolerance (rad) of the band's continuation: each edge is
/// bracketed to this width, half the 1e-9 rad the windows promise, so that
/// 1e-9 rad inside it balances and 1e-9 rad outside does not.
pub const BAND_EDGE_TOL_RAD: f64 = 5e-10;

/// Consecutive `ω0` of a band that share one continuation (module docs). Two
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

/// The landing window of one touchdown configuration, by the full scan.
pub fn window(touchdown: &Touchdown, settings: &WindowSettings) -> Window {
    let grid = grid(settings);
    if grid.is_empty() {
        return assemble(touchdown, Intervals::new(), 0);
    }
    let layout = Layout::new(&grid, &jump_cells(&grid, touchdown));
    let mut guesses = vec![f64::NAN; layout.thetas.len()];
    let (scan, evaluations) = full_scan(touchdown, &layout, &mut guesses, settings);
    assemble(touchdown, scan.intervals, evaluations)
}

/// How far either side of a lean where the margin jumps
/// ([`Touchdown::jump_leans`]) the full scan samples it: its one-sided
/// limits, to within the margin's change over 1e-8 rad (less for a lean
/// nearer a grid point, [`jump_cells`]).
const JUMP_SIDE_RAD: f64 = 1e-8;

/// The samples of the full scan at one touchdown (docs/model.md §4.2): the
/// grid and, beside each lean inside a grid cell where the margin jumps
/// (under `paper`, where `ωi = 0`), one sample either side of it, between
/// which the margin is not compared.
#[derive(Debug, Clone)]
struct Layout {
    thetas: Vec<f64>,
    /// Each sample's grid index; `None` for a jump's sample.
    grid_of: Vec<Option<usize>>,
    /// `breaks[k]`: a jump lies between samples `k` and `k + 1`.
    breaks: Vec<bool>,
}

impl Layout {
    /// The samples of `grid` with the jumps `cells` ([`jump_cells`]).
    fn new(grid: &[f64], cells: &[Jump]) -> Layout {
        let n = grid.len() + 2 * cells.len();
        let mut layout = Layout {
            thetas: Vec::with_capacity(n),
            grid_of: Vec::with_capacity(n),
            breaks: Vec::with_capacity(n),
        };
        for (j, &t) in grid.iter().enumerate() {
            layout.thetas.push(t);
            layout.grid_of.push(Some(j));
            layout.breaks.push(false);
            for jump in cells.iter().filter(|c| c.cell == j) {
                layout.thetas.push(jump.lean - jump.side);
                layout.grid_of.push(None);
                layout.breaks.push(true);
                layout.thetas.push(jump.lean + jump.side);
                layout.grid_of.push(None);
                layout.breaks.push(false);
            }
        }
        layout
    }

    /// Move the jumps' samples to the leans of `cells`, the jumps of this
    /// layout in the same cells, telling `moved` each sample's old and new
    /// `θ0`.
    fn move_jumps(&mut self, cells: &[Jump], mut moved: impl FnMut(f64, f64)) {
        let mut jumps = cells.iter();
        let mut k = 0;
        while k < self.thetas.len() {
            if self.grid_of[k].is_none() {
                if let Some(jump) = jumps.next() {
                    for (slot, new) in [(k, jump.lean - jump.side), (k + 1, jump.lean + jump.side)]
                    {
                        moved(self.thetas[slot], new);
                        self.thetas[slot] = new;
                    }
                }
                k += 2;
            } else {
                k += 1;
            }
        }
    }

    /// The grid cell of each jump, in order: the last grid point before the
    /// break.
    fn cells(&self) -> impl Iterator<Item = usize> + '_ {
        self.grid_of
            .iter()
            .zip(&self.breaks)
            .scan(0, |last, (g, &b)| {
                if let Some(g) = *g {
                    *last = g;
                }
                Some(b.then_some(*last))
            })
            .flatten()
    }
}

/// The leans strictly inside the grid where `touchdown`'s margin jumps
/// ([`Touchdown::jump_leans`]), in increasing order, each with the grid cell
/// `[t_c, t_{c+1}]` holding it and the offset of its two samples:
/// [`JUMP_SIDE_RAD`], or half the distance to the nearer grid point if
/// that is less, so that both lie inside the cell. A lean on a grid point
/// itself is left out (that sample is one side's); so is a double root
/// (two leans closer than 2 [`JUMP_SIDE_RAD`]: `ωi` touches 0 without
/// changing sign, no jump).
fn jump_cells(grid: &[f64], touchdown: &Touchdown) -> Jumps {
    let (lo, hi) = (grid[0], grid[grid.len() - 1]);
    let mut jumps = Jumps::default();
    let leans = touchdown.jump_leans(lo, hi);
    if (leans[1] - leans[0]).abs() < 2.0 * JUMP_SIDE_RAD {
        return jumps;
    }
    for x in leans {
        // The first grid point at or above `x`.
        let c = grid.partition_point(|&t| t < x);
        if !x.is_finite() || c == 0 || c >= grid.len() {
            continue;
        }
        let side = JUMP_SIDE_RAD
            .min(0.5 * (x - grid[c - 1]))
            .min(0.5 * (grid[c] - x));
        if side > 0.0 {
            jumps.cells[jumps.len] = Jump {
                cell: c - 1,
                lean: x,
                side,
            };
            jumps.len += 1;
        }
    }
    jumps
}

/// A lean where the margin jumps, inside grid cell `cell`, sampled at
/// `lean ± side` ([`jump_cells`]).
#[derive(Debug, Clone, Copy, Default)]
struct Jump {
    cell: usize,
    lean: f64,
    side: f64,
}

/// The jumps of [`jump_cells`]: at most two (those of
/// [`Touchdown::jump_leans`]).
#[derive(Debug, Clone, Copy, Default)]
struct Jumps {
    cells: [Jump; 2],
    len: usize,
}

impl std::ops::Deref for Jumps {
    type Target = [Jump];

    fn deref(&self) -> &[Jump] {
        &self.cells[..self.len]
    }
}

/// Whether the margin is compared across samples `k` and `k + 1` (no jump
/// between them; `breaks` empty: none anywhere).
fn broken(breaks: &[bool], k: usize) -> bool {
    breaks.get(k).copied().unwrap_or(false)
}

/// A window from its intervals.
fn assemble(touchdown: &Touchdown, intervals: Intervals, evaluations: u32) -> Window {
    let body = touchdown.body();
    Window {
        omega0_rad_s: touchdown.omega0_rad_s,
        icm_kg_m2: touchdown.icm_kg_m2,
        r_m: touchdown.r_m,
        theta_f_min_rad: body.theta_f_min(),
        theta_f_max_rad: body.theta_f_max(),
        intervals,
        evaluations,
    }
}

/// The full scan of one touchdown: the grid (each impact solve warm-started
/// from `guesses`, the roots at the same grid points for a nearby `ω0`, or
/// else from the previous grid point), then [`analyse`]. `guesses` receives
/// the grid's roots.
fn full_scan(
    touchdown: &Touchdown,
    layout: &Layout,
    guesses: &mut [f64],
    settings: &WindowSettings,
) -> (Scan, u32) {
    let thetas = &layout.thetas;
    let mut previous = f64::NAN;
    let margins: Vec<f64> = thetas
        .iter()
        .zip(guesses.iter_mut())
        .map(|(&t, guess)| {
            let start = if guess.is_finite() { *guess } else { previous };
            let s = touchdown.margin(t, start.is_finite().then_some(start));
            *guess = s.omega_i_rad_s;
            if s.omega_i_rad_s.is_finite() {
                previous = s.omega_i_rad_s;
            }
            s.margin_j
        })
        .collect();
    // Each refinement solve is warm-started from the last root when that was
    // at a nearby θ0; from a distant one the rigid-body estimate is the
    // better start.
    let last = std::cell::Cell::new((f64::NAN, f64::NAN));
    let evaluations = std::cell::Cell::new(thetas.len() as u32);
    let margin = |theta0: f64| {
        evaluations.set(evaluations.get() + 1);
        let (theta_prev, omega_prev) = last.get();
        let guess = ((theta0 - theta_prev).abs() <= WARM_START_RAD).then_some(omega_prev);
        let s = touchdown.margin(theta0, guess.filter(|w| w.is_finite()));
        last.set((theta0, s.omega_i_rad_s));
        s.margin_j
    };
    let scan = analyse(
        &margin,
        thetas,
        &layout.breaks,
        margins,
        settings.edge_tol(),
    );
    (scan, evaluations.get())
}

/// Every interval of `θ0` in the searched range where `margin(θ0) > 0`, by
/// the full scan, and the number of margin evaluations spent.
///
/// The range is the settings' as given, not clipped to the lean's domain
/// (the variable need not be a lean); an empty range or a bound that is
/// not finite searches nothing (no interval, no evaluation).
///
/// `margin` must be continuous; an interval is missed only if it lies
/// between two grid points and the margin has more than one local maximum
/// within one grid step there.
pub fn intervals(margin: impl Fn(f64) -> f64, settings: &WindowSettings) -> (Vec<Interval>, u32) {
    let evaluations = std::cell::Cell::new(0u32);
    let margin = |theta0: f64| {
        evaluations.set(evaluations.get() + 1);
        margin(theta0)
    };
    let thetas = match settings.searched_as_given() {
        Some((lo, hi)) => linspace(lo, hi, scan_points(settings)),
        None => return (Vec::new(), 0),
    };
    let margins: Vec<f64> = thetas.iter().map(|&t| margin(t)).collect();
    let scan = analyse(&margin, &thetas, &[], margins, settings.edge_tol());
    (scan.intervals.into(), evaluations.get())
}

/// The `θ0` grid of a touchdown's full scan over
/// [`WindowSettings::searched`] (empty when nothing is searched).
fn grid(settings: &WindowSettings) -> Vec<f64> {
    match settings.searched() {
        Some((lo, hi)) => linspace(lo, hi, scan_points(settings)),
        None => Vec::new(),
    }
}

/// Grid points used: `scan_points` in [2, [`MAX_SCAN_POINTS`]].
fn scan_points(settings: &WindowSettings) -> usize {
    settings.scan_points.clamp(2, MAX_SCAN_POINTS)
}

/// What the full scan decided, kept so that the band's continuation can
/// check that the same decisions still hold.
struct Scan {
    /// `M` on the grid.
    margins: Vec<f64>,
    /// The sampled local maxima that were searched: grid index and the
    /// maximum found on each side of it (−∞ where it is the sample itself).
    candidates: Vec<(usize, [f64; 2])>,
    /// Every edge, in increasing `θ0`.
    edges: Vec<ScanEdge>,
    intervals: Intervals,
    /// The edges alternated rising, falling (always, for a continuous
    /// margin).
    regular: bool,
}

/// An edge of the full scan and the `θ0` range it was searched in.
#[derive(Debug, Clone, Copy)]
struct ScanEdge {
    theta: f64,
    /// The margin rises through it: an interval opens.
    rising: bool,
    lo: f64,
    hi: f64,
}

/// The full scan's decisions from the values `margins` at `thetas`, the
/// margin not compared across a sample `k` with `breaks[k]`.
fn analyse(
    margin: &impl Fn(f64) -> f64,
    thetas: &[f64],
    breaks: &[bool],
    margins: Vec<f64>,
    tol: f64,
) -> Scan {
    let n = thetas.len();
    // Where the impact has no root the margin is −∞ (not met on validated
    // problems): `roots::edge` then bisects on the verdict.
    let edge = |a: f64, b: f64| roots::edge(margin, a, b, tol);
    let mut edges: Vec<ScanEdge> = Vec::new();
    let mut candidates = Vec::new();
    for j in 0..n {
        let m0 = margins[j];
        if j + 1 < n && (m0 > 0.0) != (margins[j + 1] > 0.0) {
            edges.push(ScanEdge {
                theta: edge(thetas[j], thetas[j + 1]),
                rising: margins[j + 1] > 0.0,
                lo: thetas[j],
                hi: thetas[j + 1],
            });
        }
        if is_candidate(&margins, breaks, j) {
            // A hidden interval: a sampled local maximum at or below zero.
            // Each half [t_{j−1}, t_j], [t_j, t_{j+1}] is maximised on its
            // own: the margin is at most M_j ≤ 0 at all three points, so an
            // interval inside it lies in one half, and a maximiser run over
            // both would settle on one of two maxima.
            // A half across a jump, or past an end of the grid, is not
            // searched (−∞).
            let mut found = [f64::NEG_INFINITY; 2];
            for (half, kept_half) in found.iter_mut().enumerate() {
                let Some((a, b)) = half_of(j, half, n) else {
                    continue;
                };
                if broken(breaks, a) {
                    continue;
                }
                let (lo, hi) = (thetas[a], thetas[b]);
                let (kept, argmax) = search_half(margin, lo, hi, m0);
                *kept_half = kept;
                if let Some(tm) = argmax {
                    let (c0, c1) = cell_of(j, n);
                    let (cell_lo, cell_hi) = (thetas[c0], thetas[c1]);
                    edges.push(ScanEdge {
                        theta: edge(lo, tm),
                        rising: true,
                        lo: cell_lo,
                        hi: cell_hi,
                    });
                    edges.push(ScanEdge {
                        theta: edge(tm, hi),
                        rising: false,
                        lo: cell_lo,
                        hi: cell_hi,
                    });
                }
            }
            candidates.push((j, found));
        }
    }
    edges.sort_by(|a, b| a.theta.total_cmp(&b.theta));
    let lo = thetas[0];
    let hi = thetas[n - 1];
    let (intervals, regular) = pair(
        edges.iter().map(|e| (e.theta, e.rising)),
        margins[0] > 0.0,
        lo,
        hi,
    );
    Scan {
        margins,
        candidates,
        edges,
        intervals,
        regular,
    }
}

/// The full scan's search of one half `[lo, hi]` next to a sampled local
/// maximum `m0 ≤ 0` (module docs): the maximum kept for it, and where the
/// maximum lies if it is above zero (a hidden interval).
fn search_half(margin: &impl Fn(f64) -> f64, lo: f64, hi: f64, m0: f64) -> (f64, Option<f64>) {
    // A failed search is judged, as before, by the sample.
    let Some((tm, fm)) = roots::maximise(margin, lo, hi, 1e-10) else {
        return (m0, None);
    };
    // A maximum no higher than the sample M_j is that sample: the half holds
    // an interval only once M_j > 0, which the grid's sign test watches (−∞:
    // nothing else to watch).
    let kept = if fm > m0 { fm } else { f64::NEG_INFINITY };
    (kept, (fm > 0.0).then_some(tm))
}

/// Sample `j` is a sampled local maximum at or below zero, where the full
/// scan looks for an interval hidden between samples: not below either
/// neighbour, unless a jump lies between them (`breaks`). An end of the
/// grid has one neighbour, and one half to search ([`half_of`]): an
/// interval between the end sample and the next was missed before
/// (docs/model.md §4.2).
fn is_candidate(margins: &[f64], breaks: &[bool], j: usize) -> bool {
    let n = margins.len();
    let m = margins[j];
    n >= 2
        && m <= 0.0
        && (j == 0 || broken(breaks, j - 1) || m >= margins[j - 1])
        && (j + 1 == n || broken(breaks, j) || m >= margins[j + 1])
        && m.is_finite()
}

/// The samples `(a, b)` at the ends of half `half` of the cell around
/// sample `j` of `n`, `[t_{j−1}, t_j]` (0) or `[t_j, t_{j+1}]` (1); `None`
/// for the half past an end of the grid.
fn half_of(j: usize, half: usize, n: usize) -> Option<(usize, usize)> {
    let b = j + half;
    (b >= 1 && b < n).then(|| (b - 1, b))
}

/// The cell around sample `j` of `n`: `[t_{j−1}, t_{j+1}]`, cut at the
/// grid's ends.
fn cell_of(j: usize, n: usize) -> (usize, usize) {
    (j.saturating_sub(1), (j + 1).min(n - 1))
}

/// Intervals from edges in increasing `θ0` (each `(θ0, rising)`), the margin
/// being positive at the lower search bound iff `open_at_lo`; and whether
/// the edges alternated as a continuous margin's must.
fn pair(
    edges: impl Iterator<Item = (f64, bool)>,
    open_at_lo: bool,
    lo: f64,
    hi: f64,
) -> (Intervals, bool) {
    let mut out = Intervals::new();
    let mut regular = true;
    // The open interval's start, and whether that start is the search bound.
    let mut open = open_at_lo.then_some((lo, true));
    for (theta, rising) in edges {
        match (open, rising) {
            (None, true) => open = Some((theta, false)),
            (Some((start, cut_below)), false) => {
                out.push(Interval {
                    theta0_min_rad: start,
                    theta0_max_rad: theta,
                    cut_below,
                    cut_above: false,
                });
                open = None;
            }
            // Two rising (or falling) edges in a row cannot happen for a
            // continuous margin; keep the first.
            _ => regular = false,
        }
    }
    if let Some((start, cut_below)) = open {
        out.push(Interval {
            theta0_min_rad: start,
            theta0_max_rad: hi,
            cut_below,
            cut_above: true,
        });
    }
    (out, regular)
}

/// `n` values evenly spaced over `[lo, hi]`, ends included (`n = 1`: `lo`).
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n)
            .map(|j| {
                if j == n - 1 {
                    hi
                } else {
                    lo + (hi - lo) * j as f64 / (n - 1) as f64
                }
            })
            .collect(),
    }
}

/// The `ω0` of a band: `n` evenly spaced over `[lo, hi]`, or one for a
/// one-point range (a rigid flight's line has one `Icm`).
fn band_omegas(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    linspace(lo, hi, if lo == hi { n.min(1) } else { n })
}

/// The band of landing windows (Fig. 4): one window for each of `n` values of
/// `ω0` evenly spaced over `[H/Imax, H/Imin]`, ends included, by
/// continuation (module docs).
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

/// An edge followed along the band: `Copy`, its histories inline, as every
/// window of a band updates each edge.
#[derive(Debug, Clone, Copy)]
struct TrackedEdge {
    rising: bool,
    /// The `θ0` range where the full scan found it.
    lo: f64,
    hi: f64,
    /// Its last positions `(ω0, θ0)`, oldest first.
    history: Recent<3>,
    /// `∂M/∂θ0` at its last two positions where it was measured (J/rad).
    slopes: Recent<2>,
    /// The impact root `ωi` at its last positions `(ω0, ωi)`, oldest first:
    /// extrapolated, the warm start of its first evaluation.
    roots: Recent<3>,
}

impl TrackedEdge {
    fn theta(&self) -> f64 {
        self.history.points().last().map_or(f64::NAN, |p| p.1)
    }

    fn predict(&self, w0: f64) -> (f64, f64) {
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

    fn record(&mut self, w0: f64, theta: f64, slope: f64) {
        self.history.push((w0, theta));
        if slope.is_finite() {
            self.slopes.push((w0, slope));
        }
    }

    /// The impact root's guess at its predicted position at `w0`: the
    /// extrapolated root, else the last one (NaN if none).
    fn root_guess(&self, w0: f64) -> f64 {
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
struct Recent<const K: usize> {
    buf: [(f64, f64); K],
    len: usize,
}

impl<const K: usize> Recent<K> {
    /// No points.
    const EMPTY: Self = Recent {
        buf: [(f64::NAN, f64::NAN); K],
        len: 0,
    };

    /// The points, oldest first.
    fn points(&self) -> &[(f64, f64)] {
        &self.buf[..self.len]
    }

    /// Append `p`, dropping the oldest point once there are `K`.
    fn push(&mut self, p: (f64, f64)) {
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

    /// Sample `j` is a jump's, whose `θ0` moves with `ω0`.
    fn moving(&self, j: usize) -> bool {
        self.layout.grid_of[j].is_none()
    }

    /// Store a fresh grid value, raising the rate bound by what it shows
    /// (not a jump's sample, which moves).
    fn observe(&mut self, j: usize, m: f64, w0: f64) {
        let (old, dw) = (self.values[j], (w0 - self.at[j]).abs());
        let mut raised = false;
        if old.is_finite() && m.is_finite() && dw > 0.0 && !self.moving(j) {
            let shown = RATE_SAFETY * (m - old).abs() / dw;
            self.rate = self.rate.max(shown);
            if shown > self.rates[j] {
                self.rates[j] = shown;
                raised = true;
            }
        }
        self.values[j] = m;
        self.at[j] = w0;
        let n = self.layout.thetas.len();
        // A raised bound of `j` raises its neighbours' too, and with them
        // their signs' reaches and the comparisons they take part in. (A
        // raised chunk bound is caught by `check_grid`, which then
        // recomputes every reach.)
        let (signs, pairs) = if raised {
            for k in j.saturating_sub(1)..(j + 2).min(n) {
                self.set_local(k);
            }
            (
                j.saturating_sub(1)..(j + 2).min(n),
                j.saturating_sub(2)..(j + 2).min(n),
            )
        } else {
            (j..j + 1, j.saturating_sub(1)..j + 1)
        };
        for k in signs {
            self.reach_sign[k] = self.sign_reach(k);
        }
        for k in pairs {
            self.reach_pair[k] = self.pair_reach(k);
        }
    }

    /// The bound on `|∂M/∂ω0|` at grid point `j` (module docs): the largest
    /// rate bound of `j` and its two neighbours, and at least the chunk's
    /// bound over [`LOCAL_RATE_SPAN`].
    fn set_local(&mut self, j: usize) {
        let n = self.layout.thetas.len();
        self.local[j] = self.rates[j.saturating_sub(1)..(j + 2).min(n)]
            .iter()
            .fold(self.rate / LOCAL_RATE_SPAN, |a, &b| a.max(b));
    }

    /// Evaluate grid point `j` again; a changed sign is marked in `flipped`,
    /// for the decisions to be made again.
    fn refresh(&mut self, td: &Touchdown, j: usize, evaluations: &mut u32) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        if self.at[j] == w0 {
            return Ok(());
        }
        let guess = self.guess(j, w0);
        let s = td.margin(self.layout.thetas[j], guess.is_finite().then_some(guess));
        *evaluations += 1;
        self.fresh.push(j);
        self.store_root(j, s.omega_i_rad_s, w0);
        let was_inside = self.values[j] > 0.0;
        self.observe(j, s.margin_j, w0);
        self.flipped |= (s.margin_j > 0.0) != was_inside;
        Ok(())
    }

    /// The warm start of grid point `j`'s impact solve at `w0`: its last
    /// root moved by its drift (NaN if none).
    fn guess(&self, j: usize, w0: f64) -> f64 {
        let moved = self.guesses[j] + self.drifts[j] * (w0 - self.guessed_at[j]);
        if moved.is_finite() {
            moved
        } else {
            self.guesses[j]
        }
    }

    /// Keep grid point `j`'s impact root found at `w0` (if any) and its drift.
    fn store_root(&mut self, j: usize, root: f64, w0: f64) {
        if !root.is_finite() {
            return;
        }
        let dw = w0 - self.guessed_at[j];
        self.drifts[j] = if dw != 0.0 {
            (root - self.guesses[j]) / dw
        } else {
            f64::NAN
        };
        self.guesses[j] = root;
        self.guessed_at[j] = w0;
    }

    /// Recompute every local rate bound and every reach (after a full scan,
    /// or when the chunk's rate bound rose).
    fn update_all_reaches(&mut self) {
        let n = self.layout.thetas.len();
        for j in 0..n {
            self.set_local(j);
        }
        for j in 0..n {
            self.reach_sign[j] = self.sign_reach(j);
            self.reach_pair[j] = self.pair_reach(j);
        }
    }

    /// After the chunk's rate bound rose: recompute every local rate bound,
    /// and the reaches of the points whose bound changed (a sign's reach
    /// reads its own bound, a comparison's the larger of its two). The
    /// others' reaches are what they were, since their values and bounds
    /// are: the same numbers as [`Tracker::update_all_reaches`].
    fn update_raised_reaches(&mut self) {
        let n = self.layout.thetas.len();
        for j in 0..n {
            let old = self.local[j];
            self.set_local(j);
            if self.local[j] != old {
                self.reach_sign[j] = self.sign_reach(j);
                if j > 0 {
                    self.reach_pair[j - 1] = self.pair_reach(j - 1);
                }
                self.reach_pair[j] = self.pair_reach(j);
            }
        }
    }

    /// The reach of grid point `j`'s sign certificate, `|M_j| / L_j`.
    fn sign_reach(&self, j: usize) -> f64 {
        let v = self.values[j];
        // −∞ (a fall) is re-checked by the turn-by-turn refresh.
        if v.is_finite() {
            stored_reach(v.abs() / self.local[j])
        } else {
            f64::INFINITY
        }
    }

    /// The reach of the comparison of grid points `k` and `k + 1`, where
    /// it decides the local-maximum pattern: a point at or below zero is
    /// compared with its neighbours (an end with its one).
    fn pair_reach(&self, k: usize) -> f64 {
        let n = self.layout.thetas.len();
        if k + 1 >= n || broken(&self.layout.breaks, k) {
            return f64::INFINITY;
        }
        let (a, b) = (self.values[k], self.values[k + 1]);
        if !a.is_finite() || !b.is_finite() || !(a <= 0.0 || b <= 0.0) {
            return f64::INFINITY;
        }
        // Each value moves at most by its own bound, so the larger serves.
        stored_reach((a - b).abs() / self.local[k].max(self.local[k + 1]))
    }

    /// Check every grid certificate at this `ω0`, refreshing each point
    /// whose certificate no longer covers it, until none is left to refresh
    /// and the rate bound is the one the reaches were computed with (`rate`
    /// before any refresh of this `ω0`).
    fn check_grid(
        &mut self,
        td: &Touchdown,
        mut rate: f64,
        evaluations: &mut u32,
    ) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        loop {
            if self.rate != rate {
                rate = self.rate;
                self.update_raised_reaches();
            }
            // `dist[j] = |ω0 − ω0'_j|`, with a 0 after the last point (whose
            // comparison on the right has infinite reach).
            for (d, &at) in self.dist.iter_mut().zip(&self.at) {
                *d = (w0 - at).abs();
            }
            let mut from = 0;
            while let Some(k) = self.first_expired(from) {
                let (d0, d1) = (self.dist[k], self.dist[k + 1]);
                if d0 > 0.0 && d0 >= self.reach_sign[k] {
                    self.refresh(td, k, evaluations)?;
                }
                if d0 + d1 > 0.0 && d0 + d1 >= self.reach_pair[k] {
                    self.refresh(td, k, evaluations)?;
                    self.refresh(td, k + 1, evaluations)?;
                    self.dist[k + 1] = 0.0;
                }
                self.dist[k] = 0.0;
                // The comparison on the left of `k` moved with it, and the
                // refresh may have raised the local bounds of `k − 1` (whose
                // comparison on its left then reaches less far too).
                from = k.saturating_sub(2);
            }
            if self.rate == rate {
                return Ok(());
            }
        }
    }

    /// The first grid point from `from` on whose sign, or comparison with
    /// its right neighbour, is no longer covered by its reach at the
    /// distances `dist` (a comparison of two values of this `ω0` is exact).
    ///
    /// This sweeps the whole grid at least once per `ω0`: it tests
    /// [`SCAN_LANES`] points at a time without branches, into a bit mask,
    /// which the compiler turns into vector code, reading past the grid
    /// into the padding (distance 0: never expired).
    fn first_expired(&self, from: usize) -> Option<usize> {
        let n = self.layout.thetas.len();
        let mut start = from;
        while start < n {
            let d = self.dist.get(start..=start + SCAN_LANES)?;
            let signs = self.reach_sign.get(start..start + SCAN_LANES)?;
            let pairs = self.reach_pair.get(start..start + SCAN_LANES)?;
            let mut mask = 0u32;
            for i in 0..SCAN_LANES {
                // `d > 0 && d >= reach`, the reaches being positive
                // (`stored_reach`).
                let expired = (d[i] >= signs[i]) | (d[i] + d[i + 1] >= pairs[i]);
                mask |= u32::from(expired) << i;
            }
            if mask != 0 {
                return Some(start + mask.trailing_zeros() as usize);
            }
            start += SCAN_LANES;
        }
        None
    }

    /// The maximum `found` on side `half` of candidate `j` as kept
    /// ([`search_half`]'s: −∞ where it is the candidate's own sample), and
    /// the `θ0` of the side's moving end, a jump's sample (NaN for none).
    fn hidden(&self, j: usize, half: usize, found: f64) -> (f64, f64) {
        let Some((a, b)) = half_of(j, half, self.layout.thetas.len()) else {
            return (found, f64::NAN);
        };
        if broken(&self.layout.breaks, a) || !(self.moving(a) || self.moving(b)) {
            return (found, f64::NAN);
        }
        let e = if self.moving(a) { a } else { b };
        (found, self.layout.thetas[e])
    }

    /// A bound on `|∂M/∂θ0|` beside sample `e`, from the rates shown there:
    /// [`RATE_SAFETY`] times the largest difference quotient of the
    /// samples within two of `e` (not across a jump).
    fn theta_slope_bound(&self, e: usize) -> f64 {
        let n = self.layout.thetas.len();
        let steepest = (e.saturating_sub(2)..(e + 2).min(n - 1))
            .filter(|&k| !broken(&self.layout.breaks, k))
            .map(|k| {
                (self.values[k + 1] - self.values[k]).abs()
                    / (self.layout.thetas[k + 1] - self.layout.thetas[k])
            })
            .filter(|q| q.is_finite())
            .fold(0.0, f64::max);
        RATE_SAFETY * steepest
    }

    /// The hidden maxima of candidate `k` at or below zero: each stays so
    /// while its drift bound says so; otherwise that half is maximised again
    /// (as the full scan would), and a maximum now above zero is a changed
    /// decision.
    fn recheck_halves(
        &mut self,
        td: &Touchdown,
        k: usize,
        evaluations: &mut u32,
    ) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        let (j, _, _, _) = self.candidates[k];
        for half in 0..2 {
            let (_, found, at, end) = self.candidates[k];
            let m = found[half];
            // A half across a jump, or past an end, is not searched.
            let Some((a, b)) = half_of(j, half, self.layout.thetas.len()) else {
                continue;
            };
            if broken(&self.layout.breaks, a) {
                continue;
            }
            // A half with a jump's sample at an end moved with it: its
            // maximum is bounded with the local rate bounds of its ends, and
            // the part it gained since from that sample's value now, unless
            // the maximum was the candidate's own sample and that is the
            // moving end (evaluated at every ω0, its sign watched: as a
            // fixed half whose maximum is its sample, module docs).
            let (kept, gained) = if self.moving(a) || self.moving(b) {
                let e = if self.moving(a) { a } else { b };
                let grown = (self.layout.thetas[e] - end[half]).abs();
                let rate = self.local[a].max(self.local[b]);
                (
                    m + rate * (w0 - at[half]).abs() < 0.0,
                    (e == j && m == f64::NEG_INFINITY)
                        || self.values[e] + self.theta_slope_bound(e) * grown < 0.0,
                )
            } else {
                (m + self.rate * (w0 - at[half]).abs() < 0.0, true)
            };
            if m > 0.0 || (kept && gained) {
                continue;
            }
            self.refresh(td, j, evaluations)?;
            let (lo, hi) = (self.layout.thetas[a], self.layout.thetas[b]);
            let guess = self.guesses[j];
            let spent = std::cell::Cell::new(0u32);
            let margin = |t: f64| {
                spent.set(spent.get() + 1);
                td.margin(t, guess.is_finite().then_some(guess)).margin_j
            };
            let result = roots::maximise(margin, lo, hi, 1e-10);
            *evaluations += spent.get();
            match result {
                Some((_, fm)) if fm <= 0.0 => {
                    let kept = if fm > self.values[j] {
                        fm
                    } else {
                        f64::NEG_INFINITY
                    };
                    let (kept, end) = self.hidden(j, half, kept);
                    self.candidates[k].1[half] = kept;
                    self.candidates[k].2[half] = w0;
                    self.candidates[k].3[half] = end;
                }
                _ => return Err(Changed),
            }
        }
        Ok(())
    }

    /// The full scan's decisions from the certified grid values at this
    /// `ω0` (module docs): the sampled local maxima (a new one searched as
    /// the full scan does, a kept one with its maxima), and the cell of each
    /// edge, each taken by the one tracked edge of its direction predicted
    /// inside it (`Changed` if none or more than one).
    fn redecide(&mut self, td: &Touchdown, evaluations: &mut u32) -> Result<(), Changed> {
        let mut scratch = std::mem::take(&mut self.scratch);
        let result = self.redecide_with(td, evaluations, &mut scratch);
        self.scratch = scratch;
        result
    }

    /// [`Tracker::redecide`] in the buffers `scratch`.
    fn redecide_with(
        &mut self,
        td: &Touchdown,
        evaluations: &mut u32,
        scratch: &mut Scratch,
    ) -> Result<(), Changed> {
        self.flipped = false;
        let w0 = td.omega0_rad_s;
        let n = self.layout.thetas.len();
        let t = &self.layout.thetas;
        let old = &mut scratch.candidates;
        old.clear();
        std::mem::swap(old, &mut self.candidates);
        let cells = &mut scratch.cells;
        cells.clear();
        for j in 0..n {
            if j + 1 < n && (self.values[j] > 0.0) != (self.values[j + 1] > 0.0) {
                cells.push((t[j], t[j + 1], self.values[j + 1] > 0.0));
            }
            if !is_candidate(&self.values, &self.layout.breaks, j) {
                continue;
            }
            let candidate = match old.iter().find(|o| o.0 == j) {
                Some(&kept) => kept,
                None => {
                    let guess = self.guesses[j];
                    let spent = std::cell::Cell::new(0u32);
                    let margin = |x: f64| {
                        spent.set(spent.get() + 1);
                        td.margin(x, guess.is_finite().then_some(guess)).margin_j
                    };
                    let m0 = self.values[j];
                    let breaks = &self.layout.breaks;
                    let found = [0, 1].map(|half| match half_of(j, half, n) {
                        Some((a, b)) if !broken(breaks, a) => {
                            search_half(&margin, t[a], t[b], m0).0
                        }
                        _ => f64::NEG_INFINITY,
                    });
                    *evaluations += spent.get();
                    let [(f0, e0), (f1, e1)] = [0, 1].map(|half| self.hidden(j, half, found[half]));
                    (j, [f0, f1], [w0; 2], [e0, e1])
                }
            };
            let (c0, c1) = cell_of(j, n);
            for found in candidate.1 {
                if found > 0.0 {
                    cells.push((t[c0], t[c1], true));
                    cells.push((t[c0], t[c1], false));
                }
            }
            self.candidates.push(candidate);
        }
        self.is_candidate.fill(false);
        for &(j, _, _, _) in &self.candidates {
            self.is_candidate[j] = true;
        }
        let predicted = &mut scratch.predicted;
        predicted.clear();
        predicted.extend(self.edges.iter().map(|e| e.predict(w0).0));
        let taken = &mut scratch.taken;
        taken.clear();
        taken.resize(self.edges.len(), false);
        let edges = &mut scratch.edges;
        edges.clear();
        for &(lo, hi, rising) in cells.iter() {
            let mut inside = (0..self.edges.len()).filter(|&i| {
                !taken[i] && self.edges[i].rising == rising && (lo..=hi).contains(&predicted[i])
            });
            let (Some(i), None) = (inside.next(), inside.next()) else {
                return Err(Changed);
            };
            taken[i] = true;
            let mut edge = self.edges[i];
            edge.lo = lo;
            edge.hi = hi;
            edges.push((predicted[i], edge));
        }
        edges.sort_by(|a, b| a.0.total_cmp(&b.0));
        self.edges.clear();
        self.edges.extend(edges.iter().map(|&(_, e)| e));
        Ok(())
    }

    /// The intervals at this `ω0` by continuation, or `Changed` if a
    /// decision of the last full scan may no longer hold.
    fn continue_to(&mut self, td: &Touchdown, evaluations: &mut u32) -> Result<Intervals, Changed> {
        if self.scans < 2 || !self.regular {
            return Err(Changed);
        }
        let w0 = td.omega0_rad_s;
        let n = self.layout.thetas.len();
        let mut rate = self.rate;
        self.fresh.clear();
        self.flipped = false;
        // The jumps (under `paper`): in the same cells as at the last full
        // scan, their samples moved to this `ω0`'s leans and evaluated.
        let jumps = self.layout.thetas.len() > self.grid.len();
        if self.rule_jumps {
            let cells = jump_cells(&self.grid, td);
            if self.layout.cells().ne(cells.iter().map(|c| c.cell)) {
                return Err(Changed);
            }
            if jumps {
                // The cells ending at a sample move with it.
                let edges = &mut self.edges;
                self.layout.move_jumps(&cells, |old, new| {
                    for e in edges.iter_mut() {
                        if e.lo == old {
                            e.lo = new;
                        }
                        if e.hi == old {
                            e.hi = new;
                        }
                    }
                });
                for j in 0..n {
                    if self.moving(j) {
                        self.refresh(td, j, evaluations)?;
                    }
                }
            }
        }
        // Grid signs and comparisons, one point refreshed in turn whatever
        // its margin, every `REFRESH_PERIOD` windows.
        self.since_refresh += 1;
        if self.since_refresh == REFRESH_PERIOD {
            self.since_refresh = 0;
            let c = self.cursor;
            self.refresh(td, c, evaluations)?;
            self.cursor = (c + 1) % n;
        }
        loop {
            self.check_grid(td, rate, evaluations)?;
            rate = self.rate;
            // A grid sign, or the pattern of sampled local maxima at or
            // below zero (which can change only next to a point refreshed
            // at this `ω0`), changed: decide again.
            let moved = self.fresh.iter().any(|&f| {
                (f.saturating_sub(1)..(f + 2).min(n)).any(|j| {
                    is_candidate(&self.values, &self.layout.breaks, j) != self.is_candidate[j]
                })
            });
            if self.flipped || moved {
                self.redecide(td, evaluations)?;
            }
            for k in 0..self.candidates.len() {
                self.recheck_halves(td, k, evaluations)?;
            }
            // A refresh there may have raised the rate bound or flipped a
            // sign: check again.
            if self.rate == rate && !self.flipped {
                break;
            }
        }
        // The edges.
        let tol = BAND_EDGE_TOL_RAD.max(self.settings.edge_tol());
        let mut previous = f64::NEG_INFINITY;
        for e in &mut self.edges {
            let (predicted, slope) = e.predict(w0);
            if !predicted.is_finite() {
                return Err(Changed);
            }
            let mut last = e.root_guess(w0);
            // The first evaluation, with the margin's tangent: where its
            // bound certifies a bracket, that is the edge.
            let x0 = predicted.clamp(e.lo, e.hi);
            *evaluations += 1;
            let (s0, tangent) = td.margin_tangent(x0, last.is_finite().then_some(last));
            if s0.omega_i_rad_s.is_finite() {
                last = s0.omega_i_rad_s;
            }
            let certified = tangent
                .and_then(|t| tangent_edge(x0, s0.margin_j, &t, e.rising, (e.lo, e.hi), tol));
            let (theta, slope) = match certified {
                Some(edge) => edge,
                None => {
                    let mut f = |t: f64| {
                        *evaluations += 1;
                        let s = td.margin(t, last.is_finite().then_some(last));
                        if s.omega_i_rad_s.is_finite() {
                            last = s.omega_i_rad_s;
                        }
                        s.margin_j
                    };
                    let first = (x0, s0.margin_j);
                    refine(&mut f, first, slope, e.rising, (e.lo, e.hi), tol).ok_or(Changed)?
                }
            };
            if theta.is_nan() || theta <= previous {
                return Err(Changed);
            }
            previous = theta;
            if last.is_finite() {
                e.roots.push((w0, last));
            }
            e.record(w0, theta, slope);
        }
        let (lo, hi) = (self.layout.thetas[0], self.layout.thetas[n - 1]);
        let (intervals, regular) = pair(
            self.edges.iter().map(|e| (e.theta(), e.rising)),
            self.values[0] > 0.0,
            lo,
            hi,
        );
        if !regular {
            return Err(Changed);
        }
        Ok(intervals)
    }
}

/// The edge of `{f > 0}` near `predicted` (rising: `f ≤ 0` below it, `> 0`
/// above) in `[lo, hi]`, by secant steps from `predicted` with a first slope
/// `slope` (NaN: unknown), certified by a straddling pair of width at most
/// `tol` (module docs). Returns the edge and the slope `∂f/∂θ` there, or
/// `None` if it did not converge, left `[lo, hi]`, met a non-finite value or
/// saw more than one sign change.
fn refine(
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
fn tangent_edge(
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

/// A reach as stored. One that cannot be told (NaN: a zero margin under a
/// zero rate bound) is none, and a distance of 0 (a value of this `ω0`) is
/// always covered, so none is the least positive `f64`: for a distance
/// `d ≥ 0`, `d >= stored_reach(r)` is then `d > 0 && d >= r` (`r` not NaN),
/// one comparison in [`Tracker::first_expired`] instead of two.
fn stored_reach(reach: f64) -> f64 {
    let least = f64::from_bits(1);
    if reach.is_nan() {
        least
    } else {
        reach.max(least)
    }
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
