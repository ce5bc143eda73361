//! `wheelroad sweep` scaling on this machine: the same 64-run SPEC (Tatra815
//! FMU on a class C road at 10 km/h, 2 s at a 2 ms communication step and
//! the model's 0.5 ms RK4 step, a 4 × 4 grid of body mass and front tyre
//! stiffness × 4 road seeds, 2 outputs × 8 statistics) with 1 and with 2
//! worker threads. Criterion reports the time of the whole sweep (64 runs;
//! FMU unpacking and loading included, once per worker):
//!
//! - `sweep_64_runs/jobs_N`: the library (`wheelroad::sweep::run`), what the command runs;
//! - `sweep_64_runs_process/jobs_N`: the whole `wheelroad sweep SPEC.json --jobs N --out FILE`
//!   process (start, SPEC, runs, the results CSV), as a user runs it.
//!
//! About 2 × 10 samples of ≈ 0.5 s (1 job) per group on an idle 2-core machine: a few
//! minutes for the whole bench.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelroad::sweep::{self, Spec};

mod common;

fn benches(c: &mut Criterion) {
    let (_dir, fmu) = common::packaged_fmu("Tatra815");
    let text = serde_json::json!({
        "fmu": fmu.display().to_string(),
        "stop": 2.0,
        "step": 0.002,
        "from": 0.5,
        "parameters": {"road.source": "iso8608", "road.iso.class": "C", "vehicle.speed": 10.0},
        "grid": {"body.mass": [10000.0, 11500.0, 13000.0, 14500.0], "tyre.frontRight.k": [7e5, 9e5, 1.1e6, 1.3e6]},
        "seeds": {"name": "road.iso.seed", "first": 1, "count": 4},
        "outputs": ["tyre.frontRight.Fz", "body.z"],
        "statistics": ["min", "max", "mean", "rms", "std", "dlc", "p95", "final"]
    })
    .to_string();
    let spec = Spec::parse(&text, std::path::Path::new(".")).unwrap();
    assert_eq!(spec.run_count(), 64);
    let mut g = c.benchmark_group("sweep_64_runs");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for jobs in [1usize, 2] {
        g.bench_function(format!("jobs_{jobs}"), |b| {
            b.iter(|| {
                let t =
                    sweep::run(black_box(&spec), &sweep::run::Options { jobs, ..Default::default() }, &|_| {}).unwrap();
                assert_eq!(t.errors(), 0);
                t
            })
        });
    }
    g.finish();

    let dir = tempfile::tempdir().unwrap();
    let spec_path = dir.path().join("sweep64.json");
    std::fs::write(&spec_path, &text).unwrap();
    let out = dir.path().join("results.csv");
    let exe = env!("CARGO_BIN_EXE_wheelroad");
    let mut g = c.benchmark_group("sweep_64_runs_process");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for jobs in [1usize, 2] {
        g.bench_function(format!("jobs_{jobs}"), |b| {
            b.iter(|| {
                let o = std::process::Command::new(exe)
                    .arg("sweep")
                    .arg(&spec_path)
                    .args(["--jobs", &jobs.to_string(), "--out"])
                    .arg(&out)
                    .output()
                    .expect("wheelroad runs");
                assert!(o.status.success(), "wheelroad sweep failed: {}", String::from_utf8_lossy(&o.stderr));
            })
        });
    }
    g.finish();
}

criterion_group!(benches_group, benches);
criterion_main!(benches_group);
