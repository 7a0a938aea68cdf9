//! A problem's segmental body (`[body]`, project issue 8): the body, its
//! named shapes and the touchdown line between two of them.
//!
//! The touchdown configuration is a point `s ∈ [0, 1]` on the straight line
//! in joint space from `touchdown_shapes[0]` (`s = 0`) to
//! `touchdown_shapes[1]` (`s = 1`). Along it `Icm(s)` must be strictly
//! monotone (checked at [`TABLE_POINTS`] evenly spaced `s`, ends included);
//! the gymnast's `inertia_min/max` are its ends and `radius_curve` is a
//! dense table of `(Icm(s_k), r(s_k))` sorted by `Icm`, so `window`, `plan`,
//! `compare` and `report` use the body through [`super::Gymnast::radius_m`]
//! unchanged. Between the nodes `r(Icm)` is the exact body's: the nodes
//! also hold the derivatives in `s`, and [`super::RadiusLine`] interpolates
//! in `s` and solves for `s(Icm)` (within [`super::RADIUS_LINE_ERROR_M`],
//! tested on the built-in and example bodies), so that the landing model
//! and the flight, which lands on the exact body, agree. A rigid flight's
//! default line is one shape: one node, `Imin = Imax`.

use serde::Serialize;

use crate::body::{Body, Shape, ShapeInertia};

/// Points of the touchdown table in `s` (ends included).
pub const TABLE_POINTS: usize = 2049;

/// A named shape of `[body.shapes]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NamedShape {
    /// The user's name (the TOML key).
    pub name: String,
    /// The three angles.
    pub shape: Shape,
}

/// The touchdown shape at one `Icm`: where it lies on the touchdown line
/// and its three angles (rad). Serialised as `{"s", "hip_flexion_rad",
/// "knee_flexion_rad", "shoulder_flexion_rad"}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TouchdownShape {
    /// Position on the line, 0 at `touchdown_shapes[0]`, 1 at `[1]`.
    pub s: f64,
    /// Hip flexion (rad).
    pub hip_flexion_rad: f64,
    /// Knee flexion (rad).
    pub knee_flexion_rad: f64,
    /// Shoulder flexion (rad).
    pub shoulder_flexion_rad: f64,
}

impl TouchdownShape {
    /// The three angles as a [`Shape`].
    pub fn shape(&self) -> Shape {
        Shape::new(
            self.hip_flexion_rad,
            self.knee_flexion_rad,
            self.shoulder_flexion_rad,
        )
    }
}

/// Which model built the body, as the problem file names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum BodyModel {
    /// `model = "de-leva"`.
    DeLeva,
    /// `model = "yeadon"`, with the measurement file as given and as resolved.
    Yeadon {
        /// `measurements` as written in the problem file.
        measurements: String,
        /// `formulas`: `"corrected"` (default) or `"yeadon-package"`.
        formulas: String,
        /// The file's `totalmass` as written (kg, any sign; `None` if
        /// absent): densities scaled to it when positive, used as they are
        /// otherwise ([`crate::body::yeadon`], "`totalmass`").
        totalmass_kg: Option<f64>,
    },
}

impl BodyModel {
    /// `"de-leva"` or `"yeadon"`.
    pub fn name(&self) -> &'static str {
        match self {
            BodyModel::DeLeva => "de-leva",
            BodyModel::Yeadon { .. } => "yeadon",
        }
    }
}

/// A problem's body: the segment model, its named shapes and the touchdown
/// line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProblemBody {
    /// The model.
    pub model: BodyModel,
    /// Body mass (kg): the model's.
    pub mass_kg: f64,
    /// Stature (m): given (de Leva) or informational (Yeadon, if given).
    pub height_m: Option<f64>,
    /// Every `[body.shapes]` entry, in the file's order (TOML keys sorted).
    pub shapes: Vec<NamedShape>,
    /// The names of the two touchdown shapes (`strategy.touchdown_shapes`).
    pub touchdown_names: [String; 2],
    /// Their angles.
    pub touchdown: [Shape; 2],
    /// The segment model.
    #[serde(skip)]
    pub body: Body,
}

impl ProblemBody {
    /// The shape at `s` on the touchdown line (not clamped).
    pub fn shape_at(&self, s: f64) -> Shape {
        let [a, b] = self.touchdown;
        let l = |x: f64, y: f64| x + s * (y - x);
        Shape::new(
            l(a.hip_flexion_rad, b.hip_flexion_rad),
            l(a.knee_flexion_rad, b.knee_flexion_rad),
            l(a.shoulder_flexion_rad, b.shoulder_flexion_rad),
        )
    }

    /// The point of the touchdown line nearest `shape` in joint space: its
    /// `s` (in `[0, 1]`) and the largest of the three angle differences
    /// there (rad). A one-shape line is its only point, `s = 0`.
    pub fn nearest_on_line(&self, shape: &Shape) -> (f64, f64) {
        let [a, b] = self.touchdown.map(|x| x.angles_rad());
        let p = shape.angles_rad();
        let ab: [f64; 3] = std::array::from_fn(|i| b[i] - a[i]);
        let ap: [f64; 3] = std::array::from_fn(|i| p[i] - a[i]);
        let len2: f64 = ab.iter().map(|x| x * x).sum();
        let along: f64 = ab.iter().zip(&ap).map(|(x, y)| x * y).sum();
        let s = if len2 > 0.0 {
            (along / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let on = self.shape_at(s).angles_rad();
        let off = (0..3).map(|i| (on[i] - p[i]).abs()).fold(0.0, f64::max);
        (s, off)
    }

    /// Whether the line has one shape (a rigid flight's, issue 23 item 12).
    pub fn one_shape(&self) -> bool {
        self.touchdown[0] == self.touchdown[1]
    }

    /// Exact body evaluation at `s`.
    pub fn evaluate_at(&self, s: f64) -> ShapeInertia {
        self.body.evaluate(&self.shape_at(s))
    }

    /// The touchdown shape whose `Icm` is `icm_kg_m2` (clamped to the line's
    /// range) for `gymnast` the problem's (its `radius_curve` and
    /// [`super::RadiusLine`]): `s` solved on the line's interpolant, so that
    /// the exact body's `Icm` there is `icm_kg_m2` to rounding (s = 0 on a
    /// one-shape line). `None` for NaN.
    pub fn touchdown_shape(
        &self,
        gymnast: &super::Gymnast,
        icm_kg_m2: f64,
    ) -> Option<TouchdownShape> {
        let curve = &gymnast.radius_curve;
        let (first, last) = (curve.first()?, curve.last()?);
        if icm_kg_m2.is_nan() {
            return None;
        }
        let s = match &gymnast.line {
            Some(line) => {
                let nodes = line.s_nodes();
                if icm_kg_m2 <= first[0] {
                    *nodes.first()?
                } else if icm_kg_m2 >= last[0] {
                    *nodes.last()?
                } else {
                    line.locate(curve, icm_kg_m2).0
                }
            }
            // A one-shape line: its only point.
            None => 0.0,
        }
        .clamp(0.0, 1.0);
        let shape = self.shape_at(s);
        Some(TouchdownShape {
            s,
            hip_flexion_rad: shape.hip_flexion_rad,
            knee_flexion_rad: shape.knee_flexion_rad,
            shoulder_flexion_rad: shape.shoulder_flexion_rad,
        })
    }
}

/// The body drawn for a touchdown at `Icm`: the problem's own, or, for a
/// problem without a body, the built-in `paper-gymnast`'s de Leva body at
/// the shape of its touchdown line whose `Icm` is nearest (illustrative).
#[derive(Debug, Clone)]
pub struct Posture {
    /// The body drawn.
    pub body: Body,
    /// Its shape.
    pub shape: Shape,
    /// `true` when the body is `paper-gymnast`'s stand-in, not the problem's.
    pub illustrative: bool,
}

impl super::Problem {
    /// The body and shape to draw for a touchdown at `icm_kg_m2` (see
    /// `Posture`); `None` only for a NaN `Icm`.
    pub fn posture(&self, icm_kg_m2: f64) -> Option<Posture> {
        if let Some(b) = &self.body {
            let t = self.touchdown_shape(icm_kg_m2)?;
            return Some(Posture {
                body: b.body.clone(),
                shape: t.shape(),
                illustrative: false,
            });
        }
        let stand_in = super::Problem::builtin("paper-gymnast")?;
        let t = stand_in.touchdown_shape(icm_kg_m2)?;
        let body = stand_in.body?.body;
        Some(Posture {
            body,
            shape: t.shape(),
            illustrative: true,
        })
    }
}
