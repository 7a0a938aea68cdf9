//! de Leva (1996): body segment parameters from sex, mass and stature.
//!
//! de Leva P. (1996). Adjustments to Zatsiorsky–Seluyanov's segment inertia
//! parameters. J Biomech 29(9):1223–1230, **Table 4**: segment mass (% of
//! body mass), longitudinal CM position (% of segment length from the first
//! end point), sagittal radius of gyration (% of segment length) and mean
//! segment length, for males (mean stature 1.741 m) and females (1.735 m).
//!
//! The rows kept ([`DE_LEVA_FEMALE`], [`DE_LEVA_MALE`]) form one chain from
//! the vertex to the ankle: head VERT–CERV and trunk CERV–MIDH (the table's
//! alternative end points, lower half), thigh HJC–KJC, shank KJC–LMAL, and
//! upper arm SJC–EJC, forearm EJC–WJC, hand WJC–MET3, foot HEEL–TTIP. The
//! shoulder joint centres' midpoint sits on the trunk line at the table's
//! MIDS–MIDH length from the hip. Checked against two public copies
//! (2026-12): the pyomeca `DeLevaTable` (biorbd model_creation) and
//! R. Gurchiek's `deleva.m` (2018); they agree on every number used here
//! except the female head mass, 6.68 % (Gurchiek; our reading of the
//! table) against 6.69 % (pyomeca). The male fractions match the values the project was given to check a
//! copy against (head 6.94, trunk 43.46, thigh 14.16, shank 4.33, foot 1.37 %).
//!
//! Construction ([`build`]):
//! - lengths scale with stature: `L = L_table · height_m / stature_table`;
//! - masses are `fraction · mass_kg`, the fractions divided by their sum
//!   (the printed female fractions add to 99.99 %, rounding);
//! - the "sagittal" column is used for the left–right (somersault) axis, as
//!   the issue asks. (Gurchiek notes the column labels are ambiguous; the
//!   transverse column of the rows used differs by at most 2.4 % of length,
//!   except the hand: 7.7 % female, 11.5 % male.)
//! - composites (trunk + head, upper arm + forearm + hand, shank + foot) by
//!   mass sums and the parallel-axis theorem ([`super::Part::combine`]);
//! - **ankle and foot** (our choice; de Leva gives neither the ankle height
//!   nor where the ankle sits on the foot): the ankle joint centre is the
//!   shank's distal end point, the lateral malleolus (LMAL). The foot is
//!   rigid with the shank and at right angles to it, pointing forward, its
//!   HEEL–TTIP line (the sole) 0.039 × stature below the ankle (ankle height
//!   of Drillis & Contini 1966, as tabulated in Winter D.A., *Biomechanics and
//!   Motor Control of Human Movement*, Fig. 4.1), the heel
//!   `0.05/0.24 = 20.8 %` of the foot length behind the ankle (the paper's
//!   gymnast, Table 1: heel 0.05 m, toe 0.19 m), the foot CM on that line at
//!   the table's fraction from the heel. Why flat and not pointed: the
//!   standing CM height is a check of the table, and at touchdown, the
//!   moment the landing model needs `Icm` and `r`, the foot is flat; in
//!   flight the pointed foot would move 1.3 % of the mass by about 0.1 m.

use serde::Serialize;

use super::{Body, BodyError, BodySource, Chain, Part, Segment};

/// The sex whose table is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sex {
    /// de Leva's female table (mean stature 1.735 m).
    Female,
    /// de Leva's male table (mean stature 1.741 m).
    Male,
}

/// One row of de Leva's Table 4.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeLevaRow {
    /// First end point (CM and lengths measured from it).
    pub origin: &'static str,
    /// Second end point.
    pub end: &'static str,
    /// Mean segment length (mm).
    pub length_mm: f64,
    /// Segment mass (% of body mass).
    pub mass_percent: f64,
    /// CM position (% of length from `origin`).
    pub cm_percent: f64,
    /// Sagittal radius of gyration (% of length).
    pub gyration_percent: f64,
}

/// The part of de Leva's Table 4 this model uses, for one sex.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeLevaTable {
    /// Mean stature of the sample (m).
    pub stature_m: f64,
    /// Head (with neck), VERT–CERV.
    pub head: DeLevaRow,
    /// Trunk, CERV–MIDH.
    pub trunk: DeLevaRow,
    /// MIDS–MIDH length (mm): where the shoulders sit on the trunk line.
    pub mids_midh_mm: f64,
    /// Upper arm, SJC–EJC.
    pub upper_arm: DeLevaRow,
    /// Forearm, EJC–WJC.
    pub forearm: DeLevaRow,
    /// Hand, WJC–MET3.
    pub hand: DeLevaRow,
    /// Thigh, HJC–KJC.
    pub thigh: DeLevaRow,
    /// Shank, KJC–LMAL.
    pub shank: DeLevaRow,
    /// Foot, HEEL–TTIP.
    pub foot: DeLevaRow,
}

const fn row(
    origin: &'static str,
    end: &'static str,
    length_mm: f64,
    mass_percent: f64,
    cm_percent: f64,
    gyration_percent: f64,
) -> DeLevaRow {
    DeLevaRow {
        origin,
        end,
        length_mm,
        mass_percent,
        cm_percent,
        gyration_percent,
    }
}

/// de Leva (1996) Table 4, females.
pub const DE_LEVA_FEMALE: DeLevaTable = DeLevaTable {
    stature_m: 1.735,
    head: row("VERT", "CERV", 243.7, 6.68, 48.41, 27.1),
    trunk: row("CERV", "MIDH", 614.8, 42.57, 49.64, 30.7),
    mids_midh_mm: 497.9,
    upper_arm: row("SJC", "EJC", 275.1, 2.55, 57.54, 27.8),
    forearm: row("EJC", "WJC", 264.3, 1.38, 45.59, 26.1),
    hand: row("WJC", "MET3", 78.0, 0.56, 74.74, 53.1),
    thigh: row("HJC", "KJC", 368.5, 14.78, 36.12, 36.9),
    shank: row("KJC", "LMAL", 432.3, 4.81, 44.16, 27.1),
    foot: row("HEEL", "TTIP", 228.3, 1.29, 40.14, 29.9),
};

/// de Leva (1996) Table 4, males.
pub const DE_LEVA_MALE: DeLevaTable = DeLevaTable {
    stature_m: 1.741,
    head: row("VERT", "CERV", 242.9, 6.94, 50.02, 30.3),
    trunk: row("CERV", "MIDH", 603.3, 43.46, 51.38, 32.8),
    mids_midh_mm: 515.5,
    upper_arm: row("SJC", "EJC", 281.7, 2.71, 57.72, 28.5),
    forearm: row("EJC", "WJC", 268.9, 1.62, 45.74, 27.6),
    hand: row("WJC", "MET3", 86.2, 0.61, 79.00, 62.8),
    thigh: row("HJC", "KJC", 422.2, 14.16, 40.95, 32.9),
    shank: row("KJC", "LMAL", 434.0, 4.33, 44.59, 25.5),
    foot: row("HEEL", "TTIP", 258.1, 1.37, 44.15, 25.7),
};

/// Ankle joint centre height above the sole, fraction of stature (Drillis &
/// Contini 1966, via Winter's Fig. 4.1).
pub(crate) const ANKLE_HEIGHT_PER_STATURE: f64 = 0.039;

/// Heel behind the ankle, fraction of foot length (paper, Table 1:
/// 0.05 m / (0.05 + 0.19) m).
const HEEL_PER_FOOT_LENGTH: f64 = 0.05 / 0.24;

impl DeLevaTable {
    /// The table for `sex`.
    pub fn for_sex(sex: Sex) -> &'static DeLevaTable {
        match sex {
            Sex::Female => &DE_LEVA_FEMALE,
            Sex::Male => &DE_LEVA_MALE,
        }
    }

    /// Sum of the mass fractions over the whole body (head, trunk, two of
    /// each limb segment), as printed (≈ 1).
    pub fn mass_fraction_sum(&self) -> f64 {
        let limbs = [
            self.upper_arm,
            self.forearm,
            self.hand,
            self.thigh,
            self.shank,
            self.foot,
        ];
        (self.head.mass_percent
            + self.trunk.mass_percent
            + 2.0 * limbs.iter().map(|r| r.mass_percent).sum::<f64>())
            / 100.0
    }
}

fn check(key: &'static str, value: f64, min: f64, max: f64) -> Result<(), BodyError> {
    if !(value > min && value < max) {
        return Err(BodyError::Parameter {
            key,
            value,
            min,
            max,
        });
    }
    Ok(())
}

/// A de Leva row scaled: (length m, mass kg, CM from origin m, gyration m).
struct Scaled {
    length_m: f64,
    mass_kg: f64,
    cm_m: f64,
    gyration_m: f64,
}

/// Builds the body (module docs). `mass_kg` in (0, 500), `height_m` in
/// (0, 4): sanity bounds, not anthropometric claims, wider than a problem
/// file's ranges (`limits::MASS_KG`, `limits::HEIGHT_M`, [0.5, 3] m), which
/// are checked first and so decide.
pub(crate) fn build(sex: Sex, mass_kg: f64, height_m: f64) -> Result<Body, BodyError> {
    check("mass_kg", mass_kg, 0.0, 500.0)?;
    check("height_m", height_m, 0.0, 4.0)?;
    let t = DeLevaTable::for_sex(sex);
    let k = height_m / t.stature_m;
    let fraction_sum = t.mass_fraction_sum();
    let scale = |r: &DeLevaRow| {
        let length_m = r.length_mm / 1000.0 * k;
        Scaled {
            length_m,
            mass_kg: r.mass_percent / 100.0 / fraction_sum * mass_kg,
            cm_m: r.cm_percent / 100.0 * length_m,
            gyration_m: r.gyration_percent / 100.0 * length_m,
        }
    };
    let [head, trunk, upper_arm, forearm, hand, thigh, shank, foot] = [
        t.head,
        t.trunk,
        t.upper_arm,
        t.forearm,
        t.hand,
        t.thigh,
        t.shank,
        t.foot,
    ]
    .map(|r| scale(&r));
    let part = |s: &Scaled, count: f64, along_m: f64, forward_m: f64| Part {
        mass_kg: count * s.mass_kg,
        along_m,
        forward_m,
        i_kg_m2: count * s.mass_kg * s.gyration_m * s.gyration_m,
    };
    // Trunk frame: CERV at y = trunk length above MIDH, VERT above it.
    let trunk_part = Part::combine(&[
        part(&head, 1.0, trunk.length_m + head.length_m - head.cm_m, 0.0),
        part(&trunk, 1.0, trunk.length_m - trunk.cm_m, 0.0),
    ]);
    let arms = Part::combine(&[
        part(&upper_arm, 2.0, upper_arm.cm_m, 0.0),
        part(&forearm, 2.0, upper_arm.length_m + forearm.cm_m, 0.0),
        part(
            &hand,
            2.0,
            upper_arm.length_m + forearm.length_m + hand.cm_m,
            0.0,
        ),
    ]);
    let ankle_height_m = ANKLE_HEIGHT_PER_STATURE * height_m;
    let heel_m = HEEL_PER_FOOT_LENGTH * foot.length_m;
    let sole_m = shank.length_m + ankle_height_m;
    let shanks = Part::combine(&[
        part(&shank, 2.0, shank.cm_m, 0.0),
        part(&foot, 2.0, sole_m, foot.cm_m - heel_m),
    ]);
    let chain = Chain {
        trunk: trunk_part,
        thighs: part(&thigh, 2.0, thigh.cm_m, 0.0),
        shanks,
        arms,
        thigh_length_m: thigh.length_m,
        shank_length_m: shank.length_m,
        shoulder_m: [0.0, t.mids_midh_mm / 1000.0 * k],
        head_top_m: [0.0, trunk.length_m + head.length_m],
        elbow_m: upper_arm.length_m,
        hand_end_m: upper_arm.length_m + forearm.length_m + hand.length_m,
        toe_m: [sole_m, foot.length_m - heel_m],
        heel_m: [sole_m, -heel_m],
    };
    let seg = |name: &'static str, count: u32, r: &DeLevaRow, s: &Scaled| Segment {
        name,
        count,
        mass_kg: s.mass_kg,
        length_m: s.length_m,
        origin: r.origin,
        end: r.end,
        cm_from_origin_m: s.cm_m,
        gyration_m: s.gyration_m,
    };
    let segments = vec![
        seg("head", 1, &t.head, &head),
        seg("trunk", 1, &t.trunk, &trunk),
        seg("upper arm", 2, &t.upper_arm, &upper_arm),
        seg("forearm", 2, &t.forearm, &forearm),
        seg("hand", 2, &t.hand, &hand),
        seg("thigh", 2, &t.thigh, &thigh),
        seg("shank", 2, &t.shank, &shank),
        seg("foot", 2, &t.foot, &foot),
    ];
    Ok(Body::from_chain(
        BodySource::DeLeva {
            sex,
            mass_kg,
            height_m,
        },
        segments,
        chain,
        ankle_height_m,
    ))
}
