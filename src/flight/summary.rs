//! One flight problem's flight as a document: the touchdown state, its
//! landing (balanced, margin, verdict), the `θ0` window at that touchdown
//! and the **opening window** (every interval of `open_s` that sticks), as
//! `landing flight` prints it and the Python package returns it
//! ([`summarise`]). The trajectory CSV and the SVG strip of the same flight
//! come from a [`FlightRun`].
//!
//! The opening window is searched over the problem's `technique.open_s`
//! range when it gives one, else over the **default range**
//! ([`default_open_range`]): from the end of the tuck (`tuck_duration_s`,
//! the earliest allowed opening) to the latest opening that is certainly
//! rigid before touchdown, `t_stand − opening_duration_s`, where `t_stand`
//! is when the CM falls to the landing shape's standing CM height (ankle
//! height + r). The ankle cannot reach its standing height before the CM
//! is that low (the CM is at most `r` above the ankle), so every touchdown
//! comes at or after `t_stand`, and an opening that starts by then is
//! complete at touchdown. Later openings may still land when the body
//! touches down leaning; they are outside the default search (its upper end
//! is then marked `cut_above` if the window reaches it). Grid 1 ms, edges
//! to 1e-9 s ([`OpeningSearch::new`]), well inside the 1e-6 s asked for.

use serde::Serialize;
use thiserror::Error;

use super::{
    Arrival, Flight, FlightError, FloorContact, LandingOutcome, LandingSettings, NoLanding,
    OpeningSearch, RotationError, Takeoff, TouchdownState, TrajectorySample, Verdict,
};
use crate::problem::Problem;
use crate::window::Interval;

/// Trajectory CSV step (s): 10 ms, about 100 rows for a 1 s flight.
pub const TRAJECTORY_STEP_S: f64 = 0.01;

/// Stick figures in the SVG strip every this many seconds (issue 9: "every
/// ~0.1 s").
pub const FIGURE_EVERY_S: f64 = 0.1;

/// Why a flight summary could not be made (bad input: the CLI's exit 2).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SummaryError {
    /// The problem has no `[takeoff]`/`[technique]`.
    #[error("{file}: no flight: the problem has no [takeoff] and [technique] sections (see problems/flight/ for examples)")]
    NoFlight {
        /// The problem's source (path or built-in name).
        file: String,
    },
    /// A flight input out of range (e.g. `--open-s` before the tuck is
    /// complete).
    #[error("{file}: {error}")]
    Invalid {
        /// The problem's source.
        file: String,
        /// The flight's own error, naming the key.
        error: FlightError,
    },
}

impl SummaryError {
    /// The message, with a caller-given `open_s` out of range named as
    /// the caller's argument (`argument`, e.g. `flag --open-s` or
    /// `open_s`) instead of the problem key; other errors as
    /// [`std::fmt::Display`]. `open_s_given`: whether the caller passed one.
    pub fn message_naming_open_s(&self, argument: &str, open_s_given: bool) -> String {
        match self {
            SummaryError::Invalid {
                file,
                error:
                    FlightError::Invalid {
                        key: "technique.open_s",
                        value,
                        allowed,
                    },
            } if open_s_given => format!(
                "{file}: {argument} = {}: expected {allowed}",
                crate::fmt::num(*value)
            ),
            other => other.to_string(),
        }
    }
}

/// One interval of the opening window, with its width in ms.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OpeningWindowEntry {
    /// Earliest opening that sticks (s after take-off).
    pub open_min_s: f64,
    /// Latest opening that sticks (s).
    pub open_max_s: f64,
    /// `open_max_s − open_min_s` (s).
    pub width_s: f64,
    /// The same width (ms).
    pub width_ms: f64,
    /// The lower end is the search bound, not a balance edge.
    pub cut_below: bool,
    /// The upper end is the search bound.
    pub cut_above: bool,
}

/// The `open_s` range searched for the opening window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OpeningSearchSummary {
    /// Earliest opening searched (s).
    pub open_lo_s: f64,
    /// Latest opening searched (s).
    pub open_hi_s: f64,
    /// `"problem"` (the file's `technique.open_s` range) or `"default"`
    /// ([`default_open_range`]).
    pub range_from: &'static str,
    /// Grid step (s).
    pub step_s: f64,
    /// Edge tolerance (s).
    pub edge_tol_s: f64,
    /// Flights flown by the search.
    pub flights: u32,
}

/// The JSON document of `landing flight` (issue 9's keys `touchdown`,
/// `balanced`, `margin_j`, `opening_window`, and more).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightSummary {
    /// The problem's name.
    pub problem: String,
    /// Where it came from.
    pub source: String,
    /// The opening time flown (s after take-off): `--open-s`, else the
    /// problem's nominal `open_s`.
    pub open_s: f64,
    /// The take-off flown.
    pub takeoff: Takeoff,
    /// `"stuck"`, `"falls_forward"`, `"falls_backward"` or `"no_landing"`.
    pub verdict: &'static str,
    /// The touchdown state (the landing model's input), or `null` when the
    /// flight is not a landing.
    pub touchdown: Option<TouchdownState>,
    /// Why the flight is not a landing, or `null`.
    pub no_landing: Option<NoLanding>,
    /// For a flight that is not a landing, when and with which point the
    /// body first met the floor ([`Flight::floor_contact`]; the trajectory
    /// ends there), `{"time_s", "point"}`; `null` for a landing, or if the
    /// body never came clear of the floor or was not down on it again by the
    /// no-landing time.
    pub floor_contact: Option<FloorContact>,
    /// Whether the landing sticks (false when not a landing).
    pub balanced: bool,
    /// Balance margin (J); `null` when not a landing or the impact has no
    /// root.
    pub margin_j: Option<f64>,
    /// A failure as under- or over-rotation for this somersault's
    /// direction, or `null` when it sticks.
    pub rotation_error: Option<RotationError>,
    /// The impact and balance details, for a touchdown.
    pub landing: Option<LandingOutcome>,
    /// The landing model's `θ0` window at this touchdown's `Icm`, `r`,
    /// `ω0`, `vx0`, `vy0` (empty when not a landing).
    pub theta0_window: Vec<Interval>,
    /// Time the rotating body spends in that window, width / |ω0| (s).
    pub time_in_window_s: Option<f64>,
    /// Every interval of `open_s` that sticks, in increasing `open_s`.
    pub opening_window: Vec<OpeningWindowEntry>,
    /// Total opening-window width (ms).
    pub opening_window_ms: f64,
    /// The search that found it.
    pub opening_search: OpeningSearchSummary,
}

/// A problem's flight, ready to fly at one `open_s`.
#[derive(Debug, Clone)]
pub struct FlightRun {
    /// The tabulated flight (nominal landing shape).
    pub flight: Flight,
    /// The nominal take-off.
    pub takeoff: Takeoff,
    /// The opening time flown (s).
    pub open_s: f64,
    /// The landing settings of the problem.
    pub settings: LandingSettings,
    /// The opening-window search range and where it came from.
    pub search: (OpeningSearch, &'static str),
    problem: String,
    source: String,
}

/// The default opening-window search range of `flight` for `takeoff`
/// (module docs): `[tuck_duration_s, max(tuck_duration_s, t_stand −
/// opening_duration_s)]`, the upper end at most the latest opening
/// allowed ([`Flight::check_open_s`]).
pub fn default_open_range(flight: &Flight, takeoff: &Takeoff) -> [f64; 2] {
    let tech = flight.technique();
    let lo = tech.tuck_duration_s;
    let (_, r) = flight.landing_inertia();
    let stand = flight.body().ankle_height_m() + r;
    let g = flight.gravity_m_s2();
    let (y0, vy) = (takeoff.cm_height_m, takeoff.vy_m_s);
    // Later root of y0 + vy t − g t²/2 = stand.
    let disc = vy * vy + 2.0 * g * (y0 - stand);
    let t_stand = if disc >= 0.0 {
        (vy + disc.sqrt()) / g
    } else {
        lo
    };
    let hi = (t_stand - tech.opening_duration_s).clamp(lo, crate::problem::limits::OPEN_S.hi);
    [lo, hi]
}

impl FlightRun {
    /// The nominal flight of `problem` opening at `open_s` (`None`: the
    /// problem's nominal `open_s`), checked.
    pub fn new(problem: &Problem, open_s: Option<f64>) -> Result<FlightRun, SummaryError> {
        let source = problem.source.clone();
        let invalid = |error| SummaryError::Invalid {
            file: source.clone(),
            error,
        };
        let (Some(pf), Some(result)) = (problem.flight.as_ref(), problem.flight_at(None)) else {
            return Err(SummaryError::NoFlight { file: source });
        };
        let flight = result.map_err(invalid)?;
        let takeoff = pf.takeoff;
        let open_s = open_s.unwrap_or(pf.open_s);
        let settings = problem.landing_settings();
        takeoff.validate().map_err(invalid)?;
        flight.check_open_s(open_s).map_err(invalid)?;
        settings.validate().map_err(invalid)?;
        let (range, from) = match pf.open_range_s {
            Some(r) => (r, "problem"),
            None => (default_open_range(&flight, &takeoff), "default"),
        };
        let search = OpeningSearch::new(range[0], range[1]);
        search.validate(&flight).map_err(invalid)?;
        Ok(FlightRun {
            flight,
            takeoff,
            open_s,
            settings,
            search: (search, from),
            problem: problem.name.clone(),
            source: problem.source.clone(),
        })
    }

    /// The summary document (flies the search: about 100–500 flights).
    pub fn summary(&self) -> Result<FlightSummary, SummaryError> {
        let invalid = |error| SummaryError::Invalid {
            file: self.source.clone(),
            error,
        };
        let fl = self
            .flight
            .fly_and_land(&self.takeoff, self.open_s, &self.settings)
            .map_err(invalid)?;
        let (search, from) = self.search;
        let window = self
            .flight
            .opening_window(&self.takeoff, &self.settings, &search)
            .map_err(invalid)?;
        let (touchdown, no_landing) = match fl.arrival {
            Arrival::Touchdown(t) => (Some(t), None),
            Arrival::NoLanding(n) => (None, Some(n)),
        };
        let theta0_window = touchdown
            .map(|t| self.flight.theta0_window(&t, &self.settings))
            .unwrap_or_default();
        let time_in_window_s = touchdown.map(|t| {
            let width = theta0_window
                .iter()
                .map(Interval::width_rad)
                .fold(0.0, |a, w| a + w);
            width / t.omega0_rad_s.abs()
        });
        let verdict = match fl.verdict {
            Verdict::Stuck => "stuck",
            Verdict::FallsForward => "falls_forward",
            Verdict::FallsBackward => "falls_backward",
            Verdict::NoLanding(_) => "no_landing",
        };
        let margin = fl.margin_j();
        let opening_window: Vec<OpeningWindowEntry> = window
            .intervals
            .iter()
            .map(|i| OpeningWindowEntry {
                open_min_s: i.open_min_s,
                open_max_s: i.open_max_s,
                width_s: i.width_s,
                width_ms: i.width_ms(),
                cut_below: i.cut_below,
                cut_above: i.cut_above,
            })
            .collect();
        Ok(FlightSummary {
            problem: self.problem.clone(),
            source: self.source.clone(),
            open_s: self.open_s,
            takeoff: self.takeoff,
            verdict,
            touchdown,
            no_landing,
            floor_contact: no_landing.and_then(|n| {
                self.flight
                    .floor_contact(&self.takeoff, self.open_s, n.time_s)
            }),
            balanced: fl.stuck(),
            margin_j: margin.is_finite().then_some(margin),
            rotation_error: fl.rotation_error(self.takeoff.angular_momentum_kg_m2_s),
            landing: fl.landing,
            theta0_window,
            time_in_window_s,
            opening_window_ms: 1e3 * window.width_s(),
            opening_window,
            opening_search: OpeningSearchSummary {
                open_lo_s: search.open_lo_s,
                open_hi_s: search.open_hi_s,
                range_from: from,
                step_s: search.step_s,
                edge_tol_s: search.edge_tol_s,
                flights: window.flights,
            },
        })
    }

    /// When the flight ends ([`Flight::end_s`]): the touchdown; for a
    /// flight that is not a landing, the body's first contact with the
    /// floor (else the time of the non-landing).
    pub fn end_s(&self) -> f64 {
        self.flight.end_s(&self.takeoff, self.open_s)
    }

    /// The trajectory every [`TRAJECTORY_STEP_S`] from take-off to
    /// [`FlightRun::end_s`] (both included).
    pub fn trajectory(&self) -> Vec<TrajectorySample> {
        self.flight
            .trajectory(&self.takeoff, self.open_s, TRAJECTORY_STEP_S, self.end_s())
    }

    /// The trajectory as CSV: [`TrajectorySample::CSV_HEADER`], one row per
    /// sample, numbers in shortest round-trip form ([`crate::fmt::num`]).
    pub fn trajectory_csv(&self) -> String {
        let mut out = String::from(TrajectorySample::CSV_HEADER);
        out.push('\n');
        for s in self.trajectory() {
            let cells = [
                s.time_s,
                s.cm_x_m,
                s.cm_y_m,
                s.trunk_angle_rad,
                s.hip_flexion_rad,
                s.knee_flexion_rad,
                s.shoulder_flexion_rad,
                s.icm_kg_m2,
                s.trunk_rate_rad_s,
            ]
            .map(crate::fmt::num);
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// The SVG strip ([`super::figure::flight_svg`]): figures every
    /// [`FIGURE_EVERY_S`], the touchdown posture with ghosts at the `θ0`
    /// window's balance edges (not the search bounds).
    pub fn svg(&self) -> String {
        let ghosts = self
            .flight
            .ghost_leans(&self.takeoff, self.open_s, &self.settings);
        let title = format!(
            "{} — opening at {} s",
            self.problem,
            crate::fmt::num(self.open_s)
        );
        super::figure::flight_svg(
            &self.flight,
            &self.takeoff,
            self.open_s,
            FIGURE_EVERY_S,
            &ghosts,
            &title,
        )
    }
}

/// The flight document of `problem` opening at `open_s` (`None`: the
/// problem's nominal `open_s`): [`FlightRun::new`] then
/// [`FlightRun::summary`].
pub fn summarise(problem: &Problem, open_s: Option<f64>) -> Result<FlightSummary, SummaryError> {
    FlightRun::new(problem, open_s)?.summary()
}
