//! `wheelroad sweep SPEC.json`: reads and checks the SPEC, runs it on all
//! cores with a progress bar, writes the table and, with `--plot`, a figure of
//! statistics over a parameter; the work is in the library (`wheelroad::sweep`).

use std::path::{Path, PathBuf};

use crate::cli::plot;
use crate::cli::progress;
use crate::cli::simulate::{check_output_file, unit_of, write_atomically};
use anyhow::{bail, Result};
use clap::Args;
use std::collections::HashMap;
use wheelroad::sweep::journal::{self, Journal};
use wheelroad::sweep::{self, figure, Spec, Statistic, Table, Target};

#[derive(Args)]
pub struct SweepArgs {
    /// The SPEC (JSON, docs/sweep.md): an FMU or a study, the parameter sets, outputs and statistics
    pub spec: PathBuf,
    /// Worker threads (default: one per core)
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Write the table (CSV) here instead of standard output; while the sweep runs, every finished run is kept in FILE.journal (removed when the table is written), so an interrupted sweep can be resumed
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Continue an interrupted sweep: take the runs of --out's journal and run only the rest (the SPEC and the FMU must be those it was written for)
    #[arg(long, requires = "out")]
    pub resume: bool,
    /// Also write each run's time history (time and the SPEC's outputs at every sample, CSV) into this folder: run-<N>.csv for run N of the table
    #[arg(long, value_name = "DIR")]
    pub histories: Option<PathBuf>,
    /// Plot statistics over a parameter into this .png or .svg: one panel per --plot-y column, one line per combination of the other parameters, the mean over the seeds with its 95 % confidence interval
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// With --plot: the parameter on the x axis (default: the first parameter column that varies, the seed last)
    #[arg(long, requires = "plot")]
    pub plot_x: Option<String>,
    /// With --plot: the statistic columns to plot, comma separated, e.g. tyre.frontRight.Fz.dlc (default: each output's first statistic)
    #[arg(long, requires = "plot", value_delimiter = ',')]
    pub plot_y: Vec<String>,
}

/// `wheelroad sweep`.
pub fn run(a: &SweepArgs) -> Result<()> {
    let spec = Spec::read(&a.spec).map_err(anyhow::Error::msg)?;
    if let Some(p) = &a.out {
        check_output_file("--out", p)?;
    }
    // The journal of --out: the runs of an interrupted sweep (--resume), and this one's.
    let journal_path = a.out.as_deref().map(journal::path_for);
    let fingerprint = match &journal_path {
        Some(_) => {
            let text = std::fs::read_to_string(&a.spec)?;
            journal::fingerprint(&text, &spec).map_err(anyhow::Error::msg)?
        }
        None => String::new(),
    };
    let done = match &journal_path {
        Some(j) if j.exists() && a.resume => journal::read(j, &fingerprint).map_err(anyhow::Error::msg)?,
        Some(j) if j.exists() => bail!(
            "{} holds the runs of an interrupted sweep: give --resume to continue it, or remove it to start afresh",
            j.display()
        ),
        Some(j) if a.resume => {
            eprintln!(
                "--resume: there is no journal {}: nothing to resume, the sweep runs from the start",
                j.display()
            );
            HashMap::new()
        }
        _ => HashMap::new(),
    };
    let plot_y = match &a.plot {
        Some(p) => {
            plot::series::check_extension(p)?;
            check_output_file("--plot", p)?;
            plot_columns(&spec, a)?
        }
        None => Vec::new(),
    };
    if let Some(d) = &a.histories {
        // A resumed sweep's runs wrote their histories already.
        sweep::run::prepare_histories(&spec, d, !done.is_empty()).map_err(anyhow::Error::msg)?;
    }
    let jobs = match a.jobs {
        Some(0) => bail!("--jobs 0: give at least 1 worker thread"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let n = spec.run_count();
    let resumed = done.len();
    let journal = match &journal_path {
        Some(j) => Some(Journal::open(j, &fingerprint, j.exists()).map_err(anyhow::Error::msg)?),
        None => None,
    };
    let bar = progress::bar(n as u64, "{elapsed_precise} [{bar:40}] {pos}/{len} runs, ETA {eta}", true);
    progress::set(&bar, resumed as u64);
    let options = sweep::run::Options { jobs, histories: a.histories.as_deref(), done, journal: journal.as_ref() };
    let table = match sweep::run(&spec, &options, &|done| progress::set(&bar, done as u64)) {
        Ok(t) => t,
        Err(e) => {
            // The SPEC did not fit its target before any run: a journal without runs goes.
            if let (Some(j), 0) = (&journal_path, resumed) {
                let _ = std::fs::remove_file(j);
            }
            bail!("{}: {e}", a.spec.display());
        }
    };
    progress::clear(bar);
    if let Some(e) = journal.as_ref().and_then(Journal::failure) {
        eprintln!("warning: the journal could not be written ({e}); the table is whole, but an interrupted run could not have been resumed");
    }
    let csv = table.to_csv_string();
    match &a.out {
        Some(p) => {
            write_atomically(p, |tmp| Ok(std::fs::write(tmp, csv)?))?;
            if let Some(j) = &journal_path {
                drop(journal);
                std::fs::remove_file(j)
                    .map_err(|e| anyhow::anyhow!("cannot remove the journal {}: {e}", j.display()))?;
            }
            let from_journal =
                if resumed > 0 { format!(" ({resumed} of them from the journal)") } else { String::new() };
            eprintln!("{n} runs{from_journal} on {jobs} threads, {} failed: {}", table.errors(), p.display());
            if let Some(d) = &a.histories {
                eprintln!("time histories: {}", d.display());
            }
        }
        None => print!("{csv}"),
    }
    if let Some(p) = &a.plot {
        draw(&spec, &table, a.plot_x.as_deref(), &plot_y, p)?;
        eprintln!("plot: {}", p.display());
    }
    Ok(())
}

/// The statistic columns of `--plot-y` (or each output's first statistic), and `--plot-x`,
/// checked against the SPEC before any run.
fn plot_columns(spec: &Spec, a: &SweepArgs) -> Result<Vec<String>> {
    let stats = spec.stat_columns();
    if let Some(x) = &a.plot_x {
        if !spec.columns.iter().any(|c| c.name == *x) {
            let names: Vec<&str> = spec.columns.iter().map(|c| c.name.as_str()).collect();
            bail!("--plot-x {x}: not a parameter column of the sweep (they are: {})", names.join(", "));
        }
    }
    if a.plot_y.is_empty() {
        return Ok(spec.outputs.iter().map(|o| format!("{o}.{}", spec.statistics[0].name())).collect());
    }
    for y in &a.plot_y {
        if !stats.contains(y) {
            bail!("--plot-y {y}: not a statistic column of the sweep (they are: {})", stats.join(", "));
        }
    }
    Ok(a.plot_y.clone())
}

/// The figure of `table`: units from the FMU's model description or the study.
fn draw(spec: &Spec, table: &Table, x: Option<&str>, ys: &[String], path: &Path) -> Result<()> {
    let seed = spec.seeds.as_ref().map(|s| s.name.as_str());
    let Some(x) = x.map(str::to_owned).or_else(|| figure::default_x(table, seed)) else {
        bail!("--plot: no parameter takes two or more values in this sweep: nothing to plot over");
    };
    let (target, fmu) = match &spec.target {
        Target::Fmu(p) => {
            let fmu = wheelroad::master::open_fmu(p).map_err(|e| anyhow::anyhow!("$.fmu: {e}"))?;
            (p.file_name().map_or_else(|| p.display().to_string(), |n| n.to_string_lossy().into_owned()), Some(fmu))
        }
        Target::Study(st) => (format!("the {} study", st.name()), None),
    };
    let unit = |name: &str, output: bool| match (&spec.target, &fmu) {
        (_, Some(f)) => unit_of(f.model_description(), name),
        (Target::Study(st), None) if output => st.output_unit(name).to_owned(),
        (Target::Study(st), None) => st.parameter_unit(name).to_owned(),
        (Target::Fmu(_), None) => String::new(),
    };
    let param_unit = |name: &str| unit(name, false);
    let panels = ys
        .iter()
        .map(|y| figure::lines(table, &x, y, seed, &param_unit))
        .collect::<Result<Vec<_>, _>>()
        .map_err(anyhow::Error::msg)?;
    // A column `<output>.<statistic>` (spec.stat_columns' order) has the output's unit; DLC is 1.
    let columns = spec.stat_columns();
    let y_units: Vec<String> = ys
        .iter()
        .map(|y| {
            let j = columns.iter().position(|c| c == y).unwrap_or(0);
            let (o, s) = (&spec.outputs[j / spec.statistics.len()], &spec.statistics[j % spec.statistics.len()]);
            if *s == Statistic::Dlc {
                "1".to_owned()
            } else {
                unit(o, true)
            }
        })
        .collect();
    let over = match &spec.seeds {
        Some(s) if s.name != x && s.count >= 2 => {
            format!("; the mean over {} seeds ({}) and its 95 % confidence interval", s.count, s.name)
        }
        _ => String::new(),
    };
    let title = format!("{target}: {} runs, {} failed{over}", table.rows.len(), table.errors());
    write_atomically(path, |tmp| plot::sweep::plot(&panels, &param_unit(&x), &y_units, &title, tmp))
}
