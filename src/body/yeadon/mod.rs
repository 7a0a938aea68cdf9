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

mod measurements;
mod solids;

use std::f64::consts::PI;

use super::de_leva::ANKLE_HEIGHT_PER_STATURE;
use super::{Body, BodyError, BodySource, Chain, Part, Segment};

pub use measurements::{YeadonMeasurements, MEASUREMENT_NAMES};
use solids::Stack;
pub use solids::{semi_ellipsoid, stadium_solid, SolidProps, Stadium, StadiumSolidFormulas};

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
