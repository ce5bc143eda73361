//! `wheelroad braking` in the library (`study::braking::run`, Mis2 with the Magic Formula tyre):
//! one stop from 100 km/h on a flat road and on the 20 % stochastic-uneven road (locked wheel,
//! about 5.7 s simulated each), and `--compare` with one seed per uneven case (24 stops, rayon worker
//! threads as the command uses). Simulated seconds per wall second = the stopping time / the time
//! per run.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::study::braking::{self, Config, RoadKind};

fn stops(c: &mut Criterion) {
    let mut g = c.benchmark_group("braking_100kmh");
    g.measurement_time(Duration::from_secs(20)).sample_size(10);
    g.bench_function("flat", |b| b.iter(|| black_box(braking::run(&Config::default()).unwrap().summary)));
    let uneven = Config { road: RoadKind::Uneven { unevenness: 0.2, path_const: 0.03 }, ..Config::default() };
    g.bench_function("uneven20", |b| b.iter(|| black_box(braking::run(&uneven).unwrap().summary)));
    g.finish();
    let mut g = c.benchmark_group("braking_compare");
    g.measurement_time(Duration::from_secs(60)).sample_size(10);
    g.bench_function("seeds1", |b| {
        b.iter(|| black_box(braking::compare(&Config::default(), 1, &|_, _| {}).unwrap().len()))
    });
    g.finish();
}

criterion_group!(benches, stops);
criterion_main!(benches);
