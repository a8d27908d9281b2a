//! PNG plots without system fonts: plotters with its ab_glyph text renderer
//! and the DejaVu Sans face bundled by the `dejavu` crate.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;
use std::sync::Once;

/// The font family name the plots use.
pub(crate) const FONT: &str = "tailhook-sans";

pub(crate) fn register_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
            .unwrap_or_else(|_| panic!("the bundled DejaVu Sans font is valid"));
    });
}

/// Width of the plot area, px (the legend goes to its right).
pub(crate) const PLOT_WIDTH: u32 = 1000;
/// Height of the image, px.
pub(crate) const HEIGHT: u32 = 700;
/// Legend rows, px apart.
const LEGEND_ROW: i32 = 24;

/// The image's width for `series`: the plot area plus, when any series has
/// a label, a legend panel wide enough for the longest (DejaVu Sans at 16
/// px averages under 9 px a character), so the legend never covers data.
fn image_width(series: &[Series]) -> u32 {
    let longest = series.iter().map(|s| s.label.chars().count()).max().unwrap_or(0);
    if longest == 0 { PLOT_WIDTH } else { PLOT_WIDTH + 70 + (9 * longest as u32).clamp(100, 600) }
}

/// Draws one legend row per labelled series in `panel` (beside the plot),
/// a line or a dot in the series' colour and its label.
fn legend(panel: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>, series: &[Series]) -> Result<(), String> {
    let e = |e: &dyn std::fmt::Display| e.to_string();
    for (i, s) in series.iter().enumerate().filter(|(_, s)| !s.label.is_empty()) {
        let colour = Palette99::pick(i).to_rgba();
        let y = 70 + LEGEND_ROW * i as i32;
        if s.points.len() == 1 {
            panel.draw(&Circle::new((25, y), 5, colour.filled())).map_err(|x| e(&x))?;
        } else {
            panel.draw(&PathElement::new(vec![(10, y), (40, y)], colour.stroke_width(2))).map_err(|x| e(&x))?;
        }
        let style = TextStyle::from((FONT, 16).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        panel.draw(&Text::new(s.label.clone(), (50, y), style)).map_err(|x| e(&x))?;
    }
    Ok(())
}

/// One labelled line of points.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// A log-log chart of `series` (only positive values are drawn).
pub fn loglog(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<(), String> {
    register_font();
    let positive: Vec<(f64, f64)> =
        series.iter().flat_map(|s| s.points.iter().copied()).filter(|(x, y)| *x > 0.0 && *y > 0.0).collect();
    if positive.is_empty() {
        return Err("nothing positive to plot on log axes".into());
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in &positive {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let (x0, x1, y0, y1) = (x0 / 1.5, x1 * 1.5, y0 / 3.0, y1 * 3.0);
    let image = BitMapBackend::new(path, (image_width(series), HEIGHT)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| e.to_string();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let (root, panel) = image.split_horizontally(PLOT_WIDTH);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(90)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style((FONT, 16))
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .draw()
        .map_err(|x| e(&x))?;
    for (i, s) in series.iter().enumerate() {
        let colour = Palette99::pick(i).to_rgba();
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|(x, y)| *x > 0.0 && *y > 0.0).collect();
        chart.draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2))).map_err(|x| e(&x))?;
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, colour.filled()))).map_err(|x| e(&x))?;
    }
    legend(&panel, series)?;
    image.present().map_err(|x| e(&x))
}

/// The x and y ranges of `points` (finite, not empty), widened by 5 % each
/// side, or about the value when all are equal, so no point sits on a frame.
pub(crate) fn padded_bounds(points: &[(f64, f64)]) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in points {
        (x0, x1, y0, y1) = (x0.min(*x), x1.max(*x), y0.min(*y), y1.max(*y));
    }
    let pad = |a: f64, b: f64| {
        let d = if b > a { 0.05 * (b - a) } else { 0.5 * a.abs().max(1.0) };
        (a - d, b + d)
    };
    (pad(x0, x1), pad(y0, y1))
}

/// Linear axes over `xs` and `ys` on `area` with the project's caption,
/// label areas, font and tick format, the mesh drawn.
pub(crate) fn linear_chart<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| x.to_string())?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style((FONT, 16))
        .y_label_formatter(&|y| tick(*y, y0.abs().max(y1.abs())))
        .x_label_formatter(&|x| tick(*x, x0.abs().max(x1.abs())))
        .draw()
        .map_err(|x| x.to_string())?;
    Ok(chart)
}

/// A chart with linear axes of `series` (lines; a series of one point is a
/// marker), the legend beside it.
pub fn lines(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<(), String> {
    register_font();
    let finite: Vec<(f64, f64)> =
        series.iter().flat_map(|s| s.points.iter().copied()).filter(|(x, y)| x.is_finite() && y.is_finite()).collect();
    if finite.is_empty() {
        return Err("nothing finite to plot".into());
    }
    let (xs, ys) = padded_bounds(&finite);
    let image = BitMapBackend::new(path, (image_width(series), HEIGHT)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| e.to_string();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let (root, panel) = image.split_horizontally(PLOT_WIDTH);
    let mut chart = linear_chart(&root, title, x_label, y_label, xs, ys)?;
    for (i, s) in series.iter().enumerate() {
        let colour = Palette99::pick(i).to_rgba();
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|(x, y)| x.is_finite() && y.is_finite()).collect();
        if pts.len() == 1 {
            chart.draw_series(pts.iter().map(|p| Circle::new(*p, 5, colour.filled()))).map_err(|x| e(&x))?;
        } else {
            chart.draw_series(LineSeries::new(pts, colour.stroke_width(2))).map_err(|x| e(&x))?;
        }
    }
    legend(&panel, series)?;
    image.present().map_err(|x| e(&x))
}

/// An axis label: plain decimals for axes spanning 1e-2 to 1e4, else
/// scientific (`span` the axis's largest magnitude).
pub(crate) fn tick(v: f64, span: f64) -> String {
    if (1e-2..1e4).contains(&span) {
        format!("{v:.3}").trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}
