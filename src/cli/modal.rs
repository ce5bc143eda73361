//! `wheelroad modal MODEL`: natural frequencies and mode shapes.

use anyhow::{bail, Result};
use clap::Args;

#[derive(Args)]
pub struct ModalArgs {
    /// The model: tatra815
    pub model: String,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
}

/// `wheelroad modal MODEL`.
pub fn run(a: &ModalArgs) -> Result<()> {
    let (model, json) = (a.model.as_str(), a.json);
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
