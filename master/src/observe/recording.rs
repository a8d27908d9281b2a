//! A recorder ([`crate::record::Recorder`]: MCAP, CSV) as an observer: it
//! writes at the start and at every recording instant.

use super::{Moment, RunObserver};
use crate::record::Recorder;
use crate::system::System;
use std::path::{Path, PathBuf};

pub struct Recording<R: Recorder> {
    recorder: R,
    path: PathBuf,
}

impl<R: Recorder> Recording<R> {
    pub fn new(recorder: R, path: PathBuf) -> Self {
        Self { recorder, path }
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
        self.recorder.begin(sys, master_signals)
    }

    fn start(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        self.recorder.record(at.ticks, at.sys, at.master)
    }

    fn step_taken(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        if at.record_instant { self.recorder.record(at.ticks, at.sys, at.master) } else { Ok(()) }
    }

    fn finish(&mut self) -> std::io::Result<()> {
        self.recorder.end()
    }
}
