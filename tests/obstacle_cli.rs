//! `wheelroad obstacle` and `wheelroad obstacle --compare`: the JSON keys,
//! physically sensible values, the effects of speed and gear, the files of
//! `--out`, and clear errors for bad flags.

mod common;

use common::wheelroad;

const KEYS: [&str; 10] = [
    "speed_start_kmh",
    "speed_end_kmh",
    "speed_min_kmh",
    "clutch_torque_max_Nm",
    "clutch_torque_max_x_m",
    "fx_min_N",
    "fy_max_N",
    "contact_moment_max_Nm",
    "lift_off",
    "surface",
];

fn num(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} is not a number: {v}"))
}

/// Static wheel load (M0 + MK) g [N].
const WEIGHT: f64 = 5448.0 * 9.81;

#[test]
fn step_json_has_the_keys_and_sensible_values() {
    let (ok, out, err) = wheelroad(&["obstacle", "--surface", "step", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in KEYS {
        assert!(!v[k].is_null(), "missing {k}: {v}");
    }
    assert_eq!(num(&v, "speed_start_kmh"), 10.0);
    // Climbing 5 cm costs speed; the wheel is never faster than at the start.
    assert!(num(&v, "speed_end_kmh") < 10.0 && num(&v, "speed_min_kmh") <= num(&v, "speed_end_kmh"));
    // The corner pushes the wheel back and up: F_RX < 0, F_RY above the static load.
    assert!(num(&v, "fx_min_N") < -0.1 * WEIGHT, "{v}");
    assert!(num(&v, "fy_max_N") > 1.2 * WEIGHT, "{v}");
    // The clutch-torque peak is where the wheel meets or has met the step (first touch 0.22 m early).
    let x = num(&v, "clutch_torque_max_x_m");
    assert!(x > 0.75 && x < 4.01, "{x}");
    assert!(num(&v, "clutch_torque_max_Nm") > 0.0 && num(&v, "contact_moment_max_Nm") > 0.0);
    assert_eq!(v["lift_off"], serde_json::json!(false));
    assert_eq!(v["height_m"], serde_json::json!(0.05));
}

#[test]
fn compare_orders_the_effects_of_speed_and_gear() {
    let (ok, out, err) = wheelroad(&["obstacle", "--compare", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let runs = v["runs"].as_array().unwrap();
    let labels: Vec<String> = runs
        .iter()
        .map(|r| {
            format!("{} {} {}", r["surface"].as_str().unwrap(), r["gear"].as_str().unwrap(), num(r, "speed_start_kmh"))
        })
        .collect();
    assert_eq!(labels, ["ramp-up 3rd 10", "step 3rd 10", "step 3rd 20", "step 5th 10", "ramp-down 3rd 5"]);
    for r in runs {
        for k in KEYS {
            assert!(!r[k].is_null(), "missing {k}");
        }
    }
    let (up, s10, s20, s5th, down) = (&runs[0], &runs[1], &runs[2], &runs[3], &runs[4]);
    // 20 km/h gives larger wheel-road force components than 10 km/h.
    assert!(num(s20, "fy_max_N") > 1.05 * num(s10, "fy_max_N"), "{s10} {s20}");
    assert!(num(s20, "fx_min_N") < num(s10, "fx_min_N"), "{s10} {s20}");
    // Running onto the ramp slows the vehicle, leaving it speeds it up.
    assert!(num(up, "speed_min_kmh") < 9.0 && num(down, "speed_end_kmh") > 5.5);
    // The gear changes the drive line's response, not the wheel's geometry.
    assert!((num(s5th, "fy_max_N") - num(s10, "fy_max_N")).abs() < 0.02 * num(s10, "fy_max_N"));
    assert!(num(s5th, "clutch_torque_max_Nm") != num(s10, "clutch_torque_max_Nm"));
    // The table form prints one row per run.
    let (ok, out, _) = wheelroad(&["obstacle", "--compare"]);
    assert!(ok);
    assert_eq!(out.lines().filter(|l| l.starts_with("step 0.05 m")).count(), 3, "{out}");
}

#[test]
fn out_writes_a_csv_and_two_panels_per_run() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let (ok, _, err) = wheelroad(&["obstacle", "--surface", "plank", "--speed", "15", "--gear", "5", "--out", d]);
    assert!(ok, "{err}");
    let stem = dir.path().join("obstacle_plank_5th_15kmh");
    let csv = std::fs::read_to_string(stem.with_extension("csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    for c in ["t_s", "x_m", "v_kmh", "y_road_m", "y0_m", "yK_m", "F_RX_N", "F_RY_N", "M_S_Nm", "M_C_Nm"] {
        assert!(head.contains(&c), "{c} in {head:?}");
    }
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    let x_last = rows.last().unwrap()[1];
    assert!((4.3..4.32).contains(&x_last), "{x_last}");
    assert!(rows.iter().all(|r| r.len() == head.len()));
    for p in ["_a.png", "_b.png"] {
        let f = dir.path().join(format!("obstacle_plank_5th_15kmh{p}"));
        let b = std::fs::read(&f).unwrap();
        assert!(b.starts_with(b"\x89PNG") && b.len() > 10_000, "{}", f.display());
    }
}

#[test]
fn bad_flags_get_plain_errors() {
    for (args, words) in [
        (vec!["obstacle"], "give --surface"),
        (vec!["obstacle", "--surface", "bump"], "unknown surface \"bump\""),
        (vec!["obstacle", "--surface", "step", "--gear", "4"], "--gear 4 is not a gear"),
        (vec!["obstacle", "--surface", "step", "--speed", "-5"], "speed -5 km/h is out of range"),
        (vec!["obstacle", "--surface", "step", "--height", "0.6"], "cannot climb a step as high as its radius"),
        (vec!["obstacle", "--surface", "roof", "--length", "0"], "length 0 m must be a positive number"),
        (vec!["obstacle", "--surface", "step", "--ratio", "0"], "gear ratio 0 must be a positive number"),
        (vec!["obstacle", "--surface", "step", "--mass", "-1"], "mass -1 kg must be a positive number"),
        (vec!["obstacle", "--surface", "step", "--length", "1"], "--length has no meaning for a step"),
        (vec!["obstacle", "--compare", "--speed", "20"], "takes only --json and --out; remove --speed"),
        (vec!["obstacle", "--surface", "step", "--gear", "3", "--ratio", "4"], "cannot be used with"),
    ] {
        let (ok, _, err) = wheelroad(&args);
        assert!(!ok, "{args:?} should fail");
        assert!(err.contains(words), "{args:?}: {err}");
    }
}
