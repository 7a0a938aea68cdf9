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
