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
    #[error("cannot read {path}: {source}")]
    Io {
        /// The path that failed.
        path: String,
        /// The OS error.
        source: std::io::Error,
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
/// `height` interpolates linearly between samples. A *periodic* profile (a
/// generated ISO 8608 road: the harmonic sum has period `N·dx`) wraps
/// around; a non-periodic one holds its end values beyond its ends.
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
        Ok(Profile { dx, x0, left, right, periodic: false, s0: None, waviness: None, seed: None })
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

    /// Slope ∂z/∂x of `track` at `x` for the same linear interpolation as
    /// [`Profile::height`]: the slope of the segment containing x (right-
    /// continuous at samples); 0 beyond the ends of a non-periodic profile.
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
            (z[i] + f * d, d / self.dx)
        }
    }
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
}
