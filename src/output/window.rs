//! The landing-window documents (docs/model.md §4): `landing window` as
//! CSV (with or without the touchdown shapes), JSON and a table.

use std::fmt::Write as _;

use serde::Serialize;

use crate::fmt::num;

use crate::balance::BalanceRule;
use crate::window::{Interval, Window};

use super::{csv_text, json, printable};

/// The CSV header of `landing window` (one row per interval). `cut` is
/// empty for an interval bounded by balance edges on both sides, else
/// `below`, `above` or `both`: that end is the `θ0` search bound, not an edge.
pub const WINDOW_CSV_HEADER: [&str; 11] = [
    "omega0_rad_s",
    "icm_kg_m2",
    "r_m",
    "interval",
    "theta0_min_rad",
    "theta0_max_rad",
    "width_rad",
    "time_in_window_s",
    "theta_f_min_rad",
    "theta_f_max_rad",
    "cut",
];

/// Columns `landing window` adds after [`WINDOW_CSV_HEADER`]: the touchdown
/// shape at the row's `Icm` (position `s` on the touchdown line and the three
/// angles, rad); empty for a problem without a body.
pub const WINDOW_SHAPE_COLUMNS: [&str; 4] = [
    "s",
    "hip_flexion_rad",
    "knee_flexion_rad",
    "shoulder_flexion_rad",
];

/// The four shape cells of a row: `s` and the three angles, or four empty
/// cells without a shape.
pub fn shape_cells(shape: Option<&crate::problem::TouchdownShape>) -> [String; 4] {
    match shape {
        Some(t) => [
            num(t.s),
            num(t.hip_flexion_rad),
            num(t.knee_flexion_rad),
            num(t.shoulder_flexion_rad),
        ],
        None => Default::default(),
    }
}

/// A shape for people: `hip 91.7°, knee 0.0°, shoulder 17.2° (s = 0.00)`.
pub fn shape_text(t: &crate::problem::TouchdownShape) -> String {
    format!(
        "hip {:.1}°, knee {:.1}°, shoulder {:.1}° (s = {:.3})",
        t.hip_flexion_rad.to_degrees(),
        t.knee_flexion_rad.to_degrees(),
        t.shoulder_flexion_rad.to_degrees(),
        t.s
    )
}

/// Windows as CSV for `landing window`: [`windows_csv`]'s columns, then
/// [`WINDOW_SHAPE_COLUMNS`] from `problem` (empty without a body).
pub fn windows_csv_with_shapes(problem: &crate::Problem, windows: &[Window]) -> String {
    let base = windows_csv(windows);
    let mut out = String::with_capacity(base.len() * 2);
    let mut lines = base.lines();
    if let Some(h) = lines.next() {
        out.push_str(h);
        out.push(',');
        out.push_str(&WINDOW_SHAPE_COLUMNS.join(","));
        out.push('\n');
    }
    // Rows follow the windows in order: one per interval, or one for an
    // empty window.
    let mut rows = lines;
    for win in windows {
        let cells = shape_cells(problem.touchdown_shape(win.icm_kg_m2).as_ref()).join(",");
        for _ in 0..win.intervals.len().max(1) {
            if let Some(r) = rows.next() {
                out.push_str(r);
                out.push(',');
                out.push_str(&cells);
                out.push('\n');
            }
        }
    }
    out
}

/// `""`, `"below"`, `"above"` or `"both"`: which ends of `iv` are the search
/// bound.
pub fn cut_label(iv: &Interval) -> &'static str {
    match (iv.cut_below, iv.cut_above) {
        (false, false) => "",
        (true, false) => "below",
        (false, true) => "above",
        (true, true) => "both",
    }
}

/// Windows as CSV: one row per interval; a window with no interval gets one
/// row whose `interval` and four window fields are empty.
pub fn windows_csv(windows: &[Window]) -> String {
    let mut rows: Vec<Vec<String>> = Vec::new();
    for win in windows {
        let head = [num(win.omega0_rad_s), num(win.icm_kg_m2), num(win.r_m)];
        let tail = [num(win.theta_f_min_rad), num(win.theta_f_max_rad)];
        if win.intervals.is_empty() {
            let row = head
                .iter()
                .cloned()
                .chain(std::iter::repeat_n(String::new(), 5))
                .chain(tail.iter().cloned())
                .chain([String::new()]);
            rows.push(row.collect());
        }
        for (k, iv) in win.intervals.iter().enumerate() {
            let row = head.iter().cloned().chain([
                k.to_string(),
                num(iv.theta0_min_rad),
                num(iv.theta0_max_rad),
                num(iv.width_rad()),
                num(iv.width_rad() / win.omega0_rad_s.abs()),
            ]);
            let cut = cut_label(iv).to_string();
            rows.push(row.chain(tail.iter().cloned()).chain([cut]).collect());
        }
    }
    csv_text(&WINDOW_CSV_HEADER, rows)
}

#[derive(Serialize)]
struct IntervalJson {
    interval: usize,
    theta0_min_rad: f64,
    theta0_max_rad: f64,
    width_rad: f64,
    time_in_window_s: f64,
    cut_below: bool,
    cut_above: bool,
}

#[derive(Serialize)]
struct WindowJson {
    omega0_rad_s: f64,
    icm_kg_m2: f64,
    r_m: f64,
    theta_f_min_rad: f64,
    theta_f_max_rad: f64,
    width_rad: f64,
    time_in_window_s: f64,
    intervals: Vec<IntervalJson>,
    shape: Option<crate::problem::TouchdownShape>,
}

#[derive(Serialize)]
struct WindowsJson<'a> {
    problem: &'a str,
    rule: BalanceRule,
    windows: Vec<WindowJson>,
}

/// Windows as one JSON object `{"problem", "rule", "windows": [...]}`.
/// Each window also has `"shape"`: the touchdown shape at its `Icm`
/// (`{"s", "hip_flexion_rad", "knee_flexion_rad", "shoulder_flexion_rad"}`),
/// `null` without a body.
pub fn windows_json(problem: &crate::Problem, rule: BalanceRule, windows: &[Window]) -> String {
    let doc = WindowsJson {
        problem: &problem.name,
        rule,
        windows: windows
            .iter()
            .map(|w| WindowJson {
                omega0_rad_s: w.omega0_rad_s,
                icm_kg_m2: w.icm_kg_m2,
                r_m: w.r_m,
                theta_f_min_rad: w.theta_f_min_rad,
                theta_f_max_rad: w.theta_f_max_rad,
                width_rad: w.width_rad(),
                time_in_window_s: w.time_in_window_s(),
                intervals: w
                    .intervals
                    .iter()
                    .enumerate()
                    .map(|(k, iv)| IntervalJson {
                        interval: k,
                        theta0_min_rad: iv.theta0_min_rad,
                        theta0_max_rad: iv.theta0_max_rad,
                        width_rad: iv.width_rad(),
                        time_in_window_s: iv.width_rad() / w.omega0_rad_s.abs(),
                        cut_below: iv.cut_below,
                        cut_above: iv.cut_above,
                    })
                    .collect(),
                shape: problem.touchdown_shape(w.icm_kg_m2),
            })
            .collect(),
    };
    json(&doc)
}

/// Windows as a table for people, radians and degrees.
pub fn windows_table(problem: &str, rule: BalanceRule, windows: &[Window]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} — balance rule: {}",
        printable(problem),
        rule.as_str()
    );
    let _ = writeln!(
        s,
        "{:>9} {:>8} {:>6} {:>3} {:>20} {:>18} {:>16} {:>9} {:>18} {:>5}",
        "ω0 rad/s",
        "Icm kgm²",
        "r m",
        "#",
        "θ0 min…max rad",
        "θ0 min…max °",
        "width rad (°)",
        "time ms",
        "static θf rad",
        "cut"
    );
    for w in windows {
        let static_w = format!("{:+.4}…{:+.4}", w.theta_f_min_rad, w.theta_f_max_rad);
        if w.intervals.is_empty() {
            let _ = writeln!(
                s,
                "{:>9.4} {:>8.4} {:>6.4} {:>3} {:>20} {:>18} {:>16} {:>9} {:>18}",
                w.omega0_rad_s, w.icm_kg_m2, w.r_m, "-", "no balanceable θ0", "", "", "", static_w
            );
        }
        for (k, iv) in w.intervals.iter().enumerate() {
            let _ = writeln!(
                s,
                "{:>9.4} {:>8.4} {:>6.4} {:>3} {:>20} {:>18} {:>16} {:>9.3} {:>18} {:>5}",
                w.omega0_rad_s,
                w.icm_kg_m2,
                w.r_m,
                k,
                format!("{:+.5}…{:+.5}", iv.theta0_min_rad, iv.theta0_max_rad),
                format!(
                    "{:+.2}…{:+.2}",
                    iv.theta0_min_rad.to_degrees(),
                    iv.theta0_max_rad.to_degrees()
                ),
                format!("{:.5} ({:.2})", iv.width_rad(), iv.width_rad().to_degrees()),
                1e3 * iv.width_rad() / w.omega0_rad_s.abs(),
                static_w,
                cut_label(iv)
            );
        }
    }
    s
}
