//! `landing` for Python: thin PyO3 glue over the `landing` library.
//!
//! One implementation: every number comes from the library, and every
//! dict that mirrors a CLI JSON document is that document (the library's
//! serde serialisation, `landing::output::json`) parsed by Python's `json`,
//! so the two agree by construction. The glue only converts arguments,
//! checks them (with the CLI's messages, naming the argument instead of the
//! flag), releases the GIL around the work and builds numpy columns.

use std::path::PathBuf;
use std::sync::Mutex;

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use rayon::prelude::*;

use landing::compare;
use landing::fmt::num;
use landing::model::{Evaluation, Touchdown};
use landing::output;
use landing::plan::{self as planner, Objective, PlanSettings};
use landing::report::{self, BatchError, OutKind, Progress};
use landing::window::{self, Window, WindowSettings};
use landing::{BalanceRule, Problem};

create_exception!(
    landing,
    ProblemError,
    PyValueError,
    "Bad input: a problem file or TOML text that does not validate, or an \
     argument out of range. The message names the file or argument, the key, \
     the value and what is allowed (the text `landing` prints, exit 2)."
);

/// A bad-input error (→ `ProblemError`) or a failure of the computation
/// (→ `RuntimeError`, CLI exit 1), or an I/O error writing outputs (→ `OSError`).
pub(crate) enum Error {
    Input(String),
    Runtime(String),
    Io(String),
}

impl From<Error> for PyErr {
    fn from(e: Error) -> PyErr {
        match e {
            Error::Input(m) => ProblemError::new_err(m),
            Error::Runtime(m) => PyRuntimeError::new_err(m),
            Error::Io(m) => PyOSError::new_err(m),
        }
    }
}

impl From<BatchError> for Error {
    /// Bad inputs and an unusable `out` are bad input; a file that cannot be
    /// created or written is an I/O error, a figure that cannot be drawn a
    /// failure. The message names `out` where the CLI names `--out`.
    fn from(e: BatchError) -> Error {
        let message = e.message("out");
        match e {
            BatchError::Input(_)
            | BatchError::Out {
                kind: OutKind::Refused,
                ..
            } => Error::Input(message),
            BatchError::Out {
                kind: OutKind::Io, ..
            } => Error::Io(message),
            BatchError::Draw(_) => Error::Runtime(message),
        }
    }
}

impl From<landing::ProblemError> for Error {
    fn from(e: landing::ProblemError) -> Error {
        Error::Input(e.to_string())
    }
}

/// Python's `json.loads(text)`: a CLI JSON document as Python objects.
fn from_json<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

/// The CLI's `--rule` values.
fn parse_rule(rule: Option<&str>) -> Result<Option<BalanceRule>, Error> {
    rule.map(|s| {
        BalanceRule::parse(s)
            .ok_or_else(|| Error::Input(format!("rule = {s:?}: expected \"capture\" or \"paper\"")))
    })
    .transpose()
}

/// `rule` as given, else the problem's `model.balance_rule` (as the CLI).
fn rule_of(problem: &Problem, rule: Option<&str>) -> Result<BalanceRule, Error> {
    Ok(parse_rule(rule)?.unwrap_or(problem.model.balance_rule))
}

/// The CLI's `--objective` values.
fn objective_of(s: &str) -> Result<Objective, Error> {
    match s {
        "stick" => Ok(Objective::StickProbability),
        "margin" => Ok(Objective::Margin),
        "time" => Ok(Objective::TimeInWindow),
        "robust" => Ok(Objective::RobustRadius),
        _ => Err(Error::Input(format!(
            "objective = {s:?}: expected \"stick\", \"margin\", \"time\" or \"robust\""
        ))),
    }
}

/// An integer argument in `[lo, hi]`; anything else (negative, too large,
/// not an integer) is a `ProblemError` naming it.
fn count_arg(
    value: Option<&Bound<'_, PyAny>>,
    default: u64,
    name: &str,
    (lo, hi): (u64, u64),
    what: &str,
) -> PyResult<u64> {
    let Some(value) = value else {
        return Ok(default);
    };
    let shown = || value.repr().map(|r| r.to_string()).unwrap_or_default();
    match value.extract::<u64>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(Error::Input(format!(
            "{name} = {}: expected {what} in [{lo}, {hi}]",
            shown()
        ))
        .into()),
    }
}

/// The planner flags of `plan`, `compare` and `report`, checked as the CLI
/// checks them.
struct PlannerArgs {
    objective: Objective,
    samples: usize,
    seed: u64,
    rule: Option<BalanceRule>,
}

impl PlannerArgs {
    fn new(
        samples: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        objective: &str,
        rule: Option<&str>,
    ) -> PyResult<Self> {
        let samples = count_arg(samples, 100_000, "samples", (1, 10_000_000), "a count")? as usize;
        let seed = count_arg(seed, 1, "seed", (0, u64::MAX), "an integer")?;
        let objective = objective_of(objective)?;
        let rule = parse_rule(rule)?;
        Ok(PlannerArgs {
            objective,
            samples,
            seed,
            rule,
        })
    }

    /// As the CLI's `PlannerFlags::settings`.
    fn settings(&self, problem: &Problem) -> PlanSettings {
        let mut s = PlanSettings::new(self.rule.unwrap_or(problem.model.balance_rule));
        s.objective = self.objective;
        s.samples = self.samples;
        s.seed = self.seed;
        s
    }
}

/// `ω0` reachable with `Icm` in `[Imin, Imax]`, `θ0` a lean in
/// (-π/2, π/2): the library's checks, the CLI's ([`Problem::check_omega0`],
/// [`Problem::check_theta0`]).
fn check_omega0(problem: &Problem, omega0: f64, name: impl Fn() -> String) -> Result<f64, Error> {
    problem
        .check_omega0(omega0, &name())
        .map_err(|e| Error::Input(e.to_string()))
}

/// See [`check_omega0`].
fn check_theta0(problem: &Problem, theta0: f64, name: impl Fn() -> String) -> Result<f64, Error> {
    problem
        .check_theta0(theta0, &name())
        .map_err(|e| Error::Input(e.to_string()))
}

/// No impact root: a failure of the computation (the CLI's exit 1 message).
fn no_root(problem: &Problem, theta0: f64, omega0: f64) -> Error {
    Error::Runtime(format!(
        "{}: the impact equations have no physical root at θ0 = {} rad, ω0 = {} rad/s",
        problem.source,
        num(theta0),
        num(omega0)
    ))
}

/// Evaluation keys that are floats, in the `evaluate` JSON's order, after
/// the two inputs; `theta_f_rad` (NaN where JSON has `null`) and `balanced`
/// are handled apart.
const EVAL_FLOATS: [&str; 8] = [
    "icm_kg_m2",
    "r_m",
    "omega_i_rad_s",
    "theta_i_rad",
    "impulse_x_n_s",
    "impulse_y_n_s",
    "theta_f_min_rad",
    "theta_f_max_rad",
];

fn eval_floats(e: &Evaluation) -> [f64; 8] {
    [
        e.icm_kg_m2,
        e.r_m,
        e.omega_i_rad_s,
        e.theta_i_rad,
        e.impulse_x_n_s,
        e.impulse_y_n_s,
        e.theta_f_min_rad,
        e.theta_f_max_rad,
    ]
}

/// Elements per parallel block of a vectorised evaluation.
const BLOCK: usize = 4096;

/// The vectorised evaluation's output columns.
struct EvalColumns {
    floats: Vec<Vec<f64>>,
    margin_j: Vec<f64>,
    theta_f_rad: Vec<f64>,
    balanced: Vec<bool>,
}

/// Evaluate `(θ0[k], ω0[k])` for every `k` on all cores. Inputs are already
/// checked and `ω0` clamped. On a missing impact root, the error for the
/// first such `k`.
fn evaluate_many(
    problem: &Problem,
    rule: BalanceRule,
    theta0: &[f64],
    omega0: &[f64],
) -> Result<EvalColumns, Error> {
    let n = theta0.len();
    let mut cols = EvalColumns {
        floats: vec![vec![0.0; n]; EVAL_FLOATS.len()],
        margin_j: vec![0.0; n],
        theta_f_rad: vec![0.0; n],
        balanced: vec![false; n],
    };
    // Regroup the columns into per-block bundles of disjoint mutable slices.
    let blocks = n.div_ceil(BLOCK);
    let mut bundles: Vec<(Vec<&mut [f64]>, &mut [bool])> = cols
        .balanced
        .chunks_mut(BLOCK)
        .map(|b| (Vec::with_capacity(EVAL_FLOATS.len() + 2), b))
        .collect();
    for col in cols
        .floats
        .iter_mut()
        .chain([&mut cols.margin_j, &mut cols.theta_f_rad])
    {
        for (bundle, chunk) in bundles.iter_mut().zip(col.chunks_mut(BLOCK)) {
            bundle.0.push(chunk);
        }
    }
    debug_assert_eq!(bundles.len(), blocks);
    let failed = bundles
        .into_par_iter()
        .enumerate()
        .filter_map(|(b, (mut out, balanced))| {
            let start = b * BLOCK;
            // Neighbouring elements often share ω0 (a scalar broadcast, a
            // meshgrid row): build its touchdown once.
            let mut cached: Option<(u64, Touchdown)> = None;
            for j in 0..balanced.len() {
                let (t0, w0) = (theta0[start + j], omega0[start + j]);
                let td = match cached {
                    Some((bits, td)) if bits == w0.to_bits() => td,
                    _ => {
                        let td = Touchdown::from_omega0(problem, rule, w0);
                        cached = Some((w0.to_bits(), td));
                        td
                    }
                };
                let Some(e) = td.evaluate(t0) else {
                    return Some(start + j);
                };
                for (c, v) in out.iter_mut().zip(eval_floats(&e)) {
                    c[j] = v;
                }
                out[EVAL_FLOATS.len()][j] = e.margin_j;
                out[EVAL_FLOATS.len() + 1][j] = e.theta_f_rad.unwrap_or(f64::NAN);
                balanced[j] = e.balanced;
            }
            None
        })
        .min();
    match failed {
        Some(k) => Err(no_root(problem, theta0[k], omega0[k])),
        None => Ok(cols),
    }
}

/// A validated landing problem: a gymnast, a dismount, the model settings
/// and the uncertainty (a TOML problem file, README "Problem files").
///
/// Make one with `Problem.builtin("paper-double")`, `Problem.from_file(path)`
/// or `Problem.from_toml(text)`. SI units throughout: rad, rad/s, kg m², m, s.
#[pyclass(frozen, module = "landing", name = "Problem")]
struct PyProblem {
    inner: Problem,
}

#[pymethods]
impl PyProblem {
    /// A built-in problem: "paper-single" or "paper-double" (Tables 1-2 of
    /// Sheets & Hubbard 2007), or "paper-gymnast" (the double with a de
    /// Leva body).
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        match Problem::builtin(name) {
            Some(inner) => Ok(PyProblem { inner }),
            None => {
                let names: Vec<String> = landing::problem::BUILTIN
                    .iter()
                    .map(|(n, _)| format!("{n:?}"))
                    .collect();
                Err(Error::Input(format!(
                    "built-in problem {name:?}: expected one of {}",
                    names.join(", ")
                ))
                .into())
            }
        }
    }

    /// Read and validate a TOML problem file.
    ///
    /// Raises ProblemError (naming the file, the key, the value and what is
    /// allowed) if it cannot be read or does not validate.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Self> {
        Ok(PyProblem {
            inner: Problem::from_file(&path).map_err(Error::from)?,
        })
    }

    /// Parse and validate TOML text; `source` names it in error messages
    /// (and is the problem's `source`).
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_toml(text: &str, source: &str) -> PyResult<Self> {
        Ok(PyProblem {
            inner: Problem::from_toml_str(text, source).map_err(Error::from)?,
        })
    }

    /// A path, or a built-in name when no such file exists (the CLI's
    /// PROBLEM argument).
    #[staticmethod]
    fn load(spec: &str) -> PyResult<Self> {
        Ok(PyProblem {
            inner: Problem::load(spec).map_err(Error::from)?,
        })
    }

    /// The problem's `name`.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// Where it came from: the path as given, the built-in name, or the
    /// `source` given to `from_toml`.
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }

    /// `(H/Imax, H/Imin)` in rad/s: the `ω0` range of `evaluate` and `windows`.
    #[getter]
    fn omega0_range(&self) -> (f64, f64) {
        self.inner.omega0_range()
    }

    /// The validated problem as a dict (gymnast, dismount, model,
    /// uncertainty, strategy; SI units, the TOML keys).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &output::json(&self.inner))
    }

    /// The segmental body: the dict of `landing body NAME --format json`
    /// (the library's `landing::body::summary`, so the same numbers).
    ///
    /// Keys: problem, model ("de-leva" or "yeadon"), formulas (Yeadon's, or
    /// None), mass_kg (kg), height_m (m or None), toe_m, heel_m (m),
    /// cm_height_standing_m (m), touchdown_shapes (the two names), shapes
    /// (one dict per named shape: name, hip/knee/shoulder_flexion_rad (rad),
    /// icm_kg_m2 (kg m²), r_m (m), ankle_cm_angle_rad (rad),
    /// cm_height_standing_m (m, None unless the shape is standing)) and
    /// segments (the segment table, one side: name, count, mass_kg,
    /// length_m, origin, end, cm_from_origin_m, gyration_m).
    ///
    /// Raises ProblemError (the CLI's message) for a problem without a
    /// `[body]` section.
    fn body<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = landing::body::summary::summary(&self.inner)
            .map_err(|e| Error::Input(e.to_string()))?;
        from_json(py, &output::json(&doc))
    }

    /// The nominal flight from take-off to touchdown and its landing: the
    /// dict of `landing flight NAME --format json` (the library's
    /// `landing::flight::summary::summarise`, so the same numbers).
    ///
    /// open_s: the opening time to fly (s after take-off); None (default)
    /// for the problem's nominal `technique.open_s`. Not before the tuck is
    /// complete.
    ///
    /// Keys: problem, source, open_s (s), takeoff, verdict ("stuck",
    /// "falls_forward", "falls_backward" or "no_landing"), touchdown (the
    /// landing model's input: time_s, theta0_rad, omega0_rad_s, icm_kg_m2,
    /// r_m, vx0_m_s, vy0_m_s, rotation_rad, cm_m; None when not a landing),
    /// no_landing (why not, or None), floor_contact (for a flight that is
    /// not a landing, when and with which point the body first met the
    /// floor: time_s, point; else None),
    /// balanced, margin_j (J or None),
    /// rotation_error, landing (impact and balance details or None),
    /// theta0_window (the θ0 intervals at this touchdown, rad),
    /// time_in_window_s (s or None), opening_window (every interval of
    /// open_s that sticks: open_min_s, open_max_s, width_s, width_ms,
    /// cut_below, cut_above), opening_window_ms (ms) and opening_search
    /// (the open_s range searched, its step, tolerance and flight count).
    /// README, "landing flight", for the details.
    ///
    /// Raises ProblemError (the CLI's message, naming `open_s` where the
    /// CLI names `--open-s`) for a problem without `[takeoff]` and
    /// `[technique]` or an `open_s` out of range. Runs with the GIL
    /// released.
    #[pyo3(signature = (open_s = None))]
    fn flight<'py>(&self, py: Python<'py>, open_s: Option<f64>) -> PyResult<Bound<'py, PyAny>> {
        use landing::flight::summary::summarise;
        let problem = &self.inner;
        // As the CLI: a given open_s out of range is named as the
        // argument; every other error is the library's message.
        let doc = py
            .detach(|| summarise(problem, open_s))
            .map_err(|e| Error::Input(e.message_naming_open_s("open_s", open_s.is_some())))?;
        from_json(py, &output::json(&doc))
    }

    fn __repr__(&self) -> String {
        format!(
            "landing.Problem({:?}, source={:?})",
            self.inner.name, self.inner.source
        )
    }

    /// Impact and balance for pre-impact states `(θ0, ω0)`.
    ///
    /// theta0: lean at touchdown (rad, positive backward), |θ0| < π/2.
    /// omega0: angular velocity (rad/s) in `omega0_range`; `Icm = H/ω0`.
    /// rule: "capture" or "paper" (default: the problem's balance rule).
    ///
    /// Both scalars: the dict of `landing evaluate` (same keys and values;
    /// `theta_f_rad` is None where the body never comes to rest). Otherwise
    /// both are broadcast (numpy rules) and every key but `rule` maps to an
    /// array of the broadcast shape (`balanced` bool, `theta_f_rad` NaN for
    /// None), computed on all cores with the GIL released.
    #[pyo3(signature = (theta0, omega0, rule = None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        theta0: &Bound<'py, PyAny>,
        omega0: &Bound<'py, PyAny>,
        rule: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let problem = &self.inner;
        let rule = rule_of(problem, rule)?;
        let np = py.import("numpy")?;
        let ndim =
            |x: &Bound<'py, PyAny>| -> PyResult<usize> { np.call_method1("ndim", (x,))?.extract() };
        if ndim(theta0)? == 0 && ndim(omega0)? == 0 {
            let (t0, w0): (f64, f64) = (theta0.extract()?, omega0.extract()?);
            // The CLI's order of checks: problem, ω0, θ0.
            let w0 = check_omega0(problem, w0, || "omega0".into())?;
            let t0 = check_theta0(problem, t0, || "theta0".into())?;
            let e = Touchdown::from_omega0(problem, rule, w0)
                .evaluate(t0)
                .ok_or_else(|| no_root(problem, t0, w0))?;
            return from_json(py, &output::json(&e));
        }
        let as_f64 = |x: &Bound<'py, PyAny>| np.call_method1("asarray", (x, "float64"));
        let (t, w) = (as_f64(theta0)?, as_f64(omega0)?);
        let pair = np.call_method1("broadcast_arrays", (&t, &w)).map_err(|_| {
            let shape = |a: &Bound<'py, PyAny>| {
                a.getattr("shape")
                    .and_then(|s| s.str())
                    .map(|s| s.to_string())
                    .unwrap_or_default()
            };
            Error::Input(format!(
                "theta0 (shape {}) and omega0 (shape {}): expected shapes that broadcast together",
                shape(&t),
                shape(&w)
            ))
        })?;
        let flat = |k: usize| -> PyResult<(Vec<f64>, Vec<usize>)> {
            let a = np.call_method1("ascontiguousarray", (pair.get_item(k)?,))?;
            let a = a.cast_into::<PyArrayDyn<f64>>()?;
            let ro = a.readonly();
            Ok((ro.as_slice()?.to_vec(), a.shape().to_vec()))
        };
        let (t0, shape) = flat(0)?;
        let (mut w0, _) = flat(1)?;
        for (k, w) in w0.iter_mut().enumerate() {
            *w = check_omega0(problem, *w, || format!("omega0[{k}] (flat index)"))?;
        }
        for (k, &t) in t0.iter().enumerate() {
            check_theta0(problem, t, || format!("theta0[{k}] (flat index)"))?;
        }
        let cols = py.detach(|| evaluate_many(problem, rule, &t0, &w0))?;

        let out = PyDict::new(py);
        let column = |v: Vec<f64>| PyArray1::from_vec(py, v).reshape(shape.clone());
        out.set_item("rule", rule.as_str())?;
        out.set_item("theta0_rad", column(t0)?)?;
        out.set_item("omega0_rad_s", column(w0)?)?;
        for (key, v) in EVAL_FLOATS.iter().zip(cols.floats) {
            out.set_item(*key, column(v)?)?;
        }
        out.set_item(
            "balanced",
            PyArray1::from_vec(py, cols.balanced).reshape(shape.clone())?,
        )?;
        out.set_item("margin_j", column(cols.margin_j)?)?;
        out.set_item("theta_f_rad", column(cols.theta_f_rad)?)?;
        Ok(out.into_any())
    }

    /// Landing windows: the `landing window` table as numpy columns.
    ///
    /// omega0: None (default) for `steps` values evenly spaced over
    /// `omega0_range`, ends included; or one ω0, or a 1-D sequence of them
    /// (rad/s).
    /// steps: number of ω0 values, in [1, 1000000].
    /// rule: "capture" or "paper" (default: the problem's balance rule).
    ///
    /// Returns a dict of 1-D numpy arrays named as the window CSV's columns
    /// (`pandas.DataFrame(problem.windows())` is that table): one row per
    /// interval; an ω0 with no balanceable θ0 gets one row with `interval`
    /// -1, the four window fields NaN and `cut` "". Units: rad, rad/s, kg m²,
    /// m, s. `cut` is "", "below", "above" or "both": which ends are the θ0
    /// search bound ±1.5 rad rather than balance edges.
    #[pyo3(
        signature = (omega0 = None, steps = None, rule = None),
        text_signature = "(self, omega0=None, steps=101, rule=None)"
    )]
    fn windows<'py>(
        &self,
        py: Python<'py>,
        omega0: Option<&Bound<'py, PyAny>>,
        steps: Option<&Bound<'py, PyAny>>,
        rule: Option<&str>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let windows = self.window_list(py, omega0, steps, rule)?;
        window_columns(py, &self.inner, &windows)
    }

    /// Recommended landing targets: the dict of `landing plan NAME --format
    /// json` for the same arguments (identical, same seed). For a problem
    /// with `[takeoff]` it is the flight plan (`"kind": "flight"`: opening
    /// time, landing shape, H, every sample flown; objective "robust" raises
    /// ProblemError).
    ///
    /// samples: Monte Carlo samples in [1, 10000000]; seed: random seed (the
    /// same seed gives the same numbers); objective: "stick", "margin",
    /// "time" or "robust"; rule: "capture" or "paper" (default: the
    /// problem's). Runs on all cores with the GIL released.
    #[pyo3(
        signature = (samples = None, seed = None, objective = "stick", rule = None),
        text_signature = "(self, samples=100000, seed=1, objective='stick', rule=None)"
    )]
    fn plan<'py>(
        &self,
        py: Python<'py>,
        samples: Option<&Bound<'py, PyAny>>,
        seed: Option<&Bound<'py, PyAny>>,
        objective: &str,
        rule: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let args = PlannerArgs::new(samples, seed, objective, rule)?;
        let settings = args.settings(&self.inner);
        let problem = &self.inner;
        if problem.flight.is_some() {
            // A problem with [takeoff]: the flight plan, as the CLI.
            let plan = py
                .detach(|| landing::plan::flight::plan_flight(problem, &settings))
                .map_err(|e| ProblemError::new_err(e.to_string()))?;
            return from_json(py, &output::json(&plan));
        }
        let plan = py.detach(|| planner::plan(problem, &settings));
        from_json(py, &output::json(&plan))
    }

    /// Stick probability against `Icm` over the touchdown `Icm` range (the
    /// strategy's, else the body's), each point at its best lean and the
    /// plan's `H`, Monte Carlo on the plan's samples: the curve of `landing
    /// compare`'s compare-stick.svg.
    ///
    /// points: number of `Icm` values evenly spaced over the range, ends
    /// included, in [1, 1000]. samples, seed, rule: as `plan`.
    ///
    /// Returns a dict of 1-D numpy arrays: icm_kg_m2 (kg m²), omega0_rad_s
    /// (rad/s), theta0_rad (rad), stick_probability (0..1). A point with no
    /// balanceable lean is left out.
    #[pyo3(
        signature = (points = None, samples = None, seed = None, rule = None),
        text_signature = "(self, points=13, samples=100000, seed=1, rule=None)"
    )]
    fn stick_curve<'py>(
        &self,
        py: Python<'py>,
        points: Option<&Bound<'py, PyAny>>,
        samples: Option<&Bound<'py, PyAny>>,
        seed: Option<&Bound<'py, PyAny>>,
        rule: Option<&str>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let n = count_arg(
            points,
            compare::CURVE_POINTS as u64,
            "points",
            (1, 1000),
            "a count",
        )?;
        let args = PlannerArgs::new(samples, seed, "stick", rule)?;
        let settings = args.settings(&self.inner);
        let problem = &self.inner;
        let curve = py.detach(|| planner::stick_curve(problem, &settings, n as usize));
        let out = PyDict::new(py);
        let col = |f: fn(&planner::StickPoint) -> f64| {
            PyArray1::from_vec(py, curve.iter().map(f).collect())
        };
        out.set_item("icm_kg_m2", col(|p| p.icm_kg_m2))?;
        out.set_item("omega0_rad_s", col(|p| p.omega0_rad_s))?;
        out.set_item("theta0_rad", col(|p| p.theta0_rad))?;
        out.set_item("stick_probability", col(|p| p.stick_probability))?;
        Ok(out)
    }
}

impl PyProblem {
    fn window_list<'py>(
        &self,
        py: Python<'py>,
        omega0: Option<&Bound<'py, PyAny>>,
        steps: Option<&Bound<'py, PyAny>>,
        rule: Option<&str>,
    ) -> PyResult<Vec<Window>> {
        let problem = &self.inner;
        let steps = count_arg(steps, 101, "steps", (1, 1_000_000), "a count")? as usize;
        let rule = rule_of(problem, rule)?;
        let settings = WindowSettings::default();
        let Some(omega0) = omega0 else {
            return Ok(py.detach(|| window::band_parallel(problem, rule, steps, &settings)));
        };
        let np = py.import("numpy")?;
        let values: Vec<f64> = np
            .call_method1(
                "atleast_1d",
                (np.call_method1("asarray", (omega0, "float64"))?,),
            )?
            .call_method0("ravel")?
            .extract()?;
        let scalar = np.call_method1("ndim", (omega0,))?.extract::<usize>()? == 0;
        let values = values
            .iter()
            .enumerate()
            .map(|(k, &w)| {
                let name = || {
                    if scalar {
                        "omega0".to_string()
                    } else {
                        format!("omega0[{k}]")
                    }
                };
                check_omega0(problem, w, name)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(py.detach(|| {
            values
                .par_iter()
                .map(|&w0| window::window(&Touchdown::from_omega0(problem, rule, w0), &settings))
                .collect()
        }))
    }
}

/// The window CSV's rows as columns (`landing::output::windows_csv`'s rows,
/// typed: numbers as float64, `interval` as int64, `cut` as str).
fn window_columns<'py>(
    py: Python<'py>,
    problem: &Problem,
    windows: &[Window],
) -> PyResult<Bound<'py, PyDict>> {
    let header = output::WINDOW_CSV_HEADER;
    let mut floats: Vec<Vec<f64>> = vec![Vec::new(); header.len()];
    // The touchdown shape at each row's Icm (NaN without a body), as the
    // CLI's `output::WINDOW_SHAPE_COLUMNS`.
    let mut shapes: Vec<Vec<f64>> = vec![Vec::new(); output::WINDOW_SHAPE_COLUMNS.len()];
    let mut interval: Vec<i64> = Vec::new();
    let mut cut: Vec<&str> = Vec::new();
    for win in windows {
        let shape = problem.touchdown_shape(win.icm_kg_m2);
        let shape_values = shape.as_ref().map_or([f64::NAN; 4], |t| {
            [
                t.s,
                t.hip_flexion_rad,
                t.knee_flexion_rad,
                t.shoulder_flexion_rad,
            ]
        });
        let mut row = |k: i64, iv: Option<&window::Interval>| {
            for (c, x) in shapes.iter_mut().zip(shape_values) {
                c.push(x);
            }
            let nan = f64::NAN;
            let v = [
                win.omega0_rad_s,
                win.icm_kg_m2,
                win.r_m,
                nan, // interval: int column
                iv.map_or(nan, |iv| iv.theta0_min_rad),
                iv.map_or(nan, |iv| iv.theta0_max_rad),
                iv.map_or(nan, |iv| iv.width_rad()),
                iv.map_or(nan, |iv| iv.width_rad() / win.omega0_rad_s),
                win.theta_f_min_rad,
                win.theta_f_max_rad,
                nan, // cut: str column
            ];
            for (c, x) in floats.iter_mut().zip(v) {
                c.push(x);
            }
            interval.push(k);
            cut.push(iv.map_or("", output::cut_label));
        };
        if win.intervals.is_empty() {
            row(-1, None);
        }
        for (k, iv) in win.intervals.iter().enumerate() {
            row(k as i64, Some(iv));
        }
    }
    let np = py.import("numpy")?;
    let out = PyDict::new(py);
    for (name, col) in header.iter().zip(floats) {
        match *name {
            "interval" => {
                out.set_item(name, PyArray1::from_vec(py, std::mem::take(&mut interval)))?
            }
            "cut" => out.set_item(
                name,
                np.call_method1("array", (PyList::new(py, &cut)?, "str"))?,
            )?,
            _ => out.set_item(name, PyArray1::from_vec(py, col))?,
        }
    }
    for (name, col) in output::WINDOW_SHAPE_COLUMNS.iter().zip(shapes) {
        out.set_item(name, PyArray1::from_vec(py, col))?;
    }
    Ok(out)
}

/// Problems given as `Problem` objects or as CLI PROBLEM strings (a path, or
/// a built-in name).
fn problems_of(problems: &Bound<'_, PyAny>) -> PyResult<Vec<Problem>> {
    if problems.is_instance_of::<PyString>() || problems.is_instance_of::<PyProblem>() {
        return Err(Error::Input(
            "problems: expected a sequence of Problem objects or problem names/paths".to_string(),
        )
        .into());
    }
    let mut out = Vec::new();
    for item in problems.try_iter()? {
        let item = item?;
        if let Ok(p) = item.cast::<PyProblem>() {
            out.push(p.get().inner.clone());
        } else {
            let spec: PathBuf = item.extract()?;
            out.push(Problem::load(&spec.to_string_lossy()).map_err(Error::from)?);
        }
    }
    if out.is_empty() {
        return Err(Error::Input("problems: expected at least one problem".to_string()).into());
    }
    Ok(out)
}

/// Compare strategies (one problem each), planned with the same settings and
/// ranked by the objective: the dict of `landing compare ... --format json`.
///
/// problems: Problem objects, or paths / built-in names as on the command
/// line; one that does not load raises ProblemError before any work.
/// samples, seed, objective, rule: as `Problem.plan`. out: if given, a
/// folder (created; the `.NAME.landing-tmp` files a killed run left are
/// removed) that receives compare.csv, compare.json and the SVGs
/// (compare-bands.svg, compare-stick.svg, compare-postures.svg when a
/// strategy has a target, compare-flights.svg when one is a technique; a
/// postures or flights figure an earlier run left is removed when this one
/// has none), as `landing compare --out`, each written whole; an
/// out that exists and is not a folder, or is "-", or where one of those
/// files is a folder or one of the problems' files (a problem file or a
/// Yeadon measurement file), raises ProblemError before any work.
///
/// A strategy whose computation fails (a panic, a non-finite figure) does
/// not raise: its row has status "error", the message in "error", target
/// and baseline None, and it is ranked last (the CLI then exits 1).
#[pyfunction]
#[pyo3(
    name = "compare",
    signature = (problems, samples = None, seed = None, objective = "stick", rule = None, out = None),
    text_signature = "(problems, samples=100000, seed=1, objective='stick', rule=None, out=None)"
)]
fn compare_py<'py>(
    py: Python<'py>,
    problems: &Bound<'py, PyAny>,
    samples: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    objective: &str,
    rule: Option<&str>,
    out: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let args = PlannerArgs::new(samples, seed, objective, rule)?;
    let problems = problems_of(problems)?;
    for p in &problems {
        landing::plan::flight::check_objective(p, &args.settings(p))
            .map_err(|e| ProblemError::new_err(e.to_string()))?;
    }
    if let Some(dir) = &out {
        let inputs: Vec<PathBuf> = problems.iter().flat_map(report::input_files).collect();
        let names = report::COMPARE_FILES.map(String::from);
        report::check_out_names(dir, &names, &inputs).map_err(Error::from)?;
        report::out_dir(dir).map_err(Error::from)?;
    }
    let settings = |p: &Problem| args.settings(p);
    let strategies = py.detach(|| report::compare(&problems, &settings));
    if let Some(dir) = &out {
        py.detach(|| report::write_compare(dir, &strategies))
            .map_err(Error::from)?;
    }
    let text = compare::json(&strategies);
    from_json(py, &text)
}

/// A browsable HTML report over problem files, as `landing report INPUT...
/// --out OUT`: one page per problem, index.html, summary.csv and
/// summary.json (the same files, byte for byte).
///
/// inputs: a problem file or folder (searched recursively for *.toml, the
/// extension in any case), or a
/// sequence of them; links to folders are not followed and entries that are
/// not regular files are skipped with a UserWarning. out: the output folder
/// (created; the `.NAME.landing-tmp` files a killed run left are removed).
/// samples, seed, objective, rule: as `Problem.plan`. Each page is written
/// whole as soon as it is drawn, index.html last. Problems run in parallel
/// on all cores with the GIL released.
///
/// progress: if given, called as `progress(done, total, input, ok)` after
/// each page is written (from a worker thread, in completion order: `done`
/// counts 1..total, `ok` is False for an error page), as the CLI's progress
/// line. An exception it raises stops further calls and is raised once the
/// report is written.
///
/// Returns the summary rows (summary.json as Python objects). A bad problem
/// file, or one whose computation fails, does not raise: its row has status
/// "error" and the message. Raises ProblemError for a missing input, when
/// no *.toml is found, when out exists and is not a folder or is "-"
/// (standard output to the CLI), or when a file the report would write
/// there is a folder or one of the problem files (before any work), and
/// OSError when a file cannot be written.
#[pyfunction]
#[pyo3(
    name = "report",
    signature = (inputs, out, samples = None, seed = None, objective = "stick", rule = None, progress = None),
    text_signature = "(inputs, out, samples=100000, seed=1, objective='stick', rule=None, progress=None)"
)]
// The Python signature's keyword arguments, one parameter each.
#[allow(clippy::too_many_arguments)]
fn report_py<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyAny>,
    out: PathBuf,
    samples: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    objective: &str,
    rule: Option<&str>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let args = PlannerArgs::new(samples, seed, objective, rule)?;
    let inputs: Vec<PathBuf> = if inputs.is_instance_of::<PyString>() {
        vec![inputs.extract()?]
    } else if let Ok(p) = inputs.extract::<PathBuf>() {
        vec![p]
    } else {
        inputs.extract()?
    };
    let found = report::discover(&inputs).map_err(Error::from)?;
    if !found.skipped.is_empty() {
        let warn = py.import("warnings")?.getattr("warn")?;
        let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
        for message in &found.skipped {
            warn.call1((format!("report: {message}"), &category))?;
        }
    }
    let mut names = report::page_names(&found.files);
    names.extend(report::REPORT_FILES.map(String::from));
    report::check_out_names(&out, &names, &report::report_inputs(&found.files))
        .map_err(Error::from)?;
    report::out_dir(&out).map_err(Error::from)?;
    let settings = |p: &Problem| args.settings(p);
    // The first exception `progress` raised; the lock is never held while
    // Python runs (the callback may release the GIL: holding the lock then
    // could deadlock against a thread waiting for the GIL).
    let raised: Mutex<Option<PyErr>> = Mutex::new(None);
    let lock = || {
        raised
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    };
    let tell = |p: Progress<'_>| {
        let Some(callback) = &progress else {
            return;
        };
        Python::attach(|py| {
            if lock().is_some() {
                return;
            }
            if let Err(e) = callback.call1(py, (p.done, p.total, p.input, p.ok)) {
                lock().get_or_insert(e);
            }
        });
    };
    let rows = py
        .detach(|| report::write_report(&found.files, &out, &settings, &tell))
        .map_err(Error::from)?;
    if let Some(e) = lock().take() {
        return Err(e);
    }
    from_json(py, &landing::html::summary_json(&rows))
}

/// `import landing`: balanced gymnastics landings after Sheets & Hubbard
/// (2007), the `landing` Rust library's Python interface.
#[pymodule]
fn _landing(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ProblemError", m.py().get_type::<ProblemError>())?;
    m.add_class::<PyProblem>()?;
    m.add_function(wrap_pyfunction!(compare_py, m)?)?;
    m.add_function(wrap_pyfunction!(report_py, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
