//! `wheelroad sweep`: the table does not depend on --jobs, a bad parameter
//! is an error row, SPEC errors name the place; the study SPECs run.

mod common;

use common::wheelroad;

use std::path::Path;

fn write_spec(dir: &Path, name: &str, json: &serde_json::Value) -> String {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string_pretty(json).unwrap()).unwrap();
    p.display().to_string()
}

/// A 3 × 3 grid over Tatra815's body mass and front tyre stiffness on a class C road.
pub fn grid_spec(fmu: &Path) -> serde_json::Value {
    serde_json::json!({
        "fmu": fmu.display().to_string(),
        "stop": 2.0,
        "step": 0.002,
        "from": 0.5,
        "parameters": {"road.source": "iso8608", "road.iso.class": "C", "vehicle.speed": 10.0},
        "grid": {"body.mass": [10000.0, 12500.0, 15000.0], "tyre.frontRight.k": [700000, 1.0e6, 1.3e6]},
        "outputs": ["tyre.frontRight.Fz", "body.z"],
        "statistics": ["min", "max", "mean", "rms", "std", "dlc", "p95", "p5", "final"]
    })
}

#[test]
fn grid_table_is_the_same_with_one_and_two_jobs() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let spec = write_spec(dir.path(), "grid.json", &grid_spec(&fmu));
    let (ok1, t1, e1) = wheelroad(&["sweep", &spec, "--jobs", "1"]);
    assert!(ok1, "{e1}");
    let out2 = dir.path().join("t2.csv");
    let (ok2, _, e2) = wheelroad(&["sweep", &spec, "--jobs", "2", "--out", out2.to_str().unwrap()]);
    assert!(ok2, "{e2}");
    let t2 = std::fs::read_to_string(&out2).unwrap();
    assert_eq!(t1, t2, "the table must not depend on --jobs");
    let lines: Vec<&str> = t1.lines().collect();
    assert_eq!(lines.len(), 10, "header + 9 runs:\n{t1}");
    assert!(lines[0].starts_with("run,body.mass,tyre.frontRight.k,tyre.frontRight.Fz.min,"), "{}", lines[0]);
    assert!(lines[0].ends_with(",body.z.final,error"));
    assert!(lines[1].starts_with("0,10000.0,700000,"), "{}", lines[1]);
    assert!(lines[9].starts_with("8,15000.0,1300000.0,"), "{}", lines[9]);
    // the mean front load grows with the body mass; the dynamic part is there
    let col = |name: &str| lines[0].split(',').position(|c| c == name).unwrap();
    let field = |l: &str, c: usize| l.split(',').nth(c).unwrap().parse::<f64>().unwrap();
    let (mean, dlc) = (col("tyre.frontRight.Fz.mean"), col("tyre.frontRight.Fz.dlc"));
    assert!(field(lines[7], mean) > field(lines[1], mean) * 1.1);
    for l in &lines[1..] {
        assert!(l.ends_with(','), "no error expected: {l}");
        assert!(field(l, dlc) > 0.01 && field(l, dlc) < 1.0, "{l}");
    }
}

#[test]
fn a_bad_parameter_is_an_error_row_and_the_sweep_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let mut spec = grid_spec(&fmu);
    spec["grid"] = serde_json::json!({"body.mass": [12000.0, -5.0, 13000.0]});
    let spec = write_spec(dir.path(), "bad.json", &spec);
    let (ok, t, e) = wheelroad(&["sweep", &spec, "--jobs", "2"]);
    assert!(ok, "{e}");
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines.len(), 4);
    assert!(lines[1].ends_with(',') && lines[3].ends_with(','), "{t}");
    assert!(lines[2].starts_with("1,-5.0,,,"), "{}", lines[2]);
    assert!(lines[2].contains("body.mass"), "the error names the parameter: {}", lines[2]);
}

#[test]
fn spec_errors_name_the_place() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let mut unknown = grid_spec(&fmu);
    unknown["grid"] = serde_json::json!({"body.mas": [1.0]});
    let mut empty = grid_spec(&fmu);
    empty["grid"] = serde_json::json!({});
    let mut output = grid_spec(&fmu);
    output["outputs"] = serde_json::json!(["body.z", "tyre.frontRight.F"]);
    let cases = [
        (
            write_spec(dir.path(), "u.json", &unknown),
            "$.grid[\"body.mas\"]: the FMU Tatra815 has no parameter \"body.mas\" (did you mean \"body.mass\"?)",
        ),
        (write_spec(dir.path(), "e.json", &empty), "$.grid: an empty grid"),
        (
            write_spec(dir.path(), "o.json", &output),
            "$.outputs[1]: the FMU Tatra815 has no variable \"tyre.frontRight.F\"",
        ),
    ];
    for (spec, want) in cases {
        let (ok, _, e) = wheelroad(&["sweep", &spec]);
        assert!(!ok);
        assert!(e.contains(want), "{want}\n{e}");
    }
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{\"fmu\": \"x.fmu\",\n \"outputs\": [\"a\" \"b\"]}").unwrap();
    let (ok, _, e) = wheelroad(&["sweep", bad.to_str().unwrap()]);
    assert!(!ok);
    assert!(e.contains("bad.json: not valid JSON") && e.contains("line 2"), "{e}");
    let (ok, _, e) = wheelroad(&["sweep", &write_spec(dir.path(), "g.json", &grid_spec(&fmu)), "--jobs", "0"]);
    assert!(!ok && e.contains("--jobs 0"), "{e}");
}

#[test]
fn study_specs_run_and_match_the_commands() {
    let dir = tempfile::tempdir().unwrap();
    let spec = serde_json::json!({
        "study": "pavement-load",
        "parameters": {"samples": 2048, "speed": 36.0},
        "grid": {"class": ["B", "C"]},
        "seeds": {"name": "seed", "first": 1, "count": 2},
        "outputs": ["frontRight.Fz"],
        "statistics": ["max", "dlc", "p95"]
    });
    let (ok, t, e) = wheelroad(&["sweep", &write_spec(dir.path(), "p.json", &spec), "--jobs", "2"]);
    assert!(ok, "{e}");
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines[0], "run,class,seed,frontRight.Fz.max,frontRight.Fz.dlc,frontRight.Fz.p95,error");
    assert_eq!(lines.len(), 5);
    // the same figures as wheelroad pavement-load --json (class C, seed 2)
    let (ok, j, e) = wheelroad(&["pavement-load", "--classes", "C", "--seed", "2", "--samples", "2048", "--json"]);
    assert!(ok, "{e}");
    let j: serde_json::Value = serde_json::from_str(&j).unwrap();
    let fr = &j["classes"][0]["tyres"][0];
    assert_eq!(fr["name"], "frontRight");
    let f: Vec<f64> = lines[4].split(',').skip(3).take(3).map(|s| s.parse().unwrap()).collect();
    assert!(lines[4].starts_with("3,C,2,"));
    assert!((f[0] / 1e3 - fr["max_kN"].as_f64().unwrap()).abs() < 1e-9);
    assert!((f[2] / 1e3 - fr["p95_kN"].as_f64().unwrap()).abs() < 1e-9);
    // DLC: σ over the mean here, σ over the static load in the study: close on a periodic road
    assert!((f[1] / fr["dlc"].as_f64().unwrap() - 1.0).abs() < 0.02, "{} vs {}", f[1], fr["dlc"]);

    let spec = serde_json::json!({
        "study": "obstacle",
        "cases": [{"obstacle": "plank", "speed": 10.0}, {"obstacle": "step", "gear": "5th", "speed": 20.0}, {"obstacle": "wall"}],
        "outputs": ["F_R_N", "M_S_Nm"],
        "statistics": ["max", "min"]
    });
    let (ok, t, e) = wheelroad(&["sweep", &write_spec(dir.path(), "o.json", &spec), "--jobs", "2"]);
    assert!(ok, "{e}");
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines[0], "run,obstacle,speed,gear,F_R_N.max,F_R_N.min,M_S_Nm.max,M_S_Nm.min,error");
    assert!(lines[1].starts_with("0,plank,10.0,,") && lines[1].ends_with(','), "{}", lines[1]);
    assert!(lines[3].starts_with("2,wall,,,,,,,") && lines[3].contains("unknown surface"), "{}", lines[3]);
}

/// `--plot`: statistics over a parameter. The 3 × 3 grid with two seeds and a failed run
/// (a negative mass): one legend entry per stiffness (with its unit) in each panel, the axes
/// with their units (DLC is 1), the failed run counted in the title, the CSV unchanged on
/// stdout; names checked before any run; a sweep where nothing varies has nothing to plot.
#[test]
fn the_sweep_plot() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let mut spec = grid_spec(&fmu);
    spec["stop"] = serde_json::json!(1.0);
    spec["grid"]["body.mass"] = serde_json::json!([10000.0, -5.0, 15000.0]);
    spec["seeds"] = serde_json::json!({"name": "road.iso.seed", "first": 1, "count": 2});
    let spec = write_spec(dir.path(), "grid.json", &spec);
    let svg = dir.path().join("sweep.svg");
    let (ok, t, e) =
        wheelroad(&["sweep", &spec, "--plot", svg.to_str().unwrap(), "--plot-y", "tyre.frontRight.Fz.dlc,body.z.max"]);
    assert!(ok, "{e}");
    assert!(e.contains(&format!("plot: {}", svg.display())), "{e}");
    let (ok, plain, _) = wheelroad(&["sweep", &spec]);
    assert!(ok);
    assert_eq!(t, plain, "the table on stdout is the same with --plot");
    let text = std::fs::read_to_string(&svg).unwrap();
    for k in ["700000", "1000000.0", "1300000.0"] {
        assert_eq!(text.matches(&format!("tyre.frontRight.k = {k} N/m")).count(), 2, "{k}: one entry per panel");
    }
    assert_eq!(text.matches("body.mass [kg]").count(), 2);
    assert!(text.contains("tyre.frontRight.Fz.dlc [1]") && text.contains("body.z.max [m]"));
    assert!(text.contains("18 runs, 6 failed; the mean over 2 seeds (road.iso.seed)"), "the title");

    // The defaults: the first parameter that varies, each output's first statistic (min).
    let (ok, _, e) = wheelroad(&["sweep", &spec, "--plot", svg.to_str().unwrap()]);
    assert!(ok, "{e}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("tyre.frontRight.Fz.min [N]") && text.contains("body.z.min [m]"));

    // Names are checked before the runs: the SPEC's FMU is missing here, which would be the
    // error of the first run.
    let mut missing = grid_spec(&dir.path().join("missing.fmu"));
    missing["seeds"] = serde_json::json!({"name": "road.iso.seed", "first": 1, "count": 2});
    let missing = write_spec(dir.path(), "missing.json", &missing);
    let (ok, _, e) = wheelroad(&["sweep", &missing, "--plot", "p.png", "--plot-x", "body.mas"]);
    assert!(!ok && e.contains("--plot-x body.mas: not a parameter column of the sweep (they are: body.mass, tyre.frontRight.k, road.iso.seed)"), "{e}");
    let (ok, _, e) = wheelroad(&["sweep", &missing, "--plot", "p.png", "--plot-y", "body.z.p50"]);
    assert!(!ok && e.contains("--plot-y body.z.p50: not a statistic column"), "{e}");
    let (ok, _, e) = wheelroad(&["sweep", &missing, "--plot-y", "body.z.max"]);
    assert!(!ok && e.contains("--plot"), "{e}");

    let mut one = grid_spec(&fmu);
    one["stop"] = serde_json::json!(0.1);
    one.as_object_mut().unwrap().remove("grid");
    let one = write_spec(dir.path(), "one.json", &one);
    let (ok, _, e) = wheelroad(&["sweep", &one, "--plot", svg.to_str().unwrap()]);
    assert!(!ok && e.contains("nothing to plot over"), "{e}");
}

/// The SPECs in examples/ read (the docs run them), and the pavement-load one runs without a
/// failed row: 5 classes × 2 speeds × 8 seeds.
#[test]
fn the_example_specs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    for name in ["sweep_tatra815.json", "sweep_pavement.json", "sweep_braking.json"] {
        wheelroad::sweep::Spec::read(&root.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    let (ok, t, e) = wheelroad(&["sweep", root.join("sweep_pavement.json").to_str().unwrap()]);
    assert!(ok, "{e}");
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines.len(), 81);
    assert!(lines[1..].iter().all(|l| l.ends_with(',')), "no error column filled");
}

/// The braking study as a SPEC: a run's figures are those of `wheelroad braking --json` and
/// its histories those of `wheelroad braking --out` (the same library run); a road parameter of
/// another surface, an unknown friction law and a missing tyre file are error rows.
#[test]
fn the_braking_study_runs_and_matches_the_command() {
    let dir = tempfile::tempdir().unwrap();
    let spec = serde_json::json!({
        "study": "braking",
        "parameters": {"speed": 40.0},
        "cases": [
            {"surface": "uneven", "unevenness": 0.1, "seed": 2},
            {"surface": "flat", "abs": true},
            {"surface": "flat", "unevenness": 0.1},
            {"friction": "wet"},
            {"tir": "missing.tir"}
        ],
        "outputs": ["stopping_distance_m", "wheel_locked", "Fz_N"],
        "statistics": ["final", "max"]
    });
    let spec = write_spec(dir.path(), "b.json", &spec);
    let hist = dir.path().join("h");
    let (ok, t, e) = wheelroad(&["sweep", &spec, "--jobs", "2", "--histories", hist.to_str().unwrap()]);
    assert!(ok, "{e}");
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(
        lines[0],
        "run,seed,surface,unevenness,abs,friction,tir,stopping_distance_m.final,stopping_distance_m.max,\
         wheel_locked.final,wheel_locked.max,Fz_N.final,Fz_N.max,error"
    );
    let field = |l: &str, c: usize| l.split(',').nth(c).unwrap().parse::<f64>().unwrap();
    let figures = |args: &[&str]| -> serde_json::Value {
        let (ok, j, e) = wheelroad(&[&["braking", "--speed", "40", "--json"], args].concat());
        assert!(ok, "{e}");
        serde_json::from_str(&j).unwrap()
    };
    let uneven = figures(&["--surface", "uneven", "--unevenness", "0.1", "--seed", "2"]);
    assert_eq!(field(lines[1], 7), uneven["stopping_distance_m"].as_f64().unwrap(), "{}", lines[1]);
    assert_eq!(field(lines[1], 8), field(lines[1], 7), "a figure is one value: every statistic gives it");
    assert_eq!(field(lines[1], 9), 1.0, "1.5 × T_lock locks the wheel");
    assert_eq!(field(lines[1], 12), uneven["fz_max_N"].as_f64().unwrap(), "the largest load over v > 1 m/s");
    let abs = figures(&["--abs"]);
    assert_eq!(field(lines[2], 7), abs["stopping_distance_m"].as_f64().unwrap());
    assert_eq!(field(lines[2], 9), f64::from(u8::from(abs["wheel_locked"].as_bool().unwrap())), "a Boolean as 0/1");
    assert!(field(lines[2], 7) < field(lines[1], 7), "the ABS stops shorter: {} vs {}", lines[2], lines[1]);
    assert!(lines[3].contains("parameter unevenness does not apply to the surface flat"), "{}", lines[3]);
    assert!(lines[4].contains("parameter friction: wet is not constant, lamm-herring or stribeck-simplified"));
    assert!(lines[5].contains("parameter tir:") && lines[5].contains("missing.tir: no such file"), "{}", lines[5]);

    // The history of run 0 holds the load column of `wheelroad braking --out`, sample by sample.
    let mut files: Vec<String> =
        std::fs::read_dir(&hist).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    files.sort();
    assert_eq!(files, ["run-0.csv", "run-1.csv"], "the failed runs write no history");
    let h = std::fs::read_to_string(hist.join("run-0.csv")).unwrap();
    let out = dir.path().join("b");
    let (ok, _, e) = wheelroad(&[
        "braking",
        "--speed",
        "40",
        "--surface",
        "uneven",
        "--unevenness",
        "0.1",
        "--seed",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{e}");
    let b = std::fs::read_to_string(out.join("braking_uneven10_seed2.csv")).unwrap();
    let (h, b): (Vec<&str>, Vec<&str>) = (h.lines().collect(), b.lines().collect());
    assert_eq!(h[0], "time,Fz_N", "the figures are not histories");
    assert_eq!(h.len(), b.len());
    for (hl, bl) in h[1..].iter().zip(&b[1..]) {
        let (hv, bv) = (field(hl, 0), field(bl, 0));
        assert_eq!(hv, bv, "time {hl} / {bl}");
        assert_eq!(field(hl, 1), field(bl, 6), "F_z at t = {hv} s");
    }
    assert_eq!(field(h[h.len() - 1], 1), field(lines[1], 11), "the last sample is the final statistic");
}

/// `--histories DIR`: each run's time history as `wheelroad simulate --output` writes it (byte
/// for byte), the table unchanged; a folder with another sweep's histories and a SPEC whose
/// outputs are all figures are refused before any run.
#[test]
fn histories_are_written_per_run() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let mut spec = grid_spec(&fmu);
    spec["stop"] = serde_json::json!(0.5);
    spec["grid"] =
        serde_json::json!({"body.mass": [10000.0, 12000.0, -5.0, 14000.0], "tyre.frontRight.k": [9.0e5, 1.1e6, 1.3e6]});
    let spec_path = write_spec(dir.path(), "g.json", &spec);
    let (ok, plain, e) = wheelroad(&["sweep", &spec_path, "--jobs", "2"]);
    assert!(ok, "{e}");
    let hist = dir.path().join("new").join("histories");
    let (ok, t, e) = wheelroad(&["sweep", &spec_path, "--jobs", "2", "--histories", hist.to_str().unwrap()]);
    assert!(ok, "{e}");
    assert_eq!(t, plain, "the histories change nothing in the table");
    let mut files: Vec<String> =
        std::fs::read_dir(&hist).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    files.sort();
    let want: Vec<String> = (0..12).filter(|i| !(6..9).contains(i)).map(|i| format!("run-{i:02}.csv")).collect();
    assert_eq!(files, want, "zero-padded run numbers; the three failed runs (mass −5 kg) write none");
    // run 4 = body.mass 12000, tyre.frontRight.k 1.1e6
    let sim = dir.path().join("sim.csv");
    let (ok, _, e) = wheelroad(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--stop",
        "0.5",
        "--step",
        "0.002",
        "--set",
        "road.source=iso8608",
        "--set",
        "road.iso.class=C",
        "--set",
        "vehicle.speed=10",
        "--set",
        "body.mass=12000",
        "--set",
        "tyre.frontRight.k=1100000",
        "--record",
        "tyre.frontRight.Fz,body.z",
        "--output",
        sim.to_str().unwrap(),
    ]);
    assert!(ok, "{e}");
    assert_eq!(std::fs::read_to_string(hist.join("run-04.csv")).unwrap(), std::fs::read_to_string(&sim).unwrap());

    let (ok, _, e) = wheelroad(&["sweep", &spec_path, "--histories", hist.to_str().unwrap()]);
    assert!(!ok && e.contains("already holds run histories (run-"), "{e}");
    let figures = serde_json::json!({"study": "braking", "outputs": ["stopping_distance_m"]});
    let fig_path = write_spec(dir.path(), "f.json", &figures);
    let empty = dir.path().join("empty");
    let (ok, _, e) = wheelroad(&["sweep", &fig_path, "--histories", empty.to_str().unwrap()]);
    assert!(!ok && e.contains("are all figures of a run") && e.contains("no time history"), "{e}");
}

/// An interrupted sweep loses only the runs in flight: killed (SIGKILL) after its first runs,
/// it leaves `--out`'s journal and no table; without `--resume` the journal is not overwritten;
/// with it only the rest is run and the table equals an uninterrupted run's byte for byte, and
/// the journal is removed; a journal written for another SPEC is refused.
#[test]
fn an_interrupted_sweep_resumes_from_its_journal() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu_path("Tatra815");
    let mut spec = grid_spec(&fmu);
    spec["stop"] = serde_json::json!(100.0);
    spec["step"] = serde_json::json!(0.001);
    spec["grid"] = serde_json::json!({"body.mass": [10000.0, 12000.0, 14000.0, -1.0]});
    spec["seeds"] = serde_json::json!({"name": "road.iso.seed", "first": 1, "count": 10});
    spec["outputs"] = serde_json::json!(["tyre.frontRight.Fz"]);
    spec["statistics"] = serde_json::json!(["max", "dlc", "final"]);
    let spec_path = write_spec(dir.path(), "s.json", &spec);
    let fresh = dir.path().join("fresh.csv");
    let (ok, _, e) = wheelroad(&["sweep", &spec_path, "--jobs", "1", "--out", fresh.to_str().unwrap()]);
    assert!(ok, "{e}");
    assert!(!dir.path().join("fresh.csv.journal").exists(), "the journal goes when the table is written");

    let out = dir.path().join("r.csv");
    let journal = dir.path().join("r.csv.journal");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["sweep", &spec_path, "--jobs", "1", "--out", out.to_str().unwrap()])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let lines = |p: &Path| std::fs::read_to_string(p).map_or(0, |t| t.lines().count());
    let start = std::time::Instant::now();
    while lines(&journal) < 4 && start.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let kept = lines(&journal) - 1;
    assert!((3..40).contains(&kept), "{kept} runs in the journal of the killed sweep");
    assert!(!out.exists(), "no table from the killed sweep");
    let saved = std::fs::read(&journal).unwrap();

    let (ok, _, e) = wheelroad(&["sweep", &spec_path, "--out", out.to_str().unwrap()]);
    assert!(!ok && e.contains("holds the runs of an interrupted sweep") && e.contains("--resume"), "{e}");
    assert_eq!(std::fs::read(&journal).unwrap(), saved, "the journal is left as it was");
    let (ok, _, e) = wheelroad(&["sweep", &spec_path, "--jobs", "2", "--out", out.to_str().unwrap(), "--resume"]);
    assert!(ok, "{e}");
    assert!(e.contains("40 runs (") && e.contains(" of them from the journal)"), "{e}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), std::fs::read_to_string(&fresh).unwrap());
    assert!(!journal.exists());

    std::fs::write(&journal, &saved).unwrap();
    spec["stop"] = serde_json::json!(99.0);
    let spec_path = write_spec(dir.path(), "s.json", &spec);
    let (ok, _, e) = wheelroad(&["sweep", &spec_path, "--out", out.to_str().unwrap(), "--resume"]);
    assert!(!ok && e.contains("belongs to another SPEC or FMU"), "{e}");
}
