//! The virtual driver (`wheelroad::vehicle::driver`) in closed loop with a single-track car written
//! here: it follows c1 from rest to the end, keeps the car's wheels in the lane, respects the speed
//! limit, and the car widens its path in the bends when its grip is lower.
//!
//! The test car: a planar single-track ("bicycle") model with states X, Y, ψ, v_x, v_y, r and one
//! saturating tyre per axle, F_y = μ F_z tanh(C α/(μ F_z)) (linear with cornering stiffness C for
//! small α, the friction limit μ F_z for large), α_f = δ − atan((v_y + a r)/v_x),
//! α_r = −atan((v_y − b r)/v_x); drive force T·i/r_w, brake force k_b·p, aerodynamic drag and rolling
//! resistance, the longitudinal force limited by μ m g; RK4 at 1 ms, the driver sampled every 10 ms.

use std::sync::Arc;

use wheelroad::road::track::c1;
use wheelroad::vehicle::driver::{CarPose, Driver, DriverParams, DriverState};

const M: f64 = 1400.0;
const IZ: f64 = 2000.0;
const A: f64 = 1.2;
const B: f64 = 1.5;
const CF: f64 = 80_000.0;
const CR: f64 = 90_000.0;
const G: f64 = 9.81;
const RATIO: f64 = 5.0;
const RW: f64 = 0.31;
const KB: f64 = 1.4e-3;
const STEER_RATIO: f64 = 16.0;
const HALF_TRACK: f64 = 0.8;

struct Run {
    distance: f64,
    v_max: f64,
    n_max: f64,
    ay_max: f64,
}

fn derivs(y: &[f64; 6], delta: f64, torque: f64, pressure: f64, mu: f64) -> [f64; 6] {
    let [_, _, psi, vx, vy, r] = *y;
    let u = vx.max(1.0);
    let fzf = M * G * B / (A + B);
    let fzr = M * G * A / (A + B);
    let tyre = |c: f64, alpha: f64, fz: f64| mu * fz * (c * alpha / (mu * fz)).tanh();
    let fyf = tyre(CF, delta - ((vy + A * r) / u).atan(), fzf);
    let fyr = tyre(CR, -((vy - B * r) / u).atan(), fzr);
    let mut fx = torque * RATIO / RW - KB * pressure - 0.5 * 1.2 * 0.65 * vx * vx.abs() - 0.012 * M * G * vx.signum();
    fx = fx.clamp(-mu * M * G, mu * M * G);
    if vx <= 0.0 && fx < 0.0 {
        fx = 0.0; // standing: the brakes hold, nothing pulls backwards
    }
    let (s, c) = psi.sin_cos();
    [
        vx * c - vy * s,
        vx * s + vy * c,
        r,
        (fx - fyf * delta.sin()) / M + vy * r,
        (fyf * delta.cos() + fyr) / M - vx * r,
        (A * fyf * delta.cos() - B * fyr) / IZ,
    ]
}

fn drive(mu: f64, params: DriverParams) -> Run {
    let plan = Arc::new(c1());
    let d =
        Driver::new(plan.clone(), DriverParams { steering_ratio: STEER_RATIO, wheelbase: A + B, ..params }).unwrap();
    let mut y = [0.0; 6];
    let mut st = DriverState::default();
    let (h, sub) = (0.01, 10);
    let dt = h / sub as f64;
    let mut run = Run { distance: 0.0, v_max: 0.0, n_max: 0.0, ay_max: 0.0 };
    for _ in 0..40_000 {
        let car = CarPose { x: y[0], y: y[1], yaw: y[2], speed: y[3] };
        let out = d.control(&car, &st);
        run.distance = out.s;
        if out.s >= plan.length() {
            break;
        }
        run.v_max = run.v_max.max(y[3]);
        run.n_max = run.n_max.max((out.n - plan.lane_offset).abs());
        let delta = out.steering_wheel / STEER_RATIO;
        for _ in 0..sub {
            let k1 = derivs(&y, delta, out.engine_torque, out.brake_pressure, mu);
            let add = |k: &[f64; 6], f: f64| std::array::from_fn::<f64, 6, _>(|i| y[i] + f * k[i]);
            let k2 = derivs(&add(&k1, 0.5 * dt), delta, out.engine_torque, out.brake_pressure, mu);
            let k3 = derivs(&add(&k2, 0.5 * dt), delta, out.engine_torque, out.brake_pressure, mu);
            let k4 = derivs(&add(&k3, dt), delta, out.engine_torque, out.brake_pressure, mu);
            for i in 0..6 {
                y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            let ay = k1[4] + y[3] * y[5];
            run.ay_max = run.ay_max.max(ay.abs());
        }
        st = d.advance(&out, &car, &st, h);
    }
    eprintln!(
        "mu {mu} ay_plan {}: s {:.1} m, v_max {:.2} km/h, n_max {:.3} m, ay_max {:.2}",
        params.ay_max,
        run.distance,
        run.v_max * 3.6,
        run.n_max,
        run.ay_max
    );
    run
}

#[test]
fn follows_c1_in_the_lane_within_the_speed_limit() {
    let r = drive(1.0, DriverParams::default());
    assert!(r.distance >= 2500.0, "stopped at s = {} m", r.distance);
    assert!(r.v_max <= 100.0 / 3.6 * 1.01, "v_max = {} km/h", r.v_max * 3.6);
    assert!(r.v_max >= 100.0 / 3.6 * 0.97, "never near the limit: v_max = {} km/h", r.v_max * 3.6);
    assert!(r.n_max + HALF_TRACK < 3.75 / 2.0, "a wheel left the lane: |n|max = {} m", r.n_max);
    assert!(r.ay_max > 5.0 && r.ay_max < 8.0, "a_y,max = {} m/s2", r.ay_max);
}

#[test]
fn lower_grip_widens_the_path() {
    let dry = drive(1.0, DriverParams::default());
    let low = drive(0.8, DriverParams::default());
    assert!(low.distance >= 2500.0);
    assert!(low.n_max > dry.n_max + 0.05, "|n|max: μ 0.8 {} m, μ 1 {} m", low.n_max, dry.n_max);
}

#[test]
fn a_lower_lateral_acceleration_plan_drives_slower_and_closer_to_the_centre() {
    let seven = drive(1.0, DriverParams::default());
    let four = drive(1.0, DriverParams { ay_max: 4.0, ..DriverParams::default() });
    assert!(four.ay_max < seven.ay_max && four.ay_max < 4.5, "a_y,max {} vs {}", four.ay_max, seven.ay_max);
    assert!(four.n_max < seven.n_max);
}
