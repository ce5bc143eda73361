//! fmpy (pinned, in .venv) against the bundled master and a direct Rust run
//! of the model: validation, static loads, a road step input (with an input
//! event between grid points, so fmpy inserts a communication point), a
//! discarded step, and fmpy's load/unload cycles.

mod common;

use common::*;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{simulate, InputTable, SimOptions, SimResult};
use wheelroad::vehicle::tatra815::Tatra815;

/// The road step input: the front tyres rise 20 mm at t = 1.0005 s (between
/// communication points: fmpy inserts one there), the rear tyres at
/// t = 1.5 s (on the grid), the speed ramps 10 → 12 m/s (interpolated).
fn step_input() -> InputTable {
    let mut header = vec!["time".to_string()];
    header.extend(TYRES.iter().map(|t| format!("road.{t}.z")));
    header.push("vehicle.speed".into());
    let row = |t: f64, front: f64, rear: f64| {
        let mut r = vec![t, front, front, rear, rear, rear, rear];
        r.push(10.0 + 2.0 * t / 3.0);
        r
    };
    let rows = vec![
        row(0.0, 0.0, 0.0),
        row(1.0005, 0.0, 0.0),
        row(1.0005, 0.02, 0.0),
        row(1.5, 0.02, 0.0),
        row(1.5, 0.02, 0.02),
        row(3.0, 0.02, 0.02),
    ];
    InputTable::new(header, rows).unwrap()
}

fn tatra_fmu() -> std::path::PathBuf {
    fmu_path("Tatra815")
}

#[test]
fn fmpy_validates_every_fmu() {
    let Some(py) = python() else { return };
    for m in wheelroad::registry::MODELS {
        let path = fmu_path(m.fmi.identifier);
        let v = fmpy(&py, &["validate", path.to_str().unwrap()]);
        assert_eq!(v["problems"], serde_json::json!([]), "{}: {v}", m.fmi.identifier);
        assert_eq!(v["guid"], serde_json::json!((m.fmi.guid)()));
    }
}

#[test]
fn zero_road_gives_the_static_loads_in_fmpy_and_the_master() {
    let fz0 = Tatra815::default().static_loads();
    let names: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    let check = |what: &str, header: &[String], rows: &[Vec<f64>]| {
        assert!((rows.last().unwrap()[0] - 5.0).abs() < 1e-12, "{what} ran to 5 s");
        assert_eq!(rows.len(), 5001, "{what}");
        for row in rows {
            let mut sum = 0.0;
            for (j, n) in names.iter().enumerate() {
                let i = header.iter().position(|h| h == n).unwrap();
                assert!(
                    (row[i] - fz0[j]).abs() <= 1e-9 * fz0[j],
                    "{what}: {n} = {} at t = {}, static {}",
                    row[i],
                    row[0],
                    fz0[j]
                );
                sum += row[i];
            }
            assert!((sum - 255_060.0).abs() <= 1e-4 * 255_060.0, "{what}: sum {sum} N");
        }
    };
    let fmu = open_fmu(tatra_fmu()).unwrap();
    let opts = SimOptions { stop: Some(5.0), step: Some(1e-3), record: names.clone(), ..Default::default() };
    let r = simulate(&fmu, &opts).unwrap();
    check("master", &r.columns, &r.rows);
    let Some(py) = python() else { return };
    let out = tempfile::NamedTempFile::new().unwrap();
    fmpy(
        &py,
        &[
            "simulate",
            tatra_fmu().to_str().unwrap(),
            out.path().to_str().unwrap(),
            "--stop",
            "5",
            "--step",
            "1e-3",
            "--record",
            &names.join(","),
        ],
    );
    let (h, rows) = read_csv(out.path());
    check("fmpy", &h, &rows);
}

#[test]
fn step_input_fmpy_master_and_direct_rust_agree() {
    let inputs = step_input();
    let fmu = open_fmu(tatra_fmu()).unwrap();
    let opts = SimOptions {
        stop: Some(3.0),
        step: Some(1e-3),
        inputs: Some(inputs.clone()),
        start_values: vec![("tyre.frontLeft.c".into(), Value::Real(2500.0))],
        ..Default::default()
    };
    let master: SimResult = simulate(&fmu, &opts).unwrap();
    let grid: Vec<f64> = master.column("time").unwrap();
    assert!(grid.iter().any(|t| (t - 1.0005).abs() < 1e-12), "an extra communication point at the input event");
    assert_eq!(grid.len(), 3002);
    let fz = master.column("tyre.frontRight.Fz").unwrap();
    let peak = fz.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak > 1.2 * 33_207.6, "the step shows in the forces: peak {peak} N");

    // A direct Rust run of the model: the C boundary adds nothing.
    let record: Vec<String> = master.columns[1..].to_vec();
    let direct = direct_run::<Tatra815>(&grid, &inputs, &[("tyre.frontLeft.c", 2500.0)], &record);
    assert_tables_agree("master vs direct Rust", (&master.columns, &master.rows), (&master.columns, &direct), 0.0);

    let Some(py) = python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let inp = dir.path().join("in.csv");
    write_input_csv(&inputs, &inp);
    let out = dir.path().join("out.csv");
    fmpy(
        &py,
        &[
            "simulate",
            tatra_fmu().to_str().unwrap(),
            out.to_str().unwrap(),
            "--stop",
            "3",
            "--step",
            "1e-3",
            "--input",
            inp.to_str().unwrap(),
            "--start",
            "tyre.frontLeft.c=2500.0",
        ],
    );
    let (h, rows) = read_csv(&out);
    assert_tables_agree("fmpy vs master", (&h, &rows), (&master.columns, &master.rows), 1e-9);
}

#[test]
fn fmpy_ends_a_run_on_a_discarded_step() {
    let Some(py) = python() else { return };
    let v = fmpy(&py, &["discard", tatra_fmu().to_str().unwrap()]);
    assert_eq!(v["rows"], 2, "{v}");
    assert_eq!(v["last_time"], 5e-4, "{v}");
}

#[test]
fn fmpy_load_instantiate_free_unload_cycles() {
    let Some(py) = python() else { return };
    let v = fmpy(&py, &["cycles", tatra_fmu().to_str().unwrap(), "300"]);
    let (a, b) = (v["rss_after_10_kib"].as_i64().unwrap(), v["rss_end_kib"].as_i64().unwrap());
    println!("fmpy 300 cycles: RSS {a} KiB after 10, {b} KiB at the end");
    assert!(b - a < 30 * 1024, "resident memory grew by {} KiB over 290 cycles", b - a);
}
