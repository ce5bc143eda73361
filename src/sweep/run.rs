//! Running a sweep: every case of a [`Spec`] on a rayon pool of `jobs`
//! threads, each run independent (its own FMU instance or study model, its
//! seed from the SPEC), so the table does not depend on `jobs`.
//!
//! - FMU: through the bundled master ([`crate::master::simulate`], fmpy's
//!   `simulate_fmu` semantics); the .fmu is unpacked and its library loaded
//!   at most once per worker thread (a pool of opened FMUs, each used by one
//!   thread at a time: a separate copy of the library per worker, so an FMU
//!   with global state or `canBeInstantiatedOnlyOncePerProcess` runs too), and
//!   every run instantiates it afresh;
//! - studies: the library's `study::pavement::run_class` (one class and seed
//!   a run) and `study::obstacle::run` (one obstacle a run).
//!
//! A failed run (a refused parameter, fmi2Error, a panic in a study) is a
//! row with its error and no statistics; the sweep goes on.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use rayon::prelude::*;

use super::spec::{Case, Param, Spec, Study, Target};
use super::stats;
use crate::master::md::{VarType, Variability};
use crate::master::{open_fmu, simulate, Fmu, SimOptions, Value};

/// One row of the result table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub case: Case,
    /// The statistics (order of [`Table::stats`]) or the run's error.
    pub result: Result<Vec<f64>, String>,
}

/// The result of a sweep: one row per run, in run order.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The parameter columns.
    pub params: Vec<String>,
    /// The statistic columns (`<output>.<statistic>`).
    pub stats: Vec<String>,
    pub rows: Vec<Row>,
}

/// A CSV field: quoted (with `"` doubled) when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

impl Table {
    /// The header: `run`, the parameters, the statistics, `error`.
    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["run".to_owned()];
        h.extend(self.params.iter().cloned());
        h.extend(self.stats.iter().cloned());
        h.push("error".to_owned());
        h
    }

    /// CSV text (docs/sweep.md "The table"): the header, then one line per
    /// run: its number, the parameters (integers as integers, other numbers
    /// in Rust's shortest round-trip form, empty when the case does not set
    /// it), the statistics in shortest round-trip form (`NaN` without
    /// samples; empty on an error row), the error (empty when the run
    /// succeeded). Every line ends with '\n'.
    pub fn to_csv_string(&self) -> String {
        let mut s = self.header().iter().map(|h| csv_field(h)).collect::<Vec<_>>().join(",");
        s.push('\n');
        for r in &self.rows {
            let mut f = vec![r.case.index.to_string()];
            f.extend(r.case.values.iter().map(|v| v.as_ref().map_or(String::new(), |p| csv_field(&p.to_string()))));
            match &r.result {
                Ok(v) => {
                    f.extend(v.iter().map(|x| format!("{x:?}")));
                    f.push(String::new());
                }
                Err(e) => {
                    f.extend(std::iter::repeat_n(String::new(), self.stats.len()));
                    f.push(csv_field(e));
                }
            }
            s.push_str(&f.join(","));
            s.push('\n');
        }
        s
    }

    /// The number of error rows.
    pub fn errors(&self) -> usize {
        self.rows.iter().filter(|r| r.result.is_err()).count()
    }
}

/// Checks the SPEC's names against the FMU's model description: every
/// parameter a non-constant variable, every output a variable that is not a
/// String.
pub fn check_fmu(spec: &Spec, fmu: &Fmu) -> Result<(), String> {
    let md = fmu.model_description();
    let params: Vec<&str> =
        md.model_variables.iter().filter(|v| v.variability != Variability::Constant).map(|v| v.name.as_str()).collect();
    let outputs: Vec<String> =
        md.model_variables.iter().filter(|v| v.var_type != VarType::String).map(|v| v.name.clone()).collect();
    spec.check_names(&params, &outputs, &format!("the FMU {}", md.model_name))
}

fn value(p: &Param) -> Value {
    match p {
        Param::Int(i) => i32::try_from(*i).map(Value::Integer).unwrap_or(Value::Real(*i as f64)),
        Param::Num(x) => Value::Real(*x),
        Param::Bool(b) => Value::Boolean(*b),
        Param::Text(s) => Value::String(s.clone()),
    }
}

/// The statistics of each output, from samples at t >= from.
fn reduce(spec: &Spec, time: &[f64], columns: &[Vec<f64>]) -> Vec<f64> {
    let from = spec.from.unwrap_or(f64::NEG_INFINITY);
    let first = time.partition_point(|&t| t < from);
    columns.iter().flat_map(|c| stats::compute(&c[first.min(c.len())..], &spec.statistics)).collect()
}

fn run_fmu(spec: &Spec, case: &Case, fmu: &Fmu) -> Result<Vec<f64>, String> {
    let o = SimOptions {
        start: spec.start,
        stop: spec.stop,
        step: spec.step,
        start_values: spec.assignments(case).into_iter().map(|(n, p)| (n.to_owned(), value(p))).collect(),
        record: spec.outputs.clone(),
        instance_name: Some(format!("run{}", case.index)),
        ..Default::default()
    };
    let r = simulate(fmu, &o).map_err(|e| e.to_string())?;
    let time = r.column("time").ok_or("no time column")?;
    let cols = spec
        .outputs
        .iter()
        .map(|n| r.column(n).ok_or_else(|| format!("{n} was not recorded")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(reduce(spec, &time, &cols))
}

fn number(name: &str, p: &Param, unit: &str) -> Result<f64, String> {
    p.as_f64().ok_or_else(|| format!("parameter {name}: {p:?} is not a number [{unit}]"))
}

fn integer(name: &str, p: &Param) -> Result<i64, String> {
    match p {
        Param::Int(i) => Ok(*i),
        Param::Num(x) if x.fract() == 0.0 && x.abs() < 9e15 => Ok(*x as i64),
        _ => Err(format!("parameter {name}: {p} is not an integer")),
    }
}

fn boolean(name: &str, p: &Param) -> Result<bool, String> {
    match p {
        Param::Bool(b) => Ok(*b),
        _ => Err(format!("parameter {name}: {p} is not true or false")),
    }
}

fn text<'a>(name: &str, p: &'a Param) -> Result<&'a str, String> {
    match p {
        Param::Text(s) => Ok(s),
        _ => Err(format!("parameter {name}: {p} is not a name (give a string)")),
    }
}

fn run_pavement(spec: &Spec, case: &Case) -> Result<Vec<f64>, String> {
    use crate::study::pavement::{run_class, Config};
    let mut cfg = Config { record: true, ..Default::default() };
    let mut class = None;
    for (n, p) in spec.assignments(case) {
        match n {
            "class" => {
                let c = crate::study::pavement::parse_classes(text(n, p)?)?;
                if c.len() != 1 {
                    return Err(format!("parameter class: {p} is not one ISO 8608 class (a run is one class)"));
                }
                class = Some(c[0]);
            }
            "speed" => cfg.speed_kmh = number(n, p, "km/h")?,
            "seed" => {
                cfg.seed = u64::try_from(integer(n, p)?).map_err(|_| format!("parameter seed: {p} must be >= 0"))?
            }
            "bilateral" => cfg.bilateral = boolean(n, p)?,
            "contactLength" => cfg.contact_length = number(n, p, "m")?,
            "dx" => cfg.dx = number(n, p, "m")?,
            "samples" => {
                cfg.samples =
                    usize::try_from(integer(n, p)?).map_err(|_| format!("parameter samples: {p} must be >= 0"))?
            }
            "solverStep" => cfg.solver_step = number(n, p, "s")?,
            _ => return Err(format!("the study pavement-load has no parameter {n:?}")),
        }
    }
    let class = class.ok_or("parameter class (the ISO 8608 class A–H of the run) is not given")?;
    cfg.classes = vec![class];
    let r = run_class(&cfg, class, &mut |_, _| {})?;
    let h = r.history.ok_or("the study kept no history")?;
    let tyres = crate::vehicle::tatra815::TYRES;
    let cols = spec
        .outputs
        .iter()
        .map(|o| {
            let j = tyres.iter().position(|t| format!("{t}.Fz") == *o).ok_or_else(|| format!("no output {o}"))?;
            Ok(h.force.iter().map(|f| f[j]).collect())
        })
        .collect::<Result<Vec<Vec<f64>>, String>>()?;
    Ok(reduce(spec, &h.time, &cols))
}

fn run_obstacle(spec: &Spec, case: &Case) -> Result<Vec<f64>, String> {
    use crate::study::obstacle::{run, Config, Gear, Obstacle, COLUMNS};
    let a = spec.assignments(case);
    let name = a.iter().find(|(n, _)| *n == "obstacle").ok_or("parameter obstacle (ramp-up, step, …) is not given")?;
    let mut cfg = Config::new(Obstacle::parse(text("obstacle", name.1)?)?);
    for (n, p) in a {
        match n {
            "obstacle" => {}
            "height" => cfg.height = Some(number(n, p, "m")?),
            "length" => cfg.length = Some(number(n, p, "m")?),
            "speed" => cfg.speed_kmh = number(n, p, "km/h")?,
            "gear" => {
                cfg.gear = match p {
                    Param::Text(s) if s == "3rd" || s == "third" => Gear::Third,
                    Param::Text(s) if s == "5th" || s == "fifth" => Gear::Fifth,
                    _ => Gear::Ratio(
                        p.as_f64()
                            .ok_or_else(|| format!("parameter gear: {p} is not 3rd, 5th or a ratio (a number)"))?,
                    ),
                }
            }
            "mass" => cfg.mass = Some(number(n, p, "kg")?),
            "torque" => cfg.torque = number(n, p, "N·m")?,
            _ => return Err(format!("the study obstacle has no parameter {n:?}")),
        }
    }
    let r = run(&cfg, &mut |_, _| {})?;
    let time: Vec<f64> = r.history.rows.iter().map(|row| row[0]).collect();
    let cols = spec
        .outputs
        .iter()
        .map(|o| {
            let j = COLUMNS.iter().position(|c| c == o).ok_or_else(|| format!("no output {o}"))?;
            Ok(r.history.rows.iter().map(|row| row[j]).collect())
        })
        .collect::<Result<Vec<Vec<f64>>, String>>()?;
    Ok(reduce(spec, &time, &cols))
}

/// One run of a study SPEC (one arm per [`Study`]).
fn run_study(study: Study, spec: &Spec, case: &Case) -> Result<Vec<f64>, String> {
    match study {
        Study::PavementLoad => run_pavement(spec, case),
        Study::Obstacle => run_obstacle(spec, case),
    }
}

fn one_line(e: String) -> String {
    e.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

/// Runs every case of `spec` on `jobs` threads (0: one per core);
/// `on_done(n)` is called with the number of finished runs after each run.
/// Errors: the SPEC does not fit its target (an unknown variable, an .fmu
/// that does not open); a failed run is a row, not an error.
pub fn run(spec: &Spec, jobs: usize, on_done: &(dyn Fn(usize) + Sync)) -> Result<Table, String> {
    let pool_fmus: Mutex<Vec<Fmu>> = Mutex::new(Vec::new());
    if let Target::Fmu(path) = &spec.target {
        let fmu = open_fmu(path).map_err(|e| format!("$.fmu: {e}"))?; // the error names the file
        check_fmu(spec, &fmu)?;
        if let Ok(mut p) = pool_fmus.lock() {
            p.push(fmu);
        }
    }
    let threads = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| format!("cannot start {jobs} worker threads: {e}"))?;
    let done = AtomicUsize::new(0);
    let cases = spec.cases();
    let one = |case: &Case| -> Result<Vec<f64>, String> {
        match &spec.target {
            Target::Study(s) => run_study(*s, spec, case),
            Target::Fmu(path) => {
                let taken = pool_fmus.lock().ok().and_then(|mut p| p.pop());
                let fmu = match taken {
                    Some(f) => f,
                    None => open_fmu(path).map_err(|e| format!("{}: {e}", path.display()))?,
                };
                let r = run_fmu(spec, case, &fmu);
                if let Ok(mut p) = pool_fmus.lock() {
                    p.push(fmu);
                }
                r
            }
        }
    };
    let rows: Vec<Row> = threads.install(|| {
        cases
            .into_par_iter()
            .with_max_len(1)
            .map(|case| {
                let result = match catch_unwind(AssertUnwindSafe(|| one(&case))) {
                    Ok(r) => r.map_err(one_line),
                    Err(p) => {
                        let msg = p
                            .downcast_ref::<&str>()
                            .map(|s| s.to_string())
                            .or_else(|| p.downcast_ref::<String>().cloned())
                            .unwrap_or_else(|| "a panic".into());
                        Err(format!("the run panicked: {msg}"))
                    }
                };
                on_done(done.fetch_add(1, Ordering::Relaxed) + 1);
                Row { case, result }
            })
            .collect()
    });
    Ok(Table { params: spec.columns.iter().map(|c| c.name.clone()).collect(), stats: spec.stat_columns(), rows })
}
