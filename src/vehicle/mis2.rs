//! MIS-2: planar vehicle, circular tyre and torsional drive line at variable
//! speed over a road unevenness (docs/mis2.md; Mišún 1990, "Simulation of the
//! interaction between vehicle wheel and the unevenness of road surface",
//! Vehicle System Dynamics 19:4).
//!
//! One wheel with its share of the vehicle moves forward over a fixed road
//! (Mišún's "real situation", not the paper's moving road; docs/mis2.md).
//!
//! # State (docs/mis2.md, "Degrees of freedom")
//! y = [x, ẋ, y0, ẏ0, yK, ẏK, φK, φ̇K, φM, φ̇M, u]: forward position of the
//! wheel centre and body (they move forward together), body vertical, wheel
//! centre vertical, wheel rotation (positive rolling forward), engine
//! rotation, and the tangential tyre deflection u (a first-order state).
//!
//! # Tyre contact (docs/mis2.md, "Contact"; docs/roads.md, "Circular wheel envelope")
//! S = (x, yK). C = the point of the road profile nearest to S, searched
//! within x ± R starting from the envelope table's contact point (which is the
//! same point for the undeformed wheel). The road is the polyline through
//! the samples of a uniform grid ([`Grid`]); the distance to a polyline is
//! exact, so the radial force below is exactly the gradient of ½ k_R ρ² and
//! the model conserves energy (docs/mis2.md, "Contact", says why the undeformed
//! contact point of the envelope would not: about 1 % of the kinetic energy on a wavy road).
//! - n = (S − C)/|S − C|, t = (n_y, −n_x); ρ = R − |S − C|;
//! - F_R = max(0, k_R ρ − b_R (v_S·n)) for ρ > 0, else 0 (unilateral: lift-off);
//! - v_t = v_S·t − R φ̇K (slip velocity of the rim point at C);
//! - u̇ = v_t in contact; F_T = k_T u + b_T v_t, limited to |F_T| ≤ μ F_R:
//!   when the limit is reached the tyre slides, F_T = ±μ F_R and u stops
//!   growing (u̇ = 0 unless v_t reduces |u|); after every internal step u is
//!   projected onto |k_T u| ≤ μ F_R (u = 0 out of contact): F_T and u are
//!   clamped consistently;
//! - force of the road on the wheel F = F_R n − F_T t; its moment about the
//!   wheel centre is the contact moment M_C = R F_T on φK.
//!
//! The envelope table (docs/roads.md, "Circular wheel envelope"; [`crate::road::envelope`]) gives the
//! excitation functions reported as outputs: y_e, the contact arm
//! R_y = ξ* − x and the contact angle α.
//!
//! # Drive line (docs/mis2.md, "Drive line")
//! Engine inertia J_M, clutch shaft k_S, a massless gearbox of overall ratio
//! i, half-axle k_HP, wheel. Reduced to the wheel axle the shafts are in
//! series: k_D = 1/(1/k_HP + 1/(k_S i²)), b_D = 1/(1/b_HP + 1/(b_S i²))
//! ("damping alike"; a zero damping gives b_D = 0).
//! M_D = k_D (φM/i − φK) + b_D (φ̇M/i − φ̇K) (half-axle torque), M_S = M_D/i
//! (clutch-shaft torque), reported also as M_S/M_ref.
//!
//! The ratio i: gear n of the table `drive.ratios[n]` ([`DEFAULT_RATIOS`]) while the Integer
//! input `drive.gearCommand` = n ∈ 1 … 12, else the `drive.gear` parameter (Mišún's 3rd or 5th
//! gear, or `drive.ratio`). A change of any of them is a shift at the next step
//! ([`Mis2::apply_tunables`]: the twist at the wheel axle is kept, the engine side re-mapped).
//!
//! # Equations of motion (docs/mis2.md, "Equations of motion")
//! ```text
//! (M0 + MK) ẍ = F_x
//! M0 ÿ0 = −M0 g − F_s,           F_s = k0 (y0 − yK − l0) + b0 (ẏ0 − ẏK)
//! MK ÿK = −MK g + F_s + F_y
//! JK φ̈K = M_D + R F_T − M_roll − M_brake
//! J_M φ̈M = M_engine − M_D / i
//! ```
//! M_roll = f_r F_R R·s and M_brake = brake.torque·s with
//! s = tanh(R φ̇K / v_ε): they oppose the wheel's rotation and vanish
//! smoothly at standstill (no chatter, no sign flip; v_ε =
//! `vehicle.standstillSpeed`, a choice of this implementation).
//!
//! # Start (docs/mis2.md, "Start")
//! At x = `vehicle.x0`: vertical static equilibrium on the road (yK solved
//! by bisection so that the vertical tyre force carries (M0 + MK) g with the
//! nearest-point contact; the suspension's free length l0 = M0 g / k0, so
//! that y0 = yK at the start: y0 is the height of the body's reference point,
//! which coincides with the wheel centre in static equilibrium), rolling
//! without slip at v0 (φ̇K = (v0 t_x)/R, φ̇M = i φ̇K), no drive-line twist,
//! u = 0. On a flat road every acceleration is then zero.
//!
//! # Energy (the invariant of docs/mis2.md, "Validation")
//! ```text
//! E = ½(M0+MK)ẋ² + ½M0ẏ0² + ½MKẏK² + ½JKφ̇K² + ½J_Mφ̇M² + g(M0 y0 + MK yK)
//!   + ½k0(y0 − yK − l0)² + ½k_R ρ² (ρ > 0) + ½k_T u² + ½k_D(φM/i − φK)²
//! ```
//! With all damping zero, unlimited friction and no rolling resistance it is
//! constant; the tests show the RK4 error shrinking with the internal step.
//!
//! # Road sources
//! `inputs`: the input `road.z` is the profile height at the wheel's
//! leading edge x + R (output `road.previewX`); the FMU keeps the samples it
//! received (by distance) on its grid (linear between received samples,
//! the first value held behind the start) and builds the envelope from them.
//! `iso8608`, `surface`, `file`: the road of [`crate::road::source`] (every
//! `road.*` parameter), sampled on the grid at initialization (spacing
//! `road.grid.dx`, over `road.grid.length` from 0.5 m + R behind the start;
//! heights beyond are held), with its envelope table. The planar model uses
//! the left track (`Track::Left`).
//! The class and the surface are tunable: a change set while stepping
//! splices the new road into the grid ahead of the wheel, from x_s = x + R +
//! |ẋ|·h + margin on, and rebuilds the envelope over the spliced part only
//! ([`Mis2::apply_road_change`], [`RoadTable::splice`]).
//!
//! Integration: fixed-step classical RK4 ([`crate::solver::rk4_step`],
//! docs/architecture.md, "Numerics") with internal step `solver.step`; n = ⌈h/solver.step⌉
//! equal sub-steps land exactly on the communication point. Inputs are
//! held over a communication step.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::nonminimal_bool)]

use std::sync::Arc;

use crate::model::{
    Context, DefaultExperiment, EnumType, Kind, Model, RealParam, StateReader, StateWriter, StepOutcome, Table,
    Variability,
};
use crate::road::source::{add_parameters, blend_weight, HasRoad, RoadChange, RoadConfig, CHANGE_BLEND, CHANGE_MARGIN};
use crate::road::{envelope, Envelope, Profile, Track};
use crate::solver::{rk4_step, DEFAULT_MAX_SUB_STEPS, MIN_SOLVER_STEP};
use crate::vehicle::tatra815::{G, RK4_ITEM};

/// Integration method (parameter `solver.integrator`): RK4 only.
static INTEGRATOR: EnumType =
    EnumType { name: "Integrator", description: "Fixed-step integration method", items: &[RK4_ITEM] };
use mf_contact::{law_of, mf_defaults, MfForce, MfTyre, MF_PARAMS, NMF};

/// Gear (parameter `drive.gear`): Mišún's 3rd and 5th gear, or any ratio.
pub static GEAR: EnumType = EnumType {
    name: "Gear",
    description: "Overall gear ratio i (gearbox x final drive)",
    items: &[
        ("third", "3rd gear: i = 20.5 (Misun)"),
        ("fifth", "5th gear: i = 5.5 (Misun)"),
        ("ratio", "The ratio given by drive.ratio"),
    ],
};

/// Overall ratios of the gears of [`GEAR`] (third, fifth).
pub const GEAR_RATIOS: [f64; 2] = [20.5, 5.5];

/// Longitudinal tyre law (parameter `tyre.law`).
pub static TYRE_LAW: EnumType = EnumType {
    name: "TyreLaw",
    description: "Longitudinal tyre law",
    items: &[
        ("tangentialSpring", "Tangential spring-damper k_T, b_T with the friction limit mu*F_R (Misun)"),
        (
            "magicFormula",
            "Magic Formula longitudinal force with transient slip (tyre.file, tyre.mf.*; F_z = F_R, the road's mu_s and the friction law set the grip)",
        ),
    ],
};

// ---------------------------------------------------------------------------
// Parameters: one table of Real parameters (index, name, unit, default, rule)
// ---------------------------------------------------------------------------

// Each row is a model::RealParam: its inclusive lower bound is the XML's min, so a parameter
// that must be > 0 has the smallest physically sensible value as its min.
use crate::model::param as pd;
use crate::model::Lower::{self, Min};

/// Largest number of samples of the wheel's road grid (road.grid.length /
/// road.grid.dx): 2e7, about 1.1 GB with its envelope table (7 arrays of f64).
pub const MAX_GRID_SAMPLES: usize = 20_000_000;

type PDef = RealParam;

// Indices of the Real parameters.
const M0: usize = 0;
const MK: usize = 1;
const JK: usize = 2;
const RW: usize = 3;
const K0: usize = 4;
const B0: usize = 5;
const KR: usize = 6;
const BR: usize = 7;
const KT: usize = 8;
const BT: usize = 9;
const MU: usize = 10;
const FR: usize = 11;
const JM: usize = 12;
const KHP: usize = 13;
const BHP: usize = 14;
const KS: usize = 15;
const BS: usize = 16;
const RATIO: usize = 17;
const MREF: usize = 18;
const V0: usize = 19;
const X0: usize = 20;
const VEPS: usize = 21;
const STEP: usize = 22;
const GRID_DX: usize = 23;
const GRID_LEN: usize = 24;
/// `drive.ratios[1]` is `p[RATIOS]`, gear n at `p[RATIOS + n - 1]`.
const RATIOS: usize = 25;
/// Gears of the ratio table `drive.ratios` (the range of `drive.gearCommand` is 0 … NGEARS).
pub const NGEARS: usize = 12;
const NPF: usize = RATIOS + NGEARS;

/// Default overall ratios (gearbox × final drive) of the 12-speed table `drive.ratios`
/// (docs/mis2.md, "Gear table"): a geometric series of step φ = (20.5/5.5)^(1/5) ≈ 1.301 through
/// Mišún's 3rd and 5th gear overall ratios, 20.5 (gear 4 here) and 5.5 (gear 9), exact; the
/// others rounded to 0.01. Spread 45.14/2.50 = 18.1, as a 12-speed heavy-truck gearbox with a
/// final drive: with R = 0.5 m, gear 1 at 2000 rpm gives 8.4 km/h, gear 12 at 1200 rpm 90 km/h.
///
/// ```text
/// i_n = 20.5 · φ^(4 − n),   n = 1 … 12
/// ```
pub const DEFAULT_RATIOS: [f64; NGEARS] = [45.14, 34.7, 26.67, 20.5, 15.76, 12.11, 9.31, 7.16, 5.5, 4.23, 3.25, 2.5];

/// The Real parameters in table order. Defaults: Mišún 1990 (an
/// empty 4x2 heavy truck; docs/mis2.md, "Parameters and defaults"); damping,
/// friction and rolling resistance are not in the paper (stated choices).
const PARAMS: [PDef; NPF] = [
    pd("body.mass", "kg", 5000.0, Min(1.0), "Sprung mass M0"),
    pd("wheel.mass", "kg", 448.0, Min(1.0), "Wheel (unsprung) mass MK"),
    pd("wheel.inertia", "kg.m2", 44.0, Min(0.01), "Wheel moment of inertia JK"),
    PDef { max: Some(5.0), ..pd("wheel.radius", "m", 0.5, Min(0.05), "Wheel radius R") },
    pd("suspension.k", "N/m", 141_500.0, Min(1.0), "Suspension stiffness k0"),
    pd("suspension.c", "N.s/m", 16_000.0, Min(0.0), "Suspension damping b0 (not in Misun 1990; docs/mis2.md)"),
    pd("tyre.radial.k", "N/m", 1_200_000.0, Min(1.0), "Tyre radial stiffness k_R"),
    pd(
        "tyre.radial.c",
        "N.s/m",
        2_300.0,
        Min(0.0),
        "Tyre radial damping b_R (not in Misun 1990; docs/mis2.md)",
    ),
    pd("tyre.tangential.k", "N/m", 180_000.0, Min(1.0), "Tyre tangential stiffness k_T"),
    pd("tyre.tangential.c", "N.s/m", 1_000.0, Min(0.0), "Tyre tangential damping b_T (not in the source)"),
    PDef {
        variability: Variability::Tunable,
        ..pd("tyre.friction", "1", 0.8, Min(0.0), "Friction coefficient mu: |F_T| <= mu*F_R")
    },
    PDef {
        variability: Variability::Tunable,
        ..pd("tyre.rollingResistance", "1", 0.007, Min(0.0), "Rolling resistance coefficient f_r: M_roll = f_r*F_R*R")
    },
    pd("drive.engine.inertia", "kg.m2", 2.87, Min(0.001), "Engine-side inertia J_M"),
    pd("drive.halfAxle.k", "N.m/rad", 32_165.0, Min(1.0), "Half-axle torsional stiffness k_HP (wheel side)"),
    pd(
        "drive.halfAxle.c",
        "N.m.s/rad",
        100.0,
        Min(0.0),
        "Half-axle torsional damping b_HP (not in the source)",
    ),
    pd("drive.clutch.k", "N.m/rad", 1_000_000.0, Min(1.0), "Clutch-shaft torsional stiffness k_S (engine side)"),
    pd(
        "drive.clutch.c",
        "N.m.s/rad",
        10.0,
        Min(0.0),
        "Clutch-shaft torsional damping b_S (not in the source)",
    ),
    PDef {
        variability: Variability::Tunable,
        ..pd("drive.ratio", "1", 20.5, Min(0.1), "Overall gear ratio i used when drive.gear = ratio")
    },
    pd(
        "drive.referenceTorque",
        "N.m",
        1000.0,
        Min(1.0),
        "Engine static torque M_ref, the reference of drive stress",
    ),
    PDef {
        max: Some(100.0),
        display: Some("km/h"),
        ..pd("vehicle.speed0", "m/s", 10.0 / 3.6, Min(0.0), "Initial forward speed v0 (10 km/h)")
    },
    pd("vehicle.x0", "m", 0.0, Lower::Any, "Initial position of the wheel centre"),
    pd(
        "vehicle.standstillSpeed",
        "m/s",
        0.05,
        Min(1e-3),
        "Speed v_eps below which rolling resistance and brake torque fade out: factor tanh(R*omega/v_eps)",
    ),
    PDef { max: Some(0.1), ..pd("solver.step", "s", 1e-4, Min(MIN_SOLVER_STEP), "Internal fixed integration step (RK4); at least 1e-6 s: a finer step resolves nothing more and costs 1e6 RK4 steps per simulated second") },
    PDef {
        max: Some(0.1),
        ..pd("road.grid.dx", "m", 1e-3, Min(crate::road::source::MIN_DX), "Spacing of the wheel's road grid (surface sampling, inputs); at least 0.1 mm, and the grid has at most 2e7 samples")
    },
    PDef {
        max: Some(100_000.0),
        ..pd("road.grid.length", "m", 100.0, Min(1.0), "Length of the surface grid ahead of the start; at least 1 m, and the grid has at most 2e7 samples")
    },
    gear_row("drive.ratios[1]", 1, "Overall ratio i of gear 1 of the table (gearbox x final drive), used while drive.gearCommand = 1"),
    gear_row("drive.ratios[2]", 2, "Overall ratio i of gear 2 of the table (gearbox x final drive), used while drive.gearCommand = 2"),
    gear_row("drive.ratios[3]", 3, "Overall ratio i of gear 3 of the table (gearbox x final drive), used while drive.gearCommand = 3"),
    gear_row("drive.ratios[4]", 4, "Overall ratio i of gear 4 of the table (gearbox x final drive), used while drive.gearCommand = 4"),
    gear_row("drive.ratios[5]", 5, "Overall ratio i of gear 5 of the table (gearbox x final drive), used while drive.gearCommand = 5"),
    gear_row("drive.ratios[6]", 6, "Overall ratio i of gear 6 of the table (gearbox x final drive), used while drive.gearCommand = 6"),
    gear_row("drive.ratios[7]", 7, "Overall ratio i of gear 7 of the table (gearbox x final drive), used while drive.gearCommand = 7"),
    gear_row("drive.ratios[8]", 8, "Overall ratio i of gear 8 of the table (gearbox x final drive), used while drive.gearCommand = 8"),
    gear_row("drive.ratios[9]", 9, "Overall ratio i of gear 9 of the table (gearbox x final drive), used while drive.gearCommand = 9"),
    gear_row("drive.ratios[10]", 10, "Overall ratio i of gear 10 of the table (gearbox x final drive), used while drive.gearCommand = 10"),
    gear_row("drive.ratios[11]", 11, "Overall ratio i of gear 11 of the table (gearbox x final drive), used while drive.gearCommand = 11"),
    gear_row("drive.ratios[12]", 12, "Overall ratio i of gear 12 of the table (gearbox x final drive), used while drive.gearCommand = 12"),
];

/// Row of gear n of the ratio table: tunable, at least 0.1 (as `drive.ratio`).
const fn gear_row(name: &'static str, n: usize, text: &'static str) -> PDef {
    PDef { variability: Variability::Tunable, ..pd(name, "1", DEFAULT_RATIOS[n - 1], Min(0.1), text) }
}

// Indices of the Integer/Enumeration parameters.
const GEAR_I: usize = 0;
const LAW: usize = 1;
const INTEGR: usize = 2;
const MAXSUB: usize = 3;
const NPI: usize = 4;
const PI_DEFAULT: [i32; NPI] = [1, 1, 1, DEFAULT_MAX_SUB_STEPS];

/// Number of states.
const NS: usize = 11;

// The slots (`Mis2::io`, [`Model::slots`]): the inputs an importer sets every step and the
// outputs it reads, which fmi2SetReal and fmi2GetReal move without a call per value.
/// `drive.engine.torque` [N·m].
const IN_ENGINE: usize = 0;
/// `brake.torque` [N·m].
const IN_BRAKE: usize = 1;
/// `road.z` [m].
const IN_ROAD_Z: usize = 2;
/// The first output slot: [`OUTPUTS`] in order, then `tyre.gripInUse`.
const OUT0: usize = 3;
/// The slot of `tyre.gripInUse`.
const OUT_GRIP: usize = OUT0 + OUTPUTS.len();
const NIO: usize = OUT_GRIP + 1;
const X: usize = 0;
const VX: usize = 1;
const Y0: usize = 2;
const VY0: usize = 3;
const YK: usize = 4;
const VYK: usize = 5;
const PK: usize = 6;
const WK: usize = 7;
const PM: usize = 8;
const WM: usize = 9;
const U: usize = 10;

// ---------------------------------------------------------------------------
// The road grid and the nearest-point search
// ---------------------------------------------------------------------------

/// Samples per block of the block maxima that prune the nearest-point search.
const BLOCK: usize = 16;

/// A road profile on a uniform grid x_k = x0 + k·dx, taken as the polyline
/// through its samples, held flat beyond both ends.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The samples (one track, not periodic): x0, dx and the heights `left`.
    pub prof: Profile,
    /// Maximum height of the samples of each block of segments
    /// [bB, (b+1)B] (both ends), B = [`BLOCK`].
    bmax: Vec<f64>,
    /// Maximum of each run of [`BLOCK`] blocks (a second level).
    smax: Vec<f64>,
}

/// The road point nearest to the wheel centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest {
    /// Contact point C.
    pub cx: f64,
    pub cy: f64,
    /// |S − C|.
    pub dist: f64,
}

impl Grid {
    /// A grid from samples (at least one).
    pub fn new(x0: f64, dx: f64, z: Vec<f64>) -> Grid {
        let prof = Profile {
            dx,
            x0,
            left: z,
            right: None,
            periodic: false,
            smooth: false,
            s0: None,
            waviness: None,
            seed: None,
        };
        let mut g = Grid { prof, bmax: Vec::new(), smax: Vec::new() };
        g.rebuild_blocks(0);
        g
    }

    fn blocks(&self) -> usize {
        if self.prof.left.len() < 2 {
            0
        } else {
            (self.prof.left.len() - 2) / BLOCK + 1
        }
    }

    fn rebuild_blocks(&mut self, from: usize) {
        self.bmax.truncate(from);
        let n = self.prof.left.len();
        for b in from..self.blocks() {
            let hi = ((b + 1) * BLOCK).min(n - 1);
            self.bmax.push(self.prof.left[b * BLOCK..=hi].iter().fold(f64::NEG_INFINITY, |a, &v| a.max(v)));
        }
        let s0 = from / BLOCK;
        self.smax.truncate(s0);
        for s in s0..self.bmax.len().div_ceil(BLOCK) {
            let hi = ((s + 1) * BLOCK).min(self.bmax.len());
            self.smax.push(self.bmax[s * BLOCK..hi].iter().fold(f64::NEG_INFINITY, |a, &v| a.max(v)));
        }
    }

    /// Appends a sample at x0 + len·dx.
    pub fn push(&mut self, z: f64) {
        self.prof.left.push(z);
        let n = self.prof.left.len();
        if n >= 2 {
            self.rebuild_blocks(((n - 2) / BLOCK).saturating_sub(1));
        }
    }

    /// Position of the last sample.
    pub fn x_end(&self) -> f64 {
        self.prof.x0 + (self.prof.left.len() - 1) as f64 * self.prof.dx
    }

    /// Height at x: linear between samples, the end values beyond the ends.
    pub fn height(&self, x: f64) -> f64 {
        self.prof.height(Track::Left, x)
    }

    fn segment_index(&self, x: f64) -> usize {
        let n = self.prof.left.len();
        if n < 2 {
            return 0;
        }
        // ⌊t⌋ for t > 0 is the truncation `t as usize` (saturating): no call of floor (a libm
        // call on the baseline x86-64 target), the same index for every t, NaN included.
        let t = (x - self.prof.x0) / self.prof.dx;
        if !(t > 0.0) {
            0
        } else {
            (t as usize).min(n - 2)
        }
    }

    /// The point of the polyline (with its flat continuations) nearest to
    /// S = (sx, sy), searched within sx ± `reach` and starting from the
    /// segment containing `guess_x` (the envelope's contact point).
    ///
    /// Exact: every segment that could hold a nearer point is examined; a
    /// block (or segment) is skipped only when its distance bound
    /// hypot(horizontal gap, max(0, sy − its highest sample)) is not below
    /// the best distance found so far. Ties keep the first point found.
    pub fn nearest(&self, sx: f64, sy: f64, guess_x: f64, reach: f64) -> Nearest {
        let n = self.prof.left.len();
        let (x0, dx) = (self.prof.x0, self.prof.dx);
        let mut best = (f64::INFINITY, sx, sy);
        let consider = |cx: f64, cy: f64, best: &mut (f64, f64, f64)| {
            let d2 = (sx - cx) * (sx - cx) + (sy - cy) * (sy - cy);
            if d2 < best.0 {
                *best = (d2, cx, cy);
            }
        };
        let seg = |i: usize| -> (f64, f64) {
            let (xa, za) = (x0 + i as f64 * dx, self.prof.left[i]);
            let dz = self.prof.left[i + 1] - za;
            let s = (((sx - xa) * dx + (sy - za) * dz) / (dx * dx + dz * dz)).clamp(0.0, 1.0);
            (xa + s * dx, za + s * dz)
        };
        if n >= 2 {
            let g = self.segment_index(guess_x);
            for i in g.saturating_sub(1)..=(g + 1).min(n - 2) {
                let (cx, cy) = seg(i);
                consider(cx, cy, &mut best);
            }
        }
        // The flat continuations beyond the ends.
        consider(sx.min(x0), self.prof.left[0], &mut best);
        consider(sx.max(self.x_end()), self.prof.left[n - 1], &mut best);
        if n >= 2 {
            let d = best.0.sqrt().min(reach);
            let (ilo, ihi) = (self.segment_index(sx - d), self.segment_index(sx + d));
            // Distance bound of the samples [lo, hi] whose highest is zmax.
            let bound = |lo: usize, hi: usize, zmax: f64| {
                let (xa, xb) = (x0 + lo as f64 * dx, x0 + hi.min(n - 1) as f64 * dx);
                let gx = (xa - sx).max(sx - xb).max(0.0);
                let gy = (sy - zmax).max(0.0);
                gx * gx + gy * gy
            };
            let (blo, bhi) = (ilo / BLOCK, ihi / BLOCK);
            let b2 = BLOCK * BLOCK;
            for sb in blo / BLOCK..=bhi / BLOCK {
                if bound(sb * b2, (sb + 1) * b2, self.smax[sb]) >= best.0 {
                    continue;
                }
                for b in (sb * BLOCK).max(blo)..=((sb + 1) * BLOCK - 1).min(bhi) {
                    let (xa, xb) = (x0 + (b * BLOCK) as f64 * dx, x0 + (((b + 1) * BLOCK).min(n - 1)) as f64 * dx);
                    let gx = (xa - sx).max(sx - xb).max(0.0);
                    let gy = (sy - self.bmax[b]).max(0.0);
                    if gx * gx + gy * gy >= best.0 {
                        continue;
                    }
                    for i in (b * BLOCK).max(ilo)..=((b + 1) * BLOCK - 1).min(ihi) {
                        let xa = x0 + i as f64 * dx;
                        let gx = (xa - sx).max(sx - (xa + dx)).max(0.0);
                        let gy = (sy - self.prof.left[i].max(self.prof.left[i + 1])).max(0.0);
                        if gx * gx + gy * gy >= best.0 {
                            continue;
                        }
                        let (cx, cy) = seg(i);
                        consider(cx, cy, &mut best);
                    }
                }
            }
        }
        Nearest { cx: best.1, cy: best.2, dist: best.0.sqrt() }
    }
}

/// The index of the table entry nearest to t = (x − x0)/dx, clamped to 0..=`last`: what
/// `t.round().clamp(0.0, last as f64) as usize` gives (round half away from zero; 0 for a
/// negative t or NaN), without a call of `round` (a libm call on the baseline x86-64 target,
/// made at every right-hand side by [`RoadTable::guess`]). For 0 < t < last ≤ 2⁵³ the
/// truncation k = ⌊t⌋ and t − k are exact, so round(t) = k + (t − k ≥ ½).
#[inline]
fn nearest_index(t: f64, last: usize) -> usize {
    if !(t > 0.0) {
        return 0;
    }
    if t >= last as f64 {
        return last;
    }
    let k = t as usize;
    if t - k as f64 >= 0.5 {
        k + 1
    } else {
        k
    }
}

/// The envelope quantities at one position (docs/roads.md, "Circular wheel envelope").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvelopePoint {
    /// y_e: centre height of the undeformed wheel resting on the profile.
    pub ye: f64,
    /// Contact point ξ* of the undeformed wheel.
    pub contact_x: f64,
    /// Contact arm R_y = ξ* − x.
    pub arm: f64,
    /// Contact angle α = atan2(R_y, R_x).
    pub angle: f64,
}

/// The road as the model sees it: the grid, its envelope table (built once
/// for a road known in advance) and, for source `inputs`, the last sample
/// received.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadTable {
    pub grid: Grid,
    /// The envelope table on the grid (None for source `inputs`: the
    /// envelope is then computed from the samples around the wheel).
    pub env: Option<Envelope>,
    /// Last received (x, z) for source `inputs`.
    pub received: Option<(f64, f64)>,
    /// Source `inputs`: the cap heights sqrt(R² − (oΔx)²), o = −m … m, of
    /// the envelope entries ([`Grid::envelope_entry`]).
    caps: Vec<f64>,
}

impl RoadTable {
    fn from_grid(grid: Grid, radius: f64) -> Result<RoadTable, String> {
        let env = envelope(&grid.prof, Track::Left, radius).map_err(|e| e.to_string())?;
        Ok(RoadTable { grid, env: Some(env), received: None, caps: Vec::new() })
    }

    /// A road known in advance: `z(x)` sampled at x_k = x_start + k·dx over
    /// `length`, with its envelope table for wheel radius `radius`.
    pub fn sampled(z: impl Fn(f64) -> f64, x_start: f64, length: f64, dx: f64, radius: f64) -> Result<Self, String> {
        let n = (length / dx).round() + 1.0;
        if !(n <= MAX_GRID_SAMPLES as f64) {
            return Err(format!(
                "road.grid.length / road.grid.dx = {length} m / {dx} m gives a road grid of {n:e} samples, more than \
                 {MAX_GRID_SAMPLES:e} (the grid and its envelope table take 56 bytes a sample: {:.1} GB): raise \
                 road.grid.dx or shorten road.grid.length",
                56.0 * n / 1e9
            ));
        }
        let n = n as usize;
        let zs: Vec<f64> = (0..n).map(|k| z(x_start + k as f64 * dx)).collect();
        Self::from_grid(Grid::new(x_start, dx, zs), radius)
    }

    /// A road given as a profile (its left track, resampled when its
    /// spacing is not `dx`... it is taken on its own grid).
    pub fn from_profile(p: &Profile, radius: f64) -> Result<Self, String> {
        Self::from_grid(Grid::new(p.x0, p.dx, p.track(Track::Left).to_vec()), radius)
    }

    /// Source `inputs` at the start: the grid from x_start − R − 2dx to
    /// x_start + R, flat at the first received height `z`.
    fn inputs(x_start: f64, radius: f64, dx: f64, z: f64) -> RoadTable {
        let x0 = x_start - radius - 2.0 * dx;
        let n = ((2.0 * radius + 2.0 * dx) / dx).floor() as usize + 1;
        Self::received(Grid::new(x0, dx, vec![z; n]), radius, (x_start + radius, z))
    }

    /// Source `inputs`: the samples received so far, the last at `last`.
    fn received(grid: Grid, radius: f64, last: (f64, f64)) -> RoadTable {
        let dx = grid.prof.dx;
        let r2 = radius * radius;
        let mut m = (radius / dx).floor() as i64;
        while m > 0 && (m as f64 * dx) * (m as f64 * dx) > r2 {
            m -= 1;
        }
        let caps = (-m..=m).map(|o| (r2 - (o as f64 * dx) * (o as f64 * dx)).max(0.0).sqrt()).collect();
        RoadTable { grid, env: None, received: Some(last), caps }
    }

    /// Source `inputs`: a sample z at xp (ignored unless beyond the last one);
    /// grid points up to xp are filled linearly from the previous sample.
    fn ingest(&mut self, xp: f64, z: f64) {
        let Some((xr, zr)) = self.received else { return };
        if !(xp > xr) {
            return;
        }
        loop {
            let xk = self.grid.prof.x0 + self.grid.prof.left.len() as f64 * self.grid.prof.dx;
            if xk > xp {
                break;
            }
            self.grid.push(zr + (xk - xr) / (xp - xr) * (z - zr));
        }
        self.received = Some((xp, z));
    }

    /// A road change ahead of the wheel (docs/mis2.md, "Changing the road while stepping"):
    /// the samples from x_s on become
    ///
    /// ```text
    /// z_k ← z_k + w(u_k)·(z_new(x_k) − z_k),  u_k = (x_k − x_s)/L,  w(u) = (1 − cos πu)/2 (u < 1)
    /// z_k ← z_new(x_k)                                                                 (u ≥ 1)
    /// ```
    ///
    /// with x_s = `xs` rounded up to the grid (sample k_s = ⌈(x_s − x0)/Δx⌉ keeps w = 0, so the
    /// polyline up to x_{k_s} is the old one, bit for bit) and L = `blend`: the samples of
    /// [`crate::road::source::BuiltRoad::spliced`]. Only the spliced part is rebuilt: the
    /// block maxima from k_s's block on, and the envelope entries from k_s − m on (m = ⌊R/Δx⌋,
    /// an entry sees the samples within ±m), computed from the samples from k_s − 2m on and
    /// equal to the entries of a table built over the whole grid. A change beyond the grid's
    /// end changes nothing (the road there is the last sample, held).
    fn splice(&mut self, z_new: impl Fn(f64) -> f64, xs: f64, blend: f64) -> Result<(), String> {
        let (x0, dx) = (self.grid.prof.x0, self.grid.prof.dx);
        let n = self.grid.prof.left.len();
        let ks = ((xs - x0) / dx).ceil().max(0.0);
        if !(ks < n as f64) {
            return Ok(());
        }
        let ks = ks as usize;
        let xs = x0 + ks as f64 * dx;
        for k in ks..n {
            let x = x0 + k as f64 * dx;
            let u = (x - xs) / blend;
            let zn = z_new(x);
            let z = &mut self.grid.prof.left[k];
            *z = if u >= 1.0 { zn } else { *z + blend_weight(u).0 * (zn - *z) };
        }
        self.grid.rebuild_blocks((ks / BLOCK).saturating_sub(1));
        if let Some(env) = &mut self.env {
            let r = env.radius;
            let mut m = (r / dx).floor() as usize;
            while m > 0 && (m as f64 * dx) * (m as f64 * dx) > r * r {
                m -= 1;
            }
            let from = ks.saturating_sub(2 * m);
            let sub = Grid::new(x0 + from as f64 * dx, dx, self.grid.prof.left[from..].to_vec());
            let se = envelope(&sub.prof, Track::Left, r).map_err(|e| e.to_string())?;
            for k in ks.saturating_sub(m)..n {
                let j = k - from;
                let off = (se.ry[j] / dx).round() as i64;
                env.ye[k] = se.ye[j];
                env.contact_x[k] = x0 + (k as i64 + off) as f64 * dx;
                env.contact_y[k] = se.contact_y[j];
                env.ry[k] = se.ry[j];
                env.rx[k] = se.rx[j];
                env.alpha[k] = se.alpha[j];
            }
        }
        Ok(())
    }

    /// Where the contact search starts for a wheel centre at x.
    fn guess(&self, x: f64, fallback: f64) -> f64 {
        match &self.env {
            Some(e) => {
                let k = nearest_index((x - e.x0) / e.dx, e.ye.len() - 1);
                e.contact_x[k]
            }
            None => fallback,
        }
    }

    /// y_e, contact point, arm and angle at x (docs/roads.md, "Circular wheel envelope"): from the table
    /// (y_e interpolated, the contact of the nearest entry), or for source
    /// `inputs` the same entries of the table evaluated where they are needed
    /// ([`Grid::envelope_entry`]: the table grows with every sample).
    pub fn envelope_at(&self, x: f64) -> EnvelopePoint {
        match &self.env {
            Some(e) => {
                let k = nearest_index((x - e.x0) / e.dx, e.ye.len() - 1);
                EnvelopePoint { ye: e.height_at(x), contact_x: e.contact_x[k], arm: e.ry[k], angle: e.alpha[k] }
            }
            None => {
                let g = &self.grid;
                let n = g.prof.left.len();
                let t = (x - g.prof.x0) / g.prof.dx;
                let at = |k: usize| g.envelope_entry(k, &self.caps);
                if !(t > 0.0) {
                    return at(0);
                }
                if t >= (n - 1) as f64 {
                    return at(n - 1);
                }
                let i = t.floor() as usize;
                let f = t - i as f64;
                let (a, b) = (at(i), at(i + 1));
                let near = if t.round() as usize == i { a } else { b };
                EnvelopePoint { ye: a.ye + f * (b.ye - a.ye), ..near }
            }
        }
    }
}

impl Grid {
    /// Entry k of the envelope table of this grid, by the definition of
    /// docs/roads.md, "Circular wheel envelope", over the samples within k ± m (the ends held), ties to
    /// the larger ξ: the same entry as [`crate::road::envelope`]'s table (a
    /// test checks it), in O(m). `caps[o + m]` = sqrt(R² − (oΔx)²).
    ///
    /// Speed: this runs once per communication step for source `inputs` (2m + 1 ≈ 1000
    /// samples at R = 0.5 m, Δx = 1 mm); the samples inside the grid are read as one slice
    /// zipped with `caps` (no clamp, no bounds check per sample), the held ends apart, in the
    /// same order with the same comparisons, so the entry is the same to the bit.
    pub fn envelope_entry(&self, k: usize, caps: &[f64]) -> EnvelopePoint {
        let (z, dx) = (&self.prof.left, self.prof.dx);
        let (n, m) = (z.len() as i64, (caps.len() / 2) as i64);
        let (mut best, mut off) = (f64::NEG_INFINITY, 0i64);
        let ki = k as i64;
        // Offsets o in [-m, m]: k + o < 0 holds z[0], k + o > n − 1 holds z[n − 1], the rest
        // reads z[k + o]: o_lo..=o_hi (empty when the window misses the grid).
        let (o_lo, o_hi) = ((-ki).max(-m), (n - 1 - ki).min(m));
        let held = |zv: f64, os: std::ops::RangeInclusive<i64>, best: &mut f64, off: &mut i64| {
            for o in os {
                let v = zv + caps[(o + m) as usize];
                if v >= *best {
                    (*best, *off) = (v, o);
                }
            }
        };
        if o_lo > o_hi {
            // The window misses the grid (k beyond its end): every sample is an end value.
            for (c, o) in caps.iter().zip(-m..=m) {
                let v = z[(ki + o).clamp(0, n - 1) as usize] + c;
                if v >= best {
                    (best, off) = (v, o);
                }
            }
        } else {
            held(z[0], -m..=o_lo - 1, &mut best, &mut off);
            let (a, b) = ((ki + o_lo) as usize, (ki + o_hi) as usize);
            let cs = &caps[(o_lo + m) as usize..=(o_hi + m) as usize];
            for ((&zv, &c), o) in z[a..=b].iter().zip(cs).zip(o_lo..) {
                let v = zv + c;
                if v >= best {
                    (best, off) = (v, o);
                }
            }
            held(z[(n - 1) as usize], o_hi + 1..=m, &mut best, &mut off);
        }
        let arm = off as f64 * dx;
        let rx = caps[(off + m) as usize];
        EnvelopePoint { ye: best, contact_x: self.prof.x0 + (k as i64 + off) as f64 * dx, arm, angle: arm.atan2(rx) }
    }
}

// ---------------------------------------------------------------------------
// The physics
// ---------------------------------------------------------------------------

/// The parameters the right-hand side needs, with the derived drive line.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Phys {
    m0: f64,
    mk: f64,
    jk: f64,
    r: f64,
    k0: f64,
    b0: f64,
    kr: f64,
    br: f64,
    kt: f64,
    bt: f64,
    mu: f64,
    fr: f64,
    jm: f64,
    i: f64,
    kd: f64,
    bd: f64,
    l0: f64,
    veps: f64,
    /// Engine declutched: M_D = 0 ([`Mis2::set_declutched`]).
    declutched: bool,
}

impl Phys {
    fn of(p: &[f64; NPF], ratio: f64) -> Phys {
        let i2 = ratio * ratio;
        // Shafts in series reduced to the wheel axle (docs/mis2.md, "Drive line").
        let series = |a: f64, b: f64| if a > 0.0 && b > 0.0 { 1.0 / (1.0 / a + 1.0 / b) } else { 0.0 };
        Phys {
            m0: p[M0],
            mk: p[MK],
            jk: p[JK],
            r: p[RW],
            k0: p[K0],
            b0: p[B0],
            kr: p[KR],
            br: p[BR],
            kt: p[KT],
            bt: p[BT],
            mu: p[MU],
            fr: p[FR],
            jm: p[JM],
            i: ratio,
            kd: series(p[KHP], p[KS] * i2),
            bd: series(p[BHP], p[BS] * i2),
            l0: p[M0] * G / p[K0],
            veps: p[VEPS],
            declutched: false,
        }
    }
}

/// Everything computed at one state: contact, forces, derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Eval {
    /// Contact point C (nearest road point).
    pub cx: f64,
    pub cy: f64,
    /// Unit normal n from C to the wheel centre.
    pub nx: f64,
    pub ny: f64,
    /// Radial deflection ρ = R − |S − C|.
    pub rho: f64,
    /// Radial force F_R ≥ 0.
    pub fr: f64,
    /// Tangential force F_T.
    pub ft: f64,
    /// Slip velocity v_t.
    pub vt: f64,
    pub in_contact: bool,
    pub sliding: bool,
    /// Force of the road on the wheel F = F_R n − F_T t.
    pub fx: f64,
    pub fy: f64,
    /// Half-axle torque M_D.
    pub md: f64,
    /// The Magic Formula contact (`tyre.law = magicFormula`).
    pub mf: Option<MfForce>,
    /// State derivative.
    pub dy: [f64; NS],
}

/// The right-hand side of docs/mis2.md, "Equations of motion", at state y with engine torque `te`
/// and brake torque `tb` (see the module documentation).
fn eval(ph: &Phys, road: &RoadTable, guess_x: f64, y: &[f64; NS], te: f64, tb: f64, mf: Mf<'_>) -> Eval {
    let (sx, sy) = (y[X], y[YK]);
    let c = road.grid.nearest(sx, sy, road.guess(sx, guess_x), ph.r);
    let dist = c.dist.max(1e-300);
    let (nx, ny) = ((sx - c.cx) / dist, (sy - c.cy) / dist);
    let (tx, ty) = (ny, -nx);
    let rho = ph.r - c.dist;
    let vn = y[VX] * nx + y[VYK] * ny;
    let vt = y[VX] * tx + y[VYK] * ty - ph.r * y[WK];
    let in_contact = rho > 0.0;
    let fr = if in_contact { (ph.kr * rho - ph.br * vn).max(0.0) } else { 0.0 };
    let lim = ph.mu * fr;
    let trial = ph.kt * y[U] + ph.bt * vt;
    // Magic Formula law (mis2/mf_contact.rs): F_T = −F_x, lever arm R_e.
    let mut arm = ph.r;
    let mut mf_out = None;
    let (ft, du, sliding) = if let Some((t, shape)) = mf {
        let f = t.force(shape, fr, y[VX] * tx + y[VYK] * ty, y[WK], y[VX], y[U]);
        arm = f.re;
        mf_out = Some(f);
        (f.ft, f.du, f.sliding)
    } else if !in_contact {
        (0.0, 0.0, false)
    } else if trial.abs() <= lim {
        (trial, vt, false)
    } else {
        // Sliding: the force is the limit; u no longer grows.
        (lim.copysign(trial), if y[U] * vt < 0.0 { vt } else { 0.0 }, true)
    };
    let fx = fr * nx - ft * tx;
    let fy = fr * ny - ft * ty;
    let fs = ph.k0 * (y[Y0] - y[YK] - ph.l0) + ph.b0 * (y[VY0] - y[VYK]);
    let md = if ph.declutched { 0.0 } else { ph.kd * (y[PM] / ph.i - y[PK]) + ph.bd * (y[WM] / ph.i - y[WK]) };
    let s = (ph.r * y[WK] / ph.veps).tanh();
    let m_roll = ph.fr * fr * ph.r * s;
    let m_brake = tb * s;
    let mut dy = [0.0; NS];
    dy[X] = y[VX];
    dy[VX] = fx / (ph.m0 + ph.mk);
    dy[Y0] = y[VY0];
    dy[VY0] = -G - fs / ph.m0;
    dy[YK] = y[VYK];
    dy[VYK] = -G + (fs + fy) / ph.mk;
    dy[PK] = y[WK];
    dy[WK] = (md + arm * ft - m_roll - m_brake) / ph.jk;
    dy[PM] = y[WM];
    dy[WM] = (te - md / ph.i) / ph.jm;
    dy[U] = du;
    Eval { cx: c.cx, cy: c.cy, nx, ny, rho, fr, ft, vt, in_contact, sliding, fx, fy, md, mf: mf_out, dy }
}

/// The Magic Formula tyre and its held curve peaks, or `None` for the tangential spring.
type Mf<'a> = Option<(&'a MfTyre, &'a crate::tyre::transient::Shape)>;

/// Total mechanical energy at state y (module documentation, "Energy").
fn energy(ph: &Phys, y: &[f64; NS], rho: f64) -> f64 {
    let ke = 0.5 * (ph.m0 + ph.mk) * y[VX] * y[VX]
        + 0.5 * ph.m0 * y[VY0] * y[VY0]
        + 0.5 * ph.mk * y[VYK] * y[VYK]
        + 0.5 * ph.jk * y[WK] * y[WK]
        + 0.5 * ph.jm * y[WM] * y[WM];
    let s = y[Y0] - y[YK] - ph.l0;
    let tw = y[PM] / ph.i - y[PK];
    let pe = G * (ph.m0 * y[Y0] + ph.mk * y[YK])
        + 0.5 * ph.k0 * s * s
        + if rho > 0.0 { 0.5 * ph.kr * rho * rho } else { 0.0 }
        + 0.5 * ph.kt * y[U] * y[U]
        + if ph.declutched { 0.0 } else { 0.5 * ph.kd * tw * tw };
    ke + pe
}

/// The outputs at the current state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub e: Eval,
    pub env: EnvelopePoint,
    pub road_height: f64,
    pub energy: f64,
}

/// Everything derived at initialization from the parameters.
#[derive(Clone, Debug)]
struct Derived {
    /// The parameters these were built from.
    p: [f64; NPF],
    pi: [i32; NPI],
    cfg: RoadConfig,
    ph: Phys,
    /// Static radial load (M0 + MK) g.
    weight: f64,
    /// The Magic Formula tyre (`tyre.law = magicFormula`) with the parameters it was built from.
    mf: Option<Arc<MfTyre>>,
    pm: [f64; NMF],
    mf_law: i32,
    tyre_file: String,
    /// The road's friction scale μ_s at the start (`ph.mu` = μ·μ_s).
    mu_scale: f64,
    /// The gear command in use (`drive.gearInUse`: 0 = the `drive.gear` parameter).
    gear_cmd: i32,
}

/// An output's value at the current state ([`Mis2::compute_outputs`]).
type Get = fn(&Mis2, usize) -> f64;

/// The Real outputs but `tyre.gripInUse`: name, unit, description and value, in the order of
/// their slots from [`OUT0`] (and of their value references).
const OUTPUTS: [(&str, &str, &str, Get); 32] = [
    ("vehicle.x", "m", "Forward position x of the wheel centre and body", |m, _| m.y[X]),
    ("vehicle.speed", "m/s", "Forward speed dx/dt", |m, _| m.y[VX]),
    ("vehicle.ax", "m/s2", "Forward acceleration", |m, _| m.out.e.dy[VX]),
    (
        "body.y",
        "m",
        "Body vertical position y0 (= wheel centre height in the static equilibrium at the start)",
        |m, _| m.y[Y0],
    ),
    ("body.ay", "m/s2", "Body vertical acceleration", |m, _| m.out.e.dy[VY0]),
    ("wheel.y", "m", "Wheel centre height yK", |m, _| m.y[YK]),
    ("wheel.angle", "rad", "Wheel rotation phiK (positive rolling forward)", |m, _| m.y[PK]),
    ("wheel.speed", "rad/s", "Wheel angular speed", |m, _| m.y[WK]),
    ("drive.engine.angle", "rad", "Engine rotation phiM", |m, _| m.y[PM]),
    ("drive.engine.speed", "rad/s", "Engine angular speed", |m, _| m.y[WM]),
    ("road.height", "m", "Road height y(x) under the wheel centre", |m, _| m.out.road_height),
    (
        "road.envelope",
        "m",
        "Envelope height y_e(x): centre height of the undeformed wheel on the road (docs/roads.md)",
        |m, _| m.out.env.ye,
    ),
    ("road.contactArm", "m", "Contact arm R_y = xi* - x of the envelope (positive ahead)", |m, _| {
        m.out.env.arm
    }),
    ("road.contactAngle", "rad", "Contact angle alpha = atan2(R_y, R_x) of the envelope", |m, _| {
        m.out.env.angle
    }),
    ("road.previewX", "m", "Where road.z is read (source inputs): the wheel's leading edge x + R", |m, _| {
        m.y[X] + m.d.ph.r
    }),
    ("tyre.contactX", "m", "x of the contact point C: the road point nearest to the wheel centre", |m, _| {
        m.out.e.cx
    }),
    ("tyre.contactY", "m", "Height of the contact point C", |m, _| m.out.e.cy),
    ("tyre.Fx", "N", "Horizontal force of the road on the wheel", |m, _| m.out.e.fx),
    ("tyre.Fy", "N", "Vertical force of the road on the wheel", |m, _| m.out.e.fy),
    ("tyre.FR", "N", "Radial tyre force F_R (>= 0)", |m, _| m.out.e.fr),
    ("tyre.FT", "N", "Tangential tyre force F_T (positive: the road pushes the wheel backwards)", |m, _| {
        m.out.e.ft
    }),
    ("tyre.contactMoment", "N.m", "Contact moment M_C = R*F_T on the wheel (R_e*F_T under the Magic Formula)", |m, _| {
        match m.out.e.mf {
            Some(f) => f.re * m.out.e.ft,
            None => m.d.ph.r * m.out.e.ft,
        }
    }),
    ("tyre.deflection", "m", "Radial deflection rho = R - |S - C|", |m, _| m.out.e.rho),
    ("tyre.tangentialDeflection", "m", "Tangential deflection u", |m, _| m.y[U]),
    ("tyre.slipVelocity", "m/s", "Slip velocity v_t of the rim point at C", |m, _| m.out.e.vt),
    ("tyre.slip", "1", "Longitudinal slip -v_t / max(|dx/dt|, v_eps) (the relaxed slip kappa under the Magic Formula)", |m, _| {
        match m.out.e.mf {
            Some(f) => f.kappa,
            None => -m.out.e.vt / m.y[VX].abs().max(m.d.ph.veps),
        }
    }),
    (
        "tyre.frictionInUse",
        "1",
        "Friction coefficient in use: tyre.friction x the surface's friction scale mu_s (the MF's peak |F_x|/F_z under the Magic Formula)",
        |m, _| match m.out.e.mf {
            Some(f) => f.grip_available,
            None => m.d.ph.mu,
        },
    ),
    ("tyre.rollingRadius", "m", "Effective rolling radius (dx/dt)/omega (R - rho at standstill; the MF's R_e under the Magic Formula)", |m, _| {
        if let Some(f) = m.out.e.mf {
            f.re
        } else if (m.y[WK] * m.d.ph.r).abs() > m.d.ph.veps {
            m.y[VX] / m.y[WK]
        } else {
            m.d.ph.r - m.out.e.rho.max(0.0)
        }
    }),
    ("drive.halfAxle.torque", "N.m", "Half-axle torque M_D (on the wheel; negative brakes it)", |m, _| {
        m.out.e.md
    }),
    ("drive.clutch.torque", "N.m", "Clutch-shaft torque M_S = M_D / i", |m, _| m.out.e.md / m.d.ph.i),
    ("drive.clutch.torqueRatio", "1", "Drive stress M_S / M_ref", |m, _| m.out.e.md / m.d.ph.i / m.d.p[MREF]),
    ("energy.total", "J", "Total mechanical energy (kinetic, gravity, all springs)", |m, _| m.out.energy),
];

/// The MIS-2 model. See the module documentation for the equations.
#[derive(Clone, Debug)]
pub struct Mis2 {
    p: [f64; NPF],
    pi: [i32; NPI],
    /// Every `road.*` parameter of [`crate::road::source`].
    cfg: RoadConfig,
    /// The FMU's resources folder (for a relative `road.file`).
    resource_dir: Option<std::path::PathBuf>,
    /// The slots: inputs `drive.engine.torque`, `brake.torque`, `road.z` at [`IN_ENGINE`],
    /// [`IN_BRAKE`], [`IN_ROAD_Z`]; the Real outputs from [`OUT0`] on, written by
    /// [`Mis2::compute_outputs`] (the one place the outputs are computed).
    io: [f64; NIO],
    /// `drive.gearCommand` (0 = the `drive.gear` parameter, n = gear n of `drive.ratios`).
    gear_cmd: i32,
    // state
    time: f64,
    y: [f64; NS],
    dirty: bool,
    /// A tunable parameter (gear, ratio, friction, rolling resistance) was set while stepping:
    /// [`Mis2::apply_tunables`] applies it at the start of the next step.
    retune: bool,
    /// Where the contact search starts when the road has no envelope table.
    guess_x: f64,
    /// The road changes made while stepping, in order ([`Mis2::apply_road_change`]).
    road_changes: Vec<RoadChange>,
    /// A tunable road parameter was set while stepping: applied at the start of the next step.
    road_retune: bool,
    /// The road parameters last accepted (at initialization or by a set while stepping): a
    /// refused change restores them. Not part of the FMU state (it equals `cfg` there).
    road_accepted: RoadConfig,
    d: Derived,
    road: Arc<RoadTable>,
    /// A road given in Rust ([`Mis2::set_profile`]): overrides `road.source`.
    custom: Option<Arc<RoadTable>>,
    out: Outputs,
    // Magic Formula law (mis2/mf_contact.rs).
    /// `tyre.mf.*` Real parameters.
    pm: [f64; NMF],
    /// `tyre.mf.frictionLaw` (item value of the FrictionLaw enumeration).
    mf_law: i32,
    /// `tyre.file` (empty: the built-in truck tyre).
    tyre_file: String,
    /// The MF curve peaks held over the current communication step.
    mf_shape: Option<crate::tyre::transient::Shape>,
    /// Engine declutched ([`Mis2::set_declutched`]).
    declutched: bool,
    /// The planned stop time ([`Mis2::set_stop_time`]): the road grid must cover the run.
    stop_time: Option<f64>,
}

impl Default for Mis2 {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

fn defaults() -> [f64; NPF] {
    std::array::from_fn(|k| PARAMS[k].default)
}

impl Mis2 {
    /// Sets a Real parameter by its name in the variable table (for
    /// studies and tests), checked as fmi2SetReal checks it.
    pub fn set_parameter(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }

    /// A Real parameter by its name (the model's own, not `road.*`).
    pub fn parameter(&self, name: &str) -> Option<f64> {
        PARAMS.iter().position(|d| d.name == name).map(|k| self.p[k])
    }

    /// Sets an Enumeration (item name or number) or Integer parameter by name.
    pub fn set_choice(&mut self, name: &str, item: &str) -> Result<(), String> {
        Self::table().set_choice(self, name, item)
    }

    /// Drives over a road given in Rust (its left track), instead of
    /// `road.source`; takes effect at the next [`Model::initialize`].
    pub fn set_profile(&mut self, p: &Profile) -> Result<(), String> {
        self.custom = Some(Arc::new(RoadTable::from_profile(p, self.p[RW])?));
        self.dirty = true;
        Ok(())
    }

    /// Sets the inputs: engine torque [N·m], brake torque [N·m] (≥ 0).
    pub fn set_torques(&mut self, engine: f64, brake: f64) {
        self.io[IN_ENGINE] = engine;
        self.io[IN_BRAKE] = brake;
    }

    /// Sets the input road.z [m] (source `inputs`: the height at road.previewX).
    pub fn set_road_z(&mut self, z: f64) {
        self.io[IN_ROAD_Z] = z;
    }

    /// The outputs at the current state.
    pub fn outputs(&self) -> &Outputs {
        &self.out
    }

    /// The state y = [x, ẋ, y0, ẏ0, yK, ẏK, φK, φ̇K, φM, φ̇M, u].
    pub fn state(&self) -> [f64; NS] {
        self.y
    }

    /// The overall gear ratio in use.
    pub fn ratio(&self) -> f64 {
        self.d.ph.i
    }

    /// M_S/M_ref of a clutch torque.
    pub fn reference_torque(&self) -> f64 {
        self.d.p[MREF]
    }

    /// The leading edge of the wheel, where source `inputs` reads road.z.
    pub fn preview_x(&self) -> f64 {
        self.y[X] + self.d.ph.r
    }

    /// The road the wheel is on.
    pub fn road_table(&self) -> &RoadTable {
        &self.road
    }

    /// Declutches the engine (true: zero half-axle and clutch-shaft torque, the engine's inertia
    /// uncoupled from the wheel); takes effect at the next [`Model::initialize`].
    pub fn set_declutched(&mut self, on: bool) {
        self.declutched = on;
        self.dirty = true;
    }

    /// The planned stop time [s] of the run: [`Model::initialize`] then refuses a road grid
    /// (`road.grid.length`) shorter than the distance the wheel can cover at its start speed
    /// (a braking or coasting run never goes faster).
    pub fn set_stop_time(&mut self, stop: Option<f64>) {
        self.stop_time = stop;
    }

    /// Sets `tyre.file` (the .tir of the Magic Formula law; empty = the built-in truck tyre).
    pub fn set_tyre_file(&mut self, path: &str) {
        self.tyre_file = path.to_string();
        self.dirty = true;
    }

    /// The Magic Formula tyre in use (`tyre.law = magicFormula`, after initialization).
    pub fn mf_tyre(&self) -> Option<&MfTyre> {
        self.d.mf.as_deref()
    }

    /// The MF tyre of the parameters (None for the tangential spring).
    fn build_mf(
        &self,
        pi: &[i32; NPI],
        pm: &[f64; NMF],
        law: i32,
        file: &str,
        mu_s: f64,
    ) -> Result<Option<Arc<MfTyre>>, String> {
        if pi[LAW] != 2 {
            return Ok(None);
        }
        for (k, d) in MF_PARAMS.iter().enumerate() {
            d.check(pm[k])?;
        }
        let law = law_of(pm, law)?;
        MfTyre::new(file, self.resource_dir.as_deref(), law, mu_s, pm[mf_contact::ZETA]).map(|t| Some(Arc::new(t)))
    }

    /// The road grid must cover the run (the Magic Formula law on an internal road with a
    /// planned stop time): the wheel covers at most v0·(stop − start) from vehicle.x0, plus its
    /// radius ahead. The tangential-spring law is left as it was (no check).
    fn check_grid_covers_run(&self, road: &RoadTable, start: f64, mf: bool) -> Result<(), String> {
        let Some(stop) = self.stop_time else { return Ok(()) };
        if !mf || road.env.is_none() || self.custom.is_some() {
            return Ok(());
        }
        let need = self.p[V0] * (stop - start).max(0.0) + self.p[RW] + 1.0;
        let have = road.grid.x_end() - self.p[X0];
        if need > have {
            return Err(format!(
                "road.grid.length = {} m does not cover the run: at vehicle.speed0 = {:.2} km/h the wheel can travel {:.1} m \
                 in {} s; set road.grid.length >= {:.0} m",
                self.p[GRID_LEN],
                self.p[V0] * 3.6,
                need - self.p[RW] - 1.0,
                stop - start,
                need.ceil()
            ));
        }
        Ok(())
    }

    /// |F_T|/F_R (0 off the road): the grip the tyre engages.
    pub fn grip_in_use(&self) -> f64 {
        if self.out.e.fr > 0.0 {
            self.out.e.ft.abs() / self.out.e.fr
        } else {
            0.0
        }
    }

    /// The rolling radius the lock test uses: the MF's R_e, or R − ρ.
    pub fn effective_radius(&self) -> f64 {
        self.out.e.mf.map_or(self.d.ph.r - self.out.e.rho.max(0.0), |f| f.re)
    }

    /// ΩR_e < 0.05·V_x while V_x > 1 m/s.
    pub fn wheel_locked(&self) -> bool {
        let v = self.y[VX];
        v > 1.0 && self.y[WK] * self.effective_radius() < 0.05 * v
    }

    /// The overall ratio of a gear command and the parameters: gear n of the table
    /// `drive.ratios` for a command n in 1 … [`NGEARS`], else (0) the `drive.gear` parameter
    /// (third, fifth, or `drive.ratio`).
    fn ratio_of(p: &[f64; NPF], pi: &[i32; NPI], cmd: i32) -> f64 {
        if (1..=NGEARS as i32).contains(&cmd) {
            return p[RATIOS + cmd as usize - 1];
        }
        match pi[GEAR_I] {
            1 => GEAR_RATIOS[0],
            2 => GEAR_RATIOS[1],
            _ => p[RATIO],
        }
    }

    /// Builds the road at initialization: `road.source` through
    /// [`RoadConfig::build`]; a road known in advance (iso8608, surface,
    /// file) is sampled on the wheel's grid along its left track
    /// (`Track::Left`: the planar model has one track) from R + 0.5 m behind
    /// the start over `road.grid.length`, and its envelope table built.
    /// Also returns the road's friction scale μ_s (1 but on a surface with
    /// `road.surface.frictionScale`), which multiplies `tyre.friction`.
    fn build_road(&self, cfg: &RoadConfig) -> Result<(Arc<RoadTable>, f64), String> {
        let (r, dx, xs) = (self.p[RW], self.p[GRID_DX], self.p[X0]);
        if let Some(c) = &self.custom {
            return Ok((c.clone(), 1.0));
        }
        match cfg.build(self.resource_dir.as_deref())? {
            None => Ok((Arc::new(RoadTable::inputs(xs, r, dx, self.io[IN_ROAD_Z])), 1.0)),
            Some(b) => {
                let start = xs - r - 0.5;
                let t = RoadTable::sampled(|x| b.z(Track::Left, x), start, self.p[GRID_LEN] + r + 0.5, dx, r)?;
                Ok((Arc::new(t), b.friction_scale(xs)))
            }
        }
    }

    /// Multi-parameter rules (docs/fmu.md, "Behaviour": checked at initialization).
    fn check(&self) -> Result<(), String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(self.p[k])?;
        }
        self.cfg.check()?;
        for (k, ty, name) in
            [(GEAR_I, &GEAR, "drive.gear"), (LAW, &TYRE_LAW, "tyre.law"), (INTEGR, &INTEGRATOR, "solver.integrator")]
        {
            if !ty.contains(self.pi[k]) {
                return Err(format!("{name} = {} is not an item of {}", self.pi[k], ty.name));
            }
        }
        crate::model::check_max_sub_steps(self.pi[MAXSUB])?;
        let r = self.p[RW];
        if self.p[GRID_DX] > r / 4.0 {
            return Err(format!(
                "road.grid.dx = {} m is too coarse for wheel.radius = {r} m: it must be <= R/4",
                self.p[GRID_DX]
            ));
        }
        if self.cfg.source == 3 && self.custom.is_none() {
            let h = self.cfg.surface.height;
            if self.cfg.surface.kind == 2 && h.abs() >= r {
                return Err(format!(
                    "road.surface.height = {h} m must be smaller than wheel.radius = {r} m: a circular wheel cannot climb a step as high as its radius"
                ));
            }
            if self.cfg.surface.kind == 5 && h >= r {
                return Err(format!(
                    "road.surface.height = {h} m must be smaller than wheel.radius = {r} m: the wheel cannot climb a plank as high as its radius"
                ));
            }
        }
        Ok(())
    }

    /// Recomputes the outputs at the current state and inputs.
    fn compute_outputs(&mut self) -> Result<(), String> {
        let shape = self.current_shape();
        let mf = self.d.mf.as_deref().zip(shape.as_ref());
        let (te, tb) = (self.io[IN_ENGINE], self.io[IN_BRAKE]);
        let e = eval(&self.d.ph, &self.road, self.guess_x, &self.y, te, tb, mf);
        let env = self.road.envelope_at(self.y[X]);
        self.guess_x = env.contact_x;
        self.out = Outputs {
            e,
            env,
            road_height: self.road.grid.height(self.y[X]),
            energy: energy(&self.d.ph, &self.y, e.rho),
        };
        if self.d.mf.is_some() {
            // Under the Magic Formula u is the transient slip's deflection, not a spring.
            self.out.energy -= 0.5 * self.d.ph.kt * self.y[U] * self.y[U];
        }
        for (k, (_, _, _, get)) in OUTPUTS.iter().enumerate() {
            self.io[OUT0 + k] = get(self, 0);
        }
        self.io[OUT_GRIP] = self.grip_in_use();
        Ok(())
    }

    /// The MF curve peaks at the current load and speed (None for the tangential spring).
    fn current_shape(&self) -> Option<crate::tyre::transient::Shape> {
        let t = self.d.mf.as_deref()?;
        let e = eval(&self.d.ph, &self.road, self.guess_x, &self.y, 0.0, 0.0, None);
        Some(t.shape(e.fr, self.y[VX]))
    }

    /// Applies the tunable parameters set while stepping (`drive.gear`, `drive.ratio`,
    /// `tyre.friction`, `tyre.rollingResistance`) at the start of the next step: the one place
    /// the derived drive-line and friction data are rebuilt after initialization.
    ///
    /// A gear shift from overall ratio i to i' is an ideal synchronized shift: the drive line's
    /// twist, expressed at the wheel axle, θ = φM/i − φK, and its rate θ̇ = φ̇M/i − φ̇K are kept,
    /// so the engine side is re-mapped, φM' = (i'/i)·φM and φ̇M' = (i'/i)·φ̇M (the engine speed
    /// jumps by the ratio; the wheel, the vehicle and the tyre do not move). The half-axle torque
    /// M_D = k_D θ + b_D θ̇ then changes only as far as the series stiffness and damping
    /// k_D = 1/(1/k_HP + 1/(k_S i²)), b_D = 1/(1/b_HP + 1/(b_S i²)) depend on i; the clutch-shaft
    /// torque M_S = M_D/i jumps by the ratio (the gearbox's torque conversion). The energy
    /// changes by ΔE = ½J_M(φ̇M'² − φ̇M²) + ½(k_D' − k_D)θ²: the work of the synchronizer,
    /// which the `energy.total` output shows as a step (the test checks the bookkeeping).
    /// A new friction coefficient keeps u; the next internal step's clamp |k_T u| ≤ μ F_R
    /// applies the new limit.
    ///
    /// A new road friction scale μ_s (`road.surface.frictionScale`, which acts on a `surface`
    /// road only, as at initialization) rescales μ·μ_s of the tangential spring, and under the
    /// Magic Formula the tyre's μ_s (λ_μ = μ_s·μ_law(V)/(PDX1·LMUX)): the curve peaks are taken
    /// anew at the start of the step, the transient deflection u is kept.
    fn apply_tunables(&mut self) -> Result<(), String> {
        self.check()?;
        let ratio = Self::ratio_of(&self.p, &self.pi, self.gear_cmd);
        let mut ph = Phys::of(&self.p, ratio);
        let on_surface =
            self.custom.is_none() && self.d.cfg.source_kind() == Some(crate::road::source::Source::Surface);
        if on_surface && self.cfg.surface.friction_scale != self.d.mu_scale {
            let s = self.cfg.surface.friction_scale;
            self.d.mu_scale = s;
            self.d.cfg.surface.friction_scale = s;
            if let Some(t) = &self.d.mf {
                self.d.mf = Some(Arc::new(MfTyre { mu_s: s, ..(**t).clone() }));
            }
        }
        ph.mu *= self.d.mu_scale;
        ph.declutched = self.declutched;
        let q = ratio / self.d.ph.i;
        self.y[PM] *= q;
        self.y[WM] *= q;
        self.d.p = self.p;
        self.d.pi = self.pi;
        self.d.ph = ph;
        self.d.gear_cmd = self.gear_cmd;
        self.retune = false;
        Ok(())
    }

    /// The road changes made while stepping, in order (x_s as computed, before it is rounded
    /// up to the grid, and the blend length).
    pub fn road_changes(&self) -> &[RoadChange] {
        &self.road_changes
    }

    /// Applies a road change set while stepping at the start of the step of length `h`
    /// (docs/mis2.md, "Changing the road while stepping"): the road of the new parameters
    /// replaces the old one on the wheel's grid from
    ///
    /// ```text
    /// x_s = x + R + |ẋ|·h + margin
    /// ```
    ///
    /// on (x + R the front of the wheel, the farthest point the contact search and the envelope
    /// reach; |ẋ|·h the distance covered in the step; margin = [`CHANGE_MARGIN`]), joined over
    /// L = [`CHANGE_BLEND`] ([`RoadTable::splice`], which rebuilds the envelope table over the
    /// spliced part only).
    fn apply_road_change(&mut self, h: f64) -> Result<(), String> {
        self.road_retune = false;
        let applied = self.road_changes.last().map_or(&self.d.cfg, |c| &c.cfg);
        if self.custom.is_some() || !self.cfg.check_change(applied)? {
            return Ok(());
        }
        let xs = self.y[X] + self.d.ph.r + self.y[VX].abs() * h + CHANGE_MARGIN;
        let change = RoadChange { cfg: self.cfg.clone(), xs, blend: CHANGE_BLEND };
        Self::splice_road(&mut self.road, &change, self.resource_dir.as_deref())?;
        self.road_changes.push(change);
        Ok(())
    }

    /// Applies one road change to the road table (also when an FMU state is restored).
    fn splice_road(
        road: &mut Arc<RoadTable>,
        c: &RoadChange,
        resource_dir: Option<&std::path::Path>,
    ) -> Result<(), String> {
        let new = c.cfg.build(resource_dir)?.ok_or("a road change to road.source = inputs")?;
        Arc::make_mut(road).splice(|x| new.z(Track::Left, x), c.xs, c.blend)
    }

    /// Static equilibrium at x (module documentation, "Start").
    fn equilibrium(&self, ph: &Phys, road: &RoadTable, x: f64) -> Result<[f64; NS], String> {
        let weight = (ph.m0 + ph.mk) * G;
        let ye = road.envelope_at(x).ye;
        let mut y = [0.0; NS];
        y[X] = x;
        let fy = |yk: f64| {
            let mut s = y;
            s[YK] = yk;
            eval(ph, road, x, &s, 0.0, 0.0, None).fy
        };
        // F_y(yK) falls as yK rises; at y_e it is 0 (the undeformed wheel).
        let (mut lo, mut hi) = (ye - 2.0 * weight / ph.kr, ye);
        let mut k = 0;
        while fy(lo) < weight {
            lo -= 2.0 * weight / ph.kr;
            k += 1;
            if k > 20 || lo < ye - ph.r {
                return Err(format!(
                    "no static equilibrium on the road at vehicle.x0 = {x} m: tyre.radial.k = {} N/m cannot carry the weight {weight} N within the wheel radius",
                    ph.kr
                ));
            }
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if fy(mid) < weight {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        y[YK] = 0.5 * (lo + hi);
        y[Y0] = y[YK];
        let v0 = self.p[V0];
        y[VX] = v0;
        let e = eval(ph, road, x, &y, 0.0, 0.0, None);
        // Rolling without slip: v_t = v_S·t − R φ̇K = 0, t = (n_y, −n_x).
        y[WK] = v0 * e.ny / ph.r;
        if let Some(t) = &self.d.mf {
            // Magic Formula: free rolling V_sx = V_x − Ω R_e = 0 at the static load.
            y[WK] = v0 * e.ny / t.tyre.effective_rolling_radius(e.fr);
        }
        y[WM] = ph.i * y[WK];
        Ok(y)
    }

    fn load_inner(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let (built_p, built_pi) = crate::model::load_params(r, &mut self.p, &mut self.pi)?;
        self.cfg.load(r)?;
        let mut built_cfg = RoadConfig::default();
        built_cfg.load(r)?;
        for i in [IN_ENGINE, IN_BRAKE, IN_ROAD_Z] {
            self.io[i] = r.f64()?;
        }
        self.time = r.f64()?;
        r.f64s_into(&mut self.y)?;
        self.dirty = r.bool()?;
        self.retune = r.bool()?;
        self.guess_x = r.f64()?;
        let has_custom_road = r.bool()?;
        let inputs_road = r.bool()?;
        let road = if inputs_road {
            let x0 = r.f64()?;
            let dx = r.f64()?;
            let z = r.f64s()?;
            let xr = r.f64()?;
            let zr = r.f64()?;
            if z.is_empty() || !(dx > 0.0) {
                return Err("serialized state has an empty or invalid road grid".into());
            }
            Some(RoadTable::received(Grid::new(x0, dx, z), built_p[RW], (xr, zr)))
        } else {
            None
        };
        r.f64s_into(&mut self.pm)?;
        let mut built_pm = [0.0; NMF];
        r.f64s_into(&mut built_pm)?;
        self.mf_law = r.i32()?;
        let built_law = r.i32()?;
        self.tyre_file = r.str()?;
        let built_file = r.str()?;
        self.declutched = r.bool()?;
        self.gear_cmd = r.i32()?;
        let built_cmd = r.i32()?;
        let changes = RoadChange::load_all(r)?;
        self.road_retune = r.bool()?;
        r.finish()?;
        if has_custom_road && self.custom.is_none() {
            return Err("serialized state used a road given in Rust (set_profile), which this instance lacks".into());
        }
        // Derived data and a surface road are deterministic functions of the
        // parameters they were built from: rebuilding gives the same bits.
        let mut b = self.clone();
        b.p = built_p;
        let (mut road, scale) = match road {
            Some(t) => (Arc::new(t), 1.0),
            None => b.build_road(&built_cfg).map_err(|e| format!("serialized state: cannot rebuild the road: {e}"))?,
        };
        // The changes made while stepping, replayed in order: the same samples, bit for bit.
        if self.custom.is_none() {
            for c in &changes {
                Self::splice_road(&mut road, c, self.resource_dir.as_deref())
                    .map_err(|e| format!("serialized state: cannot rebuild a road change: {e}"))?;
            }
        }
        self.road_changes = changes;
        self.road_accepted = self.cfg.clone();
        let mut ph = Phys::of(&built_p, Self::ratio_of(&built_p, &built_pi, built_cmd));
        ph.mu *= scale;
        ph.declutched = self.declutched;
        let mf = self
            .build_mf(&built_pi, &built_pm, built_law, &built_file, scale)
            .map_err(|e| format!("serialized state: cannot rebuild the tyre: {e}"))?;
        self.d = Derived {
            p: built_p,
            pi: built_pi,
            cfg: built_cfg,
            ph,
            weight: (built_p[M0] + built_p[MK]) * G,
            mf,
            pm: built_pm,
            mf_law: built_law,
            tyre_file: built_file,
            mu_scale: scale,
            gear_cmd: built_cmd,
        };
        self.road = road;
        self.compute_outputs()
    }
}

impl HasRoad for Mis2 {
    fn road(&self) -> &RoadConfig {
        &self.cfg
    }
    fn road_mut(&mut self) -> &mut RoadConfig {
        &mut self.cfg
    }
    fn road_changed(&mut self) {
        self.dirty = true;
    }
    const TUNABLE_ROAD: bool = true;
    fn road_tuned(&mut self) {
        self.road_retune = true;
    }
}

impl Model for Mis2 {
    const IDENTIFIER: &'static str = "Mis2";
    const DESCRIPTION: &'static str = "MIS-2 (Misun): planar vehicle with a circular wheel over a road unevenness, tangential tyre spring and torsional drive line at variable speed";
    const VERSION: &'static str = "1.1";

    fn new(ctx: &Context) -> Self {
        let p = defaults();
        let pi = PI_DEFAULT;
        let ratio = Self::ratio_of(&p, &pi, 0);
        let ph = Phys::of(&p, ratio);
        let mut m = Mis2 {
            p,
            pi,
            cfg: RoadConfig::default(),
            resource_dir: ctx.resource_dir.clone(),
            io: [0.0; NIO],
            gear_cmd: 0,
            time: 0.0,
            y: [0.0; NS],
            dirty: false,
            retune: false,
            guess_x: 0.0,
            road_changes: Vec::new(),
            road_retune: false,
            road_accepted: RoadConfig::default(),
            d: Derived {
                p,
                pi,
                cfg: RoadConfig::default(),
                ph,
                weight: (p[M0] + p[MK]) * G,
                mf: None,
                pm: mf_defaults(),
                mf_law: 1,
                tyre_file: String::new(),
                mu_scale: 1.0,
                gear_cmd: 0,
            },
            road: Arc::new(RoadTable::inputs(p[X0], p[RW], p[GRID_DX], 0.0)),
            custom: None,
            out: Outputs::default(),
            pm: mf_defaults(),
            mf_law: 1,
            tyre_file: String::new(),
            mf_shape: None,
            declutched: false,
            stop_time: None,
        };
        // The defaults are valid (a test checks it): the start is the
        // static equilibrium on a flat road.
        if let Ok(y) = m.equilibrium(&ph, &m.road, p[X0]) {
            m.y = y;
        }
        let _ = m.compute_outputs();
        m
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        t.real_params(
            &PARAMS,
            |m: &Self, k| m.p[k],
            |m, k, v| {
                m.p[k] = v;
                if PARAMS[k].variability == Variability::Tunable {
                    m.retune = true;
                } else {
                    m.dirty = true;
                }
            },
        );
        let choices: [(&str, &str, &'static EnumType, usize); 3] = [
            (
                "drive.gear",
                "Gear: 3rd (i = 20.5), 5th (i = 5.5), or drive.ratio; used while drive.gearCommand = 0",
                &GEAR,
                GEAR_I,
            ),
            ("tyre.law", "Longitudinal tyre law", &TYRE_LAW, LAW),
            ("solver.integrator", "Fixed-step integration method", &INTEGRATOR, INTEGR),
        ];
        t.enum_params(
            &choices,
            &PI_DEFAULT,
            |m: &Self, k| m.pi[k],
            |m, k, v| {
                m.pi[k] = v;
                if k == GEAR_I {
                    m.retune = true;
                } else {
                    m.dirty = true;
                }
            },
        );
        // The gear is tunable (a shift while driving, [`Mis2::apply_tunables`]).
        if let Some(vr) = t.vr("drive.gear") {
            t.vars[vr as usize].variability = Variability::Tunable;
        }
        t.max_sub_steps(
            |m: &Self, _| m.pi[MAXSUB],
            |m, _, v| {
                m.pi[MAXSUB] = v;
                m.dirty = true;
            },
        );
        // Every road.* parameter (road::source; the planar model reads the left track).
        add_parameters::<Self>(&mut t);
        // μ_s is tunable in Mis2 (a wet patch mid-run, Mis2::apply_tunables); the road's geometry
        // stays fixed.
        if let Some(vr) = t.vr("road.surface.frictionScale") {
            let v = &mut t.vars[vr as usize];
            v.variability = Variability::Tunable;
            if let Kind::Real { set, .. } = &mut v.kind {
                *set = Some(|m: &mut Self, _, x| {
                    m.cfg.surface.friction_scale = x;
                    m.retune = true;
                });
            }
        }
        // The Magic Formula law's parameters (tyre.law = magicFormula; mis2/mf_contact.rs).
        t.real_params(
            &MF_PARAMS,
            |m: &Self, k| m.pm[k],
            |m, k, v| {
                m.pm[k] = v;
                m.dirty = true;
            },
        );
        t.enumeration(
            "tyre.mf.frictionLaw",
            "Magic Formula law: grip law mu(V) of the road over the vehicle speed (sets the peak)",
            &crate::vehicle::tyre_fmu::FRICTION_LAW,
            |m: &Self, _| m.mf_law,
        )
        .parameter(crate::model::Variability::Fixed)
        .start_int(1, |m: &mut Self, _, v| {
            m.mf_law = v;
            m.dirty = true;
        });
        t.string(
            "tyre.file",
            "Magic Formula law: tyre property file (.tir), relative to the FMU's resources folder or absolute; empty = the built-in truck tyre",
            |m: &Self, _| m.tyre_file.clone(),
        )
        .parameter(crate::model::Variability::Fixed)
        .start_str("", |m: &mut Self, _, v| {
            m.tyre_file = v.to_string();
            m.dirty = true;
        });
        // Inputs.
        t.real_slot("drive.engine.torque", "Engine torque M_engine on the engine inertia", "N.m", IN_ENGINE)
            .input_slot(0.0);
        t.real_slot(
            "brake.torque",
            "Brake torque on the wheel (>= 0; opposes the rotation, fades out at standstill)",
            "N.m",
            IN_BRAKE,
        )
        .input_slot(0.0)
        .non_negative();
        t.real_slot(
            "road.z",
            "Road height at road.previewX (source inputs): the profile at the wheel's leading edge x + R",
            "m",
            IN_ROAD_Z,
        )
        .input_slot(0.0);
        // The gear input of a transmission controller (docs/mis2.md, "Gear shift"): a change is
        // a shift at the next step (Mis2::apply_tunables); an unchanged value costs nothing.
        t.integer(
            "drive.gearCommand",
            "Gear command: 0 = the drive.gear parameter, n = gear n of the table drive.ratios[n] (1 to 12); a change shifts at the next step",
            |m: &Self, _| m.gear_cmd,
        )
        .input_int(0, |m, _, v| {
            if v != m.gear_cmd {
                m.gear_cmd = v;
                m.retune = true;
            }
        })
        .int_range(0, NGEARS as i32);
        // Outputs (none depends directly on an input: road.z is the height
        // at the leading edge, which the contact reaches only later), kept in
        // their slots by Mis2::compute_outputs.
        for (k, (name, unit, text, _)) in OUTPUTS.iter().enumerate() {
            let b = t.real_slot(*name, *text, unit, OUT0 + k).depends_on(&[]);
            if *name == "vehicle.speed" {
                b.display_unit("km/h");
            }
        }
        t.integer(
            "drive.gearInUse",
            "Gear of the table drive.ratios in use (0: the ratio of the drive.gear parameter; drive.ratioInUse gives the ratio)",
            |m: &Self, _| m.d.gear_cmd,
        )
        .depends_on(&[]);
        t.boolean("tyre.inContact", "The tyre touches the road (rho > 0)", |m: &Self, _| m.out.e.in_contact)
            .depends_on(&[]);
        t.boolean("tyre.sliding", "The tangential force is at the friction limit", |m: &Self, _| m.out.e.sliding)
            .depends_on(&[]);
        // Braking outputs (both laws).
        t.real_slot("tyre.gripInUse", "Engaged grip |F_T|/F_R (0 off the road)", "1", OUT_GRIP).depends_on(&[]);
        t.boolean(
            "wheel.locked",
            "Wheel locked: omega*R_e < 0.05*dx/dt while dx/dt > 1 m/s (R_e: the MF's, or R - rho)",
            |m: &Self, _| m.wheel_locked(),
        )
        .depends_on(&[]);
        // Calculated parameters.
        let calc: [(&str, &str, &str, Get); 5] = [
            ("drive.ratioInUse", "1", "Overall gear ratio i in use", |m, _| m.d.ph.i),
            (
                "drive.stiffness",
                "N.m/rad",
                "Series drive-line stiffness at the wheel k_D = 1/(1/k_HP + 1/(k_S i^2))",
                |m, _| m.d.ph.kd,
            ),
            (
                "drive.damping",
                "N.m.s/rad",
                "Series drive-line damping at the wheel b_D = 1/(1/b_HP + 1/(b_S i^2))",
                |m, _| m.d.ph.bd,
            ),
            ("suspension.freeLength", "m", "Suspension free length l0 = M0 g / k0 (static equilibrium)", |m, _| {
                m.d.ph.l0
            }),
            ("tyre.staticLoad", "N", "Static wheel load (M0 + MK) g", |m, _| m.d.weight),
        ];
        for (name, unit, text, get) in calc {
            let b = t.real(name, text, unit, get).calculated_parameter();
            if name.starts_with("drive.") {
                // They follow the tunable gear.
                b.tunable();
            }
        }
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 2.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "MIS-2 after Misun (1990; docs/mis2.md): one wheel with its share of a 4x2 truck moving forward at \
         variable speed over a fixed road. States: forward position and speed, body and wheel vertical, wheel and \
         engine rotation, tangential tyre deflection. The contact point is the road point nearest to the wheel centre \
         (searched from the circular-wheel envelope table), which keeps the model energy-conserving; the radial force \
         is unilateral, the tangential spring is limited by friction; the drive line has the engine inertia, the \
         clutch shaft, the gear ratio and the half-axle in series. With road.source = inputs, road.z is the height \
         at road.previewX = x + R, the wheel's leading edge. Fixed-step RK4 with internal step solver.step."
    }

    /// A gear, ratio, friction, μ_s or rolling-resistance change while stepping: checked now,
    /// applied at the next step ([`Mis2::apply_tunables`]). A road parameter: checked now
    /// against the road in use ([`RoadConfig::check_change`], then the model's own rules; a
    /// refused one is restored to its last accepted value), applied at the next step ahead of
    /// the wheel ([`Mis2::apply_road_change`]).
    fn tunable_changed(&mut self) -> Result<(), String> {
        if self.cfg != self.road_accepted {
            let ok = if self.custom.is_some() {
                Err("road.* cannot change while stepping: the road is the one given in Rust (set_profile)".to_string())
            } else {
                self.cfg.check_change(&self.road_accepted).and_then(|_| self.check())
            };
            if let Err(e) = ok {
                self.cfg = self.road_accepted.clone();
                return Err(e);
            }
            self.road_accepted = self.cfg.clone();
        }
        self.check()
    }

    /// fmi2SetupExperiment's stopTime (when defined) is the planned stop time of
    /// [`Mis2::set_stop_time`]: fmi2ExitInitializationMode then refuses a road grid that the
    /// run would leave, naming `road.grid.length` and the length it needs.
    fn setup_experiment(&mut self, _start: f64, stop: Option<f64>) {
        self.set_stop_time(stop);
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.check()?;
        let ratio = Self::ratio_of(&self.p, &self.pi, self.gear_cmd);
        let mut ph = Phys::of(&self.p, ratio);
        let (road, scale) = self.build_road(&self.cfg)?;
        ph.mu *= scale;
        ph.declutched = self.declutched;
        let mf = self.build_mf(&self.pi, &self.pm, self.mf_law, &self.tyre_file, scale)?;
        self.check_grid_covers_run(&road, start_time, mf.is_some())?;
        self.d = Derived {
            p: self.p,
            pi: self.pi,
            cfg: self.cfg.clone(),
            ph,
            weight: (self.p[M0] + self.p[MK]) * G,
            mf,
            pm: self.pm,
            mf_law: self.mf_law,
            tyre_file: self.tyre_file.clone(),
            mu_scale: scale,
            gear_cmd: self.gear_cmd,
        };
        let y = self.equilibrium(&ph, &road, self.p[X0])?;
        self.retune = false;
        self.road_changes.clear();
        self.road_retune = false;
        self.road_accepted = self.cfg.clone();
        self.road = road;
        self.y = y;
        self.time = start_time;
        self.guess_x = self.p[X0];
        self.dirty = false;
        self.compute_outputs()
    }

    /// Advances by `h` in n = max(1, ⌈h/solver.step − 1e-9⌉) RK4 steps of
    /// exactly h/n with the inputs held; source `inputs` first stores road.z
    /// as the height at road.previewX.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        crate::model::check_step(self.dirty, h)?;
        if self.retune {
            self.apply_tunables()?;
        }
        if self.road_retune {
            self.apply_road_change(h)?;
        }
        let road_z = self.io[IN_ROAD_Z];
        if !road_z.is_finite() {
            return Err(format!("road.z = {road_z} m is not finite"));
        }
        let sub = crate::model::SubSteps::new(h, self.d.p[STEP], self.d.pi[MAXSUB])?;
        if self.road.received.is_some() {
            let xp = self.preview_x();
            Arc::make_mut(&mut self.road).ingest(xp, road_z);
        }
        let dt = sub.dt;
        let (te, tb) = (self.io[IN_ENGINE], self.io[IN_BRAKE]);
        let ph = self.d.ph;
        let shape = self.current_shape();
        self.mf_shape = shape;
        let mf = self.d.mf.as_deref().zip(shape.as_ref());
        let road = &*self.road;
        let guess = self.guess_x;
        for k in 0..sub.taken {
            let mut clamp = false;
            let mut f = |_t: f64, y: &[f64; NS], dy: &mut [f64; NS]| {
                let e = eval(&ph, road, guess, y, te, tb, mf);
                clamp |= e.sliding || !e.in_contact;
                *dy = e.dy;
            };
            rk4_step(&mut self.y, t + k as f64 * dt, dt, &mut f);
            if let Some((tyre, sh)) = mf {
                // Transient slip: u limited as in the tyre layer (mis2/mf_contact.rs).
                let e = eval(&ph, road, guess, &self.y, te, tb, None);
                let vx = self.y[VX] * e.ny - self.y[VYK] * e.nx;
                tyre.limit(sh, e.fr, vx, self.y[WK], self.y[VX], &mut self.y[U]);
            } else if clamp {
                // Consistent clamp of u: |k_T u| <= mu F_R (u = 0 off the road).
                let e = eval(&ph, road, guess, &self.y, te, tb, None);
                let lim = if e.in_contact { ph.mu * e.fr / ph.kt } else { 0.0 };
                self.y[U] = self.y[U].clamp(-lim, lim);
            }
        }
        let end = sub.end(t);
        if self.d.mf.is_some() && self.road.env.is_some() && self.y[X] + self.d.ph.r > self.road.grid.x_end() {
            return Err(format!(
                "the wheel left the road grid at x = {:.3} m (t = {end} s): the grid ends at {:.3} m; raise road.grid.length",
                self.y[X],
                self.road.grid.x_end()
            ));
        }
        if let Some(i) = self.y.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "the state became non-finite (state {i}) in the step from t = {t} s to {end} s; check the parameters and solver.step"
            ));
        }
        self.time = end;
        self.compute_outputs()?;
        Ok(sub.outcome(end))
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        crate::model::save_params(w, &self.p, &self.d.p, &self.pi, &self.d.pi);
        self.cfg.save(w);
        self.d.cfg.save(w);
        for i in [IN_ENGINE, IN_BRAKE, IN_ROAD_Z] {
            w.f64(self.io[i]);
        }
        w.f64(self.time);
        w.f64s(&self.y);
        w.bool(self.dirty);
        w.bool(self.retune);
        w.f64(self.guess_x);
        w.bool(self.custom.is_some());
        match self.road.received {
            Some((xr, zr)) => {
                w.bool(true);
                w.f64(self.road.grid.prof.x0);
                w.f64(self.road.grid.prof.dx);
                w.f64s(&self.road.grid.prof.left);
                w.f64(xr);
                w.f64(zr);
            }
            None => w.bool(false),
        }
        w.f64s(&self.pm);
        w.f64s(&self.d.pm);
        w.i32(self.mf_law);
        w.i32(self.d.mf_law);
        w.str(&self.tyre_file);
        w.str(&self.d.tyre_file);
        w.bool(self.declutched);
        w.i32(self.gear_cmd);
        w.i32(self.d.gear_cmd);
        RoadChange::save_all(&self.road_changes, w);
        w.bool(self.road_retune);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut m = self.clone();
        m.load_inner(r)?;
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

pub mod mf_contact;
#[cfg(test)]
mod tests;
