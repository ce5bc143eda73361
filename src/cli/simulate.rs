//! `wheelroad simulate FMU`: one FMU run by the bundled master
//! ([`wheelroad::master::simulate`], fmpy 0.3.32 semantics), with start
//! values, CSV input and output, a summary table or a plot.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{anyhow, bail, Context as _, Result};
use wheelroad::master::instance::coerce;
use wheelroad::master::md::{
    Causality, Initial, ModelDescription, ScalarVariable, TypeKind, Value, VarType, Variability,
};
use wheelroad::master::simulate::{
    resolve_times, simulate as run_fmu, simulate_with as run_with, ColumnKind, CsvFile, InputTable, Progress,
    SimOptions, SimResult,
};
use wheelroad::master::{open_fmu, MasterError};

/// The FMU log level shown on stderr (fmi2Status order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LogLevel {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// The FMI 2.0 Co-Simulation FMU (.fmu archive or extracted folder)
    pub fmu: PathBuf,
    /// Start time [s] (default: the FMU's DefaultExperiment, else 0)
    #[arg(long, allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Stop time [s] (default: the DefaultExperiment's, else start + 1)
    #[arg(long, allow_negative_numbers = true)]
    pub stop: Option<f64>,
    /// Communication step [s] (default, as fmpy: the DefaultExperiment's stepSize, doubled while there are more than 1000 steps)
    #[arg(long, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Start value NAME=VALUE (repeatable): numbers, enumeration item names, true/false
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Input signals: a CSV file whose first column is time, the others name input variables
    #[arg(long, value_name = "CSV")]
    pub input: Option<PathBuf>,
    /// Write the result (time + recorded variables) to this CSV file
    #[arg(long, value_name = "CSV")]
    pub output: Option<PathBuf>,
    /// Variables to record, comma separated (default: all outputs)
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    pub record: Vec<String>,
    /// Plot the result to a .png or .svg file (one panel per unit)
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Show the FMU's log messages at or above this level on stderr
    #[arg(long, value_enum, value_name = "LEVEL", default_value = "warning")]
    pub log: LogLevel,
    /// Turn on the FMU's debug logging (loggingOn and every log category)
    #[arg(long)]
    pub debug_logging: bool,
}

pub fn run(a: &SimulateArgs) -> Result<()> {
    if let Some(p) = &a.plot {
        crate::cli::plot::series::check_extension(p)?;
        check_output_file("--plot", p)?;
    }
    if let Some(p) = &a.output {
        check_output_file("--output", p)?;
    }
    let fmu = open_fmu(&a.fmu).context("cannot open the FMU")?; // its error names the file
    let md = fmu.model_description();

    let mut start_values: Vec<(String, Value)> = Vec::new();
    for arg in &a.set {
        let (name, value) = start_value(md, arg)?;
        start_values.retain(|(n, _)| *n != name); // the last --set of a name wins
        start_values.push((name, value));
    }
    let inputs = a.input.as_deref().map(|p| read_inputs(md, p)).transpose()?;
    for name in a.record.iter().filter(|n| !n.is_empty()) {
        if md.variable_by_name(name).is_none() {
            bail!("--record: {}", unknown(md, name, |_| true));
        }
    }
    let record: Vec<String> = a.record.iter().filter(|n| !n.is_empty()).cloned().collect();

    let echo = a.log as i32;
    let mut opts = SimOptions {
        start: a.start,
        stop: a.stop,
        step: a.step,
        start_values,
        inputs,
        record,
        logging_on: a.debug_logging,
        echo_min_status: Some(echo),
        // Without --debug-logging, still the FMU's reasons for a discarded
        // step and its warnings (as `cosimulate` does), so a run that stops
        // early says why (e.g. solver.maxSubSteps reached).
        debug_categories: Some(
            md.log_categories
                .iter()
                .filter(|c| a.debug_logging || ["logStatusDiscard", "logStatusWarning"].contains(&c.name.as_str()))
                .map(|c| c.name.clone())
                .collect(),
        )
        .filter(|c: &Vec<String>| !c.is_empty()),
        ..Default::default()
    };
    let (start, stop, step, _) = resolve_times(md, &opts)?;
    let bar = progress_bar(start, stop, step, a.debug_logging);
    if let Some(bar) = &bar {
        let (bar, span) = (bar.clone(), stop - start);
        opts.progress = Some(Progress(Arc::new(move |t| bar.set_position(((t - start) / span * 1000.0) as u64))));
    }
    let t0 = std::time::Instant::now();
    let finish_bar = || {
        if let Some(bar) = &bar {
            bar.finish_and_clear();
        }
    };
    if let (Some(out), None) = (&a.output, &a.plot) {
        // Only a CSV file: the rows go straight to it as they are recorded
        // (no table in memory); a failed run leaves no file.
        let (mut shape, mut failed) = ((0, 0), None);
        let written = write_atomically(out, |tmp| {
            let mut csv = CsvFile::create(tmp)?;
            let run = run_with(&fmu, &opts, &mut csv);
            finish_bar();
            match run {
                Ok(()) => {
                    shape = csv.finish()?;
                    Ok(())
                }
                Err(e) => {
                    failed = Some(e);
                    bail!("the run failed")
                }
            }
        });
        if let Some(e) = failed {
            return Err(fmu_error(e, echo));
        }
        written?;
        println!(
            "wrote {} ({} rows, {} columns, {:.3} s simulated in {:.3} s)",
            out.display(),
            shape.0,
            shape.1,
            stop - start,
            t0.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let result = run_fmu(&fmu, &opts);
    finish_bar();
    let r = result.map_err(|e| fmu_error(e, echo))?;
    let elapsed = t0.elapsed().as_secs_f64();

    if let Some(out) = &a.output {
        write_atomically(out, |tmp| r.to_csv(tmp).map_err(anyhow::Error::from))?;
        println!(
            "wrote {} ({} rows, {} columns, {:.3} s simulated in {elapsed:.3} s)",
            out.display(),
            r.rows.len(),
            r.columns.len(),
            stop - start
        );
    } else {
        print_summary(md, &r);
    }
    if let Some(p) = &a.plot {
        let units: Vec<String> = r.columns[1..].iter().map(|c| unit_of(md, c)).collect();
        write_atomically(p, |tmp| crate::cli::plot::series::plot(&r, &units, tmp))?;
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// A progress bar on stderr, only for a terminal and a run of ≥ 1000 steps.
fn progress_bar(start: f64, stop: f64, step: f64, debug_logging: bool) -> Option<indicatif::ProgressBar> {
    if debug_logging || !std::io::stderr().is_terminal() || (stop - start) / step < 1000.0 {
        return None;
    }
    super::progress::bar(1000, "{bar:40} {percent:>3}% {elapsed} (eta {eta})", true)
}

/// An fmi2 call that failed: its name and status, and the log lines it
/// produced that were not already echoed (those below the `--log` level).
fn fmu_error(e: MasterError, echo: i32) -> anyhow::Error {
    match e {
        MasterError::Call { function, status, log } => {
            let mut s = format!("{function} returned {}", wheelroad::master::error::status_name(status));
            let unseen: Vec<_> = log.iter().filter(|r| r.status < echo).collect();
            if log.is_empty() {
                s.push_str(" (the FMU logged nothing)");
            } else if !unseen.is_empty() {
                s.push_str("; the FMU logged:");
                for r in unseen {
                    s.push_str(&format!("\n  {r}"));
                }
            } else {
                s.push_str(" (the FMU's messages are above)");
            }
            anyhow!(s)
        }
        MasterError::Instantiate { instance, log } => {
            let unseen: Vec<String> = log.iter().filter(|r| r.status < echo).map(|r| format!("\n  {r}")).collect();
            anyhow!("fmi2Instantiate returned NULL for instance {instance:?}{}", unseen.concat())
        }
        e => e.into(),
    }
}

/// The folder `path` is written into ("." for a bare file name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Refuses an output file before any work is done, rather than after a long run: its folder
/// must exist (the commands that write one file do not create folders) and the path must not
/// be a folder. `flag` is the option that named it.
pub(crate) fn check_output_file(flag: &str, path: &Path) -> Result<()> {
    let dir = folder_of(path);
    if !dir.is_dir() {
        let what = if dir.exists() { "is not a folder" } else { "does not exist" };
        bail!("{flag} {}: {} {what}", path.display(), dir.display());
    }
    if path.is_dir() {
        bail!("{flag} {}: is a folder; give a file name", path.display());
    }
    Ok(())
}

/// An I/O error's own text, without the ` at path "…"` that `tempfile` appends to it (the
/// temporary file's name: the message names the file being written already). `tempfile`
/// keeps the operating system's error only inside its text, so the suffix is cut off there.
fn io_cause(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" at path \"") {
        Some(i) => text[..i].to_owned(),
        None => text,
    }
}

/// How [`write_atomically`] writes a path.
#[derive(Debug, PartialEq, Eq)]
enum Destination {
    /// A regular file, or none yet: written as a temporary file beside it and renamed over
    /// it (the path a symbolic link names, so that the link stays a link).
    Replace(PathBuf),
    /// Not a regular file (a device such as `/dev/null` or `/dev/stdout`, a named pipe), or a
    /// symbolic link to nothing yet: opened and written as it is. Renaming a file over it
    /// would replace the device or the link itself.
    InPlace,
}

fn destination(path: &Path) -> Destination {
    // `metadata` follows symbolic links, `is_symlink` does not.
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() && path.is_symlink() => {
            Destination::Replace(std::fs::canonicalize(path).unwrap_or_else(|_| path.to_owned()))
        }
        Ok(m) if m.is_file() => Destination::Replace(path.to_owned()),
        Ok(_) => Destination::InPlace,
        Err(_) if path.is_symlink() => Destination::InPlace,
        Err(_) => Destination::Replace(path.to_owned()),
    }
}

/// Writes `path` through a temporary file in the same folder (same
/// extension) and renames it, so a failed run leaves no partial file and the
/// file that was there stays until the new one is whole. A path that is not a
/// regular file (`/dev/null`, a named pipe) is written in place ([`Destination`]).
pub(crate) fn write_atomically(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    // Messages name `path` as given; the file replaced is `target`.
    let target = match destination(path) {
        Destination::InPlace => return write(path).with_context(|| format!("cannot write {}", path.display())),
        Destination::Replace(target) => target,
    };
    let dir = folder_of(&target);
    let ext = target.extension().map(|e| format!(".{}", e.to_string_lossy())).unwrap_or_default();
    let mut builder = tempfile::Builder::new();
    builder.prefix(".wheelroad-").suffix(&ext);
    #[cfg(unix)]
    {
        // an ordinary file (0666 less the umask), not the temporary file's 0600
        use std::os::unix::fs::PermissionsExt as _;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let tmp = builder.tempfile_in(dir).map_err(|e| anyhow!("cannot write {}: {}", path.display(), io_cause(&e)))?;
    write(tmp.path()).with_context(|| format!("cannot write {}", path.display()))?;
    tmp.persist(&target).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// The unit of a result column ("" for none).
pub(crate) fn unit_of(md: &ModelDescription, name: &str) -> String {
    md.variable_by_name(name).and_then(|v| md.effective_unit(v)).unwrap_or("").to_owned()
}

/// "no variable "x"; did you mean a, b?" among the variables `eligible` allows.
pub(crate) fn unknown(md: &ModelDescription, name: &str, eligible: impl Fn(&ScalarVariable) -> bool) -> String {
    let mut close: Vec<(usize, &str)> = md
        .model_variables
        .iter()
        .filter(|v| eligible(v))
        .map(|v| (strsim::levenshtein(name, &v.name), v.name.as_str()))
        .filter(|(d, n)| *d <= (name.len().max(n.len()) / 3).max(2))
        .collect();
    close.sort();
    let names: Vec<&str> = close.iter().take(3).map(|(_, n)| *n).collect();
    if names.is_empty() {
        format!("no variable {name:?} in {}", md.model_name)
    } else {
        format!("no variable {name:?}; did you mean {}?", names.join(", "))
    }
}

/// Whether a start value can be given for `v` (fmpy applies them in
/// instantiated or initialization mode: inputs, and non-constant variables
/// with initial exact/approx, or tunable ones).
fn settable(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.variability != Variability::Constant
            && (matches!(v.initial, Some(Initial::Exact | Initial::Approx))
                || (v.causality != Causality::Parameter && v.variability == Variability::Tunable)))
}

/// min/max of a variable: its own, else its declared type's.
fn range(md: &ModelDescription, v: &ScalarVariable) -> (Option<f64>, Option<f64>) {
    let t = v.declared_type.as_deref().and_then(|t| md.type_definition(t)).map(|t| &t.kind);
    let (tmin, tmax) = match t {
        Some(TypeKind::Real(r)) => (r.min, r.max),
        Some(TypeKind::Integer { min, max, .. }) => (min.map(f64::from), max.map(f64::from)),
        _ => (None, None),
    };
    (v.min.or(tmin), v.max.or(tmax))
}

/// `--set NAME=VALUE` → (name, typed value), checked against type and range.
pub(crate) fn start_value(md: &ModelDescription, arg: &str) -> Result<(String, Value)> {
    let (name, text) = arg.split_once('=').ok_or_else(|| anyhow!("--set {arg:?}: expected NAME=VALUE"))?;
    let (name, text) = (name.trim(), text.trim());
    let v = md.variable_by_name(name).ok_or_else(|| anyhow!("--set {arg}: {}", unknown(md, name, settable)))?;
    if !settable(v) {
        let what = match v.causality {
            Causality::Output => "an output",
            Causality::CalculatedParameter => "a calculated parameter",
            Causality::Independent => "the independent variable",
            _ if v.variability == Variability::Constant => "a constant",
            _ => "computed by the FMU (initial=\"calculated\")",
        };
        bail!("--set {arg}: {name} is {what} and cannot be set");
    }
    let value = coerce(md, v, &Value::String(text.to_owned())).map_err(|e| anyhow!("--set {arg}: {e}"))?;
    let x = match value {
        Value::Real(x) if !x.is_finite() => bail!("--set {arg}: {text:?} is not a finite number"),
        Value::Real(x) => x,
        Value::Integer(i) => f64::from(i),
        _ => return Ok((name.to_owned(), value)),
    };
    let (min, max) = range(md, v);
    if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
        let unit = md.effective_unit(v).map(|u| format!(" {u}")).unwrap_or_default();
        let r = match (min, max) {
            (Some(a), Some(b)) => format!("in [{a}, {b}]{unit}"),
            (Some(a), None) => format!("at least {a}{unit}"),
            (None, Some(b)) => format!("at most {b}{unit}"),
            (None, None) => unreachable!("a bound was violated"),
        };
        let why = v.description.as_deref().map(|d| format!(" ({name}: {d})")).unwrap_or_default();
        bail!("--set {arg}: {text}{unit} is out of range for {name}: it must be {r}{why}");
    }
    Ok((name.to_owned(), value))
}

/// Reads `--input CSV`; every column after time must name an input (or
/// tunable) variable.
fn read_inputs(md: &ModelDescription, path: &Path) -> Result<InputTable> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let table = InputTable::parse_csv(&text).with_context(|| format!("--input {}", path.display()))?;
    let drivable = |v: &ScalarVariable| v.causality == Causality::Input || v.variability == Variability::Tunable;
    for name in table.names() {
        match md.variable_by_name(name) {
            Some(v) if drivable(v) && v.var_type != VarType::String => {}
            Some(_) => bail!("--input {}: line 1: column {name:?} is not an input variable", path.display()),
            None => bail!("--input {}: line 1: column {name:?}: {}", path.display(), unknown(md, name, drivable)),
        }
    }
    Ok(table)
}

/// A short number: fixed for moderate magnitudes, else exponent form.
fn num(x: f64) -> String {
    let x = x + 0.0; // no "-0.0000"
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{x:.4}")
    } else {
        format!("{x:.4e}")
    }
}

fn print_summary(md: &ModelDescription, r: &SimResult) {
    let (t0, t1) = (r.rows.first().map_or(0.0, |x| x[0]), r.rows.last().map_or(0.0, |x| x[0]));
    println!("{}: {} rows, t = {t0} … {t1} s", md.model_name, r.rows.len());
    let w = r.columns.iter().map(|c| c.len()).max().unwrap_or(8).max(8);
    println!("{:<w$} {:>13} {:>13} {:>13}  unit", "variable", "min", "max", "final");
    for (i, name) in r.columns.iter().enumerate().skip(1) {
        let col = r.rows.iter().map(|row| row[i]);
        let (mn, mx) = col.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        let last = r.rows.last().map_or(f64::NAN, |row| row[i]);
        let f = |x: f64| if r.kinds[i] == ColumnKind::Real { num(x) } else { format!("{}", x as i64) };
        println!("{name:<w$} {:>13} {:>13} {:>13}  {}", f(mn), f(mx), f(last), unit_of(md, name));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// tempfile's error for a missing folder ends in "at path …/.wheelroad-XXXX"; the message
    /// keeps the operating system's words only.
    #[test]
    fn io_cause_drops_the_temporary_name() {
        let e = tempfile::Builder::new().prefix(".wheelroad-").tempfile_in("/nonexistent-wheelroad-dir").unwrap_err();
        assert!(e.to_string().contains("at path"), "{e}");
        assert_eq!(io_cause(&e), std::io::Error::from_raw_os_error(2).to_string());
    }

    /// Regular files are replaced (through a symbolic link: the file it names); devices and
    /// named pipes are written in place, not replaced by a file.
    #[test]
    fn destinations() {
        let dir = tempfile::tempdir().unwrap();
        let (real, link, dangling) =
            (dir.path().join("real.csv"), dir.path().join("link.csv"), dir.path().join("dangling.csv"));
        std::fs::write(&real, "old").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        std::os::unix::fs::symlink(dir.path().join("nothing.csv"), &dangling).unwrap();
        let new = dir.path().join("new.csv");
        assert_eq!(destination(&real), Destination::Replace(real.clone()));
        assert_eq!(destination(&new), Destination::Replace(new.clone()));
        assert_eq!(destination(&link), Destination::Replace(std::fs::canonicalize(&real).unwrap()));
        assert_eq!(destination(&dangling), Destination::InPlace);
        assert_eq!(destination(Path::new("/dev/null")), Destination::InPlace);
    }

    #[test]
    fn writing_through_a_symbolic_link_keeps_the_link() {
        let dir = tempfile::tempdir().unwrap();
        let (real, link) = (dir.path().join("real.csv"), dir.path().join("link.csv"));
        std::fs::write(&real, "old").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_atomically(&link, |tmp| Ok(std::fs::write(tmp, "new")?)).unwrap();
        assert!(link.is_symlink(), "the link was replaced by a file");
        assert_eq!(std::fs::read_to_string(&real).unwrap(), "new");
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 2, "no temporary file left: {names:?}");
    }

    /// A named pipe stays a pipe and its reader gets the text (before, the temporary file was
    /// renamed over the pipe, as it was over `/dev/null`).
    #[test]
    fn a_named_pipe_is_written_in_place() {
        use std::os::unix::fs::FileTypeExt as _;
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("out.csv");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status().unwrap();
        assert!(made.success(), "mkfifo");
        let (tx, rx) = std::sync::mpsc::channel();
        let reader = fifo.clone();
        std::thread::spawn(move || {
            let _ = tx.send(std::fs::read_to_string(&reader).map_err(|e| e.to_string()));
        });
        write_atomically(&fifo, |tmp| Ok(std::fs::write(tmp, "time,x\n0,1\n")?)).unwrap();
        let got = rx.recv_timeout(std::time::Duration::from_secs(20)).expect("the reader got nothing");
        assert_eq!(got.unwrap(), "time,x\n0,1\n");
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "the pipe was replaced");
    }

    #[test]
    fn output_files_are_checked_before_the_run() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("a.csv");
        std::fs::write(&file, "x").unwrap();
        assert!(check_output_file("--output", &file).is_ok(), "an existing file is overwritten");
        assert!(check_output_file("--output", &dir.path().join("new.csv")).is_ok());
        assert!(check_output_file("--output", Path::new("bare.csv")).is_ok(), "in the current folder");
        for (path, want) in [
            (dir.path().join("no/b.csv"), format!("{} does not exist", dir.path().join("no").display())),
            (file.join("b.csv"), format!("{} is not a folder", file.display())),
            (dir.path().to_path_buf(), "is a folder; give a file name".to_string()),
        ] {
            let e = check_output_file("--output", &path).unwrap_err().to_string();
            assert!(e.starts_with(&format!("--output {}: ", path.display())) && e.ends_with(&want), "{e}");
        }
    }
}
