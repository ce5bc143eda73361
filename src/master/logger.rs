//! The Rust side of the logger shim (src/master/logger_shim.c).
//!
//! fmi2CallbackLogger is C-variadic; the C function `wheelroad_fmi2_logger`
//! formats the message with vsnprintf and calls `env->sink(env->user, …)`
//! with the finished text. `env` is the componentEnvironment the master
//! passes to fmi2Instantiate: a boxed [`LogEnv`] owned by the instance, whose
//! `user` points at that instance's [`LogSink`]. No global state.

use std::ffi::CStr;
use std::fmt;
use std::os::raw::{c_char, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use crate::fmi2::types::{fmi2CallbackFunctions, fmi2CallbackLogger};

extern "C" {
    /// The variadic logger compiled from logger_shim.c.
    pub fn wheelroad_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// The sink signature of `struct wheelroad_log_env`.
pub type SinkFn = extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// Same layout as `struct wheelroad_log_env { sink; user; }` in the shim.
#[repr(C)]
pub struct LogEnv {
    pub sink: SinkFn,
    pub user: *mut c_void,
}

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

impl fmt::Display for LogRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "[{}] {} ({}): {}",
            crate::fmi2::types::status_name(self.status),
            self.instance,
            self.category,
            self.message
        )
    }
}

/// Collects an instance's messages; optionally echoes those at or above a
/// status (0 = OK … 4 = Fatal) to stderr.
#[derive(Debug, Default)]
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
    /// The number of records, kept next to the Vec (updated under its lock)
    /// so that `len`, which the master reads before every FMI call to mark
    /// where that call's messages begin, costs a load instead of a lock.
    count: AtomicUsize,
    echo_min_status: Option<i32>,
}

impl LogSink {
    pub fn new(echo_min_status: Option<i32>) -> Arc<Self> {
        Arc::new(LogSink { records: Mutex::new(Vec::new()), count: AtomicUsize::new(0), echo_min_status })
    }

    pub fn push(&self, r: LogRecord) {
        if let Some(min) = self.echo_min_status {
            if r.status >= min {
                eprintln!("{r}");
            }
        }
        let mut v = self.records.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        v.push(r);
        self.count.store(v.len(), Ordering::Release);
    }

    /// A copy of everything logged so far.
    pub fn records(&self) -> Vec<LogRecord> {
        match self.records.lock() {
            Ok(v) => v.clone(),
            Err(p) => p.into_inner().clone(),
        }
    }

    /// The number of records so far (to take only what a call added).
    pub fn len(&self) -> usize {
        self.count.load(Ordering::Acquire)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Records from index `from` on.
    pub fn since(&self, from: usize) -> Vec<LogRecord> {
        let v = self.records();
        v.get(from..).map(<[LogRecord]>::to_vec).unwrap_or_default()
    }
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the shim passes NUL-terminated strings (or the FMU's own).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The sink the shim calls; `user` is a `*const LogSink`.
extern "C" fn sink_trampoline(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if user.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `user` is the LogSink the owning Instance keeps alive (an Arc
        // held by the instance for as long as the FMU instance exists).
        let sink = unsafe { &*(user as *const LogSink) };
        sink.push(LogRecord { instance: lossy(instance), status, category: lossy(category), message: lossy(message) });
    }));
}

/// A logger environment bound to `sink`. The returned box must outlive every
/// FMU instance it is given to, and `sink` must outlive the box.
pub fn new_env(sink: &Arc<LogSink>) -> Box<LogEnv> {
    Box::new(LogEnv { sink: sink_trampoline, user: Arc::as_ptr(sink) as *mut c_void })
}

/// The C shim as an `fmi2CallbackLogger`.
pub fn shim_logger() -> fmi2CallbackLogger {
    Some(wheelroad_fmi2_logger)
}

/// `fmi2CallbackFunctions` with the shim logger, libc calloc/free, no
/// stepFinished, and `env` as componentEnvironment.
pub fn callbacks(env: &mut LogEnv) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: shim_logger(),
        allocateMemory: Some(calloc),
        freeMemory: Some(free),
        stepFinished: None,
        componentEnvironment: env as *mut LogEnv as *mut c_void,
    }
}
