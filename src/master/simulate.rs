//! A single-FMU co-simulation run with the semantics of fmpy 0.3.32
//! (`fmpy.simulate_fmu` → `simulateCS`, `Input`, `Recorder`,
//! `apply_start_values`), so the two agree to round-off:
//!
//! - defaults as `simulate_fmu`: start/stop/tolerance from the
//!   DefaultExperiment (stop = start + 1 without one), the output interval
//!   from its stepSize (doubled while it gives more than 1000 intervals), else
//!   fmpy's `auto_interval`; the stop time is passed to fmi2SetupExperiment
//!   (fmpy's `set_stop_time=True`);
//! - fmi2Instantiate, fmi2SetupExperiment(tolerance, start, stop), start
//!   values settable in *instantiated* (input, or non-constant with initial
//!   exact/approx), fmi2EnterInitializationMode, the remaining start values
//!   settable in *initialization mode*, inputs at `start` with
//!   `after_event = false`, fmi2ExitInitializationMode, a row at `start`;
//! - communication points `start + (n+1)·h` (never repeated additions), plus
//!   one at every input event when the FMU can handle variable steps; before
//!   each doStep the inputs at `time` with `after_event = true`;
//! - stop when `time > stop` or `isclose(time, stop)` (`math.isclose`,
//!   rel_tol 1e-9); a last point beyond stop is cut to stop (variable step
//!   size) or not taken (fixed);
//! - fmi2Discard: when fmi2Terminated says so, a last row at
//!   fmi2LastSuccessfulTime and stop; otherwise a row at the unchanged time
//!   and the step is retried (fmpy retries forever; we give up after
//!   [`MAX_DISCARD_RETRIES`] in a row);
//! - columns in fmpy's order: Real, then Integer and Enumeration, then
//!   Boolean variables, each group in document order.
//!
//! Deliberate differences, all errors where fmpy silently ignores: an input
//! column that names no input or tunable variable, a recorded name that is
//! no variable, a String variable to record or drive.

use std::path::Path;

use super::archive::Fmu;
use super::csv::CsvWriter;
use super::error::MasterError;
use super::instance::{Instance, StepStatus};
use super::md::{Causality, Initial, ModelDescription, ScalarVariable, Value, VarType, Variability};

/// Consecutive fmi2Discard results (without fmi2Terminated) before giving up.
pub const MAX_DISCARD_RETRIES: usize = 100;

/// `math.isclose(a, b)` with Python's defaults (rel_tol = 1e-9, abs_tol = 0).
pub fn isclose(a: f64, b: f64) -> bool {
    if a == b {
        return true;
    }
    if a.is_infinite() || b.is_infinite() {
        return false;
    }
    let diff = (b - a).abs();
    diff <= (1e-9 * b.abs()) || diff <= (1e-9 * a.abs())
}

/// fmpy.util.auto_interval: a "nice" interval giving 500…1000 steps over `t`.
pub fn auto_interval(t: f64) -> f64 {
    let mut h = 10f64.powf(t.log10().round_ties_even() - 3.0);
    let n = t / h;
    if n >= 2500.0 {
        h *= 5.0;
    } else if n >= 2000.0 {
        h *= 4.0;
    } else if n >= 1000.0 {
        h *= 2.0;
    } else if n <= 200.0 {
        h /= 5.0;
    } else if n <= 250.0 {
        h /= 4.0;
    } else if n <= 500.0 {
        h /= 2.0;
    }
    h
}

/// A table of input signals: a time column and one column per variable.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    names: Vec<String>,
    time: Vec<f64>,
    columns: Vec<Vec<f64>>,
}

impl InputTable {
    /// `header[0]` is the time column (any name), the rest name variables;
    /// each row has one number per header entry. Times must be finite and
    /// non-decreasing, values finite; at least one row.
    pub fn new(header: Vec<String>, rows: Vec<Vec<f64>>) -> Result<InputTable, MasterError> {
        let err = |m: String| Err(MasterError::Input(m));
        if header.is_empty() {
            return err("no columns (the first column must be time)".into());
        }
        if rows.is_empty() {
            return err("no rows".into());
        }
        let names: Vec<String> = header[1..].to_vec();
        for (i, n) in names.iter().enumerate() {
            if n.is_empty() {
                return err(format!("column {} has an empty name", i + 2));
            }
            if names[..i].contains(n) {
                return err(format!("column {n:?} appears twice"));
            }
        }
        let mut time = Vec::with_capacity(rows.len());
        let mut columns = vec![Vec::with_capacity(rows.len()); names.len()];
        for (r, row) in rows.iter().enumerate() {
            if row.len() != header.len() {
                return err(format!("row {} has {} values, the header {}", r + 1, row.len(), header.len()));
            }
            for (c, &v) in row.iter().enumerate() {
                if !v.is_finite() {
                    return err(format!("row {}, column {:?}: {v} is not a finite number", r + 1, header[c]));
                }
            }
            if let Some(&prev) = time.last() {
                if row[0] < prev {
                    return err(format!("row {}: time {:?} is before the previous time {prev:?}", r + 1, row[0]));
                }
            }
            time.push(row[0]);
            for (c, col) in columns.iter_mut().enumerate() {
                col.push(row[c + 1]);
            }
        }
        Ok(InputTable { names, time, columns })
    }

    /// Reads a CSV text: a header line, then numbers (comma separated; `#`
    /// lines and blank lines skipped; "true"/"false" read as 1/0). Every
    /// error names the (1-based) line of the text.
    pub fn parse_csv(text: &str) -> Result<InputTable, MasterError> {
        let err = |no: usize, m: String| MasterError::Input(format!("line {}: {m}", no + 1));
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let (head_no, head) = lines.next().ok_or_else(|| MasterError::Input("empty CSV".into()))?;
        let header: Vec<String> = head.split(',').map(|s| s.trim().trim_matches('"').to_owned()).collect();
        for (i, n) in header.iter().enumerate() {
            if n.is_empty() {
                return Err(err(head_no, format!("column {} has an empty name", i + 1)));
            }
            if header[..i].contains(n) {
                return Err(err(head_no, format!("column {n:?} appears twice")));
            }
        }
        let mut rows: Vec<Vec<f64>> = Vec::new();
        let mut prev: Option<(usize, f64)> = None;
        for (no, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != header.len() {
                let what = match header.get(fields.len()..) {
                    Some(missing) if !missing.is_empty() => format!("missing {}", missing.join(", ")),
                    _ => "too many fields".to_owned(),
                };
                return Err(err(
                    no,
                    format!("{} values, the header has {} columns ({what})", fields.len(), header.len()),
                ));
            }
            let mut row = Vec::with_capacity(header.len());
            for (f, name) in fields.iter().zip(&header) {
                let v = match *f {
                    "true" | "True" => 1.0,
                    "false" | "False" => 0.0,
                    _ => f.parse::<f64>().map_err(|_| err(no, format!("column {name:?}: {f:?} is not a number")))?,
                };
                if !v.is_finite() {
                    return Err(err(no, format!("column {name:?}: {f:?} is not a finite number")));
                }
                row.push(v);
            }
            if let Some((pno, pt)) = prev {
                if row[0] < pt {
                    return Err(err(
                        no,
                        format!(
                            "time {:?} is before the time {pt:?} of line {} (times must not decrease)",
                            row[0],
                            pno + 1
                        ),
                    ));
                }
            }
            prev = Some((no, row[0]));
            rows.push(row);
        }
        InputTable::new(header, rows)
    }

    pub fn names(&self) -> &[String] {
        &self.names
    }

    pub fn time(&self) -> &[f64] {
        &self.time
    }

    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.columns[i].as_slice())
    }
}

/// fmpy's `Input.interpolate` for one column: `t` the time grid, `y` the
/// values. Before the first / after the last sample the end value is held.
/// `discrete`: the last sample at or before `time` (`after_event`) or
/// strictly before it. Continuous: at a jump (a repeated time stamp, compared
/// with isclose) the value after the jump when `after_event`, else before
/// it; elsewhere linear interpolation `w0·v0 + w1·v1`.
pub fn interpolate(t: &[f64], y: &[f64], time: f64, discrete: bool, after_event: bool) -> f64 {
    let n = t.len();
    if n < 2 {
        return y[0];
    }
    // np.searchsorted(t, time), side='left'
    let mut i0 = t.partition_point(|&x| x < time);
    if i0 == 0 {
        return y[0];
    }
    if i0 == n {
        return y[n - 1];
    }
    if discrete {
        let mut i = i0 - 1;
        if after_event {
            while i + 1 < n && (t[i + 1] < time || isclose(time, t[i + 1])) {
                i += 1;
            }
        }
        return y[i];
    }
    if isclose(time, t[i0]) && i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
        if after_event {
            while i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
                i0 += 1;
            }
        }
        return y[i0];
    }
    i0 -= 1;
    let i1 = i0 + 1;
    let (t0, t1) = (t[i0], t[i1]);
    let w0 = (t1 - time) / (t1 - t0);
    let w1 = 1.0 - w0;
    w0 * y[i0] + w1 * y[i1]
}

/// fmpy's `Input.findEvents`: repeated time stamps, and for each
/// discrete/tunable variable the time of every change of its value; sorted,
/// with +inf at the end.
pub fn find_events(table: &InputTable, discrete_columns: &[usize]) -> Vec<f64> {
    let mut ev = vec![f64::INFINITY];
    let t = &table.time;
    if t.len() >= 2 {
        for i in 0..t.len() - 1 {
            if t[i + 1] - t[i] == 0.0 {
                ev.push(t[i]);
            }
        }
        for &c in discrete_columns {
            let y = &table.columns[c];
            for i in 0..y.len() - 1 {
                if y[i + 1] - y[i] != 0.0 {
                    ev.push(t[i + 1]);
                }
            }
        }
    }
    ev.sort_by(f64::total_cmp);
    ev.dedup();
    ev
}

/// fmpy's `Input.nextEvent`: the first event after `time` (not isclose to it).
pub fn next_event(events: &[f64], time: f64) -> f64 {
    events.iter().copied().find(|&e| e > time && !isclose(e, time)).unwrap_or(f64::INFINITY)
}

/// How one input variable is driven.
#[derive(Debug, Clone)]
struct Driven {
    vr: u32,
    var_type: VarType,
    column: usize,
    continuous: bool,
}

/// The input side of a run: which variables, how, and the events.
#[derive(Debug, Clone)]
struct Inputs<'t> {
    table: &'t InputTable,
    driven: Vec<Driven>,
    events: Vec<f64>,
}

impl<'t> Inputs<'t> {
    fn new(md: &ModelDescription, table: &'t InputTable) -> Result<Self, MasterError> {
        for name in &table.names {
            let ok = md
                .variable_by_name(name)
                .is_some_and(|v| v.causality == Causality::Input || v.variability == Variability::Tunable);
            if !ok {
                return Err(MasterError::Input(format!(
                    "column {name:?} is not an input or tunable variable of the model"
                )));
            }
        }
        let mut continuous = Vec::new();
        let mut discrete = Vec::new();
        let mut discrete_cols = Vec::new();
        for v in &md.model_variables {
            if v.causality != Causality::Input && v.variability != Variability::Tunable {
                continue;
            }
            let Some(column) = table.names.iter().position(|n| *n == v.name) else { continue };
            if v.var_type == VarType::String {
                return Err(MasterError::Input(format!("column {:?}: String inputs are not supported", v.name)));
            }
            if matches!(v.variability, Variability::Discrete | Variability::Tunable) {
                discrete_cols.push(column);
            }
            if v.var_type == VarType::Integer || v.var_type == VarType::Enumeration || v.var_type == VarType::Boolean {
                for &x in &table.columns[column] {
                    if x.trunc() < i32::MIN as f64 || x.trunc() > i32::MAX as f64 {
                        return Err(MasterError::Input(format!(
                            "column {:?}: {x} is out of the Integer range",
                            v.name
                        )));
                    }
                }
            }
            let is_cont =
                v.var_type == VarType::Real && !matches!(v.variability, Variability::Discrete | Variability::Tunable);
            let d = Driven { vr: v.value_reference, var_type: v.var_type, column, continuous: is_cont };
            if is_cont {
                continuous.push(d);
            } else {
                discrete.push(d);
            }
        }
        // fmpy sets the discrete groups type by type (Enumeration apart from
        // Integer) in the order each type first appears in the model description.
        let mut order: Vec<VarType> = Vec::new();
        for d in &discrete {
            let t = d.var_type;
            if !order.contains(&t) {
                order.push(t);
            }
        }
        let mut driven = continuous;
        for t in order {
            driven.extend(discrete.iter().filter(|d| d.var_type == t).cloned());
        }
        let events = find_events(table, &discrete_cols);
        Ok(Inputs { table, driven, events })
    }

    /// fmpy's `Input.apply`: the continuous Reals in one fmi2SetReal, then
    /// each discrete group (one call per type).
    fn apply(&self, inst: &Instance, time: f64, after_event: bool) -> Result<(), MasterError> {
        let t = &self.table.time;
        let mut i = 0;
        while i < self.driven.len() {
            // a group: consecutive entries with the same setter
            let key = |d: &Driven| (d.continuous, d.var_type);
            let k = key(&self.driven[i]);
            let mut j = i;
            while j < self.driven.len() && key(&self.driven[j]) == k {
                j += 1;
            }
            let group = &self.driven[i..j];
            let vrs: Vec<u32> = group.iter().map(|d| d.vr).collect();
            match k.1 {
                VarType::Real => {
                    let v: Vec<f64> = group
                        .iter()
                        .map(|d| interpolate(t, &self.table.columns[d.column], time, !d.continuous, after_event))
                        .collect();
                    inst.set_real(&vrs, &v)?;
                }
                VarType::Boolean => {
                    let v: Vec<bool> = group.iter().map(|d| self.discrete_int(d, time, after_event) != 0).collect();
                    inst.set_boolean(&vrs, &v)?;
                }
                _ => {
                    let v: Vec<i32> = group.iter().map(|d| self.discrete_int(d, time, after_event)).collect();
                    inst.set_integer(&vrs, &v)?;
                }
            }
            i = j;
        }
        Ok(())
    }

    /// An Integer/Enumeration/Boolean value: fmpy casts the table to
    /// fmi2Integer (truncation) before interpolating (held, discrete).
    fn discrete_int(&self, d: &Driven, time: f64, after_event: bool) -> i32 {
        let ys: Vec<f64> = self.table.columns[d.column].iter().map(|v| v.trunc()).collect();
        interpolate(&self.table.time, &ys, time, true, after_event) as i32
    }

    fn next_event(&self, time: f64) -> f64 {
        next_event(&self.events, time)
    }
}

/// Options of [`simulate`]; `None` means fmpy's default.
#[derive(Debug, Clone)]
pub struct SimOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    /// The output (communication) interval.
    pub step: Option<f64>,
    /// Relative tolerance for fmi2SetupExperiment (default: DefaultExperiment's).
    pub tolerance: Option<f64>,
    /// Pass the stop time to fmi2SetupExperiment (fmpy's default: true).
    pub set_stop_time: bool,
    /// Start values by name, applied as fmpy's `apply_start_values`.
    pub start_values: Vec<(String, Value)>,
    pub inputs: Option<InputTable>,
    /// Variables to record (empty: fmpy's default, the outputs).
    pub record: Vec<String>,
    pub instance_name: Option<String>,
    pub logging_on: bool,
    /// Echo the FMU's log records with at least this status to stderr.
    pub echo_min_status: Option<i32>,
    /// After fmi2Instantiate, fmi2SetDebugLogging(true, these categories)
    /// (empty: all); `None` (fmpy's behaviour): no call.
    pub debug_categories: Option<Vec<String>>,
    /// Called with the time after every completed step.
    pub progress: Option<Progress>,
}

/// A progress callback for [`SimOptions::progress`].
#[derive(Clone)]
pub struct Progress(pub std::sync::Arc<dyn Fn(f64) + Send + Sync>);

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Progress(..)")
    }
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            start: None,
            stop: None,
            step: None,
            tolerance: None,
            set_stop_time: true,
            start_values: Vec::new(),
            inputs: None,
            record: Vec::new(),
            instance_name: None,
            logging_on: false,
            echo_min_status: None,
            debug_categories: None,
            progress: None,
        }
    }
}

/// The kind of a result column (defined beside the CSV writer that prints it).
pub use super::csv::ColumnKind;

/// Recorded rows: `columns[0]` is "time"; Booleans are 0/1.
#[derive(Debug, Clone, PartialEq)]
pub struct SimResult {
    pub columns: Vec<String>,
    pub kinds: Vec<ColumnKind>,
    pub rows: Vec<Vec<f64>>,
}

impl SimResult {
    /// One column by name ("time" included).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }

    /// CSV text: `time,<names>`, then one line per row; Reals in their
    /// shortest round-trip form ([`super::csv`]), Integers and Booleans as
    /// integers; every line ends with '\n' and there is no trailing blank line.
    pub fn to_csv_string(&self) -> String {
        let mut out = Vec::with_capacity(self.rows.len() * 16 * self.columns.len().max(1));
        self.write_csv(&mut out).expect("writing into a Vec<u8> cannot fail");
        // Only ASCII digits, signs, '.', 'e', ',' and the (UTF-8) column names.
        String::from_utf8(out).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
    }

    /// The CSV text of [`SimResult::to_csv_string`] into `out`.
    pub fn write_csv<W: std::io::Write>(&self, out: W) -> std::io::Result<W> {
        let mut w = CsvWriter::new(out, &self.columns, &self.kinds)?;
        for row in &self.rows {
            w.row(row)?;
        }
        w.finish()
    }

    pub fn to_csv(&self, path: impl AsRef<Path>) -> Result<(), MasterError> {
        let path = path.as_ref();
        let io = |error| MasterError::Io { path: path.to_owned(), error };
        let file = create_for_writing(path).map_err(io)?;
        self.write_csv(file).map(drop).map_err(io)
    }
}

/// Opens `path` for writing from its start (created if missing, emptied), like
/// `File::create`, but truncates only a file that has content. On ext4 (its default
/// `auto_da_alloc`) a truncation to size 0 marks the file to be written back when it is
/// closed, and `File::create` truncates every existing file, even an empty one such as the
/// temporary file the command line writes through: closing a 10⁶-row CSV (24 MB) then took
/// ≈ 14 ms, submitting its pages for writing, on the run's critical path at its end
/// (`strace -T`; docs/benchmarks.md). Devices and named pipes have no content: they are
/// opened, never truncated.
fn create_for_writing(path: &Path) -> std::io::Result<std::fs::File> {
    // not `.truncate(true)`: that is the O_TRUNC this function is for avoiding
    let file = std::fs::OpenOptions::new().write(true).create(true).truncate(false).open(path)?;
    if file.metadata()?.len() > 0 {
        file.set_len(0)?;
    }
    Ok(file)
}

/// Where [`simulate_with`] puts what it records: the column names and kinds
/// once, before the first row, then each row (time first, then one value
/// per column; Booleans 0/1). A row is lent for the call only: the run
/// reuses its buffer.
pub trait RowSink {
    fn columns(&mut self, columns: &[String], kinds: &[ColumnKind]) -> Result<(), MasterError>;
    fn row(&mut self, row: &[f64]) -> Result<(), MasterError>;
}

/// Collects the rows ([`simulate`]).
impl RowSink for SimResult {
    fn columns(&mut self, columns: &[String], kinds: &[ColumnKind]) -> Result<(), MasterError> {
        self.columns = columns.to_vec();
        self.kinds = kinds.to_vec();
        Ok(())
    }
    #[inline]
    fn row(&mut self, row: &[f64]) -> Result<(), MasterError> {
        self.rows.push(row.to_vec());
        Ok(())
    }
}

/// Rows per chunk that [`CsvFile`] hands to its writer thread.
const CSV_CHUNK_ROWS: usize = 4096;
/// Chunks queued for the writer thread at most (the run waits when they are all full).
const CSV_QUEUE: usize = 4;
/// How long the writer thread sleeps when it finds no chunk: from the first to the last
/// value, doubling while the queue stays empty.
const CSV_POLL: (std::time::Duration, std::time::Duration) =
    (std::time::Duration::from_micros(500), std::time::Duration::from_millis(8));

/// Streams the rows into a CSV file as they are recorded, with the text of
/// [`SimResult::to_csv`] and nothing kept in memory: the run copies each row
/// into a chunk of [`CSV_CHUNK_ROWS`] rows, and a writer thread formats the
/// chunks ([`CsvWriter`]) and writes them while the run goes on (at most
/// [`CSV_QUEUE`] + 2 chunks exist at a time: the one being filled, those queued, one being
/// written; they are reused, so no allocation per row or per chunk).
///
/// The writer thread looks for chunks and sleeps a little ([`CSV_POLL`]) when there is
/// none, instead of waiting to be woken: handing a chunk on is then a store, not a system
/// call that wakes the other CPU (on the 2-core VM each wake-up cost the run ≈ 15 µs, ≈ 4 ms
/// over 10⁶ rows; docs/benchmarks.md). The end of the run wakes it ([`CsvFile::finish`]),
/// and so does a run that finds the queue full.
pub struct CsvFile {
    path: std::path::PathBuf,
    file: Option<std::fs::File>,
    width: usize,
    chunk: Vec<f64>,
    to_writer: Option<std::sync::mpsc::SyncSender<Vec<f64>>>,
    recycled: Option<std::sync::mpsc::Receiver<Vec<f64>>>,
    writer: Option<std::thread::JoinHandle<std::io::Result<(u64, usize)>>>,
    /// The writer's naps: shortest, longest ([`CSV_POLL`]).
    naps: (std::time::Duration, std::time::Duration),
}

impl CsvFile {
    /// Creates (truncates) `path`.
    pub fn create(path: impl AsRef<Path>) -> Result<CsvFile, MasterError> {
        Self::create_with_naps(path, CSV_POLL)
    }

    /// [`CsvFile::create`] with the writer's naps (shortest, longest) given.
    fn create_with_naps(
        path: impl AsRef<Path>,
        naps: (std::time::Duration, std::time::Duration),
    ) -> Result<CsvFile, MasterError> {
        let path = path.as_ref().to_owned();
        let file = create_for_writing(&path).map_err(|error| MasterError::Io { path: path.clone(), error })?;
        Ok(CsvFile {
            path,
            file: Some(file),
            width: 0,
            chunk: Vec::new(),
            to_writer: None,
            recycled: None,
            writer: None,
            naps,
        })
    }

    fn io(&self, error: std::io::Error) -> MasterError {
        MasterError::Io { path: self.path.clone(), error }
    }

    /// Ends the writer thread (after the chunks it has) and returns its result.
    fn join(&mut self) -> Result<(u64, usize), MasterError> {
        self.to_writer = None;
        let writer = self.writer.take().ok_or_else(|| MasterError::Simulation("no columns were recorded".into()))?;
        // It may be asleep between looks at the queue: the queue is closed now.
        writer.thread().unpark();
        match writer.join() {
            Ok(r) => r.map_err(|e| self.io(e)),
            Err(_) => Err(MasterError::Simulation(format!("the thread writing {} stopped", self.path.display()))),
        }
    }

    /// Hands the chunk gathered so far to the writer thread.
    fn send_chunk(&mut self) -> Result<(), MasterError> {
        let fresh = self.recycled.as_ref().and_then(|r| r.try_recv().ok());
        let fresh = fresh.unwrap_or_else(|| Vec::with_capacity(CSV_CHUNK_ROWS * self.width));
        let full = std::mem::replace(&mut self.chunk, fresh);
        use std::sync::mpsc::TrySendError;
        let sent = match &self.to_writer {
            None => false,
            Some(tx) => match tx.try_send(full) {
                Ok(()) => true,
                Err(TrySendError::Full(full)) => {
                    // The queue is full and the writer may be asleep between looks (after a
                    // slow stretch of the run its naps have grown to the longest): wake it
                    // before waiting for room, rather than idle until the nap ends.
                    if let Some(w) = &self.writer {
                        w.thread().unpark();
                    }
                    tx.send(full).is_ok()
                }
                Err(TrySendError::Disconnected(_)) => false,
            },
        };
        if !sent {
            // The writer stopped on an error: report it.
            self.join()?;
            return Err(MasterError::Simulation(format!("the thread writing {} stopped", self.path.display())));
        }
        Ok(())
    }

    /// Writes what is left and closes the file; returns the number of rows
    /// and of columns written.
    pub fn finish(mut self) -> Result<(u64, usize), MasterError> {
        if !self.chunk.is_empty() {
            self.send_chunk()?;
        }
        self.join()
    }
}

impl Drop for CsvFile {
    /// A run that failed: let the writer thread end before the file goes.
    fn drop(&mut self) {
        self.to_writer = None;
        if let Some(w) = self.writer.take() {
            w.thread().unpark();
            let _ = w.join();
        }
    }
}

impl RowSink for CsvFile {
    fn columns(&mut self, columns: &[String], kinds: &[ColumnKind]) -> Result<(), MasterError> {
        let file =
            self.file.take().ok_or_else(|| MasterError::Simulation("the CSV header was written twice".into()))?;
        let mut w = CsvWriter::new(file, columns, kinds).map_err(|e| self.io(e))?;
        let width = kinds.len();
        let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<f64>>(CSV_QUEUE);
        let (back, recycled) = std::sync::mpsc::channel::<Vec<f64>>();
        let naps = self.naps;
        let writer = std::thread::Builder::new()
            .name("wheelroad-csv".into())
            .spawn(move || {
                let mut nap = naps.0;
                loop {
                    let mut chunk = match rx.try_recv() {
                        Ok(chunk) => chunk,
                        Err(std::sync::mpsc::TryRecvError::Empty) => {
                            std::thread::park_timeout(nap);
                            nap = (2 * nap).min(naps.1);
                            continue;
                        }
                        Err(std::sync::mpsc::TryRecvError::Disconnected) => break,
                    };
                    nap = naps.0;
                    for row in chunk.chunks_exact(width) {
                        w.row(row)?;
                    }
                    chunk.clear();
                    let _ = back.send(chunk);
                }
                let shape = (w.rows(), w.columns());
                w.finish()?;
                Ok(shape)
            })
            .map_err(|e| self.io(e))?;
        self.width = width;
        self.chunk = Vec::with_capacity(CSV_CHUNK_ROWS * width);
        self.to_writer = Some(tx);
        self.recycled = Some(recycled);
        self.writer = Some(writer);
        Ok(())
    }

    #[inline]
    fn row(&mut self, row: &[f64]) -> Result<(), MasterError> {
        if self.writer.is_none() {
            return Err(MasterError::Simulation("a CSV row before the header".into()));
        }
        if row.len() != self.width {
            return Err(MasterError::Simulation(format!("a row of {} values for {} columns", row.len(), self.width)));
        }
        self.chunk.extend_from_slice(row);
        if self.chunk.len() >= CSV_CHUNK_ROWS * self.width {
            self.send_chunk()?;
        }
        Ok(())
    }
}

/// fmpy's `_get_output_variables`: the outputs, else (up to 5) the states,
/// else the first 5 variables.
fn default_record(md: &ModelDescription) -> Vec<&ScalarVariable> {
    let outs: Vec<_> = md.outputs().collect();
    if !outs.is_empty() {
        return outs;
    }
    let states: Vec<_> = md
        .model_structure
        .derivatives
        .iter()
        .filter_map(|d| md.variable_by_index(d.index))
        .filter_map(|der| der.derivative.and_then(|s| md.variable_by_index(s)))
        .take(5)
        .collect();
    if !states.is_empty() {
        return states;
    }
    md.model_variables.iter().take(5).collect()
}

struct Recorder {
    real: Vec<u32>,
    integer: Vec<u32>,
    boolean: Vec<u32>,
    /// The row being recorded: time, Reals, Integers, Booleans.
    row: Vec<f64>,
    ints: Vec<i32>,
    bools: Vec<bool>,
}

impl Recorder {
    fn new(md: &ModelDescription, record: &[String]) -> Result<(Recorder, Vec<String>, Vec<ColumnKind>), MasterError> {
        let names: Vec<String> = if record.is_empty() {
            default_record(md).into_iter().map(|v| v.name.clone()).collect()
        } else {
            for n in record {
                let v = md.variable_by_name(n).ok_or_else(|| MasterError::UnknownVariable(n.clone()))?;
                if v.var_type == VarType::String {
                    return Err(MasterError::Argument(format!("cannot record the String variable {n:?}")));
                }
            }
            record.to_vec()
        };
        let mut r =
            Recorder { real: vec![], integer: vec![], boolean: vec![], row: vec![], ints: vec![], bools: vec![] };
        let (mut rn, mut inn, mut bn) = (vec![], vec![], vec![]);
        for v in &md.model_variables {
            if v.name == "time" || !names.contains(&v.name) {
                continue;
            }
            match v.var_type {
                VarType::Real => {
                    r.real.push(v.value_reference);
                    rn.push(v.name.clone());
                }
                VarType::Integer | VarType::Enumeration => {
                    r.integer.push(v.value_reference);
                    inn.push(v.name.clone());
                }
                VarType::Boolean => {
                    r.boolean.push(v.value_reference);
                    bn.push(v.name.clone());
                }
                VarType::String => {}
            }
        }
        let mut cols = vec!["time".to_owned()];
        let mut kinds = vec![ColumnKind::Real];
        kinds.extend(std::iter::repeat_n(ColumnKind::Real, rn.len()));
        kinds.extend(std::iter::repeat_n(ColumnKind::Integer, inn.len()));
        kinds.extend(std::iter::repeat_n(ColumnKind::Boolean, bn.len()));
        cols.extend(rn);
        cols.extend(inn);
        cols.extend(bn);
        r.row = vec![0.0; cols.len()];
        r.ints = vec![0; r.integer.len()];
        r.bools = vec![false; r.boolean.len()];
        Ok((r, cols, kinds))
    }

    /// Reads the recorded variables at `time` into the reused buffers and
    /// hands the row to `sink` (no allocation per row here).
    fn sample(&mut self, inst: &Instance, time: f64, sink: &mut dyn RowSink) -> Result<(), MasterError> {
        let (nr, ni) = (self.real.len(), self.integer.len());
        self.row[0] = time;
        if nr > 0 {
            inst.get_real(&self.real, &mut self.row[1..1 + nr])?;
        }
        if ni > 0 {
            inst.get_integer(&self.integer, &mut self.ints)?;
            for (x, &i) in self.row[1 + nr..1 + nr + ni].iter_mut().zip(&self.ints) {
                *x = f64::from(i);
            }
        }
        if !self.boolean.is_empty() {
            inst.get_boolean(&self.boolean, &mut self.bools)?;
            for (x, &b) in self.row[1 + nr + ni..].iter_mut().zip(&self.bools) {
                *x = if b { 1.0 } else { 0.0 };
            }
        }
        sink.row(&self.row)
    }
}

fn settable_in_instantiated(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.variability != Variability::Constant && matches!(v.initial, Some(Initial::Approx | Initial::Exact)))
}

fn settable_in_initialization_mode(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.causality != Causality::Parameter && v.variability == Variability::Tunable)
        || (v.variability != Variability::Constant && v.initial == Some(Initial::Exact))
}

/// fmpy's `apply_start_values`: in document order, each variable named in
/// `pending` that `settable` allows; removes what it set.
fn apply_start_values(
    inst: &Instance,
    md: &ModelDescription,
    pending: &mut Vec<(String, Value)>,
    settable: fn(&ScalarVariable) -> bool,
) -> Result<(), MasterError> {
    for v in &md.model_variables {
        let Some(i) = pending.iter().position(|(n, _)| *n == v.name) else { continue };
        if !settable(v) {
            continue;
        }
        let (name, value) = pending.remove(i);
        inst.set_by_name(&name, value)?;
    }
    Ok(())
}

/// Most communication steps a run may have (`(stop − start)/step`): 1e7,
/// i.e. 1e7 fmi2DoStep calls and result rows (80 MB a recorded variable).
pub const MAX_STEPS: f64 = 1e7;

/// The start, stop, output interval and tolerance fmpy's `simulate_fmu`
/// would use; more than [`MAX_STEPS`] communication steps are refused.
pub fn resolve_times(md: &ModelDescription, o: &SimOptions) -> Result<(f64, f64, f64, Option<f64>), MasterError> {
    let de = md.default_experiment.clone().unwrap_or_default();
    let start = o.start.or(de.start_time).unwrap_or(0.0);
    let stop = o.stop.or(de.stop_time).unwrap_or(start + 1.0);
    let tolerance = o.tolerance.or(de.tolerance);
    if !start.is_finite() || !stop.is_finite() || stop < start {
        return Err(MasterError::Argument(format!(
            "start {start:?} and stop {stop:?} must be finite with stop >= start"
        )));
    }
    let step = match o.step {
        Some(h) => h,
        None => match de.step_size {
            Some(mut h) if h > 0.0 && h.is_finite() => {
                while (stop - start) / h > 1000.0 {
                    h *= 2.0;
                }
                h
            }
            _ => auto_interval(stop - start),
        },
    };
    if !(step > 0.0 && step.is_finite()) {
        return Err(MasterError::Argument(format!("the output interval {step:?} must be positive and finite")));
    }
    let steps = ((stop - start) / step).ceil();
    if steps > MAX_STEPS {
        return Err(MasterError::Argument(format!(
            "stop - start = {} s in steps of {step} s are {steps:e} communication steps, more than {MAX_STEPS:e}: \
             each is one fmi2DoStep and one result row (8 bytes a recorded variable: {:.1} GB for 40 variables \
             here); give a larger step or a shorter run",
            stop - start,
            steps * 320.0 / 1e9
        )));
    }
    Ok((start, stop, step, tolerance))
}

/// Runs `fmu` once from start to stop, as fmpy 0.3.32's `simulate_fmu`
/// (fmi_type CoSimulation) does; see the module documentation.
pub fn simulate(fmu: &Fmu, o: &SimOptions) -> Result<SimResult, MasterError> {
    let mut r = SimResult { columns: Vec::new(), kinds: Vec::new(), rows: Vec::new() };
    simulate_with(fmu, o, &mut r)?;
    Ok(r)
}

/// [`simulate`], handing each recorded row to `sink` as it is recorded
/// (e.g. a [`CsvFile`], which keeps nothing in memory).
pub fn simulate_with(fmu: &Fmu, o: &SimOptions, sink: &mut dyn RowSink) -> Result<(), MasterError> {
    let md = fmu.model_description();
    let (start, stop, step, tolerance) = resolve_times(md, o)?;
    let can_vary = md.co_simulation.can_handle_variable_communication_step_size;
    let inputs = o.inputs.as_ref().map(|t| Inputs::new(md, t)).transpose()?;
    let (mut recorder, columns, kinds) = Recorder::new(md, &o.record)?;
    sink.columns(&columns, &kinds)?;

    let name = o.instance_name.clone().unwrap_or_else(|| md.co_simulation.model_identifier.clone());
    let opts = super::instance::InstanceOptions {
        guid: md.guid.clone(),
        resource_uri: Some(fmu.resource_uri()),
        logging_on: o.logging_on,
        echo_min_status: o.echo_min_status,
        model_description: Some(fmu.model_description_arc().clone()),
        ..Default::default()
    };
    let inst = Instance::with_binding(&fmu.binding()?, &name, opts)?;
    if let Some(cats) = &o.debug_categories {
        let cats: Vec<&str> = cats.iter().map(String::as_str).collect();
        inst.set_debug_logging(true, &cats)?;
    }

    let mut time = start;
    inst.setup_experiment_with(tolerance, time, o.set_stop_time.then_some(stop))?;
    let mut pending = o.start_values.clone();
    apply_start_values(&inst, md, &mut pending, settable_in_instantiated)?;
    inst.enter_initialization_mode()?;
    apply_start_values(&inst, md, &mut pending, settable_in_initialization_mode)?;
    if let Some(inp) = &inputs {
        inp.apply(&inst, time, false)?;
    }
    inst.exit_initialization_mode()?;
    if !pending.is_empty() {
        let names: Vec<&str> = pending.iter().map(|(n, _)| n.as_str()).collect();
        return Err(MasterError::Simulation(format!(
            "the start values for the following variables could not be set: {}",
            names.join(", ")
        )));
    }

    recorder.sample(&inst, time, sink)?;
    let mut n_steps: u64 = 0;
    let mut discards = 0usize;
    loop {
        if time > stop || isclose(time, stop) {
            break;
        }
        let next_regular = start + (n_steps + 1) as f64 * step;
        let mut next = next_regular;
        let next_input_event = inputs.as_ref().map_or(f64::INFINITY, |i| i.next_event(time));
        if can_vary && next > next_input_event && !isclose(next, next_input_event) {
            next = next_input_event;
        }
        if next > stop && !isclose(next, stop) {
            if can_vary {
                next = stop;
            } else {
                break;
            }
        }
        let step_size = next - time;
        if let Some(inp) = &inputs {
            inp.apply(&inst, time, true)?;
        }
        match inst.do_step(time, step_size)? {
            StepStatus::Ok => {
                discards = 0;
                time = next;
            }
            StepStatus::Discard => {
                if inst.terminated()? {
                    time = inst.last_successful_time()?;
                    recorder.sample(&inst, time, sink)?;
                    break;
                }
                discards += 1;
                if discards > MAX_DISCARD_RETRIES {
                    return Err(MasterError::Simulation(format!(
                        "fmi2DoStep at t = {time:?} was discarded {discards} times in a row without fmi2Terminated"
                    )));
                }
            }
        }
        recorder.sample(&inst, time, sink)?;
        if let Some(p) = &o.progress {
            (p.0)(time);
        }
        if isclose(time, next_regular) {
            n_steps += 1;
        }
    }
    inst.terminate()?;
    drop(inst);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both writers empty a file that has content first (so nothing of it stays at the end)
    /// and take an empty one or a new one as it is.
    #[test]
    fn csv_writers_replace_what_the_file_held() {
        let dir = tempfile::tempdir().unwrap();
        let r = SimResult {
            columns: vec!["time".into(), "x".into()],
            kinds: vec![ColumnKind::Real, ColumnKind::Real],
            rows: vec![vec![0.0, 1.5]],
        };
        let want = "time,x\n0.0,1.5\n";
        for (name, before) in
            [("long.csv", Some("y".repeat(10_000))), ("empty.csv", Some(String::new())), ("new.csv", None)]
        {
            for streamed in [false, true] {
                let path = dir.path().join(name);
                let _ = std::fs::remove_file(&path);
                if let Some(text) = &before {
                    std::fs::write(&path, text).unwrap();
                }
                if streamed {
                    let mut f = CsvFile::create(&path).unwrap();
                    f.columns(&r.columns, &r.kinds).unwrap();
                    f.row(&r.rows[0]).unwrap();
                    f.finish().unwrap();
                } else {
                    r.to_csv(&path).unwrap();
                }
                assert_eq!(std::fs::read_to_string(&path).unwrap(), want, "{name}, streamed {streamed}");
            }
        }
    }

    /// The streamed CSV is the text of `SimResult::to_csv` whether the rows come faster than
    /// the writer thread takes them (it never sleeps) or slower (it sleeps between looks and
    /// is woken at the end), and a sink dropped mid-run ends its thread at once.
    #[test]
    fn csv_file_streams_every_row_at_any_pace() {
        let dir = tempfile::tempdir().unwrap();
        let columns = ["time".to_string(), "x".to_string(), "n".to_string()];
        let kinds = [ColumnKind::Real, ColumnKind::Real, ColumnKind::Integer];
        for (case, rows, pause_every) in [("fast", 3 * CSV_CHUNK_ROWS + 17, 0), ("slow", CSV_CHUNK_ROWS + 5, 600)] {
            let path = dir.path().join(format!("{case}.csv"));
            let mut f = CsvFile::create(&path).unwrap();
            f.columns(&columns, &kinds).unwrap();
            let mut all = SimResult { columns: columns.to_vec(), kinds: kinds.to_vec(), rows: vec![] };
            for k in 0..rows {
                let row = [k as f64 * 1e-3, (k as f64).sin(), (k % 7) as f64];
                f.row(&row).unwrap();
                all.rows.push(row.to_vec());
                if pause_every > 0 && k % pause_every == 0 {
                    std::thread::sleep(std::time::Duration::from_millis(3));
                }
            }
            let t0 = std::time::Instant::now();
            assert_eq!(f.finish().unwrap(), (rows as u64, 3), "{case}");
            assert!(t0.elapsed() < std::time::Duration::from_secs(1), "{case}: the end waited {:?}", t0.elapsed());
            let want = dir.path().join(format!("{case}_want.csv"));
            all.to_csv(&want).unwrap();
            assert_eq!(std::fs::read(&path).unwrap(), std::fs::read(&want).unwrap(), "{case}");
        }
        let mut f = CsvFile::create(dir.path().join("dropped.csv")).unwrap();
        f.columns(&columns, &kinds).unwrap();
        f.row(&[0.0, 1.0, 2.0]).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(30)); // the writer at its longest nap
        let t0 = std::time::Instant::now();
        drop(f);
        assert!(t0.elapsed() < std::time::Duration::from_millis(500), "the drop waited {:?}", t0.elapsed());
    }

    /// A run that fills the queue while the writer sleeps wakes it rather than waiting for
    /// its nap to end (a fast stretch after a slow one: the naps have grown to the longest).
    /// Here the naps are 30 s, so a run that waited out even one would take that long.
    #[test]
    fn a_full_queue_wakes_the_sleeping_writer() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("full.csv");
        let nap = std::time::Duration::from_secs(30);
        let mut f = CsvFile::create_with_naps(&path, (nap, nap)).unwrap();
        f.columns(&["time".to_string(), "x".to_string()], &[ColumnKind::Real, ColumnKind::Real]).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(100)); // the writer has found no chunk: asleep
        let rows = (CSV_QUEUE + 3) * CSV_CHUNK_ROWS;
        let t0 = std::time::Instant::now();
        for k in 0..rows {
            f.row(&[k as f64, 0.5]).unwrap();
        }
        assert_eq!(f.finish().unwrap(), (rows as u64, 2));
        let took = t0.elapsed();
        assert!(took < std::time::Duration::from_secs(10), "the run waited for the writer's nap: {took:?}");
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), rows + 1);
        assert_eq!(text.lines().last(), Some(format!("{}.0,0.5", rows - 1).as_str()));
    }

    #[test]
    fn isclose_matches_python() {
        assert!(isclose(1.0, 1.0 + 1e-10));
        assert!(!isclose(1.0, 1.0 + 1e-8));
        assert!(!isclose(0.0, 1e-300)); // abs_tol = 0
        assert!(isclose(f64::INFINITY, f64::INFINITY));
        assert!(!isclose(f64::INFINITY, 1e308));
    }

    #[test]
    fn auto_interval_matches_fmpy() {
        // fmpy.util.auto_interval(1.0) == 0.002, (10.0) == 0.02, (3.0) == 0.005
        assert_eq!(auto_interval(1.0), 0.002);
        assert_eq!(auto_interval(10.0), 0.02);
        assert_eq!(auto_interval(3.0), 0.005);
    }
}
