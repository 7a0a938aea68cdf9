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
//! The full scan of one `ω0` (docs/model.md §4.2; [`window`],
//! [`intervals()`]) is the job of the submodule `scan`; the continuation
//! along a band of `ω0` (docs/model.md §4.5; [`band()`], [`touchdown_band`],
//! [`band_parallel`]), of the submodule `band`, whose module docs describe
//! it.

use std::f64::consts::FRAC_PI_2;

use serde::Serialize;

use crate::model::Touchdown;

mod band;
mod intervals;
mod scan;

pub use band::{band, band_parallel, touchdown_band, BAND_CHUNK, BAND_EDGE_TOL_RAD};
pub use intervals::Intervals;
use scan::{analyse, assemble, full_scan, grid, jump_cells, scan_points, Layout};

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
