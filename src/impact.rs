//! The impact phase: eqs. 1–3 of Sheets & Hubbard (2007) with the feet-stop
//! conditions, in the sign-consistent form of `docs/model.md` §2.1 (why each
//! printed sign is corrected: §2.2).
//!
//! Frame (docs/model.md §1): x forward, y up; `theta` from the
//! vertical to the ankle→CM line, positive leaning backward; the CM sits at
//! `(-r sin θ, r cos θ)` from the ankle; `omega = dθ/dt`, positive rotating
//! backward.
//!
//! Over the impact of duration `Δt` the angular velocity is assumed to change
//! linearly from `ω0` to `ωi`, so
//!
//! ```text
//! θi   = θ0 + (ω0 + ωi) Δt / 2          (paper, after eq. 3)
//! θavg = θ0 + (ω0 + ωi) Δt / 4          (paper, after eq. 3)
//! Jy   = m (vyi − vy0) + m g Δt          (eq. 1)
//! Jx   = m (vxi − vx0)                   (eq. 2)
//! Icm (ωi − ω0) = r (Jx cos θavg + Jy sin θavg)     (eq. 3, docs/model.md sign)
//! vxi  = −ωi r cos θi,  vyi = −ωi r sin θi           (feet stop, docs/model.md sign)
//! ```
//!
//! Substituting eqs. 1–2 and the feet-stop conditions into eq. 3 leaves one
//! scalar equation `f(ωi) = 0` (see [`residual`]). It has spurious roots where
//! `θi` wraps round (|ωi| of order 10² rad/s); the physical root is the one
//! next to the rigid-body estimate, found by a safeguarded Newton iteration
//! inside a bracket grown from that estimate ([`solve`]).

use serde::Serialize;

/// Everything the impact phase needs to know about one touchdown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactInput {
    /// Body mass `m` (kg).
    pub mass_kg: f64,
    /// Moment of inertia about the CM `Icm` (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle to CM distance (m).
    pub r_m: f64,
    /// Gravity `g` (m/s²).
    pub gravity_m_s2: f64,
    /// Impact duration `Δt` (s).
    pub impact_duration_s: f64,
    /// Pre-impact CM velocity, forward (m/s).
    pub vx0_m_s: f64,
    /// Pre-impact CM velocity, up (m/s; negative falling).
    pub vy0_m_s: f64,
    /// Pre-impact lean `θ0` (rad), positive leaning backward.
    pub theta0_rad: f64,
    /// Pre-impact angular velocity `ω0` (rad/s), positive rotating backward.
    pub omega0_rad_s: f64,
}

/// The state just after impact and the impulses that stopped the feet.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impact {
    /// Post-impact angular velocity `ωi` (rad/s), the root of eq. 3.
    pub omega_i_rad_s: f64,
    /// Post-impact lean `θi = θ0 + (ω0 + ωi) Δt / 2` (rad).
    pub theta_i_rad: f64,
    /// Mean lean over the impact `θavg = θ0 + (ω0 + ωi) Δt / 4` (rad).
    pub theta_avg_rad: f64,
    /// Post-impact CM velocity, forward, `−ωi r cos θi` (m/s).
    pub vx_i_m_s: f64,
    /// Post-impact CM velocity, up, `−ωi r sin θi` (m/s).
    pub vy_i_m_s: f64,
    /// Horizontal impulse `Jx` (N s, eq. 2).
    pub impulse_x_n_s: f64,
    /// Vertical impulse `Jy` (N s, eq. 1).
    pub impulse_y_n_s: f64,
}

/// Everything eqs. 1–3 and the feet-stop conditions give for a trial `ωi`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Trial {
    theta_i: f64,
    theta_avg: f64,
    /// `sin θavg`, `cos θavg` (for `∂f/∂θ0`, [`Trial::lean_derivative`]).
    sin_avg: f64,
    cos_avg: f64,
    vx_i: f64,
    vy_i: f64,
    jx: f64,
    jy: f64,
    /// `f(ωi)`, the eq. 3 residual (N m s).
    residual: f64,
    /// `df/dωi` (kg m²).
    slope: f64,
}

/// The small turn (rad) up to which [`Frame::sin_cos`] turns `φ`'s sine
/// and cosine instead of computing them anew: the series of [`small_turn`]
/// are exact to rounding up to here.
const SMALL_TURN: f64 = 0.5;

/// `sin δ` and `cos δ − 1` for `|δ| ≤ SMALL_TURN`, by their Taylor series
/// (Horner in `δ²`, coefficients ±1/n!). The first terms left out,
/// `δ¹⁷/17!` and `δ¹⁸/18!`, are below 5e-20 relative at `|δ| = 0.5`: under
/// rounding.
fn small_turn(d: f64) -> (f64, f64) {
    let d2 = d * d;
    let sin_series = -1.0 / 6.0
        + d2 * (1.0 / 120.0
            + d2 * (-1.0 / 5040.0
                + d2 * (1.0 / 362_880.0
                    + d2 * (-1.0 / 39_916_800.0
                        + d2 * (1.0 / 6_227_020_800.0 + d2 * (-1.0 / 1_307_674_368_000.0))))));
    let cos_series = -0.5
        + d2 * (1.0 / 24.0
            + d2 * (-1.0 / 720.0
                + d2 * (1.0 / 40_320.0
                    + d2 * (-1.0 / 3_628_800.0
                        + d2 * (1.0 / 479_001_600.0
                            + d2 * (-1.0 / 87_178_291_200.0 + d2 / 20_922_789_888_000.0))))));
    (d + d * d2 * sin_series, d2 * cos_series)
}

/// The reference angle of one impact, `φ = θ0 + ω0 Δt / 4` (`θavg` at
/// `ωi = 0`, where the rigid-body estimate freezes it), with its sine and
/// cosine: every angle a trial needs is `φ` plus a small turn
/// (`θavg = φ + ωi Δt/4`, `θi = φ + (ω0 + 2ωi) Δt/4`), so one `sin_cos`
/// per solve serves all its trials (docs/model.md §2.4).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    sin: f64,
    cos: f64,
}

impl Frame {
    pub(crate) fn new(input: &ImpactInput) -> Frame {
        let phi = input.theta0_rad + input.omega0_rad_s * input.impact_duration_s / 4.0;
        let (sin, cos) = phi.sin_cos();
        Frame { sin, cos }
    }

    /// `sin` and `cos` of `angle = φ + turn`: by the angle-addition formulas
    /// from `φ`'s when `|turn| ≤ SMALL_TURN` (within a few units in the last
    /// place of the direct values), directly otherwise.
    fn sin_cos(&self, turn: f64, angle: f64) -> (f64, f64) {
        if turn.abs() <= SMALL_TURN {
            let (s, cm1) = small_turn(turn);
            (
                self.sin + (self.sin * cm1 + self.cos * s),
                self.cos + (self.cos * cm1 - self.sin * s),
            )
        } else {
            angle.sin_cos()
        }
    }

    /// `sin θi` at the impact root `omega_i` of `input` (whose frame this
    /// is), as [`Frame::sin_cos`] gives it.
    pub(crate) fn sin_theta_i(&self, input: &ImpactInput, omega_i: f64) -> f64 {
        self.sin_cos(theta_i_turn(input, omega_i), theta_i(input, omega_i))
            .0
    }

    /// `cos θi` at the impact root `omega_i` of `input` (whose frame this
    /// is), as [`Frame::sin_cos`] gives it.
    pub(crate) fn cos_theta_i(&self, input: &ImpactInput, omega_i: f64) -> f64 {
        self.sin_cos(theta_i_turn(input, omega_i), theta_i(input, omega_i))
            .1
    }
}

/// `θi − φ = (ω0 + 2ωi) Δt / 4`: the turn from the frame's angle to `θi`.
fn theta_i_turn(input: &ImpactInput, omega_i: f64) -> f64 {
    (input.omega0_rad_s + 2.0 * omega_i) * input.impact_duration_s / 4.0
}

fn trial(input: &ImpactInput, frame: &Frame, omega_i: f64) -> Trial {
    let ImpactInput {
        mass_kg: m,
        icm_kg_m2: icm,
        r_m: r,
        gravity_m_s2: g,
        impact_duration_s: dt,
        vx0_m_s: vx0,
        vy0_m_s: vy0,
        theta0_rad: th0,
        omega0_rad_s: w0,
    } = *input;
    let theta_i = th0 + (w0 + omega_i) * dt / 2.0;
    let theta_avg = th0 + (w0 + omega_i) * dt / 4.0;
    let (si, ci) = frame.sin_cos(theta_i_turn(input, omega_i), theta_i);
    let (sa, ca) = frame.sin_cos(omega_i * dt / 4.0, theta_avg);
    // Feet stop (docs/model.md).
    let vx_i = -omega_i * r * ci;
    let vy_i = -omega_i * r * si;
    // Eqs. 1–2.
    let jx = m * (vx_i - vx0);
    let jy = m * (vy_i - vy0) + m * g * dt;
    // Eq. 3 as a residual.
    let residual = icm * (omega_i - w0) - r * (jx * ca + jy * sa);
    // Derivatives with respect to ωi.
    let dvx = -r * ci + omega_i * r * si * dt / 2.0;
    let dvy = -r * si - omega_i * r * ci * dt / 2.0;
    let djx = m * dvx;
    let djy = m * dvy;
    let slope = icm - r * (djx * ca - jx * sa * dt / 4.0 + djy * sa + jy * ca * dt / 4.0);
    Trial {
        theta_i,
        theta_avg,
        sin_avg: sa,
        cos_avg: ca,
        vx_i,
        vy_i,
        jx,
        jy,
        residual,
        slope,
    }
}

/// The eq. 3 residual `f(ωi) = Icm (ωi − ω0) − r (Jx cos θavg + Jy sin θavg)`
/// after eqs. 1–2 and the feet-stop conditions are substituted (N m s).
pub fn residual(input: &ImpactInput, omega_i_rad_s: f64) -> f64 {
    trial(input, &Frame::new(input), omega_i_rad_s).residual
}

/// The rigid-body estimate of `ωi`: eq. 3 with the angles frozen where the
/// impact would leave them if `ωi` were 0 (`θavg ≈ θ0 + ω0 Δt/4`,
/// `θi ≈ θ0 + ω0 Δt/2`), which makes it linear in `ωi`:
/// `ωi ≈ (Icm ω0 − m r vx0 cos θavg + m r (g Δt − vy0) sin θavg) / (Icm + m r² cos(θi − θavg))`.
fn estimate(input: &ImpactInput, frame: &Frame) -> f64 {
    estimate_with(input, frame, quarter_turn_cos(input))
}

/// `cos(ω0 Δt / 4)`, the one factor of `estimate` that does not depend on
/// `θ0`: a touchdown computes it once for all its leans
/// ([`post_impact_state_with`]), the same expression, so the same bits.
///
/// Below half a radian by the series of `small_turn` (exact to rounding),
/// else directly: it only scales the estimate, the start of the solve.
pub fn quarter_turn_cos(input: &ImpactInput) -> f64 {
    let turn = input.omega0_rad_s * input.impact_duration_s / 4.0;
    if turn.abs() <= SMALL_TURN {
        1.0 + small_turn(turn).1
    } else {
        turn.cos()
    }
}

/// [`estimate`] with `cos(ω0 Δt / 4)` given ([`quarter_turn_cos`]).
fn estimate_with(input: &ImpactInput, frame: &Frame, quarter_turn_cos: f64) -> f64 {
    let (m, r) = (input.mass_kg, input.r_m);
    let (spin, a, b) = zero_spin_terms(input);
    (spin + a * frame.cos + b * frame.sin) / (input.icm_kg_m2 + m * r * r * quarter_turn_cos)
}

/// Eq. 3 at `ωi = 0` (feet stopped at once: `vxi = vyi = 0`,
/// `Jx = −m vx0`, `Jy = m (g Δt − vy0)`, `θavg = φ = θ0 + ω0 Δt/4`), as the
/// terms `(Icm ω0, a, b)` of `Icm ω0 + a cos φ + b sin φ` with
/// `a = −m r vx0`, `b = m r (g Δt − vy0)`: the numerator of the rigid-body
/// estimate ([`estimate_with`]), and zero at the leans of
/// [`zero_spin_leans`].
fn zero_spin_terms(input: &ImpactInput) -> (f64, f64, f64) {
    let ImpactInput {
        mass_kg: m,
        icm_kg_m2: icm,
        r_m: r,
        gravity_m_s2: g,
        impact_duration_s: dt,
        vx0_m_s: vx0,
        vy0_m_s: vy0,
        omega0_rad_s: w0,
        ..
    } = *input;
    // `−(m r vx0)` multiplied by `cos φ` and added is, bit for bit,
    // `m r vx0 cos φ` subtracted (negation is exact).
    (icm * w0, -(m * r * vx0), m * r * (g * dt - vy0))
}

/// Widest step away from the estimate when growing the bracket (rad/s). The
/// spurious roots lie where `(ω0 + ωi) Δt / 4` has turned through about π/2,
/// i.e. tens of rad/s away for Δt = 0.04 s; the physical root lies within a
/// few rad/s of the estimate.
const MAX_BRACKET_HALF_WIDTH: f64 = 20.0;

/// Solve eqs. 1–3 and the feet-stop conditions for the physical root.
///
/// Returns `None` only if no sign change of the residual is found within
/// ±20 rad/s of the rigid-body estimate, which does not happen for the inputs
/// a validated problem allows (tested with proptest).
pub fn solve(input: &ImpactInput) -> Option<Impact> {
    solve_from(input, estimate(input, &Frame::new(input)))
}

/// [`solve`] starting the iteration from `guess` (for instance the root at a
/// neighbouring `θ0`); the bracket is still grown around it, so a poor guess
/// costs iterations, not correctness.
pub fn solve_from(input: &ImpactInput, guess: f64) -> Option<Impact> {
    let frame = Frame::new(input);
    let omega_i = root_from(input, &frame, Some(guess), quarter_turn_cos(input))?;
    Some(finish(trial(input, &frame, omega_i), omega_i))
}

/// From `guess` if given and it leads to a root, else from the estimate
/// (whose `cos(ω0 Δt / 4)` is `quarter_turn_cos`).
fn root_from(
    input: &ImpactInput,
    frame: &Frame,
    guess: Option<f64>,
    quarter_turn_cos: f64,
) -> Option<f64> {
    guess
        .and_then(|g| root(input, frame, g))
        .or_else(|| root(input, frame, estimate_with(input, frame, quarter_turn_cos)))
}

/// [`root_from`], with the last trial of the plain Newton steps that found
/// the root and the step taken from it (`None` when the bracketed search
/// found it): what [`Trial::lean_derivative`] needs.
pub(crate) fn root_from_with_last(
    input: &ImpactInput,
    frame: &Frame,
    guess: Option<f64>,
    quarter_turn_cos: f64,
) -> Solved {
    let never = |_: &Trial, _, _, _, _| None::<std::convert::Infallible>;
    let solve = |g: f64| match newton_last(input, frame, g, never) {
        Ok(never) => match never {},
        Err(solved) => solved,
    };
    if let Some(g) = guess {
        let solved = solve(g);
        if solved.0.is_some() {
            return solved;
        }
    }
    solve(estimate_with(input, frame, quarter_turn_cos))
}

impl Trial {
    /// `∂f/∂θ0` at this trial's `ωi` (N m s per rad): from the closed form of
    /// the residual ([`estimate_error_bound`]), in which the lean enters only
    /// through `φ + ε = θavg`, `−m r (vx0 sin θavg + c cos θavg)`.
    pub(crate) fn lean_derivative(&self, input: &ImpactInput) -> f64 {
        let c = vertical_change_at_rest(input);
        -input.mass_kg * input.r_m * (input.vx0_m_s * self.sin_avg + c * self.cos_avg)
    }

    /// `f'(ωi)` at this trial (kg m²).
    pub(crate) fn slope(&self) -> f64 {
        self.slope
    }

    /// The rounding allowance of [`Trial::slope`] (kg m²), as
    /// [`newton_error_bound`] allows it: 1e-13 of the magnitudes that enter
    /// the slope.
    pub(crate) fn slope_rounding(&self, input: &ImpactInput, omega_i: f64) -> f64 {
        let ImpactInput {
            mass_kg: m,
            icm_kg_m2: icm,
            r_m: r,
            impact_duration_s: dt,
            ..
        } = *input;
        1e-13
            * (icm
                + m * r * r * (2.0 + omega_i.abs() * dt)
                + r * (self.jx.abs() + self.jy.abs()) * dt)
    }
}

/// `A = m r (|vx0| + |g Δt − vy0|)`: bounds `|∂f/∂θ0|`, `|∂²f/∂θ0²|` and
/// `|∂²f/∂θ0 ∂ωi| / (Δt/4)` for every lean and `ωi` (the closed form of
/// [`estimate_error_bound`]), and [`curvature_bound`] bounds `|∂²f/∂ωi²|`:
/// what the tangent of `model::Touchdown::margin_tangent` rests on.
pub(crate) fn lean_terms(input: &ImpactInput, omega: f64) -> (f64, f64) {
    let a =
        input.mass_kg * input.r_m * (input.vx0_m_s.abs() + vertical_change_at_rest(input).abs());
    (a, curvature_bound(input, omega))
}

/// Only `(ωi, θi)`, skipping the impulses: the window search's hot path.
pub fn post_impact_state(input: &ImpactInput, guess: Option<f64>) -> Option<(f64, f64)> {
    post_impact_state_with(input, guess, quarter_turn_cos(input))
}

/// [`post_impact_state`] with `cos(ω0 Δt / 4)` computed once per touchdown
/// ([`quarter_turn_cos`] of the same input, whatever its `θ0`): bit for bit
/// the same result, one cosine fewer per cold solve.
pub fn post_impact_state_with(
    input: &ImpactInput,
    guess: Option<f64>,
    quarter_turn_cos: f64,
) -> Option<(f64, f64)> {
    let w = root_from(input, &Frame::new(input), guess, quarter_turn_cos)?;
    Some((w, theta_i(input, w)))
}

/// Newton step size (rad/s) below which `ωi` is taken as converged: after a
/// quadratically converging step this small the error is far below it.
const NEWTON_TOL: f64 = 1e-12;

/// A plain Newton step (rad/s) this small is the last one needed: the error
/// left after it is about `|f''/(2 f')| · step²`, and the residual's
/// curvature is weak (`|f''/f'|` at most 0.017 per rad/s at the root over
/// the impact proptests' input range, by finite differences), so under
/// 1e-14 rad/s — checked by those proptests, which ask the equations to
/// hold to 1e-10.
const NEWTON_LAST_STEP: f64 = 1e-6;

/// The physical root `ωi`.
fn root(input: &ImpactInput, frame: &Frame, guess: f64) -> Option<f64> {
    match newton(input, frame, guess, |_: &Trial, _, _, _, _| {
        None::<std::convert::Infallible>
    }) {
        Ok(never) => match never {},
        Err(root) => root,
    }
}

/// Plain Newton from `guess`, then [`bracketed`] if it wanders: the solve of
/// [`root`]. After each step that leaves a further one to take, `early`
/// is offered the trial just evaluated, where it was evaluated, the step
/// taken from there, the new iterate and the number of trials so far; an answer `Some` ends the solve
/// there (`Ok`). Otherwise (`Err`) the result is [`root`]'s, bit for bit:
/// `early` only reads.
fn newton<R>(
    input: &ImpactInput,
    frame: &Frame,
    guess: f64,
    early: impl FnMut(&Trial, f64, f64, f64, u32) -> Option<R>,
) -> Result<R, Option<f64>> {
    newton_last(input, frame, guess, early).map_err(|(root, _)| root)
}

/// A solve's root (`None`: none found) and, when plain Newton ended it, its
/// last trial and the step taken from there.
type Solved = (Option<f64>, Option<(Trial, f64)>);

/// [`newton`], with the last trial and the step taken from it when plain
/// Newton ended the solve (the root is then that trial's `ωi` less the step).
fn newton_last<R>(
    input: &ImpactInput,
    frame: &Frame,
    guess: f64,
    mut early: impl FnMut(&Trial, f64, f64, f64, u32) -> Option<R>,
) -> Result<R, Solved> {
    let mut w = guess;
    let mut iterations = 0u32;
    // Plain Newton first: the residual is smooth with slope ≈ Icm + m r² > 0
    // near the physical root, so this nearly always converges in 2–4 steps.
    while iterations < 8 {
        let t = trial(input, frame, w);
        iterations += 1;
        if t.residual == 0.0 {
            return Err((Some(w), Some((t, 0.0))));
        }
        if t.slope <= 0.0 {
            break;
        }
        let step = t.residual / t.slope;
        let from = w;
        w -= step;
        if step.abs() <= NEWTON_LAST_STEP {
            return Err((Some(w), Some((t, step))));
        }
        if (w - guess).abs() > MAX_BRACKET_HALF_WIDTH {
            break;
        }
        if let Some(r) = early(&t, from, step, w, iterations) {
            return Ok(r);
        }
    }
    Err((bracketed(input, frame, guess), None))
}

/// Largest Kantorovich number `h = |f''|max · |step| / f'` at which a cold
/// solve is cut short ([`cold_root_or`]): at `h ≤ 0.1` the Newton steps
/// after this one shrink at least by 0.056, 0.0031, 1e-5 (Kantorovich's
/// majorant sequence), so from a step of at most 0.5 rad/s the fourth
/// further step is below [`NEWTON_LAST_STEP`].
const CUT_SHORT_H: f64 = 0.1;

/// The largest step (rad/s) after which a cold solve is cut short.
const CUT_SHORT_STEP: f64 = 0.5;

/// `F2`, a bound of `|f''(ω)|` for every `|ω| ≤ omega` and every lean,
/// from the closed form of [`trial`]'s residual
/// (`|vx''|, |vy''| ≤ r (Δt + |ω| Δt²/4)`, `|vx'|, |vy'| ≤ r (1 + |ω| Δt/2)`,
/// `θi' = Δt/2`, `θavg' = Δt/4`): the curvature that
/// [`newton_error_bound`] and [`Neighbourhood::bound`] allow for.
fn curvature_bound(input: &ImpactInput, omega: f64) -> f64 {
    let ImpactInput {
        mass_kg: m,
        r_m: r,
        gravity_m_s2: g,
        impact_duration_s: dt,
        vx0_m_s: vx0,
        vy0_m_s: vy0,
        ..
    } = *input;
    let q = dt / 4.0;
    r * (2.0 * m * r * (dt + omega * dt * dt / 4.0)
        + 4.0 * m * r * (1.0 + omega * dt / 2.0) * q
        + m * (2.0 * r * omega + vx0.abs() + vy0.abs() + g * dt) * q * q)
}

/// How far the root [`root`] returns can lie from the Newton iterate
/// `next = from − step` (rad/s), `from` being where `t` was evaluated,
/// after `iterations` trials of a solve started at `guess`; `None` when the
/// bound below does not hold or the solve might not end in plain Newton.
///
/// Kantorovich's theorem in one dimension: with `η = |step|` and `|f''| ≤ F2`
/// on `[from − 2η, from + 2η]`, `h = F2 η / f'(from) ≤ ½` gives a unique root
/// `ω*` there, to which the Newton iterates from `from` converge without
/// leaving it; the next iterate's error is then
/// `|next − ω*| ≤ F2 |from − ω*|² / (2 min f') ≤ 2 F2 η² / min f'`, with
/// `min f' ≥ f'(from) − 2 F2 η = f'(from) (1 − 2h) ≥ 0.8 f'(from)` on the
/// interval. With `h ≤ 0.1`, `η ≤ 0.5`
/// and at most 5 trials so far, the solve ends by a step below
/// [`NEWTON_LAST_STEP`] within its 8 trials and inside its ±20 rad/s, at
/// `ω*` to about `1e-14` rad/s (docs of [`NEWTON_LAST_STEP`]). `F2` is a
/// bound of `|f''|` from the closed form of [`trial`]'s residual
/// (`|vx''|, |vy''| ≤ r (Δt + |ω| Δt²/4)`, `|vx'|, |vy'| ≤ r (1 + |ω| Δt/2)`,
/// `θi' = Δt/2`, `θavg' = Δt/4`). Rounding is covered by inflating `η` and
/// `f'` by 1e-13 of the magnitudes that enter them (about 900 units in the
/// last place) and adding 1e-9 rad/s (1e-9 · |ω| beyond 1 rad/s), which
/// also covers the returned root's own error.
fn newton_error_bound(
    input: &ImpactInput,
    t: &Trial,
    from: f64,
    step: f64,
    iterations: u32,
    guess: f64,
) -> Option<f64> {
    let ImpactInput {
        mass_kg: m,
        icm_kg_m2: icm,
        r_m: r,
        impact_duration_s: dt,
        omega0_rad_s: w0,
        ..
    } = *input;
    if iterations > 5 {
        return None;
    }
    let magnitude = icm * (from.abs() + w0.abs()) + r * (t.jx.abs() + t.jy.abs());
    let slope_err =
        1e-13 * (icm + m * r * r * (2.0 + from.abs() * dt) + r * (t.jx.abs() + t.jy.abs()) * dt);
    // One division: this runs after every Newton step of the Monte Carlo.
    let inv_slope = 1.0 / (t.slope - slope_err);
    if inv_slope.is_nan() || inv_slope <= 0.0 {
        return None;
    }
    let eta = step.abs() * (1.0 + 1e-13) + 1e-13 * magnitude * inv_slope;
    if eta > CUT_SHORT_STEP || (from - guess).abs() + 2.0 * eta >= MAX_BRACKET_HALF_WIDTH {
        return None;
    }
    let omega = from.abs() + 2.0 * eta;
    let f2 = curvature_bound(input, omega);
    let h = f2 * eta * inv_slope;
    if h.is_nan() || h > CUT_SHORT_H {
        return None;
    }
    // min f' ≥ f'(from) − 2 F2 η = f'(from) (1 − 2h) ≥ 0.8 f'(from).
    let bound = 2.5 * f2 * eta * eta * inv_slope + 1e-9 * (1.0 + from.abs() + eta);
    bound.is_finite().then_some(bound)
}

/// `c = g Δt − vy0` (m/s): `Jy / m` at `ωi = 0` (eq. 1), the vertical
/// term of the estimate and of the bounds on it.
fn vertical_change_at_rest(input: &ImpactInput) -> f64 {
    input.gravity_m_s2 * input.impact_duration_s - input.vy0_m_s
}

/// How far the root [`root`] returns from the rigid-body estimate `guess`
/// (of [`estimate_with`], with `frame` and `quarter_turn_cos`) can lie from
/// it (rad/s), with no trial evaluated; `None` when the bound below does not
/// hold (docs/model.md §6.7, "The estimate without a trial").
///
/// With `ε = ω Δt/4`, `α = ω0 Δt/4`, `c = g Δt − vy0` and `φ` the frame's
/// angle, the residual of [`trial`] is, in closed form,
/// `f(ω) = Icm (ω − ω0) + m r² ω cos(α + ε) + m r (vx0 cos(φ + ε) − c sin(φ + ε))`
/// (`θi − θavg = α + ε`, `θavg = φ + ε`), and the estimate is the root of
/// `L`, the same with `ε = 0` inside the cosines and sines. So at the
/// estimate `f = f − L`, and with `K1 = vx0 sin φ + c cos φ`,
/// `K2 = vx0 cos φ − c sin φ`:
///
/// - `|f(ê)| ≤ G0 = m r² |ê| (|α| |ε| + ε²/2) + m r (|ε| |K1| + ε²/2 |K2|)`,
/// - `|f'(ê) − L'| ≤ G1 = m r² (|α| |ε| + ε²/2 + |ê| Δt/4 (|α| + |ε|)) + m r Δt/4 (|K1| + |ε| |K2|)`,
///
/// with `L' = Icm + m r² cos α` (from `cos(x + ε) − cos x = −sin x sin ε −
/// cos x (1 − cos ε)`, its sine twin, `|sin ε| ≤ |ε|`, `1 − cos ε ≤ ε²/2`,
/// `|sin α| ≤ |α|`). Kantorovich's theorem at `ê` with `η = G0 / (L' − G1)`
/// and `h = F2 η / (L' − G1) ≤ 0.1` ([`curvature_bound`] on
/// `|ω| ≤ |ê| + 2η`) then gives a root within `η (1 − √(1 − 2h)) / h ≤
/// η (1 + h)` of `ê`, to which the Newton iterates from `ê` — the solve of
/// [`root`] — converge, ending within 4 trials (the argument of
/// [`newton_error_bound`], from `ê` with `η ≤ 0.5`). Rounding is allowed for
/// as there: 1e-13 of the magnitudes involved, and 1e-9 rad/s
/// (1e-9 · |ω| beyond 1 rad/s); sized by judgement, as there, some hundreds
/// of times the rounding of any term. The bound is sharp to first order in
/// `ε`, so these allowances are most of its room.
fn estimate_error_bound(
    input: &ImpactInput,
    frame: &Frame,
    quarter_turn_cos: f64,
    guess: f64,
) -> Option<(f64, AtEstimate)> {
    let c = vertical_change_at_rest(input);
    let vx0 = input.vx0_m_s;
    let at = AtEstimate {
        speed: guess.abs(),
        k1: (vx0 * frame.sin + c * frame.cos).abs(),
        k2: (vx0 * frame.cos - c * frame.sin).abs(),
    };
    let bound = estimate_bound_from(input, quarter_turn_cos, at.speed, at.k1, at.k2)?;
    Some((bound, at))
}

/// [`estimate_error_bound`] from upper bounds `w ≥ |ê|`, `k1 ≥ |K1|`,
/// `k2 ≥ |K2|` of its inputs: every term grows with each, so the bound and
/// its conditions hold for any estimate and frame within them.
fn estimate_bound_from(
    input: &ImpactInput,
    quarter_turn_cos: f64,
    w: f64,
    k1: f64,
    k2: f64,
) -> Option<f64> {
    let ImpactInput {
        mass_kg: m,
        icm_kg_m2: icm,
        r_m: r,
        impact_duration_s: dt,
        vx0_m_s: vx0,
        omega0_rad_s: w0,
        ..
    } = *input;
    let q = dt / 4.0;
    let c = vertical_change_at_rest(input);
    let alpha = (w0 * q).abs();
    let eps = w * q;
    let half_eps2 = 0.5 * eps * eps;
    let mr = m * r;
    let mr2 = mr * r;
    let g0 = mr2 * w * (alpha * eps + half_eps2) + mr * (eps * k1 + half_eps2 * k2);
    let g1 = mr2 * (alpha * eps + half_eps2 + w * q * (alpha + eps)) + mr * q * (k1 + eps * k2);
    // Rounding: of the estimate (so of L(ê) = 0) and of L' and the bounds.
    let magnitude = icm * (w + w0.abs()) + mr * (vx0.abs() + c.abs()) + mr2 * w;
    let slope_lo = icm + mr2 * quarter_turn_cos - g1 - 1e-13 * (icm + mr2 + g1);
    // The bound is derived for a body (m, r, Δt positive) with a positive
    // slope (each comparison false for NaN).
    if !(slope_lo > 0.0 && mr > 0.0 && q > 0.0) {
        return None;
    }
    // One division: this runs for every cold solve of the Monte Carlo.
    let inv_slope = 1.0 / slope_lo;
    let eta = (g0 * (1.0 + 1e-13) + 1e-13 * magnitude) * inv_slope;
    if eta.is_nan() || eta > CUT_SHORT_STEP {
        return None;
    }
    let h = curvature_bound(input, w + 2.0 * eta) * eta * inv_slope;
    if h.is_nan() || h > CUT_SHORT_H {
        return None;
    }
    let bound = eta * (1.0 + h) + 1e-9 * (1.0 + w + eta);
    bound.is_finite().then_some(bound)
}

/// How fast the rigid-body estimate moves with the lean, `E` (rad/s per
/// rad), and its rounding (rad/s), for an estimate of size `from`; `None`
/// when the estimate's denominator is not positive.
/// `E = m r (|vx0| + |g Δt − vy0|) / (Icm + m r² cos(ω0 Δt/4))` from the
/// estimate's closed form (`θ0` enters only through `φ`), with the cosine
/// bounded below by `1 − (ω0 Δt/4)²/2`.
fn estimate_motion(input: &ImpactInput, from: f64) -> Option<(f64, f64)> {
    let ImpactInput {
        mass_kg: m,
        icm_kg_m2: icm,
        r_m: r,
        impact_duration_s: dt,
        vx0_m_s: vx0,
        omega0_rad_s: w0,
        ..
    } = *input;
    let qt = w0 * (dt / 4.0);
    let denominator = icm + m * r * r * (1.0 - 0.5 * qt * qt);
    let c = vertical_change_at_rest(input).abs();
    let rate = m * r * (vx0.abs() + c) / denominator;
    // Each estimate's rounding: 1e-13 of the terms it is made of.
    let floor =
        1e-13 * (1.0 + from.abs() + (icm * w0.abs() + m * r * (vx0.abs() + c)) / denominator.abs());
    (denominator > 0.0).then_some((rate, floor))
}

/// A cold solve decided at its rigid-body estimate, with no trial
/// ([`estimate_error_bound`]): what [`AtEstimate::near_bound`] needs to
/// bound the solve of a neighbouring lean of the same touchdown.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AtEstimate {
    /// `|ê|` (rad/s).
    speed: f64,
    /// `|K1|`, `|K2|` of [`estimate_error_bound`] at the solve's frame (m/s).
    k1: f64,
    k2: f64,
}

impl AtEstimate {
    /// How far the root that the cold solve of the lean `θ0 + delta`
    /// returns can lie from this solve's estimate `ê` (the touchdown `input`
    /// otherwise the same, its lean not read); `None` when the bound does
    /// not hold (docs/model.md §6.7). The new estimate lies within
    /// `E |δ|` of `ê` ([`estimate_motion`]), and the new frame's angle is
    /// `φ + δ`, which moves `K1` and `K2` by at most
    /// `(|vx0| + |g Δt − vy0|) |δ|` (`K1' = K2`, `K2' = −K1`), so
    /// [`estimate_bound_from`] at those upper bounds holds at the new lean:
    /// its root lies within that bound of the new estimate.
    pub(crate) fn near_bound(
        &self,
        input: &ImpactInput,
        quarter_turn_cos: f64,
        delta: f64,
    ) -> Option<f64> {
        // The lean's shift, allowing for the rounding of its subtraction
        // and of each lean's `φ` (as `Neighbourhood::bound`).
        let delta = delta.abs() * (1.0 + 1e-15) + 1e-15;
        if delta.is_nan() || delta > NEIGHBOUR_MAX_TURN {
            return None;
        }
        let (rate, floor) = estimate_motion(input, self.speed)?;
        let moved = rate * delta + floor;
        let c = vertical_change_at_rest(input);
        let turned = (input.vx0_m_s.abs() + c.abs()) * delta;
        let d = estimate_bound_from(
            input,
            quarter_turn_cos,
            self.speed + moved,
            self.k1 + turned,
            self.k2 + turned,
        )?;
        let bound = moved + d;
        bound.is_finite().then_some(bound)
    }
}

/// Where a cold solve stood when it was decided early, for bounding the
/// solves of neighbouring leans of the same touchdown.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Early {
    /// At the estimate, with no trial ([`AtEstimate::near_bound`]).
    Estimate(AtEstimate),
    /// At the first iterate ([`FirstTrial::neighbourhood`]).
    FirstTrial(FirstTrial),
}

/// A cold solve (from the rigid-body estimate, whose `cos(ω0 Δt / 4)` is
/// `quarter_turn_cos`) that may stop before converging: at the estimate
/// itself, with no trial, when [`estimate_error_bound`] holds, and after
/// each Newton step, `decide(frame, at, bound, first)` is asked for an
/// answer, given that the root the full solve would return lies within
/// `bound` (rad/s) of `at` (the estimate, or the iterate after the step:
/// [`newton_error_bound`]); `first` is the solve's first trial when `at` is
/// the first iterate (for [`FirstTrial::neighbourhood`]).
/// `Ok` with its answer, or `Err` with the root of
/// [`post_impact_state_with`] without a guess, bit for bit.
pub(crate) fn cold_root_or<R>(
    input: &ImpactInput,
    quarter_turn_cos: f64,
    mut decide: impl FnMut(&Frame, f64, f64, Option<&Early>) -> Option<R>,
) -> Result<R, Option<f64>> {
    let frame = Frame::new(input);
    let guess = estimate_with(input, &frame, quarter_turn_cos);
    if let Some((bound, at)) = estimate_error_bound(input, &frame, quarter_turn_cos, guess) {
        if let Some(answer) = decide(&frame, guess, bound, Some(&Early::Estimate(at))) {
            return Ok(answer);
        }
    }
    newton(input, &frame, guess, |t, from, step, next, iterations| {
        let bound = newton_error_bound(input, t, from, step, iterations, guess)?;
        let first = (iterations == 1).then(|| {
            Early::FirstTrial(FirstTrial {
                from,
                residual: t.residual,
                slope: t.slope,
                impulses: t.jx.abs() + t.jy.abs(),
                step,
            })
        });
        decide(&frame, next, bound, first.as_ref())
    })
}

/// The first trial of a cold solve, at the rigid-body estimate: what
/// [`FirstTrial::neighbourhood`] needs to bound the solve of another lean of the
/// same touchdown without running it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FirstTrial {
    /// Where the trial was evaluated: the estimate `ê` (rad/s).
    from: f64,
    /// `f(ê)` (N m s).
    residual: f64,
    /// `f'(ê)` (kg m²).
    slope: f64,
    /// `|Jx| + |Jy|` at `ê` (N s).
    impulses: f64,
    /// The Newton step taken, `f(ê)/f'(ê)` as computed (rad/s).
    step: f64,
}

/// The largest change of lean (rad) that [`FirstTrial::neighbourhood`]'s
/// bound covers: farther leans are solved on their own.
pub(crate) const NEIGHBOUR_MAX_TURN: f64 = 1e-3;

impl FirstTrial {
    /// What bounds the cold solves of leans near this one's, for
    /// [`Neighbourhood::bound`]: every part that does not depend on the
    /// change of lean, for changes up to [`NEIGHBOUR_MAX_TURN`]. `input` is
    /// the touchdown this trial was run for (its lean is not read).
    pub(crate) fn neighbourhood(&self, input: &ImpactInput) -> Neighbourhood {
        let ImpactInput {
            mass_kg: m,
            icm_kg_m2: icm,
            r_m: r,
            gravity_m_s2: g,
            impact_duration_s: dt,
            vx0_m_s: vx0,
            vy0_m_s: vy0,
            omega0_rad_s: w0,
            ..
        } = *input;
        let FirstTrial {
            from,
            residual,
            slope,
            impulses,
            step,
        } = *self;
        let q = dt / 4.0;
        // Rounding of each lean's trial, as in `newton_error_bound`.
        let magnitude = icm * (from.abs() + w0.abs()) + r * impulses;
        let slope_err = 2e-13 * (icm + m * r * r * (2.0 + from.abs() * dt) + r * impulses * dt);
        // How far the estimate can move (NaN when it cannot be bounded).
        let (estimate_rate, estimate_floor) =
            estimate_motion(input, from).unwrap_or((f64::NAN, f64::NAN));
        let omega =
            from.abs() + estimate_rate * NEIGHBOUR_MAX_TURN + estimate_floor + 2.0 * CUT_SHORT_STEP;
        let impulse_bound = m * (2.0 * omega * r + vx0.abs() + vy0.abs() + g * dt);
        let f2 = curvature_bound(input, omega);
        let residual_hi = residual.abs() + 2e-13 * magnitude;
        let valid = slope - slope_err > 0.0;
        Neighbourhood {
            estimate_rate: if valid { estimate_rate } else { f64::NAN },
            estimate_floor,
            f2,
            a: r * (m * omega * r + impulse_bound),
            b: r * (4.0 * m * r * (1.0 + omega * dt / 2.0)
                + (2.0 * m * omega * r + impulse_bound) * q),
            slope_hi: slope.abs() + slope_err,
            slope_lo: slope - slope_err,
            residual_hi,
            eta: residual_hi / (slope - slope_err),
            floor: 1e-13 * step.abs() + 1e-9 * (1.0 + from.abs()),
            magnitude,
        }
    }
}

/// The parts of [`Neighbourhood::bound`] that do not depend on the change
/// of lean ([`FirstTrial::neighbourhood`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Neighbourhood {
    /// `E`: how fast the estimate moves with the lean (rad/s per rad);
    /// NaN when the bound cannot be had.
    estimate_rate: f64,
    /// The estimates' rounding (rad/s).
    estimate_floor: f64,
    /// `F2`, `A`, `B` (below) on `|ω| ≤ Ω`.
    f2: f64,
    a: f64,
    b: f64,
    /// `|S|` and `S`, rounding allowed for, above and below.
    slope_hi: f64,
    slope_lo: f64,
    /// `|R|`, rounding allowed for (both leans' trials).
    residual_hi: f64,
    /// The old step's true size, at most.
    eta: f64,
    /// The old iterate's rounding and the final root's own error (rad/s).
    floor: f64,
    /// The magnitudes that enter the residual (for its rounding).
    magnitude: f64,
}

impl Neighbourhood {
    /// How far the root that the cold solve of the lean `θ0 + delta`
    /// returns can lie from the first iterate `ê − R/S` of the cold solve at
    /// `θ0` (whose first trial, at its estimate `ê`, gave this
    /// neighbourhood), the touchdown otherwise the same; `None` when the
    /// bound below does not hold. No trial at the new lean is run
    /// (docs/model.md §6.7).
    ///
    /// The new solve starts at its own estimate `ê'`, and its first trial
    /// has residual `R'` and slope `S'`. All three differ from the old ones
    /// by at most what the lean can move them (all are smooth in `θ0`, which
    /// enters only through `θavg` and `θi`, each shifted by `δ`):
    /// - `|ê' − ê| ≤ E δ`, with `E = m r (|vx0| + |g Δt − vy0|) / (Icm + m r² cos(ω0 Δt/4))`
    ///   from the estimate's closed form;
    /// - `|S' − S| ≤ F2 |ê' − ê| + B δ`;
    /// - `|R' − R| ≤ (|S| + |S' − S|) |ê' − ê| + A δ`.
    ///
    /// Here `F2` bounds `|f''|` ([`curvature_bound`]);
    /// `A = r (m Ω r + J)` bounds
    /// `|∂f/∂θ0| = r |m ω r sin(θi − θavg) + Jy cos θavg − Jx sin θavg|`;
    /// `B = r (4 m r (1 + Ω Δt/2) + (2 m Ω r + J) Δt/4)` bounds
    /// `|∂f'/∂θ0|`, term by term from [`trial`]'s slope; and
    /// `J = m (2 Ω r + |vx0| + |vy0| + g Δt)` bounds `|Jx| + |Jy|`. All of
    /// these hold for every `θ0` and every `|ω| ≤ Ω`, where
    /// `Ω = |ê| + E δmax + 1` contains both estimates and the new solve's
    /// Kantorovich interval (`η' ≤ 0.5`).
    ///
    /// With `η' ≤ (|R| + |R' − R|) / (S − |S' − S|)`, Kantorovich's
    /// conditions of [`newton_error_bound`] (`h' = F2 η' / S' ≤ 0.1`,
    /// `η' ≤ 0.5`, one trial) then hold at the new lean as well. So its
    /// solve ends at the root `ω*'` within `2.5 F2 η'² / S'` of its own first
    /// iterate `ê' − R'/S'`. That iterate lies within
    /// `|ê' − ê| + (|R' − R| + η |S' − S|) / S'` of the old one's exact
    /// value. Rounding is covered as in [`newton_error_bound`], for each
    /// lean's trial.
    pub(crate) fn bound(&self, delta: f64) -> Option<f64> {
        // The lean's shift, allowing for the rounding of its subtraction
        // and of each lean's `φ = θ0 + ω0 Δt/4` (|φ| < 4: at most 4.4e-16
        // each).
        let delta = delta.abs() * (1.0 + 1e-15) + 1e-15;
        if delta.is_nan() || delta > NEIGHBOUR_MAX_TURN {
            return None;
        }
        let de = self.estimate_rate * delta + self.estimate_floor;
        let ds = self.f2 * de + self.b * delta;
        let dr = (self.slope_hi + ds) * de + self.a * delta;
        let slope_lo = self.slope_lo - ds;
        if slope_lo.is_nan() || slope_lo <= 0.0 {
            return None;
        }
        let inv = 1.0 / slope_lo;
        let eta_new = (self.residual_hi + dr) * inv;
        let h = self.f2 * eta_new * inv;
        if !(eta_new <= CUT_SHORT_STEP && h <= CUT_SHORT_H) {
            return None;
        }
        let bound = de
            + (dr + self.eta * ds + 2e-13 * self.magnitude) * inv
            + 2.5 * self.f2 * eta_new * eta_new * inv
            + self.floor
            + 1e-9 * eta_new;
        bound.is_finite().then_some(bound)
    }
}

/// `θi = θ0 + (ω0 + ωi) Δt / 2` (paper, after eq. 3), as the solves return it.
pub fn theta_i(input: &ImpactInput, omega_i_rad_s: f64) -> f64 {
    input.theta0_rad + (input.omega0_rad_s + omega_i_rad_s) * input.impact_duration_s / 2.0
}

/// The leans `θ0` in `[lo, hi]` at which `ωi = 0` solves eq. 3 (`input`'s
/// own `θ0` is ignored), in increasing order, NaN for none: where the
/// `paper` rule's margin jumps (docs/model.md §3.6, §4.2).
///
/// Eq. 3 at `ωi = 0` is `Icm ω0 + a cos φ + b sin φ = 0`
/// (`zero_spin_terms`: `a = −m r vx0`, `b = m r (g Δt − vy0)`,
/// `φ = θ0 + ω0 Δt/4`), that is `R sin(φ + α) = −Icm ω0` with
/// `R = hypot(a, b)`, `α = atan2(a, b)`: `φ = asin(−Icm ω0 / R) − α` or
/// `π − asin(−Icm ω0 / R) − α`, each modulo 2π. A range shorter than 2π
/// holds at most one of each family.
pub fn zero_spin_leans(input: &ImpactInput, lo: f64, hi: f64) -> [f64; 2] {
    let (spin, a, b) = zero_spin_terms(input);
    let ratio = -spin / a.hypot(b);
    let mut out = [f64::NAN; 2];
    // False for NaN as well.
    let solvable = ratio.abs() <= 1.0 && hi - lo < std::f64::consts::TAU;
    if !solvable {
        return out;
    }
    let (alpha, base) = (a.atan2(b), ratio.asin());
    let shift = input.omega0_rad_s * input.impact_duration_s / 4.0;
    let tau = std::f64::consts::TAU;
    for (k, phi) in [base - alpha, std::f64::consts::PI - base - alpha]
        .into_iter()
        .enumerate()
    {
        // θ0 = φ − ω0 Δt/4, brought into [lo, lo + 2π).
        let theta = phi - shift;
        let theta = theta - tau * ((theta - lo) / tau).floor();
        if theta <= hi {
            out[k] = theta;
        }
    }
    if out[1] < out[0] || out[0].is_nan() {
        out.swap(0, 1);
    }
    out
}

/// Safeguarded Newton inside a bracket grown from `guess`: the fallback when
/// plain Newton wanders.
fn bracketed(input: &ImpactInput, frame: &Frame, guess: f64) -> Option<f64> {
    let f = |w: f64| trial(input, frame, w).residual;
    let mut half = 0.5;
    let (mut lo, mut hi);
    loop {
        lo = guess - half;
        hi = guess + half;
        if f(lo) <= 0.0 && f(hi) >= 0.0 {
            break;
        }
        half *= 2.0;
        if half > MAX_BRACKET_HALF_WIDTH {
            return None;
        }
    }
    let mut w = 0.5 * (lo + hi);
    for _ in 0..200 {
        let t = trial(input, frame, w);
        if t.residual == 0.0 {
            return Some(w);
        }
        if t.residual > 0.0 {
            hi = w;
        } else {
            lo = w;
        }
        let newton = if t.slope > 0.0 {
            w - t.residual / t.slope
        } else {
            f64::NAN
        };
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - w).abs() <= NEWTON_TOL * (1.0 + w.abs())
            || hi - lo <= NEWTON_TOL * (1.0 + w.abs())
        {
            return Some(next);
        }
        w = next;
    }
    None
}

fn finish(t: Trial, omega_i: f64) -> Impact {
    Impact {
        omega_i_rad_s: omega_i,
        theta_i_rad: t.theta_i,
        theta_avg_rad: t.theta_avg,
        vx_i_m_s: t.vx_i,
        vy_i_m_s: t.vy_i,
        impulse_x_n_s: t.jx,
        impulse_y_n_s: t.jy,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_double(theta0: f64) -> ImpactInput {
        // Tables 1–2 (docs/model.md §7), Icm at Imax with r from the Fig. 3 curve.
        ImpactInput {
            mass_kg: 72.5227,
            icm_kg_m2: 13.05,
            r_m: 0.88,
            gravity_m_s2: 9.81,
            impact_duration_s: 0.04,
            vx0_m_s: 2.44,
            vy0_m_s: -6.51,
            theta0_rad: theta0,
            omega0_rad_s: 123.67 / 13.05,
        }
    }

    /// The closed form of the leans where `ωi = 0` (docs/model.md §3.6):
    /// at each lean returned, `ωi = 0` zeroes the eq. 3 residual (to 1e-12
    /// of `Icm |ω0|`, the size of its terms, a few hundred ulps) and the
    /// solver's physical root is 0 to 1e-9 rad/s (its convergence is
    /// 1e-14, the root's slope in θ0 about 5 rad/s per rad and the lean
    /// rounded to 1e-16 rad); the sign of `ωi` changes across each lean; and
    /// on the paper-double input exactly one lies in [−1.5, 1.5] (at about
    /// −0.08 rad, docs/model.md §3.6). Over the varied inputs, a lean is
    /// found wherever the roots at the ends of 0.01 rad steps change sign.
    #[test]
    fn zero_spin_leans_zero_the_residual_at_rest() {
        let leans = zero_spin_leans(&paper_double(0.0), -1.5, 1.5);
        assert!(leans[0].is_finite() && leans[1].is_nan(), "{leans:?}");
        assert!((-0.2..0.0).contains(&leans[0]), "{leans:?}");
        let mut checked = 0;
        for base in std::iter::once(paper_double(0.0)).chain(varied_inputs(200)) {
            let leans = zero_spin_leans(&base, -1.5, 1.5);
            let scale = base.icm_kg_m2 * base.omega0_rad_s.abs();
            for &lean in leans.iter().filter(|x| x.is_finite()) {
                let at = |theta0_rad| ImpactInput { theta0_rad, ..base };
                assert!(
                    residual(&at(lean), 0.0).abs() <= 1e-12 * scale,
                    "{base:?} {lean}"
                );
                let Some(root) = solve(&at(lean)) else {
                    continue;
                };
                if root.omega_i_rad_s.abs() > 1e-3 {
                    // Another root is the physical one here: not a jump.
                    continue;
                }
                assert!(root.omega_i_rad_s.abs() < 1e-9, "{base:?} {lean} {root:?}");
                let side = |t: f64| solve(&at(t)).map(|r| r.omega_i_rad_s.signum());
                assert_ne!(side(lean - 1e-6), side(lean + 1e-6), "{base:?} {lean}");
                checked += 1;
            }
            let roots: Vec<Option<f64>> = (0..=300)
                .map(|k| {
                    solve(&ImpactInput {
                        theta0_rad: -1.5 + 0.01 * f64::from(k),
                        ..base
                    })
                })
                .map(|r| r.map(|r| r.omega_i_rad_s))
                .collect();
            for (k, w) in roots.windows(2).enumerate() {
                if let [Some(a), Some(b)] = *w {
                    if a.signum() != b.signum() && (a - b).abs() < 1.0 {
                        let (lo, hi) = (-1.5 + 0.01 * k as f64, -1.5 + 0.01 * (k + 1) as f64);
                        assert!(
                            leans.iter().any(|&x| (lo - 1e-9..=hi + 1e-9).contains(&x)),
                            "{base:?}: ωi changes sign in [{lo}, {hi}] but leans are {leans:?}"
                        );
                    }
                }
            }
        }
        assert!(checked > 50, "{checked} leans checked");
    }

    /// Inputs over and beyond the paper dismounts' ranges (Tables 1–2):
    /// leans ±0.7 rad, `ω0` 4…22 rad/s either way, take-off velocities
    /// ±3 and −9…+1 m/s, mass 40…90 kg, `Icm` 3…16 kg m², `r` 0.6…1.0 m,
    /// `Δt` 0.02…0.08 s; drawn by a fixed linear congruential sequence.
    fn varied_inputs(n: usize) -> Vec<ImpactInput> {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move |lo: f64, hi: f64| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
        };
        (0..n)
            .map(|_| {
                let sign = if next(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
                ImpactInput {
                    mass_kg: next(40.0, 90.0),
                    icm_kg_m2: next(3.0, 16.0),
                    r_m: next(0.6, 1.0),
                    gravity_m_s2: 9.81,
                    impact_duration_s: next(0.02, 0.08),
                    vx0_m_s: next(-3.0, 3.0),
                    vy0_m_s: next(-9.0, 1.0),
                    theta0_rad: next(-0.7, 0.7),
                    omega0_rad_s: sign * next(4.0, 22.0),
                }
            })
            .collect()
    }

    /// The closed form that `estimate_error_bound` rests on,
    /// `f(ω) = Icm (ω − ω0) + m r² ω cos(α + ε) + m r (vx0 cos(φ + ε) − c sin(φ + ε))`,
    /// is the residual of `trial` (the equations of eqs. 1–3 with the
    /// feet-stop conditions). Both are sums of terms up to about 10³ N m s,
    /// so they agree to rounding: 1e-11 N m s.
    #[test]
    fn residual_closed_form_is_the_trials() {
        for input in varied_inputs(2000) {
            let ImpactInput {
                mass_kg: m,
                icm_kg_m2: icm,
                r_m: r,
                gravity_m_s2: g,
                impact_duration_s: dt,
                vx0_m_s: vx0,
                vy0_m_s: vy0,
                theta0_rad: th0,
                omega0_rad_s: w0,
            } = input;
            let phi = th0 + w0 * dt / 4.0;
            let c = g * dt - vy0;
            for w in [-6.0, -1.0, 0.0, 0.3, 2.5, 8.0] {
                let eps = w * dt / 4.0;
                let closed = icm * (w - w0)
                    + m * r * r * w * (w0 * dt / 4.0 + eps).cos()
                    + m * r * (vx0 * (phi + eps).cos() - c * (phi + eps).sin());
                approx::assert_abs_diff_eq!(residual(&input, w), closed, epsilon = 1e-11);
            }
        }
    }

    /// `estimate_error_bound` bounds how far the root that the full solve
    /// returns lies from the rigid-body estimate, and `AtEstimate::near_bound`
    /// how far a lean 1e-12…1e-3 rad away has its root from it, on every
    /// input of [`varied_inputs`] where they answer; and they answer for
    /// most (measured: 78 % of the inputs, and 86 % of the neighbouring
    /// leans asked; the paper dismounts' are answered more often, about
    /// 90 %). The least room left under the bound (without its 1e-9 rad/s
    /// of rounding allowance) was 2.8e-11 rad/s: the bound is sharp to first
    /// order in `ε`, since `f(ê) ≈ −m r ε K1`.
    #[test]
    fn estimate_bounds_hold() {
        let (mut asked, mut answered, mut near_answered) = (0u32, 0u32, 0u32);
        let mut tightest = f64::INFINITY;
        for input in varied_inputs(20_000) {
            let qtc = quarter_turn_cos(&input);
            let frame = Frame::new(&input);
            let guess = estimate_with(&input, &frame, qtc);
            let Some((root, _)) = post_impact_state_with(&input, None, qtc) else {
                continue;
            };
            asked += 1;
            let Some((bound, at)) = estimate_error_bound(&input, &frame, qtc, guess) else {
                continue;
            };
            answered += 1;
            let error = (root - guess).abs();
            assert!(error <= bound, "{input:?}: |{root} − {guess}| > {bound}");
            tightest = tightest.min(bound - error);
            for delta in [1e-12, -1e-9, 1e-6, -1e-5, 1e-4, -3e-4, 1e-3] {
                let moved = ImpactInput {
                    theta0_rad: input.theta0_rad + delta,
                    ..input
                };
                let Some((root, _)) = post_impact_state_with(&moved, None, qtc) else {
                    continue;
                };
                if let Some(near) = at.near_bound(&input, qtc, delta) {
                    near_answered += 1;
                    let error = (root - guess).abs();
                    assert!(error <= near, "{input:?} δ {delta}: {error} > {near}");
                }
            }
        }
        assert!(asked > 19_000, "{asked}");
        assert!(
            f64::from(answered) > 0.7 * f64::from(asked),
            "{answered} of {asked}"
        );
        assert!(
            f64::from(near_answered) > 0.8 * 7.0 * f64::from(answered),
            "{near_answered} of {}",
            7 * answered
        );
        eprintln!("answered {answered} of {asked}, near {near_answered}; least slack {tightest:e}");
    }

    #[test]
    fn analytic_slope_matches_finite_difference() {
        let input = paper_double(-0.1);
        for w in [-3.0, -0.5, 0.0, 0.7, 4.0] {
            let h = 1e-6;
            let fd = (residual(&input, w + h) - residual(&input, w - h)) / (2.0 * h);
            // Central difference error is O(h²·f''') ≈ 1e-9 here; 1e-6 relative is ample.
            let slope = trial(&input, &Frame::new(&input), w).slope;
            approx::assert_relative_eq!(slope, fd, max_relative = 1e-6);
        }
    }
}
