//! fmpy (pinned, in .venv) against the bundled master and a direct Rust run
//! of the model: validation, static loads, a road step input (with an input
//! event between grid points, so fmpy inserts a communication point), a
//! discarded step, and fmpy's load/unload cycles.

mod common;

use std::path::Path;

use common::*;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{interpolate, simulate, InputTable, SimOptions, SimResult};
use wheelroad::model::{Kind, Model};
use wheelroad::vehicle::tatra815::Tatra815;

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows =
        lines.filter(|l| !l.is_empty()).map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect()).collect();
    (header, rows)
}

/// Compares two tables column by column (by name): |a − b| ≤ rel·scale,
/// scale = the column's largest magnitude (so displacements near 0 are
/// judged against their own size, not against 0).
fn assert_tables_agree(what: &str, a: (&[String], &[Vec<f64>]), b: (&[String], &[Vec<f64>]), rel: f64) {
    assert_eq!(a.1.len(), b.1.len(), "{what}: row counts differ");
    let mut compared = 0;
    for (ia, name) in a.0.iter().enumerate() {
        let ib = b.0.iter().position(|n| n == name).unwrap_or_else(|| panic!("{what}: column {name} missing"));
        let scale = a.1.iter().map(|r| r[ia].abs()).fold(0.0, f64::max).max(1e-300);
        for (k, (ra, rb)) in a.1.iter().zip(b.1.iter()).enumerate() {
            let (x, y) = (ra[ia], rb[ib]);
            assert!((x - y).abs() <= rel * scale, "{what}: {name} row {k} (t = {}): {x} vs {y} (scale {scale})", ra[0]);
        }
        compared += 1;
    }
    assert_eq!(compared, a.0.len());
}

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

fn write_input_csv(t: &InputTable, path: &Path) {
    let mut s = format!("time,{}", t.names().join(","));
    for (k, time) in t.time().iter().enumerate() {
        s.push('\n');
        s.push_str(&format!("{time:?}"));
        for n in t.names() {
            s.push_str(&format!(",{:?}", t.column(n).unwrap()[k]));
        }
    }
    std::fs::write(path, s).unwrap();
}

/// A direct Rust run of the model with fmpy's semantics: the time grid of
/// `grid`, inputs applied at each step's start (after events), in
/// initialization with the value before an event at the start time.
fn direct_run(grid: &[f64], inputs: &InputTable, start_values: &[(&str, f64)], record: &[String]) -> Vec<Vec<f64>> {
    let table = Tatra815::table();
    let mut m = Tatra815::default();
    for (name, v) in start_values {
        match &table.by_name(name).unwrap().1.kind {
            Kind::Real { set: Some(set), .. } => set(&mut m, table.by_name(name).unwrap().1.arg, *v),
            _ => panic!("{name}"),
        }
    }
    let apply = |m: &mut Tatra815, time: f64, after: bool| {
        for name in inputs.names() {
            let (_, v) = table.by_name(name).unwrap();
            let x = interpolate(inputs.time(), inputs.column(name).unwrap(), time, false, after);
            if let Kind::Real { set: Some(set), .. } = &v.kind {
                set(m, v.arg, x);
            }
        }
    };
    let read = |m: &Tatra815, t: f64| -> Vec<f64> {
        let mut row = vec![t];
        for name in record {
            let (_, v) = table.by_name(name).unwrap();
            row.push(match &v.kind {
                Kind::Real { get, .. } => get(m, v.arg),
                Kind::Boolean { get, .. } => get(m, v.arg) as i32 as f64,
                _ => panic!("{name}"),
            });
        }
        row
    };
    apply(&mut m, grid[0], false);
    m.initialize(grid[0]).unwrap();
    let mut rows = vec![read(&m, grid[0])];
    for w in grid.windows(2) {
        apply(&mut m, w[0], true);
        m.update_outputs();
        m.do_step(w[0], w[1] - w[0]).unwrap();
        rows.push(read(&m, w[1]));
    }
    rows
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
    let direct = direct_run(&grid, &inputs, &[("tyre.frontLeft.c", 2500.0)], &record);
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
