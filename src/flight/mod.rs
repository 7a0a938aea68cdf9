//! The flight phase (project issue 9): from take-off (or bar release) to
//! touchdown, for the segmental [`Body`] of [`crate::body`].
//!
//! # Frame and signs
//!
//! The landing model's frame (docs/model.md §1): `x` forward (the
//! direction of travel), `y` up, floor (landing surface) at `y = 0`, angles
//! counter-clockwise positive, so a backward somersault has `H > 0` and a
//! forward somersault `H < 0`. The **trunk angle** `φ` is the angle of the
//! trunk's up direction (hip → shoulder) from the vertical, positive leaning
//! backward (trunk up vector `(−sin φ, cos φ)`); a body-frame vector `v`
//! (see [`crate::body`]) is `R(φ) v` in the world.
//!
//! The flight is in five parts: the shape schedule and its tabulated
//! orientation integrals (`schedule.rs`), the search for touchdown
//! (`touchdown.rs`), what a flight gives (`outcome.rs`: a touchdown or why
//! it is not a landing), and the trajectory, poses and first floor contact
//! (`trajectory.rs`); this file holds [`Flight`] itself, its construction
//! and its accessors.
//!
//! # Cost
//!
//! [`Flight::new`] (the two quadratures: 8 panels each for the examples)
//! costs about 0.25 ms; [`Flight::fly_unchecked`] about 2 µs and with its
//! landing ([`Flight::fly_and_land_unchecked`]) about 2.5 µs
//! (`cargo bench --bench flight`), so a Monte Carlo sample that flies costs
//! little more than one that does not.
//!
//! # Forward somersaults
//!
//! The flight depends on `sign(H)` only through the half-turn
//! definition; the mirror property (a forward problem equals the backward
//! problem of the mirror-image gymnast with toe and heel swapped, `vx`
//! negated and every angle and rate negated) is tested through
//! [`Flight::new_mirrored`].

#![warn(missing_docs)]

pub mod figure;
pub mod summary;

pub(crate) mod cheb;
mod error;
mod landing;
mod window;

mod outcome;
mod schedule;
mod touchdown;
mod trajectory;

pub use error::FlightError;
pub use landing::{
    fall_direction, Fall, FlightLanding, LandingOutcome, LandingSettings, RotationError, Verdict,
};
pub use window::{OpeningInterval, OpeningSearch, OpeningWindow, TrunkAngleSearch};

pub use outcome::{Arrival, NoLanding, NoLandingReason, TouchdownState};
pub use schedule::{smoothstep, smoothstep_rate, Phase, Takeoff, Technique};
pub use trajectory::{FlightState, FloorContact, TrajectorySample, FLOOR_SCAN_STEP_S};

use crate::body::Body;
use error::check;
use schedule::{hold_of, transition, Hold, Transition};

/// Default absolute tolerance of the transition quadrature (rad of `φ`).
pub const DEFAULT_QUADRATURE_TOL_RAD: f64 = 1e-12;

/// Tolerance of the touchdown time (s).
pub const TOUCHDOWN_TOL_S: f64 = 1e-12;

/// A body, a technique and gravity, with the shape transitions tabulated:
/// fly it with [`Flight::fly`] for any take-off and `open_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct Flight {
    body: Body,
    technique: Technique,
    gravity_m_s2: f64,
    mirrored: bool,
    tuck: Transition,
    opening: Transition,
    flight_hold: Hold,
    landing_hold: Hold,
    quadrature_tol_rad: f64,
}

impl Flight {
    /// Tabulates the flight of `body` with `technique` under gravity
    /// `gravity_m_s2`, quadrature to [`DEFAULT_QUADRATURE_TOL_RAD`].
    pub fn new(
        body: &Body,
        technique: &Technique,
        gravity_m_s2: f64,
    ) -> Result<Flight, FlightError> {
        Self::build(
            body,
            technique,
            gravity_m_s2,
            DEFAULT_QUADRATURE_TOL_RAD,
            false,
        )
    }

    /// As [`Flight::new`] with another quadrature tolerance (rad), in
    /// `[1e-14, 1e-3]`.
    pub fn with_tolerance(
        body: &Body,
        technique: &Technique,
        gravity_m_s2: f64,
        quadrature_tol_rad: f64,
    ) -> Result<Flight, FlightError> {
        check(
            "quadrature_tol_rad",
            quadrature_tol_rad,
            |x| (1e-14..=1e-3).contains(&x),
            "a tolerance in [1e-14, 1e-3] rad",
        )?;
        Self::build(body, technique, gravity_m_s2, quadrature_tol_rad, false)
    }

    /// The flight of the mirror image of `body` (`x → −x` in the body frame:
    /// it faces backward; `A(q)` changes sign). With `H`, `vx`, the trunk
    /// angle and the foot's toe and heel swapped, it flies and lands as the
    /// mirror image of the original (module docs, "Forward somersaults").
    pub fn new_mirrored(
        body: &Body,
        technique: &Technique,
        gravity_m_s2: f64,
    ) -> Result<Flight, FlightError> {
        Self::build(
            body,
            technique,
            gravity_m_s2,
            DEFAULT_QUADRATURE_TOL_RAD,
            true,
        )
    }

    fn build(
        body: &Body,
        technique: &Technique,
        gravity_m_s2: f64,
        tol: f64,
        mirrored: bool,
    ) -> Result<Flight, FlightError> {
        technique.validate()?;
        check(
            "gravity_m_s2",
            gravity_m_s2,
            |x| x > 0.0 && x <= 100.0,
            "a gravitational acceleration in (0, 100] m/s²",
        )?;
        let t = technique;
        Ok(Flight {
            body: body.clone(),
            technique: *t,
            gravity_m_s2,
            mirrored,
            tuck: transition(
                body,
                t.takeoff_shape,
                t.flight_shape,
                t.tuck_duration_s,
                mirrored,
                tol,
            ),
            opening: transition(
                body,
                t.flight_shape,
                t.landing_shape,
                t.opening_duration_s,
                mirrored,
                tol,
            ),
            flight_hold: hold_of(body, &t.flight_shape, mirrored),
            landing_hold: hold_of(body, &t.landing_shape, mirrored),
            quadrature_tol_rad: tol,
        })
    }

    /// The body.
    pub fn body(&self) -> &Body {
        &self.body
    }

    /// The technique.
    pub fn technique(&self) -> &Technique {
        &self.technique
    }

    /// Gravity (m/s²).
    pub fn gravity_m_s2(&self) -> f64 {
        self.gravity_m_s2
    }

    /// Whether this is the mirror-image gymnast.
    pub fn is_mirrored(&self) -> bool {
        self.mirrored
    }

    /// Whether both transition quadratures met the tolerance (false only if
    /// 256 panels did not suffice).
    pub fn quadrature_converged(&self) -> bool {
        self.tuck.table.converged && self.opening.table.converged
    }

    /// Chebyshev panels used by the tuck and the opening quadratures.
    pub fn quadrature_panels(&self) -> [usize; 2] {
        [self.tuck.table.panels(), self.opening.table.panels()]
    }

    /// The quadrature tolerance (rad).
    pub fn quadrature_tol_rad(&self) -> f64 {
        self.quadrature_tol_rad
    }

    /// `Icm` (kg m²) and `r` (m) of the landing shape.
    pub fn landing_inertia(&self) -> (f64, f64) {
        (self.landing_hold.icm_kg_m2, self.landing_hold.r_m)
    }

    /// Checks `open_s` against the schedule: the opening may not begin
    /// before the flight shape is reached, nor later than a problem file's
    /// `technique.open_s` may say (`limits::OPEN_S`).
    pub fn check_open_s(&self, open_s: f64) -> Result<(), FlightError> {
        let lo = self.technique.tuck_duration_s;
        let hi = crate::problem::limits::OPEN_S.hi;
        check(
            "technique.open_s",
            open_s,
            |x| x >= lo && x <= hi,
            format!("an opening time in [{lo}, {hi}] s after take-off (not before the tuck is complete at tuck_duration_s = {lo} s)"),
        )
    }

    /// The rotation the opening (flight → landing shape) adds beyond
    /// `H ∫ dt / I`, `−∫ A·dq / I` along its path (rad); likewise the tuck.
    /// These are the path terms (docs/model.md §11): `[tuck, opening]`.
    pub fn path_rotation_rad(&self) -> [f64; 2] {
        [-self.tuck.totals[1], -self.opening.totals[1]]
    }
}
