//! The flight-coupled planner (project issue 9): `landing plan` on a
//! problem with `[takeoff]` and `[technique]`, in the gymnast's own
//! controls (docs/model.md §11.10).
//!
//! # Decision variables
//!
//! - `open_s`, the opening time, in [`ProblemFlight::open_range`](crate::problem::ProblemFlight::open_range);
//! - `s`, the point of the touchdown line (`strategy.touchdown_shapes`),
//!   in [`ProblemFlight::s_range`](crate::problem::ProblemFlight::s_range) when the landing shape is the line;
//! - `H`, the take-off angular momentum, in
//!   [`ProblemFlight::angular_momentum_range`](crate::problem::ProblemFlight::angular_momentum_range).
//!
//! A variable given as a number is fixed; with all three fixed the plan
//! evaluates the problem's own technique.
//!
//! # Objectives
//!
//! - `stick` (default): the stick target of the search (`search.rs`).
//! - `margin`: the **opening margin**, the distance from `open_s` to the
//!   nearer edge of its opening interval (s): the centre of the clipped
//!   interval that maximises it.
//! - `time`: the **opening window** width containing `open_s` (the flight's
//!   counterpart of the time in window): the clipped centre of the widest
//!   interval.
//! - `robust` is refused for flight problems ([`FlightPlanError::Objective`]):
//!   the robust radius of docs/model.md §6.5 is built on the landing
//!   model's five inputs and their window edges, not on the flight's.
//!
//! Every objective's optimum is reported, ranked by the chosen one, with the
//! problem's own technique (nominal `open_s`, `s`, `H`) as the baseline. A
//! target's `open_s` always lies in its opening window; when the `open_s`
//! range meets no opening interval at any `(s, H)` point of the search
//! (step 1 of the search) there is no target (the baseline still
//! reports its stick probability and failure split).
//!
//! How every sample is perturbed and flown is in `model.rs`, the search in
//! `search.rs` (their module docs); this file holds the plan's types, its
//! entry points and the ranking of targets.

mod model;
mod search;

use serde::Serialize;
use thiserror::Error;

use crate::balance::BalanceRule;
use crate::body::Shape;
use crate::flight::{FlightError, OpeningInterval, TouchdownState, Verdict};
use crate::plan::failure::FailureSplit;
use crate::plan::{Objective, PlanSettings};
use crate::problem::{FlightUncertainty, Problem};

use search::plan_with;

/// Why a flight plan could not be made (bad input: CLI exit 2).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FlightPlanError {
    /// The problem has no `[takeoff]`/`[technique]` (or no `[body]`).
    #[error("{file}: no [takeoff] and [technique]: the flight planner needs a flight problem")]
    NotAFlightProblem {
        /// The problem's source.
        file: String,
    },
    /// An objective the flight planner does not have.
    #[error("{file}: flag --objective = {objective}: expected stick, margin or time for a problem with [takeoff] (the robust radius is defined on the landing model's inputs, not on the flight's)")]
    Objective {
        /// The problem's source.
        file: String,
        /// The objective asked for.
        objective: &'static str,
    },
    /// The flight could not be set up (a shape or duration out of range).
    #[error("{file}: {source}")]
    Flight {
        /// The problem's source.
        file: String,
        /// The flight library's error (it names the key).
        source: FlightError,
    },
}

/// One recommended technique and its figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightTarget {
    /// 1 = best by the plan's objective.
    pub rank: usize,
    /// The objective this target is the optimum of (`None` for the
    /// baseline, the problem's own technique).
    pub optimises: Option<Objective>,
    /// Opening time after take-off (s).
    pub open_s: f64,
    /// Point of the touchdown line, when the landing shape is the line.
    pub s: Option<f64>,
    /// The landing shape (rad).
    pub landing_shape: Shape,
    /// Take-off angular momentum (kg m²/s; negative: forward somersault).
    pub angular_momentum_kg_m2_s: f64,
    /// The nominal opening window at this `(s, H)`: every interval of
    /// `open_s` that sticks, over `[tuck_duration_s, max(t_fall, open_hi)]`.
    pub opening_window: Vec<OpeningInterval>,
    /// The interval containing `open_s` (`None` for a baseline outside the
    /// window).
    pub opening_interval: Option<OpeningInterval>,
    /// Distance from `open_s` to the nearer edge of that interval (s).
    pub opening_margin_s: Option<f64>,
    /// The nominal touchdown (`None` if the nominal flight is no landing).
    pub touchdown: Option<TouchdownState>,
    /// The nominal flight's verdict.
    pub verdict: Verdict,
    /// The nominal balance margin (J); `None` if not a landing.
    pub margin_j: Option<f64>,
    /// Fraction of the plan's samples that stick.
    pub stick_probability: f64,
    /// Wilson 95 % interval of that fraction.
    pub stick_probability_ci95: [f64; 2],
    /// How the other samples fail ([`crate::plan::failure`]).
    pub failure_split: FailureSplit,
}

/// A flight plan for one problem.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightPlan {
    /// The problem's name.
    pub problem: String,
    /// `"flight"`: tells this plan from the landing planner's in JSON.
    pub kind: &'static str,
    /// What the first target maximises.
    pub objective: Objective,
    /// Balance rule used.
    pub rule: BalanceRule,
    /// Seed of the draws.
    pub seed: u64,
    /// Number of draws.
    pub samples: usize,
    /// The standard deviations planned against.
    pub uncertainty: FlightUncertainty,
    /// `open_s` range searched (s).
    pub open_range_s: [f64; 2],
    /// `s` range searched (`None`: a named landing shape).
    pub s_range: Option<[f64; 2]>,
    /// `H` range searched (kg m²/s).
    pub angular_momentum_range_kg_m2_s: [f64; 2],
    /// Empty when the `open_s` range meets no opening window ("no target").
    pub targets: Vec<FlightTarget>,
    /// The problem's own technique (nominal `open_s`, `s`, `H`).
    pub baseline: FlightTarget,
    /// Flights flown by the planner (windows and samples).
    pub flights: u64,
}

/// The flight plan of `problem` (module docs).
pub fn plan_flight(
    problem: &Problem,
    settings: &PlanSettings,
) -> Result<FlightPlan, FlightPlanError> {
    plan_with(problem, settings, false)
}

/// The plan of the mirror image of `problem`'s flight: the mirror-image
/// gymnast
/// ([`Flight::new_mirrored`](crate::flight::Flight::new_mirrored)), toe
/// and heel swapped, and `vx`, `H` and the take-off trunk angle negated — for the mirror property (a
/// forward somersault plans as the mirror of a backward one; its draws are
/// mirrored too, module docs). Reported in the mirror image's own terms
/// (`H`, `θ0`, … of the flight flown).
pub fn plan_flight_mirror_image(
    problem: &Problem,
    settings: &PlanSettings,
) -> Result<FlightPlan, FlightPlanError> {
    plan_with(problem, settings, true)
}

/// Whether `settings.objective` is one the planner has for `problem`:
/// every objective for a touchdown problem, all but the robust radius for
/// a flight problem ([`FlightPlanError::Objective`]). Front ends call it
/// for every problem before any work, so that a batch (`plan`, `compare`)
/// refuses the flag at once rather than after planning the others.
pub fn check_objective(problem: &Problem, settings: &PlanSettings) -> Result<(), FlightPlanError> {
    if problem.flight.is_some() && settings.objective == Objective::RobustRadius {
        return Err(FlightPlanError::Objective {
            file: problem.source.clone(),
            objective: "robust",
        });
    }
    Ok(())
}

/// The value of `objective` for a flight target, then its tie-breaker
/// (larger is better; never NaN).
pub fn flight_score(objective: Objective, t: &FlightTarget) -> (f64, f64) {
    let margin = t.opening_margin_s.unwrap_or(f64::NEG_INFINITY);
    let width = t
        .opening_interval
        .map_or(f64::NEG_INFINITY, |iv| iv.width_s);
    let (a, b) = match objective {
        Objective::StickProbability | Objective::RobustRadius => (t.stick_probability, margin),
        Objective::Margin => (margin, t.stick_probability),
        Objective::TimeInWindow => (width, t.stick_probability),
    };
    let clean = |x: f64| if x.is_nan() { f64::NEG_INFINITY } else { x };
    (clean(a), clean(b))
}

/// `Less` when `a` is better than `b` by `objective` ([`flight_score`]).
pub fn compare_flight_targets(
    objective: Objective,
    a: &FlightTarget,
    b: &FlightTarget,
) -> std::cmp::Ordering {
    let (sa, sb) = (flight_score(objective, a), flight_score(objective, b));
    sb.0.total_cmp(&sa.0).then(sb.1.total_cmp(&sa.1))
}
