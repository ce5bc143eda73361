//! `wheelroad friction`: the JSON keys and values of a law over speeds,
//! `--compare` (the grip source's Fig. 27), `--plot` files, the inverted
//! Stribeck fit of a CSV file, and clear errors for bad speeds, unknown
//! laws and bad constants.

use std::path::Path;
use std::process::Command;

fn wheelroad_in(dir: &Path, args: &[&str]) -> (bool, String, String) {
    let out =
        Command::new(env!("CARGO_BIN_EXE_wheelroad")).args(args).current_dir(dir).output().expect("run wheelroad");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn wheelroad(args: &[&str]) -> (bool, String, String) {
    let dir = tempfile::tempdir().expect("temp dir");
    wheelroad_in(dir.path(), args)
}

fn json(out: &str) -> serde_json::Value {
    serde_json::from_str(out).unwrap_or_else(|e| panic!("not JSON ({e}): {out}"))
}

fn is_png(path: &Path) -> bool {
    std::fs::read(path).map(|b| b.len() > 1000 && b.starts_with(b"\x89PNG\r\n\x1a\n")).unwrap_or(false)
}

#[test]
fn law_json_has_the_keys_and_the_values() {
    let (ok, out, err) = wheelroad(&["friction", "--law", "lamm-herring", "--speeds", "0:50:150", "--json"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert_eq!(v["law"], "lamm-herring");
    let pts = v["points"].as_array().expect("points");
    let speeds: Vec<f64> = pts.iter().map(|p| p["speed_kmh"].as_f64().unwrap()).collect();
    assert_eq!(speeds, vec![0.0, 50.0, 100.0, 150.0]);
    let mu: Vec<f64> = pts.iter().map(|p| p["mu"].as_f64().unwrap()).collect();
    for (m, want) in mu.iter().zip([0.615, 0.3485, 0.189, 0.1365]) {
        assert!((m - want).abs() < 1e-12, "{m} vs {want}");
    }

    let (ok, out, err) = wheelroad(&["friction", "--law", "stribeck-simplified", "--speeds", "100", "--json"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert_eq!(v["law"], "stribeck-simplified");
    assert_eq!(v["constants"]["mu0"], 0.7);
    assert_eq!(v["constants"]["vs_kmh"], 80.0);
    let m = v["points"][0]["mu"].as_f64().unwrap();
    assert!((m - 0.2006).abs() < 1e-4, "{m}");
}

#[test]
fn law_constants_and_the_texture_form_through_the_flags() {
    let (ok, out, err) = wheelroad(&[
        "friction", "--law", "stribeck", "--mu0", "0.9", "--vs-kmh", "60", "--a", "2", "--gamma", "0.0001", "--speeds",
        "100", "--json",
    ]);
    assert!(ok, "{err}");
    let m = json(&out)["points"][0]["mu"].as_f64().unwrap();
    assert!((m - (0.9 * (-(100.0f64 / 60.0).powi(2)).exp() + 0.01)).abs() < 1e-12, "{m}");

    let (ok, out, err) = wheelroad(&[
        "friction", "--law", "texture", "--mu0", "0.8", "--mpd", "0.8", "--a", "0.5", "--slip", "0.2", "--speeds",
        "100", "--json",
    ]);
    assert!(ok, "{err}");
    let v = json(&out);
    let vs = 117.0 * 0.8f64.sqrt() * 0.2f64.powf(0.9);
    assert!((v["constants"]["vs_kmh"].as_f64().unwrap() - vs).abs() < 1e-9, "{v}");
    assert!((v["points"][0]["mu"].as_f64().unwrap() - 0.8 * (-100.0 / vs).exp()).abs() < 1e-12, "{v}");
}

#[test]
fn constant_law_has_no_mu_of_its_own() {
    let (ok, out, err) = wheelroad(&["friction", "--law", "constant", "--speeds", "0,80", "--json"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert_eq!(v["law"], "constant");
    assert!(v["points"][0]["mu"].is_null() && v["points"][1]["mu"].is_null(), "{v}");
    let (ok, _, err) = wheelroad(&["friction", "--law", "constant", "--speeds", "0,80", "--plot", "c.png"]);
    assert!(!ok && err.contains("constant"), "{err}");
}

#[test]
fn table_has_units() {
    let (ok, out, err) = wheelroad(&["friction", "--law", "lamm-herring", "--speeds", "0:10:30"]);
    assert!(ok, "{err}");
    assert!(out.contains("[km/h]") && out.contains("0.61500") && out.contains("0.44226"), "{out}");
}

#[test]
fn compare_prints_both_laws_and_writes_the_plot() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--compare"]);
    assert!(ok, "{err}");
    assert!(out.contains("Lamm–Herring") && out.contains("Stribeck"), "{out}");
    // The source's figures at 100 km/h.
    assert!(out.contains("0.1890") && out.contains("0.2006"), "{out}");
    assert!(is_png(&dir.path().join("friction_compare.png")), "no PNG in the current folder");

    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--compare", "--json", "--out", "figs"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert!(is_png(&dir.path().join("figs/friction_compare.png")));
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 16, "0:10:150");
    for p in pts {
        let s = p["speed_kmh"].as_f64().unwrap();
        let lh = 0.214 * (s / 100.0).powi(2) - 0.64 * s / 100.0 + 0.615;
        assert!((p["lamm_herring"].as_f64().unwrap() - lh).abs() < 1e-12, "{p}");
        assert!((p["stribeck_simplified"].as_f64().unwrap() - 0.7 * (-s / 80.0).exp()).abs() < 1e-12, "{p}");
    }
    // Stribeck above Lamm–Herring at low speed, below at 150 km/h.
    assert!(pts[0]["difference"].as_f64().unwrap() > 0.05 && pts[15]["difference"].as_f64().unwrap() < -0.02);

    let (ok, _, err) = wheelroad_in(dir.path(), &["friction", "--compare", "--plot", "cmp.svg"]);
    assert!(ok, "{err}");
    let svg = std::fs::read_to_string(dir.path().join("cmp.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("km/h"), "SVG with the axis unit");

    let (ok, _, err) = wheelroad_in(dir.path(), &["friction", "--compare", "--law", "stribeck"]);
    assert!(!ok && err.contains("--compare") && err.contains("--friction/--law"), "{err}");
}

#[test]
fn plot_writes_a_png() {
    let dir = tempfile::tempdir().unwrap();
    let (ok, _, err) =
        wheelroad_in(dir.path(), &["friction", "--law", "stribeck", "--speeds", "0:5:150", "--plot", "mu.png"]);
    assert!(ok, "{err}");
    assert!(is_png(&dir.path().join("mu.png")));
    let (ok, _, err) =
        wheelroad_in(dir.path(), &["friction", "--law", "stribeck", "--speeds", "0:5:150", "--plot", "mu.jpg"]);
    assert!(!ok && err.contains(".png or .svg"), "{err}");
}

#[test]
fn bad_speeds_are_refused_clearly() {
    for (speeds, needle) in [
        ("1:0:5", "step"),
        ("a,b", "\"a\" is not a number"),
        ("-5", "negative"),
        ("0,-5", "negative"),
        ("-5:1:5", "negative"),
        ("10:1:5", "below the start"),
        ("1:2", "A:STEP:B"),
        ("0,,5", "empty"),
    ] {
        let (ok, _, err) = wheelroad(&["friction", "--law", "lamm-herring", "--speeds", speeds]);
        assert!(!ok, "{speeds} accepted");
        assert!(err.contains(needle) && err.contains("--speeds"), "{speeds}: {err}");
    }
    let (ok, _, err) = wheelroad(&["friction", "--law", "lamm-herring"]);
    assert!(!ok && err.contains("--speeds"), "{err}");
}

#[test]
fn unknown_law_gets_a_suggestion() {
    let (ok, _, err) = wheelroad(&["friction", "--law", "lamm-hering", "--speeds", "0"]);
    assert!(!ok);
    assert!(
        err.contains("unknown friction law \"lamm-hering\"") && err.contains("did you mean \"lamm-herring\""),
        "{err}"
    );
    let (ok, _, err) = wheelroad(&["friction", "--law", "stribeck-simplifed", "--speeds", "0"]);
    assert!(!ok && err.contains("did you mean \"stribeck-simplified\""), "{err}");
    // The FMU item names are understood too.
    let (ok, _, err) = wheelroad(&["friction", "--law", "lammHerring", "--speeds", "0"]);
    assert!(ok, "{err}");
}

#[test]
fn bad_constants_are_refused_naming_flag_value_and_unit() {
    for (args, needles) in [
        (vec!["--law", "stribeck-simplified", "--vs-kmh", "-10"], vec!["--vs-kmh", "-10", "km/h"]),
        (vec!["--law", "stribeck", "--mu0", "0"], vec!["--mu0", "μ0"]),
        (vec!["--law", "texture", "--mpd", "1", "--slip", "1.5"], vec!["--slip", "1.5"]),
        (vec!["--law", "texture", "--mpd", "0", "--slip", "0.2"], vec!["--mpd", "mm"]),
        (vec!["--law", "texture", "--mpd", "1"], vec!["--slip", "no default"]),
        (vec!["--law", "lamm-herring", "--mu0", "0.5"], vec!["--mu0", "no meaning"]),
        (vec!["--law", "stribeck", "--gamma", "-0.004"], vec!["≤ 0", "km/h"]),
    ] {
        let mut a = vec!["friction"];
        a.extend(&args);
        a.extend(["--speeds", "0:50:150"]);
        let (ok, _, err) = wheelroad(&a);
        assert!(!ok, "{args:?} accepted");
        for n in needles {
            assert!(err.contains(n), "{args:?}: {n:?} not in {err}");
        }
    }
}

#[test]
fn fit_recovers_the_law_of_a_csv_and_compares_with_lamm_herring() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("# synthetic: f = 0.62 exp(-V/70)\nspeed_kmh,f\n");
    for k in 1..=14 {
        let v = 10.0 * k as f64;
        csv.push_str(&format!("{v},{:?}\n", 0.62 * (-v / 70.0f64).exp()));
    }
    std::fs::write(dir.path().join("d.csv"), csv).unwrap();
    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--fit", "d.csv", "--json", "--plot", "fit.png"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert!((v["mu0"].as_f64().unwrap() - 0.62).abs() < 1e-9, "{v}");
    assert!((v["vs_kmh"].as_f64().unwrap() - 70.0).abs() < 1e-6, "{v}");
    assert!(v["rms"].as_f64().unwrap() < 1e-12, "{v}");
    assert_eq!(v["n"], 14);
    assert_eq!(v["vs_fixed"], false);
    let p = &v["points"][9]; // 100 km/h
    assert!((p["lamm_herring"].as_f64().unwrap() - 0.189).abs() < 1e-12, "{p}");
    // This law is below Lamm–Herring at every data speed.
    assert_eq!(v["below_lamm_herring"], 14);
    assert!(is_png(&dir.path().join("fit.png")));

    // V_s fixed: μ0 alone.
    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--fit", "d.csv", "--vs-kmh", "70", "--json"]);
    assert!(ok, "{err}");
    let v = json(&out);
    assert!((v["mu0"].as_f64().unwrap() - 0.62).abs() < 1e-12 && v["vs_fixed"] == true, "{v}");

    // The table names μ0, V_s and the residual RMS.
    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--fit", "d.csv"]);
    assert!(ok, "{err}");
    assert!(out.contains("μ0") && out.contains("V_s") && out.contains("residual RMS") && out.contains("Lamm–Herring"));
}

#[test]
fn fit_reads_crlf_and_a_byte_order_mark_and_extra_columns() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("w.csv"), "\u{feff}f,run,speed_kmh\r\n0.5,a,20\r\n\r\n0.2,b,100\r\n").unwrap();
    let (ok, out, err) = wheelroad_in(dir.path(), &["friction", "--fit", "w.csv", "--json"]);
    assert!(ok, "{err}");
    let v = json(&out);
    // Two points fix the law: 1/V_s = ln(0.5/0.2)/80 km/h, μ0 = 0.5·exp(20/V_s).
    let vs = 80.0 / 2.5f64.ln();
    assert!((v["vs_kmh"].as_f64().unwrap() - vs).abs() < 1e-9, "{v}");
    assert!((v["mu0"].as_f64().unwrap() - 0.5 * (20.0 / vs).exp()).abs() < 1e-12, "{v}");
    assert!(v["mu0_se"].is_null() && v["n"] == 2, "{v}");
}

#[test]
fn fit_refuses_bad_files() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text, needle) in [
        ("nohead.csv", "10,0.5\n20,0.4\n", "header"),
        ("nan.csv", "speed_kmh,f\n10,0.5\n20,abc\n", "line 3"),
        ("zero.csv", "speed_kmh,f\n10,0.5\n20,0\n", "positive"),
        ("one.csv", "speed_kmh,f\n10,0.5\n", "at least 2"),
        ("same.csv", "speed_kmh,f\n50,0.5\n50,0.4\n", "one speed"),
        ("empty.csv", "", "no data"),
    ] {
        std::fs::write(dir.path().join(name), text).unwrap();
        let (ok, _, err) = wheelroad_in(dir.path(), &["friction", "--fit", name]);
        assert!(!ok, "{name} accepted");
        assert!(err.contains(needle), "{name}: {needle:?} not in {err}");
    }
    let (ok, _, err) = wheelroad_in(dir.path(), &["friction", "--fit", "missing.csv"]);
    assert!(!ok && err.contains("missing.csv"), "{err}");
}
