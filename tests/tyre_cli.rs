//! `wheelroad tyre eval|curves|check`: the JSON keys exactly, the table's units, the files of
//! `curves`, the report of `check`, and clear errors for bad input.

mod common;

use common::wheelroad;

use std::path::PathBuf;

use wheelroad::tyre::mf::{steady_state, SlipInput, TyreParams};

/// The third-party test data: `$CARGO_MANIFEST_DIR/../shared/data` (CI) or `../../shared/data` (a
/// worktree); fails loudly if neither exists.
fn shared_tyre(name: &str) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for rel in ["../shared/data", "../../shared/data"] {
        let d = root.join(rel);
        if d.is_dir() {
            return d.join("tyres").join(name);
        }
    }
    panic!(
        "the shared test data is missing: neither {0}/../shared/data nor {0}/../../shared/data exists",
        root.display()
    );
}

const TRUCK: &str = "truck_315_80R22.5_pac2002.tir";
const CAR: &str = "car_245_40R18_pac2002.tir";
const KEYS: [&str; 10] = ["Fz", "kappa", "alpha", "gamma", "Fx", "Fy", "Mz", "My", "Mx", "Re"];

fn num(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} is not a number: {v}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-9)
}

#[test]
fn eval_json_has_exactly_the_keys_in_order_and_the_library_values() {
    let (ok, out, err) = wheelroad(&["tyre", "eval", "--fz", "35000", "--kappa", "0.05", "--alpha", "0.02", "--json"]);
    assert!(ok, "{err}");
    assert!(err.is_empty(), "the built-in tyre gives no warning: {err}");
    // The keys, in this order, and nothing else.
    let keys: Vec<String> = out
        .trim()
        .trim_start_matches('{')
        .trim_end_matches('}')
        .split(", ")
        .map(|kv| kv.split(':').next().unwrap_or("").trim().trim_matches('"').to_string())
        .collect();
    assert_eq!(keys, KEYS);
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v.as_object().map(|o| o.len()), Some(10));
    let p = TyreParams::builtin_truck();
    let s = SlipInput { kappa: 0.05, alpha: 0.02, ..SlipInput::new(35000.0, p.longvl) };
    let f = steady_state(&p, &s);
    assert_eq!((num(&v, "Fz"), num(&v, "kappa"), num(&v, "alpha"), num(&v, "gamma")), (35000.0, 0.05, 0.02, 0.0));
    for (k, x) in [("Fx", f.fx), ("Fy", f.fy), ("Mz", f.mz), ("My", f.my), ("Mx", f.mx)] {
        assert!(close(num(&v, k), x), "{k}: {} vs {x}", num(&v, k));
    }
    assert!(close(num(&v, "Re"), p.effective_rolling_radius(35000.0)));
    // Driving: F_x > 0; PKY1 < 0: F_y < 0 at α > 0; rolling resistance M_y < 0.
    assert!(num(&v, "Fx") > 0.0 && num(&v, "Fy") < 0.0 && num(&v, "My") < 0.0, "{v}");
}

#[test]
fn eval_reads_a_file_speed_and_friction_scale() {
    let car = shared_tyre(CAR);
    let car = car.to_str().expect("utf-8 path");
    let args = ["tyre", "eval", "--fz", "4000", "--kappa", "-0.1", "--alpha", "-0.05", "--gamma", "0.01", "--json"];
    let (ok, a, err) = wheelroad(&[&args[..], &["--tir", car]].concat());
    assert!(ok, "{err}");
    let (ok, b, err) = wheelroad(&[&args[..], &["--builtin", "car"]].concat());
    assert!(ok, "{err}");
    assert_eq!(a, b, "the built-in car tyre is the shared file's numbers");
    let p = TyreParams::builtin_car();
    let s =
        SlipInput { kappa: -0.1, alpha: -0.05, gamma: 0.01, lambda_mu_x: 0.5, lambda_mu_y: 0.5, vx: 30.0, fz: 4000.0 };
    let (ok, out, err) = wheelroad(&[&args[..], &["--builtin", "car", "--mu-scale", "0.5", "--speed", "30"]].concat());
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let f = steady_state(&p, &s);
    assert!(close(num(&v, "Fx"), f.fx) && close(num(&v, "Fy"), f.fy) && close(num(&v, "Mz"), f.mz));
    let full: serde_json::Value = serde_json::from_str(&a).expect("JSON");
    assert!(num(&v, "Fx").abs() < num(&full, "Fx").abs());
}

#[test]
fn eval_table_has_units_and_warnings_go_to_stderr() {
    let (ok, out, err) = wheelroad(&["tyre", "eval", "--fz", "35000", "--kappa", "0", "--alpha", "0.05"]);
    assert!(ok, "{err}");
    for (name, unit) in
        [("Fx", "[N  ]"), ("Fy", "[N  ]"), ("Mz", "[N·m]"), ("My", "[N·m]"), ("Mx", "[N·m]"), ("Re", "[m  ]")]
    {
        assert!(out.lines().any(|l| l.starts_with(name) && l.contains(unit)), "{name} {unit}:\n{out}");
    }
    assert!(out.contains("MF 5.2 / PAC2002") && out.contains("Fz = 35000 N") && out.contains("rad"), "{out}");
    // A file with an unknown key: stdout holds only the JSON, the warning is on stderr.
    let dir = tempfile::tempdir().expect("tempdir");
    let text = std::fs::read_to_string(shared_tyre(TRUCK)).expect("truck file");
    let path = dir.path().join("odd.tir");
    std::fs::write(&path, text.replace("QSY1 ", "MY_EXTRA = 4\nQSY1 ")).expect("write");
    let p = path.to_str().expect("utf-8");
    let (ok, out, err) =
        wheelroad(&["tyre", "eval", "--tir", p, "--fz", "35000", "--kappa", "0", "--alpha", "0", "--json"]);
    assert!(ok, "{err}");
    serde_json::from_str::<serde_json::Value>(&out).expect("stdout is only JSON");
    assert!(err.contains("unknown key MY_EXTRA"), "{err}");
    // Limited load: said on stderr.
    let (ok, out, err) = wheelroad(&["tyre", "eval", "--fz", "100000", "--kappa", "0", "--alpha", "0", "--json"]);
    assert!(ok && err.contains("outside the file's [FZMIN, FZMAX] = [1750, 78750] N"), "{err}");
    serde_json::from_str::<serde_json::Value>(&out).expect("JSON");
}

#[test]
fn eval_refuses_bad_input_clearly() {
    let base = ["tyre", "eval", "--kappa", "0", "--alpha", "0"];
    for (extra, expect) in [
        (vec!["--fz", "-1"], "--fz -1 N: the vertical load must be ≥ 0 N"),
        (vec!["--fz", "NaN"], "--fz NaN N: not a finite number"),
        (vec!["--fz", "1000", "--gamma", "2"], "--gamma 2 rad: the camber must lie in"),
        (vec!["--fz", "1000", "--mu-scale", "-0.5"], "--mu-scale -0.5: must be a finite number ≥ 0"),
        (vec!["--fz", "1000", "--builtin", "bike"], "--builtin bike: unknown built-in tyre (known: truck, car)"),
        (vec!["--fz", "1000", "--tir", "/nonexistent/x.tir"], "/nonexistent/x.tir: cannot read"),
    ] {
        let (ok, _, err) = wheelroad(&[&base[..], &extra[..]].concat());
        assert!(!ok && err.contains(expect), "{extra:?}: {err}");
    }
    let (ok, _, err) = wheelroad(&["tyre", "eval", "--fz", "1000", "--kappa", "0", "--alpha", "1.6"]);
    assert!(!ok && err.contains("--alpha 1.6 rad: the slip angle must lie in [-π/2, π/2] rad"), "{err}");
    let (ok, _, err) = wheelroad(&["tyre", "eval", "--fz", "1000", "--alpha", "0"]);
    assert!(!ok && err.contains("--kappa"), "{err}");
    // A quantity of unit 1 is shown without a unit (no stray space).
    let (ok, _, err) = wheelroad(&["tyre", "eval", "--fz", "1000", "--kappa", "NaN", "--alpha", "0"]);
    assert!(!ok && err.contains("--kappa NaN: not a finite number"), "{err}");
    // A broken file: the file and line are named.
    let dir = tempfile::tempdir().expect("tempdir");
    let text = std::fs::read_to_string(shared_tyre(TRUCK)).expect("truck file");
    let line = text.lines().position(|l| l.starts_with("PDX1 ")).expect("PDX1") + 1;
    let path = dir.path().join("truck.tir");
    std::fs::write(&path, text.replace("0.77751 ", "0.7x    ")).expect("write");
    let p = path.to_str().expect("utf-8");
    let (ok, _, err) = wheelroad(&["tyre", "eval", "--tir", p, "--fz", "1000", "--kappa", "0", "--alpha", "0"]);
    assert!(!ok && err.contains(&format!("truck.tir:{line}: PDX1 = 0.7x: not a number")), "{err}");
}

#[test]
fn curves_writes_csv_and_png_per_load() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("c");
    let o = out.to_str().expect("utf-8");
    let (ok, stdout, err) = wheelroad(&["tyre", "curves", "--out", o]);
    assert!(ok, "{err}");
    for f in [
        "fx_kappa.csv",
        "fy_alpha.csv",
        "ellipse.csv",
        "re_fz.csv",
        "fx_kappa.png",
        "fy_alpha.png",
        "mz_alpha.png",
        "ellipse.png",
        "re_fz.png",
    ] {
        let path = out.join(f);
        assert!(stdout.contains(&path.display().to_string()), "{f}: {stdout}");
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{f}: {e}"));
        if f.ends_with(".png") {
            assert!(bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000, "{f}");
        }
    }
    let fx = std::fs::read_to_string(out.join("fx_kappa.csv")).expect("csv");
    let mut lines = fx.lines();
    // Default loads 0.5, 1, 1.5, 2 × FNOMIN (35 kN), 1000 points each.
    assert_eq!(lines.next(), Some("kappa,Fx_N@Fz=17500N,Fx_N@Fz=35000N,Fx_N@Fz=52500N,Fx_N@Fz=70000N"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().expect("number")).collect()).collect();
    assert_eq!(rows.len(), 1000);
    assert_eq!((rows[0][0], rows[999][0]), (-1.0, 1.0));
    let p = TyreParams::builtin_truck();
    let r = &rows[700];
    let f = steady_state(&p, &SlipInput { kappa: r[0], ..SlipInput::new(35000.0, p.longvl) });
    assert!(close(r[2], f.fx), "{} vs {}", r[2], f.fx);
    let fy = std::fs::read_to_string(out.join("fy_alpha.csv")).expect("csv");
    assert!(fy.starts_with("alpha_rad,Fy_N@Fz=17500N,") && fy.contains(",Mz_Nm@Fz=70000N\n"), "{}", &fy[..200]);
    let re = std::fs::read_to_string(out.join("re_fz.csv")).expect("csv");
    assert!(re.starts_with("Fz_N,Re_m\n0,0.548\n"), "{}", &re[..40]);
    let ell = std::fs::read_to_string(out.join("ellipse.csv")).expect("csv");
    assert_eq!(ell.lines().count(), 1 + 4 * 4 * 1000);
    // Own loads; a bad one is refused.
    let (ok, _, err) =
        wheelroad(&["tyre", "curves", "--builtin", "car", "--fz", "2000,5000", "--out", o, "--points", "50"]);
    assert!(ok, "{err}");
    let fx = std::fs::read_to_string(out.join("fx_kappa.csv")).expect("csv");
    assert!(fx.starts_with("kappa,Fx_N@Fz=2000N,Fx_N@Fz=5000N\n") && fx.lines().count() == 51);
    let (ok, _, err) = wheelroad(&["tyre", "curves", "--fz", "2000,-5", "--out", o]);
    assert!(!ok && err.contains("--fz -5 N: every load must be a finite number > 0 N"), "{err}");
}

#[test]
fn check_prints_the_report_and_key_figures() {
    let truck = shared_tyre(TRUCK);
    let (ok, out, err) = wheelroad(&["tyre", "check", truck.to_str().expect("utf-8")]);
    assert!(ok, "{err}");
    for s in [
        "PROPERTY_FILE_FORMAT 'PAC2002', no FITTYP → evaluated as MF 5.2 / PAC2002",
        "LENGTH meter",
        "defaulted: none",
        "unknown keys: none",
        "FZMIN 1750 N, FZMAX 78750 N",
        "K_x   =     519680.0 N",
        "μ_x   = 0.7775",
        "μ_y   = 0.7396",
    ] {
        assert!(out.contains(s), "{s}:\n{out}");
    }
    let car = shared_tyre(CAR);
    let (ok, out, err) = wheelroad(&["tyre", "check", car.to_str().expect("utf-8")]);
    assert!(ok, "{err}");
    assert!(
        out.contains("defaulted (") && out.contains(" RBX1 ") && out.contains("table [SHAPE] {radial width}: 4 rows"),
        "{out}"
    );
    let (ok, _, err) = wheelroad(&["tyre", "check", "/nonexistent/y.tir"]);
    assert!(!ok && err.contains("/nonexistent/y.tir: cannot read"), "{err}");
}

#[test]
fn docs_page_has_the_command_headings_and_the_json_keys() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/tyre.md");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    for h in ["## `wheelroad tyre eval`", "## `wheelroad tyre curves`", "## `wheelroad tyre check`"] {
        assert!(text.lines().any(|l| l == h), "{h} missing in docs/tyre.md");
    }
    // The documented JSON example is what the command prints.
    let (ok, out, err) = wheelroad(&["tyre", "eval", "--fz", "35000", "--kappa", "0.05", "--alpha", "0.02", "--json"]);
    assert!(ok, "{err}");
    let shown = text.lines().find(|l| l.starts_with("{\"Fz\": 35000.0")).expect("the JSON example in docs/tyre.md");
    let (a, b): (serde_json::Value, serde_json::Value) =
        (serde_json::from_str(shown).expect("docs JSON"), serde_json::from_str(&out).expect("JSON"));
    for k in KEYS {
        assert!((num(&a, k) - num(&b, k)).abs() <= 1e-9 * num(&b, k).abs(), "{k}: docs {a} vs now {b}");
    }
}

/// `--friction LAW` sets the formula's peak: λ_μ = μ_s · μ_law(V) / μ_file per direction, V the
/// wheel speed in km/h (Lamm–Herring at 100 km/h: 0.189); `--gamma` stays the camber and the
/// Stribeck γ is `--stribeck-gamma`.
#[test]
fn eval_with_a_friction_law_scales_the_peak_per_direction() {
    let p = TyreParams::builtin_truck();
    let v = 100.0 / 3.6;
    let args = |extra: &[&str]| {
        let mut a: Vec<String> =
            ["tyre", "eval", "--fz", "35000", "--kappa", "0.08", "--alpha", "0.03", "--gamma", "0.01"]
                .iter()
                .map(|s| s.to_string())
                .collect();
        a.extend(["--speed".to_string(), format!("{v}"), "--json".to_string()]);
        a.extend(extra.iter().map(|s| s.to_string()));
        a
    };
    let run = |extra: &[&str]| {
        let a = args(extra);
        let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        let (ok, out, err) = wheelroad(&a);
        assert!(ok, "{a:?}: {err}");
        serde_json::from_str::<serde_json::Value>(&out).expect("JSON")
    };
    let lh = run(&["--friction", "lamm-herring", "--mu-scale", "0.8"]);
    let mu_law = 0.214 - 0.64 + 0.615;
    let s = SlipInput {
        kappa: 0.08,
        alpha: 0.03,
        gamma: 0.01,
        lambda_mu_x: 0.8 * mu_law / p.mu_file_x(),
        lambda_mu_y: 0.8 * mu_law / p.mu_file_y(),
        ..SlipInput::new(35000.0, v)
    };
    let f = steady_state(&p, &s);
    assert!(close(num(&lh, "Fx"), f.fx), "{} vs {}", num(&lh, "Fx"), f.fx);
    assert!(close(num(&lh, "Fy"), f.fy), "{} vs {}", num(&lh, "Fy"), f.fy);
    assert_eq!(num(&lh, "gamma"), 0.01, "--gamma is the camber");
    // A wet-road law lowers the force against the file as it is.
    let file = run(&[]);
    assert!(num(&lh, "Fx").abs() < 0.5 * num(&file, "Fx").abs());
    // The Stribeck γ has its own flag; a law that turns ≤ 0 below 150 km/h is refused by name.
    let a = args(&["--friction", "stribeck", "--stribeck-gamma", "-0.01"]);
    let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
    let (ok, _, err) = wheelroad(&a);
    assert!(!ok && err.contains("150 km/h"), "{err}");
}
