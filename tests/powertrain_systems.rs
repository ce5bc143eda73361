//! The shipped SSP systems (`wheelroad::powertrain::systems`, written by `wheelroad fmu`):
//! Driver + Engine + Mis2 holds 36 km/h, steps to 50 km/h without overshoot and shifts on
//! schedule; Road.fmu + Tatra815 reproduces Tatra815 on its internal road; the bundled master,
//! fmpy's `simulate_ssp` and libcosim agree on both; Jacobi and Gauss–Seidel converge with the
//! step; `--rollback` redoes a discarded step.

mod common;

use std::path::{Path, PathBuf};

use common::*;
use wheelroad::fmu::ssp::{ParamValue, System};
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions, SspSystem};
use wheelroad::master::SimResult;
use wheelroad::powertrain::engine::RPM;
use wheelroad::powertrain::systems::{self, FmuDir};
use wheelroad::vehicle::mis2::DEFAULT_RATIOS;
use wheelroad::vehicle::tatra815::TYRES;

/// The integer-switch FMUs the shipped systems embed, packaged once per test process.
fn fmus() -> FmuDir {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let d = DIR.get_or_init(|| {
        let dir = process_dir("test-ssp-fmu");
        let lib = library();
        for id in systems::EMBEDDED {
            let m = wheelroad::registry::by_identifier(id).unwrap();
            wheelroad::fmu::package::write_fmu_as(m, &lib, &dir, true).unwrap();
        }
        dir
    });
    FmuDir(d.clone())
}

fn write(sys: &System, dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    sys.write(&p).unwrap();
    p
}

fn run(ssp: &Path, step: f64, stop: Option<f64>, algorithm: Algorithm) -> SimResult {
    let sys = open_ssp(ssp).unwrap();
    cosimulate(&sys, &CosimOptions { step, stop, algorithm, ..Default::default() }).unwrap()
}

fn col(r: &SimResult, name: &str) -> Vec<f64> {
    let i = r.columns.iter().position(|c| c == name).unwrap_or_else(|| panic!("no {name}: {:?}", r.columns));
    r.rows.iter().map(|row| row[i]).collect::<Vec<f64>>()
}

/// Sets parameter `name` of component `comp` (replacing a binding or adding one).
fn bind(sys: &mut System, comp: &str, name: &str, v: ParamValue) {
    let c = sys.components.iter_mut().find(|c| c.name == comp).unwrap();
    c.parameters.retain(|(n, _)| n != name);
    c.parameters.push((name.to_string(), v));
}

#[test]
fn the_powertrain_holds_36_kmh_steps_to_50_without_overshoot_and_shifts_on_schedule() {
    let dir = tempfile::tempdir().unwrap();
    let sys = systems::powertrain_mis2(&fmus());
    let ssp = write(&sys, dir.path(), "powertrain_mis2.ssp");
    let step = open_ssp(&ssp).unwrap().ssd.step_size.expect("the SSD names its step");
    let r = run(&ssp, step, None, Algorithm::Jacobi);
    let t = col(&r, "time");
    let v: Vec<f64> = col(&r, "Mis2.vehicle.speed").iter().map(|x| x * 3.6).collect();
    // The hold: from 5 s to the step at 30 s (25 s) within ±1 km/h of 36 km/h.
    let hold: Vec<f64> =
        t.iter().zip(&v).filter(|(t, _)| **t >= 5.0 && **t < systems::STEP_TIME).map(|p| *p.1).collect();
    let (lo, hi) = hold.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    eprintln!("hold 5 … 30 s: {lo:.3} … {hi:.3} km/h");
    assert!(hold.len() >= 20_000 && lo > 35.0 && hi < 37.0, "{lo} … {hi} km/h over {} rows", hold.len());
    // The step: 50 km/h reached (49.5 within 5 s), no overshoot above 52 km/h.
    let after: Vec<(f64, f64)> =
        t.iter().zip(&v).filter(|(t, _)| **t >= systems::STEP_TIME).map(|(a, b)| (*a, *b)).collect();
    let peak = after.iter().map(|p| p.1).fold(0.0, f64::max);
    let reach = after.iter().find(|p| p.1 >= 49.5).map(|p| p.0).expect("50 km/h is reached");
    eprintln!("step to 50 km/h: 49.5 km/h at {reach:.3} s, peak {peak:.3} km/h, end {:.3} km/h", v[v.len() - 1]);
    assert!(peak < 52.0 && reach < systems::STEP_TIME + 5.0, "peak {peak} km/h, 49.5 km/h at {reach} s");
    assert!((v[v.len() - 1] - 50.0).abs() < 1.0, "end {} km/h", v[v.len() - 1]);
    // Every shift at the scheduled engine speed: the driver decides at the communication point
    // t_k on the engine speed there, its command shows at t_{k+1}, Mis2 shifts in the step after.
    let (cmd, w, inuse, ratio) = (
        col(&r, "Mis2.drive.gearCommand"),
        col(&r, "Driver.engine.speed"),
        col(&r, "Mis2.drive.gearInUse"),
        col(&r, "Mis2.drive.ratioInUse"),
    );
    let mut ups = 0;
    for k in 1..cmd.len() {
        if cmd[k] != cmd[k - 1] {
            let wk = w[k - 1];
            let up = cmd[k] > cmd[k - 1];
            eprintln!("t = {:.3} s: gear {} -> {} at {:.1} rpm", t[k - 1], cmd[k - 1], cmd[k], wk / RPM);
            assert!(up, "no downshift is expected in this run (t = {} s)", t[k]);
            assert!(wk > systems::UP_SPEED && wk < systems::UP_SPEED * 1.005, "upshift at {} rpm", wk / RPM);
            assert!(w[k - 2] <= systems::UP_SPEED, "the first communication point above the upshift speed");
            ups += 1;
            assert_eq!(inuse[k + 1], cmd[k], "Mis2 shifts in the step after the command");
            assert_eq!(ratio[k + 1], DEFAULT_RATIOS[cmd[k] as usize - 1]);
        }
    }
    assert_eq!(ups, 1, "one upshift, gear 8 to 9");
    assert_eq!(inuse[inuse.len() - 1], 9.0);
    // The engine between idle and its maximum speed; the torque never above the full-load curve.
    let (we, torque, full) =
        (col(&r, "Engine.engine.speed"), col(&r, "Engine.engine.torque"), col(&r, "Engine.engine.fullLoadTorque"));
    for k in 1..t.len() {
        assert!(we[k] > 600.0 * RPM && we[k] < 2100.0 * RPM, "t = {}: engine at {} rpm", t[k], we[k] / RPM);
        assert!(torque[k] <= full[k] + 1e-9, "t = {}: torque {} N·m above full load {} N·m", t[k], torque[k], full[k]);
    }
    assert!(col(&r, "Mis2.drive.clutch.torque").iter().any(|m| m.abs() > 100.0), "the drive line carries torque");
}

/// `tatra_road.ssp` with Tatra815's and Road.fmu's extra bindings, and Tatra815 alone on its
/// internal road (`road.source = iso8608`, the same road settings and the same Tatra815 bindings),
/// both written to `dir` and opened.
fn tatra_pair(dir: &Path, name: &str, tatra: &[(&str, f64)], road: &[(&str, ParamValue)]) -> (SspSystem, SspSystem) {
    let mut sys = systems::tatra_road(&fmus());
    for (n, v) in tatra {
        bind(&mut sys, "Tatra815", n, ParamValue::Real(*v));
    }
    for (n, v) in road {
        bind(&mut sys, "Road", n, v.clone());
    }
    let alone = systems::tatra_alone(&sys);
    let open = |s: &System, file: String| open_ssp(write(s, dir, &file)).unwrap();
    (open(&sys, format!("{name}.ssp")), open(&alone, format!("{name}-alone.ssp")))
}

/// The largest RMS difference of Tatra815's `vars` between the coupled system (step `h`,
/// coupling `alg`) and Tatra815 alone on its internal road (1 ms), as a fraction of each
/// variable's dynamic RMS, over the 1 ms points of the first `stop` seconds.
fn road_criterion((sys, alone): &(SspSystem, SspSystem), vars: &[String], h: f64, alg: Algorithm, stop: f64) -> f64 {
    let cols: Vec<String> = vars.iter().map(|v| format!("Tatra815.{v}")).collect();
    let go = |s: &SspSystem, h: f64, alg| {
        cosimulate(
            s,
            &CosimOptions { step: h, stop: Some(stop), algorithm: alg, record: cols.clone(), ..Default::default() },
        )
        .unwrap()
    };
    let reference = go(alone, 1e-3, Algorithm::Jacobi);
    let r = go(sys, h, alg);
    let every = (1e-3 / h).round() as usize;
    let mut worst: f64 = 0.0;
    for c in &cols {
        let (f, refj) = (col(&r, c), col(&reference, c));
        let n = refj.len() - 1;
        // Row 0 is the start; row k ends the k-th 1 ms step of the reference.
        let ours: Vec<f64> = (1..=n).map(|k| f[k * every]).collect();
        let refj = &refj[1..];
        let mean = refj.iter().sum::<f64>() / n as f64;
        let dyn_rms = (refj.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
        let diff = (ours.iter().zip(refj).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / n as f64).sqrt();
        worst = worst.max(diff / dyn_rms);
    }
    worst
}

/// Road.fmu + Tatra815 against Tatra815 on its internal road, each coupling with the meaning of
/// Road.fmu's outputs that fits it (docs/powertrain.md, "What the outputs at a communication
/// point mean"): Jacobi (the shipped system, as libcosim runs it) with the outputs extrapolated to
/// the step's end, Gauss–Seidel (Tatra815 steps first and hands Road.fmu the positions of the
/// step's end) with them held.
///
/// - The body's motion (heave, pitch, roll) within 0.1 % of its dynamic RMS at 1 ms and 0.5 ms;
///   the other pairing (the road one step behind, or ahead) is ten times further off.
/// - The tyre forces of the shipped system (tyre dampers on, the road filtered over the tyre's
///   contact length) within 5 % at 1 ms and closer at 0.5 ms.
/// - With a point contact the same holds with the tyre dampers off and the tyres off the road's
///   1 cm samples at the communication points. With the dampers on, a force read at a
///   communication point holds c_t·ż, and ż jumps at every sample (each 1 ms step at 10 m/s
///   crosses one): those figures are printed, not bounded (point-contact damped forces do not
///   converge in the grid either).
#[test]
fn road_fmu_and_tatra815_reproduce_the_internal_road_better_with_a_smaller_step() {
    let dir = tempfile::tempdir().unwrap();
    let held = [("outputs.extrapolate", ParamValue::Boolean(false))];
    let stop = 3.0;
    let body: Vec<String> = ["body.z", "body.pitch", "body.roll"].iter().map(|s| s.to_string()).collect();
    let forces: Vec<String> = TYRES.iter().map(|t| format!("tyre.{t}.Fz")).collect();
    let point = ("road.iso.contactLength", 0.0);
    let point_road = (point.0, ParamValue::Real(point.1));
    let undamped: Vec<(String, f64)> = TYRES
        .iter()
        .map(|t| (format!("tyre.{t}.c"), 0.0))
        .chain([("vehicle.x0".to_string(), 4.8733), (point.0.to_string(), point.1)])
        .collect();
    let undamped: Vec<(&str, f64)> = undamped.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let d = dir.path();
    let shipped = tatra_pair(d, "shipped", &[], &[]);
    let shipped_held = tatra_pair(d, "held", &[], &held);
    let (free, free_held) = (
        tatra_pair(d, "free", &undamped, std::slice::from_ref(&point_road)),
        tatra_pair(d, "free-held", &undamped, &[held[0].clone(), point_road.clone()]),
    );
    let (pc, pc_held) = (
        tatra_pair(d, "point", &[point], std::slice::from_ref(&point_road)),
        tatra_pair(d, "point-held", &[point], &[held[0].clone(), point_road.clone()]),
    );
    let e = |what: &str, pair: &(SspSystem, SspSystem), vars: &[String], alg: Algorithm| -> [f64; 2] {
        let v = [1e-3, 5e-4].map(|h| road_criterion(pair, vars, h, alg, stop));
        eprintln!(
            "{what}, {alg:?}: largest RMS difference {:.4} % at 1 ms, {:.4} % at 0.5 ms",
            100.0 * v[0],
            100.0 * v[1]
        );
        v
    };
    let jb = e("body, extrapolated", &shipped, &body, Algorithm::Jacobi);
    let gb = e("body, held", &shipped_held, &body, Algorithm::GaussSeidel);
    let jb_off = e("body, held", &shipped_held, &body, Algorithm::Jacobi);
    let gb_off = e("body, extrapolated", &shipped, &body, Algorithm::GaussSeidel);
    for (v, off) in [(jb, jb_off), (gb, gb_off)] {
        assert!(v[0] < 1e-3 && v[1] < 1e-3, "body motion off by {v:?}");
        assert!(off[0] > 10.0 * v[0], "the other pairing ({off:?}) is not ten times further off than {v:?}");
    }
    let js = e("forces (shipped), extrapolated", &shipped, &forces, Algorithm::Jacobi);
    let gs = e("forces (shipped), held", &shipped_held, &forces, Algorithm::GaussSeidel);
    let jf = e("forces, point contact, no tyre damping, extrapolated", &free, &forces, Algorithm::Jacobi);
    let gf = e("forces, point contact, no tyre damping, held", &free_held, &forces, Algorithm::GaussSeidel);
    for v in [js, gs, jf, gf] {
        assert!(v[0] < 0.05, "tyre forces off by {:.2} % ≥ 5 % at 1 ms", 100.0 * v[0]);
        assert!(v[1] < v[0], "tyre forces: 0.5 ms ({}) not closer than 1 ms ({})", v[1], v[0]);
    }
    e("forces, point contact, tyre damping on, extrapolated", &pc, &forces, Algorithm::Jacobi);
    e("forces, point contact, tyre damping on, held", &pc_held, &forces, Algorithm::GaussSeidel);
}

fn cosim_python() -> Option<PathBuf> {
    let py = python()?;
    let ok =
        std::process::Command::new(&py).args(["-c", "import libcosimpy"]).output().is_ok_and(|o| o.status.success());
    if !ok {
        assert!(std::env::var_os("WHEELROAD_REQUIRE_FMPY").is_none(), "{} has no libcosimpy", py.display());
        return None;
    }
    Some(py)
}

fn cosim_tool(py: &Path, args: &[&str]) -> String {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/cosim_tool.py");
    let out = std::process::Command::new(py).arg(&script).args(args).output().expect("run python");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "cosim_tool.py {args:?} failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    text
}

/// Both systems, shortened where the comparison allows (the powertrain run keeps its shift: the
/// speed step is moved to 2 s and the run ends at 4 s, after the shift at 2.7 s): ours (Jacobi) = libcosim within 1e-9
/// relative; ours with fmpy's start convention = fmpy's `simulate_ssp` (given the SSD's
/// bindings) within 1e-9 relative.
#[test]
fn the_three_masters_agree_on_both_systems() {
    let Some(py) = python() else { return };
    let cosim_py = cosim_python();
    let dir = tempfile::tempdir().unwrap();
    let mut pt = systems::powertrain_mis2(&fmus());
    bind(&mut pt, "Driver", "driver.step.time", ParamValue::Real(2.0));
    pt.stop = 4.0;
    let cases = [(write(&pt, dir.path(), "pt.ssp"), pt.stop), {
        let mut tr = systems::tatra_road(&fmus());
        tr.stop = 4.0;
        (write(&tr, dir.path(), "tr.ssp"), tr.stop)
    }];
    for (ssp, stop) in &cases {
        let name = ssp.file_name().unwrap().to_string_lossy().to_string();
        let sys = open_ssp(ssp).unwrap();
        let h = sys.ssd.step_size.unwrap();
        // libcosim's observer reads back an input as it was set before the step, ours after the
        // exchange that ends it: the outputs are compared.
        let outputs: Vec<String> = sys
            .ssd
            .components
            .iter()
            .flat_map(|c| {
                c.connectors.iter().filter(|k| k.kind == "output").map(move |k| format!("{}.{}", c.name, k.name))
            })
            .collect();
        let ours = cosimulate(&sys, &CosimOptions { step: h, record: outputs, ..Default::default() }).unwrap();
        // libcosim: every output, rows after each step.
        if let Some(cpy) = &cosim_py {
            let out = dir.path().join(format!("{name}.libcosim.csv"));
            let rec = ours.columns[1..].join(",");
            cosim_tool(
                cpy,
                &[
                    "ssp",
                    ssp.to_str().unwrap(),
                    out.to_str().unwrap(),
                    "--stop",
                    &stop.to_string(),
                    "--step",
                    &h.to_string(),
                    "--record",
                    &rec,
                ],
            );
            // The whole run. libcosim's step is t_{n+1} − t_n of its integer-nanosecond time points
            // in double, not h, so Tatra815's position, the sum of its steps, parts from ours in the
            // last bits (1e-13 of it over 10 s); Road.fmu's outputs are continuous in the position
            // (the secant rate), so that stays at the rounding level (docs/powertrain.md).
            let (hd, rows) = read_csv(&out);
            assert_eq!(rows.len(), ours.rows.len() - 1, "{name}: libcosim's rows");
            assert_tables_agree(
                &format!("{name}: libcosim vs ours"),
                (&hd, &rows),
                (&ours.columns, &ours.rows[1..]),
                1e-9,
            );
            eprintln!("{name}: libcosim = ours (1e-9 relative), {} rows", rows.len());
        }
        // fmpy: its rows are labelled with the step's start; its row k is our row k + 1.
        let zero =
            cosimulate(&sys, &CosimOptions { step: h, connected_inputs_start_at_zero: true, ..Default::default() })
                .unwrap();
        let out = dir.path().join(format!("{name}.fmpy.csv"));
        let info =
            fmpy(&py, &["ssp-bound", ssp.to_str().unwrap(), &stop.to_string(), &h.to_string(), out.to_str().unwrap()]);
        let (hd, mut rows) = read_csv(&out);
        // fmpy adds its steps up and may take one step past the stop time.
        rows.truncate(zero.rows.len() - 1);
        assert!(info["parameters"].as_u64().unwrap() > 3, "{info}");
        for (k, row) in rows.iter_mut().enumerate() {
            assert!((row[0] - zero.rows[k][0]).abs() < 1e-9, "{name} row {k}: fmpy time {}", row[0]);
            row[0] = zero.rows[k + 1][0];
        }
        let n = rows.len();
        assert!(n + 1 >= zero.rows.len() - 1, "{name}: fmpy gave {n} rows");
        assert_tables_agree(
            &format!("{name}: fmpy vs ours (fmpy's start)"),
            (&hd, &rows),
            (&zero.columns, &zero.rows[1..=n]),
            1e-9,
        );
        eprintln!("{name}: fmpy = ours with fmpy's start (1e-9 relative), {n} rows");
    }
}

/// Jacobi and Gauss–Seidel on the powertrain (the speed step moved to 1 s, 4 s in all): the
/// largest speed and engine-speed error against a Gauss–Seidel run at 0.25 ms falls with the
/// communication step (first order: 10× the step, about 10× the error).
#[test]
fn jacobi_and_gauss_seidel_converge_with_the_step() {
    let dir = tempfile::tempdir().unwrap();
    let mut pt = systems::powertrain_mis2(&fmus());
    bind(&mut pt, "Driver", "driver.step.time", ParamValue::Real(1.0));
    bind(&mut pt, "Driver", "driver.gear0", ParamValue::Integer(9));
    bind(&mut pt, "Mis2", "drive.ratio", ParamValue::Real(DEFAULT_RATIOS[8]));
    pt.stop = 4.0;
    let ssp = write(&pt, dir.path(), "pt.ssp");
    let fine_h = 2.5e-4;
    let fine = run(&ssp, fine_h, None, Algorithm::GaussSeidel);
    let fv = col(&fine, "Mis2.vehicle.speed");
    let err = |h: f64, alg| {
        let r = run(&ssp, h, None, alg);
        let v = col(&r, "Mis2.vehicle.speed");
        let every = (h / fine_h).round() as usize;
        (0..v.len()).map(|k| (v[k] - fv[k * every]).abs()).fold(0.0, f64::max)
    };
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let e: Vec<f64> = [1e-3, 2e-3, 5e-3, 1e-2].iter().map(|&h| err(h, alg)).collect();
        eprintln!("{alg:?}: largest speed error at 1, 2, 5, 10 ms: {e:.3?} m/s");
        assert!(e.windows(2).all(|w| w[0] < w[1]), "{alg:?}: {e:?}");
        assert!(e[0] < e[3] / 4.0, "{alg:?}: {e:?}");
    }
}

/// Mis2 allowed too few sub-steps for a 1 ms step (`solver.maxSubSteps` = 5 of its 0.1 ms):
/// without rollback the master stops naming the discard, with `--rollback` it redoes every
/// step as two of 0.5 ms, so the run equals one at 0.5 ms bit for bit.
#[test]
fn rollback_redoes_a_discarded_step_in_halves() {
    let dir = tempfile::tempdir().unwrap();
    let mut pt = systems::powertrain_mis2(&fmus());
    bind(&mut pt, "Mis2", "solver.maxSubSteps", ParamValue::Integer(5));
    pt.stop = 0.5;
    let ssp = write(&pt, dir.path(), "pt.ssp");
    let sys = open_ssp(&ssp).unwrap();
    let e = cosimulate(&sys, &CosimOptions { step: 1e-3, ..Default::default() }).unwrap_err().to_string();
    assert!(e.contains("discarded") && e.contains("--rollback"), "{e}");
    let r = cosimulate(&sys, &CosimOptions { step: 1e-3, rollback: true, ..Default::default() }).unwrap();
    let half = cosimulate(&sys, &CosimOptions { step: 5e-4, ..Default::default() }).unwrap();
    assert_eq!(r.rows.len(), 501);
    for (k, row) in r.rows.iter().enumerate() {
        assert_eq!(row[1..], half.rows[2 * k][1..], "row {k} (t = {} s)", row[0]);
    }
}
