//! The `landing` command line: parse, validate flags into library calls,
//! render. Exit status 0 on success, 2 for bad input or usage, 1 for any
//! other failure.
//!
//! Imports go one way: this module declares the commands and dispatches to
//! them; each command (`evaluate`, `window`, `plan`, `compare`, `report`,
//! `reproduce`, `body`, `flight`) uses the shared helpers below it (`failure`, `flags`, `io`,
//! `isolate`) and never this module or another command.

mod body;
mod compare;
mod evaluate;
mod failure;
mod flags;
mod flight;
mod io;
mod plan;
mod progress;
mod report;
mod reproduce;
mod window;

use clap::{Parser, Subcommand};

pub use failure::Failure;
pub use io::to_stderr;

/// The parsed command line.
#[derive(Debug, Parser)]
#[command(
    name = "landing",
    version,
    about = "Balanced gymnastics landings after Sheets & Hubbard (2007)",
    long_about = "Balanced gymnastics landings after Sheets & Hubbard (2007): the impact-balance \
                  model, landing windows, and the paper's Figs. 4-9.\n\nPROBLEM is a TOML problem \
                  file or a built-in name: paper-single, paper-double, paper-gymnast, and the \
                  flight examples floor-double-back-tuck, bar-double-layout, beam-back-tuck, \
                  floor-front-tuck."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Impact and balance for one pre-impact state, as one JSON object.
    Evaluate(evaluate::Args),
    /// Landing windows over the ω0 range (or at one ω0).
    Window(window::Args),
    /// Regenerate the paper's Figs. 4–9 and REPORT.md for both dismounts.
    Reproduce(reproduce::Args),
    /// Recommended landing targets: the most robust touchdown (θ0, Icm, ω0).
    Plan(plan::Args),
    /// Compare dismount strategies (one problem each), ranked.
    Compare(compare::Args),
    /// A browsable HTML report over many problem files.
    Report(report::Args),
    /// A problem's segmental body: its shapes (Icm, r) and segments.
    Body(body::Args),
    /// Fly a flight problem ([takeoff], [technique]) to touchdown: the
    /// touchdown state, its landing, and the opening window.
    Flight(flight::Args),
}

/// Parse the command line. `--help` and `--version` print and exit 0 (a
/// missing command prints the help, exit 2), as clap does; any other
/// usage error is a [`Failure`] of one line, exit 2 ([`clap_message`]).
pub fn parse() -> Result<Cli, Failure> {
    use clap::error::ErrorKind;
    Cli::try_parse().map_err(|e| match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => e.exit(),
        _ => failure::usage(anyhow::anyhow!("{}", clap_message(&e))),
    })
}

/// clap's message on one line, without its `error: ` (the caller adds
/// `landing: error: `) or its usage line, each value it echoes capped
/// ([`landing::fmt::echo`]), and the hint at `--help` last.
fn clap_message(e: &clap::Error) -> String {
    use clap::error::ContextValue;
    let mut text = e.render().to_string();
    let mut echoed: Vec<&str> = Vec::new();
    for (_, value) in e.context() {
        match value {
            ContextValue::String(s) => echoed.push(s),
            ContextValue::Strings(v) => echoed.extend(v.iter().map(String::as_str)),
            _ => {}
        }
    }
    // Longest first, so that a value holding another is cut whole.
    echoed.sort_by_key(|s| std::cmp::Reverse(s.len()));
    for s in echoed {
        if s.chars().count() > landing::fmt::ECHO_MAX_CHARS {
            text = text.replace(s, &landing::fmt::echo(s));
        }
    }
    let parts: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
        })
        .collect();
    let line = parts
        .iter()
        .map(|l| match l.strip_prefix("tip: ") {
            Some(tip) => format!("; {tip}"),
            None => format!(" {l}"),
        })
        .collect::<String>();
    let line = line.trim_start();
    let line = line.strip_prefix("error: ").unwrap_or(line);
    format!("{line} (see --help)")
}

/// Run one parsed command line.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Evaluate(a) => evaluate::run(a),
        Command::Window(a) => window::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Plan(a) => plan::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Report(a) => report::run(a),
        Command::Body(a) => body::run(a),
        Command::Flight(a) => flight::run(a),
    }
}
