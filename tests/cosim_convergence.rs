//! `wheelroad cosim --convergence`: the coupling error against the communication step on the
//! split oscillator (OscillatorPosition ⇄ OscillatorVelocity): the CSV has every (step,
//! algorithm, variable), its errors are those of the runs compared by hand, both couplings are
//! first order, the plot is a PNG; bad input gives errors naming the value.

mod common;

use std::path::{Path, PathBuf};

use common::{fmu_path, wheelroad};
use wheelroad::fmu::ssp::{Component, Connection, ConnectorType, ParamValue, System};
use wheelroad::master::convergence::fitted_order;
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};
use wheelroad::master::Value;

/// Position.x → Velocity.x, Velocity.v → Position.v, 4 s by default.
fn oscillator_ssp(dir: &Path) -> PathBuf {
    let comp = |name: &str, id: &str| Component {
        name: name.into(),
        fmu: fmu_path(id),
        parameters: if name == "Position" { vec![("x0".into(), ParamValue::Real(1.0))] } else { vec![] },
        outputs: vec![],
    };
    let conn = |a: &str, b: &str, c: &str, d: &str| Connection {
        from: (a.into(), b.into()),
        to: (c.into(), d.into()),
        ty: ConnectorType::Real,
    };
    let sys = System {
        name: "oscillator".into(),
        components: vec![comp("Position", "OscillatorPosition"), comp("Velocity", "OscillatorVelocity")],
        connections: vec![conn("Position", "x", "Velocity", "x"), conn("Velocity", "v", "Position", "v")],
        start: 0.0,
        stop: 4.0,
        step: Some(0.01),
    };
    let p = dir.join("oscillator.ssp");
    sys.write(&p).unwrap();
    p
}

const STEPS: [f64; 4] = [0.0025, 0.005, 0.01, 0.02];

/// (step, algorithm, variable, max error, RMS error) rows of convergence.csv.
fn read_rows(path: &Path) -> Vec<(f64, String, String, f64, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "step [s],algorithm,variable,unit,max error [unit],RMS error [unit],points");
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 7, "{l}");
            (f[0].parse().unwrap(), f[1].into(), f[2].into(), f[4].parse().unwrap(), f[5].parse().unwrap())
        })
        .collect()
}

#[test]
fn the_split_oscillator_converges_at_first_order_with_both_couplings() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = oscillator_ssp(dir.path());
    let out = dir.path().join("conv");
    let steps = STEPS.map(|h| h.to_string()).join(",");
    let (ok, stdout, stderr) = wheelroad(&[
        "cosim",
        ssp.to_str().unwrap(),
        "--convergence",
        &steps,
        "--stop",
        "2",
        "--set",
        "Velocity.omega=3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    eprintln!("{stdout}");
    assert!(stdout.contains("Gauss–Seidel at 0.000625 s") && stdout.contains("order"), "{stdout}");
    let rows = read_rows(&out.join("convergence.csv"));
    // Every (step, algorithm, variable) once: the default variables are the connected outputs.
    assert_eq!(rows.len(), STEPS.len() * 2 * 2);
    for h in STEPS {
        for alg in ["jacobi", "gauss-seidel"] {
            for var in ["Position.x", "Velocity.v"] {
                let n = rows.iter().filter(|r| r.0 == h && r.1 == alg && r.2 == var).count();
                assert_eq!(n, 1, "({h}, {alg}, {var})");
            }
        }
    }
    // The orders the schemes have (e ≈ C·H^p, the error growing with every step). Jacobi is
    // explicit Euler on (x, v): p = 1 for both. Gauss–Seidel (Position steps first, then Velocity
    // with the new x) is the leapfrog x_{n+1} = x_n + H·v_n, v_{n+1} = v_n − H·ω²·x_{n+1} with v_n
    // standing for v(t_n + H/2), started from v(H/2) = v(0): the solution it follows is shifted by
    // H/2 in time, so x is first order while v(t_n + H/2) of the shifted solution is v(t_n) of the
    // true one to second order (p = 2).
    for (alg, var, (lo, hi)) in [
        ("jacobi", "Position.x", (0.8, 1.3)),
        ("jacobi", "Velocity.v", (0.8, 1.3)),
        ("gauss-seidel", "Position.x", (0.8, 1.3)),
        ("gauss-seidel", "Velocity.v", (1.7, 2.3)),
    ] {
        {
            let of: Vec<_> = rows.iter().filter(|r| r.1 == alg && r.2 == var).collect();
            let h: Vec<f64> = of.iter().map(|r| r.0).collect();
            let e: Vec<f64> = of.iter().map(|r| r.3).collect();
            let p = fitted_order(&h, &e);
            assert!((lo..=hi).contains(&p), "{alg} {var}: order {p} not in [{lo}, {hi}], errors {e:?}");
            assert!(e.windows(2).all(|w| w[0] < w[1]), "{alg} {var}: {e:?}");
            assert!(of.iter().all(|r| r.4 > 0.0 && r.4 <= r.3), "{alg} {var}: RMS above max");
        }
    }
    // The CSV's error is the one of the two runs compared by hand (ω = 3 rad/s as --set gave it):
    // Jacobi at 0.01 s against Gauss–Seidel at 0.000625 s, every 16th reference row.
    let mut sys = open_ssp(&ssp).unwrap();
    sys.bind("Velocity", "omega", Value::Real(3.0)).unwrap();
    let run = |step, algorithm| {
        let o =
            CosimOptions { step, stop: Some(2.0), algorithm, record: vec!["Position.x".into()], ..Default::default() };
        cosimulate(&sys, &o).unwrap().column("Position.x").unwrap()
    };
    let (coarse, fine) = (run(0.01, Algorithm::Jacobi), run(0.000625, Algorithm::GaussSeidel));
    assert_eq!(coarse.len(), 201);
    let by_hand = coarse.iter().enumerate().map(|(k, x)| (x - fine[16 * k]).abs()).fold(0.0, f64::max);
    let csv = rows.iter().find(|r| r.0 == 0.01 && r.1 == "jacobi" && r.2 == "Position.x").unwrap().3;
    assert!((csv - by_hand).abs() <= 1e-12 * by_hand, "csv {csv} vs by hand {by_hand}");
    // ω = 3 rad/s, not the FMU's default 2: the error differs from a run without --set.
    let default_omega = {
        let sys = open_ssp(&ssp).unwrap();
        let o = CosimOptions { step: 0.01, stop: Some(2.0), record: vec!["Position.x".into()], ..Default::default() };
        cosimulate(&sys, &o).unwrap().column("Position.x").unwrap()
    };
    assert!((default_omega[200] - coarse[200]).abs() > 0.1, "--set Velocity.omega=3 was not applied");
    // The plot is a PNG.
    let png = std::fs::read(out.join("convergence.png")).unwrap();
    assert!(png.len() > 10_000 && png.starts_with(b"\x89PNG\r\n\x1a\n"), "{} bytes", png.len());
}

#[test]
fn bad_convergence_input_is_an_error_naming_the_value() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = oscillator_ssp(dir.path());
    let out = dir.path().join("conv");
    let err = |extra: &[&str]| {
        let mut args = vec!["cosim", ssp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--stop", "1"];
        args.extend_from_slice(extra);
        let (ok, _, stderr) = wheelroad(&args);
        assert!(!ok, "{extra:?} was accepted");
        stderr
    };
    let e = err(&["--convergence", "0.01,-0.02"]);
    assert!(e.contains("-0.02 s") && e.contains("positive"), "{e}");
    let e = err(&["--convergence", "0.01,0.025", "--reference-step", "0.01"]);
    assert!(e.contains("0.01 s") && e.contains("smaller"), "{e}");
    let e = err(&["--convergence", "0.01,0.025", "--reference-step", "0.004"]);
    assert!(e.contains("step 0.01 s") && e.contains("0.004 s") && e.contains("multiple"), "{e}");
    let e = err(&["--convergence", "0.01"]);
    assert!(e.contains("two"), "{e}");
    let e = err(&["--convergence", "0.01,0.02", "--record", "Position.y"]);
    assert!(e.contains("Position.y") && e.contains("\"y\""), "{e}");
    let e = err(&["--convergence", "0.01,0.02", "--record", "Pos.x"]);
    assert!(e.contains("Pos.x") && e.contains("Position, Velocity"), "{e}");
    let e = err(&["--convergence", "0.01,0.02", "--set", "Velocity.omega=fast"]);
    assert!(e.contains("omega=fast"), "{e}");
    let e = err(&["--convergence", "0.01,0.02", "--algorithm", "jacobi"]);
    assert!(e.contains("--algorithm"), "{e}");
    let e = err(&["--convergence", "0.5,2"]);
    assert!(e.contains("2 s") && e.contains("longer than the run"), "{e}");
    assert!(!out.join("convergence.csv").exists(), "a failed study wrote its CSV");
}

/// `--rollback` through the command on a discard: Velocity limited to steps of 5 ms
/// (`maxStep`, a fixed parameter set by `--set`) discards every longer step. Without
/// `--rollback` the study stops naming the discard and the option; with it every run at 10 and
/// 20 ms is redone in halves down to 5 ms, so it is the 5 ms run seen at fewer points: its
/// error cannot exceed the 5 ms run's, where without the limit it doubles per doubling.
#[test]
fn rollback_redoes_the_discarded_steps_of_every_run() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = oscillator_ssp(dir.path());
    let out = dir.path().join("conv");
    let mut args = vec![
        "cosim",
        ssp.to_str().unwrap(),
        "--convergence",
        "0.005,0.01,0.02",
        "--stop",
        "1",
        "--set",
        "Velocity.maxStep=0.005",
        "--out",
        out.to_str().unwrap(),
    ];
    let (ok, _, stderr) = wheelroad(&args);
    assert!(!ok && stderr.contains("discarded") && stderr.contains("--rollback"), "{stderr}");
    args.push("--rollback");
    let (ok, stdout, stderr) = wheelroad(&args);
    assert!(ok, "{stderr}");
    eprintln!("{stdout}");
    let rows = read_rows(&out.join("convergence.csv"));
    assert_eq!(rows.len(), 3 * 2 * 2);
    for alg in ["jacobi", "gauss-seidel"] {
        for var in ["Position.x", "Velocity.v"] {
            let e: Vec<f64> = rows.iter().filter(|r| r.1 == alg && r.2 == var).map(|r| r.3).collect();
            assert!(e[0] > 0.0 && e[1] <= e[0] && e[2] <= e[1], "{alg} {var}: {e:?}");
        }
    }
}
