//! The physical root of eq. 3 (docs/model.md §2.4): the rigid-body
//! estimate, plain Newton from it (or from a guess), the safeguarded
//! Newton inside a grown bracket when that wanders; and the leans where
//! `ωi = 0` is the root, in closed form.

use super::{small_turn, theta_i, trial, Frame, Impact, ImpactInput, Trial, SMALL_TURN};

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
pub(super) fn estimate_with(input: &ImpactInput, frame: &Frame, quarter_turn_cos: f64) -> f64 {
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
pub(super) const MAX_BRACKET_HALF_WIDTH: f64 = 20.0;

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
pub(super) const NEWTON_LAST_STEP: f64 = 1e-6;

/// The physical root `ωi`.
pub(super) fn root(input: &ImpactInput, frame: &Frame, guess: f64) -> Option<f64> {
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
pub(super) fn newton<R>(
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
