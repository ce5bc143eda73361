//! Per-run statistics of one recorded signal x_1 … x_n (the samples at
//! times t ≥ the SPEC's `from`), docs/sweep.md "Statistics":
//!
//! - `min`, `max`: the extreme samples;
//! - `mean` = (1/n) Σ x_i (summed in sample order);
//! - `rms` = √((1/n) Σ x_i²), about zero (not about the mean);
//! - `std` = σ = √((1/n) Σ (x_i − mean)²), the population standard deviation;
//! - `dlc` = σ / mean, the dynamic load coefficient of a wheel load ("Dynamic
//!   load on pavement — numerical analysis": σ of the dynamic wheel load over
//!   the static load, which is the mean load on a level road);
//! - `final`: the last sample x_n;
//! - `pQ` (0 ≤ Q ≤ 100, e.g. `p95`, `p99.5`): the Q-th percentile, linear
//!   between order statistics (numpy's default "linear" method): with the
//!   sorted samples s_0 ≤ … ≤ s_{n−1} and h = (Q/100)·(n − 1),
//!   s_⌊h⌋ + (h − ⌊h⌋)·(s_⌊h⌋+1 − s_⌊h⌋).
//!
//! With no sample every statistic is NaN. The Python twin
//! (`python/wheelroad_dask/stats.py`) computes the same sums in the same order. The percentile is
//! `road::stats::quantile`.

use crate::road::stats::quantile;

/// One statistic of a signal.
#[derive(Debug, Clone, PartialEq)]
pub enum Statistic {
    Min,
    Max,
    Mean,
    Rms,
    Std,
    Dlc,
    Final,
    /// The percentile Q in [0, 100]; the name as written in the SPEC (`p95`).
    Percentile(f64, String),
}

/// The plain statistics' names, in the order the docs list them.
pub const NAMES: [&str; 7] = ["min", "max", "mean", "rms", "std", "dlc", "final"];

impl Statistic {
    /// Parses `min`, `max`, `mean`, `rms`, `std`, `dlc`, `final` or `pQ`.
    pub fn parse(s: &str) -> Result<Statistic, String> {
        Ok(match s {
            "min" => Statistic::Min,
            "max" => Statistic::Max,
            "mean" => Statistic::Mean,
            "rms" => Statistic::Rms,
            "std" => Statistic::Std,
            "dlc" => Statistic::Dlc,
            "final" => Statistic::Final,
            _ => {
                let q = s
                    .strip_prefix('p')
                    .and_then(|q| q.parse::<f64>().ok())
                    .filter(|q| q.is_finite() && (0.0..=100.0).contains(q) && !s[1..].starts_with(['+', '-']))
                    .ok_or_else(|| {
                        format!(
                            "{s:?} is not a statistic: give one of {} or a percentile pQ with 0 <= Q <= 100 (e.g. p95)",
                            NAMES.join(", ")
                        )
                    })?;
                Statistic::Percentile(q, s.to_owned())
            }
        })
    }

    /// The name in column headers (`max`, `p95`).
    pub fn name(&self) -> &str {
        match self {
            Statistic::Min => "min",
            Statistic::Max => "max",
            Statistic::Mean => "mean",
            Statistic::Rms => "rms",
            Statistic::Std => "std",
            Statistic::Dlc => "dlc",
            Statistic::Final => "final",
            Statistic::Percentile(_, s) => s,
        }
    }
}

/// The statistics `which` of the samples `x`, in that order.
pub fn compute(x: &[f64], which: &[Statistic]) -> Vec<f64> {
    if x.is_empty() {
        return vec![f64::NAN; which.len()];
    }
    let n = x.len() as f64;
    let (mut min, mut max, mut sum, mut sq) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
    for &v in x {
        min = min.min(v);
        max = max.max(v);
        sum += v;
        sq += v * v;
    }
    let mean = sum / n;
    let mut dev = 0.0;
    for &v in x {
        dev += (v - mean) * (v - mean);
    }
    let std = (dev / n).sqrt();
    let mut sorted: Option<Vec<f64>> = None;
    which
        .iter()
        .map(|s| match s {
            Statistic::Min => min,
            Statistic::Max => max,
            Statistic::Mean => mean,
            Statistic::Rms => (sq / n).sqrt(),
            Statistic::Std => std,
            Statistic::Dlc => std / mean,
            Statistic::Final => x[x.len() - 1],
            Statistic::Percentile(q, _) => {
                let s = sorted.get_or_insert_with(|| {
                    let mut s = x.to_vec();
                    s.sort_by(f64::total_cmp);
                    s
                });
                quantile(s, q / 100.0)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_a_known_signal() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        let which: Vec<Statistic> = ["min", "max", "mean", "rms", "std", "dlc", "final", "p95", "p50", "p0"]
            .iter()
            .map(|s| Statistic::parse(s).unwrap())
            .collect();
        let v = compute(&x, &which);
        assert_eq!(&v[..3], &[1.0, 5.0, 3.0]);
        assert!((v[3] - 11f64.sqrt()).abs() < 1e-15);
        assert!((v[4] - 2f64.sqrt()).abs() < 1e-15);
        assert!((v[5] - 2f64.sqrt() / 3.0).abs() < 1e-15);
        assert_eq!(v[6], 5.0);
        assert!((v[7] - 4.8).abs() < 1e-12);
        assert_eq!(&v[8..], &[3.0, 1.0]);
        assert!(compute(&[], &which).iter().all(|v| v.is_nan()));
    }

    #[test]
    fn bad_statistic_names() {
        for s in ["p101", "p-1", "pp", "median", "p", "p+5"] {
            assert!(Statistic::parse(s).unwrap_err().contains("is not a statistic"), "{s}");
        }
        assert_eq!(Statistic::parse("p99.5").unwrap().name(), "p99.5");
    }
}
