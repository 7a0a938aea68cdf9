//! `landing`: see `landing --help` and README.md.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    match cli::run(cli::Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            cli::to_stderr(&format!("landing: error: {:#}", failure.error()));
            ExitCode::from(failure.code())
        }
    }
}
