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
//!
//! The solve itself (the rigid-body estimate, Newton, the bracketed
//! fallback; docs/model.md §2.4) is the submodule `root`'s job; the error
//! bounds that let a solve stop early or judge a neighbouring lean without
//! one (docs/model.md §4.5, §6.7), the submodule `bounds`'.

use serde::Serialize;

pub(crate) mod bounds;
mod root;

pub(crate) use bounds::{cold_root_or, lean_terms, Early, Neighbourhood};
pub(crate) use root::root_from_with_last;
pub use root::{
    post_impact_state, post_impact_state_with, quarter_turn_cos, solve, solve_from, zero_spin_leans,
};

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

/// `θi = θ0 + (ω0 + ωi) Δt / 2` (paper, after eq. 3), as the solves return it.
pub fn theta_i(input: &ImpactInput, omega_i_rad_s: f64) -> f64 {
    input.theta0_rad + (input.omega0_rad_s + omega_i_rad_s) * input.impact_duration_s / 2.0
}

#[cfg(test)]
mod tests {
    use super::bounds::estimate_error_bound;
    use super::root::estimate_with;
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
