//! What a sweep's table says, as numbers with their uncertainty: the
//! probability of a safe arrest and of each violated limit (Wilson's 95 %
//! interval), the quantiles of every metric, Morris's elementary effects
//! and, for sampled studies, each input's rank correlation with each
//! metric. Computed from the results table alone, so a merged Slurm folder
//! and a local run give the same figures.

use super::spec::{Design, Sweep};
use indexmap::IndexMap;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// z of a two-sided 95 % normal interval.
const Z95: f64 = 1.959963984540054;

/// A proportion k of n with its 95 % Wilson score interval, which (unlike
/// p ± z sqrt(p (1 - p) / n)) stays inside [0, 1] and keeps its coverage
/// when k is 0 or n, the cases a safety study is about.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Proportion {
    pub count: usize,
    pub of: usize,
    pub probability: f64,
    pub interval_95: [f64; 2],
}

impl Proportion {
    pub fn wilson(count: usize, of: usize) -> Self {
        if of == 0 {
            return Self { count, of, probability: f64::NAN, interval_95: [0.0, 1.0] };
        }
        let n = of as f64;
        let p = count as f64 / n;
        let z2 = Z95 * Z95;
        let denom = 1.0 + z2 / n;
        let centre = (p + z2 / (2.0 * n)) / denom;
        let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
        // At 0 or all of n the interval's end is exactly 0 or 1; evaluated,
        // centre - half leaves a rounding residue (2e-19 at 0 of 1000).
        let lower = if count == 0 { 0.0 } else { (centre - half).max(0.0) };
        let upper = if count == of { 1.0 } else { (centre + half).min(1.0) };
        Self { count, of, probability: p, interval_95: [lower, upper] }
    }
}

/// One limit's violations: its metric (or `run failed`) and how often;
/// a limit no run violated is listed too, with its 0 and the interval
/// that bounds the odds from above.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Violation {
    pub limit: String,
    pub odds: Proportion,
}

/// A metric's spread over the runs that produced it. Quantiles by linear
/// interpolation between order statistics (Hyndman and Fan's type 7, as R's
/// and numpy's default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub runs: usize,
    pub mean: f64,
    pub sd: f64,
    pub min: f64,
    pub q01: f64,
    pub q05: f64,
    pub q50: f64,
    pub q95: f64,
    pub q99: f64,
    pub max: f64,
}

/// Morris's measures of one input on one metric, from its elementary
/// effects Δy / Δu (Δu = ±1/2 in quantile space): `mu_star`, the mean
/// absolute effect, ranks importance; `sigma`, their spread, flags
/// nonlinearity or interaction; `mu` their mean, which cancels when the
/// sign changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Effect {
    pub effects: usize,
    pub mu: f64,
    pub mu_star: f64,
    pub sigma: f64,
}

/// Everything [`compute`] finds in a table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Statistics {
    /// Rows in the table.
    pub runs: usize,
    /// Rows whose status is `ok`.
    pub ok: usize,
    /// Safe runs among those with a verdict (None: the scenario has no
    /// `[[limits]]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safe: Option<Proportion>,
    /// Each limit among the runs with a verdict (every limited metric, and
    /// `run failed` when a run failed), most frequent first; ties keep the
    /// scenario's order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub violations: Vec<Violation>,
    /// Every numeric metric column.
    pub metrics: IndexMap<String, Spread>,
    /// Morris designs: metric -> input -> effect (`safe` counted as 1 / 0).
    #[serde(default, skip_serializing_if = "IndexMap::is_empty")]
    pub morris: IndexMap<String, IndexMap<String, Effect>>,
    /// Sampled designs: metric -> input -> Spearman's rank correlation
    /// (numeric inputs; `safe` as 1 / 0).
    #[serde(default, skip_serializing_if = "IndexMap::is_empty")]
    pub rank_correlation: IndexMap<String, IndexMap<String, f64>>,
}

/// The table's rows as the statistics read them.
struct Table {
    header: Vec<String>,
    rows: Vec<csv::StringRecord>,
    /// Column of the first metric (after `message`).
    first_metric: usize,
}

impl Table {
    fn read(path: &Path) -> Result<Self, String> {
        let err = |e: csv::Error| format!("{}: {e}", path.display());
        let mut r = csv::Reader::from_path(path).map_err(err)?;
        let header: Vec<String> = r.headers().map_err(err)?.iter().map(String::from).collect();
        let rows = r.records().collect::<Result<Vec<_>, _>>().map_err(err)?;
        let first_metric = header
            .iter()
            .position(|h| h == "message")
            .ok_or_else(|| format!("{}: no `message` column: not a sweep's results table", path.display()))?
            + 1;
        Ok(Self { header, rows, first_metric })
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// Run number -> row.
    fn by_run(&self) -> IndexMap<usize, &csv::StringRecord> {
        self.rows.iter().filter_map(|r| Some((r.get(0)?.parse().ok()?, r))).collect()
    }
}

/// A cell as a number: numbers, and `safe` as 1 / 0.
fn number(cell: &str) -> Option<f64> {
    match cell {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => cell.parse::<f64>().ok().filter(|x| x.is_finite()),
    }
}

/// The statistics of the table at `path`, made by `sweep`; `limited`: the
/// metrics the scenario's `[[limits]]` bound, in their order.
pub fn compute(sweep: &Sweep, limited: &[String], path: &Path) -> Result<Statistics, String> {
    let t = Table::read(path)?;
    let status = t.column("status").ok_or_else(|| format!("{}: no `status` column", path.display()))?;
    let ok_rows: Vec<&csv::StringRecord> = t.rows.iter().filter(|r| r.get(status) == Some("ok")).collect();
    let mut s = Statistics { runs: t.rows.len(), ok: ok_rows.len(), ..Default::default() };
    if let (Some(safe), Some(violated)) = (t.column("safe"), t.column("violated")) {
        let judged: Vec<&csv::StringRecord> =
            t.rows.iter().filter(|r| matches!(r.get(safe), Some("true" | "false"))).collect();
        let n_safe = judged.iter().filter(|r| r.get(safe) == Some("true")).count();
        s.safe = Some(Proportion::wilson(n_safe, judged.len()));
        let mut counts: IndexMap<String, usize> = limited.iter().map(|m| (m.clone(), 0)).collect();
        for r in &judged {
            let lines: Vec<String> = serde_json::from_str(r.get(violated).unwrap_or("[]")).unwrap_or_default();
            let mut limits: Vec<String> = Vec::new();
            for l in lines.iter().map(|l| limit_of(l)) {
                if !limits.contains(&l) {
                    limits.push(l);
                }
            }
            for l in limits {
                *counts.entry(l).or_default() += 1;
            }
        }
        counts.sort_by(|_, a, _, b| b.cmp(a));
        s.violations = counts
            .into_iter()
            .map(|(limit, k)| Violation { limit, odds: Proportion::wilson(k, judged.len()) })
            .collect();
    }
    let metric_columns: Vec<usize> =
        (t.first_metric..t.header.len()).filter(|&c| t.header[c] != "violated" && t.header[c] != "safe").collect();
    for &c in &metric_columns {
        let xs: Vec<f64> = t.rows.iter().filter_map(|r| r.get(c).and_then(number)).collect();
        if let Some(spread) = spread(xs) {
            s.metrics.insert(t.header[c].clone(), spread);
        }
    }
    let mut effect_columns: Vec<usize> =
        metric_columns.into_iter().filter(|c| s.metrics.contains_key(&t.header[*c])).collect();
    effect_columns.extend(t.column("safe"));
    match &sweep.design {
        Design::Morris(walks) => s.morris = morris_effects(sweep, &t, walks, &effect_columns, status),
        Design::Sampled => s.rank_correlation = rank_correlations(sweep, &t, &effect_columns, status),
        Design::Listed => {}
    }
    Ok(s)
}

/// The limit a `violated` line is about: its metric, or `run failed`.
fn limit_of(line: &str) -> String {
    if line.starts_with("the run failed") {
        return "run failed".into();
    }
    line.split_whitespace().next().unwrap_or(line).to_string()
}

fn spread(mut xs: Vec<f64>) -> Option<Spread> {
    if xs.is_empty() {
        return None;
    }
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 { (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt() } else { 0.0 };
    let q = |p: f64| {
        let h = (n - 1) as f64 * p;
        let (lo, frac) = (h.floor() as usize, h - h.floor());
        if lo + 1 < n { xs[lo] + frac * (xs[lo + 1] - xs[lo]) } else { xs[lo] }
    };
    Some(Spread {
        runs: n,
        mean,
        sd,
        min: xs[0],
        q01: q(0.01),
        q05: q(0.05),
        q50: q(0.5),
        q95: q(0.95),
        q99: q(0.99),
        max: xs[n - 1],
    })
}

/// Elementary effects along each trajectory, from the steps whose two runs
/// are both `ok` and have the metric.
fn morris_effects(
    sweep: &Sweep,
    t: &Table,
    walks: &[super::sampling::Trajectory],
    columns: &[usize],
    status: usize,
) -> IndexMap<String, IndexMap<String, Effect>> {
    let rows = t.by_run();
    let value = |run: usize, c: usize| {
        rows.get(&run).filter(|r| r.get(status) == Some("ok")).and_then(|r| r.get(c)).and_then(number)
    };
    let mut out = IndexMap::new();
    for &c in columns {
        let mut per_input: Vec<Vec<f64>> = vec![Vec::new(); sweep.keys.len()];
        for w in walks {
            for (s, &(input, du)) in w.steps.iter().enumerate() {
                let (a, b) = (w.first_run + s, w.first_run + s + 1);
                if let (Some(ya), Some(yb)) = (value(a, c), value(b, c)) {
                    per_input[input].push((yb - ya) / du);
                }
            }
        }
        let effects: IndexMap<String, Effect> = sweep
            .keys
            .iter()
            .zip(per_input)
            .filter(|(_, e)| !e.is_empty())
            .map(|(k, e)| {
                let n = e.len() as f64;
                let mu = e.iter().sum::<f64>() / n;
                let mu_star = e.iter().map(|x| x.abs()).sum::<f64>() / n;
                let sigma = if e.len() > 1 {
                    (e.iter().map(|x| (x - mu).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
                } else {
                    0.0
                };
                (k.clone(), Effect { effects: e.len(), mu, mu_star, sigma })
            })
            .collect();
        if !effects.is_empty() {
            out.insert(t.header[c].clone(), effects);
        }
    }
    out
}

/// Ranks from 1, ties given their mean rank.
fn ranks(xs: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..xs.len()).collect();
    order.sort_by(|&a, &b| xs[a].total_cmp(&xs[b]));
    let mut r = vec![0.0; xs.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && xs[order[j + 1]] == xs[order[i]] {
            j += 1;
        }
        let mean_rank = (i + j) as f64 / 2.0 + 1.0;
        for &k in &order[i..=j] {
            r[k] = mean_rank;
        }
        i = j + 1;
    }
    r
}

fn pearson(a: &[f64], b: &[f64]) -> Option<f64> {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    (va > 0.0 && vb > 0.0).then(|| cov / (va * vb).sqrt())
}

/// Spearman's rank correlation of each numeric input with each metric, over
/// the `ok` runs that have both.
fn rank_correlations(
    sweep: &Sweep,
    t: &Table,
    columns: &[usize],
    status: usize,
) -> IndexMap<String, IndexMap<String, f64>> {
    let ok: Vec<&csv::StringRecord> = t.rows.iter().filter(|r| r.get(status) == Some("ok")).collect();
    let mut out = IndexMap::new();
    for &c in columns {
        let mut per_input = IndexMap::new();
        for (j, key) in sweep.keys.iter().enumerate() {
            let pairs: Vec<(f64, f64)> =
                ok.iter().filter_map(|r| Some((r.get(1 + j).and_then(number)?, r.get(c).and_then(number)?))).collect();
            if pairs.len() < 3 {
                continue;
            }
            let (x, y): (Vec<f64>, Vec<f64>) = pairs.into_iter().unzip();
            if let Some(rho) = pearson(&ranks(&x), &ranks(&y)) {
                per_input.insert(key.clone(), rho);
            }
        }
        if !per_input.is_empty() {
            out.insert(t.header[c].clone(), per_input);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Wilson's interval against its formula evaluated separately (Python,
    /// double precision): 30 of 100 gives
    /// [0.21895, 0.39585]; 0 of 20 gives [0, 0.1611].
    #[test]
    fn wilson_interval_against_tabulated_values() {
        let p = Proportion::wilson(30, 100);
        assert!((p.interval_95[0] - 0.21895).abs() < 1e-5 && (p.interval_95[1] - 0.39585).abs() < 1e-5, "{p:?}");
        let z = Proportion::wilson(0, 20);
        assert_eq!(z.interval_95[0], 0.0);
        assert!((z.interval_95[1] - 0.16113).abs() < 1e-5, "{z:?}");
    }

    /// Regression: 0 of 1000 printed its interval as 2.17e-19 - 0.00383,
    /// the rounding residue of centre - half. The ends at 0 and at all of
    /// N are exact; the other ends are z^2 / (N + z^2) and its complement.
    #[test]
    fn wilson_bounds_are_exact_at_none_and_all() {
        let z2 = Z95 * Z95;
        for n in [1, 40, 400, 1000, 12345] {
            let none = Proportion::wilson(0, n);
            let all = Proportion::wilson(n, n);
            assert_eq!(none.interval_95[0], 0.0, "0 of {n}");
            assert_eq!(all.interval_95[1], 1.0, "{n} of {n}");
            let bound = z2 / (n as f64 + z2);
            assert!((none.interval_95[1] - bound).abs() < 1e-15, "{none:?}");
            assert!((1.0 - all.interval_95[0] - bound).abs() < 1e-15, "{all:?}");
        }
    }

    #[test]
    fn type_7_quantiles() {
        let s = spread((1..=11).map(f64::from).collect()).unwrap();
        assert_eq!((s.min, s.q50, s.max), (1.0, 6.0, 11.0));
        assert!((s.q05 - 1.5).abs() < 1e-12 && (s.q95 - 10.5).abs() < 1e-12);
    }

    #[test]
    fn ranks_share_ties() {
        assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), vec![3.5, 1.0, 3.5, 2.0]);
        let rho = pearson(&ranks(&[1.0, 2.0, 3.0]), &ranks(&[10.0, 100.0, 1000.0])).unwrap();
        assert!((rho - 1.0).abs() < 1e-12);
    }

    #[test]
    fn violation_lines_name_their_limit() {
        assert_eq!(limit_of("runout_m = 120 > 104"), "runout_m");
        assert_eq!(limit_of("arrested missing"), "arrested");
        assert_eq!(limit_of("the run failed (unit `hook`)"), "run failed");
    }
}
