//! Runs with a mid-run change in three masters: the bundled master's instance layer (the FMU's
//! library loaded as any importer loads it), fmpy's FMU2Slave driven by a loop
//! (`fmpy_tool.py steprun`: `simulate_fmu` cannot set a value mid-run) and libcosim
//! (`cosim_tool.py simulate`, its override manipulator, on the integer-switch FMUs). The
//! changes: a Mis2 gear shift by the tunable `drive.gear` parameter, one by the input
//! `drive.gearCommand`, and a 5 t payload on Tatra815 (`body.mass`). fmpy = master within 1e-9,
//! libcosim = master within 1e-9 relative (of each column's largest magnitude).

mod common;

use std::path::{Path, PathBuf};

use common::*;
use wheelroad::master::instance::Instance;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;

const H: f64 = 1e-3;
const STEPS: usize = 1000;
const AT: usize = 500;

struct Run {
    id: &'static str,
    starts: Vec<(&'static str, Value)>,
    change: (&'static str, Value),
    record: Vec<String>,
}

fn text(v: &Value) -> String {
    match v {
        Value::Real(x) => format!("{x:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

fn runs() -> Vec<Run> {
    let mis2: Vec<String> = [
        "vehicle.speed",
        "drive.engine.speed",
        "wheel.speed",
        "drive.clutch.torque",
        "tyre.FT",
        "energy.total",
        "drive.ratioInUse",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let start = vec![("vehicle.speed0", Value::Real(30.0 / 3.6)), ("drive.engine.torque", Value::Real(300.0))];
    let mut by_command = start.clone();
    by_command.push(("drive.gearCommand", Value::Integer(4)));
    vec![
        Run { id: "Mis2", starts: start, change: ("drive.gear", Value::Integer(2)), record: mis2.clone() },
        Run { id: "Mis2", starts: by_command, change: ("drive.gearCommand", Value::Integer(5)), record: mis2 },
        Run {
            id: "Tatra815",
            starts: vec![],
            change: ("body.mass", Value::Real(27_950.0)),
            record: TYRES.iter().map(|t| format!("tyre.{t}.Fz")).chain(["body.z".to_string()]).collect(),
        },
    ]
}

/// The bundled master's instance layer on `fmu`: the starts before initialization, the change
/// before the step from t = AT·H, steps of H; the recorded values after every step.
fn master_run(fmu: &Path, r: &Run) -> (Vec<String>, Vec<Vec<f64>>) {
    let f = open_fmu(fmu).unwrap();
    let i = Instance::new(&f, "midrun", false).unwrap();
    for (n, v) in &r.starts {
        i.set_by_name(n, v.clone()).unwrap();
    }
    i.setup_experiment(0.0, Some(STEPS as f64 * H)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let mut rows = Vec::new();
    for k in 0..STEPS {
        if k == AT {
            i.set_by_name(r.change.0, r.change.1.clone()).unwrap();
        }
        i.do_step(k as f64 * H, H).unwrap();
        let mut row = vec![(k + 1) as f64 * H];
        for n in &r.record {
            match i.get_by_name(n).unwrap() {
                Value::Real(x) => row.push(x),
                v => panic!("{n}: {v:?}"),
            }
        }
        rows.push(row);
    }
    i.terminate().unwrap();
    let names = std::iter::once("time".to_string()).chain(r.record.iter().cloned()).collect();
    (names, rows)
}

fn tool_args(r: &Run, fmu: &Path, out: &Path) -> Vec<String> {
    let mut a: Vec<String> = vec![
        fmu.display().to_string(),
        out.display().to_string(),
        "--stop".into(),
        format!("{:?}", STEPS as f64 * H),
        "--step".into(),
        format!("{H:?}"),
    ];
    for (n, v) in &r.starts {
        a.extend(["--start".to_string(), format!("{n}={}", text(v))]);
    }
    a.extend([
        "--change".to_string(),
        format!("{:?}:{}={}", AT as f64 * H, r.change.0, text(&r.change.1)),
        "--record".into(),
        r.record.join(","),
    ]);
    a
}

fn cosim_python(py: &Path) -> bool {
    let ok =
        std::process::Command::new(py).args(["-c", "import libcosimpy"]).output().is_ok_and(|o| o.status.success());
    assert!(ok || std::env::var_os("WHEELROAD_REQUIRE_FMPY").is_none(), "{} has no libcosimpy", py.display());
    ok
}

fn integer_switch_fmus(dir: &Path) -> PathBuf {
    let lib = library();
    for m in wheelroad::registry::MODELS.iter().filter(|m| ["Tatra815", "Mis2"].contains(&m.fmi.identifier)) {
        wheelroad::fmu::package::write_fmu_as(m, &lib, dir, true).unwrap();
    }
    dir.to_path_buf()
}

#[test]
fn a_mid_run_change_gives_the_same_run_in_the_master_fmpy_and_libcosim() {
    let dir = tempfile::tempdir().unwrap();
    let py = python();
    let ints = py.as_deref().filter(|p| cosim_python(p)).map(|_| integer_switch_fmus(dir.path()));
    for (n, r) in runs().iter().enumerate() {
        let what = format!("{} {}={}", r.id, r.change.0, text(&r.change.1));
        let master = master_run(&fmu_path(r.id), r);
        // The change shows at the step after it is set, not before.
        let col = |name: &str| master.0.iter().position(|c| c == name).unwrap();
        let watch = if r.id == "Mis2" { col("drive.engine.speed") } else { col("body.z") };
        let (a, b, c) = (master.1[AT - 2][watch], master.1[AT - 1][watch], master.1[AT][watch]);
        assert!((c - b).abs() > 10.0 * (b - a).abs(), "{what}: {a} {b} {c}");
        if r.id == "Mis2" {
            let i = col("drive.ratioInUse");
            assert_ne!(master.1[AT - 1][i], master.1[AT][i], "{what}");
        }
        let Some(py) = py.as_deref() else { continue };
        let out = dir.path().join(format!("fmpy{n}.csv"));
        let args = tool_args(r, &fmu_path(r.id), &out);
        let mut a: Vec<&str> = vec!["steprun"];
        a.extend(args.iter().map(|s| s.as_str()));
        fmpy(py, &a);
        let (h, rows) = read_csv(&out);
        // steprun writes the values at t = 0 too; the master's rows start after the first step.
        assert_eq!(rows[0][0], 0.0, "{what}: steprun's first row");
        assert_tables_agree(&format!("fmpy vs master, {what}"), (&h, &rows[1..]), (&master.0, &master.1), 1e-9);
        let Some(ints) = &ints else { continue };
        let fmu = ints.join(format!("{}.fmu", r.id));
        // The integer-switch FMU has the same interface but its Enumerations: the master on it.
        let master_int = master_run(&fmu, r);
        assert_tables_agree(
            &format!("integer switches, {what}"),
            (&master_int.0, &master_int.1),
            (&master.0, &master.1),
            0.0,
        );
        let out = dir.path().join(format!("libcosim{n}.csv"));
        let args = tool_args(r, &fmu, &out);
        let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/cosim_tool.py");
        let o = std::process::Command::new(py).arg(&script).arg("simulate").args(&args).output().unwrap();
        let log = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(o.status.success(), "{what}: cosim_tool.py failed:\n{log}\n{}", String::from_utf8_lossy(&o.stderr));
        assert!(!log.contains("not supported"), "{what}: {log}");
        let (h, rows) = read_csv(&out);
        assert_tables_agree(&format!("libcosim vs master, {what}"), (&h, &rows), (&master.0, &master.1), 1e-9);
    }
}
