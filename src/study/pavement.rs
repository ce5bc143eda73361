//! The pavement-load study ("Dynamic load on pavement — numerical analysis";
//! docs/road-commands.md): the Tatra 815 driven
//! over ISO 8608 roads of several classes, per-tyre load statistics.
//!
//! The model code is driven directly ([`Tatra815`] through the [`Model`]
//! trait and its variable table: `road.source = iso8608` and the `road.iso.*`
//! parameters, `initialize`, `set_speed`, `do_step`), not through the FMU
//! and the master; it is the same model and the same road as the FMU with
//! those parameters (a test in `tests/road_fmu.rs` compares them).
//!
//! Run, per class (as in that study):
//! - road: two independent tracks (correlation 0) of N samples at Δx
//!   (default N = 10 240, Δx = 0.01 m), S(Ω0) = the class's geometric mean,
//!   w = 2, the same seed for every class (so class k+1's road is exactly
//!   twice class k's);
//! - periodic: tyre j at x_j(t) sees `profile.height(track_j, x_j)` with
//!   wrap-around (right tyres on the right track, left on the left), at
//!   every RK4 stage (the vehicle moves during a step), with the road's
//!   vertical velocity U̇ = v·∂z/∂x in the tyre damper;
//! - communication step h = Δx/v (each step advances the vehicle by one
//!   sample; 1 ms at 36 km/h), the model's RK4 with internal steps of
//!   `solver_step` (0.5 ms default, so h is split into ⌈h/0.5 ms⌉ equal
//!   sub-steps);
//! - start: the model builds the road at initialization and puts the
//!   vehicle at rest in static equilibrium on the road heights under its
//!   tyres at t = 0 ([`Tatra815::settle_on_road`]);
//! - optionally the tyre contact-length filter (docs/roads.md, "Band limits and contact-length filter",
//!   [`Config::contact_length`]: the road averaged over the contact length,
//!   exactly per harmonic, see [`crate::road::iso8608`]);
//! - one profile length (N steps) of lead-in is discarded, the statistics
//!   are taken over the next N steps (the forces after each step).
//!
//! Statistics per tyre: static load, min, max, range, RMS of F − F_static,
//! DLC = σ(F)/F_static (σ about the mean), the 95th percentile (linear
//! interpolation between order statistics, as numpy's default), the lift-off
//! share (fraction of samples with the lift-off flag set) and the
//! fourth-power road-stress factor mean((F/F_static)⁴); per class the range
//! Δu = max − min of each track.

use crate::model::{Kind, Model};
use crate::road::iso8608::{generate, RoadClass, RoadSpec};
use crate::road::source;
use crate::road::stats::quantile;
use crate::road::{Profile, Track};
use crate::solver::MIN_SOLVER_STEP;
use crate::vehicle::tatra815::{Tatra815, TYRES};

/// The track each tyre runs on (tyre order of [`TYRES`]).
pub use crate::vehicle::tatra815::TYRE_TRACK;

/// Most RK4 steps a study may take over all its classes: 2e8, about 40 s
/// for Tatra815 (≈ 0.2 µs a step); more is refused before anything runs.
pub const MAX_RK4_STEPS: f64 = 2e8;

/// Settings of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// The classes, in the order they are run.
    pub classes: Vec<RoadClass>,
    /// Forward speed [km/h].
    pub speed_kmh: f64,
    /// Seed of the road phases (the same for every class).
    pub seed: u64,
    /// Linear (bilateral) tyre law instead of the unilateral one.
    pub bilateral: bool,
    /// Samples per track N.
    pub samples: usize,
    /// Sample spacing Δx [m].
    pub dx: f64,
    /// The model's internal step [s].
    pub solver_step: f64,
    /// The model's integration method, an item of `solver.integrator`: `rk4` (default) or
    /// `newmark` (average acceleration, docs/tatra815.md "Newmark integration").
    pub integrator: String,
    /// Tyre contact-length filter [m] (`road.iso.contactLength`; 0 = point contact).
    pub contact_length: f64,
    /// Keep the time histories of the evaluated profile length.
    pub record: bool,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            classes: RoadClass::ALL[..5].to_vec(),
            speed_kmh: 36.0,
            seed: 1,
            bilateral: false,
            samples: 10_240,
            dx: 0.01,
            solver_step: 5e-4,
            integrator: "rk4".into(),
            contact_length: 0.0,
            record: false,
        }
    }
}

impl Config {
    /// The communication step h = Δx/v [s].
    pub fn step(&self) -> f64 {
        self.dx / (self.speed_kmh / 3.6)
    }

    fn validate(&self) -> Result<(), String> {
        if self.classes.is_empty() {
            return Err("no road classes to run".into());
        }
        if !(self.speed_kmh.is_finite() && self.speed_kmh > 0.0 && self.speed_kmh <= 300.0) {
            return Err(format!("speed {} km/h is out of range: give a speed in (0, 300] km/h", self.speed_kmh));
        }
        if self.samples < 16 {
            return Err(format!("{} samples per track are too few (at least 16)", self.samples));
        }
        if !(self.dx.is_finite() && self.dx > 0.0) {
            return Err(format!("dx = {} m must be positive", self.dx));
        }
        if !(self.contact_length.is_finite() && self.contact_length >= 0.0) {
            return Err(format!("contact length {} m must be >= 0", self.contact_length));
        }
        if !(self.solver_step.is_finite() && self.solver_step >= MIN_SOLVER_STEP && self.solver_step <= 0.1) {
            return Err(format!(
                "solver step {} s is out of range: it must be in [{MIN_SOLVER_STEP:e}, 0.1] s (the model's solver.step)",
                self.solver_step
            ));
        }
        if self.dx < source::MIN_DX {
            return Err(format!("dx = {} m is too fine: it must be >= {} m (road.iso.dx)", self.dx, source::MIN_DX));
        }
        if self.samples as f64 > source::MAX_SAMPLES {
            return Err(format!(
                "{} samples per track are too many: at most {:e} (two tracks of N samples take 16·N bytes)",
                self.samples,
                source::MAX_SAMPLES
            ));
        }
        // The work: N communication steps of h = dx/v per class, each of
        // ⌈h/solver_step⌉ RK4 steps (about 0.2 µs each for Tatra815).
        let per_step = (self.step() / self.solver_step - 1e-9).ceil().max(1.0);
        let work = self.classes.len() as f64 * self.samples as f64 * per_step;
        if work > MAX_RK4_STEPS {
            return Err(format!(
                "{} classes × {} samples × {per_step} RK4 steps per sample (h = dx/v = {} s, solver step {} s) = {work:e} \
                 RK4 steps, more than {MAX_RK4_STEPS:e} (a minute or more of computing): use fewer samples, a coarser \
                 dx or a longer solver step",
                self.classes.len(),
                self.samples,
                self.step(),
                self.solver_step
            ));
        }
        Ok(())
    }
}

/// Load statistics of one tyre (forces in N).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreStats {
    /// Tyre name ([`TYRES`]).
    pub name: &'static str,
    /// Static load F_static.
    pub static_load: f64,
    /// Minimum load.
    pub min: f64,
    /// Maximum load.
    pub max: f64,
    /// max − min.
    pub range: f64,
    /// RMS of F − F_static.
    pub rms_dyn: f64,
    /// 95th percentile of F.
    pub p95: f64,
    /// Dynamic load coefficient σ(F)/F_static.
    pub dlc: f64,
    /// mean((F/F_static)⁴).
    pub road_stress_factor: f64,
    /// Fraction of samples in lift-off (0–1).
    pub lift_off_share: f64,
}

/// Time histories of the evaluated profile length (one row per step).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct History {
    /// Time at the end of each step [s] (from the start of the lead-in).
    pub time: Vec<f64>,
    /// Front axle position [m].
    pub x: Vec<f64>,
    /// Tyre loads [N].
    pub force: Vec<[f64; 6]>,
    /// Lift-off flags.
    pub lift: Vec<[bool; 6]>,
}

/// The result for one class.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassResult {
    /// The road class.
    pub class: RoadClass,
    /// S(Ω0) at Ω0 = 1 rad/m [m²/(rad/m)].
    pub s0: f64,
    /// Δu = max − min of the left and right track [m].
    pub track_range: [f64; 2],
    /// Per-tyre statistics, tyre order of [`TYRES`].
    pub tyres: Vec<TyreStats>,
    /// Time histories (when [`Config::record`]).
    pub history: Option<History>,
}

/// The road of one class: two independent tracks.
pub fn road(cfg: &Config, class: RoadClass) -> Result<Profile, String> {
    let mut spec = RoadSpec::from_class(class, cfg.samples as f64 * cfg.dx, cfg.dx, cfg.seed).with_two_tracks(0.0);
    spec.contact_length = (cfg.contact_length > 0.0).then_some(cfg.contact_length);
    generate(&spec).map_err(|e| e.to_string())
}

fn set_enum(m: &mut Tatra815, name: &str, v: i32) -> Result<(), String> {
    let table = Tatra815::table();
    let (_, var) = table.by_name(name).ok_or_else(|| format!("Tatra815 has no variable {name}"))?;
    match &var.kind {
        Kind::Enumeration { set: Some(set), .. } | Kind::Integer { set: Some(set), .. } => {
            set(m, var.arg, v);
            Ok(())
        }
        _ => Err(format!("{name} is not a settable enumeration")),
    }
}

fn set_real(m: &mut Tatra815, name: &str, v: f64) -> Result<(), String> {
    let table = Tatra815::table();
    let (_, var) = table.by_name(name).ok_or_else(|| format!("Tatra815 has no variable {name}"))?;
    match &var.kind {
        Kind::Real { set: Some(set), .. } => {
            set(m, var.arg, v);
            Ok(())
        }
        _ => Err(format!("{name} is not a settable real")),
    }
}

/// [`tyre_stats`] of each of the six tyres from the run's histories: `force[k][j]` and
/// `lift[k][j]` of tyre j ([`TYRES`] order) after step k, `fz0[j]` its static load.
pub fn tyres_stats(fz0: &[f64; 6], force: &[[f64; 6]], lift: &[[bool; 6]]) -> Vec<TyreStats> {
    (0..6)
        .map(|j| {
            let f: Vec<f64> = force.iter().map(|r| r[j]).collect();
            let l: Vec<bool> = lift.iter().map(|r| r[j]).collect();
            tyre_stats(TYRES[j], fz0[j], &f, &l)
        })
        .collect()
}

/// Statistics of one tyre's load samples `f` with lift-off flags.
pub fn tyre_stats(name: &'static str, static_load: f64, f: &[f64], lift: &[bool]) -> TyreStats {
    let n = f.len() as f64;
    let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut sum, mut dyn2, mut r4) = (0.0, 0.0, 0.0);
    for &v in f {
        min = min.min(v);
        max = max.max(v);
        sum += v;
        dyn2 += (v - static_load).powi(2);
        r4 += (v / static_load).powi(4);
    }
    let mean = sum / n;
    let var = f.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let mut sorted = f.to_vec();
    sorted.sort_by(f64::total_cmp);
    TyreStats {
        name,
        static_load,
        min,
        max,
        range: max - min,
        rms_dyn: (dyn2 / n).sqrt(),
        p95: quantile(&sorted, 0.95),
        dlc: var.sqrt() / static_load,
        road_stress_factor: r4 / n,
        lift_off_share: lift.iter().filter(|&&l| l).count() as f64 / n,
    }
}

/// The Tatra 815 model of the study for one class, initialized: the road
/// inside the model (`road.source = iso8608`, the class, seed, N·Δx, Δx,
/// correlation 0), settled on it.
pub fn model(cfg: &Config, class: RoadClass) -> Result<Tatra815, String> {
    cfg.validate()?;
    let seed = i32::try_from(cfg.seed)
        .map_err(|_| format!("seed {} is too large: the model's road.iso.seed is at most {}", cfg.seed, i32::MAX))?;
    let mut m = Tatra815::default();
    set_enum(&mut m, "tyre.contactLaw", if cfg.bilateral { 2 } else { 1 })?;
    set_real(&mut m, "solver.step", cfg.solver_step)?;
    Tatra815::table().set_choice(&mut m, "solver.integrator", &cfg.integrator)?;
    // The road inside the model (road.source = iso8608), as the FMU builds it.
    set_enum(&mut m, "road.source", source::ROAD_SOURCE.value_of("iso8608").unwrap_or(2))?;
    set_enum(&mut m, "road.iso.class", class as i32 + 1)?;
    set_enum(&mut m, "road.iso.seed", seed)?;
    set_real(&mut m, "road.iso.length", cfg.samples as f64 * cfg.dx)?;
    set_real(&mut m, "road.iso.dx", cfg.dx)?;
    set_real(&mut m, "road.iso.correlation", 0.0)?;
    set_real(&mut m, "road.iso.contactLength", cfg.contact_length)?;
    let v = cfg.speed_kmh / 3.6;
    m.set_speed(v);
    // Builds the road and settles the vehicle on it.
    m.initialize(0.0).map_err(|e| format!("class {class:?}: {e}"))?;
    Ok(m)
}

/// Runs one class. `progress(done, total)` is called now and then with the
/// number of steps done.
pub fn run_class(cfg: &Config, class: RoadClass, progress: &mut dyn FnMut(u64, u64)) -> Result<ClassResult, String> {
    let mut m = model(cfg, class)?;
    let road = m.built_road().cloned().ok_or("the model built no road")?;
    let profile = road.profile().ok_or("the model built no ISO 8608 profile")?;
    let fz0 = m.static_loads();
    let n = cfg.samples;
    let h = cfg.step();
    let total = 2 * n as u64;
    let mut force = Vec::with_capacity(n);
    let mut lift = Vec::with_capacity(n);
    let mut hist = cfg.record.then(History::default);
    for k in 0..2 * n {
        let t = k as f64 * h;
        m.do_step(t, h).map_err(|e| format!("class {class:?}, t = {t} s: {e}"))?;
        if k >= n {
            force.push(m.tyre_forces());
            lift.push(m.lift_off());
            if let Some(hh) = hist.as_mut() {
                hh.time.push((k + 1) as f64 * h);
                hh.x.push(m.tyre_positions()[0]);
            }
        }
        if k % 1024 == 0 {
            progress(k as u64, total);
        }
    }
    progress(total, total);
    if let Some(hh) = hist.as_mut() {
        hh.force = force.clone();
        hh.lift = lift.clone();
    }
    let tyres = tyres_stats(&fz0, &force, &lift);
    let range = |z: &[f64]| {
        let (a, b) = z.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        b - a
    };
    Ok(ClassResult {
        class,
        s0: class.s0_mean(),
        track_range: [range(profile.track(Track::Left)), range(profile.track(Track::Right))],
        tyres,
        history: hist,
    })
}

/// The class letter.
pub fn class_letter(c: RoadClass) -> String {
    format!("{c:?}")
}

/// The documented JSON: `{"classes": [ … ]}` (forces in kN, ranges in mm).
pub fn to_json(results: &[ClassResult]) -> serde_json::Value {
    let classes: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            serde_json::json!({
                "class": class_letter(r.class),
                "s0": r.s0,
                "track_range_mm": {"left": r.track_range[0] * 1e3, "right": r.track_range[1] * 1e3},
                "tyres": r.tyres.iter().map(|t| serde_json::json!({
                    "name": t.name,
                    "static_kN": t.static_load / 1e3,
                    "min_kN": t.min / 1e3,
                    "max_kN": t.max / 1e3,
                    "range_kN": t.range / 1e3,
                    "rms_dyn_kN": t.rms_dyn / 1e3,
                    "p95_kN": t.p95 / 1e3,
                    "dlc": t.dlc,
                    "road_stress_factor": t.road_stress_factor,
                    "lift_off_share": t.lift_off_share,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({ "classes": classes })
}

/// Parses `A-E`, `A,C,E`, `C` (letters A–H, either case).
pub fn parse_classes(s: &str) -> Result<Vec<RoadClass>, String> {
    let letter = |t: &str| -> Result<RoadClass, String> {
        let t = t.trim();
        let mut ch = t.chars();
        match (ch.next(), ch.next()) {
            (Some(c), None) => RoadClass::from_letter(c),
            _ => None,
        }
        .ok_or_else(|| format!("'{t}' is not an ISO 8608 road class (A–H)"))
    };
    let mut out = Vec::new();
    for part in s.split(',') {
        if part.trim().is_empty() {
            return Err(format!("empty class in '{s}'"));
        }
        if let Some((a, b)) = part.split_once('-') {
            let (a, b) = (letter(a)?, letter(b)?);
            if a > b {
                return Err(format!("class range '{}' runs backwards", part.trim()));
            }
            out.extend(RoadClass::ALL.iter().copied().filter(|c| *c >= a && *c <= b));
        } else {
            out.push(letter(part)?);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small(bilateral: bool) -> Config {
        Config { bilateral, samples: 2048, ..Default::default() }
    }

    #[test]
    fn parse_classes_forms() {
        use RoadClass::*;
        assert_eq!(parse_classes("A-E").unwrap(), vec![A, B, C, D, E]);
        assert_eq!(parse_classes("a,c,E").unwrap(), vec![A, C, E]);
        assert_eq!(parse_classes("H").unwrap(), vec![H]);
        assert!(parse_classes("E-A").is_err());
        assert!(parse_classes("Z").is_err());
        assert!(parse_classes("A,,B").is_err());
    }

    #[test]
    fn the_models_road_is_the_studys_profile() {
        let cfg = Config { seed: 5, contact_length: 0.2, ..small(false) };
        let m = model(&cfg, RoadClass::C).unwrap();
        assert_eq!(m.built_road().unwrap().profile().unwrap(), &road(&cfg, RoadClass::C).unwrap());
        // Settled on the road (ṙ = 0): the spring forces balance the weight;
        // the tyre dampers (2 000 N·s/m) add c·U̇_j = c·v·∂z/∂x on top.
        let road = m.built_road().unwrap();
        let x = m.tyre_positions();
        let v = cfg.speed_kmh / 3.6;
        let damping: f64 = (0..6).map(|j| 2000.0 * v * road.slope(TYRE_TRACK[j], x[j])).sum();
        assert!(damping.abs() > 1.0, "the road slopes under the tyres: {damping}");
        let sum: f64 = m.tyre_forces().iter().sum();
        assert!((sum - 255_060.0 - damping).abs() < 1e-6 * 255_060.0, "{sum} vs 255 060 + {damping}");
        assert!(model(&Config { seed: 1 << 40, ..cfg }, RoadClass::C).unwrap_err().contains("seed"));
    }

    #[test]
    fn bilateral_ranges_double_per_class() {
        let cfg = small(true);
        let a = run_class(&cfg, RoadClass::A, &mut |_, _| {}).unwrap();
        let b = run_class(&cfg, RoadClass::B, &mut |_, _| {}).unwrap();
        for (ta, tb) in a.tyres.iter().zip(&b.tyres) {
            assert!((tb.range / ta.range - 2.0).abs() < 1e-6, "{}: {} / {}", ta.name, tb.range, ta.range);
            assert!((tb.rms_dyn / ta.rms_dyn - 2.0).abs() < 1e-6);
            assert!(ta.range > 100.0, "the road must excite the tyres: {}", ta.range);
        }
        assert!((b.track_range[0] / a.track_range[0] - 2.0).abs() < 1e-9);
    }
}
