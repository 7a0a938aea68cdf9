//! The flight planner's model (docs/model.md §11.10): the flights per
//! `s`, the perturbation of a technique choice and the verdicts of its
//! samples, the nominal opening windows and the band of `H` between two
//! grid points.
//!
//! # Uncertainty: every sample flies
//!
//! The plan's draws `u ~ N(0, I₅)` ([`Samples::shared`], the same seeded
//! draws as the landing planner's) perturb the take-off and the opening,
//! with `σ` =
//! [`FlightUncertainty::sigmas`](crate::problem::FlightUncertainty::sigmas)
//! and `d = sign(H)`:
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

use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};
use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use super::{FlightPlanError, FlightTarget};
use crate::body::Shape;
use crate::flight::{
    Arrival, Fall, Flight, FlightError, LandingSettings, OpeningInterval, OpeningSearch,
    RotationError, Takeoff, Verdict,
};
use crate::plan::failure::{SampleClass, Tally};
use crate::plan::{PlanSettings, Samples};
use crate::problem::{Problem, ProblemFlight};
use crate::stats;

/// A technique choice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Choice {
    pub(super) s: Option<f64>,
    pub(super) h: f64,
    pub(super) open: f64,
}

/// A candidate's opening interval: the full interval and its part inside
/// the `open_s` range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Clipped {
    pub(super) full: OpeningInterval,
    pub(super) lo: f64,
    pub(super) hi: f64,
}

/// The model: flights per `s`, the perturbation, the samples' verdicts.
pub(super) struct Model<'p> {
    problem: &'p Problem,
    pub(super) flight: &'p ProblemFlight,
    landing: LandingSettings,
    sigma: [f64; 5],
    /// −1 for the mirror image (test of the mirror property), else +1.
    pub(super) mirror: f64,
    /// `[tuck_duration_s, max(t_fall, open_hi)]`: where windows are sought.
    window_range: [f64; 2],
    pub(super) open_range: [f64; 2],
    flights: Mutex<Vec<(Option<u64>, Arc<Flight>)>>,
    pub(super) flown: AtomicU64,
}

/// Samples per rayon task (a flight is ~2.5 µs).
const CHUNK: usize = 256;

/// Bisection steps of [`Model::band_between`], each halving an interval of
/// `H`: 40 take a grid spacing below 10⁻¹⁰ of itself.
const BAND_BISECTIONS: usize = 40;

impl<'p> Model<'p> {
    pub(super) fn new(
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
    pub(super) fn tally(
        &self,
        c: Choice,
        samples: &Samples,
        range: std::ops::Range<usize>,
    ) -> Tally {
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
    pub(super) fn count(&self, c: Choice, samples: &Samples, range: std::ops::Range<usize>) -> u64 {
        self.tally(c, samples, range).stuck()
    }

    /// The nominal opening window at `(s, h)` over the window range (empty
    /// if it cannot be searched).
    pub(super) fn window(&self, s: Option<f64>, h: f64) -> Vec<OpeningInterval> {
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
    pub(super) fn clipped(&self, window: &[OpeningInterval]) -> Vec<Clipped> {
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
    pub(super) fn band_between(&self, s: Option<f64>, ha: f64, hb: f64) -> Option<f64> {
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
    pub(super) fn target(&self, c: Choice, tally: &Tally) -> FlightTarget {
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
