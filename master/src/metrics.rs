//! Named results for summary.json, evaluated at every macro step (not only at
//! recording instants, so a peak between records is not missed).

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
    /// For label: the names of the codes, and the metric whose time to
    /// take the code at.
    labels: Vec<String>,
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
            let reference = match (kind, rs) {
                (MetricKind::MaxAbsError, Some(r)) => {
                    let Some(model) = &reference else {
                        return Err(err("reference", "needs a [reference] table".into()));
                    };
                    Some(model.signals().iter().position(|s| s == r).ok_or_else(|| {
                        err("reference", format!("the reference has no signal \"{r}\"; it has {:?}", model.signals()))
                    })?)
                }
                (MetricKind::MaxAbsError, None) => {
                    return Err(err("reference", "max-abs-error needs a reference signal".into()));
                }
                (_, Some(_)) => return Err(err("reference", "only max-abs-error takes a reference".into())),
                (_, None) => None,
            };
            let needs_threshold = matches!(
                kind,
                MetricKind::FirstTimeAbove
                    | MetricKind::DescentAfter
                    | MetricKind::LocalMaxima
                    | MetricKind::IntervalChanges
                    | MetricKind::IntervalMaxima
                    | MetricKind::MaxWithin
                    | MetricKind::TimeOfMaxWithin
                    | MetricKind::MeanWithin
                    | MetricKind::MeanDropRate
                    | MetricKind::Ripple
            );
            let threshold = match (needs_threshold, threshold) {
                (true, Some(t)) => *t,
                (true, None) => return Err(err("threshold", "this kind needs a threshold".into())),
                (false, Some(_)) => {
                    return Err(err(
                        "threshold",
                        "only first-time-above, descent-after, local-maxima and interval-changes take a threshold"
                            .into(),
                    ));
                }
                (false, None) => 0.0,
            };
            let when = match (kind, when) {
                (MetricKind::DescentAfter, Some(list)) if !list.is_empty() => {
                    list.iter().map(|s| find("when", s)).collect::<Result<Vec<_>, _>>()?
                }
                (MetricKind::DescentAfter, _) => {
                    return Err(err("when", "descent-after needs a list of signals".into()));
                }
                (
                    MetricKind::IntervalChanges
                    | MetricKind::IntervalMaxima
                    | MetricKind::MaxWithin
                    | MetricKind::TimeOfMaxWithin
                    | MetricKind::MeanWithin
                    | MetricKind::MeanDropRate
                    | MetricKind::Ripple,
                    Some(list),
                ) if list.len() == 1 => vec![find("when", &list[0])?],
                (
                    MetricKind::IntervalChanges
                    | MetricKind::IntervalMaxima
                    | MetricKind::MaxWithin
                    | MetricKind::TimeOfMaxWithin
                    | MetricKind::MeanWithin
                    | MetricKind::MeanDropRate
                    | MetricKind::Ripple,
                    _,
                ) => {
                    return Err(err("when", "this kind needs exactly one signal, e.g. [\"hook.in_contact\"]".into()));
                }
                (_, Some(_)) => {
                    return Err(err(
                        "when",
                        "only descent-after, interval-changes and interval-maxima take `when`".into(),
                    ));
                }
                (_, None) => Vec::new(),
            };
            let labels = match (kind, labels) {
                (MetricKind::Label, Some(l)) if !l.is_empty() => l.clone(),
                (MetricKind::Label, _) => {
                    return Err(err("labels", "label needs a non-empty list of names for the codes 1, 2, ...".into()));
                }
                (_, Some(_)) => return Err(err("labels", "only label takes `labels`".into())),
                (_, None) => Vec::new(),
            };
            let windowed = matches!(
                kind,
                MetricKind::MaxWithin
                    | MetricKind::TimeOfMaxWithin
                    | MetricKind::MeanWithin
                    | MetricKind::MaxDropRate
                    | MetricKind::Ripple
            );
            let window = match (windowed, kind, window) {
                (true, _, Some(w)) | (false, MetricKind::DescentAfter, Some(w)) if w.is_finite() && *w > 0.0 => *w,
                (true, _, _) => return Err(err("window", "this kind needs a window > 0 (s)".into())),
                (false, MetricKind::DescentAfter, Some(_)) => {
                    return Err(err("window", "expected a window > 0 (s), or none for the whole run".into()));
                }
                (false, _, Some(_)) => {
                    return Err(err(
                        "window",
                        "only max-within, time-of-max-within, mean-within, max-drop-rate, ripple and descent-after \
                         take a window"
                            .into(),
                    ));
                }
                (false, _, None) => 0.0,
            };
            let average = match (kind, average) {
                (MetricKind::MaxWithin | MetricKind::TimeOfMaxWithin, Some(a)) if a.is_finite() && *a >= 0.0 => *a,
                (MetricKind::MaxWithin | MetricKind::TimeOfMaxWithin, Some(_)) => {
                    return Err(err("average", "expected a duration >= 0 (s)".into()));
                }
                (MetricKind::Ripple, Some(a)) if a.is_finite() && *a > 0.0 => *a,
                (MetricKind::Ripple, _) => {
                    return Err(err("average", "ripple needs the moving mean's length, a duration > 0 (s)".into()));
                }
                (_, Some(_)) => {
                    return Err(err(
                        "average",
                        "only max-within, time-of-max-within and ripple take an average".into(),
                    ));
                }
                (_, None) => 0.0,
            };
            let before_stop = match (kind, before_stop) {
                (MetricKind::Ripple, Some(b)) if b.is_finite() && *b >= 0.0 => *b,
                (MetricKind::Ripple, Some(_)) => {
                    return Err(err("before_stop", "expected a duration >= 0 (s)".into()));
                }
                (_, Some(_)) => return Err(err("before_stop", "only ripple takes before_stop".into())),
                (_, None) => 0.0,
            };
            let rate = matches!(kind, MetricKind::MaxDropRate | MetricKind::MeanDropRate);
            let scale = match (rate, scale) {
                (true, Some(s)) if s.is_finite() => *s,
                (true, Some(_)) => return Err(err("scale", "expected a finite factor".into())),
                (true, None) => 1.0,
                (false, Some(_)) => {
                    return Err(err("scale", "only max-drop-rate and mean-drop-rate take a scale".into()));
                }
                (false, None) => 1.0,
            };
            let at_metric = match (kind, at_metric) {
                (MetricKind::Label | MetricKind::Final, Some(m)) => Some(
                    items
                        .iter()
                        .position(|x: &Metric| &x.name == m)
                        .ok_or_else(|| err("at_metric", format!("\"{m}\" is not a metric listed before this one")))?,
                ),
                (_, Some(_)) => return Err(err("at_metric", "only label and final take at_metric".into())),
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
        Ok(Self { items, reference })
    }

    /// Takes the system's outputs at time `t` into account.
    pub fn observe(&mut self, t: f64, sys: &System) {
        let needs_reference = self.items.iter().any(|m| m.reference.is_some());
        let reference = if needs_reference { self.reference.as_ref().map(|r| r.at(t)) } else { None };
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
                    let now = at_metric_now(m, before, t);
                    let valid = x.round() >= 1.0 && (x.round() as usize) <= m.labels.len();
                    if now && valid {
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
                    let x = if m.average > 0.0 {
                        m.history.push_back((t, x));
                        while m.history.front().is_some_and(|&(tf, _)| tf <= t - m.average * (1.0 - 1e-9)) {
                            m.history.pop_front();
                        }
                        m.history.iter().map(|&(_, v)| v).sum::<f64>() / m.history.len() as f64
                    } else {
                        x
                    };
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
                    MetricKind::Label => json!(m.labels[m.value.round() as usize - 1]),
                    MetricKind::Ripple => json!(ripple(m)?),
                    _ => json!(m.value),
                };
                Some((m.name.clone(), v))
            })
            .collect()
    }
}

/// A ripple metric's value from its samples: rms of x minus its centred
/// moving mean (the samples within average / 2 either side, cut at the
/// record's ends) over the samples up to before_stop before the last, as
/// a fraction of their mean; None without samples or with a zero mean.
fn ripple(m: &Metric) -> Option<f64> {
    let samples = &m.history;
    let t_end = samples.back()?.0 - m.before_stop;
    let prefix: Vec<f64> = std::iter::once(0.0)
        .chain(samples.iter().scan(0.0, |sum, &(_, x)| {
            *sum += x;
            Some(*sum)
        }))
        .collect();
    let half = 0.5 * m.average;
    let (mut lo, mut hi) = (0, 0);
    let (mut sum, mut squares, mut count) = (0.0, 0.0, 0usize);
    for &(t, x) in samples.iter().take_while(|(t, _)| *t <= t_end) {
        while samples[lo].0 < t - half {
            lo += 1;
        }
        while hi < samples.len() && samples[hi].0 <= t + half {
            hi += 1;
        }
        let mean = (prefix[hi] - prefix[lo]) / (hi - lo) as f64;
        sum += x;
        squares += (x - mean).powi(2);
        count += 1;
    }
    let mean = sum / count as f64;
    (count > 0 && mean != 0.0).then(|| (squares / count as f64).sqrt() / mean.abs())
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
