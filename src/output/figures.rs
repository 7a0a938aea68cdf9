//! The SVG figures of the outputs: a touchdown posture (of a plan target
//! or a flight target), its stand-in when there is none, and rows and
//! columns of figures (docs/model.md §6.9, §11.10).

use super::printable;

/// The `--svg` picture of a plan with no posture to draw: problem `name`
/// and `why` on one line (no target is a result, not an error).
pub fn no_posture_svg(name: &str, why: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"80\" viewBox=\"0 0 640 80\">\n\
         <rect width=\"640\" height=\"80\" fill=\"white\"/>\n\
         <text x=\"16\" y=\"45\" font-family=\"sans-serif\" font-size=\"16\">{}: {}</text>\n</svg>\n",
        crate::fmt::escape_markup(name),
        crate::fmt::escape_markup(why)
    )
}

/// The recommended touchdown posture of `t` as SVG
/// ([`crate::body::figure::touchdown_svg`]): the body at `θ0` over the
/// problem's foot, the window edges as ghosts, titled `title`. A problem
/// without a body is drawn with the `paper-gymnast` body at the nearest
/// `Icm` of its touchdown line, and the title says "illustrative".
pub fn posture_svg(
    problem: &crate::Problem,
    t: &crate::plan::Target,
    title: &str,
) -> Option<String> {
    let p = problem.posture(t.icm_kg_m2)?;
    let label = if p.illustrative {
        format!(
            "{title} — illustrative body (paper-gymnast, de Leva), Icm {:.2} kg m²",
            t.icm_kg_m2
        )
    } else {
        format!("{title} — Icm {:.2} kg m²", t.icm_kg_m2)
    };
    Some(crate::body::figure::touchdown_svg(
        &p.body,
        &p.shape,
        t.theta0_rad,
        &[t.window_min_rad, t.window_max_rad],
        problem.gymnast.toe_m,
        problem.gymnast.heel_m,
        &printable(&label),
    ))
}

/// Several SVG documents side by side in one (each nested at its own width,
/// read from its `width="…"`).
pub fn svg_row(items: &[String]) -> String {
    svg_stack(items, false)
}

/// Several SVG documents one above the other in one (each nested at its
/// own height).
pub fn svg_column(items: &[String]) -> String {
    svg_stack(items, true)
}

fn svg_stack(items: &[String], vertical: bool) -> String {
    let size = |svg: &str, attr: &str| -> f64 {
        let key = format!("{attr}=\"");
        svg.find(&key)
            .and_then(|i| svg[i + key.len()..].split('"').next()?.parse().ok())
            .unwrap_or(0.0)
    };
    let along = if vertical { "height" } else { "width" };
    let across = if vertical { "width" } else { "height" };
    let length: f64 = items.iter().map(|s| size(s, along)).sum();
    let breadth = items.iter().map(|s| size(s, across)).fold(0.0, f64::max);
    let (width, height) = if vertical {
        (breadth, length)
    } else {
        (length, breadth)
    };
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\">\n"
    );
    let mut at = 0.0;
    for svg in items {
        let (x, y) = if vertical { (0.0, at) } else { (at, 0.0) };
        out.push_str(&svg.replacen("<svg ", &format!("<svg x=\"{x:.0}\" y=\"{y:.0}\" "), 1));
        at += size(svg, along);
    }
    out.push_str("</svg>\n");
    out
}

/// The recommended touchdown posture of a flight target as SVG: the
/// landing shape at the target's `θ0` over the problem's foot, the edges of
/// the `θ0` window interval containing it as ghosts. `None` without a
/// touchdown or a flight.
pub fn flight_posture_svg(
    problem: &crate::Problem,
    t: &crate::plan::flight::FlightTarget,
    title: &str,
) -> Option<String> {
    let td = t.touchdown?;
    let flight = problem.flight_at(t.s)?.ok()?;
    let edges: Vec<f64> = flight
        .theta0_window(&td, &problem.landing_settings())
        .iter()
        .find(|iv| iv.theta0_min_rad <= td.theta0_rad && td.theta0_rad <= iv.theta0_max_rad)
        .map_or_else(Vec::new, |iv| vec![iv.theta0_min_rad, iv.theta0_max_rad]);
    Some(crate::body::figure::touchdown_svg(
        flight.body(),
        &t.landing_shape,
        td.theta0_rad,
        &edges,
        problem.gymnast.toe_m,
        problem.gymnast.heel_m,
        &printable(&format!(
            "{title} — open at {:.1} ms, Icm {:.2} kg m²",
            1e3 * t.open_s,
            td.icm_kg_m2
        )),
    ))
}
