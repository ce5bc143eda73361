//! `wheelroad sweep SPEC.json`: reads and checks the SPEC, runs it on all
//! cores with a progress bar, writes the table; the work is in the library
//! (`wheelroad::sweep`).

use std::path::PathBuf;

use crate::cli::progress;
use crate::cli::simulate::{check_output_file, write_atomically};
use anyhow::{bail, Result};
use clap::Args;
use wheelroad::sweep::{self, Spec};

#[derive(Args)]
pub struct SweepArgs {
    /// The SPEC (JSON, docs/sweep.md): an FMU or a study, the parameter sets, outputs and statistics
    pub spec: PathBuf,
    /// Worker threads (default: one per core)
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Write the table (CSV) here instead of standard output
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `wheelroad sweep`.
pub fn run(a: &SweepArgs) -> Result<()> {
    let spec = Spec::read(&a.spec).map_err(anyhow::Error::msg)?;
    if let Some(p) = &a.out {
        check_output_file("--out", p)?;
    }
    let jobs = match a.jobs {
        Some(0) => bail!("--jobs 0: give at least 1 worker thread"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let n = spec.run_count();
    let bar = progress::bar(n as u64, "{elapsed_precise} [{bar:40}] {pos}/{len} runs, ETA {eta}", true);
    let table = sweep::run(&spec, jobs, &|done| progress::set(&bar, done as u64))
        .map_err(|e| anyhow::anyhow!("{}: {e}", a.spec.display()))?;
    progress::clear(bar);
    let csv = table.to_csv_string();
    match &a.out {
        Some(p) => {
            write_atomically(p, |tmp| Ok(std::fs::write(tmp, csv)?))?;
            eprintln!("{n} runs on {jobs} threads, {} failed: {}", table.errors(), p.display());
        }
        None => print!("{csv}"),
    }
    Ok(())
}
