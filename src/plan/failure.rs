//! The **failure split** of a target (project issue 9): how the samples
//! that do not stick fail — falling forward (past the toe) or backward
//! (past the heel), or, after a flight, not landing at all — and what that
//! means for the somersault: under- or over-rotation
//! ([`RotationError`]; docs/model.md §11.10).
//!
//! Every sample of a plan is counted in exactly one class, so
//! `stuck + falls_forward + falls_backward + no_landing + unclassified =
//! samples` (and `stuck + under_rotated + over_rotated + rotation_unknown =
//! samples`) hold exactly, as integer counts.
//!
//! # Classes (the decisions where the issue is silent)
//!
//! - A landing that does not balance falls the way the failing energy
//!   slack says ([`fall_direction`]: failing to stop falls in the direction
//!   of rotation, failing to reach the static window falls the other way),
//!   as `flight::Flight::land` decides it.
//! - A state outside the landing model's domain (docs/model.md §5.2) whose
//!   lean is known — `|θ0'| ≥ π/2` before impact, `|θi| ≥ π/2` after it —
//!   falls the way it leans (`θ < 0` forward), and is also counted in
//!   `outside_domain`. One without a lean (a perturbed input not finite, no
//!   impact root, a margin that is not finite) is `unclassified`.
//! - After a flight: a flight that is not a landing
//!   ([`crate::flight::NoLandingReason`]) is `no_landing`, with its reason
//!   counted; a perturbed take-off outside `Takeoff::validate`'s ranges
//!   (only met with huge standard deviations) is `unclassified`.
//! - Rotation: in a backward somersault (`H > 0`) a forward fall is
//!   under-rotation, in a forward one over-rotation
//!   ([`crate::flight::FlightLanding::rotation_error`], which also maps the
//!   no-landing reasons: `under_rotated` and `floor_before_last_half_turn`
//!   are under-rotation, `over_rotated` over-rotation, the others by the side
//!   the body leans at contact). Samples with no direction are
//!   `rotation_unknown`.

use serde::Serialize;

use crate::flight::{Fall, NoLandingReason, RotationError};
use crate::model::Outcome;

/// How one sample ends (the classes of the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SampleClass {
    /// Balances.
    Stuck,
    /// Falls, in this direction; `outside_domain` when the state left the
    /// landing model's domain (classified by its lean).
    Falls {
        /// Which way.
        fall: Fall,
        /// Outside the model's domain (docs/model.md §5.2).
        outside_domain: bool,
    },
    /// A flight that is not a landing, and the side it leans at contact
    /// (`None` if unknown).
    NoLanding {
        /// Why.
        reason: NoLandingReason,
        /// Under- or over-rotation, if known.
        rotation: Option<RotationError>,
    },
    /// A failure with no direction (module docs).
    Unclassified,
}

impl From<Outcome> for SampleClass {
    /// A landing model's outcome ([`crate::model::Touchdown::outcome`]) as
    /// its class.
    fn from(o: Outcome) -> SampleClass {
        let fall = |backward: bool| {
            if backward {
                Fall::Backward
            } else {
                Fall::Forward
            }
        };
        match o {
            Outcome::Stuck => SampleClass::Stuck,
            Outcome::FallsForward | Outcome::FallsBackward => SampleClass::Falls {
                fall: fall(o == Outcome::FallsBackward),
                outside_domain: false,
            },
            Outcome::OutsideForward | Outcome::OutsideBackward => SampleClass::Falls {
                fall: fall(o == Outcome::OutsideBackward),
                outside_domain: true,
            },
            Outcome::Undefined => SampleClass::Unclassified,
        }
    }
}

/// The rotation error of a fall in a somersault of sign `direction`
/// (`sign(H)`): forward is under-rotation when rotating backward.
pub fn rotation_of(fall: Fall, direction: f64) -> RotationError {
    match (fall, direction > 0.0) {
        (Fall::Forward, true) | (Fall::Backward, false) => RotationError::UnderRotated,
        _ => RotationError::OverRotated,
    }
}

/// One no-landing reason and how many samples had it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ReasonCount {
    /// The reason.
    pub reason: NoLandingReason,
    /// Samples.
    pub count: u64,
}

/// Every no-landing reason, in the order they are reported.
const REASONS: [NoLandingReason; 7] = [
    NoLandingReason::FloorBeforeLastHalfTurn,
    NoLandingReason::BeforeOpening,
    NoLandingReason::StillOpening,
    NoLandingReason::UnderRotated,
    NoLandingReason::OverRotated,
    NoLandingReason::NoTouchdown,
    NoLandingReason::ImpactUnsolved,
];

/// The failure split of one target over all of a plan's samples (module
/// docs). Counts are exact; fractions are counts / `samples`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailureSplit {
    /// Samples counted (the plan's).
    pub samples: u64,
    /// Samples that stick.
    pub stuck: u64,
    /// Landings that fall forward (past the toe).
    pub falls_forward: u64,
    /// Landings that fall backward (past the heel).
    pub falls_backward: u64,
    /// Flights that are not landings (0 without a flight).
    pub no_landing: u64,
    /// Failures with no direction.
    pub unclassified: u64,
    /// Of `falls_forward + falls_backward`, those outside the landing
    /// model's domain (classified by their lean).
    pub outside_domain: u64,
    /// The no-landing reasons met, with their counts (zero counts left out).
    pub no_landing_reasons: Vec<ReasonCount>,
    /// Failures that are under-rotation.
    pub under_rotated: u64,
    /// Failures that are over-rotation.
    pub over_rotated: u64,
    /// Failures with no rotation sense (`unclassified`, and no-landings
    /// without a lean).
    pub rotation_unknown: u64,
    /// `falls_forward / samples`.
    pub falls_forward_fraction: f64,
    /// `falls_backward / samples`.
    pub falls_backward_fraction: f64,
    /// `no_landing / samples`.
    pub no_landing_fraction: f64,
    /// `unclassified / samples`.
    pub unclassified_fraction: f64,
    /// `under_rotated / samples`.
    pub under_rotated_fraction: f64,
    /// `over_rotated / samples`.
    pub over_rotated_fraction: f64,
    /// What a forward fall is for this target's somersault: `under_rotated`
    /// when rotating backward (`H > 0`), `over_rotated` when forward.
    pub forward_fall_is: RotationError,
}

/// Counts of each class (the parallel reduction's state).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Tally {
    stuck: u64,
    forward: u64,
    backward: u64,
    outside: u64,
    unclassified: u64,
    reasons: [u64; 7],
    no_landing_under: u64,
    no_landing_over: u64,
    no_landing_unknown: u64,
}

impl Tally {
    /// Samples that stick.
    pub(crate) fn stuck(&self) -> u64 {
        self.stuck
    }

    /// Count one sample.
    pub(crate) fn add(mut self, c: SampleClass) -> Tally {
        match c {
            SampleClass::Stuck => self.stuck += 1,
            SampleClass::Falls {
                fall,
                outside_domain,
            } => {
                match fall {
                    Fall::Forward => self.forward += 1,
                    Fall::Backward => self.backward += 1,
                }
                self.outside += u64::from(outside_domain);
            }
            SampleClass::NoLanding { reason, rotation } => {
                if let Some(k) = REASONS.iter().position(|&r| r == reason) {
                    self.reasons[k] += 1;
                }
                match rotation {
                    Some(RotationError::UnderRotated) => self.no_landing_under += 1,
                    Some(RotationError::OverRotated) => self.no_landing_over += 1,
                    None => self.no_landing_unknown += 1,
                }
            }
            SampleClass::Unclassified => self.unclassified += 1,
        }
        self
    }

    /// Two tallies together.
    pub(crate) fn merge(mut self, o: Tally) -> Tally {
        self.stuck += o.stuck;
        self.forward += o.forward;
        self.backward += o.backward;
        self.outside += o.outside;
        self.unclassified += o.unclassified;
        for (a, b) in self.reasons.iter_mut().zip(o.reasons) {
            *a += b;
        }
        self.no_landing_under += o.no_landing_under;
        self.no_landing_over += o.no_landing_over;
        self.no_landing_unknown += o.no_landing_unknown;
        self
    }

    /// The split, for a somersault of sign `direction` (`sign(H)`).
    pub(crate) fn split(&self, direction: f64) -> FailureSplit {
        let no_landing: u64 = self.reasons.iter().sum();
        let samples = self.stuck + self.forward + self.backward + no_landing + self.unclassified;
        let forward_fall_is = rotation_of(Fall::Forward, direction);
        let (fwd_rot, bwd_rot) = match forward_fall_is {
            RotationError::UnderRotated => (0, 1),
            RotationError::OverRotated => (1, 0),
        };
        // [under, over] from the landings' falls, then the no-landings.
        let mut rot = [self.no_landing_under, self.no_landing_over];
        rot[fwd_rot] += self.forward;
        rot[bwd_rot] += self.backward;
        let frac = |k: u64| {
            if samples > 0 {
                k as f64 / samples as f64
            } else {
                0.0
            }
        };
        FailureSplit {
            samples,
            stuck: self.stuck,
            falls_forward: self.forward,
            falls_backward: self.backward,
            no_landing,
            unclassified: self.unclassified,
            outside_domain: self.outside,
            no_landing_reasons: REASONS
                .iter()
                .zip(self.reasons)
                .filter(|(_, n)| *n > 0)
                .map(|(&reason, count)| ReasonCount { reason, count })
                .collect(),
            under_rotated: rot[0],
            over_rotated: rot[1],
            rotation_unknown: self.unclassified + self.no_landing_unknown,
            falls_forward_fraction: frac(self.forward),
            falls_backward_fraction: frac(self.backward),
            no_landing_fraction: frac(no_landing),
            unclassified_fraction: frac(self.unclassified),
            under_rotated_fraction: frac(rot[0]),
            over_rotated_fraction: frac(rot[1]),
            forward_fall_is,
        }
    }
}

impl FailureSplit {
    /// The split of no samples (a target not evaluated on the samples).
    pub fn empty(direction: f64) -> FailureSplit {
        Tally::default().split(direction)
    }
}

/// Which way a landing that does not balance falls, from the slack that
/// fails: the flight library's rule ([`crate::flight::fall_direction`]),
/// so a landing after a flight and one of the plain landing model are
/// split alike.
pub use crate::flight::fall_direction;
