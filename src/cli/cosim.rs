//! `wheelroad cosim SYSTEM.ssp`: runs an SSP system of coupled FMUs; with `--convergence`, the
//! coupling error against the communication step ([`wheelroad::master::convergence`]).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context as _, Result};
use clap::Args;
use wheelroad::master::convergence::{self as conv, algorithm_name, Convergence, ConvergenceOptions};
use wheelroad::master::cosim::{cosimulate, open_ssp, Algorithm, CosimOptions, SspSystem};
use wheelroad::master::{MasterError, Value};

use super::plot::{self, series};
use super::simulate::{check_output_file, start_value, unit_of, unknown, write_atomically};
use crate::cli::progress;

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
    /// Plot the recorded columns, one panel per unit (FILE.png or FILE.svg); with
    /// --convergence: the error plot's file (default DIR/convergence.png)
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Start value of a component's variable, Component.variable=VALUE (repeatable): replaces the
    /// SSD's parameter binding of it or adds one (numbers, enumeration item names, true/false)
    #[arg(long = "set", value_name = "COMPONENT.VAR=VALUE")]
    pub set: Vec<String>,
    /// Coupling error vs communication step: run Jacobi and Gauss–Seidel at each step [s]
    /// (comma separated) and compare with a fine Gauss–Seidel reference; writes DIR/convergence.csv
    /// and DIR/convergence.png and prints the fitted order (--record: the variables, default every
    /// connected Real output)
    #[arg(long, value_name = "H,...", value_delimiter = ',', allow_negative_numbers = true, conflicts_with_all = ["step", "algorithm"])]
    pub convergence: Vec<f64>,
    /// With --convergence: the reference's step [s] (default a quarter of the smallest step; every
    /// step must be a whole multiple of it)
    #[arg(long, value_name = "H", allow_negative_numbers = true, requires = "convergence")]
    pub reference_step: Option<f64>,
    /// With --convergence: the folder for convergence.csv and convergence.png
    #[arg(long, value_name = "DIR", default_value = "convergence", requires = "convergence")]
    pub out: PathBuf,
}

/// `--set Component.variable=VALUE` → (component, variable, typed value), checked against the
/// component's modelDescription (type, range, settable) as `wheelroad simulate --set` checks it.
fn binding(sys: &SspSystem, arg: &str) -> Result<(String, String, Value)> {
    let comps = &sys.ssd.components;
    let Some(i) = comps.iter().position(|c| arg.strip_prefix(c.name.as_str()).is_some_and(|r| r.starts_with('.')))
    else {
        bail!(
            "--set {arg:?}: expected Component.variable=VALUE with one of the components {}",
            comps.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
        );
    };
    let rest = &arg[comps[i].name.len() + 1..];
    let (var, value) = start_value(sys.fmus[i].model_description(), rest)
        .map_err(|e| anyhow!("component {} ({}): {e}", comps[i].name, comps[i].source))?;
    Ok((comps[i].name.clone(), var, value))
}

/// Opens the .ssp and applies the --set bindings.
fn open(ssp: &Path, sets: &[(String, String, Value)]) -> Result<SspSystem, MasterError> {
    let mut sys = open_ssp(ssp)?;
    for (c, v, x) in sets {
        sys.bind(c, v, x.clone())?;
    }
    Ok(sys)
}

/// The unit of `Component.variable` from that component's modelDescription ("" for none).
fn unit(sys: &SspSystem, column: &str) -> String {
    let (comp, var) = column.split_once('.').unwrap_or(("", column));
    sys.ssd
        .components
        .iter()
        .position(|k| k.name == comp)
        .map(|i| unit_of(sys.fmus[i].model_description(), var))
        .unwrap_or_default()
}

/// `wheelroad cosim SYSTEM.ssp`: an SSP system of coupled FMUs.
pub fn run(a: &CosimArgs) -> Result<()> {
    let (ssp, step, stop, rollback, record) = (a.ssp.as_path(), a.step, a.stop, a.rollback, a.record.clone());
    let (output, plot_path) = (a.output.as_deref(), a.plot.as_deref());
    if let Some(p) = plot_path {
        series::check_extension(p)?;
        check_output_file("--plot", p)?;
    }
    if let Some(p) = output {
        check_output_file("--output", p)?;
    }
    let algorithm = match a.algorithm.as_str() {
        "jacobi" => Algorithm::Jacobi,
        "gauss-seidel" | "gauss_seidel" | "gaussseidel" => Algorithm::GaussSeidel,
        other => bail!("unknown --algorithm {other:?}: give jacobi or gauss-seidel"),
    };
    let mut sys = open_ssp(ssp).context("cannot open the system")?; // its error names the file
    let sets = a.set.iter().map(|s| binding(&sys, s)).collect::<Result<Vec<_>>>()?;
    for (c, v, x) in &sets {
        sys.bind(c, v, x.clone())?;
    }
    if !a.convergence.is_empty() {
        return convergence(a, &sys, &sets);
    }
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
        let units: Vec<String> = r.columns[1..].iter().map(|c| unit(&sys, c)).collect();
        write_atomically(p, |tmp| series::plot(&r, &units, tmp))?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}

/// `wheelroad cosim SYSTEM.ssp --convergence H,...`: Jacobi and Gauss–Seidel at each step
/// against a fine Gauss–Seidel reference; the CSV, the log–log plot and a table of the fitted orders.
fn convergence(a: &CosimArgs, sys: &SspSystem, sets: &[(String, String, Value)]) -> Result<()> {
    if a.output.is_some() {
        bail!("--output is a single run's result; --convergence writes {}/convergence.csv", a.out.display());
    }
    // Unknown variables: the error names the value and the names close to it.
    for name in a.record.iter().filter(|n| !n.is_empty()) {
        if let Some((i, var)) = sys
            .ssd
            .components
            .iter()
            .enumerate()
            .find(|(_, c)| name.strip_prefix(c.name.as_str()).is_some_and(|r| r.starts_with('.')))
            .map(|(i, c)| (i, &name[c.name.len() + 1..]))
        {
            let md = sys.fmus[i].model_description();
            if md.variable_by_name(var).is_none() {
                bail!("--record {name}: component {}: {}", sys.ssd.components[i].name, unknown(md, var, |_| true));
            }
        }
        conv::check_variable(sys, name)?;
    }
    let reference = conv::check_steps(&a.convergence, a.reference_step)?;
    let o = ConvergenceOptions {
        steps: a.convergence.clone(),
        reference_step: Some(reference),
        stop: a.stop,
        record: a.record.iter().filter(|n| !n.is_empty()).cloned().collect(),
        rollback: a.rollback,
    };
    let csv_path = a.out.join("convergence.csv");
    let png_path = a.plot.clone().unwrap_or_else(|| a.out.join("convergence.png"));
    std::fs::create_dir_all(&a.out).with_context(|| format!("cannot create {}", a.out.display()))?;
    let runs = 2 * a.convergence.len() + 1;
    let bar = progress::bar(runs as u64, "{bar:40} {pos}/{len} cosim runs, {elapsed} (eta {eta})", true);
    let ssp = a.ssp.as_path();
    let t0 = std::time::Instant::now();
    let c = conv::convergence(&|| open(ssp, sets), &o, &|k| progress::set(&bar, k as u64))
        .with_context(|| format!("convergence study of {} failed", ssp.display()))?;
    progress::clear(bar);
    let wall = t0.elapsed().as_secs_f64();
    let units: Vec<String> = c.variables.iter().map(|v| unit(sys, v)).collect();
    write_atomically(&csv_path, |tmp| Ok(std::fs::write(tmp, csv(&c, &units))?))?;
    let name = if sys.ssd.name.is_empty() { ssp.display().to_string() } else { sys.ssd.name.clone() };
    write_atomically(&png_path, |tmp| plot::convergence::plot(&c, &units, &name, tmp))?;
    print!("{}", table(&c, &units, &name, runs, wall));
    eprintln!("wrote {} and {}", csv_path.display(), png_path.display());
    Ok(())
}

/// convergence.csv: one row per (step, algorithm, variable), errors in the variable's unit.
fn csv(c: &Convergence, units: &[String]) -> String {
    let mut s = String::from("step [s],algorithm,variable,unit,max error [unit],RMS error [unit],points\n");
    for r in &c.rows {
        let u = c.variables.iter().position(|v| *v == r.variable).map_or("", |i| units[i].as_str());
        let _ = writeln!(
            s,
            "{},{},{},{},{:e},{:e},{}",
            r.step,
            algorithm_name(r.algorithm),
            r.variable,
            u,
            r.max,
            r.rms,
            r.points
        );
    }
    s
}

/// The printed summary: the largest error per step and the fitted orders.
fn table(c: &Convergence, units: &[String], name: &str, runs: usize, wall: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{name}: Jacobi and Gauss–Seidel against Gauss–Seidel at {} s, t = {} … {} s ({runs} runs, {wall:.1} s wall)",
        c.reference_step, c.start, c.stop
    );
    let _ = writeln!(
        s,
        "largest |y_H − y_ref| over the common communication points; order: slope of ln e over ln H (of the RMS error in brackets)"
    );
    let w = c.variables.iter().map(|v| v.len()).max().unwrap_or(8).max(8);
    let wu = units.iter().map(|u| u.chars().count()).max().unwrap_or(4).max(4);
    let _ = write!(s, "{:<w$}  {:<wu$}  {:<12}", "variable", "unit", "algorithm");
    for h in &c.steps {
        let _ = write!(s, " {:>11}", format!("H = {h} s"));
    }
    let _ = writeln!(s, "  {:>13}", "order");
    for o in &c.orders {
        let u = c.variables.iter().position(|v| *v == o.variable).map_or("", |i| units[i].as_str());
        let _ = write!(s, "{:<w$}  {:<wu$}  {:<12}", o.variable, u, algorithm_name(o.algorithm));
        for &h in &c.steps {
            let e = c.row(h, o.algorithm, &o.variable).map_or(f64::NAN, |r| r.max);
            let _ = write!(s, " {:>11}", sig3(e));
        }
        let _ = writeln!(s, "  {:>5.2} ({:.2})", o.of_max, o.of_rms);
    }
    s
}

/// Three significant figures: fixed between 0.001 and 10⁵, else in exponent form.
fn sig3(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let m = x.abs().log10().floor();
    if (-3.0..5.0).contains(&m) {
        format!("{x:.*}", (2.0 - m).max(0.0) as usize)
    } else {
        format!("{x:.2e}")
    }
}
