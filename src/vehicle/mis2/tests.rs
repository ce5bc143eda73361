//! Physics and interface tests of MIS-2 (docs/mis2.md, "Validation").

use super::*;
use crate::model::Kind;

/// A model on a surface (`road.source = surface`) over a short grid.
/// `length` is the plank/pot-hole/roof length; ramps rise at 10 %.
fn on_surface(kind: &str, height: f64, length: f64, v_kmh: f64) -> Mis2 {
    let mut m = Mis2::default();
    m.set_choice("road.source", "surface").unwrap();
    m.set_choice("road.surface.type", kind).unwrap();
    m.set_parameter("road.surface.height", height).unwrap();
    m.set_parameter("road.surface.length", length).unwrap();
    m.set_parameter("road.surface.start", 1.0).unwrap();
    m.set_parameter("road.surface.slope", 0.1).unwrap();
    m.set_parameter("road.grid.length", 8.0).unwrap();
    m.set_parameter("vehicle.speed0", v_kmh / 3.6).unwrap();
    m
}

/// Runs until `t_end` in communication steps `h`; calls `f` after every step.
fn run(m: &mut Mis2, t_end: f64, h: f64, mut f: impl FnMut(&Mis2)) {
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        assert_eq!(m.do_step(k as f64 * h, h).unwrap(), StepOutcome::Done);
        f(m);
    }
}

/// Every damping zero, no friction limit, no rolling resistance.
fn conservative(m: &mut Mis2) {
    for n in ["suspension.c", "tyre.radial.c", "tyre.tangential.c", "drive.halfAxle.c", "drive.clutch.c"] {
        m.set_parameter(n, 0.0).unwrap();
    }
    m.set_parameter("tyre.friction", 1e9).unwrap();
    m.set_parameter("tyre.rollingResistance", 0.0).unwrap();
}

/// Largest |E − E0| over a run, relative to the initial kinetic energy.
fn energy_error(profile: &Profile, step: f64, t_end: f64) -> f64 {
    let mut m = Mis2::default();
    conservative(&mut m);
    m.set_parameter("solver.step", step).unwrap();
    m.set_profile(profile).unwrap();
    m.initialize(0.0).unwrap();
    let e0 = m.outputs().energy;
    let y = m.state();
    let ke0 = 0.5 * (5448.0 * y[VX] * y[VX] + 44.0 * y[WK] * y[WK] + 2.87 * y[WM] * y[WM]);
    let mut worst: f64 = 0.0;
    let mut lifted = false;
    run(&mut m, t_end, 1e-3, |m| {
        worst = worst.max((m.outputs().energy - e0).abs());
        lifted |= !m.outputs().e.in_contact;
    });
    assert!(!lifted, "the wheel left the road: the energy test needs permanent contact");
    worst / ke0
}

fn sampled(z: impl Fn(f64) -> f64, len: f64, dx: f64) -> Profile {
    let n = (len / dx).round() as usize + 1;
    Profile::from_samples(-1.0, dx, (0..n).map(|k| z(-1.0 + k as f64 * dx)).collect(), None).unwrap()
}

#[test]
fn energy_is_conserved_on_smooth_roads_and_the_error_shrinks_with_the_step() {
    // An endless sine (20 mm, 2 m) and a 0.2 m ramp with rounded ends
    // (quintic smoother-step over 2 m: zero slope and curvature at both ends).
    let sine = sampled(|x| 0.02 * (std::f64::consts::TAU * x / 2.0).sin(), 10.0, 1e-3);
    let ramp = sampled(
        |x| {
            let t = ((x - 1.0) / 2.0).clamp(0.0, 1.0);
            0.2 * t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
        },
        10.0,
        1e-3,
    );
    for (name, p, tol_coarse) in [("sine", &sine, 1e-5), ("ramp", &ramp, 1e-5)] {
        let coarse = energy_error(p, 4e-4, 1.5);
        let fine = energy_error(p, 2e-4, 1.5);
        let finer = energy_error(p, 1e-4, 1.5);
        eprintln!("energy error / KE0 on the {name}: {coarse:.3e} (0.4 ms), {fine:.3e} (0.2 ms), {finer:.3e} (0.1 ms)");
        assert!(coarse < tol_coarse, "{name}: {coarse}");
        assert!(fine < coarse / 2.0, "{name}: error does not shrink with the step: {coarse} -> {fine}");
        assert!(finer < fine / 2.0, "{name}: error does not shrink with the step: {fine} -> {finer}");
    }
}

#[test]
fn flat_road_keeps_v0_rolls_without_slip_and_starts_in_equilibrium() {
    let mut m = on_surface("flat", 0.0, 1.0, 10.0);
    m.set_parameter("tyre.rollingResistance", 0.0).unwrap();
    m.initialize(0.0).unwrap();
    let o = *m.outputs();
    for (k, a) in o.e.dy.iter().enumerate().skip(1) {
        if k != PK && k != PM && k != X {
            assert!(a.abs() < 1e-9, "initial acceleration of state {k}: {a}");
        }
    }
    let (y0, v0) = (m.state(), 10.0 / 3.6);
    assert!((o.e.fr - (5448.0 * G)).abs() < 1e-6 * o.e.fr);
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    run(&mut m, 2.0, 1e-3, |m| {
        let y = m.state();
        worst.0 = worst.0.max((y[VX] - v0).abs());
        worst.1 = worst.1.max(m.outputs().e.vt.abs());
        worst.2 = worst.2.max((y[YK] - y0[YK]).abs().max((y[Y0] - y0[Y0]).abs()));
    });
    assert!(worst.0 < 1e-10 && worst.1 < 1e-10 && worst.2 < 1e-10, "{worst:?}");
    assert!((m.state()[X] - 2.0 * v0).abs() < 1e-9);
}

/// (x, speed, ax, M_D, M_S) after every 1 ms over the whole run.
fn history(m: &mut Mis2, t_end: f64) -> Vec<[f64; 8]> {
    m.initialize(0.0).unwrap();
    let mut h = Vec::new();
    run(m, t_end, 1e-3, |m| {
        let o = m.outputs();
        let y = m.state();
        h.push([y[X], y[VX], o.e.dy[VX], o.e.md, o.e.md / m.ratio(), o.e.fx, o.e.fy, y[YK]]);
    });
    h
}

#[test]
fn ramp_up_slows_wavily_and_ramp_down_speeds_up_against_the_drive() {
    // 0.2 m at 10 % from x = 1 m: the ramp runs from 1 to 3 m.
    let mut up = on_surface("rampUp", 0.2, 2.0, 10.0);
    let h = history(&mut up, 1.6);
    let on: Vec<&[f64; 8]> = h.iter().filter(|r| r[0] > 1.3 && r[0] < 3.0).collect();
    assert!(on.len() > 300);
    let v_end = on.last().unwrap()[1];
    assert!(v_end < 10.0 / 3.6 - 0.1, "the speed must fall on the ramp: {v_end}");
    // Not linear: the drive line's oscillation (about 1 Hz: the engine
    // inertia J_M i² against the vehicle through k_D) is superposed, so the
    // speed departs from the straight line between its ends and the
    // deceleration has interior extrema.
    let (a, b) = (on[0], on[on.len() - 1]);
    let dev =
        on.iter().map(|r| (r[1] - (a[1] + (b[1] - a[1]) * (r[0] - a[0]) / (b[0] - a[0]))).abs()).fold(0.0, f64::max);
    let ax: Vec<f64> = on.iter().map(|r| r[2]).collect();
    let extrema = ax.windows(3).filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0).count();
    eprintln!(
        "ramp up: speed drop {:.3} m/s, departure from linear {dev:.4} m/s, {extrema} extrema of ax",
        a[1] - b[1]
    );
    assert!(dev > 0.05 * (a[1] - b[1]) && extrema >= 2, "dev {dev}, extrema {extrema}");
    // Ramp down (leaving the inclined plane): faster, the half-axle brakes.
    let mut down = on_surface("rampDown", 0.2, 2.0, 5.0);
    let h = history(&mut down, 2.4);
    let on: Vec<&[f64; 8]> = h.iter().filter(|r| r[0] > 1.3 && r[0] < 3.0).collect();
    assert!(on.last().unwrap()[1] > 5.0 / 3.6 + 0.1);
    let md = on.iter().map(|r| r[3]).sum::<f64>() / on.len() as f64;
    assert!(md < 0.0, "the half-axle torque must brake the wheel on the way down: mean {md}");
}

fn step_run(v_kmh: f64, gear: &str) -> (Vec<[f64; 8]>, f64) {
    let mut m = on_surface("step", 0.05, 1.0, v_kmh);
    m.set_choice("drive.gear", gear).unwrap();
    let t = 2.5 / (v_kmh / 3.6);
    let h = history(&mut m, t);
    (h, m.y[YK])
}

#[test]
fn step_lifts_the_wheel_early_and_loads_the_drive_more_at_higher_speed() {
    let (h10, _) = step_run(10.0, "third");
    let yk0 = h10[0][7];
    // The round wheel meets the corner 0.5·sin(acos(0.9)) = 0.218 m early.
    let first = h10.iter().find(|r| r[7] - yk0 > 1e-4).unwrap()[0];
    assert!(first < 1.0 - 0.1 && first > 1.0 - 0.25, "vertical motion starts at x = {first}");
    let ms_before = h10.iter().filter(|r| r[0] < 0.7).map(|r| r[4].abs()).fold(0.0, f64::max);
    let ms_peak = h10.iter().map(|r| r[4].abs()).fold(0.0, f64::max);
    assert!(ms_peak > 5.0 * ms_before.max(1.0), "clutch torque peak {ms_peak} vs before {ms_before}");
    let peaks = |h: &[[f64; 8]]| {
        (h.iter().map(|r| r[5].abs()).fold(0.0, f64::max), h.iter().map(|r| r[6]).fold(f64::NEG_INFINITY, f64::max))
    };
    let (fx10, fy10) = peaks(&h10);
    let (h20, _) = step_run(20.0, "third");
    let (fx20, fy20) = peaks(&h20);
    eprintln!("step 5 cm: |F_x| {fx10:.0} -> {fx20:.0} N, F_y {fy10:.0} -> {fy20:.0} N (10 -> 20 km/h)");
    assert!(fx20 > fx10 && fy20 > 1.05 * fy10, "{fx10} {fx20} {fy10} {fy20}");
}

#[test]
fn halving_the_step_changes_force_peaks_little() {
    let peak = |step: f64| {
        let mut m = on_surface("step", 0.05, 1.0, 10.0);
        m.set_parameter("solver.step", step).unwrap();
        let h = history(&mut m, 0.9);
        (h.iter().map(|r| r[5].abs()).fold(0.0, f64::max), h.iter().map(|r| r[6]).fold(0.0, f64::max))
    };
    let (a, b) = (peak(2e-4), peak(1e-4));
    let rel = ((a.0 - b.0).abs() / b.0).max((a.1 - b.1).abs() / b.1);
    eprintln!("step peaks 0.2 ms vs 0.1 ms: relative change {rel:.2e}");
    assert!(rel < 1e-3, "{a:?} vs {b:?}");
}

#[test]
fn nearest_point_search_equals_a_full_scan() {
    let z: Vec<f64> =
        (0..3000).map(|k| 0.03 * ((k as f64) * 0.013).sin() + if k > 1500 { 0.05 } else { 0.0 }).collect();
    let g = Grid::new(-0.5, 1e-3, z);
    let mut pts = vec![(0.3, 0.48), (1.0, 0.52), (0.99, 0.5), (1.2, 0.53), (-0.3, 0.47), (2.3, 0.55)];
    // and a sweep of centres over the whole grid at several heights
    for k in 0..120 {
        pts.push((-0.45 + k as f64 * 0.0247, 0.42 + 0.0013 * (k % 37) as f64));
    }
    for (sx, sy) in pts {
        let got = g.nearest(sx, sy, sx, 0.5);
        let mut best = f64::INFINITY;
        for i in 0..g.prof.left.len() - 1 {
            let (xa, za) = (g.prof.x0 + i as f64 * g.prof.dx, g.prof.left[i]);
            let dz = g.prof.left[i + 1] - za;
            let s = (((sx - xa) * g.prof.dx + (sy - za) * dz) / (g.prof.dx * g.prof.dx + dz * dz)).clamp(0.0, 1.0);
            best = best.min((sx - xa - s * g.prof.dx).hypot(sy - za - s * dz));
        }
        assert!((got.dist - best).abs() < 1e-14, "({sx}, {sy}): {} vs {best}", got.dist);
    }
}

#[test]
fn inputs_source_builds_the_road_from_the_previewed_samples() {
    // The step sampled at road.previewX after each 1 ms step, as an
    // external road model would provide it, against the surface source.
    let step = |x: f64| if x >= 1.0 { 0.05 } else { 0.0 };
    let mut a = on_surface("step", 0.05, 1.0, 10.0);
    a.initialize(0.0).unwrap();
    let h = 2.5e-4;
    let mut b = Mis2::default();
    b.set_road_z(step(b.preview_x()));
    b.initialize(0.0).unwrap();
    let (mut peak_a, mut peak_b, mut dyk) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..3600 {
        let t = k as f64 * h;
        b.set_road_z(step(b.preview_x()));
        a.do_step(t, h).unwrap();
        b.do_step(t, h).unwrap();
        let (oa, ob) = (a.outputs(), b.outputs());
        peak_a = peak_a.max(oa.e.fy);
        peak_b = peak_b.max(ob.e.fy);
        dyk = dyk.max((a.y[YK] - b.y[YK]).abs());
        assert!((oa.env.ye - ob.env.ye).abs() < 3e-3, "t {t}: envelope {} vs {}", oa.env.ye, ob.env.ye);
    }
    let rel = (peak_a - peak_b).abs() / peak_a;
    eprintln!(
        "inputs vs surface over a 5 cm step: peak F_y {peak_b:.0} vs {peak_a:.0} N ({rel:.2e}), |d yK| <= {dyk:.3e} m"
    );
    // The edge is known only to the grid (1 mm) and the input spacing.
    assert!(rel < 0.02 && dyk < 5e-4, "{rel} {dyk}");
}

#[test]
fn save_load_continues_bit_identically() {
    for source in ["surface", "inputs"] {
        let mut m = on_surface("plank", 0.05, 0.3, 10.0);
        m.set_choice("road.source", source).unwrap();
        m.initialize(0.0).unwrap();
        let feed = |m: &mut Mis2| {
            let x = m.preview_x();
            m.set_road_z(if (1.0..1.3).contains(&x) { 0.05 } else { 0.0 });
        };
        for k in 0..300 {
            feed(&mut m);
            m.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let mut w = StateWriter::default();
        m.save_state(&mut w);
        let mut c = Mis2::default();
        c.load_state(&mut StateReader::new(&w.buf)).unwrap();
        for k in 300..600 {
            feed(&mut m);
            feed(&mut c);
            m.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            c.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let bits = |m: &Mis2| m.y.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&m), bits(&c), "{source}");
        assert_eq!(m.outputs(), c.outputs());
        assert!(c.load_state(&mut StateReader::new(&w.buf[..w.buf.len() - 3])).is_err());
    }
}

/// The output slots hold what the outputs' formulas give at the state, after
/// initialization, after every step (a brake and the Magic Formula law too) and after an
/// FMU state is restored; the input slots are the torques and road.z in use.
#[test]
fn slots_hold_the_outputs_at_every_point() {
    let check = |m: &Mis2, when: &str| {
        for (k, (name, _, _, get)) in OUTPUTS.iter().enumerate() {
            assert_eq!(m.io[OUT0 + k].to_bits(), get(m, 0).to_bits(), "{name} {when}");
        }
        assert_eq!(m.io[OUT_GRIP].to_bits(), m.grip_in_use().to_bits(), "tyre.gripInUse {when}");
        let t = Mis2::table();
        for (name, slot) in [("drive.engine.torque", IN_ENGINE), ("brake.torque", IN_BRAKE), ("road.z", IN_ROAD_Z)] {
            let (_, v) = t.by_name(name).unwrap();
            assert_eq!(v.arg, slot, "{name}");
        }
    };
    for law in ["tangentialSpring", "magicFormula"] {
        let mut m = on_surface("plank", 0.05, 0.3, 20.0);
        m.set_choice("tyre.law", law).unwrap();
        m.initialize(0.0).unwrap();
        check(&m, "after initialization");
        let mut saved = None;
        for k in 0..400 {
            m.set_torques(if k < 200 { 800.0 } else { 0.0 }, if k < 200 { 0.0 } else { 3000.0 });
            m.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            check(&m, &format!("{law}, step {k}"));
            if k == 250 {
                let mut w = StateWriter::default();
                m.save_state(&mut w);
                saved = Some((w, m.io));
            }
        }
        let fx = OUTPUTS.iter().position(|o| o.0 == "tyre.Fx").unwrap();
        assert!(m.grip_in_use() > 0.0 && m.io[OUT0 + fx] != 0.0, "{law}: a force in use");
        let (w, io) = saved.unwrap();
        m.load_state(&mut StateReader::new(&w.buf)).unwrap();
        check(&m, "after fmi2SetFMUstate");
        assert_eq!(m.io.map(f64::to_bits), io.map(f64::to_bits), "{law}: the slots of the saved state");
        assert_eq!((m.io[IN_ENGINE], m.io[IN_BRAKE]), (0.0, 3000.0));
    }
}

/// nearest_index is `round().clamp() as usize` at halves, just below and above them, at the
/// ends, beyond them, for negative numbers, NaN and infinities.
#[test]
fn nearest_index_is_round_then_clamp() {
    let old = |t: f64, last: usize| t.round().clamp(0.0, last as f64) as usize;
    let mut ts = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0, 1e300, -1e300, 5e-324];
    for k in 0..2_000 {
        let h = k as f64 * 0.5;
        ts.extend([h, -h, f64::from_bits(h.to_bits() + 1), f64::from_bits(h.to_bits().saturating_sub(1)), h + 0.25]);
    }
    ts.extend([0.49999999999999994, 0.5000000000000001, 2.0f64.powi(52) - 0.5, 2.0f64.powi(53)]);
    for last in [0, 1, 7, 999, 1000, 1 << 40] {
        for &t in &ts {
            assert_eq!(nearest_index(t, last), old(t, last), "t = {t:e}, last = {last}");
        }
    }
}

#[test]
fn bad_parameters_are_named() {
    let mut m = Mis2::default();
    for (name, v) in [("wheel.radius", 0.0), ("drive.ratio", 0.0), ("tyre.radial.k", -1.0), ("vehicle.speed0", -1.0)] {
        let e = m.set_parameter(name, v).unwrap_err();
        assert!(e.contains(name) && e.contains(&format!("{v}")), "{e}");
    }
    let mut m = on_surface("step", 0.5, 1.0, 10.0);
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("road.surface.height") && e.contains("wheel.radius"), "{e}");
    let mut m = Mis2::default();
    m.set_choice("road.source", "file").unwrap();
    let e = m.initialize(0.0).unwrap_err();
    assert!(e.contains("road.file"), "{e}");
    let mut m = Mis2::default();
    m.p[RW] = -0.5; // as if set behind the table's back
    assert!(m.initialize(0.0).unwrap_err().contains("wheel.radius = -0.5"));
}

#[test]
fn gears_and_ratio() {
    let mut m = Mis2::default();
    m.initialize(0.0).unwrap();
    assert_eq!(m.ratio(), 20.5);
    m.set_choice("drive.gear", "fifth").unwrap();
    m.initialize(0.0).unwrap();
    assert_eq!(m.ratio(), 5.5);
    m.set_choice("drive.gear", "ratio").unwrap();
    m.set_parameter("drive.ratio", 12.0).unwrap();
    m.initialize(0.0).unwrap();
    assert_eq!(m.ratio(), 12.0);
    let ph = m.d.ph;
    assert!((ph.kd - 1.0 / (1.0 / 32_165.0 + 1.0 / (1e6 * 144.0))).abs() < 1e-9);
    let y = m.state();
    assert!((y[WM] - 12.0 * y[WK]).abs() < 1e-12 && (y[WK] * 0.5 - 10.0 / 3.6).abs() < 1e-12);
}

#[test]
fn max_sub_steps_discards() {
    let mut m = Mis2::default();
    m.set_choice("solver.maxSubSteps", "3").unwrap();
    m.initialize(0.0).unwrap();
    assert_eq!(m.do_step(0.0, 3e-4).unwrap(), StepOutcome::Done);
    match m.do_step(3e-4, 1e-3).unwrap() {
        StepOutcome::Discard { last_time, .. } => assert!((last_time - 6e-4).abs() < 1e-15),
        o => panic!("{o:?}"),
    }
}

#[test]
fn table_is_consistent() {
    let t = Mis2::table();
    let mut names: Vec<&str> = t.vars.iter().map(|v| v.name.as_str()).collect();
    names.sort();
    let n = names.len();
    names.dedup();
    assert_eq!(n, names.len(), "duplicate names");
    for d in PARAMS.iter() {
        assert!(t.vr(d.name).is_some(), "{}", d.name);
    }
    for want in [
        "drive.engine.torque",
        "brake.torque",
        "road.z",
        "drive.clutch.torque",
        "drive.clutch.torqueRatio",
        "road.previewX",
        "energy.total",
    ] {
        assert!(t.vr(want).is_some(), "{want}");
    }
    let m = Mis2::default();
    let (_, v) = t.by_name("vehicle.speed").unwrap();
    match &v.kind {
        Kind::Real { display_unit, get, .. } => {
            assert_eq!(*display_unit, Some("km/h"));
            assert_eq!(get(&m, v.arg), 10.0 / 3.6);
        }
        _ => panic!(),
    }
}

#[test]
fn iso8608_source_is_the_shared_roads_left_track() {
    let mut m = Mis2::default();
    m.set_choice("road.source", "iso8608").unwrap();
    m.set_choice("road.iso.class", "B").unwrap();
    m.set_parameter("road.grid.length", 20.0).unwrap();
    m.set_parameter("vehicle.x0", 2.0).unwrap();
    m.initialize(0.0).unwrap();
    let built = m.cfg.build(None).unwrap().unwrap();
    let mut worst: f64 = 0.0;
    run(&mut m, 1.0, 1e-3, |m| {
        let x = m.state()[X];
        // the grid is 1 mm, the generated profile 10 mm: both linear, so equal on the grid points
        let k = ((x - m.road.grid.prof.x0) / m.road.grid.prof.dx).round();
        let xk = m.road.grid.prof.x0 + k * m.road.grid.prof.dx;
        worst = worst.max((m.road.grid.height(xk) - built.z(Track::Left, xk)).abs());
        assert!(m.outputs().e.in_contact && m.outputs().e.fr > 0.0);
    });
    assert!(worst < 1e-15, "{worst}");
    assert!(m.state()[X] > 4.7);
}

#[test]
fn the_surface_friction_scale_multiplies_the_tyre_friction() {
    let mut m = on_surface("flat", 0.0, 1.0, 10.0);
    m.set_parameter("road.surface.frictionScale", 0.5).unwrap();
    m.initialize(0.0).unwrap();
    assert!((m.d.ph.mu - 0.4).abs() < 1e-15);
    // A saved state rebuilds the same road and the same scaled friction.
    let mut w = StateWriter::default();
    m.save_state(&mut w);
    let mut c = Mis2::default();
    c.load_state(&mut StateReader::new(&w.buf)).unwrap();
    assert_eq!(c.d.ph, m.d.ph);
}

#[test]
fn envelope_entries_equal_the_road_layers_table() {
    // Rough samples with a step and a spike: many crossings of the caps.
    let z: Vec<f64> = (0..2500)
        .map(|k| {
            let k = k as f64;
            0.01 * (k * 0.37).sin() + 0.004 * (k * 1.9).cos() + if k > 1200.0 { 0.05 } else { 0.0 }
        })
        .collect();
    let road = RoadTable::received(Grid::new(-1.0, 1e-3, z), 0.5, (0.0, 0.0));
    let g = &road.grid;
    let e = envelope(&g.prof, Track::Left, 0.5).unwrap();
    for k in (0..2500).step_by(7) {
        let p = g.envelope_entry(k, &road.caps);
        assert!((p.ye - e.ye[k]).abs() < 1e-15, "k {k}");
        assert_eq!((p.contact_x, p.arm, p.angle), (e.contact_x[k], e.ry[k], e.alpha[k]), "k {k}");
    }
}

/// The envelope entry read as slices (`Grid::envelope_entry`) is bit for bit the entry of its
/// definition with every index clamped, for every k from the grid's start to beyond its end
/// (the window over the start, inside, over the end, past it) and for grids shorter than the
/// window; and the segment index without floor is ⌊t⌋ clamped, NaN and negatives at 0.
#[test]
fn envelope_entry_slices_equal_the_clamped_definition() {
    let clamped = |g: &Grid, k: usize, caps: &[f64]| -> (u64, i64) {
        let (z, n, m) = (&g.prof.left, g.prof.left.len() as i64, (caps.len() / 2) as i64);
        let (mut best, mut off) = (f64::NEG_INFINITY, 0i64);
        for (c, o) in caps.iter().zip(-m..=m) {
            let v = z[(k as i64 + o).clamp(0, n - 1) as usize] + c;
            if v >= best {
                (best, off) = (v, o);
            }
        }
        (best.to_bits(), off)
    };
    for n in [1usize, 2, 7, 40, 300] {
        // Plateaus (ties) and a spike, so that ties to the larger ξ matter.
        let z: Vec<f64> = (0..n).map(|k| if k % 9 < 3 { 0.002 } else { 0.003 * ((k as f64) * 0.7).sin() }).collect();
        let road = RoadTable::received(Grid::new(-0.05, 1e-3, z), 0.02, (0.0, 0.0));
        let (g, m) = (&road.grid, road.caps.len() / 2);
        assert!(m >= 10, "a window wider than the short grids: m = {m}");
        for k in 0..n + m + 3 {
            let p = g.envelope_entry(k, &road.caps);
            let (best, off) = clamped(g, k, &road.caps);
            assert_eq!(p.ye.to_bits(), best, "n {n}, k {k}");
            assert_eq!(p.arm, off as f64 * 1e-3, "n {n}, k {k}");
        }
    }
    let g = Grid::new(1.0, 0.1, vec![0.0; 11]);
    for (x, i) in [(f64::NAN, 0), (-3.0, 0), (1.0, 0), (1.05, 0), (1.1 + 1e-12, 1), (1.55, 5), (1.95, 9), (9.0, 9)] {
        assert_eq!(g.segment_index(x), i, "x = {x}");
    }
}

/// A shift from 3rd (i = 20.5) to 5th (i = 5.5) while driving on a flat road (`drive.gear`
/// tunable): nothing moves before the next step; at it the engine speed jumps by the ratio,
/// the wheel speed and the vehicle do not, the half-axle torque changes only as far as the
/// series stiffness k_D(i) does, and the energy changes by exactly the synchronizer's work
/// ΔE = ½J_M(φ̇M'² − φ̇M²) + ½(k_D' − k_D)θ² (the bookkeeping of `Mis2::apply_tunables`).
#[test]
fn a_gear_shift_maps_the_engine_side_and_keeps_the_wheel_and_the_energy_bookkeeping() {
    let mut m = Mis2::default();
    m.set_parameter("vehicle.speed0", 30.0 / 3.6).unwrap();
    m.initialize(0.0).unwrap();
    m.set_torques(300.0, 0.0);
    run(&mut m, 1.0, 1e-3, |_| {});
    let (y0, e0, md0, kd0) = (m.state(), m.outputs().energy, m.outputs().e.md, m.d.ph.kd);
    m.set_choice("drive.gear", "fifth").unwrap();
    m.tunable_changed().unwrap();
    assert_eq!(m.ratio(), 20.5, "not before the next step");
    assert_eq!(m.state(), y0);
    // A step so short that the dynamics cannot move: the jump is the shift's alone.
    let tiny = 1e-9;
    m.do_step(1.0, tiny).unwrap();
    let y1 = m.state();
    assert_eq!(m.ratio(), 5.5);
    let q = 5.5 / 20.5;
    assert!((y1[WM] - q * y0[WM]).abs() < 1e-6 * y0[WM].abs(), "engine speed {} -> {}", y0[WM], y1[WM]);
    assert!((y1[WK] - y0[WK]).abs() < 1e-6 * y0[WK].abs(), "wheel speed {} -> {}", y0[WK], y1[WK]);
    assert!((y1[VX] - y0[VX]).abs() < 1e-9 && (y1[X] - y0[X]).abs() < 1e-6);
    // The twist at the wheel axle is kept: M_D scales with k_D only (and b_D θ̇).
    let theta = y0[PM] / 20.5 - y0[PK];
    assert!((y1[PM] / 5.5 - y1[PK] - theta).abs() < 1e-9, "twist {theta}");
    let (md1, kd1) = (m.outputs().e.md, m.d.ph.kd);
    let bound = (kd1 / kd0 - 1.0).abs() * md0.abs() + 0.05 * md0.abs() + 1.0;
    assert!((md1 - md0).abs() <= bound, "half-axle torque {md0} -> {md1} N.m (k_D {kd0} -> {kd1})");
    let jm = m.d.ph.jm;
    let de = 0.5 * jm * (y1[WM] * y1[WM] - y0[WM] * y0[WM]) + 0.5 * (kd1 - kd0) * theta * theta;
    let e1 = m.outputs().energy;
    assert!(
        ((e1 - e0) - de).abs() < 1e-3 * de.abs().max(1.0),
        "energy {e0} -> {e1} J: jump {} J, synchronizer work {de} J",
        e1 - e0
    );
    // A fixed parameter is still refused while stepping only by the FMI layer; in Rust it
    // needs initialize(): stepping with it changed is an error.
    m.set_parameter("wheel.radius", 0.45).unwrap();
    assert!(m.do_step(1.0 + tiny, 1e-3).is_err());
}

/// The ratio table `drive.ratios` (12 gears, geometric through Mišún's 20.5 and 5.5) and the
/// input `drive.gearCommand`: 0 keeps the `drive.gear` parameter; n selects gear n of the
/// table at the next step (the same twist-keeping shift as the parameter: the engine side is
/// re-mapped by i'/i, the wheel does not move), reported by `drive.gearInUse`; an FMU state
/// keeps the command; a command outside 0 … 12 is refused where it is set, naming the value.
#[test]
fn the_gear_command_selects_a_gear_of_the_ratio_table_at_the_next_step() {
    assert_eq!(DEFAULT_RATIOS[3], 20.5);
    assert_eq!(DEFAULT_RATIOS[8], 5.5);
    let phi = (20.5f64 / 5.5).powf(0.2);
    for (n, w) in DEFAULT_RATIOS.windows(2).enumerate() {
        assert!((w[0] / w[1] / phi - 1.0).abs() < 2e-3, "step {} -> {}: {}", n + 1, n + 2, w[0] / w[1]);
    }
    let gear_in_use = |m: &Mis2| {
        let t = Mis2::table();
        let (_, v) = t.by_name("drive.gearInUse").unwrap();
        match v.kind {
            Kind::Integer { get, .. } => get(m, v.arg),
            _ => panic!("drive.gearInUse is not an Integer"),
        }
    };
    let mut m = Mis2::default();
    m.set_parameter("vehicle.speed0", 30.0 / 3.6).unwrap();
    m.initialize(0.0).unwrap();
    m.set_torques(300.0, 0.0);
    run(&mut m, 0.5, 1e-3, |_| {});
    assert_eq!((m.ratio(), gear_in_use(&m)), (20.5, 0), "command 0: the drive.gear parameter (third)");
    let y0 = m.state();
    let mut w = StateWriter::default();
    m.save_state(&mut w);
    m.set_choice("drive.gearCommand", "9").unwrap();
    assert_eq!((m.ratio(), gear_in_use(&m)), (20.5, 0), "not before the next step");
    m.do_step(0.5, 1e-9).unwrap();
    assert_eq!((m.ratio(), gear_in_use(&m)), (5.5, 9));
    let y1 = m.state();
    assert!((y1[WM] - 5.5 / 20.5 * y0[WM]).abs() < 1e-6 * y0[WM].abs(), "engine {} -> {}", y0[WM], y1[WM]);
    assert!((y1[WK] - y0[WK]).abs() < 1e-6 * y0[WK].abs(), "wheel {} -> {}", y0[WK], y1[WK]);
    // A tuned ratio of the gear in use is a shift too.
    m.set_parameter("drive.ratios[9]", 6.0).unwrap();
    m.do_step(0.5 + 1e-9, 1e-9).unwrap();
    assert_eq!(m.ratio(), 6.0);
    // Back to 0: the drive.gear parameter again.
    m.set_choice("drive.gearCommand", "0").unwrap();
    m.do_step(0.5 + 2e-9, 1e-9).unwrap();
    assert_eq!((m.ratio(), gear_in_use(&m)), (20.5, 0));
    // The state taken before the command restores gear and command.
    m.load_state(&mut StateReader::new(&w.buf)).unwrap();
    assert_eq!((m.ratio(), gear_in_use(&m), m.gear_cmd), (20.5, 0, 0));
    assert_eq!(m.state(), y0);
    let e = m.set_choice("drive.gearCommand", "13").unwrap_err();
    assert!(e.contains("drive.gearCommand") && e.contains("13"), "{e}");
    assert_eq!(m.gear_cmd, 0);
    // Set before initialization, the command is the start gear (φ̇M = i φ̇K).
    let mut m = Mis2::default();
    m.set_choice("drive.gearCommand", "12").unwrap();
    m.initialize(0.0).unwrap();
    assert_eq!((m.ratio(), gear_in_use(&m)), (2.5, 12));
    let y = m.state();
    assert!((y[WM] - 2.5 * y[WK]).abs() < 1e-12);
}

/// `road.surface.frictionScale` (μ_s) tunable on a `surface` road, under both tyre laws: not
/// before the next step; at it the model equals one initialized with the new μ_s (μ·μ_s of the
/// tangential spring, the MF tyre's μ_s), the state untouched but u (kept under the Magic
/// Formula, clamped to the new |k_T u| ≤ μ μ_s F_R under the tangential spring); an FMU state taken
/// before restores the old μ_s; the lower grip shows in the tangential force under a drive torque.
#[test]
fn the_road_friction_scale_is_tunable_under_both_tyre_laws() {
    for law in ["tangentialSpring", "magicFormula"] {
        let make = |mu_s: f64| {
            let mut m = on_surface("flat", 0.0, 1.0, 30.0);
            m.set_parameter("road.grid.length", 40.0).unwrap();
            m.set_choice("tyre.law", law).unwrap();
            m.set_parameter("road.surface.frictionScale", mu_s).unwrap();
            m.initialize(0.0).unwrap();
            m.set_torques(900.0, 0.0);
            m
        };
        let mut m = make(1.0);
        run(&mut m, 0.3, 1e-3, |_| {});
        let (y0, ft0) = (m.state(), m.outputs().e.ft);
        let mut w = StateWriter::default();
        m.save_state(&mut w);
        m.set_parameter("road.surface.frictionScale", 0.1).unwrap();
        m.tunable_changed().unwrap();
        assert_eq!(m.d.mu_scale, 1.0, "{law}: not before the next step");
        m.do_step(0.3, 1e-9).unwrap();
        let fresh = make(0.1);
        assert_eq!(m.d.mu_scale, 0.1, "{law}");
        assert_eq!(m.d.ph, fresh.d.ph, "{law}: the tangential spring's mu*mu_s of a fresh start");
        assert_eq!(m.d.mf.as_ref().map(|t| t.mu_s), fresh.d.mf.as_ref().map(|t| t.mu_s), "{law}");
        let u1 = m.state()[U];
        if law == "magicFormula" {
            // The transient slip's deflection is kept (the tiny step moves it by ~1e-9 s of du/dt).
            assert!((u1 - y0[U]).abs() <= 1e-6 * y0[U].abs().max(1e-9), "{law}: u {} -> {u1}", y0[U]);
        } else {
            // The spring's u is clamped to the new limit |k_T u| <= mu*mu_s*F_R at once.
            let lim = m.d.ph.mu * m.outputs().e.fr / m.d.ph.kt;
            assert!(
                u1.abs() <= lim * (1.0 + 1e-12) && u1.abs() < y0[U].abs(),
                "{law}: u {} -> {u1} (limit {lim})",
                y0[U]
            );
        }
        run(&mut m, 0.1, 1e-3, |_| {});
        let (fr, ft) = (m.outputs().e.fr, m.outputs().e.ft);
        assert!(ft.abs() <= 0.1 * 1.2 * fr + 1.0, "{law}: |F_T| = {ft} N with mu_s 0.1 (F_R {fr} N, before {ft0} N)");
        assert!(ft0.abs() > 0.2 * fr, "{law}: the drive torque must need more grip than 0.1: F_T {ft0} N");
        // A saved state restores the old scale (and rebuilds the same tyre); one taken after
        // the change, the new one.
        m.load_state(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!((m.d.mu_scale, m.state()), (1.0, y0), "{law}");
        m.set_parameter("road.surface.frictionScale", 0.1).unwrap();
        m.do_step(0.3, 1e-3).unwrap();
        let mut w2 = StateWriter::default();
        m.save_state(&mut w2);
        let mut c = Mis2::default();
        c.load_state(&mut StateReader::new(&w2.buf)).unwrap();
        assert_eq!(c.d.ph, m.d.ph, "{law}");
        assert_eq!(c.d.mf.as_ref().map(|t| t.mu_s), Some(0.1).filter(|_| law == "magicFormula"), "{law}");
    }
}

/// Mis2 has no `road.zdot` input, because its contact never uses a road rate: with `road.source =
/// inputs` the received heights are stored by distance as a road fixed in space, and the radial
/// damper acts on the wheel centre's velocity along the normal at the nearest road point,
/// F_R = k_R ρ − b_R (v_S·n) (the road point does not move). What remains is the sampling of
/// the input: the exact road (here the internal grid's own polyline, read at road.previewX) fed
/// once per step gives the internal road's forces, closer as the step (the input spacing v·h)
/// shrinks. Measured on a 10 mm × 0.5 m sine at 30 km/h (input spacing 33, 17, 8.3, 4.2 mm on the
/// 1 mm grid): RMS(ΔF_R)/RMS_dyn(F_R) = 0.022 (4 ms), 0.0080 (2 ms), 0.0034 (1 ms), 0.0017 (0.5 ms).
#[test]
fn the_inputs_road_converges_to_the_internal_road_as_the_step_shrinks() {
    let internal = || {
        let mut m = on_surface("sine", 0.01, 1.0, 30.0);
        m.set_parameter("road.surface.wavelength", 0.5).unwrap();
        m.set_parameter("road.grid.length", 20.0).unwrap();
        m
    };
    let mut errs = Vec::new();
    for h in [4e-3f64, 2e-3, 1e-3, 5e-4] {
        let mut a = internal();
        a.initialize(0.0).unwrap();
        let mut b = Mis2::default();
        b.set_parameter("vehicle.speed0", 30.0 / 3.6).unwrap();
        b.initialize(0.0).unwrap();
        let n = (1.5 / h).round() as usize;
        let (mut d2, mut f, mut f2, mut cnt) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..n {
            b.set_road_z(a.road.grid.height(b.preview_x()));
            a.do_step(k as f64 * h, h).unwrap();
            b.do_step(k as f64 * h, h).unwrap();
            if a.state()[X] > 1.6 {
                let (fa, fb) = (a.outputs().e.fr, b.outputs().e.fr);
                d2 += (fa - fb) * (fa - fb);
                f += fa;
                f2 += fa * fa;
                cnt += 1.0;
            }
        }
        let dyn_rms = (f2 / cnt - (f / cnt) * (f / cnt)).sqrt();
        errs.push((d2 / cnt).sqrt() / dyn_rms);
    }
    println!("RMS(dF_R)/RMS_dyn(F_R) at h = 4, 2, 1, 0.5 ms: {errs:?}");
    for w in errs.windows(2) {
        assert!(w[1] < 0.6 * w[0], "{errs:?}");
    }
    assert!(errs[2] < 0.01, "{errs:?}");
}

/// A splice of the wheel's grid rebuilds only the spliced part, and gives the same grid, block
/// maxima and envelope table (bit for bit) as a table built over the whole spliced grid; the
/// samples before x_s (rounded up to the grid) are the old ones.
#[test]
fn a_grid_splice_equals_a_table_built_over_the_spliced_grid() {
    let (r, dx) = (0.5, 1e-3);
    let old = |x: f64| 0.01 * (1.3 * x).sin();
    let new = |x: f64| 0.03 * (2.1 * x).cos() + 0.005;
    let mut t = RoadTable::sampled(old, -1.0, 30.0, dx, r).unwrap();
    let before = t.clone();
    let xs = 7.0004;
    t.splice(new, xs, CHANGE_BLEND).unwrap();
    let ks = ((xs + 1.0) / dx).ceil() as usize;
    assert_eq!(t.grid.prof.left[..=ks], before.grid.prof.left[..=ks], "behind x_s the old samples");
    assert_ne!(t.grid.prof.left[ks + 1], before.grid.prof.left[ks + 1]);
    let whole = RoadTable::from_grid(Grid::new(-1.0, dx, t.grid.prof.left.clone()), r).unwrap();
    assert_eq!(t.grid, whole.grid, "samples and block maxima");
    assert_eq!(t.env, whole.env, "the envelope table");
    let x = xs + CHANGE_BLEND + 1.0;
    // (linear between 1 mm samples: |z''|·dx²/8 = 1.6e-8 m)
    assert!((t.grid.height(x) - new(x)).abs() < 1e-7, "the new road after the join");
    // The entries well behind x_s are the old table's.
    let e0 = before.env.as_ref().unwrap();
    let e1 = t.env.as_ref().unwrap();
    let k = ks - 600;
    assert_eq!((e1.ye[..k].to_vec(), e1.contact_x[..k].to_vec()), (e0.ye[..k].to_vec(), e0.contact_x[..k].to_vec()));
}
