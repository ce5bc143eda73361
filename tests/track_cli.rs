//! `wheelroad track plan` through the built executable: the summary of c1, the sampled CSV (its
//! length, its curvature against the plan's, the lane edges 3.75 m apart), the PNGs, a plan CSV of
//! one's own, and errors naming the line or the value. `wheelroad track` (the run) and its system:
//! `wheelroad fmu` writes `track_c1.ssp`, `wheelroad cosim` on it equals `wheelroad track` within
//! 1e-9, fmpy's `simulate_ssp` runs it; `--compare`'s six cases and JSON keys; bad input named.

mod common;

use common::{fmpy, library, python, read_csv, wheelroad};

#[test]
fn plan_of_c1_writes_the_csv_the_pngs_and_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c1");
    let (ok, stdout, err) = wheelroad(&["track", "plan", "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(stdout.contains("track c1: 2500.0 m") && stdout.contains("min radius 50.0 m"), "{stdout}");
    assert_eq!(stdout.matches("R_min").count(), 4, "{stdout}");
    for png in ["plan_view.png", "curvature.png"] {
        let b = std::fs::read(out.join(png)).unwrap();
        assert!(b.len() > 10_000 && b.starts_with(b"\x89PNG"), "{png}");
    }
    let text = std::fs::read_to_string(out.join("plan.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 2501);
    assert_eq!(rows.last().unwrap()[0], 2500.0);
    let plan = wheelroad::road::track::c1();
    for r in rows.iter().step_by(97) {
        let p = plan.at(r[0]);
        assert!((r[1] - p.x).abs() < 1e-9 && (r[4] - p.kappa).abs() < 1e-12);
        assert!(((r[6] - r[8]).hypot(r[7] - r[9]) - 3.75).abs() < 1e-9);
    }
}

#[test]
fn a_plan_file_of_ones_own_and_its_errors() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("loop.csv");
    let head = wheelroad::road::track::HEADER;
    std::fs::write(
        &good,
        format!(
            "# a short test road\nlane_width_m,3.5\nspeed_limit_kmh,50\n{head}\n0,straight,100,,,,0,0\n100,clothoid,30,right,,80,0,-4\n130,arc,60,right,80,80,-4,-4\n190,clothoid,30,right,80,,-4,0\n220,straight,80,,,,0,0\n"
        ),
    )
    .unwrap();
    let (ok, stdout, err) = wheelroad(&[
        "track",
        "plan",
        "--track",
        good.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("300.0 m") && stdout.contains("right R_min   80.0 m") && stdout.contains("limit 50 km/h"),
        "{stdout}"
    );
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        format!("{head}\n0,straight,100,,,,0,0\n100,clothoid,30,right,,80,0,-4\n130,arc,60,right,70,,-4,-4\n"),
    )
    .unwrap();
    let (ok, _, err) =
        wheelroad(&["track", "plan", "--track", bad.to_str().unwrap(), "--out", dir.path().to_str().unwrap()]);
    assert!(!ok && err.contains("bad.csv: line 3") && err.contains("70 m right"), "{err}");
    let (ok, _, err) = wheelroad(&["track", "plan", "--track", "c2", "--out", dir.path().to_str().unwrap()]);
    assert!(!ok && err.contains("\"c2\""), "{err}");
    let (ok, _, err) = wheelroad(&["track", "plan", "--ds", "0", "--out", dir.path().to_str().unwrap()]);
    assert!(!ok && err.contains("--ds = 0 m"), "{err}");
}

/// The JSON keys of a run: the figures and every setting.
const KEYS: [&str; 29] = [
    "distance_m",
    "time_s",
    "speed_max_kmh",
    "speed_mean_kmh",
    "lateral_offset_max_m",
    "left_lane",
    "ay_max_ms2",
    "ax_min_ms2",
    "ax_max_ms2",
    "yaw_rate_max_rads",
    "roll_rate_max_rads",
    "vy_max_ms",
    "vz_std_ms",
    "kappa_abs_max",
    "alpha_abs_max_rad",
    "re_std_m",
    "fz_std_N",
    "track",
    "surface",
    "unevenness",
    "path_const_m",
    "class",
    "mu_scale",
    "seed",
    "driver_ay_max_ms2",
    "preview_time_s",
    "stop_s",
    "step_s",
    "gear",
];

/// `wheelroad fmu` writes track_c1.ssp; `wheelroad cosim` on it (10 s, the system's step) gives the
/// time histories of `wheelroad track --stop 10` within 1e-9 (every column of track.csv); fmpy's simulate_ssp runs
/// the system (its defaults: fmpy applies no parameter bindings) to 1 s with finite values.
#[test]
fn cosim_of_track_c1_equals_wheelroad_track_and_fmpy_runs_it() {
    let dir = tempfile::tempdir().unwrap();
    let fmus = dir.path().join("fmu");
    let lib = library();
    let (ok, stdout, err) = wheelroad(&["fmu", "--out", fmus.to_str().unwrap(), "--lib", lib.to_str().unwrap()]);
    assert!(ok, "{err}");
    let ssp = fmus.join("track_c1.ssp");
    assert!(ssp.is_file() && stdout.contains("track_c1.ssp"), "{stdout}");
    let cos = dir.path().join("cosim.csv");
    let (ok, _, err) = wheelroad(&[
        "cosim",
        ssp.to_str().unwrap(),
        "--step",
        "0.01",
        "--stop",
        "10",
        "--output",
        cos.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let out = dir.path().join("run");
    let (ok, stdout, err) = wheelroad(&["track", "--stop", "10", "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(stdout.contains("distance") && stdout.contains("km/h"), "{stdout}");
    let (hc, rc) = read_csv(&cos);
    let (ht, rt) = read_csv(&out.join("track.csv"));
    assert_eq!(rc.len(), 1001, "cosim rows");
    assert_eq!(rt.len(), rc.len(), "track rows");
    // track.csv's header carries the units: "Car.chassis.x [m]".
    let names: Vec<String> = ht.iter().map(|h| h.split(" [").next().unwrap().to_string()).collect();
    assert_eq!(names[0], "time");
    let mut compared = 0;
    for (j, n) in names.iter().enumerate() {
        let k = hc.iter().position(|c| c == n).unwrap_or_else(|| panic!("cosim has no column {n}: {hc:?}"));
        let scale = rc.iter().fold(1.0_f64, |a, r| a.max(r[k].abs()));
        for (a, b) in rc.iter().zip(&rt) {
            assert!((a[k] - b[j]).abs() <= 1e-9 * scale, "{n} at t = {}: cosim {} vs track {}", a[0], a[k], b[j]);
        }
        compared += 1;
    }
    // The master also records the driver's and the car's 7 connected inputs (the other side's outputs).
    assert_eq!((compared, hc.len()), (names.len(), names.len() + 7), "cosim columns {hc:?}");
    // The car moved: 10 s from rest at the plan's 2 m/s².
    let s = names.iter().position(|n| n == "Car.road.s").unwrap();
    assert!(rt.last().unwrap()[s] > 60.0, "s(10 s) = {}", rt.last().unwrap()[s]);
    let Some(py) = python() else { return };
    let fo = dir.path().join("fmpy.csv");
    fmpy(&py, &["ssp", ssp.to_str().unwrap(), "1", "0.01", fo.to_str().unwrap()]);
    let (h, rows) = read_csv(&fo);
    assert!(rows.len() >= 100, "fmpy rows: {}", rows.len());
    assert!(h.iter().any(|c| c.contains("driver.steeringWheelAngle")), "{h:?}");
    assert!(rows.iter().all(|r| r.iter().all(|v| v.is_finite())), "fmpy: a value is not finite");
}

#[test]
fn compare_runs_the_six_cases_with_every_key_and_overlaid_charts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cmp");
    let (ok, stdout, err) = wheelroad(&["track", "--compare", "--stop", "3", "--json", "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let cases = v["cases"].as_array().unwrap();
    let names: Vec<&str> = cases.iter().map(|c| c["case"].as_str().unwrap()).collect();
    assert_eq!(names, ["ideal 1", "ideal 2", "mu_s 0.8", "mu_s 0.8, 5 %", "mu_s 0.8, 10 %", "mu_s 0.8, 20 %"]);
    for c in cases {
        let mut keys: Vec<&str> = c.as_object().unwrap().keys().map(|k| k.as_str()).filter(|k| *k != "case").collect();
        keys.sort();
        let mut want = KEYS.to_vec();
        want.sort();
        assert_eq!(keys, want);
        assert!(c["time_s"].as_f64().unwrap() == 3.0 && c["distance_m"].as_f64().unwrap() > 2.0, "{c}");
    }
    assert_eq!(cases[1]["unevenness"], 0.001);
    assert_eq!(cases[5]["unevenness"], 0.2);
    assert_eq!(cases[5]["path_const_m"], 0.03);
    assert_eq!(cases[2]["mu_scale"], 0.8);
    for png in ["compare_speed.png", "compare_wheel_forces.png", "compare_slip.png"] {
        let b = std::fs::read(out.join(png)).unwrap();
        assert!(b.len() > 10_000 && b.starts_with(b"\x89PNG"), "{png}");
    }
    assert!(out.join("track_mu_s_0_8__20__.csv").is_file());
}

#[test]
fn bad_input_is_refused_by_name() {
    for (args, want) in [
        (&["track", "--ay-max", "0"][..], "--ay-max 0"),
        (&["track", "--ay-max", "-2"][..], "--ay-max -2"),
        (&["track", "--preview", "0"][..], "--preview 0"),
        (&["track", "--preview", "-0.4"][..], "--preview -0.4"),
        (&["track", "--track", "c7"][..], "c7"),
        (&["track", "--surface", "gravel"][..], "gravel"),
        (&["track", "--mu-scale", "0"][..], "--mu-scale 0"),
        (&["track", "--class", "Q", "--surface", "iso"][..], "--class 'Q' is not an ISO 8608 road class"),
        (&["track", "--surface", "uneven", "--unevenness", "1.5"][..], "--unevenness 1.5 must be a share in [0, 1]"),
        (&["track", "--surface", "uneven", "--path-const", "0.5"][..], "--path-const 0.5 m must be in [0, 0.2] m"),
        (&["track", "--compare", "--ay-max", "0"][..], "--ay-max 0"),
    ] {
        let (ok, _, err) = wheelroad(args);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    }
}
