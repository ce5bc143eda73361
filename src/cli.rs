//! The subcommands' bodies.

use std::path::Path;

use anyhow::{bail, Context as _, Result};
use wheelroad::fmu::package;
use wheelroad::registry;

/// `wheelroad fmu`: one .fmu per registered model.
pub fn fmu(out: &Path, lib: Option<&Path>, xml_dir: Option<&Path>) -> Result<()> {
    if registry::MODELS.is_empty() {
        bail!("this build registers no models");
    }
    let lib = package::find_library(lib)?;
    for m in registry::MODELS {
        let path = package::write_fmu(m, &lib, out)?;
        let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        println!("wrote {} ({:.1} KiB) — {}", path.display(), size as f64 / 1024.0, m.description);
        if let Some(dir) = xml_dir {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
            let p = dir.join(format!("{}.xml", m.fmi.identifier));
            std::fs::write(&p, (m.model_description)()).with_context(|| format!("cannot write {}", p.display()))?;
            println!("wrote {}", p.display());
        }
    }
    println!("library: {}", lib.display());
    Ok(())
}

/// `wheelroad modal MODEL`.
pub fn modal(model: &str, json: bool) -> Result<()> {
    match model.to_ascii_lowercase().as_str() {
        "tatra815" => {}
        _ => bail!("unknown model \"{model}\" for modal analysis; known: tatra815"),
    }
    let m = wheelroad::vehicle::tatra815::Tatra815::default();
    let modal = m.modal().map_err(anyhow::Error::msg)?;
    let dofs = wheelroad::vehicle::tatra815::Tatra815::dof_names();
    if json {
        let v = serde_json::json!({
            "model": "Tatra815",
            "frequencies_hz": modal.frequencies_hz,
            "dofs": dofs.iter().map(|(n, u)| serde_json::json!({"name": n, "unit": u})).collect::<Vec<_>>(),
            "modes": modal.modes,
            "normalisation": "M-orthonormal (phi^T M phi = 1), largest-magnitude component positive",
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!("Tatra815 — undamped natural frequencies and mode shapes (M-orthonormal; units per DOF)");
    print!("{:<22}", "DOF [unit]");
    for k in 0..modal.frequencies_hz.len() {
        print!("{:>11}", format!("mode {}", k + 1));
    }
    println!();
    print!("{:<22}", "frequency [Hz]");
    for f in &modal.frequencies_hz {
        print!("{f:>11.4}");
    }
    println!();
    for (i, (n, u)) in dofs.iter().enumerate() {
        print!("{:<22}", format!("{n} [{u}]"));
        for mode in &modal.modes {
            // Components below 1e-12 of the mode's largest are round-off: print 0.
            let big = mode.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let v = if mode[i].abs() < 1e-12 * big { 0.0 } else { mode[i] };
            if v == 0.0 {
                print!("{:>11}", "0");
            } else {
                print!("{v:>11.3e}");
            }
        }
        println!();
    }
    Ok(())
}

/// `wheelroad demo` (TEMPORARY until the master lands).
pub fn demo(_out: &Path, _h: f64, _v: f64) -> Result<()> {
    bail!("demo: not yet wired")
}
