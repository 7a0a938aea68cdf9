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
//! # Shape schedule
//!
//! Three shapes and two transitions: the take-off shape at `t = 0`, moving
//! to the flight shape over `tuck_duration_s`; held until `open_s` (s after
//! take-off); moving to the landing shape over `opening_duration_s`; held
//! to touchdown. Each transition moves every joint angle along the quintic
//! smoothstep `q = q_a + (q_b − q_a) S(σ)`, `S(σ) = 10σ³ − 15σ⁴ + 6σ⁵`,
//! `σ = (t − t_a)/T` — C² in time, zero joint velocity and acceleration at
//! both ends, `q̇ = (q_b − q_a) S'(σ)/T` analytic ([`smoothstep`],
//! [`smoothstep_rate`]). A zero duration is an instantaneous shape change.
//!
//! # Orientation
//!
//! With the joint angles prescribed, the angular momentum about the CM is
//! `H = I(q) φ̇ + A(q)·q̇` ([`Body::momentum_coefficients`]), so
//! `φ̇ = (H − A(q)·q̇)/I(q)`. On a held shape `φ` is exactly linear, slope
//! `H/I`, and is computed so. Across a transition, in `σ`,
//!
//! ```text
//! φ(σ) = φ_a + H ∫₀^σ T / I dσ − ∫₀^σ (A·(q_b − q_a)) S'(σ) / I dσ
//! ```
//!
//! Both integrals depend only on the two shapes and `T` — not on `H`, the
//! take-off velocities or `open_s` — and are tabulated once per [`Flight`]
//! as piecewise Chebyshev series (Clenshaw–Curtis, degree 16 per panel,
//! panels doubled until the estimated error is within
//! [`DEFAULT_QUADRATURE_TOL_RAD`] = 1e-12 rad), with the ankle's body-frame
//! offset from the CM alongside; one flight then costs no body evaluation at
//! all. The second integral is the path property (docs/model.md §11): the rotation a
//! shape change adds depends on its path in shape space, not on its timing.
//!
//! # CM and touchdown
//!
//! The CM is ballistic: `x = vx t`, `y = y0 + vy t − g t²/2`. The ankle
//! joint centre is at `CM + R(φ)(ankle − CM)_body`; **touchdown** is the first
//! time, in the last half-turn, that it comes down to its standing height
//! above the floor ([`Body::ankle_height_m`]). "The last half-turn" is
//! defined by the trunk angle: it begins when `φ` first reaches
//! `sign(H)·(2πn − π)` — the trunk head-down for the last time before the
//! `n = somersaults` turns bring it upright (`φ = sign(H)·2πn`). This reads
//! the same for backward (`H > 0`, `φ` growing) and forward (`H < 0`, `φ`
//! falling) somersaults; it excludes the take-off itself, where the ankle
//! starts at the floor. If the ankle is already at or below its standing
//! height when that half-turn begins, the body has hit the floor at least
//! half a turn short ([`NoLandingReason::FloorBeforeLastHalfTurn`]). (Where
//! that moment falls inside a transition it is found by Brent's method on
//! `φ(σ)`, taking `φ` as monotone there, as it is unless the shape change
//! outruns `H`.) The
//! touchdown time is found to 1e-12 s: on a held shape by steps that cannot
//! pass a root (`|f''| ≤ g + r ω²` bounds the ankle height `f` from below
//! by a parabola) ending in Brent's method on a sign change; in a transition
//! on a 32-point grid of `σ` with Brent's method on the first sign change
//! (a dip below the floor and back within one grid step, about 5 ms, is not
//! seen there), unless the CM is too high for the ankle to reach the floor
//! anywhere in the transition (the usual case), which is then skipped.
//!
//! # Cost
//!
//! [`Flight::new`] (the two quadratures: 8 panels each for the examples)
//! costs about 0.25 ms; [`Flight::fly_unchecked`] about 2 µs and with its
//! landing ([`Flight::fly_and_land_unchecked`]) about 2.5 µs
//! (`cargo bench --bench flight`), so a Monte Carlo sample that flies costs
//! little more than one that does not.
//!
//! The touchdown lean is `θ0 = φ + ψ_land − sign(H)·2πn`, where `ψ_land` is
//! the landing shape's body-frame angle of the ankle→CM line from the trunk
//! axis: the landing model's `θ0` (CM at `(−r sin θ0, r cos θ0)` from the
//! ankle), counted from the upright of the last turn, not wrapped. A
//! touchdown before the body is rigid in its landing shape, or with
//! `|θ0| > π/2`, is not a landing ([`NoLandingReason`]). The reason is the
//! ankle's; where such a flight first meets the floor with any part of the
//! stick figure (its head, say) is [`Flight::floor_contact`], and its
//! trajectory ends there ([`Flight::end_s`]).
//!
//! # Forward somersaults
//!
//! Everything above depends on `sign(H)` only through the half-turn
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

pub use error::FlightError;
pub use landing::{
    fall_direction, Fall, FlightLanding, LandingOutcome, LandingSettings, RotationError, Verdict,
};
pub use window::{OpeningInterval, OpeningSearch, OpeningWindow, TrunkAngleSearch};

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::body::{Body, Pose, Shape};
use cheb::{Kind, Table};
use error::check;

/// Default absolute tolerance of the transition quadrature (rad of `φ`).
pub const DEFAULT_QUADRATURE_TOL_RAD: f64 = 1e-12;

/// Tolerance of the touchdown time (s).
pub const TOUCHDOWN_TOL_S: f64 = 1e-12;

/// Grid of `σ` on which a transition is searched for the gate and for a
/// touchdown (sign changes), per transition.
const TRANSITION_GRID: usize = 32;

/// Safe steps allowed on one held shape before giving up (never reached in
/// the tests: a few to a few dozen are used).
const MAX_SAFE_STEPS: usize = 10_000;

/// The quintic smoothstep `S(σ) = 10σ³ − 15σ⁴ + 6σ⁵` on `[0, 1]` (clamped):
/// `S(0) = 0`, `S(1) = 1`, `S' = S'' = 0` at both ends.
pub fn smoothstep(sigma: f64) -> f64 {
    let s = sigma.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

/// `dS/dσ = 30σ²(1 − σ)²` (zero outside `[0, 1]`).
pub fn smoothstep_rate(sigma: f64) -> f64 {
    if !(0.0..=1.0).contains(&sigma) {
        return 0.0;
    }
    let u = sigma * (1.0 - sigma);
    30.0 * u * u
}

/// The take-off (or bar release) state: the problem file's `[takeoff]`
/// numbers (its `shape` is [`Technique::takeoff_shape`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Takeoff {
    /// CM height above the landing surface at take-off (m).
    pub cm_height_m: f64,
    /// CM velocity, forward positive (m/s).
    pub vx_m_s: f64,
    /// CM velocity, up positive (m/s).
    pub vy_m_s: f64,
    /// Angular momentum about the CM (kg m²/s): positive backward, negative
    /// a forward somersault.
    pub angular_momentum_kg_m2_s: f64,
    /// Trunk angle from the vertical at take-off (rad), positive leaning
    /// backward (the landing model's sign).
    pub trunk_angle_rad: f64,
    /// Full turns before the landing half-turn (see the module docs), ≥ 1.
    pub somersaults: u32,
}

impl Takeoff {
    /// Checks every number; the error names the `takeoff.*` key.
    pub fn validate(&self) -> Result<(), FlightError> {
        check(
            "takeoff.cm_height_m",
            self.cm_height_m,
            |x| x > 0.0 && x <= 20.0,
            "a CM height in (0, 20] m above the landing surface",
        )?;
        check(
            "takeoff.vx_m_s",
            self.vx_m_s,
            |x| x.abs() <= 20.0,
            "a velocity in [-20, 20] m/s",
        )?;
        check(
            "takeoff.vy_m_s",
            self.vy_m_s,
            |x| x.abs() <= 20.0,
            "a velocity in [-20, 20] m/s",
        )?;
        check(
            "takeoff.angular_momentum_kg_m2_s",
            self.angular_momentum_kg_m2_s,
            |x| x != 0.0 && x.abs() <= 1000.0,
            "a non-zero angular momentum in [-1000, 1000] kg m²/s (negative = forward somersault)",
        )?;
        check(
            "takeoff.trunk_angle_rad",
            self.trunk_angle_rad,
            |x| x.abs() < PI,
            "a trunk angle in (-π, π) rad",
        )?;
        check(
            "takeoff.somersaults",
            f64::from(self.somersaults),
            |x| (1.0..=10.0).contains(&x),
            "a whole number of somersaults from 1 to 10",
        )
    }

    /// `sign(H)`: +1 backward, −1 forward.
    pub fn direction(&self) -> f64 {
        self.angular_momentum_kg_m2_s.signum()
    }
}

/// The shapes and durations of the flight: `[takeoff] shape` and the
/// problem file's `[technique]` (without `open_s`, which is an argument of
/// every flight so that windows and plans can vary it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Technique {
    /// Shape at take-off.
    pub takeoff_shape: Shape,
    /// Shape held in the air (tuck, pike, layout).
    pub flight_shape: Shape,
    /// Time from take-off to reaching the flight shape (s), ≥ 0.
    pub tuck_duration_s: f64,
    /// Shape at touchdown.
    pub landing_shape: Shape,
    /// Time from `open_s` to reaching the landing shape (s), ≥ 0.
    pub opening_duration_s: f64,
}

impl Technique {
    /// Checks the shapes (joint ranges) and the durations.
    pub fn validate(&self) -> Result<(), FlightError> {
        self.takeoff_shape.validate("takeoff.shape")?;
        self.flight_shape.validate("technique.flight_shape")?;
        self.landing_shape.validate("technique.landing_shape")?;
        check(
            "technique.tuck_duration_s",
            self.tuck_duration_s,
            |x| (0.0..=2.0).contains(&x),
            "a duration in [0, 2] s",
        )?;
        check(
            "technique.opening_duration_s",
            self.opening_duration_s,
            |x| (0.0..=2.0).contains(&x),
            "a duration in [0, 2] s",
        )
    }
}

/// A held shape's constants (body frame, mirrored if the flight is).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hold {
    icm_kg_m2: f64,
    r_m: f64,
    /// Angle of the ankle→CM line from the trunk axis, the sense of `θ`.
    psi_rad: f64,
    /// Ankle − CM, body frame (m).
    ankle_from_cm_m: [f64; 2],
}

/// A transition: two shapes, a duration and its tabulated integrals.
#[derive(Debug, Clone, PartialEq)]
struct Transition {
    from: Shape,
    to: Shape,
    duration_s: f64,
    moving: bool,
    /// Upper bound on the ankle's distance from the CM during the
    /// transition (m): the largest tabulated distance on a 513-point grid
    /// plus 5 cm (the distance moves < 1 cm between grid points).
    reach_m: f64,
    /// Quantities of σ: 0 `∫T/I`, 1 `∫(A·Δq)S'/I`, 2–3 ankle − CM (x, y).
    table: Table<4>,
    /// The two integrals over the whole transition.
    totals: [f64; 2],
}

/// The pieces of the schedule, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Take-off shape → flight shape.
    Tuck,
    /// Flight shape held until `open_s`.
    Hold,
    /// Flight shape → landing shape.
    Opening,
    /// Landing shape held.
    Landing,
}

/// Scan step of [`Flight::floor_contact`] (s): a tenth of the 50 ms or so
/// a point coming down at 5 m/s takes to pass 0.25 m.
pub const FLOOR_SCAN_STEP_S: f64 = 0.005;

/// Where and when a flight that is not a landing first met the floor
/// ([`Flight::floor_contact`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FloorContact {
    /// When (s after take-off).
    pub time_s: f64,
    /// The stick figure's point that touched: `toe`, `heel`, `ankle`,
    /// `knee`, `hip`, `shoulder`, `elbow`, `hand` or `head top`.
    pub point: &'static str,
}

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

/// The state of the flight at one instant (world frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlightState {
    /// Time after take-off (s).
    pub time_s: f64,
    /// CM `[x, y]` (m).
    pub cm_m: [f64; 2],
    /// Trunk angle `φ` (rad), unwrapped.
    pub trunk_angle_rad: f64,
    /// Trunk angular velocity `φ̇ = (H − A·q̇)/I` (rad/s).
    pub trunk_rate_rad_s: f64,
    /// The shape.
    pub shape: Shape,
    /// Joint rates `[hip, knee, shoulder]` (rad/s).
    pub joint_rates_rad_s: [f64; 3],
    /// `Icm` of the shape (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle joint centre `[x, y]` (m).
    pub ankle_m: [f64; 2],
    /// The phase.
    pub phase: Phase,
}

/// One row of the trajectory CSV: `t, CM x/y, φ, three joint angles, I, φ̇`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrajectorySample {
    /// Time after take-off (s).
    pub time_s: f64,
    /// CM forward (m).
    pub cm_x_m: f64,
    /// CM height above the floor (m).
    pub cm_y_m: f64,
    /// Trunk angle (rad), unwrapped.
    pub trunk_angle_rad: f64,
    /// Hip flexion (rad).
    pub hip_flexion_rad: f64,
    /// Knee flexion (rad).
    pub knee_flexion_rad: f64,
    /// Shoulder flexion (rad).
    pub shoulder_flexion_rad: f64,
    /// `Icm` (kg m²).
    pub icm_kg_m2: f64,
    /// Trunk angular velocity (rad/s).
    pub trunk_rate_rad_s: f64,
}

impl TrajectorySample {
    /// The CSV header, in field order.
    pub const CSV_HEADER: &'static str = "time_s,cm_x_m,cm_y_m,trunk_angle_rad,hip_flexion_rad,knee_flexion_rad,shoulder_flexion_rad,icm_kg_m2,trunk_rate_rad_s";
}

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

/// One flight's schedule and orientation at the piece boundaries.
#[derive(Debug, Clone, Copy)]
struct Course {
    h: f64,
    dir: f64,
    vx: f64,
    vy: f64,
    y0: f64,
    n: f64,
    /// Start times of tuck, hold, opening, landing.
    t: [f64; 4],
    /// `φ` at those times.
    phi: [f64; 4],
}

fn hold_of(body: &Body, shape: &Shape, mirrored: bool) -> Hold {
    let s = body.evaluate(shape);
    let mut d = [s.ankle_m[0] - s.cm_m[0], s.ankle_m[1] - s.cm_m[1]];
    if mirrored {
        d[0] = -d[0];
    }
    Hold {
        icm_kg_m2: s.icm_kg_m2,
        r_m: d[0].hypot(d[1]),
        psi_rad: d[0].atan2(-d[1]),
        ankle_from_cm_m: d,
    }
}

fn transition(
    body: &Body,
    from: Shape,
    to: Shape,
    duration_s: f64,
    mirrored: bool,
    tol: f64,
) -> Transition {
    let a = from.angles_rad();
    let b = to.angles_rad();
    let dq = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let sign = if mirrored { -1.0 } else { 1.0 };
    let table = Table::build(
        |sigma| {
            let s = smoothstep(sigma);
            let q = Shape::new(a[0] + dq[0] * s, a[1] + dq[1] * s, a[2] + dq[2] * s);
            let e = body.evaluate(&q);
            let am = body.momentum_coefficients(&q);
            let adq = sign * (am[0] * dq[0] + am[1] * dq[1] + am[2] * dq[2]);
            [
                duration_s / e.icm_kg_m2,
                adq * smoothstep_rate(sigma) / e.icm_kg_m2,
                sign * (e.ankle_m[0] - e.cm_m[0]),
                e.ankle_m[1] - e.cm_m[1],
            ]
        },
        [Kind::Integral, Kind::Integral, Kind::Value, Kind::Value],
        tol,
    );
    Transition {
        from,
        to,
        duration_s,
        moving: dq != [0.0; 3],
        reach_m: table.max_norm(2, 3) + 0.05,
        totals: [table.at(0, 1.0), table.at(1, 1.0)],
        table,
    }
}

/// The shape at fraction `sigma` of a transition.
fn shape_between(from: &Shape, to: &Shape, sigma: f64) -> Shape {
    let a = from.angles_rad();
    let b = to.angles_rad();
    let s = smoothstep(sigma);
    Shape::new(
        a[0] + (b[0] - a[0]) * s,
        a[1] + (b[1] - a[1]) * s,
        a[2] + (b[2] - a[2]) * s,
    )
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

    fn course(&self, takeoff: &Takeoff, open_s: f64) -> Course {
        let h = takeoff.angular_momentum_kg_m2_s;
        let t1 = self.technique.tuck_duration_s;
        let t2 = open_s;
        let t3 = open_s + self.technique.opening_duration_s;
        let phi0 = takeoff.trunk_angle_rad;
        let phi1 = phi0 + h * self.tuck.totals[0] - self.tuck.totals[1];
        let phi2 = phi1 + h * (t2 - t1) / self.flight_hold.icm_kg_m2;
        let phi3 = phi2 + h * self.opening.totals[0] - self.opening.totals[1];
        Course {
            h,
            dir: h.signum(),
            vx: takeoff.vx_m_s,
            vy: takeoff.vy_m_s,
            y0: takeoff.cm_height_m,
            n: f64::from(takeoff.somersaults),
            t: [0.0, t1, t2, t3],
            phi: [phi0, phi1, phi2, phi3],
        }
    }

    fn transition_of(&self, piece: usize) -> &Transition {
        if piece == 0 {
            &self.tuck
        } else {
            &self.opening
        }
    }

    fn hold_of(&self, piece: usize) -> &Hold {
        if piece == 1 {
            &self.flight_hold
        } else {
            &self.landing_hold
        }
    }

    fn cm_y(&self, c: &Course, t: f64) -> f64 {
        c.y0 + c.vy * t - 0.5 * self.gravity_m_s2 * t * t
    }

    /// `φ` at `σ` of transition `piece` (0 or 2).
    fn phi_in_transition(&self, c: &Course, piece: usize, sigma: f64) -> f64 {
        let [p, q, _, _] = self.transition_of(piece).table.all(sigma);
        c.phi[piece] + c.h * p - q
    }

    /// Ankle height above its standing height at `σ` of transition `piece`.
    fn ankle_gap_in_transition(&self, c: &Course, piece: usize, sigma: f64) -> f64 {
        let tr = self.transition_of(piece);
        let [p, q, dx, dy] = tr.table.all(sigma);
        let phi = c.phi[piece] + c.h * p - q;
        let t = c.t[piece] + tr.duration_s * sigma;
        let (s, co) = phi.sin_cos();
        self.cm_y(c, t) + s * dx + co * dy - self.body.ankle_height_m()
    }

    /// Ankle gap and its time derivative on held piece `piece` (1 or 3).
    fn ankle_gap_in_hold(&self, c: &Course, piece: usize, t: f64) -> (f64, f64) {
        let hold = self.hold_of(piece);
        let w = c.h / hold.icm_kg_m2;
        let big_theta = c.phi[piece] + w * (t - c.t[piece]) + hold.psi_rad;
        let (s, co) = big_theta.sin_cos();
        let g = self.gravity_m_s2;
        (
            self.cm_y(c, t) - hold.r_m * co - self.body.ankle_height_m(),
            c.vy - g * t + hold.r_m * w * s,
        )
    }

    fn piece_end(&self, c: &Course, piece: usize) -> f64 {
        if piece == 3 {
            f64::INFINITY
        } else {
            c.t[piece + 1]
        }
    }

    /// Piece containing `t` (the later piece at a boundary, skipping empty
    /// pieces).
    fn piece_at(&self, c: &Course, t: f64) -> usize {
        (0..4).rev().find(|&p| t >= c.t[p]).unwrap_or(0)
    }

    fn phi_at(&self, c: &Course, t: f64) -> f64 {
        let p = self.piece_at(c, t);
        match p {
            0 | 2 => {
                let d = self.transition_of(p).duration_s;
                let sigma = if d > 0.0 { (t - c.t[p]) / d } else { 1.0 };
                self.phi_in_transition(c, p, sigma)
            }
            _ => c.phi[p] + c.h * (t - c.t[p]) / self.hold_of(p).icm_kg_m2,
        }
    }

    /// The time the last half-turn begins: `φ` first reaches
    /// `sign(H)(2πn − π)`; with the piece it lies in.
    fn gate(&self, c: &Course) -> (f64, usize) {
        let target = c.dir * (TAU * c.n - PI);
        let past = |phi: f64| c.dir * (phi - target) >= 0.0;
        for piece in 0..4 {
            match piece {
                0 | 2 => {
                    let tr = self.transition_of(piece);
                    // φ is taken as monotone across a transition's end
                    // points (it is unless the shape change outruns H).
                    if !past(self.phi_in_transition(c, piece, 1.0)) {
                        continue;
                    }
                    if past(self.phi_in_transition(c, piece, 0.0)) {
                        return (c.t[piece], piece);
                    }
                    // The gate only starts the touchdown search: 1e-10 of
                    // the transition is ample.
                    let f = |s: f64| c.dir * (self.phi_in_transition(c, piece, s) - target);
                    let s = crate::roots::brent(f, 0.0, 1.0, 1e-10).unwrap_or(1.0);
                    return (c.t[piece] + tr.duration_s * s, piece);
                }
                _ => {
                    let end = self.piece_end(c, piece);
                    let w = c.h / self.hold_of(piece).icm_kg_m2;
                    let t = c.t[piece] + (target - c.phi[piece]) / w;
                    if t <= end {
                        return (t.max(c.t[piece]), piece);
                    }
                }
            }
        }
        (c.t[3], 3)
    }

    /// First time in `[from, end)` of held `piece` that the ankle gap comes
    /// down to 0, given it is positive at `from`.
    fn touchdown_in_hold(&self, c: &Course, piece: usize, from: f64) -> Option<f64> {
        let end = self.piece_end(c, piece);
        let hold = self.hold_of(piece);
        let w = c.h / hold.icm_kg_m2;
        let bound = self.gravity_m_s2 + hold.r_m * w * w;
        let gap = |t: f64| self.ankle_gap_in_hold(c, piece, t).0;
        let mut t = from;
        for _ in 0..MAX_SAFE_STEPS {
            let (f, df) = self.ankle_gap_in_hold(c, piece, t);
            if f <= 0.0 {
                return Some(t);
            }
            // Largest step over which f + f'τ − Mτ²/2 stays positive.
            let step = (df + (df * df + 2.0 * bound * f).sqrt()) / bound;
            if df < 0.0 {
                // Near a crossing: try to bracket it just past the Newton step.
                let probe = t + 2.0 * f / -df;
                // f' moves by at most M·τ over τ: with |f'| > 2Mτ it keeps its
                // sign, so f has one root in (t, probe].
                if probe - t < 1e-3
                    && -df > 2.0 * bound * (probe - t)
                    && probe < end
                    && gap(probe) <= 0.0
                {
                    return crate::roots::brent(gap, t, probe, 0.5 * TOUCHDOWN_TOL_S)
                        .or(Some(probe));
                }
            }
            let next = t + step.max(1e-15);
            if next >= end {
                return if gap(end) <= 0.0 {
                    crate::roots::brent(gap, t, end, 0.5 * TOUCHDOWN_TOL_S).or(Some(end))
                } else {
                    None
                };
            }
            t = next;
        }
        None
    }

    /// First `σ ≥ from_sigma` in transition `piece` where the ankle gap comes
    /// down to 0 (grid + Brent), given it is positive at `from_sigma`.
    fn touchdown_in_transition(&self, c: &Course, piece: usize, from_sigma: f64) -> Option<f64> {
        let f = |s: f64| self.ankle_gap_in_transition(c, piece, s);
        let tr = self.transition_of(piece);
        let mut prev = from_sigma;
        let first =
            ((from_sigma * TRANSITION_GRID as f64).floor() as usize + 1).min(TRANSITION_GRID);
        for j in first..=TRANSITION_GRID {
            let sigma = j as f64 / TRANSITION_GRID as f64;
            if f(sigma) <= 0.0 {
                let tol = if tr.duration_s > 0.0 {
                    0.5 * TOUCHDOWN_TOL_S / tr.duration_s
                } else {
                    1e-12
                };
                let s = crate::roots::brent(f, prev, sigma, tol).unwrap_or(sigma);
                return Some(s);
            }
            prev = sigma;
        }
        None
    }

    /// Whether the body is rigid in its landing shape during `piece`.
    fn rigid_landing(&self, piece: usize) -> bool {
        let t = &self.technique;
        match piece {
            3 => true,
            2 => !self.opening.moving,
            1 => !self.opening.moving && t.flight_shape == t.landing_shape,
            _ => !self.opening.moving && !self.tuck.moving && t.takeoff_shape == t.landing_shape,
        }
    }

    fn phase(piece: usize) -> Phase {
        [Phase::Tuck, Phase::Hold, Phase::Opening, Phase::Landing][piece.min(3)]
    }

    /// Flies `takeoff` with the opening at `open_s` to touchdown.
    ///
    /// Errors only for invalid input ([`Takeoff::validate`],
    /// [`Flight::check_open_s`]); every valid flight gives an [`Arrival`].
    pub fn fly(&self, takeoff: &Takeoff, open_s: f64) -> Result<Arrival, FlightError> {
        takeoff.validate()?;
        self.check_open_s(open_s)?;
        Ok(self.fly_unchecked(takeoff, open_s))
    }

    /// [`Flight::fly`] without the input checks (the Monte Carlo hot path:
    /// check the nominal input once, keep the samples in range).
    pub fn fly_unchecked(&self, takeoff: &Takeoff, open_s: f64) -> Arrival {
        let c = self.course(takeoff, open_s.max(self.technique.tuck_duration_s));
        let (t_gate, gate_piece) = self.gate(&c);
        let lean_at = |t: f64, piece: usize| self.lean_at(&c, t, piece);
        let no = |reason, time_s: f64, piece: usize| {
            Arrival::NoLanding(NoLanding {
                reason,
                time_s,
                lean_rad: lean_at(time_s, piece),
                phase: Self::phase(piece),
            })
        };
        // Gap at the gate.
        let gap0 = match gate_piece {
            0 | 2 => {
                let d = self.transition_of(gate_piece).duration_s;
                let sigma = if d > 0.0 {
                    (t_gate - c.t[gate_piece]) / d
                } else {
                    1.0
                };
                self.ankle_gap_in_transition(&c, gate_piece, sigma)
            }
            p => self.ankle_gap_in_hold(&c, p, t_gate).0,
        };
        if gap0 <= 0.0 {
            return no(NoLandingReason::FloorBeforeLastHalfTurn, t_gate, gate_piece);
        }
        let mut found = None;
        for piece in gate_piece..4 {
            let start = t_gate.max(c.t[piece]);
            let hit = match piece {
                0 | 2 => {
                    let tr = self.transition_of(piece);
                    if tr.duration_s == 0.0 && !tr.moving {
                        continue;
                    }
                    // The CM parabola is concave: its lowest point over the
                    // transition is at an end. Out of reach of the floor
                    // there, the ankle cannot touch down in it.
                    let low = self
                        .cm_y(&c, start)
                        .min(self.cm_y(&c, c.t[piece] + tr.duration_s));
                    if low - tr.reach_m > self.body.ankle_height_m() {
                        continue;
                    }
                    let from = if piece == gate_piece && tr.duration_s > 0.0 {
                        (t_gate - c.t[piece]) / tr.duration_s
                    } else {
                        0.0
                    };
                    self.touchdown_in_transition(&c, piece, from)
                        .map(|s| c.t[piece] + tr.duration_s * s)
                }
                _ => {
                    if self.piece_end(&c, piece) <= start {
                        continue;
                    }
                    self.touchdown_in_hold(&c, piece, start)
                }
            };
            if let Some(t) = hit {
                found = Some((t, piece));
                break;
            }
        }
        let Some((t, piece)) = found else {
            return no(NoLandingReason::NoTouchdown, t_gate, gate_piece);
        };
        if !self.rigid_landing(piece) {
            let reason = if piece == 2 {
                NoLandingReason::StillOpening
            } else {
                NoLandingReason::BeforeOpening
            };
            return no(reason, t, piece);
        }
        let hold = &self.landing_hold;
        let phi = self.phi_at_piece(&c, t, piece);
        let theta0 = phi + hold.psi_rad - c.dir * TAU * c.n;
        if theta0.abs() > 0.5 * PI {
            let reason = if c.dir * theta0 < 0.0 {
                NoLandingReason::UnderRotated
            } else {
                NoLandingReason::OverRotated
            };
            return no(reason, t, piece);
        }
        Arrival::Touchdown(TouchdownState {
            time_s: t,
            theta0_rad: theta0,
            omega0_rad_s: c.h / hold.icm_kg_m2,
            icm_kg_m2: hold.icm_kg_m2,
            r_m: hold.r_m,
            vx0_m_s: c.vx,
            vy0_m_s: c.vy - self.gravity_m_s2 * t,
            rotation_rad: phi - c.phi[0],
            cm_m: [c.vx * t, self.cm_y(&c, t)],
        })
    }

    /// `φ` at `t`, known to lie in `piece` (boundaries belong to either).
    fn phi_at_piece(&self, c: &Course, t: f64, piece: usize) -> f64 {
        match piece {
            0 | 2 => {
                let d = self.transition_of(piece).duration_s;
                let sigma = if d > 0.0 { (t - c.t[piece]) / d } else { 1.0 };
                self.phi_in_transition(c, piece, sigma)
            }
            p => c.phi[p] + c.h * (t - c.t[p]) / self.hold_of(p).icm_kg_m2,
        }
    }

    /// Ankle→CM lean at `t` in `piece`, from the upright of the last turn.
    fn lean_at(&self, c: &Course, t: f64, piece: usize) -> f64 {
        let d = match piece {
            0 | 2 => {
                let tr = self.transition_of(piece);
                let sigma = if tr.duration_s > 0.0 {
                    (t - c.t[piece]) / tr.duration_s
                } else {
                    1.0
                };
                [tr.table.at(2, sigma), tr.table.at(3, sigma)]
            }
            p => self.hold_of(p).ankle_from_cm_m,
        };
        self.phi_at_piece(c, t, piece) + d[0].atan2(-d[1]) - c.dir * TAU * c.n
    }

    /// The shape and joint rates at `t` (s after take-off).
    pub fn shape_at(&self, open_s: f64, t: f64) -> (Shape, [f64; 3]) {
        let tech = &self.technique;
        let t1 = tech.tuck_duration_s;
        let t3 = open_s + tech.opening_duration_s;
        let rates = |from: &Shape, to: &Shape, sigma: f64, d: f64| -> [f64; 3] {
            if d <= 0.0 {
                return [0.0; 3];
            }
            let a = from.angles_rad();
            let b = to.angles_rad();
            let k = smoothstep_rate(sigma) / d;
            [(b[0] - a[0]) * k, (b[1] - a[1]) * k, (b[2] - a[2]) * k]
        };
        if t < t1 {
            let sigma = t / t1;
            (
                shape_between(&tech.takeoff_shape, &tech.flight_shape, sigma),
                rates(&tech.takeoff_shape, &tech.flight_shape, sigma, t1),
            )
        } else if t < open_s {
            (tech.flight_shape, [0.0; 3])
        } else if t < t3 {
            let sigma = (t - open_s) / tech.opening_duration_s;
            (
                shape_between(&tech.flight_shape, &tech.landing_shape, sigma),
                rates(
                    &tech.flight_shape,
                    &tech.landing_shape,
                    sigma,
                    tech.opening_duration_s,
                ),
            )
        } else {
            (tech.landing_shape, [0.0; 3])
        }
    }

    /// The state at `t` (s after take-off) of the flight of `takeoff` with
    /// the opening at `open_s` (not checked; any `t ≥ 0`).
    pub fn state_at(&self, takeoff: &Takeoff, open_s: f64, t: f64) -> FlightState {
        let c = self.course(takeoff, open_s.max(self.technique.tuck_duration_s));
        let phi = self.phi_at(&c, t);
        let (shape, rates) = self.shape_at(c.t[2], t);
        let e = self.body.evaluate(&shape);
        let a = self.body.momentum_coefficients(&shape);
        let sign = if self.mirrored { -1.0 } else { 1.0 };
        let h_rel = sign * (a[0] * rates[0] + a[1] * rates[1] + a[2] * rates[2]);
        let cm = [c.vx * t, self.cm_y(&c, t)];
        let d = [sign * (e.ankle_m[0] - e.cm_m[0]), e.ankle_m[1] - e.cm_m[1]];
        let (s, co) = phi.sin_cos();
        FlightState {
            time_s: t,
            cm_m: cm,
            trunk_angle_rad: phi,
            trunk_rate_rad_s: (c.h - h_rel) / e.icm_kg_m2,
            shape,
            joint_rates_rad_s: rates,
            icm_kg_m2: e.icm_kg_m2,
            ankle_m: [cm[0] + co * d[0] - s * d[1], cm[1] + s * d[0] + co * d[1]],
            phase: Self::phase(self.piece_at(&c, t)),
        }
    }

    /// When the stick figure first comes down to the floor after take-off,
    /// at or before `before_s`, having been clear of it: the first time its
    /// lowest point ([`Pose::lowest`]: toe, heel, ankle, knee, hip,
    /// shoulder, elbow, hand or head top) reaches `y = 0`, and which point;
    /// `None` if it never comes clear of the floor, or is not down on it
    /// again by `before_s`. For a flight that is not a landing this is
    /// where it ends: a body half a turn short or rotated past the upright
    /// meets the floor with its head, hands or back before the ankle comes
    /// down. The lowest point is scanned every [`FLOOR_SCAN_STEP_S`] and the
    /// first descent refined by Brent's method to 1e-12 s (a dip below the
    /// floor and back within one step is not seen). The points are joint
    /// centres and ends, so the body's surface would touch a little earlier.
    pub fn floor_contact(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        before_s: f64,
    ) -> Option<FloorContact> {
        if !(before_s.is_finite() && before_s > 0.0) {
            return None;
        }
        let lowest = |t: f64| self.pose_at(takeoff, open_s, t).lowest();
        let height = |t: f64| lowest(t).0;
        let steps = (before_s / FLOOR_SCAN_STEP_S).ceil() as usize;
        let (mut clear, mut prev) = (height(0.0) > 0.0, 0.0);
        for k in 1..=steps {
            let t = (k as f64 * FLOOR_SCAN_STEP_S).min(before_s);
            if height(t) > 0.0 {
                clear = true;
            } else if clear {
                let time_s = crate::roots::brent(height, prev, t, 1e-12).unwrap_or(t);
                return Some(FloorContact {
                    time_s,
                    point: lowest(time_s).1,
                });
            }
            prev = t;
        }
        None
    }

    /// When the flight of `takeoff` opening at `open_s` ends: its
    /// touchdown; for a flight that is not a landing, when the body first
    /// reached the floor ([`Flight::floor_contact`]), else the time of its
    /// non-landing. The trajectory and the stick-figure strip end there.
    pub fn end_s(&self, takeoff: &Takeoff, open_s: f64) -> f64 {
        self.end_of(&self.fly_unchecked(takeoff, open_s), takeoff, open_s)
    }

    /// [`Flight::end_s`] of a flight already flown, `arrival` being its
    /// [`Flight::fly_unchecked`].
    pub fn end_of(&self, arrival: &Arrival, takeoff: &Takeoff, open_s: f64) -> f64 {
        match arrival {
            Arrival::Touchdown(t) => t.time_s,
            Arrival::NoLanding(n) => self
                .floor_contact(takeoff, open_s, n.time_s)
                .map_or(n.time_s, |c| c.time_s),
        }
    }

    /// The trajectory sampled every `step_s` from take-off to `end_s`
    /// (both included; `end_s` typically the touchdown time).
    pub fn trajectory(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        step_s: f64,
        end_s: f64,
    ) -> Vec<TrajectorySample> {
        let step = if step_s.is_finite() && step_s > 0.0 {
            step_s
        } else {
            0.01
        };
        let end = if end_s.is_finite() {
            end_s.max(0.0)
        } else {
            0.0
        };
        let n = (end / step).floor() as usize;
        let mut times: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
        if times.last().is_none_or(|t| end - t > 1e-12) {
            times.push(end);
        }
        times
            .into_iter()
            .map(|t| {
                let s = self.state_at(takeoff, open_s, t);
                TrajectorySample {
                    time_s: t,
                    cm_x_m: s.cm_m[0],
                    cm_y_m: s.cm_m[1],
                    trunk_angle_rad: s.trunk_angle_rad,
                    hip_flexion_rad: s.shape.hip_flexion_rad,
                    knee_flexion_rad: s.shape.knee_flexion_rad,
                    shoulder_flexion_rad: s.shape.shoulder_flexion_rad,
                    icm_kg_m2: s.icm_kg_m2,
                    trunk_rate_rad_s: s.trunk_rate_rad_s,
                }
            })
            .collect()
    }

    /// The stick-figure pose at `t` in the world frame (m).
    pub fn pose_at(&self, takeoff: &Takeoff, open_s: f64, t: f64) -> Pose {
        let s = self.state_at(takeoff, open_s, t);
        let mut p = self.body.pose(&s.shape);
        if self.mirrored {
            for q in [
                &mut p.toe_m,
                &mut p.heel_m,
                &mut p.ankle_m,
                &mut p.knee_m,
                &mut p.hip_m,
                &mut p.shoulder_m,
                &mut p.elbow_m,
                &mut p.hand_m,
                &mut p.head_top_m,
                &mut p.cm_m,
            ] {
                q[0] = -q[0];
            }
        }
        p.placed(p.cm_m, s.trunk_angle_rad, s.cm_m)
    }
}
