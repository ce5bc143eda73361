//! TrackDriver.fmu: the virtual driver of a road plan ([`crate::vehicle::driver`], docs/track.md)
//! as a co-simulation FMU for a car model.
//!
//! - inputs: the car's position `car.x`, `car.y` [m], yaw `car.yaw` [rad] and forward speed
//!   `car.speed` [m/s];
//! - outputs: `driver.steeringWheelAngle` [rad], `driver.engineTorque` [N·m], `driver.brakePressure`
//!   [Pa], and for plots the car's station `driver.s`, lateral offset `driver.n`, the planned speed
//!   `driver.vPlan` and the controller's reference `driver.vRef`, the preview distance;
//! - parameters: the track `road.track` (`c1` or a plan CSV, relative paths against the FMU's
//!   resources folder), a_y,max, the plan's braking and acceleration limits, the preview, the
//!   steering ratio and wheelbase, the speed controller's gains and the full-pedal torque and
//!   pressure.
//!
//! The outputs depend directly on the inputs (they are the driver's law of the current car pose);
//! the state is the speed controller's integral I and the last station (the projection's hint).
//! A communication step from t to t + h with the inputs held advances I by K_i·e·h
//! ([`Driver::advance`]): the driver samples the car once per communication step, as a digital
//! controller does.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::PathBuf;
use std::sync::Arc;

use crate::model::{
    Context, DefaultExperiment, Model, RealParam, StateReader, StateWriter, StepOutcome, Table, Variability,
};
use crate::road::track::{c1, load_plan};
use crate::vehicle::driver::{CarPose, Driver, DriverOutput, DriverParams, DriverState};

use crate::model::param as pd;
use crate::model::Lower::Min;

type PDef = RealParam;

const AY: usize = 0;
const AXB: usize = 1;
const AXA: usize = 2;
const VLIM: usize = 3;
const V0: usize = 4;
const TP: usize = 5;
const LMIN: usize = 6;
const TV: usize = 7;
const RATIO: usize = 8;
const WB: usize = 9;
const SWMAX: usize = 10;
const KP: usize = 11;
const KI: usize = 12;
const TMAX: usize = 13;
const PMAX: usize = 14;
const NPF: usize = 15;

const PARAMS: [PDef; NPF] = [
    pd(
        "driver.ayMax",
        "m/s2",
        7.0,
        Min(0.01),
        "Lateral acceleration a_y,max of the speed plan v = sqrt(a_y,max/|kappa|) (the driver does not know the grip)",
    ),
    pd("driver.axBrake", "m/s2", 4.0, Min(0.01), "Deceleration limit of the speed plan (its backward pass)"),
    pd("driver.axAccel", "m/s2", 2.0, Min(0.01), "Acceleration limit of the speed plan (its forward pass)"),
    PDef {
        display: Some("km/h"),
        ..pd(
            "driver.speedLimit",
            "m/s",
            100.0 / 3.6,
            Min(0.1),
            "The driver's speed limit (the plan uses the lower of this and the track's)",
        )
    },
    PDef {
        display: Some("km/h"),
        ..pd("driver.startSpeed", "m/s", 0.0, Min(0.0), "Speed at the start of the plan (0: from rest)")
    },
    pd(
        "driver.previewTime",
        "s",
        0.4,
        Min(0.01),
        "Preview time T_p: the preview point is L = max(L_min, T_p v) ahead on the lane centre",
    ),
    pd("driver.previewMin", "m", 5.0, Min(0.1), "Shortest preview distance L_min (steering and speed preview)"),
    pd(
        "driver.speedPreviewTime",
        "s",
        0.5,
        Min(0.0),
        "Speed preview T_v: the speed reference is the plan at max(L_min, T_v v) ahead",
    ),
    pd(
        "driver.steeringRatio",
        "1",
        16.0,
        Min(1.0),
        "Steering ratio: steering-wheel angle / front-wheel angle (the car's)",
    ),
    pd("driver.wheelbase", "m", 2.7, Min(0.1), "Wheelbase of the kinematic steering law delta = atan(l kappa)"),
    PDef {
        display: Some("deg"),
        ..pd(
            "driver.maxSteeringWheelAngle",
            "rad",
            3.0 * std::f64::consts::PI,
            Min(0.01),
            "Largest steering-wheel angle (either way)",
        )
    },
    pd("driver.kp", "s/m", 0.5, Min(1e-4), "Proportional gain of the speed controller (pedal fraction per m/s)"),
    pd("driver.ki", "1/m", 0.05, Min(0.0), "Integral gain of the speed controller (pedal fraction per m/s per s)"),
    pd("driver.maxEngineTorque", "N.m", 250.0, Min(1.0), "Engine torque at full throttle"),
    PDef {
        display: Some("bar"),
        ..pd("driver.maxBrakePressure", "Pa", 10e6, Min(1e3), "Brake pressure at full brake")
    },
];

// The slot array: inputs then outputs.
const X: usize = 0;
const Y: usize = 1;
const YAW: usize = 2;
const SPEED: usize = 3;
const SW: usize = 4;
const TORQUE: usize = 5;
const PRESSURE: usize = 6;
const S: usize = 7;
const N: usize = 8;
const VPLAN: usize = 9;
const VREF: usize = 10;
const PREVIEW: usize = 11;
const NSLOT: usize = 12;

fn params_of(p: &[f64; NPF]) -> DriverParams {
    DriverParams {
        ay_max: p[AY],
        ax_brake: p[AXB],
        ax_accel: p[AXA],
        speed_limit: p[VLIM],
        start_speed: p[V0],
        preview_time: p[TP],
        preview_min: p[LMIN],
        speed_preview_time: p[TV],
        steering_ratio: p[RATIO],
        wheelbase: p[WB],
        max_steering_wheel: p[SWMAX],
        kp: p[KP],
        ki: p[KI],
        max_engine_torque: p[TMAX],
        max_brake_pressure: p[PMAX],
    }
}

/// The TrackDriver model (module documentation).
#[derive(Clone, Debug)]
pub struct TrackDriverFmu {
    p: [f64; NPF],
    track: String,
    resource_dir: Option<PathBuf>,
    io: [f64; NSLOT],
    st: DriverState,
    time: f64,
    dirty: bool,
    /// What initialization built: the parameters, the track spec and the driver.
    built: ([f64; NPF], String, Arc<Driver>),
}

impl Default for TrackDriverFmu {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

impl TrackDriverFmu {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }

    /// Sets `road.track`.
    pub fn set_track(&mut self, spec: &str) {
        self.track = spec.to_string();
        self.dirty = true;
    }

    /// The driver built at initialization.
    pub fn driver(&self) -> &Driver {
        &self.built.2
    }

    fn build(&self, p: &[f64; NPF], track: &str) -> Result<Arc<Driver>, String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(p[k])?;
        }
        let plan =
            load_plan(track, self.resource_dir.as_deref()).map_err(|e| format!("road.track = \"{track}\": {e}"))?;
        Driver::new(Arc::new(plan), params_of(p)).map(Arc::new)
    }

    fn pose(&self) -> CarPose {
        CarPose { x: self.io[X], y: self.io[Y], yaw: self.io[YAW], speed: self.io[SPEED] }
    }

    fn output(&self) -> DriverOutput {
        self.built.2.control(&self.pose(), &self.st)
    }

    fn compute_outputs(&mut self) {
        let o = self.output();
        let io = &mut self.io;
        io[SW] = o.steering_wheel;
        io[TORQUE] = o.engine_torque;
        io[PRESSURE] = o.brake_pressure;
        io[S] = o.s;
        io[N] = o.n;
        io[VPLAN] = o.v_plan;
        io[VREF] = o.v_ref;
        io[PREVIEW] = o.preview;
    }
}

impl Model for TrackDriverFmu {
    const IDENTIFIER: &'static str = "TrackDriver";
    const DESCRIPTION: &'static str = "Virtual driver of a road plan: preview path following on the lane centre and a speed plan with a PI controller; car pose and speed in, steering-wheel angle, engine torque and brake pressure out";
    const VERSION: &'static str = "1.0";

    fn new(ctx: &Context) -> Self {
        let p: [f64; NPF] = std::array::from_fn(|k| PARAMS[k].default);
        let driver = match Driver::new(Arc::new(c1()), params_of(&p)) {
            Ok(d) => d,
            Err(e) => unreachable!("the default driver settings are valid: {e}"),
        };
        let mut m = TrackDriverFmu {
            p,
            track: "c1".into(),
            resource_dir: ctx.resource_dir.clone(),
            io: [0.0; NSLOT],
            st: DriverState::default(),
            time: 0.0,
            dirty: false,
            built: (p, "c1".into(), Arc::new(driver)),
        };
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
            "road.track",
            "Road plan: c1 (the built-in 2500 m C1 road) or a plan CSV file (docs/track.md), absolute or relative to the FMU's resources folder",
            |m: &Self, _| m.track.clone(),
        )
        .parameter(Variability::Fixed)
        .start_str("c1", |m, _, v| m.set_track(v));
        let inputs: [(&str, &str, &str, usize); 4] = [
            ("car.x", "m", "Car position x in the world plane (east)", X),
            ("car.y", "m", "Car position y in the world plane (north)", Y),
            ("car.yaw", "rad", "Car yaw angle (heading of its x axis from the world x axis, counter-clockwise)", YAW),
            ("car.speed", "m/s", "Car forward speed", SPEED),
        ];
        for (name, unit, text, slot) in inputs {
            let b = t.real_slot(name, text, unit, slot).input_slot(0.0);
            if unit == "m/s" {
                b.display_unit("km/h");
            }
        }
        let all = ["car.x", "car.y", "car.yaw", "car.speed"];
        let outs: [(&str, &str, &str, usize, Option<&'static str>); 8] = [
            ("driver.steeringWheelAngle", "rad", "Steering-wheel angle (positive to the left)", SW, Some("deg")),
            ("driver.engineTorque", "N.m", "Engine torque demand (throttle x driver.maxEngineTorque)", TORQUE, None),
            (
                "driver.brakePressure",
                "Pa",
                "Brake pressure demand (brake x driver.maxBrakePressure)",
                PRESSURE,
                Some("bar"),
            ),
            ("driver.s", "m", "Station of the car along the plan", S, None),
            (
                "driver.n",
                "m",
                "Lateral offset of the car from the plan's reference line (positive to the left)",
                N,
                None,
            ),
            ("driver.vPlan", "m/s", "Planned speed at the car's station", VPLAN, Some("km/h")),
            (
                "driver.vRef",
                "m/s",
                "Speed reference of the controller (the plan at the speed preview)",
                VREF,
                Some("km/h"),
            ),
            ("driver.previewDistance", "m", "Preview distance L = max(L_min, T_p v)", PREVIEW, None),
        ];
        for (name, unit, text, slot, du) in outs {
            let b = t.real_slot(name, text, unit, slot).depends_on(&all);
            if let Some(du) = du {
                b.display_unit(du);
            }
        }
        t.real("driver.speedIntegral", "Integral I of the speed controller (pedal fraction)", "1", |m: &Self, _| {
            m.st.integral
        });
        t.real("road.length", "Length of the plan", "m", |m: &Self, _| m.built.2.plan().length())
            .calculated_parameter();
        t.real("road.laneWidth", "Width of the driving lane", "m", |m: &Self, _| m.built.2.plan().lane_width)
            .calculated_parameter();
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 150.0, step: 1e-2 }
    }

    fn documentation() -> &'static str {
        "The virtual driver of a road plan: it projects the car onto the plan, steers towards a preview \
         point on the lane centre (pure pursuit, preview L = max(L_min, T_p v), front-wheel angle \
         atan(l kappa) times the steering ratio) and follows a speed plan v(s) = min(limit, sqrt(a_y,max/|kappa|)) \
         with braking and acceleration limits by a PI controller: throttle gives engine torque, brake \
         gives brake pressure. It knows the plan, not the grip or the unevenness. road.track is c1 \
         (the built-in 2500 m C1 road) or a plan CSV. See docs/track.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let d = self.build(&self.p, &self.track)?;
        self.built = (self.p, self.track.clone(), d);
        self.st = DriverState::default();
        self.time = start_time;
        self.dirty = false;
        // The first hint: the car's own station (global search).
        let (s, _) = self.built.2.plan().project(self.io[X], self.io[Y], f64::NAN);
        self.st.s_hint = s;
        self.compute_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        crate::model::check_step(self.dirty, h)?;
        let car = self.pose();
        if ![car.x, car.y, car.yaw, car.speed].iter().all(|v| v.is_finite()) {
            return Err(format!(
                "the car's inputs must be finite: car.x = {} m, car.y = {} m, car.yaw = {} rad, car.speed = {} m/s",
                car.x, car.y, car.yaw, car.speed
            ));
        }
        let o = self.output();
        self.st = self.built.2.advance(&o, &car, &self.st, h);
        self.time = t + h;
        self.compute_outputs();
        Ok(StepOutcome::Done)
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        w.f64s(&self.p);
        w.str(&self.track);
        w.f64s(&self.built.0);
        w.str(&self.built.1);
        w.f64s(&self.io);
        w.f64(self.st.integral);
        w.f64(self.st.s_hint);
        w.f64(self.time);
        w.bool(self.dirty);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        r.f64s_into(&mut m.p)?;
        m.track = r.str()?;
        let mut bp = [0.0; NPF];
        r.f64s_into(&mut bp)?;
        let btrack = r.str()?;
        r.f64s_into(&mut m.io)?;
        m.st.integral = r.f64()?;
        m.st.s_hint = r.f64()?;
        m.time = r.f64()?;
        m.dirty = r.bool()?;
        r.finish()?;
        if !(m.st.integral.is_finite() && m.st.integral.abs() <= 1.0 && m.st.s_hint.is_finite()) {
            return Err("serialized state: the speed integral or the station hint is out of range".into());
        }
        let d = if bp == self.built.0 && btrack == self.built.1 {
            self.built.2.clone()
        } else {
            m.build(&bp, &btrack).map_err(|e| format!("serialized state: {e}"))?
        };
        m.built = (bp, btrack, d);
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_and_an_unknown_track_are_refused_by_name() {
        let mut m = TrackDriverFmu::default();
        let e = m.set_real("driver.ayMax", 0.0).unwrap_err();
        assert!(e.contains("driver.ayMax = 0"), "{e}");
        let e = m.set_real("driver.previewTime", -0.5).unwrap_err();
        assert!(e.contains("driver.previewTime = -0.5"), "{e}");
        m.set_track("c7");
        let e = m.initialize(0.0).unwrap_err();
        assert!(e.contains("road.track = \"c7\""), "{e}");
    }

    #[test]
    fn state_round_trip_is_bit_exact() {
        let mut m = TrackDriverFmu::default();
        m.initialize(0.0).unwrap();
        m.io[X] = 50.0;
        m.io[Y] = 0.3;
        m.io[SPEED] = 10.0;
        for k in 0..50 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        let mut w = StateWriter::default();
        m.save_state(&mut w);
        let mut a = m.clone();
        let mut b = TrackDriverFmu::default();
        b.load_state(&mut StateReader::new(&w.buf)).unwrap();
        for k in 0..20 {
            a.do_step(0.5 + k as f64 * 0.01, 0.01).unwrap();
            b.do_step(0.5 + k as f64 * 0.01, 0.01).unwrap();
        }
        assert_eq!(a.io.map(f64::to_bits), b.io.map(f64::to_bits));
        assert!(a.io[TORQUE] > 0.0, "below the plan: throttle");
        assert!(a.io[SW] < 0.0, "left of the centre: steer right");
    }
}
