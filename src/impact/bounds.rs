//! Error bounds of the impact solve (docs/model.md §6.7, and §4.5 for the
//! margin's tangent): the residual's derivatives along the lean, the
//! Kantorovich bounds that let a cold solve stop at its estimate or after a
//! Newton step, and the bounds that judge a neighbouring lean of the same
//! touchdown from one solve.

use super::root::{estimate_with, newton, MAX_BRACKET_HALF_WIDTH};
use super::{Frame, ImpactInput, Trial};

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

/// Largest Kantorovich number `h = |f''|max · |step| / f'` at which a cold
/// solve is cut short ([`cold_root_or`]): at `h ≤ 0.1` the Newton steps
/// after this one shrink at least by 0.056, 0.0031, 1e-5 (Kantorovich's
/// majorant sequence), so from a step of at most 0.5 rad/s the fourth
/// further step is below [`NEWTON_LAST_STEP`].
///
/// [`NEWTON_LAST_STEP`]: super::root::NEWTON_LAST_STEP
const CUT_SHORT_H: f64 = 0.1;

/// The largest step (rad/s) after which a cold solve is cut short.
const CUT_SHORT_STEP: f64 = 0.5;

/// `F2`, a bound of `|f''(ω)|` for every `|ω| ≤ omega` and every lean,
/// from the closed form of [`trial`]'s residual
/// (`|vx''|, |vy''| ≤ r (Δt + |ω| Δt²/4)`, `|vx'|, |vy'| ≤ r (1 + |ω| Δt/2)`,
/// `θi' = Δt/2`, `θavg' = Δt/4`): the curvature that
/// [`newton_error_bound`] and [`Neighbourhood::bound`] allow for.
///
/// [`trial`]: super::trial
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
///
/// [`NEWTON_LAST_STEP`]: super::root::NEWTON_LAST_STEP
/// [`trial`]: super::trial
/// [`root`]: super::root::root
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
///
/// [`trial`]: super::trial
/// [`root`]: super::root::root
pub(super) fn estimate_error_bound(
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
///
/// [`post_impact_state_with`]: super::post_impact_state_with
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
    ///
    /// [`trial`]: super::trial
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
