//! Reproduction of the paper's Figs. 4–9 for both dismounts, and the check of
//! every item of docs/model.md §8 ("What reproduced means") against what this model
//! computes.
//!
//! The claims and their checks are in `claims.rs`, the body's Fig. 3 in
//! `fig3.rs`, the SVG figures (Figs. 4–9) in `figures.rs` and the files
//! `landing reproduce` writes (the CSVs and `REPORT.md`) in `files.rs`;
//! this file holds the computed dismounts.

pub mod flight;

mod claims;
mod fig3;
mod figures;
mod files;

pub use claims::Claim;
pub use fig3::{BodyLine, Fig3, LineComparison, FIG3_STEPS};
pub use figures::figures;
pub use files::{boundaries_csv, files, report, FILES};

use crate::balance::BalanceRule;
use crate::model::{Evaluation, Touchdown};
use crate::problem::Problem;
use crate::window::{band, Window, WindowSettings};

/// `ω0` values per dismount in the reproduction (the `window` default).
pub const OMEGA_STEPS: usize = 101;

/// One dismount's band and the model's state on both window boundaries.
#[derive(Debug, Clone)]
pub struct DismountFigures {
    /// "single" or "double".
    pub label: &'static str,
    /// The built-in problem.
    pub problem: Problem,
    /// Its band, [`OMEGA_STEPS`] values of `ω0`.
    pub windows: Vec<Window>,
    /// Evaluations at `θ0_min` (fall-forward boundary), one per window that
    /// has an interval, in `ω0` order.
    pub forward: Vec<Evaluation>,
    /// Evaluations at `θ0_max` (fall-backward boundary).
    pub backward: Vec<Evaluation>,
    /// Evaluations on a grid inside every window (for claim 4's "most").
    pub interior: Vec<Evaluation>,
}

impl DismountFigures {
    /// The band and the boundary evaluations of one dismount.
    pub fn compute(label: &'static str, problem: Problem, rule: BalanceRule) -> DismountFigures {
        let windows = band(&problem, rule, OMEGA_STEPS, &WindowSettings::default());
        let mut forward = Vec::new();
        let mut backward = Vec::new();
        let mut interior = Vec::new();
        for w in &windows {
            let (Some(first), Some(last)) = (w.intervals.first(), w.intervals.last()) else {
                continue;
            };
            let td = Touchdown::new(&problem, rule, w.icm_kg_m2, w.omega0_rad_s);
            forward.extend(td.evaluate(first.theta0_min_rad));
            backward.extend(td.evaluate(last.theta0_max_rad));
            for iv in &w.intervals {
                // 21 interior points, ends excluded.
                for k in 1..=21 {
                    let t = iv.theta0_min_rad + iv.width_rad() * k as f64 / 22.0;
                    interior.extend(td.evaluate(t));
                }
            }
        }
        DismountFigures {
            label,
            problem,
            windows,
            forward,
            backward,
            interior,
        }
    }

    fn boundaries(&self) -> impl Iterator<Item = &Evaluation> {
        self.forward.iter().chain(&self.backward)
    }
}

/// Both dismounts.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The balance rule used.
    pub rule: BalanceRule,
    /// The single backward somersault.
    pub single: DismountFigures,
    /// The double backward somersault.
    pub double: DismountFigures,
}

impl Reproduction {
    /// Both built-in dismounts with `rule`.
    pub fn compute(rule: BalanceRule) -> Reproduction {
        let single = Problem::builtin("paper-single").expect("built in");
        let double = Problem::builtin("paper-double").expect("built in");
        Reproduction {
            rule,
            single: DismountFigures::compute("single", single, rule),
            double: DismountFigures::compute("double", double, rule),
        }
    }

    /// Single, then double.
    pub fn dismounts(&self) -> [&DismountFigures; 2] {
        [&self.single, &self.double]
    }
}
