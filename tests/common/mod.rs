//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use wheelroad::fmi2::types::*;
use wheelroad::model::Model;
use wheelroad::vehicle::tatra815::Tatra815;

/// The build's profile folder (target/<profile>), from the test executable's path.
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current exe");
    exe.parent().and_then(|d| d.parent()).expect("target/<profile>/deps/<test>").to_path_buf()
}

/// The cdylib, built (once per test process, a no-op when up to date) with
/// `cargo build --lib` in this test's profile and target folder: `cargo
/// test` builds the library only as an rlib for the tests, so a .so left
/// from an earlier build could be stale.
pub fn library() -> PathBuf {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        let profile = profile_dir();
        let release = profile.file_name().is_some_and(|n| n == "release");
        let tree = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        wheelroad::fmu::package::build_library(&tree, release, profile.parent()).expect("build the FMU library")
    })
    .clone()
}

/// Every registered model packaged once per test process into
/// target/<profile>/test-fmu/ (from the library built with the tests).
pub fn fmu_path(identifier: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let dir = profile_dir().join(format!("test-fmu-{}", std::process::id()));
        let lib = library();
        for m in wheelroad::registry::MODELS {
            wheelroad::fmu::package::write_fmu(m, &lib, &dir).expect("package FMU");
        }
        dir
    });
    dir.join(format!("{identifier}.fmu"))
}

/// The Python of the venv that scripts/test.sh sets up, or None (then the
/// fmpy tests are skipped, unless WHEELROAD_REQUIRE_FMPY is set: CI sets it).
pub fn python() -> Option<PathBuf> {
    let p = std::env::var_os("WHEELROAD_PYTHON").map(PathBuf::from).or_else(|| {
        let v = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
        v.is_file().then_some(v)
    });
    match p {
        Some(p) if p.is_file() => Some(p),
        _ => {
            if std::env::var_os("WHEELROAD_REQUIRE_FMPY").is_some() {
                panic!("WHEELROAD_REQUIRE_FMPY is set but no Python venv with fmpy was found (run scripts/test.sh)");
            }
            eprintln!("skipping: no .venv with fmpy (scripts/test.sh sets it up)");
            None
        }
    }
}

/// Runs tests/python/fmpy_tool.py with `args`; returns its stdout parsed as JSON.
pub fn fmpy(py: &Path, args: &[&str]) -> serde_json::Value {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/fmpy_tool.py");
    let out = std::process::Command::new(py).arg(&script).args(args).output().expect("run python");
    assert!(
        out.status.success(),
        "fmpy_tool.py {args:?} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().rev().find(|l| l.trim_start().starts_with('{')).unwrap_or("{}");
    serde_json::from_str(last).unwrap_or_else(|e| panic!("bad JSON from fmpy_tool.py: {e}: {text}"))
}

// ---------------------------------------------------------------------------
// In-process calls of the exported functions, with a capturing logger
// ---------------------------------------------------------------------------

/// Layout of `struct wheelroad_log_env` in src/master/logger_shim.c.
#[repr(C)]
pub struct LogEnv {
    sink: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

extern "C" {
    /// The variadic FMI logger of the C shim (formats with vsnprintf).
    fn wheelroad_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

pub type Log = Arc<Mutex<Vec<(i32, String, String)>>>;

extern "C" fn capture(user: *mut c_void, _inst: *const c_char, status: c_int, cat: *const c_char, msg: *const c_char) {
    // SAFETY: `user` is the Log kept alive by Callbacks; strings come from the shim.
    let log = unsafe { &*(user as *const Mutex<Vec<(i32, String, String)>>) };
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    log.lock().unwrap().push((status, s(cat), s(msg)));
}

/// Callbacks whose logger records every message; keeps its environment alive.
pub struct Callbacks {
    pub functions: fmi2CallbackFunctions,
    pub log: Log,
    _env: Box<LogEnv>,
}

impl Callbacks {
    pub fn new() -> Box<Callbacks> {
        let log: Log = Arc::new(Mutex::new(Vec::new()));
        let mut env = Box::new(LogEnv { sink: capture, user: Arc::as_ptr(&log) as *mut c_void });
        let env_ptr: *mut LogEnv = &mut *env;
        let functions = fmi2CallbackFunctions {
            logger: Some(wheelroad_fmi2_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: env_ptr as *mut c_void,
        };
        Box::new(Callbacks { functions, log, _env: env })
    }
    pub fn messages(&self) -> Vec<String> {
        self.log.lock().unwrap().iter().map(|(_, _, m)| m.clone()).collect()
    }
    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }
    pub fn any(&self, needle: &str) -> bool {
        self.messages().iter().any(|m| m.contains(needle))
    }
}

pub fn tatra_guid() -> CString {
    CString::new(wheelroad::model::guid::<Tatra815>()).unwrap()
}

/// Value reference of a Tatra815 variable by name.
pub fn vr(name: &str) -> u32 {
    Tatra815::table().vr(name).unwrap_or_else(|| panic!("no variable {name}"))
}

pub const TYRES: [&str; 6] = ["frontRight", "frontLeft", "rearRight1", "rearRight2", "rearLeft1", "rearLeft2"];
