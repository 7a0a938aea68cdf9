//! The landing after a flight: the touchdown state through the impact
//! (eqs. 1–3, [`crate::impact::solve`]) and balance (eqs. 4–5,
//! [`crate::balance::BalanceBody`]) phases, exactly as
//! [`crate::model::Touchdown::evaluate`] joins them, so that the margin is
//! the one `landing evaluate` gives for the same state.

use std::f64::consts::FRAC_PI_2;

use serde::Serialize;

use super::{Arrival, Flight, FlightError, NoLandingReason, Takeoff, TouchdownState};
use crate::balance::{BalanceBody, BalanceRule};
use crate::impact::{self, ImpactInput};

use super::error::check;

/// What the landing model needs beyond the flight: the foot, the impact
/// duration and the balance rule (the problem's `[body]` toe/heel and
/// `[model]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LandingSettings {
    /// Ankle to toe, horizontal (m), `dt`.
    pub toe_m: f64,
    /// Ankle to heel, horizontal (m), `dh`.
    pub heel_m: f64,
    /// Impact duration (s), docs/model.md `dt_imp` (0.04 s).
    pub impact_duration_s: f64,
    /// Balance rule.
    pub rule: BalanceRule,
}

impl LandingSettings {
    /// The paper's foot (Table 1: toe 0.19 m, heel 0.05 m), 0.04 s impact,
    /// `capture` rule.
    pub const PAPER: LandingSettings = LandingSettings {
        toe_m: 0.19,
        heel_m: 0.05,
        impact_duration_s: 0.04,
        rule: BalanceRule::Capture,
    };

    /// Checks the foot and the impact duration.
    pub fn validate(&self) -> Result<(), FlightError> {
        use crate::problem::limits::{FOOT_M, IMPACT_DURATION_S};
        let within = |key, x: f64, limit: &crate::problem::Limit, what: &str| {
            check(
                key,
                x,
                |v| limit.contains(v),
                format!("{what} in {}", limit.describe()),
            )
        };
        within("body.toe_m", self.toe_m, &FOOT_M, "a length")?;
        within("body.heel_m", self.heel_m, &FOOT_M, "a length")?;
        within(
            "model.impact_duration_s",
            self.impact_duration_s,
            &IMPACT_DURATION_S,
            "a duration",
        )
    }

    /// The mirror image's foot: toe and heel swapped.
    pub fn mirrored(&self) -> LandingSettings {
        LandingSettings {
            toe_m: self.heel_m,
            heel_m: self.toe_m,
            ..*self
        }
    }
}

/// Which way the CM goes in a fall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Fall {
    /// Past the toe (`θ` decreasing, leaning forward).
    Forward,
    /// Past the heel.
    Backward,
}

/// A fall in the sense of the somersault (the convention for falls, docs/model.md §11): in a backward somersault a fall forward is under-rotation; in a
/// forward somersault a fall backward is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationError {
    /// Not rotated far enough.
    UnderRotated,
    /// Rotated too far.
    OverRotated,
}

/// The impact and balance of one touchdown.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LandingOutcome {
    /// `margin_j > 0`.
    pub balanced: bool,
    /// Signed balance margin (J), [`crate::balance`]; −∞ if the impact has
    /// no physical root.
    pub margin_j: f64,
    /// Post-impact angular velocity (rad/s); NaN without an impact root.
    pub omega_i_rad_s: f64,
    /// Post-impact lean (rad); NaN without an impact root.
    pub theta_i_rad: f64,
    /// Impulses that stop the feet `[Jx, Jy]` (N s).
    pub impulse_n_s: [f64; 2],
    /// Rest angle (rad), where the rule finds one.
    pub theta_f_rad: Option<f64>,
    /// Which way it falls, if it does (`None` if balanced or without an
    /// impact root).
    pub fall: Option<Fall>,
}

/// The verdict of a flight and its landing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Balanced: the landing sticks.
    Stuck,
    /// A landing that falls forward (past the toe).
    FallsForward,
    /// A landing that falls backward (past the heel).
    FallsBackward,
    /// Not a landing (the impact–balance model does not apply).
    NoLanding(NoLandingReason),
}

/// A flight and, if it is a landing, its impact and balance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlightLanding {
    /// How the flight arrived.
    pub arrival: Arrival,
    /// The landing phases, for a touchdown.
    pub landing: Option<LandingOutcome>,
    /// The verdict.
    pub verdict: Verdict,
}

impl FlightLanding {
    /// The margin (J): the landing's, or −∞ if not a landing.
    pub fn margin_j(&self) -> f64 {
        self.landing.map_or(f64::NEG_INFINITY, |l| l.margin_j)
    }

    /// Whether it sticks.
    pub fn stuck(&self) -> bool {
        self.verdict == Verdict::Stuck
    }

    /// The direction of the failure, for the failure split: a landing's
    /// fall, or for a non-landing the side the ankle→CM line leans at
    /// contact (`lean < 0` forward). `None` when stuck or unknown.
    pub fn fall(&self) -> Option<Fall> {
        match (&self.arrival, &self.landing) {
            (_, Some(l)) => l.fall,
            (Arrival::NoLanding(n), None) => Some(if n.lean_rad < 0.0 {
                Fall::Forward
            } else {
                Fall::Backward
            }),
            _ => None,
        }
    }

    /// The failure as under- or over-rotation for a somersault with
    /// angular momentum `angular_momentum_kg_m2_s` (its sign decides).
    pub fn rotation_error(&self, angular_momentum_kg_m2_s: f64) -> Option<RotationError> {
        if let Verdict::NoLanding(r) = self.verdict {
            match r {
                NoLandingReason::UnderRotated | NoLandingReason::FloorBeforeLastHalfTurn => {
                    return Some(RotationError::UnderRotated)
                }
                NoLandingReason::OverRotated => return Some(RotationError::OverRotated),
                _ => {}
            }
        }
        let backward = angular_momentum_kg_m2_s > 0.0;
        self.fall().map(|f| match (f, backward) {
            (Fall::Forward, true) | (Fall::Backward, false) => RotationError::UnderRotated,
            _ => RotationError::OverRotated,
        })
    }
}

/// Which way a state that does not balance falls, from the slack that
/// fails (the inequalities of [`BalanceBody::margin`]): failing to stop
/// falls in the direction of rotation, failing to reach the window falls
/// the other way (docs/model.md §11.5). Used by [`Flight::land`] and by
/// the planner's failure split.
pub fn fall_direction(b: &BalanceBody, rule: BalanceRule, theta_i: f64, omega_i: f64) -> Fall {
    if b.slacks(rule, theta_i, omega_i).falls_backward() {
        Fall::Backward
    } else {
        Fall::Forward
    }
}

/// Every number of the impact input is finite.
fn input_finite(i: &ImpactInput) -> bool {
    [
        i.mass_kg,
        i.icm_kg_m2,
        i.r_m,
        i.gravity_m_s2,
        i.impact_duration_s,
        i.vx0_m_s,
        i.vy0_m_s,
        i.theta0_rad,
        i.omega0_rad_s,
    ]
    .iter()
    .all(|x| x.is_finite())
}

impl Flight {
    /// Impact and balance of `touchdown` for this flight's body (mass) and
    /// gravity with the foot and rule of `settings`.
    pub fn land(&self, touchdown: &TouchdownState, settings: &LandingSettings) -> LandingOutcome {
        let mass = self.body().mass_kg();
        let g = self.gravity_m_s2();
        let input = ImpactInput {
            mass_kg: mass,
            icm_kg_m2: touchdown.icm_kg_m2,
            r_m: touchdown.r_m,
            gravity_m_s2: g,
            impact_duration_s: settings.impact_duration_s,
            vx0_m_s: touchdown.vx0_m_s,
            vy0_m_s: touchdown.vy0_m_s,
            theta0_rad: touchdown.theta0_rad,
            omega0_rad_s: touchdown.omega0_rad_s,
        };
        let body = BalanceBody::new(
            mass,
            touchdown.icm_kg_m2,
            touchdown.r_m,
            settings.toe_m,
            settings.heel_m,
            g,
        );
        match impact::solve(&input) {
            // The model's domain (docs/model.md §2, as `model::Touchdown::assess`):
            // a touchdown number that is not finite, or an impact that leaves
            // the CM at or below the ankle (|θi| ≥ π/2), is a fall with margin
            // −∞, in the direction of the lean.
            Some(imp)
                if imp.theta_i_rad.is_nan()
                    || imp.theta_i_rad.abs() >= FRAC_PI_2
                    || !input_finite(&input)
                    || !imp.omega_i_rad_s.is_finite() =>
            {
                LandingOutcome {
                    balanced: false,
                    margin_j: f64::NEG_INFINITY,
                    omega_i_rad_s: imp.omega_i_rad_s,
                    theta_i_rad: imp.theta_i_rad,
                    impulse_n_s: [imp.impulse_x_n_s, imp.impulse_y_n_s],
                    theta_f_rad: None,
                    fall: (imp.theta_i_rad.is_finite()).then_some(if imp.theta_i_rad > 0.0 {
                        Fall::Backward
                    } else {
                        Fall::Forward
                    }),
                }
            }
            Some(imp) => {
                let bal = body.evaluate(settings.rule, imp.theta_i_rad, imp.omega_i_rad_s);
                LandingOutcome {
                    balanced: bal.balanced,
                    margin_j: bal.margin_j,
                    omega_i_rad_s: imp.omega_i_rad_s,
                    theta_i_rad: imp.theta_i_rad,
                    impulse_n_s: [imp.impulse_x_n_s, imp.impulse_y_n_s],
                    theta_f_rad: bal.theta_f_rad,
                    fall: (!bal.balanced).then(|| {
                        fall_direction(&body, settings.rule, imp.theta_i_rad, imp.omega_i_rad_s)
                    }),
                }
            }
            None => LandingOutcome {
                balanced: false,
                margin_j: f64::NEG_INFINITY,
                omega_i_rad_s: f64::NAN,
                theta_i_rad: f64::NAN,
                impulse_n_s: [f64::NAN; 2],
                theta_f_rad: None,
                fall: None,
            },
        }
    }

    /// Flies and, on a touchdown, lands (no input checks: see
    /// [`Flight::fly_unchecked`]).
    pub fn fly_and_land_unchecked(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        settings: &LandingSettings,
    ) -> FlightLanding {
        let arrival = self.fly_unchecked(takeoff, open_s);
        match arrival {
            Arrival::Touchdown(td) => {
                let landing = self.land(&td, settings);
                let verdict = match landing.fall {
                    _ if landing.balanced => Verdict::Stuck,
                    Some(Fall::Forward) => Verdict::FallsForward,
                    Some(Fall::Backward) => Verdict::FallsBackward,
                    None => Verdict::NoLanding(NoLandingReason::ImpactUnsolved),
                };
                FlightLanding {
                    arrival,
                    landing: Some(landing),
                    verdict,
                }
            }
            Arrival::NoLanding(n) => FlightLanding {
                arrival,
                landing: None,
                verdict: Verdict::NoLanding(n.reason),
            },
        }
    }

    /// [`Flight::fly`] and [`Flight::land`], with every input checked.
    pub fn fly_and_land(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        settings: &LandingSettings,
    ) -> Result<FlightLanding, FlightError> {
        takeoff.validate()?;
        self.check_open_s(open_s)?;
        settings.validate()?;
        Ok(self.fly_and_land_unchecked(takeoff, open_s, settings))
    }
}
