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
mod flight;
mod line;
mod on_line;
mod read;

pub use body::{BodyModel, NamedShape, ProblemBody, TouchdownShape, TABLE_POINTS};
pub use checks::ArgumentError;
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
    /// otherwise show floating-point noise).
    pub fn describe(&self) -> String {
        let num = |x: f64| crate::fmt::num(round6(x));
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!(
            "{}{}, {}{}{unit}",
            if self.lo_open { "(" } else { "[" },
            num(self.lo),
            num(self.hi),
            if self.hi_open { ")" } else { "]" },
        )
    }
}

/// `x` rounded to 6 significant figures, for text.
pub(crate) fn round6(x: f64) -> f64 {
    format!("{x:.5e}").parse().unwrap_or(x)
}

/// Where a Yeadon measurement file named `given` in the problem file
/// `problem_file` lies: relative to the problem file's folder (as read, and
/// as the output checks protect it).
pub fn measurements_path(problem_file: &Path, given: &str) -> std::path::PathBuf {
    problem_file.parent().unwrap_or(Path::new("")).join(given)
}

/// The physical range of every number in a problem file, each with the
/// reason for its ends (README.md "Problem files" repeats them). The
/// paper's values (Tables 1–2) lie well inside each.
pub mod limits {
    use super::Limit;

    /// `name`: at most this many characters (one line of a table or a page
    /// title; the paper's names are about 60).
    pub const NAME_MAX_CHARS: usize = 200;

    /// Largest problem file read (bytes): a problem is a few hundred bytes,
    /// so anything near this is not a problem file.
    pub const FILE_MAX_BYTES: u64 = 1 << 20;

    /// `gymnast.height_m` (informational): from a small child to beyond the
    /// tallest recorded human (2.72 m).
    pub const HEIGHT_M: Limit = Limit::closed(0.5, 3.0, "m");

    /// `gymnast.mass_kg`: a young child gymnast to the heaviest athletes;
    /// the model is smooth in `m`, so the bound only catches unit slips
    /// (grams, pounds × 1000) and absurd values (1e6 kg).
    pub const MASS_KG: Limit = Limit::closed(10.0, 250.0, "kg");

    /// `gymnast.toe_m`, `gymnast.heel_m`: ankle to toe/heel, horizontal.
    /// An adult's ankle-to-toe distance is about 0.15–0.2 m (paper: 0.19 m)
    /// and no human foot is 0.5 m long; there is no lower bound beyond 0
    /// (tiny feet give tiny windows, which the window search still finds).
    pub const FOOT_M: Limit = Limit::open_below(0.0, 0.5, "m");

    /// `gymnast.radius_curve` r values, ankle to CM: the CM of a standing
    /// human is about 0.55 of the height above the floor (paper: 0.68–0.88
    /// m for 1.71 m); 1.5 m is the CM of a 2.7 m person.
    pub const RADIUS_M: Limit = Limit::open_below(0.0, 1.5, "m");

    /// Radius of gyration `sqrt(Icm / m)` (m) for `gymnast.inertia_min_kg_m2`
    /// and `inertia_max_kg_m2`: the paper's gymnast spans 0.30 (tucked) to
    /// 0.42 m (straight, arms up); a uniform rod the length of the tallest
    /// person with arms raised (about 3.5 m) has 1.0 m, and a tuck tighter
    /// than a 0.2 m ball has no room for a body (0.05 m).
    pub const GYRATION_M: Limit = Limit::closed(0.05, 1.0, "m");

    /// Fastest touchdown rotation `H / inertia_min` (rad/s): tucked
    /// somersaults turn at up to about 4 rev/s (25 rad/s, triple backward
    /// somersaults; the paper's double: 18.7 rad/s at `Imin`); 40 rad/s
    /// leaves room and keeps the turn during a 0.04 s impact under 0.8 rad.
    pub const OMEGA0_MAX_RAD_S: f64 = 40.0;

    /// Slowest touchdown rotation `|H| / inertia_max` (rad/s): the paper's
    /// single somersault touches down straight at 5.3 rad/s; below 1 rad/s
    /// a landing is no somersault's, and the window's time
    /// (`width / |ω0|`) and the timing tolerance grow without bound as
    /// `ω0 → 0` (at `H = 0.001` kg m²/s they would read about 1000 s).
    pub const OMEGA0_MIN_RAD_S: f64 = 1.0;

    /// `dismount.vx0_m_s`, forward CM velocity at touchdown: no landing
    /// travels faster than the fastest run-up (a sprinter, about 10 m/s);
    /// the paper's are 1.2 and 2.4 m/s. Negative is travel backward.
    pub const VX0_M_S: Limit = Limit::closed(-10.0, 10.0, "m/s");

    /// `dismount.vy0_m_s` (given, or derived as `release_vy − g t`): falling,
    /// at most 15 m/s, the speed after an 11.5 m free fall (a high-bar
    /// dismount falls from about 3–4 m: 8–9 m/s; paper: −6.5, −6.9 m/s).
    pub const VY0_M_S: Limit = Limit::open_above(-15.0, 0.0, "m/s");

    /// `dismount.release_vy_m_s`: the same 15 m/s, either way.
    pub const RELEASE_VY_M_S: Limit = Limit::closed(-15.0, 15.0, "m/s");

    /// `dismount.flight_time_s`: positive and at most a minute; the real
    /// bound is the `vy0` it gives ([`VY0_M_S`]): with `|release_vy|` ≤ 15
    /// m/s and g ≥ 1 m/s² no allowed flight lasts more than 30 s.
    pub const FLIGHT_TIME_S: Limit = Limit::open_below(0.0, 60.0, "s");

    /// `model.impact_duration_s`: the impulse–momentum impact (eqs. 1–3)
    /// assumes the body turns little during impact (`θavg` enters eq. 3);
    /// landing impact phases in gymnastics last a few tens of ms, and the
    /// paper uses 0.04 s. At 0.5 s the double turns 5.6 rad "during impact".
    pub const IMPACT_DURATION_S: Limit = Limit::closed(0.005, 0.1, "s");

    /// The largest turn during impact, `(H / inertia_min) · impact_duration_s
    /// / 2` (rad), the estimate `θi − θ0 ≈ ω0 Δt / 2` (post-impact `ωi` is
    /// near 0) at the fastest touchdown rotation: 1 rad (57°). The paper's
    /// double turns 0.37 rad; the impact model is a small-turn model.
    pub const IMPACT_TURN_MAX_RAD: f64 = 1.0;

    /// `model.gravity_m_s2`: the Moon (1.6) to Jupiter (24.8), with room;
    /// 0 or 1e6 make the one-body-weight balance phase meaningless.
    pub const GRAVITY_M_S2: Limit = Limit::closed(1.0, 30.0, "m/s²");

    /// `uncertainty.touchdown_timing_s` (standard deviation): 50 ms is 3–10×
    /// the paper's 5–15 ms time in window; beyond it the landing is a coin
    /// toss and the planner's question (which target?) loses its meaning.
    pub const TIMING_SD_S: Limit = Limit::closed(0.0, 0.05, "s");

    /// `uncertainty.icm_kg_m2` (standard deviation): at most 2 kg m² (a
    /// third of the paper's tuck-to-layout range, 6.4 kg m²), and at most
    /// the body's own range `inertia_max − inertia_min` (a spread wider than
    /// every configuration the body can take says nothing).
    pub const ICM_SD_KG_M2: Limit = Limit::closed(0.0, 2.0, "kg m²");

    /// `uncertainty.angular_momentum_rel` (standard deviation, relative):
    /// 25 %; the paper's two dismounts differ by 44 % in `H`, so a spread of
    /// more than a quarter no longer describes one skill.
    pub const H_SD_REL: Limit = Limit::closed(0.0, 0.25, "");

    /// `uncertainty.vx0_m_s`, `uncertainty.vy0_m_s` (standard deviations):
    /// 1 m/s, about the whole difference between the paper's two dismounts
    /// (vx0 1.22 against 2.44 m/s); a wider spread is a different skill.
    pub const VELOCITY_SD_M_S: Limit = Limit::closed(0.0, 1.0, "m/s");

    /// `takeoff.cm_height_m`: CM above the landing surface at take-off or
    /// release, positive; 10 m covers the highest apparatus (a high bar at
    /// 2.8 m puts the CM about 3.5 m up at release) and trampoline-height
    /// flights. The paper's release heights are not given; the examples use
    /// 1.0–2.4 m.
    pub const TAKEOFF_CM_HEIGHT_M: Limit = Limit::open_below(0.0, 10.0, "m");

    /// `takeoff.vx_m_s`: the touchdown's forward velocity is this one
    /// (`vx0 = vx`), so the same range as [`VX0_M_S`].
    pub const TAKEOFF_VX_M_S: Limit = Limit::closed(-10.0, 10.0, "m/s");

    /// `takeoff.vy_m_s`: up positive; at most 15 m/s either way, as
    /// [`RELEASE_VY_M_S`] (a floor take-off is 4–5 m/s, the paper's
    /// releases 2.5 and 3.9 m/s).
    pub const TAKEOFF_VY_M_S: Limit = Limit::closed(-15.0, 15.0, "m/s");

    /// `takeoff.trunk_angle_rad`: an angle from the vertical, so within
    /// half a turn either way (the flight library's own range).
    pub const TRUNK_ANGLE_RAD: Limit = Limit {
        lo: -std::f64::consts::PI,
        hi: std::f64::consts::PI,
        lo_open: true,
        hi_open: true,
        unit: "rad",
    };

    /// `takeoff.somersaults`: full turns before the landing half-turn, a
    /// whole number; the most performed in gymnastics is 4 (a quadruple on
    /// the high bar or trampoline), so 5 leaves room.
    pub const SOMERSAULTS_MAX: u32 = 5;

    /// `technique.tuck_duration_s`, `technique.opening_duration_s`: 0
    /// (an instantaneous shape change) to 1 s. Tucking and opening take
    /// 0.1–0.3 s; a whole flight lasts about 1 s (paper: 1.06 and 1.16 s),
    /// so a 1 s shape change leaves no flight to hold a shape in.
    pub const SHAPE_CHANGE_S: Limit = Limit::closed(0.0, 1.0, "s");

    /// `technique.open_s` (a number or each end of `[lo, hi]`): s after
    /// take-off, at most 5 s (a flight rising 30 m lasts 5 s); the real
    /// lower bound is `tuck_duration_s` (the opening cannot begin before the
    /// tuck is complete), checked against the file's own value.
    pub const OPEN_S: Limit = Limit::closed(0.0, 5.0, "s");

    /// `technique.landing_s` (a number or each end of `[lo, hi]`): a point
    /// of the touchdown line, which runs from `s = 0` to `s = 1`.
    pub const LANDING_S: Limit = Limit::closed(0.0, 1.0, "");

    /// `uncertainty.takeoff_trunk_angle_rad` (standard deviation): 0.2 rad
    /// (11°); the take-off lean moves the touchdown lean one for one, and a
    /// spread of 0.2 rad is several times every landing window (0.05–0.3
    /// rad), so beyond it no technique sticks reliably and the plan is moot.
    pub const TRUNK_ANGLE_SD_RAD: Limit = Limit::closed(0.0, 0.2, "rad");

    /// `uncertainty.open_timing_s` (standard deviation of the opening
    /// time): 50 ms, as [`TIMING_SD_S`]: several times the opening windows
    /// met (13–37 ms in the examples).
    pub const OPEN_TIMING_SD_S: Limit = Limit::closed(0.0, 0.05, "s");

    /// `[body.shapes]`: at most this many shapes (a stick-figure strip and a
    /// table stay readable).
    pub const SHAPES_MAX: usize = 20;

    /// A shape's name (its TOML key): at most this many characters.
    pub const SHAPE_NAME_MAX_CHARS: usize = 40;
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

/// The text of a problem file, read only if `path` is a regular file (or
/// a symlink to one) of at most [`limits::FILE_MAX_BYTES`]: a directory,
/// FIFO, device or socket is [`ProblemError::NotAFile`] and is never opened
/// (opening a FIFO blocks until a writer appears; `/dev/zero` never ends).
/// The file type is checked again on the opened file. For callers that need
/// the text as well as the problem (`report` shows it).
pub fn read_text(path: &Path) -> Result<String, ProblemError> {
    read_text_of(path, &path.display().to_string(), "a problem file (TOML)")
}

/// [`read_text`] of a file that should be `expected` (named in the
/// refusal of a non-regular file, e.g. "a Yeadon measurement file").
/// `shown` names the file in its errors (a path from a problem's text is
/// shown cut, [`crate::fmt::echo`]).
pub(crate) fn read_text_of(
    path: &Path,
    shown: &str,
    expected: &'static str,
) -> Result<String, ProblemError> {
    use std::io::Read;
    let file = shown.to_string();
    let read_err = |e: std::io::Error| ProblemError::Read {
        file: file.clone(),
        reason: e.to_string(),
    };
    let not_a_file = |t: std::fs::FileType| ProblemError::NotAFile {
        file: file.clone(),
        kind: file_kind(t).to_string(),
        expected,
    };
    let meta = std::fs::metadata(path).map_err(read_err)?;
    if !meta.is_file() {
        return Err(not_a_file(meta.file_type()));
    }
    let f = std::fs::File::open(path).map_err(read_err)?;
    let meta = f.metadata().map_err(read_err)?;
    if !meta.is_file() {
        return Err(not_a_file(meta.file_type()));
    }
    let mut bytes = Vec::new();
    f.take(limits::FILE_MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read_err)?;
    if bytes.len() as u64 > limits::FILE_MAX_BYTES {
        return Err(ProblemError::Read {
            file: file.clone(),
            reason: format!(
                "larger than {} bytes, too large for {expected}",
                limits::FILE_MAX_BYTES
            ),
        });
    }
    String::from_utf8(bytes).map_err(|e| ProblemError::Read {
        file: file.clone(),
        reason: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// What a non-regular file is, for [`ProblemError::NotAFile`].
fn file_kind(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else {
        "a special file"
    }
}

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
