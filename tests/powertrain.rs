//! Engine.fmu, Driver.fmu and Road.fmu end to end: fmpy validates and simulates each, and agrees
//! with the bundled master within 1e-9; FMU states round-trip bit for bit through the C ABI; a
//! clamped throttle is reported once in the log; and Driver + Engine + Mis2 coupled in an SSP
//! system (written by `wheelroad::fmu::ssp`) hold 36 km/h on an ISO 8608 class C road in a
//! fixed gear.

mod common;

use common::*;
use wheelroad::fmu::ssp::{Component, Connection, ConnectorType, ParamValue, System};
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};
use wheelroad::master::instance::Instance;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::InputTable;
use wheelroad::powertrain::engine::{builtin_curve, RPM};

/// Runs `id` in the bundled master and in fmpy with the same inputs and start values; the two
/// tables agree within 1e-9 (relative to each column's largest magnitude). Returns the master's.
fn master_and_fmpy_agree(
    id: &str,
    stop: f64,
    inputs: InputTable,
    starts: &[(&str, Value, &str)],
    record: &[&str],
) -> wheelroad::master::SimResult {
    let start_values = starts.iter().map(|(n, v, _)| (n.to_string(), v.clone())).collect();
    let master = master_simulate(id, stop, 1e-3, &inputs, start_values, record);
    let Some(py) = python() else { return master };
    let v = fmpy(&py, &["validate", fmu_path(id).to_str().unwrap()]);
    assert_eq!(v["problems"], serde_json::json!([]), "fmpy validation of {id}: {v}");
    let texts: Vec<String> = starts.iter().map(|(n, _, text)| format!("{n}={text}")).collect();
    let texts: Vec<&str> = texts.iter().map(|s| s.as_str()).collect();
    let (h, rows) = fmpy_simulate(&py, id, &inputs, (&format!("{stop}"), "1e-3"), record, &texts);
    assert_tables_agree(&format!("{id}: fmpy vs master"), (&h, &rows), (&master.columns, &master.rows), 1e-9);
    master
}

#[test]
fn engine_fmpy_and_master_agree_and_the_torque_follows_the_curve() {
    // Throttle 0 → 0.8 at 0.2 s → 1.3 (clamped) at 1 s; speed 800 → 1800 rpm.
    let inputs = InputTable::new(
        vec!["time".into(), "engine.throttle".into(), "engine.speed".into()],
        vec![
            vec![0.0, 0.0, 800.0 * RPM],
            vec![0.2, 0.0, 900.0 * RPM],
            vec![0.2, 0.8, 900.0 * RPM],
            vec![1.0, 0.8, 1300.0 * RPM],
            vec![1.0, 1.3, 1300.0 * RPM],
            vec![2.0, 1.3, 1800.0 * RPM],
        ],
    )
    .unwrap();
    let rec = ["engine.torque", "engine.torqueDemand", "engine.fullLoadTorque", "engine.power", "engine.throttleInUse"];
    let r = master_and_fmpy_agree("Engine", 2.0, inputs, &[("engine.timeConstant", Value::Real(0.2), "0.2")], &rec);
    let col = |n: &str| r.column(n).unwrap();
    let (t, full, u) = (col("engine.torque"), col("engine.fullLoadTorque"), col("engine.throttleInUse"));
    for k in 0..t.len() {
        assert!(t[k] <= full[k] + 1e-9, "row {k}: torque {} above the full-load curve {}", t[k], full[k]);
        assert!((0.0..=1.0).contains(&u[k]));
    }
    let last = t.len() - 1;
    let curve = builtin_curve();
    let [tf, _] = curve.eval::<2>(1800.0 * RPM);
    assert!((full[last] - tf).abs() < 2.0, "the full-load curve near 1800 rpm: {} vs {tf}", full[last]);
    assert_eq!(u[last], 1.0, "1.3 clamped to 1");
    assert!((t[last] - tf).abs() < 0.05 * tf, "near full load after 5 time constants: {} vs {tf}", t[last]);
}

#[test]
fn driver_fmpy_and_master_agree() {
    let inputs = InputTable::new(
        vec!["time".into(), "vehicle.speed".into(), "engine.speed".into()],
        vec![vec![0.0, 8.0, 1000.0 * RPM], vec![2.0, 11.0, 1600.0 * RPM], vec![4.0, 9.0, 900.0 * RPM]],
    )
    .unwrap();
    let rec = ["engine.throttle", "brake.torque", "driver.integral", "drive.gearCommand", "driver.shiftCount"];
    let r = master_and_fmpy_agree(
        "Driver",
        4.0,
        inputs,
        &[("driver.gear0", Value::Integer(3), "3"), ("driver.throttle0", Value::Real(0.1), "0.1")],
        &rec,
    );
    let g = r.column("drive.gearCommand").unwrap();
    assert!(g.contains(&4.0), "an upshift above 1500 rpm");
    assert_eq!(*g.last().unwrap(), 3.0, "and a downshift below 1000 rpm");
    assert!(r.column("brake.torque").unwrap().iter().any(|&b| b > 0.0), "it brakes above the target");
}

/// `driver.shift.duration` through the C ABI, in fmpy and the master alike: the throttle is 0
/// at exactly the 200 communication points (1 ms) after each shift, where `driver.shifting` is
/// true, and on elsewhere while the speed is below the target.
#[test]
fn a_shift_interrupts_the_torque_in_fmpy_and_the_master() {
    let inputs = InputTable::new(
        vec!["time".into(), "vehicle.speed".into(), "engine.speed".into()],
        vec![vec![0.0, 8.0, 1000.0 * RPM], vec![2.0, 8.0, 1600.0 * RPM], vec![4.0, 8.0, 1600.0 * RPM]],
    )
    .unwrap();
    let rec = ["engine.throttle", "driver.shifting", "drive.gearCommand"];
    let r = master_and_fmpy_agree(
        "Driver",
        4.0,
        inputs,
        &[("driver.shift.duration", Value::Real(0.2), "0.2"), ("driver.gears", Value::Integer(3), "3")],
        &rec,
    );
    let (u, on, g) = (
        r.column("engine.throttle").unwrap(),
        r.column("driver.shifting").unwrap(),
        r.column("drive.gearCommand").unwrap(),
    );
    let shifts = g.windows(2).filter(|w| w[1] != w[0]).count();
    assert_eq!(shifts, 2, "gears 1 to 3 as the engine speed passes 1500 rpm, one dwell apart: {shifts}");
    assert_eq!(on.iter().filter(|&&b| b == 1.0).count(), 200 * shifts, "200 points of interruption a shift");
    for k in 0..u.len() {
        assert_eq!(u[k] == 0.0, on[k] == 1.0, "throttle {} with driver.shifting = {} at row {k}", u[k], on[k]);
        if k > 0 && g[k] != g[k - 1] {
            assert_eq!(on[k], 1.0, "the interruption starts with the new gear (row {k})");
        }
    }
}

#[test]
fn road_fmpy_and_master_agree() {
    let inputs = InputTable::new(
        vec!["time".into(), "contact[1].x".into(), "contact[1].v".into(), "contact[2].x".into()],
        vec![vec![0.0, 0.0, 10.0, 0.0], vec![1.0, 10.0, 10.0, 10.0]],
    )
    .unwrap();
    let rec = ["contact[1].z", "contact[1].zdot", "contact[1].slope", "contact[2].z", "contact[2].zdot"];
    let r = master_and_fmpy_agree(
        "Road",
        1.0,
        inputs,
        &[("road.iso.class", Value::Integer(4), "4"), ("contact[2].useSpeed", Value::Boolean(false), "false")],
        &rec,
    );
    let z = r.column("contact[1].z").unwrap();
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    assert!(rms > 1e-4, "a class D road is rough: {rms} m");
}

fn instance(fmu: &wheelroad::master::Fmu, name: &str) -> Instance {
    let inst = Instance::new(fmu, name, true).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Steps `inst` n times by 1 ms from step k0, setting the inputs `ins` to `f(t)`; returns the
/// bits of the outputs `outs` after each step.
fn steps(inst: &Instance, ins: &[u32], outs: &[u32], k0: usize, n: usize, f: &dyn Fn(f64) -> Vec<f64>) -> Vec<u64> {
    let mut bits = Vec::new();
    let mut o = vec![0.0; outs.len()];
    for k in k0..k0 + n {
        let t = k as f64 * 1e-3;
        inst.set_real(ins, &f(t)).unwrap();
        inst.do_step(t, 1e-3).unwrap();
        inst.get_real(outs, &mut o).unwrap();
        bits.extend(o.iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn fmu_states_round_trip_bit_for_bit_through_the_c_abi() {
    type Input = fn(f64) -> Vec<f64>;
    let cases: [(&str, &[&str], &[&str], Input); 3] = [
        ("Engine", &["engine.throttle", "engine.speed"], &["engine.torque", "engine.power"], |t| {
            vec![0.5 + 0.5 * (3.0 * t).sin(), 100.0 + 40.0 * t]
        }),
        ("Driver", &["vehicle.speed", "engine.speed"], &["engine.throttle", "brake.torque", "driver.integral"], |t| {
            vec![9.0 + 2.0 * (t).sin(), 120.0 + 80.0 * (0.7 * t).sin()]
        }),
        (
            "Road",
            &["contact[1].x", "contact[1].v", "contact[2].x"],
            &["contact[1].z", "contact[1].zdot", "contact[2].z"],
            |t| vec![10.0 * t, 10.0, 9.0 * t],
        ),
    ];
    for (id, ins, outs, f) in cases {
        let fmu = open_fmu(fmu_path(id)).unwrap();
        let md = fmu.model_description();
        let vr = |n: &&str| md.variable_by_name(n).unwrap_or_else(|| panic!("{id}: no {n}")).value_reference;
        let (ins, outs): (Vec<u32>, Vec<u32>) = (ins.iter().map(vr).collect(), outs.iter().map(vr).collect());
        let a = instance(&fmu, "a");
        steps(&a, &ins, &outs, 0, 500, &f);
        let st = a.get_fmu_state().unwrap();
        let bytes = a.serialize_state(&st).unwrap();
        let first = steps(&a, &ins, &outs, 500, 500, &f);
        a.set_fmu_state(&st).unwrap();
        assert_eq!(first, steps(&a, &ins, &outs, 500, 500, &f), "{id}: replay from a saved state");
        let b = instance(&fmu, "b");
        let sb = b.deserialize_state(&bytes).unwrap();
        b.set_fmu_state(&sb).unwrap();
        assert_eq!(first, steps(&b, &ins, &outs, 500, 500, &f), "{id}: replay in another instance");
    }
}

#[test]
fn a_clamped_throttle_is_reported_once_in_the_log_and_bad_tables_are_refused() {
    let fmu = open_fmu(fmu_path("Engine")).unwrap();
    let inst = instance(&fmu, "clamp");
    let md = fmu.model_description();
    let u = md.variable_by_name("engine.throttle").unwrap().value_reference;
    for k in 0..50 {
        inst.set_real(&[u], &[if k < 25 { 1.5 } else { -0.5 }]).unwrap();
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let logs: Vec<String> = inst.logs().iter().map(|r| r.message.clone()).filter(|m| m.contains("clamped")).collect();
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert!(logs[0].contains("engine.throttle = 1.5") && logs[0].contains("clamped to 1"), "{logs:?}");

    // A torque table not increasing in speed: fmi2ExitInitializationMode names the row.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.csv");
    std::fs::write(&p, "speed_rpm, full_load_Nm, motoring_Nm\n600, 900, 80\n1500, 2000, 100\n1500, 1800, 110\n")
        .unwrap();
    let inst = Instance::new(&fmu, "bad", true).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.set_by_name("engine.torqueTable", Value::String(p.to_str().unwrap().into())).unwrap();
    inst.enter_initialization_mode().unwrap();
    let e = format!("{:?}", inst.exit_initialization_mode().unwrap_err());
    assert!(e.contains("bad.csv:4") && e.contains("speed_rpm = 1500 is not greater"), "{e}");
    // An upshift speed below the downshift speed.
    let fmu = open_fmu(fmu_path("Driver")).unwrap();
    let inst = Instance::new(&fmu, "shift", true).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.set_by_name("driver.shift.upSpeed", Value::Real(800.0 * RPM)).unwrap();
    inst.enter_initialization_mode().unwrap();
    let e = format!("{:?}", inst.exit_initialization_mode().unwrap_err());
    assert!(e.contains("driver.shift.upSpeed = 83.7") && e.contains("driver.shift.downSpeed = 104.7"), "{e}");
}

/// Driver + Engine + Mis2 (5th gear, i = 5.5) on an ISO 8608 class C road: the SSP system the
/// library writes, run by the bundled master (Jacobi, 1 ms).
fn powertrain_system(dir: &std::path::Path, stop: f64) -> std::path::PathBuf {
    let real = |n: &str, v: f64| (n.to_string(), ParamValue::Real(v));
    let int = |n: &str, v: i32| (n.to_string(), ParamValue::Integer(v));
    let c = |a: &str, b: &str, d: &str, e: &str| Connection {
        from: (a.into(), b.into()),
        to: (d.into(), e.into()),
        ty: ConnectorType::Real,
    };
    let sys = System {
        name: "PowertrainMis2FixedGear".into(),
        components: vec![
            Component {
                name: "Driver".into(),
                fmu: fmu_path("Driver"),
                parameters: vec![real("driver.targetSpeed", 10.0)],
                outputs: vec![("drive.gearCommand".into(), ConnectorType::Integer)],
            },
            Component {
                name: "Engine".into(),
                fmu: fmu_path("Engine"),
                parameters: vec![],
                outputs: vec![("engine.fullLoadTorque".into(), ConnectorType::Real)],
            },
            Component {
                name: "Mis2".into(),
                fmu: fmu_path("Mis2"),
                parameters: vec![
                    int("drive.gear", 2),
                    int("road.source", 2),
                    int("road.iso.class", 3),
                    real("road.iso.length", 409.6),
                    real("road.grid.length", 10.0 * stop + 20.0),
                    real("vehicle.speed0", 10.0),
                ],
                outputs: vec![("drive.clutch.torque".into(), ConnectorType::Real)],
            },
        ],
        connections: vec![
            c("Driver", "engine.throttle", "Engine", "engine.throttle"),
            c("Driver", "brake.torque", "Mis2", "brake.torque"),
            c("Engine", "engine.torque", "Mis2", "drive.engine.torque"),
            c("Mis2", "drive.engine.speed", "Engine", "engine.speed"),
            c("Mis2", "drive.engine.speed", "Driver", "engine.speed"),
            c("Mis2", "vehicle.speed", "Driver", "vehicle.speed"),
            c("Mis2", "vehicle.x", "Driver", "vehicle.x"),
        ],
        start: 0.0,
        stop,
        step: None,
    };
    let path = dir.join("powertrain_fixed_gear.ssp");
    sys.write(&path).unwrap();
    path
}

#[test]
fn driver_engine_and_mis2_hold_36_kmh_on_a_class_c_road() {
    let dir = tempfile::tempdir().unwrap();
    let stop = 40.0;
    let ssp = powertrain_system(dir.path(), stop);
    let sys = open_ssp(&ssp).unwrap();
    let o = CosimOptions { step: 1e-3, algorithm: Algorithm::Jacobi, ..Default::default() };
    let r = cosimulate(&sys, &o).unwrap();
    let col = |n: &str| r.column(n).unwrap_or_else(|| panic!("no {n}: {:?}", r.columns));
    let (t, v) = (col("time"), col("Mis2.vehicle.speed"));
    let (torque, full, w) =
        (col("Engine.engine.torque"), col("Engine.engine.fullLoadTorque"), col("Mis2.drive.engine.speed"));
    let from = t.iter().position(|&x| x >= 15.0).unwrap();
    let (lo, hi) = v[from..].iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    eprintln!(
        "36 km/h hold over {} s after 15 s: {:.3} … {:.3} km/h; engine {:.0} … {:.0} rpm",
        stop - 15.0,
        lo * 3.6,
        hi * 3.6,
        w[from..].iter().copied().fold(f64::INFINITY, f64::min) / RPM,
        w[from..].iter().copied().fold(0.0, f64::max) / RPM
    );
    assert!(lo * 3.6 > 35.0 && hi * 3.6 < 37.0, "speed {:.3} … {:.3} km/h", lo * 3.6, hi * 3.6);
    for k in 0..t.len() {
        assert!(
            torque[k] <= full[k] + 1e-9,
            "t = {}: torque {} above the full-load curve {}",
            t[k],
            torque[k],
            full[k]
        );
        assert!(w[k] > 600.0 * RPM * 0.9 && w[k] < 2100.0 * RPM, "t = {}: engine {} rpm", t[k], w[k] / RPM);
    }
    assert!(col("Mis2.drive.clutch.torque")[from..].iter().any(|&m| m.abs() > 1.0), "the drive line carries torque");
}
