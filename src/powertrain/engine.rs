//! Engine.fmu: a heavy-truck diesel as a torque source for a vehicle model (docs/powertrain.md).
//!
//! Inputs: the throttle (pedal) u ∈ [0, 1] `engine.throttle` and the crankshaft speed ω [rad/s]
//! `engine.speed` (from the vehicle's drive line). Output: the torque on the crankshaft
//! `engine.torque` T [N·m].
//!
//! Quasi-static torque map, the usual mean-value form of an engine in a vehicle model (e.g.
//! Guzzella & Onder, Introduction to Modeling and Control of Internal Combustion Engine Systems,
//! 2nd ed., 2010, §2.1 and §3.4):
//!
//! ```text
//! T_demand(u, ω) = u·T_full(ω) − (1 − u)·T_fric(ω)
//! ```
//!
//! T_full the full-load (net brake) torque, T_fric the motoring (friction and pumping) torque, both
//! tables over ω, linear between rows and held beyond the ends ([`super::curve::Curve`]). At u = 1
//! the engine gives its full-load curve, at u = 0 it drags with its motoring torque.
//!
//! Idle governor (a proportional speed governor with droop): below the idle speed ω_idle the
//! governor opens the fuel rack by
//!
//! ```text
//! u_gov = clamp(K_gov·(ω_idle − ω)/ω_idle, 0, 1),      u_eff = max(clamp(u, 0, 1), u_gov)
//! ```
//!
//! so an engine dragged below idle pushes back with up to its full-load torque (K_gov = 20: full
//! fuel 5 % below idle). The maximum-speed governor is the full-load curve itself: the built-in
//! curve falls to zero torque at its last row (the high-idle speed), as a governed diesel's does.
//!
//! Torque build-up (the turbocharger's boost lag) as a first-order lag with time constant τ, for a
//! rising demand only; a falling demand is followed at once (the injection can cut fuel at once,
//! it cannot make boost pressure):
//!
//! ```text
//! τ dT/dt = T_demand − T      while T < T_demand;      T = T_demand otherwise
//! ```
//!
//! integrated exactly over a communication step with the inputs held:
//! T(t + h) = T_demand + (T(t) − T_demand)·exp(−h/τ) (τ = 0: T follows T_demand at the end of each
//! step). The output is limited by the full-load curve at the current speed,
//! `engine.torque` = min(T, T_full(ω)), so it never exceeds the curve when the speed moves on
//! after a step. At initialization T starts at T_demand of the initial inputs (a steady start).
//!
//! A throttle outside [0, 1] is clamped and reported once in the log (fmi2Warning,
//! category logStatusWarning); `engine.throttleClamped` tells whether the last step's throttle was.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::PathBuf;
use std::sync::Arc;

use super::curve::{read_csv, resolve, Curve};
use crate::model::param as pd;
use crate::model::Lower::Min;
use crate::model::{
    check_step, Context, DefaultExperiment, Model, RealParam, StateReader, StateWriter, StepOutcome, Table, Variability,
};

/// 1 rpm in rad/s.
pub const RPM: f64 = std::f64::consts::PI / 30.0;

/// The built-in full-load and motoring torque of a 12-13 L, about 310 kW Euro VI heavy-truck diesel:
/// rows (speed [rpm], full-load torque [N·m], motoring torque [N·m]).
///
/// Full load: a representative curve built from the published data-sheet shape of current
/// 12-13 L Euro VI truck diesels (a flat torque plateau of about 2100 N·m from 1000 to 1400 rpm,
/// the rated power of about 300-310 kW between 1400 and 1800 rpm, the governor's cut to zero
/// torque at 2100 rpm high idle), not the curve of one particular engine.
/// Motoring: T_fric = FMEP·V_d/(4π) (four-stroke, V_d = 12 L) with a friction mean effective
/// pressure rising from 0.94 bar at 600 rpm to 1.6 bar at 2100 rpm, of the order Heywood reports for
/// motored diesels (Internal Combustion Engine Fundamentals, 1988, ch. 13).
pub const BUILTIN_CURVE: [(f64, f64, f64); 9] = [
    (600.0, 1000.0, 90.0),
    (800.0, 1600.0, 94.0),
    (1000.0, 2100.0, 99.0),
    (1400.0, 2100.0, 110.0),
    (1600.0, 1850.0, 117.0),
    (1800.0, 1590.0, 125.0),
    (1900.0, 1450.0, 130.0),
    (2000.0, 900.0, 137.0),
    (2100.0, 0.0, 153.0),
];

/// The built-in curve as a [`Curve`] over ω [rad/s]: columns full load, motoring [N·m].
pub fn builtin_curve() -> Curve {
    let rows: Vec<(usize, Vec<f64>)> =
        BUILTIN_CURVE.iter().enumerate().map(|(k, &(n, tf, tm))| (k + 1, vec![n * RPM, tf, tm])).collect();
    Curve::from_rows("built-in engine curve", "speed", &rows).expect("the built-in curve is valid")
}

/// Reads `engine.torqueTable`: a CSV with the header `speed_rpm, full_load_Nm, motoring_Nm`
/// (speed in rpm, torques in N·m, motoring torque as a positive drag), strictly increasing in
/// speed, non-negative torques.
pub fn read_torque_table(path: &std::path::Path) -> Result<Curve, String> {
    let shown = path.display().to_string();
    let (header, rows) = read_csv(path, 3)?;
    let want = ["speed_rpm", "full_load_Nm", "motoring_Nm"];
    if header.iter().zip(want).any(|(h, w)| !h.eq_ignore_ascii_case(w)) {
        return Err(format!("{shown}: the header is {header:?}; it must be \"speed_rpm, full_load_Nm, motoring_Nm\""));
    }
    for (line, r) in &rows {
        if !(r[0] >= 0.0) {
            return Err(format!("{shown}:{line}: speed_rpm = {} rpm must be >= 0", r[0]));
        }
        for (c, name) in [(1, "full_load_Nm"), (2, "motoring_Nm")] {
            if !(r[c] >= 0.0) {
                return Err(format!("{shown}:{line}: {name} = {} N.m must be >= 0", r[c]));
            }
        }
    }
    // Checked in rpm (the file's unit), then converted to rad/s.
    let mut c = Curve::from_rows(&shown, "speed_rpm", &rows)?;
    c.x.iter_mut().for_each(|n| *n *= RPM);
    Ok(c)
}

const IDLE: usize = 0;
const GAIN: usize = 1;
const TAU: usize = 2;
const NP: usize = 3;

const PARAMS: [RealParam; NP] = [
    RealParam {
        display: Some("rpm"),
        ..pd("engine.idleSpeed", "rad/s", 600.0 * RPM, Min(1.0), "Idle speed omega_idle the idle governor holds (at least 1 rad/s)")
    },
    pd(
        "engine.governorGain",
        "1",
        20.0,
        Min(0.0),
        "Idle governor gain K_gov: throttle added per relative speed deficit (omega_idle - omega)/omega_idle; 0 = no governor",
    ),
    pd("engine.timeConstant", "s", 0.3, Min(0.0), "Time constant tau of the first-order torque build-up (0: none)"),
];

// The slot array: inputs then outputs.
const THROTTLE: usize = 0;
const SPEED: usize = 1;
const TORQUE: usize = 2;
const DEMAND: usize = 3;
const FULL: usize = 4;
const FRIC: usize = 5;
const POWER: usize = 6;
const U_EFF: usize = 7;
const NSLOT: usize = 8;

/// The Engine model (module documentation).
#[derive(Clone, Debug)]
pub struct Engine {
    p: [f64; NP],
    table_file: String,
    resource_dir: Option<PathBuf>,
    io: [f64; NSLOT],
    /// The torque T [N·m] (the lag's state).
    torque: f64,
    time: f64,
    curve: Arc<Curve>,
    /// The file the curve was read from ("" = built-in).
    built_file: String,
    clamped: bool,
    governing: bool,
    /// A clamp was already reported in the log.
    reported: bool,
    warning: Option<String>,
    dirty: bool,
}

impl Default for Engine {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

impl Engine {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }
    /// Sets `engine.torqueTable`.
    pub fn set_torque_table(&mut self, file: &str) {
        self.table_file = file.to_string();
        self.dirty = true;
    }
    /// The torque curve in use.
    pub fn curve(&self) -> &Curve {
        &self.curve
    }
    /// The torque output min(T, T_full(ω)) [N·m] (after `update_outputs` or a step).
    pub fn torque(&self) -> f64 {
        self.io[TORQUE]
    }
    /// The throttle in use, whether it was clamped, and whether the governor acts, for the held inputs.
    fn throttle_in_use(&self) -> (f64, bool, bool) {
        let u = self.io[THROTTLE];
        let clamped = !(0.0..=1.0).contains(&u);
        let u = u.clamp(0.0, 1.0);
        let idle = self.p[IDLE];
        let u_gov = (self.p[GAIN] * (idle - self.io[SPEED]) / idle).clamp(0.0, 1.0);
        (u.max(u_gov), clamped, u_gov > u)
    }

    /// T_demand and its parts at the held inputs (module documentation).
    fn demand(&mut self) -> f64 {
        let (u, clamped, gov) = self.throttle_in_use();
        let [full, fric] = self.curve.eval::<2>(self.io[SPEED]);
        let io = &mut self.io;
        io[FULL] = full;
        io[FRIC] = fric;
        io[U_EFF] = u;
        io[DEMAND] = u * full - (1.0 - u) * fric;
        self.clamped = clamped;
        self.governing = gov;
        io[DEMAND]
    }

    fn compute_outputs(&mut self) {
        self.demand();
        let t = self.torque.min(self.io[FULL]);
        self.io[TORQUE] = t;
        self.io[POWER] = t * self.io[SPEED];
    }

    fn build_curve(&self) -> Result<Curve, String> {
        if self.table_file.is_empty() {
            return Ok(builtin_curve());
        }
        let path = resolve("engine.torqueTable", &self.table_file, self.resource_dir.as_deref())?;
        read_torque_table(&path).map_err(|e| format!("engine.torqueTable = \"{}\": {e}", self.table_file))
    }
}

impl Model for Engine {
    const IDENTIFIER: &'static str = "Engine";
    const DESCRIPTION: &'static str = "Heavy-truck diesel engine: full-load and motoring torque over speed, idle governor, first-order torque build-up; throttle and speed in, torque out";
    const VERSION: &'static str = "1.0";

    fn new(ctx: &Context) -> Self {
        let mut m = Engine {
            p: std::array::from_fn(|k| PARAMS[k].default),
            table_file: String::new(),
            resource_dir: ctx.resource_dir.clone(),
            io: [0.0; NSLOT],
            torque: 0.0,
            time: 0.0,
            curve: Arc::new(builtin_curve()),
            built_file: String::new(),
            clamped: false,
            governing: false,
            reported: false,
            warning: None,
            dirty: false,
        };
        m.io[SPEED] = PARAMS[IDLE].default;
        m.torque = m.demand();
        m.compute_outputs();
        m
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        t.real_params(
            &PARAMS,
            |m: &Self, k| m.p[k],
            |m, k, v| {
                m.p[k] = v;
                m.dirty = true;
            },
        );
        t.string(
            "engine.torqueTable",
            "CSV of the torque curves (header speed_rpm, full_load_Nm, motoring_Nm; strictly increasing speed), absolute or relative to the FMU's resources folder; empty: the built-in 12 L Euro VI truck diesel",
            |m: &Self, _| m.table_file.clone(),
        )
        .parameter(Variability::Fixed)
        .start_str("", |m, _, v| m.set_torque_table(v));
        t.real_slot(
            "engine.throttle",
            "Throttle (accelerator pedal) u, 0 to 1; outside it is clamped and reported once",
            "1",
            THROTTLE,
        )
        .input_slot(0.0);
        t.real_slot("engine.speed", "Crankshaft speed omega (from the vehicle's drive line)", "rad/s", SPEED)
            .input_slot(PARAMS[IDLE].default)
            .display_unit("rpm");
        let ins = ["engine.throttle", "engine.speed"];
        t.real_slot(
            "engine.torque",
            "Torque on the crankshaft min(T, T_full(omega)): T the first-order build-up of the demand",
            "N.m",
            TORQUE,
        )
        .depends_on(&ins[1..]);
        t.real_slot(
            "engine.torqueDemand",
            "Torque demand u_eff*T_full - (1 - u_eff)*T_fric at the current inputs",
            "N.m",
            DEMAND,
        )
        .depends_on(&ins);
        t.real_slot("engine.fullLoadTorque", "Full-load torque T_full at the current speed", "N.m", FULL)
            .depends_on(&ins[1..]);
        t.real_slot(
            "engine.motoringTorque",
            "Motoring (friction and pumping) torque T_fric at the current speed, a drag",
            "N.m",
            FRIC,
        )
        .depends_on(&ins[1..]);
        t.real_slot("engine.power", "Power T*omega on the crankshaft", "W", POWER)
            .depends_on(&ins[1..])
            .display_unit("kW");
        t.real_slot("engine.throttleInUse", "Throttle in use u_eff = max(clamp(u, 0, 1), u_gov)", "1", U_EFF)
            .depends_on(&ins);
        t.boolean("engine.throttleClamped", "The throttle input is outside 0 to 1 and is clamped", |m: &Self, _| {
            m.clamped
        })
        .depends_on(&ins[..1]);
        t.boolean("engine.governorActive", "The idle governor adds throttle (speed below idle)", |m: &Self, _| {
            m.governing
        })
        .depends_on(&ins);
        t.real(
            "engine.maxSpeed",
            "Speed of the last row of the torque table (high idle for the built-in curve)",
            "rad/s",
            |m: &Self, _| m.curve.x[m.curve.x.len() - 1],
        )
        .calculated_parameter()
        .display_unit("rpm");
        t.real("engine.peakTorque", "Largest full-load torque of the table", "N.m", |m: &Self, _| m.curve.max(0))
            .calculated_parameter();
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 2.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "A heavy-truck diesel as a torque source: the torque demand is u*T_full(omega) - (1 - u)*T_fric(omega) from \
         the full-load and motoring torque tables over the crankshaft speed (engine.torqueTable, or the built-in \
         12 L, 310 kW Euro VI curve), an idle governor opens the throttle below the idle speed, and the torque \
         builds up with a first-order lag (engine.timeConstant). A throttle outside 0 to 1 is clamped and reported \
         once in the log. See docs/powertrain.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(self.p[k])?;
        }
        if self.built_file != self.table_file || self.dirty {
            self.curve = Arc::new(self.build_curve()?);
            self.built_file = self.table_file.clone();
        }
        let top = self.curve.x[self.curve.x.len() - 1];
        if !(self.p[IDLE] < top) {
            return Err(format!(
                "engine.idleSpeed = {} rad/s ({:.0} rpm) must be below the table's last speed {top} rad/s ({:.0} rpm)",
                self.p[IDLE],
                self.p[IDLE] / RPM,
                top / RPM
            ));
        }
        self.time = start_time;
        self.dirty = false;
        self.torque = self.demand();
        self.compute_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    /// T(t + h) = T_demand + (T(t) − T_demand)·exp(−h/τ) for a rising demand, else T_demand; inputs
    /// held over the step.
    fn do_step(&mut self, _t: f64, h: f64) -> Result<StepOutcome, String> {
        check_step(self.dirty, h)?;
        let target = self.demand();
        if self.clamped && !self.reported {
            self.reported = true;
            self.warning = Some(format!(
                "engine.throttle = {} at t = {} s is outside 0 to 1: clamped to {} (reported once)",
                self.io[THROTTLE],
                self.time,
                self.io[THROTTLE].clamp(0.0, 1.0)
            ));
        }
        let tau = self.p[TAU];
        let decay = if tau > 0.0 { (-h / tau).exp() } else { 0.0 };
        self.torque = if target > self.torque { target + (self.torque - target) * decay } else { target };
        self.time += h;
        self.compute_outputs();
        Ok(StepOutcome::Done)
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        w.f64s(&self.p);
        w.str(&self.table_file);
        w.str(&self.built_file);
        w.f64s(&self.curve.x);
        w.f64s(&self.curve.ys[0]);
        w.f64s(&self.curve.ys[1]);
        w.f64s(&self.io);
        w.f64(self.torque);
        w.f64(self.time);
        w.bool(self.clamped);
        w.bool(self.governing);
        w.bool(self.reported);
        w.bool(self.dirty);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        r.f64s_into(&mut m.p)?;
        m.table_file = r.str()?;
        m.built_file = r.str()?;
        let x = r.f64s()?;
        let full = r.f64s()?;
        let fric = r.f64s()?;
        if full.len() != x.len() || fric.len() != x.len() {
            return Err("serialized state is corrupt: torque table columns of different lengths".into());
        }
        let rows: Vec<(usize, Vec<f64>)> = (0..x.len()).map(|k| (k + 1, vec![x[k], full[k], fric[k]])).collect();
        m.curve = Arc::new(Curve::from_rows("serialized state: torque table", "speed", &rows)?);
        r.f64s_into(&mut m.io)?;
        m.torque = r.f64()?;
        m.time = r.f64()?;
        m.clamped = r.bool()?;
        m.governing = r.bool()?;
        m.reported = r.bool()?;
        m.dirty = r.bool()?;
        m.warning = None;
        r.finish()?;
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stepped(u: f64, rpm: f64, steps: usize) -> Engine {
        let mut e = Engine::default();
        e.initialize(0.0).unwrap();
        e.set_real("engine.throttle", u).unwrap();
        e.set_real("engine.speed", rpm * RPM).unwrap();
        for k in 0..steps {
            e.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        e
    }

    #[test]
    fn full_throttle_builds_up_to_the_full_load_curve_with_the_time_constant() {
        let mut e = Engine::default();
        e.initialize(0.0).unwrap();
        e.set_real("engine.speed", 1200.0 * RPM).unwrap();
        e.update_outputs();
        let t0 = e.torque();
        assert_eq!(t0, -90.0, "starts steady at the initial inputs: idle speed, throttle 0, the drag at 600 rpm");
        e.set_real("engine.throttle", 1.0).unwrap();
        // One time constant (0.3 s in 300 steps of 1 ms): 1 − e⁻¹ of the way.
        for k in 0..300 {
            e.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let want = 2100.0 + (t0 - 2100.0) * (-1.0f64).exp();
        assert!((e.torque() - want).abs() < 1e-9, "{} vs {want}", e.torque());
        let e = stepped(1.0, 1200.0, 5000);
        assert!((e.torque() - 2100.0).abs() < 1e-3, "{}", e.torque());
        // Half throttle at 1800 rpm: halfway between the drag and the full load.
        let e = stepped(0.5, 1800.0, 5000);
        assert!((e.torque() - 0.5 * (1590.0 - 125.0)).abs() < 1e-3, "{}", e.torque());
    }

    #[test]
    fn the_idle_governor_pushes_back_below_idle_and_the_curve_cuts_at_high_idle() {
        let e = stepped(0.0, 600.0 * 0.97, 5000);
        assert!(e.governing && e.io[U_EFF] > 0.5, "3 % below idle: u_gov = 0.6: {}", e.io[U_EFF]);
        assert!(e.torque() > 0.0);
        let e = stepped(0.0, 650.0, 5000);
        assert!(!e.governing && e.torque() < 0.0, "above idle, closed throttle: drag {}", e.torque());
        let e = stepped(1.0, 2150.0, 5000);
        assert!(e.torque() < 0.0, "beyond high idle no torque but the drag: {}", e.torque());
    }

    #[test]
    fn a_throttle_outside_0_1_is_clamped_and_reported_once() {
        let mut e = Engine::default();
        e.initialize(0.0).unwrap();
        e.set_real("engine.throttle", 1.7).unwrap();
        e.set_real("engine.speed", 1200.0 * RPM).unwrap();
        let mut warnings = Vec::new();
        for k in 0..100 {
            e.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            warnings.extend(e.take_warning());
        }
        e.set_real("engine.throttle", -0.2).unwrap();
        e.do_step(0.1, 1e-3).unwrap();
        warnings.extend(e.take_warning());
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(warnings[0].contains("engine.throttle = 1.7") && warnings[0].contains("clamped to 1"), "{warnings:?}");
        assert!(e.clamped && e.io[U_EFF] == 0.0);
    }

    #[test]
    fn a_torque_table_not_increasing_in_speed_is_refused_naming_the_row() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.csv");
        std::fs::write(&p, "speed_rpm, full_load_Nm, motoring_Nm\n600, 1000, 90\n1200, 2000, 100\n1100, 1900, 110\n")
            .unwrap();
        let mut e = Engine::new(&Context { resource_dir: Some(dir.path().to_path_buf()) });
        e.set_torque_table("t.csv");
        let err = e.initialize(0.0).unwrap_err();
        assert!(
            err.contains("engine.torqueTable = \"t.csv\"")
                && err.contains("t.csv:4")
                && err.contains("speed_rpm = 1100 is not greater than the previous row's 1200"),
            "{err}"
        );
        std::fs::write(&p, "speed_rpm, full_load_Nm, motoring_Nm\n600, 1000, 90\n1200, -5, 100\n").unwrap();
        let err = e.initialize(0.0).unwrap_err();
        assert!(err.contains("t.csv:3") && err.contains("full_load_Nm = -5"), "{err}");
        std::fs::write(&p, "rpm, T, F\n600, 1000, 90\n1200, 5, 100\n").unwrap();
        assert!(e.initialize(0.0).unwrap_err().contains("header"));
        std::fs::write(&p, "speed_rpm, full_load_Nm, motoring_Nm\n500, 1000, 90\n2500, 3000, 100\n").unwrap();
        e.initialize(0.0).unwrap();
        let [full, fric] = e.curve().eval::<2>(1500.0 * RPM);
        assert!((full - 2000.0).abs() < 1e-9 && (fric - 95.0).abs() < 1e-12, "{full} {fric}");
        e.set_torque_table("missing.csv");
        assert!(e.initialize(0.0).unwrap_err().contains("missing.csv"));
    }

    #[test]
    fn the_builtin_curve_is_a_310_kw_engine() {
        let c = builtin_curve();
        let pmax = (600..=2100).map(|n| n as f64 * RPM).map(|w| w * c.eval::<2>(w)[0]).fold(0.0, f64::max);
        assert!((300e3..320e3).contains(&pmax), "{pmax} W");
        assert_eq!(c.max(0), 2100.0);
    }

    #[test]
    fn state_round_trip_is_bit_exact() {
        let mut a = stepped(0.6, 1300.0, 100);
        let mut w = StateWriter::default();
        a.save_state(&mut w);
        let mut b = Engine::default();
        b.load_state(&mut StateReader::new(&w.buf)).unwrap();
        for k in 0..100 {
            a.do_step(0.1 + k as f64 * 1e-3, 1e-3).unwrap();
            b.do_step(0.1 + k as f64 * 1e-3, 1e-3).unwrap();
        }
        assert_eq!(a.torque().to_bits(), b.torque().to_bits());
        assert!(b.load_state(&mut StateReader::new(&w.buf[..w.buf.len() - 1])).is_err());
    }
}
