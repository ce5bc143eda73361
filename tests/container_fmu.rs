//! A third-party FMU: fmpy 0.3.32's container-FMU builder
//! (`fmpy.container_fmu.cli.create_container_fmu`, FMI 2.0 flavour) wraps
//! our Tatra815.fmu; the container's binary is fmpy's prebuilt
//! container_fmu.so, not ours. The bundled master loads and runs the
//! container, and its outputs match running Tatra815.fmu directly with the
//! same inputs.

mod common;

use common::*;
use wheelroad::master::{open_fmu, simulate, InputTable, SimOptions};

const STEP: f64 = 1e-3;

/// Road steps on the communication grid (an input event between grid
/// points would make the master insert a shorter step, which the
/// container's fixed internal step does not divide): the front tyres rise
/// 20 mm at 0.2 s, the rear tyres 15 mm at 0.35 s, then the left side falls
/// back linearly (interpolated) over 0.5 → 0.7 s.
fn road_input() -> InputTable {
    let mut header = vec!["time".to_string()];
    header.extend(TYRES.iter().map(|t| format!("road.{t}.z")));
    // columns: frontRight, frontLeft, rearRight1, rearRight2, rearLeft1, rearLeft2
    let row = |t: f64, fr: f64, fl: f64, rr: f64, rl: f64| vec![t, fr, fl, rr, rr, rl, rl];
    let rows = vec![
        row(0.0, 0.0, 0.0, 0.0, 0.0),
        row(0.2, 0.0, 0.0, 0.0, 0.0),
        row(0.2, 0.02, 0.02, 0.0, 0.0),
        row(0.35, 0.02, 0.02, 0.0, 0.0),
        row(0.35, 0.02, 0.02, 0.015, 0.015),
        row(0.5, 0.02, 0.02, 0.015, 0.015),
        row(0.7, 0.02, 0.0, 0.015, 0.0),
        row(1.0, 0.02, 0.0, 0.015, 0.0),
    ];
    InputTable::new(header, rows).unwrap()
}

fn record() -> Vec<String> {
    let mut r: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    r.push("body.z".into());
    r
}

#[test]
fn fmpy_container_around_tatra815_runs_in_the_master_and_matches_the_direct_run() {
    let Some(py) = python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let container = dir.path().join("Tatra815Container.fmu");
    let tatra = fmu_path("Tatra815");
    let v = fmpy(&py, &["container", tatra.to_str().unwrap(), container.to_str().unwrap(), &format!("{STEP:?}")]);
    assert_eq!(v["variables"], 14, "{v}");

    let c = open_fmu(&container).unwrap_or_else(|e| panic!("the master loads fmpy's container FMU: {e}"));
    let md = c.model_description();
    assert_eq!(md.co_simulation.model_identifier, "container_fmu");
    assert!(c.library_path().ends_with("binaries/linux64/container_fmu.so"), "{:?}", c.library_path());

    let opts = SimOptions {
        stop: Some(1.0),
        step: Some(STEP),
        inputs: Some(road_input()),
        record: record(),
        ..Default::default()
    };
    let via_container = simulate(&c, &opts).unwrap();
    let direct = simulate(&open_fmu(&tatra).unwrap(), &opts).unwrap();

    assert_eq!(via_container.columns, direct.columns);
    assert_eq!(via_container.rows.len(), 1001);
    assert_eq!(via_container.rows.len(), direct.rows.len());
    // The inputs reached the inner FMU: the front step shows in the forces.
    let fz = direct.column("tyre.frontRight.Fz").unwrap();
    let peak = fz.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak > 1.2 * fz[0], "the road step shows in the forces: peak {peak} N, static {} N", fz[0]);

    // The container steps the inner FMU with its fixed internal step = the
    // master's step and passes the values through unchanged; it keeps its
    // own time, so the inner fmi2DoStep sees communication points that may
    // differ from the master's in the last bits: agreement to round-off,
    // judged per column against the column's largest magnitude.
    const REL: f64 = 1e-13; // measured: 9e-16
    let mut worst = 0.0f64;
    for (j, name) in direct.columns.iter().enumerate() {
        let scale = direct.rows.iter().map(|r| r[j].abs()).fold(0.0, f64::max).max(1e-300);
        for (k, (a, b)) in via_container.rows.iter().zip(&direct.rows).enumerate() {
            let rel = (a[j] - b[j]).abs() / scale;
            worst = worst.max(rel);
            assert!(rel <= REL, "{name} row {k} (t = {}): container {} vs direct {} (scale {scale})", b[0], a[j], b[j]);
        }
    }
    println!(
        "container vs direct: {} rows x {} columns, largest difference {worst:e} of the column's scale",
        direct.rows.len(),
        direct.columns.len()
    );
}
