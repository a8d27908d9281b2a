//! What the master and a unit host say to each other over the host's
//! standard input and output: one frame per call, a little-endian u32 length
//! and a postcard body, one reply per request, in order.

use serde::{Deserialize, Serialize};
use std::io::{self, Read, Write};

/// Largest frame either side accepts [bytes]: a serialized FMU state of a
/// cable unit is a few hundred kB; anything near this is a corrupt length.
const MAX_FRAME: usize = 1 << 30;

/// One FMI call (or host housekeeping) the master asks of the host.
#[derive(Debug, Serialize, Deserialize)]
pub enum Request {
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Reset,
    SetReal {
        vr: Vec<u32>,
        values: Vec<f64>,
    },
    GetReal {
        vr: Vec<u32>,
    },
    SetInteger {
        vr: Vec<u32>,
        values: Vec<i32>,
    },
    GetInteger {
        vr: Vec<u32>,
    },
    SetBoolean {
        vr: Vec<u32>,
        values: Vec<bool>,
    },
    GetBoolean {
        vr: Vec<u32>,
    },
    SetString {
        vr: Vec<u32>,
        values: Vec<String>,
    },
    GetString {
        vr: Vec<u32>,
    },
    SetRealInputDerivatives {
        vr: Vec<u32>,
        order: Vec<i32>,
        values: Vec<f64>,
    },
    GetRealOutputDerivatives {
        vr: Vec<u32>,
        order: Vec<i32>,
    },
    DoStep {
        t: f64,
        h: f64,
        no_set_state_prior: bool,
    },
    /// fmi2GetFMUstate into a new state the host keeps under the returned id.
    GetState,
    UpdateState {
        id: u64,
    },
    SetState {
        id: u64,
    },
    FreeState {
        id: u64,
    },
    SerializeState {
        id: u64,
    },
    DeserializeState {
        bytes: Vec<u8>,
    },
    LastSuccessfulTime,
    Terminated,
    DoStepStatus,
    PendingStatus,
    CancelStep,
    SetDebugLogging {
        on: bool,
    },
    DirectionalDerivative {
        unknowns: Vec<u32>,
        knowns: Vec<u32>,
        seed: Vec<f64>,
    },
    /// The unit's log so far.
    Log,
    /// Terminate (when the state machine allows) and free the instance, then exit.
    Close,
}

/// One logged message, as sent.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WireLog {
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// The host's answer to one request.
#[derive(Debug, Serialize, Deserialize)]
pub enum Reply {
    Done,
    Reals(Vec<f64>),
    Integers(Vec<i32>),
    Booleans(Vec<bool>),
    Strings(Vec<String>),
    State(u64),
    Bytes(Vec<u8>),
    Real(f64),
    Boolean(bool),
    Status(i32),
    Text(Option<String>),
    Log(Vec<WireLog>),
    /// The call failed (or was refused): the FMI function, its status and
    /// what the unit logged.
    Failed {
        function: String,
        status: i32,
        log: Vec<WireLog>,
    },
}

/// Writes one frame and flushes it.
pub fn send<T: Serialize>(out: &mut impl Write, message: &T) -> io::Result<()> {
    queue(out, message)?;
    out.flush()
}

/// Writes one frame into `out`'s buffer, to go with the next flush.
pub fn queue<T: Serialize>(out: &mut impl Write, message: &T) -> io::Result<()> {
    let body = postcard::to_stdvec(message).map_err(io::Error::other)?;
    let len = u32::try_from(body.len()).map_err(|_| io::Error::other("frame larger than 4 GiB"))?;
    out.write_all(&len.to_le_bytes())?;
    out.write_all(&body)
}

/// Reads one frame; `Ok(None)` at a clean end of the stream.
pub fn receive<T: for<'de> Deserialize<'de>>(input: &mut impl Read) -> io::Result<Option<T>> {
    let mut len = [0u8; 4];
    match input.read_exact(&mut len) {
        Ok(()) => {}
        Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => return Ok(None),
        Err(e) => return Err(e),
    }
    let len = u32::from_le_bytes(len) as usize;
    if len > MAX_FRAME {
        return Err(io::Error::other(format!("a frame of {len} bytes (at most {MAX_FRAME})")));
    }
    let mut body = vec![0u8; len];
    input.read_exact(&mut body)?;
    postcard::from_bytes(&body).map(Some).map_err(io::Error::other)
}
