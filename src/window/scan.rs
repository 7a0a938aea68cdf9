//! The full scan of one touchdown (docs/model.md §4.2): the samples, their
//! analysis into intervals, and the `paper` rule's jumps.
//!
//! # One `ω0`: the full scan ([`window`](super::window), [`intervals()`](super::intervals()))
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

use crate::model::Touchdown;
use crate::roots;

use super::{linspace, Interval, Intervals, Window, WindowSettings, MAX_SCAN_POINTS};

/// Largest θ0 step (rad) across which an impact solve is warm-started: ωi
/// moves by about 5 rad/s per rad of θ0 on the paper's data, so the last root
/// is then within a Newton step or two.
const WARM_START_RAD: f64 = 0.15;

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
pub(super) struct Layout {
    pub(super) thetas: Vec<f64>,
    /// Each sample's grid index; `None` for a jump's sample.
    pub(super) grid_of: Vec<Option<usize>>,
    /// `breaks[k]`: a jump lies between samples `k` and `k + 1`.
    pub(super) breaks: Vec<bool>,
}

impl Layout {
    /// The samples of `grid` with the jumps `cells` ([`jump_cells`]).
    pub(super) fn new(grid: &[f64], cells: &[Jump]) -> Layout {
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
    pub(super) fn move_jumps(&mut self, cells: &[Jump], mut moved: impl FnMut(f64, f64)) {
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
    pub(super) fn cells(&self) -> impl Iterator<Item = usize> + '_ {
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
pub(super) fn jump_cells(grid: &[f64], touchdown: &Touchdown) -> Jumps {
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
pub(super) struct Jump {
    pub(super) cell: usize,
    lean: f64,
    side: f64,
}

/// The jumps of [`jump_cells`]: at most two (those of
/// [`Touchdown::jump_leans`]).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Jumps {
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
pub(super) fn broken(breaks: &[bool], k: usize) -> bool {
    breaks.get(k).copied().unwrap_or(false)
}

/// A window from its intervals.
pub(super) fn assemble(touchdown: &Touchdown, intervals: Intervals, evaluations: u32) -> Window {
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
pub(super) fn full_scan(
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

/// The `θ0` grid of a touchdown's full scan over
/// [`WindowSettings::searched`] (empty when nothing is searched).
pub(super) fn grid(settings: &WindowSettings) -> Vec<f64> {
    match settings.searched() {
        Some((lo, hi)) => linspace(lo, hi, scan_points(settings)),
        None => Vec::new(),
    }
}

/// Grid points used: `scan_points` in [2, [`MAX_SCAN_POINTS`]].
pub(super) fn scan_points(settings: &WindowSettings) -> usize {
    settings.scan_points.clamp(2, MAX_SCAN_POINTS)
}

/// What the full scan decided, kept so that the band's continuation can
/// check that the same decisions still hold.
pub(super) struct Scan {
    /// `M` on the grid.
    pub(super) margins: Vec<f64>,
    /// The sampled local maxima that were searched: grid index and the
    /// maximum found on each side of it (−∞ where it is the sample itself).
    pub(super) candidates: Vec<(usize, [f64; 2])>,
    /// Every edge, in increasing `θ0`.
    pub(super) edges: Vec<ScanEdge>,
    pub(super) intervals: Intervals,
    /// The edges alternated rising, falling (always, for a continuous
    /// margin).
    pub(super) regular: bool,
}

/// An edge of the full scan and the `θ0` range it was searched in.
#[derive(Debug, Clone, Copy)]
pub(super) struct ScanEdge {
    pub(super) theta: f64,
    /// The margin rises through it: an interval opens.
    pub(super) rising: bool,
    pub(super) lo: f64,
    pub(super) hi: f64,
}

/// The full scan's decisions from the values `margins` at `thetas`, the
/// margin not compared across a sample `k` with `breaks[k]`.
pub(super) fn analyse(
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
pub(super) fn search_half(
    margin: &impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    m0: f64,
) -> (f64, Option<f64>) {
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
pub(super) fn is_candidate(margins: &[f64], breaks: &[bool], j: usize) -> bool {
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
pub(super) fn half_of(j: usize, half: usize, n: usize) -> Option<(usize, usize)> {
    let b = j + half;
    (b >= 1 && b < n).then(|| (b - 1, b))
}

/// The cell around sample `j` of `n`: `[t_{j−1}, t_{j+1}]`, cut at the
/// grid's ends.
pub(super) fn cell_of(j: usize, n: usize) -> (usize, usize) {
    (j.saturating_sub(1), (j + 1).min(n - 1))
}

/// Intervals from edges in increasing `θ0` (each `(θ0, rising)`), the margin
/// being positive at the lower search bound iff `open_at_lo`; and whether
/// the edges alternated as a continuous margin's must.
pub(super) fn pair(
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
