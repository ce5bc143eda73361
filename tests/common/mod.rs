//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use wheelroad::fmi2::types::*;
use wheelroad::master::md::Value;
use wheelroad::master::simulate::{interpolate, simulate, InputTable, SimOptions, SimResult};
use wheelroad::model::{Kind, Model};
use wheelroad::vehicle::tatra815::Tatra815;

pub mod inst;

/// Runs the built `wheelroad` executable with `args`: (success, stdout, stderr).
pub fn wheelroad(args: &[&str]) -> (bool, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad")).args(args).output().expect("run wheelroad");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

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
/// target/<profile>/test-fmu-<pid>/ (from the library built with the tests; see
/// [`process_dir`]).
pub fn fmu_path(identifier: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let dir = process_dir("test-fmu");
        let lib = library();
        for m in wheelroad::registry::MODELS {
            wheelroad::fmu::package::write_fmu(m, &lib, &dir).expect("package FMU");
        }
        dir
    });
    dir.join(format!("{identifier}.fmu"))
}

/// target/<profile>/<prefix>-<pid>/ for this test process's files, removed when the process
/// exits (a C `atexit` handler: libtest ends with `exit`, passed or failed). The folders of
/// earlier test processes that are no longer running (killed, or aborted by a panic across
/// the C boundary) are removed first, so a folder of 30 MB of FMUs per test binary does not
/// pile up under target/ run after run.
pub fn process_dir(prefix: &str) -> PathBuf {
    static DIRS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
    extern "C" fn remove_all() {
        if let Ok(dirs) = DIRS.lock() {
            for d in dirs.iter() {
                let _ = std::fs::remove_dir_all(d);
            }
        }
    }
    extern "C" {
        fn atexit(f: extern "C" fn()) -> c_int;
    }
    let profile = profile_dir();
    let tag = format!("{prefix}-");
    for e in std::fs::read_dir(&profile).into_iter().flatten().flatten() {
        let name = e.file_name();
        let Some(pid) = name.to_str().and_then(|n| n.strip_prefix(&tag)).and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !Path::new("/proc").join(pid.to_string()).exists() {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
    let dir = profile.join(format!("{tag}{}", std::process::id()));
    let mut dirs = DIRS.lock().unwrap();
    if dirs.is_empty() {
        // SAFETY: registers a function that takes nothing, touches only DIRS and cannot unwind.
        assert_eq!(unsafe { atexit(remove_all) }, 0, "atexit");
    }
    dirs.push(dir.clone());
    dir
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

// ---------------------------------------------------------------------------
// Result tables: CSV, comparison, a direct Rust run with fmpy's semantics
// ---------------------------------------------------------------------------

pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows =
        lines.filter(|l| !l.is_empty()).map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect()).collect();
    (header, rows)
}

/// Compares two tables column by column (by name): |a − b| ≤ rel·scale,
/// scale = the column's largest magnitude (so displacements near 0 are
/// judged against their own size, not against 0).
pub fn assert_tables_agree(what: &str, a: (&[String], &[Vec<f64>]), b: (&[String], &[Vec<f64>]), rel: f64) {
    assert_eq!(a.1.len(), b.1.len(), "{what}: row counts differ");
    let mut compared = 0;
    for (ia, name) in a.0.iter().enumerate() {
        let ib = b.0.iter().position(|n| n == name).unwrap_or_else(|| panic!("{what}: column {name} missing"));
        let scale = a.1.iter().map(|r| r[ia].abs()).fold(0.0, f64::max).max(1e-300);
        for (k, (ra, rb)) in a.1.iter().zip(b.1.iter()).enumerate() {
            let (x, y) = (ra[ia], rb[ib]);
            assert!((x - y).abs() <= rel * scale, "{what}: {name} row {k} (t = {}): {x} vs {y} (scale {scale})", ra[0]);
        }
        compared += 1;
    }
    assert_eq!(compared, a.0.len());
}

/// The error of an fmi2 call from `f` (which must fail with fmi2Error) with its log lines:
/// "<error> | <line> | <line> …".
pub fn error_text(f: impl FnOnce() -> Result<(), wheelroad::master::MasterError>) -> String {
    use wheelroad::master::MasterError;
    match f() {
        Err(e @ MasterError::Call { .. }) => {
            let MasterError::Call { ref log, .. } = e else { unreachable!() };
            let lines: Vec<String> = log.iter().map(|r| r.message.clone()).collect();
            format!("{e} | {}", lines.join(" | "))
        }
        other => panic!("expected an fmi2Error, got {other:?}"),
    }
}

/// The bundled master's run of the built FMU `identifier` from 0 to `stop` [s] in steps of `step`
/// [s], with `inputs`, the start values and the variables `record` recorded.
pub fn master_simulate(
    identifier: &str,
    stop: f64,
    step: f64,
    inputs: &InputTable,
    start_values: Vec<(String, Value)>,
    record: &[&str],
) -> SimResult {
    let fmu = wheelroad::master::open_fmu(fmu_path(identifier)).unwrap();
    let opts = SimOptions {
        stop: Some(stop),
        step: Some(step),
        inputs: Some(inputs.clone()),
        start_values,
        record: record.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    simulate(&fmu, &opts).unwrap()
}

/// `fmpy simulate` of the built FMU `identifier`: `inputs` written to a CSV for `--input`, `--stop`
/// and `--step` [s] as given, `record` for `--record`, each of `starts` ("name=value") a `--start`.
/// Returns fmpy's result CSV (header, rows).
pub fn fmpy_simulate(
    py: &Path,
    identifier: &str,
    inputs: &InputTable,
    (stop, step): (&str, &str),
    record: &[&str],
    starts: &[&str],
) -> (Vec<String>, Vec<Vec<f64>>) {
    let dir = tempfile::tempdir().unwrap();
    let inp = dir.path().join("in.csv");
    write_input_csv(inputs, &inp);
    let out = dir.path().join("out.csv");
    let fmu = fmu_path(identifier);
    let rec = record.join(",");
    let mut args = vec!["simulate", fmu.to_str().unwrap(), out.to_str().unwrap(), "--stop", stop, "--step", step];
    args.extend(["--input", inp.to_str().unwrap(), "--record", &rec]);
    for s in starts {
        args.extend(["--start", s]);
    }
    fmpy(py, &args);
    read_csv(&out)
}

pub fn write_input_csv(t: &InputTable, path: &Path) {
    let mut s = format!("time,{}", t.names().join(","));
    for (k, time) in t.time().iter().enumerate() {
        s.push('\n');
        s.push_str(&format!("{time:?}"));
        for n in t.names() {
            s.push_str(&format!(",{:?}", t.column(n).unwrap()[k]));
        }
    }
    std::fs::write(path, s).unwrap();
}

/// A direct Rust run of the model with fmpy's semantics: the time grid of
/// `grid`, inputs applied at each step's start (after events), in
/// initialization with the value before an event at the start time.
pub fn direct_run<M: Model>(
    grid: &[f64],
    inputs: &InputTable,
    start_values: &[(&str, f64)],
    record: &[String],
) -> Vec<Vec<f64>> {
    let table = M::table();
    let mut m = M::new(&wheelroad::model::Context::default());
    for (name, v) in start_values {
        match &table.by_name(name).unwrap().1.kind {
            Kind::Real { set: Some(set), .. } => set(&mut m, table.by_name(name).unwrap().1.arg, *v),
            Kind::Enumeration { set: Some(set), .. } | Kind::Integer { set: Some(set), .. } => {
                set(&mut m, table.by_name(name).unwrap().1.arg, *v as i32)
            }
            _ => panic!("{name}"),
        }
    }
    let apply = |m: &mut M, time: f64, after: bool| {
        for name in inputs.names() {
            let (_, v) = table.by_name(name).unwrap();
            let x = interpolate(inputs.time(), inputs.column(name).unwrap(), time, false, after);
            if let Kind::Real { set: Some(set), .. } = &v.kind {
                set(m, v.arg, x);
            }
        }
    };
    let read = |m: &M, t: f64| -> Vec<f64> {
        let mut row = vec![t];
        for name in record {
            let (_, v) = table.by_name(name).unwrap();
            row.push(match &v.kind {
                Kind::Real { get, .. } => get(m, v.arg),
                Kind::Boolean { get, .. } => get(m, v.arg) as i32 as f64,
                _ => panic!("{name}"),
            });
        }
        row
    };
    apply(&mut m, grid[0], false);
    m.initialize(grid[0]).unwrap();
    let mut rows = vec![read(&m, grid[0])];
    for w in grid.windows(2) {
        apply(&mut m, w[0], true);
        m.update_outputs();
        m.do_step(w[0], w[1] - w[0]).unwrap();
        rows.push(read(&m, w[1]));
    }
    rows
}
