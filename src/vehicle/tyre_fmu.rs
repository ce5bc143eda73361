//! Tyre.fmu: an MF-Tyre tyre as a force element for somebody else's vehicle model (see docs/tyre-fmu.md).
//!
//! The importer gives the wheel's motion, the FMU returns the forces and moments at the contact point
//! (ISO-W axes: x along the wheel heading, y to the left, z up):
//!
//! - inputs: wheel-centre velocity in the road plane along and across the wheel heading `wheel.vx`,
//!   `wheel.vy` [m/s], spin `wheel.omega` [rad/s], camber `wheel.camber` [rad], the vertical contact as
//!   either `tyre.deflection` ρ [m] and `tyre.deflectionRate` ρ̇ [m/s] (`tyre.verticalMode = deflection`:
//!   F_z = C_z ρ + K_z ρ̇ for ρ > 0, never negative, 0 off the road; C_z = VERTICAL_STIFFNESS · LCZ,
//!   K_z = VERTICAL_DAMPING of the file) or the load `tyre.load` [N] (`load`: negative counts as 0; the output `tyre.Fz` is the load in use), and
//!   the road's surface factor `road.frictionScale` μ_s;
//! - the slips relax with the contact deflection u, v ([`crate::tyre::transient`]: relaxation lengths,
//!   MF-Tyre's low-speed damping below VXLOW), the forces are the steady-state Magic Formula MF 5.2 /
//!   PAC2002 ([`crate::tyre::mf::steady_state`], Pacejka, Tire and Vehicle Dynamics, 2006, §4.3.2) at
//!   the relaxed slips;
//! - the friction law ([`crate::tyre::friction`]) sets the peak: λ_μx = lambda_mu(law, μ_s, V, μ_file,x)
//!   with V = √(V_x² + V_y²) in km/h (the same for y);
//! - `tyre.side`: the side of the vehicle the tyre is mounted on. When it differs from the file's
//!   TYRESIDE the tyre is mirrored as MF-Tyre mirrors it: the inputs V_y and γ enter negated and the
//!   outputs F_y, M_x, M_z (and α) leave negated, so a left-measured tyre on the right side of a vehicle
//!   gives the mirror image of its forces.
//!
//! Integration: fixed-step classical RK4 ([`crate::solver::rk4_step`]) of the two deflection states with
//! internal step `solver.step`; n = ⌈h/solver.step⌉ equal sub-steps land exactly on the communication
//! point, inputs held over a communication step. The .tir file (`tyre.file`, relative paths against the
//! FMU's resources folder; empty: the built-in truck tyre 315/80 R22.5) is read at initialization.

// `!(a > b)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::tyre_state::{load_tyre, save_tyre};
use crate::model::{
    check_step, load_params, save_params, Context, DefaultExperiment, EnumType, Model, RealParam, StateReader,
    StateWriter, StepOutcome, SubSteps, Table, Variability,
};
use crate::solver::{rk4_step, DEFAULT_MAX_SUB_STEPS, MIN_SOLVER_STEP};
use crate::tyre::friction::{lambda_mu, FrictionLaw, LawConstants, LawKind};
use crate::tyre::mf::{TyreParams, TyreSide};
use crate::tyre::transient::{self, Contact, Shape, WheelInput};

/// `tyre.friction.law`: the items of [`LawKind::ALL`] in that order.
pub static FRICTION_LAW: EnumType = EnumType {
    name: "FrictionLaw",
    description: "Grip law mu(V) of the road over the wheel-centre speed V (sets the Magic Formula's peak)",
    items: &[
        ("constant", "The tyre file as it is: lambda_mu = mu_s"),
        ("lammHerring", "Lamm-Herring, wet road, medium tread: 0.214 (V/100)^2 - 0.64 (V/100) + 0.615"),
        ("stribeck", "Stribeck: mu0 exp(-(V/V_s)^a) + gamma V"),
        ("stribeckSimplified", "Simplified Stribeck: mu0 exp(-V/V_s)"),
        ("texture", "Simplified Stribeck with V_s = 117 MPD^a kappa^0.9 from the road texture (MPD in mm)"),
    ],
};

/// `tyre.verticalMode`.
pub static VERTICAL_MODE: EnumType = EnumType {
    name: "VerticalMode",
    description: "How the vertical load is given",
    items: &[
        ("deflection", "F_z = C_z rho + K_z rho' from tyre.deflection and tyre.deflectionRate (0 off the road)"),
        ("load", "F_z = tyre.load (negative counts as 0)"),
    ],
};

/// `tyre.side`.
pub static SIDE: EnumType = EnumType {
    name: "TyreSide",
    description: "Side of the vehicle the tyre is mounted on",
    items: &[
        ("left", "Left side (mirrored when the file's TYRESIDE is RIGHT)"),
        ("right", "Right side (mirrored when the file's TYRESIDE is LEFT: F_y, M_x, M_z, V_y and camber negated)"),
    ],
};

// Each row is a model::RealParam: its inclusive lower bound is the XML's min, so a parameter
// that must be > 0 has the smallest physically sensible value as its min.
use crate::model::param as pd;
use crate::model::Lower::{self, Min};

type PDef = RealParam;

const MU0: usize = 0;
const VS: usize = 1;
const EXP_A: usize = 2;
const GAMMA: usize = 3;
const MPD: usize = 4;
const TEX_SLIP: usize = 5;
const ZETA: usize = 6;
const STEP: usize = 7;
const NPF: usize = 8;

const PARAMS: [PDef; NPF] = [
    PDef {
        max: Some(3.0),
        ..pd("tyre.friction.mu0", "1", 0.7, Min(0.01), "Grip mu0 at zero speed (stribeck, stribeckSimplified, texture)")
    },
    PDef {
        display: Some("km/h"),
        ..pd("tyre.friction.vs", "m/s", 80.0 / 3.6, Min(0.01), "Stribeck speed V_s (stribeck, stribeckSimplified; at least 0.036 km/h)")
    },
    pd("tyre.friction.a", "1", 1.0, Min(0.01), "Exponent a (stribeck: of V/V_s; texture: of MPD in mm)"),
    PDef {
        display: Some("h/km"),
        ..pd("tyre.friction.gamma", "s/m", 0.0, Lower::Any, "Linear coefficient gamma of the Stribeck law (mu rises by gamma V)")
    },
    PDef {
        max: Some(0.01),
        display: Some("mm"),
        ..pd("tyre.friction.mpd", "m", 1e-3, Min(1e-5), "Mean profile depth MPD of the road texture (texture; 0.01 to 10 mm)")
    },
    PDef {
        max: Some(0.999),
        ..pd("tyre.friction.slip", "1", 0.3, Min(1e-3), "Longitudinal slip kappa of V_s = 117 MPD^a kappa^0.9 (texture; 0.001 to 0.999)")
    },
    pd(
        "tyre.lowSpeedDampingRatio",
        "1",
        transient::DEFAULT_DAMPING_RATIO,
        Min(0.0),
        "Damping ratio zeta of the low-speed damping below VXLOW: k = 2 zeta sqrt(C F_z/g), C = K/sigma the contact spring",
    ),
    PDef {
        min: Some(MIN_SOLVER_STEP),
        max: Some(0.1),
        ..pd("solver.step", "s", 1e-4, Lower::Any, "Internal fixed integration step (RK4); at least 1e-6 s: a finer step resolves nothing more")
    },
];

const LAW: usize = 0;
const VMODE: usize = 1;
const SIDE_I: usize = 2;
const MAXSUB: usize = 3;
const NPI: usize = 4;
const PI_DEFAULT: [i32; NPI] = [1, 1, 1, DEFAULT_MAX_SUB_STEPS];

// The slot array: inputs then outputs exchanged every step.
const VX: usize = 0;
const VY: usize = 1;
const OMEGA: usize = 2;
const CAMBER: usize = 3;
const DEFL: usize = 4;
const DEFL_RATE: usize = 5;
const FZ_IN: usize = 6;
const FX: usize = 7;
const FY: usize = 8;
const FZ: usize = 9;
const MX: usize = 10;
const MY: usize = 11;
const MZ: usize = 12;
const RE: usize = 13;
const KAPPA: usize = 14;
const ALPHA: usize = 15;
const GRIP: usize = 16;
const NSLOT: usize = 17;

/// What was built at initialization from the parameters.
#[derive(Clone, Debug)]
struct Derived {
    p: [f64; NPF],
    pi: [i32; NPI],
    file: String,
    tyre: Arc<TyreParams>,
    law: FrictionLaw,
    /// −1 when the tyre is mounted on the other side than the file's TYRESIDE, else 1.
    mirror: f64,
}

/// The Tyre model (module documentation).
#[derive(Clone, Debug)]
pub struct TyreFmu {
    p: [f64; NPF],
    pi: [i32; NPI],
    file: String,
    resource_dir: Option<PathBuf>,
    mu_s: f64,
    io: [f64; NSLOT],
    time: f64,
    /// The contact deflections [u, v] [m] (in the file's side convention).
    y: [f64; 2],
    dirty: bool,
    fz_limited: bool,
    d: Derived,
    /// The curves' peaks and offsets of the last load, camber and friction (a cache: recomputed, bit for
    /// bit the same, whenever they change; see [`Shape::matches`]).
    shape: Shape,
}

impl Default for TyreFmu {
    fn default() -> Self {
        Self::new(&Context::default())
    }
}

/// The friction law `law` (an item value of [`FRICTION_LAW`]) chosen by the parameter `name`, with
/// its constants from the SI parameters `p[0..6]` (mu_0, the Stribeck speed v_s [m/s], the exponent
/// a, gamma [s/m], the mean profile depth MPD [m], the texture slip; Tyre.fmu's and Mis2's
/// Magic Formula law order) converted to the law's km/h and mm, validated.
pub fn friction_law(name: &str, p: &[f64], law: i32) -> Result<FrictionLaw, String> {
    let kind = LawKind::from_fmi_value(law)
        .ok_or_else(|| format!("{name} = {law} is not an item of {}", FRICTION_LAW.name))?;
    let mut c = LawConstants::default();
    match kind {
        LawKind::Constant | LawKind::LammHerring => {}
        LawKind::Stribeck => {
            c.mu0 = Some(p[MU0]);
            c.vs_kmh = Some(p[VS] * 3.6);
            c.a = Some(p[EXP_A]);
            c.gamma = Some(p[GAMMA] / 3.6);
        }
        LawKind::StribeckSimplified => {
            c.mu0 = Some(p[MU0]);
            c.vs_kmh = Some(p[VS] * 3.6);
        }
        LawKind::Texture => {
            c.mu0 = Some(p[MU0]);
            c.a = Some(p[EXP_A]);
            c.mpd_mm = Some(p[MPD] * 1000.0);
            c.slip = Some(p[TEX_SLIP]);
        }
    }
    FrictionLaw::from_constants(kind, &c).map_err(|e| format!("{name} = {}: {e}", kind.fmi_item()))
}

/// The tyre of `tyre.file`: empty = the built-in truck tyre; a relative path against `resource_dir`.
pub fn read_tyre(file: &str, resource_dir: Option<&Path>) -> Result<TyreParams, String> {
    if file.is_empty() {
        return Ok(TyreParams::builtin_truck());
    }
    let p = Path::new(file);
    let path = if p.is_absolute() {
        p.to_path_buf()
    } else {
        match resource_dir {
            Some(d) => d.join(p),
            None => {
                return Err(format!(
                    "tyre.file = \"{file}\" is a relative path, but the importer gave no resources location to resolve it against; give an absolute path"
                ))
            }
        }
    };
    TyreParams::from_file(&path).map(|r| r.0).map_err(|e| format!("tyre.file = \"{file}\": {e}"))
}

impl TyreFmu {
    /// Sets a Real parameter or input by name (checked as fmi2SetReal checks it).
    pub fn set_real(&mut self, name: &str, v: f64) -> Result<(), String> {
        Self::table().set_real(self, name, v)
    }

    /// Sets an Enumeration (item name or number) or Integer parameter by name.
    pub fn set_choice(&mut self, name: &str, item: &str) -> Result<(), String> {
        Self::table().set_choice(self, name, item)
    }

    /// The tyre in use (after initialization).
    pub fn tyre(&self) -> &TyreParams {
        &self.d.tyre
    }

    /// The contact deflections [u, v] [m] (the file's side convention).
    pub fn deflections(&self) -> [f64; 2] {
        self.y
    }

    /// The held contact quantities of the current inputs (in the file's side convention).
    pub fn contact(&self) -> Contact {
        let t = &*self.d.tyre;
        let io = &self.io;
        let fz = if self.d.pi[VMODE] == 2 {
            io[FZ_IN].max(0.0)
        } else {
            transient::vertical_load(t, io[DEFL], io[DEFL_RATE])
        };
        let v_kmh = io[VX].hypot(io[VY]) * 3.6;
        let s = self.d.mirror;
        let w = WheelInput {
            vx: io[VX],
            vy: s * io[VY],
            omega: io[OMEGA],
            gamma: s * io[CAMBER],
            fz,
            lambda_mu_x: lambda_mu(&self.d.law, self.mu_s, v_kmh, t.mu_file_x()),
            lambda_mu_y: lambda_mu(&self.d.law, self.mu_s, v_kmh, t.mu_file_y()),
            damping_ratio: self.d.p[ZETA],
        };
        Contact::with_shape(t, &w, self.shape)
    }

    fn compute_outputs(&mut self) {
        let c = self.contact();
        self.shape = c.shape;
        let (f, kappa, alpha) = transient::forces(&self.d.tyre, &c, &self.y);
        let s = self.d.mirror;
        let io = &mut self.io;
        io[FX] = f.fx;
        io[FY] = s * f.fy;
        io[FZ] = c.fz;
        io[MX] = s * f.mx;
        io[MY] = f.my;
        io[MZ] = s * f.mz;
        io[RE] = c.re;
        io[KAPPA] = kappa;
        io[ALPHA] = s * alpha;
        io[GRIP] = if c.fz > 0.0 { f.fx.hypot(f.fy) / c.fz } else { 0.0 };
        self.fz_limited = f.fz_limited;
    }

    fn check(&self) -> Result<(), String> {
        for (k, d) in PARAMS.iter().enumerate() {
            d.check(self.p[k])?;
        }
        for (k, ty, name) in [
            (LAW, &FRICTION_LAW, "tyre.friction.law"),
            (VMODE, &VERTICAL_MODE, "tyre.verticalMode"),
            (SIDE_I, &SIDE, "tyre.side"),
        ] {
            if !ty.contains(self.pi[k]) {
                return Err(format!("{name} = {} is not an item of {}", self.pi[k], ty.name));
            }
        }
        crate::model::check_max_sub_steps(self.pi[MAXSUB])?;
        Ok(())
    }

    fn build(&self, p: [f64; NPF], pi: [i32; NPI], file: &str, tyre: Option<TyreParams>) -> Result<Derived, String> {
        let tyre = match tyre {
            Some(t) => t,
            None => read_tyre(file, self.resource_dir.as_deref())?,
        };
        let law = friction_law("tyre.friction.law", &p, pi[LAW])?;
        if law != FrictionLaw::Constant && !(tyre.mu_file_x() > 0.0 && tyre.mu_file_y() > 0.0) {
            return Err(format!(
                "tyre.friction.law = {}: the tyre file's peak friction PDX1*LMUX = {} and PDY1*LMUY = {} must be > 0 for a friction law to scale them",
                LawKind::from_fmi_value(pi[LAW]).map_or("?", |k| k.fmi_item()),
                tyre.mu_file_x(),
                tyre.mu_file_y()
            ));
        }
        let mounted = if pi[SIDE_I] == 2 { TyreSide::Right } else { TyreSide::Left };
        let mirror = if mounted == tyre.side { 1.0 } else { -1.0 };
        Ok(Derived { p, pi, file: file.to_string(), tyre: Arc::new(tyre), law, mirror })
    }
}

impl Model for TyreFmu {
    const IDENTIFIER: &'static str = "Tyre";
    const DESCRIPTION: &'static str = "MF-Tyre (Magic Formula 5.2 / PAC2002) with transient slip as a force element: wheel motion in, contact forces and moments out";
    const VERSION: &'static str = "1.0";

    fn new(ctx: &Context) -> Self {
        let p: [f64; NPF] = std::array::from_fn(|k| PARAMS[k].default);
        let pi = PI_DEFAULT;
        let tyre = TyreParams::builtin_truck();
        let mirror = if tyre.side == TyreSide::Left { 1.0 } else { -1.0 };
        let shape = Shape::new(
            &tyre,
            &WheelInput {
                vx: 0.0,
                vy: 0.0,
                omega: 0.0,
                gamma: 0.0,
                fz: 0.0,
                lambda_mu_x: 1.0,
                lambda_mu_y: 1.0,
                damping_ratio: p[ZETA],
            },
        );
        let d = Derived { p, pi, file: String::new(), tyre: Arc::new(tyre), law: FrictionLaw::Constant, mirror };
        let mut m = TyreFmu {
            p,
            pi,
            file: String::new(),
            resource_dir: ctx.resource_dir.clone(),
            mu_s: 1.0,
            io: [0.0; NSLOT],
            time: 0.0,
            y: [0.0; 2],
            dirty: false,
            fz_limited: false,
            d,
            shape,
        };
        m.compute_outputs();
        m
    }

    fn table() -> Table<Self> {
        let mut t: Table<Self> = Table::new();
        use Variability::Fixed;
        t.real_params(
            &PARAMS,
            |m: &Self, k| m.p[k],
            |m, k, v| {
                m.p[k] = v;
                m.dirty = true;
            },
        );
        let choices: [(&str, &str, &'static EnumType, usize); 3] = [
            ("tyre.friction.law", "Grip law mu(V) of the road (V = wheel-centre speed in km/h)", &FRICTION_LAW, LAW),
            (
                "tyre.verticalMode",
                "Vertical load from the deflection (and its rate) or given as tyre.load",
                &VERTICAL_MODE,
                VMODE,
            ),
            (
                "tyre.side",
                "Side of the vehicle the tyre is mounted on (mirrors against the file's TYRESIDE)",
                &SIDE,
                SIDE_I,
            ),
        ];
        t.enum_params(
            &choices,
            &PI_DEFAULT,
            |m: &Self, k| m.pi[k],
            |m, k, v| {
                m.pi[k] = v;
                m.dirty = true;
            },
        );
        t.max_sub_steps(
            |m: &Self, _| m.pi[MAXSUB],
            |m, _, v| {
                m.pi[MAXSUB] = v;
                m.dirty = true;
            },
        );
        t.string(
            "tyre.file",
            "MF-Tyre property file (.tir), absolute or relative to the FMU's resources folder; empty: the built-in truck tyre 315/80 R22.5",
            |m: &Self, _| m.file.clone(),
        )
        .parameter(Fixed)
        .start_str("", |m, _, v| {
            m.file = v.to_string();
            m.dirty = true;
        });
        // Inputs.
        let inputs: [(&str, &str, &str, usize); 7] = [
            ("wheel.vx", "m/s", "Wheel-centre velocity in the road plane along the wheel heading V_x", VX),
            (
                "wheel.vy",
                "m/s",
                "Wheel-centre velocity in the road plane across the wheel heading V_y (to the left)",
                VY,
            ),
            ("wheel.omega", "rad/s", "Wheel spin Omega (positive rolling forward)", OMEGA),
            ("wheel.camber", "rad", "Camber (inclination) angle gamma", CAMBER),
            (
                "tyre.deflection",
                "m",
                "Vertical tyre deflection rho (verticalMode = deflection; <= 0: off the road)",
                DEFL,
            ),
            (
                "tyre.deflectionRate",
                "m/s",
                "Rate of the vertical deflection d(rho)/dt (verticalMode = deflection)",
                DEFL_RATE,
            ),
            ("tyre.load", "N", "Vertical load F_z (verticalMode = load; negative counts as 0)", FZ_IN),
        ];
        for (name, unit, text, slot) in inputs {
            let b = t.real_slot(name, text, unit, slot).input_slot(0.0);
            if unit == "m/s" && name == "wheel.vx" {
                b.display_unit("km/h");
            }
        }
        t.real(
            "road.frictionScale",
            "Surface friction factor mu_s of the road (multiplies the grip)",
            "1",
            |m: &Self, _| m.mu_s,
        )
        .input(1.0, |m, _, v| m.mu_s = v)
        .non_negative();
        // Outputs (they depend directly on every input: the load, the low-speed damping).
        let outs: [(&str, &str, &str, usize); 10] = [
            ("tyre.Fx", "N", "Longitudinal force at the contact point (ISO-W x)", FX),
            ("tyre.Fy", "N", "Lateral force at the contact point (ISO-W y, to the left)", FY),
            ("tyre.Fz", "N", "Vertical load in use (>= 0)", FZ),
            ("tyre.Mx", "N.m", "Overturning moment", MX),
            ("tyre.My", "N.m", "Rolling resistance moment (fades out below VXLOW)", MY),
            ("tyre.Mz", "N.m", "Self-aligning moment (fades out below VXLOW)", MZ),
            ("tyre.Re", "m", "Effective rolling radius R_e at F_z", RE),
            (
                "tyre.kappa",
                "1",
                "Longitudinal slip entering the Magic Formula (relaxed, with the low-speed damping)",
                KAPPA,
            ),
            ("tyre.alpha", "rad", "Slip angle entering the Magic Formula (relaxed, with the low-speed damping)", ALPHA),
            ("tyre.gripInUse", "1", "Engaged grip sqrt(Fx^2 + Fy^2)/Fz (0 when Fz = 0)", GRIP),
        ];
        for (name, unit, text, slot) in outs {
            t.real_slot(name, text, unit, slot);
        }
        t.real("tyre.contact.u", "Longitudinal contact deflection u (transient slip state)", "m", |m: &Self, _| m.y[0]);
        t.real(
            "tyre.contact.v",
            "Lateral contact deflection v (transient slip state, the file's side)",
            "m",
            |m: &Self, _| m.y[1],
        );
        t.boolean(
            "tyre.FzLimited",
            "F_z was outside [FZMIN, FZMAX] and was limited inside the formula",
            |m: &Self, _| m.fz_limited,
        );
        type Get = fn(&TyreFmu, usize) -> f64;
        let calc: [(&str, &str, &str, Get); 4] = [
            ("tyre.unloadedRadius", "m", "UNLOADED_RADIUS R0 of the tyre file", |m, _| m.d.tyre.unloaded_radius),
            ("tyre.nominalLoad", "N", "FNOMIN of the tyre file", |m, _| m.d.tyre.fnomin),
            ("tyre.verticalStiffness", "N/m", "C_z = VERTICAL_STIFFNESS * LCZ of the tyre file", |m, _| {
                m.d.tyre.vertical_stiffness * m.d.tyre.lcz
            }),
            (
                "tyre.vxLow",
                "m/s",
                "VXLOW of the tyre file: below it the low-speed damping acts and M_y, M_z fade",
                |m, _| {
                    if m.d.tyre.vxlow > 0.0 {
                        m.d.tyre.vxlow
                    } else {
                        transient::VXLOW_DEFAULT
                    }
                },
            ),
        ];
        for (name, unit, text, get) in calc {
            t.real(name, text, unit, get).calculated_parameter();
        }
        t
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment { start: 0.0, stop: 1.0, step: 1e-3 }
    }

    fn documentation() -> &'static str {
        "An MF-Tyre tyre (Magic Formula 5.2 / PAC2002, Pacejka, Tire and Vehicle Dynamics, 2006) as a force element \
         for another vehicle model: the importer gives the wheel-centre velocity along and across the wheel heading, \
         the spin, the camber and either the vertical deflection (and its rate) or the load; the FMU returns the \
         forces and moments at the contact point (ISO-W axes). The slips relax with the contact deflection (relaxation \
         lengths of the file); below VXLOW a low-speed damping keeps braking to a standstill, standing on a slope and \
         starting from rest smooth, and the rolling moments fade out. A friction law over the wheel-centre speed and \
         the road's friction scale set the peak grip. tyre.side mirrors the tyre against the file's TYRESIDE. \
         Fixed-step RK4 with internal step solver.step. See docs/tyre-fmu.md."
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.check()?;
        self.d = self.build(self.p, self.pi, &self.file.clone(), None)?;
        self.shape.key = [f64::NAN; 4]; // another tyre: recompute the curves' shape
        self.time = start_time;
        self.dirty = false;
        // Start from the steady deflection of the initial inputs: a rolling tyre without a transient.
        self.y = transient::steady_deflection(&self.contact());
        self.compute_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.compute_outputs();
    }

    /// Advances by `h` in n = max(1, ⌈h/solver.step − 1e-9⌉) RK4 steps of exactly h/n, inputs held.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, String> {
        check_step(self.dirty, h)?;
        let sub = SubSteps::new(h, self.d.p[STEP], self.d.pi[MAXSUB])?;
        let dt = sub.dt;
        let c = self.contact();
        self.shape = c.shape;
        let tyre = &*self.d.tyre;
        for k in 0..sub.taken {
            rk4_step(&mut self.y, t + k as f64 * dt, dt, &mut |_t, y, dy| *dy = transient::derivatives(tyre, &c, y));
            transient::limit_state(tyre, &c, &mut self.y);
        }
        let end = sub.end(t);
        if !self.y.iter().all(|v| v.is_finite()) {
            return Err(format!(
                "the contact deflection became non-finite in the step from t = {t} s to {end} s; check the inputs"
            ));
        }
        self.time = end;
        self.compute_outputs();
        Ok(sub.outcome(end))
    }

    fn save_state(&self, w: &mut StateWriter) {
        crate::model::write_state_tag::<Self>(w);
        save_params(w, &self.p, &self.d.p, &self.pi, &self.d.pi);
        w.str(&self.file);
        w.str(&self.d.file);
        save_tyre(&self.d.tyre, w);
        w.f64(self.mu_s);
        w.f64s(&self.io);
        w.f64(self.time);
        w.f64s(&self.y);
        w.bool(self.dirty);
        w.bool(self.fz_limited);
    }

    fn load_state(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        crate::model::read_state_tag::<Self>(r)?;
        let mut m = self.clone();
        let (built_p, built_pi) = load_params(r, &mut m.p, &mut m.pi)?;
        m.file = r.str()?;
        let built_file = r.str()?;
        let tyre = load_tyre(r)?;
        m.mu_s = r.f64()?;
        r.f64s_into(&mut m.io)?;
        m.time = r.f64()?;
        r.f64s_into(&mut m.y)?;
        m.dirty = r.bool()?;
        m.fz_limited = r.bool()?;
        r.finish()?;
        m.d = m.build(built_p, built_pi, &built_file, Some(tyre)).map_err(|e| format!("serialized state: {e}"))?;
        m.shape.key = [f64::NAN; 4];
        *self = m;
        Ok(())
    }

    crate::model::slots_in!(io);
}
