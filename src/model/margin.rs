//! The balance margin of one touchdown along the lean (docs/model.md
//! §3.6): its samples on the window search's hot path, and its tangent with
//! an error bound (docs/model.md §4.5, "Edges").

use super::*;

/// A margin evaluation on the hot path of the window search.
#[derive(Debug, Clone, Copy)]
pub struct MarginSample {
    /// Signed balance margin (J); −∞ outside the model's domain.
    pub margin_j: f64,
    /// The impact root `ωi` (rad/s) found on the way, NaN if none: the warm
    /// start for a nearby `θ0`.
    pub omega_i_rad_s: f64,
}

/// The margin's tangent along `θ0` at a lean of [`Touchdown::margin_tangent`],
/// with what bounds its error: for every `|δ| ≤ reach`, the margin that
/// [`Touchdown::margin`] returns at `θ0 + δ` lies within
/// `curvature δ² + spread |δ| + floor` of `m + slope δ` (`m` the margin at
/// `θ0`; docs/model.md §4.5, "Edges").
#[derive(Debug, Clone, Copy)]
pub struct Tangent {
    /// `∂M/∂θ0` (J/rad), as computed.
    pub slope: f64,
    /// Half a bound on `|∂²M/∂θ0²|` over the reach (J/rad²).
    pub curvature: f64,
    /// A bound on how far the computed slope can lie from the true one (J/rad).
    pub spread: f64,
    /// Both margins' rounding (J).
    pub floor: f64,
    /// The changes of lean covered (rad).
    pub reach: f64,
}

/// How far from its lean a [`Tangent`] is offered for (rad): the band's
/// edge predictions lie far closer than this to the edges.
pub const TANGENT_REACH_RAD: f64 = 1e-6;

/// The sample of a state outside the model's domain.
const FALL: MarginSample = MarginSample {
    margin_j: f64::NEG_INFINITY,
    omega_i_rad_s: f64::NAN,
};

impl Touchdown {
    /// Balance margin (J) at `θ0`, starting the impact solve from `guess`
    /// (`None`: the rigid-body estimate). A state outside the model's domain
    /// (the model module's docs) is a fall with margin −∞.
    pub fn margin(&self, theta0_rad: f64, guess: Option<f64>) -> MarginSample {
        // False for NaN as well.
        let upright = theta0_rad.abs() < FRAC_PI_2;
        if !self.finite || !upright {
            return FALL;
        }
        let input = self.impact_input(theta0_rad);
        self.sample(
            &input,
            impact::post_impact_state_with(&input, guess, self.quarter_turn_cos).map(|s| s.0),
        )
    }

    /// [`Touchdown::margin`] (the same bits), with the margin's tangent along
    /// `θ0` when its bound holds (docs/model.md §4.5, "Edges"): the band
    /// refines an edge from one evaluation with it.
    ///
    /// With the impact root `ωi(θ0)` (eqs. 1–3) and `θi = θ0 + (ω0 + ωi) Δt/2`,
    /// the margin is one slack `s(θi, ωi)` near `θ0` (the smaller one, when
    /// the other stays larger over the reach, and in one branch of each,
    /// `BalanceBody::slack_slopes`), so
    /// `M' = s_θ θi' + s_ω ωi'`, `ωi' = −f_θ / f_ω`, `θi' = 1 + ωi' Δt/2`.
    /// The bounds, with `A` and `F2` of `impact::lean_terms`
    /// (`|f_θ|, |f_θθ| ≤ A`, `|f_θω| ≤ A Δt/4`, `|f_ωω| ≤ F2`) and `S` a lower
    /// bound of `f_ω` on `ωi ± D`: `|ωi'| ≤ Ω' = A/S`, `|θi'| ≤ Θ' = 1 + Ω' Δt/2`,
    /// `|ωi''| ≤ Ω'' = (A + 2 A Δt/4 Ω' + F2 Ω'²)/S`, and
    /// `|M''| ≤ m g r Θ'² + Ia Ω'² + (S_θ Δt/2 + S_ω) Ω''` with
    /// `S_θ = m g (r + max(dt, dh))`, `S_ω = Ia (|ωi| + D)`. The slope is
    /// computed from the last Newton trial, at most `2 |step|` from the root;
    /// its error is bounded by the same terms' `ω`-derivatives times that.
    /// Rounding is allowed 1e-12 of the energies involved for each of the
    /// two margins (twice the early verdicts' allowance for one pair of
    /// evaluations); this also covers the computed roots' own error (about
    /// 1e-14 rad/s after Newton's last step, some 3e-11 J, under 1 % of it).
    pub fn margin_tangent(
        &self,
        theta0_rad: f64,
        guess: Option<f64>,
    ) -> (MarginSample, Option<Tangent>) {
        let upright = theta0_rad.abs() < FRAC_PI_2;
        if !self.finite || !upright {
            return (FALL, None);
        }
        let input = self.impact_input(theta0_rad);
        let frame = impact::Frame::new(&input);
        let (root, last) =
            impact::root_from_with_last(&input, &frame, guess, self.quarter_turn_cos);
        let (sample, at) = self.sample_slacks(&input, root);
        let tangent = match (root, last, at) {
            (Some(w), Some((t, step)), Some((theta_i, slacks))) => {
                // `sin θi` turned from the frame (a few units in the last
                // place): it only enters the slope.
                let sin_i = frame.sin_theta_i(&input, w);
                self.tangent(&input, w, theta_i, sin_i, &slacks, &t, step)
            }
            _ => None,
        };
        (sample, tangent)
    }

    /// The [`Tangent`] of [`Touchdown::margin_tangent`] at the root `w`
    /// (`θi`, its sine and slacks there), found by a Newton step `step` from
    /// the trial `t`.
    #[allow(clippy::too_many_arguments)]
    fn tangent(
        &self,
        input: &ImpactInput,
        w: f64,
        theta_i: f64,
        sin_i: f64,
        slacks: &Slacks,
        t: &impact::Trial,
        step: f64,
    ) -> Option<Tangent> {
        let b = &self.body;
        let reach = TANGENT_REACH_RAD;
        let half_dt = input.impact_duration_s / 2.0;
        // How far the trial, and every root within the reach, lie from `w`:
        // the root's own error is far below 1e-12 rad/s (`NEWTON_LAST_STEP`).
        let off = 2.0 * step.abs() + 1e-12;
        // `f_ω` on `ωi ± 1e-3` rad/s (checked below to cover the reach).
        let span = 1e-3;
        if off > span || off.is_nan() {
            return None;
        }
        // `F2` on every `ωi` within `off + span` of the trial's, itself within
        // `|step|` of `w`.
        let (a_bound, f2) = impact::lean_terms(input, w.abs() + 2.0 * span + off);
        // `f_ω` moves by at most `F2` per rad/s of `ωi` and by `A Δt/4` per
        // rad of lean (`|f_θω| ≤ A Δt/4`), over the reach and `off + span`.
        let slope_round = t.slope_rounding(input, w.abs() + off);
        let moved = f2 * (off + span) + a_bound * half_dt / 2.0 * reach + slope_round;
        let s_lo = t.slope() - moved;
        let s_hi = t.slope() + moved;
        if s_lo <= 0.0 || s_lo.is_nan() {
            return None;
        }
        let inv_s = 1.0 / s_lo;
        let w1 = a_bound * inv_s;
        let big_d = w1 * reach + off;
        if big_d > span || big_d.is_nan() {
            return None;
        }
        let th1 = 1.0 + w1 * half_dt;
        let w2 = (a_bound + 2.0 * a_bound * half_dt / 2.0 * w1 + f2 * w1 * w1) * inv_s;
        let s_theta = b.weight_n * (b.r_m + b.toe_m.max(b.heel_m));
        let s_omega = b.ia_kg_m2 * (w.abs() + big_d);
        let curvature = 0.5
            * (b.weight_n * b.r_m * th1 * th1
                + b.ia_kg_m2 * w1 * w1
                + (s_theta * half_dt + s_omega) * w2);
        // The slope's sensitivity to the `ωi` it is computed at.
        let dw1 = (a_bound * half_dt / 2.0 * s_hi + a_bound * f2) * inv_s * inv_s;
        let sensitivity = b.weight_n * b.r_m * half_dt * th1
            + s_theta * half_dt * dw1
            + b.ia_kg_m2 * w1
            + s_omega * dw1;
        // The domain and the branches must hold over the whole reach.
        let turn = th1 * reach + 1e-12;
        let (lo, hi) = (b.theta_f_min(), b.theta_f_max());
        if w.abs() <= big_d
            || theta_i.abs() + turn >= FRAC_PI_2
            || (theta_i - lo).abs() <= turn
            || (theta_i - hi).abs() <= turn
        {
            return None;
        }
        let slopes = b.slack_slopes(self.rule, theta_i, w, sin_i);
        let energies =
            b.kinetic(w.abs() + big_d) + b.weight_n * self.feet() * (theta_i.abs() + 4.0);
        let floor = 2e-12 * energies;
        // Each slack moves by at most `lipschitz · reach`: the smaller must
        // stay the smaller.
        let lipschitz = s_theta * th1 + s_omega * w1;
        let gap = (slacks.stop - slacks.other).abs();
        let needed = 2.0 * lipschitz * reach + floor;
        if gap <= needed || gap.is_nan() || needed.is_nan() {
            return None;
        }
        let (s_th, s_w) = if slacks.stop <= slacks.other {
            slopes[0]
        } else {
            slopes[1]
        };
        let dw = -t.lean_derivative(input) / t.slope();
        let slope = s_th * (1.0 + dw * half_dt) + s_w * dw;
        let spread = sensitivity * off + 1e-12 * slope.abs();
        let ok = [slope, curvature, spread, floor]
            .iter()
            .all(|x| x.is_finite());
        ok.then_some(Tangent {
            slope,
            curvature,
            spread,
            floor,
            reach,
        })
    }

    /// The margin sample of the impact root `omega_i` (`None`: no root).
    pub(super) fn sample(&self, input: &ImpactInput, omega_i: Option<f64>) -> MarginSample {
        self.sample_slacks(input, omega_i).0
    }

    /// [`Touchdown::sample`], with `θi` and the slacks there when the
    /// margin is finite (for [`Touchdown::margin_tangent`]).
    #[inline]
    fn sample_slacks(
        &self,
        input: &ImpactInput,
        omega_i: Option<f64>,
    ) -> (MarginSample, Option<(f64, Slacks)>) {
        let Some(omega_i) = omega_i else {
            return (FALL, None);
        };
        let theta_i = impact::theta_i(input, omega_i);
        if theta_i.abs() < FRAC_PI_2 {
            let slacks = self.body.slacks(self.rule, theta_i, omega_i);
            let m = slacks.margin();
            let sample = MarginSample {
                margin_j: if m.is_finite() { m } else { f64::NEG_INFINITY },
                omega_i_rad_s: omega_i,
            };
            (sample, m.is_finite().then_some((theta_i, slacks)))
        } else {
            // The root is still the best warm start for a neighbouring θ0.
            let sample = MarginSample {
                omega_i_rad_s: omega_i,
                ..FALL
            };
            (sample, None)
        }
    }
}
