//! One FMU instance (RAII). `Drop` calls fmi2FreeInstance exactly once; the
//! library stays loaded while any instance holds its `Arc<Binding>`; the
//! logger environment and sink live in the instance, so they outlive the C
//! component. Every call checks the returned fmi2Status: fmi2Error,
//! fmi2Fatal (and fmi2Discard or fmi2Pending outside doStep) become
//! [`MasterError::Call`] carrying the lines the FMU logged during the call.

use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr;
use std::sync::Arc;

use super::archive::Fmu;
use super::error::MasterError;
use super::library::{c_string, Binding, Fmi2Functions};
use super::logger::{self, LogEnv, LogRecord, LogSink};
use super::md::{ModelDescription, ScalarVariable, Value, VarType};
use crate::fmi2::types::*;

/// How to instantiate, beyond the binding and the instance name.
#[derive(Debug, Clone, Default)]
pub struct InstanceOptions {
    pub guid: String,
    /// `file:///…/resources`; `None` passes NULL.
    pub resource_uri: Option<String>,
    pub visible: bool,
    pub logging_on: bool,
    /// Echo log records with at least this status (0 OK … 4 Fatal) to stderr.
    pub echo_min_status: Option<i32>,
    /// Needed for `set_by_name` / `get_by_name`.
    pub model_description: Option<Arc<ModelDescription>>,
}

/// The outcome of a doStep that did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    /// fmi2OK or fmi2Warning.
    Ok,
    /// fmi2Discard: see [`Instance::last_successful_time`] and [`Instance::terminated`].
    Discard,
}

/// A live FMU instance.
pub struct Instance {
    component: fmi2Component,
    name: String,
    md: Option<Arc<ModelDescription>>,
    sink: Arc<LogSink>,
    // Boxed so their addresses are stable for the FMU (which may keep the
    // callbacks pointer and the environment until fmi2FreeInstance).
    _callbacks: Box<fmi2CallbackFunctions>,
    _env: Box<LogEnv>,
    binding: Arc<Binding>,
}

// SAFETY: an FMI 2.0 instance may be used from any one thread at a time (the
// standard forbids only concurrent calls on one instance). `Instance` is not
// `Sync`, so `&self` methods cannot run concurrently.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance").field("name", &self.name).field("library", &self.binding.path()).finish()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.component.is_null() {
            // SAFETY: component came from this binding's fmi2Instantiate and
            // is freed once; the binding (field) is dropped only afterwards.
            unsafe { (self.binding.functions().fmi2FreeInstance)(self.component) };
            self.component = ptr::null_mut();
        }
    }
}

fn cstring(what: &str, s: &str) -> Result<CString, MasterError> {
    CString::new(s).map_err(|_| MasterError::Argument(format!("{what} contains a NUL byte: {s:?}")))
}

impl Instance {
    /// Instantiates `fmu` (GUID from its XML, its resources URI) with the
    /// shared binding of the FMU.
    pub fn new(fmu: &Fmu, instance_name: &str, logging_on: bool) -> Result<Instance, MasterError> {
        let md = fmu.model_description_arc().clone();
        let opts = InstanceOptions {
            guid: md.guid.clone(),
            resource_uri: Some(fmu.resource_uri()),
            logging_on,
            model_description: Some(md),
            ..Default::default()
        };
        Instance::with_binding(&fmu.binding()?, instance_name, opts)
    }

    /// Instantiates directly from a binding (e.g. a library given by path).
    pub fn with_binding(
        binding: &Arc<Binding>,
        instance_name: &str,
        opts: InstanceOptions,
    ) -> Result<Instance, MasterError> {
        let name_c = cstring("instance name", instance_name)?;
        let guid_c = cstring("GUID", &opts.guid)?;
        let res_c = opts.resource_uri.as_deref().map(|r| cstring("resource URI", r)).transpose()?;
        let sink = LogSink::new(opts.echo_min_status);
        let mut env = logger::new_env(&sink);
        let callbacks = Box::new(logger::callbacks(&mut env));
        let f = binding.functions();
        // SAFETY: all pointers are valid NUL-terminated strings or NULL; the
        // callbacks and env are boxed and owned by the Instance built below
        // (or dropped here after a NULL result, when no instance exists).
        let component = unsafe {
            (f.fmi2Instantiate)(
                name_c.as_ptr(),
                fmi2CoSimulation,
                guid_c.as_ptr(),
                res_c.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                opts.visible as fmi2Boolean,
                opts.logging_on as fmi2Boolean,
            )
        };
        if component.is_null() {
            return Err(MasterError::Instantiate { instance: instance_name.to_owned(), log: sink.records() });
        }
        Ok(Instance {
            component,
            name: instance_name.to_owned(),
            md: opts.model_description,
            sink,
            _callbacks: callbacks,
            _env: env,
            binding: binding.clone(),
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The raw component pointer, for direct C calls through [`Instance::functions`].
    pub fn component(&self) -> fmi2Component {
        self.component
    }

    /// The raw function pointers of this instance's library.
    pub fn functions(&self) -> &Fmi2Functions {
        self.binding.functions()
    }

    pub fn binding(&self) -> &Arc<Binding> {
        &self.binding
    }

    pub fn model_description(&self) -> Option<&ModelDescription> {
        self.md.as_deref()
    }

    /// Everything the FMU has logged for this instance so far.
    pub fn logs(&self) -> Vec<LogRecord> {
        self.sink.records()
    }

    pub fn log_sink(&self) -> &Arc<LogSink> {
        &self.sink
    }

    /// Runs one C call and maps its status. `allow_discard`: only doStep.
    fn call(
        &self,
        function: &'static str,
        allow_discard: bool,
        f: impl FnOnce(&Fmi2Functions, fmi2Component) -> fmi2Status,
    ) -> Result<StepStatus, MasterError> {
        let mark = self.sink.len();
        let status = f(self.binding.functions(), self.component);
        match status {
            s if s == fmi2OK || s == fmi2Warning => Ok(StepStatus::Ok),
            s if s == fmi2Discard && allow_discard => Ok(StepStatus::Discard),
            _ => Err(MasterError::Call { function, status, log: self.sink.since(mark) }),
        }
    }

    fn call0(
        &self,
        function: &'static str,
        f: impl FnOnce(&Fmi2Functions, fmi2Component) -> fmi2Status,
    ) -> Result<(), MasterError> {
        self.call(function, false, f).map(|_| ())
    }

    fn check_len(what: &str, a: usize, b: usize) -> Result<(), MasterError> {
        if a != b {
            return Err(MasterError::Argument(format!("{what}: {a} value references but {b} values")));
        }
        Ok(())
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<(), MasterError> {
        let cs = categories.iter().map(|c| cstring("category", c)).collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: ptrs point into `cs`, alive for the call.
        self.call0("fmi2SetDebugLogging", |f, c| unsafe {
            (f.fmi2SetDebugLogging)(c, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr())
        })
    }

    /// fmi2SetupExperiment without tolerance.
    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<(), MasterError> {
        self.setup_experiment_with(None, start, stop)
    }

    pub fn setup_experiment_with(
        &self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), MasterError> {
        // SAFETY: plain values.
        self.call0("fmi2SetupExperiment", |f, c| unsafe {
            (f.fmi2SetupExperiment)(
                c,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        })
    }

    pub fn enter_initialization_mode(&self) -> Result<(), MasterError> {
        // SAFETY: valid component.
        self.call0("fmi2EnterInitializationMode", |f, c| unsafe { (f.fmi2EnterInitializationMode)(c) })
    }

    pub fn exit_initialization_mode(&self) -> Result<(), MasterError> {
        // SAFETY: valid component.
        self.call0("fmi2ExitInitializationMode", |f, c| unsafe { (f.fmi2ExitInitializationMode)(c) })
    }

    pub fn terminate(&self) -> Result<(), MasterError> {
        // SAFETY: valid component.
        self.call0("fmi2Terminate", |f, c| unsafe { (f.fmi2Terminate)(c) })
    }

    pub fn reset(&self) -> Result<(), MasterError> {
        // SAFETY: valid component.
        self.call0("fmi2Reset", |f, c| unsafe { (f.fmi2Reset)(c) })
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Result<(), MasterError> {
        Self::check_len("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2SetReal", |f, c| unsafe { (f.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    pub fn get_real(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), MasterError> {
        Self::check_len("fmi2GetReal", vrs.len(), values.len())?;
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2GetReal", |f, c| unsafe { (f.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) })
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Result<(), MasterError> {
        Self::check_len("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2SetInteger", |f, c| unsafe { (f.fmi2SetInteger)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    pub fn get_integer(&self, vrs: &[u32], values: &mut [i32]) -> Result<(), MasterError> {
        Self::check_len("fmi2GetInteger", vrs.len(), values.len())?;
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2GetInteger", |f, c| unsafe {
            (f.fmi2GetInteger)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Result<(), MasterError> {
        Self::check_len("fmi2SetBoolean", vrs.len(), values.len())?;
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| if b { fmi2True } else { fmi2False }).collect();
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2SetBoolean", |f, c| unsafe { (f.fmi2SetBoolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr()) })
    }

    pub fn get_boolean(&self, vrs: &[u32], values: &mut [bool]) -> Result<(), MasterError> {
        Self::check_len("fmi2GetBoolean", vrs.len(), values.len())?;
        let mut raw = vec![fmi2False; vrs.len()];
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2GetBoolean", |f, c| unsafe {
            (f.fmi2GetBoolean)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        })?;
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r != fmi2False;
        }
        Ok(())
    }

    pub fn set_string(&self, vrs: &[u32], values: &[&str]) -> Result<(), MasterError> {
        Self::check_len("fmi2SetString", vrs.len(), values.len())?;
        let cs = values.iter().map(|s| cstring("string value", s)).collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: ptrs point into `cs`, alive for the call.
        self.call0("fmi2SetString", |f, c| unsafe { (f.fmi2SetString)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) })
    }

    /// Copies the strings at once (the FMU's pointers are only valid until its next call).
    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, MasterError> {
        let mut ptrs: Vec<fmi2String> = vec![ptr::null(); vrs.len()];
        // SAFETY: both slices have vrs.len() elements.
        self.call0("fmi2GetString", |f, c| unsafe {
            (f.fmi2GetString)(c, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr())
        })?;
        // SAFETY: the FMU returned NUL-terminated strings or NULL.
        Ok(ptrs.into_iter().map(|p| unsafe { c_string(p) }).collect())
    }

    /// fmi2DoStep with noSetFMUStatePriorToCurrentPoint = true (as fmpy).
    pub fn do_step(&self, t: f64, h: f64) -> Result<StepStatus, MasterError> {
        // SAFETY: plain values.
        self.call("fmi2DoStep", true, |f, c| unsafe { (f.fmi2DoStep)(c, t, h, fmi2True) })
    }

    pub fn cancel_step(&self) -> Result<(), MasterError> {
        // SAFETY: valid component.
        self.call0("fmi2CancelStep", |f, c| unsafe { (f.fmi2CancelStep)(c) })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, MasterError> {
        let mut t = 0.0;
        // SAFETY: t is a valid out pointer.
        self.call0("fmi2GetRealStatus", |f, c| unsafe { (f.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut t) })?;
        Ok(t)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&self) -> Result<bool, MasterError> {
        let mut b = fmi2False;
        // SAFETY: b is a valid out pointer.
        self.call0("fmi2GetBooleanStatus", |f, c| unsafe { (f.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut b) })?;
        Ok(b != fmi2False)
    }

    /// fmi2GetStatus(fmi2DoStepStatus).
    pub fn do_step_status(&self) -> Result<i32, MasterError> {
        let mut s = fmi2OK;
        // SAFETY: s is a valid out pointer.
        self.call0("fmi2GetStatus", |f, c| unsafe { (f.fmi2GetStatus)(c, fmi2DoStepStatus, &mut s) })?;
        Ok(s)
    }

    // --- FMU state ---------------------------------------------------------

    /// fmi2GetFMUstate into a new state.
    pub fn get_fmu_state(&self) -> Result<FmuState<'_>, MasterError> {
        let mut p: fmi2FMUstate = ptr::null_mut();
        // SAFETY: p is a valid out pointer (NULL asks for a new state).
        self.call0("fmi2GetFMUstate", |f, c| unsafe { (f.fmi2GetFMUstate)(c, &mut p) })?;
        self.wrap_state(p, "fmi2GetFMUstate")
    }

    /// fmi2GetFMUstate overwriting an existing state.
    pub fn update_fmu_state(&self, state: &mut FmuState<'_>) -> Result<(), MasterError> {
        self.own(state)?;
        let mut p = state.ptr;
        // SAFETY: p is a state of this instance.
        let r = self.call0("fmi2GetFMUstate", |f, c| unsafe { (f.fmi2GetFMUstate)(c, &mut p) });
        state.ptr = p;
        r
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&self, state: &FmuState<'_>) -> Result<(), MasterError> {
        self.own(state)?;
        // SAFETY: a state of this instance.
        self.call0("fmi2SetFMUstate", |f, c| unsafe { (f.fmi2SetFMUstate)(c, state.ptr) })
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize_state(&self, state: &FmuState<'_>) -> Result<Vec<u8>, MasterError> {
        self.own(state)?;
        let mut size = 0usize;
        // SAFETY: a state of this instance; size is a valid out pointer.
        self.call0("fmi2SerializedFMUstateSize", |f, c| unsafe {
            (f.fmi2SerializedFMUstateSize)(c, state.ptr, &mut size)
        })?;
        let mut buf = vec![0u8; size];
        // SAFETY: buf has `size` bytes.
        self.call0("fmi2SerializeFMUstate", |f, c| unsafe {
            (f.fmi2SerializeFMUstate)(c, state.ptr, buf.as_mut_ptr() as *mut fmi2Byte, size)
        })?;
        Ok(buf)
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState<'_>, MasterError> {
        let mut p: fmi2FMUstate = ptr::null_mut();
        // SAFETY: bytes is valid for its length; p a valid out pointer.
        self.call0("fmi2DeSerializeFMUstate", |f, c| unsafe {
            (f.fmi2DeSerializeFMUstate)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut p)
        })?;
        self.wrap_state(p, "fmi2DeSerializeFMUstate")
    }

    fn wrap_state(&self, p: fmi2FMUstate, function: &'static str) -> Result<FmuState<'_>, MasterError> {
        if p.is_null() {
            return Err(MasterError::Call {
                function,
                status: fmi2OK,
                log: vec![LogRecord {
                    instance: self.name.clone(),
                    status: fmi2Error,
                    category: "master".into(),
                    message: format!("{function} returned fmi2OK but no state (NULL)"),
                }],
            });
        }
        Ok(FmuState { instance: self, ptr: p })
    }

    fn own(&self, state: &FmuState<'_>) -> Result<(), MasterError> {
        if !ptr::eq(state.instance, self) {
            return Err(MasterError::Argument("the FMU state belongs to another instance".into()));
        }
        Ok(())
    }

    // --- by name -----------------------------------------------------------

    fn variable(&self, name: &str) -> Result<(&ModelDescription, &ScalarVariable), MasterError> {
        let md = self
            .md
            .as_deref()
            .ok_or_else(|| MasterError::Argument("access by name needs the model description".into()))?;
        let v = md.variable_by_name(name).ok_or_else(|| MasterError::UnknownVariable(name.to_owned()))?;
        Ok((md, v))
    }

    /// Sets one variable by name, converting `value` to its type (see [`coerce`]).
    pub fn set_by_name(&self, name: &str, value: Value) -> Result<(), MasterError> {
        let (md, var) = self.variable(name)?;
        let vr = [var.value_reference];
        match coerce(md, var, &value)? {
            Value::Real(x) => self.set_real(&vr, &[x]),
            Value::Integer(i) => self.set_integer(&vr, &[i]),
            Value::Boolean(b) => self.set_boolean(&vr, &[b]),
            Value::String(s) => self.set_string(&vr, &[&s]),
        }
    }

    /// Gets one variable by name (an Enumeration as its Integer value).
    pub fn get_by_name(&self, name: &str) -> Result<Value, MasterError> {
        let (_, var) = self.variable(name)?;
        let vr = [var.value_reference];
        Ok(match var.var_type {
            VarType::Real => {
                let mut v = [0.0];
                self.get_real(&vr, &mut v)?;
                Value::Real(v[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut v = [0];
                self.get_integer(&vr, &mut v)?;
                Value::Integer(v[0])
            }
            VarType::Boolean => {
                let mut v = [false];
                self.get_boolean(&vr, &mut v)?;
                Value::Boolean(v[0])
            }
            VarType::String => Value::String(self.get_string(&vr)?.remove(0)),
        })
    }
}

/// Converts `value` to the type of `var`:
/// Real ← Real, Integer, numeric text; Integer ← Integer, integral Real,
/// integer text; Enumeration ← item value (Integer, integral Real, text) or
/// item name; Boolean ← Boolean, 0/1, "true"/"false"/"1"/"0"; String ← String.
pub fn coerce(md: &ModelDescription, var: &ScalarVariable, value: &Value) -> Result<Value, MasterError> {
    let bad = |reason: String| MasterError::BadValue { name: var.name.clone(), reason };
    let integral = |x: f64| -> Result<i32, MasterError> {
        if x.fract() == 0.0 && x >= i32::MIN as f64 && x <= i32::MAX as f64 {
            Ok(x as i32)
        } else {
            Err(bad(format!("{x:?} is not a 32-bit integer")))
        }
    };
    let v = match (var.var_type, value) {
        (VarType::Real, Value::Real(x)) => Value::Real(*x),
        (VarType::Real, Value::Integer(i)) => Value::Real(f64::from(*i)),
        (VarType::Real, Value::String(s)) => {
            Value::Real(s.trim().parse().map_err(|_| bad(format!("{s:?} is not a number")))?)
        }
        (VarType::Integer, Value::Integer(i)) => Value::Integer(*i),
        (VarType::Integer, Value::Real(x)) => Value::Integer(integral(*x)?),
        (VarType::Integer, Value::String(s)) => {
            Value::Integer(s.trim().parse().map_err(|_| bad(format!("{s:?} is not a 32-bit integer")))?)
        }
        (VarType::Enumeration, v) => {
            let items = md.enumeration_items(var).unwrap_or(&[]);
            let n = match v {
                Value::Integer(i) => *i,
                Value::Real(x) => integral(*x)?,
                Value::String(s) => match items.iter().find(|it| it.name == s.trim()) {
                    Some(it) => it.value,
                    None => s.trim().parse().map_err(|_| {
                        let names: Vec<&str> = items.iter().map(|i| i.name.as_str()).collect();
                        bad(format!("{s:?} is not one of {}", names.join(", ")))
                    })?,
                },
                Value::Boolean(_) => return Err(bad("a Boolean cannot set an Enumeration".into())),
            };
            if !items.is_empty() && !items.iter().any(|it| it.value == n) {
                let all: Vec<String> = items.iter().map(|i| format!("{}={}", i.name, i.value)).collect();
                return Err(bad(format!(
                    "{n} is not an item of {} ({})",
                    var.declared_type.as_deref().unwrap_or("?"),
                    all.join(", ")
                )));
            }
            Value::Integer(n)
        }
        (VarType::Boolean, Value::Boolean(b)) => Value::Boolean(*b),
        (VarType::Boolean, Value::Integer(i)) if *i == 0 || *i == 1 => Value::Boolean(*i == 1),
        (VarType::Boolean, Value::Real(x)) if *x == 0.0 || *x == 1.0 => Value::Boolean(*x == 1.0),
        (VarType::Boolean, Value::String(s)) => match s.trim() {
            "true" | "1" => Value::Boolean(true),
            "false" | "0" => Value::Boolean(false),
            _ => return Err(bad(format!("{s:?} is not a Boolean (true/false)"))),
        },
        (VarType::String, Value::String(s)) => Value::String(s.clone()),
        (t, v) => return Err(bad(format!("cannot set a {} variable from {v}", t.name()))),
    };
    Ok(v)
}

/// An FMU state (fmi2FMUstate) of one instance, freed with fmi2FreeFMUstate
/// on drop (or by [`FmuState::free`], which reports the status).
pub struct FmuState<'a> {
    instance: &'a Instance,
    ptr: fmi2FMUstate,
}

impl FmuState<'_> {
    /// The raw pointer (owned by this handle).
    pub fn as_ptr(&self) -> fmi2FMUstate {
        self.ptr
    }

    /// Frees the state now and reports the status.
    pub fn free(mut self) -> Result<(), MasterError> {
        let r = self.free_inner();
        std::mem::forget(self);
        r
    }

    fn free_inner(&mut self) -> Result<(), MasterError> {
        if self.ptr.is_null() {
            return Ok(());
        }
        let mut p = self.ptr;
        self.ptr = ptr::null_mut();
        // SAFETY: a state of this instance, freed once.
        self.instance.call0("fmi2FreeFMUstate", |f, c| unsafe { (f.fmi2FreeFMUstate)(c, &mut p) })
    }
}

impl Drop for FmuState<'_> {
    fn drop(&mut self) {
        let _ = self.free_inner();
    }
}
