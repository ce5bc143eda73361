//! `wheelroad simulate FMU`: the executable on our Tatra815.fmu — CSV in and
//! out (equal to `simulate()` called directly, readable by fmpy), plots, and
//! a clear message and non-zero exit for every kind of bad input.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{fmpy, fmu_path, python};
use wheelroad::master::md::Value;
use wheelroad::master::simulate::{simulate, InputTable, SimOptions};

const INPUT: &str = "time,road.frontRight.z,road.frontLeft.z,vehicle.speed\n\
                     0,0,0,10\n\
                     # a bump under the left track, then faster\n\
                     1,0.05,0.02,10\n\
                     2,0,0,12\n";

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .arg("simulate")
        .arg(fmu_path("Tatra815"))
        .args(args)
        .output()
        .expect("run wheelroad")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Runs and expects success; returns stdout.
fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(o.status.success(), "wheelroad simulate {args:?} failed:\n{}", text(&o.stderr));
    text(&o.stdout)
}

/// Runs and expects failure; returns stderr.
fn fails(args: &[&str]) -> String {
    let o = run(args);
    assert!(!o.status.success(), "wheelroad simulate {args:?} should fail; stdout:\n{}", text(&o.stdout));
    text(&o.stderr)
}

fn write(dir: &Path, name: &str, content: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, content).expect("write test file");
    p
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

#[test]
fn csv_output_equals_simulate_and_fmpy_reads_it() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "in.csv", INPUT);
    let out = dir.path().join("out.csv");
    let record = "body.z,tyre.frontLeft.liftOff,tyre.frontLeft.Fz";
    let stdout = ok(&[
        "--stop",
        "2",
        "--step",
        "1e-3",
        "--set",
        "tyre.contactLaw=bilateral",
        "--set",
        "body.mass=20000",
        "--input",
        s(&input),
        "--record",
        record,
        "--output",
        s(&out),
    ]);
    assert!(stdout.contains("2001 rows"), "{stdout}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    // fmpy's column order: Reals (document order), then Booleans
    assert_eq!(lines[0], "time,tyre.frontLeft.Fz,body.z,tyre.frontLeft.liftOff");
    assert_eq!(lines.len(), 1 + 2001);
    assert_eq!(lines[1].split(',').next(), Some("0.0"));
    assert_eq!(lines[2001].split(',').next(), Some("2.0"));
    assert!(lines[1..].iter().all(|l| l.split(',').count() == 4 && l.ends_with(['0', '1'])));

    // the same run through the library
    let fmu = wheelroad::master::open_fmu(fmu_path("Tatra815")).unwrap();
    let opts = SimOptions {
        stop: Some(2.0),
        step: Some(1e-3),
        start_values: vec![("tyre.contactLaw".into(), Value::Integer(2)), ("body.mass".into(), Value::Real(20000.0))],
        inputs: Some(InputTable::parse_csv(INPUT).unwrap()),
        record: record.split(',').map(String::from).collect(),
        ..Default::default()
    };
    let r = simulate(&fmu, &opts).unwrap();
    assert_eq!(csv, r.to_csv_string());
    // the start values took effect: the bump moves the body
    assert!(r.column("body.z").unwrap().iter().any(|z| z.abs() > 1e-4));

    let Some(py) = python() else { return };
    let v = fmpy(&py, &["readcsv", s(&out)]);
    assert_eq!(v["rows"], 2001);
    assert_eq!(v["columns"], serde_json::json!(["time", "tyre.frontLeft.Fz", "body.z", "tyre.frontLeft.liftOff"]));
    let last: Vec<f64> = lines[2001].split(',').map(|x| x.parse().unwrap()).collect();
    // repr strings: serde_json's default float parsing is not always exact
    let got: Vec<f64> = v["last"].as_array().unwrap().iter().map(|x| x.as_str().unwrap().parse().unwrap()).collect();
    assert_eq!(got, last);
}

#[test]
fn summary_defaults_and_debug_logging() {
    // DefaultExperiment: 0 … 10 s; all outputs recorded
    let out = ok(&[]);
    assert!(out.contains("t = 0 … 10 s"), "{out}");
    for needle in ["variable", "min", "max", "final", "tyre.rearLeft2.Fz", "body.az", "m/s2", "tyre.frontRight.liftOff"]
    {
        assert!(out.contains(needle), "{needle} missing:\n{out}");
    }
    let o = run(&["--stop", "0.002", "--step", "1e-3", "--debug-logging", "--log", "ok"]);
    assert!(o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains("[fmi2OK] Tatra815 (logCalls): fmi2DoStep"), "{err}");
    // without --debug-logging the FMU logs nothing at level ok
    let o = run(&["--stop", "0.002", "--step", "1e-3", "--log", "ok"]);
    assert!(o.status.success() && o.stderr.is_empty(), "{}", text(&o.stderr));
}

#[test]
fn plots_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let input = write(dir.path(), "in.csv", INPUT);
    for name in ["plot.png", "plot.svg"] {
        let p = dir.path().join(name);
        ok(&[
            "--stop",
            "2",
            "--input",
            s(&input),
            "--record",
            "body.z,body.az,tyre.frontLeft.Fz,tyre.frontLeft.liftOff",
            "--plot",
            s(&p),
        ]);
        let bytes = std::fs::read(&p).unwrap();
        if name.ends_with(".png") {
            assert!(bytes.len() > 10_000 && bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "{} bytes", bytes.len());
        } else {
            let svg = text(&bytes);
            for label in ["[m]", "[m/s2]", "[N]", "time [s]", "body.az", "tyre.frontLeft.liftOff"] {
                assert!(svg.contains(label), "SVG lacks {label}");
            }
        }
    }
    // ordinary permissions (not the temporary file's 0600)
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        let mode = std::fs::metadata(dir.path().join("plot.png")).unwrap().permissions().mode();
        assert_ne!(mode & 0o077, 0, "mode {mode:o}");
    }
    // only the plots: no temporary files left behind
    let mut names: Vec<String> =
        std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["in.csv", "plot.png", "plot.svg"]);
    assert!(fails(&["--plot", "x.pdf"]).contains("must end in .png or .svg"));
}

#[test]
fn bad_start_values() {
    let cases: [(&str, &[&str]); 6] = [
        ("body.mas=1", &["no variable \"body.mas\"; did you mean body.mass?"]),
        ("body.mass=-1", &["body.mass", "-1 kg", "at least 1 kg"]),
        ("vehicle.speed=1000", &["vehicle.speed", "1000 m/s", "in [0, 100] m/s"]),
        ("tyre.contactLaw=sticky", &["tyre.contactLaw", "\"sticky\" is not one of unilateral, bilateral"]),
        ("tyre.frontLeft.Fz=3", &["tyre.frontLeft.Fz is an output and cannot be set"]),
        ("body.mass", &["expected NAME=VALUE"]),
    ];
    for (arg, needles) in cases {
        let err = fails(&["--set", arg]);
        for n in needles {
            assert!(err.contains(n), "--set {arg}: {n:?} missing from:\n{err}");
        }
    }
    assert!(fails(&["--set", "solver.maxSubSteps=1.5"]).contains("not a 32-bit integer"));
    assert!(fails(&["--set", "body.mass=heavy"]).contains("\"heavy\" is not a number"));
    assert!(fails(&["--set", "body.mass=inf"]).contains("not a finite number"));
    // an enumeration by number works, a number that is no item does not;
    // the last --set of a name wins
    ok(&["--stop", "0.01", "--set", "tyre.contactLaw=2"]);
    ok(&["--stop", "0.01", "--set", "geometry.c=5", "--set", "geometry.c=0.66"]);
    assert!(fails(&["--set", "tyre.contactLaw=3"]).contains("3 is not an item of ContactLaw"));
}

#[test]
fn bad_input_csv() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("time,road.frontRight.z\n0,0\n# note\n1,0.05\n0.5,0\n", "line 5: time 0.5 is before the time 1.0 of line 4"),
        (
            "time,road.frontRight.z,vehicle.speed\n0,0,10\n1,0.05\n",
            "line 3: 2 values, the header has 3 columns (missing vehicle.speed)",
        ),
        ("time,road.frontRight.z\n0,0\n1,high\n", "line 3: column \"road.frontRight.z\": \"high\" is not a number"),
        (
            "time,road.frontright.z\n0,0\n",
            "line 1: column \"road.frontright.z\": no variable \"road.frontright.z\"; did you mean road.frontRight.z",
        ),
        ("time,body.z\n0,0\n", "line 1: column \"body.z\" is not an input variable"),
        ("", "empty CSV"),
    ];
    for (i, (csv, msg)) in cases.iter().enumerate() {
        let p = write(dir.path(), &format!("bad{i}.csv"), csv);
        let err = fails(&["--input", s(&p)]);
        assert!(err.contains(msg) && err.contains(&format!("bad{i}.csv")), "expected {msg:?} in:\n{err}");
    }
    assert!(fails(&["--input", "/nonexistent/in.csv"]).contains("cannot read /nonexistent/in.csv"));
}

#[test]
fn bad_record_names() {
    let err = fails(&["--record", "body.z,body.zz"]);
    assert!(err.contains("--record: no variable \"body.zz\"; did you mean body.az, body.z?"), "{err}");
}

#[test]
fn fmu_error_exits_non_zero_with_the_fmu_log() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    // in range for the XML (min 0), rejected by the FMU's own consistency check
    let err = fails(&["--set", "geometry.c=5", "--output", s(&out)]);
    assert!(err.contains("fmi2ExitInitializationMode returned fmi2Error"), "{err}");
    assert!(err.contains("[fmi2Error] Tatra815 (logStatusError)") && err.contains("geometry.c = 5 m"), "{err}");
    assert!(!out.exists(), "no output file after a failed run");
    // the log line is shown once even when --log hides errors as they come
    let err = fails(&["--set", "geometry.c=5", "--log", "fatal"]);
    assert_eq!(err.matches("geometry.c = 5 m").count(), 1, "{err}");
    let err = fails(&["--set", "geometry.c=5"]);
    assert_eq!(err.matches("geometry.c = 5 m").count(), 1, "{err}");
}

#[test]
fn progress_callback_sees_every_step_and_changes_nothing() {
    use std::sync::{Arc, Mutex};
    use wheelroad::master::simulate::Progress;
    let fmu = wheelroad::master::open_fmu(fmu_path("Tatra815")).unwrap();
    let base = SimOptions { stop: Some(0.5), step: Some(1e-3), ..Default::default() };
    let plain = simulate(&fmu, &base).unwrap();
    let seen = Arc::new(Mutex::new(Vec::new()));
    let s2 = seen.clone();
    let opts = SimOptions { progress: Some(Progress(Arc::new(move |t| s2.lock().unwrap().push(t)))), ..base };
    let with = simulate(&fmu, &opts).unwrap();
    assert_eq!(plain, with);
    let times: Vec<f64> = with.rows[1..].iter().map(|r| r[0]).collect();
    assert_eq!(*seen.lock().unwrap(), times);
}

/// An FMU that cannot be opened is named with its cause, and the path and the cause are each
/// said once (the error's message carries them; the cause is not also the error's `source()`,
/// which the CLI's chain printing would add again).
#[test]
fn an_fmu_that_cannot_be_opened_names_its_cause_once() {
    let dir = tempfile::tempdir().unwrap();
    let not_zip = write(dir.path(), "text.fmu", "not a zip file\n");
    let missing = dir.path().join("missing.fmu");
    for (fmu, cause) in [(&missing, "No such file or directory"), (&not_zip, "not a zip archive")] {
        let o = Command::new(env!("CARGO_BIN_EXE_wheelroad")).arg("simulate").arg(fmu).output().unwrap();
        assert!(!o.status.success());
        let err = text(&o.stderr);
        assert!(err.contains(&format!("cannot open the FMU: {}", fmu.display())), "{err}");
        assert_eq!(err.matches(cause).count(), 1, "{err}");
        assert_eq!(err.matches(&*fmu.display().to_string()).count(), 1, "{err}");
    }
}

/// The same for `wheelroad cosim` (an .ssp missing, not a zip file, empty) and for a sweep
/// SPEC's `fmu`: the file is named once, with what is wrong.
#[test]
fn a_system_or_a_sweep_fmu_that_cannot_be_opened_is_named_once() {
    let dir = tempfile::tempdir().unwrap();
    let not_zip = write(dir.path(), "text.ssp", "not a zip file\n");
    let empty = write(dir.path(), "empty.ssp", "");
    let missing = dir.path().join("missing.ssp");
    for (ssp, cause) in [
        (&missing, "No such file or directory"),
        (&not_zip, "not a zip archive (an .fmu or .ssp is a zip file)"),
        (&empty, "not an .ssp archive"),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_wheelroad")).arg("cosim").arg(ssp).output().unwrap();
        assert!(!o.status.success());
        let err = text(&o.stderr);
        assert!(err.contains(&format!("cannot open the system: {}: {cause}", ssp.display())), "{err}");
        assert_eq!(err.matches(&*ssp.display().to_string()).count(), 1, "{err}");
    }
    let fmu = dir.path().join("missing.fmu");
    let spec = write(
        dir.path(),
        "spec.json",
        &format!(r#"{{"fmu": {:?}, "stop": 1, "outputs": ["x"]}}"#, fmu.display().to_string()),
    );
    let o = Command::new(env!("CARGO_BIN_EXE_wheelroad")).arg("sweep").arg(&spec).output().unwrap();
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains(&format!("$.fmu: {}: No such file or directory", fmu.display())), "{err}");
    assert_eq!(err.matches(&*fmu.display().to_string()).count(), 1, "{err}");
}

/// An output file that cannot be written is refused before the run, not after it: `simulate`,
/// `cosim` and `sweep` with an output into a folder that does not exist stop before they open
/// the FMU or the system (a missing one here, which would be the error otherwise), naming the
/// option and the folder; nothing is written.
#[test]
fn an_output_into_a_missing_folder_is_refused_before_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no such folder");
    let spec = write(dir.path(), "spec.json", r#"{"fmu": "missing.fmu", "stop": 1, "outputs": ["x"]}"#);
    let runs: [(&[&str], &str); 4] = [
        (&["simulate", "missing.fmu", "--output"], "--output"),
        (&["simulate", "missing.fmu", "--plot"], "--plot"),
        (&["cosim", "missing.ssp", "--output"], "--output"),
        (&["sweep", spec.to_str().unwrap(), "--out"], "--out"),
    ];
    for (args, flag) in runs {
        let file = missing.join(if flag == "--plot" { "p.png" } else { "r.csv" });
        let o = Command::new(env!("CARGO_BIN_EXE_wheelroad")).args(args).arg(&file).output().unwrap();
        assert!(!o.status.success(), "{args:?}");
        let err = text(&o.stderr);
        let want = format!("error: {flag} {}: {} does not exist", file.display(), missing.display());
        assert_eq!(err.trim_end(), want, "{args:?}");
    }
    assert!(!missing.exists());
}
