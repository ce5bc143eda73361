//! One FMU instance: the FMI 2.0 Co-Simulation state machine, logging, and
//! the safe bodies of the exported functions. All of an instance's data lives
//! here (no global mutable state), so instances of any model can be stepped
//! from different threads at once.

use std::ffi::{CStr, CString};
use std::os::raw::c_char;

use super::erased::{ErasedModel, ModelEntry, SetPhase};
pub use super::state::State;
use super::types::*;
use crate::model::{Context, StateReader, StateWriter, StepOutcome};

/// Tag at the start of every live instance; cleared when it is freed.
pub const INSTANCE_MAGIC: u64 = 0x5748_4545_4c52_4f41; // "WHEELROA"
/// Tag at the start of every FMU state snapshot.
pub const SNAPSHOT_MAGIC: u64 = 0x5752_5354_4154_4531; // "WRSTATE1"
/// First bytes of a serialized FMU state, then the format version.
pub const SERIAL_MAGIC: &[u8; 16] = b"wheelroad-fmu-st";
pub const SERIAL_FORMAT: u64 = 1;

/// Bitmasks of the states in which each function may be called, from the
/// standard's Co-Simulation state table; checked in one place, [`Instance::enter`].
pub mod mask {
    use super::State::*;
    const fn m(states: &[super::State]) -> u32 {
        let mut r = 0;
        let mut i = 0;
        while i < states.len() {
            r |= states[i] as u32;
            i += 1;
        }
        r
    }
    pub const SET_DEBUG_LOGGING: u32 = m(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const FREE_INSTANCE: u32 =
        m(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error, Fatal]);
    pub const SETUP_EXPERIMENT: u32 = m(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u32 = m(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u32 = m(&[InitializationMode]);
    pub const TERMINATE: u32 = m(&[StepComplete, StepFailed]);
    pub const RESET: u32 =
        m(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const GET: u32 = m(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const SET: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    pub const FMU_STATE: u32 =
        m(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const GET_DIRECTIONAL_DERIVATIVE: u32 =
        m(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const SET_REAL_INPUT_DERIVATIVES: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: u32 = m(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const DO_STEP: u32 = m(&[StepComplete]);
    pub const CANCEL_STEP: u32 = m(&[StepInProgress]);
    pub const GET_STATUS: u32 = m(&[StepComplete, StepInProgress, StepFailed, Terminated]);
}

/// Log categories declared in modelDescription.xml (same order).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Errors: always logged"),
    ("logStatusFatal", "Fatal errors: always logged"),
    ("logStatusWarning", "Warnings"),
    ("logStatusDiscard", "Discarded steps and why"),
    ("logCalls", "Every call of an fmi2 function"),
    ("logEvents", "Model events (contact changes, solver information)"),
];
const CAT_ERROR: usize = 0;
const CAT_FATAL: usize = 1;
const CAT_WARNING: usize = 2;
const CAT_DISCARD: usize = 3;
pub const CAT_CALLS: usize = 4;
pub const CAT_EVENTS: usize = 5;

/// An error of an exported function: status and message (logged by the
/// shim). Boxed, so that `Res` is one word and the success path of every
/// call moves no message around.
pub struct Fail(Box<(fmi2Status, String)>);

impl Fail {
    #[cold]
    pub fn new(status: fmi2Status, message: impl Into<String>) -> Fail {
        Fail(Box::new((status, message.into())))
    }
    #[cold]
    pub fn error(message: impl Into<String>) -> Fail {
        Fail::new(fmi2Error, message)
    }
    pub fn status(&self) -> fmi2Status {
        self.0 .0
    }
    pub fn message(&self) -> &str {
        &self.0 .1
    }
}

pub type Res<T = ()> = Result<T, Fail>;

/// A saved FMU state (what `fmi2FMUstate` points to).
#[repr(C)]
pub struct Snapshot {
    magic: u64,
    identifier: &'static str,
    state: State,
    time: f64,
    start_time: f64,
    last_successful_time: f64,
    model: Box<dyn ErasedModel>,
}

/// An FMU instance (what `fmi2Component` points to).
#[repr(C)]
pub struct Instance {
    magic: u64,
    pub name: CString,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    logging_on: bool,
    categories: [bool; 6],
    pub state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// Whether parameters changed since the model last initialized (for
    /// reading initial unknowns in initialization mode).
    init_dirty: bool,
    /// Whether inputs changed since the outputs were last computed.
    outputs_dirty: bool,
    last_step_status: fmi2Status,
    ctx: Context,
    guid: String,
    pub model: Box<dyn ErasedModel>,
    /// Keeps strings returned by fmi2GetString valid until the next call.
    strings: Vec<CString>,
    pending_string: CString,
}

/// Decodes an FMI resource URI (`file:///path`, `file:/path`,
/// `file://localhost/path`, percent-encoded) into a local path.
pub fn decode_file_uri(uri: &str) -> Result<std::path::PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").filter(|r| !r.starts_with('/')).map(|r| format!("/{r}")))
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                Some(b) => {
                    out.push(b);
                    i += 3;
                }
                None => return Err(format!("resource location \"{uri}\" has a bad percent escape at byte {i}")),
            }
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Ok(std::path::PathBuf::from(std::ffi::OsString::from_vec(out)))
}

/// Turns a C string into a Rust one for messages (lossy, NULL-safe).
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
pub unsafe fn c_str_lossy(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

/// Calls the importer's logger (if any) with `"%s"` as the format and the
/// message as its argument, so a '%' in a message is printed, not interpreted.
///
/// # Safety
/// `logger`, if present, must be a valid fmi2CallbackLogger.
pub unsafe fn emit(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance: &CStr,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    if let Some(log) = logger {
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        log(env, instance.as_ptr(), status, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr());
    }
}

impl Instance {
    /// fmi2Instantiate's checks; `Err` carries the message to log (the
    /// caller returns NULL).
    #[allow(clippy::too_many_arguments)]
    pub fn create(
        registry: &[&ModelEntry],
        name: &str,
        fmu_type: fmi2Type,
        guid: &str,
        resource_location: Option<&str>,
        logger: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Result<(Box<Instance>, Option<String>), String> {
        if fmu_type != fmi2CoSimulation {
            return Err(format!(
                "fmi2Instantiate: fmuType {fmu_type} is not supported: this FMU implements Co-Simulation only (fmi2CoSimulation = 1)"
            ));
        }
        let entry = registry.iter().find(|e| (e.guid)() == guid).ok_or_else(|| {
            let known: Vec<String> = registry.iter().map(|e| format!("{} {}", e.identifier, (e.guid)())).collect();
            format!("fmi2Instantiate: GUID {guid} does not match any model of this library ({})", known.join(", "))
        })?;
        let mut warning = None;
        let mut ctx = Context::default();
        if let Some(uri) = resource_location.filter(|u| !u.is_empty()) {
            match decode_file_uri(uri) {
                Ok(p) => ctx.resource_dir = Some(p),
                Err(e) => warning = Some(format!("fmi2Instantiate: {e}; resources are unavailable")),
            }
        }
        let model = (entry.create)(&ctx);
        let inst = Box::new(Instance {
            magic: INSTANCE_MAGIC,
            name: CString::new(name).map_err(|_| "fmi2Instantiate: instanceName contains NUL".to_string())?,
            logger,
            env,
            logging_on,
            categories: [true; 6],
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            init_dirty: true,
            outputs_dirty: false,
            last_step_status: fmi2OK,
            ctx,
            guid: guid.to_string(),
            model,
            strings: Vec::new(),
            pending_string: CString::default(),
        });
        Ok((inst, warning))
    }

    /// The live instance behind `c`, or None for NULL, misaligned or foreign pointers.
    ///
    /// # Safety
    /// `c` must be NULL or point to readable memory of at least 8 bytes.
    #[inline]
    pub unsafe fn from_ptr<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
        if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Instance>()) {
            return None;
        }
        let magic = std::ptr::read_volatile(c as *const u64);
        if magic != INSTANCE_MAGIC {
            return None;
        }
        Some(&mut *(c as *mut Instance))
    }

    /// Marks the instance as freed (so a stale pointer is recognised).
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    pub fn log(&self, status: fmi2Status, category: usize, message: &str) {
        let always = category == CAT_ERROR || category == CAT_FATAL;
        if always || (self.logging_on && self.categories[category]) {
            // SAFETY: the logger was given to fmi2Instantiate by the importer.
            unsafe { emit(self.logger, self.env, &self.name, status, LOG_CATEGORIES[category].0, message) }
        }
    }
    /// Whether calls are being logged (category logCalls on).
    #[inline(always)]
    pub fn logs_calls(&self) -> bool {
        self.logging_on && self.categories[CAT_CALLS]
    }
    /// Logs a call of `func` (category logCalls).
    #[cold]
    pub fn log_call(&self, func: &str) {
        self.log(fmi2OK, CAT_CALLS, &format!("{func} (state {}, t = {})", self.state.name(), self.time));
    }
    pub fn log_failure(&self, f: &Fail) {
        let cat = match f.status() {
            s if s == fmi2Fatal => CAT_FATAL,
            s if s == fmi2Discard => CAT_DISCARD,
            s if s == fmi2Warning => CAT_WARNING,
            _ => CAT_ERROR,
        };
        self.log(f.status(), cat, f.message());
    }

    /// Checks that `func` may be called now. Returns the failure to report.
    #[inline(always)]
    pub fn enter(&self, func: &str, allowed: u32) -> Res {
        if self.state as u32 & allowed == 0 {
            return Err(self.illegal(func));
        }
        Ok(())
    }
    #[cold]
    fn illegal(&self, func: &str) -> Fail {
        let status = if self.state == State::Fatal { fmi2Fatal } else { fmi2Error };
        Fail::new(status, format!("{func}: illegal call sequence: not allowed in state {}", self.state.name()))
    }

    /// After a failed call: fmi2Error puts the instance into the error state
    /// (FMI 2.0 §2.1.3), fmi2Fatal into the fatal state.
    pub fn after_failure(&mut self, status: fmi2Status) {
        if status == fmi2Fatal {
            self.state = State::Fatal;
        } else if status == fmi2Error && self.state != State::Fatal {
            self.state = State::Error;
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, cats: &[String]) -> Res {
        let mut idx = Vec::new();
        for c in cats {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(Fail::error(format!(
                        "fmi2SetDebugLogging: unknown log category \"{c}\" (known: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        if idx.is_empty() {
            self.logging_on = on;
            self.categories = [true; 6];
        } else {
            if on {
                if !self.logging_on {
                    self.categories = [false; 6];
                }
                self.logging_on = true;
            }
            for i in idx {
                self.categories[i] = on;
            }
        }
        Ok(())
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Res {
        if !start.is_finite() {
            return Err(Fail::error(format!("fmi2SetupExperiment: startTime {start} is not finite")));
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return Err(Fail::error(format!(
                    "fmi2SetupExperiment: stopTime {s} is not a finite time >= startTime {start}"
                )));
            }
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        self.model.setup_experiment(start, stop);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Res {
        self.state = State::InitializationMode;
        self.init_dirty = true;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Res {
        self.model.initialize(self.start_time).map_err(|e| Fail::error(format!("fmi2ExitInitializationMode: {e}")))?;
        self.init_dirty = false;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.state = State::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> Res {
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Res {
        self.model.reset(&self.ctx);
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.init_dirty = true;
        self.last_step_status = fmi2OK;
        Ok(())
    }

    /// Before reading values in initialization mode, bring the initial
    /// unknowns up to date with the parameters set so far; after an input
    /// changed while stepping, the outputs that depend on it.
    #[inline(always)]
    fn refresh_for_get(&mut self, func: &str) -> Res {
        if self.outputs_dirty || (self.init_dirty && self.state == State::InitializationMode) {
            self.refresh(func)
        } else {
            Ok(())
        }
    }

    #[cold]
    fn refresh(&mut self, func: &str) -> Res {
        if self.state == State::InitializationMode && self.init_dirty {
            self.model.initialize(self.start_time).map_err(|e| Fail::error(format!("{func}: {e}")))?;
            self.init_dirty = false;
        }
        if self.outputs_dirty && self.state != State::InitializationMode {
            self.model.update_outputs();
            self.outputs_dirty = false;
        }
        Ok(())
    }

    /// fmi2GetReal/Integer/Boolean: `get` reads all values in one call.
    #[inline]
    pub fn get_values<T>(
        &mut self,
        func: &str,
        vrs: &[fmi2ValueReference],
        out: &mut [T],
        get: impl Fn(&mut dyn ErasedModel, &[u32], &mut [T]) -> Result<(), String>,
    ) -> Res {
        self.refresh_for_get(func)?;
        get(&mut *self.model, vrs, out).map_err(|e| Fail::error(format!("{func}: {e}")))
    }

    pub fn get_strings(&mut self, vrs: &[fmi2ValueReference], out: &mut [fmi2String]) -> Res {
        self.refresh_for_get("fmi2GetString")?;
        let mut strings = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let s = self.model.get_string(*vr).map_err(|e| Fail::error(format!("fmi2GetString: {e}")))?;
            strings.push(CString::new(s.replace('\0', " ")).unwrap_or_default());
        }
        self.strings = strings;
        for (o, s) in out.iter_mut().zip(self.strings.iter()) {
            *o = s.as_ptr();
        }
        Ok(())
    }

    /// fmi2SetReal's hot path (see `ErasedModel::set_reals_planned`):
    /// true when the values were stored; false to take the full path
    /// (`set_values`), which also logs the call when calls are logged.
    #[inline(always)]
    pub fn set_reals_hot(&mut self, vrs: &[u32], vals: &[f64]) -> bool {
        if self.state as u32 & mask::SET == 0 || self.logs_calls() || !self.model.set_reals_planned(vrs, vals) {
            return false;
        }
        self.values_set(self.state == State::StepComplete); // a planned list holds inputs only: nothing tunable
        true
    }
    /// fmi2GetReal's hot path: true when the values were read; false to
    /// take the full path (`get_values`, which refreshes stale outputs).
    #[inline(always)]
    pub fn get_reals_hot(&mut self, vrs: &[u32], out: &mut [f64]) -> bool {
        let stale = self.outputs_dirty || (self.init_dirty && self.state == State::InitializationMode);
        self.state as u32 & mask::GET != 0 && !self.logs_calls() && !stale && self.model.get_reals_planned(vrs, out)
    }

    /// After values were stored: initialization must be redone before the
    /// next read in initialization mode, outputs refreshed while stepping.
    #[inline(always)]
    fn values_set(&mut self, stepping: bool) {
        self.init_dirty = true;
        self.outputs_dirty = stepping;
    }

    fn set_phase(&self) -> SetPhase {
        SetPhase { stepping: self.state == State::StepComplete, state: self.state }
    }

    /// fmi2SetXXX: `set` checks every value (settable in this state, in
    /// range) before storing any, so a rejected value changes nothing.
    #[inline]
    pub fn set_values<T>(
        &mut self,
        func: &str,
        vrs: &[fmi2ValueReference],
        vals: &[T],
        set: impl Fn(&mut dyn ErasedModel, &[u32], &[T], SetPhase) -> Result<bool, String>,
    ) -> Res {
        let phase = self.set_phase();
        let tunable = set(&mut *self.model, vrs, vals, phase).map_err(|e| Fail::error(format!("{func}: {e}")))?;
        self.values_set(phase.stepping);
        if tunable {
            self.model.tunable_changed().map_err(|e| Fail::error(format!("{func}: {e}")))?;
        }
        Ok(())
    }

    /// fmi2SetString (no batch method: strings are rare and short).
    pub fn set_strings(&mut self, vrs: &[fmi2ValueReference], vals: &[&str]) -> Res {
        let phase = self.set_phase();
        let fail = |e: String| Fail::error(format!("fmi2SetString: {e}"));
        let mut tunable = false;
        for (vr, v) in vrs.iter().zip(vals.iter()) {
            tunable |= self.model.check_settable(*vr, phase).map_err(fail)?;
            self.model.set_string(*vr, v, false).map_err(fail)?;
        }
        for (vr, v) in vrs.iter().zip(vals.iter()) {
            self.model.set_string(*vr, v, true).map_err(fail)?;
        }
        self.values_set(phase.stepping);
        if tunable {
            self.model.tunable_changed().map_err(|e| Fail::error(format!("fmi2SetString: {e}")))?;
        }
        Ok(())
    }

    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Res {
        let tol = 1e-9 * self.time.abs().max(1.0);
        // h finite and positive; t within tol of the instance's time (self.time is finite, so a
        // NaN or infinite t fails that test too): the same as is_finite on both, fewer operations.
        if !(h > 0.0 && h < f64::INFINITY && (t - self.time).abs() <= tol) {
            return Err(self.bad_step(t, h));
        }
        self.outputs_dirty = false;
        match self.model.do_step(t, h) {
            Ok(StepOutcome::Done) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                self.last_step_status = fmi2OK;
                if let Some(w) = self.model.take_warning() {
                    self.log(fmi2Warning, CAT_WARNING, &format!("fmi2DoStep: {w}"));
                }
                Ok(())
            }
            Ok(StepOutcome::Discard { last_time, message }) => {
                self.time = last_time;
                self.last_successful_time = last_time;
                self.state = State::StepFailed;
                self.last_step_status = fmi2Discard;
                Err(Fail::new(fmi2Discard, format!("fmi2DoStep: {message}")))
            }
            Err(e) => {
                self.last_step_status = fmi2Error;
                Err(Fail::error(format!("fmi2DoStep: {e}")))
            }
        }
    }

    #[cold]
    fn bad_step(&self, t: f64, h: f64) -> Fail {
        if !(h > 0.0 && h < f64::INFINITY) {
            Fail::error(format!(
                "fmi2DoStep: communicationStepSize must be a positive finite number, got {h} (at t = {t})"
            ))
        } else if !t.is_finite() {
            Fail::error(format!("fmi2DoStep: currentCommunicationPoint must be a finite number, got {t}"))
        } else {
            Fail::error(format!("fmi2DoStep: expected currentCommunicationPoint = {} but was {t}", self.time))
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            identifier: self.model.identifier(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            last_successful_time: self.last_successful_time,
            model: self.model.clone_box(),
        }
    }

    pub fn restore(&mut self, s: &Snapshot) -> Res {
        if s.identifier != self.model.identifier() {
            return Err(Fail::error(format!(
                "fmi2SetFMUstate: the state belongs to model {}, not {}",
                s.identifier,
                self.model.identifier()
            )));
        }
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.last_successful_time = s.last_successful_time;
        self.model = s.model.clone_box();
        self.init_dirty = true;
        // The snapshot may have been taken between an input change and a read.
        self.outputs_dirty = true;
        Ok(())
    }

    /// The serialized form: magic, format version, model identifier, model
    /// version, GUID, lifecycle state and times, then the model's own state.
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        let mut w = StateWriter::default();
        w.buf.extend_from_slice(SERIAL_MAGIC);
        w.u64(SERIAL_FORMAT);
        w.str(s.identifier);
        w.str(s.model.version());
        w.str(&self.guid);
        w.u64(s.state as u64);
        w.f64(s.time);
        w.f64(s.start_time);
        w.f64(s.last_successful_time);
        s.model.save_state(&mut w);
        w.buf
    }

    pub fn deserialize(&self, data: &[u8]) -> Res<Snapshot> {
        let bad = |m: String| Fail::error(format!("fmi2DeSerializeFMUstate: {m}"));
        if data.len() < SERIAL_MAGIC.len() || &data[..SERIAL_MAGIC.len()] != SERIAL_MAGIC {
            return Err(bad("the buffer is not a serialized wheelroad FMU state".into()));
        }
        let mut r = StateReader::new(&data[SERIAL_MAGIC.len()..]);
        let fmt = r.u64().map_err(bad)?;
        if fmt != SERIAL_FORMAT {
            return Err(bad(format!("serialized state format {fmt} is not supported (expected {SERIAL_FORMAT})")));
        }
        let ident = r.str().map_err(bad)?;
        let version = r.str().map_err(bad)?;
        let guid = r.str().map_err(bad)?;
        if ident != self.model.identifier() || version != self.model.version() || guid != self.guid {
            return Err(bad(format!(
                "the state is of model {ident} version {version} (GUID {guid}); this instance is {} version {} (GUID {})",
                self.model.identifier(),
                self.model.version(),
                self.guid
            )));
        }
        // Only a state an FMU state can be taken in (fmi2GetFMUstate's row of
        // the FMI 2.0 state table, §4.2.4): a forged stepInProgress or fatal
        // would leave an instance that can be neither used nor freed.
        let state = State::from_u64(r.u64().map_err(bad)?)
            .filter(|s| *s as u32 & mask::FMU_STATE != 0)
            .ok_or_else(|| bad("corrupt lifecycle state".into()))?;
        let time = r.f64().map_err(bad)?;
        let start_time = r.f64().map_err(bad)?;
        let last_successful_time = r.f64().map_err(bad)?;
        let mut model = self.model.clone_box();
        model.load_state(&mut r).map_err(bad)?;
        if r.remaining() != 0 {
            return Err(bad(format!("{} unexpected trailing bytes after the state", r.remaining())));
        }
        Ok(Snapshot {
            magic: SNAPSHOT_MAGIC,
            identifier: self.model.identifier(),
            state,
            time,
            start_time,
            last_successful_time,
            model,
        })
    }

    pub fn status_real(&self, kind: fmi2StatusKind) -> Res<f64> {
        if kind == fmi2LastSuccessfulTime {
            Ok(self.last_successful_time)
        } else {
            Err(Fail::new(fmi2Discard, format!("fmi2GetRealStatus: status kind {kind} is not a Real status")))
        }
    }
    pub fn status_bool(&self, kind: fmi2StatusKind) -> Res<bool> {
        if kind == fmi2Terminated {
            // After a discarded step this instance cannot go on by itself: the
            // importer must restore a state (or end the run).
            Ok(self.state == State::StepFailed || self.state == State::Terminated)
        } else {
            Err(Fail::new(fmi2Discard, format!("fmi2GetBooleanStatus: status kind {kind} is not a Boolean status")))
        }
    }
    pub fn status_status(&self, kind: fmi2StatusKind) -> Res<fmi2Status> {
        if kind == fmi2DoStepStatus {
            Ok(self.last_step_status)
        } else {
            Err(Fail::new(
                fmi2Discard,
                format!("fmi2GetStatus: status kind {kind} is not available (doStep is synchronous)"),
            ))
        }
    }
    pub fn status_string(&mut self, kind: fmi2StatusKind) -> Res<*const c_char> {
        if kind == fmi2PendingStatus {
            self.pending_string = CString::new("no asynchronous step is pending").unwrap_or_default();
            Ok(self.pending_string.as_ptr())
        } else {
            Err(Fail::new(fmi2Discard, format!("fmi2GetStringStatus: status kind {kind} is not a String status")))
        }
    }
}

impl Snapshot {
    /// # Safety
    /// `p` must be NULL or point to readable memory of at least 8 bytes.
    pub unsafe fn from_ptr<'a>(p: fmi2FMUstate) -> Option<&'a mut Snapshot> {
        if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Snapshot>()) {
            return None;
        }
        if std::ptr::read_volatile(p as *const u64) != SNAPSHOT_MAGIC {
            return None;
        }
        Some(&mut *(p as *mut Snapshot))
    }
    pub fn retire(&mut self) {
        self.magic = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_decode() {
        assert_eq!(decode_file_uri("file:///tmp/a%20b/res").unwrap(), std::path::PathBuf::from("/tmp/a b/res"));
        assert_eq!(decode_file_uri("file:/tmp/x").unwrap(), std::path::PathBuf::from("/tmp/x"));
        assert_eq!(decode_file_uri("file://localhost/tmp/x").unwrap(), std::path::PathBuf::from("/tmp/x"));
        assert_eq!(decode_file_uri("file:///C%3A/%E2%82%AC").unwrap(), std::path::PathBuf::from("/C:/€"));
        assert!(decode_file_uri("http://x/y").is_err());
        assert!(decode_file_uri("file:///bad%zz").is_err());
        assert!(decode_file_uri("file:///bad%2").is_err());
    }
}
