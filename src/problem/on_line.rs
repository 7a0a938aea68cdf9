//! A flight's named landing shape must lie on the touchdown line (issue 23,
//! item 4).
//!
//! `window`, `plan`, `compare`, `report` and `evaluate` look for touchdowns
//! on the line `strategy.touchdown_shapes`; the flight lands in
//! `technique.landing_shape`. A landing shape off the line lands at an
//! `Icm` (and `r`) the line does not have: `evaluate` refused the flight's
//! own `ω0`, and the window and the report's derived plan described a line
//! the flight never lands on. Moving the line to the landing shape instead
//! would silently replace a line the user gave, so the problem is refused,
//! naming both keys. A shape between the line's ends (within
//! [`ON_LINE_RAD`] in every angle) is on it.

use super::body::ProblemBody;
use crate::fmt::num;

/// How far (rad, in any angle) a named landing shape may lie from the
/// touchdown line and still count as on it: angles typed to ten decimal
/// places land within it; a different shape is ~0.1 rad or more away.
pub const ON_LINE_RAD: f64 = 1e-9;

/// What `technique.landing_shape = name` must be when that shape lies off
/// the touchdown line of `body` (the message's "expected …"); `None` when
/// it is on it (or is not one of the body's shapes: the reader has
/// already refused that).
pub(super) fn off_line_rule(body: &ProblemBody, name: &str) -> Option<String> {
    let shape = body.shapes.iter().find(|s| s.name == name)?;
    let (_, off) = body.nearest_on_line(&shape.shape);
    if off <= ON_LINE_RAD {
        return None;
    }
    let [a, b] = &body.touchdown_names;
    // The line's shapes are named where their names are short (the message
    // stays within 300 characters with 40-character names too).
    let line = if a.chars().count() + b.chars().count() <= 32 {
        format!(" ({a} → {b})")
    } else {
        String::new()
    };
    Some(format!(
        "a shape on the touchdown line strategy.touchdown_shapes{line} (the line window and \
         evaluate use); it is {} rad off it",
        num(super::round6(off))
    ))
}
