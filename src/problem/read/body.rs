//! Reading `[body]`: a segment model (de Leva or Yeadon) with its named
//! shapes, from which the gymnast's mass, inertia range and touchdown line
//! are derived (docs/model.md §10).

use toml::{Table, Value};

use super::{show, show_str, within, Reader};
use crate::fmt::num;
use crate::problem::limits;
use crate::problem::Limit;
use crate::problem::{Gymnast, ProblemBody, ProblemError};

const BODY_KEYS: &[&str] = &[
    "model",
    "sex",
    "mass_kg",
    "height_m",
    "measurements",
    "formulas",
    "toe_m",
    "heel_m",
    "shapes",
];
const SHAPE_KEYS: &[&str] = &[
    "hip_flexion_rad",
    "knee_flexion_rad",
    "shoulder_flexion_rad",
];

/// Largest relative difference between `body.mass_kg` and a Yeadon model's
/// own mass (the file's `totalmass`, or Dempster's densities without one).
const YEADON_MASS_REL: f64 = 0.01;

impl Reader<'_> {
    /// A string key of `[body]`.
    fn body_string<'t>(
        &self,
        t: &'t Table,
        key: &str,
        allowed: &str,
    ) -> Result<Option<&'t str>, ProblemError> {
        match t.get(key) {
            None => Ok(None),
            Some(Value::String(s)) if !s.is_empty() => Ok(Some(s.as_str())),
            Some(v) => Err(self.invalid(&format!("body.{key}"), show(v), allowed)),
        }
    }

    /// A key `[body]` does not take with this model.
    fn not_with(&self, t: &Table, key: &str, model: &str) -> Result<(), ProblemError> {
        match t.get(key) {
            Some(v) => Err(self.invalid(
                &format!("body.{key}"),
                show(v),
                &format!("no body.{key} with model = \"{model}\""),
            )),
            None => Ok(()),
        }
    }

    /// `[body]` (with `[body.shapes]`) and `strategy.touchdown_shapes`: the
    /// gymnast the window and planner see, and the body.
    pub(super) fn body(
        &self,
        t: &Table,
        strategy: Option<&Table>,
        default_line: Option<&[String; 2]>,
    ) -> Result<(Gymnast, ProblemBody), ProblemError> {
        use crate::body::{Body, Sex, StadiumSolidFormulas, YeadonMeasurements};
        use crate::problem::body::{BodyModel, NamedShape};
        use crate::problem::line::LineDefect;
        self.only(t, "body.", BODY_KEYS)?;
        let s = "body";
        let models = "\"de-leva\" or \"yeadon\"";
        let model = self
            .body_string(t, "model", models)?
            .ok_or_else(|| self.missing("body.model", models))?;
        let body_err = |key: &str, value: String, e: crate::body::BodyError| {
            self.invalid(key, value, &format!("a valid body: {e}"))
        };
        let (body, model, height_m) = match model {
            "de-leva" => {
                self.not_with(t, "measurements", model)?;
                self.not_with(t, "formulas", model)?;
                let sexes = "\"female\" or \"male\"";
                let sex = match self.body_string(t, "sex", sexes)? {
                    Some("female") => Sex::Female,
                    Some("male") => Sex::Male,
                    Some(_) => return Err(self.invalid("body.sex", show(&t["sex"]), sexes)),
                    None => return Err(self.missing("body.sex", sexes)),
                };
                let mass = self.required(t, s, "mass_kg", "a mass", &limits::MASS_KG)?;
                let height = self.required(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
                // The builder's own bounds are wider than the limits just
                // checked, so it refuses nothing a problem file can give.
                let body = Body::de_leva(sex, mass, height)
                    .map_err(|e| body_err("body.mass_kg", num(mass), e))?;
                (body, BodyModel::DeLeva, Some(height))
            }
            "yeadon" => {
                self.not_with(t, "sex", model)?;
                let file_rule = "a Yeadon measurement file (yeadon package format), path relative to the problem file";
                let given = self
                    .body_string(t, "measurements", file_rule)?
                    .ok_or_else(|| self.missing("body.measurements", file_rule))?;
                let formulas_rule = "\"corrected\" (the default) or \"yeadon-package\"";
                let (formulas, formulas_name) =
                    match self.body_string(t, "formulas", formulas_rule)? {
                        None | Some("corrected") => {
                            (StadiumSolidFormulas::CrossSection, "corrected")
                        }
                        Some("yeadon-package") => {
                            (StadiumSolidFormulas::YeadonPackage, "yeadon-package")
                        }
                        Some(_) => {
                            return Err(self.invalid(
                                "body.formulas",
                                show(&t["formulas"]),
                                formulas_rule,
                            ))
                        }
                    };
                let path =
                    crate::problem::measurements_path(std::path::Path::new(self.file), given);
                let shown = show(&t["measurements"]);
                // The path read is named only where it differs from the
                // value shown (a problem file in another folder), and cut
                // shorter, so that the message stays one short line.
                let read_as = if path == std::path::Path::new(given) {
                    "it".to_string()
                } else {
                    crate::fmt::cut(&path.display().to_string(), 40)
                };
                let text =
                    crate::problem::read_text_of(&path, &read_as, "a Yeadon measurement file")
                        .map_err(|e| {
                            let why = match &e {
                                crate::problem::ProblemError::Read { reason, .. } => {
                                    format!("cannot read {read_as}: {reason}")
                                }
                                other => other.to_string(),
                            };
                            self.invalid(
                                "body.measurements",
                                shown.clone(),
                                &format!("{file_rule}: {why}"),
                            )
                        })?;
                let m = YeadonMeasurements::from_text(&text, &path.display().to_string())
                    .map_err(|e| body_err("body.measurements", shown.clone(), e))?;
                let body = Body::yeadon_with(&m, formulas)
                    .map_err(|e| body_err("body.measurements", shown.clone(), e))?;
                let own = body.mass_kg();
                if !limits::MASS_KG.contains(own) {
                    return Err(self.invalid(
                        "body.measurements",
                        shown,
                        &format!(
                            "a body whose mass lies in {} (this one: {} kg)",
                            limits::MASS_KG.describe(),
                            num(crate::problem::round6(own))
                        ),
                    ));
                }
                if let Some(mass) = self.number(t, s, "mass_kg", "a mass", &limits::MASS_KG)? {
                    if (mass - own).abs() > YEADON_MASS_REL * own {
                        return Err(self.invalid(
                            "body.mass_kg",
                            num(mass),
                            &format!(
                                "the Yeadon model's own mass {} kg within {} % (its totalmass, or Dempster's densities), or no body.mass_kg",
                                num(crate::problem::round6(own)),
                                num(100.0 * YEADON_MASS_REL)
                            ),
                        ));
                    }
                }
                let height = self.number(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
                (
                    body,
                    BodyModel::Yeadon {
                        measurements: given.to_string(),
                        formulas: formulas_name.to_string(),
                        totalmass_kg: m.total_mass_written_kg(),
                    },
                    height,
                )
            }
            _ => return Err(self.invalid("body.model", show(&t["model"]), models)),
        };
        // The foot: de Leva's own by default; Yeadon's lies along the shank
        // and has no heel behind the ankle, so it needs both.
        let straight = body.pose(&crate::body::Shape::STRAIGHT);
        let (toe_default, heel_default) = match model {
            BodyModel::DeLeva => (
                Some(straight.toe_m[0] - straight.ankle_m[0]),
                Some(straight.ankle_m[0] - straight.heel_m[0]),
            ),
            BodyModel::Yeadon { .. } => (None, None),
        };
        let foot = |key: &str, default: Option<f64>| -> Result<f64, ProblemError> {
            match (
                self.number(t, s, key, "a length", &limits::FOOT_M)?,
                default,
            ) {
                (Some(x), _) => Ok(x),
                (None, Some(d)) => Ok(d),
                (None, None) => Err(self.missing(
                    &format!("body.{key}"),
                    &format!(
                        "{} (a Yeadon body's foot lies along the shank: give the flat foot)",
                        within("a length", &limits::FOOT_M)
                    ),
                )),
            }
        };
        let toe_m = foot("toe_m", toe_default)?;
        let heel_m = foot("heel_m", heel_default)?;
        let shapes = self.shapes(t)?;
        // strategy.touchdown_shapes: two different names of [body.shapes].
        let names: Vec<&str> = shapes.iter().map(|n| n.name.as_str()).collect();
        let rule = format!(
            "two different names of [body.shapes] ({}): the touchdown shape varies on the straight line between them",
            names.join(", ")
        );
        let explicit = strategy.and_then(|st| st.get("touchdown_shapes")).cloned();
        // A flight problem without the key: the line from the flight shape
        // to the landing shape (docs/model.md §11). A refusal of that line
        // names the missing key and says where the line came from.
        let key = "strategy.touchdown_shapes";
        let (v, derived) = match (explicit, default_line) {
            (Some(v), _) => (v, false),
            (None, Some([a, b])) => (
                Value::Array(vec![Value::String(a.clone()), Value::String(b.clone())]),
                true,
            ),
            (None, None) => return Err(self.missing(key, &rule)),
        };
        // `rule` and why this line breaks it (`detail`, after the names).
        // The shapes are named where their names are short (a message
        // stays within 300 characters with 40-character names too).
        let refuse = |rule: &str, [a, b]: [&str; 2], detail: &str| {
            let short = a.chars().count() + b.chars().count() <= SHORT_NAMES;
            let (a, b) = (show_str(a), show_str(b));
            if derived {
                let line = if short {
                    format!("`{a}` (technique.flight_shape) to `{b}` (technique.landing_shape)")
                } else {
                    "technique.flight_shape to technique.landing_shape".to_string()
                };
                self.missing(key, &format!("{rule}; the default {line} {detail}"))
            } else {
                let line = if short {
                    format!("from `{a}` to `{b}` it")
                } else {
                    "it".to_string()
                };
                self.invalid(key, show(&v), &format!("{rule}; {line} {detail}"))
            }
        };
        let v = &v;
        let pick: Option<Vec<&NamedShape>> = match v {
            Value::Array(a) if a.len() == 2 => a
                .iter()
                .map(|x| match x {
                    Value::String(n) => shapes.iter().find(|s| &s.name == n),
                    _ => None,
                })
                .collect(),
            _ => None,
        };
        // A flight whose flight shape is its landing shape (a rigid flight)
        // has a one-shape line by default; a given line needs two shapes.
        let [a, b] = match pick.as_deref() {
            Some([a, b]) if a.name != b.name || derived => [(*a).clone(), (*b).clone()],
            _ if derived => {
                let names = default_line.map_or(["", ""], |[a, b]| [a.as_str(), b.as_str()]);
                return Err(refuse(&rule, names, "names a shape not in [body.shapes]"));
            }
            _ => return Err(self.invalid(key, show(v), &rule)),
        };
        let problem_body = ProblemBody {
            model,
            mass_kg: body.mass_kg(),
            height_m,
            shapes,
            touchdown_names: [a.name.clone(), b.name.clone()],
            touchdown: [a.shape, b.shape],
            body,
        };
        let max_foot = toe_m.max(heel_m);
        let (radius_curve, line) =
            crate::problem::line::tabulate(&problem_body, max_foot).map_err(|d| match d {
                LineDefect::NotMonotone([(s0, i0), (s1, i1)]) => refuse(
                    "two shapes with Icm strictly monotone between them",
                    [&a.name, &b.name],
                    &format!(
                        "is not (Icm {} to {} kg m² from s = {} to {})",
                        num(crate::problem::round6(i0)),
                        num(crate::problem::round6(i1)),
                        num(crate::problem::round6(s0)),
                        num(crate::problem::round6(s1)),
                    ),
                ),
                LineDefect::ShortRadius { s, icm_kg_m2, r_m } => refuse(
                    &format!(
                        "shapes whose ankle-to-CM distance r exceeds toe_m and heel_m (max {}) along the line",
                        num(max_foot)
                    ),
                    [&a.name, &b.name],
                    &format!(
                        "has r = {} m at s = {} (Icm {})",
                        num(crate::problem::round6(r_m)),
                        num(crate::problem::round6(s)),
                        num(crate::problem::round6(icm_kg_m2))
                    ),
                ),
                LineDefect::Series => refuse(
                    "two shapes between which the body's Icm and r can be tabulated",
                    [&a.name, &b.name],
                    "did not converge",
                ),
            })?;
        let n = radius_curve.len();
        let gymnast = Gymnast {
            height_m,
            mass_kg: problem_body.mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: radius_curve[0][0],
            inertia_max_kg_m2: radius_curve[n - 1][0],
            radius_curve,
            line,
        };
        Ok((gymnast, problem_body))
    }

    /// `[body.shapes]`: at least two, at most [`limits::SHAPES_MAX`], each
    /// with the three angles inside [`crate::body::JointRanges::HUMAN`].
    fn shapes(&self, t: &Table) -> Result<Vec<crate::problem::NamedShape>, ProblemError> {
        use crate::body::{JointRanges, Shape};
        let key = "body.shapes";
        let rule = format!(
            "a table of 2 to {} named shapes, each {{ hip_flexion_rad, knee_flexion_rad, shoulder_flexion_rad }}",
            limits::SHAPES_MAX
        );
        let table = match t.get("shapes") {
            Some(Value::Table(s)) if s.len() >= 2 && s.len() <= limits::SHAPES_MAX => s,
            Some(v) => return Err(self.invalid(key, show(v), &rule)),
            None => return Err(self.missing(key, &rule)),
        };
        let h = JointRanges::HUMAN;
        let ranges = [
            ("hip_flexion_rad", h.hip),
            ("knee_flexion_rad", h.knee),
            ("shoulder_flexion_rad", h.shoulder),
        ];
        let mut out = Vec::new();
        for (name, v) in table {
            let dotted = format!("{key}.{name}");
            if name.trim().is_empty() || name.chars().count() > limits::SHAPE_NAME_MAX_CHARS {
                return Err(self.invalid(
                    &dotted,
                    "(a shape name)",
                    &format!(
                        "a shape name of 1 to {} characters",
                        limits::SHAPE_NAME_MAX_CHARS
                    ),
                ));
            }
            let Value::Table(st) = v else {
                return Err(self.invalid(&dotted, show(v), &rule));
            };
            self.only(st, &format!("{dotted}."), SHAPE_KEYS)?;
            let mut angles = [0.0; 3];
            for (k, (angle, range)) in ranges.iter().enumerate() {
                let limit = Limit::closed(range.min_rad, range.max_rad, "rad");
                let what = format!(
                    "shape `{name}`: a human {} angle",
                    &angle[..angle.len() - 4]
                );
                angles[k] = self.required(st, &dotted, angle, &what, &limit)?;
            }
            let shape = Shape::new(angles[0], angles[1], angles[2]);
            shape
                .validate(name)
                .map_err(|e| self.invalid(&dotted, show(v), &e.to_string()))?;
            out.push(crate::problem::NamedShape {
                name: name.clone(),
                shape,
            });
        }
        Ok(out)
    }
}

/// Shape names this long together (characters) or shorter are repeated in
/// a touchdown-line refusal; longer ones are named by their keys.
const SHORT_NAMES: usize = 32;
