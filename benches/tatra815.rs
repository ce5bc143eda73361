//! Tatra815 over 10 s of driving at 1 ms communication steps and 0.5 ms
//! internal steps: (a) the plain Rust model loop; (b) the same through the C
//! ABI of the packaged .fmu via the master's loader (one fmi2SetReal of the 6
//! road heights, one fmi2DoStep, one fmi2GetReal of the 6 tyre forces per
//! step). Criterion reports the time per 10 s run; simulated seconds per
//! wall second = 10 s / that time.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::model::{Context, Model};
use wheelroad::vehicle::tatra815::Tatra815;

const H: f64 = 1e-3;
const STEPS: usize = 10_000;

/// The road heights under the six tyres at step k: a rough, smooth-ish signal.
fn road(k: usize) -> [f64; 6] {
    let t = k as f64 * H;
    let mut z = [0.0; 6];
    for (j, zj) in z.iter_mut().enumerate() {
        *zj = 0.01 * (7.0 * t + j as f64).sin() + 0.004 * (31.0 * t + 2.0 * j as f64).sin();
    }
    z
}

fn pure_rust(c: &mut Criterion) {
    let mut g = c.benchmark_group("tatra815_10s");
    g.measurement_time(Duration::from_secs(10)).sample_size(20);
    g.bench_function("a_rust_model_loop", |b| {
        b.iter(|| {
            let mut m = Tatra815::new(&Context::default());
            m.initialize(0.0).unwrap();
            let mut acc = 0.0;
            for k in 0..STEPS {
                m.set_road(road(k));
                m.do_step(k as f64 * H, H).unwrap();
                acc += m.tyre_forces()[0];
            }
            black_box(acc)
        })
    });
    g.finish();
}

criterion_group!(benches, pure_rust);
criterion_main!(benches);
