//! The road plan (docs/track.md): the reference line of a road in the world plane as a chain of
//! straights, clothoids and circular arcs, each with its superelevation; the queries at a station s
//! (position, heading, curvature, cross slope), the projection of a world point onto the plan
//! (x, y) → (s, n), a CSV format, the built-in track `c1` (the 2500 m C1 road of "The influence of
//! roughness, evenness and road geometry on wheel-road interaction", its Fig. 10), and
//! [`TrackTerrain`], the ground a spatial vehicle sees on it (plan, superelevation and a road
//! profile under each wheel).
//!
//! (`road::Track` is the Left/Right track of a profile; the types here are [`Plan`] and
//! [`Segment`].)
//!
//! Geometry. Each segment k starts at station s_k with heading ψ_k at (x_k, y_k) and has a
//! curvature linear in the local station t = s − s_k ∈ [0, L_k] (positive = turning left):
//!
//! ```text
//! κ(t) = κ0 + (κ1 − κ0)·t/L            (straight: κ0 = κ1 = 0; arc: κ0 = κ1 = ±1/R;
//!                                       clothoid: κ linear, the Euler spiral)
//! ψ(t) = ψ_k + κ0·t + (κ1 − κ0)·t²/(2L)          (ψ = ∫κ ds)
//! x(t) = x_k + ∫0^t cos ψ(u) du,  y(t) = y_k + ∫0^t sin ψ(u) du
//! ```
//!
//! A straight and an arc have the closed form chord = t·sin(Δψ/2)/(Δψ/2) along ψ_k + Δψ/2
//! (Δψ = κ0·t; exact also for Δψ → 0). A clothoid's Fresnel integrals are evaluated by 5-point
//! Gauss–Legendre quadrature on panels of at most [`PANEL`] m from stored panel start points (ψ is
//! a quadratic in u: the quadrature error on a 1 m panel is below 1e-15 m for any road curvature).
//!
//! Superelevation: the cross slope q(s) = −∂z/∂n [-] (the tangent of the bank angle),
//! **positive when the road falls to the left**, so a bend is banked into its centre when q has
//! the sign of κ (q > 0 in a left bend, q < 0 in a right bend). q is linear in s within each
//! segment from q0 to q1; the plan requires it continuous from segment to segment, so the change of
//! superelevation is ramped through the clothoids (the usual practice of road design: the
//! superelevation runs out along the transition curve), and an arc or straight keeps its value.
//! The banked surface is the plane z = −q(s)·n through the reference line.
//!
//! Beyond its ends the plan continues as straight lines along its end tangents (κ = 0, the end
//! cross slopes), so a vehicle that starts just before s = 0 or runs past the end still has a road.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::nonminimal_bool)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::source::BuiltRoad;
use super::terrain::{GroundPoint, Terrain};
use super::{RoadError, Track};

/// Longest clothoid quadrature panel [m].
pub const PANEL: f64 = 1.0;
/// Spacing of the coarse nodes of the global projection search [m].
const COARSE: f64 = 2.0;
/// A local search from the hint is taken when it lands within this distance [m] of the hint and of
/// the reference line; otherwise the global search runs.
pub const LOCAL_REACH: f64 = 20.0;
/// Relative tolerance of curvature and cross-slope continuity between segments.
const JOIN_TOL: f64 = 1e-6;

/// 5-point Gauss–Legendre nodes on [−1, 1] and weights.
const GL_X: [f64; 5] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683, 0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
const GL_W: [f64; 5] = [
    0.236_926_885_056_189_1,
    0.478_628_670_499_366_5,
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
];

/// The kind of a plan segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SegmentKind {
    /// κ = 0.
    Straight,
    /// κ linear in s from κ0 to κ1 (transition curve, Euler spiral).
    Clothoid,
    /// κ = ±1/R constant.
    Arc,
}

impl SegmentKind {
    /// The CSV name.
    pub fn name(self) -> &'static str {
        match self {
            SegmentKind::Straight => "straight",
            SegmentKind::Clothoid => "clothoid",
            SegmentKind::Arc => "arc",
        }
    }
}

/// One segment of a plan: its kind, extent, curvature and cross slope at both ends, and its start
/// pose (filled in by [`Plan::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub kind: SegmentKind,
    /// Station at the start [m].
    pub s0: f64,
    /// Length L [m] (> 0).
    pub length: f64,
    /// Curvature at the start κ0 [1/m] (positive = turning left).
    pub k0: f64,
    /// Curvature at the end κ1 [1/m].
    pub k1: f64,
    /// Cross slope at the start q0 [-] (positive = falling to the left).
    pub q0: f64,
    /// Cross slope at the end q1 [-].
    pub q1: f64,
    /// Start position x [m] (world, east).
    pub x0: f64,
    /// Start position y [m] (world, north).
    pub y0: f64,
    /// Start heading ψ [rad] (from the x axis, counter-clockwise).
    pub psi0: f64,
    /// Clothoid only: the position at every [`PANEL`] boundary (index i at t = i·L/n).
    panels: Vec<(f64, f64)>,
}

impl Segment {
    /// A segment with its start pose at the origin (placed by [`Plan::new`]).
    pub fn new(kind: SegmentKind, length: f64, k0: f64, k1: f64, q0: f64, q1: f64) -> Segment {
        Segment { kind, s0: 0.0, length, k0, k1, q0, q1, x0: 0.0, y0: 0.0, psi0: 0.0, panels: Vec::new() }
    }

    /// A straight of length `l` [m] with constant cross slope `q` [-].
    pub fn straight(l: f64, q: f64) -> Segment {
        Segment::new(SegmentKind::Straight, l, 0.0, 0.0, q, q)
    }

    /// An arc of length `l` [m], curvature `k` = ±1/R [1/m], cross slope `q` [-].
    pub fn arc(l: f64, k: f64, q: f64) -> Segment {
        Segment::new(SegmentKind::Arc, l, k, k, q, q)
    }

    /// A clothoid of length `l` [m] from curvature `k0` to `k1` [1/m], cross slope ramped `q0` → `q1`.
    pub fn clothoid(l: f64, k0: f64, k1: f64, q0: f64, q1: f64) -> Segment {
        Segment::new(SegmentKind::Clothoid, l, k0, k1, q0, q1)
    }

    /// Station at the end [m].
    pub fn s1(&self) -> f64 {
        self.s0 + self.length
    }

    fn kappa(&self, t: f64) -> f64 {
        self.k0 + (self.k1 - self.k0) * t / self.length
    }

    fn psi(&self, t: f64) -> f64 {
        self.psi0 + self.k0 * t + (self.k1 - self.k0) * t * t / (2.0 * self.length)
    }

    fn q(&self, t: f64) -> f64 {
        self.q0 + (self.q1 - self.q0) * t / self.length
    }

    /// dq/ds [1/m].
    fn dq(&self) -> f64 {
        (self.q1 - self.q0) / self.length
    }

    /// ∫_a^b (cos ψ, sin ψ) du by 5-point Gauss–Legendre.
    fn gl(&self, a: f64, b: f64) -> (f64, f64) {
        let (h, m) = (0.5 * (b - a), 0.5 * (a + b));
        let (mut cx, mut cy) = (0.0, 0.0);
        for (xi, w) in GL_X.iter().zip(GL_W) {
            let (s, c) = self.psi(m + h * xi).sin_cos();
            cx += w * c;
            cy += w * s;
        }
        (h * cx, h * cy)
    }

    fn panel_len(&self) -> f64 {
        self.length / self.panels.len().saturating_sub(1).max(1) as f64
    }

    /// Fills the clothoid panel table from the start pose.
    fn build_panels(&mut self) {
        if self.kind != SegmentKind::Clothoid {
            self.panels.clear();
            return;
        }
        let n = (self.length / PANEL).ceil().max(1.0) as usize;
        let h = self.length / n as f64;
        let mut p = Vec::with_capacity(n + 1);
        let (mut x, mut y) = (self.x0, self.y0);
        p.push((x, y));
        for i in 0..n {
            let (dx, dy) = self.gl(i as f64 * h, (i + 1) as f64 * h);
            x += dx;
            y += dy;
            p.push((x, y));
        }
        self.panels = p;
    }

    /// Position at local station t (any t for a straight or an arc; t ∈ [0, L] for a clothoid).
    fn xy(&self, t: f64) -> (f64, f64) {
        if self.kind == SegmentKind::Clothoid && !self.panels.is_empty() {
            let h = self.panel_len();
            let i = ((t / h).floor().max(0.0) as usize).min(self.panels.len() - 2);
            let (px, py) = self.panels[i];
            let (dx, dy) = self.gl(i as f64 * h, t);
            return (px + dx, py + dy);
        }
        let dpsi = self.k0 * t;
        let half = 0.5 * dpsi;
        let chord = if half.abs() < 1e-8 { t * (1.0 - half * half / 6.0) } else { t * half.sin() / half };
        let (s, c) = (self.psi0 + half).sin_cos();
        (self.x0 + chord * c, self.y0 + chord * s)
    }
}

/// The plan at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Station s [m].
    pub s: f64,
    /// Position x [m].
    pub x: f64,
    /// Position y [m].
    pub y: f64,
    /// Heading ψ [rad].
    pub psi: f64,
    /// Curvature κ [1/m] (positive = turning left).
    pub kappa: f64,
    /// Cross slope q [-] (positive = falling to the left).
    pub q: f64,
    /// dq/ds [1/m].
    pub dq_ds: f64,
}

impl Station {
    /// Bank angle φ = atan q [rad] (positive = falling to the left).
    pub fn bank(&self) -> f64 {
        self.q.atan()
    }

    /// The world point at lateral offset n [m] (positive to the left) from this station.
    pub fn offset(&self, n: f64) -> (f64, f64) {
        let (s, c) = self.psi.sin_cos();
        (self.x - n * s, self.y + n * c)
    }
}

/// A road plan: the reference line as segments, with the lane on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Name (`c1`, or the file name).
    pub name: String,
    /// The segments, contiguous in s from 0.
    pub segments: Vec<Segment>,
    /// Width of the driving lane [m].
    pub lane_width: f64,
    /// Offset of the driving lane's centre from the reference line [m] (positive to the left).
    pub lane_offset: f64,
    /// Speed limit [m/s].
    pub speed_limit: f64,
    /// Coarse nodes (s, x, y) every ~[`COARSE`] m for the global projection search.
    coarse: Vec<(f64, f64, f64)>,
}

fn invalid(msg: String) -> RoadError {
    RoadError::Invalid(msg)
}

impl Plan {
    /// A plan from its segments, placed end to end from (x0, y0) with heading psi0 [rad]. Checks that
    /// lengths are > 0, a clothoid's end curvatures meet its neighbours', the cross slope is
    /// continuous and lane width and speed limit are positive. Errors name the segment (1-based).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: &str,
        mut segments: Vec<Segment>,
        start: (f64, f64, f64),
        lane_width: f64,
        lane_offset: f64,
        speed_limit: f64,
    ) -> Result<Plan, RoadError> {
        if segments.is_empty() {
            return Err(invalid(format!("plan {name}: it has no segments")));
        }
        if !(lane_width > 0.0 && lane_width.is_finite()) {
            return Err(invalid(format!("plan {name}: lane width = {lane_width} m must be > 0")));
        }
        if !lane_offset.is_finite() {
            return Err(invalid(format!("plan {name}: lane offset = {lane_offset} m must be finite")));
        }
        if !(speed_limit > 0.0 && speed_limit.is_finite()) {
            return Err(invalid(format!("plan {name}: speed limit = {} km/h must be > 0", speed_limit * 3.6)));
        }
        if let Some(e) = check_segments(&segments) {
            return Err(invalid(format!("plan {name}: segment {}: {}", e.0 + 1, e.1)));
        }
        let (mut x, mut y, mut psi) = start;
        let mut s = 0.0;
        for seg in segments.iter_mut() {
            seg.s0 = s;
            seg.x0 = x;
            seg.y0 = y;
            seg.psi0 = psi;
            seg.build_panels();
            let l = seg.length;
            (x, y) = seg.xy(l);
            psi = seg.psi(l);
            s += l;
        }
        let mut plan =
            Plan { name: name.to_string(), segments, lane_width, lane_offset, speed_limit, coarse: Vec::new() };
        let len = plan.length();
        let n = (len / COARSE).ceil().max(1.0) as usize;
        plan.coarse = (0..=n)
            .map(|i| {
                let s = len * i as f64 / n as f64;
                let p = plan.at(s);
                (s, p.x, p.y)
            })
            .collect();
        Ok(plan)
    }

    /// Total length [m].
    pub fn length(&self) -> f64 {
        self.segments.last().map_or(0.0, |g| g.s1())
    }

    /// Index of the segment containing s (the first for s < 0, the last for s > length).
    pub fn segment_index(&self, s: f64) -> usize {
        let n = self.segments.len();
        // partition_point: the first segment whose end is beyond s.
        self.segments.partition_point(|g| g.s1() <= s).min(n - 1)
    }

    /// The plan at station s [m] (straight extensions beyond the ends).
    pub fn at(&self, s: f64) -> Station {
        let first = &self.segments[0];
        if s < 0.0 {
            let (sn, c) = first.psi0.sin_cos();
            return Station {
                s,
                x: first.x0 + s * c,
                y: first.y0 + s * sn,
                psi: first.psi0,
                kappa: 0.0,
                q: first.q0,
                dq_ds: 0.0,
            };
        }
        let last = &self.segments[self.segments.len() - 1];
        if s > last.s1() {
            let l = last.length;
            let (x1, y1) = last.xy(l);
            let psi = last.psi(l);
            let d = s - last.s1();
            let (sn, c) = psi.sin_cos();
            return Station { s, x: x1 + d * c, y: y1 + d * sn, psi, kappa: 0.0, q: last.q1, dq_ds: 0.0 };
        }
        let g = &self.segments[self.segment_index(s)];
        let t = (s - g.s0).clamp(0.0, g.length);
        let (x, y) = g.xy(t);
        Station { s, x, y, psi: g.psi(t), kappa: g.kappa(t), q: g.q(t), dq_ds: g.dq() }
    }

    /// The station s and lateral offset n [m] (positive to the left) of the world point (x, y): the
    /// foot of the perpendicular onto the reference line. Newton's method on f(s) = (P − r(s))·t(s)
    /// (f' = −(1 − κn)) from `s_hint`; when it does not converge within a few metres of the hint
    /// or [`LOCAL_REACH`] of the reference line (a bad hint, the point beyond the centre of
    /// curvature), the nearest of the plan's nodes every 2 m starts it again, and the answer nearer
    /// to the reference line is taken.
    pub fn project(&self, x: f64, y: f64, s_hint: f64) -> (f64, f64) {
        let hint = if s_hint.is_finite() { s_hint } else { 0.0 };
        let local = self.newton(x, y, hint);
        if let Some((s, n)) = local {
            if (s - hint).abs() < LOCAL_REACH && n.abs() < LOCAL_REACH {
                return (s, n);
            }
        }
        // Robust fallback: the nearest coarse node, then Newton from there.
        let mut best = (f64::INFINITY, 0.0);
        for &(s, px, py) in &self.coarse {
            let d = (px - x).powi(2) + (py - y).powi(2);
            if d < best.0 {
                best = (d, s);
            }
        }
        let global = self.newton(x, y, best.1).unwrap_or_else(|| (best.1, signed_offset(&self.at(best.1), x, y)));
        match local {
            Some(l) if l.1.abs() < global.1.abs() => l,
            _ => global,
        }
    }

    fn newton(&self, x: f64, y: f64, s_start: f64) -> Option<(f64, f64)> {
        let mut s = s_start;
        for _ in 0..30 {
            let p = self.at(s);
            let (sn, c) = p.psi.sin_cos();
            let (dx, dy) = (x - p.x, y - p.y);
            let f = dx * c + dy * sn;
            let n = -dx * sn + dy * c;
            let den = 1.0 - p.kappa * n;
            if !(den > 0.05) {
                return None;
            }
            // Limit each step: Newton on a curved line must not jump over a bend.
            let ds = (f / den).clamp(-25.0, 25.0);
            s += ds;
            if ds.abs() < 1e-10 * (1.0 + s.abs()) {
                let p = self.at(s);
                return Some((s, signed_offset(&p, x, y)));
            }
        }
        None
    }

    /// The curvature κ(s) [1/m] at `n` stations spread evenly over [0, length] (plots, speed plans).
    pub fn sample(&self, ds: f64) -> Vec<Station> {
        let len = self.length();
        let n = (len / ds).ceil().max(1.0) as usize;
        (0..=n).map(|i| self.at(len * i as f64 / n as f64)).collect()
    }

    /// The bends: maximal runs of non-straight segments turning the same way, with their smallest
    /// radius and largest cross slope.
    pub fn bends(&self) -> Vec<Bend> {
        let mut out: Vec<Bend> = Vec::new();
        let mut open = false;
        for g in &self.segments {
            let sum = g.k0 + g.k1;
            if g.kind == SegmentKind::Straight || sum == 0.0 {
                open = false;
                continue;
            }
            let left = sum > 0.0;
            match out.last_mut() {
                Some(b) if open && b.left == left => b.s1 = g.s1(),
                _ => out.push(Bend { s0: g.s0, s1: g.s1(), min_radius: f64::INFINITY, left, q: 0.0 }),
            }
            open = true;
            let b = out.last_mut().expect("a bend was pushed");
            b.min_radius = b.min_radius.min(1.0 / g.k0.abs().max(g.k1.abs()));
            for q in [g.q0, g.q1] {
                if q.abs() > b.q.abs() {
                    b.q = q;
                }
            }
        }
        out
    }

    /// The smallest radius of the plan [m] (∞ for a plan of straights).
    pub fn min_radius(&self) -> f64 {
        self.segments.iter().map(|g| g.k0.abs().max(g.k1.abs())).fold(0.0, f64::max).recip()
    }

    /// The plan as CSV text in the format [`parse_plan`] reads (round trip up to the text form of
    /// the numbers).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("# wheelroad road plan (docs/track.md)\n");
        s.push_str(&format!("lane_width_m,{}\n", self.lane_width));
        s.push_str(&format!("lane_offset_m,{}\n", self.lane_offset));
        s.push_str(&format!("speed_limit_kmh,{}\n", self.speed_limit * 3.6));
        let g0 = &self.segments[0];
        s.push_str(&format!("start_x_m,{}\nstart_y_m,{}\nstart_heading_deg,{}\n", g0.x0, g0.y0, g0.psi0.to_degrees()));
        s.push_str(HEADER);
        s.push('\n');
        for g in &self.segments {
            let r = |k: f64| if k == 0.0 { String::new() } else { format!("{}", 1.0 / k.abs()) };
            let turn = match (g.k0 + g.k1).partial_cmp(&0.0) {
                Some(std::cmp::Ordering::Greater) => "left",
                Some(std::cmp::Ordering::Less) => "right",
                _ => "",
            };
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                g.s0,
                g.kind.name(),
                g.length,
                turn,
                r(g.k0),
                r(g.k1),
                g.q0 * 100.0,
                g.q1 * 100.0
            ));
        }
        s
    }
}

fn signed_offset(p: &Station, x: f64, y: f64) -> f64 {
    let (sn, c) = p.psi.sin_cos();
    -(x - p.x) * sn + (y - p.y) * c
}

/// One bend of a plan (for summaries).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bend {
    /// Station where its first transition starts [m].
    pub s0: f64,
    /// Station where its last transition ends [m].
    pub s1: f64,
    /// Smallest radius [m].
    pub min_radius: f64,
    /// Turning left (κ > 0).
    pub left: bool,
    /// Largest cross slope [-] (signed: positive falls to the left).
    pub q: f64,
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= JOIN_TOL * (1.0 + a.abs().max(b.abs()))
        && (a - b).abs() <= 1e-9_f64.max(JOIN_TOL * a.abs().max(b.abs()))
}

/// The first inconsistency of a segment chain: (0-based index, message).
fn check_segments(segs: &[Segment]) -> Option<(usize, String)> {
    for (i, g) in segs.iter().enumerate() {
        if !(g.length > 0.0 && g.length.is_finite()) {
            return Some((i, format!("length = {} m must be > 0", g.length)));
        }
        if ![g.k0, g.k1, g.q0, g.q1].iter().all(|v| v.is_finite()) {
            return Some((i, "curvature and cross slope must be finite".into()));
        }
        match g.kind {
            SegmentKind::Straight if g.k0 != 0.0 || g.k1 != 0.0 => {
                return Some((i, "a straight has no radius".into()));
            }
            SegmentKind::Arc if g.k0 == 0.0 || g.k0 != g.k1 => {
                return Some((i, "an arc needs one finite radius (the same at both ends)".into()));
            }
            SegmentKind::Clothoid => {
                if g.k0 == g.k1 {
                    return Some((
                        i,
                        "a clothoid's end curvatures must differ (equal ones make an arc or a straight)".into(),
                    ));
                }
                if g.k0 * g.k1 < 0.0 {
                    return Some((
                        i,
                        "a clothoid may not change turning direction; split it at zero curvature (two clothoids)"
                            .into(),
                    ));
                }
                let fmt_r = |k: f64| {
                    if k == 0.0 {
                        "∞ (straight)".to_string()
                    } else {
                        format!("{} m {}", 1.0 / k.abs(), if k > 0.0 { "left" } else { "right" })
                    }
                };
                if i > 0 && !close(segs[i - 1].k1, g.k0) {
                    return Some((
                        i,
                        format!(
                            "the clothoid starts with radius {} but the {} before it ends with radius {}",
                            fmt_r(g.k0),
                            segs[i - 1].kind.name(),
                            fmt_r(segs[i - 1].k1)
                        ),
                    ));
                }
                if let Some(next) = segs.get(i + 1) {
                    if !close(g.k1, next.k0) {
                        return Some((
                            i,
                            format!(
                                "the clothoid ends with radius {} but the {} after it starts with radius {}",
                                fmt_r(g.k1),
                                next.kind.name(),
                                fmt_r(next.k0)
                            ),
                        ));
                    }
                }
            }
            _ => {}
        }
        if i > 0 && !close(segs[i - 1].q1, g.q0) {
            return Some((
                i,
                format!(
                    "cross slope jumps from {} % to {} %: ramp it through a clothoid (the start value must equal the previous segment's end value)",
                    segs[i - 1].q1 * 100.0,
                    g.q0 * 100.0
                ),
            ));
        }
    }
    None
}

/// The header of the segment table of a plan CSV.
pub const HEADER: &str =
    "s_start_m,type,length_m,turn,radius_start_m,radius_end_m,cross_slope_start_pct,cross_slope_end_pct";

/// Reads a plan from CSV text (format in docs/track.md). `file` names the source in errors (with a
/// trailing ": ", or empty). Errors carry the 1-based line number.
pub fn parse_plan(text: &str, name: &str, file: &str) -> Result<Plan, RoadError> {
    let perr = |line: usize, msg: String| RoadError::Parse { file: file.to_string(), line, msg };
    let mut lane_width = 3.75;
    let mut lane_offset = 0.0;
    let mut speed_limit_kmh = 100.0;
    let mut start = (0.0, 0.0, 0.0);
    let mut in_table = false;
    let mut segs: Vec<Segment> = Vec::new();
    let mut lines: Vec<usize> = Vec::new();
    let mut expect_s = 0.0;
    for (i, raw) in text.lines().enumerate() {
        let ln = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let num = |k: usize, what: &str, unit: &str| -> Result<f64, RoadError> {
            let t = f.get(k).copied().unwrap_or("");
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| perr(ln, format!("{what} = \"{t}\" is not a number{unit}")))
        };
        if !in_table {
            if f[0] == "s_start_m" {
                let want: Vec<&str> = HEADER.split(',').collect();
                if f != want {
                    return Err(perr(ln, format!("the segment table's header must be {HEADER}")));
                }
                in_table = true;
                continue;
            }
            if f.len() != 2 {
                return Err(perr(
                    ln,
                    format!(
                        "expected a setting \"key,value\" or the segment table's header {HEADER}, found {} fields",
                        f.len()
                    ),
                ));
            }
            match f[0] {
                "lane_width_m" => lane_width = num(1, "lane_width_m", " [m]")?,
                "lane_offset_m" => lane_offset = num(1, "lane_offset_m", " [m]")?,
                "speed_limit_kmh" => speed_limit_kmh = num(1, "speed_limit_kmh", " [km/h]")?,
                "start_x_m" => start.0 = num(1, "start_x_m", " [m]")?,
                "start_y_m" => start.1 = num(1, "start_y_m", " [m]")?,
                "start_heading_deg" => start.2 = num(1, "start_heading_deg", " [deg]")?.to_radians(),
                k => {
                    return Err(perr(
                        ln,
                        format!(
                            "unknown setting \"{k}\" (known: lane_width_m, lane_offset_m, speed_limit_kmh, start_x_m, start_y_m, start_heading_deg)"
                        ),
                    ))
                }
            }
            if lane_width <= 0.0 {
                return Err(perr(ln, format!("lane_width_m = {lane_width} m must be > 0")));
            }
            if speed_limit_kmh <= 0.0 {
                return Err(perr(ln, format!("speed_limit_kmh = {speed_limit_kmh} km/h must be > 0")));
            }
            continue;
        }
        if f.len() != 8 {
            return Err(perr(ln, format!("a segment row has 8 fields ({HEADER}), found {}", f.len())));
        }
        let s0 = num(0, "s_start_m", " [m]")?;
        if (s0 - expect_s).abs() > 1e-6 * (1.0 + expect_s.abs()) {
            return Err(perr(
                ln,
                if s0 > expect_s {
                    format!("gap in s: the segment starts at s = {s0} m but the previous one ends at s = {expect_s} m")
                } else {
                    format!(
                        "overlap in s: the segment starts at s = {s0} m but the previous one ends at s = {expect_s} m"
                    )
                },
            ));
        }
        let length = num(2, "length_m", " [m]")?;
        if !(length > 0.0) {
            return Err(perr(ln, format!("length_m = {length} m must be > 0")));
        }
        let radius = |k: usize, what: &str| -> Result<Option<f64>, RoadError> {
            let t = f[k];
            if t.is_empty() || t.eq_ignore_ascii_case("inf") {
                return Ok(None);
            }
            let r = num(k, what, " [m]")?;
            if !(r > 0.0) {
                return Err(perr(
                    ln,
                    format!(
                        "{what} = {r} m: a radius must be > 0 (the side is the turn column; empty or inf = straight)"
                    ),
                ));
            }
            Ok(Some(r))
        };
        let r0 = radius(4, "radius_start_m")?;
        let r1 = radius(5, "radius_end_m")?;
        let sign = match f[3] {
            "left" | "l" | "L" => 1.0,
            "right" | "r" | "R" => -1.0,
            "" | "-" => 0.0,
            t => return Err(perr(ln, format!("turn = \"{t}\" is not left, right or empty"))),
        };
        let k = |r: Option<f64>| r.map_or(0.0, |r| sign / r);
        let q0 = num(6, "cross_slope_start_pct", " [%]")? / 100.0;
        let q1 = num(7, "cross_slope_end_pct", " [%]")? / 100.0;
        let seg = match f[1] {
            "straight" => {
                if r0.is_some() || r1.is_some() {
                    return Err(perr(
                        ln,
                        "a straight has no radius: leave radius_start_m and radius_end_m empty".into(),
                    ));
                }
                Segment::new(SegmentKind::Straight, length, 0.0, 0.0, q0, q1)
            }
            "arc" => {
                let r = r0.ok_or_else(|| perr(ln, "an arc needs radius_start_m [m]".into()))?;
                if let Some(r1) = r1 {
                    if (r1 - r).abs() > 1e-9 * r {
                        return Err(perr(ln, format!("an arc has one radius: radius_start_m = {r} m, radius_end_m = {r1} m (a changing radius is a clothoid)")));
                    }
                }
                if sign == 0.0 {
                    return Err(perr(ln, "an arc needs turn = left or right".into()));
                }
                Segment::new(SegmentKind::Arc, length, sign / r, sign / r, q0, q1)
            }
            "clothoid" => {
                if r0.is_none() && r1.is_none() {
                    return Err(perr(
                        ln,
                        "a clothoid needs at least one finite radius (radius_start_m or radius_end_m)".into(),
                    ));
                }
                if sign == 0.0 {
                    return Err(perr(ln, "a clothoid needs turn = left or right".into()));
                }
                if r0 == r1 {
                    return Err(perr(ln, "a clothoid's radii must differ (equal radii make an arc)".into()));
                }
                Segment::new(SegmentKind::Clothoid, length, k(r0), k(r1), q0, q1)
            }
            t => return Err(perr(ln, format!("unknown segment type \"{t}\" (known: straight, clothoid, arc)"))),
        };
        expect_s = s0 + length;
        segs.push(seg);
        lines.push(ln);
    }
    if !in_table {
        return Err(perr(text.lines().count().max(1), format!("no segment table: the header {HEADER} is missing")));
    }
    if segs.is_empty() {
        return Err(perr(text.lines().count().max(1), "the segment table has no rows".into()));
    }
    if let Some((i, msg)) = check_segments(&segs) {
        return Err(perr(lines[i], msg));
    }
    Plan::new(name, segs, start, lane_width, lane_offset, speed_limit_kmh / 3.6)
}

/// The built-in track `c1` (docs/track.md#the-built-in-track-c1): 2500 m of a C1 road, one lane
/// 3.75 m wide, speed limit 100 km/h.
pub fn c1() -> Plan {
    const Q_STRAIGHT: f64 = -0.025; // 2.5 % crossfall to the right edge on the straights
    let segs = vec![
        // 0–420: straight for the start and the acceleration to the limit.
        Segment::straight(420.0, Q_STRAIGHT),
        // 420–700: a large-radius left bend, R 250 m, 6 %.
        Segment::clothoid(60.0, 0.0, 1.0 / 250.0, Q_STRAIGHT, 0.06),
        Segment::arc(160.0, 1.0 / 250.0, 0.06),
        Segment::clothoid(60.0, 1.0 / 250.0, 0.0, 0.06, Q_STRAIGHT),
        // 700–1020: a large-radius right bend, R 400 m, 5 % (an S with the first, no straight between).
        Segment::clothoid(60.0, 0.0, -1.0 / 400.0, Q_STRAIGHT, -0.05),
        Segment::arc(200.0, -1.0 / 400.0, -0.05),
        Segment::clothoid(60.0, -1.0 / 400.0, 0.0, -0.05, Q_STRAIGHT),
        // 1020–1420: straight of 400 m (speed changes, overtaking).
        Segment::straight(400.0, Q_STRAIGHT),
        // 1420–1580: the first short-radius bend, left R 50 m, 7 %, centred at 1500 m.
        Segment::clothoid(40.0, 0.0, 1.0 / 50.0, Q_STRAIGHT, 0.07),
        Segment::arc(80.0, 1.0 / 50.0, 0.07),
        Segment::clothoid(40.0, 1.0 / 50.0, 0.0, 0.07, Q_STRAIGHT),
        // 1580–2080: straight of 500 m.
        Segment::straight(500.0, Q_STRAIGHT),
        // 2080–2280: the second short-radius bend, right R 60 m, 7 %, centred at 2180 m.
        Segment::clothoid(40.0, 0.0, -1.0 / 60.0, Q_STRAIGHT, -0.07),
        Segment::arc(120.0, -1.0 / 60.0, -0.07),
        Segment::clothoid(40.0, -1.0 / 60.0, 0.0, -0.07, Q_STRAIGHT),
        // 2280–2500: final straight (re-start after the bend).
        Segment::straight(220.0, Q_STRAIGHT),
    ];
    // The segment list is consistent by construction (a unit test checks it).
    match Plan::new("c1", segs, (0.0, 0.0, 0.0), 3.75, 0.0, 100.0 / 3.6) {
        Ok(p) => p,
        Err(e) => unreachable!("the built-in track c1 is inconsistent: {e}"),
    }
}

/// The plan of `spec`: `c1` (the built-in track) or a CSV file, a relative path taken against
/// `resource_dir` (an FMU's resources folder) when given, else against the working directory.
pub fn load_plan(spec: &str, resource_dir: Option<&Path>) -> Result<Plan, RoadError> {
    let spec = spec.trim();
    if spec.eq_ignore_ascii_case("c1") {
        return Ok(c1());
    }
    if spec.is_empty() {
        return Err(invalid("road.track = \"\": give c1 or a plan CSV file".into()));
    }
    let p = Path::new(spec);
    let path: PathBuf = match (p.is_absolute(), resource_dir) {
        (false, Some(d)) => d.join(p),
        _ => p.to_path_buf(),
    };
    let text = std::fs::read_to_string(&path).map_err(|source| {
        if source.kind() == std::io::ErrorKind::NotFound {
            invalid(format!(
                "track \"{spec}\" is neither the built-in c1 nor a readable file ({} not found)",
                path.display()
            ))
        } else {
            RoadError::Io { path: path.display().to_string(), error: source }
        }
    })?;
    let name = p.file_stem().and_then(|s| s.to_str()).unwrap_or(spec);
    parse_plan(&text, name, &format!("{}: ", path.display()))
}

/// Default distance of the two wheel tracks of a profile [m] (a car's track width).
pub const DEFAULT_TRACK_WIDTH: f64 = 1.6;

/// The ground on a road plan: superelevation plus a road profile along s.
///
/// ```text
/// z(s, n)  = −q(s)·n + z_p(s, n)
/// z_p(s, n) = z_R(s) + w·(z_L(s) − z_R(s)),  w = clamp((n − n_c + b/2)/b, 0, 1)
/// ```
///
/// with n_c the lane centre offset, b the track width of the profile: the profile's Left track
/// lies at n = n_c + b/2, its Right track at n_c − b/2, linear between and held beyond (a
/// single-track profile is the same at both). Its gradient in the world plane follows from the
/// curvilinear coordinates, P = r(s) + n·N(s), dP = (1 − κn)·T ds + N dn:
///
/// ```text
/// ∇z = (∂z/∂s)/(1 − κn)·T + (∂z/∂n)·N,   ∂z/∂s = −q'(s)·n + ∂z_p/∂s,  ∂z/∂n = −q(s) + ∂z_p/∂n
/// ```
///
/// (T = (cos ψ, sin ψ), N = (−sin ψ, cos ψ)). μ_s is the road's friction scale at s (1 without a
/// road).
#[derive(Debug, Clone)]
pub struct TrackTerrain {
    plan: Arc<Plan>,
    road: Option<Arc<BuiltRoad>>,
    track_width: f64,
}

impl TrackTerrain {
    /// The ground of `plan` with `road` (None: smooth) along s; `track_width` b [m] (> 0) is the
    /// distance of the profile's two tracks.
    pub fn new(plan: Arc<Plan>, road: Option<Arc<BuiltRoad>>, track_width: f64) -> Result<TrackTerrain, RoadError> {
        if !(track_width > 0.0 && track_width.is_finite()) {
            return Err(invalid(format!("track width of the road profile = {track_width} m must be > 0")));
        }
        Ok(TrackTerrain { plan, road, track_width })
    }

    /// The plan.
    pub fn plan(&self) -> &Arc<Plan> {
        &self.plan
    }

    /// The lane centre's offset from the reference line [m].
    pub fn lane_centre(&self) -> f64 {
        self.plan.lane_offset
    }

    /// Half the lane width [m].
    pub fn lane_half_width(&self) -> f64 {
        0.5 * self.plan.lane_width
    }

    /// True when lateral offset `n` [m] is outside the driving lane.
    pub fn outside_lane(&self, n: f64) -> bool {
        (n - self.plan.lane_offset).abs() > 0.5 * self.plan.lane_width
    }

    /// The ground at station s and offset n: (z, ∂z/∂s, ∂z/∂n, μ_s).
    pub fn at_sn(&self, s: f64, n: f64) -> (f64, f64, f64, f64, Station) {
        let p = self.plan.at(s);
        let mut z = -p.q * n;
        let mut zs = -p.dq_ds * n;
        let mut zn = -p.q;
        let mut mu = 1.0;
        if let Some(r) = &self.road {
            let b = self.track_width;
            let u = (n - self.plan.lane_offset + 0.5 * b) / b;
            let w = u.clamp(0.0, 1.0);
            let (zl, sl) = r.z_slope(Track::Left, s);
            let (zr, sr) = r.z_slope(Track::Right, s);
            z += zr + w * (zl - zr);
            zs += sr + w * (sl - sr);
            if u > 0.0 && u < 1.0 {
                zn += (zl - zr) / b;
            }
            mu = r.friction_scale(s);
        }
        (z, zs, zn, mu, p)
    }
}

impl Terrain for TrackTerrain {
    fn at(&self, x: f64, y: f64, s_hint: f64) -> GroundPoint {
        let (s, n) = self.plan.project(x, y, s_hint);
        let (z, zs, zn, mu, p) = self.at_sn(s, n);
        let (sn, c) = p.psi.sin_cos();
        let den = (1.0 - p.kappa * n).max(0.05);
        let a = zs / den;
        GroundPoint { z, dz_dx: a * c - zn * sn, dz_dy: a * sn + zn * c, mu_scale: mu, s, n }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::Profile;

    /// Fine numerical integration of the plan: heading by the trapezoid rule of κ, position by
    /// Simpson's rule of (cos ψ, sin ψ) with ψ from the closed form checked first.
    #[test]
    fn heading_is_the_integral_of_curvature_and_position_of_heading() {
        let p = c1();
        let h = 0.005;
        let n = (p.length() / h).round() as usize;
        let (mut psi, mut x, mut y) = (0.0, 0.0, 0.0);
        let mut max_psi_err: f64 = 0.0;
        let mut max_pos_err: f64 = 0.0;
        for i in 0..n {
            let s = i as f64 * h;
            let (a, m, b) = (p.at(s), p.at(s + 0.5 * h), p.at(s + h));
            // ψ: Simpson of κ (κ is piecewise linear: exact up to rounding inside a segment).
            psi += h / 6.0 * (a.kappa + 4.0 * m.kappa + b.kappa);
            x += h / 6.0 * (a.psi.cos() + 4.0 * m.psi.cos() + b.psi.cos());
            y += h / 6.0 * (a.psi.sin() + 4.0 * m.psi.sin() + b.psi.sin());
            if i % 200 == 199 {
                max_psi_err = max_psi_err.max((psi - b.psi).abs());
                max_pos_err = max_pos_err.max((x - b.x).hypot(y - b.y));
            }
        }
        assert!(max_psi_err < 1e-9, "heading vs ∫κ ds: {max_psi_err} rad");
        assert!(max_pos_err < 1e-6, "position vs ∫(cos ψ, sin ψ) ds: {max_pos_err} m");
    }

    #[test]
    fn curvature_and_cross_slope_are_continuous_through_the_clothoids() {
        let p = c1();
        for w in p.segments.windows(2) {
            let s = w[1].s0;
            let (a, b) = (p.at(s - 1e-9), p.at(s + 1e-9));
            if w[0].kind == SegmentKind::Clothoid || w[1].kind == SegmentKind::Clothoid {
                assert!((a.kappa - b.kappa).abs() < 1e-9, "κ jumps at s = {s}: {} → {}", a.kappa, b.kappa);
            }
            assert!((a.q - b.q).abs() < 1e-9, "q jumps at s = {s}");
            assert!((a.psi - b.psi).abs() < 1e-9 && (a.x - b.x).abs() < 1e-6 && (a.y - b.y).abs() < 1e-6);
        }
        // Inside a clothoid κ is linear: the midpoint is the mean of the ends.
        for g in p.segments.iter().filter(|g| g.kind == SegmentKind::Clothoid) {
            let m = p.at(g.s0 + 0.5 * g.length).kappa;
            assert!((m - 0.5 * (g.k0 + g.k1)).abs() < 1e-12);
        }
    }

    #[test]
    fn projection_round_trips() {
        let p = c1();
        let mut s = 3.0;
        while s < p.length() {
            for &n in &[-4.0, -1.875, 0.0, 0.7, 1.875, 6.0] {
                let st = p.at(s);
                let (x, y) = st.offset(n);
                for hint in [s - 4.0, s, s + 4.0] {
                    let (s2, n2) = p.project(x, y, hint);
                    assert!((s2 - s).abs() < 1e-7 && (n2 - n).abs() < 1e-7, "({s}, {n}) → ({s2}, {n2}) from {hint}");
                }
                // A bad hint: the global search finds the same point.
                let (s3, n3) = p.project(x, y, s + 700.0);
                assert!((s3 - s).abs() < 1e-7 && (n3 - n).abs() < 1e-7, "({s}, {n}) from a far hint → ({s3}, {n3})");
            }
            s += 37.3;
        }
        // Beyond the ends: the straight extensions.
        let st = p.at(-5.0);
        let (x, y) = st.offset(1.0);
        let (s0, n0) = p.project(x, y, 0.0);
        assert!((s0 + 5.0).abs() < 1e-9 && (n0 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn c1_has_the_sources_features() {
        let p = c1();
        assert!((p.length() - 2500.0).abs() < 1e-9);
        assert_eq!(p.lane_width, 3.75);
        assert!((p.speed_limit * 3.6 - 100.0).abs() < 1e-12);
        let straights: Vec<f64> =
            p.segments.iter().filter(|g| g.kind == SegmentKind::Straight).map(|g| g.length).collect();
        assert!(straights.iter().filter(|&&l| (400.0..=500.0).contains(&l)).count() >= 3, "{straights:?}");
        let bends = p.bends();
        assert_eq!(bends.len(), 4, "{bends:?}");
        // Two short-radius bends near 1500 m and 2200 m; the others large-radius.
        let short: Vec<&Bend> = bends.iter().filter(|b| b.min_radius < 100.0).collect();
        assert_eq!(short.len(), 2);
        assert!(short[0].s0 < 1500.0 && short[0].s1 > 1500.0);
        assert!((short[1].s0 - 2200.0).abs() < 150.0);
        assert!(bends.iter().filter(|b| b.min_radius >= 250.0).count() == 2);
        // Every bend banked into its centre; clothoids between all bends and straights.
        for b in &bends {
            assert!(b.q != 0.0 && (b.q > 0.0) == b.left, "{b:?}");
        }
        for w in p.segments.windows(2) {
            assert!(
                w[0].kind == SegmentKind::Clothoid || w[1].kind == SegmentKind::Clothoid,
                "{:?} → {:?}",
                w[0].kind,
                w[1].kind
            );
        }
        // The road does not cross itself: points more than 100 m apart in s are more than 20 m apart.
        let st = p.sample(10.0);
        for a in &st {
            for b in &st {
                if (a.s - b.s).abs() > 100.0 {
                    assert!((a.x - b.x).hypot(a.y - b.y) > 20.0, "s = {} and {} are close", a.s, b.s);
                }
            }
        }
    }

    #[test]
    fn csv_round_trip_and_errors_name_the_line() {
        let p = c1();
        let q = parse_plan(&p.to_csv(), "c1", "").unwrap();
        assert_eq!(q.segments.len(), p.segments.len());
        let (a, b) = (p.at(2345.6), q.at(2345.6));
        assert!((a.x - b.x).abs() < 1e-6 && (a.y - b.y).abs() < 1e-6);
        let head = format!("lane_width_m,3.5\n{HEADER}\n");
        let err = |rows: &str| parse_plan(&format!("{head}{rows}"), "t", "t.csv: ").unwrap_err().to_string();
        let e = err("0,straight,100,,,,0,0\n110,straight,100,,,,0,0\n");
        assert!(e.starts_with("t.csv: line 4: gap in s"), "{e}");
        let e = err("0,straight,100,,,,0,0\n100,arc,50,left,-30,,0,0\n");
        assert!(e.contains("line 4") && e.contains("-30 m") && e.contains("> 0"), "{e}");
        let e = err("0,straight,100,,,,0,0\n100,clothoid,50,left,,100,0,0\n150,arc,50,left,80,,0,0\n");
        assert!(e.contains("line 4") && e.contains("after it starts with radius 80 m left"), "{e}");
        let e = err("0,arc,100,left,100,,0,0\n100,clothoid,50,left,90,,0,0\n");
        assert!(e.contains("line 4") && e.contains("before it ends"), "{e}");
        let e = err("0,straight,100,,,,0,0\n100,spiral,50,left,,100,0,0\n");
        assert!(e.contains("line 4") && e.contains("unknown segment type \"spiral\""), "{e}");
        let e = err("0,straight,100,,,,0,0\n100,straight,50,,,,3,3\n");
        assert!(e.contains("line 4") && e.contains("cross slope jumps"), "{e}");
        let e = parse_plan("bogus,1\n", "t", "").unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("unknown setting"), "{e}");
        let e = parse_plan("lane_width_m,0\n", "t", "").unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("lane_width_m = 0 m"), "{e}");
    }

    #[test]
    fn load_plan_knows_c1_and_names_an_unknown_track() {
        assert_eq!(load_plan("c1", None).unwrap().name, "c1");
        let e = load_plan("nowhere.csv", Some(Path::new("/nonexistent"))).unwrap_err().to_string();
        assert!(e.contains("nowhere.csv") && e.contains("/nonexistent/nowhere.csv"), "{e}");
    }

    #[test]
    fn terrain_applies_the_superelevation_and_the_profile() {
        let plan = Arc::new(c1());
        let t = TrackTerrain::new(plan.clone(), None, 1.6).unwrap();
        // In the R 50 m arc (7 %, left): the left edge is lower, the gradient along N is −q.
        let st = plan.at(1500.0);
        for &n in &[-1.5, 0.0, 1.5] {
            let (x, y) = st.offset(n);
            let g = t.at(x, y, 1500.0);
            assert!((g.z - (-0.07 * n)).abs() < 1e-9, "z at n = {n}: {}", g.z);
            let (sn, c) = st.psi.sin_cos();
            let along_n = -g.dz_dx * sn + g.dz_dy * c;
            assert!((along_n + 0.07).abs() < 1e-9);
            assert!((g.s - 1500.0).abs() < 1e-7 && (g.n - n).abs() < 1e-7);
        }
        // The gradient matches finite differences of z in x and y, also in a clothoid (q ramps).
        let prof = Profile::from_samples(
            0.0,
            0.5,
            (0..6000).map(|k| 0.01 * (k as f64 * 0.37).sin()).collect(),
            Some((0..6000).map(|k| 0.01 * (k as f64 * 0.23).cos()).collect()),
        )
        .unwrap();
        let t = TrackTerrain::new(plan.clone(), Some(Arc::new(BuiltRoad::from_profile(prof.clone()))), 1.6).unwrap();
        let st = plan.at(1441.3);
        let (x, y) = st.offset(0.3);
        let g = t.at(x, y, 1441.0);
        let d = 1e-6;
        let zx = (t.at(x + d, y, 1441.0).z - t.at(x - d, y, 1441.0).z) / (2.0 * d);
        let zy = (t.at(x, y + d, 1441.0).z - t.at(x, y - d, 1441.0).z) / (2.0 * d);
        assert!((zx - g.dz_dx).abs() < 1e-6 && (zy - g.dz_dy).abs() < 1e-6, "{zx} {zy} vs {g:?}");
        // Left track at n_c + b/2, right at n_c − b/2, held beyond.
        let s = 1200.0;
        let st = plan.at(s);
        for (n, want) in [
            (0.8, prof.height(Track::Left, s)),
            (3.0, prof.height(Track::Left, s)),
            (-0.8, prof.height(Track::Right, s)),
        ] {
            let (x, y) = st.offset(n);
            let g = t.at(x, y, s);
            assert!((g.z - (want + 0.025 * n)).abs() < 1e-9, "n = {n}");
        }
        assert!(t.outside_lane(1.9) && !t.outside_lane(-1.8));
        assert!(TrackTerrain::new(plan, None, 0.0).is_err());
    }
}
