//! The second door: the C ABI an importer drives. [`run`] decodes a byte
//! string into a sequence of FMI 2.0 Co-Simulation calls (all 34 functions,
//! the FMU-state functions included) with random arguments, makes them
//! in-process on the exported `extern "C"` functions, and checks every status
//! against [`Oracle`], a model of the standard's state table written here
//! from the FMI 2.0 standard (section 4.2.4, "State Machine of Calling
//! Sequence from Master to Slave"), independently of the masks in
//! `src/fmi2/instance.rs`.
//!
//! Excluded, because the standard leaves them undefined: a component that
//! fmi2Instantiate did not return or that was freed; an FMU state that was
//! freed or belongs to another instance; an array shorter than its size
//! argument (so NULL arrays only with size 0). Everything else is fair game:
//! unknown value references, NaN and infinite reals, non-0/1 booleans, wrong
//! GUIDs, NULL names, a NULL callback table, junk (but readable) FMU-state
//! pointers, truncated and bit-flipped serialized states.
//!
//! The properties: a call not allowed in the current state returns fmi2Error
//! and puts the instance into the error state (never fmi2OK); an allowed call
//! returns a status the standard gives it and makes the transition the table
//! gives for that status (fmi2Error: the error state); fmi2Fatal never
//! happens (the export layer reports a caught panic as fmi2Fatal, so it marks
//! a bug); the instance's own state agrees with the oracle after every call;
//! messages are logged under declared categories only; and a set of calls
//! whose outcome the standard fixes (e.g. fmi2Terminate in stepComplete,
//! fmi2GetFMUstate, a serialize/deserialize round trip) return fmi2OK.

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

use wheelroad::fmi2::exports::*;
use wheelroad::fmi2::instance::{Instance, State, LOG_CATEGORIES};
use wheelroad::fmi2::types::*;
use wheelroad::master::md::{self, VarType};
use wheelroad::registry::MODELS;

// ---------------------------------------------------------------------------
// The reference state machine
// ---------------------------------------------------------------------------

/// The states of FMI 2.0 §4.2.4 (Co-Simulation), without start/end (which
/// is "no instance": the harness holds no component then).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

const ALL: [S; 9] = [
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
    S::Fatal,
];

/// The standard's table, one row per function, one column per state in the
/// order of [`ALL`]: `x` = the call is allowed. (Start/end column: only
/// fmi2GetTypesPlatform, fmi2GetVersion and fmi2Instantiate, which take no
/// component.)
///
/// ```text
///                                    inst init cmpl prog fail canc term err  fatal
/// ```
const TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "x    x    x    x    x    x    x    x    -"),
    ("fmi2FreeInstance", "x    x    x    -    x    x    x    x    -"),
    ("fmi2SetupExperiment", "x    -    -    -    -    -    -    -    -"),
    ("fmi2EnterInitializationMode", "x    -    -    -    -    -    -    -    -"),
    ("fmi2ExitInitializationMode", "-    x    -    -    -    -    -    -    -"),
    ("fmi2Terminate", "-    -    x    -    x    -    -    -    -"),
    ("fmi2Reset", "x    x    x    -    x    x    x    x    -"),
    ("fmi2GetReal", "-    x    x    -    x    x    x    x    -"),
    ("fmi2GetInteger", "-    x    x    -    x    x    x    x    -"),
    ("fmi2GetBoolean", "-    x    x    -    x    x    x    x    -"),
    ("fmi2GetString", "-    x    x    -    x    x    x    x    -"),
    ("fmi2SetReal", "x    x    x    -    -    -    -    -    -"),
    ("fmi2SetInteger", "x    x    x    -    -    -    -    -    -"),
    ("fmi2SetBoolean", "x    x    x    -    -    -    -    -    -"),
    ("fmi2SetString", "x    x    x    -    -    -    -    -    -"),
    ("fmi2GetFMUstate", "x    x    x    -    x    x    x    x    -"),
    ("fmi2SetFMUstate", "x    x    x    -    x    x    x    x    -"),
    ("fmi2FreeFMUstate", "x    x    x    -    x    x    x    x    -"),
    ("fmi2SerializedFMUstateSize", "x    x    x    -    x    x    x    x    -"),
    ("fmi2SerializeFMUstate", "x    x    x    -    x    x    x    x    -"),
    ("fmi2DeSerializeFMUstate", "x    x    x    -    x    x    x    x    -"),
    ("fmi2GetDirectionalDerivative", "-    x    x    -    x    x    x    x    -"),
    ("fmi2SetRealInputDerivatives", "x    x    x    -    -    -    -    -    -"),
    ("fmi2GetRealOutputDerivatives", "-    -    x    -    x    x    x    x    -"),
    ("fmi2DoStep", "-    -    x    -    -    -    -    -    -"),
    ("fmi2CancelStep", "-    -    -    x    -    -    -    -    -"),
    ("fmi2GetStatus", "-    -    x    x    x    -    x    -    -"),
    ("fmi2GetRealStatus", "-    -    x    x    x    -    x    -    -"),
    ("fmi2GetIntegerStatus", "-    -    x    x    x    -    x    -    -"),
    ("fmi2GetBooleanStatus", "-    -    x    x    x    -    x    -    -"),
    ("fmi2GetStringStatus", "-    -    x    x    x    -    x    -    -"),
];

/// The reference model of the standard's Co-Simulation state machine.
pub struct Oracle;

impl Oracle {
    /// Whether `func` may be called in state `s` (the table above).
    pub fn allowed(func: &str, s: S) -> bool {
        let (_, row) = TABLE.iter().find(|(f, _)| *f == func).unwrap_or_else(|| panic!("{func} is not in the table"));
        let col = ALL.iter().position(|x| *x == s).expect("a state of ALL");
        row.split_whitespace().nth(col) == Some("x")
    }

    /// The state after an allowed call of `func` in `s` that returned
    /// `status`. fmi2Error leads to the error state (FMI 2.0 §2.1.3);
    /// fmi2DoStep's fmi2Discard to stepFailed; fmi2EnterInitializationMode,
    /// fmi2ExitInitializationMode, fmi2Terminate and fmi2Reset move along
    /// the diagram; fmi2SetFMUstate restores the state the FMU state was
    /// taken in (handled by the caller, which knows it); everything else
    /// stays.
    pub fn next(func: &str, s: S, status: fmi2Status) -> S {
        if status == fmi2Error {
            return S::Error;
        }
        if status == fmi2Fatal {
            return S::Fatal;
        }
        match (func, status) {
            ("fmi2EnterInitializationMode", _) => S::InitializationMode,
            ("fmi2ExitInitializationMode", _) => S::StepComplete,
            ("fmi2Terminate", _) => S::Terminated,
            ("fmi2Reset", _) => S::Instantiated,
            ("fmi2DoStep", s2) if s2 == fmi2Discard => S::StepFailed,
            ("fmi2DoStep", s2) if s2 == fmi2Pending => S::StepInProgress,
            ("fmi2DoStep", _) => S::StepComplete,
            _ => s,
        }
    }

    /// The statuses an allowed call of `func` may return (FMI 2.0 §2.1.3,
    /// §4.2.3): fmi2Discard only from fmi2DoStep and the status inquiries
    /// ("status not available"); fmi2Pending only from an asynchronous
    /// fmi2DoStep, which this FMU does not offer (canRunAsynchronuously is
    /// false); fmi2Fatal never (see the module comment).
    pub fn may_return(func: &str, status: fmi2Status) -> bool {
        let discard_ok = func == "fmi2DoStep" || func.ends_with("Status");
        status == fmi2OK || status == fmi2Warning || status == fmi2Error || (status == fmi2Discard && discard_ok)
    }
}

fn from_impl(s: State) -> S {
    match s {
        State::Instantiated => S::Instantiated,
        State::InitializationMode => S::InitializationMode,
        State::StepComplete => S::StepComplete,
        State::StepInProgress => S::StepInProgress,
        State::StepFailed => S::StepFailed,
        State::StepCanceled => S::StepCanceled,
        State::Terminated => S::Terminated,
        State::Error => S::Error,
        State::Fatal => S::Fatal,
    }
}

fn status_name(s: fmi2Status) -> String {
    match s {
        0 => "fmi2OK".into(),
        1 => "fmi2Warning".into(),
        2 => "fmi2Discard".into(),
        3 => "fmi2Error".into(),
        4 => "fmi2Fatal".into(),
        5 => "fmi2Pending".into(),
        x => format!("status {x}"),
    }
}

// ---------------------------------------------------------------------------
// Input decoding
// ---------------------------------------------------------------------------

/// Reads the fuzz input; past its end every read is 0 (so every byte string
/// is a valid, finite program).
struct Input<'a> {
    d: &'a [u8],
    i: usize,
}

impl Input<'_> {
    fn done(&self) -> bool {
        self.i >= self.d.len()
    }
    fn u8(&mut self) -> u8 {
        let b = self.d.get(self.i).copied().unwrap_or(0);
        self.i += 1;
        b
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            self.u8() as usize % n
        }
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn u64(&mut self) -> u64 {
        (self.u32() as u64) | ((self.u32() as u64) << 32)
    }
    fn real(&mut self) -> f64 {
        const P: [f64; 15] = [
            0.0,
            1.0,
            -1.0,
            0.5,
            1e-3,
            1e-9,
            10.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e-300,
            2.0,
            100.0,
            0.01,
        ];
        match self.below(16) {
            15 => f64::from_bits(self.u64()),
            k => P[k],
        }
    }
    fn step(&mut self) -> f64 {
        const P: [f64; 10] = [1e-3, 1e-2, 5e-4, 0.1, 1e-4, 0.0, -1e-3, f64::NAN, f64::INFINITY, 1e300];
        P[self.below(P.len())]
    }
    fn int(&mut self) -> i32 {
        const P: [i32; 7] = [0, 1, -1, 2, 100, i32::MIN, i32::MAX];
        match self.below(8) {
            7 => self.u32() as i32,
            k => P[k],
        }
    }
    fn boolean(&mut self) -> fmi2Boolean {
        [fmi2False, fmi2True, 2, -1][self.below(4)]
    }
    fn text(&mut self) -> CString {
        const P: [&str; 6] = ["", "a", "%s%d%n", "r\u{e9}sum\u{e9}", "road.csv", "x;y\n\t"];
        CString::new(P[self.below(P.len())]).expect("no NUL")
    }
}

// ---------------------------------------------------------------------------
// The models: value references by type, from their model descriptions
// ---------------------------------------------------------------------------

struct ModelInfo {
    guid: CString,
    vrs: [Vec<u32>; 4], // Real, Integer, Boolean, String (Enumeration counts as Integer)
}

fn models() -> &'static [ModelInfo] {
    static M: OnceLock<Vec<ModelInfo>> = OnceLock::new();
    M.get_or_init(|| {
        MODELS
            .iter()
            .map(|r| {
                let m = md::parse(&(r.model_description)()).expect("our own modelDescription.xml parses");
                let mut vrs: [Vec<u32>; 4] = Default::default();
                for v in &m.model_variables {
                    let k = match v.var_type {
                        VarType::Real => 0,
                        VarType::Integer | VarType::Enumeration => 1,
                        VarType::Boolean => 2,
                        VarType::String => 3,
                    };
                    vrs[k].push(v.value_reference);
                }
                ModelInfo { guid: CString::new(m.guid).expect("GUID without NUL"), vrs }
            })
            .collect()
    })
}

// ---------------------------------------------------------------------------
// Callbacks: the C logger shim of the master, with a checking sink
// ---------------------------------------------------------------------------

/// Layout of `struct wheelroad_log_env` in src/master/logger_shim.c.
#[repr(C)]
struct LogEnv {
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

/// What the sink found wrong (a sink must not panic: it is called from C).
type Problems = Mutex<Vec<String>>;

extern "C" fn sink(user: *mut c_void, inst: *const c_char, status: c_int, cat: *const c_char, msg: *const c_char) {
    // SAFETY: `user` is the `Problems` kept alive by `Callbacks`.
    let problems = unsafe { &*(user as *const Problems) };
    let mut bad = Vec::new();
    if inst.is_null() || cat.is_null() || msg.is_null() {
        bad.push("the logger was called with a NULL string".to_string());
    } else {
        // SAFETY: non-NULL strings from the shim, NUL-terminated.
        let c = unsafe { CStr::from_ptr(cat) }.to_string_lossy();
        if !LOG_CATEGORIES.iter().any(|(n, _)| *n == c) {
            bad.push(format!("message logged under undeclared category {c:?}"));
        }
    }
    if !(0..=5).contains(&status) {
        bad.push(format!("message logged with status {status}"));
    }
    if !bad.is_empty() {
        if let Ok(mut p) = problems.lock() {
            p.extend(bad);
        }
    }
}

struct Callbacks {
    functions: fmi2CallbackFunctions,
    problems: Box<Problems>,
    _env: Box<LogEnv>,
}

impl Callbacks {
    fn new(with_logger: bool) -> Box<Callbacks> {
        let problems: Box<Problems> = Box::new(Mutex::new(Vec::new()));
        let mut env = Box::new(LogEnv { sink, user: &*problems as *const Problems as *mut c_void });
        let env_ptr: *mut LogEnv = &mut *env;
        let functions = fmi2CallbackFunctions {
            logger: if with_logger { Some(wheelroad_fmi2_logger) } else { None },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: env_ptr as *mut c_void,
        };
        Box::new(Callbacks { functions, problems, _env: env })
    }
    fn take_problems(&self) -> Vec<String> {
        self.problems.lock().map(|mut p| std::mem::take(&mut *p)).unwrap_or_default()
    }
}

// ---------------------------------------------------------------------------
// The harness's view of the instances
// ---------------------------------------------------------------------------

/// An FMU state this harness holds, with what the oracle knows of it.
struct Held {
    p: fmi2FMUstate,
    s: Option<S>, // None: deserialized from a mutated buffer (state unknown)
    t: Option<f64>,
    start: f64,
}

struct Live {
    c: fmi2Component,
    model: usize,
    s: S,
    /// The current communication point, when the oracle knows it.
    t: Option<f64>,
    start: f64,
    held: Vec<Held>,
    cb: Box<Callbacks>,
}

/// A serialized state kept for later fmi2DeSerializeFMUstate calls.
struct Blob {
    model: usize,
    bytes: Vec<u8>,
    s: S,
    t: Option<f64>,
    start: f64,
}

/// A violated property: the call sequence so far and what went wrong.
#[derive(Debug)]
pub struct Violation(pub String);

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

struct Run {
    live: Vec<Live>,
    blobs: Vec<Blob>,
    trace: Vec<String>,
    /// Readable, aligned memory that is not an FMU state (nor an instance).
    junk: Box<[u64; 16]>,
}

const MAX_LIVE: usize = 3;
const MAX_CALLS: usize = 200;
const MAX_BLOBS: usize = 6;

/// Runs the call sequence encoded by `data`; every instance and FMU state is
/// freed at the end. `Err` names the first violated property and the calls
/// that led to it.
pub fn run(data: &[u8]) -> Result<(), Violation> {
    let mut r =
        Run { live: Vec::new(), blobs: Vec::new(), trace: Vec::new(), junk: Box::new([0x5a5a_5a5a_5a5a_5a5a; 16]) };
    let mut inp = Input { d: data, i: 0 };
    let result = (|| {
        while !inp.done() && r.trace.len() < MAX_CALLS {
            r.step(&mut inp)?;
        }
        Ok(())
    })();
    let cleanup = r.cleanup();
    result.and(cleanup)
}

impl Run {
    fn fail(&self, msg: String) -> Violation {
        let n = self.trace.len();
        let from = n.saturating_sub(40);
        Violation(format!("{msg}\ncalls ({} in all, the last {}):\n  {}", n, n - from, self.trace[from..].join("\n  ")))
    }

    /// Checks a component call `func` on live instance `k` that returned
    /// `status`; `must_ok`: the standard (or this FMU's declared
    /// capabilities) fix the outcome of this allowed call as fmi2OK;
    /// `must_fail`: as "not fmi2OK". Updates the oracle state.
    fn check(
        &mut self,
        k: usize,
        func: &str,
        status: fmi2Status,
        must_ok: bool,
        must_fail: bool,
    ) -> Result<(), Violation> {
        let s = self.live[k].s;
        self.trace.push(format!("#{k} {func} in {s:?} -> {}", status_name(status)));
        let allowed = Oracle::allowed(func, s);
        let next = if !allowed {
            if status != fmi2Error {
                return Err(self.fail(format!(
                    "{func} is not allowed in state {s:?}: expected fmi2Error, got {}",
                    status_name(status)
                )));
            }
            S::Error
        } else {
            if !Oracle::may_return(func, status) {
                return Err(
                    self.fail(format!("{func} in state {s:?} returned {}, which it may not", status_name(status)))
                );
            }
            if must_ok && status != fmi2OK {
                return Err(
                    self.fail(format!("{func} in state {s:?} must return fmi2OK here, got {}", status_name(status)))
                );
            }
            if must_fail && status == fmi2OK {
                return Err(self.fail(format!("{func} in state {s:?} returned fmi2OK for a call it must refuse")));
            }
            Oracle::next(func, s, status)
        };
        self.live[k].s = next;
        self.agree(k)
    }

    /// The instance's own state agrees with the oracle's; its logger saw
    /// only declared categories.
    fn agree(&mut self, k: usize) -> Result<(), Violation> {
        let l = &self.live[k];
        // SAFETY: `c` is a live component returned by fmi2Instantiate.
        let inner = unsafe { Instance::from_ptr(l.c) }.map(|i| from_impl(i.state));
        let problems = l.cb.take_problems();
        if !problems.is_empty() {
            return Err(self.fail(format!("logger: {}", problems.join("; "))));
        }
        match inner {
            Some(x) if x == l.s => Ok(()),
            Some(x) => Err(self.fail(format!("the instance is in state {x:?}, the standard's table says {:?}", l.s))),
            None => Err(self.fail("a live component is no longer recognised as an instance".into())),
        }
    }

    fn pick_vrs(&self, inp: &mut Input, model: usize, ty: usize) -> (Vec<u32>, bool) {
        let n = inp.below(6);
        let info = &models()[model];
        let mut all_valid = true;
        let v = (0..n)
            .map(|_| match inp.below(8) {
                0 => {
                    all_valid = false;
                    inp.u32()
                }
                1 => {
                    let t = inp.below(4);
                    all_valid &= t == ty;
                    let l = &info.vrs[t];
                    if l.is_empty() {
                        all_valid = false;
                        u32::MAX
                    } else {
                        l[inp.below(l.len())]
                    }
                }
                _ => {
                    let l = &info.vrs[ty];
                    if l.is_empty() {
                        all_valid = false;
                        u32::MAX
                    } else {
                        l[inp.below(l.len())]
                    }
                }
            })
            .collect();
        (v, all_valid)
    }

    fn step(&mut self, inp: &mut Input) -> Result<(), Violation> {
        let op = inp.below(34);
        if self.live.is_empty() || op == 0 {
            return self.instantiate(inp);
        }
        let k = inp.below(self.live.len());
        let c = self.live[k].c;
        let model = self.live[k].model;
        let s = self.live[k].s;
        // SAFETY (every call below): `c` is live; every array is as long as
        // its size argument (NULL only with size 0); every FMU state passed
        // is NULL, held by this instance and not freed, or the harness's junk.
        unsafe {
            match op {
                1 => self.free_instance(k),
                2 => {
                    let (td, tol, start, sd, stop) = (inp.boolean(), inp.real(), inp.real(), inp.boolean(), inp.real());
                    let st = fmi2SetupExperiment(c, td, tol, start, sd, stop);
                    let valid = start.is_finite() && (sd == fmi2False || (stop.is_finite() && stop >= start));
                    self.check(k, "fmi2SetupExperiment", st, valid, false)?;
                    if st == fmi2OK && Oracle::allowed("fmi2SetupExperiment", s) {
                        self.live[k].start = start;
                    }
                    Ok(())
                }
                3 => {
                    let st = fmi2EnterInitializationMode(c);
                    self.check(k, "fmi2EnterInitializationMode", st, true, false)
                }
                4 => {
                    let st = fmi2ExitInitializationMode(c);
                    self.check(k, "fmi2ExitInitializationMode", st, false, false)?;
                    if st == fmi2OK && Oracle::allowed("fmi2ExitInitializationMode", s) {
                        self.live[k].t = Some(self.live[k].start);
                    }
                    Ok(())
                }
                5 => {
                    let st = fmi2Terminate(c);
                    self.check(k, "fmi2Terminate", st, true, false)
                }
                6 => {
                    let st = fmi2Reset(c);
                    self.check(k, "fmi2Reset", st, true, false)?;
                    if Oracle::allowed("fmi2Reset", s) {
                        self.live[k].t = None;
                        self.live[k].start = 0.0;
                    }
                    Ok(())
                }
                7 => {
                    let (vrs, valid) = self.pick_vrs(inp, model, 0);
                    let mut out = vec![f64::NAN; vrs.len()];
                    let (pv, po) = arrays(&vrs, &mut out);
                    let st = fmi2GetReal(c, pv, vrs.len(), po);
                    let sure = valid && matches!(s, S::StepComplete | S::StepFailed | S::Terminated);
                    self.check(k, "fmi2GetReal", st, sure, false)
                }
                8 => {
                    let (vrs, valid) = self.pick_vrs(inp, model, 1);
                    let mut out = vec![0; vrs.len()];
                    let (pv, po) = arrays(&vrs, &mut out);
                    let st = fmi2GetInteger(c, pv, vrs.len(), po);
                    let sure = valid && matches!(s, S::StepComplete | S::StepFailed | S::Terminated);
                    self.check(k, "fmi2GetInteger", st, sure, false)
                }
                9 => {
                    let (vrs, valid) = self.pick_vrs(inp, model, 2);
                    let mut out = vec![7; vrs.len()];
                    let (pv, po) = arrays(&vrs, &mut out);
                    let st = fmi2GetBoolean(c, pv, vrs.len(), po);
                    let sure = valid && matches!(s, S::StepComplete | S::StepFailed | S::Terminated);
                    self.check(k, "fmi2GetBoolean", st, sure, false)?;
                    if st == fmi2OK && out.iter().any(|b| *b != fmi2True && *b != fmi2False) {
                        return Err(self.fail(format!("fmi2GetBoolean returned non-fmi2Boolean values {out:?}")));
                    }
                    Ok(())
                }
                10 => {
                    let (vrs, valid) = self.pick_vrs(inp, model, 3);
                    let mut out: Vec<fmi2String> = vec![null(); vrs.len()];
                    let (pv, po) = arrays(&vrs, &mut out);
                    let st = fmi2GetString(c, pv, vrs.len(), po);
                    let sure = valid && matches!(s, S::StepComplete | S::StepFailed | S::Terminated);
                    self.check(k, "fmi2GetString", st, sure, false)?;
                    if st == fmi2OK {
                        for p in &out {
                            if p.is_null() {
                                return Err(self.fail("fmi2GetString returned fmi2OK and a NULL string".into()));
                            }
                            let _ = CStr::from_ptr(*p).to_bytes().len();
                        }
                    }
                    Ok(())
                }
                11 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 0);
                    let vals: Vec<f64> = vrs.iter().map(|_| inp.real()).collect();
                    let st = fmi2SetReal(c, ptr(&vrs), vrs.len(), ptr(&vals));
                    self.check(k, "fmi2SetReal", st, false, false)
                }
                12 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 1);
                    let vals: Vec<i32> = vrs.iter().map(|_| inp.int()).collect();
                    let st = fmi2SetInteger(c, ptr(&vrs), vrs.len(), ptr(&vals));
                    self.check(k, "fmi2SetInteger", st, false, false)
                }
                13 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 2);
                    let vals: Vec<fmi2Boolean> = vrs.iter().map(|_| inp.boolean()).collect();
                    let st = fmi2SetBoolean(c, ptr(&vrs), vrs.len(), ptr(&vals));
                    self.check(k, "fmi2SetBoolean", st, false, false)
                }
                14 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 3);
                    let texts: Vec<CString> = vrs.iter().map(|_| inp.text()).collect();
                    let ptrs: Vec<fmi2String> = texts.iter().map(|t| t.as_ptr()).collect();
                    let st = fmi2SetString(c, ptr(&vrs), vrs.len(), ptr(&ptrs));
                    self.check(k, "fmi2SetString", st, false, false)
                }
                15 => self.get_fmu_state(inp, k),
                16 => self.set_fmu_state(inp, k),
                17 => self.free_fmu_state(inp, k),
                18 => {
                    let (p, valid) = self.state_arg(inp, k);
                    let mut size = usize::MAX;
                    let st = fmi2SerializedFMUstateSize(c, p, &mut size);
                    self.check(k, "fmi2SerializedFMUstateSize", st, valid, !valid)?;
                    if st == fmi2OK && size == 0 {
                        return Err(self.fail("fmi2SerializedFMUstateSize: 0 bytes".into()));
                    }
                    Ok(())
                }
                19 => self.serialize(inp, k),
                20 => self.deserialize(inp, k),
                21 => {
                    let (unk, _) = self.pick_vrs(inp, model, 0);
                    let (known, _) = self.pick_vrs(inp, model, 0);
                    let dv: Vec<f64> = known.iter().map(|_| 1.0).collect();
                    let mut out = vec![0.0; unk.len()];
                    let st = fmi2GetDirectionalDerivative(
                        c,
                        ptr(&unk),
                        unk.len(),
                        ptr(&known),
                        known.len(),
                        ptr(&dv),
                        mut_ptr(&mut out),
                    );
                    // providesDirectionalDerivative="false": it must not pretend.
                    self.check(k, "fmi2GetDirectionalDerivative", st, false, true)
                }
                22 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 0);
                    let order: Vec<i32> = vrs.iter().map(|_| 1).collect();
                    let vals: Vec<f64> = vrs.iter().map(|_| inp.real()).collect();
                    let st = fmi2SetRealInputDerivatives(c, ptr(&vrs), vrs.len(), ptr(&order), ptr(&vals));
                    // canInterpolateInputs="false".
                    self.check(k, "fmi2SetRealInputDerivatives", st, false, !vrs.is_empty())
                }
                23 => {
                    let (vrs, _) = self.pick_vrs(inp, model, 0);
                    let order: Vec<i32> = vrs.iter().map(|_| 1).collect();
                    let mut vals = vec![0.0; vrs.len()];
                    let st = fmi2GetRealOutputDerivatives(c, ptr(&vrs), vrs.len(), ptr(&order), mut_ptr(&mut vals));
                    // maxOutputDerivativeOrder="0".
                    self.check(k, "fmi2GetRealOutputDerivatives", st, false, !vrs.is_empty())
                }
                24..=26 => self.do_step(inp, k),
                27 => {
                    let st = fmi2CancelStep(c);
                    self.check(k, "fmi2CancelStep", st, false, true)
                }
                28 => {
                    let kind = status_kind(inp);
                    let mut v: fmi2Status = -7;
                    let st = fmi2GetStatus(c, kind, &mut v);
                    self.check(k, "fmi2GetStatus", st, kind == fmi2DoStepStatus, false)
                }
                29 => {
                    let kind = status_kind(inp);
                    let mut v = f64::NAN;
                    let st = fmi2GetRealStatus(c, kind, &mut v);
                    self.check(k, "fmi2GetRealStatus", st, kind == fmi2LastSuccessfulTime, false)?;
                    if st == fmi2OK && s == S::StepComplete {
                        if let Some(t) = self.live[k].t {
                            if v.to_bits() != t.to_bits() {
                                return Err(self.fail(format!("fmi2LastSuccessfulTime is {v}, expected {t}")));
                            }
                        }
                    }
                    Ok(())
                }
                30 => {
                    let kind = status_kind(inp);
                    let mut v: fmi2Integer = 0;
                    let st = fmi2GetIntegerStatus(c, kind, &mut v);
                    self.check(k, "fmi2GetIntegerStatus", st, false, false)
                }
                31 => {
                    let kind = status_kind(inp);
                    let mut v: fmi2Boolean = 9;
                    let st = fmi2GetBooleanStatus(c, kind, &mut v);
                    self.check(k, "fmi2GetBooleanStatus", st, kind == fmi2Terminated, false)?;
                    if st == fmi2OK && v != fmi2True && v != fmi2False {
                        return Err(self.fail(format!("fmi2GetBooleanStatus returned {v}")));
                    }
                    Ok(())
                }
                32 => {
                    let kind = status_kind(inp);
                    let mut v: fmi2String = null();
                    let st = fmi2GetStringStatus(c, kind, &mut v);
                    self.check(k, "fmi2GetStringStatus", st, kind == fmi2PendingStatus, false)?;
                    if st == fmi2OK {
                        if v.is_null() {
                            return Err(self.fail("fmi2GetStringStatus returned fmi2OK and NULL".into()));
                        }
                        let _ = CStr::from_ptr(v).to_bytes().len();
                    }
                    Ok(())
                }
                _ => {
                    // fmi2SetDebugLogging, and the two functions without a component.
                    let n = inp.below(4);
                    let mut unknown = false;
                    let names: Vec<CString> = (0..n)
                        .map(|_| {
                            let j = inp.below(LOG_CATEGORIES.len() + 1);
                            match LOG_CATEGORIES.get(j) {
                                Some((name, _)) => CString::new(*name).expect("no NUL"),
                                None => {
                                    unknown = true;
                                    CString::new("logNoSuchCategory").expect("no NUL")
                                }
                            }
                        })
                        .collect();
                    let ptrs: Vec<fmi2String> = names.iter().map(|t| t.as_ptr()).collect();
                    let on = inp.boolean();
                    let st = fmi2SetDebugLogging(c, on, ptrs.len(), ptr(&ptrs));
                    self.check(k, "fmi2SetDebugLogging", st, !unknown, false)?;
                    let plat = CStr::from_ptr(fmi2GetTypesPlatform());
                    let ver = CStr::from_ptr(fmi2GetVersion());
                    if plat.to_bytes() != b"default" || ver.to_bytes() != b"2.0" {
                        return Err(self.fail(format!("fmi2GetTypesPlatform {plat:?}, fmi2GetVersion {ver:?}")));
                    }
                    Ok(())
                }
            }
        }
    }

    fn instantiate(&mut self, inp: &mut Input) -> Result<(), Violation> {
        let infos = models();
        let model = inp.below(infos.len());
        let mode = inp.below(16);
        let guid_mode = inp.below(8);
        let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").expect("no NUL");
        let guid: *const c_char = match guid_mode {
            0 => null(),
            1 => bad_guid.as_ptr(),
            _ => infos[model].guid.as_ptr(),
        };
        let name_i = inp.below(4);
        let name = CString::new(["fz", "", "%s %n", "inst\u{e9}"][name_i]).expect("no NUL");
        let res = ["file:///tmp/wheelroad%20fuzz/resources", "", "http://example.com/x", "file:///bad%zz", "file:/tmp"];
        let res_c = CString::new(res[inp.below(res.len())]).expect("no NUL");
        let res_p = if inp.below(6) == 0 { null() } else { res_c.as_ptr() };
        let fmu_type = if mode == 1 { fmi2ModelExchange } else { fmi2CoSimulation };
        let name_p = if mode == 2 { null() } else { name.as_ptr() };
        let cb = Callbacks::new(inp.below(4) != 0);
        let functions: *const fmi2CallbackFunctions = if mode == 3 { null() } else { &cb.functions };
        let logging = inp.boolean();
        if self.live.len() >= MAX_LIVE {
            // Free one first, so the number of live instances stays bounded.
            self.free_instance(0)?;
        }
        // SAFETY: every pointer is NULL or a NUL-terminated string / the callbacks, alive during the call.
        let c = unsafe { fmi2Instantiate(name_p, fmu_type, guid, res_p, functions, fmi2False, logging) };
        // An empty instanceName may be refused (the standard asks for a non-empty one).
        let valid = guid_mode >= 2 && mode > 3 && name_i != 1;
        self.trace.push(format!("fmi2Instantiate(model {model}, mode {mode}, guid {guid_mode}) -> {c:?}"));
        if valid && c.is_null() {
            return Err(self.fail("fmi2Instantiate with valid arguments returned NULL".into()));
        }
        if (guid_mode < 2 || (1..=3).contains(&mode)) && !c.is_null() {
            // Free it again so nothing leaks, then report.
            unsafe { fmi2FreeInstance(c) };
            return Err(self.fail("fmi2Instantiate with a bad argument returned an instance".into()));
        }
        if c.is_null() {
            let problems = cb.take_problems();
            if !problems.is_empty() {
                return Err(self.fail(format!("logger: {}", problems.join("; "))));
            }
            return Ok(());
        }
        self.live.push(Live { c, model, s: S::Instantiated, t: None, start: 0.0, held: Vec::new(), cb });
        self.agree(self.live.len() - 1)
    }

    /// Frees instance `k` (its FMU states first: they are this harness's
    /// to free while the instance lives).
    fn free_instance(&mut self, k: usize) -> Result<(), Violation> {
        let mut first = Ok(());
        while !self.live[k].held.is_empty() {
            if let Err(v) = self.free_held(k, 0) {
                // Reported below; the state is given up (leaked) so that the loop ends.
                self.live[k].held.remove(0);
                if first.is_ok() {
                    first = Err(v);
                }
            }
        }
        // The instance leaves the harness's list whatever happens (so that
        // cleanup ends); it is freed when the table allows it.
        let l = self.live.remove(k);
        if !Oracle::allowed("fmi2FreeInstance", l.s) {
            // Only after the oracle already failed (fatal, stepInProgress): leaked.
            let v = self.fail(format!("fmi2FreeInstance in state {:?}: the instance cannot be freed", l.s));
            return first.and(Err(v));
        }
        // SAFETY: `l.c` is live; it is not used again.
        unsafe { fmi2FreeInstance(l.c) };
        self.trace.push(format!("#{k} fmi2FreeInstance in {:?}", l.s));
        let problems = l.cb.take_problems();
        if !problems.is_empty() {
            let v = self.fail(format!("logger: {}", problems.join("; ")));
            return first.and(Err(v));
        }
        first
    }

    fn free_held(&mut self, k: usize, j: usize) -> Result<(), Violation> {
        let mut p = self.live[k].held[j].p;
        // SAFETY: `p` is held by instance `k` and not freed.
        let st = unsafe { fmi2FreeFMUstate(self.live[k].c, &mut p) };
        self.check(k, "fmi2FreeFMUstate", st, true, false)?;
        if st == fmi2OK {
            if !p.is_null() {
                return Err(self.fail("fmi2FreeFMUstate returned fmi2OK but did not set the state to NULL".into()));
            }
            self.live[k].held.remove(j);
            Ok(())
        } else {
            Err(self.fail("an FMU state could not be freed".into()))
        }
    }

    /// An FMU-state argument: a held state (valid), NULL or the junk block.
    fn state_arg(&self, inp: &mut Input, k: usize) -> (fmi2FMUstate, bool) {
        let held = &self.live[k].held;
        match inp.below(8) {
            0 => (null_mut(), false),
            1 => (self.junk.as_ptr() as fmi2FMUstate, false),
            _ if held.is_empty() => (null_mut(), false),
            _ => (held[inp.below(held.len())].p, true),
        }
    }

    fn get_fmu_state(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        let l = &self.live[k];
        let s = l.s;
        let reuse = if l.held.is_empty() || inp.below(3) == 0 { None } else { Some(inp.below(l.held.len())) };
        let mut p = reuse.map_or(null_mut(), |j| l.held[j].p);
        // SAFETY: `p` is NULL or held by this instance.
        let st = unsafe { fmi2GetFMUstate(l.c, &mut p) };
        self.check(k, "fmi2GetFMUstate", st, true, false)?;
        if st == fmi2OK {
            let rec = Held { p, s: Some(s), t: self.live[k].t, start: self.live[k].start };
            match reuse {
                Some(j) => {
                    if p != self.live[k].held[j].p {
                        return Err(self.fail("fmi2GetFMUstate replaced a given state by a new pointer".into()));
                    }
                    self.live[k].held[j] = rec;
                }
                None => {
                    if p.is_null() {
                        return Err(self.fail("fmi2GetFMUstate returned fmi2OK and NULL".into()));
                    }
                    self.live[k].held.push(rec);
                    if self.live[k].held.len() > 4 {
                        self.free_held(k, 0)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn set_fmu_state(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        let s = self.live[k].s;
        let held = &self.live[k].held;
        let j = match inp.below(8) {
            0 | 1 => None,
            _ if held.is_empty() => None,
            _ => Some(inp.below(held.len())),
        };
        let p = match j {
            Some(j) => held[j].p,
            None if inp.below(2) == 0 => null_mut(),
            None => self.junk.as_ptr() as fmi2FMUstate,
        };
        // SAFETY: `p` is held by this instance, NULL, or the junk block.
        let st = unsafe { fmi2SetFMUstate(self.live[k].c, p) };
        let allowed = Oracle::allowed("fmi2SetFMUstate", s);
        if !(allowed && st == fmi2OK) {
            return self.check(k, "fmi2SetFMUstate", st, j.is_some(), j.is_none());
        }
        let Some(j) = j else {
            return self.check(k, "fmi2SetFMUstate", st, false, true);
        };
        // Restored: the state, time and start time the FMU state was taken with.
        let h = &self.live[k].held[j];
        let (hs, ht, hstart) = (h.s, h.t, h.start);
        self.trace.push(format!("#{k} fmi2SetFMUstate in {s:?} -> fmi2OK (restores {hs:?})"));
        let l = &mut self.live[k];
        l.t = ht;
        l.start = hstart;
        l.s = match hs {
            Some(x) => x,
            None => {
                // Deserialized from a mutated buffer: the oracle does not know
                // the state, but it must be one an FMU state can be taken in.
                // SAFETY: live component.
                let x = unsafe { Instance::from_ptr(l.c) }.map(|i| from_impl(i.state)).unwrap_or(S::Fatal);
                if !Oracle::allowed("fmi2GetFMUstate", x) {
                    let msg = format!("fmi2SetFMUstate restored a deserialized state into {x:?}, a state no FMU state can be taken in");
                    l.s = x;
                    return Err(self.fail(msg));
                }
                x
            }
        };
        self.agree(k)
    }

    fn free_fmu_state(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        if self.live[k].held.is_empty() || inp.below(4) == 0 {
            // *FMUstate == NULL: nothing to free, fmi2OK.
            let mut p: fmi2FMUstate = null_mut();
            // SAFETY: a NULL state in a valid slot.
            let st = unsafe { fmi2FreeFMUstate(self.live[k].c, &mut p) };
            return self.check(k, "fmi2FreeFMUstate", st, true, false);
        }
        let j = inp.below(self.live[k].held.len());
        let s = self.live[k].s;
        if !Oracle::allowed("fmi2FreeFMUstate", s) {
            return Err(self.fail(format!("an FMU state is held in state {s:?}")));
        }
        self.free_held(k, j)
    }

    fn serialize(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        let (p, valid) = self.state_arg(inp, k);
        let c = self.live[k].c;
        let mut size = 0usize;
        // SAFETY: `p` is held, NULL or junk.
        let st = unsafe { fmi2SerializedFMUstateSize(c, p, &mut size) };
        self.check(k, "fmi2SerializedFMUstateSize", st, valid, !valid)?;
        if st != fmi2OK {
            return Ok(());
        }
        let short = inp.below(6) == 0 && size > 0;
        let n = if short { size - 1 - inp.below(size) } else { size };
        let mut buf = vec![0u8; n];
        // SAFETY: `buf` is `n` bytes long (its pointer is dangling-but-aligned only when n = 0, as allowed).
        let st = unsafe { fmi2SerializeFMUstate(c, p, buf.as_mut_ptr() as *mut fmi2Byte, n) };
        self.check(k, "fmi2SerializeFMUstate", st, !short, short)?;
        if st == fmi2OK {
            let h = self.live[k].held.iter().find(|h| h.p == p).expect("valid: a held state");
            if let Some(hs) = h.s {
                let blob = Blob { model: self.live[k].model, bytes: buf, s: hs, t: h.t, start: h.start };
                if self.blobs.len() >= MAX_BLOBS {
                    self.blobs.remove(0);
                }
                self.blobs.push(blob);
            }
        }
        Ok(())
    }

    fn deserialize(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        let model = self.live[k].model;
        // What the oracle knows of the source: (state, time, start time).
        let (mut bytes, source, same_model) = match self.blobs.len() {
            0 => (vec![inp.u8(); inp.below(64)], None, false),
            n => {
                let b = &self.blobs[inp.below(n)];
                (b.bytes.clone(), Some((b.s, b.t, b.start)), b.model == model)
            }
        };
        let exact = match inp.below(6) {
            0 if !bytes.is_empty() => {
                let i = inp.below(bytes.len());
                bytes[i] ^= 1 << inp.below(8);
                false
            }
            1 if !bytes.is_empty() => {
                bytes.truncate(inp.below(bytes.len()));
                false
            }
            2 => match state_field(&bytes) {
                // Overwrite the lifecycle-state field with another state's code.
                Some(at) => {
                    let v = 1u64 << inp.below(10);
                    bytes[at..at + 8].copy_from_slice(&v.to_le_bytes());
                    false
                }
                None => true,
            },
            3 => {
                bytes.push(inp.u8());
                false
            }
            _ => true,
        };
        let l = &self.live[k];
        let reuse = if l.held.is_empty() || inp.below(3) == 0 { None } else { Some(inp.below(l.held.len())) };
        let mut p = reuse.map_or(null_mut(), |j| l.held[j].p);
        let ptr_b = if bytes.is_empty() { null() } else { bytes.as_ptr() as *const fmi2Byte };
        // SAFETY: `bytes` is `bytes.len()` long; `p` NULL or held by this instance.
        let st = unsafe { fmi2DeSerializeFMUstate(l.c, ptr_b, bytes.len(), &mut p) };
        let sure_ok = exact && same_model && source.is_some();
        let sure_fail = !same_model || source.is_none();
        self.check(k, "fmi2DeSerializeFMUstate", st, sure_ok, sure_fail)?;
        if st == fmi2OK {
            let (hs, ht, hstart) = match source {
                Some((hs, ht, hstart)) if exact => (Some(hs), ht, hstart),
                // Mutated: state and times unknown to the oracle.
                _ => (None, None, f64::NAN),
            };
            let h = Held { p, s: hs, t: ht, start: hstart };
            match reuse {
                Some(j) => self.live[k].held[j] = h,
                None => {
                    self.live[k].held.push(h);
                    if self.live[k].held.len() > 4 {
                        self.free_held(k, 0)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn do_step(&mut self, inp: &mut Input, k: usize) -> Result<(), Violation> {
        let l = &self.live[k];
        let (c, s) = (l.c, l.s);
        let known = l.t;
        let t = match (inp.below(6), known) {
            (0, _) | (_, None) => inp.real(),
            (_, Some(t)) => t,
        };
        let h = inp.step();
        let no_set = inp.boolean();
        // SAFETY: live component.
        let st = unsafe { fmi2DoStep(c, t, h, no_set) };
        let mismatch = match known {
            Some(k0) => !(t - k0).abs().le(&(1e-6 * k0.abs().max(1.0))),
            None => false,
        };
        let bad = !(h.is_finite() && h > 0.0 && t.is_finite()) || mismatch;
        self.check(k, "fmi2DoStep", st, false, bad)?;
        if Oracle::allowed("fmi2DoStep", s) {
            self.live[k].t = if st == fmi2OK { Some(t + h) } else { None };
        }
        Ok(())
    }

    fn cleanup(&mut self) -> Result<(), Violation> {
        let mut first = Ok(());
        while !self.live.is_empty() {
            let r = self.free_instance(0);
            if first.is_ok() {
                first = r;
            }
        }
        first
    }
}

/// Where the lifecycle-state u64 lies in a serialized state (after the
/// 16-byte magic, the format u64 and three length-prefixed strings).
pub fn state_field(b: &[u8]) -> Option<usize> {
    let mut at = 16 + 8;
    for _ in 0..3 {
        let len = u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?) as usize;
        at = at.checked_add(8)?.checked_add(len)?;
    }
    (at + 8 <= b.len()).then_some(at)
}

fn status_kind(inp: &mut Input) -> fmi2StatusKind {
    match inp.below(6) {
        4 => -1,
        5 => 1000,
        k => k as fmi2StatusKind,
    }
}

/// Pointer to the elements, NULL when empty (allowed with size 0).
fn ptr<T>(v: &[T]) -> *const T {
    if v.is_empty() {
        null()
    } else {
        v.as_ptr()
    }
}

fn mut_ptr<T>(v: &mut [T]) -> *mut T {
    if v.is_empty() {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

fn arrays<T>(vrs: &[u32], out: &mut [T]) -> (*const u32, *mut T) {
    (ptr(vrs), mut_ptr(out))
}
