//! Circular wheel envelope (equidistant) table (Mišún 1990; docs/roads.md, "Circular wheel envelope").
//!
//! For the wheel centre at x the undeformed circle of radius R resting on the
//! profile y has its centre at
//!
//! ```text
//! y_e(x) = max over ξ in [x−R, x+R] of  y(ξ) + sqrt(R² − (ξ − x)²)
//! ```
//!
//! **Discretisation (stated):** x and ξ both run over the samples
//! `x_k = x0 + kΔx`: the profile is taken as its set of sample points.
//! A corner that lies on a sample (a step, a plank edge) is therefore met
//! with the exact circle–corner geometry; on a smooth profile the
//! tangent point is rounded to a sample, which lowers y_e by at most about
//! `(Δx/2)²·(1/R + |y''|)/2`. Outside a non-periodic profile its end values
//! continue (flat run-in and run-out, as [`Profile::height`]); a periodic
//! profile wraps.
//!
//! # Method: a monotone deque over the family of caps, O(N)·O(log m)
//! Each sample j defines a cap `c_j(x) = y_j + sqrt(R² − (x − x_j)²)` for
//! `|x − x_j| ≤ R`, i.e. for the query indices `k` with `|k − j| ≤ m`,
//! `m = ⌊R/Δx⌋`. For i < j on their common domain
//! `c_j − c_i` has derivative `g(x − x_i) − g(x − x_j) > 0`, `g(t) = t/sqrt(R² − t²)`
//! increasing, so the difference is strictly increasing: **two caps cross at
//! most once and the right-hand one wins after the crossing** (pseudo-lines).
//! For such a family the upper envelope over a sliding window is kept in a
//! deque of candidate indices j₁ < j₂ < … where each j_t is best from its
//! start index s_t (the first query where it beats j_{t−1}, found by a
//! binary search over the ≤ 2m+1 query indices of the common domain, or
//! "after j_{t−1} leaves the window" if it never beats it there) and
//! s₁ ≤ s₂ ≤ … . A new cap j (entering when the query reaches j − m) pops
//! the back b while its start against b is ≤ s_b (b is then never best:
//! before s_b its predecessor beats it, from there on j does); the front is
//! popped while the next start is ≤ k (this also removes caps that left the
//! window, because a start is never later than its predecessor's exit).
//! The front is then the maximiser. Every index is pushed and popped once,
//! and each push costs O(1) binary searches of O(log m) comparisons, so
//! the table costs O(N log(R/Δx)) time and O(N + m) memory — against
//! O(N·m) for a window scan. Ties go to the right-hand cap (the larger ξ).
//! The test `fast_equals_brute_force` checks it against the window scan.

use super::{Profile, Result, RoadError, Track};
use std::collections::VecDeque;

/// The envelope table of one track for one wheel radius, on the profile's
/// sample grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// Wheel radius R [m].
    pub radius: f64,
    /// Grid spacing (the profile's).
    pub dx: f64,
    /// Position of the first entry (the profile's x0).
    pub x0: f64,
    /// Centre heights y_e(x_k).
    pub ye: Vec<f64>,
    /// Contact points ξ*(x_k) (in the profile's x; beyond the period for a
    /// periodic profile near its ends).
    pub contact_x: Vec<f64>,
    /// Contact heights y(ξ*).
    pub contact_y: Vec<f64>,
    /// Contact arm R_y = ξ* − x (positive when C is ahead).
    pub ry: Vec<f64>,
    /// Vertical arm R_x = y_e − y(ξ*).
    pub rx: Vec<f64>,
    /// Contact angle α = atan2(R_y, R_x).
    pub alpha: Vec<f64>,
}

/// Build the envelope table of `track` for a wheel of radius `radius`
/// (see the module documentation for the method and its accuracy).
pub fn envelope(profile: &Profile, track: Track, radius: f64) -> Result<Envelope> {
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(RoadError::Invalid(format!("wheel radius {radius} must be positive")));
    }
    let y = profile.track(track);
    let n = y.len();
    if n == 0 {
        return Err(RoadError::Invalid("envelope of an empty profile".into()));
    }
    let dx = profile.dx;
    let r2 = radius * radius;
    let mut m = (radius / dx).floor() as usize;
    while m > 0 && (m as f64 * dx) * (m as f64 * dx) > r2 {
        m -= 1;
    }
    // Padded samples: index p = j + m for j in −m … n−1+m.
    let pad: Vec<f64> = (0..n + 2 * m)
        .map(|p| {
            let j = p as i64 - m as i64;
            if profile.periodic {
                y[j.rem_euclid(n as i64) as usize]
            } else {
                y[j.clamp(0, n as i64 - 1) as usize]
            }
        })
        .collect();
    let best = cap_envelope(&pad, m, dx, r2);
    let mut e = Envelope {
        radius,
        dx,
        x0: profile.x0,
        ye: Vec::with_capacity(n),
        contact_x: Vec::with_capacity(n),
        contact_y: Vec::with_capacity(n),
        ry: Vec::with_capacity(n),
        rx: Vec::with_capacity(n),
        alpha: Vec::with_capacity(n),
    };
    for (k, &p) in best.iter().enumerate() {
        let off = p as i64 - (k + m) as i64; // ξ* − x in samples
        let t = off as f64 * dx;
        let yc = pad[p];
        let rx = (r2 - t * t).max(0.0).sqrt();
        e.ye.push(yc + rx);
        e.contact_x.push(profile.x0 + (k as i64 + off) as f64 * dx);
        e.contact_y.push(yc);
        e.ry.push(t);
        e.rx.push(rx);
        e.alpha.push(t.atan2(rx));
    }
    Ok(e)
}

/// For the queries q = m … len−1−m of `y` (padded), the index of the cap
/// maximising `y_j + sqrt(R² − ((j−q)Δx)²)` over |j − q| ≤ m.
fn cap_envelope(y: &[f64], m: usize, dx: f64, r2: f64) -> Vec<usize> {
    let len = y.len();
    let n = len - 2 * m;
    let cap = |j: usize, q: usize| {
        let t = (j as f64 - q as f64) * dx;
        y[j] + (r2 - t * t).max(0.0).sqrt()
    };
    // First query index in [j − m, i + m] at which cap j ≥ cap i (i < j),
    // or i + m + 1 (i has left the window) if there is none.
    let start = |i: usize, j: usize| -> usize {
        let lo = j.saturating_sub(m);
        let hi = i + m; // inclusive
        if lo > hi {
            return i + m + 1;
        }
        if cap(j, hi) < cap(i, hi) {
            return i + m + 1;
        }
        let (mut a, mut b) = (lo, hi); // predicate true at b
        if cap(j, a) >= cap(i, a) {
            return a;
        }
        while b - a > 1 {
            let c = a + (b - a) / 2;
            if cap(j, c) >= cap(i, c) {
                b = c;
            } else {
                a = c;
            }
        }
        b
    };
    let mut dq: VecDeque<(usize, usize)> = VecDeque::with_capacity(2 * m + 2);
    let mut next = 0usize;
    let mut out = Vec::with_capacity(n);
    for q in m..m + n {
        while next <= q + m {
            let j = next;
            loop {
                let Some(&(b, sb)) = dq.back() else {
                    dq.push_back((j, 0));
                    break;
                };
                let s = start(b, j);
                if dq.len() > 1 && s <= sb {
                    dq.pop_back(); // b is never best: its predecessor, then j, beat it
                } else {
                    dq.push_back((j, s));
                    break;
                }
            }
            next += 1;
        }
        while dq.len() > 1 && dq[1].1 <= q {
            dq.pop_front();
        }
        out.push(dq[0].0);
    }
    out
}

impl Envelope {
    /// y_e at x, linear between table entries (ends held).
    pub fn height_at(&self, x: f64) -> f64 {
        let n = self.ye.len();
        let t = (x - self.x0) / self.dx;
        if t <= 0.0 {
            return self.ye[0];
        }
        if t >= (n - 1) as f64 {
            return self.ye[n - 1];
        }
        let i = t.floor() as usize;
        let f = t - i as f64;
        self.ye[i] + f * (self.ye[i + 1] - self.ye[i])
    }
}

/// The tyre stiffness ellipse in x, y for contact angle α: radial k_R along
/// n = (−sin α, cos α), tangential k_T along t = (cos α, sin α),
/// K = k_R n nᵀ + k_T t tᵀ:
/// `k_x = k_R sin²α + k_T cos²α`, `k_y = k_R cos²α + k_T sin²α`,
/// `k_xy = −(k_R − k_T) sin α cos α`. Returns (k_x, k_y, k_xy).
pub fn stiffness_xy(k_r: f64, k_t: f64, alpha: f64) -> (f64, f64, f64) {
    let (s, c) = alpha.sin_cos();
    (k_r * s * s + k_t * c * c, k_r * c * c + k_t * s * s, -(k_r - k_t) * s * c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::iso8608::{generate, RoadClass, RoadSpec};
    use rand::{Rng, SeedableRng};
    use std::f64::consts::{FRAC_PI_2, TAU};

    /// The definition, scanned over the window for every sample.
    fn brute(p: &Profile, r: f64) -> Vec<(f64, f64)> {
        let n = p.len();
        let m = {
            let mut m = (r / p.dx).floor() as i64;
            while m > 0 && (m as f64 * p.dx).powi(2) > r * r {
                m -= 1;
            }
            m
        };
        (0..n as i64)
            .map(|k| {
                let mut best = (f64::NEG_INFINITY, 0.0);
                for o in -m..=m {
                    let j = k + o;
                    let yj = if p.periodic {
                        p.left[j.rem_euclid(n as i64) as usize]
                    } else {
                        p.left[j.clamp(0, n as i64 - 1) as usize]
                    };
                    let t = o as f64 * p.dx;
                    let v = yj + (r * r - t * t).max(0.0).sqrt();
                    if v >= best.0 {
                        best = (v, t);
                    }
                }
                best
            })
            .collect()
    }

    #[test]
    fn flat_road() {
        let p = Profile::from_samples(0.0, 0.01, vec![0.0; 500], None).unwrap();
        let e = envelope(&p, Track::Left, 0.3).unwrap();
        assert!(e.ye.iter().all(|v| (v - 0.3).abs() < 1e-15));
        assert!(e.alpha.iter().all(|a| *a == 0.0));
        assert!(e.ry.iter().all(|a| *a == 0.0));
    }

    #[test]
    fn step_gives_the_circle_about_the_corner() {
        let (dx, r, h) = (0.001, 0.4, 0.05);
        let ks = 1000; // x_s = 1.0
        let xs = ks as f64 * dx;
        let y: Vec<f64> = (0..3000).map(|k| if k >= ks { h } else { 0.0 }).collect();
        let p = Profile::from_samples(0.0, dx, y, None).unwrap();
        let e = envelope(&p, Track::Left, r).unwrap();
        let x_first = xs - r * ((r - h) / r).acos().sin(); // first touch of the corner
        let mut between = 0;
        for k in 0..3000 {
            let x = k as f64 * dx;
            if x >= xs {
                assert!((e.ye[k] - (h + r)).abs() < 1e-12, "k {k}");
                assert!(e.alpha[k].abs() < 1e-15);
            } else if x <= x_first {
                assert!((e.ye[k] - r).abs() < 1e-12, "k {k}");
            } else {
                between += 1;
                let want = h + (r * r - (xs - x) * (xs - x)).sqrt();
                assert!((e.ye[k] - want).abs() < 1e-12, "k {k}: {} vs {want}", e.ye[k]);
                // contact on the corner, ahead of the centre: excited early
                assert!((e.contact_x[k] - xs).abs() < 1e-12 && e.ry[k] > 0.0 && e.alpha[k] > 0.0);
                assert!((e.rx[k].hypot(e.ry[k]) - r).abs() < 1e-12);
            }
        }
        assert!(between > 100, "{between}");
        // the wheel rises before its centre reaches the step
        assert!(e.height_at(xs - 0.05) > r + 1e-3);
    }

    #[test]
    fn long_wave_sine_is_profile_plus_radius_to_the_curvature_term() {
        let (dx, r, a, wl) = (0.005, 0.5, 0.01, 10.0);
        let n = 4000; // two periods
        let k0 = TAU / wl;
        let y: Vec<f64> = (0..n).map(|k| a * (k0 * k as f64 * dx).sin()).collect();
        let mut p = Profile::from_samples(0.0, dx, y.clone(), None).unwrap();
        p.periodic = true;
        let e = envelope(&p, Track::Left, r).unwrap();
        // circle tangent at ξ = x + δ: y_e ≈ y + R + R y'²/(2(1 − R y''))
        // (second-order Taylor of y(x+δ) + sqrt(R²−δ²) in δ), so
        // 0 ≤ y_e − y − R ≤ R s²/(2(1 − R a k²)) with s = a k the largest slope.
        let s = a * k0;
        let bound = r * s * s / (2.0 * (1.0 - r * a * k0 * k0));
        let disc = dx * dx * (1.0 / r + a * k0 * k0) / 2.0; // sample rounding of ξ*
        let mut worst: f64 = 0.0;
        for (k, yk) in y.iter().enumerate().take(n) {
            let x = k as f64 * dx;
            let d = e.ye[k] - yk - r;
            assert!(d >= -1e-15 && d <= bound + 1e-15, "k {k}: {d} vs {bound}");
            let yp = a * k0 * (k0 * x).cos();
            let ypp = -a * k0 * k0 * (k0 * x).sin();
            let pred = r * yp * yp / (2.0 * (1.0 - r * ypp));
            worst = worst.max((d - pred).abs());
        }
        // the next Taylor terms are O(R³ y'⁴ ...) ≈ 1e-9 here
        assert!(worst < 0.02 * bound + disc, "{worst} vs {bound}");
        assert!(bound > 9e-6 && bound < 1.1e-5);
    }

    #[test]
    fn fast_equals_brute_force() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        for (n, dx, r, periodic) in
            [(3000, 0.01, 0.37, false), (2000, 0.01, 0.5, true), (500, 0.05, 0.02, false), (400, 0.1, 3.0, true)]
        {
            // rough white noise plus steps and a spike: many crossings
            let y: Vec<f64> = (0..n)
                .map(|k| {
                    let base = rng.random_range(-0.02..0.02);
                    base + if k % 300 < 40 { 0.1 } else { 0.0 } + if k == n / 2 { 0.3 } else { 0.0 }
                })
                .collect();
            let mut p = Profile::from_samples(0.0, dx, y, None).unwrap();
            p.periodic = periodic;
            let e = envelope(&p, Track::Left, r).unwrap();
            let b = brute(&p, r);
            for (k, bk) in b.iter().enumerate().take(n) {
                assert!((e.ye[k] - bk.0).abs() < 1e-12, "n {n} k {k}: {} vs {}", e.ye[k], bk.0);
            }
        }
        // and a generated rough road
        let mut spec = RoadSpec::from_class(RoadClass::E, 20.48, 0.01, 4);
        spec.n_min = None;
        let p = generate(&spec).unwrap();
        let e = envelope(&p, Track::Left, 0.45).unwrap();
        for (k, (v, t)) in brute(&p, 0.45).into_iter().enumerate() {
            assert!((e.ye[k] - v).abs() < 1e-12, "k {k}");
            // a unique maximiser must be found exactly (ties are measure-zero here)
            assert!((e.ry[k] - t).abs() < 1e-12, "k {k}");
        }
    }

    #[test]
    fn stiffness_transform() {
        let (kx, ky, kxy) = stiffness_xy(2e5, 5e4, 0.0);
        assert_eq!((kx, ky, kxy), (5e4, 2e5, 0.0));
        let (kx, ky, kxy) = stiffness_xy(2e5, 5e4, FRAC_PI_2);
        assert!((kx - 2e5).abs() < 1e-9 && (ky - 5e4).abs() < 1e-9 && kxy.abs() < 1e-9);
        let (kx, ky, kxy) = stiffness_xy(2e5, 5e4, 0.3);
        // trace and determinant are invariant
        assert!((kx + ky - 2.5e5).abs() < 1e-9);
        assert!((kx * ky - kxy * kxy - 1e10).abs() < 1e-3);
        assert!(kxy < 0.0);
    }

    #[test]
    fn bad_radius() {
        let p = Profile::from_samples(0.0, 0.01, vec![0.0; 5], None).unwrap();
        assert!(envelope(&p, Track::Left, 0.0).is_err());
        // a radius below the spacing: the wheel sees one sample
        let e = envelope(&p, Track::Left, 0.005).unwrap();
        assert!(e.ye.iter().all(|v| (v - 0.005).abs() < 1e-15));
    }
}
