//! Tatra815 over 10 s of driving at 1 ms communication steps and 0.5 ms
//! internal steps: (a) the plain Rust model loop; (b) the same through the C
//! ABI of the packaged .fmu via the master's loader (one fmi2SetReal of the 6
//! road heights, one fmi2DoStep, one fmi2GetReal of the 6 tyre forces per
//! step). Criterion reports the time per 10 s run; simulated seconds per
//! wall second = 10 s / that time. `tatra815_integrators_10s`: the loop of (a)
//! with RK4 and with Newmark's method.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::{Context, Model};
use wheelroad::vehicle::tatra815::Tatra815;

mod common;

use common::H;
const STEPS: usize = 10_000;

/// (a): `m` initialized, then STEPS steps with the road heights of `roads`, the sum of the front
/// right tyre's loads.
fn model_loop(mut m: Tatra815, roads: &[[f64; 6]]) -> f64 {
    m.initialize(0.0).unwrap();
    let mut acc = 0.0;
    for (k, z) in roads.iter().enumerate().take(STEPS) {
        m.set_road(*z);
        m.do_step(k as f64 * H, H).unwrap();
        acc += m.tyre_forces()[0];
    }
    acc
}

fn pure_rust(c: &mut Criterion) {
    let mut g = c.benchmark_group("tatra815_10s");
    g.measurement_time(Duration::from_secs(10)).sample_size(20);
    let roads = common::road_table(STEPS);
    g.bench_function("a_rust_model_loop", |b| {
        b.iter(|| black_box(model_loop(Tatra815::new(&Context::default()), &roads)))
    });
    // (b) the packaged .fmu, built from this source tree, through the loader.
    let (_dir, path) = common::packaged_fmu("Tatra815");
    let fmu = open_fmu(&path).unwrap();
    let table = Tatra815::table();
    let road_vr: Vec<u32> =
        wheelroad::vehicle::tatra815::TYRES.iter().map(|t| table.vr(&format!("road.{t}.z")).unwrap()).collect();
    let fz_vr: Vec<u32> =
        wheelroad::vehicle::tatra815::TYRES.iter().map(|t| table.vr(&format!("tyre.{t}.Fz")).unwrap()).collect();
    let inst = Instance::new(&fmu, "bench", false).unwrap();
    g.bench_function("b_c_abi_via_loader", |b| {
        b.iter(|| {
            inst.reset().unwrap();
            inst.setup_experiment(0.0, None).unwrap();
            inst.enter_initialization_mode().unwrap();
            inst.exit_initialization_mode().unwrap();
            let f = inst.functions();
            let c = inst.component();
            let mut out = [0.0f64; 6];
            let mut acc = 0.0;
            for (k, z) in roads.iter().enumerate().take(STEPS) {
                // SAFETY: valid instance, arrays of 6 value references and values.
                unsafe {
                    assert_eq!((f.fmi2SetReal)(c, road_vr.as_ptr(), 6, z.as_ptr()), 0);
                    assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
                    assert_eq!((f.fmi2GetReal)(c, fz_vr.as_ptr(), 6, out.as_mut_ptr()), 0);
                }
                acc += out[0];
            }
            black_box(acc)
        })
    });
    // (c) diagnostic: the same exported functions called in-process (no dlopen).
    {
        use wheelroad::fmi2::exports as x;
        let cb = wheelroad::fmi2::types::fmi2CallbackFunctions::none();
        let guid = std::ffi::CString::new(wheelroad::model::guid::<Tatra815>()).unwrap();
        let c = unsafe { x::fmi2Instantiate(c"bench".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0) };
        g.bench_function("c_exports_in_process", |b| {
            b.iter(|| unsafe {
                x::fmi2Reset(c);
                x::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                x::fmi2EnterInitializationMode(c);
                x::fmi2ExitInitializationMode(c);
                let mut out = [0.0f64; 6];
                let mut acc = 0.0;
                for (k, z) in roads.iter().enumerate().take(STEPS) {
                    assert_eq!(x::fmi2SetReal(c, road_vr.as_ptr(), 6, z.as_ptr()), 0);
                    assert_eq!(x::fmi2DoStep(c, k as f64 * H, H, 1), 0);
                    assert_eq!(x::fmi2GetReal(c, fz_vr.as_ptr(), 6, out.as_mut_ptr()), 0);
                    acc += out[0];
                }
                black_box(acc)
            })
        });
        unsafe { x::fmi2FreeInstance(c) };
    }
    g.finish();
}

/// The two integration methods (`solver.integrator`) on the model loop of (a): 10 s at 1 ms
/// communication steps and 0.5 ms internal steps, the road inputs changing every step.
fn integrators(c: &mut Criterion) {
    let mut g = c.benchmark_group("tatra815_integrators_10s");
    g.measurement_time(Duration::from_secs(10)).sample_size(20);
    let roads = common::road_table(STEPS);
    let table = Tatra815::table();
    for (name, item) in [("a_rk4", "rk4"), ("b_newmark", "newmark")] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut m = Tatra815::new(&Context::default());
                table.set_choice(&mut m, "solver.integrator", item).unwrap();
                black_box(model_loop(m, &roads))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, pure_rust, integrators);
criterion_main!(benches);
