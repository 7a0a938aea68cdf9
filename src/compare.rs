//! Comparing dismount strategies: each problem is one strategy (a gymnast,
//! a dismount and optionally a `[strategy]` touchdown range), planned with
//! the same settings and ranked by the plan's objective.
//!
//! A problem with `[takeoff]` (issue 9) is a **technique**: it is also
//! flown by the flight planner ([`crate::plan::flight`]), and its flight
//! plan's best target is what is ranked — tuck against pike in the air,
//! layout against piked landing, single against double, each with the
//! opening time chosen for it under the same physical uncertainty. When
//! every ranked strategy is a technique they are ranked by the flight
//! plan's objective; a technique and a touchdown-only strategy meet on
//! stick probability alone (the one figure both planners measure, each
//! under its own uncertainty model: read such a ranking with care).

use std::fmt::Write as _;

use serde::Serialize;

use crate::charts;
use crate::fmt::num;
use crate::output::printable;
use crate::plan::flight::{compare_flight_targets, plan_flight, FlightPlan, FlightTarget};
use crate::plan::{self, Plan, PlanSettings, StickPoint, Target};
use crate::plot::{self, PlotError};
use crate::problem::Problem;
use crate::window::{self, Window};

/// Points of each strategy's stick-probability-against-`Icm` curve.
pub const CURVE_POINTS: usize = 13;

/// One strategy's plan, band and stick curve.
#[derive(Debug, Clone)]
pub struct StrategyPlan {
    /// The plan, as `landing plan` reports it.
    pub plan: Plan,
    /// Its landing band over the strategy's touchdown `Icm` range.
    pub windows: Vec<Window>,
    /// Stick probability against `Icm`, each at its best lean.
    pub stick_curve: Vec<StickPoint>,
    /// The recommended touchdown posture (SVG, [`crate::output::posture_svg`]),
    /// when there is a target.
    pub posture: Option<String>,
    /// The flight plan, for a problem with `[takeoff]`.
    pub flight: Option<FlightPlan>,
    /// Its flight strip (SVG, [`flight_strip`]) at the best target, or at
    /// the baseline when there is no target.
    pub strip: Option<String>,
}

impl StrategyPlan {
    /// Plan one strategy; for a problem with `[takeoff]` also its flight
    /// (an error there, e.g. an objective the flight planner does not have,
    /// is the strategy's error).
    pub fn compute(problem: &Problem, settings: &PlanSettings) -> Result<StrategyPlan, String> {
        let flight = match problem.flight {
            Some(_) => Some(plan_flight(problem, settings).map_err(|e| e.to_string())?),
            None => None,
        };
        let plan = plan::plan(problem, settings);
        let posture = match &flight {
            Some(f) => f
                .targets
                .first()
                .and_then(|t| crate::output::flight_posture_svg(problem, t, &problem.name)),
            None => plan
                .targets
                .first()
                .and_then(|t| crate::output::posture_svg(problem, t, &problem.name)),
        };
        let strip = flight.as_ref().and_then(|f| {
            let t = f.targets.first().unwrap_or(&f.baseline);
            flight_strip(problem, t, &problem.name)
        });
        Ok(StrategyPlan {
            plan,
            posture,
            windows: window::touchdown_band(
                problem,
                settings.rule,
                charts::BAND_STEPS,
                &settings.window,
            ),
            stick_curve: plan::stick_curve(problem, settings, CURVE_POINTS),
            flight,
            strip,
        })
    }

    /// The best target's stick probability: the flight plan's for a
    /// technique, else the landing plan's.
    pub fn best_stick_probability(&self) -> Option<f64> {
        match &self.flight {
            Some(f) => f.targets.first().map(|t| t.stick_probability),
            None => self.plan.targets.first().map(|t| t.stick_probability),
        }
    }
}

/// The flight strip of a flight target (SVG, [`crate::flight::figure::flight_svg`]):
/// stick figures every [`crate::flight::summary::FIGURE_EVERY_S`] from take-off with the target's landing shape,
/// `H` and opening time, the opening marked, the touchdown posture with the
/// edges of its `θ0` window as ghosts. `None` for a problem without a flight.
pub fn flight_strip(problem: &Problem, t: &FlightTarget, title: &str) -> Option<String> {
    let pf = problem.flight.as_ref()?;
    let flight = problem.flight_at(t.s)?.ok()?;
    let takeoff = crate::flight::Takeoff {
        angular_momentum_kg_m2_s: t.angular_momentum_kg_m2_s,
        ..pf.takeoff
    };
    let ghosts = flight.ghost_leans(&takeoff, t.open_s, &problem.landing_settings());
    Some(crate::flight::figure::flight_svg(
        &flight,
        &takeoff,
        t.open_s,
        crate::flight::summary::FIGURE_EVERY_S,
        &ghosts,
        &printable(&format!("{title} — open at {:.1} ms", 1e3 * t.open_s)),
    ))
}

/// One strategy of a comparison: planned, or the message of what stopped it
/// (an error row; the other strategies are still compared).
#[derive(Debug, Clone)]
pub struct StrategyResult {
    /// Where the problem came from.
    pub source: String,
    /// The problem's `name`.
    pub name: String,
    /// The plan, or why there is none.
    pub outcome: Result<Box<StrategyPlan>, String>,
}

impl StrategyResult {
    /// Plan one strategy (no isolation: see the command line for that).
    pub fn compute(problem: &Problem, settings: &PlanSettings) -> StrategyResult {
        StrategyResult {
            source: problem.source.clone(),
            name: problem.name.clone(),
            outcome: StrategyPlan::compute(problem, settings).map(Box::new),
        }
    }

    /// The plan, if the strategy was planned.
    pub fn planned(&self) -> Option<&StrategyPlan> {
        self.outcome.as_deref().ok()
    }

    /// The best target, if the strategy was planned and has one (for a
    /// technique: the landing plan's on its derived dismount, shown beside
    /// [`StrategyResult::best_flight`]).
    pub fn best(&self) -> Option<&Target> {
        self.planned().and_then(|s| s.plan.targets.first())
    }

    /// The flight plan's best target, for a technique that has one.
    pub fn best_flight(&self) -> Option<&FlightTarget> {
        self.planned()
            .and_then(|s| s.flight.as_ref())
            .and_then(|f| f.targets.first())
    }

    /// The flight plan's baseline (the problem's own technique).
    pub fn baseline_flight(&self) -> Option<&FlightTarget> {
        self.planned()
            .and_then(|s| s.flight.as_ref())
            .map(|f| &f.baseline)
    }

    /// `true` for a problem with `[takeoff]` that was planned.
    pub fn is_technique(&self) -> bool {
        self.planned().is_some_and(|s| s.flight.is_some())
    }

    /// The baseline, if the strategy was planned and has one.
    pub fn baseline(&self) -> Option<&Target> {
        self.planned().and_then(|s| s.plan.baseline.as_ref())
    }

    /// `ok`, `no target` or `error` (the summary's statuses).
    pub fn status(&self) -> &'static str {
        match &self.outcome {
            Err(_) => "error",
            Ok(s) => match &s.flight {
                Some(f) if f.targets.is_empty() => "no target",
                None if s.plan.targets.is_empty() => "no target",
                _ => "ok",
            },
        }
    }

    /// The error message of a failed strategy.
    pub fn error(&self) -> Option<&str> {
        self.outcome.as_ref().err().map(String::as_str)
    }
}

/// Ranks (1 = best) by the plan objective of each strategy's best target
/// (module docs for techniques); strategies with no target come next,
/// failed strategies last; ties keep the input order.
pub fn ranks(strategies: &[StrategyResult]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..strategies.len()).collect();
    let best = |k: usize| {
        let s = &strategies[k];
        s.planned()
            .and_then(|p| s.best().map(|t| (p.plan.objective, t)))
    };
    let techniques = strategies.iter().filter(|s| s.is_technique()).count();
    let touchdowns = strategies
        .iter()
        .filter(|s| s.planned().is_some() && !s.is_technique())
        .count();
    let stick = |k: usize| {
        strategies[k]
            .planned()
            .and_then(StrategyPlan::best_stick_probability)
    };
    let compare = |a: usize, b: usize| {
        if techniques > 0 && touchdowns == 0 {
            let objective = strategies[a].planned().map(|p| p.plan.objective);
            match (
                objective,
                strategies[a].best_flight(),
                strategies[b].best_flight(),
            ) {
                (Some(o), Some(x), Some(y)) => compare_flight_targets(o, x, y),
                _ => std::cmp::Ordering::Equal,
            }
        } else if techniques > 0 {
            match (stick(a), stick(b)) {
                (Some(x), Some(y)) => y.total_cmp(&x),
                _ => std::cmp::Ordering::Equal,
            }
        } else {
            match (best(a), best(b)) {
                (Some((objective, x)), Some((_, y))) => plan::compare_targets(objective, x, y),
                _ => std::cmp::Ordering::Equal,
            }
        }
    };
    let class = |k: usize| match strategies[k].status() {
        "ok" => 0,
        "no target" => 1,
        _ => 2,
    };
    order.sort_by(|&a, &b| class(a).cmp(&class(b)).then_with(|| compare(a, b)));
    let mut rank = vec![0; strategies.len()];
    for (r, k) in order.into_iter().enumerate() {
        rank[k] = r + 1;
    }
    rank
}

#[derive(Serialize)]
struct Row<'a> {
    problem: &'a str,
    name: &'a str,
    rank: usize,
    status: &'a str,
    error: Option<&'a str>,
    target: Option<&'a Target>,
    baseline: Option<&'a Target>,
    #[serde(skip_serializing_if = "Option::is_none")]
    flight_target: Option<&'a FlightTarget>,
    #[serde(skip_serializing_if = "Option::is_none")]
    flight_baseline: Option<&'a FlightTarget>,
}

#[derive(Serialize)]
struct Doc<'a> {
    strategies: Vec<Row<'a>>,
}

/// `{"strategies": [{"problem", "name", "rank", "status", "error", "target",
/// "baseline"}]}` in input order; `target` and `baseline` exactly as
/// `landing plan` reports (`null` for a failed strategy, whose `error` holds
/// the message). A technique (a problem with `[takeoff]`) adds
/// `flight_target` and `flight_baseline` as its flight plan reports them
/// (`target` is then the landing plan of its derived dismount).
pub fn json(strategies: &[StrategyResult]) -> String {
    let rank = ranks(strategies);
    crate::output::json(&Doc {
        strategies: strategies
            .iter()
            .zip(&rank)
            .map(|(s, &r)| Row {
                problem: &s.source,
                name: &s.name,
                rank: r,
                status: s.status(),
                error: s.error(),
                target: s.best(),
                baseline: s.baseline(),
                flight_target: s.best_flight(),
                flight_baseline: s.baseline_flight(),
            })
            .collect(),
    })
}

/// The same rows as CSV, in input order (text fields made printable).
pub fn csv(strategies: &[StrategyResult]) -> String {
    let rank = ranks(strategies);
    let header = [
        "problem",
        "name",
        "rank",
        "status",
        "error",
        "touchdown_plan",
        "theta0_rad",
        "theta0_deg",
        "omega0_rad_s",
        "icm_kg_m2",
        "angular_momentum_kg_m2_s",
        "margin_rad",
        "timing_tolerance_s",
        "time_in_window_s",
        "robust_radius_sigma",
        "robust_radius_status",
        "stick_probability",
        "stick_probability_ci95_lo",
        "stick_probability_ci95_hi",
        "baseline_stick_probability",
        "s",
        "hip_flexion_rad",
        "knee_flexion_rad",
        "shoulder_flexion_rad",
        "flight_open_s",
        "flight_opening_window_ms",
        "flight_angular_momentum_kg_m2_s",
        "flight_s",
        "flight_stick_probability",
        "flight_stick_probability_ci95_lo",
        "flight_stick_probability_ci95_hi",
        "flight_baseline_stick_probability",
        "flight_falls_forward_fraction",
        "flight_falls_backward_fraction",
        "flight_no_landing_fraction",
        "flight_under_rotated_fraction",
        "flight_over_rotated_fraction",
    ];
    let mut rows: Vec<Vec<String>> = Vec::new();
    let opt = |x: Option<f64>| x.map(num).unwrap_or_default();
    for (s, r) in strategies.iter().zip(rank) {
        let t = s.best();
        let f = |g: fn(&Target) -> f64| t.map(|t| num(g(t))).unwrap_or_default();
        rows.push(vec![
            printable(&s.source),
            printable(&s.name),
            r.to_string(),
            s.status().to_string(),
            s.error().map(printable).unwrap_or_default(),
            s.planned()
                .map(|p| crate::output::touchdown_plan_kind(p.flight.is_some()).to_string())
                .unwrap_or_default(),
            f(|t| t.theta0_rad),
            f(|t| t.theta0_deg),
            f(|t| t.omega0_rad_s),
            f(|t| t.icm_kg_m2),
            f(|t| t.angular_momentum_kg_m2_s),
            f(|t| t.margin_rad),
            f(|t| t.timing_tolerance_s),
            f(|t| t.time_in_window_s),
            opt(t.and_then(|t| t.robust_radius.sigma())),
            t.map(|t| t.robust_radius.status()).unwrap_or_default(),
            f(|t| t.stick_probability),
            f(|t| t.stick_probability_ci95[0]),
            f(|t| t.stick_probability_ci95[1]),
            opt(s.baseline().map(|b| b.stick_probability)),
        ]);
        if let Some(row) = rows.last_mut() {
            row.extend(crate::output::shape_cells(t.and_then(|t| t.shape.as_ref())));
            let ft = s.best_flight();
            let g = |g: fn(&FlightTarget) -> f64| ft.map(|t| num(g(t))).unwrap_or_default();
            row.extend([
                g(|t| t.open_s),
                opt(ft.and_then(|t| t.opening_interval.map(|i| i.width_ms()))),
                g(|t| t.angular_momentum_kg_m2_s),
                opt(ft.and_then(|t| t.s)),
                g(|t| t.stick_probability),
                g(|t| t.stick_probability_ci95[0]),
                g(|t| t.stick_probability_ci95[1]),
                opt(s.baseline_flight().map(|b| b.stick_probability)),
                g(|t| t.failure_split.falls_forward_fraction),
                g(|t| t.failure_split.falls_backward_fraction),
                g(|t| t.failure_split.no_landing_fraction),
                g(|t| t.failure_split.under_rotated_fraction),
                g(|t| t.failure_split.over_rotated_fraction),
            ]);
        }
    }
    crate::output::csv_text(&header, rows)
}

/// The ranked table for people (names made printable).
pub fn table(strategies: &[StrategyResult]) -> String {
    let rank = ranks(strategies);
    let mut order: Vec<usize> = (0..strategies.len()).collect();
    order.sort_by_key(|&k| rank[k]);
    let mut s = String::new();
    if let Some(first) = strategies.iter().find_map(StrategyResult::planned) {
        let p = &first.plan;
        let _ = writeln!(
            s,
            "strategies ranked by {}; {} samples, seed {}\n",
            p.objective.as_str().replace('_', " "),
            p.samples,
            p.seed
        );
    }
    let _ = writeln!(
        s,
        "{:>4}  {:<44} {:>7} {:>9} {:>8} {:>8} {:>9} {:>8} {:>9} {:>8} {:>9}",
        "rank",
        "strategy",
        "θ0 °",
        "Icm kgm²",
        "ω0 rad/s",
        "margin °",
        "±time ms",
        "robust σ",
        "stick %",
        "base %",
        "gain pts"
    );
    for k in order {
        let st = &strategies[k];
        let name: String = printable(&st.name).chars().take(44).collect();
        if let Some(e) = st.error() {
            let _ = writeln!(s, "{:>4}  {:<44} error: {}", rank[k], name, printable(e));
            continue;
        }
        if st.is_technique() {
            // A technique's row is its flight plan's best target (the
            // landing-plan columns do not apply: docs in the block below).
            match st.best_flight() {
                Some(t) => {
                    let base = st
                        .baseline_flight()
                        .map_or(f64::NAN, |b| b.stick_probability);
                    let (theta, icm, omega) =
                        t.touchdown.map_or((f64::NAN, f64::NAN, f64::NAN), |td| {
                            (td.theta0_rad.to_degrees(), td.icm_kg_m2, td.omega0_rad_s)
                        });
                    let _ = writeln!(
                        s,
                        "{:>4}  {:<44} {:>7.2} {:>9.3} {:>8.3} {:>8} {:>9} {:>8} {:>9.2} {:>8.2} {:>+9.2}",
                        rank[k],
                        name,
                        theta,
                        icm,
                        omega,
                        "flight",
                        "-",
                        "-",
                        100.0 * t.stick_probability,
                        100.0 * base,
                        100.0 * (t.stick_probability - base)
                    );
                }
                None => {
                    let _ = writeln!(
                        s,
                        "{:>4}  {:<44} no target: no opening time in the range sticks",
                        rank[k], name
                    );
                }
            }
            continue;
        }
        match st.best() {
            Some(t) => {
                let base = st.baseline().map_or(f64::NAN, |b| b.stick_probability);
                let _ = writeln!(
                    s,
                    "{:>4}  {:<44} {:>7.2} {:>9.3} {:>8.3} {:>8.2} {:>9.2} {:>8} {:>9.2} {:>8.2} {:>+9.2}",
                    rank[k],
                    name,
                    t.theta0_deg,
                    t.icm_kg_m2,
                    t.omega0_rad_s,
                    t.margin_rad.to_degrees(),
                    1e3 * t.timing_tolerance_s,
                    t.robust_radius.label(),
                    100.0 * t.stick_probability,
                    100.0 * base,
                    100.0 * (t.stick_probability - base)
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "{:>4}  {:<44} no target: no balanceable landing",
                    rank[k], name
                );
            }
        }
    }
    let techniques: Vec<usize> = {
        let mut t: Vec<usize> = (0..strategies.len())
            .filter(|&k| strategies[k].is_technique())
            .collect();
        t.sort_by_key(|&k| rank[k]);
        t
    };
    if !techniques.is_empty() {
        let _ = writeln!(
            s,
            "\ntechniques (problems with [takeoff]: their rows above are the flight plan's best target, \
             every sample flown; open ms after take-off{}):",
            if techniques.len() < strategies.iter().filter(|s| s.planned().is_some()).count() {
                ", meeting the touchdown-only strategies on stick probability"
            } else {
                ""
            }
        );
        let _ = writeln!(
            s,
            "{:>4}  {:<44} {:>8} {:>9} {:>9} {:>6} {:>9} {:>8} {:>8} {:>8} {:>8}",
            "rank",
            "technique",
            "open ms",
            "window ms",
            "H kgm²/s",
            "s",
            "stick %",
            "base %",
            "under %",
            "over %",
            "no l. %"
        );
        for k in techniques {
            let st = &strategies[k];
            let name: String = printable(&st.name).chars().take(44).collect();
            let base = st
                .baseline_flight()
                .map_or(f64::NAN, |b| b.stick_probability);
            match st.best_flight() {
                Some(t) => {
                    let f = &t.failure_split;
                    let _ = writeln!(
                        s,
                        "{:>4}  {:<44} {:>8.1} {:>9.2} {:>9.2} {:>6} {:>9.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
                        rank[k],
                        name,
                        1e3 * t.open_s,
                        t.opening_interval.map_or(0.0, |i| i.width_ms()),
                        t.angular_momentum_kg_m2_s,
                        t.s.map_or("-".to_string(), |x| format!("{x:.3}")),
                        100.0 * t.stick_probability,
                        100.0 * base,
                        100.0 * f.under_rotated_fraction,
                        100.0 * f.over_rotated_fraction,
                        100.0 * f.no_landing_fraction
                    );
                }
                None => {
                    let _ = writeln!(
                        s,
                        "{:>4}  {:<44} no target: no opening time in the range sticks (baseline {:.2} %)",
                        rank[k],
                        name,
                        100.0 * base
                    );
                }
            }
        }
    }
    let shaped: Vec<usize> = (0..strategies.len())
        .filter(|&k| strategies[k].best().is_some_and(|t| t.shape.is_some()))
        .collect();
    if !shaped.is_empty() {
        let _ = writeln!(s, "\ntouchdown shapes (bodies):");
        let mut shaped = shaped;
        shaped.sort_by_key(|&k| rank[k]);
        for k in shaped {
            if let Some(sh) = strategies[k].best().and_then(|t| t.shape.as_ref()) {
                let name: String = printable(&strategies[k].name).chars().take(44).collect();
                let _ = writeln!(
                    s,
                    "{:>4}  {:<44} {}",
                    rank[k],
                    name,
                    crate::output::shape_text(sh)
                );
            }
        }
    }
    s
}

/// The SVGs [`svgs`] may write, by name: the bands, the stick curves, the
/// postures (when a strategy has one) and the flight strips (when one has a
/// flight).
pub const SVG_FILES: [&str; 4] = [
    "compare-bands.svg",
    "compare-stick.svg",
    "compare-postures.svg",
    "compare-flights.svg",
];

/// The comparison's SVGs: `(file name, SVG)`: bands, stick curves and
/// `compare-postures.svg`, each strategy's recommended touchdown posture
/// side by side (when any has a target). A failed strategy keeps its
/// number and colour but has nothing to draw.
pub fn svgs(strategies: &[StrategyResult]) -> Result<Vec<(String, String)>, PlotError> {
    let planned: Vec<(usize, String, &StrategyPlan)> = strategies
        .iter()
        .enumerate()
        .filter_map(|(k, s)| {
            let p = s.planned()?;
            Some((k, format!("{}. {}", k + 1, printable(&s.name)), p))
        })
        .collect();
    let all: Vec<&[Window]> = planned
        .iter()
        .map(|(_, _, p)| p.windows.as_slice())
        .collect();
    let cap = charts::cap_height(&all);
    let mut band = Vec::new();
    for (k, label, p) in &planned {
        band.extend(charts::band_series(label, *k, &p.windows, false));
        let best: Vec<&Target> = p.plan.targets.first().into_iter().collect();
        band.extend(charts::target_series(label, *k, &best, cap));
    }
    let bands = plot::svg(
        &[charts::band_chart(
            "Landing bands and recommended targets (± margin)",
            band,
        )],
        (1000, 700),
    )?;
    let curves: Vec<(&str, usize, &[StickPoint])> = planned
        .iter()
        .map(|(k, label, p)| (label.as_str(), *k, p.stick_curve.as_slice()))
        .collect();
    let stick = plot::svg(
        &[charts::stick_chart(
            "Stick probability against Icm at touchdown (best lean at each Icm)",
            &curves,
        )],
        (1000, 600),
    )?;
    let postures: Vec<String> = planned
        .iter()
        .filter_map(|(_, _, p)| p.posture.clone())
        .collect();
    let mut out = vec![
        (SVG_FILES[0].to_string(), bands),
        (SVG_FILES[1].to_string(), stick),
    ];
    if !postures.is_empty() {
        out.push((SVG_FILES[2].to_string(), crate::output::svg_row(&postures)));
    }
    let strips: Vec<String> = planned
        .iter()
        .filter_map(|(_, _, p)| p.strip.clone())
        .collect();
    if !strips.is_empty() {
        out.push((SVG_FILES[3].to_string(), crate::output::svg_column(&strips)));
    }
    Ok(out)
}
