//! `landing flight`: fly a flight problem from take-off to touchdown, land
//! it, and find its opening window; optionally write the trajectory (CSV)
//! and the stick-figure strip (SVG). The document is the library's
//! ([`landing::flight::summary`]); this module only formats it and writes
//! the files.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::anyhow;

use landing::flight::summary::{FlightRun, FlightSummary, SummaryError};
use landing::flight::NoLandingReason;
use landing::output;

use super::failure::{usage, Failure};
use super::flags::{load, TextFormat};
use super::io::{file_flag, input_files, same_target, to_stdout, write_files};

/// `landing flight` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem file with [takeoff] and [technique] (default: the floor
    /// double back tuck example, relative to the repository root).
    #[arg(default_value = "floor-double-back-tuck")]
    problem: String,
    /// Opening time (s after take-off) to fly instead of the problem's
    /// nominal `open_s`; not before the tuck is complete.
    #[arg(long, allow_hyphen_values = true, value_parser = super::flags::finite)]
    open_s: Option<f64>,
    /// Output format (the trajectory CSV goes to --csv FILE).
    #[arg(long, value_enum, default_value = "table")]
    format: TextFormat,
    /// Also write the trajectory (CSV: t, CM x/y, trunk angle, the three
    /// joint angles, Icm, trunk rate) to this file.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Also write the stick-figure strip of the flight (SVG) to this file.
    #[arg(long)]
    svg: Option<PathBuf>,
}

/// Fly, print, write.
pub fn run(a: Args) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    let inputs = input_files(&problem);
    let csv = file_flag("--csv", a.csv.as_deref(), &inputs)?;
    let svg = file_flag("--svg", a.svg.as_deref(), &inputs)?;
    if let (Some(c), Some(s)) = (&csv, &svg) {
        if same_target(c, s) {
            return Err(usage(anyhow!(
                "flags --csv and --svg = {}: expected two different files",
                c.display()
            )));
        }
    }
    let bad = |e: SummaryError| {
        usage(anyhow!(
            "{}",
            e.message_naming_open_s("flag --open-s", a.open_s.is_some())
        ))
    };
    let run = FlightRun::new(&problem, a.open_s).map_err(bad)?;
    let summary = run.summary().map_err(bad)?;
    let text = match a.format {
        TextFormat::Json => output::json(&summary),
        TextFormat::Table => table(&summary),
    };
    // Both files or neither: a failure writes no file.
    let csv_text = csv.as_ref().map(|_| run.trajectory_csv());
    let svg_text = svg.as_ref().map(|_| run.svg());
    let files: Vec<(&str, &std::path::Path, &str)> = [
        ("--csv", csv.as_deref(), csv_text.as_deref()),
        ("--svg", svg.as_deref(), svg_text.as_deref()),
    ]
    .into_iter()
    .filter_map(|(flag, path, text)| Some((flag, path?, text?)))
    .collect();
    write_files(&files)?;
    to_stdout(&text)
}

/// The human-readable summary.
fn table(s: &FlightSummary) -> String {
    let mut out = String::new();
    let t = &s.takeoff;
    let _ = writeln!(out, "{}", output::printable(&s.problem));
    let _ = writeln!(
        out,
        "take-off: CM {:.3} m up, vx {:+.3} m/s, vy {:+.3} m/s, H {:+.2} kg m²/s ({}), trunk {:+.4} rad, {} somersault{}",
        t.cm_height_m,
        t.vx_m_s,
        t.vy_m_s,
        t.angular_momentum_kg_m2_s,
        if t.angular_momentum_kg_m2_s > 0.0 { "backward" } else { "forward" },
        t.trunk_angle_rad,
        t.somersaults,
        if t.somersaults == 1 { "" } else { "s" }
    );
    let _ = writeln!(out, "opening at {:.4} s after take-off", s.open_s);
    match (&s.touchdown, &s.no_landing) {
        (Some(td), _) => {
            let _ = writeln!(
                out,
                "touchdown at {:.4} s: θ0 {:+.5} rad ({:+.2}°), ω0 {:+.4} rad/s, Icm {:.4} kg m², r {:.4} m, vx0 {:+.3} m/s, vy0 {:+.3} m/s, rotation {:.4} rad ({:.3} turns)",
                td.time_s,
                td.theta0_rad,
                td.theta0_rad.to_degrees(),
                td.omega0_rad_s,
                td.icm_kg_m2,
                td.r_m,
                td.vx0_m_s,
                td.vy0_m_s,
                td.rotation_rad,
                td.rotation_rad / std::f64::consts::TAU
            );
            let margin = s.margin_j.map_or("none (no impact root)".to_string(), |m| {
                format!("{m:+.3} J")
            });
            let _ = writeln!(
                out,
                "landing: {}{}, margin {margin}",
                s.verdict.replace('_', " "),
                s.rotation_error.map_or(String::new(), |r| format!(
                    " ({})",
                    match r {
                        landing::flight::RotationError::UnderRotated => "under-rotated",
                        landing::flight::RotationError::OverRotated => "over-rotated",
                    }
                ))
            );
            let w: Vec<String> = s
                .theta0_window
                .iter()
                .map(|i| format!("[{:+.5}, {:+.5}]", i.theta0_min_rad, i.theta0_max_rad))
                .collect();
            let _ = writeln!(
                out,
                "θ0 window at this touchdown: {} rad{}",
                if w.is_empty() {
                    "none".to_string()
                } else {
                    w.join(" ")
                },
                s.time_in_window_s.map_or(String::new(), |x| format!(
                    ", time in window {:.2} ms",
                    1e3 * x
                ))
            );
        }
        (None, Some(n)) => {
            let reason = n.reason.as_str().replace('_', " ");
            match s.floor_contact {
                Some(c) if n.reason == NoLandingReason::FloorBeforeLastHalfTurn => {
                    let _ = writeln!(
                        out,
                        "no landing: the {} reached the floor at {:.4} s, before the last half-turn (which would begin at {:.4} s, lean {:+.4} rad)",
                        c.point, c.time_s, n.time_s, n.lean_rad
                    );
                }
                Some(c) if n.reason == NoLandingReason::NoTouchdown => {
                    let _ = writeln!(
                        out,
                        "no landing: no touchdown found after {:.4} s (lean {:+.4} rad, phase {:?}); the {} reached the floor at {:.4} s",
                        n.time_s, n.lean_rad, n.phase, c.point, c.time_s
                    );
                }
                Some(c) => {
                    let _ = writeln!(
                        out,
                        "no landing: {reason} (the ankle came down at {:.4} s, lean {:+.4} rad, phase {:?}); the {} reached the floor first, at {:.4} s",
                        n.time_s, n.lean_rad, n.phase, c.point, c.time_s
                    );
                }
                None => {
                    let _ = writeln!(
                        out,
                        "no landing: {reason} at {:.4} s (lean {:+.4} rad, phase {:?})",
                        n.time_s, n.lean_rad, n.phase
                    );
                }
            }
        }
        (None, None) => {}
    }
    let q = &s.opening_search;
    let _ = writeln!(
        out,
        "opening window (open_s searched over [{:.4}, {:.4}] s, the {} range; {} flights):",
        q.open_lo_s,
        q.open_hi_s,
        if q.range_from == "problem" {
            "problem's"
        } else {
            "default"
        },
        q.flights
    );
    if s.opening_window.is_empty() {
        let _ = writeln!(out, "  none: no opening time in the range sticks");
    }
    for i in &s.opening_window {
        let _ = writeln!(
            out,
            "  {:.6} – {:.6} s  ({:.2} ms){}{}",
            i.open_min_s,
            i.open_max_s,
            i.width_ms,
            if i.cut_below {
                ", cut at the lower search bound"
            } else {
                ""
            },
            if i.cut_above {
                ", cut at the upper search bound"
            } else {
                ""
            }
        );
    }
    out
}
