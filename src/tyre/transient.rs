//! Transient slip: MF-Tyre's first-order contact-point deflection (Pacejka, *Tire and Vehicle Dynamics*,
//! 2nd ed., 2006, ch. 7 "Non-steady-state out-of-plane string-based tyre models" §7.2 and ch. 8
//! "Applications of transient tyre models", the relaxation-length model with low-speed damping; the
//! MF-Tyre implementation's `VXLOW` treatment), with the steady-state Magic Formula of [`super::mf`]
//! fed by the relaxed slips.
//!
//! # Slip (ISO-W axes, contact point C)
//!
//! ```text
//! V_sx = V_x − Ω R_e          (longitudinal slip velocity; R_e = effective_rolling_radius(F_z))
//! V_sy = V_y                  (lateral slip velocity)
//! κ    = −V_sx / |V_x|,  tan α = V_sy / |V_x|     (the steady-state slips: never computed here)
//! ```
//!
//! # The deflection states (Pacejka 2006 §7.2, eqs. 7.9–7.10 in the form of §8.6)
//!
//! Two states, the longitudinal and lateral deflection of the contact point, u and v [m]:
//!
//! ```text
//! σ_κ du/dt + |V_x| u = −σ_κ V_sx          κ'     = u / σ_κ
//! σ_α dv/dt + |V_x| v =  σ_α V_sy          tan α' = v / σ_α
//! ```
//!
//! with the relaxation lengths (σ_κ, σ_α) = `TyreParams::relaxation_lengths(F_z)`. In the steady state
//! u/σ_κ = −V_sx/|V_x| and v/σ_α = V_sy/|V_x|: the relaxed slips are the steady slips (with |V_x|, so a
//! wheel rolling backwards gets the force opposing its sliding, Pacejka 2006 §2.2), but nothing divides by
//! V_x: at V_x = 0 the equations become du/dt = −V_sx, dv/dt = V_sy, i.e. the contact point sticks to the
//! road and the deflection is a spring (this is what holds a braked vehicle on a slope).
//!
//! Three additions, each for a behaviour the plain equations get wrong:
//!
//! 1. **Slip-dependent relaxation length beyond the peak** (Pacejka 2006 §7.2, the semi-non-linear
//!    model: σ falls with the slope of the force characteristic, σ = σ_0 · C_F(κ')/C_F0, so that the
//!    deflection stays the *elastic* one, F/C, bounded by μF_z/C). The equations above are used with
//!    σ_eff = r σ in front of du/dt (dv/dt): du/dt = (−V_sx − |V_x| u/σ_κ) / r_x, where
//!    r_x = clamp(s_x / [`RATIO_KNEE`], [`R_MIN`], 1), s_x = ∂F_x0/∂κ (κ') / ∂F_x0/∂κ (0) the slope of the
//!    pure-slip curve relative to its slope at zero slip (the same for F_y0 over α'). The steady state is
//!    unchanged (it does not depend on σ); while the slope is at least half the initial one (the rising
//!    part of the curve) r = 1 and the equation is exactly the one above; towards and past the peak the
//!    deflection follows the sliding almost at once.
//!    Without it a wheel locked down to standstill keeps u = −σ_κ (κ' = −1), a "deflection" of about a
//!    metre that would push the stopped vehicle back with the sliding force.
//! 2. **Bounded slip** |κ'| ≤ [`KAPPA_MAX`], |tan α'| ≤ [`TAN_ALPHA_MAX`]: a wheel spinning or locked at
//!    standstill (|V_x| = 0, V_sx ≠ 0) would otherwise wind u up without limit. At the bound the driving
//!    term is dropped while it points outwards (du/dt = −|V_x| u/(r σ_κ)); a locked wheel at speed
//!    (κ = −1) and a spinning wheel up to κ = 1.5 are inside it.
//! 3. **Low-speed damping** (Pacejka 2006 §8.6, MF-Tyre's `VXLOW`): below |V_x| = VXLOW the contact
//!    spring C_x = K_x/σ_κ with the mass it carries would oscillate undamped at standstill. A damping
//!    force −k_Vlow V_sx is added through the slip, so it saturates with the Magic Formula:
//!
//!    ```text
//!    κ'_c = κ' − w(V_x) k_x V_sx / K_x,      α'_c = α' − w(V_x) k_y V_sy / K_y
//!    w(V_x) = ½ (1 + cos(π |V_x| / VXLOW)) for |V_x| < VXLOW, else 0
//!    k_x = 2 ζ √(C_x F_z/g),  C_x = |K_x| / σ_κ;   k_y = 2 ζ √(C_y F_z/g),  C_y = |K_y| / σ_α
//!    ```
//!
//!    K_x, K_y the slip stiffnesses at F_z (slopes of the pure-slip curves at zero slip, signed as the
//!    file has them: with PKY1 < 0 the force change K_y Δα = −k_y V_sy still opposes the sliding). MF-Tyre
//!    gives k_Vlow0 in N·s/m; here it is a damping ratio ζ of the quarter vehicle F_z/g on the contact
//!    spring (ζ = 1: critical, no overshoot of the force when a braked vehicle comes to rest), so that one
//!    value suits a car and a truck tyre. Above VXLOW the term is zero: the steady state is the Magic
//!    Formula's.
//!
//! The rolling moments fade out at low speed: M_y (rolling resistance, −sgn(V_x) in the formula, which
//! would flip at every zero crossing) and M_z (pneumatic trail and residual torque, a rolling phenomenon;
//! this model has no turn-slip or torsional state at standstill) are multiplied by 1 − w(V_x)
//! = ½ (1 − cos(π |V_x| / VXLOW)) below VXLOW; F_x, F_y and M_x are not faded (they hold a stopped vehicle).
//! A file with VXLOW ≤ 0 counts as MF-Tyre's default VXLOW = 1 m/s.
//!
//! The relaxation lengths are taken at max(F_z, [`FZ_SIGMA_FLOOR`] · FNOMIN) and never below
//! [`SIGMA_MIN`]: they vanish with the load, and a zero length would divide; an unloaded tyre carries no
//! force (the formula gives zero at F_z = 0), so the floor only keeps its states bounded and smooth.
//!
//! The states are integrated by the caller's solver: [`derivatives`] is a pure function of the state and
//! of the inputs held over a step ([`Contact`]).

// `!(a > b)` is deliberate: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::mf::{pure_fx, pure_fy, steady_state, SlipInput, TyreForces, TyreParams};

/// Standard gravity [m/s²] (the quarter-vehicle mass F_z/g of the low-speed damping).
pub const G: f64 = 9.80665;
/// Bound of the relaxed longitudinal slip |κ'| [1].
pub const KAPPA_MAX: f64 = 1.5;
/// Bound of the relaxed slip angle's tangent |tan α'| [1] (≈ 79°).
pub const TAN_ALPHA_MAX: f64 = 5.0;
/// Smallest relaxation length used [m].
pub const SIGMA_MIN: f64 = 0.01;
/// The relaxation lengths are evaluated at no less than this share of FNOMIN.
pub const FZ_SIGMA_FLOOR: f64 = 0.05;
/// Smallest ratio r = σ_eff/σ past the peak of the force characteristic [1].
pub const R_MIN: f64 = 0.02;
/// Relative slope of the force characteristic above which the relaxation length is the full σ [1].
pub const RATIO_KNEE: f64 = 0.5;
/// The step of the central difference of the pure-slip slopes (κ [1], α [rad]).
const SLOPE_STEP: f64 = 1e-4;
/// MF-Tyre's default VXLOW [m/s], used when the file's is ≤ 0.
pub const VXLOW_DEFAULT: f64 = 1.0;

/// What the wheel does, as the caller gives it (held over a step), already in the tyre file's side
/// convention (a model mirroring a tyre mounts it by negating V_y and γ, and then F_y, M_x, M_z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelInput {
    /// Wheel-centre velocity along the wheel heading, in the road plane [m/s].
    pub vx: f64,
    /// Wheel-centre velocity across the wheel heading (ISO-W y, to the left) [m/s].
    pub vy: f64,
    /// Spin Ω [rad/s] (positive rolling forward).
    pub omega: f64,
    /// Camber (inclination) γ [rad].
    pub gamma: f64,
    /// Vertical load F_z [N] (negative counts as 0).
    pub fz: f64,
    /// Friction multipliers on LMUX, LMUY (friction law × road μ_s).
    pub lambda_mu_x: f64,
    pub lambda_mu_y: f64,
    /// Damping ratio ζ of the low-speed damping [1] (module documentation, item 3).
    pub damping_ratio: f64,
}

/// Everything that depends only on the inputs held over a step (computed once per step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    pub input: WheelInput,
    /// F_z ≥ 0 [N].
    pub fz: f64,
    /// Effective rolling radius R_e [m].
    pub re: f64,
    /// |V_x| [m/s].
    pub vx_abs: f64,
    /// Slip velocities V_sx = V_x − Ω R_e, V_sy = V_y [m/s].
    pub vsx: f64,
    pub vsy: f64,
    /// Relaxation lengths used [m].
    pub sigma_kappa: f64,
    pub sigma_alpha: f64,
    /// Slopes of the pure-slip curves at zero slip, K_x [N], K_y [N/rad] (signed).
    pub kx0: f64,
    pub ky0: f64,
    /// Low-speed damping coefficients w(V_x) k_x, w(V_x) k_y [N·s/m].
    pub damp_x: f64,
    pub damp_y: f64,
    /// Weight of the rolling moments 1 − w(V_x) [1].
    pub moment_weight: f64,
}

/// The low-speed weight w(V_x) = ½ (1 + cos(π |V_x| / VXLOW)) below VXLOW, else 0.
pub fn low_speed_weight(vx_abs: f64, vxlow: f64) -> f64 {
    let vl = if vxlow > 0.0 { vxlow } else { VXLOW_DEFAULT };
    if vx_abs < vl {
        0.5 * (1.0 + (std::f64::consts::PI * vx_abs / vl).cos())
    } else {
        0.0
    }
}

/// F_z = C_z ρ + K_z ρ̇ for ρ > 0 (C_z = VERTICAL_STIFFNESS · LCZ, K_z = VERTICAL_DAMPING), never negative;
/// 0 when the tyre leaves the road (ρ ≤ 0).
pub fn vertical_load(p: &TyreParams, rho: f64, rho_dot: f64) -> f64 {
    if !(rho > 0.0) {
        return 0.0;
    }
    (p.vertical_stiffness * p.lcz * rho + p.vertical_damping * rho_dot).max(0.0)
}

fn slip_input(c: &WheelInput, fz: f64, kappa: f64, alpha: f64) -> SlipInput {
    SlipInput {
        fz,
        kappa,
        alpha,
        gamma: c.gamma,
        vx: c.vx,
        lambda_mu_x: c.lambda_mu_x,
        lambda_mu_y: c.lambda_mu_y,
    }
}

fn slope_x(p: &TyreParams, w: &WheelInput, fz: f64, kappa: f64) -> f64 {
    let d = SLOPE_STEP;
    (pure_fx(p, &slip_input(w, fz, kappa + d, 0.0)) - pure_fx(p, &slip_input(w, fz, kappa - d, 0.0))) / (2.0 * d)
}

fn slope_y(p: &TyreParams, w: &WheelInput, fz: f64, alpha: f64) -> f64 {
    let d = SLOPE_STEP;
    (pure_fy(p, &slip_input(w, fz, 0.0, alpha + d)) - pure_fy(p, &slip_input(w, fz, 0.0, alpha - d))) / (2.0 * d)
}

/// a / b, 0 when b = 0.
fn div0(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        0.0
    } else {
        a / b
    }
}

impl Contact {
    /// The held quantities of one step (module documentation): F_z, R_e, the slip velocities, the
    /// relaxation lengths, the zero-slip stiffnesses and the low-speed damping.
    pub fn new(p: &TyreParams, w: &WheelInput) -> Contact {
        let fz = if w.fz > 0.0 { w.fz } else { 0.0 };
        let re = p.effective_rolling_radius(fz);
        let vx_abs = w.vx.abs();
        let vsx = w.vx - w.omega * re;
        let vsy = w.vy;
        let (sk, sa) = p.relaxation_lengths(fz.max(FZ_SIGMA_FLOOR * p.fnomin));
        let (sigma_kappa, sigma_alpha) = (sk.max(SIGMA_MIN), sa.max(SIGMA_MIN));
        let kx0 = slope_x(p, w, fz, 0.0);
        let ky0 = slope_y(p, w, fz, 0.0);
        let wl = low_speed_weight(vx_abs, p.vxlow);
        let zeta = w.damping_ratio.max(0.0);
        let m = fz / G;
        let damp_x = wl * 2.0 * zeta * (kx0.abs() / sigma_kappa * m).sqrt();
        let damp_y = wl * 2.0 * zeta * (ky0.abs() / sigma_alpha * m).sqrt();
        Contact {
            input: *w,
            fz,
            re,
            vx_abs,
            vsx,
            vsy,
            sigma_kappa,
            sigma_alpha,
            kx0,
            ky0,
            damp_x,
            damp_y,
            moment_weight: 1.0 - wl,
        }
    }

    /// The relaxed slips κ' = u/σ_κ, α' = atan(v/σ_α) (without the low-speed damping).
    pub fn relaxed(&self, s: &[f64; 2]) -> (f64, f64) {
        (s[0] / self.sigma_kappa, (s[1] / self.sigma_alpha).atan())
    }

    /// The slips the Magic Formula gets: the relaxed ones with the low-speed damping, κ'_c and α'_c.
    pub fn slips(&self, s: &[f64; 2]) -> (f64, f64) {
        let (k, a) = self.relaxed(s);
        (k - div0(self.damp_x * self.vsx, self.kx0), a - div0(self.damp_y * self.vsy, self.ky0))
    }

    /// The ratios r_x, r_y = σ_eff/σ at the state (item 1 of the module documentation).
    pub fn ratios(&self, p: &TyreParams, s: &[f64; 2]) -> (f64, f64) {
        let (k, a) = self.relaxed(s);
        let r = |slope: f64, k0: f64| if k0 == 0.0 { 1.0 } else { (slope / k0 / RATIO_KNEE).clamp(R_MIN, 1.0) };
        let rx = r(slope_x(p, &self.input, self.fz, k), self.kx0);
        let ry = r(slope_y(p, &self.input, self.fz, a), self.ky0);
        (rx, ry)
    }
}

/// The state derivative [du/dt, dv/dt] [m/s] at state s = [u, v] (module documentation):
///
/// ```text
/// du/dt = (−V_sx − |V_x| u/σ_κ) / r_x,    dv/dt = (V_sy − |V_x| v/σ_α) / r_y,
/// ```
///
/// the driving term dropped while it pushes |κ'| beyond [`KAPPA_MAX`] (|tan α'| beyond [`TAN_ALPHA_MAX`]).
pub fn derivatives(p: &TyreParams, c: &Contact, s: &[f64; 2]) -> [f64; 2] {
    let (rx, ry) = c.ratios(p, s);
    let mut drive_x = -c.vsx;
    if s[0].abs() >= KAPPA_MAX * c.sigma_kappa && drive_x * s[0] > 0.0 {
        drive_x = 0.0;
    }
    let mut drive_y = c.vsy;
    if s[1].abs() >= TAN_ALPHA_MAX * c.sigma_alpha && drive_y * s[1] > 0.0 {
        drive_y = 0.0;
    }
    [
        (drive_x - c.vx_abs * s[0] / c.sigma_kappa) / rx,
        (drive_y - c.vx_abs * s[1] / c.sigma_alpha) / ry,
    ]
}

/// The state after a step, limited to the bounds of the slips (an RK4 stage may overshoot them by a hair).
pub fn limit_state(c: &Contact, s: &mut [f64; 2]) {
    let (lx, ly) = (KAPPA_MAX * c.sigma_kappa, TAN_ALPHA_MAX * c.sigma_alpha);
    s[0] = s[0].clamp(-lx, lx);
    s[1] = s[1].clamp(-ly, ly);
}

/// The steady state u = −σ_κ V_sx/|V_x|, v = σ_α V_sy/|V_x| (for |V_x| > 0; zero deflection otherwise),
/// within the bounds: the state that starts a rolling tyre without a transient.
pub fn steady_deflection(c: &Contact) -> [f64; 2] {
    if !(c.vx_abs > 0.0) {
        return [0.0, 0.0];
    }
    let mut s = [-c.sigma_kappa * c.vsx / c.vx_abs, c.sigma_alpha * c.vsy / c.vx_abs];
    limit_state(c, &mut s);
    s
}

/// Forces and moments at state s: the Magic Formula ([`steady_state`]) at F_z with the slips of
/// [`Contact::slips`] (α'_c entering as an angle), M_y and M_z weighted by 1 − w(V_x).
pub fn forces(p: &TyreParams, c: &Contact, s: &[f64; 2]) -> (TyreForces, f64, f64) {
    let (kappa, alpha) = c.slips(s);
    let mut f = steady_state(p, &slip_input(&c.input, c.fz, kappa, alpha));
    f.my *= c.moment_weight;
    f.mz *= c.moment_weight;
    (f, kappa, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::rk4_step;

    fn wheel(vx: f64, omega: f64, vy: f64, fz: f64) -> WheelInput {
        WheelInput { vx, vy, omega, gamma: 0.0, fz, lambda_mu_x: 1.0, lambda_mu_y: 1.0, damping_ratio: 1.0 }
    }

    /// Drives V_x and Ω so that V_sx is constant (a constant κ = 0.01): F_x rises with the time constant
    /// σ_κ/V_x — after one time constant u/u_∞ = 1 − e^{−1} ≈ 63 % (r = 1 in the linear range).
    #[test]
    fn constant_slip_relaxes_with_the_relaxation_length() {
        let p = TyreParams::builtin_truck();
        let fz = 35_000.0;
        let vx = 20.0;
        let re = p.effective_rolling_radius(fz);
        let kappa = 0.01;
        let omega = vx * (1.0 + kappa) / re; // V_sx = −κ V_x
        let c = Contact::new(&p, &wheel(vx, omega, 0.0, fz));
        assert!((c.vsx + kappa * vx).abs() < 1e-12);
        let tau = c.sigma_kappa / vx;
        let mut s = [0.0, 0.0];
        let n = 2000;
        let h = tau / n as f64;
        for k in 0..n {
            rk4_step(&mut s, k as f64 * h, h, &mut |_t, y, dy| *dy = derivatives(&p, &c, y));
        }
        let u_inf = steady_deflection(&c)[0];
        let frac = s[0] / u_inf;
        assert!((frac - (1.0 - (-1.0f64).exp())).abs() < 1e-6, "after one time constant u/u_inf = {frac}");
        // And it settles on the steady-state force.
        for k in 0..(20 * n) {
            rk4_step(&mut s, k as f64 * h, h, &mut |_t, y, dy| *dy = derivatives(&p, &c, y));
        }
        let (f, kap, _) = forces(&p, &c, &s);
        let ss = steady_state(&p, &SlipInput { kappa, ..SlipInput::new(fz, vx) });
        assert!((kap - kappa).abs() < 1e-8, "{kap}");
        assert!((f.fx - ss.fx).abs() < 1e-6 * ss.fx.abs(), "{} vs {}", f.fx, ss.fx);
    }

    /// The lateral state relaxes the same way towards tan α = V_y/|V_x|.
    #[test]
    fn lateral_state_settles_on_the_slip_angle() {
        let p = TyreParams::builtin_truck();
        let re = p.effective_rolling_radius(30_000.0);
        let c = Contact::new(&p, &wheel(15.0, 15.0 / re, 0.6, 30_000.0));
        let mut s = [0.0, 0.0];
        let h = 1e-4;
        for k in 0..20_000 {
            rk4_step(&mut s, k as f64 * h, h, &mut |_t, y, dy| *dy = derivatives(&p, &c, y));
        }
        let (_, a) = c.relaxed(&s);
        assert!((a - (0.6f64 / 15.0).atan()).abs() < 1e-9, "{a}");
        let (f, _, _) = forces(&p, &c, &s);
        assert!(f.fy < 0.0, "PKY1 < 0: V_y > 0 gives F_y < 0 (opposing), got {}", f.fy);
    }

    #[test]
    fn standstill_has_finite_derivatives_and_bounded_slips() {
        let p = TyreParams::builtin_truck();
        // Spinning at standstill: u winds up to the bound and stops there.
        let c = Contact::new(&p, &wheel(0.0, 10.0, 0.0, 35_000.0));
        let mut s = [0.0, 0.0];
        for k in 0..50_000 {
            rk4_step(&mut s, k as f64 * 1e-4, 1e-4, &mut |_t, y, dy| *dy = derivatives(&p, &c, y));
            limit_state(&c, &mut s);
            assert!(s[0].is_finite());
        }
        let (k, _) = c.relaxed(&s);
        assert!((k - KAPPA_MAX).abs() < 1e-12, "{k}");
        // Unloaded: no force, finite everything.
        let c0 = Contact::new(&p, &wheel(0.0, 0.0, 0.0, 0.0));
        let d = derivatives(&p, &c0, &[0.1, -0.1]);
        assert!(d.iter().all(|x| x.is_finite()));
        let (f, _, _) = forces(&p, &c0, &[0.1, -0.1]);
        assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
    }

    #[test]
    fn low_speed_weight_is_smooth_and_vanishes_at_vxlow() {
        assert_eq!(low_speed_weight(0.0, 1.0), 1.0);
        assert_eq!(low_speed_weight(1.0, 1.0), 0.0);
        assert!((low_speed_weight(0.5, 1.0) - 0.5).abs() < 1e-15);
        assert_eq!(low_speed_weight(3.0, 2.0), 0.0);
        assert_eq!(low_speed_weight(0.0, 0.0), 1.0); // VXLOW <= 0: the default 1 m/s
        assert_eq!(low_speed_weight(1.5, -1.0), 0.0);
    }

    #[test]
    fn vertical_load_is_unilateral() {
        let p = TyreParams::builtin_truck();
        assert_eq!(vertical_load(&p, -0.01, 0.0), 0.0);
        assert_eq!(vertical_load(&p, 0.0, 1.0), 0.0);
        assert_eq!(vertical_load(&p, 0.001, -10.0), 0.0);
        let f = vertical_load(&p, 0.02, 0.1);
        assert!((f - (p.vertical_stiffness * p.lcz * 0.02 + p.vertical_damping * 0.1)).abs() < 1e-9);
    }
}
