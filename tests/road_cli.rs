//! `wheelroad road generate | stats` and `wheelroad pavement-load` through
//! the built executable: round trips, the CSV shape, the documented JSON,
//! the bilateral scaling law, lift-off order, and clear errors.

mod common;

use common::wheelroad;

use std::path::Path;

fn ok_json(args: &[&str]) -> serde_json::Value {
    let (ok, out, err) = wheelroad(args);
    assert!(ok, "wheelroad {args:?} failed: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("not JSON ({e}): {out}"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn generate_then_stats_recovers_the_class() {
    let dir = tempfile::tempdir().unwrap();
    for (class, seed) in [("A", "1"), ("C", "7"), ("E", "3"), ("H", "11")] {
        let csv = dir.path().join(format!("{class}.csv"));
        let (ok, out, err) = wheelroad(&[
            "road",
            "generate",
            "--class",
            class,
            "--length",
            "102.4",
            "--dx",
            "0.01",
            "--seed",
            seed,
            "--out",
            s(&csv),
        ]);
        assert!(ok, "{err}");
        assert!(out.contains("m²/(rad/m)") && out.contains("1 rad/m"), "the convention is stated: {out}");
        let v = ok_json(&["road", "stats", s(&csv), "--json"]);
        for t in ["left", "right"] {
            assert_eq!(v[t]["psd_fit"]["class"], class, "{t}: {}", v[t]);
            let w = v[t]["psd_fit"]["waviness"].as_f64().unwrap();
            assert!((w - 2.0).abs() < 1e-6, "{w}");
        }
        // Welch (for measured roads) recovers it too, less exactly.
        let v = ok_json(&["road", "stats", s(&csv), "--json", "--psd", "welch"]);
        for t in ["left", "right"] {
            assert_eq!(v[t]["psd_fit"]["class"], class, "welch {t}: {}", v[t]);
            let w = v[t]["psd_fit"]["waviness"].as_f64().unwrap();
            assert!((w - 2.0).abs() < 0.2, "welch {w}");
        }
    }
}

#[test]
fn gd0_and_s0_inputs_and_one_track_csv_shape() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("one.csv");
    let (ok, _, err) = wheelroad(&[
        "road",
        "generate",
        "--gd0",
        "256e-6",
        "--length",
        "50",
        "--dx",
        "0.05",
        "--seed",
        "2",
        "--tracks",
        "1",
        "--out",
        s(&csv),
    ]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("x,z"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 1000);
    assert!(rows[0].starts_with("0,"), "{}", rows[0]);
    assert!(rows[1].starts_with("0.05,"), "{}", rows[1]);
    let v = ok_json(&["road", "stats", s(&csv), "--json"]);
    // Gd(n0) = 256e-6 m³ is ISO's class C value: S(Ω0) = 16.08e-6 m²/(rad/m).
    assert_eq!(v["z"]["psd_fit"]["class"], "C", "{v}");
    let s0 = v["z"]["psd_fit"]["s0"].as_f64().unwrap();
    assert!(
        (s0 / (256e-6 * 0.2 * std::f64::consts::PI * 0.2 * std::f64::consts::PI / std::f64::consts::TAU) - 1.0).abs()
            < 1e-6,
        "{s0}"
    );
    assert!(v.get("cross_correlation_zero_lag").is_none(), "one track: no cross-correlation");

    let csv2 = dir.path().join("two.csv");
    let (ok, _, err) = wheelroad(&[
        "road",
        "generate",
        "--s0",
        "4e-6",
        "--length",
        "20",
        "--dx",
        "0.1",
        "--seed",
        "5",
        "--out",
        s(&csv2),
    ]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&csv2).unwrap();
    assert_eq!(text.lines().next(), Some("x,z_left,z_right"));
    assert_eq!(text.lines().count(), 201);
    assert!(text.lines().skip(1).all(|l| l.split(',').count() == 3));
}

#[test]
fn stats_json_has_every_documented_key_and_correlation_one() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r1.csv");
    let (ok, _, err) = wheelroad(&[
        "road",
        "generate",
        "--class",
        "D",
        "--length",
        "40.96",
        "--dx",
        "0.01",
        "--seed",
        "9",
        "--correlation",
        "1",
        "--out",
        s(&csv),
    ]);
    assert!(ok, "{err}");
    let v = ok_json(&["road", "stats", s(&csv), "--json"]);
    let keys = ["mean", "ra", "rq", "variance", "rms", "skewness", "kurtosis", "min", "max", "total_height", "psd_fit"];
    for t in ["left", "right"] {
        let o = v[t].as_object().unwrap_or_else(|| panic!("no {t}: {v}"));
        for k in keys {
            assert!(o.contains_key(k), "{t}.{k} missing: {v}");
        }
        for k in ["s0", "waviness", "class"] {
            assert!(o["psd_fit"].get(k).is_some(), "{t}.psd_fit.{k} missing");
        }
        let var = o["variance"].as_f64().unwrap();
        let rq = o["rq"].as_f64().unwrap();
        assert!((rq * rq - var).abs() < 1e-12 * var);
    }
    assert_eq!(v["cross_correlation_zero_lag"].as_f64().unwrap(), 1.0);
    assert!((v["cross_correlation_max"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    let (ok, _, err) = wheelroad(&["road", "stats", s(&csv), "--psd", "bartlett"]);
    assert!(!ok && err.contains("give periodogram or welch"), "{err}");
    // The plain table names units.
    let (ok, out, _) = wheelroad(&["road", "stats", s(&csv)]);
    assert!(
        ok && out.contains("[m²/(rad/m)]") && out.contains("kurtosis") && out.contains("zero lag 1.000000"),
        "{out}"
    );
}

#[test]
fn bad_inputs_fail_with_clear_messages() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.csv");
    let o = s(&out);
    let base = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = ["road", "generate"].iter().map(|s| s.to_string()).collect();
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            base(&["--class", "Z", "--length", "10", "--dx", "0.1", "--seed", "1", "--out", o]),
            "not an ISO 8608 road class",
        ),
        (
            base(&["--class", "B", "--length", "-10", "--dx", "0.1", "--seed", "1", "--out", o]),
            "--length -10 m must be positive",
        ),
        (
            base(&["--class", "B", "--length", "10", "--dx", "10", "--seed", "1", "--out", o]),
            "must be smaller than --length",
        ),
        (
            base(&["--class", "B", "--length", "10", "--dx", "0.1", "--seed", "1", "--correlation", "1.5", "--out", o]),
            "--correlation 1.5 must be in [-1, 1]",
        ),
        (
            base(&["--class", "B", "--length", "10", "--dx", "0.1", "--seed", "1", "--out", "/nonexistent-dir/x.csv"]),
            "cannot write /nonexistent-dir/x.csv",
        ),
        (base(&["--length", "10", "--dx", "0.1", "--seed", "1", "--out", o]), "--class"),
        (
            base(&["--class", "B", "--s0", "1e-6", "--length", "10", "--dx", "0.1", "--seed", "1", "--out", o]),
            "cannot be used with",
        ),
        (vec!["road".into(), "stats".into(), dir.path().join("missing.csv").to_str().unwrap().into()], "cannot read"),
        (vec!["pavement-load".into(), "--classes".into(), "A-Z".into()], "not an ISO 8608 road class"),
        (vec!["pavement-load".into(), "--speed".into(), "-3".into()], "--speed -3 km/h is out of range"),
        (
            vec!["pavement-load".into(), "--integrator".into(), "euler".into()],
            "--integrator euler: give rk4 or newmark",
        ),
        (
            vec![
                "road".into(),
                "generate".into(),
                "--class".into(),
                "B".into(),
                "--length".into(),
                "10".into(),
                "--dx".into(),
                "0.1".into(),
                "--seed".into(),
                "1".into(),
                "--tracks".into(),
                "3".into(),
                "--out".into(),
                o.into(),
            ],
            "--tracks 3 must be 1 or 2",
        ),
    ];
    for (args, msg) in cases {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let (ok, _, err) = wheelroad(&a);
        assert!(!ok, "{a:?} must fail");
        assert!(err.contains(msg), "{a:?}: expected '{msg}' in: {err}");
    }
    assert!(!out.exists(), "no file written on bad input");
    // A file with bad content names its line.
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "x,z\n0,0\n0.1,abc\n").unwrap();
    let (ok, _, err) = wheelroad(&["road", "stats", s(&bad)]);
    assert!(!ok && err.contains("line 3"), "{err}");
}

fn tyres(class: &serde_json::Value) -> &Vec<serde_json::Value> {
    class["tyres"].as_array().unwrap()
}

#[test]
fn pavement_load_bilateral_ranges_double_per_class() {
    let v = ok_json(&["pavement-load", "--classes", "A-E", "--seed", "4", "--bilateral", "--json"]);
    let classes = v["classes"].as_array().unwrap();
    assert_eq!(classes.len(), 5);
    for w in classes.windows(2) {
        for (a, b) in tyres(&w[0]).iter().zip(tyres(&w[1])) {
            let (ra, rb) = (a["range_kN"].as_f64().unwrap(), b["range_kN"].as_f64().unwrap());
            assert!((rb / ra - 2.0).abs() < 1e-6, "{} {}→{}: {ra} → {rb}", a["name"], w[0]["class"], w[1]["class"]);
            assert_eq!(b["lift_off_share"].as_f64().unwrap(), 0.0);
        }
        for t in ["left", "right"] {
            let (a, b) = (w[0]["track_range_mm"][t].as_f64().unwrap(), w[1]["track_range_mm"][t].as_f64().unwrap());
            assert!((b / a - 2.0).abs() < 1e-9);
        }
    }
}

#[test]
fn pavement_load_unilateral_json_forces_and_lift_off_order() {
    let v = ok_json(&["pavement-load", "--classes", "A-E", "--json"]);
    let classes = v["classes"].as_array().unwrap();
    let names = ["frontRight", "frontLeft", "rearRight1", "rearRight2", "rearLeft1", "rearLeft2"];
    let keys = [
        "name",
        "static_kN",
        "min_kN",
        "max_kN",
        "range_kN",
        "rms_dyn_kN",
        "p95_kN",
        "dlc",
        "road_stress_factor",
        "lift_off_share",
    ];
    let mut first_lift = [usize::MAX; 6];
    for (ci, c) in classes.iter().enumerate() {
        assert_eq!(c["class"], ["A", "B", "C", "D", "E"][ci]);
        assert!((c["s0"].as_f64().unwrap() / (1e-6 * 4f64.powi(ci as i32)) - 1.0).abs() < 1e-12);
        for t in ["left", "right"] {
            assert!(c["track_range_mm"][t].as_f64().unwrap() > 0.0);
        }
        let ts = tyres(c);
        assert_eq!(ts.len(), 6);
        for (j, t) in ts.iter().enumerate() {
            assert_eq!(t["name"], names[j]);
            for k in keys {
                assert!(t.get(k).is_some(), "{k} missing in {t}");
            }
            let min = t["min_kN"].as_f64().unwrap();
            assert!(min >= 0.0, "unilateral: never negative: {t}");
            let share = t["lift_off_share"].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&share));
            if share > 0.0 && first_lift[j] == usize::MAX {
                first_lift[j] = ci;
            }
            assert!(t["max_kN"].as_f64().unwrap() >= t["p95_kN"].as_f64().unwrap());
        }
    }
    let front = first_lift[0].min(first_lift[1]);
    let rear = first_lift[2..].iter().copied().min().unwrap();
    assert!(rear < usize::MAX, "some class lifts a rear tyre: {first_lift:?}");
    assert!(rear < front, "a rear tyre lifts off at a lower class than the front ones: {first_lift:?}");
}

#[test]
fn pavement_load_writes_histories() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, out, err) = wheelroad(&["pavement-load", "--classes", "C", "--out", s(dir.path())]);
    assert!(ok, "{err}");
    assert!(out.contains("frontRight") && out.contains("model code"), "{out}");
    let text = std::fs::read_to_string(dir.path().join("pavement_C.csv")).unwrap();
    let head: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(head.len(), 14);
    assert_eq!(head[0], "time");
    assert_eq!(head[2], "frontRight.Fz");
    assert_eq!(head[8], "frontRight.liftOff");
    assert_eq!(text.lines().count(), 10_241);
    assert!(dir.path().join("pavement_C.png").exists());
}

/// Front left dynamic RMS load [kN] of class C over the same 102.4 m road at spacing `dx`.
fn front_rms(dx: &str, samples: &str, contact: &str) -> f64 {
    let v = ok_json(&[
        "pavement-load",
        "--classes",
        "C",
        "--dx",
        dx,
        "--samples",
        samples,
        "--contact-length",
        contact,
        "--json",
    ]);
    tyres(&v["classes"][0]).iter().find(|t| t["name"] == "frontLeft").unwrap()["rms_dyn_kN"].as_f64().unwrap()
}

#[test]
fn pavement_load_contact_filter_converges_as_dx_shrinks() {
    // The same seed and length: refining dx keeps every harmonic and adds
    // shorter ones. Point contact: the damper sees v·dz/dx, which grows with
    // the added harmonics (docs/roads.md, "Band limits and contact-length filter"); a 0.2 m contact patch filters them.
    let (p1, p4) = (front_rms("0.01", "10240", "0"), front_rms("0.0025", "40960", "0"));
    let (f1, f4) = (front_rms("0.01", "10240", "0.2"), front_rms("0.0025", "40960", "0.2"));
    println!("front left RMS dyn [kN]: point contact {p1} -> {p4}, 0.2 m contact {f1} -> {f4}");
    assert!((p4 - p1) / p1 > 0.05, "point contact does not converge: {p1} -> {p4}");
    assert!(((f4 - f1) / f1).abs() < 0.02, "the filtered run converges: {f1} -> {f4}");
    assert!(f1 < p1);
    let (ok, _, err) = wheelroad(&["pavement-load", "--classes", "A", "--contact-length", "-1"]);
    assert!(!ok && err.contains("contact length -1"), "{err}");
}

/// The same for measured sections (`--profiles`, `road.file.contactLength`): the road of the
/// test above written by `road generate` at 1 cm and at 2.5 mm, each file one section. The
/// filter is the exact moving average of the file's piecewise-linear profile.
#[test]
fn measured_sections_converge_through_the_contact_length_filter() {
    let dir = tempfile::tempdir().unwrap();
    let front = |dx: &str, contact: &str| -> f64 {
        let folder = dir.path().join(dx);
        if !folder.exists() {
            std::fs::create_dir(&folder).unwrap();
            let csv = folder.join("c.csv");
            let args = ["road", "generate", "--class", "C", "--length", "102.4", "--dx", dx, "--seed", "1"];
            let (ok, _, err) = wheelroad(&[&args[..], &["--out", s(&csv)]].concat());
            assert!(ok, "{err}");
        }
        let v = ok_json(&["pavement-load", "--profiles", s(&folder), "--contact-length", contact, "--json"]);
        let t = tyres(&v["classes"][0]).iter().find(|t| t["name"] == "frontLeft").unwrap().clone();
        t["rms_dyn_kN"]["mean"].as_f64().unwrap()
    };
    let (p1, p4) = (front("0.01", "0"), front("0.0025", "0"));
    let (f1, f4) = (front("0.01", "0.2"), front("0.0025", "0.2"));
    println!("measured sections, front left RMS dyn [kN]: point contact {p1} -> {p4}, 0.2 m contact {f1} -> {f4}");
    assert!((p4 - p1) / p1 > 0.05, "point contact does not converge: {p1} -> {p4}");
    assert!(((f4 - f1) / f1).abs() < 0.02, "the filtered run converges: {f1} -> {f4}");
    assert!(f1 < p1);
}

#[test]
fn generate_with_wave_number_dependent_coherence() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("coh.csv");
    let base =
        ["road", "generate", "--class", "C", "--length", "40.96", "--dx", "0.01", "--seed", "2", "--out", s(&csv)];
    // Ω_c = 1000 rad/m: every harmonic of this grid (Ω ≤ 314 rad/m) has γ > 0.73.
    let mut args = base.to_vec();
    args.extend(["--coherence-wavenumber", "1000"]);
    let (ok, _, err) = wheelroad(&args);
    assert!(ok, "{err}");
    let v = ok_json(&["road", "stats", s(&csv), "--json"]);
    let r = v["cross_correlation_zero_lag"].as_f64().unwrap();
    assert!(r > 0.99, "long waves dominate and are nearly identical: {r}");
    let mut bad = base.to_vec();
    bad.extend(["--coherence-wavenumber", "1", "--tracks", "1"]);
    let (ok, _, err) = wheelroad(&bad);
    assert!(!ok && err.contains("--coherence-wavenumber"), "{err}");
}

/// `road generate --uneven`: the stochastic-uneven road on the grid: the
/// share of samples off the flat base is i, no defect deeper or higher than
/// path_const, the same seed gives the same file, correlation 1 equal tracks.
#[test]
fn generate_stochastic_uneven() {
    let dir = tempfile::tempdir().unwrap();
    let read = |p: &Path| -> Vec<Vec<f64>> {
        let text = std::fs::read_to_string(p).unwrap();
        text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect()
    };
    let gen = |name: &str, extra: &[&str]| {
        let csv = dir.path().join(name);
        let mut args = vec!["road", "generate", "--uneven", "0.2", "--length", "2000", "--dx", "0.01", "--seed", "4"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--out", s(&csv)]);
        let (ok, out, err) = wheelroad(&args);
        assert!(ok, "{err}");
        assert!(out.contains("unevenness i = 0.2") && out.contains("path_const = 0.03 m"), "{out}");
        read(&csv)
    };
    let a = gen("a.csv", &[]);
    assert_eq!(a.len(), 200_001);
    for col in [1, 2] {
        let off = a.iter().filter(|r| r[col] != 0.0).count() as f64 / a.len() as f64;
        assert!((off - 0.2).abs() < 0.02, "track {col}: share {off}");
        let deepest = a.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
        assert!(deepest <= 0.03 && deepest > 0.025, "{deepest}");
    }
    assert!(a.iter().any(|r| r[1] != r[2]), "independent tracks differ");
    assert_eq!(gen("b.csv", &[]), a, "same seed, same road");
    let c = gen("c.csv", &["--correlation", "1"]);
    assert!(c.iter().all(|r| r[1] == r[2]), "correlation 1: equal tracks");
    let d = gen("d.csv", &["--class", "C"]);
    assert!(d.iter().filter(|r| r[1] != 0.0).count() > 190_000, "an ISO base under the defects");
    for (bad, what) in [(["--uneven", "1.5"], "must be a share"), (["--path-const", "-1"], "--path-const -1 m")] {
        let csv = dir.path().join("x.csv");
        let mut args = vec!["road", "generate", "--length", "100", "--dx", "0.01", "--seed", "1"];
        if bad[0] != "--uneven" {
            args.extend_from_slice(&["--uneven", "0.2"]);
        }
        args.extend_from_slice(&bad);
        args.extend_from_slice(&["--out", s(&csv)]);
        let (ok, _, err) = wheelroad(&args);
        assert!(!ok && err.contains(what), "{err}");
    }
}

/// `--integrator newmark`: Newmark's method gives the class table of RK4 within 0.5 % in DLC
/// and 3 % in the largest load on a short profile (N = 2048; a single extreme, where the two
/// methods see the raw profile's kinks at different points: 1.9 % for class E's leading rear
/// tyres), and it is a different
/// computation (not the same numbers); `--solver-step` reaches the model.
#[test]
fn pavement_load_with_newmark_agrees_with_rk4() {
    let run = |method: &str, step: &str| {
        ok_json(&[
            "pavement-load",
            "--classes",
            "C,E",
            "--samples",
            "2048",
            "--integrator",
            method,
            "--solver-step",
            step,
            "--json",
        ])
    };
    let (rk4, nm) = (run("rk4", "5e-4"), run("newmark", "5e-4"));
    let mut differs = false;
    for (cr, cn) in rk4["classes"].as_array().unwrap().iter().zip(nm["classes"].as_array().unwrap()) {
        for (tr, tn) in tyres(cr).iter().zip(tyres(cn)) {
            for (k, tol) in [("dlc", 5e-3), ("max_kN", 3e-2)] {
                let (a, b) = (tr[k].as_f64().unwrap(), tn[k].as_f64().unwrap());
                assert!((a - b).abs() <= tol * a, "class {} {} {k}: RK4 {a}, Newmark {b}", cr["class"], tr["name"]);
                differs |= a != b;
            }
        }
    }
    assert!(differs, "Newmark must not be RK4 under another name");
    let fine = run("newmark", "2.5e-4");
    assert_ne!(fine["classes"][0]["tyres"][3]["dlc"], nm["classes"][0]["tyres"][3]["dlc"], "--solver-step is used");
}
