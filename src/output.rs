//! Rendering results as CSV, JSON and tables, and writing files atomically.
//! The model modules return data; only this module (and [`crate::plot`])
//! turn it into text.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use serde::Serialize;

use crate::balance::BalanceRule;
use crate::window::Window;

/// The CSV header of `landing window` (one row per interval).
pub const WINDOW_CSV_HEADER: [&str; 10] = [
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
];

/// Windows as CSV: one row per interval; a window with no interval gets one
/// row whose `interval` and four window fields are empty.
pub fn windows_csv(windows: &[Window]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to a Vec cannot fail.
    let _ = w.write_record(WINDOW_CSV_HEADER);
    for win in windows {
        let head = [num(win.omega0_rad_s), num(win.icm_kg_m2), num(win.r_m)];
        let tail = [num(win.theta_f_min_rad), num(win.theta_f_max_rad)];
        if win.intervals.is_empty() {
            let row = head
                .iter()
                .cloned()
                .chain(std::iter::repeat_n(String::new(), 5))
                .chain(tail.iter().cloned());
            let _ = w.write_record(row);
        }
        for (k, iv) in win.intervals.iter().enumerate() {
            let row = head.iter().cloned().chain([
                k.to_string(),
                num(iv.theta0_min_rad),
                num(iv.theta0_max_rad),
                num(iv.width_rad()),
                num(iv.width_rad() / win.omega0_rad_s),
            ]);
            let _ = w.write_record(row.chain(tail.iter().cloned()));
        }
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

#[derive(Serialize)]
struct IntervalJson {
    interval: usize,
    theta0_min_rad: f64,
    theta0_max_rad: f64,
    width_rad: f64,
    time_in_window_s: f64,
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
}

#[derive(Serialize)]
struct WindowsJson<'a> {
    problem: &'a str,
    rule: BalanceRule,
    windows: Vec<WindowJson>,
}

/// Windows as one JSON object `{"problem", "rule", "windows": [...]}`.
pub fn windows_json(problem: &str, rule: BalanceRule, windows: &[Window]) -> String {
    let doc = WindowsJson {
        problem,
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
                        time_in_window_s: iv.width_rad() / w.omega0_rad_s,
                    })
                    .collect(),
            })
            .collect(),
    };
    json(&doc)
}

/// Windows as a table for people, radians and degrees.
pub fn windows_table(problem: &str, rule: BalanceRule, windows: &[Window]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{problem} — balance rule: {}", rule.as_str());
    let _ = writeln!(
        s,
        "{:>9} {:>8} {:>6} {:>3} {:>20} {:>18} {:>16} {:>9} {:>18}",
        "ω0 rad/s",
        "Icm kgm²",
        "r m",
        "#",
        "θ0 min…max rad",
        "θ0 min…max °",
        "width rad (°)",
        "time ms",
        "static θf rad"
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
                "{:>9.4} {:>8.4} {:>6.4} {:>3} {:>20} {:>18} {:>16} {:>9.3} {:>18}",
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
                1e3 * iv.width_rad() / w.omega0_rad_s,
                static_w
            );
        }
    }
    s
}

/// Pretty JSON with a trailing newline.
pub fn json<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".to_string());
    s.push('\n');
    s
}

/// A float in the shortest form that reads back to the same value.
pub fn num(x: f64) -> String {
    format!("{x}")
}

/// Write `contents` to `path` whole or not at all: into a temporary file in
/// the same folder, then renamed over `path`.
pub fn write_atomic(path: &Path, contents: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file name"))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = std::fs::write(&tmp, contents).and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
