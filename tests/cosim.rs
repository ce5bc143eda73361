//! Coupled FMUs: the split oscillator (OscillatorPosition ⇄ OscillatorVelocity)
//! as an SSP system run by the bundled master (Jacobi, Gauss–Seidel,
//! rollback) and by fmpy's `simulate_ssp`.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};

use common::{fmpy, fmu_path, python};
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};
use wheelroad::master::SimResult;

const OMEGA: f64 = 2.0;

/// A SystemStructure.ssd in the form fmpy 0.3.32 reads (and validates):
/// Position.x → Velocity.x, Velocity.v → Position.v; `params` are inline
/// parameter bindings of the Velocity component (name, value).
fn ssd(params: &[(&str, f64)], position_params: &[(&str, f64)], connections: &[(&str, &str, &str, &str)]) -> String {
    let binding = |ps: &[(&str, f64)]| {
        if ps.is_empty() {
            return String::new();
        }
        let mut s = String::from(
            "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"parameters\">\n                <ssv:Parameters>\n",
        );
        for (n, v) in ps {
            s.push_str(&format!(
                "                  <ssv:Parameter name=\"{n}\"><ssv:Real value=\"{v:?}\"/></ssv:Parameter>\n"
            ));
        }
        s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        s
    };
    let mut conns = String::new();
    for (a, b, c, d) in connections {
        conns.push_str(&format!(
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{b}\" endElement=\"{c}\" endConnector=\"{d}\"/>\n"
        ));
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="Oscillator"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="Oscillator">
    <ssd:Elements>
      <ssd:Component name="Position" type="application/x-fmu-sharedlibrary" source="resources/OscillatorPosition.fmu">
        <ssd:Connectors>
          <ssd:Connector name="v" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
{}      </ssd:Component>
      <ssd:Component name="Velocity" type="application/x-fmu-sharedlibrary" source="resources/OscillatorVelocity.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="v" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
{}      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#,
        binding(position_params),
        binding(params),
        conns
    )
}

const BOTH_WAYS: &[(&str, &str, &str, &str)] =
    &[("Position", "x", "Velocity", "x"), ("Velocity", "v", "Position", "v")];

/// Writes an .ssp with `ssd` (None: no SystemStructure.ssd) and the two FMUs.
fn write_ssp(dir: &Path, name: &str, ssd: Option<&str>, with_velocity_fmu: bool) -> PathBuf {
    let path = dir.join(name);
    let f = std::fs::File::create(&path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    let opt = zip::write::SimpleFileOptions::default();
    if let Some(text) = ssd {
        z.start_file("SystemStructure.ssd", opt).unwrap();
        z.write_all(text.as_bytes()).unwrap();
    }
    let mut fmus = vec!["OscillatorPosition"];
    if with_velocity_fmu {
        fmus.push("OscillatorVelocity");
    }
    for id in fmus {
        z.start_file(format!("resources/{id}.fmu"), opt).unwrap();
        z.write_all(&std::fs::read(fmu_path(id)).unwrap()).unwrap();
    }
    z.finish().unwrap();
    path
}

fn run(ssp: &Path, step: f64, stop: f64, algorithm: Algorithm, rollback: bool) -> Result<SimResult, String> {
    let sys = open_ssp(ssp).map_err(|e| e.to_string())?;
    let o = CosimOptions { step, stop: Some(stop), algorithm, rollback, ..Default::default() };
    cosimulate(&sys, &o).map_err(|e| e.to_string())
}

fn last(r: &SimResult, col: &str) -> f64 {
    *r.column(col).unwrap_or_else(|| panic!("no column {col}: {:?}", r.columns)).last().unwrap()
}

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

#[test]
fn jacobi_and_gauss_seidel_converge_with_first_order() {
    let d = tmp();
    let ssp = write_ssp(d.path(), "osc.ssp", Some(&ssd(&[("omega", OMEGA)], &[("x0", 1.0)], BOTH_WAYS)), true);
    let exact = |t: f64| (OMEGA * t).cos();
    let mut errs = Vec::new();
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let e: Vec<f64> = [0.01, 0.005, 0.0025]
            .iter()
            .map(|&h| {
                let r = run(&ssp, h, 1.0, alg, false).unwrap();
                assert_eq!(r.rows.len(), (1.0 / h).round() as usize + 1);
                assert_eq!(last(&r, "time"), 1.0);
                // Both connector columns carry the coupled values.
                assert_eq!(last(&r, "Position.x"), last(&r, "Velocity.x"));
                (last(&r, "Position.x") - exact(1.0)).abs()
            })
            .collect();
        eprintln!("{alg:?}: |x(1) - cos(2)| at h = 0.01, 0.005, 0.0025: {e:?}");
        for k in 0..2 {
            let ratio = e[k] / e[k + 1];
            assert!((1.7..=2.3).contains(&ratio), "{alg:?}: error ratio {ratio} for h → h/2 is not ≈ 2 (errors {e:?})");
        }
        assert!(e[0] < 2e-2 && e[0] > 1e-4, "{alg:?}: error {e:?} is not O(h)");
        errs.push(e);
    }
    // Jacobi is explicit Euler for the coupled system (its amplitude grows
    // like (1 + ω²h²)^(n/2)); Gauss–Seidel is symplectic Euler (bounded
    // amplitude, O(h) phase). At t = 1 s with ω = 2 the position errors are
    // close (Gauss–Seidel's is 1.1× Jacobi's: ω t |cos ω t| < |sin ω t|), so
    // compare where the difference is structural: the amplitude error
    // |x² + (v/ω)² − 1| at 1 s, and the position error at 10 s.
    let amp = |r: &SimResult| {
        let (x, v) = (last(r, "Position.x"), last(r, "Velocity.v"));
        (x * x + (v / OMEGA).powi(2) - 1.0).abs()
    };
    for h in [0.01, 0.005] {
        let j = run(&ssp, h, 1.0, Algorithm::Jacobi, false).unwrap();
        let g = run(&ssp, h, 1.0, Algorithm::GaussSeidel, false).unwrap();
        assert!(amp(&g) < amp(&j) / 2.0, "h = {h}: amplitude errors GS {} vs Jacobi {}", amp(&g), amp(&j));
        let j10 = run(&ssp, h, 10.0, Algorithm::Jacobi, false).unwrap();
        let g10 = run(&ssp, h, 10.0, Algorithm::GaussSeidel, false).unwrap();
        let e = |r: &SimResult| (last(r, "Position.x") - exact(10.0)).abs();
        assert!(e(&g10) < e(&j10) / 2.0, "h = {h}: errors at 10 s GS {} vs Jacobi {}", e(&g10), e(&j10));
    }
}

#[test]
fn parameter_bindings_are_applied() {
    let d = tmp();
    let ssp = write_ssp(d.path(), "osc.ssp", Some(&ssd(&[("omega", 3.0)], &[("x0", 0.5)], BOTH_WAYS)), true);
    let r = run(&ssp, 0.1, 0.2, Algorithm::Jacobi, false).unwrap();
    // Row 0: x0 = 0.5 (also propagated to Velocity.x in initialization mode).
    assert_eq!(r.rows[0][1..], [0.0, 0.5, 0.5, 0.0]);
    // Step 1: x = 0.5 + 0·0.1, v = 0 − 9·0.5·0.1.
    assert_eq!(last(&r, "Velocity.v"), -9.0 * 0.5 * 0.1 - 9.0 * 0.5 * 0.1);
    assert_eq!(r.rows[1][4], -0.45);
}

#[test]
fn fmpy_simulate_ssp_agrees_with_jacobi() {
    let Some(py) = python() else { return };
    let d = tmp();
    // fmpy ignores parameter bindings: bind the models' defaults (ω = 1,
    // x0 = 1) so that both runs have the same parameters.
    let ssp = write_ssp(d.path(), "osc.ssp", Some(&ssd(&[("omega", 1.0)], &[("x0", 1.0)], BOTH_WAYS)), true);
    let (stop, h) = (1.0, 0.01);
    let ours = run(&ssp, h, stop, Algorithm::Jacobi, false).unwrap();
    let out = d.path().join("fmpy.csv");
    let info = fmpy(&py, &["ssp", ssp.to_str().unwrap(), "1.0", "0.01", out.to_str().unwrap()]);
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header, ["time", "Position.v", "Position.x", "Velocity.x", "Velocity.v"], "{info}");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    // fmpy: every connector starts at 0, so its first step is a no-op for
    // both models (x += 0·h, v −= ω²·0·h) that only fills the connectors;
    // and it labels the outputs of [t, t+h] with t and writes no row at the
    // stop time. Together: its row k (time ≈ k·h) equals our row k for
    // k = 0 … N−1, and our final row (t = stop) has no counterpart.
    assert_eq!(rows.len(), ours.rows.len() - 1, "fmpy rows {} vs ours {}", rows.len(), ours.rows.len());
    let cols: Vec<usize> = header.iter().map(|c| ours.columns.iter().position(|o| o == c).unwrap()).collect();
    let mut worst: f64 = 0.0;
    for (k, row) in rows.iter().enumerate() {
        assert!((row[0] - ours.rows[k][0]).abs() < 1e-12, "row {k}: time {} vs {}", row[0], ours.rows[k][0]);
        for (j, &c) in cols.iter().enumerate().skip(1) {
            let diff = (row[j] - ours.rows[k][c]).abs();
            worst = worst.max(diff);
            assert!(diff <= 1e-12, "row {k} {}: fmpy {} vs ours {}", header[j], row[j], ours.rows[k][c]);
        }
    }
    eprintln!("fmpy simulate_ssp vs wheelroad Jacobi: {} rows, largest difference {worst:e}", rows.len());
}

#[test]
fn rollback_halves_discarded_steps() {
    let d = tmp();
    let h = 0.01;
    let limited = write_ssp(
        d.path(),
        "limited.ssp",
        Some(&ssd(&[("omega", OMEGA), ("maxStep", h / 2.0)], &[("x0", 1.0)], BOTH_WAYS)),
        true,
    );
    let free = write_ssp(d.path(), "free.ssp", Some(&ssd(&[("omega", OMEGA)], &[("x0", 1.0)], BOTH_WAYS)), true);
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let r = run(&limited, h, 1.0, alg, true).unwrap();
        let half = run(&free, h / 2.0, 1.0, alg, false).unwrap();
        let coarse = run(&free, h, 1.0, alg, false).unwrap();
        assert_eq!(r.rows.len(), 101);
        for (k, row) in r.rows.iter().enumerate() {
            let other = &half.rows[2 * k];
            assert!((row[0] - other[0]).abs() < 1e-12);
            assert_eq!(row[1..], other[1..], "{alg:?}: row {k} differs from the run at h/2");
        }
        assert_ne!(last(&r, "Position.x"), last(&coarse, "Position.x"));
        // Without --rollback the discard is an error that says what to do.
        let e = run(&limited, h, 1.0, alg, false).unwrap_err();
        assert!(e.contains("\"Velocity\" discarded the step") && e.contains("--rollback"), "{e}");
        assert!(e.contains("maxStep"), "the FMU's reason is missing: {e}");
    }
    // A limit below step/1024 cannot be reached by halving: a clear error.
    let tiny =
        write_ssp(d.path(), "tiny.ssp", Some(&ssd(&[("omega", OMEGA), ("maxStep", h / 5000.0)], &[], BOTH_WAYS)), true);
    let e = run(&tiny, h, 0.1, Algorithm::Jacobi, true).unwrap_err();
    assert!(e.contains("minimum step"), "{e}");
}

#[test]
fn bad_systems_get_clear_errors() {
    let d = tmp();
    let no_ssd = write_ssp(d.path(), "no_ssd.ssp", None, true);
    let e = run(&no_ssd, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("no SystemStructure.ssd"), "{e}");

    let bad_conn = ssd(&[], &[], &[("Position", "x", "Velocity", "position"), ("Velocity", "v", "Position", "v")]);
    let p = write_ssp(d.path(), "bad_conn.ssp", Some(&bad_conn), true);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("declares no connector \"position\"") && e.contains("Velocity"), "{e}");

    let bad_comp = ssd(&[], &[], &[("Position", "x", "Speed", "x")]);
    let p = write_ssp(d.path(), "bad_comp.ssp", Some(&bad_comp), true);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("no component named \"Speed\""), "{e}");

    // Output to output.
    let to_output = ssd(&[], &[], &[("Position", "x", "Velocity", "v")]);
    let p = write_ssp(d.path(), "to_output.ssp", Some(&to_output), true);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("Velocity.v is not an input"), "{e}");

    let p = write_ssp(d.path(), "missing_fmu.ssp", Some(&ssd(&[], &[], BOTH_WAYS)), false);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("resources/OscillatorVelocity.fmu is not in the archive"), "{e}");

    let p = write_ssp(d.path(), "bad_param.ssp", Some(&ssd(&[("omegaa", 1.0)], &[], BOTH_WAYS)), true);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("has no variable \"omegaa\""), "{e}");

    let p = write_ssp(d.path(), "broken.ssp", Some("<ssd:SystemStructureDescription"), true);
    let e = run(&p, 0.01, 1.0, Algorithm::Jacobi, false).unwrap_err();
    assert!(e.contains("SystemStructure.ssd") && e.contains("malformed XML"), "{e}");
}

#[test]
fn cli_writes_component_columns() {
    let d = tmp();
    let ssp = write_ssp(d.path(), "osc.ssp", Some(&ssd(&[("omega", OMEGA)], &[("x0", 1.0)], BOTH_WAYS)), true);
    let csv = d.path().join("out.csv");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["cosim", ssp.to_str().unwrap(), "--step", "0.01", "--algorithm", "gauss-seidel"])
        .args(["--record", "Position.x,Velocity.v,Velocity.omega", "--output", csv.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("time,Position.x,Velocity.v,Velocity.omega\n0.0,1.0,0.0,2.0\n"), "{text}");
    assert_eq!(text.lines().count(), 102, "stop from the SSD's DefaultExperiment (1 s)");
    // --plot: one panel per unit (m, m/s, rad/s), labelled.
    let svg = d.path().join("osc.svg");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["cosim", ssp.to_str().unwrap(), "--step", "0.01", "--plot", svg.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in ["time [s]", "[m]", "[m/s]", "Position.x", "Velocity.v"] {
        assert!(text.contains(label), "the plot lacks {label}");
    }
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["cosim", ssp.to_str().unwrap(), "--step", "0.01", "--plot", "x.pdf"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["cosim", ssp.to_str().unwrap(), "--step", "0.01", "--algorithm", "newton"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("gauss-seidel"));
}
