//! The coupling error against the communication step: an SSP system run with Jacobi and with
//! Gauss–Seidel at each of several communication steps H, each run compared with a reference,
//! Gauss–Seidel at a step h_ref that divides every H (`wheelroad cosim --convergence`,
//! docs/simulate-cosim.md).
//!
//! The error of a recorded variable y in a run at step H is taken over the communication points
//! t_n = t_0 + n·H the run shares with the reference (t_n = t_0 + n·k·h_ref, k = H / h_ref):
//!
//! ```text
//! e_max(H) = max_n |y_H(t_n) − y_ref(t_n)|
//! e_rms(H) = sqrt( (1/N) Σ_n (y_H(t_n) − y_ref(t_n))² )      (N points, t_0 included)
//! ```
//!
//! With the inputs held constant over a step (zero-order hold), both couplings are first-order
//! methods in H (Kübler & Schiehlen 2000, "Two methods of simulator coupling", Math. Comput. Model.
//! Dyn. Syst. 6(2); Arnold, Clauß & Schierz 2013, "Error analysis and error estimates for
//! co-simulation in FMI for model exchange and co-simulation V2.0", Arch. Mech. Eng. 60(1)):
//! e ≈ C·H^p with p = 1. The observed order p is the least-squares slope of ln e against ln H
//! over the steps:
//!
//! ```text
//! p = Σ (ln H_i − m_H)(ln e_i − m_e) / Σ (ln H_i − m_H)²     (m: the means over the steps)
//! ```
//!
//! The reference has an error of its own, about C·h_ref, that each e(H) carries: for a
//! Gauss–Seidel run against the Gauss–Seidel reference the measured error is about C·(H − h_ref),
//! so with the default h_ref = H_min / 4 over a decade of steps the fitted order of a first-order
//! method comes out up to about 0.1 high (ln(9.75/0.75)/ln 10 = 1.11); a smaller
//! `--reference-step` takes that out.

use rayon::prelude::*;

use super::cosim::{cosimulate, Algorithm, CosimOptions, SspSystem};
use super::error::MasterError;
use super::md::{Causality, VarType};
use super::simulate::SimResult;

/// What to run: the communication steps, the reference step and the variables.
#[derive(Debug, Clone, Default)]
pub struct ConvergenceOptions {
    /// Communication steps H [s], each a whole multiple of the reference step.
    pub steps: Vec<f64>,
    /// The reference's step h_ref [s]; None: a quarter of the smallest step.
    pub reference_step: Option<f64>,
    /// Default: the SSD's DefaultExperiment.
    pub stop: Option<f64>,
    /// `Component.variable` to compare; empty: [`default_variables`].
    pub record: Vec<String>,
    /// Every run (the reference too) with rollback on fmi2Discard.
    pub rollback: bool,
}

/// The error of one variable in one run.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorRow {
    /// The communication step H [s].
    pub step: f64,
    pub algorithm: Algorithm,
    /// `Component.variable`.
    pub variable: String,
    /// The largest |y_H − y_ref| over the common points, in the variable's unit.
    pub max: f64,
    /// The RMS of y_H − y_ref over the common points, in the variable's unit.
    pub rms: f64,
    /// How many communication points were compared.
    pub points: usize,
}

/// The fitted order of one (algorithm, variable) over the steps.
#[derive(Debug, Clone, PartialEq)]
pub struct Order {
    pub algorithm: Algorithm,
    pub variable: String,
    /// The slope of ln e_max against ln H (NaN when an error is 0 or fewer than two steps).
    pub of_max: f64,
    /// The slope of ln e_rms against ln H.
    pub of_rms: f64,
}

/// The result: every (step, algorithm, variable) and the fitted orders.
#[derive(Debug, Clone)]
pub struct Convergence {
    /// The steps in increasing order [s].
    pub steps: Vec<f64>,
    pub reference_step: f64,
    pub start: f64,
    pub stop: f64,
    pub variables: Vec<String>,
    /// Ordered by step, then algorithm (Jacobi first), then variable.
    pub rows: Vec<ErrorRow>,
    /// Ordered by algorithm, then variable.
    pub orders: Vec<Order>,
}

impl Convergence {
    /// The row of (step, algorithm, variable).
    pub fn row(&self, step: f64, algorithm: Algorithm, variable: &str) -> Option<&ErrorRow> {
        self.rows.iter().find(|r| r.step == step && r.algorithm == algorithm && r.variable == variable)
    }
}

/// The name `wheelroad cosim --algorithm` takes for `a`.
pub fn algorithm_name(a: Algorithm) -> &'static str {
    match a {
        Algorithm::Jacobi => "jacobi",
        Algorithm::GaussSeidel => "gauss-seidel",
    }
}

/// What a user compares by default: every connected Real output (the values the coupling
/// passes, so the ones its error lives in), each once, in connection order.
pub fn default_variables(sys: &SspSystem) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for k in &sys.ssd.connections {
        let Some(i) = sys.ssd.components.iter().position(|c| c.name == k.start_element) else { continue };
        let md = sys.fmus[i].model_description();
        let real = md.variable_by_name(&k.start_connector).is_some_and(|v| v.var_type == VarType::Real);
        let name = format!("{}.{}", k.start_element, k.start_connector);
        if real && !out.contains(&name) {
            out.push(name);
        }
    }
    out
}

/// Checks a `Component.variable` of `sys`: the component and the variable exist and it is a number.
pub fn check_variable(sys: &SspSystem, name: &str) -> Result<(), MasterError> {
    let comps = &sys.ssd.components;
    let Some((i, var)) = comps
        .iter()
        .enumerate()
        .filter(|(_, c)| name.strip_prefix(c.name.as_str()).is_some_and(|r| r.starts_with('.')))
        .map(|(i, c)| (i, &name[c.name.len() + 1..]))
        .next()
    else {
        return Err(MasterError::Argument(format!(
            "--record {name:?}: no such component (give Component.variable; components: {})",
            comps.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
        )));
    };
    let md = sys.fmus[i].model_description();
    match md.variable_by_name(var) {
        None => {
            let outputs: Vec<&str> = md
                .model_variables
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .map(|v| v.name.as_str())
                .take(12)
                .collect();
            Err(MasterError::Argument(format!(
                "--record {name:?}: component {:?} ({}) has no variable {var:?} (its outputs: {}{})",
                comps[i].name,
                comps[i].source,
                outputs.join(", "),
                if outputs.len() == 12 { ", …" } else { "" }
            )))
        }
        Some(v) if v.var_type == VarType::String => {
            Err(MasterError::Argument(format!("--record {name:?}: a String variable has no error to measure")))
        }
        Some(_) => Ok(()),
    }
}

/// Checks the steps and returns the reference step: every step finite and positive, the
/// reference smaller than the smallest step and each step a whole multiple of it.
pub fn check_steps(steps: &[f64], reference: Option<f64>) -> Result<f64, MasterError> {
    let arg = |m: String| MasterError::Argument(m);
    if steps.len() < 2 {
        return Err(arg(format!(
            "--convergence needs at least two communication steps to fit an order (given: {})",
            steps.iter().map(|h| format!("{h} s")).collect::<Vec<_>>().join(", ")
        )));
    }
    for &h in steps {
        if !(h.is_finite() && h > 0.0) {
            return Err(arg(format!("--convergence: step {h} s must be a positive number of seconds")));
        }
    }
    for (i, &h) in steps.iter().enumerate() {
        if steps[..i].contains(&h) {
            return Err(arg(format!("--convergence: step {h} s is given twice")));
        }
    }
    let smallest = steps.iter().copied().fold(f64::INFINITY, f64::min);
    let href = reference.unwrap_or(smallest / 4.0);
    if !(href.is_finite() && href > 0.0) {
        return Err(arg(format!("--reference-step {href} s must be a positive number of seconds")));
    }
    if href >= smallest {
        return Err(arg(format!(
            "--reference-step {href} s must be smaller than the smallest communication step {smallest} s"
        )));
    }
    for &h in steps {
        let k = h / href;
        if (k - k.round()).abs() > 1e-6 * k {
            return Err(arg(format!(
                "--convergence: step {h} s is not a whole multiple of the reference step {href} s ({h} / {href} = {k})"
            )));
        }
    }
    Ok(href)
}

/// The least-squares slope of ln y against ln x (NaN when a value is not positive or fewer than two).
pub fn fitted_order(x: &[f64], y: &[f64]) -> f64 {
    if x.len() < 2 || x.len() != y.len() || x.iter().chain(y).any(|v| !(v.is_finite() && *v > 0.0)) {
        return f64::NAN;
    }
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxx: f64 = lx.iter().map(|a| (a - mx).powi(2)).sum();
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    if sxx > 0.0 {
        sxy / sxx
    } else {
        f64::NAN
    }
}

/// The errors of `run` against `reference` for every column but time, over the rows whose time
/// is a reference communication point.
fn errors(run: &SimResult, reference: &SimResult, start: f64, href: f64) -> Vec<(f64, f64, usize)> {
    let ncol = run.columns.len() - 1;
    let (mut max, mut sq, mut n) = (vec![0.0f64; ncol], vec![0.0f64; ncol], 0usize);
    for row in &run.rows {
        let t = row[0];
        let j = ((t - start) / href).round();
        if j < 0.0 || j as usize >= reference.rows.len() {
            continue;
        }
        let r = &reference.rows[j as usize];
        if (r[0] - t).abs() > 1e-6 * href {
            continue;
        }
        n += 1;
        for c in 0..ncol {
            let d = (row[c + 1] - r[c + 1]).abs();
            max[c] = if d.is_nan() { f64::NAN } else { max[c].max(d) };
            sq[c] += d * d;
        }
    }
    (0..ncol).map(|c| (max[c], (sq[c] / n.max(1) as f64).sqrt(), n)).collect()
}

/// Runs the study. `open` gives a freshly opened system for each run (the runs go on rayon's
/// pool, each with its own unpacked FMUs, so FMUs need not be thread-safe across instances);
/// `on_done(k)` is called after the k-th finished run of 2·steps + 1.
pub fn convergence(
    open: &(dyn Fn() -> Result<SspSystem, MasterError> + Sync),
    o: &ConvergenceOptions,
    on_done: &(dyn Fn(usize) + Sync),
) -> Result<Convergence, MasterError> {
    let href = check_steps(&o.steps, o.reference_step)?;
    let mut steps = o.steps.clone();
    steps.sort_by(f64::total_cmp);
    let sys = open()?;
    let variables = if o.record.is_empty() { default_variables(&sys) } else { o.record.clone() };
    if variables.is_empty() {
        return Err(MasterError::Argument(
            "the system has no connected Real output to compare: give --record Component.variable,...".into(),
        ));
    }
    for v in &variables {
        check_variable(&sys, v)?;
    }
    let start = sys.ssd.start_time.unwrap_or(0.0);
    let stop = o
        .stop
        .or(sys.ssd.stop_time)
        .ok_or_else(|| MasterError::Argument("no --stop given and the SSD has no DefaultExperiment stopTime".into()))?;
    if !(stop.is_finite() && stop > start) {
        return Err(MasterError::Argument(format!("--stop {stop} s must be after the start time {start} s")));
    }
    if steps[steps.len() - 1] > stop - start {
        return Err(MasterError::Argument(format!(
            "--convergence: step {} s is longer than the run ({start} … {stop} s)",
            steps[steps.len() - 1]
        )));
    }
    drop(sys);
    let algorithms = [Algorithm::Jacobi, Algorithm::GaussSeidel];
    let mut runs: Vec<(f64, Algorithm)> = vec![(href, Algorithm::GaussSeidel)];
    runs.extend(steps.iter().flat_map(|&h| algorithms.map(|a| (h, a))));
    let done = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<SimResult> = runs
        .par_iter()
        .with_max_len(1)
        .map(|&(step, algorithm)| {
            let sys = open()?;
            let opts = CosimOptions {
                step,
                stop: Some(stop),
                algorithm,
                rollback: o.rollback,
                record: variables.clone(),
                ..Default::default()
            };
            let r = cosimulate(&sys, &opts).map_err(|e| {
                MasterError::Simulation(format!("the run with {} at {step} s: {e}", algorithm_name(algorithm)))
            });
            on_done(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
            r
        })
        .collect::<Result<_, _>>()?;
    let reference = &results[0];
    let mut rows = Vec::new();
    for ((step, algorithm), r) in runs.iter().zip(&results).skip(1) {
        for (variable, (max, rms, points)) in variables.iter().zip(errors(r, reference, start, href)) {
            rows.push(ErrorRow { step: *step, algorithm: *algorithm, variable: variable.clone(), max, rms, points });
        }
    }
    let mut orders = Vec::new();
    for a in algorithms {
        for v in &variables {
            let of: Vec<&ErrorRow> = rows.iter().filter(|r| r.algorithm == a && &r.variable == v).collect();
            let h: Vec<f64> = of.iter().map(|r| r.step).collect();
            orders.push(Order {
                algorithm: a,
                variable: v.clone(),
                of_max: fitted_order(&h, &of.iter().map(|r| r.max).collect::<Vec<_>>()),
                of_rms: fitted_order(&h, &of.iter().map(|r| r.rms).collect::<Vec<_>>()),
            });
        }
    }
    Ok(Convergence { steps, reference_step: href, start, stop, variables, rows, orders })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fitted_order_of_a_power_law_is_its_exponent() {
        let h = [1e-3, 2e-3, 5e-3, 1e-2];
        let e1: Vec<f64> = h.iter().map(|x| 3.0 * x).collect();
        let e2: Vec<f64> = h.iter().map(|x| 0.5 * x * x).collect();
        assert!((fitted_order(&h, &e1) - 1.0).abs() < 1e-12);
        assert!((fitted_order(&h, &e2) - 2.0).abs() < 1e-12);
        assert!(fitted_order(&h, &[1.0, 0.0, 1.0, 2.0]).is_nan());
        assert!(fitted_order(&h[..1], &e1[..1]).is_nan());
    }

    #[test]
    fn steps_are_checked_against_the_reference() {
        assert_eq!(check_steps(&[1e-3, 2e-3], None).unwrap(), 2.5e-4);
        assert_eq!(check_steps(&[0.01, 0.005], Some(1e-3)).unwrap(), 1e-3);
        let e = check_steps(&[2e-3, 2.5e-3], Some(1e-3)).unwrap_err().to_string();
        assert!(e.contains("0.0025 s") && e.contains("0.001 s") && e.contains("multiple"), "{e}");
        let e = check_steps(&[1e-3, -2e-3], None).unwrap_err().to_string();
        assert!(e.contains("-0.002 s"), "{e}");
        let e = check_steps(&[1e-3, 2e-3], Some(1e-3)).unwrap_err().to_string();
        assert!(e.contains("--reference-step 0.001 s") && e.contains("smaller"), "{e}");
        let e = check_steps(&[1e-3], None).unwrap_err().to_string();
        assert!(e.contains("two"), "{e}");
        assert!(check_steps(&[1e-3, 1e-3], None).unwrap_err().to_string().contains("twice"));
    }
}
