//! The physical range of every number in a problem file, each with the
//! reason for its ends (README.md "Problem files" repeats them). The
//! paper's values (Tables 1–2) lie well inside each (docs/model.md §5.1).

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
