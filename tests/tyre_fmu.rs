//! Tyre.fmu end to end: fmpy validates and simulates it; with constant inputs it settles on the
//! steady-state Magic Formula (`wheelroad::tyre::mf::steady_state`, what `wheelroad tyre eval` evaluates);
//! fmpy = the bundled master = a direct Rust run; a broken .tir is refused at exitInitializationMode
//! with its file:line; load and deflection modes agree; tyre.side = right mirrors; FMU states round-trip.

mod common;

use common::*;
use wheelroad::master::instance::Instance;
use wheelroad::master::md::Value;
use wheelroad::master::open_fmu;
use wheelroad::master::simulate::{InputTable, SimResult};
use wheelroad::model::Model;
use wheelroad::tyre::mf::{steady_state, SlipInput, TyreParams};
use wheelroad::tyre::tir::TRUCK_TIR;
use wheelroad::vehicle::tyre_fmu::TyreFmu;

const FZ: f64 = 30_000.0;
const VX: f64 = 15.0;
const KAPPA: f64 = -0.03;
const VY: f64 = 0.4;
const CAMBER: f64 = 0.02;

const RECORD: [&str; 10] = [
    "tyre.Fx",
    "tyre.Fy",
    "tyre.Fz",
    "tyre.Mx",
    "tyre.My",
    "tyre.Mz",
    "tyre.Re",
    "tyre.kappa",
    "tyre.alpha",
    "tyre.gripInUse",
];

/// Free rolling for 0.1 s, then (a jump at 0.1 s) a braking slip κ = −0.03, V_y = 0.4 m/s and camber.
fn inputs() -> InputTable {
    let p = TyreParams::builtin_truck();
    let re = p.effective_rolling_radius(FZ);
    let free = VX / re;
    let slipped = VX * (1.0 + KAPPA) / re; // V_sx = V_x − Ω R_e = −κ V_x
    InputTable::new(
        vec!["time".into(), "wheel.vx".into(), "wheel.omega".into(), "wheel.vy".into(), "wheel.camber".into()],
        vec![
            vec![0.0, VX, free, 0.0, 0.0],
            vec![0.1, VX, free, 0.0, 0.0],
            vec![0.1, VX, slipped, VY, CAMBER],
            vec![1.5, VX, slipped, VY, CAMBER],
        ],
    )
    .unwrap()
}

const STARTS: [(&str, f64); 2] = [("tyre.verticalMode", 2.0), ("tyre.load", FZ)];

fn run_master() -> SimResult {
    let starts = vec![("tyre.verticalMode".into(), Value::Integer(2)), ("tyre.load".into(), Value::Real(FZ))];
    master_simulate("Tyre", 1.5, 1e-3, &inputs(), starts, &RECORD)
}

#[test]
fn settles_on_the_steady_state_formula_and_fmpy_master_and_rust_agree() {
    let master = run_master();
    let last = master.rows.last().unwrap();
    let col = |n: &str| master.columns.iter().position(|c| c == n).unwrap();
    // The steady state of the Magic Formula at the same slips.
    let p = TyreParams::builtin_truck();
    let re = p.effective_rolling_radius(FZ);
    let omega = VX * (1.0 + KAPPA) / re;
    let kappa = -(VX - omega * re) / VX;
    let alpha = (VY / VX).atan();
    let ss = steady_state(
        &p,
        &SlipInput { fz: FZ, kappa, alpha, gamma: CAMBER, vx: VX, lambda_mu_x: 1.0, lambda_mu_y: 1.0 },
    );
    for (name, want) in [
        ("tyre.Fx", ss.fx),
        ("tyre.Fy", ss.fy),
        ("tyre.Fz", FZ),
        ("tyre.Mx", ss.mx),
        ("tyre.My", ss.my),
        ("tyre.Mz", ss.mz),
        ("tyre.Re", re),
        ("tyre.kappa", kappa),
        ("tyre.alpha", alpha),
        ("tyre.gripInUse", ss.fx.hypot(ss.fy) / FZ),
    ] {
        let got = last[col(name)];
        println!("{name}: FMU {got:.9e}, steady state {want:.9e}");
        assert!((got - want).abs() <= 1e-6 * want.abs().max(1e-9), "{name}: {got} vs {want}");
    }
    assert!(ss.fx < 0.0 && ss.fy < 0.0, "braking and sliding left: F_x < 0, F_y < 0 ({} {})", ss.fx, ss.fy);

    // A direct Rust run: the C boundary adds nothing.
    let grid: Vec<f64> = master.rows.iter().map(|r| r[0]).collect();
    let record: Vec<String> = master.columns[1..].to_vec();
    let direct = direct_run::<TyreFmu>(&grid, &inputs(), &STARTS, &record);
    assert_tables_agree("master vs direct Rust", (&master.columns, &master.rows), (&master.columns, &direct), 0.0);

    let Some(py) = python() else { return };
    let v = fmpy(&py, &["validate", fmu_path("Tyre").to_str().unwrap()]);
    assert_eq!(v["problems"], serde_json::json!([]), "fmpy validation: {v}");
    let load = format!("tyre.load={FZ:?}");
    let starts = ["tyre.verticalMode=2", load.as_str()];
    let (h, rows) = fmpy_simulate(&py, "Tyre", &inputs(), ("1.5", "1e-3"), &RECORD, &starts);
    assert_tables_agree("fmpy vs master", (&h, &rows), (&master.columns, &master.rows), 1e-9);
}

fn instance(fmu: &wheelroad::master::Fmu, name: &str, values: &[(&str, Value)]) -> Instance {
    let inst = Instance::new(fmu, name, false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    for (n, v) in values {
        inst.set_by_name(n, v.clone()).unwrap_or_else(|e| panic!("set {n} = {v:?}: {e}"));
    }
    inst
}

#[test]
fn a_broken_tir_is_refused_at_initialization_with_its_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.tir");
    let mut line_no = 0;
    let text: Vec<String> = TRUCK_TIR
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if l.trim_start().starts_with("PDX1 ") {
                line_no = i + 1;
                "PDX1 = 0.77x".to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(line_no > 0);
    std::fs::write(&path, text.join("\n")).unwrap();
    let fmu = open_fmu(fmu_path("Tyre")).unwrap();
    let p = path.to_str().unwrap();
    let inst = instance(&fmu, "broken", &[("tyre.file", Value::String(p.into()))]);
    inst.enter_initialization_mode().unwrap();
    let e = error_text(|| inst.exit_initialization_mode());
    println!("{e}");
    assert!(e.contains("fmi2ExitInitializationMode") && e.contains(&format!("{p}:{line_no}")), "{e}");
    // A missing file names itself too; the good file (the built-in, written out) is accepted.
    let inst = instance(&fmu, "missing", &[("tyre.file", Value::String("/nonexistent/x.tir".into()))]);
    inst.enter_initialization_mode().unwrap();
    assert!(error_text(|| inst.exit_initialization_mode()).contains("/nonexistent/x.tir"));
    let good = dir.path().join("good.tir");
    std::fs::write(&good, TRUCK_TIR).unwrap();
    let inst = instance(&fmu, "good", &[("tyre.file", Value::String(good.to_str().unwrap().into()))]);
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // A friction law that vanishes on 0–150 km/h is refused.
    let inst =
        instance(&fmu, "law", &[("tyre.friction.law", Value::Integer(3)), ("tyre.friction.gamma", Value::Real(-0.1))]);
    inst.enter_initialization_mode().unwrap();
    let e = error_text(|| inst.exit_initialization_mode());
    assert!(e.contains("tyre.friction.law = stribeck"), "{e}");
    // Bad values are refused where they are set.
    let inst = instance(&fmu, "bad", &[]);
    assert!(inst.set_by_name("solver.step", Value::Real(1e-7)).is_err());
    assert!(inst.set_by_name("road.frictionScale", Value::Real(-0.5)).is_err());
    assert!(inst.set_by_name("wheel.vx", Value::Real(f64::NAN)).is_err());
}

/// Runs `n` steps of 1 ms with a slipping, sliding input; returns the bits of every recorded output.
fn run_steps(inst: &Instance, n: usize, k0: usize, vrs: &[u32], vy: f64, camber: f64) -> Vec<u64> {
    let table = TyreFmu::table();
    let iv = |s: &str| table.vr(s).unwrap();
    let ins = [iv("wheel.vx"), iv("wheel.omega"), iv("wheel.vy"), iv("wheel.camber")];
    let mut bits = Vec::new();
    let mut out = vec![0.0; vrs.len()];
    for k in k0..k0 + n {
        let t = k as f64 * 1e-3;
        let vx = 12.0 + 2.0 * (3.0 * t).sin();
        inst.set_real(&ins, &[vx, vx / 0.52 * (1.0 + 0.05 * (5.0 * t).sin()), vy * (2.0 * t).cos(), camber]).unwrap();
        inst.do_step(t, 1e-3).unwrap();
        inst.get_real(vrs, &mut out).unwrap();
        bits.extend(out.iter().map(|x| x.to_bits()));
    }
    bits
}

fn record_vrs() -> Vec<u32> {
    let table = TyreFmu::table();
    RECORD.iter().map(|n| table.vr(n).unwrap()).collect()
}

#[test]
fn load_mode_and_deflection_mode_agree() {
    let p = TyreParams::builtin_truck();
    let rho = 0.03;
    let fz = p.vertical_stiffness * p.lcz * rho;
    let fmu = open_fmu(fmu_path("Tyre")).unwrap();
    let a = instance(&fmu, "defl", &[("tyre.deflection", Value::Real(rho)), ("tyre.deflectionRate", Value::Real(0.0))]);
    let b = instance(&fmu, "load", &[("tyre.verticalMode", Value::Integer(2)), ("tyre.load", Value::Real(fz))]);
    for i in [&a, &b] {
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
    }
    let vrs = record_vrs();
    let (ra, rb) = (run_steps(&a, 300, 0, &vrs, 0.5, 0.01), run_steps(&b, 300, 0, &vrs, 0.5, 0.01));
    assert_eq!(ra, rb, "load mode and deflection mode differ");
    // Deflection mode: the damping adds, off the road there is no force.
    let table = TyreFmu::table();
    let (fz_vr, rate_vr, defl_vr) =
        (table.vr("tyre.Fz").unwrap(), table.vr("tyre.deflectionRate").unwrap(), table.vr("tyre.deflection").unwrap());
    a.set_real(&[rate_vr], &[0.1]).unwrap();
    let mut f = [0.0];
    a.get_real(&[fz_vr], &mut f).unwrap();
    assert_eq!(f[0], fz + p.vertical_damping * 0.1);
    a.set_real(&[defl_vr], &[-0.001]).unwrap();
    let mut out = vec![0.0; vrs.len()];
    a.get_real(&vrs, &mut out).unwrap();
    assert_eq!(&out[..6], &[0.0; 6], "off the road: no force, no moment");
}

#[test]
fn the_right_side_mirrors_the_left_tyre() {
    let fmu = open_fmu(fmu_path("Tyre")).unwrap();
    let load = [("tyre.verticalMode", Value::Integer(2)), ("tyre.load", Value::Real(FZ))];
    let left = instance(&fmu, "left", &load);
    let mut rv = load.to_vec();
    rv.push(("tyre.side", Value::Integer(2)));
    let right = instance(&fmu, "right", &rv);
    for i in [&left, &right] {
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
    }
    let vrs = record_vrs();
    // The right tyre with (V_y, γ) is the mirror image of the left one with (−V_y, −γ).
    let l: Vec<f64> = run_steps(&left, 400, 0, &vrs, -0.5, -0.02).into_iter().map(f64::from_bits).collect();
    let r: Vec<f64> = run_steps(&right, 400, 0, &vrs, 0.5, 0.02).into_iter().map(f64::from_bits).collect();
    let sign = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0]; // Fx Fy Fz Mx My Mz Re kappa alpha grip
    for (k, (a, b)) in l.iter().zip(&r).enumerate() {
        let s = sign[k % RECORD.len()];
        assert_eq!(*b, s * a, "{} at step {}: right {b} vs left {a}", RECORD[k % RECORD.len()], k / RECORD.len());
    }
    let fy = r[r.len() - RECORD.len() + 1];
    assert!(fy.abs() > 1000.0, "a real side force: {fy}");
}

#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let fmu = open_fmu(fmu_path("Tyre")).unwrap();
    let load = [("tyre.verticalMode", Value::Integer(2)), ("tyre.load", Value::Real(FZ))];
    let a = instance(&fmu, "a", &load);
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    let vrs = record_vrs();
    run_steps(&a, 300, 0, &vrs, 0.5, 0.01);
    let st = a.get_fmu_state().unwrap();
    let bytes = a.serialize_state(&st).unwrap();
    let first = run_steps(&a, 300, 300, &vrs, 0.5, 0.01);
    a.set_fmu_state(&st).unwrap();
    let again = run_steps(&a, 300, 300, &vrs, 0.5, 0.01);
    assert_eq!(first, again, "replay from a saved state");
    // Into another instance (another tyre file set: the state carries its tyre).
    let b = instance(&fmu, "b", &[]);
    b.enter_initialization_mode().unwrap();
    b.exit_initialization_mode().unwrap();
    let st_b = b.deserialize_state(&bytes).unwrap();
    b.set_fmu_state(&st_b).unwrap();
    let other = run_steps(&b, 300, 300, &vrs, 0.5, 0.01);
    assert_eq!(first, other, "replay in another instance");
    // A corrupt state is an error.
    assert!(
        b.deserialize_state(&bytes[..bytes.len() - 3]).is_err() || {
            let s = b.deserialize_state(&bytes[..bytes.len() - 3]).unwrap();
            b.set_fmu_state(&s).is_err()
        }
    );
}
