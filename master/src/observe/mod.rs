//! What watches a run: one trait for everything that looks at the system
//! without changing it (the metrics, the energy audit and ledger, the
//! limits, the recorders), kept apart from the algorithm that steps the
//! units and from the unit handles, as libcosim keeps its observers.
//!
//! Call order, per run: [`RunObserver::begin`] once before the units are
//! initialized (a recorder writes its schemas, so a unit that fails at
//! initialization leaves a valid, empty recording); [`RunObserver::start`]
//! once with every unit initialized; [`RunObserver::step_taken`] after each
//! accepted macro step (never after one that step control rolls back);
//! [`RunObserver::finish`] once, whatever the outcome; then
//! [`RunObserver::summarize`] in the order the observers were added.

mod energy;
mod recording;

pub use energy::EnergyBooks;
pub use recording::Recording;

use crate::scenario::Clock;
use crate::system::{System, UnitFailure};
use serde_json::{Map, Value};
use std::path::Path;

/// What an observer is shown at one communication point.
pub struct Moment<'a> {
    pub sys: &'a System,
    /// Simulation time, ticks (ns): the start, or the end of the step just taken.
    pub ticks: i64,
    /// The macro step just taken, ticks (at the start: the first one's length).
    pub step: i64,
    /// The master's own signals: the macro step in s, then what the
    /// observers publish ([`RunObserver::published`]), named in `begin`.
    pub master: &'a [f64],
    /// Whether this is a recording instant (every `record_every`, and the stop).
    pub record_instant: bool,
}

/// How a run ended, for the summaries.
pub struct RunEnd<'a> {
    pub sys: &'a System,
    pub failure: Option<&'a UnitFailure>,
    /// The signal that stopped it early, if one did.
    pub interrupted: Option<i32>,
    /// How far it got, ticks.
    pub simulated_until: i64,
}

/// An observer of a run (the call order is in the module's doc).
pub trait RunObserver {
    /// Its name in an error message when it has no file.
    fn name(&self) -> &'static str;

    /// The file it writes, for the message when writing fails.
    fn file(&self) -> Option<&Path> {
        None
    }

    /// The master signals it publishes to the other observers (recorded
    /// beside every unit's outputs), fixed for the run.
    fn published(&self) -> Vec<String> {
        Vec::new()
    }

    /// Appends the current values of [`RunObserver::published`].
    fn publish(&self, _values: &mut Vec<f64>) {}

    /// Before the units are initialized; `master_signals` names `Moment::master`.
    fn begin(&mut self, _sys: &System, _master_signals: &[String]) -> std::io::Result<()> {
        Ok(())
    }

    /// Every unit initialized, at the start time.
    fn start(&mut self, _at: &Moment<'_>) -> std::io::Result<()> {
        Ok(())
    }

    /// After each accepted macro step.
    fn step_taken(&mut self, _at: &Moment<'_>) -> std::io::Result<()> {
        Ok(())
    }

    /// Once at the end, whether the run completed, failed or was
    /// interrupted; a file is left complete and valid.
    fn finish(&mut self) -> std::io::Result<()> {
        Ok(())
    }

    /// Its part of summary.json, given what the observers added before it wrote.
    fn summarize(&self, _summary: &mut Map<String, Value>, _end: &RunEnd<'_>) {}
}

/// The observers of one run, in the order they were added. The ones that
/// publish master signals see each moment first, so the others (the
/// recorders) see the values of the same moment. The first write that
/// fails is kept; the run stops at it.
#[derive(Default)]
pub struct Observers {
    list: Vec<Box<dyn RunObserver>>,
    publishes: Vec<bool>,
    master: Vec<f64>,
    error: Option<String>,
}

impl Observers {
    pub fn add(&mut self, observer: Box<dyn RunObserver>) {
        self.publishes.push(!observer.published().is_empty());
        self.list.push(observer);
    }

    /// Why a write failed (the file, the OS's cause, the time), if one did.
    pub fn write_failure(&self) -> Option<&String> {
        self.error.as_ref()
    }

    pub fn begin(&mut self, sys: &System, ticks: i64) {
        let mut names = vec!["macro_step_s".to_string()];
        for o in &self.list {
            names.extend(o.published());
        }
        for k in 0..self.list.len() {
            let result = self.list[k].begin(sys, &names);
            self.keep(k, result, ticks);
        }
    }

    pub fn start(&mut self, sys: &System, ticks: i64, step: i64) {
        self.each(sys, ticks, step, true, |o, at| o.start(at));
    }

    pub fn step_taken(&mut self, sys: &System, ticks: i64, step: i64, record_instant: bool) {
        self.each(sys, ticks, step, record_instant, |o, at| o.step_taken(at));
    }

    pub fn finish(&mut self, ticks: i64) {
        for k in 0..self.list.len() {
            let result = self.list[k].finish();
            self.keep(k, result, ticks);
        }
    }

    pub fn summarize(&self, summary: &mut Map<String, Value>, end: &RunEnd<'_>) {
        for o in &self.list {
            o.summarize(summary, end);
        }
    }

    /// Shows one moment to the publishers, gathers what they publish, then
    /// shows it to the rest.
    fn each(
        &mut self,
        sys: &System,
        ticks: i64,
        step: i64,
        record_instant: bool,
        mut call: impl FnMut(&mut dyn RunObserver, &Moment<'_>) -> std::io::Result<()>,
    ) {
        let mut master = std::mem::take(&mut self.master);
        master.clear();
        master.push(Clock::seconds(step));
        for publishers in [true, false] {
            for k in 0..self.list.len() {
                if self.publishes[k] != publishers {
                    continue;
                }
                let at = Moment { sys, ticks, step, master: &master, record_instant };
                let result = call(self.list[k].as_mut(), &at);
                self.keep(k, result, ticks);
            }
            if publishers {
                for (o, _) in self.list.iter().zip(&self.publishes).filter(|(_, p)| **p) {
                    o.publish(&mut master);
                }
            }
        }
        self.master = master;
    }

    fn keep(&mut self, k: usize, result: std::io::Result<()>, ticks: i64) {
        if let Err(e) = result
            && self.error.is_none()
        {
            let what = self.list[k].file().map_or_else(|| self.list[k].name().to_string(), |p| p.display().to_string());
            self.error = Some(format!(
                "cannot write {what}: {} at t = {} s; the run stopped there",
                tailhook_interfaces::error_with_causes(&e),
                Clock::seconds(ticks)
            ));
        }
    }
}
