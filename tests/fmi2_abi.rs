//! The export layer through its C ABI, called in-process: every function in
//! every reachable state, bad pointers and bad values, FMU state round trips,
//! instances in parallel threads. The expected state table below is written
//! from the FMI 2.0 standard's Co-Simulation state table, independently of
//! the masks in src/fmi2/instance.rs.

mod common;

use std::ffi::CString;
use std::ptr::{null, null_mut};

use common::inst::Inst;
use common::*;
use wheelroad::fmi2::exports::*;
use wheelroad::fmi2::types::*;
use wheelroad::vehicle::tatra815::Tatra815;

/// A Tatra815 instance named "abi".
fn tatra() -> Inst {
    Inst::new::<Tatra815>("abi")
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

const STATES: [S; 6] = [S::Instantiated, S::Init, S::StepComplete, S::StepFailed, S::Terminated, S::Error];

/// A fresh instance driven into state `s`.
fn in_state(s: S) -> Inst {
    let i = tatra();
    unsafe {
        match s {
            S::Instantiated => {}
            S::Init => {
                assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
            }
            S::StepComplete => i.init(),
            S::StepFailed => {
                let vr = vr("solver.maxSubSteps");
                assert_eq!(fmi2SetInteger(i.c, &vr, 1, &1), fmi2OK);
                i.init();
                // 1 ms needs 2 internal steps of 0.5 ms: more than the limit of 1.
                assert_eq!(i.do_step(0.0, 1e-3), fmi2Discard);
            }
            S::Terminated => {
                i.init();
                assert_eq!(fmi2Terminate(i.c), fmi2OK);
            }
            S::Error => {
                i.init();
                assert_eq!(i.set_real("road.frontLeft.z", f64::NAN), fmi2Error);
            }
        }
    }
    i.cb.clear();
    i
}

/// The standard's Co-Simulation state table (FMI 2.0, section 4.2.4): is
/// `f` callable in state `s`?
fn allowed(f: &str, s: S) -> bool {
    use S::*;
    let all_but_none: &[S] = &[Instantiated, Init, StepComplete, StepFailed, Terminated, Error];
    let list: &[S] = match f {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => all_but_none,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => &[Instantiated],
        "fmi2ExitInitializationMode" => &[Init],
        "fmi2Terminate" => &[StepComplete, StepFailed],
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" | "fmi2GetDirectionalDerivative" => {
            &[Init, StepComplete, StepFailed, Terminated, Error]
        }
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" | "fmi2SetRealInputDerivatives" => {
            &[Instantiated, Init, StepComplete]
        }
        "fmi2GetRealOutputDerivatives" => &[StepComplete, StepFailed, Terminated, Error],
        "fmi2DoStep" => &[StepComplete],
        "fmi2CancelStep" => &[],
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => &[StepComplete, StepFailed, Terminated],
        _ => panic!("unknown function {f}"),
    };
    list.contains(&s)
}

/// Calls `f` with valid arguments; returns its status.
fn call(f: &str, i: &Inst) -> fmi2Status {
    let c = i.c;
    let out_vr = vr("tyre.frontLeft.Fz");
    let in_vr = vr("road.frontLeft.z");
    let int_vr = vr("solver.maxSubSteps");
    let bool_vr = vr("tyre.frontLeft.liftOff");
    unsafe {
        match f {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => {
                let mut v = 0.0;
                fmi2GetReal(c, &out_vr, 1, &mut v)
            }
            "fmi2GetInteger" => {
                let mut v = 0;
                fmi2GetInteger(c, &int_vr, 1, &mut v)
            }
            "fmi2GetBoolean" => {
                let mut v = 0;
                fmi2GetBoolean(c, &bool_vr, 1, &mut v)
            }
            "fmi2GetString" => fmi2GetString(c, null(), 0, null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, &in_vr, 1, &0.001),
            "fmi2SetInteger" => fmi2SetInteger(c, null(), 0, null()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, null(), 0, null()),
            "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let mut s: fmi2FMUstate = null_mut();
                let r = fmi2GetFMUstate(c, &mut s);
                if r == fmi2OK {
                    assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
                }
                r
            }
            "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate"
            | "fmi2DeSerializeFMUstate" => {
                // A state taken from a second, healthy instance of the same model.
                let other = in_state(S::StepComplete);
                let mut s: fmi2FMUstate = null_mut();
                assert_eq!(fmi2GetFMUstate(other.c, &mut s), fmi2OK);
                let mut size = 0usize;
                assert_eq!(fmi2SerializedFMUstateSize(other.c, s, &mut size), fmi2OK);
                let mut buf = vec![0 as fmi2Byte; size];
                assert_eq!(fmi2SerializeFMUstate(other.c, s, buf.as_mut_ptr(), size), fmi2OK);
                let r = match f {
                    "fmi2SetFMUstate" => fmi2SetFMUstate(c, s),
                    "fmi2FreeFMUstate" => {
                        let mut s2: fmi2FMUstate = null_mut();
                        assert_eq!(fmi2GetFMUstate(other.c, &mut s2), fmi2OK);
                        let r = fmi2FreeFMUstate(c, &mut s2);
                        if r != fmi2OK {
                            fmi2FreeFMUstate(other.c, &mut s2);
                        } else {
                            assert!(s2.is_null());
                        }
                        r
                    }
                    "fmi2SerializedFMUstateSize" => {
                        let mut n = 0usize;
                        let r = fmi2SerializedFMUstateSize(c, s, &mut n);
                        if r == fmi2OK {
                            assert_eq!(n, size);
                        }
                        r
                    }
                    "fmi2SerializeFMUstate" => {
                        let mut b2 = vec![0 as fmi2Byte; size];
                        fmi2SerializeFMUstate(c, s, b2.as_mut_ptr(), size)
                    }
                    _ => {
                        let mut s3: fmi2FMUstate = null_mut();
                        let r = fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s3);
                        if r == fmi2OK {
                            assert!(!s3.is_null());
                            assert_eq!(fmi2FreeFMUstate(c, &mut s3), fmi2OK);
                        }
                        r
                    }
                };
                assert_eq!(fmi2FreeFMUstate(other.c, &mut s), fmi2OK);
                r
            }
            "fmi2GetDirectionalDerivative" => {
                let mut d = 0.0;
                fmi2GetDirectionalDerivative(c, &out_vr, 1, &in_vr, 1, &1.0, &mut d)
            }
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &in_vr, 1, &1, &0.0),
            "fmi2GetRealOutputDerivatives" => {
                let mut d = 0.0;
                fmi2GetRealOutputDerivatives(c, &out_vr, 1, &1, &mut d)
            }
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 1e-3, 1),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut s = 0;
                fmi2GetStatus(c, fmi2DoStepStatus, &mut s)
            }
            "fmi2GetRealStatus" => {
                let mut v = 0.0;
                fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut v)
            }
            "fmi2GetIntegerStatus" => {
                let mut v = 0;
                fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut v)
            }
            "fmi2GetBooleanStatus" => {
                let mut v = 0;
                fmi2GetBooleanStatus(c, fmi2Terminated, &mut v)
            }
            "fmi2GetStringStatus" => {
                let mut v: fmi2String = null();
                let r = fmi2GetStringStatus(c, fmi2PendingStatus, &mut v);
                if r == fmi2OK {
                    assert!(!v.is_null());
                }
                r
            }
            _ => panic!("unknown function {f}"),
        }
    }
}

/// Functions that exist but whose capability the FMU does not declare:
/// callable, they answer fmi2Error with a message naming the capability.
fn unsupported(f: &str) -> Option<&'static str> {
    match f {
        "fmi2GetDirectionalDerivative" => Some("providesDirectionalDerivative"),
        "fmi2SetRealInputDerivatives" => Some("canInterpolateInputs"),
        "fmi2GetRealOutputDerivatives" => Some("maxOutputDerivativeOrder"),
        "fmi2GetIntegerStatus" => Some("not an Integer status"),
        _ => None,
    }
}

#[test]
fn every_function_in_every_state() {
    let functions: Vec<&str> = CS_FUNCTION_NAMES
        .iter()
        .copied()
        .filter(|f| !matches!(*f, "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"))
        .collect();
    assert_eq!(functions.len(), 30);
    let mut checked = 0;
    for &s in &STATES {
        for f in &functions {
            let i = in_state(s);
            let status = call(f, &i);
            let msgs = i.cb.messages();
            if allowed(f, s) {
                if let Some(why) = unsupported(f) {
                    let expect = if *f == "fmi2GetIntegerStatus" { fmi2Discard } else { fmi2Error };
                    assert_eq!(status, expect, "{f} in {s:?}: {msgs:?}");
                    if expect == fmi2Error {
                        assert!(msgs.iter().any(|m| m.contains(f) && m.contains(why)), "{f} in {s:?}: {msgs:?}");
                    }
                } else {
                    assert_eq!(status, fmi2OK, "{f} allowed in {s:?} but returned {status}: {msgs:?}");
                }
            } else {
                assert_eq!(status, fmi2Error, "{f} not allowed in {s:?} but returned {status}: {msgs:?}");
                assert!(
                    msgs.iter().any(|m| m.starts_with(f) && m.contains("illegal call sequence")),
                    "{f} in {s:?}: no log line naming the function: {msgs:?}"
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 180);
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn instantiate_checks_its_arguments() {
    let cb = Callbacks::new();
    let name = CString::new("x").unwrap();
    let guid = tatra_guid();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    unsafe {
        assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, bad.as_ptr(), null(), &cb.functions, 0, 0).is_null());
        assert!(cb.any("GUID {00000000-0000-0000-0000-000000000000} does not match"), "{:?}", cb.messages());
        assert!(fmi2Instantiate(name.as_ptr(), fmi2ModelExchange, guid.as_ptr(), null(), &cb.functions, 0, 0).is_null());
        assert!(cb.any("fmuType 0 is not supported"));
        assert!(fmi2Instantiate(null(), fmi2CoSimulation, guid.as_ptr(), null(), &cb.functions, 0, 0).is_null());
        assert!(cb.any("instanceName is NULL"));
        assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, null(), null(), &cb.functions, 0, 0).is_null());
        assert!(cb.any("fmuGUID is NULL"));
        assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0).is_null());
        // No logger at all is accepted (nothing to log to), and works.
        let mut quiet = cb.functions;
        quiet.logger = None;
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), &quiet, 0, 0);
        assert!(!c.is_null());
        let vr = vr("body.mass");
        assert_eq!(fmi2SetReal(c, &vr, 1, &-1.0), fmi2Error);
        fmi2FreeInstance(c);
        // A malformed resource URI is a warning, not a failure.
        let bad_uri = CString::new("http://example/res").unwrap();
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), bad_uri.as_ptr(), &cb.functions, 0, 1);
        assert!(!c.is_null());
        assert!(cb.any("is not a file: URI"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn null_and_foreign_pointers_are_refused() {
    let foreign = vec![0u64; 64];
    let fp = foreign.as_ptr() as fmi2Component;
    for c in [null_mut(), fp] {
        unsafe {
            let mut v = 0.0;
            let vr = 0u32;
            assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), fmi2Error);
            assert_eq!(fmi2SetReal(c, &vr, 1, &v), fmi2Error);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), fmi2Error);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
            assert_eq!(fmi2Terminate(c), fmi2Error);
            assert_eq!(fmi2Reset(c), fmi2Error);
            assert_eq!(fmi2SetDebugLogging(c, 1, 0, null()), fmi2Error);
            let mut s: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Error);
            assert!(s.is_null());
            assert_eq!(fmi2SetFMUstate(c, null_mut()), fmi2Error);
            assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut 0), fmi2Error);
            fmi2FreeInstance(c); // a no-op, not a crash
        }
    }
    assert!(foreign.iter().all(|x| *x == 0), "nothing was written through a foreign pointer");

    let i = in_state(S::StepComplete);
    unsafe {
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(i.c, null(), 1, &mut v), fmi2Error);
        assert!(i.cb.any("fmi2GetReal: vr is NULL"));
        let i = in_state(S::StepComplete);
        let vr = vr("tyre.frontLeft.Fz");
        assert_eq!(fmi2GetReal(i.c, &vr, 1, null_mut()), fmi2Error);
        assert!(i.cb.any("fmi2GetReal: value is NULL"));
        let i = in_state(S::StepComplete);
        assert_eq!(fmi2GetFMUstate(i.c, null_mut()), fmi2Error);
        assert!(i.cb.any("fmi2GetFMUstate: FMUstate is NULL"));
        let i = in_state(S::StepComplete);
        assert_eq!(fmi2SetFMUstate(i.c, foreign.as_ptr() as fmi2FMUstate), fmi2Error);
        assert!(i.cb.any("not a state of this FMU"));
        let i = in_state(S::StepComplete);
        let cats = [null::<std::os::raw::c_char>()];
        assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), fmi2Error);
        assert!(i.cb.any("categories[0] is NULL"));
        let i = in_state(S::StepComplete);
        assert_eq!(fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, null_mut()), fmi2Error);
    }
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    // Unknown value references.
    let i = in_state(S::StepComplete);
    let mut v = 0.0;
    unsafe {
        assert_eq!(fmi2GetReal(i.c, &99_999, 1, &mut v), fmi2Error);
    }
    assert!(i.cb.any("unknown value reference 99999"), "{:?}", i.cb.messages());
    // A Real read through the Integer getter.
    let i = in_state(S::StepComplete);
    let mut n = 0;
    let fz = vr("tyre.frontLeft.Fz");
    unsafe {
        assert_eq!(fmi2GetInteger(i.c, &fz, 1, &mut n), fmi2Error);
    }
    assert!(i.cb.any("is of type Real, not Integer"));

    // NaN and infinite inputs: refused, the old value kept (readable in the error state).
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let i = in_state(S::StepComplete);
        assert_eq!(i.set_real("road.rearLeft2.z", 0.01), fmi2OK);
        assert_eq!(i.set_real("road.rearLeft2.z", bad), fmi2Error);
        assert!(i.cb.any("road.rearLeft2.z") && i.cb.any("not a finite number"), "{:?}", i.cb.messages());
        assert_eq!(i.real("road.rearLeft2.z"), 0.01);
        // Error state: stepping is refused; reset makes the instance usable again.
        assert_eq!(i.do_step(0.0, 1e-3), fmi2Error);
        unsafe { assert_eq!(fmi2Reset(i.c), fmi2OK) };
        i.init();
        assert_eq!(i.do_step(0.0, 1e-3), fmi2OK);
    }

    // Non-physical parameters, each named with its value in the log.
    for (name, value, words) in [
        ("body.mass", 0.0, "must be >= 1 kg"),
        ("body.mass", -5.0, "must be >= 1 kg"),
        ("tyre.rearRight1.k", -1.0, "must be >= 1 N/m"),
        ("suspension.frontLeft.c", -10.0, "must be >= 0"),
        ("solver.step", 0.0, "must be >= 0.000001 s"),
        ("geometry.a", f64::NAN, "not a finite number"),
        ("vehicle.speed", -1.0, "must be >= 0"),
    ] {
        let i = in_state(S::Instantiated);
        let before = {
            unsafe {
                fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(i.c);
            }
            i.real(name)
        };
        i.cb.clear();
        assert_eq!(i.set_real(name, value), fmi2Error, "{name} = {value}");
        let msgs = i.cb.messages();
        assert!(
            msgs.iter().any(|m| m.contains(name) && m.contains(&format!("{value}")) && m.contains(words)),
            "{name} = {value}: {msgs:?}"
        );
        assert_eq!(i.real(name).to_bits(), before.to_bits(), "{name} kept its value");
    }

    // A fixed parameter cannot be changed after initialization (body.mass is tunable).
    let i = in_state(S::StepComplete);
    assert_eq!(i.set_real("geometry.b", 1.0), fmi2Error);
    assert!(i.cb.any("cannot be set in state stepComplete"));
    // Outputs are never settable.
    let i = in_state(S::Instantiated);
    assert_eq!(i.set_real("tyre.frontLeft.Fz", 1.0), fmi2Error);
    // Enumeration outside its items.
    let i = in_state(S::Instantiated);
    let law = vr("tyre.contactLaw");
    unsafe { assert_eq!(fmi2SetInteger(i.c, &law, 1, &7), fmi2Error) };
    assert!(i.cb.any("is not an item of ContactLaw"));
    // Step size and communication point.
    let i = in_state(S::StepComplete);
    assert_eq!(i.do_step(0.0, 0.0), fmi2Error);
    assert!(i.cb.any("communicationStepSize must be a positive finite number, got 0"));
    let i = in_state(S::StepComplete);
    assert_eq!(i.do_step(0.0, -1e-3), fmi2Error);
    let i = in_state(S::StepComplete);
    assert_eq!(i.do_step(0.5, 1e-3), fmi2Error);
    assert!(i.cb.any("expected currentCommunicationPoint = 0 but was 0.5"));
    // Non-finite times and step sizes, each named.
    for (t, h, says) in [
        (f64::NAN, 1e-3, "currentCommunicationPoint must be a finite number, got NaN"),
        (f64::INFINITY, 1e-3, "currentCommunicationPoint must be a finite number, got inf"),
        (0.0, f64::NAN, "communicationStepSize must be a positive finite number, got NaN"),
        (0.0, f64::INFINITY, "communicationStepSize must be a positive finite number, got inf"),
        (0.0, f64::NEG_INFINITY, "communicationStepSize must be a positive finite number, got -inf"),
    ] {
        let i = in_state(S::StepComplete);
        assert_eq!(i.do_step(t, h), fmi2Error, "t = {t}, h = {h}");
        assert!(i.cb.any(says), "t = {t}, h = {h}");
    }
    // A cross-parameter rule, checked at fmi2ExitInitializationMode.
    let i = in_state(S::Instantiated);
    assert_eq!(i.set_real("geometry.c", 5.0), fmi2OK);
    unsafe {
        fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(i.c);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2Error);
    }
    assert!(i.cb.any("geometry.c"), "{:?}", i.cb.messages());
}

#[test]
fn a_multi_value_set_is_all_or_nothing() {
    let i = in_state(S::StepComplete);
    let vrs = [vr("road.frontLeft.z"), vr("road.frontRight.z")];
    let vals = [0.02, f64::NAN];
    unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 2, vals.as_ptr()), fmi2Error) };
    assert_eq!(i.reals(&vrs), vec![0.0, 0.0]);
}

/// The lists an importer passes every step are resolved once (a "plan",
/// src/fmi2/erased.rs): a planned list must behave exactly like a fresh one
/// — values land in the right variables, a refused value changes nothing and
/// is reported by name, a buffer reused with other references is not mistaken
/// for the planned list, and lists that mix slot-backed and other variables work.
#[test]
fn repeated_value_reference_lists_behave_like_fresh_ones() {
    let i = in_state(S::StepComplete);
    let names = ["road.frontRight.z", "road.frontLeft.z", "road.rearRight1.z"];
    let mut vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    for round in 0..4 {
        let vals = [0.001 * round as f64, 0.002 * round as f64, -0.003 * round as f64];
        unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, vals.as_ptr()), fmi2OK) };
        assert_eq!(i.reals(&vrs), vals.to_vec(), "round {round}");
        for (n, v) in names.iter().zip(vals) {
            assert_eq!(i.real(n), v, "{n} after round {round}");
        }
    }
    // A refused value in the planned list: error naming it, nothing changed.
    let before = i.reals(&vrs);
    let bad = [0.5, f64::INFINITY, 0.25];
    unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, bad.as_ptr()), fmi2Error) };
    assert!(i.cb.any("road.frontLeft.z"), "{:?}", i.cb.messages());
    assert_eq!(i.reals(&vrs), before);

    let i = in_state(S::StepComplete);
    unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, [0.1, 0.2, 0.3].as_ptr()), fmi2OK) };
    // The same buffer, other references: the speed (not slot-backed) and two tyres.
    vrs[0] = vr("vehicle.speed");
    vrs[2] = vr("road.rearLeft2.z");
    unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, [12.5, 0.7, 0.9].as_ptr()), fmi2OK) };
    assert_eq!(i.real("vehicle.speed"), 12.5);
    assert_eq!(i.real("road.frontRight.z"), 0.1);
    assert_eq!(i.real("road.frontLeft.z"), 0.7);
    assert_eq!(i.real("road.rearRight1.z"), 0.3);
    assert_eq!(i.real("road.rearLeft2.z"), 0.9);
    assert_eq!(i.reals(&vrs), vec![12.5, 0.7, 0.9]);
    // A speed out of range in a mixed list is refused by name.
    unsafe { assert_eq!(fmi2SetReal(i.c, vrs.as_ptr(), 3, [-1.0, 0.0, 0.0].as_ptr()), fmi2Error) };
    assert!(i.cb.any("vehicle.speed"), "{:?}", i.cb.messages());
    // Outputs read through a planned list follow the state step by step.
    let i = in_state(S::StepComplete);
    let fz: Vec<u32> = ["tyre.frontRight.Fz", "tyre.rearLeft2.Fz"].iter().map(|n| vr(n)).collect();
    let bump = vr("road.frontRight.z");
    for k in 0..5 {
        unsafe { assert_eq!(fmi2SetReal(i.c, &bump, 1, &0.01), fmi2OK) };
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
        let planned = i.reals(&fz);
        assert_eq!(planned, vec![i.real("tyre.frontRight.Fz"), i.real("tyre.rearLeft2.Fz")]);
    }
    // A planned read right after a set sees the new input (the outputs are refreshed).
    let before = i.reals(&fz);
    unsafe { assert_eq!(fmi2SetReal(i.c, &bump, 1, &0.03), fmi2OK) };
    let after = i.reals(&fz);
    assert!(after[0] > before[0] + 1000.0, "{before:?} -> {after:?}");
    assert_eq!(after[1], before[1]);
    // With calls logged, planned calls are logged like any other.
    let cat = CString::new("logCalls").unwrap();
    unsafe { assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, &cat.as_ptr()), fmi2OK) };
    i.cb.clear();
    unsafe { assert_eq!(fmi2SetReal(i.c, &bump, 1, &0.0), fmi2OK) };
    i.reals(&fz);
    assert!(i.cb.any("fmi2SetReal") && i.cb.any("fmi2GetReal"), "{:?}", i.cb.messages());
    // A planned list in a state that allows no set: the state machine still answers.
    unsafe { assert_eq!(fmi2Terminate(i.c), fmi2OK) };
    unsafe { assert_eq!(fmi2SetReal(i.c, &bump, 1, &0.01), fmi2Error) };
    assert!(i.cb.any("illegal call sequence"), "{:?}", i.cb.messages());
}

#[test]
fn logging_categories_and_percent_signs() {
    let i = in_state(S::StepComplete);
    let bad = CString::new("no%sSuch%dCategory").unwrap();
    let cats = [bad.as_ptr()];
    unsafe { assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), fmi2Error) };
    assert!(i.cb.any("unknown log category \"no%sSuch%dCategory\""), "{:?}", i.cb.messages());

    let i = in_state(S::StepComplete);
    let calls = CString::new("logCalls").unwrap();
    let cats = [calls.as_ptr()];
    assert_eq!(i.do_step(0.0, 1e-3), fmi2OK);
    assert!(i.cb.messages().is_empty(), "logging is off by default");
    unsafe { assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), fmi2OK) };
    assert_eq!(i.do_step(1e-3, 1e-3), fmi2OK);
    assert!(i
        .cb
        .log
        .lock()
        .unwrap()
        .iter()
        .any(|(s, c, m)| *s == fmi2OK && c == "logCalls" && m.starts_with("fmi2DoStep")));
    unsafe { assert_eq!(fmi2SetDebugLogging(i.c, 0, 0, null()), fmi2OK) };
    i.cb.clear();
    assert_eq!(i.do_step(2e-3, 1e-3), fmi2OK);
    assert!(i.cb.messages().is_empty());
}

/// Drives an instance with a road bump pattern; returns the six tyre forces
/// at every step from `t0` to `t1`.
fn drive(i: &Inst, t0: f64, t1: f64, h: f64) -> Vec<f64> {
    let fz: Vec<u32> = TYRES.iter().map(|t| vr(&format!("tyre.{t}.Fz"))).collect();
    let road: Vec<u32> = TYRES.iter().map(|t| vr(&format!("road.{t}.z"))).collect();
    let n = ((t1 - t0) / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let z: Vec<f64> = (0..6).map(|j| 0.03 * ((t * 7.0 + j as f64).sin()).max(0.0)).collect();
        unsafe { assert_eq!(fmi2SetReal(i.c, road.as_ptr(), 6, z.as_ptr()), fmi2OK) };
        assert_eq!(i.do_step(t, h), fmi2OK, "{:?}", i.cb.messages());
        out.extend(i.reals(&fz));
    }
    out
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn fmu_state_round_trips_bit_for_bit() {
    let h = 1e-3;
    let i = in_state(S::StepComplete);
    drive(&i, 0.0, 1.0, h);
    let mut s: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK) };
    let first = drive(&i, 1.0, 2.0, h);
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK) };
    let again = drive(&i, 1.0, 2.0, h);
    assert_eq!(bits(&first), bits(&again), "replay from a saved state");
    // Overwriting an existing state in place, then restoring it.
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK) };

    // Serialize, deserialize into a fresh instance, continue.
    let mut size = 0usize;
    unsafe { assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut size), fmi2OK) };
    let mut buf = vec![0 as fmi2Byte; size];
    unsafe { assert_eq!(fmi2SerializeFMUstate(i.c, s, buf.as_mut_ptr(), size), fmi2OK) };
    let cont = drive(&i, 2.0, 2.5, h);
    let j = in_state(S::Instantiated);
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(j.c, buf.as_ptr(), size, &mut s2), fmi2OK, "{:?}", j.cb.messages());
        assert_eq!(fmi2SetFMUstate(j.c, s2), fmi2OK);
    }
    let cont2 = drive(&j, 2.0, 2.5, h);
    assert_eq!(bits(&cont), bits(&cont2), "continued after deserializing into a fresh instance");

    // A buffer too small, truncated, foreign or of another model: errors.
    unsafe {
        let k = in_state(S::StepComplete);
        let mut small = vec![0 as fmi2Byte; size - 1];
        assert_eq!(fmi2SerializeFMUstate(k.c, s, small.as_mut_ptr(), size - 1), fmi2Error);
        assert!(k.cb.any("too small"));
        for cut in [0usize, 10, 40, size / 2, size - 1] {
            let k = in_state(S::StepComplete);
            let mut s3: fmi2FMUstate = null_mut();
            assert_eq!(fmi2DeSerializeFMUstate(k.c, buf.as_ptr(), cut, &mut s3), fmi2Error, "cut at {cut}");
            assert!(s3.is_null());
        }
        let k = in_state(S::StepComplete);
        let junk: Vec<fmi2Byte> = (0..size).map(|n| (n * 7 % 251) as fmi2Byte).collect();
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(k.c, junk.as_ptr(), size, &mut s3), fmi2Error);
        assert!(k.cb.any("not a serialized wheelroad FMU state"));
        // The same bytes with another model's identifier in the header.
        let mut other = buf.clone();
        let pos = other.windows(8).position(|w| w == b"Tatra815".map(|b| b as fmi2Byte)).unwrap();
        other[pos] = b'X' as fmi2Byte;
        let k = in_state(S::StepComplete);
        assert_eq!(fmi2DeSerializeFMUstate(k.c, other.as_ptr(), size, &mut s3), fmi2Error);
        assert!(k.cb.any("the state is of model Xatra815"));
        // Extra bytes at the end.
        let mut long = buf.clone();
        long.push(0);
        let k = in_state(S::StepComplete);
        assert_eq!(fmi2DeSerializeFMUstate(k.c, long.as_ptr(), long.len(), &mut s3), fmi2Error);
        assert!(k.cb.any("unexpected trailing bytes"));

        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK, "freeing NULL is a no-op");
        assert_eq!(fmi2FreeFMUstate(j.c, &mut s2), fmi2OK);
    }
}

#[test]
fn a_saved_state_restores_from_the_error_state() {
    let i = in_state(S::StepComplete);
    drive(&i, 0.0, 0.2, 1e-3);
    let mut s: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK) };
    let expect = drive(&i, 0.2, 0.3, 1e-3);
    assert_eq!(i.set_real("road.frontLeft.z", f64::NAN), fmi2Error);
    assert_eq!(i.do_step(0.3, 1e-3), fmi2Error, "error state");
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK) };
    assert_eq!(bits(&drive(&i, 0.2, 0.3, 1e-3)), bits(&expect));
    unsafe { fmi2FreeFMUstate(i.c, &mut s) };
}

#[test]
fn discarded_step_reports_where_it_stopped() {
    let i = in_state(S::StepFailed);
    let mut t = -1.0;
    let mut term = 0;
    unsafe {
        assert_eq!(fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(fmi2GetBooleanStatus(i.c, fmi2Terminated, &mut term), fmi2OK);
    }
    assert_eq!(t, 5e-4, "one internal step of 0.5 ms was taken");
    assert_eq!(term, fmi2True, "the instance cannot go on by itself");
}

#[test]
fn eight_threads_give_the_single_instance_result() {
    let reference = {
        let i = in_state(S::StepComplete);
        drive(&i, 0.0, 1.0, 1e-3)
    };
    let handles: Vec<_> = (0..8)
        .map(|_| {
            std::thread::spawn(|| {
                let i = in_state(S::StepComplete);
                bits(&drive(&i, 0.0, 1.0, 1e-3))
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), bits(&reference));
    }
}

// ---------------------------------------------------------------------------
// Mis2 through the same generic layer (the cases above are Tatra815's)
// ---------------------------------------------------------------------------

fn mis2_vr(name: &str) -> u32 {
    use wheelroad::model::Model;
    wheelroad::vehicle::mis2::Mis2::table().vr(name).unwrap_or_else(|| panic!("no Mis2 variable {name}"))
}

/// A Mis2 instance named "abi".
fn mis2() -> Inst {
    Inst::new::<wheelroad::vehicle::mis2::Mis2>("abi")
}

#[test]
fn mis2_refuses_non_physical_parameters_by_name() {
    for (name, value, words) in [
        ("wheel.radius", 0.0, "must be >= 0.05 m"),
        ("drive.ratio", 0.0, "must be >= 0.1"),
        ("tyre.radial.k", -1.0, "must be >= 1 N/m"),
        ("suspension.c", -10.0, "must be >= 0"),
        ("vehicle.speed0", -1.0, "must be >= 0"),
        ("body.mass", f64::NAN, "not a finite number"),
    ] {
        let i = mis2();
        assert_eq!(i.set_real(name, value), fmi2Error, "{name} = {value}");
        assert!(i.cb.any(name) && i.cb.any(words), "{name}: {:?}", i.cb.messages());
    }
    // A step as high as the wheel radius: refused at fmi2ExitInitializationMode.
    let i = mis2();
    assert_eq!(i.set_int("road.source", 3), fmi2OK);
    assert_eq!(i.set_int("road.surface.type", 2), fmi2OK);
    assert_eq!(i.set_real("road.surface.height", 0.5), fmi2OK);
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2Error);
    }
    assert!(i.cb.any("road.surface.height = 0.5 m must be smaller than wheel.radius = 0.5 m"), "{:?}", i.cb.messages());
}

#[test]
fn mis2_state_round_trips_bit_for_bit_with_its_input_road() {
    let i = mis2();
    i.init();
    let (z, x) = (mis2_vr("road.z"), mis2_vr("road.previewX"));
    let outs: Vec<u32> =
        ["vehicle.x", "wheel.y", "tyre.Fy", "drive.clutch.torque"].iter().map(|n| mis2_vr(n)).collect();
    let drive = |i: &Inst, k0: usize, k1: usize| -> Vec<f64> {
        let mut all = Vec::new();
        for k in k0..k1 {
            let xp = i.reals(&[x])[0];
            let h = if (1.0..1.3).contains(&xp) { 0.05 } else { 0.0 };
            unsafe { assert_eq!(fmi2SetReal(i.c, &z, 1, &h), fmi2OK) };
            assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
            all.extend(i.reals(&outs));
        }
        all
    };
    drive(&i, 0, 300);
    let mut s: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK) };
    let first = drive(&i, 300, 600);
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK) };
    assert_eq!(bits(&first), bits(&drive(&i, 300, 600)), "replay from a saved state");
    let mut size = 0usize;
    unsafe { assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut size), fmi2OK) };
    let mut buf = vec![0 as fmi2Byte; size];
    unsafe { assert_eq!(fmi2SerializeFMUstate(i.c, s, buf.as_mut_ptr(), size), fmi2OK) };
    let j = mis2();
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(j.c, buf.as_ptr(), size, &mut s2), fmi2OK, "{:?}", j.cb.messages());
        assert_eq!(fmi2SetFMUstate(j.c, s2), fmi2OK);
    }
    assert_eq!(bits(&first), bits(&drive(&j, 300, 600)), "continued in a fresh instance");
    // A Tatra815 state is refused.
    let t = in_state(S::StepComplete);
    let mut ts: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(t.c, &mut ts), fmi2OK);
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(t.c, ts, &mut n), fmi2OK);
        let mut tb = vec![0 as fmi2Byte; n];
        assert_eq!(fmi2SerializeFMUstate(t.c, ts, tb.as_mut_ptr(), n), fmi2OK);
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(j.c, tb.as_ptr(), n, &mut s3), fmi2Error);
        assert!(s3.is_null());
        assert_eq!(fmi2FreeFMUstate(t.c, &mut ts), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(j.c, &mut s2), fmi2OK);
    }
}

/// A tunable parameter (`body.mass`, a payload change) in every state: settable as any
/// parameter before stepping, settable in Step mode where a fixed one (`geometry.a`) is
/// refused with the usual message, readable at once, taking effect at the next fmi2DoStep
/// (the calculated `vehicle.weight` and the tyre forces do not move before), part of the FMU
/// state (a state taken before restores the old value; a state taken with the change still
/// pending, serialized into a fresh instance, replays bit for bit), and refused where no
/// fmi2SetReal is allowed (step failed, terminated, error).
#[test]
fn a_tunable_parameter_in_every_state() {
    let w0 = 255_060.0;
    let payload = 5_000.0;
    for s in STATES {
        let i = in_state(s);
        let st = i.set_real("body.mass", 22_950.0 + payload);
        let fixed = i.set_real("geometry.a", 3.0);
        match s {
            S::Instantiated | S::Init => {
                assert_eq!((st, fixed), (fmi2OK, fmi2OK), "{s:?}: {:?}", i.cb.messages());
            }
            S::StepComplete => {
                assert_eq!(st, fmi2OK, "{:?}", i.cb.messages());
                assert_eq!(fixed, fmi2Error);
                assert!(i.cb.any("cannot be set in state"), "{:?}", i.cb.messages());
            }
            S::StepFailed | S::Terminated | S::Error => {
                assert_eq!((st, fixed), (fmi2Error, fmi2Error), "{s:?}");
                assert!(i.cb.any("illegal call sequence"), "{s:?}: {:?}", i.cb.messages());
            }
        }
    }
    let fz: Vec<u32> = TYRES.iter().map(|t| vr(&format!("tyre.{t}.Fz"))).collect();
    let i = in_state(S::StepComplete);
    drive(&i, 0.0, 0.5, 1e-3);
    let mut before: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut before), fmi2OK) };
    let f_before = i.reals(&fz);
    assert_eq!(i.set_real("body.mass", 22_950.0 + payload), fmi2OK, "{:?}", i.cb.messages());
    assert_eq!(i.real("body.mass"), 22_950.0 + payload, "the parameter reads back at once");
    assert!((i.real("vehicle.weight") - w0).abs() < 1e-6, "not before the next step");
    assert_eq!(bits(&i.reals(&fz)), bits(&f_before), "the forces do not move before the next step");
    let mut pending: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut pending), fmi2OK) };
    let after = drive(&i, 0.5, 1.0, 1e-3);
    assert!((i.real("vehicle.weight") - w0 - 9.81 * payload).abs() < 1e-6, "{}", i.real("vehicle.weight"));
    // The old value comes back with a state taken before the change.
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, before), fmi2OK) };
    assert_eq!(i.real("body.mass"), 22_950.0);
    let old = drive(&i, 0.5, 1.0, 1e-3);
    assert!((i.real("vehicle.weight") - w0).abs() < 1e-6);
    assert!(old.iter().zip(&after).any(|(a, b)| (a - b).abs() > 100.0), "the payload must show in the forces");
    // The pending change is part of the state, also serialized into a fresh instance.
    let mut size = 0usize;
    unsafe { assert_eq!(fmi2SerializedFMUstateSize(i.c, pending, &mut size), fmi2OK) };
    let mut buf = vec![0 as fmi2Byte; size];
    unsafe { assert_eq!(fmi2SerializeFMUstate(i.c, pending, buf.as_mut_ptr(), size), fmi2OK) };
    let j = in_state(S::Instantiated);
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(j.c, buf.as_ptr(), size, &mut s2), fmi2OK, "{:?}", j.cb.messages());
        assert_eq!(fmi2SetFMUstate(j.c, s2), fmi2OK);
    }
    assert_eq!(bits(&drive(&j, 0.5, 1.0, 1e-3)), bits(&after), "replay of the pending change");
    unsafe {
        fmi2FreeFMUstate(i.c, &mut before);
        fmi2FreeFMUstate(i.c, &mut pending);
        fmi2FreeFMUstate(j.c, &mut s2);
    }
}
