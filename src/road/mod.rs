//! Road profiles (docs/roads.md): the ISO 8608 random generator
//! ([`iso8608`]), the deterministic ADAMS-style surfaces ([`surface`]),
//! measured profiles from CSV and OpenCRG files ([`file`]), statistics and
//! PSD estimation ([`stats`]), the circular-wheel envelope table
//! ([`envelope`]) and the road source of the FMUs ([`source`]: every road
//! parameter of a model, the road built once at initialization).
//!
//! Everything here is plain Rust without FFI; the only I/O is in the file
//! readers. The common currency is [`Profile`]: one or two tracks sampled on
//! a uniform grid `x_k = x0 + k·dx`.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::nonminimal_bool)]

pub mod envelope;
pub mod file;
pub mod iso8608;
pub mod source;
pub mod stats;
pub mod surface;
pub mod terrain;
pub mod track;

pub use envelope::{envelope, stiffness_xy, Envelope};
pub use file::{parse_crg, parse_csv, read_crg, read_csv, Crg, Measured};
pub use iso8608::{generate, RoadClass, RoadSpec};
pub use stats::{Psd, Stats};
pub use surface::{Surface, SurfaceKind};

use thiserror::Error;

/// Errors of the road layer.
#[derive(Debug, Error)]
pub enum RoadError {
    /// A parameter is out of its valid range.
    #[error("invalid road parameter: {0}")]
    Invalid(String),
    /// A file could not be parsed; `line` is 1-based.
    #[error("{file}line {line}: {msg}")]
    Parse {
        /// File name with a trailing ": " (empty when parsing a string).
        file: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        msg: String,
    },
    /// Reading a file failed.
    #[error("cannot read {path}: {error}")]
    Io {
        /// The path that failed.
        path: String,
        /// The OS error (in the message, not also a `source()`, which `{:#}` would print twice).
        error: std::io::Error,
    },
}

/// Result alias of the road layer.
pub type Result<T> = std::result::Result<T, RoadError>;

/// Which wheel track of a profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Track {
    /// Left wheel track (the only one of a single-track profile).
    Left,
    /// Right wheel track; a single-track profile answers with its left track.
    Right,
}

/// A road profile sampled on a uniform grid `x_k = x0 + k·dx`, `k = 0 … N−1`.
///
/// `height` interpolates linearly between samples, or, for a `smooth`
/// profile, by cubic Hermite interpolation with the central-difference
/// slopes (Catmull–Rom; C¹, so the slope and a tyre damper's force are
/// continuous). A *periodic* profile (a generated ISO 8608 road: the harmonic
/// sum has period `N·dx`) wraps around; a non-periodic one holds its end
/// values beyond its ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Sample spacing Δx [m] (> 0).
    pub dx: f64,
    /// Position of the first sample [m].
    pub x0: f64,
    /// Left track heights [m].
    pub left: Vec<f64>,
    /// Right track heights [m]; `None` for a single-track profile.
    pub right: Option<Vec<f64>>,
    /// True when the profile repeats with period `N·dx`.
    pub periodic: bool,
    /// True for C¹ (cubic Hermite, Catmull–Rom) interpolation between samples,
    /// false for linear. The ISO 8608 generator sets it when the tyre
    /// contact-length filter is on (docs/roads.md, "Band limits and
    /// contact-length filter"): the filtered road is smooth, and a point
    /// contact's damper force c·v·∂z/∂x on it should not jump at every sample.
    pub smooth: bool,
    /// S(Ω0) at Ω0 = 1 rad/m [m²/(rad/m)] the profile was generated with.
    pub s0: Option<f64>,
    /// Waviness w the profile was generated with.
    pub waviness: Option<f64>,
    /// Seed of a generated profile.
    pub seed: Option<u64>,
}

impl Profile {
    /// A non-periodic profile from samples (no generator metadata).
    pub fn from_samples(x0: f64, dx: f64, left: Vec<f64>, right: Option<Vec<f64>>) -> Result<Self> {
        if !(dx > 0.0 && dx.is_finite()) {
            return Err(RoadError::Invalid(format!("dx = {dx} must be positive")));
        }
        if left.is_empty() {
            return Err(RoadError::Invalid("a profile needs at least one sample".into()));
        }
        if let Some(r) = &right {
            if r.len() != left.len() {
                return Err(RoadError::Invalid(format!("right track has {} samples, left {}", r.len(), left.len())));
            }
        }
        Ok(Profile { dx, x0, left, right, periodic: false, smooth: false, s0: None, waviness: None, seed: None })
    }

    /// Number of samples N.
    pub fn len(&self) -> usize {
        self.left.len()
    }

    /// True when the profile has no samples.
    pub fn is_empty(&self) -> bool {
        self.left.is_empty()
    }

    /// Length covered: `N·dx` (the period of a periodic profile).
    pub fn length(&self) -> f64 {
        self.left.len() as f64 * self.dx
    }

    /// Position of sample `k`.
    pub fn x(&self, k: usize) -> f64 {
        self.x0 + k as f64 * self.dx
    }

    /// The samples of a track (the left one for `Right` on a single track).
    pub fn track(&self, track: Track) -> &[f64] {
        match (track, &self.right) {
            (Track::Right, Some(r)) => r,
            _ => &self.left,
        }
    }

    /// Height of `track` at `x`, linear between samples; periodic wrap for a
    /// periodic profile, the end values beyond the ends otherwise.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        self.height_slope(track, x).0
    }

    /// Slope ∂z/∂x of `track` at `x` for the same interpolation as
    /// [`Profile::height`]: linear, the slope of the segment containing x
    /// (right-continuous at samples); smooth, the cubic's derivative
    /// (continuous); 0 beyond the ends of a non-periodic profile.
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        self.height_slope(track, x).1
    }

    /// [`Profile::height`] and [`Profile::slope`] in one lookup (what a
    /// vehicle model needs at every integration stage).
    #[inline]
    pub fn height_slope(&self, track: Track, x: f64) -> (f64, f64) {
        let z = self.track(track);
        let n = z.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        let t = (x - self.x0) / self.dx;
        if self.periodic {
            let nf = n as f64;
            // Inside the first period rem_euclid is the identity: skip its fmod.
            let t = if (0.0..nf).contains(&t) { t } else { t.rem_euclid(nf) };
            let i = (t.floor() as usize).min(n - 1);
            let f = t - i as f64;
            let j = if i + 1 == n { 0 } else { i + 1 };
            if self.smooth && n >= 3 {
                let im = if i == 0 { n - 1 } else { i - 1 };
                let jp = if j + 1 == n { 0 } else { j + 1 };
                return hermite(z[i], z[j], 0.5 * (z[j] - z[im]), 0.5 * (z[jp] - z[i]), f, self.dx);
            }
            let d = z[j] - z[i];
            (z[i] + f * d, d / self.dx)
        } else if t <= 0.0 {
            let slope = if t == 0.0 && n > 1 { (z[1] - z[0]) / self.dx } else { 0.0 };
            (z[0], slope)
        } else if t >= (n - 1) as f64 {
            (z[n - 1], 0.0)
        } else {
            let i = t.floor() as usize;
            let f = t - i as f64;
            let d = z[i + 1] - z[i];
            if self.smooth && n >= 3 {
                // Central differences inside, one-sided at the two end samples.
                let m0 = if i == 0 { d } else { 0.5 * (z[i + 1] - z[i - 1]) };
                let m1 = if i + 2 == n { d } else { 0.5 * (z[i + 2] - z[i]) };
                return hermite(z[i], z[i + 1], m0, m1, f, self.dx);
            }
            (z[i] + f * d, d / self.dx)
        }
    }
}

/// The cubic Hermite interpolant on one cell and its slope: heights `z0`, `z1`
/// at its ends, end slopes `m0`, `m1` per cell (Δz per Δx), `f` ∈ [0, 1) the
/// position in the cell, `dx` the cell [m]. With the basis h₀₀ = 2f³ − 3f² + 1,
/// h₁₀ = f³ − 2f² + f, h₀₁ = −2f³ + 3f², h₁₁ = f³ − f²:
/// z = h₀₀·z0 + h₁₀·m0 + h₀₁·z1 + h₁₁·m1, ∂z/∂x = (dz/df)/dx. With the
/// central-difference slopes (Catmull–Rom) it is C¹ across samples and exact
/// for quadratics.
#[inline]
fn hermite(z0: f64, z1: f64, m0: f64, m1: f64, f: f64, dx: f64) -> (f64, f64) {
    let d = z1 - z0;
    // z = z0 + f·m0 + f²·(3d − 2m0 − m1) + f³·(m0 + m1 − 2d)
    let a2 = 3.0 * d - 2.0 * m0 - m1;
    let a3 = m0 + m1 - 2.0 * d;
    let z = z0 + f * (m0 + f * (a2 + f * a3));
    let dz = m0 + f * (2.0 * a2 + 3.0 * f * a3);
    (z, dz / dx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profile_height_interpolates_and_wraps() {
        let mut p = Profile::from_samples(1.0, 0.5, vec![0.0, 1.0, 3.0, 2.0], None).unwrap();
        assert_eq!(p.height(Track::Left, 1.25), 0.5);
        assert_eq!(p.height(Track::Right, 2.25), 2.5);
        assert_eq!(p.height(Track::Left, 0.0), 0.0);
        assert_eq!(p.height(Track::Left, 9.0), 2.0);
        p.periodic = true;
        // period 2 m: x = 2.75 is between sample 3 (2.0) and sample 0 (0.0)
        assert!((p.height(Track::Left, 2.75) - 1.0).abs() < 1e-15);
        assert!((p.height(Track::Left, 1.25 - 2.0) - 0.5).abs() < 1e-15);
        assert_eq!(p.slope(Track::Left, 2.75), -4.0);
        assert_eq!(p.slope(Track::Left, 1.25 - 2.0), 2.0);
        p.periodic = false;
        assert_eq!(p.slope(Track::Left, 1.25), 2.0);
        assert_eq!(p.slope(Track::Left, 2.4), -2.0);
        assert_eq!(p.slope(Track::Left, 0.0), 0.0);
        assert_eq!(p.slope(Track::Left, 3.0), 0.0);
        assert!(Profile::from_samples(0.0, 0.0, vec![1.0], None).is_err());
        assert!(Profile::from_samples(0.0, 1.0, vec![1.0], Some(vec![])).is_err());
    }

    /// A smooth profile: through every sample, exact for a quadratic inside (central differences
    /// are exact there), the slope continuous across samples where the linear one jumps, the
    /// slope the derivative of the height, and periodic wrap-around through the seam.
    #[test]
    fn smooth_profile_is_c1_and_exact_for_quadratics() {
        let dx = 0.01;
        let q = |x: f64| 3.0 * x * x - 0.5 * x + 0.2;
        let z: Vec<f64> = (0..50).map(|k| q(k as f64 * dx)).collect();
        let mut p = Profile::from_samples(0.0, dx, z.clone(), None).unwrap();
        p.smooth = true;
        for (k, zk) in z.iter().enumerate() {
            assert!((p.height(Track::Left, k as f64 * dx) - zk).abs() < 1e-15, "sample {k}");
        }
        for x in [0.0137, 0.2, 0.2549, 0.47] {
            let (h, s) = p.height_slope(Track::Left, x);
            assert!((h - q(x)).abs() < 1e-13 && (s - (6.0 * x - 0.5)).abs() < 1e-10, "at {x}: {h} {s}");
        }
        // A kink of the samples: linear slopes jump, the smooth one does not.
        let mut k = Profile::from_samples(0.0, 1.0, vec![0.0, 0.0, 1.0, 0.0, 0.0], None).unwrap();
        let side = |p: &Profile, x: f64| (p.slope(Track::Left, x - 1e-9), p.slope(Track::Left, x + 1e-9));
        let (l, r) = side(&k, 2.0);
        assert_eq!((l, r), (1.0, -1.0));
        k.smooth = true;
        for x in [1.0, 2.0, 3.0] {
            let (l, r) = side(&k, x);
            assert!((l - r).abs() < 1e-7, "slope jumps at {x}: {l} {r}");
        }
        let e = 1e-6;
        for x in [0.3, 1.7, 2.5, 3.9] {
            let fd = (k.height(Track::Left, x + e) - k.height(Track::Left, x - e)) / (2.0 * e);
            assert!((fd - k.slope(Track::Left, x)).abs() < 1e-6, "at {x}: {fd} vs {}", k.slope(Track::Left, x));
        }
        // Periodic: the cell across the seam uses the samples on both sides of it.
        let w: Vec<f64> = (0..256).map(|j| (std::f64::consts::TAU * j as f64 / 256.0).sin()).collect();
        let mut c = Profile::from_samples(0.0, 1.0 / 256.0, w, None).unwrap();
        c.periodic = true;
        c.smooth = true;
        for x in [0.999, 1.0 - 1e-12, 1.001, -0.003] {
            let (h, s) = c.height_slope(Track::Left, x);
            let t = std::f64::consts::TAU * x;
            assert!(
                (h - t.sin()).abs() < 1e-5 && (s - std::f64::consts::TAU * t.cos()).abs() < 1e-3,
                "at {x}: {h} {s}"
            );
        }
    }
}
