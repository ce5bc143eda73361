//! Engine.fmu, Driver.fmu and Road.fmu per fmi2DoStep through the C ABI of the packaged .fmu (via
//! the master's loader): 1000 communication steps of 1 ms, per step one fmi2SetReal of the inputs,
//! one fmi2DoStep, one fmi2GetReal of the outputs a partner reads. Criterion reports the time per
//! 1000 steps (1 s simulated); ns per step = that / 1000.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::master::{open_fmu, Instance};

mod common;

use common::H;
const STEPS: usize = 1000;

/// (FMU, inputs, outputs, input values at step k).
type Case = (&'static str, &'static [&'static str], &'static [&'static str], fn(usize) -> Vec<f64>);

const CASES: [Case; 3] = [
    ("Engine", &["engine.throttle", "engine.speed"], &["engine.torque"], |k| {
        let t = k as f64 * H;
        vec![0.5 + 0.4 * (3.0 * t).sin(), 120.0 + 30.0 * t]
    }),
    ("Driver", &["vehicle.speed", "vehicle.x", "engine.speed"], &["engine.throttle", "brake.torque"], |k| {
        let t = k as f64 * H;
        vec![10.0 + 0.5 * (2.0 * t).sin(), 10.0 * t, 110.0 + 5.0 * t]
    }),
    (
        "Road",
        &[
            "contact[1].x",
            "contact[1].v",
            "contact[2].x",
            "contact[2].v",
            "contact[3].x",
            "contact[3].v",
            "contact[4].x",
            "contact[4].v",
        ],
        &[
            "contact[1].z",
            "contact[1].zdot",
            "contact[2].z",
            "contact[2].zdot",
            "contact[3].z",
            "contact[3].zdot",
            "contact[4].z",
            "contact[4].zdot",
        ],
        |k| {
            let x = 12.5 * k as f64 * H;
            vec![x, 12.5, x, 12.5, x - 4.0, 12.5, x - 4.0, 12.5]
        },
    ),
];

fn c_abi(c: &mut Criterion) {
    let mut g = c.benchmark_group("powertrain_1000_steps");
    g.measurement_time(Duration::from_secs(5)).sample_size(20);
    for (id, ins, outs, input) in CASES {
        let (_dir, path) = common::packaged_fmu(id);
        let fmu = open_fmu(&path).unwrap();
        let md = fmu.model_description();
        let vr = |n: &&str| md.variable_by_name(n).unwrap().value_reference;
        let ins: Vec<u32> = ins.iter().map(vr).collect();
        let outs: Vec<u32> = outs.iter().map(vr).collect();
        let u: Vec<Vec<f64>> = (0..STEPS).map(input).collect();
        let inst = Instance::new(&fmu, "bench", false).unwrap();
        g.bench_function(id, |b| {
            b.iter(|| {
                let f = inst.functions();
                let c = inst.component();
                inst.reset().unwrap();
                inst.setup_experiment(0.0, None).unwrap();
                inst.enter_initialization_mode().unwrap();
                inst.exit_initialization_mode().unwrap();
                let mut out = vec![0.0f64; outs.len()];
                let mut acc = 0.0;
                for (k, uk) in u.iter().enumerate() {
                    // SAFETY: valid instance, arrays of matching length.
                    unsafe {
                        assert_eq!((f.fmi2SetReal)(c, ins.as_ptr(), ins.len(), uk.as_ptr()), 0);
                        assert_eq!((f.fmi2DoStep)(c, k as f64 * H, H, 1), 0);
                        assert_eq!((f.fmi2GetReal)(c, outs.as_ptr(), outs.len(), out.as_mut_ptr()), 0);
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
