//! Deterministic road surfaces, the ADAMS-style set (docs/roads.md, "Deterministic surfaces").
//!
//! Each surface is `z(track, x) = offset + shape(track, x)`, with the shape
//! zero before its start `x0` unless stated. Edges are closed on the left:
//! a step is `h` at `x = x0` itself. The stochastic road and measured files
//! are [`Profile`]s (see [`super::iso8608`] and [`super::file`]); every
//! surface can be sampled onto a uniform grid with [`Surface::sample`].

use super::iso8608::{generate, RoadClass, RoadSpec};
use super::{Profile, Result, RoadError, Track};
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use std::f64::consts::{PI, TAU};

/// The shape of a deterministic surface (heights in m, lengths in m).
#[derive(Debug, Clone, PartialEq)]
pub enum SurfaceKind {
    /// z = 0.
    Flat,
    /// z = h for x ≥ x0 (a vertical edge the wheel meets with its circle).
    Step {
        /// Step height h (negative: a step down).
        height: f64,
        /// Edge position.
        x0: f64,
    },
    /// Inclined plane: z = slope·(x − x0) from x0 until |z| = height, then
    /// z = sign(slope)·height (running onto it; slope < 0 runs down).
    Ramp {
        /// Signed slope dz/dx (≠ 0).
        slope: f64,
        /// Height difference |Δz| (> 0).
        height: f64,
        /// Foot of the ramp.
        x0: f64,
    },
    /// Rectangular bump of height h on [x0, x0 + length); with a bevel b,
    /// linear edges: z = h(x − x0)/b on [x0, x0 + b), h up to x0 + length − b,
    /// then h(x0 + length − x)/b down to 0 at x0 + length (2b ≤ length).
    Plank {
        /// Height h.
        height: f64,
        /// Total length including bevels.
        length: f64,
        /// Bevel (edge) length b, `None` for vertical edges.
        bevel: Option<f64>,
        /// Start.
        x0: f64,
    },
    /// Rectangular hole: z = −depth on [x0, x0 + length).
    PotHole {
        /// Depth (> 0 goes down).
        depth: f64,
        /// Length.
        length: f64,
        /// Start.
        x0: f64,
    },
    /// Triangular obstacle: rises linearly to `height` at x0 + length/2,
    /// back to 0 at x0 + length.
    Roof {
        /// Peak height.
        height: f64,
        /// Base length.
        length: f64,
        /// Start.
        x0: f64,
    },
    /// z = a·sin(2π(x − x0)/λ) for x ≥ x0 (and x < x0 + waves·λ if `waves`).
    Sine {
        /// Amplitude a.
        amplitude: f64,
        /// Wave length λ.
        wavelength: f64,
        /// Start (z starts at 0 going up).
        x0: f64,
        /// Number of waves, `None` for an endless sine.
        waves: Option<f64>,
    },
    /// Linear sweep of the spatial frequency n = 1/λ from 1/λ_start at x0 to
    /// 1/λ_end at x0 + length: z = a·sin(φ(s)), s = x − x0 ∈ [0, length],
    /// φ(s) = 2π(n₀ s + (n₁ − n₀) s²/(2·length)); 0 outside.
    SineSweep {
        /// Amplitude a.
        amplitude: f64,
        /// Start wave length λ_start.
        wl_start: f64,
        /// End wave length λ_end.
        wl_end: f64,
        /// Sweep length.
        length: f64,
        /// Start.
        x0: f64,
    },
    /// Table (x, z_left, z_right), strictly increasing x, linear between
    /// points, the end values held beyond the ends.
    PolyLine {
        /// The points.
        points: Vec<(f64, f64, f64)>,
    },
    /// Stochastic-uneven road: rounded pot-holes and bumps covering a share
    /// i of the road, on a base profile ([`Uneven`]).
    StochasticUneven(Box<Uneven>),
}

/// Shortest defect (pot-hole or bump) of a stochastic-uneven road [m].
pub const DEFECT_MIN_LENGTH: f64 = 0.1;
/// Longest defect of a stochastic-uneven road [m].
pub const DEFECT_MAX_LENGTH: f64 = 0.5;
/// Length of the segments in which the right track repeats the left one's
/// defects (with probability = the correlation) [m].
pub const UNEVEN_SEGMENT: f64 = 2.0;
/// Sample spacing of an ISO 8608 base profile under the defects [m].
pub const UNEVEN_BASE_DX: f64 = 0.01;

/// One defect of a stochastic-uneven road: it starts at `x0`, is `length`
/// long, and reaches `height` (> 0 a bump, < 0 a pot-hole) between rounded
/// edges (see [`Defect::shape`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Defect {
    /// Start [m].
    pub x0: f64,
    /// Length ℓ [m], in [0.1, 0.5].
    pub length: f64,
    /// Signed height h [m]: |h| ≤ path_const.
    pub height: f64,
}

impl Defect {
    /// Height and slope at `s = x − x0` ∈ [0, ℓ): a flat top (bottom) of
    /// height h between two raised-cosine edges of length e = ℓ/4,
    /// z = h·½(1 − cos(π s/e)) on [0, e), h on [e, ℓ − e], mirrored on
    /// (ℓ − e, ℓ); continuous in height and slope at its ends (the rounded
    /// edges of the defects of the stochastic-uneven road, docs/roads.md).
    pub fn shape(&self, s: f64) -> (f64, f64) {
        let e = 0.25 * self.length;
        let h = self.height;
        let edge = |r: f64| (0.5 * h * (1.0 - (PI * r / e).cos()), 0.5 * h * PI / e * (PI * r / e).sin());
        if s < e {
            edge(s)
        } else if s > self.length - e {
            let (z, dz) = edge(self.length - s);
            (z, -dz)
        } else {
            (h, 0.0)
        }
    }
}

/// The stochastic-uneven road (the ADAMS 2D road STOCHASTIC_UNEVEN with its
/// "unevenness i" and "path_const", read as in docs/roads.md,
/// "Stochastic-uneven surface"): on `[x0, x0 + length]` a share i of each
/// track is covered by defects, pot-holes and bumps with equal probability,
/// lengths uniform in [0.1, 0.5] m, depth/height uniform in (0, path_const],
/// placed as a renewal process: gaps exponential with mean
/// ḡ = ℓ̄(1 − i)/i (ℓ̄ = 0.3 m) so that the expected covered share is
/// ℓ̄/(ℓ̄ + ḡ) = i, i.e. uniformly along the road. Under them a base profile:
/// flat, or an ISO 8608 class (periodic, its tracks correlated like the
/// defects). The right track repeats the left's defects in each 2 m segment
/// with probability = `correlation` (1: equal tracks, 0: independent).
/// Everything comes from ChaCha20 seeded with `seed` (stream 0: left
/// defects, 1: independent right defects, 2: segment choices).
#[derive(Debug, Clone, PartialEq)]
pub struct Uneven {
    /// Share i of the road covered by defects, in [0, 1].
    pub unevenness: f64,
    /// Largest defect depth/height path_const [m].
    pub path_const: f64,
    /// Seed.
    pub seed: u64,
    /// Correlation of the tracks in [0, 1].
    pub correlation: f64,
    /// Start of the uneven section [m].
    pub x0: f64,
    /// Length of the uneven section [m].
    pub length: f64,
    /// ISO 8608 class of the base profile (`None`: flat).
    pub base_class: Option<RoadClass>,
    base: Option<Profile>,
    left: Vec<Defect>,
    right: Vec<Defect>,
}

/// Uniform in [0, 1) from 53 bits of the stream (our own conversion, as the
/// ISO generator's: no change of `rand`'s float sampling alters a road).
fn unit(rng: &mut ChaCha20Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The defects of one track on [x0, x0 + length] (see [`Uneven`]).
fn defect_sequence(rng: &mut ChaCha20Rng, i: f64, path_const: f64, x0: f64, length: f64) -> Vec<Defect> {
    let mut out = Vec::new();
    if i <= 0.0 || path_const <= 0.0 {
        return out;
    }
    let mean_len = 0.5 * (DEFECT_MIN_LENGTH + DEFECT_MAX_LENGTH);
    let mean_gap = mean_len * (1.0 - i) / i;
    let end = x0 + length;
    let mut x = x0;
    loop {
        let gap = -mean_gap * (1.0 - unit(rng)).ln();
        let len = DEFECT_MIN_LENGTH + (DEFECT_MAX_LENGTH - DEFECT_MIN_LENGTH) * unit(rng);
        let h = path_const * (1.0 - unit(rng));
        let sign = if unit(rng) < 0.5 { -1.0 } else { 1.0 };
        let start = x + gap;
        if start + len > end {
            break;
        }
        out.push(Defect { x0: start, length: len, height: sign * h });
        x = start + len;
    }
    out
}

impl Uneven {
    /// Generates the road. Errors name the parameter: i in [0, 1],
    /// path_const ≥ 0 m, correlation in [0, 1], length > 0 m (≤ 10⁶ m).
    pub fn new(
        unevenness: f64,
        path_const: f64,
        seed: u64,
        correlation: f64,
        x0: f64,
        length: f64,
        base_class: Option<RoadClass>,
    ) -> Result<Uneven> {
        let bad = |m: String| Err(RoadError::Invalid(m));
        if !(0.0..=1.0).contains(&unevenness) {
            return bad(format!("unevenness i = {unevenness} must be in [0, 1]"));
        }
        if !(path_const >= 0.0 && path_const.is_finite()) {
            return bad(format!("path_const = {path_const} m must be >= 0"));
        }
        if !(0.0..=1.0).contains(&correlation) {
            return bad(format!("track correlation = {correlation} must be in [0, 1]"));
        }
        if !(length > 0.0 && length <= 1e6) || !x0.is_finite() {
            return bad(format!("uneven length = {length} m must be in (0, 1e6] m (start {x0} m)"));
        }
        let mut rng = ChaCha20Rng::seed_from_u64(seed);
        let left = defect_sequence(&mut rng, unevenness, path_const, x0, length);
        rng.set_stream(1);
        rng.set_word_pos(0);
        let indep = defect_sequence(&mut rng, unevenness, path_const, x0, length);
        rng.set_stream(2);
        rng.set_word_pos(0);
        let segments = (length / UNEVEN_SEGMENT).ceil() as usize + 1;
        let copy: Vec<bool> = (0..segments).map(|_| unit(&mut rng) < correlation).collect();
        let seg = |d: &Defect| (((d.x0 - x0) / UNEVEN_SEGMENT) as usize).min(segments - 1);
        let mut merged: Vec<Defect> =
            left.iter().filter(|d| copy[seg(d)]).chain(indep.iter().filter(|d| !copy[seg(d)])).copied().collect();
        merged.sort_by(|a, b| a.x0.total_cmp(&b.x0));
        let mut right: Vec<Defect> = Vec::with_capacity(merged.len());
        for d in merged {
            if right.last().is_none_or(|p: &Defect| d.x0 >= p.x0 + p.length) {
                right.push(d);
            }
        }
        let base = match base_class {
            None => None,
            Some(c) => {
                let n = (length / UNEVEN_BASE_DX).round().max(4.0);
                let spec =
                    RoadSpec::from_class(c, n * UNEVEN_BASE_DX, UNEVEN_BASE_DX, seed).with_two_tracks(correlation);
                Some(generate(&spec)?)
            }
        };
        Ok(Uneven { unevenness, path_const, seed, correlation, x0, length, base_class, base, left, right })
    }

    /// The defects of a track, sorted by start, not overlapping.
    pub fn defects(&self, track: Track) -> &[Defect] {
        match track {
            Track::Left => &self.left,
            Track::Right => &self.right,
        }
    }

    /// The covered share of a track: Σℓ / length.
    pub fn defect_share(&self, track: Track) -> f64 {
        self.defects(track).iter().map(|d| d.length).sum::<f64>() / self.length
    }

    /// The defect under x (if any) and its local coordinate s = x − x0.
    fn defect_at(&self, track: Track, x: f64) -> Option<(&Defect, f64)> {
        let d = self.defects(track);
        let i = d.partition_point(|d| d.x0 <= x);
        (i > 0).then(|| &d[i - 1]).filter(|d| x < d.x0 + d.length).map(|d| (d, x - d.x0))
    }

    /// Height and slope at x: base profile + defect.
    pub fn height_slope(&self, track: Track, x: f64) -> (f64, f64) {
        let (zb, sb) = self.base.as_ref().map_or((0.0, 0.0), |p| p.height_slope(track, x));
        match self.defect_at(track, x) {
            Some((d, s)) => {
                let (z, dz) = d.shape(s);
                (zb + z, sb + dz)
            }
            None => (zb, sb),
        }
    }

    /// Height of the defect alone at x (0 between defects).
    pub fn defect_height(&self, track: Track, x: f64) -> f64 {
        self.defect_at(track, x).map_or(0.0, |(d, s)| d.shape(s).0)
    }
}

/// A deterministic surface: shape, height offset and friction scale μ_s.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// The shape.
    pub kind: SurfaceKind,
    /// Height offset added everywhere [m].
    pub offset: f64,
    /// Friction scale factor μ_s (multiplies the tyre's friction; default 1).
    pub friction_scale: f64,
}

impl Surface {
    /// A surface with offset 0 and μ_s = 1, after checking its parameters.
    pub fn new(kind: SurfaceKind) -> Result<Self> {
        let s = Surface { kind, offset: 0.0, friction_scale: 1.0 };
        s.validate()?;
        Ok(s)
    }

    /// Check the parameters (positive lengths, bevels that fit, increasing
    /// poly-line x, finite numbers).
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(RoadError::Invalid(m));
        let pos = |name: &str, v: f64| -> Result<()> {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(RoadError::Invalid(format!("{name} = {v} must be positive")))
            }
        };
        if !self.offset.is_finite() || !(self.friction_scale >= 0.0 && self.friction_scale.is_finite()) {
            return bad(format!("offset {} / friction scale {} invalid", self.offset, self.friction_scale));
        }
        match &self.kind {
            SurfaceKind::Flat | SurfaceKind::Step { .. } | SurfaceKind::StochasticUneven(_) => Ok(()),
            SurfaceKind::Ramp { slope, height, .. } => {
                if *slope == 0.0 || !slope.is_finite() {
                    return bad(format!("ramp slope = {slope} must be non-zero"));
                }
                pos("ramp height", *height)
            }
            SurfaceKind::Plank { length, bevel, .. } => {
                pos("plank length", *length)?;
                if let Some(b) = bevel {
                    pos("plank bevel", *b)?;
                    if 2.0 * b > *length {
                        return bad(format!("plank bevels 2·{b} longer than the plank {length}"));
                    }
                }
                Ok(())
            }
            SurfaceKind::PotHole { length, .. } => pos("pot-hole length", *length),
            SurfaceKind::Roof { length, .. } => pos("roof length", *length),
            SurfaceKind::Sine { wavelength, waves, .. } => {
                pos("sine wave length", *wavelength)?;
                waves.map_or(Ok(()), |w| pos("number of waves", w))
            }
            SurfaceKind::SineSweep { wl_start, wl_end, length, .. } => {
                pos("sweep start wave length", *wl_start)?;
                pos("sweep end wave length", *wl_end)?;
                pos("sweep length", *length)
            }
            SurfaceKind::PolyLine { points } => {
                if points.is_empty() {
                    return bad("poly-line without points".into());
                }
                for w in points.windows(2) {
                    if !(w[1].0 > w[0].0) {
                        return bad(format!("poly-line x = {} does not increase after {}", w[1].0, w[0].0));
                    }
                }
                Ok(())
            }
        }
    }

    /// Height of the surface at x on `track`, by the defining formula.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        self.offset + self.shape(track, x)
    }

    fn shape(&self, track: Track, x: f64) -> f64 {
        match &self.kind {
            SurfaceKind::Flat => 0.0,
            SurfaceKind::StochasticUneven(u) => u.height_slope(track, x).0,
            SurfaceKind::Step { height, x0 } => {
                if x >= *x0 {
                    *height
                } else {
                    0.0
                }
            }
            SurfaceKind::Ramp { slope, height, x0 } => {
                if x < *x0 {
                    0.0
                } else {
                    let z = slope * (x - x0);
                    z.clamp(-height, *height)
                }
            }
            SurfaceKind::Plank { height, length, bevel, x0 } => {
                let s = x - x0;
                if s < 0.0 || s >= *length {
                    0.0
                } else {
                    match bevel {
                        Some(b) if s < *b => height * s / b,
                        Some(b) if s > length - b => height * (length - s) / b,
                        _ => *height,
                    }
                }
            }
            SurfaceKind::PotHole { depth, length, x0 } => {
                let s = x - x0;
                if (0.0..*length).contains(&s) {
                    -depth
                } else {
                    0.0
                }
            }
            SurfaceKind::Roof { height, length, x0 } => {
                let s = x - x0;
                if s < 0.0 || s > *length {
                    0.0
                } else {
                    let half = 0.5 * length;
                    height * (1.0 - (s - half).abs() / half)
                }
            }
            SurfaceKind::Sine { amplitude, wavelength, x0, waves } => {
                let s = x - x0;
                if s < 0.0 || waves.is_some_and(|w| s >= w * wavelength) {
                    0.0
                } else {
                    amplitude * (TAU * s / wavelength).sin()
                }
            }
            SurfaceKind::SineSweep { amplitude, wl_start, wl_end, length, x0 } => {
                let s = x - x0;
                if s < 0.0 || s > *length {
                    0.0
                } else {
                    let (n0, n1) = (1.0 / wl_start, 1.0 / wl_end);
                    amplitude * (TAU * (n0 * s + (n1 - n0) * s * s / (2.0 * length))).sin()
                }
            }
            SurfaceKind::PolyLine { points } => {
                let z = |p: &(f64, f64, f64)| if track == Track::Left { p.1 } else { p.2 };
                let first = &points[0];
                let last = &points[points.len() - 1];
                if x <= first.0 {
                    return z(first);
                }
                if x >= last.0 {
                    return z(last);
                }
                let i = points.partition_point(|p| p.0 <= x); // points[i-1].0 ≤ x < points[i].0
                let (a, b) = (&points[i - 1], &points[i]);
                let f = (x - a.0) / (b.0 - a.0);
                z(a) + f * (z(b) - z(a))
            }
        }
    }

    /// Slope ∂z/∂x of the surface at x on `track`: the derivative of the
    /// defining formula of [`Surface::height`], right-continuous at kinks
    /// (the same closed-left convention as the heights). Vertical edges
    /// (step, plank without bevel, pot-hole) have a slope of 0 on either
    /// side: the jump itself carries no slope (its derivative would be a
    /// Dirac impulse).
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        match &self.kind {
            SurfaceKind::Flat | SurfaceKind::Step { .. } | SurfaceKind::PotHole { .. } => 0.0,
            SurfaceKind::StochasticUneven(u) => u.height_slope(track, x).1,
            SurfaceKind::Ramp { slope, height, x0 } => {
                if x >= *x0 && (slope * (x - x0)).abs() < *height {
                    *slope
                } else {
                    0.0
                }
            }
            SurfaceKind::Plank { height, length, bevel, x0 } => {
                let s = x - x0;
                match bevel {
                    Some(b) if (0.0..*b).contains(&s) => height / b,
                    Some(b) if s >= length - b && s < *length => -height / b,
                    _ => 0.0,
                }
            }
            SurfaceKind::Roof { height, length, x0 } => {
                let s = x - x0;
                let half = 0.5 * length;
                if (0.0..half).contains(&s) {
                    height / half
                } else if s >= half && s < *length {
                    -height / half
                } else {
                    0.0
                }
            }
            SurfaceKind::Sine { amplitude, wavelength, x0, waves } => {
                let s = x - x0;
                if s < 0.0 || waves.is_some_and(|w| s >= w * wavelength) {
                    0.0
                } else {
                    amplitude * TAU / wavelength * (TAU * s / wavelength).cos()
                }
            }
            SurfaceKind::SineSweep { amplitude, wl_start, wl_end, length, x0 } => {
                let s = x - x0;
                if s < 0.0 || s >= *length {
                    0.0
                } else {
                    let (n0, n1) = (1.0 / wl_start, 1.0 / wl_end);
                    let phi = TAU * (n0 * s + (n1 - n0) * s * s / (2.0 * length));
                    amplitude * (phi).cos() * TAU * (n0 + (n1 - n0) * s / length)
                }
            }
            SurfaceKind::PolyLine { points } => {
                let z = |p: &(f64, f64, f64)| if track == Track::Left { p.1 } else { p.2 };
                if x < points[0].0 || x >= points[points.len() - 1].0 {
                    return 0.0;
                }
                let i = points.partition_point(|p| p.0 <= x);
                let (a, b) = (&points[i - 1], &points[i]);
                (z(b) - z(a)) / (b.0 - a.0)
            }
        }
    }

    /// Friction scale μ_s at x (uniform over the surface).
    pub fn friction_scale(&self, _x: f64) -> f64 {
        self.friction_scale
    }

    /// True when left and right tracks differ (only a poly-line can).
    pub fn two_tracks(&self) -> bool {
        match &self.kind {
            SurfaceKind::PolyLine { points } => points.iter().any(|p| p.1 != p.2),
            SurfaceKind::StochasticUneven(u) => u.left != u.right || u.base.as_ref().is_some_and(|b| b.right.is_some()),
            _ => false,
        }
    }

    /// Sample the surface at `x_k = x_start + k·dx`, k = 0 … round(length/dx)
    /// (both ends included), as a non-periodic profile (two tracks if they
    /// differ).
    pub fn sample(&self, x_start: f64, length: f64, dx: f64) -> Result<Profile> {
        self.validate()?;
        if !(dx > 0.0 && length >= 0.0 && dx.is_finite() && length.is_finite()) {
            return Err(RoadError::Invalid(format!("sampling length {length} with dx {dx}")));
        }
        let n = (length / dx).round() as usize + 1;
        let xs = |k: usize| x_start + k as f64 * dx;
        let left = (0..n).map(|k| self.height(Track::Left, xs(k))).collect();
        let right = self.two_tracks().then(|| (0..n).map(|k| self.height(Track::Right, xs(k))).collect());
        Profile::from_samples(x_start, dx, left, right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::envelope::envelope;

    fn s(kind: SurfaceKind) -> Surface {
        Surface::new(kind).unwrap()
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");
    }

    #[test]
    fn flat_step_ramp() {
        let mut f = s(SurfaceKind::Flat);
        f.offset = 0.2;
        f.friction_scale = 0.5;
        close(f.height(Track::Left, -3.0), 0.2);
        assert_eq!(f.friction_scale(1.0), 0.5);
        let st = s(SurfaceKind::Step { height: 0.05, x0: 1.0 });
        close(st.height(Track::Left, 0.999), 0.0);
        close(st.height(Track::Left, 1.0), 0.05);
        close(st.height(Track::Right, 7.0), 0.05);
        let up = s(SurfaceKind::Ramp { slope: 0.1, height: 0.05, x0: 2.0 });
        close(up.height(Track::Left, 1.9), 0.0);
        close(up.height(Track::Left, 2.25), 0.025);
        close(up.height(Track::Left, 2.5), 0.05);
        close(up.height(Track::Left, 9.0), 0.05);
        let down = s(SurfaceKind::Ramp { slope: -0.2, height: 0.04, x0: 2.0 });
        close(down.height(Track::Left, 2.1), -0.02);
        close(down.height(Track::Left, 2.2), -0.04);
        close(down.height(Track::Left, 5.0), -0.04);
        close(down.height(Track::Left, 1.0), 0.0);
        assert!(Surface::new(SurfaceKind::Ramp { slope: 0.0, height: 0.1, x0: 0.0 }).is_err());
    }

    #[test]
    fn plank_pothole_roof() {
        let p = s(SurfaceKind::Plank { height: 0.1, length: 1.0, bevel: None, x0: 1.0 });
        close(p.height(Track::Left, 0.99), 0.0);
        close(p.height(Track::Left, 1.0), 0.1);
        close(p.height(Track::Left, 1.99), 0.1);
        close(p.height(Track::Left, 2.0), 0.0);
        let b = s(SurfaceKind::Plank { height: 0.1, length: 1.0, bevel: Some(0.2), x0: 1.0 });
        close(b.height(Track::Left, 1.05), 0.025);
        close(b.height(Track::Left, 1.2), 0.1);
        close(b.height(Track::Left, 1.5), 0.1);
        close(b.height(Track::Left, 1.85), 0.075);
        close(b.height(Track::Left, 2.0), 0.0);
        assert!(Surface::new(SurfaceKind::Plank { height: 0.1, length: 1.0, bevel: Some(0.6), x0: 0.0 }).is_err());
        let h = s(SurfaceKind::PotHole { depth: 0.03, length: 0.5, x0: 0.0 });
        close(h.height(Track::Left, 0.25), -0.03);
        close(h.height(Track::Left, 0.5), 0.0);
        close(h.height(Track::Left, -0.01), 0.0);
        let r = s(SurfaceKind::Roof { height: 0.08, length: 0.4, x0: 1.0 });
        close(r.height(Track::Left, 1.1), 0.04);
        close(r.height(Track::Left, 1.2), 0.08);
        close(r.height(Track::Left, 1.3), 0.04);
        close(r.height(Track::Left, 1.5), 0.0);
    }

    #[test]
    fn sines_and_polyline() {
        let w = s(SurfaceKind::Sine { amplitude: 0.02, wavelength: 2.0, x0: 1.0, waves: Some(2.0) });
        close(w.height(Track::Left, 1.5), 0.02);
        close(w.height(Track::Left, 2.5), -0.02);
        close(w.height(Track::Left, 4.5), -0.02);
        close(w.height(Track::Left, 5.5), 0.0); // after two waves
        close(w.height(Track::Left, 0.5), 0.0);
        let sw = s(SurfaceKind::SineSweep { amplitude: 0.01, wl_start: 4.0, wl_end: 1.0, length: 10.0, x0: 0.0 });
        for x in [0.0, 1.3, 5.0, 9.9] {
            let phi = TAU * (0.25 * x + 0.75 * x * x / 20.0);
            close(sw.height(Track::Left, x), 0.01 * phi.sin());
        }
        close(sw.height(Track::Left, 10.5), 0.0);
        let pl = s(SurfaceKind::PolyLine { points: vec![(0.0, 0.0, 0.1), (1.0, 0.2, 0.1), (3.0, 0.0, -0.1)] });
        close(pl.height(Track::Left, 0.5), 0.1);
        close(pl.height(Track::Right, 2.0), 0.0);
        close(pl.height(Track::Left, 1.0), 0.2);
        close(pl.height(Track::Left, -1.0), 0.0);
        close(pl.height(Track::Right, 9.0), -0.1);
        assert!(Surface::new(SurfaceKind::PolyLine { points: vec![(1.0, 0.0, 0.0), (1.0, 1.0, 1.0)] }).is_err());
        let p = pl.sample(0.0, 3.0, 0.5).unwrap();
        assert_eq!(p.len(), 7);
        close(p.height(Track::Right, 2.0), 0.0);
        assert!(p.right.is_some());
    }

    #[test]
    fn slopes_match_central_differences() {
        let kinds = [
            SurfaceKind::Ramp { slope: 0.1, height: 0.05, x0: 2.0 },
            SurfaceKind::Ramp { slope: -0.2, height: 0.04, x0: 2.0 },
            SurfaceKind::Plank { height: 0.1, length: 1.0, bevel: Some(0.2), x0: 1.0 },
            SurfaceKind::Roof { height: 0.08, length: 0.4, x0: 1.0 },
            SurfaceKind::Sine { amplitude: 0.02, wavelength: 2.0, x0: 1.0, waves: Some(2.0) },
            SurfaceKind::SineSweep { amplitude: 0.01, wl_start: 4.0, wl_end: 1.0, length: 10.0, x0: 0.0 },
            SurfaceKind::PolyLine { points: vec![(0.0, 0.0, 0.1), (1.0, 0.2, 0.1), (3.0, 0.0, -0.1)] },
            SurfaceKind::Step { height: 0.05, x0: 1.0 },
        ];
        let h = 1e-6;
        for kind in kinds {
            let sf = s(kind);
            let mut nonzero = 0;
            for k in 0..1200 {
                let x = -0.5 + k as f64 * 0.01 + 0.00237; // off the kinks
                for tr in [Track::Left, Track::Right] {
                    let fd = (sf.height(tr, x + h) - sf.height(tr, x - h)) / (2.0 * h);
                    let sl = sf.slope(tr, x);
                    assert!((fd - sl).abs() < 1e-6, "{:?} at {x}: slope {sl}, difference {fd}", sf.kind);
                    nonzero += (sl != 0.0) as usize;
                }
            }
            assert_eq!(nonzero == 0, matches!(sf.kind, SurfaceKind::Step { .. }), "{:?}", sf.kind);
        }
    }

    fn uneven(i: f64, seed: u64, corr: f64, base: Option<RoadClass>) -> Uneven {
        Uneven::new(i, 0.03, seed, corr, 0.0, 10_000.0, base).unwrap()
    }

    #[test]
    fn uneven_share_depth_and_seed() {
        for i in [0.05, 0.1, 0.2, 0.5] {
            let u = uneven(i, 3, 0.0, None);
            for tr in [Track::Left, Track::Right] {
                let share = u.defect_share(tr);
                assert!((share - i).abs() < 0.01, "i = {i}: {tr:?} share {share}");
                // Measured on a 1 cm grid: the share of points off the base.
                let n = 1_000_000;
                let off = (0..n).filter(|k| u.defect_height(tr, (*k as f64 + 0.5) * 0.01) != 0.0).count();
                let measured = off as f64 / n as f64;
                assert!((measured - i).abs() < 0.01, "i = {i}: measured share {measured}");
                let deepest = u.defects(tr).iter().map(|d| d.height.abs()).fold(0.0, f64::max);
                assert!(deepest <= 0.03 && deepest > 0.029, "deepest {deepest}");
                for d in u.defects(tr) {
                    assert!((DEFECT_MIN_LENGTH..=DEFECT_MAX_LENGTH).contains(&d.length));
                }
                for w in u.defects(tr).windows(2) {
                    assert!(w[1].x0 >= w[0].x0 + w[0].length);
                }
                let bumps = u.defects(tr).iter().filter(|d| d.height > 0.0).count() as f64;
                let frac = bumps / u.defects(tr).len() as f64;
                assert!((frac - 0.5).abs() < 0.05, "bump share {frac}");
            }
        }
        assert_eq!(uneven(0.2, 5, 0.3, None), uneven(0.2, 5, 0.3, None));
        assert_ne!(uneven(0.2, 5, 0.3, None).defects(Track::Left), uneven(0.2, 6, 0.3, None).defects(Track::Left));
        assert!(uneven(0.0, 5, 0.0, None).defects(Track::Left).is_empty());
        assert!(Uneven::new(1.2, 0.03, 1, 0.0, 0.0, 100.0, None).is_err());
        assert!(Uneven::new(0.1, -0.03, 1, 0.0, 0.0, 100.0, None).is_err());
        assert!(Uneven::new(0.1, 0.03, 1, 1.5, 0.0, 100.0, None).is_err());
    }

    #[test]
    fn uneven_tracks_correlation_and_base() {
        let same = uneven(0.2, 9, 1.0, None);
        assert_eq!(same.defects(Track::Left), same.defects(Track::Right));
        let sf = s(SurfaceKind::StochasticUneven(Box::new(same)));
        assert!(!sf.two_tracks());
        let indep = uneven(0.2, 9, 0.0, None);
        let shared = |u: &Uneven| {
            let l = u.defects(Track::Left);
            u.defects(Track::Right).iter().filter(|d| l.contains(d)).count() as f64 / l.len() as f64
        };
        assert_eq!(shared(&indep), 0.0);
        let half = uneven(0.2, 9, 0.5, None);
        let f = shared(&half);
        assert!((f - 0.5).abs() < 0.05, "shared defects {f}");
        // The defects ride on the base profile; heights and slopes agree.
        let b = uneven(0.2, 2, 0.0, Some(RoadClass::C));
        let base = b.base.as_ref().unwrap();
        let mut on = 0;
        for k in 0..20_000 {
            let x = 0.003 + k as f64 * 0.0497;
            let (z, sl) = b.height_slope(Track::Left, x);
            assert!((z - base.height(Track::Left, x) - b.defect_height(Track::Left, x)).abs() < 1e-15);
            let h = 1e-7;
            let fd = (b.height_slope(Track::Left, x + h).0 - b.height_slope(Track::Left, x - h).0) / (2.0 * h);
            let frac = (x / UNEVEN_BASE_DX).fract();
            if b.defect_at(Track::Left, x).is_some() && frac > 1e-4 && frac < 1.0 - 1e-4 {
                on += 1;
                assert!((fd - sl).abs() < 1e-4 * (1.0 + sl.abs()), "x {x}: {fd} vs {sl}");
            }
        }
        assert!(on > 3000);
    }

    #[test]
    fn sampled_step_envelope_touches_early() {
        let st = s(SurfaceKind::Step { height: 0.1, x0: 2.0 });
        let p = st.sample(0.0, 4.0, 0.001).unwrap();
        let e = envelope(&p, Track::Left, 0.3).unwrap();
        // centre 0.2 m before the edge already lifted: R = 0.3, h = 0.1
        let k = 1800;
        close(e.ye[k], 0.1 + (0.09f64 - 0.04).sqrt());
    }
}
