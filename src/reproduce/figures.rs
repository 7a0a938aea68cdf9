//! Figs. 4–9 as SVG documents (docs/model.md §4, §8).

use crate::charts;
use crate::model::Evaluation;
use crate::plot::{self, Chart, Corner, PlotError, Series, Style};
use crate::window::Window;

use super::Reproduction;

pub(super) fn line(label: String, points: Vec<(f64, f64)>, colour: usize, style: Style) -> Series {
    Series {
        label,
        points,
        colour,
        style,
    }
}

/// Figs. 4–9 as SVG documents.
pub fn figures(r: &Reproduction) -> Vec<(String, Result<String, PlotError>)> {
    let size = (900, 620);
    let ds = r.dismounts();
    let mut figs = Vec::new();

    // Fig. 4: bands of landing windows and static windows in (θ0, ω0).
    let s4 = ds
        .iter()
        .enumerate()
        .flat_map(|(k, d)| {
            let mut s = charts::band_series(d.label, k, &d.windows, true);
            s.extend(charts::static_series(d.label, k, &d.windows));
            s
        })
        .collect();
    figs.push((
        "fig4.svg",
        vec![Chart {
            x_range: Some((-0.4, 0.1)),
            y_range: Some((5.0, 20.0)),
            legend: Corner::LowerLeft,
            ..charts::band_chart(
                &format!("Fig. 4 — landing windows ({} rule)", r.rule.as_str()),
                s4,
            )
        }],
    ));

    // Figs. 5–7: post-impact state and impulses on the boundaries, against θ0.
    let on_boundaries = |f: fn(&Evaluation) -> f64| {
        let mut s = Vec::new();
        for (k, d) in ds.iter().enumerate() {
            s.push(line(
                format!("{} θ0_min boundary", d.label),
                d.forward.iter().map(|e| (e.theta0_rad, f(e))).collect(),
                k,
                Style::Line,
            ));
            s.push(line(
                format!("{} θ0_max boundary", d.label),
                d.backward.iter().map(|e| (e.theta0_rad, f(e))).collect(),
                k,
                Style::Dashed,
            ));
        }
        s
    };
    let chart = |title: &str, y: &str, yr: (f64, f64), series| Chart {
        title: title.into(),
        x_label: "θ0 (rad)".into(),
        y_label: y.into(),
        x_range: Some((-0.4, 0.0)),
        y_range: Some(yr),
        series,
        legend: Corner::UpperLeft,
    };
    figs.push((
        "fig5.svg",
        vec![chart(
            "Fig. 5 — post-impact θi",
            "θi (rad)",
            (-0.06, 0.16),
            on_boundaries(|e| e.theta_i_rad),
        )],
    ));
    figs.push((
        "fig6.svg",
        vec![chart(
            "Fig. 6 — post-impact ωi",
            "ωi (rad/s)",
            (-1.2, 0.2),
            on_boundaries(|e| e.omega_i_rad_s),
        )],
    ));
    figs.push((
        "fig7.svg",
        vec![
            chart(
                "Fig. 7 — x impulse Jx",
                "Jx (N s)",
                (-180.0, -40.0),
                on_boundaries(|e| e.impulse_x_n_s),
            ),
            chart(
                "Fig. 7 — y impulse Jy",
                "Jy (N s)",
                (500.0, 530.0),
                on_boundaries(|e| e.impulse_y_n_s),
            ),
        ],
    ));

    // Figs. 8–9: width and time in window against ω0, on the paper's axes.
    let bands: Vec<(&str, &[Window])> =
        ds.iter().map(|d| (d.label, d.windows.as_slice())).collect();
    let fixed = |chart: Chart, y_range: (f64, f64)| Chart {
        x_range: Some((5.0, 20.0)),
        y_range: Some(y_range),
        ..chart
    };
    figs.push((
        "fig8.svg",
        vec![fixed(
            charts::against_omega0(
                "Fig. 8 — window width θ0_max − θ0_min",
                "θ0_max − θ0_min (rad)",
                &bands,
                Window::width_rad,
            ),
            (0.075, 0.105),
        )],
    ));
    figs.push((
        "fig9.svg",
        vec![fixed(
            charts::against_omega0(
                "Fig. 9 — time in window",
                "time (s)",
                &bands,
                Window::time_in_window_s,
            ),
            (0.005, 0.015),
        )],
    ));

    figs.into_iter()
        .map(|(name, panels)| {
            let w = size.0 * panels.len() as u32;
            (name.to_string(), plot::svg(&panels, (w, size.1)))
        })
        .collect()
}
