//! The flight as an SVG strip of stick figures: the body every ~0.1 s from
//! take-off to touchdown at its true height above the floor, spread
//! sideways so that the figures do not overlap (each moved right by a fixed
//! step on top of its CM travel), the opening drawn in another colour and
//! labelled, and the touchdown posture last over its floor mark, with the
//! `θ0` window's edges as dashed ghosts (rotated about the ankle).
//!
//! Returned as a `String`; writing it is the caller's job.

use std::fmt::Write as _;

use super::{Arrival, Flight, Phase, Takeoff};
use crate::body::figure::escape;
use crate::body::Pose;

/// Pixels per metre.
const SCALE_PX_M: f64 = 120.0;
/// Margin (px).
const MARGIN_PX: f64 = 30.0;
/// Sideways spread per figure (m).
const SPREAD_M: f64 = 0.9;

fn shifted(p: &Pose, dx: f64) -> Pose {
    p.placed([0.0, 0.0], 0.0, [dx, 0.0])
}

struct View {
    x0: f64,
    y_top: f64,
}

impl View {
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            MARGIN_PX + (p[0] - self.x0) * SCALE_PX_M,
            MARGIN_PX + 20.0 + (self.y_top - p[1]) * SCALE_PX_M,
        )
    }
}

fn stick(out: &mut String, v: &View, p: &Pose, style: &str) {
    crate::body::figure::segment_lines(out, |m| v.px(m), p, style);
    let (cx, cy) = v.px(p.cm_m);
    let _ = writeln!(
        out,
        r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="3" fill="#c0392b"/>"##
    );
}

/// The strip for the flight of `takeoff` opening at `open_s`: figures every
/// `every_s` (about 0.1 s) to touchdown (or, without one, to the time the
/// ankle came down), the touchdown posture with ghosts at each lean of
/// `ghost_thetas_rad` (the `θ0` window edges), and `title` above.
pub fn flight_svg(
    flight: &Flight,
    takeoff: &Takeoff,
    open_s: f64,
    every_s: f64,
    ghost_thetas_rad: &[f64],
    title: &str,
) -> String {
    let arrival = flight.fly_unchecked(takeoff, open_s);
    let landed = matches!(arrival, Arrival::Touchdown(_));
    let end_s = flight.end_of(&arrival, takeoff, open_s);
    let step = if every_s.is_finite() && every_s > 0.0 {
        every_s
    } else {
        0.1
    };
    let count = (end_s / step).floor().max(0.0) as usize;
    let mut times: Vec<f64> = (0..=count).map(|i| i as f64 * step).collect();
    if times.last().is_some_and(|t| end_s - t < 0.3 * step) && times.len() > 1 {
        times.pop();
    }
    times.push(end_s);
    let last = times.len() - 1;
    let figures: Vec<(f64, Pose, Phase)> = times
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let s = flight.state_at(takeoff, open_s, t);
            let p = flight.pose_at(takeoff, open_s, t);
            (t, shifted(&p, i as f64 * SPREAD_M), s.phase)
        })
        .collect();
    // Ghosts: the touchdown pose rotated about its ankle to each lean.
    let (_, td_pose, _) = &figures[last];
    let theta_now = {
        let v = [
            td_pose.cm_m[0] - td_pose.ankle_m[0],
            td_pose.cm_m[1] - td_pose.ankle_m[1],
        ];
        (-v[0]).atan2(v[1])
    };
    let ghosts: Vec<Pose> = ghost_thetas_rad
        .iter()
        .map(|th| td_pose.placed(td_pose.ankle_m, th - theta_now, td_pose.ankle_m))
        .collect();
    let mut b = [f64::INFINITY, 0.0_f64, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for p in figures.iter().map(|f| &f.1).chain(ghosts.iter()) {
        for q in p.points() {
            b[0] = b[0].min(q[0]);
            b[1] = b[1].min(q[1]);
            b[2] = b[2].max(q[0]);
            b[3] = b[3].max(q[1]);
        }
    }
    let v = View {
        x0: b[0] - 0.1,
        y_top: b[3] + 0.1,
    };
    let width = 2.0 * MARGIN_PX + (b[2] - b[0] + 0.2) * SCALE_PX_M;
    let height = 2.0 * MARGIN_PX + 20.0 + (b[3] - b[1] + 0.2) * SCALE_PX_M + 20.0;
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        out,
        r#"<text x="{MARGIN_PX}" y="{:.1}" font-size="13">{}</text>"#,
        MARGIN_PX,
        escape(title)
    );
    // Floor.
    let (fx1, fy) = v.px([b[0] - 0.1, 0.0]);
    let (fx2, _) = v.px([b[2] + 0.1, 0.0]);
    let _ = writeln!(
        out,
        r##"<line x1="{fx1:.1}" y1="{fy:.1}" x2="{fx2:.1}" y2="{fy:.1}" stroke="#888" stroke-width="1"/>"##
    );
    for g in &ghosts {
        stick(
            &mut out,
            &v,
            g,
            r##"stroke="#999" stroke-width="1.5" stroke-dasharray="5 3" stroke-opacity="0.7""##,
        );
    }
    let mut opening_labelled = false;
    for (i, (t, p, phase)) in figures.iter().enumerate() {
        let style = if i == last {
            if landed {
                r##"stroke="#111" stroke-width="2.5" stroke-linecap="round""##
            } else {
                r##"stroke="#c0392b" stroke-width="2.5" stroke-linecap="round""##
            }
        } else if *phase == Phase::Opening {
            r##"stroke="#2e86c1" stroke-width="2" stroke-linecap="round""##
        } else {
            r##"stroke="#555" stroke-width="1.5" stroke-linecap="round""##
        };
        stick(&mut out, &v, p, style);
        let (lx, _) = v.px([p.cm_m[0], 0.0]);
        let (_, ly) = v.px([0.0, b[1]]);
        let _ = writeln!(
            out,
            r#"<text x="{lx:.1}" y="{:.1}" text-anchor="middle">{:.2} s</text>"#,
            ly + 14.0,
            t
        );
        if *phase == Phase::Opening && !opening_labelled {
            opening_labelled = true;
            let (ox, oy) = v.px([p.cm_m[0], p.head_top_m[1].max(p.cm_m[1]) + 0.25]);
            let _ = writeln!(
                out,
                r##"<text x="{ox:.1}" y="{oy:.1}" text-anchor="middle" fill="#2e86c1">opening at {open_s:.3} s</text>"##
            );
        }
    }
    let (tx, ty) = v.px([figures[last].1.ankle_m[0], b[3]]);
    let label = if landed { "touchdown" } else { "no landing" };
    let _ = writeln!(
        out,
        r#"<text x="{tx:.1}" y="{:.1}" text-anchor="middle">{label}</text>"#,
        ty - 4.0
    );
    out.push_str("</svg>\n");
    out
}
