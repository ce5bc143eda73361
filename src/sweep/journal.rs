//! The journal of a sweep (docs/sweep.md, "An interrupted sweep"): every finished run's row,
//! appended and flushed as the run finishes, so a sweep that is killed (a reboot, a time limit,
//! Ctrl-C) loses only the runs in flight; `wheelroad sweep --resume` reads it back and runs only
//! the rest. The journal belongs to one SPEC and one FMU: its first line holds a hash of the
//! SPEC's text and of the .fmu's bytes, and a journal of another is refused.
//!
//! Format (text, one line each):
//!
//! ```text
//! # wheelroad sweep journal 1 <hash>
//! <run> ok <statistic> <statistic> …     (Rust's shortest round-trip f64 text, NaN, inf)
//! <run> err <the error, one line>
//! ```
//!
//! A last line without its line end (the process killed while writing it) is ignored.

use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use super::spec::{Spec, Target};

/// The first words of a journal's first line.
const MAGIC: &str = "# wheelroad sweep journal 1";

/// A run's result as the table holds it: the statistics or the error.
pub type Outcome = Result<Vec<f64>, String>;

/// The journal next to the table `out`: `<out>.journal`.
pub fn path_for(out: &Path) -> PathBuf {
    let mut p = out.as_os_str().to_owned();
    p.push(".journal");
    PathBuf::from(p)
}

/// The hash a journal is for: the SPEC file's text and, for an FMU SPEC, the .fmu's bytes (a
/// rebuilt FMU gives other results).
pub fn fingerprint(spec_text: &str, spec: &Spec) -> Result<String, String> {
    let mut h = crate::model::fnv1a_128(spec_text.as_bytes());
    if let Target::Fmu(p) = &spec.target {
        let bytes = std::fs::read(p).map_err(|e| format!("$.fmu: {}: {e}", p.display()))?;
        h ^= crate::model::fnv1a_128(&bytes).rotate_left(1);
    }
    Ok(format!("{h:032x}"))
}

/// Reads the runs of the journal at `path` written for `fingerprint`. Errors: it cannot be
/// read, it is not a journal, or it is another SPEC's or FMU's.
pub fn read(path: &Path, fingerprint: &str) -> Result<HashMap<usize, Outcome>, String> {
    let f = File::open(path).map_err(|e| format!("cannot read the journal {}: {e}", path.display()))?;
    let mut lines = Vec::new();
    let mut r = BufReader::new(f);
    loop {
        let mut l = String::new();
        let n = r.read_line(&mut l).map_err(|e| format!("cannot read the journal {}: {e}", path.display()))?;
        if n == 0 || !l.ends_with('\n') {
            break; // the end, or a line cut off by a kill
        }
        lines.push(l.trim_end_matches('\n').to_owned());
    }
    let head = lines.first().map(String::as_str).unwrap_or("");
    match head.strip_prefix(MAGIC).map(str::trim) {
        None => return Err(format!("{} is not a sweep journal (its first line is {head:?})", path.display())),
        Some(h) if h != fingerprint => {
            return Err(format!(
                "the journal {} belongs to another SPEC or FMU (they changed since it was written): \
                 remove it to start afresh",
                path.display()
            ))
        }
        Some(_) => {}
    }
    let mut runs = HashMap::new();
    for (k, l) in lines.iter().enumerate().skip(1) {
        let bad = || format!("{}:{}: not a journal line: {l:?}", path.display(), k + 1);
        let mut w = l.splitn(3, ' ');
        let run: usize = w.next().and_then(|x| x.parse().ok()).ok_or_else(bad)?;
        let outcome = match (w.next(), w.next()) {
            (Some("ok"), rest) => Ok(rest
                .unwrap_or("")
                .split(' ')
                .filter(|x| !x.is_empty())
                .map(|x| x.parse::<f64>().map_err(|_| bad()))
                .collect::<Result<Vec<_>, _>>()?),
            (Some("err"), Some(e)) => Err(e.to_owned()),
            _ => return Err(bad()),
        };
        runs.insert(run, outcome);
    }
    Ok(runs)
}

/// An open journal that rows are appended to (from the worker threads).
pub struct Journal {
    file: Mutex<File>,
    /// The first append that failed (the sweep goes on; its table is still whole).
    failed: Mutex<Option<String>>,
}

impl Journal {
    /// Creates the journal at `path` for `fingerprint` (it must not exist), or opens the one
    /// [`read`] accepted to append to it (`resume`), cut back to its last whole line (a line
    /// the kill cut off would otherwise run into the next one).
    pub fn open(path: &Path, fingerprint: &str, resume: bool) -> Result<Journal, String> {
        let err = |e: std::io::Error| format!("cannot write the journal {}: {e}", path.display());
        let file = if resume {
            let whole = std::fs::read(path).map_err(err)?.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let f = OpenOptions::new().append(true).open(path).map_err(err)?;
            f.set_len(whole as u64).map_err(err)?;
            f
        } else {
            let mut f = OpenOptions::new().write(true).create_new(true).open(path).map_err(err)?;
            writeln!(f, "{MAGIC} {fingerprint}").and_then(|_| f.flush()).map_err(err)?;
            f
        };
        Ok(Journal { file: Mutex::new(file), failed: Mutex::new(None) })
    }

    /// Appends like [`Journal::append`] and keeps the first failure for [`Journal::failure`].
    pub fn record(&self, run: usize, outcome: &Outcome) {
        if let Err(e) = self.append(run, outcome) {
            if let Ok(mut f) = self.failed.lock() {
                f.get_or_insert_with(|| format!("run {run}: {e}"));
            }
        }
    }

    /// The first append that failed, if one did.
    pub fn failure(&self) -> Option<String> {
        self.failed.lock().ok().and_then(|f| f.clone())
    }

    /// Appends run `run`'s outcome as one line, written and flushed at once.
    pub fn append(&self, run: usize, outcome: &Outcome) -> std::io::Result<()> {
        let mut line = format!("{run} ");
        match outcome {
            Ok(stats) => {
                line.push_str("ok");
                for x in stats {
                    line.push_str(&format!(" {x:?}"));
                }
            }
            Err(e) => {
                line.push_str("err ");
                line.push_str(&e.replace(['\n', '\r'], " "));
            }
        }
        line.push('\n');
        let mut f = self.file.lock().map_err(|_| std::io::Error::other("the journal's lock is poisoned"))?;
        f.write_all(line.as_bytes())?;
        f.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows round-trip exactly (NaN, infinities, the shortest f64 text, errors with commas and
    /// spaces); a last line cut off is ignored; another SPEC's journal and a file that is not a
    /// journal are refused.
    #[test]
    fn rows_round_trip_and_foreign_journals_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.csv.journal");
        let j = Journal::open(&p, "abc", false).unwrap();
        let rows: Vec<(usize, Outcome)> = vec![
            (3, Ok(vec![0.1 + 0.2, f64::NAN, f64::INFINITY, -0.0, 1e-300, 33207.607304038])),
            (0, Err("body.mass = -5 kg is not physical, it must be >= 1 kg".into())),
            (7, Ok(vec![])),
        ];
        for (r, o) in &rows {
            j.append(*r, o).unwrap();
        }
        assert!(Journal::open(&p, "abc", false).is_err(), "a journal is never overwritten");
        drop(j);
        std::fs::OpenOptions::new().append(true).open(&p).unwrap().write_all(b"9 ok 1.0 2.").unwrap();
        let back = read(&p, "abc").unwrap();
        assert_eq!(back.len(), 3, "the cut-off line is ignored");
        for (r, o) in &rows {
            match (o, &back[r]) {
                (Ok(a), Ok(b)) => {
                    assert_eq!(
                        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
                    )
                }
                (Err(a), Err(b)) => assert_eq!(a, b),
                _ => panic!("run {r}: {o:?} vs {:?}", back[r]),
            }
        }
        // Resumed: the cut-off line is cut away before the next one is appended.
        let j = Journal::open(&p, "abc", true).unwrap();
        j.append(9, &Ok(vec![4.5])).unwrap();
        drop(j);
        let back = read(&p, "abc").unwrap();
        assert_eq!(back.len(), 4);
        assert_eq!(back[&9], Ok(vec![4.5]));
        assert!(read(&p, "abd").unwrap_err().contains("belongs to another SPEC or FMU"));
        let q = dir.path().join("other");
        std::fs::write(&q, "run,x\n").unwrap();
        assert!(read(&q, "abc").unwrap_err().contains("is not a sweep journal"));
        assert_eq!(path_for(Path::new("/a/b.csv")), Path::new("/a/b.csv.journal"));
    }
}
