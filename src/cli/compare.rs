//! `landing compare`: strategies (one problem each) planned alike and
//! ranked. A strategy whose computation fails in any way (a panic, a
//! non-finite figure) becomes an error row with its message; the others are
//! still ranked and written, and the exit status is 1. A problem file that
//! does not load is bad input: exit 2 before any work, nothing written.

use std::path::PathBuf;

use anyhow::anyhow;

use landing::compare::{self, StrategyResult};
use landing::plan::flight::check_objective;
use landing::report::{self, BatchError};

use super::failure::{runtime, usage, Failure};
use super::flags::{load, Format, PlannerFlags};
use super::io::{input_files, out_names, to_stdout};
use super::progress::Ticker;

/// `landing compare` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem files or built-in names, one per strategy.
    #[arg(required = true)]
    problems: Vec<String>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Standard-output format (default: table).
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// Also write compare.csv, compare.json and SVGs into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Plan, rank and write every strategy.
pub fn run(a: Args) -> Result<(), Failure> {
    a.planner.check()?;
    let problems = a
        .problems
        .iter()
        .map(|s| load(s))
        .collect::<Result<Vec<_>, _>>()?;
    for p in &problems {
        check_objective(p, &a.planner.settings(p)).map_err(usage)?;
    }
    if let Some(dir) = &a.out {
        let names = report::COMPARE_FILES.map(String::from);
        let files: Vec<String> = problems.iter().flat_map(input_files).collect();
        out_names(dir, &names, &files)?;
        report::out_dir(dir).map_err(failure)?;
    }
    // Planned in parallel, each strategy isolated (landing::report).
    let settings = |p: &landing::Problem| a.planner.settings(p);
    let ticker = Ticker::start(format!("compare: {} strategies", problems.len()));
    let strategies = report::compare(&problems, &settings);
    ticker.stop();
    let text = match a.format {
        Format::Table => compare::table(&strategies),
        Format::Csv => compare::csv(&strategies),
        Format::Json => compare::json(&strategies),
    };
    if let Some(dir) = &a.out {
        report::write_compare(dir, &strategies).map_err(failure)?;
    }
    to_stdout(&text)?;
    let failed: Vec<&StrategyResult> = strategies.iter().filter(|s| s.error().is_some()).collect();
    if let Some(first) = failed.first() {
        return Err(runtime(anyhow!(
            "{} of {} strategies failed; first: {}",
            failed.len(),
            strategies.len(),
            first.error().unwrap_or_default()
        )));
    }
    Ok(())
}

/// A batch error as this command's failure: an unusable or unwritable
/// `--out` is exit 2, a figure that cannot be drawn exit 1.
fn failure(e: BatchError) -> Failure {
    let message = anyhow!(e.message("flag --out"));
    match e {
        BatchError::Input(_) | BatchError::Out { .. } => usage(message),
        BatchError::Draw(_) => runtime(message),
    }
}
