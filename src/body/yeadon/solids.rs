//! The solids of the Yeadon model: stadia, stadium solids and the head's
//! semi-ellipsoid, with their mass properties (docs/model.md §10.3, §10.4).
//!
//! # Stadia and inconsistent stadia
//!
//! A stadium is a `2t × 2r` rectangle capped by two half-discs of radius
//! `r`: width (medio-lateral) `w = 2t + 2r`, perimeter `p = 4t + 2πr`. From a
//! perimeter and a width, `t = (πw − p)/(2π − 4)`, `r = (p − 2w)/(2π − 4)`;
//! from a depth `d` and width, `r = d/2`, `t = (w − d)/2`. Where a
//! measurement pair gives `t < 0` or `r < 0` (`p/w` outside `[2, π]`) the
//! package, and so this module, replaces the stadium by a circle: of the
//! measured perimeter (perimeter–width input) or of diameter `w`
//! (depth–width input). `r = 0` exactly, and a negative acromion thickness,
//! are errors ([`BodyError::Geometry`](crate::body::BodyError::Geometry)).
//!
//! # Solids, from the cross sections
//!
//! Between two stadia `h` apart, `r` and `t` vary linearly with the height
//! `z = h u`. With the section area `A = 4rt + πr²` and its second moment
//! about the medio-lateral axis `J = 4tr³/3 + πr⁴/4` (`t` across that axis
//! does not enter as a cube: the rectangle is `2r` deep), or, for a stadium
//! turned antero-posterior, `J = 4rt³/3 + πr²t² + 8tr³/3 + πr⁴/4`:
//!
//! ```text
//! m = D h ∫A du,  z_cm = h ∫u A du / ∫A du,
//! I_ml = D h ∫(J + h² u² A) du − m z_cm²          (u from 0 to 1)
//! ```
//!
//! The integrands are polynomials of degree ≤ 4 in `u`, so 3-point
//! Gauss–Legendre is exact. The semi-ellipsoid of base radius `r` and height
//! `h`: `m = ⅔πDr²h`, `z_cm = 3h/8`, `I_ml = πD(2r²h(r² + h²)/15 −
//! 3r²h³/32)`. The tests check each against a numerical integration of the
//! cross sections.
//!
//! # Two defects of the yeadon 2.0.1 package
//!
//! [`StadiumSolidFormulas::YeadonPackage`] reproduces them (to compare with
//! the package's numbers); [`StadiumSolidFormulas::CrossSection`] (the
//! default) does not:
//! 1. A solid between two circles (every thigh, shank, upper-arm and neck
//!    solid) gets its CM measured from the wrong end (`StadiumSolid`
//!    swaps the stadia when the first has `t = 0` and only swaps the CM back
//!    when the second has `t ≠ 0`).
//! 2. Its moment about the medio-lateral axis has the rectangle term
//!    `4rt³/3` in place of `4tr³/3` (the formula `Ix` in
//!    `StadiumSolid.calc_rel_properties`, as its test transcribes Yeadon's
//!    appendix); a stadium turned antero-posterior is unaffected.
//!
//! On `problems/bodies/gymnast-f160.txt` they move the standing CM by 5.6 mm
//! and change `Icm` by 2.7 % (straight) to 1.0 % (tuck).

use std::f64::consts::PI;

use serde::Serialize;

use crate::body::Part;

/// Which stadium-solid formulas to use (module docs, "Two defects").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StadiumSolidFormulas {
    /// Integrals of the cross sections (correct; the default).
    CrossSection,
    /// As the yeadon 2.0.1 package computes them, both defects included.
    YeadonPackage,
}

/// One stadium (a level of the model), m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stadium {
    /// Radius of the end half-discs (m).
    pub radius_m: f64,
    /// Half-length of the straight part (m); 0 for a circle.
    pub thickness_m: f64,
    /// `true` if the long direction is antero-posterior (the heel).
    pub antero_posterior: bool,
}

impl Stadium {
    /// Medio-lateral width `2t + 2r` (antero-posterior length for the heel).
    pub fn width_m(&self) -> f64 {
        2.0 * (self.thickness_m + self.radius_m)
    }

    /// A circle of perimeter `p`.
    pub fn circle(perimeter_m: f64) -> Stadium {
        Stadium {
            radius_m: perimeter_m / (2.0 * PI),
            thickness_m: 0.0,
            antero_posterior: false,
        }
    }

    /// From perimeter and width; a pair with `p/w` outside `[2, π]` becomes
    /// the circle of that perimeter. `r = 0` (`p = 2w`) is `None`.
    pub fn from_perimeter_width(perimeter_m: f64, width_m: f64) -> Option<Stadium> {
        let t = (PI * width_m - perimeter_m) / (2.0 * PI - 4.0);
        let r = (perimeter_m - 2.0 * width_m) / (2.0 * PI - 4.0);
        if r == 0.0 {
            return None;
        }
        if r < 0.0 || t < 0.0 {
            return Some(Stadium::circle(perimeter_m));
        }
        Some(Stadium {
            radius_m: r,
            thickness_m: t,
            antero_posterior: false,
        })
    }

    /// From depth (`2r`) and width; a depth above the width becomes the
    /// circle of diameter `w` (the package's fix for this input). `d = 0` is
    /// `None`.
    pub fn from_depth_width(depth_m: f64, width_m: f64) -> Option<Stadium> {
        let perimeter = 2.0 * width_m + (PI - 2.0) * depth_m;
        let t = (PI * width_m - perimeter) / (2.0 * PI - 4.0);
        let r = (perimeter - 2.0 * width_m) / (2.0 * PI - 4.0);
        if r == 0.0 {
            return None;
        }
        if r < 0.0 || t < 0.0 {
            return Some(Stadium {
                radius_m: width_m / 2.0,
                thickness_m: 0.0,
                antero_posterior: false,
            });
        }
        Some(Stadium {
            radius_m: r,
            thickness_m: t,
            antero_posterior: false,
        })
    }
}

/// Mass properties of one solid: mass, CM distance from its first face
/// along the axis toward the second, moment of inertia about the
/// medio-lateral axis through its CM.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolidProps {
    /// Mass (kg).
    pub mass_kg: f64,
    /// CM distance from the first face (m).
    pub cm_m: f64,
    /// Moment of inertia about the medio-lateral axis through the CM (kg m²).
    pub i_ml_kg_m2: f64,
}

/// Stadium solid from `first` to `second`, `height_m` apart, of density
/// `density_kg_m3` (module docs). Antero-posterior if either stadium is.
pub fn stadium_solid(
    first: Stadium,
    second: Stadium,
    height_m: f64,
    density_kg_m3: f64,
    formulas: StadiumSolidFormulas,
) -> SolidProps {
    let ap = first.antero_posterior || second.antero_posterior;
    let package = formulas == StadiumSolidFormulas::YeadonPackage;
    // 3-point Gauss–Legendre on [0, 1].
    let g = (0.6f64).sqrt() / 2.0;
    let nodes = [0.5 - g, 0.5, 0.5 + g];
    let weights = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];
    let h = height_m;
    let (mut a0, mut a1, mut i0) = (0.0, 0.0, 0.0);
    for (u, w) in nodes.iter().zip(weights.iter()) {
        let r = first.radius_m + (second.radius_m - first.radius_m) * u;
        let t = first.thickness_m + (second.thickness_m - first.thickness_m) * u;
        let area = 4.0 * r * t + PI * r * r;
        let j = if ap {
            4.0 * r * t.powi(3) / 3.0
                + PI * r * r * t * t
                + 8.0 * t * r.powi(3) / 3.0
                + PI * r.powi(4) / 4.0
        } else if package {
            4.0 * r * t.powi(3) / 3.0 + PI * r.powi(4) / 4.0
        } else {
            4.0 * t * r.powi(3) / 3.0 + PI * r.powi(4) / 4.0
        };
        a0 += w * area;
        a1 += w * u * area;
        i0 += w * (j + h * h * u * u * area);
    }
    let mass_kg = density_kg_m3 * h * a0;
    let cm = h * a1 / a0;
    let i_ml_kg_m2 = density_kg_m3 * h * i0 - mass_kg * cm * cm;
    let both_circles = first.thickness_m == 0.0 && second.thickness_m == 0.0;
    SolidProps {
        mass_kg,
        cm_m: if package && both_circles { h - cm } else { cm },
        i_ml_kg_m2,
    }
}

/// Semi-ellipsoid on a circular base of radius `base_radius_m`, height
/// `height_m` (the head cap); CM measured from the base.
pub fn semi_ellipsoid(base_radius_m: f64, height_m: f64, density_kg_m3: f64) -> SolidProps {
    let (r, h, d) = (base_radius_m, height_m, density_kg_m3);
    SolidProps {
        mass_kg: d * 2.0 / 3.0 * PI * r * r * h,
        cm_m: 3.0 / 8.0 * h,
        i_ml_kg_m2: d
            * PI
            * (2.0 / 15.0 * r * r * h * (r * r + h * h) - 3.0 / 32.0 * r * r * h.powi(3)),
    }
}

/// A chain of solids along one axis: each solid's part (CM along the axis
/// from the chain's origin, own inertia), for `count` identical limbs.
pub(super) struct Stack {
    pub(super) parts: Vec<Part>,
}

impl Stack {
    pub(super) fn push(&mut self, start_m: f64, props: SolidProps, count: f64) {
        self.parts.push(Part {
            mass_kg: count * props.mass_kg,
            along_m: start_m + props.cm_m,
            forward_m: 0.0,
            i_kg_m2: count * props.i_ml_kg_m2,
        });
    }
}
