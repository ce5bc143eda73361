//! `wheelroad track` in the library (`vehicle::track_system::run`: TrackDriver's driver and Car.fmu's
//! car through the FMI instance layer, 10 ms communication steps, the car's RK4 at 0.1 ms): the
//! first 10 s of the ideal run on c1 from rest (about 90 m) and 10 s on the 20 % stochastic-uneven
//! surface. A full run (about 103 s simulated) costs about 10.3 times one of these; the figures and
//! the one-shot wall times of the full run and of `--compare` are in docs/benchmarks.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::vehicle::track_system::{run, Settings, Surface};

fn track(c: &mut Criterion) {
    let mut g = c.benchmark_group("track_c1_10s");
    g.measurement_time(Duration::from_secs(30)).sample_size(10);
    let ideal = Settings { stop: 10.0, ..Settings::default() };
    g.bench_function("ideal", |b| b.iter(|| black_box(run(&ideal, false, &|_| {}).unwrap().summary)));
    let uneven =
        Settings { stop: 10.0, surface: Surface::Uneven { unevenness: 0.2, path_const: 0.03 }, ..Settings::default() };
    g.bench_function("uneven20", |b| b.iter(|| black_box(run(&uneven, false, &|_| {}).unwrap().summary)));
    g.finish();
}

criterion_group!(benches, track);
criterion_main!(benches);
