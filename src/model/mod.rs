//! The whole landing: impact (eqs. 1–3) then balance (eqs. 4–5) for one
//! pre-impact state `(θ0, ω0)` of a problem.
//!
//! With constant flight angular momentum `H` the gymnast reaches `ω0` by
//! choosing `Icm = H / ω0` (paper, "Methods"), which fixes `r = r(Icm)`
//! (Fig. 3, the problem's `radius_curve`).
//!
//! # The model's domain
//!
//! Eqs. 1–5 describe a body standing on its feet: the CM above the ankle
//! before impact (`|θ0| < π/2`) and after it (`|θi| < π/2`, with
//! `θi = θ0 + (ω0 + ωi) Δt / 2`, paper after eq. 3), and an impact with a
//! physical root `ωi` (docs/model.md §2). A state outside that domain
//! is not a number the model can compute but a fall: its margin is −∞ (never a
//! large or NaN value that a search or a Monte Carlo count could take for a
//! landing), and [`Touchdown::assess`] names the reason ([`OutsideDomain`]).
//!
//! The margin and its tangent along the lean (docs/model.md §3.6, §4.5) are
//! the submodule `margin`'s job; the verdicts, a landing's [`Outcome`]
//! decided early where a bound allows (docs/model.md §6.7), the submodule
//! `outcome`'s.

use std::f64::consts::FRAC_PI_2;

use serde::Serialize;

use crate::balance::{BalanceBody, BalanceRule, Slacks};
use crate::impact::{self, ImpactInput};
use crate::problem::Problem;

mod margin;
mod outcome;

pub use margin::{MarginSample, Tangent, TANGENT_REACH_RAD};
pub use outcome::Outcome;

/// One touchdown configuration: a body shape (`Icm`, `r`) and a rotation rate,
/// with everything both phases need precomputed. `θ0` varies, the rest not.
#[derive(Debug, Clone, Copy)]
pub struct Touchdown {
    /// Pre-impact angular velocity `ω0` (rad/s), positive rotating backward.
    pub omega0_rad_s: f64,
    /// Moment of inertia about the CM at touchdown (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle to CM distance `r(Icm)` (m, Fig. 3).
    pub r_m: f64,
    /// The balance rule that decides the verdict.
    pub rule: BalanceRule,
    impact: ImpactInput,
    body: BalanceBody,
    /// `cos(ω0 Δt / 4)` of the impact estimate, which does not depend on
    /// `θ0` ([`impact::quarter_turn_cos`]).
    quarter_turn_cos: f64,
    /// Every number of `impact` and `body` is finite.
    finite: bool,
}

/// Why a state lies outside the model's domain, so that it counts as a fall
/// (module docs, "The model's domain").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum OutsideDomain {
    /// `θ0` or a number of the touchdown (`ω0`, `Icm`, `r`, velocities, body
    /// data) is not finite, or the body data give no static window
    /// (`dt > r` or `dh > r`).
    NonFinite,
    /// `|θ0| ≥ π/2`: the CM is not above the ankle at touchdown.
    PreImpactLean,
    /// Eqs. 1–3 have no physical root `ωi` (not met on validated problems).
    NoImpactRoot,
    /// `|θi| ≥ π/2`: the impact leaves the CM at or below the ankle.
    PostImpactLean,
}

impl OutsideDomain {
    /// The reason in words, for messages.
    pub fn describe(self) -> &'static str {
        match self {
            OutsideDomain::NonFinite => "a touchdown number is not finite",
            OutsideDomain::PreImpactLean => "|θ0| ≥ π/2: the CM is not above the ankle",
            OutsideDomain::NoImpactRoot => "the impact equations have no physical root",
            OutsideDomain::PostImpactLean => {
                "|θi| ≥ π/2 after impact: the CM is not above the ankle"
            }
        }
    }
}

/// Everything `landing evaluate` reports for one pre-impact state.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Evaluation {
    /// The balance rule applied.
    pub rule: BalanceRule,
    /// Pre-impact lean `θ0` (rad), positive leaning backward.
    pub theta0_rad: f64,
    /// Pre-impact angular velocity `ω0` (rad/s).
    pub omega0_rad_s: f64,
    /// Moment of inertia about the CM (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle to CM distance (m).
    pub r_m: f64,
    /// Post-impact angular velocity `ωi` (rad/s, eq. 3); NaN without an
    /// impact root.
    pub omega_i_rad_s: f64,
    /// Post-impact lean `θi` (rad); NaN without an impact root.
    pub theta_i_rad: f64,
    /// Horizontal impulse `Jx` (N s, eq. 2); NaN without an impact root.
    pub impulse_x_n_s: f64,
    /// Vertical impulse `Jy` (N s, eq. 1); NaN without an impact root.
    pub impulse_y_n_s: f64,
    /// Static window, fall-forward edge `−asin(dt/r)` (rad).
    pub theta_f_min_rad: f64,
    /// Static window, fall-backward edge `asin(dh/r)` (rad).
    pub theta_f_max_rad: f64,
    /// The landing balances (`margin_j > 0`).
    pub balanced: bool,
    /// Signed balance margin (J): see [`crate::balance`]; −∞ outside the
    /// model's domain (JSON `null`, with `outside_domain` saying why).
    pub margin_j: f64,
    /// Rest angle `θf` (rad), `None` where the body never comes to rest.
    pub theta_f_rad: Option<f64>,
    /// Why the state is a fall without a balance computation; `None` inside
    /// the model's domain.
    pub outside_domain: Option<OutsideDomain>,
}

/// A body shape at touchdown: `Icm`, `r = r(Icm)` and the balance body
/// (its static window), which do not depend on the rotation or the take-off
/// velocities.
#[derive(Debug, Clone, Copy)]
pub struct Shape {
    /// Moment of inertia about the CM (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle to CM distance `r(Icm)` (m, Fig. 3).
    pub r_m: f64,
    body: BalanceBody,
    /// `Icm`, `r`, the balance body's `Ia` and static window, and the
    /// problem's mass, gravity and impact duration are all finite.
    finite: bool,
}

impl Shape {
    /// The shape of `problem`'s gymnast at `icm_kg_m2`.
    pub fn new(problem: &Problem, icm_kg_m2: f64) -> Self {
        let g = &problem.gymnast;
        let r_m = g.radius_m(icm_kg_m2);
        let body = BalanceBody::new(
            g.mass_kg,
            icm_kg_m2,
            r_m,
            g.toe_m,
            g.heel_m,
            problem.model.gravity_m_s2,
        );
        let finite = [
            icm_kg_m2,
            r_m,
            g.mass_kg,
            problem.model.gravity_m_s2,
            problem.model.impact_duration_s,
            body.ia_kg_m2,
            body.theta_f_min(),
            body.theta_f_max(),
        ]
        .iter()
        .all(|x| x.is_finite());
        Shape {
            icm_kg_m2,
            r_m,
            body,
            finite,
        }
    }
}

impl Touchdown {
    /// The touchdown at body configuration `icm` rotating at `omega0`
    /// (independent: `H = icm · omega0` need not be the problem's).
    pub fn new(problem: &Problem, rule: BalanceRule, icm_kg_m2: f64, omega0_rad_s: f64) -> Self {
        Self::with_dismount(
            problem,
            rule,
            icm_kg_m2,
            omega0_rad_s,
            problem.dismount.vx0_m_s,
            problem.dismount.vy0_m_s,
        )
    }

    /// As [`Touchdown::new`] with other pre-impact CM velocities.
    pub fn with_dismount(
        problem: &Problem,
        rule: BalanceRule,
        icm_kg_m2: f64,
        omega0_rad_s: f64,
        vx0_m_s: f64,
        vy0_m_s: f64,
    ) -> Self {
        let shape = Shape::new(problem, icm_kg_m2);
        Self::with_shape(problem, rule, &shape, omega0_rad_s, vx0_m_s, vy0_m_s)
    }

    /// [`Touchdown::with_dismount`] for a body shape computed once
    /// ([`Shape::new`]): the same numbers, for many touchdowns of one shape.
    pub fn with_shape(
        problem: &Problem,
        rule: BalanceRule,
        shape: &Shape,
        omega0_rad_s: f64,
        vx0_m_s: f64,
        vy0_m_s: f64,
    ) -> Self {
        let g = &problem.gymnast;
        let Shape {
            icm_kg_m2,
            r_m,
            body,
            finite: shape_finite,
        } = *shape;
        let gravity = problem.model.gravity_m_s2;
        let finite =
            shape_finite && omega0_rad_s.is_finite() && vx0_m_s.is_finite() && vy0_m_s.is_finite();
        let impact = ImpactInput {
            mass_kg: g.mass_kg,
            icm_kg_m2,
            r_m,
            gravity_m_s2: gravity,
            impact_duration_s: problem.model.impact_duration_s,
            vx0_m_s,
            vy0_m_s,
            theta0_rad: 0.0,
            omega0_rad_s,
        };
        Touchdown {
            omega0_rad_s,
            icm_kg_m2,
            r_m,
            rule,
            impact,
            body,
            quarter_turn_cos: impact::quarter_turn_cos(&impact),
            finite,
        }
    }

    /// The touchdown reached from the problem's flight angular momentum:
    /// `Icm = H / ω0`.
    pub fn from_omega0(problem: &Problem, rule: BalanceRule, omega0_rad_s: f64) -> Self {
        let icm = problem.dismount.angular_momentum_kg_m2_s / omega0_rad_s;
        Self::new(problem, rule, icm, omega0_rad_s)
    }

    /// The pendulum of the balance phase (eqs. 4–5) for this body shape.
    pub fn body(&self) -> &BalanceBody {
        &self.body
    }

    /// Under `paper`, the leans `θ0` in `[lo, hi]` where the impact stops
    /// the rotation (`ωi = 0`, [`impact::zero_spin_leans`]), across which
    /// the margin jumps (docs/model.md §3.6), increasing, NaN for none;
    /// under `capture`, whose margin is continuous, none.
    ///
    /// Only `|θ0| < π/2` is searched: beyond it the landing is a fall
    /// whatever `ωi` ([`Touchdown::margin`]).
    pub fn jump_leans(&self, lo: f64, hi: f64) -> [f64; 2] {
        if self.rule != BalanceRule::Paper || !self.finite {
            return [f64::NAN; 2];
        }
        impact::zero_spin_leans(&self.impact, lo.max(-FRAC_PI_2), hi.min(FRAC_PI_2))
    }

    fn impact_input(&self, theta0_rad: f64) -> ImpactInput {
        ImpactInput {
            theta0_rad,
            ..self.impact
        }
    }

    /// Full evaluation at `θ0`; a state outside the model's domain is a fall
    /// (`balanced: false`, margin −∞) whose `outside_domain` says why, with the
    /// impact fields NaN where there is no impact root.
    pub fn assess(&self, theta0_rad: f64) -> Evaluation {
        let fall = |reason, imp: Option<&impact::Impact>| Evaluation {
            rule: self.rule,
            theta0_rad,
            omega0_rad_s: self.omega0_rad_s,
            icm_kg_m2: self.icm_kg_m2,
            r_m: self.r_m,
            omega_i_rad_s: imp.map_or(f64::NAN, |i| i.omega_i_rad_s),
            theta_i_rad: imp.map_or(f64::NAN, |i| i.theta_i_rad),
            impulse_x_n_s: imp.map_or(f64::NAN, |i| i.impulse_x_n_s),
            impulse_y_n_s: imp.map_or(f64::NAN, |i| i.impulse_y_n_s),
            theta_f_min_rad: self.body.theta_f_min(),
            theta_f_max_rad: self.body.theta_f_max(),
            balanced: false,
            margin_j: f64::NEG_INFINITY,
            theta_f_rad: None,
            outside_domain: Some(reason),
        };
        if !self.finite || !theta0_rad.is_finite() {
            return fall(OutsideDomain::NonFinite, None);
        }
        if theta0_rad.abs() >= FRAC_PI_2 {
            return fall(OutsideDomain::PreImpactLean, None);
        }
        let Some(imp) = impact::solve(&self.impact_input(theta0_rad)) else {
            return fall(OutsideDomain::NoImpactRoot, None);
        };
        let upright = imp.theta_i_rad.abs() < FRAC_PI_2;
        if !upright {
            return fall(OutsideDomain::PostImpactLean, Some(&imp));
        }
        let bal = self
            .body
            .evaluate(self.rule, imp.theta_i_rad, imp.omega_i_rad_s);
        if !bal.margin_j.is_finite() {
            return fall(OutsideDomain::NonFinite, Some(&imp));
        }
        Evaluation {
            balanced: bal.balanced,
            margin_j: bal.margin_j,
            theta_f_rad: bal.theta_f_rad,
            outside_domain: None,
            ..fall(OutsideDomain::NonFinite, Some(&imp))
        }
    }

    /// [`Touchdown::assess`], `None` only where the impact has no physical
    /// root (kept for the callers written before `assess`; new code should
    /// call `assess`, which reports that case too).
    pub fn evaluate(&self, theta0_rad: f64) -> Option<Evaluation> {
        let e = self.assess(theta0_rad);
        (e.outside_domain != Some(OutsideDomain::NoImpactRoot)).then_some(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::window::{window, WindowSettings};

    /// The touchdowns the outcome tests run on: both paper dismounts, both
    /// rules, `steps + 1` values of `ω0` over the problem's range (`Icm`
    /// from `H`), each with the take-off velocities changed by `dv`; with
    /// a label for messages.
    fn touchdowns(steps: u32, dv: &[(f64, f64)]) -> Vec<(String, Touchdown)> {
        let mut out = Vec::new();
        for name in ["paper-single", "paper-double"] {
            let problem = Problem::builtin(name).expect("built in");
            let (lo, hi) = problem.omega0_range();
            for rule in [BalanceRule::Capture, BalanceRule::Paper] {
                for k in 0..=steps {
                    let w0 = lo + (hi - lo) * f64::from(k) / f64::from(steps);
                    let icm = problem.dismount.angular_momentum_kg_m2_s / w0;
                    for &(dvx, dvy) in dv {
                        let d = &problem.dismount;
                        let td = Touchdown::with_dismount(
                            &problem,
                            rule,
                            icm,
                            w0,
                            d.vx0_m_s + dvx,
                            d.vy0_m_s + dvy,
                        );
                        out.push((format!("{name} {rule:?} ω0 {w0} Δv ({dvx}, {dvy})"), td));
                    }
                }
            }
        }
        out
    }

    /// docs/model.md §4.5, "Edges": wherever `margin_tangent` offers a
    /// tangent, the margin `margin` returns at `θ0 + δ` (|δ| ≤ reach) lies
    /// within the tangent's bound of `m + slope δ`. Tried at every lean of
    /// `leans_to_try` (window edges and fall switches 1e-15…1e-2 rad away,
    /// and a 0.01 rad grid) of 2 × 2 × 13 × 3 touchdowns, at 12 changes of
    /// lean from 1e-12 to 1e-6 rad either way, and at leans 1e-15…1e-4 rad
    /// either side of every kink (where the slacks cross) and every
    /// `ωi = 0` (where the rules switch branches and `paper` jumps) on
    /// ±0.6 rad. The bound is mostly its rounding floor (some 1e-9…1e-8 J),
    /// so it checks the derivative to about one part in 10⁴ (a slope scaled
    /// by 1 + 1e-4 fails; by 1 + 1e-6 it does not). The tangent must be
    /// refused within 1e-7 rad of every kink and `ωi = 0` (removing either
    /// guard makes the test fail), and offered at most other leans, since
    /// the band relies on it.
    #[test]
    fn tangent_bounds_hold() {
        let (mut asked, mut offered, mut checked) = (0u32, 0u32, 0u32);
        let (mut near_switches, mut refused_near) = (0u32, 0u32);
        // The leans of `leans_to_try`: asked, and given a tangent.
        let (mut asked_there, mut offered_there) = (0u32, 0u32);
        let mut worst = 0.0f64;
        for (label, td) in touchdowns(12, &[(0.0, 0.0), (0.3, -0.4), (-0.2, 0.5)]) {
            let (mut thetas, _, _) = leans_to_try(&td, 60);
            let there = thetas.len();
            // And around every kink (where the slacks cross) and every
            // `ωi = 0` (where both rules switch branches, and `paper`
            // jumps), found on a 0.005 rad grid: no tangent may reach across.
            let state = |t: f64| {
                let input = td.impact_input(t);
                let w = impact::post_impact_state(&input, None).map_or(f64::NAN, |s| s.0);
                let s = td.body.slacks(td.rule, impact::theta_i(&input, w), w);
                (s.stop - s.other, w)
            };
            let grid: Vec<f64> = (-120..=120).map(|j| f64::from(j) * 0.005).collect();
            let mut switches = Vec::new();
            for pair in grid.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                let ((ga, wa), (gb, wb)) = (state(a), state(b));
                if ga * gb < 0.0 {
                    let below = ga < 0.0;
                    switches.push(narrow(a, b, |m| (state(m).0 < 0.0) == below));
                }
                if wa * wb < 0.0 {
                    let below = wa < 0.0;
                    switches.push(narrow(a, b, |m| (state(m).1 < 0.0) == below));
                }
            }
            for &(a, b) in &switches {
                for e in -15..=-4 {
                    let dist = 10f64.powi(e);
                    thetas.extend([a - dist, b + dist]);
                }
                // Within 1e-7 rad of a switch the tangent's reach of 1e-6
                // rad crosses it: it must be refused.
                for t in [a - 1e-7, a - 1e-9, b + 1e-9, b + 1e-7] {
                    let (s, tangent) = td.margin_tangent(t, None);
                    if s.margin_j.is_finite() {
                        near_switches += 1;
                        assert!(tangent.is_none(), "{label} θ0 {t}: offered beside a switch");
                        refused_near += 1;
                    }
                }
            }
            for (k, t) in thetas.into_iter().enumerate() {
                let (s, tangent) = td.margin_tangent(t, None);
                assert_eq!(
                    s.margin_j.to_bits(),
                    td.margin(t, None).margin_j.to_bits(),
                    "{label} θ0 {t}"
                );
                if !s.margin_j.is_finite() {
                    continue;
                }
                asked += 1;
                asked_there += u32::from(k < there);
                let Some(tan) = tangent else { continue };
                offered += 1;
                offered_there += u32::from(k < there);
                assert!(tan.reach == TANGENT_REACH_RAD);
                for e in [-12, -10, -9, -8, -7, -6] {
                    for sign in [1.0, -1.0] {
                        let d = sign * 10f64.powi(e);
                        let m = td.margin(t + d, Some(s.omega_i_rad_s)).margin_j;
                        let tangent_value = s.margin_j + tan.slope * d;
                        let bound = tan.curvature * d * d + tan.spread * d.abs() + tan.floor;
                        let error = (m - tangent_value).abs();
                        assert!(
                            error <= bound,
                            "{label} θ0 {t} δ {d}: |{m} − {tangent_value}| > {bound} ({tan:?})"
                        );
                        worst = worst.max(error / bound);
                        checked += 1;
                    }
                }
            }
        }
        eprintln!(
            "tangent: {offered} of {asked} leans, {checked} checks, worst error/bound \
             {worst:.3}; refused at all {refused_near} leans within 1e-7 rad of a switch"
        );
        assert!(near_switches > 500, "{near_switches}");
        assert!(offered < asked, "{offered} of {asked}");
        // Offered at most of the other leans (the band relies on it).
        assert!(
            f64::from(offered_there) > 0.8 * f64::from(asked_there),
            "{offered_there} of {asked_there}"
        );
    }

    /// `[a, b]` halved 60 times around the point where `like_a` stops
    /// holding (it holds at `a`, not at `b`).
    fn narrow(mut a: f64, mut b: f64, like_a: impl Fn(f64) -> bool) -> (f64, f64) {
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if like_a(m) {
                a = m;
            } else {
                b = m;
            }
        }
        (a, b)
    }

    /// The leans the outcome tests try on `td`: a 0.01 rad grid over
    /// `±grid/100` rad, every window edge and points 1e-15…1e-2 rad either
    /// side of it, and likewise around every switch of a fall's direction
    /// (where the two slacks are equal and an early outcome must defer to
    /// the full solve); with the counts of points near edges and switches.
    fn leans_to_try(td: &Touchdown, grid: i32) -> (Vec<f64>, u32, u32) {
        let (mut near_edges, mut near_switches) = (0u32, 0u32);
        let mut thetas: Vec<f64> = (-grid..=grid).map(|j| f64::from(j) * 0.01).collect();
        for iv in window(td, &WindowSettings::default()).intervals {
            for edge in [iv.theta0_min_rad, iv.theta0_max_rad] {
                for e in -15..=-2 {
                    let dist = 10f64.powi(e);
                    thetas.extend([edge - dist, edge + dist]);
                    near_edges += 2;
                }
                thetas.push(edge);
            }
        }
        let side = |t: f64| match td.outcome_full(t) {
            Outcome::FallsForward => Some(false),
            Outcome::FallsBackward => Some(true),
            _ => None,
        };
        let points = thetas.clone();
        for w in points.windows(2) {
            let (mut a, mut b) = (w[0], w[1]);
            let (Some(sa), Some(sb)) = (side(a), side(b)) else {
                continue;
            };
            if sa == sb || b <= a {
                continue;
            }
            (a, b) = narrow(a, b, |m| side(m) == Some(sa));
            for e in -15..=-2 {
                let dist = 10f64.powi(e);
                thetas.extend([a - dist, b + dist]);
                near_switches += 2;
            }
            thetas.extend([a, b]);
        }
        (thetas, near_edges, near_switches)
    }

    /// `outcome_near` (a lean judged from a neighbouring lean's estimate or
    /// first iterate, without a trial of its own) is `outcome_full` whenever
    /// it answers. The states are those of `balances_is_the_sign_of_the_margin`
    /// on a coarser grid (7 `ω0`, 2 take-off velocities): leans on a grid,
    /// 1e-15…1e-2 rad from every window edge and from every switch of a
    /// fall's direction ([`leans_to_try`]). Each is judged from an anchor
    /// 1e-15…2e-3 rad away on either side, so across an edge or a switch
    /// the bound must make it defer. It must also answer for most states at
    /// small distances, or the planner gains nothing.
    #[test]
    fn outcome_near_is_outcome_full() {
        let offsets = [1e-15, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5, 1e-4, 3e-4, 1e-3, 2e-3];
        let mut near_switches = 0u32;
        let mut tried = [0u32; 10];
        let mut answered = [0u32; 10];
        // Anchors at an estimate and at a first iterate: tried, answered.
        let mut kinds = [[0u32; 2]; 2];
        for (label, td) in touchdowns(6, &[(0.0, 0.0), (0.3, -0.4)]) {
            let (thetas, _, switches) = leans_to_try(&td, 150);
            near_switches += switches;
            for (j, t) in thetas.into_iter().enumerate() {
                let full = td.outcome_full(t);
                for (i, off) in offsets.iter().enumerate() {
                    let from = if (i + j) % 2 == 0 { t - off } else { t + off };
                    let mut anchor = None;
                    td.outcome_anchored(from, &mut anchor);
                    let Some(mut anchor) = anchor else { continue };
                    let kind = usize::from(anchor.at_first_iterate());
                    tried[i] += 1;
                    kinds[kind][0] += 1;
                    if let Some(o) = td.outcome_near(&mut anchor, t) {
                        assert_eq!(o, full, "{label} θ0 {t} from {from}");
                        answered[i] += 1;
                        kinds[kind][1] += 1;
                    }
                }
            }
        }
        // The loops ran (2 problems × 2 rules × 7 ω0 × 2 velocities × ~400
        // leans, switches of a fall's direction among them), and up to
        // 1e-5 rad apart nearly every anchored lean is answered (the
        // undecided are those within the bound of an edge or a switch).
        assert!(near_switches > 50, "{near_switches}");
        for i in 0..offsets.len() {
            assert!(tried[i] > 10_000, "{:?}", tried);
            if offsets[i] <= 1e-5 {
                assert!(
                    f64::from(answered[i]) > 0.9 * f64::from(tried[i]),
                    "{} of {} at {}",
                    answered[i],
                    tried[i],
                    offsets[i]
                );
            }
        }
        // Both kinds of anchor are exercised, each answering some.
        for [t, a] in kinds {
            assert!(t > 1000 && a > 100, "{kinds:?}");
        }
        eprintln!("tried {tried:?}\nanswered {answered:?}\nby kind {kinds:?}");
    }

    /// `balances` is the sign of `margin` (no guess), and `outcome` is
    /// `outcome_full` (whose verdict is that sign), on every state tried:
    /// the paper dismounts, both rules, the whole `ω0` range and perturbed
    /// take-off velocities, `θ0` on a fine grid, across the domain bound and
    /// at distances from 1e-15 to 1e-2 rad of every window edge (where the
    /// margin is within any error bound of 0 and the early verdict must
    /// defer to the full solve), and likewise around every switch of a
    /// fall's direction.
    #[test]
    fn balances_is_the_sign_of_the_margin() {
        let mut states = 0u32;
        let mut near_edges = 0u32;
        let mut near_switches = 0u32;
        for (label, td) in touchdowns(12, &[(0.0, 0.0), (0.3, -0.4), (-0.5, 0.6)]) {
            let (thetas, edges, switches) = leans_to_try(&td, 160);
            near_edges += edges;
            near_switches += switches;
            for t in thetas {
                let reference = td.margin(t, None).margin_j > 0.0;
                assert_eq!(td.balances(t), reference, "{label} θ0 {t}");
                let full = td.outcome_full(t);
                assert_eq!(full.sticks(), reference, "{label} θ0 {t}");
                assert_eq!(td.outcome(t), full, "{label} θ0 {t}");
                states += 1;
            }
        }
        // The loops ran: 2 problems × 2 rules × 13 ω0 × 3 velocities.
        assert!(
            states > 50_000 && near_edges > 1_000 && near_switches > 100,
            "{states} {near_edges} {near_switches}"
        );
    }
}
