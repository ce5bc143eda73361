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
//!   a run), `study::obstacle::run` (one obstacle a run) and
//!   `study::braking::run` (one stop a run).
//!
//! A failed run (a refused parameter, fmi2Error, a panic in a study) is a
//! row with its error and no statistics; the sweep goes on. With a histories
//! folder every successful run also writes its time history there.

use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use rayon::prelude::*;

use super::journal::{Journal, Outcome};
use super::spec::{Case, Param, Spec, Study, Target};
use super::stats;
use crate::master::csv::{ColumnKind, CsvWriter};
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

/// One output of a run: its samples at the run's sample times, or one figure of the run
/// (the braking study's stopping distance, …).
enum Series {
    History(Vec<f64>),
    Figure(f64),
}

/// What a run gives: the sample times and one [`Series`] per SPEC output (in
/// `spec.outputs`' order), with the CSV kind of each output.
struct Signals {
    /// The sample times [s].
    time: Vec<f64>,
    outputs: Vec<Series>,
    /// How each output is written into a history file (an FMU's Integers and Booleans as integers).
    kinds: Vec<ColumnKind>,
}

impl Signals {
    /// Signals whose outputs are all histories written as Reals (a study's).
    fn real(time: Vec<f64>, columns: Vec<Vec<f64>>) -> Signals {
        let kinds = vec![ColumnKind::Real; columns.len()];
        Signals { time, outputs: columns.into_iter().map(Series::History).collect(), kinds }
    }

    /// The statistics of each output: of a history over its samples at t >= from, of a figure
    /// over that one value.
    fn reduce(&self, spec: &Spec) -> Vec<f64> {
        let from = spec.from.unwrap_or(f64::NEG_INFINITY);
        let first = self.time.partition_point(|&t| t < from);
        self.outputs
            .iter()
            .flat_map(|o| match o {
                Series::History(c) => stats::compute(&c[first.min(c.len())..], &spec.statistics),
                Series::Figure(x) => stats::compute(&[*x], &spec.statistics),
            })
            .collect()
    }

    /// The time-history file of the run (docs/sweep.md, "--histories"): `time` and every
    /// history output at every sample, as `wheelroad simulate --output` writes them; written
    /// to a temporary file beside `path` and renamed, so a file that is there is whole.
    fn write(&self, spec: &Spec, path: &Path) -> Result<(), String> {
        let mut names = vec!["time".to_owned()];
        let mut kinds = vec![ColumnKind::Real];
        let mut cols = Vec::new();
        for ((name, o), k) in spec.outputs.iter().zip(&self.outputs).zip(&self.kinds) {
            if let Series::History(c) = o {
                names.push(name.clone());
                kinds.push(*k);
                cols.push(c);
            }
        }
        let tmp = path.with_extension("csv.part");
        let err = |e: std::io::Error| format!("cannot write the run's history {}: {e}", path.display());
        let file = std::fs::File::create(&tmp).map_err(err)?;
        let mut w = CsvWriter::new(file, &names, &kinds).map_err(err)?;
        let mut row = vec![0.0; names.len()];
        for (i, &t) in self.time.iter().enumerate() {
            row[0] = t;
            for (r, c) in row[1..].iter_mut().zip(&cols) {
                *r = c.get(i).copied().unwrap_or(f64::NAN);
            }
            w.row(&row).map_err(err)?;
        }
        w.finish().map_err(err)?;
        std::fs::rename(&tmp, path).map_err(err)
    }
}

fn run_fmu(spec: &Spec, case: &Case, fmu: &Fmu) -> Result<Signals, String> {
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
    let (mut outputs, mut kinds) = (Vec::new(), Vec::new());
    for n in &spec.outputs {
        let j = r.columns.iter().position(|c| c == n).ok_or_else(|| format!("{n} was not recorded"))?;
        outputs.push(Series::History(r.rows.iter().map(|row| row[j]).collect()));
        kinds.push(r.kinds[j]);
    }
    Ok(Signals { time, outputs, kinds })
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

fn run_pavement(spec: &Spec, case: &Case) -> Result<Signals, String> {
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
            "integrator" => cfg.integrator = text(n, p)?.to_owned(),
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
    Ok(Signals::real(h.time, cols))
}

fn run_obstacle(spec: &Spec, case: &Case) -> Result<Signals, String> {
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
    Ok(Signals::real(time, cols))
}

/// One stop of the braking study (`study::braking::run`; `wheelroad braking`'s flags as
/// parameters): the columns of `wheelroad braking --out` as histories over the time from brake
/// onset, the figures of `wheelroad braking --json` as one value each.
fn run_braking(spec: &Spec, case: &Case) -> Result<Signals, String> {
    use super::spec::BRAKING_FIGURES;
    use crate::road::iso8608::RoadClass;
    use crate::study::braking::{law_of_name, run, Config, RoadKind, COLUMNS};
    let mut c = Config::default();
    let (mut surface, mut unevenness, mut path_const, mut class) = (None, None, None, None);
    for (n, p) in spec.assignments(case) {
        match n {
            "speed" => c.speed_kmh = number(n, p, "km/h")?,
            "surface" => surface = Some(text(n, p)?),
            "unevenness" => unevenness = Some((n, number(n, p, "share 0–1")?)),
            "pathConst" => path_const = Some((n, number(n, p, "m")?)),
            "class" => {
                let mut ch = text(n, p)?.trim().chars();
                let letter = match (ch.next(), ch.next()) {
                    (Some(l), None) => RoadClass::from_letter(l),
                    _ => None,
                };
                class =
                    Some((n, letter.ok_or_else(|| format!("parameter class: {p} is not an ISO 8608 class A … H"))?));
            }
            "seed" => {
                c.seed = u64::try_from(integer(n, p)?).map_err(|_| format!("parameter seed: {p} must be >= 0"))?
            }
            "muScale" => c.mu_scale = number(n, p, "1")?,
            "friction" => {
                c.friction = law_of_name(text(n, p)?).map_err(|_| {
                    format!("parameter friction: {p} is not constant, lamm-herring or stribeck-simplified")
                })?
            }
            "brakeTorque" => c.brake_torque = Some(number(n, p, "N·m")?),
            "brakeRise" => c.brake_rise = number(n, p, "s")?,
            "abs" => c.abs = boolean(n, p)?,
            "tir" => {
                let f = spec.base.join(text(n, p)?);
                if !f.is_file() {
                    return Err(format!("parameter tir: {}: no such file", f.display()));
                }
                c.tir = Some(f);
            }
            _ => return Err(format!("the study braking has no parameter {n:?}")),
        }
    }
    let surface = surface.unwrap_or("flat");
    // A road parameter of another surface is refused, not ignored.
    let unused = |given: &[Option<&str>]| match given.iter().flatten().next() {
        Some(n) => Err(format!("parameter {n} does not apply to the surface {surface}")),
        None => Ok(()),
    };
    let (u, pc, cl) = (unevenness.map(|x| x.0), path_const.map(|x| x.0), class.map(|x| x.0));
    let defaults = crate::road::source::UnevenConfig::default();
    c.road = match surface {
        "flat" => unused(&[u, pc, cl]).map(|_| RoadKind::Flat)?,
        "uneven" => unused(&[cl]).map(|_| RoadKind::Uneven {
            unevenness: unevenness.map_or(defaults.unevenness, |x| x.1),
            path_const: path_const.map_or(defaults.defect_depth, |x| x.1),
        })?,
        "iso" => unused(&[u, pc]).map(|_| RoadKind::Iso(class.map_or(RoadClass::C, |x| x.1)))?,
        s => return Err(format!("parameter surface: {s:?} is not flat, uneven or iso")),
    };
    let r = run(&c)?;
    // A history: a column of `wheelroad braking --out`; a figure: a key of its `--json`.
    let figures = serde_json::to_value(r.summary).map_err(|e| e.to_string())?;
    let figure = |name: &str| {
        let v = figures.get(name).filter(|_| BRAKING_FIGURES.contains(&name))?;
        v.as_f64().or_else(|| v.as_bool().map(|b| f64::from(u8::from(b))))
    };
    let col = |j: usize| -> Vec<f64> { r.samples.iter().map(|s| s.values()[j]).collect() };
    let outputs = spec
        .outputs
        .iter()
        .map(|o| match COLUMNS[1..].iter().position(|c| c == o) {
            Some(j) => Ok(Series::History(col(j + 1))),
            None => figure(o).map(Series::Figure).ok_or_else(|| format!("no output {o}")),
        })
        .collect::<Result<Vec<_>, String>>()?;
    let kinds = vec![ColumnKind::Real; outputs.len()];
    Ok(Signals { time: col(0), outputs, kinds })
}

/// One run of a study SPEC (one arm per [`Study`]).
fn run_study(study: Study, spec: &Spec, case: &Case) -> Result<Signals, String> {
    match study {
        Study::PavementLoad => run_pavement(spec, case),
        Study::Obstacle => run_obstacle(spec, case),
        Study::Braking => run_braking(spec, case),
    }
}

fn one_line(e: String) -> String {
    e.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

/// The history file of run `index` of a sweep of `runs` runs in `dir`: `run-<index>.csv`, the
/// number zero-padded to the width of the last one (`run-007.csv` of 100 runs), so that the
/// files sort in run order.
pub fn history_file(dir: &Path, index: usize, runs: usize) -> PathBuf {
    let width = runs.saturating_sub(1).to_string().len();
    dir.join(format!("run-{index:0width$}.csv"))
}

/// Checks that `spec` has a time history to write (an output that is not a figure of the
/// run), and makes `dir` (created when missing) ready for the histories of a sweep: a folder
/// that already holds `run-*.csv` files (another sweep's) is refused, so that no file of this
/// sweep can be mistaken for one of another, unless `resumed` (they are this sweep's).
pub fn prepare_histories(spec: &Spec, dir: &Path, resumed: bool) -> Result<(), String> {
    if let Target::Study(Study::Braking) = spec.target {
        if spec.outputs.iter().all(|o| super::spec::BRAKING_FIGURES.contains(&o.as_str())) {
            return Err(format!(
                "--histories {}: the outputs ({}) are all figures of a run, one value each: there is no time history to write",
                dir.display(),
                spec.outputs.join(", ")
            ));
        }
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("--histories {}: cannot create the folder: {e}", dir.display()))?;
    let entries = std::fs::read_dir(dir).map_err(|e| format!("--histories {}: {e}", dir.display()))?;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if !resumed && name.starts_with("run-") && (name.ends_with(".csv") || name.ends_with(".csv.part")) {
            return Err(format!(
                "--histories {}: the folder already holds run histories ({name}, of another sweep?): give a new or an empty folder",
                dir.display()
            ));
        }
    }
    Ok(())
}

/// How a sweep runs, besides its SPEC.
#[derive(Default)]
pub struct Options<'a> {
    /// Worker threads (0: one per core).
    pub jobs: usize,
    /// Every run that succeeds also writes its time history here ([`history_file`]; call
    /// [`prepare_histories`] first); a history that cannot be written makes the run an error row.
    pub histories: Option<&'a Path>,
    /// Outcomes already known (a resumed sweep's [`journal`](super::journal)): these runs are
    /// not run again, their rows are these.
    pub done: HashMap<usize, Outcome>,
    /// Every run that finishes is appended here as it finishes.
    pub journal: Option<&'a Journal>,
}

/// Runs every case of `spec` (but those in `o.done`) on `o.jobs` threads; `on_done(n)` is
/// called with the number of finished runs (those of `o.done` included) after each run.
/// Errors: the SPEC does not fit its target (an unknown variable, an .fmu
/// that does not open); a failed run is a row, not an error.
pub fn run(spec: &Spec, o: &Options, on_done: &(dyn Fn(usize) + Sync)) -> Result<Table, String> {
    let (jobs, histories) = (o.jobs, o.histories);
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
    let mut cases = spec.cases();
    let runs = cases.len();
    let mut rows: Vec<Row> = Vec::with_capacity(runs);
    cases.retain(|c| match o.done.get(&c.index) {
        Some(r) => {
            rows.push(Row { case: c.clone(), result: r.clone() });
            false
        }
        None => true,
    });
    done.store(rows.len(), Ordering::Relaxed);
    let signals = |case: &Case| -> Result<Signals, String> {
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
    let one = |case: &Case| -> Result<Vec<f64>, String> {
        let s = signals(case)?;
        if let Some(dir) = histories {
            s.write(spec, &history_file(dir, case.index, runs))?;
        }
        Ok(s.reduce(spec))
    };
    let ran: Vec<Row> = threads.install(|| {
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
                if let Some(j) = o.journal {
                    j.record(case.index, &result);
                }
                on_done(done.fetch_add(1, Ordering::Relaxed) + 1);
                Row { case, result }
            })
            .collect::<Vec<Row>>()
    });
    rows.extend(ran);
    rows.sort_by_key(|r| r.case.index);
    Ok(Table { params: spec.columns.iter().map(|c| c.name.clone()).collect(), stats: spec.stat_columns(), rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The braking study's figures are the keys of its summary (as `wheelroad braking --json`
    /// writes them), each a number or a Boolean.
    #[test]
    fn braking_figures_are_the_summary_keys() {
        let v = serde_json::to_value(crate::study::braking::Summary::default()).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut want = super::super::spec::BRAKING_FIGURES.to_vec();
        let mut got = keys.clone();
        want.sort_unstable();
        got.sort_unstable();
        assert_eq!(got, want);
        assert!(v.as_object().unwrap().values().all(|x| x.is_number() || x.is_boolean()));
    }

    #[test]
    fn history_file_names_sort_in_run_order() {
        let d = Path::new("/h");
        assert_eq!(history_file(d, 0, 1), Path::new("/h/run-0.csv"));
        assert_eq!(history_file(d, 7, 10), Path::new("/h/run-7.csv"));
        assert_eq!(history_file(d, 7, 11), Path::new("/h/run-07.csv"));
        assert_eq!(history_file(d, 42, 1000), Path::new("/h/run-042.csv"));
    }
}
