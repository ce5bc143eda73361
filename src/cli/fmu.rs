//! `wheelroad fmu`: packages every registered model as a .fmu, and the systems made of them (`track_c1.ssp`).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use clap::Args;
use wheelroad::fmu::package;
use wheelroad::registry;

#[derive(Args)]
pub struct FmuArgs {
    /// Output folder for the .fmu archives
    #[arg(long, default_value = "fmu")]
    pub out: PathBuf,
    /// The shared library to package (default: built from the source
    /// tree, or found next to this executable)
    #[arg(long)]
    pub lib: Option<PathBuf>,
    /// Also write each modelDescription.xml into this folder (the
    /// repository keeps them in modelDescription/)
    #[arg(long)]
    pub xml_dir: Option<PathBuf>,
    /// Write every Enumeration variable as an Integer (same value reference, min/max = the
    /// item numbers, the items listed in its description), for importers that ignore
    /// Enumerations (libcosim); the default FMUs keep their Enumerations
    #[arg(long)]
    pub enumerations_as_integers: bool,
}

/// `wheelroad fmu`.
pub fn run(a: &FmuArgs) -> Result<()> {
    package_all_as(&a.out, a.lib.as_deref(), a.xml_dir.as_deref(), a.enumerations_as_integers)
}

/// `wheelroad fmu`: one .fmu per registered model.
pub fn package_all(out: &Path, lib: Option<&Path>, xml_dir: Option<&Path>) -> Result<()> {
    package_all_as(out, lib, xml_dir, false)
}

/// [`package_all`], with Enumerations written as Integers when `integer_switches`.
pub fn package_all_as(out: &Path, lib: Option<&Path>, xml_dir: Option<&Path>, integer_switches: bool) -> Result<()> {
    if registry::MODELS.is_empty() {
        bail!("this build registers no models");
    }
    let lib = package::find_library(lib)?;
    for m in registry::MODELS {
        let path = package::write_fmu_as(m, &lib, out, integer_switches)?;
        let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        println!("wrote {} ({:.1} KiB) — {}", path.display(), size as f64 / 1024.0, m.description);
        if let Some(dir) = xml_dir {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
            let p = dir.join(format!("{}.xml", m.fmi.identifier));
            let xml = if integer_switches { m.model_description_integer_switches } else { m.model_description };
            std::fs::write(&p, xml()).with_context(|| format!("cannot write {}", p.display()))?;
            println!("wrote {}", p.display());
        }
    }
    wheelroad::powertrain::systems::write_shipped(&lib, out)
        .map_err(anyhow::Error::msg)?
        .iter()
        .for_each(|p| println!("wrote {} (SSP system)", p.display()));
    println!(
        "wrote {} (TrackDriver + Car on c1, step 0.01 s)",
        wheelroad::vehicle::track_system::write_ssp(out).map_err(anyhow::Error::msg)?.display()
    );
    println!("library: {}", lib.display());
    Ok(())
}
