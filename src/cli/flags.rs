//! Flags shared by several commands, and turning them into validated
//! library settings.

use anyhow::anyhow;
use clap::{Args, ValueEnum};

use landing::fmt::echo;
use landing::plan::{Objective, PlanSettings};
use landing::{BalanceRule, Problem};

use super::failure::{usage, Failure};

/// A number flag's value parser: a finite number, the text echoed as typed
/// (capped, [`echo`]) when it is not (`1e400` reads as ∞; `nan`, `inf`).
pub fn finite(text: &str) -> Result<f64, String> {
    let x: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number, found `{}`", echo(text)))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!(
            "expected a finite number, found `{}` (reads as {x})",
            echo(text)
        ))
    }
}

/// Planner settings shared by plan, compare and report.
#[derive(Debug, Args)]
pub struct PlannerFlags {
    /// What to maximise.
    #[arg(long, value_enum, default_value = "stick")]
    objective: ObjectiveArg,
    /// Monte Carlo samples, in [1, 10000000].
    #[arg(long, default_value_t = 100_000, allow_hyphen_values = true)]
    samples: usize,
    /// Random seed: the same seed gives the same numbers.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    seed: u64,
    /// Balance rule (default: each problem's `model.balance_rule`).
    #[arg(long, value_enum)]
    rule: Option<Rule>,
}

impl PlannerFlags {
    /// Refuse out-of-range flags (exit 2) before any work.
    pub fn check(&self) -> Result<(), Failure> {
        if self.samples == 0 || self.samples > 10_000_000 {
            return Err(usage(anyhow!(
                "flag --samples = {}: expected a count in [1, 10000000]",
                self.samples
            )));
        }
        Ok(())
    }

    /// The planner settings for one problem.
    pub fn settings(&self, problem: &Problem) -> PlanSettings {
        let mut settings = PlanSettings::new(rule_of(problem, self.rule));
        settings.objective = self.objective.into();
        settings.samples = self.samples;
        settings.seed = self.seed;
        settings
    }
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ObjectiveArg {
    /// Monte Carlo stick probability, ties broken by robust radius.
    Stick,
    /// Distance to the nearer fall boundary.
    Margin,
    /// Time in window.
    Time,
    /// Robust radius (standard deviations).
    Robust,
}

impl From<ObjectiveArg> for Objective {
    fn from(o: ObjectiveArg) -> Self {
        match o {
            ObjectiveArg::Stick => Objective::StickProbability,
            ObjectiveArg::Margin => Objective::Margin,
            ObjectiveArg::Time => Objective::TimeInWindow,
            ObjectiveArg::Robust => Objective::RobustRadius,
        }
    }
}

/// `--rule`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum Rule {
    /// Exact capturability (docs/model.md; the default).
    Capture,
    /// The paper's algorithm, step 4, read literally.
    Paper,
}

impl From<Rule> for BalanceRule {
    fn from(r: Rule) -> Self {
        match r {
            Rule::Capture => BalanceRule::Capture,
            Rule::Paper => BalanceRule::Paper,
        }
    }
}

/// `--format`.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq)]
pub enum Format {
    /// Aligned columns for people.
    Table,
    /// Comma-separated values.
    Csv,
    /// JSON.
    Json,
}

/// `--format` of a command that writes no CSV to standard output (`body`,
/// `flight`): its help and its refusal list only what it accepts.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Default)]
pub enum TextFormat {
    /// Aligned columns for people.
    #[default]
    Table,
    /// JSON.
    Json,
}

/// A problem file or built-in name; bad input is exit 2.
pub fn load(spec: &str) -> Result<Problem, Failure> {
    Problem::load(spec).map_err(usage)
}

/// The balance rule: the flag's, else the problem's.
pub fn rule_of(problem: &Problem, rule: Option<Rule>) -> BalanceRule {
    rule.map(BalanceRule::from)
        .unwrap_or(problem.model.balance_rule)
}

/// `ω0` must be reachable with `Icm` in `[Imin, Imax]` (paper, "Methods";
/// [`Problem::check_omega0`]).
pub fn check_omega0(problem: &Problem, omega0: f64) -> Result<f64, Failure> {
    problem
        .check_omega0(omega0, "flag --omega0")
        .map_err(|e| usage(anyhow!(e)))
}
