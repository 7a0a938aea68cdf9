//! The balance phase: eqs. 4–5 of Sheets & Hubbard (2007), closed forms of
//! both balance rules of `docs/model.md`, and the signed balance margin.
//!
//! After impact the body pivots about the fixed ankle under gravity and a
//! ground reaction force of one body weight `m g` acting at a centre of
//! pressure `p` between heel (`p = −dh`) and toe (`p = +dt`), `p` measured
//! forward from the ankle:
//!
//! ```text
//! Ia θ'' = m g r sin θ + m g p,    Ia = Icm + m r²
//! p = +dt (toe):  Ia θ'' = m g r sin θ + m g dt     (eq. 4)
//! p = −dh (heel): Ia θ'' = m g r sin θ − m g dh     (eq. 5, docs/model.md sign)
//! ```
//!
//! Multiplying by `θ'` and integrating gives the energy integrals used
//! throughout (no time stepping):
//!
//! ```text
//! ½ Ia ω(θ)² = ½ Ia ωi² − [V_p(θi) − V_p(θ)],
//! V_toe(θ)  = m g [r (cos a − cos θ) + dt (θ − a)],   a = θf_min = −asin(dt / r)
//! V_heel(θ) = m g [r (cos b − cos θ) − dh (θ − b)],   b = θf_max = +asin(dh / r)
//! ```
//!
//! `V_toe ≥ 0` with its minimum 0 at `a` (CM over the toe) and `V_heel ≥ 0`
//! with its minimum 0 at `b` (CM over the heel), for `|θ| < π/2`.
//!
//! # The balance margin (J)
//!
//! Both rules reduce to a few energy inequalities `K ≤ V` or `K ≥ V` with
//! `K = ½ Ia ωi²`. The margin is the smallest slack among them, in joules:
//! positive iff the landing is balanceable, zero on the boundary, and
//! continuous in `(θi, ωi)` for the `capture` rule (for the `paper` rule it
//! jumps at `ωi = 0`, where the paper switches from heel to toe, but never
//! changes sign there). See [`BalanceBody::margin`].

use serde::{Deserialize, Serialize};

/// Which balance rule decides whether a post-impact state can be balanced
/// (docs/model.md §3.3–3.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum BalanceRule {
    /// The paper's step 4 read literally: toe if `ωi < 0`, heel if `ωi > 0`,
    /// integrate until `ω = 0`, balanced iff `θf_min < θf < θf_max`.
    Paper,
    /// Exact capturability: some CoP history in [heel, toe] brings the CM to
    /// rest inside the static window.
    #[default]
    Capture,
}

impl BalanceRule {
    /// The rule's name in problem files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            BalanceRule::Paper => "paper",
            BalanceRule::Capture => "capture",
        }
    }

    /// The rule named `s` (`paper` or `capture`), if any.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "paper" => Some(BalanceRule::Paper),
            "capture" => Some(BalanceRule::Capture),
            _ => None,
        }
    }
}

/// The pendulum of the balance phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BalanceBody {
    /// Moment of inertia about the ankle, `Icm + m r²` (kg m²).
    pub ia_kg_m2: f64,
    /// Body weight `m g` (N).
    pub weight_n: f64,
    /// Ankle to CM distance (m).
    pub r_m: f64,
    /// Ankle to toe, horizontal (m).
    pub toe_m: f64,
    /// Ankle to heel, horizontal (m).
    pub heel_m: f64,
    /// `θf_min`, `θf_max` and their cosines, cached: the margin is on the
    /// window search's hot path.
    a: f64,
    b: f64,
    cos_a: f64,
    cos_b: f64,
}

/// The outcome of the balance phase.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Balance {
    /// The state can be balanced (`margin_j > 0`).
    pub balanced: bool,
    /// Signed balance margin (J); see the module docs.
    pub margin_j: f64,
    /// Rest angle, `None` where the body never comes to rest (see
    /// [`BalanceBody::rest_angle`]).
    pub theta_f_rad: Option<f64>,
}

/// The two energy slacks of a post-impact state ([`BalanceBody::slacks`]):
/// the margin is their minimum, and the one that fails says which way the
/// body falls (docs/model.md §11.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slacks {
    /// Stopping inside the window: the most braking CoP stops the body by
    /// the far edge (J).
    pub stop: f64,
    /// Reaching the window (`capture`), or not stopping short of it
    /// (`paper`) (J).
    pub other: f64,
    /// The rotation the slacks were taken for is backward (`ωi ≥ 0` for
    /// `capture`, `ωi > 0` for `paper`).
    pub rotating_backward: bool,
}

impl Slacks {
    fn new(stop: f64, other: f64, rotating_backward: bool) -> Self {
        Slacks {
            stop,
            other,
            rotating_backward,
        }
    }

    /// The balance margin (J): the smaller slack.
    pub fn margin(&self) -> f64 {
        self.stop.min(self.other)
    }

    /// Where the landing does not balance, whether it falls backward (past
    /// the heel): failing to stop (`stop < other`) falls in the direction
    /// of rotation, failing to reach the window falls the other way.
    pub fn falls_backward(&self) -> bool {
        (self.stop < self.other) == self.rotating_backward
    }
}

impl BalanceBody {
    /// The pendulum of a body of `mass_kg` and `icm_kg_m2` whose CM is `r_m`
    /// from the ankle, on a foot reaching `toe_m` forward and `heel_m` back
    /// of the ankle, under gravity `g` (m/s²).
    pub fn new(mass_kg: f64, icm_kg_m2: f64, r_m: f64, toe_m: f64, heel_m: f64, g: f64) -> Self {
        // Static window (paper, after eq. 3; docs/model.md §3.2).
        let (xa, xb) = (toe_m / r_m, heel_m / r_m);
        let a = -xa.asin();
        let b = xb.asin();
        BalanceBody {
            ia_kg_m2: icm_kg_m2 + mass_kg * r_m * r_m,
            weight_n: mass_kg * g,
            r_m,
            toe_m,
            heel_m,
            a,
            b,
            // cos(asin x) = √(1 − x²), without a cosine (NaN for x > 1,
            // as the asin).
            cos_a: ((1.0 - xa) * (1.0 + xa)).sqrt(),
            cos_b: ((1.0 - xb) * (1.0 + xb)).sqrt(),
        }
    }

    /// Static window, fall-forward edge: CM over the toe, `−asin(dt / r)`
    /// (paper, after eq. 3; the printed sign is lost in the transcript).
    pub fn theta_f_min(&self) -> f64 {
        self.a
    }

    /// Static window, fall-backward edge: CM over the heel, `+asin(dh / r)`.
    pub fn theta_f_max(&self) -> f64 {
        self.b
    }

    /// `V_toe(θ) = m g [r (cos a − cos θ) + dt (θ − a)]` (J), the work the toe
    /// CoP of eq. 4 does against the motion between `a` and `θ`.
    pub fn v_toe(&self, theta: f64) -> f64 {
        self.v_toe_with_cos(theta, theta.cos())
    }

    fn v_toe_with_cos(&self, theta: f64, cos_theta: f64) -> f64 {
        self.weight_n * (self.r_m * (self.cos_a - cos_theta) + self.toe_m * (theta - self.a))
    }

    /// `V_heel(θ) = m g [r (cos b − cos θ) − dh (θ − b)]` (J), likewise for
    /// the heel CoP of eq. 5.
    pub fn v_heel(&self, theta: f64) -> f64 {
        self.v_heel_with_cos(theta, theta.cos())
    }

    fn v_heel_with_cos(&self, theta: f64, cos_theta: f64) -> f64 {
        self.weight_n * (self.r_m * (self.cos_b - cos_theta) - self.heel_m * (theta - self.b))
    }

    /// `∂/∂θ` and `∂/∂ω` of the two slacks of [`BalanceBody::slacks`] at
    /// `(θi, ωi)`, stop first, in the same branches (`sin_theta_i` is
    /// `sin θi`): each slack is `±V(θ) ± K(ω)` plus a constant, with
    /// `V_toe' = m g (r sin θ + dt)`, `V_heel' = m g (r sin θ − dh)`,
    /// `K' = Ia ω`. Within a branch each is smooth, with
    /// `|∂²/∂θ²| ≤ m g r` and `|∂²/∂ω²| = Ia`.
    pub(crate) fn slack_slopes(
        &self,
        rule: BalanceRule,
        theta_i: f64,
        omega_i: f64,
        sin_theta_i: f64,
    ) -> [(f64, f64); 2] {
        let (a, b) = (self.a, self.b);
        let dk = self.ia_kg_m2 * omega_i;
        let dvt = self.weight_n * (self.r_m * sin_theta_i + self.toe_m);
        let dvh = self.weight_n * (self.r_m * sin_theta_i - self.heel_m);
        let sided = |keep: bool, dv: f64| if keep { dv } else { -dv };
        match rule {
            BalanceRule::Capture => {
                if omega_i >= 0.0 {
                    [
                        (sided(theta_i <= b, dvh), -dk),
                        (sided(theta_i >= a, dvt), dk),
                    ]
                } else {
                    [
                        (sided(theta_i >= a, dvt), -dk),
                        (sided(theta_i <= b, dvh), dk),
                    ]
                }
            }
            BalanceRule::Paper => {
                if omega_i > 0.0 {
                    [(sided(theta_i <= b, dvh), -dk), (-dvh, dk)]
                } else {
                    [(sided(theta_i >= a, dvt), -dk), (-dvt, dk)]
                }
            }
        }
    }

    /// Kinetic energy of rotation about the ankle, `½ Ia ω²` (J).
    pub fn kinetic(&self, omega: f64) -> f64 {
        0.5 * self.ia_kg_m2 * omega * omega
    }

    /// The signed balance margin (J) of the post-impact state `(θi, ωi)`.
    ///
    /// With `K = ½ Ia ωi²`, `a = θf_min`, `b = θf_max`:
    ///
    /// `capture`, `ωi ≥ 0` (rotating backward): it must *reach* the window
    /// (`θi ≥ a`, or else the toe — the least braking CoP when `θ < a` — must
    /// carry it to `a`: `K ≥ V_toe(θi)`) and *stop* in it (`θi ≤ b` and the
    /// heel, the most braking CoP, stops it by `b`: `K ≤ V_heel(θi)`). Mixing
    /// CoPs reaches every rest point between, so these are also sufficient.
    /// `ωi < 0` is the mirror image (heel to reach, toe to stop).
    ///
    /// `paper`, `ωi > 0`: heel throughout; stop by `b` (`K ≤ V_heel(θi)`, `θi ≤ b`)
    /// and not before `a` (`K ≥ V_heel(θi) − V_heel(a)`). `ωi ≤ 0`: the toe
    /// mirror image.
    ///
    /// Each inequality's slack is a signed energy, continued across `θi = a`
    /// or `b` so that it stays continuous; the margin is their minimum.
    pub fn margin(&self, rule: BalanceRule, theta_i: f64, omega_i: f64) -> f64 {
        self.slacks(rule, theta_i, omega_i).margin()
    }

    /// The two slacks whose minimum is [`BalanceBody::margin`] (J), and the
    /// sense of rotation that chose them: for `capture`, *stop* and *reach*;
    /// for `paper`, *stop* and *pass* (the inequalities of
    /// [`BalanceBody::margin`], same expressions, so the same bits).
    pub fn slacks(&self, rule: BalanceRule, theta_i: f64, omega_i: f64) -> Slacks {
        self.slacks_with_cos(rule, theta_i, omega_i, theta_i.cos())
    }

    /// [`BalanceBody::slacks`] with `cos θi` given (the early verdicts of
    /// `model::Touchdown` have it from the impact solve).
    pub fn slacks_with_cos(&self, rule: BalanceRule, theta_i: f64, omega_i: f64, c: f64) -> Slacks {
        let k = self.kinetic(omega_i);
        let (a, b) = (self.a, self.b);
        let vt = self.v_toe_with_cos(theta_i, c);
        let vh = self.v_heel_with_cos(theta_i, c);
        match rule {
            BalanceRule::Capture => {
                if omega_i >= 0.0 {
                    let stop = if theta_i <= b { vh - k } else { -vh - k };
                    let reach = if theta_i >= a { k + vt } else { k - vt };
                    Slacks::new(stop, reach, true)
                } else {
                    let stop = if theta_i >= a { vt - k } else { -vt - k };
                    let reach = if theta_i <= b { k + vh } else { k - vh };
                    Slacks::new(stop, reach, false)
                }
            }
            BalanceRule::Paper => {
                if omega_i > 0.0 {
                    let stop = if theta_i <= b { vh - k } else { -vh - k };
                    // Kinetic energy left on reaching a under heel braking.
                    let pass = k + self.v_heel_with_cos(a, self.cos_a) - vh;
                    Slacks::new(stop, pass, true)
                } else {
                    let stop = if theta_i >= a { vt - k } else { -vt - k };
                    let pass = k + self.v_toe_with_cos(b, self.cos_b) - vt;
                    Slacks::new(stop, pass, false)
                }
            }
        }
    }

    /// Rest angle `θf` (where `ω = 0`).
    ///
    /// `paper`: where the step-4 CoP (toe for `ωi < 0`, heel for `ωi > 0`)
    /// stops the body, whether or not that is inside the static window;
    /// `None` if it never stops.
    ///
    /// `capture`: for a balanceable state, the first rest angle inside the
    /// window that an admissible CoP history reaches (full braking once
    /// inside, the least braking before); `None` if not balanceable.
    pub fn rest_angle(&self, rule: BalanceRule, theta_i: f64, omega_i: f64) -> Option<f64> {
        let k = self.kinetic(omega_i);
        let a = self.theta_f_min();
        let b = self.theta_f_max();
        if omega_i == 0.0 {
            let inside = theta_i >= a && theta_i <= b;
            return match rule {
                BalanceRule::Paper => Some(theta_i),
                BalanceRule::Capture => inside.then_some(theta_i),
            };
        }
        match rule {
            BalanceRule::Paper => {
                if omega_i < 0.0 {
                    let level = self.v_toe(theta_i) - k;
                    (theta_i >= a && level >= 0.0)
                        .then(|| invert(|t| self.v_toe(t), level, a, theta_i))
                } else {
                    let level = self.v_heel(theta_i) - k;
                    (theta_i <= b && level >= 0.0)
                        .then(|| invert(|t| self.v_heel(t), level, theta_i, b))
                }
            }
            BalanceRule::Capture => {
                if self.margin(rule, theta_i, omega_i) < 0.0 {
                    return None;
                }
                if omega_i < 0.0 {
                    let start = theta_i.min(b);
                    let level = (self.v_toe(theta_i) - k).min(self.v_toe(start)).max(0.0);
                    Some(invert(|t| self.v_toe(t), level, a, start))
                } else {
                    let start = theta_i.max(a);
                    let level = (self.v_heel(theta_i) - k).min(self.v_heel(start)).max(0.0);
                    Some(invert(|t| self.v_heel(t), level, start, b))
                }
            }
        }
    }

    /// Margin, verdict and rest angle together.
    pub fn evaluate(&self, rule: BalanceRule, theta_i: f64, omega_i: f64) -> Balance {
        let margin_j = self.margin(rule, theta_i, omega_i);
        Balance {
            balanced: margin_j > 0.0,
            margin_j,
            theta_f_rad: self.rest_angle(rule, theta_i, omega_i),
        }
    }
}

/// Solve `v(θ) = level` for θ in `[lo, hi]`, where `v` is monotone there and
/// `level` lies between `v(lo)` and `v(hi)` (both potentials are monotone on
/// each side of their minimum).
fn invert(v: impl Fn(f64) -> f64, level: f64, lo: f64, hi: f64) -> f64 {
    // Without a sign change (rounding at an end), the nearer end.
    crate::roots::brent(|t| v(t) - level, lo, hi, 1e-14).unwrap_or_else(|| {
        if (v(lo) - level).abs() < (v(hi) - level).abs() {
            lo
        } else {
            hi
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body() -> BalanceBody {
        // Table 1 gymnast at Imax, r = 0.88 m (docs/model.md §7).
        BalanceBody::new(72.5227, 13.05, 0.88, 0.19, 0.05, 9.81)
    }

    #[test]
    fn potentials_vanish_at_the_static_edges() {
        let b = body();
        // Exact zeros by construction; 1e-12 J allows for cos rounding.
        approx::assert_abs_diff_eq!(b.v_toe(b.theta_f_min()), 0.0, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(b.v_heel(b.theta_f_max()), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn at_rest_inside_the_window_is_balanced_for_both_rules() {
        let b = body();
        for rule in [BalanceRule::Paper, BalanceRule::Capture] {
            assert!(b.margin(rule, 0.0, 0.0) > 0.0);
            assert!(b.margin(rule, b.theta_f_min() - 0.01, 0.0) < 0.0);
            assert!(b.margin(rule, b.theta_f_max() + 0.01, 0.0) < 0.0);
        }
    }

    #[test]
    fn capture_reaches_the_window_where_paper_stops_short() {
        // CM in front of the toe, rotating backward fast enough to reach a:
        // the capture rule balances it, the paper's heel braking stops it
        // before the window (docs/model.md §3.5).
        let b = body();
        let theta = b.theta_f_min() - 0.02;
        let w = (2.0 * b.v_toe(theta) / b.ia_kg_m2).sqrt() * 1.2;
        assert!(b.margin(BalanceRule::Capture, theta, w) > 0.0);
        assert!(b.margin(BalanceRule::Paper, theta, w) < 0.0);
    }
}
