//! A sweep's run in a process of its own, so a run that crashes (a unit's
//! segfault, an abort, an out-of-memory kill) or hangs costs one row, not the
//! sweep. The child is this same tailhook binary, `tailhook sweep-run FILE
//! INDEX --out DIR` (hidden), which loads the sweep, applies run INDEX's
//! values and runs it as `tailhook run` would; the parent reads its
//! summary.json for the row.
//!
//! A run past the sweep's `timeout_s` (wall time) is sent SIGTERM, so it
//! stops at its macro step with its recording and an "interrupted" summary,
//! and SIGKILL after [`TERM_GRACE_S`] if it is stuck inside a unit. A
//! signal the sweep receives is passed on to its running children.

use super::table::Row;
use serde_json::Value;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// How long a run sent SIGTERM (timeout or interrupt) may take to write its
/// results before it is killed [s].
pub const TERM_GRACE_S: f64 = 5.0;

/// How a sweep starts its runs.
#[derive(Debug, Clone, Default)]
pub enum Runner {
    /// Each run on a worker thread of this process (library use; a run that
    /// crashes takes the sweep with it, and there is no timeout).
    #[default]
    InThread,
    /// Each run in a child process of `exe` (the tailhook binary).
    Process {
        exe: PathBuf,
        /// Pass `--isolate` on: every unit of every run in its own process too.
        isolate_units: bool,
    },
}

/// How the child ended, as the parent saw it.
enum End {
    Exited(i32),
    Signalled(i32),
    TimedOut,
}

fn signal_of(status: std::process::ExitStatus) -> End {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => End::Exited(c),
        (None, Some(s)) => End::Signalled(s),
        _ => End::Exited(-1),
    }
}

/// Sends `signal` to a child not yet reaped (so its pid is still its own);
/// a child that has just exited makes this a no-op.
fn send(child: &Child, signal: i32) {
    if let Ok(signal) = nix::sys::signal::Signal::try_from(signal) {
        let _ = nix::sys::signal::kill(nix::unistd::Pid::from_raw(child.id() as i32), signal);
    }
}

/// Waits for `child`, ending it past `timeout` or on an interrupt.
fn supervise(child: &mut Child, timeout: Option<Duration>) -> std::io::Result<End> {
    let start = Instant::now();
    let mut term_sent: Option<(Instant, bool)> = None;
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(match term_sent {
                Some((_, true)) => End::TimedOut,
                _ => signal_of(status),
            });
        }
        match term_sent {
            None => {
                if let Some(signal) = crate::interrupt::pending() {
                    send(child, signal);
                    term_sent = Some((Instant::now(), false));
                } else if timeout.is_some_and(|t| start.elapsed() >= t) {
                    send(child, libc::SIGTERM);
                    term_sent = Some((Instant::now(), true));
                }
            }
            Some((at, _)) if at.elapsed().as_secs_f64() > TERM_GRACE_S => {
                let _ = child.kill();
            }
            Some(_) => {}
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn read_summary(dir: &Path) -> Option<Value> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

/// The error line a refused run printed (`error: ...`), or its whole stderr.
fn error_text(stderr: &str) -> String {
    let line = stderr.lines().rev().find(|l| l.starts_with("error: ")).map(|l| &l["error: ".len()..]);
    line.unwrap_or(stderr.trim()).to_string()
}

/// One run to start in a child process.
pub struct ChildRun<'a> {
    /// The tailhook binary.
    pub exe: &'a Path,
    /// Pass `--isolate` on (every unit in its own process too).
    pub isolate_units: bool,
    /// The sweep file.
    pub file: &'a Path,
    /// The run's folder.
    pub dir: &'a Path,
    /// Wall time before the run is stopped.
    pub timeout: Option<Duration>,
    /// Echo the units' debug log.
    pub verbose: bool,
}

/// Runs run `row.index` of the sweep as `job` says; fills `row` from the
/// child's summary and how it ended. `fill` copies a summary's metrics into
/// the row.
pub fn run_in_child(job: &ChildRun, row: &mut Row, fill: impl Fn(&mut Row, &Value)) {
    let ChildRun { exe, isolate_units, file, dir, timeout, verbose } = *job;
    let mut cmd = Command::new(exe);
    cmd.arg(if verbose { "--verbose" } else { "--quiet" })
        .arg("sweep-run")
        .arg(file)
        .arg(row.index.to_string())
        .arg("--out")
        .arg(dir);
    if isolate_units {
        cmd.arg("--isolate");
    }
    // A group of its own: a Ctrl-C at the terminal reaches the sweep only,
    // which passes it on once (a second SIGINT would end the run at once,
    // without its summary).
    use std::os::unix::process::CommandExt;
    cmd.process_group(0);
    let spawned = cmd.stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::piped()).spawn();
    let mut child = match spawned {
        Ok(c) => c,
        Err(e) => {
            row.status = "error";
            row.message = format!("cannot start {}: {e}", exe.display());
            return;
        }
    };
    let mut stderr_pipe = child.stderr.take().expect("stderr is piped");
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        let _ = stderr_pipe.read_to_string(&mut text);
        text
    });
    let end = supervise(&mut child, timeout);
    let stderr = reader.join().unwrap_or_default();
    let summary = read_summary(dir).filter(|s| s["status"] != "running");
    if let Some(s) = &summary {
        fill(row, s);
    }
    match end {
        Err(e) => {
            row.status = "error";
            row.message = format!("cannot wait for the run's process: {e}");
        }
        Ok(End::TimedOut) => {
            row.status = "timeout";
            let t = timeout.map_or(0.0, |t| t.as_secs_f64());
            row.message = match &summary {
                Some(s) => {
                    format!("ran past timeout_s = {t} s of wall time: stopped at t = {} s", s["simulated_time_s"])
                }
                None => format!("ran past timeout_s = {t} s of wall time and was killed inside a unit"),
            };
        }
        Ok(End::Signalled(signal)) => {
            row.status = "crashed";
            row.message = format!(
                "the run's process died of {} ({})",
                tailhook_interfaces::import::remote::signal_name(signal),
                if summary.is_some() { "after writing its summary" } else { "its summary says it was running" }
            );
        }
        Ok(End::Exited(code)) => match (&summary, code) {
            (Some(s), _) => match s["status"].as_str() {
                Some("completed") => {}
                Some("interrupted") => {
                    row.status = "interrupted";
                    row.message = format!(
                        "interrupted by {} at t = {} s",
                        s["interrupted"]["signal"].as_str().unwrap_or("a signal"),
                        s["simulated_time_s"]
                    );
                }
                _ => {
                    row.status = "failed";
                    row.message = s["failure"]
                        .as_object()
                        .map(|f| {
                            format!(
                                "unit `{}` failed at t = {} s: {}",
                                f["unit"].as_str().unwrap_or("?"),
                                f["time"],
                                f["message"].as_str().unwrap_or("")
                            )
                        })
                        .or_else(|| s["recording_failure"].as_str().map(String::from))
                        .unwrap_or_else(|| error_text(&stderr));
                }
            },
            (None, 0) => {
                row.status = "error";
                row.message = "the run ended without a summary".into();
            }
            (None, _) => {
                row.status = "error";
                row.message = error_text(&stderr);
            }
        },
    }
}
