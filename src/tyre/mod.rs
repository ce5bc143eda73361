//! Tyre grip: the wheel–road contact with MF-Tyre (Pacejka's Magic Formula), as the source "The
//! influence of roughness, evenness and road geometry on wheel-road interaction" models it.
//!
//! This layer sits between [`crate::road`] and [`crate::vehicle`]: it knows no vehicle and no FFI.
//!
//! - [`tir`]: the reader of ADAMS / MF-Tyre property files (`.tir`), units converted to SI;
//! - [`mf`]: the steady-state Magic Formula MF 5.2 / PAC2002 (Pacejka, Tire and Vehicle Dynamics, 2006,
//!   §4.3.2), the effective rolling radius and the relaxation lengths, and the built-in tyres;
//! - [`friction`]: the grip coefficient μ(V) of the road over the vehicle speed (Lamm–Herring, Stribeck,
//!   simplified Stribeck, the texture form, the inverted Stribeck fit) and how it sets the Magic Formula's
//!   peak, λ_μ = μ_s · μ_law(V) / μ_file (see docs/friction.md).
//! - [`transient`]: transient slip, the first-order contact deflection with relaxation lengths and
//!   MF-Tyre's low-speed treatment (see docs/tyre-fmu.md).
//!
//! See docs/tyre.md.

pub mod friction;
pub mod mf;
pub mod tir;
pub mod transient;

/// The third-party test data folder: `$CARGO_MANIFEST_DIR/../shared/data` (the CI clone) or
/// `$CARGO_MANIFEST_DIR/../../shared/data` (a worktree under wt/); fails loudly if neither exists.
#[cfg(test)]
pub(crate) fn shared_data_dir() -> std::path::PathBuf {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for rel in ["../shared/data", "../../shared/data"] {
        let d = root.join(rel);
        if d.is_dir() {
            return d;
        }
    }
    panic!(
        "the shared test data is missing: neither {0}/../shared/data nor {0}/../../shared/data exists",
        root.display()
    );
}
