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
//! 1. **The deflection is elastic: at most the one of the peak force** (the contact point sticks once the
//!    sliding stops; Pacejka 2006 §7.2 on the physical meaning of u as the contact-point deflection). Beyond
//!    the peak of the force characteristic the state keeps the *slip* (u/σ_κ = −V_sx/|V_x| while sliding,
//!    the steady state), not a deflection. When the slip velocity turns so that it unwinds the state
//!    (−V_sx u < 0), the sliding has stopped and the state is projected onto the deflection of the peak,
//!    |u| ≤ σ_κ κ_peak (|v| ≤ σ_α tan α_peak), κ_peak, α_peak the slips of the peaks of the pure-slip curves
//!    at the load ([`Shape`]). Without it a wheel locked down to standstill keeps u = −σ_κ (κ' = −1), a
//!    "deflection" of most of a metre that would push the stopped vehicle back with the sliding force.
//!    [`limit_state`] applies it after every step of the caller's integrator (as a friction limit is
//!    applied to a spring state).
//!
//!    At low speed the peak's deflection is still a slip memory, not an elastic one: a wheel locked to
//!    standstill stops with F_x = F_x0(−1) (the sliding force), and projecting it onto κ_peak (a
//!    deflection σ_κ κ_peak (κ_peak = −0.19 for the truck tyre at 53 kN), with the peak force, *higher* than
//!    the sliding one) made the braked vehicle rock back 0.19 m at up to 0.17 m/s, held only by the
//!    low-speed damper. At standstill the contact point sticks and u is the contact-point deflection
//!    of the spring C_x = K_x/σ_κ (Pacejka 2006 §7.2: at V_x = 0 the relaxation equation is du/dt =
//!    −V_sx, a spring; MF-Tyre's low-speed model is this spring with the damping of item 3). So below
//!    VXLOW the projection goes to the elastic deflection that carries the force the sliding contact
//!    had, on the sticking branch of the pure-slip curve, blended with the weight of item 3:
//!
//!    ```text
//!    κ'_new = (1 − w(V_x)) κ_peak + w(V_x) κ_e,   F_x0(κ_e) = F_x0(κ'),  0 < |κ_e| ≤ |κ_peak|
//!    tan α'_new likewise with F_y0
//!    ```
//!
//!    The force is continuous through the projection at standstill, and the deflection released when
//!    the vehicle comes to rest is u_e = σ_κ κ_e ≈ F_x/C_x (above it by the curvature of the formula
//!    below its peak: 68 mm instead of 52 mm for the truck tyre's sliding force of 26.6 kN at 53 kN, the
//!    file's C_x = K_x/σ_κ ≈ 0.51 MN/m there). Above VXLOW (w = 0) it is the peak's, as before.
//! 2. **Bounded slip** |κ'| ≤ [`KAPPA_MAX`], |tan α'| ≤ [`TAN_ALPHA_MAX`]: a wheel spinning or locked at
//!    standstill (|V_x| = 0, V_sx ≠ 0) would otherwise wind u up without limit. At the bound the driving
//!    term is dropped while it points outwards (du/dt = −|V_x| u/σ_κ); a locked wheel at speed
//!    (κ = −1) and a spinning wheel up to κ = 1.5 are inside it.
//! 3. **Low-speed damping** (Pacejka 2006 §8.6, MF-Tyre's `VXLOW`): below |V_x| = VXLOW the contact
//!    spring C_x = K_x/σ_κ with the mass it carries would oscillate undamped at standstill. MF-Tyre adds
//!    a damping force −k_Vlow V_sx (through the slip, κ'_c = κ' − k_Vlow V_sx / K_x); here it is added to
//!    the force of the *sticking* contact (|κ'| within the peak slips) and the sum is limited to the peak
//!    force, which is what the slip form does in the linear range, but keeps damping where the curve is
//!    flat near its peak (there the slip form loses it, and a vehicle braked to rest rebounds off the
//!    stored deflection); a sliding contact (beyond the peak) gets no damping force, its force is the
//!    formula's sliding force:
//!
//!    ```text
//!    F_x = clamp(F_x,MF(κ', α') − w(V_x) k_x V_sx, F_x0(κ_peak−), F_x0(κ_peak+))   while κ_peak− ≤ κ' ≤ κ_peak+
//!    F_y = clamp(F_y,MF(κ', α') − w(V_x) k_y V_sy, F_y0(α_peak−), F_y0(α_peak+))   (likewise for tan α')
//!    w(V_x) = ½ (1 + cos(π |V_x| / VXLOW)) for |V_x| < VXLOW, else 0
//!    k_x = 2 ζ √(C_x F_z/g),  C_x = |K_x| / σ_κ;   k_y = 2 ζ √(C_y F_z/g),  C_y = |K_y| / σ_α
//!    ```
//!
//!    K_x, K_y the slip stiffnesses at F_z (slopes of the pure-slip curves at zero slip). The damping
//!    force opposes the slip velocity whatever the sign convention of the file. MF-Tyre gives k_Vlow0 in
//!    N·s/m; here it is a damping ratio ζ of the quarter vehicle F_z/g on the contact spring (ζ = 1:
//!    critical for the linear spring; default [`DEFAULT_DAMPING_RATIO`]), so that one value suits a car and a
//!    truck tyre. Above VXLOW the term is zero: the steady
//!    state is the Magic Formula's.
//!
//! The zero-slip offsets of the formula (F_x, F_y at κ = α = 0: the shifts S_H, S_V of ply-steer and
//! conicity) are forces of a *rolling* tyre; at standstill they would push a parked vehicle. Below VXLOW
//! they are taken out with the same weight: F_x − w(V_x) F_x(0, 0), F_y − w(V_x) F_y(0, 0).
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
/// The step of the central difference of the pure-slip slopes (κ [1], α [rad]).
const SLOPE_STEP: f64 = 1e-4;
/// The default damping ratio ζ of the low-speed damping [1] (2: a braked vehicle coming to rest rocks
/// back off the tyre's deflection with an overshoot of F_x below 3 % of F_z; 1 leaves about 16 %).
pub const DEFAULT_DAMPING_RATIO: f64 = 2.0;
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
    /// Low-speed damping coefficients w(V_x) k_x, w(V_x) k_y [N·s/m] (module documentation, item 3).
    pub damp_x: f64,
    pub damp_y: f64,
    /// Weight of the rolling moments 1 − w(V_x) [1].
    pub moment_weight: f64,
    /// The low-speed weight w(V_x) [1].
    pub low_weight: f64,
    pub shape: Shape,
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
    SlipInput { fz, kappa, alpha, gamma: c.gamma, vx: c.vx, lambda_mu_x: c.lambda_mu_x, lambda_mu_y: c.lambda_mu_y }
}

fn slope_x(p: &TyreParams, w: &WheelInput, fz: f64, kappa: f64) -> f64 {
    let d = SLOPE_STEP;
    (pure_fx(p, &slip_input(w, fz, kappa + d, 0.0)) - pure_fx(p, &slip_input(w, fz, kappa - d, 0.0))) / (2.0 * d)
}

fn slope_y(p: &TyreParams, w: &WheelInput, fz: f64, alpha: f64) -> f64 {
    let d = SLOPE_STEP;
    (pure_fy(p, &slip_input(w, fz, 0.0, alpha + d)) - pure_fy(p, &slip_input(w, fz, 0.0, alpha - d))) / (2.0 * d)
}

/// What the held load, camber and friction make of the curves: the slips of the peaks of the pure-slip
/// characteristics (each sign) and the zero-slip offsets. Depends on (F_z, γ, λ_μx, λ_μy) only: a caller
/// whose load changes rarely keeps it ([`Shape::matches`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    pub key: [f64; 4],
    /// κ of the peak of F_x0 for κ > 0 and for κ < 0 (negative), within ±[`KAPPA_MAX`].
    pub kappa_peak: (f64, f64),
    /// tan α of the peak of F_y0 for α > 0 and α < 0 (negative), within ±[`TAN_ALPHA_MAX`].
    pub tan_alpha_peak: (f64, f64),
    /// F_x, F_y of the formula at κ = α = 0 [N].
    pub fx_zero: f64,
    pub fy_zero: f64,
    /// The pure-slip forces at the peaks (κ_peak+, κ_peak−), (α_peak+, α_peak−) [N].
    pub fx_peak: (f64, f64),
    pub fy_peak: (f64, f64),
}

/// The slip in (0, `hi`] (times `sign`) where `slope` turns ≤ 0 (the peak), by 16 bisections (to
/// hi/65536: the peak is a bound of the state, not a result); `hi` if none.
fn peak_slip(slope: impl Fn(f64) -> f64, sign: f64, hi: f64) -> f64 {
    let s0 = slope(0.0);
    if s0 == 0.0 || slope(sign * hi) * s0 > 0.0 {
        return sign * hi;
    }
    let (mut a, mut b) = (0.0, hi);
    for _ in 0..16 {
        let m = 0.5 * (a + b);
        if slope(sign * m) * s0 > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    sign * 0.5 * (a + b)
}

impl Shape {
    pub fn new(p: &TyreParams, w: &WheelInput) -> Shape {
        let fz = if w.fz > 0.0 { w.fz } else { 0.0 };
        let amax = TAN_ALPHA_MAX.atan();
        let sx = |k: f64| slope_x(p, w, fz, k);
        let sy = |a: f64| slope_y(p, w, fz, a);
        let f0 = steady_state(p, &slip_input(w, fz, 0.0, 0.0));
        let kappa_peak = (peak_slip(sx, 1.0, KAPPA_MAX), peak_slip(sx, -1.0, KAPPA_MAX));
        let alpha_peak = (peak_slip(sy, 1.0, amax), peak_slip(sy, -1.0, amax));
        let fx = |k: f64| pure_fx(p, &slip_input(w, fz, k, 0.0));
        let fy = |a: f64| pure_fy(p, &slip_input(w, fz, 0.0, a));
        Shape {
            key: Self::key_of(w),
            kappa_peak,
            tan_alpha_peak: (alpha_peak.0.tan(), alpha_peak.1.tan()),
            fx_zero: f0.fx,
            fy_zero: f0.fy,
            fx_peak: (fx(kappa_peak.0), fx(kappa_peak.1)),
            fy_peak: (fy(alpha_peak.0), fy(alpha_peak.1)),
        }
    }
    fn key_of(w: &WheelInput) -> [f64; 4] {
        [w.fz.max(0.0), w.gamma, w.lambda_mu_x, w.lambda_mu_y]
    }
    /// Whether this shape belongs to the load, camber and friction of `w` (bit for bit).
    pub fn matches(&self, w: &WheelInput) -> bool {
        let k = Self::key_of(w);
        (0..4).all(|i| k[i].to_bits() == self.key[i].to_bits())
    }
}

impl Contact {
    /// The held quantities of one step (module documentation): F_z, R_e, the slip velocities, the
    /// relaxation lengths, the zero-slip stiffnesses and the low-speed damping.
    pub fn new(p: &TyreParams, w: &WheelInput) -> Contact {
        Self::with_shape(p, w, Shape::new(p, w))
    }

    /// [`Contact::new`] with a [`Shape`] kept by the caller (computed anew when it does not match `w`).
    pub fn with_shape(p: &TyreParams, w: &WheelInput, shape: Shape) -> Contact {
        let shape = if shape.matches(w) { shape } else { Shape::new(p, w) };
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
            low_weight: wl,
            shape,
        }
    }

    /// The relaxed slips κ' = u/σ_κ, α' = atan(v/σ_α) (without the low-speed damping).
    pub fn relaxed(&self, s: &[f64; 2]) -> (f64, f64) {
        (s[0] / self.sigma_kappa, (s[1] / self.sigma_alpha).atan())
    }

    /// Whether the contact sticks in x and in y: the relaxed slip within the peak slips.
    pub fn sticking(&self, s: &[f64; 2]) -> (bool, bool) {
        let (k, ta) = (s[0] / self.sigma_kappa, s[1] / self.sigma_alpha);
        let sh = &self.shape;
        (k <= sh.kappa_peak.0 && k >= sh.kappa_peak.1, ta <= sh.tan_alpha_peak.0 && ta >= sh.tan_alpha_peak.1)
    }
}

/// The state derivative [du/dt, dv/dt] [m/s] at state s = [u, v] (module documentation):
///
/// ```text
/// du/dt = −V_sx − |V_x| u/σ_κ,    dv/dt = V_sy − |V_x| v/σ_α,
/// ```
///
/// the driving term dropped while it pushes |κ'| beyond [`KAPPA_MAX`] (|tan α'| beyond [`TAN_ALPHA_MAX`]).
pub fn derivatives(p: &TyreParams, c: &Contact, s: &[f64; 2]) -> [f64; 2] {
    let _ = p;
    let mut drive_x = -c.vsx;
    if s[0].abs() >= KAPPA_MAX * c.sigma_kappa && drive_x * s[0] > 0.0 {
        drive_x = 0.0;
    }
    let mut drive_y = c.vsy;
    if s[1].abs() >= TAN_ALPHA_MAX * c.sigma_alpha && drive_y * s[1] > 0.0 {
        drive_y = 0.0;
    }
    [drive_x - c.vx_abs * s[0] / c.sigma_kappa, drive_y - c.vx_abs * s[1] / c.sigma_alpha]
}

/// The state after a step of the caller's integrator: within the bounds of the slips (an RK4 stage may
/// overshoot them by a hair), and, when the slip velocity unwinds a state beyond the peak (the sliding
/// has stopped), projected back onto the sticking branch (module documentation, item 1):
///
/// ```text
/// κ'_new = (1 − w(V_x)) κ_peak + w(V_x) κ_e,   F_x0(κ_e) = F_x0(κ'),  κ_e between 0 and κ_peak
/// ```
///
/// (likewise tan α' with F_y0): above VXLOW (w = 0) the peak's deflection, at standstill (w = 1) the
/// elastic deflection that carries the force the sliding contact had.
pub fn limit_state(p: &TyreParams, c: &Contact, s: &mut [f64; 2]) {
    limit_bounds(c, s);
    let (kp, kn) = c.shape.kappa_peak;
    let (ap, an) = c.shape.tan_alpha_peak;
    let w = c.low_weight;
    if -c.vsx * s[0] < 0.0 {
        let (lo, hi) = (kn * c.sigma_kappa, kp * c.sigma_kappa);
        if s[0] > hi || s[0] < lo {
            s[0] = if w > 0.0 {
                let peak = if s[0] > hi { kp } else { kn };
                let fx0 = |x: f64| pure_fx(p, &slip_input(&c.input, c.fz, x, 0.0));
                let k = s[0] / c.sigma_kappa;
                ((1.0 - w) * peak + w * sticking_slip(fx0, fx0(k), peak)) * c.sigma_kappa
            } else {
                s[0].clamp(lo, hi)
            };
        }
    }
    if c.vsy * s[1] < 0.0 {
        let (lo, hi) = (an * c.sigma_alpha, ap * c.sigma_alpha);
        if s[1] > hi || s[1] < lo {
            s[1] = if w > 0.0 {
                let peak = if s[1] > hi { ap } else { an };
                let fy0 = |t: f64| pure_fy(p, &slip_input(&c.input, c.fz, 0.0, t.atan()));
                let ta = s[1] / c.sigma_alpha;
                ((1.0 - w) * peak + w * sticking_slip(fy0, fy0(ta), peak)) * c.sigma_alpha
            } else {
                s[1].clamp(lo, hi)
            };
        }
    }
}

/// The state within the bounds |κ'| ≤ [`KAPPA_MAX`], |tan α'| ≤ [`TAN_ALPHA_MAX`] (module documentation,
/// item 2).
fn limit_bounds(c: &Contact, s: &mut [f64; 2]) {
    let (lx, ly) = (KAPPA_MAX * c.sigma_kappa, TAN_ALPHA_MAX * c.sigma_alpha);
    s[0] = s[0].clamp(-lx, lx);
    s[1] = s[1].clamp(-ly, ly);
}

/// The slip between 0 and `peak` where the pure-slip curve `f` (monotone there) carries the force
/// `target`, by 40 bisections; the end nearer the target's side if the force lies outside the branch
/// (the sliding force of a curve is below its peak, so it lies inside in practice).
fn sticking_slip(f: impl Fn(f64) -> f64, target: f64, peak: f64) -> f64 {
    let (mut a, mut b) = (0.0, peak);
    let below_at_zero = f(0.0) < target;
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        if (f(m) < target) == below_at_zero {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The steady state u = −σ_κ V_sx/|V_x|, v = σ_α V_sy/|V_x| (for |V_x| > 0; zero deflection otherwise),
/// within the bounds: the state that starts a rolling tyre without a transient.
pub fn steady_deflection(c: &Contact) -> [f64; 2] {
    if !(c.vx_abs > 0.0) {
        return [0.0, 0.0];
    }
    let mut s = [-c.sigma_kappa * c.vsx / c.vx_abs, c.sigma_alpha * c.vsy / c.vx_abs];
    // The steady state never unwinds (−V_sx u ≥ 0, V_sy v ≥ 0): only the bounds apply.
    limit_bounds(c, &mut s);
    s
}

/// Forces and moments at state s: the Magic Formula ([`steady_state`]) at F_z with the relaxed slips of
/// [`Contact::relaxed`] (α' entering as an angle), the low-speed damping of a sticking contact (limited to
/// the peak force), less w(V_x) times the zero-slip offsets; M_y and M_z weighted by 1 − w(V_x).
/// Returns the forces and (κ', α').
pub fn forces(p: &TyreParams, c: &Contact, s: &[f64; 2]) -> (TyreForces, f64, f64) {
    let (kappa, alpha) = c.relaxed(s);
    let mut f = steady_state(p, &slip_input(&c.input, c.fz, kappa, alpha));
    if c.low_weight > 0.0 {
        let (stick_x, stick_y) = c.sticking(s);
        let sh = &c.shape;
        let lim = |v: f64, (a, b): (f64, f64)| v.clamp(a.min(b), a.max(b));
        if stick_x && c.damp_x > 0.0 {
            f.fx = lim(f.fx - c.damp_x * c.vsx, sh.fx_peak);
        }
        if stick_y && c.damp_y > 0.0 {
            f.fy = lim(f.fy - c.damp_y * c.vsy, sh.fy_peak);
        }
        f.fx -= c.low_weight * sh.fx_zero;
        f.fy -= c.low_weight * sh.fy_zero;
    }
    f.my *= c.moment_weight;
    f.mz *= c.moment_weight;
    (f, kappa, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::rk4_step;

    fn wheel(vx: f64, omega: f64, vy: f64, fz: f64) -> WheelInput {
        WheelInput {
            vx,
            vy,
            omega,
            gamma: 0.0,
            fz,
            lambda_mu_x: 1.0,
            lambda_mu_y: 1.0,
            damping_ratio: DEFAULT_DAMPING_RATIO,
        }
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
        assert!((frac - (1.0 - (-1.0f64).exp())).abs() < 1e-9, "after one time constant u/u_inf = {frac}");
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
            limit_state(&p, &c, &mut s);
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

    /// The peaks are where the pure-slip curves turn; the state is projected onto the peak deflection
    /// only when the slip velocity unwinds it, never while sliding goes on.
    #[test]
    fn peaks_and_the_projection_when_sliding_stops() {
        let p = TyreParams::builtin_truck();
        let w = wheel(0.0, 0.0, 0.0, 35_000.0);
        let sh = Shape::new(&p, &w);
        let (kp, kn) = sh.kappa_peak;
        assert!(kp > 0.02 && kp < 0.5 && kn < -0.02 && kn > -0.5, "{kp} {kn}");
        let f = |k: f64| pure_fx(&p, &slip_input(&w, 35_000.0, k, 0.0));
        assert!(f(kp) > f(kp - 0.01) && f(kp) > f(kp + 0.01), "F_x peaks at {kp}");
        assert!(f(kn) < f(kn - 0.01) && f(kn) < f(kn + 0.01), "F_x peaks at {kn}");
        assert!(sh.matches(&w) && !sh.matches(&wheel(0.0, 0.0, 0.0, 35_001.0)));
        // Locked wheel still sliding forward (V_sx > 0): the state −σ_κ stays.
        let c = Contact::new(&p, &wheel(0.5, 0.0, 0.0, 35_000.0));
        let mut s = [-c.sigma_kappa, 0.0];
        limit_state(&p, &c, &mut s);
        assert_eq!(s[0], -c.sigma_kappa);
        // Above VXLOW the wheel spins up again (V_sx < 0 at V_x = 5 m/s): the sliding has stopped, the
        // state drops to the peak's.
        let c = Contact::new(&p, &wheel(5.0, 5.0 / 0.45, 0.0, 35_000.0));
        assert!(c.vsx < 0.0 && c.low_weight == 0.0);
        let mut s = [-c.sigma_kappa, 0.0];
        limit_state(&p, &c, &mut s);
        assert_eq!(s[0], kn * c.sigma_kappa);
        // At standstill (the vehicle rocks back, V_sx < 0, w = 1): onto the sticking branch with the
        // force the sliding contact had, F_x0(κ_e) = F_x0(−1), |κ_e| < |κ_peak|: the elastic deflection.
        let c = Contact::new(&p, &wheel(-1e-4, 0.0, 0.0, 35_000.0));
        let mut s = [-c.sigma_kappa, 0.0];
        limit_state(&p, &c, &mut s);
        let ke = s[0] / c.sigma_kappa;
        assert!(ke < 0.0 && ke > kn, "κ_e {ke} within the peak {kn}");
        let fslide = f(-1.0);
        assert!((f(ke) / fslide - 1.0).abs() < 1e-6, "force kept: {} vs {fslide}", f(ke));
        // The deflection is near the linear spring's F/C_x (C_x = K_x/σ_κ), above it by the curvature.
        let cx = c.kx0.abs() / c.sigma_kappa;
        let lin = fslide.abs() / cx;
        assert!(s[0].abs() > lin && s[0].abs() < 1.6 * lin, "u {} m vs F/C_x {lin} m", s[0]);
        // Within the peak nothing moves; while still sliding nothing moves.
        let mut s2 = [0.5 * kn * c.sigma_kappa, 0.0];
        limit_state(&p, &c, &mut s2);
        assert_eq!(s2[0], 0.5 * kn * c.sigma_kappa);
        // Laterally likewise: onto the branch of F_y0 with the same force.
        let c = Contact::new(&p, &wheel(1e-4, 0.0, 0.01, 35_000.0));
        let mut s = [0.0, -2.0 * c.sigma_alpha];
        limit_state(&p, &c, &mut s);
        let fy = |t: f64| pure_fy(&p, &slip_input(&w, 35_000.0, 0.0, t.atan()));
        let te = s[1] / c.sigma_alpha;
        assert!(te < 0.0 && te > sh.tan_alpha_peak.1, "{te}");
        assert!((fy(te) / fy(-2.0) - 1.0).abs() < 1e-6);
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
