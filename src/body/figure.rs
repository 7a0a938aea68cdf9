//! Stick figures as plain SVG text: (a) shapes side by side, to scale, CM
//! marked; (b) a touchdown posture with the foot flat on the floor and the
//! ankle→CM line at the lean `θ0` (landing model: positive leaning
//! backward, CM at `(−r sin θ, r cos θ)` from the ankle, `x` forward), with
//! lighter dashed "ghosts" at given leans (window edges).
//!
//! Figures are returned as `String`; writing them is the caller's job.

use std::fmt::Write as _;

use super::{Body, Pose, Shape};

/// Pixels per metre.
const SCALE_PX_M: f64 = 200.0;
/// Margin around the drawing (px).
const MARGIN_PX: f64 = 30.0;

pub use crate::fmt::escape_markup as escape;

/// Bounding box `[xmin, ymin, xmax, ymax]` of a pose's points (m).
fn bounds(p: &Pose) -> [f64; 4] {
    let pts = p.points();
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for q in pts {
        b[0] = b[0].min(q[0]);
        b[1] = b[1].min(q[1]);
        b[2] = b[2].max(q[0]);
        b[3] = b[3].max(q[1]);
    }
    b
}

/// Maps metres to SVG pixels: `x` right, `y` up in metres; `y` down in SVG.
struct View {
    x0_m: f64,
    y_top_m: f64,
}

impl View {
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            MARGIN_PX + (p[0] - self.x0_m) * SCALE_PX_M,
            MARGIN_PX + (self.y_top_m - p[1]) * SCALE_PX_M,
        )
    }
}

fn line(out: &mut String, v: &View, a: [f64; 2], b: [f64; 2], style: &str) {
    let (x1, y1) = v.px(a);
    let (x2, y2) = v.px(b);
    writeln!(
        out,
        r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" {style}/>"#
    )
    .expect("String write");
}

/// The nine segment lines of a stick figure (foot, legs, trunk and head,
/// arms), with `px` mapping metres to SVG pixels and `style` the stroke
/// attributes: shared by these figures and the flight strip.
pub(crate) fn segment_lines(
    out: &mut String,
    px: impl Fn([f64; 2]) -> (f64, f64),
    p: &Pose,
    style: &str,
) {
    let segments = [
        (p.heel_m, p.toe_m),
        (p.heel_m, p.ankle_m),
        (p.toe_m, p.ankle_m),
        (p.ankle_m, p.knee_m),
        (p.knee_m, p.hip_m),
        (p.hip_m, p.shoulder_m),
        (p.shoulder_m, p.head_top_m),
        (p.shoulder_m, p.elbow_m),
        (p.elbow_m, p.hand_m),
    ];
    for (a, b) in segments {
        let (x1, y1) = px(a);
        let (x2, y2) = px(b);
        let _ = writeln!(
            out,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" {style}/>"#
        );
    }
}

/// Draws one stick figure; `style` sets the stroke attributes.
fn stick(out: &mut String, v: &View, p: &Pose, style: &str) {
    segment_lines(out, |m| v.px(m), p, style);
    let (hx, hy) = v.px(p.head_top_m);
    writeln!(
        out,
        r#"<circle cx="{hx:.1}" cy="{hy:.1}" r="3" {style} fill="none"/>"#
    )
    .expect("String write");
}

fn cm_mark(out: &mut String, v: &View, cm: [f64; 2], opacity: f64) {
    let (x, y) = v.px(cm);
    writeln!(
        out,
        r##"<circle cx="{x:.1}" cy="{y:.1}" r="5" fill="#c0392b" fill-opacity="{opacity}" stroke="none"><title>CM</title></circle>"##
    )
    .expect("String write");
}

fn svg_open(out: &mut String, width_px: f64, height_px: f64) {
    writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width_px:.0}" height="{height_px:.0}" viewBox="0 0 {width_px:.0} {height_px:.0}" font-family="sans-serif" font-size="12">"#
    )
    .expect("String write");
    writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#).expect("String write");
}

/// Every shape of `shapes` (label, shape) side by side, trunk vertical, to
/// one scale (200 px/m), the CM marked and the label below each.
pub fn shapes_svg(body: &Body, shapes: &[(&str, Shape)]) -> String {
    const GAP_M: f64 = 0.25;
    let poses: Vec<Pose> = shapes.iter().map(|(_, s)| body.pose(s)).collect();
    let boxes: Vec<[f64; 4]> = poses.iter().map(bounds).collect();
    // Each box's bottom lies below its top: the span of both is the shapes'.
    let (y_bottom, y_top) = crate::plot::span(boxes.iter().flat_map(|b| [b[1], b[3]]));
    let width_m: f64 = boxes.iter().map(|b| b[2] - b[0] + GAP_M).sum::<f64>() - GAP_M;
    let label_px = 24.0;
    let mut out = String::new();
    svg_open(
        &mut out,
        2.0 * MARGIN_PX + width_m.max(0.0) * SCALE_PX_M,
        2.0 * MARGIN_PX + (y_top - y_bottom).max(0.0) * SCALE_PX_M + label_px,
    );
    let mut x_m = 0.0;
    for ((label, _), (pose, b)) in shapes.iter().zip(poses.iter().zip(boxes.iter())) {
        // Shift this pose so its box starts at x_m.
        let moved = pose.placed([b[0], 0.0], 0.0, [x_m, 0.0]);
        let v = View {
            x0_m: 0.0,
            y_top_m: y_top,
        };
        stick(
            &mut out,
            &v,
            &moved,
            r##"stroke="#222" stroke-width="2.5" stroke-linecap="round""##,
        );
        cm_mark(&mut out, &v, moved.cm_m, 1.0);
        let (lx, _) = v.px([x_m + (b[2] - b[0]) / 2.0, 0.0]);
        let (_, ly) = v.px([0.0, y_bottom]);
        writeln!(
            out,
            r#"<text x="{lx:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            ly + 18.0,
            escape(label)
        )
        .expect("String write");
        x_m += b[2] - b[0] + GAP_M;
    }
    out.push_str("</svg>\n");
    out
}

/// The pose of `shape` at touchdown: foot flat (ankle `ankle_height_m` above
/// the floor at `x = 0`), rotated about the ankle so the ankle→CM line leans
/// `theta_rad` from the vertical (positive backward).
pub fn touchdown_pose(body: &Body, shape: &Shape, theta_rad: f64) -> Pose {
    let pose = body.pose(shape);
    let v = [
        pose.cm_m[0] - pose.ankle_m[0],
        pose.cm_m[1] - pose.ankle_m[1],
    ];
    let now = v[1].atan2(v[0]);
    let target = std::f64::consts::FRAC_PI_2 + theta_rad;
    pose.placed(pose.ankle_m, target - now, [0.0, body.ankle_height_m()])
}

/// Touchdown figure: `shape` rigid at lean `theta0_rad`, foot flat on the
/// floor with the toe `toe_m` ahead of and the heel `heel_m` behind the
/// ankle (the problem's foot, drawn instead of the body's), ghosts (lighter,
/// dashed) at each lean of `ghost_thetas_rad`, and `title` above.
pub fn touchdown_svg(
    body: &Body,
    shape: &Shape,
    theta0_rad: f64,
    ghost_thetas_rad: &[f64],
    toe_m: f64,
    heel_m: f64,
    title: &str,
) -> String {
    let h = body.ankle_height_m();
    let flat_foot = |p: Pose| Pose {
        toe_m: [toe_m, 0.0],
        heel_m: [-heel_m, 0.0],
        ..p
    };
    let main = flat_foot(touchdown_pose(body, shape, theta0_rad));
    let ghosts: Vec<Pose> = ghost_thetas_rad
        .iter()
        .map(|t| flat_foot(touchdown_pose(body, shape, *t)))
        .collect();
    let mut b = bounds(&main);
    for g in &ghosts {
        let gb = bounds(g);
        b = [
            b[0].min(gb[0]),
            b[1].min(gb[1]),
            b[2].max(gb[2]),
            b[3].max(gb[3]),
        ];
    }
    let x0 = b[0].min(-0.3);
    let x1 = b[2].max(0.3);
    let title_px = 20.0;
    let v = View {
        x0_m: x0,
        y_top_m: b[3] + title_px / SCALE_PX_M,
    };
    let mut out = String::new();
    svg_open(
        &mut out,
        2.0 * MARGIN_PX + (x1 - x0) * SCALE_PX_M,
        2.0 * MARGIN_PX + (b[3] + title_px / SCALE_PX_M) * SCALE_PX_M,
    );
    line(
        &mut out,
        &v,
        [x0, 0.0],
        [x1, 0.0],
        r##"stroke="#888" stroke-width="1""##,
    );
    line(
        &mut out,
        &v,
        [0.0, h],
        [0.0, b[3]],
        r##"stroke="#888" stroke-width="1" stroke-dasharray="2 4""##,
    );
    for g in &ghosts {
        stick(
            &mut out,
            &v,
            g,
            r##"stroke="#999" stroke-width="2" stroke-dasharray="6 4" stroke-opacity="0.6""##,
        );
        cm_mark(&mut out, &v, g.cm_m, 0.4);
    }
    line(
        &mut out,
        &v,
        main.ankle_m,
        main.cm_m,
        r##"stroke="#c0392b" stroke-width="1" stroke-dasharray="4 3""##,
    );
    stick(
        &mut out,
        &v,
        &main,
        r##"stroke="#222" stroke-width="2.5" stroke-linecap="round""##,
    );
    cm_mark(&mut out, &v, main.cm_m, 1.0);
    writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}">{} (θ0 = {:.1}°)</text>"#,
        MARGIN_PX,
        MARGIN_PX,
        escape(title),
        theta0_rad.to_degrees()
    )
    .expect("String write");
    out.push_str("</svg>\n");
    out
}
