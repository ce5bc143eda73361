//! TrackDriver.fmu end to end: fmpy validates it; with a car pose moving along c1 as inputs, fmpy =
//! the bundled master = a direct Rust run; bad parameters and an unknown track are refused by name.

mod common;

use common::*;
use wheelroad::master::instance::Instance;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{InputTable, SimResult};
use wheelroad::road::track::c1;
use wheelroad::vehicle::track_driver_fmu::TrackDriverFmu;

const RECORD: [&str; 7] = [
    "driver.steeringWheelAngle",
    "driver.engineTorque",
    "driver.brakePressure",
    "driver.s",
    "driver.n",
    "driver.vPlan",
    "driver.speedIntegral",
];

/// A car 0.4 m right of the lane centre, at 20 m/s, heading 0.05 rad off the plan, from s = 1380 m
/// into the R 50 m bend.
fn inputs() -> InputTable {
    let plan = c1();
    let rows = (0..=40)
        .map(|k| {
            let t = k as f64 * 0.25;
            let st = plan.at(1380.0 + 20.0 * t);
            let (x, y) = st.offset(-0.4);
            vec![t, x, y, st.psi + 0.05, 20.0]
        })
        .collect();
    InputTable::new(vec!["time".into(), "car.x".into(), "car.y".into(), "car.yaw".into(), "car.speed".into()], rows)
        .unwrap()
}

fn run_master() -> SimResult {
    master_simulate("TrackDriver", 10.0, 1e-2, &inputs(), Vec::new(), &RECORD)
}

#[test]
fn fmpy_master_and_rust_agree_and_the_driver_brakes_for_the_bend() {
    let master = run_master();
    let col = |n: &str| master.columns.iter().position(|c| c == n).unwrap();
    // Into the R 50 m bend at 20 m/s > its √(7·50) = 18.7 m/s: the driver brakes and steers left.
    let late = master.rows.iter().find(|r| r[col("driver.s")] > 1470.0).unwrap();
    assert!(late[col("driver.brakePressure")] > 0.0 && late[col("driver.engineTorque")] == 0.0, "{late:?}");
    assert!(late[col("driver.steeringWheelAngle")] > 0.0);
    assert!((late[col("driver.n")] + 0.4).abs() < 1e-6);
    let grid: Vec<f64> = master.rows.iter().map(|r| r[0]).collect();
    let record: Vec<String> = master.columns[1..].to_vec();
    let direct = direct_run::<TrackDriverFmu>(&grid, &inputs(), &[], &record);
    assert_tables_agree("master vs direct Rust", (&master.columns, &master.rows), (&master.columns, &direct), 0.0);

    let Some(py) = python() else { return };
    let v = fmpy(&py, &["validate", fmu_path("TrackDriver").to_str().unwrap()]);
    assert_eq!(v["problems"], serde_json::json!([]), "fmpy validation: {v}");
    let (h, rows) = fmpy_simulate(&py, "TrackDriver", &inputs(), ("10", "1e-2"), &RECORD, &[]);
    assert_tables_agree("fmpy vs master", (&h, &rows), (&master.columns, &master.rows), 1e-9);
}

#[test]
fn bad_input_is_refused_by_name() {
    let fmu = open_fmu(fmu_path("TrackDriver")).unwrap();
    for (name, v, want) in [
        ("driver.ayMax", Value::Real(0.0), "value 0 m/s2 for \"driver.ayMax\""),
        ("driver.ayMax", Value::Real(-3.0), "value -3 m/s2 for \"driver.ayMax\""),
        ("driver.previewTime", Value::Real(0.0), "value 0 s for \"driver.previewTime\""),
    ] {
        let inst = Instance::new(&fmu, "bad", false).unwrap();
        inst.setup_experiment(0.0, None).unwrap();
        let e = inst.set_by_name(name, v).unwrap_err();
        let text = format!("{e} {e:?}");
        assert!(text.contains(want), "{text}");
    }
    let inst = Instance::new(&fmu, "bad", false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.set_by_name("road.track", Value::String("nowhere.csv".into())).unwrap();
    let r = inst.enter_initialization_mode().and_then(|_| inst.exit_initialization_mode());
    let e = r.unwrap_err();
    let text = format!("{e} {e:?}");
    assert!(
        text.contains("road.track = \\\"nowhere.csv\\\"") || text.contains("road.track = \"nowhere.csv\""),
        "{text}"
    );
}
