//! python/wheelroad_dask: a LocalCluster with 2 worker processes gives the
//! table of `wheelroad sweep` (equal within 1e-9, and in the same format); a
//! worker killed mid-sweep loses no run; study SPECs are refused.
//!
//! Needs the venv of scripts/test.sh (fmpy, dask and distributed pinned in
//! tests/python/requirements.txt); skipped without it, as the fmpy tests.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn dask_python() -> Option<PathBuf> {
    let py = common::python()?;
    let ok = Command::new(&py).args(["-c", "import dask.distributed, fmpy"]).output().is_ok_and(|o| o.status.success());
    if !ok {
        if std::env::var_os("WHEELROAD_REQUIRE_FMPY").is_some() {
            panic!("{} has no dask.distributed (tests/python/requirements.txt pins it)", py.display());
        }
        eprintln!("skipping: {} has no dask.distributed", py.display());
        return None;
    }
    Some(py)
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn spec(dir: &Path, fmu: &Path, stop: f64) -> PathBuf {
    let s = serde_json::json!({
        "fmu": fmu.display().to_string(),
        "stop": stop,
        "step": 0.002,
        "from": 0.5,
        "parameters": {"road.source": "iso8608", "road.iso.class": "C", "vehicle.speed": 10.0},
        "grid": {"body.mass": [10000.0, 12500.0, -1.0], "tyre.frontRight.k": [700000, 1.0e6, 1.3e6]},
        "seeds": {"name": "road.iso.seed", "first": 3, "count": 2},
        "outputs": ["tyre.frontRight.Fz", "body.z"],
        "statistics": ["min", "max", "mean", "rms", "std", "dlc", "p95", "final"]
    });
    let p = dir.join("spec.json");
    std::fs::write(&p, serde_json::to_string_pretty(&s).unwrap()).unwrap();
    p
}

fn wheelroad_sweep(spec: &Path, args: &[&std::ffi::OsStr]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelroad")).args(["sweep"]).arg(spec).args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// Same header, same parameters, statistics within 1e-9 (relative to max(1, |x|)),
/// each number written as Rust writes it, error rows on both sides.
fn assert_same_table(rust: &str, dask: &str) {
    let (r, d): (Vec<&str>, Vec<&str>) = (rust.lines().collect(), dask.lines().collect());
    assert_eq!(r.len(), d.len(), "rows:\n{rust}\n---\n{dask}");
    assert_eq!(r[0], d[0], "header");
    let header: Vec<&str> = r[0].split(',').collect();
    let nstat = header.iter().filter(|h| h.contains(".Fz.") || h.contains("body.z.")).count();
    let first_stat = header.len() - 1 - nstat;
    let mut errors = 0;
    for (lr, ld) in r[1..].iter().zip(&d[1..]) {
        let (fr, fd): (Vec<&str>, Vec<&str>) = (lr.split(',').collect(), ld.split(',').collect());
        assert_eq!(fr[..first_stat], fd[..first_stat], "parameters");
        if fr[first_stat].is_empty() {
            errors += 1;
            assert!(fd[first_stat].is_empty() && !fd.last().unwrap().is_empty(), "both error rows:\n{lr}\n{ld}");
            continue;
        }
        assert!(ld.ends_with(','), "no error on the Dask side: {ld}");
        for c in first_stat..first_stat + nstat {
            let (a, b): (f64, f64) = (fr[c].parse().unwrap(), fd[c].parse().unwrap());
            assert!((a - b).abs() <= 1e-9 * a.abs().max(1.0), "{}: {a} vs {b}", header[c]);
            assert_eq!(format!("{b:?}"), fd[c], "Rust's number format");
        }
    }
    assert_eq!(errors, 6, "body.mass = -1 is refused in 6 runs");
}

/// `--histories`: the same files (12 of 18 runs; the 6 failed ones write none), the same
/// header and sample times, the values within 1e-9, each written as Rust writes it.
fn assert_same_histories(rust: &Path, dask: &Path) {
    let names = |d: &Path| {
        let mut v: Vec<String> =
            std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        v.sort();
        v
    };
    let files = names(rust);
    assert_eq!(files.len(), 12, "{files:?}");
    assert_eq!(files, names(dask));
    for f in &files {
        let (r, d) = (std::fs::read_to_string(rust.join(f)).unwrap(), std::fs::read_to_string(dask.join(f)).unwrap());
        let (r, d): (Vec<&str>, Vec<&str>) = (r.lines().collect(), d.lines().collect());
        assert_eq!(r[0], "time,tyre.frontRight.Fz,body.z");
        assert_eq!((r[0], r.len()), (d[0], d.len()), "{f}");
        assert_eq!(r.len(), 502, "{f}: 0 … 1 s at 2 ms and the header");
        for (lr, ld) in r[1..].iter().zip(&d[1..]) {
            for (a, b) in lr.split(',').zip(ld.split(',')) {
                let (x, y): (f64, f64) = (a.parse().unwrap(), b.parse().unwrap());
                assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{f}: {lr} vs {ld}");
                assert_eq!(format!("{y:?}"), b, "Rust's number format");
            }
        }
    }
}

#[test]
fn local_cluster_equals_wheelroad_sweep() {
    let Some(py) = dask_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let spec = spec(dir.path(), &common::fmu_path("Tatra815"), 1.0);
    let (rust_h, dask_h) = (dir.path().join("rust-h"), dir.path().join("dask-h"));
    let rust = wheelroad_sweep(&spec, &["--histories".as_ref(), rust_h.as_os_str()]);
    let out = dir.path().join("dask.csv");
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let o = Command::new(&py)
        .env("PYTHONPATH", repo().join("python"))
        .env("TMPDIR", &tmp)
        .args(["-m", "wheelroad_dask"])
        .arg(&spec)
        .args(["--scheduler", "local", "--workers", "2", "--out"])
        .arg(&out)
        .arg("--histories")
        .arg(&dask_h)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_same_table(&rust, &std::fs::read_to_string(&out).unwrap());
    assert_same_histories(&rust_h, &dask_h);
    // The workers unpacked the FMU into their own scratch folders, removed when they closed.
    let left = unpacked_left(&tmp);
    assert!(left.is_empty(), "unpacked FMUs left behind: {left:?}");
}

/// The folders named wheelroad-dask-* anywhere under `dir`.
fn unpacked_left(dir: &Path) -> Vec<PathBuf> {
    let mut left = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if e.file_name().to_string_lossy().starts_with("wheelroad-dask-") {
            left.push(p);
        } else if p.is_dir() {
            left.extend(unpacked_left(&p));
        }
    }
    left
}

#[test]
fn a_killed_worker_loses_no_run() {
    let Some(py) = dask_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let spec = spec(dir.path(), &common::fmu_path("Tatra815"), 2.0);
    let rust = wheelroad_sweep(&spec, &[]);
    let out = dir.path().join("dask.csv");
    let o = Command::new(&py).arg(repo().join("tests/python/dask_kill.py")).arg(&spec).arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let info: serde_json::Value =
        serde_json::from_str(text.lines().rev().find(|l| l.starts_with('{')).unwrap_or("{}")).unwrap();
    let killed = info["killed"].as_i64().expect("a worker was killed");
    assert_eq!(info["runs"], 18);
    let after: Vec<i64> = info["workers_after"].as_array().unwrap().iter().filter_map(|v| v.as_i64()).collect();
    assert!(!after.contains(&killed), "the killed worker {killed} is gone (the nanny restarted it): {after:?}");
    assert_same_table(&rust, &std::fs::read_to_string(&out).unwrap());
}

#[test]
fn study_specs_are_refused() {
    let Some(py) = dask_python() else { return };
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("study.json");
    std::fs::write(&p, r#"{"study": "pavement-load", "grid": {"class": ["C"]}, "outputs": ["frontLeft.Fz"]}"#).unwrap();
    let o = Command::new(&py)
        .env("PYTHONPATH", repo().join("python"))
        .args(["-m", "wheelroad_dask"])
        .arg(&p)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("$.study") && e.contains("`wheelroad sweep`-only"), "{e}");
    assert!(e.contains("(pavement-load, obstacle, braking)"), "{e}");
    std::fs::write(&p, r#"{"fmu": "x.fmu", "grid": {}, "outputs": ["a"]}"#).unwrap();
    let o = Command::new(&py)
        .env("PYTHONPATH", repo().join("python"))
        .args(["-m", "wheelroad_dask"])
        .arg(&p)
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("$.grid: an empty grid"));
}
