//! Statistics of a road track (docs/roads.md, "Statistics"): amplitude parameters, the
//! PSD estimated back from the samples in the Ω convention, the ISO class
//! fit, the amplitude histogram and normalised auto-/cross-correlations.
//!
//! Conventions: moments are population moments (divide by N). The PSD is
//! one-sided in the angular wave number Ω [rad/m], normalised so that
//! `Σ S(Ω_i) ΔΩ` equals the variance (Parseval): a harmonic `A cos(Ω_i x + φ)`
//! on the periodic grid gives exactly `S(Ω_i) = A²/(2ΔΩ)`.

use super::iso8608::{RoadClass, ISO_N_MAX, ISO_N_MIN, OMEGA0};
use super::{Result, RoadError};
use realfft::num_complex::Complex;
use realfft::RealFftPlanner;
use std::f64::consts::{PI, TAU};

/// Amplitude statistics of one track (heights in m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    /// Number of samples.
    pub n: usize,
    /// Mean z̄.
    pub mean: f64,
    /// Arithmetic mean deviation Ra = mean |z − z̄|.
    pub ra: f64,
    /// Root-mean-square deviation Rq = sqrt(variance).
    pub rq: f64,
    /// Variance (1/N) Σ (z − z̄)².
    pub variance: f64,
    /// RMS = sqrt(mean z²) (about zero, not about the mean).
    pub rms: f64,
    /// Skewness Rsk = m3 / Rq³.
    pub skewness: f64,
    /// Kurtosis Rku = m4 / Rq⁴ (3 for a Gaussian; not the excess).
    pub kurtosis: f64,
    /// Greatest depth (minimum height).
    pub min: f64,
    /// Largest height (maximum).
    pub max: f64,
    /// Total height max − min.
    pub total_height: f64,
}

impl Stats {
    /// Statistics of the samples `z` (non-empty). Skewness and kurtosis are
    /// NaN for a constant track.
    pub fn of(z: &[f64]) -> Result<Stats> {
        if z.is_empty() {
            return Err(RoadError::Invalid("statistics of an empty track".into()));
        }
        let n = z.len() as f64;
        let mean = z.iter().sum::<f64>() / n;
        let (mut m1, mut m2, mut m3, mut m4, mut sq) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in z {
            let d = v - mean;
            let d2 = d * d;
            m1 += d.abs();
            m2 += d2;
            m3 += d2 * d;
            m4 += d2 * d2;
            sq += v * v;
            min = min.min(v);
            max = max.max(v);
        }
        let variance = m2 / n;
        let rq = variance.sqrt();
        Ok(Stats {
            n: z.len(),
            mean,
            ra: m1 / n,
            rq,
            variance,
            rms: (sq / n).sqrt(),
            skewness: (m3 / n) / (rq * variance),
            kurtosis: (m4 / n) / (variance * variance),
            min,
            max,
            total_height: max - min,
        })
    }
}

/// The population standard deviation of the samples `v` (any quantity, in its unit), 0 for no
/// samples; the time histories' σ of `vehicle::track_system` and `study::braking`:
///
/// ```text
/// σ = √( (1/N) Σ (v_i − v̄)² ),   v̄ = (1/N) Σ v_i   (summed in sample order)
/// ```
///
/// It is [`Stats::of`]'s `rq` (the same sums in the same order), without the other moments.
pub fn std_of(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n).sqrt()
}

/// The `q`-quantile (q in 0–1, clamped) of sorted data, linear between order statistics (numpy's
/// default "linear" method); NaN for no data:
///
/// ```text
/// h = q (N − 1),   i = ⌊h⌋,   Q(q) = x_(i) + (h − i) (x_(i+1) − x_(i))
/// ```
///
/// The pavement study's 95 % load and the sweep's percentiles.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = q.clamp(0.0, 1.0) * (n - 1) as f64;
    let i = h.floor() as usize;
    if i + 1 >= n {
        return sorted[n - 1];
    }
    sorted[i] + (h - i as f64) * (sorted[i + 1] - sorted[i])
}

/// A one-sided PSD estimate in Ω: `s[i]` [m²/(rad/m)] at `omega[i]` [rad/m].
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Angular wave numbers Ω_i = i·ΔΩ, i = 1 … (no DC).
    pub omega: Vec<f64>,
    /// S(Ω_i).
    pub s: Vec<f64>,
    /// Resolution ΔΩ.
    pub d_omega: f64,
}

fn check_dx(dx: f64) -> Result<()> {
    if dx > 0.0 && dx.is_finite() {
        Ok(())
    } else {
        Err(RoadError::Invalid(format!("dx = {dx} must be positive")))
    }
}

/// Periodogram of the whole record with a rectangular window:
/// `S(Ω_i) = 2|X_i|²/(N² ΔΩ)` for i = 1 … N/2 − 1 and `|X_{N/2}|²/(N² ΔΩ)` at
/// Nyquist (N even), `X_i = Σ_k (z_k − z̄) e^{−2πi ik/N}`, `ΔΩ = 2π/(NΔx)`.
/// For a periodic record (a generated road over its period) this recovers
/// the harmonic amplitudes exactly: `S(Ω_i) = A_i²/(2ΔΩ)`.
pub fn periodogram(z: &[f64], dx: f64) -> Result<Psd> {
    check_dx(dx)?;
    let n = z.len();
    if n < 4 {
        return Err(RoadError::Invalid("a periodogram needs at least 4 samples".into()));
    }
    let w = vec![1.0; n];
    let (omega, s, dw) = windowed(z, dx, &w);
    Ok(Psd { omega, s, d_omega: dw })
}

/// `S_i = c_i |Σ w_k (z_k − z̄_w) e^{−2πi ik/N}|² / (ΔΩ · N · Σ w_k²)`,
/// c_i = 2 except at Nyquist (1).
fn windowed(z: &[f64], dx: f64, w: &[f64]) -> (Vec<f64>, Vec<f64>, f64) {
    let n = z.len();
    let mean = z.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<f64> = z.iter().zip(w).map(|(v, w)| (v - mean) * w).collect();
    let mut planner = RealFftPlanner::<f64>::new();
    let r2c = planner.plan_fft_forward(n);
    let mut spec = r2c.make_output_vec();
    r2c.process(&mut buf, &mut spec).expect("buffer lengths match the plan");
    let dw = TAU / (n as f64 * dx);
    let sw2: f64 = w.iter().map(|w| w * w).sum();
    let norm = 1.0 / (dw * n as f64 * sw2);
    let last = n / 2;
    let mut omega = Vec::with_capacity(last);
    let mut s = Vec::with_capacity(last);
    for (i, x) in spec.iter().enumerate().take(last + 1).skip(1) {
        let c = if n.is_multiple_of(2) && i == last { 1.0 } else { 2.0 };
        omega.push(i as f64 * dw);
        s.push(c * x.norm_sqr() * norm);
    }
    (omega, s, dw)
}

/// Welch estimate: segments of `segment` samples, 50 % overlap, periodic
/// Hann window `w_k = sin²(πk/M)`, each segment's mean removed, the
/// windowed periodograms (normalised by Σw², so white noise keeps its
/// level) averaged. Fewer samples than one segment → an error.
pub fn welch(z: &[f64], dx: f64, segment: usize) -> Result<Psd> {
    check_dx(dx)?;
    if segment < 8 || segment > z.len() {
        return Err(RoadError::Invalid(format!("Welch segment of {segment} samples for a track of {}", z.len())));
    }
    let w: Vec<f64> = (0..segment).map(|k| (PI * k as f64 / segment as f64).sin().powi(2)).collect();
    let step = segment / 2;
    let mut acc: Option<(Vec<f64>, Vec<f64>, f64)> = None;
    let mut count = 0usize;
    let mut start = 0;
    while start + segment <= z.len() {
        let (om, s, dw) = windowed(&z[start..start + segment], dx, &w);
        match &mut acc {
            None => acc = Some((om, s, dw)),
            Some((_, a, _)) => a.iter_mut().zip(&s).for_each(|(a, s)| *a += s),
        }
        count += 1;
        start += step;
    }
    let (omega, mut s, d_omega) = acc.expect("at least one segment");
    s.iter_mut().for_each(|v| *v /= count as f64);
    Ok(Psd { omega, s, d_omega })
}

/// Result of the ISO 8608 fit `log S = log S(Ω0) − w·log(Ω/Ω0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoFit {
    /// Fitted S(Ω0) [m²/(rad/m)].
    pub s0: f64,
    /// Fitted waviness w.
    pub waviness: f64,
    /// The class whose [lower, upper) contains the fitted S(Ω0).
    pub class: Option<RoadClass>,
    /// Number of PSD points used.
    pub points: usize,
}

/// Least-squares fit of `ln S` against `ln Ω` over the ISO band
/// 0.011 … 2.83 cycle/m (Ω = 2πn), restricted to the estimate's range and
/// to positive values. Unweighted in ln: exact for a generated road's
/// periodogram; for measured data fit a Welch estimate (a raw periodogram's
/// ln is biased by −0.577, Euler's γ).
pub fn fit_iso(psd: &Psd) -> Result<IsoFit> {
    let (lo, hi) = (TAU * ISO_N_MIN, TAU * ISO_N_MAX);
    let pts: Vec<(f64, f64)> = psd
        .omega
        .iter()
        .zip(&psd.s)
        .filter(|(w, s)| **w >= lo && **w <= hi && **s > 0.0)
        .map(|(w, s)| ((w / OMEGA0).ln(), s.ln()))
        .collect();
    if pts.len() < 2 {
        return Err(RoadError::Invalid("fewer than 2 PSD points in the ISO band".into()));
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx == 0.0 {
        return Err(RoadError::Invalid("PSD points in the ISO band span no range of Ω".into()));
    }
    let slope = sxy / sxx;
    let s0 = (my - slope * mx).exp();
    Ok(IsoFit { s0, waviness: -slope, class: RoadClass::from_s0(s0), points: pts.len() })
}

/// Amplitude histogram: `bins` equal bins over [min, max] (the last bin
/// includes max).
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// `bins + 1` bin edges.
    pub edges: Vec<f64>,
    /// Counts per bin.
    pub counts: Vec<usize>,
}

/// Histogram of the samples in `bins` bins.
pub fn histogram(z: &[f64], bins: usize) -> Result<Histogram> {
    if z.is_empty() || bins == 0 {
        return Err(RoadError::Invalid("histogram of an empty track or with 0 bins".into()));
    }
    let min = z.iter().copied().fold(f64::INFINITY, f64::min);
    let max = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let width = (max - min) / bins as f64;
    let edges = (0..=bins).map(|i| if i == bins { max } else { min + i as f64 * width }).collect();
    let mut counts = vec![0usize; bins];
    for &v in z {
        let b = if width > 0.0 { ((v - min) / width) as usize } else { 0 };
        counts[b.min(bins - 1)] += 1;
    }
    Ok(Histogram { edges, counts })
}

/// A normalised correlation over lags 0 … N−1 (circular) or −(N−1) … N−1
/// (linear; `values[0]` is lag −(N−1)).
#[derive(Debug, Clone, PartialEq)]
pub struct Correlation {
    /// Lags in samples, one per value.
    pub lags: Vec<i64>,
    /// ρ(m) = Σ_k ã_k b̃_{k+m} / sqrt(Σã² Σb̃²), ã = a − ā.
    pub values: Vec<f64>,
    /// ρ(0), computed directly in the time domain (so identical tracks give
    /// exactly 1).
    pub zero_lag: f64,
    /// The largest ρ over all lags, and its lag.
    pub max: f64,
    /// The lag of `max`.
    pub max_lag: i64,
}

/// Normalised auto-correlation of a track (see [`cross_correlation`]).
pub fn autocorrelation(z: &[f64], circular: bool) -> Result<Correlation> {
    cross_correlation(z, z, circular)
}

/// Normalised cross-correlation ρ(m) = Σ_k ã_k b̃_{k+m}/sqrt(Σã² Σb̃²) via
/// FFT: circular (indices mod N, for periodic roads) or linear (zero padded
/// to ≥ 2N − 1, the sum over the overlap; for measured roads).
pub fn cross_correlation(a: &[f64], b: &[f64], circular: bool) -> Result<Correlation> {
    let n = a.len();
    if n == 0 || b.len() != n {
        return Err(RoadError::Invalid(format!("correlation of tracks of {} and {} samples", n, b.len())));
    }
    let center = |z: &[f64]| {
        let m = z.iter().sum::<f64>() / n as f64;
        z.iter().map(|v| v - m).collect::<Vec<f64>>()
    };
    let (ca, cb) = (center(a), center(b));
    let saa: f64 = ca.iter().map(|v| v * v).sum();
    let sbb: f64 = cb.iter().map(|v| v * v).sum();
    let norm = (saa * sbb).sqrt();
    if norm == 0.0 {
        return Err(RoadError::Invalid("correlation of a constant track".into()));
    }
    let zero_lag = ca.iter().zip(&cb).map(|(x, y)| x * y).sum::<f64>() / norm;
    let len = if circular { n } else { (2 * n - 1).next_power_of_two() };
    let mut planner = RealFftPlanner::<f64>::new();
    let r2c = planner.plan_fft_forward(len);
    let c2r = planner.plan_fft_inverse(len);
    let spectrum = |z: &[f64]| {
        let mut buf = vec![0.0; len];
        buf[..n].copy_from_slice(z);
        let mut s = r2c.make_output_vec();
        r2c.process(&mut buf, &mut s).expect("lengths match");
        s
    };
    let fa = spectrum(&ca);
    let fb = spectrum(&cb);
    // c(m) = Σ_k a_k b_{k+m}  ⇔  C = conj(A)·B
    let mut prod: Vec<Complex<f64>> = fa.iter().zip(&fb).map(|(x, y)| x.conj() * y).collect();
    // the end bins of a product of real signals' spectra are real up to
    // round-off; realfft insists they are exactly real
    prod[0].im = 0.0;
    if len % 2 == 0 {
        prod[len / 2].im = 0.0;
    }
    let mut c = c2r.make_output_vec();
    c2r.process(&mut prod, &mut c).expect("end bins are real");
    let scale = 1.0 / (len as f64 * norm);
    let (lags, values): (Vec<i64>, Vec<f64>) = if circular {
        (0..n).map(|m| (m as i64, c[m] * scale)).unzip()
    } else {
        (-(n as i64 - 1)..n as i64).map(|m| (m, c[m.rem_euclid(len as i64) as usize] * scale)).unzip()
    };
    let (mut max, mut max_lag) = (f64::NEG_INFINITY, 0);
    for (l, v) in lags.iter().zip(&values) {
        let v = if *l == 0 { zero_lag } else { *v };
        if v > max {
            max = v;
            max_lag = *l;
        }
    }
    Ok(Correlation { lags, values, zero_lag, max, max_lag })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::iso8608::{expected_kurtosis, generate, RoadSpec};

    #[test]
    fn quantile_is_numpy_linear() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(quantile(&v, 0.5), 3.0);
        assert!((quantile(&v, 0.95) - 4.8).abs() < 1e-12);
        assert_eq!(quantile(&v, 1.0), 5.0);
        assert!(quantile(&[], 0.5).is_nan());
    }

    #[test]
    fn std_of_is_the_population_sigma_and_stats_rq() {
        assert_eq!(std_of(&[]), 0.0);
        assert_eq!(std_of(&[3.5]), 0.0);
        // 1, 2, 3, 4: mean 2.5, (2.25 + 0.25 + 0.25 + 2.25)/4 = 1.25.
        assert!((std_of(&[1.0, 2.0, 3.0, 4.0]) - 1.25f64.sqrt()).abs() < 1e-15);
        let z: Vec<f64> = (0..1000).map(|k| (0.37 * k as f64).sin() * 0.01 + 0.2).collect();
        assert_eq!(std_of(&z).to_bits(), Stats::of(&z).unwrap().rq.to_bits());
    }

    #[test]
    fn sine_statistics_are_exact() {
        let a = 0.02;
        let per = 100_000; // samples per period
        let z: Vec<f64> = (0..10 * per).map(|k| a * (TAU * k as f64 / per as f64).sin()).collect();
        let s = Stats::of(&z).unwrap();
        assert!(s.mean.abs() < 1e-9);
        assert!((s.rq - a / 2f64.sqrt()).abs() < 1e-9);
        assert!((s.rms - a / 2f64.sqrt()).abs() < 1e-9);
        assert!((s.variance - a * a / 2.0).abs() < 1e-12);
        assert!((s.ra - 2.0 * a / PI).abs() < 1e-9);
        assert!(s.skewness.abs() < 1e-9);
        assert!((s.kurtosis - 1.5).abs() < 1e-9);
        assert!((s.total_height - 2.0 * a).abs() < 1e-12);
        assert!((s.max - a).abs() < 1e-15 && (s.min + a).abs() < 1e-15);
    }

    #[test]
    fn periodogram_recovers_harmonics_and_fit_the_class() {
        for class in RoadClass::ALL {
            let spec = RoadSpec::from_class(class, 102.4, 0.01, 3 + class as u64);
            let p = generate(&spec).unwrap();
            let psd = periodogram(&p.left, p.dx).unwrap();
            let a = spec.amplitudes();
            for i in [0usize, 10, 500, 5000] {
                let want = a[i] * a[i] / (2.0 * spec.d_omega());
                assert!((psd.s[i] / want - 1.0).abs() < 1e-8, "class {class:?} i {i}");
            }
            let fit = fit_iso(&psd).unwrap();
            assert_eq!(fit.class, Some(class));
            assert!((fit.waviness - 2.0).abs() < 0.1, "{fit:?}");
            assert!((fit.s0 / class.s0_mean() - 1.0).abs() < 1e-6, "{fit:?}");
            // the ISO band on this grid: i = 2 (0.0195 c/m) … 289 (2.822 c/m)
            assert_eq!(fit.points, 288);
        }
    }

    #[test]
    fn welch_fit_on_a_long_road() {
        for class in [RoadClass::A, RoadClass::E, RoadClass::H] {
            let spec = RoadSpec::from_class(class, 409.6, 0.01, 11);
            let p = generate(&spec).unwrap();
            let psd = welch(&p.left, p.dx, 8192).unwrap();
            let fit = fit_iso(&psd).unwrap();
            assert_eq!(fit.class, Some(class), "{fit:?}");
            assert!((fit.waviness - 2.0).abs() < 0.1, "{fit:?}");
            // level: the mean ratio to the true PSD over 1 … 10 rad/m
            // (~1300 estimates of 9 averaged segments each)
            let r: Vec<f64> = psd
                .omega
                .iter()
                .zip(&psd.s)
                .filter(|(w, _)| (1.0..=10.0).contains(*w))
                .map(|(w, s)| s / crate::road::iso8608::psd(spec.s0, 2.0, *w))
                .collect();
            let mean = r.iter().sum::<f64>() / r.len() as f64;
            assert!((mean - 1.0).abs() < 0.05, "mean ratio {mean}");
        }
    }

    #[test]
    fn perfect_correlation_is_one_at_lag_zero() {
        let spec = RoadSpec::from_class(RoadClass::C, 10.24, 0.01, 5).with_two_tracks(1.0);
        let p = generate(&spec).unwrap();
        let r = p.right.as_ref().unwrap();
        for circular in [true, false] {
            let c = cross_correlation(&p.left, r, circular).unwrap();
            assert_eq!(c.zero_lag, 1.0);
            assert_eq!(c.max, 1.0);
            assert_eq!(c.max_lag, 0);
            let i0 = c.lags.iter().position(|&l| l == 0).unwrap();
            assert!((c.values[i0] - 1.0).abs() < 1e-12);
        }
        let ac = autocorrelation(&p.left, true).unwrap();
        assert_eq!(ac.values.len(), 1024);
        assert!(ac.values.iter().all(|v| *v <= 1.0 + 1e-12));
    }

    #[test]
    fn correlation_against_direct_sums() {
        let a: Vec<f64> = (0..50).map(|k| ((k * 37 % 11) as f64).sin()).collect();
        let b: Vec<f64> = (0..50).map(|k| ((k * 13 % 7) as f64).cos()).collect();
        let ma = a.iter().sum::<f64>() / 50.0;
        let mb = b.iter().sum::<f64>() / 50.0;
        let na: f64 = a.iter().map(|v| (v - ma).powi(2)).sum();
        let nb: f64 = b.iter().map(|v| (v - mb).powi(2)).sum();
        let circ = cross_correlation(&a, &b, true).unwrap();
        let lin = cross_correlation(&a, &b, false).unwrap();
        for m in 0..50i64 {
            let c: f64 = (0..50).map(|k| (a[k] - ma) * (b[(k + m as usize) % 50] - mb)).sum();
            assert!((circ.values[m as usize] - c / (na * nb).sqrt()).abs() < 1e-12);
        }
        for m in -49..50i64 {
            let c: f64 = (0..50i64)
                .filter(|k| (0..50).contains(&(k + m)))
                .map(|k| (a[k as usize] - ma) * (b[(k + m) as usize] - mb))
                .sum();
            assert!((lin.values[(m + 49) as usize] - c / (na * nb).sqrt()).abs() < 1e-12);
        }
    }

    #[test]
    fn independent_tracks_average_to_zero_correlation() {
        // per seed ρ(0) scatters with std ≈ sqrt(ΣA⁴/(2(ΣA²)²)) ≈ 0.45 (N = 1024):
        // 1000 seeds give a standard error ≈ 0.014
        let n = 1000;
        let mean: f64 = (0..n)
            .map(|seed| {
                let spec = RoadSpec::from_class(RoadClass::C, 10.24, 0.01, seed).with_two_tracks(0.0);
                let p = generate(&spec).unwrap();
                cross_correlation(&p.left, p.right.as_ref().unwrap(), true).unwrap().zero_lag
            })
            .sum::<f64>()
            / n as f64;
        println!("mean zero-lag correlation over {n} seeds: {mean}");
        assert!(mean.abs() < 0.1, "mean zero-lag correlation {mean}");
    }

    #[test]
    fn mean_kurtosis_matches_the_finite_sum_expectation() {
        let seeds = 500;
        let spec0 = RoadSpec::from_class(RoadClass::C, 102.4, 0.01, 0);
        let want = expected_kurtosis(&spec0);
        assert!((want - 2.40).abs() < 0.05, "expected {want}");
        let mean: f64 = (0..seeds)
            .map(|seed| {
                let spec = RoadSpec { seed, ..spec0.clone() };
                Stats::of(&generate(&spec).unwrap().left).unwrap().kurtosis
            })
            .sum::<f64>()
            / seeds as f64;
        println!("mean kurtosis over {seeds} seeds: {mean}, expected {want}");
        assert!((mean - want).abs() < 0.05, "mean kurtosis {mean}, expected {want}");
    }

    #[test]
    fn histogram_counts_everything() {
        let z = [0.0, 0.1, 0.2, 0.3, 1.0];
        let h = histogram(&z, 4).unwrap();
        assert_eq!(h.counts, vec![3, 1, 0, 1]); // width 0.25
        assert_eq!(h.edges.len(), 5);
        assert_eq!(h.edges[4], 1.0);
        assert!(histogram(&z, 0).is_err());
        assert_eq!(histogram(&[1.0, 1.0], 3).unwrap().counts, vec![2, 0, 0]);
    }
}
