//! Transient slip at and near standstill with a quarter wheel: a mass m = F_z/g on the wheel, wheel
//! inertia J, the tyre of `wheelroad::tyre::transient` (built-in truck tyre), all integrated by RK4 here
//! (the caller's solver, as a vehicle model would):
//!
//! ```text
//! m dV/dt = F_x + F_ext,     J dΩ/dt = T_drive − T_brake − R_e F_x,     du/dt, dv/dt = transient::derivatives
//! ```
//!
//! Braking to a standstill, standing on a slope with the wheel blocked, starting from rest.

use wheelroad::solver::rk4_step;
use wheelroad::tyre::mf::{peak_mu, TyreParams};
use wheelroad::tyre::transient::{self, Contact, Shape, WheelInput, G};

const FZ: f64 = 35_000.0;
const J: f64 = 20.0;
const H: f64 = 1e-4;

fn wheel(v: f64, omega: f64) -> WheelInput {
    WheelInput {
        vx: v,
        vy: 0.0,
        omega,
        gamma: 0.0,
        fz: FZ,
        lambda_mu_x: 1.0,
        lambda_mu_y: 1.0,
        damping_ratio: transient::DEFAULT_DAMPING_RATIO,
    }
}

/// The contact of the quarter wheel; the shape of the curves (constant load) computed once.
fn contact(p: &TyreParams, v: f64, omega: f64) -> Contact {
    thread_local! {
        static SHAPE: std::cell::RefCell<Option<Shape>> = const { std::cell::RefCell::new(None) };
    }
    let w = wheel(v, omega);
    let shape = SHAPE.with(|s| *s.borrow_mut().get_or_insert_with(|| Shape::new(p, &w)));
    Contact::with_shape(p, &w, shape)
}

/// State [x, V, Ω, u, v]; `torque(t, Ω)` the net drive minus brake torque on the wheel, `f_ext` a force
/// on the mass; `blocked`: Ω held at 0. Returns (t, x, V, Ω, F_x) per step.
fn run(
    p: &TyreParams,
    y0: [f64; 5],
    t_end: f64,
    blocked: bool,
    f_ext: f64,
    torque: impl Fn(f64, f64) -> f64,
) -> Vec<[f64; 5]> {
    let m = FZ / G;
    let mut y = y0;
    let n = (t_end / H).round() as usize;
    let mut out = Vec::with_capacity(n);
    let rhs = |t: f64, y: &[f64; 5], dy: &mut [f64; 5]| {
        let omega = if blocked { 0.0 } else { y[2] };
        let c = contact(p, y[1], omega);
        let (f, _, _) = transient::forces(p, &c, &[y[3], y[4]]);
        let d = transient::derivatives(p, &c, &[y[3], y[4]]);
        dy[0] = y[1];
        dy[1] = (f.fx + f_ext) / m;
        dy[2] = if blocked { 0.0 } else { (torque(t, omega) - c.re * f.fx) / J };
        dy[3] = d[0];
        dy[4] = d[1];
    };
    for k in 0..n {
        let t = k as f64 * H;
        rk4_step(&mut y, t, H, &mut |t, y, dy| rhs(t, y, dy));
        let omega = if blocked { 0.0 } else { y[2] };
        let c = contact(p, y[1], omega);
        let mut s = [y[3], y[4]];
        transient::limit_state(p, &c, &mut s);
        (y[3], y[4]) = (s[0], s[1]);
        let (f, _, _) = transient::forces(p, &c, &s);
        out.push([t + H, y[0], y[1], omega, f.fx]);
    }
    out
}

fn mu_peak(p: &TyreParams) -> f64 {
    peak_mu(p, FZ).0
}

/// Brake torque larger than the grip (1.5 μ F_z R_e, ramped in over 0.2 s) from 20 m/s: the wheel locks,
/// the vehicle stops; no NaN, |F_x| ≤ μ F_z (1 + 1 %) at every step, and it stays stopped. When the
/// sliding stops the tyre gives back its elastic deflection: the vehicle rocks back by at most 1.1 u_e,
/// u_e = σ_κ κ_e with F_x0(κ_e) = F_x0(−1) the deflection carrying the sliding force (between F_slide/C_x
/// and 1.7 F_slide/C_x, under half the peak's σ_κ κ_peak that the projection used before, which let it
/// rock back 0.107 m), F_x overshoots zero by less than 5 % of F_z and changes sign at most
/// twice (no chatter), and the position settles. The brake torque is T_b tanh(Ω/ω_ε) (a smooth Coulomb
/// brake, ω_ε = 0.2 rad/s: explicit RK4 at 0.1 ms needs T_b h/(ω_ε J) < 2.7).
#[test]
fn braked_to_standstill_stops_without_chatter_and_stays_stopped() {
    let p = TyreParams::builtin_truck();
    let re = p.effective_rolling_radius(FZ);
    let mu = mu_peak(&p);
    let tb = 1.5 * mu * FZ * re;
    let v0 = 20.0;
    let hist =
        run(&p, [0.0, v0, v0 / re, 0.0, 0.0], 10.0, false, 0.0, |t, om| -tb * (t / 0.2).min(1.0) * (om / 0.2).tanh());
    let mut max_ratio: f64 = 0.0;
    let mut max_pos_fx: f64 = 0.0;
    let mut x_max: f64 = 0.0;
    let mut t_stop = None;
    for r in &hist {
        assert!(r.iter().all(|x| x.is_finite()), "non-finite at t = {}", r[0]);
        max_ratio = max_ratio.max(r[4].abs() / (mu * FZ));
        max_pos_fx = max_pos_fx.max(r[4]);
        x_max = x_max.max(r[1]);
        if t_stop.is_none() && r[2] < 1e-3 {
            t_stop = Some(r[0]);
        }
    }
    let t_stop = t_stop.expect("the vehicle stops");
    let last = hist.last().unwrap();
    let at9 = hist[(9.0 / H) as usize - 1];
    // The elastic deflection carrying the sliding force at standstill (the tyre layer's projection of a
    // locked state at rest: F_x0(κ_e) = F_x0(−1)); the projection onto the peak left σ_κ κ_peak.
    let c = contact(&p, -1e-6, 0.0);
    let peak_deflection = c.sigma_kappa * c.shape.kappa_peak.1.abs();
    let mut s = [-c.sigma_kappa, 0.0];
    transient::limit_state(&p, &c, &mut s);
    let stored = s[0].abs();
    let cx = c.kx0.abs() / c.sigma_kappa;
    let f_slide = transient::forces(&p, &contact(&p, 1.0, 0.0), &[-c.sigma_kappa, 0.0]).0.fx.abs();
    assert!(stored > f_slide / cx && stored < 1.7 * f_slide / cx && stored < 0.5 * peak_deflection);
    let k0 = (t_stop / H) as usize;
    let flips = hist[k0..].windows(2).filter(|w| w[0][4].abs() > 1.0 && w[0][4].signum() != w[1][4].signum()).count();
    println!(
        "stop at {t_stop:.3} s after {x_max:.3} m; max |Fx|/(mu Fz) = {max_ratio:.4}; max Fx = {max_pos_fx:.1} N; \
         rocks back {:.4} m (elastic deflection u_e = {stored:.4} m, F_slide/C_x = {:.4} m, \
         sigma kappa_peak = {peak_deflection:.4} m); Fx sign changes after the stop: {flips}; \
         x(10 s) - x(9 s) = {:.2e} m; final V = {:.2e} m/s, Fx = {:.2e} N",
        x_max - last[1],
        f_slide / cx,
        last[1] - at9[1],
        last[2],
        last[4]
    );
    assert!(max_ratio <= 1.01, "|F_x| exceeded the grip: {max_ratio}");
    assert!(max_pos_fx <= 0.05 * FZ, "F_x overshoots: {max_pos_fx} N");
    assert!(flips <= 2, "F_x flips sign {flips} times after the stop");
    assert!(x_max - last[1] < 1.1 * stored, "rocks back {} m, elastic deflection {stored} m", x_max - last[1]);
    // Stopping distance of the locked wheel ≈ v0²/(2 a) with a between the sliding and peak grip.
    assert!(x_max > v0 * v0 / (2.0 * mu * G) && x_max < 2.0 * v0 * v0 / (2.0 * mu * G), "{x_max}");
    assert!((last[1] - at9[1]).abs() < 1e-3, "it creeps after the stop: {} m", last[1] - at9[1]);
    assert!(last[2].abs() < 1e-3 && last[4].abs() < 0.01 * FZ, "at rest: V = {}, F_x = {}", last[2], last[4]);
}

/// Standing on a slope: a constant force 0.3 F_z on the mass (≈ 17°), the wheel blocked. The contact spring
/// takes the load; the creep is bounded (the position settles) and F_x = −F_ext.
#[test]
fn standing_on_a_slope_holds_with_bounded_creep() {
    let p = TyreParams::builtin_truck();
    let f_ext = 0.3 * FZ;
    let hist = run(&p, [0.0; 5], 10.0, true, f_ext, |_, _| 0.0);
    let at = |t: f64| hist[(t / H) as usize - 1];
    let (a2, a10) = (at(5.0), at(10.0));
    let c = contact(&p, 0.0, 0.0);
    let cx = c.kx0 / c.sigma_kappa;
    println!(
        "slope: x(5 s) = {:.4e} m, x(10 s) = {:.4e} m (F/C_x = {:.4e} m), F_x = {:.1} N, max x = {:.4e}",
        a2[1],
        a10[1],
        f_ext / cx,
        a10[4],
        hist.iter().map(|r| r[1]).fold(0.0, f64::max)
    );
    assert!(hist.iter().all(|r| r.iter().all(|x| x.is_finite())));
    assert!((a10[1] - a2[1]).abs() < 1e-6, "creep between 5 s and 10 s: {} m", a10[1] - a2[1]);
    assert!((a10[4] + f_ext).abs() < 1e-3 * f_ext, "F_x = {} holds F_ext = {f_ext}", a10[4]);
    // The displacement is the contact spring's, F/C_x (a few cm at most; no slide).
    assert!(a10[1] > 0.0 && a10[1] < 3.0 * f_ext / cx, "{}", a10[1]);
}

/// Starting from rest with a drive torque ramped to 0.5 μ F_z R_e over 1 s: the speed rises
/// monotonically, F_x ≥ 0 and within the grip, no NaN; after 5 s the vehicle moves at about the
/// expected speed (∫ F_x/m dt with the drive force T/R_e minus the wheel's inertia share).
#[test]
fn starting_from_rest_accelerates_smoothly() {
    let p = TyreParams::builtin_truck();
    let re = p.effective_rolling_radius(FZ);
    let mu = mu_peak(&p);
    let td = 0.5 * mu * FZ * re;
    let hist = run(&p, [0.0; 5], 5.0, false, 0.0, |t, _| td * t.min(1.0));
    let mut prev_v = 0.0;
    for r in &hist {
        assert!(r.iter().all(|x| x.is_finite()), "non-finite at t = {}", r[0]);
        assert!(r[2] >= prev_v - 1e-9, "speed fell at t = {}: {} < {prev_v}", r[0], r[2]);
        assert!(r[4] >= -1e-6 * FZ && r[4] <= 1.01 * mu * FZ, "F_x = {} at t = {}", r[4], r[0]);
        prev_v = r[2];
    }
    let m = FZ / G;
    let last = hist.last().unwrap();
    // Impulse of the drive force T/R_e over 5 s, shared by m and J/R_e² (no slip loss, no rolling
    // resistance in F_x): V ≈ ∫T dt / (R_e (m + J/R_e²)).
    let impulse = td * (0.5 + 4.0);
    let v_expect = impulse / (re * (m + J / (re * re)));
    println!("start: V(5 s) = {:.4} m/s (rigid estimate {v_expect:.4}), F_x = {:.1} N", last[2], last[4]);
    assert!((last[2] - v_expect).abs() < 0.02 * v_expect, "{} vs {v_expect}", last[2]);
}
