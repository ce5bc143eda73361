//! The ground under a vehicle that moves in the plane (docs/roads.md): what a
//! spatial vehicle model (a car with four wheels that steers) asks of the
//! road at a contact point, whatever the road is made of.
//!
//! A profile ([`crate::road::Profile`], [`crate::road::source::BuiltRoad`])
//! gives heights along one longitudinal coordinate; a [`Terrain`] gives the
//! ground at a point (x, y) of the world plane: its height, its gradient (the
//! slope along x and y, which sets the contact normal), the friction scale
//! μ_s and, for a road with a plan, the station s along the road and the
//! lateral offset n from its reference line. Implementations: [`FlatPad`]
//! (a horizontal plane, for handling tests) and [`StraightRoad`] (a road
//! source's two-track profile laid straight along world x) here, and the
//! road plan with a profile under it in `road::track`.
//!
//! World axes: x east, y north, z up (right-handed, ISO 8855 earth-fixed
//! axes with z up). Heights in m, slopes dimensionless.

use std::sync::Arc;

use super::source::BuiltRoad;
use super::Track;

/// The ground at one point of the world plane.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GroundPoint {
    /// Ground height z [m].
    pub z: f64,
    /// Slope ∂z/∂x [-].
    pub dz_dx: f64,
    /// Slope ∂z/∂y [-].
    pub dz_dy: f64,
    /// Friction scale μ_s of the road surface [-] (1 = the tyre file's grip).
    pub mu_scale: f64,
    /// Station along the road's reference line [m] (x on a pad).
    pub s: f64,
    /// Lateral offset from the reference line, positive to the left [m]
    /// (y on a pad).
    pub n: f64,
}

impl GroundPoint {
    /// The upward unit normal of the ground, (−∂z/∂x, −∂z/∂y, 1)/‖·‖.
    pub fn normal(&self) -> [f64; 3] {
        let (a, b) = (-self.dz_dx, -self.dz_dy);
        let l = (a * a + b * b + 1.0).sqrt();
        [a / l, b / l, 1.0 / l]
    }
}

/// The ground of a spatial vehicle.
///
/// `at` must be a pure function of its arguments (an FMU state restored must
/// give the same ground again). `s_hint` is the station the caller found at
/// this contact point on its last call (or any estimate, e.g. 0 at the
/// start): a road plan uses it to find the nearest station by a local search
/// instead of a search over the whole road; an implementation must give the
/// same answer for any hint within a few metres of the true station.
pub trait Terrain: Send + Sync + std::fmt::Debug {
    /// The ground at world point (x, y) [m].
    fn at(&self, x: f64, y: f64, s_hint: f64) -> GroundPoint;
}

/// A horizontal plane at height `z` with a uniform friction scale; s = x,
/// n = y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatPad {
    /// Height of the plane [m].
    pub z: f64,
    /// Friction scale μ_s [-].
    pub mu_scale: f64,
}

impl Default for FlatPad {
    fn default() -> Self {
        FlatPad { z: 0.0, mu_scale: 1.0 }
    }
}

impl Terrain for FlatPad {
    fn at(&self, x: f64, y: f64, _s_hint: f64) -> GroundPoint {
        GroundPoint { z: self.z, dz_dx: 0.0, dz_dy: 0.0, mu_scale: self.mu_scale, s: x, n: y }
    }
}

/// A straight road along world x whose profile is a road source's
/// [`BuiltRoad`]: its Left track lies at y = +w/2, its Right track at
/// y = −w/2 (w = `track_width`, the vehicle's track width, so each wheel of
/// a car driving along x at y = 0 runs on its own track); s = x, n = y.
///
/// Between the tracks the height is interpolated linearly in y and beyond
/// them it is held (the road is flat across outside the wheel tracks):
///
/// ```text
/// λ = clamp((y + w/2)/w, 0, 1),   z = z_R(x) + λ (z_L(x) − z_R(x))
/// ∂z/∂x = z_R'(x) + λ (z_L'(x) − z_R'(x)),   ∂z/∂y = (z_L − z_R)/w for |y| < w/2, else 0
/// ```
///
/// μ_s is the road's friction scale at x ([`BuiltRoad::friction_scale`]).
#[derive(Debug, Clone)]
pub struct StraightRoad {
    /// The profile (both tracks).
    pub road: Arc<BuiltRoad>,
    /// Distance between the two tracks [m] (> 0).
    pub track_width: f64,
}

impl StraightRoad {
    /// A straight road of `road` whose tracks are `track_width` [m] apart (> 0).
    pub fn new(road: Arc<BuiltRoad>, track_width: f64) -> Result<StraightRoad, String> {
        if !(track_width.is_finite() && track_width > 0.0) {
            return Err(format!("track width = {track_width} m must be finite and > 0"));
        }
        Ok(StraightRoad { road, track_width })
    }
}

impl Terrain for StraightRoad {
    fn at(&self, x: f64, y: f64, _s_hint: f64) -> GroundPoint {
        let w = self.track_width;
        let (zl, sl) = self.road.z_slope(Track::Left, x);
        let (zr, sr) = self.road.z_slope(Track::Right, x);
        let u = (y + 0.5 * w) / w;
        let lam = u.clamp(0.0, 1.0);
        let dz_dy = if u > 0.0 && u < 1.0 { (zl - zr) / w } else { 0.0 };
        GroundPoint {
            z: zr + lam * (zl - zr),
            dz_dx: sr + lam * (sl - sr),
            dz_dy,
            mu_scale: self.road.friction_scale(x),
            s: x,
            n: y,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pad_is_flat_everywhere_and_its_normal_is_up() {
        let pad = FlatPad { z: 0.25, mu_scale: 0.8 };
        for &(x, y) in &[(0.0, 0.0), (-3.0, 1e4), (1e6, -2.5)] {
            let g = pad.at(x, y, 0.0);
            assert_eq!((g.z, g.s, g.n, g.mu_scale), (0.25, x, y, 0.8));
            assert_eq!(g.normal(), [0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn normal_of_a_slope_is_perpendicular_to_it() {
        let g = GroundPoint { z: 0.0, dz_dx: 0.1, dz_dy: -0.05, mu_scale: 1.0, s: 0.0, n: 0.0 };
        let nrm = g.normal();
        // Tangents (1, 0, ∂z/∂x) and (0, 1, ∂z/∂y) are orthogonal to the normal.
        assert!((nrm[0] + nrm[2] * g.dz_dx).abs() < 1e-15);
        assert!((nrm[1] + nrm[2] * g.dz_dy).abs() < 1e-15);
        assert!(((nrm[0].powi(2) + nrm[1].powi(2) + nrm[2].powi(2)) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn straight_road_puts_each_track_under_its_wheels_and_interpolates_between() {
        use crate::road::Profile;
        // Left track rises 1 cm per metre, right track is flat at 0.1 m.
        let n = 101;
        let left: Vec<f64> = (0..n).map(|k| 0.01 * k as f64 * 0.1).collect();
        let right = vec![0.1; n];
        let p = Profile::from_samples(0.0, 0.1, left, Some(right)).unwrap();
        let road = StraightRoad::new(Arc::new(BuiltRoad::from_profile(p)), 1.6).unwrap();
        let x = 5.0;
        let l = road.at(x, 0.8, 0.0);
        let r = road.at(x, -0.8, 0.0);
        assert!((l.z - 0.05).abs() < 1e-12 && (r.z - 0.1).abs() < 1e-12, "{l:?} {r:?}");
        let mid = road.at(x, 0.0, 0.0);
        assert!((mid.z - 0.075).abs() < 1e-12);
        assert!((mid.dz_dy - (0.05 - 0.1) / 1.6).abs() < 1e-12);
        assert!((mid.dz_dx - 0.005).abs() < 1e-9, "{}", mid.dz_dx);
        // Held beyond the tracks: the outer height, no cross slope.
        let out = road.at(x, 3.0, 0.0);
        assert_eq!((out.z, out.dz_dy), (l.z, 0.0));
        assert_eq!((out.s, out.n), (x, 3.0));
        assert!(StraightRoad::new(road.road.clone(), 0.0).unwrap_err().contains("track width = 0 m"));
    }
}
