//! Mis2.fmu end to end: fmpy, the bundled master and a direct Rust run of
//! the model over the 5 cm step of Mišún 1990 (docs/mis2.md) (road source `surface`),
//! and the road source `inputs` fed with the same step sampled at
//! `road.previewX` (fmpy's validation of every FMU, Mis2 included, is in
//! tests/fmpy_cross.rs).

mod common;

use common::*;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{simulate, InputTable, SimOptions, SimResult};
use wheelroad::vehicle::mis2::Mis2;

/// The step of the issue: 5 cm at x = 1 m, road source `surface` (3),
/// type `step` (2), a 10 m grid.
const STEP_SURFACE: [(&str, f64); 5] = [
    ("road.source", 3.0),
    ("road.surface.type", 2.0),
    ("road.surface.height", 0.05),
    ("road.surface.start", 1.0),
    ("road.grid.length", 10.0),
];

fn start_values(list: &[(&str, f64)]) -> Vec<(String, Value)> {
    list.iter()
        .map(|(n, v)| {
            let v = if ["road.source", "road.surface.type"].contains(n) {
                Value::Integer(*v as i32)
            } else {
                Value::Real(*v)
            };
            (n.to_string(), v)
        })
        .collect()
}

fn fmpy_start_args(list: &[(&str, f64)]) -> Vec<String> {
    list.iter()
        .flat_map(|(n, v)| {
            let v = if ["road.source", "road.surface.type"].contains(n) {
                format!("{}", *v as i32)
            } else {
                format!("{v:?}")
            };
            ["--start".to_string(), format!("{n}={v}")]
        })
        .collect()
}

const RECORD: [&str; 11] = [
    "vehicle.x",
    "vehicle.speed",
    "wheel.y",
    "body.y",
    "tyre.Fx",
    "tyre.Fy",
    "tyre.FR",
    "drive.clutch.torque",
    "drive.clutch.torqueRatio",
    "road.envelope",
    "road.previewX",
];

/// An engine torque that rises 0 → 300 N·m over the first second (exercises an input).
fn torque_input() -> InputTable {
    InputTable::new(
        vec!["time".into(), "drive.engine.torque".into()],
        vec![vec![0.0, 0.0], vec![1.0, 300.0], vec![1.2, 300.0]],
    )
    .unwrap()
}

fn run_master(inputs: InputTable, starts: &[(&str, f64)], stop: f64) -> SimResult {
    master_simulate("Mis2", stop, 1e-3, &inputs, start_values(starts), &RECORD)
}

fn run_fmpy(
    py: &std::path::Path,
    inputs: &InputTable,
    starts: &[(&str, f64)],
    stop: f64,
) -> (Vec<String>, Vec<Vec<f64>>) {
    let dir = tempfile::tempdir().unwrap();
    let inp = dir.path().join("in.csv");
    write_input_csv(inputs, &inp);
    let out = dir.path().join("out.csv");
    let fmu = fmu_path("Mis2");
    let stop = format!("{stop}");
    let mut args: Vec<String> =
        ["simulate", fmu.to_str().unwrap(), out.to_str().unwrap(), "--stop", &stop, "--step", "1e-3"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    args.extend(["--input".to_string(), inp.to_str().unwrap().to_string(), "--record".into(), RECORD.join(",")]);
    args.extend(fmpy_start_args(starts));
    let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    fmpy(py, &a);
    read_csv(&out)
}

#[test]
fn mis2_step_fmpy_master_and_direct_rust_agree() {
    let master = run_master(torque_input(), &STEP_SURFACE, 1.2);
    assert_eq!(master.rows.len(), 1201);
    let fy = master.column("tyre.Fy").unwrap();
    let peak = fy.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak > 1.3 * 5448.0 * 9.81, "the step shows in the forces: peak {peak} N");
    let speed = master.column("vehicle.speed").unwrap();
    assert!((speed[0] - 10.0 / 3.6).abs() < 1e-12);

    // A direct Rust run of the model: the C boundary adds nothing.
    let grid = master.column("time").unwrap();
    let record: Vec<String> = master.columns[1..].to_vec();
    let direct = direct_run::<Mis2>(&grid, &torque_input(), &STEP_SURFACE, &record);
    assert_tables_agree("master vs direct Rust", (&master.columns, &master.rows), (&master.columns, &direct), 0.0);

    let Some(py) = python() else { return };
    let (h, rows) = run_fmpy(&py, &torque_input(), &STEP_SURFACE, 1.2);
    assert_tables_agree("fmpy vs master", (&h, &rows), (&master.columns, &master.rows), 1e-9);
}

/// Source `inputs`: road.z(t) = the step at road.previewX(t) of the surface
/// run (a CSV as an external road model would give it), against the
/// surface run. The edge is known only to the 1 mm grid and to the input
/// spacing v·h = 2.8 mm (between two samples the FMU's profile is linear: a
/// 2.8 mm ramp instead of a vertical edge), so the runs agree to a
/// tolerance, not to round-off: peak F_y within 2 %, wheel.y within 2 mm,
/// speed within 1 cm/s.
#[test]
fn mis2_inputs_source_fed_at_preview_x_matches_the_surface_step() {
    let surface = run_master(torque_input(), &STEP_SURFACE, 1.0);
    let time = surface.column("time").unwrap();
    let preview = surface.column("road.previewX").unwrap();
    let mut rows = Vec::new();
    for (&t, &xp) in time.iter().zip(&preview) {
        let torque = 300.0 * t.min(1.0);
        rows.push(vec![t, torque, if xp >= 1.0 { 0.05 } else { 0.0 }]);
    }
    let road = InputTable::new(vec!["time".into(), "drive.engine.torque".into(), "road.z".into()], rows).unwrap();
    let inputs = run_master(road.clone(), &[], 1.0);
    let col = |r: &SimResult, n: &str| r.column(n).unwrap();
    let peak = |v: Vec<f64>| v.iter().cloned().fold(f64::MIN, f64::max);
    let (pa, pb) = (peak(col(&surface, "tyre.Fy")), peak(col(&inputs, "tyre.Fy")));
    let dy =
        col(&surface, "wheel.y").iter().zip(col(&inputs, "wheel.y")).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let dv = col(&surface, "vehicle.speed")
        .iter()
        .zip(col(&inputs, "vehicle.speed"))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!(
        "inputs vs surface: peak F_y {pb:.1} vs {pa:.1} N ({:.2e}), |d wheel.y| <= {dy:.2e} m, |d v| <= {dv:.2e} m/s",
        (pa - pb).abs() / pa
    );
    assert!((pa - pb).abs() < 0.02 * pa, "peak F_y {pa} vs {pb}");
    // Measured: 2.8e-5, 1.1 mm, 5.5 mm/s (the edge is a 2.8 mm ramp between two input samples).
    assert!(dy < 2e-3 && dv < 1e-2, "{dy} {dv}");

    let Some(py) = python() else { return };
    let (h, rows) = run_fmpy(&py, &road, &[], 1.0);
    assert_tables_agree("fmpy vs master (inputs)", (&h, &rows), (&inputs.columns, &inputs.rows), 1e-9);
}

/// fmi2SetupExperiment's stopTime reaches the model: a Magic-Formula Mis2 at 100 km/h on a
/// 100 m flat grid with stopTime 10 s is refused at fmi2ExitInitializationMode, the log naming
/// `road.grid.length` and the length the run needs (v0·T + R + 1 m = 277.8 + 0.5 + 1 → 280 m);
/// with stopTime not passed (stopTimeDefined = false) it initializes and runs until the step
/// that leaves the grid; a grid of 300 m runs the whole 10 s.
#[test]
fn mis2_stop_time_from_setup_experiment_checks_the_road_grid() {
    let fmu = open_fmu(fmu_path("Mis2")).unwrap();
    let starts = |len: f64| -> Vec<(String, Value)> {
        vec![
            ("tyre.law".into(), Value::Integer(2)),
            ("road.source".into(), Value::Integer(3)),
            ("road.surface.type".into(), Value::Integer(1)),
            ("vehicle.speed0".into(), Value::Real(100.0 / 3.6)),
            ("road.grid.length".into(), Value::Real(len)),
        ]
    };
    let opts = |len: f64, set_stop_time: bool| SimOptions {
        stop: Some(10.0),
        step: Some(1e-2),
        set_stop_time,
        start_values: starts(len),
        record: vec!["vehicle.x".into()],
        ..Default::default()
    };
    let e = simulate(&fmu, &opts(100.0, true)).unwrap_err().to_string();
    assert!(e.contains("fmi2ExitInitializationMode"), "refused at initialization: {e}");
    assert!(e.contains("road.grid.length") && e.contains(">= 280 m"), "{e}");
    // Without stopTime the model cannot know the run: it starts and fails at the step leaving the grid.
    let e = simulate(&fmu, &opts(100.0, false)).unwrap_err().to_string();
    assert!(e.contains("fmi2DoStep") && e.contains("left the road grid"), "{e}");
    let r = simulate(&fmu, &opts(300.0, true)).unwrap();
    let t = r.column("time").unwrap();
    assert!((t[t.len() - 1] - 10.0).abs() < 1e-9, "ran to the stop time: {:?}", t.last());
}
