use super::*;
use crate::tyre::transient::G;
use std::path::Path;

/// A car on the flat pad, initialized at `speed` [m/s].
fn car(speed: f64) -> Car {
    let mut m = Car::default();
    m.set_real("initial.speed", speed).unwrap();
    m.initialize(0.0).unwrap();
    m
}

fn out(m: &Car, name: &str) -> f64 {
    m.real(name).unwrap_or_else(|| panic!("no Real {name}"))
}

/// Drives with a constant steering-wheel angle and a PI speed hold on the engine torque (gear 4) for
/// `t_end` s at communication step 10 ms; returns the (x, y) of the CG over the last `t_fit` s.
fn drive(m: &mut Car, sw: f64, v_set: f64, t_end: f64, t_fit: f64) -> Vec<[f64; 2]> {
    let h = 0.01;
    let n = (t_end / h).round() as usize;
    let mut integral = 0.0;
    let mut path = Vec::new();
    for k in 0..n {
        let v = out(m, "chassis.speed");
        let e = v_set - v;
        integral += e * h;
        let torque = (400.0 * e + 200.0 * integral).clamp(-300.0, 300.0);
        m.set_controls(&Controls { steering_wheel: sw, engine_torque: torque, brake_pressure: 0.0, gear: 4 });
        m.do_step(k as f64 * h, h).unwrap();
        if (k + 1) as f64 * h > t_end - t_fit {
            path.push([out(m, "chassis.x"), out(m, "chassis.y")]);
        }
    }
    path
}

/// Least-squares circle through `pts` (Kåsa's algebraic fit): (centre, radius).
fn fit_circle(pts: &[[f64; 2]]) -> ([f64; 2], f64) {
    // x² + y² + D x + E y + F = 0 by least squares: normal equations of [x y 1]·[D E F] = −(x² + y²).
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for p in pts {
        let row = [p[0], p[1], 1.0];
        let rhs = -(p[0] * p[0] + p[1] * p[1]);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * rhs;
        }
    }
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let s = m.lu().solve(&nalgebra::Vector3::from(b)).expect("regular");
    let c = [-s[0] / 2.0, -s[1] / 2.0];
    (c, (c[0] * c[0] + c[1] * c[1] - s[2]).sqrt())
}

#[test]
fn starts_in_static_equilibrium_with_the_weight_split_by_the_axle_distances() {
    let mut m = car(0.0);
    let v = m.vehicle().clone();
    let fz: Vec<f64> = (0..4).map(|i| out(&m, &format!("wheel.{}.Fz", WHEELS[i]))).collect();
    let weight = v.mass() * G;
    let sum: f64 = fz.iter().sum();
    assert!((sum - weight).abs() < 1e-9 * weight, "{sum} vs {weight}");
    let (a, b) = (PARAMS[params::A].default, PARAMS[params::B].default);
    let front = fz[0] + fz[1];
    assert!((front - weight * b / (a + b)).abs() < 1e-9 * weight, "front axle {front} N");
    assert!((fz[0] - fz[1]).abs() < 1e-9 * weight && (fz[2] - fz[3]).abs() < 1e-9 * weight);
    let y0 = *m.state();
    for k in 0..300 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    // No motion: the state is where it started (to round-off).
    for (k, (a, b)) in m.state().iter().zip(y0.iter()).enumerate() {
        assert!((a - b).abs() < 1e-9, "state {k} moved from {b} to {a}");
    }
}

#[test]
fn a_straight_run_with_zero_steering_does_not_drift() {
    let mut m = car(25.0);
    drive(&mut m, 0.0, 25.0, 10.0, 0.0);
    let (y, yaw) = (out(&m, "chassis.y"), out(&m, "chassis.yaw"));
    let x = out(&m, "chassis.x");
    println!("x {x} y {y} yaw {yaw}");
    assert!(x > 240.0, "{x}");
    assert!(y.abs() < 1e-3 && yaw.abs() < 1e-5, "drift: y = {y} m, yaw = {yaw} rad after {x} m");
}

#[test]
fn steady_state_cornering_matches_v2_over_r_and_the_linear_understeer_gradient() {
    let base = car(0.0);
    let v = base.vehicle().clone();
    let l = v.wheelbase;
    let k_lin = base.linear_understeer_gradient();
    let sw = 0.03 * v.steer_ratio; // mean road-wheel angle 0.03 rad
    let mut ks = Vec::new();
    for speed in [10.0, 12.0] {
        let mut m = car(speed);
        let path = drive(&mut m, sw, speed, 20.0, 6.0);
        let (_, r) = fit_circle(&path);
        let ay = out(&m, "chassis.ay");
        let vv = out(&m, "chassis.speed");
        let steer = 0.5 * (out(&m, "wheel.frontLeft.steer") + out(&m, "wheel.frontRight.steer"));
        let k = (steer - l / r) / ay;
        println!("V {vv} R {r} ay {ay} v2/R {} K {k} K_lin {k_lin}", vv * vv / r);
        assert!((ay - vv * vv / r).abs() < 0.01 * ay, "a_y = {ay} m/s2, V^2/R = {} m/s2", vv * vv / r);
        ks.push(k);
    }
    for k in ks {
        assert!((k - k_lin).abs() < 0.1 * k_lin.abs(), "understeer gradient {k} vs linear {k_lin} rad/(m/s2)");
    }
}

/// The longitudinal force of a locked tyre (κ = −1, no slip angle) at load `fz`, the file's friction.
fn locked_fx(v: &Vehicle, fz: f64, speed: f64) -> f64 {
    crate::tyre::mf::steady_state(
        &v.tyre,
        &crate::tyre::mf::SlipInput { kappa: -1.0, ..crate::tyre::mf::SlipInput::new(fz, speed) },
    )
    .fx
}

#[test]
fn braking_from_100_kmh_locks_the_wheels_at_the_grip_with_load_transfer_and_stays_stopped() {
    let v0 = 100.0 / 3.6;
    let mut m = car(v0);
    let v = m.vehicle().clone();
    let h = 0.005;
    let (mut t, mut min_omega, mut stopped_at) = (0.0, f64::INFINITY, None);
    let (mut sum_ax, mut sum_pred, mut n_win) = (0.0, 0.0, 0);
    // The CG height of the whole car: sprung CG and the wheel centres.
    let r0 = v.tyre.unloaded_radius;
    let h_all = (v.ms * v.h_cg + 4.0 * v.mu * r0) / v.mass();
    let mut x_stop = 0.0;
    // After the first rest (v_x ≤ 0): the largest excursion from it and the largest speed.
    let (mut x_rest, mut rock, mut v_after) = (0.0, 0.0f64, 0.0f64);
    while t < 8.0 {
        m.set_controls(&Controls { steering_wheel: 0.0, engine_torque: 0.0, brake_pressure: 2e7, gear: 0 });
        m.do_step(t, h).unwrap();
        t += h;
        let speed = out(&m, "chassis.speed");
        for w in WHEELS {
            min_omega = min_omega.min(out(&m, &format!("wheel.{w}.omega")));
        }
        if speed < 80.0 / 3.6 && speed > 30.0 / 3.6 {
            // Prediction: locked tyres at the loads of the steady load transfer m a h / L of the
            // measured deceleration, plus drag; a fixed point of a few iterations.
            let ax = out(&m, "chassis.ax");
            let mut a = ax;
            for _ in 0..5 {
                let dfz = v.mass() * a * h_all / v.wheelbase / 2.0; // a < 0: load to the front
                let (ff, fr) = (v.fz0[0] - dfz, v.fz0[2] + dfz);
                let fx = 2.0 * (locked_fx(&v, ff, speed) + locked_fx(&v, fr, speed));
                a = (fx - v.drag * speed * speed) / v.mass();
            }
            sum_ax += ax;
            sum_pred += a;
            n_win += 1;
        }
        if stopped_at.is_none() && out(&m, "chassis.vx") <= 0.0 {
            stopped_at = Some(t);
            x_rest = out(&m, "chassis.x");
        }
        if stopped_at.is_some() {
            rock = rock.max((out(&m, "chassis.x") - x_rest).abs());
            v_after = v_after.max(out(&m, "chassis.speed"));
        }
        if (t - 6.0).abs() < 0.5 * h {
            x_stop = out(&m, "chassis.x");
        }
    }
    let (ax, pred) = (sum_ax / n_win as f64, sum_pred / n_win as f64);
    println!(
        "mean a_x {ax} predicted {pred}, stopped at {stopped_at:?} s, x {x_stop}, min omega {min_omega}; \
         after the first rest: moved up to {rock} m at up to {v_after} m/s"
    );
    assert!(ax < -8.0, "a locked car on mu 1 decelerates by about g: {ax} m/s2");
    assert!((ax - pred).abs() < 0.02 * pred.abs(), "mean deceleration {ax} vs grip with load transfer {pred} m/s2");
    assert!(min_omega > -1e-3, "a wheel spun backwards: {min_omega} rad/s");
    let ts = stopped_at.expect("the car stops");
    // 27.8 m/s at about 8 m/s2: 3.5 s.
    assert!(ts > 3.0 && ts < 4.0, "stopped after {ts} s");
    let x_end = out(&m, "chassis.x");
    assert!((x_end - x_stop).abs() < 0.01, "the stopped car moved from {x_stop} m (t = 6 s) to {x_end} m (t = 8 s)");
    // After the first rest the locked tyres give back the elastic deflection that carried their
    // sliding force (the tyre layer's projection at standstill, docs/tyre-fmu.md "Low-speed
    // behaviour"), with the body's pitch: measured 37 mm at up to 0.12 m/s; a few centimetres, not
    // the decimetres of the sliding slip memory.
    assert!(rock < 0.05 && v_after < 0.15, "after the first rest: moved {rock} m at up to {v_after} m/s");
    assert!(out(&m, "chassis.speed") < 1e-2, "{}", out(&m, "chassis.speed"));
}

#[test]
fn fmu_state_restores_bit_for_bit_and_bad_parameters_are_refused_by_name() {
    let mut m = car(20.0);
    let ctl = Controls { steering_wheel: 0.5, engine_torque: 80.0, brake_pressure: 1e5, gear: 3 };
    m.set_controls(&ctl);
    for k in 0..50 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let mut w = StateWriter::default();
    m.save_state(&mut w);
    let mut a = m.clone();
    for k in 50..100 {
        a.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let mut b = Car::default();
    b.load_state(&mut StateReader::new(&w.buf)).unwrap();
    for k in 50..100 {
        b.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert_eq!(a.state().map(f64::to_bits), b.state().map(f64::to_bits));
    assert_eq!(a.io.map(f64::to_bits), b.io.map(f64::to_bits));
    let mut c = Car::default();
    for (name, v) in [("body.mass", 0.0), ("body.mass", -5.0), ("steering.ratio", 0.0)] {
        let e = c.set_real(name, v).unwrap_err();
        assert!(e.contains(name), "{e}");
    }
    c.set_track("c9");
    let e = c.initialize(0.0).unwrap_err();
    assert!(e.contains("road.track = \"c9\""), "{e}");
    c.set_track("straight");
    let e = c.initialize(0.0).unwrap_err();
    assert!(e.contains("road.source"), "{e}");
}

#[test]
fn on_a_straight_smooth_road_source_the_car_runs_as_on_the_pad() {
    // road.source = surface of type flat: the profile is 0 everywhere, so the straight road is the pad.
    let mut a = Car::default();
    a.set_real("initial.speed", 15.0).unwrap();
    a.set_track("straight");
    a.set_choice("road.source", "surface").unwrap();
    a.set_choice("road.surface.type", "flat").unwrap();
    a.initialize(0.0).unwrap();
    let mut b = car(15.0);
    for k in 0..100 {
        for m in [&mut a, &mut b] {
            m.set_controls(&Controls { steering_wheel: 0.3, engine_torque: 50.0, brake_pressure: 0.0, gear: 3 });
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
    }
    assert_eq!(a.state().map(f64::to_bits), b.state().map(f64::to_bits));
    // A step of 2 cm under both tracks at x = 10 m lifts the wheels as they pass it.
    let mut s = Car::default();
    s.set_real("initial.speed", 10.0).unwrap();
    s.set_track("straight");
    s.set_choice("road.source", "surface").unwrap();
    s.initialize(0.0).unwrap();
    let z0 = out(&s, "chassis.z");
    let mut fz_max: f64 = 0.0;
    for k in 0..200 {
        s.do_step(k as f64 * 0.01, 0.01).unwrap();
        fz_max = fz_max.max(out(&s, "wheel.frontLeft.Fz"));
    }
    assert!(out(&s, "chassis.x") > 15.0);
    assert!((out(&s, "chassis.z") - z0 - 0.02).abs() < 2e-3, "the car rides 2 cm higher after the step");
    assert!(fz_max > 1.2 * s.vehicle().fz0[0], "the step loads the tyre: {fz_max} N");
}

#[test]
fn external_road_inputs_carry_the_car_like_the_pad() {
    let mut a = Car::default();
    a.set_track("inputs");
    a.set_real("initial.speed", 12.0).unwrap();
    a.initialize(0.0).unwrap();
    let mut b = car(12.0);
    for k in 0..100 {
        for m in [&mut a, &mut b] {
            m.set_controls(&Controls { steering_wheel: 0.2, engine_torque: 20.0, brake_pressure: 0.0, gear: 3 });
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
    }
    assert_eq!(a.state().map(f64::to_bits), b.state().map(f64::to_bits));
    // Contact positions are outputs for the importer.
    let x = out(&a, "wheel.frontLeft.contact.x");
    let cg = out(&a, "chassis.x");
    assert!(x > cg && x - cg < 1.5, "{x} {cg}");
    // Raising the road under all wheels by 1 cm lifts the car by 1 cm.
    let z0 = out(&a, "chassis.z");
    for i in 0..4 {
        a.io[RZ + i] = 0.01;
    }
    for k in 100..400 {
        a.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert!((out(&a, "chassis.z") - z0 - 0.01).abs() < 1e-3);
}

/// A car on road plan `track` (c1 or a file in `resources`), smooth (road.source = inputs), initialized
/// at `speed` [m/s] at station 0 on the lane centre.
fn car_on(track: &str, resources: Option<&Path>, speed: f64) -> Result<Car, String> {
    let mut m = Car::new(&Context { resource_dir: resources.map(Path::to_path_buf) });
    m.set_track(track);
    m.set_real("initial.speed", speed)?;
    m.initialize(0.0)?;
    Ok(m)
}

#[test]
fn at_rest_on_c1_the_car_sits_on_the_cross_slope_and_stays_put() {
    let mut m = car_on("c1", None, 0.0).unwrap();
    let v = m.vehicle().clone();
    // The start: s = 0 on the lane centre, heading of the plan, the chassis parallel to the 2.5 %
    // crossfall (falling to the right: roll positive = right side down), no suspension travel.
    let (s0, n0) = (out(&m, "road.s"), out(&m, "road.n"));
    assert!(s0.abs() < 1e-9 && n0.abs() < 1e-9, "start at s = {s0} m, n = {n0} m");
    let roll = out(&m, "chassis.roll");
    assert!((roll - 0.025f64.atan()).abs() < 1e-6, "roll {roll} rad vs atan 0.025");
    // (Pitch: the corners sit at slightly different heights front and rear, so roll shifts their
    // contact points across the slope by slightly different amounts.)
    let pitch = out(&m, "chassis.pitch");
    assert!(pitch.abs() < 1e-6 && out(&m, "chassis.yaw").abs() < 1e-12, "pitch {pitch} rad");
    for w in WHEELS {
        let t = out(&m, &format!("wheel.{w}.travel"));
        assert!(t.abs() < 1e-6, "{w} travel {t} m");
    }
    // The loads along the normal carry the weight's normal component cos φ m g (the cross slope's
    // share m g sin φ is for the tyres' lateral deflection to take up).
    let weight = v.mass() * G;
    let sum: f64 = WHEELS.iter().map(|w| out(&m, &format!("wheel.{w}.Fz"))).sum();
    assert!((sum - weight * roll.cos()).abs() < 1e-3 * weight, "ΣFz {sum} N vs {weight} N");
    let (x0, y0) = (out(&m, "chassis.x"), out(&m, "chassis.y"));
    let h = 0.01;
    let mut mid = (0.0, 0.0);
    for k in 0..400 {
        m.do_step(k as f64 * h, h).unwrap();
        if k == 199 {
            mid = (out(&m, "chassis.x"), out(&m, "chassis.y"));
        }
    }
    let moved = (out(&m, "chassis.x") - x0).hypot(out(&m, "chassis.y") - y0);
    let late = (out(&m, "chassis.x") - mid.0).hypot(out(&m, "chassis.y") - mid.1);
    let (ds, dn) = (out(&m, "road.s") - s0, out(&m, "road.n") - n0);
    let speed = out(&m, "chassis.speed");
    println!("c1 at rest, 4 s: moved {moved:.3e} m (ds {ds:.3e}, dn {dn:.3e}), {late:.3e} m in the last 2 s, speed {speed:.3e} m/s");
    // The tyres creep sideways (downhill, n < 0) until their lateral deflections carry m g sin φ:
    // about a millimetre, most of it in the first second, then the car stands still.
    assert!(moved < 2e-3 && dn.abs() < 2e-3 && ds.abs() < 5e-4, "drift {moved} m (ds {ds}, dn {dn})");
    assert!(late < 0.2 * moved && speed < 1e-4, "still moving: {late} m in the last 2 s, {speed} m/s");
}

#[test]
fn on_c1_a_straight_run_goes_along_s_and_keeps_its_lateral_offset() {
    let run = |m: &mut Car| {
        let n0 = out(m, "road.n");
        let path = drive(m, 0.0, 20.0, 10.0, 10.0);
        let (s, n) = (out(m, "road.s"), out(m, "road.n"));
        let last = path[path.len() - 1];
        (s, n - n0, last, out(m, "chassis.yaw"))
    };
    // c1's first straight with its 2.5 % crossfall to the right.
    let mut m = car_on("c1", None, 20.0).unwrap();
    let (s, dn, last, yaw) = run(&mut m);
    println!("c1, 20 m/s, zero steer, 10 s: s = {s:.3} m, n - n0 = {dn:.4} m, yaw {yaw:.3e} rad");
    assert!((s - 200.0).abs() < 2.0, "s = {s} m after 10 s at 20 m/s");
    // The first straight runs along world x from the origin: s follows x.
    assert!((s - last[0]).abs() < 1e-6, "s {s} vs x {}", last[0]);
    // The same straight level across: no drift at all.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("level.csv"),
        "s_start_m,type,length_m,turn,radius_start_m,radius_end_m,cross_slope_start_pct,cross_slope_end_pct\n\
         0,straight,420,,,,0,0\n",
    )
    .unwrap();
    let mut level = car_on("level.csv", Some(dir.path()), 20.0).unwrap();
    let (s_l, dn_l, _, yaw_l) = run(&mut level);
    println!("level copy: s = {s_l:.3} m, n - n0 = {dn_l:.3e} m, yaw {yaw_l:.3e} rad");
    assert!(dn_l.abs() < 1e-3 && yaw_l.abs() < 1e-5, "level straight: drift {dn_l} m, yaw {yaw_l} rad");
    // On the crossfall the side force m g sin φ pulls the car downhill (to the right, n < 0) and the
    // understeering car (the front axle the more compliant) turns its nose downhill: a drift a
    // driver corrects, of the order of a metre over 200 m, never uphill.
    assert!(dn < 0.0 && yaw < 0.0 && dn > -2.5, "crossfall drift {dn} m, yaw {yaw} rad over 200 m");
}

#[test]
fn a_plan_file_in_resources_is_the_ground_and_the_start() {
    let dir = tempfile::tempdir().unwrap();
    // A road heading north (90°) with the lane 1.5 m left of the reference line, level across.
    std::fs::write(
        dir.path().join("north.csv"),
        "lane_offset_m,1.5\nstart_x_m,10\nstart_y_m,20\nstart_heading_deg,90\n\
         s_start_m,type,length_m,turn,radius_start_m,radius_end_m,cross_slope_start_pct,cross_slope_end_pct\n\
         0,straight,300,,,,0,0\n",
    )
    .unwrap();
    let mut m = car_on("north.csv", Some(dir.path()), 15.0).unwrap();
    // s = 0 on the lane centre: 1.5 m left of (10, 20) heading north is (8.5, 20).
    let (x, y) = (out(&m, "chassis.x"), out(&m, "chassis.y"));
    assert!((x - 8.5).abs() < 1e-9 && (y - 20.0).abs() < 1e-9, "start ({x}, {y})");
    assert!((out(&m, "chassis.yaw") - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!((out(&m, "road.n") - 1.5).abs() < 1e-9 && out(&m, "road.s").abs() < 1e-9);
    assert!(out(&m, "chassis.roll").abs() < 1e-12, "level road, roll {}", out(&m, "chassis.roll"));
    drive(&mut m, 0.0, 15.0, 4.0, 0.0);
    let (s, n) = (out(&m, "road.s"), out(&m, "road.n"));
    assert!((s - 60.0).abs() < 1.0 && (s - (out(&m, "chassis.y") - 20.0)).abs() < 1e-6, "s = {s} m");
    assert!((n - 1.5).abs() < 1e-3, "n = {n} m");
    // The same file by an absolute path, without a resources folder.
    let abs = dir.path().join("north.csv");
    assert!(car_on(abs.to_str().unwrap(), None, 0.0).is_ok());
}

#[test]
fn an_unknown_track_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let e = car_on("nowhere.csv", Some(dir.path()), 0.0).unwrap_err();
    assert!(e.contains("road.track = \"nowhere.csv\"") && e.contains("c1"), "{e}");
    // A plan file with an error: the message names the file's line.
    std::fs::write(dir.path().join("bad.csv"), "s_start_m,type,length_m,turn,radius_start_m,radius_end_m,cross_slope_start_pct,cross_slope_end_pct\n0,arc,50,left,-20,,0,0\n").unwrap();
    let e = car_on("bad.csv", Some(dir.path()), 0.0).unwrap_err();
    assert!(e.contains("road.track = \"bad.csv\"") && e.contains("line 2"), "{e}");
}
