//! An FMU instance loaded into this process: safe calls with status checks.
//!
//! Call order is the standard's (see [`super::Instance`]); fmi2Terminate and
//! fmi2FreeInstance happen on drop, after the last [`LocalState`] of it is gone.

use super::FmiError;
use super::api::Api;
use super::discipline::Discipline;
use super::logger::{LogBook, LogEnv, LogRecord, Verbosity, logger_callback};
use crate::fmi2::*;
use std::ffi::{CStr, CString, c_int};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// Owns the fmi2Component; freed when the instance and all its states are gone.
struct Handle {
    api: Arc<Api>,
    component: fmi2Component,
    initialized: AtomicBool,
    discipline: Discipline,
    // The unit may keep these pointers for its lifetime: they live as long as it does.
    _callbacks: Box<fmi2CallbackFunctions>,
    _env: Box<LogEnv>,
    book: Box<LogBook>,
    _unpacked: Option<Arc<tempfile::TempDir>>,
}

// SAFETY: an FMI instance may be used from any thread as long as calls on it do
// not overlap; `Instance` is `Send` but not `Sync`, and `Handle` is only touched
// through it (or, for freeing a state, with no other call running).
unsafe impl Send for Handle {}
unsafe impl Sync for Handle {}

impl Drop for Handle {
    fn drop(&mut self) {
        // After fmi2Fatal nothing may be called, not even fmi2FreeInstance:
        // the instance is leaked on purpose. After fmi2Error only freeing is.
        if self.api.fatal.load(Ordering::Acquire) {
            return;
        }
        unsafe {
            if self.initialized.load(Ordering::Relaxed) && self.discipline.may_terminate(&self.api.fatal) {
                (self.api.terminate)(self.component);
            }
            (self.api.free_instance)(self.component);
        }
    }
}

/// One instance of an FMU.
pub(crate) struct LocalInstance {
    handle: Arc<Handle>,
    _not_sync: std::marker::PhantomData<std::cell::Cell<()>>,
}

/// A saved state (fmi2GetFMUstate) of one instance; freed on drop.
pub(crate) struct LocalState {
    handle: Arc<Handle>,
    ptr: fmi2FMUstate,
    _not_sync: std::marker::PhantomData<std::cell::Cell<()>>,
}

// SAFETY: a state may move to another thread with its instance (a master's
// algorithm owns both). Dropping it calls fmi2FreeFMUstate on the instance, so
// it must not be dropped while another thread is inside a call on that
// instance; the master keeps states and their instances together.
unsafe impl Send for LocalState {}

impl Drop for LocalState {
    fn drop(&mut self) {
        if self.handle.api.fatal.load(Ordering::Acquire) {
            return;
        }
        unsafe {
            (self.handle.api.free_fmu_state)(self.handle.component, &mut self.ptr);
        }
    }
}

impl LocalInstance {
    pub(crate) fn new(
        api: Arc<Api>,
        name: &str,
        guid: &str,
        resource_location: &str,
        verbosity: Verbosity,
        unpacked: Option<Arc<tempfile::TempDir>>,
    ) -> Result<Self, FmiError> {
        let book = Box::new(LogBook { verbosity, records: Mutex::new(Vec::new()) });
        let env = Box::new(LogEnv::new(&*book));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger_callback(),
            allocate_memory: Some(calloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: &*env as *const LogEnv as *mut _,
        });
        let c_name = CString::new(name).unwrap_or_default();
        let c_guid = CString::new(guid).unwrap_or_default();
        let c_res = CString::new(resource_location).unwrap_or_default();
        let debug = if verbosity == Verbosity::Debug { FMI2_TRUE } else { FMI2_FALSE };
        let component = unsafe {
            (api.instantiate)(
                c_name.as_ptr(),
                fmi2Type::fmi2CoSimulation as c_int,
                c_guid.as_ptr(),
                c_res.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                debug,
            )
        };
        if component.is_null() {
            let log = book.records.lock().map(|r| r.clone()).unwrap_or_default();
            return Err(FmiError { function: "fmi2Instantiate", status: fmi2Status::fmi2Error, log });
        }
        Ok(Self {
            handle: Arc::new(Handle {
                api,
                component,
                initialized: AtomicBool::new(false),
                discipline: Discipline::default(),
                _callbacks: callbacks,
                _env: env,
                book,
                _unpacked: unpacked,
            }),
            _not_sync: std::marker::PhantomData,
        })
    }

    fn api(&self) -> &Api {
        &self.handle.api
    }

    fn c(&self) -> fmi2Component {
        self.handle.component
    }

    /// Everything the unit logged so far (the most recent messages).
    pub fn log(&self) -> Vec<LogRecord> {
        self.handle.book.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// Refuses a call the FMI 2.0 state machine no longer allows (see
    /// [`Discipline`]), without calling the unit.
    fn admit(&self, function: &'static str) -> Result<(), FmiError> {
        self.handle.discipline.admit(&self.handle.api.fatal, function).map_err(|refusal| FmiError {
            function,
            status: fmi2Status::fmi2Error,
            log: vec![LogRecord {
                status: fmi2Status::fmi2Error,
                category: "tailhook".into(),
                message: refusal.message(function),
            }],
        })
    }

    fn check(&self, function: &'static str, raw: c_int) -> Result<fmi2Status, FmiError> {
        let status = fmi2Status::from_raw(raw);
        self.handle.discipline.after(&self.handle.api.fatal, function, status);
        if status <= fmi2Status::fmi2Warning {
            Ok(status)
        } else {
            let log = self.handle.book.records.lock().map(|mut r| std::mem::take(&mut *r)).unwrap_or_default();
            Err(FmiError { function, status, log })
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        self.admit("fmi2SetupExperiment")?;
        let raw = unsafe {
            (self.api().setup_experiment)(
                self.c(),
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", raw).map(drop)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.admit("fmi2EnterInitializationMode")?;
        let raw = unsafe { (self.api().enter_initialization_mode)(self.c()) };
        self.check("fmi2EnterInitializationMode", raw).map(drop)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.admit("fmi2ExitInitializationMode")?;
        let raw = unsafe { (self.api().exit_initialization_mode)(self.c()) };
        self.check("fmi2ExitInitializationMode", raw)?;
        self.handle.initialized.store(true, Ordering::Relaxed);
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), FmiError> {
        self.admit("fmi2Reset")?;
        let raw = unsafe { (self.api().reset)(self.c()) };
        self.handle.initialized.store(false, Ordering::Relaxed);
        self.check("fmi2Reset", raw).map(drop)
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.admit("fmi2SetReal")?;
        assert_eq!(vr.len(), values.len(), "set_real: one value per reference");
        let raw = unsafe { (self.api().set_real)(self.c(), vr.as_ptr(), vr.len(), values.as_ptr()) };
        self.check("fmi2SetReal", raw).map(drop)
    }

    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        self.admit("fmi2GetReal")?;
        assert_eq!(vr.len(), values.len(), "get_real: one value per reference");
        let raw = unsafe { (self.api().get_real)(self.c(), vr.as_ptr(), vr.len(), values.as_mut_ptr()) };
        self.check("fmi2GetReal", raw).map(drop)
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.admit("fmi2SetInteger")?;
        assert_eq!(vr.len(), values.len());
        let raw = unsafe { (self.api().set_integer)(self.c(), vr.as_ptr(), vr.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", raw).map(drop)
    }

    pub fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Result<(), FmiError> {
        self.admit("fmi2GetInteger")?;
        assert_eq!(vr.len(), values.len());
        let raw = unsafe { (self.api().get_integer)(self.c(), vr.as_ptr(), vr.len(), values.as_mut_ptr()) };
        self.check("fmi2GetInteger", raw).map(drop)
    }

    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.admit("fmi2SetBoolean")?;
        assert_eq!(vr.len(), values.len());
        let raw_values: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let raw = unsafe { (self.api().set_boolean)(self.c(), vr.as_ptr(), vr.len(), raw_values.as_ptr()) };
        self.check("fmi2SetBoolean", raw).map(drop)
    }

    pub fn get_boolean(&mut self, vr: &[u32]) -> Result<Vec<bool>, FmiError> {
        self.admit("fmi2GetBoolean")?;
        let mut raw_values = vec![0; vr.len()];
        let raw = unsafe { (self.api().get_boolean)(self.c(), vr.as_ptr(), vr.len(), raw_values.as_mut_ptr()) };
        self.check("fmi2GetBoolean", raw)?;
        Ok(raw_values.into_iter().map(|b| b != FMI2_FALSE).collect())
    }

    pub fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<(), FmiError> {
        self.admit("fmi2SetString")?;
        assert_eq!(vr.len(), values.len());
        let owned: Vec<CString> = values.iter().map(|s| CString::new(*s).unwrap_or_default()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        let raw = unsafe { (self.api().set_string)(self.c(), vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        self.check("fmi2SetString", raw).map(drop)
    }

    pub fn get_string(&mut self, vr: &[u32]) -> Result<Vec<String>, FmiError> {
        self.admit("fmi2GetString")?;
        let mut ptrs: Vec<fmi2String> = vec![std::ptr::null(); vr.len()];
        let raw = unsafe { (self.api().get_string)(self.c(), vr.as_ptr(), vr.len(), ptrs.as_mut_ptr()) };
        self.check("fmi2GetString", raw)?;
        Ok(ptrs
            .into_iter()
            .map(
                |p| {
                    if p.is_null() {
                        String::new()
                    } else {
                        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                    }
                },
            )
            .collect())
    }

    /// Sets input derivatives: `order[i]`-th time derivative of input `vr[i]`.
    pub fn set_real_input_derivatives(&mut self, vr: &[u32], order: &[i32], values: &[f64]) -> Result<(), FmiError> {
        self.admit("fmi2SetRealInputDerivatives")?;
        assert!(vr.len() == order.len() && vr.len() == values.len());
        let raw = unsafe {
            (self.api().set_real_input_derivatives)(self.c(), vr.as_ptr(), vr.len(), order.as_ptr(), values.as_ptr())
        };
        self.check("fmi2SetRealInputDerivatives", raw).map(drop)
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        values: &mut [f64],
    ) -> Result<(), FmiError> {
        self.admit("fmi2GetRealOutputDerivatives")?;
        assert!(vr.len() == order.len() && vr.len() == values.len());
        let raw = unsafe {
            (self.api().get_real_output_derivatives)(
                self.c(),
                vr.as_ptr(),
                vr.len(),
                order.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetRealOutputDerivatives", raw).map(drop)
    }

    /// fmi2DoStep from `t` over `h`. `fmi2Discard` is an error too: the master decides.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_state_prior: bool) -> Result<(), FmiError> {
        self.admit("fmi2DoStep")?;
        let raw = unsafe { (self.api().do_step)(self.c(), t, h, no_set_state_prior as fmi2Boolean) };
        self.check("fmi2DoStep", raw).map(drop)
    }

    /// fmi2GetFMUstate.
    pub fn get_state(&mut self) -> Result<LocalState, FmiError> {
        self.admit("fmi2GetFMUstate")?;
        let mut ptr: fmi2FMUstate = std::ptr::null_mut();
        let raw = unsafe { (self.api().get_fmu_state)(self.c(), &mut ptr) };
        self.check("fmi2GetFMUstate", raw)?;
        Ok(LocalState { handle: self.handle.clone(), ptr, _not_sync: std::marker::PhantomData })
    }

    /// fmi2GetFMUstate into an existing state (no allocation).
    pub fn update_state(&mut self, state: &mut LocalState) -> Result<(), FmiError> {
        self.admit("fmi2GetFMUstate")?;
        self.check_owner(state)?;
        let raw = unsafe { (self.api().get_fmu_state)(self.c(), &mut state.ptr) };
        self.check("fmi2GetFMUstate", raw).map(drop)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, state: &LocalState) -> Result<(), FmiError> {
        self.admit("fmi2SetFMUstate")?;
        self.check_owner(state)?;
        let raw = unsafe { (self.api().set_fmu_state)(self.c(), state.ptr) };
        self.check("fmi2SetFMUstate", raw).map(drop)
    }

    fn check_owner(&self, state: &LocalState) -> Result<(), FmiError> {
        if Arc::ptr_eq(&self.handle, &state.handle) {
            Ok(())
        } else {
            Err(FmiError {
                function: "fmi2SetFMUstate",
                status: fmi2Status::fmi2Error,
                log: vec![LogRecord {
                    status: fmi2Status::fmi2Error,
                    category: "tailhook".into(),
                    message: "the state belongs to another instance; serialize it to move it".into(),
                }],
            })
        }
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize_state(&mut self, state: &LocalState) -> Result<Vec<u8>, FmiError> {
        self.admit("fmi2SerializedFMUstateSize")?;
        self.check_owner(state)?;
        let mut size = 0usize;
        let raw = unsafe { (self.api().serialized_fmu_state_size)(self.c(), state.ptr, &mut size) };
        self.check("fmi2SerializedFMUstateSize", raw)?;
        let mut bytes = vec![0u8; size];
        let raw =
            unsafe { (self.api().serialize_fmu_state)(self.c(), state.ptr, bytes.as_mut_ptr() as *mut fmi2Byte, size) };
        self.check("fmi2SerializeFMUstate", raw)?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate: a state of this instance from bytes.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<LocalState, FmiError> {
        self.admit("fmi2DeSerializeFMUstate")?;
        let mut ptr: fmi2FMUstate = std::ptr::null_mut();
        let raw = unsafe {
            (self.api().de_serialize_fmu_state)(self.c(), bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut ptr)
        };
        self.check("fmi2DeSerializeFMUstate", raw)?;
        Ok(LocalState { handle: self.handle.clone(), ptr, _not_sync: std::marker::PhantomData })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        self.admit("fmi2GetRealStatus")?;
        let mut t = 0.0;
        let raw =
            unsafe { (self.api().get_real_status)(self.c(), fmi2StatusKind::fmi2LastSuccessfulTime as c_int, &mut t) };
        self.check("fmi2GetRealStatus", raw)?;
        Ok(t)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): whether the unit asked to end the run.
    pub fn terminated(&mut self) -> Result<bool, FmiError> {
        self.admit("fmi2GetBooleanStatus")?;
        let mut b: fmi2Boolean = FMI2_FALSE;
        let raw = unsafe { (self.api().get_boolean_status)(self.c(), fmi2StatusKind::fmi2Terminated as c_int, &mut b) };
        self.check("fmi2GetBooleanStatus", raw)?;
        Ok(b != FMI2_FALSE)
    }

    /// fmi2GetStatus(fmi2DoStepStatus): the status of an asynchronous step.
    pub fn do_step_status(&mut self) -> Result<fmi2Status, FmiError> {
        self.admit("fmi2GetStatus")?;
        let mut st: c_int = 0;
        let raw = unsafe { (self.api().get_status)(self.c(), fmi2StatusKind::fmi2DoStepStatus as c_int, &mut st) };
        self.check("fmi2GetStatus", raw)?;
        Ok(fmi2Status::from_raw(st))
    }

    /// fmi2GetStringStatus(fmi2PendingStatus): the description of a pending
    /// asynchronous step; `None` when the unit has none to give (fmi2Discard).
    pub fn pending_status(&mut self) -> Result<Option<String>, FmiError> {
        self.admit("fmi2GetStringStatus")?;
        let mut p: fmi2String = std::ptr::null();
        let raw =
            unsafe { (self.api().get_string_status)(self.c(), fmi2StatusKind::fmi2PendingStatus as c_int, &mut p) };
        if fmi2Status::from_raw(raw) == fmi2Status::fmi2Discard {
            return Ok(None);
        }
        self.check("fmi2GetStringStatus", raw)?;
        Ok((!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()))
    }

    /// fmi2CancelStep (an error for synchronous FMUs; exposed for completeness).
    pub fn cancel_step(&mut self) -> Result<(), FmiError> {
        self.admit("fmi2CancelStep")?;
        let raw = unsafe { (self.api().cancel_step)(self.c()) };
        self.check("fmi2CancelStep", raw).map(drop)
    }

    /// fmi2SetDebugLogging for all categories.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<(), FmiError> {
        self.admit("fmi2SetDebugLogging")?;
        let raw = unsafe { (self.api().set_debug_logging)(self.c(), on as fmi2Boolean, 0, std::ptr::null()) };
        self.check("fmi2SetDebugLogging", raw).map(drop)
    }

    /// fmi2GetDirectionalDerivative.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, FmiError> {
        self.admit("fmi2GetDirectionalDerivative")?;
        assert_eq!(knowns.len(), seed.len());
        let mut out = vec![0.0; unknowns.len()];
        let raw = unsafe {
            (self.api().get_directional_derivative)(
                self.c(),
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetDirectionalDerivative", raw)?;
        Ok(out)
    }
}

unsafe extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut std::ffi::c_void;
    fn free(obj: *mut std::ffi::c_void);
}
