//! Roads inside Tatra815.fmu (`road.source` = iso8608, surface, file), run
//! through the bundled master (and fmpy): the same forces as the
//! pavement-load study's model run, the rear tyres meeting an obstacle
//! later by their axle distance / speed, a CSV in the FMU's resources
//! folder, bad values named in the error, FMU states that rebuild the road.

mod common;

use std::io::Write;
use std::path::Path;

use common::*;
use wheelroad::master::instance::{Instance, StepStatus};
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{simulate, SimOptions, SimResult};
use wheelroad::road::iso8608::RoadClass;
use wheelroad::study::pavement;
use wheelroad::vehicle::tatra815::Tatra815;

fn set_all(inst: &Instance, values: &[(&str, Value)]) {
    for (n, v) in values {
        inst.set_by_name(n, v.clone()).unwrap_or_else(|e| panic!("set {n} = {v:?}: {e}"));
    }
}

fn s(v: &str) -> Value {
    Value::String(v.into())
}

fn forces(inst: &Instance) -> [f64; 6] {
    let vrs: Vec<u32> = TYRES.iter().map(|t| vr(&format!("tyre.{t}.Fz"))).collect();
    let mut f = [0.0; 6];
    inst.get_real(&vrs, &mut f).unwrap();
    f
}

#[test]
fn iso8608_inside_the_fmu_equals_the_pavement_load_model_run() {
    let cfg = pavement::Config { samples: 2048, seed: 3, record: true, ..Default::default() };
    let study = pavement::run_class(&cfg, RoadClass::D, &mut |_, _| {}).unwrap();
    let hist = study.history.as_ref().unwrap();
    assert!(study.tyres.iter().any(|t| t.lift_off_share > 0.0), "class D lifts some tyre off: a hard case");

    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let inst = Instance::new(&fmu, "iso", false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    set_all(
        &inst,
        &[
            ("road.source", s("iso8608")),
            ("road.iso.class", s("D")),
            ("road.iso.seed", Value::Integer(3)),
            ("road.iso.length", Value::Real(20.48)),
            ("road.iso.dx", Value::Real(0.01)),
            ("vehicle.speed", Value::Real(10.0)),
        ],
    );
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = cfg.step();
    let n = cfg.samples;
    let mut got = Vec::new();
    for k in 0..2 * n {
        assert_eq!(inst.do_step(k as f64 * h, h).unwrap(), StepStatus::Ok);
        if k >= n {
            got.push(forces(&inst));
        }
    }
    assert_eq!(got.len(), hist.force.len());
    for (k, (a, b)) in got.iter().zip(&hist.force).enumerate() {
        for j in 0..6 {
            assert_eq!(a[j].to_bits(), b[j].to_bits(), "step {k}, {}: FMU {} vs study {}", TYRES[j], a[j], b[j]);
        }
    }
    // Not a flat road: the forces vary by tens of kN.
    let range = study.tyres[2].range;
    assert!(range > 20_000.0, "rear right range {range} N");
}

/// The first communication point (index) at which tyre j's load jumps by
/// more than `jump` N within one step.
fn first_jump(r: &SimResult, tyre: &str, jump: f64) -> Option<usize> {
    let f = r.column(&format!("tyre.{tyre}.Fz")).unwrap();
    (1..f.len()).find(|&k| (f[k] - f[k - 1]).abs() > jump)
}

#[test]
fn surface_step_reaches_the_front_tyres_first_and_the_rear_ones_by_their_distance() {
    // A 1 cm step at x = 10 m on the left track only, at 10 m/s; the front
    // axle starts at 4.87 m, the bogie axles 3.55 m and 4.87 m behind it.
    let (v, x0, start, height) = (10.0, 4.87, 10.0, 0.01);
    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let opts = SimOptions {
        stop: Some(1.5),
        step: Some(1e-3),
        start_values: vec![
            ("road.source".into(), s("surface")),
            ("road.surface.type".into(), s("step")),
            ("road.surface.height".into(), Value::Real(height)),
            ("road.surface.start".into(), Value::Real(start)),
            ("road.surface.tracks".into(), s("left")),
            ("vehicle.speed".into(), Value::Real(v)),
        ],
        record: TYRES.iter().flat_map(|t| [format!("tyre.{t}.Fz"), format!("tyre.{t}.x")]).collect(),
        ..Default::default()
    };
    let r = simulate(&fmu, &opts).unwrap();
    let time = r.column("time").unwrap();
    let fz0 = Tatra815::default().static_loads();
    // Until the front tyre reaches the edge nothing moves: exactly the static loads.
    let f_fl = r.column("tyre.frontLeft.Fz").unwrap();
    let t_front = (start - x0) / v;
    for (k, t) in time.iter().enumerate().filter(|(_, t)| **t < t_front - 1e-3) {
        assert_eq!(f_fl[k], fz0[1], "front left at t = {t}");
    }
    // The direct hit of the step: a jump of k_tyre·h (12.8 kN front, 25 kN rear) within one step;
    // the body's coupling moves the other tyres' loads by far less per step.
    let geometry = Tatra815::default();
    let x_start = geometry.tyre_positions();
    for (j, name) in TYRES.iter().enumerate() {
        let hit = first_jump(&r, name, 5_000.0);
        if name.contains("Left") {
            let k = hit.unwrap_or_else(|| panic!("{name} never meets the step"));
            let t_j = (start - x_start[j]) / v;
            // The tyre's own x output is at the edge there.
            let x = r.column(&format!("tyre.{name}.x")).unwrap();
            assert!(x[k - 1] < start + 1e-9 && x[k] >= start - 1e-9, "{name}: x {} .. {}", x[k - 1], x[k]);
            assert!((time[k] - t_j).abs() <= 1.0e-3 + 1e-9, "{name} hits at t = {}, expected {t_j}", time[k]);
            println!(
                "{name}: at x(0) = {:.3} m, meets the edge at t = {} s (expected {t_j:.4} s)",
                x_start[j], time[k]
            );
        } else {
            assert_eq!(hit, None, "{name} is on the right track, which is flat");
        }
    }
    // Rear leading left tyre: later than the front by (a + b − c)/v = 0.355 s.
    let k_front = first_jump(&r, "frontLeft", 5_000.0).unwrap();
    let k_rear = first_jump(&r, "rearLeft1", 5_000.0).unwrap();
    assert!((time[k_rear] - time[k_front] - 3.55 / v).abs() <= 1.0e-3 + 1e-9);
}

/// Tatra815.fmu with `files` added under resources/.
fn fmu_with_resources(dir: &Path, files: &[(&str, &str)]) -> std::path::PathBuf {
    let src = std::fs::File::open(fmu_path("Tatra815")).unwrap();
    let mut zin = zip::ZipArchive::new(src).unwrap();
    let out_path = dir.join("Tatra815.fmu");
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&out_path).unwrap());
    for i in 0..zin.len() {
        let e = zin.by_index(i).unwrap();
        zout.raw_copy_file(e).unwrap();
    }
    let opts = zip::write::SimpleFileOptions::default();
    for (name, text) in files {
        zout.start_file(format!("resources/{name}"), opts).unwrap();
        zout.write_all(text.as_bytes()).unwrap();
    }
    zout.finish().unwrap();
    out_path
}

/// A 2 cm, 1 m long triangle at x = 8 m under the left track only, as CSV points.
const TRIANGLE_CSV: &str = "x,z_left,z_right\n0,0,0\n8,0,0\n8.5,0.02,0\n9,0,0\n300,0,0\n";

fn triangle_as_surface() -> Vec<(String, Value)> {
    vec![
        ("road.source".into(), Value::Integer(3)),       // surface
        ("road.surface.type".into(), Value::Integer(7)), // roof
        ("road.surface.height".into(), Value::Real(0.02)),
        ("road.surface.length".into(), Value::Real(1.0)),
        ("road.surface.start".into(), Value::Real(8.0)),
        ("road.surface.tracks".into(), Value::Integer(2)), // left
    ]
}

#[test]
fn file_source_reads_a_csv_from_the_resources_folder() {
    let dir = tempfile::tempdir().unwrap();
    let path = fmu_with_resources(dir.path(), &[("bump.csv", TRIANGLE_CSV)]);
    let fmu = open_fmu(&path).unwrap();
    assert!(fmu.resources_dir().join("bump.csv").is_file());
    let record: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    let run = |start_values: Vec<(String, Value)>| {
        let opts = SimOptions {
            stop: Some(1.2),
            step: Some(1e-3),
            start_values,
            record: record.clone(),
            ..Default::default()
        };
        simulate(&fmu, &opts).unwrap()
    };
    let file = run(vec![("road.source".into(), s("file")), ("road.file".into(), s("bump.csv"))]);
    let surface = run(triangle_as_surface());
    let fz0 = Tatra815::default().static_loads();
    let mut peak: f64 = 0.0;
    for (a, b) in file.rows.iter().zip(&surface.rows) {
        for j in 0..6 {
            // The same piecewise-linear road: agreement to round-off.
            assert!((a[j + 1] - b[j + 1]).abs() < 1e-6, "t = {}: {} vs {}", a[0], a[j + 1], b[j + 1]);
        }
        peak = peak.max(a[2] - fz0[1]);
    }
    assert!(peak > 3_000.0, "the triangle loads the front left tyre: +{peak} N");
    // Through a 0.5 m contact-length filter the tyre sees the moving average: a 1.5 cm
    // crest with no kinks, so a lower peak load.
    let filtered = run(vec![
        ("road.source".into(), s("file")),
        ("road.file".into(), s("bump.csv")),
        ("road.file.contactLength".into(), Value::Real(0.5)),
    ]);
    let peak_filtered = filtered.rows.iter().map(|r| r[2] - fz0[1]).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        peak_filtered > 1_000.0 && peak_filtered < 0.9 * peak,
        "the filter lowers the peak: +{peak_filtered} N against +{peak} N"
    );
    // The same file name outside the resources folder is not found: named in the error.
    let plain = open_fmu(fmu_path("Tatra815")).unwrap();
    let opts = SimOptions {
        stop: Some(0.1),
        start_values: vec![("road.source".into(), s("file")), ("road.file".into(), s("bump.csv"))],
        ..Default::default()
    };
    let e = simulate(&plain, &opts).unwrap_err().to_string();
    assert!(e.contains("road.file = \"bump.csv\"") && e.contains("resources"), "{e}");
}

#[test]
fn bad_road_values_are_errors_naming_the_variable() {
    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let fresh = || {
        let inst = Instance::new(&fmu, "bad", false).unwrap();
        inst.setup_experiment(0.0, None).unwrap();
        inst
    };
    // Checked where set (the old value is kept).
    for (name, value, needle) in [
        ("road.iso.dx", Value::Real(-0.01), "must be >= 0.0001 m"),
        ("road.iso.length", Value::Real(0.0), "must be >= 1 m"),
        ("road.iso.correlation", Value::Real(1.5), "<= 1"),
        ("road.iso.correlation", Value::Real(-1.01), ">= -1"),
        ("road.iso.seed", Value::Integer(-1), "out of range"),
        ("road.surface.length", Value::Real(-2.0), "must be >= 0.001 m"),
        ("road.iso.waviness", Value::Real(f64::NAN), "not a finite number"),
    ] {
        let inst = fresh();
        let e = error_text(|| inst.set_by_name(name, value.clone()));
        assert!(e.contains(name) && e.contains(needle), "{name} = {value:?}: {e}");
    }
    let inst = fresh();
    assert!(inst.set_by_name("road.source", Value::Integer(5)).is_err());
    // Rules across parameters and files: at fmi2ExitInitializationMode.
    for (values, needle) in [
        (vec![("road.source", s("file")), ("road.file", s("no/such/road.csv"))], "road.file = \"no/such/road.csv\""),
        (vec![("road.source", s("file"))], "road.file is empty"),
        (
            vec![
                ("road.source", s("iso8608")),
                ("road.iso.nMin", Value::Real(1.0)),
                ("road.iso.nMax", Value::Real(0.5)),
            ],
            "road.iso.nMax",
        ),
        (
            vec![
                ("road.source", s("iso8608")),
                ("road.iso.length", Value::Real(1.0)),
                ("road.iso.dx", Value::Real(0.5)),
            ],
            "road.iso.length",
        ),
        (
            vec![
                ("road.source", s("surface")),
                ("road.surface.type", s("plank")),
                ("road.surface.bevel", Value::Real(0.4)),
            ],
            "road.surface.bevel",
        ),
    ] {
        let inst = fresh();
        set_all(&inst, &values);
        inst.enter_initialization_mode().unwrap();
        let e = error_text(|| inst.exit_initialization_mode());
        assert!(e.contains("fmi2ExitInitializationMode") && e.contains(needle), "{values:?}: {e}");
    }
}

#[test]
fn fmu_state_with_an_internal_road_restores_in_another_instance() {
    let fmu = open_fmu(fmu_path("Tatra815")).unwrap();
    let a = Instance::new(&fmu, "a", false).unwrap();
    a.setup_experiment(0.0, None).unwrap();
    set_all(&a, &[("road.source", s("iso8608")), ("road.iso.class", s("E")), ("road.iso.length", Value::Real(30.0))]);
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    for k in 0..300 {
        a.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let bytes = {
        let st = a.get_fmu_state().unwrap();
        a.serialize_state(&st).unwrap()
    };
    let run = |inst: &Instance| -> Vec<u64> {
        (300..600)
            .flat_map(|k| {
                inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
                forces(inst).map(f64::to_bits)
            })
            .collect()
    };
    let want = run(&a);
    // A second instance with the default road source (inputs): the state
    // carries the road's configuration and the instance builds it again.
    let b = Instance::new(&fmu, "b", false).unwrap();
    b.setup_experiment(0.0, None).unwrap();
    b.enter_initialization_mode().unwrap();
    b.exit_initialization_mode().unwrap();
    let st = b.deserialize_state(&bytes).unwrap();
    b.set_fmu_state(&st).unwrap();
    drop(st);
    assert_eq!(b.get_by_name("road.source").unwrap(), Value::Integer(2));
    assert_eq!(run(&b), want);
}

#[test]
fn fmpy_simulates_internal_roads() {
    let Some(py) = python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let path = fmu_with_resources(dir.path(), &[("bump.csv", TRIANGLE_CSV)]);
    let v = fmpy(&py, &["validate", path.to_str().unwrap()]);
    assert_eq!(v["problems"].as_array().map(|a| a.len()), Some(0), "{v}");
    let fmu = open_fmu(&path).unwrap();
    let record: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    let cases: Vec<Vec<(String, Value)>> = vec![
        vec![
            ("road.source".into(), Value::Integer(2)),
            ("road.iso.class".into(), Value::Integer(3)),
            ("road.iso.length".into(), Value::Real(51.2)),
        ],
        triangle_as_surface(),
        vec![("road.source".into(), Value::Integer(4)), ("road.file".into(), s("bump.csv"))],
        // Newmark's method (solver.integrator = newmark) on the class C road
        vec![
            ("road.source".into(), Value::Integer(2)),
            ("road.iso.class".into(), Value::Integer(3)),
            ("road.iso.length".into(), Value::Real(51.2)),
            ("solver.integrator".into(), Value::Integer(2)),
        ],
    ];
    for start_values in cases {
        let opts = SimOptions {
            stop: Some(2.0),
            step: Some(1e-3),
            start_values: start_values.clone(),
            record: record.clone(),
            ..Default::default()
        };
        let master = simulate(&fmu, &opts).unwrap();
        let out = dir.path().join("out.csv");
        let mut args: Vec<String> = vec![
            "simulate".into(),
            path.display().to_string(),
            out.display().to_string(),
            "--stop".into(),
            "2".into(),
            "--record".into(),
            record.join(","),
        ];
        for (n, v) in &start_values {
            let text = match v {
                Value::Real(x) => format!("{x:?}"),
                Value::Integer(i) => i.to_string(),
                Value::String(t) => t.clone(),
                Value::Boolean(b) => b.to_string(),
            };
            args.push("--start".into());
            args.push(format!("{n}={text}"));
        }
        let argv: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        fmpy(&py, &argv);
        let text = std::fs::read_to_string(&out).unwrap();
        let rows: Vec<Vec<f64>> =
            text.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
        assert_eq!(rows.len(), master.rows.len(), "{start_values:?}");
        let mut moved: f64 = 0.0;
        for (a, b) in rows.iter().zip(&master.rows) {
            for j in 0..7 {
                assert!((a[j] - b[j]).abs() <= 1e-9 * b[j].abs().max(1.0), "{start_values:?}: {a:?} vs {b:?}");
            }
            moved = moved.max((a[2] - master.rows[0][2]).abs());
        }
        assert!(moved > 1_000.0, "{start_values:?}: the road moves the front left load by {moved} N");
    }
}
