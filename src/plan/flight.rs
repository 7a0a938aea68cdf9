//! The flight-coupled planner (project issue 9): `landing plan` on a
//! problem with `[takeoff]` and `[technique]`, in the gymnast's own
//! controls (docs/model.md §11.10).
//!
//! # Decision variables
//!
//! - `open_s`, the opening time, in [`ProblemFlight::open_range`];
//! - `s`, the point of the touchdown line (`strategy.touchdown_shapes`),
//!   in [`ProblemFlight::s_range`] when the landing shape is the line;
//! - `H`, the take-off angular momentum, in
//!   [`ProblemFlight::angular_momentum_range`].
//!
//! A variable given as a number is fixed; with all three fixed the plan
//! evaluates the problem's own technique.
//!
//! # Uncertainty: every sample flies
//!
//! The plan's draws `u ~ N(0, I₅)` ([`Samples::shared`], the same seeded
//! draws as the landing planner's) perturb the take-off and the opening,
//! with `σ` = [`FlightUncertainty::sigmas`] and `d = sign(H)`:
//!
//! ```text
//! vx' = vx + d (σ_vx u₀)      vy' = vy + σ_vy u₁      H' = H (1 + σ_H u₂)
//! φ0' = φ0 + d (σ_φ u₃)       open' = open_s + σ_open u₄
//! ```
//!
//! The factor `d` on the two odd inputs (forward velocity, trunk angle)
//! makes the draws of a forward somersault the exact mirror image of those
//! of its backward mirror problem, so the two plans count the same samples
//! (the mirror property, tested). Each sample is flown and landed
//! ([`Flight::fly_and_land_unchecked`]); a perturbed take-off outside
//! [`Takeoff::validate`]'s ranges (or a non-finite opening time) is a
//! failure without a direction (`unclassified`); an opening drawn before
//! the tuck is complete opens when it is (as `fly_unchecked` does).
//!
//! # Search (deterministic)
//!
//! 1. A grid of `(s, H)`: 5 points along each variable that is a range.
//!    For each, one [`Flight`] per `s` and the nominal **opening window**
//!    over `[tuck_duration_s, max(t_fall, open_hi)]` (`t_fall`: the CM
//!    parabola's return to the floor), [`Flight::opening_window`]; its
//!    intervals clipped to the `open_s` range give the candidates, one per
//!    clipped interval at its centre. Between neighbouring grid points
//!    (same `s`) that both miss the `open_s` range, one under- and one
//!    over-rotated at the range's middle, the middle of the band of `H`
//!    where that nominal flight sticks is a point too
//!    (`Model::band_between`; docs/model.md §11.10).
//! 2. Every candidate is screened on the first `m = min(n, max(1000,
//!    n/20))` samples; around the best grid point a 3 × 3 grid at half the
//!    spacing (ranged variables only) is screened too.
//! 3. At the best two `(s, H)`, `open_s` is scanned at 11 points of its
//!    clipped interval (ends included) on the screening samples; the best
//!    point and the vertex of the least-squares parabola through the 11
//!    counts (the stick probability is smooth and peaked in `open_s`; with
//!    common random numbers the fit's noise is that of paired differences)
//!    are proposed.
//! 4. The proposals, the margin and time targets and the baseline are
//!    evaluated on all samples; the best of them whose `open_s` lies in a
//!    clipped interval is polished on all samples by compass steps of 1/40
//!    then 1/80 of its interval (at most 2 more evaluations, moving only on
//!    a strictly larger count). The stick target is the best of every
//!    choice evaluated on all samples, so no target (nor the baseline, when
//!    it lies in the window) sticks more often; its count is every
//!    sample's.
//!
//! A tie in sticks goes to the larger opening margin (as the ranking's
//! tie-breaker, [`flight_score`]); remaining ties are broken towards the
//! earlier candidate in this order, so the same
//! seed gives the same plan (tested).
//!
//! # Objectives
//!
//! - `stick` (default): the stick target of the search above.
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
//! (step 1) there is no target (the baseline still
//! reports its stick probability and failure split).

use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};
use std::sync::{Arc, Mutex};

use rayon::prelude::*;
use serde::Serialize;
use thiserror::Error;

use super::failure::{FailureSplit, SampleClass, Tally};
use super::{Objective, PlanSettings, Samples};
use crate::balance::BalanceRule;
use crate::body::Shape;
use crate::flight::{
    Arrival, Fall, Flight, FlightError, LandingSettings, OpeningInterval, OpeningSearch,
    RotationError, Takeoff, TouchdownState, Verdict,
};
use crate::problem::{FlightUncertainty, Problem, ProblemFlight};
use crate::stats;
use crate::window::linspace;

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
    /// How the other samples fail ([`super::failure`]).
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

/// A technique choice.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Choice {
    s: Option<f64>,
    h: f64,
    open: f64,
}

/// A candidate's opening interval: the full interval and its part inside
/// the `open_s` range.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Clipped {
    full: OpeningInterval,
    lo: f64,
    hi: f64,
}

/// The model: flights per `s`, the perturbation, the samples' verdicts.
struct Model<'p> {
    problem: &'p Problem,
    flight: &'p ProblemFlight,
    landing: LandingSettings,
    sigma: [f64; 5],
    /// −1 for the mirror image (test of the mirror property), else +1.
    mirror: f64,
    /// `[tuck_duration_s, max(t_fall, open_hi)]`: where windows are sought.
    window_range: [f64; 2],
    open_range: [f64; 2],
    flights: Mutex<Vec<(Option<u64>, Arc<Flight>)>>,
    flown: AtomicU64,
}

/// Samples per rayon task (a flight is ~2.5 µs).
const CHUNK: usize = 256;

/// Bisection steps of [`Model::band_between`], each halving an interval of
/// `H`: 40 take a grid spacing below 10⁻¹⁰ of itself.
const BAND_BISECTIONS: usize = 40;

impl<'p> Model<'p> {
    fn new(
        problem: &'p Problem,
        settings: &PlanSettings,
        mirror: bool,
    ) -> Result<Model<'p>, FlightPlanError> {
        let file = || problem.source.clone();
        let flight = problem
            .flight
            .as_ref()
            .filter(|_| problem.body.is_some())
            .ok_or_else(|| FlightPlanError::NotAFlightProblem { file: file() })?;
        let mut landing = problem.landing_settings();
        landing.rule = settings.rule;
        if mirror {
            landing = landing.mirrored();
        }
        let t = &flight.takeoff;
        let g = problem.model.gravity_m_s2;
        let tuck = flight.tuck_duration_s;
        let [olo, ohi] = flight.open_range();
        let t_fall = (t.vy_m_s + (t.vy_m_s * t.vy_m_s + 2.0 * g * t.cm_height_m).sqrt()) / g;
        // The latest opening a problem file may give (the flight's own check).
        let hi = t_fall
            .max(ohi)
            .clamp(tuck, crate::problem::limits::OPEN_S.hi);
        let model = Model {
            problem,
            flight,
            landing,
            sigma: flight.uncertainty.sigmas(),
            mirror: if mirror { -1.0 } else { 1.0 },
            window_range: [tuck, hi],
            open_range: [olo.max(tuck), ohi.max(tuck)],
            flights: Mutex::new(Vec::new()),
            flown: AtomicU64::new(0),
        };
        // Every flight the plan may build is checked once here.
        let s_values = match flight.s_range() {
            Some([a, b]) => vec![Some(a), Some(b)],
            None => vec![None],
        };
        for s in s_values {
            model
                .flight_at(s)
                .map_err(|source| FlightPlanError::Flight {
                    file: file(),
                    source,
                })?;
        }
        model
            .takeoff(t.angular_momentum_kg_m2_s)
            .validate()
            .map_err(|source| FlightPlanError::Flight {
                file: file(),
                source,
            })?;
        Ok(model)
    }

    /// The (cached) flight with the landing shape at `s`.
    fn flight_at(&self, s: Option<f64>) -> Result<Arc<Flight>, FlightError> {
        let key = s.map(f64::to_bits);
        let mut cache = self.flights.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, f)) = cache.iter().find(|(k, _)| *k == key) {
            return Ok(Arc::clone(f));
        }
        let body = self.problem.body.as_ref().ok_or(FlightError::Invalid {
            key: "body",
            value: f64::NAN,
            allowed: "a [body] section".to_string(),
        })?;
        let technique = self.flight.technique(body, s).ok_or(FlightError::Invalid {
            key: "technique",
            value: f64::NAN,
            allowed: "shape names of [body.shapes]".to_string(),
        })?;
        let g = self.problem.model.gravity_m_s2;
        let f = if self.mirror < 0.0 {
            Flight::new_mirrored(&body.body, &technique, g)?
        } else {
            Flight::new(&body.body, &technique, g)?
        };
        let f = Arc::new(f);
        cache.push((key, Arc::clone(&f)));
        Ok(f)
    }

    /// The flight, for a choice whose `s` was checked in [`Model::new`]
    /// (`s` inside the checked range builds too).
    fn flight_of(&self, s: Option<f64>) -> Option<Arc<Flight>> {
        self.flight_at(s).ok()
    }

    /// The nominal take-off with angular momentum `h` (as flown: mirrored
    /// for the mirror image).
    fn takeoff(&self, h: f64) -> Takeoff {
        let t = &self.flight.takeoff;
        let m = self.mirror;
        Takeoff {
            vx_m_s: m * t.vx_m_s,
            angular_momentum_kg_m2_s: m * h,
            trunk_angle_rad: m * t.trunk_angle_rad,
            ..*t
        }
    }

    /// One sample: perturb (module docs), fly, land, classify.
    fn sample(&self, flight: &Flight, base: &Takeoff, open: f64, u: &[f64; 5]) -> SampleClass {
        let s = self.sigma;
        let d = base.angular_momentum_kg_m2_s.signum();
        let t = Takeoff {
            vx_m_s: base.vx_m_s + d * (s[0] * u[0]),
            vy_m_s: base.vy_m_s + s[1] * u[1],
            angular_momentum_kg_m2_s: base.angular_momentum_kg_m2_s * (1.0 + s[2] * u[2]),
            trunk_angle_rad: base.trunk_angle_rad + d * (s[3] * u[3]),
            ..*base
        };
        let open = open + s[4] * u[4];
        if !open.is_finite() || t.validate().is_err() {
            return SampleClass::Unclassified;
        }
        let fl = flight.fly_and_land_unchecked(&t, open, &self.landing);
        // `Flight::land` gives a fall margin −∞ exactly when the landing is
        // outside the model's domain (docs/model.md §11.5).
        let outside_domain = fl.landing.is_some_and(|l| l.margin_j == f64::NEG_INFINITY);
        match fl.verdict {
            Verdict::Stuck => SampleClass::Stuck,
            Verdict::FallsForward => SampleClass::Falls {
                fall: Fall::Forward,
                outside_domain,
            },
            Verdict::FallsBackward => SampleClass::Falls {
                fall: Fall::Backward,
                outside_domain,
            },
            Verdict::NoLanding(reason) => SampleClass::NoLanding {
                reason,
                rotation: fl.rotation_error(t.angular_momentum_kg_m2_s),
            },
        }
    }

    /// The tally of `c`'s classes on the draws `range` of `samples`, run by
    /// run ([`Samples::for_each_run`]): no per-sample class is kept.
    fn tally(&self, c: Choice, samples: &Samples, range: std::ops::Range<usize>) -> Tally {
        let n = range.end.min(samples.len()).saturating_sub(range.start);
        let Some(flight) = self.flight_of(c.s) else {
            return (0..n).fold(Tally::default(), |t, _| t.add(SampleClass::Unclassified));
        };
        let base = self.takeoff(c.h);
        self.flown.fetch_add(n as u64, AtomicOrdering::Relaxed);
        let mut tally = Tally::default();
        samples.for_each_run(range, |_, run| {
            let part = run
                .par_iter()
                .with_min_len(CHUNK)
                .fold(Tally::default, |t, u| {
                    t.add(self.sample(&flight, &base, c.open, u))
                })
                .reduce(Tally::default, Tally::merge);
            tally = std::mem::take(&mut tally).merge(part);
        });
        tally
    }

    /// How many of the draws `range` of `samples` stick at `c`.
    fn count(&self, c: Choice, samples: &Samples, range: std::ops::Range<usize>) -> u64 {
        self.tally(c, samples, range).stuck()
    }

    /// The nominal opening window at `(s, h)` over the window range (empty
    /// if it cannot be searched).
    fn window(&self, s: Option<f64>, h: f64) -> Vec<OpeningInterval> {
        let Some(flight) = self.flight_of(s) else {
            return Vec::new();
        };
        let [lo, hi] = self.window_range;
        match flight.opening_window(&self.takeoff(h), &self.landing, &OpeningSearch::new(lo, hi)) {
            Ok(w) => {
                self.flown
                    .fetch_add(u64::from(w.flights), AtomicOrdering::Relaxed);
                w.intervals
            }
            Err(_) => Vec::new(),
        }
    }

    /// The window's intervals clipped to the `open_s` range (those that
    /// meet it).
    fn clipped(&self, window: &[OpeningInterval]) -> Vec<Clipped> {
        let [olo, ohi] = self.open_range;
        window
            .iter()
            .filter_map(|iv| {
                let lo = iv.open_min_s.max(olo);
                let hi = iv.open_max_s.min(ohi);
                (lo <= hi).then_some(Clipped { full: *iv, lo, hi })
            })
            .collect()
    }

    /// How the nominal flight (no perturbation) at `(s, h)` opening at
    /// `open` lands: `Ok(())` when it sticks, else its rotation error
    /// (`Err(None)` when the side is unknown).
    fn nominal_side(&self, s: Option<f64>, h: f64, open: f64) -> Result<(), Option<RotationError>> {
        let Some(flight) = self.flight_of(s) else {
            return Err(None);
        };
        let t = self.takeoff(h);
        self.flown.fetch_add(1, AtomicOrdering::Relaxed);
        let fl = flight.fly_and_land_unchecked(&t, open, &self.landing);
        if fl.stuck() {
            Ok(())
        } else {
            Err(fl.rotation_error(t.angular_momentum_kg_m2_s))
        }
    }

    /// Between two angular momenta `ha`, `hb` whose nominal flights at `s`,
    /// opening at the middle of the `open_s` range, are one under- and one
    /// over-rotated: the middle of the band of `H` between them where that
    /// flight sticks, found by bisection on the side (rotation grows with
    /// `H`, so the side changes once between them); `None` when no sticking
    /// `H` is met (docs/model.md §11.10).
    fn band_between(&self, s: Option<f64>, ha: f64, hb: f64) -> Option<f64> {
        let open = 0.5 * (self.open_range[0] + self.open_range[1]);
        let side = |h: f64| self.nominal_side(s, h, open);
        let (Err(Some(sa)), Err(Some(sb))) = (side(ha), side(hb)) else {
            return None;
        };
        if sa == sb {
            return None;
        }
        // Bisect until a sticking H is met: [a, b] keeps side `sa` at `a`.
        let (mut a, mut b) = (ha, hb);
        let mut inside = None;
        for _ in 0..BAND_BISECTIONS {
            let mid = 0.5 * (a + b);
            match side(mid) {
                Ok(()) => {
                    inside = Some(mid);
                    break;
                }
                Err(Some(x)) if x == sa => a = mid,
                Err(Some(_)) => b = mid,
                Err(None) => return None,
            }
        }
        let inside = inside?;
        // The band's two edges, each by bisection between a sticking H and
        // a failing one.
        let edge = |mut stuck: f64, mut failed: f64| {
            for _ in 0..BAND_BISECTIONS {
                let mid = 0.5 * (stuck + failed);
                if side(mid).is_ok() {
                    stuck = mid;
                } else {
                    failed = mid;
                }
            }
            stuck
        };
        Some(0.5 * (edge(inside, a) + edge(inside, b)))
    }

    /// The figures of `c` given its tally on all samples.
    fn target(&self, c: Choice, tally: &Tally) -> FlightTarget {
        let window = self.window(c.s, c.h);
        let interval = window
            .iter()
            .find(|iv| iv.open_min_s <= c.open && c.open <= iv.open_max_s)
            .copied();
        let flight = self.flight_of(c.s);
        let takeoff = self.takeoff(c.h);
        let nominal = flight
            .as_ref()
            .map(|f| f.fly_and_land_unchecked(&takeoff, c.open, &self.landing));
        let split = tally.split(takeoff.angular_momentum_kg_m2_s);
        let n = split.samples;
        let landing_shape = flight
            .as_ref()
            .map_or(Shape::STRAIGHT, |f| f.technique().landing_shape);
        FlightTarget {
            rank: 0,
            optimises: None,
            open_s: c.open,
            s: c.s,
            landing_shape,
            angular_momentum_kg_m2_s: takeoff.angular_momentum_kg_m2_s,
            opening_window: window,
            opening_interval: interval,
            opening_margin_s: interval
                .map(|iv| (c.open - iv.open_min_s).min(iv.open_max_s - c.open)),
            touchdown: nominal.and_then(|n| match n.arrival {
                Arrival::Touchdown(t) => Some(t),
                Arrival::NoLanding(_) => None,
            }),
            verdict: nominal.map_or(
                Verdict::NoLanding(crate::flight::NoLandingReason::NoTouchdown),
                |n| n.verdict,
            ),
            margin_j: nominal.and_then(|n| n.landing.map(|l| l.margin_j)),
            stick_probability: if n > 0 {
                split.stuck as f64 / n as f64
            } else {
                0.0
            },
            stick_probability_ci95: stats::wilson_95(split.stuck, n),
            failure_split: split,
        }
    }
}

/// Outcomes on all samples, each distinct choice evaluated once (its tally:
/// the plan needs counts only).
struct Evaluated {
    choices: Vec<Choice>,
    tallies: Vec<Tally>,
    /// Evaluated choices whose `open_s` lies in a clipped interval: the
    /// stick target is the best of them.
    in_window: Vec<(usize, Clipped)>,
}

impl Evaluated {
    fn get(&mut self, model: &Model, c: Choice, samples: &Samples) -> usize {
        if let Some(k) = self.choices.iter().position(|x| *x == c) {
            return k;
        }
        self.tallies.push(model.tally(c, samples, 0..samples.len()));
        self.choices.push(c);
        self.choices.len() - 1
    }

    fn stuck(&self, k: usize) -> u64 {
        self.tallies[k].stuck()
    }
}

/// A grid point `(s, H)`, its windows and its candidates.
struct Point {
    s: Option<f64>,
    h: f64,
    clipped: Vec<Clipped>,
}

/// The flight plan of `problem` (module docs).
pub fn plan_flight(
    problem: &Problem,
    settings: &PlanSettings,
) -> Result<FlightPlan, FlightPlanError> {
    plan_with(problem, settings, false)
}

/// The plan of the mirror image of `problem`'s flight: the mirror-image
/// gymnast ([`Flight::new_mirrored`]), toe and heel swapped, and `vx`, `H`
/// and the take-off trunk angle negated — for the mirror property (a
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

fn plan_with(
    problem: &Problem,
    settings: &PlanSettings,
    mirror: bool,
) -> Result<FlightPlan, FlightPlanError> {
    check_objective(problem, settings)?;
    let model = Model::new(problem, settings, mirror)?;
    let f = model.flight;
    let samples = Samples::shared(settings.seed, settings.samples);
    let n = samples.len();
    let m = n.min((n / 20).max(1000));
    let screen = 0..m;

    // 1. The grid of (s, H), and its candidates.
    let s_range = f.s_range();
    let h_range = f.angular_momentum_range();
    let s_grid: Vec<Option<f64>> = match s_range {
        Some([a, b]) if b > a => linspace(a, b, 5).into_iter().map(Some).collect(),
        Some([a, _]) => vec![Some(a)],
        None => vec![None],
    };
    let h_grid = if h_range[1] > h_range[0] {
        linspace(h_range[0], h_range[1], 5)
    } else {
        vec![h_range[0]]
    };
    let make_point = |s: Option<f64>, h: f64| Point {
        s,
        h,
        clipped: model.clipped(&model.window(s, h)),
    };
    let mut points: Vec<Point> = s_grid
        .iter()
        .flat_map(|&s| h_grid.iter().map(move |&h| (s, h)))
        .map(|(s, h)| make_point(s, h))
        .collect();
    // A band of H narrower than the grid's spacing: between neighbouring
    // grid points (same s) that both miss the open_s range, one under- and
    // one over-rotated, the band's middle is a point too.
    let mut banded = Vec::new();
    for (pa, pb) in points.iter().zip(points.iter().skip(1)) {
        if pa.s == pb.s && pa.clipped.is_empty() && pb.clipped.is_empty() {
            if let Some(h) = model.band_between(pa.s, pa.h, pb.h) {
                banded.push(make_point(pa.s, h));
            }
        }
    }
    points.extend(banded);
    // Screened count of each point's best interval centre: (point, interval, count).
    let screen_point = |p: &Point| -> Option<(usize, u64)> {
        p.clipped
            .iter()
            .enumerate()
            .map(|(j, iv)| {
                let c = Choice {
                    s: p.s,
                    h: p.h,
                    open: 0.5 * (iv.lo + iv.hi),
                };
                (j, model.count(c, &samples, screen.clone()))
            })
            .fold(None, |best: Option<(usize, u64)>, (j, k)| match best {
                Some((_, b)) if b >= k => best,
                _ => Some((j, k)),
            })
    };
    let mut scores: Vec<Option<(usize, u64)>> = points.iter().map(screen_point).collect();

    // 2. A finer 3 × 3 grid around the best grid point (ranged variables).
    let best_point = |scores: &[Option<(usize, u64)>]| -> Option<usize> {
        scores
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.map(|(_, k)| (i, k)))
            .fold(None, |best: Option<(usize, u64)>, (i, k)| match best {
                Some((_, b)) if b >= k => best,
                _ => Some((i, k)),
            })
            .map(|(i, _)| i)
    };
    if let Some(i) = best_point(&scores) {
        let (s0, h0) = (points[i].s, points[i].h);
        let ds = s_range.map_or(0.0, |[a, b]| (b - a) / 8.0);
        let dh = (h_range[1] - h_range[0]) / 8.0;
        let mut extra = Vec::new();
        for a in [-1.0, 0.0, 1.0] {
            for b in [-1.0, 0.0, 1.0] {
                let s = s0.map(|s| {
                    let [lo, hi] = s_range.unwrap_or([s, s]);
                    (s + a * ds).clamp(lo, hi)
                });
                let h = (h0 + b * dh).clamp(h_range[0], h_range[1]);
                let new = !points
                    .iter()
                    .chain(&extra)
                    .any(|p: &Point| p.s == s && p.h == h);
                if new {
                    extra.push(make_point(s, h));
                }
            }
        }
        for p in extra {
            scores.push(screen_point(&p));
            points.push(p);
        }
    }

    // 3. open_s at the best two (s, H), on the screening samples: 11
    //    points over the clipped interval, and the vertex of the
    //    least-squares parabola through their counts.
    let mut order: Vec<usize> = (0..points.len()).filter(|&i| scores[i].is_some()).collect();
    order.sort_by(|&a, &b| {
        let (ka, kb) = (scores[a].map_or(0, |x| x.1), scores[b].map_or(0, |x| x.1));
        kb.cmp(&ka).then(a.cmp(&b))
    });
    let mut proposals: Vec<(Choice, Clipped)> = Vec::new();
    for &i in order.iter().take(2) {
        let p = &points[i];
        let Some((j, _)) = scores[i] else { continue };
        let iv = p.clipped[j];
        let at = |open: f64| Choice {
            s: p.s,
            h: p.h,
            open,
        };
        let width = iv.hi - iv.lo;
        if width <= 0.0 {
            proposals.push((at(iv.lo), iv));
            continue;
        }
        let xs: Vec<f64> = (0..=10).map(|q| iv.lo + width * q as f64 / 10.0).collect();
        let ks: Vec<u64> = xs
            .iter()
            .map(|&o| model.count(at(o), &samples, screen.clone()))
            .collect();
        let best = (0..xs.len()).fold(0, |b, q| if ks[q] > ks[b] { q } else { b });
        proposals.push((at(xs[best]), iv));
        if let Some(v) = parabola_vertex(&xs, &ks) {
            proposals.push((at(v.clamp(iv.lo, iv.hi)), iv));
        }
    }

    // 4. On all samples: the proposals, the margin and time targets and
    //    the baseline; the best in a window polished by steps of 1/40 and
    //    1/80 of its interval (at most 2 evaluations).
    let mut eval = Evaluated {
        choices: Vec::new(),
        tallies: Vec::new(),
        in_window: Vec::new(),
    };
    let evaluate = |eval: &mut Evaluated, c: Choice, iv: Option<Clipped>| -> usize {
        let k = eval.get(&model, c, &samples);
        if let Some(iv) = iv {
            if !eval.in_window.iter().any(|(j, _)| *j == k) {
                eval.in_window.push((k, iv));
            }
        }
        k
    };
    for &(c, iv) in &proposals {
        evaluate(&mut eval, c, Some(iv));
    }

    // The margin and time targets: over every point's clipped intervals.
    let centre = |p: &Point, iv: &Clipped| Choice {
        s: p.s,
        h: p.h,
        open: 0.5 * (iv.lo + iv.hi),
    };
    let all: Vec<(Choice, Clipped)> = points
        .iter()
        .flat_map(|p| p.clipped.iter().map(move |iv| (centre(p, iv), *iv)))
        .collect();
    let margin_of = |(c, iv): &(Choice, Clipped)| {
        (c.open - iv.full.open_min_s).min(iv.full.open_max_s - c.open)
    };
    let pick = |key: &dyn Fn(&(Choice, Clipped)) -> f64| {
        all.iter()
            .fold(None::<&(Choice, Clipped)>, |best, x| match best {
                Some(b) if key(b) >= key(x) => best,
                _ => Some(x),
            })
            .copied()
    };
    let margin_choice = pick(&margin_of);
    let time_choice = pick(&|x: &(Choice, Clipped)| x.1.full.width_s);
    let mut chosen: Vec<(Objective, usize)> = Vec::new();
    if let Some((c, iv)) = margin_choice {
        chosen.push((Objective::Margin, evaluate(&mut eval, c, Some(iv))));
    }
    if let Some((c, iv)) = time_choice {
        chosen.push((Objective::TimeInWindow, evaluate(&mut eval, c, Some(iv))));
    }
    let nominal = Choice {
        s: s_range.map(|_| match &f.landing {
            crate::problem::LandingShape::Line { s, .. } => *s,
            crate::problem::LandingShape::Named(_) => 0.0,
        }),
        h: f.takeoff.angular_momentum_kg_m2_s,
        open: f.open_s.max(f.tuck_duration_s),
    };
    let nominal_iv = model
        .clipped(&model.window(nominal.s, nominal.h))
        .into_iter()
        .find(|iv| iv.lo <= nominal.open && nominal.open <= iv.hi);
    let kb = evaluate(&mut eval, nominal, nominal_iv);

    // The most sticks; on a tie the larger opening margin (the reported
    // one, to the full opening interval's edges, as `flight_score` ranks),
    // then the first evaluated. Without the margin a tie (every sample
    // sticking, as with no uncertainty) chose the first candidate, which
    // may be an interval's edge.
    let margin_at = |eval: &Evaluated, k: usize, iv: Clipped| margin_of(&(eval.choices[k], iv));
    let best_in_window = |eval: &Evaluated| {
        eval.in_window
            .iter()
            .copied()
            .fold(None::<(usize, Clipped)>, |best, (k, iv)| match best {
                Some((b, biv))
                    if eval.stuck(b) > eval.stuck(k)
                        || (eval.stuck(b) == eval.stuck(k)
                            && margin_at(eval, b, biv) >= margin_at(eval, k, iv)) =>
                {
                    best
                }
                _ => Some((k, iv)),
            })
    };
    let mut stick = best_in_window(&eval);
    if let Some((k0, iv)) = stick {
        let mut k = k0;
        let width = iv.hi - iv.lo;
        let mut step = width / 40.0;
        let mut budget = 2;
        while budget > 0 && width > 0.0 && step >= width / 80.0 {
            let c = eval.choices[k];
            let mut moved = false;
            for o in [c.open - step, c.open + step] {
                if budget == 0 || o < iv.lo || o > iv.hi {
                    continue;
                }
                budget -= 1;
                let j = evaluate(&mut eval, Choice { open: o, ..c }, Some(iv));
                if eval.stuck(j) > eval.stuck(k) {
                    k = j;
                    moved = true;
                    break;
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        stick = best_in_window(&eval);
    }
    if let Some((k, _)) = stick {
        chosen.insert(0, (Objective::StickProbability, k));
    }

    let mut targets: Vec<FlightTarget> = chosen
        .iter()
        .map(|&(o, k)| FlightTarget {
            optimises: Some(o),
            ..model.target(eval.choices[k], &eval.tallies[k])
        })
        .collect();
    let objective = settings.objective;
    targets.sort_by(|a, b| {
        (b.optimises == Some(objective))
            .cmp(&(a.optimises == Some(objective)))
            .then_with(|| compare_flight_targets(objective, a, b))
    });
    for (k, t) in targets.iter_mut().enumerate() {
        t.rank = k + 1;
    }
    let baseline = model.target(eval.choices[kb], &eval.tallies[kb]);
    let h_sign = model.mirror;
    Ok(FlightPlan {
        problem: problem.name.clone(),
        kind: "flight",
        objective,
        rule: settings.rule,
        seed: settings.seed,
        samples: settings.samples,
        uncertainty: f.uncertainty,
        open_range_s: model.open_range,
        s_range,
        angular_momentum_range_kg_m2_s: {
            let [a, b] = [h_sign * h_range[0], h_sign * h_range[1]];
            [a.min(b), a.max(b)]
        },
        targets,
        baseline,
        flights: model.flown.load(AtomicOrdering::Relaxed),
    })
}

/// The `x` of the vertex of the least-squares parabola through `(xs,
/// counts)` if it opens downward (`None` otherwise, or for fewer than 3
/// points).
fn parabola_vertex(xs: &[f64], counts: &[u64]) -> Option<f64> {
    let (lo, hi) = (*xs.first()?, *xs.last()?);
    if xs.len() < 3 || hi <= lo {
        return None;
    }
    let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    // Normal equations of y = a t² + b t + c, t = (x − mid) / half.
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    for (&x, &k) in xs.iter().zip(counts) {
        let t = (x - mid) / half;
        let v = [t * t, t, 1.0];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += v[i] * v[j];
            }
            r[i] += v[i] * k as f64;
        }
    }
    // Cramer's rule (a 3 × 3 system, well conditioned on [−1, 1]).
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    if d.abs() < 1e-12 {
        return None;
    }
    let with = |col: usize| {
        let mut a = m;
        for (row, &ri) in a.iter_mut().zip(&r) {
            row[col] = ri;
        }
        det(&a) / d
    };
    let (a, b) = (with(0), with(1));
    (a < 0.0).then(|| mid + half * (-b / (2.0 * a)))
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
