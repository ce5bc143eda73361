//! Mišún's obstacle runs (Mišún 1990; docs/obstacle.md): the MIS-2 model over
//! one obstacle, and the source's side-by-side set of speeds and gears.
//!
//! The model code is driven directly ([`Mis2`] through the [`Model`] trait,
//! road source `surface` of [`crate::road::source`], set by parameter name
//! exactly as an FMU importer would), not through the FMU and the master:
//! the numbers are the same model's.
//!
//! A run: the wheel centre starts at x = 0 in static equilibrium, rolling
//! at the given speed; the obstacle begins at x0 = 1 m; communication steps
//! of 1 ms with the engine torque held constant (default 0: the source's
//! M_ref = 1000 N·m is the reference drive stress is expressed against, not
//! an applied load), the model's RK4 with its default internal step
//! (0.1 ms); the run ends 3 m after the obstacle, or after 30 s.
//!
//! Obstacle geometry (height = peak height, pot-hole: depth, positive):
//! step 0.05 m (edge at x0); ramp 0.2 m over `length` 2 m (10 %; up or
//! down); plank 0.05 × 0.3 m; pot-hole 0.05 × 0.5 m; roof 0.05 × 0.5 m; sine
//! 0.02 m amplitude, `length` = wave length 2 m, 3 waves.

use crate::model::Model;
use crate::vehicle::mis2::{Mis2, GEAR_RATIOS};

/// Where every obstacle begins [m].
pub const OBSTACLE_START: f64 = 1.0;
/// The run goes on this far after the obstacle [m].
pub const RUN_OUT: f64 = 3.0;
/// Longest run [s].
pub const MAX_TIME: f64 = 30.0;
/// Communication step [s].
pub const STEP: f64 = 1e-3;
/// The model's wheel radius R [m] (Mišún 1990's default; docs/mis2.md).
pub const WHEEL_RADIUS: f64 = 0.5;

/// The obstacles of the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Obstacle {
    RampUp,
    RampDown,
    Step,
    Plank,
    PotHole,
    Roof,
    Sine,
}

impl Obstacle {
    /// All, in the order of the command line's help.
    pub const ALL: [Obstacle; 7] = [
        Obstacle::RampUp,
        Obstacle::RampDown,
        Obstacle::Step,
        Obstacle::Plank,
        Obstacle::PotHole,
        Obstacle::Roof,
        Obstacle::Sine,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Obstacle::RampUp => "ramp-up",
            Obstacle::RampDown => "ramp-down",
            Obstacle::Step => "step",
            Obstacle::Plank => "plank",
            Obstacle::PotHole => "pot-hole",
            Obstacle::Roof => "roof",
            Obstacle::Sine => "sine",
        }
    }

    /// By command-line name.
    pub fn parse(s: &str) -> Result<Obstacle, String> {
        Self::ALL.iter().copied().find(|o| o.name() == s).ok_or_else(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|o| o.name()).collect();
            format!("unknown surface \"{s}\": give one of {}", names.join(", "))
        })
    }

    /// Default (height, length) [m]: height is the peak height (pot-hole
    /// depth, sine amplitude); length the ramp run, the plank, pot-hole and
    /// roof length or the sine wave length (unused for a step).
    pub fn defaults(self) -> (f64, f64) {
        match self {
            Obstacle::Step => (0.05, 0.0),
            Obstacle::RampUp | Obstacle::RampDown => (0.2, 2.0),
            Obstacle::Plank => (0.05, 0.3),
            Obstacle::PotHole | Obstacle::Roof => (0.05, 0.5),
            Obstacle::Sine => (0.02, 2.0),
        }
    }

    /// `road.surface.type` item.
    fn surface_type(self) -> &'static str {
        match self {
            Obstacle::RampUp => "rampUp",
            Obstacle::RampDown => "rampDown",
            Obstacle::Step => "step",
            Obstacle::Plank => "plank",
            Obstacle::PotHole => "potHole",
            Obstacle::Roof => "roof",
            Obstacle::Sine => "sine",
        }
    }
}

/// Number of sine waves of the `sine` obstacle.
pub const SINE_WAVES: f64 = 3.0;

/// The gear of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gear {
    Third,
    Fifth,
    Ratio(f64),
}

impl Gear {
    /// The overall ratio i.
    pub fn ratio(self) -> f64 {
        match self {
            Gear::Third => GEAR_RATIOS[0],
            Gear::Fifth => GEAR_RATIOS[1],
            Gear::Ratio(i) => i,
        }
    }
    /// "3rd", "5th" or "i=…".
    pub fn label(self) -> String {
        match self {
            Gear::Third => "3rd".into(),
            Gear::Fifth => "5th".into(),
            Gear::Ratio(i) => format!("i={i}"),
        }
    }
}

/// One obstacle run.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub obstacle: Obstacle,
    /// Peak height [m] (pot-hole: depth); None = the obstacle's default.
    pub height: Option<f64>,
    /// Length [m]; None = the obstacle's default.
    pub length: Option<f64>,
    /// Initial speed [km/h].
    pub speed_kmh: f64,
    pub gear: Gear,
    /// Sprung mass M0 [kg]; None = the model's default.
    pub mass: Option<f64>,
    /// Constant engine torque [N·m].
    pub torque: f64,
}

impl Config {
    /// A run with the defaults: 10 km/h, 3rd gear, no torque.
    pub fn new(obstacle: Obstacle) -> Config {
        Config { obstacle, height: None, length: None, speed_kmh: 10.0, gear: Gear::Third, mass: None, torque: 0.0 }
    }
    pub fn with(mut self, gear: Gear, speed_kmh: f64) -> Config {
        self.gear = gear;
        self.speed_kmh = speed_kmh;
        self
    }
    /// (height, length) in use.
    pub fn geometry(&self) -> (f64, f64) {
        let (h, l) = self.obstacle.defaults();
        (self.height.unwrap_or(h), self.length.unwrap_or(l))
    }
    /// Where the obstacle ends [m].
    pub fn obstacle_end(&self) -> f64 {
        let (_, l) = self.geometry();
        OBSTACLE_START
            + match self.obstacle {
                Obstacle::Step => 0.0,
                Obstacle::Sine => SINE_WAVES * l,
                _ => l,
            }
    }
    /// A short name for files and tables, e.g. `step_3rd_10kmh`.
    pub fn label(&self) -> String {
        format!("{}_{}_{}kmh", self.obstacle.name(), self.gear.label(), self.speed_kmh)
    }

    /// The command line's checks, in plain words.
    pub fn validate(&self) -> Result<(), String> {
        let (h, l) = self.geometry();
        if !(self.speed_kmh.is_finite() && self.speed_kmh >= 0.0 && self.speed_kmh <= 200.0) {
            return Err(format!("speed {} km/h is out of range: give a speed between 0 and 200 km/h", self.speed_kmh));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("height {h} m must be a positive number (a pot-hole's depth is given positive)"));
        }
        if matches!(self.obstacle, Obstacle::Step | Obstacle::Plank) && h >= WHEEL_RADIUS {
            return Err(format!(
                "height {h} m: a circular wheel of radius {WHEEL_RADIUS} m cannot climb a {} as high as its radius",
                self.obstacle.name()
            ));
        }
        if self.obstacle != Obstacle::Step && !(l.is_finite() && l > 0.0) {
            return Err(format!("length {l} m must be a positive number"));
        }
        if let Gear::Ratio(i) = self.gear {
            if !(i.is_finite() && i > 0.0) {
                return Err(format!("gear ratio {i} must be a positive number"));
            }
        }
        if let Some(m) = self.mass {
            if !(m.is_finite() && m > 0.0) {
                return Err(format!("mass {m} kg must be a positive number"));
            }
        }
        if !self.torque.is_finite() {
            return Err(format!("torque {} N·m is not a number", self.torque));
        }
        Ok(())
    }

    /// The model set up for this run (initialized).
    pub fn model(&self) -> Result<Mis2, String> {
        self.validate()?;
        let (h, l) = self.geometry();
        let mut m = Mis2::default();
        m.set_choice("road.source", "surface")?;
        m.set_choice("road.surface.type", self.obstacle.surface_type())?;
        m.set_parameter("road.surface.start", OBSTACLE_START)?;
        m.set_parameter("road.surface.height", h)?;
        match self.obstacle {
            Obstacle::RampUp | Obstacle::RampDown => m.set_parameter("road.surface.slope", h / l)?,
            Obstacle::Sine => {
                m.set_parameter("road.surface.wavelength", l)?;
                m.set_parameter("road.surface.waves", SINE_WAVES)?;
            }
            Obstacle::Plank | Obstacle::PotHole | Obstacle::Roof => m.set_parameter("road.surface.length", l)?,
            Obstacle::Step => {}
        }
        m.set_parameter("road.grid.length", self.obstacle_end() + RUN_OUT + 1.0)?;
        m.set_parameter("vehicle.x0", 0.0)?;
        m.set_parameter("vehicle.speed0", self.speed_kmh / 3.6)?;
        match self.gear {
            Gear::Third => m.set_choice("drive.gear", "third")?,
            Gear::Fifth => m.set_choice("drive.gear", "fifth")?,
            Gear::Ratio(i) => {
                m.set_choice("drive.gear", "ratio")?;
                m.set_parameter("drive.ratio", i)?;
            }
        }
        if let Some(mass) = self.mass {
            m.set_parameter("body.mass", mass)?;
        }
        m.initialize(0.0)?;
        m.set_torques(self.torque, 0.0);
        Ok(m)
    }
}

/// The time histories of a run (one row per communication point).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// Column names with units, in row order.
    pub columns: Vec<&'static str>,
    pub rows: Vec<[f64; NCOL]>,
}

/// Columns of [`History`].
pub const COLUMNS: [&str; NCOL] = [
    "t_s",
    "x_m",
    "v_kmh",
    "y_road_m",
    "y_envelope_m",
    "y0_m",
    "yK_m",
    "F_RX_N",
    "F_RY_N",
    "F_R_N",
    "F_T_N",
    "M_S_Nm",
    "M_C_Nm",
    "M_D_Nm",
    "contact_angle_rad",
    "in_contact",
];
pub const NCOL: usize = 16;

/// The figures of a run (the JSON keys of `wheelroad obstacle`).
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub speed_start_kmh: f64,
    pub speed_end_kmh: f64,
    pub speed_min_kmh: f64,
    /// Largest |M_S| [N·m] and where it occurs [m].
    pub clutch_torque_max_nm: f64,
    pub clutch_torque_max_x_m: f64,
    /// Signed minimum of F_RX, signed maximum of F_RY [N].
    pub fx_min_n: f64,
    pub fy_max_n: f64,
    /// Largest |M_C| [N·m].
    pub contact_moment_max_nm: f64,
    pub lift_off: bool,
    /// Distance and time covered.
    pub x_end_m: f64,
    pub t_end_s: f64,
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub config: Config,
    pub summary: Summary,
    pub history: History,
}

fn row(m: &Mis2, t: f64) -> [f64; NCOL] {
    let o = m.outputs();
    let y = m.state();
    let ms = o.e.md / m.ratio();
    [
        t,
        y[0],
        y[1] * 3.6,
        o.road_height,
        o.env.ye,
        y[2],
        y[4],
        o.e.fx,
        o.e.fy,
        o.e.fr,
        o.e.ft,
        ms,
        m.parameter("wheel.radius").unwrap_or(WHEEL_RADIUS) * o.e.ft,
        o.e.md,
        o.env.angle,
        o.e.in_contact as i32 as f64,
    ]
}

/// Runs one obstacle. `progress(x, x_end)` is called now and then.
pub fn run(cfg: &Config, progress: &mut dyn FnMut(f64, f64)) -> Result<Run, String> {
    let mut m = cfg.model()?;
    let x_stop = cfg.obstacle_end() + RUN_OUT;
    let mut rows = vec![row(&m, 0.0)];
    let n_max = (MAX_TIME / STEP).round() as usize;
    for k in 0..n_max {
        let t = k as f64 * STEP;
        match m.do_step(t, STEP)? {
            crate::model::StepOutcome::Done => {}
            crate::model::StepOutcome::Discard { message, .. } => return Err(message),
        }
        rows.push(row(&m, t + STEP));
        let x = m.state()[0];
        if k % 100 == 0 {
            progress(x, x_stop);
        }
        if x >= x_stop {
            break;
        }
    }
    let col = |c: usize| rows.iter().map(move |r| r[c]);
    let (ims, _) =
        rows.iter()
            .enumerate()
            .fold((0, 0.0f64), |(bi, bv), (i, r)| if r[11].abs() > bv { (i, r[11].abs()) } else { (bi, bv) });
    let last = rows[rows.len() - 1];
    let summary = Summary {
        speed_start_kmh: rows[0][2],
        speed_end_kmh: last[2],
        speed_min_kmh: col(2).fold(f64::INFINITY, f64::min),
        clutch_torque_max_nm: rows[ims][11].abs(),
        clutch_torque_max_x_m: rows[ims][1],
        fx_min_n: col(7).fold(f64::INFINITY, f64::min),
        fy_max_n: col(8).fold(f64::NEG_INFINITY, f64::max),
        contact_moment_max_nm: col(12).fold(0.0, |a, v| a.max(v.abs())),
        lift_off: col(15).any(|c| c == 0.0),
        x_end_m: last[1],
        t_end_s: last[0],
    };
    Ok(Run { config: cfg.clone(), summary, history: History { columns: COLUMNS.to_vec(), rows } })
}

/// The source's side-by-side set (Mišún 1990's figures; docs/obstacle.md): ramp-up
/// (3rd, 10 km/h), step (3rd, 10), step (3rd, 20), step (5th, 10),
/// ramp-down (3rd, 5).
pub fn compare_set() -> Vec<Config> {
    vec![
        Config::new(Obstacle::RampUp).with(Gear::Third, 10.0),
        Config::new(Obstacle::Step).with(Gear::Third, 10.0),
        Config::new(Obstacle::Step).with(Gear::Third, 20.0),
        Config::new(Obstacle::Step).with(Gear::Fifth, 10.0),
        Config::new(Obstacle::RampDown).with(Gear::Third, 5.0),
    ]
}

/// The JSON object of a run.
pub fn to_json(r: &Run) -> serde_json::Value {
    let (h, l) = r.config.geometry();
    let s = &r.summary;
    serde_json::json!({
        "surface": r.config.obstacle.name(),
        "height_m": h,
        "length_m": l,
        "gear": r.config.gear.label(),
        "ratio": r.config.gear.ratio(),
        "mass_kg": r.config.mass.unwrap_or(5000.0),
        "torque_Nm": r.config.torque,
        "speed_start_kmh": s.speed_start_kmh,
        "speed_end_kmh": s.speed_end_kmh,
        "speed_min_kmh": s.speed_min_kmh,
        "clutch_torque_max_Nm": s.clutch_torque_max_nm,
        "clutch_torque_max_x_m": s.clutch_torque_max_x_m,
        "fx_min_N": s.fx_min_n,
        "fy_max_N": s.fy_max_n,
        "contact_moment_max_Nm": s.contact_moment_max_nm,
        "lift_off": s.lift_off,
        "x_end_m": s.x_end_m,
        "t_end_s": s.t_end_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_obstacle_runs_to_three_metres_past_it() {
        for o in Obstacle::ALL {
            let cfg = Config::new(o);
            let r = run(&cfg, &mut |_, _| {}).unwrap();
            assert!(r.summary.x_end_m >= cfg.obstacle_end() + RUN_OUT, "{o:?}");
            assert!(r.summary.x_end_m < cfg.obstacle_end() + RUN_OUT + 0.01, "{o:?}");
            assert!(r.summary.fy_max_n > 5448.0 * 9.81, "{o:?}: {}", r.summary.fy_max_n);
            assert_eq!(r.summary.speed_start_kmh, 10.0);
        }
        assert!(Obstacle::parse("bump").unwrap_err().contains("ramp-up"));
        assert!(Config { height: Some(-1.0), ..Config::new(Obstacle::Step) }.validate().is_err());
    }

    #[test]
    fn the_30_s_cap_ends_a_run_that_stops() {
        // 0.45 m ramp at 40 % from 1 km/h, no torque: the wheel rolls back.
        let cfg = Config { height: Some(0.45), length: Some(1.1), speed_kmh: 1.0, ..Config::new(Obstacle::RampUp) };
        let r = run(&cfg, &mut |_, _| {}).unwrap();
        assert!((r.summary.t_end_s - MAX_TIME).abs() < 1e-9, "{}", r.summary.t_end_s);
    }
}
