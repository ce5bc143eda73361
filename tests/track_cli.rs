//! `wheelroad track plan` through the built executable: the summary of c1, the sampled CSV (its
//! length, its curvature against the plan's, the lane edges 3.75 m apart), the PNGs, a plan CSV of
//! one's own, and errors naming the line or the value.

mod common;

use common::wheelroad;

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
    // The group needs its subcommand (the run itself comes with the car).
    let (ok, _, err) = wheelroad(&["track"]);
    assert!(!ok && err.contains("plan"), "{err}");
}
