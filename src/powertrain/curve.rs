//! Piecewise-linear tables over one argument, read from small CSV files: the engine's torque
//! curves over speed and the driver's target speed over time or distance.
//!
//! Lookup: linear between the rows, the end values held beyond the ends (no extrapolation).

// `!(a > b)` is deliberate: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::{Path, PathBuf};

/// Columns `ys[c][k]` over the strictly increasing arguments `x[k]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub x: Vec<f64>,
    pub ys: Vec<Vec<f64>>,
}

impl Curve {
    /// A table from rows (x, y_1 … y_m); `what` names the table in errors. The arguments must be
    /// finite and strictly increasing, the values finite; at least two rows.
    pub fn from_rows(what: &str, arg: &str, rows: &[(usize, Vec<f64>)]) -> Result<Curve, String> {
        if rows.len() < 2 {
            return Err(format!("{what}: {} row(s); a table needs at least two", rows.len()));
        }
        let m = rows[0].1.len() - 1;
        let mut x = Vec::with_capacity(rows.len());
        let mut ys = vec![Vec::with_capacity(rows.len()); m];
        for (k, (line, r)) in rows.iter().enumerate() {
            if let Some(v) = r.iter().find(|v| !v.is_finite()) {
                return Err(format!("{what}:{line}: {v} is not a finite number"));
            }
            if k > 0 && !(r[0] > x[k - 1]) {
                return Err(format!(
                    "{what}:{line}: {arg} = {} is not greater than the previous row's {}: the table must increase strictly in {arg}",
                    r[0],
                    x[k - 1]
                ));
            }
            x.push(r[0]);
            for (c, col) in ys.iter_mut().enumerate() {
                col.push(r[c + 1]);
            }
        }
        Ok(Curve { x, ys })
    }

    /// The values of every column at `at`: linear between rows, held beyond the ends.
    #[inline]
    pub fn eval<const M: usize>(&self, at: f64) -> [f64; M] {
        let x = &self.x;
        let n = x.len();
        if !(at > x[0]) {
            return std::array::from_fn(|c| self.ys[c][0]);
        }
        if at >= x[n - 1] {
            return std::array::from_fn(|c| self.ys[c][n - 1]);
        }
        // The interval [x[k], x[k+1]] holding `at` (x[0] < at < x[n-1]).
        let k = x.partition_point(|&xi| xi <= at) - 1;
        let s = (at - x[k]) / (x[k + 1] - x[k]);
        std::array::from_fn(|c| {
            let y = &self.ys[c];
            y[k] + s * (y[k + 1] - y[k])
        })
    }

    /// Largest value of column `c`.
    pub fn max(&self, c: usize) -> f64 {
        self.ys[c].iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The file `name` of parameter `param`: absolute, or relative to the FMU's resources folder.
pub fn resolve(param: &str, name: &str, resource_dir: Option<&Path>) -> Result<PathBuf, String> {
    let p = Path::new(name);
    if p.is_absolute() {
        return Ok(p.to_path_buf());
    }
    match resource_dir {
        Some(d) => Ok(d.join(p)),
        None => Err(format!(
            "{param} = \"{name}\" is a relative path, but the importer gave no resources location to resolve it against; give an absolute path"
        )),
    }
}

/// Numbered rows of a table: (line number in the file, values).
pub type Rows = Vec<(usize, Vec<f64>)>;

/// Reads a CSV table: `#` starts a comment line, the first other line is the header (its column
/// names are returned, trimmed), every further line holds `columns` numbers separated by commas.
/// Errors name `file:line` and the text that is wrong.
pub fn read_csv(path: &Path, columns: usize) -> Result<(Vec<String>, Rows), String> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{shown}: cannot read it: {e}"))?;
    let mut header: Option<Vec<String>> = None;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != columns {
            return Err(format!("{shown}:{}: {} column(s) where {columns} were expected: {l:?}", i + 1, cells.len()));
        }
        if header.is_none() {
            header = Some(cells.iter().map(|s| s.to_string()).collect());
            continue;
        }
        let mut r = Vec::with_capacity(columns);
        for c in cells {
            r.push(c.parse::<f64>().map_err(|_| format!("{shown}:{}: {c:?} is not a number", i + 1))?);
        }
        rows.push((i + 1, r));
    }
    let header = header.ok_or_else(|| format!("{shown}: no header line and no rows"))?;
    Ok((header, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lookup_is_linear_and_held_beyond_the_ends() {
        let c = Curve::from_rows("t", "x", &[(1, vec![0.0, 1.0, 10.0]), (2, vec![2.0, 3.0, 0.0])]).unwrap();
        assert_eq!(c.eval::<2>(-1.0), [1.0, 10.0]);
        assert_eq!(c.eval::<2>(1.0), [2.0, 5.0]);
        assert_eq!(c.eval::<2>(5.0), [3.0, 0.0]);
        assert_eq!(c.max(1), 10.0);
    }

    #[test]
    fn a_table_not_increasing_is_refused_with_its_line() {
        let e = Curve::from_rows("f.csv", "x", &[(3, vec![0.0, 1.0]), (4, vec![2.0, 1.0]), (5, vec![2.0, 1.0])])
            .unwrap_err();
        assert!(e.contains("f.csv:5") && e.contains("x = 2 is not greater"), "{e}");
        assert!(Curve::from_rows("f", "x", &[(1, vec![0.0, 1.0])]).unwrap_err().contains("at least two"));
        let e = Curve::from_rows("f", "x", &[(1, vec![0.0, 1.0]), (2, vec![1.0, f64::NAN])]).unwrap_err();
        assert!(e.contains("f:2"), "{e}");
    }

    #[test]
    fn csv_reader_names_the_bad_cell() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        std::fs::write(&p, "# c\nx, y\n0, 1\n1, 2x\n").unwrap();
        let e = read_csv(&p, 2).unwrap_err();
        assert!(e.contains("a.csv:4") && e.contains("\"2x\""), "{e}");
        std::fs::write(&p, "x, y\n0, 1\n1, 2\n").unwrap();
        let (h, rows) = read_csv(&p, 2).unwrap();
        assert_eq!(h, vec!["x", "y"]);
        assert_eq!(rows[1], (3, vec![1.0, 2.0]));
        assert!(read_csv(&p, 3).unwrap_err().contains("a.csv:1"));
        assert!(resolve("p", "r.csv", None).unwrap_err().contains("relative"));
    }
}
