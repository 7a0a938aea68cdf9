//! A problem's flight (`[takeoff]` and `[technique]`, project issue 9): the
//! take-off, the shape schedule and the decision ranges the planner may
//! search (`open_s`, the touchdown point `s`, `H`), with the physical
//! uncertainty of each (`[uncertainty]` `takeoff_*` and `open_timing_s`).
//!
//! A problem with a flight always has a `[body]` (the flight needs the
//! segments) and its `[dismount]` is derived from the nominal flight
//! (docs/model.md §11), so `evaluate`, `window` and every older command read
//! it as before.

use serde::Serialize;

use super::{Problem, ProblemBody};
use crate::body::Shape;
use crate::flight::{Flight, FlightError, LandingSettings, Takeoff, Technique};

/// Standard deviations of the flight's inputs (`[uncertainty]`). The
/// defaults are assumptions, stated as such in README.md and
/// docs/model.md §11.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlightUncertainty {
    /// Take-off forward CM velocity (m/s), `takeoff_vx_m_s`.
    pub vx_m_s: f64,
    /// Take-off vertical CM velocity (m/s), `takeoff_vy_m_s`.
    pub vy_m_s: f64,
    /// Take-off angular momentum, relative (1 = 100 %),
    /// `angular_momentum_rel` (the same key as without a flight).
    pub angular_momentum_rel: f64,
    /// Take-off trunk angle (rad), `takeoff_trunk_angle_rad`.
    pub trunk_angle_rad: f64,
    /// Opening time (s), `open_timing_s`.
    pub open_s: f64,
}

/// Assumed defaults (README.md "Problem files", docs/model.md §11).
impl Default for FlightUncertainty {
    fn default() -> Self {
        FlightUncertainty {
            vx_m_s: 0.05,
            vy_m_s: 0.05,
            angular_momentum_rel: 0.02,
            trunk_angle_rad: 0.02,
            open_s: 0.01,
        }
    }
}

impl FlightUncertainty {
    /// The standard deviations in a fixed order (vx, vy, H, trunk angle,
    /// opening time).
    pub fn sigmas(&self) -> [f64; 5] {
        [
            self.vx_m_s,
            self.vy_m_s,
            self.angular_momentum_rel,
            self.trunk_angle_rad,
            self.open_s,
        ]
    }
}

/// The landing shape of a flight.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LandingShape {
    /// `technique.landing_shape = "NAME"`: one of `[body.shapes]`.
    Named(String),
    /// No `landing_shape`: the point `s` of the touchdown line
    /// (`strategy.touchdown_shapes`), `technique.landing_s` (a number, or
    /// `[lo, hi]` for the planner; default `[0, 1]`).
    Line {
        /// Nominal `s` (the number given, or the range's midpoint).
        s: f64,
        /// `[lo, hi]` when the planner may choose `s`.
        s_range: Option<[f64; 2]>,
    },
}

/// A validated `[takeoff]` + `[technique]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProblemFlight {
    /// The take-off; its angular momentum is the nominal one (the midpoint
    /// when a range is given).
    pub takeoff: Takeoff,
    /// `[lo, hi]` (kg m²/s, same sign) when `angular_momentum_kg_m2_s` is a
    /// range for the planner to choose.
    pub angular_momentum_range_kg_m2_s: Option<[f64; 2]>,
    /// `takeoff.shape`, a `[body.shapes]` name.
    pub takeoff_shape: String,
    /// `technique.flight_shape`, a `[body.shapes]` name.
    pub flight_shape: String,
    /// `technique.tuck_duration_s` (s).
    pub tuck_duration_s: f64,
    /// `technique.opening_duration_s` (s).
    pub opening_duration_s: f64,
    /// The landing shape.
    pub landing: LandingShape,
    /// Nominal opening time after take-off (s): the number given, or the
    /// range's midpoint.
    pub open_s: f64,
    /// `[lo, hi]` (s) when `open_s` is a range for the planner to choose.
    pub open_range_s: Option<[f64; 2]>,
    /// Standard deviations of the flight's inputs.
    pub uncertainty: FlightUncertainty,
}

impl ProblemFlight {
    /// The technique with the landing shape at `s` on the touchdown line
    /// (ignored for a named landing shape; `None` means the nominal `s`).
    /// `None` if a shape name is not in `body` (a validated problem always
    /// has them).
    pub fn technique(&self, body: &ProblemBody, s: Option<f64>) -> Option<Technique> {
        let named = |name: &str| -> Option<Shape> {
            body.shapes.iter().find(|n| n.name == name).map(|n| n.shape)
        };
        let landing_shape = match &self.landing {
            LandingShape::Named(name) => named(name)?,
            LandingShape::Line { s: nominal, .. } => body.shape_at(s.unwrap_or(*nominal)),
        };
        Some(Technique {
            takeoff_shape: named(&self.takeoff_shape)?,
            flight_shape: named(&self.flight_shape)?,
            tuck_duration_s: self.tuck_duration_s,
            landing_shape,
            opening_duration_s: self.opening_duration_s,
        })
    }

    /// `[lo, hi]` of `s` the planner searches: the range, or the nominal
    /// point twice; `None` for a named landing shape.
    pub fn s_range(&self) -> Option<[f64; 2]> {
        match &self.landing {
            LandingShape::Named(_) => None,
            LandingShape::Line { s, s_range } => Some(s_range.unwrap_or([*s, *s])),
        }
    }

    /// `[lo, hi]` of `open_s` the planner searches.
    pub fn open_range(&self) -> [f64; 2] {
        self.open_range_s.unwrap_or([self.open_s, self.open_s])
    }

    /// `[lo, hi]` of `H` the planner searches.
    pub fn angular_momentum_range(&self) -> [f64; 2] {
        let h = self.takeoff.angular_momentum_kg_m2_s;
        self.angular_momentum_range_kg_m2_s.unwrap_or([h, h])
    }
}

impl Problem {
    /// The foot, impact duration and balance rule of the landing after a
    /// flight (`[body]` toe/heel and `[model]`).
    pub fn landing_settings(&self) -> LandingSettings {
        LandingSettings {
            toe_m: self.gymnast.toe_m,
            heel_m: self.gymnast.heel_m,
            impact_duration_s: self.model.impact_duration_s,
            rule: self.model.balance_rule,
        }
    }

    /// The tabulated flight with the landing shape at `s` (`None`: the
    /// nominal `s`); `None` if the problem has no flight.
    pub fn flight_at(&self, s: Option<f64>) -> Option<Result<Flight, FlightError>> {
        let f = self.flight.as_ref()?;
        let body = self.body.as_ref()?;
        let technique = f.technique(body, s)?;
        Some(Flight::new(&body.body, &technique, self.model.gravity_m_s2))
    }
}
