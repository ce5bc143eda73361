//! The virtual driver of a road plan (docs/track.md#the-virtual-driver): path following with preview
//! on the lane centre and a speed controller following a speed plan over the station s. Plain Rust,
//! no state of its own beyond what the caller keeps (the speed controller's integral and the last
//! station, see [`DriverState`]), so the FMU (`vehicle::track_driver_fmu`) and any in-process run
//! share it.
//!
//! Like the source's driver ("The influence of roughness, evenness and road geometry on wheel-road
//! interaction": "the driving typology being unchanged"), it knows only the plan and the car's
//! pose and speed, not the grip or the unevenness: its plan is the same for every surface.
//!
//! **Steering** (pure pursuit with a speed-dependent preview, the geometric preview driver of
//! vehicle dynamics texts, e.g. Pacejka, Tire and Vehicle Dynamics, §1.3 on driver models):
//!
//! ```text
//! L    = max(L_min, T_p·v)                          preview distance along the plan
//! P    = r(s + L) + n_c·N(s + L)                    preview point on the lane centre
//! e_y  = −sin ψ·(P_x − x) + cos ψ·(P_y − y)         its lateral error in the car's frame (left +)
//! κ_c  = 2·e_y / |P − (x, y)|²                      curvature of the circle through the car, tangent
//!                                                   to its heading, that meets P
//! δ    = atan(l·κ_c),  δ_sw = clamp(i_s·δ, ±δ_sw,max)   kinematic front-wheel angle, steering ratio
//! ```
//!
//! e_y holds both the lateral offset and the heading error: for small angles
//! e_y ≈ (n_c − n) + L·(ψ_plan − ψ). On a circle a kinematic car follows the lane centre exactly;
//! a real car's slip makes it run wide, more so on less grip (the source's "widens its path").
//!
//! **Speed plan** on a grid Δs = 1 m over the plan:
//!
//! ```text
//! v_lat(s) = min(v_limit, √(a_y,max/|κ(s)|))                  lateral acceleration limit
//! backward: v_i = min(v_i, √(v_{i+1}² + 2·a_x,brake·Δs))      braking in time for a bend
//! forward:  v_0 = min(v_0, v_start), v_{i+1} = min(v_{i+1}, √(v_i² + 2·a_x,accel·Δs))
//! ```
//!
//! with v_limit = min(the driver's limit, the plan's speed limit), linear between grid points and
//! the end value beyond the plan.
//!
//! **Speed controller** (PI on the speed error at a speed preview, with conditional integration as
//! anti-windup):
//!
//! ```text
//! v_ref = v_plan(s + max(L_min, T_v·v)),  e = v_ref − v
//! u = K_p·e + I,  dI/dt = K_i·e  (only while |e| < 0.5 m/s, and frozen while u is saturated
//!                                 beyond ±1 in the direction of e; |I| ≤ 1)
//! throttle = clamp(u, 0, 1) → engine torque T = throttle·T_max
//! brake = clamp(−u, 0, 1) → brake pressure p = brake·p_max
//! ```

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::sync::Arc;

use crate::road::track::Plan;

/// The integral only runs while |e| is below this [m/s] (it trims the steady state; a large error is
/// the proportional part's).
pub const INTEGRATION_BAND: f64 = 0.5;

/// Grid spacing of the speed plan [m].
pub const SPEED_PLAN_DS: f64 = 1.0;

/// The driver's settings (defaults: [`DriverParams::default`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriverParams {
    /// Lateral acceleration a_y,max of the speed plan [m/s²] (7: near a car's grip on a dry road).
    pub ay_max: f64,
    /// Deceleration limit a_x,brake of the speed plan [m/s²].
    pub ax_brake: f64,
    /// Acceleration limit a_x,accel of the speed plan [m/s²].
    pub ax_accel: f64,
    /// The driver's own speed limit [m/s] (the plan uses the lower of this and the track's).
    pub speed_limit: f64,
    /// Speed at the start of the plan v_start [m/s] (0: starting from rest).
    pub start_speed: f64,
    /// Preview time T_p of the steering [s].
    pub preview_time: f64,
    /// Shortest preview distance L_min [m] (steering and speed preview).
    pub preview_min: f64,
    /// Preview time T_v of the speed reference [s].
    pub speed_preview_time: f64,
    /// Steering ratio i_s = steering-wheel angle / front-wheel angle [-].
    pub steering_ratio: f64,
    /// Wheelbase l of the kinematic steering law [m].
    pub wheelbase: f64,
    /// Largest steering-wheel angle δ_sw,max [rad].
    pub max_steering_wheel: f64,
    /// Proportional gain K_p of the speed controller [1/(m/s)] (pedal fraction per m/s).
    pub kp: f64,
    /// Integral gain K_i [1/m] (pedal fraction per m/s per s).
    pub ki: f64,
    /// Engine torque at full throttle T_max [N·m].
    pub max_engine_torque: f64,
    /// Brake pressure at full brake p_max [Pa].
    pub max_brake_pressure: f64,
}

impl Default for DriverParams {
    /// A calm driver of a mid-size car: a_y,max 7 m/s² (the experiment's), braking 4 m/s² and
    /// accelerating 2 m/s² in the plan (ordinary driving, well below the car's limits), 100 km/h,
    /// preview 0.4 s but at least 5 m (pure pursuit's path error of an understeering car grows with
    /// L², so its preview is shorter than the 1 s of a human driver's gaze: 0.4 s keeps a linear
    /// single-track car within 0.7 m of the lane centre on c1 at 7 m/s², see tests/track_driver.rs),
    /// speed preview 0.5 s,
    /// steering ratio 16 and wheelbase 2.7 m (a mid-size car), ±540° at the wheel (1.5 turns),
    /// K_p 0.5 per m/s, K_i 0.05 per m, 250 N·m and 100 bar at full pedal.
    fn default() -> Self {
        DriverParams {
            ay_max: 7.0,
            ax_brake: 4.0,
            ax_accel: 2.0,
            speed_limit: 100.0 / 3.6,
            start_speed: 0.0,
            preview_time: 0.4,
            preview_min: 5.0,
            speed_preview_time: 0.5,
            steering_ratio: 16.0,
            wheelbase: 2.7,
            max_steering_wheel: 3.0 * std::f64::consts::PI,
            kp: 0.5,
            ki: 0.05,
            max_engine_torque: 250.0,
            max_brake_pressure: 10e6,
        }
    }
}

impl DriverParams {
    /// Checks every setting; the message names it, its value and unit.
    pub fn check(&self) -> Result<(), String> {
        let pos: [(&str, f64, &str); 12] = [
            ("a_y,max (driver.ayMax)", self.ay_max, "m/s2"),
            ("a_x,brake (driver.axBrake)", self.ax_brake, "m/s2"),
            ("a_x,accel (driver.axAccel)", self.ax_accel, "m/s2"),
            ("speed limit (driver.speedLimit)", self.speed_limit, "m/s"),
            ("preview time (driver.previewTime)", self.preview_time, "s"),
            ("shortest preview distance (driver.previewMin)", self.preview_min, "m"),
            ("steering ratio (driver.steeringRatio)", self.steering_ratio, "1"),
            ("wheelbase (driver.wheelbase)", self.wheelbase, "m"),
            ("largest steering-wheel angle (driver.maxSteeringWheelAngle)", self.max_steering_wheel, "rad"),
            ("proportional gain (driver.kp)", self.kp, "s/m"),
            ("engine torque at full throttle (driver.maxEngineTorque)", self.max_engine_torque, "N.m"),
            ("brake pressure at full brake (driver.maxBrakePressure)", self.max_brake_pressure, "Pa"),
        ];
        for (name, v, unit) in pos {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} {unit} must be > 0"));
            }
        }
        let nonneg: [(&str, f64, &str); 3] = [
            ("speed at the start (driver.startSpeed)", self.start_speed, "m/s"),
            ("speed preview time (driver.speedPreviewTime)", self.speed_preview_time, "s"),
            ("integral gain (driver.ki)", self.ki, "1/m"),
        ];
        for (name, v, unit) in nonneg {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} {unit} must be >= 0"));
            }
        }
        Ok(())
    }
}

/// The speed plan v(s) on a uniform grid (module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPlan {
    /// Grid spacing [m].
    pub ds: f64,
    /// Planned speed at s = i·ds [m/s].
    pub v: Vec<f64>,
}

impl SpeedPlan {
    /// The plan of `plan` for `p` (p checked by the caller).
    pub fn new(plan: &Plan, p: &DriverParams) -> SpeedPlan {
        let len = plan.length();
        let n = (len / SPEED_PLAN_DS).ceil().max(1.0) as usize;
        let ds = len / n as f64;
        let limit = p.speed_limit.min(plan.speed_limit);
        let mut v: Vec<f64> = (0..=n)
            .map(|i| {
                let k = plan.at(i as f64 * ds).kappa.abs();
                if k > 0.0 {
                    limit.min((p.ay_max / k).sqrt())
                } else {
                    limit
                }
            })
            .collect();
        for i in (0..n).rev() {
            v[i] = v[i].min((v[i + 1] * v[i + 1] + 2.0 * p.ax_brake * ds).sqrt());
        }
        v[0] = v[0].min(p.start_speed);
        for i in 0..n {
            v[i + 1] = v[i + 1].min((v[i] * v[i] + 2.0 * p.ax_accel * ds).sqrt());
        }
        SpeedPlan { ds, v }
    }

    /// Planned speed at station s [m/s] (linear between grid points; the end values beyond).
    pub fn at(&self, s: f64) -> f64 {
        let n = self.v.len() - 1;
        let t = s / self.ds;
        if !(t > 0.0) {
            return self.v[0];
        }
        if t >= n as f64 {
            return self.v[n];
        }
        let i = t.floor() as usize;
        let f = t - i as f64;
        self.v[i] + f * (self.v[i + 1] - self.v[i])
    }
}

/// What the driver sees of the car.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarPose {
    /// Position x [m] (world, the car's reference point).
    pub x: f64,
    /// Position y [m].
    pub y: f64,
    /// Yaw angle ψ [rad] (heading of the car's x axis from the world x axis).
    pub yaw: f64,
    /// Speed v [m/s] (forward).
    pub speed: f64,
}

/// What the driver keeps between calls.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriverState {
    /// The speed controller's integral I [-].
    pub integral: f64,
    /// The station found last [m] (the projection's hint).
    pub s_hint: f64,
}

/// The driver's commands and what it computed on the way.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriverOutput {
    /// Steering-wheel angle δ_sw [rad] (positive = to the left).
    pub steering_wheel: f64,
    /// Engine torque [N·m].
    pub engine_torque: f64,
    /// Brake pressure [Pa].
    pub brake_pressure: f64,
    /// Station of the car [m].
    pub s: f64,
    /// Lateral offset of the car from the reference line [m] (positive to the left).
    pub n: f64,
    /// Planned speed at the car's station [m/s].
    pub v_plan: f64,
    /// Speed reference of the controller (the plan at the speed preview) [m/s].
    pub v_ref: f64,
    /// Preview distance L [m].
    pub preview: f64,
    /// Lateral error of the preview point e_y [m].
    pub e_y: f64,
    /// Pedal command u (positive throttle, negative brake; before the clamp) [-].
    pub pedal: f64,
}

/// The driver of one plan.
#[derive(Debug, Clone)]
pub struct Driver {
    plan: Arc<Plan>,
    p: DriverParams,
    speed: SpeedPlan,
}

impl Driver {
    /// The driver of `plan` with settings `p` (checked; the message names the bad setting).
    pub fn new(plan: Arc<Plan>, p: DriverParams) -> Result<Driver, String> {
        p.check()?;
        let speed = SpeedPlan::new(&plan, &p);
        Ok(Driver { plan, p, speed })
    }

    /// The plan.
    pub fn plan(&self) -> &Arc<Plan> {
        &self.plan
    }

    /// The settings.
    pub fn params(&self) -> &DriverParams {
        &self.p
    }

    /// The speed plan.
    pub fn speed_plan(&self) -> &SpeedPlan {
        &self.speed
    }

    /// The commands for the car at `car` with the kept state `st` (module documentation).
    pub fn control(&self, car: &CarPose, st: &DriverState) -> DriverOutput {
        let p = &self.p;
        let (s, n) = self.plan.project(car.x, car.y, st.s_hint);
        let v = car.speed.max(0.0);
        let preview = p.preview_min.max(p.preview_time * v);
        let (px, py) = self.plan.at(s + preview).offset(self.plan.lane_offset);
        let (sy, cy) = car.yaw.sin_cos();
        let (dx, dy) = (px - car.x, py - car.y);
        let e_y = -sy * dx + cy * dy;
        let d2 = (dx * dx + dy * dy).max(1e-6);
        let kappa_c = 2.0 * e_y / d2;
        let delta = (p.wheelbase * kappa_c).atan();
        let steering_wheel = (p.steering_ratio * delta).clamp(-p.max_steering_wheel, p.max_steering_wheel);
        let v_ref = self.speed.at(s + p.preview_min.max(p.speed_preview_time * v));
        let pedal = p.kp * (v_ref - v) + st.integral;
        DriverOutput {
            steering_wheel,
            engine_torque: pedal.clamp(0.0, 1.0) * p.max_engine_torque,
            brake_pressure: (-pedal).clamp(0.0, 1.0) * p.max_brake_pressure,
            s,
            n,
            v_plan: self.speed.at(s),
            v_ref,
            preview,
            e_y,
            pedal,
        }
    }

    /// The state after a step of `h` [s] with the car held at what gave `out`: I += K_i·e·h unless
    /// the pedal is saturated in the direction of e (conditional integration), the hint = s.
    pub fn advance(&self, out: &DriverOutput, car: &CarPose, st: &DriverState, h: f64) -> DriverState {
        let e = out.v_ref - car.speed.max(0.0);
        let saturated = (out.pedal >= 1.0 && e > 0.0) || (out.pedal <= -1.0 && e < 0.0);
        let integral = if saturated || e.abs() > INTEGRATION_BAND {
            st.integral
        } else {
            (st.integral + self.p.ki * e * h).clamp(-1.0, 1.0)
        };
        DriverState { integral, s_hint: out.s }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::track::c1;

    #[test]
    fn speed_plan_respects_the_limits_and_its_passes() {
        let plan = Arc::new(c1());
        let p = DriverParams::default();
        let sp = SpeedPlan::new(&plan, &p);
        let limit = 100.0 / 3.6;
        for (i, w) in sp.v.windows(2).enumerate() {
            let s = i as f64 * sp.ds;
            assert!(w[0] <= limit + 1e-12);
            let k = plan.at(s).kappa.abs();
            if k > 0.0 {
                assert!(w[0] * w[0] * k <= p.ay_max * (1.0 + 1e-12), "a_y at s = {s}");
            }
            // Neither pass lets the plan change faster than its limits.
            let a = (w[1] * w[1] - w[0] * w[0]) / (2.0 * sp.ds);
            assert!(a <= p.ax_accel + 1e-9 && a >= -p.ax_brake - 1e-9, "a_x = {a} at s = {s}");
        }
        assert_eq!(sp.v[0], 0.0);
        // The R 50 m bend: √(7·50) m/s; on the long straights the limit is reached.
        assert!((sp.at(1500.0) - (350.0f64).sqrt()).abs() < 1e-9);
        assert!((sp.at(1800.0) - limit).abs() < 1e-12);
        // Braking starts ahead of the bend.
        assert!(sp.at(1415.0) < limit - 1.0);
    }

    #[test]
    fn bad_settings_are_refused_by_name() {
        let plan = Arc::new(c1());
        for (f, name) in [
            ((|p: &mut DriverParams| p.ay_max = 0.0) as fn(&mut DriverParams), "a_y,max (driver.ayMax) = 0 m/s2"),
            (|p| p.preview_time = -1.0, "preview time (driver.previewTime) = -1 s"),
            (|p| p.steering_ratio = f64::NAN, "steering ratio (driver.steeringRatio) = NaN"),
        ] {
            let mut p = DriverParams::default();
            f(&mut p);
            let e = Driver::new(plan.clone(), p).unwrap_err();
            assert!(e.contains(name), "{e}");
        }
    }

    #[test]
    fn steers_towards_the_lane_centre_and_brakes_when_too_fast() {
        let plan = Arc::new(c1());
        let d = Driver::new(plan, DriverParams::default()).unwrap();
        // On the first straight, 1 m right of the centre, heading along the road: steer left.
        let o = d.control(&CarPose { x: 100.0, y: -1.0, yaw: 0.0, speed: 20.0 }, &DriverState::default());
        assert!(o.steering_wheel > 0.0 && (o.n + 1.0).abs() < 1e-9 && (o.s - 100.0).abs() < 1e-9);
        // 2 m/s over the plan: brake, no throttle.
        let v = d.speed_plan().at(1300.0) + 2.0;
        let st = plan_pose(&d, 1300.0, v);
        let o = d.control(&st, &DriverState { integral: 0.0, s_hint: 1300.0 });
        assert!(o.brake_pressure > 0.0 && o.engine_torque == 0.0, "{o:?}");
    }

    fn plan_pose(d: &Driver, s: f64, v: f64) -> CarPose {
        let st = d.plan().at(s);
        CarPose { x: st.x, y: st.y, yaw: st.psi, speed: v }
    }
}
