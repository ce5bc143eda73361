//! Mis2 over 10 s of driving at 1 ms communication steps through the C ABI
//! of the packaged .fmu (via the master's loader): per step one fmi2SetReal
//! (engine torque, road.z), one fmi2DoStep, one fmi2GetReal of four outputs.
//! Internal step 0.1 ms and 0.5 ms; a flat road (source `inputs`, road.z = 0)
//! and an ISO 8608 class C road built inside the FMU (source `iso8608`).
//! Criterion reports the time per 10 s run; simulated seconds per wall
//! second = 10 s / that time.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::Model;
use wheelroad::vehicle::mis2::Mis2;

mod common;

use common::H;
const STEPS: usize = 10_000;

fn c_abi(c: &mut Criterion) {
    let mut g = c.benchmark_group("mis2_10s");
    g.measurement_time(Duration::from_secs(10)).sample_size(10);
    let (_dir, path) = common::packaged_fmu("Mis2");
    let fmu = open_fmu(&path).unwrap();
    let table = Mis2::table();
    let vr = |n: &str| table.vr(n).unwrap();
    let inputs = [vr("drive.engine.torque"), vr("road.z")];
    let outs = [vr("tyre.Fy"), vr("vehicle.speed"), vr("drive.clutch.torque"), vr("wheel.y")];
    let (source, class, step) = (vr("road.source"), vr("road.iso.class"), vr("solver.step"));
    let inst = Instance::new(&fmu, "bench", false).unwrap();
    for (road, src) in [("flat", 1), ("iso_C", 2)] {
        for h_int in [1e-4, 5e-4] {
            g.bench_function(format!("{road}_internal_{}ms", h_int * 1e3), |b| {
                b.iter(|| {
                    let f = inst.functions();
                    let c = inst.component();
                    inst.reset().unwrap();
                    // SAFETY: valid instance; one value reference and value each.
                    unsafe {
                        assert_eq!((f.fmi2SetInteger)(c, &source, 1, &src), 0);
                        assert_eq!((f.fmi2SetInteger)(c, &class, 1, &3), 0);
                        assert_eq!((f.fmi2SetReal)(c, &step, 1, &h_int), 0);
                    }
                    inst.setup_experiment(0.0, None).unwrap();
                    inst.enter_initialization_mode().unwrap();
                    inst.exit_initialization_mode().unwrap();
                    let mut out = [0.0f64; 4];
                    let u = [0.0f64, 0.0];
                    let mut acc = 0.0;
                    for k in 0..STEPS {
                        // SAFETY: valid instance, arrays of matching length.
                        unsafe {
                            assert_eq!((f.fmi2SetReal)(c, inputs.as_ptr(), 2, u.as_ptr()), 0);
                            assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
                            assert_eq!((f.fmi2GetReal)(c, outs.as_ptr(), 4, out.as_mut_ptr()), 0);
                        }
                        acc += out[0];
                    }
                    black_box(acc)
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, c_abi);
criterion_main!(benches);
