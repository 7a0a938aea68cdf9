//! The flight planner's search (docs/model.md §11.10).
//!
//! # Search (deterministic)
//!
//! 1. A grid of `(s, H)`: 5 points along each variable that is a range.
//!    For each, one [`Flight`](crate::flight::Flight) per `s` and the nominal **opening window**
//!    over `[tuck_duration_s, max(t_fall, open_hi)]` (`t_fall`: the CM
//!    parabola's return to the floor), [`Flight::opening_window`](crate::flight::Flight::opening_window); its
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
//! tie-breaker, [`flight_score`](super::flight_score)); remaining ties are broken towards the
//! earlier candidate in this order, so the same
//! seed gives the same plan (tested).

use std::sync::atomic::Ordering as AtomicOrdering;

use super::model::{Choice, Clipped, Model};
use super::{check_objective, compare_flight_targets, FlightPlan, FlightPlanError, FlightTarget};
use crate::plan::failure::Tally;
use crate::plan::{Objective, PlanSettings, Samples};
use crate::problem::Problem;
use crate::window::linspace;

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

pub(super) fn plan_with(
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
