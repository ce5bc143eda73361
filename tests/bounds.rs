//! Bad input that would hang or exhaust memory is refused, by name, with
//! the bound: the variable table is the one source of a variable's accepted
//! range (the XML's inclusive min/max are exactly what fmi2SetReal and
//! fmi2SetInteger accept), internal steps and sample counts have physical
//! lower bounds, solver.maxSubSteps bounds the work of one fmi2DoStep
//! (fmi2Discard, with fmi2LastSuccessfulTime), and the command line refuses
//! the same values before any work starts.

mod common;

use std::process::Command;

use common::fmu_path;
use common::inst::Inst;
use wheelroad::fmi2::exports::*;
use wheelroad::fmi2::types::*;
use wheelroad::master::md::{self, Causality, Initial, ScalarVariable, VarType, Variability};

/// An in-process instance of a registered model (`common::inst::Inst`, value references from
/// its modelDescription.xml) with the calls these tests add.
struct Bounded(Inst);

impl std::ops::Deref for Bounded {
    type Target = Inst;
    fn deref(&self) -> &Inst {
        &self.0
    }
}

impl Bounded {
    fn new(identifier: &str) -> Bounded {
        Bounded(Inst::of_registered(identifier, "bounds"))
    }
    fn enter_init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
        }
    }
    fn exit_init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
        t
    }
    /// The log names the variable and says `words`.
    fn logged(&self, name: &str, words: &str) -> bool {
        self.cb.messages().iter().any(|m| m.contains(name) && m.contains(words))
    }
}

/// A parameter an importer sets before initialization (exact/approx start).
fn settable_parameter(v: &ScalarVariable) -> bool {
    v.causality == Causality::Parameter
        && v.variability != Variability::Constant
        && matches!(v.initial, Some(Initial::Exact | Initial::Approx))
}

/// For every settable Real and Integer parameter of every model: the XML's
/// min and max are accepted, the next value outside is refused, and the
/// message names the variable and the bound. (Before: `positive` Reals had
/// min="0.0" in the XML but refused 0.)
#[test]
fn the_xml_range_is_exactly_what_the_fmu_accepts() {
    let mut checked = 0;
    for reg in wheelroad::registry::MODELS {
        let id = reg.fmi.identifier;
        let md = md::parse(&(reg.model_description)()).unwrap();
        for v in md.model_variables.iter().filter(|v| settable_parameter(v)) {
            let name = v.name.as_str();
            match v.var_type {
                VarType::Real => {
                    for (bound, outside) in [(v.min, v.min.map(f64::next_down)), (v.max, v.max.map(f64::next_up))] {
                        let (Some(b), Some(o)) = (bound, outside) else { continue };
                        let i = Bounded::new(id);
                        assert_eq!(
                            i.set_real(name, b),
                            fmi2OK,
                            "{id}: {name} = {b} (its bound): {:?}",
                            i.cb.messages()
                        );
                        assert_eq!(i.set_real(name, o), fmi2Error, "{id}: {name} = {o} (outside)");
                        assert!(i.logged(name, &format!("{b}")), "{id}: {name} = {o}: {:?}", i.cb.messages());
                        checked += 1;
                    }
                }
                VarType::Integer => {
                    for (bound, outside) in [(v.min, v.min.map(|m| m - 1.0)), (v.max, v.max.map(|m| m + 1.0))] {
                        let (Some(b), Some(o)) = (bound, outside) else { continue };
                        if o < i32::MIN as f64 || o > i32::MAX as f64 {
                            continue;
                        }
                        let i = Bounded::new(id);
                        assert_eq!(i.set_int(name, b as i32), fmi2OK, "{id}: {name} = {b}: {:?}", i.cb.messages());
                        assert_eq!(i.set_int(name, o as i32), fmi2Error, "{id}: {name} = {o}");
                        assert!(i.logged(name, &format!("{b}")), "{id}: {name} = {o}: {:?}", i.cb.messages());
                        checked += 1;
                    }
                }
                _ => {}
            }
        }
    }
    assert!(checked > 60, "only {checked} bounds checked");
}

/// No settable Real parameter of a model that must be > 0 keeps min = 0
/// with a hidden strict check: every min/max in the XML is inclusive.
#[test]
fn every_internal_step_and_spacing_has_a_physical_lower_bound() {
    let md_of = |id: &str| md::parse(&(wheelroad::registry::by_identifier(id).unwrap().model_description)()).unwrap();
    for (id, name, min) in [
        ("Mis2", "solver.step", 1e-6),
        ("Tatra815", "solver.step", 1e-6),
        ("Mis2", "road.grid.dx", 1e-4),
        ("Mis2", "road.grid.length", 1.0),
        ("Mis2", "road.iso.dx", 1e-4),
        ("Tatra815", "road.iso.dx", 1e-4),
        ("Tatra815", "road.iso.length", 1.0),
        ("Mis2", "body.mass", 1.0),
        ("Tatra815", "body.mass", 1.0),
        ("Mis2", "solver.maxSubSteps", 1.0),
        ("Tatra815", "solver.maxSubSteps", 1.0),
    ] {
        let md = md_of(id);
        let v = md.variable_by_name(name).unwrap_or_else(|| panic!("{id}: no {name}"));
        assert_eq!(v.min, Some(min), "{id}: {name}");
    }
    for id in ["Mis2", "Tatra815"] {
        let md = md_of(id);
        let v = md.variable_by_name("solver.maxSubSteps").unwrap();
        assert_eq!(v.start, Some(md::Value::Integer(1_000_000)), "{id}: a finite default");
        assert_eq!(v.max, Some(1e7), "{id}");
    }
}

#[test]
fn refused_values_are_named_through_the_c_abi() {
    // (model, variable, value, the bound the message gives)
    let reals: [(&str, &str, f64, &str); 8] = [
        ("Mis2", "solver.step", 1e-12, "must be >= 0.000001 s"),
        ("Tatra815", "solver.step", 1e-9, "must be >= 0.000001 s"),
        ("Mis2", "road.grid.dx", 1e-6, "must be >= 0.0001 m"),
        ("Mis2", "road.iso.dx", 1e-7, "must be >= 0.0001 m"),
        ("Tatra815", "road.iso.length", 0.5, "must be >= 1 m"),
        ("Mis2", "body.mass", 0.0, "must be >= 1 kg"),
        ("Tatra815", "body.mass", 0.0, "must be >= 1 kg"),
        ("Mis2", "wheel.radius", 0.0, "must be >= 0.05 m"),
    ];
    for (id, name, value, words) in reals {
        let i = Bounded::new(id);
        assert_eq!(i.set_real(name, value), fmi2Error, "{id}: {name} = {value}");
        assert!(i.logged(name, words), "{id}: {name} = {value}: {:?}", i.cb.messages());
    }
    for (id, value) in [("Mis2", 0), ("Mis2", 100_000_000), ("Tatra815", 0), ("Tatra815", -1)] {
        let i = Bounded::new(id);
        assert_eq!(i.set_int("solver.maxSubSteps", value), fmi2Error, "{id}: {value}");
        assert!(i.logged("solver.maxSubSteps", "[1, 10000000]"), "{id}: {:?}", i.cb.messages());
    }
}

/// Values each in range that together would take minutes or gigabytes are
/// refused at fmi2ExitInitializationMode, saying why.
#[test]
fn sample_counts_are_bounded_at_initialization() {
    // Mis2's road grid: 1e5 m at 0.1 mm would be 1e9 samples.
    let i = Bounded::new("Mis2");
    i.enter_init();
    assert_eq!(i.set_int("road.source", 3), fmi2OK);
    assert_eq!(i.set_real("road.grid.length", 100_000.0), fmi2OK);
    assert_eq!(i.set_real("road.grid.dx", 1e-4), fmi2OK);
    assert_eq!(i.exit_init(), fmi2Error);
    assert!(i.logged("road.grid.length", "more than 2e7"), "{:?}", i.cb.messages());
    assert!(i.logged("road.grid.dx", "GB"), "{:?}", i.cb.messages());
    // An ISO 8608 road of 1e5 m at 0.1 mm: 1e9 samples.
    let i = Bounded::new("Tatra815");
    i.enter_init();
    assert_eq!(i.set_int("road.source", 2), fmi2OK);
    assert_eq!(i.set_real("road.iso.length", 100_000.0), fmi2OK);
    assert_eq!(i.set_real("road.iso.dx", 1e-4), fmi2OK);
    assert_eq!(i.exit_init(), fmi2Error);
    assert!(i.logged("road.iso.dx", "N = 1000000000 samples"), "{:?}", i.cb.messages());
    assert!(i.logged("road.iso.length", "GB"), "{:?}", i.cb.messages());
}

/// A communication step that needs more internal steps than
/// solver.maxSubSteps is discarded: fmi2Discard, a log line saying why,
/// and fmi2LastSuccessfulTime at the last internal step reached.
#[test]
fn max_sub_steps_discards_with_the_last_successful_time() {
    for (id, solver_step) in [("Mis2", 1e-4), ("Tatra815", 5e-4)] {
        // The default (1e6) is never reached by a normal step…
        let i = Bounded::new(id);
        i.enter_init();
        assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.cb.messages());
        assert_eq!(i.do_step(0.0, 0.01), fmi2OK, "{id}: {:?}", i.cb.messages());
        // …and a limit of 10 internal steps discards a step that needs 20.
        let i = Bounded::new(id);
        i.enter_init();
        assert_eq!(i.set_int("solver.maxSubSteps", 10), fmi2OK);
        assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.cb.messages());
        assert_eq!(i.do_step(0.0, 10.0 * solver_step), fmi2OK, "{id}: exactly the limit is fine");
        let t0 = 10.0 * solver_step;
        // A discard is logged in its category (logStatusDiscard): logging on.
        assert_eq!(unsafe { fmi2SetDebugLogging(i.c, 1, 0, std::ptr::null()) }, fmi2OK);
        i.cb.clear();
        assert_eq!(i.do_step(t0, 20.0 * solver_step), fmi2Discard, "{id}");
        assert!(i.logged("solver.maxSubSteps = 10", "needs 20 internal steps"), "{id}: {:?}", i.cb.messages());
        let last = i.last_successful_time();
        let want = t0 + 10.0 * solver_step;
        assert!((last - want).abs() < 1e-12, "{id}: fmi2LastSuccessfulTime {last}, expected {want}");
        let mut status = fmi2OK;
        assert_eq!(unsafe { fmi2GetStatus(i.c, fmi2DoStepStatus, &mut status) }, fmi2OK);
        assert_eq!(status, fmi2Discard, "{id}: fmi2DoStepStatus");
    }
}

fn wheelroad(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_wheelroad")).args(args).output().expect("run wheelroad")
}

/// Runs and expects a refusal; returns stderr.
fn refused(args: &[&str]) -> String {
    let o = wheelroad(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!o.status.success(), "wheelroad {args:?} was accepted:\n{}", String::from_utf8_lossy(&o.stdout));
    err
}

/// The command of the issue (10⁹ RK4 steps, ~9 min inside one fmi2DoStep)
/// is refused before anything runs; so are the same bounds by the CLI.
#[test]
fn the_cli_refuses_what_would_hang() {
    let mis2 = fmu_path("Mis2");
    let tatra = fmu_path("Tatra815");
    let (mis2, tatra) = (mis2.to_str().unwrap(), tatra.to_str().unwrap());
    let err = refused(&["simulate", mis2, "--set", "solver.step=1e-12", "--stop", "0.001"]);
    for needle in ["solver.step", "1e-12 s", "[0.000001, 0.1] s", "1e6 RK4 steps per simulated second"] {
        assert!(err.contains(needle), "{needle:?} missing from:\n{err}");
    }
    let cases: [(&[&str], &[&str]); 8] = [
        (&["simulate", mis2, "--set", "body.mass=0"], &["body.mass", "0 kg", "at least 1 kg"]),
        (&["simulate", tatra, "--set", "body.mass=0.5"], &["body.mass", "at least 1 kg"]),
        (&["simulate", mis2, "--set", "solver.maxSubSteps=0"], &["solver.maxSubSteps", "[1, 10000000]"]),
        (
            &["simulate", mis2, "--set", "road.grid.dx=1e-6"],
            &["road.grid.dx", "in [0.0001, 0.1] m", "at most 2e7 samples"],
        ),
        (&["simulate", tatra, "--stop", "1e9", "--step", "1e-3"], &["1e12 communication steps", "more than 1e7"]),
        (
            &[
                "road",
                "generate",
                "--class",
                "C",
                "--length",
                "1e6",
                "--dx",
                "1e-4",
                "--seed",
                "1",
                "--out",
                "/nonexistent/r.csv",
            ],
            &["N = 1e10 samples", "GB"],
        ),
        (&["pavement-load", "--samples", "100000000"], &["RK4 steps", "more than 2e8"]),
        (&["pavement-load", "--dx", "1e-6"], &["dx = 0.000001 m", "must be >= 0.0001 m"]),
    ];
    for (args, needles) in cases {
        let err = refused(args);
        for n in needles {
            assert!(err.contains(n), "{args:?}: {n:?} missing from:\n{err}");
        }
    }
    // Values in range that together are too much work: refused at
    // initialization, named.
    let err = refused(&[
        "simulate",
        mis2,
        "--set",
        "road.source=surface",
        "--set",
        "road.grid.length=100000",
        "--set",
        "road.grid.dx=1e-4",
        "--stop",
        "0.01",
    ]);
    assert!(err.contains("road.grid.length") && err.contains("more than 2e7"), "{err}");
    // A communication step of 200 s needs 2e6 internal steps of 1e-4 s, more
    // than the default solver.maxSubSteps: the step is discarded, the run
    // ends at the last successful time (fmpy's semantics) and says why.
    let o = wheelroad(&["simulate", mis2, "--stop", "200", "--step", "200"]);
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(err.contains("solver.maxSubSteps = 1000000 reached") && err.contains("stopped at t = 100 s"), "{err}");
    assert!(out.contains("t = 0 … 100 s"), "{out}");
}
