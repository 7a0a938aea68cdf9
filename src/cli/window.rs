//! `landing window`: landing windows over the ω0 range (or at one ω0).

use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::anyhow;

use landing::files::has_extension;
use landing::model::Touchdown;
use landing::output;
use landing::window::{self, WindowSettings};

use super::failure::{usage, Failure};
use super::flags::{check_omega0, load, rule_of, Format, Rule};
use super::io::{input_files, out_file, Sink};

/// `landing window` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem file or built-in name.
    #[arg(default_value = "paper-double")]
    problem: String,
    /// Number of ω0 values evenly spaced over [H/Imax, H/Imin], ends included.
    #[arg(long, default_value_t = 101, allow_hyphen_values = true)]
    omega_steps: usize,
    /// One ω0 (rad/s) instead of the range; in [H/Imax, H/Imin].
    #[arg(long, allow_hyphen_values = true, value_parser = super::flags::finite)]
    omega0: Option<f64>,
    /// Balance rule (default: the problem's `model.balance_rule`).
    #[arg(long, value_enum)]
    rule: Option<Rule>,
    /// Output format (default: table on a terminal; otherwise from the --out
    /// extension, else csv).
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Write to this file (atomically) instead of standard output; `-` is
    /// standard output.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Compute and write the windows.
pub fn run(a: Args) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    if a.omega_steps == 0 || a.omega_steps > 1_000_000 {
        return Err(usage(anyhow!(
            "flag --omega-steps = {}: expected a count in [1, 1000000]",
            a.omega_steps
        )));
    }
    let sink = out_file(a.out.as_deref(), &input_files(&problem))?;
    let rule = rule_of(&problem, a.rule);
    let settings = WindowSettings::default();
    let windows = match a.omega0 {
        Some(w0) => {
            let w0 = check_omega0(&problem, w0)?;
            vec![window::window(
                &Touchdown::from_omega0(&problem, rule, w0),
                &settings,
            )]
        }
        None => window::band_parallel(&problem, rule, a.omega_steps, &settings),
    };
    let format = a.format.unwrap_or_else(|| match &sink {
        Sink::File(p) if has_extension(p, "json") => Format::Json,
        Sink::File(_) => Format::Csv,
        Sink::Stdout if std::io::stdout().is_terminal() => Format::Table,
        Sink::Stdout => Format::Csv,
    });
    let text = match format {
        Format::Table => output::windows_table(&problem.name, rule, &windows),
        Format::Csv => output::windows_csv_with_shapes(&problem, &windows),
        Format::Json => output::windows_json(&problem, rule, &windows),
    };
    sink.emit(&text)
}
