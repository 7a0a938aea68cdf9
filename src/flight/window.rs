//! Windows of the gymnast's own controls: the **opening window** (every
//! interval of `open_s` whose flight lands and sticks), the take-off trunk
//! angles that stick, and the landing model's `θ0` window at a touchdown.
//!
//! The score of a control value is the landing's balance margin (J) when
//! the flight is a landing, and −∞ otherwise. It is continuous while the
//! flight is a landing; it jumps where the touchdown becomes "still
//! opening" or changes half-turn, and where the impact has no root. The
//! search is the landing window's full scan ([`crate::window::intervals`],
//! docs/model.md §4.2, §11.6) on a uniform grid: every change of the verdict
//! between grid points is refined ([`crate::roots::edge`]: Brent's method
//! on a change of sign, bisection on the verdict beside a no-landing), and
//! every sampled local maximum at or below zero is maximised on both its
//! halves, so that an interval narrower than the grid step (1 ms of
//! `open_s`, 1 mrad of trunk angle) lying between two grid points is found
//! too. One is missed only if the margin has two maxima within one grid
//! step there, or where the score jumps (beside a no-landing or a change of
//! half-turn, a narrow interval next to a rising sample is not searched for).

use serde::Serialize;

use super::error::check;
use super::{Arrival, Flight, FlightError, LandingSettings, Takeoff, TouchdownState};
use crate::roots;
use crate::window::WindowSettings;

/// Score of a flight that is not a landing: −∞, below every margin, so
/// that the full scan takes no such sample for a local maximum (a plateau
/// of no-landings would be searched cell by cell for nothing) and refines
/// an edge between a landing and a no-landing by bisection on the verdict
/// ([`crate::roots::edge`]).
const NO_LANDING_SCORE_J: f64 = f64::NEG_INFINITY;

/// The `open_s` range searched and how.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OpeningSearch {
    /// Earliest opening searched (s after take-off), ≥ `tuck_duration_s`.
    pub open_lo_s: f64,
    /// Latest opening searched (s).
    pub open_hi_s: f64,
    /// Grid step (s); default 1 ms.
    pub step_s: f64,
    /// Edge tolerance (s); default 1e-9 s, well inside the 1e-6 s asked
    /// for.
    pub edge_tol_s: f64,
}

impl OpeningSearch {
    /// `[open_lo_s, open_hi_s]` on a 1 ms grid, edges to 1e-9 s.
    pub fn new(open_lo_s: f64, open_hi_s: f64) -> Self {
        OpeningSearch {
            open_lo_s,
            open_hi_s,
            step_s: 1e-3,
            edge_tol_s: 1e-9,
        }
    }

    /// Checks the range against the flight's schedule.
    pub fn validate(&self, flight: &Flight) -> Result<(), FlightError> {
        flight.check_open_s(self.open_lo_s)?;
        flight.check_open_s(self.open_hi_s)?;
        let lo = self.open_lo_s;
        check(
            "technique.open_s",
            self.open_hi_s,
            |x| x >= lo,
            format!("[lo, hi] with hi ≥ lo = {lo} s"),
        )?;
        check(
            "opening_step_s",
            self.step_s,
            |x| x > 0.0 && x <= 0.1,
            "a step in (0, 0.1] s",
        )?;
        check(
            "opening_edge_tol_s",
            self.edge_tol_s,
            |x| (1e-13..=1e-6).contains(&x),
            "a tolerance in [1e-13, 1e-6] s",
        )
    }
}

/// One interval of opening times that stick.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OpeningInterval {
    /// Earliest opening that sticks (s after take-off).
    pub open_min_s: f64,
    /// Latest opening that sticks (s).
    pub open_max_s: f64,
    /// `open_max_s − open_min_s` (s).
    pub width_s: f64,
    /// The lower end is the search bound, not a balance edge.
    pub cut_below: bool,
    /// The upper end is the search bound.
    pub cut_above: bool,
}

impl OpeningInterval {
    /// Width (ms).
    pub fn width_ms(&self) -> f64 {
        1e3 * self.width_s
    }

    /// Midpoint (s).
    pub fn centre_s(&self) -> f64 {
        0.5 * (self.open_min_s + self.open_max_s)
    }
}

/// Every interval of `open_s` that sticks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OpeningWindow {
    /// In increasing `open_s`; empty when none sticks.
    pub intervals: Vec<OpeningInterval>,
    /// Flights flown.
    pub flights: u32,
}

impl OpeningWindow {
    /// Total width (s): 0 (not −0, the empty `f64` sum) for no window.
    pub fn width_s(&self) -> f64 {
        self.intervals
            .iter()
            .map(|i| i.width_s)
            .fold(0.0, |a, w| a + w)
    }

    /// The widest interval.
    pub fn widest(&self) -> Option<&OpeningInterval> {
        self.intervals
            .iter()
            .max_by(|a, b| a.width_s.total_cmp(&b.width_s))
    }
}

/// The trunk-angle range searched and how.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrunkAngleSearch {
    /// Lowest take-off trunk angle (rad).
    pub lo_rad: f64,
    /// Highest (rad).
    pub hi_rad: f64,
    /// Grid step (rad); default 1 mrad.
    pub step_rad: f64,
    /// Edge tolerance (rad); default 1e-12 rad.
    pub edge_tol_rad: f64,
}

impl TrunkAngleSearch {
    /// `[lo_rad, hi_rad]` on a 1 mrad grid, edges to 1e-12 rad.
    pub fn new(lo_rad: f64, hi_rad: f64) -> Self {
        TrunkAngleSearch {
            lo_rad,
            hi_rad,
            step_rad: 1e-3,
            edge_tol_rad: 1e-12,
        }
    }
}

/// Every interval of `x ∈ [lo, hi]` with `score(x) > 0`: `(min, max,
/// cut_below, cut_above)`, and the evaluations spent, by the landing
/// window's full scan ([`crate::window::intervals`]) on a grid of step at
/// most `step`, edges to `tol`: every sign change between grid points is
/// refined, and every sampled local maximum at or below zero is maximised on
/// both its halves, so that an interval narrower than the grid step that
/// lies between two grid points is found too (module docs).
fn positive_intervals(
    score: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    step: f64,
    tol: f64,
) -> (Vec<(f64, f64, bool, bool)>, u32) {
    let cells = (((hi - lo) / step).ceil() as usize).max(1);
    let settings = WindowSettings {
        theta0_lo_rad: lo,
        theta0_hi_rad: hi,
        scan_points: cells + 1,
        edge_tol_rad: tol,
    };
    let (intervals, evaluations) = if lo < hi {
        crate::window::intervals(score, &settings)
    } else {
        // One point: inside or not.
        let inside = score(lo) > 0.0;
        let iv = crate::window::Interval {
            theta0_min_rad: lo,
            theta0_max_rad: hi,
            cut_below: true,
            cut_above: true,
        };
        (if inside { vec![iv] } else { Vec::new() }, 1)
    };
    let out = intervals
        .into_iter()
        .map(|i| (i.theta0_min_rad, i.theta0_max_rad, i.cut_below, i.cut_above))
        .collect();
    (out, evaluations)
}

impl Flight {
    /// Score of a flight for the window searches (module docs).
    fn score(&self, takeoff: &Takeoff, open_s: f64, settings: &LandingSettings) -> f64 {
        let m = self
            .fly_and_land_unchecked(takeoff, open_s, settings)
            .margin_j();
        if m.is_finite() {
            m
        } else {
            NO_LANDING_SCORE_J
        }
    }

    /// The opening window of `takeoff`: every interval of `open_s` in the
    /// search range whose flight lands and balances, edges to
    /// `search.edge_tol_s`.
    pub fn opening_window(
        &self,
        takeoff: &Takeoff,
        settings: &LandingSettings,
        search: &OpeningSearch,
    ) -> Result<OpeningWindow, FlightError> {
        takeoff.validate()?;
        settings.validate()?;
        search.validate(self)?;
        let (iv, flights) = positive_intervals(
            |o| self.score(takeoff, o, settings),
            search.open_lo_s,
            search.open_hi_s,
            search.step_s,
            search.edge_tol_s,
        );
        Ok(OpeningWindow {
            intervals: iv
                .into_iter()
                .map(|(a, b, cut_below, cut_above)| OpeningInterval {
                    open_min_s: a,
                    open_max_s: b,
                    width_s: b - a,
                    cut_below,
                    cut_above,
                })
                .collect(),
            flights,
        })
    }

    /// The leans drawn as ghosts over a flight strip's touchdown posture:
    /// the balance edges (not the search bounds) of the `θ0` window at the
    /// touchdown of `takeoff` opening at `open_s`; none without a landing.
    pub fn ghost_leans(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        settings: &LandingSettings,
    ) -> Vec<f64> {
        match self.fly_unchecked(takeoff, open_s) {
            Arrival::Touchdown(t) => self
                .theta0_window(&t, settings)
                .iter()
                .flat_map(|i| {
                    [
                        (!i.cut_below).then_some(i.theta0_min_rad),
                        (!i.cut_above).then_some(i.theta0_max_rad),
                    ]
                })
                .flatten()
                .collect(),
            Arrival::NoLanding(_) => Vec::new(),
        }
    }

    /// Every interval of take-off trunk angle (rad) that sticks with the
    /// opening at `open_s`: `[min, max]` pairs (search bounds included as
    /// ends where the interval is cut).
    pub fn trunk_angle_window(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        settings: &LandingSettings,
        search: &TrunkAngleSearch,
    ) -> Result<Vec<[f64; 2]>, FlightError> {
        takeoff.validate()?;
        self.check_open_s(open_s)?;
        settings.validate()?;
        let limit = std::f64::consts::PI;
        check(
            "trunk_angle_lo_rad",
            search.lo_rad,
            |x| x.abs() < limit,
            "an angle in (-π, π) rad",
        )?;
        let lo = search.lo_rad;
        check(
            "trunk_angle_hi_rad",
            search.hi_rad,
            |x| x.abs() < limit && x >= lo,
            "an angle in (-π, π) rad, ≥ the lower bound",
        )?;
        check(
            "trunk_angle_step_rad",
            search.step_rad,
            |x| x > 0.0 && x <= 0.1,
            "a step in (0, 0.1] rad",
        )?;
        check(
            "trunk_angle_edge_tol_rad",
            search.edge_tol_rad,
            |x| (1e-14..=1e-6).contains(&x),
            "a tolerance in [1e-14, 1e-6] rad",
        )?;
        let (iv, _) = positive_intervals(
            |phi0| {
                let t = Takeoff {
                    trunk_angle_rad: phi0,
                    ..*takeoff
                };
                self.score(&t, open_s, settings)
            },
            search.lo_rad,
            search.hi_rad,
            search.step_rad,
            search.edge_tol_rad,
        );
        Ok(iv.into_iter().map(|(a, b, _, _)| [a, b]).collect())
    }

    /// The landing model's window of `θ0` (rad) at this touchdown's `Icm`,
    /// `r`, `ω0`, `vx0` and `vy0` ([`crate::window::intervals`], its default
    /// grid and edges to 1e-12 rad).
    pub fn theta0_window(
        &self,
        touchdown: &TouchdownState,
        settings: &LandingSettings,
    ) -> Vec<crate::window::Interval> {
        let margin = |theta0: f64| {
            let td = TouchdownState {
                theta0_rad: theta0,
                ..*touchdown
            };
            self.land(&td, settings).margin_j
        };
        crate::window::intervals(margin, &crate::window::WindowSettings::default()).0
    }

    /// The take-off trunk angle (rad) whose flight touches down at
    /// `theta0_rad` with the opening at `open_s`: every sign change of
    /// `θ0(φ0) − theta0_rad` on a 0.05 rad grid of `φ0 ∈ (−π, π)` where
    /// the lean is continuous (both ends within 1 rad of the target) is
    /// refined by Brent's method to 1e-13 rad, and the root nearest the
    /// take-off's own trunk angle is returned; `None` if there is none.
    pub fn trunk_angle_for_theta0(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        theta0_rad: f64,
    ) -> Option<f64> {
        let miss = |phi0: f64| -> f64 {
            let t = Takeoff {
                trunk_angle_rad: phi0,
                ..*takeoff
            };
            let lean = match self.fly_unchecked(&t, open_s) {
                Arrival::Touchdown(td) => td.theta0_rad,
                Arrival::NoLanding(n) => n.lean_rad,
            };
            lean - theta0_rad
        };
        let limit = std::f64::consts::PI - 1e-9;
        let n = 126;
        let xs: Vec<f64> = (0..=n)
            .map(|i| -limit + 2.0 * limit * i as f64 / n as f64)
            .collect();
        let ys: Vec<f64> = xs.iter().map(|&x| miss(x)).collect();
        let mut best: Option<f64> = None;
        for i in 0..n {
            let (a, b) = (ys[i], ys[i + 1]);
            if a.signum() != b.signum() && a.abs() < 1.0 && b.abs() < 1.0 {
                if let Some(r) = roots::brent(miss, xs[i], xs[i + 1], 1e-13) {
                    let d = (r - takeoff.trunk_angle_rad).abs();
                    if best.is_none_or(|x| (x - takeoff.trunk_angle_rad).abs() > d) {
                        best = Some(r);
                    }
                }
            }
        }
        best
    }
}
