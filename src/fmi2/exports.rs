//! The 34 exported functions of the FMI 2.0 Co-Simulation interface, with the
//! standard's exact C names and signatures (fmi2Functions.h). Each is a shim:
//! check the pointers and the state, call a safe method of [`Instance`]
//! inside `catch_unwind`, map the result to an fmi2Status and a log line. No
//! panic crosses this boundary (a caught one is reported as fmi2Fatal).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{c_str_lossy, emit, mask, Fail, Instance, Res, Snapshot, State};
use super::types::*;

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// The common body of every instance function: the hot path is a pointer
/// check, a state check and the call; failures are handled out of line.
#[inline(always)]
unsafe fn with_instance(
    c: fmi2Component,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> Res,
) -> fmi2Status {
    let Some(inst) = Instance::from_ptr(c) else {
        return fmi2Error; // NULL or not an instance of this library: nobody to log to.
    };
    let inst_ptr: *mut Instance = inst;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *inst_ptr;
        if inst.logs_calls() {
            inst.log_call(func);
        }
        inst.enter(func, allowed)?;
        f(inst)
    }));
    match result {
        Ok(Ok(())) => fmi2OK,
        other => failed(inst_ptr, func, other),
    }
}

/// The hot path of a per-step call (fmi2SetReal, fmi2GetReal): `f` does
/// the whole call and returns true, or returns false having changed
/// nothing, and the caller takes the full path, which checks, logs and
/// reports. `None` also for a pointer that is not an instance (the full path
/// answers it). A panic is caught and reported as by [`with_instance`].
#[inline(always)]
unsafe fn hot_path(c: fmi2Component, func: &'static str, f: impl FnOnce(&mut Instance) -> bool) -> Option<fmi2Status> {
    let inst: *mut Instance = Instance::from_ptr(c)?;
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(true) => Some(fmi2OK),
        Ok(false) => None,
        Err(p) => Some(failed(inst, func, Err(p))),
    }
}

/// The arrays of a hot-path call: non-NULL and of a length a plan can have
/// (so that no size can overflow); anything else takes the full path.
#[inline(always)]
unsafe fn hot_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    (!p.is_null() && n > 0 && n <= HOT_MAX_LEN).then(|| std::slice::from_raw_parts(p, n))
}
#[inline(always)]
unsafe fn hot_slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    (!p.is_null() && n > 0 && n <= HOT_MAX_LEN).then(|| std::slice::from_raw_parts_mut(p, n))
}
/// The longest list the hot path takes (the longest a plan holds).
const HOT_MAX_LEN: usize = super::erased::PLAN_MAX_LEN;

/// Logs a failure (or a caught panic) and moves the instance to the error
/// or fatal state; returns the status to report.
#[cold]
#[inline(never)]
unsafe fn failed(inst_ptr: *mut Instance, func: &'static str, result: std::thread::Result<Res>) -> fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *inst_ptr;
        match result {
            Ok(Ok(())) => fmi2OK,
            Ok(Err(fail)) => {
                inst.log_failure(&fail);
                inst.after_failure(fail.status());
                fail.status()
            }
            Err(p) => {
                inst.state = State::Fatal;
                let fail = Fail::new(fmi2Fatal, format!("{func}: internal error: {}", panic_text(&*p)));
                inst.log_failure(&fail);
                fmi2Fatal
            }
        }
    }));
    outcome.unwrap_or(fmi2Fatal)
}

/// A slice from a C array; NULL is allowed only when `n` is 0.
#[inline(always)]
unsafe fn slice<'a, T>(func: &str, what: &str, p: *const T, n: usize) -> Res<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return Err(bad_array(func, what, p.is_null(), n));
    }
    Ok(std::slice::from_raw_parts(p, n))
}

#[inline(always)]
unsafe fn slice_mut<'a, T>(func: &str, what: &str, p: *mut T, n: usize) -> Res<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return Err(bad_array(func, what, p.is_null(), n));
    }
    Ok(std::slice::from_raw_parts_mut(p, n))
}

#[cold]
fn bad_array(func: &str, what: &str, null: bool, n: usize) -> Fail {
    if null {
        Fail::error(format!("{func}: {what} is NULL (n = {n})"))
    } else {
        Fail::error(format!("{func}: n = {n} is too large"))
    }
}

unsafe fn out_ptr<'a, T>(func: &str, what: &str, p: *mut T) -> Res<&'a mut T> {
    if p.is_null() {
        Err(Fail::error(format!("{func}: {what} is NULL")))
    } else {
        Ok(&mut *p)
    }
}

/// The FMU state behind `p`, or an error naming `what` (e.g. "FMUstate is NULL or not a state of
/// this FMU").
unsafe fn snapshot<'a>(func: &str, what: &str, p: fmi2FMUstate) -> Res<&'a mut Snapshot> {
    Snapshot::from_ptr(p).ok_or_else(|| Fail::error(format!("{func}: {what}")))
}

/// Hands `snap` to the importer through `*slot`: a new FMU state when `*slot` is NULL, else
/// written over the state of this FMU that `*slot` holds.
unsafe fn store_snapshot(func: &str, slot: &mut fmi2FMUstate, snap: Snapshot) -> Res {
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
    } else {
        *snapshot(func, "*FMUstate is neither NULL nor a state of this FMU", *slot)? = snap;
    }
    Ok(())
}

/// An exported `fmi2Get<Type>` or `fmi2Set<Type>` without a hot path: the C signature (`value`
/// of pointer type `$ptr`), the instance and state check ([`with_instance`], state mask `$mask`),
/// the two arrays checked (`vr` by [`slice`], `value` by `$slice`: [`slice`] or [`slice_mut`]),
/// then `$body` with the function's name, the instance, the value references and the values bound.
macro_rules! values_fn {
    ($name:ident, $ptr:ty, $mask:ident, $slice:ident, |$f:ident, $inst:ident, $vrs:ident, $vals:ident| $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: $ptr,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            with_instance(c, F, mask::$mask, |$inst| {
                let $f = F;
                let $vrs = slice(F, "vr", vr, nvr)?;
                let $vals = $slice(F, "value", value, nvr)?;
                $body
            })
        }
    };
}

/// An exported `fmi2Get<Type>Status`: the C signature, the instance and state check, the output
/// pointer checked ([`out_ptr`]), then `$body` with the function's name, the instance, the
/// status kind and the output bound.
macro_rules! status_fn {
    ($name:ident, $t:ty, |$f:ident, $inst:ident, $s:ident, $out:ident| $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $t) -> fmi2Status {
            const F: &str = stringify!($name);
            with_instance(c, F, mask::GET_STATUS, |$inst| {
                let ($f, $s) = (F, s);
                let $out = out_ptr(F, "value", value)?;
                $body
            })
        }
    };
}

// ---------------------------------------------------------------------------
// Inquire platform and version number of the header files
// ---------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr() as *const c_char
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", mask::SET_DEBUG_LOGGING, |inst| {
        let cats = slice("fmi2SetDebugLogging", "categories", categories, nCategories)?;
        let mut names = Vec::with_capacity(cats.len());
        for (i, p) in cats.iter().enumerate() {
            names.push(
                c_str_lossy(*p).ok_or_else(|| Fail::error(format!("fmi2SetDebugLogging: categories[{i}] is NULL")))?,
            );
        }
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

// ---------------------------------------------------------------------------
// Creation and destruction of FMU instances
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let cb = *functions;
        let name = c_str_lossy(instanceName);
        let label = name.clone().unwrap_or_else(|| "?".into());
        let label_c = std::ffi::CString::new(label.replace('\0', " ")).unwrap_or_default();
        let fail = |msg: &str| {
            emit(cb.logger, cb.componentEnvironment, &label_c, fmi2Error, "logStatusError", msg);
            std::ptr::null_mut()
        };
        let Some(name) = name else { return fail("fmi2Instantiate: instanceName is NULL") };
        let Some(guid) = c_str_lossy(fmuGUID) else { return fail("fmi2Instantiate: fmuGUID is NULL") };
        let res = c_str_lossy(fmuResourceLocation);
        let entries: Vec<&super::erased::ModelEntry> = crate::registry::MODELS.iter().map(|r| &r.fmi).collect();
        match Instance::create(
            &entries,
            &name,
            fmuType,
            &guid,
            res.as_deref(),
            cb.logger,
            cb.componentEnvironment,
            loggingOn != fmi2False,
        ) {
            Ok((inst, warning)) => {
                if let Some(w) = warning {
                    inst.log(fmi2Warning, 2, &w);
                }
                Box::into_raw(inst) as fmi2Component
            }
            Err(msg) => fail(&msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let Some(inst) = Instance::from_ptr(c) else { return };
    let inst_ptr: *mut Instance = inst;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *inst_ptr;
        if let Err(fail) = inst.enter("fmi2FreeInstance", mask::FREE_INSTANCE) {
            inst.log_failure(&fail);
            return;
        }
        if inst.logs_calls() {
            inst.log_call("fmi2FreeInstance");
        }
        inst.retire();
        drop(Box::from_raw(inst_ptr));
    }));
}

// ---------------------------------------------------------------------------
// Enter and exit initialization mode, terminate and reset
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |inst| {
        inst.setup_experiment(startTime, (stopTimeDefined != fmi2False).then_some(stopTime))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", mask::ENTER_INITIALIZATION_MODE, |inst| {
        inst.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", mask::EXIT_INITIALIZATION_MODE, |inst| {
        inst.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", mask::TERMINATE, |inst| inst.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", mask::RESET, |inst| inst.reset())
}

// ---------------------------------------------------------------------------
// Getting and setting variable values
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    let hot = hot_path(c, F, |inst| match (hot_slice(vr, nvr), hot_slice_mut(value, nvr)) {
        (Some(vrs), Some(out)) => inst.get_reals_hot(vrs, out),
        _ => false,
    });
    if let Some(status) = hot {
        return status;
    }
    with_instance(c, F, mask::GET, |inst| {
        let vrs = slice(F, "vr", vr, nvr)?;
        let out = slice_mut(F, "value", value, nvr)?;
        inst.get_values(F, vrs, out, |m, vrs, out| m.get_reals(vrs, out))
    })
}

values_fn!(fmi2GetInteger, *mut fmi2Integer, GET, slice_mut, |f, inst, vrs, out| {
    inst.get_values(f, vrs, out, |m, vrs, out| m.get_integers(vrs, out))
});

values_fn!(fmi2GetBoolean, *mut fmi2Boolean, GET, slice_mut, |f, inst, vrs, out| {
    let mut b = vec![false; out.len()];
    inst.get_values(f, vrs, &mut b, |m, vrs, out| m.get_booleans(vrs, out))?;
    for (o, v) in out.iter_mut().zip(b) {
        *o = if v { fmi2True } else { fmi2False };
    }
    Ok(())
});

values_fn!(fmi2GetString, *mut fmi2String, GET, slice_mut, |_f, inst, vrs, out| inst.get_strings(vrs, out));

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    let hot = hot_path(c, F, |inst| match (hot_slice(vr, nvr), hot_slice(value, nvr)) {
        (Some(vrs), Some(vals)) => inst.set_reals_hot(vrs, vals),
        _ => false,
    });
    if let Some(status) = hot {
        return status;
    }
    with_instance(c, F, mask::SET, |inst| {
        let vrs = slice(F, "vr", vr, nvr)?;
        let vals = slice(F, "value", value, nvr)?;
        inst.set_values(F, vrs, vals, |m, vrs, vals, phase| m.set_reals(vrs, vals, phase))
    })
}

values_fn!(fmi2SetInteger, *const fmi2Integer, SET, slice, |f, inst, vrs, vals| {
    inst.set_values(f, vrs, vals, |m, vrs, vals, phase| m.set_integers(vrs, vals, phase))
});

values_fn!(fmi2SetBoolean, *const fmi2Boolean, SET, slice, |f, inst, vrs, vals| {
    let b: Vec<bool> = vals.iter().map(|v| *v != fmi2False).collect();
    inst.set_values(f, vrs, &b, |m, vrs, vals, phase| m.set_booleans(vrs, vals, phase))
});

values_fn!(fmi2SetString, *const fmi2String, SET, slice, |f, inst, vrs, ptrs| {
    let mut vals = Vec::with_capacity(ptrs.len());
    for (i, p) in ptrs.iter().enumerate() {
        vals.push(c_str_lossy(*p).ok_or_else(|| Fail::error(format!("{f}: value[{i}] is NULL")))?);
    }
    let refs: Vec<&str> = vals.iter().map(|s| s.as_str()).collect();
    inst.set_strings(vrs, &refs)
});

// ---------------------------------------------------------------------------
// Getting and setting the internal FMU state
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_instance(c, F, mask::FMU_STATE, |inst| {
        let slot = out_ptr(F, "FMUstate", FMUstate)?;
        store_snapshot(F, slot, inst.snapshot())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_instance(c, F, mask::FMU_STATE, |inst| {
        let snap = snapshot(F, "FMUstate is NULL or not a state of this FMU", FMUstate)?;
        inst.restore(snap)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_instance(c, F, mask::FMU_STATE, |_inst| {
        let slot = out_ptr(F, "FMUstate", FMUstate)?;
        if slot.is_null() {
            return Ok(());
        }
        let snap = snapshot(F, "*FMUstate is not a state of this FMU", *slot)?;
        snap.retire();
        drop(Box::from_raw(snap as *mut Snapshot));
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, mask::FMU_STATE, |inst| {
        let out = out_ptr(F, "size", size)?;
        let snap = snapshot(F, "FMUstate is NULL or not a state of this FMU", FMUstate)?;
        *out = inst.serialize(snap).len();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, mask::FMU_STATE, |inst| {
        let snap = snapshot(F, "FMUstate is NULL or not a state of this FMU", FMUstate)?;
        let bytes = inst.serialize(snap);
        if size < bytes.len() {
            return Err(Fail::error(format!("{F}: buffer of {size} bytes is too small: {} needed", bytes.len())));
        }
        let out = slice_mut(F, "serializedState", serializedState as *mut u8, bytes.len())?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance(c, F, mask::FMU_STATE, |inst| {
        let slot = out_ptr(F, "FMUstate", FMUstate)?;
        let data = slice(F, "serializedState", serializedState as *const u8, size)?;
        let snap = inst.deserialize(data)?;
        store_snapshot(F, slot, snap)
    })
}

// ---------------------------------------------------------------------------
// Partial derivatives (providesDirectionalDerivative="false")
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetDirectionalDerivative", mask::GET_DIRECTIONAL_DERIVATIVE, |_| {
        Err(Fail::error(
            "fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative=\"false\")",
        ))
    })
}

// ---------------------------------------------------------------------------
// Co-Simulation
// ---------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetRealInputDerivatives", mask::SET_REAL_INPUT_DERIVATIVES, |_| {
        Err(Fail::error(
            "fmi2SetRealInputDerivatives: this FMU holds its inputs constant over a step (canInterpolateInputs=\"false\")",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealOutputDerivatives", mask::GET_REAL_OUTPUT_DERIVATIVES, |_| {
        Err(Fail::error(
            "fmi2GetRealOutputDerivatives: this FMU provides no output derivatives (maxOutputDerivativeOrder=\"0\")",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", mask::DO_STEP, |inst| inst.do_step(currentCommunicationPoint, communicationStepSize))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // doStep is synchronous: there is never a step in progress to cancel.
    with_instance(c, "fmi2CancelStep", mask::CANCEL_STEP, |_| Ok(()))
}

status_fn!(fmi2GetStatus, fmi2Status, |_f, inst, s, out| {
    *out = inst.status_status(s)?;
    Ok(())
});

status_fn!(fmi2GetRealStatus, fmi2Real, |_f, inst, s, out| {
    *out = inst.status_real(s)?;
    Ok(())
});

status_fn!(fmi2GetIntegerStatus, fmi2Integer, |f, _inst, s, _out| {
    Err(Fail::new(fmi2Discard, format!("{f}: status kind {s} is not an Integer status")))
});

status_fn!(fmi2GetBooleanStatus, fmi2Boolean, |_f, inst, s, out| {
    *out = if inst.status_bool(s)? { fmi2True } else { fmi2False };
    Ok(())
});

status_fn!(fmi2GetStringStatus, fmi2String, |_f, inst, s, out| {
    *out = inst.status_string(s)?;
    Ok(())
});
