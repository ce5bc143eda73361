//! The master's per-communication-step cost on Tatra815 (1 ms communication
//! step, 0.5 ms internal step: the model's default; rollback off, so no
//! state is saved):
//! (a) a direct loader loop: three C calls per step through
//!     `Instance::functions()`/`component()`: fmi2SetReal of the 6 road
//!     heights, fmi2DoStep, fmi2GetReal of 10 outputs (6 Fz, body.z,
//!     body.pitch, body.roll, body.az);
//! (b) the master's safe API: `Instance::set_real`, `do_step`, `get_real`,
//!     and the 10 outputs recorded into a Vec every step;
//! (c) the same loop driven from fmpy (`FMU2Slave.setReal`, `doStep`,
//!     `getReal`, timed with time.perf_counter by tests/python/fmpy_tool.py
//!     `steploop`), run once in this benchmark run when a Python with fmpy
//!     is found (WHEELROAD_PYTHON or .venv/bin/python) and printed next to
//!     criterion's figures.
//! Criterion reports the time of one communication step (ns/step).
//! Targets (issue 3): (b) − (a) < 50 ns; (b) at least 10× faster than (c).

use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::Model;
use wheelroad::vehicle::tatra815::{Tatra815, TYRES};

mod common;

use common::H;
/// Steps per run from a fresh initialization (re-initialized untimed).
const CHUNK: usize = 10_000;

fn init(inst: &Instance) {
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
}

/// Runs `iters` steps in chunks of at most CHUNK steps from a fresh
/// initialization; only the stepping is timed.
fn timed(inst: &Instance, iters: u64, mut run: impl FnMut(usize) -> f64) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters as usize;
    while left > 0 {
        let n = left.min(CHUNK);
        init(inst);
        let t0 = Instant::now();
        black_box(run(n));
        total += t0.elapsed();
        left -= n;
    }
    total
}

fn python() -> Option<PathBuf> {
    std::env::var_os("WHEELROAD_PYTHON")
        .map(PathBuf::from)
        .or_else(|| Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python")))
        .filter(|p| p.is_file())
}

/// (c): fmpy's loop, timed in Python; ns per step, or why not measured.
fn fmpy_steploop(fmu: &std::path::Path, steps: usize) -> Result<f64, String> {
    let py = python().ok_or("no Python with fmpy (set WHEELROAD_PYTHON or create .venv)")?;
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/fmpy_tool.py");
    let out = std::process::Command::new(py)
        .arg(script)
        .args(["steploop", fmu.to_str().unwrap(), &steps.to_string()])
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().rev().find(|l| l.starts_with('{')).ok_or("no JSON from fmpy_tool.py")?;
    let v: serde_json::Value = serde_json::from_str(line).map_err(|e| e.to_string())?;
    v["ns_per_step"].as_f64().ok_or_else(|| format!("no ns_per_step in {line}"))
}

fn master_step(c: &mut Criterion) {
    let (_dir, path) = common::packaged_fmu("Tatra815");
    let fmu = open_fmu(&path).unwrap();
    let table = Tatra815::table();
    let road_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("road.{t}.z")).unwrap()).collect();
    let mut out_vr: Vec<u32> = TYRES.iter().map(|t| table.vr(&format!("tyre.{t}.Fz")).unwrap()).collect();
    out_vr.extend(["body.z", "body.pitch", "body.roll", "body.az"].iter().map(|n| table.vr(n).unwrap()));
    assert_eq!(out_vr.len(), 10);
    let roads = common::road_table(CHUNK);
    let inst = Instance::new(&fmu, "bench", false).unwrap();

    let mut g = c.benchmark_group("master_step");
    g.measurement_time(Duration::from_secs(5)).sample_size(20);
    g.bench_function("a_direct_c_calls", |b| {
        b.iter_custom(|iters| {
            timed(&inst, iters, |n| {
                let f = inst.functions();
                let comp = inst.component();
                let mut out = [0.0f64; 10];
                let mut acc = 0.0;
                for (k, z) in roads[..n].iter().enumerate() {
                    // SAFETY: a valid instance; 6 and 10 value references and values.
                    unsafe {
                        assert_eq!((f.fmi2SetReal)(comp, road_vr.as_ptr(), 6, z.as_ptr()), 0);
                        assert_eq!((f.fmi2DoStep)(comp, k as f64 * H, H, 1), 0);
                        assert_eq!((f.fmi2GetReal)(comp, out_vr.as_ptr(), 10, out.as_mut_ptr()), 0);
                    }
                    acc += out[0];
                }
                acc
            })
        })
    });
    g.bench_function("b_master_api_recording", |b| {
        b.iter_custom(|iters| {
            timed(&inst, iters, |n| {
                let mut rec: Vec<f64> = Vec::with_capacity(n * 10);
                let mut out = [0.0f64; 10];
                for (k, z) in roads[..n].iter().enumerate() {
                    inst.set_real(&road_vr, z).unwrap();
                    inst.do_step(k as f64 * H, H).unwrap();
                    inst.get_real(&out_vr, &mut out).unwrap();
                    rec.extend_from_slice(&out);
                }
                black_box(&rec);
                rec[rec.len() - 10]
            })
        })
    });
    g.finish();

    match fmpy_steploop(&path, 20_000) {
        Ok(ns) => println!("master_step/c_fmpy_steploop (fmpy FMU2Slave, 20000 steps, perf_counter): {ns:.0} ns/step"),
        Err(e) => println!("master_step/c_fmpy_steploop: not measured: {e}"),
    }
}

criterion_group!(benches, master_step);
criterion_main!(benches);
