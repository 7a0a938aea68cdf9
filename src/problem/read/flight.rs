//! Reading `[takeoff]`, `[technique]` and a flight problem's `[uncertainty]`,
//! and deriving the dismount from the nominal flight (docs/model.md §11.8).

use toml::{Table, Value};

use super::{as_f64, same_sign_range, show, NumberOrRange, Reader};
use super::{
    FLIGHT_UNCERTAINTY_KEYS, TAKEOFF_KEYS, TECHNIQUE_KEYS, TOUCHDOWN_ONLY_UNCERTAINTY_KEYS,
};
use crate::fmt::num;
use crate::problem::bounds::{round6_down, round6_up};
use crate::problem::limits;
use crate::problem::Limit;
use crate::problem::{Dismount, Gymnast, ModelSettings, ProblemBody, ProblemError, Uncertainty};

/// Reading `[takeoff]`, `[technique]` and a flight problem's
/// `[uncertainty]` (issue 9; docs/model.md §11).
impl Reader<'_> {
    /// `[takeoff]` and `[technique]`, both or neither; a flight needs
    /// `[body]` (the segments and the named shapes).
    pub(super) fn flight_tables<'t>(
        &self,
        top: &'t Table,
        has_gymnast: bool,
        has_body: bool,
    ) -> Result<Option<(&'t Table, &'t Table)>, ProblemError> {
        let takeoff = self.section(top, "takeoff")?;
        let technique = self.section(top, "technique")?;
        let (takeoff, technique) = match (takeoff, technique) {
            (None, None) => return Ok(None),
            (Some(a), Some(b)) => (a, b),
            (Some(_), None) => {
                return Err(self.missing(
                    "technique",
                    "a table [..] section with the flight's shapes and timing (flight_shape, \
                     tuck_duration_s, open_s, opening_duration_s, and landing_shape or landing_s), \
                     since the problem has [takeoff]",
                ))
            }
            (None, Some(t)) => {
                let key = t
                    .keys()
                    .next()
                    .map_or("technique".to_string(), |k| format!("technique.{k}"));
                return Err(self.invalid(
                    &key,
                    "(given without [takeoff])",
                    "a [takeoff] section with it: [technique] describes the shapes of a flight, \
                     and [takeoff] its start (cm_height_m, vx_m_s, vy_m_s, angular_momentum_kg_m2_s, \
                     trunk_angle_rad, somersaults, shape)",
                ));
            }
        };
        if !has_body {
            let why = if has_gymnast {
                "a [body] section instead of [gymnast]: a flight needs the body's segments and named shapes, which [gymnast]'s inertia range and radius curve do not have"
            } else {
                "a [body] section: a flight needs the body's segments and named shapes"
            };
            return Err(self.invalid("takeoff", "(a flight)", why));
        }
        self.only(takeoff, "takeoff.", TAKEOFF_KEYS)?;
        self.only(technique, "technique.", TECHNIQUE_KEYS)?;
        Ok(Some((takeoff, technique)))
    }

    /// The touchdown line of a flight problem without
    /// `strategy.touchdown_shapes`: from `technique.flight_shape` to
    /// `technique.landing_shape`. Without either the landing shape must
    /// come from a given line (`technique.landing_s`), so the key is then
    /// required.
    pub(super) fn default_touchdown_line(
        &self,
        technique: &Table,
        strategy: Option<&Table>,
    ) -> Result<Option<[String; 2]>, ProblemError> {
        if strategy.is_some_and(|s| s.contains_key("touchdown_shapes")) {
            return Ok(None);
        }
        let name = |key: &str| match technique.get(key) {
            Some(Value::String(s)) => Some(s.clone()),
            _ => None,
        };
        match (name("flight_shape"), name("landing_shape")) {
            (Some(a), Some(b)) => Ok(Some([a, b])),
            (_, None) if !technique.contains_key("landing_shape") => Err(self.missing(
                "technique.landing_shape",
                "the name of one of [body.shapes]; or strategy.touchdown_shapes, a touchdown line \
                 to take the landing shape from at technique.landing_s",
            )),
            // A missing or non-string name: the flight reader reports it.
            _ => Ok(None),
        }
    }

    /// A `[body.shapes]` name at `section.key`; an unknown name lists them.
    fn shape_name(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        body: &ProblemBody,
    ) -> Result<Option<(String, crate::body::Shape)>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let names: Vec<&str> = body.shapes.iter().map(|n| n.name.as_str()).collect();
        let rule = format!("the name of one of [body.shapes] ({})", names.join(", "));
        match t.get(key) {
            None => Ok(None),
            Some(Value::String(n)) => body
                .shapes
                .iter()
                .find(|s| &s.name == n)
                .map(|s| Some((s.name.clone(), s.shape)))
                .ok_or_else(|| self.invalid(&dotted, show(&t[key]), &rule)),
            Some(v) => Err(self.invalid(&dotted, show(v), &rule)),
        }
    }

    fn required_shape_name(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        body: &ProblemBody,
    ) -> Result<(String, crate::body::Shape), ProblemError> {
        self.shape_name(t, section, key, body)?.ok_or_else(|| {
            let names: Vec<&str> = body.shapes.iter().map(|n| n.name.as_str()).collect();
            self.missing(
                &format!("{section}.{key}"),
                &format!("the name of one of [body.shapes] ({})", names.join(", ")),
            )
        })
    }

    /// A number, or `[lo, hi]` with `lo <= hi`, each inside `limit` and
    /// satisfying `ok`: `(nominal, range)`, the nominal a range's midpoint.
    #[allow(clippy::too_many_arguments)]
    fn number_or_range(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        what: &str,
        limit: &Limit,
        ok: impl Fn(f64) -> bool,
        extra: &str,
    ) -> Result<Option<NumberOrRange>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let allowed = format!(
            "{what}: a number, or [lo, hi] with lo <= hi for the planner to choose, each in {}{extra}",
            limit.describe()
        );
        let Some(v) = t.get(key) else {
            return Ok(None);
        };
        let good = |x: f64| x.is_finite() && limit.contains(x) && ok(x);
        match v {
            Value::Array(a) => {
                let p: Option<Vec<f64>> = if a.len() == 2 {
                    a.iter().map(as_f64).collect()
                } else {
                    None
                };
                match p {
                    Some(p) if good(p[0]) && good(p[1]) && p[0] <= p[1] => {
                        Ok(Some((0.5 * (p[0] + p[1]), Some([p[0], p[1]]))))
                    }
                    _ => Err(self.invalid(&dotted, show(v), &allowed)),
                }
            }
            _ => match as_f64(v) {
                Some(x) if good(x) => Ok(Some((x, None))),
                Some(x) => Err(self.invalid(&dotted, num(x), &allowed)),
                None => Err(self.invalid(&dotted, show(v), &allowed)),
            },
        }
    }

    /// A [`crate::flight::FlightError`] as a [`ProblemError`] naming the
    /// file and the key.
    fn flight_error(&self, e: crate::flight::FlightError) -> ProblemError {
        match e {
            crate::flight::FlightError::Invalid {
                key,
                value,
                allowed,
            } => self.invalid(key, num(value), &allowed),
            crate::flight::FlightError::Shape(e) => {
                self.invalid("technique", "(its shapes)", &format!("valid shapes: {e}"))
            }
        }
    }

    /// `[uncertainty]` of a flight problem: the flight's spreads, and the
    /// touchdown spreads the older commands read (defaults, with the shared
    /// `angular_momentum_rel` and `vx0 = vx`'s spread).
    pub(super) fn flight_uncertainty(
        &self,
        t: Option<&Table>,
    ) -> Result<(crate::problem::FlightUncertainty, Uncertainty), ProblemError> {
        let d = crate::problem::FlightUncertainty::default();
        let Some(t) = t else {
            return Ok((d, touchdown_uncertainty_of(&d)));
        };
        if let Some((k, v)) = t
            .iter()
            .find(|(k, _)| TOUCHDOWN_ONLY_UNCERTAINTY_KEYS.contains(&k.as_str()))
        {
            return Err(self.invalid(
                &format!("uncertainty.{k}"),
                show(v),
                &format!(
                    "no touchdown spread with [takeoff] (the flight sets it); the flight's spreads are \
                     uncertainty.{{{}}}",
                    FLIGHT_UNCERTAINTY_KEYS.join(", ")
                ),
            ));
        }
        self.only(t, "uncertainty.", FLIGHT_UNCERTAINTY_KEYS)?;
        let s = "uncertainty";
        let sd = |key: &str, limit: &Limit, default: f64| -> Result<f64, ProblemError> {
            Ok(self
                .number(t, s, key, "a standard deviation", limit)?
                .unwrap_or(default))
        };
        let fu = crate::problem::FlightUncertainty {
            vx_m_s: sd("takeoff_vx_m_s", &limits::VELOCITY_SD_M_S, d.vx_m_s)?,
            vy_m_s: sd("takeoff_vy_m_s", &limits::VELOCITY_SD_M_S, d.vy_m_s)?,
            angular_momentum_rel: sd(
                "angular_momentum_rel",
                &limits::H_SD_REL,
                d.angular_momentum_rel,
            )?,
            trunk_angle_rad: sd(
                "takeoff_trunk_angle_rad",
                &limits::TRUNK_ANGLE_SD_RAD,
                d.trunk_angle_rad,
            )?,
            open_s: sd("open_timing_s", &limits::OPEN_TIMING_SD_S, d.open_s)?,
        };
        Ok((fu, touchdown_uncertainty_of(&fu)))
    }

    /// `[takeoff]` and `[technique]` → the flight and the dismount derived
    /// from its nominal flight (docs/model.md §11).
    pub(super) fn flight(
        &self,
        takeoff: &Table,
        technique: &Table,
        body: &ProblemBody,
        gymnast: &Gymnast,
        model: &ModelSettings,
        uncertainty: crate::problem::FlightUncertainty,
    ) -> Result<(crate::problem::ProblemFlight, Dismount), ProblemError> {
        use crate::flight::{Arrival, Flight, Takeoff};
        use crate::problem::LandingShape;
        let (to, te) = ("takeoff", "technique");
        // Shapes.
        let (takeoff_shape, s_takeoff) = self.required_shape_name(takeoff, to, "shape", body)?;
        let (flight_shape, s_flight) =
            self.required_shape_name(technique, te, "flight_shape", body)?;
        let named_landing = self.shape_name(technique, te, "landing_shape", body)?;
        let landing = match (named_landing, technique.get("landing_s")) {
            (Some(_), Some(v)) => return Err(self.invalid(
                "technique.landing_s",
                show(v),
                "either technique.landing_shape (a name) or technique.landing_s (a point of the \
                     touchdown line strategy.touchdown_shapes), not both",
            )),
            (Some((name, _)), None) => LandingShape::Named(name),
            (None, _) => {
                // default_touchdown_line() made sure a line was given.
                let (s, s_range) = self
                    .number_or_range(
                        technique,
                        te,
                        "landing_s",
                        "a point s of the touchdown line strategy.touchdown_shapes (0 at its first shape, 1 at its second)",
                        &limits::LANDING_S,
                        |_| true,
                        "",
                    )?
                    .unwrap_or((0.5, Some([0.0, 1.0])));
                LandingShape::Line { s, s_range }
            }
        };
        if let LandingShape::Named(name) = &landing {
            if let Some(rule) = crate::problem::on_line::off_line_rule(body, name) {
                return Err(self.invalid(
                    "technique.landing_shape",
                    technique
                        .get("landing_shape")
                        .map_or_else(String::new, show),
                    &rule,
                ));
            }
        }
        let landing_shapes: Vec<crate::body::Shape> = match &landing {
            LandingShape::Named(n) => body
                .shapes
                .iter()
                .filter(|s| &s.name == n)
                .map(|s| s.shape)
                .collect(),
            LandingShape::Line { s, s_range } => {
                let [a, b] = s_range.unwrap_or([*s, *s]);
                vec![body.shape_at(a), body.shape_at(b)]
            }
        };
        // Durations.
        let duration = |key: &str| {
            self.required(
                technique,
                te,
                key,
                "a duration (0 is an instantaneous shape change)",
                &limits::SHAPE_CHANGE_S,
            )
        };
        let tuck_duration_s = duration("tuck_duration_s")?;
        let opening_duration_s = duration("opening_duration_s")?;
        // Take-off numbers.
        let cm_height_m = self.required(
            takeoff,
            to,
            "cm_height_m",
            "a CM height above the landing surface",
            &limits::TAKEOFF_CM_HEIGHT_M,
        )?;
        let vx_m_s = self.required(
            takeoff,
            to,
            "vx_m_s",
            "a velocity (forward positive)",
            &limits::TAKEOFF_VX_M_S,
        )?;
        let vy_m_s = self.required(
            takeoff,
            to,
            "vy_m_s",
            "a velocity (up positive)",
            &limits::TAKEOFF_VY_M_S,
        )?;
        let trunk_angle_rad = self.required(
            takeoff,
            to,
            "trunk_angle_rad",
            "a trunk angle from the vertical (positive leaning backward)",
            &limits::TRUNK_ANGLE_RAD,
        )?;
        let turns_rule = format!(
            "a whole number of full turns before the landing half-turn, 1 to {}",
            limits::SOMERSAULTS_MAX
        );
        let somersaults = match takeoff.get("somersaults") {
            Some(Value::Integer(n)) if (1..=i64::from(limits::SOMERSAULTS_MAX)).contains(n) => {
                *n as u32
            }
            Some(v @ Value::Float(_)) => {
                return Err(self.invalid(
                    "takeoff.somersaults",
                    show(v),
                    &format!("{turns_rule}, written as an integer (1, not 1.0)"),
                ))
            }
            Some(v) => return Err(self.invalid("takeoff.somersaults", show(v), &turns_rule)),
            None => return Err(self.missing("takeoff.somersaults", &turns_rule)),
        };
        // H: |H| / (the tightest shape of the flight) at most OMEGA0_MAX,
        // and at least OMEGA0_MIN at the loosest.
        let (tightest, loosest) = [s_takeoff, s_flight]
            .iter()
            .chain(landing_shapes.iter())
            .map(|s| body.body.evaluate(s).icm_kg_m2)
            .fold(
                (gymnast.inertia_min_kg_m2, gymnast.inertia_max_kg_m2),
                |(lo, hi), i| (lo.min(i), hi.max(i)),
            );
        let h_max = limits::OMEGA0_MAX_RAD_S * tightest;
        let h_min = limits::OMEGA0_MIN_RAD_S * loosest;
        let h_key = "angular_momentum_kg_m2_s";
        let h_rule = format!(
            "a non-zero H or [lo, hi] of one sign, lo <= hi, |H| in [{}, {}] kg m²/s, positive backward ({} to {} \
             rad/s over the shapes' Icm, {} to {} kg m²)",
            num(round6_up(h_min)),
            num(round6_down(h_max)),
            num(limits::OMEGA0_MIN_RAD_S),
            num(limits::OMEGA0_MAX_RAD_S),
            num(crate::problem::round6(loosest)),
            num(crate::problem::round6(tightest))
        );
        if h_min > h_max {
            return Err(self.invalid(
                "takeoff.angular_momentum_kg_m2_s",
                takeoff.get(h_key).map_or_else(|| "(missing)".to_string(), show),
                &format!(
                    "an angular momentum, but none fits these shapes: the loosest Icm, {} kg m², is more than \
                     {} times the tightest, {} kg m², so no |H| turns the body at {} to {} rad/s over them",
                    num(crate::problem::round6(loosest)),
                    num(limits::OMEGA0_MAX_RAD_S / limits::OMEGA0_MIN_RAD_S),
                    num(crate::problem::round6(tightest)),
                    num(limits::OMEGA0_MIN_RAD_S),
                    num(limits::OMEGA0_MAX_RAD_S)
                ),
            ));
        }
        let (h, h_range) = match takeoff.get(h_key) {
            None => return Err(self.missing("takeoff.angular_momentum_kg_m2_s", &h_rule)),
            Some(v @ Value::Array(a)) => {
                let p: Option<Vec<f64>> = if a.len() == 2 {
                    a.iter().map(as_f64).collect()
                } else {
                    None
                };
                match p {
                    Some(p)
                        if p.iter().all(|x| x.is_finite())
                            && same_sign_range(p[0], p[1], h_min, h_max) =>
                    {
                        (0.5 * (p[0] + p[1]), Some([p[0], p[1]]))
                    }
                    _ => {
                        return Err(self.invalid(
                            "takeoff.angular_momentum_kg_m2_s",
                            show(v),
                            &h_rule,
                        ))
                    }
                }
            }
            Some(_) => {
                let h = self
                    .angular_momentum(
                        takeoff,
                        to,
                        h_key,
                        [h_min, h_max],
                        ["Icm of the loosest shape", "Icm of the tightest shape"],
                    )?
                    .unwrap_or(f64::NAN);
                (h, None)
            }
        };
        // The opening.
        let tuck_note = format!(
            "; not before the tuck is complete (technique.tuck_duration_s = {} s)",
            num(tuck_duration_s)
        );
        let (open_s, open_range_s) = self
            .number_or_range(
                technique,
                te,
                "open_s",
                "an opening time (s after take-off)",
                &limits::OPEN_S,
                |x| x >= tuck_duration_s,
                &tuck_note,
            )?
            .ok_or_else(|| {
                self.missing(
                    "technique.open_s",
                    &format!(
                        "an opening time (s after take-off), or [lo, hi] for the planner, in {}{tuck_note}",
                        limits::OPEN_S.describe()
                    ),
                )
            })?;
        let takeoff_state = Takeoff {
            cm_height_m,
            vx_m_s,
            vy_m_s,
            angular_momentum_kg_m2_s: h,
            trunk_angle_rad,
            somersaults,
        };
        takeoff_state.validate().map_err(|e| self.flight_error(e))?;
        let pf = crate::problem::ProblemFlight {
            takeoff: takeoff_state,
            angular_momentum_range_kg_m2_s: h_range,
            takeoff_shape,
            flight_shape,
            tuck_duration_s,
            opening_duration_s,
            landing,
            open_s,
            open_range_s,
            uncertainty,
        };
        let tech = pf.technique(body, None).ok_or_else(|| {
            self.invalid("technique", "(its shapes)", "shape names of [body.shapes]")
        })?;
        tech.validate().map_err(|e| self.flight_error(e))?;
        let flight =
            Flight::new(&body.body, &tech, model.gravity_m_s2).map_err(|e| self.flight_error(e))?;
        for o in open_range_s.unwrap_or([open_s, open_s]) {
            flight.check_open_s(o).map_err(|e| self.flight_error(e))?;
        }
        // The body at take-off stands on the floor or above it: a CM lower
        // than the take-off shape allows puts the body in the floor (the
        // flight's floor contact is then never found).
        let (lowest, _) = flight.pose_at(&takeoff_state, open_s, 0.0).lowest();
        if lowest < -TAKEOFF_BELOW_FLOOR_M {
            return Err(self.invalid(
                "takeoff.cm_height_m",
                num(cm_height_m),
                &format!(
                    "a take-off with the body on or above the floor: in the take-off shape at trunk_angle_rad = {} its lowest point is {} m below the CM, so cm_height_m must be at least {} m",
                    num(trunk_angle_rad),
                    num(crate::problem::round6(cm_height_m - lowest)),
                    // Rounded up to the micrometre, so that the height
                    // shown is itself allowed.
                    num(((cm_height_m - lowest - TAKEOFF_BELOW_FLOOR_M + 1e-9) * 1e6).ceil() / 1e6)
                ),
            ));
        }
        // The dismount of the nominal flight (docs/model.md §11).
        let g = model.gravity_m_s2;
        let vy0 = match flight.fly_unchecked(&takeoff_state, open_s) {
            Arrival::Touchdown(td) => td.vy0_m_s,
            Arrival::NoLanding(_) => {
                // The CM falling to the landing shape's standing CM height
                // (ankle height + r, the CM above the ankle).
                let (_, r) = flight.landing_inertia();
                let stand = body.body.ankle_height_m() + r;
                let disc = vy_m_s * vy_m_s + 2.0 * g * (cm_height_m - stand);
                if disc <= 0.0 {
                    return Err(self.invalid(
                        "takeoff.vy_m_s",
                        num(vy_m_s),
                        &format!(
                            "a take-off whose CM rises to the landing shape's standing CM height {} m \
                             (from takeoff.cm_height_m = {} m it peaks at {} m): the flight cannot come \
                             down onto the feet",
                            num(crate::problem::round6(stand)),
                            num(cm_height_m),
                            num(crate::problem::round6(cm_height_m + vy_m_s.max(0.0).powi(2) / (2.0 * g)))
                        ),
                    ));
                }
                -disc.sqrt()
            }
        };
        if !limits::VY0_M_S.contains(vy0) {
            return Err(self.invalid(
                "takeoff.vy_m_s",
                num(vy_m_s),
                &format!(
                    "a take-off whose nominal touchdown velocity vy0 = vy - g t lies in {} (here {})",
                    limits::VY0_M_S.describe(),
                    num(crate::problem::round6(vy0))
                ),
            ));
        }
        let dismount = Dismount {
            angular_momentum_kg_m2_s: h,
            angular_momentum_range_kg_m2_s: h_range,
            vx0_m_s: vx_m_s,
            vy0_m_s: vy0,
            release: None,
        };
        Ok((pf, dismount))
    }
}

/// How far below the floor the take-off pose's lowest point may lie (m): a
/// gymnast pushing off from her toes, drawn as a rigid stick figure leaning
/// with her trunk, can dip a few centimetres below it; the examples' lowest
/// points are 4 mm to 2.2 m above.
const TAKEOFF_BELOW_FLOOR_M: f64 = 0.05;

/// The touchdown spreads of a flight problem (for the commands that read
/// [`Uncertainty`]): the defaults, with the shared `angular_momentum_rel`
/// and `vx0`'s spread that of the take-off `vx` (`vx0 = vx`).
fn touchdown_uncertainty_of(f: &crate::problem::FlightUncertainty) -> Uncertainty {
    Uncertainty {
        angular_momentum_rel: f.angular_momentum_rel,
        vx0_m_s: f.vx_m_s,
        ..Uncertainty::default()
    }
}
