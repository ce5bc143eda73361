//! The tyre layer's speed: (a) one steady-state Magic Formula evaluation (MF 5.2 / PAC2002, combined
//! slip with M_z, M_y, M_x) of the built-in truck tyre, next to the pure-slip F_x0 alone; (b) the
//! characteristic curves `wheelroad tyre curves` computes (4 loads × 1000 points for F_x–κ, F_y–α and
//! M_z–α, 4 × 4 combined-slip sweeps, R_e–F_z), without the plots.
//!
//! Run: `cargo bench --bench tyre` (under a minute). Under `cargo test --benches` each routine runs
//! once as a smoke test.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use wheelroad::tyre::mf::{curves, pure_fx, steady_state, SlipInput, TyreParams};

fn evaluation(c: &mut Criterion) {
    let p = TyreParams::builtin_truck();
    let s = SlipInput { kappa: -0.07, alpha: 0.04, gamma: 0.01, ..SlipInput::new(38_000.0, 20.0) };
    let mut g = c.benchmark_group("mf52");
    g.throughput(Throughput::Elements(1));
    g.bench_function("steady_state_combined", |b| b.iter(|| steady_state(black_box(&p), black_box(&s))));
    g.bench_function("pure_fx", |b| b.iter(|| pure_fx(black_box(&p), black_box(&s))));
    g.finish();
}

fn curve_set(c: &mut Criterion) {
    let p = TyreParams::builtin_truck();
    let loads: Vec<f64> = [0.5, 1.0, 1.5, 2.0].iter().map(|f| f * p.fnomin).collect();
    let mut g = c.benchmark_group("tyre_curves");
    g.measurement_time(Duration::from_secs(8));
    g.bench_function("4_loads_x_1000_points", |b| b.iter(|| curves(black_box(&p), black_box(&loads), 1000)));
    g.finish();
}

criterion_group!(benches, evaluation, curve_set);
criterion_main!(benches);
