//! The car's parameters: one row per Real parameter (name, unit, default, bounds, text; the rows make
//! Car.fmu's variable table and are checked at set and at initialization), the documented defaults of
//! a mid-size front-driven saloon (docs/car.md, "Defaults", gives each value's source or reason), and
//! what is derived from them ([`Vehicle`]: the corner geometry, the static loads and the spring
//! preloads that make the start a static equilibrium).

// `!(a > b)` is deliberate: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::sync::Arc;

use crate::model::param as pd;
use crate::model::Lower::{Any, Min};
use crate::model::RealParam;
use crate::solver::MIN_SOLVER_STEP;
use crate::tyre::mf::{TyreParams, TyreSide};
use crate::tyre::transient::{self, G};

type PDef = RealParam;

pub const MASS: usize = 0;
pub const IXX: usize = 1;
pub const IYY: usize = 2;
pub const IZZ: usize = 3;
pub const HCG: usize = 4;
pub const A: usize = 5;
pub const B: usize = 6;
pub const TRACK: usize = 7;
pub const WMASS: usize = 8;
pub const WINERTIA: usize = 9;
pub const KF: usize = 10;
pub const KR: usize = 11;
pub const CF: usize = 12;
pub const CR: usize = 13;
pub const KBUMP: usize = 14;
pub const BUMP_C: usize = 15;
pub const BUMP_R: usize = 16;
pub const ARB_F: usize = 17;
pub const ARB_R: usize = 18;
pub const RC_F: usize = 19;
pub const RC_R: usize = 20;
pub const STEER_RATIO: usize = 21;
pub const ACKERMANN: usize = 22;
pub const BRAKE_GAIN: usize = 23;
pub const BRAKE_FRONT: usize = 24;
pub const BRAKE_TAU: usize = 25;
pub const FINAL: usize = 26;
pub const EFF: usize = 27;
pub const GEAR1: usize = 28;
pub const REVERSE: usize = 34;
pub const DRAG: usize = 35;
pub const ZETA: usize = 36;
pub const V0: usize = 37;
pub const X0: usize = 38;
pub const Y0: usize = 39;
pub const YAW0: usize = 40;
pub const STEP: usize = 41;
pub const NP: usize = 42;

/// Number of forward gears.
pub const GEARS: usize = 6;

const fn gear(name: &'static str, ratio: f64, text: &'static str) -> PDef {
    pd(name, "1", ratio, Min(0.05), text)
}

/// The Real parameters, in the order of the indices above.
pub const PARAMS: [PDef; NP] = [
    pd("body.mass", "kg", 1400.0, Min(1.0), "Sprung mass m_s (chassis with everything on the springs)"),
    pd("body.Ixx", "kg.m2", 550.0, Min(1.0), "Roll moment of inertia of the sprung mass about its centre of gravity"),
    pd("body.Iyy", "kg.m2", 2300.0, Min(1.0), "Pitch moment of inertia of the sprung mass about its centre of gravity"),
    pd("body.Izz", "kg.m2", 2600.0, Min(1.0), "Yaw moment of inertia of the sprung mass about its centre of gravity"),
    pd(
        "body.cgHeight",
        "m",
        0.55,
        Min(0.05),
        "Height of the sprung mass's centre of gravity above flat ground at rest",
    ),
    pd("geometry.a", "m", 1.1, Min(0.05), "Distance from the car's centre of gravity (all masses) to the front axle"),
    pd("geometry.b", "m", 1.6, Min(0.05), "Distance from the car's centre of gravity (all masses) to the rear axle"),
    pd("geometry.trackWidth", "m", 1.55, Min(0.1), "Track width (front and rear), between the wheel centres"),
    pd("wheel.mass", "kg", 40.0, Min(0.1), "Unsprung mass of one corner (wheel, tyre, hub, brake, share of the links)"),
    pd(
        "wheel.inertia",
        "kg.m2",
        1.2,
        Min(0.01),
        "Spin inertia of one wheel (with brake disc and its share of the drive line)",
    ),
    pd(
        "suspension.front.stiffness",
        "N/m",
        30_000.0,
        Min(100.0),
        "Front spring rate at the wheel (ride rate without the tyre)",
    ),
    pd("suspension.rear.stiffness", "N/m", 25_000.0, Min(100.0), "Rear spring rate at the wheel"),
    pd("suspension.front.damping", "N.s/m", 2200.0, Min(0.0), "Front damper rate at the wheel (linear)"),
    pd("suspension.rear.damping", "N.s/m", 1700.0, Min(0.0), "Rear damper rate at the wheel (linear)"),
    pd("suspension.bumpStop.stiffness", "N/m", 200_000.0, Min(0.0), "Rate of the bump and rebound stops at the wheel"),
    pd(
        "suspension.bumpStop.compression",
        "m",
        0.07,
        Min(1e-3),
        "Free wheel travel in compression from the static position to the bump stop",
    ),
    pd(
        "suspension.bumpStop.rebound",
        "m",
        0.08,
        Min(1e-3),
        "Free wheel travel in rebound from the static position to the rebound stop",
    ),
    pd("antiRollBar.front", "N.m/rad", 25_000.0, Min(0.0), "Roll stiffness of the front anti-roll bar"),
    pd("antiRollBar.rear", "N.m/rad", 10_000.0, Min(0.0), "Roll stiffness of the rear anti-roll bar"),
    pd(
        "suspension.front.rollCentreHeight",
        "m",
        0.05,
        Any,
        "Height of the front roll centre above the ground (lateral forces reach the chassis there)",
    ),
    pd("suspension.rear.rollCentreHeight", "m", 0.10, Any, "Height of the rear roll centre above the ground"),
    PDef {
        max: Some(100.0),
        ..pd(
            "steering.ratio",
            "1",
            15.5,
            Min(1.0),
            "Steering ratio: steering-wheel angle / mean front road-wheel angle",
        )
    },
    PDef {
        max: Some(1.0),
        ..pd("steering.ackermann", "1", 1.0, Min(0.0), "Share of Ackermann steering (0: parallel, 1: full Ackermann)")
    },
    pd("brake.gain", "N.m/Pa", 5e-4, Min(0.0), "Brake torque of the four wheels together per brake pressure"),
    PDef {
        max: Some(1.0),
        ..pd("brake.frontShare", "1", 0.7, Min(0.0), "Share of the brake torque on the front axle")
    },
    PDef {
        max: Some(0.1),
        ..pd(
            "brake.holdTime",
            "s",
            1e-3,
            Min(1e-5),
            "Time constant of the brakes' static friction (a braked wheel near rest stops within a few of it)",
        )
    },
    pd("powertrain.finalDrive", "1", 3.7, Min(0.1), "Final drive ratio"),
    PDef {
        max: Some(1.0),
        ..pd("powertrain.efficiency", "1", 0.92, Min(0.01), "Efficiency of gearbox and final drive")
    },
    gear("powertrain.gear1", 3.5, "Ratio of gear 1"),
    gear("powertrain.gear2", 2.1, "Ratio of gear 2"),
    gear("powertrain.gear3", 1.4, "Ratio of gear 3"),
    gear("powertrain.gear4", 1.05, "Ratio of gear 4"),
    gear("powertrain.gear5", 0.85, "Ratio of gear 5"),
    gear("powertrain.gear6", 0.7, "Ratio of gear 6"),
    gear("powertrain.reverse", 3.3, "Ratio of the reverse gear (gear = -1 turns the wheels backwards)"),
    pd("aero.dragFactor", "kg/m", 0.396, Min(0.0), "Aerodynamic drag factor rho C_d A / 2 (drag force = factor * V^2)"),
    pd(
        "tyre.lowSpeedDampingRatio",
        "1",
        transient::DEFAULT_DAMPING_RATIO,
        Min(0.0),
        "Damping ratio of the tyres' low-speed damping below VXLOW",
    ),
    PDef {
        display: Some("km/h"),
        ..pd("initial.speed", "m/s", 0.0, Any, "Forward speed at the start (wheels rolling freely, tyres without slip)")
    },
    pd("initial.x", "m", 0.0, Any, "World x of the centre of gravity at the start (on a road plan: its station s along the plan)"),
    pd("initial.y", "m", 0.0, Any, "World y of the centre of gravity at the start (on a road plan: its offset from the lane centre, positive to the left)"),
    pd("initial.yaw", "rad", 0.0, Any, "Heading (yaw) at the start, from world x towards world y (on a road plan: relative to the plan's heading at the start station)"),
    PDef {
        min: Some(MIN_SOLVER_STEP),
        max: Some(0.01),
        ..pd("solver.step", "s", 1e-4, Any, "Internal fixed integration step (RK4); at least 1e-6 s")
    },
];

/// Wheel names, in the order used everywhere in the car: front left, front right, rear left, rear right.
pub const WHEELS: [&str; 4] = ["frontLeft", "frontRight", "rearLeft", "rearRight"];

/// Everything derived from the parameters that the equations use.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub ms: f64,
    pub mu: f64,
    /// Mass in the chassis x–y directions: m_s + 4 m_u.
    pub m_xy: f64,
    pub inertia: [f64; 3],
    pub h_cg: f64,
    pub wheelbase: f64,
    pub track: f64,
    /// Distance from the sprung CG to the car's CG along x (+ forward) [m].
    pub x_s: f64,
    /// Wheel-centre point of each corner in the chassis frame at rest [m] (origin: sprung CG).
    pub corner: [[f64; 3]; 4],
    /// Roll-centre height above the ground of each corner's axle [m].
    pub h_rc: [f64; 4],
    pub k: [f64; 4],
    pub c: [f64; 4],
    /// Spring preload at the static position [N] (the sprung mass's share).
    pub f0: [f64; 4],
    /// Static tyre loads [N].
    pub fz0: [f64; 4],
    /// Anti-roll bar roll stiffness of each corner's axle [N·m/rad].
    pub arb: [f64; 2],
    pub k_bump: f64,
    pub bump_c: f64,
    pub bump_r: f64,
    pub wheel_inertia: f64,
    pub steer_ratio: f64,
    pub ackermann: f64,
    /// Brake torque per pressure of each wheel [N·m/Pa].
    pub brake: [f64; 4],
    pub brake_tau: f64,
    /// Wheels driven by the open differential (true: driven).
    pub driven: [bool; 4],
    pub gears: [f64; GEARS],
    pub reverse: f64,
    pub final_drive: f64,
    pub efficiency: f64,
    pub drag: f64,
    pub zeta: f64,
    pub tyre: Arc<TyreParams>,
    /// +1 where the wheel is mounted on the file's TYRESIDE, −1 where it is mirrored.
    pub mirror: [f64; 4],
    /// C_z of the tyre [N/m].
    pub cz: f64,
}

/// 1 for a left wheel, −1 for a right one.
pub const fn side(i: usize) -> f64 {
    if i.is_multiple_of(2) {
        1.0
    } else {
        -1.0
    }
}

impl Vehicle {
    /// The derived vehicle of parameters `p` (each already checked against its row), the driven axle
    /// (`rear_driven`) and the tyre. Checks the rules across parameters.
    ///
    /// Geometry (chassis frame: x forward, y left, z up, origin the sprung CG): `geometry.a`, `b` place
    /// the car's CG (all masses); the unsprung masses sit at the axles, so the sprung CG lies
    /// x_s = 2 m_u (b − a) / m_s ahead of it, and the corners at x = a − x_s (front), −(b + x_s) (rear),
    /// y = ±w/2. Static loads: per front wheel F_z0 = m g b / (2L), per rear wheel m g a / (2L)
    /// (m = m_s + 4 m_u, L = a + b); the springs carry F_z0 − m_u g (their preload), the tyres deflect
    /// ρ0 = F_z0 / C_z, so the wheel centres sit at R0 − ρ0 and the corner points at z = R0 − ρ0 − h_cg.
    pub fn new(p: &[f64; super::params::NP], rear_driven: bool, tyre: Arc<TyreParams>) -> Result<Vehicle, String> {
        let (ms, mu) = (p[MASS], p[WMASS]);
        let m = ms + 4.0 * mu;
        let (a, b, w) = (p[A], p[B], p[TRACK]);
        let l = a + b;
        let x_s = 2.0 * mu * (b - a) / ms;
        let cz = tyre.vertical_stiffness * tyre.lcz;
        if !(cz > 0.0) {
            return Err(format!("the tyre's VERTICAL_STIFFNESS * LCZ = {cz} N/m must be > 0"));
        }
        let r0 = tyre.unloaded_radius;
        let fz_f = m * G * b / (2.0 * l);
        let fz_r = m * G * a / (2.0 * l);
        let mut corner = [[0.0; 3]; 4];
        let mut fz0 = [0.0; 4];
        let mut f0 = [0.0; 4];
        for i in 0..4 {
            let front = i < 2;
            let fz = if front { fz_f } else { fz_r };
            fz0[i] = fz;
            f0[i] = fz - mu * G;
            if !(f0[i] > 0.0) {
                return Err(format!(
                    "wheel.mass = {mu} kg is too large for body.mass = {ms} kg: the {} spring would carry {} N (it must carry a part of the chassis)",
                    WHEELS[i], f0[i]
                ));
            }
            let rho0 = fz / cz;
            let x = if front { a - x_s } else { -(b + x_s) };
            corner[i] = [x, side(i) * 0.5 * w, r0 - rho0 - p[HCG]];
        }
        let h_rc = [p[RC_F], p[RC_F], p[RC_R], p[RC_R]];
        for (i, h) in h_rc.iter().enumerate() {
            if !(*h < p[HCG]) {
                return Err(format!(
                    "suspension.{}.rollCentreHeight = {h} m must be below body.cgHeight = {} m",
                    if i < 2 { "front" } else { "rear" },
                    p[HCG]
                ));
            }
        }
        let bf = p[BRAKE_GAIN] * p[BRAKE_FRONT] / 2.0;
        let br = p[BRAKE_GAIN] * (1.0 - p[BRAKE_FRONT]) / 2.0;
        let on_file_side = |i: usize| {
            let left = i.is_multiple_of(2);
            (left && tyre.side == TyreSide::Left) || (!left && tyre.side == TyreSide::Right)
        };
        let mirror = std::array::from_fn(|i| if on_file_side(i) { 1.0 } else { -1.0 });
        Ok(Vehicle {
            ms,
            mu,
            m_xy: m,
            inertia: [p[IXX], p[IYY], p[IZZ]],
            h_cg: p[HCG],
            wheelbase: l,
            track: w,
            x_s,
            corner,
            h_rc,
            k: [p[KF], p[KF], p[KR], p[KR]],
            c: [p[CF], p[CF], p[CR], p[CR]],
            f0,
            fz0,
            arb: [p[ARB_F], p[ARB_R]],
            k_bump: p[KBUMP],
            bump_c: p[BUMP_C],
            bump_r: p[BUMP_R],
            wheel_inertia: p[WINERTIA],
            steer_ratio: p[STEER_RATIO],
            ackermann: p[ACKERMANN],
            brake: [bf, bf, br, br],
            brake_tau: p[BRAKE_TAU],
            driven: if rear_driven { [false, false, true, true] } else { [true, true, false, false] },
            gears: std::array::from_fn(|k| p[GEAR1 + k]),
            reverse: p[REVERSE],
            final_drive: p[FINAL],
            efficiency: p[EFF],
            drag: p[DRAG],
            zeta: p[ZETA],
            tyre,
            mirror,
            cz,
        })
    }

    /// Total mass m_s + 4 m_u [kg].
    pub fn mass(&self) -> f64 {
        self.m_xy
    }

    /// The ratio of gear `g` from the gearbox input to its output (−1: reverse, negative; 0: neutral).
    pub fn gear_ratio(&self, g: i32) -> f64 {
        match g {
            -1 => -self.reverse,
            1..=6 => self.gears[(g - 1) as usize],
            _ => 0.0,
        }
    }
}
