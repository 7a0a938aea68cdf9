//! The shape schedule of a flight and its tabulated orientation
//! integrals (docs/model.md §11.2, §11.3).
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
//! take-off velocities or `open_s` — and are tabulated once per [`Flight`](super::Flight)
//! as piecewise Chebyshev series (Clenshaw–Curtis, degree 16 per panel,
//! panels doubled until the estimated error is within
//! [`DEFAULT_QUADRATURE_TOL_RAD`](super::DEFAULT_QUADRATURE_TOL_RAD) = 1e-12 rad), with the ankle's body-frame
//! offset from the CM alongside; one flight then costs no body evaluation at
//! all. The second integral is the path property (docs/model.md §11): the rotation a
//! shape change adds depends on its path in shape space, not on its timing.
//!

use std::f64::consts::PI;

use serde::Serialize;

use crate::body::Shape;

use super::cheb::{Kind, Table};
use super::error::check;
use super::FlightError;
use crate::body::Body;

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
pub(super) struct Hold {
    pub(super) icm_kg_m2: f64,
    pub(super) r_m: f64,
    /// Angle of the ankle→CM line from the trunk axis, the sense of `θ`.
    pub(super) psi_rad: f64,
    /// Ankle − CM, body frame (m).
    pub(super) ankle_from_cm_m: [f64; 2],
}

/// A transition: two shapes, a duration and its tabulated integrals.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Transition {
    pub(super) from: Shape,
    pub(super) to: Shape,
    pub(super) duration_s: f64,
    pub(super) moving: bool,
    /// Upper bound on the ankle's distance from the CM during the
    /// transition (m): the largest tabulated distance on a 513-point grid
    /// plus 5 cm (the distance moves < 1 cm between grid points).
    pub(super) reach_m: f64,
    /// Quantities of σ: 0 `∫T/I`, 1 `∫(A·Δq)S'/I`, 2–3 ankle − CM (x, y).
    pub(super) table: Table<4>,
    /// The two integrals over the whole transition.
    pub(super) totals: [f64; 2],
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

pub(super) fn hold_of(body: &Body, shape: &Shape, mirrored: bool) -> Hold {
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

pub(super) fn transition(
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
pub(super) fn shape_between(from: &Shape, to: &Shape, sigma: f64) -> Shape {
    let a = from.angles_rad();
    let b = to.angles_rad();
    let s = smoothstep(sigma);
    Shape::new(
        a[0] + (b[0] - a[0]) * s,
        a[1] + (b[1] - a[1]) * s,
        a[2] + (b[2] - a[2]) * s,
    )
}
