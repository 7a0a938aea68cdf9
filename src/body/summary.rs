//! A problem's body as one document: the model, the foot, the standing CM
//! height, every named shape with its `Icm`, `r` and ankle→CM angle, and the
//! segment table. `landing body` prints it (as JSON or a table) and the
//! Python package's `Problem.body()` returns it, so both show the same
//! numbers.

use serde::Serialize;
use thiserror::Error;

use super::{Segment, Shape};
use crate::problem::{BodyModel, Problem};

/// One named shape of `[body.shapes]` and what the body gives in it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShapeSummary {
    /// The shape's name (its TOML key).
    pub name: String,
    /// Hip flexion (rad).
    pub hip_flexion_rad: f64,
    /// Knee flexion (rad).
    pub knee_flexion_rad: f64,
    /// Shoulder flexion (rad).
    pub shoulder_flexion_rad: f64,
    /// Whole-body moment of inertia about the CM (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle joint centre → CM distance (m).
    pub r_m: f64,
    /// Angle from the shank axis to the ankle → CM line (rad, positive with
    /// the CM behind the shank line; module [`crate::body`]).
    pub ankle_cm_angle_rad: f64,
    /// Standing CM height above the floor (m) for a standing (all-zero)
    /// shape; `None` (JSON `null`) for any other.
    pub cm_height_standing_m: Option<f64>,
}

/// The `landing body` document of a problem with a `[body]` section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BodySummary {
    /// The problem's name.
    pub problem: String,
    /// `"de-leva"` or `"yeadon"`.
    pub model: String,
    /// The Yeadon formulas (`"corrected"` or `"yeadon-package"`); `None`
    /// for de Leva.
    pub formulas: Option<String>,
    /// Body mass (kg).
    pub mass_kg: f64,
    /// Where a Yeadon body's mass comes from: `"totalmass"` (the file's
    /// weighed mass, every density scaled to it) or `"densities"`
    /// (Dempster's densities as they are: the file has no `totalmass`, or
    /// one not positive, which the yeadon package reads as "not weighed");
    /// `None` for de Leva.
    pub mass_from: Option<String>,
    /// A Yeadon file's `totalmass` as written (kg, any sign), if it has one.
    pub totalmass_kg: Option<f64>,
    /// Stature (m), when given.
    pub height_m: Option<f64>,
    /// Ankle to toe, horizontal (m).
    pub toe_m: f64,
    /// Ankle to heel, horizontal (m).
    pub heel_m: f64,
    /// Standing CM height above the floor (m).
    pub cm_height_standing_m: f64,
    /// The two touchdown shapes' names (`s = 0` and `s = 1`).
    pub touchdown_shapes: [String; 2],
    /// Every named shape, in the problem's order.
    pub shapes: Vec<ShapeSummary>,
    /// The segment table (one side).
    pub segments: Vec<Segment>,
}

/// The problem gives its gymnast as an inertia range and a radius curve
/// (`[gymnast]`), not as a segmental body.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}: no [body] section: this problem gives its gymnast as an inertia range and a radius curve ([gymnast]), which has no segments or shapes to show (try the built-in paper-gymnast)")]
pub struct NoBody {
    /// The problem's source (path or built-in name).
    pub file: String,
}

/// The body document of `problem`, or [`NoBody`] if it has no `[body]`.
pub fn summary(problem: &Problem) -> Result<BodySummary, NoBody> {
    let Some(pb) = &problem.body else {
        return Err(NoBody {
            file: problem.source.clone(),
        });
    };
    let standing = pb.body.standing_cm_height_m();
    let shapes = pb
        .shapes
        .iter()
        .map(|n| {
            let e = pb.body.evaluate(&n.shape);
            ShapeSummary {
                name: n.name.clone(),
                hip_flexion_rad: n.shape.hip_flexion_rad,
                knee_flexion_rad: n.shape.knee_flexion_rad,
                shoulder_flexion_rad: n.shape.shoulder_flexion_rad,
                icm_kg_m2: e.icm_kg_m2,
                r_m: e.r_m,
                ankle_cm_angle_rad: e.ankle_cm_angle_rad,
                cm_height_standing_m: (n.shape == Shape::STRAIGHT).then_some(standing),
            }
        })
        .collect();
    let (formulas, mass_from, totalmass_kg) = match &pb.model {
        BodyModel::Yeadon {
            formulas,
            totalmass_kg,
            ..
        } => (
            Some(formulas.clone()),
            Some(
                if totalmass_kg.is_some_and(|m| m > 0.0) {
                    "totalmass"
                } else {
                    "densities"
                }
                .to_string(),
            ),
            *totalmass_kg,
        ),
        BodyModel::DeLeva => (None, None, None),
    };
    Ok(BodySummary {
        problem: problem.name.clone(),
        model: pb.model.name().to_string(),
        formulas,
        mass_kg: pb.mass_kg,
        mass_from,
        totalmass_kg,
        height_m: pb.height_m,
        toe_m: problem.gymnast.toe_m,
        heel_m: problem.gymnast.heel_m,
        cm_height_standing_m: standing,
        touchdown_shapes: pb.touchdown_names.clone(),
        shapes,
        segments: pb.body.segments().to_vec(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The built-in paper-gymnast's document: one row per named shape, in
    /// order, each with the body's own `Icm` and `r` for that shape, and the
    /// standing CM height on the standing shape only.
    #[test]
    fn summary_rows_are_the_bodys_evaluations() {
        let problem = Problem::builtin("paper-gymnast").expect("built in");
        let pb = problem.body.as_ref().expect("has a body");
        let s = summary(&problem).expect("a body");
        assert_eq!(s.problem, problem.name);
        assert_eq!(s.shapes.len(), pb.shapes.len());
        for (row, named) in s.shapes.iter().zip(&pb.shapes) {
            let e = pb.body.evaluate(&named.shape);
            assert_eq!(row.name, named.name);
            assert_eq!((row.icm_kg_m2, row.r_m), (e.icm_kg_m2, e.r_m));
            assert_eq!(
                row.cm_height_standing_m.is_some(),
                named.shape == Shape::STRAIGHT
            );
        }
        assert_eq!(s.segments, pb.body.segments());
    }

    /// A curve problem has no body: the error names the file.
    #[test]
    fn a_curve_problem_has_no_body() {
        let problem = Problem::builtin("paper-double").expect("built in");
        let e = summary(&problem).expect_err("no [body]");
        assert!(
            e.to_string().starts_with("paper-double: no [body] section"),
            "{e}"
        );
    }
}
