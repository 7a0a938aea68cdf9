//! Rendering results as CSV, JSON and tables. The model modules return
//! data; only this module (and [`crate::plot`], [`crate::html`]) turn it
//! into text; the command line writes it.
//!
//! One file per document: the landing windows (`window.rs`), the plans
//! without a flight (`plan.rs`) and with one (`flight.rs`), and the SVG
//! figures (`figures.rs`); this file holds the helpers they share.

mod figures;
mod flight;
mod plan;
mod window;

pub use figures::{flight_posture_svg, no_posture_svg, posture_svg, svg_column, svg_row};
pub use flight::{
    flight_plan_csv, flight_plan_table, flight_recommendation, verdict_label,
    FLIGHT_PLAN_CSV_COLUMNS,
};
pub use plan::{
    plan_csv, plan_table, recommendation, touchdown_plan_kind, FAILURE_CSV_COLUMNS,
    PLAN_CSV_COLUMNS,
};
pub use window::{
    cut_label, shape_cells, shape_text, windows_csv, windows_csv_with_shapes, windows_json,
    windows_table, WINDOW_CSV_HEADER, WINDOW_SHAPE_COLUMNS,
};

use serde::Serialize;

/// CSV text from a header and rows (in memory: writing cannot fail).
pub fn csv_text<R, F>(header: &[&str], rows: R) -> String
where
    R: IntoIterator<Item = F>,
    F: IntoIterator<Item = String>,
{
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(header);
    for row in rows {
        let _ = w.write_record(row);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// Pretty JSON with a trailing newline.
pub fn json<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).unwrap_or_else(|_| "null".to_string());
    s.push('\n');
    s
}

/// `s` with every control character (NUL, newline, escape, DEL, C1…)
/// written as a visible `\u{…}` escape: for one-line text fields of tables
/// and CSV, so a name cannot break a row or carry a raw NUL.
pub fn printable(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}
