//! `wheelroad braking` (Mis2 with the Magic Formula tyre) through the built executable and the
//! library study: the locked-wheel stop against v²/(2 g μ_slide), the μ_s scaling of the sliding
//! force, ABS against the locked wheel, standstill, unevenness with ABS and with a locked wheel,
//! the JSON keys, the grid check and clear errors.

mod common;

use common::wheelroad;

use wheelroad::model::Model;
use wheelroad::study::braking::{self, Config, RoadKind};
use wheelroad::tyre::transient::{self, Contact, WheelInput};
use wheelroad::vehicle::mis2::Mis2;

fn json(args: &[&str]) -> serde_json::Value {
    let (ok, out, err) = wheelroad(args);
    assert!(ok, "wheelroad {args:?} failed: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("not JSON ({e}): {out}"))
}

fn f(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} missing in {v}"))
}

const G: f64 = 9.80665;

#[test]
fn locked_wheel_stop_matches_the_sliding_grip_and_abs_is_shorter() {
    let v = json(&["braking", "--json"]);
    for k in [
        "stopping_distance_m",
        "stopping_time_s",
        "mean_decel_ms2",
        "grip_mean",
        "grip_max",
        "kappa_min",
        "wheel_locked",
        "re_min_m",
        "re_max_m",
        "re_std_m",
        "fz_static_N",
        "fz_min_N",
        "fz_max_N",
        "fz_std_N",
        "lift_off_share",
        "speed_kmh",
        "surface",
        "unevenness",
        "path_const_m",
        "class",
        "seed",
        "mu_scale",
        "friction",
        "brake_torque_Nm",
        "abs",
    ] {
        assert!(v.get(k).is_some(), "JSON key {k} missing: {v}");
    }
    assert_eq!(v["wheel_locked"], true);
    // μ_slide = |F_x(κ = −1)|/F_z of the tyre at the static load (the library's tyre, as `tyre eval`).
    let r1 = braking::run(&Config::default()).unwrap();
    let slide1 = r1.slide_peak.0;
    let vms = 100.0 / 3.6;
    let want = vms * vms / (2.0 * G * slide1);
    let got = f(&v, "stopping_distance_m");
    assert!((got / want - 1.0).abs() < 0.05, "locked stop {got} m vs v²/(2gμ_slide) = {want} m (μ_slide {slide1})");
    assert!((got - r1.summary.stopping_distance_m).abs() < 1e-9, "CLI and library agree");
    // μ_s = 0.8 lengthens the stop by μ_slide(1)/μ_slide(0.8), not by 1/0.8.
    let v8 = json(&["braking", "--json", "--mu-scale", "0.8"]);
    let r8 = braking::run(&Config { mu_scale: 0.8, ..Config::default() }).unwrap();
    let ratio = f(&v8, "stopping_distance_m") / got;
    let want_ratio = slide1 / r8.slide_peak.0;
    assert!((ratio / want_ratio - 1.0).abs() < 0.03, "distance ratio {ratio} vs μ_slide ratio {want_ratio}");
    assert!((want_ratio - 1.25).abs() > 0.02, "the sliding force does not scale like the peak: {want_ratio}");
    // ABS at the peak slip stops shorter (peak > sliding for this tyre).
    assert!(r1.slide_peak.1 > slide1);
    let va = json(&["braking", "--json", "--abs"]);
    assert!(f(&va, "stopping_distance_m") < 0.9 * got, "ABS {} m vs locked {got} m", f(&va, "stopping_distance_m"));
    assert_eq!(va["wheel_locked"], false);
    assert!(f(&va, "grip_mean") > f(&v, "grip_mean"));
}

/// After the stop the brake is held 5 s (from 50 km/h, flat road, locked wheel). The tyre comes to
/// rest carrying its sliding force F_slide = μ_slide F_z; the contact point then sticks and the
/// vehicle rocks back by the release of the contact's elastic deflection, no more:
///
/// ```text
/// |x − x_stop| ≤ 1.1 u_e,   u_e = σ_κ κ_e, F_x0(κ_e) = F_slide   (the tyre layer's elastic deflection,
///                                                             ≈ F_slide / C_x, C_x = K_x/σ_κ)
/// |v| ≤ 1.1 F_slide / k_x                                     (the release against the low-speed damper)
/// ```
///
/// (u_e ≈ 68 mm and F_slide/k_x ≈ 0.13 m/s for the truck tyre at 53 kN; before the low-speed
/// projection onto the elastic deflection the vehicle rocked back 0.19 m at up to 0.17 m/s). Then it
/// stands: over the last 2.5 s |v| < 1 mm/s and it moves less than 1 mm; no NaN anywhere.
#[test]
fn standstill_holds_for_five_seconds() {
    let cfg = Config { speed_kmh: 50.0, hold: 5.0, ..Config::default() };
    let r = braking::run(&cfg).unwrap();
    assert!(r.summary.stopped);
    // The bounds, from the tyre layer at the static load, at standstill.
    let model = cfg.model().unwrap();
    let tyre = model.mf_tyre().unwrap();
    let fz = r.summary.fz_static_n;
    let f_slide = r.slide_peak.0 * fz;
    let w = |vx: f64| WheelInput {
        vx,
        vy: 0.0,
        omega: 0.0,
        gamma: 0.0,
        fz,
        lambda_mu_x: tyre.mu_s,
        lambda_mu_y: tyre.mu_s,
        damping_ratio: tyre.zeta,
    };
    let c = Contact::new(&tyre.tyre, &w(-1e-6));
    let mut s = [-c.sigma_kappa, 0.0];
    transient::limit_state(&tyre.tyre, &c, &mut s);
    let u_e = s[0].abs();
    let c_x = c.kx0.abs() / c.sigma_kappa;
    assert!(u_e > f_slide / c_x && u_e < 1.7 * f_slide / c_x, "u_e {u_e} m vs F/C_x {} m", f_slide / c_x);
    assert!(u_e < 0.1, "an elastic deflection, centimetres: {u_e} m");
    let v_max = f_slide / Contact::new(&tyre.tyre, &w(0.0)).damp_x;

    let t_stop = r.summary.stopping_time_s;
    let after: Vec<_> = r.samples.iter().filter(|s| s.t > t_stop).collect();
    let t_end = after.last().unwrap().t;
    assert!(t_end > t_stop + 4.9, "held 5 s");
    let x_stop = r.summary.stopping_distance_m;
    let (mut dx, mut vm) = (0.0f64, 0.0f64);
    for s in &after {
        assert!(s.v.is_finite() && s.x.is_finite() && s.fx.is_finite() && s.kappa.is_finite(), "NaN at t = {}", s.t);
        dx = dx.max((s.x - x_stop).abs());
        vm = vm.max(s.v.abs());
    }
    println!(
        "standstill: rocked back {dx:.4} m at up to {vm:.4} m/s; u_e = {u_e:.4} m, F_slide/C_x = {:.4} m, \
         F_slide/k_x = {v_max:.4} m/s",
        f_slide / c_x
    );
    assert!(dx <= 1.1 * u_e, "rocked back {dx} m, elastic deflection u_e = {u_e} m");
    assert!(vm <= 1.1 * v_max, "rocked back at up to {vm} m/s, F_slide/k_x = {v_max} m/s");
    let last: Vec<_> = after.iter().filter(|s| s.t > t_end - 2.5).collect();
    for s in &last {
        assert!(s.v.abs() < 1e-3, "creeping at t = {}: v = {} m/s", s.t, s.v);
        assert!((s.x - last[0].x).abs() < 1e-3, "moved {} m in the last 2.5 s", s.x - last[0].x);
    }
}

/// Unevenness with ABS (slip held at the peak): averaged over 5 seeds the 20 % road stops longer
/// and engages less grip than the flat road (the peak force falls with load, PDX2 < 0). With a
/// locked wheel (sliding force nearly linear in load) the stops differ by less than 3 %: this
/// test measures both.
#[test]
fn unevenness_lowers_the_grip_with_abs_not_when_locked() {
    let flat_abs = braking::run(&Config { abs: true, ..Config::default() }).unwrap().summary;
    let flat_locked = braking::run(&Config::default()).unwrap().summary;
    let (mut d_abs, mut g_abs, mut d_locked) = (0.0, 0.0, 0.0);
    for seed in 1..=5 {
        let road = RoadKind::Uneven { unevenness: 0.2, path_const: 0.03 };
        let a = braking::run(&Config { abs: true, road, seed, ..Config::default() }).unwrap().summary;
        let l = braking::run(&Config { road, seed, ..Config::default() }).unwrap().summary;
        assert!(a.fz_std_n > 1000.0, "the load varies on the uneven road: {} N", a.fz_std_n);
        d_abs += a.stopping_distance_m / 5.0;
        g_abs += a.grip_mean / 5.0;
        d_locked += l.stopping_distance_m / 5.0;
    }
    assert!(d_abs > flat_abs.stopping_distance_m, "ABS: uneven {d_abs} m vs flat {} m", flat_abs.stopping_distance_m);
    assert!(g_abs < flat_abs.grip_mean, "ABS: grip uneven {g_abs} vs flat {}", flat_abs.grip_mean);
    let rel = (d_locked / flat_locked.stopping_distance_m - 1.0).abs();
    assert!(rel < 0.03, "locked: uneven {d_locked} m vs flat {} m ({rel})", flat_locked.stopping_distance_m);
}

#[test]
fn the_road_grid_must_cover_the_run() {
    let mut m = Mis2::default();
    m.set_choice("tyre.law", "magicFormula").unwrap();
    m.set_choice("road.source", "surface").unwrap();
    m.set_choice("road.surface.type", "flat").unwrap();
    m.set_parameter("vehicle.speed0", 100.0 / 3.6).unwrap();
    m.set_stop_time(Some(10.0));
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("road.grid.length") && e.contains(">= 280 m"), "{e}");
    m.set_parameter("road.grid.length", 300.0).unwrap();
    m.initialize(0.0).unwrap();
    // Without a planned stop the model refuses the step that leaves the grid.
    let mut m = Mis2::default();
    m.set_choice("tyre.law", "magicFormula").unwrap();
    m.set_choice("road.source", "surface").unwrap();
    m.set_choice("road.surface.type", "flat").unwrap();
    m.set_parameter("vehicle.speed0", 30.0).unwrap();
    m.set_parameter("road.grid.length", 5.0).unwrap();
    m.initialize(0.0).unwrap();
    let mut t = 0.0;
    let err = loop {
        match m.do_step(t, 0.01) {
            Ok(_) => t += 0.01,
            Err(e) => break e,
        }
        assert!(t < 1.0, "the wheel left the grid unnoticed");
    };
    assert!(err.contains("road grid") && err.contains("road.grid.length"), "{err}");
}

#[test]
fn bad_input_is_refused_with_the_value() {
    for (args, want) in [
        (vec!["braking", "--surface", "gravel"], "--surface 'gravel'"),
        (vec!["braking", "--speed", "-5"], "speed -5 km/h"),
        (vec!["braking", "--friction", "sticky"], "--friction \"sticky\""),
        (vec!["braking", "--surface", "uneven", "--unevenness", "1.5"], "--unevenness 1.5"),
        (vec!["braking", "--class", "Q", "--surface", "iso"], "--class 'Q'"),
        (vec!["braking", "--surface", "uneven", "--path-const", "0.5"], "--path-const 0.5 m must be in [0, 0.2] m"),
        (vec!["braking", "--brake-torque", "-1"], "brake torque -1"),
    ] {
        let (ok, _, err) = wheelroad(&args);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn out_writes_the_histories_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, out, err) = wheelroad(&[
        "braking",
        "--speed",
        "40",
        "--surface",
        "uneven",
        "--unevenness",
        "0.1",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("stopping distance [m]"), "{out}");
    let csv = std::fs::read_to_string(dir.path().join("braking_uneven10_seed1.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), "t_s,x_m,v_ms,omega_rads,kappa,Fx_N,Fz_N,Re_m,grip,road_y_m,brake_Nm,mu_law");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert!(rows.len() > 100);
    assert!((rows[0][2] - 40.0 / 3.6).abs() < 1e-9);
    assert!(rows.last().unwrap()[2] < 0.1 / 3.6);
    assert!(rows.iter().any(|r| r[9] != 0.0), "the road under the wheel has defects");
    assert!(std::fs::metadata(dir.path().join("braking_uneven10_seed1.png")).unwrap().len() > 10_000);
}
