//! Yeadon (1990): body segment parameters from 95 anthropometric
//! measurements.
//!
//! Yeadon M.R. (1990). The simulation of aerial movement II: a mathematical
//! inertia model of the human body. J Biomech 23(1):67–74. The body is 39
//! stadium solids and one semi-ellipsoid (the head cap), each of uniform
//! density. We follow the `yeadon` Python package (BSD-3-Clause,
//! github.com/chrisdembia/yeadon, version 2.0.1) in every modelling choice:
//! its measurement-file format, Dempster's densities (its default set), the
//! levels and solids, left and right limbs averaged (its default
//! `symmetric=True`), the acromion stadium from the shoulder stadium
//! (`r = 0.57 r_Ls4`, `t = w_Ls4/2 − r`), the hip circle `Lj0` of radius
//! `½ √(r_Ls0 w_Ls0)`, the heel stadium turned antero-posterior, and the
//! foot lying along the shank (Yeadon's geometry). The ankle joint centre is
//! on the leg axis at level 5 (`Lj5L` from the hip).
//! Yeadon's inputs include no ankle height above the floor; for the
//! standing CM height and the touchdown figure we take Drillis & Contini's
//! 0.039 of stature, the stature estimated as ankle-to-vertex / 0.961.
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
//! are errors ([`BodyError::Geometry`]).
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
//!
//! # `totalmass`
//!
//! Exactly as the package: when `totalmass` is present and positive, every
//! density is multiplied by `totalmass / m`, `m` the model's mass with
//! Dempster's densities, so the body weighs `totalmass` and every mass and
//! moment of inertia scales by that ratio (the CM does not move). When it
//! is absent or not positive (the package's template writes `-1` and
//! documents a value not above 0 as "not weighed"), the densities are used
//! as they are, and `landing body` says so (it is not refused: a file made
//! for the package must load here the same). `totalmass` is in kg and not converted
//! by `measurementconversionfactor`.

use std::f64::consts::PI;
use std::path::Path;

use serde::Serialize;

use super::de_leva::ANKLE_HEIGHT_PER_STATURE;
use super::{Body, BodyError, BodySource, Chain, Part, Segment};

/// The 95 measurement names, in the package's order (`Human.measnames`).
pub const MEASUREMENT_NAMES: [&str; 95] = [
    "Ls1L", "Ls2L", "Ls3L", "Ls4L", "Ls5L", "Ls6L", "Ls7L", "Ls8L", "Ls0p", "Ls1p", "Ls2p", "Ls3p",
    "Ls5p", "Ls6p", "Ls7p", "Ls0w", "Ls1w", "Ls2w", "Ls3w", "Ls4w", "Ls4d", "La2L", "La3L", "La4L",
    "La5L", "La6L", "La7L", "La0p", "La1p", "La2p", "La3p", "La4p", "La5p", "La6p", "La7p", "La4w",
    "La5w", "La6w", "La7w", "Lb2L", "Lb3L", "Lb4L", "Lb5L", "Lb6L", "Lb7L", "Lb0p", "Lb1p", "Lb2p",
    "Lb3p", "Lb4p", "Lb5p", "Lb6p", "Lb7p", "Lb4w", "Lb5w", "Lb6w", "Lb7w", "Lj1L", "Lj3L", "Lj4L",
    "Lj5L", "Lj6L", "Lj8L", "Lj9L", "Lj1p", "Lj2p", "Lj3p", "Lj4p", "Lj5p", "Lj6p", "Lj7p", "Lj8p",
    "Lj9p", "Lj8w", "Lj9w", "Lj6d", "Lk1L", "Lk3L", "Lk4L", "Lk5L", "Lk6L", "Lk8L", "Lk9L", "Lk1p",
    "Lk2p", "Lk3p", "Lk4p", "Lk5p", "Lk6p", "Lk7p", "Lk8p", "Lk9p", "Lk8w", "Lk9w", "Lk6d",
];

/// Segment densities (kg/m³): Dempster's set as the yeadon package gives it
/// (`Human.segmental_densities['Dempster']`, "from Yeadon 1990-ii").
pub mod density {
    /// Head and neck.
    pub const HEAD_NECK: f64 = 1110.0;
    /// Shoulders (solid s4).
    pub const SHOULDERS: f64 = 1040.0;
    /// Thorax (s2, s3).
    pub const THORAX: f64 = 920.0;
    /// Abdomen and pelvis (s0, s1).
    pub const ABDOMEN_PELVIS: f64 = 1010.0;
    /// Upper arm.
    pub const UPPER_ARM: f64 = 1070.0;
    /// Forearm.
    pub const FOREARM: f64 = 1130.0;
    /// Hand.
    pub const HAND: f64 = 1160.0;
    /// Thigh.
    pub const THIGH: f64 = 1050.0;
    /// Lower leg.
    pub const LOWER_LEG: f64 = 1090.0;
    /// Foot.
    pub const FOOT: f64 = 1100.0;
}

/// Which stadium-solid formulas to use (module docs, "Two defects").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StadiumSolidFormulas {
    /// Integrals of the cross sections (correct; the default).
    CrossSection,
    /// As the yeadon 2.0.1 package computes them, both defects included.
    YeadonPackage,
}

/// A validated measurement file: the 95 measurements in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct YeadonMeasurements {
    file: String,
    conversion_factor: f64,
    total_mass_kg: Option<f64>,
    total_mass_written_kg: Option<f64>,
    values_m: [f64; 95],
}

/// The `measurementconversionfactor`s allowed (metres per unit): from
/// tenths of a millimetre to metres.
const CONVERSION_FACTOR: std::ops::RangeInclusive<f64> = 1e-4..=1.0;

/// The longest measurement allowed once converted (m): no length,
/// perimeter or width of a human body comes near it.
const MEASUREMENT_MAX_M: f64 = 3.0;

fn index_of(name: &str) -> Option<usize> {
    MEASUREMENT_NAMES.iter().position(|n| *n == name)
}

impl YeadonMeasurements {
    /// Parses a measurement file's text. `file_label` names the file in
    /// errors. Lines are `key: value` (or `key = value`); `#` starts a
    /// comment. Required: `measurementconversionfactor` (metres per unit of
    /// the file, in [1e-4, 1]) and all 95 measurements (finite, > 0, at most
    /// 3 m once converted); optional:
    /// `totalmass` (kg; used only when > 0, module docs). Unknown and
    /// repeated keys are errors.
    pub fn from_text(text: &str, file_label: &str) -> Result<Self, BodyError> {
        let file = || file_label.to_owned();
        let mut raw: [Option<f64>; 95] = [None; 95];
        let mut conversion: Option<f64> = None;
        let mut total_mass: Option<f64> = None;
        for (i, full_line) in text.lines().enumerate() {
            let line_no = i + 1;
            let line = full_line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let Some(split) = line.find([':', '=']) else {
                return Err(BodyError::Syntax {
                    file: file(),
                    line: line_no,
                    text: full_line.to_owned(),
                });
            };
            let key = line[..split].trim();
            let value_text = line[split + 1..].trim();
            let slot: &mut Option<f64> = match key {
                "measurementconversionfactor" => &mut conversion,
                "totalmass" => &mut total_mass,
                _ => match index_of(key) {
                    Some(k) => &mut raw[k],
                    None => {
                        return Err(BodyError::UnknownKey {
                            file: file(),
                            line: line_no,
                            key: key.to_owned(),
                        })
                    }
                },
            };
            if slot.is_some() {
                return Err(BodyError::DuplicateKey {
                    file: file(),
                    line: line_no,
                    key: key.to_owned(),
                });
            }
            let value: f64 = value_text.parse().map_err(|_| BodyError::NotANumber {
                file: file(),
                line: line_no,
                key: key.to_owned(),
                value: value_text.to_owned(),
            })?;
            let bad = |allowed| BodyError::BadValue {
                file: file(),
                key: key.to_owned(),
                value,
                allowed,
            };
            if !value.is_finite() {
                return Err(bad("a finite number"));
            }
            if key == "measurementconversionfactor" && !CONVERSION_FACTOR.contains(&value) {
                return Err(bad("metres per unit of the file, in [0.0001, 1] (1 for metres, 0.01 for centimetres, 0.001 for millimetres)"));
            }
            if key != "totalmass" && value <= 0.0 {
                return Err(bad("a positive length"));
            }
            *slot = Some(value);
        }
        let conversion_factor = conversion.ok_or_else(|| BodyError::MissingKey {
            file: file(),
            key: "measurementconversionfactor".to_owned(),
            allowed: "metres per unit of the file (1 for metres, 0.01 for centimetres)",
        })?;
        let mut values_m = [0.0; 95];
        for (k, v) in raw.iter().enumerate() {
            let value = v.ok_or_else(|| BodyError::MissingKey {
                file: file(),
                key: MEASUREMENT_NAMES[k].to_owned(),
                allowed: "all 95 of Yeadon's measurements are required",
            })?;
            values_m[k] = value * conversion_factor;
            if values_m[k] > MEASUREMENT_MAX_M {
                return Err(BodyError::BadValue {
                    file: file(),
                    key: MEASUREMENT_NAMES[k].to_owned(),
                    value,
                    allowed: "a length of at most 3 m once multiplied by measurementconversionfactor (no length, perimeter or width of a human body is longer)",
                });
            }
        }
        Ok(YeadonMeasurements {
            file: file_label.to_owned(),
            conversion_factor,
            total_mass_kg: total_mass.filter(|m| *m > 0.0),
            total_mass_written_kg: total_mass,
            values_m,
        })
    }

    /// Reads and parses a measurement file (the path as the caller resolved
    /// it; errors name it as displayed).
    pub fn from_file(path: &Path) -> Result<Self, BodyError> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| BodyError::Read {
            file: label.clone(),
            reason: e.to_string(),
        })?;
        Self::from_text(&text, &label)
    }

    /// The file label.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Metres per unit of the file.
    pub fn conversion_factor(&self) -> f64 {
        self.conversion_factor
    }

    /// The weighed mass the densities are scaled to, if given and positive (kg).
    pub fn total_mass_kg(&self) -> Option<f64> {
        self.total_mass_kg
    }

    /// `totalmass` as the file writes it, whatever its sign (`None` if
    /// absent): a value not positive is the package's "not weighed" (its
    /// template writes `-1`), so the densities are used as they are, and
    /// the body's summary says so.
    pub fn total_mass_written_kg(&self) -> Option<f64> {
        self.total_mass_written_kg
    }

    /// Measurement `name` in metres, as in the file (not averaged), or
    /// `None` for an unknown name.
    pub fn get_m(&self, name: &str) -> Option<f64> {
        index_of(name).map(|k| self.values_m[k])
    }

    /// Measurement `name` (a left-limb or torso name) averaged with its
    /// right-limb partner (`La…`↔`Lb…`, `Lj…`↔`Lk…`), as the package does.
    fn sym(&self, name: &str) -> f64 {
        let own = self.get_m(name).unwrap_or(f64::NAN);
        let partner = match name.get(..2) {
            Some("La") => format!("Lb{}", &name[2..]),
            Some("Lj") => format!("Lk{}", &name[2..]),
            _ => return own,
        };
        0.5 * (own + self.get_m(&partner).unwrap_or(f64::NAN))
    }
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
struct Stack {
    parts: Vec<Part>,
}

impl Stack {
    fn push(&mut self, start_m: f64, props: SolidProps, count: f64) {
        self.parts.push(Part {
            mass_kg: count * props.mass_kg,
            along_m: start_m + props.cm_m,
            forward_m: 0.0,
            i_kg_m2: count * props.i_ml_kg_m2,
        });
    }
}

/// Builds the body (module docs).
pub(crate) fn build(
    m: &YeadonMeasurements,
    formulas: StadiumSolidFormulas,
) -> Result<Body, BodyError> {
    let file = || m.file.clone();
    let s = |name: &str| m.sym(name);
    let geometry = |key: &str, value: f64, reason: &str| BodyError::Geometry {
        file: file(),
        key: key.to_owned(),
        value,
        reason: reason.to_owned(),
    };
    let pw = |p: &str, w: &str| {
        Stadium::from_perimeter_width(s(p), s(w)).ok_or_else(|| {
            geometry(
                p,
                s(p),
                &format!("perimeter exactly twice the width `{w}` gives a stadium of radius 0"),
            )
        })
    };
    // Levels must increase along each chain: (key, level, previous level).
    let increasing = |levels: &[(&str, f64)]| -> Result<(), BodyError> {
        for pair in levels.windows(2) {
            if pair[1].1 <= pair[0].1 {
                return Err(geometry(
                    pair[1].0,
                    pair[1].1,
                    &format!(
                        "must be beyond `{}` ({} m) on its chain",
                        pair[0].0,
                        crate::fmt::num(pair[0].1)
                    ),
                ));
            }
        }
        Ok(())
    };

    // Torso levels from the hip (Ls6L.. are from the acromion Ls5).
    let z = [
        0.0,
        s("Ls1L"),
        s("Ls2L"),
        s("Ls3L"),
        s("Ls4L"),
        s("Ls5L"),
        s("Ls5L") + s("Ls6L"),
        s("Ls5L") + s("Ls7L"),
        s("Ls5L") + s("Ls8L"),
    ];
    let names = [
        "Ls0", "Ls1L", "Ls2L", "Ls3L", "Ls4L", "Ls5L", "Ls6L", "Ls7L", "Ls8L",
    ];
    increasing(
        &names
            .iter()
            .copied()
            .zip(z.iter().copied())
            .collect::<Vec<_>>(),
    )?;
    let ls0 = pw("Ls0p", "Ls0w")?;
    let ls1 = pw("Ls1p", "Ls1w")?;
    let ls2 = pw("Ls2p", "Ls2w")?;
    let ls3 = pw("Ls3p", "Ls3w")?;
    let ls4 = Stadium::from_depth_width(s("Ls4d"), s("Ls4w"))
        .ok_or_else(|| geometry("Ls4d", s("Ls4d"), "depth gives radius 0"))?;
    let acromion_r = 0.57 * ls4.radius_m;
    let acromion_t = ls4.width_m() / 2.0 - acromion_r;
    if acromion_t < 0.0 {
        return Err(geometry(
            "Ls4w",
            s("Ls4w"),
            "the acromion stadium (r = 0.57 r_Ls4, t = w_Ls4/2 − r) has negative thickness",
        ));
    }
    let ls5 = Stadium {
        radius_m: acromion_r,
        thickness_m: acromion_t,
        antero_posterior: false,
    };
    let neck = Stadium::circle(s("Ls5p"));
    let ls6 = Stadium::circle(s("Ls6p"));
    let ls7 = Stadium::circle(s("Ls7p"));
    let f = formulas;
    let mut torso = Stack { parts: Vec::new() };
    use density as dn;
    torso.push(
        z[0],
        stadium_solid(ls0, ls1, z[1] - z[0], dn::ABDOMEN_PELVIS, f),
        1.0,
    );
    torso.push(
        z[1],
        stadium_solid(ls1, ls2, z[2] - z[1], dn::ABDOMEN_PELVIS, f),
        1.0,
    );
    torso.push(
        z[2],
        stadium_solid(ls2, ls3, z[3] - z[2], dn::THORAX, f),
        1.0,
    );
    torso.push(
        z[3],
        stadium_solid(ls3, ls4, z[4] - z[3], dn::THORAX, f),
        1.0,
    );
    torso.push(
        z[4],
        stadium_solid(ls4, ls5, z[5] - z[4], dn::SHOULDERS, f),
        1.0,
    );
    torso.push(
        z[5],
        stadium_solid(neck, ls6, z[6] - z[5], dn::HEAD_NECK, f),
        1.0,
    );
    torso.push(
        z[6],
        stadium_solid(ls6, ls7, z[7] - z[6], dn::HEAD_NECK, f),
        1.0,
    );
    torso.push(
        z[7],
        semi_ellipsoid(ls7.radius_m, z[8] - z[7], dn::HEAD_NECK),
        1.0,
    );

    // Arm levels from the shoulder (La5L.. from the wrist La4).
    let a = [
        0.0,
        0.5 * s("La2L"),
        s("La2L"),
        s("La3L"),
        s("La4L"),
        s("La4L") + s("La5L"),
        s("La4L") + s("La6L"),
        s("La4L") + s("La7L"),
    ];
    let names = ["La0", "La1", "La2L", "La3L", "La4L", "La5L", "La6L", "La7L"];
    increasing(
        &names
            .iter()
            .copied()
            .zip(a.iter().copied())
            .collect::<Vec<_>>(),
    )?;
    let la = [
        Stadium::circle(s("La0p")),
        Stadium::circle(s("La1p")),
        Stadium::circle(s("La2p")),
        Stadium::circle(s("La3p")),
        pw("La4p", "La4w")?,
        pw("La5p", "La5w")?,
        pw("La6p", "La6w")?,
        pw("La7p", "La7w")?,
    ];
    let arm_density = [
        dn::UPPER_ARM,
        dn::UPPER_ARM,
        dn::FOREARM,
        dn::FOREARM,
        dn::HAND,
        dn::HAND,
        dn::HAND,
    ];
    let mut upper_arm = Stack { parts: Vec::new() };
    let mut forearm = Stack { parts: Vec::new() };
    for i in 0..7 {
        let props = stadium_solid(la[i], la[i + 1], a[i + 1] - a[i], arm_density[i], f);
        if i < 2 {
            upper_arm.push(a[i], props, 2.0);
        } else {
            forearm.push(a[i], props, 2.0);
        }
    }

    // Leg levels from the hip (Lj6L.. from the ankle Lj5).
    let ankle = s("Lj5L");
    let l = [
        0.0,
        s("Lj1L"),
        0.5 * (s("Lj1L") + s("Lj3L")),
        s("Lj3L"),
        s("Lj4L"),
        ankle,
        ankle + s("Lj6L"),
        ankle + 0.5 * (s("Lj6L") + s("Lj8L")),
        ankle + s("Lj8L"),
        ankle + s("Lj9L"),
    ];
    let names = [
        "Lj0", "Lj1L", "Lj2", "Lj3L", "Lj4L", "Lj5L", "Lj6L", "Lj7", "Lj8L", "Lj9L",
    ];
    increasing(
        &names
            .iter()
            .copied()
            .zip(l.iter().copied())
            .collect::<Vec<_>>(),
    )?;
    let hip_circle_r = 0.5 * (ls0.radius_m * ls0.width_m()).abs().sqrt();
    let mut heel = pw("Lj6p", "Lj6d")?;
    heel.antero_posterior = true;
    let lj = [
        Stadium::circle(2.0 * PI * hip_circle_r),
        Stadium::circle(s("Lj1p")),
        Stadium::circle(s("Lj2p")),
        Stadium::circle(s("Lj3p")),
        Stadium::circle(s("Lj4p")),
        Stadium::circle(s("Lj5p")),
        heel,
        Stadium::circle(s("Lj7p")),
        pw("Lj8p", "Lj8w")?,
        pw("Lj9p", "Lj9w")?,
    ];
    let leg_density = [
        dn::THIGH,
        dn::THIGH,
        dn::THIGH,
        dn::LOWER_LEG,
        dn::LOWER_LEG,
        dn::FOOT,
        dn::FOOT,
        dn::FOOT,
        dn::FOOT,
    ];
    let knee = l[3];
    let mut thigh = Stack { parts: Vec::new() };
    let mut shank = Stack { parts: Vec::new() };
    for i in 0..9 {
        let props = stadium_solid(lj[i], lj[i + 1], l[i + 1] - l[i], leg_density[i], f);
        if i < 3 {
            thigh.push(l[i], props, 2.0);
        } else {
            shank.push(l[i] - knee, props, 2.0);
        }
    }

    let trunk_part = Part::combine(&torso.parts);
    let thighs = Part::combine(&thigh.parts);
    let shanks = Part::combine(&shank.parts);
    let upper_arms = Part::combine(&upper_arm.parts);
    let forearms = Part::combine(&forearm.parts);
    let arms = Part::combine(&[upper_arms, forearms]);
    let mass = trunk_part.mass_kg + thighs.mass_kg + shanks.mass_kg + arms.mass_kg;
    let k = m.total_mass_kg.map_or(1.0, |total| total / mass);
    let [trunk_part, thighs, shanks, arms, upper_arms, forearms] =
        [trunk_part, thighs, shanks, arms, upper_arms, forearms].map(|p| p.scaled(k));

    let chain = Chain {
        trunk: trunk_part,
        thighs,
        shanks,
        arms,
        thigh_length_m: knee,
        shank_length_m: ankle - knee,
        shoulder_m: [0.0, z[4]],
        head_top_m: [0.0, z[8]],
        elbow_m: a[2],
        hand_end_m: a[7],
        toe_m: [l[9] - knee, 0.0],
        heel_m: [l[6] - knee, 0.0],
    };
    let seg = |name: &'static str,
               count: f64,
               p: &Part,
               origin: &'static str,
               end: &'static str,
               length_m: f64,
               start_m: f64| Segment {
        name,
        count: count as u32,
        mass_kg: p.mass_kg / count,
        length_m,
        origin,
        end,
        cm_from_origin_m: p.along_m - start_m,
        gyration_m: (p.i_kg_m2 / p.mass_kg).sqrt(),
    };
    let segments = vec![
        seg(
            "trunk+head",
            1.0,
            &trunk_part,
            "hip joint centre (Ls0)",
            "top of head (Ls8)",
            z[8],
            0.0,
        ),
        seg(
            "upper arm",
            2.0,
            &upper_arms,
            "shoulder joint centre (La0)",
            "elbow joint centre (La2)",
            a[2],
            0.0,
        ),
        seg(
            "forearm+hand",
            2.0,
            &forearms,
            "elbow joint centre (La2)",
            "fingernails (La7)",
            a[7] - a[2],
            a[2],
        ),
        seg(
            "thigh",
            2.0,
            &thighs,
            "hip joint centre (Lj0)",
            "knee joint centre (Lj3)",
            knee,
            0.0,
        ),
        seg(
            "shank+foot",
            2.0,
            &shanks,
            "knee joint centre (Lj3)",
            "toe nails (Lj9)",
            l[9] - knee,
            0.0,
        ),
    ];
    // No ankle height among Yeadon's inputs: 0.039 of a stature estimated
    // as ankle-to-vertex / (1 − 0.039) (Drillis & Contini's proportion, as
    // for de Leva).
    let ankle_to_vertex = ankle + z[8];
    let ankle_height_m =
        ANKLE_HEIGHT_PER_STATURE * ankle_to_vertex / (1.0 - ANKLE_HEIGHT_PER_STATURE);
    Ok(Body::from_chain(
        BodySource::Yeadon {
            file: m.file.clone(),
            formulas,
        },
        segments,
        chain,
        ankle_height_m,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limbs_are_averaged_with_their_partner() {
        // Units of 1/32 m (exact in binary, so the averages are exact), the
        // largest value 95/32 m inside the 3 m bound.
        let mut text = String::from("measurementconversionfactor: 0.03125\n");
        for (k, name) in MEASUREMENT_NAMES.iter().enumerate() {
            text.push_str(&format!("{name}: {}\n", 1.0 + k as f64));
        }
        let m = YeadonMeasurements::from_text(&text, "t").expect("valid");
        // La2L is index 21, Lb2L index 39; Lj1L 57, Lk1L 76; Ls1L 0.
        assert_eq!(m.sym("La2L"), 0.5 * (22.0 + 40.0) / 32.0);
        assert_eq!(m.sym("Lj1L"), 0.5 * (58.0 + 77.0) / 32.0);
        assert_eq!(m.sym("Ls1L"), 1.0 / 32.0);
    }

    #[test]
    fn conversion_factor_applies_to_lengths_not_to_totalmass() {
        let mut text = String::from("measurementconversionfactor = 0.01\ntotalmass = 50 # kg\n");
        for name in MEASUREMENT_NAMES {
            text.push_str(&format!("{name} = 10\n"));
        }
        let m = YeadonMeasurements::from_text(&text, "t").expect("valid");
        assert_eq!(m.total_mass_kg(), Some(50.0));
        assert!((m.get_m("Lj5p").unwrap_or(0.0) - 0.1).abs() < 1e-15);
    }
}
