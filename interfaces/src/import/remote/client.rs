//! The master's side of a unit in its own process: each FMI call is a
//! request to the host and a wait, at most the watchdog's timeout, for its
//! reply. A host that dies or hangs is found out here and described.

use super::Isolation;
use super::protocol::{self, Reply, Request, WireLog};
use crate::fmi2::{CO_SIMULATION_FUNCTIONS, fmi2Status};
use crate::import::instance::HOST_CATEGORY;
use crate::import::{FmiError, LogRecord, Verbosity};
use std::io::{BufReader, BufWriter};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout, Command, ExitStatus, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long a host that is asked to close may take to exit before it is killed [s].
const EXIT_GRACE_S: f64 = 5.0;

/// The pipe pair to one host process and what is known of its fate.
struct Link {
    child: Child,
    to_host: BufWriter<ChildStdin>,
    from_host: BufReader<ChildStdout>,
    timeout: Option<Duration>,
    /// Why the host can no longer answer, once it cannot.
    gone: Option<String>,
    /// Setters sent without waiting for their replies (in order): a round
    /// trip saved per input; a failure among them is reported by the next
    /// call that waits, and the host, in its error state, refuses what follows.
    unanswered: Vec<&'static str>,
    /// The unpacked .fmu the host loads from, kept until the host has exited.
    _unpacked: Option<Arc<tempfile::TempDir>>,
}

/// A unit instance served by a `tailhook-unit-host` process.
pub(crate) struct RemoteInstance {
    link: Arc<Mutex<Link>>,
}

/// A state the host keeps for the master, by number; freed on drop.
pub(crate) struct RemoteState {
    link: Arc<Mutex<Link>>,
    id: u64,
}

fn records(log: Vec<WireLog>) -> Vec<LogRecord> {
    log.into_iter()
        .map(|r| LogRecord { status: fmi2Status::from_raw(r.status), category: r.category, message: r.message })
        .collect()
}

fn host_failure(function: &'static str, message: String) -> FmiError {
    FmiError::ours(function, fmi2Status::fmi2Fatal, HOST_CATEGORY, message)
}

/// The name of a signal a process died of, with what it usually means.
pub fn signal_name(signal: i32) -> String {
    let name = match signal {
        libc::SIGSEGV => "SIGSEGV (segmentation fault)",
        libc::SIGABRT => "SIGABRT (abort)",
        libc::SIGBUS => "SIGBUS (bus error)",
        libc::SIGFPE => "SIGFPE (arithmetic exception)",
        libc::SIGILL => "SIGILL (illegal instruction)",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT",
        _ => return format!("signal {signal}"),
    };
    name.into()
}

fn describe_exit(status: ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(code), _) => format!("exited with status {code}"),
        (None, Some(signal)) => format!("died of {}", signal_name(signal)),
        _ => format!("ended ({status})"),
    }
}

impl Link {
    /// Whether the host's answer starts arriving within the timeout (at
    /// once if part of it is already buffered).
    fn answer_arrives(&mut self) -> std::io::Result<bool> {
        use std::os::fd::AsRawFd;
        let Some(timeout) = self.timeout else { return Ok(true) };
        if !self.from_host.buffer().is_empty() {
            return Ok(true);
        }
        let deadline = Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            let ms = i32::try_from(left.as_millis()).unwrap_or(i32::MAX);
            let mut fd = libc::pollfd { fd: self.from_host.get_ref().as_raw_fd(), events: libc::POLLIN, revents: 0 };
            // SAFETY: poll(2) on one descriptor we own, for at most `ms`.
            let ready = unsafe { libc::poll(&mut fd, 1, ms) };
            if ready > 0 {
                return Ok(true);
            }
            if ready == 0 {
                return Ok(false);
            }
            let e = std::io::Error::last_os_error();
            if e.kind() != std::io::ErrorKind::Interrupted {
                return Err(e);
            }
        }
    }

    /// Waits for the reply to the request just sent.
    fn reply(&mut self, function: &'static str) -> Result<Reply, FmiError> {
        match self.answer_arrives() {
            Ok(true) => {}
            Ok(false) => {
                let _ = self.child.kill();
                let _ = self.child.wait();
                let t = self.timeout.map_or(0.0, |t| t.as_secs_f64());
                let why = format!(
                    "the unit did not answer {function} within {t} s (its timeout_s); its process (pid {}) was killed",
                    self.child.id()
                );
                self.gone = Some(why.clone());
                return Err(host_failure(function, why));
            }
            Err(_) => return Err(self.died(function)),
        }
        match protocol::receive::<Reply>(&mut self.from_host) {
            Ok(Some(Reply::Failed { function: f, status, log })) => Err(FmiError {
                function: CO_SIMULATION_FUNCTIONS.iter().find(|n| **n == f).copied().unwrap_or(function),
                status: fmi2Status::from_raw(status),
                log: records(log),
            }),
            Ok(Some(reply)) => Ok(reply),
            Ok(None) | Err(_) => Err(self.died(function)),
        }
    }

    /// The host's pipe closed: says how its process ended.
    fn died(&mut self, function: &'static str) -> FmiError {
        let start = Instant::now();
        let status = loop {
            match self.child.try_wait() {
                Ok(Some(status)) => break Some(status),
                Ok(None) if start.elapsed() < Duration::from_secs_f64(EXIT_GRACE_S) => {
                    std::thread::sleep(Duration::from_millis(5))
                }
                _ => {
                    let _ = self.child.kill();
                    break self.child.wait().ok();
                }
            }
        };
        let how = status.map_or_else(|| "closed its pipe".to_string(), describe_exit);
        let why = format!("the unit's process (pid {}) {how} during {function}", self.child.id());
        self.gone = Some(why.clone());
        host_failure(function, why)
    }

    fn call(&mut self, function: &'static str, request: &Request) -> Result<Reply, FmiError> {
        if let Some(why) = &self.gone {
            return Err(host_failure(function, why.clone()));
        }
        if protocol::send(&mut self.to_host, request).is_err() {
            return Err(self.died(function));
        }
        let mut first_failure = None;
        for earlier in std::mem::take(&mut self.unanswered) {
            match self.reply(earlier) {
                Ok(Reply::Done) => {}
                Ok(other) => return Err(unexpected(earlier, other)),
                Err(e) if self.gone.is_some() => return Err(e),
                Err(e) => first_failure = first_failure.or(Some(e)),
            }
        }
        let reply = self.reply(function);
        match first_failure {
            Some(e) => Err(e),
            None => reply,
        }
    }

    /// Sends a setter without waiting for its reply (see `unanswered`).
    fn post(&mut self, function: &'static str, request: &Request) -> Result<(), FmiError> {
        if let Some(why) = &self.gone {
            return Err(host_failure(function, why.clone()));
        }
        if protocol::queue(&mut self.to_host, request).is_err() {
            return Err(self.died(function));
        }
        self.unanswered.push(function);
        Ok(())
    }
}

impl Drop for Link {
    fn drop(&mut self) {
        if self.gone.is_none() {
            let grace = Some(
                self.timeout
                    .map_or(Duration::from_secs_f64(EXIT_GRACE_S), |t| t.min(Duration::from_secs_f64(EXIT_GRACE_S))),
            );
            self.timeout = grace;
            let _ = self.call("fmi2FreeInstance", &Request::Close);
        }
        let start = Instant::now();
        while matches!(self.child.try_wait(), Ok(None)) {
            if start.elapsed() > Duration::from_secs_f64(EXIT_GRACE_S) {
                let _ = self.child.kill();
                let _ = self.child.wait();
                break;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }
}

fn unexpected(function: &'static str, reply: Reply) -> FmiError {
    FmiError::ours(
        function,
        fmi2Status::fmi2Fatal,
        HOST_CATEGORY,
        format!("the unit host answered {function} with {reply:?}, which is not its reply"),
    )
}

impl RemoteInstance {
    /// Starts a host for the library and instantiates the unit in it.
    pub fn start(
        isolation: &Isolation,
        library: &Path,
        resource_location: &str,
        name: &str,
        guid: &str,
        verbosity: Verbosity,
        unpacked: Option<Arc<tempfile::TempDir>>,
    ) -> Result<Self, FmiError> {
        let verbosity = match verbosity {
            Verbosity::Quiet => "quiet",
            Verbosity::Warnings => "warnings",
            Verbosity::Debug => "debug",
        };
        // A process group of its own: a Ctrl-C at the terminal reaches the
        // master, which stops at its macro step and closes the host, and
        // not the host, whose death would turn the interrupt into a failure.
        use std::os::unix::process::CommandExt;
        let mut child = Command::new(&isolation.host)
            .process_group(0)
            .arg(library)
            .arg(resource_location)
            .arg(name)
            .arg(guid)
            .arg(verbosity)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| {
                host_failure("fmi2Instantiate", format!("cannot start the unit host {}: {e}", isolation.host.display()))
            })?;
        let to_host = BufWriter::new(child.stdin.take().expect("stdin is piped"));
        let from_host = BufReader::new(child.stdout.take().expect("stdout is piped"));
        let mut link = Link {
            child,
            to_host,
            from_host,
            timeout: isolation.timeout,
            gone: None,
            unanswered: Vec::new(),
            _unpacked: unpacked,
        };
        // The host's first frame answers fmi2Instantiate.
        match link.reply("fmi2Instantiate")? {
            Reply::Done => Ok(Self { link: Arc::new(Mutex::new(link)) }),
            other => Err(unexpected("fmi2Instantiate", other)),
        }
    }

    fn call(&self, function: &'static str, request: Request) -> Result<Reply, FmiError> {
        let mut link = self.link.lock().unwrap_or_else(|p| p.into_inner());
        link.call(function, &request)
    }

    fn post(&self, function: &'static str, request: Request) -> Result<(), FmiError> {
        let mut link = self.link.lock().unwrap_or_else(|p| p.into_inner());
        link.post(function, &request)
    }

    fn done(&self, function: &'static str, request: Request) -> Result<(), FmiError> {
        match self.call(function, request)? {
            Reply::Done => Ok(()),
            other => Err(unexpected(function, other)),
        }
    }

    pub fn log(&self) -> Vec<LogRecord> {
        match self.call("fmi2GetStatus", Request::Log) {
            Ok(Reply::Log(log)) => records(log),
            Ok(_) => Vec::new(),
            Err(e) => e.log,
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        self.done("fmi2SetupExperiment", Request::SetupExperiment { tolerance, start, stop })
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.done("fmi2EnterInitializationMode", Request::EnterInitializationMode)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.done("fmi2ExitInitializationMode", Request::ExitInitializationMode)
    }

    pub fn reset(&mut self) -> Result<(), FmiError> {
        self.done("fmi2Reset", Request::Reset)
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.post("fmi2SetReal", Request::SetReal { vr: vr.to_vec(), values: values.to_vec() })
    }

    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        match self.call("fmi2GetReal", Request::GetReal { vr: vr.to_vec() })? {
            Reply::Reals(x) if x.len() == values.len() => {
                values.copy_from_slice(&x);
                Ok(())
            }
            other => Err(unexpected("fmi2GetReal", other)),
        }
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.post("fmi2SetInteger", Request::SetInteger { vr: vr.to_vec(), values: values.to_vec() })
    }

    pub fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Result<(), FmiError> {
        match self.call("fmi2GetInteger", Request::GetInteger { vr: vr.to_vec() })? {
            Reply::Integers(x) if x.len() == values.len() => {
                values.copy_from_slice(&x);
                Ok(())
            }
            other => Err(unexpected("fmi2GetInteger", other)),
        }
    }

    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.post("fmi2SetBoolean", Request::SetBoolean { vr: vr.to_vec(), values: values.to_vec() })
    }

    pub fn get_boolean(&mut self, vr: &[u32]) -> Result<Vec<bool>, FmiError> {
        match self.call("fmi2GetBoolean", Request::GetBoolean { vr: vr.to_vec() })? {
            Reply::Booleans(x) => Ok(x),
            other => Err(unexpected("fmi2GetBoolean", other)),
        }
    }

    pub fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<(), FmiError> {
        let values = values.iter().map(|s| s.to_string()).collect();
        self.post("fmi2SetString", Request::SetString { vr: vr.to_vec(), values })
    }

    pub fn get_string(&mut self, vr: &[u32]) -> Result<Vec<String>, FmiError> {
        match self.call("fmi2GetString", Request::GetString { vr: vr.to_vec() })? {
            Reply::Strings(x) => Ok(x),
            other => Err(unexpected("fmi2GetString", other)),
        }
    }

    pub fn set_real_input_derivatives(&mut self, vr: &[u32], order: &[i32], values: &[f64]) -> Result<(), FmiError> {
        let request =
            Request::SetRealInputDerivatives { vr: vr.to_vec(), order: order.to_vec(), values: values.to_vec() };
        self.post("fmi2SetRealInputDerivatives", request)
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        values: &mut [f64],
    ) -> Result<(), FmiError> {
        let request = Request::GetRealOutputDerivatives { vr: vr.to_vec(), order: order.to_vec() };
        match self.call("fmi2GetRealOutputDerivatives", request)? {
            Reply::Reals(x) if x.len() == values.len() => {
                values.copy_from_slice(&x);
                Ok(())
            }
            other => Err(unexpected("fmi2GetRealOutputDerivatives", other)),
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64, no_set_state_prior: bool) -> Result<(), FmiError> {
        self.done("fmi2DoStep", Request::DoStep { t, h, no_set_state_prior })
    }

    pub fn get_state(&mut self) -> Result<RemoteState, FmiError> {
        match self.call("fmi2GetFMUstate", Request::GetState)? {
            Reply::State(id) => Ok(RemoteState { link: self.link.clone(), id }),
            other => Err(unexpected("fmi2GetFMUstate", other)),
        }
    }

    fn owns(&self, state: &RemoteState, function: &'static str) -> Result<(), FmiError> {
        if Arc::ptr_eq(&self.link, &state.link) {
            Ok(())
        } else {
            Err(FmiError::ours(
                function,
                fmi2Status::fmi2Error,
                "tailhook",
                "the state belongs to another instance; serialize it to move it".into(),
            ))
        }
    }

    pub fn update_state(&mut self, state: &mut RemoteState) -> Result<(), FmiError> {
        self.owns(state, "fmi2GetFMUstate")?;
        self.done("fmi2GetFMUstate", Request::UpdateState { id: state.id })
    }

    pub fn set_state(&mut self, state: &RemoteState) -> Result<(), FmiError> {
        self.owns(state, "fmi2SetFMUstate")?;
        self.done("fmi2SetFMUstate", Request::SetState { id: state.id })
    }

    pub fn serialize_state(&mut self, state: &RemoteState) -> Result<Vec<u8>, FmiError> {
        self.owns(state, "fmi2SerializeFMUstate")?;
        match self.call("fmi2SerializeFMUstate", Request::SerializeState { id: state.id })? {
            Reply::Bytes(b) => Ok(b),
            other => Err(unexpected("fmi2SerializeFMUstate", other)),
        }
    }

    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<RemoteState, FmiError> {
        match self.call("fmi2DeSerializeFMUstate", Request::DeserializeState { bytes: bytes.to_vec() })? {
            Reply::State(id) => Ok(RemoteState { link: self.link.clone(), id }),
            other => Err(unexpected("fmi2DeSerializeFMUstate", other)),
        }
    }

    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        match self.call("fmi2GetRealStatus", Request::LastSuccessfulTime)? {
            Reply::Real(t) => Ok(t),
            other => Err(unexpected("fmi2GetRealStatus", other)),
        }
    }

    pub fn terminated(&mut self) -> Result<bool, FmiError> {
        match self.call("fmi2GetBooleanStatus", Request::Terminated)? {
            Reply::Boolean(b) => Ok(b),
            other => Err(unexpected("fmi2GetBooleanStatus", other)),
        }
    }

    pub fn do_step_status(&mut self) -> Result<fmi2Status, FmiError> {
        match self.call("fmi2GetStatus", Request::DoStepStatus)? {
            Reply::Status(s) => Ok(fmi2Status::from_raw(s)),
            other => Err(unexpected("fmi2GetStatus", other)),
        }
    }

    pub fn pending_status(&mut self) -> Result<Option<String>, FmiError> {
        match self.call("fmi2GetStringStatus", Request::PendingStatus)? {
            Reply::Text(t) => Ok(t),
            other => Err(unexpected("fmi2GetStringStatus", other)),
        }
    }

    pub fn cancel_step(&mut self) -> Result<(), FmiError> {
        self.done("fmi2CancelStep", Request::CancelStep)
    }

    pub fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        self.done("fmi2SetDebugLogging", Request::SetDebugLogging { on })
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, FmiError> {
        let request = Request::DirectionalDerivative {
            unknowns: unknowns.to_vec(),
            knowns: knowns.to_vec(),
            seed: seed.to_vec(),
        };
        match self.call("fmi2GetDirectionalDerivative", request)? {
            Reply::Reals(x) => Ok(x),
            other => Err(unexpected("fmi2GetDirectionalDerivative", other)),
        }
    }
}

impl Drop for RemoteState {
    fn drop(&mut self) {
        let mut link = self.link.lock().unwrap_or_else(|p| p.into_inner());
        if link.gone.is_none() {
            let _ = link.call("fmi2FreeFMUstate", &Request::FreeState { id: self.id });
        }
    }
}
