//! `wheelroad pavement-load --seeds N` / `--profiles DIR`: the confidence
//! interval shrinks as 1/√N; the JSON; measured sections from files.

mod common;

use common::wheelroad;

use wheelroad::road::iso8608::RoadClass;
use wheelroad::study::pavement::Config;
use wheelroad::study::pavement_seeds::{run_seeds, t975};

/// E[s]/σ for n normal samples: c4(n) = √(2/(n−1))·Γ(n/2)/Γ((n−1)/2).
const C4_4: f64 = 0.921_317_731_923_561;
const C4_16: f64 = 0.983_345_538_520_073;

#[test]
fn the_confidence_interval_shrinks_as_one_over_root_n() {
    // R independent replications (disjoint seeds) of N = 4 and of N = 16
    // seeds. The half-width is t_{N−1}·s/√N, E[s] = c4(N)·σ, so
    //   E[hw4]/E[hw16] = (t_3·c4(4))/(t_15·c4(16))·√(16/4) = 2.797.
    // The spread of s is sqrt(1 − c4²)/c4 = 42 % (N = 4) and 18 % (N = 16)
    // of its mean; averaged over R = 24 replications 8.6 % and 3.8 %, so the
    // ratio of the means scatters by ≈ 9.4 %: ±25 % is a 2.7σ band.
    let r = 24usize;
    let cfg = |seed: u64| Config { classes: vec![RoadClass::C], samples: 1024, seed, ..Default::default() };
    let expected = (t975(3) * C4_4) / (t975(15) * C4_16) * 2.0;
    assert!((expected - 2.797).abs() < 1e-3, "{expected}");
    let hw = |n: usize, base: u64| -> Vec<Vec<f64>> {
        (0..r as u64)
            .map(|k| {
                let res = run_seeds(&cfg(base + k * n as u64), n, &|_, _| {}).unwrap();
                res[0].tyres.iter().flat_map(|t| [t.rms_dyn.half_width, t.dlc.half_width, t.p95.half_width]).collect()
            })
            .collect()
    };
    let (h4, h16) = (hw(4, 1), hw(16, 10_001));
    let mean = |h: &[Vec<f64>], i: usize| h.iter().map(|v| v[i]).sum::<f64>() / h.len() as f64;
    let mut ratios = Vec::new();
    for i in 0..h4[0].len() {
        let ratio = mean(&h4, i) / mean(&h16, i);
        assert!((ratio / expected - 1.0).abs() < 0.25, "statistic {i}: hw4/hw16 = {ratio}, expected {expected}");
        ratios.push(ratio);
    }
    // and one run's CI is the t formula over its seeds
    let one = &run_seeds(&cfg(1), 4, &|_, _| {}).unwrap()[0];
    let x: Vec<f64> = one.per_run.iter().map(|t| t[0].dlc).collect();
    let m = x.iter().sum::<f64>() / 4.0;
    let s = (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / 3.0).sqrt();
    assert!((one.tyres[0].dlc.half_width - 3.182446 * s / 2.0).abs() < 1e-15);
    assert!((one.tyres[0].dlc.mean - m).abs() < 1e-15);
    eprintln!("hw4/hw16 per statistic: {ratios:?} (expected {expected:.3})");
}

#[test]
fn seeds_json_and_the_damage_sum() {
    let (ok, out, e) = wheelroad(&["pavement-load", "--classes", "B,D", "--seeds", "4", "--samples", "1024", "--json"]);
    assert!(ok, "{e}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    let b = &j["classes"][0];
    assert_eq!(b["class"], "B");
    assert_eq!(b["runs"], serde_json::json!(["1", "2", "3", "4"]));
    let l = b["length_m"].as_f64().unwrap();
    assert!((l - 4.0 * 1024.0 * 0.01).abs() < 1e-9);
    for (cb, cd) in b["tyres"].as_array().unwrap().iter().zip(j["classes"][1]["tyres"].as_array().unwrap()) {
        // D/L is the mean road-stress factor (> 1 on a rough road), rougher roads damage more
        let (db, s4) = (cb["damage_m"].as_f64().unwrap(), cb["road_stress_factor"]["mean"].as_f64().unwrap());
        assert!((db / l - s4).abs() < 1e-9 * s4, "{db} / {l} vs {s4}");
        assert!(s4 > 1.0 && cd["damage_m"].as_f64().unwrap() > db);
        assert!(cb["dlc"]["ci95"].as_f64().unwrap() > 0.0);
    }
    let (ok, _, e) = wheelroad(&["pavement-load", "--seeds", "0"]);
    assert!(!ok && e.contains("--seeds 0"), "{e}");
    let (ok, _, e) = wheelroad(&["pavement-load", "--seeds", "3", "--out", "/tmp/x"]);
    assert!(!ok && e.contains("not with --seeds"), "{e}");
}

#[test]
fn measured_sections_from_a_folder() {
    let dir = tempfile::tempdir().unwrap();
    // two 60 m sections: a 2 mm / 1.5 m sine and a 4 mm one on both tracks
    for (name, amp) in [("a.csv", 0.002), ("b.csv", 0.004)] {
        let mut s = String::from("x,z\n");
        for k in 0..=6000 {
            let x = k as f64 * 0.01;
            s.push_str(&format!("{x},{}\n", amp * (2.0 * std::f64::consts::PI * x / 1.5).sin()));
        }
        std::fs::write(dir.path().join(name), s).unwrap();
    }
    std::fs::write(dir.path().join("notes.txt"), "not a profile").unwrap();
    let d = dir.path().to_str().unwrap();
    let (ok, out, e) = wheelroad(&["pavement-load", "--profiles", d, "--json"]);
    assert!(ok, "{e}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    let c = &j["classes"][0];
    assert_eq!(c["class"], "files");
    assert_eq!(c["runs"], serde_json::json!(["a.csv", "b.csv"]));
    // each section minus the vehicle's length (front axle to the rearmost tyre)
    let l = c["length_m"].as_f64().unwrap();
    assert!(l > 2.0 * 50.0 && l < 2.0 * 60.0, "{l}");
    for t in c["tyres"].as_array().unwrap() {
        let s4 = t["road_stress_factor"]["mean"].as_f64().unwrap();
        assert!(s4 > 1.0 && (t["damage_m"].as_f64().unwrap() / l - s4).abs() < 0.05 * s4, "{t}");
    }
    let (ok, out, e) = wheelroad(&["pavement-load", "--profiles", d]);
    assert!(ok, "{e}");
    assert!(out.contains("sections files: 2 runs"), "{out}");
    let empty = tempfile::tempdir().unwrap();
    let (ok, _, e) = wheelroad(&["pavement-load", "--profiles", empty.path().to_str().unwrap()]);
    assert!(!ok && e.contains("no .csv profile"), "{e}");
}

/// `--plot`: the DLC and road-stress-factor figure of the classes (PNG or SVG), one legend
/// entry per class in each of the two panels, every tyre on the axis; with `--json` the JSON
/// stays alone on standard output. Refused for a single run and for other file types.
#[test]
fn the_seeds_plot() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("seeds.svg");
    let (ok, out, e) = wheelroad(&[
        "pavement-load",
        "--classes",
        "B,D",
        "--seeds",
        "3",
        "--samples",
        "1024",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{e}");
    serde_json::from_str::<serde_json::Value>(&out).expect("JSON alone on stdout");
    assert!(e.contains(&format!("plot: {}", svg.display())), "{e}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg width=\"1100\" height=\"860\""), "{}", &text[..80]);
    for label in ["class B (3 seeds)", "class D (3 seeds)"] {
        assert_eq!(text.matches(label).count(), 2, "{label}");
    }
    for t in wheelroad::vehicle::tatra815::TYRES {
        assert_eq!(text.matches(&format!("\n{t}\n")).count(), 2, "{t}: one label per panel");
    }
    assert!(text.contains("DLC = σ(F)/F_static") && text.contains("road stress factor"));
    let png = dir.path().join("seeds.png");
    let (ok, out, e) = wheelroad(&[
        "pavement-load",
        "--classes",
        "C",
        "--seeds",
        "2",
        "--samples",
        "1024",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(ok, "{e}");
    assert!(out.contains(&format!("plot: {}", png.display())), "{out}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        (u32::from_be_bytes(bytes[16..20].try_into().unwrap()), u32::from_be_bytes(bytes[20..24].try_into().unwrap())),
        (1100, 860)
    );
    let (ok, _, e) = wheelroad(&["pavement-load", "--classes", "C", "--plot", png.to_str().unwrap()]);
    assert!(!ok && e.contains("--plot draws the study over several roads"), "{e}");
    let (ok, _, e) = wheelroad(&["pavement-load", "--seeds", "2", "--plot", "x.jpg"]);
    assert!(!ok && e.contains("must end in .png or .svg"), "{e}");
}
