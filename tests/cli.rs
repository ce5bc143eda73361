//! The `wheelroad` command line: modal analysis output, packaging, and clear
//! errors for bad input.

mod common;

use common::wheelroad;

#[test]
fn modal_json_has_the_documented_shape() {
    let (ok, out, err) = wheelroad(&["modal", "tatra815", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let f: Vec<f64> = v["frequencies_hz"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(f.len(), 9);
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "ascending: {f:?}");
    assert!(f[0] > 0.5 && f[8] < 20.0, "{f:?}");
    let dofs = v["dofs"].as_array().unwrap();
    let names: Vec<&str> = dofs.iter().map(|d| d["name"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        [
            "body.z",
            "body.pitch",
            "body.roll",
            "wheel.frontRight.z",
            "wheel.frontLeft.z",
            "bogie.right.z",
            "bogie.right.pitch",
            "bogie.left.z",
            "bogie.left.pitch"
        ]
    );
    let units: Vec<&str> = dofs.iter().map(|d| d["unit"].as_str().unwrap()).collect();
    assert_eq!(units, ["m", "rad", "rad", "m", "m", "m", "rad", "m", "rad"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 9);
    let masses = [22_950.0, 62_298.0, 22_950.0, 455.0, 455.0, 1_070.0, 466.0, 1_070.0, 466.0];
    for (k, m) in modes.iter().enumerate() {
        let phi: Vec<f64> = m.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert_eq!(phi.len(), 9);
        let norm: f64 = phi.iter().zip(masses).map(|(p, m)| m * p * p).sum();
        assert!((norm - 1.0).abs() < 1e-10, "mode {k}: phi^T M phi = {norm}");
        // The largest-magnitude component (the first among near-ties) is positive.
        let top = phi.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let big = phi.iter().find(|x| x.abs() >= top * (1.0 - 1e-9)).unwrap();
        assert!(*big > 0.0, "mode {k}: largest component is positive: {phi:?}");
    }
    // The equal bogie-pitch pair: pure right and pure left bogie pitch.
    let pitch = |k: usize, i: usize| modes[k][i].as_f64().unwrap();
    assert!((f[5] - f[6]).abs() < 1e-9);
    assert!(pitch(5, 6) > 0.0 && pitch(5, 8) == 0.0 && pitch(6, 8) > 0.0 && pitch(6, 6) == 0.0);
}

#[test]
fn modal_table_has_units() {
    let (ok, out, err) = wheelroad(&["modal", "Tatra815"]);
    assert!(ok, "{err}");
    assert!(out.contains("frequency [Hz]") && out.contains("body.pitch [rad]") && out.contains("body.z [m]"), "{out}");
}

#[test]
fn bad_input_gets_clear_messages() {
    let (ok, _, err) = wheelroad(&["modal", "mis3"]);
    assert!(!ok && err.contains("unknown model \"mis3\"") && err.contains("tatra815"), "{err}");
    let (ok, _, err) = wheelroad(&["simulate-everything"]);
    assert!(!ok && err.contains("unrecognized subcommand"), "{err}");
    let (ok, _, err) = wheelroad(&["demo", "--speed", "-3"]);
    assert!(!ok && err.contains("--speed -3 km/h is out of range"), "{err}");
    let (ok, _, err) = wheelroad(&["fmu", "--lib", "/nonexistent/libwheelroad.so"]);
    assert!(!ok && err.contains("/nonexistent/libwheelroad.so does not exist"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, b"x").unwrap();
    let out = blocker.join("fmu");
    let (ok, _, err) = wheelroad(&["fmu", "--out", out.to_str().unwrap()]);
    assert!(!ok && err.contains("cannot create the output folder"), "{err}");
}

/// A reader that stops early (`wheelroad … | head -1`) ends the command
/// quietly (SIGPIPE), not with a panic message about a broken pipe.
#[test]
fn a_closed_pipe_ends_the_command_quietly() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_wheelroad"))
        .args(["modal", "tatra815", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader is gone before the first line
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    child.wait().unwrap();
    assert!(!err.contains("panicked") && !err.contains("Broken pipe"), "{err}");
}
