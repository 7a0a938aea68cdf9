//! Problem files: a gymnast, a dismount and model settings, read from TOML and
//! validated before anything is computed. Every rejection names the file, the
//! key, the value and what is allowed; unknown keys are errors.
//!
//! Every number must lie in a documented physical range ([`limits`]): a value
//! outside it is a typo or a unit slip, or puts the model where it means
//! nothing (a 0.5 s "impact" turns the body by several radians, which the
//! impulse–momentum impact of eqs. 1–3 cannot represent). Only regular files
//! are read ([`read_text`]), and no string may hold a control character.
//! The reading itself lives in `read/` (one file per section).

use std::path::Path;

use serde::Serialize;
use thiserror::Error;

use crate::balance::BalanceRule;

mod body;
mod bounds;
mod checks;
mod file;
mod flight;
pub mod limits;
mod line;
mod on_line;
mod read;

pub use body::{BodyModel, NamedShape, ProblemBody, TouchdownShape, TABLE_POINTS};
pub use checks::ArgumentError;
pub(crate) use file::read_text_of;
pub use file::{measurements_path, read_text};
pub use flight::{FlightUncertainty, LandingShape, ProblemFlight};
pub use line::{RadiusLine, RADIUS_LINE_ERROR_M};
pub use on_line::ON_LINE_RAD;

/// Why a problem file was rejected. Every variant names the file (a path or
/// a built-in name); values are shown in short form ([`crate::fmt::num`])
/// and long echoes of the input are cut.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProblemError {
    /// The file exists but could not be read (permissions, not UTF-8, too
    /// large, a symlink loop…).
    #[error("{file}: cannot read the file: {reason}")]
    Read {
        /// The path.
        file: String,
        /// What went wrong.
        reason: String,
    },
    /// The path exists but is not a regular file (a directory, FIFO,
    /// device or socket): it is refused before it is opened, since reading
    /// a FIFO or a device can block forever.
    #[error("{file}: not a regular file but {kind}: expected {expected}")]
    NotAFile {
        /// The path.
        file: String,
        /// What it is instead, e.g. "a directory", "a FIFO (named pipe)".
        kind: String,
        /// What the file should be: "a problem file (TOML)", "a Yeadon
        /// measurement file".
        expected: &'static str,
    },
    /// Neither an existing file nor the name of a built-in problem.
    #[error("{file}: neither a problem file nor a built-in problem (no such file; the built-ins are {builtins})")]
    NotFound {
        /// What was asked for.
        file: String,
        /// The built-in names, comma separated.
        builtins: String,
    },
    /// Not valid TOML.
    #[error("{file}: not a valid TOML file: {reason}")]
    Syntax {
        /// The path.
        file: String,
        /// The parser's message and the line.
        reason: String,
    },
    /// A required key is absent.
    #[error("{file}: missing key `{key}`: expected {allowed}")]
    Missing {
        /// The path.
        file: String,
        /// The dotted key.
        key: String,
        /// What it should hold.
        allowed: String,
    },
    /// A key the format does not have (a typo is never ignored).
    #[error("{file}: unknown key `{key}`: allowed keys here are {allowed}")]
    Unknown {
        /// The path.
        file: String,
        /// The dotted key, control characters escaped, long keys cut.
        key: String,
        /// The keys allowed in that table.
        allowed: String,
    },
    /// A value of the wrong type or outside its range.
    #[error("{file}: key `{key}` = {value}: expected {allowed}")]
    Invalid {
        /// The path.
        file: String,
        /// The dotted key.
        key: String,
        /// The value as given, in short form.
        value: String,
        /// What is allowed, with the range and its unit.
        allowed: String,
    },
}

/// A range of allowed values for one key, with its unit. The ends are
/// closed unless `lo_open`/`hi_open` say otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// `lo` itself is not allowed.
    pub lo_open: bool,
    /// `hi` itself is not allowed.
    pub hi_open: bool,
    /// The unit, as shown in messages (`"m"`, `"kg m²"`, `""`).
    pub unit: &'static str,
}

impl Limit {
    /// `[lo, hi]`.
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Limit {
        Limit {
            lo,
            hi,
            lo_open: false,
            hi_open: false,
            unit,
        }
    }

    /// `(lo, hi]`.
    pub const fn open_below(lo: f64, hi: f64, unit: &'static str) -> Limit {
        Limit {
            lo,
            hi,
            lo_open: true,
            hi_open: false,
            unit,
        }
    }

    /// `[lo, hi)`.
    pub const fn open_above(lo: f64, hi: f64, unit: &'static str) -> Limit {
        Limit {
            lo,
            hi,
            lo_open: false,
            hi_open: true,
            unit,
        }
    }

    /// Whether `x` lies in the range (never for NaN).
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.lo_open {
            x > self.lo
        } else {
            x >= self.lo
        };
        let below = if self.hi_open {
            x < self.hi
        } else {
            x <= self.hi
        };
        above && below
    }

    /// The range as text, e.g. `(0, 0.5] m`; each end to 6 significant
    /// figures (ends derived from other keys, such as `mass_kg × k²`, would
    /// otherwise show floating-point noise), rounded inward (`round6_up`
    /// the lower, `round6_down` the upper, of `problem/bounds.rs`), so that
    /// an end shown is itself allowed.
    pub fn describe(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!(
            "{}{}, {}{}{unit}",
            if self.lo_open { "(" } else { "[" },
            crate::fmt::num(bounds::round6_up(self.lo)),
            crate::fmt::num(bounds::round6_down(self.hi)),
            if self.hi_open { ")" } else { "]" },
        )
    }
}

/// `x` rounded to 6 significant figures, for text.
pub(crate) fn round6(x: f64) -> f64 {
    format!("{x:.5e}").parse().unwrap_or(x)
}

/// The gymnast (paper, Table 1 and Fig. 3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gymnast {
    /// Standing height (m); informational only.
    pub height_m: Option<f64>,
    /// Body mass `m` (kg).
    pub mass_kg: f64,
    /// Ankle to toe, horizontal, `dt` (m).
    pub toe_m: f64,
    /// Ankle to heel, horizontal, `dh` (m).
    pub heel_m: f64,
    /// Most tucked (kg m²).
    pub inertia_min_kg_m2: f64,
    /// Straight, arms up (kg m²).
    pub inertia_max_kg_m2: f64,
    /// `[Icm (kg m²), r (m)]` points, `Icm` strictly increasing; `r(Icm)` is
    /// piecewise linear between them (Fig. 3). For a segment body, the
    /// dense table of its touchdown line (exact body values at the nodes).
    pub radius_curve: Vec<[f64; 2]>,
    /// A segment body's touchdown line ([`RadiusLine`]): `r(Icm)` between
    /// the nodes is then the exact body's, not the linear interpolant.
    /// `None` for a `[gymnast]` curve (and a one-shape line).
    #[serde(skip)]
    pub line: Option<RadiusLine>,
}

impl Gymnast {
    /// Ankle-to-CM distance at `Icm` (m): piecewise-linear interpolation of
    /// `radius_curve`, or on a segment body's touchdown line the body's own
    /// `r` ([`RadiusLine`], within [`RADIUS_LINE_ERROR_M`]).
    ///
    /// Total over `f64`, never panics: an `Icm` below the curve's first
    /// point (including −∞) gives the first point's `r`, one above its last
    /// (including +∞) the last point's — the curve is clamped to its ends.
    /// A NaN `Icm` gives NaN (there is no configuration to clamp, and a
    /// finite `r` would hide the caller's NaN); callers that may produce a
    /// NaN `Icm` must check for it. An empty curve (which no validated
    /// problem has) gives NaN too.
    pub fn radius_m(&self, icm_kg_m2: f64) -> f64 {
        let c = &self.radius_curve;
        let (Some(&first), Some(&last)) = (c.first(), c.last()) else {
            return f64::NAN;
        };
        if icm_kg_m2.is_nan() {
            return f64::NAN;
        }
        if icm_kg_m2 <= first[0] {
            return first[1];
        }
        if icm_kg_m2 >= last[0] {
            return last[1];
        }
        if let Some(line) = &self.line {
            return line.locate(c, icm_kg_m2).1;
        }
        // first[0] < Icm < last[0], so 1 <= k <= len − 1 on a sorted curve;
        // the clamp keeps an unsorted (unvalidated) curve from indexing out.
        let k = c
            .partition_point(|p| p[0] <= icm_kg_m2)
            .clamp(1, c.len() - 1);
        let [x0, y0] = c[k - 1];
        let [x1, y1] = c[k];
        y0 + (y1 - y0) * (icm_kg_m2 - x0) / (x1 - x0)
    }
}

/// The flight that ends at touchdown (paper, Table 2).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Dismount {
    /// Flight angular momentum about the CM, `Hcm` (kg m²/s), positive
    /// backward, negative for a forward somersault (never 0). For a problem that gives a range instead, its midpoint (what
    /// `window` and `evaluate` use).
    pub angular_momentum_kg_m2_s: f64,
    /// `[lo, hi]` (kg m²/s) when the gymnast may choose how much rotation to
    /// generate: the planner then searches `H` too.
    pub angular_momentum_range_kg_m2_s: Option<[f64; 2]>,
    /// Pre-impact CM velocity, forward (m/s).
    pub vx0_m_s: f64,
    /// Pre-impact CM velocity, up (m/s); negative (falling).
    pub vy0_m_s: f64,
    /// `(release_vy_m_s, flight_time_s)` when `vy0` was derived from them as
    /// `vy0 = vyr − g t` (paper, "Methods").
    pub release: Option<[f64; 2]>,
}

/// Model settings (docs/model.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelSettings {
    /// Duration of the impact phase, `dt_imp` in eqs. 1–3 (s); in
    /// [`limits::IMPACT_DURATION_S`].
    pub impact_duration_s: f64,
    /// Gravitational acceleration `g` (m/s²); in [`limits::GRAVITY_M_S2`].
    pub gravity_m_s2: f64,
    /// Which balance rule decides a landing.
    pub balance_rule: BalanceRule,
}

/// The paper's settings: 0.04 s impact, g = 9.81 m/s², the `capture` rule.
impl Default for ModelSettings {
    fn default() -> Self {
        ModelSettings {
            impact_duration_s: 0.04,
            gravity_m_s2: 9.81,
            balance_rule: BalanceRule::Capture,
        }
    }
}

/// Standard deviations of what the gymnast does not control exactly, for
/// the planner's robustness figures (`[uncertainty]`; README.md gives the
/// reasons for the defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Uncertainty {
    /// Touchdown early or late (s): moves `θ0` by `ω0 · dt`.
    pub touchdown_timing_s: f64,
    /// Body configuration at touchdown (kg m²): changes `ω0 = H / Icm` and `r`.
    pub icm_kg_m2: f64,
    /// Flight angular momentum, relative (1 = 100 %).
    pub angular_momentum_rel: f64,
    /// Pre-impact forward CM velocity (m/s).
    pub vx0_m_s: f64,
    /// Pre-impact vertical CM velocity (m/s).
    pub vy0_m_s: f64,
}

/// README.md "Problem files" gives the reasons for these.
impl Default for Uncertainty {
    fn default() -> Self {
        Uncertainty {
            touchdown_timing_s: 0.005,
            icm_kg_m2: 0.2,
            angular_momentum_rel: 0.02,
            vx0_m_s: 0.05,
            vy0_m_s: 0.05,
        }
    }
}

impl Uncertainty {
    /// The standard deviations in a fixed order (timing, Icm, H, vx0, vy0).
    pub fn sigmas(&self) -> [f64; 5] {
        [
            self.touchdown_timing_s,
            self.icm_kg_m2,
            self.angular_momentum_rel,
            self.vx0_m_s,
            self.vy0_m_s,
        ]
    }
}

/// A landing strategy's restriction of the touchdown configuration
/// (`[strategy]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Strategy {
    /// `[lo, hi]` (kg m²) inside the body's range: a layout landing near
    /// `inertia_max`, a tucked or piked one lower.
    pub touchdown_icm_range_kg_m2: Option<[f64; 2]>,
}

/// A validated problem.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Problem {
    /// A one-line title: non-empty, no control characters, at most
    /// [`limits::NAME_MAX_CHARS`] characters.
    pub name: String,
    /// Where it came from: a path, or the built-in name.
    pub source: String,
    /// The gymnast's body.
    pub gymnast: Gymnast,
    /// The flight that ends at touchdown.
    pub dismount: Dismount,
    /// Model settings (`[model]`, or the paper's).
    pub model: ModelSettings,
    /// Standard deviations for the planner (`[uncertainty]`, or defaults).
    pub uncertainty: Uncertainty,
    /// The touchdown restriction (`[strategy]`, or none).
    pub strategy: Strategy,
    /// The segmental body (`[body]`), when the problem has one instead of
    /// `[gymnast]`'s inertia range and radius curve.
    pub body: Option<ProblemBody>,
    /// The flight from take-off (`[takeoff]` and `[technique]`, issue 9),
    /// when the problem has one; it then has a `body` too.
    pub flight: Option<ProblemFlight>,
}

/// The built-in problems: `(name, TOML text)`, Tables 1–2 of the paper;
/// `paper-gymnast` is the double with a de Leva body instead of Fig. 3;
/// the four flight examples of `problems/flight/` (illustrative, each
/// file gives its sources) under their file names.
pub const BUILTIN: [(&str, &str); 7] = [
    (
        "paper-single",
        include_str!("../../problems/paper-single.toml"),
    ),
    (
        "paper-double",
        include_str!("../../problems/paper-double.toml"),
    ),
    (
        "paper-gymnast",
        include_str!("../../problems/paper-gymnast.toml"),
    ),
    (
        "floor-double-back-tuck",
        include_str!("../../problems/flight/floor-double-back-tuck.toml"),
    ),
    (
        "bar-double-layout",
        include_str!("../../problems/flight/bar-double-layout.toml"),
    ),
    (
        "beam-back-tuck",
        include_str!("../../problems/flight/beam-back-tuck.toml"),
    ),
    (
        "floor-front-tuck",
        include_str!("../../problems/flight/floor-front-tuck.toml"),
    ),
];

impl Problem {
    /// A built-in problem by name (`paper-single`, `paper-double`,
    /// `paper-gymnast`).
    pub fn builtin(name: &str) -> Option<Problem> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, text)| Problem::from_toml_str(text, n).expect("built-in problems are valid"))
    }

    /// A path, or the name of a built-in problem when nothing exists at
    /// that path. A name that is neither is [`ProblemError::NotFound`],
    /// listing the built-ins.
    pub fn load(spec: &str) -> Result<Problem, ProblemError> {
        let path = Path::new(spec);
        // symlink_metadata: a dangling symlink exists (and fails to read
        // as a file below) rather than silently meaning a built-in.
        if std::fs::symlink_metadata(path).is_err() {
            if let Some(p) = Problem::builtin(spec) {
                return Ok(p);
            }
            return Err(ProblemError::NotFound {
                file: read::show_str(spec),
                builtins: BUILTIN.map(|(n, _)| n).join(", "),
            });
        }
        Problem::from_file(path)
    }

    /// Read and validate a problem file: a regular file (checked before it
    /// is opened, [`read_text`]) holding valid TOML.
    pub fn from_file(path: &Path) -> Result<Problem, ProblemError> {
        let text = read_text(path)?;
        Problem::from_toml_str(&text, &path.display().to_string())
    }

    /// Parse and validate TOML text; `file` names it in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Problem, ProblemError> {
        read::problem(text, file)
    }

    /// The `Icm` range the planner may choose at touchdown: the strategy's,
    /// else the body's.
    pub fn touchdown_icm_range(&self) -> (f64, f64) {
        match self.strategy.touchdown_icm_range_kg_m2 {
            Some([lo, hi]) => (lo, hi),
            None => (
                self.gymnast.inertia_min_kg_m2,
                self.gymnast.inertia_max_kg_m2,
            ),
        }
    }

    /// The touchdown shape (its `s` and three angles) whose `Icm` is
    /// `icm_kg_m2`, when the problem has a body; `None` for a curve problem
    /// (or a NaN `Icm`). `Icm` outside the body's range is clamped to it.
    pub fn touchdown_shape(&self, icm_kg_m2: f64) -> Option<TouchdownShape> {
        self.body
            .as_ref()?
            .touchdown_shape(&self.gymnast, icm_kg_m2)
    }

    /// `ω0 = H / Icm` over the touchdown `Icm` range (the nominal `H`),
    /// as `(lo, hi)` with `lo ≤ hi`: `(H/Imax, H/Imin)` for a backward
    /// somersault, `(H/Imin, H/Imax)` for a forward one (`H < 0`).
    pub fn touchdown_omega0_range(&self) -> (f64, f64) {
        let (ilo, ihi) = self.touchdown_icm_range();
        ordered(self.dismount.angular_momentum_kg_m2_s, ilo, ihi)
    }

    /// The angular momentum range the planner may choose (a single value
    /// when the dismount fixes it), `(lo, hi)` with `lo ≤ hi` (both
    /// negative for a forward somersault).
    pub fn angular_momentum_range(&self) -> (f64, f64) {
        match self.dismount.angular_momentum_range_kg_m2_s {
            Some([lo, hi]) => (lo, hi),
            None => (
                self.dismount.angular_momentum_kg_m2_s,
                self.dismount.angular_momentum_kg_m2_s,
            ),
        }
    }

    /// `ω0` over `[H/Imax, H/Imin]` (paper, "Methods"), as `(lo, hi)` with
    /// `lo ≤ hi`: for a forward somersault (`H < 0`) `(H/Imin, H/Imax)`.
    pub fn omega0_range(&self) -> (f64, f64) {
        ordered(
            self.dismount.angular_momentum_kg_m2_s,
            self.gymnast.inertia_min_kg_m2,
            self.gymnast.inertia_max_kg_m2,
        )
    }
}

/// `(H/Imax, H/Imin)` ordered low to high whatever the sign of `H`.
fn ordered(h: f64, imin: f64, imax: f64) -> (f64, f64) {
    let (a, b) = (h / imax, h / imin);
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_hold_tables_1_and_2() {
        let d = Problem::builtin("paper-double").expect("built in");
        // Table 2, double: H = 123.67, vx0 = 2.44, vy0 = −6.51 (exact inputs).
        assert_eq!(d.dismount.angular_momentum_kg_m2_s, 123.67);
        assert_eq!(d.dismount.vy0_m_s, -6.51);
        let s = Problem::builtin("paper-single").expect("built in");
        assert_eq!(s.dismount.angular_momentum_kg_m2_s, 69.52);
        // Fig. 3 curve as docs/model.md gives it: linear 0.68 → 0.88 m.
        approx::assert_relative_eq!(s.gymnast.radius_m(9.84), 0.78, max_relative = 1e-12);
    }
}
