//! How often a recorder hands what it holds to the operating system.
//!
//! A run killed outright (SIGKILL, a segfault or abort in a unit loaded in
//! process, a unit's exit()) runs no destructor: whatever a recorder still
//! buffers is lost. Handing it over every [`FLUSH_EVERY_S`] of wall time
//! bounds that loss to under a second of wall time, whatever the simulated
//! rate, at the cost of smaller MCAP chunks (a chunk per half second, a few
//! hundred kB at the main job's rate, compresses as well as larger ones).

use std::time::{Duration, Instant};

/// Wall time between hand-overs [s]: half the one-second loss bound, so
/// the chunk being written when the process dies is the only one lost.
pub const FLUSH_EVERY_S: f64 = 0.5;

/// Says when the next hand-over is due.
#[derive(Debug)]
pub struct FlushCadence {
    last: Instant,
    every: Duration,
}

impl Default for FlushCadence {
    fn default() -> Self {
        Self { last: Instant::now(), every: Duration::from_secs_f64(FLUSH_EVERY_S) }
    }
}

impl FlushCadence {
    /// Whether a hand-over is due now; if so, the next one is counted from now.
    pub fn due(&mut self) -> bool {
        let now = Instant::now();
        if now.duration_since(self.last) >= self.every {
            self.last = now;
            true
        } else {
            false
        }
    }
}
