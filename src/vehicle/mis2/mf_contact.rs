//! Mis2's `tyre.law = magicFormula`: the tangential force of the wheel is the Magic Formula's
//! longitudinal force with transient slip (docs/mis2.md, "Magic Formula tyre").
//!
//! The radial contact stays Mišún's (nearest road point C, F_R = max(0, k_R ρ − b_R v_S·n)); the MF
//! sees F_z = F_R. Along the road tangent t at C the wheel centre moves with V_x = v_S·t and spins
//! with Ω = φ̇K; the tyre layer gives (Pacejka, *Tire and Vehicle Dynamics*, 2006, §4.3.2 and §7.2;
//! [`crate::tyre::transient`]):
//!
//! ```text
//! R_e  = R0 − ρ_Fz0 (D atan(B ρ_d) + F ρ_d)          (effective rolling radius at F_z)
//! V_sx = V_x − Ω R_e                                  (longitudinal slip velocity)
//! σ_κ du/dt + |V_x| u = −σ_κ V_sx,   κ' = u/σ_κ       (transient slip; u is Mis2's state u)
//! F_x  = F_x,MF(κ', F_z; λ_μ)                         (MF 5.2 / PAC2002, low-speed damping below VXLOW)
//! λ_μ  = μ_s · μ_law(V) / (PDX1·LMUX)                 (the friction law sets the peak; constant: μ_s)
//! ```
//!
//! with V = |ẋ| in km/h and μ_s the road's friction scale (`road.surface.frictionScale`);
//! `tyre.friction` (the tangential spring's μ) does not scale it. Mis2's tangential force is
//! F_T = −F_x (F_T > 0 pushes the wheel backwards) with the lever arm R_e on the wheel
//! (M_C = R_e F_T), so the power the tyre takes out of the motion is F_T·V_sx = −F_x V_sx ≥ 0
//! while the force opposes the slip. After every internal step u is limited as in the tyre layer
//! ([`transient::limit_state`]).
//!
//! The curve peaks (the [`Shape`]: κ of the peaks, their forces) are taken at the load and speed at
//! the start of each communication step and held over it (they change slowly with F_z); the force
//! itself is evaluated at every RK4 stage at the stage's F_z and slip.

use std::path::Path;
use std::sync::Arc;

use crate::model::param as pd;
use crate::model::Lower::{Any, Min};
use crate::model::RealParam;
use crate::tyre::friction::{lambda_mu, FrictionLaw};
use crate::tyre::mf::TyreParams;
use crate::tyre::transient::{self, Contact, Shape, WheelInput};
use crate::vehicle::tyre_fmu::friction_law;

/// Indices of the MF rows ([`MF_PARAMS`]).
pub const MU0: usize = 0;
pub const VS: usize = 1;
pub const EXP_A: usize = 2;
pub const GAMMA: usize = 3;
pub const MPD: usize = 4;
pub const TEX_SLIP: usize = 5;
pub const ZETA: usize = 6;
/// Number of MF Real parameters.
pub const NMF: usize = 7;

/// The Real parameters of the Magic Formula law (`tyre.mf.*`; the friction law's constants as in
/// Tyre.fmu, docs/friction.md).
pub const MF_PARAMS: [RealParam; NMF] = [
    RealParam {
        max: Some(3.0),
        ..pd(
            "tyre.mf.mu0",
            "1",
            0.7,
            Min(0.01),
            "Magic Formula law: grip mu0 at zero speed (stribeck, stribeckSimplified, texture)",
        )
    },
    RealParam {
        display: Some("km/h"),
        ..pd(
            "tyre.mf.vs",
            "m/s",
            80.0 / 3.6,
            Min(0.01),
            "Magic Formula law: Stribeck speed V_s (stribeck, stribeckSimplified)",
        )
    },
    pd("tyre.mf.a", "1", 1.0, Min(0.01), "Magic Formula law: exponent a (stribeck: of V/V_s; texture: of MPD in mm)"),
    RealParam {
        display: Some("h/km"),
        ..pd("tyre.mf.gamma", "s/m", 0.0, Any, "Magic Formula law: linear coefficient gamma of the Stribeck law")
    },
    RealParam {
        max: Some(0.01),
        display: Some("mm"),
        ..pd(
            "tyre.mf.mpd",
            "m",
            1e-3,
            Min(1e-5),
            "Magic Formula law: mean profile depth MPD of the road texture (texture)",
        )
    },
    RealParam {
        max: Some(0.999),
        ..pd(
            "tyre.mf.slip",
            "1",
            0.3,
            Min(1e-3),
            "Magic Formula law: slip kappa of V_s = 117 MPD^a kappa^0.9 (texture)",
        )
    },
    pd(
        "tyre.mf.lowSpeedDampingRatio",
        "1",
        transient::DEFAULT_DAMPING_RATIO,
        Min(0.0),
        "Magic Formula law: damping ratio zeta of the low-speed damping below VXLOW",
    ),
];

/// The defaults of [`MF_PARAMS`].
pub fn mf_defaults() -> [f64; NMF] {
    std::array::from_fn(|k| MF_PARAMS[k].default)
}

/// The friction law of `tyre.mf.frictionLaw` (an item value of [`crate::tyre::friction::LawKind`])
/// and the constants (Tyre.fmu's [`friction_law`]: the same six constants first, in its order).
pub fn law_of(p: &[f64; NMF], law: i32) -> Result<FrictionLaw, String> {
    friction_law("tyre.mf.frictionLaw", p, law)
}
const _: () = assert!(MU0 == 0 && VS == 1 && EXP_A == 2 && GAMMA == 3 && MPD == 4 && TEX_SLIP == 5);

/// The tyre, friction law and road factor of a Magic Formula wheel (built at initialization).
#[derive(Clone, Debug)]
pub struct MfTyre {
    /// The tyre file's coefficients.
    pub tyre: Arc<TyreParams>,
    /// The friction law.
    pub law: FrictionLaw,
    /// The road's friction scale μ_s.
    pub mu_s: f64,
    /// Damping ratio of the low-speed damping.
    pub zeta: f64,
}

/// The tangential contact of one evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MfForce {
    /// F_T = −F_x [N] (positive pushes the wheel backwards).
    pub ft: f64,
    /// du/dt [m/s].
    pub du: f64,
    /// Relaxed slip κ' [1].
    pub kappa: f64,
    /// Effective rolling radius R_e [m].
    pub re: f64,
    /// Beyond the peak of the force characteristic.
    pub sliding: bool,
    /// Grip available: the peak |F_x|/F_z at this load and λ_μ [1].
    pub grip_available: f64,
}

impl MfTyre {
    /// Reads `tyre.file` (empty: the built-in truck tyre) and checks the law against it.
    pub fn new(
        file: &str,
        resource_dir: Option<&Path>,
        law: FrictionLaw,
        mu_s: f64,
        zeta: f64,
    ) -> Result<MfTyre, String> {
        let tyre = crate::vehicle::tyre_fmu::read_tyre(file, resource_dir)?;
        if law != FrictionLaw::Constant && !(tyre.mu_file_x() > 0.0) {
            return Err(format!(
                "tyre.mf.frictionLaw: the tyre file's peak friction PDX1*LMUX = {} must be > 0 for a friction law to scale it",
                tyre.mu_file_x()
            ));
        }
        Ok(MfTyre { tyre: Arc::new(tyre), law, mu_s, zeta })
    }

    fn wheel(&self, fz: f64, vx: f64, omega: f64, speed: f64) -> WheelInput {
        let lm = lambda_mu(&self.law, self.mu_s, speed.abs() * 3.6, self.tyre.mu_file_x());
        WheelInput { vx, vy: 0.0, omega, gamma: 0.0, fz, lambda_mu_x: lm, lambda_mu_y: lm, damping_ratio: self.zeta }
    }

    /// The curve peaks at load `fz` [N] and vehicle speed `speed` [m/s] (held over a step).
    pub fn shape(&self, fz: f64, speed: f64) -> Shape {
        Shape::new(&self.tyre, &self.wheel(fz, speed, 0.0, speed))
    }

    fn contact(&self, shape: &Shape, fz: f64, vx: f64, omega: f64, speed: f64) -> Contact {
        let w = self.wheel(fz, vx, omega, speed);
        let mut sh = *shape;
        // The held peaks stand for this load (module documentation): no new search per stage.
        sh.key = [w.fz.max(0.0), w.gamma, w.lambda_mu_x, w.lambda_mu_y];
        Contact::with_shape(&self.tyre, &w, sh)
    }

    /// The force and du/dt at load `fz`, centre speed along the road `vx`, spin `omega`, vehicle
    /// speed `speed` (for the friction law) and deflection `u`.
    pub fn force(&self, shape: &Shape, fz: f64, vx: f64, omega: f64, speed: f64, u: f64) -> MfForce {
        let c = self.contact(shape, fz, vx, omega, speed);
        let s = [u, 0.0];
        let du = transient::derivatives(&self.tyre, &c, &s)[0];
        let (f, kappa, _) = transient::forces(&self.tyre, &c, &s);
        let fx = if fz > 0.0 { f.fx } else { 0.0 };
        let peak = c.shape.fx_peak.0.abs().max(c.shape.fx_peak.1.abs());
        MfForce {
            ft: -fx,
            du,
            kappa,
            re: c.re,
            sliding: fz > 0.0 && !c.sticking(&s).0,
            grip_available: if fz > 0.0 { peak / fz } else { 0.0 },
        }
    }

    /// Limits u after an internal step as the tyre layer does ([`transient::limit_state`]).
    pub fn limit(&self, shape: &Shape, fz: f64, vx: f64, omega: f64, speed: f64, u: &mut f64) {
        let c = self.contact(shape, fz, vx, omega, speed);
        let mut s = [*u, 0.0];
        transient::limit_state(&self.tyre, &c, &mut s);
        *u = s[0];
    }

    /// The sliding grip |F_x(κ = −1)|/F_z and the peak grip (max over κ ≤ 0 of |F_x|/F_z) with its
    /// κ, at load `fz` and speed `speed` (steady state: the wheel locked / at its braking peak).
    pub fn braking_grip(&self, fz: f64, speed: f64) -> (f64, f64, f64) {
        let w = self.wheel(fz, speed, 0.0, speed);
        let sh = Shape::new(&self.tyre, &w);
        let fx = |k: f64| {
            crate::tyre::mf::pure_fx(
                &self.tyre,
                &crate::tyre::mf::SlipInput {
                    kappa: k,
                    lambda_mu_x: w.lambda_mu_x,
                    lambda_mu_y: w.lambda_mu_y,
                    ..crate::tyre::mf::SlipInput::new(fz, speed)
                },
            )
        };
        (fx(-1.0).abs() / fz, sh.fx_peak.1.abs() / fz, sh.kappa_peak.1)
    }
}
