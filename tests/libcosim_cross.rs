//! libcosim (the Open Simulation Platform's master, through libcosimpy pinned in
//! tests/python/requirements.txt) on the FMUs: it ignores every Enumeration variable of the
//! default FMUs (the failure this checks stays understood), loads the integer-switch FMUs of
//! `wheelroad fmu --enumerations-as-integers` with no ignored variable, sets their switches and
//! a tunable parameter mid-run, and gives the results of a direct Rust run of the model.

mod common;

use std::path::{Path, PathBuf};

use common::*;
use wheelroad::model::{Model, StepOutcome};
use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

/// The venv Python, when it has libcosimpy (else the test is skipped, unless
/// WHEELROAD_REQUIRE_FMPY is set: CI installs tests/python/requirements.txt).
fn cosim_python() -> Option<PathBuf> {
    let py = python()?;
    let ok =
        std::process::Command::new(&py).args(["-c", "import libcosimpy"]).output().is_ok_and(|o| o.status.success());
    if !ok {
        assert!(std::env::var_os("WHEELROAD_REQUIRE_FMPY").is_none(), "{} has no libcosimpy", py.display());
        eprintln!("skipping: {} has no libcosimpy (pip install -r tests/python/requirements.txt)", py.display());
        return None;
    }
    Some(py)
}

/// Runs tests/python/cosim_tool.py; returns libcosim's log lines (stdout before the JSON).
fn cosim(py: &Path, args: &[&str]) -> Vec<String> {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/cosim_tool.py");
    let out = std::process::Command::new(py).arg(&script).args(args).output().expect("run python");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "cosim_tool.py {args:?} failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    text.lines()
        .filter(|l| !l.starts_with('{') && !l.starts_with('[') || l.contains("[warning]"))
        .map(String::from)
        .collect()
}

fn integer_switch_fmus() -> (tempfile::TempDir, PathBuf, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let lib = library();
    for m in wheelroad::registry::MODELS.iter().filter(|m| ["Tatra815", "Mis2"].contains(&m.fmi.identifier)) {
        wheelroad::fmu::package::write_fmu_as(m, &lib, dir.path(), true).unwrap();
    }
    let (t, m) = (dir.path().join("Tatra815.fmu"), dir.path().join("Mis2.fmu"));
    (dir, t, m)
}

#[test]
fn libcosim_ignores_enumerations_but_keeps_every_integer_switch() {
    let Some(py) = cosim_python() else { return };
    for id in ["Tatra815", "Mis2"] {
        // Every Enumeration variable of the model is one "not supported" line.
        let m = wheelroad::registry::by_identifier(id).unwrap();
        let n = (m.model_description)().matches("<Enumeration declaredType").count();
        assert!(n >= 6, "{id}: {n} Enumeration variables");
        let fmu = fmu_path(id);
        let log = cosim(&py, &["variables", fmu.to_str().unwrap()]);
        let ignored: Vec<&String> =
            log.iter().filter(|l| l.contains("Enumeration variable type not supported")).collect();
        assert_eq!(ignored.len(), n, "{}: {log:?}", fmu.display());
        assert!(ignored.iter().any(|l| l.contains("road.source")));
    }
    let (_dir, tatra, mis2) = integer_switch_fmus();
    for fmu in [&tatra, &mis2] {
        let log = cosim(&py, &["variables", fmu.to_str().unwrap()]);
        assert!(log.iter().all(|l| !l.contains("not supported")), "{}: {log:?}", fmu.display());
    }
}

/// Tatra815 (integer switches) with the bilateral contact law (`tyre.contactLaw` = 2, an
/// Integer switch here) and a 5 t payload put on the body at t = 0.5 s (`body.mass` tunable,
/// set by libcosim's override manipulator): libcosim and a direct Rust run of the model agree
/// to 1e-9 relative.
#[test]
fn libcosim_sets_a_switch_and_a_tunable_payload_and_agrees_with_the_model() {
    let Some(py) = cosim_python() else { return };
    let (dir, tatra, _) = integer_switch_fmus();
    let out = dir.path().join("libcosim.csv");
    let record: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).chain(["body.z".to_string()]).collect();
    let log = cosim(
        &py,
        &[
            "simulate",
            tatra.to_str().unwrap(),
            out.to_str().unwrap(),
            "--stop",
            "1",
            "--step",
            "1e-3",
            "--start",
            "tyre.contactLaw=2",
            "--change",
            "0.5:body.mass=27950",
            "--record",
            &record.join(","),
        ],
    );
    assert!(log.iter().all(|l| !l.contains("not supported")), "{log:?}");
    let (h, rows) = read_csv(&out);
    // The same run in Rust.
    let t = Tatra815::table();
    let mut m = Tatra815::default();
    t.set_choice(&mut m, "tyre.contactLaw", "2").unwrap();
    m.initialize(0.0).unwrap();
    let mut direct = Vec::new();
    for k in 0..1000 {
        // libcosim's clock counts integer nanoseconds: t = (k·10⁶ ns) / 10⁹.
        let time = (k as f64 * 1e6) / 1e9;
        if k == 500 {
            t.set_real(&mut m, "body.mass", 27_950.0).unwrap();
            m.tunable_changed().unwrap();
        }
        assert_eq!(m.do_step(time, 1e-3).unwrap(), StepOutcome::Done);
        let mut row = vec![((k + 1) as f64 * 1e6) / 1e9];
        row.extend(m.tyre_forces());
        row.push(m.displacements()[0]);
        direct.push(row);
    }
    let names: Vec<String> = std::iter::once("time".to_string()).chain(record).collect();
    assert_tables_agree("libcosim vs direct Rust", (&h, &rows), (&names, &direct), 1e-9);
    // The payload shows: the body sinks after 0.5 s.
    let z: Vec<f64> = rows.iter().map(|r| r[7]).collect();
    assert!(z[999] < z[499] - 1e-3, "body.z {} -> {}", z[499], z[999]);
}
