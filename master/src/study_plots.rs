//! The figures of a sampled study: a metric's histogram with its limits,
//! a tornado of input effects, and the verdict of each run over two inputs.
//! Same renderer, font and sizes as [`crate::plot`].

use crate::plot::{FONT, HEIGHT, PLOT_WIDTH, register_font, tick};
use plotters::prelude::*;
use std::path::Path;

fn e(x: &dyn std::fmt::Display) -> String {
    x.to_string()
}

/// Green for safe runs and red for the others, distinguishable in grey
/// print by their markers too (filled dot, cross).
const SAFE: RGBColor = RGBColor(26, 150, 65);
const UNSAFE: RGBColor = RGBColor(215, 25, 28);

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
    let top = *counts.iter().max().unwrap_or(&1) as f64 * 1.15;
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
        chart
            .configure_series_labels()
            .label_font((FONT, 16))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(|x| e(&x))?;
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
    let names: Vec<String> = order.iter().map(|&i| items[i].0.clone()).collect();
    chart
        .configure_mesh()
        .disable_y_mesh()
        .x_desc(x_label)
        .label_style((FONT, 16))
        .y_labels(n)
        .y_label_formatter(&|y| {
            let row = (n as f64 - y - 0.5).round();
            if (y.fract() - 0.5).abs() < 1e-6 && row >= 0.0 { names[row as usize].clone() } else { String::new() }
        })
        .x_label_formatter(&|x| tick(*x, big))
        .draw()
        .map_err(|x| e(&x))?;
    for (row, &i) in order.iter().enumerate() {
        let y = (n - 1 - row) as f64;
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
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in &all {
        (x0, x1, y0, y1) = (x0.min(*x), x1.max(*x), y0.min(*y), y1.max(*y));
    }
    let pad = |a: f64, b: f64| {
        let d = if b > a { 0.05 * (b - a) } else { 0.5 * a.abs().max(1.0) };
        (a - d, b + d)
    };
    let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
    let image = BitMapBackend::new(path, (PLOT_WIDTH, HEIGHT)).into_drawing_area();
    image.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&image)
        .caption(title, (FONT, 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style((FONT, 16))
        .x_label_formatter(&|x| tick(*x, x0.abs().max(x1.abs())))
        .y_label_formatter(&|y| tick(*y, y0.abs().max(y1.abs())))
        .draw()
        .map_err(|x| e(&x))?;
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
    chart
        .configure_series_labels()
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(|x| e(&x))?;
    image.present().map_err(|x| e(&x))
}
