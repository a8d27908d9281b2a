//! A sweep's figures: its `[[plots]]` (metrics against a swept key, one
//! line per combination of the other keys, from the results table, or the
//! verdict of each run over two keys), the scenario's time plots with one
//! line per run, and for sampled studies a histogram of each limited
//! metric with its bounds and a tornado of the inputs' effects on the
//! verdict and on each limited metric.

use super::spec::{Design, PlotKind};
use super::table::{Manifest, manifest_name, table_name};
use super::{Sweep, statistics::Statistics};
use crate::figures::render_overlays;
use crate::plot::{Series, lines};
use crate::scenario::load;
use crate::study_plots;
use std::path::{Path, PathBuf};

/// Draws the sweep's figures from `dir` (the sweep's output folder, merged
/// if sharded) into `dir/plots/`; returns the files written.
pub fn render(sweep: &Sweep, dir: &Path) -> Result<Vec<PathBuf>, String> {
    let table = dir.join(table_name(None));
    let err = |e: csv::Error| format!("{}: {e}", table.display());
    let mut reader = csv::Reader::from_path(&table).map_err(err)?;
    let header = reader.headers().map_err(err)?.clone();
    let rows: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>().map_err(err)?;
    let out = dir.join("plots");
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut written = Vec::new();
    for p in sweep.plots.iter().filter(|p| p.kind == PlotKind::Verdict) {
        let path = out.join(format!("{}.png", p.name));
        verdict_plot(sweep, p, &header, &rows, &table, &path)?;
        written.push(path);
    }
    for p in sweep.plots.iter().filter(|p| p.kind == PlotKind::Lines) {
        let series = plot_series(sweep, p, &header, &rows, &table)?;
        let path = out.join(format!("{}.png", p.name));
        let y_label = match (&p.y_label, p.y.as_slice()) {
            (Some(l), _) => l.clone(),
            (None, [one]) => sweep.labels.axis(one),
            (None, _) => String::new(),
        };
        lines(&path, p.title.as_deref().unwrap_or(&p.name), &sweep.labels.axis(&p.x), &y_label, &series)
            .map_err(|e| format!("sweep plot \"{}\": {e}", p.name))?;
        written.push(path);
    }
    let scenario = load(&sweep.scenario).map_err(|e| e.to_string())?;
    if sweep.design != Design::Listed {
        written.extend(study_figures(sweep, &scenario.spec.limits, &header, &rows, dir)?);
        // Hundreds of sampled runs on one time plot read as a smear, and
        // reading every recording back costs more than the study's figures:
        // the runs' own plots are a `tailhook plot DIR/runs/run-NNNN` away.
        return Ok(written);
    }
    let runs: Vec<(PathBuf, String)> = sweep
        .runs
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.values.iter().map(super::table::value_cell).collect();
            let keys: Vec<&str> = sweep.keys.iter().map(String::as_str).collect();
            let cells: Vec<&str> = cells.iter().map(String::as_str).collect();
            (dir.join("runs").join(format!("run-{:04}", r.index)), sweep.labels.legend(&keys, &cells))
        })
        .collect();
    written.extend(render_overlays(&scenario, &runs, dir)?);
    Ok(written)
}

/// The lines of one `[[plots]]` entry from the results table (`header`,
/// `rows`, read from `table`): one per plotted metric and combination of
/// the other swept keys, named by the sweep's labels, in display units.
pub fn plot_series(
    sweep: &Sweep,
    p: &super::spec::SweepPlot,
    header: &csv::StringRecord,
    rows: &[csv::StringRecord],
    table: &Path,
) -> Result<Vec<Series>, String> {
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| format!("{}: no column \"{name}\"", table.display()))
    };
    let xc = col(&p.x)?;
    let others: Vec<&String> = sweep.keys.iter().filter(|k| **k != p.x).collect();
    let other_columns: Vec<usize> = others.iter().map(|k| col(k)).collect::<Result<_, _>>()?;
    let other_keys: Vec<&str> = others.iter().map(|k| k.as_str()).collect();
    let labels = &sweep.labels;
    // A line is one metric and one combination of the other keys' values,
    // whatever its legend shows (a key left out of legends still tells
    // lines apart).
    let mut lines: Vec<((&str, Vec<&str>), Series)> = Vec::new();
    for y in &p.y {
        let yc = col(y)?;
        for r in rows {
            let cells: Vec<&str> = other_columns.iter().map(|&c| &r[c]).collect();
            let (Some(x), Some(v)) = (cell_number(&r[xc]), cell_number(&r[yc])) else { continue };
            let point = (labels.scaled(&p.x, x), labels.scaled(y, v));
            let id = (y.as_str(), cells);
            match lines.iter_mut().find(|(k, _)| *k == id) {
                Some((_, s)) => s.points.push(point),
                None => {
                    let group = labels.legend(&other_keys, &id.1);
                    let label = match (p.y.len(), group.is_empty()) {
                        (1, false) => group,
                        (_, true) => labels.axis(y),
                        (_, false) => format!("{} ({group})", labels.axis(y)),
                    };
                    lines.push((id, Series { label, points: vec![point] }));
                }
            }
        }
    }
    let mut series: Vec<Series> = lines.into_iter().map(|(_, s)| s).collect();
    for s in &mut series {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    Ok(series)
}

/// A `kind = "verdict"` plot: every judged run at its two keys' values.
fn verdict_plot(
    sweep: &Sweep,
    p: &super::spec::SweepPlot,
    header: &csv::StringRecord,
    rows: &[csv::StringRecord],
    table: &Path,
    path: &Path,
) -> Result<(), String> {
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| format!("{}: no column \"{name}\"", table.display()))
    };
    let (xc, yc) = (col(&p.x)?, col(&p.y[0])?);
    let safe = col("safe").map_err(|e| format!("sweep plot \"{}\": {e} (the scenario has no [[limits]])", p.name))?;
    let l = &sweep.labels;
    let (mut ok, mut not) = (Vec::new(), Vec::new());
    for r in rows {
        let (Some(x), Some(y)) = (cell_number(&r[xc]), cell_number(&r[yc])) else { continue };
        let point = (l.scaled(&p.x, x), l.scaled(&p.y[0], y));
        match &r[safe] {
            "true" => ok.push(point),
            "false" => not.push(point),
            _ => {}
        }
    }
    let title =
        p.title.clone().unwrap_or_else(|| format!("Verdict of each run: {} against {}", l.axis(&p.y[0]), l.axis(&p.x)));
    study_plots::verdict(path, &title, &l.axis(&p.x), &p.y_label.clone().unwrap_or_else(|| l.axis(&p.y[0])), &ok, &not)
        .map_err(|e| format!("sweep plot \"{}\": {e}", p.name))
}

/// The statistics of the merged table in `dir` (sweep.json's).
fn statistics(dir: &Path) -> Option<Statistics> {
    let text = std::fs::read_to_string(dir.join(manifest_name(None))).ok()?;
    serde_json::from_str::<Manifest>(&text).ok()?.statistics
}

/// Histograms of the limited metrics (sampled designs) and tornadoes of the
/// effects on `safe` and on each limited metric.
fn study_figures(
    sweep: &Sweep,
    limits: &[crate::limits::LimitSpec],
    header: &csv::StringRecord,
    rows: &[csv::StringRecord],
    dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    let out = dir.join("plots");
    let l = &sweep.labels;
    let mut written = Vec::new();
    let limited = crate::limits::limited_metrics(limits);
    if sweep.design == Design::Sampled {
        for metric in limited.iter().map(String::as_str) {
            let Some(c) = header.iter().position(|h| h == metric) else { continue };
            let values: Vec<f64> =
                rows.iter().filter_map(|r| cell_number(&r[c])).map(|v| l.scaled(metric, v)).collect();
            if values.is_empty() {
                continue;
            }
            let marks: Vec<(f64, String)> = limits
                .iter()
                .filter(|x| x.metric == metric)
                .flat_map(|x| {
                    let why = x.why.as_deref().map(|w| format!(": {w}")).unwrap_or_default();
                    x.max
                        .map(|m| (l.scaled(metric, m), format!("max{why}")))
                        .into_iter()
                        .chain(x.min.map(|m| (l.scaled(metric, m), format!("min{why}"))))
                })
                .collect();
            let path = out.join(format!("histogram_{metric}.png"));
            let title = format!("{} over {} runs", l.axis(metric), values.len());
            let bins = ((values.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
            study_plots::histogram(&path, &title, &l.axis(metric), &values, bins, &marks)
                .map_err(|e| format!("histogram of {metric}: {e}"))?;
            written.push(path);
        }
    }
    let Some(stats) = statistics(dir) else { return Ok(written) };
    let targets: Vec<&str> = std::iter::once("safe").chain(limited.iter().map(String::as_str)).collect();
    for metric in targets {
        let path = out.join(format!("tornado_{metric}.png"));
        if let Some(effects) = stats.morris.get(metric) {
            let items: Vec<(String, f64)> =
                effects.iter().map(|(k, e)| (l.axis(k), l.scaled(metric, e.mu_star).abs())).collect();
            let sigma: Vec<f64> = effects.values().map(|e| l.scaled(metric, e.sigma).abs()).collect();
            let title = format!("Morris screening: effect of each input on {} (bar mu*, line sigma)", l.axis(metric));
            study_plots::tornado(
                &path,
                &title,
                "mean |elementary effect| over the input's quantile range",
                &items,
                Some(&sigma),
            )
            .map_err(|e| format!("tornado of {metric}: {e}"))?;
            written.push(path);
        } else if let Some(rho) = stats.rank_correlation.get(metric) {
            let items: Vec<(String, f64)> =
                rho.iter().map(|(k, r)| (l.axis(k), displayed_correlation(l, k, metric, *r))).collect();
            let title = format!("Which input drives {}: rank correlation", l.axis(metric));
            study_plots::tornado(&path, &title, "Spearman rank correlation", &items, None)
                .map_err(|e| format!("tornado of {metric}: {e}"))?;
            written.push(path);
        }
    }
    Ok(written)
}

/// The rank correlation `r` of `key` with `metric` between the quantities
/// as labelled: a negative display scale (x0 shown as the distance d =
/// -x0) reverses the ranks, so it flips the sign.
fn displayed_correlation(l: &crate::labels::Labels, key: &str, metric: &str, r: f64) -> f64 {
    l.scaled(key, 1.0).signum() * l.scaled(metric, 1.0).signum() * r
}

/// A table cell as a plotted number: a number, or a verdict's `true` /
/// `false` as 1 / 0 (so `safe` plots against a swept key).
fn cell_number(cell: &str) -> Option<f64> {
    match cell {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => cell.parse().ok(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::labels::{Label, Labels};
    use crate::sweep::spec::SweepPlot;

    fn sweep(labels: Labels) -> Sweep {
        Sweep {
            file: "s.toml".into(),
            scenario: "e.toml".into(),
            description: None,
            keys: vec!["roll".into(), "height".into()],
            paths: vec![],
            runs: vec![],
            expand: crate::sweep::Expand::Grid,
            design: Design::Listed,
            distributions: vec![],
            plots: vec![],
            labels,
            timeout_s: None,
        }
    }

    /// Regression: the shipped study's tornado showed the touchdown
    /// distance d lowering the pendant's peak (rho -0.59) when it raises it:
    /// the correlation was x0's and the label d = -x0's. A negative scale
    /// on either side flips the sign; a positive one (kN) does not.
    #[test]
    fn tornado_correlations_follow_the_labels_sign() {
        let label = |scale: f64| Label { name: "n".into(), unit: None, scale, legend: true };
        let mut l = Labels::default();
        l.0.insert("x0".into(), label(-1.0));
        l.0.insert("tension".into(), label(1e-3));
        l.0.insert("depth".into(), label(-1.0));
        assert_eq!(displayed_correlation(&l, "x0", "tension", -0.59), 0.59);
        assert_eq!(displayed_correlation(&l, "speed", "tension", 0.29), 0.29);
        assert_eq!(displayed_correlation(&l, "x0", "depth", 0.3), 0.3);
    }

    fn table(text: &str) -> (csv::StringRecord, Vec<csv::StringRecord>) {
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let header = r.headers().unwrap().clone();
        (header, r.records().map(Result::unwrap).collect())
    }

    /// The example: a sweep's labels reach its plot, as the axis
    /// values in display units and the legend's words; a key left out of
    /// the legend still tells its lines apart.
    #[test]
    fn labels_name_the_lines_and_scale_the_points() {
        let label = |name: &str, unit: &str, scale: f64, legend: bool| Label {
            name: name.into(),
            unit: Some(unit.into()),
            scale,
            legend,
        };
        let mut l = Labels::default();
        l.0.insert("roll".into(), label("roll", "deg", 57.29578, true));
        l.0.insert("height".into(), label("height", "mm", 1000.0, false));
        l.0.insert("descent_m".into(), label("CG descent", "mm", 1000.0, true));
        let s = sweep(l);
        let (header, rows) =
            table("roll,height,descent_m\n0.0,0.035,0.10\n0.069813,0.035,0.12\n0.0,0.06,0.11\n0.069813,0.06,0.13\n");
        let p = SweepPlot {
            name: "d".into(),
            title: None,
            x: "height".into(),
            y: vec!["descent_m".into()],
            y_label: None,
            kind: PlotKind::Lines,
        };
        let series = plot_series(&s, &p, &header, &rows, Path::new("t.csv")).unwrap();
        let names: Vec<&str> = series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(names, ["roll 0 deg", "roll 4 deg"]);
        assert_eq!(series[1].points.len(), 2);
        assert!((series[1].points[0].0 - 35.0).abs() < 1e-9 && (series[1].points[0].1 - 120.0).abs() < 1e-9);
        // Along the roll, the hidden height still splits the lines.
        let p = SweepPlot { x: "roll".into(), ..p };
        let series = plot_series(&s, &p, &header, &rows, Path::new("t.csv")).unwrap();
        assert_eq!(series.len(), 2, "one line per height");
        assert!((series[0].points[1].0 - 4.0).abs() < 1e-4);
    }
}
