//! How a landing ends (docs/model.md §6.7): [`Outcome`], exactly the full
//! solve's verdict, decided early from a cut-short impact solve where the
//! margin's bound allows, or from a neighbouring lean's anchor.

use super::*;

/// How one landing ends, for the planner's failure split
/// (`plan::failure`): [`Touchdown::outcome`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Balances (margin > 0).
    Stuck,
    /// Inside the model's domain and does not balance; falls forward (past
    /// the toe), as the failing slack says.
    FallsForward,
    /// The same, falling backward (past the heel).
    FallsBackward,
    /// Outside the model's domain (`|θ0| ≥ π/2`, or `|θi| ≥ π/2` after
    /// impact), leaning forward (`θ < 0`): a fall that way.
    OutsideForward,
    /// The same, leaning backward (`θ ≥ 0`).
    OutsideBackward,
    /// A fall with no direction: `θ0` NaN, a touchdown number not finite,
    /// no impact root, or a margin that is not finite.
    Undefined,
}

impl Outcome {
    /// Balances.
    pub fn sticks(self) -> bool {
        self == Outcome::Stuck
    }

    /// A fall inside the model's domain, backward (past the heel) or not.
    pub fn falls(backward: bool) -> Outcome {
        if backward {
            Outcome::FallsBackward
        } else {
            Outcome::FallsForward
        }
    }

    /// A fall outside the model's domain, leaning backward or not.
    pub fn outside(backward: bool) -> Outcome {
        if backward {
            Outcome::OutsideBackward
        } else {
            Outcome::OutsideForward
        }
    }
}

/// The verdict of [`Touchdown::outcome`] from the slacks `s` and margin `m`
/// at an iterate, each within `tol` of its value at the full solve's root;
/// `None` when they cannot tell.
fn judge_outcome(s: &Slacks, m: f64, tol: f64) -> Option<Outcome> {
    if m > tol {
        Some(Outcome::Stuck)
    } else if m < -tol && (s.stop - s.other).abs() > 2.0 * tol {
        Some(Outcome::falls(s.falls_backward()))
    } else {
        None
    }
}

/// The change of lean (rad) up to which [`Touchdown::outcome_near`] judges
/// from an estimate's anchor with one bound, computed once: the leans of
/// one body configuration that the planner evaluates together lie within
/// about 1e-5 rad of each other.
const NEAR_CAP: f64 = 1e-4;

/// Where a cut-short solve stands when it is offered an answer.
#[derive(Clone, Copy)]
struct Iterate<'a> {
    theta_i: f64,
    omega_i: f64,
    /// Where the solve stands, when this is its estimate or its first
    /// iterate.
    first: Option<&'a impact::Early>,
}

/// What the solve of one lean, decided at its estimate or its first
/// iterate, leaves for judging a neighbouring lean of the same touchdown
/// ([`Touchdown::outcome_near`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Anchor {
    theta0_rad: f64,
    first: impact::Early,
    /// What bounds the solves of neighbouring leans, once asked for.
    near: Near,
    /// The estimate or first iterate, and its post-impact lean.
    omega_i: f64,
    theta_i: f64,
    /// The slacks and margin there.
    slacks: Slacks,
    margin: f64,
}

/// An anchor's bound for neighbouring leans, computed when first asked for.
#[derive(Debug, Clone, Copy)]
enum Near {
    Unasked,
    /// From a first trial: the parts that do not depend on the change of
    /// lean.
    Trial(impact::Neighbourhood),
    /// From an estimate: the bound for every change of lean up to
    /// [`NEAR_CAP`] (`None`: it does not hold).
    Capped(Option<f64>),
}

#[cfg(test)]
impl Anchor {
    /// The anchor is a first iterate (not an estimate).
    pub(super) fn at_first_iterate(&self) -> bool {
        matches!(self.first, impact::Early::FirstTrial(_))
    }
}

impl Touchdown {
    /// Whether the landing at `θ0` balances: exactly
    /// `self.margin(θ0, None).margin_j > 0.0`, in fewer impact trials.
    ///
    /// The verdict of a Monte Carlo sample needs only the margin's sign. The
    /// cold solve is offered an answer after each Newton step
    /// (`impact::cold_root_or`), with a bound `d` on the distance from the
    /// current iterate `ω` to the root the full solve would return. The
    /// margin at `ω` decides when it is farther from 0 than the margin can
    /// move over `[ω − d, ω + d]`: along that segment
    /// `θi = θ0 + (ω0 + ω) Δt / 2`, and every slack of [`BalanceBody::margin`]
    /// changes at most by `Ia |ω| + m g (r + dt + dh) Δt / 2` per rad/s
    /// (`∂K/∂ω = Ia ω`, `|∂V_toe/∂θ| ≤ m g (r + dt)`, `|∂V_heel/∂θ| ≤
    /// m g (r + dh)`; the slacks are continued across the static edges, so
    /// their minimum is Lipschitz with that constant). Added to that is
    /// 1e-12 of the energies involved for rounding in either evaluation
    /// (some 10⁴ units in the last place). The segment must not contain
    /// `ω = 0` (where the `paper` rule switches foot) and must keep
    /// `|θi| < π/2`; otherwise, or when the margin is within the bound of 0,
    /// the solve goes on, to the full solve's root at the latest, and the
    /// verdict is then [`Touchdown::margin`]'s own.
    pub fn balances(&self, theta0_rad: f64) -> bool {
        let upright = theta0_rad.abs() < FRAC_PI_2;
        if !self.finite || !upright {
            return false;
        }
        let input = self.impact_input(theta0_rad);
        let judge = |_: &Slacks, m: f64, tol: f64, _: Iterate| (m.abs() > tol).then_some(m > 0.0);
        match self.cut_short(&input, judge) {
            Ok(verdict) => verdict,
            Err(root) => self.sample(&input, root).margin_j > 0.0,
        }
    }

    /// How the landing at `θ0` ends: exactly [`Touchdown::outcome_full`],
    /// in fewer impact trials (the certificate of [`Touchdown::balances`];
    /// a fall's direction is decided early only when the two slacks of
    /// [`BalanceBody::slacks`] differ by more than twice the margin's
    /// bound, since each moves by at most that bound).
    pub fn outcome(&self, theta0_rad: f64) -> Outcome {
        if !(self.finite && theta0_rad.abs() < FRAC_PI_2) {
            return self.outcome_full(theta0_rad);
        }
        let input = self.impact_input(theta0_rad);
        let judge = |s: &Slacks, m: f64, tol: f64, _: Iterate| judge_outcome(s, m, tol);
        match self.cut_short(&input, judge) {
            Ok(outcome) => outcome,
            Err(root) => self.outcome_of_root(&input, root),
        }
    }

    /// [`Touchdown::outcome`], leaving in `anchor` what its solve offers for
    /// judging a neighbouring lean of this touchdown
    /// ([`Touchdown::outcome_near`]) when it was decided at its estimate or
    /// its first iterate; `anchor` is left as it was otherwise. (Written in
    /// place: the anchor is large, and returning it would copy it.)
    pub(crate) fn outcome_anchored(&self, theta0_rad: f64, anchor: &mut Option<Anchor>) -> Outcome {
        if !(self.finite && theta0_rad.abs() < FRAC_PI_2) {
            return self.outcome_full(theta0_rad);
        }
        let input = self.impact_input(theta0_rad);
        let judge = |s: &Slacks, m: f64, tol: f64, at: Iterate| {
            let outcome = judge_outcome(s, m, tol)?;
            if let Some(first) = at.first {
                *anchor = Some(Anchor {
                    theta0_rad,
                    first: *first,
                    near: Near::Unasked,
                    omega_i: at.omega_i,
                    theta_i: at.theta_i,
                    slacks: *s,
                    margin: m,
                });
            }
            Some(outcome)
        };
        match self.cut_short(&input, judge) {
            Ok(decided) => decided,
            Err(root) => self.outcome_of_root(&input, root),
        }
    }

    /// [`Touchdown::outcome`] at `θ0`, judged without an impact trial from
    /// the estimate or first iterate of a neighbouring lean's solve
    /// (`anchor`, of this touchdown), or `None` when that cannot decide;
    /// exactly [`Touchdown::outcome_full`] when `Some` (docs/model.md §6.7).
    ///
    /// [`impact::bounds::AtEstimate::near_bound`] or
    /// [`impact::Neighbourhood::bound`] bounds by `d` how far the root of
    /// `θ0`'s own solve lies from the anchor's iterate `ω`. The post-impact
    /// lean at that root lies within `|δ| + d Δt/2` of the anchor's `θi`
    /// (`δ` the change of lean), so each slack at the root lies within
    /// `Ia (|ω| + d) d + m g (r + dt + dh) (|δ| + d Δt/2)` of the anchor's
    /// (the Lipschitz constants of [`Touchdown::balances`]), plus the same
    /// rounding allowance; the verdict is then the anchor's slacks judged
    /// against that bound, as [`Touchdown::outcome`] judges its own.
    pub(crate) fn outcome_near(&self, anchor: &mut Anchor, theta0_rad: f64) -> Option<Outcome> {
        if !(self.finite && theta0_rad.abs() < FRAC_PI_2) {
            return None;
        }
        let input = self.impact_input(anchor.theta0_rad);
        let delta = theta0_rad - anchor.theta0_rad;
        let d = match anchor.first {
            impact::Early::FirstTrial(first) => match &anchor.near {
                Near::Trial(near) => near.bound(delta)?,
                _ => {
                    let near = first.neighbourhood(&input);
                    anchor.near = Near::Trial(near);
                    near.bound(delta)?
                }
            },
            // The bound grows with |δ|: one bound serves every lean within
            // the cap. Where it fails, the lean is solved (trying its own
            // δ's bound as well recovers a few leans but costs more than it
            // saves: 1.3 M instructions more on paper-double's plan).
            impact::Early::Estimate(at) if delta.abs() <= NEAR_CAP => match anchor.near {
                Near::Capped(d) => d?,
                _ => {
                    let d = at.near_bound(&input, self.quarter_turn_cos, NEAR_CAP);
                    anchor.near = Near::Capped(d);
                    d?
                }
            },
            impact::Early::Estimate(at) => at.near_bound(&input, self.quarter_turn_cos, delta)?,
        };
        let theta_i = anchor.theta_i.abs().max((anchor.theta_i + delta).abs());
        let tol = self.allowance(&input, theta_i, anchor.omega_i, d)?
            + self.body.weight_n * self.feet() * delta.abs();
        judge_outcome(&anchor.slacks, anchor.margin, tol)
    }

    /// `r + dt + dh` (m): the reach of the ankle torque's energy terms.
    pub(super) fn feet(&self) -> f64 {
        self.body.r_m + self.body.toe_m + self.body.heel_m
    }

    /// The bound on how far the slacks at a root within `d` of `ω` can lie
    /// from those at `(θi, ω)` (`|θi|` the largest lean in question), with
    /// the rounding allowance ([`Touchdown::balances`]); `None` when the
    /// segment may contain `ω = 0` or leave `|θi| < π/2`.
    fn allowance(&self, input: &ImpactInput, theta_i: f64, omega_i: f64, d: f64) -> Option<f64> {
        let half_dt = input.impact_duration_s / 2.0;
        if omega_i.abs() <= d || theta_i.abs() + d * half_dt + 1e-12 >= FRAC_PI_2 {
            return None;
        }
        let b = &self.body;
        let feet = self.feet();
        let lipschitz = b.ia_kg_m2 * (omega_i.abs() + d) + b.weight_n * feet * half_dt;
        let energies = b.kinetic(omega_i.abs() + d) + b.weight_n * feet * (theta_i.abs() + 4.0);
        Some(lipschitz * d + 1e-12 * energies)
    }

    /// How the landing at `θ0` ends, from the full evaluation (the
    /// reference [`Touchdown::outcome`] is tested against): outside the
    /// model's domain by the lean that left it (`|θ0| ≥ π/2`, or `|θi| ≥
    /// π/2` after impact), [`Outcome::Undefined`] without a lean (`θ0` NaN,
    /// a touchdown number not finite, no impact root, a margin not finite),
    /// else stuck iff the margin is positive, or falling the way the failing
    /// slack says ([`Slacks::falls_backward`]).
    pub fn outcome_full(&self, theta0_rad: f64) -> Outcome {
        if theta0_rad.is_nan() {
            return Outcome::Undefined;
        }
        if theta0_rad.abs() >= FRAC_PI_2 {
            return Outcome::outside(theta0_rad >= 0.0);
        }
        if !self.finite {
            return Outcome::Undefined;
        }
        let input = self.impact_input(theta0_rad);
        let root = impact::post_impact_state_with(&input, None, self.quarter_turn_cos).map(|s| s.0);
        self.outcome_of_root(&input, root)
    }

    /// [`Touchdown::outcome_full`] once the impact root is known.
    fn outcome_of_root(&self, input: &ImpactInput, omega_i: Option<f64>) -> Outcome {
        let Some(omega_i) = omega_i else {
            return Outcome::Undefined;
        };
        let theta_i = impact::theta_i(input, omega_i);
        if theta_i.is_nan() {
            return Outcome::Undefined;
        }
        if theta_i.abs() >= FRAC_PI_2 {
            return Outcome::outside(theta_i >= 0.0);
        }
        let s = self.body.slacks(self.rule, theta_i, omega_i);
        let m = s.margin();
        if !m.is_finite() {
            Outcome::Undefined
        } else if m > 0.0 {
            Outcome::Stuck
        } else {
            Outcome::falls(s.falls_backward())
        }
    }

    /// The cold impact solve of `input`, cut short once `judge` can answer
    /// from the margin at the current Newton iterate (docs of
    /// [`Touchdown::balances`]): `judge(slacks, m, tol)` is given the
    /// slacks and margin `m` at the iterate and a bound `tol` on how far
    /// the margin at the full solve's root can lie from `m`; `Err` with the
    /// full solve's root when it never answers.
    fn cut_short<R>(
        &self,
        input: &ImpactInput,
        mut judge: impl FnMut(&Slacks, f64, f64, Iterate) -> Option<R>,
    ) -> Result<R, Option<f64>> {
        let b = &self.body;
        let decide = |frame: &impact::Frame,
                      omega_i: f64,
                      d: f64,
                      first: Option<&impact::Early>|
         -> Option<R> {
            let theta_i = impact::theta_i(input, omega_i);
            let tol = self.allowance(input, theta_i, omega_i, d)?;
            // cos θi turned from the solve's frame: within a few units in
            // the last place of θi.cos(), far inside the rounding allowance.
            let cos_theta_i = frame.cos_theta_i(input, omega_i);
            let s = b.slacks_with_cos(self.rule, theta_i, omega_i, cos_theta_i);
            let m = s.margin();
            if !m.is_finite() {
                return None;
            }
            let at = Iterate {
                theta_i,
                omega_i,
                first,
            };
            judge(&s, m, tol, at)
        };
        impact::cold_root_or(input, self.quarter_turn_cos, decide)
    }
}
