//! Braking on uneven roads (docs/braking.md): the grip source's second experiment ("The influence
//! of roughness, evenness and road geometry on wheel-road interaction") on Mis2 with the Magic
//! Formula tyre (`tyre.law = magicFormula`), and the inverted Stribeck study.
//!
//! The model code is driven directly ([`Mis2`] through the [`Model`] trait, parameters set by name
//! as an FMU importer would). A run:
//!
//! - the wheel: Mis2's defaults, the radial geometry of the tyre file (wheel.radius = UNLOADED_RADIUS,
//!   tyre.radial.k = VERTICAL_STIFFNESS·LCZ), the engine declutched ([`Mis2::set_declutched`]: a
//!   coupled engine in 3rd gear would add J_M·i² ≈ 1 200 kg·m² to the wheel and keep it from
//!   locking);
//! - the road (`road.source = surface`): flat, stochastic-uneven (share i, path_const, seed; flat
//!   base) or an ISO class (the stochastic-uneven surface with i = 0 on that base), defects from
//!   x = 1 m, μ_s = `mu_scale`;
//! - start: static equilibrium, free rolling at the speed; the brake torque ramps linearly from 0
//!   at t = 0 (brake onset) to its level in `brake_rise`; default level 1.5 × T_lock, T_lock =
//!   |F_x,peak|·R_e of the tyre at the static load and the start speed (the torque that locks the
//!   wheel on a flat road at that μ); with `abs` a PI slip controller holds κ at the tyre's peak
//!   κ_peak instead (below 2 m/s it holds T_lock: the wheel stops);
//! - communication steps of 1 ms, Mis2's RK4 with its internal step 0.1 ms; the run ends at
//!   v < 0.1 km/h or 60 s (then `hold` seconds more with the brake held).
//!
//! Distances and times are measured from brake onset. The braking statistics (grip |F_x|/F_z, κ,
//! R_e, F_z) are taken over the samples with v > 1 m/s (below, the low-speed damping of the tyre
//! layer shapes the force, not the road).

use rayon::prelude::*;

use crate::model::Model;
use crate::road::iso8608::RoadClass;
use crate::road::stats::std_of;
use crate::tyre::friction::{fit_inverted_stribeck, lamm_herring, FrictionLaw, LawKind};
use crate::vehicle::mis2::Mis2;

/// Communication step [s].
pub const STEP: f64 = 1e-3;
/// Longest run [s].
pub const MAX_TIME: f64 = 60.0;
/// Standstill: the run ends below this speed [m/s] (0.1 km/h).
pub const STOP_SPEED: f64 = 0.1 / 3.6;
/// Where the defects begin [m].
pub const ROAD_START: f64 = 1.0;
/// The statistics use samples above this speed [m/s].
pub const STATS_SPEED: f64 = 1.0;
/// Below this speed the ABS holds T_lock [m/s].
pub const ABS_OFF_SPEED: f64 = 2.0;
/// The Stribeck speed of the inverted Stribeck fit and of the compared simplified law [km/h].
pub const VS_KMH: f64 = 80.0;
/// μ0 of the compared simplified Stribeck law.
pub const MU0: f64 = 0.7;
/// The unevenness levels of the comparison (path_const 30 mm).
pub const COMPARE_UNEVENNESS: [f64; 3] = [0.05, 0.10, 0.20];
/// The speeds of the inverted Stribeck table [km/h].
pub const TABLE_SPEEDS: [f64; 6] = [20.0, 40.0, 60.0, 80.0, 100.0, 120.0];

/// The road of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadKind {
    /// Flat.
    Flat,
    /// Stochastic-uneven: share i, path_const [m], flat base.
    Uneven { unevenness: f64, path_const: f64 },
    /// An ISO 8608 class (no defects).
    Iso(RoadClass),
}

impl RoadKind {
    /// `flat`, `uneven`, `iso`.
    pub fn name(&self) -> &'static str {
        match self {
            RoadKind::Flat => "flat",
            RoadKind::Uneven { .. } => "uneven",
            RoadKind::Iso(_) => "iso",
        }
    }
}

/// One braking run.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Start speed [km/h].
    pub speed_kmh: f64,
    /// The road.
    pub road: RoadKind,
    /// Seed of the road.
    pub seed: u64,
    /// Road friction scale μ_s.
    pub mu_scale: f64,
    /// Friction law (constant, lammHerring, stribeckSimplified with μ0 0.7, V_s 80 km/h, …).
    pub friction: FrictionLaw,
    /// Brake torque level [N·m]; None = 1.5 × T_lock.
    pub brake_torque: Option<f64>,
    /// Ramp time of the brake torque [s].
    pub brake_rise: f64,
    /// Slip controller at the tyre's peak κ instead of the fixed torque.
    pub abs: bool,
    /// Tyre file (.tir); None = the built-in truck tyre.
    pub tir: Option<std::path::PathBuf>,
    /// Seconds simulated after the stop with the brake held.
    pub hold: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            speed_kmh: 100.0,
            road: RoadKind::Flat,
            seed: 1,
            mu_scale: 1.0,
            friction: FrictionLaw::Constant,
            brake_torque: None,
            brake_rise: 0.2,
            abs: false,
            tir: None,
            hold: 0.0,
        }
    }
}

/// One sample of a run (every communication step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time from brake onset [s].
    pub t: f64,
    /// Distance from brake onset [m].
    pub x: f64,
    /// Speed [m/s].
    pub v: f64,
    /// Wheel spin [rad/s].
    pub omega: f64,
    /// Relaxed slip κ' [1].
    pub kappa: f64,
    /// Longitudinal force of the tyre F_x = −F_T [N] (negative brakes).
    pub fx: f64,
    /// Vertical load F_z = F_R [N].
    pub fz: f64,
    /// Effective rolling radius [m].
    pub re: f64,
    /// Engaged grip |F_x|/F_z [1].
    pub grip: f64,
    /// Road height under the wheel [m].
    pub road_y: f64,
    /// Brake torque [N·m].
    pub brake: f64,
    /// μ(V) of the friction law × μ_s [1].
    pub mu_law: f64,
    /// Wheel locked (Mis2's wheel.locked).
    pub locked: bool,
}

/// The columns of a run's time history (`wheelroad braking --out`, the sweep's histories):
/// [`Sample::values`] in this order.
pub const COLUMNS: [&str; 12] =
    ["t_s", "x_m", "v_ms", "omega_rads", "kappa", "Fx_N", "Fz_N", "Re_m", "grip", "road_y_m", "brake_Nm", "mu_law"];

impl Sample {
    /// The sample as the row of [`COLUMNS`].
    pub fn values(&self) -> [f64; 12] {
        let s = self;
        [s.t, s.x, s.v, s.omega, s.kappa, s.fx, s.fz, s.re, s.grip, s.road_y, s.brake, s.mu_law]
    }
}

/// The figures of a run (the JSON keys of `wheelroad braking`).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Summary {
    pub stopping_distance_m: f64,
    pub stopping_time_s: f64,
    pub mean_decel_ms2: f64,
    pub grip_mean: f64,
    pub grip_max: f64,
    pub kappa_min: f64,
    pub wheel_locked: bool,
    pub re_min_m: f64,
    pub re_max_m: f64,
    pub re_std_m: f64,
    #[serde(rename = "fz_static_N")]
    pub fz_static_n: f64,
    #[serde(rename = "fz_min_N")]
    pub fz_min_n: f64,
    #[serde(rename = "fz_max_N")]
    pub fz_max_n: f64,
    #[serde(rename = "fz_std_N")]
    pub fz_std_n: f64,
    pub lift_off_share: f64,
    /// The brake torque level used [N·m] (the ABS's T_lock).
    #[serde(rename = "brake_torque_Nm")]
    pub brake_torque_nm: f64,
    /// The stop was reached (v < 0.1 km/h before 60 s).
    pub stopped: bool,
}

/// A run: its samples and figures.
#[derive(Debug, Clone)]
pub struct Run {
    pub config: Config,
    pub samples: Vec<Sample>,
    pub summary: Summary,
    /// The tyre's sliding grip |F_x(κ = −1)|/F_z, peak grip and κ_peak at the static load and start speed.
    pub slide_peak: (f64, f64, f64),
}

impl Config {
    /// Checks the settings (each error names the value and its unit).
    pub fn validate(&self) -> Result<(), String> {
        if !(self.speed_kmh.is_finite() && self.speed_kmh >= 5.0 && self.speed_kmh <= 200.0) {
            return Err(format!("speed {} km/h must be in [5, 200] km/h", self.speed_kmh));
        }
        if !(self.mu_scale.is_finite() && self.mu_scale > 0.0 && self.mu_scale <= 3.0) {
            return Err(format!("mu scale {} must be in (0, 3]", self.mu_scale));
        }
        if !(self.brake_rise.is_finite() && self.brake_rise >= 0.0 && self.brake_rise <= 10.0) {
            return Err(format!("brake rise {} s must be in [0, 10] s", self.brake_rise));
        }
        if let Some(t) = self.brake_torque {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("brake torque {t} N·m must be positive"));
            }
        }
        if !(self.hold.is_finite() && (0.0..=60.0).contains(&self.hold)) {
            return Err(format!("hold {} s must be in [0, 60] s", self.hold));
        }
        if let RoadKind::Uneven { unevenness, path_const } = self.road {
            if !(0.0..=1.0).contains(&unevenness) {
                return Err(format!("unevenness {unevenness} must be in [0, 1]"));
            }
            if !(path_const.is_finite() && (0.0..=0.2).contains(&path_const)) {
                return Err(format!("path_const {path_const} m must be in [0, 0.2] m"));
            }
        }
        Ok(())
    }

    /// The road grid the run needs [m]: the stop at a grip of 0.08·min(μ_s, 1) (Lamm–Herring's
    /// wet-road peak is 0.136 at 150 km/h, the sliding grip of the truck tyre 0.76 of its peak)
    /// plus 30 m; a run that still leaves it is refused by the model.
    pub fn grid_length(&self) -> f64 {
        let v = self.speed_kmh / 3.6;
        v * v / (2.0 * crate::vehicle::tatra815::G * 0.08 * self.mu_scale.min(1.0)) + 30.0
    }

    /// The model set up for this run (initialized, brake released).
    pub fn model(&self) -> Result<Mis2, String> {
        self.validate()?;
        let mut m = Mis2::default();
        m.set_choice("tyre.law", "magicFormula")?;
        if let Some(p) = &self.tir {
            m.set_tyre_file(&p.display().to_string());
        }
        let tyre = match &self.tir {
            Some(p) => crate::vehicle::tyre_fmu::read_tyre(&p.display().to_string(), None)?,
            None => crate::tyre::mf::TyreParams::builtin_truck(),
        };
        m.set_parameter("wheel.radius", tyre.unloaded_radius)?;
        m.set_parameter("tyre.radial.k", tyre.vertical_stiffness * tyre.lcz)?;
        let (kind, mu0, vs) = match self.friction {
            FrictionLaw::Constant => ("constant", MU0, VS_KMH),
            FrictionLaw::LammHerring => ("lammHerring", MU0, VS_KMH),
            FrictionLaw::StribeckSimplified { mu0, vs_kmh } => ("stribeckSimplified", mu0, vs_kmh),
            ref other => return Err(format!("friction law {:?} is not offered by the braking study", other.kind())),
        };
        m.set_choice("tyre.mf.frictionLaw", kind)?;
        m.set_parameter("tyre.mf.mu0", mu0)?;
        m.set_parameter("tyre.mf.vs", vs / 3.6)?;
        m.set_choice("road.source", "surface")?;
        m.set_parameter("road.surface.frictionScale", self.mu_scale)?;
        m.set_parameter("road.surface.start", ROAD_START)?;
        let len = self.grid_length();
        match self.road {
            RoadKind::Flat => m.set_choice("road.surface.type", "flat")?,
            RoadKind::Uneven { unevenness, path_const } => {
                m.set_choice("road.surface.type", "stochasticUneven")?;
                m.set_parameter("road.surface.unevenness", unevenness)?;
                m.set_parameter("road.surface.defectDepth", path_const)?;
            }
            RoadKind::Iso(c) => {
                m.set_choice("road.surface.type", "stochasticUneven")?;
                m.set_parameter("road.surface.unevenness", 0.0)?;
                m.set_choice("road.surface.unevenBase", &format!("{c:?}"))?;
            }
        }
        m.set_choice("road.surface.seed", &self.seed.min(i32::MAX as u64).to_string())?;
        m.set_parameter("road.surface.unevenLength", len.min(1e6))?;
        m.set_parameter("road.grid.length", len)?;
        m.set_parameter("vehicle.x0", 0.0)?;
        m.set_parameter("vehicle.speed0", self.speed_kmh / 3.6)?;
        m.set_declutched(true);
        m.initialize(0.0)?;
        Ok(m)
    }
}

/// μ(V)·μ_s of the friction law at `v` [m/s] (the constant law: the tyre's peak grip at the static load).
fn mu_law(law: &FrictionLaw, mu_s: f64, v: f64, const_mu: f64) -> f64 {
    law.mu(v.abs() * 3.6).map_or(const_mu, |mu| mu * mu_s)
}

/// Runs one braking stop.
pub fn run(c: &Config) -> Result<Run, String> {
    let mut m = c.model()?;
    let tyre = m.mf_tyre().ok_or("the model has no Magic Formula tyre")?.clone();
    let fz_static = m.outputs().e.fr;
    let v0 = c.speed_kmh / 3.6;
    let (slide, peak, kappa_peak) = tyre.braking_grip(fz_static, v0);
    let re0 = tyre.tyre.effective_rolling_radius(fz_static);
    let t_lock = peak * fz_static * re0;
    let level = c.brake_torque.unwrap_or(1.5 * t_lock);
    let x0 = m.state()[0];
    let mut samples = Vec::new();
    let mut t = 0.0;
    let mut integral = 0.0;
    let mut stopped_at: Option<usize> = None;
    let record = |m: &Mis2, t: f64, brake: f64| -> Sample {
        let o = m.outputs();
        let y = m.state();
        let mf = o.e.mf.unwrap_or_default();
        Sample {
            t,
            x: y[0] - x0,
            v: y[1],
            omega: y[7],
            kappa: mf.kappa,
            fx: -o.e.ft,
            fz: o.e.fr,
            re: mf.re,
            grip: m.grip_in_use(),
            road_y: o.road_height,
            brake,
            mu_law: mu_law(&tyre.law, tyre.mu_s, y[1], peak),
            locked: m.wheel_locked(),
        }
    };
    samples.push(record(&m, 0.0, 0.0));
    let mut hold_until = f64::INFINITY;
    loop {
        let s = *samples.last().expect("one sample at least");
        let ramp = if c.brake_rise > 0.0 { ((t + STEP) / c.brake_rise).min(1.0) } else { 1.0 };
        let brake = if c.abs && s.v > ABS_OFF_SPEED {
            // PI slip controller on e = κ' − κ_peak (κ_peak < 0): more torque while the slip is smaller.
            let e = (s.kappa - kappa_peak) / kappa_peak.abs();
            integral += e * STEP;
            integral = integral.clamp(-1.0, 1.0);
            (t_lock * (1.0 + 2.0 * e + 20.0 * integral)).clamp(0.0, 1.5 * t_lock) * ramp
        } else if c.abs {
            t_lock * ramp
        } else {
            level * ramp
        };
        m.set_torques(0.0, brake);
        m.do_step(t, STEP)?;
        t += STEP;
        samples.push(record(&m, t, brake));
        let v = m.state()[1];
        if !v.is_finite() {
            return Err(format!("the speed became non-finite at t = {t} s"));
        }
        if stopped_at.is_none() && v < STOP_SPEED {
            stopped_at = Some(samples.len() - 1);
            hold_until = t + c.hold;
        }
        if t >= hold_until - 1e-9 || t >= MAX_TIME + c.hold {
            break;
        }
    }
    let end = stopped_at.unwrap_or(samples.len() - 1);
    let braking: Vec<&Sample> = samples[..=end].iter().filter(|s| s.v > STATS_SPEED).collect();
    let grips: Vec<f64> = braking.iter().filter(|s| s.fz > 0.0).map(|s| s.grip).collect();
    let res: Vec<f64> = braking.iter().filter(|s| s.fz > 0.0).map(|s| s.re).collect();
    let fzs: Vec<f64> = braking.iter().map(|s| s.fz).collect();
    let n = braking.len().max(1) as f64;
    let se = &samples[end];
    let summary = Summary {
        stopping_distance_m: se.x,
        stopping_time_s: se.t,
        mean_decel_ms2: if se.t > 0.0 { (v0 - se.v) / se.t } else { 0.0 },
        grip_mean: if grips.is_empty() { 0.0 } else { grips.iter().sum::<f64>() / grips.len() as f64 },
        grip_max: grips.iter().copied().fold(0.0, f64::max),
        kappa_min: braking.iter().map(|s| s.kappa).fold(0.0, f64::min),
        wheel_locked: braking.iter().any(|s| s.locked),
        re_min_m: res.iter().copied().fold(f64::INFINITY, f64::min),
        re_max_m: res.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        re_std_m: std_of(&res),
        fz_static_n: fz_static,
        fz_min_n: fzs.iter().copied().fold(f64::INFINITY, f64::min),
        fz_max_n: fzs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        fz_std_n: std_of(&fzs),
        lift_off_share: braking.iter().filter(|s| s.fz <= 0.0).count() as f64 / n,
        brake_torque_nm: if c.abs { t_lock } else { level },
        stopped: stopped_at.is_some(),
    };
    Ok(Run { config: c.clone(), samples, summary, slide_peak: (slide, peak, kappa_peak) })
}

/// One condition of the comparison: a road, μ_s and a friction law, averaged over seeds.
#[derive(Debug, Clone, serde::Serialize)]
pub struct CompareRow {
    pub surface: String,
    pub unevenness: f64,
    pub mu_scale: f64,
    pub friction: String,
    pub seeds: usize,
    pub stopping_distance_m: f64,
    pub stopping_distance_spread_m: f64,
    pub mean_decel_ms2: f64,
    pub grip_mean: f64,
    pub grip_mean_spread: f64,
    pub grip_max: f64,
    pub re_std_m: f64,
    #[serde(rename = "fz_std_N")]
    pub fz_std_n: f64,
    pub lift_off_share: f64,
    /// Inverted Stribeck: μ0 of μ0·exp(−V/80 km/h) fitted to the (V, engaged grip) history.
    pub inverted_mu0: f64,
    /// μ of the fitted law at [`TABLE_SPEEDS`].
    pub inverted_mu: Vec<f64>,
    /// Lamm–Herring at [`TABLE_SPEEDS`].
    pub lamm_herring: Vec<f64>,
}

/// (V [km/h], engaged grip) points of a run's history.
type Points = Vec<(f64, f64)>;

/// The comparison matrix: flat and i = 5, 10, 20 % × μ_s 1.0, 0.8 × constant, Lamm–Herring,
/// simplified Stribeck (μ0 0.7, V_s 80 km/h); uneven cases averaged over `seeds` seeds (1 …
/// seeds). `progress` is called after every run with (done, total).
pub fn compare(
    base: &Config,
    seeds: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<CompareRow>, String> {
    compare_on(base, seeds, 0, progress)
}

/// [`compare`] on `threads` worker threads (0: one per core, rayon's default); the rows do not depend
/// on the thread count (bit for bit).
pub fn compare_on(
    base: &Config,
    seeds: usize,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<CompareRow>, String> {
    let seeds = seeds.max(1);
    let laws = [
        ("constant", FrictionLaw::Constant),
        ("lammHerring", FrictionLaw::LammHerring),
        ("stribeckSimplified", FrictionLaw::StribeckSimplified { mu0: MU0, vs_kmh: VS_KMH }),
    ];
    let mut conds: Vec<(RoadKind, f64, &str, FrictionLaw)> = Vec::new();
    let roads = std::iter::once(RoadKind::Flat)
        .chain(COMPARE_UNEVENNESS.iter().map(|&i| RoadKind::Uneven { unevenness: i, path_const: 0.03 }));
    for road in roads {
        for mu in [1.0, 0.8] {
            for (name, law) in &laws {
                conds.push((road, mu, name, *law));
            }
        }
    }
    let jobs: Vec<(usize, Config)> = conds
        .iter()
        .enumerate()
        .flat_map(|(k, (road, mu, _, law))| {
            let n = if matches!(road, RoadKind::Flat) { 1 } else { seeds };
            (1..=n as u64).map(move |seed| {
                (k, Config { road: *road, mu_scale: *mu, friction: *law, seed, abs: base.abs, ..base.clone() })
            })
        })
        .collect();
    let total = jobs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let one = |(k, cfg): &(usize, Config)| -> Result<(usize, Summary, Points), String> {
        let r = run(cfg).map(|r| {
            let pts: Vec<(f64, f64)> = r
                .samples
                .iter()
                .step_by(10)
                .filter(|s| s.v > 5.0 / 3.6 && s.fz > 0.0 && s.grip > 0.0 && s.t >= cfg.brake_rise)
                .map(|s| (s.v * 3.6, s.grip))
                .collect();
            (*k, r.summary, pts)
        });
        let d = done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
        progress(d, total);
        r
    };
    // The stops on a rayon pool; `collect` keeps the order of `jobs`, so the averages below sum in the
    // same order whatever the thread count (bit-identical results).
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| format!("cannot start {threads} worker threads: {e}"))?;
    let results: Vec<Result<(usize, Summary, Points), String>> = pool.install(|| jobs.par_iter().map(one).collect());
    let mut per: Vec<Vec<(Summary, Points)>> = vec![Vec::new(); conds.len()];
    for r in results {
        let (k, s, p) = r?;
        per[k].push((s, p));
    }
    let mut rows = Vec::new();
    for (k, (road, mu, name, _)) in conds.iter().enumerate() {
        let runs = &per[k];
        let n = runs.len().max(1) as f64;
        let mean = |f: &dyn Fn(&Summary) -> f64| runs.iter().map(|(s, _)| f(s)).sum::<f64>() / n;
        let spread = |f: &dyn Fn(&Summary) -> f64| {
            let v: Vec<f64> = runs.iter().map(|(s, _)| f(s)).collect();
            std_of(&v)
        };
        let pts: Vec<(f64, f64)> = runs.iter().flat_map(|(_, p)| p.iter().copied()).collect();
        let fit = fit_inverted_stribeck(&pts, Some(VS_KMH)).map_err(|e| format!("inverted Stribeck fit: {e}"))?;
        let law = fit.law();
        rows.push(CompareRow {
            surface: road.name().into(),
            unevenness: match road {
                RoadKind::Uneven { unevenness, .. } => *unevenness,
                _ => 0.0,
            },
            mu_scale: *mu,
            friction: name.to_string(),
            seeds: runs.len(),
            stopping_distance_m: mean(&|s| s.stopping_distance_m),
            stopping_distance_spread_m: spread(&|s| s.stopping_distance_m),
            mean_decel_ms2: mean(&|s| s.mean_decel_ms2),
            grip_mean: mean(&|s| s.grip_mean),
            grip_mean_spread: spread(&|s| s.grip_mean),
            grip_max: mean(&|s| s.grip_max),
            re_std_m: mean(&|s| s.re_std_m),
            fz_std_n: mean(&|s| s.fz_std_n),
            lift_off_share: mean(&|s| s.lift_off_share),
            inverted_mu0: fit.mu0,
            inverted_mu: TABLE_SPEEDS.iter().map(|&v| law.mu(v).unwrap_or(fit.mu0)).collect(),
            lamm_herring: TABLE_SPEEDS.iter().map(|&v| lamm_herring(v)).collect(),
        });
    }
    Ok(rows)
}

/// The law kinds the study offers, by command-line name.
pub fn law_of_name(name: &str) -> Result<FrictionLaw, String> {
    match name.parse::<LawKind>() {
        Ok(LawKind::Constant) => Ok(FrictionLaw::Constant),
        Ok(LawKind::LammHerring) => Ok(FrictionLaw::LammHerring),
        Ok(LawKind::StribeckSimplified) => Ok(FrictionLaw::StribeckSimplified { mu0: MU0, vs_kmh: VS_KMH }),
        _ => Err(format!(
            "--friction \"{name}\": give constant, lamm-herring or stribeck-simplified (μ0 0.7, V_s 80 km/h)"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The comparison on 1 and on 2 worker threads gives the same rows, bit for bit (the averages sum
    /// in the order of the jobs), and reports every stop once (from 30 km/h: short stops).
    #[test]
    fn compare_does_not_depend_on_the_thread_count() {
        let base = Config { speed_kmh: 30.0, ..Config::default() };
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let count = |_: usize, total: usize| {
            assert_eq!(total, 24);
            calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        };
        let one = compare_on(&base, 1, 1, &count).unwrap();
        let two = compare_on(&base, 1, 2, &|_, _| {}).unwrap();
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 24);
        assert_eq!(one.len(), 24);
        assert_eq!(format!("{one:?}"), format!("{two:?}"));
        assert!(one.iter().all(|r| r.stopping_distance_m > 0.0 && r.inverted_mu0 > 0.0));
    }

    #[test]
    fn flat_stop_energy_balance() {
        // Work of the tyre force, rolling resistance and brake = loss of kinetic energy.
        let c = Config { speed_kmh: 60.0, ..Config::default() };
        let mut m = c.model().unwrap();
        let e0 = m.outputs().energy;
        let mut t = 0.0;
        let mut w_brake = 0.0;
        let mut w_roll = 0.0;
        let level = 20_000.0;
        let veps = m.parameter("vehicle.standstillSpeed").unwrap();
        let r = m.parameter("wheel.radius").unwrap();
        let fr = m.parameter("tyre.rollingResistance").unwrap();
        let power = |m: &Mis2, tb: f64| {
            let y = m.state();
            let s = (r * y[7] / veps).tanh();
            (tb * s * y[7], fr * m.outputs().e.fr * r * s * y[7])
        };
        let mut w_tyre = 0.0;
        let ptyre = |m: &Mis2| {
            // Dissipated in the tyre: F_T·V_sx with the lever arm R_e.
            let o = m.outputs();
            let f = o.e.mf.unwrap();
            let y = m.state();
            o.e.ft * (y[1] * o.e.ny - y[5] * o.e.nx - f.re * y[7])
        };
        let e_start = e0;
        while m.state()[1] > 1.0 && t < 20.0 {
            let tb = level * ((t + 1e-3) / 0.2f64).min(1.0);
            m.set_torques(0.0, tb);
            let (pb0, pr0) = power(&m, tb);
            let pt0 = ptyre(&m);
            m.do_step(t, 1e-3).unwrap();
            let (pb1, pr1) = power(&m, tb);
            let pt1 = ptyre(&m);
            w_brake += 0.5 * (pb0 + pb1) * 1e-3;
            w_roll += 0.5 * (pr0 + pr1) * 1e-3;
            w_tyre += 0.5 * (pt0 + pt1) * 1e-3;
            t += 1e-3;
        }
        let loss = e_start - m.outputs().energy;
        let work = w_brake + w_roll + w_tyre;
        assert!((work - loss).abs() < 0.005 * loss, "work {work} J vs energy loss {loss} J");
    }
}
