//! `landing reproduce`: the paper's Figs. 4–9 and REPORT.md.

use std::path::PathBuf;

use landing::reproduce::{self, Reproduction};
use landing::BalanceRule;

use super::failure::{runtime, Failure};
use super::io::{out_dir, out_names, to_stderr, write_files};

/// `landing reproduce` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output folder.
    #[arg(long, default_value = "results/paper")]
    out: PathBuf,
}

/// Compute both rules' reproductions and write the files.
pub fn run(a: Args) -> Result<(), Failure> {
    // Before the work (and before the folder is made ready, as compare and
    // report do): no output file may be a folder.
    out_names(&a.out, &reproduce::FILES.map(String::from), &[])?;
    out_dir(&a.out)?;
    let (main, other) = rayon::join(
        || Reproduction::compute(BalanceRule::Capture),
        || Reproduction::compute(BalanceRule::Paper),
    );
    let files = reproduce::files(&main, &other).map_err(runtime)?;
    // All or none: every temporary file first, then the renames.
    let paths: Vec<PathBuf> = files.iter().map(|(name, _)| a.out.join(name)).collect();
    let outputs: Vec<(&str, &std::path::Path, &str)> = paths
        .iter()
        .zip(&files)
        .map(|(p, (_, text))| ("--out", p.as_path(), text.as_str()))
        .collect();
    write_files(&outputs)?;
    let claims = main.claims();
    let held = claims.iter().filter(|c| c.holds).count();
    to_stderr(&format!(
        "wrote {} files to {}; {held} of {} reproduction claims hold (balance rule {})",
        files.len(),
        a.out.display(),
        claims.len(),
        main.rule.as_str()
    ));
    Ok(())
}
