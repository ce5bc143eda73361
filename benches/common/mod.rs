//! Set-up shared by the benchmarks.
#![allow(dead_code)]

use std::path::PathBuf;

/// Communication step of the benchmarks [s].
pub const H: f64 = 1e-3;

/// The road heights under the six tyres for `steps` steps: a rough,
/// smooth-ish signal, tabulated once so that the loops measure stepping, not `sin`.
pub fn road_table(steps: usize) -> Vec<[f64; 6]> {
    (0..steps)
        .map(|k| {
            let t = k as f64 * H;
            std::array::from_fn(|j| 0.01 * (7.0 * t + j as f64).sin() + 0.004 * (31.0 * t + 2.0 * j as f64).sin())
        })
        .collect()
}

/// `<id>.fmu` packaged from this source tree (the cdylib built with cargo
/// in the bench's own target folder) into a temporary folder.
pub fn packaged_fmu(id: &str) -> (tempfile::TempDir, PathBuf) {
    let exe = std::env::current_exe().unwrap();
    let profile = exe.parent().and_then(|d| d.parent()).unwrap().to_path_buf();
    let tree = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = wheelroad::fmu::package::build_library(&tree, true, profile.parent()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let reg = wheelroad::registry::by_identifier(id).unwrap();
    let path = wheelroad::fmu::package::write_fmu(reg, &lib, dir.path()).unwrap();
    (dir, path)
}
