//! The figures of a sampled study: a metric's histogram with its limits,
//! a tornado of input effects, and the verdict of each run over two inputs.
//! Same renderer, font and sizes as [`crate::plot`].

use crate::plot::{FONT, HEIGHT, PLOT_WIDTH, linear_chart, padded_bounds, register_font, tick};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

fn e(x: &dyn std::fmt::Display) -> String {
    x.to_string()
}

/// Green for safe runs and red for the others, distinguishable in grey
/// print by their markers too (filled dot, cross).
const SAFE: RGBColor = RGBColor(26, 150, 65);
const UNSAFE: RGBColor = RGBColor(215, 25, 28);

/// The series' legend in a framed box at `at`.
fn framed_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    at: SeriesLabelPosition,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .position(at)
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(|x| x.to_string())
}

/// A histogram of `values` in `bins` equal bins over their range (widened
/// to show every mark), with each mark (a limit's bound) a labelled
/// vertical line.
pub fn histogram(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    bins: usize,
    marks: &[(f64, String)],
) -> Result<(), String> {
    register_font();
    let finite: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if finite.is_empty() {
        return Err("nothing finite to plot".into());
    }
    let (mut lo, mut hi) = finite.iter().fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    let data_span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    let window = lo - data_span..=hi + data_span;
    for (m, _) in marks.iter().filter(|(m, _)| window.contains(m)) {
        lo = lo.min(*m);
        hi = hi.max(*m);
    }
    if hi <= lo {
        (lo, hi) = (lo - 0.5 * data_span, hi + 0.5 * data_span);
    }
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0usize; bins];
    for x in &finite {
        counts[(((x - lo) / width) as usize).min(bins - 1)] += 1;
    }
    // Headroom above the tallest bar for the legend, which goes on the side
    // away from the bulk of the runs.
    let top = *counts.iter().max().unwrap_or(&1) as f64 * 1.4;
    let below_middle = finite.iter().filter(|x| **x < 0.5 * (lo + hi)).count();
    let legend_at =
        if 2 * below_middle >= finite.len() { SeriesLabelPosition::UpperRight } else { SeriesLabelPosition::UpperLeft };
    let image = BitMapBackend::new(path, (PLOT_WIDTH, HEIGHT)).into_drawing_area();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let pad = 0.03 * (hi - lo);
    let mut chart = ChartBuilder::on(&image)
        .caption(title, (FONT, 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(90)
        .build_cartesian_2d(lo - pad..hi + pad, 0.0..top)
        .map_err(|x| e(&x))?;
    let span = lo.abs().max(hi.abs());
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("runs")
        .label_style((FONT, 16))
        .x_label_formatter(&|x| tick(*x, span))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .draw()
        .map_err(|x| e(&x))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(i, &c)| {
            let x0 = lo + i as f64 * width;
            Rectangle::new([(x0, 0.0), (x0 + width, c as f64)], RGBColor(49, 130, 189).mix(0.8).filled())
        }))
        .map_err(|x| e(&x))?;
    for (m, label) in marks {
        chart
            .draw_series(LineSeries::new(vec![(*m, 0.0), (*m, top)], UNSAFE.stroke_width(3)))
            .map_err(|x| e(&x))?
            .label(label.clone())
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 30, y)], UNSAFE.stroke_width(3)));
    }
    if !marks.is_empty() {
        framed_legend(&mut chart, legend_at)?;
    }
    image.present().map_err(|x| e(&x))
}

/// A tornado chart: one horizontal bar per (name, value), largest magnitude
/// on top; `whiskers` (same order, optional) drawn as a line from the bar's
/// end (Morris's sigma beside its mu*).
pub fn tornado(
    path: &Path,
    title: &str,
    x_label: &str,
    items: &[(String, f64)],
    whiskers: Option<&[f64]>,
) -> Result<(), String> {
    register_font();
    if items.is_empty() {
        return Err("no effects to plot".into());
    }
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&a, &b| items[b].1.abs().total_cmp(&items[a].1.abs()));
    let reach = |i: usize| items[i].1.abs() + whiskers.map_or(0.0, |w| w[i].abs());
    let big = order.iter().map(|&i| reach(i)).fold(0.0, f64::max).max(f64::MIN_POSITIVE) * 1.1;
    let lo = if items.iter().any(|(_, v)| *v < 0.0) { -big } else { 0.0 };
    let longest = items.iter().map(|(n, _)| n.chars().count()).max().unwrap_or(0) as u32;
    let name_area = (9 * longest + 20).clamp(120, 560);
    let n = items.len();
    let image = BitMapBackend::new(path, (PLOT_WIDTH + name_area, (120 + 40 * n as u32).max(300))).into_drawing_area();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&image)
        .caption(title, (FONT, 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(name_area)
        .build_cartesian_2d(lo..big, 0.0..n as f64)
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(0)
        .x_desc(x_label)
        .label_style((FONT, 16))
        // (the zero tick comes out as -1e-17 on a symmetric axis: "-0")
        .x_label_formatter(&|x| tick(if x.abs() < 1e-9 * big { 0.0 } else { *x }, big))
        .draw()
        .map_err(|x| e(&x))?;
    // The names are drawn beside their bars, not as axis ticks: the mesh
    // places its ticks where it likes, not at the bars' centres.
    let name_style = TextStyle::from((FONT, 16).into_font()).pos(Pos::new(HPos::Right, VPos::Center));
    for (row, &i) in order.iter().enumerate() {
        let y = (n - 1 - row) as f64;
        let (px, py) = chart.backend_coord(&(lo, y + 0.5));
        image.draw(&Text::new(items[i].0.clone(), (px - 10, py), name_style.clone())).map_err(|x| e(&x))?;
        let v = items[i].1;
        let colour = if v < 0.0 { UNSAFE } else { RGBColor(49, 130, 189) };
        chart
            .draw_series(std::iter::once(Rectangle::new([(0.0, y + 0.15), (v, y + 0.85)], colour.filled())))
            .map_err(|x| e(&x))?;
        if let Some(w) = whiskers {
            let end = v + w[i].abs() * v.signum();
            chart
                .draw_series(LineSeries::new(vec![(v, y + 0.5), (end, y + 0.5)], BLACK.stroke_width(2)))
                .map_err(|x| e(&x))?;
        }
    }
    image.present().map_err(|x| e(&x))
}

/// Each run at (x, y), a green dot if safe, a red cross if not.
pub fn verdict(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    safe: &[(f64, f64)],
    not_safe: &[(f64, f64)],
) -> Result<(), String> {
    register_font();
    let all: Vec<(f64, f64)> =
        safe.iter().chain(not_safe).copied().filter(|(x, y)| x.is_finite() && y.is_finite()).collect();
    if all.is_empty() {
        return Err("no runs with a verdict to plot".into());
    }
    let (xs, ys) = padded_bounds(&all);
    let image = BitMapBackend::new(path, (PLOT_WIDTH, HEIGHT)).into_drawing_area();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = linear_chart(&image, title, x_label, y_label, xs, ys)?;
    chart
        .draw_series(safe.iter().map(|p| Circle::new(*p, 4, SAFE.filled())))
        .map_err(|x| e(&x))?
        .label(format!("safe ({})", safe.len()))
        .legend(|(x, y)| Circle::new((x + 10, y), 4, SAFE.filled()));
    chart
        .draw_series(not_safe.iter().map(|p| Cross::new(*p, 5, UNSAFE.stroke_width(2))))
        .map_err(|x| e(&x))?
        .label(format!("not safe ({})", not_safe.len()))
        .legend(|(x, y)| Cross::new((x + 10, y), 5, UNSAFE.stroke_width(2)));
    framed_legend(&mut chart, SeriesLabelPosition::MiddleRight)?;
    image.present().map_err(|x| e(&x))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bands of image rows holding at least one pixel for which `hit` is
    /// true, in columns `cols`: their centres, top to bottom.
    fn row_bands(img: &image::RgbImage, cols: std::ops::Range<u32>, hit: impl Fn(&image::Rgb<u8>) -> bool) -> Vec<f64> {
        let rows: Vec<bool> = (0..img.height()).map(|y| cols.clone().any(|x| hit(img.get_pixel(x, y)))).collect();
        let mut bands = Vec::new();
        let mut start = None;
        for (y, &on) in rows.iter().chain(std::iter::once(&false)).enumerate() {
            match (on, start) {
                (true, None) => start = Some(y),
                (false, Some(s)) => {
                    bands.push(0.5 * (s + y - 1) as f64);
                    start = None;
                }
                _ => {}
            }
        }
        bands
    }

    /// Regression: the tornado's input names were axis tick labels, which
    /// the mesh put where it liked, so no name was drawn at all (the
    /// shipped study's charts had bars and no names). Each bar must have
    /// text beside it in the name column, centred on it within 4 px (half
    /// the 16 px font's x-height).
    #[test]
    fn tornado_names_every_bar() {
        let d = tempfile::tempdir().unwrap();
        let path = d.path().join("t.png");
        let items = [("alpha".to_string(), 0.5), ("beta".to_string(), -0.3), ("gamma".to_string(), 0.1)];
        tornado(&path, "t", "x", &items, None).unwrap();
        let img = image::open(&path).unwrap().to_rgb8();
        let is_bar = |p: &image::Rgb<u8>| p.0 == [49, 130, 189] || p.0 == [215, 25, 28];
        let bars = row_bands(&img, 0..img.width(), is_bar);
        assert_eq!(bars.len(), 3, "bars at rows {bars:?}");
        // The name column: left of the plot (margin 20 + the 120 px name
        // area for short names), above the x axis's labels.
        let dark = |p: &image::Rgb<u8>| p.0.iter().map(|&c| u32::from(c)).sum::<u32>() < 3 * 128;
        let names: Vec<f64> =
            row_bands(&img, 0..130, dark).into_iter().filter(|y| *y < f64::from(img.height()) - 75.0).collect();
        assert_eq!(names.len(), 3, "text at rows {names:?}, bars at {bars:?}");
        for (n, b) in names.iter().zip(&bars) {
            assert!((n - b).abs() <= 4.0, "name at row {n}, its bar at {b}");
        }
    }
}
