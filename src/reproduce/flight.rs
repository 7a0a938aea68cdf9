//! Are the paper's touchdown conditions reachable in flight? (project
//! issue 9, docs/model.md §11.) The paper computes its landing windows from
//! the pre-impact state of Table 2 and never checks that a gymnast leaving
//! the bar with the measured release velocities and angular momentum can
//! arrive leaning as the window asks. Here each dismount is flown with the
//! `paper-gymnast` body (de Leva, Table 1 stature and mass): straight body,
//! arms overhead throughout for the single; for the double the arms drop
//! to the sides over 0.3 s after release (an assumption: the paper says
//! only "after release") and stay there to touchdown.
//!
//! Two numbers are not in the paper and are solved for: the release CM
//! height that makes a touchdown at the centre of the landing window come
//! at the paper's flight time (Table 2's `vy0 = vyr − g t`), and the
//! release trunk angle that makes the flight arrive at that centre. The
//! rotation achieved in flight does not depend on either (the shape
//! schedule is fixed, `H` is conserved).

use std::f64::consts::TAU;

use serde::Serialize;

use crate::body::Shape;
use crate::flight::{
    Arrival, Flight, FlightError, LandingSettings, Takeoff, Technique, TouchdownState,
    TrunkAngleSearch,
};
use crate::problem::Problem;

/// Table 2 of the paper and the flight time of the text (the table's
/// `vy0 = vyr − g t` decides which time belongs to which dismount: the
/// text's "1.06 s and 1.16 s, respectively" has them the other way round).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperRelease {
    /// "single" or "double".
    pub label: &'static str,
    /// `Hcm` (kg m²/s).
    pub angular_momentum_kg_m2_s: f64,
    /// `vxr = vx0` (m/s).
    pub vx_m_s: f64,
    /// `vyr` (m/s).
    pub vy_m_s: f64,
    /// Flight time (s).
    pub flight_time_s: f64,
    /// Somersaults before the landing half-turn.
    pub somersaults: u32,
}

/// The two dismounts of Table 2.
pub const PAPER_RELEASES: [PaperRelease; 2] = [
    PaperRelease {
        label: "single",
        angular_momentum_kg_m2_s: 69.52,
        vx_m_s: 1.22,
        vy_m_s: 4.47,
        flight_time_s: 1.16,
        somersaults: 1,
    },
    PaperRelease {
        label: "double",
        angular_momentum_kg_m2_s: 123.67,
        vx_m_s: 2.44,
        vy_m_s: 3.87,
        flight_time_s: 1.06,
        somersaults: 2,
    },
];

/// Half-width of the release trunk-angle search around the solved angle
/// (rad).
pub const RELEASE_ANGLE_SEARCH_RAD: f64 = 0.5;

/// Duration of the double's arm drop after release (s): an assumption.
pub const DOUBLE_ARM_DROP_S: f64 = 0.3;

/// One dismount flown.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlownDismount {
    /// The release (Table 2).
    pub release: PaperRelease,
    /// The shape schedule flown.
    pub technique: Technique,
    /// `Icm` of the landing shape (kg m²).
    pub icm_kg_m2: f64,
    /// Its ankle–CM distance (m).
    pub r_m: f64,
    /// `ω0 = H / Icm` at touchdown (rad/s).
    pub omega0_rad_s: f64,
    /// The landing window of `θ0` at the paper's touchdown state (rad):
    /// `[min, max]` of each interval.
    pub theta0_window_rad: Vec<[f64; 2]>,
    /// The widest (uncut) window interval's centre (rad), the target;
    /// `None` without a window.
    pub theta0_target_rad: Option<f64>,
    /// Release CM height above the mat that makes the touchdown come at the
    /// paper's flight time (m); `None` without a target.
    pub release_cm_height_m: Option<f64>,
    /// Trunk rotation from release to touchdown (rad); `None` without a
    /// landing.
    pub rotation_rad: Option<f64>,
    /// The release trunk angle that arrives at the target (rad, positive
    /// leaning backward); `None` if none in (−π, π) does.
    pub release_trunk_angle_rad: Option<f64>,
    /// Every interval of release trunk angle (rad) that sticks, searched
    /// over ±0.5 rad around the solved angle ([`RELEASE_ANGLE_SEARCH_RAD`]):
    /// an end at the search bound is not an edge.
    pub release_trunk_angle_window_rad: Vec<[f64; 2]>,
    /// The touchdown flown from the solved release (a check of the
    /// construction: its time is the paper's and its lean the target).
    pub touchdown: Option<TouchdownState>,
    /// Balance margin of that touchdown (J).
    pub margin_j: Option<f64>,
}

/// Why the flight reproduction could not be computed (a bug in the built-in
/// data, never a user's input).
#[derive(Debug, Clone, PartialEq)]
pub enum FlightReproductionError {
    /// The built-in `paper-gymnast` problem or one of its shapes is missing.
    MissingBody(&'static str),
    /// The flight library refused the construction.
    Flight(FlightError),
}

impl std::fmt::Display for FlightReproductionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlightReproductionError::MissingBody(what) => {
                write!(f, "built-in paper-gymnast: {what} missing")
            }
            FlightReproductionError::Flight(e) => write!(f, "paper flight: {e}"),
        }
    }
}

impl std::error::Error for FlightReproductionError {}

impl From<FlightError> for FlightReproductionError {
    fn from(e: FlightError) -> Self {
        FlightReproductionError::Flight(e)
    }
}

/// Flies both dismounts (module docs) with the paper's foot and `capture`.
pub fn fly_paper_dismounts() -> Result<[FlownDismount; 2], FlightReproductionError> {
    let problem = Problem::builtin("paper-gymnast")
        .ok_or(FlightReproductionError::MissingBody("the problem"))?;
    let body = problem
        .body
        .as_ref()
        .ok_or(FlightReproductionError::MissingBody("[body]"))?;
    let shape = |name: &'static str| -> Result<Shape, FlightReproductionError> {
        body.shapes
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.shape)
            .ok_or(FlightReproductionError::MissingBody(name))
    };
    let (arms_up, layout) = (shape("arms_up")?, shape("layout")?);
    let single = Technique {
        takeoff_shape: arms_up,
        flight_shape: arms_up,
        tuck_duration_s: 0.0,
        landing_shape: arms_up,
        opening_duration_s: 0.0,
    };
    let double = Technique {
        takeoff_shape: arms_up,
        flight_shape: layout,
        tuck_duration_s: DOUBLE_ARM_DROP_S,
        landing_shape: layout,
        opening_duration_s: 0.0,
    };
    let settings = problem.landing_settings();
    let g = problem.model.gravity_m_s2;
    let fly = |release: PaperRelease, technique: Technique| {
        fly_one(&body.body, release, technique, &settings, g)
    };
    Ok([
        fly(PAPER_RELEASES[0], single)?,
        fly(PAPER_RELEASES[1], double)?,
    ])
}

fn fly_one(
    body: &crate::body::Body,
    release: PaperRelease,
    technique: Technique,
    settings: &LandingSettings,
    g: f64,
) -> Result<FlownDismount, FlightReproductionError> {
    let flight = Flight::new(body, &technique, g)?;
    let (icm, r) = flight.landing_inertia();
    let t = release.flight_time_s;
    let h = release.angular_momentum_kg_m2_s;
    // The paper's touchdown state (Table 2: vx0 = vxr, vy0 = vyr − g t);
    // θ0 is varied by the window search.
    let paper_state = TouchdownState {
        time_s: t,
        theta0_rad: 0.0,
        omega0_rad_s: h / icm,
        icm_kg_m2: icm,
        r_m: r,
        vx0_m_s: release.vx_m_s,
        vy0_m_s: release.vy_m_s - g * t,
        rotation_rad: 0.0,
        cm_m: [0.0, 0.0],
    };
    let window = flight.theta0_window(&paper_state, settings);
    let Some(target) = crate::window::widest_uncut(&window).map(|w| w.centre_rad()) else {
        // No landing window at the paper's touchdown state: nothing to aim
        // at, and nothing solved (the section says so).
        return Ok(FlownDismount {
            release,
            technique,
            icm_kg_m2: icm,
            r_m: r,
            omega0_rad_s: h / icm,
            theta0_window_rad: Vec::new(),
            theta0_target_rad: None,
            release_cm_height_m: None,
            rotation_rad: None,
            release_trunk_angle_rad: None,
            release_trunk_angle_window_rad: Vec::new(),
            touchdown: None,
            margin_j: None,
        });
    };
    // CM height at touchdown with the ankle at its standing height and the
    // body leaning `target`; the parabola back to release (docs/model.md §11).
    let cm_touchdown = body.ankle_height_m() + r * target.cos();
    let release_cm = cm_touchdown - release.vy_m_s * t + 0.5 * g * t * t;
    let takeoff = Takeoff {
        cm_height_m: release_cm,
        vx_m_s: release.vx_m_s,
        vy_m_s: release.vy_m_s,
        angular_momentum_kg_m2_s: h,
        trunk_angle_rad: 0.0,
        somersaults: release.somersaults,
    };
    let open = technique.tuck_duration_s;
    let phi0 = flight.trunk_angle_for_theta0(&takeoff, open, target);
    let (touchdown, margin, rotation, angle_window) = match phi0 {
        Some(phi0) => {
            let at = Takeoff {
                trunk_angle_rad: phi0,
                ..takeoff
            };
            let landed = flight.fly_and_land(&at, open, settings)?;
            let td = match landed.arrival {
                Arrival::Touchdown(td) => Some(td),
                Arrival::NoLanding(_) => None,
            };
            let search = TrunkAngleSearch::new(
                (phi0 - RELEASE_ANGLE_SEARCH_RAD).max(-3.1),
                (phi0 + RELEASE_ANGLE_SEARCH_RAD).min(3.1),
            );
            let angles = flight.trunk_angle_window(&at, open, settings, &search)?;
            (
                td,
                Some(landed.margin_j()),
                td.map(|t| t.rotation_rad),
                angles,
            )
        }
        None => (None, None, None, Vec::new()),
    };
    Ok(FlownDismount {
        release,
        technique,
        icm_kg_m2: icm,
        r_m: r,
        omega0_rad_s: h / icm,
        theta0_window_rad: window
            .iter()
            .map(|w| [w.theta0_min_rad, w.theta0_max_rad])
            .collect(),
        theta0_target_rad: Some(target),
        release_cm_height_m: Some(release_cm),
        rotation_rad: rotation,
        release_trunk_angle_rad: phi0,
        release_trunk_angle_window_rad: angle_window,
        touchdown,
        margin_j: margin,
    })
}

/// The REPORT.md section.
pub fn report_section(flown: &[FlownDismount; 2], s: &mut String) {
    use std::fmt::Write as _;
    let _ = writeln!(
        s,
        "\n## Flight: are the paper's touchdown conditions reachable?\n\n\
         Each dismount flown from the bar with Table 2's release `H`, `vxr` and `vyr` and the \
         `paper-gymnast` body (de Leva, Table 1 stature and mass): straight, arms overhead throughout \
         for the single; for the double the arms drop to the sides over {DOUBLE_ARM_DROP_S} s after \
         release (an assumption: the paper says \"after release\"). The release CM height and trunk \
         angle are not in the paper: they are solved so that the touchdown comes at the paper's flight \
         time, leaning at the centre of the landing window (balance rule `capture`, the paper's foot). \
         Table 2's `vy0 = vyr − g t` assigns 1.16 s to the single and 1.06 s to the double (the text \
         says the reverse). docs/model.md §11 has the flight model.\n"
    );
    let _ = writeln!(s, "| | single | double |\n|---|---|---|");
    let row = |s: &mut String, what: &str, f: &dyn Fn(&FlownDismount) -> String| {
        let _ = writeln!(s, "| {what} | {} | {} |", f(&flown[0]), f(&flown[1]));
    };
    let opt = |x: Option<f64>, f: &dyn Fn(f64) -> String| x.map_or("none".to_string(), f);
    row(s, "landing Icm (kg m²)", &|d| {
        format!("{:.3}", d.icm_kg_m2)
    });
    row(s, "ω0 = H/Icm (rad/s)", &|d| {
        format!("{:.3}", d.omega0_rad_s)
    });
    row(s, "θ0 window (rad)", &|d| {
        if d.theta0_window_rad.is_empty() {
            "none".to_string()
        } else {
            d.theta0_window_rad
                .iter()
                .map(|w| format!("[{:.4}, {:.4}]", w[0], w[1]))
                .collect::<Vec<_>>()
                .join(", ")
        }
    });
    row(s, "target θ0, the window centre (rad)", &|d| {
        opt(d.theta0_target_rad, &|x| format!("{x:.4}"))
    });
    row(s, "rotation in flight (rad)", &|d| {
        opt(d.rotation_rad, &|x| {
            format!("{x:.3} ({:.3} turns)", x / TAU)
        })
    });
    row(s, "release trunk angle needed (rad)", &|d| {
        opt(d.release_trunk_angle_rad, &|a| {
            format!("{a:+.3} ({:+.1}°)", a.to_degrees())
        })
    });
    row(s, "release trunk angles that stick (rad)", &|d| {
        if d.release_trunk_angle_window_rad.is_empty() {
            "none".to_string()
        } else {
            d.release_trunk_angle_window_rad
                .iter()
                .map(|w| {
                    format!(
                        "[{:+.4}, {:+.4}] ({:.1}°)",
                        w[0],
                        w[1],
                        (w[1] - w[0]).to_degrees()
                    )
                })
                .collect::<Vec<_>>()
                .join(", ")
        }
    });
    row(s, "release CM height above the mat (m)", &|d| {
        opt(d.release_cm_height_m, &|x| format!("{x:.3}"))
    });
    row(
        s,
        "check: touchdown time (s), θ0 (rad), margin (J)",
        &|d| match (d.touchdown, d.margin_j) {
            (Some(td), Some(m)) => format!("{:.6}, {:.6}, {:.2}", td.time_s, td.theta0_rad, m),
            _ => "no landing".to_string(),
        },
    );
    let _ = writeln!(s);
    for d in flown {
        let label = d.release.label;
        if d.theta0_target_rad.is_none() {
            let _ = writeln!(
                s,
                "- The {label}: no landing window at the paper's touchdown state, so nothing to aim at."
            );
            continue;
        }
        let Some(phi0) = d.release_trunk_angle_rad else {
            let _ = writeln!(
                s,
                "- The {label}: no release trunk angle in (−π, π) arrives at the window centre: \
                 not reachable with this body and schedule."
            );
            continue;
        };
        let band = d
            .release_trunk_angle_window_rad
            .iter()
            .find(|w| w[0] <= phi0 && phi0 <= w[1]);
        let lean = if phi0 >= 0.0 { "back" } else { "forward" };
        match band {
            Some(w) => {
                // An end at the search bound is not an edge: the band is then
                // at least this wide.
                let cut = w[0] <= phi0 - RELEASE_ANGLE_SEARCH_RAD + 1e-9
                    || w[1] >= phi0 + RELEASE_ANGLE_SEARCH_RAD - 1e-9;
                let (wide, whole) = if cut {
                    ("at least ", "the search's bound; the tolerance is wider")
                } else {
                    ("", "the whole tolerance on the release orientation")
                };
                let _ = writeln!(
                    s,
                    "- The {label}: reachable. Released with the trunk {:.1}° {lean} from the vertical it \
                     lands at the window centre; released anywhere from {:+.1}° to {:+.1}° it sticks, a \
                     band {wide}{:.1}° wide, which is {whole}.",
                    phi0.abs().to_degrees(),
                    w[0].to_degrees(),
                    w[1].to_degrees(),
                    (w[1] - w[0]).to_degrees()
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "- The {label}: the solved release angle {:+.1}° does not stick (its flight does \
                     not land in the window): not reachable as constructed.",
                    phi0.to_degrees()
                );
            }
        }
    }
}
