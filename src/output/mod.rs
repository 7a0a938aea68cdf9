//! Rendering results as CSV, JSON and tables. The model modules return
//! data; only this module (and [`crate::plot`], [`crate::html`]) turn it
//! into text; the command line writes it.

use std::fmt::Write as _;

use serde::Serialize;

use crate::fmt::num;

use crate::balance::BalanceRule;
use crate::window::{Interval, Window};

/// The CSV header of `landing window` (one row per interval). `cut` is
/// empty for an interval bounded by balance edges on both sides, else
/// `below`, `above` or `both`: that end is the `θ0` search bound, not an edge.
pub const WINDOW_CSV_HEADER: [&str; 11] = [
    "omega0_rad_s",
    "icm_kg_m2",
    "r_m",
    "interval",
    "theta0_min_rad",
    "theta0_max_rad",
    "width_rad",
    "time_in_window_s",
    "theta_f_min_rad",
    "theta_f_max_rad",
    "cut",
];

/// Columns `landing window` adds after [`WINDOW_CSV_HEADER`]: the touchdown
/// shape at the row's `Icm` (position `s` on the touchdown line and the three
/// angles, rad); empty for a problem without a body.
pub const WINDOW_SHAPE_COLUMNS: [&str; 4] = [
    "s",
    "hip_flexion_rad",
    "knee_flexion_rad",
    "shoulder_flexion_rad",
];

/// The four shape cells of a row: `s` and the three angles, or four empty
/// cells without a shape.
pub fn shape_cells(shape: Option<&crate::problem::TouchdownShape>) -> [String; 4] {
    match shape {
        Some(t) => [
            num(t.s),
            num(t.hip_flexion_rad),
            num(t.knee_flexion_rad),
            num(t.shoulder_flexion_rad),
        ],
        None => Default::default(),
    }
}

/// A shape for people: `hip 91.7°, knee 0.0°, shoulder 17.2° (s = 0.00)`.
pub fn shape_text(t: &crate::problem::TouchdownShape) -> String {
    format!(
        "hip {:.1}°, knee {:.1}°, shoulder {:.1}° (s = {:.3})",
        t.hip_flexion_rad.to_degrees(),
        t.knee_flexion_rad.to_degrees(),
        t.shoulder_flexion_rad.to_degrees(),
        t.s
    )
}

/// Windows as CSV for `landing window`: [`windows_csv`]'s columns, then
/// [`WINDOW_SHAPE_COLUMNS`] from `problem` (empty without a body).
pub fn windows_csv_with_shapes(problem: &crate::Problem, windows: &[Window]) -> String {
    let base = windows_csv(windows);
    let mut out = String::with_capacity(base.len() * 2);
    let mut lines = base.lines();
    if let Some(h) = lines.next() {
        out.push_str(h);
        out.push(',');
        out.push_str(&WINDOW_SHAPE_COLUMNS.join(","));
        out.push('\n');
    }
    // Rows follow the windows in order: one per interval, or one for an
    // empty window.
    let mut rows = lines;
    for win in windows {
        let cells = shape_cells(problem.touchdown_shape(win.icm_kg_m2).as_ref()).join(",");
        for _ in 0..win.intervals.len().max(1) {
            if let Some(r) = rows.next() {
                out.push_str(r);
                out.push(',');
                out.push_str(&cells);
                out.push('\n');
            }
        }
    }
    out
}

/// The `--svg` picture of a plan with no posture to draw: problem `name`
/// and `why` on one line (no target is a result, not an error).
pub fn no_posture_svg(name: &str, why: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"80\" viewBox=\"0 0 640 80\">\n\
         <rect width=\"640\" height=\"80\" fill=\"white\"/>\n\
         <text x=\"16\" y=\"45\" font-family=\"sans-serif\" font-size=\"16\">{}: {}</text>\n</svg>\n",
        crate::html::escape(name),
        crate::html::escape(why)
    )
}

/// The recommended touchdown posture of `t` as SVG
/// ([`crate::body::figure::touchdown_svg`]): the body at `θ0` over the
/// problem's foot, the window edges as ghosts, titled `title`. A problem
/// without a body is drawn with the `paper-gymnast` body at the nearest
/// `Icm` of its touchdown line, and the title says "illustrative".
pub fn posture_svg(
    problem: &crate::Problem,
    t: &crate::plan::Target,
    title: &str,
) -> Option<String> {
    let p = problem.posture(t.icm_kg_m2)?;
    let label = if p.illustrative {
        format!(
            "{title} — illustrative body (paper-gymnast, de Leva), Icm {:.2} kg m²",
            t.icm_kg_m2
        )
    } else {
        format!("{title} — Icm {:.2} kg m²", t.icm_kg_m2)
    };
    Some(crate::body::figure::touchdown_svg(
        &p.body,
        &p.shape,
        t.theta0_rad,
        &[t.window_min_rad, t.window_max_rad],
        problem.gymnast.toe_m,
        problem.gymnast.heel_m,
        &printable(&label),
    ))
}

/// Several SVG documents side by side in one (each nested at its own width,
/// read from its `width="…"`).
pub fn svg_row(items: &[String]) -> String {
    svg_stack(items, false)
}

/// Several SVG documents one above the other in one (each nested at its
/// own height).
pub fn svg_column(items: &[String]) -> String {
    svg_stack(items, true)
}

fn svg_stack(items: &[String], vertical: bool) -> String {
    let size = |svg: &str, attr: &str| -> f64 {
        let key = format!("{attr}=\"");
        svg.find(&key)
            .and_then(|i| svg[i + key.len()..].split('"').next()?.parse().ok())
            .unwrap_or(0.0)
    };
    let along = if vertical { "height" } else { "width" };
    let across = if vertical { "width" } else { "height" };
    let length: f64 = items.iter().map(|s| size(s, along)).sum();
    let breadth = items.iter().map(|s| size(s, across)).fold(0.0, f64::max);
    let (width, height) = if vertical {
        (breadth, length)
    } else {
        (length, breadth)
    };
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\">\n"
    );
    let mut at = 0.0;
    for svg in items {
        let (x, y) = if vertical { (0.0, at) } else { (at, 0.0) };
        out.push_str(&svg.replacen("<svg ", &format!("<svg x=\"{x:.0}\" y=\"{y:.0}\" "), 1));
        at += size(svg, along);
    }
    out.push_str("</svg>\n");
    out
}

/// `""`, `"below"`, `"above"` or `"both"`: which ends of `iv` are the search
/// bound.
pub fn cut_label(iv: &Interval) -> &'static str {
    match (iv.cut_below, iv.cut_above) {
        (false, false) => "",
        (true, false) => "below",
        (false, true) => "above",
        (true, true) => "both",
    }
}

/// CSV text from a header and rows (in memory: writing cannot fail).
pub fn csv_text<R, F>(header: &[&str], rows: R) -> String
where
    R: IntoIterator<Item = F>,
    F: IntoIterator<Item = String>,
{
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(header);
    for row in rows {
        let _ = w.write_record(row);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// Windows as CSV: one row per interval; a window with no interval gets one
/// row whose `interval` and four window fields are empty.
pub fn windows_csv(windows: &[Window]) -> String {
    let mut rows: Vec<Vec<String>> = Vec::new();
    for win in windows {
        let head = [num(win.omega0_rad_s), num(win.icm_kg_m2), num(win.r_m)];
        let tail = [num(win.theta_f_min_rad), num(win.theta_f_max_rad)];
        if win.intervals.is_empty() {
            let row = head
                .iter()
                .cloned()
                .chain(std::iter::repeat_n(String::new(), 5))
                .chain(tail.iter().cloned())
                .chain([String::new()]);
            rows.push(row.collect());
        }
        for (k, iv) in win.intervals.iter().enumerate() {
            let row = head.iter().cloned().chain([
                k.to_string(),
                num(iv.theta0_min_rad),
                num(iv.theta0_max_rad),
                num(iv.width_rad()),
                num(iv.width_rad() / win.omega0_rad_s.abs()),
            ]);
            let cut = cut_label(iv).to_string();
            rows.push(row.chain(tail.iter().cloned()).chain([cut]).collect());
        }
    }
    csv_text(&WINDOW_CSV_HEADER, rows)
}

#[derive(Serialize)]
struct IntervalJson {
    interval: usize,
    theta0_min_rad: f64,
    theta0_max_rad: f64,
    width_rad: f64,
    time_in_window_s: f64,
    cut_below: bool,
    cut_above: bool,
}

#[derive(Serialize)]
struct WindowJson {
    omega0_rad_s: f64,
    icm_kg_m2: f64,
    r_m: f64,
    theta_f_min_rad: f64,
    theta_f_max_rad: f64,
    width_rad: f64,
    time_in_window_s: f64,
    intervals: Vec<IntervalJson>,
    shape: Option<crate::problem::TouchdownShape>,
}

#[derive(Serialize)]
struct WindowsJson<'a> {
    problem: &'a str,
    rule: BalanceRule,
    windows: Vec<WindowJson>,
}

/// Windows as one JSON object `{"problem", "rule", "windows": [...]}`.
/// Each window also has `"shape"`: the touchdown shape at its `Icm`
/// (`{"s", "hip_flexion_rad", "knee_flexion_rad", "shoulder_flexion_rad"}`),
/// `null` without a body.
pub fn windows_json(problem: &crate::Problem, rule: BalanceRule, windows: &[Window]) -> String {
    let doc = WindowsJson {
        problem: &problem.name,
        rule,
        windows: windows
            .iter()
            .map(|w| WindowJson {
                omega0_rad_s: w.omega0_rad_s,
                icm_kg_m2: w.icm_kg_m2,
                r_m: w.r_m,
                theta_f_min_rad: w.theta_f_min_rad,
                theta_f_max_rad: w.theta_f_max_rad,
                width_rad: w.width_rad(),
                time_in_window_s: w.time_in_window_s(),
                intervals: w
                    .intervals
                    .iter()
                    .enumerate()
                    .map(|(k, iv)| IntervalJson {
                        interval: k,
                        theta0_min_rad: iv.theta0_min_rad,
                        theta0_max_rad: iv.theta0_max_rad,
                        width_rad: iv.width_rad(),
                        time_in_window_s: iv.width_rad() / w.omega0_rad_s.abs(),
                        cut_below: iv.cut_below,
                        cut_above: iv.cut_above,
                    })
                    .collect(),
                shape: problem.touchdown_shape(w.icm_kg_m2),
            })
            .collect(),
    };
    json(&doc)
}

/// Windows as a table for people, radians and degrees.
pub fn windows_table(problem: &str, rule: BalanceRule, windows: &[Window]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} — balance rule: {}",
        printable(problem),
        rule.as_str()
    );
    let _ = writeln!(
        s,
        "{:>9} {:>8} {:>6} {:>3} {:>20} {:>18} {:>16} {:>9} {:>18} {:>5}",
        "ω0 rad/s",
        "Icm kgm²",
        "r m",
        "#",
        "θ0 min…max rad",
        "θ0 min…max °",
        "width rad (°)",
        "time ms",
        "static θf rad",
        "cut"
    );
    for w in windows {
        let static_w = format!("{:+.4}…{:+.4}", w.theta_f_min_rad, w.theta_f_max_rad);
        if w.intervals.is_empty() {
            let _ = writeln!(
                s,
                "{:>9.4} {:>8.4} {:>6.4} {:>3} {:>20} {:>18} {:>16} {:>9} {:>18}",
                w.omega0_rad_s, w.icm_kg_m2, w.r_m, "-", "no balanceable θ0", "", "", "", static_w
            );
        }
        for (k, iv) in w.intervals.iter().enumerate() {
            let _ = writeln!(
                s,
                "{:>9.4} {:>8.4} {:>6.4} {:>3} {:>20} {:>18} {:>16} {:>9.3} {:>18} {:>5}",
                w.omega0_rad_s,
                w.icm_kg_m2,
                w.r_m,
                k,
                format!("{:+.5}…{:+.5}", iv.theta0_min_rad, iv.theta0_max_rad),
                format!(
                    "{:+.2}…{:+.2}",
                    iv.theta0_min_rad.to_degrees(),
                    iv.theta0_max_rad.to_degrees()
                ),
                format!("{:.5} ({:.2})", iv.width_rad(), iv.width_rad().to_degrees()),
                1e3 * iv.width_rad() / w.omega0_rad_s.abs(),
                static_w,
                cut_label(iv)
            );
        }
    }
    s
}

/// Pretty JSON with a trailing newline.
pub fn json<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".to_string());
    s.push('\n');
    s
}

/// `s` with every control character (NUL, newline, escape, DEL, C1…)
/// written as a visible `\u{…}` escape: for one-line text fields of tables
/// and CSV, so a name cannot break a row or carry a raw NUL.
pub fn printable(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}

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
fn failure_table<'a>(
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

fn failure_cells(f: &crate::plan::FailureSplit) -> Vec<String> {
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

/// The recommended touchdown posture of a flight target as SVG: the
/// landing shape at the target's `θ0` over the problem's foot, the edges of
/// the `θ0` window interval containing it as ghosts. `None` without a
/// touchdown or a flight.
pub fn flight_posture_svg(
    problem: &crate::Problem,
    t: &crate::plan::flight::FlightTarget,
    title: &str,
) -> Option<String> {
    let td = t.touchdown?;
    let flight = problem.flight_at(t.s)?.ok()?;
    let edges: Vec<f64> = flight
        .theta0_window(&td, &problem.landing_settings())
        .iter()
        .find(|iv| iv.theta0_min_rad <= td.theta0_rad && td.theta0_rad <= iv.theta0_max_rad)
        .map_or_else(Vec::new, |iv| vec![iv.theta0_min_rad, iv.theta0_max_rad]);
    Some(crate::body::figure::touchdown_svg(
        flight.body(),
        &t.landing_shape,
        td.theta0_rad,
        &edges,
        problem.gymnast.toe_m,
        problem.gymnast.heel_m,
        &printable(&format!(
            "{title} — open at {:.1} ms, Icm {:.2} kg m²",
            1e3 * t.open_s,
            td.icm_kg_m2
        )),
    ))
}
