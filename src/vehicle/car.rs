//! Car: a two-track passenger car with four MF tyres on a 3-D road (docs/car.md), as Car.fmu.
//!
//! A rigid chassis in 6 DOF (x, y, z, roll, pitch, yaw), four wheels with suspension travel (spring,
//! damper, bump and rebound stops) and spin, anti-roll bars front and rear, steering (steering-wheel
//! angle → road-wheel angles by a ratio, with Ackermann), brakes (one pressure, front/rear split),
//! powertrain (engine torque, six gears and reverse, final drive, open differential on the driven
//! axle) and four MF 5.2 tyres with transient slip ([`crate::tyre::transient`]; the built-in car tyre
//! 245/40 R18 by default). The equations are in [`dynamics`], the parameters and their defaults (a
//! mid-size front-driven saloon) in [`params`].
//!
//! The ground (`road.track`, [`Car::terrain`]): `flat`, a horizontal pad (μ_s =
//! road.surface.frictionScale); `straight`, the road source's two-track profile laid along world x
//! ([`crate::road::terrain::StraightRoad`], the `road.*` parameters of [`crate::road::source`]);
//! `c1` or a road-plan CSV file relative to the FMU's resources folder
//! ([`crate::road::track::TrackTerrain`]: the plan's superelevation with the road source's profile
//! along s under it, smooth when `road.source` is not a road; the car starts on the lane centre at
//! station `initial.x`); or `inputs`, the importer's per-wheel road height, height rate and μ_s (the per-wheel contact
//! positions are outputs for it to look them up).
//!
//! Integration: fixed-step classical RK4 ([`crate::solver::rk4_step`]) of the 32 states with internal
//! step `solver.step`; n = ⌈h/solver.step⌉ equal sub-steps land exactly on the communication point;
//! the inputs are held over a communication step. Before each sub-step the tyres' contact deflections
//! are limited to the elastic range ([`transient::limit_state`]) and their peak slips refreshed when
//! the load moved by more than [`dynamics::SHAPE_LOAD_TOLERANCE`] FNOMIN.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod dynamics;
pub mod params;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::tyre_state::{load_tyre, save_tyre};
use crate::model::{
    Context, DefaultExperiment, EnumType, Model, StateReader, StateWriter, StepOutcome, Table, Variability,
};
use crate::road::source::{self, HasRoad, RoadConfig};
use crate::road::terrain::{FlatPad, StraightRoad, Terrain};
use crate::road::track::{load_plan, TrackTerrain};
use crate::solver::{rk4_step, DEFAULT_MAX_SUB_STEPS};
use crate::tyre::mf::{steady_state, SlipInput, TyreParams};
use crate::tyre::transient::{self, Shape, WheelInput};

use dynamics::{rhs, Aux, Controls, Ground, IDEFL, IOMEGA, IROLL, IU, IX, IZW, NX};
use params::{Vehicle, NP, PARAMS, WHEELS};

/// `powertrain.drivenAxle`.
pub static DRIVEN_AXLE: EnumType = EnumType {
    name: "DrivenAxle",
    description: "Axle driven through the open differential",
    items: &[("front", "Front-wheel drive"), ("rear", "Rear-wheel drive")],
};

const AXLE: usize = 0;
const MAXSUB: usize = 1;
const NPI: usize = 2;
const PI_DEFAULT: [i32; NPI] = [1, DEFAULT_MAX_SUB_STEPS];

/// The `road.track` choices.
pub const TRACK_CHOICES: &str =
    "flat, straight, inputs, c1 or a road-plan CSV file (relative to the FMU's resources folder)";

// Slots: inputs, then outputs.
const SW: usize = 0;
const TE: usize = 1;
const PB: usize = 2;
const RZ: usize = 3;
const RZD: usize = 7;
const RMU: usize = 11;
const OUT: usize = 15;
const CH_NAMES: [(&str, &str, &str); 19] = [
    ("chassis.x", "m", "World x of the sprung mass's centre of gravity"),
    ("chassis.y", "m", "World y of the sprung mass's centre of gravity"),
    ("chassis.z", "m", "World z (height) of the sprung mass's centre of gravity"),
    ("chassis.roll", "rad", "Roll angle phi (positive: right side down)"),
    ("chassis.pitch", "rad", "Pitch angle theta (positive: nose down)"),
    ("chassis.yaw", "rad", "Yaw angle psi (heading, from world x towards world y)"),
    ("chassis.vx", "m/s", "Forward velocity u of the centre of gravity (chassis frame)"),
    ("chassis.vy", "m/s", "Lateral velocity v of the centre of gravity (chassis frame, to the left)"),
    ("chassis.vz", "m/s", "Vertical velocity w of the centre of gravity (chassis frame, up)"),
    ("chassis.rollRate", "rad/s", "Roll rate p (chassis frame)"),
    ("chassis.pitchRate", "rad/s", "Pitch rate q (chassis frame)"),
    ("chassis.yawRate", "rad/s", "Yaw rate r (chassis frame)"),
    ("chassis.ax", "m/s2", "Longitudinal acceleration of the centre of gravity (chassis frame, without gravity)"),
    ("chassis.ay", "m/s2", "Lateral acceleration of the centre of gravity (chassis frame, without gravity)"),
    ("chassis.az", "m/s2", "Vertical acceleration of the centre of gravity (chassis frame, without gravity)"),
    ("chassis.speed", "m/s", "Speed of the centre of gravity in the ground plane"),
    ("road.s", "m", "Station of the centre of gravity along the road (x on the pad)"),
    ("road.n", "m", "Lateral offset of the centre of gravity from the road's reference line, positive to the left"),
    ("powertrain.engineSpeed", "rad/s", "Engine speed: mean driven-wheel spin times gear and final-drive ratios"),
];
const NCH: usize = 19;
const WOUT: usize = OUT + NCH;
const W_NAMES: [(&str, &str, &str); 13] = [
    ("Fx", "N", "Longitudinal tyre force (along the wheel heading in the road plane)"),
    ("Fy", "N", "Lateral tyre force (across the wheel heading, to the left)"),
    ("Fz", "N", "Vertical tyre load (along the road normal, >= 0)"),
    ("kappa", "1", "Longitudinal slip entering the Magic Formula (relaxed)"),
    ("alpha", "rad", "Slip angle entering the Magic Formula (relaxed)"),
    ("Re", "m", "Effective rolling radius at the load"),
    ("omega", "rad/s", "Wheel spin (positive rolling forward)"),
    ("travel", "m", "Suspension travel from the static position (compression positive)"),
    ("steer", "rad", "Road-wheel steer angle"),
    ("contact.x", "m", "World x of the contact point"),
    ("contact.y", "m", "World y of the contact point"),
    ("contact.s", "m", "Station of the contact point along the road"),
    ("contact.n", "m", "Lateral offset of the contact point from the road's reference line"),
];
const NW: usize = 13;
const NSLOT: usize = WOUT + 4 * NW;

/// What was built at initialization from the parameters.
#[derive(Clone, Debug)]
struct Derived {
    p: [f64; NP],
    pi: [i32; NPI],
    track: String,
    tyre_file: String,
    road: RoadConfig,
    vehicle: Vehicle,
    /// None: the road comes from the inputs.
    terrain: Option<Arc<dyn Terrain>>,
    /// On a road plan: the start pose (x, y, heading) and station of the CG, from `initial.*`.
    start: Option<Start>,
}

/// Where the car starts on a road plan (module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Start {
    x: f64,
    y: f64,
    yaw: f64,
    s: f64,
}

/// The car (module documentation).
#[derive(Clone, Debug)]
pub struct Car {
    p: [f64; NP],
    pi: [i32; NPI],
    track: String,
    tyre_file: String,
    road: RoadConfig,
    resource_dir: Option<PathBuf>,
    io: [f64; NSLOT],
    gear: i32,
    time: f64,
    y: [f64; NX],
    /// Station hints of the four contact points and of the CG.
    hints: [f64; 5],
    shapes: [Shape; 4],
    dirty: bool,
    d: Derived,
}

impl Default for Car {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

/// The tyre of `tyre.file`: empty = the built-in car tyre 245/40 R18; a relative path against `resource_dir`.
pub fn read_tyre(file: &str, resource_dir: Option<&Path>) -> Result<TyreParams, String> {
    if file.is_empty() {
        return Ok(TyreParams::builtin_car());
    }
    crate::vehicle::tyre_fmu::read_tyre(file, resource_dir)
}

fn static_shape(v: &Vehicle, fz: f64) -> Shape {
    Shape::new(
        &v.tyre,
        &WheelInput {
            vx: 0.0,
            vy: 0.0,
            omega: 0.0,
            gamma: 0.0,
            fz,
            lambda_mu_x: 1.0,
            lambda_mu_y: 1.0,
            damping_ratio: v.zeta,
        },
    )
}

impl Car {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }

    /// Sets an Enumeration (item name or number) or Integer variable by name.
    pub fn set_choice(&mut self, name: &str, item: &str) -> Result<(), String> {
        Self::table().set_choice(self, name, item)
    }

    /// Sets `road.track`.
    pub fn set_track(&mut self, track: &str) {
        self.track = track.to_string();
        self.dirty = true;
    }

    /// Sets the driver's inputs.
    pub fn set_controls(&mut self, c: &Controls) {
        self.io[SW] = c.steering_wheel;
        self.io[TE] = c.engine_torque;
        self.io[PB] = c.brake_pressure;
        self.gear = c.gear;
    }

    /// The vehicle in use (after initialization).
    pub fn vehicle(&self) -> &Vehicle {
        &self.d.vehicle
    }

    /// The state (module [`dynamics`]).
    pub fn state(&self) -> &[f64; NX] {
        &self.y
    }

    /// A Real output or input by name (None if there is no such Real).
    pub fn real(&self, name: &str) -> Option<f64> {
        let t = Self::table();
        t.vars.iter().find(|v| v.name == name).and_then(|v| match v.kind {
            crate::model::Kind::Real { get, .. } => Some(get(self, v.arg)),
            _ => None,
        })
    }

    /// The linear single-track understeer gradient of the built car [rad/(m/s²)], with the tyres'
    /// aligning moments (Pacejka, Tire and Vehicle Dynamics, 2006, §1.3, the single-track model with
    /// the pneumatic trails t_f, t_r): the axle forces balance the yaw moment,
    /// F_yf (a − t_f) = F_yr (b + t_r), F_yf + F_yr = m a_y, and the slip angles α = F_y / C give
    ///
    /// ```text
    /// δ − L/R = K a_y,   K = m [(b + t_r)/C_f − (a − t_f)/C_r] / (L + t_r − t_f)
    /// ```
    ///
    /// (t = 0 gives the textbook m_f/C_f − m_r/C_r). C_f, C_r = 2 |∂F_y/∂α| the axle cornering
    /// stiffnesses and t = −(∂M_z/∂α)/(∂F_y/∂α) the trails, at zero slip and the static wheel loads,
    /// camber 0 and no roll steer (the kinematics chosen here), a, b the car's CG distances.
    pub fn linear_understeer_gradient(&self) -> f64 {
        let v = &self.d.vehicle;
        let m = v.mass();
        let (cf, tf) = cornering_stiffness_and_trail(&v.tyre, v.fz0[0]);
        let (cr, tr) = cornering_stiffness_and_trail(&v.tyre, v.fz0[2]);
        let (a, b) = (self.d.p[params::A], self.d.p[params::B]);
        let l = a + b;
        m * ((b + tr) / (2.0 * cf) - (a - tf) / (2.0 * cr)) / (l + tr - tf)
    }

    /// The ground of `road.track`: the flat pad, the straight road of the road source, or a road plan
    /// (`c1` or a plan CSV file, relative to `resource_dir`) with the road source's profile under it
    /// ([`TrackTerrain`]; smooth when `road.source` is not a road), the car's track width as the
    /// profile's track spacing. `inputs` is not a terrain (the caller handles it).
    pub fn terrain(&self, resource_dir: Option<&Path>) -> Result<Arc<dyn Terrain>, String> {
        Ok(self.ground_of(resource_dir)?.0)
    }

    /// [`Car::terrain`] and, on a road plan, the start pose: `initial.x` is the station s_0 of the
    /// CG along the plan [m], `initial.y` its offset from the lane centre n_c [m], `initial.yaw` its
    /// heading relative to the plan's heading ψ(s_0) [rad]:
    ///
    /// ```text
    /// (X_0, Y_0) = r(s_0) + (n_c + y_0) N(s_0),   ψ_0 = ψ(s_0) + yaw_0,   N = (−sin ψ, cos ψ)
    /// ```
    fn ground_of(&self, resource_dir: Option<&Path>) -> Result<(Arc<dyn Terrain>, Option<Start>), String> {
        match self.track.as_str() {
            "flat" => Ok((Arc::new(FlatPad { z: 0.0, mu_scale: self.road.surface.friction_scale }), None)),
            "straight" => {
                let road = self.road.build(resource_dir)?.ok_or_else(|| {
                    "road.track = \"straight\" lays the road source's profile along x: set road.source to iso8608, surface or file (it is inputs)".to_string()
                })?;
                Ok((Arc::new(StraightRoad::new(road, self.p[params::TRACK])?), None))
            }
            other => {
                let plan = load_plan(other, resource_dir)
                    .map_err(|e| format!("road.track = \"{other}\" is not a track ({e}): give {TRACK_CHOICES}"))?;
                let road = self.road.build(resource_dir)?;
                let terrain = TrackTerrain::new(Arc::new(plan), road, self.p[params::TRACK])
                    .map_err(|e| format!("road.track = \"{other}\": {e}"))?;
                let s0 = self.p[params::X0];
                let st = terrain.plan().at(s0);
                let (x, y) = st.offset(terrain.lane_centre() + self.p[params::Y0]);
                let start = Start { x, y, yaw: st.psi + self.p[params::YAW0], s: s0 };
                Ok((Arc::new(terrain), Some(start)))
            }
        }
    }

    fn check(&self) -> Result<(), String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(self.p[k])?;
        }
        if !DRIVEN_AXLE.contains(self.pi[AXLE]) {
            return Err(format!("powertrain.drivenAxle = {} is not an item of {}", self.pi[AXLE], DRIVEN_AXLE.name));
        }
        crate::model::check_max_sub_steps(self.pi[MAXSUB])?;
        Ok(())
    }

    fn build(&self, tyre: Option<TyreParams>) -> Result<Derived, String> {
        let tyre = match tyre {
            Some(t) => t,
            None => read_tyre(&self.tyre_file, self.resource_dir.as_deref())?,
        };
        let vehicle = Vehicle::new(&self.p, self.pi[AXLE] == 2, Arc::new(tyre))?;
        let (terrain, start) = if self.track == "inputs" {
            (None, None)
        } else {
            let (t, start) = self.ground_of(self.resource_dir.as_deref())?;
            (Some(t), start)
        };
        Ok(Derived {
            p: self.p,
            pi: self.pi,
            track: self.track.clone(),
            tyre_file: self.tyre_file.clone(),
            road: self.road.clone(),
            vehicle,
            terrain,
            start,
        })
    }

    fn controls(&self) -> Controls {
        Controls {
            steering_wheel: self.io[SW],
            engine_torque: self.io[TE],
            brake_pressure: self.io[PB],
            gear: self.gear,
        }
    }

    fn ground(&self, t0: f64) -> Ground<'_> {
        match &self.d.terrain {
            Some(t) => Ground::Terrain(&**t),
            None => Ground::External {
                z: std::array::from_fn(|i| self.io[RZ + i]),
                rate: std::array::from_fn(|i| self.io[RZD + i]),
                mu: std::array::from_fn(|i| self.io[RMU + i]),
                t0,
            },
        }
    }

    fn hints4(&self) -> [f64; 4] {
        [self.hints[0], self.hints[1], self.hints[2], self.hints[3]]
    }

    /// One evaluation of the equations at the current state (outputs, contacts).
    fn evaluate(&self, t: f64, t0: f64) -> (Aux, [f64; NX]) {
        let mut dy = [0.0; NX];
        let aux =
            rhs(&self.d.vehicle, &self.controls(), self.ground(t0), &self.shapes, &self.hints4(), t, &self.y, &mut dy);
        (aux, dy)
    }

    /// The static state on the ground at the initial position and speed (module documentation).
    ///
    /// Each wheel centre sits at its static tyre deflection ρ_0,i = F_z0,i / C_z along the ground
    /// normal above the ground under it, Z_w,i = z_g,i + (R_0 − ρ_0,i) / n_z,i, and the chassis takes
    /// the attitude that puts every corner point on its wheel centre (zero suspension travel, the
    /// springs at their static preload). The corner heights are P_i,z = Z + r_20 c_i,x + r_21 c_i,y +
    /// r_22 c_i,z (r_2· the third row of R); the corners are symmetric (c_x = a or −b, c_y = ±w/2,
    /// c_z = R_0 − ρ_0,i − h_cg), so with d_i = Z_w,i − c_i,z (the ground's share; r_22 ≈ 1) the
    /// least-squares fit of the four heights is
    ///
    /// ```text
    /// r_21 = cos θ sin φ = mean over the axles of (d_L − d_R)/w
    /// r_20 = −sin θ      = (mean front d − mean rear d)/(a + b)
    /// Z = mean_i (Z_w,i − r_20 c_i,x − r_21 c_i,y − r_22 c_i,z)
    /// ```
    ///
    /// exact on a plane (a superelevated road); the corners' ground points move with the attitude,
    /// so the fit is repeated three times. On a flat pad it gives φ = θ = 0 exactly.
    fn initial_state(&mut self) {
        let v = self.d.vehicle.clone();
        let p = &self.d.p;
        let mut y = [0.0; NX];
        let (x0, y0, yaw, hint0) = match self.d.start {
            Some(st) => (st.x, st.y, st.yaw, st.s),
            None => (p[params::X0], p[params::Y0], p[params::YAW0], p[params::X0]),
        };
        y[IX] = x0;
        y[IX + 1] = y0;
        y[IROLL + 2] = yaw;
        y[IU] = p[params::V0];
        let r0 = v.tyre.unloaded_radius;
        let (mut roll, mut pitch) = (0.0, 0.0);
        let mut zw = [0.0; 4];
        let mut hints = [hint0; 4];
        for _ in 0..3 {
            let r = dynamics::rotation(roll, pitch, yaw);
            for i in 0..4 {
                let cr = v.corner[i];
                let rc = [0, 1].map(|k| r[k][0] * cr[0] + r[k][1] * cr[1] + r[k][2] * cr[2]);
                let (wx, wy) = (x0 + rc[0], y0 + rc[1]);
                let (zg, nz) = match &self.d.terrain {
                    Some(t) => {
                        let g = t.at(wx, wy, hint0);
                        hints[i] = g.s;
                        (g.z, g.normal()[2])
                    }
                    None => {
                        hints[i] = wx;
                        (self.io[RZ + i], 1.0)
                    }
                };
                zw[i] = zg + (r0 - v.fz0[i] / v.cz) / nz;
            }
            let c = v.corner;
            let d: [f64; 4] = std::array::from_fn(|i| zw[i] - c[i][2]);
            let r21 = 0.5 * ((d[0] - d[1]) / (c[0][1] - c[1][1]) + (d[2] - d[3]) / (c[2][1] - c[3][1]));
            let r20 = (0.5 * (d[0] + d[1]) - 0.5 * (d[2] + d[3])) / (c[0][0] - c[2][0]);
            pitch = (-r20).clamp(-0.5, 0.5).asin();
            roll = (r21 / pitch.cos()).clamp(-0.5, 0.5).asin();
        }
        let r = dynamics::rotation(roll, pitch, yaw);
        let body_z = (0..4)
            .map(|i| {
                let cr = v.corner[i];
                0.25 * (zw[i] - (r[2][0] * cr[0] + r[2][1] * cr[1] + r[2][2] * cr[2]))
            })
            .sum();
        y[IX + 2] = body_z;
        y[IROLL] = roll;
        y[IROLL + 1] = pitch;
        for i in 0..4 {
            y[IZW + i] = zw[i];
            y[IOMEGA + i] = p[params::V0] / v.tyre.effective_rolling_radius(v.fz0[i]);
            self.hints[i] = hints[i];
        }
        self.hints[4] = match &self.d.terrain {
            Some(t) => t.at(x0, y0, hint0).s,
            None => x0,
        };
        self.y = y;
        self.shapes = std::array::from_fn(|i| static_shape(&v, v.fz0[i]));
    }

    fn compute_outputs(&mut self, t0: f64) {
        let (aux, _) = self.evaluate(self.time, t0);
        let y = self.y;
        let io = &mut self.io;
        io[OUT..OUT + 12].copy_from_slice(&y[..12]);
        let r = dynamics::rotation(y[IROLL], y[IROLL + 1], y[IROLL + 2]);
        let vw = [0, 1].map(|k| r[k][0] * y[IU] + r[k][1] * y[IU + 1] + r[k][2] * y[IU + 2]);
        io[OUT + 12] = aux.accel[0];
        io[OUT + 13] = aux.accel[1];
        io[OUT + 14] = aux.accel[2];
        io[OUT + 15] = vw[0].hypot(vw[1]);
        let (cs, cn) = match &self.d.terrain {
            Some(t) => {
                let g = t.at(y[IX], y[IX + 1], self.hints[4]);
                (g.s, g.n)
            }
            None => (y[IX], y[IX + 1]),
        };
        io[OUT + 16] = cs;
        io[OUT + 17] = cn;
        let v = &self.d.vehicle;
        let driven: Vec<usize> = (0..4).filter(|&i| v.driven[i]).collect();
        let mean = driven.iter().map(|&i| y[IOMEGA + i]).sum::<f64>() / driven.len() as f64;
        io[OUT + 18] = mean * v.gear_ratio(self.gear) * v.final_drive;
        for i in 0..4 {
            let b = WOUT + NW * i;
            let vals = [
                aux.fx[i],
                aux.fy[i],
                aux.fz[i],
                aux.kappa[i],
                aux.alpha[i],
                aux.re[i],
                y[IOMEGA + i],
                aux.travel[i],
                aux.steer[i],
                aux.contact_xy[i][0],
                aux.contact_xy[i][1],
                aux.ground[i].s,
                aux.ground[i].n,
            ];
            io[b..b + NW].copy_from_slice(&vals);
        }
        self.hints[4] = cs;
    }
}

/// The cornering stiffness |∂F_y/∂α| [N/rad] of one tyre and its pneumatic trail
/// t = −(∂M_z/∂α)/(∂F_y/∂α) [m] at load `fz`, zero slip and camber (central differences of the Magic
/// Formula over α = ±1e-4 rad, free rolling at 20 m/s).
pub fn cornering_stiffness_and_trail(tyre: &TyreParams, fz: f64) -> (f64, f64) {
    let d = 1e-4;
    let at = |alpha: f64| steady_state(tyre, &SlipInput { alpha, ..SlipInput::new(fz, 20.0) });
    let (p, n) = (at(d), at(-d));
    let dfy = (p.fy - n.fy) / (2.0 * d);
    let dmz = (p.mz - n.mz) / (2.0 * d);
    (dfy.abs(), -dmz / dfy)
}

fn shape_values(s: &Shape) -> [f64; 14] {
    [
        s.key[0],
        s.key[1],
        s.key[2],
        s.key[3],
        s.kappa_peak.0,
        s.kappa_peak.1,
        s.tan_alpha_peak.0,
        s.tan_alpha_peak.1,
        s.fx_zero,
        s.fy_zero,
        s.fx_peak.0,
        s.fx_peak.1,
        s.fy_peak.0,
        s.fy_peak.1,
    ]
}

fn shape_of(v: &[f64; 14]) -> Shape {
    Shape {
        key: [v[0], v[1], v[2], v[3]],
        kappa_peak: (v[4], v[5]),
        tan_alpha_peak: (v[6], v[7]),
        fx_zero: v[8],
        fy_zero: v[9],
        fx_peak: (v[10], v[11]),
        fy_peak: (v[12], v[13]),
    }
}

impl HasRoad for Car {
    fn road(&self) -> &RoadConfig {
        &self.road
    }
    fn road_mut(&mut self) -> &mut RoadConfig {
        &mut self.road
    }
    fn road_changed(&mut self) {
        self.dirty = true;
    }
}

impl Model for Car {
    const IDENTIFIER: &'static str = "Car";
    const DESCRIPTION: &'static str = "Two-track passenger car: rigid chassis in 6 DOF, suspensions, anti-roll bars, steering, brakes, powertrain and four MF tyres with transient slip on a 3-D road";
    const VERSION: &'static str = "1.0";

    fn new(ctx: &Context) -> Self {
        let p: [f64; NP] = std::array::from_fn(|k| PARAMS[k].default);
        let pi = PI_DEFAULT;
        let vehicle =
            Vehicle::new(&p, false, Arc::new(TyreParams::builtin_car())).expect("the default car is a valid car");
        let d = Derived {
            p,
            pi,
            track: "flat".into(),
            tyre_file: String::new(),
            road: RoadConfig::default(),
            vehicle: vehicle.clone(),
            terrain: Some(Arc::new(FlatPad::default())),
            start: None,
        };
        let mut m = Car {
            p,
            pi,
            track: "flat".into(),
            tyre_file: String::new(),
            road: RoadConfig::default(),
            resource_dir: ctx.resource_dir.clone(),
            io: [0.0; NSLOT],
            gear: 0,
            time: 0.0,
            y: [0.0; NX],
            hints: [0.0; 5],
            shapes: std::array::from_fn(|i| static_shape(&vehicle, vehicle.fz0[i])),
            dirty: false,
            d,
        };
        for i in 0..4 {
            m.io[RMU + i] = 1.0;
        }
        m.initial_state();
        m.compute_outputs(0.0);
        m
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        use Variability::Fixed;
        t.real_params(
            &PARAMS,
            |m: &Self, k| m.p[k],
            |m, k, v| {
                m.p[k] = v;
                m.dirty = true;
            },
        );
        let choices: [(&str, &str, &'static EnumType, usize); 1] =
            [("powertrain.drivenAxle", "Axle driven through the open differential", &DRIVEN_AXLE, AXLE)];
        t.enum_params(
            &choices,
            &PI_DEFAULT,
            |m: &Self, k| m.pi[k],
            |m, k, v| {
                m.pi[k] = v;
                m.dirty = true;
            },
        );
        t.max_sub_steps(
            |m: &Self, _| m.pi[MAXSUB],
            |m, _, v| {
                m.pi[MAXSUB] = v;
                m.dirty = true;
            },
        );
        t.string(
            "road.track",
            "Ground under the car: flat (a horizontal pad, mu_s = road.surface.frictionScale), straight (the road source's two tracks along world x, road.*), inputs (per-wheel road height, rate and mu_s inputs), c1 (the built-in 2500 m road plan) or a road-plan CSV file relative to the FMU's resources folder (the plan's superelevation with the road source's profile along s under it, smooth when road.source = inputs; the car starts on the lane centre at station initial.x)",
            |m: &Self, _| m.track.clone(),
        )
        .parameter(Fixed)
        .start_str("flat", |m, _, v| m.set_track(v));
        t.string(
            "tyre.file",
            "MF-Tyre property file (.tir) of the four tyres, absolute or relative to the FMU's resources folder; empty: the built-in car tyre 245/40 R18",
            |m: &Self, _| m.tyre_file.clone(),
        )
        .parameter(Fixed)
        .start_str("", |m, _, v| {
            m.tyre_file = v.to_string();
            m.dirty = true;
        });
        source::add_parameters(&mut t);
        // Inputs.
        t.real_slot("driver.steeringWheelAngle", "Steering-wheel angle (positive turns left)", "rad", SW)
            .input_slot(0.0)
            .display_unit("deg");
        t.real_slot("powertrain.engineTorque", "Engine torque at the gearbox input", "N.m", TE).input_slot(0.0);
        t.real_slot("brake.pressure", "Brake pressure (negative counts as 0)", "Pa", PB)
            .input_slot(0.0)
            .display_unit("bar");
        t.integer("powertrain.gear", "Gear: -1 reverse, 0 neutral, 1 to 6", |m: &Self, _| m.gear)
            .input_int(0, |m, _, v| m.gear = v)
            .int_range(-1, 6);
        for (i, w) in WHEELS.iter().enumerate() {
            t.real_slot(
                format!("road.{w}.z"),
                format!("Road height under the {w} wheel (road.track = inputs)"),
                "m",
                RZ + i,
            )
            .input_slot(0.0);
            t.real_slot(
                format!("road.{w}.zRate"),
                format!("Rate of the road height under the {w} wheel (road.track = inputs; the height moves with it over a step)"),
                "m/s",
                RZD + i,
            )
            .input_slot(0.0);
            t.real_slot(
                format!("road.{w}.frictionScale"),
                format!("Friction scale mu_s of the road under the {w} wheel (road.track = inputs)"),
                "1",
                RMU + i,
            )
            .input_slot(1.0)
            .min(0.0);
        }
        // Outputs.
        for (k, (name, unit, text)) in CH_NAMES.iter().enumerate() {
            let b = t.real_slot(*name, *text, unit, OUT + k);
            if *unit == "m/s" {
                b.display_unit("km/h");
            } else if *unit == "rad" {
                b.display_unit("deg");
            }
        }
        for (i, w) in WHEELS.iter().enumerate() {
            for (k, (name, unit, text)) in W_NAMES.iter().enumerate() {
                t.real_slot(format!("wheel.{w}.{name}"), format!("{text}, {w} wheel"), unit, WOUT + NW * i + k);
            }
        }
        // Calculated parameters.
        for (i, w) in WHEELS.iter().enumerate() {
            t.real(
                format!("wheel.{w}.staticLoad"),
                format!("Static tyre load of the {w} wheel"),
                "N",
                |m: &Self, i| m.d.vehicle.fz0[i],
            )
            .arg(i)
            .calculated_parameter();
        }
        t.real("vehicle.mass", "Total mass m_s + 4 m_u", "kg", |m: &Self, _| m.d.vehicle.mass()).calculated_parameter();
        t.real(
            "vehicle.understeerGradient",
            "Linear single-track understeer gradient from the static axle loads, the tyres' cornering stiffnesses and pneumatic trails (camber 0, no roll steer): delta - L/R = K a_y",
            "rad.s2/m",
            |m: &Self, _| m.linear_understeer_gradient(),
        )
        .calculated_parameter();
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 10.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "A two-track passenger car (a mid-size front-driven saloon by default): rigid chassis in 6 DOF, four wheels \
         with suspension travel (spring, damper, bump and rebound stops) and spin, anti-roll bars, steering with a \
         ratio and Ackermann, brakes with a front/rear split, a powertrain with six gears, final drive and an open \
         differential, and four MF 5.2 tyres with transient slip (Pacejka, Tire and Vehicle Dynamics, 2006). \
         Inputs: steering-wheel angle, engine torque, brake pressure, gear. The ground is a flat pad, the road \
         source's profile along a straight road, a road plan (the built-in c1 or a plan CSV file) with its \
         superelevation and the road source's profile under it, or per-wheel road inputs (road.track). Fixed-step RK4 with \
         internal step solver.step. See docs/car.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.check()?;
        self.d = self.build(None)?;
        self.time = start_time;
        self.dirty = false;
        self.initial_state();
        self.compute_outputs(start_time);
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs(self.time);
    }

    /// Advances by `h` in n = max(1, ⌈h/solver.step − 1e-9⌉) RK4 steps of exactly h/n, inputs held.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        crate::model::check_step(self.dirty, h)?;
        let sub = crate::model::SubSteps::new(h, self.d.p[params::STEP], self.d.pi[MAXSUB])?;
        let dt = sub.dt;
        let controls = self.controls();
        let hints = self.hints4();
        for k in 0..sub.taken {
            let tk = t + k as f64 * dt;
            let (aux, _) = self.evaluate(tk, t);
            let v = &self.d.vehicle;
            for i in 0..4 {
                if let Some(c) = aux.contacts[i] {
                    let shape = dynamics::shape_for(v, &self.shapes[i], &c.input);
                    self.shapes[i] = shape;
                    let c = transient::Contact { shape, ..c };
                    let mut d = [self.y[IDEFL + 2 * i], self.y[IDEFL + 2 * i + 1]];
                    transient::limit_state(&v.tyre, &c, &mut d);
                    self.y[IDEFL + 2 * i] = d[0];
                    self.y[IDEFL + 2 * i + 1] = d[1];
                }
            }
            let ground = self.ground(t);
            let shapes = self.shapes;
            let mut y = self.y;
            rk4_step(&mut y, tk, dt, &mut |tau, y, dy| {
                rhs(v, &controls, ground, &shapes, &hints, tau, y, dy);
            });
            self.y = y;
        }
        let end = sub.end(t);
        if !self.y.iter().all(|v| v.is_finite()) {
            return Err(format!(
                "the car's state became non-finite in the step from t = {t} s to {end} s; check the inputs and solver.step"
            ));
        }
        self.time = end;
        self.compute_outputs(t);
        for i in 0..4 {
            self.hints[i] = self.io[WOUT + NW * i + 11];
        }
        Ok(sub.outcome(end))
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        crate::model::save_params(w, &self.p, &self.d.p, &self.pi, &self.d.pi);
        w.str(&self.track);
        w.str(&self.d.track);
        w.str(&self.tyre_file);
        w.str(&self.d.tyre_file);
        self.road.save(w);
        self.d.road.save(w);
        save_tyre(&self.d.vehicle.tyre, w);
        w.f64s(&self.io);
        w.i32(self.gear);
        w.f64(self.time);
        w.f64s(&self.y);
        w.f64s(&self.hints);
        for s in &self.shapes {
            w.f64s(&shape_values(s));
        }
        w.bool(self.dirty);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        let (built_p, built_pi) = crate::model::load_params(r, &mut m.p, &mut m.pi)?;
        m.track = r.str()?;
        let built_track = r.str()?;
        m.tyre_file = r.str()?;
        let built_tyre_file = r.str()?;
        m.road.load(r)?;
        let mut built_road = RoadConfig::default();
        built_road.load(r)?;
        let tyre = load_tyre(r)?;
        r.f64s_into(&mut m.io)?;
        m.gear = r.i32()?;
        m.time = r.f64()?;
        r.f64s_into(&mut m.y)?;
        r.f64s_into(&mut m.hints)?;
        for k in 0..4 {
            let mut v = [0.0; 14];
            r.f64s_into(&mut v)?;
            m.shapes[k] = shape_of(&v);
        }
        m.dirty = r.bool()?;
        r.finish()?;
        // The built car: this instance's when it was built from the same parameters, else built anew
        // from the saved ones (the tyre from the saved coefficients).
        let same = self.d.p.iter().zip(built_p.iter()).all(|(a, b)| a.to_bits() == b.to_bits())
            && self.d.pi == built_pi
            && self.d.track == built_track
            && self.d.tyre_file == built_tyre_file
            && self.d.road == built_road;
        if !same {
            let mut b = m.clone();
            b.p = built_p;
            b.pi = built_pi;
            b.track = built_track;
            b.tyre_file = built_tyre_file;
            b.road = built_road;
            m.d = b.build(Some(tyre)).map_err(|e| format!("serialized state: {e}"))?;
        }
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

#[cfg(test)]
mod tests;
