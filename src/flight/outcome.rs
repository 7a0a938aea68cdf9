//! What a flight gives: a touchdown the landing model can take, or why
//! it is not a landing (docs/model.md §11.4, §11.5).

use serde::Serialize;

use super::Phase;

/// Why a flight does not end in a landing the landing model can take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NoLandingReason {
    /// The ankle was at or below its standing height when the last
    /// half-turn began: at least half a turn short.
    FloorBeforeLastHalfTurn,
    /// Touchdown before the opening began (still in the tuck or the flight
    /// shape).
    BeforeOpening,
    /// Touchdown during the opening.
    StillOpening,
    /// `|θ0| > π/2`, short of the upright (`sign(H)·θ0 < −π/2`).
    UnderRotated,
    /// `|θ0| > π/2`, past the upright (`sign(H)·θ0 > π/2`).
    OverRotated,
    /// No touchdown found (a numerical failure; not met in the tests).
    NoTouchdown,
    /// A touchdown whose impact equations have no physical root (the
    /// landing model cannot take it; not met on validated problems).
    ImpactUnsolved,
}

impl NoLandingReason {
    /// Short snake_case label (the JSON value).
    pub fn as_str(self) -> &'static str {
        match self {
            NoLandingReason::FloorBeforeLastHalfTurn => "floor_before_last_half_turn",
            NoLandingReason::BeforeOpening => "before_opening",
            NoLandingReason::StillOpening => "still_opening",
            NoLandingReason::UnderRotated => "under_rotated",
            NoLandingReason::OverRotated => "over_rotated",
            NoLandingReason::NoTouchdown => "no_touchdown",
            NoLandingReason::ImpactUnsolved => "impact_unsolved",
        }
    }
}

/// A flight that is not a landing: why, when, and how the body was leaning.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NoLanding {
    /// Why.
    pub reason: NoLandingReason,
    /// When the ankle came down (or the last half-turn began, for
    /// [`NoLandingReason::FloorBeforeLastHalfTurn`]) (s after take-off).
    pub time_s: f64,
    /// Ankle→CM lean then, in the current shape, counted from the upright
    /// of the last turn (rad, the sense of `θ0`).
    pub lean_rad: f64,
    /// The phase of the schedule then.
    pub phase: Phase,
}

/// The touchdown state: the landing model's input (docs/model.md, subscript 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TouchdownState {
    /// Touchdown time after take-off (s).
    pub time_s: f64,
    /// Ankle→CM line from the vertical (rad), positive leaning backward; CM
    /// at `(−r sin θ0, r cos θ0)` from the ankle.
    pub theta0_rad: f64,
    /// `ω0 = H / I_land` (rad/s).
    pub omega0_rad_s: f64,
    /// `Icm` of the landing shape (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle → CM distance of the landing shape (m).
    pub r_m: f64,
    /// CM velocity forward (m/s), `= vx` at take-off.
    pub vx0_m_s: f64,
    /// CM velocity up (m/s), `vy − g t`.
    pub vy0_m_s: f64,
    /// Trunk rotation from take-off to touchdown, `φ(t) − φ(0)` (rad).
    pub rotation_rad: f64,
    /// CM position at touchdown `[x, y]` (m; `x` from the take-off CM).
    pub cm_m: [f64; 2],
}

/// How a flight arrives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Arrival {
    /// A touchdown the landing model can take.
    Touchdown(TouchdownState),
    /// Not a landing, with its reason.
    NoLanding(NoLanding),
}

impl Arrival {
    /// The touchdown state, if a landing.
    pub fn touchdown(&self) -> Option<&TouchdownState> {
        match self {
            Arrival::Touchdown(t) => Some(t),
            Arrival::NoLanding(_) => None,
        }
    }
}
