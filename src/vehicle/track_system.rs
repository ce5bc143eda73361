//! The system `track_c1`: TrackDriver.fmu driving Car.fmu on a road plan (docs/track.md), the grip
//! source's first experiment ("The influence of roughness, evenness and road geometry on
//! wheel-road interaction": a virtual driver on the 2.5 km C1 road, the surface changed with the
//! driving unchanged).
//!
//! One description serves both uses:
//!
//! - [`system`] is the SSP system (`wheelroad fmu` writes `track_c1.ssp` next to the FMUs,
//!   [`write_ssp`]); `wheelroad cosim track_c1.ssp --step 0.01` runs it;
//! - [`run`] runs the same two models in-process through the same FMI instance layer
//!   ([`crate::fmi2::instance::Instance`], the code behind the exported fmi2 functions) in the
//!   bundled master's order (`master::cosim`, Jacobi): set up both, bind the parameters, enter
//!   initialization, pass every connection in connection order (the pass repeated once per
//!   component), exit initialization; then per communication step h = [`STEP`] at t_n = n·h:
//!   step the car, step the driver, read every connected output, then set every input (Jacobi).
//!   The driver's outputs depend directly on its inputs, so the commands it hands on at t_n are
//!   its law of the car at t_(n−1): the coupling adds one step (10 ms) of reaction delay. The
//!   rows hold the outputs as read before the exchange, as the master records them. The results
//!   equal the
//!   master's (tests/track_cli.rs compares every column within 1e-9).
//!
//! The car is Car.fmu's default mid-size saloon in a fixed 3rd gear ([`GEAR`]: 250 N·m at the
//! gearbox give 3.7 kN at the front wheels, enough for the plan's 2 m/s² from rest; 100 km/h is
//! 4 300 rpm). The driver's steering ratio and wheelbase are set to the car's, its full-pedal torque
//! and pressure to what the car takes. The surface (smooth, stochastic-uneven or an ISO 8608 class,
//! all as `road.source = surface` along s) and μ_s are the car's; the driver knows neither.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::fmi2::erased::ModelEntry;
use crate::fmi2::instance::Instance;
use crate::fmi2::types::fmi2CoSimulation;
use crate::fmu::ssp::{Component, Connection, ConnectorType, ParamValue, System};
use crate::model::{BaseType, Model};
use crate::road::iso8608::RoadClass;
use crate::road::source::{SURFACE_TYPE, UNEVEN_BASE};
use crate::road::stats::std_of;
use crate::road::track::load_plan;
use crate::vehicle::car::Car;
use crate::vehicle::track_driver_fmu::TrackDriverFmu;

/// Communication step of the system [s] (the driver samples the car at 100 Hz).
pub const STEP: f64 = 0.01;
/// Stop time of `track_c1.ssp`'s DefaultExperiment [s]: the ideal run ends at 102.7 s.
pub const STOP: f64 = 150.0;
/// The fixed gear of the car (module documentation).
pub const GEAR: i32 = 3;
/// Name of the car component.
pub const CAR: &str = "Car";
/// Name of the driver component.
pub const DRIVER: &str = "Driver";
/// Name of the system and of its file (`track_c1.ssp`).
pub const SYSTEM_NAME: &str = "track_c1";
/// Unevenness of "ideal 2": stochastic-uneven with an infinitesimal share of defects.
pub const IDEAL2_UNEVENNESS: f64 = 1e-3;
/// path_const of the comparison's uneven cases [m].
pub const COMPARE_PATH_CONST: f64 = 0.03;
/// The uneven section starts this far before s = 0 and runs this far past the plan's end [m].
const UNEVEN_MARGIN: f64 = 100.0;

/// The surface under the car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// Smooth (the plan's superelevation only).
    Smooth,
    /// Stochastic-uneven: share i of the road covered by pot-holes and bumps, path_const [m].
    Uneven { unevenness: f64, path_const: f64 },
    /// An ISO 8608 class (the stochastic-uneven surface's base, no defects).
    Iso(RoadClass),
}

impl Surface {
    /// `smooth`, `uneven` or `iso`.
    pub fn name(&self) -> &'static str {
        match self {
            Surface::Smooth => "smooth",
            Surface::Uneven { .. } => "uneven",
            Surface::Iso(_) => "iso",
        }
    }
}

/// The settings of a run (defaults: the ideal run on c1).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// `c1` or a plan CSV file.
    pub track: String,
    /// The surface.
    pub surface: Surface,
    /// Road friction scale μ_s [-].
    pub mu_scale: f64,
    /// Seed of the surface.
    pub seed: u32,
    /// The driver's a_y,max [m/s²].
    pub ay_max: f64,
    /// The driver's preview time T_p [s].
    pub preview_time: f64,
    /// Stop time [s] (the run ends earlier when the car reaches the plan's end).
    pub stop: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            track: "c1".into(),
            surface: Surface::Smooth,
            mu_scale: 1.0,
            seed: 1,
            ay_max: 7.0,
            preview_time: 0.4,
            stop: STOP,
        }
    }
}

impl Settings {
    /// Checks the settings; the message names the setting and its value.
    pub fn check(&self) -> Result<(), String> {
        if !(self.ay_max > 0.0 && self.ay_max.is_finite()) {
            return Err(format!("a_y,max = {} m/s2 must be > 0", self.ay_max));
        }
        if !(self.preview_time > 0.0 && self.preview_time.is_finite()) {
            return Err(format!("preview time = {} s must be > 0", self.preview_time));
        }
        if !(self.mu_scale > 0.0 && self.mu_scale <= 10.0) {
            return Err(format!("mu_s = {} must be in (0, 10]", self.mu_scale));
        }
        if !(self.stop > 0.0 && self.stop.is_finite()) {
            return Err(format!("stop time = {} s must be > 0", self.stop));
        }
        if let Surface::Uneven { unevenness, path_const } = self.surface {
            if !(0.0..=1.0).contains(&unevenness) {
                return Err(format!("unevenness = {unevenness} must be a share in [0, 1]"));
            }
            if !(0.0..=0.2).contains(&path_const) {
                return Err(format!("path_const = {path_const} m must be in [0, 0.2] m"));
            }
        }
        load_plan(&self.track, None).map_err(|e| format!("track \"{}\": {e}", self.track))?;
        Ok(())
    }

    /// The car's parameter bindings (SSP order = the order they are set).
    pub fn car_parameters(&self) -> Result<Vec<(String, ParamValue)>, String> {
        let len = load_plan(&self.track, None).map_err(|e| format!("track \"{}\": {e}", self.track))?.length();
        let real = |n: &str, v: f64| (n.to_string(), ParamValue::Real(v));
        let int = |n: &str, v: i32| (n.to_string(), ParamValue::Integer(v));
        let item = |e: &crate::model::EnumType, name: &str| -> Result<i32, String> {
            e.value_of(name).ok_or_else(|| format!("{} has no item {name}", e.name))
        };
        let mut p = vec![
            (String::from("road.track"), ParamValue::String(self.track.clone())),
            int("road.source", 3),
            real("road.surface.frictionScale", self.mu_scale),
            int("powertrain.gear", GEAR),
        ];
        match self.surface {
            Surface::Smooth => p.push(int("road.surface.type", item(&SURFACE_TYPE, "flat")?)),
            Surface::Uneven { unevenness, path_const } => {
                p.push(int("road.surface.type", item(&SURFACE_TYPE, "stochasticUneven")?));
                p.push(real("road.surface.unevenness", unevenness));
                p.push(real("road.surface.defectDepth", path_const));
            }
            Surface::Iso(c) => {
                p.push(int("road.surface.type", item(&SURFACE_TYPE, "stochasticUneven")?));
                p.push(real("road.surface.unevenness", 0.0));
                p.push(int("road.surface.unevenBase", item(&UNEVEN_BASE, &format!("{c:?}"))?));
            }
        }
        if self.surface != Surface::Smooth {
            p.push(real("road.surface.start", -UNEVEN_MARGIN));
            p.push(real("road.surface.unevenLength", len + 2.0 * UNEVEN_MARGIN));
            p.push(int("road.surface.seed", self.seed.min(i32::MAX as u32) as i32));
        }
        Ok(p)
    }

    /// The driver's parameter bindings: the settings, the car's steering ratio and wheelbase.
    pub fn driver_parameters(&self) -> Vec<(String, ParamValue)> {
        let get =
            |n: &str| crate::vehicle::car::params::PARAMS.iter().find(|d| d.name == n).map_or(f64::NAN, |d| d.default);
        let real = |n: &str, v: f64| (n.to_string(), ParamValue::Real(v));
        vec![
            (String::from("road.track"), ParamValue::String(self.track.clone())),
            real("driver.ayMax", self.ay_max),
            real("driver.previewTime", self.preview_time),
            real("driver.steeringRatio", get("steering.ratio")),
            real("driver.wheelbase", get("geometry.a") + get("geometry.b")),
        ]
    }
}

/// The connections, the car's outputs first (module documentation).
pub fn connections() -> Vec<Connection> {
    let c = |a: &str, b: &str, d: &str, e: &str| Connection {
        from: (a.into(), b.into()),
        to: (d.into(), e.into()),
        ty: ConnectorType::Real,
    };
    vec![
        c(CAR, "chassis.x", DRIVER, "car.x"),
        c(CAR, "chassis.y", DRIVER, "car.y"),
        c(CAR, "chassis.yaw", DRIVER, "car.yaw"),
        c(CAR, "chassis.vx", DRIVER, "car.speed"),
        c(DRIVER, "driver.steeringWheelAngle", CAR, "driver.steeringWheelAngle"),
        c(DRIVER, "driver.engineTorque", CAR, "powertrain.engineTorque"),
        c(DRIVER, "driver.brakePressure", CAR, "brake.pressure"),
    ]
}

/// One recorded column: component, variable, unit.
pub type Column = (&'static str, &'static str, &'static str);

/// The wheel quantities recorded per wheel: name and unit.
pub const WHEEL_VARS: [(&str, &str); 7] =
    [("Fx", "N"), ("Fy", "N"), ("Fz", "N"), ("kappa", "1"), ("alpha", "rad"), ("Re", "m"), ("contact.n", "m")];

/// Everything recorded (and declared as the components' outputs in the SSP, so the master
/// records the same columns): the car's motion, the four wheels, the driver's commands and plan.
pub fn columns() -> Vec<(String, String, &'static str)> {
    let mut v: Vec<(String, String, &'static str)> = [
        (CAR, "chassis.x", "m"),
        (CAR, "chassis.y", "m"),
        (CAR, "chassis.yaw", "rad"),
        (CAR, "chassis.roll", "rad"),
        (CAR, "chassis.vx", "m/s"),
        (CAR, "chassis.vy", "m/s"),
        (CAR, "chassis.vz", "m/s"),
        (CAR, "chassis.rollRate", "rad/s"),
        (CAR, "chassis.yawRate", "rad/s"),
        (CAR, "chassis.ax", "m/s2"),
        (CAR, "chassis.ay", "m/s2"),
        (CAR, "chassis.speed", "m/s"),
        (CAR, "road.s", "m"),
        (CAR, "road.n", "m"),
        (CAR, "powertrain.engineSpeed", "rad/s"),
        (DRIVER, "driver.steeringWheelAngle", "rad"),
        (DRIVER, "driver.engineTorque", "N.m"),
        (DRIVER, "driver.brakePressure", "Pa"),
        (DRIVER, "driver.vPlan", "m/s"),
        (DRIVER, "driver.vRef", "m/s"),
    ]
    .iter()
    .map(|(c, n, u)| (c.to_string(), n.to_string(), *u))
    .collect();
    for w in crate::vehicle::car::params::WHEELS {
        for (q, u) in WHEEL_VARS {
            v.push((CAR.into(), format!("wheel.{w}.{q}"), u));
        }
    }
    v
}

/// The SSP system with `car_fmu` and `driver_fmu` (paths of Car.fmu and TrackDriver.fmu).
pub fn system(s: &Settings, car_fmu: &Path, driver_fmu: &Path) -> Result<System, String> {
    let links = connections();
    let extra = |comp: &str| -> Vec<(String, ConnectorType)> {
        columns()
            .into_iter()
            .filter(|(c, n, _)| c == comp && !links.iter().any(|k| k.from.0 == comp && &k.from.1 == n))
            .map(|(_, n, _)| (n, ConnectorType::Real))
            .collect()
    };
    Ok(System {
        name: SYSTEM_NAME.into(),
        components: vec![
            Component {
                name: CAR.into(),
                fmu: car_fmu.to_owned(),
                parameters: s.car_parameters()?,
                outputs: extra(CAR),
            },
            Component {
                name: DRIVER.into(),
                fmu: driver_fmu.to_owned(),
                parameters: s.driver_parameters(),
                outputs: extra(DRIVER),
            },
        ],
        connections: links,
        start: 0.0,
        stop: s.stop,
        step: Some(STEP),
    })
}

/// Writes `track_c1.ssp` (the ideal run on c1) into `dir`, from `dir/Car.fmu` and
/// `dir/TrackDriver.fmu` (`wheelroad fmu` calls it after packaging).
pub fn write_ssp(dir: &Path) -> Result<PathBuf, String> {
    let path = dir.join(format!("{SYSTEM_NAME}.ssp"));
    let sys = system(&Settings::default(), &dir.join("Car.fmu"), &dir.join("TrackDriver.fmu"))?;
    sys.write(&path)?;
    Ok(path)
}

/// One component run in-process through the FMI instance layer.
struct Local {
    name: &'static str,
    inst: Box<Instance>,
    lookup: fn(&str) -> Option<(u32, BaseType)>,
}

fn lookup_of<M: Model>(name: &str) -> Option<(u32, BaseType)> {
    M::table().by_name(name).map(|(vr, d)| (vr, d.base_type()))
}

impl Local {
    fn new<M: Model>(name: &'static str) -> Result<Local, String> {
        let entry: ModelEntry = ModelEntry::of::<M>();
        let guid = (entry.guid)();
        let (inst, _) =
            Instance::create(&[&entry], name, fmi2CoSimulation, &guid, None, None, std::ptr::null_mut(), false)?;
        Ok(Local { name, inst, lookup: lookup_of::<M> })
    }
    fn var(&self, n: &str) -> Result<(u32, BaseType), String> {
        (self.lookup)(n).ok_or_else(|| format!("component {}: no variable {n:?}", self.name))
    }
    fn fail(&self, what: &str) -> impl Fn(crate::fmi2::instance::Fail) -> String + '_ {
        let what = what.to_string();
        move |f| format!("component {} ({what}): {}", self.name, f.message())
    }
    fn set(&mut self, n: &str, v: &ParamValue) -> Result<(), String> {
        let (vr, ty) = self.var(n)?;
        let name = self.name;
        let err = |f: crate::fmi2::instance::Fail| format!("parameter {name}.{n}: {}", f.message());
        match (ty, v) {
            (BaseType::Real, ParamValue::Real(x)) => {
                self.inst.set_values("fmi2SetReal", &[vr], &[*x], |m, a, b, p| m.set_reals(a, b, p)).map_err(err)
            }
            (BaseType::Integer | BaseType::Enumeration, ParamValue::Integer(i)) => {
                self.inst.set_values("fmi2SetInteger", &[vr], &[*i], |m, a, b, p| m.set_integers(a, b, p)).map_err(err)
            }
            (BaseType::String, ParamValue::String(s)) => self.inst.set_strings(&[vr], &[s.as_str()]).map_err(err),
            _ => Err(format!("parameter {name}.{n}: {v:?} does not fit its type {ty:?}")),
        }
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let mut v = [0.0];
        let name = self.name;
        self.inst
            .get_values("fmi2GetReal", &[vr], &mut v, |m, a, o| m.get_reals(a, o))
            .map_err(|f| format!("component {name}: {}", f.message()))?;
        Ok(v[0])
    }
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        let name = self.name;
        self.inst
            .set_values("fmi2SetReal", &[vr], &[x], |m, a, b, p| m.set_reals(a, b, p))
            .map_err(|f| format!("component {name}: {}", f.message()))
    }
}

/// The time histories of a run: `columns()` in order, one row per communication point.
#[derive(Debug, Clone)]
pub struct Run {
    pub settings: Settings,
    /// `Component.variable` and unit of each column after time.
    pub columns: Vec<(String, &'static str)>,
    /// time [s], then the columns.
    pub rows: Vec<Vec<f64>>,
    /// The plan's length and lane.
    pub plan_length: f64,
    pub lane_centre: f64,
    pub lane_width: f64,
    pub summary: Summary,
}

impl Run {
    /// The column `Component.variable` (time: `time`).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = if name == "time" { 0 } else { 1 + self.columns.iter().position(|(c, _)| c == name)? };
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// The figures of a run (docs/track.md lists them with their units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[allow(non_snake_case)] // reason: the key fz_std_N keeps the newton's capital N
pub struct Summary {
    /// Distance along the plan from the start to the end of the run [m].
    pub distance_m: f64,
    /// Time of the run [s].
    pub time_s: f64,
    /// Largest and mean forward speed (time mean) [km/h].
    pub speed_max_kmh: f64,
    pub speed_mean_kmh: f64,
    /// Largest |n − n_c| of the centre of gravity [m].
    pub lateral_offset_max_m: f64,
    /// A wheel's contact point outside the lane (|n − n_c| > w/2) at some time.
    pub left_lane: bool,
    /// Largest |a_y| [m/s²]; smallest and largest a_x [m/s²].
    pub ay_max_ms2: f64,
    pub ax_min_ms2: f64,
    pub ax_max_ms2: f64,
    /// Largest |yaw rate| and |roll rate| [rad/s].
    pub yaw_rate_max_rads: f64,
    pub roll_rate_max_rads: f64,
    /// Largest |lateral velocity| [m/s]; standard deviation of the vertical velocity [m/s].
    pub vy_max_ms: f64,
    pub vz_std_ms: f64,
    /// Largest |κ| of the four wheels [-] and |α| [rad].
    pub kappa_abs_max: f64,
    pub alpha_abs_max_rad: f64,
    /// Standard deviation of the rolling radius and of the wheel load, mean of the four wheels' [m], [N].
    pub re_std_m: f64,
    pub fz_std_N: f64,
}

fn summarize(
    columns: &[(String, &'static str)],
    rows: &[Vec<f64>],
    lane_centre: f64,
    lane_width: f64,
) -> Result<Summary, String> {
    let col = |n: &str| -> Result<Vec<f64>, String> {
        let i = 1 + columns.iter().position(|(c, _)| c == n).ok_or_else(|| format!("no column {n}"))?;
        Ok(rows.iter().map(|r| r[i]).collect())
    };
    let absmax = |v: &[f64]| v.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let t = rows.iter().map(|r| r[0]).collect::<Vec<_>>();
    let s = col("Car.road.s")?;
    let vx = col("Car.chassis.vx")?;
    let n = col("Car.road.n")?;
    let ax = col("Car.chassis.ax")?;
    let mut left = false;
    let (mut kmax, mut amax, mut re_std, mut fz_std) = (0.0_f64, 0.0_f64, 0.0, 0.0);
    for w in crate::vehicle::car::params::WHEELS {
        let cn = col(&format!("Car.wheel.{w}.contact.n"))?;
        left |= cn.iter().any(|x| (x - lane_centre).abs() > 0.5 * lane_width);
        kmax = kmax.max(absmax(&col(&format!("Car.wheel.{w}.kappa"))?));
        amax = amax.max(absmax(&col(&format!("Car.wheel.{w}.alpha"))?));
        re_std += 0.25 * std_of(&col(&format!("Car.wheel.{w}.Re"))?);
        fz_std += 0.25 * std_of(&col(&format!("Car.wheel.{w}.Fz"))?);
    }
    let time = t.last().copied().unwrap_or(0.0) - t[0];
    // Time mean of the speed: the trapezoidal rule over the uniform grid.
    let mean = if vx.len() > 1 {
        vx.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum::<f64>() / (vx.len() - 1) as f64
    } else {
        vx[0]
    };
    Ok(Summary {
        distance_m: s.last().copied().unwrap_or(0.0) - s[0],
        time_s: time,
        speed_max_kmh: vx.iter().copied().fold(f64::NEG_INFINITY, f64::max) * 3.6,
        speed_mean_kmh: mean * 3.6,
        lateral_offset_max_m: n.iter().fold(0.0_f64, |a, x| a.max((x - lane_centre).abs())),
        left_lane: left,
        ay_max_ms2: absmax(&col("Car.chassis.ay")?),
        ax_min_ms2: ax.iter().copied().fold(f64::INFINITY, f64::min),
        ax_max_ms2: ax.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        yaw_rate_max_rads: absmax(&col("Car.chassis.yawRate")?),
        roll_rate_max_rads: absmax(&col("Car.chassis.rollRate")?),
        vy_max_ms: absmax(&col("Car.chassis.vy")?),
        vz_std_ms: std_of(&col("Car.chassis.vz")?),
        kappa_abs_max: kmax,
        alpha_abs_max_rad: amax,
        re_std_m: re_std,
        fz_std_N: fz_std,
    })
}

/// Runs the system in-process (module documentation) until the car's centre of gravity reaches
/// the plan's end or `settings.stop`; `progress(s)` is called every 100 steps with the station [m].
/// A run that stops before the plan's end is an error unless `until_end` is false.
pub fn run(settings: &Settings, until_end: bool, progress: &(dyn Fn(f64) + Sync)) -> Result<Run, String> {
    settings.check()?;
    let plan = load_plan(&settings.track, None).map_err(|e| format!("track \"{}\": {e}", settings.track))?;
    let (len, lane_centre, lane_width) = (plan.length(), plan.lane_offset, plan.lane_width);
    let (start, stop) = (0.0, settings.stop);
    let mut comps = [Local::new::<Car>(CAR)?, Local::new::<TrackDriverFmu>(DRIVER)?];
    let params = [settings.car_parameters()?, settings.driver_parameters()];
    let idx = |n: &str| if n == CAR { 0 } else { 1 };
    for (c, ps) in comps.iter_mut().zip(params.iter()) {
        c.inst.setup_experiment(start, Some(stop)).map_err(c.fail("fmi2SetupExperiment"))?;
        for (n, v) in ps {
            c.set(n, v)?;
        }
    }
    for c in comps.iter_mut() {
        c.inst.enter_initialization_mode().map_err(c.fail("fmi2EnterInitializationMode"))?;
    }
    let mut links = Vec::new();
    for k in connections() {
        let (a, b) = (idx(&k.from.0), idx(&k.to.0));
        links.push((a, comps[a].var(&k.from.1)?.0, b, comps[b].var(&k.to.1)?.0));
    }
    // The master's stepping order: components in order of first appearance in the connections.
    let mut order: Vec<usize> = Vec::new();
    for &(a, _, b, _) in &links {
        for c in [a, b] {
            if !order.contains(&c) {
                order.push(c);
            }
        }
    }
    // The master's Jacobi exchange: every output read before any input is set.
    let push_all = |comps: &mut [Local; 2]| -> Result<(), String> {
        let mut values = vec![0.0; links.len()];
        for (k, &(a, va, _, _)) in links.iter().enumerate() {
            values[k] = comps[a].get_real(va)?;
        }
        for (k, &(_, _, b, vb)) in links.iter().enumerate() {
            comps[b].set_real(vb, values[k])?;
        }
        Ok(())
    };
    // The master's initial exchange: link by link in connection order, the pass repeated once
    // per component.
    for _ in 0..comps.len() {
        for &(a, va, b, vb) in &links {
            let x = comps[a].get_real(va)?;
            comps[b].set_real(vb, x)?;
        }
    }
    for c in comps.iter_mut() {
        c.inst.exit_initialization_mode().map_err(c.fail("fmi2ExitInitializationMode"))?;
    }
    let cols = columns();
    let rec: Vec<(usize, u32)> =
        cols.iter().map(|(c, n, _)| Ok((idx(c), comps[idx(c)].var(n)?.0))).collect::<Result<_, String>>()?;
    let s_col = cols.iter().position(|(c, n, _)| c == CAR && n == "road.s").unwrap_or(0);
    let record = |comps: &mut [Local; 2], t: f64| -> Result<Vec<f64>, String> {
        let mut row = Vec::with_capacity(rec.len() + 1);
        row.push(t);
        for &(c, vr) in &rec {
            row.push(comps[c].get_real(vr)?);
        }
        Ok(row)
    };
    let mut rows = vec![record(&mut comps, start)?];
    let n_steps = (((stop - start) / STEP) - 1e-9).ceil().max(1.0) as u64;
    let mut t = start;
    let mut reached = false;
    for n in 1..=n_steps {
        let grid = start + n as f64 * STEP;
        let h = if n == n_steps && (stop - grid).abs() > 1e-9 * STEP { stop - t } else { STEP };
        for &c in &order {
            let comp = &mut comps[c];
            comp.inst.do_step(t, h).map_err(|f| format!("t = {t} s: component {}: {}", comp.name, f.message()))?;
        }
        t = if n == n_steps { stop } else { grid };
        // Recorded (every column is an output) as the master records outputs: before the exchange.
        let row = record(&mut comps, t)?;
        push_all(&mut comps)?;
        let s = row[1 + s_col];
        if !row.iter().all(|v| v.is_finite()) {
            return Err(format!("t = {t} s: the run diverged (a recorded value is not finite) at s = {s} m"));
        }
        rows.push(row);
        if n % 100 == 0 {
            progress(s);
        }
        if s >= len {
            reached = true;
            break;
        }
    }
    for c in comps.iter_mut() {
        c.inst.terminate().map_err(c.fail("fmi2Terminate"))?;
    }
    let last_s = rows.last().map_or(0.0, |r| r[1 + s_col]);
    if until_end && !reached {
        return Err(format!("the car reached only s = {last_s:.1} m of the plan's {len:.1} m in {stop} s (stop time)"));
    }
    progress(last_s.min(len));
    let columns: Vec<(String, &'static str)> = cols.iter().map(|(c, n, u)| (format!("{c}.{n}"), *u)).collect();
    let summary = summarize(&columns, &rows, lane_centre, lane_width)?;
    Ok(Run { settings: settings.clone(), columns, rows, plan_length: len, lane_centre, lane_width, summary })
}

/// One case of `wheelroad track --compare`: its name and settings.
pub fn compare_cases(base: &Settings) -> Vec<(&'static str, Settings)> {
    let with = |surface: Surface, mu: f64| Settings { surface, mu_scale: mu, ..base.clone() };
    let uneven = |i: f64| Surface::Uneven { unevenness: i, path_const: COMPARE_PATH_CONST };
    vec![
        ("ideal 1", with(Surface::Smooth, 1.0)),
        ("ideal 2", with(uneven(IDEAL2_UNEVENNESS), 1.0)),
        ("mu_s 0.8", with(Surface::Smooth, 0.8)),
        ("mu_s 0.8, 5 %", with(uneven(0.05), 0.8)),
        ("mu_s 0.8, 10 %", with(uneven(0.10), 0.8)),
        ("mu_s 0.8, 20 %", with(uneven(0.20), 0.8)),
    ]
}
