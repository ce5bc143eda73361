//! The bundled master's loader against our packaged FMUs: the instance
//! lifecycle, set/get by name, FMU state through the API, errors carrying
//! the FMU's log lines, and 1000 load/instantiate/step/free/unload cycles.

mod common;

use std::sync::Arc;

use common::*;
use wheelroad::master::instance::{Instance, InstanceOptions, StepStatus};
use wheelroad::master::library::Binding;
use wheelroad::master::md::Value;
use wheelroad::master::{open_fmu, MasterError};

fn rss_kib() -> i64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines().find(|l| l.starts_with("VmRSS:")).and_then(|l| l.split_whitespace().nth(1)).unwrap().parse().unwrap()
}

#[test]
fn thousand_load_instantiate_step_free_unload_cycles() {
    let lib = library();
    let guid = wheelroad::model::guid::<wheelroad::vehicle::tatra815::Tatra815>();
    let vr = vr("tyre.rearLeft2.Fz");
    let mut rss_10 = 0;
    let mut last = 0.0;
    for k in 0..1000 {
        let binding = Arc::new(Binding::load(&lib).unwrap());
        {
            let opts = InstanceOptions { guid: guid.clone(), ..Default::default() };
            let inst = Instance::with_binding(&binding, &format!("cycle{k}"), opts).unwrap();
            inst.setup_experiment(0.0, None).unwrap();
            inst.enter_initialization_mode().unwrap();
            inst.exit_initialization_mode().unwrap();
            for j in 0..10 {
                assert_eq!(inst.do_step(j as f64 * 1e-3, 1e-3).unwrap(), StepStatus::Ok);
            }
            let mut v = [0.0];
            inst.get_real(&[vr], &mut v).unwrap();
            if k > 0 {
                assert_eq!(v[0].to_bits(), f64::to_bits(last), "every cycle computes the same");
            }
            last = v[0];
            inst.terminate().unwrap();
        } // fmi2FreeInstance
        drop(binding); // dlclose
        if k == 9 {
            rss_10 = rss_kib();
        }
    }
    let end = rss_kib();
    println!("1000 cycles: RSS {rss_10} KiB after 10, {end} KiB after 1000");
    assert!(end - rss_10 < 20 * 1024, "resident memory grew by {} KiB", end - rss_10);
}

#[test]
fn lifecycle_by_name_and_errors_with_the_fmus_log() {
    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let inst = Instance::new(&fmu, "e2e", false).unwrap();
    inst.setup_experiment(0.0, Some(2.0)).unwrap();
    inst.set_by_name("tyre.contactLaw", Value::String("bilateral".into())).unwrap();
    inst.set_by_name("body.mass", Value::Real(20_000.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.get_by_name("tyre.contactLaw").unwrap(), Value::Integer(2));
    let w = match inst.get_by_name("vehicle.weight").unwrap() {
        Value::Real(w) => w,
        v => panic!("{v:?}"),
    };
    assert!((w - 9.81 * (20_000.0 + 2.0 * 455.0 + 2.0 * 1070.0)).abs() < 1e-6, "weight {w}");
    // Unknown names and wrong values are errors, not crashes.
    assert!(inst.set_by_name("no.such.variable", Value::Real(1.0)).is_err());
    assert!(inst.set_by_name("tyre.contactLaw", Value::String("sticky".into())).is_err());

    // FMU state through the API: save, run, restore, run again: identical.
    inst.set_by_name("road.frontLeft.z", Value::Real(0.01)).unwrap();
    let state = inst.get_fmu_state().unwrap();
    let run = |from: f64| -> Vec<u64> {
        (0..200)
            .map(|k| {
                inst.do_step(from + k as f64 * 1e-3, 1e-3).unwrap();
                match inst.get_by_name("tyre.frontLeft.Fz").unwrap() {
                    Value::Real(v) => v.to_bits(),
                    v => panic!("{v:?}"),
                }
            })
            .collect()
    };
    let a = run(0.0);
    inst.set_fmu_state(&state).unwrap();
    let b = run(0.0);
    assert_eq!(a, b);
    let bytes = inst.serialize_state(&state).unwrap();
    let back = inst.deserialize_state(&bytes).unwrap();
    inst.set_fmu_state(&back).unwrap();
    assert_eq!(run(0.0), a);
    drop(back);
    drop(state);

    // An fmi2Error carries the FMU's own log line naming the variable and value.
    match inst.set_by_name("road.rearRight1.z", Value::Real(f64::NAN)) {
        Err(MasterError::Call { function, log, .. }) => {
            assert_eq!(function, "fmi2SetReal");
            assert!(
                log.iter().any(|r| r.message.contains("road.rearRight1.z") && r.message.contains("NaN")),
                "{log:?}"
            );
        }
        other => panic!("expected an fmi2SetReal error, got {other:?}"),
    }
    // The instance is now in the error state: stepping is refused, with the reason.
    let e = inst.do_step(0.6, 1e-3).unwrap_err().to_string();
    assert!(e.contains("illegal call sequence"), "{e}");
    inst.reset().unwrap();
}

#[test]
fn a_discarded_step_through_the_master() {
    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let inst = Instance::new(&fmu, "discard", false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.set_by_name("solver.maxSubSteps", Value::Integer(3)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let saved = inst.get_fmu_state().unwrap();
    assert_eq!(inst.do_step(0.0, 1e-2).unwrap(), StepStatus::Discard);
    assert_eq!(inst.last_successful_time().unwrap(), 1.5e-3);
    assert!(inst.terminated().unwrap());
    // Roll back and take smaller steps: the run goes on.
    inst.set_fmu_state(&saved).unwrap();
    for k in 0..10 {
        assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3).unwrap(), StepStatus::Ok);
    }
}
