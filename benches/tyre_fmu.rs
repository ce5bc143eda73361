//! Tyre.fmu per fmi2DoStep through the C ABI of the packaged .fmu (via the master's loader): 1 ms
//! communication steps with the default internal step (0.1 ms: 10 RK4 sub-steps), per step one
//! fmi2SetReal of the wheel inputs (vx, vy, omega, camber), one fmi2DoStep, one fmi2GetReal of the six
//! forces and moments. Load mode (the load held: the curves' shape is computed once) and deflection
//! mode with a varying deflection (the shape recomputed every step). Criterion reports the time per
//! 1000 steps (1 s simulated); ns per step = that / 1000.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};
use wheelroad::model::Model;
use wheelroad::vehicle::tyre_fmu::TyreFmu;

mod common;

use common::H;
const STEPS: usize = 1000;

fn c_abi(c: &mut Criterion) {
    let mut g = c.benchmark_group("tyre_fmu_1000_steps");
    g.measurement_time(Duration::from_secs(10)).sample_size(20);
    let (_dir, path) = common::packaged_fmu("Tyre");
    let fmu = open_fmu(&path).unwrap();
    let table = TyreFmu::table();
    let vr = |n: &str| table.vr(n).unwrap();
    let inputs = [vr("wheel.vx"), vr("wheel.vy"), vr("wheel.omega"), vr("wheel.camber")];
    let vert = [vr("tyre.deflection"), vr("tyre.load")];
    let outs = [vr("tyre.Fx"), vr("tyre.Fy"), vr("tyre.Fz"), vr("tyre.Mx"), vr("tyre.My"), vr("tyre.Mz")];
    let mode = vr("tyre.verticalMode");
    // Tabulated inputs: a wheel at 15–17 m/s with a slowly varying slip and side slip.
    let u: Vec<[f64; 4]> = (0..STEPS)
        .map(|k| {
            let t = k as f64 * H;
            let vx = 16.0 + (2.0 * t).sin();
            [vx, 0.3 * (3.0 * t).sin(), vx / 0.526 * (1.0 - 0.03 * (5.0 * t).sin()), 0.01]
        })
        .collect();
    let defl: Vec<f64> = (0..STEPS).map(|k| 0.03 + 0.002 * (40.0 * k as f64 * H).sin()).collect();
    let inst = Instance::new(&fmu, "bench", false).unwrap();
    for (name, m) in [("load_mode", 2), ("deflection_mode", 1)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let f = inst.functions();
                let c = inst.component();
                inst.reset().unwrap();
                // SAFETY: valid instance; one value reference and value each.
                unsafe {
                    assert_eq!((f.fmi2SetInteger)(c, &mode, 1, &m), 0);
                    assert_eq!((f.fmi2SetReal)(c, vert.as_ptr(), 2, [0.03, 30_000.0].as_ptr()), 0);
                }
                inst.setup_experiment(0.0, None).unwrap();
                inst.enter_initialization_mode().unwrap();
                inst.exit_initialization_mode().unwrap();
                let mut out = [0.0f64; 6];
                let mut acc = 0.0;
                for k in 0..STEPS {
                    // SAFETY: valid instance, arrays of matching length.
                    unsafe {
                        assert_eq!((f.fmi2SetReal)(c, inputs.as_ptr(), 4, u[k].as_ptr()), 0);
                        if m == 1 {
                            assert_eq!((f.fmi2SetReal)(c, vert.as_ptr(), 1, &defl[k]), 0);
                        }
                        assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
                        assert_eq!((f.fmi2GetReal)(c, outs.as_ptr(), 6, out.as_mut_ptr()), 0);
                    }
                    acc += out[0];
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, c_abi);
criterion_main!(benches);
