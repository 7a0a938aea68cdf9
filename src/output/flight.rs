//! The plan documents of flight problems (docs/model.md §11.10): the
//! recommendation, the table and the CSV.

use std::fmt::Write as _;

use crate::fmt::num;

use super::plan::{failure_cells, failure_table};
use super::{csv_text, printable, FAILURE_CSV_COLUMNS};

/// The leading columns of `landing plan --format csv` for flight problems;
/// [`FAILURE_CSV_COLUMNS`] follow.
pub const FLIGHT_PLAN_CSV_COLUMNS: [&str; 24] = [
    "problem",
    "rank",
    "optimises",
    "open_s",
    "s",
    "angular_momentum_kg_m2_s",
    "open_min_s",
    "open_max_s",
    "opening_width_ms",
    "opening_margin_s",
    "opening_intervals",
    "verdict",
    "time_s",
    "theta0_rad",
    "omega0_rad_s",
    "icm_kg_m2",
    "r_m",
    "vx0_m_s",
    "vy0_m_s",
    "rotation_rad",
    "margin_j",
    "stick_probability",
    "stick_ci95_lo",
    "stick_ci95_hi",
];

/// `stuck`, `falls_forward`, `falls_backward` or the no-landing reason.
pub fn verdict_label(v: &crate::flight::Verdict) -> &'static str {
    use crate::flight::Verdict;
    match v {
        Verdict::Stuck => "stuck",
        Verdict::FallsForward => "falls_forward",
        Verdict::FallsBackward => "falls_backward",
        Verdict::NoLanding(r) => r.as_str(),
    }
}

/// Flight plans as CSV: one row per target, then the baseline (`rank` =
/// `base`). `opening_intervals` lists every interval of the window as
/// `min-max` (s) separated by `;`.
pub fn flight_plan_csv(plans: &[crate::plan::flight::FlightPlan]) -> String {
    let header: Vec<&str> = FLIGHT_PLAN_CSV_COLUMNS
        .iter()
        .chain(FAILURE_CSV_COLUMNS.iter())
        .copied()
        .collect();
    let opt = |x: Option<f64>| x.map(num).unwrap_or_default();
    let mut rows: Vec<Vec<String>> = Vec::new();
    for p in plans {
        let labelled = p
            .targets
            .iter()
            .map(|t| (t.rank.to_string(), t))
            .chain(std::iter::once(("base".to_string(), &p.baseline)));
        for (label, t) in labelled {
            let td = t.touchdown.as_ref();
            let f = |g: fn(&crate::flight::TouchdownState) -> f64| opt(td.map(g));
            let mut row = vec![
                printable(&p.problem),
                label,
                t.optimises.map_or("baseline", |o| o.as_str()).to_string(),
                num(t.open_s),
                opt(t.s),
                num(t.angular_momentum_kg_m2_s),
                opt(t.opening_interval.map(|i| i.open_min_s)),
                opt(t.opening_interval.map(|i| i.open_max_s)),
                opt(t.opening_interval.map(|i| i.width_ms())),
                opt(t.opening_margin_s),
                t.opening_window
                    .iter()
                    .map(|i| format!("{}-{}", num(i.open_min_s), num(i.open_max_s)))
                    .collect::<Vec<_>>()
                    .join(";"),
                verdict_label(&t.verdict).to_string(),
                f(|t| t.time_s),
                f(|t| t.theta0_rad),
                f(|t| t.omega0_rad_s),
                f(|t| t.icm_kg_m2),
                f(|t| t.r_m),
                f(|t| t.vx0_m_s),
                f(|t| t.vy0_m_s),
                f(|t| t.rotation_rad),
                opt(t.margin_j),
                num(t.stick_probability),
                num(t.stick_probability_ci95[0]),
                num(t.stick_probability_ci95[1]),
            ];
            row.extend(failure_cells(&t.failure_split));
            rows.push(row);
        }
    }
    csv_text(&header, rows)
}

/// The recommendation sentence of a flight target, as `landing plan`
/// prints it after "recommended: " (and a report page leads with it).
pub fn flight_recommendation(best: &crate::plan::flight::FlightTarget) -> String {
    let shape = &best.landing_shape;
    format!(
        "open at {:.1} ms after take-off ({}), land in hip {:.1}°, knee {:.1}°, shoulder {:.1}°{}, with H {:.2} kg m²/s; touch down after {:.3} s leaning {:.1}° {}; with the [uncertainty] variability you stick it {:.1} % of the time.",
            1e3 * best.open_s,
            match (best.opening_interval, best.opening_margin_s) {
                (Some(i), Some(m)) => format!(
                    "window {:.1}–{:.1} ms, {:.1} ms early or late still sticks",
                    1e3 * i.open_min_s,
                    1e3 * i.open_max_s,
                    1e3 * m
                ),
                _ => "outside the window".to_string(),
            },
            shape.hip_flexion_rad.to_degrees(),
            shape.knee_flexion_rad.to_degrees(),
            shape.shoulder_flexion_rad.to_degrees(),
            best.s.map_or(String::new(), |x| format!(" (s = {x:.3})")),
            best.angular_momentum_kg_m2_s,
            best.touchdown.map_or(f64::NAN, |t| t.time_s),
            best.touchdown.map_or(f64::NAN, |t| t.theta0_rad.to_degrees().abs()),
            if best.touchdown.is_some_and(|t| t.theta0_rad < 0.0) {
                "forward"
            } else {
                "backward"
            },
            100.0 * best.stick_probability
        )
}

/// A flight plan as a table for people: ms, degrees and percent.
pub fn flight_plan_table(plan: &crate::plan::flight::FlightPlan) -> String {
    use crate::plan::flight::FlightTarget;
    use crate::plan::Objective;
    let mut s = String::new();
    let u = &plan.uncertainty;
    let _ = writeln!(s, "{}", printable(&plan.problem));
    let _ = writeln!(
        s,
        "flight plan — objective: {}; {} Monte Carlo samples, each flown, seed {}; balance rule {}; {} flights",
        plan.objective.as_str().replace('_', " "),
        plan.samples,
        plan.seed,
        plan.rule.as_str(),
        plan.flights
    );
    let range = |r: [f64; 2], unit: &str| {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        if r[0] == r[1] {
            format!("{}{unit} (fixed)", num(r[0]))
        } else {
            format!("[{}, {}]{unit}", num(r[0]), num(r[1]))
        }
    };
    let _ = writeln!(
        s,
        "decision: open_s {}; landing shape {}; H {}",
        range(plan.open_range_s, "s"),
        plan.s_range
            .map_or("named (fixed)".to_string(), |r| format!(
                "s {}",
                range(r, "")
            )),
        range(plan.angular_momentum_range_kg_m2_s, "kg m²/s")
    );
    let _ = writeln!(
        s,
        "uncertainty (1 sd, take-off): vx {} m/s, vy {} m/s, H {:.1} %, trunk angle {} rad, opening time {:.1} ms\n",
        num(u.vx_m_s),
        num(u.vy_m_s),
        100.0 * u.angular_momentum_rel,
        num(u.trunk_angle_rad),
        1e3 * u.open_s
    );
    let rows: Vec<(String, &FlightTarget)> = plan
        .targets
        .iter()
        .map(|t| (t.rank.to_string(), t))
        .chain(std::iter::once(("base".to_string(), &plan.baseline)))
        .collect();
    if plan.targets.is_empty() {
        let h = plan.angular_momentum_range_kg_m2_s;
        let ranged = h[0] != h[1] || plan.s_range.is_some_and(|r| r[0] != r[1]);
        // With a ranged s or H only the search's points of (s, H) were
        // looked at: a band between two that miss on the same side is not
        // ruled out.
        let why = if ranged {
            "no opening window meets the open_s range at any (s, H) point of the search: a grid of 5 points per ranged variable, and a band of H sought only between neighbours one under- and one over-rotated when opening at the middle of the range; other bands (of s, or sticking only at other opening times) are not ruled out"
        } else {
            "the open_s range meets no opening window (no opening time in it sticks)"
        };
        let _ = writeln!(s, "no target: {why}; the problem's own technique below.\n");
    }
    let _ = writeln!(
        s,
        "{:>4} {:<18} {:>9} {:>21} {:>9} {:>9} {:>9} {:>9} {:>22}",
        "rank",
        "optimises",
        "open s",
        "opening interval s",
        "width ms",
        "±ms",
        "H kgm²/s",
        "s",
        "stick % [95% CI]"
    );
    for (label, t) in &rows {
        let _ = writeln!(
            s,
            "{:>4} {:<18} {:>9.4} {:>21} {:>9} {:>9} {:>9.2} {:>9} {:>22}",
            label,
            t.optimises.map_or("(baseline)", Objective::as_str),
            t.open_s,
            t.opening_interval
                .map_or("outside the window".to_string(), |i| format!(
                    "{:.4}…{:.4}",
                    i.open_min_s, i.open_max_s
                )),
            t.opening_interval
                .map_or("-".to_string(), |i| format!("{:.2}", i.width_ms())),
            t.opening_margin_s
                .map_or("-".to_string(), |m| format!("{:.2}", 1e3 * m)),
            t.angular_momentum_kg_m2_s,
            t.s.map_or("-".to_string(), |x| format!("{x:.3}")),
            format!(
                "{:.2} [{:.2}, {:.2}]",
                100.0 * t.stick_probability,
                100.0 * t.stick_probability_ci95[0],
                100.0 * t.stick_probability_ci95[1]
            )
        );
    }
    let _ = writeln!(
        s,
        "\n{:>4} {:<18} {:>8} {:>8} {:>9} {:>9} {:>7} {:>8} {:>8} {:>8} {:>9} {:>15}",
        "rank",
        "touchdown",
        "t s",
        "θ0 °",
        "ω0 rad/s",
        "Icm kgm²",
        "r m",
        "vx0 m/s",
        "vy0 m/s",
        "turns",
        "margin J",
        "verdict"
    );
    for (label, t) in &rows {
        match &t.touchdown {
            Some(td) => {
                let _ = writeln!(
                    s,
                    "{:>4} {:<18} {:>8.4} {:>8.2} {:>9.3} {:>9.3} {:>7.4} {:>8.3} {:>8.3} {:>8.3} {:>9.2} {:>15}",
                    label,
                    t.optimises.map_or("(baseline)", Objective::as_str),
                    td.time_s,
                    td.theta0_rad.to_degrees(),
                    td.omega0_rad_s,
                    td.icm_kg_m2,
                    td.r_m,
                    td.vx0_m_s,
                    td.vy0_m_s,
                    td.rotation_rad / std::f64::consts::TAU,
                    t.margin_j.unwrap_or(f64::NAN),
                    verdict_label(&t.verdict)
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "{:>4} {:<18} no landing: {}",
                    label,
                    t.optimises.map_or("(baseline)", Objective::as_str),
                    verdict_label(&t.verdict)
                );
            }
        }
    }
    failure_table(
        &mut s,
        true,
        rows.iter()
            .map(|(l, t)| (l.clone(), t.optimises, &t.failure_split)),
    );
    if let Some(best) = plan.targets.first() {
        let _ = writeln!(s, "\nrecommended: {}", flight_recommendation(best));
        let b = &plan.baseline;
        let _ = writeln!(
            s,
            "baseline (the problem's own technique, open_s {:.4} s): stick {:.2} %; the plan gains {} points.",
            b.open_s,
            100.0 * b.stick_probability,
            crate::fmt::signed(100.0 * (best.stick_probability - b.stick_probability), 2)
        );
    }
    s
}
