//! ISO 8608 random road profiles (docs/roads.md, "ISO 8608 random profiles").
//!
//! # Spectrum
//! The displacement PSD in the angular wave number Ω [rad/m] is
//!
//! ```text
//! S(Ω) = S(Ω0) · (Ω/Ω0)^(−w),   Ω0 = 1 rad/m,  waviness w (default 2)
//! ```
//!
//! ISO 8608 states the classes as Gd(n0) [m³] at n0 = 0.1 cycle/m in the
//! spatial frequency n = Ω/(2π); with S(Ω) = Gd(n)/(2π),
//! `S(1 rad/m) = Gd(n0)·(2π n0)^w / (2π)` ([`s0_from_gd`], [`gd_from_s0`]).
//! The class table ([`RoadClass`]) is the project's, in S(Ω0).
//!
//! # Harmonic sum (the source's method)
//! One track is `u(x) = Σ_i A_i cos(Ω_i x + φ_i)`, `A_i = sqrt(2 S(Ω_i) ΔΩ)`.
//! On the grid `x_k = k·Δx`, `k = 0 … N−1`, `N = round(length/Δx)`, with
//! `ΔΩ = 2π/(N Δx)`, `Ω_i = i ΔΩ`, `i = 1 … N/2 − 1` (integer division; no
//! DC and no Nyquist term, so the variance does not depend on a phase), this
//! is exactly an inverse real DFT:
//!
//! ```text
//! u_k = Σ_{i} A_i cos(2π i k / N + φ_i) = Σ_{j=0}^{N−1} X_j e^{+2πi jk/N},
//! X_i = (A_i/2) e^{iφ_i},  X_{N−i} = conj(X_i),  X_0 = X_{N/2} = 0
//! ```
//!
//! computed with one `realfft` complex-to-real transform per track in
//! O(N log N). The profile is periodic with period `N·Δx`.
//!
//! # Random phases (stable stream)
//! Phases come from `rand_chacha::ChaCha20Rng::seed_from_u64(seed)`: one
//! `next_u64()` per phase, `φ = 2π · (u >> 11) · 2⁻⁵³` (uniform in [0, 2π),
//! our own conversion, so no change of `rand`'s float sampling can alter
//! it). Order: the left track's phases for i = 1 … N/2 − 1, then (two
//! tracks) the independent track's phases for i = 1 … N/2 − 1. Phases are
//! drawn for every harmonic even when band limits zero its amplitude, so
//! band limits never shift the stream.
//!
//! # Two tracks, band limits, contact filter
//! * `z_right = R·z_left + sqrt(1 − R²)·z_indep` (same PSD; R = 0 independent,
//!   R = 1 identical), applied to the spectra (linear, so identical result).
//!   The blend keeps the PSD in expectation; per seed the right track's
//!   harmonic i has amplitude² `A_i²(1 + 2Rq cos(φ_i − ψ_i))`, q = sqrt(1−R²),
//!   so only the left track's variance is Σ S(Ω_i)ΔΩ exactly for every seed.
//! * Wave-number dependent coherence (optional, docs/roads.md, "Two tracks": long waves
//!   are more correlated than short ones): the blend per harmonic,
//!   `X_right,i = γ_i X_left,i + sqrt(1 − γ_i²) X_indep,i`, with the
//!   exponential model `γ(Ω) = exp(−Ω/Ω_c)` of a coherence wave number Ω_c
//!   [rad/m] (one of the analytical forms fitted to measured parallel tracks
//!   by Kropáč & Múčka, "Model of coherence function of road unevenness in
//!   parallel tracks for vehicle simulation", who find two-parameter forms,
//!   e.g. Ammon & Bormann's, fit better; Ω_c must be fitted to the road and
//!   track width). The expected squared coherence |S_lr|²/(S_ll S_rr) of
//!   harmonic i is γ_i², the PSD of each track is kept in expectation, and
//!   R is not used.
//! * Band limits `n_min ≤ Ω_i/(2π) ≤ n_max` [cycle/m]: harmonics outside get
//!   amplitude 0 (ISO 8608's band is 0.011 … 2.83 cycle/m).
//! * Contact-length filter: the moving average over a length L centred on x,
//!   `(1/L)∫_{x−L/2}^{x+L/2} u dξ`, applied exactly to the harmonic sum:
//!   each harmonic is multiplied by `sinc(Ω_i L/2) = sin(Ω_i L/2)/(Ω_i L/2)`
//!   (periodic, zero phase; the continuous average of the harmonic sum, not
//!   a discrete one over samples).
//!
//! Source: the harmonic sum of "Dynamic load on pavement — numerical analysis"
//! (docs/roads.md, "ISO 8608 random profiles"); ISO 8608:2016 for classes and band.

use super::{Profile, Result, RoadError};

/// Largest N = round(length/dx) a generated road may have (≈ 1.6 GB for two tracks).
pub const MAX_SAMPLES: f64 = 1e8;
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use realfft::num_complex::Complex;
use realfft::RealFftPlanner;
use std::f64::consts::TAU;

/// Reference angular wave number Ω0 = 1 rad/m.
pub const OMEGA0: f64 = 1.0;
/// ISO reference spatial frequency n0 = 0.1 cycle/m.
pub const N0: f64 = 0.1;
/// ISO 8608 band, lower limit [cycle/m].
pub const ISO_N_MIN: f64 = 0.011;
/// ISO 8608 band, upper limit [cycle/m].
pub const ISO_N_MAX: f64 = 2.83;

/// ISO 8608 road class A (best) … H (worst).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RoadClass {
    /// S(Ω0) < 2e-6
    A,
    /// 2e-6 … 8e-6
    B,
    /// 8e-6 … 32e-6
    C,
    /// 32e-6 … 128e-6
    D,
    /// 128e-6 … 512e-6
    E,
    /// 512e-6 … 2048e-6
    F,
    /// 2048e-6 … 8192e-6
    G,
    /// ≥ 8192e-6
    H,
}

impl RoadClass {
    /// All classes, A first.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    fn index(self) -> i32 {
        self as i32
    }

    /// Geometric-mean S(Ω0) [m²/(rad/m)] of the class: 1e-6·4^k (A: k = 0).
    /// This is what a class name means.
    pub fn s0_mean(self) -> f64 {
        1e-6 * 4f64.powi(self.index())
    }

    /// Lower bound of S(Ω0) (inclusive); 0 for class A (no lower bound).
    pub fn s0_lower(self) -> f64 {
        if self == RoadClass::A {
            0.0
        } else {
            self.s0_mean() / 2.0
        }
    }

    /// Upper bound of S(Ω0) (exclusive); +∞ for class H.
    pub fn s0_upper(self) -> f64 {
        if self == RoadClass::H {
            f64::INFINITY
        } else {
            self.s0_mean() * 2.0
        }
    }

    /// ISO's class value Gd(n0) [m³] at n0 = 0.1 cycle/m: 16e-6·4^k.
    pub fn gd_mean(self) -> f64 {
        16e-6 * 4f64.powi(self.index())
    }

    /// The class whose `[lower, upper)` range of S(Ω0) contains `s0`
    /// (`None` for a non-positive or non-finite value).
    pub fn from_s0(s0: f64) -> Option<RoadClass> {
        if !(s0 > 0.0 && s0.is_finite()) {
            return None;
        }
        RoadClass::ALL.iter().copied().find(|c| s0 >= c.s0_lower() && s0 < c.s0_upper())
    }

    /// Class from its letter (`'A'` … `'H'`, either case).
    pub fn from_letter(c: char) -> Option<RoadClass> {
        let i = (c.to_ascii_uppercase() as i32) - ('A' as i32);
        (0..8).contains(&i).then(|| RoadClass::ALL[i as usize])
    }
}

/// S(Ω0 = 1 rad/m) [m²/(rad/m)] from ISO's Gd(n0) [m³] at n0 = 0.1 cycle/m:
/// `Gd(n0)·(2π n0)^w / (2π)`.
pub fn s0_from_gd(gd_n0: f64, waviness: f64) -> f64 {
    gd_n0 * (TAU * N0).powf(waviness) / TAU
}

/// Inverse of [`s0_from_gd`]: `Gd(n0) = 2π·S(Ω0)/(2π n0)^w`.
pub fn gd_from_s0(s0: f64, waviness: f64) -> f64 {
    s0 * TAU / (TAU * N0).powf(waviness)
}

/// The PSD `S(Ω) = S(Ω0)(Ω/Ω0)^(−w)`.
pub fn psd(s0: f64, waviness: f64, omega: f64) -> f64 {
    s0 * (omega / OMEGA0).powf(-waviness)
}

/// Everything [`generate`] needs.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSpec {
    /// S(Ω0) at Ω0 = 1 rad/m [m²/(rad/m)].
    pub s0: f64,
    /// Waviness w (2 by default).
    pub waviness: f64,
    /// Road length [m]; N = round(length/dx).
    pub length: f64,
    /// Sample spacing Δx [m].
    pub dx: f64,
    /// Seed of the ChaCha20 phase stream.
    pub seed: u64,
    /// Number of tracks: 1 or 2.
    pub tracks: usize,
    /// Correlation R of the right track with the left one, in [−1, 1].
    pub correlation: f64,
    /// Wave-number dependent coherence instead of the constant R: the
    /// coherence wave number Ω_c [rad/m] of γ(Ω) = exp(−Ω/Ω_c) (see the
    /// module documentation); `None` = constant R.
    pub coherence_wavenumber: Option<f64>,
    /// Lower band limit [cycle/m] (harmonics below are dropped).
    pub n_min: Option<f64>,
    /// Upper band limit [cycle/m] (harmonics above are dropped).
    pub n_max: Option<f64>,
    /// Contact-length filter: moving-average length [m].
    pub contact_length: Option<f64>,
}

impl RoadSpec {
    /// A single-track spec for a class (its geometric mean S(Ω0)), w = 2,
    /// full grid band, point contact.
    pub fn from_class(class: RoadClass, length: f64, dx: f64, seed: u64) -> Self {
        Self::new(class.s0_mean(), length, dx, seed)
    }

    /// A single-track spec for a given S(Ω0), w = 2, full band, point contact.
    pub fn new(s0: f64, length: f64, dx: f64, seed: u64) -> Self {
        RoadSpec {
            s0,
            waviness: 2.0,
            length,
            dx,
            seed,
            tracks: 1,
            correlation: 0.0,
            coherence_wavenumber: None,
            n_min: None,
            n_max: None,
            contact_length: None,
        }
    }

    /// Same spec with two tracks of correlation `r`.
    pub fn with_two_tracks(mut self, r: f64) -> Self {
        self.tracks = 2;
        self.correlation = r;
        self
    }

    /// Number of samples N = round(length/dx).
    pub fn samples(&self) -> usize {
        (self.length / self.dx).round() as usize
    }

    /// ΔΩ = 2π/(N Δx).
    pub fn d_omega(&self) -> f64 {
        TAU / (self.samples() as f64 * self.dx)
    }

    fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(RoadError::Invalid(m));
        if !(self.s0 >= 0.0 && self.s0.is_finite()) {
            return bad(format!("S(Ω0) = {} must be ≥ 0", self.s0));
        }
        if !self.waviness.is_finite() {
            return bad(format!("waviness = {} must be finite", self.waviness));
        }
        if !(self.dx > 0.0 && self.dx.is_finite()) {
            return bad(format!("dx = {} must be positive", self.dx));
        }
        if !(self.length > 0.0 && self.length.is_finite()) {
            return bad(format!("length = {} must be positive", self.length));
        }
        if self.samples() < 4 {
            return bad(format!("length/dx = {} gives fewer than 4 samples", self.length / self.dx));
        }
        let n = (self.length / self.dx).round();
        if n > MAX_SAMPLES {
            return bad(format!(
                "length/dx = {} m / {} m gives N = {n:e} samples, more than {MAX_SAMPLES:e}: a profile of N samples \
                 takes 8·N bytes a track ({:.1} GB here) and its FFT several times that; raise dx or shorten the length",
                self.length,
                self.dx,
                8.0 * n * self.tracks as f64 / 1e9
            ));
        }
        if self.tracks != 1 && self.tracks != 2 {
            return bad(format!("tracks = {} must be 1 or 2", self.tracks));
        }
        if !(-1.0..=1.0).contains(&self.correlation) {
            return bad(format!("correlation R = {} must be in [-1, 1]", self.correlation));
        }
        if let Some(c) = self.coherence_wavenumber {
            if !(c > 0.0 && c.is_finite()) {
                return bad(format!("coherence wave number = {c} rad/m must be > 0"));
            }
        }
        if let Some(l) = self.contact_length {
            if !(l >= 0.0 && l.is_finite()) {
                return bad(format!("contact length = {l} must be ≥ 0"));
            }
        }
        for (name, v) in [("n_min", self.n_min), ("n_max", self.n_max)] {
            if let Some(v) = v {
                if !(v >= 0.0) {
                    return bad(format!("{name} = {v} must be ≥ 0"));
                }
            }
        }
        Ok(())
    }

    /// Amplitudes A_i of the harmonics i = 1 … N/2 − 1 (element 0 is i = 1),
    /// with band limits and the contact filter applied.
    pub fn amplitudes(&self) -> Vec<f64> {
        let n = self.samples();
        let dw = self.d_omega();
        (1..(n / 2).max(1))
            .map(|i| {
                let w = i as f64 * dw;
                let nu = w / TAU;
                if self.n_min.is_some_and(|m| nu < m) || self.n_max.is_some_and(|m| nu > m) {
                    return 0.0;
                }
                let mut a = (2.0 * psd(self.s0, self.waviness, w) * dw).sqrt();
                if let Some(l) = self.contact_length {
                    let h = 0.5 * w * l;
                    if h > 0.0 {
                        a *= h.sin() / h;
                    }
                }
                a
            })
            .collect()
    }

    /// The blend factor γ_i of harmonic i (≥ 1) between the tracks: the
    /// constant R, or γ(Ω_i) = exp(−Ω_i/Ω_c) with a coherence wave number.
    pub fn coherence(&self, i: usize) -> f64 {
        match self.coherence_wavenumber {
            Some(c) => (-(i as f64 * self.d_omega()) / c).exp(),
            None => self.correlation,
        }
    }

    /// The exact variance of a generated track: `Σ_i A_i²/2`
    /// (= Σ S(Ω_i) ΔΩ without band limits or filter).
    pub fn variance(&self) -> f64 {
        self.amplitudes().iter().map(|a| 0.5 * a * a).sum()
    }

    /// The phases in stream order: the left track's, and (two tracks) the
    /// independent track's, each for i = 1 … N/2 − 1.
    pub fn phases(&self) -> (Vec<f64>, Option<Vec<f64>>) {
        let m = (self.samples() / 2).max(1) - 1;
        let mut rng = ChaCha20Rng::seed_from_u64(self.seed);
        let mut draw = || -> Vec<f64> { (0..m).map(|_| unit_phase(rng.next_u64())).collect() };
        let left = draw();
        let indep = (self.tracks == 2).then(draw);
        (left, indep)
    }
}

/// `2π · (u >> 11) · 2⁻⁵³`, uniform in [0, 2π).
fn unit_phase(u: u64) -> f64 {
    (u >> 11) as f64 * (1.0 / (1u64 << 53) as f64) * TAU
}

/// Inverse real DFTs of length `n`, planned once for both tracks, with one
/// scratch buffer.
struct Inverse {
    c2r: std::sync::Arc<dyn realfft::ComplexToReal<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Inverse {
    fn new(n: usize) -> Inverse {
        let c2r = RealFftPlanner::<f64>::new().plan_fft_inverse(n);
        let scratch = c2r.make_scratch_vec();
        Inverse { c2r, scratch }
    }

    /// One inverse real DFT: `u_k = Σ_i A_i cos(2π i k/N + φ_i)` for the given
    /// half-spectrum `X_i = (A_i/2)e^{iφ_i}` (index i, X_0 = X_{N/2} = 0); the
    /// spectrum is used as work space.
    fn run(&mut self, spectrum: &mut [Complex<f64>]) -> Vec<f64> {
        let mut out = self.c2r.make_output_vec();
        // X_0 and X_{N/2} are zero (no DC, no Nyquist), so realfft's
        // requirement of real end bins holds and `process` cannot fail.
        self.c2r.process_with_scratch(spectrum, &mut out, &mut self.scratch).expect("real end bins are zero");
        out
    }
}

/// Generate an ISO 8608 profile (see the module documentation for the
/// equations and the phase stream). The result is periodic with period
/// `N·dx`, starts at x0 = 0, and carries `s0`, `waviness` and `seed`.
pub fn generate(spec: &RoadSpec) -> Result<Profile> {
    spec.validate()?;
    let n = spec.samples();
    let amp = spec.amplitudes();
    let (phl, phi) = spec.phases();
    let bins = n / 2 + 1;
    let half = |a: f64, p: f64| Complex::from_polar(0.5 * a, p);
    let mut xl = vec![Complex::new(0.0, 0.0); bins];
    for (i, (&a, &p)) in amp.iter().zip(&phl).enumerate() {
        xl[i + 1] = half(a, p);
    }
    let mut fft = Inverse::new(n);
    let right = phi.map(|phi| {
        let mut xr = vec![Complex::new(0.0, 0.0); bins];
        match spec.coherence_wavenumber {
            None => {
                let r = spec.correlation;
                let q = (1.0 - r * r).max(0.0).sqrt();
                for i in 0..amp.len() {
                    xr[i + 1] = xl[i + 1] * r + half(amp[i], phi[i]) * q;
                }
            }
            Some(_) => {
                for i in 0..amp.len() {
                    let g = spec.coherence(i + 1);
                    let q = (1.0 - g * g).max(0.0).sqrt();
                    xr[i + 1] = xl[i + 1] * g + half(amp[i], phi[i]) * q;
                }
            }
        }
        fft.run(&mut xr)
    });
    let left = fft.run(&mut xl);
    Ok(Profile {
        dx: spec.dx,
        x0: 0.0,
        left,
        right,
        periodic: true,
        smooth: spec.contact_length.is_some_and(|l| l > 0.0),
        s0: Some(spec.s0),
        waviness: Some(spec.waviness),
        seed: Some(spec.seed),
    })
}

/// The expected kurtosis of one generated track, `3 − 1.5·ΣA⁴/(ΣA²)²`
/// (docs/roads.md, "Statistics of a generated profile": a finite sum of random-phase harmonics is not Gaussian).
pub fn expected_kurtosis(spec: &RoadSpec) -> f64 {
    let a = spec.amplitudes();
    let s2: f64 = a.iter().map(|a| a * a).sum();
    let s4: f64 = a.iter().map(|a| a.powi(4)).sum();
    3.0 - 1.5 * s4 / (s2 * s2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Track;
    use std::f64::consts::PI;

    fn var(z: &[f64]) -> f64 {
        let m = z.iter().sum::<f64>() / z.len() as f64;
        z.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / z.len() as f64
    }

    #[test]
    fn class_table_and_conversions() {
        assert_eq!(RoadClass::A.s0_mean(), 1e-6);
        assert!((RoadClass::C.s0_mean() - 16e-6).abs() < 1e-20);
        assert!((RoadClass::H.s0_mean() - 16384e-6).abs() < 1e-15);
        assert!((RoadClass::D.s0_lower() - 32e-6).abs() < 1e-20);
        assert!((RoadClass::D.s0_upper() - 128e-6).abs() < 1e-20);
        assert_eq!(RoadClass::from_s0(1.9e-6), Some(RoadClass::A));
        assert_eq!(RoadClass::from_s0(2e-6), Some(RoadClass::B));
        assert_eq!(RoadClass::from_s0(1.0), Some(RoadClass::H));
        assert_eq!(RoadClass::from_s0(0.0), None);
        assert_eq!(RoadClass::from_letter('e'), Some(RoadClass::E));
        assert_eq!(RoadClass::from_letter('I'), None);
        // ISO class A: Gd(n0) = 16e-6 m³ -> S(1 rad/m) = 1.005e-6 for w = 2
        let s = s0_from_gd(RoadClass::A.gd_mean(), 2.0);
        assert!((s - 16e-6 * (0.2 * PI).powi(2) / TAU).abs() < 1e-20);
        assert!((s - 1.005e-6).abs() < 1e-9);
        assert!((gd_from_s0(s, 2.0) - 16e-6).abs() < 1e-18);
        assert!((gd_from_s0(s0_from_gd(3e-5, 2.5), 2.5) - 3e-5).abs() < 1e-18);
    }

    #[test]
    fn variance_is_the_harmonic_sum_for_every_seed() {
        for seed in [0u64, 1, 42, 1234567, u64::MAX] {
            let spec = RoadSpec::from_class(RoadClass::C, 102.4, 0.01, seed).with_two_tracks(0.3);
            let p = generate(&spec).unwrap();
            let dw = spec.d_omega();
            let n = spec.samples();
            let want: f64 = (1..n / 2).map(|i| psd(spec.s0, 2.0, i as f64 * dw) * dw).sum();
            assert!((var(&p.left) / want - 1.0).abs() < 1e-10, "seed {seed}");
            // (the blended right track has harmonic amplitudes²
            // A²(1 + 2Rq cos(φ−ψ)): its PSD is kept only in expectation)
            assert!((spec.variance() / want - 1.0).abs() < 1e-12);
            assert_eq!(p.left.len(), 10240);
        }
    }

    #[test]
    fn pinned_seed_42_class_c() {
        let spec = RoadSpec::from_class(RoadClass::C, 1024.0 * 0.01, 0.01, 42);
        let p = generate(&spec).unwrap();
        // Computed once (v0.1.0) and never to change: guards the ChaCha20
        // stream, the phase conversion and the harmonic layout.
        let pinned = [
            -8.878106235403246e-3,
            -9.227446335457717e-3,
            -8.970693506609858e-3,
            -9.12649951757982e-3,
            -7.848855264145027e-3,
        ];
        for (k, want) in pinned.iter().enumerate() {
            assert!((p.left[k] - want).abs() < 1e-15, "sample {k}: {:e}", p.left[k]);
        }
    }

    #[test]
    fn fft_equals_direct_harmonic_sum() {
        let mut spec = RoadSpec::from_class(RoadClass::D, 2.56, 0.01, 7).with_two_tracks(0.6);
        spec.n_min = Some(0.5);
        spec.contact_length = Some(0.05);
        let p = generate(&spec).unwrap();
        let a = spec.amplitudes();
        let (pl, pi) = spec.phases();
        let pi = pi.unwrap();
        let dw = spec.d_omega();
        let q = (1.0f64 - 0.36).sqrt();
        for k in 0..256 {
            let x = k as f64 * spec.dx;
            let mut l = 0.0;
            let mut r = 0.0;
            for i in 0..a.len() {
                let w = (i + 1) as f64 * dw;
                let cl = a[i] * (w * x + pl[i]).cos();
                l += cl;
                r += 0.6 * cl + q * a[i] * (w * x + pi[i]).cos();
            }
            assert!((p.left[k] - l).abs() < 1e-12, "k {k}");
            assert!((p.right.as_ref().unwrap()[k] - r).abs() < 1e-12, "k {k}");
        }
        // band limit really removes the low harmonics
        assert!(a[0] == 0.0 && a[1] > 0.0); // n_1 = 0.39 < 0.5 ≤ n_2 = 0.78 cycle/m
        assert!((p.height(Track::Left, 2.56 + 0.05) - p.left[5]).abs() < 1e-15);
    }

    #[test]
    fn wave_number_dependent_coherence() {
        // Per harmonic, Re(X_r X_l*)/|X_l|² = γ_i + q_i cos(ψ_i − φ_i): averaged over
        // seeds and the harmonics of a band, the random part vanishes.
        let n = 4096;
        let omega_c = 20.0;
        let mut spec = RoadSpec::from_class(RoadClass::C, n as f64 * 0.01, 0.01, 0).with_two_tracks(0.0);
        spec.coherence_wavenumber = Some(omega_c);
        let c2r_fwd = realfft::RealFftPlanner::<f64>::new().plan_fft_forward(n);
        let bands = [(1usize, 40usize), (100, 200), (1200, 2000)];
        let mut sum = [0.0; 3];
        let mut count = [0usize; 3];
        let seeds = 40;
        for seed in 0..seeds {
            spec.seed = seed;
            let p = generate(&spec).unwrap();
            let fft = |z: &[f64]| {
                let mut v = z.to_vec();
                let mut out = c2r_fwd.make_output_vec();
                c2r_fwd.process(&mut v, &mut out).unwrap();
                out
            };
            let (xl, xr) = (fft(&p.left), fft(p.right.as_ref().unwrap()));
            for (b, (lo, hi)) in bands.iter().enumerate() {
                for i in *lo..*hi {
                    sum[b] += (xr[i] * xl[i].conj()).re / xl[i].norm_sqr();
                    count[b] += 1;
                }
            }
        }
        for (b, (lo, hi)) in bands.iter().enumerate() {
            let want: f64 = (*lo..*hi).map(|i| spec.coherence(i)).sum::<f64>() / (hi - lo) as f64;
            let got = sum[b] / count[b] as f64;
            // The random part has mean 0 and standard deviation ≤ 1/sqrt(2 count).
            let tol = 4.0 / (2.0 * count[b] as f64).sqrt();
            println!("band {lo}..{hi}: mean gamma {want:.4}, measured {got:.4} (tolerance {tol:.4})");
            assert!((got - want).abs() < tol, "band {lo}..{hi}: {got} vs {want}");
        }
        // Long waves nearly identical, short ones nearly independent.
        assert!(spec.coherence(1) > 0.99 && spec.coherence(2000) < 0.01);
        // The left track is the same as without coherence (the blend only touches the right).
        let mut plain = spec.clone();
        plain.coherence_wavenumber = None;
        assert_eq!(generate(&plain).unwrap().left, generate(&spec).unwrap().left);
        spec.coherence_wavenumber = Some(0.0);
        assert!(generate(&spec).is_err());
    }

    #[test]
    fn invalid_specs_are_rejected() {
        let ok = RoadSpec::from_class(RoadClass::B, 10.0, 0.01, 1);
        assert!(generate(&ok).is_ok());
        let mut s = ok.clone();
        s.dx = 0.0;
        assert!(generate(&s).is_err());
        let mut s = ok.clone();
        s.tracks = 3;
        assert!(generate(&s).is_err());
        let mut s = ok.clone();
        s.correlation = 1.5;
        assert!(generate(&s).is_err());
        let mut s = ok;
        s.length = 0.02;
        assert!(generate(&s).is_err());
    }
}
