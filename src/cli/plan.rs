//! `landing plan`: recommended landing targets for each problem.

use std::path::PathBuf;

use anyhow::anyhow;

use serde::Serialize;

use landing::files::has_extension;
use landing::output;
use landing::plan as planner;
use landing::plan::flight::{check_objective, plan_flight, FlightPlan};
use landing::plan::Plan;

use super::failure::{usage, Failure};
use super::flags::{load, Format, PlannerFlags};
use super::io::{input_files, one_line, out_file, out_file_named, same_target, write_files, Sink};
use super::progress::Ticker;

/// `landing plan` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem files or built-in names (default: both built-in paper dismounts).
    problems: Vec<String>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Output format (default: table, or json for a .json --out, csv for a
    /// .csv --out). CSV: one row per target and the baseline.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Write to this file (atomically) instead of standard output; `-` is
    /// standard output.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the recommended touchdown posture of the first problem
    /// (SVG) to this file: the body at θ0 over its foot, the window edges as
    /// ghosts (a problem without a body is drawn with the paper-gymnast body,
    /// labelled illustrative).
    #[arg(long)]
    svg: Option<PathBuf>,
}

/// A landing plan, or a flight plan for a problem with `[takeoff]`
/// (serialised as the plan itself).
#[derive(Serialize)]
#[serde(untagged)]
enum AnyPlan {
    Landing(Box<Plan>),
    Flight(Box<FlightPlan>),
}

/// Plan every problem and write the plans.
pub fn run(a: Args) -> Result<(), Failure> {
    a.planner.check()?;
    let specs = if a.problems.is_empty() {
        vec!["paper-single".to_string(), "paper-double".to_string()]
    } else {
        a.problems.clone()
    };
    // Every problem is validated before any work.
    let problems = specs
        .iter()
        .map(|s| load(s))
        .collect::<Result<Vec<_>, _>>()?;
    let files: Vec<String> = problems.iter().flat_map(input_files).collect();
    let sink = out_file(a.out.as_deref(), &files)?;
    let svg_sink = match &a.svg {
        Some(p) => {
            let svg = out_file_named("--svg", Some(p), &files)?;
            let clash = match (&sink, &svg) {
                (Sink::File(out), Sink::File(svg)) => same_target(out, svg),
                _ => false,
            };
            // Both on standard output would print the picture and the
            // table one after the other: neither readable.
            if matches!((&sink, &svg), (Sink::Stdout, Sink::Stdout)) {
                return Err(usage(anyhow!(
                    "flag --svg = -: standard output carries the plan; expected a file, or \
                     --out FILE for the plan"
                )));
            }
            if clash {
                return Err(usage(anyhow!(
                    "flag --svg = {}: is where --out writes too; expected two different files",
                    p.display()
                )));
            }
            Some(svg)
        }
        None => None,
    };
    let format = match a.format {
        Some(f) => f,
        None => match &sink {
            Sink::File(p) if has_extension(p, "json") => Format::Json,
            Sink::File(p) if has_extension(p, "csv") => Format::Csv,
            _ => Format::Table,
        },
    };
    // CSV rows of a landing plan and of a flight plan have different
    // columns: one kind per file.
    let flights = problems.iter().filter(|p| p.flight.is_some()).count();
    if format == Format::Csv && flights > 0 && flights < problems.len() {
        // Name what asked for CSV: the flag, or --out's extension.
        let asked = match (&a.format, &sink) {
            (None, Sink::File(p)) => format!("flag --out = {} (written as CSV)", p.display()),
            _ => "flag --format = csv".to_string(),
        };
        return Err(usage(anyhow!(
            "{asked}: expected problems of one kind for a plan CSV (all with [takeoff], flight plans, or all without), or table or json"
        )));
    }
    // Every problem's objective is checked before any plan is made (a
    // flight problem's set-up is checked as it is planned).
    for p in &problems {
        check_objective(p, &a.planner.settings(p)).map_err(usage)?;
    }
    let mut plans: Vec<AnyPlan> = Vec::with_capacity(problems.len());
    for (k, p) in problems.iter().enumerate() {
        let settings = a.planner.settings(p);
        let ticker = Ticker::start(format!(
            "plan [{}/{}] {}",
            k + 1,
            problems.len(),
            one_line(&p.source)
        ));
        let plan = if p.flight.is_some() {
            AnyPlan::Flight(Box::new(plan_flight(p, &settings).map_err(usage)?))
        } else {
            AnyPlan::Landing(Box::new(planner::plan(p, &settings)))
        };
        ticker.stop();
        plans.push(plan);
    }
    let text = match format {
        Format::Json if plans.len() == 1 => output::json(&plans[0]),
        Format::Json => output::json(&plans),
        Format::Csv => {
            let landing: Vec<Plan> = plans
                .iter()
                .filter_map(|p| match p {
                    AnyPlan::Landing(p) => Some((**p).clone()),
                    AnyPlan::Flight(_) => None,
                })
                .collect();
            let flight: Vec<FlightPlan> = plans
                .iter()
                .filter_map(|p| match p {
                    AnyPlan::Flight(p) => Some((**p).clone()),
                    AnyPlan::Landing(_) => None,
                })
                .collect();
            if flight.is_empty() {
                output::plan_csv(&landing)
            } else {
                output::flight_plan_csv(&flight)
            }
        }
        Format::Table => plans
            .iter()
            .zip(&problems)
            .map(|(plan, p)| match plan {
                AnyPlan::Landing(plan) => output::plan_table(plan, p.gymnast.inertia_max_kg_m2),
                AnyPlan::Flight(plan) => output::flight_plan_table(plan),
            })
            .collect::<Vec<_>>()
            .join("\n"),
    };
    if let Some(svg_sink) = svg_sink {
        let first = plans.first().zip(problems.first());
        let svg = first.and_then(|(plan, p)| match plan {
            AnyPlan::Landing(plan) => plan
                .targets
                .first()
                .and_then(|t| output::posture_svg(p, t, "Recommended touchdown posture")),
            AnyPlan::Flight(plan) => plan
                .targets
                .first()
                .and_then(|t| output::flight_posture_svg(p, t, "Recommended touchdown posture")),
        });
        // No target is a result: the picture says so.
        let svg = svg.unwrap_or_else(|| {
            let name = problems.first().map_or("", |p| p.name.as_str());
            let targets = plans.first().map_or(0, |plan| match plan {
                AnyPlan::Landing(plan) => plan.targets.len(),
                AnyPlan::Flight(plan) => plan.targets.len(),
            });
            let why = if targets == 0 {
                "no target, so no touchdown posture to draw"
            } else {
                "the recommended target has no touchdown posture to draw"
            };
            output::no_posture_svg(name, why)
        });
        // With both files: both or neither (a failure writes no file).
        return match (&sink, &svg_sink) {
            (Sink::File(out), Sink::File(svg_path)) => {
                write_files(&[("--out", out, &text), ("--svg", svg_path, &svg)])
            }
            _ => {
                svg_sink.emit_named("--svg", &svg)?;
                sink.emit(&text)
            }
        };
    }
    sink.emit(&text)
}
