//! `wheelroad cosim SYSTEM.ssp`: runs an SSP system of coupled FMUs.

use std::path::PathBuf;

use anyhow::{bail, Context as _, Result};
use clap::Args;
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions};

use super::plot::series;
use super::simulate::{unit_of, write_atomically};

#[derive(Args)]
pub struct CosimArgs {
    /// The .ssp archive
    pub ssp: PathBuf,
    /// Communication step [s] (default: the SSD's, the baseStepSize of its
    /// com.opensimulationplatform annotation, as libcosim reads it)
    #[arg(long)]
    pub step: Option<f64>,
    /// Stop time [s] (default: the SSD's DefaultExperiment)
    #[arg(long)]
    pub stop: Option<f64>,
    /// Coupling: jacobi (all step from the same inputs) or gauss-seidel (in connection order)
    #[arg(long, default_value = "jacobi")]
    pub algorithm: String,
    /// Save all states before each step; on fmi2Discard restore them and redo the step in halves
    #[arg(long)]
    pub rollback: bool,
    /// Result CSV (default: printed to stdout)
    #[arg(long)]
    pub output: Option<PathBuf>,
    /// Columns to record, Component.variable,... (default: every connector)
    #[arg(long, value_delimiter = ',')]
    pub record: Vec<String>,
    /// Plot the recorded columns, one panel per unit (FILE.png or FILE.svg)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// `wheelroad cosim SYSTEM.ssp`: an SSP system of coupled FMUs.
pub fn run(a: &CosimArgs) -> Result<()> {
    let (ssp, step, stop, rollback, record) = (a.ssp.as_path(), a.step, a.stop, a.rollback, a.record.clone());
    let (output, plot_path) = (a.output.as_deref(), a.plot.as_deref());
    if let Some(p) = plot_path {
        series::check_extension(p)?;
    }
    let algorithm = match a.algorithm.as_str() {
        "jacobi" => Algorithm::Jacobi,
        "gauss-seidel" | "gauss_seidel" | "gaussseidel" => Algorithm::GaussSeidel,
        other => bail!("unknown --algorithm {other:?}: give jacobi or gauss-seidel"),
    };
    let sys = open_ssp(ssp).with_context(|| format!("cannot open {}", ssp.display()))?;
    let Some(step) = step.or(sys.ssd.step_size) else {
        bail!(
            "{} gives no step size (no osp:FixedStepAlgorithm baseStepSize in its DefaultExperiment): give --step SECONDS",
            ssp.display()
        );
    };
    let opts = CosimOptions { step, stop, algorithm, rollback, record, ..Default::default() };
    let r = cosimulate(&sys, &opts).with_context(|| format!("co-simulation of {} failed", ssp.display()))?;
    match output {
        Some(p) => {
            r.to_csv(p)?;
            eprintln!("wrote {} ({} rows, {} columns)", p.display(), r.rows.len(), r.columns.len());
        }
        None if plot_path.is_none() => print!("{}", r.to_csv_string()),
        None => {}
    }
    if let Some(p) = plot_path {
        // Column "Component.variable": the unit from that component's modelDescription.
        let units: Vec<String> = r.columns[1..]
            .iter()
            .map(|c| {
                let (comp, var) = c.split_once('.').unwrap_or(("", c.as_str()));
                sys.ssd
                    .components
                    .iter()
                    .position(|k| k.name == comp)
                    .map(|i| unit_of(sys.fmus[i].model_description(), var))
                    .unwrap_or_default()
            })
            .collect();
        write_atomically(p, |tmp| series::plot(&r, &units, tmp))?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}
