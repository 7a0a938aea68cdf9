//! `landing`: see `landing --help` and README.md.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    match cli::parse().and_then(cli::run) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            cli::to_stderr(&format!("landing: error: {:#}", failure.error()));
            ExitCode::from(failure.code())
        }
    }
}
