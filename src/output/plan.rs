//! The plan documents of problems without a flight (docs/model.md §6):
//! the recommendation, the table, the CSV and the failure-split block and
//! columns that the flight plan documents share.

use std::fmt::Write as _;

use crate::fmt::num;

use super::{csv_text, printable, shape_text};

/// The recommendation for people, one sentence: how to touch down at
/// `best`, how early or late one may be, and how often it sticks.
/// `inertia_max_kg_m2` (the straight body) gives "short of straight".
pub fn recommendation(best: &crate::plan::Target, inertia_max_kg_m2: f64) -> String {
    let lean = if best.theta0_rad < 0.0 {
        "forward"
    } else {
        "backward"
    };
    format!(
        "touch down leaning {:.1}° {lean}, body at Icm {:.2} kg m² ({:.2} kg m² short of straight{}), \
         rotating at {:.2} rad/s; you may be {:.1} ms early or late; with the [uncertainty] variability you stick it {:.1} % of the time.",
        best.theta0_deg.abs(),
        best.icm_kg_m2,
        inertia_max_kg_m2 - best.icm_kg_m2,
        best.shape
            .as_ref()
            .map_or(String::new(), |t| format!("; shape {}", shape_text(t))),
        best.omega0_rad_s,
        1e3 * best.timing_tolerance_s,
        100.0 * best.stick_probability
    )
}

/// A plan as a table for people: degrees, milliseconds and percent.
pub fn plan_table(plan: &crate::plan::Plan, inertia_max_kg_m2: f64) -> String {
    use crate::plan::{Objective, Target};
    let mut s = String::new();
    let u = &plan.uncertainty;
    let _ = writeln!(s, "{}", printable(&plan.problem));
    let _ = writeln!(
        s,
        "objective: {}{}; {} Monte Carlo samples, seed {}; balance rule {}",
        plan.objective.as_str().replace('_', " "),
        if plan.objective == Objective::StickProbability {
            " (ties: robust radius)"
        } else {
            ""
        },
        plan.samples,
        plan.seed,
        plan.rule.as_str()
    );
    let _ = writeln!(
        s,
        "uncertainty (1 sd): touchdown timing {:.1} ms, Icm {} kg m², H {:.1} %, vx0 {} m/s, vy0 {} m/s\n",
        1e3 * u.touchdown_timing_s,
        u.icm_kg_m2,
        100.0 * u.angular_momentum_rel,
        u.vx0_m_s,
        u.vy0_m_s
    );
    if plan.targets.is_empty() {
        let _ = writeln!(
            s,
            "no target: no balanceable landing exists for this gymnast and dismount."
        );
        return s;
    }
    let _ = writeln!(
        s,
        "{:>4} {:<18} {:>7} {:>9} {:>8} {:>15} {:>8} {:>9} {:>8} {:>15} {:>22}",
        "rank",
        "optimises",
        "θ0 °",
        "Icm kgm²",
        "ω0 rad/s",
        "window °",
        "margin °",
        "±time ms",
        "in win ms",
        "robust σ (samp)",
        "stick % [95% CI]"
    );
    let row = |s: &mut String, label: &str, t: &Target| {
        let _ = writeln!(
            s,
            "{:>4} {:<18} {:>7.2} {:>9.3} {:>8.3} {:>15} {:>8.2} {:>9.2} {:>8.2} {:>15} {:>22}",
            label,
            t.optimises.map_or("(baseline)", Objective::as_str),
            t.theta0_deg,
            t.icm_kg_m2,
            t.omega0_rad_s,
            format!(
                "{:+.2}…{:+.2}",
                t.window_min_rad.to_degrees(),
                t.window_max_rad.to_degrees()
            ),
            t.margin_rad.to_degrees(),
            1e3 * t.timing_tolerance_s,
            1e3 * t.time_in_window_s,
            format!(
                "{} ({})",
                t.robust_radius.label(),
                t.robust_radius_sampled.label()
            ),
            format!(
                "{:.2} [{:.2}, {:.2}]",
                100.0 * t.stick_probability,
                100.0 * t.stick_probability_ci95[0],
                100.0 * t.stick_probability_ci95[1]
            )
        );
    };
    for t in &plan.targets {
        row(&mut s, &t.rank.to_string(), t);
    }
    if let Some(b) = &plan.baseline {
        row(&mut s, "base", b);
    }
    if plan.targets.iter().any(|t| t.shape.is_some()) {
        let _ = writeln!(
            s,
            "\n{:>4} {:<18} {:>9} {:>7} {:>7} {:>7} {:>10}",
            "rank", "shape at Icm", "Icm kgm²", "hip °", "knee °", "shoul. °", "s"
        );
        let shape_row = |s: &mut String, label: &str, t: &Target| {
            if let Some(sh) = &t.shape {
                let _ = writeln!(
                    s,
                    "{:>4} {:<18} {:>9.3} {:>7.1} {:>7.1} {:>7.1} {:>10.4}",
                    label,
                    t.optimises.map_or("(baseline)", Objective::as_str),
                    t.icm_kg_m2,
                    sh.hip_flexion_rad.to_degrees(),
                    sh.knee_flexion_rad.to_degrees(),
                    sh.shoulder_flexion_rad.to_degrees(),
                    sh.s
                );
            }
        };
        for t in &plan.targets {
            shape_row(&mut s, &t.rank.to_string(), t);
        }
        if let Some(b) = &plan.baseline {
            shape_row(&mut s, "base", b);
        }
    }
    failure_table(
        &mut s,
        false,
        plan.targets
            .iter()
            .map(|t| (t.rank.to_string(), t.optimises, &t.failure_split))
            .chain(
                plan.baseline
                    .iter()
                    .map(|b| ("base".to_string(), None, &b.failure_split)),
            ),
    );
    let best = &plan.targets[0];
    let _ = writeln!(
        s,
        "\nrecommended: {}",
        recommendation(best, inertia_max_kg_m2)
    );
    if let Some(b) = &plan.baseline {
        let _ = writeln!(
            s,
            "baseline (the paper's conclusion: window centre at the largest Icm): stick {:.2} %; the plan gains {} points, margin {}°.",
            100.0 * b.stick_probability,
            crate::fmt::signed(100.0 * (best.stick_probability - b.stick_probability), 2),
            crate::fmt::signed((best.margin_rad - b.margin_rad).to_degrees(), 2)
        );
    }
    if let (Some(first), Some(last)) = (plan.pareto.first(), plan.pareto.last()) {
        let _ = writeln!(
            s,
            "Pareto front over Icm ({} points): margin {:.2}° with {:.2} ms in window at Icm {:.2}, to margin {:.2}° with {:.2} ms at Icm {:.2}.",
            plan.pareto.len(),
            first.margin_rad.to_degrees(),
            1e3 * first.time_in_window_s,
            first.icm_kg_m2,
            last.margin_rad.to_degrees(),
            1e3 * last.time_in_window_s,
            last.icm_kg_m2
        );
    }
    s
}

/// What a forward and a backward fall mean for a split's somersault.
fn rotation_words(split: &crate::plan::FailureSplit) -> &'static str {
    use crate::flight::RotationError;
    match split.forward_fall_is {
        RotationError::UnderRotated => {
            "backward somersault: falling forward = under-rotated, backward = over-rotated"
        }
        RotationError::OverRotated => {
            "forward somersault: falling backward = under-rotated, forward = over-rotated"
        }
    }
}

/// The failure-split block of a plan table: one row per target (label,
/// objective, split), percent of all samples.
pub(super) fn failure_table<'a>(
    s: &mut String,
    flight: bool,
    rows: impl Iterator<
        Item = (
            String,
            Option<crate::plan::Objective>,
            &'a crate::plan::FailureSplit,
        ),
    >,
) {
    let rows: Vec<_> = rows.collect();
    let Some((_, _, first)) = rows.first() else {
        return;
    };
    let no_landing = |x: String| {
        if flight {
            format!(" {x:>10}")
        } else {
            String::new()
        }
    };
    let _ = writeln!(
        s,
        "\nfailure split (% of all samples; {}):",
        rotation_words(first)
    );
    let _ = writeln!(
        s,
        "{:>4} {:<18} {:>8} {:>10} {:>10}{} {:>8} {:>8} {:>8}",
        "rank",
        "optimises",
        "stick %",
        "fall fwd %",
        "fall bwd %",
        no_landing("no land. %".to_string()),
        "other %",
        "under %",
        "over %"
    );
    let pct = |k: u64, n: u64| {
        if n == 0 {
            "-".to_string()
        } else {
            format!("{:.2}", 100.0 * k as f64 / n as f64)
        }
    };
    for (label, o, f) in &rows {
        let n = f.samples;
        let _ = writeln!(
            s,
            "{:>4} {:<18} {:>8} {:>10} {:>10}{} {:>8} {:>8} {:>8}",
            label,
            o.map_or("(baseline)", crate::plan::Objective::as_str),
            pct(f.stuck, n),
            pct(f.falls_forward, n),
            pct(f.falls_backward, n),
            no_landing(pct(f.no_landing, n)),
            pct(f.unclassified, n),
            pct(f.under_rotated, n),
            pct(f.over_rotated, n)
        );
    }
    for (label, _, f) in &rows {
        if !f.no_landing_reasons.is_empty() {
            let reasons: Vec<String> = f
                .no_landing_reasons
                .iter()
                .map(|r| format!("{} {}", r.reason.as_str(), r.count))
                .collect();
            let _ = writeln!(s, "{label:>4} no landing: {}", reasons.join(", "));
        }
    }
}

/// The failure-split columns of the plan CSVs.
pub const FAILURE_CSV_COLUMNS: [&str; 12] = [
    "stuck",
    "falls_forward",
    "falls_backward",
    "no_landing",
    "unclassified",
    "outside_domain",
    "under_rotated",
    "over_rotated",
    "falls_forward_fraction",
    "falls_backward_fraction",
    "no_landing_fraction",
    "forward_fall_is",
];

pub(super) fn failure_cells(f: &crate::plan::FailureSplit) -> Vec<String> {
    vec![
        f.stuck.to_string(),
        f.falls_forward.to_string(),
        f.falls_backward.to_string(),
        f.no_landing.to_string(),
        f.unclassified.to_string(),
        f.outside_domain.to_string(),
        f.under_rotated.to_string(),
        f.over_rotated.to_string(),
        num(f.falls_forward_fraction),
        num(f.falls_backward_fraction),
        num(f.no_landing_fraction),
        match f.forward_fall_is {
            crate::flight::RotationError::UnderRotated => "under_rotated",
            crate::flight::RotationError::OverRotated => "over_rotated",
        }
        .to_string(),
    ]
}

/// The leading columns of `landing plan --format csv` for problems without
/// a flight; [`FAILURE_CSV_COLUMNS`] follow.
pub const PLAN_CSV_COLUMNS: [&str; 17] = [
    "problem",
    "rank",
    "optimises",
    "theta0_rad",
    "omega0_rad_s",
    "icm_kg_m2",
    "angular_momentum_kg_m2_s",
    "r_m",
    "window_min_rad",
    "window_max_rad",
    "margin_rad",
    "timing_tolerance_s",
    "time_in_window_s",
    "robust_radius",
    "stick_probability",
    "stick_ci95_lo",
    "stick_ci95_hi",
];

/// Plans as CSV: one row per target, then the baseline (`rank` = `base`).
pub fn plan_csv(plans: &[crate::plan::Plan]) -> String {
    let header: Vec<&str> = PLAN_CSV_COLUMNS
        .iter()
        .chain(FAILURE_CSV_COLUMNS.iter())
        .copied()
        .collect();
    let mut rows: Vec<Vec<String>> = Vec::new();
    for p in plans {
        let labelled = p
            .targets
            .iter()
            .map(|t| (t.rank.to_string(), t))
            .chain(p.baseline.iter().map(|b| ("base".to_string(), b)));
        for (label, t) in labelled {
            let mut row = vec![
                printable(&p.problem),
                label,
                t.optimises.map_or("baseline", |o| o.as_str()).to_string(),
                num(t.theta0_rad),
                num(t.omega0_rad_s),
                num(t.icm_kg_m2),
                num(t.angular_momentum_kg_m2_s),
                num(t.r_m),
                num(t.window_min_rad),
                num(t.window_max_rad),
                num(t.margin_rad),
                num(t.timing_tolerance_s),
                num(t.time_in_window_s),
                t.robust_radius
                    .sigma()
                    .map_or_else(|| t.robust_radius.status(), num),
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

/// The kind of a touchdown-state plan, as the CSV and JSON outputs label
/// it: `"given"` for a problem that states its touchdown, `"hypothesis"`
/// for a flight problem's derived touchdown state (the plan if she reached
/// it; her chance is the flight plan's).
pub fn touchdown_plan_kind(is_flight: bool) -> &'static str {
    if is_flight {
        "hypothesis"
    } else {
        "given"
    }
}
