//! The batch report's content: one HTML page per problem, an index with a
//! sortable summary table, and the summary as CSV and JSON. Pages open from
//! disk: SVG inline, no external scripts, styles or fonts. Building them does
//! no I/O; the command line writes them.

use std::fmt::Write as _;

use serde::Serialize;

use crate::charts;
use crate::fmt::num;
use crate::output::printable;
use crate::plan::flight::{plan_flight, FlightPlan};
use crate::plan::{self, Plan, PlanSettings, Target};
use crate::plot::{self, PlotError};
use crate::problem::Problem;
use crate::window::{self, Window};

/// One problem's computed report.
#[derive(Debug, Clone)]
pub struct ProblemReport {
    /// The validated problem.
    pub problem: Problem,
    /// The file as read.
    pub input_text: String,
    /// Its plan.
    pub plan: Plan,
    /// Its landing band over the touchdown `Icm` range.
    pub windows: Vec<Window>,
    /// Its flight plan, for a problem with `[takeoff]` (issue 9).
    pub flight: Option<FlightPlan>,
}

impl ProblemReport {
    /// Plan the problem (and its flight, if it has one) and compute its
    /// band, once each; a flight-planner error (e.g. `--objective robust`
    /// on a flight problem) is the problem's error.
    pub fn compute(
        problem: Problem,
        input_text: String,
        settings: &PlanSettings,
    ) -> Result<Self, String> {
        let flight = match problem.flight {
            Some(_) => Some(plan_flight(&problem, settings).map_err(|e| e.to_string())?),
            None => None,
        };
        let windows = window::touchdown_band(
            &problem,
            settings.rule,
            charts::BAND_STEPS,
            &settings.window,
        );
        let plan = plan::plan(&problem, settings);
        Ok(ProblemReport {
            problem,
            input_text,
            plan,
            windows,
            flight,
        })
    }
}

/// One input of the report: where it came from, its page, and what came of it.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The input path as given (or found).
    pub input: String,
    /// Its page's file name in the report folder.
    pub page: String,
    /// The report, or the error that stopped it.
    pub outcome: Result<Box<ProblemReport>, String>,
}

pub use crate::fmt::escape_markup as escape;

const STYLE: &str = "body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}\
table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #bbb;padding:4px 8px;text-align:right}\
th{background:#eef;cursor:pointer}td.l,th.l{text-align:left}tr.err td{background:#fee}\
pre{background:#f6f6f6;padding:1em;overflow:auto}.fig svg{max-width:100%;height:auto}";

fn head(title: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}</style></head><body>\n",
        escape(title)
    )
}

/// The page of a problem that could not be computed: its input and the
/// message.
pub fn error_page(input: &str, message: &str) -> String {
    format!(
        "{}<p><a href=\"index.html\">← all problems</a></p><h1>Error: {}</h1><p>This problem could not be computed:</p><pre>{}</pre></body></html>\n",
        head(input),
        escape(input),
        escape(message)
    )
}

/// A problem's page (or its error page).
pub fn page(entry: &Entry) -> Result<String, PlotError> {
    let r = match &entry.outcome {
        Ok(r) => r,
        Err(e) => return Ok(error_page(&entry.input, e)),
    };
    let plan = &r.plan;
    let mut s = head(&plan.problem);
    let _ = writeln!(s, "<p><a href=\"index.html\">← all problems</a></p>");
    let _ = writeln!(s, "<h1>{}</h1>", escape(&plan.problem));
    let _ = writeln!(
        s,
        "<p>From <code>{}</code>. Objective {}, {} Monte Carlo samples, seed {}, balance rule {}.</p>",
        escape(&entry.input),
        plan.objective.as_str().replace('_', " "),
        plan.samples,
        plan.seed,
        plan.rule.as_str()
    );
    if let Some(f) = &r.flight {
        // The flight plan's recommendation leads: it is in the gymnast's
        // own controls (its sentence as `landing plan` prints it).
        match f.targets.first() {
            Some(best) => {
                let _ = writeln!(
                    s,
                    "<p><b>Recommended technique:</b> {} (95 % interval {:.1}–{:.1} %)</p>",
                    escape(&crate::output::flight_recommendation(best)),
                    100.0 * best.stick_probability_ci95[0],
                    100.0 * best.stick_probability_ci95[1]
                );
            }
            None => {
                let own = &f.baseline;
                let _ = writeln!(
                    s,
                    "<p><b>No technique target:</b> no opening time in the range {}–{} s sticks. \
                     Her own technique (open at {:.1} ms) sticks {:.1} % of the time: its nominal flight {}.</p>",
                    num(f.open_range_s[0]),
                    num(f.open_range_s[1]),
                    1e3 * own.open_s,
                    100.0 * own.stick_probability,
                    verdict_words(own.verdict)
                );
            }
        }
        flight_section(&mut s, r, f);
    }
    // A flight problem's touchdown-state plan is a hypothesis (the state
    // derived from its take-off, if she reached it), never the headline.
    match (plan.targets.first(), &r.flight) {
        (Some(best), Some(f)) => {
            let _ = writeln!(
                s,
                "<h2>If she reached this touchdown (a hypothesis)</h2><p>{}. Her chance is the flight plan's above. \
                 <b>If she reached it:</b> {} (95 % interval {:.1}–{:.1} %)</p>",
                derived_caveat(f),
                escape(&crate::output::recommendation(
                    best,
                    r.problem.gymnast.inertia_max_kg_m2
                )),
                100.0 * best.stick_probability_ci95[0],
                100.0 * best.stick_probability_ci95[1]
            );
        }
        (Some(best), None) => {
            let _ = writeln!(
                s,
                "<p><b>Recommended:</b> {} (95 % interval {:.1}–{:.1} %)</p>",
                escape(&crate::output::recommendation(
                    best,
                    r.problem.gymnast.inertia_max_kg_m2
                )),
                100.0 * best.stick_probability_ci95[0],
                100.0 * best.stick_probability_ci95[1]
            );
        }
        (None, _) => {
            let _ = writeln!(s, "<p><b>No target:</b> no balanceable landing exists for this gymnast and dismount{}.</p>",
                if r.flight.is_some() { " at the derived touchdown state" } else { "" });
        }
    }

    // Figures: the band with the targets (Fig. 4), width and time (Figs. 8–9).
    let cap = charts::cap_height(&[&r.windows]);
    let mut band = charts::band_series("landing band", 0, &r.windows, false);
    band.extend(charts::static_series("", 0, &r.windows));
    let targets: Vec<&Target> = plan.targets.iter().take(1).collect();
    band.extend(charts::target_series("recommended", 1, &targets, cap));
    if let Some(b) = &plan.baseline {
        band.extend(charts::target_series("baseline", 2, &[b], cap));
    }
    let fig4 = plot::svg(
        &[charts::band_chart("Landing band (Fig. 4)", band)],
        (900, 560),
    )?;
    let bands = [("width", r.windows.as_slice())];
    let fig8 = plot::svg(
        &[charts::against_omega0(
            "Window width (Fig. 8)",
            "θ0_max − θ0_min (rad)",
            &bands,
            Window::width_rad,
        )],
        (560, 400),
    )?;
    let bands = [("time in window", r.windows.as_slice())];
    let fig9 = plot::svg(
        &[charts::against_omega0(
            "Time in window (Fig. 9)",
            "time (s)",
            &bands,
            Window::time_in_window_s,
        )],
        (560, 400),
    )?;
    let _ = writeln!(
        s,
        "<div class=\"fig\">{fig4}</div><div class=\"fig\">{fig8}{fig9}</div>"
    );
    if let Some(svg) = plan
        .targets
        .first()
        .and_then(|t| crate::output::posture_svg(&r.problem, t, "Recommended touchdown posture"))
    {
        let _ = writeln!(s, "<h2>Touchdown posture</h2>");
        let _ = writeln!(
            s,
            "<p>The body at the recommended θ0 over its foot, the window edges as dashed ghosts{}.</p>",
            if r.problem.body.is_none() {
                " (this problem has no body: the paper-gymnast de Leva body at the nearest Icm stands in, illustrative only)"
            } else {
                ""
            }
        );
        let _ = writeln!(s, "<div class=\"fig\">{svg}</div>");
    }

    let _ = writeln!(s, "<h2>Targets</h2>");
    targets_table(&mut s, plan);
    let _ = writeln!(
        s,
        "<h2>Pareto front: margin against time in window over Icm</h2>"
    );
    let _ = writeln!(
        s,
        "<table><thead><tr><th>Icm kg m²</th><th>ω0 rad/s</th><th>θ0 °</th><th>margin °</th><th>time in window ms</th></tr></thead><tbody>"
    );
    for p in &plan.pareto {
        let _ = writeln!(
            s,
            "<tr><td>{:.3}</td><td>{:.3}</td><td>{:.2}</td><td>{:.3}</td><td>{:.3}</td></tr>",
            p.icm_kg_m2,
            p.omega0_rad_s,
            p.theta0_rad.to_degrees(),
            p.margin_rad.to_degrees(),
            1e3 * p.time_in_window_s
        );
    }
    let _ = writeln!(s, "</tbody></table>");
    let u = &plan.uncertainty;
    let _ = writeln!(
        s,
        "<h2>Inputs</h2><p>Uncertainty (1 sd): touchdown timing {} s, Icm {} kg m², angular momentum {} (relative), vx0 {} m/s, vy0 {} m/s.</p><pre>{}</pre>",
        u.touchdown_timing_s,
        u.icm_kg_m2,
        u.angular_momentum_rel,
        u.vx0_m_s,
        u.vy0_m_s,
        escape(&r.input_text)
    );
    let _ = writeln!(s, "</body></html>");
    Ok(s)
}

/// A flight's verdict in words ("sticks", "falls forward", "does not land
/// (floor before last half turn)"): [`crate::output::verdict_label`] for
/// people.
fn verdict_words(v: crate::flight::Verdict) -> String {
    use crate::flight::Verdict;
    let label = crate::output::verdict_label(&v).replace('_', " ");
    match v {
        Verdict::Stuck => "sticks".to_string(),
        Verdict::NoLanding(_) => format!("does not land ({label})"),
        Verdict::FallsForward | Verdict::FallsBackward => label,
    }
}

/// What a flight problem's touchdown-state plan is: the plan of the
/// touchdown state derived from the problem (docs/model.md §11.8), a
/// hypothesis, and whether her own technique's nominal flight reaches a
/// touchdown at all.
fn derived_caveat(f: &FlightPlan) -> String {
    let own = match f.baseline.verdict {
        crate::flight::Verdict::NoLanding(_) => format!(
            "; her own technique's nominal flight {}, so it does not reach this touchdown",
            verdict_words(f.baseline.verdict)
        ),
        _ => String::new(),
    };
    format!(
        "The landing plan of the touchdown state derived from the problem's take-off and landing shape \
         (docs/model.md §11.8), not of her flight{own}"
    )
}

/// A flight problem's section: its flight plan (the gymnast's own controls,
/// every sample flown), the flight strip at the best target and the table.
fn flight_section(s: &mut String, r: &ProblemReport, f: &FlightPlan) {
    let _ = writeln!(s, "<h2>Flight plan: when to open, which landing shape</h2>");
    let _ = writeln!(
        s,
        "<p>This problem starts at take-off (<code>[takeoff]</code>): every Monte Carlo sample flies \
         from a perturbed take-off and opening time to its touchdown: its stick % is her chance. The \
         landing-plan sections below (\"if she reached this touchdown\") are a hypothesis: the plan of \
         its derived touchdown state (docs/model.md §11.8).</p>"
    );
    let best = f.targets.first().unwrap_or(&f.baseline);
    if let Some(svg) = crate::compare::flight_strip(&r.problem, best, &r.problem.name) {
        let _ = writeln!(s, "<div class=\"fig\">{svg}</div>");
    }
    if let Some(svg) = f.targets.first().and_then(|t| {
        crate::output::flight_posture_svg(&r.problem, t, "Recommended touchdown posture")
    }) {
        let _ = writeln!(s, "<div class=\"fig\">{svg}</div>");
    }
    let _ = writeln!(
        s,
        "<pre>{}</pre>",
        escape(&crate::output::flight_plan_table(f))
    );
}

fn targets_table(s: &mut String, plan: &Plan) {
    let _ = writeln!(
        s,
        "<table><thead><tr><th>rank</th><th class=\"l\">optimises</th><th>θ0 °</th><th>Icm kg m²</th><th>ω0 rad/s</th>\
         <th>window °</th><th>margin °</th><th>± timing ms</th><th>time in window ms</th><th>robust σ</th>\
         <th>robust σ sampled</th><th>stick %</th><th>95 % interval</th><th>falls forward %</th><th>falls backward %</th>\
         <th class=\"l\">shape</th></tr></thead><tbody>"
    );
    for (label, t) in plan
        .targets
        .iter()
        .map(|t| (t.rank.to_string(), t))
        .chain(plan.baseline.iter().map(|b| ("baseline".to_string(), b)))
    {
        let _ = writeln!(
            s,
            "<tr><td>{label}</td><td class=\"l\">{}</td><td>{:.2}</td><td>{:.3}</td><td>{:.3}</td><td>{:+.2} … {:+.2}</td>\
             <td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{:.2}</td><td>{:.2}–{:.2}</td><td>{:.2}</td><td>{:.2}</td><td class=\"l\">{}</td></tr>",
            t.optimises.map_or("(paper's conclusion)", |o| o.as_str()),
            t.theta0_deg,
            t.icm_kg_m2,
            t.omega0_rad_s,
            t.window_min_rad.to_degrees(),
            t.window_max_rad.to_degrees(),
            t.margin_rad.to_degrees(),
            1e3 * t.timing_tolerance_s,
            1e3 * t.time_in_window_s,
            t.robust_radius.label(),
            t.robust_radius_sampled.label(),
            100.0 * t.stick_probability,
            100.0 * t.stick_probability_ci95[0],
            100.0 * t.stick_probability_ci95[1],
            100.0 * t.failure_split.falls_forward_fraction,
            100.0 * t.failure_split.falls_backward_fraction,
            t.shape
                .as_ref()
                .map_or("—".to_string(), |t| escape(&crate::output::shape_text(t)))
        );
    }
    let _ = writeln!(s, "</tbody></table>");
}

/// One row of the summary (CSV, JSON and the index table).
#[derive(Debug, Clone, Serialize)]
pub struct SummaryRow {
    /// The input path.
    pub input: String,
    /// Its page in the report folder.
    pub page: String,
    /// "ok", "no target" or "error".
    pub status: String,
    /// The message of an `error` row (it names the file).
    pub error: Option<String>,
    /// The problem's `name`.
    pub name: Option<String>,
    /// What the touchdown-state columns (`theta0_rad` … `shape`) plan:
    /// `"given"`, the problem's own touchdown state; `"hypothesis"`, a
    /// flight problem's derived touchdown state (if she reached it; her
    /// chance is `flight_stick_probability`).
    pub touchdown_plan: Option<&'static str>,
    /// The best target's lean (rad).
    pub theta0_rad: Option<f64>,
    /// The same in degrees.
    pub theta0_deg: Option<f64>,
    /// The best target's `Icm` (kg m²).
    pub icm_kg_m2: Option<f64>,
    /// The best target's `ω0` (rad/s).
    pub omega0_rad_s: Option<f64>,
    /// Distance to the nearer window edge (rad).
    pub margin_rad: Option<f64>,
    /// `margin_rad / ω0` (s).
    pub timing_tolerance_s: Option<f64>,
    /// Window width / `ω0` (s).
    pub time_in_window_s: Option<f64>,
    /// The conic robust radius if finite (standard deviations).
    pub robust_radius_sigma: Option<f64>,
    /// `finite`, `unbounded` or `failed: …` (see [`crate::plan::Radius`]).
    pub robust_radius_status: Option<String>,
    /// Monte Carlo stick probability of the best target.
    pub stick_probability: Option<f64>,
    /// The same for the baseline (the paper's conclusion).
    pub baseline_stick_probability: Option<f64>,
    /// The best target's touchdown shape, when the problem has a body.
    pub shape: Option<crate::problem::TouchdownShape>,
    /// A flight problem's best technique: opening time after take-off (s).
    pub flight_open_s: Option<f64>,
    /// Its stick probability, every sample flown.
    pub flight_stick_probability: Option<f64>,
    /// The problem's own technique's.
    pub flight_baseline_stick_probability: Option<f64>,
    /// Fraction of all samples under-rotated (falls or no landing).
    pub flight_under_rotated_fraction: Option<f64>,
    /// Fraction over-rotated.
    pub flight_over_rotated_fraction: Option<f64>,
}

/// One summary row per entry, in entry order.
pub fn summary(entries: &[Entry]) -> Vec<SummaryRow> {
    entries
        .iter()
        .map(|e| {
            let (status, error, r) = match &e.outcome {
                Ok(r) if r.flight.as_ref().is_some_and(|f| f.targets.is_empty()) => {
                    ("no target", None, Some(r))
                }
                Ok(r) if r.flight.is_none() && r.plan.targets.is_empty() => {
                    ("no target", None, Some(r))
                }
                Ok(r) => ("ok", None, Some(r)),
                Err(msg) => ("error", Some(msg.clone()), None),
            };
            let t = r.and_then(|r| r.plan.targets.first());
            let f = |g: fn(&Target) -> f64| t.map(g);
            let ft = r
                .and_then(|r| r.flight.as_ref())
                .and_then(|f| f.targets.first());
            SummaryRow {
                input: e.input.clone(),
                page: e.page.clone(),
                status: status.to_string(),
                error,
                name: r.map(|r| r.plan.problem.clone()),
                touchdown_plan: r.map(|r| crate::output::touchdown_plan_kind(r.flight.is_some())),
                theta0_rad: f(|t| t.theta0_rad),
                theta0_deg: f(|t| t.theta0_deg),
                icm_kg_m2: f(|t| t.icm_kg_m2),
                omega0_rad_s: f(|t| t.omega0_rad_s),
                margin_rad: f(|t| t.margin_rad),
                timing_tolerance_s: f(|t| t.timing_tolerance_s),
                time_in_window_s: f(|t| t.time_in_window_s),
                robust_radius_sigma: t.and_then(|t| t.robust_radius.sigma()),
                robust_radius_status: t.map(|t| t.robust_radius.status()),
                stick_probability: f(|t| t.stick_probability),
                baseline_stick_probability: r
                    .and_then(|r| r.plan.baseline.as_ref())
                    .map(|b| b.stick_probability),
                shape: t.and_then(|t| t.shape),
                flight_open_s: ft.map(|t| t.open_s),
                flight_stick_probability: ft.map(|t| t.stick_probability),
                flight_baseline_stick_probability: r
                    .and_then(|r| r.flight.as_ref())
                    .map(|f| f.baseline.stick_probability),
                flight_under_rotated_fraction: ft.map(|t| t.failure_split.under_rotated_fraction),
                flight_over_rotated_fraction: ft.map(|t| t.failure_split.over_rotated_fraction),
            }
        })
        .collect()
}

/// The summary as CSV (text fields made printable).
pub fn summary_csv(rows: &[SummaryRow]) -> String {
    let header = [
        "input",
        "page",
        "status",
        "error",
        "name",
        "touchdown_plan",
        "theta0_rad",
        "theta0_deg",
        "icm_kg_m2",
        "omega0_rad_s",
        "margin_rad",
        "timing_tolerance_s",
        "time_in_window_s",
        "robust_radius_sigma",
        "robust_radius_status",
        "stick_probability",
        "baseline_stick_probability",
        "s",
        "hip_flexion_rad",
        "knee_flexion_rad",
        "shoulder_flexion_rad",
        "flight_open_s",
        "flight_stick_probability",
        "flight_baseline_stick_probability",
        "flight_under_rotated_fraction",
        "flight_over_rotated_fraction",
    ];
    let o = |x: Option<f64>| x.map(num).unwrap_or_default();
    let lines = rows.iter().map(|r| {
        vec![
            printable(&r.input),
            printable(&r.page),
            r.status.clone(),
            r.error.as_deref().map(printable).unwrap_or_default(),
            r.name.as_deref().map(printable).unwrap_or_default(),
            r.touchdown_plan.unwrap_or_default().to_string(),
            o(r.theta0_rad),
            o(r.theta0_deg),
            o(r.icm_kg_m2),
            o(r.omega0_rad_s),
            o(r.margin_rad),
            o(r.timing_tolerance_s),
            o(r.time_in_window_s),
            o(r.robust_radius_sigma),
            r.robust_radius_status.clone().unwrap_or_default(),
            o(r.stick_probability),
            o(r.baseline_stick_probability),
        ]
        .into_iter()
        .chain(crate::output::shape_cells(r.shape.as_ref()))
        .chain([
            o(r.flight_open_s),
            o(r.flight_stick_probability),
            o(r.flight_baseline_stick_probability),
            o(r.flight_under_rotated_fraction),
            o(r.flight_over_rotated_fraction),
        ])
        .collect::<Vec<_>>()
    });
    crate::output::csv_text(&header, lines)
}

/// The summary as a JSON array.
pub fn summary_json(rows: &[SummaryRow]) -> String {
    crate::output::json(&rows)
}

/// Sorts the summary table by the clicked column (numbers numerically).
const SORT_SCRIPT: &str = "<script>\n\
document.querySelectorAll('#summary th').forEach(function (th, i) {\n\
  th.addEventListener('click', function () {\n\
    var body = document.querySelector('#summary tbody');\n\
    var rows = Array.prototype.slice.call(body.rows);\n\
    var asc = th.getAttribute('data-asc') !== '1';\n\
    th.setAttribute('data-asc', asc ? '1' : '0');\n\
    rows.sort(function (a, b) {\n\
      var x = a.cells[i].getAttribute('data-v'), y = b.cells[i].getAttribute('data-v');\n\
      var nx = parseFloat(x), ny = parseFloat(y);\n\
      var c = (isNaN(nx) || isNaN(ny)) ? x.localeCompare(y) : nx - ny;\n\
      return asc ? c : -c;\n\
    });\n\
    rows.forEach(function (r) { body.appendChild(r); });\n\
  });\n\
});\n\
</script>\n";

/// `index.html`: every problem in a sortable table linking to its page.
pub fn index(rows: &[SummaryRow]) -> String {
    let failed = rows.iter().filter(|r| r.status == "error").count();
    let mut s = head("Landing report");
    let _ = writeln!(
        s,
        "<h1>Landing report</h1><p>{}, {} failed. Click a column heading to sort.</p>",
        crate::fmt::count(rows.len(), "problem", "problems"),
        failed
    );
    let _ = writeln!(
        s,
        "<table id=\"summary\"><thead><tr><th class=\"l\">problem</th><th class=\"l\">status</th><th>θ0 °</th>\
         <th>Icm kg m²</th><th>ω0 rad/s</th><th>margin °</th><th>± timing ms</th><th>time in window ms</th>\
         <th>robust σ</th><th>stick %</th><th>baseline %</th><th class=\"l\">shape</th>\
         <th>open ms</th><th>flight stick %</th><th>flight baseline %</th></tr></thead><tbody>"
    );
    let cell = |x: Option<f64>, scale: f64, digits: usize| match x {
        Some(v) => format!("<td data-v=\"{}\">{:.*}</td>", num(v), digits, scale * v),
        None => "<td data-v=\"\"></td>".to_string(),
    };
    for r in rows {
        // A flight problem's touchdown-state stick % is a hypothesis: in
        // parentheses, with a tooltip; her chance is the flight stick %.
        let hypothesis = |x: Option<f64>| match x {
            Some(v) if r.touchdown_plan == Some("hypothesis") => format!(
                "<td data-v=\"{}\" title=\"if she reached the derived touchdown (a hypothesis); \
                 her chance is the flight stick %\">({:.2})</td>",
                num(v),
                100.0 * v
            ),
            _ => cell(x, 100.0, 2),
        };
        let label = r.name.clone().unwrap_or_else(|| r.input.clone());
        let class = if r.status == "error" {
            " class=\"err\""
        } else {
            ""
        };
        let status = match &r.error {
            Some(e) => format!("error: {}", escape(e)),
            None => r.status.clone(),
        };
        let _ = writeln!(
            s,
            "<tr{class}><td class=\"l\" data-v=\"{}\"><a href=\"{}\">{}</a></td><td class=\"l\" data-v=\"{}\">{}</td>{}{}{}{}{}{}{}{}{}<td class=\"l\" data-v=\"{}\">{}</td>{}{}{}</tr>",
            escape(&label),
            escape(&r.page),
            escape(&label),
            escape(&r.status),
            status,
            cell(r.theta0_rad, 180.0 / std::f64::consts::PI, 2),
            cell(r.icm_kg_m2, 1.0, 3),
            cell(r.omega0_rad_s, 1.0, 3),
            cell(r.margin_rad, 180.0 / std::f64::consts::PI, 2),
            cell(r.timing_tolerance_s, 1e3, 2),
            cell(r.time_in_window_s, 1e3, 2),
            cell(r.robust_radius_sigma, 1.0, 3),
            hypothesis(r.stick_probability),
            hypothesis(r.baseline_stick_probability),
            r.shape.map_or(String::new(), |t| num(t.s)),
            r.shape
                .as_ref()
                .map_or(String::new(), |t| escape(&crate::output::shape_text(t))),
            cell(r.flight_open_s, 1e3, 1),
            cell(r.flight_stick_probability, 100.0, 2),
            cell(r.flight_baseline_stick_probability, 100.0, 2),
        );
    }
    let _ = writeln!(s, "</tbody></table>");
    if rows.iter().any(|r| r.touchdown_plan == Some("hypothesis")) {
        let _ = writeln!(
            s,
            "<p>For a problem with a take-off (a flight problem) her chance is the <b>flight stick %</b>; \
             its stick % in parentheses is a hypothesis: the plan of its derived touchdown state, if she reached it.</p>"
        );
    }
    let _ = writeln!(s, "{SORT_SCRIPT}</body></html>");
    s
}
