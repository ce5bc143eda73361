//! Car.fmu end to end: fmpy validates and simulates it, fmpy = the bundled master (1e-9) = a direct
//! Rust run (bit for bit) on the flat pad and on the straight road with an ISO 8608 class C profile;
//! bad parameters are refused by name; FMU states serialized through the C ABI restore bit for bit.

mod common;

use common::*;
use wheelroad::master::instance::Instance;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{InputTable, SimResult};
use wheelroad::vehicle::car::Car;

const RECORD: [&str; 14] = [
    "chassis.x",
    "chassis.y",
    "chassis.z",
    "chassis.roll",
    "chassis.pitch",
    "chassis.yaw",
    "chassis.vx",
    "chassis.ay",
    "road.s",
    "road.n",
    "wheel.frontLeft.Fz",
    "wheel.frontRight.Fy",
    "wheel.rearLeft.kappa",
    "wheel.rearRight.contact.x",
];

/// Steer in 0.5 s to 1.5 rad at the steering wheel, engine torque 80 N·m, then brake at 1.5 s.
fn inputs() -> InputTable {
    InputTable::new(
        vec![
            "time".into(),
            "driver.steeringWheelAngle".into(),
            "powertrain.engineTorque".into(),
            "brake.pressure".into(),
        ],
        vec![
            vec![0.0, 0.0, 80.0, 0.0],
            vec![0.5, 1.5, 80.0, 0.0],
            vec![1.5, 1.5, 80.0, 0.0],
            vec![1.5, 1.5, 0.0, 5e6],
            vec![2.0, 1.5, 0.0, 5e6],
        ],
    )
    .unwrap()
}

const STARTS: [(&str, f64); 2] = [("initial.speed", 20.0), ("powertrain.gear", 3.0)];

fn run_master(extra: &[(&str, Value)]) -> SimResult {
    let mut start_values: Vec<(String, Value)> =
        vec![("initial.speed".into(), Value::Real(20.0)), ("powertrain.gear".into(), Value::Integer(3))];
    start_values.extend(extra.iter().map(|(n, v)| (n.to_string(), v.clone())));
    master_simulate("Car", 2.0, 1e-3, &inputs(), start_values, &RECORD)
}

fn run_fmpy(py: &std::path::Path, extra: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut starts = vec!["initial.speed=20.0", "powertrain.gear=3"];
    starts.extend(extra);
    fmpy_simulate(py, "Car", &inputs(), ("2.0", "1e-3"), &RECORD, &starts)
}

#[test]
fn fmpy_master_and_rust_agree_on_the_pad_and_on_a_straight_iso_road() {
    let master = run_master(&[]);
    assert_eq!(master.rows.len(), 2001);
    let ay = master.column("chassis.ay").unwrap();
    let vx = master.column("chassis.vx").unwrap();
    assert!(ay[1500] > 2.0, "the steered car corners: a_y = {} m/s2", ay[1500]);
    assert!(vx[2000] < vx[1500] - 1.0, "the brakes act: {} -> {} m/s", vx[1500], vx[2000]);

    let grid = master.column("time").unwrap();
    let record: Vec<String> = master.columns[1..].to_vec();
    let direct = direct_run::<Car>(&grid, &inputs(), &STARTS, &record);
    assert_tables_agree("master vs direct Rust", (&master.columns, &master.rows), (&master.columns, &direct), 0.0);

    // The straight road with an ISO 8608 class C profile (road.source = iso8608).
    let road = [("road.track", Value::String("straight".into())), ("road.source", Value::Integer(2))];
    let rough = run_master(&road);
    let z = rough.column("chassis.z").unwrap();
    let z_pad = master.column("chassis.z").unwrap();
    assert!(z.iter().zip(z_pad.iter()).any(|(a, b)| (a - b).abs() > 1e-3), "the profile moves the chassis");

    let Some(py) = python() else { return };
    let v = fmpy(&py, &["validate", fmu_path("Car").to_str().unwrap()]);
    assert_eq!(v["problems"], serde_json::json!([]), "fmpy validation: {v}");
    let (h, rows) = run_fmpy(&py, &[]);
    assert_tables_agree("fmpy vs master (pad)", (&h, &rows), (&master.columns, &master.rows), 1e-9);
    let (h, rows) = run_fmpy(&py, &["road.track=straight", "road.source=2"]);
    assert_tables_agree("fmpy vs master (straight ISO road)", (&h, &rows), (&rough.columns, &rough.rows), 1e-9);
}

fn instance(fmu: &wheelroad::master::Fmu, name: &str) -> Instance {
    let inst = Instance::new(fmu, name, false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let fmu = open_fmu(fmu_path("Car")).unwrap();
    for (name, v) in [("body.mass", 0.0), ("body.mass", -1500.0), ("steering.ratio", 0.0), ("wheel.mass", 0.0)] {
        // A refused value puts the instance in the error state: a fresh one for each.
        let inst = instance(&fmu, "bad");
        let e = inst.set_by_name(name, Value::Real(v)).unwrap_err().to_string();
        let log: Vec<String> = inst.logs().iter().map(|r| r.message.clone()).collect();
        let text = format!("{e} | {}", log.join(" | "));
        assert!(text.contains(name), "{name} = {v}: {text}");
    }
    // A track that does not exist is refused at initialization, naming road.track.
    let inst = instance(&fmu, "track");
    inst.set_by_name("road.track", Value::String("nowhere".into())).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert!(inst.exit_initialization_mode().is_err());
    let log: Vec<String> = inst.logs().iter().map(|r| r.message.clone()).collect();
    assert!(log.iter().any(|l| l.contains("road.track = \"nowhere\"")), "{log:?}");
}

#[test]
fn a_serialized_state_restores_bit_for_bit_through_the_c_abi() {
    let fmu = open_fmu(fmu_path("Car")).unwrap();
    let inst = instance(&fmu, "state");
    inst.set_by_name("initial.speed", Value::Real(15.0)).unwrap();
    inst.set_by_name("road.track", Value::String("straight".into())).unwrap();
    inst.set_by_name("road.source", Value::Integer(2)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.set_by_name("driver.steeringWheelAngle", Value::Real(0.8)).unwrap();
    inst.set_by_name("powertrain.engineTorque", Value::Real(60.0)).unwrap();
    inst.set_by_name("powertrain.gear", Value::Integer(3)).unwrap();
    let h = 1e-3;
    for k in 0..300 {
        inst.do_step(k as f64 * h, h).unwrap();
    }
    let s = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_state(&s).unwrap();
    let read = |inst: &Instance| -> Vec<u64> {
        RECORD
            .iter()
            .map(|n| match inst.get_by_name(n).unwrap() {
                Value::Real(x) => x.to_bits(),
                other => panic!("{other:?}"),
            })
            .collect()
    };
    for k in 300..600 {
        inst.do_step(k as f64 * h, h).unwrap();
    }
    let first = read(&inst);
    // Restore into a fresh instance and run the same steps again.
    let other = instance(&fmu, "restored");
    other.enter_initialization_mode().unwrap();
    other.exit_initialization_mode().unwrap();
    let st = other.deserialize_state(&bytes).unwrap();
    other.set_fmu_state(&st).unwrap();
    for k in 300..600 {
        other.do_step(k as f64 * h, h).unwrap();
    }
    assert_eq!(first, read(&other));
}
