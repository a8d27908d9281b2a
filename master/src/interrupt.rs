//! Stopping on SIGINT or SIGTERM without losing the run (issue 16).
//!
//! The first signal only sets a flag; [`crate::run`] looks at it before
//! each macro step and, when set, ends the run there like a completed one:
//! the recording finished (summary section and footer), summary.json
//! written with `status = "interrupted"`, the signal and the time reached.
//! A second signal ends the process at once with 128 + its number, for a
//! run that does not come back (a unit hanging in a call), after removing
//! the folders .fmu archives were unpacked into (no destructor runs then). Sweeps stop
//! launching runs once the flag is set. The handlers are the command-line
//! tool's: a library user that installs none never sees the flag set.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// The signals that interrupt a run.
pub const SIGNALS: [i32; 2] = [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM];

/// The first signal received (0: none) and whether one was.
struct Flags {
    signal: Arc<AtomicUsize>,
    seen: Arc<AtomicBool>,
}

fn flags() -> &'static Flags {
    static FLAGS: OnceLock<Flags> = OnceLock::new();
    FLAGS.get_or_init(|| Flags { signal: Arc::new(AtomicUsize::new(0)), seen: Arc::new(AtomicBool::new(false)) })
}

/// Installs the handlers for [`SIGNALS`]: the first sets the flag, a second
/// exits at once with 128 + its number.
pub fn install() -> Result<(), String> {
    let f = flags();
    for sig in SIGNALS {
        let failed = |e: std::io::Error| format!("cannot install the handler for {}: {e}", name(sig));
        signal_hook::flag::register(sig, Arc::clone(&f.seen)).map_err(failed)?;
        signal_hook::flag::register_usize(sig, Arc::clone(&f.signal), sig as usize).map_err(failed)?;
    }
    // The second signal is handled on a thread of its own, outside the
    // signal handler, where removing folders is allowed.
    let mut signals =
        signal_hook::iterator::Signals::new(SIGNALS).map_err(|e| format!("cannot watch for a second signal: {e}"))?;
    std::thread::Builder::new()
        .name("second-signal".into())
        .spawn(move || {
            let mut received = 0;
            for sig in signals.forever() {
                received += 1;
                if received >= 2 {
                    tailhook_interfaces::import::remove_unpacked_folders();
                    std::process::exit(i32::from(exit_status(sig)));
                }
            }
        })
        .map_err(|e| format!("cannot start the signal thread: {e}"))?;
    Ok(())
}

/// The signal that asked the run to stop, if one has.
pub fn pending() -> Option<i32> {
    match flags().signal.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s as i32),
    }
}

/// The signal's name, for summary.json and messages.
pub fn name(signal: i32) -> String {
    match signal {
        signal_hook::consts::SIGINT => "SIGINT".into(),
        signal_hook::consts::SIGTERM => "SIGTERM".into(),
        other => format!("signal {other}"),
    }
}

/// The exit status of a process a signal stopped: 128 + its number (130
/// for SIGINT, 143 for SIGTERM), as a shell reports it.
pub fn exit_status(signal: i32) -> u8 {
    (128 + signal).clamp(0, 255) as u8
}
