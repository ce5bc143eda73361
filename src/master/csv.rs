//! The master's CSV output: `time,<names>` then one line per row, written
//! through one buffer with no allocation per value.
//!
//! Reals are written in the shortest decimal form that reads back as the
//! same f64 (round trip exact): the Żmij algorithm (crate `zmij`) inside
//! 1e-4 ≤ |v| < 1e16, where its text is Rust's `{:?}` text (`0.0`, `0.001`,
//! `33207.607304038`) except that for a value exactly halfway between two
//! 17-digit decimals it may round the last digit the other way (both read back as
//! the same f64); outside that range, and for non-finite values, Rust's own
//! `{:?}` (`1e-7`, `1e16`, `NaN`, `inf`). Integers and Booleans are written
//! as integers (crate `itoa`). Every line ends with '\n'.

use std::io::{self, Write};

/// The kind of a result column (for printing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    Real,
    Integer,
    Boolean,
}

/// Bytes gathered before they are handed to the underlying writer.
const CHUNK: usize = 1 << 16;

/// Appends the shortest round-trip text of `v` to `out`.
#[inline]
pub fn push_real(out: &mut Vec<u8>, v: f64) {
    let a = v.abs();
    if (1e-4..1e16).contains(&a) || a == 0.0 {
        out.extend_from_slice(zmij::Buffer::new().format_finite(v).as_bytes());
    } else {
        push_real_slow(out, v);
    }
}

#[cold]
fn push_real_slow(out: &mut Vec<u8>, v: f64) {
    // Writing into a Vec<u8> cannot fail.
    let _ = write!(out, "{v:?}");
}

/// Appends `v` as an integer (Integer and Boolean columns hold whole numbers).
#[inline]
pub fn push_integer(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(itoa::Buffer::new().format(v as i64).as_bytes());
}

/// A CSV writer over `W` (a file, or a `Vec<u8>`): the header at
/// [`CsvWriter::new`], one line per [`CsvWriter::row`], everything handed
/// to `W` in chunks of 64 KiB (no `BufWriter` needed in front of it).
pub struct CsvWriter<W: Write> {
    out: W,
    buf: Vec<u8>,
    kinds: Vec<ColumnKind>,
    rows: u64,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header line `columns` (joined by ','); `kinds` says how
    /// each column's values are written.
    pub fn new(out: W, columns: &[String], kinds: &[ColumnKind]) -> io::Result<Self> {
        if columns.len() != kinds.len() {
            return Err(io::Error::other(format!("{} column names but {} column kinds", columns.len(), kinds.len())));
        }
        let mut w = CsvWriter { out, buf: Vec::with_capacity(CHUNK + 1024), kinds: kinds.to_vec(), rows: 0 };
        for (i, c) in columns.iter().enumerate() {
            if i > 0 {
                w.buf.push(b',');
            }
            w.buf.extend_from_slice(c.as_bytes());
        }
        w.buf.push(b'\n');
        Ok(w)
    }

    /// Writes one row (one value per column).
    #[inline]
    pub fn row(&mut self, row: &[f64]) -> io::Result<()> {
        if row.len() != self.kinds.len() {
            return Err(io::Error::other(format!("a row of {} values for {} columns", row.len(), self.kinds.len())));
        }
        for (i, (&v, kind)) in row.iter().zip(&self.kinds).enumerate() {
            if i > 0 {
                self.buf.push(b',');
            }
            match kind {
                ColumnKind::Real => push_real(&mut self.buf, v),
                ColumnKind::Integer | ColumnKind::Boolean => push_integer(&mut self.buf, v),
            }
        }
        self.buf.push(b'\n');
        self.rows += 1;
        if self.buf.len() >= CHUNK {
            self.out.write_all(&self.buf)?;
            self.buf.clear();
        }
        Ok(())
    }

    /// The rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The number of columns.
    pub fn columns(&self) -> usize {
        self.kinds.len()
    }

    /// Hands the rest to `W`, flushes it and returns it.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.write_all(&self.buf)?;
        self.buf.clear();
        self.out.flush()?;
        Ok(self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f64) -> String {
        let mut b = Vec::new();
        push_real(&mut b, v);
        String::from_utf8(b).unwrap()
    }

    #[test]
    fn reals_read_back_exactly_and_look_like_rusts_debug() {
        for v in [0.0, -0.0, 1.0, 0.001, 999.999, 1000.0, 0.1 + 0.2, 33207.607304038, 1e-4, 9.999999999999998e15] {
            assert_eq!(text(v), format!("{v:?}"), "{v:?}");
        }
        for v in [1e-5, -1e-300, 1e16, 1.5e300, 5e-324, f64::MAX, f64::MIN_POSITIVE] {
            assert_eq!(text(v), format!("{v:?}"), "{v:?}");
        }
        assert_eq!(text(f64::NAN), "NaN");
        assert_eq!(text(f64::INFINITY), "inf");
        assert_eq!(text(f64::NEG_INFINITY), "-inf");
        // A pseudo-random sweep of bit patterns: every finite value reads back to the same bits.
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() {
                let t = text(v);
                assert_eq!(t.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{t}");
            }
        }
    }

    #[test]
    fn integers_and_rows() {
        let cols = ["time".to_string(), "x".into(), "n".into(), "b".into()];
        let kinds = [ColumnKind::Real, ColumnKind::Real, ColumnKind::Integer, ColumnKind::Boolean];
        let mut w = CsvWriter::new(Vec::new(), &cols, &kinds).unwrap();
        w.row(&[0.0, -2.5, -2147483648.0, 1.0]).unwrap();
        w.row(&[0.001, 1e20, 7.0, 0.0]).unwrap();
        assert!(w.row(&[1.0]).is_err(), "a short row is refused");
        assert_eq!(w.rows(), 2);
        let s = String::from_utf8(w.finish().unwrap()).unwrap();
        assert_eq!(s, "time,x,n,b\n0.0,-2.5,-2147483648,1\n0.001,1e20,7,0\n");
        assert!(CsvWriter::new(Vec::new(), &cols, &kinds[..2]).is_err());
    }

    #[test]
    fn large_output_is_chunked_without_loss() {
        let cols = ["time".to_string(), "v".into()];
        let kinds = [ColumnKind::Real, ColumnKind::Real];
        let mut w = CsvWriter::new(Vec::new(), &cols, &kinds).unwrap();
        for k in 0..20_000 {
            w.row(&[k as f64 * 1e-3, (k as f64).sin()]).unwrap();
        }
        let s = String::from_utf8(w.finish().unwrap()).unwrap();
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines.len(), 20_001);
        for (k, l) in lines[1..].iter().enumerate() {
            let (t, v) = l.split_once(',').unwrap();
            assert_eq!(t.parse::<f64>().unwrap(), k as f64 * 1e-3);
            assert_eq!(v.parse::<f64>().unwrap(), (k as f64).sin());
        }
    }
}
