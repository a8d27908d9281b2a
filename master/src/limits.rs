//! A run's verdict: the scenario's `[[limits]]` checked against its metrics.
//!
//! A sweep is run to find where an arrestment is safe, so "safe" has to be
//! a stated rule, not a reading of the table: each limit names a numeric
//! metric and a bound (`max`, `min` or both) with the reason for it
//! (`why`), and the run is `safe` when every limit holds. A metric the run
//! did not produce (no engagement: no engagement force) fails its limit as
//! `missing`: what cannot be shown safe is not called safe.
//!
//! ```toml
//! [[limits]]
//! metric = "runout_m"
//! max = 104.0
//! why = "MK7-3 rated runout, 344 ft"
//! ```

use crate::scenario::{MetricKind, Scenario, ScenarioError};
use serde::Deserialize;
use serde_json::{Map, Value, json};

/// The sweep table's columns for the verdict.
pub const VERDICT_COLUMNS: [&str; 2] = ["safe", "violated"];

/// One `[[limits]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitSpec {
    /// The metric's name (one of the scenario's `[[metrics]]`).
    pub metric: String,
    /// Largest allowed value, in the metric's unit.
    pub max: Option<f64>,
    /// Smallest allowed value, in the metric's unit.
    pub min: Option<f64>,
    /// Where the bound comes from.
    pub why: Option<String>,
}

/// The metrics `limits` bound, each once, in the order they first appear
/// (a metric may have a `max` entry and a `min` entry apart).
pub fn limited_metrics(limits: &[LimitSpec]) -> Vec<String> {
    let mut metrics: Vec<String> = Vec::new();
    for l in limits {
        if !metrics.contains(&l.metric) {
            metrics.push(l.metric.clone());
        }
    }
    metrics
}

/// The checked limits of a scenario.
#[derive(Debug, Clone, Default)]
pub struct Limits {
    items: Vec<LimitSpec>,
}

impl Limits {
    /// Checks every limit: a known metric with one number for a value (not
    /// a list or a label), at least one finite bound, min <= max; and that
    /// no metric takes the verdict's column names in a sweep table.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        let file = scenario.file.as_path();
        let spec = &scenario.spec;
        if !spec.limits.is_empty()
            && let Some((i, m)) =
                spec.metrics.iter().enumerate().find(|(_, m)| VERDICT_COLUMNS.contains(&m.name.as_str()))
        {
            return Err(ScenarioError::at(
                file,
                format!("metrics[{i}].name"),
                format!("\"{}\" is a column of the verdict that [[limits]] adds; rename the metric", m.name),
            ));
        }
        for (i, l) in spec.limits.iter().enumerate() {
            let key = |k: &str| format!("limits[{i}].{k}");
            let Some(metric) = spec.metrics.iter().find(|m| m.name == l.metric) else {
                let names: Vec<&str> = spec.metrics.iter().map(|m| m.name.as_str()).collect();
                return Err(ScenarioError::at(
                    file,
                    key("metric"),
                    format!("unknown metric \"{}\"; the scenario's metrics are {names:?}", l.metric),
                ));
            };
            if matches!(
                metric.kind,
                MetricKind::Label | MetricKind::LocalMaxima | MetricKind::IntervalChanges | MetricKind::IntervalMaxima
            ) {
                return Err(ScenarioError::at(
                    file,
                    key("metric"),
                    format!("metric \"{}\" is a label or a list; a limit bounds a number", l.metric),
                ));
            }
            for (k, b) in [("max", l.max), ("min", l.min)] {
                if b.is_some_and(|b| !b.is_finite()) {
                    return Err(ScenarioError::at(file, key(k), "expected a finite number"));
                }
            }
            match (l.min, l.max) {
                (None, None) => {
                    return Err(ScenarioError::at(file, key("max"), "expected `max`, `min` or both"));
                }
                (Some(lo), Some(hi)) if lo > hi => {
                    return Err(ScenarioError::at(file, key("min"), format!("min {lo} is above max {hi}")));
                }
                _ => {}
            }
        }
        Ok(Self { items: spec.limits.clone() })
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The verdict on `metrics` (summary.json's): `safe`, `violated` (one
    /// line per failed limit) and each limit with its value and outcome. A
    /// run that failed (`failed_unit`: the unit that stopped it) is not
    /// safe whatever its metrics so far.
    pub fn verdict(&self, metrics: &Map<String, Value>, failed_unit: Option<&str>) -> Value {
        let mut violated: Vec<String> =
            failed_unit.map(|u| format!("the run failed (unit `{u}`)")).into_iter().collect();
        let checks: Vec<Value> = self
            .items
            .iter()
            .map(|l| {
                let value = metrics.get(&l.metric).and_then(Value::as_f64);
                let outcome = match (metrics.get(&l.metric), value) {
                    (None, _) => Err(format!("{} missing", l.metric)),
                    (Some(_), None) => Err(format!("{} is not a number", l.metric)),
                    (Some(_), Some(v)) => match (l.min.filter(|lo| v < *lo), l.max.filter(|hi| v > *hi)) {
                        (_, Some(hi)) => Err(format!("{} = {v} > {hi}", l.metric)),
                        (Some(lo), _) => Err(format!("{} = {v} < {lo}", l.metric)),
                        (None, None) => Ok(()),
                    },
                };
                if let Err(line) = &outcome {
                    violated.push(line.clone());
                }
                json!({"metric": l.metric, "value": value, "min": l.min, "max": l.max, "ok": outcome.is_ok(), "why": l.why})
            })
            .collect();
        json!({"safe": violated.is_empty(), "violated": violated, "limits": checks})
    }

    /// The verdict of a run that stopped early for a reason that says
    /// nothing about the arrest (an interrupt): neither safe nor unsafe.
    /// Regression: an interrupted run was judged on its partial metrics and
    /// called "not safe".
    pub fn not_judged(&self, why: &str) -> Value {
        json!({"safe": Value::Null, "judged": false, "why": why, "violated": [], "limits": []})
    }
}

/// The limits only judge: they read the metrics (summarized before them)
/// once the run has ended.
impl crate::observe::RunObserver for Limits {
    fn name(&self) -> &'static str {
        "limits"
    }

    fn summarize(&self, summary: &mut Map<String, Value>, end: &crate::observe::RunEnd<'_>) {
        let verdict = (!self.is_empty()).then(|| match (end.interrupted, end.failure) {
            (Some(signal), None) => self.not_judged(&format!(
                "interrupted by {} at t = {} s: the limits judge a whole run",
                crate::interrupt::name(signal),
                crate::scenario::Clock::seconds(end.simulated_until)
            )),
            _ => {
                let none = Map::new();
                let metrics = summary.get("metrics").and_then(Value::as_object).unwrap_or(&none);
                self.verdict(metrics, end.failure.map(|f| f.unit.as_str()))
            }
        });
        summary.insert("verdict".into(), serde_json::json!(verdict));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression: the sweep's figures took the limited metrics with
    /// `dedup`, which drops only neighbours, so a metric with a `max` and a
    /// later `min` entry got its histogram and tornado drawn twice. Each
    /// metric comes once, first appearance first.
    #[test]
    fn limited_metrics_are_unique_even_when_apart() {
        let spec = |metric: &str| LimitSpec { metric: metric.into(), max: Some(1.0), min: None, why: None };
        let l = [spec("runout_m"), spec("tension_n"), spec("runout_m"), spec("arrested")];
        assert_eq!(limited_metrics(&l), ["runout_m", "tension_n", "arrested"]);
    }

    fn limits(text: &str) -> Result<Limits, String> {
        let d = tempfile::tempdir().unwrap();
        let file = d.path().join("s.toml");
        let base = "[master]\nalgorithm = \"jacobi\"\nmacro_step = 1e-3\nstop_time = 1.0\n[units.a]\nplugin = \"x\"\n\
                    [[metrics]]\nname = \"runout_m\"\nkind = \"final\"\nsignal = \"a.x\"\n\
                    [[metrics]]\nname = \"arrested\"\nkind = \"final\"\nsignal = \"a.s\"\n\
                    [[metrics]]\nname = \"phase\"\nkind = \"label\"\nsignal = \"a.p\"\nlabels = [\"x\"]\n";
        std::fs::write(&file, format!("{base}{text}")).unwrap();
        let s = crate::scenario::load(&file).map_err(|e| e.to_string())?;
        Limits::new(&s).map_err(|e| e.to_string())
    }

    fn metrics(pairs: &[(&str, f64)]) -> Map<String, Value> {
        pairs.iter().map(|(k, v)| (k.to_string(), json!(v))).collect()
    }

    const TWO: &str = "[[limits]]\nmetric = \"runout_m\"\nmax = 104.0\nwhy = \"MK7\"\n\
                       [[limits]]\nmetric = \"arrested\"\nmin = 1.0\n";

    #[test]
    fn every_limit_held_is_safe_and_each_broken_one_is_named() {
        let l = limits(TWO).unwrap();
        let v = l.verdict(&metrics(&[("runout_m", 95.5), ("arrested", 1.0)]), None);
        assert_eq!(v["safe"], true);
        assert_eq!(v["violated"], json!([]));
        assert_eq!(v["limits"][0]["why"], "MK7");
        let v = l.verdict(&metrics(&[("runout_m", 120.0), ("arrested", 0.0)]), None);
        assert_eq!(v["safe"], false);
        assert_eq!(v["violated"], json!(["runout_m = 120 > 104", "arrested = 0 < 1"]));
        // The bound itself holds.
        assert_eq!(l.verdict(&metrics(&[("runout_m", 104.0), ("arrested", 1.0)]), None)["safe"], true);
        let v = l.verdict(&metrics(&[("runout_m", 95.5), ("arrested", 1.0)]), Some("hook"));
        assert_eq!(v["safe"], false);
        assert_eq!(v["violated"], json!(["the run failed (unit `hook`)"]));
    }

    #[test]
    fn a_missing_or_non_numeric_metric_is_not_safe() {
        let v = limits(TWO).unwrap().verdict(&metrics(&[("arrested", 1.0)]), None);
        assert_eq!(v["safe"], false);
        assert_eq!(v["violated"], json!(["runout_m missing"]));
        // A NaN metric is written as null.
        let mut m = metrics(&[("arrested", 1.0)]);
        m.insert("runout_m".into(), Value::Null);
        assert_eq!(limits(TWO).unwrap().verdict(&m, None)["violated"], json!(["runout_m is not a number"]));
    }

    #[test]
    fn bad_limits_are_refused_naming_the_key() {
        let e = limits("[[limits]]\nmetric = \"runout\"\nmax = 1.0\n").err().unwrap();
        assert!(e.contains("limits[0].metric") && e.contains("unknown metric \"runout\""), "{e}");
        let e = limits("[[limits]]\nmetric = \"runout_m\"\n").err().unwrap();
        assert!(e.contains("limits[0].max") && e.contains("expected `max`, `min` or both"), "{e}");
        let e = limits("[[limits]]\nmetric = \"runout_m\"\nmin = 2.0\nmax = 1.0\n").err().unwrap();
        assert!(e.contains("limits[0].min") && e.contains("above max"), "{e}");
        let e = limits("[[limits]]\nmetric = \"runout_m\"\nmax = 1.0\nabove = 3\n").err().unwrap();
        assert!(e.contains("limits") && e.contains("unknown field `above`"), "{e}");
        let e = limits("[[limits]]\nmetric = \"phase\"\nmax = 1.0\n").err().unwrap();
        assert!(e.contains("limits[0].metric") && e.contains("a label or a list"), "{e}");
        let e = limits("[[metrics]]\nname = \"safe\"\nkind = \"final\"\nsignal = \"a.x\"\n[[limits]]\nmetric = \"runout_m\"\nmax = 1.0\n").err().unwrap();
        assert!(e.contains("metrics[3].name") && e.contains("column of the verdict"), "{e}");
    }
}
