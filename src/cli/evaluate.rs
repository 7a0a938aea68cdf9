//! `landing evaluate`: impact and balance for one pre-impact state.

use anyhow::anyhow;

use landing::fmt::num;
use landing::model::Touchdown;
use landing::output;

use super::failure::{runtime, usage, Failure};
use super::flags::{check_omega0, load, rule_of, Rule};
use super::io::to_stdout;

/// `landing evaluate` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem file or built-in name.
    #[arg(default_value = "paper-double")]
    problem: String,
    /// Pre-impact lean θ0 (rad, positive backward), |θ0| < π/2.
    #[arg(long, allow_hyphen_values = true, value_parser = super::flags::finite)]
    theta0: f64,
    /// Pre-impact angular velocity ω0 (rad/s), in [H/Imax, H/Imin].
    #[arg(long, allow_hyphen_values = true, value_parser = super::flags::finite)]
    omega0: f64,
    /// Balance rule (default: the problem's `model.balance_rule`).
    #[arg(long, value_enum)]
    rule: Option<Rule>,
}

/// Print the evaluation as JSON.
pub fn run(a: Args) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    let omega0 = check_omega0(&problem, a.omega0)?;
    problem
        .check_theta0(a.theta0, "flag --theta0")
        .map_err(|e| usage(anyhow!(e)))?;
    let rule = rule_of(&problem, a.rule);
    let td = Touchdown::from_omega0(&problem, rule, omega0);
    let e = td.evaluate(a.theta0).ok_or_else(|| {
        runtime(anyhow!(
            "{}: the impact equations have no physical root at θ0 = {} rad, ω0 = {} rad/s",
            problem.source,
            num(a.theta0),
            num(omega0)
        ))
    })?;
    to_stdout(&output::json(&e))
}
