//! Named results for summary.json, evaluated at every macro step (not only at
//! recording instants, so a peak between records is not missed). What each
//! kind takes is one table (kinds.rs); how it is evaluated is its case in
//! [`Metrics::observe`]; the ripple's statistic is ripple.rs.

mod kinds;
mod ripple;

use kinds::{When, only};

use crate::reference::{self, Reference};
use crate::scenario::{MetricKind, MetricSpec, Scenario, ScenarioError};
use crate::system::System;
use serde_json::{Map, Value, json};

struct Metric {
    name: String,
    kind: MetricKind,
    /// (unit index, output index) of the signal.
    signal: (usize, usize),
    reference: Option<usize>,
    threshold: f64,
    /// Signals that start a `descent-after`.
    when: Vec<(usize, usize)>,
    from_time: f64,
    /// The running result (for min: the smallest value; for descent-after:
    /// the smallest value since the trigger) and the time it refers to.
    value: f64,
    time: f64,
    /// For descent-after: the signal's value at the trigger.
    start: Option<f64>,
    /// For local-maxima: the last two values and the maxima found (for
    /// interval-changes: the changes found).
    previous: [f64; 2],
    maxima: Vec<f64>,
    /// For interval-changes: whether the `when` signal has been above the
    /// threshold, and the signal's value when the open interval began.
    armed: bool,
    interval_start: Option<f64>,
    /// For label: the names of the codes (code, name), and the metric
    /// whose time to take the code at.
    labels: Vec<(i64, String)>,
    at_metric: Option<usize>,
    /// For max-within and mean-within: the window, s, and the trigger time;
    /// for mean-within also the integral of the signal and the time covered.
    window: f64,
    trigger: Option<f64>,
    integral: f64,
    covered: f64,
    /// For max-within: the moving-mean length, s (0: none), over `history`.
    average: f64,
    /// For max-drop-rate: the factor and the recent (t, x) history (for
    /// ripple: every (t, x) from the lead-in's end on).
    scale: f64,
    history: std::collections::VecDeque<(f64, f64)>,
    /// Stop observing once this signal exceeds 0.5.
    stop_when: Option<(usize, usize)>,
    stopped: bool,
    seen: bool,
    /// For ripple: the seconds left out before observing ends.
    before_stop: f64,
}

pub struct Metrics {
    items: Vec<Metric>,
    reference: Option<Box<dyn Reference>>,
    /// The reference's signals at the last observation (kept: a step
    /// allocates nothing).
    reference_values: Vec<f64>,
}

impl Metrics {
    pub fn new(scenario: &Scenario, sys: &System) -> Result<Self, ScenarioError> {
        let file = scenario.file.as_path();
        let reference = scenario.spec.reference.as_ref().map(reference::from_spec);
        let mut items = Vec::new();
        let mut names = std::collections::HashSet::new();
        for (i, spec) in scenario.spec.metrics.iter().enumerate() {
            let MetricSpec {
                name,
                kind,
                signal,
                reference: rs,
                from_time,
                threshold,
                when,
                labels,
                window,
                average,
                at_metric,
                stop_when,
                scale,
                before_stop,
            } = spec;
            let key = format!("metrics[{i}]");
            let err = |k: &str, m: String| ScenarioError::at(file, format!("{key}.{k}"), m);
            if !names.insert(name.clone()) {
                return Err(err("name", format!("metric \"{name}\" is defined twice")));
            }
            let find = |k: &str, s: &str| {
                sys.find_output(s)
                    .ok_or_else(|| err(k, format!("\"{s}\" is not an output of any unit (expected unit.output)")))
            };
            let signal = find("signal", signal)?;
            let (kind_name, takes) = kinds::takes(*kind);
            let reference = match (takes.reference, rs) {
                (true, Some(r)) => {
                    let Some(model) = &reference else {
                        return Err(err("reference", "needs a [reference] table".into()));
                    };
                    Some(model.signals().iter().position(|s| s == r).ok_or_else(|| {
                        err("reference", format!("the reference has no signal \"{r}\"; it has {:?}", model.signals()))
                    })?)
                }
                (true, None) => return Err(err("reference", format!("{kind_name} needs a reference signal"))),
                (false, Some(_)) => return Err(err("reference", only("a reference", |t| t.reference))),
                (false, None) => None,
            };
            let number = |key: &str, value: &Option<f64>, which: fn(&kinds::Takes) -> kinds::Number| {
                kinds::number(*kind, key, *value, which).map_err(|m| err(key, m))
            };
            let threshold = number("threshold", threshold, |t| t.threshold)?;
            let window = number("window", window, |t| t.window)?;
            let average = number("average", average, |t| t.average)?;
            let before_stop = number("before_stop", before_stop, |t| t.before_stop)?;
            let scale = number("scale", scale, |t| t.scale)?;
            let when = match (takes.when, when) {
                (When::No, None) => Vec::new(),
                (When::No, Some(_)) => return Err(err("when", only("`when`", |t| t.when != When::No))),
                (When::One, Some(list)) if list.len() == 1 => vec![find("when", &list[0])?],
                (When::One, _) => {
                    return Err(err(
                        "when",
                        format!("{kind_name} needs exactly one signal, e.g. [\"hook.in_contact\"]"),
                    ));
                }
                (When::Some, Some(list)) if !list.is_empty() => {
                    list.iter().map(|s| find("when", s)).collect::<Result<Vec<_>, _>>()?
                }
                (When::Some, _) => return Err(err("when", format!("{kind_name} needs a list of signals"))),
            };
            // An Enumeration output names its own codes (its type's items);
            // a list in the scenario names the codes 1, 2, ... of any other.
            let (su, so) = signal;
            let enumeration =
                sys.units[su].outputs[so].enumeration.as_ref().and_then(|t| sys.units[su].fmu.model.enumeration(t));
            let labels = match (takes.labels, labels, enumeration) {
                (true, Some(l), _) if !l.is_empty() => (1..).zip(l.iter().cloned()).collect(),
                (true, None, Some(t)) => t.items.iter().map(|i| (i64::from(i.value), i.name.clone())).collect(),
                (true, _, _) => {
                    return Err(err(
                        "labels",
                        format!(
                            "{kind_name} needs a non-empty list of names for the codes 1, 2, ... (or an Enumeration signal, whose items name them)"
                        ),
                    ));
                }
                (false, Some(_), _) => return Err(err("labels", only("`labels`", |t| t.labels))),
                (false, None, _) => Vec::new(),
            };
            let at_metric = match (takes.at_metric, at_metric) {
                (true, Some(m)) => Some(
                    items
                        .iter()
                        .position(|x: &Metric| &x.name == m)
                        .ok_or_else(|| err("at_metric", format!("\"{m}\" is not a metric listed before this one")))?,
                ),
                (false, Some(_)) => return Err(err("at_metric", only("at_metric", |t| t.at_metric))),
                (_, None) => None,
            };
            let stop_when = stop_when.as_ref().map(|s| find("stop_when", s)).transpose()?;
            items.push(Metric {
                name: name.clone(),
                kind: *kind,
                signal,
                reference,
                threshold,
                when,
                from_time: from_time.unwrap_or(f64::NEG_INFINITY),
                value: 0.0,
                time: 0.0,
                start: None,
                previous: [f64::NAN; 2],
                maxima: Vec::new(),
                armed: false,
                interval_start: None,
                labels,
                at_metric,
                window,
                trigger: None,
                integral: 0.0,
                covered: 0.0,
                average,
                scale,
                history: std::collections::VecDeque::new(),
                stop_when,
                stopped: false,
                seen: false,
                before_stop,
            });
        }
        let reference_values = vec![0.0; reference.as_ref().map_or(0, |r| r.signals().len())];
        Ok(Self { items, reference, reference_values })
    }

    /// Takes the system's outputs at time `t` into account.
    pub fn observe(&mut self, t: f64, sys: &System) {
        let needs_reference = self.items.iter().any(|m| m.reference.is_some());
        let reference = match &self.reference {
            Some(r) if needs_reference => {
                r.write_at(t, &mut self.reference_values);
                Some(&self.reference_values)
            }
            _ => None,
        };
        let out = |(u, o): (usize, usize)| sys.units[u].output_values[o];
        for k in 0..self.items.len() {
            let (before, rest) = self.items.split_at_mut(k);
            let m = &mut rest[0];
            if let Some(s) = m.stop_when {
                let stopping = !m.stopped && out(s) > 0.5;
                // A flight the stop interrupts (the hook engaging the cable
                // in mid-rebound) counts with its top so far.
                if stopping && m.kind == MetricKind::IntervalMaxima && m.interval_start.is_some() {
                    m.maxima.push(m.value);
                    m.interval_start = None;
                }
                m.stopped |= stopping;
            }
            if t < m.from_time || m.stopped {
                continue;
            }
            let x = out(m.signal);
            // Keep the larger of `candidate` (as a maximum) and the stored value.
            let mut keep_max = |candidate: f64, value: f64| {
                if !m.seen || candidate > m.value {
                    m.value = value;
                    m.time = t;
                }
                m.seen = true;
            };
            match m.kind {
                MetricKind::Final => {
                    let x = if m.average > 0.0 { trailing_mean(&mut m.history, t, x, m.average) } else { x };
                    if at_metric_now(m, before, t) {
                        m.value = x;
                        m.time = t;
                        m.seen = true;
                    }
                }
                MetricKind::Max | MetricKind::TimeOfMax => keep_max(x, x),
                MetricKind::MaxAbs => keep_max(x.abs(), x.abs()),
                MetricKind::MaxAbsError => {
                    let r = reference.as_ref().expect("checked at construction")[m.reference.expect("checked")];
                    keep_max((x - r).abs(), (x - r).abs());
                }
                MetricKind::Min => {
                    if !m.seen || x < m.value {
                        m.value = x;
                        m.time = t;
                    }
                    m.seen = true;
                }
                MetricKind::FirstTimeAbove => {
                    if !m.seen && x > m.threshold {
                        m.value = t;
                        m.time = t;
                        m.seen = true;
                    }
                }
                MetricKind::LocalMaxima => {
                    let [older, last] = m.previous;
                    if last > older && last >= x && last > m.threshold {
                        m.maxima.push(last);
                    }
                    m.previous = [last, x];
                    m.seen = true;
                }
                MetricKind::IntervalChanges | MetricKind::IntervalMaxima => {
                    let below = out(m.when[0]) < m.threshold;
                    match (below, m.interval_start) {
                        (false, Some(start)) => {
                            let change = m.kind == MetricKind::IntervalChanges;
                            m.maxima.push(if change { x - start } else { m.value });
                            m.interval_start = None;
                        }
                        (true, None) if m.armed => {
                            m.interval_start = Some(x);
                            m.value = x;
                        }
                        (true, Some(_)) => m.value = m.value.max(x),
                        _ => {}
                    }
                    m.armed |= !below;
                    m.seen = true;
                }
                MetricKind::Label => {
                    // A value without a label is still reported (to_json), so
                    // that a phase past the scenario's list is not lost.
                    if at_metric_now(m, before, t) {
                        m.value = x;
                        m.time = t;
                        m.seen = true;
                    }
                }
                MetricKind::MaxDropRate => {
                    m.history.push_back((t, x));
                    while m.history.len() > 2 && m.history[1].0 <= t - m.window {
                        m.history.pop_front();
                    }
                    let (t0, x0) = m.history[0];
                    if t - t0 >= m.window * (1.0 - 1e-9) {
                        let rate = (x0 - x) / (t - t0) * m.scale;
                        keep_max(rate, rate);
                    }
                }
                MetricKind::MeanDropRate => {
                    if m.trigger.is_none() && out(m.when[0]) > m.threshold {
                        m.trigger = Some(t);
                        m.start = Some(x);
                    }
                    if let (Some(t0), Some(x0), false) = (m.trigger, m.start, m.armed) {
                        if t > t0 {
                            m.value = (x0 - x) / (t - t0) * m.scale;
                            m.time = t;
                            m.seen = true;
                        }
                        // `armed` marks the end: the signal reached 0.
                        m.armed = x <= 0.0;
                    }
                }
                MetricKind::MaxWithin | MetricKind::TimeOfMaxWithin => {
                    if m.trigger.is_none() && out(m.when[0]) > m.threshold {
                        m.trigger = Some(t);
                    }
                    let x = if m.average > 0.0 { trailing_mean(&mut m.history, t, x, m.average) } else { x };
                    if m.trigger.is_some_and(|t0| t <= t0 + m.window) {
                        keep_max(x, x);
                    }
                }
                MetricKind::MeanWithin => {
                    // `time` holds the previous instant once triggered.
                    if let Some(t0) = m.trigger {
                        let dt = t.min(t0 + m.window) - m.time;
                        if dt > 0.0 {
                            m.integral += x * dt;
                            m.covered += dt;
                            m.value = m.integral / m.covered;
                            m.seen = true;
                        }
                    } else if out(m.when[0]) > m.threshold {
                        m.trigger = Some(t);
                    }
                    m.time = t;
                }
                MetricKind::Ripple => {
                    if m.trigger.is_none() && out(m.when[0]) > m.threshold {
                        m.trigger = Some(t);
                    }
                    if m.trigger.is_some_and(|t0| t >= t0 + m.window) {
                        m.history.push_back((t, x));
                        m.seen = true;
                    }
                }
                MetricKind::DescentAfter => {
                    if m.start.is_none() && m.when.iter().any(|&s| out(s) > m.threshold) {
                        m.start = Some(x);
                        m.trigger = Some(t);
                        m.value = x;
                        m.time = t;
                        m.seen = true;
                    }
                    let open = m.window == 0.0 || m.trigger.is_some_and(|t0| t <= t0 + m.window);
                    if m.start.is_some() && open && x < m.value {
                        m.value = x;
                        m.time = t;
                    }
                }
            }
        }
    }

    pub fn to_json(&self) -> Map<String, Value> {
        self.items
            .iter()
            .filter(|m| m.seen)
            .filter_map(|m| {
                let v = match m.kind {
                    MetricKind::TimeOfMax | MetricKind::TimeOfMaxWithin => json!(m.time),
                    MetricKind::DescentAfter => json!(m.start.unwrap_or(m.value) - m.value),
                    MetricKind::LocalMaxima | MetricKind::IntervalChanges | MetricKind::IntervalMaxima => {
                        json!(m.maxima)
                    }
                    MetricKind::Label => json!(label_of(&m.labels, m.value)),
                    MetricKind::Ripple => json!(ripple::value(&m.history, m.average, m.before_stop)?),
                    _ => json!(m.value),
                };
                Some((m.name.clone(), v))
            })
            .collect()
    }
}

/// The mean of the samples over the last `span` seconds up to `t`, `x`
/// (at `t`) included: the same window for every kind that takes `average`,
/// so a `final` at a `max-within`'s time with the same `average` reads the
/// same samples the maximum was taken over.
fn trailing_mean(history: &mut std::collections::VecDeque<(f64, f64)>, t: f64, x: f64, span: f64) -> f64 {
    history.push_back((t, x));
    while history.front().is_some_and(|&(tf, _)| tf <= t - span * (1.0 - 1e-9)) {
        history.pop_front();
    }
    history.iter().map(|&(_, v)| v).sum::<f64>() / history.len() as f64
}

/// The label a `label` metric names for `value` (1-based), or the value
/// itself, marked, when the scenario's list has no label for it (a bounce
/// phase past the listed rebounds): reported rather than dropped.
fn label_of(labels: &[(i64, String)], value: f64) -> String {
    let k = value.round() as i64;
    match labels.iter().find(|(code, _)| *code == k) {
        Some((_, label)) => label.clone(),
        None => format!("{value} (no label)"),
    }
}

/// Whether `m` takes its value now: always without `at_metric`, else when
/// that earlier metric last took its value at `t`.
fn at_metric_now(m: &Metric, before: &[Metric], t: f64) -> bool {
    m.at_metric.is_none_or(|r| before[r].seen && before[r].time == t)
}

impl crate::observe::RunObserver for Metrics {
    fn name(&self) -> &'static str {
        "metrics"
    }

    fn start(&mut self, at: &crate::observe::Moment<'_>) -> std::io::Result<()> {
        self.observe(crate::scenario::Clock::seconds(at.ticks), at.sys);
        Ok(())
    }

    fn step_taken(&mut self, at: &crate::observe::Moment<'_>) -> std::io::Result<()> {
        self.observe(crate::scenario::Clock::seconds(at.ticks), at.sys);
        Ok(())
    }

    fn summarize(&self, summary: &mut Map<String, Value>, _end: &crate::observe::RunEnd<'_>) {
        summary.insert("metrics".into(), Value::Object(self.to_json()));
    }
}

#[cfg(test)]
mod label_tests {
    use super::label_of;

    /// Regression (issue 15): a bounce phase past the scenario's list of
    /// labels (rebound 7 with six listed) left `engagement_phase` out of
    /// summary.json and blank in the sweep table.
    #[test]
    fn a_value_without_a_label_is_reported_not_dropped() {
        let labels: Vec<(i64, String)> = (1..).zip(["deck", "up 1"].iter().map(|s| s.to_string())).collect();
        assert_eq!(label_of(&labels, 1.0), "deck");
        assert_eq!(label_of(&labels, 2.0), "up 1");
        assert_eq!(label_of(&labels, 3.0), "3 (no label)");
        assert_eq!(label_of(&labels, 0.0), "0 (no label)");
    }
}
