//! A recorder ([`crate::record::Recorder`]: MCAP, CSV) as an observer: it
//! writes at the start and at every recording instant, and says in the
//! summary how long that took (`recording_wall_time_s`, all recorders
//! together): what recording costs a run, measured inside the run, where
//! two runs on a shared VM differ by more than that.

use super::{Moment, RunEnd, RunObserver};
use crate::record::Recorder;
use crate::system::System;
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

pub struct Recording<R: Recorder> {
    recorder: R,
    path: PathBuf,
    /// Wall time spent writing, s.
    busy: Duration,
}

impl<R: Recorder> Recording<R> {
    pub fn new(recorder: R, path: PathBuf) -> Self {
        Self { recorder, path, busy: Duration::ZERO }
    }

    fn timed(&mut self, write: impl FnOnce(&mut R) -> std::io::Result<()>) -> std::io::Result<()> {
        let start = Instant::now();
        let result = write(&mut self.recorder);
        self.busy += start.elapsed();
        result
    }
}

impl<R: Recorder> RunObserver for Recording<R> {
    fn name(&self) -> &'static str {
        "recorder"
    }

    fn file(&self) -> Option<&Path> {
        Some(&self.path)
    }

    fn begin(&mut self, sys: &System, master_signals: &[String]) -> std::io::Result<()> {
        self.timed(|r| r.begin(sys, master_signals))
    }

    fn start(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        self.timed(|r| r.record(at.ticks, at.sys, at.master))
    }

    fn step_taken(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        if at.record_instant { self.timed(|r| r.record(at.ticks, at.sys, at.master)) } else { Ok(()) }
    }

    fn finish(&mut self) -> std::io::Result<()> {
        self.timed(|r| r.end())
    }

    fn summarize(&self, summary: &mut Map<String, Value>, _end: &RunEnd<'_>) {
        let before = summary.get("recording_wall_time_s").and_then(Value::as_f64).unwrap_or(0.0);
        summary.insert("recording_wall_time_s".into(), (before + self.busy.as_secs_f64()).into());
    }
}
