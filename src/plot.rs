//! SVG line charts (plotters, SVG backend only: plain `<text>`, no fonts
//! needed).

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use thiserror::Error;

/// A chart that could not be drawn.
#[derive(Debug, Error)]
#[error("drawing {chart}: {reason}")]
pub struct PlotError {
    /// The chart's title.
    pub chart: String,
    /// What plotters reported.
    pub reason: String,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// Markers only.
    Points,
    /// A filled polygon (the points go round its outline).
    Fill,
    /// Separate segments between consecutive pairs of points (error bars).
    Segments,
}

/// One series of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; empty for no legend entry.
    pub label: String,
    /// `(x, y)` in data units.
    pub points: Vec<(f64, f64)>,
    /// Index into the palette.
    pub colour: usize,
    /// How it is drawn.
    pub style: Style,
}

/// One chart panel.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Shown above the panel.
    pub title: String,
    /// Horizontal axis label, with its unit.
    pub x_label: String,
    /// Vertical axis label, with its unit.
    pub y_label: String,
    /// Axis ranges; `None`: fitted to the data with a 5% margin.
    pub x_range: Option<(f64, f64)>,
    /// As `x_range`, for the vertical axis.
    pub y_range: Option<(f64, f64)>,
    /// What is drawn, in order.
    pub series: Vec<Series>,
    /// Where the legend goes.
    pub legend: Corner,
}

/// A corner of the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Corner {
    /// Top right (the default).
    #[default]
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn colour(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

/// The smallest and largest of `values`: `(∞, −∞)` when there are none
/// (NaN is skipped, as `f64::min` does). The one min/max fold.
pub fn span(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        })
}

fn fitted(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = span(values.filter(|v| v.is_finite()));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// Render panels side by side into one SVG document.
pub fn svg(panels: &[Chart], size: (u32, u32)) -> Result<String, PlotError> {
    let mut out = String::new();
    let name = panels.first().map(|c| c.title.clone()).unwrap_or_default();
    let err = |e: &dyn std::fmt::Display| PlotError {
        chart: name.clone(),
        reason: e.to_string(),
    };
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let areas = root.split_evenly((1, panels.len().max(1)));
        for (chart, area) in panels.iter().zip(areas.iter()) {
            draw(chart, area).map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok(out)
}

fn draw(chart: &Chart, area: &DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String> {
    let (x0, x1) = chart.x_range.unwrap_or_else(|| {
        fitted(
            chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0)),
        )
    });
    let (y0, y1) = chart.y_range.unwrap_or_else(|| {
        fitted(
            chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1)),
        )
    });
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(strip)?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&tick_label)
        .y_label_formatter(&tick_label)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(strip)?;
    // Fills first, so lines stay visible on top.
    let mut order: Vec<&Series> = chart
        .series
        .iter()
        .filter(|s| s.style == Style::Fill)
        .collect();
    order.extend(chart.series.iter().filter(|s| s.style != Style::Fill));
    for s in order {
        let c = colour(s.colour);
        let pts = s.points.clone();
        let labelled = !s.label.is_empty();
        match s.style {
            Style::Fill => {
                let a = ctx
                    .draw_series(std::iter::once(Polygon::new(pts, c.mix(0.18).filled())))
                    .map_err(strip)?;
                if labelled {
                    a.label(&s.label).legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 20, y + 5)], c.mix(0.3).filled())
                    });
                }
            }
            Style::Line => {
                let a = ctx
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                    .map_err(strip)?;
                if labelled {
                    a.label(&s.label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                    });
                }
            }
            Style::Dashed => {
                let a = ctx
                    .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(1)))
                    .map_err(strip)?;
                if labelled {
                    a.label(&s.label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 8, y)], c.stroke_width(1))
                    });
                }
            }
            Style::Points => {
                let a = ctx
                    .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
                    .map_err(strip)?;
                if labelled {
                    a.label(&s.label)
                        .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
                }
            }
            Style::Segments => {
                let segments: Vec<PathElement<(f64, f64)>> = pts
                    .chunks_exact(2)
                    .map(|p| PathElement::new(vec![p[0], p[1]], c.stroke_width(2)))
                    .collect();
                let a = ctx.draw_series(segments).map_err(strip)?;
                if labelled {
                    a.label(&s.label).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                    });
                }
            }
        }
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(match chart.legend {
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        })
        .draw()
        .map_err(strip)?;
    Ok(())
}

fn strip(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// An axis label as plotters writes it by default, without the sign of a
/// zero: a tick at 0 reached by steps of 0.05 from −0.4 lands a rounding
/// below it and was labelled `-0.0` (Figs. 4–7).
fn tick_label(v: &f64) -> String {
    let s = <RangedCoordf64 as ValueFormatter<f64>>::format(v);
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::tick_label;

    /// A zero that rounding put below 0 is labelled `0.0`, as plotters
    /// labels an exact 0; other labels are plotters' own.
    #[test]
    fn a_zero_tick_has_no_sign() {
        assert_eq!(tick_label(&(-0.4 + 8.0 * 0.05)), "0.0");
        assert_eq!(tick_label(&-0.0), "0.0");
        assert_eq!(tick_label(&0.0), "0.0");
        assert_eq!(tick_label(&-0.05), "-0.05");
        assert_eq!(tick_label(&12.5), "12.5");
    }
}
