//! The road library at scale (docs/roads.md; issue 4's benchmarks):
//! (a) ISO 8608 generation of N = 10⁷ samples, two tracks (class C, Δx =
//! 0.01 m: 100 km of road), phases, amplitudes, spectra and two inverse real
//! FFTs; (b) the circular-wheel envelope table at R = 0.5 m, Δx = 0.01 m for
//! N = 10⁶ and 10⁷ (the time per sample shows linearity); (c) statistics,
//! periodogram and ISO fit of one 10⁷-sample track; (d) Tatra815 driven
//! 10 s over its internal `iso8608` road (the road at every RK4 stage) next
//! to the same loop fed held road inputs, and over the same road as a 1 km
//! measured file (`road.source = file`), with point contact and through the
//! 0.2 m contact-length filter. Criterion reports
//! samples per second (`Throughput::Elements`). `benches/numpy_iso8608.py`
//! times numpy's rfft-based equivalent of (a) for comparison.
//!
//! Run: `cargo bench --bench road` (about three minutes on a 2-core VM).
//! Under `cargo test --benches` (`--bench` not given) each routine runs once at
//! N/1000 (10³–10⁴ samples, distinct sizes keep the benchmark IDs apart) as a smoke test.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use wheelroad::road::envelope::envelope;
use wheelroad::road::iso8608::{generate, RoadClass, RoadSpec};
use wheelroad::road::stats::{fit_iso, periodogram, Stats};
use wheelroad::road::Track;
use wheelroad::study::pavement;
use wheelroad::vehicle::tatra815::Tatra815;

mod common;

const DX: f64 = 0.01;

/// Full size under `cargo bench`, a thousandth otherwise (criterion runs each
/// routine once in test mode).
fn size(n: usize) -> usize {
    if std::env::args().any(|a| a == "--bench") {
        n
    } else {
        n / 1000
    }
}

fn spec(n: usize) -> RoadSpec {
    RoadSpec::from_class(RoadClass::C, n as f64 * DX, DX, 1).with_two_tracks(0.0)
}

fn generation(c: &mut Criterion) {
    let mut g = c.benchmark_group("road_generate_two_tracks");
    g.sample_size(10).measurement_time(Duration::from_secs(15));
    let n = size(10_000_000);
    g.throughput(Throughput::Elements(2 * n as u64));
    let s = spec(n);
    g.bench_with_input(BenchmarkId::from_parameter(n), &s, |b, s| b.iter(|| black_box(generate(s).unwrap())));
    g.finish();
}

fn envelopes(c: &mut Criterion) {
    let mut g = c.benchmark_group("road_envelope_r0.5");
    g.sample_size(10).measurement_time(Duration::from_secs(15));
    for n in [size(1_000_000), size(10_000_000)] {
        let mut s = spec(n);
        s.tracks = 1;
        let p = generate(&s).unwrap();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| black_box(envelope(p, Track::Left, 0.5).unwrap()))
        });
    }
    g.finish();
}

fn statistics(c: &mut Criterion) {
    let mut g = c.benchmark_group("road_stats_psd_fit");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let n = size(10_000_000);
    let mut s = spec(n);
    s.tracks = 1;
    let p = generate(&s).unwrap();
    g.throughput(Throughput::Elements(n as u64));
    g.bench_with_input(BenchmarkId::from_parameter(n), &p.left, |b, z| {
        b.iter(|| {
            let st = Stats::of(z).unwrap();
            let psd = periodogram(z, DX).unwrap();
            black_box((st, fit_iso(&psd).unwrap()))
        })
    });
    g.finish();
}

fn internal_road(c: &mut Criterion) {
    use wheelroad::model::Model;
    let mut g = c.benchmark_group("tatra815_10s_road");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let steps = if std::env::args().any(|a| a == "--bench") { 10_000 } else { 10 };
    let h = common::H;
    let roads = common::road_table(steps);
    g.bench_function("held_inputs", |b| {
        b.iter(|| {
            let mut m = Tatra815::default();
            m.initialize(0.0).unwrap();
            let mut acc = 0.0;
            for (k, z) in roads.iter().enumerate() {
                m.set_road(*z);
                m.do_step(k as f64 * h, h).unwrap();
                acc += m.tyre_forces()[0];
            }
            black_box(acc)
        })
    });
    // The pavement-load study's model: class C inside the model (built once, outside the loop).
    let cfg = pavement::Config::default();
    let built = pavement::model(&cfg, RoadClass::C).unwrap();
    g.bench_function("internal_iso8608", |b| {
        b.iter(|| {
            let mut m = built.clone();
            m.initialize(0.0).unwrap(); // settles again; the road is not rebuilt
            let mut acc = 0.0;
            for k in 0..steps {
                m.do_step(k as f64 * h, h).unwrap();
                acc += m.tyre_forces()[0];
            }
            black_box(acc)
        })
    });
    // The same class C road as a measured file (1 km, 10⁵ points per track, `road.source =
    // file`): point contact, and through the exact 0.2 m contact-length filter (two lookups).
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.csv");
    let road = generate(&RoadSpec::from_class(RoadClass::C, 1000.0, DX, 1).with_two_tracks(0.0)).unwrap();
    let mut text = String::from("x,z_left,z_right\n");
    for k in 0..road.left.len() {
        text.push_str(&format!("{:?},{:?},{:?}\n", k as f64 * DX, road.left[k], road.track(Track::Right)[k]));
    }
    std::fs::write(&path, text).unwrap();
    for (name, contact) in [("internal_file", 0.0), ("internal_file_contact_0.2m", 0.2)] {
        let table = Tatra815::table();
        let mut m = Tatra815::default();
        table.set_choice(&mut m, "road.source", "file").unwrap();
        table.set_str(&mut m, "road.file", &path.display().to_string()).unwrap();
        table.set_real(&mut m, "road.file.contactLength", contact).unwrap();
        table.set_real(&mut m, "vehicle.x0", 20.0).unwrap();
        m.set_speed(cfg.speed_kmh / 3.6);
        m.initialize(0.0).unwrap(); // builds the road once
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut m = m.clone();
                m.initialize(0.0).unwrap();
                let mut acc = 0.0;
                for k in 0..steps {
                    m.do_step(k as f64 * h, h).unwrap();
                    acc += m.tyre_forces()[0];
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, generation, envelopes, statistics, internal_road);
criterion_main!(benches);
