//! Units in a process of their own (`isolation = "process"`).
//!
//! A unit loaded into the master shares its address space: a segfault, an
//! abort or an exit() in it ends the master with it, and a hang hangs it.
//! Here the unit's library is loaded by `tailhook-unit-host`, a child
//! process that serves the FMI calls one at a time over its standard input
//! and output ([`protocol`]). The master waits for each answer at most the
//! unit's `timeout_s`; a host that dies or does not answer becomes an
//! [`super::FmiError`] with status fmi2Fatal naming the call and the cause
//! (the signal, the exit status or the timeout), so the run ends cleanly with
//! its recording. The host keeps the FMI 2.0 state machine itself (it drives
//! the unit through the same [`super::Instance`] code as the master does in
//! process).
//!
//! Cost: each call is a round trip through two pipes (measured in the
//! master's `unit_step` bench).

mod client;
mod host;
pub mod protocol;

pub use client::signal_name;
pub(crate) use client::{RemoteInstance, RemoteState};
pub use host::serve;

use std::path::PathBuf;
use std::time::Duration;

/// How to start a unit in its own process.
#[derive(Debug, Clone)]
pub struct Isolation {
    /// The `tailhook-unit-host` executable.
    pub host: PathBuf,
    /// Longest wait for one call's answer; `None` waits for ever.
    pub timeout: Option<Duration>,
}

/// The host executable's file name.
pub const HOST_NAME: &str = "tailhook-unit-host";
