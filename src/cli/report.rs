//! `landing report`: find the problem files, compute them in parallel with a
//! progress display, and write the report folder. One problem that fails in
//! any way (a bad file, a panic, a non-finite figure, a page that cannot be
//! drawn) never stops the others: it gets an error row and an error page,
//! and the exit status is 1. Every file is written atomically.
//!
//! The discovery, page names, isolation and writing are the library's
//! (`landing::report`, shared with the Python package); this command adds
//! the flags, the warnings and the progress display.

use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::anyhow;
use indicatif::{ProgressBar, ProgressStyle};

use landing::fmt::count;
use landing::report::{self, BatchError, Progress};

use super::failure::{runtime, usage, Failure};
use super::flags::PlannerFlags;
use super::io::{one_line, out_names, to_stderr};

/// `landing report` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem files or folders of them (searched recursively for *.toml).
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

/// A batch error as this command's failure: bad inputs and an unusable or
/// unwritable `--out` are exit 2 (as every `--out` failure), a figure that
/// cannot be drawn exit 1.
fn failure(e: BatchError) -> Failure {
    let message = anyhow!(e.message("flag --out"));
    match e {
        BatchError::Input(_) | BatchError::Out { .. } => usage(message),
        BatchError::Draw(_) => runtime(message),
    }
}

/// Compute every problem and write the report.
pub fn run(a: Args) -> Result<(), Failure> {
    a.planner.check()?;
    let found = report::discover(&a.inputs).map_err(failure)?;
    for skipped in &found.skipped {
        to_stderr(&format!("report: warning: {skipped}"));
    }
    let out = a.out.as_path();
    let mut names = report::page_names(&found.files);
    names.extend(report::REPORT_FILES.map(String::from));
    let inputs: Vec<String> = report::report_inputs(&found.files)
        .iter()
        .map(|f| f.display().to_string())
        .collect();
    out_names(out, &names, &inputs)?;
    report::out_dir(out).map_err(failure)?;

    let total = found.files.len();
    let bar = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(total as u64);
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} problems  {elapsed} {msg}")
        {
            bar.set_style(style);
        }
        Some(bar)
    } else {
        None
    };
    let progress = |p: Progress<'_>| match &bar {
        Some(b) => b.inc(1),
        None => {
            let status = if p.ok { "ok" } else { "error" };
            to_stderr(&format!(
                "report: [{}/{}] {}: {status}",
                p.done,
                p.total,
                one_line(p.input)
            ));
        }
    };
    let settings = |p: &landing::Problem| a.planner.settings(p);
    let rows = report::write_report(&found.files, out, &settings, &progress).map_err(failure)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }

    let failed = rows.iter().filter(|r| r.status == "error").count();
    to_stderr(&format!(
        "report: {}, {failed} failed; open {}",
        count(rows.len(), "problem", "problems"),
        out.join("index.html").display()
    ));
    if failed > 0 {
        return Err(runtime(anyhow!(
            "{failed} of {} failed: see {}",
            count(rows.len(), "problem", "problems"),
            out.join("summary.csv").display()
        )));
    }
    Ok(())
}
