//! A planar (sagittal) segmental body: feet, shanks, thighs, trunk with
//! head, upper arms, forearms with hands, both sides moving together
//! (project issue 8).
//!
//! # Shape
//!
//! A [`Shape`] is three joint angles (rad): `hip_flexion_rad` (0 straight,
//! positive bringing the thighs toward the chest, π/2 = pike),
//! `knee_flexion_rad` (0 straight, positive bringing the heels toward the
//! buttocks) and `shoulder_flexion_rad` (0 arms by the sides, positive
//! raising them forward and up, π = overhead). The elbows and the ankles do
//! not move: the forearm is in line with the upper arm and the foot is
//! rigid with the shank.
//!
//! # Body frame and signs
//!
//! Every position is in the **body frame**: origin at the hip joint centre
//! (both hips together), `y` up along the trunk (hip → shoulder line), `x`
//! forward (the side the face and toes point to), in metres. Angles are
//! counter-clockwise positive in this `x`-forward, `y`-up picture, which is
//! the landing model's sense (docs/model.md: `θ` positive leaning backward, CM at
//! `(−r sin θ, r cos θ)` from the ankle): a backward somersault has positive
//! angular velocity.
//!
//! A limb at angle `α` from the trunk's downward direction points distally
//! along `(sin α, −cos α)`: thighs at `α = hip`, shanks at `α = hip − knee`,
//! arms at `α = shoulder`.
//!
//! # What a shape gives
//!
//! [`Body::evaluate`] returns the whole-body mass, CM, `icm_kg_m2` about the
//! left–right axis through the CM, `r_m` (ankle joint centre → CM distance)
//! and `ankle_cm_angle_rad`, the angle from the shank axis (ankle → knee) to
//! the ankle → CM line, positive counter-clockwise, i.e. **positive when the
//! CM lies behind the shank line**, the same sense as the landing lean `θ`:
//! with the shank leaning back by `β` from the vertical, `θ = β +
//! ankle_cm_angle_rad`. It does not allocate and costs a few dozen flops
//! (it is meant to be called per Monte Carlo sample).
//!
//! # Flight: angular momentum of the shape change
//!
//! With the trunk angle `φ` (counter-clockwise) and the joints moving at
//! `q̇ = (hip, knee, shoulder)` rad/s, the angular momentum about the
//! whole-body CM is `H = I(q) φ̇ + h(q, q̇)` with `h = A(q)·q̇`, where
//!
//! ```text
//! A_j(q) = Σ_i [ m_i (c_i − c) × ∂c_i/∂q_j + I_i ∂α_i/∂q_j ]
//! ```
//!
//! over the rigid parts `i` (trunk, thighs, shanks with feet, arms) with CM
//! `c_i`, own moment of inertia `I_i` and absolute angle `α_i`; `c` is the
//! whole-body CM (the `− M c × ∂c/∂q_j` term vanishes because
//! `Σ m_i (c_i − c) = 0`). [`Body::momentum_coefficients`] gives `A(q)`.
//!
//! # Sources
//!
//! `de_leva` (de Leva 1996, from sex, mass and stature) and [`yeadon`]
//! (Yeadon 1990, from a measurement file). Both build the same chain of four
//! rigid parts.

#![warn(missing_docs)]

mod de_leva;
mod error;
pub mod figure;
pub mod summary;
pub mod yeadon;

pub use de_leva::{DeLevaRow, DeLevaTable, Sex, DE_LEVA_FEMALE, DE_LEVA_MALE};
pub use error::BodyError;
pub use yeadon::{StadiumSolidFormulas, YeadonMeasurements};

use serde::{Deserialize, Serialize};

/// A body shape: three joint angles (rad). See the module documentation for
/// the signs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Shape {
    /// Hip flexion (rad): 0 straight, π/2 pike.
    pub hip_flexion_rad: f64,
    /// Knee flexion (rad): 0 straight, positive heels toward the buttocks.
    pub knee_flexion_rad: f64,
    /// Shoulder flexion (rad): 0 arms by the sides, π arms overhead.
    pub shoulder_flexion_rad: f64,
}

impl Shape {
    /// Standing / layout: every angle zero.
    pub const STRAIGHT: Shape = Shape::new(0.0, 0.0, 0.0);

    /// The shape with these hip, knee and shoulder flexions (rad).
    pub const fn new(
        hip_flexion_rad: f64,
        knee_flexion_rad: f64,
        shoulder_flexion_rad: f64,
    ) -> Self {
        Shape {
            hip_flexion_rad,
            knee_flexion_rad,
            shoulder_flexion_rad,
        }
    }

    /// The angles as `[hip, knee, shoulder]` (rad).
    pub fn angles_rad(&self) -> [f64; 3] {
        [
            self.hip_flexion_rad,
            self.knee_flexion_rad,
            self.shoulder_flexion_rad,
        ]
    }

    /// Checks every angle against [`JointRanges::HUMAN`]; the error names the
    /// shape (`name`, as the caller knows it), the angle, its value and the
    /// range.
    pub fn validate(&self, name: &str) -> Result<(), BodyError> {
        JointRanges::HUMAN.check(name, self)
    }
}

/// An allowed interval of one joint angle (rad), ends included.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JointRange {
    /// Smallest allowed angle (rad).
    pub min_rad: f64,
    /// Largest allowed angle (rad).
    pub max_rad: f64,
}

impl JointRange {
    fn check(&self, shape: &str, angle: &'static str, value_rad: f64) -> Result<(), BodyError> {
        // `!(a <= v && v <= b)` also rejects NaN.
        if !(self.min_rad <= value_rad && value_rad <= self.max_rad) {
            return Err(BodyError::ShapeOutOfRange {
                shape: shape.to_owned(),
                angle,
                value_rad,
                min_rad: self.min_rad,
                max_rad: self.max_rad,
            });
        }
        Ok(())
    }
}

/// Joint ranges a shape must respect.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JointRanges {
    /// Hip flexion range (rad).
    pub hip: JointRange,
    /// Knee flexion range (rad).
    pub knee: JointRange,
    /// Shoulder flexion range (rad).
    pub shoulder: JointRange,
}

impl JointRanges {
    /// What a (gymnast's) body can reach. Starting point: the "normal" active
    /// ranges of the American Academy of Orthopaedic Surgeons (1965, *Joint
    /// motion: method of measuring and recording*): hip 30° extension to
    /// 120° flexion, knee 0–135°, shoulder 60° extension to 180° flexion.
    /// Gymnasts exceed the flexions (a closed pike and a tight tuck press the
    /// thighs to the chest and the heels to the buttocks, about 160°; the arms
    /// go past vertical with the shoulder girdle), so the upper ends are
    /// widened to 2.8 rad (160°), 2.8 rad and 3.3 rad (189°); the lower ends
    /// are the AAOS extensions, rounded: hip −0.5 rad (−29°), knee 0 (no
    /// hyperextension in the model), shoulder −1.0 rad (−57°).
    pub const HUMAN: JointRanges = JointRanges {
        hip: JointRange {
            min_rad: -0.5,
            max_rad: 2.8,
        },
        knee: JointRange {
            min_rad: 0.0,
            max_rad: 2.8,
        },
        shoulder: JointRange {
            min_rad: -1.0,
            max_rad: 3.3,
        },
    };

    /// Checks the three angles of `shape` (named `name`).
    pub fn check(&self, name: &str, shape: &Shape) -> Result<(), BodyError> {
        self.hip
            .check(name, "hip_flexion_rad", shape.hip_flexion_rad)?;
        self.knee
            .check(name, "knee_flexion_rad", shape.knee_flexion_rad)?;
        self.shoulder
            .check(name, "shoulder_flexion_rad", shape.shoulder_flexion_rad)
    }
}

/// One row of a body's segment table, one side: what the source gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Segment {
    /// Segment name (`"thigh"`, `"forearm+hand"`, …).
    pub name: &'static str,
    /// How many the body has (2 for limbs, 1 for head and trunk).
    pub count: u32,
    /// Mass of one (kg).
    pub mass_kg: f64,
    /// Length between the two end points (m).
    pub length_m: f64,
    /// The end point lengths and the CM are measured from.
    pub origin: &'static str,
    /// The other end point.
    pub end: &'static str,
    /// CM distance from `origin` along the segment (m).
    pub cm_from_origin_m: f64,
    /// Radius of gyration about the left–right axis through the segment CM (m).
    pub gyration_m: f64,
}

/// A rigid part of the chain: its mass, CM in its own frame and moment of
/// inertia about its CM (left–right axis). The own frame has its origin at
/// the part's proximal joint, `along` distally along the limb axis and
/// `forward` perpendicular to it (counter-clockwise from distal); for the
/// trunk `along` is up and `forward` is `x`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Part {
    pub mass_kg: f64,
    pub along_m: f64,
    pub forward_m: f64,
    pub i_kg_m2: f64,
}

impl Part {
    /// Combines parts given in the same frame (mass sum, CM, parallel axes).
    pub(crate) fn combine(parts: &[Part]) -> Part {
        let mass_kg: f64 = parts.iter().map(|p| p.mass_kg).sum();
        let along_m = parts.iter().map(|p| p.mass_kg * p.along_m).sum::<f64>() / mass_kg;
        let forward_m = parts.iter().map(|p| p.mass_kg * p.forward_m).sum::<f64>() / mass_kg;
        let i_kg_m2 = parts
            .iter()
            .map(|p| {
                p.i_kg_m2
                    + p.mass_kg
                        * ((p.along_m - along_m).powi(2) + (p.forward_m - forward_m).powi(2))
            })
            .sum();
        Part {
            mass_kg,
            along_m,
            forward_m,
            i_kg_m2,
        }
    }

    pub(crate) fn scaled(self, k: f64) -> Part {
        Part {
            mass_kg: self.mass_kg * k,
            i_kg_m2: self.i_kg_m2 * k,
            ..self
        }
    }
}

/// The chain both sources build: four rigid parts (both sides together) and
/// the points a stick figure needs, each in its part's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Chain {
    /// Trunk with head (and, for Yeadon, pelvis, thorax, neck), body frame.
    pub trunk: Part,
    /// Both thighs, from the hip.
    pub thighs: Part,
    /// Both shanks with the feet, from the knee.
    pub shanks: Part,
    /// Both arms (upper arm, forearm, hand), from the shoulder.
    pub arms: Part,
    pub thigh_length_m: f64,
    pub shank_length_m: f64,
    /// Shoulder joint centre, body frame `[x, y]`.
    pub shoulder_m: [f64; 2],
    /// Head top (vertex), body frame.
    pub head_top_m: [f64; 2],
    /// Elbow and hand end, distance from the shoulder along the arm.
    pub elbow_m: f64,
    pub hand_end_m: f64,
    /// Toe and heel in the shank frame `[along, forward]` from the knee.
    pub toe_m: [f64; 2],
    pub heel_m: [f64; 2],
}

/// Where a body came from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum BodySource {
    /// de Leva (1996) scaled to a sex, mass and stature.
    DeLeva {
        /// Table used.
        sex: Sex,
        /// Body mass (kg).
        mass_kg: f64,
        /// Stature (m).
        height_m: f64,
    },
    /// Yeadon (1990) from a measurement file.
    Yeadon {
        /// The file label given to the parser.
        file: String,
        /// Stadium-solid formulas used.
        formulas: StadiumSolidFormulas,
    },
}

/// A segmental body ready to be evaluated in any shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    source: BodySource,
    segments: Vec<Segment>,
    chain: Chain,
    ankle_height_m: f64,
}

/// Whole-body inertia of one shape (body frame, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShapeInertia {
    /// Total mass (kg).
    pub mass_kg: f64,
    /// Whole-body CM `[x forward, y up]` from the hip, body frame (m).
    pub cm_m: [f64; 2],
    /// Moment of inertia about the left–right axis through the CM (kg m²).
    pub icm_kg_m2: f64,
    /// Sagittal distance ankle joint centre → CM (m).
    pub r_m: f64,
    /// Angle from the shank axis (ankle → knee) to the ankle → CM line (rad),
    /// positive when the CM lies behind the shank line (the sense of `θ`).
    pub ankle_cm_angle_rad: f64,
    /// Ankle joint centre, body frame (m).
    pub ankle_m: [f64; 2],
}

/// Joint positions of a shape for a stick figure, body frame (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Toe end of the foot.
    pub toe_m: [f64; 2],
    /// Heel end of the foot.
    pub heel_m: [f64; 2],
    /// Ankle joint centre.
    pub ankle_m: [f64; 2],
    /// Knee joint centre.
    pub knee_m: [f64; 2],
    /// Hip joint centre (the origin).
    pub hip_m: [f64; 2],
    /// Shoulder joint centre.
    pub shoulder_m: [f64; 2],
    /// Elbow joint centre.
    pub elbow_m: [f64; 2],
    /// End of the hand.
    pub hand_m: [f64; 2],
    /// Top of the head (vertex).
    pub head_top_m: [f64; 2],
    /// Whole-body CM.
    pub cm_m: [f64; 2],
}

/// The names of the body's outline points, in the order of
/// [`Pose::points`] (which ends with the CM, inside the body).
pub const OUTLINE_POINTS: [&str; 9] = [
    "toe", "heel", "ankle", "knee", "hip", "shoulder", "elbow", "hand", "head top",
];

impl Pose {
    /// The lowest outline point (every drawn point but the CM): its height
    /// `y` (m) and its name ([`OUTLINE_POINTS`]); the first of equal
    /// heights.
    pub fn lowest(&self) -> (f64, &'static str) {
        let points = self.points();
        let (y, k) = points[..OUTLINE_POINTS.len()].iter().enumerate().fold(
            (f64::INFINITY, 0),
            |(y, k), (j, p)| if p[1] < y { (p[1], j) } else { (y, k) },
        );
        (y, OUTLINE_POINTS[k])
    }

    /// Every drawn point (toe, heel, ankle, knee, hip, shoulder, elbow,
    /// hand, head top, CM), for bounding boxes of figures.
    pub fn points(&self) -> [[f64; 2]; 10] {
        [
            self.toe_m,
            self.heel_m,
            self.ankle_m,
            self.knee_m,
            self.hip_m,
            self.shoulder_m,
            self.elbow_m,
            self.hand_m,
            self.head_top_m,
            self.cm_m,
        ]
    }

    /// The same pose rotated by `angle_rad` (counter-clockwise) about `pivot`
    /// and then moved so that `pivot` lands on `to`.
    pub fn placed(&self, pivot: [f64; 2], angle_rad: f64, to: [f64; 2]) -> Pose {
        let (s, c) = angle_rad.sin_cos();
        let f = |p: [f64; 2]| {
            let (dx, dy) = (p[0] - pivot[0], p[1] - pivot[1]);
            [to[0] + c * dx - s * dy, to[1] + s * dx + c * dy]
        };
        Pose {
            toe_m: f(self.toe_m),
            heel_m: f(self.heel_m),
            ankle_m: f(self.ankle_m),
            knee_m: f(self.knee_m),
            hip_m: f(self.hip_m),
            shoulder_m: f(self.shoulder_m),
            elbow_m: f(self.elbow_m),
            hand_m: f(self.hand_m),
            head_top_m: f(self.head_top_m),
            cm_m: f(self.cm_m),
        }
    }
}

/// One rigid part in a shape: for brute-force checks of `h` and for drawing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PartState {
    /// `"trunk"`, `"thighs"`, `"shanks"` or `"arms"` (both sides together).
    pub name: &'static str,
    /// Mass (kg).
    pub mass_kg: f64,
    /// CM, body frame (m).
    pub cm_m: [f64; 2],
    /// Absolute angle of the part in the body frame (rad, counter-clockwise;
    /// 0 for the trunk, `hip` for the thighs, `hip − knee` for the shanks,
    /// `shoulder` for the arms).
    pub angle_rad: f64,
    /// Moment of inertia about its own CM, left–right axis (kg m²).
    pub i_kg_m2: f64,
}

/// Distal unit vector of a limb at angle `a` from the trunk's downward
/// direction, and its counter-clockwise perpendicular, from `(sin a, cos a)`.
#[inline]
fn axes(sin_a: f64, cos_a: f64) -> ([f64; 2], [f64; 2]) {
    ([sin_a, -cos_a], [cos_a, sin_a])
}

#[inline]
fn at(origin: [f64; 2], d: [f64; 2], e: [f64; 2], along: f64, forward: f64) -> [f64; 2] {
    [
        origin[0] + along * d[0] + forward * e[0],
        origin[1] + along * d[1] + forward * e[1],
    ]
}

#[inline]
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Everything one evaluation needs: the part CMs and the axes.
struct Frames {
    knee: [f64; 2],
    ankle: [f64; 2],
    /// Axes (distal, perpendicular) of thighs, shanks, arms.
    thigh: ([f64; 2], [f64; 2]),
    shank: ([f64; 2], [f64; 2]),
    arm: ([f64; 2], [f64; 2]),
    /// CMs of trunk, thighs, shanks, arms.
    cms: [[f64; 2]; 4],
}

impl Body {
    pub(crate) fn from_chain(
        source: BodySource,
        segments: Vec<Segment>,
        chain: Chain,
        ankle_height_m: f64,
    ) -> Body {
        Body {
            source,
            segments,
            chain,
            ankle_height_m,
        }
    }

    /// de Leva (1996) body for `sex`, `mass_kg` and `height_m`; see
    /// [`DeLevaTable`] for the construction.
    pub fn de_leva(sex: Sex, mass_kg: f64, height_m: f64) -> Result<Body, BodyError> {
        de_leva::build(sex, mass_kg, height_m)
    }

    /// Yeadon (1990) body from parsed measurements, with the cross-section
    /// (correct) stadium-solid formulas; see [`yeadon`].
    pub fn yeadon(measurements: &YeadonMeasurements) -> Result<Body, BodyError> {
        yeadon::build(measurements, StadiumSolidFormulas::CrossSection)
    }

    /// Yeadon body with a chosen set of stadium-solid formulas (the yeadon
    /// 2.0.1 package's, to reproduce its numbers).
    pub fn yeadon_with(
        measurements: &YeadonMeasurements,
        formulas: StadiumSolidFormulas,
    ) -> Result<Body, BodyError> {
        yeadon::build(measurements, formulas)
    }

    /// Where this body came from.
    pub fn source(&self) -> &BodySource {
        &self.source
    }

    /// The source's segment table (one side per row; see [`Segment::count`]).
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Total mass (kg).
    pub fn mass_kg(&self) -> f64 {
        let c = &self.chain;
        c.trunk.mass_kg + c.thighs.mass_kg + c.shanks.mass_kg + c.arms.mass_kg
    }

    /// Height of the ankle joint centre above the floor with the foot flat
    /// (m): de Leva: 0.039 of stature; Yeadon: see [`yeadon`].
    pub fn ankle_height_m(&self) -> f64 {
        self.ankle_height_m
    }

    /// The four rigid parts of the chain: masses and own inertias.
    fn parts(&self) -> [Part; 4] {
        let c = &self.chain;
        [c.trunk, c.thighs, c.shanks, c.arms]
    }

    #[inline]
    fn frames(&self, shape: &Shape) -> Frames {
        let c = &self.chain;
        let (sh, ch) = shape.hip_flexion_rad.sin_cos();
        let (ss, cs) = (shape.hip_flexion_rad - shape.knee_flexion_rad).sin_cos();
        let (sa, ca) = shape.shoulder_flexion_rad.sin_cos();
        let thigh = axes(sh, ch);
        let shank = axes(ss, cs);
        let arm = axes(sa, ca);
        let knee = at([0.0, 0.0], thigh.0, thigh.1, c.thigh_length_m, 0.0);
        let ankle = at(knee, shank.0, shank.1, c.shank_length_m, 0.0);
        let cms = [
            [c.trunk.forward_m, c.trunk.along_m],
            at(
                [0.0, 0.0],
                thigh.0,
                thigh.1,
                c.thighs.along_m,
                c.thighs.forward_m,
            ),
            at(knee, shank.0, shank.1, c.shanks.along_m, c.shanks.forward_m),
            at(c.shoulder_m, arm.0, arm.1, c.arms.along_m, c.arms.forward_m),
        ];
        Frames {
            knee,
            ankle,
            thigh,
            shank,
            arm,
            cms,
        }
    }

    /// Whole-body mass, CM, `Icm`, `r` and ankle→CM angle of `shape`. No
    /// range check and no allocation (the hot path); check shapes once with
    /// [`Shape::validate`].
    pub fn evaluate(&self, shape: &Shape) -> ShapeInertia {
        let f = self.frames(shape);
        let parts = self.parts();
        let mut m = 0.0;
        let mut mx = 0.0;
        let mut my = 0.0;
        for (p, c) in parts.iter().zip(f.cms.iter()) {
            m += p.mass_kg;
            mx += p.mass_kg * c[0];
            my += p.mass_kg * c[1];
        }
        let cm = [mx / m, my / m];
        let mut icm = 0.0;
        for (p, c) in parts.iter().zip(f.cms.iter()) {
            icm += p.i_kg_m2 + p.mass_kg * ((c[0] - cm[0]).powi(2) + (c[1] - cm[1]).powi(2));
        }
        let v = [cm[0] - f.ankle[0], cm[1] - f.ankle[1]];
        let up_shank = [-f.shank.0[0], -f.shank.0[1]];
        ShapeInertia {
            mass_kg: m,
            cm_m: cm,
            icm_kg_m2: icm,
            r_m: v[0].hypot(v[1]),
            ankle_cm_angle_rad: cross(up_shank, v).atan2(up_shank[0] * v[0] + up_shank[1] * v[1]),
            ankle_m: f.ankle,
        }
    }

    /// Height of the whole-body CM above the floor standing (all angles 0,
    /// shank vertical, foot flat) (m).
    pub fn standing_cm_height_m(&self) -> f64 {
        let s = self.evaluate(&Shape::STRAIGHT);
        s.cm_m[1] - s.ankle_m[1] + self.ankle_height_m
    }

    /// Joint positions and CM of `shape` for a stick figure (body frame).
    pub fn pose(&self, shape: &Shape) -> Pose {
        let c = &self.chain;
        let f = self.frames(shape);
        let cm = self.evaluate(shape).cm_m;
        Pose {
            toe_m: at(f.knee, f.shank.0, f.shank.1, c.toe_m[0], c.toe_m[1]),
            heel_m: at(f.knee, f.shank.0, f.shank.1, c.heel_m[0], c.heel_m[1]),
            ankle_m: f.ankle,
            knee_m: f.knee,
            hip_m: [0.0, 0.0],
            shoulder_m: c.shoulder_m,
            elbow_m: at(c.shoulder_m, f.arm.0, f.arm.1, c.elbow_m, 0.0),
            hand_m: at(c.shoulder_m, f.arm.0, f.arm.1, c.hand_end_m, 0.0),
            head_top_m: c.head_top_m,
            cm_m: cm,
        }
    }

    /// The four rigid parts in `shape`: mass, CM, absolute angle, own inertia.
    pub fn part_states(&self, shape: &Shape) -> [PartState; 4] {
        let f = self.frames(shape);
        let p = self.parts();
        let angles = [
            0.0,
            shape.hip_flexion_rad,
            shape.hip_flexion_rad - shape.knee_flexion_rad,
            shape.shoulder_flexion_rad,
        ];
        let names = ["trunk", "thighs", "shanks", "arms"];
        std::array::from_fn(|i| PartState {
            name: names[i],
            mass_kg: p[i].mass_kg,
            cm_m: f.cms[i],
            angle_rad: angles[i],
            i_kg_m2: p[i].i_kg_m2,
        })
    }

    /// `A(q)`: the angular momentum about the whole-body CM, with the trunk
    /// not rotating, per unit hip, knee and shoulder rate (kg m²), so that
    /// `h = A·q̇` and `H = Icm φ̇ + h` (module docs).
    pub fn momentum_coefficients(&self, shape: &Shape) -> [f64; 3] {
        let c = &self.chain;
        let f = self.frames(shape);
        let p = self.parts();
        let m: f64 = p.iter().map(|p| p.mass_kg).sum();
        let cm = [
            p.iter()
                .zip(f.cms.iter())
                .map(|(p, x)| p.mass_kg * x[0])
                .sum::<f64>()
                / m,
            p.iter()
                .zip(f.cms.iter())
                .map(|(p, x)| p.mass_kg * x[1])
                .sum::<f64>()
                / m,
        ];
        let rel = |i: usize| [f.cms[i][0] - cm[0], f.cms[i][1] - cm[1]];
        // d/dα of (along d + forward e) = along e − forward d.
        let turn = |(d, e): ([f64; 2], [f64; 2]), along: f64, forward: f64| {
            [along * e[0] - forward * d[0], along * e[1] - forward * d[1]]
        };
        let thigh_cm_rate = turn(f.thigh, c.thighs.along_m, c.thighs.forward_m);
        let knee_rate = turn(f.thigh, c.thigh_length_m, 0.0);
        let shank_turn = turn(f.shank, c.shanks.along_m, c.shanks.forward_m);
        let arm_turn = turn(f.arm, c.arms.along_m, c.arms.forward_m);
        let shank_hip = [knee_rate[0] + shank_turn[0], knee_rate[1] + shank_turn[1]];
        let shank_knee = [-shank_turn[0], -shank_turn[1]];
        let a_hip = c.thighs.mass_kg * cross(rel(1), thigh_cm_rate)
            + c.thighs.i_kg_m2
            + c.shanks.mass_kg * cross(rel(2), shank_hip)
            + c.shanks.i_kg_m2;
        let a_knee = c.shanks.mass_kg * cross(rel(2), shank_knee) - c.shanks.i_kg_m2;
        let a_shoulder = c.arms.mass_kg * cross(rel(3), arm_turn) + c.arms.i_kg_m2;
        [a_hip, a_knee, a_shoulder]
    }

    /// `h(q, q̇) = A(q)·q̇` (kg m²/s): angular momentum about the whole-body
    /// CM of the joints moving at `rates_rad_s = [hip, knee, shoulder]`
    /// with the trunk not rotating.
    pub fn relative_angular_momentum(&self, shape: &Shape, rates_rad_s: [f64; 3]) -> f64 {
        let a = self.momentum_coefficients(shape);
        a[0] * rates_rad_s[0] + a[1] * rates_rad_s[1] + a[2] * rates_rad_s[2]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combine_is_mass_sum_and_parallel_axes() {
        // Two point masses 1 kg at along 0 and 3 kg at along 2 (m), plus own
        // inertias: CM at 1.5, I = 0.1 + 0.2 + 1·1.5² + 3·0.5² (exact).
        let p = Part::combine(&[
            Part {
                mass_kg: 1.0,
                along_m: 0.0,
                forward_m: 0.0,
                i_kg_m2: 0.1,
            },
            Part {
                mass_kg: 3.0,
                along_m: 2.0,
                forward_m: 0.0,
                i_kg_m2: 0.2,
            },
        ]);
        assert!((p.mass_kg - 4.0).abs() < 1e-15);
        assert!((p.along_m - 1.5).abs() < 1e-15);
        assert!((p.i_kg_m2 - (0.3 + 2.25 + 0.75)).abs() < 1e-14);
    }

    #[test]
    fn limb_axes_follow_the_sign_conventions() {
        // Flexed hip points the thigh forward (+x); arms at π point up.
        let (d, e) = axes(FRAC_PI_2_SIN, FRAC_PI_2_COS);
        assert!((d[0] - 1.0).abs() < 1e-15 && d[1].abs() < 1e-15);
        assert!(e[0].abs() < 1e-15 && (e[1] - 1.0).abs() < 1e-15);
        let (d, _) = axes(std::f64::consts::PI.sin(), std::f64::consts::PI.cos());
        assert!((d[1] - 1.0).abs() < 1e-15);
    }

    const FRAC_PI_2_SIN: f64 = 1.0;
    const FRAC_PI_2_COS: f64 = 0.0;
}
