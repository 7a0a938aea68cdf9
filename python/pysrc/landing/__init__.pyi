"""Balanced gymnastics landings after Sheets & Hubbard (2007), from the
``landing`` Rust library. SI units throughout: rad, rad/s, kg m², m, s, J.
θ is positive leaning backward; ω positive rotating backward."""

import os
from typing import Any, Callable, final, Literal, Optional, Sequence, Tuple, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = ["Problem", "ProblemError", "compare", "report", "__version__"]

_Rule = Literal["capture", "paper"]
"""Balance rule: "capture" (exact capturability, the default) or "paper"
(the paper's step 4 read literally)."""

_Objective = Literal["stick", "margin", "time", "robust"]
"""What the planner maximises: Monte Carlo stick probability, margin to the
nearer fall boundary, time in window, or robust radius."""

_PathLike = Union[str, "os.PathLike[str]"]
_ArrayLike = npt.ArrayLike
_FloatArray = npt.NDArray[np.float64]

class ProblemError(ValueError):
    """Bad input: a problem file or TOML text that does not validate, or an
    argument out of range. The message names the file or argument, the key,
    the value and what is allowed: the text ``landing`` prints (exit 2),
    with the argument's name where the CLI names its flag."""

class _Evaluation(TypedDict):
    """One pre-impact state: the JSON object of ``landing evaluate``."""

    rule: str
    theta0_rad: float
    """Pre-impact lean θ0 (rad)."""
    omega0_rad_s: float
    """Pre-impact angular velocity ω0 (rad/s)."""
    icm_kg_m2: float
    """Body configuration Icm = H/ω0 (kg m²)."""
    r_m: float
    """Ankle-to-CM distance r(Icm) (m)."""
    omega_i_rad_s: float
    """Post-impact angular velocity ωi (rad/s), eqs. 1-3."""
    theta_i_rad: float
    """Post-impact lean θi (rad)."""
    impulse_x_n_s: float
    """Horizontal impulse that stops the feet (N s)."""
    impulse_y_n_s: float
    """Vertical impulse that stops the feet (N s)."""
    theta_f_min_rad: float
    """Static window lower end −asin(dt/r) (rad)."""
    theta_f_max_rad: float
    """Static window upper end asin(dh/r) (rad)."""
    balanced: bool
    """margin_j > 0."""
    margin_j: float
    """Signed balance margin (J): positive balanceable, zero on the boundary."""
    theta_f_rad: Optional[float]
    """Rest angle (rad); None where the body never comes to rest."""

class _EvaluationArrays(TypedDict):
    """The keys of :class:`_Evaluation`, each an array of the broadcast
    shape (``balanced`` bool; ``theta_f_rad`` NaN where None)."""

    rule: str
    theta0_rad: _FloatArray
    omega0_rad_s: _FloatArray
    icm_kg_m2: _FloatArray
    r_m: _FloatArray
    omega_i_rad_s: _FloatArray
    theta_i_rad: _FloatArray
    impulse_x_n_s: _FloatArray
    impulse_y_n_s: _FloatArray
    theta_f_min_rad: _FloatArray
    theta_f_max_rad: _FloatArray
    balanced: npt.NDArray[np.bool_]
    margin_j: _FloatArray
    theta_f_rad: _FloatArray

class _WindowColumns(TypedDict):
    """The window CSV of ``landing window`` as columns, one row per interval.
    An ω0 with no balanceable θ0 has one row with ``interval`` -1, the four
    window fields NaN and ``cut`` ""."""

    omega0_rad_s: _FloatArray
    """ω0 (rad/s)."""
    icm_kg_m2: _FloatArray
    """Icm = H/ω0 (kg m²)."""
    r_m: _FloatArray
    """r(Icm) (m)."""
    interval: npt.NDArray[np.int64]
    """Interval number at this ω0, from 0; -1 for no window."""
    theta0_min_rad: _FloatArray
    """Window lower edge (rad)."""
    theta0_max_rad: _FloatArray
    """Window upper edge (rad)."""
    width_rad: _FloatArray
    """Window width (rad)."""
    time_in_window_s: _FloatArray
    """Width / ω0: the time the body spends in the window (s)."""
    theta_f_min_rad: _FloatArray
    """Static window lower end (rad)."""
    theta_f_max_rad: _FloatArray
    """Static window upper end (rad)."""
    cut: npt.NDArray[np.str_]
    """"", "below", "above" or "both": ends that are the θ0 search bound
    (±1.5 rad), not balance edges."""
    s: _FloatArray
    """Position on the touchdown line between the two touchdown shapes
    (0…1) at this Icm; NaN for a problem without a body."""
    hip_flexion_rad: _FloatArray
    """Hip flexion of the touchdown shape at this Icm (rad); NaN without a body."""
    knee_flexion_rad: _FloatArray
    """Knee flexion of the touchdown shape at this Icm (rad); NaN without a body."""
    shoulder_flexion_rad: _FloatArray
    """Shoulder flexion of the touchdown shape at this Icm (rad); NaN without a body."""

class _StickCurve(TypedDict):
    """Stick probability against Icm, each point at its best lean."""

    icm_kg_m2: _FloatArray
    """Icm at touchdown (kg m²)."""
    omega0_rad_s: _FloatArray
    """ω0 = H/Icm (rad/s)."""
    theta0_rad: _FloatArray
    """Best lean at this Icm (rad)."""
    stick_probability: _FloatArray
    """Monte Carlo stick probability on the plan's samples (0..1)."""

@final
class _Strategy(TypedDict):
    """One strategy of ``compare``: a row of ``landing compare --format json``
    (input order)."""

    problem: str
    """Where the problem came from (path or built-in name)."""
    name: str
    """The problem's ``name``."""
    rank: int
    """1 = best by the objective; strategies with no target next, failed
    ones last; ties keep the input order."""
    status: Literal["ok", "no target", "error"]
    error: Optional[str]
    """Why the strategy failed (a panic or a non-finite figure, naming the
    file); None unless status is "error"."""
    target: Optional[dict[str, Any]]
    """The best target, as in ``Problem.plan()["targets"][0]``; None if
    there is none or the strategy failed."""
    baseline: Optional[dict[str, Any]]
    """The baseline target, as ``Problem.plan()["baseline"]``."""

class _Comparison(TypedDict):
    """The document of ``landing compare --format json``."""

    strategies: list[_Strategy]

class _SummaryRow(TypedDict):
    """One row of a report's summary.json (input order). Figures are the
    best target's; all None for an "error" or "no target" row."""

    input: str
    page: str
    """Its page in the report folder."""
    status: Literal["ok", "no target", "error"]
    error: Optional[str]
    """The message of an "error" row (it names the file)."""
    name: Optional[str]
    theta0_rad: Optional[float]
    """Recommended lean θ0 (rad)."""
    theta0_deg: Optional[float]
    icm_kg_m2: Optional[float]
    """Recommended Icm (kg m²)."""
    omega0_rad_s: Optional[float]
    """Recommended ω0 (rad/s)."""
    margin_rad: Optional[float]
    """Distance to the nearer window edge (rad)."""
    timing_tolerance_s: Optional[float]
    """margin_rad / ω0 (s)."""
    time_in_window_s: Optional[float]
    """Window width / ω0 (s)."""
    robust_radius_sigma: Optional[float]
    """The conic robust radius if finite (standard deviations)."""
    robust_radius_status: Optional[str]
    """"finite", "unbounded" or "failed: ..."."""
    stick_probability: Optional[float]
    """Monte Carlo stick probability (0..1)."""
    baseline_stick_probability: Optional[float]

class _BodyShape(TypedDict):
    """One named shape of ``[body.shapes]`` and what the body gives in it."""

    name: str
    hip_flexion_rad: float
    """Hip flexion (rad; 0 straight, π/2 pike)."""
    knee_flexion_rad: float
    """Knee flexion (rad; 0 straight)."""
    shoulder_flexion_rad: float
    """Shoulder flexion (rad; 0 arms by the sides, π overhead)."""
    icm_kg_m2: float
    """Whole-body moment of inertia about the CM (kg m²)."""
    r_m: float
    """Ankle joint centre to CM distance (m)."""
    ankle_cm_angle_rad: float
    """Shank axis to ankle→CM line (rad), positive with the CM behind it."""
    cm_height_standing_m: Optional[float]
    """Standing CM height (m) for a standing (all-zero) shape, else None."""

class _Segment(TypedDict):
    """One row of the segment table (one side)."""

    name: str
    count: int
    """How many the body has (2 for limbs)."""
    mass_kg: float
    """Mass of one (kg)."""
    length_m: float
    """Length between the end points (m)."""
    origin: str
    """The end point length and CM are measured from."""
    end: str
    cm_from_origin_m: float
    """CM distance from origin along the segment (m)."""
    gyration_m: float
    """Radius of gyration about the left-right axis through the CM (m)."""

class _Body(TypedDict):
    """The document of ``landing body NAME --format json``."""

    problem: str
    """The problem's name."""
    model: Literal["de-leva", "yeadon"]
    formulas: Optional[str]
    """Yeadon's formulas ("corrected" or "yeadon-package"); None for de Leva."""
    mass_kg: float
    height_m: Optional[float]
    toe_m: float
    """Ankle to toe, horizontal (m)."""
    heel_m: float
    """Ankle to heel, horizontal (m)."""
    cm_height_standing_m: float
    """Standing CM height above the floor (m)."""
    touchdown_shapes: list[str]
    """The two touchdown shapes' names (s = 0 and s = 1)."""
    shapes: list[_BodyShape]
    segments: list[_Segment]

@final
class Problem:
    """A validated landing problem: a gymnast, a dismount, the model settings
    and the uncertainty (README, "Problem files")."""

    @staticmethod
    def builtin(name: Literal["paper-single", "paper-double", "paper-gymnast"]) -> "Problem":
        """A built-in problem: Tables 1-2 of Sheets & Hubbard (2007), or the
        double with a de Leva body (paper-gymnast)."""
    @staticmethod
    def from_file(path: _PathLike) -> "Problem":
        """Read and validate a TOML problem file. Raises ProblemError."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> "Problem":
        """Parse and validate TOML text; ``source`` names it in messages.
        Raises ProblemError."""
    @staticmethod
    def load(spec: str) -> "Problem":
        """A path, or a built-in name when no such file exists (the CLI's
        PROBLEM argument). Raises ProblemError."""
    @property
    def name(self) -> str:
        """The problem's ``name``."""
    @property
    def source(self) -> str:
        """Where it came from: a path, a built-in name or ``from_toml``'s source."""
    @property
    def omega0_range(self) -> Tuple[float, float]:
        """(H/Imax, H/Imin) in rad/s: the ω0 range of evaluate and windows."""
    def to_dict(self) -> dict[str, Any]:
        """The validated problem (gymnast, dismount, model, uncertainty,
        strategy) with the TOML keys, SI units."""
    def body(self) -> "_Body":
        """The segmental body: the dict of ``landing body NAME --format
        json`` (model, mass, foot, standing CM height, every named shape
        with its Icm, r and ankle→CM angle, and the segment table). Raises
        ProblemError for a problem without a ``[body]`` section."""
    def flight(self, open_s: Optional[float] = None) -> dict[str, Any]:
        """The nominal flight from take-off to touchdown and its landing:
        the dict of ``landing flight NAME --format json`` (keys "problem",
        "source", "open_s", "takeoff", "verdict", "touchdown", "no_landing",
        "floor_contact", "balanced", "margin_j", "rotation_error", "landing",
        "theta0_window", "time_in_window_s", "opening_window",
        "opening_window_ms", "opening_search"; README, "landing flight").

        open_s: opening time to fly (s after take-off; None: the problem's
        nominal ``technique.open_s``), not before the tuck is complete.
        Raises ProblemError for a problem without [takeoff]/[technique] or
        an open_s out of range. Runs with the GIL released.
        """
    @overload
    def evaluate(self, theta0: float, omega0: float, rule: Optional[_Rule] = None) -> _Evaluation: ...
    @overload
    def evaluate(self, theta0: _ArrayLike, omega0: _ArrayLike, rule: Optional[_Rule] = None) -> _EvaluationArrays:
        """Impact and balance for pre-impact states.

        theta0: lean at touchdown (rad, positive backward), |θ0| < π/2.
        omega0: angular velocity (rad/s) within ``omega0_range``; Icm = H/ω0.
        rule: balance rule (default: the problem's ``model.balance_rule``).

        Two scalars give the dict of ``landing evaluate``. Arrays (any shapes
        that broadcast) give the same keys as arrays of the broadcast shape,
        computed on all cores with the GIL released. Raises ProblemError for
        a value out of range (naming its flat index).
        """
    def windows(self, omega0: Optional[_ArrayLike] = None, steps: int = 101,
                rule: Optional[_Rule] = None) -> _WindowColumns:
        """Landing windows as the window CSV's columns
        (``pandas.DataFrame(problem.windows())`` is the table).

        omega0: None for ``steps`` values evenly spaced over ``omega0_range``
        (ends included), or one ω0 or a 1-D sequence of them (rad/s).
        steps: in [1, 1000000]. rule: as ``evaluate``.
        """
    def plan(self, samples: int = 100_000, seed: int = 1, objective: _Objective = "stick",
             rule: Optional[_Rule] = None) -> dict[str, Any]:
        """Recommended landing targets: the dict of ``landing plan NAME
        --format json`` (keys "problem", "objective", "rule", "seed",
        "samples", "uncertainty", "targets", "baseline", "pareto"; README,
        "landing plan", for each target's keys and units). For a problem with
        [takeoff] it is the flight plan ("kind": "flight"; each target's
        "open_s" (s after take-off), "opening_window", "touchdown",
        "stick_probability", "failure_split"); objective "robust" raises
        ProblemError there.

        samples: Monte Carlo samples in [1, 10000000]. seed: the same seed
        gives the same numbers. Runs on all cores with the GIL released.
        """
    def stick_curve(self, points: int = 13, samples: int = 100_000, seed: int = 1,
                    rule: Optional[_Rule] = None) -> _StickCurve:
        """Stick probability against Icm over the touchdown Icm range, each
        point at its best lean (compare-stick.svg's curve). points in
        [1, 1000]; samples, seed, rule as ``plan``."""

def compare(problems: Sequence[Union[Problem, _PathLike]], samples: int = 100_000, seed: int = 1,
            objective: _Objective = "stick", rule: Optional[_Rule] = None,
            out: Optional[_PathLike] = None) -> _Comparison:
    """Compare strategies (one problem each) planned with the same settings:
    the dict of ``landing compare ... --format json`` ({"strategies": [...]}).
    A problem that does not load, objective "robust" with a flight problem,
    or an ``out`` where an output file would replace a folder or one of the
    problems' files raises ProblemError before any work; a strategy whose
    computation fails is a row with status "error" and its message, ranked
    last. With ``out``, also writes compare.csv,
    compare.json and the SVGs (compare-bands.svg, compare-stick.svg,
    compare-postures.svg when any strategy has a target, compare-flights.svg
    when any is a technique) there (created, swept of the .NAME.landing-tmp
    files a killed run left; each file written whole; a postures or flights
    figure an earlier run left is removed when this one has none), as
    ``landing compare --out``."""

def report(inputs: Union[_PathLike, Sequence[_PathLike]], out: _PathLike, samples: int = 100_000,
           seed: int = 1, objective: _Objective = "stick",
           rule: Optional[_Rule] = None,
           progress: Optional[Callable[[int, int, str, bool], Any]] = None) -> list[_SummaryRow]:
    """The HTML report of ``landing report INPUT... --out OUT`` (the same
    files, byte for byte): a page per problem, index.html, summary.csv,
    summary.json. Folders are searched recursively for *.toml (the
    extension in any case); links to
    folders are not followed, and entries that are not regular files are
    skipped with a UserWarning. ``out`` is created and swept of the
    .NAME.landing-tmp files a killed run left; pages are written whole as
    drawn, index.html last. Returns summary.json's rows; a bad problem file
    (or a failed computation) gets an "error" row instead of raising.
    Raises ProblemError for a missing input, no *.toml found, an ``out``
    that exists and is not a folder or is "-" (standard output to the
    CLI), or one where a file the report writes would replace a folder or
    a problem's file (its TOML or Yeadon measurements), before any work;
    OSError when a file cannot be written. Runs on all cores (the
    problems in parallel) with the GIL released.

    ``progress``, if given, is called as ``progress(done, total, input,
    ok)`` after each page is written (from a worker thread, in completion
    order; ``done`` counts 1..total; ``ok`` False for an error page), like
    the CLI's progress line. An exception it raises stops further calls
    and is raised once the report is written."""
