//! The master's CSV output: 10⁶ rows of two Real columns (time = k·1 ms and
//! a tyre load that changes every row, 17 significant digits), i.e. 2·10⁶
//! values, written (a) by `wheelroad::master::csv::CsvWriter` into memory,
//! (b) by the streaming sink `CsvFile` into a file (what `wheelroad simulate
//! --output` does), and (c) the former way, `write!("{v:?}")` per value into a
//! String, for comparison. Criterion reports values per second.
//! Target (issue 15): at least 25 M values/s.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use wheelroad::master::csv::CsvWriter;
use wheelroad::master::simulate::{ColumnKind, CsvFile, RowSink};

const ROWS: usize = 1_000_000;

fn rows() -> Vec<[f64; 2]> {
    (0..ROWS)
        .map(|k| {
            let t = k as f64 * 1e-3;
            [t, 33_207.607_304_038 + 1_500.0 * (7.0 * t).sin() + 300.0 * (31.0 * t).sin()]
        })
        .collect()
}

fn csv(c: &mut Criterion) {
    let data = rows();
    let columns = ["time".to_string(), "tyre.frontRight.Fz".to_string()];
    let kinds = [ColumnKind::Real, ColumnKind::Real];
    let mut g = c.benchmark_group("csv_2e6_values");
    g.throughput(Throughput::Elements(2 * ROWS as u64)).sample_size(10).measurement_time(Duration::from_secs(8));
    let mut out: Vec<u8> = Vec::with_capacity(ROWS * 32);
    g.bench_function("a_csv_writer_to_memory", |b| {
        b.iter(|| {
            out.clear();
            let mut w = CsvWriter::new(&mut out, &columns, &kinds).expect("a header");
            for r in &data {
                w.row(r).expect("a row into memory");
            }
            w.finish().expect("flushing into memory");
            black_box(out.len())
        })
    });
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("out.csv");
    g.bench_function("b_csv_file_streamed", |b| {
        b.iter(|| {
            let mut f = CsvFile::create(&path).expect("a CSV file");
            f.columns(&columns, &kinds).expect("the header");
            for r in &data {
                f.row(r).expect("a row");
            }
            black_box(f.finish().expect("the file is written"))
        })
    });
    let mut s = String::with_capacity(ROWS * 32);
    g.bench_function("c_former_debug_format", |b| {
        b.iter(|| {
            s.clear();
            s.push_str(&columns.join(","));
            s.push('\n');
            for r in &data {
                let _ = write!(s, "{:?},{:?}", r[0], r[1]);
                s.push('\n');
            }
            black_box(s.len())
        })
    });
    g.finish();
    // The same text both ways (round trip exact either way; see src/master/csv.rs for ties).
    let text = String::from_utf8(out).expect("ASCII CSV");
    let mut same = 0usize;
    for (a, b) in text.lines().zip(s.lines()) {
        same += usize::from(a == b);
    }
    println!("identical lines to the former {{:?}} text: {same} of {}", ROWS + 1);
}

criterion_group!(benches, csv);
criterion_main!(benches);
