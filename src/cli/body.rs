//! `landing body`: a problem's segmental body, its named shapes (`Icm`, `r`,
//! ankle→CM angle) and segment table, and their stick figures.

use std::fmt::Write as _;
use std::path::PathBuf;

use landing::body::summary::{self, BodySummary};
use landing::body::{figure, Shape};
use landing::files::sweep_for;
use landing::output;

use super::failure::{usage, Failure};
use super::flags::{load, TextFormat};
use super::io::{file_flag, input_files, to_stdout, write_file_named};

/// `landing body` flags.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Problem file or built-in name with a [body] section.
    #[arg(default_value = "paper-gymnast")]
    problem: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: TextFormat,
    /// Also write the stick figures of every shape (SVG) to this file.
    #[arg(long)]
    svg: Option<PathBuf>,
}

/// Print the body and write its figure.
pub fn run(a: Args) -> Result<(), Failure> {
    let problem = load(&a.problem)?;
    // The document is the library's (`landing::body::summary`, also the
    // Python package's `Problem.body()`); this command only formats it.
    let doc = summary::summary(&problem).map_err(usage)?;
    // The table or JSON goes to standard output: `--svg -` is refused.
    let svg_file = file_flag("--svg", a.svg.as_deref(), &input_files(&problem))?;
    let text = match a.format {
        TextFormat::Json => output::json(&doc),
        TextFormat::Table => table(&doc),
    };
    // `summary` succeeded, so the problem has a body.
    if let (Some(path), Some(pb)) = (svg_file, &problem.body) {
        let shapes: Vec<(&str, Shape)> = pb
            .shapes
            .iter()
            .map(|n| (n.name.as_str(), n.shape))
            .collect();
        let svg = figure::shapes_svg(&pb.body, &shapes);
        sweep_for(&path);
        write_file_named("--svg", &path, &svg)?;
    }
    to_stdout(&text)
}

/// Where a Yeadon body's mass comes from, for the table: the file's
/// `totalmass`, or Dempster's densities (and why, when the file has a
/// `totalmass` that is not positive).
fn mass_source(d: &BodySummary) -> String {
    match (d.mass_from.as_deref(), d.totalmass_kg) {
        (Some("totalmass"), _) => " (the file's totalmass)".to_string(),
        (Some(_), Some(m)) => format!(
            " (Dempster's densities: the file's totalmass {} is not positive, read as not weighed, as the \
             yeadon package reads it)",
            landing::fmt::num(m)
        ),
        (Some(_), None) => " (Dempster's densities: the file has no totalmass)".to_string(),
        (None, _) => String::new(),
    }
}

fn table(d: &BodySummary) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", output::printable(&d.problem));
    let _ = writeln!(
        s,
        "model {}{}; mass {:.3} kg{}{}; foot: toe {:.4} m, heel {:.4} m; standing CM height {:.4} m",
        d.model,
        d.formulas
            .as_ref()
            .map_or(String::new(), |f| format!(" ({f} formulas)")),
        d.mass_kg,
        mass_source(d),
        d.height_m
            .map_or(String::new(), |h| format!(", height {h} m")),
        d.toe_m,
        d.heel_m,
        d.cm_height_standing_m
    );
    let [a, b] = &d.touchdown_shapes;
    let _ = if a == b {
        writeln!(
            s,
            "touchdown line: {} only (one shape: a rigid flight)\n",
            output::printable(a)
        )
    } else {
        writeln!(
            s,
            "touchdown line: {} (s = 0) → {} (s = 1)\n",
            output::printable(a),
            output::printable(b)
        )
    };
    let _ = writeln!(
        s,
        "{:<20} {:>9} {:>9} {:>9} {:>10} {:>8} {:>12} {:>14}",
        "shape",
        "hip rad",
        "knee rad",
        "shoul rad",
        "Icm kgm²",
        "r m",
        "ankle∠CM rad",
        "CM standing m"
    );
    for r in &d.shapes {
        let name: String = output::printable(&r.name).chars().take(20).collect();
        let _ = writeln!(
            s,
            "{:<20} {:>9.4} {:>9.4} {:>9.4} {:>10.4} {:>8.4} {:>12.4} {:>14}",
            name,
            r.hip_flexion_rad,
            r.knee_flexion_rad,
            r.shoulder_flexion_rad,
            r.icm_kg_m2,
            r.r_m,
            r.ankle_cm_angle_rad,
            r.cm_height_standing_m
                .map_or("—".to_string(), |h| format!("{h:.4}"))
        );
    }
    let _ = writeln!(
        s,
        "\n{:<14} {:>5} {:>9} {:>9} {:>30} {:>9} {:>10}",
        "segment", "count", "mass kg", "length m", "from", "CM m", "gyration m"
    );
    for g in &d.segments {
        let _ = writeln!(
            s,
            "{:<14} {:>5} {:>9.4} {:>9.4} {:>30} {:>9.4} {:>10.4}",
            g.name, g.count, g.mass_kg, g.length_m, g.origin, g.cm_from_origin_m, g.gyration_m
        );
    }
    s
}
