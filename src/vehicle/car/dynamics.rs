//! The car's equations of motion (docs/car.md, "Equations"): a rigid chassis in 6 DOF, four wheels with
//! vertical travel and spin, four MF tyres with transient slip. Pure functions of the state and of the
//! inputs held over a step; the integrator is the caller's (RK4, [`crate::solver::rk4_step`]).
//!
//! # Frames
//!
//! World (earth-fixed, ISO 8855 with z up): x, y in the ground plane, z up, gravity (0, 0, −g). Chassis
//! frame (ISO 8855 vehicle axes): origin the sprung mass's centre of gravity, x forward, y left, z up.
//! The attitude is the Tait–Bryan sequence yaw ψ, pitch θ, roll φ (z–y–x), R = R_z(ψ) R_y(θ) R_x(φ)
//! turns chassis vectors into world vectors.
//!
//! # State (32 values)
//!
//! X, Y, Z (world position of the sprung CG), φ, θ, ψ; u, v, w (its velocity in the chassis frame),
//! p, q, r (angular velocity in the chassis frame); Z_w,i, Ż_w,i (wheel-centre heights, world z) for
//! i = FL, FR, RL, RR; Ω_i (wheel spins, positive rolling forward); u_i, v_i (the tyres' contact
//! deflections, [`crate::tyre::transient`]).
//!
//! # Kinematics
//!
//! ```text
//! (Ẋ, Ẏ, Ż) = R (u, v, w)
//! φ̇ = p + (q sin φ + r cos φ) tan θ,   θ̇ = q cos φ − r sin φ,   ψ̇ = (q sin φ + r cos φ) / cos θ
//! ```
//!
//! Corner i has the point c_i (wheel centre at rest, chassis frame, [`super::params::Vehicle::new`]).
//! Its world position P_i = X + R c_i and velocity V_i = R (v + ω × c_i). The wheel centre moves with
//! the chassis in x and y and along the world vertical on its own: at (P_i,x, P_i,y, Z_w,i), velocity
//! (V_i,x, V_i,y, Ż_w,i). Suspension travel (compression positive) s_i = Z_w,i − P_i,z, rate
//! ṡ_i = Ż_w,i − V_i,z.
//!
//! # Suspension (forces along the world vertical)
//!
//! ```text
//! F_s,i = F_0,i + k_i s_i + c_i ṡ_i + F_bump(s_i) ± K_arb (s_L − s_R) / w²
//! F_bump = k_b (s − s_c) for s > s_c,   k_b (s + s_r) for s < −s_r,   else 0
//! ```
//!
//! (F_0 the static preload; the anti-roll bar of roll stiffness K_arb adds to the left wheel and takes
//! from the right one: a roll angle φ gives s_L − s_R = −w φ and the moment K_arb φ.)
//!
//! # Tyres
//!
//! The ground under wheel i ([`crate::road::terrain::Terrain`] at (P_i,x, P_i,y)) gives z_g, the
//! normal n and μ_s. Tyre deflection ρ = R0 − (Z_w − z_g) n_z, its rate ρ̇ = −(Ż_w − ż_g) n_z with
//! ż_g = ∂z/∂x V_x + ∂z/∂y V_y (the ground moving under the contact), F_z = C_z ρ + K_z ρ̇ ≥ 0
//! ([`transient::vertical_load`]). The wheel heading is the chassis x turned by the steer angle δ_i
//! about the chassis z, projected on the ground plane: e_x = normalise(h − (h·n) n), h = R (cos δ_i,
//! sin δ_i, 0); e_y = n × e_x. V_x, V_y are the wheel-centre velocity along e_x, e_y. Camber is zero
//! (the kinematic equivalent chosen: the wheel planes stay normal to the road; no roll steer, no roll
//! camber). The forces are MF 5.2 with transient slip ([`transient::forces`]; Pacejka, Tire and
//! Vehicle Dynamics, 2006, §4.3.2 and §7.2), mirrored on the side opposite the file's TYRESIDE. The
//! contact force in world axes F_t = F_x e_x + F_y e_y + F_z n.
//!
//! # Wheels
//!
//! ```text
//! m_u Z̈_w,i = F_t,z − F_s,i + G_i − m_u g              (vertical, world)
//! J Ω̇_i   = T_drive,i − T_brake,i − F_x R_l + M_y       (spin; R_l = R0 − ρ the loaded radius)
//! T_brake  = clamp(T_o + J Ω / τ_b, −k_b,i p, k_b,i p)   (T_o = T_drive − F_x R_l + M_y)
//! T_drive  = T_e i_g i_f η / 2 on each wheel of the driven axle (open differential: equal torques)
//! ```
//!
//! The brake is a friction torque: within its capacity k_b,i p (p the brake pressure, k_b,i the
//! wheel's share of `brake.gain` by `brake.frontShare`) it holds the wheel, taking up the other
//! torques T_o and bringing the spin to rest as Ω̇ = −Ω/τ_b (τ_b = `brake.holdTime`: static friction
//! regularised, so that a braked wheel at rest stays at rest and never turns backwards under the
//! tyre's torque); beyond it, it slips with the torque k_b,i p against the spin.
//!
//! # Chassis
//!
//! The unsprung masses move with the chassis in its x–y directions (linearised: their own rotation
//! about the chassis CG is neglected), so the chassis's x, y equations carry m = m_s + 4 m_u and its z
//! equation m_s:
//!
//! ```text
//! F = Rᵀ [Σ_i (F_t,x, F_t,y, 0) + Σ_i (0, 0, F_s,i) − (0, 0, m_s g) − 4 m_u g_h + F_drag]
//! u̇ = F_x/m − (q w − r v),   v̇ = F_y/m − (r u − p w),   ẇ = F_z/m_s − (p v − q u)
//! I ω̇ + ω × I ω = M,   I = diag(I_xx, I_yy, I_zz) (the sprung mass; products of inertia neglected)
//! ```
//!
//! (g_h: the chassis-plane part of the unsprung weight, which the wheels' vertical equations do not
//! carry; F_drag = −k_d |V| V_h, the horizontal velocity V_h of the CG.) Each corner passes its tyre's
//! horizontal force to the chassis less its own inertia, H_i = Rᵀ (F_t,x, F_t,y, 0) − m_u (a_x, a_y, 0):
//! the longitudinal part at the contact point (x_i, y_i, −h_cg) (no anti-dive or anti-squat: the pitch
//! moment goes through the springs), the lateral part at the axle's roll centre (x_i, y_i, h_rc − h_cg).
//! The rest of the lateral load transfer goes through the links: each wheel of an axle with lateral
//! force F_y,axle = Σ H_i,y gets G_i = 2 y_i F_y,axle h_rc / w² (the geometric load transfer
//! F_y,axle h_rc / w). The springs act at the corner points c_i; the tyres' M_z (about n) and M_x
//! (about e_x) act on the chassis. M = Σ (moments of these about the CG).
//!
//! # Steering
//!
//! Mean road-wheel angle δ = δ_sw / i_s (limited to ±[`STEER_LOCK`]); Ackermann share A:
//! δ_L = atan(L tan δ / (L − A w/2 tan δ)), δ_R = atan(L tan δ / (L + A w/2 tan δ)).

use crate::road::terrain::{GroundPoint, Terrain};
use crate::tyre::transient::{self, Contact, Shape, WheelInput, G};

use super::params::{side, Vehicle};

/// Number of state values.
pub const NX: usize = 32;
pub const IX: usize = 0;
pub const IROLL: usize = 3;
pub const IU: usize = 6;
pub const IP: usize = 9;
pub const IZW: usize = 12;
pub const IZWD: usize = 16;
pub const IOMEGA: usize = 20;
pub const IDEFL: usize = 24;

/// The largest mean road-wheel angle [rad] (40°, the steering lock of a car).
pub const STEER_LOCK: f64 = 0.698;
/// A tyre's peak slips are recomputed when its load moved by more than this share of FNOMIN (or its
/// friction changed) since they were last computed.
pub const SHAPE_LOAD_TOLERANCE: f64 = 0.01;

/// The driver's inputs, held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Controls {
    /// Steering-wheel angle [rad] (positive turns left).
    pub steering_wheel: f64,
    /// Engine torque at the gearbox input [N·m].
    pub engine_torque: f64,
    /// Brake pressure [Pa] (negative counts as 0).
    pub brake_pressure: f64,
    /// Gear: −1 reverse, 0 neutral, 1…6.
    pub gear: i32,
}

/// Where the ground under the wheels comes from.
#[derive(Clone, Copy)]
pub enum Ground<'a> {
    /// A terrain inside the model.
    Terrain(&'a dyn Terrain),
    /// The importer's per-wheel road height z, its rate ż and μ_s, given at time t0; the height at τ is
    /// z + ż (τ − t0) (flat, no slope).
    External { z: [f64; 4], rate: [f64; 4], mu: [f64; 4], t0: f64 },
}

/// What one evaluation gives besides the derivative (outputs).
#[derive(Debug, Clone, Copy, Default)]
pub struct Aux {
    pub fx: [f64; 4],
    pub fy: [f64; 4],
    pub fz: [f64; 4],
    pub kappa: [f64; 4],
    pub alpha: [f64; 4],
    pub re: [f64; 4],
    pub travel: [f64; 4],
    pub steer: [f64; 4],
    /// The contact points (world x, y) and the ground there.
    pub contact_xy: [[f64; 2]; 4],
    pub ground: [GroundPoint; 4],
    /// Acceleration of the sprung CG in the chassis frame (a = v̇ + ω × v) [m/s²].
    pub accel: [f64; 3],
    pub contacts: [Option<Contact>; 4],
}

/// The rotation matrix R (chassis → world) of roll φ, pitch θ, yaw ψ.
pub fn rotation(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
        [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
        [-st, ct * sf, ct * cf],
    ]
}

fn mul(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

fn mul_t(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Road-wheel angles [rad] of the four wheels (rear 0) for steering-wheel angle `sw` (module docs).
pub fn steer_angles(v: &Vehicle, sw: f64) -> [f64; 4] {
    let d = (sw / v.steer_ratio).clamp(-STEER_LOCK, STEER_LOCK);
    let l = v.wheelbase;
    let t = d.tan();
    let e = v.ackermann * 0.5 * v.track * t;
    [(l * t).atan2(l - e), (l * t).atan2(l + e), 0.0, 0.0]
}

/// The peak-slip shape to use for wheel input `w`: the held `shape` when its load is within
/// [`SHAPE_LOAD_TOLERANCE`] FNOMIN and its camber and friction are the same, else a new one.
pub fn shape_for(v: &Vehicle, shape: &Shape, w: &WheelInput) -> Shape {
    let fz = w.fz.max(0.0);
    let same = (shape.key[0] - fz).abs() <= SHAPE_LOAD_TOLERANCE * v.tyre.fnomin
        && shape.key[1].to_bits() == w.gamma.to_bits()
        && shape.key[2].to_bits() == w.lambda_mu_x.to_bits()
        && shape.key[3].to_bits() == w.lambda_mu_y.to_bits();
    if same {
        relabel(shape, w)
    } else {
        Shape::new(&v.tyre, w)
    }
}

/// `shape` relabelled with the key of `w` (so that `Contact::with_shape` takes it as it is: the peak
/// slips are held over a sub-step).
fn relabel(shape: &Shape, w: &WheelInput) -> Shape {
    Shape { key: [w.fz.max(0.0), w.gamma, w.lambda_mu_x, w.lambda_mu_y], ..*shape }
}

/// The state derivative `dy` at time `t`, state `y`, controls `u`, held tyre shapes `shapes` and
/// station hints `hints`; returns the outputs of this evaluation (module documentation).
#[allow(clippy::too_many_arguments)]
pub fn rhs(
    v: &Vehicle,
    u: &Controls,
    ground: Ground<'_>,
    shapes: &[Shape; 4],
    hints: &[f64; 4],
    t: f64,
    y: &[f64; NX],
    dy: &mut [f64; NX],
) -> Aux {
    let tyre = &*v.tyre;
    let r = rotation(y[IROLL], y[IROLL + 1], y[IROLL + 2]);
    let vb = [y[IU], y[IU + 1], y[IU + 2]];
    let wb = [y[IP], y[IP + 1], y[IP + 2]];
    let steer = steer_angles(v, u.steering_wheel);
    let r0 = tyre.unloaded_radius;
    let mut aux = Aux { steer, ..Aux::default() };

    // Corner kinematics and suspension travel.
    let mut pw = [[0.0; 3]; 4];
    let mut vw = [[0.0; 3]; 4];
    let mut s = [0.0; 4];
    let mut sd = [0.0; 4];
    for i in 0..4 {
        let c = v.corner[i];
        let p = mul(&r, c);
        pw[i] = [y[IX] + p[0], y[IX + 1] + p[1], y[IX + 2] + p[2]];
        let vc = cross(wb, c);
        vw[i] = mul(&r, [vb[0] + vc[0], vb[1] + vc[1], vb[2] + vc[2]]);
        s[i] = y[IZW + i] - pw[i][2];
        sd[i] = y[IZWD + i] - vw[i][2];
        aux.travel[i] = s[i];
    }
    // Suspension forces (spring, damper, stops, anti-roll bar).
    let mut fs = [0.0; 4];
    for i in 0..4 {
        let x = s[i];
        let bump = if x > v.bump_c {
            v.k_bump * (x - v.bump_c)
        } else if x < -v.bump_r {
            v.k_bump * (x + v.bump_r)
        } else {
            0.0
        };
        let axle = i / 2;
        let arb = v.arb[axle] * (s[2 * axle] - s[2 * axle + 1]) / (v.track * v.track);
        fs[i] = v.f0[i] + v.k[i] * x + v.c[i] * sd[i] + bump + side(i) * arb;
    }

    // Tyres.
    let mut ft = [[0.0; 3]; 4];
    let mut mt = [[0.0; 3]; 4];
    let mut torque_arm = [0.0; 4];
    let mut my = [0.0; 4];
    for i in 0..4 {
        let (gp, zg_rate_ext) = match ground {
            Ground::Terrain(terrain) => (terrain.at(pw[i][0], pw[i][1], hints[i]), 0.0),
            Ground::External { z, rate, mu, t0 } => (
                GroundPoint {
                    z: z[i] + rate[i] * (t - t0),
                    dz_dx: 0.0,
                    dz_dy: 0.0,
                    mu_scale: mu[i].max(0.0),
                    s: pw[i][0],
                    n: pw[i][1],
                },
                rate[i],
            ),
        };
        let n = gp.normal();
        let vc = [vw[i][0], vw[i][1], y[IZWD + i]];
        let zg_rate = zg_rate_ext + gp.dz_dx * vc[0] + gp.dz_dy * vc[1];
        let rho = r0 - (y[IZW + i] - gp.z) * n[2];
        let rho_dot = -(y[IZWD + i] - zg_rate) * n[2];
        let fz = transient::vertical_load(tyre, rho, rho_dot);
        let (sd_, cd_) = steer[i].sin_cos();
        let h = mul(&r, [cd_, sd_, 0.0]);
        let hn = dot(h, n);
        let hp = [h[0] - hn * n[0], h[1] - hn * n[1], h[2] - hn * n[2]];
        let hl = dot(hp, hp).sqrt();
        let ex = if hl > 0.0 { [hp[0] / hl, hp[1] / hl, hp[2] / hl] } else { [1.0, 0.0, 0.0] };
        let ey = cross(n, ex);
        let (vx, vy) = (dot(vc, ex), dot(vc, ey));
        let mirror = v.mirror[i];
        let mu = gp.mu_scale;
        let w = WheelInput {
            vx,
            vy: mirror * vy,
            omega: y[IOMEGA + i],
            gamma: 0.0,
            fz,
            lambda_mu_x: mu,
            lambda_mu_y: mu,
            damping_ratio: v.zeta,
        };
        let shape = relabel(&shapes[i], &w);
        let c = Contact::with_shape(tyre, &w, shape);
        let d = [y[IDEFL + 2 * i], y[IDEFL + 2 * i + 1]];
        let (f, kappa, alpha) = transient::forces(tyre, &c, &d);
        let dd = transient::derivatives(tyre, &c, &d);
        dy[IDEFL + 2 * i] = dd[0];
        dy[IDEFL + 2 * i + 1] = dd[1];
        let (fx, fy) = (f.fx, mirror * f.fy);
        ft[i] = std::array::from_fn(|k| fx * ex[k] + fy * ey[k] + c.fz * n[k]);
        let (mx, mz) = (mirror * f.mx, mirror * f.mz);
        mt[i] = std::array::from_fn(|k| mz * n[k] + mx * ex[k]);
        torque_arm[i] = (r0 - rho.max(0.0)).max(0.0);
        my[i] = f.my;
        aux.fx[i] = fx;
        aux.fy[i] = fy;
        aux.fz[i] = c.fz;
        aux.kappa[i] = kappa;
        aux.alpha[i] = mirror * alpha;
        aux.re[i] = c.re;
        aux.contact_xy[i] = [pw[i][0], pw[i][1]];
        aux.ground[i] = gp;
        aux.contacts[i] = Some(c);
    }

    // Chassis translation.
    let gb = mul_t(&r, [0.0, 0.0, -G]); // gravity in the chassis frame per unit mass
    let mut fw = [0.0; 3];
    for i in 0..4 {
        fw[0] += ft[i][0];
        fw[1] += ft[i][1];
        fw[2] += fs[i];
    }
    fw[2] -= v.ms * G;
    let vcg = mul(&r, vb);
    let vh = vcg[0].hypot(vcg[1]);
    fw[0] -= v.drag * vh * vcg[0];
    fw[1] -= v.drag * vh * vcg[1];
    let mut fb = mul_t(&r, fw);
    // The chassis-plane part of the unsprung weight.
    fb[0] += 4.0 * v.mu * gb[0];
    fb[1] += 4.0 * v.mu * gb[1];
    let a = [fb[0] / v.m_xy, fb[1] / v.m_xy, fb[2] / v.ms];
    aux.accel = a;
    let wxv = cross(wb, vb);
    for k in 0..3 {
        dy[IU + k] = a[k] - wxv[k];
    }

    // Chassis rotation: moments about the sprung CG.
    let mut m = [0.0; 3];
    let mut fy_axle = [0.0; 2];
    let mut hb = [[0.0; 3]; 4];
    for i in 0..4 {
        let c = v.corner[i];
        let mut hh = mul_t(&r, [ft[i][0], ft[i][1], 0.0]);
        hh[0] += v.mu * (gb[0] - a[0]);
        hh[1] += v.mu * (gb[1] - a[1]);
        hb[i] = hh;
        fy_axle[i / 2] += hh[1];
        let p_ground = [c[0], c[1], -v.h_cg];
        let p_rc = [c[0], c[1], v.h_rc[i] - v.h_cg];
        let m1 = cross(p_ground, [hh[0], 0.0, 0.0]);
        let m2 = cross(p_rc, [0.0, hh[1], hh[2]]);
        let m3 = cross(c, mul_t(&r, [0.0, 0.0, fs[i]]));
        let m4 = mul_t(&r, mt[i]);
        for k in 0..3 {
            m[k] += m1[k] + m2[k] + m3[k] + m4[k];
        }
    }
    let [ix, iy, iz] = v.inertia;
    let [p, q, rr] = wb;
    dy[IP] = (m[0] - (iz - iy) * q * rr) / ix;
    dy[IP + 1] = (m[1] - (ix - iz) * rr * p) / iy;
    dy[IP + 2] = (m[2] - (iy - ix) * p * q) / iz;

    // Position and attitude.
    dy[IX] = vcg[0];
    dy[IX + 1] = vcg[1];
    dy[IX + 2] = vcg[2];
    let (sf, cf) = y[IROLL].sin_cos();
    let (st, ct) = y[IROLL + 1].sin_cos();
    let ct = if ct.abs() < 1e-6 { 1e-6f64.copysign(ct) } else { ct };
    dy[IROLL] = p + (q * sf + rr * cf) * st / ct;
    dy[IROLL + 1] = q * cf - rr * sf;
    dy[IROLL + 2] = (q * sf + rr * cf) / ct;

    // Wheels: vertical and spin.
    let t_axle = u.engine_torque * v.gear_ratio(u.gear) * v.final_drive * v.efficiency;
    let p_brake = u.brake_pressure.max(0.0);
    let jw = v.wheel_inertia;
    for i in 0..4 {
        let geo = 2.0 * v.corner[i][1] * fy_axle[i / 2] * v.h_rc[i] / (v.track * v.track);
        dy[IZW + i] = y[IZWD + i];
        dy[IZWD + i] = (ft[i][2] - fs[i] + geo) / v.mu - G;
        let omega = y[IOMEGA + i];
        let tb_max = v.brake[i] * p_brake;
        let td = if v.driven[i] { 0.5 * t_axle } else { 0.0 };
        let others = td - aux.fx[i] * torque_arm[i] + my[i];
        let tb = (others + jw * omega / v.brake_tau).clamp(-tb_max, tb_max);
        dy[IOMEGA + i] = (others - tb) / jw;
    }
    aux
}
