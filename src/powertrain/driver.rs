//! Driver.fmu: a longitudinal driver — speed control with throttle and brake, and a gear-shift
//! schedule on engine speed (docs/powertrain.md).
//!
//! Target speed v_t: `driver.targetSpeed`, or a schedule `driver.schedule` (CSV over time or over
//! distance, linear between rows, held beyond the ends; [`super::curve`]), plus a step of
//! `driver.step.height` Δv at `driver.step.time` t_s (the speed step of a step-response test,
//! set by numbers alone, so that every master can bind it):
//!
//! ```text
//! v_t(t) = max(v_base(t) + Δv·H(t − t_s), 0) from t_s on, v_base(t) before,   H(τ) = 1 for τ ≥ −1e-9 s
//! ```
//!
//! (the 1 ns allowance: a master that adds up its steps, as fmpy does, reaches 30 s as
//! 29.999999999996 s; it must see the step at the same communication point as one that
//! multiplies.)
//!
//! Speed controller: a PI controller sampled at the communication points, its output split into
//! throttle and brake (one pedal signal, as a driver model in a longitudinal vehicle simulation;
//! Åström & Hägglund, Advanced PID Control, 2006, §3.5 for the anti-windup):
//!
//! ```text
//! e = v_t − v,   c = clamp(K_p·e + K_i·I, −1, 1)
//! throttle u = max(c, 0),   brake torque M_b = max(−c, 0)·M_b,max
//! dI/dt = e, except while c is saturated and e drives it further (conditional integration)
//! ```
//!
//! I is integrated over each communication step with e held (I ← I + e·h); the outputs follow the
//! inputs directly (K_p·e). At the start I = c_0/K_i (c_0 = `driver.throttle0`), so a vehicle
//! started at its target speed is not first dragged to a stop of the throttle.
//!
//! Shift schedule on the engine speed ω (input `engine.speed`), checked at the start of each
//! communication step: ω > ω_up in gear g < N → g + 1; ω < ω_down in gear g > 1 → g − 1; at most
//! one shift per `driver.shift.minInterval` (the hysteresis is the band ω_down < ω < ω_up and the
//! dwell time). Output `drive.gearCommand` g ∈ 1 … N. An upshift speed not above the downshift speed
//! is refused at initialization.
//!
//! Torque interruption of a shift (`driver.shift.duration` T_s, 0 by default: none), as in an
//! automated manual gearbox whose clutch opens for the shift: a shift decided at t_s cuts the
//! throttle to 0 at the communication points t_s < t ≤ t_s + T_s (output `driver.shifting`), and
//! I is held over the steps that end there (the speed lost with the clutch open does not wind it
//! up). T_s ≤ `driver.shift.minInterval`, so one interruption ends before the next shift.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::PathBuf;
use std::sync::Arc;

use super::curve::{read_csv, resolve, Curve};
use super::engine::RPM;
use crate::model::param as pd;
use crate::model::Lower::{Any, Min};
use crate::model::{
    check_step, Context, DefaultExperiment, Model, RealParam, StateReader, StateWriter, StepOutcome, Table, Variability,
};

const TARGET: usize = 0;
const KP: usize = 1;
const KI: usize = 2;
const C0: usize = 3;
const BRAKE_MAX: usize = 4;
const UP: usize = 5;
const DOWN: usize = 6;
const DWELL: usize = 7;
const STEP_TIME: usize = 8;
const STEP_HEIGHT: usize = 9;
const SHIFT_TIME: usize = 10;
const NP: usize = 11;

const PARAMS: [RealParam; NP] = [
    RealParam {
        display: Some("km/h"),
        ..pd("driver.targetSpeed", "m/s", 10.0, Min(0.0), "Target speed v_t when driver.schedule is empty")
    },
    pd(
        "driver.kp",
        "s/m",
        0.3,
        Min(0.0),
        "Proportional gain K_p: pedal (throttle or brake fraction) per m/s of speed error",
    ),
    pd("driver.ki", "1/m", 0.05, Min(0.0), "Integral gain K_i: pedal per metre of integrated speed error"),
    RealParam {
        max: Some(1.0),
        ..pd(
            "driver.throttle0",
            "1",
            0.0,
            Min(-1.0),
            "Pedal c_0 at zero speed error at the start (the integrator's start value I = c_0/K_i; negative brakes)",
        )
    },
    pd("driver.brakeTorqueMax", "N.m", 10_000.0, Min(0.0), "Brake torque M_b,max at full brake pedal"),
    RealParam {
        display: Some("rpm"),
        ..pd(
            "driver.shift.upSpeed",
            "rad/s",
            1500.0 * RPM,
            Min(0.0),
            "Engine speed omega_up above which the driver shifts up",
        )
    },
    RealParam {
        display: Some("rpm"),
        ..pd(
            "driver.shift.downSpeed",
            "rad/s",
            1000.0 * RPM,
            Min(0.0),
            "Engine speed omega_down below which the driver shifts down (below omega_up)",
        )
    },
    pd("driver.shift.minInterval", "s", 1.0, Min(0.0), "Least time between two shifts"),
    pd("driver.step.time", "s", 0.0, Any, "Time t_s of the target-speed step"),
    RealParam {
        display: Some("km/h"),
        ..pd("driver.step.height", "m/s", 0.0, Any, "Target-speed step dv added from driver.step.time on (0: no step)")
    },
    pd(
        "driver.shift.duration",
        "s",
        0.0,
        Min(0.0),
        "Torque interruption T_s of a shift: the throttle is 0 and the integrator held for T_s after each shift (0: no interruption; at most driver.shift.minInterval)",
    ),
];

const GEARS: usize = 0;
const GEAR0: usize = 1;
const NI: usize = 2;
const MAX_GEARS: i32 = 32;

// The slot array: inputs then outputs.
const V: usize = 0;
const X: usize = 1;
const OMEGA: usize = 2;
const THROTTLE: usize = 3;
const BRAKE: usize = 4;
const V_T: usize = 5;
const ERR: usize = 6;
const NSLOT: usize = 7;

/// What the target speed is scheduled over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    Time,
    Distance,
}

/// A target-speed schedule: v_t [m/s] over time [s] or distance [m].
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    pub axis: Axis,
    pub curve: Curve,
}

/// Reads `driver.schedule`: a CSV with the header `time_s, speed_kmh` or `distance_m, speed_kmh`
/// (`speed_mps` for m/s), strictly increasing in its first column, speeds ≥ 0.
pub fn read_schedule(path: &std::path::Path) -> Result<Schedule, String> {
    let shown = path.display().to_string();
    let (h, rows) = read_csv(path, 2)?;
    let axis = match h[0].to_ascii_lowercase().as_str() {
        "time_s" => Axis::Time,
        "distance_m" => Axis::Distance,
        _ => return Err(format!("{shown}: the first column is {:?}; it must be time_s or distance_m", h[0])),
    };
    let scale = match h[1].to_ascii_lowercase().as_str() {
        "speed_kmh" => 1.0 / 3.6,
        "speed_mps" => 1.0,
        _ => return Err(format!("{shown}: the second column is {:?}; it must be speed_kmh or speed_mps", h[1])),
    };
    for (line, r) in &rows {
        if !(r[1] >= 0.0) {
            return Err(format!("{shown}:{line}: {} = {} must be >= 0", h[1], r[1]));
        }
    }
    let rows: Vec<(usize, Vec<f64>)> = rows.into_iter().map(|(l, r)| (l, vec![r[0], r[1] * scale])).collect();
    Ok(Schedule { axis, curve: Curve::from_rows(&shown, &h[0], &rows)? })
}

/// The Driver model (module documentation).
#[derive(Clone, Debug)]
pub struct Driver {
    p: [f64; NP],
    pi: [i32; NI],
    schedule_file: String,
    resource_dir: Option<PathBuf>,
    schedule: Option<Arc<Schedule>>,
    io: [f64; NSLOT],
    /// The integrated speed error I [m].
    integral: f64,
    gear: i32,
    shifts: i32,
    last_shift: f64,
    time: f64,
    dirty: bool,
}

impl Default for Driver {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

impl Driver {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }
    /// Sets an Integer parameter by name.
    pub fn set_int(&mut self, name: &str, v: i32) -> Result<(), String> {
        Self::table().set_choice(self, name, &v.to_string())
    }
    /// Sets `driver.schedule`.
    pub fn set_schedule(&mut self, file: &str) {
        self.schedule_file = file.to_string();
        self.dirty = true;
    }
    /// The gear commanded.
    pub fn gear(&self) -> i32 {
        self.gear
    }
    /// (throttle, brake torque [N·m]) at the current inputs.
    pub fn pedals(&self) -> (f64, f64) {
        (self.io[THROTTLE], self.io[BRAKE])
    }

    fn target(&self) -> f64 {
        let base = match &self.schedule {
            None => self.p[TARGET],
            Some(s) => {
                let at = match s.axis {
                    Axis::Time => self.time,
                    Axis::Distance => self.io[X],
                };
                s.curve.eval::<1>(at)[0]
            }
        };
        if self.time >= self.p[STEP_TIME] - 1e-9 {
            (base + self.p[STEP_HEIGHT]).max(0.0)
        } else {
            base
        }
    }

    /// The unsaturated pedal K_p·e + K_i·I.
    fn pedal(&self, e: f64, integral: f64) -> f64 {
        self.p[KP] * e + self.p[KI] * integral
    }

    /// Whether the outputs at the current time fall in a shift's torque interruption: a shift
    /// decided at the communication point t_s (its gear command shows from the next point on)
    /// cuts the throttle at the points t with t_s < t ≤ t_s + T_s (+ 1 ns, as the target step:
    /// a master that adds up its steps reaches t_s + T_s a few ulps early). Never for T_s = 0.
    fn shifting(&self) -> bool {
        let ts = self.p[SHIFT_TIME];
        ts > 0.0 && self.time > self.last_shift && self.time <= self.last_shift + ts + 1e-9
    }

    fn compute_outputs(&mut self) {
        let vt = self.target();
        let e = vt - self.io[V];
        let c = self.pedal(e, self.integral).clamp(-1.0, 1.0);
        let cut = self.shifting();
        let io = &mut self.io;
        io[V_T] = vt;
        io[ERR] = e;
        io[THROTTLE] = if cut { 0.0 } else { c.max(0.0) };
        io[BRAKE] = (-c).max(0.0) * self.p[BRAKE_MAX];
    }

    fn check(&self) -> Result<(), String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(self.p[k])?;
        }
        let (up, down) = (self.p[UP], self.p[DOWN]);
        if !(up > down) {
            return Err(format!(
                "driver.shift.upSpeed = {up} rad/s ({:.0} rpm) must be above driver.shift.downSpeed = {down} rad/s ({:.0} rpm): the band between them is the shift hysteresis",
                up / RPM,
                down / RPM
            ));
        }
        let (n, g0) = (self.pi[GEARS], self.pi[GEAR0]);
        if !(1..=MAX_GEARS).contains(&n) {
            return Err(format!("driver.gears = {n} must be in [1, {MAX_GEARS}]"));
        }
        if !(1..=n).contains(&g0) {
            return Err(format!("driver.gear0 = {g0} must be in [1, driver.gears = {n}]"));
        }
        if self.p[SHIFT_TIME] > self.p[DWELL] {
            return Err(format!(
                "driver.shift.duration = {} s must not exceed driver.shift.minInterval = {} s: a shift would start while the last one still interrupts the torque",
                self.p[SHIFT_TIME], self.p[DWELL]
            ));
        }
        if self.p[KI] == 0.0 && self.p[C0] != 0.0 {
            return Err(format!(
                "driver.throttle0 = {} needs an integral gain: driver.ki = 0 (the pedal at zero error is K_i*I)",
                self.p[C0]
            ));
        }
        Ok(())
    }
}

impl Model for Driver {
    const IDENTIFIER: &'static str = "Driver";
    const DESCRIPTION: &'static str = "Longitudinal driver: PI speed control with anti-windup to throttle and brake torque, gear-shift schedule on engine speed";
    const VERSION: &'static str = "1.1";

    fn new(ctx: &Context) -> Self {
        let mut m = Driver {
            p: std::array::from_fn(|k| PARAMS[k].default),
            pi: [12, 1],
            schedule_file: String::new(),
            resource_dir: ctx.resource_dir.clone(),
            schedule: None,
            io: [0.0; NSLOT],
            integral: 0.0,
            gear: 1,
            shifts: 0,
            last_shift: f64::NEG_INFINITY,
            time: 0.0,
            dirty: false,
        };
        m.io[V] = PARAMS[TARGET].default;
        m.io[OMEGA] = 1200.0 * RPM;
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
        t.integer("driver.gears", "Number of gears N (gears 1 to N)", |m: &Self, _| m.pi[GEARS])
            .parameter(Variability::Fixed)
            .start_int(12, |m, _, v| {
                m.pi[GEARS] = v;
                m.dirty = true;
            })
            .int_range(1, MAX_GEARS);
        t.integer("driver.gear0", "Gear at the start (1 to driver.gears)", |m: &Self, _| m.pi[GEAR0])
            .parameter(Variability::Fixed)
            .start_int(1, |m, _, v| {
                m.pi[GEAR0] = v;
                m.dirty = true;
            })
            .int_range(1, MAX_GEARS);
        t.string(
            "driver.schedule",
            "CSV target-speed schedule (header time_s or distance_m, then speed_kmh or speed_mps), absolute or relative to the FMU's resources folder; empty: driver.targetSpeed",
            |m: &Self, _| m.schedule_file.clone(),
        )
        .parameter(Variability::Fixed)
        .start_str("", |m, _, v| m.set_schedule(v));
        t.real_slot("vehicle.speed", "Vehicle speed v", "m/s", V)
            .input_slot(PARAMS[TARGET].default)
            .display_unit("km/h");
        t.real_slot("vehicle.x", "Distance travelled (for a schedule over distance)", "m", X).input_slot(0.0);
        t.real_slot("engine.speed", "Engine speed omega (for the shift schedule)", "rad/s", OMEGA)
            .input_slot(1200.0 * RPM)
            .display_unit("rpm");
        let ins = ["vehicle.speed", "vehicle.x"];
        t.real_slot(
            "engine.throttle",
            "Throttle u = max(c, 0); 0 in a shift's torque interruption (driver.shifting)",
            "1",
            THROTTLE,
        )
        .depends_on(&ins);
        t.real_slot("brake.torque", "Brake torque M_b = max(-c, 0)*M_b,max", "N.m", BRAKE).depends_on(&ins);
        t.real_slot("driver.target", "Target speed v_t in use", "m/s", V_T).depends_on(&ins[1..]).display_unit("km/h");
        t.real_slot("driver.speedError", "Speed error e = v_t - v", "m/s", ERR).depends_on(&ins).display_unit("km/h");
        t.real("driver.integral", "Integrated speed error I (the controller's state)", "m", |m: &Self, _| m.integral)
            .depends_on(&[]);
        t.integer(
            "drive.gearCommand",
            "Gear commanded, 1 to driver.gears (for the vehicle's gear input)",
            |m: &Self, _| m.gear,
        )
        .depends_on(&[]);
        t.integer("driver.shiftCount", "Number of shifts so far", |m: &Self, _| m.shifts).depends_on(&[]);
        t.boolean(
            "driver.shifting",
            "In a shift's torque interruption (driver.shift.duration after a shift): throttle 0, integrator held",
            |m: &Self, _| m.shifting(),
        )
        .depends_on(&[]);
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 10.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "A longitudinal driver: a PI speed controller with conditional-integration anti-windup turns the speed error \
         against a target (driver.targetSpeed or a CSV schedule over time or distance) into a throttle (0 to 1) and \
         a brake torque; a shift schedule on the engine speed (up- and downshift speeds with hysteresis and a least \
         time between shifts) commands gears 1 to driver.gears, with an optional torque interruption (throttle 0) \
         of driver.shift.duration after each shift. See docs/powertrain.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.check()?;
        self.schedule = if self.schedule_file.is_empty() {
            None
        } else {
            let path = resolve("driver.schedule", &self.schedule_file, self.resource_dir.as_deref())?;
            Some(Arc::new(
                read_schedule(&path).map_err(|e| format!("driver.schedule = \"{}\": {e}", self.schedule_file))?,
            ))
        };
        self.time = start_time;
        self.integral = if self.p[KI] > 0.0 { self.p[C0] / self.p[KI] } else { 0.0 };
        self.gear = self.pi[GEAR0];
        self.shifts = 0;
        self.last_shift = f64::NEG_INFINITY;
        self.dirty = false;
        self.compute_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        check_step(self.dirty, h)?;
        // The shift schedule on the engine speed at t.
        let w = self.io[OMEGA];
        if t - self.last_shift >= self.p[DWELL] {
            let g = self.gear;
            if w > self.p[UP] && g < self.pi[GEARS] {
                self.gear = g + 1;
            } else if w < self.p[DOWN] && g > 1 {
                self.gear = g - 1;
            }
            if self.gear != g {
                self.shifts += 1;
                self.last_shift = t;
            }
        }
        // Conditional integration of e held over the step, held during a torque interruption
        // (the steps whose end falls in it): the speed lost while the clutch is open must not
        // wind the integrator up.
        let e = self.target() - self.io[V];
        let next = self.integral + e * h;
        let c = self.pedal(e, next);
        self.time = t + h;
        if !((c > 1.0 && e > 0.0) || (c < -1.0 && e < 0.0) || self.shifting()) {
            self.integral = next;
        }
        self.compute_outputs();
        Ok(StepOutcome::Done)
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        w.f64s(&self.p);
        w.i32s_fixed(&self.pi);
        w.str(&self.schedule_file);
        w.option(self.schedule.as_deref(), |w, s| {
            w.bool(s.axis == Axis::Distance);
            w.f64s(&s.curve.x);
            w.f64s(&s.curve.ys[0]);
        });
        w.f64s(&self.io);
        w.f64(self.integral);
        w.i32(self.gear);
        w.i32(self.shifts);
        w.f64(self.last_shift);
        w.f64(self.time);
        w.bool(self.dirty);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        r.f64s_into(&mut m.p)?;
        r.i32s_fixed_into(&mut m.pi)?;
        m.schedule_file = r.str()?;
        m.schedule = r.option(|r| {
            let axis = if r.bool()? { Axis::Distance } else { Axis::Time };
            let x = r.f64s()?;
            let y = r.f64s()?;
            if x.len() != y.len() {
                return Err("serialized state is corrupt: schedule columns of different lengths".into());
            }
            let rows: Vec<(usize, Vec<f64>)> =
                x.iter().zip(&y).enumerate().map(|(k, (a, b))| (k + 1, vec![*a, *b])).collect();
            Ok(Arc::new(Schedule { axis, curve: Curve::from_rows("serialized state: schedule", "x", &rows)? }))
        })?;
        r.f64s_into(&mut m.io)?;
        m.integral = r.f64()?;
        m.gear = r.i32()?;
        m.shifts = r.i32()?;
        m.last_shift = r.f64()?;
        m.time = r.f64()?;
        m.dirty = r.bool()?;
        r.finish()?;
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_upshift_speed_below_the_downshift_speed_is_refused_naming_both() {
        let mut d = Driver::default();
        d.set_real("driver.shift.upSpeed", 900.0 * RPM).unwrap();
        let e = d.initialize(0.0).unwrap_err();
        assert!(
            e.contains("driver.shift.upSpeed = 94.2") && e.contains("(900 rpm)") && e.contains("(1000 rpm)"),
            "{e}"
        );
        d.set_real("driver.shift.upSpeed", 1000.0 * RPM).unwrap();
        assert!(d.initialize(0.0).is_err(), "equal speeds leave no hysteresis");
        d.set_real("driver.shift.upSpeed", 1600.0 * RPM).unwrap();
        d.set_int("driver.gear0", 13).unwrap();
        assert!(d.initialize(0.0).unwrap_err().contains("driver.gear0 = 13"));
    }

    #[test]
    fn pi_splits_into_throttle_and_brake_and_the_integrator_does_not_wind_up() {
        let mut d = Driver::default();
        d.initialize(0.0).unwrap();
        d.set_real("vehicle.speed", 8.0).unwrap();
        d.update_outputs();
        assert_eq!(d.pedals(), (0.3 * 2.0, 0.0));
        d.set_real("vehicle.speed", 12.0).unwrap();
        d.update_outputs();
        assert_eq!(d.pedals(), (0.0, 0.3 * 2.0 * 10_000.0));
        // 20 m/s below the target for 100 s: the pedal is saturated, the integral stays put.
        d.set_real("vehicle.speed", 0.0).unwrap();
        for k in 0..1000 {
            d.do_step(k as f64 * 0.1, 0.1).unwrap();
        }
        assert_eq!(d.pedals().0, 1.0);
        assert!(d.integral < 1.0 / 0.05, "bounded by the saturation: {}", d.integral);
        // Back at the target: the pedal returns below 1 at once (no wound-up integral to unwind).
        d.set_real("vehicle.speed", 10.0).unwrap();
        d.update_outputs();
        assert!(d.pedals().0 < 1.0, "{:?}", d.pedals());
    }

    #[test]
    fn shifts_with_hysteresis_and_dwell() {
        let mut d = Driver::default();
        d.set_int("driver.gears", 3).unwrap();
        d.initialize(0.0).unwrap();
        let mut t = 0.0;
        let mut run = |d: &mut Driver, rpm: f64, secs: f64| {
            d.set_real("engine.speed", rpm * RPM).unwrap();
            for _ in 0..(secs / 0.01).round() as usize {
                d.do_step(t, 0.01).unwrap();
                t += 0.01;
            }
        };
        run(&mut d, 1200.0, 5.0);
        assert_eq!(d.gear(), 1, "inside the band: no shift");
        run(&mut d, 1600.0, 0.5);
        assert_eq!(d.gear(), 2, "one upshift, then the dwell");
        run(&mut d, 1600.0, 5.0);
        assert_eq!(d.gear(), 3, "never above driver.gears");
        run(&mut d, 900.0, 10.0);
        assert_eq!((d.gear(), d.shifts), (1, 4));
    }

    /// A shift decided at t_s (engine speed above ω_up) with T_s = 0.2 s and 1 ms steps: the
    /// throttle is 0 and the integrator held at exactly the communication points t_s + h …
    /// t_s + T_s (the gear command shows from t_s + h on), and `driver.shifting` says so; with
    /// T_s = 0 the same run never cuts and its outputs are the run without the parameter's use.
    /// A duration above the dwell is refused naming both.
    #[test]
    fn a_shift_interrupts_the_torque_for_its_duration() {
        let run = |ts: f64| {
            let mut d = Driver::default();
            d.set_real("driver.shift.duration", ts).unwrap();
            d.initialize(0.0).unwrap();
            // 2 m/s below the target: the PI asks for throttle all the time.
            d.set_real("vehicle.speed", 8.0).unwrap();
            let h = 1e-3;
            let mut rows = Vec::new();
            for k in 0..600 {
                let t = k as f64 * h;
                // Above the upshift speed from 0.1 s on: the shift is decided at t_s = 0.1 s.
                d.set_real("engine.speed", if t >= 0.1 - 1e-12 { 1600.0 } else { 1200.0 } * RPM).unwrap();
                d.do_step(t, h).unwrap();
                let shifting = d.shifting();
                rows.push((t + h, d.pedals().0, d.integral, d.gear(), shifting));
            }
            rows
        };
        let cut = run(0.2);
        let plain = run(0.0);
        for (k, (&(t, u, i, g, shifting), &(_, u0, i0, g0, s0))) in cut.iter().zip(&plain).enumerate() {
            assert_eq!(g, g0, "the same shift at t = {t}");
            assert!(!s0 && u0 > 0.0, "no interruption with driver.shift.duration = 0 (t = {t})");
            // Outputs at t = (k + 1) ms; the shift at t_s = 0.1 s (k = 100) shows from k = 100 on.
            let inside = (100..=299).contains(&k);
            assert_eq!(shifting, inside, "driver.shifting at t = {t}");
            if inside {
                assert_eq!(u, 0.0, "throttle cut at t = {t}");
                assert_eq!(i.to_bits(), cut[99].2.to_bits(), "integrator held at t = {t}");
            } else {
                assert!(u > 0.0, "throttle on at t = {t}");
            }
            if k < 100 {
                assert_eq!((u.to_bits(), i.to_bits()), (u0.to_bits(), i0.to_bits()), "identical before the shift");
            }
        }
        assert_eq!((cut[100].3, cut[99].3), (2, 1), "the gear command changes at t_s + h");
        // After the interruption the integral lags the plain run's by exactly the held 0.2 s of e = 2 m/s.
        let (i, i0) = (cut[599].2, plain[599].2);
        assert!((i0 - i - 0.2 * 2.0).abs() < 1e-9, "{i0} - {i}");
        let mut d = Driver::default();
        d.set_real("driver.shift.duration", 1.5).unwrap();
        let e = d.initialize(0.0).unwrap_err();
        assert!(e.contains("driver.shift.duration = 1.5 s") && e.contains("driver.shift.minInterval = 1 s"), "{e}");
    }

    #[test]
    fn a_schedule_over_distance_and_over_time() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("s.csv"), "distance_m, speed_kmh\n0, 36\n100, 72\n").unwrap();
        std::fs::write(dir.path().join("t.csv"), "time_s, speed_mps\n0, 5\n10, 5\n10.001, 7\n").unwrap();
        std::fs::write(dir.path().join("b.csv"), "time_s, speed_kmh\n0, 5\n10, -5\n").unwrap();
        let mut d = Driver::new(&Context { resource_dir: Some(dir.path().to_path_buf()) });
        d.set_schedule("s.csv");
        d.initialize(0.0).unwrap();
        d.set_real("vehicle.x", 50.0).unwrap();
        d.update_outputs();
        assert!((d.io[V_T] - 15.0).abs() < 1e-12);
        d.set_schedule("t.csv");
        d.initialize(0.0).unwrap();
        for k in 0..200 {
            d.do_step(k as f64 * 0.1, 0.1).unwrap();
        }
        assert_eq!(d.io[V_T], 7.0);
        d.set_schedule("b.csv");
        let e = d.initialize(0.0).unwrap_err();
        assert!(e.contains("b.csv:3") && e.contains("speed_kmh = -5"), "{e}");
    }

    #[test]
    fn state_round_trip_is_bit_exact() {
        let mut a = Driver::default();
        a.initialize(0.0).unwrap();
        a.set_real("vehicle.speed", 7.0).unwrap();
        a.set_real("engine.speed", 1600.0 * RPM).unwrap();
        a.do_step(0.0, 0.5).unwrap();
        let mut w = StateWriter::default();
        a.save_state(&mut w);
        let mut b = Driver::default();
        b.load_state(&mut StateReader::new(&w.buf)).unwrap();
        for k in 1..50 {
            a.do_step(k as f64 * 0.5, 0.5).unwrap();
            b.do_step(k as f64 * 0.5, 0.5).unwrap();
        }
        assert_eq!((a.integral.to_bits(), a.gear), (b.integral.to_bits(), b.gear));
    }
}
