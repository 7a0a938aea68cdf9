//! The integration tests, one binary (ripgrep style): each module one part
//! of the model or the command line.

mod balance;
mod batch;
mod body;
mod body_problem;
mod cli;
mod common;
mod control_windows;
mod flight;
mod flight_cli;
mod flight_plan;
mod impact;
mod layers;
mod messages;
mod outputs;
mod plan;
mod plan_hardening;
mod problem;
mod report_flight;
mod reproduction;
mod sweep;
mod techniques;
mod touchdown_line;
mod windows;
mod yeadon_totalmass;
