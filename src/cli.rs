//! The `landing` command line: parse, validate flags into library calls,
//! render. Exit status 0 on success, 2 for bad input or usage, 1 for any
//! other failure.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context};
use clap::{Args, Parser, Subcommand, ValueEnum};
use rayon::prelude::*;

use landing::compare::{self, Strategy};
use landing::model::Touchdown;
use landing::output;
use landing::plan::{self as planner, Objective, PlanSettings};
use landing::reproduce::{self, Reproduction};
use landing::window::{self, WindowSettings};
use landing::{BalanceRule, Problem};

#[derive(Debug, Parser)]
#[command(
    name = "landing",
    version,
    about = "Balanced gymnastics landings after Sheets & Hubbard (2007)",
    long_about = "Balanced gymnastics landings after Sheets & Hubbard (2007): the impact-balance \
                  model, landing windows, and the paper's Figs. 4-9.\n\nPROBLEM is a TOML problem \
                  file or a built-in name: paper-single, paper-double."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Impact and balance for one pre-impact state, as one JSON object.
    Evaluate(EvaluateArgs),
    /// Landing windows over the ω0 range (or at one ω0).
    Window(WindowArgs),
    /// Regenerate the paper's Figs. 4–9 and REPORT.md for both dismounts.
    Reproduce(ReproduceArgs),
    /// Recommended landing targets: the most robust touchdown (θ0, Icm, ω0).
    Plan(PlanArgs),
    /// Compare dismount strategies (one problem each), ranked.
    Compare(CompareArgs),
    /// A browsable HTML report over many problem files.
    Report(ReportArgs),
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
    pub fn check(&self) -> Result<(), Failure> {
        if self.samples == 0 || self.samples > 10_000_000 {
            return Err(usage(anyhow!(
                "flag --samples = {}: expected a count in [1, 10000000]",
                self.samples
            )));
        }
        Ok(())
    }

    pub fn settings(&self, problem: &Problem) -> PlanSettings {
        let mut settings = PlanSettings::new(rule_of(problem, self.rule));
        settings.objective = self.objective.into();
        settings.samples = self.samples;
        settings.seed = self.seed;
        settings
    }
}

#[derive(Debug, Args)]
struct CompareArgs {
    /// Problem files or built-in names, one per strategy.
    #[arg(required = true)]
    problems: Vec<String>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Standard-output format (default: table).
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// Also write compare.csv, compare.json and SVGs into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct ReportArgs {
    /// Problem files or folders of them (searched recursively for *.toml).
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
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

#[derive(Debug, Args)]
struct PlanArgs {
    /// Problem files or built-in names (default: both built-in paper dismounts).
    problems: Vec<String>,
    #[command(flatten)]
    planner: PlannerFlags,
    /// Output format (default: table, or json for a .json --out).
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Rule {
    /// Exact capturability (MODEL.md; the default).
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

#[derive(Debug, Clone, Copy, ValueEnum, PartialEq)]
enum Format {
    Table,
    Csv,
    Json,
}

#[derive(Debug, Args)]
struct EvaluateArgs {
    /// Problem file or built-in name.
    #[arg(default_value = "paper-double")]
    problem: String,
    /// Pre-impact lean θ0 (rad, positive backward), |θ0| < π/2.
    #[arg(long, allow_hyphen_values = true)]
    theta0: f64,
    /// Pre-impact angular velocity ω0 (rad/s), in [H/Imax, H/Imin].
    #[arg(long, allow_hyphen_values = true)]
    omega0: f64,
    /// Balance rule (default: the problem's `model.balance_rule`).
    #[arg(long, value_enum)]
    rule: Option<Rule>,
}

#[derive(Debug, Args)]
struct WindowArgs {
    /// Problem file or built-in name.
    #[arg(default_value = "paper-double")]
    problem: String,
    /// Number of ω0 values evenly spaced over [H/Imax, H/Imin], ends included.
    #[arg(long, default_value_t = 101, allow_hyphen_values = true)]
    omega_steps: usize,
    /// One ω0 (rad/s) instead of the range; in [H/Imax, H/Imin].
    #[arg(long, allow_hyphen_values = true)]
    omega0: Option<f64>,
    /// Balance rule (default: the problem's `model.balance_rule`).
    #[arg(long, value_enum)]
    rule: Option<Rule>,
    /// Output format (default: table on a terminal; otherwise from the --out
    /// extension, else csv).
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct ReproduceArgs {
    /// Output folder.
    #[arg(long, default_value = "results/paper")]
    out: PathBuf,
}

/// A failure and its exit status.
pub enum Failure {
    /// Bad input or usage: exit 2.
    Usage(anyhow::Error),
    /// Anything else: exit 1.
    Runtime(anyhow::Error),
}

impl Failure {
    pub fn code(&self) -> u8 {
        match self {
            Failure::Usage(_) => 2,
            Failure::Runtime(_) => 1,
        }
    }

    pub fn error(&self) -> &anyhow::Error {
        match self {
            Failure::Usage(e) | Failure::Runtime(e) => e,
        }
    }
}

pub fn usage(e: impl Into<anyhow::Error>) -> Failure {
    Failure::Usage(e.into())
}

pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Evaluate(a) => evaluate(a),
        Command::Window(a) => window(a),
        Command::Reproduce(a) => reproduce(a),
        Command::Plan(a) => plan(a),
        Command::Compare(a) => compare(a),
        Command::Report(a) => crate::batch::run(&a.inputs, &a.planner, &a.out),
    }
}

fn load(spec: &str) -> Result<Problem, Failure> {
    Problem::load(spec).map_err(usage)
}

/// `ω0` must be reachable with `Icm` in `[Imin, Imax]` (paper, "Methods").
fn check_omega0(problem: &Problem, omega0: f64) -> Result<f64, Failure> {
    let (lo, hi) = problem.omega0_range();
    // Accept the range ends as printed to 12 significant figures.
    let slack = 1e-12 * hi;
    if !omega0.is_finite() || omega0 < lo - slack || omega0 > hi + slack {
        return Err(usage(anyhow!(
            "{}: flag --omega0 = {omega0}: expected a value in [H/Imax, H/Imin] = [{lo}, {hi}] rad/s",
            problem.source
        )));
    }
    Ok(omega0.clamp(lo, hi))
}

fn rule_of(problem: &Problem, rule: Option<Rule>) -> BalanceRule {
    rule.map(BalanceRule::from)
        .unwrap_or(problem.model.balance_rule)
}

fn evaluate(a: EvaluateArgs) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    let omega0 = check_omega0(&problem, a.omega0)?;
    let half_pi = std::f64::consts::FRAC_PI_2;
    if !a.theta0.is_finite() || a.theta0.abs() >= half_pi {
        return Err(usage(anyhow!(
            "flag --theta0 = {}: expected a lean in (-π/2, π/2) rad",
            a.theta0
        )));
    }
    let rule = rule_of(&problem, a.rule);
    let td = Touchdown::from_omega0(&problem, rule, omega0);
    let e = td.evaluate(a.theta0).ok_or_else(|| {
        Failure::Runtime(anyhow!(
            "the impact equations have no physical root at θ0 = {}, ω0 = {omega0}",
            a.theta0
        ))
    })?;
    print!("{}", output::json(&e));
    Ok(())
}

fn window(a: WindowArgs) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    if a.omega_steps == 0 || a.omega_steps > 1_000_000 {
        return Err(usage(anyhow!(
            "flag --omega-steps = {}: expected a count in [1, 1000000]",
            a.omega_steps
        )));
    }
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
    let format = a.format.unwrap_or_else(|| match &a.out {
        Some(p) if p.extension().is_some_and(|e| e == "json") => Format::Json,
        Some(_) => Format::Csv,
        None if std::io::stdout().is_terminal() => Format::Table,
        None => Format::Csv,
    });
    let text = match format {
        Format::Table => output::windows_table(&problem.name, rule, &windows),
        Format::Csv => output::windows_csv(&windows),
        Format::Json => output::windows_json(&problem.name, rule, &windows),
    };
    match a.out {
        Some(path) => write_file(&path, &text),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

pub fn write_file(path: &Path, text: &str) -> Result<(), Failure> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(usage(anyhow!(
                "flag --out = {}: folder {} does not exist",
                path.display(),
                dir.display()
            )));
        }
    }
    output::write_atomic(path, text.as_bytes())
        .with_context(|| format!("flag --out = {}: cannot write the file", path.display()))
        .map_err(usage)
}

fn reproduce(a: ReproduceArgs) -> Result<(), Failure> {
    let (main, other) = rayon::join(
        || Reproduction::compute(BalanceRule::Capture),
        || Reproduction::compute(BalanceRule::Paper),
    );
    let files = reproduce::files(&main, &other).map_err(|e| Failure::Runtime(e.into()))?;
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("flag --out = {}: cannot create the folder", a.out.display()))
        .map_err(usage)?;
    for (name, text) in &files {
        write_file(&a.out.join(name), text)?;
    }
    let claims = main.claims();
    let held = claims.iter().filter(|c| c.holds).count();
    eprintln!(
        "wrote {} files to {}; {held} of {} reproduction claims hold (balance rule {})",
        files.len(),
        a.out.display(),
        claims.len(),
        main.rule.as_str()
    );
    Ok(())
}

fn plan(a: PlanArgs) -> Result<(), Failure> {
    a.planner.check()?;
    let specs = if a.problems.is_empty() {
        vec!["paper-single".to_string(), "paper-double".to_string()]
    } else {
        a.problems.clone()
    };
    // Every problem is validated before any work.
    let problems = specs
        .iter()
        .map(|s| load(s))
        .collect::<Result<Vec<_>, _>>()?;
    let format = match a.format {
        Some(Format::Csv) => {
            return Err(usage(anyhow!(
                "flag --format = csv: expected table or json for plan"
            )))
        }
        Some(f) => f,
        None => match &a.out {
            Some(p) if p.extension().is_some_and(|e| e == "json") => Format::Json,
            _ => Format::Table,
        },
    };
    let plans: Vec<_> = problems
        .iter()
        .map(|p| planner::plan(p, &a.planner.settings(p)))
        .collect();
    let text = match format {
        Format::Json if plans.len() == 1 => output::json(&plans[0]),
        Format::Json => output::json(&plans),
        _ => plans
            .iter()
            .zip(&problems)
            .map(|(plan, p)| output::plan_table(plan, p.gymnast.inertia_max_kg_m2))
            .collect::<Vec<_>>()
            .join("\n"),
    };
    match a.out {
        Some(path) => write_file(&path, &text),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

fn compare(a: CompareArgs) -> Result<(), Failure> {
    a.planner.check()?;
    let problems = a
        .problems
        .iter()
        .map(|s| load(s))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(dir) = &a.out {
        ensure_dir(dir)?;
    }
    let strategies: Vec<Strategy> = problems
        .par_iter()
        .map(|p| Strategy::compute(p, &a.planner.settings(p)))
        .collect();
    let text = match a.format {
        Format::Table => compare::table(&strategies),
        Format::Csv => compare::csv(&strategies),
        Format::Json => compare::json(&strategies),
    };
    if let Some(dir) = &a.out {
        let mut files = vec![
            ("compare.csv".to_string(), compare::csv(&strategies)),
            ("compare.json".to_string(), compare::json(&strategies)),
        ];
        files.extend(compare::svgs(&strategies).map_err(|e| Failure::Runtime(e.into()))?);
        for (name, body) in &files {
            write_file(&dir.join(name), body)?;
        }
    }
    print!("{text}");
    Ok(())
}

/// Create `dir` (and parents) or fail as bad usage naming `--out`.
pub fn ensure_dir(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("flag --out = {}: cannot create the folder", dir.display()))
        .map_err(usage)
}
